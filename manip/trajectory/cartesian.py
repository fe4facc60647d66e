"""Cartesian trajectories: a tool path (:mod:`manip.trajectory.paths`) turned into joint motion.

:func:`cartesian_trajectory` times the path parameter ``s`` (trapezoidal or quintic, with a
Cartesian speed and acceleration, or a duration), solves the path IK (:func:`manip.ik.solve_path`,
warm-started, tolerances 1e-12 m / 1e-12 rad, far tighter than the 1e-6 default) at knots along
``s``, and interpolates the joint path between them. It reports Craig's geometric problems with
Cartesian paths (Craig, *Introduction to Robotics*, §7.5) instead of returning a motion that does
not follow the path:

1. ``"unreachable"``: intermediate poses out of reach although start and goal are reachable
   (a 2R arm with ``l1 > l2`` whose line crosses the hole of its annular workspace).
   ``"joint-limit"``: poses reachable only outside the joint limits.
2. ``"joint-rate"``: joint velocities (accelerations, jerks) beyond :class:`Limits` near a
   singularity, where the tool speed asks for unbounded joint rates; ``"singularity"``: the path
   passes within ``singular_tol`` (smallest singular value of the task Jacobian) of a singular
   configuration. The manipulability dip is reported either way.
3. ``"branch-change"``: start and goal reachable in different IK solutions: the start's solution
   cannot continue (it runs into a joint limit while another solution reaches the pose), or the
   joints jump between neighbouring knots.

**The joint path.** Knots are spaced ``step`` along ``s`` (5 mm, or 0.01 rad for a rotation in
place) plus the path's breakpoints. At each knot ``q'(s) = J⁺ x'(s)`` and
``q''(s) = J⁺ (x''(s) − J̇ q')`` (Pinocchio's ``getFrameJacobianTimeVariation`` with velocity
``q'``; rows of the task: position only or the full pose; one-sided at a path breakpoint, where
``x''`` jumps) and each segment is the quintic Hermite polynomial in ``s`` through ``q, q', q''``
at its ends. A segment whose midpoint misses the commanded pose by more than ``tolerance`` is
split (IK at its midpoint, warm-started from the interpolant) up to ``max_refine`` times; a
segment that still fails with the joints jumping by more than ``max_step`` is a branch change.
The joint trajectory is the :class:`~manip.trajectory.base.TimeParameterized` composition
``q(s(t))``: exact chain rule, rest to rest.

Measured (PUMA 560 from ``qn``, a 0.269 m line turning 0.64 rad, compiled IK kernel, one core):
with 5 mm knots (55) every knot is on its commanded pose to 9.8e-13 m and 1.4e-13 rad, and the
interpolated joint motion, sampled at 20 001 times, stays within 9.4e-13 m of the line (1 cm
knots: 9.8e-13 m; 2 cm: 1.4e-12 m; 5 cm: 1.7e-10 m after the refinement added 4 knots). The path
IK costs ≈ 0.08 ms per knot, the whole call ≈ 17 ms. A cubic Hermite through the same knots
(velocities only) was measured at 3e-11 m between 5 mm knots and 6e-9 m between 2 cm knots,
hence the quintic.

**Never garbage.** A knot that cannot be solved (or a branch jump) ends the usable motion: the
result's :attr:`CartesianTrajectory.trajectory` is ``None`` and
:attr:`CartesianTrajectory.partial` holds the motion up to the last good knot before the first
failure (for inspection: it does not end at rest and must not be executed as is). Problems that
do not break the geometry (joint rates, a singularity) keep the complete trajectory and mark the
result failed. ``strict=True`` raises :class:`CartesianPathError` with the first problem.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.errors import CartesianPathError, InvalidInput
from manip.model.robot import Robot
from manip.safety import quote, require_count, require_memory
from manip.safety.budget import format_count
from manip.spatial import FloatArray
from manip.trajectory.base import (
    LIMIT_SLACK,
    LimitCheck,
    Limits,
    PiecewisePolynomial,
    TimeParameterized,
    Trajectory,
    finite_count,
    positive,
    positive_duration,
)
from manip.trajectory.paths import CartesianPath, LinePath, rotation_angles
from manip.validate import choice, integer, real_array

__all__ = [
    "PROBLEM_KINDS",
    "PROFILES",
    "CartesianPathError",
    "CartesianProblem",
    "CartesianTrajectory",
    "PathDeviation",
    "cartesian_trajectory",
    "line_trajectory",
    "path_timing",
]

#: Kinds of :class:`CartesianProblem`.
PROBLEM_KINDS = ("unreachable", "joint-limit", "joint-rate", "singularity", "branch-change")
#: Timing laws of the path parameter.
PROFILES = ("trapezoidal", "quintic")

#: Default Cartesian speed [m/s] and acceleration [m/s²] of the tool origin.
DEFAULT_SPEED = 0.25
DEFAULT_ACCELERATION = 1.0
#: Default angular speed [rad/s] and acceleration [rad/s²] of the tool.
DEFAULT_ANGULAR_SPEED = 1.0
DEFAULT_ANGULAR_ACCELERATION = 4.0
#: Default knot spacing along s: [m], or [rad] for a rotation in place.
DEFAULT_STEP = 0.005
DEFAULT_STEP_ANGLE = 0.01
#: IK tolerances of the knots [m], [rad] (the fast solver converges to these from warm starts).
IK_TOLERANCE = 1e-12
#: A knot or interpolated point within this of its commanded pose is on the path [m], [rad].
PATH_TOLERANCE = 1e-9
#: A knot solved by restarts counts as on the previous knot's branch within this [rad] / [m].
RESCUE_STEP = 0.5
#: A given start configuration must place the frame this close to the path's start [m], [rad].
START_TOLERANCE = 1e-6
#: Bytes per knot (its pose, IK result, derivatives and measures; measured ≈ 4.8 KB at 618
#: knots of the PUMA 560, fixed costs included) besides 80 per configuration coordinate.
KNOT_BYTES = 4096


@dataclass(frozen=True)
class CartesianProblem:
    """One geometric problem of a Cartesian path (Craig §7.5).

    Attributes:
        kind: One of :data:`PROBLEM_KINDS`.
        message: One line naming what is wrong, where, and by how much.
        s: Path parameter where the problem starts [m] / [rad].
        s_end: Where it ends (= ``s`` for a point).
        time: Time at ``s`` on the path's timing law [s].
        index: Knot index at (or just before) ``s``.
        index_end: Knot index at (or just after) ``s_end``.
        joint: The joint concerned (0-based), when one is.
        value: The number that is out of bounds (the worst limit ratio for ``joint-rate``,
            σ_min for ``singularity``, the closest residual [m] for ``unreachable``, the joint
            jump [rad] for a ``branch-change`` jump), or None.
    """

    kind: str
    message: str
    s: float
    s_end: float
    time: float
    index: int
    index_end: int
    joint: int | None = None
    value: float | None = None

    def to_dict(self) -> dict[str, Any]:
        """Plain values, ready for JSON."""
        return {
            "kind": self.kind,
            "message": self.message,
            "s": float(self.s),
            "s_end": float(self.s_end),
            "time": float(self.time),
            "index": int(self.index),
            "index_end": int(self.index_end),
            "joint": self.joint,
            "value": None if self.value is None else _finite_or_none(self.value),
        }


@dataclass(frozen=True)
class PathDeviation:
    """How far the joint motion's frame strays from the path.

    Attributes:
        knots: Largest distance [m] of the frame origin from the path at the solved knots.
        knots_position: Largest ``‖p(q_k) − p(s_k)‖`` [m] (the IK residual; ≥ ``knots``).
        knots_orientation: Largest angle of ``R(s_k)ᵀ R(q_k)`` [rad] (NaN when position-only).
        between: Largest distance [m] from the path at the points between knots (a quarter,
            half and three quarters of each segment of the joint path).
        between_position: Largest ``‖p(q(s)) − p(s)‖`` there [m] (includes lag along the path).
        between_orientation: Largest orientation error there [rad] (NaN when position-only).
        samples: Number of points between knots.
    """

    knots: float
    knots_position: float
    knots_orientation: float
    between: float
    between_position: float
    between_orientation: float
    samples: int

    def to_dict(self) -> dict[str, Any]:
        """Plain values (None for NaN), ready for JSON."""
        return {k: (v if k == "samples" else _finite_or_none(v)) for k, v in self.__dict__.items()}


@dataclass
class CartesianTrajectory:
    """A Cartesian path turned into joint motion, with its problems.

    Attributes:
        robot: Robot name.
        frame: The frame that follows the path.
        path: The Cartesian path.
        position_only: Whether only the frame origin was placed (arms that cannot orient it).
        trajectory: The joint trajectory over the whole path (``q(s(t))``), or None when some
            part of the path cannot be followed (see :attr:`partial`).
        partial: When :attr:`trajectory` is None: the motion up to the last good knot before the
            first failure (not at rest at its end; for inspection only), or None.
        joint_path: The joint path ``q(s)`` (a piecewise quintic in s) of the usable part.
        timing: The timing law ``s(t)`` of the whole path (one-joint trajectory).
        s: Knot parameters (N,) [m] / [rad].
        times: Knot times (N,) [s].
        poses: Commanded poses at the knots (N, 4, 4).
        q: Knot configurations (N, nq): IK solutions, the closest configuration where ``ok`` is
            False.
        ok: Whether each knot was solved to ``tolerance`` within the joint limits (N,).
        ik: The IK result of each knot.
        manipulability: Yoshikawa's measure of the task Jacobian at the usable knots (NaN
            elsewhere).
        sigma_min: Smallest singular value of the task Jacobian at the usable knots.
        problems: The problems found, in path order.
        deviation: Distances from the path at and between the knots.
        limit_check: The trajectory's :class:`LimitCheck` (None without a trajectory).
        ik_time: Wall-clock time of the knots' IK [s] (in :meth:`timings`, not in
            :meth:`to_dict` unless asked for).
        elapsed: Wall-clock time of the whole computation [s] (likewise).
    """

    robot: str
    frame: str
    path: CartesianPath
    position_only: bool
    trajectory: Trajectory | None
    partial: Trajectory | None
    joint_path: PiecewisePolynomial | None
    timing: PiecewisePolynomial
    s: FloatArray
    times: FloatArray
    poses: FloatArray
    q: FloatArray
    ok: np.ndarray
    ik: list
    manipulability: FloatArray
    sigma_min: FloatArray
    problems: list[CartesianProblem] = field(default_factory=list)
    deviation: PathDeviation | None = None
    limit_check: LimitCheck | None = None
    ik_time: float = 0.0
    elapsed: float = 0.0

    @property
    def success(self) -> bool:
        """No problem: the whole path is followed within tolerance and limits."""
        return not self.problems

    @property
    def complete(self) -> bool:
        """Whether :attr:`trajectory` covers the whole path."""
        return self.trajectory is not None

    @property
    def duration(self) -> float:
        """Duration of the whole path's timing law [s]."""
        return float(self.timing.duration)

    @property
    def min_manipulability(self) -> tuple[float, float]:
        """``(smallest manipulability, s where it occurs)`` over the usable knots."""
        m = self.manipulability
        if not np.any(np.isfinite(m)):
            return math.nan, math.nan
        k = int(np.nanargmin(m))
        return float(m[k]), float(self.s[k])

    def first_problem(self) -> CartesianProblem | None:
        """The problem nearest the start, or None."""
        return self.problems[0] if self.problems else None

    def summary(self) -> str:
        """A few lines for a terminal: outcome, size, deviation, problems."""
        state = "OK" if self.success else f"{len(self.problems)} problem(s)"
        unit = self.path.unit
        lines = [
            f"{self.robot}: {self.path.kind} path of {self.path.length:.4g} {unit} for frame "
            f"{quote(self.frame)}, {self.duration:.4g} s, {self.s.size} knots: {state}"
        ]
        if self.deviation is not None:
            d = self.deviation
            lines.append(
                f"  deviation from the path: knots {d.knots:.2g} m (residual "
                f"{d.knots_position:.2g} m), between knots {d.between:.2g} m "
                f"(tracking {d.between_position:.2g} m)"
            )
        m, s = self.min_manipulability
        if math.isfinite(m):
            lines.append(f"  smallest manipulability {m:.3g} at s = {s:.4g} {unit}")
        lines.append(
            f"  IK {1e3 * self.ik_time / max(1, self.s.size):.3g} ms per knot, "
            f"total {1e3 * self.elapsed:.3g} ms"
        )
        lines.extend(f"  {p.message}" for p in self.problems)
        return "\n".join(lines)

    def timings(self) -> dict[str, float]:
        """Wall-clock seconds of the computation, which differ between identical runs:
        ``ik_time_s`` (the knots' IK) and ``elapsed_s`` (the whole call)."""
        return {"ik_time_s": float(self.ik_time), "elapsed_s": float(self.elapsed)}

    def to_dict(self, timings: bool = False) -> dict[str, Any]:
        """Plain values, ready for JSON (knots, problems, deviation; no samples).

        Args:
            timings: Add ``"timings"`` (:meth:`timings`). Off, the same inputs give the same
                dict.
        """
        m, s = self.min_manipulability
        out = {
            "robot": self.robot,
            "frame": self.frame,
            "path": {"kind": self.path.kind, "length": self.path.length, "unit": self.path.unit},
            "success": self.success,
            "complete": self.complete,
            "position_only": self.position_only,
            "duration": self.duration,
            "knots": {
                "s": self.s.tolist(),
                "t": self.times.tolist(),
                "q": self.q.tolist(),
                "ok": [bool(v) for v in self.ok],
                "manipulability": [_finite_or_none(v) for v in self.manipulability],
            },
            "min_manipulability": {"value": _finite_or_none(m), "s": _finite_or_none(s)},
            "problems": [p.to_dict() for p in self.problems],
            "deviation": None if self.deviation is None else self.deviation.to_dict(),
            "limits": None if self.limit_check is None else self.limit_check.to_dict(),
        }
        if timings:
            out["timings"] = self.timings()
        return out


