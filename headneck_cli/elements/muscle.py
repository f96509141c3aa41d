"""Neck muscles: spec schema (this block) and the Virtual Muscle force law (below).

Spec: one element per entry, a path of sites (origin, one via point on each spanned vertebra, insertion;
seed 6.6), morphometry (PCSA, optimal fascicle length L0, L_max ratio) and its group's fibre composition
(seed Table 5). Tendon slack length = neutral path length - L0 and L0T = 1.05 x slack (seed 6.3) are
derived at build time from the compiled model, not stored.
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from headneck_cli.specs.provenance import Quantity, Strict


from headneck_cli.specs.geometry import Site as PathPoint  # noqa: E402  (site: body + global position at the initial posture)


class MuscleGroup(Strict):
    """A muscle group of seed Table 5 with its fibre composition and motor-unit counts."""

    name: str
    slow_fraction: Quantity = Field(description="slow-twitch fibre fraction (dimensionless or %)")
    motor_units_slow: int = Field(ge=0)
    motor_units_fast: int = Field(ge=0)
    composition_src: str = Field(description="source key of the fibre fractions and motor-unit counts")
    role: Literal["flexor", "extensor"]


class MuscleElement(Strict):
    name: str
    group: str
    side: Literal["L", "R"]
    path: list[PathPoint] = Field(min_length=2)
    pcsa: Quantity
    optimal_fascicle_length: Quantity
    lmax_ratio: Quantity = Field(description="L_max / L0 (seed 6.3: 1.1-1.42)")
    note: str | None = None


class MuscleSpec(Strict):
    groups: list[MuscleGroup]
    elements: list[MuscleElement]
