"""Kinds of singularity: boundary or interior, and the named wrist, elbow and shoulder kinds.

Classification (Craig ch. 5):

* ``boundary`` vs ``interior`` (:func:`boundary_or_interior`): when the positional part loses a
  direction ``u``, the tip cannot move along ``u`` to first order. If the second-order change of
  ``u · p`` along the joint motions that do not move the tip (the Hessian restricted to the
  positional Jacobian's null space) is semi-definite and not zero, the tip can only leave to one
  side: the configuration lies on the boundary of the workspace (arm stretched out or folded
  back). Otherwise (indefinite, or zero: a whole family of motions keeps the tip still) the
  singular configuration is inside the workspace: joint axes line up. A loss of orientation only
  is ``interior``.
* Arms with a **spherical wrist** (the last three joints revolute, their axes meeting in one
  point, the wrist centre ``w``) also get named kinds, each with a signed distance in
  :attr:`~manip.singularity.analysis.Singularity.factors` (:func:`wrist_factors`):

  - ``wrist``: axes 4 and 6 collinear; factor ``(z4 × z6) · z5`` = ``±sin`` of the angle
    between them (``θ5 = 0`` for the PUMA).
  - ``elbow`` (joints 2 and 3 revolute with parallel axes): ``w`` in the plane of axes 2 and 3,
    the arm stretched or folded; factor: signed distance [m] of ``w`` from that plane.
  - ``shoulder`` (joints 1 and 2 revolute, not parallel): ``w`` in the plane through axis 1
    spanned by ``z1`` and ``z2`` (for an arm without shoulder offset: ``w`` on axis 1); factor:
    signed distance [m] of ``w`` from that plane. With a shoulder offset (the PUMA's d3) the wrist
    centre there is as close to axis 1 as it can get, so the second-order test rightly calls it
    ``boundary`` (of the unreachable cylinder around axis 1); without one it is ``interior``.

  A kind is listed when its factor is below ``kind_tol`` (default :data:`KIND_TOL`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.kinematics.jacobians import jacobian
from manip.model.context import CacheSlot
from manip.model.robot import Robot
from manip.spatial import FloatArray
from manip.validate import real_array

__all__ = [
    "HESSIAN_STEP",
    "KIND_TOL",
    "boundary_or_interior",
    "has_spherical_wrist",
    "wrist_centre",
    "wrist_factors",
]

#: A named kind (wrist, elbow, shoulder) is listed when its factor's magnitude is below this.
KIND_TOL = 1e-6
#: Central-difference step [rad] / [m] for the second-order boundary test.
HESSIAN_STEP = 1e-5


def boundary_or_interior(
    robot: Robot, q: FloatArray, frame: str | None, lin: tuple[int, ...], tol: float
) -> str:
    """Second-order test of the module docstring; ``interior`` unless the position is lost.

    Args:
        robot: The robot.
        q: A configuration singular in the task (checked by the caller).
        frame: Frame name; the tool frame when ``None``.
        lin: The task's linear rows (:func:`~manip.singularity.tasks.task_parts`).
        tol: Rank tolerance on singular values.

    Returns:
        ``"boundary"`` or ``"interior"``.
    """
    if not lin:
        return "interior"
    rows = list(lin)
    Jp = jacobian(robot, q, frame)[rows]
    U, s, Vt = np.linalg.svd(Jp)
    m, n = Jp.shape
    k = min(m, n)
    lost = [i for i in range(k) if s[i] < tol] + list(range(k, m))
    if not lost:
        return "interior"  # only orientation is lost
    if len(lost) > 1:
        return "interior"  # more than one direction: not a simple fold
    u = U[:, lost[0]]
    null = [Vt[i] for i in range(k) if s[i] < tol] + [Vt[i] for i in range(k, n)]
    N = np.array(null, dtype=float).reshape(len(null), n).T  # (n, 0) when there is none
    # H_ij = ∂(u · J_p[:, i]) / ∂q_j by central differences of the Jacobian.
    H = np.zeros((n, n))
    for j in range(n):
        dq = np.zeros(robot.nv)
        dq[j] = HESSIAN_STEP
        Jplus = jacobian(robot, pin.integrate(robot.model, q, dq), frame)[rows]
        Jminus = jacobian(robot, pin.integrate(robot.model, q, -dq), frame)[rows]
        H[:, j] = u @ (Jplus - Jminus) / (2 * HESSIAN_STEP)
    H = 0.5 * (H + H.T)
    Hr = N.T @ H @ N
    eig = np.linalg.eigvalsh(Hr)
    scale = max(1e-9, float(np.abs(H).max()))
    flat = 1e-6 * scale
    if np.all(np.abs(eig) < flat):
        return "interior"
    if np.all(eig > -flat) or np.all(eig < flat):
        return "boundary"
    return "interior"


# ---------------------------------------------------------------------- spherical wrists
@dataclass(frozen=True)
class _WristStructure:
    joints: tuple[int, ...]  # joint ids (Pinocchio indices) 1..6 of a 6R arm with wrist
    elbow: bool
    shoulder: bool


def _axis_lines(
    robot: Robot, q: FloatArray, joint_ids: list[int]
) -> list[tuple[FloatArray, FloatArray]]:
    """World point and unit direction of each revolute joint's axis at q."""
    data = robot.data
    pin.forwardKinematics(robot.model, data, q)
    lines = []
    for j in joint_ids:
        joint = robot.model.joints[j]
        name = joint.shortname()
        if name.endswith(("RX", "RUBX")):
            axis = np.array([1.0, 0, 0])
        elif name.endswith(("RY", "RUBY")):
            axis = np.array([0, 1.0, 0])
        elif name.endswith(("RZ", "RUBZ")):
            axis = np.array([0, 0, 1.0])
        else:
            axis = np.asarray(joint.extract().axis, dtype=float)
        M = data.oMi[j]
        lines.append((M.translation.copy(), M.rotation @ axis))
    return lines


