"""Loading robots: every spec kind, example-robot-data, and the errors of bad specs."""

from __future__ import annotations

import warnings

import numpy as np
import pinocchio as pin
import pytest

import manip
from manip.description import catalog
from manip.errors import (
    FrameNotFound,
    InvalidInput,
    JointLimitError,
    JointLimitWarning,
    RobotNotFound,
    SpecFileError,
    URDFError,
)

YAML_ARM = """\
name: my_arm
convention: modified
units: {length: m, angle: deg}
links:
  - {joint: revolute,  alpha: 0,  a: 0,   d: 0,   theta: 0, lower: -170, upper: 170}
  - {joint: prismatic, alpha: 90, a: 0,   d: 0.1, theta: 0, lower: 0.0,  upper: 0.5}
  - {joint: revolute,  alpha: 0,  a: 0.3, d: 0,   theta: 90}
tool: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}
"""


def test_load_builtin():
    robot = manip.load("puma560")
    assert robot.name == "puma560" and robot.dof == 6 and robot.nq == 6
    assert robot.dh is not None and robot.tool_frame == "tool"
    assert robot.joint_names == [f"joint{i}" for i in range(1, 7)]
    assert robot.collision_model.ngeoms > 0 and len(robot.collision_model.collisionPairs) > 0


def test_load_yaml(tmp_path):
    path = tmp_path / "my_arm.yaml"
    path.write_text(YAML_ARM)
    robot = manip.load(str(path))
    assert robot.name == "my_arm" and robot.joint_types() == ["revolute", "prismatic", "revolute"]
    q = [0.2, 0.3, -0.1]
    np.testing.assert_allclose(manip.fk(robot, q), robot.dh.fk(q), atol=1e-12)


def test_load_urdf_path(tmp_path):
    path = tmp_path / "ur5.urdf"
    path.write_text(manip.load("ur5").urdf)
    robot = manip.load(path)
    assert robot.dh is None and robot.tool_frame == "tool" and robot.urdf_path == path
    assert robot.dof == 6


def test_load_dhtable_and_robot_passthrough():
    table = catalog.arm("planar2r").table
    robot = manip.load(table)
    assert robot.dh is table
    assert manip.load(robot) is robot


@pytest.mark.parametrize(
    ("name", "dof", "tool"),
    [("panda", 7, "panda_hand_tcp"), ("ur5", 6, "tool0"), ("ur10", 6, "tool0")],
)
def test_example_robot_data(name, dof, tool):
    robot = manip.load(f"erd:{name}")
    assert robot.dof == dof and robot.nq == dof and robot.tool_frame == tool
    assert "ready" in robot.configurations
    assert len(robot.collision_model.collisionPairs) > 0
    for pair in robot.collision_model.collisionPairs:
        a = robot.collision_model.geometryObjects[pair.first].parentJoint
        b = robot.collision_model.geometryObjects[pair.second].parentJoint
        assert a != b


def test_erd_panda_fingers_are_locked_and_default_from_srdf():
    robot = manip.load("erd:panda")
    assert "panda_finger_joint1" not in robot.joint_names
    np.testing.assert_allclose(
        robot.configuration("default"), [0, -0.785398, 0, -2.35619, 0, 1.5707, 0.785398]
    )


def test_tool_frame_override():
    robot = manip.load("erd:ur5", tool_frame="wrist_3_link")
    assert robot.tool_frame == "wrist_3_link"
    with pytest.raises(FrameNotFound, match="valid frames"):
        manip.load("erd:ur5", tool_frame="nope")


def test_unknown_robot_suggests_close_names():
    with pytest.raises(RobotNotFound, match="did you mean puma560"):
        manip.load("puma650")
    with pytest.raises(RobotNotFound, match="did you mean erd:panda"):
        manip.load("erd:pandas")


def test_missing_files(tmp_path):
    with pytest.raises(SpecFileError, match="no such file"):
        manip.load(str(tmp_path / "arm.yaml"))
    with pytest.raises(SpecFileError, match="no such file"):
        manip.load(str(tmp_path / "arm.urdf"))
    with pytest.raises(SpecFileError, match="no such file"):
        manip.load("some/dir/arm")


def test_unknown_file_type(tmp_path):
    path = tmp_path / "arm.txt"
    path.write_text("hello")
    with pytest.raises(SpecFileError, match="unknown robot file type '.txt'"):
        manip.load(str(path))