def _finite_or_none(x: Any) -> float | None:
    x = float(x)
    return x if math.isfinite(x) else None


# ---------------------------------------------------------------------- timing of s
def path_timing(
    path: CartesianPath,
    *,
    duration: float | None = None,
    speed: float | None = None,
    acceleration: float | None = None,
    angular_speed: float | None = None,
    angular_acceleration: float | None = None,
    profile: str = "trapezoidal",
) -> PiecewisePolynomial:
    """The timing law ``s(t)`` of a path, rest to rest, as a one-joint trajectory.

    With ``duration`` the law lasts exactly that long (trapezoidal: a third accelerating, a
    third cruising, a third braking). Otherwise it is as fast as the caps allow: the origin's
    speed ``speed`` [m/s] and acceleration ``acceleration`` [m/s²], and the tool's angular speed
    and acceleration through the path's largest angular rate ``‖ω_s‖`` [rad/m] (a rotation in
    place has ``s`` = angle and uses the angular caps only). Defaults: 0.25 m/s, 1 m/s²,
    1 rad/s, 4 rad/s².

    Args:
        path: The path (its length and angular rate).
        duration: Duration [s] instead of the caps.
        speed: Largest speed of the frame origin [m/s].
        acceleration: Largest acceleration along the path [m/s²].
        angular_speed: Largest angular speed [rad/s].
        angular_acceleration: Largest angular acceleration from speeding up along the path
            [rad/s²] (the ``dω_s/ds ṡ²`` part is not capped).
        profile: ``"trapezoidal"`` (constant acceleration, cruise, constant braking; triangular
            when the path is short) or ``"quintic"`` (``10τ³ − 15τ⁴ + 6τ⁵``: zero acceleration at
            both ends; peak speed ``15/8 · L/T``, peak acceleration ``10/√3 · L/T²``).

    Returns:
        A :class:`PiecewisePolynomial` with one joint, ``s(0) = 0``, ``s(T) = length``.

    Raises:
        InvalidInput: ``duration`` together with a cap, a non-positive value, unknown profile.
    """
    choice(profile, "timing profile", PROFILES)
    L = path.length
    caps = {
        "speed": speed,
        "acceleration": acceleration,
        "angular_speed": angular_speed,
        "angular_acceleration": angular_acceleration,
    }
    for name, value in caps.items():
        if value is not None:
            positive(value, name)
    if duration is not None:
        given = [name for name, value in caps.items() if value is not None]
        if given:
            raise InvalidInput(
                f"give a duration or speed/acceleration limits, not both ({given[0]})"
            )
        T = positive_duration(duration)
        if profile == "quintic":
            return _quintic(L, T)
        tb = T / 3.0
        return _trapezoid(L, 1.5 * L / T, 4.5 * L / T**2, tb)
    w = path.max_angular_rate
    ang_v = DEFAULT_ANGULAR_SPEED if angular_speed is None else float(angular_speed)
    ang_a = (
        DEFAULT_ANGULAR_ACCELERATION
        if angular_acceleration is None
        else float(angular_acceleration)
    )
    if path.unit == "rad":
        v, a = ang_v, ang_a
    else:
        v = DEFAULT_SPEED if speed is None else float(speed)
        a = DEFAULT_ACCELERATION if acceleration is None else float(acceleration)
        if w > 0:
            v, a = min(v, ang_v / w), min(a, ang_a / w)
    if profile == "quintic":
        T = max(15.0 * L / (8.0 * v), math.sqrt(10.0 / math.sqrt(3.0) * L / a))
        return _quintic(L, T)
    if L <= v * v / a:  # triangular
        tb = math.sqrt(L / a)
        return _trapezoid(L, a * tb, a, tb)
    return _trapezoid(L, v, a, v / a)


