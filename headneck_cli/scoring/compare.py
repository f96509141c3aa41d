"""Build :class:`Comparison` objects from model output and a loaded corridor :class:`Series` (SI, our signs).

``compare_curve`` interpolates the model's load-response curve at the series' load levels; ``compare_values``
takes one model value per point (ROM, ratios, stiffness, strength). Only scored points are compared. Errors
here are programming errors in protocol code (ValueError), not bad user input.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from numpy.typing import ArrayLike

from headneck_cli.corridors import Point, Series
from headneck_cli.results import Comparison, ComparedPoint
from headneck_cli.scoring.score import evaluate_point


def compare_curve(
    model_x: ArrayLike,
    model_y: ArrayLike,
    series: Series,
    *,
    case: str | None = None,
    level: str | None = None,
    max_extrapolation: float = 0.0,
    k_hard: float = 1.0,
    k_soft: float = 2.0,
) -> Comparison:
    """Model curve y(x) (SI: N m or N -> rad, ...) against ``series`` at each scored point's x.

    The model curve is sorted by x; repeated x must carry the same y. Inside the model's x range the value is
    linearly interpolated; up to ``max_extrapolation`` (x units, SI) beyond it, linearly extrapolated from the
    end segment; further out the model value is None (counted as outside by the scores).
    """
    x = np.asarray(model_x, dtype=float).ravel()
    y = np.asarray(model_y, dtype=float).ravel()
    if x.size != y.size or x.size < 2:
        raise ValueError(f"model curve needs >= 2 points and equal lengths (got {x.size} x, {y.size} y)")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise ValueError("model curve has non-finite values")
    order = np.argsort(x, kind="stable")
    x, y = x[order], y[order]
    keep = np.concatenate([[True], np.diff(x) > 0])
    dup = ~keep
    if np.any(dup) and not np.allclose(y[dup], y[np.flatnonzero(dup) - 1], rtol=1e-9, atol=1e-12):
        raise ValueError("model curve has two different values at the same load")
    x, y = x[keep], y[keep]
    if x.size < 2:
        raise ValueError("model curve needs >= 2 distinct loads")

    def at(xi: float) -> float | None:
        if x[0] <= xi <= x[-1]:
            return float(np.interp(xi, x, y))
        if x[0] - max_extrapolation <= xi < x[0]:
            return float(y[0] + (xi - x[0]) * (y[1] - y[0]) / (x[1] - x[0]))
        if x[-1] < xi <= x[-1] + max_extrapolation:
            return float(y[-1] + (xi - x[-1]) * (y[-1] - y[-2]) / (x[-1] - x[-2]))
        return None

    pts = series.scored_points()
    return _comparison(series, [at(p.x) for p in pts], pts, case, level, k_hard, k_soft)


def compare_values(
    model: Sequence[float | None] | Mapping[str, float | None],
    series: Series,
    *,
    case: str | None = None,
    level: str | None = None,
    k_hard: float = 1.0,
    k_soft: float = 2.0,
) -> Comparison:
    """One model value (SI) per scored point: a sequence in point order, or a mapping keyed by point label."""
    pts = series.scored_points()
    if isinstance(model, Mapping):
        labels = [p.label for p in pts]
        if None in labels or len(set(labels)) != len(labels):
            raise ValueError(f"series {series.id!r}: points need distinct labels to be matched by label")
        unknown = set(model) - set(labels)
        if unknown:
            raise ValueError(f"series {series.id!r}: no point labelled {sorted(unknown)}")
        values = [model.get(lab) for lab in labels]
    else:
        values = list(model)
        if len(values) != len(pts):
            raise ValueError(f"series {series.id!r} has {len(pts)} scored points, got {len(values)} model values")
    return _comparison(series, values, pts, case, level, k_hard, k_soft)


def _comparison(
    series: Series,
    values: list[float | None],
    pts: list[Point],
    case: str | None,
    level: str | None,
    k_hard: float,
    k_soft: float,
) -> Comparison:
    if series.dataset is None or series.role is None or series.gate is None:
        raise ValueError(f"series {series.id!r} was not loaded through headneck_cli.corridors.load_corridor")
    out = []
    for p, v in zip(pts, values):
        cp = ComparedPoint(
            x=p.x,
            model=None if v is None else float(v),
            ref_mean=p.mean,
            ref_sd=p.sd,
            ref_lower=p.lower,
            ref_upper=p.upper,
            label=p.label,
        )
        tol = series.tolerance_rel if series.kind == "mean_only" else None
        out.append(evaluate_point(cp, series.gate, k_hard=k_hard, k_soft=k_soft, rel_tol=tol))
    return Comparison(
        dataset=series.dataset,
        role=series.role,
        gate=series.gate,
        quantity=series.quantity,
        level=level or series.level,
        mode=series.mode,
        x_label=series.x_label,
        x_unit=series.x_unit,
        y_unit=series.y_unit,
        case=case,
        points=out,
    )
