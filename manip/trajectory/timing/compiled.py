"""The compiled TOPP: the passes and the dense loop in C, built and verified by the toolchain.

:data:`~.c_source.C_SOURCE` holds ``manip_topp`` (the passes of
:func:`~manip.trajectory.timing.passes.numpy_passes`) and ``manip_topp_dense`` (the loop of
:func:`~manip.trajectory.timing.tighten.tighten` with the peak search of
:func:`~manip.trajectory.timing.peaks.numpy_peaks`). It is built by
:func:`manip.codegen.toolchain.compile_cached` (flag set
:data:`~manip.codegen.toolchain.PORTABLE_FLAGS`: no fast-math, the bounds rely on IEEE
infinities), cached in ``$MANIP_CACHE_DIR/timing``, and checked against the numpy code on
random problems before its first use (:func:`verify_passes`: the passes on a torque-like
problem, the dense loop on a problem with rows between grid points): a library that disagrees
is deleted and never used. Building takes ≈ 0.2 s once per machine; loading is once per
process.
"""

from __future__ import annotations

import ctypes
from pathlib import Path
from typing import Any

import numpy as np

from manip.errors import CompilationFailed, CompilerNotFound
from manip.spatial import FloatArray
from manip.trajectory.timing.c_source import ABI, C_SOURCE
from manip.trajectory.timing.check import verify
from manip.trajectory.timing.constraints import LimitRows
from manip.trajectory.timing.dense import DenseRows
from manip.trajectory.timing.passes import Passes, failed, numpy_passes, stage_slabs
from manip.trajectory.timing.peaks import CANDIDATE, NEWTON, SEARCH, Peaks, numpy_peaks
from manip.trajectory.timing.tighten import (
    ACTIVE_END,
    EDGE,
    MAX_CUTS,
    MAX_ROUNDS,
    OVERSHOOT,
    TOL,
    Tightened,
    tighten,
)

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
    "call_dense",
    "verify_passes",
]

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
    """The ``manip_topp`` entry point of a built library, with its argument types, and the
    ``manip_topp_dense`` one as its attribute ``dense``.

    Raises:
        LoadError: the library cannot be loaded, lacks an entry point or has another ABI.
    """
    from manip.codegen import toolchain

    lib = toolchain.load_ctypes(path, abi_symbol=ABI_SYMBOL, abi=ABI)
    try:
        fn = lib.manip_topp
        dense = lib.manip_topp_dense
    except AttributeError as exc:
        raise toolchain.LoadError(f"cannot load ({exc})") from None
    pointer, size, real = ctypes.c_void_p, ctypes.c_long, ctypes.c_double
    fn.argtypes = [size, size] + [pointer] * 5 + [real, real] + [pointer] * 5
    fn.restype = size
    dense.argtypes = (
        [size, size]
        + [pointer] * 6
        + [real, real, size, size]
        + [pointer] * 7
        + [size, size, size]
        + [pointer] * 9
    )
    dense.restype = size
    fn.dense = dense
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


def call_dense(
    fn: Any,
    slabs: tuple[FloatArray, ...],
    s: FloatArray,
    xv: FloatArray,
    x_start: float,
    x_end: float,
    dense: DenseRows,
    start: tuple[np.ndarray, tuple[FloatArray, ...]] | None = None,
    *,
    tol: float = TOL,
    max_rounds: int = MAX_ROUNDS,
) -> Tightened:
    """Run the compiled dense loop (arguments as for
    :func:`~manip.trajectory.timing.tighten.tighten`, with the passes' own).

    Args:
        fn: The compiled passes (:func:`compiled_passes`), whose ``dense`` is the loop.
        slabs: The grid problem's slabs.
        s: The grid, shape (N + 1,).
        xv: Velocity bounds on ``x`` per grid point.
        x_start: ``x`` at the start.
        x_end: ``x`` at the end.
        dense: The limits between grid points.
        start: Cuts to begin with, ``(stage, (a, b, c, l))`` normalised.
        tol: Stop when no peak's usage exceeds ``1 + tol``.
        max_rounds: Most solves.

    Returns:
        The :class:`~manip.trajectory.timing.tighten.Tightened` passes.
    """
    n, k0 = slabs[0].shape
    width = k0 + MAX_CUTS
    a, b, c, l_ = (np.zeros((n, width)) for _ in range(4))
    l_[:] = 1.0
    for target, grid in zip((a, b, c, l_), slabs):
        target[:, :k0] = grid
    count = np.full(n, k0, dtype=np.dtype(ctypes.c_long))
    given = 0
    if start is not None and start[0].size:
        order = np.argsort(start[0], kind="stable")
        stage = start[0][order]
        first = np.searchsorted(stage, stage, side="left")
        slot = k0 + np.arange(stage.size) - first
        for target, values in zip((a, b, c, l_), start[1]):
            target[stage, slot] = values[order]
        count += np.bincount(stage, minlength=n)
        given = int(stage.size)
    k, p = dense.alpha.shape[1], dense.alpha.shape[2]
    polys = [np.ascontiguousarray(v, dtype=float) for v in (dense.alpha, dense.beta, dense.gamma)]
    lam = np.ascontiguousarray(dense.lam, dtype=float)
    upper = np.zeros(k) if dense.upper.size != k else dense.upper.astype(float)
    delta = np.diff(s)
    params = np.array([tol, ACTIVE_END, OVERSHOOT, EDGE, 1.0 - CANDIDATE])
    xv = np.ascontiguousarray(xv, dtype=float)
    lo, hi, xs = np.full(n + 1, np.nan), np.full(n + 1, np.nan), np.full(n + 1, np.nan)
    Xlo, Xhi = np.full(n, np.nan), np.full(n, np.nan)
    usage, theta = np.zeros((n, k)), np.zeros((n, k))
    dirty = np.zeros(n, dtype=np.int8)
    rounds = np.zeros(1, dtype=np.dtype(ctypes.c_long))
    status = int(
        fn.dense(
            n,
            width,
            count.ctypes.data,
            *(v.ctypes.data for v in (a, b, c, l_, xv)),
            float(x_start),
            float(x_end),
            k,
            p,
            *(v.ctypes.data for v in (*polys, lam, upper, delta, params)),
            SEARCH,
            NEWTON,
            int(max_rounds),
            *(v.ctypes.data for v in (lo, hi, xs, Xlo, Xhi, usage, theta, dirty, rounds)),
        )
    )
    if status < -1:
        raise CompilationFailed("the compiled dense loop refused its arguments")
    cuts = int(count.sum()) - n * k0
    slot = np.arange(width)[None, :]
    held = (slot >= k0) & (slot < count[:, None])
    cut_set = (np.nonzero(held)[0], (a[held], b[held], c[held], l_[held]))
    controllable = np.stack([lo, hi], axis=1)
    if status >= 0:
        stage_, code = divmod(status, 3)
        failure = failed(code, stage_, s, controllable, Xhi)
        return Tightened(failure, None, int(rounds[0]), cuts - given, cut_set)
    found = Peaks(usage, theta)
    return Tightened(Passes(xs, controllable, Xhi), found, int(rounds[0]), cuts - given, cut_set)


