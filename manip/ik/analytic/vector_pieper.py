"""Pieper's closed form (Craig §4.6) for N targets at once, every branch in a fixed slot: the
numpy form of :mod:`~manip.ik.analytic.pieper`, and the twin the compiled kernel is checked
against.

Slots. Joint 3 has ``k3`` root slots (2 when ``a1 = 0`` or ``sα1 = 0``, where the equation is
``a cos θ3 + b sin θ3 = c`` or a quadratic in ``d3``; 4 in the general case, a quartic), θ2 has
``k2`` per joint-3 root (2 and 1), the wrist 2 per arm solution (the flip); branch
``(i3 · k2 + i2) · 2 + iw`` of the ``k3 · k2 · 2 = 8``. Roots of ``a cos θ + b sin θ = c`` keep
the order of :func:`~manip.ik.analytic.elementary.solve_trig`; roots of a polynomial are sorted
ascending. Slots without a root are NaN.

The general revolute case differs from the scalar form in one respect: the quartic is written
in ``u = tan((θ3 − θ0)/2)`` with ``θ0 + π`` the one of eight sample angles where the residual is
largest, so its leading coefficient (the residual at ``θ0 + π``) is never small and no root
goes to infinity (the scalar form checks θ3 = 180° apart). Either way every root is polished
by Newton's method on the exact equation.
"""

from __future__ import annotations

import math

import numpy as np

from manip.ik.analytic.elementary import DEGENERATE_TOL
from manip.ik.analytic.pieper import PieperArm
from manip.ik.analytic.plan import AnalyticPlan
from manip.ik.analytic.vector_roots import (
    ACCEPT_RESIDUAL,
    MERGE_TOL,
    SAMPLE_ANGLES,
    merge_sorted,
    polish_batch,
    polynomial_roots_batch,
    real_parts,
    solve_trig_batch,
)
from manip.spatial import FloatArray

__all__ = ["joint3_roots", "pieper_branches", "rot_z_batch"]

_ANGLES = SAMPLE_ANGLES
_STENCIL = np.array([-2.0, -1.0, 0.0, 1.0, 2.0])


def rot_z_batch(theta: FloatArray) -> FloatArray:
    """``R_Z(θ)`` for every angle: shape ``theta.shape + (3, 3)``."""
    c, s = np.cos(theta), np.sin(theta)
    out = np.zeros(theta.shape + (3, 3))
    out[..., 0, 0], out[..., 0, 1] = c, -s
    out[..., 1, 0], out[..., 1, 1] = s, c
    out[..., 2, 2] = 1.0
    return out


def _rot_x(alpha: float) -> FloatArray:
    c, s = math.cos(alpha), math.sin(alpha)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _revolute_roots(arm: PieperArm, r: FloatArray, z: FloatArray) -> FloatArray:
    """θ3 roots, shape ``(N, 2)`` (``a1 = 0``, ``sα1 = 0``) or ``(N, 4)`` (general)."""
    rr, zz = r[:, None], z[:, None]
    values = arm.residual(_ANGLES[None, :], rr, zz)
    a0 = values.mean(axis=1)
    ac = [2.0 / 8.0 * (values @ np.cos(m * _ANGLES)) for m in (1, 2)]
    bs = [2.0 / 8.0 * (values @ np.sin(m * _ANGLES)) for m in (1, 2)]
    scale = np.maximum.reduce(
        [np.abs(a0), *map(np.abs, ac), *map(np.abs, bs), np.full_like(a0, 1e-300)]
    )
    a0c, ac1, ac2, bs1, bs2 = (v[:, None] for v in (a0, ac[0], ac[1], bs[0], bs[1]))

    def F(x: FloatArray) -> FloatArray:
        return arm.residual(x, rr, zz)

    def dF(t: FloatArray) -> FloatArray:
        return (
            -ac1 * np.sin(t)
            + bs1 * np.cos(t)
            - 2.0 * ac2 * np.sin(2 * t)
            + 2.0 * bs2 * np.cos(2 * t)
        )

    accept = ACCEPT_RESIDUAL * scale[:, None]
    if arm.case != "general":
        x = polish_batch(solve_trig_batch(ac[0], bs[0], -a0), F, dF, accept)
        x[:, 1] = np.where(np.abs(x[:, 1] - x[:, 0]) <= MERGE_TOL, np.nan, x[:, 1])
        return x
    # The quartic in u = tan((θ − θ0)/2), θ0 + π the sample angle of the largest |residual|.
    theta0 = _ANGLES[np.argmax(np.abs(values), axis=1)] - math.pi
    c1, s1, c2, s2 = np.cos(theta0), np.sin(theta0), np.cos(2 * theta0), np.sin(2 * theta0)
    A1, B1 = ac[0] * c1 + bs[0] * s1, bs[0] * c1 - ac[0] * s1
    A2, B2 = ac[1] * c2 + bs[1] * s2, bs[1] * c2 - ac[1] * s2
    coeffs = np.stack(
        [a0 - A1 + A2, 2.0 * B1 - 4.0 * B2, 2.0 * a0 - 6.0 * A2, 2.0 * B1 + 4.0 * B2, a0 + A1 + A2],
        axis=1,
    )
    u = real_parts(polynomial_roots_batch(coeffs))
    x = polish_batch(theta0[:, None] + 2.0 * np.arctan(u), F, dF, accept)
    return merge_sorted(x)


