"""The one collision world: a robot's collision geometry, the pairs checked, and the obstacles.

Workspace filtering, scenes and the planners all ask a :class:`CollisionWorld` whether a
configuration collides, and nothing else builds coal pairs of its own. The world is one
Pinocchio ``GeometryModel``: the robot's collision geometry (coal primitives or meshes), then the
world-fixed obstacles (``parentJoint == 0``), with the robot's self-collision pairs and every
(moving robot geometry, obstacle) pair active. A mobile base's footprint is robot geometry on
its planar root joint, so it collides with the floor's obstacles like any link.

The world is immutable and picklable: :meth:`CollisionWorld.with_obstacles` returns a new one;
the scratch ``pinocchio.Data`` / ``GeometryData`` live per thread and are rebuilt after
unpickling. Obstacles are described here too (:func:`obstacle_objects` reads every form a user
may give), so a scene draws the obstacles of a world (:meth:`Scene.add_obstacles
<manip.render.scene.Scene.add_obstacles>`) and builds none of its own.
"""

from __future__ import annotations

import threading
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin

from manip.errors import InvalidInput
from manip.safety import quote
from manip.safety.budget import require_count


@dataclass(frozen=True)
class Contact:
    """One colliding pair at a configuration: the two geometries' names."""

    first: str
    second: str


