"""Every closed-form solution of N targets in vectorised numpy: the branches of the plan's
closed form in fixed slots (:mod:`~manip.ik.analytic.vector_pieper`,
:mod:`~manip.ik.analytic.vector_planar`), then wrapped, checked and deduplicated
(:func:`~manip.ik.analytic.branches.finish_branches`). The backend without a C compiler, and
the twin the compiled kernel is verified against."""

from __future__ import annotations

import numpy as np

from manip.ik.analytic.branches import finish_branches
from manip.ik.analytic.plan import AnalyticPlan
from manip.ik.analytic.vector_pieper import pieper_branches
from manip.ik.analytic.vector_planar import planar_branches
from manip.model.robot import Robot
from manip.spatial import FloatArray

__all__ = ["CHUNK", "raw_branches", "solve_numpy"]

#: Targets per step of :func:`solve_numpy` (its temporaries take ≈ 20 kB a target).
CHUNK = 2048


def raw_branches(plan: AnalyticPlan, Ts: FloatArray) -> FloatArray:
    """The closed form's branches of targets ``Ts`` (shape ``(N, 4, 4)``), unwrapped and
    unchecked: shape ``(N, plan.branches, nq)``, NaN rows where a branch does not exist."""
    with np.errstate(all="ignore"):  # absurd targets (1e300 m) overflow into NaN: no branch
        Tn = plan.left @ Ts @ plan.right
        if plan.arm is not None:
            return pieper_branches(plan, Tn)
        return planar_branches(plan, Tn)


def solve_numpy(
    robot: Robot, plan: AnalyticPlan, Ts: FloatArray, within_limits: bool
) -> tuple[FloatArray, np.ndarray]:
    """``(Q, valid)`` of targets ``Ts`` (validated, shape ``(N, 4, 4)``): see
    :func:`~manip.ik.analytic.branches.finish_branches`; :data:`CHUNK` targets at a time."""
    n = Ts.shape[0]
    Q = np.empty((n, plan.branches, plan.nq))
    valid = np.empty((n, plan.branches), dtype=bool)
    for start in range(0, n, CHUNK):
        part = Ts[start : start + CHUNK]
        Q[start : start + CHUNK], valid[start : start + CHUNK] = finish_branches(
            robot,
            plan.frame_id,
            part,
            raw_branches(plan, part),
            plan.revolute,
            within_limits=within_limits,
            position_only=plan.position_only,
        )
    return Q, valid
