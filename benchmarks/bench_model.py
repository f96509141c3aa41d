"""Benchmark (not a timed test): spec load + model build time, and microseconds per simulation step of the
ligamentous model (T1 fixed, gravity on, default dt), forces included. Run: python benchmarks/bench_model.py"""

import statistics
import time

import mujoco
import numpy as np

from headneck_cli.build import build
from headneck_cli.solve.dynamic import Simulation
from headneck_cli.specs.loader import load_spec


def main() -> None:
    t = []
    for _ in range(5):
        t0 = time.perf_counter()
        spec = load_spec()
        t1 = time.perf_counter()
        c = build(spec, include_muscles=False, contact_mode="dynamic")
        t.append((t1 - t0, time.perf_counter() - t1))
    print(f"spec load {statistics.median(a for a, _ in t) * 1e3:.1f} ms, build {statistics.median(b for _, b in t) * 1e3:.1f} ms (median of 5)")
    sim = Simulation(c)
    sim.step(200)
    runs = []
    for _ in range(5):
        t0 = time.perf_counter()
        sim.step(1000)
        runs.append((time.perf_counter() - t0) / 1000 * 1e6)
    m, d = c.model, mujoco.MjData(c.model)
    t0 = time.perf_counter()
    for _ in range(2000):
        mujoco.mj_step1(m, d)
        mujoco.mj_step2(m, d)
    engine = (time.perf_counter() - t0) / 2000 * 1e6
    print(f"ligamentous model: {statistics.median(runs):.0f} us per step with soft-tissue forces (engine alone {engine:.0f} us), "
          f"dt {m.opt.timestep * 1e3:.3f} ms -> {m.opt.timestep * 1e6 / statistics.median(runs):.2f}x real time; nv {m.nv}, "
          f"{len(c.ligaments)} ligaments, {len(c.contacts)} contact pairs; finite: {bool(np.all(np.isfinite(sim.data.qpos)))}")


if __name__ == "__main__":
    main()
