"""CasADi mirror of a Pinocchio model: symbolic forward kinematics, Jacobians and IK pieces.

PyPI's ``pin`` has no ``pinocchio.casadi``, so the mirror is built here from the Pinocchio model
itself (joint placements, joint types, frames), never from a D-H table: it works for any URDF.
:func:`mirror` returns a :class:`SymbolicModel` whose ``q`` is a CasADi ``SX`` symbol of length
``nq``; every pose, Jacobian and error vector is an ``SX`` expression of ``q``, ready for an IPOPT
NLP (user constraints are more expressions of the same ``q``), a ``casadi.Function``, or code
generation.

Kinematics. ``oMi[j] = oMi[parent(j)] · jointPlacement[j] · M_j(q)`` and ``oMf = oMi[parent] ·
frame.placement``, exactly what :func:`pinocchio.forwardKinematics` and
:func:`pinocchio.updateFramePlacement` compute. The poses, the local joint frames and the frame
Jacobians are not built here: they are :mod:`manip.codegen`'s trace of the model (the same
expressions batch FK runs in numpy and C), lowered to ``SX`` by
:mod:`manip.codegen.casadi_lower`. So constants are folded in one place: the coefficients of
the placements within ``1e-14`` of 0 or ±1 are snapped (the ``2.2e-16`` of ``rpy="-1.5708 0
0"``), zeros are structural (no operation at all) and unit factors cost nothing, so the
expressions stay small (the Panda's tool pose is 174 CasADi instructions, pose + Jacobian 292).
What stays here is what the trace does not model: RNEA (spatial algebra on the traced local
frames), the configuration-space operations and the Lie-group helpers (``log3``, errors).

Jacobians. :meth:`SymbolicModel.frame_jacobian` is the geometric Jacobian built from the joint
axes, in Pinocchio's conventions (rows: linear, then angular): ``"aligned"``
(``LOCAL_WORLD_ALIGNED``; revolute column ``[ω × (p_f − p_j); ω]``, ``ω = R_j a``), ``"world"``
(``WORLD``; ``[p_j × ω; ω]``) and ``"local"`` (``LOCAL``; the aligned one in the frame's axes).
It is *not* ``casadi.jacobian(position, q)`` when a joint has ``nq ≠ nv`` (continuous joints
and the planar base carry ``(cos θ, sin θ)`` pairs): it is the derivative with respect to the
tangent ``v`` at ``q ⊕ v``, ``v = 0`` (:meth:`SymbolicModel.integrate`).

Dynamics. :meth:`SymbolicModel.rnea` is the recursive Newton–Euler algorithm of
:func:`pinocchio.rnea` on the same joint kinematics: the joint frames ``liMi = jointPlacement ·
M_j(q)``, velocities and accelerations propagated outwards in each joint's frame (the base
accelerating at ``−gravity``, ``a_i = iXλ a_λ + S q̈ + v_i × S q̇``; every supported joint has a
constant motion subspace ``S`` in its own frame, so no bias term ``c_J``), body forces
``f_i = I_i a_i + v_i ×* I_i v_i − f_ext,i`` from the model's ``inertias`` (bodies merged per
joint, as Pinocchio keeps them), and ``τ_i = S_iᵀ f_i`` gathered inwards, plus the rotor inertias
``model.armature ⊙ a`` as Pinocchio adds them. It takes ``SX`` (or ``MX``) symbols for ``q, v, a``
and gravity, so torque limits go straight into an NLP, and numbers;
:meth:`~SymbolicModel.rnea_function` is the ``casadi.Function`` ``(q, v, a) → τ``.
:meth:`~SymbolicModel.gravity_torque` (``v = a = 0`` folded away),
:meth:`~SymbolicModel.mass_matrix` (``∂τ/∂a``, exact since τ is linear in ``a``) and
:meth:`~SymbolicModel.forward_dynamics` (``M⁻¹ (τ − rnea(q, v, 0))``) build on it. Tested against
Pinocchio to 1e-10 (the largest deviation seen: 8.5e-14 N·m on the built-in arms, 2.3e-12 on a
hand-built model of every joint family with random inertias and external forces). A payload is a
changed model: :func:`manip.dynamics.with_payload` adds its inertia to the tool's body, and the
mirror of that Robot carries it. The Panda's RNEA (example-robot-data's inertias) is 1,132 CasADi
instructions (the catalog Panda's 753, its gravity torque 200, the PUMA's RNEA 627); building it
takes ≈ 30 ms and compiling it 0.15–0.18 s.

Supported joints: the traced families (:data:`manip.codegen.trace.TRACED_FAMILIES`, read
from :func:`manip.model.joints.joint_kind`): revolute about X/Y/Z and any axis, continuous
revolute about any axis (``q = (cos θ, sin θ)``), prismatic along X/Y/Z and any axis,
translation and planar (``q = (x, y, cos θ, sin θ)``, ``v = (vx, vy, ω)`` in the joint's moving
frame). As in Pinocchio, ``(cos θ, sin θ)`` pairs are used as given (not normalised). Another
joint type (free-flyer, spherical, helical, universal, composite, mimic, …) raises
:class:`~manip.codegen.trace.UnsupportedJoint` (an :class:`~manip.errors.InvalidInput`) naming
the joint and its type as soon as an expression needs it (a frame on another branch is fine).

Compiled evaluation. :func:`compiled` turns any ``casadi.Function`` into one backed by C that
CasADi generates (``CodeGenerator``), built by manip's one toolchain
(:mod:`manip.codegen.toolchain`: ``$CC``, ``cc``, ``gcc``, ``clang``) and loaded with
``casadi.external`` (:mod:`manip.codegen.casadi_compile`); the library is cached on disk in
``$MANIP_CACHE_DIR/symbolic`` under a hash of the generated source, the compiler, the flags and
the processor, and in the process by the same hash, and checked against the interpreted
function at a random input before it is used. Without a compiler (or when the code does not
build) the interpreted ``SX`` function is returned silently; ``required=True``
(``backend="compiled"`` of the builders) raises :class:`~manip.codegen.errors.CompilerNotFound`
or :class:`~manip.codegen.errors.CompilationFailed` instead.
A compiled function evaluates numbers only: an NLP wants the ``SX`` expressions (CasADi
differentiates them) and can be code-generated as a whole.

Measured on the Panda (``manip.load("panda")``, tool frame; one core of a 2-core Xeon, gcc 12,
CasADi 3.8; medians, µs per call from Python with a numpy ``q``). "casadi call": ``f(q)`` on the
``casadi.Function``; "numeric": through :func:`numeric` (``copy=False``); "raw": the evaluation
alone (``Function.buffer`` with the arguments in place), i.e. the cost inside a C loop:

==========================================  ==========================  ==========================
function                                    interpreted (CasADi's VM)   compiled (gcc -O3)
                                            call / numeric / raw        call / numeric / raw
==========================================  ==========================  ==========================
``fk_function`` (q → 4×4)                   15.9 / 1.4 / 0.40           15.3 / 1.1 / 0.10
``jacobian_function`` (q → 4×4, 6×7)        16.6 / 1.7 / 0.60           16.3 / 1.2 / 0.12
``ik_step_function`` (one damped GN step)   32 / 5.0 / 2.9              29 / 2.3 / 0.44
``ik_step_function().mapaccum(25)``         139 / 79 / 78               66 / 12.6 / 9.8
``rnea_function`` (q, v, a → τ)             37 / 3.5 / 1.27             35 / 2.2 / 0.16
``gravity_function`` (q → τ_g)              16.1 / 1.5 / 0.42           15.8 / 1.2 / 0.12
==========================================  ==========================  ==========================

For comparison, Pinocchio from Python: ``forwardKinematics`` + ``updateFramePlacement`` 0.51 µs,
``computeFrameJacobian`` + the frame placement 0.84 µs, ``rnea`` 1.1 µs,
``computeGeneralizedGravity`` 0.8 µs: for numbers use Pinocchio; the RNEA mirror is for NLPs and
generated code (its compiled evaluation, 0.16 µs, is what a C loop over samples costs). A plain
``casadi.Function`` call is dominated by converting numpy arguments (≈ 15 µs whatever is inside,
≈ 35 µs with three arguments): use :func:`numeric` for numbers. Compiled code is 4–8× faster than
the interpreter per evaluation, which matters when a call holds many evaluations (25 unrolled
Gauss–Newton steps: 9.8 µs compiled, 0.39 µs per step, against 78 µs). Compiling takes 0.08 s (pose,
pose + Jacobian), 0.22 s (one IK step) and 0.57 s (25 unrolled steps) once per machine; a cached
library loads in ≈ 2 ms. Building the mirror and these functions takes ≈ 10 ms.
"""

from __future__ import annotations

import re
import threading
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import pinocchio as pin

