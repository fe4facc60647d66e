"""Linear segments with parabolic blends (LSPB) through via points (Craig ch. 7.3).

* :func:`lspb_via`: Craig's linear segments through via points with parabolic blends at them.
  The straight lines run through the via points, the blends cut the corners: **the trajectory
  passes near, not through, the via points** (at via ``k`` it misses by
  ``θ̈_k t_k² / 8 = (θ̇_kl − θ̇_jk)² / (8 θ̈_k)``). ``exact="stop"`` (rest-to-rest LSPB between
  consecutive waypoints) or ``exact="pseudo"`` (Craig's pseudo via points either side of each
  via, on a straight line through it) pass through every via point exactly.
* The rest-to-rest segment (:func:`lspb`, :func:`blend_time`, :func:`lspb_min_time`) is
  :mod:`manip.trajectory.trapezoidal`, re-exported here.

Every result is a :class:`~manip.trajectory.base.PiecewisePolynomial` of quadratic segments
(``method="lspb"``), continuous in position and velocity, with ``|q̈|`` at most the given
acceleration (equal to it in the blends) and ``|q̇|`` at most the given speed.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from manip.errors import InvalidInput
from manip.safety import quote
from manip.spatial import FloatArray
from manip.trajectory.arguments import positive_duration
from manip.trajectory.base import PiecewisePolynomial
from manip.trajectory.polynomial import DURATION_SLACK, check_long, limit_vector, waypoint_array
from manip.trajectory.trapezoidal import (
    BLEND_MODES,
    QuadraticPieces,
    blend_time,
    check_long_enough,
    common_min_time,
    lspb,
    lspb_min_time,
)
from manip.validate import real_array

__all__ = [
    "lspb",
    "lspb_via",
    "blend_time",
    "lspb_min_time",
    "BLEND_MODES",
    "EXACT_MODES",
]

#: Values of ``exact`` in :func:`lspb_via` besides ``False``.
EXACT_MODES = ("stop", "pseudo")

#: Pseudo via points sit this fraction of the shorter adjacent segment before and after a via.
PSEUDO_FRACTION = 0.25

_MAX_ITERATIONS = 20000


class _ViaPlan:
    """Craig's via-point LSPB for every joint (vectorised over joints).

    Attributes:
        theta: Waypoints (n, dof); td: durations between them (n − 1,); tau: via times (n,).
        vel: Linear-segment velocities (n − 1, dof); blend: blend durations (n, dof) (first
        and last at the ends, the rest centred on the via times); acc: signed blend
        accelerations (n, dof); linear: durations of the linear segments (n − 1, dof);
        disc: the square-root arguments of the first and last blends (2, dof).
    """

    def __init__(self, theta: FloatArray, td: FloatArray, amax: FloatArray) -> None:
        n, dof = theta.shape
        self.theta, self.td = theta, td
        self.tau = np.concatenate([[0.0], np.cumsum(td)])
        d = np.diff(theta, axis=0)
        vel = d / td[:, None]
        blend = np.zeros((n, dof))
        acc = np.zeros((n, dof))
        disc = np.zeros((2, dof))
        for end, (seg, point, sign) in enumerate(((0, 0, 1.0), (n - 2, n - 1, -1.0))):
            disc[end] = td[seg] ** 2 - 2.0 * np.abs(d[seg]) / amax
            blend[point] = td[seg] - np.sqrt(np.maximum(disc[end], 0.0))
            with np.errstate(divide="ignore", invalid="ignore"):
                vel[seg] = np.where(d[seg] != 0, d[seg] / (td[seg] - 0.5 * blend[point]), 0.0)
            acc[point] = sign * np.sign(d[seg]) * amax
        dv = np.diff(vel, axis=0)
        blend[1:-1] = np.abs(dv) / amax
        acc[1:-1] = np.sign(dv) * amax
        linear = td[:, None] - 0.5 * blend[:-1] - 0.5 * blend[1:]
        linear[0] -= 0.5 * blend[0]
        linear[-1] -= 0.5 * blend[-1]
        self.vel, self.blend, self.acc, self.linear, self.disc = vel, blend, acc, linear, disc

    def problems(self, vmax: FloatArray, pseudo: NDArray[np.bool_] | None = None) -> FloatArray:
        """Per segment, how far from feasible (> 1 means infeasible), shape (n − 1,).

        The ratio is the worst of: speed / vmax, (blend time the segment must hold) / td,
        a missing real root of the first/last blend, and, for the segments between a via's
        pseudo via points (``pseudo``: a boolean mask), each adjacent blend's half over half
        the segment.
        """
        td = self.td[:, None]
        need = 0.5 * self.blend[:-1] + 0.5 * self.blend[1:]
        need[0] += 0.5 * self.blend[0]
        need[-1] += 0.5 * self.blend[-1]
        ratio = np.maximum(need / td, np.abs(self.vel) / vmax)
        # no real root for the first/last blend: infeasible by the missing share of td²
        bad_disc = np.maximum(0.0, -self.disc) / td[[0, -1]] ** 2
        ratio[0] = np.maximum(ratio[0], np.where(bad_disc[0] > 0, 1.0 + bad_disc[0], 0.0))
        ratio[-1] = np.maximum(ratio[-1], np.where(bad_disc[1] > 0, 1.0 + bad_disc[1], 0.0))
        if pseudo is not None and np.any(pseudo):
            # each blend's half within half the segment: max(blend) / td
            halves = np.maximum(self.blend[:-1], self.blend[1:]) / td
            ratio[pseudo] = np.maximum(ratio[pseudo], halves[pseudo])
        return np.max(ratio, axis=1)

    def trajectory(self) -> PiecewisePolynomial:
        theta, tau, vel, blend, acc = self.theta, self.tau, self.vel, self.blend, self.acc
        n, dof = theta.shape
        T = float(tau[-1])
        linear = np.maximum(self.linear, 0.0)
        pieces = QuadraticPieces(dof)

        def line(seg: int, j: int, s: float) -> float:
            if seg < n - 2:  # through θ_{seg+1} at τ_{seg+1}
                return theta[seg + 1, j] - vel[seg, j] * (tau[seg + 1] - s)
            return theta[seg, j] + vel[seg, j] * (s - tau[seg])  # the last: through θ_{n−2}

        for j in range(dof):
            pieces.add(j, 0.0, blend[0, j], theta[0, j], 0.0, acc[0, j])
            for seg in range(n - 1):
                s = blend[0, j] if seg == 0 else tau[seg] + 0.5 * blend[seg, j]
                pieces.add(j, s, linear[seg, j], line(seg, j, s), vel[seg, j], 0.0)
                if seg < n - 2:
                    k = seg + 1
                    s = tau[k] - 0.5 * blend[k, j]
                    pieces.add(j, s, blend[k, j], line(seg, j, s), vel[seg, j], acc[k, j])
            s = T - blend[-1, j]
            pieces.add(j, s, blend[-1, j], line(n - 2, j, s), vel[-1, j], acc[-1, j])
            if not pieces.rows[j]:
                pieces.add(j, 0.0, T, theta[0, j], 0.0, 0.0)
        return pieces.build(T)


def _via_lower_bounds(theta: FloatArray, vmax: FloatArray, amax: FloatArray) -> FloatArray:
    """Per segment, durations below which Craig's formulas cannot meet the limits."""
    dist = np.abs(np.diff(theta, axis=0))
    with np.errstate(divide="ignore", invalid="ignore"):
        low = dist / vmax
        # first and last segments: the blend from rest needs D/vmax + vmax/(2 amax), and a real
        # root needs √(2 D / amax)
        ends = np.where(
            vmax * vmax <= 2.0 * dist * amax,
            dist / vmax + vmax / (2.0 * amax),
            np.sqrt(2.0 * dist / amax),
        )
    low[0] = np.maximum(low[0], ends[0])
    low[-1] = np.maximum(low[-1], ends[-1])
    return np.max(np.where(dist > 0, low, 0.0), axis=1)


