"""Orientation along a Cartesian path: SO(3) exp / log, angles between rotations, rotation laws.

* :func:`exp3_batch`, :func:`log3`, :func:`rotation_angles`: the rotation helpers of the paths
  (batched Rodrigues, ``pin.log3``, accurate angles of ``Raᵀ Rb``).
* A :class:`RotationLaw` is the orientation of one path piece over its local parameter ``u``:
  ``R(u)``, the angular rate ``ω_u`` and ``dω_u/du`` in base-frame axes. :class:`Slerp` turns at
  a constant rate (angle–axis, the same curve as quaternion slerp), :class:`Follow` turns with a
  circular arc and :class:`BlendRotation` blends two slerps over a via (Taylor's quadratic
  blend, continuous rate).

:mod:`manip.trajectory.paths` builds its paths from these and the origin curves of
:mod:`manip.trajectory.curves`.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.spatial import FloatArray
from manip.validate import real_array

__all__ = [
    "BlendRotation",
    "Follow",
    "RotationLaw",
    "Slerp",
    "exp3_batch",
    "log3",
    "rotation_angles",
]


def exp3_batch(w: ArrayLike) -> FloatArray:
    """Rotation matrices ``exp([w]×)`` of rotation vectors ``w`` (N, 3) [rad] → (N, 3, 3).

    Rodrigues' formula with ``sin θ / θ`` and ``(1 − cos θ) / θ² = ½ (sin(θ/2) / (θ/2))²``
    written through ``numpy.sinc``, accurate to rounding at every angle (no branch at 0).
    """
    w = np.atleast_2d(real_array(w, "w (rotation vectors)"))
    if w.ndim != 2 or w.shape[1] != 3:
        raise InvalidInput(f"w must have shape (N, 3), got {w.shape}")
    theta = np.linalg.norm(w, axis=1)
    a = np.sinc(theta / np.pi)
    b = 0.5 * np.sinc(theta / (2.0 * np.pi)) ** 2
    K = _skew_batch(w)
    KK = K @ K
    return np.eye(3)[None] + a[:, None, None] * K + b[:, None, None] * KK


def _skew_batch(w: FloatArray) -> FloatArray:
    K = np.zeros((w.shape[0], 3, 3))
    K[:, 0, 1], K[:, 0, 2] = -w[:, 2], w[:, 1]
    K[:, 1, 0], K[:, 1, 2] = w[:, 2], -w[:, 0]
    K[:, 2, 0], K[:, 2, 1] = -w[:, 1], w[:, 0]
    return K


def log3(R: ArrayLike) -> FloatArray:
    """Rotation vector ``θ k`` of one rotation, ``θ ∈ [0, π]`` [rad] (``pin.log3``)."""
    import pinocchio as pin

    return np.array(pin.log3(real_array(R, "R", (3, 3))), dtype=float)


def rotation_angles(Ra: ArrayLike, Rb: ArrayLike) -> FloatArray:
    """Angles of ``Raᵀ Rb`` for stacks of rotations (N, 3, 3) [rad], accurate near 0 and π.

    ``θ = atan2(‖w‖, tr − 1)`` with ``w`` the antisymmetric part (as :mod:`manip.ik.fast.log3`).
    """
    Ra, Rb = (_rotations(R, name) for R, name in ((Ra, "Ra"), (Rb, "Rb")))
    if Ra.shape != Rb.shape and 1 not in (len(Ra), len(Rb)):
        raise InvalidInput(f"Ra and Rb must hold as many rotations, got {Ra.shape}, {Rb.shape}")
    E = np.swapaxes(Ra, 1, 2) @ Rb
    w = np.stack([E[:, 2, 1] - E[:, 1, 2], E[:, 0, 2] - E[:, 2, 0], E[:, 1, 0] - E[:, 0, 1]], 1)
    return np.arctan2(np.linalg.norm(w, axis=1), np.trace(E, axis1=1, axis2=2) - 1.0)


def _rotations(R: ArrayLike, what: str) -> FloatArray:
    """A stack of 3×3 matrices ``(N, 3, 3)`` from one or many."""
    arr = real_array(R, what, finite=False)
    if arr.size == 0 or arr.size % 9 or arr.shape[-2:] != (3, 3):
        raise InvalidInput(f"{what} must be 3×3 rotation(s), got shape {arr.shape}")
    return arr.reshape(-1, 3, 3)


class RotationLaw(ABC):
    """The orientation over a local parameter ``u``: R(u), ω_u (base axes), dω_u/du."""

    @abstractmethod
    def evaluate(self, u: FloatArray, order: int) -> FloatArray:
        """R (N, 3, 3) for order 0, ω (N, 3) for 1, dω/du (N, 3) for 2."""

    @property
    @abstractmethod
    def max_rate(self) -> float:
        """Largest ``‖ω_u‖`` on the piece [rad per unit of u]."""


@dataclass
class Slerp(RotationLaw):
    """``R(u) = R0 exp((u + u0) κ)``: constant rate κ (body axes of R0) [rad per unit u]."""

    R0: FloatArray
    kappa: FloatArray
    u0: float = 0.0

    def evaluate(self, u: FloatArray, order: int) -> FloatArray:
        if order == 0:
            return self.R0 @ exp3_batch((u + self.u0)[:, None] * self.kappa)
        if order == 1:
            return np.repeat((self.R0 @ self.kappa)[None], u.size, 0)
        return np.zeros((u.size, 3))

    @property
    def max_rate(self) -> float:
        return float(np.linalg.norm(self.kappa))


@dataclass
class Follow(RotationLaw):
    """``R(u) = Rot(axis, u / radius) R0``: the orientation turns with an arc."""

    R0: FloatArray
    axis: FloatArray
    radius: float

    def evaluate(self, u: FloatArray, order: int) -> FloatArray:
        if order == 0:
            return exp3_batch((u / self.radius)[:, None] * self.axis) @ self.R0
        if order == 1:
            return np.repeat((self.axis / self.radius)[None], u.size, 0)
        return np.zeros((u.size, 3))

    @property
    def max_rate(self) -> float:
        return 1.0 / self.radius


@dataclass
class BlendRotation(RotationLaw):
    """The orientation blend of a via: ``R = R_i exp(−f κ_in) exp(g κ_out)``, ``u ∈ [0, 2b]``.

    ``f = (2b − u)² / (4b)`` and ``g = u² / (4b)`` take the incoming slerp's remaining
    progress down and the outgoing one's up quadratically (Taylor's blend), so the rotation and
    its rate match both slerps at the ends: ``ω = R_i A (−f' κ_in + g' κ_out)`` with
    ``A = exp(−f κ_in)``, and ``dω/du = R_i A (−f'' κ_in + g'' κ_out − f' g' κ_in × κ_out)``.
    """

    Ri: FloatArray
    kappa_in: FloatArray
    kappa_out: FloatArray
    half: float  # b

    def _fg(self, u: FloatArray) -> tuple[FloatArray, ...]:
        b = self.half
        f = (2 * b - u) ** 2 / (4 * b)
        g = u**2 / (4 * b)
        fp = -(2 * b - u) / (2 * b)
        gp = u / (2 * b)
        return f, g, fp, gp

    def evaluate(self, u: FloatArray, order: int) -> FloatArray:
        f, g, fp, gp = self._fg(u)
        A = exp3_batch(-f[:, None] * self.kappa_in)
        if order == 0:
            return self.Ri @ A @ exp3_batch(g[:, None] * self.kappa_out)
        if order == 1:
            body = -fp[:, None] * self.kappa_in + gp[:, None] * self.kappa_out
        else:
            c = 1.0 / (2 * self.half)
            body = (
                -c * self.kappa_in
                + c * self.kappa_out
                - (fp * gp)[:, None] * np.cross(self.kappa_in, self.kappa_out)
            )
        return np.einsum("ij,njk,nk->ni", self.Ri, A, body)

    @property
    def max_rate(self) -> float:
        return float(max(np.linalg.norm(self.kappa_in), np.linalg.norm(self.kappa_out)))
