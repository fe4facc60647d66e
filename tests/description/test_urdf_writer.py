"""Generated URDFs: structure, geometry, inertia, FK against the D-H reference in two engines."""

from __future__ import annotations

import io
import itertools
import math
import re
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yourdfpy

import manip
from manip.description import catalog
from manip.description.dh import DHLink, DHTable
from manip.description.urdf import HOUSING, URDFOptions, table_to_urdf, urdf_string
from manip.description.urdf.solids import Shape

REPO = Path(__file__).resolve().parents[2]
RNG = np.random.default_rng(7)


def _configs(robot, n):
    return RNG.uniform(robot.lower, robot.upper, size=(n, robot.nq))


@pytest.fixture(scope="module", params=list(catalog.ARMS))
def arm(request):
    return manip.load(request.param)


def test_pinocchio_fk_equals_dh_reference(arm):
    model, data = arm.model, arm.model.createData()
    fid = arm.frame_id("tool")
    frame_ids = [arm.frame_id(f"dh_frame{i}") for i in range(arm.dh.dof + 1)]
    for q in _configs(arm, 100):
        pin.framesForwardKinematics(model, data, q)
        np.testing.assert_allclose(data.oMf[fid].homogeneous, arm.dh.fk(q), atol=1e-12)
        for i, T in zip(frame_ids, arm.dh.frames(q)):
            np.testing.assert_allclose(data.oMf[i].homogeneous, T, atol=1e-12)


def test_yourdfpy_fk_equals_dh_reference(arm):
    urdf = yourdfpy.URDF.load(io.BytesIO(arm.urdf.encode()), load_meshes=False)
    assert urdf.actuated_joint_names == arm.joint_names
    for q in _configs(arm, 100):
        urdf.update_cfg(q)
        T = urdf.get_transform("tool", "base_link")
        np.testing.assert_allclose(T, arm.dh.fk(q), atol=1e-12)


def test_joint_limits_and_types_reach_the_model(arm):
    np.testing.assert_allclose(arm.lower, arm.dh.lower)
    np.testing.assert_allclose(arm.upper, arm.dh.upper)
    expected = [link.joint for link in arm.dh.links]
    assert arm.joint_types() == expected


def test_every_moving_link_has_mass_geometry_and_collision(arm):
    model = arm.model
    for j in range(1, model.njoints):
        assert model.inertias[j].mass > 0
    bodies_with_geometry = {g.parentJoint for g in arm.collision_model.geometryObjects}
    assert set(range(0, model.njoints)) <= bodies_with_geometry
    assert arm.visual_model.ngeoms == arm.collision_model.ngeoms


def test_collision_pairs_skip_adjacent_links_only(arm):
    # The geometry overlaps nowhere by construction: every pair of geometries on different,
    # non-adjacent links is checked (none is "always in collision"), and the neutral
    # configuration (clipped into the limits) is free.
    model, geoms = arm.model, arm.collision_model
    parents = list(model.parents)
    body = [g.parentJoint for g in geoms.geometryObjects]
    expected = {
        (i, j)
        for i in range(len(body))
        for j in range(i + 1, len(body))
        if body[i] != body[j] and parents[body[i]] != body[j] and parents[body[j]] != body[i]
    }
    assert {(p.first, p.second) for p in geoms.collisionPairs} == expected
    data, gdata = model.createData(), pin.GeometryData(geoms)
    q_ref = np.clip(pin.neutral(model), arm.lower, arm.upper)
    assert not pin.computeCollisions(model, data, geoms, gdata, q_ref, False)


def test_puma_has_self_collision_pairs_between_forearm_and_base():
    robot = manip.load("puma560")
    joints = {
        tuple(
            sorted(
                (
                    robot.collision_model.geometryObjects[p.first].parentJoint,
                    robot.collision_model.geometryObjects[p.second].parentJoint,
                )
            )
        )
        for p in robot.collision_model.collisionPairs
    }
    assert (0, 3) in joints  # base vs forearm
    assert (1, 4) in joints


