"""The :class:`Scene`: arms, frames, workspaces, ellipsoids, singularities, motions, obstacles.

A scene is a list of MeshCat commands recorded in-process (see :mod:`manip.render.scene.recording`);
every ``add_*`` method draws a result computed elsewhere in manip and places geometry by forward
kinematics (Pinocchio), nothing more.
"""

from __future__ import annotations

import html
import math
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
from meshcat.animation import Animation
from meshcat.commands import SetProperty, SetTransform
from meshcat.path import Path as MeshcatPath
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.model.collision import obstacle_objects
from manip.model.robot import Robot
from manip.render.scene import geometry as geo
from manip.render.scene.options import (
    CLIP_FPS,
    COLOR_BY,
    CUTS,
    DRAWABLE_TASKS,
    ELLIPSOID_COLOR,
    OBSTACLE_COLOR,
    PATH_COLOR,
    SINGULAR_COLOR,
)
from manip.render.scene.recording import Lowered, Recorder, scene_html
from manip.safety import quote, write_text
from manip.spatial import FloatArray


@dataclass(frozen=True)
class _Node:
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


class Scene:
    """A 3-D scene of one robot, built fluently and saved as one self-contained HTML file.

    ::

        from manip.render.scene import Scene
        Scene(robot).add_configuration(q).add_workspace(result).add_trajectory(traj).save(
            "scene.html"
        )

    Each ``add_*`` method returns the scene. :meth:`save` writes a page that opens from disk
    with no server and no network (the MeshCat viewer is inlined, meshes are embedded);
    :meth:`show` replays the same commands into a live MeshCat viewer.

    Args:
        robot: The robot (or a spec for :func:`manip.load`).
        title: Page title and overlay heading (default: the robot's name).
        grid: Draw grid lines parallel to the base XY plane at the foot of the arm (its lowest
            geometry, or z = 0 if that is higher), spaced 1, 2, 2.5 or 5 × 10^k m, about a
            quarter of the scene's radius.

    Attributes:
        robot: The robot.
        title: The title.
        legends: Colour scales shown in the overlay.
        items: One line per thing drawn (shown in the overlay).
    """

    def __init__(self, robot: Robot, *, title: str | None = None, grid: bool = True) -> None:
        from manip.workspace.grid import reach_bound

        if not isinstance(robot, Robot):
            raise InvalidInput(
                f"Scene takes a Robot (manip.load(...)), got {type(robot).__name__}"
            )
        self.robot = robot
        self.title = str(title) if title is not None else self.robot.name
        self.grid = bool(grid)
        self.legends: list[Legend] = []
        self.items: list[str] = []
        self._recorder = Recorder()
        self._model = self.robot.model
        self._data = self._model.createData()
        self._geom_data = pin.GeometryData(self.robot.visual_model)
        self._arms: dict[str, list[_Node]] = {}
        self._names: set[str] = set()
        self._bounds: list[np.ndarray] = []
        self._arm_bounds: list[np.ndarray] = []
        self._animation: Animation | None = None
        #: Lowered materials of clouds and their world sizes [m] (set for the camera's fov).
        self._point_materials: list[tuple[dict[str, Any], float]] = []
        self._loop = True
        self._camera: dict[str, Any] = {
            "azimuth": -35.0,
            "elevation": 22.0,
            "fov": 40.0,
            "fit": "all",
            "target": None,
            "distance": None,
        }
        _, reach = reach_bound(self.robot, self.robot.frame_id())
        #: Characteristic length of the arm [m] (its reach bound): sizes triads and markers.
        self.length = float(max(reach, 0.05))

    @property
    def arms(self) -> list[str]:
        """Names of the arms drawn (by :meth:`add_configuration` and :meth:`add_trajectory`)."""
        return list(self._arms)

    # ------------------------------------------------------------------ arms and frames
    def add_configuration(
        self,
        q: ArrayLike,
        *,
        name: str | None = None,
        color: Sequence[float] | None = None,
        opacity: float | None = None,
        frames: bool = True,
    ) -> Scene:
        """Draw the arm's visual geometry at a configuration, with its frame triads.

        Meshes of URDF robots (example-robot-data's ``.dae``/``.stl`` files) are embedded;
        D-H arms draw their primitive cylinders and boxes.

        Args:
            q: Configuration (length ``robot.nq``) [rad] / [m].
            name: Node name in the scene tree (default ``arm``, ``arm_2``, …); a trajectory can
                animate this arm (:meth:`add_trajectory` with ``arm=name``).
            color: RGB(A) in [0, 1] replacing the geometry's own colours.
            opacity: Opacity in (0, 1] (a ghost arm below 1).
            frames: Draw triads of the base and tool frames and, for D-H arms, of the D-H
                frames {0} … {N} labelled with their index (at the tip of their z axis).

        Raises:
            InvalidInput: wrong length or non-finite ``q``, bad colour or opacity.
        """
        q = self.robot.check_q(q, limits="warn")
        name = self._unique(name or "arm")
        self._arms[name] = self._draw_arm(
            f"/meshcat/arms/{name}", q, _rgba(color), _opacity(opacity), frames=frames
        )
        kind = "ghost arm" if opacity is not None and opacity < 1 else "arm"
        self.items.append(f"{kind} '{name}' at q = {_q_text(self.robot, q)}")
        return self

    def add_frames(
        self,
        q: ArrayLike,
        frames: Sequence[str],
        *,
        length: float | None = None,
        labels: bool = True,
    ) -> Scene:
        """Draw triads of named frames at a configuration (red x, green y, blue z).

        Args:
            q: Configuration.
            frames: Frame names of the model.
            length: Arrow length [m] (default: 10 % of the arm's reach).
            labels: Write each frame's name at the tip of its z axis.

        Raises:
            FrameNotFound: an unknown frame (the valid ones are listed).
        """
        q = self.robot.check_q(q, limits="ignore")
        ids = [self.robot.frame_id(f) for f in frames]
        size = _positive(length, "length") if length is not None else 0.1 * self.length
        self._place(q)
        root = f"/meshcat/frames/{self._unique('frames')}"
        for fid in ids:
            frame = self._model.frames[fid].name
            path = f"{root}/{_safe(frame)}"
            self._triad(path, size, label=frame if labels else None)
            T = self._data.oMf[fid].homogeneous
            self._transform(path, T)
            self._add_bounds(T[:3, 3][None, :])
        self.items.append(f"frames {', '.join(frames)}")
        return self

    # ------------------------------------------------------------------ workspace
    def add_workspace(
        self,
        result: Any,
        *,
        color_by: str = "manipulability",
        style: str = "points",
        size: float | None = None,
        opacity: float = 1.0,
        max_points: int | None = None,
        cut: str | None = None,
        name: str | None = None,
    ) -> Scene:
        """Draw a sampled workspace as a point cloud or as voxels, coloured by a measure.

        Args:
            result: A :class:`~manip.workspace.WorkspaceResult`.
            color_by: ``"manipulability"`` (per sample for points, the cell mean for voxels),
                ``"manipulability_mean"``, ``"manipulability_max"``, ``"reachability"`` (the
                reachability index: needs ``orientation_bins``), ``"margin"`` (joint-limit
                margin), ``"count"`` (samples per cell) or ``"none"``; a point takes its cell's
                value for the per-cell maps.
            style: ``"points"`` (the kept sample positions, ``result.points``) or
                ``"voxels"`` (the occupied cells' centres, drawn as squares one cell wide).
            size: Point size [m] (default: from the spacing of the points, or the cell edge).
            opacity: Opacity of the cloud in (0, 1].
            max_points: Draw at most this many (an evenly strided subset).
            cut: Leave out the half on one side of the base origin to show the inside and the
                arm: ``"x+"`` drops the points with x > 0, ``"y-"`` those with y < 0 (the half
                facing the default camera), … (default: draw everything).
            name: Node name (default ``workspace``).

        Raises:
            InvalidInput: not a workspace result, an unknown ``color_by`` or ``style``, or a
                map the run did not compute (the message says which option enables it).
        """
        from manip.workspace import WorkspaceResult

        if not isinstance(result, WorkspaceResult):
            raise InvalidInput(
                f"add_workspace needs a WorkspaceResult, got {type(result).__name__}"
            )
        if color_by not in COLOR_BY:
            raise InvalidInput(f"unknown color_by {color_by!r} (valid: {', '.join(COLOR_BY)})")
        if style not in ("points", "voxels"):
            raise InvalidInput(f"unknown style {style!r} (valid: points, voxels)")
        opacity = _opacity(opacity) or 1.0
        if style == "points":
            positions = np.asarray(result.points, dtype=float).reshape(-1, 3)
        else:
            positions = _to_3d(result.voxel_centres(), result.grid.plane_z)
        keep = np.arange(len(positions))
        if cut is not None:
            if cut not in CUTS:
                raise InvalidInput(f"unknown cut {cut!r} (valid: {', '.join(CUTS)})")
            coordinate = positions[:, "xyz".index(cut[0])]
            keep = np.flatnonzero(coordinate <= 0 if cut[1] == "+" else coordinate >= 0)
        if max_points is not None:
            if isinstance(max_points, bool) or int(max_points) < 1:
                raise InvalidInput(f"max_points must be positive, got {max_points!r}")
            keep = keep[:: max(1, math.ceil(len(keep) / int(max_points)))]
        if len(keep) == 0:
            raise InvalidInput(f"the workspace of {result.robot} has no points to draw")
        positions = positions[keep]
        values, title = _workspace_values(result, color_by, style, keep)
        if size is None:
            if style == "voxels":
                size = result.resolution
            else:
                lo, hi = positions.min(axis=0), positions.max(axis=0)
                extent = np.maximum(hi - lo, result.resolution)
                dim = 2 if result.planar else 3
                volume = float(np.prod(extent[:dim]))
                spacing = (volume / len(positions)) ** (1 / dim)
                size = float(np.clip(0.22 * spacing, 0.05 * result.resolution, result.resolution))
        size = _positive(size, "size")
        colors = None
        if values is not None:
            colors, legend = _colorize(values, title, color_by)
            self.legends.append(legend)
        name = self._unique(name or "workspace")
        cloud = geo.points(positions, colors, size, opacity=opacity, color=(0.35, 0.55, 0.8))
        self._set_object(f"/meshcat/workspace/{name}", cloud)
        self._point_materials.append((self._recorder.commands[-1]["object"]["materials"][0], size))
        self._add_bounds(positions)
        what = "sample positions" if style == "points" else "occupied cells"
        if cut is not None:
            what += f" ({cut[0]} {'>' if cut[1] == '+' else '<'} 0 cut away)"
        coloured = "" if values is None else f", coloured by {title}"
        self.items.append(
            f"workspace of '{result.frame}': {len(positions):,} {what}{coloured} "
            f"({result.samples:,} samples, seed {result.seed})"
        )
        return self

    # ------------------------------------------------------------------ ellipsoids
    def add_ellipsoids(
        self,
        configurations: ArrayLike | Sequence[ArrayLike],
        *,
        kind: str = "velocity",
        task: str | None = None,
        frame: str | None = None,
        scale: float | None = None,
        color: Sequence[float] | None = None,
        opacity: float = 0.45,
    ) -> Scene:
        """Draw manipulability ellipsoids (:func:`manip.singularity.ellipsoids`) at the frame.

        Args:
            configurations: One configuration or several (a list, or an ``(N, nq)`` array).
            kind: ``"velocity"`` (radii σ_i [m/s] per unit joint rate) or ``"force"`` (radii
                1/σ_i; an infinite radius, along a lost direction, is drawn 3× the largest
                finite one).
            task: ``"position"`` (default; ``"planar-position"`` for planar arms, drawn as a
                flat disc) or ``"orientation"`` (angular velocities [rad/s]).
            frame: Frame name (default: the tool frame).
            scale: Drawing scale [m] per unit of radius (default: the largest radius of these
                ellipsoids is drawn at 20 % of the arm's reach; the overlay gives the scale).
            color: RGB(A) in [0, 1].
            opacity: Opacity in (0, 1].

        Raises:
            InvalidInput: an unknown kind, a task that is not drawable in 3-D, bad shapes.
        """
        from manip.kinematics import fk
        from manip.singularity import default_task, ellipsoids, is_planar

        if kind not in ("velocity", "force"):
            raise InvalidInput(f"unknown ellipsoid kind {kind!r} (valid: velocity, force)")
        if task is None:
            planar = is_planar(self.robot, frame) and default_task(self.robot, frame) != "full"
            task = "planar-position" if planar else "position"
        if task not in DRAWABLE_TASKS:
            raise InvalidInput(
                f"task {task!r} mixes units or has more than 3 rows: its ellipsoid cannot be "
                f"drawn (valid: {', '.join(DRAWABLE_TASKS)})"
            )
        Q = self._configurations(configurations, "configurations")
        drawn = []
        for q in Q:
            velocity, force = ellipsoids(self.robot, q, task=task, frame=frame)
            e = velocity if kind == "velocity" else force
            T = fk(self.robot, q, frame, limits="ignore")
            drawn.append((T[:3, 3], np.asarray(e.axes, dtype=float), np.asarray(e.radii, float)))
        finite = [r[np.isfinite(r)] for _, _, r in drawn]
        largest = max((float(f.max()) for f in finite if f.size), default=0.0)
        if largest <= 0:
            raise InvalidInput("every ellipsoid has zero radii (all configurations singular)")
        if scale is None:
            scale = 0.2 * self.length / largest
        scale = _positive(scale, "scale")
        rgba = _rgba(color) or ELLIPSOID_COLOR
        group = self._unique("ellipsoids")
        for k, (p, U, radii) in enumerate(drawn):
            radii = np.where(np.isfinite(radii), radii, 3 * largest) * scale
            R = np.eye(3)
            if U.shape == (3, 3):
                R = U.copy()
                full = radii
            else:  # planar: the xy plane, a thin disc
                R[:2, :2] = U
                full = np.array([radii[0], radii[1], 0.02 * max(float(radii.max()), 1e-6)])
            if np.linalg.det(R) < 0:
                R[:, -1] *= -1
            T = np.eye(4)
            T[:3, :3], T[:3, 3] = R, p
            path = f"/meshcat/ellipsoids/{group}/{k}"
            self._set_object(path, geo.ellipsoid(full, rgba, _opacity(opacity)))
            self._transform(path, T)
            self._add_bounds(p[None, :] + np.array([-1, 1])[:, None] * float(full.max()))
        unit = "rad/s" if task == "orientation" else ("m/s" if kind == "velocity" else "N")
        if kind == "force":
            unit = "N·m" if task == "orientation" else "N"
        self.items.append(
            f"{kind} ellipsoid{'s' if len(drawn) > 1 else ''} ({task}) at {len(drawn)} "
            f"configuration{'s' if len(drawn) > 1 else ''}: 1 {unit} ↦ {scale:.3g} m"
        )
        return self

    # ------------------------------------------------------------------ singularities
    def add_singular_configurations(
        self,
        configurations: Iterable[Any],
        *,
        style: str = "auto",
        color: Sequence[float] | None = None,
        opacity: float = 0.3,
        labels: bool = True,
    ) -> Scene:
        """Draw singular configurations as ghost arms (or skeletons) with a marker at the tool.

        Args:
            configurations: Configurations, or results that carry one: a
                :class:`~manip.singularity.NearestSingularity` (its ``q``; skipped when the
                search failed) or a :class:`~manip.singularity.Singularity`.
            style: ``"ghost"`` (the visual geometry, semi-transparent), ``"skeleton"`` (balls
                at the joints joined by rods: light, for mesh robots) or ``"auto"`` (ghost for
                primitive geometry, skeleton when the arm is drawn from mesh files).
            color: RGB(A) in [0, 1].
            opacity: Opacity of a ghost in (0, 1].
            labels: Write the kinds of singularity (``wrist``, ``boundary``, …) next to the
                marker when the results carry them.

        Raises:
            InvalidInput: an unknown style or a bad configuration.
        """
        if style not in ("auto", "ghost", "skeleton"):
            raise InvalidInput(f"unknown style {style!r} (valid: auto, ghost, skeleton)")
        if style == "auto":
            meshes = any(
                geo.mesh_file(g, self.robot.mesh_roots)
                for g in self.robot.visual_model.geometryObjects
            )
            style = "skeleton" if meshes else "ghost"
        rgba = _rgba(color) or SINGULAR_COLOR
        alpha = _opacity(opacity)
        group = self._unique("singular")
        drawn, skipped = 0, 0
        for k, entry in enumerate(configurations):
            q, kinds = _singular_entry(entry)
            if q is None:
                skipped += 1
                continue
            q = self.robot.check_q(q, limits="ignore")
            root = f"/meshcat/singular/{group}/{k}"
            if style == "ghost":
                self._draw_arm(root, q, rgba, alpha, frames=False)
            else:
                self._skeleton(root, q, rgba)
            T = self._data.oMf[self.robot.frame_id()].homogeneous
            marker = f"{root}/marker"
            self._set_object(marker, geo.sphere(0.025 * self.length, rgba))
            self._transform(marker, T)
            if labels and kinds:
                text = ", ".join(kinds)
                offset = np.array([0.0, 0.0, 0.06 * self.length])
                self._set_object(f"{marker}/label", geo.label(text, 0.07 * self.length, offset))
            drawn += 1
        note = f" ({skipped} failed searches left out)" if skipped else ""
        plural = "s" if drawn != 1 else ""
        self.items.append(f"{drawn} singular configuration{plural} as {style}{plural} in red{note}")
        return self

    # ------------------------------------------------------------------ trajectories
    def add_trajectory(
        self,
        trajectory: Any,
        *,
        arm: str | None = None,
        fps: float = CLIP_FPS,
        loop: bool = True,
        path: bool = True,
        color: Sequence[float] | None = None,
        max_frames: int = 3000,
    ) -> Scene:
        """Animate the arm along a trajectory and draw the tool's path.

        Args:
            trajectory: A trajectory object (``.duration`` [s], ``.dof``, ``.sample(t)``
                returning ``.t`` (N,) and ``.q`` (N, dof) joint values), a sampled record with
                ``.t`` and ``.q``, a ``(t, Q)`` pair of arrays (joint values, one column per
                DOF), or the dict ``manip traj`` writes as JSON (``t``, ``q``, and ``robot``,
                which must name this robot).
            arm: Animate this arm of :meth:`add_configuration`; by default a new arm is drawn
                (at the trajectory's first sample).
            fps: Keyframes per second [1/s]: the trajectory is sampled (or its samples are
                interpolated, joint by joint) at this rate.
            loop: Repeat the animation forever (else play it once).
            path: Draw the tool frame's path (a line through the keyframes' tool positions).
            color: RGB of the path.
            max_frames: At most this many keyframes (a long trajectory is sampled coarser).

        The page plays the animation on load; MeshCat's controls (top right, "Animations")
        pause, reset and scrub it.

        Raises:
            InvalidInput: an unreadable trajectory (shapes, non-increasing times, another
                robot's), an unknown ``arm``.
        """
        fps = _positive(fps, "fps")
        if isinstance(max_frames, bool) or int(max_frames) < 2:
            raise InvalidInput(f"max_frames must be at least 2, got {max_frames!r}")
        t, Q, info = trajectory_samples(self.robot, trajectory, fps, int(max_frames))
        if arm is None:
            name = self._unique("trajectory")
            nodes = self._draw_arm(f"/meshcat/arms/{name}", Q[0], None, None, frames=True)
            self._arms[name] = nodes
        elif arm in self._arms:
            name, nodes = arm, self._arms[arm]
        else:
            raise InvalidInput(
                f"unknown arm {arm!r} (arms in this scene: {', '.join(self._arms) or 'none'})"
            )
        if self._animation is None:
            self._animation = Animation(default_framerate=CLIP_FPS)
        tool = self.robot.frame_id()
        tool_path = np.empty((len(t), 3))
        for k, (tk, q) in enumerate(zip(t, Q)):
            self._place(q)
            frame = self._animation.at_frame(_Holder(), float((tk - t[0]) * CLIP_FPS))
            for node in nodes:
                frame[node.path.removeprefix("/")].set_transform(self._pose(node))
            tool_path[k] = self._data.oMf[tool].translation
        self._place(Q[0])  # the arm's static pose before the animation starts
        for node in nodes:
            self._transform(node.path, self._pose(node))
        if path:
            rgb = (_rgba(color) or PATH_COLOR)[:3]
            root = f"/meshcat/trajectories/{name}"
            self._set_object(f"{root}/path", geo.line(tool_path, rgb))
            dots = geo.points(tool_path, None, 3.0, attenuate=False, color=rgb)
            self._set_object(f"{root}/samples", dots)
        self._add_bounds(tool_path)
        self._loop = bool(loop)
        self.items.append(
            f"trajectory{info}: {float(t[-1] - t[0]):.3g} s, {len(t)} keyframes, "
            f"animates '{name}'" + ("; tool path in magenta" if path else "")
        )
        return self

    # ------------------------------------------------------------------ obstacles
    def add_obstacles(
        self,
        obstacles: Any,
        *,
        color: Sequence[float] | None = None,
        opacity: float = 0.6,
    ) -> Scene:
        """Draw the obstacles of a collision world (coal geometry fixed in the world).

        Args:
            obstacles: A ``pinocchio.GeometryModel`` (its objects on the universe joint that are
                not the robot's own geometry), an object with a ``geometry_model`` attribute
                (a collision world), or an iterable of ``pinocchio.GeometryObject`` or of
                ``(coal geometry, 4×4 pose)`` pairs.
            color: RGB(A) in [0, 1] (default: the geometry's own colour when it has one).
            opacity: Opacity in (0, 1].

        Raises:
            InvalidInput: something that is not obstacles.
        """
        objects = _obstacle_objects(self.robot, obstacles)
        alpha = _opacity(opacity)
        group = self._unique("obstacles")
        for k, obj in enumerate(objects):
            own = np.asarray(obj.meshColor, dtype=float)
            rgba = _rgba(color) or (tuple(own) if own[:3].any() else OBSTACLE_COLOR)
            path = f"/meshcat/obstacles/{group}/{k}_{_safe(obj.name)}"
            for part_name, part in geo.geometry_parts(obj, rgba, alpha):
                self._set_object(f"{path}/{part_name}", part)
            T = obj.placement.homogeneous
            self._transform(path, T)
            self._add_bounds(geo.local_corners(obj) @ T[:3, :3].T + T[:3, 3])
        self.items.append(f"{len(objects)} obstacle{'s' if len(objects) != 1 else ''}")
        return self

    # ------------------------------------------------------------------ camera and output
    def set_camera(
        self,
        *,
        azimuth: float = -35.0,
        elevation: float = 22.0,
        fov: float = 40.0,
        fit: str = "all",
        target: ArrayLike | None = None,
        distance: float | None = None,
    ) -> Scene:
        """Place the camera (by default it frames everything drawn, looking from the front-right).

        Args:
            azimuth: Viewing direction around the base z axis [deg] (0: from +x, −90: from −y).
            elevation: Height of the viewpoint above the XY plane [deg].
            fov: Vertical field of view [deg].
            fit: ``"all"`` (the bounding sphere of everything drawn) or ``"arm"`` (of the arms).
            target: Point looked at [m] (default: the centre of the bounding sphere).
            distance: Distance from the target [m] (default: the bounding sphere just fits).
        """
        if fit not in ("all", "arm"):
            raise InvalidInput(f"unknown fit {fit!r} (valid: all, arm)")
        if not 1.0 <= float(fov) <= 150.0:
            raise InvalidInput(f"fov must be in [1, 150] degrees, got {fov!r}")
        if target is not None:
            target = np.asarray(target, dtype=float)
            if target.shape != (3,) or not np.all(np.isfinite(target)):
                raise InvalidInput(f"target must be a finite 3-vector [m], got {target!r}")
        self._camera = {
            "azimuth": float(azimuth),
            "elevation": float(elevation),
            "fov": float(fov),
            "fit": fit,
            "target": target,
            "distance": None if distance is None else _positive(distance, "distance"),
        }
        return self

    def bounding_sphere(self, fit: str = "all") -> tuple[FloatArray, float]:
        """Centre [m] and radius [m] of the sphere around everything drawn (or the arms)."""
        chunks = self._arm_bounds if fit == "arm" and self._arm_bounds else self._bounds
        if not chunks:
            return np.zeros(3), self.length
        pts = np.vstack(chunks)
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        centre = 0.5 * (lo + hi)
        radius = float(np.linalg.norm(pts - centre, axis=1).max())
        return centre, max(radius, 0.05)

    def commands(self, *, live: bool = False) -> list[dict[str, Any]]:
        """Every MeshCat command of the scene, lowered (plain dicts): the viewer settings
        (background, lights, grid), the content, the camera and the animation.

        Args:
            live: For a MeshCat server (:meth:`show`): leave out the ``set_control`` command
                that aims the camera at the scene's centre (meshcat-python's server does not
                relay it); the camera is then placed by properties only and, MeshCat 0.3's
                orbit controls being what they are, looks at the base origin.
        """
        centre, radius = self.bounding_sphere(self._camera["fit"])
        target = centre if self._camera["target"] is None else self._camera["target"]
        fov = self._camera["fov"]
        distance = self._camera["distance"] or 1.08 * radius / math.sin(math.radians(fov) / 2)
        az, el = math.radians(self._camera["azimuth"]), math.radians(self._camera["elevation"])
        offset = distance * np.array(
            [math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)]
        )
        out = Recorder()
        out.send(_prop("/Background", "top_color", [0.97, 0.98, 0.99]))
        out.send(_prop("/Background", "bottom_color", [0.74, 0.78, 0.84]))
        out.send(_prop("/Axes", "visible", False))
        if self.grid:
            floor = (
                min(0.0, float(np.vstack(self._arm_bounds)[:, 2].min()))
                if self._arm_bounds
                else 0.0
            )
            ground = _ground(np.array([target[0], target[1], floor]), radius)
            out.send({"type": "set_object", "path": "/Grid", "object": ground.lower()})
        else:
            out.send(_prop("/Grid", "visible", False))
        # Key light above the viewer's shoulder, rim light opposite; the ambient keeps shadows
        # readable. Positions scale with the scene.
        scale = max(radius, 0.3)
        key = target + scale * np.array([2.0 * math.cos(az + 0.6), 2.0 * math.sin(az + 0.6), 2.5])
        rim = target + scale * np.array([-2.0 * math.cos(az), -2.0 * math.sin(az), 1.5])
        for light, position, intensity in (
            ("PointLightNegativeX", key, 0.75),
            ("PointLightPositiveX", rim, 0.35),
        ):
            node = f"/Lights/{light}/<object>"
            out.send(_prop(node, "position", [float(v) for v in position]))
            out.send(_prop(node, "intensity", intensity))
            out.send(_prop(node, "distance", 0.0))
        out.send(_prop("/Lights/AmbientLight/<object>", "intensity", 0.45))
        out.send(_prop("/Lights/FillLight/<object>", "intensity", 0.25))
        # three.js draws an attenuated point size s as s·tan(fov/2) at the distance it is seen
        # from: divide the world size by it so that a voxel is one cell wide on screen.
        for material, world_size in self._point_materials:
            material["size"] = world_size / math.tan(math.radians(fov) / 2)
        commands = out.commands + self._recorder.commands
        camera = "/Cameras/default/rotated/<object>"
        eye = target + offset  # the camera node is y-up: (x, y, z) is (x, z, −y) there
        for key, value in (
            ("position", [float(eye[0]), float(eye[2]), float(-eye[1])]),
            ("fov", fov),
            ("near", float(max(distance - 4 * radius, distance / 200))),
            ("far", float(distance + 20 * radius)),
        ):
            commands.append(_prop(camera, key, value).lower())
        if not live:
            commands.append(_camera_command(target, eye, fov, distance, radius))
        if self._animation is not None:
            commands.append(
                {
                    "type": "set_animation",
                    "animations": self._animation.lower(),
                    "options": {"play": True, "repetitions": math.inf if self._loop else 1},
                    "path": "",
                }
            )
        return commands

    def html(self, *, compress: bool = True) -> str:
        """The self-contained page (see :func:`manip.render.scene.recording.scene_html`)."""
        return scene_html(
            self.commands(),
            title=f"{self.title}: 3-D scene",
            info_html=self._info_html(),
            compress=compress,
        )

    def save(self, path: str | Path, *, compress: bool = True, force: bool = True) -> Path:
        """Write the scene as one HTML file that opens from disk, offline.

        The file is written to a temporary sibling and renamed into place
        (:func:`manip.safety.write_text`): an interrupted run leaves no half file.

        Args:
            path: The ``.html`` file.
            compress: Gzip the embedded command stream (see :mod:`manip.render.scene.recording`).
            force: Replace an existing file (the CLI passes ``--force``).

        Returns:
            The path written.

        Raises:
            InvalidInput: the folder does not exist.
            OutputExists: the path is a folder, or an existing file without ``force``.
            OutputError: the file cannot be written.
        """
        return write_text(path, self.html(compress=compress), force=force)

    def show(self, visualizer: Any = None, *, zmq_url: str | None = None) -> Any:
        """Send the scene to a live MeshCat viewer.

        The viewer receives the same commands as the page, except the camera aim (see
        :meth:`commands`): it orbits about the base origin rather than the scene's centre.

        Args:
            visualizer: A ``meshcat.Visualizer`` (or anything with ``window.send``); by default
                one is created, which starts MeshCat's server (its URL is printed by meshcat),
                or connects to ``zmq_url``.
            zmq_url: Address of a running MeshCat server.

        Returns:
            The visualizer.
        """
        if visualizer is None:
            import meshcat

            visualizer = meshcat.Visualizer(zmq_url=zmq_url)
        window = getattr(visualizer, "window", visualizer)
        for command in self.commands(live=True):
            window.send(Lowered(command))
        return visualizer

    # ------------------------------------------------------------------ drawing helpers
    def _draw_arm(
        self,
        root: str,
        q: FloatArray,
        rgba: tuple[float, ...] | None,
        opacity: float | None,
        *,
        frames: bool,
    ) -> list[_Node]:
        self._place(q)
        nodes: list[_Node] = []
        for i, obj in enumerate(self.robot.visual_model.geometryObjects):
            parts = geo.geometry_parts(obj, rgba, opacity, self.robot.mesh_roots)
            if not parts:
                continue
            path = f"{root}/visuals/{_safe(obj.name)}"
            for part_name, part in parts:
                self._set_object(f"{path}/{part_name}", part)
            node = _Node(path, "geom", i)
            T = self._pose(node)
            self._transform(path, T)
            nodes.append(node)
            corners = geo.local_corners(obj) @ T[:3, :3].T + T[:3, 3]
            self._add_bounds(corners, arm=True)
        for j in range(1, self._model.njoints):
            self._add_bounds(self._data.oMi[j].translation[None, :], arm=True)
        if frames:
            self._triad(f"{root}/frames/base", 0.16 * self.length)
            self._add_bounds(np.eye(3) * 0.2 * self.length, arm=True)
            triads = []
            if self.robot.dh is not None:
                triads += [
                    (f"dh{i}", self.robot.frame_id(f"dh_frame{i}"), 0.09 * self.length, str(i))
                    for i in range(self.robot.dh.dof + 1)
                ]
            triads.append(("tool", self.robot.frame_id(), 0.12 * self.length, "T"))
            texts = _merged_labels(
                [(self._data.oMf[fid].homogeneous, text) for _, fid, _, text in triads],
                0.11 * self.length,
                0.05 * self.length,
            )
            for (name, fid, size, _), text in zip(triads, texts):
                path = f"{root}/frames/{name}"
                self._triad(path, size, label=text)
                nodes.append(_Node(path, "frame", fid))
                T = self._pose(nodes[-1])
                self._transform(path, T)
                tips = np.vstack([np.zeros(3), 1.6 * size * np.eye(3)])
                self._add_bounds(tips @ T[:3, :3].T + T[:3, 3], arm=True)
        return nodes

    def _skeleton(self, root: str, q: FloatArray, rgba: tuple[float, ...]) -> None:
        """Balls at the joint origins, rods between consecutive ones and to the tool."""
        self._place(q)
        radius = 0.018 * self.length
        points = [np.zeros(3)] + [
            self._data.oMi[j].translation.copy() for j in range(1, self._model.njoints)
        ]
        points.append(self._data.oMf[self.robot.frame_id()].translation.copy())
        parents = [0] + [int(self._model.parents[j]) for j in range(1, self._model.njoints)]
        parents.append(int(self._model.frames[self.robot.frame_id()].parentJoint))
        for k, p in enumerate(points[1:], start=1):
            path = f"{root}/skeleton/{k}"
            self._set_object(f"{path}/joint", geo.sphere(1.5 * radius, rgba))
            T = np.eye(4)
            T[:3, 3] = p
            self._transform(f"{path}/joint", T)
            rod = geo.segment(points[parents[k]], p, radius, rgba)
            if rod is not None:
                self._set_object(f"{path}/rod", rod)
        self._add_bounds(np.array(points))

    def _triad(self, path: str, length: float, label: str | None = None) -> None:
        for name, part in geo.triad_parts(length):
            self._set_object(f"{path}/{name}", part)
        if label:
            offset = np.array([0.0, 0.0, 1.25 * length])
            self._set_object(f"{path}/label", geo.label(label, 0.45 * length, offset))

    def _place(self, q: FloatArray) -> None:
        pin.forwardKinematics(self._model, self._data, q)
        pin.updateFramePlacements(self._model, self._data)
        pin.updateGeometryPlacements(
            self._model, self._data, self.robot.visual_model, self._geom_data
        )

    def _pose(self, node: _Node) -> FloatArray:
        if node.kind == "geom":
            return self._geom_data.oMg[node.index].homogeneous
        return self._data.oMf[node.index].homogeneous

    def _set_object(self, path: str, obj: Any) -> None:
        self._recorder.send({"type": "set_object", "path": path, "object": obj.lower()})

    def _transform(self, path: str, T: FloatArray) -> None:
        self._recorder.send(SetTransform(np.asarray(T, dtype=float), _mpath(path)))

    def _add_bounds(self, points: np.ndarray, arm: bool = False) -> None:
        points = np.asarray(points, dtype=float).reshape(-1, 3)
        self._bounds.append(points)
        if arm:
            self._arm_bounds.append(points)

    def _unique(self, name: str) -> str:
        base = _safe(name)
        candidate, k = base, 2
        while candidate in self._names:
            candidate, k = f"{base}_{k}", k + 1
        self._names.add(candidate)
        return candidate

    def _configurations(self, value: Any, what: str) -> FloatArray:
        try:
            Q = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise InvalidInput(
                f"{what}: expected configurations of length {self.robot.nq}"
            ) from None
        if Q.ndim == 1:
            Q = Q[None, :]
        if Q.ndim != 2 or Q.shape[1] != self.robot.nq or len(Q) == 0:
            raise InvalidInput(
                f"{what}: expected configurations of length {self.robot.nq}, got shape {Q.shape}"
            )
        if not np.all(np.isfinite(Q)):
            raise InvalidInput(f"{what}: must be finite")
        return Q

    def _info_html(self) -> str:
        parts = [f"<summary>{html.escape(self.title)}</summary>"]
        if self.items:
            parts.append(
                "<ul>" + "".join(f"<li>{html.escape(i)}</li>" for i in self.items) + "</ul>"
            )
        for legend in self.legends:
            gradient = ", ".join(legend.stops)
            parts.append(
                f"<div>{html.escape(legend.title)}</div>"
                f'<div class="bar" style="background: linear-gradient(to right, {gradient})">'
                f'</div><div class="ticks"><span>{legend.vmin:.3g}</span>'
                f"<span>{0.5 * (legend.vmin + legend.vmax):.3g}</span>"
                f"<span>{legend.vmax:.3g}</span></div>"
            )
        parts.append(
            '<div class="hint">drag: orbit · right-drag: pan · wheel: zoom · '
            "controls (top right): visibility, animation</div>"
        )
        return "".join(parts)


