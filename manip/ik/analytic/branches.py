"""The branches of a closed form, post-processed: solutions equal modulo 2π counted once (the
angles are wrapped into the limits by the configuration space:
:meth:`manip.model.configuration_space.ConfigurationSpace.wrap`, ``toward="zero"``)."""

from __future__ import annotations

import math
from collections.abc import Sequence

from manip.spatial import FloatArray

__all__ = ["DUPLICATE_TOL", "same_solution"]

#: Solutions closer than this in every joint ([rad] modulo 2π, or [m]) count as one.
DUPLICATE_TOL = 1e-7

_TWO_PI = 2.0 * math.pi


def same_solution(q1: FloatArray, q2: FloatArray, revolute: Sequence[bool]) -> bool:
    """Whether two solutions agree to :data:`DUPLICATE_TOL` in every joint (angles modulo 2π)."""
    for a, b, rev in zip(q1, q2, revolute):
        diff = math.remainder(a - b, _TWO_PI) if rev else a - b
        if abs(diff) > DUPLICATE_TOL:
            return False
    return True
