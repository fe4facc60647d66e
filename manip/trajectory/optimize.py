"""Optimal joint-space B-splines through waypoints (CasADi + IPOPT).

:func:`optimize_spline` finds a clamped B-spline ``q(t)`` that starts and ends at rest, passes
through given waypoints exactly and minimises its duration (``"time"``), its squared jerk
(``"jerk"``) or its squared joint torques (``"effort"``), subject to joint position, velocity,
acceleration and jerk limits and, with a robot, torque limits.

Formulation. Time is scaled, ``t = T u`` with ``u ∈ [0, 1]``; the spline ``C(u)`` of degree
``p`` (3–5) has breakpoints ``β_0 = 0 < … < β_S = 1``: every waypoint sits on a breakpoint and
each waypoint interval is cut into ``segments`` equal pieces (``S = segments · (M − 1)`` for M
waypoints, ``n = S + p`` control points per joint). The decision variables are the control
points (those not fixed by the end conditions) and the duration ``T``:

* waypoints: ``C(u_k) = w_k`` is linear in the control points (equality constraints); the
  first and last waypoints and the rest conditions (``q̇ = q̈ = 0`` at both ends) fix the first
  three and the last three control points, which are therefore not variables;
* limits: the derivative of a B-spline is a B-spline of degree ``p − 1`` whose control points
  are ``p (c_{i+1} − c_i) / (τ_{i+p+1} − τ_{i+1})``; ``q̇ = C'(u) / T``, ``q̈ = C''(u) / T²``,
  ``q⃛ = C'''(u) / T³``. By the convex-hull property, bounding the control points of the
  position, velocity, acceleration and jerk splines bounds the whole curve: these are
  *sufficient* conditions (exact at the ends, a little conservative inside), so a solution
  meets its kinematic limits everywhere, not just at samples;
* torques: ``τ = rnea(q, q̇, q̈)`` through the CasADi mirror (:meth:`SymbolicModel.rnea`) at
  ``collocation`` Gauss points per piece; torques are necessary conditions there only, so
  after the solve the torques are checked at dense samples and, if a limit is exceeded, the
  torque bounds are tightened by the excess and the problem is solved again (warm), up to
  :data:`TORQUE_RETRIES` times;
* objectives: ``"time"`` minimises ``T``; ``"jerk"`` minimises ``∫ ‖q⃛‖² dt =
  ∫₀¹ ‖C'''(u)‖² du / T⁵`` (Gauss–Legendre, exact for the piecewise polynomial) with ``T`` fixed
  (``duration``) or plus ``time_weight · T``; ``"effort"`` minimises ``∫ ‖τ‖² dt`` at the
  collocation points, likewise.

Waypoint times. The waypoints' parameters ``u_k`` are fixed (``times="chord"``: cumulative
chord length, the default; ``"uniform"``; or given times): the problem is then linear in the
control points for a given ``T`` and the feasible set grows with ``T``, so IPOPT converges
reliably from the feasible start. ``times="free"`` makes the interior ``u_k`` variables too
(every B-spline quantity is a rational function of the knots, built symbolically), which
shortens ``"time"`` solutions but makes the problem nonconvex: it is warm-started from the
chord-length solution and reported as found.

Start. A feasible initial guess: the control points that minimise the sum of squared
acceleration control points subject to the waypoints and rest conditions (one KKT solve),
slowed down until every kinematic limit holds (``T`` from the hull bounds) and, with torques,
until the torques at the collocation points hold (gravity does not slow down: an arm too weak
to hold a waypoint is reported as infeasible). IPOPT starts from it.

Speed. The NLP is built once per structure (degrees of freedom, waypoint count, degree,
segments, objective, which limits are finite, waypoint-time mode, robot and payload for torques)
with the waypoints, breakpoints, limits and scales as parameters or bounds, and cached (in the
robot's cache for torque problems, in this module otherwise): a repeated call only solves.
Measured (2-core Xeon VM, one core, CasADi 3.8, IPOPT 3.14 with MUMPS; ``benchmarks/
bench_trajectory.py``): the 7-joint Panda through 10 random waypoints, ``objective="time"``
with velocity, acceleration and jerk limits, the defaults (degree 5, 4 pieces per interval:
246 variables, 833 constraints), 20 waypoint sets: cold (building the NLP + solving) median
89 ms, worst 183 ms; warm (cached NLP, new waypoints) median 35 ms, worst 93 ms; ≈ 24 IPOPT
iterations, of which IPOPT's own linear algebra takes ≈ 90 % (the function evaluations ≈ 2
ms). ``times="free"`` (chord solve, then the free one): 241 / 111 ms, 17 % shorter motions.
With torques the RNEA at every collocation point makes the NLP much larger: the Panda with
its URDF effort limits, same waypoints, builds in ≈ 4 s and solves in 1–2 s (L-BFGS Hessian,
:data:`IPOPT_DYNAMICS_OPTIONS`).

Success is reported only when IPOPT converged *and* the trajectory passes
:meth:`Trajectory.check_limits` at dense samples (2001 plus the breakpoints, relative slack
1e-9); the waypoints are passed to 1e-9 (the control points are projected onto the waypoint
constraints after the solve).
"""

from __future__ import annotations

import dataclasses
import math
import threading
import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import BSpline

from manip.errors import InvalidInput
from manip.safety import quote, require_count, require_memory
from manip.spatial import FloatArray
from manip.trajectory.base import LimitCheck, Limits, PiecewisePolynomial, positive_duration
from manip.validate import choice, integer, number, real_array

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = [
    "OBJECTIVES",
    "WAYPOINT_TIMES",
    "TORQUE_RETRIES",
    "SplineOptimization",
    "optimize_spline",
    "clear_cache",
]

#: Valid ``objective`` values.
OBJECTIVES = ("time", "jerk", "effort")

#: Valid string ``times`` values (or give the waypoint times as numbers).
WAYPOINT_TIMES = ("chord", "uniform", "free")

#: How many times a torque-limited solve is repeated with tightened torque bounds.
TORQUE_RETRIES = 3

#: Relative margin kept from each kinematic limit inside the NLP (so that IPOPT's constraint
#: tolerance cannot push a hull bound past the limit).
_MARGIN = 1e-7

#: Default IPOPT options (``solver_options`` adds or overrides).
IPOPT_OPTIONS: dict[str, Any] = {
    "print_level": 0,
    "sb": "yes",
    "tol": 1e-8,
    "constr_viol_tol": 1e-9,
    "max_iter": 500,
    "mu_strategy": "adaptive",
}

