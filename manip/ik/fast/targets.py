"""Whole targets in one compiled call: each target from its own start, then from a table of
restart seeds until one converges (the kernel's ``manip_dls_targets``).

:class:`TargetSolver` holds what one (model, frame, settings, seed table) needs: the loaded
kernel, the packed parameters and the seeds, and, per thread, preallocated buffers for the
one-target call (:meth:`TargetSolver.one`), so that solving one target costs a buffer copy, one
foreign call and a few float conversions besides the kernel. :meth:`TargetSolver.many` solves N
targets in one call (:func:`manip.ik.solve_batch`).

What the kernel reports is the verification: a target is converged when the position and
orientation errors of the returned configuration, computed from the kernel's own pose (the
traced FK, checked against Pinocchio when the library is loaded,
:func:`~manip.ik.fast.build.verify_library`), are within the tolerances and every limited
coordinate is inside its limits. Targets are checked in C with the rules of
:func:`manip.spatial.check_transform` (finite; last row ``0 0 0 1``, ``max |RᵀR − I|`` and
``|det R − 1|`` within :data:`~manip.spatial.ROTATION_TOL`; ``det R ≥ 0``).
"""

from __future__ import annotations

import ctypes
import threading
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.errors import CompiledBackendError
from manip.ik.fast.c_source import TARGET_STATS
from manip.ik.fast.options import LAMBDA0, LAMBDA_SCALE, solver_options
from manip.ik.fast.result import CONVERGED
from manip.ik.fast.solver import solver_for
from manip.kinematics.batch import check_frame
from manip.model.context import KernelCache
from manip.spatial import FloatArray

__all__ = ["TARGET_PROBLEMS", "TargetsResult", "TargetSolver", "target_solver"]

#: What a nonzero problem code of ``manip_dls_targets`` (``8 · target + problem``) means.
TARGET_PROBLEMS = {
    1: "target {i} is not finite",
    2: "target {i} is not a rigid transform",
    3: "the start of target {i} is not finite",
    4: "the start of target {i} has a (cos θ, sin θ) pair equal to (0, 0)",
}

_SIZE = ctypes.c_ssize_t


@dataclass(frozen=True)
class TargetsResult:
    """What :meth:`TargetSolver.many` found, one entry per target.

    Attributes:
        q: Configurations ``(N, nq)``: the converged one, else the best one found (smallest
            position + orientation error), inside the limits.
        position_error: ``‖p_target − p(q)‖`` ``(N,)`` [m], from the kernel's FK.
        orientation_error: Angle of ``R_target R(q)ᵀ`` ``(N,)`` [rad] (also with
            ``position_only``).
        iterations: Trial steps ``(N,)``, summed over the starts run.
        restarts: Seeds started after the target's own start ``(N,)``.
        converged: Both tolerances met (the position's only with ``position_only``) inside
            the limits ``(N,)``.
        status: :data:`~manip.ik.fast.result.CONVERGED`, else the best start's status
            ``(N,)`` int8.
    """

    q: FloatArray
    position_error: FloatArray
    orientation_error: FloatArray
    iterations: np.ndarray
    restarts: np.ndarray
    converged: np.ndarray
    status: np.ndarray


class _Buffers:
    """One thread's buffers of the one-target call and their C pointers."""

    def __init__(self, nq: int) -> None:
        self.T = np.zeros((4, 4))
        self.q0 = np.zeros(nq)
        self.q = np.zeros(nq)
        self.st = np.zeros(TARGET_STATS)
        self.pointers = tuple(
            ctypes.c_void_p(a.ctypes.data) for a in (self.T, self.q0, self.q, self.st)
        )


