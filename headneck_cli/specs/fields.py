"""Dimension-checked spec fields: ``Annotated[Quantity, Dim("length", 3)]`` checks unit and shape at load time."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from pydantic import model_validator

from headneck_cli.specs.provenance import Quantity, Strict, Table
from headneck_cli.units import to_si


@dataclass(frozen=True)
class Dim:
    """A Quantity's dimension, vector length (None = scalar) and sign rule."""

    dimension: str
    size: int | None = None
    nonnegative: bool = False
    positive: bool = False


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
            for meta in info.metadata:
                if isinstance(meta, Dim) and isinstance(value, Quantity):
                    _check_quantity(name, value, meta)
                elif isinstance(meta, CurveDim) and isinstance(value, Table):
                    _check_table(name, value, meta)
        return self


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


def si(q: Quantity, dimension: str) -> Any:
    """Quantity value in SI (float or list of floats)."""
    f = to_si(q.unit, dimension)
    return [v * f for v in q.value] if isinstance(q.value, list) else q.value * f


def table_si(t: Table, xdim: str, ydim: str) -> tuple[list[float], list[float]]:
    fx, fy = to_si(t.x_unit, xdim), to_si(t.y_unit, ydim)
    return [v * fx for v in t.x], [v * fy for v in t.y]
