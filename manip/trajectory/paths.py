"""Cartesian paths: tool poses as a function of a path parameter, pure geometry (no robot).

A :class:`CartesianPath` gives the pose ``T(s)`` (4×4, in the base frame) of a frame for
``s ∈ [0, length]`` and its derivatives with respect to ``s``:

* ``s`` is the **arc length** of the frame origin's path [m]. A path that only rotates (start and
  goal at the same position) is parameterised by the **rotation angle** [rad] instead;
  :attr:`CartesianPath.unit` says which (``"m"`` or ``"rad"``).
* :meth:`CartesianPath.velocity` is ``x'(s) = [dp/ds; ω_s]``: the unit tangent [m/m] and the
  angular rate ``ω_s`` [rad/m] (or [rad/rad]), both in base-frame axes, so that the frame's
  twist is ``[v; ω] = x'(s) ṡ`` (the ``"aligned"`` Jacobian's convention, linear rows first).
* :meth:`CartesianPath.acceleration` is ``x''(s) = [d²p/ds²; dω_s/ds]``, so that
  ``[a; α] = x''(s) ṡ² + x'(s) s̈``.

Paths:

* :class:`LinePath`: the origin moves on the straight segment, the orientation turns about the
  fixed axis of ``R_startᵀ R_goal`` (angle–axis, the same as quaternion slerp) with the same
  progress ``s / length``.
* :class:`ArcPath`: a circular arc, from a centre, an axis and an angle or through three points
  (:meth:`ArcPath.through`); the orientation is held, slerped to a goal orientation, or turned
  with the arc (``"follow"``).
* :class:`ViaPosePath`: straight segments between via poses, joined by circular blends tangent to
  both segments (the corner itself is cut), with the orientation slerped between the vias and
  blended over the same stretch of ``s`` (continuous angular rate).

A path is a list of pieces (a line or arc of the origin, a rotation law); their junctions are
:meth:`CartesianPath.breakpoints`, where ``x''`` may jump (line to arc), ``x`` and ``x'`` never
do. :meth:`CartesianPath.distance` is the distance of points from the origin's path (the
cross-track error), closed form per piece. The origin curves are :mod:`manip.trajectory.curves`,
the rotation laws and helpers :mod:`manip.trajectory.orientation` (its helpers re-exported here).
"""

from __future__ import annotations

import math
from abc import ABC
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.safety import quote
from manip.spatial import FloatArray, check_transform
from manip.trajectory.curves import Arc, Fixed, OriginCurve, Segment
from manip.trajectory.orientation import (
    BlendRotation,
    Follow,
    RotationLaw,
    Slerp,
    exp3_batch,
    log3,
    rotation_angles,
)
from manip.validate import choice, number, real_array

__all__ = [
    "CartesianPath",
    "LinePath",
    "ArcPath",
    "ViaPosePath",
    "exp3_batch",
    "log3",
    "rotation_angles",
]

#: Start and goal positions closer than this [m] make a rotation-only line (``s`` = angle).
SAME_POSITION_TOL = 1e-12
#: Rotations closer than this [rad] count as equal.
SAME_ROTATION_TOL = 1e-12
#: A corner of a via-pose path turning by less than this [rad] is straight (no arc).
STRAIGHT_TOL = 1e-9


def _unit(v: ArrayLike, what: str) -> FloatArray:
    v = real_array(v, what, finite=False).reshape(-1)
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise InvalidInput(f"{what} must be a finite 3-vector, got {quote(v.tolist())}")
    n = float(np.linalg.norm(v))
    if n < 1e-12:
        raise InvalidInput(f"{what} must be non-zero")
    return v / n


def _point(p: ArrayLike, what: str) -> FloatArray:
    p = real_array(p, what, finite=False).reshape(-1)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise InvalidInput(f"{what} must be a finite 3-vector [m], got {quote(p.tolist())}")
    return p


def _pose(T: ArrayLike, what: str) -> FloatArray:
    return check_transform(real_array(T, what, finite=False), name=what).copy()


@dataclass
class _Piece:
    s0: float
    length: float
    position: OriginCurve
    rotation: RotationLaw