from manip.codegen import casadi_compile, toolchain
from manip.codegen.casadi_lower import CasadiLowering, SXPose
from manip.codegen.errors import CompilationFailed, CompilerNotFound
from manip.codegen.graph import SNAP, snap
from manip.codegen.trace import KinematicTracer, UnsupportedJoint, traced_kind
from manip.errors import FrameNotFound, InvalidInput
from manip.model.joints import JointKind
from manip.spatial import FloatArray

__all__ = [
    "BACKENDS",
    "REFERENCES",
    "SNAP",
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

#: Valid ``backend`` values of the Function builders: ``"interpreted"`` (the ``SX`` function,
#: CasADi's virtual machine), ``"compiled"`` (generated C; raises without a compiler) and
#: ``"auto"`` (compiled when possible, else interpreted, silently).
BACKENDS = ("interpreted", "compiled", "auto")

#: Valid ``reference`` values of the Jacobians (Pinocchio's names in brackets): ``"aligned"``
#: (LOCAL_WORLD_ALIGNED), ``"world"`` (WORLD), ``"local"`` (LOCAL).
REFERENCES = ("aligned", "world", "local")

#: A CasADi matrix expression (``SX`` or ``MX``) or a numeric one (``DM``).
CasadiExpr = ca.SX | ca.MX | ca.DM

#: A frame, by name or by index in ``model.frames``.
Frame = str | int

_PIN_REFERENCES = {
    pin.ReferenceFrame.LOCAL_WORLD_ALIGNED: "aligned",
    pin.ReferenceFrame.WORLD: "world",
    pin.ReferenceFrame.LOCAL: "local",
}



# ---------------------------------------------------------------------- small helpers
def _constant(values: FloatArray) -> ca.SX:
    """A constant ``SX`` matrix with snapped coefficients and structural zeros."""
    snapped = np.vectorize(snap, otypes=[float])(np.asarray(values, dtype=float))
    return ca.SX(ca.sparsify(ca.DM(snapped)))


def _is_symbolic(x: Any) -> bool:
    return isinstance(x, (ca.SX, ca.MX))


def _as_casadi(x: Any, what: str) -> CasadiExpr:
    if isinstance(x, (ca.SX, ca.MX, ca.DM)):
        return x
    try:
        arr = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput(f"{what}: expected a CasADi expression or numbers, got {x!r}") from None
    return ca.DM(arr)


def _numeric_out(result: Any, numeric: bool) -> Any:
    """A result as numpy when the inputs were numbers (``DM``/array-like), else unchanged."""
    if numeric and isinstance(result, ca.DM):
        out = np.array(result.full())
        return out.reshape(-1) if out.shape[1] == 1 else out
    return result


def _check_reference(reference: Any) -> str:
    if isinstance(reference, pin.ReferenceFrame):
        return _PIN_REFERENCES[reference]
    if isinstance(reference, str) and reference in REFERENCES:
        return reference
    raise InvalidInput(
        f"unknown Jacobian reference {reference!r} (valid: {', '.join(REFERENCES)}, "
        "or a pinocchio.ReferenceFrame)"
    )


def _check_backend(backend: Any) -> str:
    if isinstance(backend, str) and backend in BACKENDS:
        return backend
    raise InvalidInput(f"unknown backend {backend!r} (valid: {', '.join(BACKENDS)})")


def _c_name(text: str) -> str:
    """A valid C identifier made of ``text``."""
    name = re.sub(r"\W", "_", text, flags=re.ASCII)
    return name if re.match(r"[A-Za-z]", name) else "f_" + name


# ---------------------------------------------------------------------- rotations
def skew(w: CasadiExpr) -> CasadiExpr:
    """The cross-product matrix ``[w]×`` of a 3-vector (``skew(a) @ b == a × b``)."""
    w = _as_casadi(w, "w")
    if w.numel() != 3:
        raise InvalidInput(f"skew: expected a 3-vector, got shape {w.shape}")
    S = type(w)(3, 3)
    S[0, 1], S[0, 2] = -w[2], w[1]
    S[1, 0], S[1, 2] = w[2], -w[0]
    S[2, 0], S[2, 1] = -w[1], w[0]
    return S


def vee(M: CasadiExpr) -> CasadiExpr:
    """The vector ``w`` of a skew-symmetric 3×3 matrix ``[w]×`` (antisymmetric part used)."""
    M = _as_casadi(M, "M")
    if M.shape != (3, 3):
        raise InvalidInput(f"vee: expected a 3×3 matrix, got shape {M.shape}")
    return 0.5 * ca.vertcat(M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1])


def log3(R: Any) -> Any:
    """The rotation vector ``θ a`` of a rotation matrix (the inverse of ``exp3``), θ ∈ [0, π].

    Robust everywhere: near 0 a series in ``sin² θ`` (no ``0/0``), in the middle ``θ/sin θ ·
    vee(R)``, near π (``cos θ < −0.9``) the axis from the symmetric part ``(R + Rᵀ)/2 − cos θ·I =
    (1 − cos θ) a aᵀ`` (the largest diagonal entry picks the well-conditioned column), signed to
    agree with ``vee(R)``; ``θ = atan2(sin θ, cos θ)`` throughout. Branches are ``if_else``
    nodes, so the result is an expression CasADi differentiates (the derivative is that of the
    branch taken; at exactly π the sign of the axis is arbitrary, as for any logarithm).

    Args:
        R: A rotation, 3×3 (``SX``, ``MX``, ``DM`` or array-like).

    Returns:
        The rotation vector [rad], 3×1 of the same CasADi type (a numpy array for numeric input).
    """
    numeric = not _is_symbolic(R)
    R = _as_casadi(R, "R")
    if R.shape != (3, 3):
        raise InvalidInput(f"log3: expected a 3×3 rotation, got shape {R.shape}")
    v = vee(R)  # sin θ · a
    c = ca.fmin(ca.fmax(0.5 * (R[0, 0] + R[1, 1] + R[2, 2] - 1.0), -1.0), 1.0)
    s2 = ca.dot(v, v)
    small = ca.logic_and(c > 0.0, s2 < 1e-6)
    near_pi = c < -0.9
    # Each branch reads inputs made harmless where it is not taken, so that neither its value
    # nor its derivative is inf/NaN there (if_else would pass 0 · NaN on).
    # Small: θ / sin θ = asin(s)/s = 1 + s²/6 + 3 s⁴/40 + 5 s⁶/112 + … (s < 1e-3: error < 1e-19).
    k_small = 1.0 + s2 * (1.0 / 6.0 + s2 * (3.0 / 40.0))
    # Middle: θ / sin θ with sin θ ≥ 1e-3 (or ≥ 0.43 when cos θ < 0).
    s_mid = ca.sqrt(ca.if_else(ca.logic_or(small, near_pi), 1.0, s2))
    k_mid = ca.atan2(s_mid, c) / s_mid
    # Near π: a aᵀ = (sym(R) − c I)/(1 − c); the column of the largest diagonal entry (≥ 1/3).
    c_pi = ca.if_else(near_pi, c, -1.0)
    theta_pi = ca.atan2(ca.sqrt(ca.if_else(near_pi, s2, 0.0)), c_pi)
    sym = ca.if_else(near_pi, 0.5 * (R + R.T), -type(R).eye(3))
    one_minus_c = 1.0 - c_pi  # ≥ 1.9
    d = [(sym[i, i] - c_pi) / one_minus_c for i in range(3)]
    candidates = []
    for k in range(3):
        ak = ca.sqrt(ca.fmax(d[k], 0.25))  # the picked one is ≥ 1/3: unchanged
        col = [sym[i, k] / (one_minus_c * ak) if i != k else ak for i in range(3)]
        candidates.append(ca.vertcat(*col))
    pick_0 = ca.logic_and(d[0] >= d[1], d[0] >= d[2])
    pick_1 = d[1] >= d[2]
    axis = ca.if_else(pick_0, candidates[0], ca.if_else(pick_1, candidates[1], candidates[2]))
    axis = ca.if_else(ca.dot(axis, v) < 0.0, -axis, axis)
    w = ca.if_else(near_pi, theta_pi * axis, ca.if_else(small, k_small, k_mid) * v)
    return _numeric_out(w, numeric)


