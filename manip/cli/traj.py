"""``manip traj``: joint and Cartesian trajectories with their torques."""

from __future__ import annotations

import argparse
import math
import sys
from typing import Any

import numpy as np

from manip.cli.common import (
    add_resource_options,
    add_robot_argument,
    joint_values,
    load_robot,
    output_file,
    per_joint,
    pose_matrix,
)
from manip.errors import InvalidInput


def cmd_traj(args: argparse.Namespace) -> int:
    from manip import trajectory as tr
    from manip.dynamics import Payload
    from manip.io import write_trajectory

    out = output_file(args.output, args.force, tr.OUTPUT_FORMATS)
    robot = load_robot(args)
    if args.duration is not None and not (math.isfinite(args.duration) and args.duration > 0):
        raise InvalidInput(f"--duration must be a positive number of seconds, got {args.duration}")
    vmax = per_joint(robot, args.vmax, args.deg, "--vmax")
    amax = per_joint(robot, args.amax, args.deg, "--amax")
    limits = tr.Limits.from_robot(robot, velocity=vmax, acceleration=amax)
    payload = Payload(mass=args.payload) if args.payload else None
    extra: dict[str, Any] = {}
    if args.line:
        if args.from_pose is None or args.to_pose is None:
            raise InvalidInput("--line needs --from-pose X Y Z R P Y and --to-pose X Y Z R P Y")
        if args.start or args.goal or args.via:
            raise InvalidInput("--line takes --from-pose/--to-pose, not --from/--to/--via")
        T0 = pose_matrix(args.from_pose, args.deg, "--from-pose")
        T1 = pose_matrix(args.to_pose, args.deg, "--to-pose")
        near = None
        if args.q0:
            near = robot.q_from_joint_values(joint_values(robot, args.q0, args.deg, "--q0"))
        result = tr.line_trajectory(
            robot,
            T0,
            T1,
            q_near=near,
            duration=args.duration,
            speed=args.speed,
            limits=limits,
        )
        extra["cartesian"] = result.to_dict(timings=args.timings)
        problems = [p.message for p in result.problems]
        trajectory = result.trajectory
        if trajectory is None:
            if result.partial is None:
                for line in problems:
                    print(f"manip traj: {line}", file=sys.stderr)
                print("manip traj: the line cannot be followed; nothing written", file=sys.stderr)
                return 1
            trajectory = result.partial
            problems.append(
                "the file holds the motion up to the first failure only (it does not end at rest)"
            )
    else:
        if args.from_pose is not None or args.to_pose is not None:
            raise InvalidInput("--from-pose/--to-pose need --line")
        if args.start is None or args.goal is None:
            raise InvalidInput("give --from Q... and --to Q... (or --line with poses)")
        waypoints = [joint_values(robot, args.start, args.deg, "--from")]
        waypoints += [joint_values(robot, v, args.deg, "--via") for v in args.via or []]
        waypoints.append(joint_values(robot, args.goal, args.deg, "--to"))
        problems = []
        no_speeds = not np.all(np.isfinite(limits.velocity))
        if args.method == "optimal" and no_speeds and amax is None:
            if not np.any(np.isfinite(limits.effort)):
                raise InvalidInput(
                    f"--method optimal needs --vmax and/or --amax ({robot.name}'s model has no "
                    "speed, acceleration or effort limits to be fast against)"
                )
        elif args.method != "optimal" and args.duration is None and no_speeds and amax is None:
            raise InvalidInput(
                f"--method {args.method} needs --duration or --vmax/--amax ({robot.name}'s model "
                "has no speed limits)"
            )
        if args.method == "optimal":
            optimized = tr.optimize_spline(
                robot, np.array(waypoints), limits, objective="time", duration=args.duration
            )
            if not optimized.success:
                problems.append(f"optimisation failed: {optimized.reason}")
            trajectory = optimized.trajectory
            extra["optimization"] = optimized.to_dict(timings=args.timings)
        else:
            trajectory = tr.joint_trajectory(
                args.method,
                np.array(waypoints),
                duration=args.duration,
                vmax=vmax if vmax is not None else _finite_or_none(limits.velocity),
                amax=amax,
            )
    if payload is not None:
        extra["payload"] = {"mass": payload.mass}
    if trajectory is None:  # an optimisation that found nothing to write
        print(f"manip traj: {problems[0] if problems else 'no trajectory'}", file=sys.stderr)
        return 1
    record = tr.trajectory_record(
        robot, trajectory, limits=limits, payload=payload, extra=extra, timings=args.timings
    )
    write_trajectory(record, out, force=args.force)
    check = record.extra["limit_check"]
    print(
        f"{robot.name}: {record.method} trajectory, {record.duration:.4g} s, "
        f"{record.t.size} samples -> {out}"
    )
    if args.line:
        for line in result.summary().splitlines()[1:]:
            if line.strip() not in problems:
                print(line)
    for line in problems + list(check["violations"]):
        print(f"manip traj: warning: {line}", file=sys.stderr)
    return 1 if problems or check["violations"] else 0


