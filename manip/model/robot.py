"""The :class:`Robot` bundle: an immutable, picklable model with its geometry and description.

A Robot is one Pinocchio model with its coal collision and visual geometry, the name of its tool
frame, named configurations and, when it came from one, its D-H table. Every analysis in manip is
a function of a Robot; the methods here are conveniences, never a second implementation.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.description.dh import DHTable
from manip.errors import (
    FrameNotFound,
    InvalidInput,
    JointLimitError,
    JointLimitWarning,
)
from manip.model.configuration_space import ConfigurationSpace
from manip.model.context import CacheSlot, ContextStore, KernelCache, RobotContext
from manip.safety import quote
from manip.spatial import FloatArray
from manip.validate import vector

#: Joint limit slack [rad] or [m] below which a value counts as inside its limits.
LIMIT_TOLERANCE = 1e-9

#: The configuration space of a robot's model, in its kernel cache.
SPACE: CacheSlot[ConfigurationSpace] = CacheSlot("model.configuration_space")


@dataclass(frozen=True, eq=False)
class Robot:
    """A manipulator: Pinocchio model, coal geometry, tool frame and named configurations.

    Attributes:
        name: Short name (the catalog name, ``erd:NAME``, or the file's robot name).
        model: The kinematic/dynamic model (constant; never mutated by analyses).
        collision_model: Collision geometry (coal), with self-collision pairs set: every pair of
            geometries on different, non-adjacent bodies that are not in collision in every
            configuration of a seeded sample (see
            :func:`manip.model.self_collision.set_self_collision_pairs`), or the pairs an SRDF
            leaves enabled.
        visual_model: Visual geometry.
        tool_frame: Name of the tool frame in ``model``.
        configurations: Named configurations (each of length ``model.nq``); always has ``zero``.
        dh: The D-H table the model was generated from, or ``None``.
        urdf: The URDF text the model was parsed from (``None`` when loaded from a file path
            that Pinocchio read directly; see ``urdf_path``).
        urdf_path: The URDF file, when the model came from one.
        source: The spec that :func:`load` was given.
        description: Where the robot's numbers come from.
        mesh_roots: The folders the model's mesh files were confined to when it was read
            (empty for generated arms, whose geometry is primitive); the renderer reads no
            mesh outside them.
    """

    name: str
    model: pin.Model
    collision_model: pin.GeometryModel
    visual_model: pin.GeometryModel
    tool_frame: str
    configurations: dict[str, FloatArray] = field(default_factory=dict)
    dh: DHTable | None = None
    urdf: str | None = None
    urdf_path: Path | None = None
    source: str = ""
    description: str = ""
    mesh_roots: tuple[Path, ...] = ()
    _store: ContextStore = field(default_factory=ContextStore, init=False, repr=False)

    def __post_init__(self) -> None:
        self.frame_id(self.tool_frame)  # raises FrameNotFound early
        configurations = {"zero": pin.neutral(self.model)}
        configurations.update(self.configurations)
        configurations = {k: np.asarray(v, dtype=float) for k, v in configurations.items()}
        for q in configurations.values():
            q.setflags(write=False)
        object.__setattr__(self, "configurations", configurations)
        for key, q in self.configurations.items():
            if q.shape != (self.model.nq,):
                raise InvalidInput(f"configuration {key!r} has {q.size} values, expected {self.nq}")

    # ------------------------------------------------------------------ sizes and names
    @property
    def nq(self) -> int:
        """Length of a configuration vector."""
        return int(self.model.nq)

    @property
    def nv(self) -> int:
        """Number of degrees of freedom (length of a velocity vector)."""
        return int(self.model.nv)

    @property
    def dof(self) -> int:
        """Degrees of freedom (same as :attr:`nv`)."""
        return int(self.model.nv)

    @property
    def joint_names(self) -> list[str]:
        """Names of the moving joints, in configuration order."""
        return [str(n) for n in list(self.model.names)[1:]]

    @property
    def lower(self) -> FloatArray:
        """Lower position limits (length ``nq``) [rad] or [m]."""
        return np.array(self.model.lowerPositionLimit, dtype=float)

    @property
    def upper(self) -> FloatArray:
        """Upper position limits (length ``nq``) [rad] or [m]."""
        return np.array(self.model.upperPositionLimit, dtype=float)

    @property
    def frame_names(self) -> list[str]:
        """Names of every frame of the model (bodies, joints, fixed frames)."""
        return [f.name for f in self.model.frames]

    def frame_id(self, name: str | None = None) -> int:
        """Index of a frame in ``model.frames`` (the tool frame when ``name`` is ``None``).

        Raises:
            FrameNotFound: listing the valid frame names.
        """
        name = self.tool_frame if name is None else name
        if not isinstance(name, str) or not self.model.existFrame(name):
            raise FrameNotFound(str(name), self.frame_names)
        return int(self.model.getFrameId(name))

    @property
    def context(self) -> RobotContext:
        """This thread's scratch space (``pinocchio.Data``, ``GeometryData``): see
        :mod:`manip.model.context`."""
        return self._store.context(self.model, self.collision_model, self.visual_model)

    @property
    def data(self) -> pin.Data:
        """This thread's scratch :class:`pinocchio.Data` (each thread has its own)."""
        return self._store.context(self.model, self.collision_model, self.visual_model).data

    @property
    def cache(self) -> KernelCache:
        """Derived evaluators (compiled kernels, symbolic mirrors, …) shared by this process's
        threads; dropped when the robot is pickled and rebuilt on use."""
        return self._store.kernels

    @property
    def space(self) -> ConfigurationSpace:
        """The configuration space (:class:`manip.model.ConfigurationSpace`) of the model."""
        return self._store.kernels.get_or_build(SPACE(), lambda: ConfigurationSpace(self.model))

    def joint_types(self) -> list[str]:
        """Each joint's family: ``"revolute"``, ``"continuous"``, ``"prismatic"``, ``"planar"``,
        ``"free_flyer"``, ``"spherical"`` or ``"translation"`` (:mod:`manip.model.joints`)."""
        return self.space.families

    # ------------------------------------------------------------------ configurations
    def configuration(self, name: str) -> FloatArray:
        """A named configuration (a copy).

        Raises:
            InvalidInput: unknown name (the message lists the valid ones).
        """
        if not isinstance(name, str) or name not in self.configurations:
            raise InvalidInput(
                f"unknown configuration {quote(name)} (valid: {', '.join(self.configurations)})"
            )
        return self.configurations[name].copy()

    def q_from_joint_values(self, values: ArrayLike) -> FloatArray:
        """A configuration from one value per degree of freedom [rad] / [m].

        Identical to ``values`` for arms whose joints all have one coordinate; a continuous
        joint's angle θ becomes its ``(cos θ, sin θ)`` pair, a planar base's ``(x, y, θ)`` its
        ``(x, y, cos θ, sin θ)``, a free-flyer's position and rotation vector its position and
        quaternion (:meth:`manip.model.ConfigurationSpace.to_q`).

        Raises:
            InvalidInput: wrong count or a non-finite value.
        """
        values = vector(values, "joint values")
        if values.size != self.nv:
            raise InvalidInput(
                f"{self.name} has {self.nv} joints ({', '.join(self.joint_names)}), "
                f"got {values.size} joint values"
            )
        return self.space.to_q(values)

    def joint_values(self, q: ArrayLike) -> FloatArray:
        """One value per degree of freedom from a configuration [rad] / [m].

        The inverse of :meth:`q_from_joint_values`: a continuous joint's ``(cos θ, sin θ)`` pair
        becomes ``θ = atan2(sin θ, cos θ)``.

        Raises:
            InvalidInput: wrong length or a non-finite value.
        """
        q = vector(q, "q")
        if q.size != self.nq:
            raise InvalidInput(f"{self.name} needs {self.nq} configuration values, got {q.size}")
        return self.space.to_values(q)

    def check_q(self, q: ArrayLike, *, limits: str = "warn") -> FloatArray:
        """Validate a configuration at a public entry point.

        Args:
            q: Configuration, length ``nq``.
            limits: What to do when q is outside the joint limits: ``"warn"`` (issue a
                :class:`JointLimitWarning` and go on; used where the answer is still meaningful,
                e.g. forward kinematics), ``"raise"`` (:class:`JointLimitError`), ``"ignore"``.

        Returns:
            ``q`` as a float array.

        Raises:
            InvalidInput: wrong length or a NaN/inf value.
            JointLimitError: outside the limits with ``limits="raise"``.
        """
        if limits not in ("warn", "raise", "ignore"):
            raise InvalidInput(f"limits: expected 'warn', 'raise' or 'ignore', got {quote(limits)}")
        q = vector(q, "q")
        if q.size != self.nq:
            raise InvalidInput(
                f"{self.name} needs {self.nq} joint values ({', '.join(self.joint_names)}), "
                f"got {q.size}"
            )
        if limits != "ignore":
            bad = self.limit_violations(q)
            if bad:
                message = self._violation_message(bad)
                if limits == "raise":
                    name, value, lower, upper = bad[0]
                    raise JointLimitError(
                        message, joint=name, value=value, lower=lower, upper=upper
                    )
                warnings.warn(message, JointLimitWarning, stacklevel=2)
        return q

    def limit_violations(self, q: FloatArray) -> list[tuple[str, float, float, float]]:
        """``(joint name, value, lower, upper)`` of every limited coordinate outside its limits
        (by more than :data:`LIMIT_TOLERANCE`)."""
        space = self.space
        lower, upper = space.lower, space.upper
        if bool(np.all(q >= lower - LIMIT_TOLERANCE) and np.all(q <= upper + LIMIT_TOLERANCE)):
            return []  # the common case, without a loop over the joints
        bad = []
        for slot in space.slots:
            for k in range(slot.kind.nq if slot.kind.bounded else 0):
                i = slot.idx_q + k
                if q[i] < lower[i] - LIMIT_TOLERANCE or q[i] > upper[i] + LIMIT_TOLERANCE:
                    bad.append((slot.name, float(q[i]), float(lower[i]), float(upper[i])))
        return bad

    def limit_violation(self, q: FloatArray) -> str:
        """A one-line description of the joint limits ``q`` violates, or ``""``."""
        return self._violation_message(self.limit_violations(q))

    def _violation_message(self, bad: list[tuple[str, float, float, float]]) -> str:
        if not bad:
            return ""
        parts = [f"{name}={value:.6g} not in [{lo:.6g}, {hi:.6g}]" for name, value, lo, hi in bad]
        return f"{self.name}: outside joint limits: {'; '.join(parts)}"

    def __repr__(self) -> str:
        kind = f"{self.dh.convention} D-H" if self.dh is not None else "URDF"
        return f"Robot({self.name!r}, dof={self.dof}, tool={self.tool_frame!r}, from {kind})"
