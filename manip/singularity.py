"""Singularity measures, classification, ellipsoids and maps (REFERENCE chapter 5).

Every measure is taken in a **task space**: the rows of the ``"aligned"`` Jacobian (Craig's
``^0 J``) that the task keeps (:data:`~manip.kinematics.jacobians.TASK_ROWS`): ``full`` (vx, vy,
vz, ωx, ωy,
ωz), ``position``, ``orientation``, ``planar`` (vx, vy, ωz) or ``planar-position`` (vx, vy). By
default an arm whose motion stays in the base XY plane uses its plane (``planar-position`` with
two joints, ``planar`` with more: the 2R arm's singularity lives in its 2 × 2 positional
Jacobian), an arm with six or more joints uses ``full``, and any other arm ``position``. A task
with more rows than the arm has joints is singular everywhere; the measures still say how much.

Units: the singular values of a full Jacobian mix [m/rad] (linear rows) and [rad/rad]; the
translational and rotational parts are reported separately as well.

A configuration is **singular** in a task when the task Jacobian loses rank: its smallest
singular value is below ``tol`` (default :data:`SINGULAR_TOL`).

Classification (Craig ch. 5):

* ``boundary`` vs ``interior``: when the positional part loses a direction ``u``, the tip cannot
  move along ``u`` to first order. If the second-order change of ``u · p`` along the joint motions
  that do not move the tip (the Hessian restricted to the positional Jacobian's null space) is
  semi-definite and not zero, the tip can only leave to one side: the configuration lies on the
  boundary of the workspace (arm stretched out or folded back). Otherwise (indefinite, or zero: a
  whole family of motions keeps the tip still) the singular configuration is inside the
  workspace: joint axes line up. A loss of orientation only is ``interior``.
* Arms with a **spherical wrist** (the last three joints revolute, their axes meeting in one
  point, the wrist centre ``w``) also get named kinds, each with a signed distance in
  :attr:`Singularity.factors`:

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

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.kinematics.jacobians import TASK_ROWS, jacobian, poses_and_jacobians
from manip.model.robot import Robot
from manip.safety import quote, require_count, require_memory
from manip.safety.budget import format_count
from manip.spatial import FloatArray
from manip.validate import (
    choice,
    fits,
    grid_shape,
    integer,
    number,
    pair,
    positive,
    real_array,
    require_json,
)

#: Smallest singular value below which a task Jacobian counts as rank deficient.
SINGULAR_TOL = 1e-6
#: A named kind (wrist, elbow, shoulder) is listed when its factor's magnitude is below this.
KIND_TOL = 1e-6
#: Central-difference step [rad] / [m] for the second-order boundary test.
HESSIAN_STEP = 1e-5

MEASURES = ("sigma_min", "manipulability", "inverse_condition", "det")

#: Configurations per block of :func:`batch_measures` (poses, Jacobians and their SVDs).
MEASURE_CHUNK = 65536


def measure_bytes(points: float, robot: Robot, chunk: int = MEASURE_CHUNK) -> float:
    """Bytes of the measures at ``points`` configurations (:func:`batch_measures` with the
    configurations and the grids of a map): ≈ 100 + 8 nq per point, plus one block of poses,
    Jacobians and singular values, 8 (24 + 12 nv) per row (measured: 149 per point and 640 per
    block row for the PUMA 560, 149 and 739 for the Panda)."""
    rows = min(float(points), float(chunk))
    return float(points) * (100 + 8 * robot.nq) + rows * 8 * (24 + 12 * robot.nv)


# ---------------------------------------------------------------------- task spaces
def is_planar(robot: Robot, frame: str | None = None) -> bool:
    """Whether the frame moves in the base XY plane: no vz, ωx, ωy at random configurations."""
    key = ("manip.singularity.is_planar", frame or robot.tool_frame)
    if key not in robot.cache:
        rng = np.random.default_rng(0)
        lower = np.where(np.isfinite(robot.lower), robot.lower, -np.pi)
        upper = np.where(np.isfinite(robot.upper), robot.upper, np.pi)
        planar = True
        for _ in range(3):
            q = (
                pin.randomConfiguration(robot.model, lower, upper)
                if robot.nq != robot.nv
                else (rng.uniform(lower, upper))
            )
            J = jacobian(robot, q, frame)
            if np.abs(J[[2, 3, 4]]).max() > 1e-12:
                planar = False
                break
        robot.cache[key] = planar
    return bool(robot.cache[key])


def default_task(robot: Robot, frame: str | None = None) -> str:
    """The task space used when none is given (see the module docstring)."""
    if is_planar(robot, frame):
        return "planar-position" if robot.nv <= 2 else "planar"
    return "full" if robot.nv >= 6 else "position"


def _resolve_task(robot: Robot, task: str | None, frame: str | None) -> str:
    if task is None:
        return default_task(robot, frame)
    return choice(task, "task space", tuple(TASK_ROWS))


# ---------------------------------------------------------------------- measures
@dataclass(frozen=True)
class Measures:
    """Singular-value measures of one task Jacobian (``m × n``).

    Attributes:
        singular_values: Descending, ``min(m, n)`` of them.
        rank: Number of singular values ≥ ``tol``.
        sigma_min: Smallest singular value (0 when ``m > n``: some direction is always lost).
        sigma_max: Largest singular value.
        manipulability: Yoshikawa's ``√det(J Jᵀ)`` (the product of the singular values; 0 when
            ``m > n``).
        inverse_condition: ``σ_min / σ_max`` (0 at a singularity, 1 when isotropic).
        det: ``det J`` for a square Jacobian, else ``None``.
    """

    singular_values: list[float]
    rank: int
    sigma_min: float
    sigma_max: float
    manipulability: float
    inverse_condition: float
    det: float | None


def measures_of(J: ArrayLike, tol: float = SINGULAR_TOL) -> Measures:
    """:class:`Measures` of a Jacobian (any ``m × n`` shape).

    Raises:
        InvalidInput: ``J`` not a finite real matrix, or ``tol`` not positive.
    """
    J = real_array(J, "J", (None, None))
    tol = positive(tol, "tol")
    m, n = J.shape
    s = np.linalg.svd(J, compute_uv=False) if J.size else np.zeros(0)
    smax = float(s[0]) if s.size else 0.0
    smin = float(s[-1]) if (s.size and m <= n) else 0.0
    manip = float(np.prod(s)) if m <= n else 0.0
    return Measures(
        singular_values=[float(v) for v in s],
        rank=int(np.sum(s >= tol)),
        sigma_min=smin,
        sigma_max=smax,
        manipulability=manip,
        inverse_condition=smin / smax if smax > 0 else 0.0,
        det=float(np.linalg.det(J)) if m == n else None,
    )


@dataclass(frozen=True)
class Singularity:
    """Everything about one configuration's (near-)singularity in one task space.

    Attributes:
        robot: Robot name.
        frame: Frame analysed.
        q: The configuration.
        task: Task space name.
        measures: :class:`Measures` of the task Jacobian.
        translation: Measures of the positional rows of the task (``None`` if it has none).
        rotation: Measures of the orientation rows (``None`` if none).
        singular: Whether the task Jacobian has lost rank (``sigma_min < tol``).
        kinds: ``boundary`` or ``interior`` when singular, plus named kinds (``wrist``,
            ``elbow``, ``shoulder``) whose factor is below ``kind_tol``.
        factors: Signed distances to the named singularities (empty without a spherical wrist).
        lost_directions: Unit task-space directions the tip cannot move along (columns of U for
            the vanishing singular values, plus the ``m − n`` a short Jacobian never reaches),
            as lists in task coordinates.
        null_motions: Unit joint-velocity directions that move the frame not at all in the
            task (a basis of the null space).
        tol: The rank tolerance used.
    """

    robot: str
    frame: str
    q: list[float]
    task: str
    measures: Measures
    translation: Measures | None
    rotation: Measures | None
    singular: bool
    kinds: list[str]
    factors: dict[str, float]
    lost_directions: list[list[float]]
    null_motions: list[list[float]]
    tol: float

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict (the ``manip singularity --json`` shape, flattened measures)."""
        out = asdict(self)
        m = out.pop("measures")
        out.update(m)
        return out


