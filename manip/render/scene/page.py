"""The page: camera, viewer settings, the overlay, and the scene written as one HTML file.

:class:`PageOutput` holds :meth:`~manip.render.scene.Scene.set_camera`,
:meth:`~manip.render.scene.Scene.commands` (the viewer's background, lights and grid, the
content, the camera and the animation), :meth:`~manip.render.scene.Scene.html`,
:meth:`~manip.render.scene.Scene.save` and :meth:`~manip.render.scene.Scene.show`.
"""

from __future__ import annotations

import html
import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.render.scene import geometry as geo
from manip.render.scene.canvas import SceneBase, set_property
from manip.render.scene.checks import positive
from manip.render.scene.recording import Lowered, Recorder, scene_html
from manip.safety import write_text
from manip.spatial import FloatArray

if TYPE_CHECKING:
    from typing import Self


class PageOutput(SceneBase):
    """The camera and the output of a :class:`~manip.render.scene.Scene`."""

    def set_camera(
        self,
        *,
        azimuth: float = -35.0,
        elevation: float = 22.0,
        fov: float = 40.0,
        fit: str = "all",
        target: ArrayLike | None = None,
        distance: float | None = None,
    ) -> Self:
        """Place the camera (by default it frames everything drawn, looking from the front-right).

        Args:
            azimuth: Viewing direction around the base z axis [deg] (0: from +x, −90: from −y).
            elevation: Height of the viewpoint above the XY plane [deg].
            fov: Vertical field of view [deg].
            fit: ``"all"`` (the bounding sphere of everything drawn) or ``"arm"`` (of the arms).
            target: Point looked at [m] (default: the centre of the bounding sphere).
            distance: Distance from the target [m] (default: the bounding sphere just fits).
        """
        if fit not in ("all", "arm"):
            raise InvalidInput(f"unknown fit {fit!r} (valid: all, arm)")
        if not 1.0 <= float(fov) <= 150.0:
            raise InvalidInput(f"fov must be in [1, 150] degrees, got {fov!r}")
        if target is not None:
            target = np.asarray(target, dtype=float)
            if target.shape != (3,) or not np.all(np.isfinite(target)):
                raise InvalidInput(f"target must be a finite 3-vector [m], got {target!r}")
        self.canvas.camera = {
            "azimuth": float(azimuth),
            "elevation": float(elevation),
            "fov": float(fov),
            "fit": fit,
            "target": target,
            "distance": None if distance is None else positive(distance, "distance"),
        }
        return self

    def bounding_sphere(self, fit: str = "all") -> tuple[FloatArray, float]:
        """Centre [m] and radius [m] of the sphere around everything drawn (or the arms)."""
        canvas = self.canvas
        chunks = canvas.arm_bounds if fit == "arm" and canvas.arm_bounds else canvas.bounds
        if not chunks:
            return np.zeros(3), self.length
        pts = np.vstack(chunks)
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        centre = 0.5 * (lo + hi)
        radius = float(np.linalg.norm(pts - centre, axis=1).max())
        return centre, max(radius, 0.05)

    def commands(self, *, live: bool = False) -> list[dict[str, Any]]:
        """Every MeshCat command of the scene, lowered (plain dicts): the viewer settings
        (background, lights, grid), the content, the camera and the animation.

        Args:
            live: For a MeshCat server (:meth:`show`): leave out the ``set_control`` command
                that aims the camera at the scene's centre (meshcat-python's server does not
                relay it); the camera is then placed by properties only and, MeshCat 0.3's
                orbit controls being what they are, looks at the base origin.
        """
        canvas = self.canvas
        settings = canvas.camera
        centre, radius = self.bounding_sphere(settings["fit"])
        target = centre if settings["target"] is None else settings["target"]
        fov = settings["fov"]
        distance = settings["distance"] or 1.08 * radius / math.sin(math.radians(fov) / 2)
        az, el = math.radians(settings["azimuth"]), math.radians(settings["elevation"])
        offset = distance * np.array(
            [math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)]
        )
        out = Recorder()
        out.send(set_property("/Background", "top_color", [0.97, 0.98, 0.99]))
        out.send(set_property("/Background", "bottom_color", [0.74, 0.78, 0.84]))
        out.send(set_property("/Axes", "visible", False))
        if self.grid:
            floor = (
                min(0.0, float(np.vstack(canvas.arm_bounds)[:, 2].min()))
                if canvas.arm_bounds
                else 0.0
            )
            ground = ground_grid(np.array([target[0], target[1], floor]), radius)
            out.send({"type": "set_object", "path": "/Grid", "object": ground.lower()})
        else:
            out.send(set_property("/Grid", "visible", False))
        # Key light above the viewer's shoulder, rim light opposite; the ambient keeps shadows
        # readable. Positions scale with the scene.
        scale = max(radius, 0.3)
        key = target + scale * np.array([2.0 * math.cos(az + 0.6), 2.0 * math.sin(az + 0.6), 2.5])
        rim = target + scale * np.array([-2.0 * math.cos(az), -2.0 * math.sin(az), 1.5])
        for light, position, intensity in (
            ("PointLightNegativeX", key, 0.75),
            ("PointLightPositiveX", rim, 0.35),
        ):
            node = f"/Lights/{light}/<object>"
            out.send(set_property(node, "position", [float(v) for v in position]))
            out.send(set_property(node, "intensity", intensity))
            out.send(set_property(node, "distance", 0.0))
        out.send(set_property("/Lights/AmbientLight/<object>", "intensity", 0.45))
        out.send(set_property("/Lights/FillLight/<object>", "intensity", 0.25))
        # three.js draws an attenuated point size s as s·tan(fov/2) at the distance it is seen
        # from: divide the world size by it so that a voxel is one cell wide on screen.
        for material, world_size in canvas.point_materials:
            material["size"] = world_size / math.tan(math.radians(fov) / 2)
        commands = out.commands + canvas.recorder.commands
        camera = "/Cameras/default/rotated/<object>"
        eye = target + offset  # the camera node is y-up: (x, y, z) is (x, z, −y) there
        for key, value in (
            ("position", [float(eye[0]), float(eye[2]), float(-eye[1])]),
            ("fov", fov),
            ("near", float(max(distance - 4 * radius, distance / 200))),
            ("far", float(distance + 20 * radius)),
        ):
            commands.append(set_property(camera, key, value).lower())
        if not live:
            commands.append(camera_command(target, eye, fov, distance, radius))
        if canvas.animation is not None:
            commands.append(
                {
                    "type": "set_animation",
                    "animations": canvas.animation.lower(),
                    "options": {"play": True, "repetitions": math.inf if canvas.loop else 1},
                    "path": "",
                }
            )
        return commands

    def html(self, *, compress: bool = True) -> str:
        """The self-contained page (see :func:`manip.render.scene.recording.scene_html`)."""
        return scene_html(
            self.commands(),
            title=f"{self.title}: 3-D scene",
            info_html=self.info_html(),
            compress=compress,
        )

    def save(self, path: str | Path, *, compress: bool = True, force: bool = True) -> Path:
        """Write the scene as one HTML file that opens from disk, offline.

        The file is written to a temporary sibling and renamed into place
        (:func:`manip.safety.write_text`): an interrupted run leaves no half file.

        Args:
            path: The ``.html`` file.
            compress: Gzip the embedded command stream (see :mod:`manip.render.scene.recording`).
            force: Replace an existing file (the CLI passes ``--force``).

        Returns:
            The path written.

        Raises:
            InvalidInput: the folder does not exist.
            OutputExists: the path is a folder, or an existing file without ``force``.
            OutputError: the file cannot be written.
        """
        return write_text(path, self.html(compress=compress), force=force)

    def show(self, visualizer: Any = None, *, zmq_url: str | None = None) -> Any:
        """Send the scene to a live MeshCat viewer.

        The viewer receives the same commands as the page, except the camera aim (see
        :meth:`commands`): it orbits about the base origin rather than the scene's centre.

        Args:
            visualizer: A ``meshcat.Visualizer`` (or anything with ``window.send``); by default
                one is created, which starts MeshCat's server (its URL is printed by meshcat),
                or connects to ``zmq_url``.
            zmq_url: Address of a running MeshCat server.

        Returns:
            The visualizer.
        """
        if visualizer is None:
            import meshcat

            visualizer = meshcat.Visualizer(zmq_url=zmq_url)
        window = getattr(visualizer, "window", visualizer)
        for command in self.commands(live=True):
            window.send(Lowered(command))
        return visualizer

    def info_html(self) -> str:
        """The overlay: the title, one line per thing drawn, the colour scales and a hint."""
        parts = [f"<summary>{html.escape(self.title)}</summary>"]
        if self.items:
            parts.append(
                "<ul>" + "".join(f"<li>{html.escape(i)}</li>" for i in self.items) + "</ul>"
            )
        for legend in self.legends:
            gradient = ", ".join(legend.stops)
            parts.append(
                f"<div>{html.escape(legend.title)}</div>"
                f'<div class="bar" style="background: linear-gradient(to right, {gradient})">'
                f'</div><div class="ticks"><span>{legend.vmin:.3g}</span>'
                f"<span>{0.5 * (legend.vmin + legend.vmax):.3g}</span>"
                f"<span>{legend.vmax:.3g}</span></div>"
            )
        parts.append(
            '<div class="hint">drag: orbit · right-drag: pan · wheel: zoom · '
            "controls (top right): visibility, animation</div>"
        )
        return "".join(parts)


