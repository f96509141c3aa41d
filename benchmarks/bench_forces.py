"""Benchmark (not a timed test): microseconds per soft-tissue force call, numpy reference vs native kernel, on the
full model (discs, all ligaments, all muscles), and microseconds per dynamic step (`Simulation`, dt from the model)
with each path. Medians of repeated blocks (the machine may be shared). Run: python benchmarks/bench_forces.py"""

import statistics
import time

import mujoco
import numpy as np

from headneck_cli import native
from headneck_cli.build import build
from headneck_cli.forces import PassiveForces
from headneck_cli.muscles import MuscleSystem, parse_activation
from headneck_cli.solve.dynamic import Simulation
from headneck_cli.specs.loader import load_spec


def per_call_us(fn, block: int, repeats: int = 15) -> float:
    """Median over `repeats` blocks of the mean time of one call (us)."""
    runs = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(block):
            fn()
        runs.append((time.perf_counter() - t0) / block * 1e6)
    return statistics.median(runs)


def step_us(c, forces_native: bool, muscles: str | None, block: int = 200) -> float:
    """us per Simulation.step (mj_step1 + forces + mj_step2) from a settled state; `muscles` = activation
    ('all=1') for a Virtual Muscle system, or None for constant muscle tensions passed to every step."""
    sim = Simulation(c)
    sim.forces = PassiveForces(c, native=forces_native)
    mf = None
    if muscles is not None:
        mujoco.mj_fwdPosition(c.model, sim.data)
        sim.muscles = MuscleSystem.create(c, sim.data, parse_activation([muscles], [g.name for g in c.spec.muscle_groups]))
    elif len(c.muscle_tendon):
        mf = np.full(len(c.muscle_tendon), 5.0)
    sim.step(100, muscle_force=mf)
    return per_call_us(lambda: sim.step(block, muscle_force=mf), 1, repeats=7) / block


def step_apply_us(c, muscles: str | None, block: int = 200) -> float:
    """Like `step_us` with the native path, but the loop uses `PassiveForces.apply` (forces + external written
    straight into qfrc_applied, finiteness from the kernel): the form proposed for Simulation.step."""
    sim = Simulation(c)
    m, d, f = c.model, sim.data, PassiveForces(c, native=True)
    mf = None
    if muscles is not None:
        mujoco.mj_fwdPosition(m, d)
        sim.muscles = MuscleSystem.create(c, d, parse_activation([muscles], [g.name for g in c.spec.muscle_groups]))
    elif len(c.muscle_tendon):
        mf = np.full(len(c.muscle_tendon), 5.0)
    tid = c.muscle_tendon

    def run():
        nonlocal mf
        for _ in range(block):
            mujoco.mj_step1(m, d)
            if sim.muscles is not None:
                mf = sim.muscles.update(d.time, d.ten_length[tid], d.ten_velocity[tid], m.opt.timestep)
            if not f.apply(d, True, True, mf, external=sim.external):
                raise RuntimeError("non-finite force")
            mujoco.mj_step2(m, d)

    run()
    return per_call_us(run, 1, repeats=7) / block


def engine_us(c, block: int = 200) -> float:
    """us per mj_step1 + mj_step2 alone (no soft-tissue force) from the settled state of a short simulation."""
    sim = Simulation(c)
    sim.step(100)
    m, d = c.model, sim.data

    def run():
        d2 = mujoco.MjData(m)
        d2.qpos[:], d2.qvel[:], d2.act[:] = d.qpos, d.qvel, d.act
        t0 = time.perf_counter()
        for _ in range(block):
            mujoco.mj_step1(m, d2)
            mujoco.mj_step2(m, d2)
        return (time.perf_counter() - t0) / block * 1e6

    return statistics.median(run() for _ in range(7))


def main() -> None:
    print(native.status())
    spec = load_spec()
    c = build(spec, contact_mode="dynamic")
    m = c.model
    print(f"full model: nv {m.nv}, {len(c.discs)} discs, {len(c.ligaments)} ligaments, {len(c.muscle_tendon)} muscles, "
          f"dt {m.opt.timestep * 1e3:.3f} ms")
    f_np, f_c = PassiveForces(c, native=False), PassiveForces(c, native=True)
    d = mujoco.MjData(m)
    rng = np.random.default_rng(0)
    d.qvel[:] = rng.normal(size=m.nv) * 0.1
    mujoco.mj_fwdPosition(m, d)
    mujoco.mj_fwdVelocity(m, d)
    mf = rng.uniform(0.0, 50.0, len(c.muscle_tendon))
    for label, kw in [("static (no rates)", {}), ("dynamic, rates, muscle tensions",
                                                 dict(dynamic=True, with_rates=True, muscle_force=mf))]:
        a = per_call_us(lambda: f_np(d, **kw), 200)
        b = per_call_us(lambda: f_c(d, **kw), 5000)
        print(f"  forces {label}: numpy {a:.1f} us, native {b:.2f} us per call ({a / b:.0f}x)")

    for name, cc, mus in [("full model, constant muscle tensions", c, None),
                          ("full model, Virtual Muscle all=1", c, "all=1"),
                          ("ligamentous model (no muscle)", build(spec, contact_mode="dynamic", include_muscles=False), None)]:
        dt_us = cc.model.opt.timestep * 1e6
        before, after, appl = step_us(cc, False, mus), step_us(cc, True, mus), step_apply_us(cc, mus)
        print(f"  step, {name}: numpy {before:.0f} us, native {after:.0f} us, native via apply() {appl:.0f} us "
              f"per step -> {dt_us / before:.2f}x / {dt_us / after:.2f}x / {dt_us / appl:.2f}x real time "
              f"(engine alone {engine_us(cc):.0f} us)")


if __name__ == "__main__":
    main()
