"""The compiled closed forms against the numpy form, piece by piece: the raw branches of random
Pieper tables in all of Craig's cases (the general quartic: Aberth–Ehrlich in C against companion
eigenvalues in numpy), singular targets (free joints), wrapping into the limits against
``ConfigurationSpace.wrap``, the check before first use and what happens when it fails."""

from __future__ import annotations

import math

import numpy as np
import pytest

import manip
from manip.description.dh import DHLink, DHTable
from manip.errors import CompilationFailed
from manip.ik.analytic import analytic_kind, analytic_solutions, analytic_solutions_batch
from manip.ik.analytic import compiled as compiled_module
from manip.ik.analytic.plan import analytic_plan
from manip.ik.analytic.reference import reference_solutions
from manip.ik.analytic.solve import resolve
from manip.ik.analytic.vector import raw_branches
from manip.kinematics import fk, fk_batch
from manip.spatial import pose_distance, rpy_to_matrix, transform


def _random_table(rng, case: str, prismatic: bool, convention: str) -> DHTable:
    """A random six-joint table with intersecting wrist axes (any twists and offsets)."""
    links = []
    for i in range(6):
        kw = {
            "alpha": rng.uniform(-math.pi, math.pi),
            "a": 0.0 if i in (4, 5) or (i == 1 and case == "a1=0") else rng.uniform(-0.4, 0.4),
            "d": 0.0 if i == 4 else rng.uniform(-0.4, 0.4),
            "theta": rng.uniform(-math.pi, math.pi),
        }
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


def _assert_close(a: np.ndarray, b: np.ndarray) -> None:
    """Equal to 1e-12 but where a root is close to double (a target near the boundary of a
    branch, where rounding is amplified by 1/√ε): there to 1e-6, for at most 2 % of values."""
    d = np.abs(a - b)[np.isfinite(a)]
    assert d.size == 0 or (np.max(d) <= 1e-6 and np.mean(d > 1e-12) <= 0.02), np.max(d)


CASES = [
    (case, prismatic, convention, seed)
    for case in ("general", "a1=0", "sa1=0")
    for prismatic in (False, True)
    for convention in ("modified", "standard")
    for seed in (1, 2)
]


@pytest.mark.parametrize(("case", "prismatic", "convention", "seed"), CASES)
def test_compiled_branches_equal_numpy_on_random_tables(case, prismatic, convention, seed):
    rng = np.random.default_rng(CASES.index((case, prismatic, convention, seed)) + 100)
    robot = manip.load(_random_table(rng, case, prismatic, convention))
    plan, bound = resolve(robot, None, "compiled")
    assert bound is not None and plan.case == case
    assert compiled_module.verify_plan(robot, plan, bound) == ""
    Q = rng.uniform(robot.lower, robot.upper, size=(300, 6))
    Ts = np.ascontiguousarray(fk_batch(robot, Q))
    raw = np.empty((300, 8, 6))
    bound.library.branches(bound.packed_address, Ts.ctypes.data, 300, raw.ctypes.data)
    ref = raw_branches(plan, Ts)
    np.testing.assert_array_equal(np.isnan(raw), np.isnan(ref))
    _assert_close(raw, ref)
    for within in (True, False):
        a = analytic_solutions_batch(robot, Ts, within_limits=within)
        b = analytic_solutions_batch(robot, Ts, within_limits=within, backend="numpy")
        np.testing.assert_array_equal(a.valid, b.valid)
        _assert_close(a.q, b.q)
    # Every configuration is found again (the target is its pose).
    batch = analytic_solutions_batch(robot, Ts, within_limits=False)
    for i in range(0, 300, 10):
        d = batch.q[i][batch.valid[i]] - Q[i]
        d = np.where(plan.revolute, np.remainder(d + np.pi, 2 * np.pi) - np.pi, d)
        assert np.min(np.max(np.abs(d), axis=1)) <= 1e-7


