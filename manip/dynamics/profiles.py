"""Torque profiles: inverse-dynamics torques along a trajectory, against the effort limits.

:func:`torque_profile` samples anything with ``.duration``, ``.dof`` and ``.sample(t)`` (a
:class:`manip.trajectory.Trajectory` is one) and gives a :class:`TorqueProfile` with the
torques, their peaks, RMS and ratios to the effort limits. The samples are sized against the
resource limits before any is made.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from manip.dynamics.conventions import dof_names, effort_limits, json_limits, real_numbers
from manip.dynamics.evaluation import Gravity
from manip.dynamics.inverse import inverse_dynamics
from manip.dynamics.parameters import Payload
from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.safety import quote, require_count, require_memory
from manip.safety.budget import format_count
from manip.spatial import FloatArray
from manip.validate import number, positive

__all__ = ["DEFAULT_SAMPLES", "TorqueProfile", "torque_profile"]

#: Samples of a trajectory when :func:`torque_profile` is given neither ``times`` nor ``dt``.
DEFAULT_SAMPLES = 501


@dataclass(eq=False)
class TorqueProfile:
    """Inverse-dynamics torques along a trajectory.

    Attributes:
        robot: Robot name.
        joint_names: Names of the DOFs.
        t: Times, ``(N,)`` [s].
        q: Joint values, ``(N, nv)`` [rad] / [m].
        qd: Joint velocities, ``(N, nv)`` [rad/s] / [m/s].
        qdd: Joint accelerations, ``(N, nv)`` [rad/s²] / [m/s²].
        tau: Joint torques, ``(N, nv)`` [N·m] / [N].
        effort_limit: Effort limit per DOF, ``(nv,)`` [N·m] / [N] (``inf``: none).
        payload: The payload carried, or ``None``.
    """

    robot: str
    joint_names: tuple[str, ...]
    t: FloatArray
    q: FloatArray
    qd: FloatArray
    qdd: FloatArray
    tau: FloatArray
    effort_limit: FloatArray
    payload: Payload | None = None

    @property
    def peak(self) -> FloatArray:
        """Largest ``|τ|`` per DOF [N·m] / [N]."""
        return np.abs(self.tau).max(axis=0)

    @property
    def peak_time(self) -> FloatArray:
        """When each DOF's ``|τ|`` peaks [s]."""
        return self.t[np.abs(self.tau).argmax(axis=0)]

    @property
    def rms(self) -> FloatArray:
        """Root mean square of τ per DOF over the samples [N·m] / [N]."""
        return np.sqrt(np.mean(self.tau**2, axis=0))

    @property
    def ratio(self) -> FloatArray:
        """Peak over effort limit per DOF (0 where there is no limit)."""
        return self.peak / self.effort_limit

    @property
    def within_limits(self) -> bool:
        """Whether every DOF's peak is within its effort limit."""
        return bool(np.all(self.peak <= self.effort_limit))

    @property
    def worst_joint(self) -> int:
        """Index of the DOF with the largest ratio (the largest peak when none has a limit)."""
        if np.all(np.isinf(self.effort_limit)):
            return int(np.argmax(self.peak))
        return int(np.argmax(self.ratio))

    def to_dict(self, include_samples: bool = True) -> dict[str, Any]:
        """JSON-ready dict (``inf`` limits as ``None``)."""
        out: dict[str, Any] = {
            "robot": self.robot,
            "joint_names": list(self.joint_names),
            "samples": int(self.t.size),
            "duration": float(self.t[-1] - self.t[0]) if self.t.size else 0.0,
            "effort_limit": json_limits(self.effort_limit),
            "peak": self.peak.tolist(),
            "peak_time": self.peak_time.tolist(),
            "rms": self.rms.tolist(),
            "ratio": self.ratio.tolist(),
            "within_limits": self.within_limits,
            "worst_joint": self.worst_joint,
            "payload": None if self.payload is None else self.payload.to_dict(),
        }
        if include_samples:
            for name in ("t", "q", "qd", "qdd", "tau"):
                out[name] = getattr(self, name).tolist()
        return out


def _trajectory_times(
    trajectory: Any, times: ArrayLike | None, dt: float | None, nv: int
) -> FloatArray:
    """The sample times of :func:`torque_profile`, checked (before ``dt``'s are made) against
    the limits in force."""
    if times is not None:
        if dt is not None:
            raise InvalidInput("give times or dt, not both")
        t = np.atleast_1d(real_numbers(times, "times"))
        if t.ndim != 1 or t.size == 0 or not np.all(np.isfinite(t)):
            raise InvalidInput("times must be a non-empty 1-D array of finite times [s]")
        return t
    duration = getattr(trajectory, "duration", None)
    try:
        duration = number(duration, "trajectory duration [s]", minimum=0.0)
    except InvalidInput:
        raise InvalidInput(
            f"trajectory duration must be finite and ≥ 0 [s], got {quote(duration)}"
        ) from None
    if duration == 0.0:
        return np.zeros(1)
    if dt is None:
        return np.linspace(0.0, duration, DEFAULT_SAMPLES)
    try:
        dt = positive(dt, "dt")
    except InvalidInput:
        raise InvalidInput(f"dt must be a positive time step [s], got {quote(dt)}") from None
    _check_profile(trajectory, duration / dt + 2.0, nv)  # arange's samples and the end
    t = np.arange(0.0, duration, dt)
    if duration - t[-1] > 1e-9 * dt:
        t = np.append(t, duration)
    return t


