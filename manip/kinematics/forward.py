"""Forward kinematics on the Robot model (REFERENCE chapter 3).

All poses are 4×4 homogeneous transforms of a frame in the model's world frame (the robot's base
{B}), computed by Pinocchio (single configurations) or by :mod:`manip.kinematics.batch` (many at
once,
without a Python loop per sample).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.safety.budget import require_memory
from manip.spatial import FloatArray


def fk(robot: Robot, q: ArrayLike, frame: str | None = None, *, limits: str = "warn") -> FloatArray:
    """Pose of a frame at configuration ``q``: ``^B_F T``.

    Args:
        robot: The robot.
        q: Configuration (length ``robot.nq``) [rad] / [m].
        frame: Frame name; the tool frame by default.
        limits: ``"warn"`` (default: a :class:`~manip.model.robot.JointLimitWarning` when q is
        outside
            the limits; the pose is still computed), ``"raise"`` or ``"ignore"``.

    Returns:
        The 4×4 pose of the frame in the base frame.

    Raises:
        InvalidInput: wrong length, NaN or inf in ``q``.
        FrameNotFound: unknown frame (the valid names are listed).
    """
    fid = robot.frame_id(frame)
    q = robot.check_q(q, limits=limits)
    data = robot.data
    pin.forwardKinematics(robot.model, data, q)
    return pin.updateFramePlacement(robot.model, data, fid).homogeneous.copy()


def frame_poses(
    robot: Robot, q: ArrayLike, frames: list[str] | None = None, *, limits: str = "warn"
) -> dict[str, FloatArray]:
    """Poses of several frames at one configuration.

    Args:
        robot: The robot.
        q: Configuration (length ``robot.nq``).
        frames: Frame names; by default every body (link) frame of the model, base to tool.
        limits: As in :func:`fk`.

    Returns:
        ``{frame name: 4×4 pose in the base frame}``, in model order.
    """
    q = robot.check_q(q, limits=limits)
    if frames is None:
        ids = [i for i, f in enumerate(robot.model.frames) if f.type == pin.FrameType.BODY]
    else:
        ids = [robot.frame_id(name) for name in frames]
    data = robot.data
    pin.framesForwardKinematics(robot.model, data, q)
    return {robot.model.frames[i].name: data.oMf[i].homogeneous.copy() for i in ids}


def link_poses(robot: Robot, q: ArrayLike, *, limits: str = "warn") -> dict[str, FloatArray]:
    """Poses of every link (body) frame, base to tool (see :func:`frame_poses`)."""
    return frame_poses(robot, q, None, limits=limits)


def dh_frame_poses(robot: Robot, q: ArrayLike, *, limits: str = "warn") -> list[FloatArray]:
    """Poses of the D-H frames {0} … {N} of a robot generated from a D-H table.

    Raises:
        InvalidInput: the robot has no D-H table.
    """
    if robot.dh is None:
        raise InvalidInput(f"{robot.name} was not built from a D-H table: it has no D-H frames")
    names = [f"dh_frame{i}" for i in range(robot.dh.dof + 1)]
    return list(frame_poses(robot, q, names, limits=limits).values())


def fk_batch(
    robot: Robot, Q: ArrayLike, frame: str | None = None, *, backend: str = "auto"
) -> FloatArray:
    """Poses of one frame at N configurations, without a Python loop per sample.

    Args:
        robot: The robot.
        Q: Configurations, shape ``(N, nq)`` (a single ``(nq,)`` row is accepted).
        frame: Frame name; the tool frame by default.
        backend: ``"auto"`` (compiled code when a C compiler is available, else vectorised numpy),
            ``"compiled"``, ``"numpy"``; see :mod:`manip.kinematics.batch`.

    Returns:
        Array of shape ``(N, 4, 4)``.

    Raises:
        InvalidInput: wrong shape or non-finite values. Joint limits are not checked here.
    """
    from manip.kinematics.batch import fk_batch as _fk_batch

    fid = robot.frame_id(frame)
    Q = check_batch(robot, Q)
    return _fk_batch(robot.model, fid, Q, cache=robot.cache, backend=backend)


def check_batch(robot: Robot, Q: ArrayLike) -> FloatArray:
    """Validate N configurations: shape ``(N, nq)`` (one row ``(nq,)`` accepted), all finite.

    Raises:
        InvalidInput: wrong shape, non-numeric or non-finite values.
        ResourceLimitExceeded: the outputs would exceed the memory limit.
    """
    try:
        if np.iscomplexobj(Q):
            raise InvalidInput("Q: expected real numbers, got complex values")
        Q = np.asarray(Q, dtype=float)
    except InvalidInput:
        raise
    except (TypeError, ValueError):
        raise InvalidInput("Q: expected an (N, nq) array of numbers") from None
    if Q.ndim == 1:
        Q = Q[None, :]
    if Q.ndim != 2 or Q.shape[1] != robot.nq:
        raise InvalidInput(f"Q must have shape (N, {robot.nq}), got {Q.shape}")
    # Poses and Jacobians out, plus a contiguous copy of Q and the finiteness mask.
    per_row = 8.0 * (16 + 6 * robot.nv + 2 * robot.nq)
    require_memory(Q.shape[0] * per_row, f"batch kinematics of {Q.shape[0]:,} configurations")
    if not np.all(np.isfinite(Q)):
        raise InvalidInput("Q must be finite (NaN or inf found)")
    return Q
