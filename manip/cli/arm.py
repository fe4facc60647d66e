"""``manip robots | show | urdf | fk | jacobian | singularity | singularity-map | ik``."""

from __future__ import annotations

import argparse
import math
import sys
import textwrap
from typing import Any

import numpy as np

from manip.cli.common import (
    add_q,
    add_resource_options,
    add_robot_argument,
    finite_or_none,
    floats,
    load_robot,
    output_file,
    parse_q,
    q_text,
    to_json,
)
from manip.errors import InvalidInput
from manip.safety import describe_path, read_text, write_text


def cmd_robots(args: argparse.Namespace) -> int:
    from manip.description import catalog
    from manip.model.load import ERD_SETTINGS

    rows: list[dict[str, Any]] = []
    for name in catalog.ARMS:
        entry = catalog.arm(name)
        rows.append(
            {
                "name": name,
                "dof": entry.table.dof,
                "convention": entry.table.convention,
                "summary": entry.summary,
            }
        )
    erd = [f"erd:{n}" for n in ERD_SETTINGS]
    if args.json:
        print(to_json({"builtin": rows, "example_robot_data": erd}))
        return 0
    width = max(len(r["name"]) for r in rows)
    for r in rows:
        summary = r["summary"]
        summary = summary if len(summary) <= 80 else summary[:79] + "…"
        print(f"{r['name']:<{width}}  {r['dof']} DOF  {r['convention']:<8}  {summary}")
    print(f"\nexample-robot-data: {', '.join(erd)} (and any other erd:NAME it ships)")
    print("or a path to a D-H table (.yaml) or a URDF file (.urdf)")
    return 0


def _show_dict(robot) -> dict[str, Any]:
    kinds = robot.joint_types()
    joints = [
        {
            "name": name,
            "type": kind,
            "lower": finite_or_none(robot.model.lowerPositionLimit[j.idx_q]) if j.nq == 1 else None,
            "upper": finite_or_none(robot.model.upperPositionLimit[j.idx_q]) if j.nq == 1 else None,
            "velocity": finite_or_none(robot.model.velocityLimit[j.idx_v]),
            "effort": finite_or_none(robot.model.effortLimit[j.idx_v]),
        }
        for name, kind, j in zip(robot.joint_names, kinds, list(robot.model.joints)[1:])
    ]
    dh = None
    if robot.dh is not None:
        dh = [
            {
                "joint": link.joint,
                "alpha": link.alpha,
                "a": link.a,
                "d": link.d,
                "theta": link.theta,
            }
            for link in robot.dh.links
        ]
    return {
        "name": robot.name,
        "convention": robot.dh.convention if robot.dh is not None else None,
        "dof": robot.dof,
        "joints": joints,
        "dh": dh,
        "tool_frame": robot.tool_frame,
        "frames": robot.frame_names,
        "configurations": {k: floats(v) for k, v in robot.configurations.items()},
    }


def cmd_show(args: argparse.Namespace) -> int:
    robot = load_robot(args)
    info = _show_dict(robot)
    if args.json:
        print(to_json(info))
        return 0
    print(f"{robot.name}: {robot.dof} DOF, tool frame {robot.tool_frame!r}")
    if robot.description:
        print(
            textwrap.fill(
                robot.description.replace("``", ""),
                100,
                initial_indent="  ",
                subsequent_indent="  ",
            )
        )
    if robot.dh is not None:
        from manip.spatial import matrix_to_rpy

        print(f"\n{robot.dh.convention} D-H table:")
        print(robot.dh.format())
        for label, T in (("base ^B_0 T", robot.dh.base), ("tool ^N_T T", robot.dh.tool)):
            xyz = ", ".join(f"{v + 0.0:.6g}" for v in T[:3, 3])
            rpy = ", ".join(f"{math.degrees(v) + 0.0:.6g}" for v in matrix_to_rpy(T[:3, :3]))
            print(f"{label}: xyz = ({xyz}) m, rpy = ({rpy})°")
    print("\njoints:")
    for j in info["joints"]:
        unit = "m" if j["type"] == "prismatic" else "°"
        scale = 1.0 if j["type"] == "prismatic" else 180.0 / math.pi

        def fmt(v: float | None, scale: float = scale, unit: str = unit) -> str:
            return "unbounded" if v is None else f"{v * scale:.6g}{unit}"

        print(f"  {j['name']:<14} {j['type']:<10} [{fmt(j['lower'])}, {fmt(j['upper'])}]")
    print("\nconfigurations:")
    for key, q in robot.configurations.items():
        print(f"  {key:<10} {np.array2string(np.asarray(q), precision=4, separator=', ')}")
    print(f"\nframes: {', '.join(robot.frame_names)}")
    return 0


