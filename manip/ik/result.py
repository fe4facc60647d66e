"""The result type every IK solver returns, targets, and their verification by Pinocchio FK."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.spatial import FloatArray, check_transform, pose_distance
from manip.validate import real_array

#: Default tolerances of a solved target: position [m], orientation [rad].
TOL_POSITION = 1e-6
TOL_ORIENTATION = 1e-6


@dataclass
class IKResult:
    """What an IK solver found for one target.

    Attributes:
        q: The configuration (length ``nq``): the solution when ``success``, otherwise the
            closest configuration found (smallest residual).
        success: Whether ``q`` meets both tolerances and the joint limits, measured at the
            returned ``q`` by Pinocchio's FK or, for the fast solver on the compiled kernel,
            by the kernel's traced FK (straight-line pose code verified against Pinocchio when
            the kernel is loaded); the tests re-check every such success with Pinocchio.
        position_error: ``‖p(q) − p_target‖`` [m].
        orientation_error: Angle of ``R_targetᵀ R(q)`` [rad] (``0`` is reported, not used,
            for position-only targets).
        iterations: Solver iterations (summed over restarts).
        restarts: Starts tried after the first.
        time: Wall-clock time [s] (in :meth:`to_dict` only when asked for: it differs between
            identical runs).
        solver: ``"fast"``, ``"casadi"`` or ``"analytic"``.
        reason: One line: ``"converged"`` or why not (unreachable, time budget, …).
        frame: The frame that was placed.
        solutions: For :func:`manip.ik.solve_all`: the distinct solutions, nearest to the
            reference first (each length ``nq``); empty otherwise.
    """

    q: FloatArray
    success: bool
    position_error: float
    orientation_error: float
    iterations: int
    restarts: int
    time: float
    solver: str
    reason: str
    frame: str
    solutions: list[FloatArray] = field(default_factory=list)

    def to_dict(self, timings: bool = False) -> dict[str, Any]:
        """JSON-ready dict (the ``manip ik --json`` shape, plus the iteration counts).

        Args:
            timings: Add ``"timings": {"time_s": …}`` (the wall-clock time). Off, the same
                inputs give the same dict.
        """

        def f(x: float) -> float | None:
            return float(x) if math.isfinite(x) else None

        out = {
            "frame": self.frame,
            "success": bool(self.success),
            "q": [float(v) for v in self.q],
            "position_error": f(self.position_error),
            "orientation_error": f(self.orientation_error),
            "solver": self.solver,
            "iterations": int(self.iterations),
            "restarts": int(self.restarts),
            "reason": self.reason,
            "solutions": [[float(v) for v in s] for s in self.solutions],
        }
        if timings:
            out["timings"] = {"time_s": float(self.time)}
        return out


def check_target(T: ArrayLike, name: str = "T") -> FloatArray:
    """Validate a target pose: a finite 4×4 rigid transform (:func:`manip.spatial.check_transform`,
    tolerance :data:`manip.spatial.ROTATION_TOL`); the one target check of the IK solvers.

    Raises:
        InvalidInput: naming what is wrong (shape, a NaN, the last row, the rotation block).
    """
    try:
        return check_transform(real_array(T, name, finite=False), name=name)
    except InvalidInput as exc:
        raise InvalidInput(f"target pose: {exc}") from None


def pose_errors(robot: Robot, q: FloatArray, T: FloatArray, frame_id: int) -> tuple[float, float]:
    """``(position error [m], orientation error [rad])`` of q for target T: Pinocchio's FK
    measured by :func:`manip.spatial.pose_distance`."""
    data = robot.data
    pin.forwardKinematics(robot.model, data, q)
    M = pin.updateFramePlacement(robot.model, data, frame_id)
    return pose_distance(M.homogeneous, T)


def angular_distance(robot: Robot, a: FloatArray, b: FloatArray) -> float:
    """Distance between configurations with revolute angles compared modulo 2π [rad]/[m]."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    for joint, kind in zip(list(robot.model.joints)[1:], robot.joint_types()):
        if kind == "revolute" and joint.nq == 1:
            i = joint.idx_q
            d[i] = (d[i] + math.pi) % (2 * math.pi) - math.pi
    return float(np.linalg.norm(d))
