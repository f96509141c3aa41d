"""Large-load flexion / extension of the Duke female C3-C4, C5-C6 and occiput-C2 failure tests, from the NHTSA raw curves.

Not run by CI: the raw files are not in the raw-source folder. They are the NHTSA Biomechanics Database records of the
Duke University series "BENDING RESPONSES OF THE HUMAN CERVICAL SPINE" (contract DTNH22-94-Y-07133, 1998-1999; the
later male series is Nightingale et al. 2007), copied in github.com/pranavduraisamy/cervical-segmental-stiffness-ircobi
@ 1108d28474aea025b2b3211e73938be23337a926, data/Nightingale2002/raw/extracted/bNNNNN/ (the .006 channel and the .EV5
header of each test; the original archive is nrd-static.nhtsa.dot.gov/compress/ev/biodb/). Reproduce with a folder
holding those files:

    python -m derive.duke_failure --raw DIR

It prints the per-test values and the summaries that `reference_data/duke_failure_c3c4_c5c6.yaml` (lower levels) and
`reference_data/duke_failure_o_c2.yaml` (occiput-C2) record.

Method (stated so it can be checked):
1. Channel 6 (.006) is the test's computed moment-angle curve: header "OT .. NEKL YG DEG NWM 125 KODAK EM-2", i.e.
   the flexion-extension angle (deg, 125 Hz video) against the moment about y at the lower load cell (N m); one row
   per video frame, angle first. One test (b04430) has the columns the other way round (its first column starts at 0
   and wanders, its second runs monotonically from -6.1 to -20.9): swapped back, listed in SWAPPED.
2. A leading row of two exact zeros is a placeholder (the next row starts at the absolute start angle): dropped.
3. Signs are set so that the moment is positive in the loading direction (the sign of the moment of largest
   magnitude); the angle takes the same sign. Rotation = angle minus the first frame's angle.
4. Failure = the largest moment of the test (the curves end soon after it; single frames that drop out and recover,
   e.g. b06475 at 19.9 deg, are noise, so no drop rule is used); the rotation at failure is its rotation (the test
   record's injury says what failed).
5. Rotation at each THRESHOLDS moment = the first upward crossing, linear between the two frames around it; and the
   rotation between the two (a large-load compliance that does not depend on the start frame's posture or preload).
6. Left out (LEFT_OUT): b04393, whose record reads "CASTING FAILURE-NO INJURY" (the potting let go, so its curve is
   not the segment's); b04428, whose moment stops rising at 9.0 N m (7.0 deg), stays at 7-9 N m to 32 deg and only
   then climbs to 17.8 N m (record: complete disruption of all ligaments; the late rise is not the intact segment's);
   and the occiput-C2 tests whose record names a failure of the fixation and no injury of the specimen (b06385,
   b06457, b06463, b06489, b06491): their curves are the fixation's, not the specimen's.
Summaries: mean and sample SD (n - 1) per level, mode and threshold.
"""

from __future__ import annotations

import argparse
import re
from pathlib import Path

import numpy as np

# test -> (level, mode), from each test's .EV5 header (TEST line: segment code BnnFxy, "FLEXION/EXTENSION FAILURE
# TEST" or the catalogue of the same repository, data/Nightingale2002/clean-data/data-catalog.csv)
TESTS = {
    "b04393": ("C3-C4", "extension"), "b04910": ("C3-C4", "extension"), "b06365": ("C3-C4", "extension"),
    "b06379": ("C3-C4", "extension"), "b06465": ("C3-C4", "extension"), "b06473": ("C3-C4", "extension"),
    "b04428": ("C3-C4", "flexion"), "b06348": ("C3-C4", "flexion"), "b06451": ("C3-C4", "flexion"),
    "b06459": ("C3-C4", "flexion"), "b06481": ("C3-C4", "flexion"),
    "b04430": ("C5-C6", "extension"), "b06453": ("C5-C6", "extension"), "b06461": ("C5-C6", "extension"),
    "b06483": ("C5-C6", "extension"),
    "b04395": ("C5-C6", "flexion"), "b04912": ("C5-C6", "flexion"), "b06367": ("C5-C6", "flexion"),
    "b06381": ("C5-C6", "flexion"), "b06467": ("C5-C6", "flexion"), "b06475": ("C5-C6", "flexion"),
    "b04391": ("C0-C2", "flexion"), "b06363": ("C0-C2", "flexion"), "b06371": ("C0-C2", "flexion"),
    "b06385": ("C0-C2", "flexion"), "b06471": ("C0-C2", "flexion"), "b06479": ("C0-C2", "flexion"),
    "b04426": ("C0-C2", "extension"), "b04908": ("C0-C2", "extension"), "b06353": ("C0-C2", "extension"),
    "b06377": ("C0-C2", "extension"), "b06457": ("C0-C2", "extension"), "b06463": ("C0-C2", "extension"),
    "b06487": ("C0-C2", "extension"), "b06489": ("C0-C2", "extension"), "b06491": ("C0-C2", "extension"),
}
SWAPPED = {"b04430"}
LEFT_OUT = {"b04393": "record: CASTING FAILURE-NO INJURY",
            "b04428": "moment plateau 7-9 N m from 7 to 32 deg, then a late rise (disrupted before its peak)",
            "b06385": "record: HALO-FIXATION FAILED", "b06457": "record: YIELDING OF THE FIXATION WIRES",
            "b06463": "record: HALO FIXATION FAILED", "b06489": "record: NO INJURY",
            "b06491": "record: FIXATION WIRES PULLED OUT"}