def _task_parts(task: str) -> tuple[tuple[int, ...], tuple[int, ...]]:
    rows = TASK_ROWS[task]
    return tuple(r for r in rows if r < 3), tuple(r for r in rows if r >= 3)


def analyse(
    robot: Robot,
    q: ArrayLike,
    *,
    task: str | None = None,
    frame: str | None = None,
    tol: float = SINGULAR_TOL,
    kind_tol: float = KIND_TOL,
) -> Singularity:
    """Measures, rank, lost directions, null motions and the kind of singularity at q.

    Args:
        robot: The robot.
        q: Configuration.
        task: Task space (default :func:`default_task`).
        frame: Frame name; the tool frame by default.
        tol: Rank tolerance on singular values.
        kind_tol: Threshold on the named kinds' factors [m] / [-].

    Returns:
        The :class:`Singularity` report.
    """
    tol, kind_tol = positive(tol, "tol"), positive(kind_tol, "kind_tol")
    task = _resolve_task(robot, task, frame)
    frame_name = frame or robot.tool_frame
    q = robot.check_q(q, limits="ignore")
    J_full = jacobian(robot, q, frame)
    rows = list(TASK_ROWS[task])
    J = J_full[rows]
    m, n = J.shape
    U, s, Vt = np.linalg.svd(J)
    measures = measures_of(J, tol)
    lin, ang = _task_parts(task)
    translation = measures_of(J_full[list(lin)], tol) if lin else None
    rotation = measures_of(J_full[list(ang)], tol) if ang else None
    k = min(m, n)
    lost = [U[:, i] for i in range(k) if s[i] < tol] + [U[:, i] for i in range(k, m)]
    null = [Vt[i] for i in range(k) if s[i] < tol] + [Vt[i] for i in range(k, n)]
    singular = measures.rank < m
    kinds: list[str] = []
    factors = wrist_factors(robot, q)
    if singular:
        kinds.append(_boundary_or_interior(robot, q, frame, lin, tol))
        kinds += [name for name, value in factors.items() if abs(value) < kind_tol]
    return Singularity(
        robot=robot.name,
        frame=frame_name,
        q=[float(v) for v in q],
        task=task,
        measures=measures,
        translation=translation,
        rotation=rotation,
        singular=singular,
        kinds=kinds,
        factors=factors,
        lost_directions=[[float(v) for v in u] for u in lost],
        null_motions=[[float(v) for v in u] for u in null],
        tol=tol,
    )


