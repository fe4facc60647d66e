"""``manip workspace`` and ``manip report``."""

from __future__ import annotations

import argparse
import json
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

#: The Python names of the convergence options, and the command line's.
_FLAGS = {"max_samples": "--sample-cap", "max_time": "--max-time", "tolerance": "--tolerance"}


def _workspace_options(args: argparse.Namespace) -> dict[str, Any]:
    return {
        "samples": args.samples,
        "resolution": args.resolution,
        "seed": args.seed,
        "progress": False if args.quiet else None,
    }


def _convergence_options(args: argparse.Namespace) -> dict[str, Any]:
    """``tolerance``, ``max_samples`` and ``max_time`` from ``--tolerance``, ``--sample-cap``
    and ``--max-time``, checked here so that a message names the flag.

    Raises:
        InvalidInput: a bad value, or a cap without ``--tolerance``.
    """
    from manip.errors import InvalidInput
    from manip.workspace import WorkspaceOptions

    given = {
        "tolerance": args.tolerance,
        "max_samples": args.sample_cap,
        "max_time": args.max_time,
    }
    if all(v is None for v in given.values()):
        return given
    samples = args.samples if isinstance(args.samples, int) and args.samples >= 1 else 1
    try:  # (a bad --samples is left to the command's own checks, and their message)
        WorkspaceOptions(samples=samples, **given)
    except InvalidInput as exc:
        message = str(exc)
        for name, flag in _FLAGS.items():
            message = message.replace(name, flag)
        raise InvalidInput(message) from None
    return given


def _convergence_line(result: Any) -> tuple[str, str | None]:
    """The ``tolerance`` line of the text output and, when the tolerance was not met, the
    warning for stderr."""
    change = "—" if result.last_change is None else f"{100 * result.last_change:+.2f} %"
    tol = f"{100 * result.tolerance:g} %"
    if result.converged:
        line = f"converged at {result.samples:,} samples (last change {change})"
        return f"  tolerance      {tol}: {line}", None
    cap = {"max_samples": "the sample cap", "max_time": "the time cap"}.get(
        result.stopped_by or "", str(result.stopped_by)
    )
    text = (
        f"not converged: stopped by {cap} at {result.samples:,} samples with the last change "
        f"{change} (tolerance {tol}, sampling error "
        f"{100 * result.sampling_error / max(abs(result.measure or 0.0), 1e-300):.2f} %)"
    )
    return f"  tolerance      {tol}: NOT CONVERGED, {text.removeprefix('not converged: ')}", text


def cmd_workspace(args: argparse.Namespace) -> int:
    from manip.workspace import compute_workspace

    caps = _convergence_options(args)
    robot = load_robot(args)
    result = compute_workspace(
        robot,
        **_workspace_options(args),
        **caps,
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
        "occupancy_estimate": data["occupancy_estimate"],
        "discretisation_error": data["discretisation_error"],
        "sampling_error": data["sampling_error"],
        "last_change": data["last_change"],
        "tolerance": data["tolerance"],
        "converged": data["converged"],
        "stopped_by": data["stopped_by"],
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
    status = 1 if result.converged is False else 0  # a tolerance not met: a negative answer
    warning = _convergence_line(result)[1] if result.tolerance is not None else None
    if args.json:
        print(to_json(headline))
        if warning:
            print(f"manip workspace: warning: {warning}", file=sys.stderr)
        return status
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
    print(
        f"  error bar      {fmt(data['discretisation_error'], '.2g')} {unit} from the cells, "
        f"{fmt(data['sampling_error'], '.2g')} {unit} from the sampling; the occupied cells "
        f"alone give {fmt(data['occupancy_estimate'])} {unit}"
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
    if result.tolerance is not None:
        print(_convergence_line(result)[0])
    if warning:
        print(f"manip workspace: warning: {warning}", file=sys.stderr)
    return status


def cmd_report(args: argparse.Namespace) -> int:
    from manip.render.report import ReportOptions, write_report

    caps = _convergence_options(args)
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
        **caps,
    )
    path = write_report(robot, out, options, force=args.force, scene=not args.no_scene)
    scene = "" if args.no_scene else f", {describe_path(out / 'scene.html')}"
    print(
        f"wrote {describe_path(path)}, {describe_path(out / 'report.json')}{scene}",
        file=sys.stderr,
    )
    if options.tolerance is None:
        return 0
    ws = json.loads((out / "report.json").read_text(encoding="utf-8"))["workspace"]
    if ws["converged"]:
        return 0
    change = "—" if ws["last_change"] is None else f"{100 * ws['last_change']:+.2f} %"
    print(
        f"manip report: warning: the workspace volume did not converge: stopped by "
        f"{ws['stopped_by']} at {ws['samples']:,} samples with the last change {change} "
        f"(tolerance {100 * options.tolerance:g} %)",
        file=sys.stderr,
    )
    return 1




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
    add_convergence(p)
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
    add_convergence(p)
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="output folder")
    p.add_argument("--force", action="store_true", help="write into a folder that is not empty")
    p.add_argument("--no-scene", action="store_true", help="do not write the 3-D scene.html")
    p.set_defaults(func=cmd_report)





def add_convergence(p: argparse.ArgumentParser) -> None:
    """``--tolerance``, ``--sample-cap`` and ``--max-time``."""
    p.add_argument(
        "--tolerance",
        type=float,
        default=None,
        metavar="REL",
        help="keep doubling the samples until the volume estimate changes by at most REL "
        "(relative, e.g. 0.01) from the previous count; exit status 1 when a cap stops it first",
    )
    p.add_argument(
        "--sample-cap",
        type=int,
        default=None,
        metavar="N",
        help="with --tolerance: the most samples to draw (default 32 × --samples; "
        "--max-samples still refuses larger requests)",
    )
    p.add_argument(
        "--max-time",
        type=float,
        default=None,
        metavar="S",
        help="with --tolerance: the most seconds to spend drawing (default: no time cap)",
    )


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