def _prismatic_roots(
    arm: PieperArm, plan: AnalyticPlan, r: FloatArray, z: FloatArray
) -> FloatArray:
    """d3 roots, shape ``(N, 2)`` (``a1 = 0``, ``sα1 = 0``) or ``(N, 4)`` (general), sorted."""
    rr, zz = r[:, None], z[:, None]
    k3 = 4 if arm.case == "general" else 2
    out = np.full((r.shape[0], k3), np.nan)
    degree, sx = plan.degree, plan.scale_x
    if degree == 0:
        return out
    f = arm.residual(_STENCIL[None, :] * sx, rr, zz)  # at t = −2 … 2 (x = t · scale_x)
    fm2, fm1, f0, f1, f2 = (f[:, i] for i in range(5))
    ascending = [
        f0,
        (fm2 - 8.0 * fm1 + 8.0 * f1 - f2) / 12.0,
        (-fm2 + 16.0 * fm1 - 30.0 * f0 + 16.0 * f1 - f2) / 24.0,
        (-fm2 + 2.0 * fm1 - 2.0 * f1 + f2) / 12.0,
        (fm2 - 4.0 * fm1 + 6.0 * f0 - 4.0 * f1 + f2) / 24.0,
    ]  # the interpolating polynomial in t (exact for degree ≤ 4)
    coeffs = np.stack(ascending[degree::-1], axis=1)  # highest power first
    scale = np.maximum(np.max(np.abs(coeffs), axis=1), 1e-300)
    u = real_parts(polynomial_roots_batch(coeffs))
    dcoeffs = coeffs[:, :-1] * np.arange(degree, 0, -1)[None, :]

    def F(x: FloatArray) -> FloatArray:
        return arm.residual(x, rr, zz)

    def dF(x: FloatArray) -> FloatArray:
        t = x / sx
        acc = np.zeros_like(t) + dcoeffs[:, :1]
        for j in range(1, degree):
            acc = acc * t + dcoeffs[:, j : j + 1]
        return acc / sx

    x = merge_sorted(polish_batch(u * sx, F, dF, ACCEPT_RESIDUAL * scale[:, None]))
    out[:, : x.shape[1]] = x
    return out


def joint3_roots(plan: AnalyticPlan, r: FloatArray, z: FloatArray) -> FloatArray:
    """Joint 3's total values (θ3 [rad] or d3 [m]) that put the wrist centre at distance² ``r``
    [m²] and height ``z`` [m]: shape ``(N, k3)``, NaN where there is no root."""
    arm = plan.arm
    assert arm is not None
    if arm.prismatic3:
        return _prismatic_roots(arm, plan, r, z)
    return _revolute_roots(arm, r, z)


