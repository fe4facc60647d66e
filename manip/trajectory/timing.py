"""Time-optimal timing of a geometric path: reachability analysis (TOPP-RA) in closed form.

Given a path ``q(s)``, ``s ∈ [0, s_end]`` (any :class:`~manip.trajectory.base.Trajectory` read as a
function of its own parameter), :func:`time_optimal` finds the fastest timing law ``s(t)`` that
starts and ends at rest and respects joint velocity, acceleration and (with a robot) torque
limits. Along the path ``q̇ = q' ṡ``, ``q̈ = q' s̈ + q'' ṡ²`` and, from the equations of motion,
``τ = a(s) s̈ + b(s) ṡ² + c(s)`` with ``a = M q'``, ``b = M q'' + C(q, q') q'`` and ``c = g(q)``
(three :func:`pinocchio.rnea` calls per grid point: ``c = rnea(q, 0, 0)``,
``a = rnea(q, 0, q') − c``, ``b = rnea(q, q', q'') − c``). In ``x = ṡ²`` and ``u = s̈`` every
limit is linear (Verscheure et al. 2009; Pham & Pham, "A new approach to time-optimal path
parameterization based on reachability analysis", 2018):

* velocity ``|q'_j| √x ≤ v_j``  →  ``x ≤ (v_j / |q'_j|)²``;
* acceleration ``|q'_j u + q''_j x| ≤ a_j``;
* torque ``|a_j u + b_j x + c_j| ≤ τ_j``.

Discretisation. The parameter is cut into a grid ``s_0 = 0 < … < s_N = s_end``; on interval
``i`` the path acceleration ``u_i`` is constant, so ``x_{i+1} = x_i + 2 Δ_i u_i`` exactly and
``s(t)`` is a quadratic in ``t`` on each interval. The limits are imposed at both ends of every
interval with that interval's ``u_i`` (TOPP-RA's *interpolation* scheme, the default here and
TOPP-RA's default for accelerations), or at the start only (``scheme="collocation"``).
Between grid points the limits hold only up to the discretisation error, which shrinks as
``O(Δ²)`` for a smooth path (a few 1e-4 relative on the test paths at 500 intervals).

Algorithm. TOPP-RA's two passes, each stage solved exactly in closed form rather than by an LP
solver. Substituting ``u = (y − x) / (2Δ)`` with ``y = x_{i+1}`` makes every limit of stage
``i`` a slab ``|α x + β y + γ| ≤ λ`` in the ``(x, y)`` plane. The backward pass computes the
controllable sets ``K_i = [lo_i, hi_i]`` (the squared path speeds at ``s_i`` from which the end
can still be reached at rest): eliminating ``y`` from the slabs and ``y ∈ K_{i+1}``
(Fourier–Motzkin: each pair of a lower and an upper bound on ``y`` gives a linear bound on
``x``) is exact for a 2-D polygon. The pairs among the stage's own slabs do not depend on
``K_{i+1}`` and are formed for all stages at once in numpy; the loop over the stages only takes
the minimum of a few lines in ``hi_{i+1}`` / ``lo_{i+1}``. The forward pass is greedy: from
``x_0 = 0`` it takes, at each stage, the largest ``y`` the slabs and ``K_{i+1}`` allow (a 1-D
bound in closed form). No division by a limit coefficient is needed where a joint does not move
(``q'_j = 0``), and no safety factor is applied to the velocities (TOPP-RA shrinks each step by
0.01 % to stay inside its LP solver's tolerance).

Paths with corners. When the path is a :class:`~manip.trajectory.base.PiecewisePolynomial`
whose tangent ``q'`` jumps at a breakpoint, the arm must stop there (the acceleration would be
infinite otherwise): such breakpoints are added to the grid with ``ṡ = 0`` forced, with at
least two intervals in every piece, and the limits at the end of each interval use the
derivatives of the piece the interval lies in (one-sided limits). Where only ``q''`` jumps
(a blend) the same one-sided evaluation keeps the acceleration limits exact at the joint.

Jerk. A TOPP timing has constant ``s̈`` on each interval, so ``s⃛`` is zero inside the intervals
and undefined (impulsive) at the grid points: the jerk that :class:`TimeParameterized` reports
there is ``q''' ṡ³ + 3 q'' ṡ s̈`` inside an interval and meaningless across the joints. Jerk
limits are not part of the problem; use :mod:`manip.trajectory.optimize` for jerk-limited
motion.

Measured (2-core Xeon VM, one core, numpy 2.4, gcc 12, toppra 0.6.10; medians over 5 seeded
8-waypoint chord-length splines per robot; ``benchmarks/bench_trajectory.py``): on the same path
and the same grid, the durations agree with TOPP-RA's to 2e-8 relative (the same discretised
problem, solved exactly here). Velocity and acceleration limits, Panda / PUMA 560: 0.8–1.1 ms
at N = 100 (TOPP-RA 2.8–4.3 ms), 1.2 ms at N = 500 (9.7 ms), 1.6–1.8 ms at N = 1000
(18–20 ms), i.e. 4–12× faster; with torque limits at N = 500, 3.0–3.6 ms against 13 ms. The
compiled passes are built once per machine (≈ 0.1 s, cached in ``$MANIP_CACHE_DIR/timing``);
without a C compiler the numpy passes take 2–11 ms (still faster than TOPP-RA).
"""

from __future__ import annotations

import ctypes
import hashlib
import math
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import CubicSpline

from manip.errors import InvalidInput, ManipError, TimingInfeasible
from manip.safety import first_line, quote, require_count, require_memory
from manip.safety.budget import format_count
from manip.spatial import FloatArray
from manip.trajectory.base import Limits, PiecewisePolynomial, TimeParameterized, Trajectory
from manip.validate import choice, flag, integer, number, real_array

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = [
    "BACKENDS",
    "DEFAULT_GRID",
    "SCHEMES",
    "TimingInfeasible",
    "TimeOptimalResult",
    "time_optimal",
    "time_optimal_through",
    "chord_length_path",
    "path_dynamics",
]

#: Number of grid intervals when ``grid`` is not given.
DEFAULT_GRID = 500

#: Valid ``scheme`` values: where on each grid interval the limits are imposed.
SCHEMES = ("interpolation", "collocation")

#: Valid ``backend`` values: ``"auto"``, ``"compiled"`` (C passes), ``"numpy"``.
BACKENDS = ("auto", "compiled", "numpy")

#: Relative tolerance of the closed-form stage bounds (rounding, not modelling).
_TOL = 1e-12


