"""Inverse dynamics in ``SX``: the recursive Newton–Euler algorithm on the mirror's kinematics.

:func:`rnea_expression` is :func:`pinocchio.rnea` on the same joint kinematics: the joint
frames ``liMi = jointPlacement · M_j(q)``, velocities and accelerations propagated outwards in
each joint's frame (the base accelerating at ``−gravity``, ``a_i = iXλ a_λ + S q̈ + v_i × S q̇``;
every supported joint has a constant motion subspace ``S`` in its own frame, so no bias term
``c_J``), body forces ``f_i = I_i a_i + v_i ×* I_i v_i − f_ext,i`` from the model's
``inertias`` (bodies merged per joint, as Pinocchio keeps them), and ``τ_i = S_iᵀ f_i``
gathered inwards, plus the rotor inertias ``model.armature ⊙ a`` as Pinocchio adds them.

:class:`DynamicsMethods` gives the mirror
(:class:`~manip.symbolic.symbolic_model.SymbolicModel`) its dynamics:
:meth:`~DynamicsMethods.rnea` takes ``SX`` (or ``MX``) symbols for ``q, v, a`` and gravity, so
torque limits go straight into an NLP, and numbers;
:meth:`~DynamicsMethods.rnea_function` is the ``casadi.Function`` ``(q, v, a) → τ``;
:meth:`~DynamicsMethods.gravity_torque` (``v = a = 0`` folded away),
:meth:`~DynamicsMethods.mass_matrix` (``∂τ/∂a``, exact since τ is linear in ``a``) and
:meth:`~DynamicsMethods.forward_dynamics` (``M⁻¹ (τ − rnea(q, v, 0))``) build on it. Tested
against Pinocchio to 1e-10 (the largest deviation seen: 8.5e-14 N·m on the built-in arms,
2.3e-12 on a hand-built model of every joint family with random inertias and external forces).
A payload is a changed model: :func:`manip.dynamics.with_payload` adds its inertia to the
tool's body, and the mirror of that Robot carries it. The Panda's RNEA (example-robot-data's
inertias) is 1,132 CasADi instructions (the catalog Panda's 753, its gravity torque 200, the
PUMA's RNEA 627).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import casadi as ca
import numpy as np
import pinocchio as pin

from manip.codegen.casadi_lower import SXPose
from manip.codegen.graph import snap
from manip.codegen.trace import traced_kind
from manip.errors import InvalidInput
from manip.model.joints import JointKind
from manip.symbolic.backends import FunctionMemo
from manip.symbolic.values import (
    CasadiExpr,
    as_casadi,
    c_name,
    constant,
    is_symbolic,
    numeric_out,
    same_type,
    solve,
)

__all__ = [
    "SXMotion",
    "rnea_expression",
    "gravity_vector",
    "f_ext_matrix",
    "DynamicsMethods",
]

#: A spatial motion or force as ``(linear, angular)`` 3×1 ``SX`` parts.
SXMotion = tuple[ca.SX, ca.SX]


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
    return constant(S[:3]), constant(S[3:])


def _act_inv(M: SXPose, m: SXMotion) -> SXMotion:
    """``M⁻¹ · m`` for a motion: ``(Rᵀ (v − p × ω), Rᵀ ω)``."""
    v, w = m
    Rt = M.R.T
    return ca.mtimes(Rt, v - _cross(M.p, w)), ca.mtimes(Rt, w)


def _act_force(M: SXPose, f: SXMotion) -> SXMotion:
    """``M · f`` for a force: ``(R f, R n + p × R f)``."""
    Rf = ca.mtimes(M.R, f[0])
    return Rf, ca.mtimes(M.R, f[1]) + _cross(M.p, Rf)


def _motion_cross(a: SXMotion, b: SXMotion) -> SXMotion:
    """Spatial motion cross product ``a × b``: ``(ω_a × v_b + v_a × ω_b, ω_a × ω_b)``."""
    return _cross(a[1], b[0]) + _cross(a[0], b[1]), _cross(a[1], b[1])


def _force_cross(a: SXMotion, f: SXMotion) -> SXMotion:
    """Dual cross product ``a ×* f``: ``(ω × f, ω × n + v × f)``."""
    return _cross(a[1], f[0]), _cross(a[1], f[1]) + _cross(a[0], f[0])


def _inertia_times(inertia: pin.Inertia, m: SXMotion) -> SXMotion:
    """Spatial inertia times a motion: ``h = m (v − c × ω)``, ``n = I_c ω + c × h``."""
    mass = float(inertia.mass)
    I_c = np.asarray(inertia.inertia, dtype=float)
    if mass == 0.0 and not np.any(I_c):
        return ca.SX(3, 1), ca.SX(3, 1)
    c = constant(np.asarray(inertia.lever, dtype=float).reshape(3, 1))
    v, w = m
    h = snap(mass) * (v - _cross(c, w))
    return h, ca.mtimes(constant(I_c), w) + _cross(c, h)


def rnea_expression(
    model: pin.Model,
    local: Callable[[int], SXPose],
    v: ca.SX,
    a: ca.SX,
    gravity: ca.SX,
    f_ext: ca.SX | None,
) -> ca.SX:
    """RNEA in the joints' local frames, as :func:`pinocchio.rnea`.

    ``local(j)`` is joint ``j``'s frame in its parent's, ``jointPlacement[j] · M_j(q)``, an
    expression of the configuration symbol
    (:meth:`~manip.symbolic.symbolic_model.SymbolicModel.local_pose`).

    ``v``, ``a``: nv×1; ``gravity``: 6×1 (linear, angular); ``f_ext``: njoints×6 or None.
    Zero inputs may be structural zeros: CasADi folds the terms they cancel.
    """
    njoints = int(model.njoints)
    zero = ca.SX(3, 1)
    velocities: dict[int, SXMotion] = {0: (zero, zero)}
    accelerations: dict[int, SXMotion] = {0: (-gravity[:3], -gravity[3:])}
    forces: dict[int, SXMotion] = {}
    subspaces: dict[int, tuple[ca.SX, ca.SX]] = {}
    for j in range(1, njoints):
        kind = traced_kind(model, j)
        joint = model.joints[j]
        iv, nvj = int(joint.idx_v), int(joint.nv)
        S = _subspace(kind)
        subspaces[j] = S
        M = local(j)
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
    tau = ca.SX(int(model.nv), 1)
    for j in range(njoints - 1, 0, -1):
        joint = model.joints[j]
        iv, nvj = int(joint.idx_v), int(joint.nv)
        S_lin, S_ang = subspaces[j]
        f = forces[j]
        tau[iv : iv + nvj] = ca.mtimes(S_lin.T, f[0]) + ca.mtimes(S_ang.T, f[1])
        parent = int(model.parents[j])
        if parent > 0:
            moved = _act_force(local(j), f)
            fp = forces[parent]
            forces[parent] = (fp[0] + moved[0], fp[1] + moved[1])
    # Rotor inertias (model.armature), which pinocchio.rnea adds as armature ⊙ a.
    armature = np.asarray(model.armature, dtype=float).reshape(-1)
    for k in np.flatnonzero(armature):
        tau[int(k)] += snap(armature[k]) * a[int(k)]
    return tau


def gravity_vector(model: pin.Model, gravity: Any) -> CasadiExpr:
    """The 6×1 gravity motion (linear [m/s²], angular) from ``None``/3/6 values/Motion."""
    if gravity is None:
        return ca.DM(np.asarray(model.gravity.vector, dtype=float))
    if isinstance(gravity, pin.Motion):
        return ca.DM(np.asarray(gravity.vector, dtype=float))
    g = as_casadi(gravity, "gravity")
    if g.numel() not in (3, 6) or min(g.shape) > 1:
        raise InvalidInput(
            f"gravity must be 3 values [m/s²] (or a 6-vector/pinocchio.Motion), got shape "
            f"{g.shape}"
        )
    g = ca.reshape(g, -1, 1)
    return ca.vertcat(g, type(g)(3, 1)) if g.numel() == 3 else g


def f_ext_matrix(model: pin.Model, f_ext: Any) -> CasadiExpr:
    """External forces as an njoints×6 matrix (rows: linear [N], angular [N·m])."""
    njoints = int(model.njoints)
    if isinstance(f_ext, (ca.SX, ca.MX, ca.DM)):
        F = f_ext
    else:
        items = list(f_ext) if not isinstance(f_ext, np.ndarray) else f_ext
        if len(items) and all(isinstance(f, pin.Force) for f in items):
            items = [np.asarray(f.vector, dtype=float) for f in items]
        F = as_casadi(np.asarray(items, dtype=float), "f_ext")
    if F.shape != (njoints, 6):
        raise InvalidInput(
            f"f_ext must hold one 6-vector per joint ({njoints}, the universe first), "
            f"as an array of shape ({njoints}, 6), got shape {F.shape}"
        )
    return F


class DynamicsMethods:
    """The dynamics methods of the CasADi mirror (a base of
    :class:`~manip.symbolic.symbolic_model.SymbolicModel`, which provides the attributes below).

    Attributes:
        model: The Pinocchio model mirrored.
        q: The configuration symbol, ``SX`` of size ``nq``.
        name: A short name, used in Function names.
        functions: The memo of the Functions built.
    """

    model: pin.Model
    q: ca.SX
    name: str
    functions: FunctionMemo

    @property
    def nq(self) -> int:
        """Length of a configuration vector."""
        raise NotImplementedError

    @property
    def nv(self) -> int:
        """Number of degrees of freedom (length of a velocity/tangent vector)."""
        raise NotImplementedError

    def local_pose(self, j: int) -> SXPose:
        """Joint ``j``'s frame in its parent's, ``jointPlacement[j] · M_j(q)`` (``SX`` of
        :attr:`q`)."""
        raise NotImplementedError

    def _rnea_generic(self, with_f_ext: bool) -> ca.Function:
        """``(q, v, a, gravity[, f_ext]) → tau``: the Function :meth:`rnea` evaluates."""

        def build() -> ca.Function:
            v = ca.SX.sym("v", self.nv)
            a = ca.SX.sym("a", self.nv)
            g = ca.SX.sym("gravity", 6)
            inputs, names = [self.q, v, a, g], ["q", "v", "a", "gravity"]
            F = None
            if with_f_ext:
                F = ca.SX.sym("f_ext", int(self.model.njoints), 6)
                inputs.append(F)
                names.append("f_ext")
            tau = rnea_expression(self.model, self.local_pose, v, a, g, F)
            return ca.Function(c_name(f"rnea_{self.name}"), inputs, [tau], names, ["tau"])

        return self.functions.get(("rnea_generic", with_f_ext), build)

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
        numeric = not any(is_symbolic(x) for x in args)
        sizes = ((q, self.nq, "q"), (v, self.nv, "v"), (a, self.nv, "a"))
        values = []
        for x, n, what in sizes:
            x = as_casadi(x, what)
            if x.numel() != n or (n > 0 and min(x.shape) > 1):
                raise InvalidInput(f"rnea: {what} must have {n} values, got shape {x.shape}")
            values.append(ca.reshape(x, -1, 1))
        values.append(gravity_vector(self.model, gravity))
        if f_ext is not None:
            values.append(f_ext_matrix(self.model, f_ext))
        values = same_type(values)
        out = self._rnea_generic(f_ext is not None)(*values)
        return numeric_out(out, numeric)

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
        g = gravity_vector(self.model, gravity)
        if isinstance(g, ca.MX):
            raise InvalidInput("gravity_torque(None): gravity must be numeric or SX")
        zero = ca.SX(self.nv, 1)
        return rnea_expression(self.model, self.local_pose, zero, zero, ca.SX(g), None)

    def mass_matrix(self, q: Any = None) -> Any:
        """The joint-space inertia matrix ``M(q) = ∂τ/∂a`` (:func:`pinocchio.crba`, full).

        Args:
            q: Configuration (nq); ``None`` for the mirror's symbol :attr:`q`.

        Returns:
            M (nv×nv, symmetric) [kg·m²] / [kg]: ``SX`` for ``q=None`` or symbolic ``q``, numpy
            for numbers. On ``(cos θ, sin θ)`` pairs off the unit circle it is still ``∂τ/∂a`` of
            :meth:`rnea` (and of :func:`pinocchio.rnea`), which Pinocchio's ``crba`` then is not.
        """

        def build() -> ca.Function:
            a = ca.SX.sym("a", self.nv)
            zero = ca.SX(self.nv, 1)
            tau = rnea_expression(self.model, self.local_pose, zero, a, ca.SX(6, 1), None)
            M = ca.jacobian(tau, a)  # τ is linear in a: exact
            return ca.Function(c_name(f"mass_matrix_{self.name}"), [self.q], [M], ["q"], ["M"])

        f = self.functions.get(("mass_matrix",), build)
        if q is None:
            return f(self.q)
        numeric = not is_symbolic(q)
        q = as_casadi(q, "q")
        if q.numel() != self.nq:
            raise InvalidInput(f"mass_matrix: q must have {self.nq} values, got shape {q.shape}")
        return numeric_out(f(ca.reshape(q, -1, 1)), numeric)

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
        numeric = not any(is_symbolic(x) for x in (q, v, tau, gravity))
        tau_c = as_casadi(tau, "tau")
        if tau_c.numel() != self.nv or (self.nv > 0 and min(tau_c.shape) > 1):
            raise InvalidInput(
                f"forward_dynamics: tau must have {self.nv} values, got shape {tau_c.shape}"
            )
        bias = self.rnea(q, v, ca.DM.zeros(self.nv), gravity=gravity)
        M = self.mass_matrix(q if is_symbolic(q) else ca.DM(np.asarray(q, dtype=float)))
        if isinstance(bias, np.ndarray):
            bias = ca.DM(bias)
        if isinstance(M, np.ndarray):
            M = ca.DM(M)
        return numeric_out(solve(M, ca.reshape(tau_c, -1, 1) - bias), numeric)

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
        g = gravity_vector(self.model, gravity)
        if not isinstance(g, ca.DM):
            raise InvalidInput("rnea_function: gravity must be numbers (symbols go to rnea())")
        g_key = tuple(float(x) for x in np.asarray(g.full()).reshape(-1))

        def build() -> ca.Function:
            v = ca.SX.sym("v", self.nv)
            a = ca.SX.sym("a", self.nv)
            g_sx = constant(np.reshape(g_key, (6, 1)))
            tau = ca.densify(rnea_expression(self.model, self.local_pose, v, a, g_sx, None))
            return ca.Function(
                c_name(f"rnea_{self.name}"), [self.q, v, a], [tau], ["q", "v", "a"], ["tau"]
            )

        return self.functions.get(("rnea", g_key), build, backend)

    def gravity_function(self, *, gravity: Any = None, backend: str = "interpreted") -> ca.Function:
        """``casadi.Function`` ``q → tau_g``: the generalised gravity (see :meth:`gravity_torque`).

        Args:
            gravity: Numeric gravity, as in :meth:`rnea`.
            backend: As in :meth:`fk_function`.
        """
        g = gravity_vector(self.model, gravity)
        if not isinstance(g, ca.DM):
            raise InvalidInput("gravity_function: gravity must be numbers")
        g_key = tuple(float(x) for x in np.asarray(g.full()).reshape(-1))

        def build() -> ca.Function:
            tau = ca.densify(self.gravity_torque(gravity=ca.DM(g_key)))
            return ca.Function(c_name(f"gravity_{self.name}"), [self.q], [tau], ["q"], ["tau"])

        return self.functions.get(("gravity", g_key), build, backend)
