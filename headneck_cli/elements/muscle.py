"""Neck muscles: spec schema (this block) and the Virtual Muscle force law (below).

Spec: one element per entry, a path of sites (origin, one via point on each spanned vertebra, insertion;
seed 6.6), morphometry (PCSA, optimal fascicle length L0, L_max ratio) and its group's fibre composition
(seed Table 5). Tendon slack length = neutral path length - L0 and L0T = 1.05 x slack (seed 6.3) are
derived at build time from the compiled model, not stored.
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from headneck_cli.specs.provenance import Quantity, Strict


from headneck_cli.specs.geometry import Site as PathPoint  # noqa: E402  (site: body + global position at the initial posture)


class MuscleGroup(Strict):
    """A muscle group of seed Table 5 with its fibre composition and motor-unit counts."""

    name: str
    slow_fraction: Quantity = Field(description="slow-twitch fibre fraction (dimensionless or %)")
    motor_units_slow: int = Field(ge=0)
    motor_units_fast: int = Field(ge=0)
    composition_src: str = Field(description="source key of the fibre fractions and motor-unit counts")
    role: Literal["flexor", "extensor"]


class MuscleElement(Strict):
    name: str
    group: str
    side: Literal["L", "R"]
    path: list[PathPoint] = Field(min_length=2)
    pcsa: Quantity
    optimal_fascicle_length: Quantity
    lmax_ratio: Quantity = Field(description="L_max / L0 (seed 6.3: 1.1-1.42)")
    note: str | None = None


class MuscleSpec(Strict):
    groups: list[MuscleGroup]
    elements: list[MuscleElement]


# =====================================================================================================================
# Virtual Muscle 3.1.5 force law (Brown & Loeb 2000; Cheng, Brown & Loeb 2000), vectorised over elements x motor units.
#
# Equations: seed Table 3 (its transcription of Cheng et al. 2000), in the structure of VM 3.1.5 as described in the
# project's reference note (`vm_ref` = /work/shared/sources/virtual_muscle_reference.md, sections 1-6). Normalised
# inside the law as VM is: fascicle length L in L0, velocity V in L0/s (shortening < 0), forces in F0, frequencies in
# f0.5 of each fibre type; everything crossing the API is SI (m, m/s, N, s) except the state, which is normalised.
#
# Numerical scheme of `step` (state it when quoting results):
# * activation states (f_int, f_eff, S, Y, L_eff): exact solutions of their ODEs with coefficients (Tf, targets, L, V,
#   Af) frozen over the step -> unconditionally stable, no overshoot;
# * fascicle mechanics: VM's lumped fascicle-end mass (half the muscle mass) between tendon and CE (vm_ref 4),
#   integrated by linearly implicit (Rosenbrock-)Euler: one Newton step of backward Euler with the analytic stiffness
#   and damping of F_SE - F_CE. Stable at any dt tried (1 us .. 2 ms); first order. Use dt <= 1 ms (see tests).
#
# Guards (a NaN in MuJoCo ctrl silently resets the simulation):
# * L used in every curve is clipped to L_RANGE = [0.4, 1.8] L0, the state L too (then V = 0 at the stop);
# * nf >= NF_MIN = 0.1 (nf reaches 0 at L_eff = 1.72 L0 for slow fibres, vm_ref 6); Af's base >= 0;
# * FV shortening: V clipped at Vmax (FV = 0 beyond, VM lets it go negative) and 1 + cV0 + cV1 L >= FV_DEN_MARGIN,
#   which removes the pole of the fast-fibre curve at L < 0.512 L0 (inactive for L >= 0.523 L0);
# * lengthening and shortening branches are evaluated on V+ = max(V, 0) and V- = min(V, 0), so no branch ever divides by
#   zero; softplus curves via logaddexp (no overflow), their slopes as exp(z - softplus(z)) <= 1;
# * L_eff: 1 - Af >= ONE_MINUS_AF_MIN = 1e-3 (vm_ref 6); the mechanics' stiffness and damping are clipped >= 0 in the
#   implicit denominator; F_CE >= 0 (VM clips it too).
# =====================================================================================================================

import functools  # noqa: E402
import math  # noqa: E402
from dataclasses import dataclass  # noqa: E402

import numpy as np  # noqa: E402
from numpy.typing import ArrayLike, NDArray  # noqa: E402

from headneck_cli.errors import HeadneckError  # noqa: E402

Arr = NDArray[np.float64]

# ---- constants with provenance --------------------------------------------------------------------------------------

#: citation keys used below (entries for citations.yaml):
#: seed   = the seed paper (Tables 3-5, sections 6.2-6.4, 8.5); Tables 3-4 transcribe Cheng et al. 2000
#: vm_ref = shared/sources/virtual_muscle_reference.md (VM 3.1.5/4.0 sources and implementation counts; sections cited)


@dataclass(frozen=True)
class Const:
    """One model constant: SI (or normalised) value, unit, citation key, table cell / section, confidence."""

    value: float
    unit: str
    src: str
    where: str
    confidence: str
    note: str = ""


def _c(value: float, unit: str, src: str, where: str, confidence: str = "high", note: str = "") -> Const:
    return Const(float(value), unit, src, where, confidence, note)


_MS = 1e-3  # Table 3 prints time constants in ms; stored here in s
_NA = math.inf  # "not applicable" (cell printed '-'): an infinite time constant or scale = no dynamics, exactly

#: Fibre types in recruitment order (seed Table 4: rank 1 slow, rank 2 fast).
FIBRE_ORDER: tuple[str, str] = ("slow", "fast")

FIBRE_TYPES: dict[str, dict[str, Const]] = {
    "slow": {
        "omega": _c(1.12, "1", "seed", "Table 3, FL, slow omega"),
        "beta": _c(2.30, "1", "seed", "Table 3, FL, slow beta"),
        "rho": _c(1.62, "1", "seed", "Table 3, FL, slow rho"),
        "vmax": _c(-7.88, "L0/s", "seed", "Table 3, FV, slow V_max"),
        "cv0": _c(5.88, "1", "seed", "Table 3, FV, slow c_v0"),
        "cv1": _c(0.0, "1", "seed", "Table 3, FV, slow c_v1"),
        "av0": _c(-4.70, "1", "seed", "Table 3, FV, slow a_v0"),
        "av1": _c(8.41, "1", "seed", "Table 3, FV, slow a_v1"),
        "av2": _c(-5.34, "1", "seed", "Table 3, FV, slow a_v2"),
        "bv": _c(0.35, "L0/s", "seed", "Table 3, FV, slow b_v"),
        "af": _c(0.56, "1", "seed", "Table 3, Af, slow a_f"),
        "nf0": _c(2.1, "1", "seed", "Table 3, Af, slow n_f0"),
        "nf1": _c(5.0, "1", "seed", "Table 3, Af, slow n_f1"),
        "tf1": _c(24.2 * _MS, "s", "seed", "Table 3, rise/fall, slow T_f1 = 24.2 ms",
                  note="human values (cat soleus x 8.5/12, vm_ref 5); not the cat 34.3 ms some codes use"),
        "tf2": _c(16.0 * _MS, "s", "seed", "Table 3, rise/fall, slow T_f2 = 16 ms"),
        "tf3": _c(33.2 * _MS, "s", "seed", "Table 3, rise/fall, slow T_f3 = 33.2 ms"),
        "tf4": _c(17.8 * _MS, "s", "seed", "Table 3, rise/fall, slow T_f4 = 17.8 ms"),
        "as1": _c(1.0, "1", "seed", "Table 3, sag, slow a_s1"),
        "as2": _c(1.0, "1", "seed", "Table 3, sag, slow a_s2"),
        "ts": _c(_NA, "s", "seed", "Table 3, sag, slow T_s printed '-'", note="no sag (a_s1 = a_s2): S = 1"),
        "cy": _c(0.35, "1", "seed", "Table 3, yield, slow c_Y"),
        "vy": _c(0.1, "L0/s", "seed", "Table 3, yield, slow V_Y"),
        "ty": _c(200.0 * _MS, "s", "seed", "Table 3, yield, slow T_Y = 200 ms"),
        "v05": _c(-1.0, "L0/s", "seed", "Table 4, slow V_0.5", note="already folded into V_max and b_v"),
        "f05": _c(12.0, "pps", "seed", "Table 4, slow f_0.5", note="frequencies are in f0.5 units; folded into T_f"),
        "fmin": _c(0.5, "f0.5", "vm_ref", "section 3: VM315-BFT default, also HBP, NAG", "medium",
                   "whether Cheng 2000's human types keep the default is unverified"),
        "fmax": _c(2.0, "f0.5", "vm_ref", "section 3: VM315-BFT default, also HBP, NAG", "medium",
                   "whether Cheng 2000's human types keep the default is unverified"),
    },
    "fast": {
        "omega": _c(0.75, "1", "seed", "Table 3, FL, fast omega"),
        "beta": _c(1.55, "1", "seed", "Table 3, FL, fast beta"),
        "rho": _c(2.12, "1", "seed", "Table 3, FL, fast rho"),
        "vmax": _c(-9.15, "L0/s", "seed", "Table 3, FV, fast V_max"),
        "cv0": _c(-5.70, "1", "seed", "Table 3, FV, fast c_v0"),
        "cv1": _c(9.18, "1", "seed", "Table 3, FV, fast c_v1"),
        "av0": _c(-1.53, "1", "seed", "Table 3, FV, fast a_v0"),
        "av1": _c(0.0, "1", "seed", "Table 3, FV, fast a_v1"),
        "av2": _c(0.0, "1", "seed", "Table 3, FV, fast a_v2"),
        "bv": _c(0.69, "L0/s", "vm_ref", "section 3: IMPL(3) (HBP, NAG, CML agree)", "medium",
                 "missing in the seed's Table 3 extraction"),
        "af": _c(0.56, "1", "seed", "Table 3, Af, fast a_f"),
        "nf0": _c(2.1, "1", "seed", "Table 3, Af, fast n_f0"),
        "nf1": _c(3.3, "1", "seed", "Table 3, Af, fast n_f1"),
        "tf1": _c(20.6 * _MS, "s", "seed", "Table 3, rise/fall, fast T_f1 = 20.6 ms",
                  note="used unscaled as printed (vm_ref 5: not rescaled by 34/20 pps)"),
        "tf2": _c(13.6 * _MS, "s", "seed", "Table 3, rise/fall, fast T_f2 = 13.6 ms"),
        "tf3": _c(28.2 * _MS, "s", "seed", "Table 3, rise/fall, fast T_f3 = 28.2 ms"),
        "tf4": _c(15.1 * _MS, "s", "vm_ref", "section 3: IMPL(2) (HBP, NAG) 15.1 ms", "medium",
                  "missing in the seed's Table 3 extraction"),
        "as1": _c(1.76, "1", "seed", "Table 3, sag, fast a_s1"),
        "as2": _c(0.96, "1", "seed", "Table 3, sag, fast a_s2"),
        "ts": _c(43.0 * _MS, "s", "seed", "Table 3, sag, fast T_s = 43 ms"),
        "cy": _c(0.0, "1", "seed", "Table 3, yield, fast c_Y = 0 (no yield): Y = 1"),
        "vy": _c(_NA, "L0/s", "seed", "Table 3, yield, fast V_Y printed '-'", note="not used (c_Y = 0)"),
        "ty": _c(_NA, "s", "seed", "Table 3, yield, fast T_Y printed '-'", note="not used (c_Y = 0)"),
        "v05": _c(-1.67, "L0/s", "seed", "Table 4, fast V_0.5", note="already folded into V_max and b_v"),
        "f05": _c(20.0, "pps", "seed", "Table 4, fast f_0.5", note="frequencies are in f0.5 units; folded into T_f"),
        "fmin": _c(0.5, "f0.5", "vm_ref", "section 3: VM315-BFT default, also HBP, NAG", "medium",
                   "whether Cheng 2000's human types keep the default is unverified"),
        "fmax": _c(2.0, "f0.5", "vm_ref", "section 3: VM315-BFT default, also HBP, NAG", "medium",
                   "whether Cheng 2000's human types keep the default is unverified"),
    },
}

#: Constants shared by all fibre types (seed Table 3 prints the fast cells "(same as slow twitch)").
GENERIC: dict[str, Const] = {
    "c1": _c(23.0, "1", "seed", "Table 3, PE1 c_1"),
    "k1": _c(0.046, "1", "seed", "Table 3, PE1 k_1"),
    "lr1": _c(1.17, "1", "seed", "Table 3, PE1 L_r1 (in units of L_max)"),
    "eta": _c(0.001, "F0/(L0/s)", "seed", "Table 3, PE1 eta (slow column; generic)", "medium",
              "chosen over the VM 3.1.5 software default 0.01 (vm_ref 3): seed and the CellML transcription of "
              "Cheng 2000 both give 0.001; 0.01 is VM's stabiliser for explicit solvers, which the implicit "
              "scheme here does not need. Selectable via make_params(eta=...)"),
    "c2": _c(-0.020, "1", "seed", "Table 3, PE2 c_2"),
    "k2": _c(-21.0, "1", "seed", "Table 3, PE2 k_2"),
    "lr2": _c(0.70, "L0", "seed", "Table 3, PE2 L_r2"),
    "ct": _c(27.8, "1", "seed", "Table 3, SE c^T"),
    "kt": _c(0.0047, "1", "seed", "Table 3, SE k^T"),
    "lrt": _c(0.964, "L0T", "seed", "Table 3, SE L_r^T"),
    "tl": _c(0.088 * _MS, "L0^2 s", "seed", "Table 3, activation delay T_L printed '(ms) 0.088'", "low",
             "unit unresolved (vm_ref 6). Chosen 0.088 ms: the unit printed by the seed and by CML, and VM 3.1.5 "
             "divides T_L by 1000 like the other ms constants. Alternative 0.088 s makes L_eff ~1000x slower "
             "(~9 s for a 0.1 L0 step). Selectable via make_params(tl_s=...)"),
    "sigma_sim": _c(50.0e4, "Pa", "seed", "section 8.5: simulations used 50 N/cm^2 (default here)"),
    "sigma_table": _c(31.8e4, "Pa", "seed", "Table 4 specific tension 31.8 N/cm^2 (VM default)"),
    "density": _c(1060.0, "kg/m^3", "vm_ref", "section 3: 1.06 g/cm^3 (VM40-BM, VM40-SF)"),
    "mass_fraction": _c(0.5, "1", "vm_ref", "section 4: lumped fascicle-end mass = half the muscle mass (VM315-CSB)"),
    "ur": _c(0.8, "1", "vm_ref", "section 3/5: recruitment U_r default 0.8 (VM40-BM, NAG)", "low",
             "the seed does not state U_r"),
    "u_th_min": _c(0.001, "1", "vm_ref", "section 5: first threshold max(0.001, Ur C_k)"),
    "sag_fenv": _c(0.1, "f0.5", "seed", "Table 3, sag switch f_eff >= 0.1"),
    "sarcomere": _c(2.7e-6, "m", "seed", "Table 4 optimal sarcomere length 2.7 um",
                    note="informative: FL and PE2 constants above are already those at 2.7 um (vm_ref 5)"),
}

# ---- numerical guards (ours, documented above; not physical constants) ---------------------------------------------
L_RANGE: tuple[float, float] = (0.4, 1.8)
NF_MIN = 0.1
ONE_MINUS_AF_MIN = 1e-3
FV_DEN_MARGIN = 0.1


def _type_row(name: str) -> Arr:
    return np.array([FIBRE_TYPES[t][name].value for t in FIBRE_ORDER])


class _T:
    """Per-fibre-type constants as (2,) rows in FIBRE_ORDER (broadcast against (N, 2) arrays)."""

    omega, beta, rho = _type_row("omega"), _type_row("beta"), _type_row("rho")
    vmax, cv0, cv1 = _type_row("vmax"), _type_row("cv0"), _type_row("cv1")
    av0, av1, av2, bv = _type_row("av0"), _type_row("av1"), _type_row("av2"), _type_row("bv")
    cy, vy, ty = _type_row("cy"), _type_row("vy"), _type_row("ty")


_G = {k: c.value for k, c in GENERIC.items()}
_C1, _K1, _LR1 = _G["c1"], _G["k1"], _G["lr1"]
_C2, _K2, _LR2 = _G["c2"], _G["k2"], _G["lr2"]
_CT, _KT, _LRT = _G["ct"], _G["kt"], _G["lrt"]


# ---- parameters and state -------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class MuscleParams:
    """Per-element parameters (arrays over N elements) and the motor-unit layout (N x U).

    Columns 0..n_cols_slow-1 hold slow units, the rest fast units; unused columns have zero PCSA and are never
    recruited. Build with :func:`make_params`.
    """

    f0: Arr  # N, F0 = PCSA x specific tension
    l0: Arr  # m, optimal fascicle length
    l0t: Arr  # m, tendon length at F0 (seed 6.3: 1.05 x slack)
    lmax: Arr  # L0, fascicle length at the maximal anatomical length (seed 6.3: 1.1-1.42)
    mass: Arr  # kg, lumped fascicle-end mass (half the muscle mass, vm_ref 4)
    slow_fraction: Arr  # 1, fraction of PCSA in slow fibres (fast = 1 - slow)
    n_slow: NDArray[np.int64]
    n_fast: NDArray[np.int64]
    unit_pcsa: Arr  # N x U, fraction of the muscle PCSA in each unit (rows sum to 1)
    unit_threshold: Arr  # N x U, recruitment threshold on the activation (2.0 = unused column)
    unit_gain: Arr  # N x U, (fmax - fmin) / (1 - threshold)
    n_cols_slow: int
    eta: float  # F0/(L0/s)
    tl: float  # L0^2 s
    use_leff: bool  # True: VM 3.1.5 L_eff state; False: VM 4.0 (L_eff = L)

    @property
    def n(self) -> int:
        return int(self.f0.shape[0])


@dataclass(frozen=True)
class MuscleState:
    """Normalised Virtual Muscle state (arrays): L [L0], V [L0/s] per element; per unit (N x U) f_int, f_eff
    [f0.5], S, L_eff [L0] and the cached Af of this state; Y per element and fibre type (N x 2)."""

    L: Arr
    V: Arr
    f_int: Arr
    f_eff: Arr
    S: Arr
    L_eff: Arr
    af: Arr
    Y: Arr


def _arr(x: ArrayLike, n: int, name: str) -> Arr:
    a = np.broadcast_to(np.asarray(x, dtype=float), (n,)).copy()
    if not np.all(np.isfinite(a)):
        raise HeadneckError("must be finite", field=name)
    return a


def make_params(
    pcsa_m2: ArrayLike,
    l0_m: ArrayLike,
    l0t_m: ArrayLike,
    lmax_ratio: ArrayLike,
    slow_fraction: ArrayLike,
    n_slow: ArrayLike,
    n_fast: ArrayLike,
    *,
    specific_tension_pa: float = GENERIC["sigma_sim"].value,
    eta: float = GENERIC["eta"].value,
    tl_s: float = GENERIC["tl"].value,
    ur: float = GENERIC["ur"].value,
    use_leff: bool = True,
) -> MuscleParams:
    """Build element parameters. Units per type apportioned by VM's "default" rule (vm_ref 5): unit j of a type of
    rank RR with N units gets frac (RR + j) / sum_i (RR + i); thresholds U_th = max(0.001, Ur x cumulative PCSA
    including the unit), slow units first. F0 = PCSA x specific tension (default 50 N/cm^2, seed 8.5; Table 4's
    31.8 N/cm^2 is GENERIC["sigma_table"]). Lumped mass = 0.5 x 1060 kg/m^3 x PCSA x L0 (vm_ref 4)."""
    pcsa = np.atleast_1d(np.asarray(pcsa_m2, dtype=float))
    n = pcsa.shape[0]
    l0, l0t, lmax = _arr(l0_m, n, "l0"), _arr(l0t_m, n, "l0t"), _arr(lmax_ratio, n, "lmax_ratio")
    fs = _arr(slow_fraction, n, "slow_fraction")
    ns = np.broadcast_to(np.asarray(n_slow), (n,)).astype(np.int64)
    nfst = np.broadcast_to(np.asarray(n_fast), (n,)).astype(np.int64)
    checks = [
        (pcsa, "pcsa", "must be > 0"), (l0, "l0", "must be > 0"), (l0t, "l0t", "must be > 0"),
        (lmax - 1.0, "lmax_ratio", "must be > 1 (L_max is in units of L0)"),
    ]
    for a, field, reason in checks:
        if not np.all(np.isfinite(a) & (a > 0)):
            raise HeadneckError(f"{reason}; got {a[~(np.isfinite(a) & (a > 0))][0]!r}", field=field)
    if np.any((fs < 0) | (fs > 1)):
        raise HeadneckError("must lie in [0, 1]", field="slow_fraction")
    if np.any((ns < 0) | (nfst < 0)) or np.any((fs > 0) & (ns == 0)) or np.any((fs < 1) & (nfst == 0)):
        raise HeadneckError("each fibre type with a non-zero fraction needs >= 1 motor unit", field="motor_units")
    if not (0 < ur <= 1):
        raise HeadneckError(f"U_r must lie in (0, 1]; got {ur}", field="ur")
    if not (specific_tension_pa > 0 and eta >= 0 and tl_s > 0):
        raise HeadneckError("specific tension and T_L must be > 0, eta >= 0", field="vm_constants")

    ws, wf = max(1, int(ns.max())), max(1, int(nfst.max()))
    u = ws + wf
    upcsa = np.zeros((n, u))
    for i in range(n):
        for col0, cnt, frac, rank in ((0, ns[i], fs[i], 1), (ws, nfst[i], 1.0 - fs[i], 2)):
            if cnt:
                w = rank + np.arange(1, cnt + 1, dtype=float)
                upcsa[i, col0:col0 + cnt] = frac * w / w.sum()
    used = np.zeros((n, u), dtype=bool)
    used[:, :ws] = np.arange(ws)[None, :] < ns[:, None]
    used[:, ws:] = np.arange(wf)[None, :] < nfst[:, None]
    cum = np.cumsum(upcsa, axis=1)  # slow block first = recruitment order
    th = np.where(used, np.maximum(_G["u_th_min"], ur * cum), 2.0)
    col = _columns(ws, wf)
    gain = (col.fmax - col.fmin) / np.maximum(1.0 - th, 1e-6)
    f0 = pcsa * specific_tension_pa
    mass = _G["mass_fraction"] * _G["density"] * pcsa * l0
    return MuscleParams(
        f0=f0, l0=l0, l0t=l0t, lmax=lmax, mass=mass, slow_fraction=fs, n_slow=ns, n_fast=nfst,
        unit_pcsa=upcsa, unit_threshold=th, unit_gain=gain, n_cols_slow=ws,
        eta=float(eta), tl=float(tl_s), use_leff=bool(use_leff),
    )


@dataclass(frozen=True)
class _Cols:
    type: NDArray[np.int64]  # (U,) fibre-type index of each column
    starts: NDArray[np.int64]  # reduceat starts of the two type blocks
    af: Arr
    nf0: Arr
    nf1: Arr
    tf1: Arr
    tf2: Arr
    tf3: Arr
    tf4: Arr
    as1: Arr
    as2: Arr
    ts: Arr
    fmin: Arr
    fmax: Arr


@functools.lru_cache(maxsize=32)
def _columns(ws: int, wf: int) -> _Cols:
    t = np.array([0] * ws + [1] * wf, dtype=np.int64)

    def row(name: str) -> Arr:
        return _type_row(name)[t][None, :]

    return _Cols(t, np.array([0, ws]), *(row(k) for k in
                 ("af", "nf0", "nf1", "tf1", "tf2", "tf3", "tf4", "as1", "as2", "ts", "fmin", "fmax")))


# ---- curves (normalised; public for tests and plots) ----------------------------------------------------------------


def _clipL(L: ArrayLike) -> Arr:
    return np.clip(np.asarray(L, dtype=float), *L_RANGE)


def _fibre(fibre: str) -> int:
    if fibre not in FIBRE_ORDER:
        raise HeadneckError(f"unknown fibre type {fibre!r} (known: {', '.join(FIBRE_ORDER)})", field="fibre")
    return FIBRE_ORDER.index(fibre)


def force_length(L: ArrayLike, fibre: str) -> Arr:
    """FL(L) = exp(-|(L^beta - 1)/omega|^rho) (seed Table 3), L in L0 (clipped to L_RANGE)."""
    k = _fibre(fibre)
    Lc = _clipL(L)
    return np.exp(-np.abs((Lc ** _T.beta[k] - 1.0) / _T.omega[k]) ** _T.rho[k])


def force_velocity(V: ArrayLike, L: ArrayLike, fibre: str) -> Arr:
    """FV(V, L) (seed Table 3; '+' in the shortening denominator, vm_ref 2). V in L0/s, shortening < 0."""
    k = _fibre(fibre)
    V = np.asarray(V, dtype=float)
    Lc = _clipL(L)
    vmax = _T.vmax[k]
    vn = np.clip(V, vmax, 0.0)
    vp = np.maximum(V, 0.0)
    c = np.maximum(_T.cv0[k] + _T.cv1[k] * Lc, FV_DEN_MARGIN - 1.0)
    fv_s = (vmax - vn) / (vmax + c * vn)
    a = _T.av0[k] + _T.av1[k] * Lc + _T.av2[k] * Lc * Lc
    fv_l = (_T.bv[k] - a * vp) / (_T.bv[k] + vp)
    return fv_s + fv_l - 1.0


def activation_frequency(f_eff: ArrayLike, L_eff: ArrayLike, fibre: str, Y: ArrayLike = 1.0, S: ArrayLike = 1.0) -> Arr:
    """Af = 1 - exp(-(Y S f_eff / (af nf))^nf), nf = nf0 + nf1 (1/L_eff - 1) (seed Table 3); f_eff in f0.5."""
    k = _fibre(fibre)
    row = {n: _type_row(n)[k] for n in ("af", "nf0", "nf1")}
    nf = np.maximum(row["nf0"] + row["nf1"] * (1.0 / _clipL(L_eff) - 1.0), NF_MIN)
    base = np.maximum(np.asarray(Y, float) * np.asarray(S, float) * np.asarray(f_eff, float), 0.0) / (row["af"] * nf)
    return 1.0 - np.exp(-(base**nf))


def passive_pe1(L: ArrayLike, lmax: ArrayLike, V: ArrayLike = 0.0, eta: float = GENERIC["eta"].value) -> Arr:
    """F_PE1 = c1 k1 ln(1 + exp((L/Lmax - Lr1)/k1)) + eta V (seed Table 3); L, Lmax in L0, V in L0/s; in F0."""
    z = (_clipL(L) / np.asarray(lmax, float) - _LR1) / _K1
    return _C1 * _K1 * np.logaddexp(0.0, z) + eta * np.asarray(V, float)


def passive_pe2(L: ArrayLike) -> Arr:
    """F_PE2 = min(0, c2 (exp(k2 (L - Lr2)) - 1)) (seed Table 3), in F0; VM multiplies it by Af (vm_ref 2)."""
    return np.minimum(0.0, _C2 * np.expm1(_K2 * (_clipL(L) - _LR2)))


def tendon_force(LT: ArrayLike) -> Arr:
    """F_SE = cT kT ln(1 + exp((L_T - LrT)/kT)) (seed Table 3); L_T in L0T, force in F0."""
    return _CT * _KT * np.logaddexp(0.0, (np.asarray(LT, float) - _LRT) / _KT)


# ---- vectorised internals -------------------------------------------------------------------------------------------


def _ce(p: MuscleParams, Lc: Arr, V: Arr, A: Arr) -> tuple[Arr, Arr, Arr]:
    """Normalised CE force (before the >= 0 clip) and its partials d/dL, d/dV, for (N,) Lc, V and (N, 2) recruited
    active PCSA A_t = sum_u PCSA_u Af_u. F_CE/F0 = PE1 + sum_t A_t (FL_t FV_t + PE2) (vm_ref 2)."""
    L2 = Lc[:, None]
    V2 = V[:, None]
    # FL (N, 2)
    lb = L2**_T.beta
    u = (lb - 1.0) / _T.omega
    au = np.abs(u)
    aur1 = au ** (_T.rho - 1.0)
    fl = np.exp(-aur1 * au)
    dfl = -fl * _T.rho * aur1 * np.sign(u) * _T.beta * lb / (L2 * _T.omega)
    # FV (N, 2), branches on V- and V+ (never divide by zero)
    vn = np.clip(V2, _T.vmax, 0.0)
    vp = np.maximum(V2, 0.0)
    c = np.maximum(_T.cv0 + _T.cv1 * L2, FV_DEN_MARGIN - 1.0)
    den_s = _T.vmax + c * vn
    num_s = _T.vmax - vn
    a = _T.av0 + (_T.av1 + _T.av2 * L2) * L2
    den_l = _T.bv + vp
    fv = num_s / den_s + (_T.bv - a * vp) / den_l - 1.0
    dfv_dL = -num_s * _T.cv1 * vn / (den_s * den_s) - (_T.av1 + 2.0 * _T.av2 * L2) * vp / den_l
    dfv_dV = np.where(
        V2 > 0.0, -_T.bv * (1.0 + a) / (den_l * den_l), (V2 >= _T.vmax) * (-_T.vmax * (1.0 + c) / (den_s * den_s))
    )
    # PE2 (x Af), PE1 with viscosity
    e2 = np.exp(_K2 * (Lc - _LR2))
    neg = e2 > 1.0
    pe2 = np.where(neg, _C2 * (e2 - 1.0), 0.0)
    dpe2 = np.where(neg, _C2 * _K2 * e2, 0.0)
    z = (Lc / p.lmax - _LR1) / _K1
    sp = np.logaddexp(0.0, z)
    f = _C1 * _K1 * sp + p.eta * V + (A * (fl * fv + pe2[:, None])).sum(1)
    dL = _C1 * np.exp(z - sp) / p.lmax + (A * (dfl * fv + fl * dfv_dL + dpe2[:, None])).sum(1)
    dV = p.eta + (A * fl * dfv_dV).sum(1)
    return f, dL, dV


def _af(p: MuscleParams, col: _Cols, L_eff: Arr, Y: Arr, S: Arr, f_eff: Arr) -> Arr:
    Le = np.clip(L_eff, *L_RANGE)
    nf = np.maximum(col.nf0 + col.nf1 * (1.0 / Le - 1.0), NF_MIN)
    base = np.maximum(Y[:, col.type] * S * f_eff, 0.0) / (col.af * nf)
    return 1.0 - np.exp(-(base**nf))


def _fenv(p: MuscleParams, col: _Cols, activation: Arr) -> Arr:
    """Natural discrete recruitment (vm_ref 5): f_env = fmin + (fmax - fmin)(U - U_th)/(1 - U_th) for U >= U_th."""
    du = activation[:, None] - p.unit_threshold
    return np.where(du >= 0.0, col.fmin + p.unit_gain * du, 0.0)


def _activation(p: MuscleParams, activation: ArrayLike) -> Arr:
    a = np.broadcast_to(np.asarray(activation, dtype=float), (p.n,))
    return np.clip(a, 0.0, 1.0)


def _steady(p: MuscleParams, col: _Cols, a: Arr, L: Arr) -> tuple[Arr, Arr, Arr, Arr, Arr]:
    """Steady activation states at constant U and fascicle length L, V = 0: f_int = f_eff = f_env, S = a_s(f_env),
    Y = 1, L_eff = L. Returns f_env, S, Y, L_eff, Af."""
    fenv = _fenv(p, col, a)
    S = np.where(fenv >= _G["sag_fenv"], col.as2, col.as1)
    Y = np.ones((p.n, 2))
    L_eff = np.broadcast_to(np.clip(L, *L_RANGE)[:, None], fenv.shape).copy()
    return fenv, S, Y, L_eff, _af(p, col, L_eff, Y, S, fenv)


def _active_pcsa(p: MuscleParams, col: _Cols, af: Arr) -> Arr:
    return np.add.reduceat(p.unit_pcsa * af, col.starts, axis=1)


# ---- public API -----------------------------------------------------------------------------------------------------


def activation_at(t: float, level: ArrayLike, onset_delay: ArrayLike) -> Arr:
    """Seed 6.4: activation steps from 0 to ``level`` at t = ``onset_delay`` (s), per element."""
    return np.where(t >= np.asarray(onset_delay, float), np.asarray(level, float), 0.0)


def isometric_force(params: MuscleParams, fascicle_length: ArrayLike, activation: ArrayLike) -> Arr:
    """Steady isometric CE force [N] at a normalised fascicle length (L0 units), V = 0, constant activation 0-1."""
    p = params
    col = _columns(p.n_cols_slow, p.unit_pcsa.shape[1] - p.n_cols_slow)
    Lc = np.clip(np.broadcast_to(np.asarray(fascicle_length, float), (p.n,)), *L_RANGE)
    *_, af = _steady(p, col, _activation(p, activation), Lc)
    f, _, _ = _ce(p, Lc, np.zeros(p.n), _active_pcsa(p, col, af))
    return p.f0 * np.maximum(f, 0.0)


def initial_state(params: MuscleParams, path_length: ArrayLike, activation: ArrayLike = 0.0) -> MuscleState:
    """Isometric equilibrium start: steady activation states for ``activation`` and the fascicle length L at which
    F_SE((L_path - L0 L)/L0T) = F_CE(L, V = 0), found by bisection on L_RANGE (V = 0, L_eff = L). VM itself starts
    from a closed-form passive estimate with L_eff = 1 and S = a_s1 (vm_ref 4); here the exact steady state."""
    p = params
    col = _columns(p.n_cols_slow, p.unit_pcsa.shape[1] - p.n_cols_slow)
    a = _activation(p, activation)
    lp = _arr(path_length, p.n, "path_length")
    zeros = np.zeros(p.n)

    def resid(L: Arr) -> Arr:
        *_, af = _steady(p, col, a, L)
        f, _, _ = _ce(p, L, zeros, _active_pcsa(p, col, af))
        return tendon_force((lp - p.l0 * L) / p.l0t) - np.maximum(f, 0.0)

    lo, hi = np.full(p.n, L_RANGE[0]), np.full(p.n, L_RANGE[1])
    for _ in range(60):  # resid decreases with L; bracket shrinks to round-off
        mid = 0.5 * (lo + hi)
        pos = resid(mid) > 0.0
        lo, hi = np.where(pos, mid, lo), np.where(pos, hi, mid)
    L = 0.5 * (lo + hi)
    fenv, S, Y, L_eff, af = _steady(p, col, a, L)
    return MuscleState(L=L, V=zeros, f_int=fenv.copy(), f_eff=fenv, S=S, L_eff=L_eff, af=af, Y=Y)


def musculotendon_force(params: MuscleParams, state: MuscleState, path_length: ArrayLike) -> Arr:
    """Tendon (= musculotendon) force [N] of a state at a path length [m] (seed Table 3, F_SE)."""
    p = params
    return p.f0 * tendon_force((np.asarray(path_length, float) - p.l0 * state.L) / p.l0t)


def step(
    params: MuscleParams,
    state: MuscleState,
    path_length: ArrayLike,
    path_velocity: ArrayLike,
    activation: ArrayLike,
    dt: float,
) -> tuple[MuscleState, Arr]:
    """Advance the Virtual Muscle state by dt [s] from the musculotendon path length [m] and velocity [m/s] at the
    start of the step and the activation 0-1; returns the new state and the tendon force [N] at the end of the step
    (path length extrapolated by path_velocity x dt). Scheme: see the block comment above (exact activation
    updates, linearly implicit Euler for the fascicle mass; stable for any dt, accurate for dt <= 1 ms)."""
    p, s = params, state
    if not dt > 0:
        raise HeadneckError(f"dt must be > 0; got {dt!r}", field="dt")
    col = _columns(p.n_cols_slow, p.unit_pcsa.shape[1] - p.n_cols_slow)
    a = _activation(p, activation)
    Lc = np.clip(s.L, *L_RANGE)
    L2 = Lc[:, None]

    # -- activation dynamics (per unit), coefficients frozen over the step
    fenv = _fenv(p, col, a)
    tf = np.where(s.f_int >= s.f_eff, col.tf1 * (L2 * L2) + col.tf2 * fenv, (col.tf3 + col.tf4 * s.af) / L2)
    r = dt / tf
    e = np.exp(-r)
    d_int = s.f_int - fenv
    f_int = fenv + d_int * e
    f_eff = fenv + (s.f_eff - fenv + d_int * r) * e  # exact solution of the two-stage cascade
    a_s = np.where(s.f_eff >= _G["sag_fenv"], col.as2, col.as1)
    S = a_s + (s.S - a_s) * np.exp(-dt / col.ts)
    y_t = 1.0 - _T.cy * (1.0 - np.exp(-np.abs(s.V)[:, None] / _T.vy))
    Y = y_t + (s.Y - y_t) * np.exp(-dt / _T.ty)
    if p.use_leff:  # dL_eff/dt = (L - L_eff)^3 / (T_L (1 - Af)), exact: x = x0 / sqrt(1 + 2 dt x0^2 / tau)
        x = s.L_eff - L2
        tau = p.tl * np.maximum(1.0 - s.af, ONE_MINUS_AF_MIN)
        L_eff = L2 + x / np.sqrt(1.0 + (2.0 * dt) * x * x / tau)
    else:
        L_eff = np.broadcast_to(L2, s.L_eff.shape).copy()
    af = _af(p, col, L_eff, Y, S, f_eff)

    # -- fascicle mechanics: m dv/dt = F_SE - F_CE, linearly implicit Euler (normalised by F0 per element)
    f, dfdL, dfdV = _ce(p, Lc, s.V, _active_pcsa(p, col, af))
    pos = f > 0.0
    lp = np.asarray(path_length, float) + np.asarray(path_velocity, float) * dt
    zt = ((lp - p.l0 * s.L) / p.l0t - _LRT) / _KT
    spt = np.logaddexp(0.0, zt)
    resid = _CT * _KT * spt - np.where(pos, f, 0.0)  # F0
    k = np.maximum(np.where(pos, dfdL, 0.0) / p.l0 + _CT * np.exp(zt - spt) / p.l0t, 0.0)  # F0/m
    c = np.maximum(np.where(pos, dfdV, 0.0) / p.l0, 0.0)  # F0 s/m
    v = s.V * p.l0
    dv = (resid - k * dt * v) * dt / (p.mass / p.f0 + (k * dt + c) * dt)
    v = v + dv
    L = s.L + dt * v / p.l0
    V = v / p.l0
    out = (L < L_RANGE[0]) | (L > L_RANGE[1])
    if out.any():  # hard stop at the guard range
        L = np.clip(L, *L_RANGE)
        V = np.where(out, 0.0, V)
    force = p.f0 * _CT * _KT * np.logaddexp(0.0, ((lp - p.l0 * L) / p.l0t - _LRT) / _KT)
    return MuscleState(L=L, V=V, f_int=f_int, f_eff=f_eff, S=S, L_eff=L_eff, af=af, Y=Y), force


