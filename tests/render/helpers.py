"""Shared pieces of the render tests: the report options of the quick report tests."""

from __future__ import annotations

from manip.render.report import ReportOptions

__all__ = ["TINY_REPORT"]

#: A report of a planar arm in well under a second: few samples, coarse grids, seed 0.
TINY_REPORT = ReportOptions(
    samples=20_000,
    resolution=0.02,
    orientation_bins=8,
    map_resolution=30,
    distribution_samples=2_000,
)
