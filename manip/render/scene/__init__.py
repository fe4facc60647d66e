"""MeshCat scenes: self-contained 3-D pages of arms, workspaces, singularities and motions.

::

    import manip
    from manip.render.scene import Scene
    from manip.workspace import compute_workspace

    robot = manip.load("puma560")
    q = robot.configuration("qn")
    (Scene(robot)
        .add_configuration(q)
        .add_workspace(compute_workspace(robot, samples=200_000))
        .add_ellipsoids(q)
        .save("puma560.html"))

A :class:`Scene` records MeshCat commands in-process (no MeshCat server is started to export)
and :meth:`Scene.save` writes them, with the viewer the ``meshcat`` package ships, into one HTML
file that opens from disk with no server and no network. :meth:`Scene.show` sends the same
commands to a live MeshCat viewer instead.

Measured (2 cores, headless Chromium with software WebGL): ``puma560`` with 100 000 workspace
points is a 2.6 MB file, written in 0.2 s and drawn ≈ 1.3 s after the page opens; ``erd:panda``
with its meshes (10.5 MB of COLLADA, read into 6.9 MB of triangle buffers, gzip-compressed in
the page) is 4.0 MB, written in 0.6 s and drawn after ≈ 1.2 s.

The command line: ``manip scene ROBOT [--q Q…] [--deg] [--workspace N] [--ellipsoids]
[--trajectory FILE] -o FILE.html`` (:mod:`manip.cli.scene`).
"""

from __future__ import annotations

from typing import Any

from manip.render.scene.options import COLOR_BY, CUTS, DRAWABLE_TASKS

#: Loaded on first use: meshcat (and its IPython and zmq imports) costs ≈ 0.4 s, which the
#: command line's parser, building every subcommand, should not pay.
_LAZY = {
    "Legend": "scene",
    "Scene": "scene",
    "load_trajectory_file": "scene",
    "trajectory_samples": "scene",
    "Recorder": "recording",
    "read_scene_commands": "recording",
    "scene_html": "recording",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        from importlib import import_module

        value = getattr(import_module(f"{__name__}.{_LAZY[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = [
    "COLOR_BY",
    "CUTS",
    "DRAWABLE_TASKS",
    "Legend",
    "Recorder",
    "Scene",
    "load_trajectory_file",
    "read_scene_commands",
    "scene_html",
    "trajectory_samples",
]