# ---------------------------------------------------------------------- the paths
class CartesianPath(ABC):
    """Poses ``T(s)`` of a frame for ``s ∈ [0, length]`` (see the module docstring).

    Attributes:
        kind: ``"line"``, ``"arc"`` or ``"via"``.
    """

    kind: str = "path"
    _pieces: list[_Piece]
    _unit: str = "m"

    # ------------------------------------------------------------------ size
    @property
    def length(self) -> float:
        """End value of the path parameter ``s``: arc length [m] (rotation-only: angle [rad])."""
        last = self._pieces[-1]
        return last.s0 + last.length

    @property
    def unit(self) -> str:
        """``"m"`` (``s`` is the arc length) or ``"rad"`` (a rotation in place: ``s`` = angle)."""
        return self._unit

    @property
    def start(self) -> FloatArray:
        """Pose at ``s = 0`` (4×4)."""
        return self.pose(0.0)

    @property
    def goal(self) -> FloatArray:
        """Pose at ``s = length`` (4×4)."""
        return self.pose(self.length)

    def breakpoints(self) -> FloatArray:
        """Values of ``s`` where pieces meet, including 0 and the length [m] / [rad]."""
        return np.array([p.s0 for p in self._pieces] + [self.length])

    @property
    def max_angular_rate(self) -> float:
        """Largest ``‖ω_s‖`` along the path [rad/m] (rotation-only: 1)."""
        return max(p.rotation.max_rate for p in self._pieces)

    # ------------------------------------------------------------------ evaluation
    def _parameter(self, s: ArrayLike) -> tuple[FloatArray, bool]:
        scalar = np.ndim(s) == 0
        s = np.atleast_1d(real_array(s, "path parameter s", finite=False)).reshape(-1)
        if not np.all(np.isfinite(s)):
            raise InvalidInput("path parameter s contains NaN or inf")
        span = 1e-12 * max(1.0, self.length)
        if np.any(s < -span) or np.any(s > self.length + span):
            raise InvalidInput(
                f"path parameter s must lie in [0, {self.length:.6g}] {self.unit}, got "
                f"[{float(s.min()):.6g}, {float(s.max()):.6g}]"
            )
        return np.clip(s, 0.0, self.length), scalar

    def _index(self, s: FloatArray, side: str) -> np.ndarray:
        starts = np.array([p.s0 for p in self._pieces])
        if side == "right":
            k = np.searchsorted(starts, s, side="right") - 1
        elif side == "left":
            k = np.searchsorted(starts, s, side="left") - 1
        else:
            raise InvalidInput(f"side must be 'left' or 'right', got {quote(side)}")
        return np.clip(k, 0, len(self._pieces) - 1)

    def _evaluate(self, s: ArrayLike, order: int, side: str) -> tuple[FloatArray, FloatArray, bool]:
        s, scalar = self._parameter(s)
        index = self._index(s, side)
        if order == 0:
            p = np.empty((s.size, 3))
            R = np.empty((s.size, 3, 3))
        else:
            p = np.empty((s.size, 3))
            R = np.empty((s.size, 3))
        for k in np.unique(index):
            piece = self._pieces[k]
            mask = index == k
            u = np.clip(s[mask] - piece.s0, 0.0, piece.length)
            p[mask] = piece.position.evaluate(u, order)
            R[mask] = piece.rotation.evaluate(u, order)
        return p, R, scalar

    def pose(self, s: ArrayLike) -> FloatArray:
        """Poses at ``s``: (4, 4) for a scalar, (N, 4, 4) for an array."""
        p, R, scalar = self._evaluate(s, 0, "right")
        T = np.zeros((p.shape[0], 4, 4))
        T[:, :3, :3] = R
        T[:, :3, 3] = p
        T[:, 3, 3] = 1.0
        return T[0] if scalar else T

    def velocity(self, s: ArrayLike, *, side: str = "right") -> FloatArray:
        """``x'(s) = [dp/ds; ω_s]``, shape (6,) or (N, 6) (base axes).

        Args:
            s: Path parameter(s).
            side: At a breakpoint, the piece after (``"right"``) or before (``"left"``) it
                (``x'`` is continuous; the choice matters for :meth:`acceleration`).
        """
        p, w, scalar = self._evaluate(s, 1, side)
        out = np.hstack([p, w])
        return out[0] if scalar else out

    def acceleration(self, s: ArrayLike, *, side: str = "right") -> FloatArray:
        """``x''(s) = [d²p/ds²; dω_s/ds]``, shape (6,) or (N, 6); one-sided at breakpoints."""
        p, w, scalar = self._evaluate(s, 2, side)
        out = np.hstack([p, w])
        return out[0] if scalar else out

    def distance(self, points: ArrayLike) -> FloatArray:
        """Distance [m] of points (N, 3) (or one 3-vector) from the origin's path."""
        pts = real_array(points, "points")
        one = pts.ndim == 1
        if pts.shape[-1:] != (3,) or pts.ndim > 2:
            raise InvalidInput(f"points must have shape (N, 3) or (3,), got {pts.shape}")
        pts = pts.reshape(-1, 3)
        d = np.min([piece.position.distance(pts) for piece in self._pieces], axis=0)
        return d[0] if one else d

    def __repr__(self) -> str:
        return f"{type(self).__name__}(length={self.length:.6g} {self.unit})"


