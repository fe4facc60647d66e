"""The planar 2R/3R closed forms (:mod:`~manip.ik.analytic.planar`) for N targets at once: two
slots, elbow up (``γ = Atan2(+sin γ, cos γ)``) then elbow down; a stretched or folded arm has
its one solution in slot 0, a target out of reach none (NaN)."""

from __future__ import annotations

import math

import numpy as np

from manip.ik.analytic.elementary import DEGENERATE_TOL
from manip.ik.analytic.plan import AnalyticPlan
from manip.ik.analytic.structure import STRUCTURE_TOL
from manip.spatial import FloatArray

__all__ = ["two_link_batch", "planar_branches"]


def two_link_batch(
    px: FloatArray, py: FloatArray, l1: float, l2: float
) -> tuple[FloatArray, FloatArray]:
    """``(θ1, γ)`` of each point, shape ``px.shape + (2,)``: ``l1 R(θ1) X̂ + l2 R(θ1 + γ) X̂ =
    (px, py)`` (the law of cosines; see :func:`~manip.ik.analytic.planar.planar_solutions`)."""
    c = (px * px + py * py - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
    reach = np.abs(c) <= 1.0 + 1e-12
    c = np.clip(c, -1.0, 1.0)
    boundary = 1.0 - np.abs(c) <= 1e-12
    s = np.sqrt(1.0 - c * c)
    g = np.stack([np.arctan2(s, c), np.arctan2(-s, c)], axis=-1)
    g[..., 0] = np.where(boundary, np.where(c > 0, 0.0, math.pi), g[..., 0])
    g[..., 1] = np.where(boundary, np.nan, g[..., 1])
    g[~reach] = np.nan
    k1, k2 = l1 + l2 * np.cos(g), l2 * np.sin(g)
    t1 = np.where(
        (np.hypot(px, py) <= DEGENERATE_TOL)[..., None],
        0.0,  # target on axis 1 (l1 = l2, folded): θ1 free
        np.arctan2(py, px)[..., None] - np.arctan2(k2, k1),
    )
    return np.where(np.isnan(g), np.nan, t1), g


def planar_branches(plan: AnalyticPlan, Tn: FloatArray) -> FloatArray:
    """Both branches of ``N`` targets, unwrapped and unchecked.

    Args:
        plan: A ``"planar2r"`` or ``"planar3r"`` plan.
        Tn: ``left · T · right`` of each target, shape ``(N, 4, 4)``: the tool point in frame
            {0'} (2R), the pose of frame {3} in frame {0'} (3R).

    Returns:
        Joint values [rad], shape ``(N, 2, nq)``, NaN rows where a branch does not exist.
    """
    l1, l2, s2, s3, beta, _ = plan.planar
    o = plan.offset
    N = Tn.shape[0]
    if plan.kind == "planar2r":
        if l2 <= STRUCTURE_TOL:
            return np.full((N, 2, 2), np.nan)
        t1, g = two_link_batch(Tn[:, 0, 3], Tn[:, 1, 3], l1, l2)
        return np.stack([t1 - o[0], s2 * (g - beta) - o[1]], axis=-1)
    phi = np.arctan2(Tn[:, 1, 0], Tn[:, 0, 0])[:, None]  # angle of X3 in the plane
    t1, g = two_link_batch(Tn[:, 0, 3], Tn[:, 1, 3], l1, l2)
    return np.stack([t1 - o[0], s2 * g - o[1], s2 * s3 * (phi - t1 - g) - o[2]], axis=-1)
