"""Cartesian paths and trajectories: geometry, timing, path IK and Craig's geometric problems.

Every problem test uses an arm where the answer is known in closed form (Craig §7.5):
the 2R annulus hole, the joint-1 rate ``v/d`` of an ``l1 = l2`` arm passing at distance ``d``
from its base, and a 2R arm whose joint-1 limit leaves the goal to the other elbow.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pinocchio as pin
import pytest
from refusals import refused

import manip
from manip import ik
from manip.description.dh import DHLink, DHTable, tool_from_xyz_rpy
from manip.errors import InvalidInput, ResourceLimitExceeded
from manip.kinematics import fk, fk_batch
from manip.model.load import from_dh
from manip.safety import resource_limits
from manip.spatial import rpy_to_matrix, transform
from manip.trajectory.cartesian import (
    CartesianPathError,
    cartesian_trajectory,
    line_trajectory,
    path_timing,
)
from manip.trajectory.limits import Limits
from manip.trajectory.orientation import rotation_angles
from manip.trajectory.paths import ArcPath, LinePath, ViaPosePath

deg = math.pi / 180


def P(x: float, y: float, z: float = 0.0) -> np.ndarray:
    return transform(np.eye(3), [x, y, z])


@pytest.fixture(scope="module")
def craig2r():
    """Craig's equal-link 2R arm (l1 = l2 = 0.5 m), joint speed limits 2 rad/s."""
    table = DHTable(
        links=(DHLink("revolute", velocity=2.0), DHLink("revolute", a=0.5, velocity=2.0)),
        tool=tool_from_xyz_rpy([0.5, 0, 0]),
        name="craig2r",
    )
    return from_dh(table, configurations={"ready": (0.0, 90 * deg)})


@pytest.fixture(scope="module")
def limited2r():
    """2R arm l1 = 0.4, l2 = 0.3 m with θ1 ∈ [−30°, 180°], θ2 ∈ [−170°, 170°]."""
    table = DHTable(
        links=(
            DHLink("revolute", lower=-30 * deg, upper=180 * deg),
            DHLink("revolute", a=0.4, lower=-170 * deg, upper=170 * deg),
        ),
        tool=tool_from_xyz_rpy([0.3, 0, 0]),
        name="limited2r",
    )
    return from_dh(table, configurations={"ready": (0.0, 90 * deg)})


def _puma_line(robot):
    q0 = robot.configuration("qn")
    T0 = fk(robot, q0)
    T1 = transform(T0[:3, :3] @ rpy_to_matrix(0.3, -0.2, 0.5), T0[:3, 3] + [-0.1, 0.2, 0.15])
    return q0, T0, T1


# ---------------------------------------------------------------------- timing
def test_trapezoidal_and_quintic_timing():
    line = LinePath(P(0, 0), P(1.0, 0))
    law = path_timing(line, speed=0.5, acceleration=2.0)
    assert law.duration == pytest.approx(1.0 / 0.5 + 0.5 / 2.0)
    t = law.times(n=2001)
    s = law.sample(t)
    assert s.q[0, 0] == 0 and s.q[-1, 0] == pytest.approx(1.0, abs=1e-14)
    assert s.qd.max() == pytest.approx(0.5, abs=1e-12)
    assert np.abs(s.qdd).max() == pytest.approx(2.0, abs=1e-12)
    short = path_timing(LinePath(P(0, 0), P(0.01, 0)), speed=0.5, acceleration=2.0)
    assert short.duration == pytest.approx(2 * math.sqrt(0.01 / 2.0))  # triangular
    quintic = path_timing(line, speed=0.5, acceleration=2.0, profile="quintic")
    sq = quintic.sample(n=4001)
    assert sq.qd.max() <= 0.5 + 1e-9 and np.abs(sq.qdd).max() <= 2.0 + 1e-9
    assert np.abs(sq.qdd[[0, -1]]).max() < 1e-12
    fixed = path_timing(line, duration=3.0)
    assert fixed.duration == pytest.approx(3.0) and fixed.end[0] == pytest.approx(1.0)
    with pytest.raises(InvalidInput, match="not both"):
        path_timing(line, duration=3.0, speed=1.0)
    # the angular caps slow a line that turns a lot
    turning = LinePath(P(0, 0), transform(rpy_to_matrix(0, 0, 2.0), [0.1, 0, 0]))
    capped = path_timing(turning, speed=1.0, acceleration=100.0, angular_speed=1.0)
    assert capped.sample(n=2001).qd.max() == pytest.approx(0.1 / 2.0, rel=1e-9)


