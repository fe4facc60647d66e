"""The whole-target entry of the compiled kernel (``manip.ik.fast.targets``): the same rows as
the row entry, started in order until one converges; the target checks of
``check_transform`` in C; the LDLᵀ solve of both backends."""

from __future__ import annotations

import numpy as np
import pytest
from compilers import needs_cc
from models import pinocchio_poses

from manip.ik import fast as K
from manip.ik.fast.numpy_backend import ldl_solve
from manip.ik.fast.targets import TARGET_PROBLEMS, TargetSolver, target_solver
from manip.spatial import is_transform


def solver(robot, seeds, **kw) -> TargetSolver:
    made = target_solver(
        robot.model, robot.frame_id(), cache=robot.cache, lower=robot.lower,
        upper=robot.upper, seeds=seeds, backend="compiled", **kw,
    )
    assert made is not None
    return made


def draw(robot, n, rng):
    return rng.uniform(robot.lower, robot.upper, size=(n, robot.nq))


@needs_cc
@pytest.mark.parametrize("position_only", [False, True])
def test_targets_run_the_rows_in_order_until_one_converges(robots, position_only):
    robot = robots["erd:panda"]
    model, fid = robot.model, robot.frame_id()
    rng = np.random.default_rng(13)
    n, s = 40, 12
    Ts = pinocchio_poses(model, fid, draw(robot, n, rng))
    starts, seeds = draw(robot, n, rng), draw(robot, s, rng)
    max_iter = 8  # short: many targets need restarts, some exhaust them
    out = solver(robot, seeds, position_only=position_only, max_iter=max_iter).many(Ts, starts)
    assert not isinstance(out, int)
    for i in range(n):
        rows = np.vstack([starts[i], seeds])
        ref = K.dls_batch(
            model, fid, np.repeat(Ts[i][None], s + 1, axis=0), rows, cache=robot.cache,
            lower=robot.lower, upper=robot.upper, position_only=position_only,
            max_iter=max_iter, backend="compiled",
        )
        hit = np.flatnonzero(ref.converged)
        run = hit[0] + 1 if hit.size else s + 1
        assert out.converged[i] == bool(hit.size)
        assert out.iterations[i] == ref.iterations[:run].sum()
        assert out.restarts[i] == run - 1
        if hit.size:
            k = hit[0]
        else:  # the best row: smallest position (+ orientation) error
            cost = ref.position_error + (0.0 if position_only else ref.orientation_error)
            k = int(np.argmin(cost))
        assert np.array_equal(out.q[i], ref.q[k])
        assert out.position_error[i] == ref.position_error[k]
        assert out.orientation_error[i] == ref.orientation_error[k]
        assert out.status[i] == ref.status[k]
    assert 0 < out.converged.sum() < n  # both cases were exercised


@needs_cc
def test_one_target_matches_many_and_seeds_can_change(robots):
    robot = robots["puma560"]
    rng = np.random.default_rng(2)
    Ts = pinocchio_poses(robot.model, robot.frame_id(), draw(robot, 10, rng))
    start = robot.configuration("qn")
    solve = solver(robot, draw(robot, 20, rng), max_iter=10)
    many = solve.many(Ts, start)
    assert not isinstance(many, int)
    for i, T in enumerate(Ts):
        code, q, st = solve.one(T, start)
        assert code == -1 and np.array_equal(q, many.q[i])
        assert st[0] == many.position_error[i] and st[2] == many.iterations[i]
        assert st[4] == many.restarts[i]
    none = solve.with_seeds(np.zeros((0, robot.nq)))
    assert none.nseeds == 0
    out = none.many(Ts, start)
    assert not isinstance(out, int) and not out.restarts.any()


@needs_cc
def test_the_target_checks_are_check_transforms(robots):
    robot = robots["puma560"]
    solve = solver(robot, np.zeros((0, robot.nq)), max_iter=0)
    rng = np.random.default_rng(5)
    base = pinocchio_poses(robot.model, robot.frame_id(), draw(robot, 1, rng))[0]
    start = robot.configuration("qn")
    cases = []
    for scale in (1.0, 1.0 + 2e-7, 1.0 - 4e-7, 1.0 + 6e-7, 1.0 + 2e-6, 1.01):
        T = base.copy()
        T[:3, :3] *= scale
        cases.append(T)
    for delta in (5e-7, -9e-7, 1.1e-6, 1e-3):
        for i, j in ((3, 0), (3, 2), (3, 3)):
            T = base.copy()
            T[i, j] += delta
            cases.append(T)
    T = base.copy()
    T[:3, 1] *= -1.0  # a reflection
    cases.append(T)
    for bad in (np.nan, np.inf):
        T = base.copy()
        T[1, 2] = bad
        cases.append(T)
    for T in cases:
        code, _, _ = solve.one(T, start)
        accepted = code == -1
        assert accepted == is_transform(T), T
        if not accepted:
            assert code in (1, 2) and TARGET_PROBLEMS[code]
    code, _, _ = solve.one(base, np.full(robot.nq, np.nan))
    assert code == 3


def test_the_ldl_solve_solves_and_flags_indefinite_systems():
    rng = np.random.default_rng(0)
    for m in (3, 6):
        M = rng.normal(size=(50, m, m))
        A = M @ M.transpose(0, 2, 1) + 1e-3 * np.eye(m)
        b = rng.normal(size=(50, m))
        x, ok = ldl_solve(A, b)
        assert ok.all()
        np.testing.assert_allclose(x, np.linalg.solve(A, b[:, :, None])[:, :, 0], rtol=1e-9,
                                   atol=1e-9)
        A[7] = -np.eye(m)
        A[9, m - 1, m - 1] = -1.0 - A[9, m - 1, m - 1]
        _, ok = ldl_solve(A, b)
        assert not ok[7] and ok.sum() >= 48


@needs_cc
@pytest.mark.parametrize("name", ["erd:ur5", "puma560"])
def test_the_kernels_sin_and_cos_give_pinocchios_pose_at_any_angle(robots, name):
    from manip.codegen.reference import jacobian_loop
    from manip.ik.fast.solver import solver_for

    robot = robots[name]
    model, fid = robot.model, robot.frame_id()
    library = solver_for(model, fid, robot.cache).compiled()
    rng = np.random.default_rng(8)
    scales = (1e-9, 0.5, np.pi, 40.0, 2e4, 2e5)  # the last beyond the reduction: libm's
    Q = np.vstack([rng.uniform(-s, s, (50, model.nq)) for s in scales])
    Q[:6] = np.pi / 2 * np.arange(-3, 3)[:, None]  # multiples of π/2
    T, J = np.empty((len(Q), 4, 4)), np.empty((len(Q), 6, model.nv))
    library.fkj(Q.ctypes.data, T.ctypes.data, J.ctypes.data, len(Q))
    T_ref, J_ref = jacobian_loop(model, model.createData(), fid, Q)
    np.testing.assert_allclose(T, T_ref, rtol=0, atol=1e-14)
    np.testing.assert_allclose(J, J_ref, rtol=0, atol=1e-14)
