"""A trajectory sampled for output: a record with torques, its JSON and CSV text.

:func:`trajectory_record` samples a trajectory and adds the inverse-dynamics torques of the
robot (:func:`manip.dynamics.inverse_dynamics`), giving the JSON layout of ``manip traj``::

    {"robot", "method", "duration", "t", "q", "qd", "qdd", "tau", "joints", "limits",
     "limit_check", ...}

``t`` is a list of N times [s]; ``q``, ``qd``, ``qdd`` and ``tau`` are N lists of one value per
joint (SI units: rad, rad/s, rad/s², N·m; metres and newtons for prismatic joints). The CSV has
one row per time and the columns ``t``, ``q[<joint>]``…, ``qd[<joint>]``…, ``qdd[<joint>]``…,
``tau[<joint>]``…. The figure (:func:`manip.render.figures.trajectory_figure`) has one row per
joint and four
columns (position, velocity, acceleration, torque), the regions beyond each limit shaded.

Identical inputs give identical files: wall-clock timings are left out unless asked for
(``trajectory_record(..., timings=True)``), and then they all sit in one ``"timings"`` field.
The sampling, the text and the figure are sized before they are made and refused over the
limits of :mod:`manip.safety.budget`.
"""

from __future__ import annotations

import csv
import io
import json
import math
import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from manip.errors import InvalidInput
from manip.safety import require_memory
from manip.spatial import FloatArray
from manip.trajectory.arguments import finite_count
from manip.trajectory.base import Trajectory
from manip.trajectory.limits import Limits
from manip.validate import require_json

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = [
    "OUTPUT_FORMATS",
    "TrajectoryRecord",
    "trajectory_record",
    "record_from_dict",
]

#: File suffixes :func:`manip.io.write_trajectory` understands.
OUTPUT_FORMATS = (".json", ".csv", ".png")

QUANTITIES = (
    ("q", "position", "rad", "m"),
    ("qd", "velocity", "rad/s", "m/s"),
    ("qdd", "acceleration", "rad/s²", "m/s²"),
    ("tau", "torque", "N·m", "N"),
)

#: Samples per second of trajectory when :func:`trajectory_record` is given neither ``dt`` nor
#: ``n`` (at least :data:`MIN_SAMPLES`).
DEFAULT_RATE = 100.0
MIN_SAMPLES = 201
#: Bytes per number at the peak of :meth:`TrajectoryRecord.csv_text` (measured: 35) and per
#: plotted point of :func:`manip.render.figures.trajectory_figure` written as PNG (measured:
#: ≈ 35 traced plus Agg's buffers).
CSV_VALUE_BYTES = 40
PNG_POINT_BYTES = 64


