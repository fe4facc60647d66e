"""Built-in arms against closed forms and independent sources (REFERENCE chapter 3)."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

import manip
from manip.description import catalog
from manip.kinematics import fk
from manip.spatial import rot_z, transform

RNG = np.random.default_rng(3)


def _random_q(robot, n=100):
    return RNG.uniform(robot.lower, robot.upper, size=(n, robot.nq))


def puma_closed_form(q, a2, a3, d3, d4):
    """Craig's (3.14): the PUMA 560's ^0_6 T written out."""
    t1, t2, t3, t4, t5, t6 = q
    c1, s1 = math.cos(t1), math.sin(t1)
    c2, s2 = math.cos(t2), math.sin(t2)
    c4, s4 = math.cos(t4), math.sin(t4)
    c5, s5 = math.cos(t5), math.sin(t5)
    c6, s6 = math.cos(t6), math.sin(t6)
    c23, s23 = math.cos(t2 + t3), math.sin(t2 + t3)
    r11 = c1 * (c23 * (c4 * c5 * c6 - s4 * s6) - s23 * s5 * c6) + s1 * (s4 * c5 * c6 + c4 * s6)
    r21 = s1 * (c23 * (c4 * c5 * c6 - s4 * s6) - s23 * s5 * c6) - c1 * (s4 * c5 * c6 + c4 * s6)
    r31 = -s23 * (c4 * c5 * c6 - s4 * s6) - c23 * s5 * c6
    r12 = c1 * (c23 * (-c4 * c5 * s6 - s4 * c6) + s23 * s5 * s6) + s1 * (c4 * c6 - s4 * c5 * s6)
    r22 = s1 * (c23 * (-c4 * c5 * s6 - s4 * c6) + s23 * s5 * s6) - c1 * (c4 * c6 - s4 * c5 * s6)
    r32 = -s23 * (-c4 * c5 * s6 - s4 * c6) + c23 * s5 * s6
    r13 = -c1 * (c23 * c4 * s5 + s23 * c5) - s1 * s4 * s5
    r23 = -s1 * (c23 * c4 * s5 + s23 * c5) + c1 * s4 * s5
    r33 = s23 * c4 * s5 - c23 * c5
    px = c1 * (a2 * c2 + a3 * c23 - d4 * s23) - d3 * s1
    py = s1 * (a2 * c2 + a3 * c23 - d4 * s23) + d3 * c1
    pz = -a3 * s23 - a2 * s2 - d4 * c23
    return np.array([[r11, r12, r13, px], [r21, r22, r23, py], [r31, r32, r33, pz], [0, 0, 0, 1]])


def test_puma560_equals_closed_form_3_14():
    robot = manip.load("puma560")
    lengths = (catalog.PUMA560_A2, catalog.PUMA560_A3, catalog.PUMA560_D3, catalog.PUMA560_D4)
    assert lengths == (0.4318, 0.0203, 0.15005, 0.4318)
    for q in _random_q(robot):
        np.testing.assert_allclose(fk(robot, q), puma_closed_form(q, *lengths), atol=1e-12)


def test_puma560_named_configurations():
    robot = manip.load("puma560")
    assert {"zero", "ready", "qn", "qs"} <= set(robot.configurations)
    np.testing.assert_allclose(
        robot.configuration("qn"), np.radians([0, -45, 0, 0, 45, 0]), atol=1e-15
    )
    T = fk(robot, robot.configuration("qn"))
    # wrist centre: a2 c2 + a3 c23 - d4 s23 = (a2 + a3 + d4)/√2 ahead, (a2 + a3 - d4)/√2 up
    s = math.sqrt(0.5)
    np.testing.assert_allclose(
        T[:3, 3], [(0.4318 + 0.0203 + 0.4318) * s, 0.15005, 0.0203 * s], atol=1e-12
    )
    np.testing.assert_allclose(T[:3, 2], [0, 0, -1], atol=1e-12)  # tool pointing down
    # ready = straight up: wrist centre at (-a3, d3, a2 + d4)
    T = fk(robot, robot.configuration("ready"))
    np.testing.assert_allclose(T[:3, 3], [-0.0203, 0.15005, 0.8636], atol=1e-12)
    # qs = stretched horizontally: (a2 + d4, d3, a3)
    T = fk(robot, robot.configuration("qs"))
    np.testing.assert_allclose(T[:3, 3], [0.8636, 0.15005, 0.0203], atol=1e-12)
    # At zero the upper arm points along X0 and the forearm down: p = (a2 + a3, d3, -d4).
    np.testing.assert_allclose(
        fk(robot, np.zeros(6))[:3, 3], [0.4521, 0.15005, -0.4318], atol=1e-12
    )
    for name in robot.configurations:
        if name != "zero":
            assert robot.limit_violation(robot.configuration(name)) == ""


def motoman_closed_form(q, L2, L3):
    """REFERENCE's FK of the Yaskawa Motoman L-3."""
    t1, t2, t3, t4, t5 = q
    c1, s1 = math.cos(t1), math.sin(t1)
    c5, s5 = math.cos(t5), math.sin(t5)
    c2, s2 = math.cos(t2), math.sin(t2)
    c23, s23 = math.cos(t2 + t3), math.sin(t2 + t3)
    c234, s234 = math.cos(t2 + t3 + t4), math.sin(t2 + t3 + t4)
    r11 = c1 * c234 * c5 - s1 * s5
    r21 = s1 * c234 * c5 + c1 * s5
    r31 = -s234 * c5
    r12 = -c1 * c234 * s5 - s1 * c5
    r22 = -s1 * c234 * s5 + c1 * c5
    r32 = s234 * s5
    r13, r23, r33 = c1 * s234, s1 * s234, c234
    px = c1 * (L2 * c2 + L3 * c23)
    py = s1 * (L2 * c2 + L3 * c23)
    pz = -L2 * s2 - L3 * s23
    return np.array([[r11, r12, r13, px], [r21, r22, r23, py], [r31, r32, r33, pz], [0, 0, 0, 1]])


