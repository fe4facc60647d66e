"""The canvas a :class:`~manip.render.scene.Scene` draws on: recorded commands, placed by FK.

Every ``add_*`` method of a scene (each concept in its own module: arms, points, singularities,
animation, obstacles, page) draws through one :class:`Canvas`: it records MeshCat commands
(:class:`~manip.render.scene.recording.Recorder`), places geometry by Pinocchio's forward
kinematics on its own scratch data, keeps the bounds of what is drawn (for the camera) and the
node names in use. :class:`SceneBase` declares what those modules share of the scene.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin
from meshcat.animation import Animation
from meshcat.commands import SetProperty, SetTransform
from meshcat.path import Path as MeshcatPath

from manip.model.robot import Robot
from manip.render.scene.checks import safe_name
from manip.render.scene.recording import Recorder
from manip.spatial import FloatArray

if TYPE_CHECKING:
    from manip.model.collision import CollisionWorld


@dataclass(frozen=True)
class Node:
    """A scene node that moves with the arm: a visual geometry or a frame."""

    path: str
    kind: str  # "geom" (index into the visual GeometryData) or "frame" (model frame index)
    index: int


@dataclass(frozen=True)
class Legend:
    """A colour scale shown in the page's overlay.

    Attributes:
        title: What the colours mean (with units).
        vmin: Value at the left end.
        vmax: Value at the right end.
        stops: CSS colours from left to right.
    """

    title: str
    vmin: float
    vmax: float
    stops: tuple[str, ...]


def meshcat_path(path: str) -> MeshcatPath:
    """The MeshCat path of a ``/``-separated node path."""
    return MeshcatPath(tuple(p for p in path.split("/") if p))


def set_property(path: str, key: str, value: Any) -> SetProperty:
    """A ``set_property`` command of a node."""
    return SetProperty(key, value, meshcat_path(path))


class Canvas:
    """The recorded commands of one scene and the state its drawing methods share.

    Args:
        robot: The robot drawn.

    Attributes:
        robot: The robot.
        recorder: The MeshCat commands of the content, in order.
        model: The robot's kinematic model.
        data: Scratch data of the forward kinematics (placed by :meth:`place`).
        geometry_data: Scratch placements of the visual geometry.
        length: Characteristic length of the arm [m] (its reach bound): sizes triads and
            markers.
        arms: The arms drawn, by name: their moving nodes.
        names: Node names in use (see :meth:`unique`).
        bounds: Points [m] of everything drawn (chunks of shape (n, 3)).
        arm_bounds: Points [m] of the arms.
        point_materials: Lowered materials of point clouds and their world sizes [m] (their
            screen size is set for the camera's field of view when the page is made).
        animation: The keyframes of the trajectories (``None`` before the first).
        loop: Repeat the animation forever.
        camera: The camera settings of :meth:`Scene.set_camera`.
        world: The collision world whose obstacles the scene draws (``None`` until one is
            given or obstacles are added).
    """

    def __init__(self, robot: Robot) -> None:
        from manip.workspace.grid import reach_bound

        self.robot = robot
        self.recorder = Recorder()
        self.model = robot.model
        self.data = self.model.createData()
        self.geometry_data = pin.GeometryData(robot.visual_model)
        self.arms: dict[str, list[Node]] = {}
        self.names: set[str] = set()
        self.bounds: list[np.ndarray] = []
        self.arm_bounds: list[np.ndarray] = []
        self.animation: Animation | None = None
        self.point_materials: list[tuple[dict[str, Any], float]] = []
        self.loop = True
        self.camera: dict[str, Any] = {
            "azimuth": -35.0,
            "elevation": 22.0,
            "fov": 40.0,
            "fit": "all",
            "target": None,
            "distance": None,
        }
        self.world: CollisionWorld | None = None
        _, reach = reach_bound(robot, robot.frame_id())
        self.length = float(max(reach, 0.05))

    def place(self, q: FloatArray) -> None:
        """Forward kinematics at ``q``: joint, frame and visual geometry placements."""
        pin.forwardKinematics(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)
        pin.updateGeometryPlacements(
            self.model, self.data, self.robot.visual_model, self.geometry_data
        )

    def pose(self, node: Node) -> FloatArray:
        """The 4×4 world pose of a node at the last :meth:`place`."""
        if node.kind == "geom":
            return self.geometry_data.oMg[node.index].homogeneous
        return self.data.oMf[node.index].homogeneous

    def set_object(self, path: str, obj: Any) -> None:
        """Record a ``set_object`` command (``obj``: anything with ``lower()``)."""
        self.recorder.send({"type": "set_object", "path": path, "object": obj.lower()})

    def set_transform(self, path: str, T: FloatArray) -> None:
        """Record a ``set_transform`` command (``T``: 4×4 pose [m])."""
        self.recorder.send(SetTransform(np.asarray(T, dtype=float), meshcat_path(path)))

    def add_bounds(self, points: np.ndarray, arm: bool = False) -> None:
        """Points [m] the camera should frame (``arm``: they belong to an arm)."""
        points = np.asarray(points, dtype=float).reshape(-1, 3)
        self.bounds.append(points)
        if arm:
            self.arm_bounds.append(points)

    def unique(self, name: str) -> str:
        """A node name not used yet: ``name``, else ``name_2``, ``name_3``, …"""
        base = safe_name(name)
        candidate, k = base, 2
        while candidate in self.names:
            candidate, k = f"{base}_{k}", k + 1
        self.names.add(candidate)
        return candidate


class SceneBase:
    """What the drawing modules of :class:`~manip.render.scene.Scene` share of a scene (set
    by ``Scene.__init__``)."""

    robot: Robot
    title: str
    grid: bool
    legends: list[Legend]
    items: list[str]
    canvas: Canvas

    @property
    def length(self) -> float:
        """Characteristic length of the arm [m] (its reach bound): sizes triads and markers."""
        return self.canvas.length

    @length.setter
    def length(self, value: float) -> None:
        self.canvas.length = float(value)


__all__ = ["Canvas", "Legend", "Node", "SceneBase", "meshcat_path", "set_property"]
