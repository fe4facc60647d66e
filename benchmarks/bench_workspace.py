"""Workspace sampling throughput and memory: 10 M configurations into a 2 cm voxel map.

For the PUMA 560 (built-in D-H arm) and example-robot-data's Panda (fingers locked, tool frame
``panda_hand_tcp``), one core:

* ``voxel map``: :func:`manip.workspace.compute_workspace` with its defaults (manipulability per
  voxel, joint-limit margin, convergence table with the r/2 grid, hull) on 10 M configurations
  at 2 cm; the target is at most 10 s each. Peak memory is measured in a second, identical run
  under ``tracemalloc`` (numpy's buffers are traced; the target is < 1 GiB whatever the sample
  count), next to what storing the samples would take.
* ``occupancy only``: the same without manipulability and convergence (poses only).
* ``reachability index``: a 5 cm map with 100 equal-area approach-direction bins (and, with
  ``--so3``, 1000 SO(3) bins) on ``--reach-samples`` configurations (default 100 M; poses only,
  manipulability off, since the index needs none); the target is at most 60 s. The mean index
  and the dexterous volume after N/16 … N samples show how far the map has converged.
* ``python loop``: the plain alternative, a Python loop over ``pinocchio.forwardKinematics`` +
  ``updateFramePlacement`` that bins each tool position into a dict of voxel counts, on
  ``--loop-samples`` configurations (default 100 000); the occupancy-only run is its
  like-for-like comparison. A second loop also computes what the voxel map does per sample
  (``computeFrameJacobian`` and ``√det(J Jᵀ)``), on a fifth of the count.

* ``volumes`` (``--volumes`` runs only this part): the spherical shell of a spherical RRP arm
  (full θ1, θ2, a prismatic stroke 0.2 … 0.5 m: 4/3 π (0.5³ − 0.2³) = 0.4901 m³) at 1 cm and the
  annulus of the planar 2R arm (π((l1 + l2)² − (l1 − l2)²) = 1.508 m²) at 5 mm, against their
  closed forms, at sample counts doubling from a sparse start: before (the plain estimate,
  occupied − ½ boundary cells, with its old error bar, 0.15 (2-D: 0.25) × boundary cells ×
  cell) and after (:func:`manip.workspace.estimate.estimate_volume` and its error bar, the
  N/2 → N change included), both from the same runs. Then the time to converge to 1 %: after,
  ``compute_workspace(tolerance=0.01)`` (least of three runs); before, the first doubling at
  which the plain estimate changed by ≤ 1 %, timed as a fixed run at that count.

Times are ``time.perf_counter`` wall-clock, after a warm-up run that compiles the batch
kernels. Thread pools are limited to one thread and the process is pinned to one CPU; the
OpenBLAS variables are removed as in ``bench_fk.py``.

Run: ``python benchmarks/bench_workspace.py [--quick] [--so3] [--no-memory] [--volumes]``.
"""

from __future__ import annotations

import os
import sys

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"
_OPENBLAS_REMOVED = []
if "--keep-openblas-env" not in sys.argv:
    for _var in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE"):
        if _var in os.environ:
            _OPENBLAS_REMOVED.append(f"{_var}={os.environ.pop(_var)}")

import argparse  # noqa: E402
import math  # noqa: E402
import platform  # noqa: E402
import resource  # noqa: E402
import time  # noqa: E402
import tracemalloc  # noqa: E402
from typing import Any  # noqa: E402

import numpy as np  # noqa: E402
import pinocchio as pin  # noqa: E402

import manip.kinematics.batch as bf  # noqa: E402
from manip.model.load import load  # noqa: E402
from manip.model.robot import Robot  # noqa: E402
from manip.workspace import WorkspaceResult, compute_workspace, sample_configurations  # noqa: E402

ROBOTS = ("puma560", "erd:panda")


