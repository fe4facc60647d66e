"""The :class:`Robot` bundle and its loaders (D-H table, URDF file, example-robot-data).

A Robot is one Pinocchio model with its coal collision and visual geometry, the name of its tool
frame, named configurations and, when it came from one, its D-H table. Every analysis in manip is
a function of a Robot; the methods here are conveniences, never a second implementation.
"""

from __future__ import annotations

import dataclasses
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.description.dh import DHTable, load_table
from manip.description.urdf_writer import URDFOptions, urdf_string
from manip.errors import (
    FrameNotFound,
    InvalidInput,
    JointLimitError,
    JointLimitWarning,
    RobotNotFound,
    SpecFileError,
    URDFError,
)
from manip.model.configuration_space import ConfigurationSpace
from manip.model.context import ContextStore, KernelCache, RobotContext
from manip.safety import confine, describe_path, first_line, native_stderr_captured, quote, real
from manip.spatial import FloatArray

#: Joint limit slack [rad] or [m] below which a value counts as inside its limits.
LIMIT_TOLERANCE = 1e-9

#: Frame names tried, in order, as a URDF's tool frame when none is given.
TOOL_FRAME_CANDIDATES = ("tool", "tool0", "tcp", "ee_link", "end_effector", "flange")


@dataclass(frozen=True, eq=False)
class Robot:
    """A manipulator: Pinocchio model, coal geometry, tool frame and named configurations.

    Attributes:
        name: Short name (the catalog name, ``erd:NAME``, or the file's robot name).
        model: The kinematic/dynamic model (constant; never mutated by analyses).
        collision_model: Collision geometry (coal), with self-collision pairs set: every pair of
            geometries on different, non-adjacent bodies that are not in collision in every
            configuration of a seeded sample (see :func:`set_self_collision_pairs`), or the
            pairs an SRDF leaves enabled.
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
        return self._store.kernels.get_or_build(
            "manip.model.configuration_space", lambda: ConfigurationSpace(self.model)
        )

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
        values = _as_vector(values, "joint values")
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
        q = _as_vector(q, "q")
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
        q = _as_vector(q, "q")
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


def _as_vector(values: ArrayLike, what: str) -> FloatArray:
    try:
        if np.iscomplexobj(values):
            raise InvalidInput(f"{what}: expected real numbers, got complex values")
        out = np.asarray(values, dtype=float)
    except InvalidInput:
        raise
    except (TypeError, ValueError):
        raise InvalidInput(f"{what}: expected numbers, got {quote(values)}") from None
    if out.ndim > 1:
        out = out.reshape(-1) if 1 in out.shape else out
    if out.ndim != 1:
        raise InvalidInput(f"{what}: expected a 1-D vector, got shape {out.shape}")
    if not np.all(np.isfinite(out)):
        raise InvalidInput(f"{what}: must be finite (got {quote(out.tolist())})")
    return out


# ---------------------------------------------------------------------- collision pairs
#: Seeded configurations sampled by :func:`set_self_collision_pairs` (plus the neutral one).
COLLISION_SAMPLES = 32
#: Joint limits beyond this count as none (a URDF without limits, a hand-built model).
UNBOUNDED = 1e6


def set_self_collision_pairs(
    model: pin.Model,
    collision_model: pin.GeometryModel,
    *,
    samples: int = COLLISION_SAMPLES,
    seed: int = 0,
) -> None:
    """Enable self-collision pairs: all pairs minus those that can never be meaningful.

    The rules of MoveIt's setup assistant, minus its "never in collision" optimisation: a pair
    is dropped when both geometries hang on the same joint, when their joints are adjacent
    (parent and child), or when the two are in collision in *every* one of a seeded sample of
    configurations (the neutral configuration clipped into the limits, then ``samples`` uniform
    ones inside the limits): parts that overlap by construction, whatever the joints do. A pair
    that touches in some configurations only, at the reference pose or not, stays: that is a
    real contact. The generated D-H arms (:mod:`manip.description.urdf_writer`) are built so that
    no part
    overlaps another non-adjacent one by construction; the sample guards mesh URDFs without an
    SRDF. Deterministic (``seed``); the sampling stops once no candidate is left (≈ 0.5 ms in
    all for a generated arm).

    Args:
        model: The kinematic model.
        collision_model: Its collision geometry; its pairs are replaced.
        samples: Random configurations tried after the neutral one.
        seed: Seed of the sample.
    """
    collision_model.removeAllCollisionPairs()
    geoms = list(collision_model.geometryObjects)
    parents = list(model.parents)
    for i in range(len(geoms)):
        for j in range(i + 1, len(geoms)):
            a, b = geoms[i].parentJoint, geoms[j].parentJoint
            if a == b or parents[a] == b or parents[b] == a:
                continue
            collision_model.addCollisionPair(pin.CollisionPair(i, j))
    n_pairs = len(collision_model.collisionPairs)
    if n_pairs == 0:
        return
    data = model.createData()
    geom_data = pin.GeometryData(collision_model)
    always = list(range(n_pairs))  # pairs in collision in every configuration so far
    for q in _pair_sample(model, samples, seed):
        pin.computeCollisions(model, data, collision_model, geom_data, q, False)
        results = geom_data.collisionResults
        keep = [k for k in always if results[k].isCollision()]
        for k in set(always) - set(keep):
            geom_data.deactivateCollisionPair(k)  # decided: skip it in the next configurations
        always = keep
        if not always:
            return
    for k in reversed(always):
        collision_model.removeCollisionPair(collision_model.collisionPairs[k])


def _pair_sample(model: pin.Model, samples: int, seed: int) -> list[FloatArray]:
    """The neutral configuration clipped into the limits, then seeded uniform ones.

    Bounded coordinates are drawn inside their limits, unbounded ones (limits beyond
    ``UNBOUNDED`` or none) in ±π, a continuous joint's ``cos, sin`` over the circle; other joints
    (free flyer, planar) stay neutral.
    """
    lower, upper = model.lowerPositionLimit, model.upperPositionLimit
    neutral = pin.neutral(model)
    first = neutral.copy()
    rng = np.random.default_rng(seed)
    Q = np.tile(neutral, (samples, 1))
    for joint in list(model.joints)[1:]:
        i, nq, nv = joint.idx_q, joint.nq, joint.nv
        if nq == nv:
            lo, hi = lower[i : i + nq], upper[i : i + nq]
            bounded = (lo > -UNBOUNDED) & (hi < UNBOUNDED)
            first[i : i + nq] = np.where(bounded, np.clip(neutral[i : i + nq], lo, hi), 0.0)
            lo, hi = np.where(bounded, lo, -np.pi), np.where(bounded, hi, np.pi)
            Q[:, i : i + nq] = rng.uniform(lo, hi, (samples, nq))
        elif nq == 2 and nv == 1:
            angle = rng.uniform(-np.pi, np.pi, samples)
            Q[:, i], Q[:, i + 1] = np.cos(angle), np.sin(angle)
    return [first, *Q]


# ---------------------------------------------------------------------- loaders
def from_dh(
    table: DHTable,
    *,
    configurations: Mapping[str, ArrayLike] | None = None,
    options: URDFOptions | None = None,
    source: str = "",
) -> Robot:
    """A Robot generated from a D-H table through its URDF.

    The URDF is written by :func:`manip.description.urdf_writer.urdf_string` and parsed by
    Pinocchio, so the
    model is exactly what any other URDF consumer would see. Velocity and effort limits the table
    does not give are set to ``inf`` in the model (the URDF, which must carry a number, has 0).
    """
    xml = urdf_string(table, options)
    model = pin.buildModelFromXML(xml)
    collision = pin.buildGeomFromUrdfString(model, xml, pin.GeometryType.COLLISION)
    visual = pin.buildGeomFromUrdfString(model, xml, pin.GeometryType.VISUAL)
    velocity = np.array(model.velocityLimit)
    effort = np.array(model.effortLimit)
    for i, link in enumerate(table.links):
        velocity[i] = np.inf if link.velocity is None else link.velocity
        effort[i] = np.inf if link.effort is None else link.effort
    model.velocityLimit = velocity
    model.effortLimit = effort
    set_self_collision_pairs(model, collision)
    return Robot(
        name=table.name,
        model=model,
        collision_model=collision,
        visual_model=visual,
        tool_frame="tool",
        configurations={k: np.asarray(v, dtype=float) for k, v in (configurations or {}).items()},
        dh=table,
        urdf=xml,
        source=source or table.name,
        description=table.description,
    )


def _pick_tool_frame(model: pin.Model, tool_frame: str | None) -> str:
    names = [f.name for f in model.frames]
    if tool_frame is not None:
        if tool_frame not in names:
            raise FrameNotFound(tool_frame, names)
        return tool_frame
    for candidate in TOOL_FRAME_CANDIDATES:
        if candidate in names:
            return candidate
    return names[-1]


def from_urdf(
    path: str | Path,
    *,
    tool_frame: str | None = None,
    package_dirs: list[str] | None = None,
    mesh_roots: list[str | Path] | None = None,
    srdf: str | Path | None = None,
    configurations: Mapping[str, ArrayLike] | None = None,
    name: str | None = None,
) -> Robot:
    """A Robot from a URDF file, parsed by Pinocchio (meshes through coal).

    The file is untrusted input: it is read and checked by
    :func:`manip.description.urdf_input.prepare_urdf`
    first, which confines every mesh reference to the file's own folder and ``mesh_roots`` and
    hands Pinocchio the resolved absolute paths (Pinocchio searches no folder of its own).

    Args:
        path: The URDF file.
        tool_frame: The tool frame; by default the first of ``tool``, ``tool0``, ``tcp``,
            ``ee_link``, ``end_effector``, ``flange`` that exists, else the model's last frame.
        package_dirs: Where ``package://NAME/...`` mesh references resolve (each must lie in an
            allowed folder; by default the allowed folders themselves).
        mesh_roots: Folders besides the file's own from which meshes may be read.
        srdf: An SRDF whose disabled collision pairs and group states are applied.
        configurations: Extra named configurations.
        name: The robot's name (default: the URDF's robot name).

    Raises:
        SpecFileError: missing, unreadable or too large file; a missing mesh.
        UnsafePath: a mesh outside the allowed folders.
        URDFError: an invalid URDF (the element is named) or one Pinocchio cannot parse.
    """
    from manip.description.urdf_input import prepare_urdf

    path = Path(path)
    prepared = prepare_urdf(path, mesh_roots=mesh_roots or (), package_dirs=package_dirs)
    text = prepared.text
    shown = describe_path(path)
    with native_stderr_captured() as noise:
        try:
            model = pin.buildModelFromXML(text)
            collision = pin.buildGeomFromUrdfString(
                model, text, pin.GeometryType.COLLISION, package_dirs=[]
            )
            visual = pin.buildGeomFromUrdfString(
                model, text, pin.GeometryType.VISUAL, package_dirs=[]
            )
        except (ValueError, RuntimeError, MemoryError) as exc:
            failure: BaseException | None = exc
        else:
            failure = None
    if failure is not None:
        first = first_line(str(failure)) or (noise[0] if noise else "parse error")
        raise URDFError(f"{shown}: Pinocchio cannot parse this URDF ({first})") from None
    return _finish_urdf_robot(
        model,
        collision,
        visual,
        tool_frame,
        srdf,
        configurations,
        name or model.name,
        str(path),
        urdf=prepared.text,
        urdf_path=path,
        mesh_roots=prepared.roots,
    )


def _finish_urdf_robot(
    model: pin.Model,
    collision: pin.GeometryModel,
    visual: pin.GeometryModel,
    tool_frame: str | None,
    srdf: str | Path | None,
    configurations: Mapping[str, ArrayLike] | None,
    name: str,
    source: str,
    *,
    urdf: str | None = None,
    urdf_path: Path | None = None,
    description: str = "",
    mesh_roots: tuple[Path, ...] = (),
) -> Robot:
    named: dict[str, Any] = {}
    if srdf is not None:
        collision.addAllCollisionPairs()
        pin.removeCollisionPairs(model, collision, str(srdf))
        pin.loadReferenceConfigurations(model, str(srdf), False)
        for entry in model.referenceConfigurations:
            named[entry.key()] = np.array(entry.data())
    else:
        set_self_collision_pairs(model, collision)
    named.update(configurations or {})
    return Robot(
        name=name,
        model=model,
        collision_model=collision,
        visual_model=visual,
        tool_frame=_pick_tool_frame(model, tool_frame),
        configurations=named,
        urdf=urdf,
        urdf_path=urdf_path,
        source=source,
        description=description,
        mesh_roots=mesh_roots,
    )


#: example-robot-data robots with the settings manip applies: tool frame, joints locked at 0,
#: extra named configurations.
ERD_SETTINGS: dict[str, dict[str, Any]] = {
    "panda": {
        "tool_frame": "panda_hand_tcp",
        "lock": ["panda_finger_joint1", "panda_finger_joint2"],
        "configurations": {
            "ready": [0.0, -np.pi / 4, 0.0, -3 * np.pi / 4, 0.0, np.pi / 2, np.pi / 4]
        },
    },
    "ur3": {"tool_frame": "tool0"},
    "ur5": {
        "tool_frame": "tool0",
        "configurations": {"ready": [0.0, -np.pi / 2, np.pi / 2, -np.pi / 2, -np.pi / 2, 0.0]},
    },
    "ur10": {
        "tool_frame": "tool0",
        "configurations": {"ready": [0.0, -np.pi / 2, np.pi / 2, -np.pi / 2, -np.pi / 2, 0.0]},
    },
}


def erd_names() -> list[str]:
    """Names example-robot-data's loader knows."""
    from example_robot_data import robots_loader

    return sorted(robots_loader.ROBOTS)