class CollisionWorld:
    """A robot's collision geometry with its checked pairs, plus world-fixed obstacles.

    Args:
        model: The robot's kinematic model.
        collision_model: Its collision geometry with the self-collision pairs to check (see
            :func:`manip.model.self_collision.set_self_collision_pairs`); copied, never changed.
        obstacles: World-fixed obstacles: ``GeometryObject`` (joint 0) or ``(coal geometry,
            4×4 pose)`` pairs, or a ``GeometryModel`` of such objects.
        self_collision: Whether the robot's own pairs are checked.
        reserved: Names of the robot's other geometry (its visual model): obstacles given as a
            ``GeometryModel`` leave out objects of these names, and numbered obstacles are
            named around them, as around the collision geometry's names.
    """

    def __init__(
        self,
        model: pin.Model,
        collision_model: pin.GeometryModel,
        obstacles: Any = (),
        *,
        self_collision: bool = True,
        reserved: Iterable[str] = (),
    ) -> None:
        self.model = model
        self.robot_geometry = collision_model
        self.self_collision = bool(self_collision)
        self.reserved = frozenset(reserved)
        self._robot_count = len(collision_model.geometryObjects)
        taken = {g.name for g in collision_model.geometryObjects} | self.reserved
        self.geometry = self._build(obstacle_objects(obstacles, taken))
        self._local = threading.local()

    @property
    def obstacles(self) -> tuple[pin.GeometryObject, ...]:
        """The world-fixed obstacles (copies of what was given)."""
        return tuple(list(self.geometry.geometryObjects)[self._robot_count :])

    def _build(self, obstacles: list[pin.GeometryObject]) -> pin.GeometryModel:
        world = pin.GeometryModel()
        robot = list(self.robot_geometry.geometryObjects)
        for g in robot:
            world.addGeometryObject(g.copy())
        for g in obstacles:
            world.addGeometryObject(g.copy())
        if self.self_collision:
            for pair in self.robot_geometry.collisionPairs:
                world.addCollisionPair(pin.CollisionPair(pair.first, pair.second))
        n = len(robot)
        for i, g in enumerate(robot):
            if g.parentJoint == 0:
                continue  # fixed robot parts (the base) cannot move into an obstacle
            for k in range(len(obstacles)):
                world.addCollisionPair(pin.CollisionPair(i, n + k))
        return world

    # ------------------------------------------------------------------ derived worlds
    def with_obstacles(self, obstacles: Any) -> CollisionWorld:
        """A new world with ``obstacles`` added to this one's."""
        return CollisionWorld(
            self.model,
            self.robot_geometry,
            [*self.obstacles, *obstacle_objects(obstacles, self._names())],
            self_collision=self.self_collision,
            reserved=self.reserved,
        )

    def _names(self) -> set[str]:
        return {g.name for g in self.geometry.geometryObjects} | self.reserved

    @property
    def pairs(self) -> int:
        """Number of geometry pairs checked."""
        return len(self.geometry.collisionPairs)

    # ------------------------------------------------------------------ queries
    def _scratch(self) -> tuple[pin.Data, pin.GeometryData]:
        local = self._local
        if getattr(local, "data", None) is None:
            local.data = self.model.createData()
            local.geometry_data = pin.GeometryData(self.geometry)
        return local.data, local.geometry_data

    def _q(self, q: Any) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.shape != (self.model.nq,) or not np.all(np.isfinite(q)):
            raise InvalidInput(f"q: expected {self.model.nq} finite values, got shape {q.shape}")
        return q

    def in_collision(self, q: Any) -> bool:
        """Whether any checked pair collides at ``q`` (stops at the first contact)."""
        if self.pairs == 0:
            return False
        data, geometry_data = self._scratch()
        return bool(
            pin.computeCollisions(self.model, data, self.geometry, geometry_data, self._q(q), True)
        )

    def contacts(self, q: Any) -> list[Contact]:
        """Every colliding pair at ``q``, by geometry name."""
        if self.pairs == 0:
            return []
        data, geometry_data = self._scratch()
        pin.computeCollisions(self.model, data, self.geometry, geometry_data, self._q(q), False)
        names = [g.name for g in self.geometry.geometryObjects]
        out = []
        for k, pair in enumerate(self.geometry.collisionPairs):
            if geometry_data.collisionResults[k].isCollision():
                out.append(Contact(names[pair.first], names[pair.second]))
        return out

    def clearance(self, q: Any) -> float:
        """The smallest distance between any checked pair at ``q`` [m] (≤ 0 in contact;
        ``inf`` with no pair)."""
        if self.pairs == 0:
            return float("inf")
        data, geometry_data = self._scratch()
        pin.computeDistances(self.model, data, self.geometry, geometry_data, self._q(q))
        return float(min(r.min_distance for r in geometry_data.distanceResults))

    def in_collision_batch(self, Q: Any) -> np.ndarray:
        """Collision of each row of ``Q`` (shape ``(N, nq)``) → bool array ``(N,)``.

        Pinocchio's batch collision check (broadphase per configuration, first contact stops),
        on one thread.
        """
        Q = np.asarray(Q, dtype=float)
        if Q.ndim != 2 or Q.shape[1] != self.model.nq:
            raise InvalidInput(f"Q: expected shape (N, {self.model.nq}), got {Q.shape}")
        require_count(Q.shape[0], "configurations to check for collision")
        if self.pairs == 0 or Q.shape[0] == 0:
            return np.zeros(Q.shape[0], dtype=bool)
        local = self._local
        if getattr(local, "pool", None) is None:
            local.pool = pin.GeometryPool(self.model, self.geometry, 1)
        return np.asarray(
            pin.computeCollisionsInParallel(1, local.pool, np.asfortranarray(Q.T), True), dtype=bool
        )

    def collision_free(self, Q: Any) -> tuple[np.ndarray, int]:
        """The rows of ``Q`` (shape ``(N, nq)``) that collide nowhere, and how many were
        dropped (:meth:`in_collision_batch`; ``Q`` itself, as an array, when none collides).

        Raises:
            InvalidInput: ``Q`` is not of shape ``(N, nq)``.
        """
        Q = np.asarray(Q, dtype=float)
        hit = self.in_collision_batch(Q)
        if not hit.any():
            return Q, 0
        return Q[~hit], int(hit.sum())

    # ------------------------------------------------------------------ pickling
    def __getstate__(self) -> dict[str, Any]:
        state = self.__dict__.copy()
        state.pop("_local")  # scratch data: rebuilt on first use after unpickling
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)
        self._local = threading.local()

    def __repr__(self) -> str:
        return (
            f"CollisionWorld({len(self.robot_geometry.geometryObjects)} robot geometries, "
            f"{len(self.obstacles)} obstacles, {self.pairs} pairs)"
        )


