"""Protocol `strength` (seed 7.4, 7.5; result 8.5, Table 6): isometric moment-generating capacity about T1.

Bodies held in the initial posture (no lock needed: the posture is set, kinematics computed once). Each muscle
group is maximally activated (activation 1) and its Virtual Muscle state is taken at its exact isometric steady state
at the fixed path length (tendon force = contractile force, `initial_state`); the tendon tensions are mapped to
generalised forces through the tendon Jacobians, and the net wrench the muscles exert on the free bodies C7..C0 is
resolved about T1's origin in T1's frame (= global). Groups add linearly because the posture is fixed.

Directions (seed 7.5): extension (-y) and flexion (+y) with both sides active; axial rotation and lateral bending
with the LEFT side only: left lateral bending (-x, seed label -LB) and axial rotation to the right (-z, seed label
-AR; the left sternocleidomastoid and trapezius turn the head to the right), the larger of the two senses being
reported for AR. A direction's capacity is the sum of the groups' positive contributions along it (a maximal effort
recruits the groups that help); `group_shares` are each group's fraction of that sum.
"""

from __future__ import annotations

import numpy as np

from headneck_cli.build import build
from headneck_cli.forces import PassiveForces
from headneck_cli.results import CaseSolver, StrengthResult

SEED_GROUPS = {  # seed 8.5 share labels -> our groups
    "Semispinalis capitis and cervicis": ["semispinalis_capitis", "semispinalis_cervicis"],
    "Multifidus": ["multifidus"],
    "Levator scapulae": ["levator_scapulae"],
    "Longissimus, Splenius and Trapezius (together)": ["longissimus_capitis", "longissimus_cervicis", "splenius_capitis",
                                                       "splenius_cervicis", "trapezius"],
    "Sternocleidomastoid": ["sternomastoid", "cleidomastoid", "cleido_occipital"],
    "Scalenus (three muscles)": ["scalenus_anterior", "scalenus_medius", "scalenus_posterior"],
    "Scalenus": ["scalenus_anterior", "scalenus_medius", "scalenus_posterior"],
    "Longus colli": ["longus_colli"],
    "Trapezius": ["trapezius"],
}
DIRECTIONS = {"extension": (np.array([0.0, -1.0, 0.0]), "both"), "flexion": (np.array([0.0, 1.0, 0.0]), "both"),
              "lateral_bending": (np.array([-1.0, 0.0, 0.0]), "L"), "axial_rotation": (np.array([0.0, 0.0, -1.0]), "L")}


def muscle_wrench_about_t1(c, data, forces: PassiveForces, tension: np.ndarray) -> np.ndarray:
    """Net moment (N m, global = T1 frame) about T1's origin of muscle tensions on the free bodies."""
    qfrc = np.zeros(c.model.nv)
    t = np.zeros(c.model.ntendon)
    t[c.muscle_tendon] = tension
    qfrc += forces.tendon_forces(data, t)
    moment = np.zeros(3)
    xm = data.xmat.reshape(-1, 3, 3)
    for b, a in enumerate(forces.dof_adr):
        if a < 0:
            continue
        f, m_loc = qfrc[a:a + 3], qfrc[a + 3:a + 6]
        moment += xm[b] @ m_loc + np.cross(data.xpos[b], f)  # origin of T1 = global origin
    return moment


def group_moments(spec, specific_tension: float = 50.0):
    """Per group and side: moment vector (N m) about T1 at maximal activation; plus the per-element tensions."""
    import mujoco

    from headneck_cli.elements.muscle import initial_state, musculotendon_force, params_from_spec
    from headneck_cli.specs.fields import si

    c = build(spec, gravity=(0.0, 0.0, 0.0))
    d = mujoco.MjData(c.model)
    mujoco.mj_fwdPosition(c.model, d)
    forces = PassiveForces(c)
    length = d.ten_length[c.muscle_tendon].copy()
    l0 = np.array([si(m.optimal_fascicle_length, "length") for m in c.muscles])
    l0t = 1.05 * (length - l0)  # seed 6.3: L0T = 1.05 x tendon slack, slack = neutral path length - L0
    params = params_from_spec(spec.muscle_groups, c.muscles, l0t, specific_tension_pa=specific_tension * 1e4)
    state = initial_state(params, length, activation=1.0)
    tension = musculotendon_force(params, state, length)
    out = {}
    for g in spec.muscle_groups:
        for side in ("L", "R"):
            sel = np.array([m.group == g.name and m.side == side for m in c.muscles])
            out[(g.name, side)] = muscle_wrench_about_t1(c, d, forces, np.where(sel, tension, 0.0))
    return out, tension, params, c


