"""Static torques: what holds the robot, and a payload, still against gravity.

``g(q)`` by :func:`pinocchio.computeGeneralizedGravity` per sample (:func:`gravity_torques`), and
the load a payload adds (:func:`payload_torques`). :func:`gravity_bytes` and
:func:`check_gravity` size gravity torques at many configurations against the resource limits
before they are computed (:mod:`manip.dynamics.gravity_maps`,
:mod:`manip.dynamics.gravity_distributions`).
"""

from __future__ import annotations

import pinocchio as pin
from numpy.typing import ArrayLike

from manip.dynamics.evaluation import Gravity, per_sample
from manip.dynamics.parameters import Payload
from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.safety import require_count, require_memory
from manip.spatial import FloatArray

__all__ = ["check_gravity", "gravity_bytes", "gravity_torques", "payload_torques"]


def gravity_torques(
    robot: Robot, q: ArrayLike, *, payload: Payload | None = None, gravity: Gravity = True
) -> FloatArray:
    """The joint torques that hold the robot still against gravity, ``g(q)``.

    :func:`pinocchio.computeGeneralizedGravity` per sample (≈ 0.8 µs).

    Args:
        robot: The robot.
        q: Joint values or configurations, as in :func:`~manip.dynamics.inverse.inverse_dynamics`.
        payload: A payload at the tool.
        gravity: ``True`` (the model's), or a 3-vector [m/s²] (``False`` gives zeros).

    Returns:
        ``(nv,)`` or ``(N, nv)`` [N·m] / [N].
    """
    return per_sample(robot, pin.computeGeneralizedGravity, q, payload=payload, gravity=gravity)


def payload_torques(
    robot: Robot, q: ArrayLike, payload: Payload, *, gravity: Gravity = True
) -> FloatArray:
    """The static joint torques a payload adds at a configuration (gravity only).

    ``τ = −J_cᵀ m g``, ``J_c`` the linear Jacobian of the payload's centre of mass: computed as
    the gravity torques with the payload minus those without (exact to rounding).

    Args:
        robot: The robot.
        q: Joint values or configurations, as in :func:`~manip.dynamics.inverse.inverse_dynamics`.
        payload: The payload (its ``frame``, default the tool).
        gravity: As in :func:`gravity_torques`.

    Returns:
        ``(nv,)`` or ``(N, nv)`` [N·m] / [N].
    """
    if not isinstance(payload, Payload):
        raise InvalidInput(f"payload must be a Payload, got {type(payload).__name__}")
    loaded = gravity_torques(robot, q, payload=payload, gravity=gravity)
    return loaded - gravity_torques(robot, q, gravity=gravity)


def gravity_bytes(robot: Robot, samples: float) -> float:
    """Bytes of gravity torques at ``samples`` configurations: the joint values, the torques,
    their copy in the result or the absolute values, and the grids or percentiles' copy
    (measured: 16 + 24 nv per map point, 8 + 24 nv per distribution sample), plus the
    configurations when ``nq ≠ nv``."""
    per = 16 + 24 * robot.nv + (8 * robot.nq if robot.nq != robot.nv else 0)
    return float(samples) * per


def check_gravity(robot: Robot, samples: float, what: str) -> None:
    """Refuse gravity torques at ``samples`` configurations (one Pinocchio call each) over the
    sample or the memory limit."""
    require_count(samples, f"configurations ({what})")
    require_memory(gravity_bytes(robot, samples), what)
