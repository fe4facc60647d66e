"""Closed-form inverse kinematics (REFERENCE chapter 4; Craig §4.4–4.7).

Pieper's solution for the catalog's spherical-wrist arms (PUMA 560 against Craig's own closed form,
ABB IRB 120 through the standard → modified conversion, KUKA KR 6 R900 sixx with its general
quartic), the Stanford arm's prismatic joint 3, random Pieper-type tables, planar 2R and 3R.
"""

from __future__ import annotations

import collections
import dataclasses
import functools
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import least_squares

import manip
from manip.description import catalog
from manip.description.dh import DHLink, DHTable, tool_from_xyz_rpy
from manip.errors import FrameNotFound, InvalidInput
from manip.ik.analytic import (
    ANALYTIC_KINDS,
    analytic_kind,
    analytic_reason,
    analytic_solutions,
    solve_trig,
    supports_analytic,
)
from manip.kinematics import fk
from manip.spatial import angle_axis_to_matrix, pose_distance, rpy_to_matrix, transform

REPO = Path(__file__).resolve().parents[2]
deg = math.pi / 180.0

EXPECTED_KINDS = {
    "puma560": "pieper",
    "abb_irb120": "pieper",
    "kuka_kr6_r900": "pieper",
    "stanford": "stanford",
    "planar2r": "planar2r",
    "planar3r": "planar3r",
}


@functools.cache
def _robot(name: str) -> manip.Robot:
    return manip.load(name)


def _revolute(robot: manip.Robot) -> list[bool]:
    return [link.is_revolute for link in robot.dh.links]


def _same(q1, q2, revolute, tol=1e-7) -> bool:
    d = np.asarray(q1, float) - np.asarray(q2, float)
    d = np.where(revolute, np.remainder(d + np.pi, 2 * np.pi) - np.pi, d)
    return bool(np.all(np.abs(d) <= tol))


def _contains(solutions, q, revolute, tol=1e-7) -> bool:
    return any(_same(s, q, revolute, tol) for s in solutions)


def _errors(robot, solutions, T, frame=None) -> tuple[float, float]:
    """Largest position [m] and orientation [rad] error of the solutions' FK."""
    errs = [pose_distance(fk(robot, s, frame, limits="ignore"), T) for s in solutions]
    return max((e[0] for e in errs), default=0.0), max((e[1] for e in errs), default=0.0)


def _random_q(robot, rng, n):
    return rng.uniform(robot.lower, robot.upper, size=(n, robot.nq))


# ---------------------------------------------------------------------- structure detection
@pytest.mark.parametrize("name", list(catalog.ARMS))
def test_kind_is_read_from_the_dh_table(name):
    robot = _robot(name)
    kind = analytic_kind(robot)
    assert kind == EXPECTED_KINDS.get(name)
    assert kind is None or kind in ANALYTIC_KINDS
    assert supports_analytic(robot) is (kind is not None)
    assert isinstance(analytic_reason(robot), str) and analytic_reason(robot)


def test_kind_does_not_depend_on_the_name():
    table = catalog.arm("puma560").table
    renamed = manip.load(dataclasses.replace(table, name="mystery_arm"))
    assert analytic_kind(renamed) == "pieper"
    # An offset between axes 4 and 5 (a_4 ≠ 0): the wrist axes no longer meet.
    links = list(table.links)
    links[4] = dataclasses.replace(links[4], a=0.01)
    offset = manip.load(dataclasses.replace(table, links=tuple(links), name="puma560"))
    assert analytic_kind(offset) is None
    assert "meet" in analytic_reason(offset)
    with pytest.raises(InvalidInput, match="no closed-form"):
        analytic_solutions(offset, fk(offset, np.zeros(6)))
    # The same PUMA read back from its URDF has no D-H table: no closed form.
    from_urdf = manip.from_urdf(REPO / "urdf" / "puma560.urdf")
    assert analytic_kind(from_urdf) is None and not supports_analytic(from_urdf)
    assert "D-H table" in analytic_reason(from_urdf)


