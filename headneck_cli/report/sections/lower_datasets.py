"""Report section: every independent lower-cervical dataset side by side with the model, level by level.

Several in vitro studies measure the same level and motion (Panjabi 2001, Winkelstein & Myers 2000, the 2007
uncinatectomy study; Nightingale 2007's C4-C5 / C6-C7 as calibration), on different specimens, set-ups and loads.
This table puts their values and the model's for one level and motion on adjacent rows, so the spread between studies
can be read against the model's distance from each. Reads the comparisons of spine.json and segments.json (the
points the protocols already scored); never re-runs physics. Curves contribute their end points only (the largest
load on each side). None when neither file is there.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

FILES = ("spine.json", "segments.json")
LEVELS = ("C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7", "C7-T1")
MOTION = {"flexion": "flexion", "extension": "extension", "flexion_extension": None, "lateral_bending": "lateral bending",
          "axial_rotation": "axial rotation"}
ROLES = ("validation", "calibration")


def _motion(mode: str, quantity: str, x: float) -> str | None:
    """One row label per motion: signed curves split into flexion (+) / extension (-); ranges keep their mode."""
    if quantity == "rom":
        return f"{(MOTION.get(mode) or 'flexion-extension')} range"
    if mode == "flexion_extension":
        return "flexion" if x > 0 else "extension"
    return MOTION.get(mode)


def _ends(points: list[dict]) -> list[dict]:
    """The scored points at the largest load on each side of a curve (all points of a single-point series)."""
    out = []
    for side in (1, -1):
        pts = [p for p in points if p.get("model") is not None and p.get("ref_mean") is not None and side * p["x"] > 0]
        if pts:
            out.append(max(pts, key=lambda p: abs(p["x"])))
    return out


def rows(comparisons: list[dict]) -> list[dict]:
    out = []
    for c in comparisons:
        if c.get("level") not in LEVELS or c.get("role") not in ROLES or c.get("quantity") not in ("rotation", "rom"):
            continue
        for p in _ends(c.get("points", [])):
            motion = _motion(c["mode"], c["quantity"], p["x"])
            if motion is None:
                continue
            ref, model = abs(math.degrees(p["ref_mean"])), abs(math.degrees(p["model"]))
            sd = p.get("ref_sd")
            lo, hi = p.get("ref_lower"), p.get("ref_upper")
            if sd is not None:
                band = f"± {math.degrees(sd):.2f}"
            elif lo is not None and hi is not None:
                band = f"[{abs(math.degrees(lo)):.2f}, {abs(math.degrees(hi)):.2f}]"
            else:
                band = ""
            out.append({"level": c["level"], "motion": motion, "dataset": c["dataset"], "role": c["role"],
                        "side": p.get("label") or "", "load": f"{abs(p['x']):.2f}", "ref": f"{ref:.2f}", "band": band,
                        "model": f"{model:.2f}", "ratio": f"{100 * model / ref:.0f}" if ref > 0 else "–",
                        # z of the magnitudes: > 0 is more motion than the data on either side
                        "z": "" if p.get("z") is None else f"{math.copysign(1.0, p['ref_mean']) * p['z']:+.2f}"})
    order = {lv: i for i, lv in enumerate(LEVELS)}
    out.sort(key=lambda r: (order[r["level"]], r["motion"], float(r["load"]), r["dataset"]))
    return out


def build(results_dir: Path, figure_dir: Path | None = None) -> dict | None:
    comparisons, files = [], []
    for name in FILES:
        path = Path(results_dir) / name
        if path.is_file():
            comparisons += json.loads(path.read_text(encoding="utf-8")).get("comparisons", [])
            files.append(name)
    if not files:
        return None
    table = rows(comparisons)
    return {"files": files, "rows": table, "datasets": sorted({r["dataset"] for r in table})} if table else None
