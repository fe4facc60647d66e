"""The configuration space of a model: bounds, sampling, distance, interpolation, wrapping.

A configuration ``q`` (length ``nq``) is what Pinocchio's algorithms take; *joint values*
(length ``nv``) are what people give: one number per degree of freedom, [rad] or [m]. The two
are the same for arms of revolute and prismatic joints; a continuous joint's angle θ is the
pair ``(cos θ, sin θ)`` in ``q``; a planar base's values are ``(x, y, θ)`` and its ``q``
``(x, y, cos θ, sin θ)``; a free-flyer's values are a position and a rotation vector, its ``q``
the position and the unit quaternion (x, y, z, w). Batches convert without a Python loop.
Displacements (:meth:`ConfigurationSpace.integrate`, :meth:`~ConfigurationSpace.difference`,
:meth:`~ConfigurationSpace.interpolate`) are Pinocchio's own Lie-group operations.

Everything that samples, measures or moves through a robot's joints (workspace sampling, IK
restarts, planners, trajectories, the mobile base) uses a :class:`ConfigurationSpace`.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.model.joints import JointKind, joint_kinds
from manip.safety import quote
from manip.validate import real_array

#: Position limits beyond this count as none (a URDF without limits, a hand-built model).
UNBOUNDED = 1e6
#: Half-width [m] of the box sampled for an unbounded translation (planar or free-flyer base).
DEFAULT_TRANSLATION_RANGE = 1.0


@dataclass(frozen=True)
class JointSlot:
    """Where one joint's coordinates sit in ``q`` and in a velocity / joint-value vector."""

    name: str
    kind: JointKind
    idx_q: int
    idx_v: int


