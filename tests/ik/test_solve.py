"""IK solvers through manip.ik: every returned solution is checked by FK here too."""

from __future__ import annotations

import json
import math
import time

import numpy as np
import pytest
from refusals import refused

import manip
from manip import ik
from manip.cli import main
from manip.errors import FrameNotFound, InvalidInput, ResourceLimitExceeded
from manip.ik.constrained import Constraint, solve_constrained
from manip.ik.result import angular_distance
from manip.kinematics import fk
from manip.safety import resource_limits
from manip.spatial import matrix_to_rpy, rot_z, transform

TOL = 1e-6


def _targets(robot, n, seed=0):
    rng = np.random.default_rng(seed)
    Q = rng.uniform(robot.lower, robot.upper, size=(n, robot.nq))
    return Q, np.array([fk(robot, q) for q in Q])


def _check(robot, result, T, position_only=False):
    Tq = fk(robot, result.q, result.frame, limits="raise")
    assert np.linalg.norm(Tq[:3, 3] - T[:3, 3]) <= TOL
    if not position_only:
        R = T[:3, :3].T @ Tq[:3, :3]
        assert math.acos(max(-1.0, min(1.0, (np.trace(R) - 1) / 2))) <= 1e-5
    assert result.position_error <= TOL


@pytest.mark.parametrize("name", ["puma560", "erd:panda", "erd:ur5", "stanford", "abb_irb120"])
def test_fast_solver_reaches_random_poses(name):
    robot = manip.load(name)
    Q, Ts = _targets(robot, 25)
    solved = 0
    for T in Ts:
        res = ik.solve(robot, T)
        assert res.solver == "fast"
        if res.success:
            _check(robot, res, T)
            solved += 1
        else:
            assert res.position_error > TOL or res.orientation_error > TOL
    assert solved == len(Ts)


def test_result_fields_and_json():
    robot = manip.load("puma560")
    T = fk(robot, robot.configuration("qn"))
    res = ik.solve(robot, T)
    data = res.to_dict()
    assert {
        "frame",
        "success",
        "q",
        "position_error",
        "orientation_error",
        "solver",
        "iterations",
        "restarts",
        "reason",
        "solutions",
    } <= set(data)
    assert data["success"] and data["reason"] == "converged"
    assert "time_s" not in data and "timings" not in data  # the same inputs, the same dict
    assert res.to_dict(timings=True)["timings"]["time_s"] == res.time > 0
    assert ik.solve(robot, T).to_dict() == data
    json.dumps(data, allow_nan=False)


def test_unreachable_target_is_a_failure_with_the_closest_configuration():
    robot = manip.load("puma560")
    T = transform(np.eye(3), [2.0, 0.0, 0.0])  # twice the reach
    for solver in ("fast", "analytic", "casadi"):
        res = ik.solve(
            robot, T, solver=solver, **({"max_restarts": 4} if solver != "casadi" else {})
        )
        assert not res.success, solver
        assert res.position_error > 1.0  # at least 2 − 0.877 m away …
        assert res.position_error < 1.2  # … and close to the best possible (≈ 1.13 m)
        assert "closest" in res.reason
        assert robot.limit_violation(res.q) == ""


def test_position_only():
    robot = manip.load("erd:panda")
    T = transform(rot_z(0.3), [0.4, 0.2, 0.5])
    res = ik.solve(robot, T, position_only=True)
    assert res.success
    _check(robot, res, T, position_only=True)


def test_analytic_solver_picks_the_solution_nearest_q0():
    robot = manip.load("puma560")
    q_true = np.array([0.3, -0.8, 0.2, 0.5, 0.6, -0.4])
    T = fk(robot, q_true)
    res = ik.solve(robot, T, solver="analytic", q0=q_true + 0.01)
    assert res.success and angular_distance(robot, res.q, q_true) < 1e-9
    _check(robot, res, T)


