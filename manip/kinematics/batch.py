"""Batch forward kinematics and Jacobians of one frame at N configurations, no loop per sample.

:func:`fk_batch` evaluates ``oMf = oMi[parent] · frame.placement`` with
``oMi[j] = oMi[parent(j)] · jointPlacement[j] · M_j(q)`` along the joints that support the
frame (``model.supports``), exactly what :func:`pinocchio.forwardKinematics` followed by
:func:`pinocchio.updateFramePlacement` computes, for N configurations at once.

How it works. The chain is traced once per (model, frame) by :mod:`manip.codegen` (the one code
generator): an expression graph whose leaves are the joint coordinates, constants folded and
snapped (:func:`manip.codegen.graph.snap`: coefficients within ``1e-14`` of 0 or ±1, the
``2.2e-16`` left by ``rpy="-1.5708 0 0"`` in a URDF, become 0 or ±1; a pose moves by well
under ``1e-13`` for metre-sized arms). The graph is then run by one of two backends:

* ``"numpy"``: :class:`manip.codegen.numpy_program.NumpyProgram`, structure of arrays, one ufunc
  call per node on chunks of :data:`CHUNK` configurations. ≈ 4 M configurations/s on a 7-joint
  arm, two thirds of it in numpy's ``sin``/``cos``.
* ``"compiled"``: the same graph emitted as C (:mod:`manip.codegen.c_emit`: a block of
  configurations transposed to one array per coordinate, a loop the compiler vectorises with
  glibc's vector ``sin``/``cos``), built by :mod:`manip.codegen.toolchain` (``$CC``, else
  ``cc``, ``gcc`` or ``clang``; flag sets :data:`C_FLAGS` falling back from ``-O3
  -march=native`` with vector math to plain ``-O2``), cached in ``$MANIP_CACHE_DIR/batch_fk``
  (default ``$XDG_CACHE_HOME/manip`` or ``~/.cache/manip``) under a hash of the source, the
  compiler, the flags and the processor, loaded once per process and checked against Pinocchio
  at a few configurations before it is first used (:func:`check_pose_kernel`,
  :func:`check_jacobian_kernel`). Called through :mod:`ctypes`, which releases the GIL. ≈ 40–60
  M Panda poses/s on one core.
* ``"auto"`` (default): compiled when a compiler is there (the first call for a model structure
  on a machine compiles, ≈ 0.1 s), else numpy, or the Pinocchio loop below :data:`SMALL_N`
  configurations. It never raises for a missing or failing compiler, and prints nothing.

Supported joints: the traced families of :data:`manip.codegen.trace.TRACED_FAMILIES`
(revolute about any axis, continuous ``q = (cos θ, sin θ)`` about any axis, prismatic along
any axis, translation, planar ``q = (x, y, cos θ, sin θ)``); as in Pinocchio the ``(cos θ,
sin θ)`` pairs are used as given (not normalised). When another joint (free-flyer, spherical,
composite, mimic, helical, …) supports the frame, every backend falls back to a loop over
:func:`pinocchio.forwardKinematics` and :func:`pinocchio.updateFramePlacement` (still correct,
≈ 1 µs per configuration; :attr:`Evaluator.unsupported` says why), and :func:`jacobian_batch`
to a loop over :func:`pinocchio.computeFrameJacobian`.

Jacobians. :func:`jacobian_batch` returns the poses and the frame's geometric Jacobian in
Pinocchio's ``LOCAL_WORLD_ALIGNED`` convention (rows: linear velocity of the frame origin, then
angular velocity, both in world axes), equal to :func:`pinocchio.computeFrameJacobian`. The
trace carries the ``6·nv`` Jacobian entries after the pose, sharing every sine, cosine and
product, and the kernel writes two arrays (``(N, 4, 4)`` and ``(N, 6, nv)``); pose-only and
pose + Jacobian evaluators are cached separately. Measured (``benchmarks/bench_jacobian.py``,
100 k configurations): ≈ 30 M/s compiled on the PUMA 560, ≈ 14 M/s on the Panda (memory bound:
46 MB of output), numpy ≈ 3 and 2 M/s, a loop over :func:`pinocchio.computeFrameJacobian` ≈ 0.9
M/s. :func:`frame_jacobian_batch` gives the ``WORLD`` and ``LOCAL`` references by vectorised
numpy post-processing (:func:`express_jacobian`).

The model must not be changed after its first :func:`fk_batch` call with a given ``cache``
(Pinocchio's convention: the model is constant, data is scratch): evaluators are cached per
model object, frame and kind (pose, or pose + Jacobian).
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from manip.codegen import toolchain
from manip.codegen.batch_kernel import Kernel, compile_batch_kernel
from manip.codegen.c_emit import C_BLOCK, c_point_statements
from manip.codegen.errors import (
    CompilationFailed,
    CompiledBackendError,
    CompilerNotFound,
    backend_error,
)
from manip.codegen.graph import SNAP
from manip.codegen.jacobian_references import check_reference
from manip.codegen.numpy_program import CHUNK as _NUMPY_CHUNK
from manip.codegen.numpy_program import NumpyProgram
from manip.codegen.reference import (
    check_jacobian_kernel,
    check_pose_kernel,
    disagreement,
    jacobian_loop,
    pose_loop,
)
from manip.codegen.trace import Trace, UnsupportedJoint, trace_frame
from manip.errors import InvalidInput
from manip.model.context import CacheSlot, KernelCache
from manip.spatial import FloatArray

__all__ = [
    "BACKENDS",
    "CHUNK",
    "C_BLOCK",
    "C_FLAGS",
    "SMALL_N",
    "SMALL_N_JACOBIAN",
    "SNAP",
    "CompiledBackendError",
    "CompilerNotFound",
    "CompilationFailed",
    "fk_batch",
    "jacobian_batch",
    "frame_jacobian_batch",
    "express_jacobian",
    "REFERENCES",
    "find_compiler",
    "cache_dir",
    "compiled_available",
    "c_point_statements",
    "EVALUATORS",
    "Evaluator",
    "evaluator",
    "check_frame",
    "check_pose_kernel",
    "check_jacobian_kernel",
    "disagreement",
    "pose_loop",
    "jacobian_loop",
]

#: Valid ``backend`` values of :func:`fk_batch`.
BACKENDS = ("auto", "compiled", "numpy")

#: Configurations per chunk of the numpy backend (8 k doubles = 64 KiB per array); read at
#: each call.
CHUNK = _NUMPY_CHUNK

#: Below this many configurations ``backend="auto"`` without compiled code loops over Pinocchio
#: (≈ 1 µs per configuration; the numpy backend has a fixed cost of ≈ 0.1 ms, one ufunc call per
#: graph node, measured on the Panda to break even at ≈ 90 configurations).
SMALL_N = 96

#: The same for :func:`jacobian_batch`: the loop over :func:`pinocchio.computeFrameJacobian` costs
#: ≈ 1.6 µs per configuration, the numpy program ≈ 70–120 µs per call (PUMA, UR5, Panda); they
#: break even at ≈ 40–75 configurations.
SMALL_N_JACOBIAN = 64

#: Compiler flag sets of the batch kernels, tried in order (:data:`toolchain.VECTOR_FLAGS`).
C_FLAGS = toolchain.VECTOR_FLAGS

#: The C compiler command, or ``None`` (:func:`manip.codegen.toolchain.find_compiler`).
find_compiler = toolchain.find_compiler


def cache_dir() -> Path:
    """Where compiled batch FK libraries are kept: ``$MANIP_CACHE_DIR/batch_fk``.

    ``$MANIP_CACHE_DIR`` defaults to ``$XDG_CACHE_HOME/manip``, else ``~/.cache/manip``.
    """
    return toolchain.cache_dir("batch_fk")


# ---------------------------------------------------------------------- evaluators
_THREAD = threading.local()


@dataclass
class Evaluator:
    """Everything cached for one (model, frame, kind): pose, or pose and Jacobian.

    Attributes:
        model: The Pinocchio model.
        frame_id: The frame.
        trace: The traced chain, or ``None`` when a joint the trace does not support is on it.
        jacobian: Whether the Jacobian is evaluated too.
        unsupported: Why there is no trace (``""`` when there is one).
        program: The numpy program, built on first use.
        kernel: The compiled kernel, loaded on first use.
        kernel_error: Why the compiled kernel cannot be had (remembered), or ``None``.
        library: The compiled library's file.
    """

    model: pin.Model
    frame_id: int
    trace: Trace | None
    jacobian: bool = False
    unsupported: str = ""
    program: NumpyProgram | None = None
    kernel: Kernel | None = None
    kernel_error: str | None = None
    library: Path | None = None

    def outputs(self, n: int) -> list[FloatArray]:
        """Fresh output arrays for ``n`` configurations: ``[T]`` or ``[T, J]``."""
        if self.jacobian:
            return [np.empty((n, 4, 4)), np.empty((n, 6, self.model.nv))]
        return [np.empty((n, 4, 4))]

    def numpy(self) -> NumpyProgram:
        """The numpy program (built on first use; requires a trace)."""
        if self.program is None:
            assert self.trace is not None
            self.program = NumpyProgram(self.trace)
        return self.program

    def compiled(self) -> Kernel:
        """The compiled kernel (requires a trace).

        Raises:
            CompiledBackendError: no compiler, or compilation/verification failed.
        """
        if self.kernel is not None:
            return self.kernel
        if self.kernel_error is not None:
            raise backend_error(self.kernel_error)
        assert self.trace is not None
        model, frame_id, jacobian = self.model, self.frame_id, self.jacobian

        def verify(kernel: Kernel) -> str:  # looked up when called: tests may replace them
            if jacobian:
                return check_jacobian_kernel(kernel, model, frame_id)
            return check_pose_kernel(kernel, model, frame_id)

        what = "the batch Jacobian kernel" if jacobian else "the batch FK kernel"
        try:
            built = compile_batch_kernel(self.trace, verify, flag_sets=C_FLAGS, what=what)
        except CompilationFailed as exc:  # CompilerNotFound is not remembered
            self.kernel_error = str(exc)
            raise
        self.kernel, self.library = built.value, built.path
        return self.kernel

    def loop(self, Q: FloatArray) -> list[FloatArray]:
        """The Pinocchio loop, with a Data per thread."""
        data = getattr(_THREAD, "data", None)
        if data is None or data[0] is not self.model:
            data = _THREAD.data = (self.model, self.model.createData())
        if self.jacobian:
            return list(jacobian_loop(self.model, data[1], self.frame_id, Q))
        return [pose_loop(self.model, data[1], self.frame_id, Q)]

    def run(self, Q: FloatArray, backend: str, small_n: int) -> list[FloatArray]:
        """Evaluate with ``backend`` (already validated); ``auto`` loops below ``small_n``."""
        if self.trace is None:
            return self.loop(Q)
        n = Q.shape[0]
        if backend == "compiled":
            kernel = self.compiled()
        elif backend == "numpy":
            outs = self.outputs(n)
            self.numpy().run(Q, outs, CHUNK)
            return outs
        else:
            try:
                kernel = self.compiled()
            except CompiledBackendError:
                if n < small_n:
                    return self.loop(Q)
                outs = self.outputs(n)
                self.numpy().run(Q, outs, CHUNK)
                return outs
        outs = self.outputs(n)
        if n:
            kernel(Q, outs)
        return outs


#: The :class:`Evaluator` of each (model object, frame, with Jacobian) in ``robot.cache``.
EVALUATORS: CacheSlot[Evaluator] = CacheSlot("kinematics.batch.evaluator")


def evaluator(
    model: pin.Model, frame_id: int, cache: KernelCache, jacobian: bool = False
) -> Evaluator:
    """The :class:`Evaluator` of a frame, cached in ``cache`` (``robot.cache``) per model object,
    frame and kind (``frame_id`` is not checked here: see :func:`check_frame`)."""
    key = EVALUATORS(id(model), frame_id, jacobian)
    ev = cache.get(key)
    if ev is not None and ev.model is model:
        return ev
    try:
        trace, unsupported = trace_frame(model, frame_id, jacobian), ""
    except UnsupportedJoint as exc:
        trace, unsupported = None, str(exc)
    ev = Evaluator(model, frame_id, trace, jacobian, unsupported)
    cache.put(key, ev)
    return ev


def compiled_available(
    model: pin.Model, frame_id: int, *, cache: KernelCache, jacobian: bool = False
) -> bool:
    """Whether :func:`fk_batch` (or, with ``jacobian``, :func:`jacobian_batch`) can use compiled
    code for this frame (compiling it if needed).

    Args:
        model: The Pinocchio model.
        frame_id: Index in ``model.frames``.
        cache: The per-process kernel cache (``robot.cache``, or a fresh :class:`KernelCache`).
        jacobian: Ask about the pose + Jacobian kernel instead of the pose kernel.
    """
    ev = evaluator(model, check_frame(model, frame_id), cache, jacobian)
    if ev.trace is None:
        return False
    try:
        ev.compiled()
    except CompiledBackendError:
        return False
    return True


def check_frame(model: pin.Model, frame_id: Any) -> int:
    """``frame_id`` as an int index of ``model.frames``.

    Raises:
        InvalidInput: not an integer, or out of range.
    """
    if isinstance(frame_id, (bool, np.bool_)) or not isinstance(frame_id, (int, np.integer)):
        raise InvalidInput(f"frame_id must be an integer index, got {frame_id!r}")
    if not 0 <= int(frame_id) < len(model.frames):
        raise InvalidInput(
            f"frame_id {frame_id} out of range (the model has {len(model.frames)} frames)"
        )
    return int(frame_id)


def _check_inputs(model: pin.Model, frame_id: Any, Q: Any, backend: str) -> tuple[int, FloatArray]:
    if backend not in BACKENDS:
        raise InvalidInput(f"unknown batch FK backend {backend!r} (valid: {', '.join(BACKENDS)})")
    frame_id = check_frame(model, frame_id)
    try:
        Q = np.ascontiguousarray(Q, dtype=np.float64)
    except (TypeError, ValueError):
        raise InvalidInput(f"Q must be an (N, {model.nq}) array of numbers") from None
    if Q.ndim != 2 or Q.shape[1] != model.nq:
        raise InvalidInput(f"Q must have shape (N, {model.nq}), got {Q.shape}")
    return frame_id, Q


# ---------------------------------------------------------------------- public API
def fk_batch(
    model: pin.Model,
    frame_id: int,
    Q: FloatArray,
    *,
    cache: KernelCache,
    backend: str = "auto",
) -> FloatArray:
    """Pose of one frame in the world frame at N configurations.

    Equal to :func:`pinocchio.forwardKinematics` + :func:`pinocchio.updateFramePlacement` per row
    (to ≈ 1e-15 for metre-sized arms) without a Python loop per configuration.

    Args:
        model: The Pinocchio model (not modified; must not change between calls that share
            ``cache``).
        frame_id: Index of the frame in ``model.frames``.
        Q: Configurations, shape ``(N, nq)`` [rad] / [m] (``(cos θ, sin θ)`` pairs for continuous
            and planar joints, used as given). Non-finite values are not rejected here (they
            propagate to the result); :func:`manip.kinematics.fk_batch` validates them.
        cache: The per-process kernel cache (``robot.cache``) that holds the traced chain, the
            numpy program and the loaded compiled kernel for this model and frame.
        backend: ``"compiled"`` (generated C, see the module docs), ``"numpy"`` (vectorised
            numpy) or ``"auto"``: compiled code when a C compiler is available (the first call
            per model structure and machine compiles, ≈ 0.1–0.5 s; later processes load the cached
            library), else numpy, or the Pinocchio loop when ``N < SMALL_N``. Frames behind an
            unsupported joint type always use the Pinocchio loop.

    Returns:
        ``T_world_frame`` for each configuration, shape ``(N, 4, 4)`` [m].

    Raises:
        InvalidInput: unknown backend (the valid ones are named), bad ``frame_id`` or ``Q`` shape.
        CompilerNotFound: ``backend="compiled"`` and no C compiler.
        CompilationFailed: ``backend="compiled"`` and the generated code does not build.
    """
    frame_id, Q = _check_inputs(model, frame_id, Q, backend)
    return evaluator(model, frame_id, cache).run(Q, backend, SMALL_N)[0]


def jacobian_batch(
    model: pin.Model,
    frame_id: int,
    Q: FloatArray,
    *,
    cache: KernelCache,
    backend: str = "auto",
) -> tuple[FloatArray, FloatArray]:
    """Pose and geometric Jacobian of one frame at N configurations (LOCAL_WORLD_ALIGNED).

    ``J[n] @ v`` is the frame's spatial velocity at configuration ``Q[n]`` and joint velocity
    ``v``: rows 0–2 the linear velocity of the frame origin, rows 3–5 the angular velocity, both
    in world axes. Equal to :func:`pinocchio.computeFrameJacobian` with
    ``pin.LOCAL_WORLD_ALIGNED`` per row (to ≈ 1e-15 for metre-sized arms) without a Python loop
    per configuration; the pose is :func:`fk_batch`'s. Columns of joints that do not support the
    frame are exactly 0. :func:`frame_jacobian_batch` gives the other reference frames.

    Args:
        model: The Pinocchio model (not modified; must not change between calls that share
            ``cache``).
        frame_id: Index of the frame in ``model.frames``.
        Q: Configurations, shape ``(N, nq)`` [rad] / [m] (as in :func:`fk_batch`).
        cache: The per-process kernel cache (``robot.cache``); the pose + Jacobian evaluator is
            cached next to :func:`fk_batch`'s pose evaluator.
        backend: As in :func:`fk_batch` (``"auto"`` falls back to the Pinocchio loop below
            :data:`SMALL_N_JACOBIAN` configurations when there is no compiled code). Frames
            behind an unsupported joint type use a loop over
            :func:`pinocchio.computeFrameJacobian`.

    Returns:
        ``(T, J)``: ``T`` the poses ``T_world_frame``, shape ``(N, 4, 4)`` [m]; ``J`` the
        Jacobians, shape ``(N, 6, nv)``, linear rows [m/s] / [rad/s] (revolute columns) or
        [m/s] / [m/s] (prismatic), angular rows [rad/s] / [rad/s] (0 for prismatic columns).
        The column of joint velocity ``k`` is ``J[:, :, k]`` (``model.joints[j].idx_v``).

    Raises:
        InvalidInput: unknown backend (the valid ones are named), bad ``frame_id`` or ``Q`` shape.
        CompilerNotFound: ``backend="compiled"`` and no C compiler.
        CompilationFailed: ``backend="compiled"`` and the generated code does not build.
    """
    frame_id, Q = _check_inputs(model, frame_id, Q, backend)
    T, J = evaluator(model, frame_id, cache, jacobian=True).run(Q, backend, SMALL_N_JACOBIAN)
    return T, J


#: Valid ``reference`` values of :func:`frame_jacobian_batch` (Pinocchio's names in brackets):
#: ``"aligned"`` (LOCAL_WORLD_ALIGNED), ``"world"`` (WORLD), ``"local"`` (LOCAL).
REFERENCES = ("aligned", "world", "local")


def express_jacobian(T: FloatArray, J: FloatArray, reference: str) -> FloatArray:
    """Re-express LOCAL_WORLD_ALIGNED frame Jacobians in another reference frame.

    ``"world"`` (Pinocchio's WORLD): the linear rows become the velocity of the point of the
    moving body at the world origin, ``v_world = v_aligned + p_f × ω``; the angular rows are
    unchanged. ``"local"`` (Pinocchio's LOCAL): both parts rotated into the frame's axes,
    ``R_fᵀ v`` and ``R_fᵀ ω``. ``"aligned"`` returns ``J`` itself.

    Args:
        T: Frame poses ``T_world_frame``, shape ``(N, 4, 4)`` [m].
        J: LOCAL_WORLD_ALIGNED Jacobians, shape ``(N, 6, nv)``.
        reference: ``"aligned"``, ``"world"``, ``"local"`` or a :class:`pinocchio.ReferenceFrame`.

    Returns:
        The Jacobians in ``reference``, shape ``(N, 6, nv)`` (a new array unless ``"aligned"``).

    Raises:
        InvalidInput: unknown reference or mismatched shapes.
    """
    reference = check_reference(reference)
    T, J = np.asarray(T, dtype=np.float64), np.asarray(J, dtype=np.float64)
    if T.ndim != 3 or T.shape[1:] != (4, 4) or J.ndim != 3 or J.shape[:2] != (T.shape[0], 6):
        raise InvalidInput(f"T must be (N, 4, 4) and J (N, 6, nv); got {T.shape} and {J.shape}")
    if reference == "aligned":
        return J
    n, nv = J.shape[0], J.shape[2]
    if reference == "world":  # measured fastest of einsum, skew-matrix matmul and ufuncs
        out = J.copy()
        moment = np.einsum("ijk,nj,nkv->niv", _LEVI_CIVITA, T[:, :3, 3], J[:, 3:], optimize=True)
        out[:, :3] += moment  # p_f × ω
        return out
    # Both halves in one batched matmul: (N, 1, 3, 3)ᵀ @ (N, 2, 3, nv).
    Rt = T[:, None, :3, :3].transpose(0, 1, 3, 2)
    out = np.empty((n, 6, nv))
    np.matmul(Rt, J.reshape(n, 2, 3, nv), out=out.reshape(n, 2, 3, nv))
    return out


_LEVI_CIVITA = np.zeros((3, 3, 3))
for _i in range(3):
    _LEVI_CIVITA[_i, (_i + 1) % 3, (_i + 2) % 3] = 1.0
    _LEVI_CIVITA[_i, (_i + 2) % 3, (_i + 1) % 3] = -1.0


def frame_jacobian_batch(
    model: pin.Model,
    frame_id: int,
    Q: FloatArray,
    *,
    cache: KernelCache,
    reference: str = "aligned",
    backend: str = "auto",
) -> tuple[FloatArray, FloatArray]:
    """:func:`jacobian_batch` in a chosen reference frame.

    Equal to :func:`pinocchio.computeFrameJacobian` with the matching
    :class:`pinocchio.ReferenceFrame` per row; the change of reference is vectorised numpy
    (:func:`express_jacobian`).

    Args:
        model: The Pinocchio model.
        frame_id: Index of the frame in ``model.frames``.
        Q: Configurations, shape ``(N, nq)`` [rad] / [m].
        cache: The per-process kernel cache (``robot.cache``, or a fresh :class:`KernelCache`).
        reference: ``"aligned"`` (LOCAL_WORLD_ALIGNED, default), ``"world"`` (WORLD: linear
            rows are the velocity of the body point at the world origin) or ``"local"`` (LOCAL:
            both parts in the frame's axes); a :class:`pinocchio.ReferenceFrame` also works.
        backend: As in :func:`jacobian_batch`.

    Returns:
        ``(T, J)``: poses ``(N, 4, 4)`` [m] and Jacobians ``(N, 6, nv)`` in ``reference``.

    Raises:
        InvalidInput: unknown reference or backend, bad ``frame_id`` or ``Q`` shape.
        CompilerNotFound: ``backend="compiled"`` and no C compiler.
        CompilationFailed: ``backend="compiled"`` and the generated code does not build.
    """
    reference = check_reference(reference)
    T, J = jacobian_batch(model, frame_id, Q, cache=cache, backend=backend)
    return T, express_jacobian(T, J, reference)