def pieper_branches(plan: AnalyticPlan, Tn: FloatArray) -> FloatArray:
    """Every branch of ``N`` targets, unwrapped and unchecked.

    Args:
        plan: A ``"pieper"`` or ``"stanford"`` plan.
        Tn: ``left · T · right`` of each target (:class:`AnalyticPlan`), shape ``(N, 4, 4)``:
            the wrist centre and the rotation of frame {6} in frame {0'}.

    Returns:
        Joint values [rad] / [m], shape ``(N, 8, 6)``; a row is NaN where the branch does not
        exist.
    """
    arm = plan.arm
    assert arm is not None
    N = Tn.shape[0]
    p, R = Tn[:, :3, 3], Tn[:, :3, :3]
    r = np.einsum("ij,ij->i", p, p)
    z = p[:, 2]
    with np.errstate(invalid="ignore", divide="ignore"):
        x3 = joint3_roots(plan, r, z)  # (N, k3)
        h = arm.h(x3)
        h1, h2, h3 = h[..., 0], h[..., 1], h[..., 2]
        ca, sa = math.cos(arm.alpha1), math.sin(arm.alpha1)
        rr, zz = r[:, None], z[:, None]
        hh = h1 * h1 + h2 * h2 + h3 * h3
        case = arm.case
        if case == "a1=0":
            t2 = solve_trig_batch(h2, h1, (zz - ca * h3) / sa)
        elif case == "sa1=0":
            t2 = solve_trig_batch(h1, -h2, (rr - arm.a1**2 - hh) / (2.0 * arm.a1))
        else:
            X = (rr - arm.a1**2 - hh) / (2.0 * arm.a1)
            Y = (zz - ca * h3) / sa
            t2 = np.arctan2(h1 * Y - h2 * X, h1 * X + h2 * Y)[..., None]
        free_slot = np.full(t2.shape[-1], np.nan)
        free_slot[0] = plan.free[1]
        t2 = np.where((np.hypot(h1, h2) <= DEGENERATE_TOL)[..., None], free_slot, t2)
        # θ1: the wrist centre's azimuth minus that of R_X(α1) (D_X(a1) + R_Z(θ2) h).
        H1, H2, H3 = h1[..., None], h2[..., None], h3[..., None]
        c2, s2 = np.cos(t2), np.sin(t2)
        g0 = c2 * H1 - s2 * H2 + arm.a1
        g1 = ca * (s2 * H1 + c2 * H2) - sa * H3
        px, py = p[:, 0, None, None], p[:, 1, None, None]
        t1 = np.where(
            np.hypot(g0, g1) <= DEGENERATE_TOL,
            plan.free[0],
            np.arctan2(py, px) - np.arctan2(g1, g0),
        )
        t3 = np.full_like(x3, arm.theta3) if arm.prismatic3 else x3
        R03 = (
            rot_z_batch(t1)
            @ _rot_x(arm.alpha1)
            @ rot_z_batch(t2)
            @ _rot_x(arm.alpha2)
            @ rot_z_batch(np.broadcast_to(t3[..., None], t2.shape))
            @ _rot_x(arm.alpha3)
        )
        Nw = np.swapaxes(R03, -1, -2) @ R[:, None, None]
        t4, t5, t6 = _wrist(Nw, arm.alpha4, arm.alpha5, float(plan.free[2]))
    k3, k2 = t2.shape[1], t2.shape[2]
    shape = (N, k3, k2, 2)
    o = plan.offset
    q = np.stack(
        [
            np.broadcast_to(t1[..., None], shape) - o[0],
            np.broadcast_to(t2[..., None], shape) - o[1],
            np.broadcast_to(x3[:, :, None, None], shape) - o[2],
            t4 - o[3],
            t5 - o[4],
            t6 - o[5],
        ],
        axis=-1,
    ).reshape(N, k3 * k2 * 2, 6)
    q[~np.all(np.isfinite(q), axis=-1)] = np.nan
    return q


def _wrist(
    Nw: FloatArray, alpha4: float, alpha5: float, free4: float
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """θ4, θ5, θ6 (total) with ``R_Z(θ4) R_X(α4) R_Z(θ5) R_X(α5) R_Z(θ6) = N`` for every ``N``
    (:func:`~manip.ik.analytic.pieper.wrist_solutions`), two slots each (the flip)."""
    ca4, sa4 = math.cos(alpha4), math.sin(alpha4)
    sa5 = math.sin(alpha5)
    nx, ny, nz = Nw[..., 0, 2], Nw[..., 1, 2], Nw[..., 2, 2]
    a, b, c = -sa4 * ny, sa4 * nx, math.cos(alpha5) - ca4 * nz
    t4 = solve_trig_batch(a, b, c)
    t4 = np.where((np.hypot(a, b) <= DEGENERATE_TOL)[..., None], [free4, np.nan], t4)
    c4, s4 = np.cos(t4), np.sin(t4)
    NX, NY, NZ = nx[..., None], ny[..., None], nz[..., None]
    v1 = -s4 * NX + c4 * NY  # R_Z(θ4)ᵀ n, then R_X(α4)ᵀ
    m0 = c4 * NX + s4 * NY
    m1 = ca4 * v1 + sa4 * NZ
    t5 = np.arctan2(sa5 * m0, -sa5 * m1)
    W = rot_z_batch(t4) @ _rot_x(alpha4) @ rot_z_batch(t5) @ _rot_x(alpha5)
    n0 = Nw[..., None, :, 0]  # first column of N, against the first two columns of W
    M00 = np.sum(W[..., :, 0] * n0, axis=-1)
    M10 = np.sum(W[..., :, 1] * n0, axis=-1)
    return t4, t5, np.arctan2(M10, M00)
