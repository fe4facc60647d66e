"""The workspace and singularity report: ``DIR/index.html`` (self-contained), ``DIR/report.json``.

The report renders results computed by :mod:`manip.workspace`, :mod:`manip.singularity` and
:mod:`manip.kinematics`; it computes nothing of its own. ``report.json`` holds every number the
HTML shows, follows the JSON Schema shipped as ``manip/render/report/schema.json``
(:data:`SCHEMA_PATH`),
and is byte-identical for the same robot, options and seed on the same software versions (it
carries no timestamps or timings).
"""

from __future__ import annotations

import base64
import json
import math
from dataclasses import asdict, dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.safety import atomic_dir, check_output_dir, safe_filename

SCHEMA_ID = "manip-report/1"
SCHEMA_PATH = Path(__file__).with_name("schema.json")


@dataclass(frozen=True)
class ReportOptions:
    """Settings of a report (all written into it, so it can be reproduced).

    Attributes:
        samples: Workspace samples.
        resolution: Voxel (pixel) edge [m] of the workspace grid.
        seed: Seed of every random draw.
        orientation_bins: Orientation bins of the reachability index (approach directions).
        map_resolution: Grid points per axis of each singularity map.
        distribution_samples: Configurations sampled for the singularity statistics.
        near_tol: Inverse-condition threshold of "near a singularity".
        task: Task space (default: by arm, see :func:`manip.singularity.default_task`).
        self_collision: Drop self-colliding samples from the workspace.
        progress: Progress bars on a terminal (``None``: when stderr is a terminal).
        tolerance: Keep doubling the workspace samples until the volume estimate is stable
            within this relative change (``None``: draw ``samples``); see
            :class:`~manip.workspace.WorkspaceOptions`. The report says whether it was met.
        max_samples: With ``tolerance``: the most workspace samples.
        max_time: With ``tolerance``: the most seconds of workspace sampling.
    """

    samples: int = 5_000_000
    resolution: float = 0.04
    seed: int = 0
    orientation_bins: int = 64
    map_resolution: int = 200
    distribution_samples: int = 100_000
    near_tol: float = 0.01
    task: str | None = None
    self_collision: bool = False
    progress: bool | None = None
    tolerance: float | None = None
    max_samples: int | None = None
    max_time: float | None = None

    def __post_init__(self) -> None:
        for name in ("samples", "orientation_bins", "map_resolution", "distribution_samples"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise InvalidInput(f"{name} must be a positive integer, got {value!r}")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise InvalidInput(f"seed must be a non-negative integer, got {self.seed!r}")
        if not (isinstance(self.resolution, (int, float)) and 0 < self.resolution < math.inf):
            raise InvalidInput(f"resolution must be a positive length [m], got {self.resolution!r}")
        if self.map_resolution < 3:
            raise InvalidInput("map_resolution must be at least 3")
        from manip.workspace import WorkspaceOptions

        caps = WorkspaceOptions(
            samples=self.samples,
            tolerance=self.tolerance,
            max_samples=self.max_samples,
            max_time=self.max_time,
        )
        object.__setattr__(self, "tolerance", caps.tolerance)
        object.__setattr__(self, "max_samples", caps.max_samples)
        object.__setattr__(self, "max_time", caps.max_time)


@dataclass
class Report:
    """A built report: its JSON data and its figures (PNG bytes by id).

    ``results`` keeps the result objects the 3-D scene draws (``workspace``: the
    :class:`~manip.workspace.WorkspaceResult`, ``nearest``: the nearest singularities found);
    they are not part of ``report.json``.
    """

    data: dict[str, Any]
    figures: dict[str, bytes] = field(default_factory=dict)
    urdf: str | None = None
    results: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def json_text(self) -> str:
        """``report.json``'s text (sorted keys, fixed float formatting)."""
        return json.dumps(self.data, indent=1, sort_keys=True, allow_nan=False) + "\n"


# ---------------------------------------------------------------------- helpers
def _f(x: Any) -> float | None:
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def _floats(values: Any) -> list[float | None]:
    return [_f(v) for v in np.asarray(values, dtype=float).ravel()]


def _robot_info(robot: Robot, urdf_file: str | None) -> dict[str, Any]:
    kinds = robot.joint_types()
    joints = []
    for name, kind, joint in zip(robot.joint_names, kinds, list(robot.model.joints)[1:]):
        one = joint.nq == 1
        joints.append(
            {
                "name": name,
                "type": kind,
                "lower": _f(robot.model.lowerPositionLimit[joint.idx_q]) if one else None,
                "upper": _f(robot.model.upperPositionLimit[joint.idx_q]) if one else None,
                "velocity": _f(robot.model.velocityLimit[joint.idx_v]),
                "effort": _f(robot.model.effortLimit[joint.idx_v]),
            }
        )
    dh = None
    if robot.dh is not None:
        dh = {
            "convention": robot.dh.convention,
            "rows": [
                {
                    "joint": link.joint,
                    "alpha": link.alpha,
                    "a": link.a,
                    "d": link.d,
                    "theta": link.theta,
                }
                for link in robot.dh.links
            ],
            "base": [_floats(row) for row in robot.dh.base],
            "tool": [_floats(row) for row in robot.dh.tool],
        }
    return {
        "name": robot.name,
        "description": robot.description,
        "dof": robot.dof,
        "tool_frame": robot.tool_frame,
        "joints": joints,
        "dh": dh,
        "urdf_file": urdf_file,
    }


def _map_configuration(robot: Robot) -> tuple[str, np.ndarray]:
    """The named configuration the singularity maps fix the other joints at: the first of
    ``qn``, ``ready``, ``zero`` that is not itself singular (else ``zero``)."""
    from manip.singularity import analyse

    for name in ("qn", "ready", *robot.configurations):
        if name in robot.configurations:
            q = robot.configuration(name)
            if robot.limit_violation(q) == "" and not analyse(robot, q).singular:
                return name, q
    return "zero", robot.configuration("zero")


def _map_joint_pairs(robot: Robot) -> list[tuple[int, int]]:
    from manip.singularity import has_spherical_wrist

    if robot.nv < 2 or robot.nq != robot.nv:
        return []
    if robot.nv == 2:
        return [(0, 1)]
    pairs = [(1, 2)]  # the arm joints θ2, θ3: elbow and shoulder singularities
    if robot.nv >= 5 or has_spherical_wrist(robot):
        pairs.append((3, 4))  # θ4, θ5: the wrist
    return pairs


def _singular_record(report: Any) -> dict[str, Any]:
    m = report.measures
    return {
        "q": report.q,
        "singular": report.singular,
        "kinds": report.kinds,
        "rank": m.rank,
        "sigma_min": _f(m.sigma_min),
        "manipulability": _f(m.manipulability),
        "inverse_condition": _f(m.inverse_condition),
        "factors": {k: _f(v) for k, v in report.factors.items()},
    }


# ---------------------------------------------------------------------- build
def build_report(robot: Robot, options: ReportOptions | None = None) -> Report:
    """Compute everything the report shows and render its figures.

    Args:
        robot: The robot.
        options: Settings (defaults: :class:`ReportOptions`).

    Returns:
        The :class:`Report` (write it with :func:`write_report`).
    """
    from manip.kinematics import fk
    from manip.render import figures as plots
    from manip.singularity import analyse, default_task, distribution, nearest_singularity
    from manip.singularity import singularity_map as make_map
    from manip.spatial import matrix_to_rpy
    from manip.version import __version__
    from manip.workspace import compute_workspace

    options = options or ReportOptions()
    task = options.task or default_task(robot)
    urdf_file = safe_filename(robot.name, ".urdf") if (robot.urdf or robot.urdf_path) else None
    figures: dict[str, bytes] = {}
    captions: list[dict[str, str]] = []

    def add_figure(key: str, figure: Any, title: str, caption: str) -> None:
        figures[key] = plots.png_bytes(figure)
        captions.append({"id": key, "title": title, "caption": caption})

    # Named configurations and their poses
    configurations = []
    for name, q in robot.configurations.items():
        T = fk(robot, q, limits="ignore")
        single = analyse(robot, q, task=task)
        configurations.append(
            {
                "name": name,
                "q": _floats(q),
                "within_limits": robot.limit_violation(q) == "",
                "position": _floats(T[:3, 3]),
                "rpy": _floats(matrix_to_rpy(T[:3, :3])),
                "singularity": _singular_record(single),
            }
        )

    # Workspace
    ws = compute_workspace(
        robot,
        samples=options.samples,
        resolution=options.resolution,
        seed=options.seed,
        orientation_bins=options.orientation_bins,
        task=task,
        self_collision=options.self_collision,
        progress=options.progress,
        keep_points=min(options.samples, 60_000),
        tolerance=options.tolerance,
        max_samples=options.max_samples,
        max_time=options.max_time,
    )
    workspace = ws.to_dict()
    add_figure(
        "points",
        plots.workspace_points_figure(ws),
        "Reached positions",
        "A subsample of the reached positions of the tool frame, projected on the base planes "
        "and coloured by manipulability.",
    )
    add_figure(
        "convergence",
        plots.workspace_convergence_figure(ws),
        "Convergence of the estimate",
        "Left: the estimate after N/16 … N samples at the chosen resolution. Right: with all "
        "samples, at coarser and finer cells (finer cells need more samples to fill).",
    )
    sections = []
    planes = [("z", 0.0)] if ws.planar else [("z", _plane(ws, 2)), ("y", _plane(ws, 1))]
    for axis, value in planes:
        for quantity in ("reachability", "manipulability_mean"):
            key = f"section_{axis}_{quantity}"
            add_figure(
                key,
                plots.workspace_section_figure(ws, axis, value, quantity),
                f"Cross-section {'in the plane' if ws.planar else f'{axis} = {value:+.3f} m'}: "
                f"{plots.WORKSPACE_LABELS[quantity]}",
                "Blank cells are not reached. The reachability index is the fraction of the "
                f"{ws.orientation_bins} orientation bins reached in a cell ({ws.orientation}).",
            )
            sections.append({"figure": key, "axis": axis, "value": _f(value), "quantity": quantity})
    add_figure(
        "histogram",
        plots.manipulability_histogram_figure(ws),
        "Manipulability distribution",
        f"Over the {ws.samples_kept:,} kept workspace samples, task '{ws.task}'.",
    )

    # Singularities
    map_name, q_map = _map_configuration(robot)
    maps = []
    for i, j in _map_joint_pairs(robot):
        smap = make_map(robot, (i, j), resolution=options.map_resolution, q_fixed=q_map, task=task)
        key = f"map_{i + 1}_{j + 1}"
        add_figure(
            key,
            plots.singularity_map_figure(smap),
            f"Singularity map over {smap.joint_names[0]} × {smap.joint_names[1]}",
            f"Other joints at '{map_name}'. "
            + (
                f"White curves: the singular set (det J = 0), each crossing of the grid "
                f"bisected to {smap.bisection_tol:g} rad."
                if "det" in smap.values
                else "The task Jacobian is not square: white dots are the isolated singular "
                f"configurations, located by minimising σ_min (below {smap.tol:g}) from the "
                "grid's local minima."
            ),
        )
        ic = smap.values["inverse_condition"]
        curve_points = [c[:: max(1, len(c) // 8)] for c in smap.curves]
        maps.append(
            {
                "figure": key,
                "joints": [i, j],
                "joint_names": list(smap.joint_names),
                "configuration": map_name,
                "q_fixed": _floats(smap.q_fixed),
                "resolution": options.map_resolution,
                "curves": len(smap.curves),
                "points": len(smap.points),
                "everywhere_singular": smap.everywhere_singular,
                "inverse_condition_median": _f(np.median(ic)),
                "inverse_condition_max": _f(np.max(ic)),
                "curve_samples": [[_floats(p) for p in c] for c in curve_points],
            }
        )
    dist = distribution(
        robot,
        samples=options.distribution_samples,
        seed=options.seed,
        task=task,
        near_tol=options.near_tol,
    )
    found = []
    nearest = []
    for name, q in robot.configurations.items():
        if robot.limit_violation(q) != "":
            continue
        near = nearest_singularity(robot, q, task=task, seed=options.seed)
        nearest.append(near)
        found.append(
            {
                "from": name,
                "success": near.success,
                "distance": _f(near.distance),
                "singularity": _singular_record(near.report),
            }
        )
    singularity = {
        "task": task,
        "map_configuration": map_name,
        "maps": maps,
        "distribution": {
            "samples": dist.samples,
            "near_tol": dist.near_tol,
            "fraction_near": _f(dist.fraction_near),
            "percentiles": dist.percentiles,
        },
        "nearest": found,
    }
    data = {
        "schema": SCHEMA_ID,
        "manip_version": __version__,
        "robot": _robot_info(robot, urdf_file),
        "settings": {k: v for k, v in {**asdict(options), "task": task}.items() if k != "progress"},
        "versions": ws.settings.get("versions", {}),
        "configurations": configurations,
        "workspace": workspace,
        "cross_sections": sections,
        "singularity": singularity,
        "figures": captions,
    }
    urdf = robot.urdf
    if urdf is None and robot.urdf_path is not None:
        urdf = robot.urdf_path.read_text(encoding="utf-8")
    results = {"workspace": ws, "nearest": nearest}
    return Report(_clean(data), figures, urdf, results)


def _plane(ws: Any, axis: int) -> float:
    """The plane through the base origin, or through the middle of the reached cells when the
    base origin lies outside the grid along that axis."""
    lo = ws.grid.origin[axis]
    hi = lo + ws.grid.shape[axis] * ws.grid.resolution
    if lo <= 0.0 < hi:
        return 0.0
    return float(0.5 * (lo + hi))


def _clean(obj: Any) -> Any:
    """Plain JSON types, NaN/inf as ``None`` (numpy scalars and tuples converted)."""
    if isinstance(obj, dict):
        return {str(k): _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if isinstance(obj, (np.bool_, bool)):
        return bool(obj)
    if isinstance(obj, (np.integer,)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return _f(obj)
    if isinstance(obj, np.ndarray):
        return _clean(obj.tolist())
    return obj


# ---------------------------------------------------------------------- write
def _format_deg(x: float | None, digits: int = 2) -> str:
    """An angle [rad] in degrees; rounding noise (|x| < 1e-9 rad) shows as 0."""
    if x is None:
        return "—"
    value = 0.0 if abs(x) < 1e-9 else math.degrees(x)
    return f"{value:.{digits}f}".rstrip("0").rstrip(".") + "°"


def _format_q(q: list[float], joints: list[dict[str, Any]], digits: int = 1) -> str:
    """Joint values for display: revolute (and continuous) in degrees, prismatic in metres."""
    parts = []
    for value, joint in zip(q, joints):
        if joint["type"] == "prismatic":
            parts.append(f"{value:.{digits + 2}f} m")
        else:
            parts.append(f"{0.0 if abs(value) < 1e-9 else math.degrees(value):.{digits}f}")
    return ", ".join(parts)


def render_html(report: Report, scene: str | None = None) -> str:
    """The self-contained HTML page (figures embedded as data URIs); ``scene`` is the file name
    of the 3-D scene written next to it, linked from the page."""
    import jinja2

    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(Path(__file__).parent)),
        autoescape=jinja2.select_autoescape(["html"]),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters["deg"] = _format_deg
    env.filters["num"] = lambda x, digits=4: "—" if x is None else f"{x:.{digits}g}"
    env.filters["fixed"] = lambda x, digits=4: "—" if x is None else f"{x:.{digits}f}"
    env.filters["pct"] = lambda x: "—" if x is None else f"{100 * x:.2f} %"
    env.filters["qfmt"] = _format_q
    images = {
        k: "data:image/png;base64," + base64.b64encode(v).decode()
        for k, v in report.figures.items()
    }
    template = env.get_template("template.html")
    return template.render(r=report.data, images=images, scene=scene)


def write_report(
    robot: Robot,
    out_dir: str | Path,
    options: ReportOptions | None = None,
    *,
    force: bool = False,
    scene: bool = True,
) -> Path:
    """Build the report and write ``out_dir/index.html``, ``report.json`` and the URDF.

    Args:
        robot: The robot.
        out_dir: Output folder (created if missing). Everything is written into a temporary
            sibling first and moved in when complete (:func:`manip.safety.atomic_dir`): an
            interrupted or failed run leaves no half report and no empty folder.
        options: Settings.
        force: Write into a folder that is not empty (files of the same names are replaced,
            others are left alone).
        scene: Also write the 3-D scene ``out_dir/scene.html`` (:func:`write_scene`) and link
            it from the page; ``report.json`` is the same either way.

    Returns:
        The path of ``index.html``.

    Raises:
        OutputExists: ``out_dir`` is not empty and ``force`` is false, or is a file.
    """
    out = check_output_dir(out_dir, force=force)
    report = build_report(robot, options)
    html = render_html(report, SCENE_FILE if scene else None)
    with atomic_dir(out, force=force) as folder:
        if scene:
            write_scene(robot, report, folder / SCENE_FILE)
        (folder / "report.json").write_text(report.json_text(), encoding="utf-8")
        (folder / "index.html").write_text(html, encoding="utf-8")
        urdf_file = report.data["robot"]["urdf_file"]
        if urdf_file and report.urdf is not None:
            (folder / urdf_file).write_text(report.urdf, encoding="utf-8")
    return out / "index.html"


# ---------------------------------------------------------------------- 3-D scene
#: File name of the scene :func:`write_report` writes next to ``index.html``.
SCENE_FILE = "scene.html"


def write_scene(robot: Robot, report: Report, path: str | Path) -> Path:
    """Write the report's 3-D scene (:class:`manip.render.scene.Scene`, one self-contained HTML
    file).

    It shows the arm at the configuration the singularity maps hold the other joints at, with
    its frames, the workspace samples the report kept coloured by manipulability (the half
    facing the camera cut away), the velocity ellipsoid of the tool there and the nearest
    singular configurations found from the named configurations. Everything comes from
    ``report`` (built by :func:`build_report`); nothing is computed again.

    Raises:
        InvalidInput: ``report`` does not carry its results (it was not built by
            :func:`build_report` in this process).
    """
    from manip.render.scene import Scene

    ws = report.results.get("workspace")
    if ws is None:
        raise InvalidInput("this report carries no workspace result to draw (build_report)")
    name = report.data["singularity"]["map_configuration"]
    q = robot.configuration(name) if name in robot.configurations else robot.configuration("zero")
    scene = Scene(robot, title=f"{robot.name}: workspace and singularities")
    scene.add_configuration(q, name=name)
    scene.add_workspace(ws, color_by="manipulability", cut=None if ws.planar else "y-")
    try:
        scene.add_ellipsoids(q)
    except InvalidInput:
        pass  # the tool cannot move at q (a degenerate arm): there is no ellipsoid to draw
    nearest = [n for n in report.results.get("nearest", []) if n.success]
    if nearest:
        scene.add_singular_configurations(nearest)
    return scene.save(path)


def schema() -> dict[str, Any]:
    """The JSON Schema of ``report.json``."""
    return json.loads(resources.files(__package__).joinpath("schema.json").read_text("utf-8"))


__all__ = [
    "Report",
    "ReportOptions",
    "SCHEMA_PATH",
    "build_report",
    "render_html",
    "schema",
    "write_report",
    "write_scene",
]
