"""Virtual Muscle 3.1.5 force law (headneck_cli.elements.muscle): curves against seed Table 3/4 identities, steady
isometric force, recruitment, rise times, steady state at a fixed path, guards (no NaN), vectorisation, step
convergence and the implicit step's Jacobian."""

from __future__ import annotations

import math

import numpy as np
import pytest

from headneck_cli.elements import muscle as vm
from headneck_cli.errors import HeadneckError

TYPES = ("slow", "fast")
C = vm.FIBRE_TYPES


def one(slow_fraction: float, n_slow: int, n_fast: int, **kw) -> vm.MuscleParams:
    """A single element: PCSA 1 cm^2, L0 5 cm, L0T 3 cm, Lmax 1.3 L0 (synthetic geometry; seed 6.3 range)."""
    return vm.make_params(1e-4, 0.05, 0.03, kw.pop("lmax", 1.3), slow_fraction, n_slow, n_fast, **kw)


def path_for(p: vm.MuscleParams, L: float, LT: float = 1.0) -> np.ndarray:
    return p.l0 * L + p.l0t * LT


def run(p, lp, act, T, dt, s=None):
    s = vm.initial_state(p, lp, 0.0) if s is None else s
    out = []
    for _ in range(int(round(T / dt))):
        s, f = vm.step(p, s, lp, 0.0, act, dt)
        out.append(f)
    return s, np.array(out)


# ---- curves -----------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("t", TYPES)
def test_force_length_is_one_at_L0(t):
    assert vm.force_length(1.0, t) == 1.0
    L = np.linspace(0.5, 1.6, 111)
    assert np.all(vm.force_length(L[np.abs(L - 1) > 1e-9], t) < 1.0)


@pytest.mark.parametrize("t", TYPES)
def test_force_velocity_is_one_at_zero_and_zero_at_vmax(t):
    L = np.linspace(0.6, 1.6, 11)
    np.testing.assert_allclose(vm.force_velocity(0.0, L, t), 1.0, rtol=0, atol=1e-15)
    np.testing.assert_allclose(vm.force_velocity(C[t]["vmax"].value, L, t), 0.0, rtol=0, atol=1e-15)
    # both branches meet at V = 0; lengthening raises the force, shortening lowers it
    assert abs(vm.force_velocity(1e-9, 1.0, t) - 1.0) < 1e-7
    assert abs(vm.force_velocity(-1e-9, 1.0, t) - 1.0) < 1e-7
    assert np.all(vm.force_velocity(np.linspace(0.01, 5, 50), 1.0, t) > 1.0)
    assert np.all(np.diff(vm.force_velocity(np.linspace(C[t]["vmax"].value, 0, 50), 1.0, t)) > 0)


@pytest.mark.parametrize("t", TYPES)
def test_force_velocity_half_at_table4_v05(t):
    """Table 4's V0.5 (printed to 2 decimals) gives FV = 0.5 at L0 with Table 3's V_max, c_v0, c_v1."""
    assert vm.force_velocity(C[t]["v05"].value, 1.0, t) == pytest.approx(0.5, abs=0.003)


@pytest.mark.parametrize("t", TYPES)
def test_af_half_at_f05(t):
    """f_eff = 1 f0.5 gives about half-maximal activation at L0 (vm_ref 1: 0.509)."""
    assert vm.activation_frequency(1.0, 1.0, t) == pytest.approx(0.509, abs=0.001)


def test_passive_force_is_about_zero_below_rest_length():
    for lmax in (1.1, 1.42):
        p = one(0.4, 2, 4, lmax=lmax)
        L = np.linspace(0.5, 1.0, 51)
        f = np.array([vm.isometric_force(p, x, 0.0)[0] for x in L]) / p.f0[0]
        assert np.all(f < 0.005) and np.all(np.diff(f) >= 0)
        # PE1 at L = Lmax is F* = c1 k1 ln(1 + exp((1 - Lr1)/k1)) = 0.0260 F0 (vm_ref 4)
        assert vm.passive_pe1(lmax, lmax) == pytest.approx(0.0260, abs=0.0001)
        assert vm.passive_pe2(np.linspace(0.7, 1.6, 10)).max() == 0.0
    assert vm.tendon_force(np.linspace(0.0, 0.94, 20)).max() < 0.005
    assert vm.tendon_force(1.0) == pytest.approx(1.001, abs=0.001)  # confirms L0T is the length at F0