def _trapezoid(L: float, v: float, a: float, tb: float) -> PiecewisePolynomial:
    """Accelerate at a for tb, cruise at v, brake at a for tb (v = a tb).

    Raises:
        InvalidInput: blends too short next to the cruise to be told apart in floating point
            (a speed far too small for the acceleration).
    """
    cruise = L / v - tb
    if tb < 1e-12 * cruise:
        raise InvalidInput(
            f"a speed of {v:.3g} with an acceleration of {a:.3g} makes a {cruise:.3g} s cruise "
            f"with {tb:.3g} s blends, too short to resolve: give a larger speed or duration"
        )
    x = [0.0, tb]
    c = [[a / 2, 0.0, 0.0]]
    if cruise > 1e-12 * tb:
        x.append(tb + cruise)
        c.append([0.0, v, a * tb**2 / 2])
    x.append(x[-1] + tb)
    c.append([-a / 2, a * tb, L - a * tb**2 / 2])
    coeff = np.array(c).T[:, :, None]
    return PiecewisePolynomial(x, coeff, "trapezoidal")


def _quintic(L: float, T: float) -> PiecewisePolynomial:
    c = np.array([6 * L / T**5, -15 * L / T**4, 10 * L / T**3, 0.0, 0.0, 0.0])
    return PiecewisePolynomial([0.0, T], c[:, None, None], "quintic")


def _times_of(timing: Trajectory, s: FloatArray) -> FloatArray:
    """Times at which a non-decreasing ``s(t)`` reaches ``s`` (vectorised bisection)."""
    lo = np.zeros(s.size)
    hi = np.full(s.size, timing.duration)
    for _ in range(64):
        mid = 0.5 * (lo + hi)
        below = timing.position(mid)[:, 0] < s
        lo = np.where(below, mid, lo)
        hi = np.where(below, hi, mid)
    t = 0.5 * (lo + hi)
    t[s <= 0] = 0.0
    return t