@dataclass(frozen=True)
class TimeOptimalResult:
    """A time-optimal timing of a path.

    Attributes:
        trajectory: The timed path, ``q(s(t))``; its ``timing`` is a degree-2
            :class:`PiecewisePolynomial` with one piece per grid interval.
        duration: Its duration [s].
        s: Grid of the path parameter, shape (N + 1,).
        sd: Path speed ``ṡ`` at the grid points, shape (N + 1,) [1/s in units of s].
        sdd: Path acceleration ``s̈`` on each interval, shape (N,).
        t: Time at each grid point, shape (N + 1,) [s].
        controllable: Controllable squared path speeds ``[lo, hi]`` per grid point, (N + 1, 2).
        max_sd: Largest path speed each grid point admits on its own (the "maximum velocity
            curve" of the velocity, acceleration and torque limits), shape (N + 1,).
        active: Per interval, the limit used the most (``"acceleration joint 3"``,
            ``"velocity joint 1"``, ``"torque joint 2"``; ``"none"`` below 99.9 % of every
            limit).
        usage: Per interval, ``|value| / limit`` of that limit (1 when it is active).
        compute_time: Wall-clock time of the computation [s] (in :meth:`to_dict` only when
            asked for: it differs between identical runs).
        scheme: ``"interpolation"`` or ``"collocation"``.
        torque: Whether torque limits were part of the problem.
        backend: Which passes ran: ``"compiled"`` or ``"numpy"``.
        slowdown: Uniform slow-down applied so that the limits hold between grid points too
            (1 when they already did, or with ``dense=False``).
    """

    trajectory: TimeParameterized
    duration: float
    s: FloatArray
    sd: FloatArray
    sdd: FloatArray
    t: FloatArray
    controllable: FloatArray
    max_sd: FloatArray
    active: tuple[str, ...]
    usage: FloatArray
    compute_time: float
    scheme: str
    torque: bool
    backend: str = "numpy"
    slowdown: float = 1.0

    @property
    def grid_size(self) -> int:
        """Number of grid intervals N."""
        return int(self.s.size - 1)

    def active_fractions(self) -> dict[str, float]:
        """Fraction of the duration spent with each limit active (``"none"`` included)."""
        dt = np.diff(self.t)
        out: dict[str, float] = {}
        for name, d in zip(self.active, dt):
            out[name] = out.get(name, 0.0) + float(d)
        total = float(dt.sum())
        return {k: v / total for k, v in sorted(out.items(), key=lambda kv: -kv[1])}

    def timings(self) -> dict[str, float]:
        """Wall-clock seconds of the computation (``compute_time``)."""
        return {"compute_time": float(self.compute_time)}

    def to_dict(self, timings: bool = False) -> dict[str, Any]:
        """Plain values, ready for JSON.

        Args:
            timings: Add ``"timings"`` (:meth:`timings`). Off, the same inputs give the same
                dict.
        """
        out = {
            "duration": self.duration,
            "grid_size": self.grid_size,
            "scheme": self.scheme,
            "torque": self.torque,
            "slowdown": self.slowdown,
            "s": self.s.tolist(),
            "sd": self.sd.tolist(),
            "sdd": self.sdd.tolist(),
            "t": self.t.tolist(),
            "active": list(self.active),
            "active_fractions": self.active_fractions(),
        }
        if timings:
            out["timings"] = self.timings()
        return out