@dataclass
class TrajectoryRecord:
    """A sampled trajectory with its torques, as written to JSON and CSV.

    Attributes:
        robot: Robot name.
        method: Generator of the trajectory.
        joints: Joint names.
        prismatic: Per joint, whether it is prismatic (units m, N instead of rad, N·m).
        t: Times (N,) [s].
        q: Joint values (N, dof).
        qd: Joint velocities (N, dof).
        qdd: Joint accelerations (N, dof).
        tau: Inverse-dynamics torques (N, dof) [N·m] / [N] (gravity included).
        limits: The limits the trajectory was checked against.
        extra: More JSON-able fields (limit check, Cartesian problems, payload, …).
    """

    robot: str
    method: str
    joints: list[str]
    prismatic: list[bool]
    t: FloatArray
    q: FloatArray
    qd: FloatArray
    qdd: FloatArray
    tau: FloatArray
    limits: Limits
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def duration(self) -> float:
        """Duration [s]."""
        return float(self.t[-1] - self.t[0]) if self.t.size else 0.0

    @property
    def values(self) -> int:
        """Numbers in the sampled arrays (t, q, q̇, q̈, τ)."""
        return int(self.t.size + self.q.size + self.qd.size + self.qdd.size + self.tau.size)

    def to_dict(self) -> dict[str, Any]:
        """The JSON layout of ``manip traj``."""
        return {
            "robot": self.robot,
            "method": self.method,
            "duration": self.duration,
            "t": self.t.tolist(),
            "q": self.q.tolist(),
            "qd": self.qd.tolist(),
            "qdd": self.qdd.tolist(),
            "tau": self.tau.tolist(),
            "joints": list(self.joints),
            "prismatic": list(self.prismatic),
            "limits": self.limits.to_dict(),
            **self.extra,
        }

    def json_text(self) -> str:
        """JSON text (no NaN: a missing value is ``null``).

        Raises:
            ResourceLimitExceeded: its making (≈ 152 bytes per number) over the memory limit.
        """
        require_json(self.values, f"a trajectory record of {self.t.size:,} samples")
        return json.dumps(_clean(self.to_dict()), indent=1, allow_nan=False) + "\n"

    def csv_text(self) -> str:
        """CSV text: one row per time.

        Raises:
            ResourceLimitExceeded: its making (:data:`CSV_VALUE_BYTES` per number) over the
                memory limit.
        """
        require_memory(
            CSV_VALUE_BYTES * float(self.values),
            f"the CSV of a trajectory record of {self.t.size:,} samples",
        )
        buffer = io.StringIO()
        writer = csv.writer(buffer, lineterminator="\n")
        header = ["t"]
        for key, *_ in QUANTITIES:
            header += [f"{key}[{name}]" for name in self.joints]
        writer.writerow(header)
        table = np.column_stack([self.t, self.q, self.qd, self.qdd, self.tau])
        for row in table:
            writer.writerow([repr(float(x)) for x in row])
        return buffer.getvalue()


def _clean(obj: Any) -> Any:
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _clean(obj.tolist())
    if isinstance(obj, np.generic):
        return _clean(obj.item())
    return obj


def trajectory_record(
    robot: Robot,
    trajectory: Trajectory,
    *,
    dt: float | None = None,
    n: int | None = None,
    limits: Limits | None = None,
    payload: Any = None,
    extra: dict[str, Any] | None = None,
    timings: bool = False,
) -> TrajectoryRecord:
    """Sample a trajectory of a robot and add its inverse-dynamics torques.

    Args:
        robot: The robot the trajectory moves.
        trajectory: The joint trajectory (``dof == robot.nv``).
        dt: Sample spacing [s] (default: 201 samples, or one per 10 ms if that is more).
        n: Number of samples instead of ``dt``.
        limits: Limits to record and check (default :meth:`Limits.from_robot`).
        payload: Payload at the tool (:class:`manip.dynamics.Payload`) for the torques.
        extra: More fields for the JSON.
        timings: Record wall-clock timings, which differ between identical runs (off: the
            same inputs give the same file). On, ``extra["timings"]`` holds ``record_s`` (the
            seconds this call took) and, under their keys, the ``"timings"`` entries of the
            dicts in ``extra`` (moved there, e.g. ``extra["cartesian"] =
            result.to_dict(timings=True)`` gives ``timings["cartesian"]``).

    Returns:
        The record, with a ``limit_check`` entry in ``extra``.

    Raises:
        InvalidInput: not a trajectory of the robot's joints, a bad ``dt`` or ``n``.
        ResourceLimitExceeded: more samples than the sample limit, or their arrays (the
            trajectory's :meth:`~Trajectory.sample_bytes` plus 16 bytes per sample and joint
            for the torques) over the memory limit; checked before sampling.
    """
    from manip import dynamics

    started = time.perf_counter()
    if not isinstance(trajectory, Trajectory):
        raise InvalidInput(f"trajectory must be a Trajectory, got {type(trajectory).__name__}")
    if trajectory.dof != robot.nv:
        raise InvalidInput(
            f"the trajectory has {trajectory.dof} joints, {robot.name} has {robot.nv}"
        )
    if dt is None and n is None:
        n = max(MIN_SAMPLES, math.ceil(finite_count(trajectory.duration * DEFAULT_RATE)) + 1)
    count = trajectory.sample_count(dt, n=n)
    trajectory.check_sampling(count, trajectory.sample_bytes(count) + 16.0 * count * robot.nv)
    sample = trajectory.sample(dt=dt, n=n)
    tau = dynamics.inverse_dynamics(robot, sample.q, sample.qd, sample.qdd, payload=payload)
    limits = limits if limits is not None else Limits.from_robot(robot)
    check = trajectory.check_limits(limits, robot=robot, payload=payload)
    fields = {"limit_check": check.to_dict()}
    fields.update(extra or {})
    if timings:
        fields["timings"] = _gathered_timings(fields, time.perf_counter() - started)
    return TrajectoryRecord(
        robot=robot.name,
        method=trajectory.method,
        joints=robot.joint_names,
        prismatic=[kind == "prismatic" for kind in robot.joint_types()],
        t=sample.t,
        q=sample.q,
        qd=sample.qd,
        qdd=sample.qdd,
        tau=np.asarray(tau, dtype=float),
        limits=limits,
        extra=fields,
    )


