"""Every closed-form solution of a target pose: the frame offsets undone, the branches of the
structure's closed form enumerated, wrapped into the limits, verified by the Pinocchio model's FK
and deduplicated."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.ik.analytic.branches import same_solution
from manip.ik.analytic.elementary import inverse_transform
from manip.ik.analytic.pieper import pieper_solutions
from manip.ik.analytic.planar import planar_solutions
from manip.ik.analytic.structure import analytic_reason, frame_offset, robot_structure
from manip.ik.result import check_target
from manip.kinematics import fk
from manip.model.robot import LIMIT_TOLERANCE, Robot
from manip.spatial import FloatArray, pose_distance

__all__ = [
    "POSITION_TOL",
    "ORIENTATION_TOL",
    "analytic_solutions",
]

#: Largest position error [m] of a returned solution (FK of the Pinocchio model vs the target).
POSITION_TOL = 1e-9
#: Largest orientation error [rad] of a returned solution.
ORIENTATION_TOL = 1e-9


# ---------------------------------------------------------------------- public entry point
def analytic_solutions(
    robot: Robot,
    T: ArrayLike,
    *,
    frame: str | None = None,
    within_limits: bool = True,
) -> list[FloatArray]:
    """Every closed-form configuration whose forward kinematics equals the target pose.

    Args:
        robot: A robot built from a D-H table whose structure has a closed form
            (:func:`supports_analytic`).
        T: Target pose ``^B_F T`` of ``frame`` in the base frame (4×4, translation [m]).
        frame: The target frame, fixed to the last link (default: the tool frame).
        within_limits: Drop solutions outside the joint limits.

    Returns:
        Distinct configurations (each of length ``robot.nq``) [rad] / [m], each verified by the
        Pinocchio model's FK to :data:`POSITION_TOL` and :data:`ORIENTATION_TOL` (the planar 2R:
        position only). Empty when the target is out of reach. Order: shoulder, then elbow, then
        wrist branch, as the closed form meets them.

    Raises:
        InvalidInput: a malformed ``T`` (not 4×4, not finite, not a rigid transform), or a robot or
            frame without a closed form (the message says why).
        FrameNotFound: unknown frame.
    """
    T = check_target(T)
    structure = robot_structure(robot)
    table = structure.table
    if structure.kind is None or table is None:
        raise InvalidInput(f"{robot.name}: no closed-form inverse kinematics: {structure.reason}")
    XNF = frame_offset(robot, table, frame)
    if XNF is None:
        raise InvalidInput(f"{robot.name}: {analytic_reason(robot, frame)}")
    frame_name = robot.model.frames[robot.frame_id(frame)].name
    lower, upper = robot.lower, robot.upper
    revolute = [link.is_revolute for link in table.links]
    T0F = inverse_transform(table.base) @ T  # the target frame in D-H frame {0}
    if structure.kind in ("pieper", "stanford"):
        raw = pieper_solutions(table, T0F @ inverse_transform(XNF), lower, upper)
    else:
        raw = planar_solutions(table, T0F, XNF)
    position_only = structure.kind == "planar2r"
    out: list[FloatArray] = []
    finite = [q for q in raw if np.all(np.isfinite(q))]
    if not finite:
        return out
    space = robot.space  # every branch wrapped in one call
    wrapped = space.wrap(np.array(finite), toward="zero", outside="nearest", tol=LIMIT_TOLERANCE)
    inside = space.within_limits(wrapped, LIMIT_TOLERANCE)
    for q, ok in zip(wrapped, inside):
        if within_limits and not ok:
            continue
        dp, dr = pose_distance(fk(robot, q, frame_name, limits="ignore"), T)
        if dp > POSITION_TOL or (not position_only and dr > ORIENTATION_TOL):
            continue
        if not any(same_solution(q, other, revolute) for other in out):
            out.append(q)
    return out
