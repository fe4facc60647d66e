"""One entry point for joint-space trajectories through waypoints (what the CLI calls).

:func:`joint_trajectory` takes a method name from :data:`GENERATOR_METHODS`, the waypoints
(start, vias…, goal) and a duration and/or speed and acceleration limits:

============  ==================================================================================
method        trajectory
============  ==================================================================================
cubic         two waypoints: the rest-to-rest cubic; more: :func:`~.polynomial.cubic_via`
              (option ``velocities``: ``"heuristic"`` (Craig), ``"continuous"`` or an array)
quintic       two waypoints: the rest-to-rest quintic; more: :func:`~.polynomial.quintic_via`
              (options ``velocities``, ``accelerations``)
min-jerk      :func:`~.polynomial.min_jerk`; through vias :func:`~.splines.min_jerk_via`
lspb          two waypoints: :func:`~.blends.lspb` (option ``blends``); more:
              :func:`~.blends.lspb_via` (options ``durations``, ``exact``); needs ``amax``
spline        :func:`~.splines.cubic_spline` (option ``boundary``)
bspline       :func:`~.splines.bspline` (option ``degree``)
============  ==================================================================================

Timing (every method but lspb accepts the option ``times``, the knot times):

* only a ``duration``: that duration, segment times allocated from the chord lengths;
* only ``vmax``/``amax``: the shortest duration within them (the polynomial methods are
  time-scaled exactly: e.g. rest-to-rest cubic ``T = max(1.5 Δq/vmax, √(6 Δq/amax))``,
  quintic ``T = max(1.875 Δq/vmax, √(5.7735 Δq/amax))`` over the joints; segment proportions
  from each segment's slowest-joint LSPB minimum time);
* both: the duration, which must respect the limits (else an error gives the minimum);
* neither (and no ``times``): an error.
"""

from __future__ import annotations

from typing import Any

from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.safety import quote
from manip.trajectory.arguments import positive_duration
from manip.trajectory.base import PiecewisePolynomial
from manip.trajectory.blends import lspb_via
from manip.trajectory.polynomial import cubic_via, quintic_via, waypoint_array
from manip.trajectory.splines import bspline, cubic_spline, min_jerk_via, timed
from manip.trajectory.trapezoidal import lspb
from manip.validate import real_array

__all__ = ["GENERATOR_METHODS", "joint_trajectory"]

#: Method names of :func:`joint_trajectory`.
GENERATOR_METHODS = ("cubic", "quintic", "min-jerk", "lspb", "spline", "bspline")

_OPTIONS: dict[str, tuple[str, ...]] = {
    "cubic": ("times", "velocities"),
    "quintic": ("times", "velocities", "accelerations"),
    "min-jerk": ("times",),
    "lspb": ("durations", "exact", "blends"),
    "spline": ("times", "boundary"),
    "bspline": ("times", "degree"),
}


def joint_trajectory(
    method: str,
    waypoints: ArrayLike,
    *,
    duration: float | None = None,
    vmax: ArrayLike | float | None = None,
    amax: ArrayLike | float | None = None,
    **options: Any,
) -> PiecewisePolynomial:
    """A synchronised joint-space trajectory through waypoints by the named method.

    Args:
        method: One of :data:`GENERATOR_METHODS`.
        waypoints: Start, vias…, goal: shape (K, dof), K ≥ 2 [rad] / [m] (a 1-D array: K
            waypoints of one joint).
        duration: Total duration [s].
        vmax: Speed limits (dof,) or a scalar [rad/s] / [m/s].
        amax: Acceleration limits (dof,) or a scalar [rad/s²] / [m/s²].
        **options: Method options (module docstring), e.g. ``velocities="continuous"``,
            ``exact="pseudo"``, ``boundary="natural"``, ``degree=5``, ``times=[...]``.

    Returns:
        The trajectory, ``method`` set to the method name.

    Raises:
        InvalidInput: unknown method or option, bad waypoints, nothing to time the motion by,
            or a duration too short for the limits.
    """
    if not isinstance(method, str) or method not in GENERATOR_METHODS:
        raise InvalidInput(
            f"unknown trajectory method {quote(method)}; choose one of "
            f"{', '.join(GENERATOR_METHODS)}"
        )
    unknown = sorted(set(options) - set(_OPTIONS[method]))
    if unknown:
        valid = ", ".join(_OPTIONS[method]) or "none"
        raise InvalidInput(
            f"unknown option {quote(unknown[0])} for method {method} (valid: {valid})"
        )
    w = waypoint_array(waypoints)
    if duration is not None:
        duration = positive_duration(duration)
    times = options.pop("times", None)
    if times is None and duration is None and vmax is None and amax is None:
        if not (method == "lspb" and options.get("durations") is not None):
            raise InvalidInput(f"{method}: give a duration, vmax/amax or times")
    timing = {"times": times, "duration": duration, "vmax": vmax, "amax": amax}

    if method == "cubic":
        velocities = options.get("velocities", "heuristic")
        traj = timed(lambda t: cubic_via(w, t, velocities=velocities), w, **timing)
    elif method == "quintic":
        velocities = options.get("velocities", "heuristic")
        accelerations = options.get("accelerations")
        traj = timed(
            lambda t: quintic_via(w, t, velocities=velocities, accelerations=accelerations),
            w,
            **timing,
        )
    elif method == "min-jerk":
        traj = min_jerk_via(w, **timing)
    elif method == "spline":
        traj = cubic_spline(w, boundary=options.get("boundary", "clamped"), **timing)
    elif method == "bspline":
        traj = bspline(w, degree=options.get("degree", 3), **timing)
    else:
        if amax is None:
            raise InvalidInput("lspb needs an acceleration limit amax (and optionally vmax)")
        if w.shape[0] == 2:  # exact is moot without via points
            durations = options.get("durations")
            if durations is not None:
                if duration is not None:
                    raise InvalidInput("give durations or duration, not both")
                values = real_array(durations, "durations", finite=False).reshape(-1)
                if values.size != 1:
                    raise InvalidInput(
                        f"durations has {values.size} values, expected 1 (one per segment)"
                    )
                duration = positive_duration(values[0], "durations[0]")
            traj = lspb(
                w[0],
                w[1],
                vmax=vmax,
                amax=amax,
                duration=duration,
                blends=options.get("blends", "common"),
            )
        else:
            if "blends" in options:
                raise InvalidInput("the blends option applies to lspb between two waypoints only")
            traj = lspb_via(
                w,
                vmax=vmax,
                amax=amax,
                durations=options.get("durations"),
                duration=duration,
                exact=options.get("exact", False),
            )
    traj.method = method
    return traj