def test_unsupported_robot_raises():
    robot = _robot("ur5")
    with pytest.raises(InvalidInput, match="ur5"):
        analytic_solutions(robot, fk(robot, robot.configuration("ready")))


# ---------------------------------------------------------------------- PUMA 560
def test_puma560_random_targets_recover_q_with_up_to_eight_solutions():
    robot = _robot("puma560")
    rev = _revolute(robot)
    rng = np.random.default_rng(560)
    counts: collections.Counter[int] = collections.Counter()
    worst = [0.0, 0.0]
    for q in _random_q(robot, rng, 200):
        T = fk(robot, q)
        every = analytic_solutions(robot, T, within_limits=False)
        counts[len(every)] += 1
        assert _contains(every, q, rev)
        dp, dr = _errors(robot, every, T)
        worst = [max(worst[0], dp), max(worst[1], dr)]
        inside = analytic_solutions(robot, T)
        assert _contains(inside, q, rev)
        assert all(robot.limit_violation(s) == "" for s in inside)
        # With limits: exactly those of all solutions that lie inside the limits.
        assert len(inside) == sum(robot.limit_violation(s) == "" for s in every)
    assert worst[0] <= 1e-10 and worst[1] <= 1e-10
    assert max(counts) == 8 and counts[8] >= 195, counts  # generic poses: eight solutions


def _craig_puma560(T):
    """Craig's PUMA 560 closed form (§4.7), all eight branches."""
    a2, a3 = catalog.PUMA560_A2, catalog.PUMA560_A3
    d3, d4 = catalog.PUMA560_D3, catalog.PUMA560_D4
    (r11, _, r13, px), (r21, _, r23, py), (r31, _, r33, pz) = T[:3]
    out = []
    for sign1 in (1, -1):
        t1 = math.atan2(py, px) - math.atan2(d3, sign1 * math.sqrt(px * px + py * py - d3 * d3))
        K = (px * px + py * py + pz * pz - a2 * a2 - a3 * a3 - d3 * d3 - d4 * d4) / (2 * a2)
        for sign3 in (1, -1):
            t3 = math.atan2(a3, d4) - math.atan2(K, sign3 * math.sqrt(a3 * a3 + d4 * d4 - K * K))
            c1, s1, c3, s3 = math.cos(t1), math.sin(t1), math.cos(t3), math.sin(t3)
            X = c1 * px + s1 * py
            t23 = math.atan2(
                (-a3 - a2 * c3) * pz - X * (d4 - a2 * s3), (a2 * s3 - d4) * pz + (a3 + a2 * c3) * X
            )
            c23, s23 = math.cos(t23), math.sin(t23)
            t4 = math.atan2(-r13 * s1 + r23 * c1, -r13 * c1 * c23 - r23 * s1 * c23 + r33 * s23)
            c4, s4 = math.cos(t4), math.sin(t4)
            s5 = -(
                r13 * (c1 * c23 * c4 + s1 * s4) + r23 * (s1 * c23 * c4 - c1 * s4) - r33 * s23 * c4
            )
            c5 = -r13 * c1 * s23 - r23 * s1 * s23 - r33 * c23
            t5 = math.atan2(s5, c5)
            s6 = -r11 * (c1 * c23 * s4 - s1 * c4) - r21 * (s1 * c23 * s4 + c1 * c4) + r31 * s23 * s4
            c6 = (
                r11 * ((c1 * c23 * c4 + s1 * s4) * c5 - c1 * s23 * s5)
                + r21 * ((s1 * c23 * c4 - c1 * s4) * c5 - s1 * s23 * s5)
                - r31 * (s23 * c4 * c5 + c23 * s5)
            )
            t6 = math.atan2(s6, c6)
            out.append(np.array([t1, t23 - t3, t3, t4, t5, t6]))
            flip = [t1, t23 - t3, t3, t4 + math.pi, -t5, t6 + math.pi]  # the wrist flip
            out.append(np.array(flip))
    return out


def test_puma560_agrees_with_craigs_closed_form():
    robot = _robot("puma560")
    rev = _revolute(robot)
    rng = np.random.default_rng(4)
    configurations = [robot.configuration("qn"), *_random_q(robot, rng, 20)]
    for q in configurations:
        T = fk(robot, q)
        ours = analytic_solutions(robot, T, within_limits=False)
        craig = _craig_puma560(T)
        assert len(ours) == len(craig) == 8
        assert all(_contains(ours, c, rev) for c in craig)