def _boundary_or_interior(
    robot: Robot, q: FloatArray, frame: str | None, lin: tuple[int, ...], tol: float
) -> str:
    """Second-order test of the module docstring; ``interior`` unless the position is lost."""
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
    x = np.linalg.lstsq(A, b, rcond=None)[0]
    dist = max(float(np.linalg.norm((np.eye(3) - np.outer(d, d)) @ (x - p))) for p, d in lines)
    return x, dist


def _wrist_structure(robot: Robot) -> _WristStructure | None:
    key = "manip.singularity.wrist"
    if key in robot.cache:
        return robot.cache[key]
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
    robot.cache[key] = result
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


# ---------------------------------------------------------------------- ellipsoids
@dataclass(frozen=True)
class Ellipsoid:
    """A manipulability ellipsoid in task space.

    Attributes:
        kind: ``"velocity"`` (task velocities from unit joint velocities ``‖q̇‖ ≤ 1``: radii σ_i)
            or ``"force"`` (task forces from unit torques ``‖τ‖ ≤ 1``: radii 1/σ_i, ``inf`` along
            lost directions).
        task: Task space.
        axes: Unit principal axes, as columns (task coordinates).
        radii: Semi-axis lengths, one per column of ``axes``.
    """

    kind: str
    task: str
    axes: FloatArray
    radii: FloatArray


def ellipsoids(
    robot: Robot,
    q: ArrayLike,
    *,
    task: str | None = None,
    frame: str | None = None,
    tol: float = SINGULAR_TOL,
) -> tuple[Ellipsoid, Ellipsoid]:
    """Velocity and force manipulability ellipsoids ``(velocity, force)`` at q.

    A singular value below ``tol`` gives an infinite force radius (the structure holds any
    force along that direction)."""
    tol = positive(tol, "tol")
    task = _resolve_task(robot, task, frame)
    J = jacobian(robot, q, frame)[list(TASK_ROWS[task])]
    U, s, _ = np.linalg.svd(J)
    radii = np.zeros(J.shape[0])
    radii[: s.size] = s
    with np.errstate(divide="ignore"):
        force = np.where(radii >= tol, 1.0 / np.where(radii >= tol, radii, 1.0), np.inf)
    return Ellipsoid("velocity", task, U, radii), Ellipsoid("force", task, U, force)


# ---------------------------------------------------------------------- batch measures
def batch_measures(
    robot: Robot,
    Q: ArrayLike,
    *,
    task: str | None = None,
    frame: str | None = None,
    chunk: int = MEASURE_CHUNK,
) -> dict[str, FloatArray]:
    """Measures at N configurations: ``sigma_min``, ``sigma_max``, ``manipulability``,
    ``inverse_condition`` and, for a square task Jacobian, the signed ``det``; arrays of length
    N.

    Args:
        robot: The robot.
        Q: Configurations ``(N, nq)`` (or one, ``(nq,)``).
        task: Task space (default :func:`default_task`).
        frame: Frame name; the tool frame by default.
        chunk: Configurations per block of poses and Jacobians.

    Raises:
        InvalidInput: ``Q`` not real configurations of the robot's width, a bad ``chunk``.
        ResourceLimitExceeded: the arrays (:func:`measure_bytes`) over the memory limit.
    """
    task = _resolve_task(robot, task, frame)
    rows = list(TASK_ROWS[task])
    Q = real_array(Q, "Q (configurations)")
    chunk = integer(chunk, "chunk")
    if Q.ndim not in (1, 2) or Q.shape[-1] != robot.nq:
        raise InvalidInput(f"Q must have shape (N, {robot.nq}) or ({robot.nq},), got {Q.shape}")
    n = Q.shape[0] if Q.ndim == 2 else 1
    nbytes = measure_bytes(n, robot, chunk)
    if not fits(nbytes=nbytes):  # (called per point by the searches: no message unless needed)
        require_memory(nbytes, f"the measures at {n:,} configurations")
    m, nv = len(rows), robot.nv
    out = {
        key: np.empty(n)
        for key in ("sigma_min", "sigma_max", "manipulability", "inverse_condition")
    }
    if m == nv:
        out["det"] = np.empty(n)
    for start in range(0, n, chunk):
        stop = min(start + chunk, n)
        _, J = poses_and_jacobians(robot, Q[start:stop] if Q.ndim == 2 else Q, frame)
        J = J[:, rows]
        s = np.linalg.svd(J, compute_uv=False)
        if m <= nv:
            smin = s[:, -1]
            manip = np.prod(s, axis=1)
        else:
            smin = np.zeros(stop - start)
            manip = np.zeros(stop - start)
        smax = s[:, 0]
        out["sigma_min"][start:stop] = smin
        out["sigma_max"][start:stop] = smax
        out["manipulability"][start:stop] = manip
        out["inverse_condition"][start:stop] = np.divide(
            smin, smax, out=np.zeros_like(smin), where=smax > 0
        )
        if m == nv:
            out["det"][start:stop] = np.linalg.det(J)
    return out


