"""Names and defaults of scenes (light: the command line's parser imports them)."""

from __future__ import annotations

#: Frame rate [1/s] of the animation clips (keyframes may fall between frames).
CLIP_FPS = 30.0

#: Colours (RGBA in [0, 1]).
SINGULAR_COLOR = (0.86, 0.18, 0.16, 1.0)
ELLIPSOID_COLOR = (0.12, 0.55, 0.85, 1.0)
PATH_COLOR = (0.85, 0.1, 0.55, 1.0)
OBSTACLE_COLOR = (0.82, 0.4, 0.22, 1.0)

#: The tasks whose ellipsoids can be drawn in 3-D (their rows are of one kind, ≤ 3 of them).
DRAWABLE_TASKS = ("position", "orientation", "planar-position")

#: Half-spaces :meth:`Scene.add_workspace` can leave out (``"x+"``: the points with x > 0).
CUTS = ("x+", "x-", "y+", "y-", "z+", "z-")

#: What a workspace can be coloured by: per-sample manipulability or a per-cell map.
COLOR_BY = (
    "manipulability",
    "manipulability_mean",
    "manipulability_max",
    "reachability",
    "margin",
    "count",
    "none",
)