def test_single_cylinder_inertia_is_analytic():
    # One revolute joint, no lengths, the tool at its origin: link1 is its housing, behind the
    # tool flange (radius r, from 1.3 r to 0.3 r behind the tool frame), and a turret column
    # down to the pedestal (the housing hangs below {B}).
    table = DHTable(links=(DHLink("revolute"),), name="one")
    r, rho = 0.05, 1000.0
    urdf = table_to_urdf(table, URDFOptions(link_radius=r, density=rho))
    link1 = urdf.link_map["link1"]
    housing, turret = (c.geometry.cylinder for c in link1.collisions)
    assert (housing.radius, housing.length) == pytest.approx((r, 1.0 * r))
    np.testing.assert_allclose(link1.collisions[0].origin[:3, 3], [0, 0, -0.8 * r], atol=1e-15)
    assert (turret.radius, turret.length) == pytest.approx((r, 1.3 * r))  # −1.3 r to −2.6 r
    mass = rho * math.pi * r**2 * (1.0 * r + 1.3 * r)
    assert link1.inertial.mass == pytest.approx(mass, rel=1e-12)
    com = -(0.8 * 1.0 + 1.95 * 1.3) / 2.3 * r
    np.testing.assert_allclose(link1.inertial.origin[:3, 3], [0, 0, com], atol=1e-15)
    # A solid cylinder's inertia, as the writer computes it for every primitive.
    m, radius, length = 2.0, 0.1, 0.4
    shape = Shape("cylinder", np.eye(4), (radius, length), "joint")
    inertia = shape.inertia(m / (math.pi * radius**2 * length))
    ixx = m * (3 * radius**2 + length**2) / 12
    np.testing.assert_allclose(inertia.inertia, np.diag([ixx, ixx, m * radius**2 / 2]), atol=1e-15)
    # Pinocchio merges the fixed tool flange (radius 0.7 r, 0.3 r thick) into link1.
    model = pin.buildModelFromXML(urdf_string(table, URDFOptions(link_radius=r, density=rho)))
    flange = rho * math.pi * (0.7 * r) ** 2 * (0.3 * r)
    assert model.inertias[1].mass == pytest.approx(mass + flange, rel=1e-12)