#: Added for problems with torques (torque limits or the effort objective): exact second
#: derivatives of RNEA at every collocation point make the NLP slow to build (Panda, 10
#: waypoints: 14 s) and each iteration costly; IPOPT's L-BFGS approximation builds in a quarter
#: of the time and solves 2–3× faster there.
IPOPT_DYNAMICS_OPTIONS: dict[str, Any] = {"hessian_approximation": "limited-memory"}

#: Statuses that count as converged.
_CONVERGED = ("Solve_Succeeded", "Solved_To_Acceptable_Level")


@dataclass(frozen=True)
class SplineOptimization:
    """The result of :func:`optimize_spline`.

    Attributes:
        trajectory: The spline as a :class:`PiecewisePolynomial` in time (one polynomial per
            breakpoint interval, degree ``degree``).
        success: IPOPT converged and every limit holds at dense samples.
        reason: Why not, in one sentence (``""`` on success).
        duration: Duration [s].
        waypoint_times: When the waypoints are passed [s].
        objective: ``"time"``, ``"jerk"`` or ``"effort"``.
        objective_value: The objective at the solution (``T`` [s], ``∫‖q⃛‖² dt``
            [rad²/s⁵] or ``∫‖τ‖² dt`` [N²·m²·s], plus ``time_weight · T`` if used).
        status: IPOPT's return status.
        iterations: IPOPT iterations (all solves of this call).
        compute_time: Wall-clock time of the whole call [s].
        build_time: Of which building the NLP [s] (0 when it came from the cache).
        solve_time: Of which IPOPT [s].
        cold: Whether the NLP was built by this call (not from the cache). These four
            describe the run, not the result: :meth:`timings`, in :meth:`to_dict` only when
            asked for.
        initial_duration: Duration of the feasible initial guess [s].
        limit_check: The dense-sample check of the result.
        waypoint_error: Largest distance between the trajectory and a waypoint [rad] / [m].
        degree: Spline degree.
        control_points: Control points, shape (n, dof).
        knots: Knot vector in time [s], shape (n + degree + 1,).
        details: Settings and sizes (degree, segments, waypoint-time mode, collocation, the
            torque bounds of the last solve, NLP variables and constraints, notes).
    """

    trajectory: PiecewisePolynomial
    success: bool
    reason: str
    duration: float
    waypoint_times: FloatArray
    objective: str
    objective_value: float
    status: str
    iterations: int
    compute_time: float
    build_time: float
    solve_time: float
    cold: bool
    initial_duration: float
    limit_check: LimitCheck
    waypoint_error: float
    degree: int
    control_points: FloatArray
    knots: FloatArray
    details: dict[str, Any] = field(default_factory=dict)

    def timings(self) -> dict[str, Any]:
        """How the run went, which differs between identical calls: wall-clock seconds
        (``compute_time``, ``build_time``, ``solve_time``) and ``cold`` (the NLP was built,
        not taken from the cache)."""
        return {
            "compute_time": float(self.compute_time),
            "build_time": float(self.build_time),
            "solve_time": float(self.solve_time),
            "cold": bool(self.cold),
        }

    def to_dict(self, timings: bool = False) -> dict[str, Any]:
        """Plain values, ready for JSON (the trajectory as its knots and control points).

        Args:
            timings: Add ``"timings"`` (:meth:`timings`). Off, the same inputs give the same
                dict.
        """
        out = {
            "success": self.success,
            "reason": self.reason,
            "duration": self.duration,
            "waypoint_times": self.waypoint_times.tolist(),
            "objective": self.objective,
            "objective_value": self.objective_value,
            "status": self.status,
            "iterations": self.iterations,
            "initial_duration": self.initial_duration,
            "limit_check": self.limit_check.to_dict(),
            "waypoint_error": self.waypoint_error,
            "degree": self.degree,
            "control_points": self.control_points.tolist(),
            "knots": self.knots.tolist(),
        }
        if timings:
            out["timings"] = self.timings()
        return out


# ---------------------------------------------------------------------- B-spline algebra
# The helpers below run on numpy arrays (numbers) and on CasADi SX columns (symbolic knots)
# alike: vectors over evaluation points, so an expression costs a few calls whatever its size.
def _take(v: Any, idx: np.ndarray) -> Any:
    return v[idx.tolist()] if isinstance(v, ca.SX) else v[idx]


def _times_rows(scale: Any, M: Any) -> Any:
    """Each row of the matrix M times the matching entry of the column ``scale``."""
    if isinstance(M, ca.SX) or isinstance(scale, ca.SX):
        return ca.repmat(scale, 1, M.shape[1]) * M
    return np.asarray(scale)[:, None] * M


def _basis(tk: Any, p: int, spans: np.ndarray, u: Any, at_knot: bool = False) -> list[Any]:
    """Nonzero basis functions ``N_{span−p..span, p}(u)`` at points ``u`` with
    ``tk[span] ≤ u < tk[span + 1]`` (Piegl & Tiller A2.2, vectorised over the points): a list
    of p + 1 vectors. The denominators are differences of knots around a nonempty span (never
    zero). ``at_knot``: ``u = tk[span]`` exactly (its first left difference is exactly 0)."""
    N: list[Any] = [u * 0.0 + 1.0] + [0.0] * p
    left: list[Any] = [0.0] * (p + 1)
    right: list[Any] = [0.0] * (p + 1)
    for j in range(1, p + 1):
        left[j] = 0.0 if (at_knot and j == 1) else u - _take(tk, spans + 1 - j)
        right[j] = _take(tk, spans + j) - u
        saved: Any = 0.0
        for r in range(j):
            temp = N[r] / (right[r + 1] + left[j - r])
            N[r] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        N[j] = saved
    return N


def _derivative_scales(tk: Any, p: int, n: int, level: int) -> Any:
    """Scales ``(p − d) / (τ_{i+p+1} − τ_{i+d+1})`` from the level-d control points to the
    level-(d+1) ones (``d = level``), i = 0 … n − d − 2."""
    i = np.arange(n - level - 1)
    return (p - level) / (_take(tk, i + p + 1) - _take(tk, i + level + 1))


def _derivatives(tk: Any, C: Any, p: int, levels: int) -> list[Any]:
    """Control points of the spline and of its first ``levels`` derivatives (in u)."""
    out = [C]
    n = C.shape[0]
    for d in range(levels):
        P = out[-1]
        out.append(_times_rows(_derivative_scales(tk, p, n, d), P[1:, :] - P[:-1, :]))
    return out


