"""Closed forms of planar arms: 2R (the tool point, elbow up and down) and 3R (the position of
frame {3} and the in-plane angle), by the law of cosines (Craig §4.4)."""

from __future__ import annotations

import math

import numpy as np

from manip.description.dh import DHTable
from manip.ik.analytic.elementary import (
    DEGENERATE_TOL,
    inverse_transform,
    offset_xz,
    rx_transform,
)
from manip.ik.analytic.structure import STRUCTURE_TOL
from manip.spatial import FloatArray

__all__ = ["planar_solutions"]


def _two_link(px: float, py: float, l1: float, l2: float) -> list[tuple[float, float]]:
    """``(θ1, γ)`` with ``l1 R(θ1) X̂ + l2 R(θ1 + γ) X̂ = (px, py)``: elbow up and down.

    ``cos γ = (px² + py² − l1² − l2²)/(2 l1 l2)`` (the law of cosines, Craig §4.4's planar
    arm), then ``θ1 = Atan2(py, px) − Atan2(l2 sin γ, l1 + l2 cos γ)``. At the boundary
    (``|cos γ| = 1`` within 1e-12) the single stretched or folded solution.
    """
    c = (px * px + py * py - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
    if abs(c) > 1.0 + 1e-12:
        return []
    c = min(1.0, max(-1.0, c))
    if 1.0 - abs(c) <= 1e-12:
        gammas = [0.0 if c > 0 else math.pi]
    else:
        s = math.sqrt(1.0 - c * c)
        gammas = [math.atan2(s, c), math.atan2(-s, c)]
    out = []
    for g in gammas:
        k1, k2 = l1 + l2 * math.cos(g), l2 * math.sin(g)
        if math.hypot(px, py) <= DEGENERATE_TOL:
            t1 = 0.0  # target on axis 1 (l1 = l2, folded): θ1 free
        else:
            t1 = math.atan2(py, px) - math.atan2(k2, k1)
        out.append((t1, g))
    return out


def planar_solutions(table: DHTable, T0F: FloatArray, XNF: FloatArray) -> list[FloatArray]:
    """Raw solutions of a planar 2R/3R modified table.

    All axes are parallel, so with ``σ_i = cos α_{i−1} = ±1`` frame {i}'s X axis makes the angle
    ``θ1 + σ2 θ2 + σ2 σ3 θ3`` with X0 and the origins follow the link lengths ``a_1``, ``a_2``.

    Args:
        table: The table in the modified convention (kind ``"planar2r"`` or ``"planar3r"``).
        T0F: The target frame's pose in D-H frame {0} [m].
        XNF: The target frame in the last D-H frame (:func:`~.structure.frame_offset`).

    Returns:
        Joint values [rad] of the elbow-up and elbow-down branches (none out of reach).
    """
    L = table.links
    pre = rx_transform(L[0].alpha) @ offset_xz(x=L[0].a) @ offset_xz(z=L[0].d)
    s2 = 1.0 if math.cos(L[1].alpha) > 0 else -1.0
    out = []
    if len(L) == 2:
        # Position only: the target frame's origin, a point fixed in frame {2}.
        p = (inverse_transform(pre) @ T0F)[:3, 3]
        t = XNF[:3, 3]
        l2 = math.hypot(t[0], t[1])
        beta = math.atan2(s2 * t[1], t[0])
        if l2 <= STRUCTURE_TOL:
            return []
        for t1, g in _two_link(p[0], p[1], L[1].a, l2):
            t2 = s2 * (g - beta)
            out.append(np.array([t1 - L[0].theta, t2 - L[1].theta]))
        return out
    s3 = 1.0 if math.cos(L[2].alpha) > 0 else -1.0
    T03 = inverse_transform(pre) @ T0F @ inverse_transform(XNF)
    phi = math.atan2(T03[1, 0], T03[0, 0])  # angle of X3 in the plane
    for t1, g in _two_link(T03[0, 3], T03[1, 3], L[1].a, L[2].a):
        t2 = s2 * g
        t3 = s2 * s3 * (phi - t1 - g)
        out.append(np.array([t1 - L[0].theta, t2 - L[1].theta, t3 - L[2].theta]))
    return out