def test_puma560_nominal_pose_qn():
    """Craig's worked target: the PUMA at qn (wrist centre (0.6250, 0.1501, 0.0144) m)."""
    robot = _robot("puma560")
    rev = _revolute(robot)
    qn = robot.configuration("qn")
    T = fk(robot, qn)
    np.testing.assert_allclose(T[:3, 3], [0.6250, 0.1501, 0.0144], atol=5e-5)
    every = analytic_solutions(robot, T, within_limits=False)
    assert len(every) == 8 and _contains(every, qn, rev)
    inside = analytic_solutions(robot, T)
    assert _contains(inside, qn, rev)
    assert len(inside) == sum(robot.limit_violation(s) == "" for s in every)
    assert all(_contains(every, s, rev) for s in inside)
    assert max(_errors(robot, every, T)) <= 1e-12
    # The eight are four arm solutions (θ1, θ2, θ3) with two wrist flips each.
    arms = {tuple(np.round(s[:3], 9)) for s in every}
    assert len(arms) == 4


def test_out_of_reach_gives_no_solution():
    for name in ("puma560", "abb_irb120", "kuka_kr6_r900", "planar3r"):
        robot = _robot(name)
        T = fk(robot, robot.configuration("ready"))
        T[:3, 3] += [3.0, 0.0, 0.0]
        assert analytic_solutions(robot, T, within_limits=False) == []
    # Without its stroke limit the Stanford arm's boom reaches this far (either way along it).
    robot = _robot("stanford")
    T = fk(robot, robot.configuration("ready"))
    T[:3, 3] += [3.0, 0.0, 0.0]
    assert analytic_solutions(robot, T) == []
    unlimited = analytic_solutions(robot, T, within_limits=False)
    assert unlimited and all(abs(s[2]) > robot.upper[2] for s in unlimited)


def test_puma560_wrist_singular_targets():
    """θ5 = 0: axes 4 and 6 collinear; the documented choice q4 = 0, θ6 takes up θ4 + θ6."""
    robot = _robot("puma560")
    rev = _revolute(robot)
    for name in ("ready", "qs", "zero"):
        q = robot.configuration(name)
        T = fk(robot, q)
        every = analytic_solutions(robot, T, within_limits=False)
        assert _contains(every, q, rev), name  # q4 = 0 already
        assert max(_errors(robot, every, T)) <= 1e-10
        singular = [s for s in every if abs(math.sin(s[4])) < 1e-9]
        assert singular and all(s[3] == 0.0 for s in singular)
    q = np.array([0.3, -0.5, -1.0, 0.7, 0.0, 0.4])
    T = fk(robot, q)
    every = analytic_solutions(robot, T, within_limits=False)
    assert max(_errors(robot, every, T)) <= 1e-10
    # R_Z(θ4) R_X(90°) R_X(−90°) R_Z(θ6) = R_Z(θ4 + θ6): the same pose with q4 = 0, q6 = 1.1.
    assert _contains(every, [0.3, -0.5, -1.0, 0.0, 0.0, 1.1], rev)
    assert len(every) == 7  # one singular arm branch (one wrist solution) + 3 × 2


def test_puma560_elbow_boundary_merges_elbow_branches():
    robot = _robot("puma560")
    elbow = -90 * deg + math.atan2(catalog.PUMA560_A3, catalog.PUMA560_D4)  # arm stretched
    q = np.array([10 * deg, -30 * deg, elbow, 20 * deg, 40 * deg, 30 * deg])
    T = fk(robot, q)
    every = analytic_solutions(robot, T, within_limits=False)
    assert _contains(every, q, _revolute(robot))
    assert len(every) == 4  # 2 shoulders × 1 elbow × 2 wrists
    assert max(_errors(robot, every, T)) <= 1e-10


