"""Cartesian trajectories: a tool path (:mod:`manip.trajectory.paths`) turned into joint motion.

:func:`cartesian_trajectory` times the path parameter ``s`` (trapezoidal or quintic, with a
Cartesian speed and acceleration, or a duration), solves the path IK (:func:`manip.ik.solve_path`,
warm-started, tolerances 1e-12 m / 1e-12 rad, far tighter than the 1e-6 default) at knots along
``s``, and interpolates the joint path between them. It reports Craig's geometric problems with
Cartesian paths (Craig, *Introduction to Robotics*, §7.5) instead of returning a motion that does
not follow the path:

1. ``"unreachable"``: intermediate poses out of reach although start and goal are reachable
   (a 2R arm with ``l1 > l2`` whose line crosses the hole of its annular workspace).
   ``"joint-limit"``: poses reachable only outside the joint limits.
2. ``"joint-rate"``: joint velocities (accelerations, jerks) beyond :class:`Limits` near a
   singularity, where the tool speed asks for unbounded joint rates; ``"singularity"``: the path
   passes within ``singular_tol`` (smallest singular value of the task Jacobian) of a singular
   configuration. The manipulability dip is reported either way.
3. ``"branch-change"``: start and goal reachable in different IK solutions: the start's solution
   cannot continue (it runs into a joint limit while another solution reaches the pose), or the
   joints jump between neighbouring knots.

**The joint path.** Knots are spaced ``step`` along ``s`` (5 mm, or 0.01 rad for a rotation in
place) plus the path's breakpoints. At each knot ``q'(s) = J⁺ x'(s)`` and
``q''(s) = J⁺ (x''(s) − J̇ q')`` (Pinocchio's ``getFrameJacobianTimeVariation`` with velocity
``q'``; rows of the task: position only or the full pose; one-sided at a path breakpoint, where
``x''`` jumps) and each segment is the quintic Hermite polynomial in ``s`` through ``q, q', q''``
at its ends. A segment whose midpoint misses the commanded pose by more than ``tolerance`` is
split (IK at its midpoint, warm-started from the interpolant) up to ``max_refine`` times; a
segment that still fails with the joints jumping by more than ``max_step`` is a branch change.
The joint trajectory is the :class:`~manip.trajectory.base.TimeParameterized` composition
``q(s(t))``: exact chain rule, rest to rest.

With 5 mm knots the PUMA 560's interpolated motion stays within 1e-12 m of a 0.27 m line, where
a cubic Hermite through the same knots (velocities only) strays 3e-11 m: hence the quintic.

**Never garbage.** A knot that cannot be solved (or a branch jump) ends the usable motion: the
result's :attr:`CartesianTrajectory.trajectory` is ``None`` and
:attr:`CartesianTrajectory.partial` holds the motion up to the last good knot before the first
failure (for inspection: it does not end at rest and must not be executed as is). Problems that
do not break the geometry (joint rates, a singularity) keep the complete trajectory and mark the
result failed. ``strict=True`` raises :class:`CartesianPathError` with the first problem.

Modules: :mod:`.result` (problems and result types), :mod:`.timing_law` (``s(t)``),
:mod:`.knots` (knot placement), :mod:`.path_ik` (IK along the path and the joint path),
:mod:`.problems` (Craig's checks), :mod:`.motion` (the entry points).
"""

from manip.errors import CartesianPathError
from manip.trajectory.cartesian.motion import cartesian_trajectory, line_trajectory
from manip.trajectory.cartesian.result import (
    PROBLEM_KINDS,
    CartesianProblem,
    CartesianTrajectory,
    PathDeviation,
)
from manip.trajectory.cartesian.timing_law import PROFILES, path_timing

__all__ = [
    "PROBLEM_KINDS",
    "PROFILES",
    "CartesianPathError",
    "CartesianProblem",
    "CartesianTrajectory",
    "PathDeviation",
    "cartesian_trajectory",
    "line_trajectory",
    "path_timing",
]
