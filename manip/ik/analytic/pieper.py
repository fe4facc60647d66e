"""Pieper's closed form for six-joint arms with three intersecting wrist axes (Craig §4.6): the
wrist centre from joints 1–3 (revolute or prismatic joint 3, Craig's three cases, the quartic
in ``tan(θ3/2)``), then the wrist angles from the remaining rotation."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from manip.description.dh import DHTable
from manip.ik.analytic.elementary import (
    DEGENERATE_TOL,
    free_joint_value,
    inverse_transform,
    offset_xz,
    rx_transform,
    solve_trig,
)
from manip.ik.analytic.structure import STRUCTURE_TOL
from manip.spatial import FloatArray, rot_x, rot_z

__all__ = ["PieperArm", "pieper_solutions"]

_TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class PieperArm:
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
    def of(cls, table: DHTable) -> PieperArm:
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

    def residual(self, x: FloatArray, r: float | FloatArray, z: float | FloatArray) -> FloatArray:
        """The equation in joint 3 alone whose roots are the solutions (Craig §4.6).

        With ``k1 = h1``, ``k2 = −h2``, ``k3 = |h|² + a1²``, ``k4 = h3 cα1``:
        ``r = 2 a1 (k1 c2 + k2 s2) + k3`` and ``z = sα1 (k1 s2 − k2 c2) + k4``. If
        ``a1 = 0`` the first gives ``r = k3``; if ``sα1 = 0`` the second gives ``z = k4``; else
        eliminating θ2 gives ``(r − k3)²/(4a1²) + (z − k4)²/sα1² = k1² + k2²``, quadratic in
        ``(cos θ3, sin θ3)``: a quartic in ``u = tan(θ3/2)`` (Craig §4.5's substitution).

        Args:
            x: Joint 3 values (θ3 [rad] or d3 [m]).
            r: ``x² + y² + z²`` of the wrist centre [m²] (an array broadcast against ``x``).
            z: Its height in frame {0} [m] (likewise).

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


# ---------------------------------------------------------------------- the whole chain
def pieper_solutions(
    table: DHTable, T0N: FloatArray, lower: FloatArray, upper: FloatArray
) -> list[FloatArray]:
    """Raw solutions (joint variables) of a Pieper-type modified table for ``^0_6 T``.

    Args:
        table: The table in the modified convention (kind ``"pieper"`` or ``"stanford"``).
        T0N: The pose of D-H frame {6} in frame {0} [m].
        lower: Joint lower limits [rad] / [m] (for the values of free joints).
        upper: Joint upper limits.

    Returns:
        Joint values [rad] / [m] of every branch (shoulder × elbow × wrist), not yet wrapped
        into the limits nor checked.
    """
    L = table.links
    arm = PieperArm.of(table)
    # ^0_1 T = [R_X(α0) D_X(a0) D_Z(d1)] R_Z(θ1) and ^5_6 T = R_X(α5) R_Z(θ6) D_Z(d6): move the
    # constant factors onto the target so the chain starts with R_Z(θ1) and ends with R_Z(θ6).
    pre = rx_transform(L[0].alpha) @ offset_xz(x=L[0].a) @ offset_xz(z=L[0].d)
    Tn = inverse_transform(pre) @ T0N @ offset_xz(z=-L[5].d)
    p = Tn[:3, 3]  # the wrist centre, origin of frames {4} and {5}
    R = Tn[:3, :3]
    free = (
        L[0].theta + free_joint_value(lower[0], upper[0]),
        L[1].theta + free_joint_value(lower[1], upper[1]),
    )
    free4 = L[3].theta + free_joint_value(lower[3], upper[3])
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
