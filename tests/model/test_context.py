"""A Robot is immutable and picklable after every analysis; threads never share scratch data."""

from __future__ import annotations

import dataclasses
import pickle
import subprocess
import sys
import textwrap
import threading

import numpy as np
import pytest

import manip

#: Each analysis as source text run on ``robot`` (also in the subprocess), returning an array.
ANALYSES = {
    "fk": "manip.fk(robot, robot.configuration('qn'))",
    "fk_batch": "manip.fk_batch(robot, Q)",
    "jacobian_batch": "manip.jacobian_batch(robot, Q)[1]",
    "ik_fast": "ik.solve(robot, manip.fk(robot, robot.configuration('qn')), "
    "q0=robot.configuration('qn')).q",
    "ik_analytic": "np.sort(np.ravel(ik.solve_all(robot, manip.fk(robot, "
    "robot.configuration('qn')), method='analytic').solutions))",
    "singularity_map": "singularity.singularity_map(robot, (1, 2), resolution=12)"
    ".values['sigma_min']",
    "workspace": "np.array([workspace.compute_workspace(robot, samples=20000, seed=1, "
    "convergence=False, progress=False).volume])",
    "mirror": "np.array(symbolic.mirror(robot).fk_function()(robot.configuration('qn')))",
    "time_optimal": "np.array([trajectory.time_optimal(trajectory.quintic(np.zeros(6), "
    "robot.configuration('qn'), 1.0), trajectory.Limits.from_robot(robot, velocity=1.0, "
    "acceleration=2.0)).duration])",
}

PRELUDE = """
import numpy as np
import manip
from manip import ik, singularity, symbolic, trajectory, workspace
Q = np.random.default_rng(0).uniform(-1, 1, (50, 6))
"""


def _run(name: str, robot: manip.Robot) -> np.ndarray:
    scope: dict = {"robot": robot}
    exec(PRELUDE, scope)  # noqa: S102 - the test's own source text
    return np.asarray(eval(ANALYSES[name], scope), dtype=float)  # noqa: S307


@pytest.mark.slow
def test_robot_pickles_after_every_analysis_and_works_in_another_process(tmp_path):
    robot = manip.load("puma560")
    expected, blobs = {}, {}
    for name in ANALYSES:
        try:
            expected[name] = _run(name, robot)
        except AttributeError as exc:  # an API name this test guessed wrong: say which
            pytest.fail(f"{name}: {exc}")
        blobs[name] = pickle.dumps(robot)  # after the analysis filled the robot's caches
    (tmp_path / "robots.pkl").write_bytes(pickle.dumps(blobs))
    script = textwrap.dedent(
        f"""
        import pickle, sys
        import numpy as np
        sys.path.insert(0, {str(tmp_path)!r})
        from runner import run
        blobs = pickle.load(open({str(tmp_path / "robots.pkl")!r}, "rb"))
        out = {{name: run(name, pickle.loads(blob)) for name, blob in blobs.items()}}
        pickle.dump(out, open({str(tmp_path / "out.pkl")!r}, "wb"))
        """
    )
    (tmp_path / "runner.py").write_text(
        "import numpy as np\n"
        f"ANALYSES = {ANALYSES!r}\nPRELUDE = {PRELUDE!r}\n"
        "def run(name, robot):\n"
        "    scope = {'robot': robot}\n"
        "    exec(PRELUDE, scope)\n"
        "    return np.asarray(eval(ANALYSES[name], scope), dtype=float)\n"
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-2000:]
    again = pickle.loads((tmp_path / "out.pkl").read_bytes())
    for name, value in expected.items():
        np.testing.assert_allclose(again[name], value, rtol=1e-12, atol=1e-12, err_msg=name)


def test_robot_is_immutable(puma):
    with pytest.raises(dataclasses.FrozenInstanceError):
        puma.name = "other"  # type: ignore[misc]
    with pytest.raises(ValueError, match="read-only"):
        puma.configurations["qn"][0] = 1.0
    other = dataclasses.replace(puma, tool_frame="link3")
    assert other.tool_frame == "link3" and puma.tool_frame == "tool"


def test_threads_sharing_a_robot_agree_with_one_thread(puma):
    rng = np.random.default_rng(7)
    Q = rng.uniform(puma.lower, puma.upper, (1500, 6))
    reference = [(manip.fk(puma, q), manip.jacobian(puma, q)) for q in Q]
    mismatches = []

    def work(offset: int) -> None:
        for k in range(len(Q)):
            i = (k + 397 * offset) % len(Q)
            T, J = manip.fk(puma, Q[i]), manip.jacobian(puma, Q[i])
            if not (np.array_equal(T, reference[i][0]) and np.array_equal(J, reference[i][1])):
                mismatches.append(i)

    threads = [threading.Thread(target=work, args=(t,)) for t in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert mismatches == []


def test_kernel_cache_builds_each_entry_once_under_threads():
    from manip.model.context import CacheSlot, KernelCache

    slot: CacheSlot[list[int]] = CacheSlot("tests.context.once")
    cache = KernelCache()
    builds = []
    barrier = threading.Barrier(8)

    def build() -> list[int]:
        builds.append(1)
        return [len(builds)]

    def worker(out: list) -> None:
        barrier.wait()
        out.append(cache.get_or_build(slot(3, "aligned"), build))

    results: list = []
    threads = [threading.Thread(target=worker, args=(results,)) for _ in range(8)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert len(builds) == 1
    assert all(r is results[0] for r in results)
    assert slot(3, "aligned") in cache and slot(4, "aligned") not in cache
    assert cache.get(slot(4, "aligned")) is None
    assert cache.slots() == {"tests.context.once": 1}


def test_kernel_cache_slots_are_unique_and_cleared_by_slot():
    from manip.model.context import CacheSlot, KernelCache

    a: CacheSlot[int] = CacheSlot("tests.context.a")
    b: CacheSlot[int] = CacheSlot("tests.context.b")
    with pytest.raises(ValueError, match="declared twice"):
        CacheSlot("tests.context.a")
    cache = KernelCache()
    cache.put(a(1), 10)
    cache.put(a(2), 20)
    cache.put(b(1), 30)
    assert a(1) != b(1)  # same parts, other slot: another entry
    assert cache.get(a(1)) == 10 and cache.get(b(1)) == 30
    cache.clear(a)
    assert cache.slots() == {"tests.context.b": 1}
    cache.discard(b(1))
    assert len(cache) == 0
    assert len(pickle.loads(pickle.dumps(cache))) == 0
