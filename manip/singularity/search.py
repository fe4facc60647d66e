"""Nearest-singularity search: the closest singular configuration in joint space (SLSQP).

:func:`nearest_singularity` minimises the joint-space distance to a start configuration subject
to the task Jacobian's determinant (square task) or smallest singular value vanishing, from the
start and from perturbed restarts, inside the joint limits; the configuration found is analysed
by :func:`~manip.singularity.analysis.analyse`. It is a local search: "nearest found".
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from manip.kinematics.jacobians import TASK_ROWS, jacobian
from manip.model.robot import Robot
from manip.safety import require_count
from manip.singularity.analysis import Singularity, analyse
from manip.singularity.measures import SINGULAR_TOL, measures_of
from manip.singularity.tasks import resolve_task
from manip.spatial import FloatArray
from manip.validate import integer, positive

__all__ = ["NEAREST_ITERATIONS", "NearestSingularity", "nearest_singularity"]

#: SLSQP iterations per start of :func:`nearest_singularity`.
NEAREST_ITERATIONS = 200


@dataclass(frozen=True)
class NearestSingularity:
    """The nearest singular configuration found from a start configuration.

    Attributes:
        q_start: Where the search started.
        q: The singular configuration found (inside the joint limits).
        distance: ``‖q − q_start‖`` [rad] / [m] (mixed units for mixed joints).
        report: :func:`analyse` at ``q``.
        success: Whether ``q`` is singular to ``tol``.
    """

    q_start: list[float]
    q: list[float]
    distance: float
    report: Singularity
    success: bool


def nearest_singularity(
    robot: Robot,
    q: ArrayLike,
    *,
    task: str | None = None,
    frame: str | None = None,
    tol: float = SINGULAR_TOL,
    restarts: int = 8,
    seed: int = 0,
) -> NearestSingularity:
    """Search the singular configuration closest (in joint space) to q.

    Minimises ``‖q' − q‖²`` subject to ``det J_task(q') = 0`` (square task) or
    ``σ_min(J_task(q')) = 0`` with SLSQP inside the joint limits, from q and from ``restarts``
    perturbed starts; the closest singular result wins. It is a local search: "nearest found".

    Raises:
        InvalidInput: bad ``q``, task, ``tol``, ``restarts`` or ``seed``.
        ResourceLimitExceeded: the Jacobian evaluations of the searches (``(restarts + 1) ×``
            :data:`NEAREST_ITERATIONS` ``× (nv + 2)``: SLSQP differentiates the constraint
            numerically) over the sample limit.
    """
    from scipy.optimize import minimize

    task = resolve_task(robot, task, frame)
    tol = positive(tol, "tol")
    restarts = integer(restarts, "restarts", minimum=0)
    seed = integer(seed, "seed", minimum=0)
    require_count(
        (restarts + 1.0) * NEAREST_ITERATIONS * (robot.nv + 2),
        f"Jacobian evaluations ({restarts:,} restarts of the nearest-singularity search)",
    )
    q0 = robot.check_q(q, limits="ignore")
    rows = list(TASK_ROWS[task])
    square = len(rows) == robot.nv
    lower = np.where(np.isfinite(robot.lower), robot.lower, -1e3)
    upper = np.where(np.isfinite(robot.upper), robot.upper, 1e3)
    scale = max(float(np.linalg.svd(jacobian(robot, q0, frame)[rows], compute_uv=False)[0]), 1e-9)

    def g(x: FloatArray) -> float:
        J = jacobian(robot, x, frame)[rows]
        if square:
            return float(np.linalg.det(J)) / scale ** len(rows)
        return float(np.linalg.svd(J, compute_uv=False)[-1]) / scale

    rng = np.random.default_rng(seed)
    starts = [np.clip(q0, lower, upper)]
    for _ in range(restarts):
        starts.append(np.clip(q0 + rng.normal(scale=0.3, size=q0.size), lower, upper))
    best: tuple[float, FloatArray] | None = None
    for x0 in starts:
        res = minimize(
            lambda x: float(np.sum((x - q0) ** 2)),
            x0,
            jac=lambda x: 2 * (x - q0),
            method="SLSQP",
            bounds=list(zip(lower, upper)),
            constraints=[{"type": "eq", "fun": g}],
            options={"ftol": 1e-14, "maxiter": NEAREST_ITERATIONS},
        )
        x = np.clip(res.x, lower, upper)
        if measures_of(jacobian(robot, x, frame)[rows], tol).rank < len(rows):
            d = float(np.linalg.norm(x - q0))
            if best is None or d < best[0]:
                best = (d, x)
    if best is None:
        x = starts[0]
        return NearestSingularity(
            [float(v) for v in q0],
            [float(v) for v in x],
            0.0,
            analyse(robot, x, task=task, frame=frame, tol=tol),
            False,
        )
    d, x = best
    return NearestSingularity(
        [float(v) for v in q0],
        [float(v) for v in x],
        d,
        analyse(robot, x, task=task, frame=frame, tol=tol),
        True,
    )