def _profile_bytes(trajectory: Any, samples: float, nv: int) -> float:
    """Bytes of a torque profile: the trajectory's samples (its ``sample_bytes(n)`` when it
    has one, as :class:`manip.trajectory.Trajectory` does, else 8 (2 + 10 nv) per sample) and
    the torques with their rows (16 nv per sample)."""
    estimate = getattr(trajectory, "sample_bytes", None)
    sampled = float(estimate(samples)) if callable(estimate) else 8.0 * samples * (2 + 10 * nv)
    return sampled + 16.0 * samples * nv


def _check_profile(trajectory: Any, samples: float, nv: int) -> None:
    """Refuse a torque profile of ``samples`` times over the sample limit (one RNEA each) or
    the memory limit (:func:`_profile_bytes`)."""
    what = f"a torque profile of {format_count(samples)} samples"
    require_count(samples, f"samples ({what})")
    require_memory(_profile_bytes(trajectory, samples, nv), what)


def _sampled(sample: Any, name: str, n: int, nv: int) -> FloatArray:
    value = getattr(sample, name, None)
    if value is None:
        raise InvalidInput(f"trajectory.sample(t) must return an object with .{name}")
    arr = np.asarray(value, dtype=float)
    if arr.shape == (nv,) and n == 1:
        arr = arr[None, :]
    if arr.shape != (n, nv):
        raise InvalidInput(
            f"trajectory.sample(t).{name} must have shape ({n}, {nv}), got {arr.shape}"
        )
    return arr


def torque_profile(
    robot: Robot,
    trajectory: Any,
    *,
    times: ArrayLike | None = None,
    dt: float | None = None,
    payload: Payload | None = None,
    gravity: Gravity = True,
) -> TorqueProfile:
    """Inverse-dynamics torques along a joint trajectory, with peaks against the effort limits.

    The trajectory is duck-typed: it needs ``.duration`` [s], ``.dof`` and ``.sample(t)`` (an
    array of times) returning an object with ``.t``, ``.q``, ``.qd``, ``.qdd`` of shape
    ``(N, dof)`` in joint values (:class:`manip.trajectory.Trajectory` is one).

    Args:
        robot: The robot (``dof`` must equal its ``nv``).
        trajectory: The trajectory.
        times: Sample times [s]; default ``DEFAULT_SAMPLES`` (501) evenly over the duration.
        dt: Sample spacing [s] instead (the duration is always the last sample).
        payload: A payload at the tool.
        gravity: As in :func:`~manip.dynamics.inverse.inverse_dynamics`.

    Returns:
        The :class:`TorqueProfile`.

    Raises:
        InvalidInput: not a trajectory, a DOF mismatch, or bad times.
        ResourceLimitExceeded: more samples than the sample limit, or their arrays (the
            trajectory's ``sample_bytes`` and 16 nv bytes per sample) over the memory limit.
    """
    for attribute in ("duration", "dof", "sample"):
        if not hasattr(trajectory, attribute):
            raise InvalidInput(
                f"trajectory must have .duration, .dof and .sample(t); "
                f"{type(trajectory).__name__} has no .{attribute}"
            )
    if int(trajectory.dof) != robot.nv:
        raise InvalidInput(
            f"the trajectory has {trajectory.dof} joints, {robot.name} has {robot.nv}"
        )
    t = _trajectory_times(trajectory, times, dt, robot.nv)
    _check_profile(trajectory, t.size, robot.nv)
    sample = trajectory.sample(t)
    n, nv = t.size, robot.nv
    q, qd, qdd = (_sampled(sample, k, n, nv) for k in ("q", "qd", "qdd"))
    t = np.asarray(getattr(sample, "t", t), dtype=float).reshape(-1)
    tau = inverse_dynamics(robot, q, qd, qdd, payload=payload, gravity=gravity)
    return TorqueProfile(
        robot=robot.name,
        joint_names=dof_names(robot),
        t=t,
        q=q,
        qd=qd,
        qdd=qdd,
        tau=tau,
        effort_limit=effort_limits(robot),
        payload=payload,
    )


# ---------------------------------------------------------------------- gravity maps
