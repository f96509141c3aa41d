"""Dimension-checked spec fields: ``Annotated[Quantity, Dim("length", 3)]`` checks unit and shape at load time."""

from __future__ import annotations

import typing
from dataclasses import dataclass
from typing import Any

from pydantic import model_validator

from headneck_cli.specs.provenance import Quantity, Strict, Table
from headneck_cli.units import to_si


#: Largest magnitude (SI) a spec value of each dimension may have: not physiological limits but plausibility bounds
#: well beyond any human head-neck, so a typo such as 1e308 kg or an origin 5 km away is refused at load time instead
#: of overflowing the solver. Largest shipped values (measured 2026-12-15) for comparison: length 0.19 m (bound 1 m,
#: the model is < 0.3 m tall), mass 4.7 kg (C0; bound 100 kg, a whole adult), inertia 0.024 kg m^2 (bound 1), angle
#: 0.36 rad (bound one turn), PCSA 3.1 cm^2 (bound 100 cm^2), stiffness 9.7e5 N/m (bound 1e9), rotational stiffness
#: 24 N m/rad (bound 1e5), damping 1e3 N s/m (bound 1e6), moment 1.8 N m (bound 1e4); force, stress, time,
#: acceleration and dimensionless values get bounds >= 100x any value a neck model uses.
LIMITS_SI: dict[str, float] = {
    "length": 1.0, "mass": 100.0, "inertia": 1.0, "angle": 2 * 3.141592653589793, "force": 1e5, "moment": 1e4,
    "stiffness": 1e9, "rot_stiffness": 1e5, "damping": 1e6, "rot_damping": 1e4, "time": 1e3, "stress": 1e8,
    "area": 1e-2, "acceleration": 1e4, "dimensionless": 1e6,
}


def _check_bounds(name: str, values, unit: str, dimension: str) -> None:
    limit = LIMITS_SI.get(dimension)
    if limit is None:
        return
    f = to_si(unit, dimension)
    for v in values:
        if abs(v * f) > limit:
            raise ValueError(f"{name}: {v} {unit} is outside the plausible range of a {dimension} "
                             f"(|value| <= {limit:g} in SI)")


@dataclass(frozen=True)
class Dim:
    """A Quantity's dimension, vector length (None = scalar) and sign rule."""

    dimension: str
    size: int | None = None
    nonnegative: bool = False
    positive: bool = False
    at_most: float | None = None  # SI upper bound (e.g. 1 for a fraction)
    direction: bool = False  # a direction vector: not the zero vector (the builder normalises it)


@dataclass(frozen=True)
class CurveDim:
    """A Table's x and y dimensions; tabulated loads must start at 0 and be monotonic (non-decreasing)."""

    x: str
    y: str


class SpecModel(Strict):
    """Base of spec models: validates every Dim/CurveDim-annotated field after parsing."""

    @model_validator(mode="after")
    def _check_dims(self) -> "SpecModel":
        for name, info in type(self).model_fields.items():
            value = getattr(self, name)
            if value is None:
                continue
            for meta in _field_metadata(info):
                if isinstance(meta, Dim) and isinstance(value, Quantity):
                    _check_quantity(name, value, meta)
                elif isinstance(meta, CurveDim) and isinstance(value, Table):
                    _check_table(name, value, meta)
        return self


def _field_metadata(info) -> list:
    """A field's Dim/CurveDim markers, also those of an optional field (`Annotated[Quantity, Dim(...)] | None`, whose
    markers pydantic keeps inside the union rather than in `info.metadata`)."""
    found = list(info.metadata)
    for arg in typing.get_args(info.annotation):
        if typing.get_origin(arg) is typing.Annotated:
            found += list(arg.__metadata__)
    return found


def _check_quantity(name: str, q: Quantity, dim: Dim) -> None:
    try:
        to_si(q.unit, dim.dimension)
    except ValueError as exc:
        raise ValueError(f"{name}: {exc}") from None
    vals = q.value if isinstance(q.value, list) else [q.value]
    if dim.size is None and isinstance(q.value, list):
        raise ValueError(f"{name}: expected a single number, got a list")
    if dim.size is not None and (not isinstance(q.value, list) or len(q.value) != dim.size):
        raise ValueError(f"{name}: expected a list of {dim.size} numbers")
    if dim.positive and any(v <= 0 for v in vals):
        raise ValueError(f"{name}: must be positive, got {q.value}")
    if dim.nonnegative and any(v < 0 for v in vals):
        raise ValueError(f"{name}: must not be negative, got {q.value}")
    if dim.direction and not sum(v * v for v in vals) > 0.0:
        raise ValueError(f"{name}: must be a direction (a nonzero vector), got {q.value}")
    if dim.at_most is not None and any(v * to_si(q.unit, dim.dimension) > dim.at_most for v in vals):
        raise ValueError(f"{name}: must be at most {dim.at_most:g} (SI), got {q.value} {q.unit}")
    _check_bounds(name, vals, q.unit, dim.dimension)


def _check_table(name: str, t: Table, dim: CurveDim) -> None:
    for unit, d in ((t.x_unit, dim.x), (t.y_unit, dim.y)):
        try:
            to_si(unit, d)
        except ValueError as exc:
            raise ValueError(f"{name}: {exc}") from None
    if t.x[0] != 0 or t.y[0] != 0:
        raise ValueError(f"{name}: a load curve must start at (0, 0)")
    if any(b < a for a, b in zip(t.y, t.y[1:])):
        raise ValueError(f"{name}: load curve is not monotonic (y must not decrease)")
    _check_bounds(f"{name}.x", t.x, t.x_unit, dim.x)
    _check_bounds(f"{name}.y", t.y, t.y_unit, dim.y)


def si(q: Quantity, dimension: str) -> Any:
    """Quantity value in SI (float or list of floats)."""
    f = to_si(q.unit, dimension)
    return [v * f for v in q.value] if isinstance(q.value, list) else q.value * f


def table_si(t: Table, xdim: str, ydim: str) -> tuple[list[float], list[float]]:
    fx, fy = to_si(t.x_unit, xdim), to_si(t.y_unit, ydim)
    return [v * fx for v in t.x], [v * fy for v in t.y]
