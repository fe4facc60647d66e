"""CasADi mirror of a Pinocchio model: symbolic forward kinematics, Jacobians, IK pieces and
inverse dynamics.

PyPI's ``pin`` has no ``pinocchio.casadi``, so the mirror is built here from the Pinocchio model
itself (joint placements, joint types, frames), never from a D-H table: it works for any URDF.
:func:`mirror` returns a :class:`SymbolicModel` whose ``q`` is a CasADi ``SX`` symbol of length
``nq``; every pose, Jacobian and error vector is an ``SX`` expression of ``q``, ready for an IPOPT
NLP (user constraints are more expressions of the same ``q``), a ``casadi.Function``, or code
generation.

* :mod:`~manip.symbolic.symbolic_model`: :class:`SymbolicModel` (poses, frame Jacobians in
  three references, pose errors, ``q ⊕ v``, the Function builders) and :func:`mirror`; its
  kinematics are :mod:`manip.codegen`'s trace lowered by :mod:`manip.codegen.casadi_lower`;
* :mod:`~manip.symbolic.rnea`: recursive Newton–Euler in ``SX`` (torques, gravity, mass
  matrix, forward dynamics);
* :mod:`~manip.symbolic.se3`: ``skew``/``vee``, ``log3``, rotation and pose errors, the inverse
  left Jacobian of SO(3);
* :mod:`~manip.symbolic.configuration`: ``integrate``/``difference`` joint by joint;
* :mod:`~manip.symbolic.backends`: interpreted or compiled Functions (:func:`compiled`, through
  :mod:`manip.codegen.casadi_compile` and the one toolchain :mod:`manip.codegen.toolchain`);
* :mod:`~manip.symbolic.numeric_call`: :func:`numeric`, numpy in and out with minimal overhead;
* :mod:`~manip.symbolic.values`: the conversions at the boundary (numbers in, numpy out).

For numbers at one configuration use Pinocchio (about 1 µs per call from Python); the mirror is
for NLPs and generated code, where its compiled evaluation is what a C loop over samples costs
(measurements in benchmarks/README.md).
"""

from __future__ import annotations

from manip.codegen.errors import CompilationFailed, CompilerNotFound
from manip.codegen.graph import SNAP
from manip.codegen.trace import UnsupportedJoint
from manip.symbolic.backends import BACKENDS, C_FLAGS, cache_dir, compiled, compiler_available
from manip.symbolic.numeric_call import NumericFunction, numeric
from manip.symbolic.se3 import (
    left_jacobian_inverse,
    log3,
    pose_error,
    rotation_error,
    skew,
    vee,
)
from manip.symbolic.symbolic_model import REFERENCES, Frame, SymbolicModel, mirror
from manip.symbolic.values import CasadiExpr

__all__ = [
    "BACKENDS",
    "REFERENCES",
    "SNAP",
    "CasadiExpr",
    "Frame",
    "SymbolicModel",
    "mirror",
    "log3",
    "skew",
    "vee",
    "rotation_error",
    "pose_error",
    "left_jacobian_inverse",
    "compiled",
    "numeric",
    "NumericFunction",
    "compiler_available",
    "cache_dir",
    "C_FLAGS",
    "CompilerNotFound",
    "CompilationFailed",
    "UnsupportedJoint",
]
