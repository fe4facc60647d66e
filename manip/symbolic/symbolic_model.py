"""The CasADi mirror of a Pinocchio model: :class:`SymbolicModel` and :func:`mirror`.

:func:`mirror` returns a :class:`SymbolicModel` whose ``q`` is a CasADi ``SX`` symbol of length
``nq``; every pose, Jacobian and error vector is an ``SX`` expression of ``q``, built on demand
and memoised, and the ``casadi.Function`` builders (pose, pose + Jacobian, one IK step, and the
dynamics of :class:`~manip.symbolic.rnea.DynamicsMethods`) take a ``backend``
(:mod:`manip.symbolic.backends`).

Kinematics. ``oMi[j] = oMi[parent(j)] · jointPlacement[j] · M_j(q)`` and ``oMf = oMi[parent] ·
frame.placement``, exactly what :func:`pinocchio.forwardKinematics` and
:func:`pinocchio.updateFramePlacement` compute. The poses, the local joint frames and the frame
Jacobians are not built here: they are :mod:`manip.codegen`'s trace of the model (the same
expressions batch FK runs in numpy and C), lowered to ``SX`` by
:mod:`manip.codegen.casadi_lower`. So constants are folded in one place: the coefficients of
the placements within ``1e-14`` of 0 or ±1 are snapped (the ``2.2e-16`` of ``rpy="-1.5708 0
0"``), zeros are structural (no operation at all) and unit factors cost nothing, so the
expressions stay small (the Panda's tool pose is 174 CasADi instructions, pose + Jacobian 292).
What the trace does not model lives next door: RNEA (:mod:`manip.symbolic.rnea`, spatial
algebra on the traced local frames), the configuration-space operations
(:mod:`manip.symbolic.configuration`) and the Lie-group helpers (:mod:`manip.symbolic.se3`).

Jacobians. :meth:`SymbolicModel.frame_jacobian` is the geometric Jacobian built from the joint
axes, in Pinocchio's conventions (rows: linear, then angular): ``"aligned"``
(``LOCAL_WORLD_ALIGNED``; revolute column ``[ω × (p_f − p_j); ω]``, ``ω = R_j a``), ``"world"``
(``WORLD``; ``[p_j × ω; ω]``) and ``"local"`` (``LOCAL``; the aligned one in the frame's axes).
It is *not* ``casadi.jacobian(position, q)`` when a joint has ``nq ≠ nv`` (continuous joints
and the planar base carry ``(cos θ, sin θ)`` pairs): it is the derivative with respect to the
tangent ``v`` at ``q ⊕ v``, ``v = 0`` (:meth:`SymbolicModel.integrate`).

Supported joints: the traced families (:data:`manip.codegen.trace.TRACED_FAMILIES`, read
from :func:`manip.model.joints.joint_kind`): revolute about X/Y/Z and any axis, continuous
revolute about any axis (``q = (cos θ, sin θ)``), prismatic along X/Y/Z and any axis,
translation and planar (``q = (x, y, cos θ, sin θ)``, ``v = (vx, vy, ω)`` in the joint's moving
frame). As in Pinocchio, ``(cos θ, sin θ)`` pairs are used as given (not normalised). Another
joint type (free-flyer, spherical, helical, universal, composite, mimic, …) raises
:class:`~manip.codegen.trace.UnsupportedJoint` (an :class:`~manip.errors.InvalidInput`) naming
the joint and its type as soon as an expression needs it (a frame on another branch is fine).
"""

from __future__ import annotations

import threading
from typing import Any

import casadi as ca
import numpy as np
import pinocchio as pin

from manip.codegen.casadi_lower import CasadiLowering, SXPose
from manip.codegen.jacobian_references import check_reference
from manip.codegen.trace import JACOBIAN_REFERENCES, KinematicTracer
from manip.errors import FrameNotFound, InvalidInput
from manip.model.context import CacheSlot, KernelCache
from manip.spatial import FloatArray
from manip.symbolic import configuration
from manip.symbolic.backends import FunctionMemo
from manip.symbolic.rnea import DynamicsMethods
from manip.symbolic.se3 import left_jacobian_inverse, pose_error
from manip.symbolic.values import as_casadi, c_name

__all__ = ["REFERENCES", "Frame", "MIRRORS", "SymbolicModel", "mirror"]

#: Valid ``reference`` values of the Jacobians (Pinocchio's names in brackets): ``"aligned"``
#: (LOCAL_WORLD_ALIGNED), ``"world"`` (WORLD), ``"local"`` (LOCAL).
REFERENCES = JACOBIAN_REFERENCES

#: A frame, by name or by index in ``model.frames``.
Frame = str | int


