"""The :class:`Scene`: arms, frames, workspaces, ellipsoids, singularities, motions, obstacles.

A scene is a list of MeshCat commands recorded in-process (see
:mod:`manip.render.scene.recording`); every ``add_*`` method draws a result computed elsewhere
in manip and places geometry by forward kinematics (Pinocchio), nothing more. The methods live
with their concept: :mod:`~manip.render.scene.arms` (arms and frames),
:mod:`~manip.render.scene.points` (workspace clouds), :mod:`~manip.render.scene.singularity`
(ellipsoids and singular configurations), :mod:`~manip.render.scene.animation` (trajectories),
:mod:`~manip.render.scene.obstacles` (a collision world's obstacles) and
:mod:`~manip.render.scene.page` (camera and output), all drawing on one
:class:`~manip.render.scene.canvas.Canvas`.
"""

from __future__ import annotations

from typing import Any

from manip.errors import InvalidInput
from manip.model.collision import check_world
from manip.model.robot import Robot
from manip.render.scene.animation import TrajectoryDrawing
from manip.render.scene.arms import ArmDrawing
from manip.render.scene.canvas import Canvas, Legend
from manip.render.scene.obstacles import ObstacleDrawing
from manip.render.scene.page import PageOutput
from manip.render.scene.points import WorkspaceDrawing
from manip.render.scene.singularity import SingularityDrawing


class Scene(
    ArmDrawing,
    WorkspaceDrawing,
    SingularityDrawing,
    TrajectoryDrawing,
    ObstacleDrawing,
    PageOutput,
):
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
        robot: The robot (:func:`manip.load` makes one).
        title: Page title and overlay heading (default: the robot's name).
        grid: Draw grid lines parallel to the base XY plane at the foot of the arm (its lowest
            geometry, or z = 0 if that is higher), spaced 1, 2, 2.5 or 5 × 10^k m, about a
            quarter of the scene's radius.
        world: A :class:`~manip.model.collision.CollisionWorld` of the robot: its obstacles
            are drawn (:meth:`add_obstacles`), and obstacles added later join it.

    Attributes:
        robot: The robot.
        title: The title.
        legends: Colour scales shown in the overlay.
        items: One line per thing drawn (shown in the overlay).
        canvas: The recorded commands and the drawing state (:class:`Canvas`).

    Raises:
        InvalidInput: ``robot`` is not a Robot, or ``world`` not a collision world of it.
    """

    def __init__(
        self,
        robot: Robot,
        *,
        title: str | None = None,
        grid: bool = True,
        world: Any = None,
    ) -> None:
        if not isinstance(robot, Robot):
            raise InvalidInput(f"Scene takes a Robot (manip.load(...)), got {type(robot).__name__}")
        self.robot = robot
        self.title = str(title) if title is not None else self.robot.name
        self.grid = bool(grid)
        self.legends: list[Legend] = []
        self.items: list[str] = []
        self.canvas = Canvas(robot)
        if world is not None:
            self.canvas.world = check_world(world, robot)
            if self.canvas.world.obstacles:
                self.add_obstacles()


__all__ = ["Scene"]
