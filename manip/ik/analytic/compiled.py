"""The compiled closed forms: built, cached, loaded and verified through the one toolchain
(:func:`manip.codegen.toolchain.compile_cached`), then bound to a robot's plan and to the
compiled forward kinematics of its target frame.

One library serves every robot (:func:`~manip.ik.analytic.c_source.c_source` takes the robot's
numbers at run time), kept in ``$MANIP_CACHE_DIR/ik_analytic``. Before a plan first uses it,
:func:`verify_plan` compares it with the numpy form (:mod:`~manip.ik.analytic.vector`) on the
poses of random configurations: the raw branches, which are valid, and the solutions to
:data:`VERIFY_TOL`. A plan that fails keeps the reason and uses numpy (``backend="auto"``); so
does a plan without a compiler, or whose frame's forward kinematics has no compiled kernel.

The kernel calls the frame's batch FK kernel (:mod:`manip.kinematics.batch`, itself checked
against Pinocchio before first use) through a function pointer, so one call solves, wraps,
checks and deduplicates every branch of every target."""

from __future__ import annotations

import ctypes
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from manip.codegen import toolchain
from manip.codegen.c_emit import ENTRY_SINGLE
from manip.codegen.errors import CompiledBackendError
from manip.ik.analytic.c_source import ABI, ABI_SYMBOL, BRANCHES, SOLVE, c_source
from manip.ik.analytic.plan import AnalyticPlan
from manip.ik.analytic.vector import raw_branches, solve_numpy
from manip.kinematics.batch import evaluator, fk_batch
from manip.model.context import CacheSlot
from manip.model.robot import Robot
from manip.spatial import ROTATION_TOL, FloatArray

__all__ = [
    "KIND",
    "C_FLAGS",
    "WHAT",
    "TARGET_TOL",
    "VERIFY_TOL",
    "Library",
    "CompiledPlan",
    "COMPILED",
    "load_library",
    "verify_library",
    "library",
    "compiled_plan",
    "verify_plan",
    "solve_compiled",
]

#: The cache folder of the library (``toolchain.cache_dir(KIND)``).
KIND = "ik_analytic"
#: Compiler flag sets, tried in order: scalar code, no contraction into fused multiply-adds
#: (wrapping and the checks then round as numpy does).
C_FLAGS: toolchain.FlagSets = (
    ("-O2", "-fno-math-errno", "-ffp-contract=off"),
    ("-O2", "-ffp-contract=off"),
    ("-O2",),
)
#: What is compiled, in the toolchain's messages.
WHAT = "the closed-form IK kernel"
#: The kernel's own target check: slightly stricter than :func:`manip.ik.result.check_target`
#: (a target it refuses is checked again there, which raises or accepts it).
TARGET_TOL = ROTATION_TOL - 1e-12

#: How far the compiled and the numpy forms may differ in :func:`verify_plan` [rad] / [m]: they
#: agree to ≈ 1e-13 at generic targets, to ≈ 1e-9 next to a double root (rounding amplified by
#: 1/√ε); a wrong formula is off by far more.
VERIFY_TOL = 1e-6

_P = ctypes.c_void_p


class Library:
    """The loaded library and its entry points (``solve``, ``branches``)."""

    def __init__(self, lib: ctypes.CDLL, path: Path) -> None:
        self.lib, self.path = lib, path
        self.solve = getattr(lib, SOLVE)
        self.solve.argtypes = [
            _P, _P, ctypes.c_ssize_t, _P, ctypes.c_int, ctypes.c_int, ctypes.c_double, _P, _P,
            ctypes.c_int,
        ]  # fmt: skip
        self.solve.restype = ctypes.c_ssize_t
        self.branches = getattr(lib, BRANCHES)
        self.branches.argtypes = [_P, _P, ctypes.c_ssize_t, _P]
        self.branches.restype = None


def load_library(path: Path) -> Library:
    """The :class:`Library` of a built file.

    Raises:
        toolchain.LoadError: it cannot be loaded, lacks an entry point or has another ABI.
    """
    lib = toolchain.load_ctypes(path, abi_symbol=ABI_SYMBOL, abi=ABI)
    try:
        return Library(lib, path)
    except AttributeError as exc:
        raise toolchain.LoadError(f"cannot load ({exc})") from None


def verify_library(lib: Library) -> str:
    """The target check of a fresh library: a NaN and a reflection are refused (before the
    kernel reads anything else)."""
    for i, T in enumerate((np.full((4, 4), np.nan), np.diag([1.0, 1.0, -1.0, 1.0]))):
        T = np.ascontiguousarray(T)
        got = lib.solve(None, T.ctypes.data, 1, None, 1, 1, TARGET_TOL, None, None, 0)
        if got != -1:
            return f"target check of bad target {i}: {got}, expected -1"
    return ""


def library() -> Library:
    """The verified library (built on first use on a machine, then loaded from the disk cache).

    Raises:
        CompilerNotFound: no C compiler.
        CompilationFailed: it does not build, load or pass its check.
    """
    return toolchain.compile_cached(
        c_source(),
        kind=KIND,
        prefix="analytic",
        flag_sets=C_FLAGS,
        load=load_library,
        verify=verify_library,
        extra=(str(ABI),),
        what=WHAT,
        hint="use backend='numpy'",
    ).value


