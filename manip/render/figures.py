"""Figures (matplotlib, headless Agg backend): they draw results, they compute nothing."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from manip.singularity import SingularityMap
    from manip.trajectory.record import TrajectoryRecord

LABELS = {
    "sigma_min": "smallest singular value σ_min",
    "manipulability": "manipulability √det(J Jᵀ)",
    "inverse_condition": "inverse condition σ_min/σ_max",
    "det": "det J",
}


def pyplot() -> Any:
    """matplotlib's pyplot on the Agg backend (no display), imported on first use."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def png_bytes(fig: Any, dpi: int = 100) -> bytes:
    """Render a figure to PNG bytes and close it.

    The PNG carries no software tag or timestamp, so the same figure gives the same bytes.
    """
    import io

    plt = pyplot()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi, metadata={"Software": None})
    plt.close(fig)
    return buffer.getvalue()


def singularity_map_figure(smap: SingularityMap, measure: str = "inverse_condition") -> Any:
    """Heat map of one measure over the map's grid, singular curves in white, points as dots.

    Args:
        smap: The map.
        measure: One of the map's values (``sigma_min``, ``manipulability``,
            ``inverse_condition``, ``det``).

    Returns:
        The matplotlib Figure (close it after saving).
    """
    from manip.errors import InvalidInput

    if measure not in smap.values:
        raise InvalidInput(f"unknown measure {measure!r} (valid: {', '.join(smap.values)})")
    plt = pyplot()
    deg = 180.0 / np.pi
    fig, ax = plt.subplots(figsize=(6.4, 5.2), layout="constrained")
    x, y = smap.x * deg, smap.y * deg
    values = smap.values[measure]
    cmap = "RdBu_r" if measure == "det" else "viridis"
    kwargs = {}
    if measure == "det":
        bound = float(np.abs(values).max()) or 1.0
        kwargs = {"vmin": -bound, "vmax": bound}
    mesh = ax.pcolormesh(x, y, values, shading="auto", cmap=cmap, **kwargs)
    fig.colorbar(mesh, ax=ax, label=LABELS.get(measure, measure))
    for k, curve in enumerate(smap.curves):
        ax.plot(
            curve[:, 0] * deg,
            curve[:, 1] * deg,
            color="white",
            lw=1.6,
            label="singular set (det J = 0)" if k == 0 else None,
        )
        ax.plot(curve[:, 0] * deg, curve[:, 1] * deg, color="black", lw=0.6)
    if smap.points:
        pts = np.array(smap.points) * deg
        ax.scatter(
            pts[:, 0],
            pts[:, 1],
            s=30,
            c="white",
            edgecolors="black",
            zorder=3,
            label="singular configurations",
        )
    if smap.curves or smap.points:
        ax.legend(loc="upper right", fontsize=8, framealpha=0.8)
    ax.set_xlabel(f"{smap.joint_names[0]} [°]")
    ax.set_ylabel(f"{smap.joint_names[1]} [°]")
    ax.set_title(f"{smap.robot}: {LABELS.get(measure, measure)}, task {smap.task}", fontsize=10)
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(y[0], y[-1])
    return fig


# ---------------------------------------------------------------------- workspace figures
if TYPE_CHECKING:  # pragma: no cover
    from manip.workspace import WorkspaceResult

WORKSPACE_LABELS = {
    "occupancy": "reached",
    "count": "samples per cell",
    "reachability": "reachability index (fraction of orientation bins)",
    "manipulability_mean": "mean manipulability",
    "manipulability_max": "largest manipulability",
    "margin": "joint-limit margin (0 at a limit, 1 mid-range)",
}

WORKSPACE_TITLES = {
    "occupancy": "reached cells",
    "count": "samples per cell",
    "reachability": "reachability index",
    "manipulability_mean": "mean manipulability",
    "manipulability_max": "largest manipulability",
    "margin": "joint-limit margin",
}

_SECTION_AXES = {"x": ("y", "z"), "y": ("x", "z"), "z": ("x", "y")}


