"""IK along a Cartesian path: knots solved with branch continuity, and the joint path.

:class:`PathContext` holds what the steps share (robot, path, frame, the task rows, the IK
options) and gives the derivatives at a knot: ``q'(s) = J⁺ x'(s)`` and
``q''(s) = J⁺ (x''(s) − J̇ q')`` (Pinocchio's ``getFrameJacobianTimeVariation`` with velocity
``q'``; one-sided at a path breakpoint, where ``x''`` jumps), the task Jacobian's smallest singular
value and manipulability, the joint path (quintic Hermite segments in ``s`` through ``q, q', q''``)
and the distance of configurations from the path. :func:`solve_knots` runs the warm-started path
IK (:func:`manip.ik.solve_path`) and rescues a knot that fails right after a good one only with a
solution on the same branch (within :data:`RESCUE_STEP`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin

from manip.model.robot import Robot
from manip.spatial import FloatArray
from manip.trajectory.base import PiecewisePolynomial
from manip.trajectory.hermite import quintic_hermite
from manip.trajectory.orientation import rotation_angles
from manip.trajectory.paths import CartesianPath

__all__ = ["RESCUE_STEP", "Knot", "PathContext", "first_failure", "solve_knots"]

#: A knot solved by restarts counts as on the previous knot's branch within this [rad] / [m].
RESCUE_STEP = 0.5


@dataclass
class Knot:
    """One knot of the path: its parameter ``s`` [m] / [rad], commanded pose ``T`` (4×4), IK
    result and whether it was accepted; once solved, ``q'``, the one-sided ``q''`` and the
    task Jacobian's measures (``level``: refinement level of the segment that starts here)."""

    s: float
    T: FloatArray
    result: Any  # IKResult
    ok: bool
    level: int = 0  # refinement level of the segment that starts here
    qd: FloatArray | None = None
    qdd_left: FloatArray | None = None
    qdd_right: FloatArray | None = None
    sigma_min: float = math.nan
    manipulability: float = math.nan


