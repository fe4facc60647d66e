"""Manipulability ellipsoids and singular configurations, as :mod:`manip.singularity` finds them.

:class:`SingularityDrawing` holds :meth:`~manip.render.scene.Scene.add_ellipsoids` and
:meth:`~manip.render.scene.Scene.add_singular_configurations`.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.render.scene import geometry as geo
from manip.render.scene.arms import draw_arm, draw_skeleton
from manip.render.scene.canvas import SceneBase
from manip.render.scene.checks import opacity as check_opacity
from manip.render.scene.checks import positive, rgba
from manip.render.scene.options import DRAWABLE_TASKS, ELLIPSOID_COLOR, SINGULAR_COLOR
from manip.spatial import FloatArray

if TYPE_CHECKING:
    from typing import Self


class SingularityDrawing(SceneBase):
    """The ellipsoid and singularity drawings of a :class:`~manip.render.scene.Scene`."""

    def add_ellipsoids(
        self,
        configurations: ArrayLike | Sequence[ArrayLike],
        *,
        kind: str = "velocity",
        task: str | None = None,
        frame: str | None = None,
        scale: float | None = None,
        color: Sequence[float] | None = None,
        opacity: float = 0.45,
    ) -> Self:
        """Draw manipulability ellipsoids (:func:`manip.singularity.ellipsoids`) at the frame.

        Args:
            configurations: One configuration or several (a list, or an ``(N, nq)`` array).
            kind: ``"velocity"`` (radii σ_i [m/s] per unit joint rate) or ``"force"`` (radii
                1/σ_i; an infinite radius, along a lost direction, is drawn 3× the largest
                finite one).
            task: ``"position"`` (default; ``"planar-position"`` for planar arms, drawn as a
                flat disc) or ``"orientation"`` (angular velocities [rad/s]).
            frame: Frame name (default: the tool frame).
            scale: Drawing scale [m] per unit of radius (default: the largest radius of these
                ellipsoids is drawn at 20 % of the arm's reach; the overlay gives the scale).
            color: RGB(A) in [0, 1].
            opacity: Opacity in (0, 1].

        Raises:
            InvalidInput: an unknown kind, a task that is not drawable in 3-D, bad shapes.
        """
        from manip.kinematics import fk
        from manip.singularity import default_task, ellipsoids, is_planar

        if kind not in ("velocity", "force"):
            raise InvalidInput(f"unknown ellipsoid kind {kind!r} (valid: velocity, force)")
        if task is None:
            planar = is_planar(self.robot, frame) and default_task(self.robot, frame) != "full"
            task = "planar-position" if planar else "position"
        if task not in DRAWABLE_TASKS:
            raise InvalidInput(
                f"task {task!r} mixes units or has more than 3 rows: its ellipsoid cannot be "
                f"drawn (valid: {', '.join(DRAWABLE_TASKS)})"
            )
        Q = configuration_rows(self.robot, configurations, "configurations")
        drawn = []
        for q in Q:
            velocity, force = ellipsoids(self.robot, q, task=task, frame=frame)
            e = velocity if kind == "velocity" else force
            T = fk(self.robot, q, frame, limits="ignore")
            drawn.append((T[:3, 3], np.asarray(e.axes, dtype=float), np.asarray(e.radii, float)))
        finite = [r[np.isfinite(r)] for _, _, r in drawn]
        largest = max((float(f.max()) for f in finite if f.size), default=0.0)
        if largest <= 0:
            raise InvalidInput("every ellipsoid has zero radii (all configurations singular)")
        if scale is None:
            scale = 0.2 * self.length / largest
        scale = positive(scale, "scale")
        shade = rgba(color) or ELLIPSOID_COLOR
        canvas = self.canvas
        group = canvas.unique("ellipsoids")
        for k, (p, U, radii) in enumerate(drawn):
            radii = np.where(np.isfinite(radii), radii, 3 * largest) * scale
            R = np.eye(3)
            if U.shape == (3, 3):
                R = U.copy()
                full = radii
            else:  # planar: the xy plane, a thin disc
                R[:2, :2] = U
                full = np.array([radii[0], radii[1], 0.02 * max(float(radii.max()), 1e-6)])
            if np.linalg.det(R) < 0:
                R[:, -1] *= -1
            T = np.eye(4)
            T[:3, :3], T[:3, 3] = R, p
            path = f"/meshcat/ellipsoids/{group}/{k}"
            canvas.set_object(path, geo.ellipsoid(full, shade, check_opacity(opacity)))
            canvas.set_transform(path, T)
            canvas.add_bounds(p[None, :] + np.array([-1, 1])[:, None] * float(full.max()))
        unit = "rad/s" if task == "orientation" else ("m/s" if kind == "velocity" else "N")
        if kind == "force":
            unit = "N·m" if task == "orientation" else "N"
        self.items.append(
            f"{kind} ellipsoid{'s' if len(drawn) > 1 else ''} ({task}) at {len(drawn)} "
            f"configuration{'s' if len(drawn) > 1 else ''}: 1 {unit} ↦ {scale:.3g} m"
        )
        return self

    def add_singular_configurations(
        self,
        configurations: Iterable[Any],
        *,
        style: str = "auto",
        color: Sequence[float] | None = None,
        opacity: float = 0.3,
        labels: bool = True,
    ) -> Self:
        """Draw singular configurations as ghost arms (or skeletons) with a marker at the tool.

        Args:
            configurations: Configurations, or results that carry one: a
                :class:`~manip.singularity.NearestSingularity` (its ``q``; skipped when the
                search failed) or a :class:`~manip.singularity.Singularity`.
            style: ``"ghost"`` (the visual geometry, semi-transparent), ``"skeleton"`` (balls
                at the joints joined by rods: light, for mesh robots) or ``"auto"`` (ghost for
                primitive geometry, skeleton when the arm is drawn from mesh files).
            color: RGB(A) in [0, 1].
            opacity: Opacity of a ghost in (0, 1].
            labels: Write the kinds of singularity (``wrist``, ``boundary``, …) next to the
                marker when the results carry them.

        Raises:
            InvalidInput: an unknown style or a bad configuration.
        """
        if style not in ("auto", "ghost", "skeleton"):
            raise InvalidInput(f"unknown style {style!r} (valid: auto, ghost, skeleton)")
        if style == "auto":
            meshes = any(
                geo.mesh_file(g, self.robot.mesh_roots)
                for g in self.robot.visual_model.geometryObjects
            )
            style = "skeleton" if meshes else "ghost"
        shade = rgba(color) or SINGULAR_COLOR
        alpha = check_opacity(opacity)
        canvas, length = self.canvas, self.length
        group = canvas.unique("singular")
        drawn, skipped = 0, 0
        for k, entry in enumerate(configurations):
            q, kinds = singular_entry(entry)
            if q is None:
                skipped += 1
                continue
            q = self.robot.check_q(q, limits="ignore")
            root = f"/meshcat/singular/{group}/{k}"
            if style == "ghost":
                draw_arm(canvas, root, q, shade, alpha, frames=False)
            else:
                draw_skeleton(canvas, root, q, shade)
            T = canvas.data.oMf[self.robot.frame_id()].homogeneous
            marker = f"{root}/marker"
            canvas.set_object(marker, geo.sphere(0.025 * length, shade))
            canvas.set_transform(marker, T)
            if labels and kinds:
                text = ", ".join(kinds)
                offset = np.array([0.0, 0.0, 0.06 * length])
                canvas.set_object(f"{marker}/label", geo.label(text, 0.07 * length, offset))
            drawn += 1
        note = f" ({skipped} failed searches left out)" if skipped else ""
        plural = "s" if drawn != 1 else ""
        self.items.append(f"{drawn} singular configuration{plural} as {style}{plural} in red{note}")
        return self


def configuration_rows(robot: Robot, value: Any, what: str) -> FloatArray:
    """One configuration or several as an ``(N, nq)`` array.

    Raises:
        InvalidInput: not numbers, a wrong length, none, or non-finite values.
    """
    try:
        Q = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput(f"{what}: expected configurations of length {robot.nq}") from None
    if Q.ndim == 1:
        Q = Q[None, :]
    if Q.ndim != 2 or Q.shape[1] != robot.nq or len(Q) == 0:
        raise InvalidInput(
            f"{what}: expected configurations of length {robot.nq}, got shape {Q.shape}"
        )
    if not np.all(np.isfinite(Q)):
        raise InvalidInput(f"{what}: must be finite")
    return Q


def singular_entry(entry: Any) -> tuple[Any, list[str]]:
    """``(q, kinds)`` of a configuration or a singularity result (``q`` None: skip it)."""
    if getattr(entry, "success", True) is False:
        return None, []
    q = getattr(entry, "q", entry)
    report = getattr(entry, "report", entry)
    kinds = [str(k) for k in getattr(report, "kinds", []) or []]
    return q, kinds


__all__ = ["SingularityDrawing", "configuration_rows", "singular_entry"]
