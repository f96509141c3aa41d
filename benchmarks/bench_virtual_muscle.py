"""Benchmark: one Virtual Muscle update (`headneck_cli.elements.muscle.step`) for 138 muscle elements.

Target (DESIGN.md section 3): <= 150 us median per update. Not a test. Run:
    python benchmarks/bench_virtual_muscle.py [--n 138] [--repeat 20000]

The elements are synthetic: the (slow %, slow units, fast units) patterns of seed Table 5 cycled over 138
elements, PCSA 0.2-2 cm^2, L0 2-12 cm, L0T 0.5-8 cm, Lmax 1.1-1.42; activations and path motion are random but
reachable (fascicles 0.8-1.2 L0). Only the cost structure matters here, not the forces.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from headneck_cli.elements import muscle as vm

# (slow fraction, slow motor units, fast motor units): the distinct patterns of seed Table 5
TABLE5_PATTERNS = [(0.60, 4, 3), (0.50, 3, 3), (0.30, 2, 4), (0.45, 3, 3), (0.37, 2, 4), (0.23, 2, 4), (0.77, 4, 2)]


def build(n: int, rng: np.random.Generator) -> vm.MuscleParams:
    pats = [TABLE5_PATTERNS[i % len(TABLE5_PATTERNS)] for i in range(n)]
    return vm.make_params(
        pcsa_m2=rng.uniform(0.2e-4, 2e-4, n),
        l0_m=rng.uniform(0.02, 0.12, n),
        l0t_m=rng.uniform(0.005, 0.08, n),
        lmax_ratio=rng.uniform(1.1, 1.42, n),
        slow_fraction=[q[0] for q in pats],
        n_slow=[q[1] for q in pats],
        n_fast=[q[2] for q in pats],
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=138)
    ap.add_argument("--repeat", type=int, default=20000)
    ap.add_argument("--dt", type=float, default=1e-4)
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    p = build(args.n, rng)
    lp0 = p.l0 * rng.uniform(0.9, 1.1, args.n) + p.l0t
    state = vm.initial_state(p, lp0, 0.0)
    act = rng.uniform(0.0, 1.0, args.n)
    times = []
    for i in range(args.repeat):
        lp = lp0 + 0.05 * p.l0 * np.sin(2 * np.pi * 2.0 * i * args.dt)
        vp = 0.05 * p.l0 * 2 * np.pi * 2.0 * np.cos(2 * np.pi * 2.0 * i * args.dt)
        t0 = time.perf_counter()
        state, force = vm.step(p, state, lp, vp, act, args.dt)
        times.append(time.perf_counter() - t0)
    assert np.all(np.isfinite(force))
    med = statistics.median(times[100:]) * 1e6
    units = int((p.n_slow + p.n_fast).sum())
    print(f"virtual muscle step: {args.n} elements, {units} motor units, padded to {p.unit_pcsa.shape[0]} unit rows")
    print(f"median {med:.1f} us per update (p10 {np.percentile(times[100:], 10)*1e6:.1f}, "
          f"p90 {np.percentile(times[100:], 90)*1e6:.1f}); target <= 150 us")


if __name__ == "__main__":
    main()
