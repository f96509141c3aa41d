"""Frictionless facet and upper-cervical contacts (seed sections 3.4, 3.5) as explicit MuJoCo contact pairs.

A pair is a convex sphere cap on one body against a plate (thin box) or another cap on the other body, touching at
the initial posture. Atlanto-occipital sockets are a floor plate plus four wall plates sharing the floor's condyle
(`convex_of`). MuJoCo computes the contact force (condim 1, solref/solimp from the spec).

Articular cartilage (lower facets, optional `cartilage` of a cap-on-plate pair): a thin compliant layer between the
articular surfaces (Winkler layer, uniform pressure over the facet area). Its law is a compression-only linear
spring along the plate normal through the cap's sphere centre,

    F = k max(0, -g),   k = E A / t,   g = n . (c - s) - R   (the cap-plate gap, m; negative = compressed),

E the layer's compressive modulus (dynamic runs: its dynamic modulus), A the facet area, t the two layers' combined
thickness, c the cap centre, s a point of the plate surface, R the cap radius; g is 0 at the initial posture, where
the surfaces touch. The force's line of action passes through the cap centre, so it is
frictionless (no tangential force, no moment about the centre), as the rigid contact it softens. Beyond t the
cartilage is spent and bone meets bone: the MuJoCo pair is then the plate moved down by t along its normal (rigid).
The spring is evaluated by the bushing law (native/disc.c, TNS compression branch: tension 0, every other stiffness
0), whose kinematics already give g: the bushing's lower frame sits on the plate's body at the cap centre with z = n,
its upper frame on the cap's body at the cap centre (build.py: bushing rows after the discs;
`DiscLaw.compression_springs`).
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import model_validator

from headneck_cli.specs.fields import Dim, SpecModel, si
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
    normal: Annotated[Quantity, Dim("dimensionless", 3, direction=True)]
    half_size: Annotated[Quantity, Dim("length", 3, positive=True)]


class Cartilage(SpecModel):
    """Articular cartilage of a facet pair (both layers together)."""

    thickness: Annotated[Quantity, Dim("length", positive=True)]
    modulus: Annotated[Quantity, Dim("stress", positive=True)]  # static (drained) compressive modulus
    dynamic_modulus: Annotated[Quantity, Dim("stress", positive=True)] | None = None  # dynamic runs (default: modulus)
    area: Annotated[Quantity, Dim("area", positive=True)]


def cartilage_stiffness(c: Cartilage) -> float:
    """Normal stiffness k = E A / t of the layer (N/m)."""
    return si(c.modulus, "stress") * si(c.area, "area") / si(c.thickness, "length")


def cartilage_dynamic_factor(c: Cartilage) -> float:
    """Dynamic / static stiffness of the layer (the bushing law's dynamic factor)."""
    return 1.0 if c.dynamic_modulus is None else si(c.dynamic_modulus, "stress") / si(c.modulus, "stress")


class ContactPair(SpecModel):
    name: str
    kind: Literal["facet", "atlanto_occipital", "atlanto_axial", "atlanto_odontoid"]
    level: str
    convex: Sphere | None = None
    convex_of: str | None = None  # reuse the convex geom of another pair (socket walls)
    plate: Plate | None = None
    counter: Sphere | None = None
    cartilage: Cartilage | None = None  # a compliant layer (cap on plate only); the rigid plate then moves by its thickness

    @model_validator(mode="after")
    def _one_each(self) -> "ContactPair":
        if (self.convex is None) == (self.convex_of is None):
            raise ValueError("give exactly one of convex / convex_of")
        if (self.plate is None) == (self.counter is None):
            raise ValueError("give exactly one of plate / counter")
        if self.cartilage is not None and (self.plate is None or self.convex is None):
            raise ValueError("cartilage needs a convex cap of its own on a plate")
        return self


class ContactSolver(SpecModel):
    condim: Literal[1]
    solref_static: Annotated[Quantity, Dim("dimensionless", 2, positive=True)]
    solref_dynamic: Annotated[Quantity, Dim("dimensionless", 2, positive=True)]
    solimp: Annotated[Quantity, Dim("dimensionless", 3, positive=True)]


class ContactSpec(SpecModel):
    solver: ContactSolver
    pairs: list[ContactPair]