class PathContext:
    """What the steps of :func:`~manip.trajectory.cartesian.motion.cartesian_trajectory` share.

    Args:
        robot: The robot (one coordinate per joint).
        path: The Cartesian path.
        frame: The frame that follows it.
        position_only: Place only the frame origin (task rows: position only).
        tolerance: Distance [m] and angle [rad] within which a knot counts as on the path.
        ik_tolerance: IK tolerances of the knots [m], [rad].
        seed: Seed of the IK restarts.
    """

    def __init__(
        self,
        robot: Robot,
        path: CartesianPath,
        frame: str,
        position_only: bool,
        tolerance: float,
        ik_tolerance: float,
        seed: int,
    ) -> None:
        from manip.singularity import is_planar

        self.robot = robot
        self.path = path
        self.frame = frame
        self.fid = robot.frame_id(frame)
        self.position_only = position_only
        self.tolerance = tolerance
        self.seed = seed
        self.ik_options: dict[str, Any] = {
            "tol_position": ik_tolerance,
            "tol_orientation": ik_tolerance,
            "position_only": position_only,
            "seed": seed,
        }
        planar = is_planar(robot, frame)
        if position_only:
            self.rows = [0, 1] if planar else [0, 1, 2]
        else:
            self.rows = [0, 1, 5] if planar else [0, 1, 2, 3, 4, 5]
        self.breaks = path.breakpoints()
        self.ik_time = 0.0

    def accepted(self, res: Any) -> bool:
        """Whether an IK result is on the path (within ``tolerance``) inside the joint limits."""
        ok = res.position_error <= self.tolerance and (
            self.position_only or res.orientation_error <= self.tolerance
        )
        return bool(ok and self.robot.limit_violation(res.q) == "")

    def solve(self, T: FloatArray, q0: FloatArray | None, **options: Any) -> Any:
        """IK of pose ``T`` from ``q0`` with the knots' options (``options`` override them);
        its time is added to ``ik_time``; ``q0`` ``None`` for IK's own starts."""
        from manip import ik

        res = ik.solve(self.robot, T, frame=self.frame, q0=q0, **{**self.ik_options, **options})
        self.ik_time += res.time
        return res

    def derivatives(self, knots: list[Knot]) -> None:
        """q', one-sided q'' and the task Jacobian's measures at solved knots."""
        if not knots:
            return
        model, data, nv = self.robot.model, self.robot.data, self.robot.nv
        s = np.array([k.s for k in knots])
        xd = self.path.velocity(s)[:, self.rows]
        right = self.path.acceleration(s, side="right")[:, self.rows]
        at_break = np.isin(s, self.breaks[1:-1])
        left = right.copy()
        if np.any(at_break):
            left[at_break] = self.path.acceleration(s[at_break], side="left")[:, self.rows]
        for i, knot in enumerate(knots):
            q = knot.result.q
            J = pin.computeFrameJacobian(model, data, q, self.fid, pin.LOCAL_WORLD_ALIGNED)
            J = np.asarray(J).reshape(6, nv)[self.rows]
            U, sv, Vt = np.linalg.svd(J, full_matrices=False)
            keep = sv > sv[0] * 1e-15 * max(J.shape) if sv.size and sv[0] > 0 else sv > 0
            inv = np.where(keep, 1.0 / np.where(keep, sv, 1.0), 0.0)
            pinv = (Vt.T * inv) @ U.T
            qd = pinv @ xd[i]
            pin.computeJointJacobiansTimeVariation(model, data, q, qd)
            pin.updateFramePlacements(model, data)
            Jdot = pin.getFrameJacobianTimeVariation(model, data, self.fid, pin.LOCAL_WORLD_ALIGNED)
            bias = (np.asarray(Jdot).reshape(6, nv) @ qd)[self.rows]
            knot.qd = qd
            knot.qdd_right = pinv @ (right[i] - bias)
            knot.qdd_left = pinv @ (left[i] - bias) if at_break[i] else knot.qdd_right
            m, n = J.shape
            knot.sigma_min = float(sv[-1]) if m <= n else 0.0
            knot.manipulability = float(np.prod(sv)) if m <= n else 0.0

    def joint_path(self, knots: list[Knot]) -> PiecewisePolynomial:
        """The joint path ``q(s)`` through solved knots: quintic Hermite segments in ``s``,
        segment ``k`` with knot ``k``'s right-hand and knot ``k + 1``'s left-hand ``q''``."""
        s = np.array([k.s for k in knots])
        q = np.array([k.result.q for k in knots])
        qd = np.array([k.qd for k in knots])
        a0 = np.array([k.qdd_right for k in knots[:-1]])
        a1 = np.array([k.qdd_left for k in knots[1:]])
        h = np.diff(s)[:, None]
        c = quintic_hermite(h, q[:-1], q[1:], qd[:-1], qd[1:], a0, a1)
        return PiecewisePolynomial(s - s[0], c, "cartesian")

    def errors(self, s: FloatArray, Q: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """(distance from the path, position error, orientation error) of FK(Q) vs pose(s)."""
        from manip.kinematics import fk_batch

        T = fk_batch(self.robot, Q, self.frame)
        target = self.path.pose(s)
        position = np.linalg.norm(T[:, :3, 3] - target[:, :3, 3], axis=1)
        distance = self.path.distance(T[:, :3, 3])
        if self.position_only:
            orientation = np.full(s.size, math.nan)
        else:
            orientation = rotation_angles(target[:, :3, :3], T[:, :3, :3])
        return distance, position, orientation


def first_failure(knots: list[Knot]) -> int:
    """Index of the first knot that was not accepted (``len(knots)`` when all were)."""
    return next((k for k, kn in enumerate(knots) if not kn.ok), len(knots))


def solve_knots(
    ctx: PathContext, s: FloatArray, poses: FloatArray, q_start: FloatArray
) -> list[Knot]:
    """Path IK at the knots (:func:`manip.ik.solve_path`). A knot that fails right after a good
    one gets a second chance from it with more iterations, then with restarts whose solution
    must lie within :data:`RESCUE_STEP` of the good one (near a singularity or a joint limit the
    warm-started solver can stall on the way to a solution of the same branch); when that
    succeeds the rest of the path is solved again from it."""
    from manip import ik

    def path_ik(first: int, q: FloatArray) -> list[Knot]:
        results = ik.solve_path(
            ctx.robot, poses[first:], frame=ctx.frame, q0=q, max_step=math.inf, **ctx.ik_options
        )
        ctx.ik_time += sum(r.time for r in results)
        return [
            Knot(float(s[first + k]), poses[first + k], r, ctx.accepted(r))
            for k, r in enumerate(results)
        ]

    knots = path_ik(0, q_start)
    while True:
        ff = first_failure(knots)
        if ff in (0, len(knots)):
            return knots
        q_prev = knots[ff - 1].result.q
        retry = ctx.solve(knots[ff].T, q_prev, max_restarts=0, max_iter=200)
        if not ctx.accepted(retry):
            # restarts, keeping only a solution next to the previous knot's (the same branch)
            retry = ctx.solve(knots[ff].T, q_prev, max_restarts=64, max_iter=50)
            if not ctx.accepted(retry) or np.linalg.norm(retry.q - q_prev) > RESCUE_STEP:
                return knots
        knots[ff] = Knot(knots[ff].s, knots[ff].T, retry, True)
        if ff + 1 < len(knots):
            knots[ff + 1 :] = path_ik(ff + 1, retry.q)
