"""The one trajectory type: joint values as a function of time, sampled at any times.

A :class:`Trajectory` maps time ``t ∈ [0, duration]`` [s] to joint values ``q(t)`` (one value per
degree of freedom, [rad] or [m]; :meth:`manip.model.robot.Robot.q_from_joint_values` turns them
into a Pinocchio configuration) and their derivatives: velocity ``q̇``, acceleration ``q̈`` and jerk
``q⃛``. Every joint starts at ``t = 0`` and ends at ``t = duration`` (synchronised). Outside
``[0, duration]`` the arm holds: ``q`` stays at its end value and the derivatives are zero.

Implementations:

* :class:`PiecewisePolynomial`: a polynomial per segment and joint (``scipy.interpolate.PPoly``
  layout), the form of every generator in :mod:`manip.trajectory` (cubics, quintics, blends,
  splines). Time-scaling and concatenation stay exact and stay piecewise polynomial.
* :class:`TimeParameterized`: a geometric path ``q(s)`` (itself a trajectory in its own
  parameter ``s``) and a timing law ``s(t)``, as a time-optimal parameterisation produces; the
  chain rule gives ``q̇ = q' ṡ``, ``q̈ = q'' ṡ² + q' s̈`` and ``q⃛ = q''' ṡ³ + 3 q'' ṡ s̈ + q' s⃛``.
* ``time_scaled`` and ``then`` of any other trajectory return small exact wrappers.

:meth:`Trajectory.check_limits` samples densely (plus the segment boundaries) and compares with
:class:`~manip.trajectory.limits.Limits` (position, velocity, acceleration, jerk and, through
:mod:`manip.dynamics`, effort): the limits and the comparison are :mod:`manip.trajectory.limits`.
Hermite segments come from :mod:`manip.trajectory.hermite`.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, overload

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import PPoly

from manip.errors import InvalidInput
from manip.safety import quote, require_count, require_memory
from manip.safety.budget import format_count
from manip.spatial import FloatArray
from manip.trajectory.arguments import as_times, finite_count, positive, positive_duration
from manip.trajectory.hermite import cubic_hermite, quintic_hermite
from manip.trajectory.limits import LimitCheck, Limits
from manip.validate import fits, integer, real_array

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = [
    "DERIVATIVES",
    "Trajectory",
    "TrajectorySample",
    "PiecewisePolynomial",
    "TimeParameterized",
    "Limits",
    "LimitCheck",
    "as_times",
]

#: Names of the quantities a trajectory gives, by derivative order.
DERIVATIVES = ("q", "qd", "qdd", "jerk")

#: Samples of :meth:`Trajectory.times` when neither ``dt`` nor ``n`` is given.
DEFAULT_TIMES = 201


@dataclass(frozen=True)
class TrajectorySample:
    """A trajectory sampled at times ``t``.

    Attributes:
        t: Times, shape (N,) [s].
        q: Joint values, shape (N, dof) [rad] / [m].
        qd: Joint velocities, shape (N, dof) [rad/s] / [m/s].
        qdd: Joint accelerations, shape (N, dof) [rad/s²] / [m/s²].
        jerk: Joint jerks, shape (N, dof) [rad/s³] / [m/s³].
    """

    t: FloatArray
    q: FloatArray
    qd: FloatArray
    qdd: FloatArray
    jerk: FloatArray

    def __len__(self) -> int:
        return int(self.t.size)

    def to_dict(self) -> dict[str, list]:
        """Plain lists, ready for JSON."""
        return {name: getattr(self, name).tolist() for name in ("t", *DERIVATIVES)}


class Trajectory(ABC):
    """Joint values ``q(t)`` for ``t ∈ [0, duration]``, every joint synchronised.

    Subclasses implement :meth:`_evaluate` on times inside ``[0, duration]``; the base class
    validates input, holds the end values outside the interval and offers sampling,
    time-scaling, concatenation and limit checks.

    Attributes:
        method: How the trajectory was made (``"cubic"``, ``"quintic"``, ``"lspb"``, …).
    """

    method: str = "trajectory"

    # ------------------------------------------------------------------ to implement
    @property
    @abstractmethod
    def duration(self) -> float:
        """Duration [s]."""

    @property
    @abstractmethod
    def dof(self) -> int:
        """Number of joints."""

    @abstractmethod
    def _evaluate(self, t: FloatArray, order: int) -> FloatArray:
        """Derivative ``order`` (0–3) at times inside ``[0, duration]``, shape (N, dof)."""

    def breakpoints(self) -> FloatArray:
        """Times where the trajectory's pieces meet (including 0 and the duration) [s]."""
        return np.array([0.0, self.duration])

    # ------------------------------------------------------------------ evaluation
    def evaluate(self, t: ArrayLike, order: int = 0) -> FloatArray:
        """Derivative ``order`` of the joint values at times ``t``.

        Args:
            t: Time or times [s]; outside ``[0, duration]`` the arm holds still.
            order: 0 position, 1 velocity, 2 acceleration, 3 jerk.

        Returns:
            Shape (N, dof) (N = 1 for a scalar t).
        """
        if isinstance(order, bool) or order not in (0, 1, 2, 3):
            raise InvalidInput(f"derivative order must be 0, 1, 2 or 3, got {quote(order)}")
        t = as_times(t)
        nbytes = 8.0 * t.size * self.dof * (1 + self.temporaries)
        if not fits(nbytes=nbytes):
            require_memory(nbytes, f"a trajectory evaluated at {t.size:,} times")
        inside = np.clip(t, 0.0, self.duration)
        out = np.asarray(self._evaluate(inside, order), dtype=float).reshape(t.size, self.dof)
        if order > 0:
            outside = (t < 0.0) | (t > self.duration)
            if np.any(outside):
                out = out.copy()
                out[outside] = 0.0
        return out

    def position(self, t: ArrayLike) -> FloatArray:
        """Joint values at times ``t``, shape (N, dof) [rad] / [m]."""
        return self.evaluate(t, 0)

    def velocity(self, t: ArrayLike) -> FloatArray:
        """Joint velocities at times ``t``, shape (N, dof) [rad/s] / [m/s]."""
        return self.evaluate(t, 1)

    def acceleration(self, t: ArrayLike) -> FloatArray:
        """Joint accelerations at times ``t``, shape (N, dof) [rad/s²] / [m/s²]."""
        return self.evaluate(t, 2)

    def jerk(self, t: ArrayLike) -> FloatArray:
        """Joint jerks at times ``t``, shape (N, dof) [rad/s³] / [m/s³]."""
        return self.evaluate(t, 3)

    def __call__(self, t: ArrayLike) -> FloatArray:
        return self.position(t)

    def times(self, dt: float | None = None, *, n: int | None = None) -> FloatArray:
        """Evenly spaced times from 0 to the duration, both included [s].

        Args:
            dt: Largest spacing [s] (the spacing is shrunk so that the end is a sample).
            n: Number of samples instead (≥ 2). Default: 201 samples.

        Raises:
            InvalidInput: a bad ``dt`` or ``n``, or both.
            ResourceLimitExceeded: more samples than the sample limit (their 8 bytes each over
                the memory limit).
        """
        count = self.sample_count(dt, n=n)
        self.check_sampling(count, 8.0 * count)
        return np.linspace(0.0, self.duration, int(count))

    def sample_count(self, dt: float | None = None, *, n: int | None = None) -> int:
        """How many times :meth:`times` gives for ``dt`` or ``n`` (nothing is allocated).

        Raises:
            InvalidInput: a bad ``dt`` or ``n``, or both.
        """
        if dt is not None and n is not None:
            raise InvalidInput("give dt or n, not both")
        if dt is not None:
            try:
                dt = positive(dt, "dt")
            except InvalidInput:
                raise InvalidInput(
                    f"dt must be a positive number of seconds, got {quote(dt)}"
                ) from None
            return max(2, math.ceil(finite_count(self.duration / dt) - 1e-9) + 1)
        if n is None:
            return DEFAULT_TIMES
        try:
            return integer(n, "n", minimum=2)
        except InvalidInput:
            raise InvalidInput(f"n must be an integer ≥ 2, got {quote(n)}") from None

    def sample_bytes(self, n: float) -> float:
        """Bytes :meth:`sample` takes at ``n`` times: the times and ≈ 5 more arrays of one value
        per time (clipped times, masks, a timing law's s, ṡ, s̈), q, q̇, q̈ and jerk, and the
        evaluation's temporaries (:attr:`temporaries` per joint; measured at 6 joints: 210
        bytes per sample for a piecewise polynomial, 480 for a time-parameterised path)."""
        return 8.0 * float(n) * (6 + (4 + self.temporaries) * self.dof)

    @property
    def temporaries(self) -> int:
        """Arrays of ``(N, dof)`` an evaluation makes besides its result."""
        return 1

    def check_sampling(self, count: float, nbytes: float) -> None:
        """Refuse sampling at ``count`` times over the sample limit, or ``nbytes`` (what the
        caller will allocate for them) over the memory limit.

        Raises:
            ResourceLimitExceeded: over a limit (the message names the duration and the
                count).
        """
        if fits(count, nbytes):
            return
        require_count(count, f"trajectory samples for a {self.duration:.4g} s trajectory")
        require_memory(
            nbytes, f"a {self.duration:.4g} s trajectory sampled at {format_count(count)} times"
        )

    def sample(
        self, t: ArrayLike | None = None, *, dt: float | None = None, n: int | None = None
    ) -> TrajectorySample:
        """Positions, velocities, accelerations and jerks at times ``t``.

        Args:
            t: Times [s]; default :meth:`times` with ``dt`` or ``n``.
            dt: Spacing of the default times [s].
            n: Number of default times.

        Raises:
            InvalidInput: bad times, ``dt`` or ``n``.
            ResourceLimitExceeded: more samples than the sample limit, or their arrays
                (:meth:`sample_bytes`) over the memory limit; checked before any is made.
        """
        count = self.sample_count(dt, n=n) if t is None else np.size(t)
        self.check_sampling(count, self.sample_bytes(count))
        t = self.times(dt, n=n) if t is None else as_times(t)
        q, qd, qdd, jerk = (self.evaluate(t, k) for k in range(4))
        return TrajectorySample(t=t, q=q, qd=qd, qdd=qdd, jerk=jerk)

    @property
    def start(self) -> FloatArray:
        """Joint values at t = 0."""
        return self.position(0.0)[0]

    @property
    def end(self) -> FloatArray:
        """Joint values at the end."""
        return self.position(self.duration)[0]

    # ------------------------------------------------------------------ transformations
    def time_scaled(self, factor: float) -> Trajectory:
        """The same path ``factor`` times slower: ``q_new(t) = q(t / factor)``.

        Velocities scale by ``1/factor``, accelerations by ``1/factor²``, jerks by
        ``1/factor³`` (Craig's time scaling: a trajectory too fast for the limits is slowed
        down by the worst ratio, ``√`` of it for accelerations).
        """
        factor = positive(factor, "time-scale factor")
        return _TimeScaled(self, factor)

    def with_duration(self, duration: float) -> Trajectory:
        """The same path, time-scaled to last ``duration`` [s]."""
        duration = positive_duration(duration)
        return self.time_scaled(duration / self.duration)

    def then(self, other: Trajectory, *, tol: float = 1e-9) -> Trajectory:
        """This trajectory followed by ``other`` (which must start where this one ends).

        Raises:
            InvalidInput: different joint counts, or ``other`` starts more than ``tol`` away.
        """
        _check_joins([self, other], tol)
        return _Concatenated([self, other])

    # ------------------------------------------------------------------ limits
    def check_limits(
        self,
        limits: Limits,
        *,
        robot: Robot | None = None,
        payload: Any = None,
        samples: int = 2001,
    ) -> LimitCheck:
        """Compare the trajectory with joint limits at dense samples and at the breakpoints.

        Args:
            limits: The limits (:meth:`Limits.from_robot` builds them from a robot).
            robot: Needed for the effort check (inverse dynamics through :mod:`manip.dynamics`).
            payload: Payload at the tool for the effort check (:class:`manip.dynamics.Payload`).
            samples: Evenly spaced samples (the breakpoints are always added).

        Returns:
            The :class:`LimitCheck`, with the worst ratio per quantity and joint.

        Raises:
            InvalidInput: ``limits`` for another joint count, bad ``samples``.
            ResourceLimitExceeded: the samples (their arrays ≈ 8 (4 + 11 dof) bytes each) over
                the limits in force.
        """
        if not isinstance(limits, Limits):
            raise InvalidInput(f"limits must be a Limits, got {type(limits).__name__}")
        if limits.dof != self.dof:
            raise InvalidInput(f"limits are for {limits.dof} joints, trajectory has {self.dof}")
        samples = integer(samples, "samples", minimum=2)
        count = samples + self.breakpoints().size
        self.check_sampling(count, max(self.sample_bytes(count), 8.0 * count * (4 + 11 * self.dof)))
        t = np.union1d(self.times(n=samples), self.breakpoints())
        s = self.sample(t)
        return limits.check_samples(t, s.q, s.qd, s.qdd, s.jerk, robot=robot, payload=payload)


