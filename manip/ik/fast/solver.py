"""The batch DLS solver of one frame: what is cached per (model, frame), the memory and sample
limits of a batch, and :func:`dls_batch`, which runs the compiled kernel or the numpy backend."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.codegen import toolchain
from manip.codegen.errors import backend_error
from manip.errors import CompilationFailed, CompiledBackendError, CompilerNotFound, InvalidInput
from manip.ik.fast.build import Library, compile_library
from manip.ik.fast.numpy_backend import solve_numpy
from manip.ik.fast.options import (
    LAMBDA0,
    LAMBDA_SCALE,
    Options,
    checked_array,
    group_labels,
    prepare_rows,
    row_error,
    solver_options,
)
from manip.ik.fast.plan import Plan, make_plan
from manip.ik.fast.result import CONVERGED, DLSBatchResult
from manip.kinematics.batch import check_frame
from manip.model.context import CacheSlot, KernelCache
from manip.safety import quote, require_count, require_memory
from manip.spatial import FloatArray
from manip.validate import fits

__all__ = [
    "BACKENDS",
    "SOLVER",
    "Solver",
    "solver_for",
    "compiled_available",
    "row_bytes",
    "batch_bytes",
    "dls_batch",
]

#: Valid ``backend`` values of :func:`dls_batch`.
BACKENDS = ("auto", "compiled", "numpy")


@dataclass
class Solver:
    """Everything cached for one (model, frame): plan and compiled library."""

    model: pin.Model
    frame_id: int
    plan: Plan
    library: Library | None = None
    library_error: str | None = None
    #: (key, options, packed parameters) of the last call, reused when the key matches.
    last_options: tuple[Any, Options, FloatArray] | None = None

    def compiled(self) -> Library:
        """The compiled kernel.

        Raises:
            CompiledBackendError: unsupported joints, no compiler, or build/verify failure.
        """
        if self.library is not None:
            return self.library
        if self.library_error is not None:
            raise backend_error(self.library_error)
        cmd = toolchain.find_compiler()
        if cmd is None:
            raise CompilerNotFound(
                toolchain.no_compiler_message(
                    "the compiled batch IK kernel", "use backend='numpy'"
                )
            )
        if self.plan.trace is None:
            self.library_error = (
                "the compiled batch IK kernel cannot trace this frame: "
                + (self.plan.unsupported or "a joint type batch_fk does not support")
            )
            raise CompilationFailed(self.library_error)
        try:
            built = compile_library(self.plan, self.model, self.frame_id, cmd)
        except CompilationFailed as exc:  # CompilerNotFound is not remembered
            self.library_error = str(exc)
            raise
        self.library = built.value
        return self.library


#: The :class:`Solver` of a frame in ``robot.cache``, by ``(id(model), frame_id)``.
SOLVER: CacheSlot[Solver] = CacheSlot("ik.fast.solver")


def solver_for(model: pin.Model, frame_id: int, cache: KernelCache) -> Solver:
    """The :class:`Solver` of a frame, cached in ``cache`` (``robot.cache``) per model object
    and frame (``frame_id`` is not checked here: see
    :func:`manip.kinematics.batch.check_frame`)."""
    key = SOLVER(id(model), frame_id)
    solver = cache.get(key)
    if solver is not None and solver.model is model:
        return solver
    solver = Solver(model, frame_id, make_plan(model, frame_id))
    cache.put(key, solver)
    return solver


def compiled_available(model: pin.Model, frame_id: int, *, cache: KernelCache) -> bool:
    """Whether :func:`dls_batch` can run compiled code for this frame (compiling it if needed).

    Args:
        model: The Pinocchio model.
        frame_id: Index in ``model.frames``.
        cache: The per-process kernel cache (``robot.cache``).
    """
    solver = solver_for(model, check_frame(model, frame_id), cache)
    try:
        solver.compiled()
    except CompiledBackendError:
        return False
    return True


def row_bytes(nv: int, compiled: bool) -> float:
    """Bytes per row of :func:`dls_batch` at its peak, its inputs included: the compiled
    kernel's start copy, result and statistics (measured ≈ 390 for the PUMA 560 and the Panda,
    with the caller's starts and targets), or the numpy iteration's working arrays (≈ 3.8 KB at
    6 joints, 4.1 KB at 7)."""
    return 8.0 * (40 + 2 * nv) if compiled else 8.0 * (160 + 56 * nv)


def batch_bytes(
    model: pin.Model, frame_id: int, rows: float, *, cache: KernelCache, backend: str = "auto"
) -> float:
    """Bytes :func:`dls_batch` takes for ``rows`` rows on the backend it will run (``"auto"``:
    the compiled one when it builds, which this may trigger)."""
    compiled = backend == "compiled" or (
        backend == "auto" and compiled_available(model, frame_id, cache=cache)
    )
    return float(rows) * row_bytes(int(model.nv), compiled)


def _check_rows(rows: int, max_iter: int, nv: int, compiled: bool) -> None:
    """Refuse a batch whose iterations (rows × max_iter, each a pose and Jacobian) exceed the
    sample limit or whose working arrays (:func:`row_bytes`) exceed the memory limit."""
    iterations, nbytes = float(rows) * max(max_iter, 1), rows * row_bytes(nv, compiled)
    if not fits(iterations, nbytes):
        what = f"a batch IK of {rows:,} rows"
        require_count(iterations, f"IK iterations ({what} × {max_iter} steps)")
        require_memory(nbytes, what)


def dls_batch(
    model: pin.Model,
    frame_id: int,
    targets: ArrayLike,
    q0: ArrayLike,
    *,
    cache: KernelCache,
    lower: ArrayLike,
    upper: ArrayLike,
    position_only: bool = False,
    weights: ArrayLike | None = None,
    max_iter: int = 100,
    tol_position: float = 1e-6,
    tol_orientation: float = 1e-6,
    lambda0: float = LAMBDA0,
    lambda_scale: float = LAMBDA_SCALE,
    groups: ArrayLike | None = None,
    backend: str = "auto",
) -> DLSBatchResult:
    """Damped least squares (Levenberg–Marquardt) IK of one frame for N independent rows.

    Row ``i`` drives the frame from ``q0[i]`` to ``targets[i]``; to solve one target from
    several seeds, repeat the target (and give the rows one ``groups`` label to stop at the first
    success). See :mod:`manip.ik.fast` for the iteration and the stopping rules.

    Args:
        model: The Pinocchio model (not modified; must not change between calls sharing
            ``cache``).
        frame_id: Index of the frame in ``model.frames``.
        targets: Poses ``T_world_frame`` to reach, shape ``(N, 4, 4)`` [m] (proper rotations).
        q0: Start configurations, shape ``(N, nq)`` [rad] / [m]; projected into the limits
            first, ``(cos θ, sin θ)`` pairs of continuous and planar joints normalised.
        cache: The per-process :class:`~manip.model.context.KernelCache` (``robot.cache``):
            the traced chain, the batch FK evaluators and the loaded kernel.
        lower: Lower joint limits, shape ``(nq,)`` [rad] / [m] (``-inf`` allowed; ignored for
            the coordinates of joints with ``nq != nv``: continuous and planar joints).
        upper: Upper joint limits, shape ``(nq,)``, ``upper >= lower``.
        position_only: Solve for the frame origin only (3 equations): for arms that cannot
            orient the frame freely (e.g. a planar 2R arm) or when orientation does not matter.
        weights: Task-space weights ``(6,)``: the step minimises ``‖diag(w) e‖² + λ² ‖Δq‖²``
            with ``e = [Δp [m]; Δθ [rad]]``; default ones (1 m of position error counts as
            much as 1 rad of orientation error, fine for metre-sized arms). Must be > 0. The
            tolerances below are checked on the unweighted errors.
        max_iter: Trial steps per row (each one pose + Jacobian evaluation) [-].
        tol_position: Converged when ``‖Δp‖ <= tol_position`` [m] …
        tol_orientation: … and the residual rotation angle ``<= tol_orientation`` [rad].
        lambda0: Initial damping λ [m] (per row).
        lambda_scale: λ is divided by this after an accepted step and multiplied after a
            rejected one (> 1).
        groups: Optional integer label per row, ``(N,)``; rows with the same label ``>= 0``
            solve the same target from different seeds: once one converges, the others are
            not started (compiled) or stopped (numpy), with status :data:`GROUP_SOLVED`.
            ``-1``: no group.
        backend: ``"compiled"`` (generated C, one call for all rows), ``"numpy"`` (the same
            iteration vectorised over the rows still running) or ``"auto"`` (compiled when a
            C compiler is available, else numpy; never raises for a missing compiler).

    Returns:
        A :class:`DLSBatchResult`.

    Raises:
        InvalidInput: bad shapes, non-finite targets or configurations, a target that is not a
            rigid transform, NaN or crossed limits, non-positive weights or parameters, unknown
            backend, or (numpy backend) a joint type the kernel cannot integrate.
        ResourceLimitExceeded: rows × ``max_iter`` over the sample limit, or the rows' working
            arrays (:func:`row_bytes`) over the memory limit.
        CompilerNotFound: ``backend="compiled"`` and no C compiler.
        CompilationFailed: ``backend="compiled"`` and the kernel does not build or verify, or
            the frame is behind a joint type that batch_fk does not trace.
    """
    if not isinstance(backend, str) or backend not in BACKENDS:
        raise InvalidInput(
            f"unknown batch IK backend {quote(backend)} (valid: {', '.join(BACKENDS)})"
        )
    frame_id = check_frame(model, frame_id)
    Tt = checked_array(targets, "targets", (None, 4, 4))
    n = Tt.shape[0]
    Q = checked_array(q0, "q0", (n, int(model.nq)), copy=True)
    solver = solver_for(model, frame_id, cache)
    plan = solver.plan
    settings = (position_only, max_iter, tol_position, tol_orientation, lambda0, lambda_scale)
    try:  # the validated options of the last call, when nothing changed (saves ≈ 10 µs)
        lo = np.asarray(lower, dtype=np.float64)
        hi = np.asarray(upper, dtype=np.float64)
        w = None if weights is None else np.asarray(weights, dtype=np.float64)
        arrays = tuple(None if a is None else (a.shape, a.tobytes()) for a in (lo, hi, w))
        key: Any = (arrays, settings)
        hash(key)
    except (TypeError, ValueError):
        key = None
    last = solver.last_options
    if key is not None and last is not None and last[0] == key:
        opt, packed = last[1], last[2]
    else:
        opt = solver_options(plan, lower, upper, weights, *settings)
        packed = opt.packed()
        if key is not None:
            solver.last_options = (key, opt, packed)
    group = group_labels(groups, n)
    library = None
    if backend != "numpy":
        try:
            library = solver.compiled()
        except CompiledBackendError:
            if backend == "compiled":
                raise
    _check_rows(n, opt.max_iter, int(model.nv), library is not None)
    if library is not None:
        stats = np.zeros((n, 4))
        solved = None if group is None else np.zeros(int(group.max(initial=0)) + 1, np.uint8)
        code = library.dls(
            Tt.ctypes.data,
            Q.ctypes.data,
            packed.ctypes.data,
            None if group is None else group.ctypes.data,
            None if solved is None else solved.ctypes.data,
            stats.ctypes.data,
            n,
            int(opt.m == 3),
        )
        if code >= 0:
            raise row_error(code)
        status = stats[:, 3].astype(np.int8)
        return DLSBatchResult(
            Q,
            stats[:, 0],
            stats[:, 1],
            stats[:, 2].astype(np.int64),
            status == CONVERGED,
            status,
            "compiled",
        )
    prepare_rows(plan, Tt, Q, opt)
    if plan.unsupported:
        raise InvalidInput(plan.unsupported)
    if n == 0:
        empty = np.zeros(0)
        return DLSBatchResult(
            Q, empty, empty.copy(), np.zeros(0, np.int64), np.zeros(0, bool),
            np.zeros(0, np.int8), "numpy",
        )
    Q, pos, ang, iterations, status = solve_numpy(model, frame_id, cache, plan, Tt, Q, opt, group)
    return DLSBatchResult(Q, pos, ang, iterations, status == CONVERGED, status, "numpy")
