"""The CasADi NLP of one problem structure, and its size.

Time is scaled, ``t = T u`` with ``u ∈ [0, 1]`` and ``T = T0 z`` (``T0`` the initial duration,
a parameter; ``z`` a variable, fixed to 1 for a given duration). The variables are the control
points not fixed by the end conditions (``n − 6`` per joint, ``n = S + p``), ``z`` and, with
``times="free"``, the interior waypoint parameters ``σ`` (every B-spline quantity is then a
rational function of the knots, built symbolically). The parameters are ``σ`` (fixed waypoint
times), the first and last waypoints, ``T0``, the time weight and the objective scale: one NLP
serves every problem of the same structure (:class:`~.cache.NLPKey`).

The NLP is an IPOPT ``nlpsol`` on ``SX`` expressions (IPOPT needs their derivatives, which
CasADi computes from the expressions): nothing is compiled to C.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike

from manip.safety import require_count, require_memory
from manip.spatial import FloatArray
from manip.trajectory.optimize.bspline import breakpoints, derivatives, knot_vector, waypoint_rows
from manip.trajectory.optimize.constraints import (
    ConstraintLayout,
    ConstraintStack,
    collocated_torques,
)
from manip.trajectory.optimize.objectives import (
    effort_integral,
    jerk_integral,
    objective_expression,
)
from manip.trajectory.optimize.problem import IPOPT_OPTIONS

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = [
    "DENSE_BYTES",
    "NLP_BYTES",
    "TORQUE_POINT_BYTES",
    "SplineNLP",
    "build_nlp",
    "check_nlp",
    "nlp_bytes",
]

#: Bytes of the NLP per control-point coordinate (n × dof: CasADi's expressions, IPOPT's
#: Jacobian and Hessian; measured 24–30 KB for the Panda at 365–1805 control points), per
#: torque collocation point and joint (RNEA expressions; ≈ 30 KB per point for the PUMA 560)
#: and per entry of the dense n × n operators (7 of them, 8 bytes each).
NLP_BYTES = 32 * 1024
TORQUE_POINT_BYTES = 6 * 1024
DENSE_BYTES = 7 * 8


def nlp_bytes(n: int, dof: int, torque_points: int) -> float:
    """Bytes an :func:`optimize_spline` NLP with ``n`` control points per joint and
    ``torque_points`` collocation points takes (see :data:`NLP_BYTES`)."""
    points, joints = float(n), float(dof)
    return (
        NLP_BYTES * points * joints
        + TORQUE_POINT_BYTES * joints * torque_points
        + DENSE_BYTES * points * points
    )


def check_nlp(n: int, dof: int, M: int, torque_points: int, ipopt: dict[str, Any]) -> float:
    """Refuse an NLP over the memory limit, or whose constraint evaluations (rows × IPOPT's
    ``max_iter``) exceed the sample limit; returns its bytes."""
    need = nlp_bytes(n, dof, torque_points)
    what = f"a spline NLP of {n:,} control points × {dof} joints" + (
        f" with {torque_points:,} torque points" if torque_points else ""
    )
    rows = dof * (M - 2 + 3 * n + torque_points)
    iterations = ipopt.get("max_iter", IPOPT_OPTIONS["max_iter"])
    iterations = iterations if isinstance(iterations, (int, float)) else 1
    require_count(float(rows) * iterations, f"constraint evaluations ({what})")
    require_memory(need, what)
    return need


@dataclass
class SplineNLP:
    """A built NLP and what is needed to fill in its parameters and read its solution.

    Attributes:
        solver: The IPOPT ``nlpsol`` (one solve at a time: hold ``lock``).
        n: Control points per joint.
        n_free: Of which variables (``n − 6``).
        dof: Joints.
        M: Waypoints.
        p: Spline degree.
        segments: Pieces per waypoint interval.
        free_times: The interior waypoint parameters are variables.
        constraints: The layout and bounds of ``g``.
        n_x: Variables.
        n_g: Constraints.
        torque_fn: ``(x, p) → τ`` at the collocation points (problems with dynamics).
        objective_fn: ``(x, p) →`` the unscaled objective.
        build_time: Seconds it took to build [s].
        lock: Serialises the solver's calls.
    """

    solver: Any
    n: int
    n_free: int
    dof: int
    M: int
    p: int
    segments: int
    free_times: bool
    constraints: ConstraintLayout
    n_x: int
    n_g: int
    torque_fn: ca.Function | None
    objective_fn: ca.Function
    build_time: float
    lock: threading.Lock = field(default_factory=threading.Lock)

    def pack(self, C: FloatArray, z: float, sig: FloatArray) -> FloatArray:
        """The variables of control points ``C`` (n, dof), duration scale ``z`` and interior
        waypoint parameters ``sig`` (used with free times only)."""
        parts: list[ArrayLike] = [C[3 : self.n - 3].reshape(-1, order="F"), [z]]
        if self.free_times:
            parts.append(sig)
        return np.concatenate(parts)

    def params(
        self, W: FloatArray, T0: float, sig: FloatArray, weight: float, fscale: float
    ) -> FloatArray:
        """The parameters: waypoints ``W`` (M, dof), initial duration ``T0`` [s], interior
        waypoint parameters ``sig`` (fixed times only), time weight and objective scale."""
        parts: list[ArrayLike] = [] if self.free_times else [sig]
        parts += [W[0], W[-1], [T0, weight, fscale]]
        return np.concatenate(parts)

    def torques(self, x: FloatArray, par: FloatArray) -> FloatArray:
        """Torques at the collocation points, (dof, points) [N·m] / [N]."""
        assert self.torque_fn is not None
        return _array(self.torque_fn(x, par))

    def objective(self, x: FloatArray, par: FloatArray) -> float:
        """The unscaled objective at ``x``."""
        return float(_array(self.objective_fn(x, par))[0, 0])


def _array(x: Any) -> FloatArray:
    return np.array(ca.DM(x).full(), dtype=float)


def build_nlp(
    dof: int,
    M: int,
    p: int,
    segments: int,
    objective: str,
    kinds: tuple[bool, bool, bool],
    free_times: bool,
    dynamics: tuple[Robot, Any] | None,
    collocation: int,
    torque: bool,
    ipopt: dict[str, Any],
) -> SplineNLP:
    """Build the NLP of one structure.

    Args:
        dof: Joints.
        M: Waypoints.
        p: Spline degree.
        segments: Pieces per waypoint interval.
        objective: One of :data:`~.problem.OBJECTIVES`.
        kinds: Whether the velocity, acceleration and jerk limits are finite somewhere.
        free_times: The interior waypoint parameters are variables.
        dynamics: ``(robot, model with payload)`` for torques, or ``None``.
        collocation: Gauss points per piece for the torques.
        torque: Constrain the torques (else they only enter the effort objective).
        ipopt: IPOPT options.
    """
    started = time.perf_counter()
    S = segments * (M - 1)
    n = S + p
    n_free = n - 6
    sig = ca.SX.sym("sigma", M - 2)
    fractions = ca.vertcat(0.0, sig, 1.0)
    beta = breakpoints(fractions, segments)
    tk = knot_vector(beta, p)
    X = ca.SX.sym("X", n_free, dof)
    W0 = ca.SX.sym("w0", dof)
    W1 = ca.SX.sym("w1", dof)
    z = ca.SX.sym("z")
    T0 = ca.SX.sym("T0")
    weight = ca.SX.sym("weight")
    fscale = ca.SX.sym("fscale")
    T = T0 * z
    C = ca.vertcat(ca.repmat(W0.T, 3, 1), X, ca.repmat(W1.T, 3, 1))
    P0, P1, P2, P3 = derivatives(tk, C, p, 3)

    x_parts = [ca.vec(X), z]
    p_parts = [] if free_times else [sig]
    p_parts += [W0, W1, T0, weight, fscale]
    if free_times:
        x_parts.append(sig)
    x = ca.vertcat(*x_parts)
    par = ca.vertcat(*p_parts)
    g = ConstraintStack()
    if M > 2:
        g.add("waypoints", ca.mtimes(waypoint_rows(tk, p, M, segments, n), C))
    g.add_limits((P1, P2, P3), T, n, kinds)
    if free_times:
        g.add("spacing", fractions[1:] - fractions[:-1])

    torque_fn = None
    integral: Any = 0.0
    if dynamics is not None:
        torques = collocated_torques(dynamics, tk, (P0, P1, P2), p, beta, S, T, collocation)
        g.layout.torque_points = torques.points
        if objective == "effort":
            integral = effort_integral(torques, T)
        torque_fn = ca.Function("tau", [x, par], [torques.tau])
        if torque:
            g.add("torque", torques.tau.T)  # (point, joint) order
    g_all = g.vector()

    if objective == "jerk":
        integral = jerk_integral(tk, P3, p, beta, S, T)
    f = objective_expression(objective, z, integral, T, weight, fscale)
    objective_fn = ca.Function("f", [x, par], [f * fscale])
    options: dict[str, Any] = {"print_time": False, "ipopt": dict(ipopt)}
    solver = ca.nlpsol("spline", "ipopt", {"x": x, "p": par, "f": f, "g": g_all}, options)
    return SplineNLP(
        solver=solver,
        n=n,
        n_free=n_free,
        dof=dof,
        M=M,
        p=p,
        segments=segments,
        free_times=free_times,
        constraints=g.layout,
        n_x=int(x.numel()),
        n_g=int(g_all.numel()),
        torque_fn=torque_fn,
        objective_fn=objective_fn,
        build_time=time.perf_counter() - started,
    )
