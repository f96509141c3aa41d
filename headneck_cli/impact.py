"""Dynamic impact runs (issue 11): prescribed T1 motion, the full model stepped with the soft-tissue forces and the
Virtual Muscle loop, outputs sampled every millisecond.

Prescription (DESIGN.md section 4). The model is written in a *reference frame* that translates without rotating
(the sled, or T1 itself): the frame's acceleration a_F(t) acts on every body as a uniform inertial field, applied
as gravity - a_F(t) each step (exact for a translating frame). When T1 also moves in that frame (NBDL: x/z
displacement and y rotation relative to the sled), T1 gets driven joints (slide x, slide z, hinge y at its origin,
heavy armature) whose position and velocity are set from the prescribed motion before every step; T1 is the base,
the moving bodies are free bodies joined to it only by forces, so their inertial loads are real (nothing is
teleported with T1). Inertial accelerations reported = frame accelerations + a_F.

Loads (Newton-Euler, exact for any mix of elements): upper neck = the wrench the head exerts on the neck at the
occipital condyles (midpoint of the two atlanto-occipital contact points at neutral, fixed in C0), in the head
frame; lower neck = the wrench C7 and everything above exert on T1 at the C7-T1 disc centre, in the T1 frame.
Signs: Fz > 0 tension, My > 0 flexion, Mx > 0 right lateral bending (seed Fig. 14 labels).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from headneck_cli.errors import HeadneckError

SAMPLE_DT = 1e-3  # s, output sampling
T1_ARMATURE = 1e3  # kg and kg m^2 on the driven T1 joints: T1 is not moved by the neck within a step
PENETRATION_LIMIT = 1e-3  # m: a contact deeper than this is tunnelling (dynamic contacts give ~1 um at 500 N)
MUSCLE_EVERY = 10  # physics steps per Virtual Muscle update (headneck_cli.muscles default; 0.5 ms at dt 0.05 ms)
LEVELS = ("C0-C1", "C1-C2", "C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7", "C7-T1")


@dataclass
class T1Motion:
    """Prescribed T1 motion. t (s); frame_acc (n,3) m/s^2 the reference frame's acceleration; optionally T1's
    x, z displacement (m) and y rotation (rad) in that frame (then T1 is driven)."""

    t: np.ndarray
    frame_acc: np.ndarray
    disp_x: np.ndarray | None = None
    disp_z: np.ndarray | None = None
    rot_y: np.ndarray | None = None
    description: str = ""
    _splines: list = field(default_factory=list, repr=False)

    @property
    def driven(self) -> bool:
        return self.disp_x is not None or self.disp_z is not None or self.rot_y is not None

    def __post_init__(self):
        from scipy.interpolate import CubicSpline

        self.t = np.asarray(self.t, float)
        self.frame_acc = np.asarray(self.frame_acc, float).reshape(len(self.t), 3)
        if self.driven:
            zero = np.zeros_like(self.t)
            self._splines = [CubicSpline(self.t, v if v is not None else zero)
                             for v in (self.disp_x, self.disp_z, self.rot_y)]

    def acc(self, t: float) -> np.ndarray:
        """Frame acceleration at t (linear interpolation; 0 outside the given time span: the pulse is over)."""
        return np.array([np.interp(t, self.t, self.frame_acc[:, k], left=0.0, right=0.0) for k in range(3)])

    def acc_series(self, t: np.ndarray) -> np.ndarray:
        """`acc` at many times at once."""
        t = np.asarray(t, float)
        return np.stack([np.interp(t, self.t, self.frame_acc[:, k], left=0.0, right=0.0) for k in range(3)], axis=1)

    def pose_series(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """T1's prescribed (x, z, rot_y) and their rates at the times t: (n,3), (n,3); held at the last value (rates
        0) beyond the given span."""
        t = np.asarray(t, float)
        tc = np.clip(t, self.t[0], self.t[-1])
        q = np.stack([s(tc) for s in self._splines], axis=1)
        v = np.stack([s(tc, 1) for s in self._splines], axis=1)
        v[t > self.t[-1]] = 0.0
        return q, v


def compile_impact(spec, driven: bool, include_muscles: bool = True, ligament_tendons: bool = True):
    """Compiled model (dynamic contacts, gravity -z) with driven T1 joints when `driven`; without `ligament_tendons`
    the ligaments are site paths only (evaluated in the native kernel instead of as MuJoCo tendons)."""
    import mujoco

    from headneck_cli.build import build

    c = build(spec, gravity=(0.0, 0.0, -9.81), contact_mode="dynamic", include_muscles=include_muscles,
              ligament_tendons=ligament_tendons)
    if not driven:
        return _euler_if_equivalent(c)
    r0 = c.rot0[c.fixed]
    ax = [r0.T @ e for e in np.eye(3)]
    joints = (f'<joint name="T1_drive_x" type="slide" axis="{ax[0][0]:.9g} {ax[0][1]:.9g} {ax[0][2]:.9g}" armature="{T1_ARMATURE:g}"/>'
              f'<joint name="T1_drive_z" type="slide" axis="{ax[2][0]:.9g} {ax[2][1]:.9g} {ax[2][2]:.9g}" armature="{T1_ARMATURE:g}"/>'
              f'<joint name="T1_drive_ry" type="hinge" axis="{ax[1][0]:.9g} {ax[1][1]:.9g} {ax[1][2]:.9g}" armature="{T1_ARMATURE:g}"/>')
    lines = c.xml.split("\n")
    head = f'<body name="{c.fixed}" '
    idx = [i for i, ln in enumerate(lines) if ln.startswith(head)]
    if len(idx) != 1:
        raise HeadneckError(f"cannot find the base body {c.fixed!r} in the compiled MJCF", field="model")
    lines.insert(idx[0] + 1, joints)
    xml = "\n".join(lines)
    model = mujoco.MjModel.from_xml_string(xml)
    return _euler_if_equivalent(dataclasses.replace(c, model=model, xml=xml))


def _euler_if_equivalent(c):
    """MuJoCo's Euler integrator instead of implicitfast when the model has no native damping and no actuators:
    every soft-tissue force (its damping included) is qfrc_applied, so implicitfast's implicit matrix
    M - dt dqfrc/dqvel is M itself and both integrators take the same step (up to round-off, which the contacts
    amplify: NBDL 1635 peaks within 0.07 %); Euler skips assembling and factorising it (~3 of ~27 us per step)."""
    import mujoco

    m = c.model
    if not (np.any(m.dof_damping) or np.any(m.tendon_damping) or m.nu):
        m.opt.integrator = mujoco.mjtIntegrator.mjINT_EULER
    return c


def condyle_point(c) -> np.ndarray:
    """Occipital condyle point in C0's frame: midpoint of the lowest points of the two atlanto-occipital condyle
    spheres of the spec (their centres minus one radius along global z, at neutral)."""
    from headneck_cli.specs.fields import si

    pts = []
    for p in c.spec.contacts:
        if p.kind == "atlanto_occipital" and p.convex is not None and p.convex.body == "C0":
            ctr = np.array(si(p.convex.centre, "length"))
            pts.append(ctr - np.array([0.0, 0.0, si(p.convex.radius, "length")]))
    if not pts:
        raise HeadneckError("the spec has no atlanto-occipital condyle contacts to locate the occipital condyles",
                            field="contacts")
    g = np.mean(pts, axis=0)
    return c.rot0["C0"].T @ (g - c.origin["C0"])


class ImpactRun:
    """One case: compile, step, sample. `activation`: {group: Activation} (empty = passive muscles)."""

    def __init__(self, spec, motion: T1Motion, case: str, activation=None, with_muscles: bool = True,
                 muscle_paths: str = "every_step", compiled: dict | None = None):
        """`muscle_paths`: "every_step" = muscle tendons are part of the stepped MuJoCo model (paths, moment arms
        every step, the tension held between Virtual Muscle updates); "update_rate" = the stepped model has no
        muscle tendons and a second MjData of the model with muscles evaluates the paths only at the muscle update
        rate (every MUSCLE_EVERY steps), the muscles' generalised force being held in between (benchmark: faster,
        peaks within the dt study's tolerance; see benchmarks/bench_impacts.py). With the native kernel the paths
        are evaluated there (native/paths.c, equal to MuJoCo's tendons to round-off) from the stepped data; the
        second MjData then only gives the starting lengths. `compiled`: a dict the caller keeps across runs of one
        spec, reusing the compiled models of runs with the same T1 drive (a run changes only the gravity option,
        which every step sets again)."""
        if muscle_paths not in ("every_step", "update_rate"):
            raise ValueError(f"muscle_paths must be every_step or update_rate, got {muscle_paths!r}")
        self.spec, self.motion, self.case = spec, motion, case
        self.fast = muscle_paths == "update_rate" and with_muscles
        def compiled_model(muscles: bool, ligament_tendons: bool = True):
            if compiled is None:
                return compile_impact(spec, motion.driven, include_muscles=muscles, ligament_tendons=ligament_tendons)
            key = (spec.spec_hash, motion.driven, muscles, ligament_tendons)
            if key not in compiled:
                compiled[key] = compile_impact(spec, motion.driven, include_muscles=muscles,
                                               ligament_tendons=ligament_tendons)
            return compiled[key]

        from headneck_cli import native

        # the stepped model of the fast form: no muscle tendons and, with the native kernel, no ligament tendons
        # either (their site paths in the kernel: MuJoCo's tendons cost about a third of a step)
        paths_only = self.fast and native.library() is not None and native.mujoco_steps() is not None
        self.c = compiled_model(with_muscles and not self.fast, ligament_tendons=not paths_only)
        self.c_mus = compiled_model(True) if self.fast else self.c
        self.activation = activation or {}
        self.native_loop = True  # False: every step in the Python loop (reference for the native loop's test)
        self.native_paths = True  # False: update_rate paths from MuJoCo's tendons in a second MjData (reference)
        self.with_muscles = with_muscles and bool(self.c_mus.muscles)

    def run(self, duration: float, progress=lambda msg: None) -> dict[str, np.ndarray]:
        import mujoco

        from headneck_cli.muscles import MuscleSystem
        from headneck_cli.solve.dynamic import Simulation

        c, motion = self.c, self.motion
        m = c.model
        sim = Simulation(c)
        d = sim.data
        g0 = np.array([0.0, 0.0, -9.81])
        drive_q = drive_v = None
        if motion.driven:
            jid = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n) for n in ("T1_drive_x", "T1_drive_z", "T1_drive_ry")]
            drive_q = np.array([m.jnt_qposadr[j] for j in jid])
            drive_v = np.array([m.jnt_dofadr[j] for j in jid])
        mujoco.mj_fwdPosition(m, d)
        dt = m.opt.timestep
        mus = d2 = f2 = paths = None
        ext = sim.external
        if self.with_muscles and not self.fast:
            sim.muscles = mus = MuscleSystem.create(c, d, self.activation, update_every=MUSCLE_EVERY)
        elif self.with_muscles:
            from headneck_cli.forces import PassiveForces

            m2 = self.c_mus.model
            m2.opt.timestep = dt
            d2 = mujoco.MjData(m2)
            mujoco.mj_fwdPosition(m2, d2)
            mus = MuscleSystem.create(self.c_mus, d2, self.activation, update_every=1)
            f2 = PassiveForces(self.c_mus)
            tid2 = self.c_mus.muscle_tendon
            full = np.zeros(m2.ntendon)
            from headneck_cli.native.paths import MusclePaths

            paths = MusclePaths.create(self.c_mus, c, sim.forces) if self.native_paths else None
        per = max(1, int(round(SAMPLE_DT / dt)))
        nsamp = int(round(duration / SAMPLE_DT)) + 1
        rec = _Recorder(self.c_mus, motion, nsamp)
        tid = c.muscle_tendon
        nstep = (nsamp - 1) * per + 1
        t_grid = dt * np.arange(nstep)  # d.time after k steps (MuJoCo adds dt each step)
        grav = g0 - motion.acc_series(t_grid)  # prescribed inputs tabulated once (vectorised), read per step
        if drive_q is not None:
            q_tab, v_tab = motion.pose_series(t_grid)
        # the data's time at each step (MuJoCo adds dt each step), for the muscle activations of the C loop
        t_tab = np.add.accumulate(np.concatenate([[d.time], np.full(nstep, dt)]))
        in_c = None if paths is None else (mus, paths, t_tab, dt * MUSCLE_EVERY)  # muscle updates in C too
        loop = self._native_loop(sim, grav, drive_q, drive_v, q_tab if drive_q is not None else None,
                                 v_tab if drive_q is not None else None, in_c) if sim.muscles is None else None
        muscles_in_c = loop is not None and in_c is not None
        # Python steps: samples and (unless the C loop does them) muscle updates
        periods = (per, MUSCLE_EVERY) if d2 is not None and not muscles_in_c else (per,)
        if paths is not None:
            ext = np.zeros(m.nv)  # the muscles' generalised force, updated in place (shared with the C loop)
        k = 0
        while k < nstep:
            if loop is not None and all(k % p for p in periods):  # the steps in between run in C (stepping.c)
                n = min([nstep] + [(k // p + 1) * p for p in periods]) - k
                bad = loop(k, n, ext)
                if muscles_in_c:
                    mus.tension = mus.stepper.loop_buffers()[2][3].copy()
                    if bad >= 0 and not np.all(np.isfinite(mus.tension)):
                        raise HeadneckError(f"non-finite muscle force at t = {t_tab[bad]:.4f} s", field="state")
                if bad >= 0:
                    raise HeadneckError(f"case {self.case}: non-finite soft-tissue force at t = {d.time * 1e3:.2f} ms "
                                        "(diverged)", field="simulation")
                if d.time != t_tab[k + n]:  # the activations' clock is the data's ...
                    self._check(d, t_tab[k + n])  # ... unless MuJoCo reset the data on a divergence (a warning)
                    raise RuntimeError(f"the C loop's time table is off: {d.time!r} != {t_tab[k + n]!r}")
                k += n
                continue
            t = d.time
            m.opt.gravity[:] = grav[k]
            if drive_q is not None:
                d.qpos[drive_q] = q_tab[k]
                d.qvel[drive_v] = v_tab[k]
            mujoco.mj_step1(m, d)
            mf = None
            if sim.muscles is not None:
                mf = sim.muscles.update(d.time, d.ten_length[tid], d.ten_velocity[tid], dt)
            elif d2 is not None and k % MUSCLE_EVERY == 0 and paths is not None:  # paths in the kernel
                length, rate = paths.state(d)
                ext[:] = paths.generalised_force(d, mus.update(d.time, length, rate, dt * MUSCLE_EVERY))
            elif d2 is not None and k % MUSCLE_EVERY == 0:
                d2.qpos[:], d2.qvel[:], d2.time = d.qpos, d.qvel, d.time
                mujoco.mj_fwdPosition(self.c_mus.model, d2)
                mujoco.mj_fwdVelocity(self.c_mus.model, d2)
                full[tid2] = mus.update(d.time, d2.ten_length[tid2], d2.ten_velocity[tid2], dt * MUSCLE_EVERY)
                ext = f2.tendon_forces(d2, full)
            if not sim.forces.apply(d, sim.dynamic, True, mf, external=ext):
                raise HeadneckError(f"case {self.case}: non-finite soft-tissue force at t = {t * 1e3:.2f} ms (diverged)",
                                    field="simulation")
            sample = k % per == 0
            if sample:
                rec.kinematics(k // per, t, d, sim, None if mus is None else mus.tension)
            mujoco.mj_step2(m, d)
            if sample:
                self._check(d, t)
                rec.accelerations(k // per, d)
                if (k // per) % 50 == 0:
                    progress(f"{self.case}: {t * 1e3:.0f} ms")
            k += 1
        self._check(d, d.time)
        return rec.finish()

    def _native_loop(self, sim, grav, drive_q, drive_v, q_tab, v_tab, muscles=None):
        """loop(k0, n, external) -> -1 or the failing step: steps k0 .. k0+n-1 in C (native/stepping.c), or None
        when the native kernel, its MuJoCo entry points or `self.native_loop` are not available (the Python loop
        then runs every step). `muscles` = (MuscleSystem, MusclePaths, the data's time per step, update dt): the
        Virtual Muscle updates every MUSCLE_EVERY steps run in the loop too, their generalised force written into
        `external` (which must then be the same array at every call)."""
        import ctypes

        from headneck_cli import native

        lib, steps = native.library(), native.mujoco_steps()
        if not self.native_loop or lib is None or steps is None or sim.forces._native is None:
            return None
        m, d = self.c.model, sim.data
        dp = sim.forces._data_ptr(d)
        keep = [np.ascontiguousarray(grav, dtype=float)]
        nd = 0 if drive_q is None else len(drive_q)
        if nd:
            keep += [np.ascontiguousarray(drive_q, dtype=np.int32), np.ascontiguousarray(drive_v, dtype=np.int32),
                     np.ascontiguousarray(q_tab, dtype=float), np.ascontiguousarray(v_tab, dtype=float)]
        ptrs = [x.ctypes.data for x in keep] + [None] * (5 - len(keep))
        gravity = m.opt.gravity.ctypes.data  # a view into the MjModel's option struct
        head = (steps[0], steps[1], m._address, d._address, sim.forces._ptr[0], dp[0], bool(sim.dynamic), None)
        mid = (dp[2], gravity, ptrs[0], nd, ptrs[1], ptrs[2], d.qpos.ctypes.data, d.qvel.ctypes.data, ptrs[3],
               ptrs[4])

        ml = None
        if muscles is not None:
            mus, paths, t_tab, dt_update = muscles
            bufs, cur, work = mus.stepper.loop_buffers()
            p = mus.params
            level, delay = np.ascontiguousarray(mus.level, dtype=float), np.ascontiguousarray(mus.delay, dtype=float)
            keep += [level, delay, t_tab]
            ml = native.MuscleLoop(every=MUSCLE_EVERY, paths=ctypes.addressof(paths._st), mus=mus.stepper.kernel_address,
                                   cur=cur.ctypes.data, length=work[0].ctypes.data, rate=work[1].ctypes.data,
                                   act=work[2].ctypes.data, force=work[3].ctypes.data, dt=float(dt_update),
                                   eta=float(p.eta), tl=float(p.tl), use_leff=int(p.use_leff),
                                   level=level.ctypes.data, delay=delay.ctypes.data, t_tab=t_tab.ctypes.data)
            for i, b in enumerate(bufs):
                ml.state[i] = b.ctypes.data
            keep += [mus, paths, ml]
        ml_ptr = None if ml is None else ctypes.addressof(ml)

        def loop(k0: int, n: int, external) -> int:
            ext = np.ascontiguousarray(external, dtype=np.float64)
            if ml is not None:
                ml.external = ext.ctypes.data
            _ = keep  # the tables live as long as the loop
            return lib.hn_run_steps(*head, ext.ctypes.data, *mid, k0, n, ml_ptr)

        return loop

    def _check(self, d, t: float) -> None:
        import mujoco

        if not (np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel)) and np.all(np.isfinite(d.qacc))):
            raise HeadneckError(f"case {self.case}: non-finite state at t = {t * 1e3:.2f} ms (diverged)", field="simulation")
        if d.warning.number.any():  # vectorised (iterating the list costs ~0.4 ms)
            warn = {mujoco.mjtWarning(i).name: int(w.number) for i, w in enumerate(d.warning) if w.number}
            raise HeadneckError(f"case {self.case}: MuJoCo warnings {warn} by t = {t * 1e3:.2f} ms (diverged)",
                                field="simulation")
        if d.ncon and float(np.min(d.contact.dist[:d.ncon])) < -PENETRATION_LIMIT:
            depth = -float(np.min(d.contact.dist[:d.ncon])) * 1e3
            raise HeadneckError(f"case {self.case}: contact penetration {depth:.2f} mm at t = {t * 1e3:.2f} ms "
                                f"(tunnelling; limit {PENETRATION_LIMIT * 1e3:g} mm)", field="simulation")


class _Recorder:
    """Samples of one run (SI, float64). During the run each sample only copies the raw state (poses, velocities,
    tendon lengths and rates, muscle tensions, then qacc after mj_step2); `finish` derives every output for all
    samples at once (vectorised), so recording costs about 1 us per physics step."""

    def __init__(self, c, motion: T1Motion, n: int):
        self.c, self.motion, self.n = c, motion, n
        m = c.model
        self.moving = [b for b in c.bodies if b != c.fixed]
        self.bid = np.array([c.body_id[b] for b in self.moving])
        self.mass = np.array(m.body_mass)[self.bid]
        self.inertia_diag = np.array(m.body_inertia)[self.bid]  # principal, in the inertial frame
        self.adr = np.array([m.jnt_dofadr[m.body_jntadr[b]] for b in self.bid])
        self.head = self.moving.index("C0")
        self.oc_local = condyle_point(c)
        t1_disc = [i for i, dsc in enumerate(c.discs) if dsc.upper == "C7" and dsc.lower == c.fixed]
        self.c7t1_local = c.disc_pos_l[t1_disc[0]] if t1_disc else np.zeros(3)
        self.levels = [(lv, *lv.split("-")) for lv in LEVELS if all(x in c.bodies for x in lv.split("-"))]
        nb, nl, nv = m.nbody, len(c.ligaments), m.nv
        self.raw = {k: np.zeros((n,) + s) for k, s in {
            "time": (), "xpos": (nb, 3), "xmat": (nb, 3, 3), "xipos": (nb, 3), "ximat": (nb, 3, 3), "cvel": (nb, 3),
            "lig_len": (nl,), "lig_vel": (nl,), "lig_hist": (nl,), "muscle_tension": (len(c.muscle_tendon),), "qacc": (nv,)}.items()}

    def kinematics(self, i: int, t: float, d, sim, muscle_tension) -> None:
        r, c = self.raw, self.c
        r["time"][i] = t
        r["xpos"][i] = d.xpos
        r["xmat"][i] = d.xmat.reshape(-1, 3, 3)
        r["xipos"][i] = d.xipos
        r["ximat"][i] = d.ximat.reshape(-1, 3, 3)
        r["cvel"][i] = d.cvel[:, :3]
        if c.lig_law is not None:
            r["lig_len"][i], r["lig_vel"][i] = sim.forces.ligament_state(d)
            h = sim.ligament_history  # the failure state the step's forces used, raised to this sample's deflection
            r["lig_hist"][i] = -np.inf if h is None else h
        if muscle_tension is not None:
            r["muscle_tension"][i] = muscle_tension

    def accelerations(self, i: int, d) -> None:
        """After mj_step2: qacc of the sampled state."""
        self.raw["qacc"][i] = d.qacc

    def finish(self) -> dict[str, np.ndarray]:
        from headneck_cli.elements.disc import cardan_yxz

        c, r = self.c, self.raw
        S = self.n
        xm, xp, xi_all = r["xmat"], r["xpos"], r["xipos"]
        t1, hb = c.body_id[c.fixed], c.body_id["C0"]

        def card(mats):  # (..., 3, 3) -> (..., 3)
            return cardan_yxz(mats.reshape(-1, 3, 3)).reshape(mats.shape[:-2] + (3,))

        def tr(a, v):  # a^T v for stacks
            return np.einsum("...ji,...j->...i", a, v)

        inc = {b: xm[:, c.body_id[b]] @ c.rot0[b].T for b in c.bodies}  # rotation since t = 0, world axes
        o = {"time": r["time"], "frame_acc": self.motion.acc_series(r["time"]), "T1_pos": xp[:, t1].copy(),
             "T1_rot_y": card(inc[c.fixed])[:, 0]}
        o["head_cg_disp"] = xi_all[:, hb] - xi_all[0, hb]
        o["head_rot"] = card(inc["C0"])
        o["head_T1_rot"] = card(np.swapaxes(inc[c.fixed], -1, -2) @ inc["C0"])
        rel = tr(xm[:, t1], xi_all[:, hb] - xp[:, t1])
        o["head_T1_disp"] = rel - rel[0]
        o["level_rot"] = np.stack([card(np.swapaxes(inc[lo], -1, -2) @ inc[up]) for _, up, lo in self.levels], axis=1)
        # accelerations and Newton-Euler loads of the moving bodies
        b = self.bid
        R, Ri = xm[:, b], r["ximat"][:, b]
        w, xi, xo = r["cvel"][:, b], xi_all[:, b], xp[:, b]
        qa = r["qacc"]
        lin = np.stack([qa[:, a:a + 3] for a in self.adr], axis=1)
        alpha = np.einsum("snij,snj->sni", R, np.stack([qa[:, a + 3:a + 6] for a in self.adr], axis=1))
        a_frame = o["frame_acc"]
        g = np.array([0.0, 0.0, -9.81])
        arm = xi - xo
        a_cg = lin + np.cross(alpha, arm) + np.cross(w, np.cross(w, arm)) + a_frame[:, None]  # inertial
        inertia = np.einsum("snij,nj,snkj->snik", Ri, self.inertia_diag, Ri)
        h_dot = np.einsum("snij,snj->sni", inertia, alpha) + np.cross(w, np.einsum("snij,snj->sni", inertia, w))
        f_in = self.mass[None, :, None] * (a_cg - g)  # = sum of the non-gravity forces on each body
        h = self.head
        Rh = R[:, h] @ c.rot0["C0"].T  # head frame: the global axes at t = 0, carried with the head
        oc = xo[:, h] + np.einsum("sij,j->si", R[:, h], self.oc_local)
        # neck on head: F = f_in, M(oc) = h_dot + (cg - oc) x f_in; head on neck = minus that
        m_nh = h_dot[:, h] + np.cross(xi[:, h] - oc, f_in[:, h])
        o["upper_neck_force"] = -tr(Rh, f_in[:, h])
        o["upper_neck_moment"] = -tr(Rh, m_nh)
        r_t1 = xm[:, t1]
        p = xp[:, t1] + np.einsum("sij,j->si", r_t1, self.c7t1_local)
        m_t = (h_dot + np.cross(xi - p[:, None], f_in)).sum(axis=1)
        o["lower_neck_force"] = -tr(r_t1, f_in.sum(axis=1))
        o["lower_neck_moment"] = -tr(r_t1, m_t)
        o["head_acc_world"] = a_cg[:, h]
        o["head_acc_head"] = tr(Rh, a_cg[:, h])
        o["head_angacc_world"] = alpha[:, h]
        o["head_angvel_world"] = w[:, h]
        d_oc = oc - xo[:, h]
        a_oc = lin[:, h] + np.cross(alpha[:, h], d_oc) + np.cross(w[:, h], np.cross(w[:, h], d_oc)) + a_frame
        o["oc_acc_T1"] = tr(r_t1, a_oc)
        # elements
        nl = len(c.ligaments)
        if c.lig_law is not None:
            o["lig_force"] = np.array([c.lig_law.force(ln, v, h) for ln, v, h in
                                       zip(r["lig_len"], r["lig_vel"], r["lig_hist"])]).reshape(S, nl)
            o["lig_stretch"] = r["lig_len"] - c.lig_law.rest_length
            o["lig_history"] = r["lig_hist"].copy()  # the law's failure state: largest deflection so far
        else:
            o["lig_force"] = o["lig_stretch"] = o["lig_history"] = np.zeros((S, nl))
        if c.discs:
            lo_, up_ = c.disc_lower, c.disc_upper
            rl = np.einsum("snij,njk->snik", xm[:, lo_], c.disc_rot_l)
            ru = np.einsum("snij,njk->snik", xm[:, up_], c.disc_rot_u)
            pl = xp[:, lo_] + np.einsum("snij,nj->sni", xm[:, lo_], c.disc_pos_l)
            pu = xp[:, up_] + np.einsum("snij,nj->sni", xm[:, up_], c.disc_pos_u)
            o["disc_coord"] = np.concatenate([tr(rl, pu - pl), card(np.swapaxes(rl, -1, -2) @ ru)], axis=2)
        else:
            o["disc_coord"] = np.zeros((S, 0, 6))
        o["muscle_tension"] = r["muscle_tension"]
        return o