def test_unparsable_urdf(tmp_path):
    path = tmp_path / "bad.urdf"
    path.write_text(
        "<robot name='x'><link name='a'/><joint name='j' type='revolute'></joint></robot>"
    )
    with pytest.raises(URDFError, match=r"joint .j.: no <parent link=...>"):
        manip.load(str(path))
    path.write_text("not xml at all")
    with pytest.raises(URDFError):
        manip.load(str(path))


def test_unreadable_file(tmp_path):
    path = tmp_path / "binary.yaml"
    path.write_bytes(b"\xff\xfe\x00bad")
    with pytest.raises(SpecFileError, match="not UTF-8 text"):
        manip.load(str(path))


def test_check_q():
    robot = manip.load("puma560")
    with pytest.raises(InvalidInput, match="needs 6 joint values"):
        robot.check_q(np.zeros(5))
    with pytest.raises(InvalidInput, match="finite"):
        robot.check_q([0, 0, np.nan, 0, 0, 0])
    with pytest.raises(InvalidInput, match="must be an array of numbers"):
        robot.check_q(["a", 0, 0, 0, 0, 0])
    outside = np.array([0, 1.0, 0, 0, 0, 0])  # θ2 upper limit is 45°
    with pytest.warns(JointLimitWarning, match=r"joint2=1 not in \[-3.92699, 0.785398\]"):
        robot.check_q(outside)
    with pytest.raises(JointLimitError, match="joint2"):
        robot.check_q(outside, limits="raise")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        robot.check_q(outside, limits="ignore")
        robot.check_q(np.zeros(6))


def test_named_configuration_errors():
    robot = manip.load("planar2r")
    with pytest.raises(InvalidInput, match="unknown configuration 'home'.*zero"):
        robot.configuration("home")


def test_continuous_joints_take_angles(tmp_path):
    urdf = manip.load("planar2r").urdf.replace('type="revolute"', 'type="continuous"', 1)
    path = tmp_path / "cont.urdf"
    path.write_text(urdf)
    robot = manip.load(str(path))
    assert robot.nq == 3 and robot.nv == 2
    assert robot.joint_types() == ["continuous", "revolute"]
    q = robot.q_from_joint_values([0.3, 0.2])
    np.testing.assert_allclose(q, [np.cos(0.3), np.sin(0.3), 0.2])
    T = manip.fk(robot, q)
    np.testing.assert_allclose(
        T[:3, 3], manip.fk(manip.load("planar2r"), [0.3, 0.2])[:3, 3], atol=1e-12
    )
    assert robot.limit_violation(q) == ""
    np.testing.assert_allclose(robot.joint_values(q), [0.3, 0.2], atol=1e-15)
    with pytest.raises(InvalidInput, match="3 configuration values"):
        robot.joint_values([0.3, 0.2])


def test_velocity_and_effort_limits():
    assert np.all(np.isinf(manip.load("puma560").model.velocityLimit))
    ur5 = manip.load("ur5")
    np.testing.assert_allclose(ur5.model.effortLimit, [150, 150, 150, 28, 28, 28])
    np.testing.assert_allclose(ur5.model.velocityLimit, np.pi)


def test_robot_data_is_scratch_space():
    robot = manip.load("planar2r")
    assert isinstance(robot.data, pin.Data) and robot.data is robot.data


# ---------------------------------------------------------------------- self-collision
def _self_collision_share(robot, n=2000, seed=0):
    """Share of ``n`` uniform configurations inside the limits in self-collision."""
    model, geoms = robot.model, robot.collision_model
    data, gdata = model.createData(), pin.GeometryData(geoms)
    Q = np.random.default_rng(seed).uniform(robot.lower, robot.upper, (n, robot.nq))
    return float(np.mean([pin.computeCollisions(model, data, geoms, gdata, q, True) for q in Q]))


#: Upper bounds on the generated arms' self-collision share (measured 2026-12, 2000 samples, seed
#: 0, in brackets) and what the contacts are: real ones, within the (catalog) joint limits.
SELF_COLLISION_BOUNDS = {
    "abb_irb120": 0.06,  # (2.5 %) wrist folded down onto the base column at extreme axis 2/3
    "kuka_kr6_r900": 0.06,  # (2.4 %) the same
    "puma560": 0.005,  # (0) Unimation's stops cut out every colliding sector
    "stanford": 0.03,  # (0.3 %) tool stick onto the base
    "scara": 0.005,  # (0)
    # (19 %) the assumed ±180° ranges: upper arm hanging into the turret and base, the equal
    # upper arm and forearm folding the wrist back onto the shoulder
    "motoman_l3": 0.25,
}


