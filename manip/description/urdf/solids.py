"""Solid primitives of the generated arms and their trimming against each other.

:class:`Shape` is one visual/collision primitive of a link (cylinder, box or sphere, with its
inertia from a density); :class:`Cylinder` and :class:`Ball` are the solids a rod is trimmed
against (:func:`trimmed`), so that nothing of one link pokes through a housing into the links
beyond it. Lengths are in metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from manip.spatial import FloatArray

if TYPE_CHECKING:
    import yourdfpy

#: The local Z axis.
Z_AXIS = np.array([0.0, 0.0, 1.0])
#: Geometric tolerance [m] and of unit-vector components.
EPS = 1e-9


@dataclass
class Shape:
    kind: str  # "cylinder" | "box" | "sphere"
    placement: FloatArray  # 4×4 in the link frame
    dims: tuple[float, ...]  # cylinder (radius, length), box (x, y, z), sphere (radius,)
    material: str

    def geometry(self) -> yourdfpy.Geometry:
        import yourdfpy

        if self.kind == "cylinder":
            return yourdfpy.Geometry(cylinder=yourdfpy.Cylinder(*self.dims))
        if self.kind == "box":
            return yourdfpy.Geometry(box=yourdfpy.Box(np.array(self.dims)))
        return yourdfpy.Geometry(sphere=yourdfpy.Sphere(*self.dims))

    def inertia(self, density: float) -> pin.Inertia:
        if self.kind == "cylinder":
            r, h = self.dims
            local = pin.Inertia.FromCylinder(density * math.pi * r * r * h, r, h)
        elif self.kind == "box":
            x, y, z = self.dims
            local = pin.Inertia.FromBox(density * x * y * z, x, y, z)
        else:
            (r,) = self.dims
            local = pin.Inertia.FromSphere(density * 4.0 / 3.0 * math.pi * r**3, r)
        return pin.SE3(self.placement[:3, :3], self.placement[:3, 3]).act(local)


def cross(a: FloatArray, b: FloatArray) -> FloatArray:
    return np.array(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    )


def norm(v: FloatArray) -> float:
    return math.sqrt(float(v @ v))


def frame_along(p0: FloatArray, p1: FloatArray) -> FloatArray:
    """Placement whose Z axis points from p0 to p1, origin at their midpoint."""
    u = p1 - p0
    u = u / norm(u)
    T = np.eye(4)
    if abs(u[2]) > 1.0 - 1e-12:  # along ±Z: keep the frame's axes (a clean URDF origin)
        T[:3, :3] = np.eye(3) if u[2] > 0 else np.diag([1.0, -1.0, -1.0])
    else:
        helper = np.array([1.0, 0.0, 0.0]) if abs(u[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        x = cross(helper, u)
        x /= norm(x)
        T[:3, 0], T[:3, 1], T[:3, 2] = x, cross(u, x), u
    T[:3, 3] = 0.5 * (p0 + p1)
    return T


def apply(T: FloatArray, p: FloatArray) -> FloatArray:
    return T[:3, :3] @ p + T[:3, 3]


def off_axis(p: FloatArray) -> float:
    """Distance of a point from the local Z axis."""
    return math.hypot(float(p[0]), float(p[1]))


def is_parallel(u: FloatArray) -> bool:
    return abs(float(u[2])) > 1.0 - EPS


@dataclass(frozen=True)
class Cylinder:
    """A cylinder of a link: axis through ``origin`` along unit ``axis``, from ``lo`` to ``hi``."""

    origin: FloatArray
    axis: FloatArray
    lo: float
    hi: float
    radius: float
    flat: bool = False  # box-like (a sleeve): a rod ends flush on a flat face

    def moved(self, T: FloatArray) -> Cylinder:
        return Cylinder(
            apply(T, self.origin), T[:3, :3] @ self.axis, self.lo, self.hi, self.radius, self.flat
        )

    @property
    def centre(self) -> FloatArray:
        return self.origin + 0.5 * (self.lo + self.hi) * self.axis

    def extent(self, u: FloatArray) -> float:
        """Half extent along the unit direction ``u``, from the centre."""
        c = abs(float(self.axis @ u))
        return 0.5 * (self.hi - self.lo) * c + self.radius * math.sqrt(max(0.0, 1.0 - c * c))

    def entry(self, p0: FloatArray, p1: FloatArray, r: float) -> float | None:
        """How far along the rod p0 → p1 (radius ``r``) it can go before its end disk leaves
        the outside of this cylinder, i.e. where it ends flush in it; ``None`` if it misses."""
        d = p1 - p0
        length = norm(d)
        if length < EPS:
            return None
        d = d / length
        u = self.axis
        c = float(d @ u)
        s = math.sqrt(max(0.0, 1.0 - c * c))
        R = (
            self.radius
            if self.flat
            else math.sqrt(max(self.radius**2 - r**2, 0.09 * self.radius**2))
        )
        lo, hi = self.lo + r * s, self.hi - r * s
        if hi < lo:
            lo = hi = 0.5 * (self.lo + self.hi)
        w = p0 - self.origin
        a0 = float(w @ u)
        if abs(c) < 1e-12:
            if not lo <= a0 <= hi:
                return None
            axial = (-math.inf, math.inf)
        else:
            t1, t2 = (lo - a0) / c, (hi - a0) / c
            axial = (min(t1, t2), max(t1, t2))
        wp, dp = w - a0 * u, d - c * u
        A, B, C = float(dp @ dp), 2.0 * float(wp @ dp), float(wp @ wp) - R * R
        if A < 1e-12:
            if C > 0:
                return None
            radial = (-math.inf, math.inf)
        else:
            disc = B * B - 4.0 * A * C
            if disc < 0:
                return None
            q = math.sqrt(disc)
            radial = ((-B - q) / (2 * A), (-B + q) / (2 * A))
        a, b = max(axial[0], radial[0], 0.0), min(axial[1], radial[1], length)
        return a if a <= b else None


@dataclass(frozen=True)
class Ball:
    """A sphere. ``clear``: a rod must keep its whole body out of it; else it may end flush in
    it (its end disk just inside)."""

    centre: FloatArray
    radius: float
    clear: bool = False

    def moved(self, T: FloatArray) -> Ball:
        return Ball(apply(T, self.centre), self.radius, self.clear)

    def entry(self, p0: FloatArray, p1: FloatArray, r: float) -> float | None:
        d = p1 - p0
        length = norm(d)
        d = d / length
        w = self.centre - p0
        t = float(w @ d)  # the centre's projection on the rod's axis
        if self.clear:  # the end disk (or the side) no nearer than the radius
            side = max(0.0, norm(w - t * d) - r)
            if side >= self.radius:
                return None
            s = t - math.sqrt(self.radius**2 - side**2)
            return max(s, 0.0) if s < length else None
        R = math.sqrt(max(self.radius**2 - r**2, 0.09 * self.radius**2))
        B, C = -2.0 * t, float(w @ w) - R * R
        disc = B * B - 4.0 * C
        if disc < 0:
            return None
        q = math.sqrt(disc)
        a, b = max((-B - q) / 2.0, 0.0), min((-B + q) / 2.0, length)
        return a if a <= b else None


Solid = Cylinder | Ball


def trimmed(
    points: list[FloatArray], r: float, end: list[Solid], start: list[Solid]
) -> list[tuple[FloatArray, FloatArray]]:
    """The segments of a polyline, cut where they enter ``end`` solids (walking forward) and
    where they leave ``start`` solids (walking back); segments wholly inside are dropped."""
    segs = [
        (points[k], points[k + 1])
        for k in range(len(points) - 1)
        if norm(points[k + 1] - points[k]) > EPS
    ]
    while segs and end:
        p0, p1 = segs[-1]
        hits = [s for s in (t.entry(p0, p1, r) for t in end) if s is not None]
        if not hits:
            break
        s = min(hits)
        if s <= EPS:
            segs.pop()
            continue
        segs[-1] = (p0, p0 + (p1 - p0) * (s / norm(p1 - p0)))
        break
    while segs and start:
        p0, p1 = segs[0]
        hits = [s for s in (t.entry(p1, p0, r) for t in start) if s is not None]
        if not hits:
            break
        s = min(hits)
        if s <= EPS:
            segs.pop(0)
            continue
        segs[0] = (p1 + (p0 - p1) * (s / norm(p1 - p0)), p1)
        break
    return [(a, b) for a, b in segs if norm(b - a) > 1e-6]


def normal_path(A: FloatArray, T_next: FloatArray, c_next: float) -> list[FloatArray]:
    """Points from ``A`` (on this link's Z axis) to the next joint's anchor, ``c_next`` along
    its axis from its origin, through the common normal of the two axes.

    For a D-H chain the normal's foot on this axis is the origin, so from the origin the path
    is "along the common normal, then along the next axis"; parallel axes take the normal
    through ``A``.
    """
    z1, p = T_next[:3, 2], T_next[:3, 3]
    B = p + c_next * z1
    n = cross(Z_AXIS, z1)
    if norm(n) < EPS:
        foot0, foot1 = A, B - float((B - A) @ Z_AXIS) * Z_AXIS
    else:
        # Solve s z0 − t z1 + w n = p: the feet are s z0 on this axis and p + t z1 on the next.
        s, t, _ = np.linalg.solve(np.column_stack([Z_AXIS, -z1, n]), p)
        foot0, foot1 = s * Z_AXIS, p + t * z1
    points = [A]
    for q in (foot0, foot1, B):
        if norm(q - points[-1]) > EPS:
            points.append(q)
    return points
