"""Distributions of the measures over the whole joint space (uniform samples in the limits).

:func:`distribution` samples configurations uniformly inside the joint limits, evaluates
:func:`~manip.singularity.measures.batch_measures` on them and returns percentiles, 50-bin
histograms and the fraction of samples near a singularity (inverse condition below
``near_tol``).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.safety import require_count, require_memory
from manip.safety.budget import format_count
from manip.singularity.measures import batch_measures, measure_bytes
from manip.singularity.tasks import resolve_task
from manip.spatial import FloatArray
from manip.validate import integer, number

__all__ = ["PERCENTILES", "Distribution", "distribution"]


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
            (:func:`~manip.singularity.measures.measure_bytes`, 8 bytes per sample more for the
            percentiles' sorted copy) over the memory limit.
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
    task = resolve_task(robot, task, frame)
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


def _histogram_range(values: FloatArray) -> tuple[float, float]:
    """The values' range, widened where it is too narrow for 50 bins of distinct floats (a
    measure that is the same, up to rounding, everywhere: a degenerate or planar arm)."""
    lo, hi = float(np.min(values)), float(np.max(values))
    pad = max(1e-12, 1e-9 * max(abs(lo), abs(hi)))
    if hi - lo < 50 * pad:
        return lo - 25 * pad, hi + 25 * pad
    return lo, hi