# ---------------------------------------------------------------------- maps
@dataclass
class SingularityMap:
    """Measures over a grid of two joints, with the singular set located exactly.

    Attributes:
        robot: Robot name.
        frame: Frame analysed.
        task: Task space.
        joints: The two joint indices (0-based, in configuration order) on the axes.
        joint_names: Their names.
        q_fixed: The configuration the other joints are held at.
        x: Grid values of the first joint (length ``nx``) [rad] / [m].
        y: Grid values of the second joint (length ``ny``).
        values: Measure name → ``(ny, nx)`` array (row k is ``y[k]``).
        curves: The singular set as polylines, each ``(K, 2)`` of ``(x, y)`` points located by
            bisection of ``det J`` to ``bisection_tol`` (square task Jacobians).
        points: Isolated singular configurations ``(x, y)`` of a non-square task, located by
            minimising ``σ_min`` from the grid's local minima.
        everywhere_singular: The fixed joints make the arm singular on the whole map (e.g. the
            PUMA with θ5 = 0): there is no singular set to trace.
        bisection_tol: Interval width the crossings are bisected to [rad] / [m].
        tol: Rank tolerance.
    """

    robot: str
    frame: str
    task: str
    joints: tuple[int, int]
    joint_names: tuple[str, str]
    q_fixed: FloatArray
    x: FloatArray
    y: FloatArray
    values: dict[str, FloatArray]
    curves: list[FloatArray] = field(default_factory=list)
    points: list[FloatArray] = field(default_factory=list)
    bisection_tol: float = 1e-12
    tol: float = SINGULAR_TOL
    everywhere_singular: bool = False

    def to_dict(self, include_values: bool = True) -> dict[str, Any]:
        """JSON-ready dict (arrays as nested lists).

        Raises:
            ResourceLimitExceeded: with ``include_values``, when the lists of the maps (≈ 152
                bytes per number on their way to JSON) exceed the memory limit.
        """
        if include_values:
            size = sum(v.size for v in self.values.values())
            require_json(size, f"the {len(self.values)} maps of {self.x.size}×{self.y.size} points")
        out: dict[str, Any] = {
            "robot": self.robot,
            "frame": self.frame,
            "task": self.task,
            "joints": list(self.joints),
            "joint_names": list(self.joint_names),
            "q_fixed": self.q_fixed.tolist(),
            "x": self.x.tolist(),
            "y": self.y.tolist(),
            "curves": [c.tolist() for c in self.curves],
            "points": [p.tolist() for p in self.points],
            "bisection_tol": self.bisection_tol,
            "tol": self.tol,
            "everywhere_singular": self.everywhere_singular,
        }
        if include_values:
            out["values"] = {k: v.tolist() for k, v in self.values.items()}
        return out

    def save_json(self, path: str | Path) -> None:
        """Write :meth:`to_dict` as JSON."""
        Path(path).write_text(json.dumps(self.to_dict(), allow_nan=False) + "\n", encoding="utf-8")

    def save_png(self, path: str | Path, measure: str = "inverse_condition") -> None:
        """Heat map of a measure with the singular curves and points drawn (matplotlib)."""
        from manip.render.figures import singularity_map_figure

        fig = singularity_map_figure(self, measure)
        fig.savefig(path, dpi=110)
        import matplotlib.pyplot as plt

        plt.close(fig)


def _grid_range(robot: Robot, joint: int, span: tuple[float, float] | None) -> tuple[float, float]:
    if span is not None:
        lo, hi = _span(span, joint)
        if not lo < hi:
            raise InvalidInput(f"range of joint {joint + 1} must be finite with lower < upper")
        return lo, hi
    lo, hi = float(robot.lower[joint]), float(robot.upper[joint])
    kind = robot.joint_types()[joint]
    if kind == "revolute":
        lo, hi = max(lo, -math.pi), min(hi, math.pi)
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise InvalidInput(f"joint {joint + 1} has no finite limits: give a range")
    return lo, hi