# ---------------------------------------------------------------------- PUMA: a clean line
def test_puma_line_deviation_below_1e9(puma):
    q0, T0, T1 = _puma_line(puma)
    res = line_trajectory(puma, q0, T1)
    assert res.success and res.complete and res.problems == []
    line = res.path
    # at every knot: FK (Pinocchio) on the line and on the commanded pose to < 1e-9 m
    assert res.ok.all()
    for q, T in zip(res.q, res.poses):
        Tq = fk(puma, q, limits="raise")
        assert line.distance(Tq[:3, 3]) < 1e-9
        assert np.linalg.norm(Tq[:3, 3] - T[:3, 3]) < 1e-9
        assert rotation_angles(T[:3, :3], Tq[:3, :3])[0] < 1e-9
    assert res.deviation.knots < 1e-9 and res.deviation.knots_position < 1e-9
    # between knots: measured here independently, densely in time
    traj = res.trajectory
    t = traj.times(n=3001)
    Tq = fk_batch(puma, traj.position(t))
    dist = line.distance(Tq[:, :3, 3])
    assert dist.max() < 1e-9
    assert res.deviation.between < 1e-9
    target = line.pose(res.timing.position(t)[:, 0])
    assert np.linalg.norm(Tq[:, :3, 3] - target[:, :3, 3], axis=1).max() < 1e-9
    assert rotation_angles(target[:, :3, :3], Tq[:, :3, :3]).max() < 1e-9
    # rest to rest, from q0 to the goal
    np.testing.assert_allclose(traj.velocity([0.0, traj.duration]), 0.0, atol=1e-12)
    np.testing.assert_allclose(traj.start, q0, atol=1e-9)
    np.testing.assert_allclose(fk(puma, traj.end), T1, atol=1e-9)
    # joint velocities give the Cartesian twist x'(s) ṡ
    tm = np.array([0.3, 0.7]) * traj.duration
    qd = traj.velocity(tm)
    for k, tk in enumerate(tm):
        sk = res.timing.position(tk)[0, 0]
        sd = res.timing.velocity(tk)[0, 0]
        J = pin.computeFrameJacobian(
            puma.model, puma.data, traj.position(tk)[0], puma.frame_id(), pin.LOCAL_WORLD_ALIGNED
        )
        np.testing.assert_allclose(J @ qd[k], line.velocity(sk) * sd, atol=1e-8)
    assert res.limit_check is not None
    json.dumps(res.to_dict())
    assert "OK" in res.summary()


def test_puma_line_from_a_pose_uses_ik_from_ready(puma):
    q0, T0, T1 = _puma_line(puma)
    res = line_trajectory(puma, T0, T1, profile="quintic", step=0.01)
    assert res.success
    start = ik.solve(puma, T0, tol_position=1e-12, tol_orientation=1e-12)
    np.testing.assert_allclose(res.q[0], start.q, atol=1e-6)
    assert np.diff(res.s).max() <= 0.01 + 1e-12


def test_puma_arc_via_and_rotation_paths(puma):
    q0 = puma.configuration("qn")
    T0 = fk(puma, q0)
    R0 = T0[:3, :3]
    arc = ArcPath.through(
        T0,
        T0[:3, 3] + [-0.05, 0.1, 0.05],
        transform(R0 @ rpy_to_matrix(0.2, 0, 0.3), T0[:3, 3] + [-0.15, 0.15, 0]),
    )
    vias = [
        T0,
        transform(R0 @ rpy_to_matrix(0.2, 0, 0), T0[:3, 3] + [0, 0.15, 0]),
        transform(R0 @ rpy_to_matrix(0.2, 0.2, 0), T0[:3, 3] + [-0.1, 0.15, 0.1]),
        transform(R0, T0[:3, 3] + [-0.15, 0.0, 0.1]),
    ]
    spin = LinePath(T0, transform(R0 @ rpy_to_matrix(0, 0, 0.6), T0[:3, 3]))
    for path in (arc, ViaPosePath(vias, 0.04), spin):
        res = cartesian_trajectory(puma, path, q0=q0, duration=2.0)
        assert res.success, res.summary()
        assert res.trajectory.duration == pytest.approx(2.0)
        assert res.deviation.knots_position < 1e-9 and res.deviation.knots_orientation < 1e-9
        assert res.deviation.between_position < 1e-9
        assert res.deviation.between_orientation < 1e-9
    assert res.path.unit == "rad"


