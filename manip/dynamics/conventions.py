"""How the dynamics functions read joint-space arguments: joint values or configurations, rows.

``q`` is given as joint values, one per DOF ([rad] / [m], what trajectories hold; a continuous
joint's angle becomes Pinocchio's ``(cos θ, sin θ)`` pair, see :func:`configurations`), or, when
``nq ≠ nv``, as configurations of length ``nq`` (the only form for a planar base, whose tangent
``(vx, vy, ω)`` is in its moving frame). ``qd``/``qdd``/``tau`` have ``nv`` values. A single
sample in gives a 1-D result, ``N`` samples an ``(N, nv)`` array. Effort limits are the model's
``effortLimit`` (``inf``, and a ratio of 0, where the robot has none: the D-H tables give them
only when published).

Shared by every module of :mod:`manip.dynamics`: the argument checks (:func:`real_numbers`,
:func:`finite_array`, :func:`configuration_rows`, :func:`repeated_rows`) and the per-DOF facts
of a robot (:func:`effort_limits`, :func:`value_limits`, :func:`dof_names`,
:func:`joint_of_dof`).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.safety import quote
from manip.spatial import FloatArray
from manip.validate import real_array

__all__ = [
    "configuration_rows",
    "configurations",
    "dof_names",
    "effort_limits",
    "finite_array",
    "joint_of_dof",
    "joint_without_values",
    "json_limits",
    "real_numbers",
    "repeated_rows",
    "value_limits",
]


# ---------------------------------------------------------------------- argument checks
def real_numbers(x: Any, what: str) -> FloatArray:
    """``x`` as a real float array (complex, text and ragged input refused)."""
    try:
        return real_array(x, what, finite=False)
    except InvalidInput:
        raise InvalidInput(f"{what}: expected real numbers, got {quote(x)}") from None


def finite_array(x: Any, what: str, shape: tuple[int, ...]) -> FloatArray:
    """``x`` as a finite float array of ``shape`` (a copy), or :class:`InvalidInput`."""
    arr = real_numbers(x, what)
    if arr.size != math.prod(shape):
        raise InvalidInput(f"{what}: expected shape {shape}, got {arr.shape}")
    arr = arr.reshape(shape)
    if not np.all(np.isfinite(arr)):
        raise InvalidInput(f"{what}: must be finite")
    return arr.copy()


def joint_without_values(robot: Robot) -> str | None:
    """The first joint whose coordinates are not one value per DOF nor a (cos, sin) pair."""
    for joint, name in zip(list(robot.model.joints)[1:], robot.joint_names):
        if joint.nq != joint.nv and not (joint.nq == 2 and joint.nv == 1):
            return f"{name} ({joint.shortname().removeprefix('JointModel')})"
    return None


def configurations(robot: Robot, values: ArrayLike) -> FloatArray:
    """Configurations from joint values, vectorised (:meth:`Robot.q_from_joint_values`).

    A continuous joint's angle θ becomes its ``(cos θ, sin θ)`` pair; other joints are copied.

    Args:
        robot: The robot.
        values: Joint values, ``(nv,)`` or ``(N, nv)`` [rad] / [m].

    Returns:
        ``(nq,)`` or ``(N, nq)``.

    Raises:
        InvalidInput: wrong width, non-finite values, or a joint (e.g. planar) whose
            configuration is not made of joint values.
    """
    V = real_numbers(values, "joint values")
    single = V.ndim == 1
    V = np.atleast_2d(V)
    if V.ndim != 2 or V.shape[1] != robot.nv:
        raise InvalidInput(
            f"joint values: expected {robot.nv} per sample ({', '.join(robot.joint_names)}), "
            f"got shape {np.shape(values)}"
        )
    if not np.all(np.isfinite(V)):
        raise InvalidInput("joint values must be finite")
    if robot.nq == robot.nv:
        return V[0].copy() if single else V.copy()
    bad = joint_without_values(robot)
    if bad is not None:
        raise InvalidInput(
            f"joint {bad} has no one-value-per-DOF coordinates: give configurations "
            f"({robot.nq} values) instead of joint values"
        )
    Q = np.empty((V.shape[0], robot.nq))
    for joint in list(robot.model.joints)[1:]:
        iq, iv = joint.idx_q, joint.idx_v
        if joint.nq == 2 and joint.nv == 1:
            Q[:, iq], Q[:, iq + 1] = np.cos(V[:, iv]), np.sin(V[:, iv])
        else:
            Q[:, iq : iq + joint.nq] = V[:, iv : iv + joint.nv]
    return Q[0] if single else Q


def configuration_rows(robot: Robot, q: ArrayLike, what: str = "q") -> tuple[FloatArray, bool]:
    """``(Q (N, nq), single)`` from joint values (nv per sample) or configurations (nq)."""
    arr = real_numbers(q, what)
    single = arr.ndim == 1
    arr = np.atleast_2d(arr)
    if arr.ndim != 2 or arr.shape[1] not in (robot.nv, robot.nq) or arr.shape[0] == 0:
        widths = f"{robot.nv}" if robot.nq == robot.nv else f"{robot.nv} or {robot.nq}"
        raise InvalidInput(
            f"{what}: expected {widths} values per sample "
            f"({', '.join(robot.joint_names)}), got shape {np.shape(q)}"
        )
    if not np.all(np.isfinite(arr)):
        raise InvalidInput(f"{what}: must be finite")
    if arr.shape[1] == robot.nv and robot.nq != robot.nv:
        arr = configurations(robot, arr)
    return arr, single


def repeated_rows(x: ArrayLike, n: int, width: int, what: str) -> FloatArray:
    """``x`` as ``(n, width)``: a single row is repeated."""
    arr = real_numbers(x, what)
    if arr.ndim == 1 and arr.size == width:
        arr = np.broadcast_to(arr, (n, width))
    if arr.shape != (n, width):
        raise InvalidInput(f"{what}: expected shape ({width},) or ({n}, {width}), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise InvalidInput(f"{what}: must be finite")
    return np.ascontiguousarray(arr)


# ---------------------------------------------------------------------- per-DOF facts
def effort_limits(robot: Robot) -> FloatArray:
    """Effort limits per DOF [N·m] / [N]; ``inf`` where the model has none (or a value ≤ 0)."""
    limits = np.array(robot.model.effortLimit, dtype=float).reshape(-1)[: robot.nv]
    return np.where(limits > 0.0, limits, np.inf)


def value_limits(robot: Robot) -> tuple[FloatArray, FloatArray]:
    """Lower and upper joint-value limits per DOF (continuous joints: ±π) [rad] / [m]."""
    lower, upper = np.empty(robot.nv), np.empty(robot.nv)
    lo_q, hi_q = robot.lower, robot.upper
    for joint in list(robot.model.joints)[1:]:
        iq, iv = joint.idx_q, joint.idx_v
        if joint.nq == 2 and joint.nv == 1:
            lower[iv], upper[iv] = -math.pi, math.pi
        elif joint.nq == joint.nv:
            lower[iv : iv + joint.nv] = lo_q[iq : iq + joint.nq]
            upper[iv : iv + joint.nv] = hi_q[iq : iq + joint.nq]
        else:
            raise InvalidInput(f"joint {joint_without_values(robot)} has no joint-value limits")
    return lower, upper


def json_limits(limits: FloatArray) -> list[float | None]:
    """Limits for JSON: ``inf`` (no limit) as ``None``."""
    return [float(x) if math.isfinite(x) else None for x in limits]


def dof_names(robot: Robot) -> tuple[str, ...]:
    """One name per DOF: the joint's, with ``[k]`` appended for a joint of several DOFs."""
    names = robot.joint_names
    if len(names) == robot.nv:
        return tuple(names)
    out = []
    for joint, name in zip(list(robot.model.joints)[1:], names):
        out += [name] if joint.nv == 1 else [f"{name}[{k}]" for k in range(joint.nv)]
    return tuple(out)


def joint_of_dof(robot: Robot, k: int) -> int:
    """Index (0-based, among the moving joints) of the joint that owns DOF ``k``."""
    for i, joint in enumerate(list(robot.model.joints)[1:]):
        if joint.idx_v <= k < joint.idx_v + joint.nv:
            return i
    raise InvalidInput(f"no joint owns DOF {k}")