def _span(span: Any, joint: int) -> tuple[float, float]:
    """``(lower, upper)`` of a range given for a map axis: two finite numbers."""
    values = real_array(span, f"range of joint {joint + 1}", finite=False).reshape(-1)
    if values.size != 2 or not np.all(np.isfinite(values)):
        raise InvalidInput(
            f"range of joint {joint + 1} must be finite with lower < upper, got {quote(span)}"
        )
    return float(values[0]), float(values[1])


def singularity_map(
    robot: Robot,
    joints: tuple[int, int],
    *,
    resolution: int | tuple[int, int] = 200,
    q_fixed: ArrayLike | None = None,
    ranges: tuple[tuple[float, float] | None, tuple[float, float] | None] = (None, None),
    task: str | None = None,
    frame: str | None = None,
    tol: float = SINGULAR_TOL,
    bisection_tol: float = 1e-12,
) -> SingularityMap:
    """Measures over a grid of two joints and the singular set on it.

    Args:
        robot: The robot (joints with one coordinate each).
        joints: Two distinct joint indices, 0-based (``(1, 2)`` = θ2 and θ3).
        resolution: Grid points per axis (one number or ``(nx, ny)``), ≥ 3.
        q_fixed: Configuration of the other joints (default: ``zero`` clipped into the limits).
        ranges: ``(lower, upper)`` per axis; default the joint limits, revolute ones clipped
            to [−π, π].
        task: Task space (default :func:`default_task`).
        frame: Frame name; the tool frame by default.
        tol: Rank tolerance (for the isolated points of non-square tasks).
        bisection_tol: Width to which each crossing of ``det J = 0`` is bisected.

    Returns:
        The :class:`SingularityMap`.

    Raises:
        InvalidInput: bad joints, resolution, ranges, task, tolerances or ``q_fixed``.
        ResourceLimitExceeded: more grid points than the sample limit, or arrays
            (:func:`measure_bytes` of the grid, 16 bytes per point more for the grids of the
            two joints) over the memory limit.
    """
    if robot.nq != robot.nv:
        raise InvalidInput("singularity maps need joints with one coordinate each")
    task = _resolve_task(robot, task, frame)
    i, j = _joint_pair(robot, joints)
    nx, ny = grid_shape(resolution, "resolution", minimum=3)
    tol, bisection_tol = positive(tol, "tol"), positive(bisection_tol, "bisection_tol")
    _check_map(robot, nx, ny)
    if q_fixed is None:
        q_fixed = np.clip(np.zeros(robot.nq), robot.lower, robot.upper)
    q_fixed = robot.check_q(q_fixed, limits="ignore")
    rx, ry = (None, None) if ranges is None else pair(ranges, "ranges (x range, y range)")
    (x0, x1), (y0, y1) = _grid_range(robot, i, rx), _grid_range(robot, j, ry)
    x, y = np.linspace(x0, x1, nx), np.linspace(y0, y1, ny)
    X, Y = np.meshgrid(x, y)  # (ny, nx)
    Q = np.repeat(q_fixed[None, :], nx * ny, axis=0)
    Q[:, i], Q[:, j] = X.ravel(), Y.ravel()
    values = {
        k: v.reshape(ny, nx) for k, v in batch_measures(robot, Q, task=task, frame=frame).items()
    }
    result = SingularityMap(
        robot=robot.name,
        frame=frame or robot.tool_frame,
        task=task,
        joints=(i, j),
        joint_names=(robot.joint_names[i], robot.joint_names[j]),
        q_fixed=q_fixed,
        x=x,
        y=y,
        values=values,
        bisection_tol=bisection_tol,
        tol=tol,
    )
    if "det" in values:
        result.curves = _zero_curves(robot, result, bisection_tol)
    else:
        result.points = _minimum_points(robot, result, tol)
    return result


def _joint_pair(robot: Robot, joints: Any) -> tuple[int, int]:
    """Two different joint indices (0-based) of the robot, or :class:`InvalidInput`."""
    try:
        i, j = (integer(v, "joint index", minimum=0) for v in joints)
    except (TypeError, ValueError, InvalidInput):
        raise InvalidInput(f"joints must be two joint indices, got {quote(joints)}") from None
    if i == j or not (i < robot.nv and j < robot.nv):
        raise InvalidInput(
            f"joints must be two different indices in 0…{robot.nv - 1} (1…{robot.nv} on the "
            f"command line), got {quote(joints)}"
        )
    return i, j


def _check_map(robot: Robot, nx: int, ny: int) -> None:
    """Refuse a map of ``nx × ny`` points over the sample limit (each is a pose, a Jacobian and
    an SVD) or the memory limit."""
    points = float(nx) * float(ny)
    what = f"a {nx:,}×{ny:,} singularity map"
    require_count(points, f"grid points ({what})")
    require_memory(measure_bytes(points, robot) + 16 * points, what)