def test_angles_are_wrapped_into_the_limits():
    """θ6 ±266°: of q6 and q6 − 360° both inside, the one closest to 0 is reported."""
    robot = _robot("puma560")
    q = np.array([0.2, -0.6, -0.4, 0.3, 0.8, 200 * deg])
    T = fk(robot, q)
    inside = analytic_solutions(robot, T)
    assert any(np.allclose(s, [*q[:5], -160 * deg], atol=1e-9) for s in inside)
    lower, upper = robot.lower, robot.upper
    for s in analytic_solutions(robot, T, within_limits=False):
        # Each angle lies in its limits, or (when no 2π shift fits) in [−π, π].
        inside = (s >= lower - 1e-9) & (s <= upper + 1e-9)
        assert np.all(inside | (np.abs(s) <= math.pi + 1e-12))
    # θ1 = 170° is outside ±160°: with limits that branch is gone, without it is reported.
    q = np.array([170 * deg, -0.6, -0.4, 0.3, 0.8, 0.5])
    T = fk(robot, q, limits="ignore")
    assert _contains(analytic_solutions(robot, T, within_limits=False), q, _revolute(robot))
    assert not _contains(analytic_solutions(robot, T), q, _revolute(robot))


def test_target_frames_fixed_to_the_last_link():
    robot = _robot("puma560")
    q = robot.configuration("qn")
    reference = analytic_solutions(robot, fk(robot, q))
    for frame in ("dh_frame6", "link6", "tool"):
        assert supports_analytic(robot, frame)
        got = analytic_solutions(robot, fk(robot, q, frame), frame=frame)
        assert len(got) == len(reference)
        assert all(_contains(got, s, _revolute(robot)) for s in reference)
    assert not supports_analytic(robot, "link3")
    assert analytic_kind(robot, "link3") is None and analytic_kind(robot, "link6") == "pieper"
    assert "last link" in analytic_reason(robot, "link3")
    with pytest.raises(InvalidInput, match="last link"):
        analytic_solutions(robot, fk(robot, q, "link3"), frame="link3")
    with pytest.raises(FrameNotFound):
        supports_analytic(robot, "no_such_frame")
    # A tool frame moved onto an earlier link (load's tool_frame override) has no closed form.
    moved = manip.load("puma560", tool_frame="link3")
    assert analytic_kind(moved) is None and "last link" in analytic_reason(moved)


# ---------------------------------------------------------------------- the new catalog arms
def _urdf_chain(joints, q, tool_pitch=math.pi / 2):
    """ROS-Industrial's xacro chain: joint origins (xyz, no rotation) and axes, tool0 = R_Y(90°)."""
    T = np.eye(4)
    for (xyz, axis), qi in zip(joints, q):
        T = T @ transform(np.eye(3), xyz) @ transform(angle_axis_to_matrix(axis, qi))
    return T @ tool_from_xyz_rpy([0, 0, 0], [0, tool_pitch, 0])


ROS_INDUSTRIAL = {
    # abb_irb120_support/urdf/irb120_3_58_macro.xacro
    "abb_irb120": [
        ((0, 0, 0), (0, 0, 1)),
        ((0, 0, 0.29), (0, 1, 0)),
        ((0, 0, 0.27), (0, 1, 0)),
        ((0, 0, 0.07), (1, 0, 0)),
        ((0.302, 0, 0), (0, 1, 0)),
        ((0.072, 0, 0), (1, 0, 0)),
    ],
    # kuka_kr6_support/urdf/kr6r900sixx_macro.xacro
    "kuka_kr6_r900": [
        ((0, 0, 0.4), (0, 0, -1)),
        ((0.025, 0, 0), (0, 1, 0)),
        ((0.455, 0, 0), (0, 1, 0)),
        ((0, 0, 0.035), (-1, 0, 0)),
        ((0.42, 0, 0), (0, 1, 0)),
        ((0.08, 0, 0), (-1, 0, 0)),
    ],
}
ROS_LIMITS_DEG = {
    "abb_irb120": [(-165, 165), (-110, 110), (-110, 70), (-160, 160), (-120, 120), (-400, 400)],
    "kuka_kr6_r900": [(-170, 170), (-190, 45), (-120, 156), (-185, 185), (-120, 120), (-350, 350)],
}


