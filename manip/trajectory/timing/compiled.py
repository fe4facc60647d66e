"""The TOPP passes compiled to C, built and verified by the one toolchain.

:data:`C_SOURCE` is :func:`~manip.trajectory.timing.passes.numpy_passes` in C: the same
static bounds, backward and forward passes, with a loop over the slab pairs instead of numpy
arrays and without the envelope pruning (the loops are short). It is built by
:func:`manip.codegen.toolchain.compile_cached` (flag set
:data:`~manip.codegen.toolchain.PORTABLE_FLAGS`: no fast-math, the bounds rely on IEEE
infinities), cached in ``$MANIP_CACHE_DIR/timing``, and
checked against the numpy passes on a random torque-like problem before its first use
(:func:`verify_passes`): a library that disagrees is deleted and never used. Building takes
≈ 0.1 s once per machine; loading is once per process.
"""

from __future__ import annotations

import ctypes
from pathlib import Path
from typing import Any

import numpy as np

from manip.errors import CompilationFailed, CompilerNotFound
from manip.spatial import FloatArray
from manip.trajectory.timing.constraints import LimitRows
from manip.trajectory.timing.passes import Passes, failed, numpy_passes, stage_slabs

__all__ = [
    "C_SOURCE",
    "ABI",
    "ABI_SYMBOL",
    "KIND",
    "kernel_cache_dir",
    "load_passes",
    "build_passes",
    "compiled_passes",
    "compiled_available",
    "call_passes",
    "verify_passes",
]

#: The passes in C: ``long manip_topp(...)`` and the ABI function ``manip_topp_abi``.
C_SOURCE = r"""
#include <math.h>

#define MANIP_TOPP_ABI 1
int manip_topp_abi(void) { return MANIP_TOPP_ABI; }

/* TOPP-RA passes on N stages of K slabs |a x + b y + c| <= l (row-major (N, K), b >= 0,
   hypot(a, b) = 1 or a = b = 0). xv: (N + 1) velocity bounds on x. Outputs: lo, hi, xs
   (N + 1), Xlo, Xhi (N). Returns -1, or 3 * stage + kind on failure (kind 0: no x at the
   stage, 1: the end cannot be reached at rest from it, 2: start outside K_0). */
long manip_topp(long N, long K, const double *a, const double *b, const double *c,
                const double *l, const double *xv, double x_start, double x_end,
                double *lo, double *hi, double *xs, double *Xlo, double *Xhi)
{
    for (long i = 0; i < N; ++i) {
        const double *ai = a + i * K, *bi = b + i * K, *ci = c + i * K, *li = l + i * K;
        double H = xv[i], L = 0.0, scale = 0.0;
        int bad = 0;
        for (long k = 0; k < K; ++k) {
            double s = li[k] + fabs(ci[k]);
            if (s > scale) scale = s;
        }
        for (long k1 = 0; k1 < K; ++k1) {
            double a1 = ai[k1], b1 = bi[k1], p1 = li[k1] + ci[k1];
            if (b1 == 0.0) {
                if (a1 > 0.0) {
                    double r1 = (li[k1] - ci[k1]) / a1, r2 = (-li[k1] - ci[k1]) / a1;
                    if (r1 < H) H = r1;
                    if (r2 > L) L = r2;
                } else if (a1 < 0.0) {
                    double r1 = (li[k1] - ci[k1]) / a1, r2 = (-li[k1] - ci[k1]) / a1;
                    if (r2 < H) H = r2;
                    if (r1 > L) L = r1;
                } else if (fabs(ci[k1]) > li[k1] * (1.0 + 1e-9)) {
                    bad = 1;
                }
            }
            for (long k2 = 0; k2 < K; ++k2) {
                double D = b1 * ai[k2] - bi[k2] * a1;
                double E = bi[k2] * p1 + b1 * (li[k2] - ci[k2]);
                if (fabs(D) <= 1e-12) {
                    if (E < -1e-9 * scale) bad = 1;
                } else if (D > 0.0) {
                    double r = E / D;
                    if (r < H) H = r;
                } else {
                    double r = E / D;
                    if (r > L) L = r;
                }
            }
        }
        Xlo[i] = L;
        Xhi[i] = H;
        if (bad || L > H * (1.0 + 1e-9) + 1e-300) return 3 * i;
    }
    double h = x_end, w = x_end;
    lo[N] = w;
    hi[N] = h;
    for (long i = N - 1; i >= 0; --i) {
        const double *ai = a + i * K, *bi = b + i * K, *ci = c + i * K, *li = l + i * K;
        double H = Xhi[i], L = Xlo[i];
        for (long k = 0; k < K; ++k) {
            double ak = ai[k], bk = bi[k];
            if (!(bk > 0.0)) continue;
            double up = li[k] + ci[k] + bk * h; /* -a x <= up */
            double dn = li[k] - ci[k] - bk * w; /*  a x <= dn */
            if (ak < 0.0) {
                double r = up / -ak, r2 = dn / ak;
                if (r < H) H = r;
                if (r2 > L) L = r2;
            } else if (ak > 0.0) {
                double r = -up / ak, r2 = dn / ak;
                if (r > L) L = r;
                if (r2 < H) H = r2;
            } else if (up < 0.0 || dn < 0.0) {
                return 3 * i + 1;
            }
        }
        if (L > H * (1.0 + 1e-9) + 1e-300) return 3 * i + 1;
        h = H;
        w = L < H ? L : H;
        lo[i] = w;
        hi[i] = h;
    }
    if (!(lo[0] * (1.0 - 1e-9) - 1e-300 <= x_start && x_start <= hi[0] * (1.0 + 1e-9) + 1e-300))
        return 2;
    double x = x_start;
    xs[0] = x;
    for (long i = 0; i < N; ++i) {
        const double *ai = a + i * K, *bi = b + i * K, *ci = c + i * K, *li = l + i * K;
        double y = hi[i + 1];
        for (long k = 0; k < K; ++k) {
            if (bi[k] > 0.0) {
                double v = (li[k] - ci[k] - ai[k] * x) / bi[k];
                if (v < y) y = v;
            }
        }
        if (y < lo[i + 1]) y = lo[i + 1];
        if (y < 0.0) y = 0.0;
        x = y;
        xs[i + 1] = x;
    }
    return -1;
}
"""