# ---------------------------------------------------------------------- trajectories
def trajectory_samples(
    robot: Robot, trajectory: Any, fps: float, max_frames: int
) -> tuple[FloatArray, FloatArray, str]:
    """Keyframe times [s] and configurations of a trajectory (see :meth:`Scene.add_trajectory`).

    Returns:
        ``(t, Q, info)``: ``t`` of shape (K,), ``Q`` of shape (K, nq), and a short description.

    Raises:
        InvalidInput: a trajectory that cannot be read (the message names the field).
    """
    info = ""
    if hasattr(trajectory, "sample") and hasattr(trajectory, "duration"):
        duration = _number(trajectory.duration, "trajectory.duration")
        if duration < 0:
            raise InvalidInput(f"trajectory.duration must be ≥ 0 s, got {duration}")
        n = int(min(max_frames, max(2, math.ceil(duration * fps) + 1)))
        samples = trajectory.sample(np.linspace(0.0, duration, n))
        t, values = getattr(samples, "t", None), getattr(samples, "q", None)
        if t is None or values is None:
            raise InvalidInput("trajectory.sample(t) must return an object with .t and .q")
        if isinstance(getattr(trajectory, "method", None), str) and trajectory.method:
            info = f" ({trajectory.method})"
    elif isinstance(trajectory, Mapping):
        missing = [k for k in ("t", "q") if k not in trajectory]
        if missing:
            raise InvalidInput(f"trajectory dict has no {' or '.join(missing)!r} field")
        other = trajectory.get("robot")
        if other is not None and str(other) != robot.name:
            raise InvalidInput(
                f"the trajectory is for robot {quote(other)}, the scene shows {robot.name!r}"
            )
        t, values = trajectory["t"], trajectory["q"]
        if trajectory.get("method"):
            info = f" ({trajectory['method']})"
    elif hasattr(trajectory, "t") and hasattr(trajectory, "q"):  # a sampled record
        other = getattr(trajectory, "robot", None)
        if isinstance(other, str) and other != robot.name:
            raise InvalidInput(
                f"the trajectory is for robot {quote(other)}, the scene shows {robot.name!r}"
            )
        t, values = trajectory.t, trajectory.q
        if getattr(trajectory, "method", None):
            info = f" ({trajectory.method})"
    elif isinstance(trajectory, (tuple, list)) and len(trajectory) == 2:
        t, values = trajectory
    else:
        raise InvalidInput(
            "trajectory must be a trajectory object (.duration, .sample), a (t, Q) pair or a "
            f"dict with 't' and 'q', got {type(trajectory).__name__}"
        )
    try:
        t = np.asarray(t, dtype=float).reshape(-1)
        values = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput("trajectory: t and q must be numbers") from None
    if values.ndim == 1 and robot.nv == 1:
        values = values[:, None]
    if values.ndim != 2 or values.shape != (len(t), robot.nv):
        raise InvalidInput(
            f"trajectory: q must have shape (N, {robot.nv}) (one joint value per DOF) for the "
            f"{len(t)} times, got {values.shape}"
        )
    if len(t) < 2:
        raise InvalidInput(f"trajectory: needs at least 2 samples, got {len(t)}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(values))):
        raise InvalidInput("trajectory: t and q must be finite")
    if np.any(np.diff(t) <= 0):
        raise InvalidInput("trajectory: t must be strictly increasing")
    duration = float(t[-1] - t[0])
    n = int(min(max_frames, max(2, math.ceil(duration * fps) + 1)))
    frames = np.linspace(t[0], t[-1], n)
    if len(t) != n or not np.allclose(t, frames, rtol=0, atol=1e-12 * max(1.0, duration)):
        values = np.column_stack([np.interp(frames, t, values[:, j]) for j in range(robot.nv)])
        t = frames
    Q = np.array([robot.q_from_joint_values(v) for v in values])
    return t, Q, info


def load_trajectory_file(path: str | Path) -> dict[str, Any]:
    """The JSON a ``manip traj`` run wrote (``robot``, ``t``, ``q``, …).

    Raises:
        SpecFileError: missing, unreadable or not JSON.
        InvalidInput: not a JSON object with ``t`` and ``q``.
    """
    from manip.safety import describe_path, load_json, read_text

    data = load_json(read_text(path, "trajectory file (JSON)"), describe_path(path))
    if not isinstance(data, dict) or "t" not in data or "q" not in data:
        raise InvalidInput(
            f"{describe_path(path)}: not a trajectory (a JSON object with 't' and 'q')"
        )
    return data


# ---------------------------------------------------------------------- helpers
class _Holder:
    """What ``Animation.at_frame`` needs of a visualizer: a root path."""

    path = MeshcatPath(())


def _camera_command(
    target: FloatArray, eye: FloatArray, fov: float, distance: float, radius: float
) -> dict[str, Any]:
    """A ``set_control`` command that aims the camera and adds a "reset camera" button.

    MeshCat 0.3's orbit controls always look at the world origin: moving ``/Cameras/default``
    (what its README suggests) moves the eye but not the point looked at. The viewer evaluates
    a control's callback when the control is created, with the viewer as ``this``; this one sets
    the orbit target and the eye (three.js coordinates are y-up: (x, y, z) is (x, z, −y)
    there), runs once, and stays as the button's action.
    """

    def three(p: FloatArray) -> str:
        return f"{float(p[0])!r}, {float(p[2])!r}, {float(-p[1])!r}"

    near = max(distance - 4 * radius, distance / 200)
    far = distance + 20 * radius
    body = (
        f"this.controls.target.set({three(target)}); "
        f"this.camera.position.set({three(eye)}); "
        f"this.camera.fov = {float(fov)!r}; this.camera.near = {float(near)!r}; "
        f"this.camera.far = {float(far)!r}; this.camera.updateProjectionMatrix(); "
        "this.controls.update(); this.set_dirty();"
    )
    return {
        "type": "set_control",
        "path": "",
        "name": "reset camera",
        "callback": f"(f => (f(), f))(() => {{ {body} }})",
    }


def _merged_labels(
    triads: list[tuple[FloatArray, str]], reach: float, tol: float
) -> list[str | None]:
    """Labels of frames whose z axes point to the same place (within ``tol`` [m], ``reach``
    [m] along z) written once, on the first frame (``"6, tool"``), nothing on the others."""
    tips = [T[:3, :3] @ np.array([0.0, 0.0, reach]) + T[:3, 3] for T, _ in triads]
    out: list[str | None] = [text for _, text in triads]
    for i in range(len(triads)):
        if out[i] is None:
            continue
        same = [
            j
            for j in range(i + 1, len(triads))
            if out[j] is not None and np.linalg.norm(tips[j] - tips[i]) < tol
        ]
        if same:
            out[i] = ", ".join([str(out[i])] + [str(out[j]) for j in same])
            for j in same:
                out[j] = None
    return out


def _ground(centre: FloatArray, radius: float) -> geo.Part:
    """Grid lines in the horizontal plane through ``centre``, spaced by a round length."""
    raw = max(radius, 0.05) / 4
    exponent = math.floor(math.log10(raw))
    step = min((m * 10.0**exponent for m in (1, 2, 2.5, 5, 10)), key=lambda v: abs(v - raw))
    half = step * math.ceil(2.5 * radius / step)
    cx, cy = (round(float(c) / step) * step for c in centre[:2])
    z = float(centre[2])
    ticks = np.arange(-half, half + step / 2, step)
    segments = []
    for v in ticks:
        segments += [[cx + v, cy - half, z], [cx + v, cy + half, z]]
        segments += [[cx - half, cy + v, z], [cx + half, cy + v, z]]
    return geo.Part(
        geo.BufferGeometry(np.array(segments)),
        geo.mg.LineBasicMaterial(color=0x8A93A0, transparent=True, opacity=0.7),
        kind="LineSegments",
    )


def _mpath(path: str) -> MeshcatPath:
    return MeshcatPath(tuple(p for p in path.split("/") if p))


def _prop(path: str, key: str, value: Any) -> SetProperty:
    return SetProperty(key, value, _mpath(path))


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.:-]", "_", str(name)) or "_"


