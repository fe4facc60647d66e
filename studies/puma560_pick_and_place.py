"""PUMA 560 pick and place: one cycle planned four ways, with its torques and a dynamics check.

Run: ``python studies/puma560_pick_and_place.py [OUTPUT_FOLDER]``
(default ``out/puma560_pick_and_place``).

The arm picks a 2.5 kg part from a table in front of it and puts it on a fixture to its left:

1. Where: pick and place poses (tool pointing down), approach poses 10 cm above them, and the
   configurations IK gives for them on one branch.
2. The transfer move (above pick → above place, carrying the part) under the same joint speed,
   acceleration and torque limits, by five methods: cubic, quintic and minimum-jerk
   polynomials fitted exactly to the speed and acceleration limits, a synchronised LSPB, the
   time-optimal timing (TOPP) of a spline path, and the CasADi time-optimal B-spline.
3. The vertical approach and retreat as Cartesian straight lines through path IK: distance
   from the line, joint-rate margins.
4. The whole cycle: duration, peak torques against the limits with and without the part.
5. Dynamics check: forward simulation (ABA) of the transfer's inverse-dynamics torques
   reproduces the motion.

The PUMA model of the catalog carries no speed or torque limits, so the study assumes some of
the order of the real arm's (stated below); the inertias are those of the generated URDF
(see :mod:`manip.dynamics` for how they compare with the published PUMA 560 parameters).
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np

import manip
from manip import dynamics
from manip import trajectory as tr
from manip.ik.analytic import analytic_solutions
from manip.io import write_trajectory
from manip.kinematics import fk
from manip.spatial import rot_x, transform

#: Assumed limits (the catalog PUMA has none): joint speeds [rad/s], accelerations [rad/s²],
#: torques [N·m].
VMAX = np.array([1.5, 1.5, 1.5, 3.0, 3.0, 3.0])
AMAX = np.array([3.0, 3.0, 3.0, 6.0, 6.0, 6.0])
EFFORT = np.array([60.0, 60.0, 40.0, 10.0, 10.0, 10.0])
PART = dynamics.Payload(mass=2.5, com=[0.0, 0.0, 0.05])
DOWN = rot_x(math.pi)  # tool z pointing down


def branch_solution(robot: manip.Robot, T: np.ndarray, q_ref: np.ndarray) -> np.ndarray:
    """The closed-form IK solution nearest ``q_ref`` (keeps every pose on one branch)."""
    solutions = analytic_solutions(robot, T, within_limits=True)
    if not solutions:
        raise SystemExit("pose out of reach")
    return min(solutions, key=lambda q: float(np.linalg.norm(q - q_ref)))


def row(
    name: str, traj: tr.Trajectory, robot: manip.Robot, limits: tr.Limits, extra: str = ""
) -> None:
    profile = dynamics.torque_profile(robot, traj, payload=PART, dt=0.002)
    check = traj.check_limits(limits, robot=robot, payload=PART)
    worst = {k: float(np.max(v)) for k, v in check.ratios.items()}
    print(
        f"  {name:<24} {traj.duration:7.3f} s   v {worst['velocity']:5.2f}   "
        f"a {worst['acceleration']:5.2f}   τ {worst.get('effort', math.nan):5.2f}   "
        f"peak τ2 {profile.peak[1]:6.2f} N·m   {'ok' if check.ok else 'VIOLATES'}  {extra}"
    )


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    robot = manip.load("puma560")
    limits = tr.Limits.from_robot(robot, velocity=VMAX, acceleration=AMAX, effort=EFFORT)
    print("PUMA 560 pick and place (limits assumed: see the module docstring)")
    print(
        f"  vmax {VMAX.tolist()} rad/s, amax {AMAX.tolist()} rad/s², effort {EFFORT.tolist()} N·m"
    )
    print(f"  part: {PART.mass} kg, 5 cm below the flange\n")

    # 1. poses
    q_home = robot.configuration("qn")
    pick = transform(DOWN, [0.55, -0.15, -0.30])
    place = transform(DOWN @ np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1.0]]), [0.15, 0.50, -0.20])
    above = np.eye(4)
    above[2, 3] = 0.10
    pick_above, place_above = above @ pick, above @ place
    q_pick_above = branch_solution(robot, pick_above, q_home)
    q_place_above = branch_solution(robot, place_above, q_pick_above)
    print("1. Poses (tool down) and their configurations on the home branch [deg]:")
    for name, T, q in (
        ("above pick", pick_above, q_pick_above),
        ("above place", place_above, q_place_above),
    ):
        err = np.linalg.norm(fk(robot, q)[:3, 3] - T[:3, 3])
        print(
            f"  {name:<12} p = {np.round(T[:3, 3], 3).tolist()} m  "
            f"q = {np.round(np.degrees(q), 2).tolist()}  (FK error {err:.1e} m)"
        )

    # 2. the transfer, five ways
    print("\n2. Transfer above pick → above place, carrying the part (worst |value|/limit):")
    start, goal = q_pick_above, q_place_above
    moves: dict[str, tr.Trajectory] = {}
    for method in ("cubic", "quintic", "min-jerk", "lspb"):
        moves[method] = tr.joint_trajectory(method, np.array([start, goal]), vmax=VMAX, amax=AMAX)
    t0 = time.perf_counter()
    topp = tr.time_optimal(
        tr.quintic(start, goal, 1.0), limits, robot=robot, payload=PART, grid=400, strict=True
    )
    moves["time-optimal (TOPP)"] = topp.trajectory
    topp_time = time.perf_counter() - t0
    t0 = time.perf_counter()
    spline = tr.optimize_spline(
        robot, np.array([start, goal]), limits, objective="time", payload=PART
    )
    spline_time = time.perf_counter() - t0
    moves["optimal B-spline"] = spline.trajectory
    for name, traj in moves.items():
        extra = ""
        if name.startswith("time-optimal"):
            active = ", ".join(
                f"{k} {100 * v:.0f} %" for k, v in list(topp.active_fractions().items())[:3]
            )
            extra = f"({1e3 * topp_time:.0f} ms; active: {active})"
        if name == "optimal B-spline":
            extra = f"({1e3 * spline_time:.0f} ms, {spline.status}, success={spline.success})"
        row(name, traj, robot, limits, extra)
    excess = moves["time-optimal (TOPP)"].duration / moves["lspb"].duration - 1.0
    print("  (the polynomials and the LSPB meet speed and acceleration but not necessarily torque;")
    print("   TOPP times the quintic's path, a straight line in joint space, for which the")
    print(
        f"   synchronised LSPB is the exact optimum: TOPP on 400 intervals is "
        f"{100 * excess:.2f} % longer;"
    )
    print("   the B-spline's bounds on its control points are sufficient, hence conservative)")

    # 3. the vertical lines
    print("\n3. Approach and retreat as straight lines (0.1 m/s):")
    lines = {}
    for name, _, T_to, q_from in (
        ("descend to pick", pick_above, pick, q_pick_above),
        ("lift from pick", pick, pick_above, None),
        ("descend to place", place_above, place, q_place_above),
        ("lift from place", place, place_above, None),
    ):
        q_start = (
            q_from if q_from is not None else lines[name.replace("lift from", "descend to")].q[-1]
        )
        result = tr.line_trajectory(robot, q_start, T_to, speed=0.1, limits=limits)
        lines[name] = result
        d = result.deviation
        print(
            f"  {name:<17} {result.duration:5.2f} s  {result.s.size:3d} knots  "
            f"deviation {d.knots:.1e} m at knots, {d.between:.1e} m between  "
            f"{'ok' if result.success else [p.message for p in result.problems]}"
        )

    # 4. the whole cycle
    cycle = (
        lines["descend to pick"]
        .trajectory.then(lines["lift from pick"].trajectory)
        .then(moves["time-optimal (TOPP)"], tol=1e-6)
        .then(lines["descend to place"].trajectory, tol=1e-6)
        .then(lines["lift from place"].trajectory)
    )
    t_pick = lines["descend to pick"].duration
    t_release = cycle.duration - lines["lift from place"].duration
    times = np.linspace(0.0, cycle.duration, 4001)
    s = cycle.sample(times)
    carrying = (times >= t_pick) & (times <= t_release)
    tau_bare = dynamics.inverse_dynamics(robot, s.q, s.qd, s.qdd)
    tau_part = dynamics.inverse_dynamics(robot, s.q, s.qd, s.qdd, payload=PART)
    tau = np.where(carrying[:, None], tau_part, tau_bare)
    gravity = np.where(
        carrying[:, None],
        dynamics.gravity_torques(robot, s.q, payload=PART),
        dynamics.gravity_torques(robot, s.q),
    )
    print(
        f"\n4. Whole cycle: {cycle.duration:.3f} s "
        f"(lines {sum(r.duration for r in lines.values()):.2f} s + transfer {topp.duration:.3f} s)"
    )
    print("  joint         peak τ [N·m]   limit   peak without the part   peak gravity share")
    for j in range(6):
        k = int(np.argmax(np.abs(tau[:, j])))
        share = abs(gravity[k, j]) / max(abs(tau[k, j]), 1e-12)
        print(
            f"  {robot.joint_names[j]:<12} {np.max(np.abs(tau[:, j])):10.3f}   {EFFORT[j]:5.0f}   "
            f"{np.max(np.abs(tau_bare[:, j])):10.3f}              {100 * share:5.1f} %"
        )

    # 5. ABA check on the transfer
    print("\n5. Forward simulation (RK4 on ABA) of each transfer's own RNEA torques, 1 ms steps:")
    for name in ("optimal B-spline", "quintic", "time-optimal (TOPP)"):
        motion = moves[name]
        t_sim = np.linspace(0.0, motion.duration, int(round(motion.duration / 1e-3)) + 1)
        planned = motion.sample(t_sim)
        tau_t = dynamics.inverse_dynamics(robot, planned.q, planned.qd, planned.qdd, payload=PART)
        sim = dynamics.simulate(
            robot, planned.q[0], planned.qd[0], (t_sim, tau_t), t_sim, payload=PART
        )
        err = float(np.max(np.abs(sim.q - planned.q)))
        print(f"  {name:<22} largest joint error {err:.2e} rad over {motion.duration:.2f} s")
    print("  (smooth torques are reproduced to integration accuracy; the time-optimal timing has")
    print("   piecewise-constant s̈, so its torques jump at grid points and the sampled, linearly")
    print("   interpolated torques blur the jumps)")
    transfer = moves["time-optimal (TOPP)"]

    record = tr.trajectory_record(
        robot,
        cycle,
        limits=limits,
        payload=None,
        dt=0.01,
        extra={"study": "puma560_pick_and_place"},
    )
    write_trajectory(record, out / "cycle.json")
    write_trajectory(
        tr.trajectory_record(robot, transfer, limits=limits, payload=PART), out / "transfer.png"
    )
    print(f"\nwrote {out / 'cycle.json'} and {out / 'transfer.png'}")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("out/puma560_pick_and_place"))
