"""Craig's geometric problems of Cartesian paths (*Introduction to Robotics*, §7.5), found.

1. ``"unreachable"``: intermediate poses out of reach although start and goal are reachable;
   ``"joint-limit"``: poses reachable only outside the joint limits (or a motion that leaves the
   limits between knots).
2. ``"joint-rate"``: joint velocities (accelerations, jerks) beyond the limits near a
   singularity; ``"singularity"``: the task Jacobian's smallest singular value below a
   tolerance.
3. ``"branch-change"``: the start's IK solution cannot continue while another reaches the pose,
   or the joints jump between neighbouring knots.

:func:`classify` tells why a knot failed, :func:`failure_problems` turns runs of failed knots
into problems, :func:`singularity_problems` and :func:`rate_problems` examine the usable motion
and :func:`deviation` measures its distance from the path.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from manip.model.robot import Robot
from manip.spatial import FloatArray
from manip.trajectory.base import PiecewisePolynomial, Trajectory
from manip.trajectory.cartesian.path_ik import Knot, PathContext
from manip.trajectory.cartesian.result import CartesianProblem, CartesianTrajectory, PathDeviation
from manip.trajectory.cartesian.timing_law import times_of
from manip.trajectory.limits import LIMIT_SLACK, Limits

__all__ = [
    "classify",
    "deviation",
    "failure_problems",
    "rate_problems",
    "singularity_problems",
]


def classify(ctx: PathContext, k: int, knot: Knot, q_ref: FloatArray) -> dict[str, Any]:
    """Why a knot failed: another solution exists (branch), only outside limits, or none."""
    from manip.ik.fast import dls_batch
    from manip.ik.numeric import random_starts

    robot = ctx.robot
    loose = {"tol_position": 0.1 * ctx.tolerance, "tol_orientation": 0.1 * ctx.tolerance}
    other = ctx.solve(knot.T, q_ref, max_restarts=64, max_iter=50, **loose)
    if ctx.accepted(other):
        at_limit = _joints_at_limit(robot, knot.result.q)
        return {"kind": "branch-change", "q": other.q, "at_limit": at_limit}
    rng = np.random.default_rng(ctx.seed + k)
    seeds = np.vstack([q_ref[None], random_starts(robot, rng, 31)])
    targets = np.repeat(knot.T[None], seeds.shape[0], axis=0)
    out = dls_batch(
        robot.model,
        ctx.fid,
        targets,
        seeds,
        cache=robot.cache,
        lower=np.full(robot.nq, -np.inf),
        upper=np.full(robot.nq, np.inf),
        position_only=ctx.position_only,
        max_iter=100,
        tol_position=loose["tol_position"],
        tol_orientation=loose["tol_orientation"],
        groups=np.zeros(seeds.shape[0], dtype=np.int64),
    )
    if np.any(out.converged):
        converged = np.flatnonzero(out.converged)
        free = list(robot.space.wrap(out.q[converged], toward="middle", outside="nearest"))
        best = min(free, key=lambda q: float(np.linalg.norm(q - q_ref)))
        return {"kind": "joint-limit", "q": best}
    return {
        "kind": "unreachable",
        "position_error": knot.result.position_error,
        "orientation_error": knot.result.orientation_error,
    }


def _joints_at_limit(robot: Robot, q: FloatArray) -> list[int]:
    lower, upper = robot.lower, robot.upper
    span = np.where(np.isfinite(upper - lower), upper - lower, 1.0)
    near = (q - lower <= 1e-6 * span) | (upper - q <= 1e-6 * span)
    return [int(j) for j in np.flatnonzero(near)]


def _joint_label(robot: Robot, j: int) -> str:
    return f"joint {j + 1} ({robot.joint_names[j]})"


def _joint_unit(robot: Robot, j: int) -> str:
    return "m" if robot.joint_types()[j] == "prismatic" else "rad"


def failure_problems(
    ctx: PathContext,
    knots: list[Knot],
    info: dict[int, dict[str, Any]],
    timing: Trajectory,
    *,
    start_only: bool = False,
) -> list[CartesianProblem]:
    """One problem per run of consecutive failed knots of the same kind."""
    from manip import ik

    robot, path = ctx.robot, ctx.path
    unit = path.unit
    last = len(knots) - 1
    problems = []
    runs: list[list[int]] = []
    for k in sorted(info):
        if runs and runs[-1][-1] == k - 1 and info[runs[-1][-1]]["kind"] == info[k]["kind"]:
            runs[-1].append(k)
        else:
            runs.append([k])
    for run in runs:
        i, j = run[0], run[-1]
        first = info[i]
        kind = first["kind"]
        s0, s1 = knots[i].s, knots[j].s
        t0 = float(times_of(timing, np.array([s0]))[0])
        if start_only:
            where = "the start pose"
        elif i == j:
            where = f"the pose at s = {s0:.4g} {unit} (knot {i}, t = {t0:.4g} s)"
        else:
            where = (
                f"the poses from s = {s0:.4g} to {s1:.4g} {unit} (knots {i}–{j}, t = {t0:.4g} s)"
            )
        if j == last and not start_only:
            where += ", the goal included,"
        joint = None
        value = None
        if kind == "unreachable":
            value = max(info[k]["position_error"] for k in run)
            worst = f"the closest configuration misses by {value:.3g} m"
            if not ctx.position_only:
                worst += f" and {max(info[k]['orientation_error'] for k in run):.3g} rad"
            between = 0 < i and j < last and knots[i - 1].ok and knots[j + 1].ok
            message = f"unreachable: {where} {'is' if i == j else 'are'} out of reach ({worst})" + (
                ": the path leaves the workspace between reachable poses" if between else ""
            )
        elif kind == "joint-limit":
            q = first["q"]
            lo, hi = robot.lower, robot.upper
            bad = [int(x) for x in np.flatnonzero((q < lo - 1e-9) | (q > hi + 1e-9))]
            parts = [
                f"{_joint_label(robot, jj)} would need {q[jj]:.4g} {_joint_unit(robot, jj)} "
                f"(limits [{lo[jj]:.4g}, {hi[jj]:.4g}])"
                for jj in bad
            ]
            joint = bad[0] if bad else None
            message = (
                f"joint-limit: {where} {'is' if i == j else 'are'} reachable only outside the "
                "joint limits" + (f": {'; '.join(parts)}" if parts else "")
            )
        else:  # branch-change: another solution reaches the pose
            stuck = first["at_limit"]
            joint = stuck[0] if stuck else None
            q_stuck = knots[i].result.q
            why = "".join(
                f"; the start's solution stops at {_joint_label(robot, jj)}'s "
                + (
                    f"lower limit {robot.lower[jj]:.4g}"
                    if abs(q_stuck[jj] - robot.lower[jj]) <= abs(q_stuck[jj] - robot.upper[jj])
                    else f"upper limit {robot.upper[jj]:.4g}"
                )
                + f" {_joint_unit(robot, jj)}"
                for jj in stuck
            )
            goal = ""
            if j == last:
                every = ik.solve_all(
                    robot,
                    knots[j].T,
                    frame=ctx.frame,
                    q0=knots[i - 1].result.q if i else None,
                    starts=64,
                    position_only=ctx.position_only,
                    tol_position=0.1 * ctx.tolerance,
                    tol_orientation=0.1 * ctx.tolerance,
                )
                goal = (
                    f"; the goal is reachable in {len(every.solutions)} solution(s), none on the "
                    "start's branch"
                )
            message = (
                f"branch-change: {where} {'is' if i == j else 'are'} reachable only in another IK "
                f"solution than the start's{why}{goal}: "
                + (
                    "start and goal lie on different branches"
                    if j == last
                    else "the path cannot be followed on the start's branch"
                )
            )
        problems.append(CartesianProblem(kind, message, s0, s1, t0, i, j, joint=joint, value=value))
    return problems


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """``(first, last)`` index of each run of True."""
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return []
    cuts = np.flatnonzero(np.diff(idx) > 1)
    starts = np.concatenate([[idx[0]], idx[cuts + 1]])
    ends = np.concatenate([idx[cuts], [idx[-1]]])
    return [(int(a), int(b)) for a, b in zip(starts, ends)]


def singularity_problems(
    ctx: PathContext, good: list[Knot], timing: Trajectory, singular_tol: float
) -> list[CartesianProblem]:
    """One ``singularity`` problem per run of usable knots whose task Jacobian's smallest
    singular value is below ``singular_tol``, at the run's smallest one."""
    if not good:
        return []
    sigma = np.array([k.sigma_min for k in good])
    manip = np.array([k.manipulability for k in good])
    problems = []
    unit = ctx.path.unit
    for a, b in _runs(sigma < singular_tol):
        w = a + int(np.argmin(sigma[a : b + 1]))
        sw = good[w].s
        tw = float(times_of(timing, np.array([sw]))[0])
        span = "" if a == b else f"; below from s = {good[a].s:.4g} to {good[b].s:.4g} {unit}"
        problems.append(
            CartesianProblem(
                "singularity",
                f"singularity: the path passes a singular configuration at s = {sw:.4g} {unit} "
                f"(t = {tw:.4g} s): smallest singular value {sigma[w]:.6g} < {singular_tol:g}"
                f"{span}; manipulability {manip[w]:.3g} there, {manip[0]:.3g} at the start",
                good[a].s,
                good[b].s,
                tw,
                a,
                b,
                value=float(sigma[w]),
            )
        )
    return problems