def _number(value: Any, what: str) -> float:
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise InvalidInput(f"{what} must be a number, got {value!r}") from None
    if not math.isfinite(out):
        raise InvalidInput(f"{what} must be finite, got {value!r}")
    return out


def _positive(value: Any, what: str) -> float:
    out = _number(value, what)
    if out <= 0:
        raise InvalidInput(f"{what} must be positive, got {value!r}")
    return out


def _opacity(value: Any) -> float | None:
    if value is None:
        return None
    out = _number(value, "opacity")
    if not 0 < out <= 1:
        raise InvalidInput(f"opacity must be in (0, 1], got {value!r}")
    return out


def _rgba(color: Any) -> tuple[float, ...] | None:
    if color is None:
        return None
    try:
        values = [float(c) for c in color]
    except (TypeError, ValueError):
        raise InvalidInput(f"color must be 3 or 4 numbers in [0, 1], got {color!r}") from None
    if len(values) not in (3, 4) or not all(0 <= c <= 1 for c in values):
        raise InvalidInput(f"color must be 3 or 4 numbers in [0, 1], got {color!r}")
    return tuple(values + [1.0] * (4 - len(values)))


def _q_text(robot: Robot, q: FloatArray) -> str:
    if robot.nq != robot.nv:
        return "[" + ", ".join(f"{v:.3g}" for v in q) + "]"
    parts = []
    for value, kind in zip(q, robot.joint_types()):
        parts.append(f"{value:.3f} m" if kind == "prismatic" else f"{math.degrees(value):.1f}°")
    return "(" + ", ".join(parts) + ")"