def _allocate(
    theta: FloatArray, vmax: FloatArray, amax: FloatArray, pseudo: NDArray[np.bool_] | None = None
) -> FloatArray:
    """Near-minimal segment durations: grow the lower bounds until every blend fits."""
    td = _via_lower_bounds(theta, vmax, amax)
    still = np.flatnonzero(td <= 0)
    if still.size:
        k = int(still[0])
        raise InvalidInput(
            f"waypoints {k + 1} and {k + 2} are equal: give durations for a segment that stays"
        )
    for _ in range(_MAX_ITERATIONS):
        plan = _ViaPlan(theta, td, amax)
        worst = plan.problems(vmax, pseudo)
        bad = worst > 1.0 + 1e-12
        if not np.any(bad):
            return td
        grow = 1.0 + np.minimum(0.25, 0.5 * (worst[bad] - 1.0)) + 1e-4
        td = td.copy()
        td[bad] *= grow
    raise InvalidInput("could not fit the via-point blends: give durations")  # pragma: no cover


def _segment_durations(
    theta: FloatArray,
    vmax: FloatArray,
    amax: FloatArray,
    durations: ArrayLike | None,
    duration: float | None,
    minimum: FloatArray,
) -> tuple[FloatArray, bool]:
    """The durations to use and whether they were given (True) or allocated (False)."""
    m = theta.shape[0] - 1
    if durations is not None:
        if duration is not None:
            raise InvalidInput("give durations or duration, not both")
        td = real_array(durations, "durations", finite=False).reshape(-1)
        if td.size != m:
            raise InvalidInput(f"durations has {td.size} values, expected {m} (one per segment)")
        if not np.all(np.isfinite(td)) or np.any(td <= 0):
            raise InvalidInput(f"durations must be positive and finite, got {quote(durations)}")
        return td, True
    if duration is None:
        check_long(float(np.sum(minimum)), "vmax/amax")
        return minimum, False
    T = positive_duration(duration)
    total = float(np.sum(minimum))
    check_long_enough(T, total)
    return minimum * (T / total), True