# ---------------------------------------------------------------------- Craig §7.5, problem 1
def test_unreachable_middle_of_a_line_through_the_annulus_hole(planar2r):
    l1, l2 = planar2r.dh.links[1].a, 0.3
    assert (l1, l2) == (0.4, 0.3)  # inner radius l1 − l2 = 0.1
    start, goal = P(0.05, -0.3), P(0.05, 0.3)  # both in the annulus; the line passes 0.05 m off
    res = line_trajectory(planar2r, start, goal)
    assert res.position_only
    assert not res.success and not res.complete and res.trajectory is None
    (problem,) = [p for p in res.problems if p.kind == "unreachable"]
    half = math.sqrt(0.1**2 - 0.05**2)  # the chord through the hole
    step = 0.005
    assert abs(problem.s - (0.3 - half)) <= step and abs(problem.s_end - (0.3 + half)) <= step
    assert problem.value == pytest.approx(0.05, abs=1e-6)  # the hole's rim is 0.05 m from x = 0
    assert "out of reach" in problem.message and "leaves the workspace" in problem.message
    # no garbage: the partial motion stops at the last reachable knot, on the line
    assert res.partial is not None
    end = fk(planar2r, res.partial.end)[:3, 3]
    assert res.path.distance(end) < 1e-9
    assert res.partial.end[0] == pytest.approx(res.q[problem.index - 1][0])
    data = json.loads(json.dumps(res.to_dict()))
    assert data["success"] is False and data["problems"][0]["kind"] == "unreachable"
    assert "unreachable" in res.summary()
    with pytest.raises(CartesianPathError, match="unreachable") as err:
        line_trajectory(planar2r, start, goal, strict=True)
    assert err.value.problem.kind == "unreachable"


def test_unreachable_start_is_reported(planar2r):
    res = line_trajectory(planar2r, P(0.8, 0.0), P(0.5, 0.0))
    (problem,) = res.problems
    assert problem.kind == "unreachable" and "start pose" in problem.message
    assert res.trajectory is None and res.partial is None


# ---------------------------------------------------------------------- Craig §7.5, problem 2
def test_joint_rate_near_the_shoulder_singularity(craig2r):
    d, v = 0.01, 0.25
    res = line_trajectory(craig2r, P(-0.5, d), P(0.5, d), speed=v, acceleration=1.0)
    assert res.complete and not res.success
    rate = [p for p in res.problems if p.kind == "joint-rate"]
    assert len(rate) == 1 and rate[0].joint == 0
    # at the closest approach θ2' = 0 and θ1' = 1/d [rad/m]: joint 1 needs v/d = 25 rad/s
    assert rate[0].value == pytest.approx(v / d / 2.0, rel=1e-3)
    assert rate[0].s <= 0.5 <= rate[0].s_end
    peak = np.abs(res.trajectory.velocity(res.trajectory.times(n=20001))[:, 0]).max()
    assert peak == pytest.approx(v / d, rel=1e-3)
    # the manipulability det J = l1 l2 sin θ2 dips to l·d at s = 0.5
    m, s = res.min_manipulability
    assert m == pytest.approx(0.5 * d, rel=1e-3) and s == pytest.approx(0.5, abs=0.003)
    assert "25 rad/s" in rate[0].message and "×12.5" in rate[0].message
    assert res.limit_check.scale_to_fit() == pytest.approx(12.5, rel=1e-3)
    assert not any(p.kind == "singularity" for p in res.problems)
    # a looser singularity threshold flags the same dip, at the closest approach
    flagged = line_trajectory(craig2r, P(-0.5, d), P(0.5, d), speed=v, singular_tol=0.02)
    (sing,) = [p for p in flagged.problems if p.kind == "singularity"]
    assert sing.s <= 0.5 <= sing.s_end and sing.value < 0.02
    # slowed down by that factor the path is followed
    slow = line_trajectory(craig2r, P(-0.5, d), P(0.5, d), speed=v / 12.6, acceleration=0.05)
    assert slow.success, slow.summary()
    # closer to the singular point: reported as a singularity as well
    near = line_trajectory(craig2r, P(-0.5, 1e-4), P(0.5, 1e-4))
    kinds = {p.kind for p in near.problems}
    assert {"joint-rate", "singularity"} <= kinds
    assert max(p.value for p in near.problems if p.kind == "joint-rate") == pytest.approx(
        0.25 / 1e-4 / 2.0, rel=1e-2
    )


