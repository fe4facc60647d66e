"""Singularity maps: the measures over a grid of two joints, with the singular set located.

:func:`singularity_map` evaluates :func:`~manip.singularity.measures.batch_measures` on an
``nx × ny`` grid of two joints (the others held fixed) and locates the singular set on it: for a
square task Jacobian the curves ``det J = 0`` (marching squares on the grid, every vertex then
bisected on its grid edge to ``bisection_tol``), otherwise the isolated minima of σ_min refined
by Nelder–Mead. The :class:`SingularityMap` it returns draws nothing: the figure is
:func:`manip.render.figures.singularity_map_figure`.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.kinematics.jacobians import TASK_ROWS, poses_and_jacobians
from manip.model.robot import Robot
from manip.safety import quote, require_count, require_memory
from manip.safety.output import write_text
from manip.singularity.measures import SINGULAR_TOL, batch_measures, measure_bytes
from manip.singularity.tasks import resolve_task
from manip.spatial import FloatArray
from manip.validate import grid_shape, integer, pair, positive, real_array, require_json

__all__ = ["SingularityMap", "singularity_map"]


@dataclass
class SingularityMap:
    """Measures over a grid of two joints, with the singular set located exactly.

    Attributes:
        robot: Robot name.
        frame: Frame analysed.
        task: Task space.
        joints: The two joint indices (0-based, in configuration order) on the axes.
        joint_names: Their names.
        q_fixed: The configuration the other joints are held at.
        x: Grid values of the first joint (length ``nx``) [rad] / [m].
        y: Grid values of the second joint (length ``ny``).
        values: Measure name → ``(ny, nx)`` array (row k is ``y[k]``).
        curves: The singular set as polylines, each ``(K, 2)`` of ``(x, y)`` points located by
            bisection of ``det J`` to ``bisection_tol`` (square task Jacobians).
        points: Isolated singular configurations ``(x, y)`` of a non-square task, located by
            minimising ``σ_min`` from the grid's local minima.
        everywhere_singular: The fixed joints make the arm singular on the whole map (e.g. the
            PUMA with θ5 = 0): there is no singular set to trace.
        bisection_tol: Interval width the crossings are bisected to [rad] / [m].
        tol: Rank tolerance.
    """

    robot: str
    frame: str
    task: str
    joints: tuple[int, int]
    joint_names: tuple[str, str]
    q_fixed: FloatArray
    x: FloatArray
    y: FloatArray
    values: dict[str, FloatArray]
    curves: list[FloatArray] = field(default_factory=list)
    points: list[FloatArray] = field(default_factory=list)
    bisection_tol: float = 1e-12
    tol: float = SINGULAR_TOL
    everywhere_singular: bool = False

    def to_dict(self, include_values: bool = True) -> dict[str, Any]:
        """JSON-ready dict (arrays as nested lists).

        Raises:
            ResourceLimitExceeded: with ``include_values``, when the lists of the maps (≈ 152
                bytes per number on their way to JSON) exceed the memory limit.
        """
        if include_values:
            size = sum(v.size for v in self.values.values())
            require_json(size, f"the {len(self.values)} maps of {self.x.size}×{self.y.size} points")
        out: dict[str, Any] = {
            "robot": self.robot,
            "frame": self.frame,
            "task": self.task,
            "joints": list(self.joints),
            "joint_names": list(self.joint_names),
            "q_fixed": self.q_fixed.tolist(),
            "x": self.x.tolist(),
            "y": self.y.tolist(),
            "curves": [c.tolist() for c in self.curves],
            "points": [p.tolist() for p in self.points],
            "bisection_tol": self.bisection_tol,
            "tol": self.tol,
            "everywhere_singular": self.everywhere_singular,
        }
        if include_values:
            out["values"] = {k: v.tolist() for k, v in self.values.items()}
        return out

    def save_json(self, path: str | Path, *, force: bool = False) -> Path:
        """Write :meth:`to_dict` as JSON, atomically (:func:`manip.safety.output.write_text`).

        Args:
            path: The file to write.
            force: Replace an existing file; without it an existing file is refused.

        Returns:
            The path written.

        Raises:
            OutputExists: the file exists and ``force`` is false.
            OutputError: the file cannot be written.
            ResourceLimitExceeded: the JSON of the maps over the memory limit (:meth:`to_dict`).
        """
        text = json.dumps(self.to_dict(), allow_nan=False) + "\n"
        return write_text(path, text, force=force)


def _grid_range(robot: Robot, joint: int, span: tuple[float, float] | None) -> tuple[float, float]:
    if span is not None:
        lo, hi = _span(span, joint)
        if not lo < hi:
            raise InvalidInput(f"range of joint {joint + 1} must be finite with lower < upper")
        return lo, hi
    lo, hi = float(robot.lower[joint]), float(robot.upper[joint])
    kind = robot.joint_types()[joint]
    if kind == "revolute":
        lo, hi = max(lo, -math.pi), min(hi, math.pi)
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise InvalidInput(f"joint {joint + 1} has no finite limits: give a range")
    return lo, hi


def _span(span: Any, joint: int) -> tuple[float, float]:
    """``(lower, upper)`` of a range given for a map axis: two finite numbers."""
    values = real_array(span, f"range of joint {joint + 1}", finite=False).reshape(-1)
    if values.size != 2 or not np.all(np.isfinite(values)):
        raise InvalidInput(
            f"range of joint {joint + 1} must be finite with lower < upper, got {quote(span)}"
        )
    return float(values[0]), float(values[1])


def singularity_map(
    robot: Robot,
    joints: tuple[int, int],
    *,
    resolution: int | tuple[int, int] = 200,
    q_fixed: ArrayLike | None = None,
    ranges: tuple[tuple[float, float] | None, tuple[float, float] | None] = (None, None),
    task: str | None = None,
    frame: str | None = None,
    tol: float = SINGULAR_TOL,
    bisection_tol: float = 1e-12,
) -> SingularityMap:
    """Measures over a grid of two joints and the singular set on it.

    Args:
        robot: The robot (joints with one coordinate each).
        joints: Two distinct joint indices, 0-based (``(1, 2)`` = θ2 and θ3).
        resolution: Grid points per axis (one number or ``(nx, ny)``), ≥ 3.
        q_fixed: Configuration of the other joints (default: ``zero`` clipped into the limits).
        ranges: ``(lower, upper)`` per axis; default the joint limits, revolute ones clipped
            to [−π, π].
        task: Task space (default :func:`~manip.singularity.tasks.default_task`).
        frame: Frame name; the tool frame by default.
        tol: Rank tolerance (for the isolated points of non-square tasks).
        bisection_tol: Width to which each crossing of ``det J = 0`` is bisected.

    Returns:
        The :class:`SingularityMap`.

    Raises:
        InvalidInput: bad joints, resolution, ranges, task, tolerances or ``q_fixed``.
        ResourceLimitExceeded: more grid points than the sample limit, or arrays
            (:func:`~manip.singularity.measures.measure_bytes` of the grid, 16 bytes per point
            more for the grids of the two joints) over the memory limit.
    """
    if robot.nq != robot.nv:
        raise InvalidInput("singularity maps need joints with one coordinate each")
    task = resolve_task(robot, task, frame)
    i, j = _joint_pair(robot, joints)
    nx, ny = grid_shape(resolution, "resolution", minimum=3)
    tol, bisection_tol = positive(tol, "tol"), positive(bisection_tol, "bisection_tol")
    _check_map(robot, nx, ny)
    if q_fixed is None:
        q_fixed = np.clip(np.zeros(robot.nq), robot.lower, robot.upper)
    q_fixed = robot.check_q(q_fixed, limits="ignore")
    rx, ry = (None, None) if ranges is None else pair(ranges, "ranges (x range, y range)")
    (x0, x1), (y0, y1) = _grid_range(robot, i, rx), _grid_range(robot, j, ry)
    x, y = np.linspace(x0, x1, nx), np.linspace(y0, y1, ny)
    X, Y = np.meshgrid(x, y)  # (ny, nx)
    Q = np.repeat(q_fixed[None, :], nx * ny, axis=0)
    Q[:, i], Q[:, j] = X.ravel(), Y.ravel()
    values = {
        k: v.reshape(ny, nx) for k, v in batch_measures(robot, Q, task=task, frame=frame).items()
    }
    result = SingularityMap(
        robot=robot.name,
        frame=frame or robot.tool_frame,
        task=task,
        joints=(i, j),
        joint_names=(robot.joint_names[i], robot.joint_names[j]),
        q_fixed=q_fixed,
        x=x,
        y=y,
        values=values,
        bisection_tol=bisection_tol,
        tol=tol,
    )
    if "det" in values:
        result.curves = _zero_curves(robot, result, bisection_tol)
    else:
        result.points = _minimum_points(robot, result, tol)
    return result


def _joint_pair(robot: Robot, joints: Any) -> tuple[int, int]:
    """Two different joint indices (0-based) of the robot, or :class:`InvalidInput`."""
    try:
        i, j = (integer(v, "joint index", minimum=0) for v in joints)
    except (TypeError, ValueError, InvalidInput):
        raise InvalidInput(f"joints must be two joint indices, got {quote(joints)}") from None
    if i == j or not (i < robot.nv and j < robot.nv):
        raise InvalidInput(
            f"joints must be two different indices in 0…{robot.nv - 1} (1…{robot.nv} on the "
            f"command line), got {quote(joints)}"
        )
    return i, j


def _check_map(robot: Robot, nx: int, ny: int) -> None:
    """Refuse a map of ``nx × ny`` points over the sample limit (each is a pose, a Jacobian and
    an SVD) or the memory limit."""
    points = float(nx) * float(ny)
    what = f"a {nx:,}×{ny:,} singularity map"
    require_count(points, f"grid points ({what})")
    require_memory(measure_bytes(points, robot) + 16 * points, what)


# ---------------------------------------------------------------------- the singular set
def _grid_configurations(smap: SingularityMap, xy: FloatArray) -> FloatArray:
    Q = np.repeat(smap.q_fixed[None, :], len(xy), axis=0)
    Q[:, smap.joints[0]], Q[:, smap.joints[1]] = xy[:, 0], xy[:, 1]
    return Q


def _det_at(robot: Robot, smap: SingularityMap, xy: FloatArray) -> FloatArray:
    """``det J_task`` at map points ``xy`` (``(K, 2)``), one batch evaluation."""
    _, J = poses_and_jacobians(robot, _grid_configurations(smap, xy), smap.frame)
    return np.linalg.det(J[:, list(TASK_ROWS[smap.task])])


def _sigma_min_at(robot: Robot, smap: SingularityMap, xy: FloatArray) -> FloatArray:
    Q = _grid_configurations(smap, xy)
    return batch_measures(robot, Q, task=smap.task, frame=smap.frame)["sigma_min"]


def _bisect(
    robot: Robot, smap: SingularityMap, a: FloatArray, b: FloatArray, tol: float, floor: float
) -> FloatArray:
    """Vectorised bisection of det J along segments a→b whose ends have opposite signs (or 0);
    at the ends ``|det| ≤ floor`` counts as 0, as on the grid."""
    if len(a) == 0:
        return a.copy()

    def det(xy: FloatArray) -> FloatArray:
        d = _det_at(robot, smap, xy)
        return np.where(np.abs(d) <= floor, 0.0, d)

    fa, fb = det(a), det(b)  # ends at the noise floor are the roots themselves
    a, b = a.copy(), b.copy()
    at_a, at_b = fa == 0, (fb == 0) & (fa != 0)
    width = float(np.linalg.norm(b - a, axis=1).max())
    steps = min(80.0, float(np.ceil(np.log2(max(width, tol) / tol))) + 1)  # (a tiny tol: ∞)
    for _ in range(int(steps)):
        mid = 0.5 * (a + b)
        fm = _det_at(robot, smap, mid)  # inside, the sign alone decides (to rounding)
        left = (np.sign(fm) == np.sign(fa)) & (fa != 0)
        a = np.where(left[:, None], mid, a)
        fa = np.where(left, fm, fa)
        b = np.where(left[:, None], b, mid)
    root = 0.5 * (a + b)
    root[at_a] = a[at_a]
    root[at_b] = b[at_b]
    return root


def _zero_curves(robot: Robot, smap: SingularityMap, tol: float) -> list[FloatArray]:
    """Polylines of det J = 0: marching squares (contourpy) on the grid, every vertex then
    bisected on its grid edge, plus grid lines along which det vanishes at every node (e.g.
    θ2 = ±π on the map's edge). |det J| below 1e-14 of its natural scale counts as exactly 0."""
    import contourpy

    x, y = smap.x, smap.y
    D = smap.values["det"]
    m = len(TASK_ROWS[smap.task])
    natural = float(smap.values["sigma_max"].max()) ** m
    floor = 1e-14 * max(float(np.abs(D).max()), natural)
    if np.all(smap.values["sigma_min"] < smap.tol) or np.all(np.abs(D) <= floor):
        smap.everywhere_singular = True
        return []
    D0 = np.where(np.abs(D) <= floor, 0.0, D)
    gen = contourpy.contour_generator(x, y, D0, line_type=contourpy.LineType.Separate)
    lines = [np.asarray(seg, dtype=float) for seg in gen.lines(0.0) if len(seg) >= 2]
    dx, dy = x[1] - x[0], y[1] - y[0]
    starts, ends, sizes = [], [], []
    for line in lines:
        # Each vertex lies on a grid edge: vertical (x on the grid) or horizontal (y on it).
        ix = np.clip(np.round((line[:, 0] - x[0]) / dx).astype(int), 0, len(x) - 1)
        iy = np.clip(np.round((line[:, 1] - y[0]) / dy).astype(int), 0, len(y) - 1)
        kx = np.clip(np.floor((line[:, 0] - x[0]) / dx).astype(int), 0, len(x) - 2)
        ky = np.clip(np.floor((line[:, 1] - y[0]) / dy).astype(int), 0, len(y) - 2)
        on_x = np.abs(line[:, 0] - x[ix]) <= 1e-9 * abs(dx)
        a, b = line.copy(), line.copy()
        a[on_x, 0] = b[on_x, 0] = x[ix[on_x]]
        a[on_x, 1], b[on_x, 1] = y[ky[on_x]], y[ky[on_x] + 1]
        off = ~on_x
        a[off, 1] = b[off, 1] = y[iy[off]]
        a[off, 0], b[off, 0] = x[kx[off]], x[kx[off] + 1]
        starts.append(a)
        ends.append(b)
        sizes.append(len(line))
    curves: list[FloatArray] = []
    if lines:
        roots = _bisect(robot, smap, np.vstack(starts), np.vstack(ends), tol, floor)
        curves = np.split(roots, np.cumsum(sizes)[:-1])
    for k in range(len(y)):  # rows of zeros: y = y[k]
        if np.all(D0[k] == 0.0) and not _covered(curves, 1, y[k]):
            curves.append(np.column_stack([x, np.full_like(x, y[k])]))
    for k in range(len(x)):  # columns of zeros: x = x[k]
        if np.all(D0[:, k] == 0.0) and not _covered(curves, 0, x[k]):
            curves.append(np.column_stack([np.full_like(y, x[k]), y]))
    return curves


def _covered(curves: list[FloatArray], column: int, value: float) -> bool:
    """Whether a curve runs along ``x = value`` (``column`` 0) or ``y = value`` (1)."""
    for c in curves:
        if np.all(np.abs(c[:, column] - value) < 1e-9):
            return True
    return False


def _minimum_points(robot: Robot, smap: SingularityMap, tol: float) -> list[FloatArray]:
    """Local minima of σ_min on the grid, refined by Nelder–Mead; kept if σ_min < tol."""
    from scipy.optimize import minimize

    S = smap.values["sigma_min"]
    ny, nx = S.shape
    points: list[FloatArray] = []
    threshold = max(tol, 0.05 * float(S.max()))
    for r in range(1, ny - 1):
        for c in range(1, nx - 1):
            v = S[r, c]
            if v > threshold or v > S[r - 1 : r + 2, c - 1 : c + 2].min():
                continue
            res = minimize(
                lambda xy: float(_sigma_min_at(robot, smap, np.asarray(xy)[None, :])[0]),
                [smap.x[c], smap.y[r]],
                method="Nelder-Mead",
                options={"xatol": 1e-10, "fatol": 1e-14, "maxiter": 400},
            )
            if res.fun < tol and not any(np.linalg.norm(res.x - p) < 1e-6 for p in points):
                points.append(np.asarray(res.x, dtype=float))
    return points
