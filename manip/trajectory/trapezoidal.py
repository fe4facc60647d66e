"""Rest-to-rest linear segment with parabolic blends (LSPB, trapezoidal velocity; Craig ch. 7.3).

* :func:`lspb`: rest to rest, every joint synchronised, from speed and acceleration limits
  (the minimum duration) or for a given duration; a triangular profile when the cruise speed
  is not reached.
* :func:`blend_time`, :func:`lspb_min_time`: Craig's blend formula and the minimum duration.
* :class:`QuadraticPieces` merges per-joint quadratic pieces into one
  :class:`~manip.trajectory.base.PiecewisePolynomial`; :func:`common_min_time` and
  :func:`check_long_enough` size a segment. :mod:`manip.trajectory.blends` builds the via-point
  blends on them.

Every result is a :class:`~manip.trajectory.base.PiecewisePolynomial` of quadratic segments
(``method="lspb"``), continuous in position and velocity, with ``|q̈|`` at most the given
acceleration (equal to it in the blends) and ``|q̇|`` at most the given speed.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.safety import quote
from manip.spatial import FloatArray
from manip.trajectory.arguments import positive_duration
from manip.trajectory.base import PiecewisePolynomial
from manip.trajectory.polynomial import DURATION_SLACK, check_long, joint_vector, limit_vector
from manip.validate import real_array

__all__ = [
    "BLEND_MODES",
    "QuadraticPieces",
    "blend_time",
    "check_long_enough",
    "common_min_time",
    "lspb",
    "lspb_min_time",
]

#: How the joints of :func:`lspb` share their blends.
BLEND_MODES = ("common", "per-joint")


def lspb_min_time(
    distance: ArrayLike, vmax: ArrayLike | float, amax: ArrayLike | float
) -> FloatArray:
    """The shortest rest-to-rest LSPB over ``distance`` with speed and acceleration limits.

    ``T = D/vmax + vmax/amax`` when ``D ≥ vmax²/amax`` (the cruise speed is reached,
    trapezoid), else ``T = 2 √(D/amax)`` (triangle).

    Args:
        distance: ``|Δq|`` per joint [rad] / [m].
        vmax: Speed limits (``inf`` for none) [rad/s] / [m/s].
        amax: Acceleration limits [rad/s²] / [m/s²].

    Returns:
        Minimum durations, the shape of the broadcast inputs [s].
    """
    d = np.abs(real_array(distance, "distance", finite=False))
    v = real_array(vmax, "vmax", finite=False)
    a = real_array(amax, "amax", finite=False)
    with np.errstate(divide="ignore", invalid="ignore"):
        trapezoid = d * (a / v) >= v
        t = np.where(trapezoid, d / v + v / a, 2.0 * np.sqrt(d / a))
    return np.where(d > 0, t, 0.0)


def blend_time(
    theta0: ArrayLike, thetaf: ArrayLike, duration: float, acceleration: ArrayLike
) -> FloatArray:
    """Craig's blend duration of a rest-to-rest LSPB (eq. 7.18).

    ``t_b = t/2 − √(θ̈² t² − 4 θ̈ (θf − θ0)) / (2 θ̈)`` for ``θf > θ0`` (in general with
    ``|θ̈|`` and ``|θf − θ0|``: the smaller root), which needs ``|θ̈| ≥ 4 |θf − θ0| / t²``
    (equality: a triangle, ``t_b = t/2``).

    Args:
        theta0: Start values [rad] / [m].
        thetaf: End values.
        duration: Duration ``t`` [s].
        acceleration: Blend accelerations ``|θ̈|`` [rad/s²] / [m/s²].

    Returns:
        Blend durations [s] (0 where ``θf = θ0``).

    Raises:
        InvalidInput: an acceleration is too small for the duration.
    """
    t = positive_duration(duration)
    d = np.abs(real_array(thetaf, "thetaf") - real_array(theta0, "theta0"))
    a = np.abs(real_array(acceleration, "acceleration", finite=False))
    a, d = np.broadcast_arrays(a, d)
    need = 4.0 * d / t**2
    short = a < need * (1.0 - DURATION_SLACK)
    if np.any(short):
        k = int(np.flatnonzero(short.reshape(-1))[0])
        raise InvalidInput(
            f"acceleration {a.reshape(-1)[k]:.6g} is too small to move "
            f"{d.reshape(-1)[k]:.6g} in {t:.6g} s: it must be at least "
            f"{need.reshape(-1)[k]:.6g} (4 |Δθ| / t²)"
        )
    out = np.zeros(d.shape)
    moving = d != 0
    # the smaller root of |θ̈| t_b² − |θ̈| t t_b + |Δθ| = 0 (Craig's formula with θ̈ > 0)
    # in the stable form 2 |Δθ| / (|θ̈| t + √disc) (no cancellation for small moves)
    am, dm = a[moving], d[moving]
    root = np.sqrt(am) * np.sqrt(np.maximum(am * t**2 - 4.0 * dm, 0.0))  # √disc, no overflow
    out[moving] = 2.0 * dm / (am * t + root)
    return np.minimum(out, t / 2.0)


# ---------------------------------------------------------------------- piecewise quadratics
class QuadraticPieces:
    """Per joint, quadratic pieces ``q + v (t − s) + a (t − s)² / 2`` starting at times ``s``."""

    def __init__(self, dof: int) -> None:
        self.rows: list[list[tuple[float, float, float, float]]] = [[] for _ in range(dof)]

    def add(self, joint: int, start: float, length: float, q: float, v: float, a: float) -> None:
        """A piece of ``joint`` from time ``start`` for ``length`` [s] (none when empty)."""
        if length > 0:
            self.rows[joint].append((float(start), float(q), float(v), float(a)))

    def build(self, duration: float) -> PiecewisePolynomial:
        """Merge the joints' pieces on the union of their breakpoints."""
        eps = 1e-14 * duration
        starts = np.unique(np.concatenate([[0.0], *[[p[0] for p in r] for r in self.rows]]))
        keep = [0.0]
        for s in starts[1:]:
            if s - keep[-1] > eps and duration - s > eps:
                keep.append(float(s))
        x = np.array([*keep, duration])
        c = np.zeros((3, x.size - 1, len(self.rows)))
        mid = 0.5 * (x[:-1] + x[1:])
        for j, row in enumerate(self.rows):
            p = np.array(row, dtype=float).reshape(-1, 4)
            if p.size == 0:
                raise AssertionError("a joint without pieces")  # pragma: no cover
            index = np.clip(np.searchsorted(p[:, 0], mid, side="right") - 1, 0, len(p) - 1)
            s, q, v, a = p[index].T
            d = x[:-1] - s
            c[0, :, j] = 0.5 * a
            c[1, :, j] = v + a * d
            c[2, :, j] = q + v * d + 0.5 * a * d * d
        return PiecewisePolynomial(x, c, method="lspb")