def capacities(gm: dict) -> tuple[dict[str, float], dict[str, dict[str, float]], dict[str, dict[str, float]]]:
    moments, shares, signed = {}, {}, {}
    groups = sorted({g for g, _ in gm})
    for name, (axis, sides) in DIRECTIONS.items():
        use = ("L", "R") if sides == "both" else ("L",)
        best = None
        for sense in ((1.0,) if name != "axial_rotation" else (1.0, -1.0)):
            contrib = {g: float(sum(gm[(g, s)] @ (sense * axis) for s in use)) for g in groups}
            total = sum(v for v in contrib.values() if v > 0)
            if best is None or total > best[0]:
                best = (total, contrib, sense)
        total, contrib, sense = best
        moments[name] = total
        shares[name] = {g: (max(v, 0.0) / total if total > 0 else 0.0) for g, v in contrib.items()}
        signed[name] = {"sense": sense, **contrib}
    return moments, shares, signed


def run(spec, corridors, progress=lambda msg: None, specific_tension: float = 50.0):
    from headneck_cli.errors import HeadneckError
    from headneck_cli.protocols import versions
    from headneck_cli.scoring import compare_values, score_comparisons

    if not (specific_tension > 0 and np.isfinite(specific_tension)):
        raise HeadneckError(f"must be a positive number of N/cm^2, got {specific_tension}", field="--specific-tension")
    progress("isometric steady state of 138 elements")
    gm, tension, params, c = group_moments(spec, specific_tension)
    if not np.all(np.isfinite(tension)):
        raise HeadneckError("non-finite muscle force", field="muscles")
    moments, shares, signed = capacities(gm)

    comparisons = []
    for ds in ("strength_table6",):
        cs = corridors.get(ds)
        for s in (cs.series if cs else []):
            model = {p.label: moments[p.label] for p in s.scored_points() if p.label in moments}
            if model:
                comparisons.append(compare_values(model, s, case=f"strength {specific_tension:g} N/cm^2", level="about T1"))
    seed = corridors.get("seed_model_results")
    if seed is not None:
        s = seed.get("strength_total")
        comparisons.append(compare_values({p.label: moments[p.label] for p in s.scored_points()}, s, case="strength", level="about T1"))
        for direction in ("extension", "flexion", "axial_rotation", "lateral_bending"):
            s = seed.get(f"strength_shares_{direction}")
            model = {p.label: sum(shares[direction][g] for g in SEED_GROUPS[p.label]) for p in s.scored_points()}
            comparisons.append(compare_values(model, s, case="strength", level="about T1"))
    notes = [
        f"Specific tension {specific_tension:g} N/cm^2 (seed 8.5 used 50; Table 4 gives 31.8). It scales every moment "
        "linearly and leaves the shares unchanged; it is a user option, not fitted.",
        "Muscle attachments are reconstructions from open anatomy data (Barrett 2016 slips, merge rules in muscles.yaml), "
        "not the seed's (unpublished) coordinates.",
        "Table 6 values are as quoted by the seed (secondary; the men/women split of the printed cells is an "
        "interpretation), so all strength comparisons are soft.",
        "Isometric steady state computed exactly (tendon force = contractile force at activation 1, V = 0) instead of "
        "integrating the activation dynamics to rest; tests check that integrating reaches the same force.",
    ]
    f0 = params.f0
    extra = {"signed_group_contributions_Nm": signed, "sum_F0_N": float(f0.sum()),
             "sum_tension_N": float(tension.sum()), "elements": len(c.muscles),
             "group_side_moment_Nm": {f"{g} {s}": [float(v) for v in m] for (g, s), m in sorted(gm.items())}}
    return StrengthResult(
        protocol="strength", spec_hash=spec.spec_hash, spec_dir=spec.spec_dir, versions=versions(), notes=notes,
        solver=[CaseSolver(case="isometric steady state", converged=True, residual=0.0, iterations=0)],
        comparisons=comparisons, scores=score_comparisons(comparisons), extra=extra,
        specific_tension_N_per_cm2=specific_tension, moments_Nm=moments, group_shares=shares,
    )