def cmd_urdf(args: argparse.Namespace) -> int:
    out = output_file(args.output, args.force)
    robot = load_robot(args)
    if robot.urdf is not None:
        text = robot.urdf
    elif robot.urdf_path is not None:
        text = read_text(robot.urdf_path, "URDF file")
    else:
        raise InvalidInput(f"{robot.name} has no URDF text to write")
    write_text(out, text, force=args.force)
    print(f"wrote {describe_path(out)}", file=sys.stderr)
    return 0


def _robot_frame_q(args: argparse.Namespace):
    """The robot, the frame (``--frame`` or the tool frame, checked) and ``--q``."""
    robot = load_robot(args)
    frame = args.frame if args.frame is not None else robot.tool_frame
    robot.frame_id(frame)
    return robot, frame, parse_q(robot, args.q, args.deg)


def cmd_fk(args: argparse.Namespace) -> int:
    from manip.kinematics import fk
    from manip.spatial import matrix_to_rpy

    robot, frame, q = _robot_frame_q(args)
    T = fk(robot, q, frame)
    rpy = matrix_to_rpy(T[:3, :3])
    if args.json:
        print(
            to_json(
                {
                    "robot": robot.name,
                    "frame": frame,
                    "q": floats(q),
                    "T": floats(T),
                    "position": floats(T[:3, 3]),
                    "rpy": floats(rpy),
                }
            )
        )
        return 0
    print(f"{robot.name}, frame {frame!r}, q = {np.array2string(q, precision=6, separator=', ')}")
    shown = np.where(np.abs(T) < 5e-7, 0.0, T)  # no "-0.000000" from rounding noise
    with np.printoptions(precision=6, suppress=True, floatmode="fixed"):
        print(shown)
    x, y, z = shown[:3, 3]
    print(f"position [m]   x = {x:.6f}  y = {y:.6f}  z = {z:.6f}")
    r, p, w = (0.0 if abs(v) < 5e-9 else math.degrees(v) for v in rpy)
    print(f"rpy (X-Y-Z fixed)  roll = {r:.4f}°  pitch = {p:.4f}°  yaw = {w:.4f}°")
    return 0


def cmd_jacobian(args: argparse.Namespace) -> int:
    from manip.kinematics.jacobians import jacobian

    robot, frame, q = _robot_frame_q(args)
    J = jacobian(robot, q, frame, expressed_in=args.expressed_in)
    if args.json:
        print(
            to_json(
                {
                    "robot": robot.name,
                    "frame": frame,
                    "q": floats(q),
                    "in": args.expressed_in,
                    "J": floats(J),
                }
            )
        )
        return 0
    print(f"{robot.name}, frame {frame!r}, Jacobian expressed {args.expressed_in!r}")
    print("rows: vx vy vz [m/s per unit joint rate], ωx ωy ωz [rad/s per unit joint rate]")
    shown = np.where(np.abs(J) < 5e-10, 0.0, J)
    with np.printoptions(precision=6, suppress=True, floatmode="fixed", linewidth=120):
        print(shown)
    return 0


