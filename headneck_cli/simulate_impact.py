"""`headneck simulate impact --pulse FILE.csv`: the full model under a user's own T1 pulse (issue 11).

Pulse file (UTF-8 CSV, one header row; lines starting with '#' are comments). Model frame: x forward, y left,
z up; SI units; time from 0 (before the first row and after the last the pulse is over). Two forms, told apart
by the header:

* acceleration — ``time_s,ax_m_s2,ay_m_s2,az_m_s2``: T1's translational acceleration; T1 does not rotate. Applied
  as the uniform inertial field gravity - a_T1(t) in the T1 frame (exact for a translating T1).
* kinematics — ``time_s,x_m,z_m,rot_y_rad`` with optional ``ax_m_s2`` (acceleration of the frame the motion is
  given in, e.g. a sled, along x; 0 if absent): T1's displacement and rotation about y (+ flexion) relative to
  that frame, prescribed through driven T1 joints (positions splined, rates from the spline).

Bad files exit 2 naming the row (1 = first data row) and column; nothing is written. Output: ``impact.json``
(peaks, Nij, NIC with its window, ligament failure ratios) and ``impact_histories.npz`` (1 ms samples, the keys
of headneck_cli.impact's recorder) in the results folder.
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

ACC_COLUMNS = ["time_s", "ax_m_s2", "ay_m_s2", "az_m_s2"]
KIN_COLUMNS = ["time_s", "x_m", "z_m", "rot_y_rad"]
MAX_DURATION = 2.0  # s


def read_pulse(path: Path):
    """Parse and check a pulse file -> T1Motion (raises HeadneckError naming row and column)."""
    import numpy as np

    from headneck_cli.errors import HeadneckError
    from headneck_cli.impact import T1Motion

    f = str(path)
    try:
        with open(path, encoding="utf-8") as fh:
            lines = [ln for ln in fh if ln.strip() and not ln.lstrip().startswith("#")]
    except (OSError, UnicodeDecodeError) as exc:
        raise HeadneckError(f"cannot read the pulse file ({getattr(exc, 'strerror', None) or exc})", file=f) from None
    rows = list(csv.reader(lines))
    if not rows:
        raise HeadneckError("empty pulse file (no header row)", file=f)
    head = [h.strip() for h in rows[0]]
    if head == ACC_COLUMNS:
        kind = "acceleration"
    elif head[:4] == KIN_COLUMNS and head[4:] in ([], ["ax_m_s2"]):
        kind = "kinematics"
    else:
        raise HeadneckError(f"header must be {','.join(ACC_COLUMNS)} or {','.join(KIN_COLUMNS)}[,ax_m_s2]; got "
                            f"{','.join(head)}", file=f, field="header")
    body = rows[1:]
    if len(body) < 2:
        raise HeadneckError(f"needs at least 2 data rows, got {len(body)}", file=f)
    vals = np.zeros((len(body), len(head)))
    for i, r in enumerate(body, start=1):
        if len(r) != len(head):
            raise HeadneckError(f"row {i}: {len(r)} cells, the header has {len(head)}", file=f, field=f"row {i}")
        for j, (name, cell) in enumerate(zip(head, r)):
            try:
                v = float(cell)
            except ValueError:
                raise HeadneckError(f"row {i}, column {name}: not a number ({cell.strip()!r})", file=f,
                                    field=f"row {i}.{name}") from None
            if not math.isfinite(v):
                raise HeadneckError(f"row {i}, column {name}: not finite ({cell.strip()!r})", file=f, field=f"row {i}.{name}")
            vals[i - 1, j] = v
    t = vals[:, 0]
    if t[0] < 0:
        raise HeadneckError(f"row 1, column time_s: time must start at >= 0 s, got {t[0]:g}", file=f, field="row 1.time_s")
    bad = np.nonzero(np.diff(t) <= 0)[0]
    if len(bad):
        i = int(bad[0]) + 2
        raise HeadneckError(f"row {i}, column time_s: times must increase ({t[i - 2]:g} then {t[i - 1]:g})", file=f,
                            field=f"row {i}.time_s")
    if kind == "acceleration":
        return T1Motion(t, vals[:, 1:4], description=f"user pulse {path.name}: T1 acceleration"), kind
    acc = np.zeros((len(t), 3))
    if len(head) == 5:
        acc[:, 0] = vals[:, 4]
    return T1Motion(t, acc, disp_x=vals[:, 1], disp_z=vals[:, 2], rot_y=vals[:, 3],
                    description=f"user pulse {path.name}: T1 x/z displacement and y rotation"), kind


def simulate_impact(spec_dir, pulse: Path, out_dir_fn, activation: str = "passive", reflex_ms: float = 57.5,
                    duration: float | None = None) -> dict:
    import numpy as np

    from headneck_cli.errors import HeadneckError
    from headneck_cli.impact import ImpactRun
    from headneck_cli.injury import disc_failure, element_failure, nic, nij
    from headneck_cli.muscles import Activation
    from headneck_cli.protocols import versions
    from headneck_cli.protocols.impacts import MUSCLE_PATHS, REFLEX_LEVEL, _peaks
    from headneck_cli.specs.loader import load_spec

    if activation not in ("passive", "reflex"):
        raise HeadneckError(f"must be passive or reflex, got {activation!r}", field="--activation")
    if not (reflex_ms >= 0 and math.isfinite(reflex_ms)):
        raise HeadneckError(f"must be >= 0 ms, got {reflex_ms}", field="--reflex-ms")
    motion, kind = read_pulse(pulse)
    span = float(motion.t[-1])
    duration = span if duration is None else duration
    if not (0.0 < duration <= MAX_DURATION):
        raise HeadneckError(f"must lie in (0, {MAX_DURATION:g}] s, got {duration:g}", field="--duration")
    spec = load_spec(spec_dir)
    acts = {}
    if activation == "reflex":
        if not spec.muscles:
            raise HeadneckError("the spec has no muscles to activate", field="--activation")
        acts = {g.name: Activation(REFLEX_LEVEL, reflex_ms * 1e-3) for g in spec.muscle_groups}
    out_dir = out_dir_fn()
    r = ImpactRun(spec, motion, f"user pulse {pulse.name}", acts, muscle_paths=MUSCLE_PATHS)
    out = r.run(duration)
    t = out["time"]
    inj = {"Nij": nij(t, out["upper_neck_force"][:, 2], out["upper_neck_moment"][:, 1]),
           "NIC": nic(t, out["frame_acc"][:, 0] - out["oc_acc_T1"][:, 0], out["head_T1_disp"][:, 0]),
           "ligaments": element_failure(t, r.c.ligaments, r.c.lig_law, out["lig_force"], out["lig_stretch"]),
           "discs": disc_failure(r.c.discs, out["disc_coord"])}
    if kind == "kinematics":
        inj["NIC"]["note"] = "a_rel uses the frame's acceleration as T1's (T1's own motion in the frame is not added)"
    data = {"protocol": "simulate impact", "spec_hash": spec.spec_hash, "versions": versions(), "pulse_file": pulse.name,
            "pulse_kind": kind, "duration_s": duration, "timestep_s": float(r.c.model.opt.timestep),
            "activation": ({"groups": "all", "level": REFLEX_LEVEL, "onset_delay_s": reflex_ms * 1e-3}
                           if acts else {"groups": "none (passive)"}),
            "peaks": _peaks(out), "injury": inj, "ligament_names": [lg.name for lg in r.c.ligaments],
            "histories_file": "impact_histories.npz"}
    npz, js = out_dir / "impact_histories.npz", out_dir / "impact.json"  # out_dir is staged by the caller
    with open(npz, "wb") as fh:
        np.savez_compressed(fh, **out)
    js.write_text(json.dumps(data, indent=1) + "\n")
    return {"file": str(js), "nij": inj["Nij"]["max"]["value"], "head_FLX_deg": data["peaks"]["head_rot_FLX_deg"],
            "max_failure_ratio": max((e["failure_ratio"] for e in inj["ligaments"] if e["failure_ratio"] is not None), default=None)}
