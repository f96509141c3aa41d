"""Native kernel: the element laws (`disc.c`, `ligament.c`, `muscle.c` (Virtual Muscle), the one implementation of
each) and the per-step
soft-tissue forces (`passive.c`, used by `headneck_cli.forces`). The laws are always native (a C compiler is
required); HEADNECK_NATIVE=0 only switches PassiveForces' kinematics and mapping to numpy.

Compiled on first use with the system C compiler (``$CC``, else ``cc``/``gcc``/``clang``) into
``$XDG_CACHE_HOME/headneck`` (default ``~/.cache/headneck``) under a name keyed by the hash of the source and the
compile command, then loaded with ctypes. No compiler, a failed build or ``HEADNECK_NATIVE=0`` -> `library()`
returns None and PassiveForces uses its numpy kinematics (silently; `status()` tells why); the laws (`laws()`) then
fail with one clear line when there is no kernel at all.
"""

from __future__ import annotations

import ctypes
import os
from pathlib import Path

SOURCE = Path(__file__).with_name("passive.c")
INCLUDED = [Path(__file__).with_name(n) for n in ("table.c", "disc.c", "ligament.c", "muscle.c", "paths.c", "stepping.c", "rating.c")]  # #included by passive.c
CFLAGS = ["-O2", "-shared", "-fPIC", "-std=c99"]

_P = ctypes.c_void_p


class Discs(ctypes.Structure):
    """Mirror of `hn_discs` in disc.c (the disc law's parameters)."""

    _fields_ = [("n", ctypes.c_int)] + [(n, _P) for n in ("par", "flex_adr", "flex_n", "ext_adr", "ext_n", "toe_adr", "toe_n",
                                                                 "tab_x", "tab_y")]


class Ligaments(ctypes.Structure):
    """Mirror of `hn_ligaments` in ligament.c (the ligament law's parameters)."""

    _fields_ = [("n", ctypes.c_int)] + [(n, _P) for n in ("adr", "len", "tab_x", "tab_y", "d_fail", "f_fail", "drop")]


class Muscles(ctypes.Structure):
    """Mirror of `hn_muscles` in muscle.c (the Virtual Muscle parameters)."""

    _fields_ = [("n", ctypes.c_int), ("nu", ctypes.c_int)] + [(n, _P) for n in (
        "type", "thr", "gain", "fmin", "pcsa", "tf1", "tf2", "tf3", "tf4", "as1", "as2", "nfa", "nf1", "inv_af", "ts",
        "beta", "inv_omega", "rho_m1", "kdfl", "vmax", "cv0", "cv1", "av0", "av1", "av2", "bv", "z_scale",
        "c1_inv_lmax", "lt_scale", "ct_l0_l0t", "mu", "l0", "f0", "cy", "neg_inv_vy", "ty", "con")]


class Model(ctypes.Structure):
    """Mirror of `hn_model` in passive.c (constant per compiled model; pointers into arrays kept alive by the owner)."""

    _fields_ = [(n, ctypes.c_int) for n in ("nv", "nbody", "ndisc", "ntendon", "nlig", "ntens", "lig_commit")] + [
        (n, _P) for n in ("body_rootid", "dof_adr", "ten_rownnz", "ten_rowadr", "ten_colind", "disc_upper",
                          "disc_lower", "disc_pos_u", "disc_rot_u", "disc_pos_l", "disc_rot_l", "discs",
                          "lig_tendon", "ligs", "lig_rest", "lig_damp", "lig_history", "tens_tendon", "tension",
                          "lig_paths", "lig_work")]


class Segments(ctypes.Structure):
    """Mirror of `hn_segments` in passive.c (straight site-to-site segments for hn_static_batch)."""

    _fields_ = [("nseg", ctypes.c_int), ("nlig", ctypes.c_int)] + [
        (n, _P) for n in ("body_a", "body_b", "elem", "pos_a", "pos_b")]


class Contacts(ctypes.Structure):
    """Mirror of `hn_contacts` in passive.c (frozen contact forces for hn_static_batch)."""

    _fields_ = [("n", ctypes.c_int)] + [(n, _P) for n in ("bs", "bo", "ss", "ls", "lo", "rot", "half", "nloc", "f")]


class External(ctypes.Structure):
    """Mirror of `hn_external` in passive.c (gravity and a world-fixed load for hn_static_batch)."""

    _fields_ = [("nw", ctypes.c_int), ("load_body", ctypes.c_int), ("wbody", _P), ("weight", _P), ("com", _P),
                ("force", ctypes.c_double * 3), ("torque", ctypes.c_double * 3), ("point", ctypes.c_double * 3)]