def _values(tk: Any, P: Any, p: int, level: int, beta: Any, S: int, xi: float) -> Any:
    """Level-``level`` derivative (control points ``P``) at ``β_m + ξ (β_{m+1} − β_m)`` of every
    piece m, shape (S, dof)."""
    deg = p - level
    spans = p + np.arange(S)  # in tk; the level-d knots are tk[d:-d]
    b0 = beta[0:S]
    u = b0 + (beta[1 : S + 1] - b0) * xi
    N = _basis(tk, deg, spans, u) if level == 0 else _basis_shifted(tk, deg, level, spans, u)
    total: Any = 0.0
    for r in range(deg + 1):
        total = total + _times_rows(N[r], P[r : r + S, :])
    return total


def _basis_shifted(tk: Any, deg: int, level: int, spans: np.ndarray, u: Any) -> list[Any]:
    """Basis of degree ``deg`` on the knots ``tk[level:-level]`` at spans given in ``tk``."""
    return _basis(_take(tk, np.arange(level, _len(tk) - level)), deg, spans - level, u)


def _len(v: Any) -> int:
    return int(v.shape[0])


def _breakpoints(fractions: Any, segments: int) -> Any:
    """Breakpoints: each waypoint interval [u_k, u_{k+1}] cut into ``segments`` equal pieces."""
    a, b = fractions[:-1], fractions[1:]
    if isinstance(fractions, ca.SX):
        pieces = ca.horzcat(*[a + (b - a) * (r / segments) for r in range(segments)])
        return ca.vertcat(ca.vec(pieces.T), fractions[-1])
    pieces = np.stack([a + (b - a) * (r / segments) for r in range(segments)], axis=1)
    return np.concatenate([pieces.reshape(-1), fractions[-1:]])


def _knot_vector(beta: Any, p: int) -> Any:
    if isinstance(beta, ca.SX):
        return ca.vertcat(ca.repmat(beta[0], p, 1), beta, ca.repmat(beta[-1], p, 1))
    return np.concatenate([np.repeat(beta[:1], p), beta, np.repeat(beta[-1:], p)])


def _waypoint_rows(tk: Any, p: int, M: int, segments: int, n: int) -> Any:
    """The (M − 2) × n matrix of the spline's values at the interior waypoints."""
    spans = p + segments * np.arange(1, M - 1)
    N = _basis(tk, p, spans, _take(tk, spans), at_knot=True)
    symbolic = isinstance(tk, ca.SX)
    B = ca.SX(M - 2, n) if symbolic else np.zeros((M - 2, n))
    for k in range(M - 2):
        for r in range(p + 1):
            B[k, spans[k] - p + r] = N[r][k]
    return B


def _difference_matrices(tk: FloatArray, p: int, n: int) -> list[FloatArray]:
    """Numeric operators from control points to those of the 1st, 2nd, 3rd derivative."""
    out = []
    D = np.eye(n)
    for d in range(3):
        m = n - d
        step = np.zeros((m - 1, m))
        idx = np.arange(m - 1)
        step[idx, idx] = -1.0
        step[idx, idx + 1] = 1.0
        D = _derivative_scales(tk, p, n, d)[:, None] * step @ D
        out.append(D)
    return out


def _gauss(n: int) -> tuple[FloatArray, FloatArray]:
    """Gauss–Legendre nodes and weights on [0, 1]."""
    x, w = np.polynomial.legendre.leggauss(n)
    return (x + 1.0) / 2.0, w / 2.0


# ---------------------------------------------------------------------- the NLP structure
@dataclass
class _Structure:
    """A built NLP and what is needed to fill in its parameters and read its solution."""

    solver: Any
    n: int
    n_free: int
    dof: int
    M: int
    p: int
    segments: int
    free_times: bool
    g_slices: dict[str, slice]
    g_rows: dict[str, int]
    n_x: int
    n_g: int
    torque_points: int
    torque_fn: ca.Function | None
    objective_fn: ca.Function
    build_time: float
    lock: threading.Lock = field(default_factory=threading.Lock)


_CACHE: dict[tuple, _Structure] = {}
_CACHE_LOCK = threading.Lock()
_CACHE_SIZE = 32
#: NLPs estimated (:func:`nlp_bytes`) above this are solved but not kept in a cache.
CACHE_BYTES = 256 * 2**20
_KEY = "manip.trajectory.optimize"

#: Bytes of the NLP per control-point coordinate (n × dof: CasADi's expressions, IPOPT's
#: Jacobian and Hessian; measured 24–30 KB for the Panda at 365–1805 control points), per
#: torque collocation point and joint (RNEA expressions; ≈ 30 KB per point for the PUMA 560)
#: and per entry of the dense n × n operators (7 of them, 8 bytes each).
NLP_BYTES = 32 * 1024
TORQUE_POINT_BYTES = 6 * 1024
DENSE_BYTES = 7 * 8


def nlp_bytes(n: int, dof: int, torque_points: int) -> float:
    """Bytes an :func:`optimize_spline` NLP with ``n`` control points per joint and
    ``torque_points`` collocation points takes (see :data:`NLP_BYTES`)."""
    n, dof = float(n), float(dof)
    return NLP_BYTES * n * dof + TORQUE_POINT_BYTES * dof * torque_points + DENSE_BYTES * n * n


def _check_nlp(n: int, dof: int, M: int, torque_points: int, ipopt: dict[str, Any]) -> float:
    """Refuse an NLP over the memory limit, or whose constraint evaluations (rows × IPOPT's
    ``max_iter``) exceed the sample limit; returns its bytes."""
    need = nlp_bytes(n, dof, torque_points)
    what = (
        f"a spline NLP of {n:,} control points × {dof} joints"
        + (f" with {torque_points:,} torque points" if torque_points else "")
    )
    rows = dof * (M - 2 + 3 * n + torque_points)
    iterations = ipopt.get("max_iter", IPOPT_OPTIONS["max_iter"])
    iterations = iterations if isinstance(iterations, (int, float)) else 1
    require_count(float(rows) * iterations, f"constraint evaluations ({what})")
    require_memory(need, what)
    return need


def _nonzero_rows(name: str, n: int) -> np.ndarray:
    """Rows of the derivative control points that can be nonzero: the rest conditions
    (``c_0 = c_1 = c_2``, ``c_{n−3} = c_{n−2} = c_{n−1}``) make velocity rows 0, 1, n − 3,
    n − 2 and acceleration rows 0, n − 3 identically zero (no jerk row)."""
    if name == "velocity":
        return np.arange(2, n - 3)
    if name == "acceleration":
        return np.arange(1, n - 3)
    return np.arange(0, n - 3)


