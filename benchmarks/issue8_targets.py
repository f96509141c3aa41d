"""Count issue 8's like-for-like targets from a results folder (default reports/latest).

* Panjabi 2001 (C0-C7 set-up): per level and mode, the +1 N m and -1 N m end points of the digitised mean curve and
  the total range (ROM table, secondary) -> 63 comparisons; one passes when |model - mean| <= max(30 % |mean|, 1.5 deg).
* Nightingale 2007 O-C2: points inside +-1 SD.
* Flexion + extension range at +-20 N m of the seed C3-C4 / C5-C6 segments (15 +- 5 deg, 20 +- 5 deg).
* Snaps: in every segments/spine case the main motion grows monotonically with the load, and after the first step the
  compliance (motion per unit load over a step) never rises more than 3x step to step; every step converged.
Usage: python benchmarks/issue8_targets.py [RESULTS_DIR] [-v]
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

DEG = 180.0 / math.pi


def panjabi_within(model_deg: float, ref_deg: float) -> bool:
    """Issue 8's Panjabi rule: within max(30 % of the mean, 1.5 deg) of the mean."""
    return abs(model_deg - ref_deg) <= max(0.3 * abs(ref_deg), 1.5)


def panjabi(spine: dict, verbose: bool) -> tuple[int, int, list[str]]:
    ok, n, misses = 0, 0, []
    for c in spine["comparisons"]:
        if c["dataset"] != "panjabi2001_main_motion":
            continue
        pts = c["points"]
        if c["quantity"] == "rom":
            cands = [("range", pts[0])]
        else:
            cands = [("+end", max(pts, key=lambda p: p["x"])), ("-end", min(pts, key=lambda p: p["x"]))]
        for tag, p in cands:
            m, r = p["model"] * DEG, p["ref_mean"] * DEG
            good = panjabi_within(m, r)
            n += 1
            ok += good
            line = f"{c['level']} {c['mode']:18s} {tag:6s} model {m:7.2f} ref {r:7.2f} {'ok' if good else 'MISS'}"
            if not good:
                misses.append(line)
            if verbose:
                print("  ", line)
    return ok, n, misses


def nightingale(seg: dict) -> tuple[int, int]:
    ok = n = 0
    for c in seg["comparisons"]:
        if c["dataset"] == "nightingale2007_flexion_extension" and c["level"] == "C0-C2":
            for p in c["points"]:
                lo, hi = p["ref_lower"], p["ref_upper"]
                n += 1
                ok += lo <= p["model"] <= hi
    return ok, n


def fe_rom(seg: dict, level: str) -> float:
    out = 0.0
    for c in seg["cases"]:
        if c["id"] in (f"{level} +FLX", f"{level} -FLX"):
            st = next(s for s in c["steps"] if abs(abs(s["load"]) - 20.0) < 1e-9)
            out += abs(st["displacements"][level]["FLX"])
    return out * DEG


def snaps(doc: dict) -> list[str]:
    out = []
    for c in doc["cases"]:
        axis = c.get("load_axis")
        steps = c["steps"]
        if not steps or axis is None:
            continue
        if not all(s["solver"].get("converged", True) for s in steps):
            out.append(f"{c['id']}: a step did not converge")
        levels = list(steps[0]["displacements"])
        # main motion: the summed motion of the adjacent-level pairs about the loaded axis (C0-C2 is not added twice)
        sign = 1.0 if steps[-1]["load"] > 0 else -1.0
        motion = [0.0] + [sign * sum(s["displacements"][lv][axis] for lv in levels if "-" in lv and lv != "C0-C2") for s in steps]
        loads = [0.0] + [abs(s["load"]) for s in steps]
        comp = []
        for i in range(1, len(motion)):
            dm, dl = motion[i] - motion[i - 1], loads[i] - loads[i - 1]
            if dm < -1e-9 * max(1.0, abs(motion[i])):
                out.append(f"{c['id']}: motion decreases at load {loads[i]:g}")
            comp.append(dm / dl)
        for i in range(2, len(comp)):
            if comp[i - 1] > 0 and comp[i] > 3.0 * comp[i - 1]:
                out.append(f"{c['id']}: compliance x{comp[i] / comp[i - 1]:.1f} at load {loads[i + 1]:g}")
    return out


def main(argv: list[str]) -> None:
    verbose = "-v" in argv
    args = [a for a in argv if a != "-v"]
    res = Path(args[0] if args else "reports/latest")
    spine = json.loads((res / "spine.json").read_text())
    seg = json.loads((res / "segments.json").read_text())
    ok, n, misses = panjabi(spine, verbose)
    print(f"Panjabi 2001 end points and ranges within max(30 %, 1.5 deg): {ok}/{n} (target >= 54)")
    for m in misses if not verbose else []:
        print("  ", m)
    a, b = nightingale(seg)
    print(f"Nightingale 2007 O-C2 inside +-1 SD: {a}/{b} (target >= 12)")
    print(f"FE range at +-20 N m: C3-C4 {fe_rom(seg, 'C3-C4'):.1f} deg (15 +- 5), C5-C6 {fe_rom(seg, 'C5-C6'):.1f} deg (20 +- 5)")
    sn = snaps(seg) + snaps(spine)
    print(f"snaps / non-monotone / unconverged: {len(sn)}")
    for s in sn:
        print("  ", s)


if __name__ == "__main__":
    main(sys.argv[1:])