class SymbolicModel(DynamicsMethods):
    """CasADi ``SX`` mirror of a Pinocchio model (build it with :func:`mirror`).

    Expressions are built on demand and memoised; the model must not change afterwards.

    Attributes:
        model: The Pinocchio model mirrored (not modified).
        q: The configuration symbol, ``SX`` of size ``nq`` [rad] / [m] (``(cos θ, sin θ)`` pairs
            for continuous and planar joints).
        name: A short name (the robot's), used in Function names.
        tool_frame: The default frame (the robot's tool frame), or ``None`` for a bare model.
        functions: The ``casadi.Function`` objects built so far, per backend.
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
        self._lock = threading.RLock()
        self.functions = FunctionMemo(self._lock)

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

    def local_pose(self, j: int) -> SXPose:
        """``liMi[j] = jointPlacement[j] · M_j(q)``: joint ``j``'s frame in its parent's (memoised;
        raises :class:`~manip.codegen.trace.UnsupportedJoint` for an unsupported joint)."""
        found = self._liMi.get(j)
        if found is None:
            with self._lock:  # the tracer and the lowering grow in place
                found = self._liMi.get(j)
                if found is None:
                    found = self._liMi[j] = self._lowering.pose(self._tracer.local(j))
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
        reference = check_reference(reference)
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
    ) -> tuple[ca.SX, ca.SX]:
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
        T_target = as_casadi(T_target, "T_target")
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
    def _configuration(self, kind: str) -> ca.Function:
        """The Function of ``"integrate"`` or ``"difference"`` (memoised)."""
        return self.functions.get(
            ("config", kind),
            lambda: configuration.configuration_function(self.model, kind, self.name),
        )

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
        return configuration.apply(
            self._configuration("integrate"), "integrate", q, v, (self.nq, self.nv)
        )

    def difference(self, q0: Any, q1: Any) -> Any:
        """``q1 ⊖ q0``: the tangent ``v`` with ``q0 ⊕ v = q1`` (:func:`pinocchio.difference`).

        Args:
            q0: Start configuration (nq).
            q1: End configuration (nq).

        Returns:
            The tangent (nv) [rad] / [m]: ``SX``/``MX`` for symbolic inputs, numpy for numbers.
        """
        return configuration.apply(
            self._configuration("difference"), "difference", q0, q1, (self.nq, self.nq)
        )

    # -------------------------------------------------------------- Function builders
    def fk_function(
        self, frame: Frame | None = None, *, backend: str = "interpreted"
    ) -> ca.Function:
        """``casadi.Function`` ``q → T``: the frame's world pose, dense 4×4 [m].

        Args:
            frame: Frame name or index (the tool frame for ``None``).
            backend: ``"interpreted"`` (the ``SX`` function, differentiable and embeddable),
                ``"compiled"`` or ``"auto"`` (see :func:`~manip.symbolic.backends.compiled`).

        Raises:
            FrameNotFound: unknown frame name.
            InvalidInput: unknown backend or an unsupported joint type.
            CompilerNotFound: ``backend="compiled"`` and no C compiler.
            CompilationFailed: ``backend="compiled"`` and the generated code does not build.
        """
        fid = self.frame_id(frame)
        name = c_name(f"fk_{self.model.frames[fid].name}")

        def build() -> ca.Function:
            T = ca.densify(self._frame(fid).homogeneous())
            return ca.Function(name, [self.q], [T], ["q"], ["T"])

        return self.functions.get(("fk", fid), build, backend)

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
        reference = check_reference(reference)
        fid = self.frame_id(frame)
        name = c_name(f"jacobian_{self.model.frames[fid].name}_{reference}")

        def build() -> ca.Function:
            T = ca.densify(self._frame(fid).homogeneous())
            J = ca.densify(self.frame_jacobian(fid, reference))
            return ca.Function(name, [self.q], [T, J], ["q"], ["T", "J"])

        return self.functions.get(("jacobian", fid, reference), build, backend)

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
        name = c_name(f"ik_step_{self.model.frames[fid].name}")

        def build() -> ca.Function:
            T_target = ca.SX.sym("T_target", 4, 4)
            damping = ca.SX.sym("damping")
            e, E = self.frame_error(fid, T_target)
            A = ca.mtimes(E, E.T) + damping * ca.SX.eye(6)
            dv = -ca.mtimes(E.T, ca.solve(A, e))
            q_next = self._configuration("integrate")(self.q, dv)
            return ca.Function(
                name,
                [self.q, T_target, damping],
                [q_next, e],
                ["q", "T_target", "damping"],
                ["q_next", "error"],
            )

        return self.functions.get(("ik_step", fid), build, backend)

    def __repr__(self) -> str:
        return f"SymbolicModel({self.name!r}, nq={self.nq}, nv={self.nv})"


#: A Robot's mirror in its :class:`~manip.model.context.KernelCache` (key: the model's ``id``).
MIRRORS: CacheSlot[SymbolicModel] = CacheSlot("symbolic.mirror")


def mirror(robot_or_model: Any) -> SymbolicModel:
    """The CasADi mirror of a Robot (cached in ``robot.cache``) or of a bare Pinocchio model.

    Args:
        robot_or_model: A :class:`~manip.model.robot.Robot` (its tool frame becomes the default
            frame; the mirror is built once per process and kept in its
            :class:`~manip.model.context.KernelCache`) or a :class:`pinocchio.Model` (a new
            mirror each call).

    Returns:
        The :class:`SymbolicModel`.

    Raises:
        InvalidInput: neither a Robot nor a pinocchio.Model.
    """
    if isinstance(robot_or_model, pin.Model):
        return SymbolicModel(robot_or_model)
    model = getattr(robot_or_model, "model", None)
    cache = getattr(robot_or_model, "cache", None)
    if not isinstance(model, pin.Model) or not isinstance(cache, KernelCache):
        raise InvalidInput(
            f"mirror: expected a Robot or a pinocchio.Model, got {type(robot_or_model).__name__}"
        )
    return cache.get_or_build(
        MIRRORS(id(model)),
        lambda: SymbolicModel(
            model,
            name=str(getattr(robot_or_model, "name", "") or ""),
            tool_frame=getattr(robot_or_model, "tool_frame", None),
        ),
    )
