"""Obstacles: the world-fixed geometry of a collision world, drawn (the world is the model's).

:class:`ObstacleDrawing` holds :meth:`~manip.render.scene.Scene.add_obstacles` and the scene's
:attr:`~manip.render.scene.Scene.world`: obstacles exist in one place, a
:class:`~manip.model.collision.CollisionWorld` (which reads their descriptions, see
:func:`~manip.model.collision.obstacle_objects`), and the scene only draws what it holds.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from manip.model.collision import CollisionWorld, robot_world
from manip.render.scene import geometry as geo
from manip.render.scene.canvas import SceneBase
from manip.render.scene.checks import opacity as check_opacity
from manip.render.scene.checks import rgba, safe_name
from manip.render.scene.options import OBSTACLE_COLOR

if TYPE_CHECKING:
    from typing import Self


class ObstacleDrawing(SceneBase):
    """The obstacle drawing of a :class:`~manip.render.scene.Scene`."""

    @property
    def world(self) -> CollisionWorld:
        """The collision world of the scene: the one it was given (else the robot's,
        :func:`~manip.model.collision.robot_world`) with the obstacles added since."""
        if self.canvas.world is None:
            self.canvas.world = robot_world(self.robot)
        return self.canvas.world

    def add_obstacles(
        self,
        obstacles: Any = None,
        *,
        color: Sequence[float] | None = None,
        opacity: float = 0.6,
    ) -> Self:
        """Draw obstacles (coal geometry fixed in the world), added to the scene's
        :attr:`world`.

        Args:
            obstacles: A :class:`~manip.model.collision.CollisionWorld` (its obstacles), a
                ``pinocchio.GeometryModel`` (its objects on the universe joint that are not the
                robot's own geometry), an object with a ``geometry_model`` attribute holding
                one, or an iterable of ``pinocchio.GeometryObject`` or of ``(coal geometry, 4×4
                pose)`` pairs (read by :func:`~manip.model.collision.obstacle_objects`);
                ``None``: every obstacle of the scene's world (the one given to the scene).
            color: RGB(A) in [0, 1] (default: the geometry's own colour when it has one).
            opacity: Opacity in (0, 1].

        Raises:
            InvalidInput: something that is not obstacles.
        """
        before = self.world
        if obstacles is None:
            world, objects = before, before.obstacles
        else:
            world = before.with_obstacles(obstacles)
            objects = world.obstacles[len(before.obstacles) :]
        alpha = check_opacity(opacity)
        self.canvas.world = world
        canvas = self.canvas
        group = canvas.unique("obstacles")
        for k, obj in enumerate(objects):
            own = np.asarray(obj.meshColor, dtype=float)
            shade = rgba(color) or (tuple(own) if own[:3].any() else OBSTACLE_COLOR)
            path = f"/meshcat/obstacles/{group}/{k}_{safe_name(obj.name)}"
            for part_name, part in geo.geometry_parts(obj, shade, alpha):
                canvas.set_object(f"{path}/{part_name}", part)
            T = obj.placement.homogeneous
            canvas.set_transform(path, T)
            canvas.add_bounds(geo.local_corners(obj) @ T[:3, :3].T + T[:3, 3])
        self.items.append(f"{len(objects)} obstacle{'s' if len(objects) != 1 else ''}")
        return self


__all__ = ["ObstacleDrawing"]
