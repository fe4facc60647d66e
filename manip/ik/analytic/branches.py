"""The branches of a closed form, post-processed: wrapped into the limits by the configuration
space (:meth:`manip.model.configuration_space.ConfigurationSpace.wrap`, ``toward="zero"``),
checked by the model's forward kinematics, and solutions equal modulo 2π counted once.

:func:`finish_branches` does it for N targets and all their branches at once (one call of
:meth:`~manip.model.configuration_space.ConfigurationSpace.wrap`, one of
:func:`manip.kinematics.batch.fk_batch`); the compiled kernel does the same in C and is checked
against it."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from manip.kinematics.batch import fk_batch
from manip.model.robot import LIMIT_TOLERANCE, Robot
from manip.spatial import FloatArray

__all__ = [
    "DUPLICATE_TOL",
    "POSITION_TOL",
    "ORIENTATION_TOL",
    "same_solution",
    "pose_errors_batch",
    "finish_branches",
]

#: Solutions closer than this in every joint ([rad] modulo 2π, or [m]) count as one.
DUPLICATE_TOL = 1e-7
#: Largest position error [m] of a returned solution (FK of the Pinocchio model vs the target).
POSITION_TOL = 1e-9
#: Largest orientation error [rad] of a returned solution.
ORIENTATION_TOL = 1e-9

_TWO_PI = 2.0 * math.pi


def same_solution(q1: FloatArray, q2: FloatArray, revolute: Sequence[bool]) -> bool:
    """Whether two solutions agree to :data:`DUPLICATE_TOL` in every joint (angles modulo 2π)."""
    for a, b, rev in zip(q1, q2, revolute):
        diff = math.remainder(a - b, _TWO_PI) if rev else a - b
        if abs(diff) > DUPLICATE_TOL:
            return False
    return True


def pose_errors_batch(F: FloatArray, T: FloatArray) -> tuple[FloatArray, FloatArray]:
    """:func:`manip.spatial.pose_distance` of each pose ``F[i]`` to its target ``T[i]``.

    Args:
        F: Poses, shape ``(M, 4, 4)``.
        T: Targets, shape ``(M, 4, 4)``.

    Returns:
        Position [m] and orientation [rad] errors, each of shape ``(M,)``.
    """
    with np.errstate(over="ignore", invalid="ignore"):
        dp = F[:, :3, 3] - T[:, :3, 3]
        E = np.swapaxes(T[:, :3, :3], 1, 2) @ F[:, :3, :3]
        s = 0.5 * np.sqrt(
            (E[:, 2, 1] - E[:, 1, 2]) ** 2
            + (E[:, 0, 2] - E[:, 2, 0]) ** 2
            + (E[:, 1, 0] - E[:, 0, 1]) ** 2
        )
        c = 0.5 * ((E[:, 0, 0] + E[:, 1, 1] + E[:, 2, 2]) - 1.0)
        return np.sqrt(np.einsum("ij,ij->i", dp, dp)), np.arctan2(s, c)


def _duplicates(Q: FloatArray, valid: np.ndarray, revolute: np.ndarray) -> np.ndarray:
    """``valid`` with each branch dropped that equals an earlier kept branch of its target."""
    N, B, _ = Q.shape
    with np.errstate(invalid="ignore"):
        d = Q[:, :, None, :] - Q[:, None, :, :]  # (N, B, B, nq)
        r = np.fmod(d, _TWO_PI)  # exact; then into [−π, π] as math.remainder
        r = np.where(r > math.pi, r - _TWO_PI, np.where(r < -math.pi, r + _TWO_PI, r))
        same = np.all(np.abs(np.where(revolute, r, d)) <= DUPLICATE_TOL, axis=-1)
    kept = valid.copy()
    for j in range(1, B):
        kept[:, j] &= ~np.any(kept[:, :j] & same[:, :j, j], axis=1)
    return kept


def finish_branches(
    robot: Robot,
    frame_id: int,
    Ts: FloatArray,
    raw: FloatArray,
    revolute: np.ndarray,
    *,
    within_limits: bool,
    position_only: bool,
) -> tuple[FloatArray, np.ndarray]:
    """Wrap, check and deduplicate the raw branches of ``N`` targets.

    Args:
        robot: The robot.
        frame_id: The target frame.
        Ts: The targets ``^B_F T``, shape ``(N, 4, 4)``.
        raw: Branches from the closed form, shape ``(N, B, nq)`` (NaN rows: no branch).
        revolute: Which joints are angles (compared modulo 2π), shape ``(nq,)``.
        within_limits: Drop branches outside the joint limits.
        position_only: Check the position only (planar 2R).

    Returns:
        ``(Q, valid)``: the wrapped solutions, shape ``(N, B, nq)``, NaN where ``valid``
        (shape ``(N, B)``) is False; a branch is valid when it exists, is within the limits
        (with ``within_limits``), its forward kinematics is within :data:`POSITION_TOL` and
        :data:`ORIENTATION_TOL` of the target, and no earlier valid branch of the same target
        equals it (:data:`DUPLICATE_TOL`).
    """
    N, B, nq = raw.shape
    flat = raw.reshape(N * B, nq)
    Q = np.full((N * B, nq), np.nan)
    valid = np.zeros(N * B, dtype=bool)
    rows = np.flatnonzero(np.all(np.isfinite(flat), axis=1))
    if rows.size:
        space = robot.space
        W = space.wrap(flat[rows], toward="zero", outside="nearest", tol=LIMIT_TOLERANCE)
        ok = space.within_limits(W, LIMIT_TOLERANCE) if within_limits else np.ones(rows.size, bool)
        F = fk_batch(robot.model, frame_id, W, cache=robot.cache)
        dp, dr = pose_errors_batch(F, Ts[rows // B])
        ok &= dp <= POSITION_TOL
        if not position_only:
            ok &= dr <= ORIENTATION_TOL
        Q[rows] = W
        valid[rows] = ok
    Q3, valid2 = Q.reshape(N, B, nq), valid.reshape(N, B)
    valid2 = _duplicates(Q3, valid2, revolute)
    Q3[~valid2] = np.nan
    return Q3, valid2