def test_analytic_solver_on_the_planar_2r():
    robot = manip.load("planar2r")
    T = fk(robot, [0.4, 1.1])
    res = ik.solve(robot, T, solver="analytic")
    assert res.success and np.allclose(res.q, [0.4, 1.1], atol=1e-9)  # the yaw picks the branch
    both = ik.solve_all(robot, T, method="analytic", position_only=True)
    assert len(both.solutions) == 2
    with pytest.raises(InvalidInput, match="no closed-form IK"):
        ik.solve(manip.load("ur5"), fk(manip.load("ur5"), np.zeros(6)), solver="analytic")


def test_solve_all_finds_the_closed_form_set_on_the_puma():
    robot = manip.load("puma560")
    rng = np.random.default_rng(4)
    for _ in range(3):
        q = rng.uniform(robot.lower, robot.upper)
        q[4] = math.copysign(max(abs(q[4]), 0.3), q[4])  # away from the wrist singularity
        T = fk(robot, q)
        closed = ik.solve_all(robot, T, method="analytic")
        numeric = ik.solve_all(robot, T, starts=400)
        assert closed.success and numeric.success
        assert len(numeric.solutions) == len(closed.solutions)
        for s in closed.solutions:
            assert min(angular_distance(robot, s, n) for n in numeric.solutions) < 1e-5
        for s in numeric.solutions:
            _check(robot, ik.IKResult(s, True, 0, 0, 0, 0, 0, "", "", "tool"), T)
        # sorted by distance to the reference
        d = [angular_distance(robot, s, robot.configuration("ready")) for s in numeric.solutions]
        assert d == sorted(d)


def test_solve_batch_and_path():
    robot = manip.load("erd:panda")
    Q, Ts = _targets(robot, 200, seed=1)
    results = ik.solve_batch(robot, Ts)
    assert len(results) == 200 and sum(r.success for r in results) >= 199
    for T, r in zip(Ts, results):
        if r.success:
            _check(robot, r, T)
    # a straight line of 30 poses: one branch, small steps
    T0 = fk(robot, robot.configuration("ready"))
    line = np.repeat(T0[None], 30, axis=0)
    line[:, 0, 3] += np.linspace(0.0, 0.15, 30)
    path = ik.solve_path(robot, line, q0=robot.configuration("ready"))
    assert all(r.success for r in path)
    steps = [angular_distance(robot, a.q, b.q) for a, b in zip(path, path[1:])]
    assert max(steps) < 0.1


def test_constrained_pose_and_posture():
    robot = manip.load("erd:panda")
    T = fk(robot, robot.configuration("ready"))
    T[:3, 3] += [0.05, -0.05, 0.0]
    ref = robot.configuration("ready")
    ref[2] += 0.4
    res = solve_constrained(robot, T, q0=robot.configuration("ready"), posture=ref)
    assert res.success and res.solver == "casadi"
    _check(robot, res, T)
    plain = solve_constrained(robot, T, q0=robot.configuration("ready"))
    # the posture phase moves along the self-motion towards the reference
    assert np.linalg.norm(res.q - ref) < np.linalg.norm(plain.q - ref)


def test_constrained_pointing_cone_box_and_user_constraint():
    robot = manip.load("erd:panda")
    p = [0.45, 0.0, 0.35]
    T = transform(np.eye(3), p)
    # tool z axis pointing straight down, rotation about it free
    res = solve_constrained(
        robot, T, axis=[0, 0, 1], direction=[0, 0, -1], q0=robot.configuration("ready")
    )
    assert res.success
    z = fk(robot, res.q)[:3, 2]
    assert z @ [0, 0, -1] > 1 - 1e-9
    # within a 10° cone
    res = solve_constrained(
        robot,
        T,
        axis=[0, 0, 1],
        direction=[0, 0, -1],
        cone=math.radians(10),
        q0=robot.configuration("ready"),
    )
    assert res.success and fk(robot, res.q)[:3, 2] @ [0, 0, -1] >= math.cos(math.radians(10)) - 1e-9
    # anywhere in a box, elbow (link4 origin) above 0.5 m
    res = solve_constrained(
        robot,
        position_box=([0.3, -0.1, 0.2], [0.4, 0.1, 0.3]),
        constraints=[
            Constraint(lambda s: s.position("panda_link4")[2], lower=0.5, name="elbow high")
        ],
        q0=robot.configuration("ready"),
    )
    assert res.success
    p = fk(robot, res.q)[:3, 3]
    assert np.all(p >= [0.3 - 1e-6, -0.1 - 1e-6, 0.2 - 1e-6]) and np.all(
        p <= [0.4 + 1e-6, 0.1 + 1e-6, 0.3 + 1e-6]
    )
    assert fk(robot, res.q, "panda_link4")[2, 3] >= 0.5 - 1e-6