@dataclass
class CompiledPlan:
    """A plan bound to the library and to its frame's compiled forward kinematics.

    Attributes:
        library: The loaded library.
        packed: The plan's packed constants (kept alive: the kernel reads them).
        packed_address: Their address.
        fk_address: Address of the frame's batch FK entry point.
        fk_library: The FK library (kept loaded while the plan lives).
    """

    library: Library
    packed: FloatArray
    packed_address: int
    fk_address: int
    fk_library: Any


#: The compiled plan of each frame (or why there is none) in ``robot.cache``.
COMPILED: CacheSlot[CompiledPlan | str] = CacheSlot("ik.analytic.compiled")


def compiled_plan(robot: Robot, plan: AnalyticPlan) -> CompiledPlan | str:
    """The :class:`CompiledPlan` of ``plan`` (built and verified on first use), or why there is
    none (no compiler, a failed build or verification)."""
    found = robot.cache.get(COMPILED(plan.frame))
    if found is not None:
        return found
    return robot.cache.get_or_build(COMPILED(plan.frame), lambda: _bind(robot, plan))


def _bind(robot: Robot, plan: AnalyticPlan) -> CompiledPlan | str:
    try:
        lib = library()
        ev = evaluator(robot.model, plan.frame_id, robot.cache)
        if ev.trace is None:
            return f"the frame's forward kinematics is not traced ({ev.unsupported})"
        ev.compiled()
    except CompiledBackendError as exc:
        return str(exc)
    assert ev.library is not None
    try:
        fk_lib = ctypes.CDLL(str(ev.library))
        fk_address = ctypes.cast(getattr(fk_lib, ENTRY_SINGLE), ctypes.c_void_p).value
    except (OSError, AttributeError) as exc:
        return f"cannot bind the forward kinematics ({exc})"
    if not fk_address:
        return "cannot bind the forward kinematics (no address)"
    packed = plan.packed()
    bound = CompiledPlan(lib, packed, packed.ctypes.data, int(fk_address), fk_lib)
    problem = verify_plan(robot, plan, bound)
    return f"{WHAT} disagrees with numpy for {robot.name}: {problem}" if problem else bound


def solve_compiled(
    bound: CompiledPlan, plan: AnalyticPlan, Ts: FloatArray, within_limits: bool, check: bool
) -> tuple[FloatArray, np.ndarray] | int:
    """``(Q, valid)`` of the targets ``Ts`` (C-contiguous ``(N, 4, 4)`` float64), as
    :func:`~manip.ik.analytic.vector.solve_numpy`; with ``check``, the index of the first
    target the kernel's check refuses (:data:`TARGET_TOL`) instead, if there is one."""
    n = Ts.shape[0]
    Q = np.empty((n, plan.branches, plan.nq))
    valid = np.empty((n, plan.branches), dtype=np.uint8)
    got = bound.library.solve(
        bound.packed_address, Ts.ctypes.data, n, bound.fk_address, int(within_limits),
        int(check), TARGET_TOL, Q.ctypes.data, valid.ctypes.data, 0,
    )  # fmt: skip
    if got < 0:
        return -int(got) - 1
    return Q, valid.view(bool)


def verify_plan(robot: Robot, plan: AnalyticPlan, bound: CompiledPlan) -> str:
    """Compare the compiled and the numpy forms of a plan on the poses of 16 random
    configurations (seeded): the same branches exist, the same solutions are valid, all equal
    to :data:`VERIFY_TOL`. ``""`` when they agree, else what differs.

    Exactly singular targets are not used: there the number of branches found depends on
    rounding (a double root found once or as two roots 1e-8 apart), in either form."""
    rng = np.random.default_rng(20265)
    lo = np.where(np.isfinite(plan.lower), plan.lower, -np.pi)
    hi = np.where(np.isfinite(plan.upper), plan.upper, np.pi)
    Q0 = rng.uniform(lo, hi, size=(16, plan.nq))
    Ts = np.ascontiguousarray(fk_batch(robot.model, plan.frame_id, Q0, cache=robot.cache))
    raw = np.empty((len(Ts), plan.branches, plan.nq))
    bound.library.branches(bound.packed_address, Ts.ctypes.data, len(Ts), raw.ctypes.data)
    ref = raw_branches(plan, Ts)
    if not np.array_equal(np.isnan(raw), np.isnan(ref)):
        return "the branches that exist differ"
    if not np.allclose(raw, ref, rtol=0.0, atol=VERIFY_TOL, equal_nan=True):
        return f"branches differ by {np.nanmax(np.abs(raw - ref)):.3g}"
    for within in (True, False):
        got = solve_compiled(bound, plan, Ts, within, True)
        if isinstance(got, int):
            return f"the kernel refused target {got}"
        Q, valid = got
        Qn, valid_n = solve_numpy(robot, plan, Ts, within)
        if not np.array_equal(valid, valid_n):
            return "the valid solutions differ"
        if not np.allclose(Q, Qn, rtol=0.0, atol=VERIFY_TOL, equal_nan=True):
            return f"solutions differ by {np.nanmax(np.abs(Q - Qn)):.3g}"
    return ""
