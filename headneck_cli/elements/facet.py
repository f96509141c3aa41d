"""Frictionless facet and upper-cervical contacts (seed sections 3.4, 3.5) as explicit MuJoCo contact pairs.

A pair is a convex sphere cap on one body against a plate (thin box) or another cap on the other body, touching at
the initial posture. Atlanto-occipital sockets are a floor plate plus four wall plates sharing the floor's condyle
(`convex_of`). MuJoCo computes the contact force (condim 1, solref/solimp from the spec).
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import model_validator

from headneck_cli.specs.fields import Dim, SpecModel
from headneck_cli.specs.provenance import Quantity


class Sphere(SpecModel):
    body: str
    shape: Literal["sphere"]
    centre: Annotated[Quantity, Dim("length", 3)]
    radius: Annotated[Quantity, Dim("length", positive=True)]


class Plate(SpecModel):
    body: str
    shape: Literal["box"]
    centre: Annotated[Quantity, Dim("length", 3)]
    normal: Annotated[Quantity, Dim("dimensionless", 3)]
    half_size: Annotated[Quantity, Dim("length", 3, positive=True)]


class ContactPair(SpecModel):
    name: str
    kind: Literal["facet", "atlanto_occipital", "atlanto_axial", "atlanto_odontoid"]
    level: str
    convex: Sphere | None = None
    convex_of: str | None = None  # reuse the convex geom of another pair (socket walls)
    plate: Plate | None = None
    counter: Sphere | None = None

    @model_validator(mode="after")
    def _one_each(self) -> "ContactPair":
        if (self.convex is None) == (self.convex_of is None):
            raise ValueError("give exactly one of convex / convex_of")
        if (self.plate is None) == (self.counter is None):
            raise ValueError("give exactly one of plate / counter")
        return self


class ContactSolver(SpecModel):
    condim: Literal[1]
    solref_static: Annotated[Quantity, Dim("dimensionless", 2, positive=True)]
    solref_dynamic: Annotated[Quantity, Dim("dimensionless", 2, positive=True)]
    solimp: Annotated[Quantity, Dim("dimensionless", 3, positive=True)]


class ContactSpec(SpecModel):
    solver: ContactSolver
    pairs: list[ContactPair]