def clear_cache() -> None:
    """Forget the cached NLPs of kinematic problems (torque problems live in ``robot.cache``)."""
    with _CACHE_LOCK:
        _CACHE.clear()


def _torque_map(robot: Robot, model: Any, points: int) -> ca.Function:
    """``(q, v, a)`` (dof × points, joint values) → τ (dof × points) through the mirror."""
    from manip.symbolic import mirror

    sym = mirror(model)
    rnea = sym.rnea_function()
    qv = ca.SX.sym("q", robot.nv)
    v = ca.SX.sym("v", robot.nv)
    a = ca.SX.sym("a", robot.nv)
    if robot.nq == robot.nv:
        config = qv
    else:
        parts = []
        for joint in list(robot.model.joints)[1:]:
            iv = joint.idx_v
            if joint.nq == 2 and joint.nv == 1:
                parts += [ca.cos(qv[iv]), ca.sin(qv[iv])]
            else:
                parts += [qv[iv + k] for k in range(joint.nv)]
        config = ca.vertcat(*parts)
    one = ca.Function("tau", [qv, v, a], [rnea(config, v, a)])
    return one.map(points)


def _build(
    dof: int,
    M: int,
    p: int,
    segments: int,
    objective: str,
    kinds: tuple[bool, bool, bool],
    free_times: bool,
    dynamics: Any,  # (robot, model) or None
    collocation: int,
    torque: bool,
    ipopt: dict[str, Any],
) -> _Structure:
    started = time.perf_counter()
    S = segments * (M - 1)
    n = S + p
    n_free = n - 6
    sig = ca.SX.sym("sigma", M - 2)
    fractions = ca.vertcat(0.0, sig, 1.0)
    beta = _breakpoints(fractions, segments)
    tk = _knot_vector(beta, p)
    X = ca.SX.sym("X", n_free, dof)
    W0 = ca.SX.sym("w0", dof)
    W1 = ca.SX.sym("w1", dof)
    z = ca.SX.sym("z")
    T0 = ca.SX.sym("T0")
    weight = ca.SX.sym("weight")
    fscale = ca.SX.sym("fscale")
    T = T0 * z
    C = ca.vertcat(ca.repmat(W0.T, 3, 1), X, ca.repmat(W1.T, 3, 1))
    P0, P1, P2, P3 = _derivatives(tk, C, p, 3)

    x_parts = [ca.vec(X), z]
    p_parts = [] if free_times else [sig]
    p_parts += [W0, W1, T0, weight, fscale]
    if free_times:
        x_parts.append(sig)
    x = ca.vertcat(*x_parts)
    par = ca.vertcat(*p_parts)
    g_parts: list[ca.SX] = []
    g_slices: dict[str, slice] = {}
    g_rows: dict[str, int] = {}
    offset = 0

    def add(name: str, expr: ca.SX) -> None:
        nonlocal offset
        flat = ca.vec(expr.T)  # row-major: (row, joint)
        g_parts.append(flat)
        g_slices[name] = slice(offset, offset + flat.numel())
        offset += flat.numel()

    if M > 2:
        add("waypoints", ca.mtimes(_waypoint_rows(tk, p, M, segments, n), C))
    for name, P, power, on in (
        ("velocity", P1, 1, kinds[0]),
        ("acceleration", P2, 2, kinds[1]),
        ("jerk", P3, 3, kinds[2]),
    ):
        if on:
            rows = _nonzero_rows(name, n)
            g_rows[name] = int(rows.size)
            add(name, P[rows.tolist(), :] / T**power)
    if free_times:
        add("spacing", fractions[1:] - fractions[:-1])

    torque_points = 0
    torque_fn = None
    effort: Any = 0.0
    if dynamics is not None:
        robot, model = dynamics
        xc, wc = _gauss(collocation)
        h = beta[1:] - beta[:-1]
        qs, vs, accs, ws = [], [], [], []
        for xi, wi in zip(xc, wc):
            qs.append(_values(tk, P0, p, 0, beta, S, float(xi)))
            vs.append(_values(tk, P1, p, 1, beta, S, float(xi)) / T)
            accs.append(_values(tk, P2, p, 2, beta, S, float(xi)) / T**2)
            ws.append(float(wi) * h)
        torque_points = S * collocation
        tau = _torque_map(robot, model, torque_points)(
            ca.vertcat(*qs).T, ca.vertcat(*vs).T, ca.vertcat(*accs).T
        )  # (dof, points)
        weights = ca.vertcat(*ws)
        effort = T * ca.dot(weights, ca.sum1(tau**2).T)
        torque_fn = ca.Function("tau", [x, par], [tau])
        if torque:
            add("torque", tau.T)  # (point, joint) order
    g = ca.vertcat(*g_parts) if g_parts else ca.SX(0, 1)

    if objective == "time":
        f = z
    elif objective == "jerk":
        pj = p - 3
        xg, wg = _gauss(pj + 1)
        h = beta[1:] - beta[:-1]
        integral: Any = 0.0
        for xi, wi in zip(xg, wg):
            J = _values(tk, P3, p, 3, beta, S, float(xi))
            integral = integral + float(wi) * ca.dot(h, ca.sum2(J**2))
        f = (integral / T**5 + weight * T) / fscale
    else:
        f = (effort + weight * T) / fscale
    objective_fn = ca.Function("f", [x, par], [f * fscale])
    options = {"print_time": False, "ipopt": dict(ipopt)}
    solver = ca.nlpsol("spline", "ipopt", {"x": x, "p": par, "f": f, "g": g}, options)
    return _Structure(
        solver=solver,
        n=n,
        n_free=n_free,
        dof=dof,
        M=M,
        p=p,
        segments=segments,
        free_times=free_times,
        g_slices=g_slices,
        g_rows=g_rows,
        n_x=int(x.numel()),
        n_g=int(g.numel()),
        torque_points=torque_points,
        torque_fn=torque_fn,
        objective_fn=objective_fn,
        build_time=time.perf_counter() - started,
    )


def _structure(
    key: tuple, robot: Robot | None, build: Any, nbytes: float
) -> tuple[_Structure, bool]:
    """The cached structure for ``key`` (in ``robot.cache`` when it holds a robot's dynamics),
    or a new one; ``(structure, built now)``. A store keeps at most :data:`_CACHE_SIZE` of
    this module's structures (the oldest goes first), none above :data:`CACHE_BYTES`."""
    store = robot.cache if robot is not None else _CACHE
    lock = _CACHE_LOCK
    with lock:
        found = store.get(key)
        if isinstance(found, _Structure):
            return found, False
    built = build()
    if nbytes > CACHE_BYTES:
        return built, True
    with lock:
        ours = [k for k in store if isinstance(k, tuple) and k[:1] == (_KEY,)]
        if len(ours) >= _CACHE_SIZE:
            store.pop(ours[0])
        store[key] = built
    return built, True


