"""``manip workspace`` and ``manip report``."""

from __future__ import annotations

import argparse
import sys
from typing import Any

from manip.cli.common import (
    add_resource_options,
    add_robot_argument,
    load_robot,
    output_dir,
    to_json,
)
from manip.safety import describe_path


def _workspace_options(args: argparse.Namespace) -> dict[str, Any]:
    return {
        "samples": args.samples,
        "resolution": args.resolution,
        "seed": args.seed,
        "progress": False if args.quiet else None,
    }


def cmd_workspace(args: argparse.Namespace) -> int:
    from manip.workspace import compute_workspace

    robot = load_robot(args)
    result = compute_workspace(
        robot,
        **_workspace_options(args),
        frame=args.frame,
        orientation_bins=args.orientation_bins,
        sampler=args.sampler,
        self_collision=args.self_collision,
    )
    data = result.to_dict()
    headline = {
        "robot": data["robot"],
        "frame": data["frame"],
        "samples": data["samples"],
        "samples_kept": data["samples_kept"],
        "resolution": data["resolution"],
        "seed": data["seed"],
        "planar": data["planar"],
        "max_reach": data["max_reach"],
        "min_reach": data["min_reach"],
        "extents": data["extents"],
        "volume_error": data["volume_error"],
    }
    if result.planar:
        headline.update(
            area=data["area"], hull_area=data["hull_area"], dexterous_area=data["dexterous_area"]
        )
    else:
        headline.update(
            volume=data["volume"],
            hull_volume=data["hull_volume"],
            dexterous_volume=data["dexterous_volume"],
        )
    headline["convergence"] = (
        {k: data["convergence"][k] for k in ("samples_change", "resolution_change")}
        if data["convergence"]
        else None
    )
    if args.json:
        print(to_json(headline))
        return 0
    unit, what = ("m²", "area") if result.planar else ("m³", "volume")
    measure = headline[what]
    hull = headline[f"hull_{what}"]
    dexterous = headline[f"dexterous_{what}"]

    def fmt(v: float | None, spec: str = ".4g") -> str:
        return "—" if v is None else format(v, spec)

    print(
        f"{robot.name}, frame {result.frame!r}: {result.samples:,} samples (seed {result.seed}), "
        f"{result.resolution * 100:.3g} cm cells"
    )
    print(
        f"  reachable {what:<6} {fmt(measure)} ± {fmt(data['volume_error'], '.2g')} {unit}   "
        f"(convex hull of the samples {fmt(hull)} {unit})"
    )
    if dexterous is not None:
        print(
            f"  dexterous {what:<6} {fmt(dexterous)} {unit}   "
            f"(every one of {result.orientation_bins} orientation bins reached)"
        )
    print(
        f"  reach          {fmt(result.min_reach, '.4f')} … {fmt(result.max_reach, '.4f')} m "
        "from the base origin"
    )
    e = result.extents
    print(f"  height         {fmt(e.get('z_min'), '.4f')} … {fmt(e.get('z_max'), '.4f')} m")
    if headline["convergence"]:
        c = headline["convergence"]
        print(
            f"  convergence    {fmt(c['samples_change'] and 100 * c['samples_change'], '.2f')} % "
            f"change from N/2 to N samples, "
            f"{fmt(c['resolution_change'] and 100 * c['resolution_change'], '.2f')} % with the "
            "resolution"
        )
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    from manip.render.report import ReportOptions, write_report

    out = output_dir(args.output, args.force)
    robot = load_robot(args)
    options = ReportOptions(
        samples=args.samples,
        resolution=args.resolution,
        seed=args.seed,
        orientation_bins=args.orientation_bins,
        map_resolution=args.map_resolution,
        self_collision=args.self_collision,
        progress=False if args.quiet else None,
    )
    path = write_report(robot, out, options, force=args.force, scene=not args.no_scene)
    scene = "" if args.no_scene else f", {describe_path(out / 'scene.html')}"
    print(
        f"wrote {describe_path(path)}, {describe_path(out / 'report.json')}{scene}",
        file=sys.stderr,
    )
    return 0




def register(sub: Any) -> None:
    """Add this group's subcommands to the ``manip`` subparsers."""
    from manip.render.report import ReportOptions

    defaults = ReportOptions()
    p = sub.add_parser("workspace", help="reachable and dexterous workspace by sampling")
    add_robot_argument(p)
    add_sampling(p, samples=2_000_000, resolution=0.02)
    p.add_argument("--frame", metavar="NAME", help="frame (default: the tool frame)")
    p.add_argument(
        "--orientation-bins",
        type=int,
        default=None,
        metavar="B",
        help="orientation bins per cell for the reachability index (default: off)",
    )
    p.add_argument("--sampler", choices=["uniform", "sobol", "halton"], default="uniform")
    p.add_argument("--json", action="store_true", help="print JSON (SI units)")
    p.set_defaults(func=cmd_workspace)

    p = sub.add_parser("report", help="HTML + JSON workspace and singularity report")
    add_robot_argument(p)
    add_sampling(p, samples=defaults.samples, resolution=defaults.resolution)
    p.add_argument(
        "--orientation-bins",
        type=int,
        default=defaults.orientation_bins,
        metavar="B",
        help=f"orientation bins of the reachability index (default {defaults.orientation_bins})",
    )
    p.add_argument(
        "--map-resolution",
        type=int,
        default=defaults.map_resolution,
        metavar="N",
        help=f"grid points per axis of the singularity maps (default {defaults.map_resolution})",
    )
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="output folder")
    p.add_argument("--force", action="store_true", help="write into a folder that is not empty")
    p.add_argument("--no-scene", action="store_true", help="do not write the 3-D scene.html")
    p.set_defaults(func=cmd_report)





def add_sampling(p: argparse.ArgumentParser, *, samples: int, resolution: float) -> None:
    p.add_argument(
        "--samples",
        type=int,
        default=samples,
        metavar="N",
        help=f"configurations to sample (default {samples:,})",
    )
    p.add_argument(
        "--resolution",
        type=float,
        default=resolution,
        metavar="M",
        help=f"voxel edge [m] (default {resolution})",
    )
    p.add_argument("--seed", type=int, default=0, metavar="S", help="random seed (default 0)")
    p.add_argument(
        "--self-collision", action="store_true", help="drop self-colliding configurations"
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    add_resource_options(p)