def verify_passes(fn: Any) -> str:
    """Compare the compiled passes with the numpy ones on a random torque-like problem, and
    (when ``fn`` has its ``dense`` loop) the compiled dense loop with the numpy one on a
    random cubic path.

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
    why = _compare(got, want, "compiled passes")
    if why or getattr(fn, "dense", None) is None:
        return why
    return _verify_dense(fn, rng)


def _compare(got: Passes, want: Passes, what: str) -> str:
    if want.failure is not None:
        return "" if got.failure is not None else f"{what} succeed where numpy fails"
    if got.failure is not None:
        return f"{what} failed ({got.failure.kind}) where numpy succeeds"
    for g, w in (
        (got.x, want.x),
        (got.controllable, want.controllable),
        (got.static_hi, want.static_hi),
    ):
        if not np.allclose(g, w, rtol=1e-9, atol=1e-12):
            return f"{what} disagree with numpy by {np.max(np.abs(g - w)):.3g}"
    return ""


def _verify_dense(fn: Any, rng: np.random.Generator) -> str:
    """The compiled dense loop against the numpy one: a random cubic path, coarse grid."""
    from manip.trajectory.base import Limits, PiecewisePolynomial
    from manip.trajectory.timing.constraints import limit_rows, velocity_bounds
    from manip.trajectory.timing.dense import interval_rows
    from manip.trajectory.timing.grid import sample_path

    dof, pieces = 3, 4
    knots = np.linspace(0.0, 4.0, pieces + 1)
    path = PiecewisePolynomial(knots, rng.normal(size=(4, pieces, dof)))
    inf = np.full(dof, np.inf)
    limits = Limits(-inf, inf, np.full(dof, 1.5), np.full(dof, 2.0), inf, inf)
    samples = sample_path(path, 40)
    velocity = velocity_bounds(samples, limits)
    rows, _ = limit_rows(path, samples, limits, robot=None, payload=None, has_velocity=True)
    between = interval_rows(
        path, samples, rows, velocity, limits, robot=None, payload=None, torque=False
    )
    s = samples.s
    slabs = stage_slabs(rows, np.diff(s), "interpolation")
    got = call_dense(fn, slabs, s, velocity.xv, 0.0, 0.0, between)

    def solve(current: tuple[FloatArray, ...]) -> Passes:
        return numpy_passes(current, s, velocity.xv, 0.0, 0.0)

    want = tighten(solve, numpy_peaks, slabs, between)
    why = _compare(got.passes, want.passes, "the compiled dense loop")
    if why:
        return why
    if (got.rounds, got.cuts) != (want.rounds, want.cuts) or want.cuts == 0:
        return (
            f"the compiled dense loop took {got.rounds} rounds and {got.cuts} cuts, numpy "
            f"{want.rounds} and {want.cuts}"
        )
    if got.peaks is None or want.peaks is None:
        return "the compiled dense loop returned no peaks"
    if not np.allclose(got.peaks.usage, want.peaks.usage, rtol=1e-9, atol=1e-12):
        return "the compiled dense loop's peaks disagree with numpy"
    mine = verify(between, got.passes.x, got.peaks, TOL).worst
    theirs = verify(between, want.passes.x, want.peaks, TOL).worst
    if not np.isclose(mine, theirs, rtol=1e-9) or mine > 1.0 + 1e-3:
        return (
            f"the compiled dense loop leaves need {mine:.6g} between grid points, "
            f"numpy {theirs:.6g}"
        )
    return ""