# ---- steady isometric force -------------------------------------------------------------------------------------


def _af_ss(t: str, S: float) -> float:
    c = {k: v.value for k, v in C[t].items()}
    return 1.0 - math.exp(-((S * c["fmax"] / (c["af"] * c["nf0"])) ** c["nf0"]))


@pytest.mark.parametrize("fs,ns,nf", [(1.0, 3, 0), (0.0, 0, 4), (0.37, 2, 4), (0.77, 4, 2)])
def test_tetanic_isometric_force_at_L0(fs, ns, nf):
    """Full activation, steady state, L = L0: F = F0 (fs Af_slow + (1 - fs) Af_fast + PE1(1)), with Af at
    f_env = fmax = 2 f0.5 and the sag's steady a_s2 (fast). VM's fmax = 2 f0.5 gives Af = 0.953 (slow) and
    0.939 (fast), so the tetanic force is F0 within 7 % (not 1.0 F0)."""
    p = one(fs, ns, nf)
    expected = fs * _af_ss("slow", 1.0) + (1 - fs) * _af_ss("fast", C["fast"]["as2"].value) + vm.passive_pe1(1.0, 1.3)
    F = vm.isometric_force(p, 1.0, 1.0)[0]
    assert F / p.f0[0] == pytest.approx(expected, rel=1e-12)
    assert 0.93 < F / p.f0[0] < 1.0
    assert p.f0[0] == pytest.approx(1e-4 * 50e4)  # 1 cm^2 x 50 N/cm^2 (seed 8.5 default)
    q = one(fs, ns, nf, specific_tension_pa=vm.GENERIC["sigma_table"].value)
    assert vm.isometric_force(q, 1.0, 1.0)[0] / F == pytest.approx(31.8 / 50.0, rel=1e-12)


def test_recruitment_matches_vm_worked_example():
    """vm_ref 5: 37 % slow in 3 units, 63 % fast in 5 units, Ur = 0.8 (default apportioning)."""
    p = one(0.37, 3, 5)
    pcsa = p.unit_pcsa[:, 0]
    th = p.unit_threshold[:, 0]
    np.testing.assert_allclose(pcsa, [0.0822, 0.1233, 0.1644, 0.0756, 0.1008, 0.1260, 0.1512, 0.1764], atol=6e-5)
    np.testing.assert_allclose(th, [0.066, 0.164, 0.296, 0.357, 0.437, 0.538, 0.659, 0.800], atol=1e-3)


@pytest.mark.parametrize("fs,ns,nf", [(0.37, 3, 5), (0.6, 4, 3), (0.0, 0, 4), (1.0, 2, 0)])
def test_force_non_decreasing_in_activation(fs, ns, nf):
    acts = np.linspace(0.0, 1.0, 401)
    p = vm.make_params(np.full(acts.size, 1e-4), 0.05, 0.03, 1.3, fs, ns, nf)  # one element per activation
    iso = vm.isometric_force(p, 1.0, acts)
    lp = path_for(p, 1.0, 1.0)
    eq = vm.musculotendon_force(p, vm.initial_state(p, lp, acts), lp)
    for f in (iso, eq):
        assert np.all(np.diff(f) >= -1e-9 * p.f0[0])
        assert f[-1] > 0.9 * p.f0[0] and f[0] < 0.01 * p.f0[0]
    q = one(fs, ns, nf)
    assert vm.isometric_force(q, 1.0, 0.0009)[0] == vm.isometric_force(q, 1.0, 0.0)[0]  # first threshold 0.001


# ---- dynamics ---------------------------------------------------------------------------------------------------


def _t50(f: np.ndarray, dt: float) -> float:
    return (np.argmax(f >= 0.5 * f[-1]) + 1) * dt