def _check_joins(parts: Sequence[Trajectory], tol: float) -> None:
    for a, b in zip(parts[:-1], parts[1:]):
        if a.dof != b.dof:
            raise InvalidInput(f"cannot join a {a.dof}-joint trajectory to a {b.dof}-joint one")
        gap = float(np.max(np.abs(a.end - b.start)))
        if gap > tol:
            raise InvalidInput(
                f"trajectories do not meet: the next one starts {gap:.3g} from where the "
                f"previous one ends (tolerance {tol:g})"
            )


# ---------------------------------------------------------------------- implementations
class PiecewisePolynomial(Trajectory):
    """A polynomial per segment and joint: ``scipy.interpolate.PPoly`` with vector values.

    Segment ``i`` covers ``[x[i], x[i+1]]``; in it joint ``j`` is
    ``Σ_m c[m, i, j] (t − x[i])^(k−1−m)`` (highest power first, PPoly's layout).

    Args:
        breakpoints: Segment boundaries, increasing, starting at 0 [s]; shape (m + 1,).
        coefficients: Shape (k, m, dof).
        method: Name of the generator.
    """

    def __init__(self, breakpoints: ArrayLike, coefficients: ArrayLike, method: str = "") -> None:
        x = real_array(breakpoints, "breakpoints", finite=False).reshape(-1)
        c = real_array(coefficients, "coefficients", finite=False)
        if c.ndim == 2:
            c = c[:, :, None]
        if c.ndim != 3 or x.size != c.shape[1] + 1 or c.shape[1] < 1:
            raise InvalidInput(
                f"coefficients of shape (k, m, dof) need m + 1 breakpoints; got {c.shape} "
                f"and {x.size} breakpoints"
            )
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(c))):
            raise InvalidInput("breakpoints and coefficients must be finite")
        if abs(x[0]) > 0 or np.any(np.diff(x) <= 0):
            raise InvalidInput("breakpoints must start at 0 and increase strictly")
        self._ppoly = PPoly(c, x, extrapolate=True)
        self._derivatives = [self._ppoly]
        for _ in range(3):
            previous = self._derivatives[-1]
            if previous.c.shape[0] > 1:
                self._derivatives.append(previous.derivative())
            else:  # a constant: its derivative is a zero constant
                self._derivatives.append(PPoly(np.zeros_like(previous.c), x))
        if method:
            self.method = method

    @classmethod
    def from_ppoly(cls, ppoly: PPoly, method: str = "") -> PiecewisePolynomial:
        """Wrap a scipy ``PPoly`` whose values are joint vectors (``c`` of shape (k, m, dof))."""
        return cls(ppoly.x - ppoly.x[0], ppoly.c, method)

    @classmethod
    def from_hermite(
        cls,
        t: ArrayLike,
        q: ArrayLike,
        qd: ArrayLike,
        qdd: ArrayLike | None = None,
        method: str = "hermite",
    ) -> PiecewisePolynomial:
        """Cubic (positions, velocities) or quintic (and accelerations) Hermite interpolation.

        Args:
            t: Knot times, increasing, starting at 0 [s]; shape (N,).
            q: Joint values at the knots, shape (N, dof).
            qd: Velocities at the knots, shape (N, dof).
            qdd: Accelerations at the knots (quintic segments), or None (cubic).
            method: Name of the generator.
        """
        t = as_times(t)
        q = np.atleast_2d(real_array(q, "q"))
        qd = np.atleast_2d(real_array(qd, "qd"))
        if q.shape[0] != t.size or qd.shape != q.shape:
            raise InvalidInput(
                f"need one row of q and qd per knot: {t.size} knots, q {q.shape}, qd {qd.shape}"
            )
        if t.size < 2:
            raise InvalidInput("Hermite interpolation needs at least two knots")
        h = np.diff(t)[:, None]
        q0, q1, v0, v1 = q[:-1], q[1:], qd[:-1], qd[1:]
        if qdd is None:
            c = cubic_hermite(h, q0, q1, v0, v1)
        else:
            qdd = np.atleast_2d(real_array(qdd, "qdd"))
            if qdd.shape != q.shape:
                raise InvalidInput(f"qdd has shape {qdd.shape}, expected {q.shape}")
            c = quintic_hermite(h, q0, q1, v0, v1, qdd[:-1], qdd[1:])
        return cls(t - t[0], c, method)

    @property
    def ppoly(self) -> PPoly:
        """The underlying scipy ``PPoly`` (values: joint vectors)."""
        return self._ppoly

    @property
    def coefficients(self) -> FloatArray:
        """Coefficients, shape (k, m, dof), highest power first."""
        return self._ppoly.c

    @property
    def degree(self) -> int:
        """Polynomial degree of the segments."""
        return int(self._ppoly.c.shape[0] - 1)

    @property
    def duration(self) -> float:
        return float(self._ppoly.x[-1])

    @property
    def dof(self) -> int:
        return int(self._ppoly.c.shape[2])

    def breakpoints(self) -> FloatArray:
        return self._ppoly.x.copy()

    def _evaluate(self, t: FloatArray, order: int) -> FloatArray:
        return self._derivatives[order](t)

    def time_scaled(self, factor: float) -> PiecewisePolynomial:
        factor = positive(factor, "time-scale factor")
        c = self._ppoly.c
        k = c.shape[0]
        powers = np.arange(k - 1, -1, -1, dtype=float)
        scaled = c / factor ** powers[:, None, None]
        return PiecewisePolynomial(self._ppoly.x * factor, scaled, self.method)

    @overload
    def then(self, other: PiecewisePolynomial, *, tol: float = 1e-9) -> PiecewisePolynomial: ...
    @overload
    def then(self, other: Trajectory, *, tol: float = 1e-9) -> Trajectory: ...
    def then(self, other: Trajectory, *, tol: float = 1e-9) -> Trajectory:
        if not isinstance(other, PiecewisePolynomial):
            return super().then(other, tol=tol)
        _check_joins([self, other], tol)
        k = max(self._ppoly.c.shape[0], other._ppoly.c.shape[0])

        def padded(c: FloatArray) -> FloatArray:
            return np.concatenate([np.zeros((k - c.shape[0], *c.shape[1:])), c])

        c = np.concatenate([padded(self._ppoly.c), padded(other._ppoly.c)], axis=1)
        x = np.concatenate([self._ppoly.x, other._ppoly.x[1:] + self.duration])
        method = self.method if self.method == other.method else f"{self.method}+{other.method}"
        return PiecewisePolynomial(x, c, method)


