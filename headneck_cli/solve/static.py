"""Quasi-static equilibrium (DESIGN.md section 4).

Residual R(q) = qfrc_inverse(q; qvel = qacc = 0) - Q_soft(q) - Q_load(q): MuJoCo's inverse dynamics (gravity,
contacts, gravity compensation) minus our disc/ligament/muscle forces minus the applied load. Unknowns are the
velocity-space increments dq from a reference posture (qpos = integratePos(q_ref, dq)), scaled to mm and 0.01 rad;
the residual is weighted by the same scales so it is the gradient of the potential energy in the scaled unknowns.
Solved by damped Newton on the energy (Levenberg-Marquardt form) with a symmetric finite-difference stiffness
refreshed when progress stalls and Broyden updates in between; loads are applied in increments with warm starts.
Converged when max |R| <= tol (N or N m).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from headneck_cli.build import Compiled
from headneck_cli.forces import PassiveForces
from headneck_cli.results import SolverInfo


@dataclass
class Load:
    """A world-fixed force (N) at a body point and a world-fixed torque (N m) on `body`."""

    body: str
    force: np.ndarray
    torque: np.ndarray
    point_local: np.ndarray  # in the body's frame (m)

    def scaled(self, s: float) -> "Load":
        return Load(self.body, self.force * s, self.torque * s, self.point_local)


class StaticSolver:
    def __init__(self, c: Compiled, tol: float = 1e-6, muscle_force: np.ndarray | None = None):
        import mujoco

        self.mj = mujoco
        self.c = c
        self.m = c.model
        self.d = mujoco.MjData(self.m)
        self.forces = PassiveForces(c)
        self.tol = tol
        self.muscle_force = muscle_force
        nv = self.m.nv
        rot = np.zeros(nv, dtype=bool)
        for b, a in enumerate(self.forces.dof_adr):
            if a >= 0:
                rot[a + 3:a + 6] = True
        self.x_scale = np.where(rot, 1e-2, 1e-3)
        self.q_ref = self.m.qpos0.copy()
        self.evaluations = 0
        self._jac: np.ndarray | None = None

    # -------------------------------------------------------------------------------------------- residual
    def qpos_of(self, x: np.ndarray) -> np.ndarray:
        q = self.q_ref.copy()
        self.mj.mj_integratePos(self.m, q, x * self.x_scale, 1.0)
        return q

    def set_posture(self, qpos: np.ndarray) -> None:
        d = self.d
        d.qpos[:] = qpos
        d.qvel[:] = 0.0
        d.qacc[:] = 0.0
        self.mj.mj_inverse(self.m, d)

    def load_force(self, load: Load | None) -> np.ndarray:
        q = np.zeros(self.m.nv)
        if load is None:
            return q
        b = self.c.body_id[load.body]
        xm = self.d.xmat[b].reshape(3, 3)
        p = self.d.xpos[b] + xm @ load.point_local
        self.forces.apply_wrench(q, self.d, np.array([b]), load.force[None], load.torque[None], p[None])
        return q

    def residual_at(self, qpos: np.ndarray, load: Load | None) -> np.ndarray:
        self.set_posture(qpos)
        self.evaluations += 1
        soft = self.forces(self.d, muscle_force=self.muscle_force)
        return self.d.qfrc_inverse - soft - self.load_force(load)

    # -------------------------------------------------------------------------------------------- solving
    def _energy_residual(self, x: np.ndarray, load: Load | None) -> np.ndarray:
        """Residual conjugate to the scaled unknowns: dPi/dx = x_scale * R (the potential-energy gradient)."""
        return self.residual_at(self.qpos_of(x), load) * self.x_scale

    def _fd_jacobian(self, x: np.ndarray, g: np.ndarray, load: Load | None, h: float = 1e-4) -> np.ndarray:
        jac = np.empty((g.size, x.size))
        for i in range(x.size):
            xp = x.copy()
            xp[i] += h
            jac[:, i] = (self._energy_residual(xp, load) - g) / h
        return 0.5 * (jac + jac.T)  # conservative elements: the stiffness is symmetric

    def solve(self, load: Load | None, qpos_start: np.ndarray | None = None, max_iter: int = 200) -> tuple[np.ndarray, SolverInfo]:
        """Equilibrium under `load` starting from `qpos_start` (default: the last reference posture).

        Damped Newton on the potential energy (Levenberg-Marquardt form): dx = -(K + lam (diag K + eps)) ^-1 g,
        accepted when the trapezoidal energy change 0.5 (g + g_new) . dx is negative, so zero-stiffness directions
        (neutral zones: slack ligaments, touching contacts) are crossed instead of stalling a Gauss-Newton step.
        """
        if qpos_start is not None:
            self.q_ref = qpos_start.copy()
        x = np.zeros(self.m.nv)
        g = self._energy_residual(x, load)
        kmat = self._jac if self._jac is not None else self._fd_jacobian(x, g, load)
        fresh = self._jac is None
        lam = 1e-8
        radius = 1.0  # trust region, scaled units (1 mm / 0.01 rad)
        it = 0
        for it in range(1, max_iter + 1):
            if np.max(np.abs(g / self.x_scale)) <= self.tol:
                it -= 1
                break
            d = np.abs(np.diag(kmat)) + 1e-9 * (np.abs(np.diag(kmat)).max() + 1e-12)
            accepted = False
            for _ in range(16):
                dx = -np.linalg.solve(kmat + lam * np.diag(d), g)
                step = np.max(np.abs(dx))
                if step > radius:
                    dx *= radius / step
                g_new = self._energy_residual(x + dx, load)
                if 0.5 * (g + g_new) @ dx < 0.0 or np.max(np.abs(g_new / self.x_scale)) <= self.tol:
                    accepted = True
                    break
                lam = max(lam * 10.0, 1e-6)
                radius = max(radius * 0.5, 1e-6)
            if accepted:
                y = g_new - g
                kmat = kmat + np.outer(y - kmat @ dx, dx) / (dx @ dx)  # Broyden update
                kmat = 0.5 * (kmat + kmat.T)
                x, g = x + dx, g_new
                lam = max(lam / 10.0, 1e-8)
                radius = min(radius * 2.0, 10.0)
                fresh = False
            elif not fresh:
                kmat = self._fd_jacobian(x, g, load)
                fresh, lam = True, 1e-8
            else:
                break
        qpos = self.qpos_of(x)
        res = float(np.max(np.abs(g / self.x_scale)))
        self.q_ref = qpos.copy()
        self._jac = kmat
        return qpos, SolverInfo(converged=res <= self.tol, residual=res, iterations=it, method="damped_newton_energy")

    def solve_path(self, load: Load, fractions: np.ndarray, qpos_start: np.ndarray) -> list[tuple[float, np.ndarray, SolverInfo]]:
        """Equilibria along a load path (fractions of `load`), each warm-started from the previous one."""
        out = []
        q = qpos_start.copy()
        self.q_ref = q.copy()
        self._jac = None
        for f in fractions:
            q, info = self.solve(load.scaled(float(f)), q)
            if not info.converged:  # one fresh attempt with a new Jacobian before giving up
                self._jac = None
                q, info = self.solve(load.scaled(float(f)), q)
            out.append((float(f), q.copy(), info))
        return out