def _to_3d(points: FloatArray, plane_z: float | None) -> FloatArray:
    points = np.asarray(points, dtype=float)
    if points.shape[1] == 3:
        return points
    return np.column_stack([points, np.full(len(points), plane_z or 0.0)])


def _workspace_values(
    result: Any, color_by: str, style: str, keep: np.ndarray
) -> tuple[FloatArray | None, str]:
    """The value per drawn point and the legend's title."""
    from manip.workspace.grid import cell_index

    titles = {
        "manipulability": "manipulability √det(J Jᵀ)",
        "manipulability_mean": "mean manipulability of the cell",
        "manipulability_max": "largest manipulability in the cell",
        "reachability": "reachability index (fraction of orientation bins reached)",
        "margin": "joint-limit margin (0 at a limit, 1 at mid-range)",
        "count": "samples per cell",
    }
    if color_by == "none":
        return None, ""
    if color_by == "manipulability" and style == "points":
        if result.point_manipulability is None:
            raise InvalidInput(
                "this workspace has no manipulability per sample (computed with "
                "manipulability=False)"
            )
        return np.asarray(result.point_manipulability, dtype=float)[keep], titles[color_by]
    quantity = "manipulability_mean" if color_by == "manipulability" else color_by
    cells = np.asarray(result.quantity(quantity), dtype=float)
    if style == "voxels":
        values = cells[result.occupied]
    else:
        pts = np.asarray(result.points, dtype=float)[:, : result.grid.dim]
        idx = np.clip(cell_index(pts, result.grid), 0, np.array(result.grid.shape) - 1)
        values = cells[tuple(idx.T)]
    title = titles["manipulability_mean" if color_by == "manipulability" else color_by]
    return values[keep], title