@pytest.mark.parametrize("name", list(ROS_INDUSTRIAL))
def test_new_arm_matches_the_ros_industrial_description(name):
    robot = _robot(name)
    rng = np.random.default_rng(7)
    for q in _random_q(robot, rng, 50):
        np.testing.assert_allclose(fk(robot, q), _urdf_chain(ROS_INDUSTRIAL[name], q), atol=1e-12)
    np.testing.assert_allclose(np.degrees(robot.lower), [lo for lo, _ in ROS_LIMITS_DEG[name]])
    np.testing.assert_allclose(np.degrees(robot.upper), [hi for _, hi in ROS_LIMITS_DEG[name]])


@pytest.mark.parametrize("name", ["abb_irb120", "kuka_kr6_r900"])
def test_new_arm_random_targets(name):
    robot = _robot(name)
    rev = _revolute(robot)
    rng = np.random.default_rng(120)
    counts: collections.Counter[int] = collections.Counter()
    for q in _random_q(robot, rng, 100):
        T = fk(robot, q)
        every = analytic_solutions(robot, T, within_limits=False)
        counts[len(every)] += 1
        assert _contains(every, q, rev)
        assert max(_errors(robot, every, T)) <= 1e-10
        inside = analytic_solutions(robot, T)
        assert _contains(inside, q, rev)
        assert all(robot.limit_violation(s) == "" for s in inside)
    assert max(counts) == 8 and counts[8] >= 80, counts
    if name == "abb_irb120":
        assert counts[8] == 100
    else:
        # The 25 mm shoulder offset: the quartic (Craig §4.6) has only two real roots for some
        # poses (the "reach back over the shoulder" branches are out of reach).
        assert set(counts) <= {4, 8}


def test_new_arms_structures():
    irb = catalog.arm("abb_irb120").table
    assert irb.convention == "standard"  # solved through to_convention("modified")
    kuka = catalog.arm("kuka_kr6_r900").table.to_convention("modified")
    assert kuka.links[1].a == 0.025 and abs(math.sin(kuka.links[1].alpha)) == 1.0  # general case
    for name in ("abb_irb120", "kuka_kr6_r900"):
        robot = _robot(name)
        for key in ("zero", "ready"):
            q = robot.configuration(key)
            T = fk(robot, q)
            every = analytic_solutions(robot, T, within_limits=False)
            assert _contains(every, q, _revolute(robot)), (name, key)
            assert max(_errors(robot, every, T)) <= 1e-10


# ---------------------------------------------------------------------- Stanford arm
def test_stanford_arm_prismatic_joint_through_the_standard_table():
    robot = _robot("stanford")
    assert robot.dh.convention == "standard"
    rev = _revolute(robot)
    rng = np.random.default_rng(69)
    counts: collections.Counter[int] = collections.Counter()
    for q in _random_q(robot, rng, 100):
        T = fk(robot, q)
        every = analytic_solutions(robot, T, within_limits=False)
        assert _contains(every, q, rev)
        assert max(_errors(robot, every, T)) <= 1e-10
        inside = analytic_solutions(robot, T)
        counts[len(inside)] += 1
        assert _contains(inside, q, rev)
        assert all(s[2] >= robot.lower[2] for s in inside)
        # Without limits the boom also "reaches" through the shoulder (d3 < 0).
        assert any(s[2] < 0 for s in every)
    assert max(counts) <= 4


# ---------------------------------------------------------------------- random Pieper tables
def _random_pieper_table(rng, case: str, prismatic: bool, convention: str) -> DHTable:
    links = []
    for i in range(6):
        kw = {
            "alpha": rng.uniform(-math.pi, math.pi),
            "a": rng.uniform(-0.4, 0.4),
            "d": rng.uniform(-0.4, 0.4),
            "theta": rng.uniform(-math.pi, math.pi),
        }
        if i in (4, 5):
            kw["a"] = 0.0  # a_4 = a_5 = 0
        if i == 4:
            kw["d"] = 0.0  # d_5 = 0
        if i == 1 and case == "a1=0":
            kw["a"] = 0.0
        if i == 1 and case == "sa1=0":
            kw["alpha"] = float(rng.choice([0.0, math.pi]))
        if i == 2 and prismatic:
            links.append(DHLink("prismatic", lower=-0.5, upper=0.8, **kw))
        else:
            links.append(DHLink("revolute", lower=-math.pi, upper=math.pi, **kw))

    def pose():
        return transform(rpy_to_matrix(*rng.uniform(-3, 3, 3)), rng.uniform(-0.3, 0.3, 3))

    table = DHTable(links=tuple(links), name="random_pieper", base=pose(), tool=pose())
    return table.to_convention(convention)