def lspb_via(
    waypoints: ArrayLike,
    *,
    amax: ArrayLike | float,
    vmax: ArrayLike | float | None = None,
    durations: ArrayLike | None = None,
    duration: float | None = None,
    exact: bool | str = False,
) -> PiecewisePolynomial:
    """Linear segments with parabolic blends through via points (Craig ch. 7.3).

    Joint ``j`` blends at ``|θ̈| = amax_j``. With ``t_djk`` the duration between via points
    ``j`` and ``k`` (the via times are their running sums; the trajectory starts at rest at the
    first waypoint at t = 0 and ends at rest at the goal at t = Σ t_d):

    * first segment: ``t_1 = t_d12 − √(t_d12² − 2 (θ2 − θ1)/θ̈1)``,
      ``θ̇_12 = (θ2 − θ1)/(t_d12 − t_1/2)``;
    * interior segments: ``θ̇_jk = (θk − θj)/t_djk``; blends ``t_k = (θ̇_kl − θ̇_jk)/θ̈_k``
      centred on the via times, ``θ̈_k = SGN(θ̇_kl − θ̇_jk) |θ̈_k|``;
    * last segment: ``t_n = t_d − √(t_d² + 2 (θn − θ_{n−1})/θ̈n)``,
      ``θ̇ = (θn − θ_{n−1})/(t_d − t_n/2)``;
    * linear durations ``t_jk = t_djk − t_j/2 − t_k/2`` (minus the whole first/last blend).

    The straight lines pass through the via points at the via times; the blends cut the
    corners, so the trajectory passes *near* the via points, missing via ``k`` by
    ``θ̈_k t_k² / 8`` at its via time. To pass through them exactly:

    * ``exact="stop"``: rest-to-rest :func:`lspb` (common blends: straight lines in joint space)
      between consecutive waypoints, stopping at each;
    * ``exact="pseudo"`` (or ``True``): Craig's pseudo via points: each via ``θk`` is replaced
      by two points ``θk ∓ v_k δ_k`` at times ``τ_k ∓ δ_k`` (``v_k`` Craig's heuristic via
      velocity, ``δ_k`` a quarter of the shorter adjacent duration) so that the straight line
      between them passes through ``θk`` at ``τ_k``; the blends at the pseudo points are kept
      within ``δ_k`` of them. The arm does not stop (except joints whose heuristic velocity
      is zero, which pause at the via).

    Durations: given per segment (``durations``), or allocated: each segment's lower bound
    from the speed limit (and, first and last, the blend from rest), grown by small factors
    until every blend fits (near the minimum for the limits; ``exact="stop"`` uses each
    segment's minimum common-blend :func:`lspb` time). A total ``duration`` stretches the
    allocation (it must be at least the allocated total).

    Args:
        waypoints: Start, vias, goal: shape (K, dof), K ≥ 2 [rad] / [m].
        amax: Blend accelerations (dof,) or a scalar [rad/s²] / [m/s²].
        vmax: Speed limits (dof,) or a scalar [rad/s] / [m/s]; None for none.
        durations: Durations between consecutive waypoints (K − 1,) [s] (for
            ``exact="pseudo"``: between the original waypoints).
        duration: Total duration instead [s].
        exact: ``False`` (Craig: near the vias), ``"stop"``, ``"pseudo"`` / ``True``.

    Returns:
        Quadratic segments, ``method="lspb"``.

    Raises:
        InvalidInput: bad input, or durations too short for the accelerations (a blend does
            not fit) or for the speed limits.
    """
    theta = waypoint_array(waypoints)
    n, dof = theta.shape
    amax_ = limit_vector(amax, "amax", dof, finite=True)
    vmax_ = limit_vector(vmax, "vmax", dof)
    if exact is True:
        exact = "pseudo"
    if exact is not False and not (isinstance(exact, str) and exact in EXACT_MODES):
        raise InvalidInput(f"exact must be False, True, 'stop' or 'pseudo', got {quote(exact)}")
    if duration is not None:
        positive_duration(duration)
    if n == 2 and exact != "stop":
        if durations is not None:
            if duration is not None:
                raise InvalidInput("give durations or duration, not both")
            td = real_array(durations, "durations", finite=False).reshape(-1)
            if td.size != 1:
                raise InvalidInput(f"durations has {td.size} values, expected 1 (one per segment)")
            duration = float(td[0])
        return lspb(
            theta[0], theta[1], amax=amax_, vmax=vmax_, duration=duration, blends="per-joint"
        )
    if exact == "stop":
        minimum = np.array([common_min_time(d, vmax_, amax_) for d in np.diff(theta, axis=0)])
        if durations is None and np.any(minimum <= 0):
            k = int(np.flatnonzero(minimum <= 0)[0])
            raise InvalidInput(
                f"waypoints {k + 1} and {k + 2} are equal: give durations for a segment that stays"
            )
        td, _ = _segment_durations(theta, vmax_, amax_, durations, duration, minimum)
        short = np.flatnonzero(td < minimum * (1.0 - DURATION_SLACK))
        if short.size:
            k = int(short[0])
            raise InvalidInput(
                f"durations: segment {k + 1} (waypoints {k + 1} to {k + 2}) lasts {td[k]:.6g} s, "
                f"too short for vmax/amax: the minimum is {minimum[k]:.6g} s"
            )
        parts = [
            lspb(theta[k], theta[k + 1], amax=amax_, vmax=vmax_, duration=td[k])
            for k in range(n - 1)
        ]
        traj = parts[0]
        for part in parts[1:]:
            traj = traj.then(part, tol=1e-9 * _scale(theta))
        return traj
    if exact == "pseudo":
        return _pseudo(theta, vmax_, amax_, durations, duration)
    if durations is None:
        minimum = _allocate(theta, vmax_, amax_)
    else:
        minimum = np.zeros(n - 1)
    td, given = _segment_durations(theta, vmax_, amax_, durations, duration, minimum)
    plan = _ViaPlan(theta, td, amax_)
    if given:
        _raise_if_infeasible(plan, vmax_, None, "durations")
    return plan.trajectory()


