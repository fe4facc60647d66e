"""Loading: the only place where a string (a name, a file, ``erd:NAME``) becomes a Robot.

:func:`load` takes a built-in arm's name, a D-H YAML file, a URDF file, ``erd:NAME`` for an
example-robot-data robot, a :class:`~manip.description.dh.DHTable` or a Robot;
:func:`from_dh`, :func:`from_urdf` and :func:`from_example_robot_data` are its three routes.
Analyses take Robots, never specs.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.description.dh import DHTable, load_table
from manip.description.urdf import URDFOptions, urdf_string
from manip.errors import FrameNotFound, InvalidInput, RobotNotFound, SpecFileError, URDFError
from manip.model.robot import Robot
from manip.model.self_collision import set_self_collision_pairs
from manip.safety import confine, describe_path, first_line, native_stderr_captured, quote, real

__all__ = [
    "ERD_SETTINGS",
    "TOOL_FRAME_CANDIDATES",
    "erd_names",
    "from_dh",
    "from_example_robot_data",
    "from_urdf",
    "load",
]

#: Frame names tried, in order, as a URDF's tool frame when none is given.
TOOL_FRAME_CANDIDATES = ("tool", "tool0", "tcp", "ee_link", "end_effector", "flange")


def from_dh(
    table: DHTable,
    *,
    configurations: Mapping[str, ArrayLike] | None = None,
    options: URDFOptions | None = None,
    source: str = "",
) -> Robot:
    """A Robot generated from a D-H table through its URDF.

    The URDF is written by :func:`manip.description.urdf.urdf_string` and parsed by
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
    :func:`manip.description.urdf.reading.prepare_urdf`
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
    from manip.description.urdf.reading import prepare_urdf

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