def test_rise_time_slow_longer_than_fast():
    dt = 2e-4
    p = vm.make_params(1e-4, 0.05, 0.03, 1.3, [1.0, 0.0], [3, 0], [0, 4])  # element 0 all slow, 1 all fast
    _, f = run(p, path_for(p, 1.0), 1.0, 0.6, dt)
    t_slow, t_fast = _t50(f[:, 0], dt), _t50(f[:, 1], dt)
    assert t_slow > t_fast


def test_fixed_path_reaches_steady_isometric_force():
    """Held at a fixed path, activation 1: the force settles to the equilibrium of initial_state. The residual lag
    comes from L_eff, whose cubic law relaxes algebraically (x ~ t^-1/2), and from the slow yield (T_Y = 200 ms)."""
    p = one(0.37, 2, 4)
    lp = path_for(p, 1.0)
    dt = 5e-4
    _, f = run(p, lp, 1.0, 3.0, dt)
    f = f[:, 0]
    last = f[-int(0.5 / dt):]
    assert (last.max() - last.min()) / f[-1] < 5e-4
    eq = vm.musculotendon_force(p, vm.initial_state(p, lp, 1.0), lp)[0]
    assert f[-1] == pytest.approx(eq, rel=1e-3)
    assert eq == pytest.approx(vm.isometric_force(p, vm.initial_state(p, lp, 1.0).L, 1.0)[0], rel=1e-9)


def test_step_converges_with_dt():
    """First-order scheme: a 0.6 s activation step at dt = 1 ms stays within 1 % F0 of dt = 0.1 ms."""
    p = one(0.37, 2, 4)
    lp = path_for(p, 1.05)
    _, fine = run(p, lp, 1.0, 0.6, 1e-4)
    _, coarse = run(p, lp, 1.0, 0.6, 1e-3)
    err = np.abs(fine[9::10, 0] - coarse[:, 0]).max() / p.f0[0]
    assert err < 0.01


def test_no_overshoot_with_a_short_stiff_tendon_at_coarse_dt():
    """L0 10.6 cm on a 6.5 mm tendon (tendon stiffness ~450 F0/L0), path oscillating 0.2 L0 at 2 Hz, active from
    50 ms: dt = 1 ms must track dt = 0.1 ms (a single linearised step from a slack tendon used to overshoot to 19 F0)."""
    p = vm.make_params(0.95e-4, 0.106, 0.0065, 1.26, 0.37, 2, 4)
    lp0 = p.l0 + p.l0t
    out = {}
    for dt in (1e-4, 1e-3):
        s = vm.initial_state(p, lp0, 0.0)
        f = []
        for i in range(int(round(0.6 / dt))):
            t = i * dt
            w = 2 * np.pi * 2.0
            s, fi = vm.step(p, s, lp0 + 0.2 * p.l0 * np.sin(w * t), 0.2 * p.l0 * w * np.cos(w * t),
                            vm.activation_at(t, 1.0, 0.05), dt)
            f.append(fi[0] / p.f0[0])
        out[dt] = np.array(f)
    assert out[1e-3].max() < out[1e-4].max() + 0.05
    assert np.abs(out[1e-3] - out[1e-4][9::10]).max() < 0.1


def test_initial_state_is_an_equilibrium():
    p = vm.make_params([1e-4, 2e-4, 0.5e-4], [0.05, 0.08, 0.03], [0.03, 0.01, 0.06], [1.2, 1.4, 1.1],
                       [0.37, 0.77, 0.23], [2, 4, 2], [4, 2, 4])
    for a in (0.0, 0.3, 1.0):
        lp = p.l0 * np.array([0.9, 1.1, 1.2]) + p.l0t
        s0 = vm.initial_state(p, lp, a)
        f0 = vm.musculotendon_force(p, s0, lp)
        s1, f1 = vm.step(p, s0, lp, 0.0, a, 1e-4)
        assert np.all(np.abs(f1 - f0) <= 1e-3 * f0 + 1e-6 * p.f0), (a, f1, f0)


