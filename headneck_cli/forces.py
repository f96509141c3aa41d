"""The per-step soft-tissue force computation: discs, ligaments (and muscles) -> generalised forces (nv,).

One vectorised numpy function reused by every protocol (static residual and dynamic stepping). Requires
`mj_fwdPosition` (poses, tendon lengths and Jacobians) and, for rates, `mj_fwdVelocity` on the data.
"""

from __future__ import annotations

import numpy as np

from headneck_cli.build import Compiled
from headneck_cli.elements.disc import cardan_axes, cardan_yxz


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of (n,3) arrays (np.cross is slow for small arrays)."""
    return np.stack([a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1], a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                     a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]], axis=1)


class PassiveForces:
    """Callable: ``qfrc = forces(data, dynamic=False, muscle_force=None)``."""

    def __init__(self, c: Compiled):
        import mujoco

        m = c.model
        self.c = c
        self.nv = m.nv
        self.dof_adr = np.full(m.nbody, -1, dtype=int)
        for j in range(m.njnt):
            if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE:
                self.dof_adr[m.jnt_bodyid[j]] = m.jnt_dofadr[j]
        self.root = np.asarray(m.body_rootid)
        # dense tendon Jacobian scatter index from MuJoCo 4's sparse structure (model.ten_J_*)
        self.ten_flat = np.concatenate([
            t * m.nv + m.ten_J_colind[m.ten_J_rowadr[t]: m.ten_J_rowadr[t] + m.ten_J_rownnz[t]] for t in range(m.ntendon)
        ]) if m.ntendon else np.zeros(0, dtype=int)
        self.ten_nz = np.concatenate([
            np.arange(m.ten_J_rowadr[t], m.ten_J_rowadr[t] + m.ten_J_rownnz[t]) for t in range(m.ntendon)
        ]) if m.ntendon else np.zeros(0, dtype=int)
        self.ntendon = m.ntendon

    # ---------------------------------------------------------------------------------------------- kinematics
    def tendon_jacobian(self, data) -> np.ndarray:
        j = np.zeros(self.ntendon * self.nv)
        j[self.ten_flat] = data.ten_J[self.ten_nz]
        return j.reshape(self.ntendon, self.nv)

    def disc_frames(self, data):
        c = self.c
        xm = data.xmat.reshape(-1, 3, 3)
        rl = xm[c.disc_lower] @ c.disc_rot_l
        ru = xm[c.disc_upper] @ c.disc_rot_u
        pl = data.xpos[c.disc_lower] + np.einsum("nij,nj->ni", xm[c.disc_lower], c.disc_pos_l)
        pu = data.xpos[c.disc_upper] + np.einsum("nij,nj->ni", xm[c.disc_upper], c.disc_pos_u)
        return rl, ru, pl, pu

    def disc_coordinates(self, data) -> tuple[np.ndarray, np.ndarray]:
        """Bushing coordinates per disc: t (n,3) = (AS, LS, TNS) m, angles (n,3) = (FLX, LB, AR) rad."""
        rl, ru, pl, pu = self.disc_frames(data)
        t = np.einsum("nji,nj->ni", rl, pu - pl)
        ang = cardan_yxz(np.einsum("nji,njk->nik", rl, ru))
        return t, ang

    def _point_velocity(self, data, bodies: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        w = data.cvel[bodies, :3]
        v = data.cvel[bodies, 3:] + cross(w, points - data.subtree_com[self.root[bodies]])
        return w, v

    # ------------------------------------------------------------------------------------------------ forces
    def apply_wrench(self, qfrc: np.ndarray, data, bodies: np.ndarray, force: np.ndarray, torque: np.ndarray,
                     point: np.ndarray) -> None:
        """Add world-frame forces at world points and torques on `bodies` (free joints only) to qfrc.

        Free joint: translational dofs = velocity of the body origin (world), rotational = angular velocity in the
        body frame, so Q_lin = F and Q_rot = R^T (M + (p - x_body) x F).
        """
        adr = self.dof_adr[bodies]
        sel = adr >= 0
        if not sel.any():
            return
        b, a = bodies[sel], adr[sel]
        f, arm = force[sel], point[sel] - data.xpos[b]
        tot = torque[sel] + cross(arm, f)
        loc = np.einsum("kji,kj->ki", data.xmat[b].reshape(-1, 3, 3), tot)
        idx = a[:, None] + np.arange(3)
        np.add.at(qfrc, idx, f)
        np.add.at(qfrc, idx + 3, loc)

    def disc_forces(self, data, dynamic: bool = False, with_rates: bool = False) -> np.ndarray:
        c = self.c
        qfrc = np.zeros(self.nv)
        if not c.discs:
            return qfrc
        rl, ru, pl, pu = self.disc_frames(data)
        d = pu - pl
        t = np.einsum("nji,nj->ni", rl, d)
        ang = cardan_yxz(np.einsum("nji,njk->nik", rl, ru))
        axes = cardan_axes(rl, ang)
        if with_rates:
            wl, vl_at_pu = self._point_velocity(data, c.disc_lower, pu)
            wu, vu = self._point_velocity(data, c.disc_upper, pu)
            t_dot = np.einsum("nji,nj->ni", rl, vu - vl_at_pu)
            ang_dot = np.linalg.solve(axes, (wu - wl)[..., None])[..., 0]
        else:
            t_dot = np.zeros_like(t)
            ang_dot = np.zeros_like(ang)
        f_loc, m_gen = c.disc_law.generalized_force(t, ang, t_dot, ang_dot, dynamic=dynamic)
        f = np.einsum("nij,nj->ni", rl, f_loc)
        mom = np.linalg.solve(np.transpose(axes, (0, 2, 1)), m_gen[..., None])[..., 0]  # M = E^-T tau
        self.apply_wrench(qfrc, data, c.disc_upper, f, mom, pu)
        self.apply_wrench(qfrc, data, c.disc_lower, -f, -mom, pu)
        return qfrc

    def ligament_tension(self, data, with_rates: bool = False) -> np.ndarray:
        c = self.c
        if c.lig_law is None:
            return np.zeros(0)
        length = data.ten_length[c.lig_tendon]
        vel = data.ten_velocity[c.lig_tendon] if with_rates else np.zeros_like(length)
        return c.lig_law.force(length, vel)

    def tendon_forces(self, data, tension: np.ndarray) -> np.ndarray:
        """Generalised force of tensions (N, >= 0 pulls the ends together) on all tendons, ordered by tendon id."""
        return -self.tendon_jacobian(data).T @ tension

    def __call__(self, data, dynamic: bool = False, with_rates: bool = False,
                 muscle_force: np.ndarray | None = None) -> np.ndarray:
        qfrc = self.disc_forces(data, dynamic=dynamic, with_rates=with_rates)
        if self.ntendon:
            tension = np.zeros(self.ntendon)
            if self.c.lig_law is not None:
                tension[self.c.lig_tendon] = self.ligament_tension(data, with_rates=with_rates)
            if muscle_force is not None and len(self.c.muscle_tendon):
                tension[self.c.muscle_tendon] = muscle_force
            qfrc += self.tendon_forces(data, tension)
        return qfrc
