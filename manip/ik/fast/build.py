"""Build, cache, load and verify the compiled batch DLS kernel, through the one toolchain
(:func:`manip.codegen.toolchain.compile_cached`).

The C source (:func:`~manip.ik.fast.c_source.c_source`) is built with the system C compiler
(``$CC`` or ``cc``/``gcc``/``clang``; flag sets :data:`C_FLAGS`), cached in
``$MANIP_CACHE_DIR/ik_kernel`` (:func:`cache_dir`) under a hash of the source, the compiler, the
flags, the processor and :data:`~manip.ik.fast.c_source.ABI`, loaded once per process and
verified before first use by :func:`verify_library`; a library that fails is deleted and never
used, and a source no flag set builds is remembered as failed for the process.
"""

from __future__ import annotations

import ctypes
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pinocchio as pin

from manip.codegen import toolchain
from manip.codegen.reference import disagreement, jacobian_loop
from manip.ik.fast.c_source import ABI, ABI_SYMBOL, TARGET_STATS, c_source
from manip.ik.fast.log3 import log3_batch
from manip.ik.fast.numpy_backend import solve_numpy
from manip.ik.fast.options import (
    DEFAULT_WEIGHTS,
    LAMBDA0,
    LAMBDA_SCALE,
    Options,
    prepare_rows,
)
from manip.ik.fast.plan import Plan
from manip.kinematics.batch import fk_batch
from manip.model.context import KernelCache
from manip.spatial import FloatArray

__all__ = [
    "KIND",
    "C_FLAGS",
    "WHAT",
    "cache_dir",
    "Library",
    "load_library",
    "verify_library",
    "compile_library",
]

#: The cache folder of compiled IK kernels (``toolchain.cache_dir(KIND)``).
KIND = "ik_kernel"

#: Compiler flag sets of the kernel, tried in order (:data:`toolchain.SCALAR_FLAGS`:
#: ``-march=native`` is safe, the processor is part of the cache key; no vector math, rows take
#: different paths and the code is scalar).
C_FLAGS = toolchain.SCALAR_FLAGS

#: What is compiled, in the toolchain's messages.
WHAT = "the batch IK kernel"


def cache_dir() -> Path:
    """Where compiled IK kernels are kept: ``$MANIP_CACHE_DIR/ik_kernel`` (next to
    :func:`manip.kinematics.batch.cache_dir`)."""
    return toolchain.cache_dir(KIND)


_P = ctypes.c_void_p


class Library:
    """A loaded kernel library and its entry points (``dls``, ``targets``, ``fkj``, ``log3``).

    ``targets`` is a function object of its own without ``argtypes``: its callers
    (:class:`~manip.ik.fast.targets.TargetSolver`) pass ready ctypes objects, which saves the
    per-argument conversion on the one-target path.
    """

    def __init__(self, lib: ctypes.CDLL, path: Path) -> None:
        self.lib, self.path = lib, path
        self.dls = lib.manip_dls
        self.dls.argtypes = [_P, _P, _P, _P, _P, _P, ctypes.c_ssize_t, ctypes.c_int]
        self.dls.restype = ctypes.c_ssize_t
        self.targets = lib["manip_dls_targets"]
        self.targets.restype = ctypes.c_ssize_t
        self.fkj = lib.manip_dls_fkj
        self.fkj.argtypes = [_P, _P, _P, ctypes.c_ssize_t]
        self.fkj.restype = None
        self.log3 = lib.manip_dls_log3
        self.log3.argtypes = [_P, _P, _P, ctypes.c_ssize_t]
        self.log3.restype = None


def load_library(path: Path) -> Library:
    """The :class:`Library` of a built kernel file.

    Raises:
        toolchain.LoadError: the library cannot be loaded, lacks an entry point or has another
            ABI.
    """
    lib = toolchain.load_ctypes(path, abi_symbol=ABI_SYMBOL, abi=ABI)
    try:
        return Library(lib, path)
    except AttributeError as exc:
        raise toolchain.LoadError(f"cannot load ({exc})") from None


def compile_library(
    plan: Plan, model: pin.Model, frame_id: int, cmd: Sequence[str]
) -> toolchain.Built[Library]:
    """The verified library of a plan with a trace: already loaded, from the disk cache, or
    built (:func:`toolchain.compile_cached`), checked by :func:`verify_library` first.

    Args:
        plan: The frame's plan (with a trace).
        model: The Pinocchio model.
        frame_id: The frame.
        cmd: The compiler command (:func:`toolchain.find_compiler`).

    Raises:
        CompilationFailed: no flag set gave a library that builds, loads and passes the check
            (also when that was found earlier in the process for the same source).
    """

    def verify(library: Library) -> str:  # looked up when called: tests may replace it
        return verify_library(library, model, frame_id, plan)

    return toolchain.compile_cached(
        c_source(plan),
        kind=KIND,
        prefix="dls",
        flag_sets=C_FLAGS,
        load=load_library,
        verify=verify,
        extra=(str(ABI),),
        what=WHAT,
        hint="use backend='numpy'",
        cmd=cmd,
    )