# ---------------------------------------------------------------------- path dynamics
def path_dynamics(
    robot: Robot,
    q: ArrayLike,
    qs: ArrayLike,
    qss: ArrayLike,
    *,
    payload: Any = None,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Coefficients of ``τ = a s̈ + b ṡ² + c`` at path points, by Pinocchio's RNEA.

    Args:
        robot: The robot.
        q: Joint values at the points, shape (n, dof) [rad] / [m].
        qs: Path tangents ``q' = dq/ds``, shape (n, dof).
        qss: Path curvatures ``q'' = d²q/ds²``, shape (n, dof).
        payload: A :class:`manip.dynamics.Payload` (or a :class:`pinocchio.Inertia` in the
            tool frame).

    Returns:
        ``(a, b, c)``, each of shape (n, dof): ``a = M q'``, ``b = M q'' + C(q, q') q'``,
        ``c = g(q)`` [N·m] / [N] (per unit of ``s̈``, ``ṡ²``, 1).

    Without a payload and for arms whose joints all have one coordinate, the ``3 n`` RNEA
    evaluations run in one call of the CasADi mirror's RNEA compiled to C (equal to
    :func:`pinocchio.rnea` to 1e-10, 6× faster than a Python loop over it); otherwise, or
    without a C compiler, a loop over :func:`pinocchio.rnea`.
    """
    import pinocchio as pin

    q = np.atleast_2d(real_array(q, "q"))
    qs = np.atleast_2d(real_array(qs, "q' (qs)"))
    qss = np.atleast_2d(real_array(qss, "q'' (qss)"))
    if q.shape[1] != robot.nv or qs.shape != q.shape or qss.shape != q.shape:
        raise InvalidInput(
            f"path dynamics need (n, {robot.nv}) arrays, got q {q.shape}, q' {qs.shape}, "
            f"q'' {qss.shape}"
        )
    n = q.shape[0]
    zero = np.zeros_like(q)
    batch = _compiled_rnea(robot, 3 * n) if payload is None and robot.nq == robot.nv else None
    if batch is not None:
        Q = np.concatenate([q, q, q]).T
        V = np.concatenate([zero, zero, qs]).T
        A = np.concatenate([zero, qs, qss]).T
        tau = np.asarray(batch(Q, V, A), dtype=float).T
        c = tau[:n]
        return tau[n : 2 * n] - c, tau[2 * n :] - c, c
    model = _dynamics_model(robot, payload)
    data = model.createData()
    zero = np.zeros(robot.nv)
    a = np.empty_like(q)
    b = np.empty_like(q)
    c = np.empty_like(q)
    rnea = pin.rnea
    convert = robot.q_from_joint_values
    direct = robot.nq == robot.nv
    for k in range(n):
        config = q[k] if direct else convert(q[k])
        g = rnea(model, data, config, zero, zero).copy()
        c[k] = g
        a[k] = rnea(model, data, config, zero, qs[k]) - g
        b[k] = rnea(model, data, config, qs[k], qss[k]) - g
    return a, b, c


def _compiled_rnea(robot: Robot, n: int) -> Any:
    """The mirror's RNEA compiled to C and mapped over ``n`` columns (numpy in, numpy out), or
    ``None`` without a C compiler. Cached in ``robot.cache`` (the library per robot, the maps
    for the last few sizes)."""
    from manip import symbolic

    key = ("manip.trajectory.timing.rnea", id(robot.model))
    entry = robot.cache.get(key)
    if entry is None:
        entry = {"fn": None, "maps": {}}
        if symbolic.compiler_available():
            try:
                entry["fn"] = symbolic.mirror(robot).rnea_function(backend="compiled")
            except (ManipError, RuntimeError):
                entry["fn"] = None
        robot.cache[key] = entry
    if entry["fn"] is None:
        return None
    maps = entry["maps"]
    if n not in maps:
        if len(maps) >= 8:
            maps.pop(next(iter(maps)))
        maps[n] = symbolic.numeric(entry["fn"].map(n, "serial"))
    return maps[n]


def _dynamics_model(robot: Robot, payload: Any) -> Any:
    """The robot's model, with a payload rigidly attached when given.

    A payload is a :class:`manip.dynamics.Payload` (at its frame, the tool by default) or a
    :class:`pinocchio.Inertia` expressed in the tool frame.
    """
    if payload is None:
        return robot.model
    import pinocchio as pin

    from manip import dynamics

    if isinstance(payload, dynamics.Payload):
        return dynamics.with_payload(robot, payload).model
    if isinstance(payload, pin.Inertia):
        return dynamics.add_payload(
            robot.model,
            robot.frame_id(),
            dynamics.Payload(
                mass=float(payload.mass),
                com=np.asarray(payload.lever, dtype=float),
                inertia=np.asarray(payload.inertia, dtype=float),
            ),
        )
    raise InvalidInput(
        "payload must be a manip.dynamics.Payload or a pinocchio.Inertia in the tool frame, "
        f"got {type(payload).__name__}"
    )


# ---------------------------------------------------------------------- grid and path data
def _grid(path: Trajectory, grid: int | ArrayLike | None) -> tuple[FloatArray, FloatArray]:
    """The grid and the path's corners (breakpoints where q' jumps) on it.

    An integer grid puts the path's breakpoints on grid points and spreads the intervals over
    the pieces in proportion to their length (at least one per piece, two next to a corner):
    inside a piece the limits are smooth functions of ``s``, which keeps the error between
    grid points at ``O(Δ²)``; a piece boundary inside an interval would make it ``O(Δ)``.
    """
    s_end = float(path.duration)
    corners = _corners(path)
    if grid is None or isinstance(grid, (int, np.integer)):
        n = DEFAULT_GRID if grid is None else int(grid)
        if isinstance(grid, bool) or n < 2:
            raise InvalidInput(
                f"grid must be an integer ≥ 2 or an array of s values, got {quote(grid)}"
            )
        knots = np.unique(np.clip(np.asarray(path.breakpoints(), dtype=float), 0.0, s_end))
        knots = np.union1d(knots, [0.0, s_end])
        lengths = np.diff(knots)
        minimum = 2 if corners.size else 1
        counts = np.maximum(minimum, np.round(n * lengths / s_end)).astype(int)
        parts = [np.linspace(lo, hi, k + 1)[:-1] for lo, hi, k in zip(knots, knots[1:], counts)]
        s = np.concatenate([*parts, [s_end]])
    else:
        s = real_array(grid, "grid (s values)", finite=False).reshape(-1)
        if s.size < 3 or not np.all(np.isfinite(s)):
            raise InvalidInput("grid must have at least 3 finite s values")
        if np.any(np.diff(s) <= 0):
            raise InvalidInput("grid s values must increase strictly")
        scale = max(1.0, s_end)
        if abs(s[0]) > 1e-12 * scale or abs(s[-1] - s_end) > 1e-9 * scale:
            raise InvalidInput(
                f"grid must run from 0 to the path's end s = {s_end:g}, got {s[0]:g} … {s[-1]:g}"
            )
        s = s.copy()
        s[0], s[-1] = 0.0, s_end
        if corners.size:
            s = np.union1d(s, corners)
    return s, corners


def _piece_values(pp: PiecewisePolynomial, s: FloatArray, piece: np.ndarray, order: int) -> Any:
    """Derivative ``order`` of the polynomial pieces ``piece`` evaluated at ``s`` (one-sided)."""
    c = pp._derivatives[order].c  # (k, m, dof)
    x = pp.ppoly.x
    tau = (s - x[piece])[:, None]
    out = np.zeros((s.size, c.shape[2]))
    for row in c:
        out = out * tau + row[piece]
    return out


def _corners(path: Trajectory) -> FloatArray:
    if not isinstance(path, PiecewisePolynomial) or path.ppoly.x.size <= 2:
        return np.empty(0)
    x = path.ppoly.x
    inner = x[1:-1]
    left = _piece_values(path, inner, np.arange(inner.size), 1)
    right = _piece_values(path, inner, np.arange(1, inner.size + 1), 1)
    scale = np.maximum(np.abs(left).max(axis=1), np.abs(right).max(axis=1))
    jump = np.abs(left - right).max(axis=1)
    return inner[jump > 1e-9 * np.maximum(scale, 1e-300)]


def _left_limits(path: Trajectory, s: FloatArray) -> tuple[np.ndarray, FloatArray, FloatArray]:
    """Grid points 1..N that sit on a path breakpoint, with q', q'' from the piece on the left."""
    if not isinstance(path, PiecewisePolynomial) or path.ppoly.x.size <= 2:
        return np.empty(0, dtype=int), np.empty((0, path.dof)), np.empty((0, path.dof))
    x = path.ppoly.x
    inner = x[1:-1]
    pos = np.searchsorted(s, inner)
    pos = np.clip(pos, 0, s.size - 1)
    hit = np.abs(s[pos] - inner) <= 1e-12 * max(1.0, float(x[-1]))
    idx = pos[hit]
    pieces = np.flatnonzero(hit)  # breakpoint k+1 is the end of piece k
    return idx, _piece_values(path, s[idx], pieces, 1), _piece_values(path, s[idx], pieces, 2)


# ---------------------------------------------------------------------- the solver
@dataclass
class _Rows:
    """Limits ``|alpha u + beta x + gamma| ≤ lam`` at the grid points (one column per limit)."""

    alpha: FloatArray  # (N + 1, K)
    beta: FloatArray
    gamma: FloatArray
    lam: FloatArray  # (K,)
    labels: list[str]
    # the same at the end of each interval with the left piece's derivatives (N, K)
    alpha_end: FloatArray
    beta_end: FloatArray
    gamma_end: FloatArray


