"""The limits of a timing problem, linear in ``x = ṡ²`` and ``u = s̈`` at every grid point.

With ``q̇ = q' ṡ`` and ``q̈ = q' s̈ + q'' ṡ²`` every limit is linear in ``(u, x)`` (Verscheure et
al. 2009; Pham & Pham, "A new approach to time-optimal path parameterization based on
reachability analysis", 2018):

* velocity ``|q'_j| √x ≤ v_j``  →  ``x ≤ (v_j / |q'_j|)²`` (a bound on ``x`` alone:
  :func:`velocity_bounds`; ``x = 0`` at a corner of the path);
* acceleration ``|q'_j u + q''_j x| ≤ a_j``;
* torque ``|a_j u + b_j x + c_j| ≤ τ_j`` (:func:`~manip.trajectory.timing.torque.path_dynamics`).

The acceleration and torque limits are rows ``|α u + β x + γ| ≤ λ`` (:class:`LimitRows`),
imposed at both ends of every interval with that interval's ``u_i`` (TOPP-RA's
*interpolation* scheme, the default here and TOPP-RA's default for accelerations), or at the
start only (``scheme="collocation"``). No division by a limit coefficient is needed where a
joint does not move (``q'_j = 0``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from manip.errors import InvalidInput
from manip.spatial import FloatArray
from manip.trajectory.base import Limits, Trajectory
from manip.trajectory.timing.grid import PathSamples
from manip.trajectory.timing.torque import path_dynamics

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = [
    "SCHEMES",
    "LimitRows",
    "VelocityBounds",
    "velocity_bounds",
    "limit_rows",
    "limit_usage",
    "active_limits",
]

#: Valid ``scheme`` values: where on each grid interval the limits are imposed.
SCHEMES = ("interpolation", "collocation")

#: Usage above which a limit counts as active (99.9 % of it).
ACTIVE = 0.999


@dataclass
class LimitRows:
    """Limits ``|alpha u + beta x + gamma| ≤ lam`` at the grid points (one column per limit).

    Attributes:
        alpha: Coefficient of ``u = s̈``, shape (N + 1, K).
        beta: Coefficient of ``x = ṡ²``, shape (N + 1, K).
        gamma: Constant term, shape (N + 1, K).
        lam: The limits, shape (K,).
        labels: One per column (``"acceleration joint 3"``, ``"torque joint 2"``).
        alpha_end: ``alpha`` at the end of each interval with the left piece's derivatives
            (one-sided at breakpoints), shape (N, K).
        beta_end: The same for ``beta``.
        gamma_end: The same for ``gamma``.
    """

    alpha: FloatArray
    beta: FloatArray
    gamma: FloatArray
    lam: FloatArray
    labels: list[str]
    alpha_end: FloatArray
    beta_end: FloatArray
    gamma_end: FloatArray


@dataclass(frozen=True)
class VelocityBounds:
    """The velocity limits as bounds on ``x = ṡ²``.

    Attributes:
        xv: Largest ``x`` per grid point, shape (N + 1,) (``inf`` without velocity limits,
            0 at corners).
        joints: Joints with a finite velocity limit.
        qs_abs: ``|q'|`` at the grid points, shape (N + 1, dof).
    """

    xv: FloatArray
    joints: np.ndarray
    qs_abs: FloatArray


def velocity_bounds(samples: PathSamples, limits: Limits) -> VelocityBounds:
    """``x ≤ (v_j / |q'_j|)²`` at every grid point (both one-sided values at breakpoints)."""
    v = limits.velocity
    s, left_idx = samples.s, samples.left_idx
    vjoints = np.flatnonzero(np.isfinite(v))
    qs_abs = np.abs(samples.qs)
    with np.errstate(divide="ignore"):
        xv_joint = (v[vjoints] / qs_abs[:, vjoints]) ** 2
        if left_idx.size:
            xl = (v[vjoints] / np.abs(samples.qs_left[:, vjoints])) ** 2
            xv_joint[left_idx] = np.minimum(xv_joint[left_idx], xl)
    xv = xv_joint.min(axis=1) if vjoints.size else np.full(s.size, np.inf)
    if samples.corners.size:
        xv[np.searchsorted(s, samples.corners)] = 0.0
    return VelocityBounds(xv=xv, joints=vjoints, qs_abs=qs_abs)


def limit_rows(
    path: Trajectory,
    samples: PathSamples,
    limits: Limits,
    *,
    robot: Robot | None,
    payload: Any,
    has_velocity: bool,
) -> tuple[LimitRows, bool]:
    """The acceleration and (with a robot) torque limits as :class:`LimitRows`.

    Args:
        path: The path (its positions are needed for the torques).
        samples: The path on the grid.
        limits: Joint limits (acceleration and effort used).
        robot: The robot, for torque limits.
        payload: Payload for the torques.
        has_velocity: Whether some velocity limit is finite.

    Returns:
        ``(rows, torque)``: the rows (none without finite limits), and whether torque limits
        are part of them.

    Raises:
        InvalidInput: no finite velocity, acceleration or torque limit.
    """
    s, qs, qss = samples.s, samples.qs, samples.qss
    n_points = s.size
    end_values = samples.end_values
    alpha, beta, gamma, lam, labels = [], [], [], [], []
    alpha_e, beta_e, gamma_e = [], [], []
    ajoints = np.flatnonzero(np.isfinite(limits.acceleration))
    if ajoints.size:
        alpha.append(qs[:, ajoints])
        beta.append(qss[:, ajoints])
        gamma.append(np.zeros((n_points, ajoints.size)))
        lam.append(limits.acceleration[ajoints])
        labels += [f"acceleration joint {j + 1}" for j in ajoints]
        alpha_e.append(end_values(qs, samples.qs_left)[:, ajoints])
        beta_e.append(end_values(qss, samples.qss_left)[:, ajoints])
        gamma_e.append(np.zeros((n_points - 1, ajoints.size)))
    tjoints = np.flatnonzero(np.isfinite(limits.effort))
    use_torque = robot is not None and tjoints.size > 0
    if robot is not None and use_torque:
        q = path.evaluate(s, 0)
        A, B, C = path_dynamics(robot, q, qs, qss, payload=payload)
        alpha.append(A[:, tjoints])
        beta.append(B[:, tjoints])
        gamma.append(C[:, tjoints])
        lam.append(limits.effort[tjoints])
        labels += [f"torque joint {j + 1}" for j in tjoints]
        left_idx = samples.left_idx
        if left_idx.size:
            Al, Bl, Cl = path_dynamics(
                robot, q[left_idx], samples.qs_left, samples.qss_left, payload=payload
            )
        else:
            Al = Bl = Cl = np.empty((0, path.dof))
        alpha_e.append(end_values(A, Al)[:, tjoints])
        beta_e.append(end_values(B, Bl)[:, tjoints])
        gamma_e.append(end_values(C, Cl)[:, tjoints])
    if not alpha:
        if not has_velocity:
            raise InvalidInput("no finite velocity, acceleration or torque limit: nothing to time")
        empty = np.zeros((n_points, 0))
        alpha, beta, gamma = [empty], [empty], [empty]
        alpha_e, beta_e, gamma_e = [empty[1:]], [empty[1:]], [empty[1:]]
        lam = [np.zeros(0)]
    rows = LimitRows(
        alpha=np.concatenate(alpha, axis=1),
        beta=np.concatenate(beta, axis=1),
        gamma=np.concatenate(gamma, axis=1),
        lam=np.concatenate(lam),
        labels=labels,
        alpha_end=np.concatenate(alpha_e, axis=1),
        beta_end=np.concatenate(beta_e, axis=1),
        gamma_end=np.concatenate(gamma_e, axis=1),
    )
    return rows, use_torque


def limit_usage(
    rows: LimitRows,
    xs: FloatArray,
    u: FloatArray,
    velocity: VelocityBounds,
    limits: Limits,
    scheme: str,
) -> tuple[FloatArray, list[str]]:
    """``|value| / limit`` of every limit on each interval (both ends), shape (N, n_limits).

    Args:
        rows: The acceleration and torque rows.
        xs: ``x = ṡ²`` at the grid points, shape (N + 1,).
        u: ``s̈`` on each interval, shape (N,).
        velocity: The velocity bounds.
        limits: The joint limits (velocity used).
        scheme: ``"interpolation"`` (both ends) or ``"collocation"`` (start of the interval).

    Returns:
        ``(usage, labels)``: one column per limit, and its label.
    """
    x0, x1 = xs[:-1, None], xs[1:, None]
    cols = []
    e0 = np.abs(rows.alpha[:-1] * u[:, None] + rows.beta[:-1] * x0 + rows.gamma[:-1])
    r = e0 / rows.lam
    if scheme == "interpolation":
        e1 = np.abs(rows.alpha_end * u[:, None] + rows.beta_end * x1 + rows.gamma_end)
        r = np.maximum(r, e1 / rows.lam)
    cols.append(r)
    labels = list(rows.labels)
    vjoints, v = velocity.joints, limits.velocity
    if vjoints.size:
        sd = np.sqrt(xs)[:, None]
        vr = velocity.qs_abs[:, vjoints] * sd / v[vjoints]
        cols.append(np.maximum(vr[:-1], vr[1:]))
        labels += [f"velocity joint {j + 1}" for j in vjoints]
    return np.concatenate(cols, axis=1), labels


def active_limits(usage_all: FloatArray, labels: list[str]) -> tuple[FloatArray, tuple[str, ...]]:
    """Per interval, the usage of the most used limit and its label (``"none"`` below
    :data:`ACTIVE` of every limit).

    Args:
        usage_all: :func:`limit_usage`'s columns, shape (N, n_limits).
        labels: Their labels.

    Returns:
        ``(usage (N,), active labels (N,))``.
    """
    n = usage_all.shape[0]
    if not usage_all.shape[1]:
        return np.zeros(n), ("none",) * n
    best = np.argmax(usage_all, axis=1)
    usage = usage_all[np.arange(best.size), best]
    active = tuple(labels[k] if r >= ACTIVE else "none" for k, r in zip(best.tolist(), usage))
    return usage, active
