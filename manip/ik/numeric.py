"""The fast numeric solver: damped least squares with restarts, on the compiled kernel.

One target is solved from the start configuration first, then from the ``max_restarts`` random
configurations of a seed table drawn once per seed (:func:`seed_table`), in order, until one
converges (unused restarts cost nothing); once more from fresh random starts when the time
budget allows. With the compiled kernel, the start and the table are one C call
(:mod:`manip.ik.fast.targets`) that checks the target, runs the starts and reports the
converged configuration with its errors, computed from the kernel's own FK (verified against
Pinocchio when the kernel is loaded): that check is the success flag. The settings and the
loaded kernel are kept per (frame, settings) (:func:`lean_solver`), and :func:`quick_solve`
serves a repeated call of :func:`manip.ik.solve` from them after one lookup. On the numpy
backend the starts run as grouped :func:`kernel_solve` calls and every candidate is checked
with Pinocchio's FK before it is called a solution (:func:`solve_numpy_path`).
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin

from manip.errors import InvalidInput
from manip.ik.result import (
    TOL_ORIENTATION,
    TOL_POSITION,
    IKResult,
    check_target,
    pose_errors,
)
from manip.model.context import CacheSlot
from manip.model.robot import Robot
from manip.safety import ResourceLimits, current_limits, quote, require_count, require_memory
from manip.spatial import ROTATION_TOL, FloatArray
from manip.validate import fits, flag, integer, positive

if TYPE_CHECKING:  # the kernel modules load when a solve needs them
    from manip.ik.fast.targets import TargetSolver

#: ``(lower, upper)`` of :func:`sampling_bounds` in ``robot.cache``.
SAMPLING_BOUNDS: CacheSlot[tuple[FloatArray, FloatArray]] = CacheSlot("ik.sampling_bounds")

#: The read-only random starts of :func:`seed_table`, by ``(seed, n)``.
SEED_TABLE: CacheSlot[FloatArray] = CacheSlot("ik.seed_table")


@dataclass(frozen=True)
class FastOptions:
    """Settings of the fast solver.

    Attributes:
        tol_position: Position tolerance [m].
        tol_orientation: Orientation tolerance [rad] (ignored when ``position_only``).
        position_only: Place the frame's origin only.
        max_iter: Iterations per start (25: about half of the random Panda starts converge
            within 20; restarting beats iterating longer).
        max_restarts: Random starts after the first (255: the hardest of 3 000 random Panda
            targets converged from 1 % of the starts).
        time_budget: Wall-clock budget [s] for one target (restarts stop when it is spent).
        seed: Seed of the random starts.
        backend: Kernel backend (``"auto"``, ``"compiled"``, ``"numpy"``).
    """

    tol_position: float = TOL_POSITION
    tol_orientation: float = TOL_ORIENTATION
    position_only: bool = False
    max_iter: int = 25
    max_restarts: int = 255
    time_budget: float = 0.2
    seed: int = 0
    backend: str = "auto"

    def __post_init__(self) -> None:
        for name in ("tol_position", "tol_orientation", "time_budget"):
            value = getattr(self, name)
            try:
                checked = positive(value, name)
            except InvalidInput:
                raise InvalidInput(
                    f"{name} must be a positive number, got {quote(value)}"
                ) from None
            if checked is not value:
                object.__setattr__(self, name, checked)
        for name in ("max_iter", "max_restarts", "seed"):
            value = getattr(self, name)
            try:
                checked = integer(value, name, minimum=0)
            except InvalidInput:
                raise InvalidInput(
                    f"{name} must be a non-negative integer, got {quote(value)}"
                ) from None
            if checked is not value:
                object.__setattr__(self, name, checked)
        if self.position_only is not False and self.position_only is not True:
            object.__setattr__(self, "position_only", flag(self.position_only, "position_only"))

    def check_budget(self, robot: Robot, what: str = "an IK solve") -> None:
        """Refuse settings whose iterations (``max_iter`` per start, the start and twice
        ``max_restarts`` starts: the seeded table and one fresh round) exceed the sample limit,
        or whose restart table and kernel rows (numpy's figure,
        :func:`~manip.ik.fast.row_bytes`) exceed the memory limit."""
        from manip.ik.fast import row_bytes  # the kernel module loads when a solve needs it

        iterations = (1.0 + 2.0 * self.max_restarts) * max(self.max_iter, 1)
        rows = max(self.max_restarts, 1)
        nbytes = rows * (row_bytes(robot.nv, False) + 8.0 * (16 + robot.nq))
        if not fits(iterations, nbytes):
            require_count(iterations, f"IK iterations ({what})")
            require_memory(nbytes, f"{what} with {self.max_restarts:,} restarts")


def sampling_bounds(robot: Robot) -> tuple[FloatArray, FloatArray]:
    """Finite bounds to draw random starts in: the limits, [−π, π] where a limit is missing."""

    def build() -> tuple[FloatArray, FloatArray]:
        lower = np.where(np.isfinite(robot.lower), robot.lower, -math.pi)
        upper = np.where(np.isfinite(robot.upper), robot.upper, math.pi)
        return lower, upper

    return robot.cache.get_or_build(SAMPLING_BOUNDS(), build)


def random_starts(robot: Robot, rng: np.random.Generator, n: int) -> FloatArray:
    """``n`` configurations drawn uniformly inside the (finite) limits, ``(n, nq)``.

    Raises:
        ResourceLimitExceeded: their ``8 nq`` bytes each over the memory limit.
    """
    n = integer(n, "n (starts)", minimum=0)
    require_memory(8.0 * n * robot.nq, f"{n:,} random IK starts")
    lower, upper = sampling_bounds(robot)
    if robot.nq == robot.nv:
        return rng.uniform(lower, upper, size=(n, robot.nq))
    out = np.empty((n, robot.nq))
    for k in range(n):
        out[k] = pin.randomConfiguration(robot.model, lower, upper)
    return out


def kernel_solve(
    robot: Robot,
    frame_id: int,
    targets: FloatArray,
    starts: FloatArray,
    options: FastOptions,
    groups: np.ndarray | None = None,
):
    """One call of the batch DLS kernel (rows = (target, start) pairs; rows of one ``groups``
    label stop once one of them converges)."""
    from manip.ik.fast import dls_batch

    return dls_batch(
        robot.model,
        frame_id,
        targets,
        starts,
        cache=robot.cache,
        lower=robot.lower,
        upper=robot.upper,
        position_only=options.position_only,
        max_iter=options.max_iter,
        tol_position=options.tol_position,
        tol_orientation=options.tol_orientation,
        groups=groups,
        backend=options.backend,
    )


def seed_table(robot: Robot, seed: int, n: int) -> FloatArray:
    """``n`` random starts inside the limits for a seed, drawn once and kept in the robot's
    cache: every target solved with that seed restarts from the same configurations (so a run
    repeats exactly, and no generator is created per target)."""

    def build() -> FloatArray:
        table = random_starts(robot, np.random.default_rng(seed), n)
        table.flags.writeable = False
        return table

    return robot.cache.get_or_build(SEED_TABLE(seed, n), build)


@dataclass(frozen=True)
class Lean:
    """What the compiled one-target path keeps per (frame, settings).

    Attributes:
        solver: The compiled target solve, with the seed table of the settings.
        options: The validated settings.
        frame_id: The frame.
        frame: Its name.
        start: The default start (:func:`default_start`), read-only.
        limits: The limits in force when the settings were checked against them
            (:meth:`FastOptions.check_budget`); another context checks again.
    """

    solver: TargetSolver
    options: FastOptions
    frame_id: int
    frame: str
    start: FloatArray
    limits: ResourceLimits


#: The :class:`Lean` of each ``(frame_id, options, seeds)``, or ``None`` when the compiled
#: kernel is not used (numpy backend, no compiler, a joint it does not trace): one table per
#: robot, under one key of ``robot.cache``.
LEAN: CacheSlot[dict[Any, Lean | None]] = CacheSlot("ik.lean")
_LEAN_TABLE = LEAN()

#: The :class:`Lean` entries by the raw arguments of :func:`manip.ik.solve` (:func:`quick_key`:
#: the frame as given, the options with their types), filled once those arguments passed every
#: check: one table per robot, under one key.
QUICK: CacheSlot[dict[Any, Lean]] = CacheSlot("ik.quick")
_QUICK_TABLE = QUICK()

#: Entries each of those tables keeps (a caller sweeping a setting over many values would grow
#: them without end): past it, a table is emptied and fills again.
TABLE_ENTRIES = 64

_BUILDING = threading.Lock()


def default_start(robot: Robot) -> FloatArray:
    """The middle of the joint limits (``ready`` if the robot has it), clipped into them; the
    coordinates of joints with ``nq != nv`` (the ``(cos θ, sin θ)`` pairs of continuous and
    planar joints) at Pinocchio's neutral configuration (the middle of their ±1 bounds would be
    the pair ``(0, 0)``, which names no angle)."""
    if "ready" in robot.configurations:
        q = robot.configuration("ready")
    else:
        lower = np.where(np.isfinite(robot.lower), robot.lower, 0.0)
        upper = np.where(np.isfinite(robot.upper), robot.upper, 0.0)
        q = 0.5 * (lower + upper)
        neutral = pin.neutral(robot.model)
        for joint in list(robot.model.joints)[1:]:
            if joint.nq != joint.nv:
                k = slice(joint.idx_q, joint.idx_q + joint.nq)
                q[k] = neutral[k]
    return np.clip(q, robot.lower, robot.upper)


def lean_solver(
    robot: Robot, frame_id: int, options: FastOptions, seeds: int | None = None
) -> Lean | None:
    """The compiled path of a frame and settings (cached), or ``None`` when it is not used.

    Args:
        robot: The robot.
        frame_id: The frame.
        options: The settings, checked against the limits in force by the caller.
        seeds: Restart seeds per target (:func:`seed_table` of ``options.seed``); default
            ``options.max_restarts``.
    """
    nseeds = options.max_restarts if seeds is None else seeds

    def build() -> Lean | None:
        from manip.ik.fast.targets import target_solver

        seeds = seed_table(robot, options.seed, nseeds)
        solver = target_solver(
            robot.model, frame_id, cache=robot.cache, lower=robot.lower, upper=robot.upper,
            seeds=seeds, position_only=options.position_only, max_iter=options.max_iter,
            tol_position=options.tol_position, tol_orientation=options.tol_orientation,
            backend=options.backend,
        )
        if solver is None:
            return None
        start = default_start(robot)
        start.flags.writeable = False
        frame = robot.model.frames[frame_id].name
        return Lean(solver, options, frame_id, frame, start, current_limits())

    table = robot.cache.get_or_build(_LEAN_TABLE, dict)
    key = (frame_id, options, nseeds)
    try:
        return table[key]
    except KeyError:
        pass
    with _BUILDING:  # one build (and one compilation) at a time
        if key not in table:
            made = build()
            if len(table) >= TABLE_ENTRIES:
                table.clear()
            table[key] = made
        return table[key]


def quick_key(frame: Any, options: dict[str, Any]) -> Any:
    """The :data:`QUICK` table's key of a call's raw arguments, or ``None`` when they cannot be
    one (an unhashable option value). Types are part of the key: ``max_iter=True`` equals
    ``max_iter=1`` but is refused."""
    if not options:
        return (frame,)
    key = (frame, *options.items(), *map(type, options.values()))
    try:
        hash(key)
    except TypeError:
        return None
    return key


def quick_solve(
    robot: Robot, T: Any, frame: Any, q0: Any, options: dict[str, Any]
) -> IKResult | None:
    """:func:`manip.ik.solve` with the fast solver when these arguments (frame, settings) were
    seen and checked before in the same limits, the target is a float64 4×4 array and ``q0``
    is ``None`` or a float64 ``(nq,)`` array: the target is checked in C (the rules of
    :func:`~manip.ik.result.check_target`, whose message is raised when it fails) and solved in
    one call. ``None`` when these conditions do not hold (the caller takes the checked path).
    """
    start = time.perf_counter()
    table = robot.cache.get(_QUICK_TABLE)
    if table is None:
        return None
    try:
        lean = table.get(
            (frame, *options.items(), *map(type, options.values())) if options else (frame,)
        )
    except TypeError:  # an unhashable option value
        return None
    if lean is None or lean.limits is not current_limits():
        return None
    if not (type(T) is np.ndarray and T.dtype == np.float64 and T.shape == (4, 4)):
        return None
    if q0 is None:
        q0 = lean.start
    elif not (type(q0) is np.ndarray and q0.dtype == np.float64 and q0.shape == lean.start.shape):
        return None
    return lean_solve(robot, lean, T, q0, start)


def remember_quick(robot: Robot, key: Any, lean: Lean | None) -> None:
    """Keep ``lean`` under the :data:`QUICK` key of arguments that passed every check in the
    limits in force now (nothing when either is ``None``)."""
    if key is None or lean is None:
        return
    limits = current_limits()
    table = robot.cache.get_or_build(_QUICK_TABLE, dict)
    if len(table) >= TABLE_ENTRIES and key not in table:
        table.clear()
    table[key] = lean if lean.limits is limits else replace(lean, limits=limits)


def solve_targets(
    robot: Robot,
    frame_id: int,
    Ts: FloatArray,
    starts: FloatArray,
    options: FastOptions,
    seeds: int,
) -> list[IKResult] | None:
    """Many checked targets on the compiled path (:func:`manip.ik.solve_batch`): each from its
    start, then from the ``seeds`` starts of :func:`seed_table` in order until one converges,
    all in one call; the kernel's errors are the verification. ``None`` when the compiled
    kernel is not used.

    Args:
        robot: The robot.
        frame_id: The frame.
        Ts: Targets ``(N, 4, 4)``, checked (:func:`~manip.ik.result.check_target` rules).
        starts: ``(nq,)`` for all targets or ``(N, nq)``, finite.
        options: The settings, checked against the limits in force.
        seeds: Restart seeds per target.

    Raises:
        InvalidInput: a target the kernel refuses (the checked path's message).
    """
    begin = time.perf_counter()
    lean = lean_solver(robot, frame_id, options, seeds)
    if lean is None:
        return None
    out = lean.solver.many(Ts, starts)
    if isinstance(out, int):
        i = out // 8
        raise _problem(robot, out, Ts[i], starts if starts.ndim == 1 else starts[i], f"Ts[{i}]")
    n = Ts.shape[0]
    elapsed = (time.perf_counter() - begin) / max(n, 1)
    ok = out.converged.tolist()
    dr = [0.0] * n if options.position_only else out.orientation_error.tolist()
    restarts = out.restarts.tolist()
    frame = lean.frame
    return [
        IKResult(
            q, s, p, r, i, k, elapsed, "fast",
            "converged" if s else f"not reached after {k} restarts", frame,
        )
        for q, s, p, r, i, k in zip(
            out.q, ok, out.position_error.tolist(), dr, out.iterations.tolist(), restarts
        )
    ]


def lean_solve(robot: Robot, lean: Lean, T: FloatArray, q0: FloatArray, start: float) -> IKResult:
    """One target on the compiled path: the start, then the seed table, in one call; when
    that fails and the time budget allows, once more from fresh random starts.

    Raises:
        InvalidInput: the target is not a finite rigid transform (the message of
            :func:`~manip.ik.result.check_target`), or the start is not finite.
    """
    options = lean.options
    code, q, st = lean.solver.one(T, q0)
    if code >= 0:
        raise _problem(robot, code, T, q0)
    converged = lean.solver.CONVERGED
    if st[3] == converged:
        return IKResult(
            q, True, st[0], 0.0 if options.position_only else st[1], int(st[2]), int(st[4]),
            time.perf_counter() - start, "fast", "converged", lean.frame,
        )
    iterations, restarts = int(st[2]), int(st[4])
    if options.max_restarts and time.perf_counter() - start < options.time_budget:
        fresh = random_starts(robot, np.random.default_rng(options.seed + 1), options.max_restarts)
        code, q2, st2 = lean.solver.with_seeds(fresh[1:]).one(T, fresh[0])
        iterations += int(st2[2])
        restarts += 1 + int(st2[4])
        cost = st[0] + (0.0 if options.position_only else st[1])
        if st2[3] == converged or st2[0] + (0.0 if options.position_only else st2[1]) < cost:
            q, st = q2, st2
    success = st[3] == converged
    dp, dr = st[0], 0.0 if options.position_only else st[1]
    reason = "converged" if success else (
        f"not reached from {restarts + 1} starts; closest: position error {dp:.3g} m"
        + ("" if options.position_only else f", orientation error {dr:.3g} rad")
    )
    return IKResult(
        q, bool(success), dp, dr, iterations, restarts, time.perf_counter() - start, "fast",
        reason, lean.frame,
    )


def _problem(
    robot: Robot, code: int, T: FloatArray, q0: FloatArray, name: str = "T"
) -> InvalidInput:
    """The error of a problem code of the compiled call: the checked path's message."""
    problem = code % 8
    if problem in (1, 2):
        check_target(T, name)  # raises the message of the checked path
        return InvalidInput(f"target pose: {name} is not a rigid transform (to {ROTATION_TOL:g})")
    if problem == 3:
        robot.check_q(q0, limits="ignore")
        return InvalidInput("q0 must be finite")
    return InvalidInput("q0 has a (cos θ, sin θ) pair equal to (0, 0)")


def solve_fast(
    robot: Robot,
    T: FloatArray,
    frame_id: int,
    q0: FloatArray,
    options: FastOptions,
) -> IKResult:
    """Solve one target (see the module docstring).

    The start configuration is tried first (it converges for most everyday targets); then
    the ``max_restarts`` starts of :func:`seed_table`, in order, until one converges; when the
    time budget allows, once more from fresh random starts. With the compiled kernel that is
    one call (:func:`lean_solve`); on the numpy backend, grouped :func:`kernel_solve` calls
    checked with Pinocchio (:func:`solve_numpy_path`). The public entry points have checked
    the options against the limits in force (:meth:`FastOptions.check_budget`).
    """
    start = time.perf_counter()
    lean = lean_solver(robot, frame_id, options)
    if lean is not None:
        return lean_solve(robot, lean, np.asarray(T, dtype=np.float64), q0, start)
    return solve_numpy_path(robot, T, frame_id, q0, options, start)


def solve_numpy_path(
    robot: Robot,
    T: FloatArray,
    frame_id: int,
    q0: FloatArray,
    options: FastOptions,
    start: float,
) -> IKResult:
    """:func:`solve_fast` on the numpy backend: grouped :func:`kernel_solve` calls, the best
    rows of each checked with Pinocchio's FK before they are called a solution."""
    frame = robot.model.frames[frame_id].name
    best_q, best_errors = np.asarray(q0, dtype=float).copy(), (math.inf, math.inf)
    best_cost = math.inf
    iterations = restarts = 0
    blocks = [np.asarray(q0, dtype=float)[None, :]]
    if options.max_restarts:
        blocks.append(seed_table(robot, options.seed, options.max_restarts))
    attempt = 0
    while attempt < len(blocks):
        seeds = blocks[attempt]
        targets = np.repeat(T[None, :, :], seeds.shape[0], axis=0)
        groups = np.zeros(seeds.shape[0], dtype=np.int64) if seeds.shape[0] > 1 else None
        out = kernel_solve(robot, frame_id, targets, seeds, options, groups=groups)
        iterations += int(np.sum(out.iterations))
        ran = np.flatnonzero(np.isfinite(out.position_error))
        if attempt:
            restarts += int(ran.max()) + 1 if ran.size else seeds.shape[0]
        cost = out.position_error[ran] + (
            0.0 if options.position_only else out.orientation_error[ran]
        )
        for k in ran[np.argsort(cost)][:2]:  # the best rows (the converged one first)
            q = out.q[k]
            dp, dr = pose_errors(robot, q, T, frame_id)
            c = dp + (0.0 if options.position_only else dr)
            if c < best_cost:
                best_q, best_cost, best_errors = q.copy(), c, (dp, dr)
            ok = dp <= options.tol_position and (
                options.position_only or dr <= options.tol_orientation
            )
            if ok and robot.limit_violation(q) == "":
                return IKResult(
                    q=q.copy(),
                    success=True,
                    position_error=dp,
                    orientation_error=0.0 if options.position_only else dr,
                    iterations=iterations,
                    restarts=restarts,
                    time=time.perf_counter() - start,
                    solver="fast",
                    reason="converged",
                    frame=frame,
                )
        attempt += 1
        if (
            attempt == len(blocks)
            and len(blocks) == 2
            and time.perf_counter() - start < options.time_budget
        ):
            fresh = random_starts(
                robot, np.random.default_rng(options.seed + 1), options.max_restarts
            )
            blocks.append(fresh)
    dp, dr = best_errors
    return IKResult(
        q=best_q,
        success=False,
        position_error=dp,
        orientation_error=0.0 if options.position_only else dr,
        iterations=iterations,
        restarts=restarts,
        time=time.perf_counter() - start,
        solver="fast",
        reason=f"not reached from {restarts + 1} starts; closest: position error {dp:.3g} m"
        + ("" if options.position_only else f", orientation error {dr:.3g} rad"),
        frame=frame,
    )