def workspace_section_figure(
    result: WorkspaceResult,
    axis: str = "z",
    value: float = 0.0,
    quantity: str = "occupancy",
    *,
    ax: Any = None,
) -> Any:
    """One cross-section of a workspace as an image (:meth:`WorkspaceResult.cross_section`).

    Args:
        result: The workspace.
        axis: Normal of the plane (``"z"`` only for planar arms).
        value: Position of the plane along ``axis`` [m].
        quantity: A per-cell map (``occupancy``, ``count``, ``reachability``,
            ``manipulability_mean``, ``manipulability_max``, ``margin``).
        ax: Draw into this Axes (the figure is then the Axes' figure).

    Returns:
        The matplotlib Figure.
    """
    plt = pyplot()
    image, extent = result.cross_section(axis, value, quantity)
    if ax is None:
        fig, ax = plt.subplots(figsize=(6.0, 5.0), layout="constrained")
    else:
        fig = ax.figure
    data = np.ma.masked_invalid(np.asarray(image, dtype=float))
    if quantity in ("occupancy", "count"):
        data = np.ma.masked_equal(data, 0.0)
    cmap = {"occupancy": "Blues", "reachability": "magma", "margin": "cividis"}.get(
        quantity, "viridis"
    )
    unit_range = quantity in ("occupancy", "reachability", "margin")
    kwargs: dict[str, Any] = {"vmin": 0.0, "vmax": 1.0} if unit_range else {}
    mesh = ax.imshow(
        data, origin="lower", extent=extent, cmap=cmap, interpolation="nearest", **kwargs
    )
    if quantity != "occupancy":
        fig.colorbar(mesh, ax=ax, label=WORKSPACE_LABELS.get(quantity, quantity), shrink=0.85)
    first, second = _SECTION_AXES[axis] if not result.planar else ("x", "y")
    ax.set_xlabel(f"{first} [m]")
    ax.set_ylabel(f"{second} [m]")
    ax.set_aspect("equal")
    where = "its plane" if result.planar else f"{axis} = {value:g} m"
    ax.set_title(f"{result.robot}: {WORKSPACE_TITLES.get(quantity, quantity)}, {where}", fontsize=9)
    return fig


def workspace_sections_figure(
    result: WorkspaceResult,
    quantity: str = "occupancy",
    point: tuple[float, float, float] = (0.0, 0.0, 0.0),
) -> Any:
    """Three orthogonal cross-sections through ``point`` [m] (one image for planar arms)."""
    plt = pyplot()
    if result.planar:
        return workspace_section_figure(result, "z", 0.0, quantity)
    fig, axes = plt.subplots(1, 3, figsize=(14.0, 4.6), layout="constrained")
    for ax, axis, value in zip(axes, ("z", "y", "x"), (point[2], point[1], point[0])):
        workspace_section_figure(result, axis, value, quantity, ax=ax)
    return fig


def workspace_points_figure(result: WorkspaceResult, *, max_points: int = 50_000) -> Any:
    """The kept positions projected on the XY, XZ and YZ planes, coloured by manipulability."""
    plt = pyplot()
    pts = result.points[:max_points]
    colour = None
    if result.point_manipulability is not None:
        colour = result.point_manipulability[:max_points]
    views = [(0, 1)] if result.planar else [(0, 1), (0, 2), (1, 2)]
    fig, axes = plt.subplots(
        1, len(views), figsize=(4.8 * len(views), 4.4), layout="constrained", squeeze=False
    )
    sc = None
    for ax, (i, j) in zip(axes[0], views):
        sc = ax.scatter(pts[:, i], pts[:, j], s=0.3, c=colour, cmap="viridis", linewidths=0)
        ax.set_xlabel(f"{'xyz'[i]} [m]")
        ax.set_ylabel(f"{'xyz'[j]} [m]")
        ax.set_aspect("equal")
    if colour is not None and sc is not None:
        fig.colorbar(sc, ax=list(axes[0]), label=f"manipulability ({result.task})", shrink=0.85)
    fig.suptitle(f"{result.robot}: {len(pts):,} reached positions of {result.frame!r}", fontsize=10)
    return fig


def manipulability_histogram_figure(results: WorkspaceResult | list[WorkspaceResult]) -> Any:
    """Manipulability histograms (fraction of the kept samples per bin), one line per result."""
    plt = pyplot()
    items = results if isinstance(results, list) else [results]
    fig, ax = plt.subplots(figsize=(6.4, 4.2), layout="constrained")
    for res in items:
        if res.histogram is None:
            continue
        counts, edges = res.histogram
        total = max(int(counts.sum()), 1)
        ax.stairs(counts / total, edges, label=f"{res.robot} ({res.task})", lw=1.4)
    ax.set_xlabel("manipulability √det(J Jᵀ)")
    ax.set_ylabel("fraction of samples")
    ax.set_xlim(left=0.0)
    ax.legend(fontsize=8)
    ax.set_title("manipulability over the sampled joint space", fontsize=10)
    return fig