def _grid_configurations(smap: SingularityMap, xy: FloatArray) -> FloatArray:
    Q = np.repeat(smap.q_fixed[None, :], len(xy), axis=0)
    Q[:, smap.joints[0]], Q[:, smap.joints[1]] = xy[:, 0], xy[:, 1]
    return Q


def _det_at(robot: Robot, smap: SingularityMap, xy: FloatArray) -> FloatArray:
    """``det J_task`` at map points ``xy`` (``(K, 2)``), one batch evaluation."""
    _, J = poses_and_jacobians(robot, _grid_configurations(smap, xy), smap.frame)
    return np.linalg.det(J[:, list(TASK_ROWS[smap.task])])


def _sigma_min_at(robot: Robot, smap: SingularityMap, xy: FloatArray) -> FloatArray:
    Q = _grid_configurations(smap, xy)
    return batch_measures(robot, Q, task=smap.task, frame=smap.frame)["sigma_min"]


def _bisect(
    robot: Robot, smap: SingularityMap, a: FloatArray, b: FloatArray, tol: float, floor: float
) -> FloatArray:
    """Vectorised bisection of det J along segments a→b whose ends have opposite signs (or 0);
    at the ends ``|det| ≤ floor`` counts as 0, as on the grid."""
    if len(a) == 0:
        return a.copy()

    def det(xy: FloatArray) -> FloatArray:
        d = _det_at(robot, smap, xy)
        return np.where(np.abs(d) <= floor, 0.0, d)

    fa, fb = det(a), det(b)  # ends at the noise floor are the roots themselves
    a, b = a.copy(), b.copy()
    at_a, at_b = fa == 0, (fb == 0) & (fa != 0)
    width = float(np.linalg.norm(b - a, axis=1).max())
    steps = min(80.0, float(np.ceil(np.log2(max(width, tol) / tol))) + 1)  # (a tiny tol: ∞)
    for _ in range(int(steps)):
        mid = 0.5 * (a + b)
        fm = _det_at(robot, smap, mid)  # inside, the sign alone decides (to rounding)
        left = (np.sign(fm) == np.sign(fa)) & (fa != 0)
        a = np.where(left[:, None], mid, a)
        fa = np.where(left, fm, fa)
        b = np.where(left[:, None], b, mid)
    root = 0.5 * (a + b)
    root[at_a] = a[at_a]
    root[at_b] = b[at_b]
    return root


def _zero_curves(robot: Robot, smap: SingularityMap, tol: float) -> list[FloatArray]:
    """Polylines of det J = 0: marching squares (contourpy) on the grid, every vertex then
    bisected on its grid edge, plus grid lines along which det vanishes at every node (e.g.
    θ2 = ±π on the map's edge). |det J| below 1e-14 of its natural scale counts as exactly 0."""
    import contourpy

    x, y = smap.x, smap.y
    D = smap.values["det"]
    m = len(TASK_ROWS[smap.task])
    natural = float(smap.values["sigma_max"].max()) ** m
    floor = 1e-14 * max(float(np.abs(D).max()), natural)
    if np.all(smap.values["sigma_min"] < smap.tol) or np.all(np.abs(D) <= floor):
        smap.everywhere_singular = True
        return []
    D0 = np.where(np.abs(D) <= floor, 0.0, D)
    gen = contourpy.contour_generator(x, y, D0, line_type=contourpy.LineType.Separate)
    lines = [np.asarray(seg, dtype=float) for seg in gen.lines(0.0) if len(seg) >= 2]
    dx, dy = x[1] - x[0], y[1] - y[0]
    starts, ends, sizes = [], [], []
    for line in lines:
        # Each vertex lies on a grid edge: vertical (x on the grid) or horizontal (y on it).
        ix = np.clip(np.round((line[:, 0] - x[0]) / dx).astype(int), 0, len(x) - 1)
        iy = np.clip(np.round((line[:, 1] - y[0]) / dy).astype(int), 0, len(y) - 1)
        kx = np.clip(np.floor((line[:, 0] - x[0]) / dx).astype(int), 0, len(x) - 2)
        ky = np.clip(np.floor((line[:, 1] - y[0]) / dy).astype(int), 0, len(y) - 2)
        on_x = np.abs(line[:, 0] - x[ix]) <= 1e-9 * abs(dx)
        a, b = line.copy(), line.copy()
        a[on_x, 0] = b[on_x, 0] = x[ix[on_x]]
        a[on_x, 1], b[on_x, 1] = y[ky[on_x]], y[ky[on_x] + 1]
        off = ~on_x
        a[off, 1] = b[off, 1] = y[iy[off]]
        a[off, 0], b[off, 0] = x[kx[off]], x[kx[off] + 1]
        starts.append(a)
        ends.append(b)
        sizes.append(len(line))
    curves: list[FloatArray] = []
    if lines:
        roots = _bisect(robot, smap, np.vstack(starts), np.vstack(ends), tol, floor)
        curves = np.split(roots, np.cumsum(sizes)[:-1])
    for k in range(len(y)):  # rows of zeros: y = y[k]
        if np.all(D0[k] == 0.0) and not _covered(curves, None, y[k]):
            curves.append(np.column_stack([x, np.full_like(x, y[k])]))
    for k in range(len(x)):  # columns of zeros: x = x[k]
        if np.all(D0[:, k] == 0.0) and not _covered(curves, x[k], None):
            curves.append(np.column_stack([np.full_like(y, x[k]), y]))
    return curves