def _check_mode(blends: str) -> None:
    if not isinstance(blends, str) or blends not in BLEND_MODES:
        raise InvalidInput(f"blends must be one of {', '.join(BLEND_MODES)}, got {quote(blends)}")


def lspb(
    q0: ArrayLike,
    q1: ArrayLike,
    *,
    amax: ArrayLike | float,
    vmax: ArrayLike | float | None = None,
    duration: float | None = None,
    blends: str = "common",
) -> PiecewisePolynomial:
    """Rest-to-rest linear segment with parabolic blends (trapezoidal velocity), synchronised.

    ``blends="common"`` (default): every joint uses the same blend time ``t_b`` and duration,
    so the motion is a straight line in joint space; joint ``j`` accelerates at
    ``Δq_j / (t_b (T − t_b))`` and cruises at ``Δq_j / (T − t_b)``. The limits of the joints
    combine as ``V = min_j vmax_j/|Δq_j|`` and ``A = min_j amax_j/|Δq_j|`` on the path
    parameter, whose minimum time is :func:`lspb_min_time` ``(1, V, A)`` (at least the slowest
    joint's own minimum time; the joint that sets ``V`` touches its speed limit, the one that
    sets ``A`` its acceleration limit). With a duration, the blend is Craig's :func:`blend_time`
    at the largest acceleration the limits allow.

    ``blends="per-joint"``: every joint blends at its own full acceleration ``amax_j`` with
    Craig's :func:`blend_time` for the common duration (the slowest joint's minimum time when
    none is given); the joints still start and end together but do not move on a straight line.

    Args:
        q0: Start joint values (dof,) [rad] / [m].
        q1: End joint values (dof,).
        amax: Acceleration limits (dof,) or a scalar [rad/s²] / [m/s²].
        vmax: Speed limits (dof,) or a scalar [rad/s] / [m/s]; None for none (a triangular
            profile).
        duration: Duration [s]; None for the minimum the limits allow.
        blends: ``"common"`` or ``"per-joint"``.

    Returns:
        Up to three quadratic segments per joint, ``method="lspb"``.

    Raises:
        InvalidInput: bad input, a duration shorter than the limits allow (the message gives
            the minimum), or ``q0 = q1`` without a duration.
    """
    a0 = joint_vector(q0, "q0")
    a1 = joint_vector(q1, "q1", a0.size)
    dof = a0.size
    amax_ = limit_vector(amax, "amax", dof, finite=True)
    vmax_ = limit_vector(vmax, "vmax", dof)
    _check_mode(blends)
    T = None if duration is None else positive_duration(duration)
    delta = a1 - a0
    dist = np.abs(delta)
    moving = dist > 0
    if not np.any(moving):
        if T is None:
            raise InvalidInput("q0 and q1 are equal: give a duration for a motion that stays")
        return PiecewisePolynomial([0.0, T], np.stack([np.zeros(dof), np.zeros(dof), a0])[:, None])
    pieces = QuadraticPieces(dof)
    if blends == "common":
        V = float(np.min(vmax_[moving] / dist[moving]))
        A = float(np.min(amax_[moving] / dist[moving]))
        t_min = common_min_time(delta, vmax_, amax_)
        if T is None:
            T = check_long(t_min, "vmax/amax")
            tb = V / A if A / V >= V else T / 2.0
        else:
            check_long_enough(T, t_min)
            tb = float(blend_time(0.0, 1.0, T, A))
        if T - 2.0 * tb <= 1e-12 * T:
            tb = T / 2.0
        acc = delta / (tb * (T - tb))
        vel = acc * tb
        for j in range(dof):
            _add_lspb(pieces, j, a0[j], a1[j], T, tb, vel[j], acc[j])
        return pieces.build(T)
    t_min = float(np.max(lspb_min_time(dist, vmax_, amax_)))
    if T is None:
        T = check_long(t_min, "vmax/amax")
    else:
        check_long_enough(T, t_min)
    tb_all = blend_time(a0, a1, T, amax_)
    for j in range(dof):
        if not (moving[j] and tb_all[j] > 0):  # (a move too small to blend is no move)
            pieces.add(j, 0.0, T, a0[j], 0.0, 0.0)
            continue
        tbj = T / 2.0 if T - 2.0 * tb_all[j] <= 1e-12 * T else float(tb_all[j])
        acc = delta[j] / (tbj * (T - tbj))
        _add_lspb(pieces, j, a0[j], a1[j], T, tbj, acc * tbj, acc)
    return pieces.build(T)


