"""TOPP-RA's two passes in closed form, in numpy: controllable sets backward, greedy forward.

Each stage is solved exactly in closed form rather than by an LP solver (Pham & Pham 2018).
Substituting ``u = (y − x) / (2Δ)`` with ``y = x_{i+1}`` makes every limit of stage ``i`` a slab
``|α x + β y + γ| ≤ λ`` in the ``(x, y)`` plane (:func:`stage_slabs`). The backward pass
computes the controllable sets ``K_i = [lo_i, hi_i]`` (the squared path speeds at ``s_i`` from
which the end can still be reached at rest): eliminating ``y`` from the slabs and
``y ∈ K_{i+1}`` (Fourier–Motzkin: each pair of a lower and an upper bound on ``y`` gives a
linear bound on ``x``) is exact for a 2-D polygon. The pairs among the stage's own slabs do
not depend on ``K_{i+1}`` and are formed for all stages at once (:func:`static_bounds`); the
loop over the stages only takes the minimum of a few lines in ``hi_{i+1}`` / ``lo_{i+1}``
(:func:`prune` keeps the lines of the envelope). The forward pass is greedy: from ``x_0`` it
takes, at each stage, the largest ``y`` the slabs and ``K_{i+1}`` allow (a 1-D bound in closed
form). No safety factor is applied to the speeds. TOPP-RA (0.6.10,
``toppra/algorithm/reachabilitybased/reachability_algorithm.py``) shrinks each forward step to
``x_next = max(x_next − TINY, 0.9999 x_next)`` with ``TINY = 1e-8`` (``toppra/constants.py``)
before clipping it into the controllable set, to stay inside its LP solver's tolerance: it
takes the larger of the two, so ``x = ṡ²`` loses ``1e-8`` (absolute) wherever ``x > 1e-4``,
and 0.01 % only below.

When no timing meets the limits the passes return an :class:`Infeasibility` (where, and why)
instead of a timing; :mod:`.compiled` runs the same passes in C and is checked against these.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from manip.spatial import FloatArray
from manip.trajectory.timing.constraints import LimitRows

__all__ = [
    "TOL",
    "INFEASIBLE_KINDS",
    "Infeasibility",
    "Passes",
    "infeasibility",
    "failed",
    "stage_slabs",
    "normalised",
    "static_bounds",
    "prune",
    "numpy_passes",
]

#: Relative tolerance of the closed-form stage bounds (rounding, not modelling).
TOL = 1e-12

#: Why the passes fail, by failure code (the compiled passes return ``3 · stage + code``):
#: 0 no path speed meets the limits at a stage, 1 the end cannot be reached at rest from it,
#: 2 the start speed is outside the controllable set of the start.
INFEASIBLE_KINDS = ("no-speed", "cannot-stop", "start-speed")


@dataclass(frozen=True)
class Infeasibility:
    """Why no timing meets the limits.

    Attributes:
        kind: One of :data:`INFEASIBLE_KINDS`, ``"stalled"`` (zero speed at both ends of a
            grid interval) or ``"between-grid"`` (with ``dense``: a limit broken between grid
            points that slowing down cannot meet).
        stage: The grid interval where it was found.
        s: Path parameter there.
        reason: One sentence.
    """

    kind: str
    stage: int
    s: float
    reason: str


@dataclass(frozen=True)
class Passes:
    """The outcome of the two passes.

    Attributes:
        x: ``x = ṡ²`` at the grid points, shape (N + 1,) (``nan`` when infeasible).
        controllable: Controllable sets ``[lo, hi]`` of ``x`` per grid point, (N + 1, 2)
            (``nan`` where the backward pass did not reach).
        static_hi: Largest ``x`` each stage's own limits admit, shape (N,) (``nan`` from
            the stage that admits none on).
        failure: Why there is no timing, or ``None``.
    """

    x: FloatArray
    controllable: FloatArray
    static_hi: FloatArray
    failure: Infeasibility | None = None


def infeasibility(code: int, stage: int, s: FloatArray, K: FloatArray) -> Infeasibility:
    """The :class:`Infeasibility` of failure ``code`` (see :data:`INFEASIBLE_KINDS`) at
    ``stage``; ``K`` is the controllable set (for the start-speed message)."""
    if code == 0:
        return Infeasibility(
            INFEASIBLE_KINDS[0],
            stage,
            float(s[stage]),
            f"no path speed meets the limits at s = {s[stage]:.6g} (for example a torque limit "
            "below what gravity needs there)",
        )
    if code == 1:
        return Infeasibility(
            INFEASIBLE_KINDS[1],
            stage,
            float(s[stage]),
            f"the end of the path cannot be reached at rest from s = {s[stage]:.6g}: the limits "
            "cannot stop the arm in time",
        )
    return Infeasibility(
        INFEASIBLE_KINDS[2],
        0,
        0.0,
        f"the start speed is outside the controllable range [{K[0, 0]:g}, {K[0, 1]:g}] of ṡ²",
    )


def failed(code: int, stage: int, s: FloatArray, K: FloatArray, Xhi: FloatArray) -> Passes:
    """:class:`Passes` of a failure: no ``x``; ``K`` and ``Xhi`` as far as they are known (the
    backward pass fills ``K`` from the end down to ``stage + 1``; with code 0 the stages from
    ``stage + 1`` on were not examined)."""
    K = np.array(K, dtype=float)
    Xhi = np.array(Xhi, dtype=float)
    if code == 0:
        K[:] = np.nan
        Xhi[stage + 1 :] = np.nan
    elif code == 1:
        K[: stage + 1] = np.nan
    return Passes(np.full(s.size, np.nan), K, Xhi, infeasibility(code, stage, s, K))


def stage_slabs(rows: LimitRows, delta: FloatArray, scheme: str) -> tuple[FloatArray, ...]:
    """Slabs ``|a x + b y + c| ≤ l`` of each stage in (x_i, y = x_{i+1}), shape (N, K) each.

    Normalised so that ``b ≥ 0`` and ``hypot(a, b) = 1`` (rows with ``a = b = 0`` keep
    ``a = b = 0``).

    Args:
        rows: The limits at the grid points.
        delta: Interval lengths ``Δ_i``, shape (N,).
        scheme: ``"interpolation"`` (rows at both ends) or ``"collocation"`` (start only).

    Returns:
        ``(a, b, c, l)``.
    """
    two_d = (2.0 * delta)[:, None]
    a = [two_d * rows.beta[:-1] - rows.alpha[:-1]]
    b = [rows.alpha[:-1]]
    c = [two_d * rows.gamma[:-1]]
    if scheme == "interpolation":
        a.append(-rows.alpha_end)
        b.append(rows.alpha_end + two_d * rows.beta_end)
        c.append(two_d * rows.gamma_end)
    a_, b_, c_ = (np.concatenate(v, axis=1) for v in (a, b, c))
    lam = np.tile(rows.lam, len(a))
    return normalised(a_, b_, c_, two_d * lam[None, :])


def normalised(
    a: FloatArray, b: FloatArray, c: FloatArray, l_: FloatArray
) -> tuple[FloatArray, ...]:
    """The slabs ``|a x + b y + c| ≤ l`` scaled so that ``b ≥ 0`` and ``hypot(a, b) = 1``
    (rows with ``a = b = 0`` keep ``a = b = 0``), as the passes expect them."""
    norm = np.hypot(a, b)
    norm = np.where(b < 0, -norm, norm)
    norm[norm == 0] = 1.0
    return a / norm, b / norm, c / norm, l_ / np.abs(norm)


#: Stages whose slab pairs :func:`static_bounds` forms at once (its arrays are (stages, K, K)).
CHUNK = 256


def static_bounds(a: FloatArray, b: FloatArray, c: FloatArray, l_: FloatArray) -> tuple:
    """x-range of each stage's own slabs (y eliminated by Fourier–Motzkin), shape (N,) each.

    Each pair (lower bound on y from slab k1, upper bound from slab k2) gives
    ``(b1 a2 − b2 a1) x ≤ b2 (l1 + c1) + b1 (l2 − c2)``; with unit normals ``|D| ≤ 1`` is the
    sine of the angle between the slabs, so parallel slabs are ``|D| ≤ 1e-12``. The pairs are
    formed :data:`CHUNK` stages at a time.

    Returns:
        ``(lo, hi, bad)``: the range, and whether a stage's slabs exclude every ``x``.
    """
    n = a.shape[0]
    if n > CHUNK:
        parts = [
            _static_bounds(a[i : i + CHUNK], b[i : i + CHUNK], c[i : i + CHUNK], l_[i : i + CHUNK])
            for i in range(0, n, CHUNK)
        ]
        return tuple(np.concatenate([p[j] for p in parts]) for j in range(3))
    return _static_bounds(a, b, c, l_)


def _static_bounds(a: FloatArray, b: FloatArray, c: FloatArray, l_: FloatArray) -> tuple:
    n = a.shape[0]
    lo = np.zeros(n)
    bad = np.zeros(n, dtype=bool)
    D = b[:, :, None] * a[:, None, :]
    D -= b[:, None, :] * a[:, :, None]
    E = b[:, None, :] * (l_ + c)[:, :, None]
    E += b[:, :, None] * (l_ - c)[:, None, :]
    flat = np.abs(D) <= TOL
    D[flat] = np.nan
    with np.errstate(invalid="ignore"):
        ratio = E / D
        hi = np.where(D > 0, ratio, np.inf).min(axis=(1, 2))
        lo = np.maximum(lo, np.where(D < 0, ratio, -np.inf).max(axis=(1, 2)))
    if np.any(flat):
        scale = (l_ + np.abs(c)).max(axis=1)
        bad |= np.any(flat & (E < -1e-9 * scale[:, None, None]), axis=(1, 2))
    # slabs without y: |a x + c| ≤ l
    xonly = b == 0
    if np.any(xonly):
        with np.errstate(divide="ignore", invalid="ignore"):
            r1 = (l_ - c) / a
            r2 = (-l_ - c) / a
        up = np.where(a > 0, r1, r2)
        dn = np.where(a > 0, r2, r1)
        mask = xonly & (a != 0)
        hi = np.minimum(hi, np.where(mask, up, np.inf).min(axis=1))
        lo = np.maximum(lo, np.where(mask, dn, -np.inf).max(axis=1))
        zero = xonly & (a == 0)
        bad |= np.any(zero & (np.abs(c) > l_ * (1 + 1e-9)), axis=1)
    return lo, hi, bad


def prune(m: FloatArray, q: FloatArray, low: FloatArray, high: FloatArray, upper: bool) -> tuple:
    """The lines ``q + m h`` (shape (N, K); absent lines have ``q = ±inf``) that form the lower
    (``upper=True``: the min) or upper envelope over ``h ∈ [low, high]``, per stage.

    Walks the envelope from ``low``: from the current line, the next is the line of smaller
    slope that crosses it first; vectorised over the stages, one step per envelope piece.

    Returns:
        Python lists (slopes, intercepts), one list per stage, padded with ``(0, ±inf)``.
    """
    if not upper:
        m, q = -m, -q
    n, k = m.shape
    rows = np.arange(n)
    if k == 0:
        return [[] for _ in rows], [[] for _ in rows]
    finite = np.isfinite(q)
    h_cur = np.asarray(low, dtype=float).copy()
    h_end = np.asarray(high, dtype=float)
    nudge = np.where(np.isfinite(h_end), 1e-9 * np.abs(h_end - h_cur) + 1e-300, 1e-9)
    with np.errstate(invalid="ignore", over="ignore"):
        start = np.where(finite, q + m * (h_cur + nudge)[:, None], np.inf)
    cur = np.argmin(start, axis=1)
    alive = finite[rows, cur]
    picks = [np.where(alive, cur, -1)]
    for _ in range(k - 1):
        if not np.any(alive):
            break
        m_cur = m[rows, cur][:, None]
        q_cur = q[rows, cur][:, None]
        flatter = finite & (m < m_cur)
        with np.errstate(divide="ignore", invalid="ignore"):
            cross = np.where(flatter, (q - q_cur) / (m_cur - m), np.inf)
        nxt = np.argmin(cross, axis=1)
        h_next = cross[rows, nxt]
        alive &= h_next < h_end
        if not np.any(alive):
            break
        cur = np.where(alive, nxt, cur)
        h_cur = np.where(alive, h_next, h_cur)
        picks.append(np.where(alive, nxt, -1))
    idx = np.stack(picks, axis=1)
    have = idx >= 0
    idx = np.where(have, idx, 0)
    mm = np.where(have, np.take_along_axis(m, idx, axis=1), 0.0)
    qq = np.where(have, np.take_along_axis(q, idx, axis=1), np.inf)
    if not upper:
        mm, qq = -mm, -qq
    return mm.tolist(), qq.tolist()


def numpy_passes(
    slabs: tuple[FloatArray, ...], s: FloatArray, xv: FloatArray, x_start: float, x_end: float
) -> Passes:
    """The passes in numpy + a Python loop over the stages (the compiled passes' reference).

    Args:
        slabs: :func:`stage_slabs` of the problem.
        s: The grid, shape (N + 1,).
        xv: Velocity bounds on ``x`` per grid point, shape (N + 1,).
        x_start: ``x`` at the start (``ṡ²``).
        x_end: ``x`` at the end.

    Returns:
        The :class:`Passes` (with a ``failure`` when no timing meets the limits).
    """
    N = s.size - 1
    a, b, c, l_ = slabs
    Xlo, Xhi, bad = static_bounds(a, b, c, l_)
    Xhi = np.minimum(Xhi, xv[:-1])
    nothing = np.full((N + 1, 2), np.nan)
    empty = bad | (Xlo > Xhi * (1 + 1e-9) + 1e-300)
    if np.any(empty):
        return failed(0, int(np.flatnonzero(empty)[0]), s, nothing, Xhi)
    # range of the next stage's bounds: hi_{i+1}, lo_{i+1} ∈ [0, H_i]
    H = np.concatenate([np.minimum(Xhi[1:], xv[1:-1]), [x_end]])
    zero = np.zeros(N)

    # dynamic bounds per stage, as lines in hi_{i+1} (y ≤ hi) and lo_{i+1} (y ≥ lo):
    #   −a x ≤ l + c + b·hi        a x ≤ l − c − b·lo
    neg = (a < 0) & (b > 0)
    pos = (a > 0) & (b > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = np.where(neg | pos, -b / a, 0.0)
        plus = np.where(neg | pos, (l_ + c) / a, 0.0)
        minus = np.where(neg | pos, (l_ - c) / a, 0.0)
    # a < 0: x ≤ −(l + c)/a − (b/a) hi ;  a > 0: x ≥ −(l + c)/a − (b/a) hi
    UH = prune(slope, np.where(neg, -plus, np.inf), zero, H, True)
    LH = prune(slope, np.where(pos, -plus, -np.inf), zero, H, False)
    # a > 0: x ≤ (l − c)/a − (b/a) lo ;  a < 0: x ≥ (l − c)/a − (b/a) lo
    UL = prune(slope, np.where(pos, minus, np.inf), zero, H, True)
    LL = prune(slope, np.where(neg, minus, -np.inf), zero, H, False)
    # a = 0: y-bounds independent of x: y ∈ [(−l − c)/b, (l − c)/b]
    flat = (a == 0) & (b > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        need_hi = np.where(flat, (-l_ - c) / b, -np.inf).max(axis=1).tolist()
        need_lo = np.where(flat, (l_ - c) / b, np.inf).min(axis=1).tolist()
    Xhi_l = Xhi.tolist()
    Xlo_l = Xlo.tolist()

    hi = lo = float(x_end)
    hi_list = [0.0] * (N + 1)
    lo_list = [0.0] * (N + 1)
    hi_list[N] = hi
    lo_list[N] = lo
    for i in range(N - 1, -1, -1):
        if hi < need_hi[i] or lo > need_lo[i]:
            return failed(1, i, s, np.array([lo_list, hi_list]).T, Xhi)
        h = Xhi_l[i]
        for m, q in zip(*(UH[0][i], UH[1][i])):
            v = q + m * hi
            if v < h:
                h = v
        for m, q in zip(UL[0][i], UL[1][i]):
            v = q + m * lo
            if v < h:
                h = v
        w = Xlo_l[i]
        for m, q in zip(LH[0][i], LH[1][i]):
            v = q + m * hi
            if v > w:
                w = v
        for m, q in zip(LL[0][i], LL[1][i]):
            v = q + m * lo
            if v > w:
                w = v
        if w > h * (1 + 1e-9) + 1e-300:
            return failed(1, i, s, np.array([lo_list, hi_list]).T, Xhi)
        hi = h
        lo = w if w < h else h
        hi_list[i] = hi
        lo_list[i] = lo
    K = np.array([lo_list, hi_list]).T
    if not (lo_list[0] * (1 - 1e-9) - 1e-300 <= x_start <= hi_list[0] * (1 + 1e-9) + 1e-300):
        return failed(2, 0, s, K, Xhi)

    # forward pass: y ≤ (l − c − a x)/b for each slab with b > 0, x ∈ K_i
    with np.errstate(divide="ignore", invalid="ignore"):
        fm = np.where(b > 0, -a / b, 0.0)
        fq = np.where(b > 0, (l_ - c) / b, np.inf)
    FM, FQ = prune(fm, fq, K[:-1, 0], K[:-1, 1], True)
    xs = [0.0] * (N + 1)
    x = float(x_start)
    xs[0] = x
    for i in range(N):
        y = hi_list[i + 1]
        for m, q in zip(FM[i], FQ[i]):
            v = q + m * x
            if v < y:
                y = v
        if y < lo_list[i + 1]:
            y = lo_list[i + 1]  # rounding: the exact bound is at least lo
        if y < 0.0:
            y = 0.0
        x = y
        xs[i + 1] = x
    return Passes(np.array(xs), K, Xhi)