class LinePath(CartesianPath):
    """Straight-line tool motion from ``T_start`` to ``T_goal``.

    The origin moves on the segment, ``p(s) = p_start + s e`` with ``s`` the distance travelled
    [m]; the orientation turns about the fixed axis of ``R_startᵀ R_goal`` (angle–axis: the
    same curve as quaternion slerp) with the same progress: ``R(s) = R_start exp(s/L ·
    log(R_startᵀ R_goal))``. When the positions coincide the path rotates in place and ``s`` is
    the rotation angle [rad] (:attr:`unit` ``"rad"``).

    Args:
        T_start: Start pose (4×4) in the base frame.
        T_goal: Goal pose (4×4) in the base frame.

    Raises:
        InvalidInput: a pose is not a rigid transform, or the two poses are the same.
    """

    kind = "line"

    def __init__(self, T_start: ArrayLike, T_goal: ArrayLike) -> None:
        T0 = _pose(T_start, "T_start")
        T1 = _pose(T_goal, "T_goal")
        d = T1[:3, 3] - T0[:3, 3]
        length = float(np.linalg.norm(d))
        w = log3(T0[:3, :3].T @ T1[:3, :3])
        angle = float(np.linalg.norm(w))
        if length > SAME_POSITION_TOL:
            position: OriginCurve = Segment(T0[:3, 3], d / length, length)
            self._unit = "m"
        elif angle > SAME_ROTATION_TOL:
            length = angle
            position = Fixed(T0[:3, 3], angle)
            self._unit = "rad"
        else:
            raise InvalidInput("T_start and T_goal are the same pose: a line needs motion")
        self._slerp = Slerp(T0[:3, :3], w / length)
        self._pieces = [_Piece(0.0, length, position, self._slerp)]
        self.T_start = T0
        self.T_goal = T1

    @property
    def direction(self) -> FloatArray:
        """Unit direction of the origin's motion (zeros for a rotation in place)."""
        position = self._pieces[0].position
        return position.direction.copy() if isinstance(position, Segment) else np.zeros(3)

    @property
    def rotation_angle(self) -> float:
        """Total rotation from start to goal [rad]."""
        return float(np.linalg.norm(self._slerp.kappa) * self.length)


ORIENTATION_MODES = ("hold", "follow", "slerp")


