"""Injury read-outs of an impact run (issue 11): Nij at the occipital condyles, NIC for rear impacts, and the
failure ratio of every ligament and disc.

Nij (Eppinger et al. 2000; FMVSS 208 S6.6): Nij(t) = Fz/Fzc + My/Myc with Fz the axial upper-neck force (tension
> 0) and My the moment about y at the occipital condyles (flexion > 0); intercepts of the Hybrid III **50th
percentile male** (in-position): tension 6806 N, compression 6160 N, flexion 310 N m, extension 135 N m. They
belong to that dummy, not to a human neck model: read them as a scale. FMVSS filters loads at CFC 600; the model's
1 ms samples are used unfiltered.

NIC (Bostrom et al. 1996): NIC(t) = 0.2 a_rel(t) + v_rel(t)^2 with a_rel = a_x(T1) - a_x(head at the occipital
condyles) in the T1 frame and v_rel its time integral (from t = 0, at rest); NIC_max is taken over the retraction
phase, from 0 to the time of the largest head-T1 retraction within the run. Proposed tolerance 15 m^2/s^2.
"""

from __future__ import annotations

import numpy as np

NIJ_CRITICAL = {"tension_N": 6806.0, "compression_N": 6160.0, "flexion_Nm": 310.0, "extension_Nm": 135.0}
NIJ_SOURCE = ("Eppinger et al. 2000 / FMVSS 208 S6.6 (eppinger2000), Hybrid III 50th percentile male, in-position; "
              "quoted, SECONDARY")
NIC_TOLERANCE = 15.0  # m^2/s^2, Bostrom et al. 1996 (bostrom1996), quoted, SECONDARY


def nij(t: np.ndarray, fz: np.ndarray, my: np.ndarray) -> dict:
    """Peak of each Nij mode (NTE, NTF, NCE, NCF) and its time, and the overall peak."""
    fzc = np.where(fz >= 0, NIJ_CRITICAL["tension_N"], NIJ_CRITICAL["compression_N"])
    myc = np.where(my >= 0, NIJ_CRITICAL["flexion_Nm"], NIJ_CRITICAL["extension_Nm"])
    n = np.abs(fz) / fzc + np.abs(my) / myc
    modes = {"NTE": (fz >= 0) & (my < 0), "NTF": (fz >= 0) & (my >= 0), "NCE": (fz < 0) & (my < 0),
             "NCF": (fz < 0) & (my >= 0)}
    out = {}
    for k, sel in modes.items():
        if sel.any():
            i = int(np.argmax(np.where(sel, n, -1.0)))
            out[k] = {"value": float(n[i]), "time_s": float(t[i])}
        else:
            out[k] = {"value": 0.0, "time_s": None}
    i = int(np.argmax(n))
    out["max"] = {"value": float(n[i]), "time_s": float(t[i]), "mode": next(k for k, s in modes.items() if s[i])}
    out["peak_tension_N"] = float(max(fz.max(), 0.0))
    out["peak_compression_N"] = float(max(-fz.min(), 0.0))
    out["peak_flexion_Nm"] = float(max(my.max(), 0.0))
    out["peak_extension_Nm"] = float(max(-my.min(), 0.0))
    out["critical_values"] = dict(NIJ_CRITICAL)
    out["source"] = NIJ_SOURCE
    return out


def nic(t: np.ndarray, a_rel_x: np.ndarray, retraction_x: np.ndarray) -> dict:
    """NIC_max over 0 .. time of the largest retraction (most negative head-T1 x)."""
    v = np.concatenate([[0.0], np.cumsum(0.5 * (a_rel_x[1:] + a_rel_x[:-1]) * np.diff(t))])
    n = 0.2 * a_rel_x + v ** 2
    end = int(np.argmin(retraction_x))
    end = max(end, 1)
    i = int(np.argmax(n[:end + 1]))
    return {"NIC_max_m2_s2": float(n[i]), "time_s": float(t[i]), "window_s": [float(t[0]), float(t[end])],
            "tolerance_m2_s2": NIC_TOLERANCE, "exceeds_tolerance": bool(n[i] > NIC_TOLERANCE),
            "definition": "NIC = 0.2 a_rel + v_rel^2, a_rel = a_x(T1) - a_x(occipital condyles) in the T1 frame; "
                          "max from 0 to the largest head-T1 retraction", "source": "Bostrom et al. 1996 (bostrom1996), quoted, SECONDARY"}


def element_failure(t: np.ndarray, ligaments, law, force: np.ndarray, stretch: np.ndarray) -> list[dict]:
    """Per ligament: peak force (damping included), peak stretch, failure ratio = peak stretch / d_fail and failed =
    ratio >= 1, with d_fail the ligament law's failure deflection (elements/ligament.py `LigamentLaw`: the spec's
    failure deflection, or where it gives only a failure force, the deflection at which the curve reaches it), the
    criterion of the law itself and of the static per-element results (solve/sharing.py). Null without a failure
    value. The run carries the law's failure history (PassiveForces.carry_history): past d_fail a ligament's force
    falls along the law's drop, as in the static protocols."""
    r_all = failure_ratio_series(law, stretch)
    rows = []
    for j, lg in enumerate(ligaments):
        r = None if np.all(np.isnan(r_all[:, j])) else r_all[:, j]
        i = int(np.argmax(r)) if r is not None else int(np.argmax(force[:, j]))
        rows.append({"element": lg.name, "family": "ligament", "type": lg.type, "level": lg.level,
                     "peak_force_N": float(force[:, j].max()), "peak_stretch_m": float(stretch[:, j].max()),
                     "failure_ratio": None if r is None else float(r[i]), "time_s": float(t[i]),
                     "failed": bool(r is not None and r[i] >= 1.0),
                     "criterion": "stretch / d_fail (the ligament law's failure deflection)" if r is not None
                     else "no failure value in the spec"})
    return rows


def failure_ratio_series(law, stretch: np.ndarray) -> np.ndarray:
    """(n_samples, n_ligaments) stretch / the law's failure deflection over time (NaN where the spec gives no
    failure value: d_fail = inf)."""
    d_fail = np.asarray(law.failure_deflection, dtype=float)
    with np.errstate(invalid="ignore"):
        return np.where(np.isfinite(d_fail), stretch / np.where(np.isfinite(d_fail), d_fail, 1.0), np.nan)


def disc_failure(discs, coord: np.ndarray) -> list[dict]:
    """Discs: the spec states no failure criterion, so the ratio is null; peak bushing motions are reported."""
    rows = []
    for k, dsc in enumerate(discs):
        c = coord[:, k]
        rows.append({"element": f"disc {dsc.upper}-{dsc.lower}", "family": "disc", "type": "disc",
                     "level": f"{dsc.upper}-{dsc.lower}", "peak_shear_m": float(np.abs(c[:, :2]).max()),
                     "peak_axial_m": float(np.abs(c[:, 2]).max()), "peak_FLX_rad": float(c[:, 3].max()),
                     "peak_EXT_rad": float(-c[:, 3].min()), "failure_ratio": None, "failed": False,
                     "criterion": "no disc failure criterion in the spec (none in the open sources)"})
    return rows