def cpu_name() -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def rss_mib() -> float:
    """Peak resident set size of the process so far [MiB] (Linux reports KiB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def timed(fn: Any) -> tuple[Any, float]:
    start = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - start


def traced_peak(fn: Any) -> tuple[Any, float]:
    """``fn()`` under tracemalloc; its peak traced allocation [MiB]."""
    tracemalloc.start()
    try:
        out = fn()
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    return out, peak / 2**20


def python_loop(robot: Robot, n: int, resolution: float) -> tuple[int, float]:
    """Occupied voxels and seconds of the plain loop: Pinocchio FK per configuration, then the
    tool position binned into a dict of voxel counts."""
    Q = np.vstack(list(sample_configurations(robot, n, seed=0)))
    model, data, fid = robot.model, robot.model.createData(), robot.frame_id()
    counts: dict[tuple[int, int, int], int] = {}
    start = time.perf_counter()
    for q in Q:
        pin.forwardKinematics(model, data, q)
        p = pin.updateFramePlacement(model, data, fid).translation
        key = (
            math.floor(p[0] / resolution),
            math.floor(p[1] / resolution),
            math.floor(p[2] / resolution),
        )
        counts[key] = counts.get(key, 0) + 1
    return len(counts), time.perf_counter() - start


def python_loop_jacobian(robot: Robot, n: int, resolution: float) -> tuple[int, float]:
    """The same loop with what the voxel map also computes per sample: the Jacobian and its
    manipulability ``√det(J Jᵀ)`` (summed per voxel)."""
    Q = np.vstack(list(sample_configurations(robot, n, seed=0)))
    model, data, fid = robot.model, robot.model.createData(), robot.frame_id()
    frame = pin.LOCAL_WORLD_ALIGNED
    sums: dict[tuple[int, int, int], float] = {}
    start = time.perf_counter()
    for q in Q:
        J = pin.computeFrameJacobian(model, data, q, fid, frame)
        p = pin.updateFramePlacement(model, data, fid).translation
        w = math.sqrt(max(np.linalg.det(J @ J.T), 0.0))
        key = (
            math.floor(p[0] / resolution),
            math.floor(p[1] / resolution),
            math.floor(p[2] / resolution),
        )
        sums[key] = sums.get(key, 0.0) + w
    return len(sums), time.perf_counter() - start


def stored_mib(robot: Robot, n: int, jacobians: bool) -> float:
    """What keeping every configuration, pose (and Jacobian) would take [MiB]."""
    per = robot.nq + 16 + (6 * robot.nv if jacobians else 0)
    return n * per * 8 / 2**20


def verdict(seconds: float, limit: float) -> str:
    return f"{'ok' if seconds <= limit else 'OVER'} (≤ {limit:g} s)"


def bench_robot(name: str, args: argparse.Namespace) -> dict[str, float]:
    robot = load(name)
    n, r = args.samples, 0.02
    compute_workspace(robot, samples=20_000, progress=False)  # compile and load the kernels
    compute_workspace(robot, samples=20_000, progress=False, manipulability=False)
    print(f"\n{name} (nq = {robot.nq}, frame {robot.tool_frame!r})")

    res, seconds = timed(lambda: compute_workspace(robot, samples=n, resolution=r, progress=False))
    rate = n / seconds
    print(
        f"  voxel map, {n:,} configurations at {r * 100:g} cm: {seconds:6.2f} s "
        f"({rate / 1e6:.2f} M/s)  {verdict(seconds, 10.0)}"
    )
    print("    stages [s]: " + ", ".join(f"{k} {v:.2f}" for k, v in res.timing.items()))
    describe(res)
    if args.memory:
        _, peak = traced_peak(
            lambda: compute_workspace(robot, samples=n, resolution=r, progress=False)
        )
        print(
            f"    peak traced memory {peak:.0f} MiB (storing the samples with their poses and "
            f"Jacobians: {stored_mib(robot, n, True):,.0f} MiB); process peak RSS "
            f"{rss_mib():.0f} MiB"
        )

    occ, occ_s = timed(
        lambda: compute_workspace(
            robot,
            samples=n,
            resolution=r,
            manipulability=False,
            convergence=False,
            progress=False,
        )
    )
    print(
        f"  occupancy only (poses, no manipulability or convergence): {occ_s:6.2f} s "
        f"({n / occ_s / 1e6:.2f} M/s), volume {occ.volume:.4f} m³"
    )

    cells, loop_s = python_loop(robot, args.loop_samples, r)
    loop_rate = args.loop_samples / loop_s
    print(
        f"  python loop over Pinocchio FK, {args.loop_samples:,} configurations: "
        f"{loop_s:.2f} s ({loop_rate / 1e6:.3f} M/s, {cells:,} voxels): "
        f"voxel map {rate / loop_rate:.1f}× faster, occupancy only "
        f"{n / occ_s / loop_rate:.1f}× faster"
    )

    m_loop = max(1, args.loop_samples // 5)
    _, jac_s = python_loop_jacobian(robot, m_loop, r)
    jac_rate = m_loop / jac_s
    print(
        f"  python loop with the Jacobian and manipulability, {m_loop:,} configurations: "
        f"{jac_s:.2f} s ({jac_rate / 1e6:.3f} M/s): voxel map {rate / jac_rate:.1f}× faster"
    )

    modes = [("approach", 100)] + ([("so3", 1000)] if args.so3 else [])
    for mode, bins in modes:
        m = args.reach_samples
        reach, reach_s = timed(
            lambda mode=mode, bins=bins, m=m: compute_workspace(
                robot,
                samples=m,
                resolution=0.05,
                orientation_bins=bins,
                orientation_mode=mode,
                manipulability=False,
                progress=False,
            )
        )
        print(
            f"  reachability index, 5 cm, {reach.orientation_bins} {mode} bins, {m:,} "
            f"configurations: {reach_s:6.2f} s  {verdict(reach_s, 60.0)}"
        )
        print(f"    bins: {reach.orientation}")
        rows = reach.convergence.by_samples if reach.convergence else []
        trail = ", ".join(
            f"{row.samples / 1e6:g} M: {row.mean_index:.3f} / {row.dexterous * 0.05**3:.3f} m³"
            for row in rows
            if row.mean_index is not None and row.dexterous is not None
        )
        print(f"    mean index / dexterous volume after N/16 … N samples: {trail}")
    return {"map": seconds, "occupancy": occ_s, "loop_rate": loop_rate}


def describe(res: WorkspaceResult) -> None:
    conv = res.convergence
    print(
        f"    volume {res.volume:.4f} m³ (occupied cells {res.volume_occupied:.4f}), hull "
        f"{res.hull_volume:.4f} m³, reach {res.min_reach:.3f} … {res.max_reach:.3f} m, "
        f"height {res.extents['z_min']:.3f} … {res.extents['z_max']:.3f} m"
    )
    if conv is not None:
        by_n = ", ".join(f"{row.volume:.3f}" for row in conv.by_samples)
        by_r = ", ".join(
            f"{row.resolution * 100:g} cm {row.volume:.3f}" for row in conv.by_resolution
        )
        print(
            f"    convergence: N/16 … N: {by_n} m³ (last change {conv.samples_change:+.2%}); "
            f"{by_r} m³"
        )


def analytic_arms() -> list[tuple[str, Robot, float, float, int, int]]:
    """``(name, robot, exact, resolution, first samples, last samples)`` of the volume cases."""
    from manip.description.dh import DHLink, DHTable

    r1, r2 = 0.2, 0.5
    shell = DHTable(
        links=(
            DHLink("revolute"),
            DHLink("revolute", alpha=-math.pi / 2),
            DHLink("prismatic", alpha=math.pi / 2, lower=r1, upper=r2),
        ),
        name="spherical_rrp",
    )
    l1, l2 = 0.4, 0.3  # the catalog's planar2r
    return [
        ("shell", load(shell), 4 / 3 * math.pi * (r2**3 - r1**3), 0.01, 187_500, 12_000_000),
        ("annulus", load("planar2r"), math.pi * ((l1 + l2) ** 2 - (l1 - l2) ** 2), 0.005,
         12_500, 1_600_000),
    ]


def _mark(value: float, bar: float, exact: float) -> str:
    """An estimate with its bar, its relative error and whether the bar holds the truth."""
    inside = "in" if abs(value - exact) <= bar else "OUT"
    return f"{value:.4f} ± {bar:.4f} ({(value - exact) / exact:+6.1%}, {inside:>3})"


def _least_time(repeats: int, robot: Robot, **options: Any) -> tuple[WorkspaceResult, float]:
    """The result and the least wall-clock time of ``repeats`` identical runs."""
    best, result = math.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        result = compute_workspace(robot, manipulability=False, progress=False, **options)
        best = min(best, time.perf_counter() - start)
    assert result is not None
    return result, best


def bench_volume_case(
    name: str, robot: Robot, exact: float, r: float, first: int, last: int
) -> None:
    """One closed-form case: the estimates at doubling sample counts, then the time to 1 %."""
    compute_workspace(robot, samples=20_000, resolution=r, progress=False)  # warm-up
    unit = "m²" if name == "annulus" else "m³"
    factor = 0.25 if name == "annulus" else 0.15
    run, _ = _least_time(
        1, robot, samples=first, resolution=r, tolerance=1e-9, max_samples=last
    )
    rows = run.convergence.by_samples if run.convergence else []
    cell = r**run.grid.dim
    print(f"  {name}, {r * 100:g} cm cells, exact {exact:.4f} {unit}")
    print("    samples      before: estimate ± bar (error)     after: estimate ± bar (error)")
    plain_converged = None
    for prev, row in zip(rows, rows[1:]):
        plain = row.occupancy or 0.0
        change = abs(plain - (prev.occupancy or 0.0)) / max(plain, 1e-300)
        if row.samples >= first and plain_converged is None and change <= 0.01:
            plain_converged = (row.samples, plain)
        if row.samples < first:
            continue
        old_bar = factor * row.boundary * cell
        new_bar = (row.error or 0.0) + abs(row.volume - prev.volume)
        print(
            f"    {row.samples:>10,}   {_mark(plain, old_bar, exact)}   "
            f"{_mark(row.volume, new_bar, exact)}"
        )
    res, seconds = _least_time(
        3, robot, samples=first, resolution=r, tolerance=0.01, max_samples=64 * last
    )
    inside = "in" if abs(res.measure - exact) <= res.volume_error else "OUT"
    print(
        f"    after: tolerance 1 % from {first:,}: {res.stopped_by} at {res.samples:,} "
        f"samples in {seconds:.2f} s (least of 3; estimates "
        f"{res.timing.get('estimate', 0.0):.2f} s of it), {res.measure:.4f} ± "
        f"{res.volume_error:.4f} {unit} ({(res.measure - exact) / exact:+.2%}, truth {inside})"
    )
    if plain_converged is None:
        print(f"    before: the plain estimate never changed by ≤ 1 % up to {last:,} samples")
        return
    n, value = plain_converged
    _, seconds = _least_time(3, robot, samples=n, resolution=r)
    print(
        f"    before: the plain estimate first changed by ≤ 1 % at {n:,} samples "
        f"({seconds:.2f} s as a fixed run, least of 3): {value:.4f} {unit} "
        f"({(value - exact) / exact:+.2%})"
    )


def bench_volumes(args: argparse.Namespace) -> None:
    """Accuracy of the volume (area) estimate against closed forms, before and after the
    correction for under-sampling, and the time to converge to 1 %."""
    print("\nvolume estimates against closed forms (before: the plain occupancy estimate)")
    for name, robot, exact, r, first, last in analytic_arms():
        if args.quick:
            last = max(first * 8, last // 8)
        bench_volume_case(name, robot, exact, r, first, last)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="1 M map, 5 M reachability samples")
    parser.add_argument("--samples", type=int, default=None, help="map samples (default 10 M)")
    parser.add_argument(
        "--reach-samples", type=int, default=None, help="reachability samples (default 100 M)"
    )
    parser.add_argument("--loop-samples", type=int, default=100_000, help="Python loop samples")
    parser.add_argument("--so3", action="store_true", help="also a 1000-bin SO(3) index")
    parser.add_argument("--no-memory", dest="memory", action="store_false", help="skip tracemalloc")
    parser.add_argument("--keep-openblas-env", action="store_true", help="see bench_fk.py")
    parser.add_argument(
        "--volumes", action="store_true", help="only the volume accuracy against closed forms"
    )
    args = parser.parse_args(argv)
    args.samples = args.samples or (1_000_000 if args.quick else 10_000_000)
    args.reach_samples = args.reach_samples or (5_000_000 if args.quick else 100_000_000)
    if args.quick:
        args.loop_samples = min(args.loop_samples, 20_000)

    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    cc = bf.find_compiler()
    print("workspace sampling, one core")
    print(
        f"  {cpu_name()}; Python {platform.python_version()}, numpy {np.__version__}, "
        f"pin {pin.__version__}, compiler {' '.join(cc) if cc else 'none (numpy backend)'}"
    )
    if _OPENBLAS_REMOVED:
        print(f"  removed from the environment: {', '.join(_OPENBLAS_REMOVED)}")
    if not args.volumes:
        for name in ROBOTS:
            bench_robot(name, args)
    bench_volumes(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