CASES = [
    (case, prismatic, convention)
    for case in ("general", "a1=0", "sa1=0")
    for prismatic in (False, True)
    for convention in ("modified", "standard")
]


@pytest.mark.parametrize(("case", "prismatic", "convention"), CASES)
def test_random_pieper_tables(case, prismatic, convention):
    """Any twists (non-orthogonal wrists), offsets, base and tool; the three cases of Craig §4.6."""
    rng = np.random.default_rng(CASES.index((case, prismatic, convention)))
    table = _random_pieper_table(rng, case, prismatic, convention)
    robot = manip.load(table)
    assert analytic_kind(robot) == ("stanford" if prismatic else "pieper")
    rev = _revolute(robot)
    for q in _random_q(robot, rng, 15):
        T = fk(robot, q)
        every = analytic_solutions(robot, T, within_limits=False)
        assert _contains(every, q, rev)
        assert 1 <= len(every) <= 8
        assert max(_errors(robot, every, T)) <= 1e-10


def test_general_case_finds_every_solution_a_numeric_search_finds():
    """Multi-start least squares on the D-H product finds nothing the closed form misses."""
    rng = np.random.default_rng(11)
    table = _random_pieper_table(rng, "general", False, "modified")
    wide = tuple(dataclasses.replace(link, lower=-10.0, upper=10.0) for link in table.links)
    table = dataclasses.replace(table, links=wide)
    robot = manip.load(table)
    rev = _revolute(robot)
    for q in rng.uniform(-3, 3, size=(2, 6)):
        T = table.fk(q)
        ours = analytic_solutions(robot, T, within_limits=False)

        def residual(x, T=T):
            E = table.fk(x)
            return np.concatenate([E[:3, 3] - T[:3, 3], 0.3 * (E[:3, :3] - T[:3, :3]).ravel()])

        for x0 in rng.uniform(-math.pi, math.pi, size=(40, 6)):
            found = least_squares(residual, x0, xtol=1e-15, ftol=1e-15, gtol=1e-15).x
            if np.max(np.abs(residual(found))) < 1e-10:
                assert _contains(ours, found, rev, tol=1e-6)


# ---------------------------------------------------------------------- planar arms
def test_planar2r_elbow_up_and_down_boundary_and_outside():
    robot = _robot("planar2r")
    l1, l2 = catalog.PLANAR2R_L1, catalog.PLANAR2R_L2
    rev = _revolute(robot)
    rng = np.random.default_rng(2)
    for q in _random_q(robot, rng, 50):
        T = fk(robot, q)
        got = analytic_solutions(robot, T)
        assert len(got) == 2 and _contains(got, q, rev)
        # elbow up and down: θ2 of opposite signs, the same tool point
        assert abs(got[0][1] + got[1][1]) < 1e-9
        assert _errors(robot, got, T)[0] <= 1e-12
    # Only the position is solved: a rotated target at the same point has the same two solutions.
    T = fk(robot, [0.3, 1.0])
    T_rot = T.copy()
    T_rot[:3, :3] = rpy_to_matrix(0.4, -0.2, 1.3)
    assert len(analytic_solutions(robot, T_rot)) == 2
    # Boundaries: stretched (r = l1 + l2) and folded (r = l1 − l2) each have one solution.
    for q in ([0.7, 0.0], [0.7, math.pi]):
        got = analytic_solutions(robot, fk(robot, q))
        assert len(got) == 1 and _contains(got, q, rev)
    assert np.linalg.norm(fk(robot, [0.0, 0.0])[:3, 3]) == pytest.approx(l1 + l2)
    for radius in (l1 + l2 + 1e-6, 0.5 * (l1 - l2), 2.0):
        T = np.eye(4)
        T[:3, 3] = [radius, 0.0, 0.0]
        assert analytic_solutions(robot, T) == []