def test_sag_of_fast_units():
    """Fast S starts at a_s1 = 1.76 (rest) and falls to a_s2 = 0.96 with T_s = 43 ms while f_eff >= 0.1."""
    p = one(0.0, 0, 4)
    s = vm.initial_state(p, path_for(p, 1.0), 0.0)
    assert np.allclose(s.S[p.n_rows_slow:, 0], 1.76)
    s, _ = run(p, path_for(p, 1.0), 1.0, 0.5, 1e-4, s)
    np.testing.assert_allclose(s.S[p.n_rows_slow:, 0], 0.96, atol=1e-3)


def test_yield_of_slow_fibres_during_shortening():
    p = one(1.0, 2, 0)
    lp0 = path_for(p, 1.2)
    s = vm.initial_state(p, lp0, 1.0)
    dt, v = 1e-4, -0.5 * p.l0[0]  # path shortening at 0.5 L0/s
    for i in range(2000):
        s, _ = vm.step(p, s, lp0 + v * i * dt, v, 1.0, dt)
    assert s.Y[0, 0] < 0.8  # target 1 - 0.35 (1 - exp(-|V|/0.1)) ~ 0.65 at 0.5 L0/s
    assert s.Y[1, 0] == 1.0  # fast: no yield


# ---- guards, vectorisation, Jacobian ----------------------------------------------------------------------------


def _mixed(n: int, rng: np.random.Generator, **kw) -> vm.MuscleParams:
    pats = [(0.6, 4, 3), (0.5, 3, 3), (0.3, 2, 4), (0.37, 3, 5), (0.77, 4, 2), (1.0, 2, 0), (0.0, 0, 4)]
    q = [pats[i % len(pats)] for i in range(n)]
    return vm.make_params(rng.uniform(0.2e-4, 2e-4, n), rng.uniform(0.02, 0.12, n), rng.uniform(0.005, 0.08, n),
                          rng.uniform(1.1, 1.42, n), [x[0] for x in q], [x[1] for x in q], [x[2] for x in q], **kw)


def _random_state(p: vm.MuscleParams, rng: np.random.Generator) -> vm.MuscleState:
    n, u = p.n, p.unit_pcsa.shape[0]
    L = rng.uniform(0.5, 1.6, n)
    V = rng.uniform(-9.15, 9.15, n)
    f_int, f_eff = rng.uniform(0, 2, (u, n)), rng.uniform(0, 2, (u, n))
    S = rng.uniform(0.96, 1.76, (u, n))
    L_eff = rng.uniform(0.5, 1.6, (u, n))
    Y = np.vstack([rng.uniform(0.65, 1.0, n), np.ones(n)])
    af = vm._af(p.kernel, L_eff, S * Y[p.kernel.type], f_eff)
    return vm.MuscleState(L=L, V=V, f_int=f_int, f_eff=f_eff, S=S, L_eff=L_eff, af=af, Y=Y)


@pytest.mark.parametrize("use_leff", [True, False])
def test_no_nan_for_random_reachable_inputs(use_leff):
    rng = np.random.default_rng(1)
    p = _mixed(200, rng, use_leff=use_leff)
    with np.errstate(over="raise", divide="raise", invalid="raise"):
        for dt in (1e-5, 1e-4, 1e-3):
            for _ in range(50):
                s = _random_state(p, rng)
                lp = p.l0 * s.L + p.l0t * rng.uniform(0.8, 1.1, p.n)
                vp = p.l0 * rng.uniform(-9.15, 9.15, p.n)
                s1, f = vm.step(p, s, lp, vp, rng.uniform(0, 1, p.n), dt)
                for x in (f, s1.L, s1.V, s1.f_int, s1.f_eff, s1.S, s1.L_eff, s1.af, s1.Y):
                    assert np.all(np.isfinite(x))
                assert np.all(f >= 0) and np.all((s1.af >= 0) & (s1.af <= 1))
        # a random walk of path, velocity and activation from the equilibrium start
        s = vm.initial_state(p, p.l0 + p.l0t, 0.0)
        for i in range(400):
            lp = p.l0 * rng.uniform(0.5, 1.6, p.n) + p.l0t
            s, f = vm.step(p, s, lp, p.l0 * rng.uniform(-9.15, 9.15, p.n), rng.uniform(0, 1, p.n), 1e-4)
            assert np.all(np.isfinite(f)) and np.all(np.isfinite(s.L))
        # the curves at and beyond the guard range
        L = np.array([0.0, 0.1, 0.4, 0.5123, 1.0, 1.72, 1.8, 3.0, 100.0])
        for t in TYPES:
            assert np.all(np.isfinite(vm.force_length(L, t)))
            for v in (-1e3, -9.15, -8.3, 0.0, 9.15, 1e3):
                assert np.all(np.isfinite(vm.force_velocity(v, L, t)))
            assert np.all(np.isfinite(vm.activation_frequency(2.0, L, t, S=1.76)))
        assert np.all(np.isfinite(vm.tendon_force(np.array([-10.0, 0.0, 1.0, 5.0, 100.0]))))