def camera_command(
    target: FloatArray, eye: FloatArray, fov: float, distance: float, radius: float
) -> dict[str, Any]:
    """A ``set_control`` command that aims the camera and adds a "reset camera" button.

    MeshCat 0.3's orbit controls always look at the world origin: moving ``/Cameras/default``
    (what its README suggests) moves the eye but not the point looked at. The viewer evaluates
    a control's callback when the control is created, with the viewer as ``this``; this one sets
    the orbit target and the eye (three.js coordinates are y-up: (x, y, z) is (x, z, −y)
    there), runs once, and stays as the button's action.
    """

    def three(p: FloatArray) -> str:
        return f"{float(p[0])!r}, {float(p[2])!r}, {float(-p[1])!r}"

    near = max(distance - 4 * radius, distance / 200)
    far = distance + 20 * radius
    body = (
        f"this.controls.target.set({three(target)}); "
        f"this.camera.position.set({three(eye)}); "
        f"this.camera.fov = {float(fov)!r}; this.camera.near = {float(near)!r}; "
        f"this.camera.far = {float(far)!r}; this.camera.updateProjectionMatrix(); "
        "this.controls.update(); this.set_dirty();"
    )
    return {
        "type": "set_control",
        "path": "",
        "name": "reset camera",
        "callback": f"(f => (f(), f))(() => {{ {body} }})",
    }


def ground_grid(centre: FloatArray, radius: float) -> geo.Part:
    """Grid lines in the horizontal plane through ``centre``, spaced by a round length."""
    raw = max(radius, 0.05) / 4
    exponent = math.floor(math.log10(raw))
    step = min((m * 10.0**exponent for m in (1, 2, 2.5, 5, 10)), key=lambda v: abs(v - raw))
    half = step * math.ceil(2.5 * radius / step)
    cx, cy = (round(float(c) / step) * step for c in centre[:2])
    z = float(centre[2])
    ticks = np.arange(-half, half + step / 2, step)
    segments = []
    for v in ticks:
        segments += [[cx + v, cy - half, z], [cx + v, cy + half, z]]
        segments += [[cx - half, cy + v, z], [cx + half, cy + v, z]]
    return geo.Part(
        geo.BufferGeometry(np.array(segments)),
        geo.mg.LineBasicMaterial(color=0x8A93A0, transparent=True, opacity=0.7),
        kind="LineSegments",
    )


__all__ = ["PageOutput", "camera_command", "ground_grid"]
