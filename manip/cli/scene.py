"""``manip scene``: a self-contained 3-D scene of an arm (one HTML file)."""

from __future__ import annotations

import argparse
import sys
from typing import Any

import numpy as np

from manip.cli.common import (
    add_resource_options,
    add_robot_argument,
    load_robot,
    output_file,
    parse_q,
)
from manip.errors import InvalidInput
from manip.render.scene.options import COLOR_BY, CUTS

#: Sample positions drawn at most by ``--workspace`` (≈ 1.5 MB of the page per 100 000).
DEFAULT_POINTS = 100_000


def register(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``manip scene`` with its arguments on the ``manip`` subcommand parsers.

    Args:
        subparsers: What ``ArgumentParser.add_subparsers()`` returned.

    Returns:
        The subcommand's parser (its ``func`` default is :func:`cmd_scene`).
    """
    p = subparsers.add_parser(
        "scene",
        help="self-contained 3-D scene (one HTML file, MeshCat viewer inlined)",
        description="Write a 3-D scene of an arm as one HTML file that opens from disk with no "
        "server and no network: the arm at a configuration with its frames, and optionally its "
        "workspace, manipulability ellipsoid, nearest singularity and an animated trajectory.",
    )
    add_robot_argument(p)
    p.add_argument(
        "--q",
        nargs="+",
        metavar="Q",
        help="configuration: joint values [rad, m] (one per joint) or a configuration name "
        "(default: ready, else qn, else zero; with --trajectory and no --q, its first sample)",
    )
    p.add_argument("--deg", action="store_true", help="revolute joint values are in degrees")
    p.add_argument(
        "--workspace",
        type=int,
        metavar="N",
        help="sample N configurations and draw the reached tool positions",
    )
    p.add_argument(
        "--points",
        type=int,
        default=DEFAULT_POINTS,
        metavar="K",
        help=f"draw at most K workspace points (default {DEFAULT_POINTS:,})",
    )
    p.add_argument(
        "--color-by",
        choices=list(COLOR_BY),
        default="manipulability",
        help="colour of the workspace points (reachability computes 64 orientation bins)",
    )
    p.add_argument(
        "--voxels", action="store_true", help="draw the occupied voxels, not the sample points"
    )
    p.add_argument(
        "--cut",
        choices=[*CUTS, "none"],
        help="leave out the workspace half on one side of the base origin (y-: the half with "
        "y < 0, facing the camera) to show the inside and the arm (default: y- for a spatial "
        "arm, none for a planar one)",
    )
    p.add_argument(
        "--resolution",
        type=float,
        default=0.02,
        metavar="M",
        help="workspace voxel edge [m] (default 0.02)",
    )
    p.add_argument("--seed", type=int, default=0, metavar="S", help="random seed (default 0)")
    p.add_argument(
        "--ellipsoids",
        action="store_true",
        help="velocity manipulability ellipsoid of the tool position at Q",
    )
    p.add_argument(
        "--singularity",
        action="store_true",
        help="the nearest singular configuration found from Q, as a ghost arm",
    )
    p.add_argument(
        "--trajectory",
        metavar="FILE",
        help="animate the trajectory in FILE (the JSON that manip traj writes)",
    )
    p.add_argument("--no-frames", action="store_true", help="no frame triads")
    p.add_argument("-o", "--output", required=True, metavar="FILE", help="output FILE.html")
    p.add_argument("--force", action="store_true", help="overwrite FILE if it exists")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    add_resource_options(p)
    p.set_defaults(func=cmd_scene)
    return p


def cmd_scene(args: argparse.Namespace) -> int:
    """Run ``manip scene``: build the scene, write the HTML file; returns the exit status.

    Raises:
        ManipError: bad input (the CLI prints it as one line and exits with status 2).
    """
    from manip.render.scene import Scene
    from manip.render.scene.animation import load_trajectory_file, trajectory_samples
    from manip.safety import describe_path

    out = output_file(args.output, args.force, (".html", ".htm"))
    robot = load_robot(args)
    if args.workspace is not None and args.workspace < 1:
        raise InvalidInput(f"--workspace: the sample count must be positive, got {args.workspace}")
    if args.points < 1:
        raise InvalidInput(f"--points must be positive, got {args.points}")
    trajectory = load_trajectory_file(args.trajectory) if args.trajectory else None
    if args.q:
        q = parse_q(robot, args.q, args.deg)
    elif trajectory is not None:
        q = trajectory_samples(robot, trajectory, 30.0, 2)[1][0]
    else:
        q = default_configuration(robot)
    scene = Scene(robot)
    if trajectory is None or args.q:
        scene.add_configuration(q, frames=not args.no_frames)
    if args.workspace is not None:
        from manip.workspace import compute_workspace

        reach = args.color_by == "reachability"
        result = compute_workspace(
            robot,
            samples=args.workspace,
            resolution=args.resolution,
            seed=args.seed,
            orientation_bins=64 if reach else None,
            convergence=False,
            keep_points=min(args.workspace, args.points),
            progress=False if args.quiet else None,
        )
        scene.add_workspace(
            result,
            color_by=args.color_by,
            style="voxels" if args.voxels else "points",
            max_points=args.points,
            cut=(None if result.planar else "y-") if args.cut is None
            else (None if args.cut == "none" else args.cut),
        )
    if args.ellipsoids:
        scene.add_ellipsoids(q)
    if args.singularity:
        from manip.singularity import nearest_singularity

        scene.add_singular_configurations([nearest_singularity(robot, q, seed=args.seed)])
    if trajectory is not None:
        scene.add_trajectory(trajectory)
    scene.save(out, force=args.force)
    size = out.stat().st_size
    print(
        f"wrote {describe_path(out)} ({size / 1e6:.2f} MB): {'; '.join(scene.items)}",
        file=sys.stderr,
    )
    return 0


def default_configuration(robot: Any) -> np.ndarray:
    """The configuration a scene shows when none is given: ``ready``, else ``qn``, else
    ``zero`` clipped into the joint limits."""
    for name in ("ready", "qn"):
        if name in robot.configurations:
            return robot.configuration(name)
    return np.clip(robot.configuration("zero"), robot.lower, robot.upper)
