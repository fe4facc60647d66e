"""The objectives of the spline NLP (:data:`~.problem.OBJECTIVES`).

* ``"time"`` minimises ``T`` (as the scale ``z`` of the initial duration: ``T = T0 z``);
* ``"jerk"`` minimises ``∫ ‖q⃛‖² dt = ∫₀¹ ‖C'''(u)‖² du / T⁵`` (Gauss–Legendre, exact for the
  piecewise polynomial) with ``T`` fixed (``duration``) or plus ``time_weight · T``;
* ``"effort"`` minimises ``∫ ‖τ‖² dt`` at the torque collocation points, likewise.

``"jerk"`` and ``"effort"`` are divided by ``fscale`` (their value at the start) so that IPOPT
sees an objective of order one.
"""

from __future__ import annotations

from typing import Any

import casadi as ca

from manip.trajectory.optimize.bspline import gauss, values
from manip.trajectory.optimize.constraints import CollocatedTorques

__all__ = ["effort_integral", "jerk_integral", "objective_expression"]


def jerk_integral(tk: ca.SX, P3: ca.SX, p: int, beta: ca.SX, S: int, T: ca.SX) -> ca.SX:
    """``∫ ‖q⃛‖² dt`` [rad²/s⁵] of the spline with jerk control points ``P3`` (in u), duration
    ``T``, exact (``p − 2`` Gauss points per piece)."""
    pj = p - 3
    xg, wg = gauss(pj + 1)
    h = beta[1:] - beta[:-1]
    integral: Any = 0.0
    for xi, wi in zip(xg, wg):
        J = values(tk, P3, p, 3, beta, S, float(xi))
        integral = integral + float(wi) * ca.dot(h, ca.sum2(J**2))
    return integral / T**5


def effort_integral(torques: CollocatedTorques, T: ca.SX) -> ca.SX:
    """``∫ ‖τ‖² dt`` [N²·m²·s] by the Gauss rule of the collocation points."""
    return T * ca.dot(torques.weights, ca.sum1(torques.tau**2).T)


def objective_expression(
    objective: str, z: ca.SX, integral: Any, T: ca.SX, weight: ca.SX, fscale: ca.SX
) -> ca.SX:
    """The scaled objective IPOPT minimises: ``z`` for ``"time"``, else ``(integral +
    weight · T) / fscale``."""
    if objective == "time":
        return z
    return (integral + weight * T) / fscale