def rotation_error(R: Any, R_target: Any, *, method: str = "log") -> Any:
    """Orientation error of ``R`` from ``R_target``, in world axes.

    ``method="log"``: ``log3(R · R_targetᵀ)``, the rotation vector [rad] that takes
    ``R_target`` to ``R`` (its norm is the angle between them; exact and robust at 0 and π).
    ``method="vee"``: ``vee(R · R_targetᵀ) = sin θ · a``, smooth everywhere and cheaper, equal to
    the log to second order near 0, but zero at θ = π too (a cost built on it has a spurious
    stationary point at the opposite orientation).

    Either pairs with the ``"aligned"`` Jacobian: for the angular velocity ω in world axes,
    d/dt ``log3(R R_tᵀ) = J_l⁻¹ ω`` (:func:`left_jacobian_inverse`), ``= ω`` at the target.

    Args:
        R: Rotation 3×3 (``SX``/``MX``/``DM``/array-like).
        R_target: Target rotation 3×3 (numeric or symbolic).
        method: ``"log"`` or ``"vee"``.

    Returns:
        The error vector 3×1 [rad] (numpy for numeric inputs).

    Raises:
        InvalidInput: unknown method or wrong shapes.
    """
    numeric = not (_is_symbolic(R) or _is_symbolic(R_target))
    R, R_target = _as_casadi(R, "R"), _as_casadi(R_target, "R_target")
    if R.shape != (3, 3) or R_target.shape != (3, 3):
        raise InvalidInput(
            f"rotation_error: expected 3×3 rotations, got {R.shape}, {R_target.shape}"
        )
    E = ca.mtimes(R, R_target.T)
    if method == "log":
        out = log3(E)
    elif method == "vee":
        out = vee(E)
    else:
        raise InvalidInput(f"unknown rotation error method {method!r} (valid: log, vee)")
    return _numeric_out(out, numeric)


def pose_error(T: Any, T_target: Any, *, method: str = "log") -> Any:
    """The 6-vector error of a pose from a target: ``[p − p_target; rotation_error(R, R_t)]``.

    Linear part first, both in world axes, matching the rows of the ``"aligned"`` Jacobian.

    Args:
        T: Pose 4×4 (``SX``/``MX``/``DM``/array-like) [m].
        T_target: Target pose 4×4 [m].
        method: Orientation error, as in :func:`rotation_error`.

    Returns:
        The error 6×1: [m] then [rad] (numpy for numeric inputs).
    """
    numeric = not (_is_symbolic(T) or _is_symbolic(T_target))
    T, T_target = _as_casadi(T, "T"), _as_casadi(T_target, "T_target")
    if T.shape != (4, 4) or T_target.shape != (4, 4):
        raise InvalidInput(f"pose_error: expected 4×4 poses, got {T.shape}, {T_target.shape}")
    out = ca.vertcat(
        T[:3, 3] - T_target[:3, 3],
        rotation_error(T[:3, :3], T_target[:3, :3], method=method),
    )
    return _numeric_out(out, numeric)


def left_jacobian_inverse(w: Any) -> Any:
    """The inverse left Jacobian of SO(3) at the rotation vector ``w``.

    ``d log3(exp([δ]×) exp([w]×)) / dδ`` at δ = 0: ``I − ½[w]× + k(θ)[w]×²`` with
    ``k = 1/θ² − cot(θ/2)/(2θ)`` (a series below θ = 1e-3, smooth up to θ = π).

    Args:
        w: Rotation vector 3×1 [rad].

    Returns:
        3×3 matrix of the same CasADi type (numpy for numeric input).
    """
    numeric = not _is_symbolic(w)
    w = _as_casadi(w, "w")
    t2 = ca.dot(w, w)
    small = t2 < 1e-6
    t2_safe = ca.if_else(small, 1.0, t2)
    theta = ca.sqrt(t2_safe)
    half = 0.5 * theta
    k_big = 1.0 / t2_safe - ca.cos(half) / (2.0 * theta * ca.sin(half))
    k_small = 1.0 / 12.0 + t2 * (1.0 / 720.0 + t2 * (1.0 / 30240.0))
    k = ca.if_else(small, k_small, k_big)
    S = skew(w)
    out = type(S).eye(3) - 0.5 * S + k * ca.mtimes(S, S)
    return _numeric_out(out, numeric)


# ---------------------------------------------------------------------- spatial algebra (SX)
#: A spatial motion or force as ``(linear, angular)`` 3×1 ``SX`` parts.
_SXMotion = tuple[ca.SX, ca.SX]


def _cross(a: ca.SX, b: ca.SX) -> ca.SX:
    """``a × b`` entry by entry (structural zeros stay structural)."""
    return ca.vertcat(
        a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]
    )


def _subspace(kind: JointKind) -> tuple[ca.SX, ca.SX]:
    """The joint's motion subspace ``S`` in its own frame, split ``(linear 3×nv, angular 3×nv)``
    (constant for every supported joint, so its bias acceleration ``c_J`` is zero)."""
    if kind.family in ("revolute", "continuous", "prismatic"):
        S = np.zeros((6, 1))
        rows = slice(0, 3) if kind.family == "prismatic" else slice(3, 6)
        S[rows, 0] = kind.axis
    elif kind.family == "translation":
        S = np.zeros((6, 3))
        S[:3, :3] = np.eye(3)
    else:  # planar: (vx, vy) of the origin and ω about z, in the moving frame
        S = np.zeros((6, 3))
        S[0, 0] = S[1, 1] = S[5, 2] = 1.0
    return _constant(S[:3]), _constant(S[3:])


def _act_inv(M: SXPose, m: _SXMotion) -> _SXMotion:
    """``M⁻¹ · m`` for a motion: ``(Rᵀ (v − p × ω), Rᵀ ω)``."""
    v, w = m
    Rt = M.R.T
    return ca.mtimes(Rt, v - _cross(M.p, w)), ca.mtimes(Rt, w)


def _act_force(M: SXPose, f: _SXMotion) -> _SXMotion:
    """``M · f`` for a force: ``(R f, R n + p × R f)``."""
    Rf = ca.mtimes(M.R, f[0])
    return Rf, ca.mtimes(M.R, f[1]) + _cross(M.p, Rf)


def _motion_cross(a: _SXMotion, b: _SXMotion) -> _SXMotion:
    """Spatial motion cross product ``a × b``: ``(ω_a × v_b + v_a × ω_b, ω_a × ω_b)``."""
    return _cross(a[1], b[0]) + _cross(a[0], b[1]), _cross(a[1], b[1])


def _force_cross(a: _SXMotion, f: _SXMotion) -> _SXMotion:
    """Dual cross product ``a ×* f``: ``(ω × f, ω × n + v × f)``."""
    return _cross(a[1], f[0]), _cross(a[1], f[1]) + _cross(a[0], f[0])


def _inertia_times(inertia: pin.Inertia, m: _SXMotion) -> _SXMotion:
    """Spatial inertia times a motion: ``h = m (v − c × ω)``, ``n = I_c ω + c × h``."""
    mass = float(inertia.mass)
    I_c = np.asarray(inertia.inertia, dtype=float)
    if mass == 0.0 and not np.any(I_c):
        return ca.SX(3, 1), ca.SX(3, 1)
    c = _constant(np.asarray(inertia.lever, dtype=float).reshape(3, 1))
    v, w = m
    h = snap(mass) * (v - _cross(c, w))
    return h, ca.mtimes(_constant(I_c), w) + _cross(c, h)


def _same_type(values: list[CasadiExpr]) -> list[CasadiExpr]:
    """The values as one CasADi type: MX if any is, else SX if any is, else DM."""
    if any(isinstance(x, ca.MX) for x in values):
        if any(isinstance(x, ca.SX) for x in values):
            raise InvalidInput("cannot mix SX and MX arguments: use one kind of symbols")
        return [ca.MX(x) for x in values]
    if any(isinstance(x, ca.SX) for x in values):
        return [ca.SX(x) for x in values]
    return values


