"""The closed forms branch by branch in scalar Python, each branch checked by its own call of
the model's forward kinematics: the first form of :func:`analytic_solutions`, kept as the
independent reference the vectorised and compiled forms are tested against (≈ 3 ms for the
eight PUMA 560 branches; use :func:`manip.ik.analytic.analytic_solutions`)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.ik.analytic.branches import ORIENTATION_TOL, POSITION_TOL, same_solution
from manip.ik.analytic.elementary import inverse_transform
from manip.ik.analytic.pieper import pieper_solutions
from manip.ik.analytic.planar import planar_solutions
from manip.ik.analytic.structure import analytic_reason, frame_offset, robot_structure
from manip.ik.result import check_target
from manip.kinematics import fk
from manip.model.robot import LIMIT_TOLERANCE, Robot
from manip.spatial import FloatArray, pose_distance

__all__ = ["reference_solutions"]


def reference_solutions(
    robot: Robot,
    T: ArrayLike,
    *,
    frame: str | None = None,
    within_limits: bool = True,
) -> list[FloatArray]:
    """:func:`~manip.ik.analytic.analytic_solutions`, one branch at a time (same arguments,
    same checks, same result up to rounding and the order of the general quartic's roots).

    Raises:
        InvalidInput: a malformed ``T``, or a robot or frame without a closed form.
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
