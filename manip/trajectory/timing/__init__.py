"""Time-optimal timing of a geometric path: reachability analysis (TOPP-RA) in closed form.

Given a path ``q(s)``, ``s ∈ [0, s_end]`` (any :class:`~manip.trajectory.base.Trajectory` read as a
function of its own parameter), :func:`time_optimal` finds the fastest timing law ``s(t)`` that
starts and ends at rest and respects joint velocity, acceleration and (with a robot) torque
limits. In ``x = ṡ²`` and ``u = s̈`` every limit is linear (Verscheure et al. 2009; Pham & Pham,
"A new approach to time-optimal path parameterization based on reachability analysis", 2018),
and TOPP-RA's two passes are solved exactly, stage by stage, in closed form.

* :mod:`.grid`: the grid of ``s`` (breakpoints on grid points, corners where the arm stops),
  the path's one-sided derivatives on it, and the resource check of a grid;
* :mod:`.torque`: :func:`path_dynamics`, ``τ = a s̈ + b ṡ² + c`` along the path by RNEA;
* :mod:`.constraints`: velocity, acceleration and torque limits as rows in ``(u, x)``, the
  schemes that impose them, and which limit is active;
* :mod:`.passes`: the backward and forward passes in numpy, and why they fail;
* :mod:`.dense`: the limits between grid points, as polynomial rows the passes can take as
  cuts; :mod:`.peaks`: each limit's peak in every interval; :mod:`.check`: the peaks against
  the path itself;
* :mod:`.tighten`: where a limit breaks between grid points, a cut there and the passes again
  (``dense=True``, the default: the timing slows down only where it must);
* :mod:`.c_source`: the passes and that loop in C; :mod:`.compiled`: built, cached and
  verified against the numpy code by :mod:`manip.codegen.toolchain`;
* :mod:`.result`: :class:`TimeOptimalResult`;
* :mod:`.solve`: :func:`time_optimal`; :mod:`.waypoints`: :func:`chord_length_path` and
  :func:`time_optimal_through`.

No timing meeting the limits is a status on the result (``feasible``, ``status``, ``reason``,
``s_infeasible``), not an exception, unless ``strict=True``
(:class:`~manip.errors.TimingInfeasible`). On the same path and grid, with ``dense=False``, the
durations agree with TOPP-RA's to 4e-8 relative; with ``dense=True`` the limits hold between
the grid points too, where TOPP-RA's break them (``benchmarks/bench_trajectory.py``; figures
in ``benchmarks/README.md``).
"""

from __future__ import annotations

from manip.errors import TimingInfeasible
from manip.trajectory.timing.compiled import compiled_available, kernel_cache_dir
from manip.trajectory.timing.constraints import SCHEMES
from manip.trajectory.timing.grid import DEFAULT_GRID, grid_bytes
from manip.trajectory.timing.result import STATUSES, TimeOptimalResult
from manip.trajectory.timing.solve import BACKENDS, time_optimal
from manip.trajectory.timing.torque import path_dynamics
from manip.trajectory.timing.waypoints import chord_length_path, time_optimal_through

__all__ = [
    "BACKENDS",
    "DEFAULT_GRID",
    "SCHEMES",
    "STATUSES",
    "TimingInfeasible",
    "TimeOptimalResult",
    "time_optimal",
    "time_optimal_through",
    "chord_length_path",
    "path_dynamics",
    "grid_bytes",
    "kernel_cache_dir",
    "compiled_available",
]