class MuscleLoop(ctypes.Structure):
    """Mirror of `hn_muscle_loop` in stepping.c (the Virtual Muscle update inside the C stepping loop)."""

    _fields_ = [("every", ctypes.c_int), ("paths", _P), ("mus", _P), ("state", _P * 16), ("cur", _P),
                ("length", _P), ("rate", _P), ("act", _P), ("force", _P), ("dt", ctypes.c_double),
                ("eta", ctypes.c_double), ("tl", ctypes.c_double), ("use_leff", ctypes.c_int), ("level", _P),
                ("delay", _P), ("t_tab", _P), ("external", _P)]


class Data(ctypes.Structure):
    """Mirror of `hn_data` in passive.c (pointers into one MjData)."""

    _fields_ = [(n, _P) for n in ("xpos", "xmat", "cvel", "subtree_com", "ten_length", "ten_velocity", "ten_J",
                                  "xanchor", "xaxis")]


_lib = None  # loaded ctypes library, False after a failed attempt, None before the first attempt
_reason = "not loaded yet"


def enabled() -> bool:
    """False when the environment variable HEADNECK_NATIVE is 0/false/no/off."""
    return os.environ.get("HEADNECK_NATIVE", "1").strip().lower() not in ("0", "false", "no", "off")


def cache_dir() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "headneck"


def _compiler() -> str | None:
    import shutil

    cc = os.environ.get("CC")
    if cc:
        return shutil.which(cc)
    return next((p for p in (shutil.which(n) for n in ("cc", "gcc", "clang")) if p), None)


def _build() -> Path:
    """Compile passive.c if its cached build is missing; returns the shared library path (raises on failure)."""
    import hashlib
    import platform
    import subprocess
    import tempfile

    cc = _compiler()
    if cc is None:
        raise RuntimeError("no C compiler found (set CC or install cc/gcc/clang)")
    src = b"".join(p.read_bytes() for p in [SOURCE, *INCLUDED])
    key = hashlib.sha256(src + " ".join([cc, *CFLAGS, platform.machine(), platform.system()]).encode()).hexdigest()[:16]
    out = cache_dir() / f"passive-{key}.so"
    if out.exists():
        return out
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(suffix=".so", dir=out.parent)
    os.close(fd)
    try:
        r = subprocess.run([cc, *CFLAGS, "-o", tmp, str(SOURCE), "-lm"], capture_output=True, text=True, timeout=120)
        if r.returncode != 0:
            raise RuntimeError(f"{Path(cc).name} failed: {(r.stderr or r.stdout).strip()[:500]}")
        os.replace(tmp, out)  # atomic: concurrent first uses do not see a half-written file
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return out


def _load():
    lib = ctypes.CDLL(str(_build()))
    if (lib.hn_sizeof_model(), lib.hn_sizeof_data(), lib.hn_sizeof_discs(), lib.hn_sizeof_ligaments(),
            lib.hn_sizeof_muscles(), lib.hn_sizeof_segments(), lib.hn_sizeof_muscle_loop(), lib.hn_sizeof_contacts(),
            lib.hn_sizeof_external()) != (
            ctypes.sizeof(Model), ctypes.sizeof(Data), ctypes.sizeof(Discs), ctypes.sizeof(Ligaments),
            ctypes.sizeof(Muscles), ctypes.sizeof(Segments), ctypes.sizeof(MuscleLoop), ctypes.sizeof(Contacts),
            ctypes.sizeof(External)):
        raise RuntimeError("struct layout of the native sources and headneck_cli/native/__init__.py differ")
    vp = _P
    lib.hn_passive.argtypes = [vp, vp, ctypes.c_int, ctypes.c_int, vp, vp, vp]
    lib.hn_passive.restype = ctypes.c_int
    lib.hn_static_batch.argtypes = [vp, vp, ctypes.c_int] + [vp] * 9
    lib.hn_static_batch.restype = None
    lib.hn_tendon_forces.argtypes = [vp, vp, vp, vp]
    lib.hn_tendon_forces.restype = None
    lib.hn_disc_law.argtypes = [vp, ctypes.c_int, vp, vp, ctypes.c_int, vp, vp]
    lib.hn_disc_law.restype = None
    lib.hn_ligament_tension.argtypes = [vp, ctypes.c_int, vp, vp, vp, vp]
    lib.hn_ligament_tension.restype = None
    lib.hn_run_steps.argtypes = [vp] * 6 + [ctypes.c_int] + [vp] * 5 + [ctypes.c_int] + [vp] * 6 + [ctypes.c_int] * 2 + [vp]
    lib.hn_run_steps.restype = ctypes.c_int
    lib.hn_path_state.argtypes = [vp] * 5
    lib.hn_path_state.restype = None
    lib.hn_path_qfrc.argtypes = [vp] * 5
    lib.hn_path_qfrc.restype = None
    lib.hn_muscle_ce.argtypes = [vp] * 4 + [ctypes.c_double] + [vp] * 3
    lib.hn_muscle_ce.restype = None
    lib.hn_muscle_af.argtypes = [vp] * 5
    lib.hn_muscle_fenv.argtypes = [vp] * 3
    lib.hn_muscle_fenv.restype = None
    lib.hn_muscle_af.restype = None
    lib.hn_muscle_step.argtypes = [vp] * 12 + [ctypes.c_double] * 3 + [ctypes.c_int] + [vp] * 9
    lib.hn_muscle_step.restype = None
    lib.hn_dtw_path.argtypes = [vp, vp, ctypes.c_int, ctypes.c_int, vp, vp]
    lib.hn_dtw_path.restype = ctypes.c_int
    return lib


