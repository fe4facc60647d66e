"""Jacobians and static forces on the Robot model (REFERENCE chapter 5).

Every Jacobian here is ``6 × nv`` with the **linear rows first** (rows 0–2: velocity [m/s] of the
frame's origin, rows 3–5: angular velocity [rad/s]), so that ``[v; ω] = J q̇``. Three ways of
expressing it, named as on the command line:

* ``"aligned"`` (default): the frame origin's velocity and the angular velocity in the base
  frame's axes. This is Craig's ``^0 J`` (the two-link example's ``^0J``) and Pinocchio's
  ``LOCAL_WORLD_ALIGNED``.
* ``"local"``: both in the frame's own axes: Craig's ``^N J``, Pinocchio's ``LOCAL``.
* ``"base"``: the spatial Jacobian in the base frame, Pinocchio's ``WORLD``: the angular
  velocity is the same as ``"aligned"``, the linear part is the velocity of the point of the
  moving body that coincides with the base origin (``v_base = v_aligned + p × ω``).

Changing the frame a Jacobian is expressed in (same point) is ``^A J = diag(R, R) ^B J``
(:func:`change_frame`).

Static forces: a wrench ``F = (f, n)`` [N, N·m] that the arm exerts at the frame, expressed the
same way as the Jacobian, is balanced by the joint torques ``τ = J^T F`` (:func:`joint_torques`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.errors import InvalidInput, RepresentationSingular
from manip.model.robot import Robot
from manip.spatial import FloatArray, check_rotation, matrix_to_euler_parameters, matrix_to_rpy

#: How a Jacobian can be expressed, and Pinocchio's name for it.
REFERENCES: dict[str, pin.ReferenceFrame] = {
    "aligned": pin.LOCAL_WORLD_ALIGNED,
    "local": pin.LOCAL,
    "base": pin.WORLD,
}

#: Task spaces and the Jacobian rows (of an ``"aligned"`` Jacobian) they keep.
TASK_ROWS: dict[str, tuple[int, ...]] = {
    "full": (0, 1, 2, 3, 4, 5),
    "position": (0, 1, 2),
    "orientation": (3, 4, 5),
    "planar": (0, 1, 5),
    "planar-position": (0, 1),
}

#: Below this ``|cos β|`` the X-Y-Z fixed-angle rates are undefined (pitch β = ±90°).
RPY_SINGULAR_TOL = 1e-9


def _reference(name: str) -> pin.ReferenceFrame:
    if name not in REFERENCES:
        raise InvalidInput(f"unknown Jacobian frame {name!r} (valid: {', '.join(REFERENCES)})")
    return REFERENCES[name]


def task_rows(task: str) -> tuple[int, ...]:
    """The Jacobian rows a task space keeps (see :data:`TASK_ROWS`).

    Raises:
        InvalidInput: unknown task (valid ones listed).
    """
    if task not in TASK_ROWS:
        raise InvalidInput(f"unknown task space {task!r} (valid: {', '.join(TASK_ROWS)})")
    return TASK_ROWS[task]


def jacobian(
    robot: Robot,
    q: ArrayLike,
    frame: str | None = None,
    *,
    expressed_in: str = "aligned",
    limits: str = "ignore",
) -> FloatArray:
    """Geometric Jacobian of a frame, ``6 × nv``, linear rows first.

    Args:
        robot: The robot.
        q: Configuration (length ``nq``) [rad] / [m].
        frame: Frame name; the tool frame by default.
        expressed_in: ``"aligned"`` (Craig's ``^0 J``), ``"local"`` (``^N J``) or ``"base"``
            (spatial); see the module docstring.
        limits: Joint-limit policy of :meth:`~manip.model.robot.Robot.check_q` (default: ignore, a
            Jacobian is meaningful anywhere).

    Returns:
        The Jacobian: ``[v; ω] = J q̇`` with v [m/s] and ω [rad/s].

    Raises:
        InvalidInput: bad q or unknown ``expressed_in``.
        FrameNotFound: unknown frame.
    """
    reference = _reference(expressed_in)
    fid = robot.frame_id(frame)
    q = robot.check_q(q, limits=limits)
    J = pin.computeFrameJacobian(robot.model, robot.data, q, fid, reference)
    return np.array(J, dtype=float).reshape(6, robot.nv)  # eigenpy returns 6×1 as 1-D


def change_frame(J: ArrayLike, R: ArrayLike) -> FloatArray:
    """Re-express a Jacobian in another frame: ``^A J = diag(^A_B R, ^A_B R) ^B J``.

    Args:
        J: ``6 × n`` Jacobian expressed in {B} (linear rows first).
        R: ``^A_B R``, the rotation of {B} in {A}.

    Returns:
        ``^A J`` (same point, other axes).
    """
    J = np.asarray(J, dtype=float)
    if J.ndim != 2 or J.shape[0] != 6:
        raise InvalidInput(f"J must be 6 × n, got shape {J.shape}")
    R = check_rotation(R, name="R")
    return np.vstack([R @ J[:3], R @ J[3:]])


def jacobian_batch(
    robot: Robot,
    Q: ArrayLike,
    frame: str | None = None,
    *,
    expressed_in: str = "aligned",
    backend: str = "auto",
) -> FloatArray:
    """Jacobians of one frame at N configurations, without a Python loop per sample.

    Args:
        robot: The robot.
        Q: Configurations ``(N, nq)`` (a single row is accepted).
        frame: Frame name; the tool frame by default.
        expressed_in: As in :func:`jacobian`.
        backend: ``"auto"``, ``"compiled"`` or ``"numpy"`` (see :mod:`manip.kinematics.batch`).

    Returns:
        ``(N, 6, nv)``.
    """
    T, J = poses_and_jacobians(robot, Q, frame, expressed_in=expressed_in, backend=backend)
    return J


def poses_and_jacobians(
    robot: Robot,
    Q: ArrayLike,
    frame: str | None = None,
    *,
    expressed_in: str = "aligned",
    backend: str = "auto",
) -> tuple[FloatArray, FloatArray]:
    """Poses ``(N, 4, 4)`` and Jacobians ``(N, 6, nv)`` of one frame at N configurations."""
    from manip.kinematics import check_batch
    from manip.kinematics.batch import jacobian_batch as _jacobian_batch

    _reference(expressed_in)
    fid = robot.frame_id(frame)
    Q = check_batch(robot, Q)
    T, J = _jacobian_batch(robot.model, fid, Q, cache=robot.cache, backend=backend)
    if expressed_in == "local":
        Rt = np.swapaxes(T[:, :3, :3], 1, 2)
        J = np.concatenate([Rt @ J[:, :3], Rt @ J[:, 3:]], axis=1)
    elif expressed_in == "base":
        p = T[:, :3, 3]
        linear = J[:, :3] + np.cross(p[:, :, None], J[:, 3:], axis=1)
        J = np.concatenate([linear, J[:, 3:]], axis=1)
    return T, J


# ---------------------------------------------------------------------- analytic Jacobians
@dataclass(frozen=True)
class AnalyticJacobian:
    """An analytic Jacobian: position rates and the rates of an orientation representation.

    Attributes:
        J: ``(3 + k) × nv``: rows 0–2 the frame origin's velocity [m/s] in base axes, then the
            representation's rates (``k = 3`` roll/pitch/yaw rates [rad/s], ``k = 4``
            quaternion rates [1/s]).
        representation: ``"rpy"`` or ``"quaternion"``.
        coordinates: The representation's value at q (``[roll, pitch, yaw]`` or
            ``[ε1, ε2, ε3, ε4]``, scalar last).
        E: The ``k × 3`` map from the base-axes angular velocity to the rates.
        distance_to_singularity: ``|cos(pitch)|`` for roll-pitch-yaw (0 at the representation's
            singularity); ``inf`` for quaternions, whose rates exist everywhere.
    """

    J: FloatArray
    representation: str
    coordinates: FloatArray
    E: FloatArray
    distance_to_singularity: float


def rpy_rate_matrix(rpy: ArrayLike) -> FloatArray:
    """``E`` with ``ω = E(γ, β, α) [γ̇, β̇, α̇]`` for X-Y-Z fixed angles (ω in base axes).

    ``R = R_Z(α) R_Y(β) R_X(γ)`` gives ``ω = γ̇ R_Z(α)R_Y(β) x̂ + β̇ R_Z(α) ŷ + α̇ ẑ``;
    ``det E = cos β``.
    """
    roll, pitch, yaw = np.asarray(rpy, dtype=float)
    cb, sb, ca, sa = np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    return np.array([[ca * cb, -sa, 0.0], [sa * cb, ca, 0.0], [-sb, 0.0, 1.0]])


def quaternion_rate_matrix(eps: ArrayLike) -> FloatArray:
    """``G`` (4 × 3) with ``[ε̇; ε̇4] = G ω`` for a unit quaternion and ω in base axes.

    From ``q̇ = ½ [ω; 0] ⊗ q``: ``ε̇ = ½ (ε4 I − [ε]×) ω``, ``ε̇4 = −½ εᵀ ω``.
    """
    e = np.asarray(eps, dtype=float)
    v, w = e[:3], e[3]
    skew = np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])
    return 0.5 * np.vstack([w * np.eye(3) - skew, -v[None, :]])


def analytic_jacobian(
    robot: Robot,
    q: ArrayLike,
    frame: str | None = None,
    *,
    representation: str = "rpy",
) -> AnalyticJacobian:
    """Analytic Jacobian for X-Y-Z fixed angles (``"rpy"``) or unit-quaternion rates.

    Args:
        robot: The robot.
        q: Configuration.
        frame: Frame name; the tool frame by default.
        representation: ``"rpy"`` (roll about X, pitch about Y, yaw about Z, fixed axes) or
            ``"quaternion"`` (Euler parameters ``ε1, ε2, ε3, ε4``, scalar last, ``ε4 ≥ 0``).

    Returns:
        The Jacobian and what it depends on.

    Raises:
        RepresentationSingular: roll-pitch-yaw at pitch = ±90° (``|cos β| <`` 1e-9), where the
            angle rates are undefined; use ``"quaternion"`` there.
        InvalidInput: unknown representation.
    """
    from manip.kinematics import fk

    J = jacobian(robot, q, frame, expressed_in="aligned")
    R = fk(robot, q, frame, limits="ignore")[:3, :3]
    if representation == "rpy":
        rpy = matrix_to_rpy(R)
        E = rpy_rate_matrix(rpy)
        distance = abs(float(np.cos(rpy[1])))
        if distance < RPY_SINGULAR_TOL:
            raise RepresentationSingular(
                f"X-Y-Z fixed angles have no rates at pitch = {np.degrees(rpy[1]):.6g}° "
                "(|cos pitch| < 1e-9): use representation='quaternion'"
            )
        rates = np.linalg.solve(E, J[3:])
        E_inv = np.asarray(np.linalg.inv(E), dtype=np.float64)
        return AnalyticJacobian(np.vstack([J[:3], rates]), "rpy", rpy, E_inv, distance)
    if representation == "quaternion":
        eps = matrix_to_euler_parameters(R)
        G = quaternion_rate_matrix(eps)
        return AnalyticJacobian(np.vstack([J[:3], G @ J[3:]]), "quaternion", eps, G, np.inf)
    raise InvalidInput(f"unknown representation {representation!r} (valid: rpy, quaternion)")


# ---------------------------------------------------------------------- static forces
def _wrench(wrench: ArrayLike) -> FloatArray:
    try:
        F = np.asarray(wrench, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise InvalidInput(f"wrench: expected 6 numbers, got {wrench!r}") from None
    if F.size != 6:
        raise InvalidInput(f"wrench must have 6 values (fx, fy, fz, nx, ny, nz), got {F.size}")
    if not np.all(np.isfinite(F)):
        raise InvalidInput("wrench must be finite")
    return F


def joint_torques(
    robot: Robot,
    q: ArrayLike,
    wrench: ArrayLike,
    frame: str | None = None,
    *,
    expressed_in: str = "aligned",
) -> FloatArray:
    """Joint torques that balance a wrench exerted at a frame: ``τ = J^T F``.

    Args:
        robot: The robot.
        q: Configuration.
        wrench: ``(fx, fy, fz, nx, ny, nz)`` [N, N·m]: the force and moment the arm exerts on
            the environment at the frame's origin, expressed as ``expressed_in`` says
            (``"aligned"``: base axes, moment about the frame origin; ``"local"``: the frame's
            axes; ``"base"``: base axes, moment about the base origin).
        frame: Frame name; the tool frame by default.
        expressed_in: How the wrench (and so the Jacobian) is expressed.

    Returns:
        τ (length nv) [N·m] for revolute, [N] for prismatic joints; gravity is not included.
    """
    F = _wrench(wrench)
    return jacobian(robot, q, frame, expressed_in=expressed_in).T @ F


def wrench_from_torques(
    robot: Robot,
    q: ArrayLike,
    tau: ArrayLike,
    frame: str | None = None,
    *,
    task: str = "full",
    expressed_in: str = "aligned",
    rcond: float = 1e-9,
) -> FloatArray:
    """The wrench a set of joint torques exerts at a frame, where that is well defined.

    Solves ``τ = J_taskᵀ F_task`` for the task-space wrench. It is well defined when the task
    Jacobian is square and not singular (e.g. a 6-DOF arm and the full wrench, the planar 2R and
    ``task="planar-position"``). A redundant arm's torques are generally not all balanced by a
    tip wrench, and at a singularity some wrenches cost no torque at all: both are refused.

    Args:
        robot: The robot.
        q: Configuration.
        tau: Joint torques (length nv) [N·m] / [N].
        frame: Frame name; the tool frame by default.
        task: Which wrench components exist (see :data:`TASK_ROWS`; ``"planar"`` is
            ``(fx, fy, nz)``).
        expressed_in: How the wrench is expressed.
        rcond: Singular-value ratio below which the task Jacobian counts as singular.

    Returns:
        The task wrench (length of the task).

    Raises:
        InvalidInput: the problem is not well defined here (the reason is named).
    """
    rows = task_rows(task)
    J = jacobian(robot, q, frame, expressed_in=expressed_in)[list(rows)]
    try:
        tau = np.asarray(tau, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise InvalidInput(f"tau: expected {robot.nv} numbers") from None
    if tau.size != robot.nv or not np.all(np.isfinite(tau)):
        raise InvalidInput(f"tau must have {robot.nv} finite values, got {tau.size}")
    if J.shape[0] != J.shape[1]:
        raise InvalidInput(
            f"the wrench is not determined by the torques: the {task!r} task Jacobian is "
            f"{J.shape[0]}×{J.shape[1]} (needs to be square)"
        )
    s = np.linalg.svd(J, compute_uv=False)
    if s[-1] <= rcond * s[0]:
        raise InvalidInput(
            f"the {task!r} Jacobian is singular here (σ_min/σ_max = {s[-1] / s[0]:.3g}): "
            "some wrenches need no torque, so torques do not determine the wrench"
        )
    return np.linalg.solve(J.T, tau)


def max_tip_force(
    robot: Robot,
    q: ArrayLike,
    direction: ArrayLike,
    torque_limits: ArrayLike | None = None,
    frame: str | None = None,
) -> float:
    """Largest pure force along a direction that the torque budget allows.

    With ``F = s d`` (no moment, ``d`` a unit vector in base axes) the torques are
    ``τ = s J_vᵀ d``, so ``|τ_i| ≤ τmax_i`` for every joint gives
    ``s_max = min_i τmax_i / |(J_vᵀ d)_i|``.

    Args:
        robot: The robot.
        q: Configuration.
        direction: Force direction in base axes (normalised here).
        torque_limits: ``τmax`` per joint [N·m] / [N]; default the model's effort limits.
        frame: Frame name; the tool frame by default.

    Returns:
        ``s_max`` [N]; ``inf`` when no joint feels such a force (the structure carries it, as at
        a singularity along a lost direction) or when the limits are infinite.

    Raises:
        InvalidInput: a zero direction, or limits that are not positive.
    """
    d = np.asarray(direction, dtype=float).reshape(-1)
    if d.size != 3 or not np.all(np.isfinite(d)) or np.linalg.norm(d) == 0:
        raise InvalidInput("direction must be a non-zero 3-vector")
    d = d / np.linalg.norm(d)
    limits = robot.model.effortLimit if torque_limits is None else torque_limits
    limits = np.asarray(limits, dtype=float).reshape(-1)
    if limits.size != robot.nv or np.any(~(limits > 0)):
        raise InvalidInput(f"torque_limits must be {robot.nv} positive values")
    per_unit = np.abs(jacobian(robot, q, frame)[:3].T @ d)
    with np.errstate(divide="ignore"):
        ratios = np.where(per_unit > 1e-12 * max(1.0, per_unit.max()), limits / per_unit, np.inf)
    return float(ratios.min())