# ---------------------------------------------------------------------- the mirror
class SymbolicModel:
    """CasADi ``SX`` mirror of a Pinocchio model (build it with :func:`mirror`).

    Expressions are built on demand and memoised; the model must not change afterwards.

    Attributes:
        model: The Pinocchio model mirrored (not modified).
        q: The configuration symbol, ``SX`` of size ``nq`` [rad] / [m] (``(cos θ, sin θ)`` pairs
            for continuous and planar joints).
        name: A short name (the robot's), used in Function names.
        tool_frame: The default frame (the robot's tool frame), or ``None`` for a bare model.
    """

    def __init__(self, model: pin.Model, *, name: str = "", tool_frame: str | None = None) -> None:
        """Mirror ``model`` (prefer :func:`mirror`, which caches it per Robot).

        Args:
            model: A Pinocchio model.
            name: A short name for Function names.
            tool_frame: The frame used when a method's ``frame`` is ``None``.
        """
        if not isinstance(model, pin.Model):
            raise InvalidInput(f"expected a pinocchio.Model, got {type(model).__name__}")
        self.model = model
        self.name = name or str(model.name) or "model"
        self.tool_frame = tool_frame
        self.q = ca.SX.sym("q", int(model.nq))
        self._frame_names = [f.name for f in model.frames]
        # The kinematics: manip.codegen's trace of the model, lowered to SX of self.q.
        self._tracer = KinematicTracer(model)
        self._lowering = CasadiLowering(self._tracer.graph, self.q)
        self._oMi: dict[int, SXPose] = {}
        self._oMf: dict[int, SXPose] = {}
        self._liMi: dict[int, SXPose] = {}  # jointPlacement · M_j(q)
        self._jacobians: dict[tuple[int, str], ca.SX] = {}
        self._functions: dict[tuple[Any, ...], ca.Function] = {}
        self._lock = threading.RLock()

    # -------------------------------------------------------------- sizes and names
    @property
    def nq(self) -> int:
        """Length of a configuration vector."""
        return int(self.model.nq)

    @property
    def nv(self) -> int:
        """Number of degrees of freedom (length of a velocity/tangent vector)."""
        return int(self.model.nv)

    @property
    def lower(self) -> FloatArray:
        """Lower position limits (length ``nq``) [rad] / [m]."""
        return np.array(self.model.lowerPositionLimit, dtype=float)

    @property
    def upper(self) -> FloatArray:
        """Upper position limits (length ``nq``) [rad] / [m]."""
        return np.array(self.model.upperPositionLimit, dtype=float)

    def frame_id(self, frame: Frame | None = None) -> int:
        """Index of a frame in ``model.frames`` (the tool frame for ``None``).

        Raises:
            FrameNotFound: unknown name (listing the valid ones), or ``None`` without a tool frame.
            InvalidInput: an index out of range or of the wrong type.
        """
        if frame is None:
            if self.tool_frame is None:
                raise FrameNotFound("None", self._frame_names)
            frame = self.tool_frame
        if isinstance(frame, (bool, np.bool_)):
            raise InvalidInput(f"frame must be a name or an index, got {frame!r}")
        if isinstance(frame, (int, np.integer)):
            if not 0 <= int(frame) < len(self._frame_names):
                raise InvalidInput(
                    f"frame index {frame} out of range (the model has "
                    f"{len(self._frame_names)} frames)"
                )
            return int(frame)
        if not isinstance(frame, str) or not self.model.existFrame(frame):
            raise FrameNotFound(str(frame), self._frame_names)
        return int(self.model.getFrameId(frame))

    def neutral(self) -> FloatArray:
        """The neutral configuration (``pinocchio.neutral``: zeros, ``(1, 0)`` pairs)."""
        return np.array(pin.neutral(self.model), dtype=float)

    # -------------------------------------------------------------- kinematics
    def _kind(self, j: int) -> JointKind:
        """Joint ``j``'s kind (raises :class:`UnsupportedJoint` outside the traced families)."""
        return traced_kind(self.model, j)

    def _joint(self, j: int) -> SXPose:
        """``oMi[j]`` (memoised)."""
        found = self._oMi.get(j)
        if found is None:
            with self._lock:  # the tracer and the lowering grow in place
                found = self._oMi.get(j)
                if found is None:
                    found = self._oMi[j] = self._lowering.pose(self._tracer.joint_pose(j))
        return found

    def _frame(self, fid: int) -> SXPose:
        """``oMf[fid]`` (memoised)."""
        found = self._oMf.get(fid)
        if found is None:
            with self._lock:  # the tracer and the lowering grow in place
                found = self._oMf.get(fid)
                if found is None:
                    found = self._oMf[fid] = self._lowering.pose(self._tracer.frame_pose(fid))
        return found

    def joint_poses(self) -> list[ca.SX]:
        """World pose ``oMi`` of every joint (index 0: the universe), each 4×4 ``SX`` [m].

        Raises:
            InvalidInput: a joint of an unsupported type.
        """
        return [self._joint(j).homogeneous() for j in range(int(self.model.njoints))]

    def joint_pose(self, joint: str | int) -> ca.SX:
        """World pose ``oMi`` of one joint (by name or index), 4×4 ``SX`` [m].

        Raises:
            InvalidInput: unknown joint (the valid names listed) or an unsupported joint type.
        """
        names = [str(n) for n in self.model.names]
        if isinstance(joint, str):
            if joint not in names:
                raise InvalidInput(f"unknown joint {joint!r} (valid: {', '.join(names)})")
            j = names.index(joint)
        elif isinstance(joint, (int, np.integer)) and not isinstance(joint, (bool, np.bool_)):
            if not 0 <= int(joint) < len(names):
                raise InvalidInput(f"joint index {joint} out of range ({len(names)} joints)")
            j = int(joint)
        else:
            raise InvalidInput(f"joint must be a name or an index, got {joint!r}")
        return self._joint(j).homogeneous()

    def frame_pose(self, frame: Frame | None = None) -> tuple[ca.SX, ca.SX]:
        """World pose of a frame as ``(R, p)``: rotation 3×3 and position 3×1 ``SX`` [m].

        Raises:
            FrameNotFound: unknown frame name.
            InvalidInput: a joint of an unsupported type supports the frame.
        """
        pose = self._frame(self.frame_id(frame))
        return pose.R, pose.p

    def frame_transform(self, frame: Frame | None = None) -> ca.SX:
        """World pose ``T_world_frame`` of a frame, 4×4 ``SX`` [m]."""
        return self._frame(self.frame_id(frame)).homogeneous()

    def position(self, frame: Frame | None = None) -> ca.SX:
        """Position of a frame's origin in the world frame, 3×1 ``SX`` [m]."""
        return self._frame(self.frame_id(frame)).p

    def rotation(self, frame: Frame | None = None) -> ca.SX:
        """Orientation ``R_world_frame`` of a frame, 3×3 ``SX``."""
        return self._frame(self.frame_id(frame)).R

    def frame_jacobian(self, frame: Frame | None = None, reference: Any = "aligned") -> ca.SX:
        """Geometric Jacobian of a frame, 6×nv ``SX`` (Pinocchio's ``computeFrameJacobian``).

        ``J @ v`` is the frame's spatial velocity for the joint velocity ``v``: rows 0–2 linear
        [m/s], rows 3–5 angular [rad/s]. Columns of joints that do not support the frame are
        structurally zero. ``"local"`` is ``R_fᵀ`` times the aligned Jacobian; on ``(cos θ, sin
        θ)`` pairs off the unit circle (not configurations) it differs from Pinocchio's LOCAL,
        which is then inconsistent with Pinocchio's own WORLD (the other two still agree).

        Args:
            frame: Frame name or index (the tool frame for ``None``).
            reference: ``"aligned"`` (LOCAL_WORLD_ALIGNED: velocity of the frame origin, world
                axes), ``"world"`` (WORLD: velocity of the body point at the world origin) or
                ``"local"`` (LOCAL: the frame's axes); a :class:`pinocchio.ReferenceFrame` works.

        Raises:
            FrameNotFound: unknown frame name.
            InvalidInput: unknown reference, or an unsupported joint type supports the frame.
        """
        reference = _check_reference(reference)
        fid = self.frame_id(frame)
        key = (fid, reference)
        found = self._jacobians.get(key)
        if found is not None:
            return found
        with self._lock:
            J = self._jacobians.get(key)
            if J is None:
                J = self._lowering.matrix(self._tracer.frame_jacobian(fid, reference))
                self._jacobians[key] = J
        return J

    def frame_error(
        self, frame: Frame | None, T_target: Any, *, method: str = "log"
    ) -> tuple[CasadiExpr, CasadiExpr]:
        """A frame's pose error from a target and its Jacobian with respect to the tangent ``v``.

        ``e = [p − p_t; log3(R R_tᵀ)]`` (:func:`pose_error`, world axes) and ``dE/dv =
        diag(I, J_l⁻¹(e_rot)) · J_aligned`` (with ``method="vee"`` the rotational block is the
        exact derivative of ``vee(R R_tᵀ)``: ``½(tr(E) I − E)``, E = R R_tᵀ).

        Args:
            frame: Frame name or index (the tool frame for ``None``).
            T_target: Target pose 4×4 (numeric or ``SX``) [m].
            method: ``"log"`` or ``"vee"`` (see :func:`rotation_error`).

        Returns:
            ``(e, E)``: 6×1 [m, rad] and 6×nv ``SX``.
        """
        T_target = _as_casadi(T_target, "T_target")
        if isinstance(T_target, ca.MX):
            raise InvalidInput("T_target must be numeric or SX (the mirror is SX)")
        T_target = ca.SX(T_target)
        fid = self.frame_id(frame)
        pose = self._frame(fid)
        e = pose_error(pose.homogeneous(), T_target, method=method)
        J = self.frame_jacobian(fid, "aligned")
        if method == "log":
            M = left_jacobian_inverse(e[3:])
        else:
            E_rot = ca.mtimes(pose.R, T_target[:3, :3].T)
            M = 0.5 * (ca.trace(E_rot) * ca.SX.eye(3) - E_rot)
        E = ca.vertcat(J[:3, :], ca.mtimes(M, J[3:, :]))
        return e, E

    # -------------------------------------------------------------- configuration space
    def _config_function(self, kind: str) -> ca.Function:
        key = ("config", kind)
        found = self._functions.get(key)
        if found is not None:
            return found
        nq, nv = self.nq, self.nv
        q0 = ca.SX.sym("q", nq)
        if kind == "integrate":
            b = ca.SX.sym("v", nv)
        else:
            b = ca.SX.sym("q1", nq)
        out = []
        for j in range(1, int(self.model.njoints)):
            jk = self._kind(j)
            joint = self.model.joints[j]
            iq, iv = int(joint.idx_q), int(joint.idx_v)
            if kind == "integrate":
                out.append(_integrate_joint(jk, q0[iq : iq + joint.nq], b[iv : iv + joint.nv]))
            else:
                out.append(_difference_joint(jk, q0[iq : iq + joint.nq], b[iq : iq + joint.nq]))
        names = ["q", "v"] if kind == "integrate" else ["q0", "q1"]
        result = ca.vertcat(*out) if out else ca.SX(0, 1)
        f = ca.Function(
            _c_name(f"{kind}_{self.name}"),
            [q0, b],
            [result],
            names,
            ["q_next" if kind == "integrate" else "v"],
        )
        self._functions[key] = f
        return f

    def integrate(self, q: Any, v: Any) -> Any:
        """``q ⊕ v``: the configuration reached from ``q`` along the tangent ``v`` in unit time.

        As :func:`pinocchio.integrate`: ``q + v`` for revolute and prismatic coordinates; a
        continuous joint's ``(cos θ, sin θ)`` rotated by ``v`` (then first-order renormalised,
        ``× (3 − ‖·‖²)/2``, as Pinocchio does); the planar joint moved by the SE(2) exponential
        of ``(vx, vy, ω)`` in its moving frame.

        Args:
            q: Configuration (nq) — ``SX``, ``MX``, ``DM`` or array-like.
            v: Tangent (nv) [rad] / [m].

        Returns:
            The configuration (nq): ``SX``/``MX`` for symbolic inputs, numpy for numbers.

        Raises:
            InvalidInput: wrong sizes or an unsupported joint type.
        """
        return self._call_config("integrate", q, v, (self.nq, self.nv))

    def difference(self, q0: Any, q1: Any) -> Any:
        """``q1 ⊖ q0``: the tangent ``v`` with ``q0 ⊕ v = q1`` (:func:`pinocchio.difference`).

        Args:
            q0: Start configuration (nq).
            q1: End configuration (nq).

        Returns:
            The tangent (nv) [rad] / [m]: ``SX``/``MX`` for symbolic inputs, numpy for numbers.
        """
        return self._call_config("difference", q0, q1, (self.nq, self.nq))

    def _call_config(self, kind: str, a: Any, b: Any, sizes: tuple[int, int]) -> Any:
        numeric = not (_is_symbolic(a) or _is_symbolic(b))
        a, b = _as_casadi(a, "q"), _as_casadi(b, "v" if kind == "integrate" else "q1")
        for x, n, what in ((a, sizes[0], "first"), (b, sizes[1], "second")):
            if x.numel() != n or min(x.shape) > 1:
                raise InvalidInput(f"{kind}: {what} argument must have {n} values, got {x.shape}")
        a, b = ca.reshape(a, -1, 1), ca.reshape(b, -1, 1)
        if isinstance(a, ca.MX) or isinstance(b, ca.MX):
            a, b = ca.MX(a), ca.MX(b)
        elif isinstance(a, ca.SX) or isinstance(b, ca.SX):
            a, b = ca.SX(a), ca.SX(b)
        out = self._config_function(kind)(a, b)
        return _numeric_out(out, numeric)

    # -------------------------------------------------------------- Function builders
    def _function(self, key: tuple[Any, ...], backend: str, build: Any) -> ca.Function:
        backend = _check_backend(backend)
        with self._lock:
            f = self._functions.get(key + ("interpreted",))
            if f is None:
                f = build()
                self._functions[key + ("interpreted",)] = f
            if backend == "interpreted":
                return f
            found = self._functions.get(key + (backend,))
            if found is not None:
                return found
            out = compiled(f, required=backend == "compiled")
            if out is not f or backend == "compiled":
                self._functions[key + (backend,)] = out
            return out

    def fk_function(
        self, frame: Frame | None = None, *, backend: str = "interpreted"
    ) -> ca.Function:
        """``casadi.Function`` ``q → T``: the frame's world pose, dense 4×4 [m].

        Args:
            frame: Frame name or index (the tool frame for ``None``).
            backend: ``"interpreted"`` (the ``SX`` function, differentiable and embeddable),
                ``"compiled"`` or ``"auto"`` (see :func:`compiled`).

        Raises:
            FrameNotFound: unknown frame name.
            InvalidInput: unknown backend or an unsupported joint type.
            CompilerNotFound: ``backend="compiled"`` and no C compiler.
            CompilationFailed: ``backend="compiled"`` and the generated code does not build.
        """
        fid = self.frame_id(frame)
        name = _c_name(f"fk_{self.model.frames[fid].name}")

        def build() -> ca.Function:
            T = ca.densify(self._frame(fid).homogeneous())
            return ca.Function(name, [self.q], [T], ["q"], ["T"])

        return self._function(("fk", fid), backend, build)

    def jacobian_function(
        self,
        frame: Frame | None = None,
        reference: Any = "aligned",
        *,
        backend: str = "interpreted",
    ) -> ca.Function:
        """``casadi.Function`` ``q → (T, J)``: the frame's pose (4×4 [m]) and Jacobian (6×nv).

        The pose and the Jacobian share their subexpressions; ``f(q)[1]`` or ``f(q=q)["J"]``
        picks the Jacobian.

        Args:
            frame: Frame name or index (the tool frame for ``None``).
            reference: ``"aligned"``, ``"world"`` or ``"local"`` (see :meth:`frame_jacobian`).
            backend: As in :meth:`fk_function`.

        Raises:
            FrameNotFound, InvalidInput, CompilerNotFound, CompilationFailed: as
            :meth:`fk_function`.
        """
        reference = _check_reference(reference)
        fid = self.frame_id(frame)
        name = _c_name(f"jacobian_{self.model.frames[fid].name}_{reference}")

        def build() -> ca.Function:
            T = ca.densify(self._frame(fid).homogeneous())
            J = ca.densify(self.frame_jacobian(fid, reference))
            return ca.Function(name, [self.q], [T, J], ["q"], ["T", "J"])

        return self._function(("jacobian", fid, reference), backend, build)

    def ik_step_function(
        self, frame: Frame | None = None, *, backend: str = "interpreted"
    ) -> ca.Function:
        """``casadi.Function`` of one damped Gauss–Newton IK step on a frame's pose.

        ``(q, T_target, damping) → (q_next, error)``: ``e = [p − p_t; log3(R R_tᵀ)]`` at ``q``
        (6×1, [m] then [rad], world axes), its tangent Jacobian ``E`` (see :meth:`frame_error`),
        ``Δv = −Eᵀ (E Eᵀ + damping·I)⁻¹ e`` and ``q_next = q ⊕ Δv``. Joint limits are not
        applied (clip ``q_next`` or use the constrained IK). ``f.mapaccum(n)`` unrolls ``n``
        steps into one function (feed ``q_next`` back as ``q``).

        Args:
            frame: Frame name or index (the tool frame for ``None``).
            backend: As in :meth:`fk_function`.

        Returns:
            The Function; inputs ``q`` (nq), ``T_target`` (4×4), ``damping`` (scalar, [m²]
            order for metre-sized arms, e.g. 1e-6 … 1e-2); outputs ``q_next`` (nq), ``error`` (6).
        """
        fid = self.frame_id(frame)
        name = _c_name(f"ik_step_{self.model.frames[fid].name}")

        def build() -> ca.Function:
            T_target = ca.SX.sym("T_target", 4, 4)
            damping = ca.SX.sym("damping")
            e, E = self.frame_error(fid, T_target)
            A = ca.mtimes(E, E.T) + damping * ca.SX.eye(6)
            dv = -ca.mtimes(E.T, ca.solve(A, e))
            q_next = self._config_function("integrate")(self.q, dv)
            return ca.Function(
                name,
                [self.q, T_target, damping],
                [q_next, e],
                ["q", "T_target", "damping"],
                ["q_next", "error"],
            )

        return self._function(("ik_step", fid), backend, build)

    # -------------------------------------------------------------- dynamics
    def _local(self, j: int) -> SXPose:
        """``liMi[j] = jointPlacement[j] · M_j(q)``: joint ``j``'s frame in its parent's."""
        found = self._liMi.get(j)
        if found is None:
            with self._lock:  # the tracer and the lowering grow in place
                found = self._liMi.get(j)
                if found is None:
                    found = self._liMi[j] = self._lowering.pose(self._tracer.local(j))
        return found

    def _rnea_expr(self, v: ca.SX, a: ca.SX, gravity: ca.SX, f_ext: ca.SX | None) -> ca.SX:
        """RNEA in the joints' local frames, as :func:`pinocchio.rnea` (``q`` is ``self.q``).

        ``v``, ``a``: nv×1; ``gravity``: 6×1 (linear, angular); ``f_ext``: njoints×6 or None.
        Zero inputs may be structural zeros: CasADi folds the terms they cancel.
        """
        model = self.model
        njoints = int(model.njoints)
        zero = ca.SX(3, 1)
        velocities: dict[int, _SXMotion] = {0: (zero, zero)}
        accelerations: dict[int, _SXMotion] = {0: (-gravity[:3], -gravity[3:])}
        forces: dict[int, _SXMotion] = {}
        subspaces: dict[int, tuple[ca.SX, ca.SX]] = {}
        for j in range(1, njoints):
            kind = self._kind(j)
            joint = model.joints[j]
            iv, nvj = int(joint.idx_v), int(joint.nv)
            S = _subspace(kind)
            subspaces[j] = S
            M = self._local(j)
            parent = int(model.parents[j])
            v_joint = (ca.mtimes(S[0], v[iv : iv + nvj]), ca.mtimes(S[1], v[iv : iv + nvj]))
            a_joint = (ca.mtimes(S[0], a[iv : iv + nvj]), ca.mtimes(S[1], a[iv : iv + nvj]))
            v_parent = _act_inv(M, velocities[parent])
            v_body = (v_parent[0] + v_joint[0], v_parent[1] + v_joint[1])
            # a_i = iXλ a_λ + S q̈ + v_i × (S q̇); c_J = 0 for these joints (S constant in the
            # joint frame) and v_i × S q̇ = (iXλ v_λ) × S q̇.
            a_parent = _act_inv(M, accelerations[parent])
            bias = _motion_cross(v_parent, v_joint)
            a_body = (
                a_parent[0] + a_joint[0] + bias[0],
                a_parent[1] + a_joint[1] + bias[1],
            )
            velocities[j], accelerations[j] = v_body, a_body
            inertia = model.inertias[j]
            f_body = _inertia_times(inertia, a_body)
            h_body = _inertia_times(inertia, v_body)
            gyro = _force_cross(v_body, h_body)
            f = (f_body[0] + gyro[0], f_body[1] + gyro[1])
            if f_ext is not None:
                f = (f[0] - f_ext[j, :3].T, f[1] - f_ext[j, 3:].T)
            forces[j] = f
        tau = ca.SX(self.nv, 1)
        for j in range(njoints - 1, 0, -1):
            joint = model.joints[j]
            iv, nvj = int(joint.idx_v), int(joint.nv)
            S_lin, S_ang = subspaces[j]
            f = forces[j]
            tau[iv : iv + nvj] = ca.mtimes(S_lin.T, f[0]) + ca.mtimes(S_ang.T, f[1])
            parent = int(model.parents[j])
            if parent > 0:
                moved = _act_force(self._local(j), f)
                fp = forces[parent]
                forces[parent] = (fp[0] + moved[0], fp[1] + moved[1])
        # Rotor inertias (model.armature), which pinocchio.rnea adds as armature ⊙ a.
        armature = np.asarray(model.armature, dtype=float).reshape(-1)
        for k in np.flatnonzero(armature):
            tau[int(k)] += snap(armature[k]) * a[int(k)]
        return tau

    def _gravity_vector(self, gravity: Any) -> CasadiExpr:
        """The 6×1 gravity motion (linear [m/s²], angular) from ``None``/3/6 values/Motion."""
        if gravity is None:
            return ca.DM(np.asarray(self.model.gravity.vector, dtype=float))
        if isinstance(gravity, pin.Motion):
            return ca.DM(np.asarray(gravity.vector, dtype=float))
        g = _as_casadi(gravity, "gravity")
        if g.numel() not in (3, 6) or min(g.shape) > 1:
            raise InvalidInput(
                f"gravity must be 3 values [m/s²] (or a 6-vector/pinocchio.Motion), got shape "
                f"{g.shape}"
            )
        g = ca.reshape(g, -1, 1)
        return ca.vertcat(g, type(g)(3, 1)) if g.numel() == 3 else g

    def _f_ext_matrix(self, f_ext: Any) -> CasadiExpr:
        """External forces as an njoints×6 matrix (rows: linear [N], angular [N·m])."""
        njoints = int(self.model.njoints)
        if isinstance(f_ext, (ca.SX, ca.MX, ca.DM)):
            F = f_ext
        else:
            items = list(f_ext) if not isinstance(f_ext, np.ndarray) else f_ext
            if len(items) and all(isinstance(f, pin.Force) for f in items):
                items = [np.asarray(f.vector, dtype=float) for f in items]
            F = _as_casadi(np.asarray(items, dtype=float), "f_ext")
        if F.shape != (njoints, 6):
            raise InvalidInput(
                f"f_ext must hold one 6-vector per joint ({njoints}, the universe first), "
                f"as an array of shape ({njoints}, 6), got shape {F.shape}"
            )
        return F

    def _rnea_generic(self, with_f_ext: bool) -> ca.Function:
        key = ("rnea_generic", with_f_ext)
        found = self._functions.get(key)
        if found is not None:
            return found
        with self._lock:
            v = ca.SX.sym("v", self.nv)
            a = ca.SX.sym("a", self.nv)
            g = ca.SX.sym("gravity", 6)
            inputs, names = [self.q, v, a, g], ["q", "v", "a", "gravity"]
            F = None
            if with_f_ext:
                F = ca.SX.sym("f_ext", int(self.model.njoints), 6)
                inputs.append(F)
                names.append("f_ext")
            tau = self._rnea_expr(v, a, g, F)
            f = ca.Function(_c_name(f"rnea_{self.name}"), inputs, [tau], names, ["tau"])
            self._functions[key] = f
        return f

    def rnea(self, q: Any, v: Any, a: Any, *, gravity: Any = None, f_ext: Any = None) -> Any:
        """Inverse dynamics by recursive Newton–Euler: the joint torques of a motion.

        ``τ = M(q) a + C(q, v) v + g(q) − Σ J_iᵀ f_ext,i``, computed as
        :func:`pinocchio.rnea` does (spatial algebra in each joint's frame, the model's
        ``inertias``; the base accelerates at ``−gravity``), so it agrees with it to rounding
        (tested to 1e-10 on every built-in arm, the example-robot-data Panda and UR5, and a
        planar base carrying continuous and unaligned joints). ``(cos θ, sin θ)`` pairs are used
        as given, as the kinematics do.

        Args:
            q: Configuration (nq): ``SX``, ``MX``, ``DM`` or numbers.
            v: Velocity (nv) [rad/s] / [m/s] (a planar joint's in its moving frame).
            a: Acceleration (nv) [rad/s²] / [m/s²].
            gravity: Gravity [m/s²]: 3 values (linear), a 6-vector or a
                :class:`pinocchio.Motion`; default ``model.gravity`` (``(0, 0, −9.81)`` for a
                URDF). ``(0, 0, 0)`` gives the torques without gravity. Numbers or symbols.
            f_ext: External forces on the bodies, as Pinocchio's ``fext``: one 6-vector
                ``(f [N], n [N·m])`` per joint (the universe's first, ignored), each in its
                joint's frame, as an ``(njoints, 6)`` array, an ``SX``/``MX`` of that shape or
                a list of :class:`pinocchio.Force`.

        Returns:
            τ (nv) [N·m] / [N]: ``SX``/``MX`` for symbolic inputs, a numpy array for numbers.

        Raises:
            InvalidInput: wrong sizes, or a joint of an unsupported type in the model (RNEA
                needs every joint).
        """
        args = [q, v, a, gravity, f_ext]
        numeric = not any(_is_symbolic(x) for x in args)
        sizes = ((q, self.nq, "q"), (v, self.nv, "v"), (a, self.nv, "a"))
        values = []
        for x, n, what in sizes:
            x = _as_casadi(x, what)
            if x.numel() != n or (n > 0 and min(x.shape) > 1):
                raise InvalidInput(f"rnea: {what} must have {n} values, got shape {x.shape}")
            values.append(ca.reshape(x, -1, 1))
        values.append(self._gravity_vector(gravity))
        if f_ext is not None:
            values.append(self._f_ext_matrix(f_ext))
        values = _same_type(values)
        out = self._rnea_generic(f_ext is not None)(*values)
        return _numeric_out(out, numeric)

    def gravity_torque(self, q: Any = None, *, gravity: Any = None) -> Any:
        """The generalised gravity ``g(q) = rnea(q, 0, 0)`` (what holds the arm still).

        Args:
            q: Configuration (nq); ``None`` for the mirror's symbol :attr:`q` (the expression
                is built with structural zeros for ``v`` and ``a``: about a third of the RNEA).
            gravity: As in :meth:`rnea`.

        Returns:
            g (nv) [N·m] / [N]: ``SX`` of :attr:`q` for ``q=None``, as :meth:`rnea` otherwise.
        """
        if q is not None:
            zeros = np.zeros(self.nv)
            return self.rnea(q, zeros, zeros, gravity=gravity)
        g = self._gravity_vector(gravity)
        if isinstance(g, ca.MX):
            raise InvalidInput("gravity_torque(None): gravity must be numeric or SX")
        zero = ca.SX(self.nv, 1)
        return self._rnea_expr(zero, zero, ca.SX(g), None)

    def mass_matrix(self, q: Any = None) -> Any:
        """The joint-space inertia matrix ``M(q) = ∂τ/∂a`` (:func:`pinocchio.crba`, full).

        Args:
            q: Configuration (nq); ``None`` for the mirror's symbol :attr:`q`.

        Returns:
            M (nv×nv, symmetric) [kg·m²] / [kg]: ``SX`` for ``q=None`` or symbolic ``q``, numpy
            for numbers. On ``(cos θ, sin θ)`` pairs off the unit circle it is still ``∂τ/∂a`` of
            :meth:`rnea` (and of :func:`pinocchio.rnea`), which Pinocchio's ``crba`` then is not.
        """
        key = ("mass_matrix_function",)
        f = self._functions.get(key)
        if f is None:
            with self._lock:
                a = ca.SX.sym("a", self.nv)
                zero = ca.SX(self.nv, 1)
                tau = self._rnea_expr(zero, a, ca.SX(6, 1), None)
                M = ca.jacobian(tau, a)  # τ is linear in a: exact
                f = ca.Function(_c_name(f"mass_matrix_{self.name}"), [self.q], [M], ["q"], ["M"])
                self._functions[key] = f
        if q is None:
            return f(self.q)
        numeric = not _is_symbolic(q)
        q = _as_casadi(q, "q")
        if q.numel() != self.nq:
            raise InvalidInput(f"mass_matrix: q must have {self.nq} values, got shape {q.shape}")
        return _numeric_out(f(ca.reshape(q, -1, 1)), numeric)

    def forward_dynamics(self, q: Any, v: Any, tau: Any, *, gravity: Any = None) -> Any:
        """Joint accelerations of applied torques: ``a = M(q)⁻¹ (τ − rnea(q, v, 0))``.

        The same accelerations as :func:`pinocchio.aba`, through a symbolic linear solve
        (``casadi.solve``; fine for an NLP's dynamics constraints on arms of up to ~10
        joints; for numbers prefer :func:`pinocchio.aba`).

        Args:
            q: Configuration (nq).
            v: Velocity (nv) [rad/s] / [m/s].
            tau: Joint torques (nv) [N·m] / [N].
            gravity: As in :meth:`rnea`.

        Returns:
            a (nv) [rad/s²] / [m/s²]: CasADi for symbolic inputs, numpy for numbers.
        """
        numeric = not any(_is_symbolic(x) for x in (q, v, tau, gravity))
        tau_c = _as_casadi(tau, "tau")
        if tau_c.numel() != self.nv or (self.nv > 0 and min(tau_c.shape) > 1):
            raise InvalidInput(
                f"forward_dynamics: tau must have {self.nv} values, got shape {tau_c.shape}"
            )
        bias = self.rnea(q, v, ca.DM.zeros(self.nv), gravity=gravity)
        M = self.mass_matrix(q if _is_symbolic(q) else ca.DM(np.asarray(q, dtype=float)))
        if isinstance(bias, np.ndarray):
            bias = ca.DM(bias)
        if isinstance(M, np.ndarray):
            M = ca.DM(M)
        M, rhs = _same_type([M, ca.reshape(tau_c, -1, 1) - bias])
        return _numeric_out(ca.solve(M, rhs), numeric)

    def rnea_function(self, *, gravity: Any = None, backend: str = "interpreted") -> ca.Function:
        """``casadi.Function`` ``(q, v, a) → tau``: inverse dynamics (see :meth:`rnea`).

        Args:
            gravity: Numeric gravity, as in :meth:`rnea` (folded into the function).
            backend: As in :meth:`fk_function`.

        Raises:
            InvalidInput: unknown backend, symbolic gravity, or an unsupported joint type.
            CompilerNotFound: ``backend="compiled"`` and no C compiler.
            CompilationFailed: ``backend="compiled"`` and the generated code does not build.
        """
        g = self._gravity_vector(gravity)
        if not isinstance(g, ca.DM):
            raise InvalidInput("rnea_function: gravity must be numbers (symbols go to rnea())")
        g_key = tuple(float(x) for x in np.asarray(g.full()).reshape(-1))

        def build() -> ca.Function:
            v = ca.SX.sym("v", self.nv)
            a = ca.SX.sym("a", self.nv)
            tau = ca.densify(self._rnea_expr(v, a, _constant(np.reshape(g_key, (6, 1))), None))
            return ca.Function(
                _c_name(f"rnea_{self.name}"), [self.q, v, a], [tau], ["q", "v", "a"], ["tau"]
            )

        return self._function(("rnea", g_key), backend, build)

    def gravity_function(self, *, gravity: Any = None, backend: str = "interpreted") -> ca.Function:
        """``casadi.Function`` ``q → tau_g``: the generalised gravity (see :meth:`gravity_torque`).

        Args:
            gravity: Numeric gravity, as in :meth:`rnea`.
            backend: As in :meth:`fk_function`.
        """
        g = self._gravity_vector(gravity)
        if not isinstance(g, ca.DM):
            raise InvalidInput("gravity_function: gravity must be numbers")
        g_key = tuple(float(x) for x in np.asarray(g.full()).reshape(-1))

        def build() -> ca.Function:
            tau = ca.densify(self.gravity_torque(gravity=ca.DM(g_key)))
            return ca.Function(_c_name(f"gravity_{self.name}"), [self.q], [tau], ["q"], ["tau"])

        return self._function(("gravity", g_key), backend, build)

    def __repr__(self) -> str:
        return f"SymbolicModel({self.name!r}, nq={self.nq}, nv={self.nv})"


