"""``ik.solve_batch``: one compiled call for N targets whose success flags are the kernel's own
check, so every success is re-checked here with Pinocchio's FK; the numpy backend's rounds; the
checks of the targets, starts and limits."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from compilers import needs_cc
from refusals import refused

from manip import ik
from manip.errors import InvalidInput
from manip.kinematics import fk_batch
from manip.safety import resource_limits
from manip.spatial import transform

TOL = 1e-6


def false_successes(robot, results, Ts) -> int:
    """Reported successes that Pinocchio's FK puts beyond the tolerance or outside the limits."""
    data = robot.model.createData()
    fid = robot.frame_id()
    bad = 0
    for r, T in zip(results, Ts):
        if not r.success:
            continue
        pin.forwardKinematics(robot.model, data, r.q)
        M = pin.updateFramePlacement(robot.model, data, fid)
        dp = np.linalg.norm(M.translation - T[:3, 3])
        dr = np.linalg.norm(pin.log3(T[:3, :3].T @ M.rotation))
        bad += not (dp <= TOL and dr <= TOL and robot.limit_violation(r.q) == "")
    return bad


def targets(robot, n, seed=0):
    rng = np.random.default_rng(seed)
    return fk_batch(robot, rng.uniform(robot.lower, robot.upper, size=(n, robot.nq)))


@needs_cc
@pytest.mark.parametrize("name", ["erd:panda", "erd:ur5", "puma560"])
def test_random_reachable_targets_are_solved_and_pinocchio_agrees(robots, name):
    robot = robots[name]
    Ts = targets(robot, 1000, seed=21)
    results = ik.solve_batch(robot, Ts)
    assert len(results) == len(Ts)
    assert sum(r.success for r in results) >= 999
    assert false_successes(robot, results, Ts) == 0
    assert len({r.time for r in results}) == 1 and results[0].time > 0
    for r in results:
        assert r.solver == "fast" and r.frame == robot.tool_frame and r.iterations > 0
        assert r.reason == ("converged" if r.success else f"not reached after {r.restarts} restarts")
        assert r.q.shape == (robot.nq,)


@needs_cc
def test_the_batch_solves_each_target_as_solve_does(robots):
    # The batch's seed table continues solve's (the same seed): a target that converges
    # within solve's table ends at the same configuration after the same iterations.
    robot = robots["puma560"]
    Ts = targets(robot, 60, seed=2)
    for single, batch in zip((ik.solve(robot, T) for T in Ts), ik.solve_batch(robot, Ts)):
        assert single.success and batch.success
        assert np.array_equal(single.q, batch.q)
        assert (single.iterations, single.restarts) == (batch.iterations, batch.restarts)
        assert single.position_error == batch.position_error


@needs_cc
def test_starts_one_for_all_or_one_per_target(robots):
    robot = robots["erd:ur5"]
    Ts = targets(robot, 40, seed=5)
    rng = np.random.default_rng(1)
    Q0 = rng.uniform(robot.lower, robot.upper, size=(40, robot.nq))
    shared = ik.solve_batch(robot, Ts, q0=Q0[0])
    each = ik.solve_batch(robot, Ts, q0=Q0)
    assert all(r.success for r in shared) and all(r.success for r in each)
    assert false_successes(robot, shared + each, np.concatenate([Ts, Ts])) == 0
    one = ik.solve(robot, Ts[7], q0=Q0[7])
    assert np.array_equal(one.q, each[7].q)
    with pytest.raises(InvalidInput, match=r"q0 must be \(6,\) or \(40, 6\) finite values"):
        ik.solve_batch(robot, Ts, q0=Q0[:3])
    bad = Q0.copy()
    bad[4, 2] = np.inf
    with pytest.raises(InvalidInput, match="finite values"):
        ik.solve_batch(robot, Ts, q0=bad)


@needs_cc
def test_unreachable_targets_fail_with_their_closest_configuration(robots):
    robot = robots["puma560"]
    Ts = np.stack([transform(np.eye(3), [2.0, 0.0, 0.0]), *targets(robot, 2, seed=9)])
    for retries, starts in ((0, 0), (2, 6)):
        results = ik.solve_batch(robot, Ts, retries=retries)
        far = results[0]
        assert not far.success and far.restarts == starts
        assert far.reason == f"not reached after {starts} restarts"
        assert 1.0 < far.position_error < 1.2 and robot.limit_violation(far.q) == ""
        assert all(r.success or r.restarts == starts for r in results[1:])
        assert false_successes(robot, results, Ts) == 0


def test_the_numpy_backend_runs_in_rounds_checked_by_pinocchio(robots):
    robot = robots["puma560"]
    Ts = targets(robot, 30, seed=12)
    results = ik.solve_batch(robot, Ts, backend="numpy")
    assert all(r.success for r in results)
    assert false_successes(robot, results, Ts) == 0
    far = ik.solve_batch(robot, transform(np.eye(3), [2.0, 0.0, 0.0])[None], retries=1,
                         backend="numpy")[0]
    assert not far.success and far.restarts == 2 and far.reason == "not reached after 2 restarts"


@pytest.mark.parametrize("backend", ["auto", "numpy"])
def test_the_first_bad_target_is_named(robots, backend):
    robot = robots["puma560"]
    Ts = targets(robot, 6, seed=3)
    cases = [
        (2, lambda T: T.__setitem__((0, 3), np.nan), r"Ts\[2\] must be finite"),
        (4, lambda T: T.__setitem__((slice(0, 3), slice(0, 3)), 1.01 * T[:3, :3]),
         r"rotation block of Ts\[4\] is not orthonormal"),
        (1, lambda T: T.__setitem__((slice(0, 3), 0), -T[:3, 0]), r"Ts\[1\] has determinant"),
        (5, lambda T: T.__setitem__((3, 3), 2.0), r"Ts\[5\] is not a homogeneous transform"),
        (0, lambda T: T.__setitem__((slice(0, 3), slice(0, 3)), (1 - 4e-7) * T[:3, :3]),
         r"Ts\[0\] has determinant 0\.999999, not \+1"),
    ]
    for k, spoil, match in cases:
        bad = Ts.copy()
        spoil(bad[k])
        with pytest.raises(InvalidInput, match=match):
            ik.solve_batch(robot, bad, backend=backend)
    near = Ts.copy()
    near[3, :3, :3] *= 1.0 + 2e-7  # within check_transform's tolerance: accepted, solved
    assert all(r.success for r in ik.solve_batch(robot, near, backend=backend))


def test_the_restart_table_is_sized_against_the_limits(robots):
    robot = robots["puma560"]
    T = fk_batch(robot, robot.configuration("qn")[None])
    with resource_limits(memory="1M"):
        refused(lambda: ik.solve_batch(robot, T, retries=14), "restart table of 14 retry")
    assert ik.solve_batch(robot, T, retries=3)[0].success