def _gathered_timings(fields: dict[str, Any], seconds: float) -> dict[str, Any]:
    """The one ``"timings"`` field: this record's ``record_s`` and the ``"timings"`` entries of
    the dicts in ``fields``, which are replaced by copies without them."""
    out: dict[str, Any] = {}
    for key, value in list(fields.items()):
        if isinstance(value, dict) and isinstance(value.get("timings"), dict):
            out[key] = value["timings"]
            fields[key] = {k: v for k, v in value.items() if k != "timings"}
    out["record_s"] = seconds
    return out


def record_from_dict(data: dict[str, Any]) -> TrajectoryRecord:
    """Read back the JSON layout of :meth:`TrajectoryRecord.to_dict`.

    Raises:
        InvalidInput: a missing key or arrays of inconsistent shapes.
    """
    if not isinstance(data, dict):
        raise InvalidInput("a trajectory file must hold a JSON object")
    missing = [k for k in ("robot", "t", "q") if k not in data]
    if missing:
        raise InvalidInput(f"trajectory JSON lacks {', '.join(missing)}")
    try:
        t = np.asarray(data["t"], dtype=float).reshape(-1)
        q = np.atleast_2d(np.asarray(data["q"], dtype=float))
    except (TypeError, ValueError):
        raise InvalidInput("trajectory JSON: t and q must be numbers") from None
    if q.shape[0] != t.size:
        raise InvalidInput(f"trajectory JSON: {t.size} times but {q.shape[0]} rows of q")
    dof = q.shape[1]

    def array(key: str) -> FloatArray:
        value = data.get(key)
        if value is None:
            return np.full_like(q, np.nan)
        out = np.atleast_2d(np.asarray(value, dtype=float))
        if out.shape != q.shape:
            raise InvalidInput(f"trajectory JSON: {key} has shape {out.shape}, q {q.shape}")
        return out

    limits_data = data.get("limits") or {}

    def limit(key: str, default: float) -> FloatArray:
        values = limits_data.get(key)
        if values is None:
            return np.full(dof, default)
        return np.array([default if v is None else v for v in values], dtype=float)

    limits = Limits(
        lower=limit("lower", -np.inf),
        upper=limit("upper", np.inf),
        velocity=limit("velocity", np.inf),
        acceleration=limit("acceleration", np.inf),
        jerk=limit("jerk", np.inf),
        effort=limit("effort", np.inf),
    )
    known = {"robot", "method", "duration", "t", "q", "qd", "qdd", "tau", "joints", "prismatic"}
    return TrajectoryRecord(
        robot=str(data["robot"]),
        method=str(data.get("method", "")),
        joints=list(data.get("joints") or [f"joint{i + 1}" for i in range(dof)]),
        prismatic=list(data.get("prismatic") or [False] * dof),
        t=t,
        q=q,
        qd=array("qd"),
        qdd=array("qdd"),
        tau=array("tau"),
        limits=limits,
        extra={k: v for k, v in data.items() if k not in known | {"limits"}},
    )