# ---------------------------------------------------------------------- numeric helpers
def _dm(x: Any) -> FloatArray:
    return np.array(ca.DM(x).full(), dtype=float)


def _fractions(W: FloatArray, times: Any) -> tuple[FloatArray, str]:
    """Waypoint parameters in [0, 1] and the mode name."""
    M = W.shape[0]
    if isinstance(times, str):
        if times not in WAYPOINT_TIMES:
            raise InvalidInput(
                f"unknown waypoint times {quote(times)} (valid: {', '.join(WAYPOINT_TIMES)}, or "
                "the times as numbers)"
            )
        if times == "uniform":
            return np.linspace(0.0, 1.0, M), times
        chord = np.linalg.norm(np.diff(W, axis=0), axis=1)
        if not np.any(chord > 0):
            raise InvalidInput("the waypoints do not move: nothing to optimise")
        chord = np.maximum(chord, 0.05 * chord.mean())  # repeated waypoints: a short pause
        u = np.concatenate([[0.0], np.cumsum(chord)])
        return u / u[-1], times
    try:
        t = real_array(times, "times", finite=False).reshape(-1)
    except InvalidInput:
        raise InvalidInput(
            f"times must be a mode name or {M} numbers, got {quote(times)}"
        ) from None
    if t.size != M or not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        raise InvalidInput(f"times must be {M} increasing finite numbers [s], got {quote(times)}")
    return (t - t[0]) / (t[-1] - t[0]), "given"


def _initial_points(Bw: FloatArray, D2: FloatArray, W: FloatArray, n: int) -> FloatArray:
    """Control points minimising Σ‖acceleration control points‖² with the waypoints, at rest."""
    dof = W.shape[1]
    fixed0, fixed1 = np.repeat(W[:1], 3, axis=0), np.repeat(W[-1:], 3, axis=0)
    n_free = n - 6
    if n_free == 0:
        return np.concatenate([fixed0, fixed1])
    P = D2[:, 3 : n - 3]
    r = D2[:, :3] @ fixed0 + D2[:, n - 3 :] @ fixed1
    A = Bw[:, 3 : n - 3]
    b = W[1:-1] - Bw[:, :3] @ fixed0 - Bw[:, n - 3 :] @ fixed1
    m = A.shape[0]
    H = P.T @ P + 1e-12 * np.trace(P.T @ P) / max(n_free, 1) * np.eye(n_free)
    K = np.block([[H, A.T], [A, np.zeros((m, m))]])
    rhs = np.concatenate([-P.T @ r, b])
    sol = np.linalg.lstsq(K, rhs, rcond=None)[0] if m or n_free else np.zeros((0, dof))
    X = sol[:n_free]
    return np.concatenate([fixed0, X.reshape(n_free, dof), fixed1])


def _hull_duration(
    C: FloatArray, D: tuple[FloatArray, FloatArray, FloatArray], limits: Limits
) -> float:
    """Smallest T for which the hull bounds of velocity, acceleration and jerk hold."""
    T = 0.0
    for Dk, lim, k in zip(D, (limits.velocity, limits.acceleration, limits.jerk), (1, 2, 3)):
        finite = np.isfinite(lim)
        if not np.any(finite):
            continue
        worst = np.max(np.abs(Dk @ C)[:, finite] / (lim[finite] * (1 - _MARGIN)), initial=0.0)
        T = max(T, worst ** (1.0 / k))
    return T


def _to_ppoly(knots: FloatArray, C: FloatArray, p: int) -> PiecewisePolynomial:
    """The B-spline (time knots) as a piecewise polynomial, one piece per knot interval."""
    spline = BSpline(knots, C, p, extrapolate=False)
    x = np.unique(knots[p:-p])
    coefficients = np.empty((p + 1, x.size - 1, C.shape[1]))
    left = x[:-1]
    for m in range(p + 1):
        order = p - m
        d = spline if order == 0 else spline.derivative(order)
        coefficients[m] = d(left) / math.factorial(order)
    return PiecewisePolynomial(x - x[0], coefficients, method="optimal spline")


def _ipopt_options(solver_options: dict[str, Any] | None, dynamics: bool) -> dict[str, Any]:
    options = dict(IPOPT_OPTIONS)
    if dynamics:
        options.update(IPOPT_DYNAMICS_OPTIONS)
    if solver_options:
        for key, value in solver_options.items():
            options[key.removeprefix("ipopt.")] = value
    return options


