"""Arms whose workspace has a closed form, and those forms: the analytic cases of the workspace
tests (each built once, here).

* the planar 2R arm of the catalog with full joints: an annulus, π((l1 + l2)² − (l1 − l2)²);
* the same arm with θ1 ∈ [0, π/2]: :func:`quarter_area` (a one-dimensional integral);
* a spherical RRP arm (full θ1, θ2, a prismatic stroke r1 … r2): a spherical shell,
  4/3 π (r2³ − r1³);
* a cylindrical RPP arm (full θ1, a vertical stroke h1 … h2, a radial stroke r1 … r2): a
  cylindrical shell, π (r2² − r1²)(h2 − h1).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import quad

import manip
from manip.description import catalog
from manip.description.dh import DHLink, DHTable, tool_from_xyz_rpy

L1, L2 = catalog.PLANAR2R_L1, catalog.PLANAR2R_L2


def annulus_area() -> float:
    """The planar 2R arm's workspace with full joints [m²]."""
    return math.pi * ((L1 + L2) ** 2 - (L1 - L2) ** 2)


def quarter_arm() -> manip.Robot:
    """The planar 2R arm with θ1 ∈ [0, π/2] (θ2 full)."""
    table = DHTable(
        links=(DHLink("revolute", lower=0.0, upper=math.pi / 2), DHLink("revolute", a=L1)),
        tool=tool_from_xyz_rpy([L2, 0, 0]),
        name="planar2r_quarter",
    )
    return manip.load(table)


def quarter_area() -> float:
    """θ1 ∈ [0, π/2], θ2 full. For fixed θ1 the tip runs round the circle of radius l2 about the
    elbow l1·u(θ1); a point at distance ρ and polar angle ψ is on it when ψ − θ1 = ±δ(ρ),
    cos δ = (ρ² + l1² − l2²) / (2 ρ l1). So ψ ∈ [−δ, π/2 − δ] ∪ [δ, π/2 + δ]: an angular measure
    of π/2 + min(2δ, π/2) (δ stays below 3π/4 here, no wrap-around), and the area is
    ∫ ρ (π/2 + min(2δ(ρ), π/2)) dρ over l1 − l2 ≤ ρ ≤ l1 + l2. The kinks (2δ = π/2) are at the
    roots of ρ² − √2 l1 ρ + (l1² − l2²) = 0."""

    def measure(rho: float) -> float:
        c = (rho * rho + L1 * L1 - L2 * L2) / (2 * rho * L1)
        delta = math.acos(min(1.0, max(-1.0, c)))
        return rho * (math.pi / 2 + min(2 * delta, math.pi / 2))

    kinks = sorted(np.roots([1.0, -math.sqrt(2) * L1, L1 * L1 - L2 * L2]).real)
    area, _ = quad(measure, L1 - L2, L1 + L2, points=kinks, limit=200, epsabs=1e-12)
    return area


def spherical_rrp(r1: float, r2: float) -> manip.Robot:
    """θ1 about Z0, θ2 about the horizontal Z2 through the same point, d3 along the boom Z3
    (modified D-H, all offsets zero): the tool sits at distance d3 from the base origin."""
    table = DHTable(
        links=(
            DHLink("revolute"),
            DHLink("revolute", alpha=-math.pi / 2),
            DHLink("prismatic", alpha=math.pi / 2, lower=r1, upper=r2),
        ),
        name="spherical_rrp",
    )
    return manip.load(table)


def shell_volume(r1: float, r2: float) -> float:
    """The spherical RRP arm's workspace [m³]."""
    return 4 / 3 * math.pi * (r2**3 - r1**3)


def cylindrical_rpp(h: tuple[float, float], r: tuple[float, float]) -> manip.Robot:
    """θ1 about Z0, d2 along Z0 (the height), d3 along the horizontal Z3 (the radius; modified
    D-H, α2 = −π/2, no offsets): the tool sits at height d2 and distance d3 from the axis."""
    table = DHTable(
        links=(
            DHLink("revolute"),
            DHLink("prismatic", lower=h[0], upper=h[1]),
            DHLink("prismatic", alpha=-math.pi / 2, lower=r[0], upper=r[1]),
        ),
        name="cylindrical_rpp",
    )
    return manip.load(table)


def cylinder_volume(h: tuple[float, float], r: tuple[float, float]) -> float:
    """The cylindrical RPP arm's workspace [m³]."""
    return math.pi * (r[1] ** 2 - r[0] ** 2) * (h[1] - h[0])