class ArcPath(CartesianPath):
    """A circular arc of the origin: from the start position about an axis by an angle.

    The origin turns about the line through ``centre`` along ``axis`` by ``angle`` (right-hand
    rule; a negative angle turns the other way); ``s`` is the arc length, ``radius · |angle|``.

    Args:
        T_start: Start pose (4×4).
        centre: Any point of the arc's axis [m] (the circle's centre is its projection on the
            plane through the start position).
        axis: Direction of the axis (normalised here).
        angle: Angle of the arc [rad], ``0 < |angle| ≤ 2π``.
        orientation: ``"hold"`` (the start orientation throughout), ``"follow"`` (the
            orientation turns with the arc, ``R(s) = Rot(axis, φ(s)) R_start``: fixed relative
            to the tangent) or ``"slerp"`` (from ``R_start`` to ``R_goal`` with the same
            progress, as :class:`LinePath`).
        R_goal: Goal orientation (3×3) for ``"slerp"``.

    Raises:
        InvalidInput: the start lies on the axis, a zero or too large angle, an unknown mode,
            or ``R_goal`` missing / given without ``"slerp"``.
    """

    kind = "arc"

    def __init__(
        self,
        T_start: ArrayLike,
        centre: ArrayLike,
        axis: ArrayLike,
        angle: float,
        *,
        orientation: str = "hold",
        R_goal: ArrayLike | None = None,
    ) -> None:
        T0 = _pose(T_start, "T_start")
        c = _point(centre, "centre")
        n = _unit(axis, "axis")
        angle = number(angle, "angle [rad]")
        if not 0.0 < abs(angle) <= 2.0 * math.pi + 1e-12:
            raise InvalidInput(f"angle must satisfy 0 < |angle| <= 2π rad, got {angle!r}")
        if angle < 0:
            n, angle = -n, -angle
        p0 = T0[:3, 3]
        c = c + ((p0 - c) @ n) * n
        radial = p0 - c
        radius = float(np.linalg.norm(radial))
        if radius < 1e-9:
            raise InvalidInput("the start position lies on the arc's axis (radius 0)")
        choice(orientation, "orientation mode", ORIENTATION_MODES)
        arc = Arc(c, n, radial, radius, min(angle, 2.0 * math.pi))
        length = arc.length
        R0 = T0[:3, :3]
        if orientation == "slerp":
            if R_goal is None:
                raise InvalidInput("orientation='slerp' needs R_goal (the goal orientation)")
            T_goal = np.eye(4)
            T_goal[:3, :3] = real_array(R_goal, "R_goal", (3, 3), finite=False)
            R1 = _pose(T_goal, "R_goal")[:3, :3]
            rotation: RotationLaw = Slerp(R0, log3(R0.T @ R1) / length)
        else:
            if R_goal is not None:
                raise InvalidInput(
                    f"R_goal is only used with orientation='slerp', not {quote(orientation)}"
                )
            rotation = Follow(R0, n, radius) if orientation == "follow" else Slerp(R0, np.zeros(3))
        self._arc = arc
        self._pieces = [_Piece(0.0, length, arc, rotation)]
        self.orientation = orientation
        self.T_start = T0

    @classmethod
    def through(
        cls, T_start: ArrayLike, via: ArrayLike, T_goal: ArrayLike, *, orientation: str = "slerp"
    ) -> ArcPath:
        """The arc from the start position through ``via`` to the goal position.

        Args:
            T_start: Start pose (4×4).
            via: A point [m] the arc passes through between start and goal.
            T_goal: Goal pose (4×4); its orientation is the slerp target (``"slerp"``).
            orientation: ``"slerp"`` (default), ``"hold"`` or ``"follow"``.

        Raises:
            InvalidInput: the three points are collinear or two of them coincide.
        """
        T0 = _pose(T_start, "T_start")
        T1 = _pose(T_goal, "T_goal")
        p0, p1, p2 = T0[:3, 3], _point(via, "via"), T1[:3, 3]
        a, b = p1 - p0, p2 - p0
        normal = np.cross(a, b)
        nn = float(normal @ normal)
        scale = max(float(a @ a), float(b @ b), 1e-300)
        if nn <= 1e-18 * scale**2:
            raise InvalidInput("start, via and goal are collinear (or coincide): no circle")
        # circumcentre of the triangle
        c = p0 + (np.cross(normal, a) * (b @ b) + np.cross(b, normal) * (a @ a)) / (2.0 * nn)
        n = normal / math.sqrt(nn)
        e1 = (p0 - c) / np.linalg.norm(p0 - c)
        e2 = np.cross(n, e1)
        g = p2 - c
        angle = float(np.mod(math.atan2(g @ e2, g @ e1), 2.0 * math.pi))
        R_goal = T1[:3, :3] if orientation == "slerp" else None
        return cls(T0, c, n, angle, orientation=orientation, R_goal=R_goal)

    @property
    def centre(self) -> FloatArray:
        """Centre of the circle [m]."""
        return self._arc.centre.copy()

    @property
    def radius(self) -> float:
        """Radius [m]."""
        return float(self._arc.radius)

    @property
    def axis(self) -> FloatArray:
        """Unit axis (the arc turns positively about it)."""
        return self._arc.axis.copy()

    @property
    def angle(self) -> float:
        """Angle of the arc [rad] (positive)."""
        return float(self._arc.angle)