def cmd_singularity(args: argparse.Namespace) -> int:
    from manip.singularity import analyse

    robot, frame, q = _robot_frame_q(args)
    report = analyse(robot, q, task=args.task, frame=frame, tol=args.tol)
    if args.json:
        print(to_json(report.to_dict()))
        return 0
    m = report.measures
    state = "SINGULAR" if report.singular else "not singular"
    print(f"{robot.name}, frame {frame!r}, task {report.task!r}: {state}")
    print(f"  singular values   {', '.join(f'{v:.6g}' for v in m.singular_values)}")
    print(f"  rank              {m.rank} of {len(report.lost_directions) + m.rank}")
    print(f"  sigma_min         {m.sigma_min:.6g}")
    print(f"  manipulability    {m.manipulability:.6g}")
    print(f"  inverse condition {m.inverse_condition:.6g}")
    if m.det is not None:
        print(f"  det J             {m.det:.6g}")
    for label, part in (("translation", report.translation), ("rotation", report.rotation)):
        if part is not None and report.task == "full":
            print(
                f"  {label:<17} sigma_min {part.sigma_min:.6g}, manipulability "
                f"{part.manipulability:.6g}, inverse condition {part.inverse_condition:.6g}"
            )
    if report.factors:
        print(
            "  distances to named singularities: "
            + ", ".join(f"{k} {v:+.6g}" for k, v in report.factors.items())
        )
    if report.singular:
        print(f"  kinds             {', '.join(report.kinds)}")
        for u in report.lost_directions:
            print(f"  lost direction    [{', '.join(f'{v:+.4f}' for v in u)}]")
        for v in report.null_motions:
            print(f"  null motion       [{', '.join(f'{x:+.4f}' for x in v)}]")
    return 0


def cmd_singularity_map(args: argparse.Namespace) -> int:
    from manip.singularity import singularity_map

    out = output_file(args.output, args.force, (".png", ".json"))
    suffix = out.suffix.lower()
    robot = load_robot(args)
    i, j = args.joints
    q_fixed = parse_q(robot, args.fix, args.deg) if args.fix else None
    smap = singularity_map(
        robot,
        (i - 1, j - 1),
        resolution=args.resolution,
        q_fixed=q_fixed,
        task=args.task,
        frame=args.frame,
    )
    if suffix == ".png":
        from manip.io import write_png
        from manip.render.figures import singularity_map_figure

        write_png(singularity_map_figure(smap, args.measure), out, force=args.force)
    else:
        smap.save_json(out, force=args.force)
    if smap.everywhere_singular:
        found = "singular everywhere on this map (the fixed joints lock a singularity; try --fix)"
    elif "det" in smap.values:
        found = f"{len(smap.curves)} singular curve(s)"
    else:
        found = f"{len(smap.points)} singular point(s)"
    print(
        f"wrote {out}: {args.resolution}×{args.resolution} grid of "
        f"{smap.joint_names[0]} × {smap.joint_names[1]}, task {smap.task!r}, {found}",
        file=sys.stderr,
    )
    return 0


def cmd_ik(args: argparse.Namespace) -> int:
    from manip import ik
    from manip.spatial import rpy_to_matrix, transform

    robot = load_robot(args)
    frame = args.frame if args.frame is not None else robot.tool_frame
    robot.frame_id(frame)
    x, y, z, roll, pitch, yaw = args.pose
    if args.deg:
        roll, pitch, yaw = (math.radians(v) for v in (roll, pitch, yaw))
    if not all(math.isfinite(v) for v in (x, y, z, roll, pitch, yaw)):
        raise InvalidInput("--pose: values must be finite")
    T = transform(rpy_to_matrix(roll, pitch, yaw), [x, y, z])
    q0 = parse_q(robot, args.q0, args.deg, "--q0") if args.q0 else None
    options: dict[str, Any] = {}
    if args.position_only:
        options["position_only"] = True
    if args.all:
        method = "analytic" if args.solver == "analytic" else "multistart"
        result = ik.solve_all(robot, T, frame=frame, q0=q0, method=method, **options)
    else:
        result = ik.solve(robot, T, frame=frame, q0=q0, solver=args.solver, **options)
    data = {"robot": robot.name, **result.to_dict()}
    if args.json:
        print(to_json(data))
        return 0 if result.success else 1
    state = "solved" if result.success else "NOT solved"
    print(
        f"{robot.name}, frame {frame!r}: {state} by the {result.solver} solver "
        f"in {1e3 * result.time:.3g} ms ({result.reason})"
    )
    print(f"  q [deg/m]   {q_text(robot, result.q)}")
    print(
        f"  errors      position {result.position_error:.3g} m, "
        f"orientation {result.orientation_error:.3g} rad"
    )
    for k, q in enumerate(result.solutions):
        print(f"  solution {k + 1:<2} {q_text(robot, q)}")
    return 0 if result.success else 1




