"""The branches of a closed form, post-processed: each angle's representative ``q + 2πk`` within
the joint limits (the one nearest 0), and solutions equal modulo 2π counted once."""

from __future__ import annotations

import math
from collections.abc import Sequence

from manip.model.robot import LIMIT_TOLERANCE
from manip.spatial import FloatArray

__all__ = ["DUPLICATE_TOL", "wrap_toward_zero", "same_solution"]

#: Solutions closer than this in every joint ([rad] modulo 2π, or [m]) count as one.
DUPLICATE_TOL = 1e-7

_TWO_PI = 2.0 * math.pi


def wrap_toward_zero(
    q: FloatArray, revolute: Sequence[bool], lower: FloatArray, upper: FloatArray
) -> tuple[FloatArray, bool]:
    """Each angle's representative ``q + 2πk`` inside the limits (closest to 0 if several).

    The closed forms' convention (their angles come out of ``atan2``, near 0): unlike
    :meth:`manip.model.configuration_space.ConfigurationSpace.wrap` (``toward="zero"`` leaves a
    value no turn brings inside as it is, with a 1e-12 slack, and says nothing), an angle no
    turn brings inside is wrapped into [−π, π] and reported, the limits have
    :data:`~manip.model.robot.LIMIT_TOLERANCE` of slack, and the shift is computed in O(1) from
    ``math.remainder`` however wide the limits are.

    Args:
        q: Joint values ``(n,)`` [rad] / [m] (not modified).
        revolute: Per joint, whether it is an angle (the others are only checked).
        lower: Lower limits ``(n,)`` [rad] / [m] (infinite: the angle is wrapped into [−π, π]).
        upper: Upper limits ``(n,)``.

    Returns:
        ``(q, inside)``: the shifted values, and whether every joint is within its limits.
    """
    out = q.copy()
    inside = True
    tol = LIMIT_TOLERANCE
    for i, rev in enumerate(revolute):
        lo, hi = float(lower[i]), float(upper[i])
        if not rev:
            inside = inside and lo - tol <= out[i] <= hi + tol
            continue
        value = math.remainder(float(out[i]), _TWO_PI)
        if not (math.isfinite(lo) and math.isfinite(hi)):
            out[i] = value
            continue
        k_lo = math.ceil((lo - tol - value) / _TWO_PI)
        k_hi = math.floor((hi + tol - value) / _TWO_PI)
        if k_lo > k_hi:
            out[i] = value
            inside = False
            continue
        # |value + 2πk| grows with |k| (|value| ≤ π): the k nearest 0 in range, in O(1) however
        # wide the limits are
        out[i] = value + _TWO_PI * min(max(0, k_lo), k_hi)
    return out, inside


def same_solution(q1: FloatArray, q2: FloatArray, revolute: Sequence[bool]) -> bool:
    """Whether two solutions agree to :data:`DUPLICATE_TOL` in every joint (angles modulo 2π)."""
    for a, b, rev in zip(q1, q2, revolute):
        diff = math.remainder(a - b, _TWO_PI) if rev else a - b
        if abs(diff) > DUPLICATE_TOL:
            return False
    return True
