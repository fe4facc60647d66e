"""The analysis of one configuration: measures, rank, lost directions, null motions and kinds.

:func:`analyse` takes the task Jacobian at q (:mod:`~manip.singularity.tasks`), its singular
values (:mod:`~manip.singularity.measures`) and, when it has lost rank, the kind of singularity
(:mod:`~manip.singularity.classification`), and returns a frozen :class:`Singularity` with
``to_dict()`` (the ``manip singularity --json`` shape).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from manip.kinematics.jacobians import TASK_ROWS, jacobian
from manip.model.robot import Robot
from manip.singularity.classification import KIND_TOL, boundary_or_interior, wrist_factors
from manip.singularity.measures import SINGULAR_TOL, Measures, measures_of
from manip.singularity.tasks import resolve_task, task_parts
from manip.validate import positive

__all__ = ["Singularity", "analyse"]


@dataclass(frozen=True)
class Singularity:
    """Everything about one configuration's (near-)singularity in one task space.

    Attributes:
        robot: Robot name.
        frame: Frame analysed.
        q: The configuration.
        task: Task space name.
        measures: :class:`Measures` of the task Jacobian.
        translation: Measures of the positional rows of the task (``None`` if it has none).
        rotation: Measures of the orientation rows (``None`` if none).
        singular: Whether the task Jacobian has lost rank (``sigma_min < tol``).
        kinds: ``boundary`` or ``interior`` when singular, plus named kinds (``wrist``,
            ``elbow``, ``shoulder``) whose factor is below ``kind_tol``.
        factors: Signed distances to the named singularities (empty without a spherical wrist).
        lost_directions: Unit task-space directions the tip cannot move along (columns of U for
            the vanishing singular values, plus the ``m − n`` a short Jacobian never reaches),
            as lists in task coordinates.
        null_motions: Unit joint-velocity directions that move the frame not at all in the
            task (a basis of the null space).
        tol: The rank tolerance used.
    """

    robot: str
    frame: str
    q: list[float]
    task: str
    measures: Measures
    translation: Measures | None
    rotation: Measures | None
    singular: bool
    kinds: list[str]
    factors: dict[str, float]
    lost_directions: list[list[float]]
    null_motions: list[list[float]]
    tol: float

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict (the ``manip singularity --json`` shape, flattened measures)."""
        out = asdict(self)
        m = out.pop("measures")
        out.update(m)
        return out


def analyse(
    robot: Robot,
    q: ArrayLike,
    *,
    task: str | None = None,
    frame: str | None = None,
    tol: float = SINGULAR_TOL,
    kind_tol: float = KIND_TOL,
) -> Singularity:
    """Measures, rank, lost directions, null motions and the kind of singularity at q.

    Args:
        robot: The robot.
        q: Configuration.
        task: Task space (default :func:`~manip.singularity.tasks.default_task`).
        frame: Frame name; the tool frame by default.
        tol: Rank tolerance on singular values.
        kind_tol: Threshold on the named kinds' factors [m] / [-].

    Returns:
        The :class:`Singularity` report.
    """
    tol, kind_tol = positive(tol, "tol"), positive(kind_tol, "kind_tol")
    task = resolve_task(robot, task, frame)
    frame_name = frame or robot.tool_frame
    q = robot.check_q(q, limits="ignore")
    J_full = jacobian(robot, q, frame)
    rows = list(TASK_ROWS[task])
    J = J_full[rows]
    m, n = J.shape
    U, s, Vt = np.linalg.svd(J)
    measures = measures_of(J, tol)
    lin, ang = task_parts(task)
    translation = measures_of(J_full[list(lin)], tol) if lin else None
    rotation = measures_of(J_full[list(ang)], tol) if ang else None
    k = min(m, n)
    lost = [U[:, i] for i in range(k) if s[i] < tol] + [U[:, i] for i in range(k, m)]
    null = [Vt[i] for i in range(k) if s[i] < tol] + [Vt[i] for i in range(k, n)]
    singular = measures.rank < m
    kinds: list[str] = []
    factors = wrist_factors(robot, q)
    if singular:
        kinds.append(boundary_or_interior(robot, q, frame, lin, tol))
        kinds += [name for name, value in factors.items() if abs(value) < kind_tol]
    return Singularity(
        robot=robot.name,
        frame=frame_name,
        q=[float(v) for v in q],
        task=task,
        measures=measures,
        translation=translation,
        rotation=rotation,
        singular=singular,
        kinds=kinds,
        factors=factors,
        lost_directions=[[float(v) for v in u] for u in lost],
        null_motions=[[float(v) for v in u] for u in null],
        tol=tol,
    )
