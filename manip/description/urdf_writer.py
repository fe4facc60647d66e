"""D-H table → URDF, written through yourdfpy's object model.

The URDF is the handover between a D-H description and every analysis: Pinocchio's own parser
loads it (see :mod:`manip.model.robot`). Its structure:

* ``base_link`` is the robot's base frame {B}; ``link1`` … ``linkN`` are the moving links, joint
  ``i`` (revolute or prismatic, always about/along the child's local Z) moving ``link{i}``;
  ``tool`` is the tool frame {T} (fixed to ``linkN``).
* ``dh_frame0`` … ``dh_frameN`` are fixed, geometry-free links carrying the D-H frames {0} … {N}
  exactly. In the modified convention ``link{i}`` and ``dh_frame{i}`` coincide; in the standard
  convention D-H frame {i} sits at the far end of link i (``D_X(a_i) R_X(α_i)`` from it).
* Geometry is made of primitives (cylinders and boxes; visual and collision geometry are the
  same), sized from a link radius ``r`` that tapers with the distance along the arm, from ``r`` at
  the base to ``(1 − taper) r`` at the tool (35 % thinner by default, as real arms are). It is
  built to be a conservative proxy of a real arm that does not touch itself where the real arm
  moves freely, so that self-collision checks (see
  :func:`manip.model.robot.set_self_collision_pairs`)
  report real contacts only. The rules:

  - **Housings.** A cylinder on each revolute axis (radius and half length ``1.3 r``); on each
    prismatic axis a square member, long enough to stay in the square sleeve (a tube) on the
    parent over the whole stroke.
  - **Rods** of radius ``r`` connect consecutive housings along the common normals and joint
    offsets (the D-H path), and *stop at the housings' surfaces* (their end disk just inside), so
    nothing of one link pokes through a housing into the links beyond it.
  - **Parallel axes.** A D-H table leaves the links of a run of parallel axes free to slide along
    the axes and lumps the run's lateral offset at one joint (the UR5's ``d4``, the PUMA's
    ``d3``). The run's first link (the upper arm) is put at that offset, beside the base column,
    as on the real arms; the others follow the D-H normals, and the housing between them is
    long enough to carry both.
  - **Knuckles.** Joints whose anchors coincide (a spherical wrist, a shoulder with intersecting
    axes) share one knuckle: one full housing, the later joints' housings nested inside it
    (``0.55 r``). When the first of them is a *roll* about the incoming link (axis 4 along the
    forearm, axis 1 along the base column) its housing becomes a collar on that link, set back
    from the knuckle, so that the tilt housing (axis 5, axis 2) is the knuckle and the tool side
    can tilt up to ≈ ±120° without touching the forearm.
  - **Tool end.** The tool flange is a thin disk (radius ``0.7 r``) behind the tool frame. The
    last joint's housing stays behind the flange, behind nothing but its own link, and outside
    the previous knuckle; near the tool it is a flange module of radius ``r`` (the Panda's link
    7), and with no room left (the UR5's, IRB 120's and KR 6's flange 2 r from the wrist) the
    flange stands for it.
  - **Base.** A pedestal (radius ``1.5 r``) below {B}. When the table puts {B} at the shoulder
    (the first housing hangs below it, Craig's PUMA 560 and Motoman frames) the first joint gets
    a turret column as tall as the upper arm down to the pedestal, as on floor-standing arms.
  - A prismatic member ends where a wider housing on its tip takes over; a roll joint coaxial
    with the member it sits on (a SCARA's quill) is no wider than the member, so it passes the
    sleeve.

* Inertias follow from that geometry and a density (solid bodies), summed per link with
  Pinocchio's spatial inertia algebra. The default density, 2000 kg/m³, is three quarters of
  aluminium's: the solid primitives are slimmer than the real links' shells and castings. It gives
  the generated UR5 and Panda 15.6 and 18.7 kg of moving links (example-robot-data's 17.0 and
  16.8 kg; Franka quotes ≈ 18 kg) and gravity torques at the reference poses 0.55–0.99 times the
  real arms' (see :mod:`manip.dynamics` for the comparison). The mass *distribution* stays that of
  primitives: light wrists, no motor in the PUMA's upper arm. (The earlier geometry, uniformly
  thick with rods running through the housings, used 900 kg/m³ for 0.63–1.39 times.)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

if TYPE_CHECKING:
    import yourdfpy

from manip.description.dh import DHTable
from manip.spatial import FloatArray

LINK_COLOR = (0.93, 0.55, 0.14, 1.0)
JOINT_COLOR = (0.35, 0.37, 0.40, 1.0)
BASE_COLOR = (0.20, 0.22, 0.25, 1.0)
TOOL_COLOR = (0.16, 0.45, 0.80, 1.0)

# Sizes, in multiples of the local link radius r.
HOUSING = 1.3  #: radius and half length of a joint housing
NESTED = 0.55  #: radius and half length of a housing nested in a knuckle
COLLAR_GAP = 0.7  #: free length of the link between a knuckle and the roll collar behind it
LAST_HOUSING = 1.0  #: radius of the last joint's housing when the tool is near it …
FLANGE_MODULE = 4.0  #: … within this distance
PEDESTAL = 1.5  #: radius of the base pedestal
FLANGE_RADIUS = 0.7
FLANGE_THICKNESS = 0.3
MEMBER = 0.7  #: half width of a prismatic member
SLEEVE_OUTER, SLEEVE_HALF_HEIGHT = 1.1, 1.0  #: a sleeve's bore is the member's size
QUILL = 0.6  #: radius of a roll housing coaxial with the prismatic member it sits on
KNUCKLE = 0.6  #: joint anchors closer than this share a knuckle
MIN_HOUSING = 0.5  #: a housing clipped shorter than this is left out

_Z = np.array([0.0, 0.0, 1.0])
_EPS = 1e-9


@dataclass(frozen=True)
class URDFOptions:
    """How a D-H table is dressed with geometry and mass.

    Attributes:
        link_radius: Radius of the link cylinders at the base [m]; ``None`` sizes it from the arm
            (3.5 % of the summed link lengths and offsets, clamped to [0.01, 0.06] m).
        density: Density of the solid primitives [kg/m³]; the default, 2000, gives the UR5 and
            Panda their real masses and gravity torques (see the module docs).
        base_height: Height of the base pedestal [m]; ``None`` for ``2 × link_radius``.
        taper: How much thinner the links are at the tool than at the base (a fraction; the
            radius falls linearly with the distance along the arm).
    """

    link_radius: float | None = None
    density: float = 2000.0
    base_height: float | None = None
    taper: float = 0.35

    def radius_for(self, table: DHTable) -> float:
        if self.link_radius is not None:
            return float(self.link_radius)
        size = float(np.abs(table.base[:3, 3]).sum() + np.abs(table.tool[:3, 3]).sum())
        for link in table.links:
            size += abs(link.a) + abs(link.d)
            if not link.is_revolute:
                size += abs(link.upper - link.lower)
        return float(min(max(0.035 * size, 0.01), 0.06))


@dataclass
class _Shape:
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


def _cross(a: FloatArray, b: FloatArray) -> FloatArray:
    return np.array(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    )


def _norm(v: FloatArray) -> float:
    return math.sqrt(float(v @ v))


def _frame_along(p0: FloatArray, p1: FloatArray) -> FloatArray:
    """Placement whose Z axis points from p0 to p1, origin at their midpoint."""
    u = p1 - p0
    u = u / _norm(u)
    T = np.eye(4)
    if abs(u[2]) > 1.0 - 1e-12:  # along ±Z: keep the frame's axes (a clean URDF origin)
        T[:3, :3] = np.eye(3) if u[2] > 0 else np.diag([1.0, -1.0, -1.0])
    else:
        helper = np.array([1.0, 0.0, 0.0]) if abs(u[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        x = _cross(helper, u)
        x /= _norm(x)
        T[:3, 0], T[:3, 1], T[:3, 2] = x, _cross(u, x), u
    T[:3, 3] = 0.5 * (p0 + p1)
    return T


def _apply(T: FloatArray, p: FloatArray) -> FloatArray:
    return T[:3, :3] @ p + T[:3, 3]


def _off_axis(p: FloatArray) -> float:
    """Distance of a point from the local Z axis."""
    return math.hypot(float(p[0]), float(p[1]))


def _parallel(u: FloatArray) -> bool:
    return abs(float(u[2])) > 1.0 - _EPS


# ---------------------------------------------------------------------- solids for trimming
@dataclass(frozen=True)
class _Cylinder:
    """A cylinder of a link: axis through ``origin`` along unit ``axis``, from ``lo`` to ``hi``."""

    origin: FloatArray
    axis: FloatArray
    lo: float
    hi: float
    radius: float
    flat: bool = False  # box-like (a sleeve): a rod ends flush on a flat face

    def moved(self, T: FloatArray) -> _Cylinder:
        return _Cylinder(
            _apply(T, self.origin), T[:3, :3] @ self.axis, self.lo, self.hi, self.radius, self.flat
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
        length = _norm(d)
        if length < _EPS:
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
class _Ball:
    """A sphere. ``clear``: a rod must keep its whole body out of it; else it may end flush in
    it (its end disk just inside)."""

    centre: FloatArray
    radius: float
    clear: bool = False

    def moved(self, T: FloatArray) -> _Ball:
        return _Ball(_apply(T, self.centre), self.radius, self.clear)

    def entry(self, p0: FloatArray, p1: FloatArray, r: float) -> float | None:
        d = p1 - p0
        length = _norm(d)
        d = d / length
        w = self.centre - p0
        t = float(w @ d)  # the centre's projection on the rod's axis
        if self.clear:  # the end disk (or the side) no nearer than the radius
            side = max(0.0, _norm(w - t * d) - r)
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


_Solid = _Cylinder | _Ball


def _trimmed(
    points: list[FloatArray], r: float, end: list[_Solid], start: list[_Solid]
) -> list[tuple[FloatArray, FloatArray]]:
    """The segments of a polyline, cut where they enter ``end`` solids (walking forward) and
    where they leave ``start`` solids (walking back); segments wholly inside are dropped."""
    segs = [
        (points[k], points[k + 1])
        for k in range(len(points) - 1)
        if _norm(points[k + 1] - points[k]) > _EPS
    ]
    while segs and end:
        p0, p1 = segs[-1]
        hits = [s for s in (t.entry(p0, p1, r) for t in end) if s is not None]
        if not hits:
            break
        s = min(hits)
        if s <= _EPS:
            segs.pop()
            continue
        segs[-1] = (p0, p0 + (p1 - p0) * (s / _norm(p1 - p0)))
        break
    while segs and start:
        p0, p1 = segs[0]
        hits = [s for s in (t.entry(p1, p0, r) for t in start) if s is not None]
        if not hits:
            break
        s = min(hits)
        if s <= _EPS:
            segs.pop(0)
            continue
        segs[0] = (p1 + (p0 - p1) * (s / _norm(p1 - p0)), p1)
        break
    return [(a, b) for a, b in segs if _norm(b - a) > 1e-6]


def _normal_path(A: FloatArray, T_next: FloatArray, c_next: float) -> list[FloatArray]:
    """Points from ``A`` (on this link's Z axis) to the next joint's anchor, ``c_next`` along
    its axis from its origin, through the common normal of the two axes.

    For a D-H chain the normal's foot on this axis is the origin, so from the origin the path
    is "along the common normal, then along the next axis"; parallel axes take the normal
    through ``A``.
    """
    z1, p = T_next[:3, 2], T_next[:3, 3]
    B = p + c_next * z1
    n = _cross(_Z, z1)
    if _norm(n) < _EPS:
        foot0, foot1 = A, B - float((B - A) @ _Z) * _Z
    else:
        # Solve s z0 − t z1 + w n = p: the feet are s z0 on this axis and p + t z1 on the next.
        s, t, _ = np.linalg.solve(np.column_stack([_Z, -z1, n]), p)
        foot0, foot1 = s * _Z, p + t * z1
    points = [A]
    for q in (foot0, foot1, B):
        if _norm(q - points[-1]) > _EPS:
            points.append(q)
    return points


# ---------------------------------------------------------------------- layout of the arm
@dataclass
class _Link:
    radius: float
    shapes: list[_Shape] = field(default_factory=list)

    def rod(self, p0: FloatArray, p1: FloatArray) -> None:
        self.shapes.append(
            _Shape("cylinder", _frame_along(p0, p1), (self.radius, _norm(p1 - p0)), "link")
        )

    def cylinder(self, c: _Cylinder, material: str) -> None:
        p0, p1 = c.origin + c.lo * c.axis, c.origin + c.hi * c.axis
        self.shapes.append(
            _Shape("cylinder", _frame_along(p0, p1), (c.radius, c.hi - c.lo), material)
        )


class _Layout:
    """Geometry of every link of a D-H arm (the rules are in the module docstring).

    Body ``i`` is ``base_link`` for 0 and ``link{i}`` else; joint ``j`` (1 … N) moves body ``j``;
    ``T[i]`` places joint ``i + 1`` in body ``i`` and ``T_tool`` the tool in body N. A joint's
    *anchor* is the point of its axis where its links attach (``c[j]`` along it from its origin).
    """

    def __init__(self, table: DHTable, r: float, options: URDFOptions) -> None:
        self.T, self.T_tool = table.joint_placements()
        self.n = n = table.dof
        self.links_dh = table.links
        self.rev = [link.is_revolute for link in table.links]
        self.r = r
        self._taper(options.taper)
        self.c = [0.0] * (n + 2)
        self.span_extra: dict[int, float] = {}  # joint → lateral of the upper arm arriving
        self._parallel_runs()
        for j in range(1, n + 1):  # a sleeve sits where the member's tip is at its lowest
            if not self.rev[j - 1]:
                self.c[j] = min(table.links[j - 1].lower, 0.0)
        self.housing: dict[int, _Cylinder | None] = {}
        self._housings()
        self.paths = [self._path(i) for i in range(n + 1)]
        self.groups: list[list[int]] = []
        self.collars: dict[int, float] = {}  # roll joint → signed set-back of its collar
        self.nested: set[int] = set()
        self._knuckles()
        self.flange_radius = FLANGE_RADIUS
        self._quill_rolls()
        self._last_housing()
        self.flange = _Cylinder(
            _apply(self.T_tool, np.zeros(3)),
            self.T_tool[:3, 2].copy(),
            -FLANGE_THICKNESS * self.rb[n],
            0.0,
            self.flange_radius * self.rb[n],
        )
        self.bodies = [_Link(self.rb[i]) for i in range(n + 1)]
        for j in range(1, n + 1):
            if self.housing[j] is not None:
                self.bodies[j].cylinder(self.housing[j], "joint")
        self._base(options.base_height)
        self._prismatic()
        self._rods()

    # -- sizes
    def _taper(self, taper: float) -> None:
        """Link radii falling linearly with the distance along the D-H path."""
        n = self.n
        lengths = []
        for i in range(n + 1):
            pts = _normal_path(np.zeros(3), self.T[i] if i < n else self.T_tool, 0.0)
            lengths.append(sum(_norm(pts[k + 1] - pts[k]) for k in range(len(pts) - 1)))
        s = np.concatenate([[0.0], np.cumsum(lengths)])
        total = float(s[-1])
        self.rb = [self.r] + [
            self.r * (1.0 - taper * (float(s[j]) / total if total > 0 else 0.0))
            for j in range(1, n + 1)
        ]

    def anchor(self, j: int) -> FloatArray:
        return self.c[j] * _Z

    def anchor_in_parent(self, j: int) -> FloatArray:
        return _apply(self.T[j - 1], self.anchor(j))

    # -- rules
    def _parallel_runs(self) -> None:
        """Put the first link of each run of parallel revolute axes at the run's lateral offset."""
        T, rev, n = self.T, self.rev, self.n
        j = 1
        while j <= n:
            b = j
            while b < n and rev[b - 1] and rev[b] and _parallel(T[b][:3, 2]):
                b += 1
            if b > j:
                M = np.eye(4)
                for k in range(j, b):
                    M = M @ T[k]
                lateral = float(M[2, 3])  # joint b's origin along axis j
                self.c[j] = lateral
                if b > j + 1:  # the upper arm arrives at joint j + 1 off its D-H normal
                    self.span_extra[j + 1] = lateral - float(T[j][2, 3])
            j = b + 1

    def _housings(self) -> None:
        for j in range(1, self.n + 1):
            if not self.rev[j - 1]:
                self.housing[j] = None
                continue
            rj = self.rb[j]
            lo, hi = self.c[j] - HOUSING * rj, self.c[j] + HOUSING * rj
            if j in self.span_extra:  # carry the upper arm and the forearm
                up = self.span_extra[j]
                lo = min(lo, up - self.rb[j - 1], -rj)
                hi = max(hi, up + self.rb[j - 1], rj)
            self.housing[j] = _Cylinder(np.zeros(3), _Z.copy(), lo, hi, HOUSING * rj)

    def _path(self, i: int) -> list[FloatArray]:
        A = np.zeros(3) if i == 0 or not self.rev[i - 1] else self.anchor(i)  # a member: its tip
        if i == self.n:
            return _normal_path(A, self.T_tool, 0.0)
        if i + 1 in self.span_extra:  # the upper arm of a run: straight, at its offset
            return [A, _apply(self.T[i], self.span_extra[i + 1] * _Z)]
        return _normal_path(A, self.T[i], self.c[i + 1])

    def _knuckles(self) -> None:
        """Group joints with coincident anchors; nest the later housings; collar a roll joint."""
        n, rev, rb = self.n, self.rev, self.rb
        j = 1
        while j <= n:
            g = [j]
            while (
                g[-1] < n
                and rev[g[-1] - 1]
                and rev[g[-1]]
                and _norm(self.anchor_in_parent(g[-1] + 1) - self.anchor(g[-1]))
                < KNUCKLE * rb[g[-1]]
            ):
                g.append(g[-1] + 1)
            self.groups.append(g)
            j = g[-1] + 1
        self.group_of = {m: g for g in self.groups for m in g}
        for g in self.groups:
            if len(g) < 2:
                continue
            a = k = g[0]
            incoming = self.paths[a - 1]
            length = _norm(incoming[-1] - incoming[-2]) if len(incoming) >= 2 else 0.0
            if length > _EPS:
                d = self.T[a - 1][:3, :3].T @ ((incoming[-1] - incoming[-2]) / length)
                knuckle = self.housing[a + 1].moved(self.T[a])
                setback = knuckle.extent(_Z) + COLLAR_GAP * rb[a]
                collar = 2.0 * HOUSING * rb[a]
                if _parallel(d) and length > setback + collar + 0.5 * rb[a]:
                    back = -1.0 if d[2] > 0 else 1.0
                    lo, hi = (
                        (setback, setback + collar) if back > 0 else (-setback - collar, -setback)
                    )
                    self.housing[a] = _Cylinder(np.zeros(3), _Z.copy(), lo, hi, HOUSING * rb[a])
                    self.collars[a] = back * setback
                    k = a + 1
            for m in g:
                if m > k:
                    self.housing[m] = _Cylinder(
                        np.zeros(3), _Z.copy(), -NESTED * rb[m], NESTED * rb[m], NESTED * rb[m]
                    )
                    self.nested.add(m)

    def _quill_rolls(self) -> None:
        for j in range(2, self.n + 1):
            h = self.housing[j]
            if self.rev[j - 1] and not self.rev[j - 2] and h is not None:
                T = self.T[j - 1]
                if _parallel(T[:3, 2]) and _off_axis(_apply(T, self.anchor(j))) < 0.1 * self.rb[j]:
                    self.housing[j] = _Cylinder(h.origin, h.axis, h.lo, h.hi, QUILL * self.rb[j])
                    if j == self.n:  # and the flange it turns
                        self.flange_radius = min(self.flange_radius, QUILL)

    def _last_housing(self) -> None:
        """Behind the flange, not behind the link arriving across it, outside the last knuckle."""
        n, rb = self.n, self.rb
        h = self.housing[n]
        if h is None or n - 1 in self.collars:  # none, or the knuckle behind a roll collar
            return
        lo, hi = h.lo, h.hi
        p, z = self.T_tool[:3, 3], self.T_tool[:3, 2]
        if _off_axis(p) < 0.1 * rb[n] and _parallel(z):
            f, out = float(p[2]), 1.0 if z[2] > 0 else -1.0
            if out > 0:
                hi = min(hi, f - FLANGE_THICKNESS * rb[n])
            else:
                lo = max(lo, f + FLANGE_THICKNESS * rb[n])
            incoming = self.paths[n - 1]
            if len(incoming) >= 2:
                d = self.T[n - 1][:3, :3].T @ (incoming[-1] - incoming[-2])
                if abs(float(d[2])) < _EPS * max(1.0, _norm(d)):  # arriving across the axis
                    if out > 0:
                        lo = max(lo, self.c[n] - rb[n - 1])
                    else:
                        hi = min(hi, self.c[n] + rb[n - 1])
            previous = self.housing.get(n - 1)
            if n >= 2 and previous is not None and n not in self.nested:
                prev = previous.moved(np.linalg.inv(self.T[n - 1]))
                q = prev.centre
                if _off_axis(q) < 0.1 * rb[n]:  # the previous knuckle is on this axis
                    clear = prev.extent(_Z) + rb[n - 1]
                    if q[2] < f:
                        lo = max(lo, float(q[2]) + clear)
                    else:
                        hi = min(hi, float(q[2]) - clear)
        radius = h.radius
        if _norm(p - self.anchor(n)) < FLANGE_MODULE * rb[n]:  # a flange module, not an elbow
            radius = min(radius, LAST_HOUSING * rb[n])
        if hi - lo < MIN_HOUSING * rb[n]:
            self.housing[n] = None
        else:
            self.housing[n] = _Cylinder(h.origin, h.axis, lo, hi, radius)

    def _base(self, base_height: float | None) -> None:
        r, T0 = self.r, self.T[0]
        top = 0.0
        first = self.housing[1]
        if first is not None and _parallel(T0[:3, 2]) and _off_axis(T0[:3, 3]) < _EPS:
            h1 = first.moved(T0)
            bottom = float(h1.centre[2]) - h1.extent(_Z)
            if bottom < 0.0:  # {B} at the shoulder: a turret as tall as the upper arm
                long = [_norm(T[:3, 3]) for T in self.T[1:]]
                long = [x for x in long if x > 2.0 * HOUSING * r]
                top = -(long[0] if long else 2.0 * HOUSING * r)
                to_body = np.linalg.inv(T0)
                self.bodies[1].rod(_apply(to_body, bottom * _Z), _apply(to_body, top * _Z))
        h = base_height if base_height is not None else 2.0 * r
        self.bodies[0].cylinder(
            _Cylinder(np.zeros(3), _Z.copy(), top - h, top, PEDESTAL * r), "base"
        )

    def _prismatic(self) -> None:
        """Members on the moving links, square sleeves (tubes) on their parents."""
        n, rb = self.n, self.rb
        for j in range(1, n + 1):
            link = self.links_dh[j - 1]
            if self.rev[j - 1]:
                continue
            # long enough to stay in the sleeve over the whole stroke
            full = max(link.upper - self.c[j], 2.0 * rb[j])
            length = full
            tip = self.housing.get(j + 1) if j < n else None
            if tip is not None and tip.radius > MEMBER * rb[j]:
                s = tip.moved(self.T[j]).entry(-full * _Z, np.zeros(3), MEMBER * rb[j])
                if s is not None and s > 0.5 * full:
                    length = s
            P = np.eye(4)
            P[2, 3] = -full + 0.5 * length
            w = 2.0 * MEMBER * rb[j]
            self.bodies[j].shapes.append(_Shape("box", P, (w, w, length), "joint"))
            inner, outer, half = self._sleeve(j)
            mid, wall = 0.5 * (inner + outer), outer - inner
            for x, y, dims in (
                (mid, 0.0, (wall, 2 * outer, 2 * half)),
                (-mid, 0.0, (wall, 2 * outer, 2 * half)),
                (0.0, mid, (2 * inner, wall, 2 * half)),
                (0.0, -mid, (2 * inner, wall, 2 * half)),
            ):
                D = np.eye(4)
                D[:3, 3] = x, y, self.c[j]
                self.bodies[j - 1].shapes.append(_Shape("box", self.T[j - 1] @ D, dims, "link"))

    def _sleeve(self, j: int) -> tuple[float, float, float]:
        rp = self.rb[j - 1]
        inner = MEMBER * self.rb[j]  # the member slides in it
        return inner, max(SLEEVE_OUTER * rp, inner + 0.3 * rp), SLEEVE_HALF_HEIGHT * rp

    def _end_solids(self, i: int) -> list[_Solid]:
        """What a rod of body i runs into at the next joint (in body i's frame)."""
        n = self.n
        if i == n:
            return [self.flange]
        j = i + 1
        if not self.rev[j - 1]:
            _, outer, half = self._sleeve(j)
            T, c = self.T[i], self.c[j]
            return [_Cylinder(T[:3, 3].copy(), T[:3, 2].copy(), c - half, c + half, outer, True)]
        out: list[_Solid] = []
        h = self.housing[j]
        if h is not None:
            out.append(h.moved(self.T[i]))
        elif j == n:
            out.append(self.flange.moved(self.T[i]))
        later = [m for m in self.group_of[j] if m > j and m in self.nested]
        if later:  # keep clear of housings nested further on (links not adjacent to i)
            radius = math.sqrt(2.0) * NESTED * self.rb[max(later)] + 0.05 * self.rb[i]
            out.append(_Ball(self.anchor_in_parent(j), radius, clear=True))
        return out

    def _rods(self) -> None:
        for i in range(self.n + 1):
            start: list[_Solid] = []
            h = self.housing.get(i)
            if i > 0 and h is not None and i not in self.collars:
                start.append(h)
            for p0, p1 in _trimmed(self.paths[i], self.rb[i], self._end_solids(i), start):
                self.bodies[i].rod(p0, p1)
            if i in self.collars:  # the roll link from its collar to the knuckle
                stub = [self.collars[i] * _Z, np.zeros(3)]
                knuckle = self.housing[i + 1].moved(self.T[i])
                solids: list[_Solid] = [knuckle]
                if any(m > i + 1 for m in self.group_of[i] if m in self.nested):
                    # links beyond the knuckle leave from inside it: stop at its surface
                    solids.append(_Ball(np.zeros(3), knuckle.extent(_Z), clear=True))
                for p0, p1 in _trimmed(stub, self.rb[i], solids, []):
                    self.bodies[i].rod(p0, p1)


# ---------------------------------------------------------------------- URDF
def _link(name: str, shapes: list[_Shape], density: float) -> yourdfpy.Link:
    import yourdfpy

    visuals, collisions = [], []
    total: pin.Inertia | None = None
    for k, shape in enumerate(shapes):
        material = yourdfpy.Material(name=shape.material)
        visuals.append(
            yourdfpy.Visual(
                name=f"{name}_visual{k}",
                origin=shape.placement,
                geometry=shape.geometry(),
                material=material,
            )
        )
        collisions.append(
            yourdfpy.Collision(
                name=f"{name}_collision{k}", origin=shape.placement, geometry=shape.geometry()
            )
        )
        inertia = shape.inertia(density)
        total = inertia if total is None else total + inertia
    inertial = None
    if total is not None and total.mass > 0:
        origin = np.eye(4)
        origin[:3, 3] = total.lever
        inertial = yourdfpy.Inertial(origin=origin, mass=float(total.mass), inertia=total.inertia)
    return yourdfpy.Link(name=name, inertial=inertial, visuals=visuals, collisions=collisions)


def _fixed(name: str, parent: str, child: str, origin: FloatArray) -> yourdfpy.Joint:
    import yourdfpy

    return yourdfpy.Joint(name=name, type="fixed", parent=parent, child=child, origin=origin)


def table_to_urdf(table: DHTable, options: URDFOptions | None = None) -> yourdfpy.URDF:
    """Build the URDF of a D-H table (structure in the module docstring).

    Args:
        table: The arm.
        options: Geometry and mass settings.

    Returns:
        A :class:`yourdfpy.URDF` (no scene graph built); ``urdf_string`` writes its XML.
    """
    import yourdfpy

    options = options or URDFOptions()
    layout = _Layout(table, options.radius_for(table), options)
    density = options.density
    origins, tool_origin = layout.T, layout.T_tool
    dh_offsets = table.dh_frame_offsets()
    names = table.joint_names
    n = table.dof

    links: list[yourdfpy.Link] = [_link("base_link", layout.bodies[0].shapes, density)]
    joints: list[yourdfpy.Joint] = []
    links.append(yourdfpy.Link(name="dh_frame0"))
    joints.append(_fixed("dh_frame0_fixed", "base_link", "dh_frame0", table.base))
    for i, link in enumerate(table.links):
        child = f"link{i + 1}"
        links.append(_link(child, layout.bodies[i + 1].shapes, density))
        parent = "base_link" if i == 0 else f"link{i}"
        limit = yourdfpy.Limit(
            effort=0.0 if link.effort is None else link.effort,
            velocity=0.0 if link.velocity is None else link.velocity,
            lower=link.lower,
            upper=link.upper,
        )
        joints.append(
            yourdfpy.Joint(
                name=names[i],
                type=link.joint,
                parent=parent,
                child=child,
                origin=origins[i],
                axis=np.array([0.0, 0.0, 1.0]),
                limit=limit,
            )
        )
        links.append(yourdfpy.Link(name=f"dh_frame{i + 1}"))
        joints.append(_fixed(f"dh_frame{i + 1}_fixed", child, f"dh_frame{i + 1}", dh_offsets[i]))

    flange = layout.flange.moved(np.linalg.inv(tool_origin))  # in the tool frame
    tool = _Link(layout.rb[n])
    tool.cylinder(flange, "tool")
    links.append(_link("tool", tool.shapes, density))
    joints.append(_fixed("tool_fixed", f"link{n}", "tool", tool_origin))

    materials = [
        yourdfpy.Material(name=key, color=yourdfpy.Color(np.array(rgba)))
        for key, rgba in (
            ("link", LINK_COLOR),
            ("joint", JOINT_COLOR),
            ("base", BASE_COLOR),
            ("tool", TOOL_COLOR),
        )
    ]
    robot = yourdfpy.Robot(name=table.name, links=links, joints=joints, materials=materials)
    return yourdfpy.URDF(robot=robot, build_scene_graph=False, load_meshes=False)


def urdf_string(table: DHTable, options: URDFOptions | None = None) -> str:
    """The URDF XML of a D-H table (see :func:`table_to_urdf`)."""
    urdf = table_to_urdf(table, options)
    # yourdfpy builds the XML tree; lxml serialises it (yourdfpy's write_xml_string drops options).
    from lxml import etree

    tree = urdf.write_xml()
    return etree.tostring(tree, pretty_print=True, xml_declaration=True, encoding="UTF-8").decode()
