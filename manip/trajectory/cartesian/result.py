"""The answers of a Cartesian trajectory: its geometric problems, deviation and result.

* :class:`CartesianProblem`: one of Craig's geometric problems (:data:`PROBLEM_KINDS`), where it
  starts and ends along the path and the number that is out of bounds.
* :class:`PathDeviation`: how far the joint motion's frame strays from the path, at and between
  the knots.
* :class:`CartesianTrajectory`: the joint motion (or the usable part of it), the knots, the
  measures of the task Jacobian, the problems, a summary and a JSON-ready dict.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from manip.safety import quote
from manip.spatial import FloatArray
from manip.trajectory.base import PiecewisePolynomial, Trajectory
from manip.trajectory.limits import LimitCheck
from manip.trajectory.paths import CartesianPath

__all__ = ["PROBLEM_KINDS", "CartesianProblem", "CartesianTrajectory", "PathDeviation"]

#: Kinds of :class:`CartesianProblem`.
PROBLEM_KINDS = ("unreachable", "joint-limit", "joint-rate", "singularity", "branch-change")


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