def _stage_slabs(rows: _Rows, delta: FloatArray, scheme: str) -> tuple[FloatArray, ...]:
    """Slabs ``|a x + b y + c| ≤ l`` of each stage in (x_i, y = x_{i+1}), shape (N, K) each.

    Normalised so that ``b ≥ 0`` and ``hypot(a, b) = 1`` (rows with ``a = b = 0`` keep
    ``a = b = 0``).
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
    l_ = two_d * lam[None, :]
    norm = np.hypot(a_, b_)
    norm = np.where(b_ < 0, -norm, norm)
    norm[norm == 0] = 1.0
    return a_ / norm, b_ / norm, c_ / norm, l_ / np.abs(norm)


def _static_bounds(a: FloatArray, b: FloatArray, c: FloatArray, l_: FloatArray) -> tuple:
    """x-range of each stage's own slabs (y eliminated by Fourier–Motzkin), shape (N,) each.

    Each pair (lower bound on y from slab k1, upper bound from slab k2) gives
    ``(b1 a2 − b2 a1) x ≤ b2 (l1 + c1) + b1 (l2 − c2)``; with unit normals ``|D| ≤ 1`` is the
    sine of the angle between the slabs, so parallel slabs are ``|D| ≤ 1e-12``.
    """
    n = a.shape[0]
    lo = np.zeros(n)
    bad = np.zeros(n, dtype=bool)
    D = b[:, :, None] * a[:, None, :]
    D -= b[:, None, :] * a[:, :, None]
    E = b[:, None, :] * (l_ + c)[:, :, None]
    E += b[:, :, None] * (l_ - c)[:, None, :]
    flat = np.abs(D) <= _TOL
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


def _prune(m: FloatArray, q: FloatArray, low: FloatArray, high: FloatArray, upper: bool) -> tuple:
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


# ---------------------------------------------------------------------- compiled passes
_C_SOURCE = r"""
#include <math.h>

#define MANIP_TOPP_ABI 1
int manip_topp_abi(void) { return MANIP_TOPP_ABI; }

/* TOPP-RA passes on N stages of K slabs |a x + b y + c| <= l (row-major (N, K), b >= 0,
   hypot(a, b) = 1 or a = b = 0). xv: (N + 1) velocity bounds on x. Outputs: lo, hi, xs
   (N + 1), Xlo, Xhi (N). Returns -1, or 3 * stage + kind on failure (kind 0: no x at the
   stage, 1: the end cannot be reached at rest from it, 2: start outside K_0). */