# ---------------------------------------------------------------------- Craig §7.5, problem 3
def _theta1_elbow_plus(x: float, y: float) -> float:
    l1, l2 = 0.4, 0.3
    c2 = (x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    t2 = math.acos(c2)
    return math.atan2(y, x) - math.atan2(l2 * math.sin(t2), l1 + l2 * math.cos(t2))


def test_start_and_goal_in_different_solutions(limited2r):
    A = 0.5 * np.array([math.cos(60 * deg), math.sin(60 * deg)])
    B = np.array([0.5, 0.0])
    q_start = np.array([_theta1_elbow_plus(*A), 90 * deg])
    np.testing.assert_allclose(fk(limited2r, q_start)[:2, 3], A, atol=1e-12)
    # the goal: θ1 = −36.87° < −30° with this elbow, +36.87° with the other
    every = ik.solve_all(limited2r, P(*B), position_only=True)
    assert len(every.solutions) == 1 and every.solutions[0][1] < 0
    res = line_trajectory(limited2r, q_start, P(*B))
    assert res.trajectory is None
    (problem,) = res.problems
    assert problem.kind == "branch-change" and problem.joint == 0
    # where θ1 of the start's elbow reaches its −30° limit along the line
    lo, hi = 0.0, 1.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        x, y = A + mid * (B - A)
        lo, hi = (mid, hi) if _theta1_elbow_plus(x, y) > -30 * deg else (lo, mid)
    s_limit = lo * np.linalg.norm(B - A)
    assert s_limit < problem.s <= s_limit + 0.005 + 1e-12
    assert problem.s_end == pytest.approx(res.path.length)
    assert "lower limit -0.5236 rad" in problem.message
    assert "1 solution(s), none on the start's branch" in problem.message
    # the partial motion ends on the line, just before the limit
    assert res.partial is not None and res.partial.end[0] >= -30 * deg - 1e-12


def test_pose_reachable_only_outside_the_joint_limits(limited2r):
    A = 0.5 * np.array([math.cos(60 * deg), math.sin(60 * deg)])
    goal = 0.65 * np.array([math.cos(-60 * deg), math.sin(-60 * deg)])  # θ1 = −60° ± 18.7°
    q_start = np.array([_theta1_elbow_plus(*A), 90 * deg])
    res = line_trajectory(limited2r, q_start, P(*goal))
    kinds = [p.kind for p in res.problems]
    assert kinds[-1] == "joint-limit"
    assert "reachable only outside the joint limits" in res.problems[-1].message
    assert "joint 1 (joint1) would need" in res.problems[-1].message


def test_a_branch_jump_between_knots_is_caught(planar2r, monkeypatch):
    """If the path IK returned the other elbow from some knot on, the knots are all valid IK
    solutions but the motion between them is not: the jump is found and the motion cut."""
    real = ik.solve_path

    def flipping(robot, Ts, **kw):
        out = real(robot, Ts, **kw)
        for k in range(len(out) // 2, len(out)):
            other = ik.solve_all(robot, Ts[k], position_only=True, tol_position=1e-12)
            far = max(other.solutions, key=lambda q: np.linalg.norm(q - out[k].q))
            out[k] = ik.solve(robot, Ts[k], q0=far, position_only=True, tol_position=1e-12)
        return out

    monkeypatch.setattr(ik, "solve_path", flipping)
    res = line_trajectory(planar2r, P(0.5, -0.2), P(0.5, 0.2), step=0.02)
    jumps = [p for p in res.problems if p.kind == "branch-change"]
    assert jumps and jumps[0].value > 0.1 and "jump" in jumps[0].message
    assert res.trajectory is None and res.partial is not None
    Tq = fk_batch(planar2r, res.partial.position(res.partial.times(n=500)))
    assert res.path.distance(Tq[:, :3, 3]).max() < 1e-9


# ---------------------------------------------------------------------- input checks
def test_input_errors(puma):
    q0, T0, T1 = _puma_line(puma)
    with pytest.raises(InvalidInput, match="from the path's start"):
        cartesian_trajectory(puma, LinePath(T1, T0), q0=q0)
    with pytest.raises(InvalidInput, match="knots or step"):
        line_trajectory(puma, q0, T1, knots=10, step=0.01)
    with pytest.raises(InvalidInput, match="do not give q0"):
        line_trajectory(puma, q0, T1, q0=q0)
    with pytest.raises(InvalidInput, match="profile"):
        line_trajectory(puma, q0, T1, profile="cubic")
    with pytest.raises(InvalidInput, match="limits"):
        line_trajectory(puma, q0, T1, limits=Limits.unlimited(2))


def test_q_near_picks_the_start_branch_and_excludes_q0():
    robot = manip.load("puma560")
    q_a = np.radians([10.0, -40.0, -50.0, 20.0, 45.0, 10.0])
    T_start = manip.fk(robot, q_a)
    T_goal = T_start.copy()
    T_goal[0, 3] += 0.03
    result = line_trajectory(robot, T_start, T_goal, q_near=q_a + 0.05, speed=0.2)
    assert result.success
    np.testing.assert_allclose(result.q[0], q_a, atol=1e-9)
    with pytest.raises(InvalidInput, match="not both"):
        line_trajectory(robot, T_start, T_goal, q0=q_a, q_near=q_a)


# ---------------------------------------------------------------------- resource limits


def _line_goal(puma):
    q0 = np.radians([10.0, -40.0, -50.0, 20.0, 45.0, 10.0])
    T1 = fk(puma, q0)
    T1[:3, 3] += [0.05, -0.03, 0.02]
    return q0, T1


def test_absurd_knot_counts_are_refused_before_the_ik(puma):
    q0, T1 = _line_goal(puma)
    refused(lambda: line_trajectory(puma, q0, T1, step=1e-12), "path knots \\(step 1e-12 m\\)")
    refused(lambda: line_trajectory(puma, q0, T1, step=5e-324), "path knots")
    refused(lambda: line_trajectory(puma, q0, T1, knots=10**12), "1,000,000,000,001 path knots")
    with resource_limits(memory="1M"):
        refused(lambda: line_trajectory(puma, q0, T1, knots=10_000), "Cartesian path knots")
    res = line_trajectory(puma, q0, T1)  # the defaults still work
    assert res.success
    data = res.to_dict()
    assert "ik_time_s" not in data and "elapsed_s" not in data and "timings" not in data
    assert res.to_dict(timings=True)["timings"] == res.timings()
    assert line_trajectory(puma, q0, T1).to_dict() == data  # identical runs, identical dicts


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"knots": 2.5}, "knots must be an integer"),
        ({"knots": True}, "knots must be an integer"),
        ({"max_refine": -1}, "max_refine must be at least 0"),
        ({"seed": "x"}, "seed must be an integer"),
        ({"profile": "bogus"}, "unknown timing profile 'bogus' \\(valid: trapezoidal, quintic\\)"),
        ({"speed": 1e-9}, "a speed of 1e-09 .* too short to resolve"),
        ({"speed": 1j}, "speed must be a number"),
    ],
)
def test_bad_cartesian_arguments_are_invalid_input(puma, kwargs, message):
    q0, T1 = _line_goal(puma)
    with pytest.raises(InvalidInput, match=message) as info:
        line_trajectory(puma, q0, T1, **kwargs)
    assert not isinstance(info.value, ResourceLimitExceeded)