def test_motoman_l3_equals_reference_equations():
    robot = manip.load("motoman_l3")
    for q in _random_q(robot):
        expected = motoman_closed_form(q, catalog.MOTOMAN_L2, catalog.MOTOMAN_L3)
        np.testing.assert_allclose(fk(robot, q), expected, atol=1e-12)


def test_planar2r_tip():
    robot = manip.load("planar2r")
    l1, l2 = catalog.PLANAR2R_L1, catalog.PLANAR2R_L2
    for t1, t2 in _random_q(robot):
        T = fk(robot, [t1, t2])
        expected = [
            l1 * math.cos(t1) + l2 * math.cos(t1 + t2),
            l1 * math.sin(t1) + l2 * math.sin(t1 + t2),
            0,
        ]
        np.testing.assert_allclose(T[:3, 3], expected, atol=1e-12)
        np.testing.assert_allclose(T[:3, :3], rot_z(t1 + t2), atol=1e-12)


def test_planar3r_tip():
    robot = manip.load("planar3r")
    l1, l2, l3 = catalog.PLANAR3R_LENGTHS
    for q in _random_q(robot):
        a1, a12, a123 = q[0], q[0] + q[1], q.sum()
        x = l1 * math.cos(a1) + l2 * math.cos(a12) + l3 * math.cos(a123)
        y = l1 * math.sin(a1) + l2 * math.sin(a12) + l3 * math.sin(a123)
        T = fk(robot, q)
        np.testing.assert_allclose(T[:3, 3], [x, y, 0], atol=1e-12)
        np.testing.assert_allclose(T[:3, :3], rot_z(a123), atol=1e-12)


def test_rpr_tip():
    # (0,0,0,θ1), (90°,0,d2,0), (0,0,L2,θ3): frame 3 is d2 + L2 along Z2 = -Y1.
    robot = manip.load("rpr")
    for t1, d2, t3 in _random_q(robot):
        p = fk(robot, [t1, d2, t3])[:3, 3]
        r = d2 + catalog.RPR_L2
        np.testing.assert_allclose(p, [r * math.sin(t1), -r * math.cos(t1), 0], atol=1e-12)


