"""The layout of a generated arm: which primitives dress each link of a D-H table, and where.

The URDF (:mod:`manip.description.urdf.writer`) is the handover between a D-H description and
every analysis: Pinocchio's own parser loads it (see :mod:`manip.model.load`). Its structure:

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
  :func:`manip.model.self_collision.set_self_collision_pairs`)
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

import numpy as np

from manip.description.dh import DHTable
from manip.description.urdf.solids import (
    EPS,
    Z_AXIS,
    Ball,
    Cylinder,
    Shape,
    Solid,
    apply,
    frame_along,
    is_parallel,
    norm,
    normal_path,
    off_axis,
    trimmed,
)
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
class LinkShapes:
    radius: float
    shapes: list[Shape] = field(default_factory=list)

    def rod(self, p0: FloatArray, p1: FloatArray) -> None:
        self.shapes.append(
            Shape("cylinder", frame_along(p0, p1), (self.radius, norm(p1 - p0)), "link")
        )

    def cylinder(self, c: Cylinder, material: str) -> None:
        p0, p1 = c.origin + c.lo * c.axis, c.origin + c.hi * c.axis
        self.shapes.append(
            Shape("cylinder", frame_along(p0, p1), (c.radius, c.hi - c.lo), material)
        )


class Layout:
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
        self.housing: dict[int, Cylinder | None] = {}
        self._housings()
        self.paths = [self._path(i) for i in range(n + 1)]
        self.groups: list[list[int]] = []
        self.collars: dict[int, float] = {}  # roll joint → signed set-back of its collar
        self.nested: set[int] = set()
        self._knuckles()
        self.flange_radius = FLANGE_RADIUS
        self._quill_rolls()
        self._last_housing()
        self.flange = Cylinder(
            apply(self.T_tool, np.zeros(3)),
            self.T_tool[:3, 2].copy(),
            -FLANGE_THICKNESS * self.rb[n],
            0.0,
            self.flange_radius * self.rb[n],
        )
        self.bodies = [LinkShapes(self.rb[i]) for i in range(n + 1)]
        for j in range(1, n + 1):
            housing = self.housing[j]
            if housing is not None:
                self.bodies[j].cylinder(housing, "joint")
        self._base(options.base_height)
        self._prismatic()
        self._rods()

    # -- sizes
    def _taper(self, taper: float) -> None:
        """Link radii falling linearly with the distance along the D-H path."""
        n = self.n
        lengths = []
        for i in range(n + 1):
            pts = normal_path(np.zeros(3), self.T[i] if i < n else self.T_tool, 0.0)
            lengths.append(sum(norm(pts[k + 1] - pts[k]) for k in range(len(pts) - 1)))
        s = np.concatenate([[0.0], np.cumsum(lengths)])
        total = float(s[-1])
        self.rb = [self.r] + [
            self.r * (1.0 - taper * (float(s[j]) / total if total > 0 else 0.0))
            for j in range(1, n + 1)
        ]

    def anchor(self, j: int) -> FloatArray:
        return self.c[j] * Z_AXIS

    def anchor_in_parent(self, j: int) -> FloatArray:
        return apply(self.T[j - 1], self.anchor(j))

    # -- rules
    def _parallel_runs(self) -> None:
        """Put the first link of each run of parallel revolute axes at the run's lateral offset."""
        T, rev, n = self.T, self.rev, self.n
        j = 1
        while j <= n:
            b = j
            while b < n and rev[b - 1] and rev[b] and is_parallel(T[b][:3, 2]):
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
            self.housing[j] = Cylinder(np.zeros(3), Z_AXIS.copy(), lo, hi, HOUSING * rj)

    def _path(self, i: int) -> list[FloatArray]:
        A = np.zeros(3) if i == 0 or not self.rev[i - 1] else self.anchor(i)  # a member: its tip
        if i == self.n:
            return normal_path(A, self.T_tool, 0.0)
        if i + 1 in self.span_extra:  # the upper arm of a run: straight, at its offset
            return [A, apply(self.T[i], self.span_extra[i + 1] * Z_AXIS)]
        return normal_path(A, self.T[i], self.c[i + 1])

    def _grouped_housing(self, j: int) -> Cylinder:
        """The housing of joint ``j`` of a knuckle group (a revolute joint: it has one)."""
        housing = self.housing[j]
        assert housing is not None, f"joint {j} of a knuckle has no housing"
        return housing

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
                and norm(self.anchor_in_parent(g[-1] + 1) - self.anchor(g[-1]))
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
            length = norm(incoming[-1] - incoming[-2]) if len(incoming) >= 2 else 0.0
            if length > EPS:
                d = self.T[a - 1][:3, :3].T @ ((incoming[-1] - incoming[-2]) / length)
                knuckle = self._grouped_housing(a + 1).moved(self.T[a])
                setback = knuckle.extent(Z_AXIS) + COLLAR_GAP * rb[a]
                collar = 2.0 * HOUSING * rb[a]
                if is_parallel(d) and length > setback + collar + 0.5 * rb[a]:
                    back = -1.0 if d[2] > 0 else 1.0
                    lo, hi = (
                        (setback, setback + collar) if back > 0 else (-setback - collar, -setback)
                    )
                    self.housing[a] = Cylinder(np.zeros(3), Z_AXIS.copy(), lo, hi, HOUSING * rb[a])
                    self.collars[a] = back * setback
                    k = a + 1
            for m in g:
                if m > k:
                    self.housing[m] = Cylinder(
                        np.zeros(3), Z_AXIS.copy(), -NESTED * rb[m], NESTED * rb[m], NESTED * rb[m]
                    )
                    self.nested.add(m)

    def _quill_rolls(self) -> None:
        for j in range(2, self.n + 1):
            h = self.housing[j]
            if self.rev[j - 1] and not self.rev[j - 2] and h is not None:
                T = self.T[j - 1]
                if is_parallel(T[:3, 2]) and off_axis(apply(T, self.anchor(j))) < 0.1 * self.rb[j]:
                    self.housing[j] = Cylinder(h.origin, h.axis, h.lo, h.hi, QUILL * self.rb[j])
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
        if off_axis(p) < 0.1 * rb[n] and is_parallel(z):
            f, out = float(p[2]), 1.0 if z[2] > 0 else -1.0
            if out > 0:
                hi = min(hi, f - FLANGE_THICKNESS * rb[n])
            else:
                lo = max(lo, f + FLANGE_THICKNESS * rb[n])
            incoming = self.paths[n - 1]
            if len(incoming) >= 2:
                d = self.T[n - 1][:3, :3].T @ (incoming[-1] - incoming[-2])
                if abs(float(d[2])) < EPS * max(1.0, norm(d)):  # arriving across the axis
                    if out > 0:
                        lo = max(lo, self.c[n] - rb[n - 1])
                    else:
                        hi = min(hi, self.c[n] + rb[n - 1])
            previous = self.housing.get(n - 1)
            if n >= 2 and previous is not None and n not in self.nested:
                prev = previous.moved(np.asarray(np.linalg.inv(self.T[n - 1]), dtype=np.float64))
                q = prev.centre
                if off_axis(q) < 0.1 * rb[n]:  # the previous knuckle is on this axis
                    clear = prev.extent(Z_AXIS) + rb[n - 1]
                    if q[2] < f:
                        lo = max(lo, float(q[2]) + clear)
                    else:
                        hi = min(hi, float(q[2]) - clear)
        radius = h.radius
        if norm(p - self.anchor(n)) < FLANGE_MODULE * rb[n]:  # a flange module, not an elbow
            radius = min(radius, LAST_HOUSING * rb[n])
        if hi - lo < MIN_HOUSING * rb[n]:
            self.housing[n] = None
        else:
            self.housing[n] = Cylinder(h.origin, h.axis, lo, hi, radius)

    def _base(self, base_height: float | None) -> None:
        r, T0 = self.r, self.T[0]
        top = 0.0
        first = self.housing[1]
        if first is not None and is_parallel(T0[:3, 2]) and off_axis(T0[:3, 3]) < EPS:
            h1 = first.moved(T0)
            bottom = float(h1.centre[2]) - h1.extent(Z_AXIS)
            if bottom < 0.0:  # {B} at the shoulder: a turret as tall as the upper arm
                long = [norm(T[:3, 3]) for T in self.T[1:]]
                long = [x for x in long if x > 2.0 * HOUSING * r]
                top = -(long[0] if long else 2.0 * HOUSING * r)
                to_body = np.asarray(np.linalg.inv(T0), dtype=np.float64)
                self.bodies[1].rod(apply(to_body, bottom * Z_AXIS), apply(to_body, top * Z_AXIS))
        h = base_height if base_height is not None else 2.0 * r
        self.bodies[0].cylinder(
            Cylinder(np.zeros(3), Z_AXIS.copy(), top - h, top, PEDESTAL * r), "base"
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
                s = tip.moved(self.T[j]).entry(-full * Z_AXIS, np.zeros(3), MEMBER * rb[j])
                if s is not None and s > 0.5 * full:
                    length = s
            P = np.eye(4)
            P[2, 3] = -full + 0.5 * length
            w = 2.0 * MEMBER * rb[j]
            self.bodies[j].shapes.append(Shape("box", P, (w, w, length), "joint"))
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
                self.bodies[j - 1].shapes.append(Shape("box", self.T[j - 1] @ D, dims, "link"))

    def _sleeve(self, j: int) -> tuple[float, float, float]:
        rp = self.rb[j - 1]
        inner = MEMBER * self.rb[j]  # the member slides in it
        return inner, max(SLEEVE_OUTER * rp, inner + 0.3 * rp), SLEEVE_HALF_HEIGHT * rp

    def _end_solids(self, i: int) -> list[Solid]:
        """What a rod of body i runs into at the next joint (in body i's frame)."""
        n = self.n
        if i == n:
            return [self.flange]
        j = i + 1
        if not self.rev[j - 1]:
            _, outer, half = self._sleeve(j)
            T, c = self.T[i], self.c[j]
            return [Cylinder(T[:3, 3].copy(), T[:3, 2].copy(), c - half, c + half, outer, True)]
        out: list[Solid] = []
        h = self.housing[j]
        if h is not None:
            out.append(h.moved(self.T[i]))
        elif j == n:
            out.append(self.flange.moved(self.T[i]))
        later = [m for m in self.group_of[j] if m > j and m in self.nested]
        if later:  # keep clear of housings nested further on (links not adjacent to i)
            radius = math.sqrt(2.0) * NESTED * self.rb[max(later)] + 0.05 * self.rb[i]
            out.append(Ball(self.anchor_in_parent(j), radius, clear=True))
        return out

    def _rods(self) -> None:
        for i in range(self.n + 1):
            start: list[Solid] = []
            h = self.housing.get(i)
            if i > 0 and h is not None and i not in self.collars:
                start.append(h)
            for p0, p1 in trimmed(self.paths[i], self.rb[i], self._end_solids(i), start):
                self.bodies[i].rod(p0, p1)
            if i in self.collars:  # the roll link from its collar to the knuckle
                stub = [self.collars[i] * Z_AXIS, np.zeros(3)]
                knuckle = self._grouped_housing(i + 1).moved(self.T[i])
                solids: list[Solid] = [knuckle]
                if any(m > i + 1 for m in self.group_of[i] if m in self.nested):
                    # links beyond the knuckle leave from inside it: stop at its surface
                    solids.append(Ball(np.zeros(3), knuckle.extent(Z_AXIS), clear=True))
                for p0, p1 in trimmed(stub, self.rb[i], solids, []):
                    self.bodies[i].rod(p0, p1)