@pytest.mark.parametrize("t", TYPES)
def test_force_velocity_bounded_on_the_guarded_range(t):
    """Shortening FV stays in [0, 1] for every L in L_RANGE: the guard removes the fast curve's pole at L < 0.512 L0
    (denominator V_max + (c_v0 + c_v1 L) V = 0 inside [V_max, 0]); the kernel gives the same values."""
    L, V = np.meshgrid(np.linspace(*vm.L_RANGE, 141), np.linspace(C[t]["vmax"].value, 0.0, 201))
    L, V = L.ravel(), V.ravel()
    fv = vm.force_velocity(V, L, t)
    assert np.all((fv >= 0.0) & (fv <= 1.0))
    p = vm.make_params(np.full(L.size, 1e-4), 0.05, 0.03, 1.3, 1.0 if t == "slow" else 0.0, 2, 2)
    A = np.zeros((2, L.size))
    A[TYPES.index(t)] = 1.0
    f, _, _ = vm._ce(p.kernel, L, V, A, 0.0)
    fv_kernel = (f - vm.passive_pe1(L, 1.3) - vm.passive_pe2(L)) / vm.force_length(L, t)
    np.testing.assert_allclose(fv_kernel, fv, rtol=1e-9, atol=1e-9)


def test_vectorised_equals_element_by_element():
    rng = np.random.default_rng(2)
    p = _mixed(7, rng)
    singles = [vm.make_params(p.f0[i] / 50e4, p.l0[i], p.l0t[i], p.lmax[i], p.slow_fraction[i], p.n_slow[i],
                              p.n_fast[i]) for i in range(p.n)]
    lp0 = p.l0 * 1.05 + p.l0t
    s = vm.initial_state(p, lp0, 0.0)
    ss = [vm.initial_state(q, lp0[i], 0.0) for i, q in enumerate(singles)]
    dt = 2e-4
    for j in range(600):
        t = j * dt
        lp = lp0 + 0.1 * p.l0 * np.sin(2 * np.pi * 3 * t + np.arange(p.n))
        vp = 0.1 * p.l0 * 2 * np.pi * 3 * np.cos(2 * np.pi * 3 * t + np.arange(p.n))
        act = vm.activation_at(t, np.linspace(0.2, 1.0, p.n), np.linspace(0.0, 0.05, p.n))
        s, f = vm.step(p, s, lp, vp, act, dt)
        for i, q in enumerate(singles):
            ss[i], fi = vm.step(q, ss[i], lp[i], vp[i], act[i], dt)
            assert fi[0] == pytest.approx(f[i], rel=1e-12, abs=1e-12)
    assert f.max() > 0.2 * p.f0.min()