def mujoco_steps() -> tuple[int, int] | None:
    """Addresses of mj_step1 and mj_step2 in the libmujoco the Python bindings loaded (for hn_run_steps), or None
    when that library cannot be found next to the bindings."""
    global _mj_steps
    if _mj_steps is None:
        import mujoco

        libs = sorted(Path(mujoco.__file__).parent.glob("libmujoco.so*")) + sorted(
            Path(mujoco.__file__).parent.glob("libmujoco*.dylib"))
        try:
            lib = ctypes.CDLL(str(libs[0]))
            _mj_steps = tuple(ctypes.cast(getattr(lib, f), ctypes.c_void_p).value for f in ("mj_step1", "mj_step2"))
        except (IndexError, OSError, AttributeError):
            _mj_steps = False
    return _mj_steps or None


_mj_steps = None


class Pinned:
    """Arrays handed to the kernel by address (``pin(a, dtype) -> address``), kept alive as long as this object: the
    owner of a parameter struct holds it beside the struct. An empty array is replaced by one zero (a valid pointer)."""

    def __init__(self):
        self.arrays: list = []

    def __call__(self, a, dtype=None) -> int:
        import numpy as np

        a = np.ascontiguousarray(a, dtype=np.float64 if dtype is None else dtype)
        if a.size == 0:
            a = np.zeros(1, dtype=a.dtype)
        self.arrays.append(a)
        return a.ctypes.data


class NativeCache:
    """Mixin for law objects that cache their kernel struct in ``self._c``: copies and pickles carry no raw
    pointers (the struct is rebuilt on first use)."""

    def __getstate__(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if k != "_c"}

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._c = None


def ctypes_addr(struct) -> int:
    """Address of a ctypes structure (for the void* arguments of the kernel)."""
    return ctypes.addressof(struct)


def laws():
    """The native library for the element laws (disc.c, ligament.c): always native, whatever HEADNECK_NATIVE says
    (the laws have no second implementation). HeadneckError (one line, exit 2 in the CLI) naming the reason when it
    cannot be built."""
    lib = library(ignore_env=True)
    if lib is None:
        from headneck_cli.errors import HeadneckError

        raise HeadneckError(f"the element laws (disc.c, ligament.c, muscle.c) need a C compiler: {_reason}",
                            file=str(SOURCE.parent), field="CC")
    return lib


def library(ignore_env: bool = False):
    """The loaded native library, or None (disabled by HEADNECK_NATIVE=0 unless `ignore_env`, no compiler, failed
    build)."""
    global _lib, _reason
    if not ignore_env and not enabled():
        _reason = "disabled by HEADNECK_NATIVE=0"
        return None
    if _lib is None:
        try:
            _lib = _load()
            _reason = f"native kernel {SOURCE.name} loaded"
        except Exception as exc:  # any failure -> numpy fallback, reason kept for status()
            _lib, _reason = False, f"native kernel unavailable ({type(exc).__name__}: {exc})"
    return _lib or None


def backend() -> str:
    """'native' or 'numpy': the path `headneck_cli.forces.PassiveForces` takes by default right now."""
    return "native" if library() is not None else "numpy"


def status() -> str:
    """One line: which path is active and why."""
    return f"{backend()}: {_reason}"


def reset() -> None:
    """Forget the loaded library (next `library()` retries; used by the tests)."""
    global _lib, _reason
    _lib, _reason = None, "not loaded yet"