def test_planar3r_position_and_orientation():
    robot = _robot("planar3r")
    rev = _revolute(robot)
    rng = np.random.default_rng(3)
    for q in _random_q(robot, rng, 100):
        T = fk(robot, q)
        got = analytic_solutions(robot, T)
        assert len(got) == 2 and _contains(got, q, rev)
        assert max(_errors(robot, got, T)) <= 1e-10
        # φ = θ1 + θ2 + θ3 is the same for both.
        phis = [math.remainder(float(np.sum(s)), 2 * math.pi) for s in got]
        assert abs(math.remainder(phis[0] - phis[1], 2 * math.pi)) < 1e-9
    T = fk(robot, robot.configuration("ready"))
    T_tilted = T.copy()
    T_tilted[:3, :3] = T[:3, :3] @ rpy_to_matrix(0.1, 0.0, 0.0)  # out of the plane
    assert analytic_solutions(robot, T_tilted) == []
    T_far = T.copy()
    T_far[:3, 3] = [1.0, 0.0, 0.0]
    assert analytic_solutions(robot, T_far) == []


def test_planar_tables_with_offsets_flips_and_tool_offsets():
    """Joint offsets, a flipped axis (α = 180°) and an in-plane tool offset, standard form too."""
    links = (
        DHLink("revolute", theta=0.3, d=0.1),
        DHLink("revolute", alpha=math.pi, a=0.5, theta=-0.2),
        DHLink("revolute", a=0.35, theta=1.0, d=0.05),
    )
    tool = tool_from_xyz_rpy([0.1, 0.05, 0.02], [0, 0, 0.4])
    base = tool_from_xyz_rpy([0.2, -0.1, 0.3], [0.1, 0.2, 0.3])
    rng = np.random.default_rng(5)
    for table in (
        DHTable(links=links, name="p3", base=base, tool=tool),
        DHTable(links=links[:2], name="p2", base=base, tool=tool),
    ):
        for convention in ("modified", "standard"):
            robot = manip.load(table.to_convention(convention))
            assert analytic_kind(robot) == f"planar{table.dof}r"
            for q in _random_q(robot, rng, 20):
                T = fk(robot, q)
                got = analytic_solutions(robot, T)
                assert len(got) == 2 and _contains(got, q, _revolute(robot))
                assert _errors(robot, got, T)[0] <= 1e-10


# ---------------------------------------------------------------------- input checks, helpers
BAD_TARGETS = {
    "3x3": np.eye(3),
    "nan": np.where(np.eye(4) == 1, np.nan, 0.0),
    "inf translation": np.array([[1, 0, 0, np.inf], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]),
    "scaled rotation": np.diag([2.0, 2.0, 2.0, 1.0]),
    "reflection": np.diag([1.0, 1.0, -1.0, 1.0]),
    "last row": np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1.0]]),
    "text": "identity",
}


@pytest.mark.parametrize("key", list(BAD_TARGETS))
def test_malformed_targets_raise(key):
    with pytest.raises(InvalidInput):
        analytic_solutions(_robot("puma560"), BAD_TARGETS[key])


def test_solve_trig():
    for theta in np.linspace(-3, 3, 13):
        a, b = 0.7, -1.3
        c = a * math.cos(theta) + b * math.sin(theta)
        roots = solve_trig(a, b, c)
        assert len(roots) == 2 and any(
            abs(math.remainder(r - theta, 2 * math.pi)) < 1e-12 for r in roots
        )
        for r in roots:
            assert a * math.cos(r) + b * math.sin(r) == pytest.approx(c, abs=1e-12)
    assert len(solve_trig(3.0, 4.0, 5.0)) == 1  # tangent: one double root
    assert solve_trig(3.0, 4.0, 5.1) == []
    assert solve_trig(0.0, 0.0, 0.0) == []