def _closest_point(lines: list[tuple[FloatArray, FloatArray]]) -> tuple[FloatArray, float]:
    """Least-squares point nearest to the lines and its largest distance to them."""
    A = np.zeros((3, 3))
    b = np.zeros(3)
    for p, d in lines:
        P = np.eye(3) - np.outer(d, d)
        A += P
        b += P @ p
    x = np.asarray(np.linalg.lstsq(A, b, rcond=None)[0], dtype=np.float64)
    dist = max(float(np.linalg.norm((np.eye(3) - np.outer(d, d)) @ (x - p))) for p, d in lines)
    return x, dist


#: The wrist structure of a robot (``None``: no spherical wrist), in its kernel cache.
_WRIST: CacheSlot[_WristStructure | None] = CacheSlot("singularity.wrist")


def _wrist_structure(robot: Robot) -> _WristStructure | None:
    return robot.cache.get_or_build(_WRIST(), lambda: _detect_wrist(robot))


def _detect_wrist(robot: Robot) -> _WristStructure | None:
    result = None
    kinds = robot.joint_types()
    if robot.nv == 6 and robot.nq == 6 and all(k == "revolute" for k in kinds[3:]):
        rng = np.random.default_rng(1)
        ok = True
        for _ in range(3):
            q = rng.uniform(robot.lower, robot.upper)
            lines = _axis_lines(robot, q, [4, 5, 6])
            if any(abs(lines[i][1] @ lines[i + 1][1]) > 1 - 1e-9 for i in range(2)):
                ok = False  # consecutive wrist axes parallel: not a spherical wrist
            if _closest_point(lines)[1] > 1e-9:
                ok = False
        if ok:
            q = rng.uniform(robot.lower, robot.upper)
            elbow = shoulder = False
            if kinds[1] == kinds[2] == "revolute":
                (_, z2), (_, z3) = _axis_lines(robot, q, [2, 3])
                elbow = bool(np.linalg.norm(np.cross(z2, z3)) < 1e-9)
            if kinds[0] == kinds[1] == "revolute":
                (_, z1), (_, z2) = _axis_lines(robot, q, [1, 2])
                shoulder = bool(np.linalg.norm(np.cross(z1, z2)) > 1e-6)
            result = _WristStructure((1, 2, 3, 4, 5, 6), elbow, shoulder)
    return result


def has_spherical_wrist(robot: Robot) -> bool:
    """Whether the robot is a 6R-type arm whose last three axes meet in one point."""
    return _wrist_structure(robot) is not None


def wrist_centre(robot: Robot, q: ArrayLike) -> FloatArray:
    """The point where the wrist axes meet, in the base frame [m].

    Raises:
        InvalidInput: the robot has no spherical wrist.
    """
    if _wrist_structure(robot) is None:
        raise InvalidInput(f"{robot.name} has no spherical wrist")
    q = robot.check_q(q, limits="ignore")
    return _closest_point(_axis_lines(robot, q, [4, 5, 6]))[0]


def wrist_factors(robot: Robot, q: ArrayLike) -> dict[str, float]:
    """Signed distances to the named singularities (see the module docstring); ``{}`` if the
    robot has no spherical wrist."""
    structure = _wrist_structure(robot)
    if structure is None:
        return {}
    q = real_array(q, "q", (robot.nq,))
    lines = _axis_lines(robot, q, [1, 2, 3, 4, 5, 6])
    (p1, z1), (p2, z2), (p3, z3), (_, z4), (_, z5), (_, z6) = lines
    w = _closest_point(lines[3:])[0]
    factors = {"wrist": float(np.cross(z4, z6) @ z5)}
    if structure.elbow:
        offset = p3 - p2
        normal = np.cross(z2, offset - (offset @ z2) * z2)
        if np.linalg.norm(normal) > 1e-12:  # axes 2 and 3 distinct
            factors["elbow"] = float((w - p2) @ (normal / np.linalg.norm(normal)))
    if structure.shoulder:
        normal = np.cross(z1, z2)
        factors["shoulder"] = float((w - p1) @ (normal / np.linalg.norm(normal)))
    return factors