class TimeParameterized(Trajectory):
    """A geometric path ``q(s)`` followed with a timing law ``s(t)``.

    Args:
        path: The path, as a trajectory in its own parameter ``s`` (its "duration" is the
            parameter's end value ``s_end``).
        timing: ``s(t)`` as a one-joint trajectory from ``s(0) = 0`` to ``s(T) = s_end``
            (non-decreasing).
        method: Name of the generator.
    """

    def __init__(self, path: Trajectory, timing: Trajectory, method: str = "") -> None:
        if timing.dof != 1:
            raise InvalidInput(f"the timing law s(t) must be scalar, got {timing.dof} values")
        s_end = float(timing.end[0])
        if abs(float(timing.start[0])) > 1e-9 or abs(s_end - path.duration) > 1e-6 * max(
            1.0, path.duration
        ):
            raise InvalidInput(
                f"the timing law must run s from 0 to {path.duration:g}, "
                f"got {float(timing.start[0]):g} to {s_end:g}"
            )
        self.path = path
        self.timing = timing
        if method:
            self.method = method

    @property
    def duration(self) -> float:
        return self.timing.duration

    @property
    def dof(self) -> int:
        return self.path.dof

    def breakpoints(self) -> FloatArray:
        return self.timing.breakpoints()

    @property
    def temporaries(self) -> int:
        return 6  # the path's derivatives at s(t) and the chain rule's products

    def _evaluate(self, t: FloatArray, order: int) -> FloatArray:
        s = np.clip(self.timing.evaluate(t, 0)[:, 0], 0.0, self.path.duration)
        if order == 0:
            return self.path.evaluate(s, 0)
        sd = self.timing.evaluate(t, 1)
        q1 = self.path.evaluate(s, 1)
        if order == 1:
            return q1 * sd
        sdd = self.timing.evaluate(t, 2)
        q2 = self.path.evaluate(s, 2)
        if order == 2:
            return q2 * sd**2 + q1 * sdd
        sddd = self.timing.evaluate(t, 3)
        q3 = self.path.evaluate(s, 3)
        return q3 * sd**3 + 3.0 * q2 * sd * sdd + q1 * sddd


