"""The result of the batch DLS solver: one final configuration, error pair, iteration count and
status code per row, and the status codes themselves."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from manip.spatial import FloatArray

__all__ = [
    "CONVERGED",
    "MAX_ITER",
    "STALLED",
    "GROUP_SOLVED",
    "STATUS_NAMES",
    "DLSBatchResult",
]

#: ``DLSBatchResult.status``: both errors within tolerance.
CONVERGED = 0
#: ``max_iter`` trial steps taken without converging.
MAX_ITER = 1
#: The damping exceeded :data:`~manip.ik.fast.options.LAMBDA_MAX`: no step of any length
#: reduces the error (a local minimum of the error, often on a joint limit, or an unreachable
#: target).
STALLED = 2
#: Another row with the same ``groups`` label converged first, so this row was not started
#: (compiled backend: rows run in order; ``q`` is the projected start, its errors are NaN) or
#: was stopped where it was (numpy backend: rows run together; errors at that point).
GROUP_SOLVED = 3
#: Names of the status codes, by code.
STATUS_NAMES = ("converged", "max_iter", "stalled", "group_solved")


@dataclass(frozen=True)
class DLSBatchResult:
    """Result of :func:`~manip.ik.fast.solver.dls_batch`, one entry per row.

    Attributes:
        q: Final configurations, shape ``(N, nq)`` [rad] / [m], inside the joint limits (the
            best iterate: the one with the smallest weighted error seen by the row).
        position_error: ``‖p_target − p(q)‖``, shape ``(N,)`` [m] (NaN for rows the compiled
            backend did not start, status :data:`GROUP_SOLVED`).
        orientation_error: Angle of ``R_target R(q)ᵀ``, shape ``(N,)`` [rad] (reported in
            position-only mode too; NaN where ``position_error`` is).
        iterations: Trial steps taken, ``(N,)`` int64 (each one pose + Jacobian evaluation;
            a failed factorisation counts too).
        converged: ``status == CONVERGED``: the kernel's own check of both tolerances (only the
            position's with ``position_only``); re-verify with Pinocchio FK where it matters.
        status: :data:`CONVERGED`, :data:`MAX_ITER`, :data:`STALLED` or :data:`GROUP_SOLVED`
            (names in :data:`STATUS_NAMES`), ``(N,)`` int8.
        backend: ``"compiled"`` or ``"numpy"``: which implementation ran.
    """

    q: FloatArray
    position_error: FloatArray
    orientation_error: FloatArray
    iterations: np.ndarray
    converged: np.ndarray
    status: np.ndarray
    backend: str
