"""The compiled one-target path of ``ik.solve``: the kernel's own check is the success flag, so
every success is re-checked here with Pinocchio's FK, and the quick path (a repeated call)
answers exactly as the checked path and refuses what it refuses, with the same messages."""

from __future__ import annotations

import threading

import numpy as np
import pinocchio as pin
import pytest
from compilers import needs_cc

import manip
from manip import ik
from manip.errors import InvalidInput, ResourceLimitExceeded
from manip.ik.numeric import QUICK
from manip.kinematics import fk_batch
from manip.safety import resource_limits
from manip.spatial import transform

TOL = 1e-6


def pinocchio_errors(robot, q, T, frame=None) -> tuple[float, float]:
    """Position [m] and orientation [rad] error of q by Pinocchio's FK and log3."""
    data = robot.model.createData()
    pin.forwardKinematics(robot.model, data, q)
    M = pin.updateFramePlacement(robot.model, data, robot.frame_id(frame))
    dp = float(np.linalg.norm(M.translation - T[:3, 3]))
    return dp, float(np.linalg.norm(pin.log3(T[:3, :3].T @ M.rotation)))


def targets(robot, n, seed=0):
    rng = np.random.default_rng(seed)
    return fk_batch(robot, rng.uniform(robot.lower, robot.upper, size=(n, robot.nq)))


def same(a: ik.IKResult, b: ik.IKResult) -> None:
    assert np.array_equal(a.q, b.q)
    assert (a.success, a.position_error, a.orientation_error, a.reason, a.frame) == (
        b.success, b.position_error, b.orientation_error, b.reason, b.frame,
    )
    assert (a.iterations, a.restarts, a.solver) == (b.iterations, b.restarts, b.solver)


@needs_cc
@pytest.mark.parametrize("name", ["erd:ur5", "erd:panda", "puma560"])
def test_every_success_is_within_the_tolerance_by_pinocchio(robots, name):
    robot = robots[name]
    Ts = targets(robot, 300, seed=11)
    solved = 0
    for T in Ts:
        res = ik.solve(robot, T)
        if res.success:
            solved += 1
            dp, dr = pinocchio_errors(robot, res.q, T)
            assert dp <= TOL and dr <= TOL, (dp, dr)
            assert robot.limit_violation(res.q) == ""
            # the kernel's errors are Pinocchio's to rounding
            assert abs(res.position_error - dp) < 1e-12
            assert abs(res.orientation_error - dr) < 1e-12
        else:
            assert res.position_error > TOL or res.orientation_error > TOL
    assert solved == len(Ts)


@needs_cc
def test_a_repeated_call_answers_as_the_checked_path(robots):
    robot = robots["puma560"]
    Ts = targets(robot, 20, seed=3)
    q0 = robot.configuration("qn")
    for T in Ts:
        checked = ik.solve(robot, T.tolist())  # a list never takes the quick path
        same(ik.solve(robot, T), checked)
        same(ik.solve(robot, T, q0=q0), ik.solve(robot, T.tolist(), q0=list(q0)))
        strided = np.asfortranarray(T)
        same(ik.solve(robot, strided), checked)
    options = dict(tol_position=1e-8, max_restarts=16, seed=5)
    for T in Ts[:5]:
        same(ik.solve(robot, T, **options), ik.solve(robot, T.tolist(), **options))
    table = robot.cache.get(QUICK())
    assert table is not None and (None,) in table


@needs_cc
def test_the_quick_path_raises_the_checked_paths_messages(robots):
    warm = robots["puma560"]
    ik.solve(warm, fk_batch(warm, warm.configuration("qn")[None])[0])  # fills the quick table
    bad = []
    T = np.eye(4)
    T[0, 3] = np.nan
    bad.append(T)
    bad.append(np.diag([2.0, 1.0, 1.0, 1.0]))
    bad.append(np.diag([1.0, 1.0, -1.0, 1.0]))  # a reflection
    T = np.eye(4)
    T[3, 0] = 0.5
    bad.append(T)
    T = np.eye(4)
    T[3, 3] = 1.0 + 1e-3
    bad.append(T)
    for T in bad:
        with pytest.raises(InvalidInput) as checked:
            ik.solve(manip.load("puma560"), T)  # a new robot: the checked path
        with pytest.raises(InvalidInput) as quick:
            ik.solve(warm, T)
        assert str(quick.value) == str(checked.value)
    for q0 in (np.full(6, np.nan), np.zeros(5)):
        with pytest.raises(InvalidInput) as checked:
            ik.solve(manip.load("puma560"), np.eye(4), q0=q0)
        with pytest.raises(InvalidInput) as quick:
            ik.solve(warm, np.eye(4), q0=q0)
        assert str(quick.value) == str(checked.value)


@needs_cc
def test_option_types_and_limits_are_checked_again(robots):
    robot = robots["puma560"]
    T = fk_batch(robot, robot.configuration("qn")[None])[0]
    ik.solve(robot, T, max_iter=1)
    assert ik.solve(robot, T, position_only=True).success
    with pytest.raises(InvalidInput, match="max_iter must be a non-negative integer"):
        ik.solve(robot, T, max_iter=True)  # == 1, but refused
    with pytest.raises(InvalidInput, match="position_only must be True or False"):
        ik.solve(robot, T, position_only=1)
    with pytest.raises(InvalidInput, match="unknown IK option"):
        ik.solve(robot, T, max_iters=[25])  # unhashable: the checked path
    # the settings were checked against the limits in force then; other limits check again
    with resource_limits(samples=1000):
        with pytest.raises(ResourceLimitExceeded, match="IK iterations"):
            ik.solve(robot, T)
    assert ik.solve(robot, T).success