long manip_topp(long N, long K, const double *a, const double *b, const double *c,
                const double *l, const double *xv, double x_start, double x_end,
                double *lo, double *hi, double *xs, double *Xlo, double *Xhi)
{
    for (long i = 0; i < N; ++i) {
        const double *ai = a + i * K, *bi = b + i * K, *ci = c + i * K, *li = l + i * K;
        double H = xv[i], L = 0.0, scale = 0.0;
        int bad = 0;
        for (long k = 0; k < K; ++k) {
            double s = li[k] + fabs(ci[k]);
            if (s > scale) scale = s;
        }
        for (long k1 = 0; k1 < K; ++k1) {
            double a1 = ai[k1], b1 = bi[k1], p1 = li[k1] + ci[k1];
            if (b1 == 0.0) {
                if (a1 > 0.0) {
                    double r1 = (li[k1] - ci[k1]) / a1, r2 = (-li[k1] - ci[k1]) / a1;
                    if (r1 < H) H = r1;
                    if (r2 > L) L = r2;
                } else if (a1 < 0.0) {
                    double r1 = (li[k1] - ci[k1]) / a1, r2 = (-li[k1] - ci[k1]) / a1;
                    if (r2 < H) H = r2;
                    if (r1 > L) L = r1;
                } else if (fabs(ci[k1]) > li[k1] * (1.0 + 1e-9)) {
                    bad = 1;
                }
            }
            for (long k2 = 0; k2 < K; ++k2) {
                double D = b1 * ai[k2] - bi[k2] * a1;
                double E = bi[k2] * p1 + b1 * (li[k2] - ci[k2]);
                if (fabs(D) <= 1e-12) {
                    if (E < -1e-9 * scale) bad = 1;
                } else if (D > 0.0) {
                    double r = E / D;
                    if (r < H) H = r;
                } else {
                    double r = E / D;
                    if (r > L) L = r;
                }
            }
        }
        Xlo[i] = L;
        Xhi[i] = H;
        if (bad || L > H * (1.0 + 1e-9) + 1e-300) return 3 * i;
    }
    double h = x_end, w = x_end;
    lo[N] = w;
    hi[N] = h;
    for (long i = N - 1; i >= 0; --i) {
        const double *ai = a + i * K, *bi = b + i * K, *ci = c + i * K, *li = l + i * K;
        double H = Xhi[i], L = Xlo[i];
        for (long k = 0; k < K; ++k) {
            double ak = ai[k], bk = bi[k];
            if (!(bk > 0.0)) continue;
            double up = li[k] + ci[k] + bk * h; /* -a x <= up */
            double dn = li[k] - ci[k] - bk * w; /*  a x <= dn */
            if (ak < 0.0) {
                double r = up / -ak, r2 = dn / ak;
                if (r < H) H = r;
                if (r2 > L) L = r2;
            } else if (ak > 0.0) {
                double r = -up / ak, r2 = dn / ak;
                if (r > L) L = r;
                if (r2 < H) H = r2;
            } else if (up < 0.0 || dn < 0.0) {
                return 3 * i + 1;
            }
        }
        if (L > H * (1.0 + 1e-9) + 1e-300) return 3 * i + 1;
        h = H;
        w = L < H ? L : H;
        lo[i] = w;
        hi[i] = h;
    }
    if (!(lo[0] * (1.0 - 1e-9) - 1e-300 <= x_start && x_start <= hi[0] * (1.0 + 1e-9) + 1e-300))
        return 2;
    double x = x_start;
    xs[0] = x;
    for (long i = 0; i < N; ++i) {
        const double *ai = a + i * K, *bi = b + i * K, *ci = c + i * K, *li = l + i * K;
        double y = hi[i + 1];
        for (long k = 0; k < K; ++k) {
            if (bi[k] > 0.0) {
                double v = (li[k] - ci[k] - ai[k] * x) / bi[k];
                if (v < y) y = v;
            }
        }
        if (y < lo[i + 1]) y = lo[i + 1];
        if (y < 0.0) y = 0.0;
        x = y;
        xs[i + 1] = x;
    }
    return -1;
}
"""

#: Compiler flags of the passes (no fast-math: the bounds rely on IEEE infinities).
_C_FLAGS = ("-O2",)

_KERNEL: dict[str, Any] = {}
_KERNEL_LOCK = threading.Lock()


def kernel_cache_dir() -> Path:
    """Where the compiled TOPP passes are kept: ``$MANIP_CACHE_DIR/timing``."""
    from manip.kinematics import batch as bf

    return bf.cache_dir().parent / "timing"


def _compiled_kernel(required: bool) -> Any:
    """The loaded C passes (built once per machine, verified once per process), or ``None``.

    Raises:
        CompilerNotFound / CompilationFailed: only with ``required``.
    """
    from manip.kinematics import batch as bf

    with _KERNEL_LOCK:
        if "fn" in _KERNEL:
            return _KERNEL["fn"]
        if "error" in _KERNEL and not required:
            return None
        cmd = bf.find_compiler()
        if cmd is None:
            _KERNEL["error"] = "no C compiler"
            if required:
                raise bf.CompilerNotFound("no C compiler found ($CC, cc, gcc, clang)")
            return None
        key_text = "\\n".join([_C_SOURCE, bf._compiler_id(cmd), " ".join(_C_FLAGS), bf._cpu_id()])
        key = hashlib.sha256(key_text.encode()).hexdigest()[:32]
        path = kernel_cache_dir() / f"topp_{key}.so"
        problem = ""
        if not path.exists():
            path, problem = bf._build(_C_SOURCE, cmd, _C_FLAGS, path)
        fn = None
        if not problem:
            try:
                lib = ctypes.CDLL(str(path))
                lib.manip_topp_abi.restype = ctypes.c_int
                if lib.manip_topp_abi() != 1:
                    raise OSError("ABI mismatch")
                fn = lib.manip_topp
                fn.argtypes = (
                    [ctypes.c_long, ctypes.c_long]
                    + [ctypes.c_void_p] * 5
                    + [
                        ctypes.c_double,
                        ctypes.c_double,
                    ]
                    + [ctypes.c_void_p] * 5
                )
                fn.restype = ctypes.c_long
                fn.manip_library = lib
                problem = _verify_kernel(fn)
            except (OSError, AttributeError) as exc:
                problem = f"{path}: cannot load ({exc})"
            if problem:
                fn = None
                try:
                    path.unlink()
                except OSError:
                    pass
        if fn is None:
            _KERNEL["error"] = problem
            if required:
                raise bf.CompilationFailed(f"the TOPP passes did not build: {problem}")
            return None
        _KERNEL["fn"] = fn
        return fn


def _call_kernel(
    fn: Any, slabs: tuple[FloatArray, ...], xv: FloatArray, x_start: float, x_end: float
) -> tuple[int, FloatArray, FloatArray, FloatArray, FloatArray]:
    a, b, c, l_ = (np.ascontiguousarray(v, dtype=float) for v in slabs)
    N, K = a.shape
    xv = np.ascontiguousarray(xv, dtype=float)
    lo, hi, xs = np.empty(N + 1), np.empty(N + 1), np.zeros(N + 1)
    Xlo, Xhi = np.empty(N), np.empty(N)
    status = fn(
        N,
        K,
        a.ctypes.data,
        b.ctypes.data,
        c.ctypes.data,
        l_.ctypes.data,
        xv.ctypes.data,
        float(x_start),
        float(x_end),
        lo.ctypes.data,
        hi.ctypes.data,
        xs.ctypes.data,
        Xlo.ctypes.data,
        Xhi.ctypes.data,
    )
    return int(status), np.stack([lo, hi], axis=1), xs, Xlo, Xhi


def _verify_kernel(fn: Any) -> str:
    """Compare the compiled passes with the numpy ones on a random torque-like problem."""
    rng = np.random.default_rng(7)
    n_points, dof = 41, 3
    s = np.linspace(0.0, 2.0, n_points)
    alpha = rng.normal(size=(n_points, dof)) + 1.5
    beta = rng.normal(size=(n_points, dof))
    gamma = 0.2 * rng.normal(size=(n_points, dof))
    rows = _Rows(alpha, beta, gamma, np.full(dof, 2.0), [""] * dof, alpha[1:], beta[1:], gamma[1:])
    xv = np.full(n_points, 3.0)
    slabs = _stage_slabs(rows, np.diff(s), "interpolation")
    status, K, xs, _, Xhi = _call_kernel(fn, slabs, xv, 0.0, 0.0)
    try:
        xs_ref, K_ref, Xhi_ref = _numpy_passes(slabs, s, xv, 0.0, 0.0)
    except TimingInfeasible:
        return "" if status >= 0 else "compiled passes succeed where numpy fails"
    if status >= 0:
        return f"compiled passes failed (status {status}) where numpy succeeds"
    for got, want in ((xs, xs_ref), (K, K_ref), (Xhi, Xhi_ref)):
        if not np.allclose(got, want, rtol=1e-9, atol=1e-12):
            return f"compiled passes disagree with numpy by {np.max(np.abs(got - want)):.3g}"
    return ""


def _reachability(
    rows: _Rows,
    s: FloatArray,
    xv: FloatArray,
    scheme: str,
    x_start: float,
    x_end: float,
    backend: str,
) -> tuple[FloatArray, FloatArray, FloatArray, str]:
    """Backward (controllable sets) and forward (greedy) passes.

    Returns:
        ``(x, K, X_static_hi, backend used)``.
    """
    slabs = _stage_slabs(rows, np.diff(s), scheme)
    fn = None if backend == "numpy" else _compiled_kernel(required=backend == "compiled")
    if fn is None:
        xs, K, Xhi = _numpy_passes(slabs, s, xv, x_start, x_end)
        used = "numpy"
    else:
        status, K, xs, Xlo, Xhi = _call_kernel(fn, slabs, xv, x_start, x_end)
        used = "compiled"
        if status >= 0:
            i, kind = divmod(status, 3)
            _raise_infeasible(kind, i, s, K)
    if not np.all(np.isfinite(xs)):
        raise InvalidInput(
            "the limits do not bound the path speed (give a finite velocity, acceleration or "
            "torque limit for a joint that moves)"
        )
    return xs, K, Xhi, used


def _raise_infeasible(kind: int, i: int, s: FloatArray, K: FloatArray) -> None:
    if kind == 0:
        raise TimingInfeasible(
            f"no path speed meets the limits at s = {s[i]:.6g} (for example a torque limit "
            "below what gravity needs there)",
            float(s[i]),
        )
    if kind == 1:
        raise TimingInfeasible(
            f"the end of the path cannot be reached at rest from s = {s[i]:.6g}: the limits "
            "cannot stop the arm in time",
            float(s[i]),
        )
    raise TimingInfeasible(
        f"the start speed is outside the controllable range [{K[0, 0]:g}, {K[0, 1]:g}] of ṡ²",
        0.0,
    )


def _numpy_passes(
    slabs: tuple[FloatArray, ...], s: FloatArray, xv: FloatArray, x_start: float, x_end: float
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The passes in numpy + a Python loop over the stages (the compiled kernel's reference)."""
    N = s.size - 1
    a, b, c, l_ = slabs
    Xlo, Xhi, bad = _static_bounds(a, b, c, l_)
    Xhi = np.minimum(Xhi, xv[:-1])
    empty = bad | (Xlo > Xhi * (1 + 1e-9) + 1e-300)
    if np.any(empty):
        _raise_infeasible(0, int(np.flatnonzero(empty)[0]), s, np.zeros((1, 2)))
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
    UH = _prune(slope, np.where(neg, -plus, np.inf), zero, H, True)
    LH = _prune(slope, np.where(pos, -plus, -np.inf), zero, H, False)
    # a > 0: x ≤ (l − c)/a − (b/a) lo ;  a < 0: x ≥ (l − c)/a − (b/a) lo
    UL = _prune(slope, np.where(pos, minus, np.inf), zero, H, True)
    LL = _prune(slope, np.where(neg, minus, -np.inf), zero, H, False)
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
            _raise_infeasible(1, i, s, np.zeros((1, 2)))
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
            _raise_infeasible(1, i, s, np.zeros((1, 2)))
        hi = h
        lo = w if w < h else h
        hi_list[i] = hi
        lo_list[i] = lo
    K = np.array([lo_list, hi_list]).T
    if not (lo_list[0] * (1 - 1e-9) - 1e-300 <= x_start <= hi_list[0] * (1 + 1e-9) + 1e-300):
        _raise_infeasible(2, 0, s, K)

    # forward pass: y ≤ (l − c − a x)/b for each slab with b > 0, x ∈ K_i
    with np.errstate(divide="ignore", invalid="ignore"):
        fm = np.where(b > 0, -a / b, 0.0)
        fq = np.where(b > 0, (l_ - c) / b, np.inf)
    FM, FQ = _prune(fm, fq, K[:-1, 0], K[:-1, 1], True)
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
    return np.array(xs), K, Xhi