def _finite_or_none(values: np.ndarray) -> np.ndarray | None:
    return values if np.all(np.isfinite(values)) else None




def register(sub: Any) -> None:
    """Add this group's subcommands to the ``manip`` subparsers."""
    p = sub.add_parser(
        "traj",
        help="joint or Cartesian trajectory with its torques (JSON, CSV or PNG)",
        description=(
            "Joint-space: --from Q... --to Q... [--via Q...]... --method M. Cartesian straight "
            "line: --line --from-pose X Y Z R P Y --to-pose X Y Z R P Y. Exit status 1 when "
            "the trajectory breaks a limit or the path has a problem (the file is still written)."
        ),
    )
    add_robot_argument(p)
    p.add_argument("--from", dest="start", nargs="+", metavar="Q", help="start configuration")
    p.add_argument("--to", dest="goal", nargs="+", metavar="Q", help="goal configuration")
    p.add_argument(
        "--via", nargs="+", action="append", metavar="Q", help="a via configuration (repeatable)"
    )
    p.add_argument(
        "--method",
        choices=["cubic", "quintic", "lspb", "spline", "min-jerk", "optimal"],
        default="quintic",
        help="generator (default quintic; optimal: time-optimal B-spline under the limits)",
    )
    p.add_argument("--line", action="store_true", help="straight-line tool motion between poses")
    p.add_argument("--from-pose", nargs=6, type=float, metavar=("X", "Y", "Z", "R", "P", "Y"))
    p.add_argument("--to-pose", nargs=6, type=float, metavar=("X", "Y", "Z", "R", "P", "Y"))
    p.add_argument(
        "--q0",
        nargs="+",
        metavar="Q",
        help="configuration near the line's start: picks the IK branch (default: ready)",
    )
    p.add_argument("--speed", type=float, metavar="V", help="tool speed along the line [m/s]")
    p.add_argument(
        "--vmax", nargs="+", type=float, metavar="V", help="joint speed limit(s) [rad/s, m/s]"
    )
    p.add_argument(
        "--amax", nargs="+", type=float, metavar="A", help="joint acceleration limit(s) [rad/s²]"
    )
    p.add_argument("--duration", type=float, metavar="T", help="duration [s]")
    p.add_argument("--payload", type=float, metavar="KG", help="point mass at the tool [kg]")
    p.add_argument("--deg", action="store_true", help="angles (and --vmax/--amax) in degrees")
    p.add_argument("-o", "--output", required=True, metavar="FILE", help="FILE.json|.csv|.png")
    p.add_argument("--force", action="store_true", help="overwrite FILE if it exists")
    p.add_argument(
        "--timings",
        action="store_true",
        help="also write wall-clock timings into the file (then identical runs differ)",
    )
    add_resource_options(p)
    p.set_defaults(func=cmd_traj)
