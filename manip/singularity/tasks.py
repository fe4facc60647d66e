"""Task spaces: which rows of the frame's Jacobian a singularity measure keeps.

Every measure is taken in a **task space**: the rows of the ``"aligned"`` Jacobian (Craig's
``^0 J``) that the task keeps (:data:`~manip.kinematics.jacobians.TASK_ROWS`): ``full`` (vx, vy,
vz, ωx, ωy, ωz), ``position``, ``orientation``, ``planar`` (vx, vy, ωz) or ``planar-position``
(vx, vy). By default an arm whose motion stays in the base XY plane uses its plane
(``planar-position`` with two joints, ``planar`` with more: the 2R arm's singularity lives in its
2 × 2 positional Jacobian), an arm with six or more joints uses ``full``, and any other arm
``position``. A task with more rows than the arm has joints is singular everywhere; the measures
still say how much.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from manip.kinematics.jacobians import TASK_ROWS, jacobian
from manip.model.context import CacheSlot
from manip.model.robot import Robot
from manip.validate import choice

__all__ = ["PLANAR", "default_task", "is_planar", "resolve_task", "task_parts"]

#: Whether a frame (key: its name) moves in the base XY plane, in the robot's kernel cache.
PLANAR: CacheSlot[bool] = CacheSlot("singularity.is_planar")


def is_planar(robot: Robot, frame: str | None = None) -> bool:
    """Whether the frame moves in the base XY plane: no vz, ωx, ωy at random configurations."""
    key = PLANAR(frame or robot.tool_frame)
    return robot.cache.get_or_build(key, lambda: _planar(robot, frame))


def _planar(robot: Robot, frame: str | None) -> bool:
    rng = np.random.default_rng(0)
    lower = np.where(np.isfinite(robot.lower), robot.lower, -np.pi)
    upper = np.where(np.isfinite(robot.upper), robot.upper, np.pi)
    for _ in range(3):
        q = (
            pin.randomConfiguration(robot.model, lower, upper)
            if robot.nq != robot.nv
            else (rng.uniform(lower, upper))
        )
        J = jacobian(robot, q, frame)
        if np.abs(J[[2, 3, 4]]).max() > 1e-12:
            return False
    return True


def default_task(robot: Robot, frame: str | None = None) -> str:
    """The task space used when none is given (see the module docstring)."""
    if is_planar(robot, frame):
        return "planar-position" if robot.nv <= 2 else "planar"
    return "full" if robot.nv >= 6 else "position"


def resolve_task(robot: Robot, task: str | None, frame: str | None) -> str:
    """The task space to use: ``task`` checked against :data:`TASK_ROWS`, or
    :func:`default_task` when it is ``None``.

    Raises:
        InvalidInput: ``task`` is not a task space name.
    """
    if task is None:
        return default_task(robot, frame)
    return choice(task, "task space", tuple(TASK_ROWS))


def task_parts(task: str) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """The task's rows of the aligned Jacobian split into its linear (``< 3``) and angular
    (``≥ 3``) ones."""
    rows = TASK_ROWS[task]
    return tuple(r for r in rows if r < 3), tuple(r for r in rows if r >= 3)