def _usage(
    rows: _Rows,
    xs: FloatArray,
    u: FloatArray,
    qs_abs: FloatArray,
    v: FloatArray,
    vjoints: np.ndarray,
    scheme: str,
) -> tuple[FloatArray, list[str]]:
    """|value| / limit of every limit on each interval (both ends), shape (N, n_limits)."""
    x0, x1 = xs[:-1, None], xs[1:, None]
    cols = []
    e0 = np.abs(rows.alpha[:-1] * u[:, None] + rows.beta[:-1] * x0 + rows.gamma[:-1])
    r = e0 / rows.lam
    if scheme == "interpolation":
        e1 = np.abs(rows.alpha_end * u[:, None] + rows.beta_end * x1 + rows.gamma_end)
        r = np.maximum(r, e1 / rows.lam)
    cols.append(r)
    labels = list(rows.labels)
    if vjoints.size:
        sd = np.sqrt(xs)[:, None]
        vr = qs_abs[:, vjoints] * sd / v[vjoints]
        cols.append(np.maximum(vr[:-1], vr[1:]))
        labels += [f"velocity joint {j + 1}" for j in vjoints]
    return np.concatenate(cols, axis=1), labels


def grid_bytes(intervals: float, dof: int, columns: int) -> float:
    """Bytes of :func:`time_optimal` on ``intervals`` grid intervals with ``columns`` limit
    columns per stage (acceleration and torque limits, twice for the interpolation scheme):
    the larger of the passes (slab pairs, 8 (6 K² + 12 K)) and the dense check (24 times per
    interval, 8 (8 dof + 4) each), plus the path data (8 × 30 dof); measured ≈ 10 KB per
    interval for 6 joints."""
    passes = 6 * columns**2 + 12 * columns
    dense = 24 * (8 * dof + 4)
    return 8.0 * float(intervals) * (max(passes, dense) + 30 * dof)


def _check_grid(
    path: Trajectory, grid: Any, limits: Limits, robot: Robot | None, scheme: str
) -> None:
    """Refuse a grid over the limits in force before it is made."""
    if grid is None or (isinstance(grid, (int, np.integer)) and not isinstance(grid, bool)):
        count = DEFAULT_GRID if grid is None else integer(grid, "grid (intervals)", minimum=2)
        intervals = float(count) + path.breakpoints().size
    else:
        intervals = float(np.size(grid))
    columns = int(np.sum(np.isfinite(limits.acceleration)))
    if robot is not None:
        columns += int(np.sum(np.isfinite(limits.effort)))
    columns *= 2 if scheme == "interpolation" else 1
    require_count(intervals, "grid intervals of a time-optimal timing")
    require_memory(
        grid_bytes(intervals, path.dof, columns),
        f"a time-optimal timing on {format_count(intervals)} grid intervals",
    )


