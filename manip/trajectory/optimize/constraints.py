"""The constraints of the spline NLP: waypoints, kinematic limits on the hull, waypoint spacing
and torques through the symbolic mirror, with their bounds.

* waypoints: ``C(u_k) = w_k`` is linear in the control points (equality constraints); the
  first and last waypoints and the rest conditions (``q̇ = q̈ = 0`` at both ends) fix the first
  three and the last three control points, which are therefore not variables;
* limits: ``q̇ = C'(u) / T``, ``q̈ = C''(u) / T²``, ``q⃛ = C'''(u) / T³``. By the convex-hull
  property, bounding the control points of the position, velocity, acceleration and jerk
  splines bounds the whole curve: these are *sufficient* conditions (exact at the ends, a
  little conservative inside), so a solution meets its kinematic limits everywhere, not just at
  samples;
* torques: ``τ = rnea(q, q̇, q̈)`` through the CasADi mirror (:meth:`SymbolicModel.rnea`) at
  ``collocation`` Gauss points per piece; torques are necessary conditions there only (the
  solve checks them at dense samples and tightens the bounds, see :mod:`.solve`).

Every bound keeps the relative :data:`~.problem.MARGIN` from its limit.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import casadi as ca
import numpy as np

from manip.spatial import FloatArray
from manip.trajectory.limits import Limits
from manip.trajectory.optimize.bspline import gauss, values
from manip.trajectory.optimize.problem import MARGIN

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = [
    "LIMIT_KINDS",
    "CollocatedTorques",
    "ConstraintLayout",
    "ConstraintStack",
    "collocated_torques",
    "nonzero_rows",
    "torque_map",
]

#: The kinematic limits bounded on the hull, in the order of the constraint blocks.
LIMIT_KINDS = ("velocity", "acceleration", "jerk")


def nonzero_rows(name: str, n: int) -> np.ndarray:
    """Rows of the derivative control points that can be nonzero: the rest conditions
    (``c_0 = c_1 = c_2``, ``c_{n−3} = c_{n−2} = c_{n−1}``) make velocity rows 0, 1, n − 3,
    n − 2 and acceleration rows 0, n − 3 identically zero (no jerk row)."""
    if name == "velocity":
        return np.arange(2, n - 3)
    if name == "acceleration":
        return np.arange(1, n - 3)
    return np.arange(0, n - 3)


@dataclass
class ConstraintLayout:
    """Where each block sits in the NLP's constraint vector ``g``, and its bounds.

    Attributes:
        slices: The block of each name (``"waypoints"``, ``"velocity"``, ``"acceleration"``,
            ``"jerk"``, ``"spacing"``, ``"torque"``), rows in (row, joint) order.
        rows: Derivative control-point rows of each kinematic limit block.
        torque_points: Collocation points of the ``"torque"`` block.
    """

    slices: dict[str, slice] = field(default_factory=dict)
    rows: dict[str, int] = field(default_factory=dict)
    torque_points: int = 0

    def bounds(
        self, W: FloatArray, limits: Limits, tau_bounds: FloatArray
    ) -> tuple[FloatArray, FloatArray]:
        """``(lbg, ubg)`` for the waypoints ``W`` (M, dof), the limits and the torque bounds
        ``tau_bounds`` [N·m] / [N] of this solve."""
        M = W.shape[0]
        lb, ub = [W[1:-1].reshape(-1)], [W[1:-1].reshape(-1)]
        for name, lim in zip(LIMIT_KINDS, (limits.velocity, limits.acceleration, limits.jerk)):
            if name in self.rows:
                bound = np.tile(
                    np.where(np.isfinite(lim), lim * (1 - MARGIN), np.inf), self.rows[name]
                )
                lb.append(-bound)
                ub.append(bound)
        if "spacing" in self.slices:
            gap = 0.1 / (M - 1)
            lb.append(np.full(M - 1, gap))
            ub.append(np.ones(M - 1))
        if "torque" in self.slices:
            bound = np.tile(
                np.where(np.isfinite(tau_bounds), tau_bounds * (1 - MARGIN), np.inf),
                self.torque_points,
            )
            lb.append(-bound)
            ub.append(bound)
        return np.concatenate(lb), np.concatenate(ub)


class ConstraintStack:
    """The constraint vector ``g`` built block by block, and its :class:`ConstraintLayout`."""

    def __init__(self) -> None:
        self.layout = ConstraintLayout()
        self._parts: list[ca.SX] = []
        self._offset = 0

    def add(self, name: str, expr: ca.SX) -> None:
        """Append the matrix ``expr`` (row-major: (row, joint)) as the block ``name``."""
        flat = ca.vec(expr.T)
        self._parts.append(flat)
        self.layout.slices[name] = slice(self._offset, self._offset + flat.numel())
        self._offset += flat.numel()

    def add_limits(
        self, derivatives: tuple[ca.SX, ca.SX, ca.SX], T: ca.SX, n: int, kinds: tuple[bool, ...]
    ) -> None:
        """The hull blocks ``P_k / T^k`` of the velocity, acceleration and jerk control points
        ``derivatives`` (in u) whose limit is finite somewhere (``kinds``)."""
        for power, (name, P, on) in enumerate(zip(LIMIT_KINDS, derivatives, kinds), start=1):
            if on:
                rows = nonzero_rows(name, n)
                self.layout.rows[name] = int(rows.size)
                self.add(name, P[rows.tolist(), :] / T**power)

    def vector(self) -> ca.SX:
        """The stacked constraints (an empty column without any)."""
        return ca.vertcat(*self._parts) if self._parts else ca.SX(0, 1)


def torque_map(robot: Robot, model: Any, points: int) -> ca.Function:
    """``(q, v, a)`` (dof × points, joint values) → τ (dof × points) through the mirror of
    ``model`` (the robot's model, with a payload if any); a continuous joint's value becomes its
    ``(cos θ, sin θ)`` pair."""
    from manip.symbolic import mirror

    sym = mirror(model)
    rnea = sym.rnea_function()
    qv = ca.SX.sym("q", robot.nv)
    v = ca.SX.sym("v", robot.nv)
    a = ca.SX.sym("a", robot.nv)
    if robot.nq == robot.nv:
        config = qv
    else:
        parts = []
        for joint in list(robot.model.joints)[1:]:
            iv = joint.idx_v
            if joint.nq == 2 and joint.nv == 1:
                parts += [ca.cos(qv[iv]), ca.sin(qv[iv])]
            else:
                parts += [qv[iv + k] for k in range(joint.nv)]
        config = ca.vertcat(*parts)
    one = ca.Function("tau", [qv, v, a], [rnea(config, v, a)])
    return one.map(points)


@dataclass
class CollocatedTorques:
    """Torques at the Gauss points of every spline piece.

    Attributes:
        tau: Torques, dof × points [N·m] / [N] (piece-major within each Gauss node).
        weights: Quadrature weights in u of the points (a column).
        points: Number of points (pieces × collocation).
    """

    tau: ca.SX
    weights: ca.SX
    points: int


def collocated_torques(
    dynamics: tuple[Robot, Any],
    tk: ca.SX,
    derivatives: tuple[ca.SX, ca.SX, ca.SX],
    p: int,
    beta: ca.SX,
    S: int,
    T: ca.SX,
    collocation: int,
) -> CollocatedTorques:
    """``τ(q, q̇, q̈)`` at ``collocation`` Gauss points of each of the ``S`` pieces, from the
    position, velocity and acceleration control points ``derivatives`` (in u) and the duration
    ``T``; ``dynamics`` is ``(robot, model)`` (the model with the payload)."""
    robot, model = dynamics
    P0, P1, P2 = derivatives
    xc, wc = gauss(collocation)
    h = beta[1:] - beta[:-1]
    qs, vs, accs, ws = [], [], [], []
    for xi, wi in zip(xc, wc):
        qs.append(values(tk, P0, p, 0, beta, S, float(xi)))
        vs.append(values(tk, P1, p, 1, beta, S, float(xi)) / T)
        accs.append(values(tk, P2, p, 2, beta, S, float(xi)) / T**2)
        ws.append(float(wi) * h)
    points = S * collocation
    tau = torque_map(robot, model, points)(
        ca.vertcat(*qs).T, ca.vertcat(*vs).T, ca.vertcat(*accs).T
    )  # (dof, points)
    return CollocatedTorques(tau=tau, weights=ca.vertcat(*ws), points=points)
