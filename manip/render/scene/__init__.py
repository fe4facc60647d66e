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

A ``puma560`` scene with 100 000 workspace points is a 2.6 MB file; ``erd:panda`` with its
meshes (10.5 MB of COLLADA, read into 6.9 MB of triangle buffers, gzip-compressed in the page)
is 4.0 MB.

The :class:`Scene` is cut by concept: :mod:`~manip.render.scene.canvas` (the recorded commands
and the drawing state), :mod:`~manip.render.scene.arms`, :mod:`~manip.render.scene.points`,
:mod:`~manip.render.scene.singularity`, :mod:`~manip.render.scene.animation`,
:mod:`~manip.render.scene.obstacles` (what a :class:`~manip.model.collision.CollisionWorld`
holds, drawn) and :mod:`~manip.render.scene.page` (camera and output); meshes and primitives
are lowered by :mod:`~manip.render.scene.geometry` and :mod:`~manip.render.scene.collada`, the
page written by :mod:`~manip.render.scene.recording`.

The command line: ``manip scene ROBOT [--q Q…] [--deg] [--workspace N] [--ellipsoids]
[--trajectory FILE] -o FILE.html`` (:mod:`manip.cli.scene`).
"""

from __future__ import annotations

from typing import Any

from manip.render.scene.options import COLOR_BY, CUTS, DRAWABLE_TASKS

#: Loaded on first use: meshcat (and its IPython and zmq imports) costs ≈ 0.4 s, which the
#: command line's parser, building every subcommand, should not pay.
_LAZY = {
    "Legend": "canvas",
    "Scene": "scene",
    "load_trajectory_file": "animation",
    "trajectory_samples": "animation",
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
