"""Intervertebral disc as a 6-dof bushing (seed section 4, Table 2).

Coordinates of the upper vertebra's disc frame relative to the lower's (both frames coincide at the initial
posture, at the disc centre): translation t = (AS, LS, TNS) in the lower disc frame and intrinsic Y-X'-Z'' Cardan
angles (FLX about y, LB about x', AR about z''), i.e. what a chain of 3 slide + 3 hinge joints would measure.
Generalised forces: linear springs in shear (anterior != posterior), tension != compression, lateral bending and
axial rotation; non-linear flexion and extension tables (seed: 'load curve from Camacho / 2'); linear damping.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated

import numpy as np

from headneck_cli.specs.fields import CurveDim, Dim, SpecModel, si, table_si
from headneck_cli.specs.provenance import Quantity, Table


class DiscSpec(SpecModel):
    level: str
    upper: str
    lower: str
    centre: Annotated[Quantity, Dim("length", 3)]
    orientation_y: Annotated[Quantity, Dim("angle")]
    shear_anterior: Annotated[Quantity, Dim("stiffness", nonnegative=True)]
    shear_posterior: Annotated[Quantity, Dim("stiffness", nonnegative=True)]
    shear_lateral: Annotated[Quantity, Dim("stiffness", nonnegative=True)]
    tension: Annotated[Quantity, Dim("stiffness", nonnegative=True)]
    compression: Annotated[Quantity, Dim("stiffness", nonnegative=True)]
    lateral_bending: Annotated[Quantity, Dim("rot_stiffness", nonnegative=True)]
    axial_rotation: Annotated[Quantity, Dim("rot_stiffness", nonnegative=True)]
    flexion: Annotated[Table, CurveDim("angle", "moment")]
    extension: Annotated[Table, CurveDim("angle", "moment")]
    damping_translational: Annotated[Quantity, Dim("damping", nonnegative=True)]
    damping_rotational: Annotated[Quantity, Dim("rot_damping", nonnegative=True)]
    dynamic_stiffness_factor: Annotated[Quantity, Dim("dimensionless", positive=True)]
    curve_level: str | None = None
    curve_level_src: str | None = None


def interp_linear_extrap(x: np.ndarray, xp: np.ndarray, fp: np.ndarray) -> np.ndarray:
    """Piecewise-linear table lookup, extended linearly beyond the last point with the last segment's slope."""
    y = np.interp(x, xp, fp)
    slope = (fp[-1] - fp[-2]) / (xp[-1] - xp[-2])
    return np.where(x > xp[-1], fp[-1] + slope * (x - xp[-1]), y)


@dataclass
class DiscLaw:
    """Vectorised parameters of n discs, SI."""

    k_ant: np.ndarray
    k_post: np.ndarray
    k_lat: np.ndarray
    k_ten: np.ndarray
    k_comp: np.ndarray
    k_lb: np.ndarray
    k_ar: np.ndarray
    c_trans: np.ndarray
    c_rot: np.ndarray
    flex: list[tuple[np.ndarray, np.ndarray]]  # rotation rad -> moment N m (magnitudes)
    ext: list[tuple[np.ndarray, np.ndarray]]
    dynamic_factor: np.ndarray

    @classmethod
    def from_specs(cls, discs: list[DiscSpec]) -> "DiscLaw":
        def arr(field: str, dim: str) -> np.ndarray:
            return np.array([si(getattr(d, field), dim) for d in discs], dtype=float)

        def curves(field: str) -> list[tuple[np.ndarray, np.ndarray]]:
            return [tuple(np.array(v) for v in table_si(getattr(d, field), "angle", "moment")) for d in discs]

        return cls(
            k_ant=arr("shear_anterior", "stiffness"), k_post=arr("shear_posterior", "stiffness"),
            k_lat=arr("shear_lateral", "stiffness"), k_ten=arr("tension", "stiffness"),
            k_comp=arr("compression", "stiffness"), k_lb=arr("lateral_bending", "rot_stiffness"),
            k_ar=arr("axial_rotation", "rot_stiffness"), c_trans=arr("damping_translational", "damping"),
            c_rot=arr("damping_rotational", "rot_damping"), flex=curves("flexion"), ext=curves("extension"),
            dynamic_factor=arr("dynamic_stiffness_factor", "dimensionless"),
        )

    def flexion_extension_moment(self, theta_y: np.ndarray) -> np.ndarray:
        """Restoring moment magnitude-signed M(theta) (positive for flexion) per disc, tables of seed Table 2."""
        out = np.empty_like(theta_y)
        for i, th in enumerate(theta_y):
            xp, fp = self.flex[i] if th >= 0 else self.ext[i]
            out[i] = np.sign(th) * interp_linear_extrap(np.abs(th), xp, fp)
        return out

    def generalized_force(self, t: np.ndarray, theta: np.ndarray, t_dot: np.ndarray, theta_dot: np.ndarray,
                          dynamic: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """Bushing generalised forces (n,3) on translation (AS, LS, TNS) and Cardan angles (FLX, LB, AR).

        theta columns are (y, x', z'') = (FLX, LB, AR). Spring part scaled by the dynamic-stiffness factor
        (seed section 4: dynamic = 2 x static) only when ``dynamic``.
        """
        k = self.dynamic_factor[:, None] if dynamic else 1.0
        fx = -np.where(t[:, 0] >= 0, self.k_ant, self.k_post) * t[:, 0]
        fy = -self.k_lat * t[:, 1]
        fz = -np.where(t[:, 2] >= 0, self.k_ten, self.k_comp) * t[:, 2]
        f = k * np.stack([fx, fy, fz], axis=1) - self.c_trans[:, None] * t_dot
        my = -self.flexion_extension_moment(theta[:, 0])
        mx = -self.k_lb * theta[:, 1]
        mz = -self.k_ar * theta[:, 2]
        m = k * np.stack([my, mx, mz], axis=1) - self.c_rot[:, None] * theta_dot
        return f, m


def cardan_yxz(r: np.ndarray) -> np.ndarray:
    """Intrinsic Y-X'-Z'' angles (a about y, b about x', c about z'') of rotation matrices r (n,3,3): R = Ry Rx Rz."""
    b = np.arcsin(np.clip(-r[:, 1, 2], -1.0, 1.0))
    a = np.arctan2(r[:, 0, 2], r[:, 2, 2])
    c = np.arctan2(r[:, 1, 0], r[:, 1, 1])
    return np.stack([a, b, c], axis=1)


def cardan_axes(r_lower: np.ndarray, ang: np.ndarray) -> np.ndarray:
    """World directions (n,3,3 as columns) of the three Cardan axes: y of the lower frame, x', z''."""
    a, b = ang[:, 0], ang[:, 1]
    ca, sa, cb, sb = np.cos(a), np.sin(a), np.cos(b), np.sin(b)
    e_y = np.stack([np.zeros_like(a), np.ones_like(a), np.zeros_like(a)], axis=1)
    e_x1 = np.stack([ca, np.zeros_like(a), -sa], axis=1)  # Ry(a) x
    e_z2 = np.stack([sa * cb, -sb, ca * cb], axis=1)  # Ry(a) Rx(b) z
    local = np.stack([e_y, e_x1, e_z2], axis=2)
    return np.einsum("nij,njk->nik", r_lower, local)
