"""The fast numeric solver: damped least squares with restarts, on the compiled batch kernel.

One target is solved by the batch kernel (:func:`manip.ik.fast.dls_batch`): from the start
configuration alone first; then from ``max_restarts`` random configurations inside the joint
limits, the rows of one group in one call, where the first row that converges stops the others
(the rows after it are never started, so unused restarts cost nothing); once more from fresh
random starts when the time budget allows. Every candidate is checked with Pinocchio's FK before
it is called a solution.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from manip.errors import InvalidInput
from manip.ik.result import TOL_ORIENTATION, TOL_POSITION, IKResult, pose_errors
from manip.model.context import CacheSlot
from manip.model.robot import Robot
from manip.safety import quote, require_count, require_memory
from manip.spatial import FloatArray
from manip.validate import fits, flag, integer, positive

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


def solve_fast(
    robot: Robot,
    T: FloatArray,
    frame_id: int,
    q0: FloatArray,
    options: FastOptions,
) -> IKResult:
    """Solve one target (see the module docstring).

    The start configuration is tried alone first (it converges for most everyday targets); then
    the ``max_restarts`` starts of :func:`seed_table` in one grouped call; when the time budget
    allows, once more from fresh random starts. The public entry points have checked the
    options against the limits in force (:meth:`FastOptions.check_budget`).
    """
    start = time.perf_counter()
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
