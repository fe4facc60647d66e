"""The compiled and vectorised closed forms against the scalar reference, and the batch form.

The batch forms (compiled and numpy) are compared with the single-target form on 1 000 random
reachable poses of the PUMA 560, the Stanford arm and the planar arms (200 of the ABB IRB 120 and
the KUKA KR 6), and the single-target form with the scalar reference (branch by branch,
Pinocchio's FK per branch) on every fourth: the same number of solutions, equal to 1e-12 (a wrist close to its singularity, |sin θ5| < 0.02, amplifies rounding in θ4 and θ6:
there 1e-12 / |sin θ5|).
"""

from __future__ import annotations

import functools
import json
import math
import threading

import numpy as np
import pytest

import manip
from manip.errors import InvalidInput
from manip.ik.analytic import (
    AnalyticBatch,
    analytic_solutions,
    analytic_solutions_batch,
)
from manip.ik.analytic.plan import analytic_plan
from manip.ik.analytic.reference import reference_solutions
from manip.ik.analytic.solve import resolve
from manip.kinematics import fk, fk_batch

FULL = {"puma560": 1000, "stanford": 1000, "planar2r": 1000, "planar3r": 1000}
MORE = {"abb_irb120": 200, "kuka_kr6_r900": 200}


@functools.cache
def _robot(name: str) -> manip.Robot:
    return manip.load(name)