def test_implicit_step_jacobian_matches_finite_differences():
    """d/dL exact at V = 0 (the FV-length term is omitted by design); d/dV exact away from the V = 0 kink."""
    rng = np.random.default_rng(3)
    p = _mixed(40, rng)
    A = rng.uniform(0, 0.6, (2, p.n))
    L = rng.uniform(0.55, 1.6, p.n)
    L = np.where(np.abs(L - vm.GENERIC["lr2"].value) < 0.01, 0.75, L)
    h = 1e-6
    zero = np.zeros(p.n)
    _, dl, _ = vm._ce(p.kernel, L, zero, A, p.eta)
    fd = (vm._ce(p.kernel, L + h, zero, A, p.eta)[0] - vm._ce(p.kernel, L - h, zero, A, p.eta)[0]) / (2 * h)
    np.testing.assert_allclose(dl, fd, rtol=1e-5, atol=1e-6)
    V = rng.choice([-1, 1], p.n) * rng.uniform(0.05, 5.0, p.n)
    _, _, dv = vm._ce(p.kernel, L, V, A, p.eta)
    fd = (vm._ce(p.kernel, L, V + h, A, p.eta)[0] - vm._ce(p.kernel, L, V - h, A, p.eta)[0]) / (2 * h)
    np.testing.assert_allclose(dv, fd, rtol=1e-5, atol=1e-6)


def test_kernel_agrees_with_public_curves():
    rng = np.random.default_rng(4)
    p = _mixed(30, rng)
    L, V = rng.uniform(0.5, 1.6, p.n), rng.uniform(-9, 9, p.n)
    A = np.zeros((2, p.n))
    A[0] = 0.4
    f, _, _ = vm._ce(p.kernel, L, V, A, p.eta)
    ref = vm.passive_pe1(L, p.lmax, V, p.eta) + 0.4 * (vm.force_length(L, "slow") * vm.force_velocity(V, L, "slow")
                                                        + vm.passive_pe2(L))
    np.testing.assert_allclose(f, ref, rtol=1e-12, atol=1e-12)


def test_activation_at_is_a_step():
    np.testing.assert_array_equal(vm.activation_at(0.05, [1.0, 0.5], [0.025, 0.09]), [1.0, 0.0])


def test_bad_parameters_raise_one_clear_error():
    with pytest.raises(HeadneckError, match="pcsa"):
        vm.make_params(-1e-4, 0.05, 0.03, 1.3, 0.5, 2, 2)
    with pytest.raises(HeadneckError, match="lmax_ratio"):
        vm.make_params(1e-4, 0.05, 0.03, 0.9, 0.5, 2, 2)
    with pytest.raises(HeadneckError, match="motor_units"):
        vm.make_params(1e-4, 0.05, 0.03, 1.3, 0.5, 0, 2)
    with pytest.raises(HeadneckError, match="dt"):
        p = one(0.5, 2, 2)
        vm.step(p, vm.initial_state(p, path_for(p, 1.0)), path_for(p, 1.0), 0.0, 1.0, 0.0)


def test_every_constant_names_its_source():
    for table in (*vm.FIBRE_TYPES.values(), vm.GENERIC):
        for name, c in table.items():
            assert c.src in ("seed", "vm_ref") and len(c.where) > 5 and c.confidence in ("high", "medium", "low"), name
    assert set(vm.FIBRE_TYPES["slow"]) == set(vm.FIBRE_TYPES["fast"])


def test_params_from_the_default_spec():
    """The default spec's muscles convert to MuscleParams (units to SI, group composition, Table 5 unit counts)."""
    import yaml

    from headneck_cli import paths

    raw = yaml.safe_load((paths.DEFAULT_SPEC_DIR / "muscles.yaml").read_text())
    spec = vm.MuscleSpec(groups=raw["groups"], elements=raw["elements"])
    n = len(spec.elements)
    p = vm.params_from_spec(spec.groups, spec.elements, np.full(n, 0.03))
    assert p.n == n == 138
    e0 = spec.elements[0]
    g0 = next(g for g in spec.groups if g.name == e0.group)
    assert p.n_slow[0] == g0.motor_units_slow and p.n_fast[0] == g0.motor_units_fast
    assert np.all((p.lmax >= 1.1 - 1e-9) & (p.lmax <= 1.42 + 1e-9))
    assert np.all((p.slow_fraction > 0) & (p.slow_fraction < 1))
    np.testing.assert_allclose(p.unit_pcsa.sum(axis=0), 1.0, rtol=1e-12)
    s = vm.initial_state(p, p.l0 + p.l0t, 0.0)
    s, f = vm.step(p, s, p.l0 + p.l0t, 0.0, 1.0, 1e-4)
    assert np.all(np.isfinite(f))
