"""IK benchmark: manip's fast solver against the Robotics Toolbox's C++ ``ik_LM`` at the same
tolerance, on the same arms and the same targets.

Protocol: for each arm, N configurations drawn uniformly inside the joint limits (seeded),
targets = their 6-D tool poses, tolerance 1e-6 m and 1e-6 rad. The toolbox solves the same
URDF (its geometry stripped: only the kinematics is read), so both solve the same model and
the same targets, and every answer is put through Pinocchio's FK of manip's model: a *false
success* is a reported success whose pose error by Pinocchio exceeds 1e-6 m or 1e-6 rad, or
that lies outside the joint limits. The toolbox's ``tol`` bounds E = ½‖e‖² (its default 1e-6
means ‖e‖ ≈ 1.4 mm / mrad): 1e-6 m / 1e-6 rad is ``tol=5e-13`` (``ilimit=30``, ``slimit=100``,
``joint_limits=True``, its defaults otherwise). Times are wall-clock per target on one core;
each statistic (median, p95 over the targets) is the least of ``--runs`` runs (noise only
adds time). Batch IK: 10 000 random reachable Panda and UR5 targets through
:func:`manip.ik.solve_batch`, the least of the runs. ``--more`` adds manip's CasADi and analytic
solvers, the toolbox's Python ``ikine_LM`` and ikpy. A peer that is not installed is skipped
with a message.

Run: ``taskset -c 1 python benchmarks/bench_ik.py [--quick] [--n N] [--runs R] [--more]``.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
import warnings
import xml.etree.ElementTree as ET

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")
if "--keep-openblas-env" not in sys.argv:  # see bench_fk.py
    os.environ.pop("OPENBLAS_CORETYPE", None)
    os.environ.pop("OPENBLAS_L2_SIZE", None)

import numpy as np  # noqa: E402
import pinocchio as pin  # noqa: E402

import manip  # noqa: E402
from manip import ik  # noqa: E402
from manip.kinematics import fk_batch  # noqa: E402

TOL = 1e-6
#: The toolbox's ``tol`` bounds E = ½‖e‖²: ‖e‖ ≤ 1e-6 is E ≤ 5e-13.
RTB_TOL = 0.5 * TOL**2
ROBOTS = ("erd:ur5", "erd:panda", "puma560")
BATCH_ROBOTS = ("erd:panda", "erd:ur5")


def pin_one_core() -> None:
    try:
        os.sched_setaffinity(0, {max(os.sched_getaffinity(0))})
    except (AttributeError, OSError):
        pass


class Checker:
    """Pinocchio's FK of manip's model: the independent check of every reported success."""

    def __init__(self, robot: manip.Robot) -> None:
        self.robot = robot
        self.model = robot.model
        self.data = robot.model.createData()
        self.fid = robot.frame_id()

    def errors(self, q: np.ndarray, T: np.ndarray) -> tuple[float, float]:
        pin.forwardKinematics(self.model, self.data, q)
        M = pin.updateFramePlacement(self.model, self.data, self.fid)
        dp = float(np.linalg.norm(M.translation - T[:3, 3]))
        dr = float(np.linalg.norm(pin.log3(T[:3, :3].T @ M.rotation)))
        return dp, dr

    def false_success(self, q: np.ndarray, T: np.ndarray) -> bool:
        """A reported success that misses the tolerance or leaves the limits."""
        q = np.asarray(q, dtype=float)
        dp, dr = self.errors(q, T)
        inside = bool(np.all(q >= self.robot.lower - 1e-9) and np.all(q <= self.robot.upper + 1e-9))
        return not (dp <= TOL and dr <= TOL and inside)


class Row:
    """One method's figures on one arm: counts over all runs, the least median and p95."""

    def __init__(self, method: str) -> None:
        self.method = method
        self.attempts = self.successes = self.false = 0
        self.medians: list[float] = []
        self.p95s: list[float] = []

    def add_run(self, times: list[float], ok: list[bool], false: int) -> None:
        t = np.array(times) * 1e3
        self.medians.append(float(np.median(t)))
        self.p95s.append(float(np.percentile(t, 95)))
        self.attempts += len(ok)
        self.successes += int(sum(ok))
        self.false += false

    @property
    def median(self) -> float:
        return min(self.medians)

    @property
    def p95(self) -> float:
        return min(self.p95s)

    def line(self) -> str:
        rate = 100.0 * self.successes / max(self.attempts, 1)
        return (
            f"  {self.method:<30} {self.successes:>6}/{self.attempts:<6} {rate:7.2f}% "
            f"{self.false:>6} {self.median:9.4f} ms {self.p95:9.4f} ms"
        )