def _targets(robot: manip.Robot, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return fk_batch(robot, rng.uniform(robot.lower, robot.upper, size=(n, robot.nq)))


def _tolerance(plan, q) -> np.ndarray:
    """1e-12 per joint; θ4 and θ6 of an orthogonal wrist near θ5 = 0: 1e-12 / |sin θ5|."""
    tol = np.full(plan.nq, 1e-12)
    if plan.arm is not None:
        s5 = abs(math.sin(q[4] + plan.offset[4]))
        if s5 < 0.02:
            tol[[3, 5]] = 1e-12 / max(s5, 1e-6)
    return tol


def _ordered(plan) -> bool:
    """Whether the reference meets the branches in the same order: not where joint 3 comes from
    a polynomial's roots (sorted here, in numpy.roots' order there)."""
    return plan.arm is None or (plan.case != "general" and not plan.arm.prismatic3)


def _diff(plan, a, b) -> np.ndarray:
    d = np.asarray(a, float) - np.asarray(b, float)
    return np.abs(np.where(plan.revolute, np.remainder(d + np.pi, 2 * np.pi) - np.pi, d))


def _assert_same(plan, got, expected, ordered: bool, what: str) -> None:
    assert len(got) == len(expected), what
    remaining = list(expected)
    for i, q in enumerate(got):
        if ordered:
            j = i
        else:
            j = int(np.argmin([np.max(_diff(plan, q, e)) for e in remaining]))
        e = remaining[j]
        assert np.all(_diff(plan, q, e) <= _tolerance(plan, e)), (what, q, e)
        if not ordered:
            remaining.pop(j)


@pytest.mark.parametrize("name", [*FULL, *MORE])
@pytest.mark.parametrize("within_limits", [True, False])
def test_every_form_agrees_with_the_scalar_reference(name, within_limits):
    robot = _robot(name)
    plan = analytic_plan(robot)
    Ts = _targets(robot, {**FULL, **MORE}[name], seed=list({**FULL, **MORE}).index(name))
    compiled = analytic_solutions_batch(robot, Ts, within_limits=within_limits)
    assert compiled.backend == "compiled"
    vector = analytic_solutions_batch(robot, Ts, within_limits=within_limits, backend="numpy")
    assert vector.backend == "numpy"
    np.testing.assert_array_equal(compiled.valid, vector.valid)
    assert np.all(compiled.counts >= 1)  # every target is the pose of a configuration
    for i, T in enumerate(Ts):
        single = analytic_solutions(robot, T, within_limits=within_limits)
        if i % 4 == 0:  # the scalar reference takes ≈ 3 ms a target
            reference = reference_solutions(robot, T, within_limits=within_limits)
            _assert_same(plan, single, reference, ordered=_ordered(plan), what=(i, "single"))
        _assert_same(plan, compiled.solutions(i), single, ordered=True, what=(i, "batch"))
        _assert_same(plan, vector.solutions(i), single, ordered=True, what=(i, "numpy batch"))
    for i in range(0, len(Ts), 97):  # the numpy form one target at a time
        numpy_one = analytic_solutions(robot, Ts[i], within_limits=within_limits, backend="numpy")
        _assert_same(plan, numpy_one, compiled.solutions(i), ordered=True, what=(i, "numpy"))


def test_puma560_eight_solutions_verified_by_pinocchio():
    robot = _robot("puma560")
    Ts = _targets(robot, 300, seed=8)
    batch = analytic_solutions_batch(robot, Ts, within_limits=False)
    assert batch.q.shape == (300, 8, 6) and batch.valid.shape == (300, 8)
    assert np.count_nonzero(batch.counts == 8) >= 295
    for i in range(0, 300, 7):
        for q in batch.solutions(i):
            dp, dr = manip.spatial.pose_distance(fk(robot, q, limits="ignore"), Ts[i])
            assert dp <= 1e-10 and dr <= 1e-10


def test_batch_layout_slots_and_nan():
    robot = _robot("puma560")
    Ts = _targets(robot, 50, seed=3)
    far = Ts[0].copy()
    far[:3, 3] += [3.0, 0.0, 0.0]
    Ts = np.concatenate([Ts, far[None]])
    for backend in ("compiled", "numpy"):
        batch = analytic_solutions_batch(robot, Ts, backend=backend)
        assert isinstance(batch, AnalyticBatch) and batch.kind == "pieper"
        assert batch.frame == robot.tool_frame and batch.within_limits
        np.testing.assert_array_equal(batch.valid, np.all(np.isfinite(batch.q), axis=-1))
        assert np.all(np.isnan(batch.q[~batch.valid]))
        assert not batch.reachable[-1] and batch.counts[-1] == 0 and batch.solutions(50) == []
        np.testing.assert_array_equal(batch.counts, np.count_nonzero(batch.valid, axis=1))
        data = json.loads(json.dumps(batch.to_dict()))
        assert data["counts"] == batch.counts.tolist() and data["q"][50] == [None] * 8
    # The planar arms have two slots: elbow up, elbow down.
    planar = _robot("planar3r")
    batch = analytic_solutions_batch(planar, _targets(planar, 10, seed=1))
    assert batch.q.shape == (10, 2, 3) and np.all(batch.valid)
    # One 4x4 target is a batch of one; no target is an empty batch.
    T = Ts[1]
    one = analytic_solutions_batch(robot, T)
    assert one.q.shape == (1, 8, 6)
    _assert_same(analytic_plan(robot), one.solutions(0), analytic_solutions(robot, T), True, "1")
    empty = analytic_solutions_batch(robot, np.zeros((0, 4, 4)))
    assert empty.q.shape == (0, 8, 6) and empty.valid.shape == (0, 8)


def test_slots_name_the_branches():
    """PUMA 560, a1 = 0: slot (i3 · 2 + i2) · 2 + iw; the two wrist slots share θ1..θ3."""
    robot = _robot("puma560")
    batch = analytic_solutions_batch(robot, _targets(robot, 40, seed=5), within_limits=False)
    both = batch.valid[:, 0::2] & batch.valid[:, 1::2]
    q = batch.q
    np.testing.assert_allclose(q[:, 0::2, :3][both], q[:, 1::2, :3][both], atol=1e-12)
    # The wrist flip: θ4 + π, −θ5, θ6 + π (orthogonal wrist).
    d4 = np.remainder(q[:, 1::2, 3] - q[:, 0::2, 3] + 2 * np.pi, 2 * np.pi)[both]
    np.testing.assert_allclose(d4, np.pi, atol=1e-9)
    np.testing.assert_allclose(q[:, 1::2, 4][both], -q[:, 0::2, 4][both], atol=1e-9)


BAD = {
    "nan": np.where(np.eye(4) == 1, np.nan, 0.0),
    "scaled rotation": np.diag([2.0, 2.0, 2.0, 1.0]),
    "reflection": np.diag([1.0, 1.0, -1.0, 1.0]),
    "last row": np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1.0]]),
}


@pytest.mark.parametrize("key", list(BAD))
@pytest.mark.parametrize("backend", ["compiled", "numpy"])
def test_bad_targets_in_a_batch_are_named(key, backend):
    robot = _robot("puma560")
    Ts = np.repeat(np.eye(4)[None], 5, axis=0)
    Ts[3] = BAD[key]
    with pytest.raises(InvalidInput, match=r"Ts\[3\]"):
        analytic_solutions_batch(robot, Ts, backend=backend)
    with pytest.raises(InvalidInput):
        analytic_solutions(robot, BAD[key], backend=backend)


