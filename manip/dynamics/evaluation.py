"""The model the dynamics are computed on, and one Pinocchio algorithm evaluated per sample.

Every number of :mod:`manip.dynamics` comes from Pinocchio's C++ algorithms on the Robot's
model, or on a copy of it carrying a payload and/or another gravity (:func:`dynamics_model`).
``gravity=True`` uses the model's (``(0, 0, −9.81)`` m/s² for a URDF), ``False`` none, a
3-vector that gravity in the base frame. :func:`per_sample` runs one algorithm
(:func:`pinocchio.rnea`, :func:`pinocchio.aba`, :func:`pinocchio.computeGeneralizedGravity`)
over arrays of samples, the loop that inverse dynamics, forward dynamics and gravity torques
share.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.dynamics.conventions import configuration_rows, finite_array, repeated_rows
from manip.dynamics.parameters import Payload, add_payload
from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.spatial import FloatArray

__all__ = ["Gravity", "dynamics_model", "gravity_vector", "per_sample"]

#: A gravity option: ``True`` (the model's), ``False`` (none) or a 3-vector [m/s²].
Gravity = bool | ArrayLike


def gravity_vector(gravity: Gravity) -> FloatArray | None:
    """``None`` for the model's own gravity, else the 3-vector to use [m/s²]."""
    if gravity is True:
        return None
    if gravity is False:
        return np.zeros(3)
    return finite_array(gravity, "gravity [m/s²]", (3,))


def dynamics_model(robot: Robot, payload: Payload | None, gravity: Gravity) -> pin.Model:
    """The model the numbers are computed on: the robot's, or a copy with a payload added and/or
    another gravity.

    Raises:
        InvalidInput: ``payload`` is not a :class:`Payload`, or a bad gravity vector.
        FrameNotFound: the payload's frame is not one of the robot's.
    """
    model = robot.model
    if payload is not None:
        if not isinstance(payload, Payload):
            raise InvalidInput(f"payload must be a Payload, got {type(payload).__name__}")
        model = add_payload(model, robot.frame_id(payload.frame), payload)
    g = gravity_vector(gravity)
    if g is not None:
        if model is robot.model:
            model = pin.Model(model)
        model.gravity = pin.Motion(g, np.zeros(3))
    return model


def per_sample(
    robot: Robot,
    algorithm: Callable[..., Any],
    q: ArrayLike,
    *rows: tuple[ArrayLike, str],
    payload: Payload | None,
    gravity: Gravity,
) -> FloatArray:
    """``algorithm(model, data, q_k, *row_k)`` for every sample ``k`` (a Python loop over C++).

    Args:
        robot: The robot.
        algorithm: A Pinocchio algorithm returning ``nv`` values, e.g. :func:`pinocchio.rnea`.
        q: Joint values ``(nv,)`` or ``(N, nv)`` [rad] / [m], or configurations ``(N, nq)``
            (see :func:`manip.dynamics.conventions.configuration_rows`).
        *rows: None, or two ``(values, name)``: the further arguments (``q̇`` and ``q̈`` or
            ``τ``), ``nv`` per sample (one row is repeated), checked in order after ``q``.
        payload: A payload at the tool, or ``None``.
        gravity: As in :func:`dynamics_model`.

    Returns:
        ``(nv,)`` for a single sample, else ``(N, nv)``.
    """
    if len(rows) not in (0, 2):
        raise ValueError(f"per_sample takes no rows or two, got {len(rows)}")
    Q, single = configuration_rows(robot, q)
    n = Q.shape[0]
    further = [repeated_rows(x, n, robot.nv, name) for x, name in rows]
    model = dynamics_model(robot, payload, gravity)
    data = model.createData()
    out = np.empty((n, robot.nv))
    if not further:  # two loops, not one with *args: the unpacking costs ≈ 0.4 µs a sample
        for k in range(n):
            out[k] = algorithm(model, data, Q[k])
    else:
        V, W = further
        for k in range(n):
            out[k] = algorithm(model, data, Q[k], V[k], W[k])
    return out[0] if single else out
