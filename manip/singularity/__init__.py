"""Singularity measures, classification, ellipsoids and maps (REFERENCE chapter 5).

::

    from manip.singularity import analyse, singularity_map
    analyse(robot, robot.configuration("qs")).kinds          # ['interior', 'wrist']
    smap = singularity_map(robot, (1, 2), resolution=400, q_fixed=robot.configuration("qn"))

Every measure is taken in a **task space**, rows of the frame's aligned Jacobian (``full``,
``position``, ``orientation``, ``planar``, ``planar-position``; by default chosen from the arm).
A configuration is **singular** in a task when the task Jacobian loses rank: its smallest
singular value is below ``tol`` (default :data:`SINGULAR_TOL`). Units: the singular values of a
full Jacobian mix [m/rad] (linear rows) and [rad/rad]; the translational and rotational parts
are reported separately as well.

Each concept in its module:

* :mod:`~manip.singularity.tasks`: task spaces, the default one per arm, planar arms.
* :mod:`~manip.singularity.measures`: σ_min, σ_max, manipulability, inverse condition and
  ``det J`` of one Jacobian (:func:`measures_of`) or of N configurations
  (:func:`batch_measures`), and their memory estimate.
* :mod:`~manip.singularity.classification`: ``boundary`` or ``interior`` (a second-order test),
  and the named ``wrist``, ``elbow`` and ``shoulder`` kinds of arms with a spherical wrist with
  their signed factors.
* :mod:`~manip.singularity.analysis`: :func:`analyse`, everything about one configuration.
* :mod:`~manip.singularity.ellipsoids`: velocity and force manipulability ellipsoids.
* :mod:`~manip.singularity.maps`: measures over a grid of two joints with the singular curves
  bisected to ``1e-12`` (:func:`singularity_map`); the figure is in :mod:`manip.render.figures`.
* :mod:`~manip.singularity.distributions`: percentiles and histograms over the joint space.
* :mod:`~manip.singularity.search`: the nearest singular configuration (SLSQP).
"""

from __future__ import annotations

from manip.singularity.analysis import Singularity, analyse
from manip.singularity.classification import (
    HESSIAN_STEP,
    KIND_TOL,
    has_spherical_wrist,
    wrist_centre,
    wrist_factors,
)
from manip.singularity.distributions import PERCENTILES, Distribution, distribution
from manip.singularity.ellipsoids import Ellipsoid, ellipsoids
from manip.singularity.maps import SingularityMap, singularity_map
from manip.singularity.measures import (
    MEASURE_CHUNK,
    MEASURES,
    SINGULAR_TOL,
    Measures,
    batch_measures,
    measure_bytes,
    measures_of,
)
from manip.singularity.search import NEAREST_ITERATIONS, NearestSingularity, nearest_singularity
from manip.singularity.tasks import default_task, is_planar

__all__ = [
    "HESSIAN_STEP",
    "KIND_TOL",
    "MEASURES",
    "MEASURE_CHUNK",
    "NEAREST_ITERATIONS",
    "PERCENTILES",
    "SINGULAR_TOL",
    "Distribution",
    "Ellipsoid",
    "Measures",
    "NearestSingularity",
    "Singularity",
    "SingularityMap",
    "analyse",
    "batch_measures",
    "default_task",
    "distribution",
    "ellipsoids",
    "has_spherical_wrist",
    "is_planar",
    "measure_bytes",
    "measures_of",
    "nearest_singularity",
    "singularity_map",
    "wrist_centre",
    "wrist_factors",
]