def check_long_enough(T: float, t_min: float) -> None:
    """Refuse a duration ``T`` [s] shorter than the minimum ``t_min`` [s] the limits allow
    (to the relative slack :data:`~manip.trajectory.polynomial.DURATION_SLACK`)."""
    if T < t_min * (1.0 - DURATION_SLACK):
        raise InvalidInput(
            f"duration {T:.6g} s is too short for vmax/amax: the minimum is {t_min:.6g} s"
        )


def _add_lspb(
    pieces: QuadraticPieces,
    j: int,
    q0: float,
    q1: float,
    T: float,
    tb: float,
    vel: float,
    acc: float,
) -> None:
    pieces.add(j, 0.0, tb, q0, 0.0, acc)
    pieces.add(j, tb, T - 2.0 * tb, q0 + 0.5 * acc * tb * tb, vel, 0.0)
    pieces.add(j, T - tb, tb, q1 - 0.5 * acc * tb * tb, vel, -acc)


def common_min_time(delta: FloatArray, vmax: FloatArray, amax: FloatArray) -> float:
    """The minimum duration of a common-blend :func:`lspb` over ``delta`` (0 if no motion)."""
    dist = np.abs(delta)
    moving = dist > 0
    if not np.any(moving):
        return 0.0
    V = float(np.min(vmax[moving] / dist[moving]))
    A = float(np.min(amax[moving] / dist[moving]))
    return float(lspb_min_time(1.0, V, A))
