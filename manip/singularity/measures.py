"""Singular-value measures of a task Jacobian: σ_min, manipulability, inverse condition, det.

:func:`measures_of` takes one Jacobian; :func:`batch_measures` takes N configurations and
evaluates their poses and Jacobians block by block on the batch kinematics (no Python loop per
configuration). A configuration is **singular** in a task when the task Jacobian loses rank: its
smallest singular value is below ``tol`` (default :data:`SINGULAR_TOL`).

Units: the singular values of a full Jacobian mix [m/rad] (linear rows) and [rad/rad]; the
translational and rotational parts are reported separately as well
(:class:`~manip.singularity.analysis.Singularity`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.kinematics.jacobians import TASK_ROWS, poses_and_jacobians
from manip.model.robot import Robot
from manip.safety import require_memory
from manip.singularity.tasks import resolve_task
from manip.spatial import FloatArray
from manip.validate import fits, integer, positive, real_array

__all__ = [
    "MEASURES",
    "MEASURE_CHUNK",
    "SINGULAR_TOL",
    "Measures",
    "batch_measures",
    "measure_bytes",
    "measures_of",
]

#: Smallest singular value below which a task Jacobian counts as rank deficient.
SINGULAR_TOL = 1e-6

MEASURES = ("sigma_min", "manipulability", "inverse_condition", "det")

#: Configurations per block of :func:`batch_measures` (poses, Jacobians and their SVDs).
MEASURE_CHUNK = 65536


def measure_bytes(points: float, robot: Robot, chunk: int = MEASURE_CHUNK) -> float:
    """Bytes of the measures at ``points`` configurations (:func:`batch_measures` with the
    configurations and the grids of a map): ≈ 100 + 8 nq per point, plus one block of poses,
    Jacobians and singular values, 8 (24 + 12 nv) per row (measured: 149 per point and 640 per
    block row for the PUMA 560, 149 and 739 for the Panda)."""
    rows = min(float(points), float(chunk))
    return float(points) * (100 + 8 * robot.nq) + rows * 8 * (24 + 12 * robot.nv)


@dataclass(frozen=True)
class Measures:
    """Singular-value measures of one task Jacobian (``m × n``).

    Attributes:
        singular_values: Descending, ``min(m, n)`` of them.
        rank: Number of singular values ≥ ``tol``.
        sigma_min: Smallest singular value (0 when ``m > n``: some direction is always lost).
        sigma_max: Largest singular value.
        manipulability: Yoshikawa's ``√det(J Jᵀ)`` (the product of the singular values; 0 when
            ``m > n``).
        inverse_condition: ``σ_min / σ_max`` (0 at a singularity, 1 when isotropic).
        det: ``det J`` for a square Jacobian, else ``None``.
    """

    singular_values: list[float]
    rank: int
    sigma_min: float
    sigma_max: float
    manipulability: float
    inverse_condition: float
    det: float | None


def measures_of(J: ArrayLike, tol: float = SINGULAR_TOL) -> Measures:
    """:class:`Measures` of a Jacobian (any ``m × n`` shape).

    Raises:
        InvalidInput: ``J`` not a finite real matrix, or ``tol`` not positive.
    """
    J = real_array(J, "J", (None, None))
    tol = positive(tol, "tol")
    m, n = J.shape
    s = np.linalg.svd(J, compute_uv=False) if J.size else np.zeros(0)
    smax = float(s[0]) if s.size else 0.0
    smin = float(s[-1]) if (s.size and m <= n) else 0.0
    manip = float(np.prod(s)) if m <= n else 0.0
    return Measures(
        singular_values=[float(v) for v in s],
        rank=int(np.sum(s >= tol)),
        sigma_min=smin,
        sigma_max=smax,
        manipulability=manip,
        inverse_condition=smin / smax if smax > 0 else 0.0,
        det=float(np.linalg.det(J)) if m == n else None,
    )


def batch_measures(
    robot: Robot,
    Q: ArrayLike,
    *,
    task: str | None = None,
    frame: str | None = None,
    chunk: int = MEASURE_CHUNK,
) -> dict[str, FloatArray]:
    """Measures at N configurations: ``sigma_min``, ``sigma_max``, ``manipulability``,
    ``inverse_condition`` and, for a square task Jacobian, the signed ``det``; arrays of length
    N.

    Args:
        robot: The robot.
        Q: Configurations ``(N, nq)`` (or one, ``(nq,)``).
        task: Task space (default :func:`~manip.singularity.tasks.default_task`).
        frame: Frame name; the tool frame by default.
        chunk: Configurations per block of poses and Jacobians.

    Raises:
        InvalidInput: ``Q`` not real configurations of the robot's width, a bad ``chunk``.
        ResourceLimitExceeded: the arrays (:func:`measure_bytes`) over the memory limit.
    """
    task = resolve_task(robot, task, frame)
    rows = list(TASK_ROWS[task])
    Q = real_array(Q, "Q (configurations)")
    chunk = integer(chunk, "chunk")
    if Q.ndim not in (1, 2) or Q.shape[-1] != robot.nq:
        raise InvalidInput(f"Q must have shape (N, {robot.nq}) or ({robot.nq},), got {Q.shape}")
    n = Q.shape[0] if Q.ndim == 2 else 1
    nbytes = measure_bytes(n, robot, chunk)
    if not fits(nbytes=nbytes):  # (called per point by the searches: no message unless needed)
        require_memory(nbytes, f"the measures at {n:,} configurations")
    m, nv = len(rows), robot.nv
    out = {
        key: np.empty(n)
        for key in ("sigma_min", "sigma_max", "manipulability", "inverse_condition")
    }
    if m == nv:
        out["det"] = np.empty(n)
    for start in range(0, n, chunk):
        stop = min(start + chunk, n)
        _, J = poses_and_jacobians(robot, Q[start:stop] if Q.ndim == 2 else Q, frame)
        J = J[:, rows]
        s = np.linalg.svd(J, compute_uv=False)
        if m <= nv:
            smin = s[:, -1]
            manip = np.prod(s, axis=1)
        else:
            smin = np.zeros(stop - start)
            manip = np.zeros(stop - start)
        smax = s[:, 0]
        out["sigma_min"][start:stop] = smin
        out["sigma_max"][start:stop] = smax
        out["manipulability"][start:stop] = manip
        out["inverse_condition"][start:stop] = np.divide(
            smin, smax, out=np.zeros_like(smin), where=smax > 0
        )
        if m == nv:
            out["det"][start:stop] = np.linalg.det(J)
    return out
