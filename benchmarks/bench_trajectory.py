"""Trajectory benchmark: time-optimal timing against TOPP-RA, and spline optimisation times.

(a) Time-optimal parameterisation. For each robot (the Panda of example-robot-data and the
PUMA 560), seeded random waypoints inside the joint limits (the middle 80 % of each range), one
cubic chord-length spline through them (:func:`manip.trajectory.timing.chord_length_path`).
Both solvers time *this same path* (TOPP-RA through a thin ``AbstractGeometricPath`` wrapper
that evaluates our spline) on *the same grid* (our grid's ``s`` values passed to TOPP-RA as
``gridpoints``), with the same velocity and acceleration limits (TOPP-RA's
``JointVelocityConstraint`` and ``JointAccelerationConstraint``, interpolation scheme, its
default for accelerations), and optionally torque limits (``JointTorqueConstraint`` with
``pinocchio.rnea`` as the inverse dynamics, interpolation scheme on both sides; limits 1.5 × the
path's peak gravity torque so that they bind). Timed: everything from the limits to a
trajectory object (ours: :func:`time_optimal` returning a ``TimeParameterized``; TOPP-RA:
building the constraints and ``TOPPRA``, then ``compute_trajectory`` with its
``ParametrizeConstAccel``), median of repeated runs on one core. TOPP-RA is skipped with a
message when it is not installed.

(b) Spline optimisation. 7-DOF Panda, 10 random waypoints (the middle 80 % of each range),
:func:`manip.trajectory.optimize.optimize_spline` with ``objective="time"`` and the Panda's
velocity limits (URDF) with Franka's published acceleration and jerk limits, no torque
limits; "cold" builds the NLP (cache cleared first), "warm" reuses it for new waypoints.

Run: ``python benchmarks/bench_trajectory.py [--quick] [--seeds N] [--variants]``.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")
if "--keep-openblas-env" not in sys.argv:  # see bench_fk.py
    os.environ.pop("OPENBLAS_CORETYPE", None)
    os.environ.pop("OPENBLAS_L2_SIZE", None)

import numpy as np  # noqa: E402
import pinocchio as pin  # noqa: E402

import manip  # noqa: E402
from manip.trajectory.base import Limits  # noqa: E402
from manip.trajectory.optimize import clear_cache, optimize_spline  # noqa: E402
from manip.trajectory.timing import chord_length_path, path_dynamics, time_optimal  # noqa: E402

#: Franka Emika's published joint acceleration [rad/s²] and jerk [rad/s³] limits.
PANDA_ACCELERATION = np.array([15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0])
PANDA_JERK = np.array([7500.0, 3750.0, 5000.0, 6250.0, 7500.0, 10000.0, 10000.0])
#: Limits chosen for the PUMA 560 (its URDF has none) [rad/s], [rad/s²].
PUMA_VELOCITY = np.array([2.0, 2.0, 2.5, 4.0, 4.0, 4.0])
PUMA_ACCELERATION = np.array([6.0, 6.0, 8.0, 12.0, 12.0, 12.0])

ROBOTS = ("erd:panda", "puma560")


def pin_one_core() -> None:
    try:
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    except (AttributeError, OSError):
        pass


def robot_limits(robot: manip.Robot) -> Limits:
    if robot.nv == 7:
        return Limits.from_robot(
            robot, acceleration=PANDA_ACCELERATION, jerk=PANDA_JERK, effort=np.inf
        )
    return Limits.from_robot(
        robot, velocity=PUMA_VELOCITY, acceleration=PUMA_ACCELERATION, effort=np.inf
    )


def random_waypoints(robot: manip.Robot, m: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    lo = np.maximum(robot.lower, -np.pi)
    hi = np.minimum(robot.upper, np.pi)
    return rng.uniform(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo), size=(m, robot.nv))


def median_time(repeats: int, fn, *args, **kwargs) -> tuple[float, object]:
    times = []
    out = None
    for _ in range(repeats):
        start = time.perf_counter()
        out = fn(*args, **kwargs)
        times.append(time.perf_counter() - start)
    return float(np.median(times)), out


def toppra_wrapper(path):
    import toppra as ta

    class Wrapped(ta.interpolator.AbstractGeometricPath):
        def __call__(self, ss, order=0):
            out = path.evaluate(ss, order)
            return out[0] if np.isscalar(ss) else out

        @property
        def dof(self):
            return path.dof

        @property
        def path_interval(self):
            return np.array([0.0, path.duration])

    return Wrapped()


def toppra_solve(path, grid, limits: Limits, robot=None, effort=None):
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    wrapped = toppra_wrapper(path)
    v, a = limits.velocity, limits.acceleration
    constraints = [
        constraint.JointVelocityConstraint(np.stack([-v, v], axis=1)),
        constraint.JointAccelerationConstraint(
            np.stack([-a, a], axis=1),
            discretization_scheme=constraint.DiscretizationType.Interpolation,
        ),
    ]
    if effort is not None:
        model, data = robot.model, robot.model.createData()

        def inv_dyn(q, qd, qdd):
            return pin.rnea(model, data, q, qd, qdd)

        constraints.append(
            constraint.JointTorqueConstraint(
                inv_dyn,
                np.stack([-effort, effort], axis=1),
                np.zeros(robot.nv),
                discretization_scheme=constraint.DiscretizationType.Interpolation,
            )
        )
    instance = algo.TOPPRA(
        constraints, wrapped, gridpoints=grid, parametrizer="ParametrizeConstAccel"
    )
    traj = instance.compute_trajectory()
    return None if traj is None else float(traj.duration)


def timing_rows(name: str, seeds: int, grids: tuple[int, ...], repeats: int, torque: bool):
    try:
        import toppra

        toppra.setup_logging("WARNING")
        have_toppra = True
    except ImportError:
        print("  skipped TOPP-RA: toppra not installed (pip install toppra)")
        have_toppra = False
    robot = manip.load(name)
    limits = robot_limits(robot)
    rows = []
    for N in grids:
        ratios, ours_t, numpy_t, peer_t, durations = [], [], [], [], []
        dense_t, slowdowns = [], []
        for seed in range(seeds):
            path = chord_length_path(random_waypoints(robot, 8, seed))
            lim, effort = limits, None
            if torque:
                s = np.linspace(0.0, path.duration, 400)
                gravity = np.abs(
                    path_dynamics(robot, path.position(s), path.velocity(s), path.acceleration(s))[
                        2
                    ]
                ).max(axis=0)
                effort = np.maximum(1.5 * gravity, 2.0)
                lim = Limits(
                    limits.lower,
                    limits.upper,
                    limits.velocity,
                    limits.acceleration,
                    limits.jerk,
                    effort,
                )
            rob = robot if torque else None
            time_optimal(path, lim, robot=rob, grid=N, strict=True)  # load the compiled passes
            # the same discretised problem as TOPP-RA: limits at the grid points only
            t_ours, ours = median_time(
                repeats, time_optimal, path, lim, robot=rob, grid=N, dense=False
            )
            t_np, _ = median_time(
                repeats, time_optimal, path, lim, robot=rob, grid=N, backend="numpy", dense=False
            )
            # our default: slowed down where needed so the limits hold between grid points
            t_dense, dense = median_time(repeats, time_optimal, path, lim, robot=rob, grid=N)
            dense_t.append(t_dense)
            slowdowns.append(dense.slowdown)
            ours_t.append(t_ours)
            numpy_t.append(t_np)
            durations.append(ours.duration)
            if have_toppra:
                t_peer, peer = median_time(repeats, toppra_solve, path, ours.s, lim, robot, effort)
                peer_t.append(t_peer)
                ratios.append(ours.duration / peer if peer else np.nan)
        rows.append(
            {
                "robot": name,
                "torque": torque,
                "N": N,
                "duration": float(np.mean(durations)),
                "ratio_mean": float(np.nanmean(ratios)) if ratios else np.nan,
                "ratio_worst": float(np.nanmax(np.abs(np.array(ratios) - 1))) if ratios else np.nan,
                "ours_ms": 1e3 * float(np.median(ours_t)),
                "numpy_ms": 1e3 * float(np.median(numpy_t)),
                "toppra_ms": 1e3 * float(np.median(peer_t)) if peer_t else np.nan,
                "dense_ms": 1e3 * float(np.median(dense_t)),
                "slowdown_worst": float(np.max(slowdowns)),
            }
        )
    return rows


def print_timing(rows) -> None:
    print(
        f"  {'robot':<10} {'torque':<6} {'N':>5} {'duration':>9} {'ours/TOPP-RA':>13} "
        f"{'worst |r−1|':>11} {'ours':>9} {'ours numpy':>11} {'TOPP-RA':>9} {'speed-up':>9}"
        f" {'dense':>9} {'slowdown':>9}"
    )
    for r in rows:
        speed = r["toppra_ms"] / r["ours_ms"] if np.isfinite(r["toppra_ms"]) else np.nan
        print(
            f"  {r['robot']:<10} {('yes' if r['torque'] else 'no'):<6} {r['N']:>5} "
            f"{r['duration']:8.3f}s {r['ratio_mean']:13.6f} {r['ratio_worst']:11.2e} "
            f"{r['ours_ms']:7.2f}ms {r['numpy_ms']:9.2f}ms {r['toppra_ms']:7.2f}ms {speed:8.1f}×"
            f" {r['dense_ms']:7.2f}ms {r['slowdown_worst']:9.5f}"
        )


def spline_rows(seeds: int, variants: bool):
    robot = manip.load("erd:panda")
    limits = robot_limits(robot)
    configs = [{"degree": 5, "segments": 4}]
    if variants:
        configs += [
            {"degree": 3, "segments": 4},
            {"degree": 5, "segments": 2},
            {"degree": 5, "segments": 6},
            {"degree": 5, "segments": 4, "times": "free"},
        ]
    rows = []
    for config in configs:
        cold, warm, durations, iterations, ok = [], [], [], [], 0
        for seed in range(seeds):
            W = random_waypoints(robot, 10, 100 + seed)
            clear_cache()
            first = optimize_spline(7, W, limits, **config)
            cold.append(first.compute_time)
            # warm: the cached NLP with new waypoints
            W2 = random_waypoints(robot, 10, 1000 + seed)
            second = optimize_spline(7, W2, limits, **config)
            assert not second.cold
            warm.append(second.compute_time)
            for r in (first, second):
                ok += r.success
                durations.append(r.duration)
                iterations.append(r.iterations)
        rows.append(
            {
                "config": ", ".join(f"{k}={v}" for k, v in config.items()),
                "success": f"{ok}/{2 * seeds}",
                "cold_ms": 1e3 * float(np.median(cold)),
                "cold_max_ms": 1e3 * float(np.max(cold)),
                "warm_ms": 1e3 * float(np.median(warm)),
                "warm_max_ms": 1e3 * float(np.max(warm)),
                "duration": float(np.median(durations)),
                "iterations": float(np.median(iterations)),
            }
        )
    return rows


def print_splines(rows) -> None:
    print(
        f"  {'configuration':<36} {'success':>8} {'cold median/max':>17} {'warm median/max':>17} "
        f"{'duration':>9} {'iters':>6}"
    )
    for r in rows:
        print(
            f"  {r['config']:<36} {r['success']:>8} {r['cold_ms']:7.1f}/{r['cold_max_ms']:6.1f}ms "
            f"{r['warm_ms']:7.1f}/{r['warm_max_ms']:6.1f}ms {r['duration']:8.2f}s "
            f"{r['iterations']:6.0f}"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="2 seeds, fewer repeats")
    parser.add_argument("--seeds", type=int, default=5, help="random paths per robot and grid")
    parser.add_argument("--variants", action="store_true", help="more spline configurations")
    parser.add_argument("--keep-openblas-env", action="store_true")
    args = parser.parse_args()
    seeds = 2 if args.quick else args.seeds
    repeats = 3 if args.quick else 9
    pin_one_core()
    print("(a) time-optimal timing of the same path on the same grid, ours vs TOPP-RA, one core")
    rows = []
    for name in ROBOTS:
        rows += timing_rows(name, seeds, (100, 500, 1000), repeats, torque=False)
    for name in ROBOTS:
        rows += timing_rows(name, seeds, (500,), repeats, torque=True)
    print_timing(rows)
    print("\n(b) 7-DOF spline optimisation through 10 waypoints, objective 'time', one core")
    print_splines(spline_rows(5 if args.quick else 10, args.variants))


if __name__ == "__main__":
    main()