def _sinc_terms(w: Any) -> tuple[Any, Any]:
    """``(sin w / w, (1 − cos w) / w)`` with series below |w| = 1e-4."""
    small = ca.fabs(w) < 1e-4
    w_safe = ca.if_else(small, 1.0, w)
    w2 = w * w
    a = ca.if_else(small, 1.0 - w2 / 6.0 * (1.0 - w2 / 20.0), ca.sin(w_safe) / w_safe)
    half = ca.sin(0.5 * w_safe)  # 1 − cos w = 2 sin²(w/2), without cancellation
    b = ca.if_else(small, w / 2.0 * (1.0 - w2 / 12.0), 2.0 * half * half / w_safe)
    return a, b


def _integrate_joint(kind: JointKind, q: ca.SX, v: ca.SX) -> ca.SX:
    if kind.family == "continuous":
        c, s, w = q[0], q[1], v[0]
        cw, sw = ca.cos(w), ca.sin(w)
        out = ca.vertcat(c * cw - s * sw, s * cw + c * sw)
        return out * ((3.0 - ca.dot(out, out)) / 2.0)
    if kind.family == "planar":
        x, y, c, s = q[0], q[1], q[2], q[3]
        vx, vy, w = v[0], v[1], v[2]
        a, b = _sinc_terms(w)
        tx, ty = a * vx - b * vy, b * vx + a * vy  # V(ω) · (vx, vy)
        cw, sw = ca.cos(w), ca.sin(w)
        return ca.vertcat(
            x + c * tx - s * ty, y + s * tx + c * ty, c * cw - s * sw, s * cw + c * sw
        )
    return q + v


