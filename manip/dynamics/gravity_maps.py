"""Gravity maps: every joint's gravity torque over a grid of two joints, and their result.

:func:`gravity_map` evaluates ``g(q)`` (:func:`manip.dynamics.static.gravity_torques`) over a
grid of two DOFs, the others held fixed, and returns a :class:`GravityMap`: signed torques per
DOF, peaks and ratios to the effort limits, JSON. Drawing one is the rendering layer's:
:func:`manip.render.figures.gravity_map_figure`.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from manip.dynamics.conventions import (
    dof_names,
    effort_limits,
    finite_array,
    joint_of_dof,
    json_limits,
    real_numbers,
    value_limits,
)
from manip.dynamics.evaluation import Gravity
from manip.dynamics.parameters import Payload
from manip.dynamics.static import check_gravity, gravity_torques
from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.safety import quote
from manip.safety.output import write_text
from manip.spatial import FloatArray
from manip.validate import grid_shape, integer, pair, require_json

__all__ = ["GravityMap", "gravity_map"]


@dataclass(eq=False)
class GravityMap:
    """Gravity torques over a grid of two joints, the others held fixed.

    Attributes:
        robot: Robot name.
        joints: The two DOF indices on the axes (0-based).
        joint_names: Their names.
        q_fixed: Joint values the other joints are held at, ``(nv,)`` [rad] / [m].
        x: Grid values of the first joint, ``(nx,)``.
        y: Grid values of the second joint, ``(ny,)``.
        torque: Signed gravity torque per DOF, ``(nv, ny, nx)`` (row k is ``y[k]``) [N·m] / [N].
        effort_limit: Effort limit per DOF [N·m] / [N] (``inf``: none).
        payload: The payload carried, or ``None``.
        dof_names: Names of all the DOFs (the first axis of ``torque``).
    """

    robot: str
    joints: tuple[int, int]
    joint_names: tuple[str, str]
    q_fixed: FloatArray
    x: FloatArray
    y: FloatArray
    torque: FloatArray
    effort_limit: FloatArray
    payload: Payload | None = None
    dof_names: tuple[str, ...] = ()

    @property
    def magnitude(self) -> FloatArray:
        """``|τ_g|`` per DOF, ``(nv, ny, nx)``."""
        return np.abs(self.torque)

    @property
    def values(self) -> dict[str, FloatArray]:
        """``|τ_g|`` maps ``(ny, nx)`` by joint name (the layout of a singularity map)."""
        return {name: np.abs(self.torque[k]) for k, name in enumerate(self.dof_names)}

    @property
    def peak(self) -> FloatArray:
        """Largest ``|τ_g|`` per DOF over the map [N·m] / [N]."""
        return self.magnitude.reshape(self.torque.shape[0], -1).max(axis=1)

    @property
    def ratio(self) -> FloatArray:
        """Peak over effort limit per DOF (0 without a limit)."""
        return self.peak / self.effort_limit

    def to_dict(self, include_values: bool = True) -> dict[str, Any]:
        """JSON-ready dict (arrays as nested lists, ``inf`` limits as ``None``).

        Raises:
            ResourceLimitExceeded: with ``include_values``, when the torque lists (≈ 152 bytes
                per number on their way to JSON) exceed the memory limit.
        """
        if include_values:
            require_json(self.torque.size, f"a {self.x.size}×{self.y.size} gravity map")
        out: dict[str, Any] = {
            "robot": self.robot,
            "joints": list(self.joints),
            "joint_names": list(self.joint_names),
            "dof_names": list(self.dof_names),
            "q_fixed": self.q_fixed.tolist(),
            "x": self.x.tolist(),
            "y": self.y.tolist(),
            "effort_limit": json_limits(self.effort_limit),
            "peak": self.peak.tolist(),
            "ratio": self.ratio.tolist(),
            "payload": None if self.payload is None else self.payload.to_dict(),
        }
        if include_values:
            out["torque"] = self.torque.tolist()
        return out

    def save_json(self, path: str | Path, *, force: bool = False) -> Path:
        """Write :meth:`to_dict` as JSON, atomically (:func:`manip.safety.output.write_text`).

        Args:
            path: The file to write.
            force: Replace an existing file (otherwise :class:`~manip.errors.OutputExists`).

        Returns:
            The path written.

        Raises:
            OutputExists: ``path`` exists and ``force`` is not set.
            OutputError: the file could not be written.
            ResourceLimitExceeded: as :meth:`to_dict`.
        """
        text = json.dumps(self.to_dict(), allow_nan=False) + "\n"
        return write_text(path, text, force=force)


def _axis_range(
    robot: Robot, k: int, span: tuple[float, float] | None, limits: tuple[FloatArray, FloatArray]
) -> tuple[float, float]:
    if span is not None:
        values = real_numbers(span, f"range of joint {k + 1}").reshape(-1)
        if values.size != 2:
            raise InvalidInput(f"range of joint {k + 1} must be (lower, upper), got {quote(span)}")
        lo, hi = float(values[0]), float(values[1])
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            raise InvalidInput(f"range of joint {k + 1} must be finite with lower < upper")
        return lo, hi
    lo, hi = float(limits[0][k]), float(limits[1][k])
    if robot.joint_types()[joint_of_dof(robot, k)] in ("revolute", "continuous"):
        lo, hi = max(lo, -math.pi), min(hi, math.pi)
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise InvalidInput(f"joint {k + 1} has no finite limits: give a range")
    return lo, hi


def _dof_pair(robot: Robot, joint_x: Any, joint_y: Any) -> tuple[int, int]:
    """Two different DOF indices (0-based), or :class:`InvalidInput`."""
    try:
        i, j = (integer(v, "DOF index", minimum=0) for v in (joint_x, joint_y))
    except InvalidInput:
        raise InvalidInput(
            f"joints must be DOF indices, got {quote(joint_x)}, {quote(joint_y)}"
        ) from None
    if i == j or not (i < robot.nv and j < robot.nv):
        raise InvalidInput(
            f"joint_x and joint_y must be two different DOF indices in 0…{robot.nv - 1}, "
            f"got {quote(joint_x)}, {quote(joint_y)}"
        )
    return i, j


def _default_values(robot: Robot, limits: tuple[FloatArray, FloatArray]) -> FloatArray:
    return np.clip(np.zeros(robot.nv), limits[0], limits[1])


def gravity_map(
    robot: Robot,
    joint_x: int,
    joint_y: int,
    *,
    resolution: int | tuple[int, int] = 100,
    q: ArrayLike | None = None,
    ranges: tuple[tuple[float, float] | None, tuple[float, float] | None] = (None, None),
    payload: Payload | None = None,
    gravity: Gravity = True,
) -> GravityMap:
    """Gravity torques of every DOF over a grid of two joints (others held at ``q``).

    One :func:`pinocchio.computeGeneralizedGravity` per grid point (≈ 1 µs: a 200 × 200 map
    of the PUMA 560 takes ≈ 50 ms).

    Args:
        robot: The robot.
        joint_x: DOF on the x axis (0-based: 1 is θ2).
        joint_y: DOF on the y axis, another one.
        resolution: Grid points per axis (one number or ``(nx, ny)``), ≥ 2.
        q: Joint values of the other joints ``(nv,)`` (default zeros clipped into the limits).
        ranges: ``(lower, upper)`` per axis [rad] / [m]; default the joint limits, revolute ones
            clipped to [−π, π].
        payload: A payload at the tool.
        gravity: ``True`` (the model's) or a 3-vector [m/s²].

    Returns:
        The :class:`GravityMap`.

    Raises:
        InvalidInput: bad joints, resolution, ranges or ``q``.
        ResourceLimitExceeded: more grid points than the sample limit, or their arrays
            (:func:`~manip.dynamics.static.gravity_bytes`) over the memory limit.
    """
    limits = value_limits(robot)
    i, j = _dof_pair(robot, joint_x, joint_y)
    nx, ny = grid_shape(resolution, "resolution", minimum=2)
    check_gravity(robot, float(nx) * ny, f"a {nx:,}×{ny:,} gravity map")
    q_fixed = (
        _default_values(robot, limits)
        if q is None
        else finite_array(q, f"q (the {robot.nv} joint values held fixed)", (robot.nv,))
    )
    rx, ry = (None, None) if ranges is None else pair(ranges, "ranges (x range, y range)")
    (x0, x1), (y0, y1) = _axis_range(robot, i, rx, limits), _axis_range(robot, j, ry, limits)
    x, y = np.linspace(x0, x1, nx), np.linspace(y0, y1, ny)
    X, Y = np.meshgrid(x, y)
    values = np.repeat(q_fixed[None, :], nx * ny, axis=0)
    values[:, i], values[:, j] = X.ravel(), Y.ravel()
    tau = gravity_torques(robot, values, payload=payload, gravity=gravity)
    names = dof_names(robot)
    return GravityMap(
        robot=robot.name,
        joints=(i, j),
        joint_names=(names[i], names[j]),
        q_fixed=q_fixed,
        x=x,
        y=y,
        torque=tau.T.reshape(robot.nv, ny, nx).copy(),
        effort_limit=effort_limits(robot),
        payload=payload,
        dof_names=names,
    )
