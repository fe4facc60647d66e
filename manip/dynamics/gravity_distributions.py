"""Gravity distributions: gravity torques over random configurations, against the limits.

:func:`gravity_distribution` samples configurations uniformly inside the joint limits and
returns a :class:`GravityDistribution`: each DOF's peak ``|g(q)|``, where it occurs, percentiles
and the share of the joint space in which gravity alone exceeds the effort limit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from manip.dynamics.conventions import (
    dof_names,
    effort_limits,
    joint_of_dof,
    json_limits,
    value_limits,
)
from manip.dynamics.evaluation import Gravity
from manip.dynamics.parameters import Payload
from manip.dynamics.static import check_gravity, gravity_torques
from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.safety.budget import format_count
from manip.spatial import FloatArray
from manip.validate import integer

__all__ = ["PERCENTILES", "GravityDistribution", "gravity_distribution"]

#: Percentiles reported by :func:`gravity_distribution`.
PERCENTILES = (50, 90, 95, 99, 100)


@dataclass(eq=False)
class GravityDistribution:
    """Gravity torques over configurations sampled uniformly inside the joint limits.

    Attributes:
        robot: Robot name.
        dof_names: Names of the DOFs.
        samples: Number of configurations.
        seed: Seed of the sampler.
        peak: Largest ``|τ_g|`` per DOF [N·m] / [N].
        q_peak: Joint values where each DOF's peak occurs, ``(nv, nv)`` (row k for DOF k).
        percentiles: ``{p: (nv,) |τ_g| percentile}`` for p in :data:`PERCENTILES`.
        effort_limit: Effort limit per DOF (``inf``: none).
        fraction_over: Share of the samples in which ``|τ_g|`` exceeds the limit, per DOF.
        payload: The payload carried, or ``None``.
    """

    robot: str
    dof_names: tuple[str, ...]
    samples: int
    seed: int
    peak: FloatArray
    q_peak: FloatArray
    percentiles: dict[int, FloatArray]
    effort_limit: FloatArray
    fraction_over: FloatArray
    payload: Payload | None = None

    @property
    def ratio(self) -> FloatArray:
        """Peak gravity torque over effort limit per DOF (0 without a limit)."""
        return self.peak / self.effort_limit

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return {
            "robot": self.robot,
            "dof_names": list(self.dof_names),
            "samples": self.samples,
            "seed": self.seed,
            "peak": self.peak.tolist(),
            "q_peak": self.q_peak.tolist(),
            "percentiles": {str(p): v.tolist() for p, v in self.percentiles.items()},
            "effort_limit": json_limits(self.effort_limit),
            "ratio": self.ratio.tolist(),
            "fraction_over": self.fraction_over.tolist(),
            "payload": None if self.payload is None else self.payload.to_dict(),
        }


def gravity_distribution(
    robot: Robot,
    samples: int = 10_000,
    *,
    seed: int = 0,
    payload: Payload | None = None,
    gravity: Gravity = True,
) -> GravityDistribution:
    """Gravity torques over the joint space: peaks per joint and how they compare with limits.

    Configurations are uniform inside the joint limits (continuous joints and revolute joints
    without finite limits over [−π, π]).

    Args:
        robot: The robot (prismatic joints need finite limits).
        samples: Number of configurations, ≥ 1.
        seed: Seed of :func:`numpy.random.default_rng`.
        payload: A payload at the tool.
        gravity: ``True`` (the model's) or a 3-vector [m/s²].

    Returns:
        The :class:`GravityDistribution`.

    Raises:
        InvalidInput: bad ``samples`` or ``seed``, a prismatic joint without finite limits.
        ResourceLimitExceeded: ``samples`` over the sample limit, or their arrays
            (:func:`~manip.dynamics.static.gravity_bytes`) over the memory limit.
    """
    samples = integer(samples, "samples")
    seed = integer(seed, "seed", minimum=0)
    check_gravity(robot, samples, f"a gravity distribution of {format_count(samples)} samples")
    lower, upper = value_limits(robot)
    kinds = robot.joint_types()
    for k in range(robot.nv):
        if not (math.isfinite(lower[k]) and math.isfinite(upper[k])):
            if kinds[joint_of_dof(robot, k)] in ("revolute", "continuous"):
                lower[k], upper[k] = -math.pi, math.pi
            else:
                raise InvalidInput(f"joint {k + 1} has no finite limits to sample within")
    rng = np.random.default_rng(seed)
    values = rng.uniform(lower, upper, size=(int(samples), robot.nv))
    tau = np.abs(gravity_torques(robot, values, payload=payload, gravity=gravity))
    limits = effort_limits(robot)
    best = tau.argmax(axis=0)
    return GravityDistribution(
        robot=robot.name,
        dof_names=dof_names(robot),
        samples=int(samples),
        seed=int(seed),
        peak=tau.max(axis=0),
        q_peak=values[best],
        percentiles={p: np.percentile(tau, p, axis=0) for p in PERCENTILES},
        effort_limit=limits,
        fraction_over=np.mean(tau > limits, axis=0),
        payload=payload,
    )