def run_ours(row: Row, robot: manip.Robot, check: Checker, Ts: np.ndarray, solver: str) -> None:
    times, ok, false = [], [], 0
    for T in Ts:
        start = time.perf_counter()
        res = ik.solve(robot, T, solver=solver)
        times.append(time.perf_counter() - start)
        ok.append(bool(res.success))
        if res.success and check.false_success(res.q, T):
            false += 1
    row.add_run(times, ok, false)


def stripped_urdf(robot: manip.Robot) -> str:
    """The robot's URDF without visual and collision elements (the toolbox would try to resolve
    the meshes' packages), written to a temporary file."""
    if robot.urdf_path is not None:
        with open(robot.urdf_path, encoding="utf-8") as handle:
            text = handle.read()
    else:
        text = robot.urdf
    root = ET.fromstring(text)
    for link in root.iter("link"):
        for tag in ("visual", "collision"):
            for element in link.findall(tag):
                link.remove(element)
    handle = tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False, encoding="utf-8")
    handle.write(ET.tostring(root, encoding="unicode"))
    handle.close()
    return handle.name


def rtb_ets(robot: manip.Robot, Ts: np.ndarray):
    """The toolbox's ETS of the same URDF to the same tool frame, checked against our FK."""
    try:
        import roboticstoolbox as rtb
    except ImportError:
        print("  skipped: roboticstoolbox-python not installed (pip install -e .[bench])")
        return None
    path = stripped_urdf(robot)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            ets = rtb.Robot.URDF(path).ets(end=robot.tool_frame)
    except Exception as exc:  # noqa: BLE001 - a peer's URDF reader
        print(f"  skipped: roboticstoolbox cannot read the URDF ({type(exc).__name__}: {exc})")
        return None
    finally:
        os.unlink(path)
    q = np.random.default_rng(99).uniform(robot.lower, robot.upper, size=(5, robot.nq))
    gap = max(np.abs(ets.eval(x) - T).max() for x, T in zip(q, fk_batch(robot, q)))
    if ets.n != robot.nq or gap > 1e-9:
        print(f"  skipped: the toolbox's chain is not manip's ({ets.n} joints, FK gap {gap:.2g})")
        return None
    return ets


def run_rtb(row: Row, ets, check: Checker, Ts: np.ndarray, method: str, count: int) -> None:
    times, ok, false = [], [], 0
    for T in Ts[:count]:
        start = time.perf_counter()
        if method == "ik_LM":
            sol = ets.ik_LM(T, ilimit=30, slimit=100, tol=RTB_TOL, joint_limits=True)
        else:
            sol = ets.ikine_LM(T, ilimit=30, slimit=100, tol=RTB_TOL, joint_limits=True)
        times.append(time.perf_counter() - start)
        success = bool(sol.success)
        ok.append(success)
        if success and check.false_success(np.asarray(sol.q), T):
            false += 1
    row.add_run(times, ok, false)