def workspace_convergence_figure(results: WorkspaceResult | list[WorkspaceResult]) -> Any:
    """Volume (area) estimates against the sample count and against the resolution."""
    plt = pyplot()
    items = results if isinstance(results, list) else [results]
    fig, (left, right) = plt.subplots(1, 2, figsize=(11.0, 4.2), layout="constrained")
    for res in items:
        if res.convergence is None:
            continue
        rows = res.convergence.by_samples
        left.plot([r.samples for r in rows], [r.volume for r in rows], "o-", label=res.robot)
        rows = res.convergence.by_resolution
        right.plot(
            [r.resolution * 100 for r in rows], [r.volume for r in rows], "s-", label=res.robot
        )
    unit = "area [m²]" if items and items[0].planar else "volume [m³]"
    left.set_xscale("log")
    left.set_xlabel("samples")
    left.set_ylabel(unit)
    left.set_title("at the requested resolution", fontsize=9)
    right.set_xlabel("cell edge [cm]")
    right.set_ylabel(unit)
    right.set_title("with every sample", fontsize=9)
    right.invert_xaxis()
    for ax in (left, right):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return fig


def workspace_profiles_figure(
    names: list[str],
    images: list[np.ndarray],
    extent: tuple[float, float, float, float],
    label: str,
    *,
    xlabel: str = "distance from axis 1 [m]",
    ylabel: str = "height above the shoulder [m]",
    vmin: float | None = 0.0,
    vmax: float | None = 1.0,
) -> Any:
    """Side-by-side maps on a shared extent (e.g. reachability by distance and height).

    Args:
        names: One title per map.
        images: Maps ``image[j, i]`` (NaN where nothing was reached), all of one shape.
        extent: ``(x_min, x_max, y_min, y_max)`` [m] of every map.
        label: Colour-bar label.
        xlabel: Horizontal axis label.
        ylabel: Vertical axis label.
        vmin: Lower end of the colour scale (``None``: from the data).
        vmax: Upper end.
    """
    plt = pyplot()
    fig, axes = plt.subplots(
        1, len(images), figsize=(4.6 * len(images), 4.6), layout="constrained", squeeze=False
    )
    mesh = None
    for ax, name, image in zip(axes[0], names, images):
        data = np.ma.masked_invalid(np.asarray(image, dtype=float))
        mesh = ax.imshow(
            data,
            origin="lower",
            extent=extent,
            cmap="magma",
            vmin=vmin,
            vmax=vmax,
            interpolation="nearest",
        )
        ax.set_title(name, fontsize=10)
        ax.set_xlabel(xlabel)
        ax.set_aspect("equal")
    axes[0][0].set_ylabel(ylabel)
    if mesh is not None:
        fig.colorbar(mesh, ax=list(axes[0]), label=label, shrink=0.85)
    return fig


def best_of_figure(
    names: list[str],
    best: np.ndarray,
    extent: tuple[float, float, float, float],
    title: str,
    *,
    xlabel: str = "distance from axis 1 [m]",
    ylabel: str = "height above the shoulder [m]",
) -> Any:
    """A categorical map: which of ``names`` wins in each cell (``best[j, i]`` an index into
    ``names``, −1 where none reaches)."""
    plt = pyplot()
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    colours = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"][: len(names)]
    fig, ax = plt.subplots(figsize=(6.4, 5.2), layout="constrained")
    data = np.ma.masked_less(np.asarray(best, dtype=float), 0.0)
    ax.imshow(
        data,
        origin="lower",
        extent=extent,
        cmap=ListedColormap(colours),
        vmin=-0.5,
        vmax=len(names) - 0.5,
        interpolation="nearest",
    )
    ax.legend(
        handles=[Patch(color=c, label=n) for c, n in zip(colours, names)], fontsize=8, loc="best"
    )
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=10)
    return fig


