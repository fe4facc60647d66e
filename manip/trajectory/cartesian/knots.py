"""Knot placement along a Cartesian path: where the path IK is solved.

Knots are spaced at most ``step`` along ``s`` (default 5 mm, or 0.01 rad for a rotation in
place), or ``knots`` of them evenly, and every breakpoint of the path is a knot.
:func:`check_knots` refuses a count over the sample or memory limits before anything is made.
"""

from __future__ import annotations

import math

import numpy as np

from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.safety import require_count, require_memory
from manip.safety.budget import format_count
from manip.spatial import FloatArray
from manip.trajectory.arguments import finite_count, positive
from manip.trajectory.paths import CartesianPath
from manip.validate import integer

__all__ = ["DEFAULT_STEP", "DEFAULT_STEP_ANGLE", "KNOT_BYTES", "check_knots", "knot_parameters"]

#: Default knot spacing along s: [m], or [rad] for a rotation in place.
DEFAULT_STEP = 0.005
DEFAULT_STEP_ANGLE = 0.01
#: Bytes per knot (its pose, IK result, derivatives and measures; measured ≈ 4.8 KB at 618
#: knots of the PUMA 560, fixed costs included) besides 80 per configuration coordinate.
KNOT_BYTES = 4096


def knot_parameters(
    path: CartesianPath, knots: int | None, step: float | None, robot: Robot
) -> FloatArray:
    """Knot parameters along ``s``, refused (before they are made) when their IK would exceed
    the limits in force (:func:`check_knots`)."""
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
    check_knots(robot, float(sum(counts)) + 1.0, f"step {step:.3g} {path.unit}")
    parts = [np.linspace(a, b, n + 1)[:-1] for (a, b), n in zip(spans, counts)]
    parts.append(np.array([L]))
    return np.concatenate(parts)


def check_knots(robot: Robot, knots: float, why: str) -> None:
    """Refuse ``knots`` knots (one path IK each) over the sample limit, or their
    ``KNOT_BYTES + 80 nq`` bytes each over the memory limit."""
    what = f"{format_count(knots)} Cartesian path knots ({why})"
    require_count(knots, f"path knots ({why})")
    require_memory(knots * (KNOT_BYTES + 80.0 * robot.nq), what)