def rate_problems(
    ctx: PathContext,
    motion: Trajectory,
    result: CartesianTrajectory,
    limits: Limits,
    timing: Trajectory,
) -> list[CartesianProblem]:
    """Velocity/acceleration/jerk beyond the limits (``joint-rate``) and positions outside them
    between knots (``joint-limit``), one problem per stretch of time."""
    robot = ctx.robot
    usable = int(np.sum(np.isfinite(result.manipulability)))
    t_knots = result.times[:usable]
    t = np.union1d(np.linspace(0.0, motion.duration, 2001), t_knots[t_knots <= motion.duration])
    sample = motion.sample(t)
    s_of_t = timing.position(t)[:, 0]
    s_knots = result.s[:usable]
    manip_knots = result.manipulability[:usable]
    m0 = manip_knots[0]
    problems = []
    names = {
        "qd": ("velocity", limits.velocity, "/s"),
        "qdd": ("acceleration", limits.acceleration, "/s²"),
        "jerk": ("jerk", limits.jerk, "/s³"),
    }
    for attr, (what, limit, per) in names.items():
        values = np.abs(getattr(sample, attr))
        finite = np.isfinite(limit)
        if not np.any(finite):
            continue
        ratio = np.zeros_like(values)
        ratio[:, finite] = values[:, finite] / limit[finite]
        worst = ratio.max(axis=1)
        for a, b in _runs(worst > 1.0 + LIMIT_SLACK):
            w = a + int(np.argmax(worst[a : b + 1]))
            j = int(np.argmax(ratio[w]))
            sw = float(s_of_t[w])
            mw = float(np.interp(sw, s_knots, manip_knots))
            k = int(np.clip(np.searchsorted(s_knots, sw), 0, usable - 1))
            power = {"qd": 1, "qdd": 2, "jerk": 3}[attr]
            slow = float(ratio[w, j]) ** (1.0 / power)
            u = _joint_unit(robot, j)
            problems.append(
                CartesianProblem(
                    "joint-rate",
                    f"joint-rate: {_joint_label(robot, j)} needs a {what} of "
                    f"{values[w, j]:.4g} {u}{per} at t = {t[w]:.4g} s (s = {sw:.4g} "
                    f"{ctx.path.unit}), ×{ratio[w, j]:.3g} its limit {limit[j]:.4g} {u}{per}; "
                    f"over the limits from t = {t[a]:.4g} to {t[b]:.4g} s; manipulability "
                    f"{mw:.3g} there ({m0:.3g} at the start): slow the path down ×{slow:.3g} or "
                    "keep it away from the singularity",
                    float(s_of_t[a]),
                    float(s_of_t[b]),
                    float(t[a]),
                    k,
                    int(np.clip(np.searchsorted(s_knots, s_of_t[b]), 0, usable - 1)),
                    joint=j,
                    value=float(ratio[w, j]),
                )
            )
    over = np.maximum(sample.q - limits.upper, limits.lower - sample.q)
    span = np.where(np.isfinite(limits.upper - limits.lower), limits.upper - limits.lower, 1.0)
    for a, b in _runs(np.max(over / span, axis=1) > LIMIT_SLACK):
        w = a + int(np.argmax(np.max(over[a : b + 1], axis=1)))
        j = int(np.argmax(over[w]))
        sw = float(s_of_t[w])
        k = int(np.clip(np.searchsorted(s_knots, sw), 0, usable - 1))
        problems.append(
            CartesianProblem(
                "joint-limit",
                f"joint-limit: between knots the motion takes {_joint_label(robot, j)} to "
                f"{sample.q[w, j]:.6g} {_joint_unit(robot, j)}, {over[w, j]:.3g} past its limit, "
                f"at t = {t[w]:.4g} s (s = {sw:.4g} {ctx.path.unit})",
                float(s_of_t[a]),
                float(s_of_t[b]),
                float(t[a]),
                k,
                k,
                joint=j,
                value=float(over[w, j]),
            )
        )
    return problems


def deviation(ctx: PathContext, good: list[Knot], jp: PiecewisePolynomial) -> PathDeviation:
    """Distances of the frame from the path at the usable knots and at a quarter, half and
    three quarters of each segment of the joint path ``jp``."""
    s = np.array([k.s for k in good])
    Q = np.array([k.result.q for k in good])
    dist_k, pos_k, ori_k = ctx.errors(s, Q)
    fractions = np.array([0.25, 0.5, 0.75])
    between = (s[:-1, None] + np.diff(s)[:, None] * fractions[None, :]).reshape(-1)
    dist_b, pos_b, ori_b = ctx.errors(between, jp.position(between))

    def top(x: FloatArray) -> float:
        return math.nan if np.all(np.isnan(x)) else float(np.nanmax(x))

    return PathDeviation(
        knots=top(dist_k),
        knots_position=top(pos_k),
        knots_orientation=top(ori_k),
        between=top(dist_b),
        between_position=top(pos_b),
        between_orientation=top(ori_b),
        samples=int(between.size),
    )