# ---------------------------------------------------------------------- the public function
def optimize_spline(
    robot_or_dof: Robot | int,
    waypoints: ArrayLike,
    limits: Limits,
    *,
    objective: str = "time",
    degree: int = 5,
    segments: int = 4,
    duration: float | None = None,
    times: str | ArrayLike = "chord",
    time_weight: float | None = None,
    robot: Robot | None = None,
    payload: Any = None,
    collocation: int = 3,
    solver_options: dict[str, Any] | None = None,
    check_samples: int = 2001,
) -> SplineOptimization:
    """An optimal B-spline through waypoints, at rest at both ends.

    Args:
        robot_or_dof: The robot (its joints; also used for torques) or the number of joints.
        waypoints: Joint values to pass through, shape (M ≥ 2, dof) [rad] / [m].
        limits: Joint limits (:meth:`Limits.from_robot`); position, velocity, acceleration and
            jerk limits always apply, torque limits when a robot is given.
        objective: ``"time"`` (shortest duration), ``"jerk"`` (least ``∫‖q⃛‖² dt``) or
            ``"effort"`` (least ``∫‖τ‖² dt``; needs a robot).
        degree: Spline degree, 3 (jerk piecewise constant) to 5 (jerk continuous).
        segments: Spline pieces per waypoint interval (≥ 1; more pieces, more freedom).
        duration: Fixed duration [s] (``"jerk"`` and ``"effort"``); ``None`` optimises it.
        times: When the waypoints are passed: ``"chord"`` (in proportion to the cumulative
            joint-space distance), ``"uniform"``, ``"free"`` (optimised too; nonconvex), or
            M increasing times [s] (only their proportions matter when the duration is free).
        time_weight: With a free duration, ``"jerk"`` and ``"effort"`` minimise
            ``objective + time_weight · T`` (units of the objective per second); required
            then.
        robot: The robot for torques, when ``robot_or_dof`` is a number.
        payload: A :class:`manip.dynamics.Payload` for the torques.
        collocation: Gauss points per spline piece where torques are constrained and the
            effort integral is evaluated.
        solver_options: IPOPT options added to or overriding :data:`IPOPT_OPTIONS`.
        check_samples: Dense samples of the final limit check.

    Returns:
        The :class:`SplineOptimization`; ``success`` only if IPOPT converged and every limit
        holds at the dense samples.

    Raises:
        InvalidInput: malformed arguments (shapes, an unknown objective, a waypoint outside the
            position limits, too few spline pieces for the waypoints, no limit that bounds a
            duration).
    """
    started = time.perf_counter()
    robot, dof = _robot_and_dof(robot_or_dof, robot)
    if not isinstance(limits, Limits):
        raise InvalidInput(f"limits must be a Limits, got {type(limits).__name__}")
    if limits.dof != dof:
        raise InvalidInput(f"limits are for {limits.dof} joints, expected {dof}")
    W = _waypoints(waypoints, limits, dof)
    choice(objective, "objective", OBJECTIVES)
    p, segments, collocation, check_samples = _spline_settings(
        degree, segments, collocation, check_samples
    )
    M = W.shape[0]
    n = segments * (M - 1) + p
    if n < 6 or n - 6 < M - 2:
        need = next(s for s in range(segments, 10 * M + 10) if s * (M - 1) + p - 6 >= max(M - 2, 0))
        raise InvalidInput(
            f"{segments} spline piece(s) per waypoint interval of degree {p} leave too few control "
            f"points for {M} waypoints at rest at both ends: use segments ≥ {need}"
        )
    torque = robot is not None and bool(np.any(np.isfinite(limits.effort)))
    if objective == "effort" and robot is None:
        raise InvalidInput("objective 'effort' needs the robot (robot_or_dof or robot=)")
    duration, weight = _time_settings(objective, duration, time_weight)
    solver_options = _ipopt_checked(solver_options)
    kinds = tuple(
        bool(np.any(np.isfinite(lim)))
        for lim in (limits.velocity, limits.acceleration, limits.jerk)
    )
    if objective == "time" and not (any(kinds) or torque):
        raise InvalidInput(
            "objective 'time' needs a finite velocity, acceleration, jerk or torque limit"
        )
    fractions, mode = _fractions(W, times)
    free_times = mode == "free"
    if not free_times and np.any(np.diff(fractions) <= 0):
        raise InvalidInput("waypoint times must increase")

    dynamics_model = None
    dyn_key: tuple = ()
    if robot is not None and (torque or objective == "effort"):
        from manip import dynamics

        loaded = dynamics.with_payload(robot, payload) if payload is not None else robot
        dynamics_model = (robot, loaded.model)
        dyn_key = (
            "dynamics",
            id(robot.model),
            None if payload is None else repr(sorted(payload.to_dict().items())),
            int(collocation),
        )
    key = (
        _KEY,
        dof,
        M,
        p,
        segments,
        objective,
        kinds,
        free_times,
        torque,
        dyn_key,
        repr(sorted(_ipopt_options(solver_options, bool(dyn_key)).items())),
    )

    ipopt = _ipopt_options(solver_options, dynamics_model is not None)

    def build() -> _Structure:
        return _build(
            dof,
            M,
            p,
            segments,
            objective,
            kinds,
            free_times,
            dynamics_model,
            int(collocation),
            torque,
            ipopt,
        )

    start = None
    if free_times:
        # start from the chord-length solution (feasible and near-optimal for the free problem)
        start = optimize_spline(
            dof,
            W,
            limits,
            objective=objective,
            degree=p,
            segments=segments,
            duration=duration,
            times="chord",
            time_weight=time_weight,
            robot=robot,
            payload=payload,
            collocation=collocation,
            solver_options=solver_options,
            check_samples=check_samples,
        )
    torque_points = segments * (M - 1) * int(collocation) if dynamics_model is not None else 0
    need = _check_nlp(n, dof, M, torque_points, ipopt)
    structure, cold = _structure(key, robot if dyn_key else None, build, need)
    result = _solve(
        structure,
        cold,
        W,
        limits,
        fractions,
        objective,
        duration,
        weight,
        robot,
        payload,
        torque,
        int(check_samples),
        started,
        {"degree": p, "segments": segments, "times": mode, "collocation": int(collocation)},
        start,
    )
    if start is not None and not result.success and start.success:
        note = f"the free-time solve failed ({result.reason}); waypoint times by chord length"
        details = dict(start.details)
        details.update({"times": "chord", "note": note})
        result = dataclasses.replace(
            start,
            details=details,
            iterations=start.iterations + result.iterations,
            compute_time=time.perf_counter() - started,
            solve_time=start.solve_time + result.solve_time,
            build_time=start.build_time + result.build_time,
            cold=start.cold or result.cold,
        )
    elif start is not None:
        result = dataclasses.replace(
            result,
            iterations=start.iterations + result.iterations,
            compute_time=time.perf_counter() - started,
            solve_time=start.solve_time + result.solve_time,
            build_time=start.build_time + result.build_time,
            cold=start.cold or result.cold,
        )
    if duration is not None and result.status not in _CONVERGED and (any(kinds) or torque):
        # say how long the motion must be: the minimum-time spline under the same limits
        fastest = optimize_spline(
            dof,
            W,
            limits,
            degree=p,
            segments=segments,
            times=times,
            robot=robot,
            payload=payload,
            collocation=collocation,
            solver_options=solver_options,
            check_samples=check_samples,
        )
        if fastest.success and fastest.duration > duration:
            reason = (
                f"the limits cannot be met in {duration:g} s: the fastest spline through these "
                f"waypoints takes {fastest.duration:.4g} s (IPOPT: {result.status})"
            )
            result = dataclasses.replace(
                result, reason=reason, compute_time=time.perf_counter() - started
            )
    return result


def _robot_and_dof(robot_or_dof: Any, robot: Robot | None) -> tuple[Robot | None, int]:
    """The robot (or ``None``) and the joint count of :func:`optimize_spline`'s first
    arguments."""
    from manip.model.robot import Robot as _Robot

    if isinstance(robot_or_dof, _Robot):
        if robot is not None and robot is not robot_or_dof:
            raise InvalidInput("give the robot once (robot_or_dof or robot=)")
        return robot_or_dof, robot_or_dof.nv
    if isinstance(robot_or_dof, (int, np.integer)) and not isinstance(robot_or_dof, bool):
        dof = integer(robot_or_dof, "robot_or_dof (joint count)")
        if robot is not None and robot.nv != dof:
            raise InvalidInput(f"{robot.name} has {robot.nv} joints, not {dof}")
        return robot, dof
    raise InvalidInput(f"robot_or_dof must be a Robot or a joint count, got {quote(robot_or_dof)}")