def test_nonplanar3r_two_frame_assignments_give_the_same_tool_pose():
    a, b = manip.load("nonplanar3r"), manip.load("nonplanar3r_b")
    for q in _random_q(a):
        q_b = q * np.array([1, -1, -1])
        np.testing.assert_allclose(fk(a, q), fk(b, q_b, limits="ignore"), atol=1e-12)
    # The frame origins agree too (the arm is the same; only axes' senses differ).
    q = _random_q(a, 1)[0]
    fa = manip.kinematics.dh_frame_poses(a, q)
    fb = manip.kinematics.dh_frame_poses(b, q * np.array([1, -1, -1]))
    for Ta, Tb in zip(fa, fb):
        np.testing.assert_allclose(Ta[:3, 3], Tb[:3, 3], atol=1e-12)


def test_panda_dh_equals_example_robot_data_flange():
    ours, erd = manip.load("panda"), manip.load("erd:panda")
    data, fid = erd.model.createData(), erd.frame_id("panda_link8")
    for q in _random_q(ours, 50):
        pin.framesForwardKinematics(erd.model, data, q)
        np.testing.assert_allclose(fk(ours, q), data.oMf[fid].homogeneous, atol=1e-12)


def test_ur5_dh_equals_example_robot_data_tool0_up_to_the_base_rotation():
    # The ur_description URDF's base_link is turned 180° about Z from the D-H frame {0}.
    ours, erd = manip.load("ur5"), manip.load("erd:ur5")
    data, fid = erd.model.createData(), erd.frame_id("tool0")
    Rz = transform(rot_z(math.pi))
    for q in _random_q(erd, 50):
        pin.framesForwardKinematics(erd.model, data, q)
        np.testing.assert_allclose(Rz @ fk(ours, q), data.oMf[fid].homogeneous, atol=1e-9)


def test_scara_tip():
    robot = manip.load("scara")
    for t1, t2, d3, t4 in _random_q(robot):
        T = fk(robot, [t1, t2, d3, t4])
        x = 0.325 * math.cos(t1) + 0.275 * math.cos(t1 + t2)
        y = 0.325 * math.sin(t1) + 0.275 * math.sin(t1 + t2)
        np.testing.assert_allclose(T[:3, 3], [x, y, 0.387 - d3], atol=1e-12)
        np.testing.assert_allclose(T[:3, 2], [0, 0, -1], atol=1e-12)  # quill points down


def test_stanford_wrist_centre_is_spherical_coordinates():
    # Wrist centre of the Stanford arm: d2 offset, prismatic reach d3 along the boom.
    robot = manip.load("stanford")
    for q in _random_q(robot, 20):
        frames = manip.kinematics.dh_frame_poses(robot, q)
        wc = frames[4][:3, 3]  # wrist centre (frames 3, 4, 5 share the origin)
        np.testing.assert_allclose(frames[3][:3, 3], wc, atol=1e-12)
        np.testing.assert_allclose(frames[5][:3, 3], wc, atol=1e-12)
        # From the shoulder point (on axis 1 at height d1): d2 and a3 both lie along Z1, d3 along
        # the boom Z2 ⟂ Z1, so |wc − shoulder|² = (d2 − a3)² + d3² (a3 points back along Z1).
        shoulder = np.array([0, 0, 0.412])
        r = np.linalg.norm(wc - shoulder)
        assert r == pytest.approx(math.hypot(0.154 - 0.0203, q[2]), abs=1e-12)


@pytest.mark.parametrize("name", list(catalog.ARMS))
def test_every_arm_documents_its_source_and_has_named_configurations(name):
    entry = catalog.arm(name)
    doc = catalog.ARMS[name].__doc__ or ""
    assert len(doc) > 100 and ("m" in doc) and entry.table.description
    robot = manip.load(name)
    assert {"zero", "ready"} <= set(robot.configurations)
    assert robot.limit_violation(robot.configuration("ready")) == ""
