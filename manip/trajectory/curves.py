"""The origin's path pieces: a straight segment, a fixed point, a circular arc.

An :class:`OriginCurve` is the position of a frame origin over a local parameter
``u ∈ [0, length]`` (the arc length [m]; for :class:`Fixed`, the rotation angle [rad] of a
rotation in place) with its u-derivatives, and the distance of points from it (closed form, the
cross-track error of :meth:`manip.trajectory.paths.CartesianPath.distance`).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field

import numpy as np

from manip.spatial import FloatArray

__all__ = ["Arc", "Fixed", "OriginCurve", "Segment"]


class OriginCurve(ABC):
    """The origin's path over a local parameter ``u ∈ [0, length]``."""

    length: float

    @abstractmethod
    def evaluate(self, u: FloatArray, order: int) -> FloatArray:
        """Position (order 0) or its u-derivatives (1, 2), shape (N, 3)."""

    @abstractmethod
    def distance(self, points: FloatArray) -> FloatArray:
        """Distance of points (N, 3) from this piece [m]."""


@dataclass
class Segment(OriginCurve):
    """A straight segment ``p0 + u · direction`` of ``length`` [m] (``direction`` unit)."""

    p0: FloatArray
    direction: FloatArray  # unit
    length: float

    def evaluate(self, u: FloatArray, order: int) -> FloatArray:
        if order == 0:
            return self.p0 + u[:, None] * self.direction
        if order == 1:
            return np.repeat(self.direction[None], u.size, 0)
        return np.zeros((u.size, 3))

    def distance(self, points: FloatArray) -> FloatArray:
        d = points - self.p0
        t = np.clip(d @ self.direction, 0.0, self.length)
        return np.linalg.norm(d - t[:, None] * self.direction, axis=1)


@dataclass
class Fixed(OriginCurve):
    """The origin held at ``p0`` [m] while ``u`` runs over ``length`` (a rotation angle [rad])."""

    p0: FloatArray
    length: float  # the parameter range (an angle) while the origin stays put

    def evaluate(self, u: FloatArray, order: int) -> FloatArray:
        if order == 0:
            return np.repeat(self.p0[None], u.size, 0)
        return np.zeros((u.size, 3))

    def distance(self, points: FloatArray) -> FloatArray:
        return np.linalg.norm(points - self.p0, axis=1)


@dataclass
class Arc(OriginCurve):
    """A circular arc about ``centre`` [m] and the unit ``axis``, from ``centre + radial`` by
    ``angle`` [rad] (positive about the axis); ``u`` is the arc length, up to ``radius · angle``."""

    centre: FloatArray
    axis: FloatArray  # unit; the arc turns positively about it
    radial: FloatArray  # start − centre, perpendicular to the axis
    radius: float
    angle: float  # (0, 2π]
    length: float = field(init=False, repr=False, compare=False)  # radius · angle

    def __post_init__(self) -> None:
        self.length = self.radius * self.angle

    def evaluate(self, u: FloatArray, order: int) -> FloatArray:
        phi = u / self.radius
        e1 = self.radial / self.radius
        e2 = np.cross(self.axis, e1)
        c, s = np.cos(phi)[:, None], np.sin(phi)[:, None]
        if order == 0:
            return self.centre + self.radius * (c * e1 + s * e2)
        if order == 1:
            return -s * e1 + c * e2
        return (-c * e1 - s * e2) / self.radius

    def distance(self, points: FloatArray) -> FloatArray:
        d = points - self.centre
        h = d @ self.axis
        planar = d - h[:, None] * self.axis
        e1 = self.radial / self.radius
        e2 = np.cross(self.axis, e1)
        phi = np.mod(np.arctan2(planar @ e2, planar @ e1), 2.0 * np.pi)
        rho = np.linalg.norm(planar, axis=1)
        on_arc = np.sqrt(h**2 + (rho - self.radius) ** 2)
        ends = np.minimum(
            np.linalg.norm(points - self.evaluate(np.array([0.0]), 0)[0], axis=1),
            np.linalg.norm(points - self.evaluate(np.array([self.length]), 0)[0], axis=1),
        )
        inside = phi <= self.angle + 1e-15
        return np.where(inside, np.minimum(on_arc, ends), ends)