def from_example_robot_data(name: str, *, tool_frame: str | None = None) -> Robot:
    """A Robot from example-robot-data (``erd:panda``, ``erd:ur5``, ``erd:ur10``, …).

    The Panda's finger joints are locked at 0 (``pinocchio.buildReducedModel``) so it is a 7-DOF
    arm whose tool frame is ``panda_hand_tcp``; UR arms use ``tool0``. Collision pairs and named
    configurations come from the robot's SRDF when it has one.

    Raises:
        RobotNotFound: not an example-robot-data robot (close names suggested).
    """
    from example_robot_data import robots_loader

    if name not in robots_loader.ROBOTS:
        raise RobotNotFound(
            f"erd:{name}",
            [f"erd:{n}" for n in robots_loader.ROBOTS],
            f"example-robot-data has {len(robots_loader.ROBOTS)} robots, e.g. "
            + ", ".join(f"erd:{n}" for n in ERD_SETTINGS),
        )
    loader = robots_loader.ROBOTS[name]()
    settings = ERD_SETTINGS.get(name, {})
    model, collision, visual = (
        loader.robot.model,
        loader.robot.collision_model,
        loader.robot.visual_model,
    )
    srdf = getattr(loader, "srdf_path", None)
    srdf = srdf if srdf and Path(srdf).exists() else None
    named: dict[str, Any] = {}
    if srdf is not None:
        collision.addAllCollisionPairs()
        pin.removeCollisionPairs(model, collision, srdf)
        pin.loadReferenceConfigurations(model, srdf, False)
        named = {e.key(): np.array(e.data()) for e in model.referenceConfigurations}
    lock = settings.get("lock", [])
    if lock:
        ids = [model.getJointId(j) for j in lock]
        keep = [model.joints[i].idx_q for i in range(1, model.njoints) if i not in ids]
        q_lock = pin.neutral(model)
        model, (collision, visual) = pin.buildReducedModel(model, [collision, visual], ids, q_lock)
        named = {k: v[keep] for k, v in named.items()}
    if srdf is None:
        set_self_collision_pairs(model, collision)
    named.update(
        {k: np.asarray(v, dtype=float) for k, v in settings.get("configurations", {}).items()}
    )
    urdf_path = Path(loader.df_path) if getattr(loader, "df_path", None) else None
    roots = (real(loader.model_path),)
    for geometry in (*collision.geometryObjects, *visual.geometryObjects):
        if geometry.meshPath and Path(geometry.meshPath).suffix:
            confine(geometry.meshPath, roots, f"erd:{name} geometry {geometry.name!r}")
    return Robot(
        name=f"erd:{name}",
        model=model,
        collision_model=collision,
        visual_model=visual,
        tool_frame=_pick_tool_frame(model, tool_frame or settings.get("tool_frame")),
        configurations=named,
        urdf_path=urdf_path,
        source=f"erd:{name}",
        description=f"example-robot-data robot {name!r}"
        + (f" (URDF {urdf_path.name})" if urdf_path else ""),
        mesh_roots=roots,
    )