def time_optimal(
    path: Trajectory,
    limits: Limits,
    *,
    robot: Robot | None = None,
    grid: int | ArrayLike | None = None,
    payload: Any = None,
    scheme: str = "interpolation",
    start_speed: float = 0.0,
    end_speed: float = 0.0,
    backend: str = "auto",
    dense: bool = True,
) -> TimeOptimalResult:
    """The fastest timing ``s(t)`` of a path under velocity, acceleration and torque limits.

    Args:
        path: The geometric path ``q(s)`` as a trajectory in its parameter ``s`` (for
            instance :func:`chord_length_path` of waypoints, or any generator's output read as
            a function of ``s``); ``s`` runs over ``[0, path.duration]``.
        limits: Joint limits; velocity and acceleration limits are used, and torque limits
            (``limits.effort``) when ``robot`` is given. Position and jerk limits are not part
            of a timing problem (the path is fixed; jerk is impulsive, see the module notes).
        robot: The robot, for torque limits (inverse dynamics by Pinocchio).
        grid: Number of grid intervals (default :data:`DEFAULT_GRID`), or the grid's ``s``
            values (from 0 to ``path.duration``).
        payload: Payload for the torques (:class:`manip.dynamics.Payload`, or a
            :class:`pinocchio.Inertia` in the tool frame).
        scheme: ``"interpolation"`` (limits at both ends of each interval) or
            ``"collocation"`` (at the start of each interval only).
        start_speed: Path speed ``ṡ`` at the start (0: at rest).
        end_speed: Path speed ``ṡ`` at the end (0: at rest).
        backend: ``"auto"`` (the compiled passes when a C compiler builds them, else numpy),
            ``"compiled"`` (raise without them) or ``"numpy"``.
        dense: Make the velocity and acceleration limits hold between the grid points too.
            The grid solution meets them at the grid points only; between them ``q̈ = q'' ṡ² +
            q' s̈`` can exceed a limit by a little (up to 2 % measured on a quintic-shaped
            path at 400 intervals, ≤ 3e-4 on chord-length splines at 500). With ``dense`` the
            timing is checked at 8 points in every grid interval (the largest refined by a
            local search) and, if needed, slowed down uniformly by the smallest factor that
            brings every velocity and acceleration within its limit
            (:attr:`TimeOptimalResult.slowdown`; 1.0005–1.003 at 500 intervals, 1.04 at
            100 in ``benchmarks/bench_trajectory.py``). ``False`` keeps the grid solution
            (what TOPP-RA returns for the same grid).

    Returns:
        The :class:`TimeOptimalResult`.

    Raises:
        InvalidInput: bad arguments, or no finite limit on a moving joint.
        TimingInfeasible: no timing meets the limits (the message says where).
        ResourceLimitExceeded: more grid points than the sample limit, or their arrays
            (:func:`grid_bytes`) over the memory limit; checked before the grid is made.
    """
    started = time.perf_counter()
    if not isinstance(path, Trajectory):
        raise InvalidInput(
            f"path must be a Trajectory (q as a function of s), got {type(path).__name__}"
        )
    if not isinstance(limits, Limits):
        raise InvalidInput(f"limits must be a Limits, got {type(limits).__name__}")
    if limits.dof != path.dof:
        raise InvalidInput(f"limits are for {limits.dof} joints, the path has {path.dof}")
    choice(scheme, "scheme", SCHEMES)
    choice(backend, "backend", BACKENDS)
    dense = flag(dense, "dense")
    start_speed = number(start_speed, "start_speed", minimum=0.0)
    end_speed = number(end_speed, "end_speed", minimum=0.0)
    if robot is not None and robot.nv != path.dof:
        raise InvalidInput(f"{robot.name} has {robot.nv} joints, the path has {path.dof}")
    _check_grid(path, grid, limits, robot, scheme)
    s, corners = _grid(path, grid)
    n_points = s.size
    qs = path.evaluate(s, 1)
    qss = path.evaluate(s, 2)
    left_idx, qs_left, qss_left = _left_limits(path, s)

    v = limits.velocity
    vjoints = np.flatnonzero(np.isfinite(v))
    qs_abs = np.abs(qs)
    with np.errstate(divide="ignore"):
        xv_joint = (v[vjoints] / qs_abs[:, vjoints]) ** 2
        if left_idx.size:
            xl = (v[vjoints] / np.abs(qs_left[:, vjoints])) ** 2
            xv_joint[left_idx] = np.minimum(xv_joint[left_idx], xl)
    xv = xv_joint.min(axis=1) if vjoints.size else np.full(n_points, np.inf)
    if corners.size:
        xv[np.searchsorted(s, corners)] = 0.0

    alpha, beta, gamma, lam, labels = [], [], [], [], []
    alpha_e, beta_e, gamma_e = [], [], []

    def end_values(full: FloatArray, left: FloatArray) -> FloatArray:
        out = full[1:].copy()
        if left_idx.size:
            out[left_idx - 1] = left
        return out

    ajoints = np.flatnonzero(np.isfinite(limits.acceleration))
    if ajoints.size:
        alpha.append(qs[:, ajoints])
        beta.append(qss[:, ajoints])
        gamma.append(np.zeros((n_points, ajoints.size)))
        lam.append(limits.acceleration[ajoints])
        labels += [f"acceleration joint {j + 1}" for j in ajoints]
        alpha_e.append(end_values(qs, qs_left)[:, ajoints])
        beta_e.append(end_values(qss, qss_left)[:, ajoints])
        gamma_e.append(np.zeros((n_points - 1, ajoints.size)))
    tjoints = np.flatnonzero(np.isfinite(limits.effort))
    use_torque = robot is not None and tjoints.size > 0
    if use_torque:
        q = path.evaluate(s, 0)
        A, B, C = path_dynamics(robot, q, qs, qss, payload=payload)
        alpha.append(A[:, tjoints])
        beta.append(B[:, tjoints])
        gamma.append(C[:, tjoints])
        lam.append(limits.effort[tjoints])
        labels += [f"torque joint {j + 1}" for j in tjoints]
        if left_idx.size:
            Al, Bl, Cl = path_dynamics(robot, q[left_idx], qs_left, qss_left, payload=payload)
        else:
            Al = Bl = Cl = np.empty((0, path.dof))
        alpha_e.append(end_values(A, Al)[:, tjoints])
        beta_e.append(end_values(B, Bl)[:, tjoints])
        gamma_e.append(end_values(C, Cl)[:, tjoints])
    if not alpha:
        if not vjoints.size:
            raise InvalidInput("no finite velocity, acceleration or torque limit: nothing to time")
        empty = np.zeros((n_points, 0))
        alpha, beta, gamma = [empty], [empty], [empty]
        alpha_e, beta_e, gamma_e = [empty[1:]], [empty[1:]], [empty[1:]]
        lam = [np.zeros(0)]
    rows = _Rows(
        alpha=np.concatenate(alpha, axis=1),
        beta=np.concatenate(beta, axis=1),
        gamma=np.concatenate(gamma, axis=1),
        lam=np.concatenate(lam),
        labels=labels,
        alpha_end=np.concatenate(alpha_e, axis=1),
        beta_end=np.concatenate(beta_e, axis=1),
        gamma_end=np.concatenate(gamma_e, axis=1),
    )
    # a limit row that does not involve u or x (a joint at rest, no torque term) is either
    # always met or never
    xs, K, Xhi, used = _reachability(
        rows, s, xv, scheme, start_speed * start_speed, end_speed * end_speed, backend
    )

    sd = np.sqrt(xs)
    delta = np.diff(s)
    speed_sum = sd[:-1] + sd[1:]
    if np.any(speed_sum <= 0):
        i = int(np.flatnonzero(speed_sum <= 0)[0])
        raise TimingInfeasible(
            f"the path cannot move on [{s[i]:.6g}, {s[i + 1]:.6g}] (zero speed at both ends of "
            "a grid interval: refine the grid)",
            float(s[i]),
        )
    dt = 2.0 * delta / speed_sum
    u = (xs[1:] - xs[:-1]) / (2.0 * delta)
    t = np.concatenate([[0.0], np.cumsum(dt)])
    coefficients = np.stack([u / 2.0, sd[:-1], s[:-1]])[:, :, None]
    timing = PiecewisePolynomial(t, coefficients, method="topp")
    trajectory = TimeParameterized(path, timing, method="time-optimal")

    usage_all, usage_labels = _usage(rows, xs, u, qs_abs, v, vjoints, scheme)
    if usage_all.shape[1]:
        best = np.argmax(usage_all, axis=1)
        usage = usage_all[np.arange(best.size), best]
        active = tuple(
            usage_labels[k] if r >= 0.999 else "none" for k, r in zip(best.tolist(), usage)
        )
    else:
        usage = np.zeros(delta.size)
        active = ("none",) * delta.size
    with np.errstate(invalid="ignore"):
        max_sd = np.sqrt(np.concatenate([Xhi, [xv[-1]]]))
    slowdown = 1.0
    if dense:
        factor = _dense_factor(trajectory, limits, samples=max(2001, 16 * delta.size))
        if factor > 1.0 + 1e-12:
            slowdown = factor * (1.0 + 1e-12)
            timing = timing.time_scaled(slowdown)
            trajectory = TimeParameterized(path, timing, method="time-optimal")
            t = t * slowdown
            sd = sd / slowdown
            u = u / slowdown**2
    return TimeOptimalResult(
        trajectory=trajectory,
        duration=float(t[-1]),
        s=s,
        sd=sd,
        sdd=u,
        t=t,
        controllable=K,
        max_sd=max_sd,
        active=active,
        usage=usage,
        compute_time=time.perf_counter() - started,
        scheme=scheme,
        torque=use_torque,
        backend=used,
        slowdown=slowdown,
    )


