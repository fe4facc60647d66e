"""Inverse dynamics: the joint torques of a motion, ``τ = M(q) q̈ + C(q, q̇) q̇ + g(q)``.

:func:`pinocchio.rnea` (the recursive Newton–Euler algorithm) per sample on the Robot's model.
The same algorithm as a CasADi expression, for torque limits inside a trajectory NLP, is
:meth:`manip.symbolic.SymbolicModel.rnea` (equal to Pinocchio's to 1e-10). Along a trajectory:
:func:`manip.dynamics.profiles.torque_profile`; the static case (``q̇ = q̈ = 0``):
:mod:`manip.dynamics.static`.
"""

from __future__ import annotations

import pinocchio as pin
from numpy.typing import ArrayLike

from manip.dynamics.evaluation import Gravity, per_sample
from manip.dynamics.parameters import Payload
from manip.model.robot import Robot
from manip.spatial import FloatArray

__all__ = ["inverse_dynamics"]


def inverse_dynamics(
    robot: Robot,
    q: ArrayLike,
    qd: ArrayLike,
    qdd: ArrayLike,
    *,
    payload: Payload | None = None,
    gravity: Gravity = True,
) -> FloatArray:
    """Joint torques that produce a motion: ``τ = M(q) q̈ + C(q, q̇) q̇ + g(q)`` (RNEA).

    :func:`pinocchio.rnea` per sample (C++, ≈ 1.4 µs: 10 000 samples of the PUMA 560 or the
    Panda take 15–20 ms with the Python loop).

    Args:
        robot: The robot.
        q: Joint values ``(nv,)`` or ``(N, nv)`` [rad] / [m], or configurations ``(N, nq)``
            when ``nq ≠ nv`` (continuous joints: ``(cos θ, sin θ)``).
        qd: Joint velocities ``(nv,)`` or ``(N, nv)`` [rad/s] / [m/s] (one row is repeated).
        qdd: Joint accelerations, likewise [rad/s²] / [m/s²].
        payload: A payload at the tool (see :class:`Payload`).
        gravity: ``True`` (the model's, ``(0, 0, −9.81)`` m/s² for a URDF), ``False`` (none:
            the torques of the motion alone) or a 3-vector [m/s²] in the base frame.

    Returns:
        τ, ``(nv,)`` for a single sample, else ``(N, nv)`` [N·m] / [N].

    Raises:
        InvalidInput: wrong shapes or non-finite values.
    """
    return per_sample(
        robot, pin.rnea, q, (qd, "qd"), (qdd, "qdd"), payload=payload, gravity=gravity
    )