def _waypoints(waypoints: ArrayLike, limits: Limits, dof: int) -> FloatArray:
    """The waypoints as ``(M ≥ 2, dof)`` inside the position limits."""
    try:
        W = real_array(waypoints, "waypoints", finite=False)
    except InvalidInput:
        raise InvalidInput("waypoints must be an (M, dof) array of real numbers") from None
    if W.ndim != 2 or W.shape[0] < 2 or W.shape[1] != dof:
        raise InvalidInput(f"waypoints must have shape (M ≥ 2, {dof}), got {W.shape}")
    if not np.all(np.isfinite(W)):
        raise InvalidInput("waypoints contain NaN or inf")
    outside = (W < limits.lower - 1e-12) | (W > limits.upper + 1e-12)
    if np.any(outside):
        k, j = (int(v[0]) for v in np.nonzero(outside))
        from manip.errors import JointLimitError

        raise JointLimitError(
            f"waypoint {k + 1} has joint {j + 1} at {W[k, j]:.6g}, outside its limits "
            f"[{limits.lower[j]:.6g}, {limits.upper[j]:.6g}]"
        )
    return W


def _spline_settings(
    degree: Any, segments: Any, collocation: Any, check_samples: Any
) -> tuple[int, int, int, int]:
    """``(degree, segments, collocation, check_samples)`` as checked integers."""
    if isinstance(degree, (bool, np.bool_)) or not isinstance(degree, (int, np.integer, float)):
        raise InvalidInput(f"degree must be 3, 4 or 5, got {quote(degree)}")
    if degree not in (3, 4, 5):
        raise InvalidInput(f"degree must be 3, 4 or 5, got {quote(degree)}")
    counts = []
    for value, what, minimum in (
        (segments, "segments", 1),
        (collocation, "collocation", 1),
        (check_samples, "check_samples", 2),
    ):
        try:
            counts.append(integer(value, what, minimum=minimum))
        except InvalidInput:
            raise InvalidInput(
                f"{what} must be an integer ≥ {minimum}, got {quote(value)}"
            ) from None
    return int(degree), counts[0], counts[1], counts[2]


def _time_settings(objective: str, duration: Any, time_weight: Any) -> tuple[float | None, float]:
    """``(duration or None, time weight)`` for the objective."""
    if duration is not None:
        duration = positive_duration(duration)
        if objective == "time":
            raise InvalidInput("objective 'time' optimises the duration: do not give one")
    if objective == "time" or duration is not None:
        return duration, 0.0
    try:
        return None, number(time_weight, "time_weight", minimum=0.0, strict=True)
    except InvalidInput:
        raise InvalidInput(
            f"objective {quote(objective)} with a free duration needs time_weight > 0 (else "
            "the slowest motion wins); or give the duration"
        ) from None


def _ipopt_checked(solver_options: Any) -> dict[str, Any] | None:
    """``solver_options`` when it is ``None`` or a dict with string keys."""
    if solver_options is None:
        return None
    if not isinstance(solver_options, dict) or not all(isinstance(k, str) for k in solver_options):
        raise InvalidInput(
            f"solver_options must be a dict of IPOPT option names, got {quote(solver_options)}"
        )
    return solver_options


