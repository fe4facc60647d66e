"""Joint limits of a motion and how close a trajectory comes to them.

:class:`Limits` holds position, velocity, acceleration, jerk and effort limits per joint
(``inf`` for none; :meth:`Limits.from_robot` reads them from the model) and compares sampled
motion with them (:meth:`Limits.check_samples`, what
:meth:`manip.trajectory.base.Trajectory.check_limits` does at dense samples and the
breakpoints); :class:`LimitCheck` is the answer: the worst ratio per quantity and joint, the
violations in words and the time-scale factor that fits the rates.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.safety import quote
from manip.spatial import FloatArray
from manip.validate import real_array

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = ["LIMIT_SLACK", "Limits", "LimitCheck"]

#: Relative slack of the limit checks (a limit met to rounding is met).
LIMIT_SLACK = 1e-9


@dataclass(frozen=True)
class Limits:
    """Joint limits of a motion; ``inf`` (or ``±inf`` for positions) means none.

    Attributes:
        lower: Lower position limits (dof,) [rad] / [m].
        upper: Upper position limits (dof,).
        velocity: Speed limits (dof,) [rad/s] / [m/s].
        acceleration: Acceleration limits (dof,) [rad/s²] / [m/s²].
        jerk: Jerk limits (dof,) [rad/s³] / [m/s³].
        effort: Torque / force limits (dof,) [N·m] / [N].
    """

    lower: FloatArray
    upper: FloatArray
    velocity: FloatArray
    acceleration: FloatArray
    jerk: FloatArray
    effort: FloatArray

    def __post_init__(self) -> None:
        n = np.size(self.lower)
        for name in ("lower", "upper", "velocity", "acceleration", "jerk", "effort"):
            value = real_array(getattr(self, name), f"{name} limits", finite=False).reshape(-1)
            if value.size != n:
                raise InvalidInput(f"{name} limits have {value.size} values, expected {n}")
            if np.any(np.isnan(value)):
                raise InvalidInput(f"{name} limits contain NaN")
            if name not in ("lower", "upper") and np.any(value <= 0):
                raise InvalidInput(f"{name} limits must be positive (inf for none)")
            object.__setattr__(self, name, value)
        if np.any(self.lower > self.upper):
            raise InvalidInput("a lower position limit is above its upper limit")

    @property
    def dof(self) -> int:
        """Number of joints."""
        return int(self.lower.size)

    @classmethod
    def unlimited(cls, dof: int) -> Limits:
        """No limits at all for ``dof`` joints."""
        inf = np.full(dof, np.inf)
        return cls(-inf, inf, inf, inf, inf, inf)

    @classmethod
    def from_robot(
        cls,
        robot: Robot,
        *,
        velocity: ArrayLike | float | None = None,
        acceleration: ArrayLike | float | None = None,
        jerk: ArrayLike | float | None = None,
        effort: ArrayLike | float | None = None,
    ) -> Limits:
        """The robot's limits, with any quantity overridden (a scalar applies to every joint).

        Position limits, speed limits and effort limits come from the model (the URDF's
        ``<limit>``); a URDF has no acceleration or jerk limits, so they are unlimited unless
        given. A zero speed or effort in the URDF (meaning "not given") counts as unlimited.
        The position limits of continuous joints are ``±inf``.
        """
        dof = robot.nv
        lower = np.full(dof, -np.inf)
        upper = np.full(dof, np.inf)
        model = robot.model
        for slot in robot.space.slots:  # joint values are q where a joint has nq == nv
            nq, nv, iq, iv = slot.kind.nq, slot.kind.nv, slot.idx_q, slot.idx_v
            if nq == nv:
                lower[iv : iv + nv] = model.lowerPositionLimit[iq : iq + nq]
                upper[iv : iv + nv] = model.upperPositionLimit[iq : iq + nq]
        model_velocity = np.array(model.velocityLimit, dtype=float)
        model_effort = np.array(model.effortLimit, dtype=float)

        def pick(given: Any, default: FloatArray, what: str) -> FloatArray:
            if given is None:
                return np.where(default > 0, default, np.inf)
            value = real_array(given, f"{what} limits", finite=False)
            if value.size not in (1, dof) or value.ndim > 1:
                raise InvalidInput(
                    f"{what} limits must be one value or {dof} (one per joint), got {value.size}"
                )
            value = np.broadcast_to(value.reshape(-1), (dof,)).copy()
            if np.any(~(value > 0)):
                raise InvalidInput(f"{what} limits must be positive, got {quote(given)}")
            return value

        inf = np.full(dof, np.inf)
        return cls(
            lower=lower,
            upper=upper,
            velocity=pick(velocity, model_velocity, "velocity"),
            acceleration=pick(acceleration, inf, "acceleration"),
            jerk=pick(jerk, inf, "jerk"),
            effort=pick(effort, model_effort, "effort"),
        )

    def check_samples(
        self,
        t: FloatArray,
        q: FloatArray,
        qd: FloatArray,
        qdd: FloatArray,
        jerk: FloatArray,
        *,
        robot: Robot | None = None,
        payload: Any = None,
    ) -> LimitCheck:
        """Compare sampled motion with the limits (the comparison of
        :meth:`manip.trajectory.base.Trajectory.check_limits`).

        Args:
            t: Sample times (N,) [s].
            q: Joint values (N, dof) [rad] / [m].
            qd: Joint velocities (N, dof) [rad/s] / [m/s].
            qdd: Joint accelerations (N, dof) [rad/s²] / [m/s²].
            jerk: Joint jerks (N, dof) [rad/s³] / [m/s³].
            robot: For the effort check (inverse dynamics through :mod:`manip.dynamics`).
            payload: Payload at the tool for the effort check.

        Returns:
            The worst ratio per quantity and joint, and when it occurs.
        """
        ratios: dict[str, FloatArray] = {}
        worst_time: dict[str, float] = {}
        checks = {
            "velocity": (np.abs(qd), self.velocity),
            "acceleration": (np.abs(qdd), self.acceleration),
            "jerk": (np.abs(jerk), self.jerk),
        }
        if np.any(np.isfinite(self.effort)) and robot is not None:
            from manip import dynamics

            tau = dynamics.inverse_dynamics(robot, q, qd, qdd, payload=payload)
            checks["effort"] = (np.abs(tau), self.effort)
        # position: how far outside [lower, upper], relative to the range (0 inside)
        span = np.where(np.isfinite(self.upper - self.lower), self.upper - self.lower, 1.0)
        span = np.where(span > 0, span, 1.0)
        over = np.maximum(q - self.upper, self.lower - q)
        position_excess = np.where(np.isfinite(over), over, -np.inf)
        position_ratio = 1.0 + np.max(position_excess, axis=0) / span
        ratios["position"] = np.where(np.isfinite(position_ratio), position_ratio, 0.0)
        worst_time["position"] = float(t[np.argmax(np.max(position_excess, axis=1))])
        for name, (values, limit) in checks.items():
            finite = np.isfinite(limit) & (limit > 0)
            ratio = np.zeros_like(values)
            ratio[:, finite] = values[:, finite] / limit[finite]
            ratios[name] = ratio.max(axis=0)
            worst_time[name] = float(t[np.argmax(ratio.max(axis=1))])
        return LimitCheck(ratios=ratios, worst_time=worst_time, samples=int(t.size))

    def to_dict(self) -> dict[str, list[float | None]]:
        """Plain lists with ``None`` for no limit."""
        return {
            name: [float(x) if np.isfinite(x) else None for x in getattr(self, name)]
            for name in ("lower", "upper", "velocity", "acceleration", "jerk", "effort")
        }


@dataclass(frozen=True)
class LimitCheck:
    """How close a trajectory comes to its limits.

    Attributes:
        ratios: Per quantity (``position``, ``velocity``, ``acceleration``, ``jerk`` and, when
            checked, ``effort``), the worst ``|value| / limit`` per joint (position: 1 at the
            limit, below 1 inside; a joint without the limit reports 0).
        worst_time: Per quantity, the time of the worst sample [s].
        samples: Number of times checked.
    """

    ratios: dict[str, FloatArray]
    worst_time: dict[str, float]
    samples: int
    slack: float = field(default=LIMIT_SLACK)

    @property
    def ok(self) -> bool:
        """Every limit met (to the relative slack)."""
        return not self.violations()

    def violations(self) -> list[str]:
        """One line per violated quantity: joint, worst ratio and time."""
        lines = []
        for name, ratio in self.ratios.items():
            bad = np.flatnonzero(ratio > 1.0 + self.slack)
            if bad.size:
                j = int(bad[np.argmax(ratio[bad])])
                lines.append(
                    f"{name} limit exceeded on joint {j + 1} by ×{ratio[j]:.4g} "
                    f"at t = {self.worst_time[name]:.4g} s"
                )
        return lines

    def scale_to_fit(self) -> float:
        """The time-scale factor (≥ 1) that brings velocity, acceleration and jerk in limits.

        Slowing down by ``k`` divides velocities by ``k``, accelerations by ``k²`` and jerks by
        ``k³``; effort does not scale that simply (gravity does not slow down) and is not
        included. Position limits cannot be met by time scaling.
        """
        k = 1.0
        for name, power in (("velocity", 1), ("acceleration", 2), ("jerk", 3)):
            worst = float(np.max(self.ratios[name], initial=0.0))
            if worst > 1.0:
                k = max(k, worst ** (1.0 / power))
        return k

    def to_dict(self) -> dict[str, Any]:
        """Plain values, ready for JSON."""
        return {
            "ok": self.ok,
            "ratios": {k: [float(x) for x in v] for k, v in self.ratios.items()},
            "worst_time": dict(self.worst_time),
            "violations": self.violations(),
            "samples": self.samples,
        }
