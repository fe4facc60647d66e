"""The feasible start of the spline NLP, and warm starts from an earlier solution.

The initial guess: the control points that minimise the sum of squared acceleration control
points subject to the waypoints and rest conditions (one KKT solve), slowed down until every
kinematic limit holds (``T`` from the hull bounds) and, with torques, until the torques at the
collocation points hold (gravity does not slow down: an arm too weak to hold a waypoint is
reported as infeasible). IPOPT starts from it, or from a solution of the same waypoints
(``times="free"`` starts from the chord-length solution).
"""

from __future__ import annotations

import numpy as np

from manip.spatial import FloatArray
from manip.trajectory.limits import Limits
from manip.trajectory.optimize.nlp import SplineNLP
from manip.trajectory.optimize.problem import MARGIN

__all__ = [
    "TORQUE_SLOWDOWNS",
    "feasible_duration",
    "hull_duration",
    "initial_points",
    "warm_variables",
]

#: At most this many slow-downs by 1.25 until the collocated torques hold.
TORQUE_SLOWDOWNS = 60


def initial_points(Bw: FloatArray, D2: FloatArray, W: FloatArray, n: int) -> FloatArray:
    """Control points minimising Σ‖acceleration control points‖² with the waypoints, at rest.

    Args:
        Bw: The spline's values at the interior waypoints, (M − 2, n).
        D2: Control points → acceleration control points (in u), (n − 2, n).
        W: Waypoints, (M, dof).
        n: Control points per joint.
    """
    dof = W.shape[1]
    fixed0, fixed1 = np.repeat(W[:1], 3, axis=0), np.repeat(W[-1:], 3, axis=0)
    n_free = n - 6
    if n_free == 0:
        return np.concatenate([fixed0, fixed1])
    P = D2[:, 3 : n - 3]
    r = D2[:, :3] @ fixed0 + D2[:, n - 3 :] @ fixed1
    A = Bw[:, 3 : n - 3]
    b = W[1:-1] - Bw[:, :3] @ fixed0 - Bw[:, n - 3 :] @ fixed1
    m = A.shape[0]
    H = P.T @ P + 1e-12 * np.trace(P.T @ P) / max(n_free, 1) * np.eye(n_free)
    K = np.block([[H, A.T], [A, np.zeros((m, m))]])
    rhs = np.concatenate([-P.T @ r, b])
    sol = np.linalg.lstsq(K, rhs, rcond=None)[0] if m or n_free else np.zeros((0, dof))
    X = sol[:n_free]
    return np.concatenate([fixed0, X.reshape(n_free, dof), fixed1])


def hull_duration(
    C: FloatArray, D: tuple[FloatArray, FloatArray, FloatArray], limits: Limits
) -> float:
    """Smallest T [s] for which the hull bounds of velocity, acceleration and jerk hold
    (``D``: control points → those of the 1st, 2nd and 3rd derivative in u)."""
    T = 0.0
    for Dk, lim, k in zip(D, (limits.velocity, limits.acceleration, limits.jerk), (1, 2, 3)):
        finite = np.isfinite(lim)
        if not np.any(finite):
            continue
        worst = np.max(np.abs(Dk @ C)[:, finite] / (lim[finite] * (1 - MARGIN)), initial=0.0)
        T = max(T, worst ** (1.0 / k))
    return T


def feasible_duration(
    nlp: SplineNLP,
    C0: FloatArray,
    W: FloatArray,
    sig0: FloatArray,
    weight: float,
    T_hull: float,
    torque_bounds: FloatArray | None,
) -> float:
    """The duration [s] of the start: the hull duration (1 s without kinematic limits), made
    1.25 times longer until the torques at the collocation points hold ``torque_bounds``
    (``None``: no torque constraints)."""
    T_init = T_hull if T_hull > 0 else 1.0
    if torque_bounds is not None and nlp.torque_fn is not None:
        for _ in range(TORQUE_SLOWDOWNS):
            tau = nlp.torques(nlp.pack(C0, 1.0, sig0), nlp.params(W, T_init, sig0, weight, 1.0))
            if np.all(np.abs(tau).max(axis=1) <= torque_bounds * (1 - MARGIN)):
                break
            T_init *= 1.25
    return T_init


def warm_variables(
    nlp: SplineNLP, control_points: FloatArray, duration: float, T0: float, sig: FloatArray
) -> FloatArray:
    """The variables of an earlier solution (its control points and duration [s]) for an NLP
    whose initial duration is ``T0`` [s]."""
    return nlp.pack(control_points, duration / T0, sig)
