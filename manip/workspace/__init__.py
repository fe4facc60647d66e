"""Workspace and reachability by sampling: volume, extents, dexterity, per-voxel maps, slices.

::

    import manip
    from manip.workspace import compute_workspace
    robot = manip.load("puma560")
    result = compute_workspace(robot, samples=2_000_000, resolution=0.02, orientation_bins=100)
    result.volume, result.volume_error, result.hull_volume, result.max_reach
    stable = compute_workspace(robot, samples=1_000_000, tolerance=0.01, max_time=60.0)
    stable.converged, stable.last_change, stable.samples
    image, extent = result.cross_section("z", 0.0, "reachability")

How it works (each step in its module):

* :mod:`~manip.workspace.sampling`: configurations inside the joint limits (numpy's uniform
  generator, or scipy's scrambled Sobol/Halton sequences), seeded, drawn chunk by chunk.
* The batch kinematics (:func:`manip.kinematics.jacobians.poses_and_jacobians`, compiled C when
  a compiler is there) gives the frame's pose and Jacobian per configuration, with no Python
  loop per sample; optional filters drop self-colliding configurations (the robot's
  :class:`~manip.model.collision.CollisionWorld`, Pinocchio's batch collision call on its coal
  geometry) and those below a manipulability.
* :mod:`~manip.workspace.grid` and :mod:`~manip.workspace.accumulate`: each chunk is binned
  into dense grids sized in advance from a reach bound and then dropped, so memory stays
  bounded whatever the sample count: the grids (≈ 110 MB for the Panda at 2 cm) plus one
  chunk's arrays (≈ 15 MB at the default chunk); a 10 M-sample Panda map peaks at ≈ 130 MiB
  traced, result included. Both, and the sample count, are checked against the limits of
  :mod:`manip.safety.budget` before the run starts.
* :mod:`~manip.workspace.estimate`: the volume (area) from the per-cell counts, corrected for
  under-sampling (cells inside the workspace that no sample reached), with its error bar.
* :mod:`~manip.workspace.orientation`: equal-measure orientation bins (approach directions on
  the sphere, or SO(3)) for the reachability index.
* :mod:`~manip.workspace.options`: the :class:`WorkspaceOptions`; :mod:`~manip.workspace.compute`
  runs them; :mod:`~manip.workspace.result`: the :class:`WorkspaceResult` with ``to_dict()``
  (JSON) and ``cross_section()``.

Planar arms (whose frame moves in the base XY plane) are measured in that plane: a pixel grid,
an ``area`` in place of the volume.
"""

from __future__ import annotations

from manip.workspace.accumulate import HISTOGRAM_BINS
from manip.workspace.compute import FINE_CELLS_LIMIT, chunk_bytes, compute_workspace
from manip.workspace.estimate import VolumeEstimate, estimate_volume, occupancy_estimate
from manip.workspace.grid import (
    Grid,
    face_boundary,
    grid_cells,
    make_grid,
    manipulability,
    memory_estimate,
    reach_bound,
)
from manip.workspace.options import DEFAULT_CAP_FACTOR, WorkspaceOptions
from manip.workspace.orientation import (
    ORIENTATION_MODES,
    OrientationBins,
    SphereBins,
    orientation_bins,
    sphere_bins,
)
from manip.workspace.result import QUANTITIES, Convergence, ConvergenceRow, WorkspaceResult
from manip.workspace.sampling import (
    DEFAULT_CHUNK,
    SAMPLERS,
    JointSpace,
    joint_limit_margin,
    joint_space,
    sample_configurations,
)

__all__ = [
    "DEFAULT_CAP_FACTOR",
    "DEFAULT_CHUNK",
    "FINE_CELLS_LIMIT",
    "HISTOGRAM_BINS",
    "ORIENTATION_MODES",
    "QUANTITIES",
    "SAMPLERS",
    "Convergence",
    "ConvergenceRow",
    "Grid",
    "JointSpace",
    "OrientationBins",
    "SphereBins",
    "VolumeEstimate",
    "WorkspaceOptions",
    "WorkspaceResult",
    "chunk_bytes",
    "compute_workspace",
    "estimate_volume",
    "face_boundary",
    "grid_cells",
    "joint_limit_margin",
    "joint_space",
    "make_grid",
    "manipulability",
    "memory_estimate",
    "occupancy_estimate",
    "orientation_bins",
    "reach_bound",
    "sample_configurations",
    "sphere_bins",
]