def test_link_geometry_follows_the_common_normal():
    # A planar 2R link of length 0.3 to the tool: its rod runs along X2, from the surface of the
    # elbow housing to the tool frame.
    robot = manip.load("planar2r")
    cylinders = [
        g
        for g in robot.visual_model.geometryObjects
        if g.parentJoint == 2 and isinstance(g.geometry, __import__("coal").Cylinder)
    ]
    housing = cylinders[0]  # the elbow housing comes first
    rod = max(cylinders, key=lambda g: g.geometry.halfLength)
    np.testing.assert_allclose(abs(rod.placement.rotation[:, 2]), [1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(rod.placement.translation[1:], 0, atol=1e-12)
    start = rod.placement.translation[0] - rod.geometry.halfLength
    end = rod.placement.translation[0] + rod.geometry.halfLength
    R, r = housing.geometry.radius, rod.geometry.radius
    assert start == pytest.approx(math.sqrt(R**2 - r**2))  # its end disk just inside the housing
    assert end == pytest.approx(0.3)  # … to the tool frame (l2 = 0.3): the flange lies across it


def test_spherical_wrist_is_one_knuckle():
    # The PUMA's wrist axes meet at the tool frame. Joint 4 rolls about the forearm: its housing
    # is a collar on the forearm, set back from the knuckle, with the link up to it; joint 5's
    # housing is the knuckle; joint 6 (nested in it, no room behind the flange) carries only
    # the tool flange.
    robot = manip.load("puma560")
    parts = {
        j: [g for g in robot.visual_model.geometryObjects if g.parentJoint == j] for j in (4, 5, 6)
    }
    assert [len(parts[j]) for j in (4, 5, 6)] == [2, 1, 1]
    collar, stub = parts[4]
    knuckle = parts[5][0].geometry
    assert collar.geometry.radius == pytest.approx(HOUSING * stub.geometry.radius)
    z_collar, z_stub = collar.placement.translation[2], stub.placement.translation[2]
    assert z_collar + collar.geometry.halfLength == pytest.approx(z_stub - stub.geometry.halfLength)
    # The stub ends at the knuckle's surface: the tool side can tilt without reaching it.
    assert z_stub + stub.geometry.halfLength == pytest.approx(-knuckle.radius)
    assert parts[6][0].name == "tool_0"


def test_urdf_loads_from_a_file_in_both_engines(tmp_path):
    robot = manip.load("scara")
    path = tmp_path / "scara.urdf"
    path.write_text(robot.urdf)
    again = manip.from_urdf(path)
    assert again.tool_frame == "tool" and again.nq == 4
    q = _configs(robot, 1)[0]
    np.testing.assert_allclose(manip.fk(again, q), robot.dh.fk(q), atol=1e-12)
    urdf = yourdfpy.URDF.load(str(path), load_meshes=False)
    assert len(urdf.robot.links) == len(robot.urdf.split("<link ")) - 1


def test_table_to_urdf_uses_yourdfpy_objects():
    urdf = table_to_urdf(catalog.arm("rpr").table)
    assert isinstance(urdf, yourdfpy.URDF)
    joint = urdf.robot.joints[[j.name for j in urdf.robot.joints].index("joint2")]
    assert joint.type == "prismatic"
    assert (joint.limit.lower, joint.limit.upper) == (0.2, 0.6)


@pytest.mark.parametrize("name", list(catalog.ARMS))
def test_committed_urdf_is_current(name):
    committed = REPO / "urdf" / f"{name}.urdf"
    assert committed.exists(), f"urdf/{name}.urdf missing: run python -m manip.description.catalog urdf"
    # Numbers are compared to 12 significant digits: the last bits of the inertias differ
    # between BLAS builds (summation order), which says nothing about the file being current.
    assert _rounded(committed.read_text()) == _rounded(urdf_string(catalog.arm(name).table)), (
        f"urdf/{name}.urdf is out of date: run python -m manip.description.catalog urdf"
    )


def _rounded(text: str) -> str:
    """The text with every floating-point number rounded to 12 significant digits."""
    number = re.compile(r"-?\d+\.\d+(?:[eE][-+]?\d+)?|-?\d+[eE][-+]?\d+")
    return number.sub(lambda m: f"{float(m.group()) + 0.0:.11e}", text)


def _gaps(robot, q):
    """Distance between two collision geometries at ``q`` [m] (≤ 0 when they touch)."""
    import coal

    model, geoms = robot.model, robot.collision_model
    data, gdata = model.createData(), pin.GeometryData(geoms)
    pin.updateGeometryPlacements(model, data, geoms, gdata, q)
    objects = geoms.geometryObjects

    def gap(a, b):
        ta = coal.Transform3s(gdata.oMg[a].rotation, gdata.oMg[a].translation)
        tb = coal.Transform3s(gdata.oMg[b].rotation, gdata.oMg[b].translation)
        result = coal.DistanceResult()
        return coal.distance(
            objects[a].geometry, ta, objects[b].geometry, tb, coal.DistanceRequest(), result
        )

    return gap


@pytest.mark.parametrize("name", list(catalog.ARMS))
def test_geometry_is_connected(name):
    # Every link's primitives form one piece, and it touches its parent's, at the neutral pose
    # and at both ends of every joint range (a prismatic member stays in its sleeve).
    robot = manip.load(name)
    parents = list(robot.model.parents)
    by_body: dict[int, list[int]] = {}
    for k, g in enumerate(robot.collision_model.geometryObjects):
        by_body.setdefault(g.parentJoint, []).append(k)
    tol = 1e-6
    for q in (
        np.clip(pin.neutral(robot.model), robot.lower, robot.upper),
        robot.lower,
        robot.upper,
    ):
        gap = _gaps(robot, q)
        for body, parts in by_body.items():
            piece, rest = [parts[0]], parts[1:]
            while rest:
                joined = [b for b in rest if any(gap(a, b) <= tol for a in piece)]
                assert joined, (name, body, "parts not connected")
                piece += joined
                rest = [b for b in rest if b not in joined]
            if body > 0:
                parent = by_body[parents[body]]
                assert min(gap(a, b) for a in parts for b in parent) <= tol, (name, body)


def test_tool_side_of_a_spherical_wrist_clears_the_forearm():
    # ABB IRB 120 and KUKA KR 6: the flange and the links beyond the wrist never touch the
    # forearm or the roll link over axis 5's whole range (±120°), whatever axes 4 and 6 do.
    for name in ("abb_irb120", "kuka_kr6_r900"):
        robot = manip.load(name)
        model, geoms = robot.model, robot.collision_model
        data, gdata = model.createData(), pin.GeometryData(geoms)
        q = robot.configuration("ready").copy()
        for q4, q5, q6 in itertools.product(
            np.linspace(-3, 3, 7), np.radians([-120, -60, 0, 60, 120]), (0.0, 1.0)
        ):
            q[3:] = q4, q5, q6
            assert not pin.computeCollisions(model, data, geoms, gdata, q, True), (name, q)