class TargetSolver:
    """The compiled target solve of one (model, frame, settings, seed table).

    Args:
        function: The library's ``manip_dls_targets`` (its own function object: arguments are
            passed as ctypes objects, without per-call conversion).
        nq: Configuration coordinates of the model.
        packed: The kernel's parameter block (:meth:`~manip.ik.fast.options.Options.packed`).
        seeds: Restart seeds ``(S, nq)``, tried in order after a target's own start.
        position_only: Place the frame's origin only.
    """

    #: The status of a converged target (:data:`~manip.ik.fast.result.CONVERGED`).
    CONVERGED = CONVERGED

    def __init__(
        self, function: Any, nq: int, packed: FloatArray, seeds: FloatArray, position_only: bool
    ) -> None:
        self.nq = nq
        self.position_only = bool(position_only)
        self._function = function
        self._packed = np.array(packed, dtype=np.float64)
        self._seeds = np.array(seeds, dtype=np.float64).reshape(-1, nq)
        if not self._seeds.size:  # a valid pointer even without seeds
            self._seeds = np.zeros((1, nq))
            self.nseeds = 0
        else:
            self.nseeds = int(self._seeds.shape[0])
        self._seeds.flags.writeable = False
        self._fixed = (
            _SIZE(0),  # q0_step: one start
            ctypes.c_void_p(self._seeds.ctypes.data),
            _SIZE(self.nseeds),
            ctypes.c_void_p(self._packed.ctypes.data),
            ctypes.c_int(int(self.position_only)),
        )
        self._one = _SIZE(1)
        self._local = threading.local()

    def with_seeds(self, seeds: FloatArray) -> TargetSolver:
        """The same solve with another seed table."""
        return TargetSolver(self._function, self.nq, self._packed, seeds, self.position_only)

    def _buffers(self) -> _Buffers:
        try:
            return self._local.buffers  # type: ignore[no-any-return]
        except AttributeError:
            self._local.buffers = _Buffers(self.nq)
            return self._local.buffers  # type: ignore[no-any-return]

    def one(self, T: FloatArray, q0: FloatArray) -> tuple[int, FloatArray, list[float]]:
        """Solve one target.

        Args:
            T: The target ``(4, 4)`` (float64).
            q0: Its start ``(nq,)`` (float64).

        Returns:
            ``(code, q, stats)``: ``code`` −1 when solved (converged or not), else the
            problem of :data:`TARGET_PROBLEMS` (then ``q`` and ``stats`` are meaningless);
            ``q`` a new array; ``stats`` the six numbers of
            :data:`~manip.ik.fast.c_source.TARGET_STATS`.
        """
        b = self._buffers()
        b.T[...] = T
        b.q0[...] = q0
        t, q0p, qp, stp = b.pointers
        step, seeds, nseeds, packed, position_only = self._fixed
        code = self._function(
            t, q0p, step, seeds, nseeds, packed, position_only, qp, stp, self._one
        )
        return int(code), b.q.copy(), b.st.tolist()

    def many(self, targets: FloatArray, starts: FloatArray) -> int | TargetsResult:
        """Solve N targets in one call.

        Args:
            targets: ``(N, 4, 4)`` float64, C-ordered.
            starts: ``(N, nq)`` (one start per target) or ``(nq,)`` (one for all).

        Returns:
            The :class:`TargetsResult`, or the code ``8 · target + problem`` of the first bad
            target (:data:`TARGET_PROBLEMS`).
        """
        targets = np.ascontiguousarray(targets, dtype=np.float64)
        starts = np.ascontiguousarray(starts, dtype=np.float64)
        n = int(targets.shape[0])
        Q = np.empty((n, self.nq))
        st = np.empty((n, TARGET_STATS))
        step = 0 if starts.ndim == 1 else self.nq
        _, seeds, nseeds, packed, position_only = self._fixed
        code = int(
            self._function(
                ctypes.c_void_p(targets.ctypes.data),
                ctypes.c_void_p(starts.ctypes.data),
                _SIZE(step),
                seeds,
                nseeds,
                packed,
                position_only,
                ctypes.c_void_p(Q.ctypes.data),
                ctypes.c_void_p(st.ctypes.data),
                _SIZE(n),
            )
        )
        if code >= 0:
            return code
        status = st[:, 3].astype(np.int8)
        return TargetsResult(
            Q,
            st[:, 0],
            st[:, 1],
            st[:, 2].astype(np.int64),
            st[:, 4].astype(np.int64),
            status == CONVERGED,
            status,
        )


def target_solver(
    model: pin.Model,
    frame_id: int,
    *,
    cache: KernelCache,
    lower: ArrayLike,
    upper: ArrayLike,
    seeds: FloatArray,
    position_only: bool = False,
    max_iter: int = 25,
    tol_position: float = 1e-6,
    tol_orientation: float = 1e-6,
    backend: str = "auto",
) -> TargetSolver | None:
    """The :class:`TargetSolver` of a frame, or ``None`` when the compiled kernel is not to be
    used (``backend="numpy"``) or cannot be (no compiler, a joint it does not trace; with
    ``backend="compiled"`` that raises instead). The caller keeps it (it is not cached here).

    Args:
        model: The Pinocchio model.
        frame_id: The frame.
        cache: The per-process kernel cache (``robot.cache``) holding the loaded kernel.
        lower: Lower joint limits ``(nq,)``.
        upper: Upper joint limits ``(nq,)``.
        seeds: Restart seeds ``(S, nq)``.
        position_only: Place the frame's origin only.
        max_iter: Trial steps per start.
        tol_position: Position tolerance [m].
        tol_orientation: Orientation tolerance [rad].
        backend: ``"auto"``, ``"compiled"`` or ``"numpy"``.

    Raises:
        InvalidInput: bad limits or settings (:func:`~manip.ik.fast.options.solver_options`).
        CompiledBackendError: ``backend="compiled"`` and no kernel.
    """
    if backend == "numpy":
        return None
    frame_id = check_frame(model, frame_id)
    solver = solver_for(model, frame_id, cache)
    try:
        library = solver.compiled()
    except CompiledBackendError:
        if backend == "compiled":
            raise
        return None
    opt = solver_options(
        solver.plan, lower, upper, None, position_only, max_iter, tol_position,
        tol_orientation, LAMBDA0, LAMBDA_SCALE,
    )
    return TargetSolver(library.targets, int(model.nq), opt.packed(), seeds, position_only)
