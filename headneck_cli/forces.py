"""The per-step soft-tissue force computation: discs, ligaments (and muscles) -> generalised forces (nv,).

One function reused by every protocol (static residual and dynamic stepping). Requires `mj_fwdPosition` (poses,
tendon lengths and Jacobians) and, for rates, `mj_fwdVelocity` on the data.

The element laws exist once, in C (native/disc.c, native/ligament.c; Python API in elements/disc.py and
elements/ligament.py); the ligament law carries a failure history (`ligament_history`). Around the laws, the
kinematics (disc coordinates and rates, ligament deflections) and the mapping to generalised forces have two
implementations: the native kernel (`headneck_cli/native/passive.c`, default; benchmarks/bench_forces.py) and
the vectorised numpy twin (`PassiveForces.reference`, which calls the same laws; checked against each other in
tests/test_native_forces.py). ``HEADNECK_NATIVE=0`` (or ``PassiveForces(c, native=False)``) selects the numpy
kinematics; `PassiveForces.backend` tells which one an instance uses.
"""

from __future__ import annotations

import ctypes

import numpy as np

from headneck_cli.build import Compiled
from headneck_cli.elements.disc import cardan_axes, cardan_yxz


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of (n,3) arrays (np.cross is slow for small arrays)."""
    return np.stack([a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1], a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                     a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]], axis=1)


class PassiveForces:
    """Callable: ``qfrc = forces(data, dynamic=False, with_rates=False, muscle_force=None)``.

    ``native``: None = the C kernel when available and not disabled by HEADNECK_NATIVE=0, False = numpy,
    True = the C kernel regardless of HEADNECK_NATIVE (RuntimeError if it cannot be built). The native path keeps
    per-instance work buffers: one instance must not be called from several threads at once.
    """

    def __init__(self, c: Compiled, native: bool | None = None):
        import mujoco

        m = c.model
        self.c = c
        self.nv = m.nv
        self.dof_adr = np.full(m.nbody, -1, dtype=int)
        for j in range(m.njnt):
            if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE:
                self.dof_adr[m.jnt_bodyid[j]] = m.jnt_dofadr[j]
        self.root = np.asarray(m.body_rootid)
        # dense tendon Jacobian scatter index from MuJoCo 4's sparse structure (model.ten_J_*)
        self.ten_flat = np.concatenate([
            t * m.nv + m.ten_J_colind[m.ten_J_rowadr[t]: m.ten_J_rowadr[t] + m.ten_J_rownnz[t]] for t in range(m.ntendon)
        ]) if m.ntendon else np.zeros(0, dtype=int)
        self.ten_nz = np.concatenate([
            np.arange(m.ten_J_rowadr[t], m.ten_J_rowadr[t] + m.ten_J_rownnz[t]) for t in range(m.ntendon)
        ]) if m.ntendon else np.zeros(0, dtype=int)
        self.ntendon = m.ntendon
        # a model compiled with ligament_tendons=False: the ligaments are site paths, evaluated in the native kernel
        self.lig_paths = c.lig_law is not None and len(c.ligaments) > 0 and len(c.lig_tendon) == 0
        if self.lig_paths and native is False:
            raise RuntimeError("ligaments compiled without tendons (site paths) need the native kernel")
        self._native_arg = native
        self._history = None  # see ligament_history
        self._carry = False  # see carry_history
        self._native = self._native_setup(m, required=bool(native)) if native is not False else None
        self.backend = "native" if self._native is not None else "numpy"

    def __getstate__(self) -> dict:
        """Copies and pickles carry no raw pointers: the native state is rebuilt for the new object."""
        keep = ("c", "nv", "dof_adr", "root", "ten_flat", "ten_nz", "ntendon", "lig_paths", "_native_arg", "backend",
                "_carry")
        return {**{k: self.__dict__[k] for k in keep}, "_history": self.ligament_history}

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        want = state["backend"] == "native"
        self._native = self._native_setup(self.c.model, required=bool(self._native_arg)) if want else None
        self.backend = "native" if self._native is not None else "numpy"
        self.ligament_history = state["_history"]
        if self._carry and self._native is not None and self._nlig:
            self._model_struct.lig_commit = 1

    # ------------------------------------------------------------------------------------------- native path
    def _native_setup(self, m, required: bool):
        """Pack the model constants for passive.c (arrays kept alive on self); None if the kernel is unavailable
        (RuntimeError instead when `required`: PassiveForces(c, native=True), which ignores HEADNECK_NATIVE)."""
        from headneck_cli import native

        lib = native.library(ignore_env=required or self.lig_paths)
        if lib is None:
            if required or self.lig_paths:
                raise RuntimeError(native.status())
            return None
        c = self.c
        keep: list[np.ndarray] = []

        def arr(a, dtype) -> int:
            a = np.ascontiguousarray(a, dtype=dtype)
            if a.size == 0:
                a = np.zeros(1, dtype=dtype)  # a valid pointer even for empty inputs
            keep.append(a)
            return a.ctypes.data

        i32, f64 = np.int32, np.float64
        nd = len(c.disc_upper) if c.disc_law is not None else 0  # bushing rows: discs, cartilage
        self._nlig = nl = len(c.ligaments) if c.lig_law is not None else 0
        st = native.Model(nv=m.nv, nbody=m.nbody, ndisc=nd, ntendon=m.ntendon, nlig=nl, ntens=len(c.muscle_tendon))
        st.body_rootid, st.dof_adr = arr(self.root, i32), arr(self.dof_adr, i32)
        st.ten_rownnz, st.ten_rowadr = arr(m.ten_J_rownnz, i32), arr(m.ten_J_rowadr, i32)
        st.ten_colind = arr(m.ten_J_colind, i32)
        if nd:  # the disc law's own parameter struct (elements/disc.py -> native/disc.c)
            st.disc_upper, st.disc_lower = arr(c.disc_upper, i32), arr(c.disc_lower, i32)
            st.disc_pos_u, st.disc_rot_u = arr(c.disc_pos_u, f64), arr(c.disc_rot_u, f64)
            st.disc_pos_l, st.disc_rot_l = arr(c.disc_pos_l, f64), arr(c.disc_rot_l, f64)
            st.discs = ctypes.addressof(c.disc_law.native())
        if nl:  # the ligament law's own parameter struct (elements/ligament.py -> native/ligament.c)
            st.lig_tendon = arr(c.lig_tendon, i32)
            st.ligs = ctypes.addressof(c.lig_law.native())
            st.lig_rest, st.lig_damp = arr(c.lig_law.rest_length, f64), arr(c.lig_law.damping, f64)
        if self.lig_paths:  # the ligaments' site paths (native/paths.c), evaluated by hn_passive
            import mujoco

            from headneck_cli.native.paths import paths_struct

            adr, num, body, pos = [], [], [], []
            for lg in c.ligaments:
                adr.append(len(body))
                num.append(len(lg.path))
                for k in range(len(lg.path)):
                    sid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, f"lig_{lg.name}_{k}")
                    body.append(int(m.site_bodyid[sid]))
                    pos.append(np.array(m.site_pos[sid]))
            self._lig_paths, more = paths_struct(m, adr, num, body, pos)
            keep += more
            self._lig_work = np.zeros(3 * nl + m.nv)
            st.lig_paths, st.lig_work = ctypes.addressof(self._lig_paths), self._lig_work.ctypes.data
            self._lig_state = (np.zeros(nl), np.zeros(nl))
        self._hist = np.zeros(max(nl, 1))  # the failure history the kernel reads (st.lig_history -> here or NULL)
        st.tens_tendon = arr(c.muscle_tendon, i32)
        st.tension = arr(np.zeros(m.ntendon), f64)
        self._keep = keep
        self._model_struct = st
        self._out = np.zeros(m.nv)
        self._tens = np.zeros(max(st.ntens, 1))  # muscle tensions (the C kernel's input)
        self._ten = np.zeros(max(m.ntendon, 1))
        self._ptr = (ctypes.addressof(st), self._out.ctypes.data, self._tens.ctypes.data, self._ten.ctypes.data)
        self._data_cache: dict[int, tuple] = {}
        self._nnz = int(np.sum(m.ten_J_rownnz))
        return lib

    def _data_ptr(self, data) -> tuple[int, int, int]:
        """Addresses of a `hn_data` struct pointing into `data`, of data.ten_J and of data.qfrc_applied (cached per MjData; the cache
        holds the data alive so its id is not reused while cached)."""
        hit = self._data_cache.get(id(data))
        if hit is not None:
            return hit[2]
        from headneck_cli import native

        if data.xpos.shape[0] != self.root.shape[0] or data.ten_J.size != self._nnz or data.qvel.size != self.nv:
            raise ValueError("PassiveForces: data does not belong to this compiled model")
        st = native.Data(*(getattr(data, n).ctypes.data for n in
                           ("xpos", "xmat", "cvel", "subtree_com", "ten_length", "ten_velocity", "ten_J", "xanchor",
                            "xaxis")))
        if len(self._data_cache) >= 8:
            self._data_cache.pop(next(iter(self._data_cache)))
        self._data_cache[id(data)] = (data, st, (ctypes.addressof(st), st.ten_J, data.qfrc_applied.ctypes.data))
        return self._data_cache[id(data)][2]

    # ---------------------------------------------------------------------------------------------- kinematics
    def tendon_jacobian(self, data) -> np.ndarray:
        j = np.zeros(self.ntendon * self.nv)
        j[self.ten_flat] = data.ten_J[self.ten_nz]
        return j.reshape(self.ntendon, self.nv)

    def disc_frames(self, data):
        c = self.c
        xm = data.xmat.reshape(-1, 3, 3)
        rl = xm[c.disc_lower] @ c.disc_rot_l
        ru = xm[c.disc_upper] @ c.disc_rot_u
        pl = data.xpos[c.disc_lower] + np.einsum("nij,nj->ni", xm[c.disc_lower], c.disc_pos_l)
        pu = data.xpos[c.disc_upper] + np.einsum("nij,nj->ni", xm[c.disc_upper], c.disc_pos_u)
        return rl, ru, pl, pu

    def disc_coordinates(self, data) -> tuple[np.ndarray, np.ndarray]:
        """Bushing coordinates per disc: t (n,3) = (AS, LS, TNS) m, angles (n,3) = (FLX, LB, AR) rad."""
        rl, ru, pl, pu = self.disc_frames(data)
        t = np.einsum("nji,nj->ni", rl, pu - pl)
        ang = cardan_yxz(np.einsum("nji,njk->nik", rl, ru))
        return t, ang

    def _point_velocity(self, data, bodies: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        w = data.cvel[bodies, :3]
        v = data.cvel[bodies, 3:] + cross(w, points - data.subtree_com[self.root[bodies]])
        return w, v

    # ------------------------------------------------------------------------------------------------ forces
    def apply_wrench(self, qfrc: np.ndarray, data, bodies: np.ndarray, force: np.ndarray, torque: np.ndarray,
                     point: np.ndarray) -> None:
        """Add world-frame forces at world points and torques on `bodies` (free joints only) to qfrc.

        Free joint: translational dofs = velocity of the body origin (world), rotational = angular velocity in the
        body frame, so Q_lin = F and Q_rot = R^T (M + (p - x_body) x F).
        """
        adr = self.dof_adr[bodies]
        sel = adr >= 0
        if not sel.any():
            return
        b, a = bodies[sel], adr[sel]
        f, arm = force[sel], point[sel] - data.xpos[b]
        tot = torque[sel] + cross(arm, f)
        loc = np.einsum("kji,kj->ki", data.xmat[b].reshape(-1, 3, 3), tot)
        idx = a[:, None] + np.arange(3)
        np.add.at(qfrc, idx, f)
        np.add.at(qfrc, idx + 3, loc)

    def disc_forces(self, data, dynamic: bool = False, with_rates: bool = False) -> np.ndarray:
        c = self.c
        qfrc = np.zeros(self.nv)
        if not len(c.disc_upper):
            return qfrc
        rl, ru, pl, pu = self.disc_frames(data)
        d = pu - pl
        t = np.einsum("nji,nj->ni", rl, d)
        ang = cardan_yxz(np.einsum("nji,njk->nik", rl, ru))
        axes = cardan_axes(rl, ang)
        if with_rates:
            wl, vl_at_pu = self._point_velocity(data, c.disc_lower, pu)
            wu, vu = self._point_velocity(data, c.disc_upper, pu)
            t_dot = np.einsum("nji,nj->ni", rl, vu - vl_at_pu)
            ang_dot = np.linalg.solve(axes, (wu - wl)[..., None])[..., 0]
        else:
            t_dot = np.zeros_like(t)
            ang_dot = np.zeros_like(ang)
        f_loc, m_gen = c.disc_law.generalized_force(t, ang, t_dot, ang_dot, dynamic=dynamic)
        f = np.einsum("nij,nj->ni", rl, f_loc)
        mom = np.linalg.solve(np.transpose(axes, (0, 2, 1)), m_gen[..., None])[..., 0]  # M = E^-T tau
        self.apply_wrench(qfrc, data, c.disc_upper, f, mom, pu)
        self.apply_wrench(qfrc, data, c.disc_lower, -f, -mom, pu)
        return qfrc

    def ligament_state(self, data) -> tuple[np.ndarray, np.ndarray]:
        """Ligament lengths (m) and rates (m/s) at the data's kinematics: MuJoCo's tendons, or the site paths of a
        model compiled without ligament tendons (native/paths.c, equal to the tendons to round-off)."""
        c = self.c
        if not self.lig_paths:
            return data.ten_length[c.lig_tendon], data.ten_velocity[c.lig_tendon]
        length, rate = self._lig_state
        self._native.hn_path_state(ctypes.addressof(self._lig_paths), self._ptr[0], self._data_ptr(data)[0],
                                   length.ctypes.data, rate.ctypes.data)
        return length.copy(), rate.copy()

    def ligament_tension(self, data, with_rates: bool = False) -> np.ndarray:
        c = self.c
        if c.lig_law is None:
            return np.zeros(0)
        length, vel = self.ligament_state(data)
        return c.lig_law.force(length, vel if with_rates else np.zeros_like(length), self.ligament_history)

    def commit_history(self, data) -> None:
        """Carry the ligaments' largest deflection forward (after an accepted static step; dynamic runs use
        `carry_history`)."""
        if self.c.lig_law is not None:
            self.ligament_history = self.c.lig_law.history(self.ligament_state(data)[0], self.ligament_history)

    def carry_history(self) -> None:
        """Dynamic runs: every later force evaluation (`apply`, `__call__`) uses the ligaments' failure history so
        far and then raises it to their current deflection, so the ligament law's failure (elements/ligament.py)
        acts along the run. The native kernel does both in one pass (native/passive.c, lig_commit); the numpy path
        calls `commit_history` after the forces. Starts from no history."""
        self._carry = True
        if self.c.lig_law is not None:
            self.ligament_history = np.full(len(self.c.ligaments), -np.inf)
            if self._native is not None and self._nlig:
                self._model_struct.lig_commit = 1

    def tendon_forces(self, data, tension: np.ndarray) -> np.ndarray:
        """Generalised force of tensions (N, >= 0 pulls the ends together) on all tendons, ordered by tendon id."""
        if self._native is None or not self.ntendon:
            return self._tendon_forces_numpy(data, tension)
        self._ten[:] = tension
        model, out, _, ten = self._ptr
        self._native.hn_tendon_forces(model, self._data_ptr(data)[1], ten, out)
        return self._out.copy()

    def _tendon_forces_numpy(self, data, tension: np.ndarray) -> np.ndarray:
        return -self.tendon_jacobian(data).T @ tension

    def __call__(self, data, dynamic: bool = False, with_rates: bool = False,
                 muscle_force: np.ndarray | None = None) -> np.ndarray:
        if self._native is None:
            q = self.reference(data, dynamic, with_rates, muscle_force)
            if self._carry:
                self.commit_history(data)
            return q
        model, out, _, _ = self._ptr
        dp = self._data_ptr(data)  # checks that data belongs to this model
        tens = self._tensions(data, with_rates, muscle_force)
        self._native.hn_passive(model, dp[0], bool(dynamic), bool(with_rates), tens, None, out)
        return self._out.copy()

    def _tensions(self, data, with_rates: bool, muscle_force) -> int | None:
        """Fill the kernel's muscle tension input; its address, None without muscles or tensions."""
        if muscle_force is None or not len(self.c.muscle_tendon):
            return None
        self._tens[:] = muscle_force
        return self._ptr[2]

    @property
    def ligament_history(self) -> np.ndarray | None:
        """Largest ligament deflections so far (m): the failure state of the ligament law; None = no history
        (the loading envelope). Set by the static solver along a load path, committed by `commit_history`, or
        by every force evaluation after `carry_history` (then read from the kernel's array)."""
        if self._carry and self._native is not None and self._nlig and self._history is not None:
            return self._hist[:self._nlig].copy()
        return self._history

    @ligament_history.setter
    def ligament_history(self, h: np.ndarray | None) -> None:
        self._history = None if h is None else np.array(h, dtype=float)
        if self._native is not None and self._nlig:
            if h is None:
                self._model_struct.lig_history = None
            else:
                self._hist[:] = self._history
                self._model_struct.lig_history = self._hist.ctypes.data

    def apply(self, data, dynamic: bool = False, with_rates: bool = False, muscle_force: np.ndarray | None = None,
              external: np.ndarray | None = None) -> bool:
        """``data.qfrc_applied[:] = self(data, ...) + external`` in one native call (no temporaries: the dynamic
        loop's form of `__call__`). Returns False if any entry is non-finite."""
        if self._native is None:
            q = self.reference(data, dynamic, with_rates, muscle_force)
            if self._carry:
                self.commit_history(data)
            if external is not None:
                q += external
            data.qfrc_applied[:] = q
            return bool(np.all(np.isfinite(q)))
        model = self._ptr[0]
        dp = self._data_ptr(data)
        tens = self._tensions(data, with_rates, muscle_force)
        ext, ext_ptr = None, None
        if external is not None:
            ext = np.ascontiguousarray(external, dtype=np.float64)  # held until after the call
            if ext.shape != (self.nv,):
                raise ValueError(f"external must have shape ({self.nv},), got {ext.shape}")
            ext_ptr = ext.ctypes.data
        return self._native.hn_passive(model, dp[0], bool(dynamic), bool(with_rates), tens, ext_ptr, dp[2]) == 0

    def reference(self, data, dynamic: bool = False, with_rates: bool = False,
                  muscle_force: np.ndarray | None = None) -> np.ndarray:
        """The numpy implementation of `__call__` (reference for the native kernel; not for ligament site paths)."""
        if self.lig_paths:
            raise RuntimeError("ligaments compiled without tendons (site paths) have no numpy reference")
        qfrc = self.disc_forces(data, dynamic=dynamic, with_rates=with_rates)
        if self.ntendon:
            tension = np.zeros(self.ntendon)
            if self.c.lig_law is not None:
                tension[self.c.lig_tendon] = self.ligament_tension(data, with_rates=with_rates)
            if muscle_force is not None and len(self.c.muscle_tendon):
                tension[self.c.muscle_tendon] = muscle_force
            qfrc += self._tendon_forces_numpy(data, tension)
        return qfrc