class ConfigurationSpace:
    """The configuration space of a Pinocchio model (built once per model; immutable).

    Args:
        model: The kinematic model.
        translation_range: Half-width [m] of the box that :meth:`sample` draws unbounded
            translations from (a mobile base's x, y).
    """

    def __init__(
        self, model: pin.Model, *, translation_range: float = DEFAULT_TRANSLATION_RANGE
    ) -> None:
        self.model = model
        self.slots: tuple[JointSlot, ...] = tuple(
            JointSlot(str(name), kind, int(joint.idx_q), int(joint.idx_v))
            for name, kind, joint in zip(
                list(model.names)[1:], joint_kinds(model), list(model.joints)[1:]
            )
        )
        self.nq = int(model.nq)
        self.nv = int(model.nv)
        self.translation_range = float(translation_range)
        self._simple = all(s.kind.nq == s.kind.nv for s in self.slots)

    # ------------------------------------------------------------------ description
    @property
    def families(self) -> list[str]:
        """Each joint's family (``revolute``, ``continuous``, ``prismatic``, …)."""
        return [s.kind.family for s in self.slots]

    @cached_property
    def angular(self) -> np.ndarray:
        """Per degree of freedom, whether its joint value is an angle (shape ``(nv,)``)."""
        flags = np.zeros(self.nv, dtype=bool)
        for s in self.slots:
            flags[s.idx_v : s.idx_v + s.kind.nv] = s.kind.angular
        return flags

    @cached_property
    def lower(self) -> np.ndarray:
        """Lower position limits of ``q`` (``-inf`` where a coordinate has none)."""
        return self._limits(np.asarray(self.model.lowerPositionLimit, dtype=float), -np.inf)

    @cached_property
    def upper(self) -> np.ndarray:
        """Upper position limits of ``q`` (``+inf`` where a coordinate has none)."""
        return self._limits(np.asarray(self.model.upperPositionLimit, dtype=float), np.inf)

    def _limits(self, raw: np.ndarray, none: float) -> np.ndarray:
        out = np.full(self.nq, none)
        for s in self.slots:
            if s.kind.bounded:
                part = raw[s.idx_q : s.idx_q + s.kind.nq]
                out[s.idx_q : s.idx_q + s.kind.nq] = np.where(np.abs(part) < UNBOUNDED, part, none)
        return out

    @cached_property
    def _revolute_columns(self) -> tuple[np.ndarray, np.ndarray]:
        """Columns of q of revolute joints with limits, and of those without."""
        cols = np.array([s.idx_q for s in self.slots if s.kind.family == "revolute"], dtype=int)
        if cols.size == 0:
            return cols, cols
        limited = np.isfinite(self.lower[cols]) & np.isfinite(self.upper[cols])
        return cols[limited], cols[~limited]

    @cached_property
    def value_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Bounds of the joint values that :meth:`sample` draws from (shape ``(nv,)`` each).

        A limited coordinate's limits; an unbounded angle ``[−π, π)``; an unbounded
        translation ``±translation_range``.
        """
        lo = np.empty(self.nv)
        hi = np.empty(self.nv)
        for s in self.slots:
            k, iv = s.kind, s.idx_v
            for j, angular in enumerate(k.angular):
                if angular:
                    lo_j, hi_j = -np.pi, np.pi
                else:
                    lo_j, hi_j = -self.translation_range, self.translation_range
                if k.bounded:  # one coordinate per value: q index idx_q + j
                    low, high = self.lower[s.idx_q + j], self.upper[s.idx_q + j]
                    lo_j = low if np.isfinite(low) else lo_j
                    hi_j = high if np.isfinite(high) else hi_j
                lo[iv + j], hi[iv + j] = lo_j, hi_j
        return lo, hi

    # ------------------------------------------------------------------ q <-> joint values
    def neutral(self) -> np.ndarray:
        """Pinocchio's neutral configuration."""
        return np.asarray(pin.neutral(self.model), dtype=float)

    def to_q(self, values: ArrayLike) -> np.ndarray:
        """Configurations from joint values: ``(nv,)`` → ``(nq,)``, ``(N, nv)`` → ``(N, nq)``.

        Raises:
            InvalidInput: wrong shape, complex or non-finite values.
        """
        V = _real_array(values, "joint values")
        if V.shape[-1] != self.nv:
            raise InvalidInput(
                f"joint values: expected {self.nv} per configuration, got {V.shape[-1]}"
            )
        if self._simple:
            return V.copy()
        batch = V.reshape(-1, self.nv)
        Q = np.empty((batch.shape[0], self.nq))
        for s in self.slots:
            k, iq, iv = s.kind, s.idx_q, s.idx_v
            if k.nq == k.nv:
                Q[:, iq : iq + k.nq] = batch[:, iv : iv + k.nv]
            elif k.family == "continuous":
                Q[:, iq], Q[:, iq + 1] = np.cos(batch[:, iv]), np.sin(batch[:, iv])
            elif k.family == "planar":  # (x, y, θ) → (x, y, cos θ, sin θ)
                Q[:, iq : iq + 2] = batch[:, iv : iv + 2]
                Q[:, iq + 2], Q[:, iq + 3] = np.cos(batch[:, iv + 2]), np.sin(batch[:, iv + 2])
            else:  # free-flyer (x, y, z, rotation vector), spherical (rotation vector)
                at_q, at_v = (iq + 3, iv + 3) if k.family == "free_flyer" else (iq, iv)
                Q[:, iq:at_q] = batch[:, iv:at_v]
                Q[:, at_q : at_q + 4] = _rotation().from_rotvec(batch[:, at_v : at_v + 3]).as_quat()
        return Q.reshape(*V.shape[:-1], self.nq)

    def to_values(self, q: ArrayLike) -> np.ndarray:
        """Joint values from configurations (the inverse of :meth:`to_q`).

        Raises:
            InvalidInput: wrong shape, complex or non-finite values.
        """
        Q = _real_array(q, "q")
        if Q.shape[-1] != self.nq:
            raise InvalidInput(
                f"q: expected {self.nq} coordinates per configuration, got {Q.shape[-1]}"
            )
        if self._simple:
            return Q.copy()
        batch = Q.reshape(-1, self.nq)
        V = np.empty((batch.shape[0], self.nv))
        for s in self.slots:
            k, iq, iv = s.kind, s.idx_q, s.idx_v
            if k.nq == k.nv:
                V[:, iv : iv + k.nv] = batch[:, iq : iq + k.nq]
            elif k.family == "continuous":
                V[:, iv] = np.arctan2(batch[:, iq + 1], batch[:, iq])
            elif k.family == "planar":
                V[:, iv : iv + 2] = batch[:, iq : iq + 2]
                V[:, iv + 2] = np.arctan2(batch[:, iq + 3], batch[:, iq + 2])
            else:
                at_q, at_v = (iq + 3, iv + 3) if k.family == "free_flyer" else (iq, iv)
                V[:, iv:at_v] = batch[:, iq:at_q]
                V[:, at_v : at_v + 3] = _rotation().from_quat(batch[:, at_q : at_q + 4]).as_rotvec()
        return V.reshape(*Q.shape[:-1], self.nv)

    # ------------------------------------------------------------------ sampling
    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``n`` configurations drawn uniformly in the joint values' bounds (shape ``(n, nq)``).

        Uniform in each joint value (limits, ``[−π, π)`` for an unbounded angle); a
        free-flyer's or spherical joint's orientation uniform on SO(3).
        """
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 0:
            raise InvalidInput(f"n: expected a whole number ≥ 0, got {quote(n)}")
        lo, hi = self.value_bounds
        V = rng.uniform(lo, hi, size=(int(n), self.nv))
        Q = self.to_q(V)
        for s in self.slots:
            if s.kind.family in ("free_flyer", "spherical"):
                at = s.idx_q + (3 if s.kind.family == "free_flyer" else 0)
                quat = rng.normal(size=(int(n), 4))
                Q[:, at : at + 4] = quat / np.linalg.norm(quat, axis=1, keepdims=True)
        return Q

    # ------------------------------------------------------------------ Lie-group operations
    def integrate(self, q: ArrayLike, v: ArrayLike) -> np.ndarray:
        """``q ⊕ v``: the configuration reached from ``q`` by the displacement ``v`` (``nv``)."""
        return np.asarray(pin.integrate(self.model, self._q(q), self._v(v)), dtype=float)

    def difference(self, q0: ArrayLike, q1: ArrayLike) -> np.ndarray:
        """``q1 ⊖ q0``: the displacement (length ``nv``) from ``q0`` to ``q1``."""
        return np.asarray(pin.difference(self.model, self._q(q0), self._q(q1)), dtype=float)

    def distance(self, q0: ArrayLike, q1: ArrayLike, weights: ArrayLike | None = None) -> float:
        """Length of :meth:`difference` [rad and m mixed], optionally weighted per DOF."""
        d = self.difference(q0, q1)
        if weights is not None:
            d = d * self._v(weights)
        return float(np.linalg.norm(d))

    def interpolate(self, q0: ArrayLike, q1: ArrayLike, s: float) -> np.ndarray:
        """The configuration a fraction ``s`` ∈ [0, 1] of the way from ``q0`` to ``q1``."""
        return np.asarray(pin.interpolate(self.model, self._q(q0), self._q(q1), float(s)))

    # ------------------------------------------------------------------ limits
    def within_limits(self, Q: ArrayLike, tol: float = 1e-9) -> np.ndarray:
        """Per configuration of ``Q`` (shape ``(N, nq)``), whether it is within the position
        limits (``tol`` of slack); a boolean array of shape ``(N,)``."""
        Q = _real_array(Q, "Q")
        if Q.ndim != 2 or Q.shape[1] != self.nq:
            raise InvalidInput(f"Q must have shape (N, {self.nq}), got {Q.shape}")
        return np.all((Q >= self.lower - tol) & (Q <= self.upper + tol), axis=1)

    def contains(self, q: ArrayLike, tol: float = 1e-9) -> bool:
        """Whether ``q`` is within the position limits (``tol`` of slack)."""
        q = self._q(q)
        return bool(np.all(q >= self.lower - tol) and np.all(q <= self.upper + tol))

    def wrap(
        self,
        q: ArrayLike,
        *,
        toward: str = "middle",
        outside: str = "keep",
        tol: float = 1e-9,
    ) -> np.ndarray:
        """Shift revolute joints by whole turns into their limits where possible.

        The one wrapping rule of manip (IK restarts, closed forms and Cartesian paths use it).
        Among the turns ``q + 2πk`` inside ``[lower − tol, upper + tol]`` the one nearest the
        target is taken: the middle of the range (``toward="middle"``) or 0 (``"zero"``); it is
        computed in O(1) however wide the limits. A revolute joint without limits is wrapped
        into [−π, π].

        Args:
            q: Configuration(s), shape ``(nq,)`` or ``(N, nq)`` [rad] / [m].
            toward: ``"middle"`` or ``"zero"``.
            outside: When no turn lands inside: ``"keep"`` leaves the value as it is,
                ``"nearest"`` takes the turn nearest the target (check :meth:`contains` after).
            tol: Slack of the limits [rad].

        Returns:
            The wrapped configuration(s), a new array.

        Raises:
            InvalidInput: an unknown ``toward`` or ``outside``, or a bad ``q``.
        """
        if toward not in ("middle", "zero"):
            raise InvalidInput(f"toward: expected 'middle' or 'zero', got {quote(toward)}")
        if outside not in ("keep", "nearest"):
            raise InvalidInput(f"outside: expected 'keep' or 'nearest', got {quote(outside)}")
        Q = _real_array(q, "q").copy()
        bounded, free = self._revolute_columns
        turn = 2.0 * np.pi
        if free.size:
            Q[..., free] = np.remainder(Q[..., free] + np.pi, turn) - np.pi
        if bounded.size:
            lo, hi = self.lower[bounded], self.upper[bounded]
            value = Q[..., bounded]
            target = 0.5 * (lo + hi) if toward == "middle" else 0.0
            base = value - turn * np.round((value - target) / turn)  # the turn nearest target
            k_lo = np.ceil((lo - tol - base) / turn)
            k_hi = np.floor((hi + tol - base) / turn)
            # |base − target + 2πk| grows with |k|: the allowed k nearest 0 is nearest target
            best = base + turn * np.minimum(np.maximum(k_lo, 0.0), k_hi)
            Q[..., bounded] = np.where(k_lo <= k_hi, best, value if outside == "keep" else base)
        return Q

    # ------------------------------------------------------------------ checks
    def _q(self, q: ArrayLike) -> np.ndarray:
        q = _real_array(q, "q")
        if q.shape != (self.nq,):
            raise InvalidInput(f"q: expected {self.nq} coordinates, got shape {q.shape}")
        return q

    def _v(self, v: ArrayLike) -> np.ndarray:
        v = _real_array(v, "v")
        if v.shape != (self.nv,):
            raise InvalidInput(f"v: expected {self.nv} values, got shape {v.shape}")
        return v


def _rotation():
    """scipy's Rotation, imported on first use (scipy.spatial costs ≈ 1 s to import)."""
    from scipy.spatial.transform import Rotation

    return Rotation


def _real_array(values: ArrayLike, what: str) -> np.ndarray:
    """:func:`manip.validate.real_array` of at least one dimension."""
    out = real_array(values, what)
    if out.ndim == 0:
        raise InvalidInput(f"{what}: expected an array, got the number {quote(values)}")
    return out



__all__ = ["UNBOUNDED", "ConfigurationSpace", "JointSlot"]