#: ABI number of :data:`C_SOURCE` (returned by its :data:`ABI_SYMBOL` function).
ABI = 1

#: The library's ``int f(void)`` returning :data:`ABI`.
ABI_SYMBOL = "manip_topp_abi"

#: The cache folder of the compiled passes (``toolchain.cache_dir(KIND)``).
KIND = "timing"

#: The loaded entry point once built and verified in this process (``"fn"``).
_LOADED: dict[str, Any] = {}


def kernel_cache_dir() -> Path:
    """Where the compiled TOPP passes are kept: ``$MANIP_CACHE_DIR/timing``."""
    from manip.codegen import toolchain

    return toolchain.cache_dir(KIND)


def load_passes(path: Path) -> Any:
    """The ``manip_topp`` entry point of a built library, with its argument types.

    Raises:
        LoadError: the library cannot be loaded, lacks the entry point or has another ABI.
    """
    from manip.codegen import toolchain

    lib = toolchain.load_ctypes(path, abi_symbol=ABI_SYMBOL, abi=ABI)
    try:
        fn = lib.manip_topp
    except AttributeError as exc:
        raise toolchain.LoadError(f"cannot load ({exc})") from None
    fn.argtypes = (
        [ctypes.c_long, ctypes.c_long]
        + [ctypes.c_void_p] * 5
        + [ctypes.c_double, ctypes.c_double]
        + [ctypes.c_void_p] * 5
    )
    fn.restype = ctypes.c_long
    fn.manip_library = lib  # keeps the library loaded
    return fn


def build_passes() -> Any:
    """The verified compiled passes from :func:`manip.codegen.toolchain.compile_cached`:
    already loaded in the process, from the disk cache, or built now.

    Returns:
        The toolchain's ``Built`` (``value``: the entry point of :func:`load_passes`).

    Raises:
        CompilerNotFound: no C compiler.
        CompilationFailed: they did not build, load or pass :func:`verify_passes`.
    """
    from manip.codegen import toolchain

    return toolchain.compile_cached(
        C_SOURCE,
        kind=KIND,
        prefix="topp",
        flag_sets=toolchain.PORTABLE_FLAGS,
        load=load_passes,
        verify=verify_passes,
        extra=(f"abi {ABI}",),
        what="the TOPP passes",
        hint="use backend='numpy'",
    )