def _covered(curves: list[FloatArray], xv: float | None, yv: float | None) -> bool:
    for c in curves:
        values = c[:, 1] if yv is not None else c[:, 0]
        target = yv if yv is not None else xv
        if np.all(np.abs(values - target) < 1e-9):
            return True
    return False


def _minimum_points(robot: Robot, smap: SingularityMap, tol: float) -> list[FloatArray]:
    """Local minima of σ_min on the grid, refined by Nelder–Mead; kept if σ_min < tol."""
    from scipy.optimize import minimize

    S = smap.values["sigma_min"]
    ny, nx = S.shape
    points = []
    threshold = max(tol, 0.05 * float(S.max()))
    for r in range(1, ny - 1):
        for c in range(1, nx - 1):
            v = S[r, c]
            if v > threshold or v > S[r - 1 : r + 2, c - 1 : c + 2].min():
                continue
            res = minimize(
                lambda xy: float(_sigma_min_at(robot, smap, np.asarray(xy)[None, :])[0]),
                [smap.x[c], smap.y[r]],
                method="Nelder-Mead",
                options={"xatol": 1e-10, "fatol": 1e-14, "maxiter": 400},
            )
            if res.fun < tol and not any(np.linalg.norm(res.x - p) < 1e-6 for p in points):
                points.append(np.asarray(res.x, dtype=float))
    return points


# ---------------------------------------------------------------------- whole joint space
@dataclass
class Distribution:
    """Measures over configurations sampled uniformly inside the joint limits.

    Attributes:
        robot: Robot name.
        task: Task space.
        samples: Number of configurations.
        seed: Seed of the sampler.
        near_tol: Inverse-condition threshold of "near a singularity".
        fraction_near: Fraction of samples whose inverse condition is below ``near_tol``.
        percentiles: Measure → ``{p: value}`` for p in 0, 1, 5, 25, 50, 75, 95, 99, 100.
        histograms: Measure → ``(counts, bin_edges)`` (50 bins).
    """

    robot: str
    task: str
    samples: int
    seed: int
    near_tol: float
    fraction_near: float
    percentiles: dict[str, dict[str, float]]
    histograms: dict[str, tuple[list[int], list[float]]]

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


PERCENTILES = (0, 1, 5, 25, 50, 75, 95, 99, 100)


def distribution(
    robot: Robot,
    samples: int = 100_000,
    *,
    seed: int = 0,
    task: str | None = None,
    frame: str | None = None,
    near_tol: float = 0.01,
) -> Distribution:
    """Distribution of the measures over the joint space (uniform inside the limits).

    Args:
        robot: The robot (finite limits needed; revolute limits wider than ±π are used as is).
        samples: Number of configurations.
        seed: Seed of ``numpy.random.default_rng``.
        task: Task space.
        frame: Frame name.
        near_tol: A sample is "near a singularity" when its inverse condition is below this.

    Raises:
        InvalidInput: bad ``samples``, ``seed``, ``near_tol`` or task, or a joint without
            finite limits.
        ResourceLimitExceeded: ``samples`` over the sample limit, or their arrays
            (:func:`measure_bytes`, 8 bytes per sample more for the percentiles' sorted copy)
            over the memory limit.
    """
    samples = integer(samples, "samples")
    seed = integer(seed, "seed", minimum=0)
    near_tol = number(near_tol, "near_tol", minimum=0.0)
    require_count(samples, "configurations of the singularity distribution")
    require_memory(
        measure_bytes(samples, robot) + 8.0 * samples,
        f"a singularity distribution over {format_count(samples)} configurations",
    )
    lower, upper = robot.lower, robot.upper
    if robot.nq != robot.nv or not (np.all(np.isfinite(lower)) and np.all(np.isfinite(upper))):
        raise InvalidInput("sampling the joint space needs finite limits on one-coordinate joints")
    task = _resolve_task(robot, task, frame)
    rng = np.random.default_rng(seed)
    Q = rng.uniform(lower, upper, size=(samples, robot.nq))
    values = batch_measures(robot, Q, task=task, frame=frame)
    percentiles = {
        k: {str(p): float(v) for p, v in zip(PERCENTILES, np.percentile(a, PERCENTILES))}
        for k, a in values.items()
    }
    histograms = {}
    for k, a in values.items():
        counts, edges = np.histogram(a, bins=50, range=_histogram_range(a))
        histograms[k] = ([int(c) for c in counts], [float(e) for e in edges])
    return Distribution(
        robot=robot.name,
        task=task,
        samples=samples,
        seed=seed,
        near_tol=near_tol,
        fraction_near=float(np.mean(values["inverse_condition"] < near_tol)),
        percentiles=percentiles,
        histograms=histograms,
    )