def _scale(theta: FloatArray) -> float:
    return max(1.0, float(np.max(np.abs(theta))))


def _segment_label(seg: int, pseudo: NDArray[np.bool_] | None) -> str:
    if pseudo is None:
        return f"segment {seg + 1} (waypoints {seg + 1} to {seg + 2})"
    if seg % 2:
        return f"the pass through waypoint {(seg + 1) // 2 + 1} between its pseudo via points"
    k = seg // 2
    return f"segment {k + 1} (waypoints {k + 1} to {k + 2}) between the pseudo via points"


def _raise_if_infeasible(
    plan: _ViaPlan, vmax: FloatArray, pseudo: NDArray[np.bool_] | None, what: str
) -> None:
    """One clear line about the first segment whose blends or speeds do not fit."""
    td = plan.td
    need = 0.5 * plan.blend[:-1] + 0.5 * plan.blend[1:]
    need[0] += 0.5 * plan.blend[0]
    need[-1] += 0.5 * plan.blend[-1]
    tol = 1e-12
    for seg in range(td.size):
        label = _segment_label(seg, pseudo)
        for end, at in ((0, 0), (1, td.size - 1)):
            if seg == at and np.any(plan.disc[end] < -tol * td[seg] ** 2):
                j = int(np.argmin(plan.disc[end]))
                raise InvalidInput(
                    f"{what}: {label} lasts {td[seg]:.6g} s, too short for joint {j + 1} to "
                    f"blend {'from' if end == 0 else 'to'} rest at amax; it needs at least "
                    f"{math.sqrt(td[seg] ** 2 - plan.disc[end, j]):.6g} s"
                )
        if np.any(need[seg] > td[seg] * (1.0 + tol)):
            j = int(np.argmax(need[seg] - td[seg]))
            raise InvalidInput(
                f"{what}: {label} lasts {td[seg]:.6g} s, too short for the blends of joint "
                f"{j + 1} ({need[seg, j]:.6g} s); lengthen it or raise amax"
            )
        if pseudo is not None and pseudo[seg]:
            half = np.maximum(plan.blend[seg], plan.blend[seg + 1])
            if np.any(half > td[seg] * (1.0 + tol)):
                j = int(np.argmax(half))
                raise InvalidInput(
                    f"{what}: in {label} the blends of joint {j + 1} reach past the via point; "
                    f"lengthen the adjacent segments or raise amax"
                )
        fast = np.abs(plan.vel[seg]) > vmax * (1.0 + DURATION_SLACK)
        if np.any(fast):
            j = int(np.argmax(np.abs(plan.vel[seg]) / vmax))
            raise InvalidInput(
                f"{what}: in {label} joint {j + 1} moves at {abs(plan.vel[seg, j]):.6g}, "
                f"above its vmax {vmax[j]:.6g}; lengthen the segment"
            )