class _TimeScaled(Trajectory):
    def __init__(self, inner: Trajectory, factor: float) -> None:
        self.inner = inner
        self.factor = factor
        self.method = inner.method

    @property
    def duration(self) -> float:
        return self.inner.duration * self.factor

    @property
    def dof(self) -> int:
        return self.inner.dof

    def breakpoints(self) -> FloatArray:
        return self.inner.breakpoints() * self.factor

    @property
    def temporaries(self) -> int:
        return self.inner.temporaries + 1

    def _evaluate(self, t: FloatArray, order: int) -> FloatArray:
        return self.inner.evaluate(t / self.factor, order) / self.factor**order


class _Concatenated(Trajectory):
    def __init__(self, parts: Sequence[Trajectory]) -> None:
        flat: list[Trajectory] = []
        for part in parts:
            flat.extend(part.parts if isinstance(part, _Concatenated) else [part])
        self.parts: list[Trajectory] = flat
        self._starts = np.concatenate([[0.0], np.cumsum([p.duration for p in flat])])
        methods = dict.fromkeys(p.method for p in flat)
        self.method = "+".join(methods)

    @property
    def duration(self) -> float:
        return float(self._starts[-1])

    @property
    def dof(self) -> int:
        return self.parts[0].dof

    def breakpoints(self) -> FloatArray:
        return np.unique(
            np.concatenate([p.breakpoints() + s for p, s in zip(self.parts, self._starts)])
        )

    @property
    def temporaries(self) -> int:
        return max(p.temporaries for p in self.parts) + 1

    def _evaluate(self, t: FloatArray, order: int) -> FloatArray:
        index = np.clip(np.searchsorted(self._starts, t, side="right") - 1, 0, len(self.parts) - 1)
        out = np.empty((t.size, self.dof))
        for k in np.unique(index):
            mask = index == k
            local = np.clip(t[mask] - self._starts[k], 0.0, self.parts[k].duration)
            out[mask] = self.parts[k].evaluate(local, order)
        return out