def _dense_factor(trajectory: Trajectory, limits: Limits, *, samples: int) -> float:
    """Smallest uniform slow-down (≥ 1) that keeps velocities and accelerations in limits.

    Slowing down by k divides q̇ by k and q̈ by k², so the factor needed at a time is
    ``max(|q̇|/v̄, √(|q̈|/ā))`` over the joints. It is evaluated at ≥ 8 evenly spaced times
    inside every grid interval (short intervals, where the path moves fast, get as many as long
    ones) and at ``samples`` evenly spaced times; around the 32 largest a golden-section search
    (14 steps, to 1e-3 of the sample spacing) finds the local maximum.
    """
    v_ok, a_ok = np.isfinite(limits.velocity), np.isfinite(limits.acceleration)
    if not (np.any(v_ok) or np.any(a_ok)):
        return 1.0
    v_lim, a_lim = limits.velocity[v_ok], limits.acceleration[a_ok]

    def need(x: FloatArray) -> FloatArray:
        if isinstance(trajectory, TimeParameterized):  # share the timing and path evaluations
            timing, path = trajectory.timing, trajectory.path
            s = np.clip(timing.evaluate(x, 0)[:, 0], 0.0, path.duration)
            sd, sdd = timing.evaluate(x, 1), timing.evaluate(x, 2)
            q1 = path.evaluate(s, 1)
            qd = q1 * sd
            qdd = path.evaluate(s, 2) * sd**2 + q1 * sdd
        else:
            qd, qdd = trajectory.evaluate(x, 1), trajectory.evaluate(x, 2)
        out = np.zeros(x.size)
        if v_lim.size:
            out = np.maximum(out, np.max(np.abs(qd[:, v_ok]) / v_lim, axis=1))
        if a_lim.size:
            out = np.maximum(out, np.sqrt(np.max(np.abs(qdd[:, a_ok]) / a_lim, axis=1)))
        return out

    grid = trajectory.breakpoints()
    per = max(8, int(math.ceil(samples / max(1, grid.size - 1))))
    fractions = np.arange(per) / per
    t = np.concatenate([(grid[:-1, None] + np.diff(grid)[:, None] * fractions).ravel(), grid[-1:]])
    t = np.union1d(t, trajectory.times(n=samples))
    r = need(t)
    worst = float(np.max(r))
    top = np.argsort(r)[-32:]
    lo, hi = t[np.maximum(top - 1, 0)], t[np.minimum(top + 1, t.size - 1)]
    g = (math.sqrt(5.0) - 1.0) / 2.0
    x1, x2 = hi - g * (hi - lo), lo + g * (hi - lo)
    f = need(np.concatenate([x1, x2]))
    f1, f2 = f[: x1.size], f[x1.size :]
    for _ in range(14):
        left = f1 > f2  # the maximum lies in [lo, x2]
        hi = np.where(left, x2, hi)
        lo = np.where(left, lo, x1)
        x_new = np.where(left, hi - g * (hi - lo), lo + g * (hi - lo))
        f_new = need(x_new)
        x1, x2 = np.where(left, x_new, x2), np.where(left, x1, x_new)
        f1, f2 = np.where(left, f_new, f2), np.where(left, f1, f_new)
        worst = max(worst, float(np.max(f_new)))
    return max(1.0, worst)


# ---------------------------------------------------------------------- through waypoints
def chord_length_path(
    waypoints: ArrayLike, *, bc_type: str | tuple = "not-a-knot"
) -> PiecewisePolynomial:
    """A cubic spline through joint-space waypoints, parameterised by cumulative chord length.

    ``s_k = Σ_{m<k} ‖w_{m+1} − w_m‖`` (Euclidean, in joint units), so ``s`` runs from 0 to the
    polygon's length and ``‖q'‖ ≈ 1``. Consecutive equal waypoints are dropped.

    Args:
        waypoints: Shape (M, dof), M ≥ 2 [rad] / [m].
        bc_type: End conditions of :class:`scipy.interpolate.CubicSpline` (TOPP-RA's
            ``SplineInterpolator`` uses the same default, ``"not-a-knot"``; two waypoints make
            a straight line).

    Returns:
        The path as a :class:`PiecewisePolynomial` in ``s`` (its ``duration`` is ``s_end``).
    """
    W = _waypoints(waypoints)
    step = np.linalg.norm(np.diff(W, axis=0), axis=1)
    keep = np.concatenate([[True], step > 1e-12 * max(1.0, float(step.max(initial=0.0)))])
    W = W[keep]
    if W.shape[0] < 2:
        raise InvalidInput("the waypoints do not move: at least two distinct waypoints needed")
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(W, axis=0), axis=1))])
    if W.shape[0] == 2:
        c = np.stack([(W[1] - W[0]) / s[1], W[0]])[:, None, :]
        return PiecewisePolynomial(s, c, method="chord-length line")
    try:
        spline = CubicSpline(s, W, bc_type=bc_type)
    except (TypeError, ValueError) as exc:
        raise InvalidInput(
            f"bc_type {quote(bc_type)} is not an end condition of scipy's CubicSpline "
            f"({first_line(str(exc))})"
        ) from None
    return PiecewisePolynomial.from_ppoly(spline, method="chord-length spline")


def _waypoints(waypoints: ArrayLike) -> FloatArray:
    try:
        W = real_array(waypoints, "waypoints", finite=False)
    except InvalidInput:
        raise InvalidInput("waypoints must be an (M, dof) array of real numbers") from None
    if W.ndim != 2 or W.shape[0] < 2 or W.shape[1] < 1:
        raise InvalidInput(f"waypoints must have shape (M ≥ 2, dof), got {W.shape}")
    if not np.all(np.isfinite(W)):
        raise InvalidInput("waypoints contain NaN or inf")
    return W


def time_optimal_through(
    waypoints: ArrayLike,
    limits: Limits,
    *,
    robot: Robot | None = None,
    grid: int | ArrayLike | None = None,
    payload: Any = None,
    scheme: str = "interpolation",
    bc_type: str | tuple = "not-a-knot",
) -> TimeOptimalResult:
    """Fit :func:`chord_length_path` through the waypoints, then :func:`time_optimal` it.

    Args:
        waypoints: Joint values to pass through, shape (M, dof).
        limits, robot, grid, payload, scheme: As for :func:`time_optimal`.
        bc_type: End conditions of the path spline.
    """
    path = chord_length_path(waypoints, bc_type=bc_type)
    return time_optimal(path, limits, robot=robot, grid=grid, payload=payload, scheme=scheme)
