"""Benchmark: one Virtual Muscle update (`headneck_cli.elements.muscle.step`) for the model's 138 muscle elements.

Target (DESIGN.md section 3): <= 150 us median per update. Not a test. Run:
    python benchmarks/bench_virtual_muscle.py [--synthetic] [--repeat 20000] [--dt 1e-4]

Elements: the default spec's muscles.yaml (PCSA, L0, L_max, group composition and motor units), with
L0T = 1.05 x (neutral straight-line path through the sites - L0) (seed 6.3). --synthetic uses 138 random elements
with seed Table 5's unit patterns instead. Activations are random (0-1) and the paths oscillate +-5 % L0 at 2 Hz.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from headneck_cli.elements import muscle as vm

# (slow fraction, slow motor units, fast motor units): distinct patterns of seed Table 5
TABLE5_PATTERNS = [(0.60, 4, 3), (0.50, 3, 3), (0.30, 2, 4), (0.45, 3, 3), (0.37, 2, 4), (0.23, 2, 4), (0.77, 4, 2)]


def synthetic(n: int, rng: np.random.Generator) -> vm.MuscleParams:
    pats = [TABLE5_PATTERNS[i % len(TABLE5_PATTERNS)] for i in range(n)]
    return vm.make_params(rng.uniform(0.2e-4, 2e-4, n), rng.uniform(0.02, 0.12, n), rng.uniform(0.005, 0.08, n),
                          rng.uniform(1.1, 1.42, n), [q[0] for q in pats], [q[1] for q in pats], [q[2] for q in pats])


def from_default_spec() -> vm.MuscleParams:
    import yaml

    from headneck_cli import paths
    from headneck_cli.specs.fields import si

    raw = yaml.safe_load((paths.DEFAULT_SPEC_DIR / "muscles.yaml").read_text())
    spec = vm.MuscleSpec(groups=raw["groups"], elements=raw["elements"])
    path = np.array([sum(np.linalg.norm(np.subtract(si(b.pos, "length"), si(a.pos, "length")))
                         for a, b in zip(e.path, e.path[1:])) for e in spec.elements])
    l0 = np.array([si(e.optimal_fascicle_length, "length") for e in spec.elements])
    return vm.params_from_spec(spec.groups, spec.elements, 1.05 * (path - l0))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--synthetic", action="store_true", help="138 random elements instead of the default spec")
    ap.add_argument("--repeat", type=int, default=20000)
    ap.add_argument("--dt", type=float, default=1e-4)
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    p = synthetic(138, rng) if args.synthetic else from_default_spec()
    lp0 = p.l0 + p.l0t / 1.05
    state = vm.initial_state(p, lp0, 0.0)
    act = rng.uniform(0.0, 1.0, p.n)
    w = 2 * np.pi * 2.0
    times = []
    for i in range(args.repeat):
        t = i * args.dt
        lp, vp = lp0 + 0.05 * p.l0 * np.sin(w * t), 0.05 * p.l0 * w * np.cos(w * t)
        t0 = time.perf_counter()
        state, force = vm.step(p, state, lp, vp, act, args.dt)
        times.append(time.perf_counter() - t0)
    assert np.all(np.isfinite(force))
    tt = np.array(times[100:]) * 1e6
    units = int((p.n_slow + p.n_fast).sum())
    print(f"virtual muscle step: {p.n} elements ({'synthetic' if args.synthetic else 'default spec'}), "
          f"{units} motor units in {p.unit_pcsa.shape[0]} unit rows, dt {args.dt:g} s")
    print(f"median {statistics.median(tt):.1f} us per update (p10 {np.percentile(tt, 10):.1f}, "
          f"p90 {np.percentile(tt, 90):.1f}); target <= 150 us")


if __name__ == "__main__":
    main()