def _difference_joint(kind: JointKind, q0: ca.SX, q1: ca.SX) -> ca.SX:
    if kind.family == "continuous":
        c0, s0, c1, s1 = q0[0], q0[1], q1[0], q1[1]
        return ca.atan2(c0 * s1 - s0 * c1, c0 * c1 + s0 * s1)
    if kind.family == "planar":
        c0, s0, c1, s1 = q0[2], q0[3], q1[2], q1[3]
        w = ca.atan2(c0 * s1 - s0 * c1, c0 * c1 + s0 * s1)
        dx, dy = q1[0] - q0[0], q1[1] - q0[1]
        tx, ty = c0 * dx + s0 * dy, -s0 * dx + c0 * dy  # R0ᵀ (t1 − t0)
        # V(ω)⁻¹ = [[h, ω/2], [−ω/2, h]], h = (ω/2) cot(ω/2) = 1 − ω²/12 − ω⁴/720 − …
        small = ca.fabs(w) < 1e-4
        w_safe = ca.if_else(small, 1.0, w)
        w2 = w * w
        h = ca.if_else(
            small,
            1.0 - w2 / 12.0 * (1.0 + w2 / 60.0),
            0.5 * w_safe * ca.cos(0.5 * w_safe) / ca.sin(0.5 * w_safe),
        )
        return ca.vertcat(h * tx + 0.5 * w * ty, -0.5 * w * tx + h * ty, w)
    return q1 - q0


