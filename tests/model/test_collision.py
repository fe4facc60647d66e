"""manip.model.collision: one collision world, checked against coal's own distance answers."""

from __future__ import annotations

import pickle

import coal
import numpy as np
import pinocchio as pin
import pytest

from manip.errors import InvalidInput
from manip.model.collision import CollisionWorld, check_world, obstacle_objects, robot_world


def _at(x, y, z):
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


def test_self_pairs_are_the_robots(puma):
    world = robot_world(puma)
    assert world.pairs == len(puma.collision_model.collisionPairs)
    assert not world.in_collision(puma.configuration("qn"))
    assert world.contacts(puma.configuration("qn")) == []
    assert robot_world(puma, self_collision=False).pairs == 0


def test_obstacle_clearance_is_a_sphere_distance(planar2r):
    """A sphere on the outstretched arm's line: its gap to the tool's disc (axis z at
    x = 0.4 + 0.3 m, the link lengths) is 5 − 0.1 − (0.7 + disc radius), to coal's precision."""
    world = robot_world(planar2r, [(coal.Sphere(0.1), _at(5.0, 0.0, 0.0))], self_collision=False)
    q = np.zeros(planar2r.nq)
    tool = next(g for g in planar2r.collision_model.geometryObjects if g.name == "tool_0")
    assert world.clearance(q) == pytest.approx(5.0 - 0.1 - (0.7 + tool.geometry.radius), abs=1e-9)
    near = robot_world(planar2r, [(coal.Sphere(0.1), _at(0.5, 0.0, 0.0))], self_collision=False)
    assert near.in_collision(q) and near.clearance(q) < 0
    assert {c.second for c in near.contacts(q)} == {"obstacle_0"}


def test_batch_equals_single_checks(puma):
    world = robot_world(puma, [(coal.Box(0.3, 0.3, 0.3), _at(0.5, 0.2, 0.1))])
    Q = puma.space.sample(np.random.default_rng(3), 2000)
    batch = world.in_collision_batch(Q)
    single = np.array([world.in_collision(q) for q in Q])
    np.testing.assert_array_equal(batch, single)
    assert 0 < batch.sum() < len(Q)


def test_worlds_are_immutable_and_pickle(puma):
    world = robot_world(puma)
    more = world.with_obstacles([(coal.Sphere(0.2), _at(0.6, 0.15, 0.0))])
    assert len(world.obstacles) == 0 and len(more.obstacles) == 1
    q = puma.configuration("qn")
    assert more.in_collision(q) and not world.in_collision(q)
    back = pickle.loads(pickle.dumps(more))
    assert back.in_collision(q) and back.pairs == more.pairs
    assert isinstance(back, CollisionWorld) and back.obstacles[0].name == "obstacle_0"


def test_bad_obstacles_are_named(puma):
    with pytest.raises(InvalidInput, match="obstacle 0: expected a GeometryObject"):
        robot_world(puma, [42])
    with pytest.raises(InvalidInput, match="obstacle 0: the pose must be a finite 4×4"):
        robot_world(puma, [(coal.Sphere(0.1), np.full((4, 4), np.nan))])
    with pytest.raises(InvalidInput, match="is not a coal collision geometry"):
        robot_world(puma, [("sphere", np.eye(4))])
    with pytest.raises(InvalidInput, match="obstacles must be"):
        robot_world(puma, "box")
    with pytest.raises(InvalidInput, match="expected 6 finite values"):
        robot_world(puma).in_collision([0, 0])


def test_collision_free_drops_and_counts_the_batch_hits(puma):
    world = robot_world(puma, [(coal.Box(0.3, 0.3, 0.3), _at(0.5, 0.2, 0.1))])
    Q = puma.space.sample(np.random.default_rng(3), 2000)
    free, dropped = world.collision_free(Q)
    hit = world.in_collision_batch(Q)
    np.testing.assert_array_equal(free, Q[~hit])
    assert dropped == hit.sum() > 0
    clear = robot_world(puma, self_collision=False)  # no pair: nothing dropped, nothing copied
    same, none = clear.collision_free(Q)
    assert same is Q and none == 0
    with pytest.raises(InvalidInput, match="expected shape"):
        world.collision_free(Q[:, :3])


def test_obstacles_of_a_geometry_model_skip_the_robots_names(puma):
    model = pin.GeometryModel()
    for obj in puma.collision_model.geometryObjects:
        model.addGeometryObject(obj)
    model.addGeometryObject(pin.GeometryObject("lamp", 0, pin.SE3(_at(1, 1, 0)), coal.Sphere(0.1)))
    table = pin.GeometryObject("table", 0, pin.SE3(_at(0.5, -0.4, 0.1)), coal.Box(0.4, 0.6, 0.2))
    model.addGeometryObject(table)

    class Holder:  # anything that carries a GeometryModel as ``geometry_model``
        geometry_model = model

    for given in (model, Holder()):
        assert [g.name for g in robot_world(puma, given).obstacles] == ["lamp", "table"]
    reserved = CollisionWorld(puma.model, puma.collision_model, model, reserved={"lamp"})
    assert [g.name for g in reserved.obstacles] == ["table"]
    more = reserved.with_obstacles([(coal.Sphere(0.1), _at(2, 0, 0))])
    assert more.reserved == {"lamp"} and [g.name for g in more.obstacles] == [
        "table",
        "obstacle_0",
    ]
    assert [g.name for g in obstacle_objects(model, ["lamp", "base_link_0"])] == ["table"]


def test_a_world_is_checked_against_its_robot(puma, planar2r):
    world = robot_world(puma)
    assert check_world(world, puma) is world
    with pytest.raises(InvalidInput, match="world must be a CollisionWorld"):
        check_world(puma.collision_model, puma)
    with pytest.raises(InvalidInput, match="another model"):
        check_world(robot_world(planar2r), puma)
