"""Rigid bodies (seed section 3, Table 1): mass, inertia about the cg, origin and orientation about global y."""

from __future__ import annotations

from typing import Annotated

from headneck_cli.specs.fields import Dim, SpecModel
from headneck_cli.specs.provenance import Quantity

BODY_ORDER = ("T1", "C7", "C6", "C5", "C4", "C3", "C2", "C1", "C0")  # base first


class Visual(SpecModel):
    centre: Annotated[Quantity, Dim("length", 3)]
    radii: Annotated[Quantity, Dim("length", 3, positive=True)]


class BodySpec(SpecModel):
    name: str
    base: bool = False
    weightless: bool = False  # gravity compensated (numerical placeholder masses only)
    mass: Annotated[Quantity, Dim("mass", positive=True)]
    inertia: Annotated[Quantity, Dim("inertia", 4)]  # Ixx, Iyy, Izz, Ixz about the cg, local axes
    cg: Annotated[Quantity, Dim("length", 3)]  # local frame
    origin: Annotated[Quantity, Dim("length", 3)]  # global, initial posture
    orientation_y: Annotated[Quantity, Dim("angle")]  # about global y, + tilts local z toward +x
    visual: Visual | None = None
