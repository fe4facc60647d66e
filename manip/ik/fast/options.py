"""The parameters of the batch DLS solver, validated, and the checks of its rows: damping
defaults, the parameter block the C kernel reads, target and start checks with the start's
projection into the limits."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.ik.fast.plan import Plan
from manip.safety import quote
from manip.spatial import FloatArray
from manip.validate import real_array

__all__ = [
    "LAMBDA0",
    "LAMBDA_SCALE",
    "LAMBDA_MIN",
    "LAMBDA_MAX",
    "RIGID_TOLERANCE",
    "DEFAULT_WEIGHTS",
    "Options",
    "solver_options",
    "checked_array",
    "group_labels",
    "ROW_PROBLEMS",
    "row_error",
    "prepare_rows",
]

#: Default initial damping λ [m] (the units of the Jacobian's entries: m/rad, 1/rad).
LAMBDA0 = 1.0
#: Default factor by which λ shrinks after an accepted step and grows after a rejected one.
LAMBDA_SCALE = 2.0
#: λ never drops below this after accepted steps (keeps ``J Jᵀ + λ² I`` positive definite).
LAMBDA_MIN = 1e-12
#: A row stops as stalled once λ exceeds this (steps are then ≈ ``Jᵀe / λ²``: nothing left).
LAMBDA_MAX = 1e6

#: A target's rotation R must satisfy ``|R Rᵀ − I| <= RIGID_TOLERANCE`` entry by entry (and
#: ``det R > 0``, last row ``0 0 0 1`` to 1e-9).
RIGID_TOLERANCE = 1e-6

#: Task weights when none are given (read-only).
DEFAULT_WEIGHTS = np.ones(6)
DEFAULT_WEIGHTS.flags.writeable = False


@dataclass
class Options:
    """Validated options of one :func:`~manip.ik.fast.solver.dls_batch` call (see there).

    Attributes:
        m: Task equations: 6 (pose) or 3 (position only).
        weights: Task weights ``(6,)``.
        lower: Lower limits ``(nq,)``, ``-inf`` where a coordinate is not limited.
        upper: Upper limits ``(nq,)``, ``+inf`` where not limited.
        max_iter: Trial steps per row.
        tol_position: Position tolerance [m].
        tol_orientation: Orientation tolerance [rad].
        lambda0: Initial damping.
        lambda_scale: Damping factor (> 1).
    """

    m: int
    weights: FloatArray  # (6,)
    lower: FloatArray  # (nq,), -inf where not limited
    upper: FloatArray
    max_iter: int
    tol_position: float
    tol_orientation: float
    lambda0: float
    lambda_scale: float

    def packed(self) -> FloatArray:
        """The parameter block of the C kernel."""
        scalars = [
            float(self.max_iter),
            self.tol_position,
            self.tol_orientation,
            self.lambda0,
            self.lambda_scale,
            LAMBDA_MIN,
            LAMBDA_MAX,
        ]
        return np.concatenate([self.lower, self.upper, self.weights, scalars])


def solver_options(
    plan: Plan,
    lower: ArrayLike,
    upper: ArrayLike,
    weights: ArrayLike | None,
    position_only: bool,
    max_iter: int,
    tol_position: float,
    tol_orientation: float,
    lambda0: float,
    lambda_scale: float,
) -> Options:
    """Validated solver options.

    Raises:
        InvalidInput: naming the offending argument.
    """
    lo = checked_array(lower, "lower", (plan.nq,))
    hi = checked_array(upper, "upper", (plan.nq,))
    lim = plan.limited
    if np.isnan(lo).any() or np.isnan(hi).any() or np.any(lo[lim] > hi[lim]):
        raise InvalidInput("lower and upper must be numbers (±inf allowed) with lower <= upper")
    w = DEFAULT_WEIGHTS if weights is None else checked_array(weights, "weights", (6,))
    if not (np.isfinite(w).all() and (w > 0.0).all()):
        raise InvalidInput(f"weights must be finite and > 0, got {w}")
    if isinstance(max_iter, (bool, np.bool_)) or not isinstance(max_iter, (int, np.integer)):
        raise InvalidInput(f"max_iter must be an integer, got {quote(max_iter)}")
    if max_iter < 0:
        raise InvalidInput(f"max_iter must be >= 0, got {max_iter}")
    return Options(
        3 if position_only else 6,
        w,
        np.where(lim, lo, -np.inf),
        np.where(lim, hi, np.inf),
        int(max_iter),
        _number(tol_position, "tol_position", allow_low=True),
        _number(tol_orientation, "tol_orientation", allow_low=True),
        _number(lambda0, "lambda0"),
        _number(lambda_scale, "lambda_scale", low=1.0),
    )


def checked_array(
    value: Any, name: str, shape: tuple[int | None, ...], copy: bool = False
) -> FloatArray:
    """``value`` as a float64 array of ``shape`` (``None``: any length, named ``N``).

    Args:
        value: The argument.
        name: Its name, for messages.
        shape: The expected shape.
        copy: Copy ``value`` when it already is an array (the caller modifies the result).

    Raises:
        InvalidInput: not an array of real numbers, or another shape.
    """
    try:
        out = real_array(value, name, finite=False)
    except InvalidInput:
        raise InvalidInput(f"{name} must be an array of numbers (real)") from None
    if copy and isinstance(value, np.ndarray):
        out = out.copy()
    if out.ndim != len(shape) or any(s is not None and s != d for s, d in zip(shape, out.shape)):
        want = "(" + ", ".join("N" if s is None else str(s) for s in shape)
        want += ",)" if len(shape) == 1 else ")"
        raise InvalidInput(f"{name} must have shape {want}, got {out.shape}")
    return out


def _number(value: Any, name: str, *, low: float = 0.0, allow_low: bool = False) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InvalidInput(f"{name} must be a number, got {quote(value)}") from None
    if not (math.isfinite(x) and (x > low or (allow_low and x == low))):
        raise InvalidInput(f"{name} must be finite and {'≥' if allow_low else '>'} {low:g}, "
                           f"got {quote(value)}")
    return x


def group_labels(groups: ArrayLike | None, n: int) -> np.ndarray | None:
    """Group labels as int64 (``-1``: none), dense enough to index a flag array."""
    if groups is None:
        return None
    try:
        raw = np.asarray(groups)
    except (TypeError, ValueError):
        raise InvalidInput("groups must be an array of integers") from None
    if raw.shape != (n,) or (n and raw.dtype.kind not in "iub"):
        raise InvalidInput(f"groups must be {n} integers, got shape {raw.shape} ({raw.dtype})")
    group = raw.astype(np.int64)
    group[group < 0] = -1
    if n and group.max() >= 4 * n + 64:  # sparse labels: make them dense
        keep = group >= 0
        group[keep] = np.unique(group[keep], return_inverse=True)[1]
    return group


#: Problems found by the row checks (C: ``manip_prepare``; numpy: :func:`prepare_rows`).
ROW_PROBLEMS = {
    1: "targets[{i}] is not finite",
    2: (
        "targets[{i}] is not a rigid transform (orthonormal rotation with det +1 to "
        f"{RIGID_TOLERANCE:g}, last row 0 0 0 1)"
    ),
    3: "q0[{i}] is not finite",
    4: "q0[{i}] has a (cos θ, sin θ) pair equal to (0, 0)",
}


def row_error(code: int) -> InvalidInput:
    """The error of a row check's code ``8 · row + problem`` (:data:`ROW_PROBLEMS`)."""
    return InvalidInput(ROW_PROBLEMS[code % 8].format(i=code // 8))


def prepare_rows(plan: Plan, Tt: FloatArray, Q: FloatArray, opt: Options) -> None:
    """The C kernel's row checks and start projection, vectorised (``Q`` modified in place).

    Raises:
        InvalidInput: the first offending row, as the compiled kernel reports it.
    """
    n = Tt.shape[0]
    bad = np.zeros(n, dtype=np.int64)  # problem per row, 0 = fine
    finite = np.asarray(np.isfinite(Tt).all(axis=(1, 2)))  # (N,): the stubs allow a scalar
    R = Tt[:, :3, :3]
    with np.errstate(invalid="ignore"):
        off = np.abs(R @ R.transpose(0, 2, 1) - np.eye(3)).max(axis=(1, 2), initial=0.0)
        det = np.linalg.det(np.where(finite[:, None, None], R, 0.0))
        bottom = np.abs(Tt[:, 3] - (0.0, 0.0, 0.0, 1.0)).max(axis=1, initial=0.0)
        rigid = (off <= RIGID_TOLERANCE) & (det > 0.0) & (bottom <= 1e-9)
    bad[~rigid] = 2
    bad[~finite] = 1
    finite_q = np.isfinite(Q).all(axis=1)
    bad[(bad == 0) & ~finite_q] = 3
    Q[~finite_q] = 0.0
    np.minimum(np.maximum(Q, opt.lower, out=Q), opt.upper, out=Q)
    for i in plan.pairs:
        r = np.hypot(Q[:, i], Q[:, i + 1])
        zero = ~(r > 0.0)
        bad[(bad == 0) & zero] = 4
        r[zero] = 1.0
        Q[:, i] /= r
        Q[:, i + 1] /= r
    rows = np.flatnonzero(bad)
    if rows.size:
        raise row_error(8 * int(rows[0]) + int(bad[rows[0]]))