class ViaPosePath(CartesianPath):
    """Straight segments through via poses, joined by circular blends.

    At each interior via ``P_i`` the path leaves the incoming segment ``blend_radius`` before
    ``P_i`` and joins the outgoing one ``blend_radius`` after it, along the circular arc tangent
    to both (UR's "blend radius": the corner is cut, ``P_i`` itself is not passed); the distance
    is clipped to half of each adjacent segment so that blends never overlap. The tangent is
    continuous everywhere; the curvature jumps where a line meets an arc.

    Orientation: the via orientations ``R_i`` are slerped with progress linear in ``s`` between
    the vias' parameters (``s_i`` = the middle of blend ``i``), and over each blend the incoming
    and outgoing slerps are blended quadratically (``R_i exp(−f κ_in) exp(g κ_out)`` with
    ``f = (2b − u)²/4b``, ``g = u²/4b`` over the blend's ``2b`` of ``s``: Taylor's blend), so the
    angular rate is continuous too; like the position, the via orientation is approached, not
    met.

    Args:
        poses: Via poses (N ≥ 2, each 4×4) in the base frame, consecutive positions distinct.
        blend_radius: Blend distance [m] (> 0), one for all corners or one per interior via.

    Raises:
        InvalidInput: fewer than two poses, repeated positions, a non-positive blend radius, or
            a corner that turns back on itself (180°).
    """

    kind = "via"

    def __init__(
        self, poses: Sequence[ArrayLike] | ArrayLike, blend_radius: float | ArrayLike
    ) -> None:
        stack = real_array(poses, "poses", finite=False)
        if stack.ndim != 3 or stack.shape[1:] != (4, 4):
            raise InvalidInput(f"poses must have shape (N, 4, 4), got {stack.shape}")
        Ts = [_pose(T, f"poses[{i}]") for i, T in enumerate(stack)]
        n = len(Ts)
        if n < 2:
            raise InvalidInput(f"a via-pose path needs at least 2 poses, got {n}")
        radii = real_array(blend_radius, "blend_radius", finite=False).reshape(-1)
        if radii.size not in (1, max(n - 2, 0)) and n > 2:
            raise InvalidInput(
                f"blend_radius must be one value or {n - 2} (one per via), got {radii.size}"
            )
        radii = np.broadcast_to(radii if radii.size else np.ones(1), (max(n - 2, 0),))
        if radii.size and (not np.all(np.isfinite(radii)) or np.any(radii <= 0)):
            raise InvalidInput(f"blend_radius must be positive [m], got {quote(blend_radius)}")
        P = np.array([T[:3, 3] for T in Ts])
        R = [T[:3, :3] for T in Ts]
        seg = np.diff(P, axis=0)
        lengths = np.linalg.norm(seg, axis=1)
        for i, ell in enumerate(lengths):
            if ell <= SAME_POSITION_TOL:
                raise InvalidInput(
                    f"poses[{i}] and poses[{i + 1}] are at the same position: a via-pose path "
                    "needs distinct consecutive positions (use LinePath to rotate in place)"
                )
        e = seg / lengths[:, None]
        # blends: tangent distance t_i, position part, half-length b_i (in s)
        tangent = np.zeros(n)
        blends: list[tuple[OriginCurve, float]] = []
        for i in range(1, n - 1):
            t = float(min(radii[i - 1], lengths[i - 1] / 2, lengths[i] / 2))
            tangent[i] = t
            e_in, e_out = e[i - 1], e[i]
            cross = np.cross(e_in, e_out)
            gamma = math.atan2(float(np.linalg.norm(cross)), float(e_in @ e_out))
            if gamma > math.pi - 1e-6:
                raise InvalidInput(
                    f"the path turns back on itself at poses[{i}]: cannot blend 180°"
                )
            start = P[i] - t * e_in
            if gamma <= STRAIGHT_TOL:
                blends.append((Segment(start, e_in, 2 * t), t))
                continue
            rho = t / math.tan(gamma / 2)
            m = e_out - (e_out @ e_in) * e_in
            m /= np.linalg.norm(m)
            centre = start + rho * m
            arc = Arc(centre, cross / np.linalg.norm(cross), start - centre, rho, gamma)
            blends.append((arc, arc.length / 2))
        # layout in s: segment i (straight part), then blend i + 1
        positions: list[tuple[OriginCurve, float]] = []
        via_s = np.zeros(n)
        s = 0.0
        for i in range(n - 1):
            straight = lengths[i] - tangent[i] - tangent[i + 1]
            positions.append((Segment(P[i] + tangent[i] * e[i], e[i], straight), straight))
            s += straight
            if i + 1 < n - 1:
                blend, half = blends[i]
                positions.append((blend, 2 * half))
                via_s[i + 1] = s + half
                s += 2 * half
        via_s[-1] = s
        kappa = [log3(R[i].T @ R[i + 1]) / (via_s[i + 1] - via_s[i]) for i in range(n - 1)]
        pieces: list[_Piece] = []
        s = 0.0
        for k, (position, length) in enumerate(positions):
            i = k // 2  # segment index (even k) or the blend after segment i (odd k)
            if k % 2 == 0:
                rotation: RotationLaw = Slerp(R[i], kappa[i], s - via_s[i])
            else:
                rotation = BlendRotation(R[i + 1], kappa[i], kappa[i + 1], length / 2)
            if length > 0:
                pieces.append(_Piece(s, length, position, rotation))
            s += length
        self._pieces = pieces
        self.via_poses = np.array(Ts)
        self.via_s = via_s
        self.blend_distances = tangent[1:-1].copy()