def _truncated(timing: PiecewisePolynomial, t_end: float) -> PiecewisePolynomial:
    x = timing.breakpoints()
    keep = int(np.searchsorted(x, t_end - 1e-12 * max(1.0, t_end), side="left"))
    keep = max(keep, 1)
    xs = np.concatenate([x[:keep], [t_end]])
    return PiecewisePolynomial(xs, timing.coefficients[:, :keep], timing.method)


# ---------------------------------------------------------------------- the joint path
def _quintic_path(s: FloatArray, q: FloatArray, qd: FloatArray, a0: FloatArray, a1: FloatArray):
    """Quintic Hermite segments in s; segment k uses ``a0[k]`` at its start, ``a1[k]`` at its end
    (the formulas of :meth:`PiecewisePolynomial.from_hermite`, with one-sided accelerations)."""
    h = np.diff(s)[:, None]
    q0, q1, v0, v1 = q[:-1], q[1:], qd[:-1], qd[1:]
    dq = q1 - q0
    c3 = (20 * dq - (8 * v1 + 12 * v0) * h - (3 * a0 - a1) * h**2) / (2 * h**3)
    c4 = (-30 * dq + (14 * v1 + 16 * v0) * h + (3 * a0 - 2 * a1) * h**2) / (2 * h**4)
    c5 = (12 * dq - 6 * (v1 + v0) * h - (a0 - a1) * h**2) / (2 * h**5)
    c = np.stack([c5, c4, c3, a0 / 2, v0, q0])
    return PiecewisePolynomial(s - s[0], c, "cartesian")


@dataclass
class _Knot:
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