def load(
    spec: str | Path | DHTable | Robot,
    *,
    tool_frame: str | None = None,
    mesh_roots: list[str | Path] | None = None,
) -> Robot:
    """Load a robot from a spec.

    Args:
        spec: A built-in arm's name (``manip robots`` lists them), a path to a D-H YAML file
            (``.yaml``/``.yml``), a path to a URDF file (``.urdf``/``.xml``), ``erd:NAME`` for an
            example-robot-data robot, a :class:`~manip.description.dh.DHTable`, or a Robot
            (returned as is).
        tool_frame: Override the tool frame (URDF and example-robot-data robots).
        mesh_roots: Folders besides a URDF's own from which its meshes may be read.

    Returns:
        The Robot.

    Raises:
        RobotNotFound: an unknown name (close names suggested).
        SpecFileError: a missing or unreadable file, YAML syntax error, unknown file type.
        InvalidDHTable: a D-H file that is not a valid table.
        URDFError: a URDF that Pinocchio cannot parse.
    """
    from manip.description import catalog

    if isinstance(spec, Robot):
        return spec
    if isinstance(spec, DHTable):
        return from_dh(spec)
    if not isinstance(spec, (str, Path)):
        raise InvalidInput(f"robot spec must be a name or a path, got {type(spec).__name__}")
    text = str(spec)
    if not text.strip():
        raise InvalidInput("robot spec is empty (give a built-in arm's name, a file or erd:NAME)")
    if "\x00" in text:
        raise InvalidInput(f"robot spec {quote(text)}: a NUL byte is not allowed")
    if text.startswith("erd:"):
        return from_example_robot_data(text[4:], tool_frame=tool_frame)
    if isinstance(spec, str) and spec in catalog.ARMS:
        entry = catalog.arm(spec)
        robot = from_dh(entry.table, configurations=entry.configurations, source=spec)
        if tool_frame is not None:
            robot = dataclasses.replace(robot, tool_frame=tool_frame)
        return robot
    path = Path(text)
    suffix = path.suffix.lower()
    try:
        return _load_file(path, suffix, text, tool_frame, mesh_roots)
    except OSError as exc:  # a name too long for the file system, a loop of links, …
        raise SpecFileError(f"{describe_path(path)}: {exc.strerror or exc}") from None


def _load_file(
    path: Path,
    suffix: str,
    text: str,
    tool_frame: str | None,
    mesh_roots: list[str | Path] | None,
) -> Robot:
    from manip.description import catalog

    if suffix in (".yaml", ".yml"):
        table = load_table(path)
        return from_dh(table, source=text)
    if suffix in (".urdf", ".xml"):
        return from_urdf(path, tool_frame=tool_frame, mesh_roots=mesh_roots)
    if path.is_dir():
        raise SpecFileError(f"{describe_path(path)}: is a folder, expected a .yaml or .urdf file")
    if path.exists():
        raise SpecFileError(
            f"{describe_path(path)}: unknown robot file type {quote(suffix or '(none)')} "
            "(expected .yaml, .yml, .urdf)"
        )
    if "/" in text or "\\" in text or suffix:
        raise SpecFileError(f"{describe_path(path)}: no such file")
    raise RobotNotFound(text, list(catalog.ARMS))
