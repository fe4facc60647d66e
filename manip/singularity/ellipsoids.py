"""Manipulability ellipsoids: the task velocities and forces one unit of joint effort gives.

The velocity ellipsoid maps the unit ball of joint velocities ``‖q̇‖ ≤ 1`` through the task
Jacobian (semi-axes σ_i along the left singular vectors); the force ellipsoid maps unit torques
``‖τ‖ ≤ 1`` to tip forces through ``Jᵀ`` (semi-axes 1/σ_i, infinite along lost directions).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from manip.kinematics.jacobians import TASK_ROWS, jacobian
from manip.model.robot import Robot
from manip.singularity.measures import SINGULAR_TOL
from manip.singularity.tasks import resolve_task
from manip.spatial import FloatArray
from manip.validate import positive

__all__ = ["Ellipsoid", "ellipsoids"]


@dataclass(frozen=True)
class Ellipsoid:
    """A manipulability ellipsoid in task space.

    Attributes:
        kind: ``"velocity"`` (task velocities from unit joint velocities ``‖q̇‖ ≤ 1``: radii σ_i)
            or ``"force"`` (task forces from unit torques ``‖τ‖ ≤ 1``: radii 1/σ_i, ``inf`` along
            lost directions).
        task: Task space.
        axes: Unit principal axes, as columns (task coordinates).
        radii: Semi-axis lengths, one per column of ``axes``.
    """

    kind: str
    task: str
    axes: FloatArray
    radii: FloatArray


def ellipsoids(
    robot: Robot,
    q: ArrayLike,
    *,
    task: str | None = None,
    frame: str | None = None,
    tol: float = SINGULAR_TOL,
) -> tuple[Ellipsoid, Ellipsoid]:
    """Velocity and force manipulability ellipsoids ``(velocity, force)`` at q.

    A singular value below ``tol`` gives an infinite force radius (the structure holds any
    force along that direction)."""
    tol = positive(tol, "tol")
    task = resolve_task(robot, task, frame)
    J = jacobian(robot, q, frame)[list(TASK_ROWS[task])]
    U, s, _ = np.linalg.svd(J)
    radii = np.zeros(J.shape[0])
    radii[: s.size] = s
    with np.errstate(divide="ignore"):
        force = np.where(radii >= tol, 1.0 / np.where(radii >= tol, radii, 1.0), np.inf)
    return Ellipsoid("velocity", task, U, radii), Ellipsoid("force", task, U, force)