def mirror(robot_or_model: Any) -> SymbolicModel:
    """The CasADi mirror of a Robot (cached in ``robot.cache``) or of a bare Pinocchio model.

    Args:
        robot_or_model: A :class:`~manip.model.robot.Robot` (its tool frame becomes the default
        frame)
            or a :class:`pinocchio.Model` (a new mirror each call).

    Returns:
        The :class:`SymbolicModel`.

    Raises:
        InvalidInput: neither a Robot nor a pinocchio.Model.
    """
    if isinstance(robot_or_model, pin.Model):
        return SymbolicModel(robot_or_model)
    model = getattr(robot_or_model, "model", None)
    cache = getattr(robot_or_model, "cache", None)
    if not isinstance(model, pin.Model) or not isinstance(cache, dict):
        raise InvalidInput(
            f"mirror: expected a Robot or a pinocchio.Model, got {type(robot_or_model).__name__}"
        )
    key = ("manip.symbolic", id(model))
    found = cache.get(key)
    if isinstance(found, SymbolicModel) and found.model is model:
        return found
    sm = SymbolicModel(
        model,
        name=str(getattr(robot_or_model, "name", "") or ""),
        tool_frame=getattr(robot_or_model, "tool_frame", None),
    )
    cache[key] = sm
    return sm