THRESHOLDS = (5.0, 10.0)  # N m


def read_curve(path: Path, swapped: bool) -> tuple[np.ndarray, np.ndarray]:
    """Rotation (deg, from the first frame) and moment (N m), signed positive in the loading direction."""
    rows = np.array([[float(v) for v in line.split()] for line in path.read_text().splitlines() if line.strip()])
    if np.all(rows[0] == 0.0):
        rows = rows[1:]
    angle, moment = (rows[:, 1], rows[:, 0]) if swapped else (rows[:, 0], rows[:, 1])
    s = np.sign(moment[np.argmax(np.abs(moment))])
    return s * (angle - angle[0]), s * moment


def reduce(rot: np.ndarray, mom: np.ndarray) -> dict:
    i_fail = end = int(np.argmax(mom))
    out = {"failure_moment": float(mom[i_fail]), "failure_rotation": float(rot[i_fail])}
    for m in THRESHOLDS:
        up = np.nonzero((mom[1:end] >= m) & (mom[:end - 1] < m))[0]
        if len(up):
            i = int(up[0])
            out[m] = float(rot[i] + (m - mom[i]) * (rot[i + 1] - rot[i]) / (mom[i + 1] - mom[i]))
        else:
            out[m] = None
    out["increment"] = None if None in (out[THRESHOLDS[0]], out[THRESHOLDS[1]]) else out[THRESHOLDS[1]] - out[THRESHOLDS[0]]
    return out


def injury(ev5: Path) -> str:
    text = ev5.read_text(errors="replace")
    m = re.search(r"----- OCCUPANT INJURY -----\n(.*)\n", text)
    return m.group(1).split("|")[-1].strip() if m else ""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--raw", type=Path, required=True, help="folder with bNNNNN.006 and bNNNNN.EV5 of each test")
    args = ap.parse_args()
    groups: dict[tuple[str, str], list[dict]] = {}
    print("test    level  mode       M_fail  rot_fail  rot@5  rot@10  5-10   injury")
    for test, (level, mode) in TESTS.items():
        rot, mom = read_curve(args.raw / f"{test}.006", test in SWAPPED)
        r = reduce(rot, mom)
        fmt = lambda v: "  -  " if v is None else f"{v:5.2f}"  # noqa: E731
        note = LEFT_OUT.get(test, "")
        print(f"{test}  {level}  {mode:9s} {r['failure_moment']:6.2f}  {r['failure_rotation']:7.2f}  {fmt(r[5.0])}  "
              f"{fmt(r[10.0])}  {fmt(r['increment'])}  {injury(args.raw / f'{test}.EV5')}{'  LEFT OUT: ' + note if note else ''}")
        if not note:
            groups.setdefault((level, mode), []).append(r)
    print()
    for (level, mode), rs in groups.items():
        line = [f"{level} {mode:9s}"]
        for key in ("failure_moment", "failure_rotation", *THRESHOLDS, "increment"):
            v = np.array([r[key] for r in rs if r[key] is not None])
            line.append(f"{key}: {v.mean():.3f} +- {v.std(ddof=1):.3f} (n {len(v)})")
        print("; ".join(line))


if __name__ == "__main__":
    main()