@pytest.mark.parametrize("name", list(SELF_COLLISION_BOUNDS))
def test_generated_arms_self_collide_only_where_the_real_arm_would(name):
    assert _self_collision_share(manip.load(name)) < SELF_COLLISION_BOUNDS[name]


@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_self_collision_share_is_that_of_the_mesh_model(name):
    # example-robot-data's meshes (with their SRDF's pairs) under the same limits and draws:
    # UR5 14.2 % (elbow folded: wrist onto the upper arm, forearm onto the shoulder), Panda 3.9 %
    # (hand folded back onto the base and the shoulder); generated 13.8 % and 5.7 % (Panda:
    # link 7 onto link 5 at the top of joint 6's range, which the SRDF leaves out).
    generated = _self_collision_share(manip.load(name))
    mesh = _self_collision_share(manip.load(f"erd:{name}"))
    assert abs(generated - mesh) < 0.04, (generated, mesh)


@pytest.mark.parametrize("name", list(catalog.ARMS))
def test_named_configurations_are_collision_free(name):
    robot = manip.load(name)
    model, geoms = robot.model, robot.collision_model
    data, gdata = model.createData(), pin.GeometryData(geoms)
    for key, q in robot.configurations.items():
        q = np.clip(q, robot.lower, robot.upper)  # Stanford's and Panda's zero are outside
        assert not pin.computeCollisions(model, data, geoms, gdata, q, False), key


def test_pairs_overlapping_by_construction_are_dropped_others_kept():
    # Three joints turning about one point: a ball on link 1 and one on link 3 around it always
    # overlap (dropped); two balls off the axis that meet only at q = 0 stay (a real contact),
    # as do pairs that never meet.
    import coal

    from manip.model.self_collision import set_self_collision_pairs

    model = pin.Model()
    parent = 0
    for k in range(3):
        parent = model.addJoint(parent, pin.JointModelRZ(), pin.SE3.Identity(), f"j{k + 1}")
        model.appendBodyToJoint(parent, pin.Inertia.Random(), pin.SE3.Identity())
    geoms = pin.GeometryModel()
    off = pin.SE3(np.eye(3), np.array([0.3, 0.0, 0.0]))
    far = pin.SE3(np.eye(3), np.array([0.0, 0.0, 1.0]))
    for name, joint, radius, placement in (
        ("centre1", 1, 0.1, pin.SE3.Identity()),
        ("centre3", 3, 0.1, pin.SE3.Identity()),
        ("off1", 1, 0.05, off),
        ("off3", 3, 0.05, off),
        ("far1", 1, 0.05, far),
    ):
        geoms.addGeometryObject(pin.GeometryObject(name, joint, placement, coal.Sphere(radius)))
    set_self_collision_pairs(model, geoms)
    names = {
        tuple(sorted((geoms.geometryObjects[p.first].name, geoms.geometryObjects[p.second].name)))
        for p in geoms.collisionPairs
    }
    link1, link3 = ("centre1", "off1", "far1"), ("centre3", "off3")
    pairs = {tuple(sorted((a, b))) for a in link1 for b in link3}  # links 1 and 3 are not adjacent
    assert names == pairs - {("centre1", "centre3")}
    data, gdata = model.createData(), pin.GeometryData(geoms)
    assert pin.computeCollisions(model, data, geoms, gdata, np.zeros(3), False)  # off1–off3


def test_joint_limit_error_carries_the_joint():
    robot = manip.load("puma560")
    q = robot.configuration("zero")
    q[1], q[2] = 1.0, 9.0
    with pytest.raises(manip.JointLimitError, match="joint2=1 not in") as info:
        robot.check_q(q, limits="raise")
    error = info.value
    assert (error.joint, error.value) == ("joint2", 1.0)
    assert error.lower == pytest.approx(robot.lower[1]) and error.upper == pytest.approx(robot.upper[1])
    assert [v[0] for v in robot.limit_violations(q)] == ["joint2", "joint3"]
    with pytest.raises(manip.InvalidInput, match="limits: expected 'warn', 'raise' or 'ignore'"):
        robot.check_q(q, limits="bogus")
    with pytest.raises(manip.InvalidInput, match="complex"):
        robot.check_q(q + 1j)