def test_constrained_sphere_and_infeasible_constraint():
    robot = manip.load("puma560")
    res = solve_constrained(
        robot, position_sphere=([0.5, 0.2, 0.1], 0.05), q0=robot.configuration("qn")
    )
    assert res.success and np.linalg.norm(fk(robot, res.q)[:3, 3] - [0.5, 0.2, 0.1]) <= 0.05 + 1e-6
    T = fk(robot, robot.configuration("qn"))
    impossible = Constraint(lambda s: s.position()[2], lower=0.5)  # tool above 0.5 m …
    res = solve_constrained(robot, T, constraints=[impossible], max_restarts=2)
    # … but the target is at z = 0.0144 m: unreachable, and the closest configuration keeps the
    # constraint, so it stays at least 0.5 − 0.0144 m away.
    assert not res.success and "closest" in res.reason
    assert fk(robot, res.q)[2, 3] >= 0.5 - 1e-6
    assert res.position_error == pytest.approx(0.5 - T[2, 3], abs=2e-3)


def test_bad_input():
    robot = manip.load("puma560")
    with pytest.raises(InvalidInput, match="4×4"):
        ik.solve(robot, np.eye(3))
    with pytest.raises(InvalidInput, match="rotation block of T is not orthonormal"):
        ik.solve(robot, np.diag([2.0, 1, 1, 1]))
    bad = np.eye(4)
    bad[0, 3] = np.nan
    with pytest.raises(InvalidInput, match="finite"):
        ik.solve(robot, bad)
    with pytest.raises(InvalidInput, match="unknown solver"):
        ik.solve(robot, np.eye(4), solver="magic")
    with pytest.raises(InvalidInput, match="unknown IK option 'tolerance'"):
        ik.solve(robot, np.eye(4), tolerance=1e-3)
    with pytest.raises(FrameNotFound):
        ik.solve(robot, np.eye(4), frame="hand")
    with pytest.raises(InvalidInput, match="6 joint values"):
        ik.solve(robot, np.eye(4), q0=[0, 0])
    with pytest.raises(InvalidInput, match="axis and direction go together"):
        solve_constrained(robot, np.eye(4), axis=[0, 0, 1])


def test_cli_ik(capsys):
    robot = manip.load("puma560")
    T = fk(robot, robot.configuration("qn"))
    x, y, z = T[:3, 3]
    r, p, w = matrix_to_rpy(T[:3, :3])
    code = main(
        ["ik", "puma560", "--pose", str(x), str(y), str(z), str(r), str(p), str(w), "--json"]
    )
    out = capsys.readouterr().out
    data = json.loads(out)
    assert code == 0 and data["success"]
    assert {
        "robot",
        "frame",
        "success",
        "q",
        "position_error",
        "orientation_error",
        "solver",
        "solutions",
    } <= set(data)
    np.testing.assert_allclose(fk(robot, data["q"]), T, atol=1e-6)
    main(["ik", "puma560", "--pose", str(x), str(y), str(z), str(r), str(p), str(w), "--json"])
    assert capsys.readouterr().out == out  # no wall-clock time: identical runs, identical bytes
    code = main(
        [
            "ik",
            "puma560",
            "--pose",
            str(x),
            str(y),
            str(z),
            str(r),
            str(p),
            str(w),
            "--all",
            "--solver",
            "analytic",
            "--json",
        ]
    )
    data = json.loads(capsys.readouterr().out)
    assert code == 0 and len(data["solutions"]) >= 2
    code = main(["ik", "puma560", "--pose", "3", "0", "0", "0", "0", "0", "--json"])
    data = json.loads(capsys.readouterr().out)
    assert code == 1 and not data["success"]
    code = main(["ik", "puma560", "--pose", "0.5", "0", "0", "0", "0", "nan"])
    err = capsys.readouterr().err
    assert code == 2 and len(err.strip().splitlines()) == 1