def _pseudo_points(
    theta: FloatArray, td: FloatArray
) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
    """Waypoints, durations and the pseudo-segment mask with pseudo vias around each via."""
    n = theta.shape[0]
    tau = np.concatenate([[0.0], np.cumsum(td)])
    slopes = np.diff(theta, axis=0) / td[:, None]
    same = np.sign(slopes[:-1]) * np.sign(slopes[1:]) > 0
    v = np.where(same, 0.5 * (slopes[:-1] + slopes[1:]), 0.0)  # (n − 2, dof)
    delta = PSEUDO_FRACTION * np.minimum(td[:-1], td[1:])  # (n − 2,)
    points = [theta[0]]
    times = [0.0]
    for k in range(1, n - 1):
        d = delta[k - 1]
        points += [theta[k] - v[k - 1] * d, theta[k] + v[k - 1] * d]
        times += [tau[k] - d, tau[k] + d]
    points.append(theta[-1])
    times.append(float(tau[-1]))
    new_td = np.diff(np.array(times))
    mask = np.zeros(new_td.size, dtype=bool)
    mask[1:-1:2] = True  # segments 1, 3, …: between the two pseudo points of a via
    return np.array(points), new_td, mask


def _pseudo(
    theta: FloatArray,
    vmax: FloatArray,
    amax: FloatArray,
    durations: ArrayLike | None,
    duration: float | None,
) -> PiecewisePolynomial:
    if durations is not None:
        base = np.zeros(theta.shape[0] - 1)
        td, check = _segment_durations(theta, vmax, amax, durations, duration, base)
    else:
        auto = _allocate_pseudo(theta, vmax, amax)
        td, check = _segment_durations(theta, vmax, amax, None, duration, auto)
    points, new_td, mask = _pseudo_points(theta, td)
    plan = _ViaPlan(points, new_td, amax)
    if check:
        _raise_if_infeasible(plan, vmax, mask, "durations")
    return plan.trajectory()


def _pseudo_owners(n: int) -> list[list[int]]:
    """For each segment of the pseudo-via plan, the original segments whose durations set it."""
    owners: list[list[int]] = []
    for seg in range(2 * n - 3):
        owners.append([seg // 2] if seg % 2 == 0 else [(seg - 1) // 2, (seg + 1) // 2])
    return owners


def _allocate_pseudo(theta: FloatArray, vmax: FloatArray, amax: FloatArray) -> FloatArray:
    """Craig's allocation for the original vias, stretched until the pseudo-via plan fits."""
    td = _allocate(theta, vmax, amax)
    owners = _pseudo_owners(theta.shape[0])
    for _ in range(_MAX_ITERATIONS):
        points, new_td, mask = _pseudo_points(theta, td)
        worst = _ViaPlan(points, new_td, amax).problems(vmax, mask)
        if np.all(worst <= 1.0 + 1e-12):
            return td
        grow = np.ones(td.size)
        for seg in np.flatnonzero(worst > 1.0 + 1e-12):
            factor = 1.0 + min(0.25, 0.5 * (float(worst[seg]) - 1.0)) + 1e-4
            for k in owners[seg]:
                grow[k] = max(grow[k], factor)
        td = td * grow
    raise InvalidInput("could not fit the pseudo via points: give durations")  # pragma: no cover