# ---------------------------------------------------------------------- compiled evaluation
#: Compiler flags, tried in order (no fast-math: results stay IEEE, equal to the interpreted
#: function to rounding). ``-march=native`` is safe: the processor is part of the cache key.
C_FLAGS: toolchain.FlagSets = toolchain.IEEE_FLAGS


def cache_dir() -> Path:
    """Where compiled CasADi functions are kept: ``$MANIP_CACHE_DIR/symbolic``.

    ``$MANIP_CACHE_DIR`` defaults to ``$XDG_CACHE_HOME/manip``, else ``~/.cache/manip``.
    """
    return toolchain.cache_dir(casadi_compile.KIND)


def compiler_available() -> bool:
    """Whether a C compiler is there for :func:`compiled`."""
    return toolchain.find_compiler() is not None


def compiled(function: ca.Function, *, required: bool = False) -> ca.Function:
    """The same ``casadi.Function`` backed by compiled C (CasADi code generation).

    The C source comes from ``casadi.CodeGenerator``; manip's toolchain
    (:mod:`manip.codegen.toolchain`) compiles it into ``cache_dir()/NAME_HASH.so``, ``HASH``
    covering the source, the compiler (path, size, modification time), the flags
    (:data:`C_FLAGS`, tried in order), the processor and the CasADi version, and it is loaded
    with ``casadi.external``; later calls (and later processes) reuse it. A library is checked
    against ``function`` at a random input before use (:mod:`manip.codegen.casadi_compile`).

    Args:
        function: Any CasADi Function that code generation supports (SX functions of the mirror,
            their ``mapaccum``/``map``, …).
        required: Raise instead of falling back when no compiled code can be had.

    Returns:
        The compiled Function (same inputs and outputs, numeric evaluation only), or
        ``function`` itself when there is no compiler or the code does not build and
        ``required`` is false.

    Raises:
        CompilerNotFound: ``required`` and no C compiler.
        CompilationFailed: ``required`` and no flag set gave a library that loads and agrees.
    """
    if not isinstance(function, ca.Function):
        raise InvalidInput(f"compiled: expected a casadi.Function, got {type(function).__name__}")
    return casadi_compile.compile_function(function, required=required, flag_sets=C_FLAGS)


# ---------------------------------------------------------------------- fast numeric calls
class NumericFunction:
    """A ``casadi.Function`` called on numpy arrays with minimal overhead.

    Calling a ``casadi.Function`` from Python converts every argument to a ``DM`` and every
    result back (≈ 8–16 µs per call); this wrapper evaluates through CasADi's
    ``Function.buffer()`` into preallocated arrays: ≈ 0.6 µs of evaluation for the Panda's
    interpreted pose + Jacobian, ≈ 0.12 µs compiled, plus ≈ 1 µs of argument and result copies
    (see the module docs).
    Build it with :func:`numeric`. Like a ``pinocchio.Data`` it is scratch space: not
    thread-safe (make one per thread).

    Attributes:
        function: The wrapped Function.
    """

    def __init__(self, function: ca.Function, *, copy: bool = True) -> None:
        """Wrap ``function`` (see :func:`numeric`)."""
        self.function = function
        self._copy = copy
        # Per input: (nonzero buffer, its shape-(rows, cols) column-major view when dense, shape,
        # size, nonzero indices in column-major order or None when dense)
        self._args: list[tuple[FloatArray, Any, tuple[int, int], int, Any]] = []
        # Per output: (nonzero buffer, dense column-major array, nonzero indices or None, view
        # returned: the dense array, or its first column for a column vector)
        self._outs: list[tuple[FloatArray, FloatArray, Any, FloatArray]] = []
        buffer = getattr(function, "buffer", None)
        self._buffer, self._eval = buffer() if buffer is not None else (None, None)
        for i in range(function.n_in()):
            sp = function.sparsity_in(i)
            nz = np.zeros(sp.nnz())
            shape = (int(sp.size1()), int(sp.size2()))
            if sp.is_dense():
                index, view = None, nz.reshape(shape, order="F")
            else:
                index, view = np.array(sp.find(), dtype=np.intp), None
            self._args.append((nz, view, shape, shape[0] * shape[1], index))
            if self._buffer is not None:
                self._buffer.set_arg(i, memoryview(nz))
        for i in range(function.n_out()):
            sp = function.sparsity_out(i)
            nz = np.zeros(sp.nnz())
            shape = (int(sp.size1()), int(sp.size2()))
            if sp.is_dense():
                dense = nz.reshape(shape, order="F")
                index = None
            else:
                dense = np.zeros(shape, order="F")
                index = np.array(sp.find(), dtype=np.intp)
            view = dense[:, 0] if shape[1] == 1 else dense
            self._outs.append((nz, dense, index, view))
            if self._buffer is not None:
                self._buffer.set_res(i, memoryview(nz))

    def __call__(self, *args: Any) -> Any:
        """Evaluate at numeric arguments.

        Args:
            *args: One per input: an array of the input's shape, or any array of as many values
                (read in column-major order, CasADi's: a vector for a column input).

        Returns:
            One numpy array per output (a tuple when there are several), shaped like the output
            (column vectors as 1-D arrays).

        Raises:
            InvalidInput: wrong number or size of arguments.
        """
        if len(args) != len(self._args):
            raise InvalidInput(
                f"{self.function.name()} takes {len(self._args)} arguments, got {len(args)}"
            )
        for i, ((nz, view, shape, size, index), value) in enumerate(zip(self._args, args)):
            if size == 1 and index is None and type(value) is float:
                nz[0] = value
                continue
            if type(value) is not np.ndarray or value.dtype != np.float64:
                try:
                    value = np.asarray(value, dtype=np.float64)
                except (TypeError, ValueError):
                    raise InvalidInput(
                        f"{self.function.name()}: argument {self.function.name_in(i)!r} must be "
                        f"numbers, got {value!r}"
                    ) from None
            if value.size != size:
                raise InvalidInput(
                    f"{self.function.name()}: argument {self.function.name_in(i)!r} must have "
                    f"shape {shape}, got {value.shape}"
                )
            if index is None:
                if value.ndim == 1:
                    np.copyto(nz, value)
                elif value.shape == shape:
                    np.copyto(view, value)
                else:
                    np.copyto(nz, value.reshape(-1, order="F"))  # CasADi is column-major
            else:
                np.copyto(nz, value.reshape(-1, order="F")[index])
        if self._eval is not None:
            self._eval()
        else:  # pragma: no cover - CasADi < 3.6 has no Function.buffer
            res = self.function.call(
                [ca.DM(self.function.sparsity_in(i), a[0]) for i, a in enumerate(self._args)]
            )
            for (nz, _, _, _), r in zip(self._outs, res):
                nz[:] = np.asarray(r.nonzeros())
        outs = []
        for nz, dense, index, view in self._outs:
            if index is not None:
                flat = dense.reshape(-1, order="F")  # a view: dense is Fortran-ordered
                flat[:] = 0.0
                flat[index] = nz
            outs.append(view.copy() if self._copy else view)
        return outs[0] if len(outs) == 1 else tuple(outs)

    def __repr__(self) -> str:
        return f"NumericFunction({self.function.name()!r})"


def numeric(function: ca.Function, *, copy: bool = True) -> NumericFunction:
    """A fast numpy-in, numpy-out caller of a ``casadi.Function`` (see :class:`NumericFunction`).

    Args:
        function: Any Function (interpreted or :func:`compiled`).
        copy: Return fresh arrays (default); ``False`` returns views of internal buffers that the
            next call overwrites (≈ 0.3 µs faster per output).

    Returns:
        The caller.
    """
    if not isinstance(function, ca.Function):
        raise InvalidInput(f"numeric: expected a casadi.Function, got {type(function).__name__}")
    return NumericFunction(function, copy=copy)
