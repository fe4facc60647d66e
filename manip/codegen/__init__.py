"""One code generator: one trace of the Pinocchio tree, lowered to numpy, C and CasADi ``SX``,
and one compiler toolchain for every compiled kernel.

* :mod:`~manip.codegen.graph`: the hash-consed, constant-folded expression graph and
  :func:`~manip.codegen.graph.snap` (the one place constants are snapped to 0 or ±1);
* :mod:`~manip.codegen.trace`: joint and frame poses and frame Jacobians of a model as graph
  expressions, joints dispatched on :func:`manip.model.joints.joint_kind`;
* lowerings: :mod:`~manip.codegen.numpy_program` (structure-of-arrays ufunc program),
  :mod:`~manip.codegen.c_emit` (straight-line C and the vectorising batch kernel),
  :mod:`~manip.codegen.casadi_lower` (``SX``);
* :mod:`~manip.codegen.toolchain`: find the compiler, flag sets, build atomically, cache on
  disk and in the process, load, verify before first use; used by
  :mod:`~manip.codegen.batch_kernel` (batch FK and Jacobians) and
  :mod:`~manip.codegen.casadi_compile` (compiled CasADi functions).

The CasADi modules are not imported here (``import manip.codegen.casadi_lower``), so batch FK
does not load CasADi.
"""

from __future__ import annotations

from manip.codegen.errors import CompilationFailed, CompiledBackendError, CompilerNotFound
from manip.codegen.graph import SNAP, Expr, ExprPose, Graph, snap
from manip.codegen.trace import (
    TRACED_FAMILIES,
    KinematicTracer,
    Trace,
    UnsupportedJoint,
    trace_frame,
    traced_kind,
)

__all__ = [
    "CompiledBackendError",
    "CompilerNotFound",
    "CompilationFailed",
    "SNAP",
    "Expr",
    "ExprPose",
    "Graph",
    "snap",
    "TRACED_FAMILIES",
    "KinematicTracer",
    "Trace",
    "UnsupportedJoint",
    "trace_frame",
    "traced_kind",
]
