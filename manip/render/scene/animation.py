"""Trajectory animation: keyframes of the arm along a motion, and the tool's path.

:class:`TrajectoryDrawing` holds :meth:`~manip.render.scene.Scene.add_trajectory`;
:func:`trajectory_samples` reads the trajectories it takes (objects, records, ``(t, Q)`` pairs,
the JSON ``manip traj`` writes, read by :func:`load_trajectory_file`) into keyframes.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from meshcat.animation import Animation
from meshcat.path import Path as MeshcatPath

from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.render.scene import geometry as geo
from manip.render.scene.arms import draw_arm
from manip.render.scene.canvas import SceneBase
from manip.render.scene.checks import number, positive, rgba
from manip.render.scene.options import CLIP_FPS, PATH_COLOR
from manip.safety import quote
from manip.spatial import FloatArray

if TYPE_CHECKING:
    from typing import Self


class AnimationRoot:
    """What ``Animation.at_frame`` needs of a visualizer: a root path."""

    path = MeshcatPath(())


class TrajectoryDrawing(SceneBase):
    """The trajectory animation of a :class:`~manip.render.scene.Scene`."""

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
    ) -> Self:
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
        fps = positive(fps, "fps")
        if isinstance(max_frames, bool) or int(max_frames) < 2:
            raise InvalidInput(f"max_frames must be at least 2, got {max_frames!r}")
        t, Q, info = trajectory_samples(self.robot, trajectory, fps, int(max_frames))
        canvas = self.canvas
        if arm is None:
            name = canvas.unique("trajectory")
            nodes = draw_arm(canvas, f"/meshcat/arms/{name}", Q[0], None, None, frames=True)
            canvas.arms[name] = nodes
        elif arm in canvas.arms:
            name, nodes = arm, canvas.arms[arm]
        else:
            raise InvalidInput(
                f"unknown arm {arm!r} (arms in this scene: {', '.join(canvas.arms) or 'none'})"
            )
        if canvas.animation is None:
            canvas.animation = Animation(default_framerate=CLIP_FPS)
        tool = self.robot.frame_id()
        tool_path = np.empty((len(t), 3))
        for k, (tk, q) in enumerate(zip(t, Q)):
            canvas.place(q)
            frame = canvas.animation.at_frame(AnimationRoot(), float((tk - t[0]) * CLIP_FPS))
            for node in nodes:
                frame[node.path.removeprefix("/")].set_transform(canvas.pose(node))
            tool_path[k] = canvas.data.oMf[tool].translation
        canvas.place(Q[0])  # the arm's static pose before the animation starts
        for node in nodes:
            canvas.set_transform(node.path, canvas.pose(node))
        if path:
            rgb = (rgba(color) or PATH_COLOR)[:3]
            root = f"/meshcat/trajectories/{name}"
            canvas.set_object(f"{root}/path", geo.line(tool_path, rgb))
            dots = geo.points(tool_path, None, 3.0, attenuate=False, color=rgb)
            canvas.set_object(f"{root}/samples", dots)
        canvas.add_bounds(tool_path)
        canvas.loop = bool(loop)
        self.items.append(
            f"trajectory{info}: {float(t[-1] - t[0]):.3g} s, {len(t)} keyframes, "
            f"animates '{name}'" + ("; tool path in magenta" if path else "")
        )
        return self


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
        duration = number(trajectory.duration, "trajectory.duration")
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


__all__ = ["AnimationRoot", "TrajectoryDrawing", "load_trajectory_file", "trajectory_samples"]
