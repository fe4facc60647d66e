"""Trajectory benchmark: time-optimal timing against TOPP-RA, and spline optimisation times.

(a) Time-optimal parameterisation. For each robot (the Panda of example-robot-data and the
PUMA 560), seeded random waypoints inside the joint limits (the middle 80 % of each range), one
cubic chord-length spline through them (:func:`manip.trajectory.timing.chord_length_path`).
Both solvers time *this same path* (TOPP-RA through a thin ``AbstractGeometricPath`` wrapper
that evaluates our spline) on *the same grid* (our grid's ``s`` values passed to TOPP-RA as
``gridpoints``), with the same velocity and acceleration limits (TOPP-RA's
``JointVelocityConstraint`` and ``JointAccelerationConstraint``, interpolation scheme, its
default for accelerations), and with or without torque limits (``JointTorqueConstraint`` with
``pinocchio.rnea`` as the inverse dynamics, interpolation scheme on both sides; limits 1.5 × the
path's peak gravity torque so that they bind). Per path and grid:

* ``time_optimal(..., dense=False)``, the same discretised problem as TOPP-RA's (limits at the
  grid points only): its duration is *the grid optimum*, TOPP-RA's duration is compared with it;
* ``time_optimal(...)`` (``dense=True``, the default: limits held between grid points too),
  its duration against the grid optimum, on the compiled and on the numpy passes;
* the largest limit violation between grid points of ours (``dense=True``) and of TOPP-RA's
  trajectory, ``max |value| / limit − 1`` over velocity, acceleration and (with torque limits)
  torque, at 64 evenly spaced times in every grid interval of each trajectory and at its end
  (torques by ``pinocchio.rnea``): ours must be ≤ 0.

Timed: everything from the limits to a trajectory object (ours: :func:`time_optimal` returning
a ``TimeParameterized``; TOPP-RA: building the constraints and ``TOPPRA``, then
``compute_trajectory`` with its ``ParametrizeConstAccel``), the least of several runs on one
core, ours and TOPP-RA's alternating. TOPP-RA is skipped with a message when it is not
installed. Runs against any ``manip`` on ``PYTHONPATH`` (an older one too, for before/after).

(b) Spline optimisation. 7-DOF Panda, 10 random waypoints (the middle 80 % of each range),
:func:`manip.trajectory.optimize.optimize_spline` with ``objective="time"`` and the Panda's
velocity limits (URDF) with Franka's published acceleration and jerk limits, no torque
limits; "cold" builds the NLP (cache cleared first), "warm" reuses it for new waypoints.

Run: ``python benchmarks/bench_trajectory.py [--quick] [--seeds N] [--grids 100,500]
[--no-splines] [--variants]``.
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


def least_time(repeats: int, fn, *args, **kwargs) -> tuple[float, object]:
    """The least wall-clock time of ``repeats`` calls [s], and the last result."""
    best, out = np.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        out = fn(*args, **kwargs)
        best = min(best, time.perf_counter() - start)
    return best, out


def interval_times(t_grid: np.ndarray, per: int = 64) -> np.ndarray:
    """``per`` evenly spaced times in every interval of ``t_grid``, and its end."""
    f = np.arange(per) / per
    return np.concatenate([(t_grid[:-1, None] + np.diff(t_grid)[:, None] * f).ravel(), t_grid[-1:]])


def violation(q, qd, qdd, limits: Limits, robot=None, effort=None) -> float:
    """``max |value| / limit − 1`` over velocity, acceleration and (with ``effort``) torque."""
    ratios = [np.max(np.abs(qd) / limits.velocity), np.max(np.abs(qdd) / limits.acceleration)]
    if effort is not None:
        model, data = robot.model, robot.model.createData()
        tau = np.array([pin.rnea(model, data, a, b, c) for a, b, c in zip(q, qd, qdd)])
        ratios.append(np.max(np.abs(tau) / effort))
    return float(max(ratios)) - 1.0


def ours_violation(result, limits: Limits, robot=None, effort=None) -> float:
    sample = result.trajectory.sample(interval_times(result.t))
    return violation(sample.q, sample.qd, sample.qdd, limits, robot, effort)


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
    return instance.compute_trajectory()


def toppra_violation(traj, limits: Limits, robot=None, effort=None) -> float:
    """The violation of TOPP-RA's ``ParametrizeConstAccel`` trajectory, at 64 times in every
    one of its grid intervals (its ``_ts``: the times of the grid points)."""
    t = interval_times(np.asarray(traj._ts, dtype=float))
    t = np.clip(t, 0.0, traj.duration)
    return violation(traj(t), traj(t, 1), traj(t, 2), limits, robot, effort)


def torque_limits(robot: manip.Robot, path, limits: Limits) -> tuple[Limits, np.ndarray]:
    """Torque limits 1.5 × the path's peak gravity torque (at least 2 N·m)."""
    s = np.linspace(0.0, path.duration, 400)
    gravity = path_dynamics(robot, path.position(s), path.velocity(s), path.acceleration(s))[2]
    effort = np.maximum(1.5 * np.abs(gravity).max(axis=0), 2.0)
    lim = Limits(
        limits.lower, limits.upper, limits.velocity, limits.acceleration, limits.jerk, effort
    )
    return lim, effort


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
        r = {k: [] for k in ("grid_ms", "dense_ms", "numpy_ms", "toppra_ms", "speed")}
        r |= {k: [] for k in ("duration", "ratio", "agree", "ours_v", "toppra_v", "rounds")}
        for seed in range(seeds):
            path = chord_length_path(random_waypoints(robot, 8, seed))
            lim, effort = torque_limits(robot, path, limits) if torque else (limits, None)
            rob = robot if torque else None
            time_optimal(path, lim, robot=rob, grid=N, strict=True)  # load the compiled passes
            time_optimal(path, lim, robot=rob, grid=N, backend="numpy")
            t_grid, grid = least_time(
                repeats, time_optimal, path, lim, robot=rob, grid=N, dense=False
            )
            t_dense = np.inf
            t_peer, peer = np.inf, None
            for _ in range(repeats):  # ours and TOPP-RA alternating
                t, dense = least_time(1, time_optimal, path, lim, robot=rob, grid=N)
                t_dense = min(t_dense, t)
                if have_toppra:
                    t, peer = least_time(1, toppra_solve, path, grid.s, lim, robot, effort)
                    t_peer = min(t_peer, t)
            t_np, _ = least_time(
                max(1, repeats // 3), time_optimal, path, lim, robot=rob, grid=N, backend="numpy"
            )
            r["grid_ms"].append(1e3 * t_grid)
            r["dense_ms"].append(1e3 * t_dense)
            r["numpy_ms"].append(1e3 * t_np)
            r["duration"].append(dense.duration)
            r["ratio"].append(dense.duration / grid.duration)
            r["rounds"].append(getattr(dense, "rounds", 1))
            r["ours_v"].append(ours_violation(dense, lim, robot, effort))
            if have_toppra and peer is not None:
                r["toppra_ms"].append(1e3 * t_peer)
                r["speed"].append(t_dense / t_peer)
                r["agree"].append(abs(float(peer.duration) / grid.duration - 1.0))
                r["toppra_v"].append(toppra_violation(peer, lim, robot, effort))

        def stat(key: str, fn, r=r) -> float:
            return float(fn(r[key])) if r[key] else np.nan

        rows.append(
            {
                "robot": name,
                "torque": torque,
                "N": N,
                "duration": stat("duration", np.mean),
                "ratio_mean": stat("ratio", np.mean),
                "ratio_worst": stat("ratio", np.max),
                "agree_worst": stat("agree", np.max),
                "grid_ms": stat("grid_ms", np.median),
                "dense_ms": stat("dense_ms", np.median),
                "numpy_ms": stat("numpy_ms", np.median),
                "toppra_ms": stat("toppra_ms", np.median),
                "speed_worst": stat("speed", np.max),
                "ours_v": stat("ours_v", np.max),
                "toppra_v": stat("toppra_v", np.max),
                "rounds": stat("rounds", np.max),
            }
        )
    return rows


def print_timing(rows) -> None:
    print(
        f"  {'robot':<10} {'torque':<6} {'N':>5} {'duration':>9} {'dense/grid mean':>15} "
        f"{'worst':>9} {'TOPP-RA/grid':>12} {'grid':>8} {'dense':>8} {'numpy':>8} "
        f"{'TOPP-RA':>8} {'dense/TOPP-RA':>13} {'ours viol.':>10} {'TOPP-RA viol.':>13} "
        f"{'rounds':>6}"
    )
    for r in rows:
        print(
            f"  {r['robot']:<10} {('yes' if r['torque'] else 'no'):<6} {r['N']:>5} "
            f"{r['duration']:8.3f}s {r['ratio_mean']:15.6f} {r['ratio_worst']:9.6f} "
            f"{r['agree_worst']:12.1e} {r['grid_ms']:6.2f}ms {r['dense_ms']:6.2f}ms "
            f"{r['numpy_ms']:6.2f}ms {r['toppra_ms']:6.2f}ms {r['speed_worst']:13.2f} "
            f"{r['ours_v']:10.1e} {r['toppra_v']:13.1e} {r['rounds']:6.0f}"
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
    parser.add_argument("--quick", action="store_true", help="2 paths, fewer repeats")
    parser.add_argument("--seeds", type=int, default=5, help="random paths per robot and grid")
    parser.add_argument("--grids", default="100,500,1000", help="grid sizes, comma-separated")
    parser.add_argument("--no-splines", action="store_true", help="skip (b)")
    parser.add_argument("--variants", action="store_true", help="more spline configurations")
    parser.add_argument("--keep-openblas-env", action="store_true")
    args = parser.parse_args()
    seeds = 2 if args.quick else args.seeds
    repeats = 3 if args.quick else 7
    grids = tuple(int(g) for g in args.grids.split(","))
    pin_one_core()
    print(
        "(a) time-optimal timing of the same path on the same grid, ours vs TOPP-RA, one core\n"
        "    (dense/grid: our default against the grid optimum; times: least of "
        f"{repeats}, median over {seeds} paths; dense/TOPP-RA and violations: worst path)"
    )
    rows = []
    for torque in (False, True):
        for name in ROBOTS:
            rows += timing_rows(name, seeds, grids, repeats, torque=torque)
    print_timing(rows)
    if args.no_splines:
        return
    print("\n(b) 7-DOF spline optimisation through 10 waypoints, objective 'time', one core")
    print_splines(spline_rows(5 if args.quick else 10, args.variants))


if __name__ == "__main__":
    main()
