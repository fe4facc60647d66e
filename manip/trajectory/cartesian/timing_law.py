"""Timing of a Cartesian path: the law ``s(t)`` of its parameter, rest to rest.

:func:`path_timing` is trapezoidal (constant acceleration, cruise, constant braking) or quintic
(``10τ³ − 15τ⁴ + 6τ⁵``), for a duration or as fast as Cartesian speed and acceleration caps
allow (the tool's angular caps through the path's angular rate). :func:`times_of` inverts a
timing law (the times at which it reaches given ``s``) and :func:`truncated` cuts one short.
"""

from __future__ import annotations

import math

import numpy as np

from manip.errors import InvalidInput
from manip.spatial import FloatArray
from manip.trajectory.arguments import positive, positive_duration
from manip.trajectory.base import PiecewisePolynomial, Trajectory
from manip.trajectory.paths import CartesianPath
from manip.validate import choice

__all__ = [
    "DEFAULT_ACCELERATION",
    "DEFAULT_ANGULAR_ACCELERATION",
    "DEFAULT_ANGULAR_SPEED",
    "DEFAULT_SPEED",
    "PROFILES",
    "path_timing",
    "times_of",
    "truncated",
]

#: Timing laws of the path parameter.
PROFILES = ("trapezoidal", "quintic")

#: Default Cartesian speed [m/s] and acceleration [m/s²] of the tool origin.
DEFAULT_SPEED = 0.25
DEFAULT_ACCELERATION = 1.0
#: Default angular speed [rad/s] and acceleration [rad/s²] of the tool.
DEFAULT_ANGULAR_SPEED = 1.0
DEFAULT_ANGULAR_ACCELERATION = 4.0


def path_timing(
    path: CartesianPath,
    *,
    duration: float | None = None,
    speed: float | None = None,
    acceleration: float | None = None,
    angular_speed: float | None = None,
    angular_acceleration: float | None = None,
    profile: str = "trapezoidal",
) -> PiecewisePolynomial:
    """The timing law ``s(t)`` of a path, rest to rest, as a one-joint trajectory.

    With ``duration`` the law lasts exactly that long (trapezoidal: a third accelerating, a
    third cruising, a third braking). Otherwise it is as fast as the caps allow: the origin's
    speed ``speed`` [m/s] and acceleration ``acceleration`` [m/s²], and the tool's angular speed
    and acceleration through the path's largest angular rate ``‖ω_s‖`` [rad/m] (a rotation in
    place has ``s`` = angle and uses the angular caps only). Defaults: 0.25 m/s, 1 m/s²,
    1 rad/s, 4 rad/s².

    Args:
        path: The path (its length and angular rate).
        duration: Duration [s] instead of the caps.
        speed: Largest speed of the frame origin [m/s].
        acceleration: Largest acceleration along the path [m/s²].
        angular_speed: Largest angular speed [rad/s].
        angular_acceleration: Largest angular acceleration from speeding up along the path
            [rad/s²] (the ``dω_s/ds ṡ²`` part is not capped).
        profile: ``"trapezoidal"`` (constant acceleration, cruise, constant braking; triangular
            when the path is short) or ``"quintic"`` (``10τ³ − 15τ⁴ + 6τ⁵``: zero acceleration at
            both ends; peak speed ``15/8 · L/T``, peak acceleration ``10/√3 · L/T²``).

    Returns:
        A :class:`PiecewisePolynomial` with one joint, ``s(0) = 0``, ``s(T) = length``.

    Raises:
        InvalidInput: ``duration`` together with a cap, a non-positive value, unknown profile.
    """
    choice(profile, "timing profile", PROFILES)
    L = path.length
    caps = {
        "speed": speed,
        "acceleration": acceleration,
        "angular_speed": angular_speed,
        "angular_acceleration": angular_acceleration,
    }
    for name, value in caps.items():
        if value is not None:
            positive(value, name)
    if duration is not None:
        given = [name for name, value in caps.items() if value is not None]
        if given:
            raise InvalidInput(
                f"give a duration or speed/acceleration limits, not both ({given[0]})"
            )
        T = positive_duration(duration)
        if profile == "quintic":
            return _quintic(L, T)
        tb = T / 3.0
        return _trapezoid(L, 1.5 * L / T, 4.5 * L / T**2, tb)
    w = path.max_angular_rate
    ang_v = DEFAULT_ANGULAR_SPEED if angular_speed is None else float(angular_speed)
    ang_a = (
        DEFAULT_ANGULAR_ACCELERATION
        if angular_acceleration is None
        else float(angular_acceleration)
    )
    if path.unit == "rad":
        v, a = ang_v, ang_a
    else:
        v = DEFAULT_SPEED if speed is None else float(speed)
        a = DEFAULT_ACCELERATION if acceleration is None else float(acceleration)
        if w > 0:
            v, a = min(v, ang_v / w), min(a, ang_a / w)
    if profile == "quintic":
        T = max(15.0 * L / (8.0 * v), math.sqrt(10.0 / math.sqrt(3.0) * L / a))
        return _quintic(L, T)
    if L <= v * v / a:  # triangular
        tb = math.sqrt(L / a)
        return _trapezoid(L, a * tb, a, tb)
    return _trapezoid(L, v, a, v / a)


def _trapezoid(L: float, v: float, a: float, tb: float) -> PiecewisePolynomial:
    """Accelerate at a for tb, cruise at v, brake at a for tb (v = a tb).

    Raises:
        InvalidInput: blends too short next to the cruise to be told apart in floating point
            (a speed far too small for the acceleration).
    """
    cruise = L / v - tb
    if tb < 1e-12 * cruise:
        raise InvalidInput(
            f"a speed of {v:.3g} with an acceleration of {a:.3g} makes a {cruise:.3g} s cruise "
            f"with {tb:.3g} s blends, too short to resolve: give a larger speed or duration"
        )
    x = [0.0, tb]
    c = [[a / 2, 0.0, 0.0]]
    if cruise > 1e-12 * tb:
        x.append(tb + cruise)
        c.append([0.0, v, a * tb**2 / 2])
    x.append(x[-1] + tb)
    c.append([-a / 2, a * tb, L - a * tb**2 / 2])
    coeff = np.array(c).T[:, :, None]
    return PiecewisePolynomial(x, coeff, "trapezoidal")


def _quintic(L: float, T: float) -> PiecewisePolynomial:
    c = np.array([6 * L / T**5, -15 * L / T**4, 10 * L / T**3, 0.0, 0.0, 0.0])
    return PiecewisePolynomial([0.0, T], c[:, None, None], "quintic")


def times_of(timing: Trajectory, s: FloatArray) -> FloatArray:
    """Times at which a non-decreasing ``s(t)`` reaches ``s`` (vectorised bisection)."""
    lo = np.zeros(s.size)
    hi = np.full(s.size, timing.duration)
    for _ in range(64):
        mid = 0.5 * (lo + hi)
        below = timing.position(mid)[:, 0] < s
        lo = np.where(below, mid, lo)
        hi = np.where(below, hi, mid)
    t = 0.5 * (lo + hi)
    t[s <= 0] = 0.0
    return t


def truncated(timing: PiecewisePolynomial, t_end: float) -> PiecewisePolynomial:
    """The timing law cut at ``t_end`` [s] (for the motion up to the last good knot)."""
    x = timing.breakpoints()
    keep = int(np.searchsorted(x, t_end - 1e-12 * max(1.0, t_end), side="left"))
    keep = max(keep, 1)
    xs = np.concatenate([x[:keep], [t_end]])
    return PiecewisePolynomial(xs, timing.coefficients[:, :keep], timing.method)
