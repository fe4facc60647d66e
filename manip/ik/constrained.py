"""Constrained IK: a nonlinear program on the CasADi mirror of the model, solved by IPOPT.

The decision variable is the configuration ``q`` (joints with one coordinate each), bounded by
the joint limits. Two NLPs are built once per robot, frame and problem structure and then reused
with new numbers (targets and references are NLP parameters), so a call costs only IPOPT's
iterations:

* **exact**: minimise the posture term ``½ Σ wᵢ (qᵢ − q_refᵢ)²`` subject to the task as
  equalities (position ``p = p_t``; orientation ``vee(R_tᵀR − RᵀR_t)/2 = 0`` with
  ``tr(R_tᵀR) ≥ 1``, which excludes the spurious root at 180°; a tool axis ``a`` pointing along
  ``d``: its two components across ``d`` vanish, ``a·d ≥ 0``), a cone (``a·d ≥ cos half-angle``),
  a box or a sphere for the position, and the user's constraints. Without ``posture`` or
  ``joint_weights``, ``q_ref`` is the start of the run, so the solution stays near it.
* **closest**: minimise the task residual (``‖p − p_t‖²``, ``3 − tr(R_tᵀ R)`` = 2(1 − cos θ),
  ``1 − a·d``) subject to the regions and user constraints: it brings a start near the target
  for the exact phase, and gives the closest configuration of an unreachable target.

For a pose or position target the exact phase starts from the fast solver's answer (tens of
microseconds), otherwise from the closest phase's. Both restart from random
configurations inside the limits (``max_restarts``, ``time_budget``) when IPOPT ends away from a
solution. Success is always decided by Pinocchio's FK against the tolerances, never by IPOPT's
status.

Measured (one core, 40 random reachable poses each, default options): PUMA 560 2.0 ms median,
erd:panda ≈ 5 ms median (IPOPT's iterations, ≈ 0.2 ms each, dominate; the NLP functions are
SX, compiling them with CasADi's JIT did not help).

User constraints are :class:`Constraint` objects: a CasADi SX expression of the mirror's ``q``
(``manip.symbolic.mirror(robot).q``), or a function ``f(sym) -> SX`` of the
:class:`~manip.symbolic.SymbolicModel`, with lower and upper bounds, e.g. "the elbow stays above
the table": ``Constraint(lambda s: s.position("link3")[2], lower=0.1)``.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.ik.numeric import random_starts
from manip.ik.result import TOL_ORIENTATION, TOL_POSITION, IKResult, check_target
from manip.model.context import CacheSlot
from manip.model.robot import Robot
from manip.safety import quote, require_count
from manip.spatial import FloatArray
from manip.validate import integer, number, pair, positive, real_array

#: IPOPT settings shared by both phases.
IPOPT_OPTIONS: dict[str, Any] = {
    "ipopt.print_level": 0,
    "ipopt.sb": "yes",
    "print_time": 0,
    "ipopt.tol": 1e-14,
    "ipopt.acceptable_tol": 1e-12,
    "ipopt.max_iter": 200,
    "ipopt.mu_strategy": "adaptive",
}


#: The least-squares phase only needs to get close: the exact phase finishes.
CLOSEST_OPTIONS: dict[str, Any] = {"ipopt.max_iter": 40, "ipopt.tol": 1e-10}


@dataclass(frozen=True)
class Constraint:
    """A user constraint ``lower ≤ g(q) ≤ upper`` (element-wise).

    Attributes:
        expression: SX expression of the mirror's ``q``, or ``f(sym) -> SX``.
        lower: Lower bound (``-inf`` by default).
        upper: Upper bound (``inf`` by default).
        name: For messages.
    """

    expression: Any
    lower: float | Sequence[float] = -math.inf
    upper: float | Sequence[float] = math.inf
    name: str = "constraint"


@dataclass(frozen=True)
class _Problem:
    """Everything that shapes the NLP (the cache key), numbers excluded."""

    frame: str
    position: bool
    orientation: bool
    axis: tuple[float, float, float] | None
    cone: float | None
    box: bool
    sphere: bool
    n_user: int
    user_key: tuple[Any, ...] = field(default=())


def _vector(values: ArrayLike, size: int, what: str) -> FloatArray:
    try:
        v = real_array(values, what, finite=False).reshape(-1)
    except InvalidInput:
        raise InvalidInput(f"{what}: expected {size} real numbers") from None
    if v.size != size or not np.all(np.isfinite(v)):
        raise InvalidInput(f"{what} must be {size} finite numbers, got {quote(v.tolist())}")
    return v


def _check_settings(
    max_restarts: Any, time_budget: Any, seed: Any, tol_position: Any, tol_orientation: Any
) -> tuple[int, float, int, float, float]:
    """The restart settings and tolerances, checked; the IPOPT iterations they allow (both
    phases' ``max_iter`` per start) refused over the sample limit."""
    max_restarts = integer(max_restarts, "max_restarts", minimum=0)
    per_start = IPOPT_OPTIONS["ipopt.max_iter"] + CLOSEST_OPTIONS["ipopt.max_iter"]
    require_count(
        (max_restarts + 1.0) * per_start, f"IPOPT iterations ({max_restarts:,} restarts)"
    )
    return (
        max_restarts,
        positive(time_budget, "time_budget [s]"),
        integer(seed, "seed", minimum=0),
        positive(tol_position, "tol_position [m]"),
        positive(tol_orientation, "tol_orientation [rad]"),
    )


def solve_constrained(
    robot: Robot,
    T: ArrayLike | None = None,
    *,
    frame: str | None = None,
    q0: ArrayLike | None = None,
    position_only: bool = False,
    axis: ArrayLike | None = None,
    direction: ArrayLike | None = None,
    cone: float | None = None,
    position_box: tuple[ArrayLike, ArrayLike] | None = None,
    position_sphere: tuple[ArrayLike, float] | None = None,
    posture: ArrayLike | None = None,
    joint_weights: ArrayLike | None = None,
    constraints: Sequence[Constraint] = (),
    tol_position: float = TOL_POSITION,
    tol_orientation: float = TOL_ORIENTATION,
    max_restarts: int = 16,
    time_budget: float = 1.0,
    seed: int = 0,
    fast_seed: bool = True,
) -> IKResult:
    """Constrained IK with IPOPT (see the module docstring).

    Args:
        robot: The robot (one-coordinate joints).
        T: Target pose (4×4) of the frame in the base frame; its position is the position
            target, its rotation the orientation target (dropped with ``position_only``, or when
            ``axis``/``cone`` constrain the orientation instead). ``None``: no pose target (e.g.
            only a box, a sphere or user constraints).
        frame: Frame to place (the tool frame by default).
        q0: Start configuration (and the default posture reference).
        position_only: Ignore the target's rotation.
        axis: A unit axis of the frame (its own coordinates, e.g. ``(0, 0, 1)`` the approach
            axis) that must point along ``direction`` (base axes); the rotation about it is free.
        direction: The direction for ``axis``.
        cone: With ``axis``/``direction``: a half-angle [rad]; the axis must lie within the cone
            instead of pointing exactly.
        position_box: ``(lower, upper)`` corners [m] the frame origin must stay in.
        position_sphere: ``(centre, radius)`` [m] the frame origin must stay in.
        posture: Reference configuration of the posture phase.
        joint_weights: Weights of the posture phase (default 1 per joint).
        constraints: User :class:`Constraint` objects.
        tol_position: Position tolerance [m].
        tol_orientation: Orientation (and pointing) tolerance [rad].
        max_restarts: Random restarts when IPOPT ends away from a solution.
        time_budget: Wall-clock budget [s].
        seed: Seed of the restarts.
        fast_seed: For a pose or position target, start each IPOPT run from the fast DLS
            kernel's answer (one start, no restarts) instead of a least-squares NLP phase.

    Returns:
        The :class:`IKResult` (``solver="casadi"``).

    Raises:
        InvalidInput: an inconsistent request (named), or a robot with multi-coordinate joints.
        ResourceLimitExceeded: the IPOPT iterations ``max_restarts`` allows (both phases'
            ``max_iter`` per start) over the sample limit.
    """
    from manip.symbolic import mirror

    begin = time.perf_counter()
    if robot.nq != robot.nv:
        raise InvalidInput("the constrained solver needs joints with one coordinate each")
    max_restarts, time_budget, seed, tol_position, tol_orientation = _check_settings(
        max_restarts, time_budget, seed, tol_position, tol_orientation
    )
    fid = robot.frame_id(frame)
    frame_name = robot.model.frames[fid].name
    q0 = robot.check_q(
        q0 if q0 is not None else np.clip(np.zeros(robot.nq), robot.lower, robot.upper),
        limits="ignore",
    )
    if T is not None:
        T = check_target(T)
    if (axis is None) != (direction is None):
        raise InvalidInput("axis and direction go together")
    if cone is not None and axis is None:
        raise InvalidInput("a cone needs axis and direction")
    if cone is not None and not (0 < number(cone, "cone half-angle [rad]") < math.pi):
        raise InvalidInput(f"cone half-angle must be in (0, π) rad, got {quote(cone)}")
    unit_axis = unit_direction = None
    axis_key: tuple[float, float, float] | None = None  # the axis in the NLP's structure
    if axis is not None and direction is not None:  # both or neither (checked above)
        unit_axis = _vector(axis, 3, "axis")
        unit_direction = _vector(direction, 3, "direction")
        if np.linalg.norm(unit_axis) == 0 or np.linalg.norm(unit_direction) == 0:
            raise InvalidInput("axis and direction must be non-zero")
        unit_axis = unit_axis / np.linalg.norm(unit_axis)
        unit_direction = unit_direction / np.linalg.norm(unit_direction)
        x, y, z = (float(v) for v in unit_axis)
        axis_key = (x, y, z)
    box = None
    if position_box is not None:
        lo, hi = (_vector(v, 3, "position_box") for v in pair(position_box, "position_box"))
        if np.any(lo > hi):
            raise InvalidInput("position_box: lower corner above upper corner")
        box = (lo, hi)
    sphere = None
    if position_sphere is not None:
        centre_value, radius_value = pair(position_sphere, "position_sphere (centre, radius)")
        centre = _vector(centre_value, 3, "position_sphere centre")
        radius = positive(radius_value, "position_sphere radius [m]")
        sphere = (centre, radius)
    want_position = T is not None
    want_orientation = T is not None and not position_only and axis is None
    if not (want_position or axis is not None or box or sphere or constraints):
        raise InvalidInput(
            "nothing to solve for: give a target T, an axis, a region or constraints"
        )
    weights = None if joint_weights is None else _vector(joint_weights, robot.nq, "joint_weights")
    if weights is not None and np.any(weights < 0):
        raise InvalidInput("joint_weights must be non-negative")
    reference = q0 if posture is None else robot.check_q(posture, limits="ignore")
    sym = mirror(robot)
    user = [_user_constraint(c, sym) for c in constraints]
    problem = _Problem(
        frame=frame_name,
        position=want_position,
        orientation=want_orientation,
        axis=axis_key,
        cone=cone,
        box=box is not None,
        sphere=sphere is not None,
        n_user=len(user),
        user_key=tuple(id(c.expression) for c in constraints),
    )
    target = np.eye(4) if T is None else T
    numbers = {
        "R": target[:3, :3].T.reshape(-1),  # column-major for casadi reshape
        "p": target[:3, 3],
        "d": np.zeros(3) if unit_direction is None else unit_direction,
        "box_lo": np.zeros(3) if box is None else box[0],
        "box_hi": np.zeros(3) if box is None else box[1],
        "centre": np.zeros(3) if sphere is None else sphere[0],
        "radius": 0.0 if sphere is None else sphere[1],
        "q_ref": reference,
        "w": np.ones(robot.nq) if weights is None else weights,
        "tol_p": tol_position,
        "tol_r": tol_orientation,
    }
    wants_posture = posture is not None or joint_weights is not None
    exact = _solver(robot, sym, problem, user, phase="exact")
    rng = np.random.default_rng(seed)
    start = np.clip(q0, robot.lower, robot.upper)
    best: tuple[float, FloatArray, tuple[float, float, float]] | None = None
    iterations = restarts = 0
    reason = ""
    success = False
    closest = _solver(robot, sym, problem, user, phase="closest")
    seed_target = T if problem.axis is None and fast_seed else None
    while True:
        if seed_target is not None:
            # A pose (or position) target: the fast DLS kernel brings the start onto it in
            # microseconds; IPOPT then only has to meet the constraints and the posture.
            q = _fast_seed(
                robot, seed_target, fid, start, position_only, tol_position, tol_orientation
            )
        else:
            # Least squares brings the start near the target; the exact phase then meets the
            # task as constraints (and minimises the posture) in a few Newton steps.
            q, stats = _run(closest, start, numbers, robot)
            iterations += stats
        if not wants_posture:
            numbers["q_ref"] = q  # no posture asked for: stay near where the task was met
        q, stats = _run(exact, q, numbers, robot)
        iterations += stats
        errors = _errors(robot, q, fid, problem, numbers)
        feasible = _feasible(q, sym, problem, user, numbers, robot)
        if feasible and _meets(errors, tol_position, tol_orientation):
            best, success = (0.0, q, errors), True
            break
        if restarts >= max_restarts:
            reason = f"not reached after {restarts} restarts"
            break
        if time.perf_counter() - begin > time_budget:
            reason = f"time budget of {time_budget:g} s spent after {restarts} restarts"
            break
        start = random_starts(robot, rng, 1)[0]
        restarts += 1
    if not success:  # the closest configuration: least squares from the start configuration
        q, stats = _run(closest, np.clip(q0, robot.lower, robot.upper), numbers, robot)
        iterations += stats
        errors = _errors(robot, q, fid, problem, numbers)
        feasible = _feasible(q, sym, problem, user, numbers, robot)
        best = (0.0, q, errors)
        success = feasible and _meets(errors, tol_position, tol_orientation)
    assert best is not None
    _, q, errors = best
    dp, dr, _ = errors
    if not success:
        parts = [f"position error {dp:.3g} m"] if problem.position or box or sphere else []
        if problem.orientation or problem.axis:
            parts.append(f"orientation error {dr:.3g} rad")
        if not feasible:
            parts.append("constraints violated")
        reason = f"{reason or 'not reached'}; closest: {', '.join(parts)}"
    return IKResult(
        q=q,
        success=success,
        position_error=dp,
        orientation_error=dr,
        iterations=iterations,
        restarts=restarts,
        time=time.perf_counter() - begin,
        solver="casadi",
        reason="converged" if success else reason,
        frame=frame_name,
    )


def _fast_seed(
    robot: Robot,
    T: FloatArray,
    fid: int,
    start: FloatArray,
    position_only: bool,
    tol_position: float,
    tol_orientation: float,
) -> FloatArray:
    """The fast solver's configuration for T from ``start`` (its restarts included; the
    closest one when it did not converge)."""
    from manip.ik.numeric import FastOptions, solve_fast

    options = FastOptions(
        tol_position=tol_position, tol_orientation=tol_orientation, position_only=position_only
    )
    return solve_fast(robot, T, fid, start, options).q


def _user_constraint(c: Constraint, sym: Any) -> tuple[ca.SX, FloatArray, FloatArray, Any]:
    """``(expression, lower, upper, evaluator)`` of a user constraint, validated."""
    if not isinstance(c, Constraint):
        raise InvalidInput("constraints must be manip.ik.constrained.Constraint objects")
    expr = c.expression(sym) if callable(c.expression) else c.expression
    if not isinstance(expr, ca.SX):
        try:
            expr = ca.SX(expr)
        except Exception:  # noqa: BLE001 - any casadi conversion error
            raise InvalidInput(f"{c.name}: expected a CasADi SX expression of q") from None
    expr = ca.vec(expr)
    allowed = {str(v) for v in ca.symvar(sym.q)}
    if any(str(v) not in allowed for v in ca.symvar(expr)):
        raise InvalidInput(f"{c.name}: the expression depends on symbols other than the mirror's q")
    n = expr.numel()
    lo = np.broadcast_to(np.asarray(c.lower, dtype=float), (n,)).copy()
    hi = np.broadcast_to(np.asarray(c.upper, dtype=float), (n,)).copy()
    if np.any(lo > hi):
        raise InvalidInput(f"{c.name}: lower bound above upper bound")
    return expr, lo, hi, ca.Function("g", [sym.q], [expr])


@dataclass
class _NLP:
    solver: Any
    parameters: list[str]
    lbg: Callable[[dict[str, Any]], FloatArray]
    ubg: Callable[[dict[str, Any]], FloatArray]
    pack: Callable[[dict[str, Any]], FloatArray]


#: The IPOPT solver of a problem structure and phase in ``robot.cache``, by
#: ``(problem, phase)``.
NLP_SOLVER: CacheSlot[_NLP] = CacheSlot("ik.constrained.nlp")

#: One row of the NLP: ``(g(q), lower, upper)``.
_Row = tuple[ca.SX, ca.DM | ca.SX, ca.DM | ca.SX]


_SIZES = {
    "R": 9,
    "p": 3,
    "d": 3,
    "box_lo": 3,
    "box_hi": 3,
    "centre": 3,
    "radius": 1,
    "tol_p": 1,
    "tol_r": 1,
}


def _perpendicular_pair(d: ca.SX) -> tuple[ca.SX, ca.SX]:
    """Two unit vectors perpendicular to the unit vector d (smooth away from d = ±x)."""
    helper = ca.if_else(ca.fabs(d[0]) < 0.9, ca.DM([1.0, 0.0, 0.0]), ca.DM([0.0, 1.0, 0.0]))
    e1 = ca.cross(d, helper)
    e1 = e1 / ca.norm_2(e1)
    return e1, ca.cross(d, e1)


def _solver(robot: Robot, sym: Any, problem: _Problem, user: list[Any], phase: str) -> _NLP:
    """The cached IPOPT solver of a problem structure and phase.

    ``phase="exact"``: minimise the posture term subject to the task as equalities (position
    ``p = p_t``; orientation ``vee(R_tᵀR − RᵀR_t)/2 = 0`` with ``tr(R_tᵀR) ≥ 1`` to exclude the
    spurious 180° root; pointing ``e₁·a = e₂·a = 0`` with ``a·d ≥ 0``), the regions and the user
    constraints. ``phase="closest"``: minimise the task residual subject to the regions and user
    constraints (for targets the exact phase cannot meet).
    """
    return robot.cache.get_or_build(
        NLP_SOLVER(problem, phase), lambda: _build_solver(robot, sym, problem, user, phase)
    )


def _build_solver(robot: Robot, sym: Any, problem: _Problem, user: list[Any], phase: str) -> _NLP:
    """The IPOPT solver of :func:`_solver`, built."""
    q = sym.q
    nq = robot.nq
    P = {name: ca.SX.sym(name, size) for name, size in _SIZES.items()}
    P["q_ref"] = ca.SX.sym("q_ref", nq)
    P["w"] = ca.SX.sym("w", nq)
    R_t = ca.reshape(P["R"], 3, 3)
    R, p = sym.frame_pose(problem.frame)
    zero3 = ca.DM.zeros(3)
    residual_terms = []  # least-squares phase
    equalities: list[_Row] = []  # exact phase
    if problem.position:
        dp = p - P["p"]
        residual_terms.append(ca.dot(dp, dp))
        equalities.append((dp, zero3, zero3))
    if problem.orientation:
        E = ca.mtimes(R_t.T, R)
        residual_terms.append(3.0 - ca.trace(E))
        equalities.append(
            (
                0.5 * ca.vertcat(E[2, 1] - E[1, 2], E[0, 2] - E[2, 0], E[1, 0] - E[0, 1]),
                zero3,
                zero3,
            )
        )
        equalities.append((ca.trace(E), ca.DM(1.0), ca.DM(3.0 + 1e-9)))
    constraints: list[_Row] = []  # both phases
    if problem.axis is not None:
        a = ca.mtimes(R, ca.DM(problem.axis))
        cosine = ca.dot(a, P["d"])
        if problem.cone is not None:
            constraints.append((cosine, ca.DM(math.cos(problem.cone)), ca.DM(1.0 + 1e-9)))
        else:
            residual_terms.append(1.0 - cosine)
            e1, e2 = _perpendicular_pair(P["d"])
            equalities.append(
                (ca.vertcat(ca.dot(e1, a), ca.dot(e2, a)), ca.DM.zeros(2), ca.DM.zeros(2))
            )
            equalities.append((cosine, ca.DM(0.0), ca.DM(1.0 + 1e-9)))
    if problem.box:
        constraints.append((p, P["box_lo"], P["box_hi"]))
    if problem.sphere:
        d = p - P["centre"]
        constraints.append((ca.dot(d, d), ca.DM(-1.0), P["radius"] ** 2))
    for expr, lo, hi, _ in user:
        constraints.append(
            (
                expr,
                ca.DM(np.where(np.isfinite(lo), lo, -1e20)),
                ca.DM(np.where(np.isfinite(hi), hi, 1e20)),
            )
        )
    posture = 0.5 * ca.sum1(P["w"] * (q - P["q_ref"]) ** 2)
    if phase == "exact":
        objective = posture
        rows = equalities + constraints
    else:
        objective = (sum(residual_terms) if residual_terms else 0) + 1e-10 * ca.sumsqr(
            q - P["q_ref"]
        )
        rows = constraints
    names = [*_SIZES, "q_ref", "w"]
    p_all = ca.vertcat(*[P[n] for n in names])
    g = ca.vertcat(*[ca.vec(r[0]) for r in rows]) if rows else ca.SX(0, 1)
    lower = ca.vertcat(*[ca.vec(ca.SX(r[1])) for r in rows]) if rows else ca.SX(0, 1)
    upper = ca.vertcat(*[ca.vec(ca.SX(r[2])) for r in rows]) if rows else ca.SX(0, 1)
    options = {**IPOPT_OPTIONS, **(CLOSEST_OPTIONS if phase == "closest" else {})}
    solver = ca.nlpsol(
        f"ik_{phase}", "ipopt", {"x": q, "p": p_all, "f": objective, "g": g}, options
    )
    bounds = ca.Function("bounds", [p_all], [lower, upper])

    def pack(numbers: dict[str, Any]) -> FloatArray:
        return np.concatenate([np.atleast_1d(np.asarray(numbers[n], dtype=float)) for n in names])

    def lbg(numbers: dict[str, Any]) -> FloatArray:
        return np.asarray(bounds(pack(numbers))[0]).reshape(-1)

    def ubg(numbers: dict[str, Any]) -> FloatArray:
        return np.asarray(bounds(pack(numbers))[1]).reshape(-1)

    return _NLP(solver, names, lbg, ubg, pack)


def _run(
    nlp: _NLP, start: FloatArray, numbers: dict[str, Any], robot: Robot
) -> tuple[FloatArray, int]:
    lower = np.where(np.isfinite(robot.lower), robot.lower, -1e20)
    upper = np.where(np.isfinite(robot.upper), robot.upper, 1e20)
    sol = nlp.solver(
        x0=np.clip(start, lower, upper),
        p=nlp.pack(numbers),
        lbx=lower,
        ubx=upper,
        lbg=nlp.lbg(numbers),
        ubg=nlp.ubg(numbers),
    )
    stats = nlp.solver.stats()
    q = np.clip(np.asarray(sol["x"]).reshape(-1), robot.lower, robot.upper)
    return q, int(stats.get("iter_count", 0))


def _errors(
    robot: Robot, q: FloatArray, fid: int, problem: _Problem, numbers: dict[str, Any]
) -> tuple[float, float, float]:
    """(position error [m], orientation or pointing error [rad], region violation [m])."""
    import pinocchio as pin

    data = robot.data
    pin.forwardKinematics(robot.model, data, q)
    M = pin.updateFramePlacement(robot.model, data, fid)
    R_t = numbers["R"].reshape(3, 3).T
    dp = float(np.linalg.norm(M.translation - numbers["p"])) if problem.position else 0.0
    dr = 0.0
    if problem.orientation:
        dr = float(np.linalg.norm(pin.log3(R_t.T @ M.rotation)))
    elif problem.axis is not None:
        a = M.rotation @ np.asarray(problem.axis)
        angle = math.acos(max(-1.0, min(1.0, float(a @ numbers["d"]))))
        dr = max(0.0, angle - problem.cone) if problem.cone is not None else angle
    region = 0.0
    if problem.box:
        region = max(
            region,
            float(np.max(np.maximum(numbers["box_lo"] - M.translation, 0.0))),
            float(np.max(np.maximum(M.translation - numbers["box_hi"], 0.0))),
        )
    if problem.sphere:
        region = max(
            region, float(np.linalg.norm(M.translation - numbers["centre"]) - numbers["radius"])
        )
    return dp, dr, max(region, 0.0)


def _meets(errors: tuple[float, float, float], tol_p: float, tol_r: float) -> bool:
    dp, dr, region = errors
    return dp <= tol_p and dr <= tol_r and region <= tol_p


def _feasible(
    q: FloatArray,
    sym: Any,
    problem: _Problem,
    user: list[Any],
    numbers: dict[str, Any],
    robot: Robot,
    tol: float = 1e-6,
) -> bool:
    """User constraints and joint limits hold at q (within ``tol``)."""
    if robot.limit_violation(q) != "":
        return False
    for _, lo, hi, f in user:
        value = np.asarray(f(q)).reshape(-1)
        if np.any(value < lo - tol) or np.any(value > hi + tol):
            return False
    return True