def verify_library(library: Library, model: pin.Model, frame_id: int, plan: Plan) -> str:
    """Check a freshly loaded library: pose + Jacobian against Pinocchio (at angles of every
    size, for the kernel's own sin and cos), log3 against
    :func:`log3_batch` (including angles near 0 and π), a few LM rows against the numpy
    backend (same path: equal iterations and status, q to 1e-9), and the target entry against
    the row entry on the same rows (equal numbers). ``""`` when all agree."""
    rng = np.random.default_rng(20261)
    # angles of every size: the kernel's own sin/cos reduce by π/2 up to 1e5 rad
    Q = np.vstack([rng.normal(size=(5, model.nq)), rng.uniform(-3e3, 3e3, (3, model.nq))])
    count = Q.shape[0]
    T, J = np.empty((count, 4, 4)), np.empty((count, 6, max(model.nv, 1)))
    library.fkj(Q.ctypes.data, T.ctypes.data, J.ctypes.data, count)
    T_ref, J_ref = jacobian_loop(model, model.createData(), frame_id, Q)
    problem = disagreement(T, T_ref) or disagreement(J[:, :, : model.nv], J_ref)
    if problem:
        return "pose/Jacobian: " + problem
    axes = rng.normal(size=(8, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = np.array([0.0, 1e-9, 0.3, 2.0, 3.0, np.pi - 1e-7, np.pi - 1e-12, np.pi])
    R = np.array([pin.exp3(a * t) for a, t in zip(axes, angles)])
    R = np.concatenate([R, np.diag([1.0, -1.0, -1.0])[None], np.eye(3)[None]])
    w, theta = np.empty((R.shape[0], 3)), np.empty(R.shape[0])
    library.log3(np.ascontiguousarray(R).ctypes.data, w.ctypes.data, theta.ctypes.data, len(R))
    w_ref, theta_ref = log3_batch(R)
    if not np.allclose(theta, theta_ref, rtol=0, atol=1e-12) or not np.allclose(
        w, w_ref, rtol=0, atol=1e-12
    ):
        return "log3 disagrees with the numpy reference"
    n = 4
    lo, hi = _finite_box(model, plan)
    Q0 = _unit_pairs(plan, rng.uniform(lo, hi, size=(n, model.nq)))
    Tt = fk_batch(
        model,
        frame_id,
        _unit_pairs(plan, rng.uniform(lo, hi, (n, model.nq))),
        cache=KernelCache(),
    )
    for m in (6, 3):
        opt = Options(m, DEFAULT_WEIGHTS, lo, hi, 6, 1e-9, 1e-9, LAMBDA0, LAMBDA_SCALE)
        Qc, stats = Q0.copy(), np.empty((n, 4))
        code = library.dls(
            Tt.ctypes.data, Qc.ctypes.data, opt.packed().ctypes.data, None, None,
            stats.ctypes.data, n, int(m == 3),
        )
        if code != -1:
            return f"the kernel rejected valid rows (code {code})"
        Qn = Q0.copy()
        prepare_rows(plan, Tt, Qn, opt)
        Qn, pos, ang, iters, status = solve_numpy(
            model, frame_id, KernelCache(), plan, Tt, Qn, opt, None
        )
        same_path = np.array_equal(stats[:, 2], iters) and np.array_equal(stats[:, 3], status)
        if not same_path or not np.allclose(Qc, Qn, rtol=0, atol=1e-9):
            return f"LM iteration ({'position' if m == 3 else 'pose'}) disagrees with numpy"
        if not np.allclose(stats[:, :2], np.stack([pos, ang], axis=1), rtol=0, atol=1e-9):
            return "final errors disagree with numpy"
        # The target entry without seeds runs the same rows: the same numbers, exactly.
        Qt, st = np.empty((n, model.nq)), np.empty((n, TARGET_STATS))
        none = np.zeros((1, model.nq))
        code = library.targets(
            _P(Tt.ctypes.data), _P(Q0.ctypes.data), ctypes.c_ssize_t(model.nq),
            _P(none.ctypes.data), ctypes.c_ssize_t(0), _P(opt.packed().ctypes.data),
            ctypes.c_int(int(m == 3)), _P(Qt.ctypes.data), _P(st.ctypes.data),
            ctypes.c_ssize_t(n),
        )
        if code != -1 or not (
            np.array_equal(Qt, Qc) and np.array_equal(st[:, :4], stats) and not st[:, 4:].any()
        ):
            return "the target entry disagrees with the row entry"
    return ""


def _finite_box(model: pin.Model, plan: Plan) -> tuple[FloatArray, FloatArray]:
    """Limits with ±π where unbounded or huge (for sampling), ±1 on (cos, sin) pairs."""
    lo = np.array(model.lowerPositionLimit, dtype=float)
    hi = np.array(model.upperPositionLimit, dtype=float)
    wide = ~(np.abs(lo) < 100) | ~(np.abs(hi) < 100)
    lo[wide], hi[wide] = -np.pi, np.pi
    for i in plan.pairs:
        lo[i : i + 2], hi[i : i + 2] = -1.0, 1.0
    return lo, hi


def _unit_pairs(plan: Plan, Q: FloatArray) -> FloatArray:
    """``Q`` with each (cos θ, sin θ) pair scaled to unit length (in place; for sampling)."""
    for i in plan.pairs:
        r = np.hypot(Q[:, i], Q[:, i + 1])
        Q[:, i] /= r
        Q[:, i + 1] /= r
    return Q
