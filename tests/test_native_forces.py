"""The native soft-tissue kernel (headneck_cli/native/passive.c) against the numpy reference (PassiveForces.reference)
on random postures and velocities of the shipped model, and the numpy fallback."""

import mujoco
import numpy as np
import pytest

from headneck_cli import native
from headneck_cli.build import build
from headneck_cli.forces import PassiveForces
from headneck_cli.specs.loader import load_spec

RTOL = 1e-10  # max |native - numpy| relative to max |numpy| over the nv entries


@pytest.fixture(scope="module")
def spec():
    return load_spec()


@pytest.fixture(scope="module")
def full(spec):
    """Full model: discs, all ligaments and all muscles."""
    return build(spec, contact_mode="dynamic")


@pytest.fixture(autouse=True)
def _fresh_loader():
    native.reset()
    yield
    native.reset()


def random_state(c, rng, lin: float, ang: float, vel: float):
    """MjData at a random posture (free-joint translations ~ lin m, rotations ~ ang rad from qpos0) and random
    velocities (~ vel), after mj_fwdPosition + mj_fwdVelocity."""
    m = c.model
    d = mujoco.MjData(m)
    d.qpos[:] = m.qpos0
    for j in range(m.njnt):
        a = m.jnt_qposadr[j]
        d.qpos[a:a + 3] += rng.normal(size=3) * lin
        dq, q = np.zeros(4), np.zeros(4)
        mujoco.mju_axisAngle2Quat(dq, rng.normal(size=3), rng.normal() * ang)
        mujoco.mju_mulQuat(q, d.qpos[a + 3:a + 7].copy(), dq)
        d.qpos[a + 3:a + 7] = q
    d.qvel[:] = rng.normal(size=m.nv) * vel
    mujoco.mj_fwdPosition(m, d)
    mujoco.mj_fwdVelocity(m, d)
    return d