# ---------------------------------------------------------------------- resource limits


def test_absurd_start_and_restart_counts_are_refused_at_once():
    robot = manip.load("puma560")
    T = fk(robot, robot.configuration("qn"))
    refused(lambda: ik.solve_all(robot, T, starts=10**9), "IK iterations \\(1,000,000,000 IK")
    refused(lambda: ik.solve(robot, T, max_restarts=10**9), "IK iterations \\(an IK solve\\)")
    refused(lambda: ik.solve(robot, T, max_iter=10**12, max_restarts=0), "IK iterations")
    refused(lambda: ik.solve_batch(robot, T[None], retries=40), "after 40 retry rounds")
    refused(lambda: ik.solve_path(robot, np.repeat(T[None], 3, 0), max_iter=10**9),
            "3 path targets")
    refused(lambda: solve_constrained(robot, T, max_restarts=10**9), "IPOPT iterations")
    with resource_limits(memory="1M"):
        exc = refused(lambda: ik.solve_all(robot, T, starts=100_000), "100,000 IK starts")
        assert exc.option == "memory"
        refused(lambda: ik.solve_batch(robot, np.repeat(T[None], 20_000, 0)), "IK results")
    assert ik.solve_all(robot, T, starts=64).success  # the defaults still work


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda r, T: ik.solve_all(r, T, starts=2.5), "starts must be an integer"),
        (lambda r, T: ik.solve_all(r, T, method="bogus"), "unknown method 'bogus' \\(valid: "),
        (lambda r, T: ik.solve_all(r, T, cluster_tol=float("nan")), "cluster_tol"),
        (lambda r, T: ik.solve(r, T, solver=["fast"]), "unknown solver"),
        (lambda r, T: ik.solve(r, T, max_iter=True), "max_iter must be a non-negative integer"),
        (lambda r, T: ik.solve(r, T, tol_position=True), "tol_position must be a positive"),
        (lambda r, T: ik.solve(r, T, position_only="yes"), "position_only must be True or"),
        (lambda r, T: ik.solve(r, T + 0j), "real"),
        (lambda r, T: ik.solve_batch(r, T[None] + 0j), "Ts must be real"),
        (lambda r, T: ik.solve_batch(r, T[None], retries=-1), "retries must be at least 0"),
        (lambda r, T: ik.solve_path(r, T[None], max_step=0.0), "max_step must be > 0"),
        (lambda r, T: solve_constrained(r, T, position_sphere=([0, 0, 0], "big")), "radius"),
        (lambda r, T: solve_constrained(r, T, time_budget=-1.0), "time_budget"),
    ],
)
def test_bad_arguments_are_invalid_input(call, message):
    robot = manip.load("puma560")
    T = fk(robot, robot.configuration("qn"))
    with pytest.raises(InvalidInput, match=message) as info:
        call(robot, T)
    assert not isinstance(info.value, ResourceLimitExceeded)


def test_wide_joint_limits_wrap_in_constant_time(planar2r):
    import pinocchio as pin

    from manip.model.configuration_space import ConfigurationSpace

    model = pin.Model(planar2r.model)
    model.lowerPositionLimit = np.full(2, -9e5)  # ≈ 143 000 turns: no loop over the turns
    model.upperPositionLimit = np.full(2, 9e5)
    space = ConfigurationSpace(model)
    start = time.perf_counter()
    q = space.wrap(np.array([7.0, -7.0]), toward="zero", outside="nearest")
    assert time.perf_counter() - start < 0.1
    assert space.contains(q) and q == pytest.approx([7.0 - 2 * math.pi, 2 * math.pi - 7.0])