def _no_shoulder_offset() -> manip.Robot:
    """A PUMA without shoulder offset (d3 = 0, a3 = 0): the wrist centre can reach axis 1."""
    rev = {"lower": -math.pi, "upper": math.pi}
    links = (
        DHLink("revolute", **rev),
        DHLink("revolute", alpha=-math.pi / 2, **rev),
        DHLink("revolute", a=0.4, **rev),
        DHLink("revolute", alpha=-math.pi / 2, d=0.4, **rev),
        DHLink("revolute", alpha=math.pi / 2, **rev),
        DHLink("revolute", alpha=-math.pi / 2, **rev),
    )
    return manip.load(DHTable(links=links, name="no_shoulder_offset", convention="modified"))


@pytest.mark.parametrize(
    "q",
    [
        [0.3, -math.pi / 2, -math.pi / 2, 0.2, 0.5, 0.1],  # wrist centre on axis 1: θ1 free
        [0.3, -math.pi / 2, math.pi / 2, 0.2, 0.5, 0.1],  # … and on axis 2: θ2 free too
        [0.3, -0.4, -0.9, 0.2, 0.0, 0.1],  # wrist singular: θ4 free
    ],
)
def test_singular_targets_take_the_documented_free_values(q):
    robot = _no_shoulder_offset()
    assert analytic_kind(robot) == "pieper"
    T = fk(robot, q)
    plan = analytic_plan(robot)
    for within in (True, False):
        expected = reference_solutions(robot, T, within_limits=within)
        assert expected
        for backend in ("compiled", "numpy"):
            got = analytic_solutions(robot, T, within_limits=within, backend=backend)
            assert len(got) == len(expected)
            for a, b in zip(got, expected):
                d = np.remainder(a - b + np.pi, 2 * np.pi) - np.pi
                assert np.max(np.abs(d)) <= 1e-9, (backend, a, b)
            for s in got:
                dp, dr = pose_distance(fk(robot, s, limits="ignore"), T)
                assert dp <= 1e-9 and dr <= 1e-9
    got = analytic_solutions(robot, T, within_limits=False)
    if abs(q[4]) < 1e-12:
        assert any(s[3] == 0.0 for s in got)  # θ4 set to 0, θ6 takes up the rest
    else:
        assert all(s[0] == 0.0 for s in got)  # θ1 set to 0
    assert plan.free.tolist() == [0.0, 0.0, 0.0]


@pytest.mark.parametrize("name", ["puma560", "stanford", "planar3r", "kuka_kr6_r900"])
def test_solutions_are_wrapped_as_the_configuration_space_wraps(name):
    robot = manip.load(name)
    rng = np.random.default_rng(9)
    Q = rng.uniform(robot.lower, robot.upper, size=(200, robot.nq))
    batch = analytic_solutions_batch(robot, fk_batch(robot, Q), within_limits=False)
    sols = batch.q[batch.valid]
    again = robot.space.wrap(sols, toward="zero", outside="nearest", tol=1e-9)
    np.testing.assert_array_equal(again, sols)  # a fixed point of the one wrapping rule
    inside = robot.space.within_limits(sols, 1e-9)
    limited = analytic_solutions_batch(robot, fk_batch(robot, Q))
    assert np.count_nonzero(limited.valid) == np.count_nonzero(inside)


def test_results_are_fresh_arrays():
    robot = manip.load("puma560")
    T = fk(robot, robot.configuration("qn"))
    first = analytic_solutions(robot, T)
    kept = [s.copy() for s in first]
    first[0][:] = 99.0
    second = analytic_solutions(robot, T)
    assert all(np.array_equal(a, b) for a, b in zip(second, kept))
    assert not any(np.shares_memory(a, b) for a in first for b in second)


def test_a_kernel_that_disagrees_with_numpy_is_never_used(monkeypatch):
    monkeypatch.setattr(compiled_module, "verify_plan", lambda robot, plan, bound: "it lies")
    robot = manip.load("puma560")  # fresh: nothing bound yet
    T = fk(robot, robot.configuration("qn"))
    batch = analytic_solutions_batch(robot, T[None])
    assert batch.backend == "numpy" and batch.counts[0] >= 1
    assert analytic_solutions(robot, T)
    with pytest.raises(CompilationFailed, match="it lies"):
        analytic_solutions(robot, T, backend="compiled")


def test_the_library_refuses_bad_targets_before_reading_anything():
    lib = compiled_module.library()
    assert compiled_module.verify_library(lib) == ""
