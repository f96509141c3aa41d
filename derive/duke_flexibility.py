"""Quasi-static flexion / extension of the Duke female flexibility tests (C3-C4, C5-C6, occiput-C2), NHTSA raw records.

Not run by CI: the raw files are not in the raw-source folder. They are the NHTSA Biomechanics Database records of the
flexibility tests of the Duke University series "BENDING RESPONSES OF THE HUMAN CERVICAL SPINE" (contract
DTNH22-94-Y-07133, 1998-1999, female donors; each specimen's failure test is reduced by derive/duke_failure.py), copied
in github.com/pranavduraisamy/cervical-segmental-stiffness-ircobi @ 1108d28474aea025b2b3211e73938be23337a926,
data/Nightingale2002/raw/extracted/bNNNNN/ (channel .001 and header .EV5). Reproduce with a folder holding them:

    python -m derive.duke_flexibility --raw DIR

It prints the per-test values and the summaries that `reference_data/duke_flexibility_female.yaml` records.

Method (stated so it can be checked):
1. Channel 1 (.001) is the test's moment-angle record: header "OT .. NEKL YG DEG NWM .. KODAK EM-2", one row per
   measured load, angle (deg) first, moment (N m) second; extension rows (negative), the neutral point (0, 0), then
   flexion rows (positive).
2. Rotation at each of MOMENTS (both signs) = linear between the two measured points around it on that side (the
   neutral point included); none when the test did not reach the moment.
3. Left out (LEFT_OUT): b06386 and b06492, whose angle column is zero on every row.
Summaries: mean and sample SD (n - 1) per level, mode and moment.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

# test -> level (the catalogue of the same repository, data/Nightingale2002/clean-data/data-catalog.csv: test
# FLEXIBILITY, ascii channel 1; .EV5 TEST line segment code BnnFxyFLEX)
TESTS = {
    **{t: "C3-C4" for t in ("b04394", "b04429", "b04911", "b06349", "b06366", "b06380", "b06452", "b06460", "b06466",
                            "b06474", "b06482")},
    **{t: "C5-C6" for t in ("b04396", "b04431", "b04913", "b06350", "b06368", "b06382", "b06454", "b06462", "b06468",
                            "b06476", "b06484")},
    **{t: "C0-C2" for t in ("b04392", "b04427", "b04909", "b06354", "b06364", "b06372", "b06378", "b06386", "b06458",
                            "b06464", "b06472", "b06480", "b06488", "b06490", "b06492")},
}
LEFT_OUT = {"b06386": "angle column all zero (no angle recorded)", "b06492": "angle column all zero (no angle recorded)"}
MOMENTS = (2.0, 3.0)  # N m


def read_points(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Angle (deg) and moment (N m) of every measured load, in file order."""
    rows = np.array([[float(v) for v in line.split()] for line in path.read_text().splitlines() if line.strip()])
    return rows[:, 0], rows[:, 1]


def rotation_at(angle: np.ndarray, moment: np.ndarray, m: float) -> float | None:
    """Rotation at moment m (signed), linear between the measured points of that side (neutral point included)."""
    side = np.sign(m)
    keep = (side * moment >= 0) & (side * angle >= 0)
    a, mo = angle[keep], moment[keep]
    order = np.argsort(side * mo)
    a, mo = a[order], side * mo[order]
    if len(mo) < 2 or not (mo[0] <= abs(m) <= mo[-1]):
        return None
    return float(side * np.interp(abs(m), mo, side * a))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--raw", type=Path, required=True, help="folder with bNNNNN.001 and bNNNNN.EV5 of each test")
    args = ap.parse_args()
    groups: dict[tuple[str, float], list[float]] = {}
    print("test    level  " + "  ".join(f"{s * m:+5.1f}Nm" for m in MOMENTS for s in (1, -1)) + "  points")
    for test, level in TESTS.items():
        path = args.raw / f"{test}.001"
        if not path.is_file():
            print(f"{test}  {level}  (no record)")
            continue
        angle, moment = read_points(path)
        vals = {s * m: rotation_at(angle, moment, s * m) for m in MOMENTS for s in (1.0, -1.0)}
        note = LEFT_OUT.get(test, "")
        print(f"{test}  {level}  " + "  ".join("   -   " if v is None else f"{v:7.2f}" for v in vals.values())
              + f"  {len(angle)}" + (f"  LEFT OUT: {note}" if note else ""))
        if not note:
            for m, v in vals.items():
                if v is not None:
                    groups.setdefault((level, m), []).append(v)
    print()
    for (level, m), v in sorted(groups.items()):
        v = np.array(v)
        print(f"{level} {m:+.1f} N m: {v.mean():.3f} +- {v.std(ddof=1):.3f} deg (n {len(v)})")


if __name__ == "__main__":
    main()