def obstacle_objects(obstacles: Any, taken: Iterable[str] = ()) -> list[pin.GeometryObject]:
    """World-fixed geometry objects from what a user gives as obstacles.

    Args:
        obstacles: A ``GeometryModel`` (its joint-0 objects whose names are not ``taken``), an
            object with a ``geometry_model`` attribute holding one, a :class:`CollisionWorld`
            (its obstacles), or an iterable of ``GeometryObject`` (joint 0) and ``(coal
            geometry, pose)`` pairs (pose: 4×4 or ``pin.SE3``).
        taken: Names already used (the robot's geometry): obstacles are renamed around them.

    Raises:
        InvalidInput: anything else, naming the item.
    """
    if isinstance(obstacles, CollisionWorld):
        return list(obstacles.obstacles)
    used = set(taken)
    if not isinstance(obstacles, pin.GeometryModel) and isinstance(
        getattr(obstacles, "geometry_model", None), pin.GeometryModel
    ):
        obstacles = obstacles.geometry_model
    if isinstance(obstacles, pin.GeometryModel):
        return [g for g in obstacles.geometryObjects if g.parentJoint == 0 and g.name not in used]
    if isinstance(obstacles, (str, bytes)) or not isinstance(obstacles, Iterable):
        raise InvalidInput(
            "obstacles must be a GeometryModel, a collision world, or GeometryObjects / "
            f"(coal geometry, pose) pairs, got {type(obstacles).__name__}"
        )
    out = []
    for k, item in enumerate(obstacles):
        if isinstance(item, pin.GeometryObject):
            if item.parentJoint != 0:
                raise InvalidInput(
                    f"obstacle {quote(item.name)} hangs on joint {item.parentJoint}: obstacles "
                    "must be fixed in the world (joint 0)"
                )
            out.append(item)
            used.add(item.name)
            continue
        out.append(_pair_object(item, k, used))
    return out


def _pair_object(item: Any, k: int, used: set[str]) -> pin.GeometryObject:
    try:
        shape, pose = item
        T = np.asarray(pose.homogeneous if hasattr(pose, "homogeneous") else pose, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput(
            f"obstacle {k}: expected a GeometryObject or a (coal geometry, pose) pair"
        ) from None
    if T.shape != (4, 4) or not np.all(np.isfinite(T)):
        raise InvalidInput(f"obstacle {k}: the pose must be a finite 4×4 transform")
    name = f"obstacle_{k}"
    while name in used:
        name += "_"
    used.add(name)
    try:
        return pin.GeometryObject(name, 0, pin.SE3(T), shape)
    except Exception:  # noqa: BLE001 - Boost.Python raises ArgumentError
        raise InvalidInput(
            f"obstacle {k}: {type(shape).__name__} is not a coal collision geometry"
        ) from None


def robot_world(robot: Any, obstacles: Any = (), *, self_collision: bool = True) -> CollisionWorld:
    """The collision world of a :class:`~manip.model.robot.Robot` (its model and collision
    geometry; its visual geometry's names are reserved, see :class:`CollisionWorld`).

    Args:
        robot: The robot.
        obstacles: World-fixed obstacles (see :func:`obstacle_objects`).
        self_collision: Whether the robot's own pairs are checked.
    """
    visual = getattr(robot, "visual_model", None)
    return CollisionWorld(
        robot.model,
        robot.collision_model,
        obstacles,
        self_collision=self_collision,
        reserved=[g.name for g in visual.geometryObjects] if visual is not None else (),
    )


def check_world(world: Any, robot: Any) -> CollisionWorld:
    """``world``, checked to be a :class:`CollisionWorld` of ``robot``'s kinematic model.

    Raises:
        InvalidInput: not a collision world, or one of another model (its joints differ).
    """
    if not isinstance(world, CollisionWorld):
        raise InvalidInput(
            f"world must be a CollisionWorld (manip.model.collision.robot_world), "
            f"got {type(world).__name__}"
        )
    model = robot.model
    if world.model is not model and (
        world.model.nq != model.nq or list(world.model.names) != list(model.names)
    ):
        raise InvalidInput(
            f"the collision world is of another model ({world.model.nq} coordinates, joints "
            f"{', '.join(list(world.model.names)[1:]) or 'none'}) than robot {quote(robot.name)}"
        )
    return world


__all__ = ["CollisionWorld", "Contact", "check_world", "obstacle_objects", "robot_world"]
