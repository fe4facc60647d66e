"""Every closed-form solution of a target pose: the frame offsets undone, every branch of the
structure's closed form, wrapped into the limits, verified by the model's forward kinematics and
deduplicated, in one call of the compiled kernel (:mod:`~manip.ik.analytic.compiled`), or
vectorised in numpy without a compiler (:mod:`~manip.ik.analytic.vector`)."""

from __future__ import annotations

import threading

import numpy as np
from numpy.typing import ArrayLike

from manip.codegen.errors import backend_error
from manip.errors import InvalidInput
from manip.ik.analytic.branches import ORIENTATION_TOL, POSITION_TOL
from manip.ik.analytic.compiled import TARGET_TOL, CompiledPlan, compiled_plan
from manip.ik.analytic.plan import MAX_NQ, AnalyticPlan, analytic_plan
from manip.ik.analytic.vector import solve_numpy
from manip.ik.result import check_target
from manip.model.context import CacheSlot
from manip.model.robot import Robot
from manip.safety import quote
from manip.spatial import FloatArray

__all__ = [
    "POSITION_TOL",
    "ORIENTATION_TOL",
    "BACKENDS",
    "analytic_solutions",
    "resolve",
]

#: Valid ``backend`` values: ``"auto"`` (compiled when a C compiler is there and the kernel
#: passed its check, else numpy), ``"compiled"``, ``"numpy"``.
BACKENDS = ("auto", "compiled", "numpy")

#: The plan of a requested frame with its compiled form (or why there is none).
_RESOLVED: CacheSlot[tuple[AnalyticPlan, CompiledPlan | str]] = CacheSlot("ik.analytic.resolved")


def resolve(
    robot: Robot, frame: str | None, backend: str
) -> tuple[AnalyticPlan, CompiledPlan | None]:
    """The plan of ``frame`` and the compiled form ``backend`` asks for (``None``: numpy).

    Raises:
        InvalidInput: unknown backend; the robot or frame has no closed form.
        FrameNotFound: unknown frame.
        CompilerNotFound, CompilationFailed: ``backend="compiled"`` without a working kernel.
    """
    if backend not in BACKENDS:
        raise InvalidInput(f"unknown backend {quote(backend)} (valid: {', '.join(BACKENDS)})")
    key = _RESOLVED(frame)
    found = robot.cache.get(key)
    if found is None:
        plan = analytic_plan(robot, frame)
        found = robot.cache.get_or_build(key, lambda: (plan, compiled_plan(robot, plan)))
    plan, bound = found
    if backend == "numpy":
        return plan, None
    if isinstance(bound, str):
        if backend == "compiled":
            raise backend_error(bound)
        return plan, None
    return plan, bound


class _Buffers:
    """One thread's input and output arrays of single-target calls, with their addresses."""

    def __init__(self) -> None:
        self.T = np.empty((4, 4))
        self.Q = np.empty(8 * MAX_NQ)
        self.valid = np.empty(8, dtype=np.uint8)
        self.T_address = self.T.ctypes.data
        self.Q_address = self.Q.ctypes.data
        self.valid_address = self.valid.ctypes.data


_LOCAL = threading.local()


def _buffers() -> _Buffers:
    buffers = getattr(_LOCAL, "buffers", None)
    if buffers is None:
        buffers = _LOCAL.buffers = _Buffers()
    return buffers


# ---------------------------------------------------------------------- public entry point
def analytic_solutions(
    robot: Robot,
    T: ArrayLike,
    *,
    frame: str | None = None,
    within_limits: bool = True,
    backend: str = "auto",
) -> list[FloatArray]:
    """Every closed-form configuration whose forward kinematics equals the target pose.

    Args:
        robot: A robot built from a D-H table whose structure has a closed form
            (:func:`supports_analytic`).
        T: Target pose ``^B_F T`` of ``frame`` in the base frame (4×4, translation [m]).
        frame: The target frame, fixed to the last link (default: the tool frame).
        within_limits: Drop solutions outside the joint limits.
        backend: ``"auto"`` (the compiled kernel when a C compiler is available; the first call
            for a robot and frame binds and checks it, ≈ 30 ms, the first on a machine builds
            it, ≈ 1 s), ``"compiled"`` or ``"numpy"``; the solutions are the same.

    Returns:
        Distinct configurations (each of length ``robot.nq``) [rad] / [m], each verified by the
        model's forward kinematics (the frame's batch FK kernel, itself checked against
        Pinocchio) to :data:`POSITION_TOL` and :data:`ORIENTATION_TOL` (the planar 2R: position
        only). Empty when the target is out of reach. Order: joint 3's roots, then θ2's, then
        the wrist flip (the branch slots of :func:`analytic_solutions_batch`; roots of a
        polynomial, the general quartic's and a prismatic joint 3's, ascending).

    Raises:
        InvalidInput: a malformed ``T`` (not 4×4, not finite, not a rigid transform), a robot or
            frame without a closed form (the message says why), an unknown backend.
        FrameNotFound: unknown frame.
        CompilerNotFound, CompilationFailed: ``backend="compiled"`` without a working kernel.
    """
    found = robot.cache.get(_RESOLVED(frame)) if backend == "auto" else None
    bound = found[1] if found is not None else None
    if isinstance(bound, CompiledPlan) and found is not None:
        plan = found[0]
    else:
        T = check_target(T)  # the target first, then the robot and frame
        plan, bound = resolve(robot, frame, backend)
        if bound is None:
            Q, valid = solve_numpy(robot, plan, T[None], within_limits)
            return list(Q[0][valid[0]])
    buffers = _buffers()
    if type(T) is np.ndarray and T.dtype == np.float64 and T.shape == (4, 4):
        buffers.T[...] = T
    else:
        T = check_target(T)
        buffers.T[...] = T
    solve = bound.library.solve
    args = (bound.packed_address, buffers.T_address, 1, bound.fk_address, int(within_limits))
    out = (buffers.Q_address, buffers.valid_address, 1)
    k = solve(*args, 1, TARGET_TOL, *out)
    if k < 0:
        check_target(T)  # raises; else the kernel's stricter check refused a valid target
        k = solve(*args, 0, TARGET_TOL, *out)
    nq = plan.nq
    return list(buffers.Q[: k * nq].reshape(k, nq).copy())