class _Context:
    """What the steps of :func:`cartesian_trajectory` share."""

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
        self.ik_options = {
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
        ok = res.position_error <= self.tolerance and (
            self.position_only or res.orientation_error <= self.tolerance
        )
        return bool(ok and self.robot.limit_violation(res.q) == "")

    def solve(self, T: FloatArray, q0: FloatArray, **options: Any) -> Any:
        from manip import ik

        res = ik.solve(self.robot, T, frame=self.frame, q0=q0, **{**self.ik_options, **options})
        self.ik_time += res.time
        return res

    def derivatives(self, knots: list[_Knot]) -> None:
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

    def joint_path(self, knots: list[_Knot]) -> PiecewisePolynomial:
        s = np.array([k.s for k in knots])
        q = np.array([k.result.q for k in knots])
        qd = np.array([k.qd for k in knots])
        a0 = np.array([k.qdd_right for k in knots[:-1]])
        a1 = np.array([k.qdd_left for k in knots[1:]])
        return _quintic_path(s, q, qd, a0, a1)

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


def _knot_parameters(
    path: CartesianPath, knots: int | None, step: float | None, robot: Robot
) -> FloatArray:
    """Knot parameters along ``s``, refused (before they are made) when their IK would exceed
    the limits in force (:func:`_check_knots`)."""
    if knots is not None and step is not None:
        raise InvalidInput("give knots or step, not both")
    L = path.length
    if knots is not None:
        knots = integer(knots, "knots", minimum=2)
        step = L / (knots - 1)
    elif step is None:
        step = DEFAULT_STEP if path.unit == "m" else DEFAULT_STEP_ANGLE
    else:
        step = positive(step, f"step [{path.unit}]")
    spans = list(zip(path.breakpoints()[:-1], path.breakpoints()[1:]))
    counts = [max(1, math.ceil(finite_count(float(b - a) / step) - 1e-9)) for a, b in spans]
    _check_knots(robot, float(sum(counts)) + 1.0, f"step {step:.3g} {path.unit}")
    parts = [np.linspace(a, b, n + 1)[:-1] for (a, b), n in zip(spans, counts)]
    parts.append([L])
    return np.concatenate(parts)


def _check_knots(robot: Robot, knots: float, why: str) -> None:
    """Refuse ``knots`` knots (one path IK each) over the sample limit, or their
    ``KNOT_BYTES + 80 nq`` bytes each over the memory limit."""
    what = f"{format_count(knots)} Cartesian path knots ({why})"
    require_count(knots, f"path knots ({why})")
    require_memory(knots * (KNOT_BYTES + 80.0 * robot.nq), what)


# ---------------------------------------------------------------------- failures
def _classify(ctx: _Context, k: int, knot: _Knot, q_ref: FloatArray) -> dict[str, Any]:
    """Why a knot failed: another solution exists (branch), only outside limits, or none."""
    from manip.ik.kernel import dls_batch
    from manip.ik.numeric import random_starts

    robot = ctx.robot
    loose = {"tol_position": 0.1 * ctx.tolerance, "tol_orientation": 0.1 * ctx.tolerance}
    other = ctx.solve(knot.T, q_ref, max_restarts=64, max_iter=50, **loose)
    if ctx.accepted(other):
        at_limit = _joints_at_limit(robot, knot.result.q)
        return {"kind": "branch-change", "q": other.q, "at_limit": at_limit}
    rng = np.random.default_rng(ctx.ik_options["seed"] + k)
    seeds = np.vstack([q_ref[None], random_starts(robot, rng, 31)])
    targets = np.repeat(knot.T[None], seeds.shape[0], axis=0)
    out = dls_batch(
        robot.model,
        ctx.fid,
        targets,
        seeds,
        cache=robot.cache,
        lower=np.full(robot.nq, -np.inf),
        upper=np.full(robot.nq, np.inf),
        position_only=ctx.position_only,
        max_iter=100,
        tol_position=loose["tol_position"],
        tol_orientation=loose["tol_orientation"],
        groups=np.zeros(seeds.shape[0], dtype=np.int64),
    )
    if np.any(out.converged):
        from manip.ik.result import wrap_into_limits

        free = [wrap_into_limits(robot, out.q[i]) for i in np.flatnonzero(out.converged)]
        best = min(free, key=lambda q: float(np.linalg.norm(q - q_ref)))
        return {"kind": "joint-limit", "q": best}
    return {
        "kind": "unreachable",
        "position_error": knot.result.position_error,
        "orientation_error": knot.result.orientation_error,
    }


def _joints_at_limit(robot: Robot, q: FloatArray) -> list[int]:
    lower, upper = robot.lower, robot.upper
    span = np.where(np.isfinite(upper - lower), upper - lower, 1.0)
    near = (q - lower <= 1e-6 * span) | (upper - q <= 1e-6 * span)
    return [int(j) for j in np.flatnonzero(near)]


def _joint_label(robot: Robot, j: int) -> str:
    return f"joint {j + 1} ({robot.joint_names[j]})"


def _joint_unit(robot: Robot, j: int) -> str:
    return "m" if robot.joint_types()[j] == "prismatic" else "rad"


def _failure_problems(
    ctx: _Context,
    knots: list[_Knot],
    info: dict[int, dict[str, Any]],
    timing: Trajectory,
    *,
    start_only: bool = False,
) -> list[CartesianProblem]:
    """One problem per run of consecutive failed knots of the same kind."""
    from manip import ik

    robot, path = ctx.robot, ctx.path
    unit = path.unit
    last = len(knots) - 1
    problems = []
    runs: list[list[int]] = []
    for k in sorted(info):
        if runs and runs[-1][-1] == k - 1 and info[runs[-1][-1]]["kind"] == info[k]["kind"]:
            runs[-1].append(k)
        else:
            runs.append([k])
    for run in runs:
        i, j = run[0], run[-1]
        first = info[i]
        kind = first["kind"]
        s0, s1 = knots[i].s, knots[j].s
        t0 = float(_times_of(timing, np.array([s0]))[0])
        if start_only:
            where = "the start pose"
        elif i == j:
            where = f"the pose at s = {s0:.4g} {unit} (knot {i}, t = {t0:.4g} s)"
        else:
            where = (
                f"the poses from s = {s0:.4g} to {s1:.4g} {unit} (knots {i}–{j}, t = {t0:.4g} s)"
            )
        if j == last and not start_only:
            where += ", the goal included,"
        joint = None
        value = None
        if kind == "unreachable":
            value = max(info[k]["position_error"] for k in run)
            worst = f"the closest configuration misses by {value:.3g} m"
            if not ctx.position_only:
                worst += f" and {max(info[k]['orientation_error'] for k in run):.3g} rad"
            between = 0 < i and j < last and knots[i - 1].ok and knots[j + 1].ok
            message = f"unreachable: {where} {'is' if i == j else 'are'} out of reach ({worst})" + (
                ": the path leaves the workspace between reachable poses" if between else ""
            )
        elif kind == "joint-limit":
            q = first["q"]
            lo, hi = robot.lower, robot.upper
            bad = [int(x) for x in np.flatnonzero((q < lo - 1e-9) | (q > hi + 1e-9))]
            parts = [
                f"{_joint_label(robot, jj)} would need {q[jj]:.4g} {_joint_unit(robot, jj)} "
                f"(limits [{lo[jj]:.4g}, {hi[jj]:.4g}])"
                for jj in bad
            ]
            joint = bad[0] if bad else None
            message = (
                f"joint-limit: {where} {'is' if i == j else 'are'} reachable only outside the "
                "joint limits" + (f": {'; '.join(parts)}" if parts else "")
            )
        else:  # branch-change: another solution reaches the pose
            stuck = first["at_limit"]
            joint = stuck[0] if stuck else None
            q_stuck = knots[i].result.q
            why = "".join(
                f"; the start's solution stops at {_joint_label(robot, jj)}'s "
                + (
                    f"lower limit {robot.lower[jj]:.4g}"
                    if abs(q_stuck[jj] - robot.lower[jj]) <= abs(q_stuck[jj] - robot.upper[jj])
                    else f"upper limit {robot.upper[jj]:.4g}"
                )
                + f" {_joint_unit(robot, jj)}"
                for jj in stuck
            )
            goal = ""
            if j == last:
                every = ik.solve_all(
                    robot,
                    knots[j].T,
                    frame=ctx.frame,
                    q0=knots[i - 1].result.q if i else None,
                    starts=64,
                    position_only=ctx.position_only,
                    tol_position=0.1 * ctx.tolerance,
                    tol_orientation=0.1 * ctx.tolerance,
                )
                goal = (
                    f"; the goal is reachable in {len(every.solutions)} solution(s), none on the "
                    "start's branch"
                )
            message = (
                f"branch-change: {where} {'is' if i == j else 'are'} reachable only in another IK "
                f"solution than the start's{why}{goal}: "
                + (
                    "start and goal lie on different branches"
                    if j == last
                    else "the path cannot be followed on the start's branch"
                )
            )
        problems.append(CartesianProblem(kind, message, s0, s1, t0, i, j, joint=joint, value=value))
    return problems


# ---------------------------------------------------------------------- main entry
def cartesian_trajectory(
    robot: Robot,
    path: CartesianPath,
    *,
    duration: float | None = None,
    speed: float | None = None,
    acceleration: float | None = None,
    angular_speed: float | None = None,
    angular_acceleration: float | None = None,
    profile: str = "trapezoidal",
    q0: ArrayLike | None = None,
    q_near: ArrayLike | None = None,
    frame: str | None = None,
    knots: int | None = None,
    step: float | None = None,
    limits: Limits | None = None,
    position_only: bool | None = None,
    tolerance: float = PATH_TOLERANCE,
    ik_tolerance: float = IK_TOLERANCE,
    singular_tol: float = 1e-3,
    max_step: float = 0.1,
    max_refine: int = 8,
    strict: bool = False,
    seed: int = 0,
) -> CartesianTrajectory:
    """Joint motion that moves a frame along a Cartesian path, or the reasons it cannot.

    Args:
        robot: The robot (one coordinate per joint: no continuous joints).
        path: The path (:class:`~manip.trajectory.paths.LinePath`, ``ArcPath``, ``ViaPosePath``)
            in the base frame.
        duration: Duration [s] (instead of speed and acceleration caps).
        speed: Largest speed of the frame origin [m/s] (default 0.25).
        acceleration: Largest acceleration along the path [m/s²] (default 1).
        angular_speed: Largest angular speed [rad/s] (default 1).
        angular_acceleration: Largest angular acceleration along the path [rad/s²] (default 4).
        profile: Timing law of s, ``"trapezoidal"`` or ``"quintic"`` (:func:`path_timing`).
        q0: Configuration at the path's start (its FK must be within 1e-6 m / rad of the start
            pose); default: IK of the start pose from ``q_near``.
        q_near: Without ``q0``: the configuration the start pose's IK begins from, which picks
            its branch; default the ``ready`` configuration (or the middle of the limits).
        frame: Frame that follows the path; the tool frame by default.
        knots: Number of knots along s (at least; every path breakpoint is a knot) …
        step: … or their largest spacing [m] (rotation in place: [rad]); default 5 mm / 0.01 rad.
        limits: Joint limits for the rate checks; default :meth:`Limits.from_robot`.
        position_only: Place only the frame origin. Default: when the arm cannot orient the
            frame (its default singularity task is ``position`` or ``planar-position``, e.g. a
            planar 2R arm or a 5-joint arm).
        tolerance: Distance [m] and angle [rad] within which a knot and the interpolated motion
            between knots count as on the path.
        ik_tolerance: IK tolerances of the knots [m], [rad].
        singular_tol: A knot whose task Jacobian's smallest singular value is below this is
            reported as a ``"singularity"`` problem.
        max_step: A segment that stays off the path after refinement and whose joints jump by
            more than this [rad] / [m] is a branch change.
        max_refine: Times a segment off the path is split at most.
        strict: Raise :class:`CartesianPathError` with the first problem instead of returning.
        seed: Seed of the IK restarts.

    Returns:
        A :class:`CartesianTrajectory`; ``success`` when there is no problem.

    Raises:
        InvalidInput: bad arguments, continuous joints, or ``q0`` off the path's start.
        CartesianPathError: ``strict=True`` and a problem was found.
    """
    from manip.singularity import default_task

    begin = time.perf_counter()
    if not isinstance(robot, Robot):
        raise InvalidInput(f"robot must be a Robot, got {type(robot).__name__}")
    if not isinstance(path, CartesianPath):
        raise InvalidInput(f"path must be a CartesianPath, got {type(path).__name__}")
    if robot.nq != robot.nv:
        raise InvalidInput(
            f"{robot.name} has joints with more than one coordinate (continuous or planar): "
            "Cartesian trajectories need one coordinate per joint"
        )
    frame = robot.model.frames[robot.frame_id(frame)].name
    if position_only is None:
        position_only = default_task(robot, frame) in ("position", "planar-position")
    tolerance = positive(tolerance, "tolerance")
    ik_tolerance = positive(ik_tolerance, "ik_tolerance")
    singular_tol = positive(singular_tol, "singular_tol")
    max_step = positive(max_step, "max_step")
    max_refine = integer(max_refine, "max_refine", minimum=0)
    seed = integer(seed, "seed", minimum=0)
    limits = Limits.from_robot(robot) if limits is None else limits
    if not isinstance(limits, Limits) or limits.dof != robot.nv:
        raise InvalidInput(f"limits must be a Limits for {robot.nv} joints")
    timing = path_timing(
        path,
        duration=duration,
        speed=speed,
        acceleration=acceleration,
        angular_speed=angular_speed,
        angular_acceleration=angular_acceleration,
        profile=profile,
    )
    s = _knot_parameters(path, knots, step, robot)
    poses = path.pose(s)
    ctx = _Context(robot, path, frame, bool(position_only), tolerance, ik_tolerance, seed)

    # ---- start configuration
    T_start = poses[0]
    if q0 is not None and q_near is not None:
        raise InvalidInput("give q0 (the start configuration) or q_near (a guess), not both")
    if q0 is not None:
        q_start = robot.check_q(q0, limits="raise")
        dp, dr = _pose_error(ctx, q_start, T_start)
        if dp > START_TOLERANCE or (not ctx.position_only and dr > START_TOLERANCE):
            raise InvalidInput(
                f"q0 places {quote(frame)} {dp:.3g} m"
                + ("" if ctx.position_only else f" and {dr:.3g} rad")
                + " from the path's start pose (tolerance 1e-6)"
            )
    else:
        guess = None if q_near is None else robot.check_q(q_near, limits="ignore")
        first = ctx.solve(T_start, guess, max_restarts=255)
        if not ctx.accepted(first):
            knot = _Knot(0.0, T_start, first, False)
            info = {0: _classify(ctx, 0, knot, first.q)}
            result = _result(ctx, timing, [knot], [], None, None, None)
            result.problems = _failure_problems(ctx, [knot], info, timing, start_only=True)
            result.elapsed = time.perf_counter() - begin
            return _finish(result, strict)
        q_start = first.q

    # ---- path IK at the knots
    knots_ = _solve_knots(ctx, s, poses, q_start)

    # ---- refinement of the usable prefix
    ff = _first_failure(knots_)
    ctx.derivatives(knots_[:ff])
    bad_segments: list[int] = []
    for _ in range(max_refine + 1):
        prefix = knots_[:ff]
        if len(prefix) < 2:
            bad_segments = []
            break
        jp = ctx.joint_path(prefix)
        s_pre = np.array([kn.s for kn in prefix])
        mid = 0.5 * (s_pre[:-1] + s_pre[1:])
        _, pos, ori = ctx.errors(mid, jp.position(mid))
        off = (pos > tolerance) | (np.nan_to_num(ori) > tolerance)
        bad_segments = [int(i) for i in np.flatnonzero(off)]
        splittable = [i for i in bad_segments if prefix[i].level < max_refine]
        if not splittable:
            break
        _check_knots(robot, len(knots_) + len(splittable), f"after refining {max_refine} times")
        inserted: list[tuple[int, _Knot]] = []
        for i in splittable:
            sm = float(mid[i])
            Tm = path.pose(sm)
            # from the interpolant, else from either neighbour (a poor interpolant near a
            # singularity is not a failure of the pose)
            for start in (jp.position(sm)[0], prefix[i].result.q, prefix[i + 1].result.q):
                res = ctx.solve(Tm, start, max_restarts=0, max_iter=100)
                if ctx.accepted(res):
                    break
            prefix[i].level += 1
            kn = _Knot(sm, Tm, res, ctx.accepted(res), level=prefix[i].level)
            inserted.append((i, kn))
        ctx.derivatives([kn for _, kn in inserted if kn.ok])
        for i, kn in sorted(inserted, key=lambda x: -x[0]):
            knots_.insert(i + 1, kn)
        ff = _first_failure(knots_)
    prefix = knots_[:ff]

    # ---- problems: failed knots
    info = {}
    for k in range(ff, len(knots_)):
        if not knots_[k].ok:
            ref = knots_[k - 1].result.q if k else q_start
            info[k] = _classify(ctx, k, knots_[k], ref)
    problems = _failure_problems(ctx, knots_, info, timing)

    # ---- jumps and stubborn segments in the prefix
    usable = ff
    if len(prefix) >= 2 and bad_segments:
        jp = ctx.joint_path(prefix)
        for i in bad_segments:
            a, b = prefix[i], prefix[i + 1]
            jump = float(np.linalg.norm(b.result.q - a.result.q))
            t0 = float(_times_of(timing, np.array([a.s]))[0])
            sm = 0.5 * (a.s + b.s)
            _, pos, _ = ctx.errors(np.array([sm]), jp.position(sm))
            where = f"s = {a.s:.6g} and {b.s:.6g} {path.unit} (knots {i}–{i + 1}, t = {t0:.4g} s)"
            if jump > max_step:
                problems.append(
                    CartesianProblem(
                        "branch-change",
                        f"branch-change: the joints jump by {jump:.3g} rad between {where}: the "
                        "IK solution switches branch (or crosses a singularity), the path cannot "
                        "be followed continuously",
                        a.s,
                        b.s,
                        t0,
                        i,
                        i + 1,
                        value=jump,
                    )
                )
                usable = min(usable, i + 1)
            else:
                problems.append(
                    CartesianProblem(
                        "singularity",
                        f"singularity: the joint path bends too sharply to follow the path within "
                        f"{tolerance:g} between {where}, off by {float(pos[0]):.3g} m at the "
                        f"middle after {max_refine} splits: it passes (near) a singular "
                        "configuration (or use a smaller step)",
                        a.s,
                        b.s,
                        t0,
                        i,
                        i + 1,
                        value=float(pos[0]),
                    )
                )
    good = knots_[:usable]
    jp = ctx.joint_path(good) if len(good) >= 2 else None
    trajectory = partial = None
    if jp is not None:
        if usable == len(knots_):
            trajectory = TimeParameterized(jp, timing, f"cartesian-{path.kind}")
        else:
            t_end = float(_times_of(timing, np.array([good[-1].s]))[0])
            if t_end > 0:
                partial = TimeParameterized(jp, _truncated(timing, t_end), f"cartesian-{path.kind}")
    result = _result(ctx, timing, knots_, good, trajectory, partial, jp)
    problems += _singularity_problems(ctx, good, timing, singular_tol)
    motion = trajectory if trajectory is not None else partial
    if motion is not None:
        result.limit_check = motion.check_limits(limits)
        problems += _rate_problems(ctx, motion, result, limits, timing)
    if jp is not None:
        result.deviation = _deviation(ctx, good, jp)
    result.problems = sorted(problems, key=lambda p: (p.s, PROBLEM_KINDS.index(p.kind)))
    result.elapsed = time.perf_counter() - begin
    return _finish(result, strict)


def _first_failure(knots: list[_Knot]) -> int:
    return next((k for k, kn in enumerate(knots) if not kn.ok), len(knots))


def _solve_knots(
    ctx: _Context, s: FloatArray, poses: FloatArray, q_start: FloatArray
) -> list[_Knot]:
    """Path IK at the knots (:func:`manip.ik.solve_path`). A knot that fails right after a good
    one gets a second chance from it with more iterations, then with restarts whose solution
    must lie within :data:`RESCUE_STEP` of the good one (near a singularity or a joint limit the
    warm-started solver can stall on the way to a solution of the same branch); when that
    succeeds the rest of the path is solved again from it."""
    from manip import ik

    def path_ik(first: int, q: FloatArray) -> list[_Knot]:
        results = ik.solve_path(
            ctx.robot, poses[first:], frame=ctx.frame, q0=q, max_step=math.inf, **ctx.ik_options
        )
        ctx.ik_time += sum(r.time for r in results)
        return [
            _Knot(float(s[first + k]), poses[first + k], r, ctx.accepted(r))
            for k, r in enumerate(results)
        ]

    knots = path_ik(0, q_start)
    while True:
        ff = _first_failure(knots)
        if ff in (0, len(knots)):
            return knots
        q_prev = knots[ff - 1].result.q
        retry = ctx.solve(knots[ff].T, q_prev, max_restarts=0, max_iter=200)
        if not ctx.accepted(retry):
            # restarts, keeping only a solution next to the previous knot's (the same branch)
            retry = ctx.solve(knots[ff].T, q_prev, max_restarts=64, max_iter=50)
            if not ctx.accepted(retry) or np.linalg.norm(retry.q - q_prev) > RESCUE_STEP:
                return knots
        knots[ff] = _Knot(knots[ff].s, knots[ff].T, retry, True)
        if ff + 1 < len(knots):
            knots[ff + 1 :] = path_ik(ff + 1, retry.q)


def _finish(result: CartesianTrajectory, strict: bool) -> CartesianTrajectory:
    if strict and result.problems:
        raise CartesianPathError(result.problems[0], result)
    return result


def _pose_error(ctx: _Context, q: FloatArray, T: FloatArray) -> tuple[float, float]:
    from manip.ik.result import pose_errors

    return pose_errors(ctx.robot, q, T, ctx.fid)


def _result(
    ctx: _Context,
    timing: PiecewisePolynomial,
    knots: list[_Knot],
    good: list[_Knot],
    trajectory: Trajectory | None,
    partial: Trajectory | None,
    joint_path: PiecewisePolynomial | None,
) -> CartesianTrajectory:
    s = np.array([k.s for k in knots])
    usable = len(good)
    manip = np.full(s.size, math.nan)
    sigma = np.full(s.size, math.nan)
    for i, kn in enumerate(knots[:usable]):
        manip[i], sigma[i] = kn.manipulability, kn.sigma_min
    return CartesianTrajectory(
        robot=ctx.robot.name,
        frame=ctx.frame,
        path=ctx.path,
        position_only=ctx.position_only,
        trajectory=trajectory,
        partial=partial,
        joint_path=joint_path,
        timing=timing,
        s=s,
        times=_times_of(timing, s),
        poses=np.array([k.T for k in knots]),
        q=np.array([k.result.q for k in knots]),
        ok=np.array([k.ok for k in knots], dtype=bool),
        ik=[k.result for k in knots],
        manipulability=manip,
        sigma_min=sigma,
        ik_time=ctx.ik_time,
    )


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """``(first, last)`` index of each run of True."""
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return []
    cuts = np.flatnonzero(np.diff(idx) > 1)
    starts = np.concatenate([[idx[0]], idx[cuts + 1]])
    ends = np.concatenate([idx[cuts], [idx[-1]]])
    return [(int(a), int(b)) for a, b in zip(starts, ends)]


def _singularity_problems(
    ctx: _Context, good: list[_Knot], timing: Trajectory, singular_tol: float
) -> list[CartesianProblem]:
    if not good:
        return []
    sigma = np.array([k.sigma_min for k in good])
    manip = np.array([k.manipulability for k in good])
    problems = []
    unit = ctx.path.unit
    for a, b in _runs(sigma < singular_tol):
        w = a + int(np.argmin(sigma[a : b + 1]))
        sw = good[w].s
        tw = float(_times_of(timing, np.array([sw]))[0])
        span = "" if a == b else f"; below from s = {good[a].s:.4g} to {good[b].s:.4g} {unit}"
        problems.append(
            CartesianProblem(
                "singularity",
                f"singularity: the path passes a singular configuration at s = {sw:.4g} {unit} "
                f"(t = {tw:.4g} s): smallest singular value {sigma[w]:.6g} < {singular_tol:g}"
                f"{span}; manipulability {manip[w]:.3g} there, {manip[0]:.3g} at the start",
                good[a].s,
                good[b].s,
                tw,
                a,
                b,
                value=float(sigma[w]),
            )
        )
    return problems


def _rate_problems(
    ctx: _Context,
    motion: Trajectory,
    result: CartesianTrajectory,
    limits: Limits,
    timing: Trajectory,
) -> list[CartesianProblem]:
    """Velocity/acceleration/jerk beyond the limits (``joint-rate``) and positions outside them
    between knots (``joint-limit``), one problem per stretch of time."""
    robot = ctx.robot
    usable = int(np.sum(np.isfinite(result.manipulability)))
    t_knots = result.times[:usable]
    t = np.union1d(np.linspace(0.0, motion.duration, 2001), t_knots[t_knots <= motion.duration])
    sample = motion.sample(t)
    s_of_t = timing.position(t)[:, 0]
    s_knots = result.s[:usable]
    manip_knots = result.manipulability[:usable]
    m0 = manip_knots[0]
    problems = []
    names = {
        "qd": ("velocity", limits.velocity, "/s"),
        "qdd": ("acceleration", limits.acceleration, "/s²"),
        "jerk": ("jerk", limits.jerk, "/s³"),
    }
    for attr, (what, limit, per) in names.items():
        values = np.abs(getattr(sample, attr))
        finite = np.isfinite(limit)
        if not np.any(finite):
            continue
        ratio = np.zeros_like(values)
        ratio[:, finite] = values[:, finite] / limit[finite]
        worst = ratio.max(axis=1)
        for a, b in _runs(worst > 1.0 + LIMIT_SLACK):
            w = a + int(np.argmax(worst[a : b + 1]))
            j = int(np.argmax(ratio[w]))
            sw = float(s_of_t[w])
            mw = float(np.interp(sw, s_knots, manip_knots))
            k = int(np.clip(np.searchsorted(s_knots, sw), 0, usable - 1))
            power = {"qd": 1, "qdd": 2, "jerk": 3}[attr]
            slow = float(ratio[w, j]) ** (1.0 / power)
            u = _joint_unit(robot, j)
            problems.append(
                CartesianProblem(
                    "joint-rate",
                    f"joint-rate: {_joint_label(robot, j)} needs a {what} of "
                    f"{values[w, j]:.4g} {u}{per} at t = {t[w]:.4g} s (s = {sw:.4g} "
                    f"{ctx.path.unit}), ×{ratio[w, j]:.3g} its limit {limit[j]:.4g} {u}{per}; "
                    f"over the limits from t = {t[a]:.4g} to {t[b]:.4g} s; manipulability "
                    f"{mw:.3g} there ({m0:.3g} at the start): slow the path down ×{slow:.3g} or "
                    "keep it away from the singularity",
                    float(s_of_t[a]),
                    float(s_of_t[b]),
                    float(t[a]),
                    k,
                    int(np.clip(np.searchsorted(s_knots, s_of_t[b]), 0, usable - 1)),
                    joint=j,
                    value=float(ratio[w, j]),
                )
            )
    over = np.maximum(sample.q - limits.upper, limits.lower - sample.q)
    span = np.where(np.isfinite(limits.upper - limits.lower), limits.upper - limits.lower, 1.0)
    for a, b in _runs(np.max(over / span, axis=1) > LIMIT_SLACK):
        w = a + int(np.argmax(np.max(over[a : b + 1], axis=1)))
        j = int(np.argmax(over[w]))
        sw = float(s_of_t[w])
        k = int(np.clip(np.searchsorted(s_knots, sw), 0, usable - 1))
        problems.append(
            CartesianProblem(
                "joint-limit",
                f"joint-limit: between knots the motion takes {_joint_label(robot, j)} to "
                f"{sample.q[w, j]:.6g} {_joint_unit(robot, j)}, {over[w, j]:.3g} past its limit, "
                f"at t = {t[w]:.4g} s (s = {sw:.4g} {ctx.path.unit})",
                float(s_of_t[a]),
                float(s_of_t[b]),
                float(t[a]),
                k,
                k,
                joint=j,
                value=float(over[w, j]),
            )
        )
    return problems


def _deviation(ctx: _Context, good: list[_Knot], jp: PiecewisePolynomial) -> PathDeviation:
    s = np.array([k.s for k in good])
    Q = np.array([k.result.q for k in good])
    dist_k, pos_k, ori_k = ctx.errors(s, Q)
    fractions = np.array([0.25, 0.5, 0.75])
    between = (s[:-1, None] + np.diff(s)[:, None] * fractions[None, :]).reshape(-1)
    dist_b, pos_b, ori_b = ctx.errors(between, jp.position(between))

    def top(x: FloatArray) -> float:
        return math.nan if np.all(np.isnan(x)) else float(np.nanmax(x))

    return PathDeviation(
        knots=top(dist_k),
        knots_position=top(pos_k),
        knots_orientation=top(ori_k),
        between=top(dist_b),
        between_position=top(pos_b),
        between_orientation=top(ori_b),
        samples=int(between.size),
    )


# ---------------------------------------------------------------------- straight lines
def line_trajectory(
    robot: Robot,
    start: ArrayLike,
    T_goal: ArrayLike,
    *,
    q0: ArrayLike | None = None,
    frame: str | None = None,
    **options: Any,
) -> CartesianTrajectory:
    """Straight-line motion of a frame from a start (pose or configuration) to a goal pose.

    Args:
        robot: The robot.
        start: The start pose (4×4, base frame) or the start configuration (length ``nq``),
            whose FK gives the start pose.
        T_goal: The goal pose (4×4, base frame).
        q0: Start configuration when ``start`` is a pose (default: IK of the start pose from
            ``q_near`` or ``ready``, see :func:`cartesian_trajectory`); not allowed when
            ``start`` is a configuration.
        frame: Frame to move; the tool frame by default.
        **options: As for :func:`cartesian_trajectory` (``speed``, ``duration``, ``step``, …).

    Returns:
        The :class:`CartesianTrajectory` of a :class:`~manip.trajectory.paths.LinePath`.
    """
    from manip.kinematics import fk

    try:
        start_array = real_array(start, "start", finite=False)
    except InvalidInput:
        raise InvalidInput("start must be a 4×4 pose or a configuration of numbers") from None
    if start_array.shape == (4, 4):
        T_start = start_array
    elif start_array.ndim == 1:
        if q0 is not None:
            raise InvalidInput("start is a configuration already: do not give q0 as well")
        q0 = robot.check_q(start_array, limits="raise")
        T_start = fk(robot, q0, frame, limits="ignore")
    else:
        raise InvalidInput(
            f"start must be a 4×4 pose or a configuration of {robot.nq} values, got shape "
            f"{start_array.shape}"
        )
    return cartesian_trajectory(robot, LinePath(T_start, T_goal), q0=q0, frame=frame, **options)