#: SLSQP iterations per start of :func:`nearest_singularity`.
NEAREST_ITERATIONS = 200


@dataclass(frozen=True)
class NearestSingularity:
    """The nearest singular configuration found from a start configuration.

    Attributes:
        q_start: Where the search started.
        q: The singular configuration found (inside the joint limits).
        distance: ``‖q − q_start‖`` [rad] / [m] (mixed units for mixed joints).
        report: :func:`analyse` at ``q``.
        success: Whether ``q`` is singular to ``tol``.
    """

    q_start: list[float]
    q: list[float]
    distance: float
    report: Singularity
    success: bool


def _histogram_range(values: FloatArray) -> tuple[float, float]:
    """The values' range, widened where it is too narrow for 50 bins of distinct floats (a
    measure that is the same, up to rounding, everywhere: a degenerate or planar arm)."""
    lo, hi = float(np.min(values)), float(np.max(values))
    pad = max(1e-12, 1e-9 * max(abs(lo), abs(hi)))
    if hi - lo < 50 * pad:
        return lo - 25 * pad, hi + 25 * pad
    return lo, hi


def nearest_singularity(
    robot: Robot,
    q: ArrayLike,
    *,
    task: str | None = None,
    frame: str | None = None,
    tol: float = SINGULAR_TOL,
    restarts: int = 8,
    seed: int = 0,
) -> NearestSingularity:
    """Search the singular configuration closest (in joint space) to q.

    Minimises ``‖q' − q‖²`` subject to ``det J_task(q') = 0`` (square task) or
    ``σ_min(J_task(q')) = 0`` with SLSQP inside the joint limits, from q and from ``restarts``
    perturbed starts; the closest singular result wins. It is a local search: "nearest found".

    Raises:
        InvalidInput: bad ``q``, task, ``tol``, ``restarts`` or ``seed``.
        ResourceLimitExceeded: the Jacobian evaluations of the searches (``(restarts + 1) ×``
            :data:`NEAREST_ITERATIONS` ``× (nv + 2)``: SLSQP differentiates the constraint
            numerically) over the sample limit.
    """
    from scipy.optimize import minimize

    task = _resolve_task(robot, task, frame)
    tol = positive(tol, "tol")
    restarts = integer(restarts, "restarts", minimum=0)
    seed = integer(seed, "seed", minimum=0)
    require_count(
        (restarts + 1.0) * NEAREST_ITERATIONS * (robot.nv + 2),
        f"Jacobian evaluations ({restarts:,} restarts of the nearest-singularity search)",
    )
    q0 = robot.check_q(q, limits="ignore")
    rows = list(TASK_ROWS[task])
    square = len(rows) == robot.nv
    lower = np.where(np.isfinite(robot.lower), robot.lower, -1e3)
    upper = np.where(np.isfinite(robot.upper), robot.upper, 1e3)
    scale = max(float(np.linalg.svd(jacobian(robot, q0, frame)[rows], compute_uv=False)[0]), 1e-9)

    def g(x: FloatArray) -> float:
        J = jacobian(robot, x, frame)[rows]
        if square:
            return float(np.linalg.det(J)) / scale ** len(rows)
        return float(np.linalg.svd(J, compute_uv=False)[-1]) / scale

    rng = np.random.default_rng(seed)
    starts = [np.clip(q0, lower, upper)]
    for _ in range(restarts):
        starts.append(np.clip(q0 + rng.normal(scale=0.3, size=q0.size), lower, upper))
    best: tuple[float, FloatArray] | None = None
    for x0 in starts:
        res = minimize(
            lambda x: float(np.sum((x - q0) ** 2)),
            x0,
            jac=lambda x: 2 * (x - q0),
            method="SLSQP",
            bounds=list(zip(lower, upper)),
            constraints=[{"type": "eq", "fun": g}],
            options={"ftol": 1e-14, "maxiter": NEAREST_ITERATIONS},
        )
        x = np.clip(res.x, lower, upper)
        if measures_of(jacobian(robot, x, frame)[rows], tol).rank < len(rows):
            d = float(np.linalg.norm(x - q0))
            if best is None or d < best[0]:
                best = (d, x)
    if best is None:
        x = starts[0]
        return NearestSingularity(
            [float(v) for v in q0],
            [float(v) for v in x],
            0.0,
            analyse(robot, x, task=task, frame=frame, tol=tol),
            False,
        )
    d, x = best
    return NearestSingularity(
        [float(v) for v in q0],
        [float(v) for v in x],
        d,
        analyse(robot, x, task=task, frame=frame, tol=tol),
        True,
    )
