"""Dynamic stepping loop (DESIGN.md section 4): mj_step1 -> soft-tissue forces from the current kinematics ->
qfrc_applied -> mj_step2, so the forces are never one step stale. implicitfast, dt from the model (0.1 ms)."""

from __future__ import annotations

import numpy as np

from headneck_cli.build import Compiled
from headneck_cli.errors import HeadneckError
from headneck_cli.forces import PassiveForces


class Simulation:
    """Dynamic run of a compiled model; optional `muscles` (headneck_cli.muscles.MuscleSystem) add active tension."""

    def __init__(self, c: Compiled, dynamic_stiffness: bool = True):
        import mujoco

        self.mj = mujoco
        self.c = c
        self.data = mujoco.MjData(c.model)
        self.forces = PassiveForces(c)
        self.forces.carry_history()  # the ligament law's failure acts along the run (elements.ligament)
        self.dynamic = dynamic_stiffness
        self.external = np.zeros(c.model.nv)
        self.muscles = None
        self.muscle_force = None  # the muscle tensions of the last step (N), for the per-element results

    def step(self, n: int = 1, muscle_force: np.ndarray | None = None) -> None:
        m, d, mj = self.c.model, self.data, self.mj
        for _ in range(n):
            mj.mj_step1(m, d)
            if self.muscles is not None:
                tid = self.c.muscle_tendon
                muscle_force = self.muscles.update(d.time, d.ten_length[tid], d.ten_velocity[tid], m.opt.timestep)
            self.muscle_force = muscle_force
            if not self.forces.apply(d, self.dynamic, True, muscle_force, external=self.external):
                raise HeadneckError(f"non-finite soft-tissue force at t = {d.time:.4f} s", field="state")
            mj.mj_step2(m, d)

    @property
    def ligament_history(self) -> np.ndarray | None:
        """Largest ligament deflections so far (m): the ligament failure state carried along the run."""
        return self.forces.ligament_history

    def warnings(self) -> dict[str, int]:
        """MuJoCo warnings raised so far (name -> count), e.g. bad qacc, contact buffer full."""
        return {self.mj.mjtWarning(i).name: int(w.number) for i, w in enumerate(self.data.warning) if w.number}