@needs_cc
def test_a_failure_tries_the_fresh_starts_and_reports_the_closest(robots):
    robot = robots["puma560"]
    T = transform(np.eye(3), [2.0, 0.0, 0.0])  # twice the reach
    first = ik.solve(robot, T, max_restarts=4)
    second = ik.solve(robot, T, max_restarts=4)  # the quick path
    for res in (first, second):
        assert not res.success and res.restarts == 8  # 4 seeded + 4 fresh
        assert res.reason.startswith("not reached from 9 starts; closest: position error")
        assert 1.0 < res.position_error < 1.2
        dp, _ = pinocchio_errors(robot, res.q, T)
        assert abs(dp - res.position_error) < 1e-12
        assert robot.limit_violation(res.q) == ""
    same(first, second)
    no_time = ik.solve(robot, T, max_restarts=4, time_budget=1e-9)
    assert not no_time.success and no_time.restarts == 4  # no time left for the fresh round


@needs_cc
def test_threads_share_a_robot_safely(robots):
    robot = robots["erd:ur5"]
    Ts = targets(robot, 200, seed=8)
    expected = [ik.solve(robot, T) for T in Ts]
    found: dict[int, list[ik.IKResult]] = {}

    def work(k: int) -> None:
        found[k] = [ik.solve(robot, T) for T in Ts]

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for results in found.values():
        for a, b in zip(results, expected):
            same(a, b)


def test_the_numpy_backend_is_checked_with_pinocchio(robots):
    robot = robots["puma560"]
    for T in targets(robot, 5, seed=4):
        res = ik.solve(robot, T, backend="numpy")
        assert res.success
        dp, dr = pinocchio_errors(robot, res.q, T)
        assert dp <= TOL and dr <= TOL
        assert res.position_error == pytest.approx(dp, abs=1e-15)


def test_without_a_compiler_the_solver_falls_back(monkeypatch, fresh_cache):
    from manip.codegen import toolchain

    monkeypatch.setattr(toolchain, "find_compiler", lambda: None)
    robot = manip.load("puma560")
    for T in targets(robot, 3, seed=6):
        first, again = ik.solve(robot, T), ik.solve(robot, T)
        assert first.success and again.success
        dp, dr = pinocchio_errors(robot, again.q, T)
        assert dp <= TOL and dr <= TOL
    assert robot.cache.get(QUICK()) is None  # nothing compiled, nothing quick


@needs_cc
def test_sweeping_a_setting_keeps_the_tables_bounded(robots):
    from manip.ik.numeric import LEAN, TABLE_ENTRIES

    robot = robots["erd:ur5"]
    T = targets(robot, 1, seed=1)[0]
    for k in range(TABLE_ENTRIES + 10):
        assert ik.solve(robot, T, tol_position=1e-6 * (1 + k / 1000)).success
        ik.solve(robot, T, tol_position=1e-6 * (1 + k / 1000))
    assert len(robot.cache.get(QUICK())) <= TABLE_ENTRIES
    assert len(robot.cache.get(LEAN())) <= TABLE_ENTRIES


def test_the_default_start_of_continuous_joints_is_a_unit_pair():
    from manip.ik.numeric import default_start
    from manip.model.robot import Robot

    rng = np.random.default_rng(3)
    model = pin.Model()
    joint = 0
    for k, make in enumerate([pin.JointModelRZ, pin.JointModelRUBZ, pin.JointModelRY,
                              pin.JointModelRUBX, pin.JointModelRZ]):
        placement = pin.SE3(pin.exp3(rng.normal(scale=0.5, size=3)), rng.uniform(-0.3, 0.3, 3))
        joint = model.addJoint(joint, make(), placement, f"j{k}")
    model.addFrame(pin.Frame("tool", joint, pin.SE3(np.eye(3), np.array([0.1, 0.0, 0.0])),
                             pin.FrameType.OP_FRAME))
    model.lowerPositionLimit = np.array([-2.5, -1, -1, -2.5, -1, -1, -2.5])
    model.upperPositionLimit = np.array([2.5, 1, 1, 2.5, 1, 1, 2.5])
    robot = Robot("continuous", model, pin.GeometryModel(), pin.GeometryModel(), "tool")
    q0 = default_start(robot)
    assert np.hypot(q0[1], q0[2]) == pytest.approx(1.0)
    assert np.hypot(q0[4], q0[5]) == pytest.approx(1.0)
    for _ in range(5):
        q = pin.randomConfiguration(model, model.lowerPositionLimit, model.upperPositionLimit)
        T = manip.fk(robot, q)
        for backend in ("auto", "numpy"):  # was refused: "(cos θ, sin θ) pair … (0, 0)"
            res = ik.solve(robot, T, position_only=True, backend=backend)
            assert res.success
            dp, _ = pinocchio_errors(robot, res.q, T)
            assert dp <= TOL
