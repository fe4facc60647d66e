"""The dense check: a uniform slow-down so the limits hold between grid points too.

A grid solution meets the velocity and acceleration limits at the grid points only; between
them ``q̈ = q'' ṡ² + q' s̈`` can exceed a limit by a little (up to 2 % measured on a
quintic-shaped path at 400 intervals, ≤ 3e-4 on chord-length splines at 500).
:func:`dense_factor` finds the smallest uniform slow-down that brings every sampled velocity
and acceleration within its limit (torque limits are not part of the check).
"""

from __future__ import annotations

import math

import numpy as np

from manip.spatial import FloatArray
from manip.trajectory.base import Limits, TimeParameterized, Trajectory

__all__ = ["dense_factor"]


def dense_factor(trajectory: Trajectory, limits: Limits, *, samples: int) -> float:
    """Smallest uniform slow-down (≥ 1) that keeps velocities and accelerations in limits.

    Slowing down by k divides q̇ by k and q̈ by k², so the factor needed at a time is
    ``max(|q̇|/v̄, √(|q̈|/ā))`` over the joints. It is evaluated at ≥ 8 evenly spaced times
    inside every grid interval (short intervals, where the path moves fast, get as many as long
    ones) and at ``samples`` evenly spaced times; around the 32 largest a golden-section search
    (14 steps, to 1e-3 of the sample spacing) finds the local maximum.

    Args:
        trajectory: The timed path.
        limits: Joint limits (velocity and acceleration used).
        samples: Number of evenly spaced times checked besides those in every interval.

    Returns:
        The factor (1 when the limits already hold).
    """
    v_ok, a_ok = np.isfinite(limits.velocity), np.isfinite(limits.acceleration)
    if not (np.any(v_ok) or np.any(a_ok)):
        return 1.0
    v_lim, a_lim = limits.velocity[v_ok], limits.acceleration[a_ok]

    def need(x: FloatArray) -> FloatArray:
        if isinstance(trajectory, TimeParameterized):  # share the timing and path evaluations
            timing, path = trajectory.timing, trajectory.path
            s = np.clip(timing.evaluate(x, 0)[:, 0], 0.0, path.duration)
            sd, sdd = timing.evaluate(x, 1), timing.evaluate(x, 2)
            q1 = path.evaluate(s, 1)
            qd = q1 * sd
            qdd = path.evaluate(s, 2) * sd**2 + q1 * sdd
        else:
            qd, qdd = trajectory.evaluate(x, 1), trajectory.evaluate(x, 2)
        out = np.zeros(x.size)
        if v_lim.size:
            out = np.maximum(out, np.max(np.abs(qd[:, v_ok]) / v_lim, axis=1))
        if a_lim.size:
            out = np.maximum(out, np.sqrt(np.max(np.abs(qdd[:, a_ok]) / a_lim, axis=1)))
        return out

    grid = trajectory.breakpoints()
    per = max(8, int(math.ceil(samples / max(1, grid.size - 1))))
    fractions = np.arange(per) / per
    t = np.concatenate([(grid[:-1, None] + np.diff(grid)[:, None] * fractions).ravel(), grid[-1:]])
    t = np.union1d(t, trajectory.times(n=samples))
    r = need(t)
    worst = float(np.max(r))
    top = np.argsort(r)[-32:]
    lo, hi = t[np.maximum(top - 1, 0)], t[np.minimum(top + 1, t.size - 1)]
    g = (math.sqrt(5.0) - 1.0) / 2.0
    x1, x2 = hi - g * (hi - lo), lo + g * (hi - lo)
    f = need(np.concatenate([x1, x2]))
    f1, f2 = f[: x1.size], f[x1.size :]
    for _ in range(14):
        left = f1 > f2  # the maximum lies in [lo, x2]
        hi = np.where(left, x2, hi)
        lo = np.where(left, lo, x1)
        x_new = np.where(left, hi - g * (hi - lo), lo + g * (hi - lo))
        f_new = need(x_new)
        x1, x2 = np.where(left, x_new, x2), np.where(left, x1, x_new)
        f1, f2 = np.where(left, f_new, f2), np.where(left, f1, f_new)
        worst = max(worst, float(np.max(f_new)))
    return max(1.0, worst)
