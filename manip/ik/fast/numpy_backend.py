"""The batch DLS iteration in numpy: one vectorised Levenberg–Marquardt step per iteration over
the rows still running, with the C kernel's LDLᵀ solve, clamping loop and integration (the
``"numpy"`` backend, and the reference the compiled kernel is verified against)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from manip.ik.fast.log3 import log3_batch
from manip.ik.fast.options import LAMBDA_MAX, LAMBDA_MIN, Options
from manip.ik.fast.plan import Plan, limited_velocities
from manip.ik.fast.result import CONVERGED, GROUP_SOLVED, MAX_ITER, STALLED
from manip.kinematics.batch import jacobian_batch
from manip.model.context import KernelCache
from manip.spatial import FloatArray

__all__ = ["task_errors", "ldl_solve", "integrate", "damped_step", "solve_numpy"]


def task_errors(Tt: FloatArray, T: FloatArray, m: int) -> tuple[FloatArray, FloatArray]:
    """``e`` (N, m) and the rotation angle (N,) (zeros when ``m == 3``)."""
    e = np.empty((T.shape[0], m))
    e[:, :3] = Tt[:, :3, 3] - T[:, :3, 3]
    if m == 3:
        return e, np.zeros(T.shape[0])
    Re = Tt[:, :3, :3] @ T[:, :3, :3].transpose(0, 2, 1)
    e[:, 3:], theta = log3_batch(Re)
    return e, theta


def ldl_solve(A: FloatArray, b: FloatArray) -> tuple[FloatArray, np.ndarray]:
    """Solve ``A x = b`` for each row by ``A = L D Lᵀ`` (as the C code: no square roots);
    ``(x, ok)``, ``ok`` False where a pivot is not positive (those rows of ``x`` are
    meaningless)."""
    k, m = b.shape
    L = np.zeros_like(A)
    d = np.ones((k, m))
    ok = np.ones(k, dtype=bool)
    inv = np.empty((k, m))
    for j in range(m):
        v = L[:, j, :j] * d[:, :j]  # L_jk D_k
        p = A[:, j, j] - np.sum(L[:, j, :j] * v, axis=1)
        good = p > 0.0
        ok &= good
        d[:, j] = np.where(good, p, 1.0)
        inv[:, j] = 1.0 / d[:, j]
        if j + 1 < m:
            dots = np.sum(L[:, j + 1 :, :j] * v[:, None, :], axis=2)
            L[:, j + 1 :, j] = (A[:, j + 1 :, j] - dots) * inv[:, j, None]
    y = np.empty_like(b)
    for i in range(m):
        y[:, i] = b[:, i] - np.sum(L[:, i, :i] * y[:, :i], axis=1)
    y *= inv
    x = np.empty_like(b)
    for i in range(m - 1, -1, -1):
        x[:, i] = y[:, i] - np.sum(L[:, i + 1 :, i] * x[:, i + 1 :], axis=1)
    return x, ok


def integrate(
    plan: Plan, Q: FloatArray, dq: FloatArray, lo: FloatArray, hi: FloatArray
) -> FloatArray:
    """``Q ⊕ dq`` over the frame's joints (Pinocchio's ``integrate``), clipped to the limits."""
    out = Q.copy()
    for joint in plan.path:
        iq, iv = joint.idx_q, joint.idx_v
        if joint.family in ("revolute", "prismatic"):
            out[:, iq] = np.minimum(np.maximum(Q[:, iq] + dq[:, iv], lo[iq]), hi[iq])
        elif joint.family == "translation":
            sl = slice(iq, iq + 3)
            out[:, sl] = np.minimum(np.maximum(Q[:, sl] + dq[:, iv : iv + 3], lo[sl]), hi[sl])
        elif joint.family == "continuous":  # SO(2), first-order renormalised as Pinocchio
            c, s = Q[:, iq], Q[:, iq + 1]
            ca, sa = np.cos(dq[:, iv]), np.sin(dq[:, iv])
            c2, s2 = ca * c - sa * s, sa * c + ca * s
            k = (3.0 - (c2 * c2 + s2 * s2)) / 2.0
            out[:, iq], out[:, iq + 1] = k * c2, k * s2
        else:  # planar: SE(2) exponential in the joint's moving frame
            x, y, c0, s0 = Q[:, iq], Q[:, iq + 1], Q[:, iq + 2], Q[:, iq + 3]
            vx, vy, om = dq[:, iv], dq[:, iv + 1], dq[:, iv + 2]
            cv, sv = np.cos(om), np.sin(om)
            big = np.abs(om) > 1e-14
            safe = np.where(big, om, 1.0)
            t0 = np.where(big, (vx * sv - vy * (1.0 - cv)) / safe, vx)
            t1 = np.where(big, (vy * sv + vx * (1.0 - cv)) / safe, vy)
            out[:, iq] = c0 * t0 - s0 * t1 + x
            out[:, iq + 1] = s0 * t0 + c0 * t1 + y
            out[:, iq + 2] = c0 * cv - s0 * sv
            out[:, iq + 3] = s0 * cv + c0 * sv
    return out


def damped_step(
    Jw: FloatArray,
    b: FloatArray,
    lam: FloatArray,
    Q: FloatArray,
    vq: np.ndarray,
    lo: FloatArray,
    hi: FloatArray,
) -> tuple[FloatArray, np.ndarray]:
    """The damped step of each row with the clamping loop of the C kernel.

    ``Δq = Jwᵀ (Jw Jwᵀ + λ² I)⁻¹ b``; joints whose limited coordinate would leave its limits
    are moved exactly onto the limit, their columns removed and ``b`` reduced by their motion,
    and the step re-solved for the others, until no free joint crosses a limit.

    Args:
        Jw: Weighted Jacobians ``(k, m, nv)`` (copied, not modified).
        b: Weighted errors ``(k, m)``.
        lam: Damping per row ``(k,)``.
        Q: Current configurations ``(k, nq)``.
        vq: Coordinate of each velocity with limits, or -1 ``(nv,)``.
        lo: Lower limits ``(nq,)``.
        hi: Upper limits ``(nq,)``.

    Returns:
        ``(dq, ok)``: steps ``(k, nv)`` and whether every factorisation succeeded.
    """
    k, m, nv = Jw.shape
    Jw, b = Jw.copy(), b.copy()
    dq = np.zeros((k, nv))
    fixed = np.zeros((k, nv), dtype=bool)
    ok = np.ones(k, dtype=bool)
    cols = np.flatnonzero(vq >= 0)
    coords = vq[cols]
    eye = np.eye(m)
    G = Jw @ Jw.transpose(0, 2, 1)
    lam2 = (lam**2)[:, None, None] * eye
    pending = np.arange(k)
    while pending.size:
        Jp = Jw[pending]
        y, good = ldl_solve(G[pending] + lam2[pending], b[pending])
        ok[pending[~good]] = False
        pending, Jp, y = pending[good], Jp[good], y[good]
        free = ~fixed[pending]
        dq[pending] = np.where(free, np.einsum("nrv,nr->nv", Jp, y), dq[pending])
        if not cols.size:
            break
        q = Q[pending][:, coords]
        x = q + dq[pending][:, cols]
        low, high = x < lo[coords], x > hi[coords]
        viol = free[:, cols] & (low | high)
        again = viol.any(axis=1)
        if not again.any():
            break
        pending, viol, q = pending[again], viol[again], q[again]
        low = low[again]
        bound = np.where(low, lo[coords], hi[coords])
        for j, c in enumerate(cols):
            hit = viol[:, j]
            if not hit.any():
                continue
            rows = pending[hit]
            dq[rows, c] = bound[hit, j] - q[hit, j]
            fixed[rows, c] = True
            col = Jw[rows, :, c]
            b[rows] -= col * dq[rows, c][:, None]
            G[rows] -= col[:, :, None] * col[:, None, :]
            Jw[rows, :, c] = 0.0
    return dq, ok


def solve_numpy(
    model: pin.Model,
    frame_id: int,
    cache: KernelCache,
    plan: Plan,
    Tt: FloatArray,
    Q: FloatArray,
    opt: Options,
    group: np.ndarray | None,
) -> tuple[FloatArray, FloatArray, FloatArray, np.ndarray, np.ndarray]:
    """The LM iteration of the C kernel, vectorised over the rows still running.

    Args:
        model: The Pinocchio model.
        frame_id: The frame.
        cache: The per-process kernel cache (``robot.cache``) for the batch Jacobian
            evaluators.
        plan: The frame's plan.
        Tt: Targets ``(N, 4, 4)`` (checked: :func:`~manip.ik.fast.options.prepare_rows`).
        Q: Projected starts ``(N, nq)``, modified in place.
        opt: The options.
        group: Dense group labels ``(N,)`` (``-1``: none), or ``None``.

    Returns:
        ``(q, position error [m], orientation error [rad], iterations, status)``, one entry
        per row.
    """
    n, m = Q.shape[0], opt.m
    w = opt.weights[:m]
    lam = np.full(n, opt.lambda0)
    iterations = np.zeros(n, dtype=np.int64)
    status = np.full(n, MAX_ITER, dtype=np.int8)
    T, J = jacobian_batch(model, frame_id, Q, cache=cache)
    e, theta = task_errors(Tt, T, m)
    f = np.sum((w * e) ** 2, axis=1)
    solved = None if group is None else np.zeros(int(group.max(initial=0)) + 1, dtype=bool)
    active = np.arange(n)
    vq = np.array(limited_velocities(plan))[: plan.nv]
    while active.size:
        pos = np.sqrt(np.sum(e[active, :3] ** 2, axis=1))
        done = pos <= opt.tol_position
        if m == 6:
            done &= theta[active] <= opt.tol_orientation
        status[active[done]] = CONVERGED
        stop = done.copy()
        if solved is not None and group is not None:
            g = group[active[done]]
            solved[g[g >= 0]] = True
            ga = group[active]
            dropped = ~done & (ga >= 0) & solved[np.maximum(ga, 0)]
            status[active[dropped]] = GROUP_SOLVED
            stop |= dropped
        out = ~stop & (iterations[active] >= opt.max_iter)
        stop |= out
        stalled = ~stop & ~(lam[active] <= LAMBDA_MAX)
        status[active[stalled]] = STALLED
        stop |= stalled
        active = active[~stop]
        if not active.size:
            break
        iterations[active] += 1
        Jw = w[None, :, None] * J[active, :m]
        dq, ok = damped_step(Jw, w * e[active], lam[active], Q[active], vq, opt.lower, opt.upper)
        lam[active[~ok]] *= opt.lambda_scale
        rows = active[ok]
        if not rows.size:
            continue
        dq = dq[ok]
        Qn = integrate(plan, Q[rows], dq, opt.lower, opt.upper)
        Tn, Jn = jacobian_batch(model, frame_id, Qn, cache=cache)
        en, thetan = task_errors(Tt[rows], Tn, m)
        fn = np.sum((w * en) ** 2, axis=1)
        better = fn < f[rows]
        good = rows[better]
        Q[good], T[good], J[good] = Qn[better], Tn[better], Jn[better]
        e[good], theta[good], f[good] = en[better], thetan[better], fn[better]
        lam[good] = np.maximum(lam[good] / opt.lambda_scale, LAMBDA_MIN)
        lam[rows[~better]] *= opt.lambda_scale
    pos = np.sqrt(np.sum(e[:, :3] ** 2, axis=1))
    if m == 3:
        theta = task_errors(Tt, T, 6)[1]
    return Q, pos, theta, iterations, status
