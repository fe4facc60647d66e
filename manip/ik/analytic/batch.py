"""Every closed-form solution of N target poses at once, for maps and studies: one call of the
compiled kernel for all the targets (or the numpy form, vectorised over the targets), each
branch in a fixed slot.

Layout: ``q`` has shape ``(N, B, nq)`` and ``valid`` ``(N, B)``, ``B`` the branch slots of the
closed form (8 for Pieper and Stanford arms: ``(i3 · k2 + i2) · 2 + iw`` over joint 3's roots,
θ2's roots and the wrist flip, see :mod:`~manip.ik.analytic.vector_pieper`; 2 for planar arms:
elbow up, elbow down). ``q[i, b]`` is NaN where ``valid[i, b]`` is False: the branch does not
exist for that target, lies outside the limits (``within_limits=True``), fails the check of the
forward kinematics, or repeats an earlier slot. ``q[i][valid[i]]`` is
:func:`~manip.ik.analytic.analytic_solutions` of target ``i``, in the same order.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.ik.analytic.compiled import TARGET_TOL, solve_compiled
from manip.ik.analytic.solve import resolve
from manip.ik.analytic.vector import solve_numpy
from manip.ik.result import check_target
from manip.model.robot import Robot
from manip.safety.budget import require_memory
from manip.spatial import FloatArray
from manip.validate import real_array

__all__ = ["AnalyticBatch", "analytic_solutions_batch", "suspect_targets"]


@dataclass(frozen=True)
class AnalyticBatch:
    """The closed-form solutions of N targets (layout in :mod:`~manip.ik.analytic.batch`).

    Attributes:
        q: Solutions [rad] / [m], shape ``(N, B, nq)``, NaN where not valid.
        valid: Which slots hold a solution, shape ``(N, B)``.
        kind: The closed form (:func:`~manip.ik.analytic.analytic_kind`).
        frame: The target frame.
        within_limits: Whether solutions outside the joint limits were dropped.
        backend: ``"compiled"`` or ``"numpy"``: what computed them.
    """

    q: FloatArray
    valid: np.ndarray
    kind: str
    frame: str
    within_limits: bool
    backend: str

    @property
    def counts(self) -> np.ndarray:
        """Number of solutions of each target, shape ``(N,)``."""
        return np.count_nonzero(self.valid, axis=1)

    @property
    def reachable(self) -> np.ndarray:
        """Whether each target has a solution, shape ``(N,)``."""
        return np.any(self.valid, axis=1)

    def solutions(self, i: int) -> list[FloatArray]:
        """The solutions of target ``i``, as :func:`~manip.ik.analytic.analytic_solutions`
        returns them."""
        return list(self.q[i][self.valid[i]])

    def to_dict(self) -> dict[str, Any]:
        """A JSON-able dict (``q`` with ``None`` for the empty slots)."""
        q = np.where(self.valid[..., None], self.q, 0.0).tolist()
        for i, row in enumerate(self.valid.tolist()):
            for b, ok in enumerate(row):
                if not ok:
                    q[i][b] = None
        return {
            "kind": self.kind,
            "frame": self.frame,
            "within_limits": self.within_limits,
            "backend": self.backend,
            "q": q,
            "valid": self.valid.tolist(),
            "counts": self.counts.tolist(),
        }


def suspect_targets(Ts: FloatArray, tol: float = TARGET_TOL) -> np.ndarray:
    """Indices of the targets (shape ``(N, 4, 4)``) that might fail
    :func:`manip.ik.result.check_target`: the same checks vectorised, with the slightly
    stricter tolerance ``tol``."""
    with np.errstate(invalid="ignore"):
        finite = np.all(np.isfinite(Ts), axis=(1, 2))
        last = np.all(np.abs(Ts[:, 3, :] - [0.0, 0.0, 0.0, 1.0]) <= tol, axis=1)
        R = np.where(finite[:, None, None], Ts[:, :3, :3], 0.0)
        orth = np.all(np.abs(np.swapaxes(R, 1, 2) @ R - np.eye(3)) <= tol, axis=(1, 2))
        det = np.linalg.det(R)
        ok = finite & last & orth & (det >= 0.0) & (np.abs(det - 1.0) <= tol)
    return np.flatnonzero(~ok)


def _check_targets(Ts: FloatArray) -> None:
    for i in suspect_targets(Ts):
        check_target(Ts[i], name=f"Ts[{i}]")  # raises, or accepts a target at the tolerance


def analytic_solutions_batch(
    robot: Robot,
    Ts: ArrayLike,
    *,
    frame: str | None = None,
    within_limits: bool = True,
    backend: str = "auto",
) -> AnalyticBatch:
    """Every closed-form solution of each of N target poses, with no Python loop per target.

    Args:
        robot: A robot whose structure has a closed form
            (:func:`~manip.ik.analytic.supports_analytic`).
        Ts: Target poses ``^B_F T`` of ``frame``, shape ``(N, 4, 4)`` (one ``(4, 4)`` is
            ``N = 1``), translation [m].
        frame: The target frame, fixed to the last link (default: the tool frame).
        within_limits: Drop solutions outside the joint limits.
        backend: ``"auto"``, ``"compiled"`` or ``"numpy"`` (as in
            :func:`~manip.ik.analytic.analytic_solutions`).

    Returns:
        The :class:`AnalyticBatch`: solutions in fixed branch slots and which are valid, each
        checked as :func:`~manip.ik.analytic.analytic_solutions` checks them.

    Raises:
        InvalidInput: ``Ts`` of another shape, a target that is not finite or not a rigid
            transform (named ``Ts[i]``), a robot or frame without a closed form, an unknown
            backend.
        ResourceLimitExceeded: the result would exceed the memory limit.
        FrameNotFound: unknown frame.
        CompilerNotFound, CompilationFailed: ``backend="compiled"`` without a working kernel.
    """
    Ts = real_array(Ts, "Ts", finite=False)
    if Ts.shape == (4, 4):
        Ts = Ts[None]
    if Ts.ndim != 3 or Ts.shape[1:] != (4, 4):
        raise InvalidInput(f"Ts must have shape (N, 4, 4), got {Ts.shape}")
    Ts = np.ascontiguousarray(Ts)
    plan, bound = resolve(robot, frame, backend)
    n = Ts.shape[0]
    # The solutions and the mask, and a copy of the targets (the numpy form's temporaries are
    # bounded by its chunks).
    require_memory(
        8.0 * n * (plan.branches * (plan.nq + 1) + 32), f"closed-form IK of {n:,} targets"
    )
    if bound is not None:
        got = solve_compiled(bound, plan, Ts, within_limits, True)
        if isinstance(got, int):
            _check_targets(Ts)
            got = solve_compiled(bound, plan, Ts, within_limits, False)
            assert not isinstance(got, int)
        Q, valid = got
    else:
        _check_targets(Ts)
        Q, valid = solve_numpy(robot, plan, Ts, within_limits)
    return AnalyticBatch(
        q=Q,
        valid=valid,
        kind=plan.kind,
        frame=plan.frame,
        within_limits=within_limits,
        backend="numpy" if bound is None else "compiled",
    )