def compiled_passes(required: bool = False) -> Any:
    """The loaded C passes (built once per machine, verified once per process), or ``None``.

    Args:
        required: Raise instead of returning ``None`` when they cannot be had.

    Raises:
        CompilerNotFound: no C compiler (only with ``required``; not remembered: a compiler
            may appear later in the process).
        CompilationFailed: they did not build, load or pass :func:`verify_passes` (only with
            ``required``; remembered by the toolchain for the process).
    """
    fn = _LOADED.get("fn")
    if fn is not None:
        return fn
    try:
        fn = build_passes().value
    except (CompilerNotFound, CompilationFailed):
        if required:
            raise
        return None
    _LOADED["fn"] = fn
    return fn


def compiled_available() -> bool:
    """Whether the compiled passes build, load and pass their check on this machine."""
    return compiled_passes(required=False) is not None


def call_passes(
    fn: Any,
    slabs: tuple[FloatArray, ...],
    s: FloatArray,
    xv: FloatArray,
    x_start: float,
    x_end: float,
) -> Passes:
    """Run the compiled passes (arguments as for
    :func:`~manip.trajectory.timing.passes.numpy_passes`).

    Returns:
        The :class:`~manip.trajectory.timing.passes.Passes`, with the failure decoded from the
        status (``3 · stage + code``).
    """
    a, b, c, l_ = (np.ascontiguousarray(v, dtype=float) for v in slabs)
    N, K = a.shape
    xv = np.ascontiguousarray(xv, dtype=float)
    lo, hi, xs = np.full(N + 1, np.nan), np.full(N + 1, np.nan), np.empty(N + 1)
    Xlo, Xhi = np.full(N, np.nan), np.full(N, np.nan)
    status = fn(
        N,
        K,
        a.ctypes.data,
        b.ctypes.data,
        c.ctypes.data,
        l_.ctypes.data,
        xv.ctypes.data,
        float(x_start),
        float(x_end),
        lo.ctypes.data,
        hi.ctypes.data,
        xs.ctypes.data,
        Xlo.ctypes.data,
        Xhi.ctypes.data,
    )
    controllable = np.stack([lo, hi], axis=1)
    status = int(status)
    if status >= 0:
        stage, code = divmod(status, 3)
        return failed(code, stage, s, controllable, Xhi)
    return Passes(xs, controllable, Xhi)


def verify_passes(fn: Any) -> str:
    """Compare the compiled passes with the numpy ones on a random torque-like problem.

    Returns:
        ``""`` when they agree (to 1e-9 relative), else why not.
    """
    rng = np.random.default_rng(7)
    n_points, dof = 41, 3
    s = np.linspace(0.0, 2.0, n_points)
    alpha = rng.normal(size=(n_points, dof)) + 1.5
    beta = rng.normal(size=(n_points, dof))
    gamma = 0.2 * rng.normal(size=(n_points, dof))
    rows = LimitRows(
        alpha, beta, gamma, np.full(dof, 2.0), [""] * dof, alpha[1:], beta[1:], gamma[1:]
    )
    xv = np.full(n_points, 3.0)
    slabs = stage_slabs(rows, np.diff(s), "interpolation")
    got = call_passes(fn, slabs, s, xv, 0.0, 0.0)
    want = numpy_passes(slabs, s, xv, 0.0, 0.0)
    if want.failure is not None:
        return "" if got.failure is not None else "compiled passes succeed where numpy fails"
    if got.failure is not None:
        return f"compiled passes failed ({got.failure.kind}) where numpy succeeds"
    for g, w in (
        (got.x, want.x),
        (got.controllable, want.controllable),
        (got.static_hi, want.static_hi),
    ):
        if not np.allclose(g, w, rtol=1e-9, atol=1e-12):
            return f"compiled passes disagree with numpy by {np.max(np.abs(g - w)):.3g}"
    return ""
