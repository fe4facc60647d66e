"""Arms and frames: the robot's visual geometry at a configuration, skeletons and frame triads.

:class:`ArmDrawing` holds :meth:`~manip.render.scene.Scene.add_configuration` and
:meth:`~manip.render.scene.Scene.add_frames`; :func:`draw_arm`, :func:`draw_skeleton` and
:func:`draw_triad` are shared with the singularity and animation drawings.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from manip.model.robot import Robot
from manip.render.scene import geometry as geo
from manip.render.scene.canvas import Canvas, Node, SceneBase
from manip.render.scene.checks import opacity as check_opacity
from manip.render.scene.checks import positive, rgba, safe_name
from manip.spatial import FloatArray

if TYPE_CHECKING:
    from typing import Self


class ArmDrawing(SceneBase):
    """The arm and frame drawings of a :class:`~manip.render.scene.Scene`."""

    @property
    def arms(self) -> list[str]:
        """Names of the arms drawn (by :meth:`add_configuration` and :meth:`add_trajectory`)."""
        return list(self.canvas.arms)

    def add_configuration(
        self,
        q: ArrayLike,
        *,
        name: str | None = None,
        color: Sequence[float] | None = None,
        opacity: float | None = None,
        frames: bool = True,
    ) -> Self:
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
        name = self.canvas.unique(name or "arm")
        self.canvas.arms[name] = draw_arm(
            self.canvas,
            f"/meshcat/arms/{name}",
            q,
            rgba(color),
            check_opacity(opacity),
            frames=frames,
        )
        kind = "ghost arm" if opacity is not None and opacity < 1 else "arm"
        self.items.append(f"{kind} '{name}' at q = {q_text(self.robot, q)}")
        return self

    def add_frames(
        self,
        q: ArrayLike,
        frames: Sequence[str],
        *,
        length: float | None = None,
        labels: bool = True,
    ) -> Self:
        """Draw triads of named frames at a configuration (red x, green y, blue z).

        Args:
            q: Configuration.
            frames: Frame names of the model.
            length: Arrow length [m] (default: 10 % of the arm's reach).
            labels: Write each frame's name at the tip of its z axis.

        Raises:
            FrameNotFound: an unknown frame (the valid ones are listed).
        """
        canvas = self.canvas
        q = self.robot.check_q(q, limits="ignore")
        ids = [self.robot.frame_id(f) for f in frames]
        size = positive(length, "length") if length is not None else 0.1 * self.length
        canvas.place(q)
        root = f"/meshcat/frames/{canvas.unique('frames')}"
        for fid in ids:
            frame = canvas.model.frames[fid].name
            path = f"{root}/{safe_name(frame)}"
            draw_triad(canvas, path, size, label=frame if labels else None)
            T = canvas.data.oMf[fid].homogeneous
            canvas.set_transform(path, T)
            canvas.add_bounds(T[:3, 3][None, :])
        self.items.append(f"frames {', '.join(frames)}")
        return self


def draw_arm(
    canvas: Canvas,
    root: str,
    q: FloatArray,
    color: tuple[float, ...] | None,
    opacity: float | None,
    *,
    frames: bool,
) -> list[Node]:
    """Draw the visual geometry at ``q`` under ``root`` (and the frame triads with ``frames``).

    Returns:
        The nodes that move with the arm (what an animation places).
    """
    robot, length = canvas.robot, canvas.length
    canvas.place(q)
    nodes: list[Node] = []
    for i, obj in enumerate(robot.visual_model.geometryObjects):
        parts = geo.geometry_parts(obj, color, opacity, robot.mesh_roots)
        if not parts:
            continue
        path = f"{root}/visuals/{safe_name(obj.name)}"
        for part_name, part in parts:
            canvas.set_object(f"{path}/{part_name}", part)
        node = Node(path, "geom", i)
        T = canvas.pose(node)
        canvas.set_transform(path, T)
        nodes.append(node)
        corners = geo.local_corners(obj) @ T[:3, :3].T + T[:3, 3]
        canvas.add_bounds(corners, arm=True)
    for j in range(1, canvas.model.njoints):
        canvas.add_bounds(canvas.data.oMi[j].translation[None, :], arm=True)
    if frames:
        draw_triad(canvas, f"{root}/frames/base", 0.16 * length)
        canvas.add_bounds(np.eye(3) * 0.2 * length, arm=True)
        triads = []
        if robot.dh is not None:
            triads += [
                (f"dh{i}", robot.frame_id(f"dh_frame{i}"), 0.09 * length, str(i))
                for i in range(robot.dh.dof + 1)
            ]
        triads.append(("tool", robot.frame_id(), 0.12 * length, "T"))
        texts = merged_labels(
            [(canvas.data.oMf[fid].homogeneous, text) for _, fid, _, text in triads],
            0.11 * length,
            0.05 * length,
        )
        for (name, fid, size, _), text in zip(triads, texts):
            path = f"{root}/frames/{name}"
            draw_triad(canvas, path, size, label=text)
            nodes.append(Node(path, "frame", fid))
            T = canvas.pose(nodes[-1])
            canvas.set_transform(path, T)
            tips = np.vstack([np.zeros(3), 1.6 * size * np.eye(3)])
            canvas.add_bounds(tips @ T[:3, :3].T + T[:3, 3], arm=True)
    return nodes


def draw_skeleton(canvas: Canvas, root: str, q: FloatArray, color: tuple[float, ...]) -> None:
    """Balls at the joint origins, rods between consecutive ones and to the tool."""
    model, data, tool = canvas.model, canvas.data, canvas.robot.frame_id()
    canvas.place(q)
    radius = 0.018 * canvas.length
    points = [np.zeros(3)] + [data.oMi[j].translation.copy() for j in range(1, model.njoints)]
    points.append(data.oMf[tool].translation.copy())
    parents = [0] + [int(model.parents[j]) for j in range(1, model.njoints)]
    parents.append(int(model.frames[tool].parentJoint))
    for k, p in enumerate(points[1:], start=1):
        path = f"{root}/skeleton/{k}"
        canvas.set_object(f"{path}/joint", geo.sphere(1.5 * radius, color))
        T = np.eye(4)
        T[:3, 3] = p
        canvas.set_transform(f"{path}/joint", T)
        rod = geo.segment(points[parents[k]], p, radius, color)
        if rod is not None:
            canvas.set_object(f"{path}/rod", rod)
    canvas.add_bounds(np.array(points))


def draw_triad(canvas: Canvas, path: str, length: float, label: str | None = None) -> None:
    """A frame triad of arrows ``length`` [m] long, labelled at the tip of its z axis."""
    for name, part in geo.triad_parts(length):
        canvas.set_object(f"{path}/{name}", part)
    if label:
        offset = np.array([0.0, 0.0, 1.25 * length])
        canvas.set_object(f"{path}/label", geo.label(label, 0.45 * length, offset))


def merged_labels(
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


def q_text(robot: Robot, q: FloatArray) -> str:
    """A configuration for the overlay: degrees and metres per joint (raw ``q`` otherwise)."""
    if robot.nq != robot.nv:
        return "[" + ", ".join(f"{v:.3g}" for v in q) + "]"
    parts = []
    for value, kind in zip(q, robot.joint_types()):
        parts.append(f"{value:.3f} m" if kind == "prismatic" else f"{math.degrees(value):.1f}°")
    return "(" + ", ".join(parts) + ")"


__all__ = ["ArmDrawing", "draw_arm", "draw_skeleton", "draw_triad", "merged_labels", "q_text"]
