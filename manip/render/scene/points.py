"""Workspace clouds: the samples or occupied cells of a workspace result, coloured by a measure.

:class:`WorkspaceDrawing` holds :meth:`~manip.render.scene.Scene.add_workspace`;
:func:`workspace_values` picks the value each point shows and :func:`colorize` turns values into
viridis colours and their :class:`~manip.render.scene.canvas.Legend`.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from manip.errors import InvalidInput
from manip.render.scene import geometry as geo
from manip.render.scene.canvas import Legend, SceneBase
from manip.render.scene.checks import opacity as check_opacity
from manip.render.scene.checks import positive
from manip.render.scene.options import COLOR_BY, CUTS
from manip.spatial import FloatArray

if TYPE_CHECKING:
    from typing import Self

#: Legend titles of the measures a workspace can be coloured by.
TITLES = {
    "manipulability": "manipulability √det(J Jᵀ)",
    "manipulability_mean": "mean manipulability of the cell",
    "manipulability_max": "largest manipulability in the cell",
    "reachability": "reachability index (fraction of orientation bins reached)",
    "margin": "joint-limit margin (0 at a limit, 1 at mid-range)",
    "count": "samples per cell",
}


class WorkspaceDrawing(SceneBase):
    """The workspace drawing of a :class:`~manip.render.scene.Scene`."""

    def add_workspace(
        self,
        result: Any,
        *,
        color_by: str = "manipulability",
        style: str = "points",
        size: float | None = None,
        opacity: float = 1.0,
        max_points: int | None = None,
        cut: str | None = None,
        name: str | None = None,
    ) -> Self:
        """Draw a sampled workspace as a point cloud or as voxels, coloured by a measure.

        Args:
            result: A :class:`~manip.workspace.WorkspaceResult`.
            color_by: ``"manipulability"`` (per sample for points, the cell mean for voxels),
                ``"manipulability_mean"``, ``"manipulability_max"``, ``"reachability"`` (the
                reachability index: needs ``orientation_bins``), ``"margin"`` (joint-limit
                margin), ``"count"`` (samples per cell) or ``"none"``; a point takes its cell's
                value for the per-cell maps.
            style: ``"points"`` (the kept sample positions, ``result.points``) or
                ``"voxels"`` (the occupied cells' centres, drawn as squares one cell wide).
            size: Point size [m] (default: from the spacing of the points, or the cell edge).
            opacity: Opacity of the cloud in (0, 1].
            max_points: Draw at most this many (an evenly strided subset).
            cut: Leave out the half on one side of the base origin to show the inside and the
                arm: ``"x+"`` drops the points with x > 0, ``"y-"`` those with y < 0 (the half
                facing the default camera), … (default: draw everything).
            name: Node name (default ``workspace``).

        Raises:
            InvalidInput: not a workspace result, an unknown ``color_by`` or ``style``, or a
                map the run did not compute (the message says which option enables it).
        """
        from manip.workspace import WorkspaceResult

        if not isinstance(result, WorkspaceResult):
            raise InvalidInput(
                f"add_workspace needs a WorkspaceResult, got {type(result).__name__}"
            )
        if color_by not in COLOR_BY:
            raise InvalidInput(f"unknown color_by {color_by!r} (valid: {', '.join(COLOR_BY)})")
        if style not in ("points", "voxels"):
            raise InvalidInput(f"unknown style {style!r} (valid: points, voxels)")
        opacity = check_opacity(opacity) or 1.0
        if style == "points":
            positions = np.asarray(result.points, dtype=float).reshape(-1, 3)
        else:
            positions = to_3d(result.voxel_centres(), result.grid.plane_z)
        keep = np.arange(len(positions))
        if cut is not None:
            if cut not in CUTS:
                raise InvalidInput(f"unknown cut {cut!r} (valid: {', '.join(CUTS)})")
            coordinate = positions[:, "xyz".index(cut[0])]
            keep = np.flatnonzero(coordinate <= 0 if cut[1] == "+" else coordinate >= 0)
        if max_points is not None:
            if isinstance(max_points, bool) or int(max_points) < 1:
                raise InvalidInput(f"max_points must be positive, got {max_points!r}")
            keep = keep[:: max(1, math.ceil(len(keep) / int(max_points)))]
        if len(keep) == 0:
            raise InvalidInput(f"the workspace of {result.robot} has no points to draw")
        positions = positions[keep]
        values, title = workspace_values(result, color_by, style, keep)
        if size is None:
            size = point_size(result, positions, style)
        size = positive(size, "size")
        colors = None
        if values is not None:
            colors, legend = colorize(values, title, color_by)
            self.legends.append(legend)
        canvas = self.canvas
        name = canvas.unique(name or "workspace")
        cloud = geo.points(positions, colors, size, opacity=opacity, color=(0.35, 0.55, 0.8))
        canvas.set_object(f"/meshcat/workspace/{name}", cloud)
        material = canvas.recorder.commands[-1]["object"]["materials"][0]
        canvas.point_materials.append((material, size))
        canvas.add_bounds(positions)
        what = "sample positions" if style == "points" else "occupied cells"
        if cut is not None:
            what += f" ({cut[0]} {'>' if cut[1] == '+' else '<'} 0 cut away)"
        coloured = "" if values is None else f", coloured by {title}"
        self.items.append(
            f"workspace of '{result.frame}': {len(positions):,} {what}{coloured} "
            f"({result.samples:,} samples, seed {result.seed})"
        )
        return self


def point_size(result: Any, positions: FloatArray, style: str) -> float:
    """The default point size [m]: the cell edge for voxels, else ≈ a fifth of the points'
    mean spacing (between 5 % and 100 % of the cell edge)."""
    if style == "voxels":
        return float(result.resolution)
    lo, hi = positions.min(axis=0), positions.max(axis=0)
    extent = np.maximum(hi - lo, result.resolution)
    dim = 2 if result.planar else 3
    volume = float(np.prod(extent[:dim]))
    spacing = (volume / len(positions)) ** (1 / dim)
    return float(np.clip(0.22 * spacing, 0.05 * result.resolution, result.resolution))


def to_3d(points: FloatArray, plane_z: float | None) -> FloatArray:
    """Points of a planar workspace lifted to its plane's height ``plane_z`` [m]."""
    points = np.asarray(points, dtype=float)
    if points.shape[1] == 3:
        return points
    return np.column_stack([points, np.full(len(points), plane_z or 0.0)])


def workspace_values(
    result: Any, color_by: str, style: str, keep: np.ndarray
) -> tuple[FloatArray | None, str]:
    """The value per drawn point and the legend's title.

    Raises:
        InvalidInput: the result has no manipulability per sample (asked for by points).
    """
    from manip.workspace.grid import cell_index

    if color_by == "none":
        return None, ""
    if color_by == "manipulability" and style == "points":
        if result.point_manipulability is None:
            raise InvalidInput(
                "this workspace has no manipulability per sample (computed with "
                "manipulability=False)"
            )
        return np.asarray(result.point_manipulability, dtype=float)[keep], TITLES[color_by]
    quantity = "manipulability_mean" if color_by == "manipulability" else color_by
    cells = np.asarray(result.quantity(quantity), dtype=float)
    if style == "voxels":
        values = cells[result.occupied]
    else:
        pts = np.asarray(result.points, dtype=float)[:, : result.grid.dim]
        idx = np.clip(cell_index(pts, result.grid), 0, np.array(result.grid.shape) - 1)
        values = cells[tuple(idx.T)]
    return values[keep], TITLES[quantity]


def colorize(values: FloatArray, title: str, color_by: str) -> tuple[np.ndarray, Legend]:
    """Viridis colours (uint8) for the values (NaN: grey) and their legend."""
    import matplotlib

    cmap = matplotlib.colormaps["viridis"]
    finite = np.isfinite(values)
    if color_by in ("reachability", "margin"):
        vmin, vmax = 0.0, 1.0
    elif finite.any():
        vmin, vmax = float(values[finite].min()), float(values[finite].max())
        vmin = 0.0 if color_by.startswith("manipulability") else vmin
    else:
        vmin, vmax = 0.0, 1.0
    span = vmax - vmin if vmax > vmin else 1.0
    x = np.clip((np.nan_to_num(values, nan=vmin) - vmin) / span, 0.0, 1.0)
    rgb = (cmap(x)[:, :3] * 255).round().astype(np.uint8)
    rgb[~finite] = 150
    stops = tuple(
        "#{:02x}{:02x}{:02x}".format(*(int(round(255 * c)) for c in cmap(s)[:3]))
        for s in np.linspace(0, 1, 9)
    )
    return rgb, Legend(title, vmin, vmax, stops)


__all__ = ["TITLES", "WorkspaceDrawing", "colorize", "point_size", "to_3d", "workspace_values"]