def rel_err(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def test_native_kernel_builds_and_is_the_default(full):
    f = PassiveForces(full)
    assert native.backend() == "native", native.status()
    assert f.backend == "native"
    assert PassiveForces(full, native=False).backend == "numpy"


@pytest.mark.parametrize("dynamic", [False, True])
@pytest.mark.parametrize("with_rates", [False, True])
@pytest.mark.parametrize("muscles", [False, True])
def test_native_matches_numpy_on_random_states(full, dynamic, with_rates, muscles):
    f = PassiveForces(full, native=True)
    rng = np.random.default_rng(7)
    slack = taut = 0
    for _ in range(10):
        d = random_state(full, rng, lin=0.002, ang=0.1, vel=0.5)
        mf = rng.uniform(0.0, 80.0, len(full.muscle_tendon)) if muscles else None
        ref = f.reference(d, dynamic=dynamic, with_rates=with_rates, muscle_force=mf)
        got = f(d, dynamic=dynamic, with_rates=with_rates, muscle_force=mf)
        assert rel_err(got, ref) <= RTOL
        ten = f.ligament_tension(d, with_rates=with_rates)
        slack, taut = slack + int(np.sum(ten == 0.0)), taut + int(np.sum(ten > 0.0))
    assert slack > 0 and taut > 0  # both branches of the ligament law were exercised


def test_options_change_the_result(full):
    """The comparisons above are not vacuous: rates, the dynamic factor and muscle tensions each change qfrc."""
    f = PassiveForces(full, native=True)
    d = random_state(full, np.random.default_rng(3), lin=0.002, ang=0.1, vel=0.5)
    base = f(d)
    mf = np.full(len(full.muscle_tendon), 20.0)
    for other in (f(d, dynamic=True), f(d, with_rates=True), f(d, muscle_force=mf)):
        assert rel_err(other, base) > 1e-3


def test_native_matches_numpy_beyond_the_tables(full):
    """Large postures: disc flexion and extension past the ends of their tables and ligament deflections past the
    ends of their curves (linear extrapolation), plus slack ligaments."""
    f = PassiveForces(full, native=True)
    law = full.disc_law
    rng = np.random.default_rng(11)
    flex_beyond = ext_beyond = lig_beyond = slack = 0
    for _ in range(20):
        d = random_state(full, rng, lin=0.006, ang=0.3, vel=1.0)
        mf = rng.uniform(0.0, 80.0, len(full.muscle_tendon))
        for dyn in (False, True):
            assert rel_err(f(d, dyn, True, mf), f.reference(d, dyn, True, mf)) <= RTOL
        assert rel_err(f(d), f.reference(d)) <= RTOL
        _, ang = f.disc_coordinates(d)
        flex_beyond += sum(a > xp[-1] for a, (xp, _) in zip(ang[:, 0], law.flex))
        ext_beyond += sum(-a > xp[-1] for a, (xp, _) in zip(ang[:, 0], law.ext))
        lg = full.lig_law
        defl = d.ten_length[full.lig_tendon] - lg.rest_length
        ends = np.array([lg.curves[k][0][-1] for k in lg.curve_index])
        lig_beyond += int(np.sum(defl > ends))
        slack += int(np.sum(defl <= 0))
    assert flex_beyond > 0 and ext_beyond > 0 and lig_beyond > 0 and slack > 0


def test_carried_history_native_equals_numpy_and_acts(full):
    """carry_history (dynamic runs): each evaluation uses the failure history so far, then raises it to the current
    deflection, in the kernel and in the numpy path alike; a ligament past its failure deflection then pulls less on
    the way back than the elastic law would."""
    rng = np.random.default_rng(5)
    states = [random_state(full, rng, lin=0.006, ang=0.3, vel=0.5) for _ in range(4)]
    fn, fp = PassiveForces(full, native=True), PassiveForces(full, native=False)
    for f in (fn, fp):
        f.carry_history()
        assert np.all(np.isneginf(f.ligament_history))
    law = full.lig_law
    peak = np.full(len(full.ligaments), -np.inf)
    for d in states:
        qn, qp = fn(d, True, True), fp(d, True, True)
        assert rel_err(qn, qp) <= RTOL  # the same forces with the same (carried) history
        peak = np.maximum(peak, d.ten_length[full.lig_tendon] - law.rest_length)
        assert np.array_equal(fn.ligament_history, peak) and np.allclose(fp.ligament_history, peak, rtol=0, atol=1e-15)
    past = peak > law.failure_deflection
    assert past.any()
    d = states[-1]
    carried = law.force(d.ten_length[full.lig_tendon], np.zeros(len(peak)), fn.ligament_history)
    elastic = law.force(d.ten_length[full.lig_tendon], np.zeros(len(peak)))
    assert np.all(carried <= elastic + 1e-9) and np.any(carried[past] < elastic[past] - 1e-6)
    plain = PassiveForces(full, native=True)
    plain(states[0], True, True)
    assert plain.ligament_history is None  # without carry_history nothing is committed (static solves)


def test_tendon_forces_native_matches_numpy(full):
    f = PassiveForces(full, native=True)
    rng = np.random.default_rng(5)
    d = random_state(full, rng, lin=0.002, ang=0.1, vel=0.0)
    tension = rng.uniform(0.0, 100.0, full.model.ntendon)
    ref = -f.tendon_jacobian(d).T @ tension
    assert rel_err(f.tendon_forces(d, tension), ref) <= RTOL
    assert rel_err(PassiveForces(full, native=False).tendon_forces(d, tension), ref) == 0.0


def test_several_data_objects_do_not_mix(full):
    """The per-MjData pointer cache: each data gets its own forces, also after the cache evicts entries."""
    f = PassiveForces(full, native=True)
    rng = np.random.default_rng(2)
    datas = [random_state(full, rng, lin=0.002, ang=0.1, vel=0.5) for _ in range(12)]
    for _ in range(2):
        for d in datas:
            assert rel_err(f(d, with_rates=True), f.reference(d, with_rates=True)) <= RTOL


def test_data_of_another_model_is_rejected(full, spec):
    small = build(spec, bodies=["C2", "C1", "C0"], fixed="C2")
    with pytest.raises(ValueError, match="does not belong"):
        PassiveForces(full, native=True)(mujoco.MjData(small.model))


def test_sub_model_without_discs_and_without_muscles(spec):
    """C0-C1-C2 (no disc; its 8 muscles) and the ligamentous model (no muscle)."""
    for c in (build(spec, bodies=["C2", "C1", "C0"], fixed="C2"), build(spec, include_muscles=False)):
        assert not c.discs if c.fixed == "C2" else not len(c.muscle_tendon)
        f = PassiveForces(c, native=True)
        rng = np.random.default_rng(4)
        for _ in range(5):
            d = random_state(c, rng, lin=0.002, ang=0.1, vel=0.5)
            mf = rng.uniform(0.0, 80.0, len(c.muscle_tendon))
            assert rel_err(f(d, True, True, mf), f.reference(d, True, True, mf)) <= RTOL


def test_no_nan_at_the_cardan_singularity(full):
    """Lateral bending of 90 deg at one disc (Cardan gimbal lock): finite forces with rates."""
    f = PassiveForces(full, native=True)
    m = full.model
    d = mujoco.MjData(m)
    d.qpos[:] = m.qpos0
    mujoco.mj_fwdPosition(m, d)
    up, lo = full.disc_upper[0], full.disc_lower[0]
    axis = (d.xmat[lo].reshape(3, 3) @ full.disc_rot_l[0])[:, 0]  # x of the lower disc frame (world)
    a = m.jnt_qposadr[next(j for j in range(m.njnt) if m.jnt_bodyid[j] == up)]
    dq, q = np.zeros(4), np.zeros(4)
    mujoco.mju_axisAngle2Quat(dq, axis, np.pi / 2)  # world-frame rotation of the upper body by 90 deg about it
    mujoco.mju_mulQuat(q, dq, d.qpos[a + 3:a + 7].copy())
    d.qpos[a + 3:a + 7] = q
    d.qvel[:] = np.random.default_rng(0).normal(size=m.nv)
    mujoco.mj_fwdPosition(m, d)
    mujoco.mj_fwdVelocity(m, d)
    _, ang = f.disc_coordinates(d)
    assert abs(abs(ang[0, 1]) - np.pi / 2) < 1e-6  # the posture is the singular one
    for dyn in (False, True):
        assert np.all(np.isfinite(f(d, dyn, True)))


def test_env_var_forces_the_numpy_path(full, monkeypatch):
    d = random_state(full, np.random.default_rng(9), lin=0.002, ang=0.1, vel=0.5)
    monkeypatch.setenv("HEADNECK_NATIVE", "0")
    f = PassiveForces(full)
    assert f.backend == "numpy" and native.backend() == "numpy"
    assert native.status().startswith("numpy: disabled by HEADNECK_NATIVE=0")
    mf = np.full(len(full.muscle_tendon), 10.0)
    assert np.array_equal(f(d, True, True, mf), f.reference(d, True, True, mf))
    t = np.ones(full.model.ntendon)
    assert np.array_equal(f.tendon_forces(d, t), -f.tendon_jacobian(d).T @ t)
    assert PassiveForces(full, native=True).backend == "native"  # an explicit request ignores the variable


@pytest.mark.parametrize("cc", ["/nonexistent/cc", "false"])
def test_failed_build_falls_back_to_numpy(full, monkeypatch, tmp_path, cc):
    """No compiler / a compiler that fails: numpy path, silently, with the reason in status()."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))  # no cached build to pick up
    monkeypatch.setenv("CC", cc)
    assert native.library() is None
    assert native.backend() == "numpy"
    assert "unavailable" in native.status()
    f = PassiveForces(full)
    assert f.backend == "numpy"
    d = random_state(full, np.random.default_rng(1), lin=0.002, ang=0.1, vel=0.5)
    assert np.array_equal(f(d, with_rates=True), f.reference(d, with_rates=True))
    with pytest.raises(RuntimeError, match="unavailable"):
        PassiveForces(full, native=True)
    assert not list(tmp_path.glob("headneck/*.so"))


def test_build_goes_to_the_cache_keyed_by_source(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert native.library() is not None
    built = list((tmp_path / "headneck").glob("passive-*.so"))
    assert len(built) == 1
    native.reset()
    assert native.library() is not None  # second load reuses the cached file
    assert list((tmp_path / "headneck").iterdir()) == built


@pytest.mark.parametrize("use_native", [True, False])
def test_apply_writes_qfrc_applied(full, use_native):
    """apply(): data.qfrc_applied = forces + external, and the finite flag."""
    f = PassiveForces(full, native=use_native)
    rng = np.random.default_rng(8)
    d = random_state(full, rng, lin=0.002, ang=0.1, vel=0.5)
    mf = rng.uniform(0.0, 80.0, len(full.muscle_tendon))
    ext = rng.normal(size=full.model.nv)
    ref = f.reference(d, True, True, mf)
    assert f.apply(d, True, True, mf, external=ext) is True
    assert rel_err(d.qfrc_applied, ref + ext) <= RTOL
    assert f.apply(d, False, False) is True
    assert rel_err(d.qfrc_applied, f.reference(d)) <= RTOL
    assert f.apply(d, external=np.full(full.model.nv, np.nan)) is False


def test_copies_rebuild_their_own_native_state(full):
    import copy

    f = PassiveForces(full, native=True)
    g = copy.deepcopy(f)
    assert g.backend == "native" and g._ptr[0] != f._ptr[0]
    d = random_state(full, np.random.default_rng(6), lin=0.002, ang=0.1, vel=0.5)
    a = f(d, True, True)
    assert np.array_equal(g(d, True, True), a)
    del f
    assert np.array_equal(g(d, True, True), a)
    assert copy.deepcopy(PassiveForces(full, native=False)).backend == "numpy"


def test_without_a_compiler_the_cli_says_so_in_one_line(tmp_path):
    """The element laws exist only in C: no compiler -> one line naming CC, exit 2, nothing written."""
    import os
    import subprocess
    import sys

    env = dict(os.environ, CC="/nonexistent/cc", XDG_CACHE_HOME=str(tmp_path / "cache"))
    out = subprocess.run([sys.executable, "-m", "headneck_cli", "validate", "segments", "--out", str(tmp_path / "res")],
                         capture_output=True, text=True, env=env, timeout=300)
    assert out.returncode == 2, out.stderr[-2000:]
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and "C compiler" in lines[0] and "CC" in lines[0]
    assert not (tmp_path / "res" / "segments.json").exists()