def run_ikpy(row: Row, robot: manip.Robot, check: Checker, Ts: np.ndarray, count: int) -> bool:
    try:
        import ikpy.chain
    except ImportError:
        print("  skipped: ikpy not installed (pip install -e .[bench])")
        return False
    path = stripped_urdf(robot)
    base = robot.model.frames[robot.frame_id("universe") + 1].name
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            chain = ikpy.chain.Chain.from_urdf_file(path, base_elements=[base])
        except Exception as exc:  # noqa: BLE001 - a peer's parser
            print(f"  skipped: ikpy cannot read the URDF ({type(exc).__name__})")
            return False
        finally:
            os.unlink(path)
    active = [robot.model.existJointName(link.name) for link in chain.links]
    if sum(active) != robot.nq or chain.links[-1].name != robot.tool_frame:
        tip = chain.links[-1].name
        print(f"  skipped: ikpy's chain is not manip's ({sum(active)} joints to {tip})")
        return False
    chain.active_links_mask = np.array(active)
    times, ok, false = [], [], 0
    for T in Ts[:count]:
        start = time.perf_counter()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            sol = chain.inverse_kinematics(T[:3, 3], T[:3, :3], orientation_mode="all")
        times.append(time.perf_counter() - start)
        q = np.asarray(sol)[np.array(active)]
        success = not check.false_success(q, T)  # ikpy reports no flag: success is the check
        ok.append(success)
    row.add_run(times, ok, false)
    return True


def batch(name: str, n: int, seed: int, runs: int, chunk: int = 1000) -> str:
    """The batch rate two ways: one call of all ``n`` targets (least of the runs), and calls of
    ``chunk`` targets (each chunk's least of the runs, summed): a call of ≈ 40 ms is cut by the
    neighbours' time slices on a shared core far less often than one of ≈ 0.4 s."""
    robot = manip.load(name)
    check = Checker(robot)
    rng = np.random.default_rng(seed + 1)
    Ts = fk_batch(robot, rng.uniform(robot.lower, robot.upper, size=(n, robot.nq)))
    ik.solve_batch(robot, Ts[:10])  # compile / load the kernel
    best, results = float("inf"), []
    for _ in range(runs):
        start = time.perf_counter()
        results = ik.solve_batch(robot, Ts)
        best = min(best, time.perf_counter() - start)
    chunks = [Ts[i : i + chunk] for i in range(0, n, chunk)]
    least = np.full(len(chunks), np.inf)
    for _ in range(runs):
        for i, part in enumerate(chunks):
            start = time.perf_counter()
            ik.solve_batch(robot, part)
            least[i] = min(least[i], time.perf_counter() - start)
    solved = sum(r.success for r in results)
    false = sum(1 for r, T in zip(results, Ts) if r.success and check.false_success(r.q, T))
    return (
        f"  {name:<10} {n:,} targets: one call {best:.3f} s = {n / best:>7,.0f} targets/s; "
        f"in calls of {chunk:,}: {n / least.sum():>7,.0f} targets/s; {solved:,} solved "
        f"({100 * solved / n:.2f} %), {false} false successes"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="200 targets, 2 000 batch targets")
    parser.add_argument("--n", type=int, default=1000, help="targets per arm")
    parser.add_argument("--runs", type=int, default=3, help="timed runs (the least is kept)")
    parser.add_argument("--batch", type=int, default=10_000, help="targets per batch")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--more", action="store_true", help="CasADi, analytic, ikine_LM, ikpy")
    parser.add_argument("--keep-openblas-env", action="store_true")
    args = parser.parse_args()
    n = 200 if args.quick else args.n
    n_batch = 2_000 if args.quick else args.batch
    pin_one_core()
    print(
        f"IK benchmark: {n} random reachable poses per arm, tolerance {TOL:g} m and {TOL:g} rad "
        f"(Robotics Toolbox ik_LM: tol={RTB_TOL:g}, which bounds ½‖e‖²), one core, "
        f"least of {args.runs} runs; false success = reported success that Pinocchio's FK "
        f"puts beyond {TOL:g} m / rad or outside the limits"
    )
    for name in ROBOTS:
        robot = manip.load(name)
        check = Checker(robot)
        rng = np.random.default_rng(args.seed)
        Ts = fk_batch(robot, rng.uniform(robot.lower, robot.upper, size=(n, robot.nq)))
        ik.solve(robot, Ts[0])  # compile / load the kernel
        print(f"\n{name} (tool frame {robot.tool_frame!r}, {robot.nq} joints)")
        ours = Row("manip ik.solve (fast)")
        extra = [Row("manip casadi (IPOPT)")] if args.more else []
        if args.more and name == "puma560":
            extra.append(Row("manip analytic"))
        ets = rtb_ets(robot, Ts)
        peer = Row("rtb ik_LM (C++)") if ets is not None else None
        python_peer = Row("rtb ikine_LM (Python)") if ets is not None and args.more else None
        ikpy_row = Row("ikpy") if args.more else None
        for run in range(args.runs):
            run_ours(ours, robot, check, Ts, "fast")
            if peer is not None:
                run_rtb(peer, ets, check, Ts, "ik_LM", n)
            if run == 0:  # the slow ones once
                for row, solver in zip(extra, ("casadi", "analytic")):
                    run_ours(row, robot, check, Ts[: min(n, 200)], solver)
                if python_peer is not None:
                    run_rtb(python_peer, ets, check, Ts, "ikine_LM", min(n, 100))
                if ikpy_row is not None and not run_ikpy(ikpy_row, robot, check, Ts, min(n, 50)):
                    ikpy_row = None
        rows = [ours, *([peer] if peer else []), *extra]
        rows += [r for r in (python_peer, ikpy_row) if r is not None and r.attempts]
        print(f"  {'method':<30} {'success':>13} {'':>8} {'false':>6} {'median':>12} {'p95':>12}")
        for row in rows:
            print(row.line())
        if peer is not None:
            print(
                f"  ours / rtb ik_LM: median {ours.median / peer.median:.2f}, "
                f"p95 {ours.p95 / peer.p95:.2f}"
            )
    print(f"\nbatch IK (manip.ik.solve_batch), least of {args.runs} runs:")
    for name in BATCH_ROBOTS:
        print(batch(name, n_batch, args.seed, args.runs))
    closed_forms(quick=args.quick, runs=args.runs, seed=args.seed)  # closed-form IK section