def _colorize(values: FloatArray, title: str, color_by: str) -> tuple[np.ndarray, Legend]:
    """Viridis colours (uint8) for the values (NaN: grey) and their legend."""
    import matplotlib

    cmap = matplotlib.colormaps["viridis"]
    finite = np.isfinite(values)
    if color_by in ("reachability", "margin"):
        vmin, vmax = 0.0, 1.0
    elif finite.any():
        vmin, vmax = float(values[finite].min()), float(values[finite].max())
        vmin = 0.0 if color_by.startswith("manipulability") else vmin
    else:
        vmin, vmax = 0.0, 1.0
    span = vmax - vmin if vmax > vmin else 1.0
    x = np.clip((np.nan_to_num(values, nan=vmin) - vmin) / span, 0.0, 1.0)
    rgb = (cmap(x)[:, :3] * 255).round().astype(np.uint8)
    rgb[~finite] = 150
    stops = tuple(
        "#{:02x}{:02x}{:02x}".format(*(int(round(255 * c)) for c in cmap(s)[:3]))
        for s in np.linspace(0, 1, 9)
    )
    return rgb, Legend(title, vmin, vmax, stops)


def _singular_entry(entry: Any) -> tuple[Any, list[str]]:
    """``(q, kinds)`` of a configuration or a singularity result (``q`` None: skip it)."""
    if getattr(entry, "success", True) is False:
        return None, []
    q = getattr(entry, "q", entry)
    report = getattr(entry, "report", entry)
    kinds = [str(k) for k in getattr(report, "kinds", []) or []]
    return q, kinds


def _obstacle_objects(robot: Robot, obstacles: Any) -> list[pin.GeometryObject]:
    """The world-fixed geometry objects of ``obstacles`` (see :meth:`Scene.add_obstacles`)."""
    own = {g.name for g in robot.collision_model.geometryObjects}
    own |= {g.name for g in robot.visual_model.geometryObjects}
    if hasattr(obstacles, "geometry_model"):
        obstacles = obstacles.geometry_model
    return obstacle_objects(obstacles, own)