def register(sub: Any) -> None:
    """Add this group's subcommands to the ``manip`` subparsers."""
    p = sub.add_parser("robots", help="list the built-in arms")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_robots)

    p = sub.add_parser("show", help="D-H table, joints, limits and frames of a robot")
    add_robot_argument(p)
    p.add_argument("--json", action="store_true", help="print JSON (SI units, radians)")
    p.set_defaults(func=cmd_show)

    p = sub.add_parser("urdf", help="write a robot's URDF")
    add_robot_argument(p)
    p.add_argument("-o", "--output", required=True, metavar="FILE", help="output .urdf file")
    p.add_argument("--force", action="store_true", help="overwrite FILE if it exists")
    p.set_defaults(func=cmd_urdf)

    p = sub.add_parser("fk", help="forward kinematics: pose of a frame at a configuration")
    add_robot_argument(p)
    add_q(p)
    p.add_argument("--frame", metavar="NAME", help="frame to report (default: the tool frame)")
    p.add_argument("--json", action="store_true", help="print JSON (SI units, radians)")
    p.set_defaults(func=cmd_fk)

    from manip.kinematics.jacobians import REFERENCES, TASK_ROWS

    p = sub.add_parser("jacobian", help="geometric Jacobian of a frame (linear rows first)")
    add_robot_argument(p)
    add_q(p)
    p.add_argument("--frame", metavar="NAME", help="frame (default: the tool frame)")
    p.add_argument(
        "--in",
        dest="expressed_in",
        choices=list(REFERENCES),
        default="aligned",
        help="aligned: base axes at the frame origin (Craig's ^0J, default); local: the frame's "
        "own axes (^NJ); base: spatial Jacobian at the base origin",
    )
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_jacobian)

    p = sub.add_parser("singularity", help="singularity measures and kind at a configuration")
    add_robot_argument(p)
    add_q(p)
    p.add_argument("--frame", metavar="NAME", help="frame (default: the tool frame)")
    p.add_argument("--task", choices=list(TASK_ROWS), help="task space (default: by arm)")
    p.add_argument("--tol", type=float, default=1e-6, help="rank tolerance on singular values")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_singularity)

    p = sub.add_parser("singularity-map", help="map of singularity measures over two joints")
    add_robot_argument(p)
    p.add_argument(
        "--joints",
        nargs=2,
        type=int,
        required=True,
        metavar=("I", "J"),
        help="the two joints on the axes, counted from 1",
    )
    p.add_argument("--resolution", type=int, default=200, metavar="N", help="grid points per axis")
    p.add_argument(
        "--fix",
        nargs="+",
        metavar="Q",
        help="configuration of the other joints (numbers or a name; default zero)",
    )
    p.add_argument("--deg", action="store_true", help="--fix revolute values are in degrees")
    p.add_argument("--task", choices=list(TASK_ROWS), help="task space (default: by arm)")
    p.add_argument("--frame", metavar="NAME", help="frame (default: the tool frame)")
    p.add_argument(
        "--measure",
        default="inverse_condition",
        choices=["inverse_condition", "sigma_min", "manipulability", "det"],
        help="measure drawn in the PNG",
    )
    p.add_argument("-o", "--output", required=True, metavar="FILE", help="FILE.png or FILE.json")
    p.add_argument("--force", action="store_true", help="overwrite FILE if it exists")
    add_resource_options(p)
    p.set_defaults(func=cmd_singularity_map)

    from manip.ik import SOLVERS

    p = sub.add_parser("ik", help="inverse kinematics for a pose of a frame")
    add_robot_argument(p)
    p.add_argument(
        "--pose",
        nargs=6,
        type=float,
        required=True,
        metavar=("X", "Y", "Z", "ROLL", "PITCH", "YAW"),
        help="target in the base frame: position [m] and X-Y-Z fixed angles [rad]",
    )
    p.add_argument("--deg", action="store_true", help="angles (pose and --q0) in degrees")
    p.add_argument("--frame", metavar="NAME", help="frame to place (default: the tool frame)")
    p.add_argument("--position-only", action="store_true", help="place the frame origin only")
    p.add_argument("--all", action="store_true", help="every distinct solution, nearest first")
    p.add_argument("--q0", nargs="+", metavar="Q", help="start / reference configuration")
    p.add_argument("--solver", choices=list(SOLVERS), default="fast")
    p.add_argument("--json", action="store_true", help="print JSON")
    add_resource_options(p)
    p.set_defaults(func=cmd_ik)