# ================================================ closed-form IK (issue 12, item 2): one section
# One function: manip.ik.analytic (one target, N targets, compiled and numpy)
# against the scalar branch-by-branch reference (the form before the kernel) and the Robotics
# Toolbox's closed form for the PUMA 560 (`ikine_a`, one branch per call), in the same run.
def closed_forms(quick: bool = False, runs: int = 3, seed: int = 0) -> None:
    """Closed-form IK: per-target and batch times of ours, the reference's, the toolbox's."""
    from manip.ik.analytic import analytic_solutions, analytic_solutions_batch
    from manip.ik.analytic.reference import reference_solutions

    n = 200 if quick else 1000
    few = min(n, 200)

    def least(fn, items, repeat: int = 1) -> float:
        """Median over the items of the least of ``repeat × runs`` times [s] (noise only adds
        time)."""
        best = np.full(len(items), np.inf)
        for _ in range(max(runs, 1) * repeat):
            for i, item in enumerate(items):
                start = time.perf_counter()
                fn(item)
                best[i] = min(best[i], time.perf_counter() - start)
        return float(np.median(best))

    print(
        f"\nclosed-form IK (manip.ik.analytic), {n} random reachable poses per arm, "
        f"median over targets of the least of {runs} runs, one core"
    )
    header = (
        f"  {'arm':<14} {'solutions':>9} {'one target':>11} {'numpy':>9} {'batch':>9} "
        f"{'batch numpy':>11} {'reference':>10} {'ref/ours':>8}   (batch: per target, in calls "
        "of 100 targets)"
    )
    print(header)

    def row(name: str) -> str:
        robot = manip.load(name)
        rng = np.random.default_rng(seed + 12)
        Ts = fk_batch(robot, rng.uniform(robot.lower, robot.upper, size=(n, robot.nq)))
        analytic_solutions(robot, Ts[0])  # build, bind and check the kernel
        count = sum(len(analytic_solutions(robot, T, within_limits=False)) for T in Ts) / n

        def one(T: np.ndarray, backend: str = "auto") -> object:
            return analytic_solutions(robot, T, within_limits=False, backend=backend)

        def every(chunk: np.ndarray, backend: str) -> object:
            return analytic_solutions_batch(robot, chunk, within_limits=False, backend=backend)

        # Batches of 100 targets: a call of a few ms is rarely cut by the neighbours' time
        # slices on this shared machine, a call of 1 000 targets (≈ 10 ms) often is.
        chunks = [Ts[i : i + 100] for i in range(0, n, 100)]

        ours = least(one, Ts)
        numpy_one = least(lambda T: one(T, "numpy"), Ts[:few])
        many = least(lambda chunk: every(chunk, "auto"), chunks, repeat=2) / 100
        many_numpy = least(lambda chunk: every(chunk, "numpy"), chunks, repeat=2) / 100
        ref = least(lambda T: reference_solutions(robot, T, within_limits=False), Ts[:100])
        return (
            f"  {name:<14} {count:>9.2f} {ours * 1e3:>8.4f} ms {numpy_one * 1e3:>6.3f} ms "
            f"{many * 1e3:>6.4f} ms {many_numpy * 1e3:>8.4f} ms {ref * 1e3:>7.3f} ms "
            f"{ref / ours:>7.0f}x"
        )

    for name in ("puma560", "stanford", "planar2r", "planar3r", "abb_irb120", "kuka_kr6_r900"):
        print(row(name))
    # The eight PUMA 560 solutions of one pose: ours against the toolbox's ikine_a per branch.
    robot = manip.load("puma560")
    rng = np.random.default_rng(seed + 560)
    Ts = fk_batch(robot, rng.uniform(robot.lower, robot.upper, size=(few, 6)))
    eight = [T for T in Ts if len(analytic_solutions(robot, T, within_limits=False)) == 8]
    ours = least(lambda T: analytic_solutions(robot, T, within_limits=False), eight)
    print(
        f"\n  PUMA 560, all eight solutions of one pose ({len(eight)} poses): "
        f"manip {ours * 1e3:.4f} ms per pose = {ours / 8 * 1e6:.2f} µs per branch"
    )
    try:
        import roboticstoolbox as rtb
    except ImportError:
        print("  rtb ikine_a: skipped (roboticstoolbox-python not installed: pip install .[bench])")
        return
    puma = rtb.models.DH.Puma560()
    lo, hi = puma.qlim
    Q = rng.uniform(lo, hi, size=(few, 6))
    targets = [puma.fkine(q) for q in Q]
    configs = [s + e + w for s in "lr" for e in "ud" for w in "nf"]
    calls = [(T, c) for T in targets for c in configs]
    per_branch = least(lambda tc: puma.ikine_a(tc[0], tc[1]), calls)
    solved = [puma.ikine_a(T, c) for T, c in calls]
    good = sum(
        bool(s.success) and float(np.max(np.abs(puma.fkine(s.q).A - T.A))) <= 1e-9
        for s, (T, _) in zip(solved, calls)
    )
    print(
        f"  rtb ikine_a (its own PUMA 560 model, {len(calls)} calls, one branch each): "
        f"{per_branch * 1e3:.4f} ms per branch, {8 * per_branch * 1e3:.3f} ms for eight; "
        f"{100 * good / len(calls):.1f} % of branches solved with FK within 1e-9"
    )
    print(f"  rtb / manip per branch: {per_branch / (ours / 8):.0f}x")


# ============================================================ end of the closed-form IK section


if __name__ == "__main__":
    main()
