"""The result of a workspace computation: headline numbers, convergence, per-voxel maps."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from manip.errors import InvalidInput
from manip.spatial import FloatArray
from manip.validate import choice, number, require_json
from manip.workspace.grid import Grid

#: Per-voxel quantities :meth:`WorkspaceResult.cross_section` can return.
QUANTITIES = (
    "occupancy",
    "count",
    "reachability",
    "manipulability_mean",
    "manipulability_max",
    "margin",
)

AXES = ("x", "y", "z")


def _number(x: float | None) -> float | None:
    """A JSON-safe float (``None`` for NaN/inf or ``None``)."""
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


@dataclass(frozen=True)
class ConvergenceRow:
    """One estimate of the volume (area) in the convergence table.

    Attributes:
        samples: Configurations drawn so far.
        resolution: Cell edge [m].
        volume: Estimate [m³] (area [m²] for planar arms): the corrected estimate of
            :func:`~manip.workspace.estimate.estimate_volume` where the row has per-cell
            counts, else (the r/2 row, kept as occupancy only) the plain one.
        occupied: Occupied cells.
        boundary: Boundary cells (occupied with an empty face neighbour).
        change: Relative change ``(V − V_prev) / V`` from the previous row of the same sweep
            (``None`` for the first row).
        mean_index: Mean reachability index over the occupied cells (rows of
            ``by_samples`` when orientation bins are on, else ``None``).
        dexterous: Dexterous cells (same rows).
        occupancy: The plain estimate, occupied cells minus half the boundary cells, times
            the cell volume [m³] ([m²]).
        error: The estimate's error bar without the change term (discretisation + sampling)
            [m³] ([m²]); ``None`` where there are no counts.
    """

    samples: int
    resolution: float
    volume: float
    occupied: int
    boundary: int
    change: float | None
    mean_index: float | None = None
    dexterous: int | None = None
    occupancy: float | None = None
    error: float | None = None


@dataclass(frozen=True)
class Convergence:
    """How the volume estimate moves with the sample count and the resolution.

    Attributes:
        by_samples: At the requested resolution, after N/16, N/8, N/4, N/2 and N samples
            (with a tolerance: after ``samples``/16 … ``samples`` and then at every doubling
            up to the N drawn).
        by_resolution: With all N samples, at 2r, r and (when the grid is affordable) r/2
            (its occupancy alone: the plain estimate).
        samples_change: Relative change between the last two rows of ``by_samples`` (N/2 and
            N samples at r): a small value says more samples would change little.
        resolution_change: Relative change of the corrected estimate from 2r to r: the
            discretisation error at this sample count. (The r/2 row holds occupancy only; its
            ``change`` is against the plain occupancy at r, like with like.)
    """

    by_samples: list[ConvergenceRow]
    by_resolution: list[ConvergenceRow]
    samples_change: float | None
    resolution_change: float | None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""

        def rows(items: list[ConvergenceRow]) -> list[dict[str, Any]]:
            return [
                {
                    "samples": r.samples,
                    "resolution": r.resolution,
                    "volume": _number(r.volume),
                    "occupied": r.occupied,
                    "boundary": r.boundary,
                    "change": _number(r.change),
                    "mean_index": _number(r.mean_index),
                    "dexterous": r.dexterous,
                    "occupancy": _number(r.occupancy),
                    "error": _number(r.error),
                }
                for r in items
            ]

        return {
            "by_samples": rows(self.by_samples),
            "by_resolution": rows(self.by_resolution),
            "samples_change": _number(self.samples_change),
            "resolution_change": _number(self.resolution_change),
        }


@dataclass(eq=False)
class WorkspaceResult:
    """A sampled workspace (see :func:`manip.workspace.compute_workspace` for the definitions).

    Volumes are [m³]; a planar arm's workspace is measured in its plane, in [m²]: its ``area``,
    ``hull_area`` and ``dexterous_area`` are set and ``volume``, ``hull_volume`` and
    ``dexterous_volume`` are ``None``.

    Attributes:
        robot: Robot name.
        frame: Frame whose origin is sampled.
        settings: Every option, the seed, the task, the orientation binning, the grid and the
            library versions.
        samples: Configurations drawn.
        samples_kept: Configurations left after the filters.
        rejected: Drawn configurations dropped by each filter (``self_collision``,
            ``min_manipulability``).
        planar: Whether the frame moves in the base XY plane (a pixel grid in that plane).
        resolution: Cell edge [m].
        volume: Reachable volume [m³] (``None`` for planar arms), corrected for
            under-sampling (:func:`~manip.workspace.estimate.estimate_volume`).
        area: Reachable area [m²] (planar arms, else ``None``), the same way.
        volume_occupied: Occupied cells × cell volume (area) — an upper estimate.
        volume_error: The error bar of ``volume`` (``area``) [m³] / [m²]:
            ``discretisation_error + sampling_error``.
        hull_volume: Convex-hull volume [m³] of the reached positions (``None`` if planar).
        hull_area: Convex-hull area [m²] (planar arms).
        max_reach: Largest distance of the frame origin from the base origin [m] (in the plane
            for planar arms), over all kept samples.
        min_reach: Smallest such distance [m].
        extents: ``x_min … z_max`` [m] of the kept positions and ``height_range`` [m].
        occupied_voxels: Occupied cells.
        boundary_voxels: Occupied cells with an empty face neighbour.
        convergence: The convergence table (``None`` with ``convergence=False``).
        grid: Geometry of the dense grid (cell ``(i, j, k)`` spans
            ``origin + [i, i + 1) × resolution``, …).
        counts: Kept samples per cell, ``grid.shape``.
        manipulability_mean: Mean manipulability per cell (NaN where empty; ``None`` when
            manipulability is off).
        manipulability_max: Largest manipulability per cell.
        margin: Joint-limit margin per cell: the largest, over the cell's samples, of the
            normalised distance to the nearest limit (0 at a limit, 1 at mid-range of every
            limited joint); NaN where empty, ``None`` without limited joints.
        reachability: Reachability index per cell: the fraction of the orientation bins reached
            there (NaN where empty; ``None`` without ``orientation_bins``).
        orientation_bins: Actual number of orientation bins (``None`` when off).
        orientation: One line describing the binning.
        dexterous_voxels: Cells where every bin is reached (``None`` when off).
        dexterous_volume: Volume [m³] of those cells, estimated as ``volume`` is (planar arms:
            ``dexterous_area`` [m²]).
        dexterous_area: The planar arms' dexterous area [m²].
        task: Task space of the manipulability.
        histogram: Manipulability histogram of the kept samples: ``(counts, edges)``.
        points: The first ``keep_points`` kept positions ``(K, 3)`` [m] (a uniform random
            subsample for the uniform sampler: its draws are independent).
        point_q: Their configurations ``(K, nq)``.
        point_manipulability: Their manipulability (length K; ``None`` when off).
        timing: Seconds spent (``total``, ``sampling``, ``kinematics``, ``collision``,
            ``accumulate``, ``estimate``, ``finish``); not part of :meth:`to_dict` (which must
            repeat exactly).
        occupancy_estimate: The plain estimate [m³] / [m²], occupied minus half the boundary
            cells, times the cell (what ``volume`` was before the correction; low when cells
            inside stayed empty).
        discretisation_error: The part of ``volume_error`` that finer cells, not more
            samples, reduce [m³] / [m²].
        sampling_error: The part that more samples reduce [m³] / [m²]: the density ratio's
            2σ and model terms plus ``|last_change|`` × the estimate.
        last_change: Relative change of the estimate from the previous count (N/2 without a
            tolerance, the previous doubling with one, the last complete one when a time cap
            cut a round) to N: ``(V − V_prev) / V``.
        estimate_parts: How the estimate was made: ``block`` (edge [cells]), ``interior``,
            ``ratio`` and ``measured`` (the volumes of the interior blocks, of the layer
            blocks measured by the density ratio and by occupancy) [m³] / [m²].
        tolerance: The tolerance asked for (``None``: a fixed sample count).
        converged: With a tolerance: whether it was met (``|last_change|`` and the sampling
            error within ``tolerance`` × the estimate) before a cap; ``None`` without one.
        stopped_by: With a tolerance: ``"tolerance"``, ``"max_samples"`` or ``"max_time"``.
    """

    robot: str
    frame: str
    settings: dict[str, Any]
    samples: int
    samples_kept: int
    rejected: dict[str, int]
    planar: bool
    resolution: float
    volume: float | None
    area: float | None
    volume_occupied: float
    volume_error: float
    hull_volume: float | None
    hull_area: float | None
    max_reach: float | None
    min_reach: float | None
    extents: dict[str, float | None]
    occupied_voxels: int
    boundary_voxels: int
    convergence: Convergence | None
    grid: Grid
    counts: np.ndarray
    manipulability_mean: FloatArray | None
    manipulability_max: FloatArray | None
    margin: FloatArray | None
    reachability: FloatArray | None
    orientation_bins: int | None
    orientation: str | None
    dexterous_voxels: int | None
    dexterous_volume: float | None
    dexterous_area: float | None
    task: str | None
    histogram: tuple[np.ndarray, FloatArray] | None
    points: FloatArray
    point_q: FloatArray
    point_manipulability: FloatArray | None
    timing: dict[str, float] = field(default_factory=dict)
    occupancy_estimate: float | None = None
    discretisation_error: float | None = None
    sampling_error: float | None = None
    last_change: float | None = None
    estimate_parts: dict[str, float] | None = None
    tolerance: float | None = None
    converged: bool | None = None
    stopped_by: str | None = None

    # ------------------------------------------------------------------ derived
    @property
    def seed(self) -> int:
        """The seed of the run."""
        return int(self.settings["seed"])

    @property
    def measure(self) -> float | None:
        """``area`` for planar arms, else ``volume``."""
        return self.area if self.planar else self.volume

    @property
    def occupied(self) -> np.ndarray:
        """Boolean occupancy, ``grid.shape``."""
        return self.counts > 0

    @property
    def dexterous(self) -> np.ndarray | None:
        """Boolean map of the dexterous cells (every orientation bin reached), or ``None``."""
        if self.reachability is None:
            return None
        return np.nan_to_num(self.reachability, nan=0.0) >= 1.0

    def voxel_centres(self, mask: np.ndarray | None = None) -> FloatArray:
        """Centres ``(K, dim)`` [m] of the cells in ``mask`` (default: the occupied ones)."""
        mask = self.occupied if mask is None else np.asarray(mask, dtype=bool)
        idx = np.argwhere(mask)
        return self.grid.origin + (idx + 0.5) * self.grid.resolution

    def quantity(self, name: str) -> np.ndarray:
        """A per-cell map by name (see :data:`QUANTITIES`), ``grid.shape``.

        Raises:
            InvalidInput: unknown name, or a map this run did not compute.
        """
        choice(name, "quantity", QUANTITIES)
        if name == "occupancy":
            return self.occupied.astype(float)
        if name == "count":
            return self.counts
        value = {
            "reachability": self.reachability,
            "manipulability_mean": self.manipulability_mean,
            "manipulability_max": self.manipulability_max,
            "margin": self.margin,
        }[name]
        if value is None:
            why = {
                "reachability": "set orientation_bins",
                "margin": "no joint has limits",
            }.get(name, "manipulability was off")
            raise InvalidInput(f"this workspace has no {name} map ({why})")
        return value

    def cross_section(
        self, axis: str = "z", value: float = 0.0, quantity: str = "occupancy"
    ) -> tuple[np.ndarray, tuple[float, float, float, float]]:
        """A plane through the workspace as an image.

        Args:
            axis: Normal of the plane, ``"x"``, ``"y"`` or ``"z"``; the slice is the layer of
                cells that contains ``value``. A planar arm's grid is its plane: only ``"z"``
                is accepted and ``value`` is ignored.
            value: Position of the plane along ``axis`` [m].
            quantity: One of :data:`QUANTITIES` (NaN marks empty cells in the float maps).

        Returns:
            ``(image, extent)``: ``image[j, i]`` is the cell at the i-th position along the
            first remaining axis and the j-th along the second (``(x, y)`` for ``"z"``,
            ``(x, z)`` for ``"y"``, ``(y, z)`` for ``"x"``), ready for
            ``imshow(image, origin="lower", extent=extent)``; ``extent`` is
            ``(first_min, first_max, second_min, second_max)`` [m].

        Raises:
            InvalidInput: bad axis or quantity, or ``value`` outside the grid.
        """
        choice(axis, "axis", AXES)
        data = self.quantity(quantity)
        g = self.grid
        if self.planar:
            if axis != "z":
                raise InvalidInput(
                    f"{self.robot} is planar: its workspace is the XY plane (use axis='z')"
                )
            image = np.asarray(data).T
            return image, self._extent((0, 1))
        a = AXES.index(axis)
        value = number(value, "value [m]")
        k = int(math.floor((value - g.origin[a]) / g.resolution))
        if not (0 <= k < g.shape[a]):
            lo, hi = g.origin[a], g.origin[a] + g.shape[a] * g.resolution
            raise InvalidInput(f"{axis} = {value:g} m is outside the grid ({lo:.4g} … {hi:.4g} m)")
        first, second = (d for d in range(3) if d != a)
        image = np.take(np.asarray(data), k, axis=a).T
        return image, self._extent((first, second))

    def _extent(self, axes: tuple[int, int]) -> tuple[float, float, float, float]:
        g = self.grid
        (i, j) = axes
        return (
            float(g.origin[i]),
            float(g.origin[i] + g.shape[i] * g.resolution),
            float(g.origin[j]),
            float(g.origin[j] + g.shape[j] * g.resolution),
        )

    # ------------------------------------------------------------------ output
    def to_dict(self, arrays: bool = False) -> dict[str, Any]:
        """JSON-ready dict of the numbers (SI units).

        Args:
            arrays: Also the occupied cells (``cells``: per-axis indices) and their counts,
                manipulability, margin and reachability index, and the kept points.

        Raises:
            ResourceLimitExceeded: with ``arrays``, when those lists (≈ 152 bytes per number on
                their way to JSON) exceed the memory limit.
        """
        if arrays:
            values = self.occupied_voxels * (self.grid.dim + 5) + self.points.size
            require_json(values, f"{self.occupied_voxels:,} occupied cells")
        out: dict[str, Any] = {
            "robot": self.robot,
            "frame": self.frame,
            "seed": self.seed,
            "samples": self.samples,
            "samples_kept": self.samples_kept,
            "rejected": dict(self.rejected),
            "planar": self.planar,
            "resolution": self.resolution,
            "volume": _number(self.volume),
            "area": _number(self.area),
            "volume_occupied": _number(self.volume_occupied),
            "volume_error": _number(self.volume_error),
            "hull_volume": _number(self.hull_volume),
            "hull_area": _number(self.hull_area),
            "max_reach": _number(self.max_reach),
            "min_reach": _number(self.min_reach),
            "extents": {k: _number(v) for k, v in self.extents.items()},
            "occupied_voxels": self.occupied_voxels,
            "boundary_voxels": self.boundary_voxels,
            "dexterous_volume": _number(self.dexterous_volume),
            "dexterous_area": _number(self.dexterous_area),
            "dexterous_voxels": self.dexterous_voxels,
            "orientation_bins": self.orientation_bins,
            "orientation": self.orientation,
            "task": self.task,
            "convergence": self.convergence.to_dict() if self.convergence else None,
            "occupancy_estimate": _number(self.occupancy_estimate),
            "discretisation_error": _number(self.discretisation_error),
            "sampling_error": _number(self.sampling_error),
            "last_change": _number(self.last_change),
            "estimate_parts": (
                {k: _number(v) for k, v in self.estimate_parts.items()}
                if self.estimate_parts is not None
                else None
            ),
            "tolerance": _number(self.tolerance),
            "converged": self.converged,
            "stopped_by": self.stopped_by,
            "grid": {
                "origin": [float(v) for v in self.grid.origin],
                "resolution": self.grid.resolution,
                "shape": list(self.grid.shape),
                "plane_z": _number(self.grid.plane_z),
            },
            "summary": self._summary(),
            "settings": self.settings,
        }
        if self.histogram is not None:
            counts, edges = self.histogram
            out["manipulability_histogram"] = {
                "counts": [int(c) for c in counts],
                "edges": [float(e) for e in edges],
            }
        else:
            out["manipulability_histogram"] = None
        if arrays:
            mask = self.occupied
            out["cells"] = np.argwhere(mask).tolist()
            out["cell_counts"] = self.counts[mask].tolist()
            for name in ("manipulability_mean", "manipulability_max", "margin", "reachability"):
                values = getattr(self, name)
                out[f"cell_{name}"] = None if values is None else values[mask].tolist()
            out["points"] = self.points.tolist()
        return out

    def _summary(self) -> dict[str, float | None]:
        """Means and maxima of the per-cell maps over the occupied cells."""
        mask = self.occupied
        out: dict[str, float | None] = {}
        for name in ("manipulability_mean", "manipulability_max", "margin", "reachability"):
            values = getattr(self, name)
            if values is None or not mask.any():
                out[f"{name}_mean"] = out[f"{name}_max"] = None
                continue
            v = values[mask]
            out[f"{name}_mean"] = _number(float(np.mean(v)))
            out[f"{name}_max"] = _number(float(np.max(v)))
        return out

    def save_json(self, path: str | Path, arrays: bool = False) -> None:
        """Write :meth:`to_dict` as JSON."""
        text = json.dumps(self.to_dict(arrays=arrays), allow_nan=False)
        Path(path).write_text(text + "\n", encoding="utf-8")