def gravity_map_figure(gmap: Any, joints: list[int] | None = None) -> Any:
    """Heat maps of the gravity torque ``τ_g`` over a :class:`manip.dynamics.GravityMap`'s grid.

    One panel per loaded joint (signed torque, diverging colours centred on 0); where the joint
    has an effort limit, the contour ``|τ_g| = limit`` is drawn in black.

    Args:
        gmap: The map.
        joints: DOF indices to draw (default: every DOF whose peak is at least 0.1 % of the
            largest).

    Returns:
        The matplotlib Figure (close it after saving).
    """
    plt = pyplot()
    deg = 180.0 / np.pi
    torque = np.asarray(gmap.torque)
    if joints is None:
        peak = np.abs(torque).reshape(torque.shape[0], -1).max(axis=1)
        joints = [k for k in range(torque.shape[0]) if peak[k] > 1e-3 * peak.max()]
        joints = joints or [0]
    cols = min(3, len(joints))
    rows = int(np.ceil(len(joints) / cols))
    fig, axes = plt.subplots(
        rows, cols, figsize=(4.3 * cols, 3.6 * rows), squeeze=False, layout="constrained"
    )
    x, y = np.asarray(gmap.x) * deg, np.asarray(gmap.y) * deg
    for ax in axes.ravel()[len(joints) :]:
        ax.set_visible(False)
    for ax, k in zip(axes.ravel(), joints):
        values = torque[k]
        bound = float(np.abs(values).max()) or 1.0
        mesh = ax.pcolormesh(
            x, y, values, shading="auto", cmap="RdBu_r", vmin=-bound, vmax=bound
        )
        fig.colorbar(mesh, ax=ax, label="τ_g [N·m]")
        limit = float(gmap.effort_limit[k])
        if np.isfinite(limit) and bound >= limit:
            ax.contour(x, y, np.abs(values), levels=[limit], colors="black", linewidths=1.2)
        name = gmap.dof_names[k] if k < len(gmap.dof_names) else f"joint {k + 1}"
        ax.set_title(f"{name}: peak {np.abs(values).max():.3g} N·m", fontsize=10)
        ax.set_xlabel(f"{gmap.joint_names[0]} [°]")
        ax.set_ylabel(f"{gmap.joint_names[1]} [°]")
    payload = "" if gmap.payload is None else f", payload {gmap.payload.mass:g} kg"
    fig.suptitle(f"{gmap.robot}: gravity torques{payload}", fontsize=11)
    return fig


def trajectory_figure(record: TrajectoryRecord, *, title: str | None = None) -> Any:
    """Position, velocity, acceleration and torque of every joint, limits shaded.

    One row per joint, one column per quantity; angles are drawn in degrees. The band beyond
    each finite limit is shaded red, so a curve entering it is visibly out of limits.

    Returns:
        The matplotlib Figure (close it after saving; :func:`manip.render.figures.png_bytes` does).
    """
    from manip.trajectory.record import QUANTITIES

    plt = pyplot()
    dof = record.q.shape[1]
    fig, axes = plt.subplots(
        dof,
        4,
        figsize=(13.0, 1.55 * dof + 0.9),
        sharex=True,
        squeeze=False,
        layout="constrained",
    )
    limits = record.limits
    bounds = {
        "q": (limits.lower, limits.upper),
        "qd": (-limits.velocity, limits.velocity),
        "qdd": (-limits.acceleration, limits.acceleration),
        "tau": (-limits.effort, limits.effort),
    }
    for j in range(dof):
        prismatic = record.prismatic[j] if j < len(record.prismatic) else False
        for c, (key, label, unit_r, unit_p) in enumerate(QUANTITIES):
            ax = axes[j, c]
            values = getattr(record, key)[:, j]
            scale = 1.0 if (prismatic or key == "tau") else 180.0 / math.pi
            unit = unit_p if prismatic else unit_r
            if scale != 1.0:
                unit = unit.replace("rad", "°")
            y = values * scale
            ax.plot(record.t, y, color="C0", lw=1.4)
            low, high = (b[j] * scale for b in bounds[key])
            finite = [v for v in (low, high) if math.isfinite(v)]
            data = y[np.isfinite(y)]
            if data.size or finite:
                span = np.concatenate([data, finite]) if finite else data
                lo, hi = float(np.min(span)), float(np.max(span))
                pad = 0.08 * (hi - lo) if hi > lo else max(1.0, abs(hi)) * 0.1
                ax.set_ylim(lo - pad, hi + pad)
                if math.isfinite(high):
                    ax.axhspan(high, hi + pad, color="tab:red", alpha=0.15, lw=0)
                    ax.axhline(high, color="tab:red", lw=0.8, ls="--")
                if math.isfinite(low):
                    ax.axhspan(lo - pad, low, color="tab:red", alpha=0.15, lw=0)
                    ax.axhline(low, color="tab:red", lw=0.8, ls="--")
            ax.grid(True, alpha=0.3)
            ax.tick_params(labelsize=7)
            if j == 0:
                ax.set_title(label, fontsize=10)
            if c == 0:
                name = record.joints[j] if j < len(record.joints) else f"joint {j + 1}"
                ax.set_ylabel(f"{name}\n[{unit}]", fontsize=8)
            else:
                ax.set_ylabel(f"[{unit}]", fontsize=8)
            if j == dof - 1:
                ax.set_xlabel("t [s]", fontsize=8)
    fig.suptitle(
        title or f"{record.robot}: {record.method} trajectory, {record.duration:.3g} s",
        fontsize=11,
    )
    return fig