def _solve(
    st: _Structure,
    cold: bool,
    W: FloatArray,
    limits: Limits,
    fractions: FloatArray,
    objective: str,
    duration: float | None,
    weight: float,
    robot: Robot | None,
    payload: Any,
    torque: bool,
    check_samples: int,
    started: float,
    details: dict[str, Any],
    start: SplineOptimization | None = None,
) -> SplineOptimization:
    dof, n, n_free, p, M = st.dof, st.n, st.n_free, st.p, st.M
    sig0 = fractions[1:-1]
    tk0 = _knot_vector(_breakpoints(fractions, st.segments), p)
    Bw = _waypoint_rows(tk0, p, M, st.segments, n)
    D1, D2, D3 = _difference_matrices(tk0, p, n)
    C0 = _initial_points(Bw, D2, W, n)
    T_hull = _hull_duration(C0, (D1, D2, D3), limits)

    def pack(C: FloatArray, z: float, sig: FloatArray) -> FloatArray:
        parts = [C[3 : n - 3].reshape(-1, order="F"), [z]]
        if st.free_times:
            parts.append(sig)
        return np.concatenate(parts)

    def params(T0: float, sig: FloatArray, fscale: float) -> FloatArray:
        parts = [] if st.free_times else [sig]
        parts += [W[0], W[-1], [T0, weight, fscale]]
        return np.concatenate(parts)

    # the feasible start: slow enough for the hull bounds and the collocated torques
    T_init = T_hull if T_hull > 0 else 1.0
    torque_bounds = limits.effort.copy()
    if torque and st.torque_fn is not None:
        for _ in range(60):
            tau = _dm(st.torque_fn(pack(C0, 1.0, sig0), params(T_init, sig0, 1.0)))
            if np.all(np.abs(tau).max(axis=1) <= torque_bounds * (1 - _MARGIN)):
                break
            T_init *= 1.25
    if duration is not None:
        T0, z_lo, z_hi = duration, 1.0, 1.0
    else:
        T0, z_lo, z_hi = T_init, 1e-6, np.inf
    x0 = pack(C0, 1.0, sig0)
    if start is not None:  # warm start from a solution of the same waypoints (chord times)
        x0 = pack(start.control_points, start.duration / T0, sig0)
    fscale = 1.0
    if objective != "time":
        f0 = float(_dm(st.objective_fn(x0, params(T0, sig0, 1.0)))[0, 0])
        fscale = max(abs(f0), 1e-12)

    lbx = [np.repeat(np.maximum(limits.lower, -1e19), n_free), [z_lo]]
    ubx = [np.repeat(np.minimum(limits.upper, 1e19), n_free), [z_hi]]
    if st.free_times:
        lbx.append(np.zeros(M - 2))
        ubx.append(np.ones(M - 2))
    lbx_a, ubx_a = np.concatenate(lbx), np.concatenate(ubx)

    def g_bounds(tau_bounds: FloatArray) -> tuple[FloatArray, FloatArray]:
        lb, ub = [W[1:-1].reshape(-1)], [W[1:-1].reshape(-1)]
        for name, lim in (
            ("velocity", limits.velocity),
            ("acceleration", limits.acceleration),
            ("jerk", limits.jerk),
        ):
            if name in st.g_rows:
                bound = np.tile(
                    np.where(np.isfinite(lim), lim * (1 - _MARGIN), np.inf), st.g_rows[name]
                )
                lb.append(-bound)
                ub.append(bound)
        if "spacing" in st.g_slices:
            gap = 0.1 / (M - 1)
            lb.append(np.full(M - 1, gap))
            ub.append(np.ones(M - 1))
        if "torque" in st.g_slices:
            bound = np.tile(
                np.where(np.isfinite(tau_bounds), tau_bounds * (1 - _MARGIN), np.inf),
                st.torque_points,
            )
            lb.append(-bound)
            ub.append(bound)
        return np.concatenate(lb), np.concatenate(ub)

    iterations = 0
    solve_time = 0.0
    status = ""
    x_cur = x0
    par = params(T0, sig0, fscale)
    attempts = TORQUE_RETRIES + 1 if torque else 1
    check = None
    traj = None
    C = C0
    T = T0
    sig = sig0
    reason = ""
    for attempt in range(attempts):
        lbg, ubg = g_bounds(torque_bounds)
        with st.lock:
            t0 = time.perf_counter()
            result = st.solver(x0=x_cur, p=par, lbx=lbx_a, ubx=ubx_a, lbg=lbg, ubg=ubg)
            solve_time += time.perf_counter() - t0
            stats = st.solver.stats()
        status = str(stats.get("return_status", "unknown"))
        iterations += int(stats.get("iter_count", 0))
        x_new = np.asarray(result["x"].full()).reshape(-1)
        sig_new = x_new[n_free * dof + 1 :] if st.free_times else sig0
        valid = bool(
            np.all(np.isfinite(x_new))
            and x_new[n_free * dof] > 0
            and np.all(np.diff(np.concatenate([[0.0], sig_new, [1.0]])) > 0)
        )
        if not valid:  # a failed solve can end anywhere: keep the (feasible) start instead
            status = f"{status}, invalid point"
            x_new = x_cur
        x_cur = x_new
        X = x_cur[: n_free * dof].reshape(n_free, dof, order="F")
        z = float(x_cur[n_free * dof])
        sig = x_cur[n_free * dof + 1 :] if st.free_times else sig0
        T = T0 * z
        if st.free_times:
            tk_s = _knot_vector(_breakpoints(np.concatenate([[0.0], sig, [1.0]]), st.segments), p)
            Bw_s = _waypoint_rows(tk_s, p, M, st.segments, n)
        else:
            tk_s, Bw_s = tk0, Bw
        C = np.concatenate([np.repeat(W[:1], 3, axis=0), X, np.repeat(W[-1:], 3, axis=0)])
        C = _project(C, Bw_s, W)
        knots = tk_s * T
        traj = _to_ppoly(knots, C, p)
        check = traj.check_limits(
            limits, robot=robot if torque else None, payload=payload, samples=check_samples
        )
        if status not in _CONVERGED or check.ok or not torque:
            break
        kinematic = [v for v in check.violations() if not v.startswith("effort")]
        if kinematic or attempt == attempts - 1:
            break
        ratio = check.ratios["effort"]
        torque_bounds = np.where(ratio > 1.0, torque_bounds / (ratio * (1 + 1e-3)), torque_bounds)

    assert traj is not None and check is not None
    converged = status in _CONVERGED
    waypoint_times = np.concatenate([[0.0], sig, [1.0]]) * T
    waypoint_error = float(np.max(np.abs(traj.position(waypoint_times) - W)))
    if not converged:
        reason = f"IPOPT did not converge ({status})"
        if duration is not None:
            reason += _duration_hint(W, limits, duration)
        out = np.flatnonzero(np.any((C0 < limits.lower) | (C0 > limits.upper), axis=0))
        if out.size:
            reason += (
                f"; the initial control polygon leaves the position limits of joint "
                f"{', '.join(str(j + 1) for j in out)} (the control points must stay inside "
                "them): more segments give the spline room"
            )
    elif not check.ok:
        reason = "limits exceeded at dense samples: " + "; ".join(check.violations())
    elif waypoint_error > 1e-9:
        reason = f"waypoints missed by {waypoint_error:.3g}"
    success = converged and check.ok and waypoint_error <= 1e-9
    value = T if objective == "time" else float(_dm(st.objective_fn(x_cur, par))[0, 0])
    details = dict(details)
    details.update(
        {
            "torque_bounds": torque_bounds.tolist() if torque else None,
            "variables": st.n_x,
            "constraints": st.n_g,
        }
    )
    return SplineOptimization(
        trajectory=traj,
        success=bool(success),
        reason=reason,
        duration=float(T),
        waypoint_times=waypoint_times,
        objective=objective,
        objective_value=value,
        status=status,
        iterations=iterations,
        compute_time=time.perf_counter() - started,
        build_time=st.build_time if cold else 0.0,
        solve_time=solve_time,
        cold=cold,
        initial_duration=float(T_init),
        limit_check=check,
        waypoint_error=waypoint_error,
        degree=p,
        control_points=C,
        knots=knots,
        details=details,
    )


def _project(C: FloatArray, Bw: FloatArray, W: FloatArray) -> FloatArray:
    """The control points moved (least change) so that the interior waypoints hold exactly."""
    n = C.shape[0]
    if Bw.shape[0] == 0 or n <= 6:
        return C
    A = Bw[:, 3 : n - 3]
    residual = Bw @ C - W[1:-1]
    step = np.linalg.lstsq(A, residual, rcond=None)[0]
    out = C.copy()
    out[3 : n - 3] -= step
    return out


def _duration_hint(W: FloatArray, limits: Limits, duration: float) -> str:
    """Why a fixed duration may be too short: the joints' travel at their speed limits."""
    travel = np.abs(np.diff(W, axis=0)).sum(axis=0)
    with np.errstate(divide="ignore"):
        need = np.where(np.isfinite(limits.velocity), travel / limits.velocity, 0.0)
    j = int(np.argmax(need))
    if need[j] > duration:
        return (
            f": the limits cannot be met in {duration:g} s (joint {j + 1} travels "
            f"{travel[j]:.4g} at ≤ {limits.velocity[j]:.4g} per second: at least {need[j]:.4g} s)"
        )
    return f": the limits may be too tight for {duration:g} s (try a longer duration)"
