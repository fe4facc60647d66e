"""Closed-form inverse kinematics derived from the D-H table (REFERENCE chapter 4, Craig ch. 4).

Which closed form applies is decided from the structure of ``robot.dh`` (converted to the
modified convention, Craig's), never from the robot's name:

* ``"pieper"``: six revolute joints whose last three axes meet in one point (Pieper 1968, Craig
  §4.6): in the modified table ``a_4 = a_5 = 0`` and ``d_5 = 0`` (rows 5 and 6), with
  ``sin α_4 ≠ 0`` and ``sin α_5 ≠ 0``. The wrist centre, the origin of frame {4}, depends only on
  θ1, θ2, θ3; its distance ``r`` and height ``z`` give θ3 (closed form when ``a_1 = 0`` or
  ``sin α_1 = 0``, else the roots of a quartic in ``u = tan(θ3/2)``), then θ2 and θ1; the wrist
  angles θ4, θ5, θ6 follow from ``^3_6 R = (^0_3 R)ᵀ ^0_6 R``. Up to eight solutions (the PUMA 560:
  shoulder left/right × elbow up/down × wrist flip, Craig §4.7). Covers the PUMA 560, the ABB
  IRB 120 and the KUKA KR 6 R900 sixx of the catalog.
* ``"stanford"``: the same with a prismatic joint 3 (RRP + spherical wrist, like the Stanford
  arm): the wrist-centre equations are polynomials in ``d_3`` (of degree 2 when ``a_1 = 0``).
* ``"planar2r"``: two parallel revolute axes (``sin α_1 = 0``): the tool point in the plane,
  elbow up and elbow down (the law of cosines). A two-joint arm controls two coordinates, so
  **only the position** of the target is solved and checked; its rotation is ignored.
* ``"planar3r"``: three parallel revolute axes: the position of frame {3} and the in-plane angle
  ``φ = θ1 + θ2 + θ3`` of the target (Craig §4.4's example), two solutions.

The target is a frame's pose in the base frame {B}: the tool frame by default, or any frame fixed
to the last moving link (``dh_frame6``, ``link6``, …). The base and tool transforms are undone
first (``^0_N T = (^B_0 T)⁻¹ ^B_T T (^N_T T)⁻¹``), joint offsets (``theta`` of revolute rows,
``d`` of a prismatic row) are subtracted at the end, and every solution is checked against the
Pinocchio model's forward kinematics (:data:`POSITION_TOL`, :data:`ORIENTATION_TOL`).

Choices at singular targets (infinitely many solutions; one is returned, documented here):

* Wrist singularity (axes 4 and 6 collinear, θ5 = 0 or 180° for an orthogonal wrist): joint 4 is
  set to 0 (clipped into its limits) and θ6 takes up the rotation about the common axis.
* Wrist centre on axis 1 (shoulder singularity) or on axis 2: joint 1 (resp. 2) is set to 0,
  clipped into its limits.

Angles are reported as the representative of ``q + 2πk`` that lies within the joint limits, the
one closest to 0 when the limits span more than 2π (the PUMA's θ6 ±266°); a solution no shift
brings into the limits has its angles wrapped into [−π, π] (and is dropped with
``within_limits=True``). Solutions closer than :data:`DUPLICATE_TOL` in every joint (modulo 2π)
are reported once.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from manip.description.dh import DHTable
from manip.errors import InvalidInput
from manip.kinematics import fk
from manip.model.robot import LIMIT_TOLERANCE, Robot
from manip.safety import quote
from manip.spatial import FloatArray, check_transform, rot_x, rot_z, transform
from manip.validate import real_array

#: Kinds of closed form, as returned by :func:`analytic_kind`.
ANALYTIC_KINDS: tuple[str, ...] = ("pieper", "stanford", "planar2r", "planar3r")

#: Largest position error [m] of a returned solution (FK of the Pinocchio model vs the target).
POSITION_TOL = 1e-9
#: Largest orientation error [rad] of a returned solution.
ORIENTATION_TOL = 1e-9
#: Solutions closer than this in every joint ([rad] modulo 2π, or [m]) count as one.
DUPLICATE_TOL = 1e-7
#: D-H lengths [m] and sines of twists below this count as zero when the structure is detected.
STRUCTURE_TOL = 1e-12
#: A solution branch is degenerate (a joint is free) when its defining magnitude [m] or [1] is
#: below this: the joint is then set by the documented choice.
DEGENERATE_TOL = 1e-10
#: Tolerance of ``a cos θ + b sin θ = c`` beyond ``|c| = √(a² + b²)`` [relative].
TANGENT_TOL = 1e-9

_CACHE_KEY = "manip.ik.analytic"
_TWO_PI = 2.0 * math.pi


# ---------------------------------------------------------------------- small helpers
def _rx4(alpha: float) -> FloatArray:
    return transform(rot_x(alpha))


def _tx(x: float = 0.0, z: float = 0.0) -> FloatArray:
    T = np.eye(4)
    T[0, 3], T[2, 3] = x, z
    return T


def _inv(T: FloatArray) -> FloatArray:
    out = np.eye(4)
    out[:3, :3] = T[:3, :3].T
    out[:3, 3] = -T[:3, :3].T @ T[:3, 3]
    return out


def solve_trig(a: float, b: float, c: float) -> list[float]:
    """Solutions θ of ``a cos θ + b sin θ = c`` (Craig §4.4–4.5, the ``Atan2`` form).

    ``θ = Atan2(b, a) ± Atan2(√(a² + b² − c²), c)``; a double root (``|c| = √(a² + b²)``,
    within :data:`TANGENT_TOL`) is returned once.

    Args:
        a: Coefficient of ``cos θ``.
        b: Coefficient of ``sin θ``.
        c: Right-hand side (same unit as ``a`` and ``b``).

    Returns:
        Zero, one or two angles [rad]; none when ``a = b = 0``.
    """
    rho = math.hypot(a, b)
    if rho <= 0.0:
        return []
    ratio = c / rho
    if abs(ratio) > 1.0 + TANGENT_TOL:
        return []
    base = math.atan2(b, a)
    half = math.atan2(math.sqrt(max(0.0, rho * rho - c * c)), c)
    if abs(ratio) >= 1.0 or half <= 1e-15 or math.pi - half <= 1e-15:
        return [base + (0.0 if c > 0 else math.pi)]
    return [base + half, base - half]


def _free_joint(lower: float, upper: float) -> float:
    """The value given to a joint left free by a singular target: 0 clipped into its limits."""
    return float(min(max(0.0, lower), upper))


# ---------------------------------------------------------------------- structure detection
@dataclass(frozen=True)
class _Structure:
    """The closed form that applies to a table, or why none does."""

    kind: str | None
    reason: str
    table: DHTable | None = None  # the table in the modified convention


def _structure(table: DHTable | None) -> _Structure:
    if table is None:
        return _Structure(None, "the robot has no D-H table (closed forms are derived from one)")
    mod = table.to_convention("modified")
    links = mod.links
    n = len(links)
    revolute = [link.is_revolute for link in links]
    sin_alpha = [abs(math.sin(link.alpha)) for link in links]

    if n in (2, 3) and all(revolute):
        if all(s <= STRUCTURE_TOL for s in sin_alpha[1:]):
            kind = "planar2r" if n == 2 else "planar3r"
            if n == 3 and (abs(links[1].a) <= STRUCTURE_TOL or abs(links[2].a) <= STRUCTURE_TOL):
                return _Structure(None, "planar 3R with a zero link length (a_1 or a_2 = 0)")
            if n == 2 and abs(links[1].a) <= STRUCTURE_TOL:
                return _Structure(None, "planar 2R with a zero first link length (a_1 = 0)")
            return _Structure(
                kind,
                f"planar {n}R: all joint axes parallel (sin α_i = 0), closed form from the "
                "link lengths (law of cosines)",
                mod,
            )
        return _Structure(None, f"{n}R arm whose joint axes are not all parallel")
    if n != 6:
        return _Structure(None, f"{n} joints: closed forms cover planar 2R/3R and 6-joint arms")
    if not (revolute[0] and revolute[1] and all(revolute[3:])):
        return _Structure(
            None, "joints 1, 2, 4, 5, 6 must be revolute (joint 3 revolute or prismatic)"
        )
    l4, l5, l6 = links[3], links[4], links[5]
    if abs(l5.a) > STRUCTURE_TOL or abs(l6.a) > STRUCTURE_TOL or abs(l5.d) > STRUCTURE_TOL:
        return _Structure(
            None,
            "the last three joint axes do not meet in one point (modified D-H needs "
            f"a_4 = a_5 = d_5 = 0; here a_4 = {l5.a:.6g} m, a_5 = {l6.a:.6g} m, "
            f"d_5 = {l5.d:.6g} m)",
        )
    if sin_alpha[4] <= STRUCTURE_TOL or sin_alpha[5] <= STRUCTURE_TOL:
        return _Structure(None, "two consecutive wrist axes are parallel (sin α_4 or sin α_5 = 0)")
    l2, l3 = links[1], links[2]
    if abs(l2.a) <= STRUCTURE_TOL and sin_alpha[1] <= STRUCTURE_TOL:
        return _Structure(None, "axes 1 and 2 coincide (a_1 = 0 and sin α_1 = 0)")
    if revolute[2]:
        if abs(l3.a) <= STRUCTURE_TOL and sin_alpha[2] <= STRUCTURE_TOL:
            return _Structure(None, "axes 2 and 3 coincide (a_2 = 0 and sin α_2 = 0)")
        if abs(l4.a) <= STRUCTURE_TOL and abs(math.sin(l4.alpha) * l4.d) <= STRUCTURE_TOL:
            return _Structure(None, "the wrist centre lies on axis 3 (joint 3 cannot move it)")
        return _Structure(
            "pieper",
            "6R arm with three intersecting wrist axes (Pieper): wrist centre from θ1, θ2, θ3, "
            "then a Z-Y-Z-like decomposition of the wrist rotation",
            mod,
        )
    return _Structure(
        "stanford",
        "RRP arm with three intersecting wrist axes (like the Stanford arm): wrist centre from "
        "θ1, θ2, d3, then the wrist rotation",
        mod,
    )


def _robot_structure(robot: Robot) -> _Structure:
    cached = robot.cache.get(_CACHE_KEY)
    if cached is not None and cached[0] is robot.dh:
        return cached[1]
    structure = _structure(robot.dh)
    robot.cache[_CACHE_KEY] = (robot.dh, structure)
    return structure


def _frame_offset(robot: Robot, table: DHTable, frame: str | None) -> FloatArray | None:
    """``^N_F T``: the requested frame in the last D-H frame {N} of ``table``, if it is fixed there.

    Returns ``None`` when the frame moves relative to {N} (it hangs on an earlier link).
    """
    fid = robot.frame_id(frame)
    key = (_CACHE_KEY, "frame", robot.model.frames[fid].name, id(table))
    if key in robot.cache:
        return robot.cache[key]
    offset = None
    if int(robot.model.frames[fid].parentJoint) == robot.model.njoints - 1:
        q = np.clip(np.zeros(robot.nq), robot.lower, robot.upper)
        offset = _inv(table.frames(q)[-1]) @ fk(
            robot, q, robot.model.frames[fid].name, limits="ignore"
        )
    robot.cache[key] = offset
    return offset


def analytic_kind(robot: Robot, frame: str | None = None) -> str | None:
    """Which closed form applies to the robot, from the structure of its D-H table.

    Args:
        robot: The robot.
        frame: The target frame (default: the tool frame); a frame not fixed to the last link
            has no closed form.

    Returns:
        ``"pieper"``, ``"stanford"``, ``"planar2r"``, ``"planar3r"`` (see the module docstring), or
        ``None`` (no D-H table, a structure without a closed form here, or an unsupported frame).

    Raises:
        FrameNotFound: unknown frame.
    """
    structure = _robot_structure(robot)
    if structure.kind is None or structure.table is None:
        return None
    if _frame_offset(robot, structure.table, frame) is None:
        return None
    return structure.kind


def analytic_reason(robot: Robot, frame: str | None = None) -> str:
    """One sentence: why the closed form applies to ``robot`` (and ``frame``), or why not.

    Args:
        robot: The robot.
        frame: The target frame (default: the tool frame).

    Raises:
        FrameNotFound: unknown frame.
    """
    structure = _robot_structure(robot)
    if structure.kind is None or structure.table is None:
        return structure.reason
    if _frame_offset(robot, structure.table, frame) is None:
        name = robot.model.frames[robot.frame_id(frame)].name
        return (
            f"frame {quote(name)} moves relative to the last link: the target must be fixed to it"
        )
    return structure.reason


def supports_analytic(robot: Robot, frame: str | None = None) -> bool:
    """Whether :func:`analytic_solutions` can solve for ``frame`` of ``robot``.

    Args:
        robot: The robot.
        frame: The target frame (default: the tool frame); it must be fixed to the last link.

    Raises:
        FrameNotFound: unknown frame.
    """
    return analytic_kind(robot, frame) is not None


# ---------------------------------------------------------------------- Pieper: wrist centre
@dataclass(frozen=True)
class _PieperArm:
    """The constants of a modified table with intersecting wrist axes (Craig §4.6 notation)."""

    alpha1: float
    a1: float
    d2: float
    alpha2: float
    a2: float
    d3: float  # revolute joint 3: its constant d; prismatic: its offset (unused)
    theta3: float  # prismatic joint 3: its constant θ; revolute: its offset (unused)
    alpha3: float
    a3: float
    d4: float
    alpha4: float
    alpha5: float
    prismatic3: bool

    @classmethod
    def of(cls, table: DHTable) -> _PieperArm:
        L = table.links
        return cls(
            alpha1=L[1].alpha,
            a1=L[1].a,
            d2=L[1].d,
            alpha2=L[2].alpha,
            a2=L[2].a,
            d3=L[2].d,
            theta3=L[2].theta,
            alpha3=L[3].alpha,
            a3=L[3].a,
            d4=L[3].d,
            alpha4=L[4].alpha,
            alpha5=L[5].alpha,
            prismatic3=not L[2].is_revolute,
        )

    def h(self, x: FloatArray) -> FloatArray:
        """``^2 P_4ORG + d2 Ẑ`` as a function of joint 3's total value (θ3 [rad] or d3 [m]).

        Craig's ``f(θ3) = ^2_3 T [a3, −sα3 d4, cα3 d4, 1]ᵀ`` (Craig §4.6) plus ``d2`` along Z; the
        wrist centre is ``^0 P_4ORG = R_Z(θ1) R_X(α1) (D_X(a1) R_Z(θ2) h)``, link transforms (3.6).

        Args:
            x: Joint 3 values, any shape.

        Returns:
            Array of shape ``x.shape + (3,)`` [m].
        """
        x = np.asarray(x, dtype=float)
        if self.prismatic3:
            theta, d = np.full_like(x, self.theta3), x
        else:
            theta, d = x, np.full_like(x, self.d3)
        p1 = self.a3
        p2 = -math.sin(self.alpha3) * self.d4
        p3 = math.cos(self.alpha3) * self.d4 + d
        c, s = np.cos(theta), np.sin(theta)
        v1 = c * p1 - s * p2 + self.a2
        v2 = s * p1 + c * p2
        ca, sa = math.cos(self.alpha2), math.sin(self.alpha2)
        return np.stack([v1, ca * v2 - sa * p3, sa * v2 + ca * p3 + self.d2], axis=-1)

    @property
    def case(self) -> str:
        """Craig's three cases: ``"a1=0"`` (a circle in r), ``"sa1=0"`` (z from θ3 alone),
        ``"general"`` (the quartic)."""
        if abs(self.a1) <= STRUCTURE_TOL:
            return "a1=0"
        if abs(math.sin(self.alpha1)) <= STRUCTURE_TOL:
            return "sa1=0"
        return "general"

    def residual(self, x: FloatArray, r: float, z: float) -> FloatArray:
        """The equation in joint 3 alone whose roots are the solutions (Craig §4.6).

        With ``k1 = h1``, ``k2 = −h2``, ``k3 = |h|² + a1²``, ``k4 = h3 cα1``:
        ``r = 2 a1 (k1 c2 + k2 s2) + k3`` and ``z = sα1 (k1 s2 − k2 c2) + k4``. If
        ``a1 = 0`` the first gives ``r = k3``; if ``sα1 = 0`` the second gives ``z = k4``; else
        eliminating θ2 gives ``(r − k3)²/(4a1²) + (z − k4)²/sα1² = k1² + k2²``, quadratic in
        ``(cos θ3, sin θ3)``: a quartic in ``u = tan(θ3/2)`` (Craig §4.5's substitution).

        Args:
            x: Joint 3 values (θ3 [rad] or d3 [m]).
            r: ``x² + y² + z²`` of the wrist centre [m²].
            z: Its height in frame {0} [m].

        Returns:
            The residual [m²] (or [m] when ``sα1 = 0``) at each ``x``.
        """
        h = self.h(x)
        h1, h2, h3 = h[..., 0], h[..., 1], h[..., 2]
        hh = h1 * h1 + h2 * h2 + h3 * h3
        case = self.case
        if case == "a1=0":
            return hh - r
        ca, sa = math.cos(self.alpha1), math.sin(self.alpha1)
        if case == "sa1=0":
            return ca * h3 - z
        rho = r - self.a1**2 - hh
        zeta = z - ca * h3
        return rho * rho / (4.0 * self.a1**2) + zeta * zeta / (sa * sa) - (h1 * h1 + h2 * h2)

    def joint3_candidates(self, r: float, z: float) -> list[float]:
        """The real roots of :meth:`residual` in joint 3, polished by Newton's method.

        Revolute joint 3: the residual is a trigonometric polynomial of degree 1 (``a1 = 0`` or
        ``sα1 = 0``: solved by :func:`solve_trig`) or 2 (general: with ``u = tan(θ3/2)`` a quartic,
        solved by ``numpy.roots``, θ3 = 180° checked apart); its coefficients come from an exact
        8-point discrete Fourier transform of the residual. Prismatic joint 3: a polynomial in
        ``d3`` of degree 2, 1 or 4 by case, interpolated exactly at five points.
        """

        def F(x: FloatArray) -> FloatArray:
            return self.residual(x, r, z)

        if self.prismatic3:
            return self._prismatic_roots(F)
        k = np.arange(8)
        angles = _TWO_PI * k / 8.0
        values = F(angles)
        a0 = float(values.mean())
        ac = [float(2.0 / 8.0 * np.sum(values * np.cos(m * angles))) for m in (1, 2)]
        bs = [float(2.0 / 8.0 * np.sum(values * np.sin(m * angles))) for m in (1, 2)]

        def dF(t: float) -> float:
            return (
                -ac[0] * math.sin(t)
                + bs[0] * math.cos(t)
                - 2.0 * ac[1] * math.sin(2 * t)
                + 2.0 * bs[1] * math.cos(2 * t)
            )

        scale = max(abs(a0), *map(abs, ac), *map(abs, bs), 1e-300)
        if self.case != "general":
            roots = solve_trig(ac[0], bs[0], -a0)
        else:
            # F (1 + u²)² as a quartic in u (c = (1 − u²)/(1 + u²), s = 2u/(1 + u²)).
            coeffs = np.array(
                [
                    a0 - ac[0] + ac[1],
                    2.0 * bs[0] - 4.0 * bs[1],
                    2.0 * a0 - 6.0 * ac[1],
                    2.0 * bs[0] + 4.0 * bs[1],
                    a0 + ac[0] + ac[1],
                ]
            )
            roots = [math.pi] if abs(float(F(np.array(math.pi)))) <= 1e-9 * scale else []
            while coeffs.size > 1 and abs(coeffs[0]) <= 1e-13 * scale:
                coeffs = coeffs[1:]
            if coeffs.size > 1:
                for u in np.roots(coeffs):
                    if abs(u.imag) <= 1e-6 * (1.0 + abs(u)):
                        roots.append(2.0 * math.atan(u.real))
        return _polish(roots, lambda t: float(F(np.array(t))), dF, 1e-8 * scale)

    def _prismatic_roots(self, F: Callable[[FloatArray], FloatArray]) -> list[float]:
        L = self
        scale_x = max(abs(L.a1) + abs(L.a2) + abs(L.a3) + abs(L.d2) + abs(L.d4), 0.1)
        t = np.array([-2.0, -1.0, 0.0, 1.0, 2.0])
        coeffs = np.polynomial.polynomial.polyfit(t, F(t * scale_x), 4)[::-1]  # highest first
        degree = {"a1=0": 2, "sa1=0": 1, "general": 4}[self.case]
        coeffs = coeffs[4 - degree :]
        scale = max(float(np.max(np.abs(coeffs))), 1e-300)
        while coeffs.size > 1 and abs(coeffs[0]) <= 1e-13 * scale:
            coeffs = coeffs[1:]
        roots = []
        if coeffs.size > 1:
            for u in np.roots(coeffs):
                if abs(u.imag) <= 1e-6 * (1.0 + abs(u)):
                    roots.append(float(u.real) * scale_x)
        dcoeffs = np.polyder(coeffs) if coeffs.size > 1 else np.zeros(1)
        return _polish(
            roots,
            lambda x: float(F(np.array(x))),
            lambda x: float(np.polyval(dcoeffs, x / scale_x)) / scale_x,
            1e-8 * scale,
        )

    def arm_solutions(
        self, p: FloatArray, free: tuple[float, float]
    ) -> list[tuple[float, float, float]]:
        """All ``(θ1, θ2, x3)`` (total values) that put the wrist centre at ``p`` (frame {0'}).

        Args:
            p: Wrist centre [m] in frame {0'} (frame {0} moved onto joint 1's frame at θ1 = 0).
            free: The total θ1, θ2 used when that joint is free (shoulder singularities).
        """
        r = float(p @ p)
        z = float(p[2])
        ca, sa = math.cos(self.alpha1), math.sin(self.alpha1)
        out = []
        for x3 in self.joint3_candidates(r, z):
            h1, h2, h3 = (float(v) for v in self.h(np.array(x3)))
            case = self.case
            if math.hypot(h1, h2) <= DEGENERATE_TOL:
                thetas2 = [free[1]]  # wrist centre on axis 2: θ2 free
            elif case == "a1=0":
                thetas2 = solve_trig(h2, h1, (z - ca * h3) / sa)
            elif case == "sa1=0":
                thetas2 = solve_trig(
                    h1, -h2, (r - self.a1**2 - (h1 * h1 + h2 * h2 + h3 * h3)) / (2.0 * self.a1)
                )
            else:
                X = (r - self.a1**2 - (h1 * h1 + h2 * h2 + h3 * h3)) / (2.0 * self.a1)
                Y = (z - ca * h3) / sa
                thetas2 = [math.atan2(h1 * Y - h2 * X, h1 * X + h2 * Y)]
            for t2 in thetas2:
                c2, s2 = math.cos(t2), math.sin(t2)
                u = np.array([c2 * h1 - s2 * h2 + self.a1, s2 * h1 + c2 * h2, h3])
                g = rot_x(self.alpha1) @ u
                if math.hypot(g[0], g[1]) <= DEGENERATE_TOL:
                    t1 = free[0]  # wrist centre on axis 1: θ1 free
                else:
                    t1 = math.atan2(p[1], p[0]) - math.atan2(g[1], g[0])
                out.append((t1, t2, x3))
        return out


def _polish(
    roots: Sequence[float],
    F: Callable[[float], float],
    dF: Callable[[float], float],
    accept: float,
) -> list[float]:
    """Newton's method on the exact equation from each root; roots left with ``|F| > accept``
    are dropped, duplicates merged."""
    out: list[float] = []
    for x in roots:
        fx = F(x)
        for _ in range(30):
            d = dF(x)
            if d == 0.0 or not math.isfinite(d):
                break
            step = fx / d
            x_new = x - step
            f_new = F(x_new)
            if abs(f_new) >= abs(fx):
                break
            x, fx = x_new, f_new
            if abs(step) <= 1e-16 * (1.0 + abs(x)):
                break
        if abs(fx) <= accept and not any(abs(x - y) <= 1e-12 for y in out):
            out.append(x)
    return out


def _wrist_solutions(
    N: FloatArray, alpha4: float, alpha5: float, free4: float
) -> list[tuple[float, float, float]]:
    """θ4, θ5, θ6 (total) with ``R_Z(θ4) R_X(α4) R_Z(θ5) R_X(α5) R_Z(θ6) = N``.

    ``N = R_X(α3)ᵀ ^3_6 R``. Its third column ``n = R_Z(θ4) R_X(α4) R_Z(θ5) R_X(α5) Ẑ`` gives θ4
    from ``sα4 (s4 nx − c4 ny) = cα5 − cα4 nz`` (two wrist flips), then
    ``R_X(α4)ᵀ R_Z(θ4)ᵀ n = (sα5 s5, −sα5 c5, cα5)`` gives θ5 and the remaining rotation about Z
    gives θ6: the Z-Y-Z Euler decomposition (2.74) when α4 = −α5 = ±90°. When axes 4 and 6 are
    collinear (``sα4 √(nx² + ny²) ≈ 0``) θ4 is ``free4`` and θ6 takes up the rest.
    """
    ca4, sa4 = math.cos(alpha4), math.sin(alpha4)
    ca5, sa5 = math.cos(alpha5), math.sin(alpha5)
    nx, ny, nz = N[:, 2]
    a, b, c = -sa4 * ny, sa4 * nx, ca5 - ca4 * nz
    thetas4 = [free4] if math.hypot(a, b) <= DEGENERATE_TOL else solve_trig(a, b, c)
    out = []
    Rx4, Rx5 = rot_x(alpha4), rot_x(alpha5)
    for t4 in thetas4:
        m = Rx4.T @ rot_z(t4).T @ N[:, 2]
        t5 = math.atan2(sa5 * m[0], -sa5 * m[1])
        M = (rot_z(t4) @ Rx4 @ rot_z(t5) @ Rx5).T @ N
        t6 = math.atan2(M[1, 0], M[0, 0])
        out.append((t4, t5, t6))
    return out


# ---------------------------------------------------------------------- solvers on the table
def _pieper(
    table: DHTable, T0N: FloatArray, lower: FloatArray, upper: FloatArray
) -> list[FloatArray]:
    """Raw solutions (joint variables) of a Pieper-type modified table for ``^0_6 T``."""
    L = table.links
    arm = _PieperArm.of(table)
    # ^0_1 T = [R_X(α0) D_X(a0) D_Z(d1)] R_Z(θ1) and ^5_6 T = R_X(α5) R_Z(θ6) D_Z(d6): move the
    # constant factors onto the target so the chain starts with R_Z(θ1) and ends with R_Z(θ6).
    pre = _rx4(L[0].alpha) @ _tx(x=L[0].a) @ _tx(z=L[0].d)
    Tn = _inv(pre) @ T0N @ _tx(z=-L[5].d)
    p = Tn[:3, 3]  # the wrist centre, origin of frames {4} and {5}
    R = Tn[:3, :3]
    free = (
        L[0].theta + _free_joint(lower[0], upper[0]),
        L[1].theta + _free_joint(lower[1], upper[1]),
    )
    free4 = L[3].theta + _free_joint(lower[3], upper[3])
    out = []
    for t1, t2, x3 in arm.arm_solutions(p, free):
        t3 = arm.theta3 if arm.prismatic3 else x3
        R03 = (
            rot_z(t1)
            @ rot_x(arm.alpha1)
            @ rot_z(t2)
            @ rot_x(arm.alpha2)
            @ rot_z(t3)
            @ rot_x(arm.alpha3)
        )
        for t4, t5, t6 in _wrist_solutions(R03.T @ R, arm.alpha4, arm.alpha5, free4):
            q3 = x3 - (L[2].d if arm.prismatic3 else L[2].theta)
            out.append(
                np.array(
                    [
                        t1 - L[0].theta,
                        t2 - L[1].theta,
                        q3,
                        t4 - L[3].theta,
                        t5 - L[4].theta,
                        t6 - L[5].theta,
                    ]
                )
            )
    return out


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


def _planar(table: DHTable, T0F: FloatArray, XNF: FloatArray) -> list[FloatArray]:
    """Raw solutions of a planar 2R/3R modified table.

    All axes are parallel, so with ``σ_i = cos α_{i−1} = ±1`` frame {i}'s X axis makes the angle
    ``θ1 + σ2 θ2 + σ2 σ3 θ3`` with X0 and the origins follow the link lengths ``a_1``, ``a_2``.
    """
    L = table.links
    pre = _rx4(L[0].alpha) @ _tx(x=L[0].a) @ _tx(z=L[0].d)
    s2 = 1.0 if math.cos(L[1].alpha) > 0 else -1.0
    out = []
    if len(L) == 2:
        # Position only: the target frame's origin, a point fixed in frame {2}.
        p = (_inv(pre) @ T0F)[:3, 3]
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
    T03 = _inv(pre) @ T0F @ _inv(XNF)
    phi = math.atan2(T03[1, 0], T03[0, 0])  # angle of X3 in the plane
    for t1, g in _two_link(T03[0, 3], T03[1, 3], L[1].a, L[2].a):
        t2 = s2 * g
        t3 = s2 * s3 * (phi - t1 - g)
        out.append(np.array([t1 - L[0].theta, t2 - L[1].theta, t3 - L[2].theta]))
    return out


# ---------------------------------------------------------------------- post-processing
def _wrap_into_limits(
    q: FloatArray, revolute: Sequence[bool], lower: FloatArray, upper: FloatArray
) -> tuple[FloatArray, bool]:
    """Each angle's representative ``q + 2πk`` inside the limits (closest to 0 if several).

    Returns:
        ``(q, inside)``; angles that no shift brings into the limits are wrapped into [−π, π].
    """
    out = q.copy()
    inside = True
    tol = LIMIT_TOLERANCE
    for i, rev in enumerate(revolute):
        lo, hi = float(lower[i]), float(upper[i])
        if not rev:
            inside = inside and lo - tol <= out[i] <= hi + tol
            continue
        value = math.remainder(float(out[i]), _TWO_PI)
        if not (math.isfinite(lo) and math.isfinite(hi)):
            out[i] = value
            continue
        k_lo = math.ceil((lo - tol - value) / _TWO_PI)
        k_hi = math.floor((hi + tol - value) / _TWO_PI)
        if k_lo > k_hi:
            out[i] = value
            inside = False
            continue
        # |value + 2πk| grows with |k| (|value| ≤ π): the k nearest 0 in range, in O(1) however
        # wide the limits are
        out[i] = value + _TWO_PI * min(max(0, k_lo), k_hi)
    return out, inside


def _same(q1: FloatArray, q2: FloatArray, revolute: Sequence[bool]) -> bool:
    for a, b, rev in zip(q1, q2, revolute):
        diff = math.remainder(a - b, _TWO_PI) if rev else a - b
        if abs(diff) > DUPLICATE_TOL:
            return False
    return True


def pose_errors(T: FloatArray, T_target: FloatArray) -> tuple[float, float]:
    """Position [m] and orientation [rad] error between two poses.

    The angle of ``R_targetᵀ R`` from ``‖R − R_target‖_F = 2√2 sin(θ/2)``, accurate near 0.
    """
    dp = float(np.linalg.norm(T[:3, 3] - T_target[:3, 3]))
    chord = float(np.linalg.norm(T[:3, :3] - T_target[:3, :3])) / (2.0 * math.sqrt(2.0))
    return dp, 2.0 * math.asin(min(1.0, chord))


def check_target(T: ArrayLike, name: str = "T") -> FloatArray:
    """Validate a target pose: finite 4×4, rotation block orthonormal with det +1, last row
    ``[0, 0, 0, 1]`` (tolerance :data:`manip.spatial.ROTATION_TOL`).

    Raises:
        InvalidInput: naming what is wrong.
    """
    try:
        return check_transform(real_array(T, name, finite=False), name=name)
    except InvalidInput as exc:
        raise InvalidInput(f"target pose: {exc}") from None


# ---------------------------------------------------------------------- public entry point
def analytic_solutions(
    robot: Robot,
    T: ArrayLike,
    *,
    frame: str | None = None,
    within_limits: bool = True,
) -> list[FloatArray]:
    """Every closed-form configuration whose forward kinematics equals the target pose.

    Args:
        robot: A robot built from a D-H table whose structure has a closed form
            (:func:`supports_analytic`).
        T: Target pose ``^B_F T`` of ``frame`` in the base frame (4×4, translation [m]).
        frame: The target frame, fixed to the last link (default: the tool frame).
        within_limits: Drop solutions outside the joint limits.

    Returns:
        Distinct configurations (each of length ``robot.nq``) [rad] / [m], each verified by the
        Pinocchio model's FK to :data:`POSITION_TOL` and :data:`ORIENTATION_TOL` (the planar 2R:
        position only). Empty when the target is out of reach. Order: shoulder, then elbow, then
        wrist branch, as the closed form meets them.

    Raises:
        InvalidInput: a malformed ``T`` (not 4×4, not finite, not a rigid transform), or a robot or
            frame without a closed form (the message says why).
        FrameNotFound: unknown frame.
    """
    T = check_target(T)
    structure = _robot_structure(robot)
    table = structure.table
    if structure.kind is None or table is None:
        raise InvalidInput(f"{robot.name}: no closed-form inverse kinematics: {structure.reason}")
    XNF = _frame_offset(robot, table, frame)
    if XNF is None:
        raise InvalidInput(f"{robot.name}: {analytic_reason(robot, frame)}")
    frame_name = robot.model.frames[robot.frame_id(frame)].name
    lower, upper = robot.lower, robot.upper
    revolute = [link.is_revolute for link in table.links]
    T0F = _inv(table.base) @ T  # the target frame in D-H frame {0}
    if structure.kind in ("pieper", "stanford"):
        raw = _pieper(table, T0F @ _inv(XNF), lower, upper)
    else:
        raw = _planar(table, T0F, XNF)
    position_only = structure.kind == "planar2r"
    out: list[FloatArray] = []
    for q in raw:
        if not np.all(np.isfinite(q)):
            continue
        q, inside = _wrap_into_limits(q, revolute, lower, upper)
        if within_limits and not inside:
            continue
        dp, dr = pose_errors(fk(robot, q, frame_name, limits="ignore"), T)
        if dp > POSITION_TOL or (not position_only and dr > ORIENTATION_TOL):
            continue
        if not any(_same(q, other, revolute) for other in out):
            out.append(q)
    return out


__all__ = [
    "ANALYTIC_KINDS",
    "DUPLICATE_TOL",
    "ORIENTATION_TOL",
    "POSITION_TOL",
    "analytic_kind",
    "analytic_reason",
    "analytic_solutions",
    "check_target",
    "pose_errors",
    "solve_trig",
    "supports_analytic",
]