def test_targets_at_the_tolerance_are_judged_as_check_target_judges_them():
    """The kernel's own check is a hair stricter; what it refuses, check_target decides."""
    robot = _robot("puma560")
    T = fk(robot, robot.configuration("qn"))
    for eps, accepted in ((0.9999995e-6, True), (1.01e-6, False)):
        Tb = T.copy()
        shear = np.eye(3)
        shear[0, 1] = eps  # max |RᵀR − I| = eps, det R = 1
        Tb[:3, :3] = T[:3, :3] @ shear
        for backend in ("auto", "compiled", "numpy"):
            if accepted:
                assert analytic_solutions(robot, Tb, backend=backend) == []  # FK check fails
                batch = analytic_solutions_batch(robot, Tb[None], backend=backend)
                assert not batch.valid.any()
            else:
                with pytest.raises(InvalidInput):
                    analytic_solutions(robot, Tb, backend=backend)
                with pytest.raises(InvalidInput, match=r"Ts\[0\]"):
                    analytic_solutions_batch(robot, Tb[None], backend=backend)


@pytest.mark.filterwarnings("error")
@pytest.mark.parametrize("name", ["puma560", "kuka_kr6_r900", "stanford", "planar2r", "planar3r"])
def test_absurd_targets_have_no_solution_and_no_warning(name):
    robot = _robot(name)
    for far in (1e300, -1e200, 1e155):
        T = np.eye(4)
        T[:3, 3] = far
        for backend in ("compiled", "numpy"):
            assert analytic_solutions(robot, T, within_limits=False, backend=backend) == []
            batch = analytic_solutions_batch(robot, T[None], within_limits=False, backend=backend)
            assert not batch.valid.any()


def test_bad_arguments():
    robot = _robot("puma560")
    with pytest.raises(InvalidInput, match="shape"):
        analytic_solutions_batch(robot, np.zeros((3, 3, 3)))
    with pytest.raises(InvalidInput):
        analytic_solutions_batch(robot, "targets")
    with pytest.raises(InvalidInput, match="backend"):
        analytic_solutions_batch(robot, np.eye(4)[None], backend="fortran")
    with pytest.raises(InvalidInput, match="backend"):
        analytic_solutions(robot, np.eye(4), backend="fortran")
    ur5 = _robot("ur5")
    with pytest.raises(InvalidInput, match="no closed-form"):
        analytic_solutions_batch(ur5, np.eye(4)[None])


def test_a_batch_over_the_memory_limit_is_refused():
    from manip.errors import ResourceLimitExceeded
    from manip.safety.budget import resource_limits

    robot = _robot("puma560")
    Ts = np.repeat(np.eye(4)[None], 1000, axis=0)
    with resource_limits(memory=100_000), pytest.raises(ResourceLimitExceeded, match="1,000"):
        analytic_solutions_batch(robot, Ts)
    with resource_limits(memory=1_000_000):
        assert analytic_solutions_batch(robot, Ts).q.shape == (1000, 8, 6)


def test_frames_other_than_the_tool():
    robot = _robot("puma560")
    Q = np.random.default_rng(2).uniform(robot.lower, robot.upper, size=(30, 6))
    plan = analytic_plan(robot)
    for frame in ("dh_frame6", "link6"):
        Ts = fk_batch(robot, Q, frame)
        batch = analytic_solutions_batch(robot, Ts, frame=frame)
        assert batch.frame == frame
        for i in range(30):
            expected = reference_solutions(robot, Ts[i], frame=frame)
            _assert_same(plan, batch.solutions(i), expected, True, (frame, i))
            single = analytic_solutions(robot, Ts[i], frame=frame)
            _assert_same(plan, single, expected, True, (frame, i))


def test_threads_share_a_robot():
    robot = _robot("puma560")
    Ts = _targets(robot, 200, seed=12)
    expected = [analytic_solutions(robot, T) for T in Ts]
    errors: list[str] = []

    def work(offset: int) -> None:
        for k in range(400):
            i = (k * 7 + offset) % len(Ts)
            got = analytic_solutions(robot, Ts[i])
            if len(got) != len(expected[i]) or any(
                not np.array_equal(a, b) for a, b in zip(got, expected[i])
            ):
                errors.append(f"target {i}")

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []


def test_without_a_compiler_numpy_answers(monkeypatch, fresh_cache):
    from manip.codegen import toolchain
    from manip.errors import CompilerNotFound

    monkeypatch.setattr(toolchain, "find_compiler", lambda: None)
    robot = manip.load("puma560")  # a fresh robot: nothing bound yet
    Ts = _targets(robot, 20, seed=4)
    batch = analytic_solutions_batch(robot, Ts)
    assert batch.backend == "numpy"
    assert analytic_solutions(robot, Ts[0])
    with pytest.raises(CompilerNotFound):
        analytic_solutions(robot, Ts[0], backend="compiled")
    with pytest.raises(CompilerNotFound):
        analytic_solutions_batch(robot, Ts, backend="compiled")
    assert resolve(robot, None, "auto")[1] is None
