"""Batch damped-least-squares IK of one frame: N independent rows in one compiled call.

:func:`dls_batch` drives one frame of a Pinocchio model from ``q0[i]`` to ``targets[i]`` for every
row ``i`` independently, by Levenberg–Marquardt on the pose error. To solve one target from
several seeds, repeat the target and give the rows one ``groups`` label: the first row that
converges stops the others. The compiled kernel runs every row in one C call; the numpy backend
runs the same iteration vectorised over the rows still running.

The iteration (identical in both backends and in the test suite's Pinocchio reference):

* Error ``e = [p_t − p; log3(R_t Rᵀ)]`` [m; rad], both in world axes (``m = 6`` rows; with
  ``position_only`` only the first 3); ``f = ‖diag(w) e‖²`` with task weights ``w`` (default
  ones). The Jacobian is the frame's LOCAL_WORLD_ALIGNED one, traced with the pose by
  :mod:`manip.kinematics.batch` (straight-line code, constants folded).
* log3: ``θ = atan2(‖v‖/2, (tr R − 1)/2)`` (cosine clamped) with ``v`` the antisymmetric part;
  vector ``θ/(2 sin θ) · v``, or, when ``cos θ <`` :data:`LOG3_SYMMETRIC_BELOW`, ``θ a`` with the
  axis from the symmetric part (largest diagonal entry first, sign from ``v``), so it is exact
  from 0 to π (:func:`log3_batch`). ``atan2`` rather than ``acos`` of the trace: ``acos`` loses
  half the digits below ≈ 1e-4 rad, which matters with 1e-6 rad tolerances.
* Step: ``Jw = diag(w) J``, solve ``(Jw Jwᵀ + λ² I) y = diag(w) e`` by an ``m × m`` Cholesky
  factorisation, ``Δq = Jwᵀ y``. Clamping loop: a joint whose limited coordinate would leave
  ``[lower, upper]`` is moved exactly onto the limit, its column removed (``Jw Jwᵀ`` downdated,
  the right-hand side reduced by its motion) and the step re-solved for the other joints,
  until no free joint crosses a limit (measured on the Panda, 30 trials from random seeds:
  47 % of seeds converge, against 28 % when ``q + Δq`` is only clipped).
* Trial ``q ⊕ Δq``: Pinocchio's ``integrate`` for every joint that supports the frame
  (``q + Δq`` for revolute, prismatic and translation joints; the ``(cos θ, sin θ)`` pair of a
  continuous joint rotated by ``Δθ`` and renormalised to first order as Pinocchio does; the
  SE(2) exponential for a planar joint), then clipped to the limits. Accepted when ``f``
  decreases (then ``λ ← max(λ / scale,`` :data:`LAMBDA_MIN` ``)``), else rejected
  (``λ ← λ · scale``); a failed factorisation counts as a rejected trial. Defaults
  ``λ₀ =`` :data:`LAMBDA0` = 1 and ``scale =`` :data:`LAMBDA_SCALE` = 2, chosen on the Panda,
  PUMA 560 and UR5 (λ₀ from 0.001 to 3, scale from 1.5 to 10: the most converged seeds per
  microsecond).
* Stopping, checked before each trial: converged (``‖Δp‖ <= tol_position`` and angle ``<=
  tol_orientation``, unweighted); ``max_iter`` trials; λ above :data:`LAMBDA_MAX` (stalled: no
  step of any length lowers the error). ``q0`` is clipped into the limits and its ``(cos θ,
  sin θ)`` pairs normalised before the first evaluation; limits apply to the coordinates of
  joints with ``nq == nv`` (continuous and planar joints have none), infinite ones allowed.

Backends. ``"compiled"``: the C source (pose + Jacobian from
:func:`manip.kinematics.batch.c_point_statements`, log3, the clamped LM step with fixed-size
Cholesky,
integration, row checks) is built with the system C compiler (``$CC`` or ``cc``/``gcc``/``clang``;
flag sets :data:`C_FLAGS`), cached in ``$MANIP_CACHE_DIR/ik_kernel`` under a hash of the source,
the compiler, the flags and the processor, loaded once per process, and verified before first use
(pose and Jacobian against Pinocchio, log3 near 0 and π against :func:`log3_batch`, a few LM rows
against the numpy backend: same decisions, q to 1e-9). ``"numpy"``: the same iteration, one
vectorised step per iteration over the active rows, with poses and Jacobians from
:func:`manip.kinematics.batch.jacobian_batch` (compiled when available, else its numpy program).
``"auto"``: compiled when it builds, else numpy, silently. Frames behind a joint type other than
those above (spherical, free-flyer, …) are refused with :class:`~manip.errors.InvalidInput`. Rows
that do not converge near a limit or a singularity amplify rounding by ≈ 1/λ², so the backends can
end such rows at slightly different ``q``; converged rows agree to ≈ 1e-13.

Measured (one core of a 2-core Xeon VM pinned with ``taskset``, gcc 12.2, Python 3.11; targets = FK
of 1 000 (single) / 10 000 (batch) seeded random configurations inside the limits, seeds uniform
inside the limits, ``max_iter=20`` per seed, up to R = 256 seeds per target, every success
re-verified by Pinocchio FK to 1e-6 m / 1e-6 rad and the limits). Single pose: one
:func:`dls_batch` call with R seeds in one group, timed around the call (≈ 13 µs of it is the
Python wrapper). Batch: all targets in one call with one seed each, then the unsolved ones again
with 2, 4, … fresh seeds per target.

=========  ==========  ============  =========  =========  ==============  ================
arm        success     seeds/pose    median     p95        p99 / max       batch (10 000)
=========  ==========  ============  =========  =========  ==============  ================
erd:panda  100 %       2.5           0.047 ms   0.11 ms    0.17 / 2.0 ms   44 000 poses/s
puma560    100 %       2.7           0.045 ms   0.13 ms    0.21 / 0.4 ms   43 000 poses/s
erd:ur5    100 %       2.4           0.047 ms   0.11 ms    0.17 / 0.4 ms   48 000 poses/s
=========  ==========  ============  =========  =========  ==============  ================

Batch success was 100 % of 10 000 for all three. With ``max_iter=30`` per seed: Panda median
0.053 ms, p95 0.13 ms, 32 500 poses/s. One trial step costs ≈ 0.5 µs on the Panda (pose + Jacobian
≈ 0.15 µs, two clamping passes on average); 47 % of random Panda seeds converge within 20 trials
(50 % within 50). Per-target difficulty varies widely: the hardest of 3 000 Panda targets converged
from 1 % of seeds at 30 trials (the one traced sits near the q2 = 0 singularity, where LM creeps
along the self-motion), hence the large R; seeds beyond the first success cost nothing (they are
not started). The numpy backend: 4 500 poses/s in batch (3 300 without a compiler), ≈ 14 ms for a
single pose with 256 seeds (all seeds run together). For comparison (``DESIGN.md``): Robotics
Toolbox's C++ ``ik_LM`` ≈ 0.17 ms median per Panda pose (whose ``tol`` bounds the residual
``E = ½ eᵀWₑe`` per its documentation, a looser test), the unrolled CasADi Gauss–Newton 0.044 ms
median with 99.6 % success, a Python DLS on Pinocchio 0.30 ms.
"""

from __future__ import annotations

import ctypes
import hashlib
import math
import os
import threading
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from string import Template
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.kinematics import batch as bf
from manip.safety import quote, require_count, require_memory
from manip.spatial import FloatArray
from manip.validate import fits, real_array

__all__ = [
    "BACKENDS",
    "CONVERGED",
    "MAX_ITER",
    "STALLED",
    "GROUP_SOLVED",
    "STATUS_NAMES",
    "LAMBDA0",
    "LAMBDA_SCALE",
    "LAMBDA_MIN",
    "LAMBDA_MAX",
    "DLSBatchResult",
    "dls_batch",
    "compiled_available",
    "row_bytes",
    "batch_bytes",
    "log3_batch",
    "cache_dir",
    "RIGID_TOLERANCE",
]

#: Valid ``backend`` values of :func:`dls_batch`.
BACKENDS = ("auto", "compiled", "numpy")

#: ``DLSBatchResult.status``: both errors within tolerance.
CONVERGED = 0
#: ``max_iter`` trial steps taken without converging.
MAX_ITER = 1
#: The damping exceeded :data:`LAMBDA_MAX`: no step of any length reduces the error (a local
#: minimum of the error, often on a joint limit, or an unreachable target).
STALLED = 2
#: Another row with the same ``groups`` label converged first, so this row was not started
#: (compiled backend: rows run in order; ``q`` is the projected start, its errors are NaN) or
#: was stopped where it was (numpy backend: rows run together; errors at that point).
GROUP_SOLVED = 3
#: Names of the status codes, by code.
STATUS_NAMES = ("converged", "max_iter", "stalled", "group_solved")

#: Default initial damping λ [m] (the units of the Jacobian's entries: m/rad, 1/rad).
LAMBDA0 = 1.0
#: Default factor by which λ shrinks after an accepted step and grows after a rejected one.
LAMBDA_SCALE = 2.0
#: λ never drops below this after accepted steps (keeps ``J Jᵀ + λ² I`` positive definite).
LAMBDA_MIN = 1e-12
#: A row stops as stalled once λ exceeds this (steps are then ≈ ``Jᵀe / λ²``: nothing left).
LAMBDA_MAX = 1e6

#: ``cos θ`` of the residual rotation below which :func:`log3_batch` takes the axis from the
#: symmetric part of ``R`` instead of the antisymmetric one (which vanishes at θ = π).
LOG3_SYMMETRIC_BELOW = -0.5

#: A target's rotation R must satisfy ``|R Rᵀ − I| <= RIGID_TOLERANCE`` entry by entry (and
#: ``det R > 0``, last row ``0 0 0 1`` to 1e-9).
RIGID_TOLERANCE = 1e-6

#: Bumped whenever the generated C or its calling convention changes.
_ABI = 5

#: Compiler flag sets of the kernel, tried in order (``-march=native`` is safe: the processor is
#: part of the cache key). No vector math here: rows take different paths, the code is scalar.
C_FLAGS: tuple[tuple[str, ...], ...] = (
    ("-O3", "-march=native", "-fno-math-errno"),
    ("-O2", "-fno-math-errno"),
    ("-O2",),
)

#: Joint families whose integration ``q ⊕ Δq`` the kernels implement (see :func:`_plan`).
_INTEGRABLE = ("revolute", "continuous", "prismatic", "translation", "planar")


@dataclass(frozen=True)
class DLSBatchResult:
    """Result of :func:`dls_batch`, one entry per row.

    Attributes:
        q: Final configurations, shape ``(N, nq)`` [rad] / [m], inside the joint limits (the
            best iterate: the one with the smallest weighted error seen by the row).
        position_error: ``‖p_target − p(q)‖``, shape ``(N,)`` [m] (NaN for rows the compiled
            backend did not start, status :data:`GROUP_SOLVED`).
        orientation_error: Angle of ``R_target R(q)ᵀ``, shape ``(N,)`` [rad] (reported in
            position-only mode too; NaN where ``position_error`` is).
        iterations: Trial steps taken, ``(N,)`` int64 (each one pose + Jacobian evaluation;
            a failed factorisation counts too).
        converged: ``status == CONVERGED``: the kernel's own check of both tolerances (only the
            position's with ``position_only``); re-verify with Pinocchio FK where it matters.
        status: :data:`CONVERGED`, :data:`MAX_ITER`, :data:`STALLED` or :data:`GROUP_SOLVED`
            (names in :data:`STATUS_NAMES`), ``(N,)`` int8.
        backend: ``"compiled"`` or ``"numpy"``: which implementation ran.
    """

    q: FloatArray
    position_error: FloatArray
    orientation_error: FloatArray
    iterations: np.ndarray
    converged: np.ndarray
    status: np.ndarray
    backend: str


# ---------------------------------------------------------------------- model analysis
@dataclass
class _Joint:
    """A joint that supports the frame: family and coordinate / velocity indices."""

    family: str
    idx_q: int
    idx_v: int


@dataclass
class _Plan:
    """What both backends need to know about (model, frame)."""

    nq: int
    nv: int
    path: list[_Joint]
    limited: np.ndarray  # (nq,) bool: coordinates clipped to the limits (joints with nq == nv)
    pairs: list[int]  # first index of each (cos θ, sin θ) pair (normalised at the start)
    trace: Any  # the pose + Jacobian trace of batch_fk, or None
    unsupported: str  # "" or why the path cannot be integrated here


def _plan(model: pin.Model, frame_id: int) -> _Plan:
    nq, nv = int(model.nq), int(model.nv)
    limited = np.zeros(nq, dtype=bool)
    pairs: list[int] = []
    for joint in list(model.joints)[1:]:
        short = joint.shortname().removeprefix("JointModel")
        if joint.nq == joint.nv:
            limited[joint.idx_q : joint.idx_q + joint.nq] = True
        elif short in ("RUBX", "RUBY", "RUBZ"):
            pairs.append(int(joint.idx_q))
        elif short == "Planar":
            pairs.append(int(joint.idx_q) + 2)
    path: list[_Joint] = []
    unsupported = ""
    parent = int(model.frames[frame_id].parentJoint)
    for j in [int(j) for j in model.supports[parent]][1:]:
        joint = model.joints[j]
        short = joint.shortname().removeprefix("JointModel")
        found = bf._joint_family(joint)
        family = None if found is None else found[0]
        if family == "revolute" and short.startswith("RUB"):
            family = "continuous"
        if family not in _INTEGRABLE:
            unsupported = unsupported or (
                f"joint {quote(model.names[j])} ({short}) supports frame "
                f"{quote(model.frames[frame_id].name)}; dls_batch handles revolute, continuous, "
                "prismatic, translation and planar joints"
            )
            continue
        path.append(_Joint(str(family), int(joint.idx_q), int(joint.idx_v)))
    trace = None if unsupported else bf._trace(model, frame_id, jacobian=True)
    return _Plan(nq, nv, path, limited, pairs, trace, unsupported)


# ---------------------------------------------------------------------- shared numerics (numpy)
def log3_batch(R: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Rotation vectors (matrix logarithms) of N rotations, robust at 0 and at π.

    ``θ = atan2(‖v‖/2, (tr R − 1)/2)`` with ``v = (R₂₁ − R₁₂, R₀₂ − R₂₀, R₁₀ − R₀₁)`` (the
    cosine clamped to [−1, 1]); the vector is ``θ/(2 sin θ) · v`` (``v/2`` at θ = 0) while
    ``cos θ ≥`` :data:`LOG3_SYMMETRIC_BELOW`, else ``θ a`` with the unit axis ``a`` from the
    symmetric part (``R + Rᵀ = 2 cos θ I + 2 (1 − cos θ) a aᵀ``, largest diagonal entry first),
    its sign taken from ``v``. Unlike ``acos`` of the trace, ``atan2`` keeps full relative
    precision for tiny angles. The compiled kernel runs the same formulas.

    Args:
        R: Rotation matrices, shape ``(N, 3, 3)``.

    Returns:
        ``(w, θ)``: rotation vectors ``(N, 3)`` [rad] and angles ``(N,)`` [rad] in [0, π].
    """
    R = np.asarray(R, dtype=np.float64)
    vx = R[:, 2, 1] - R[:, 1, 2]
    vy = R[:, 0, 2] - R[:, 2, 0]
    vz = R[:, 1, 0] - R[:, 0, 1]
    c = np.clip(0.5 * (R[:, 0, 0] + R[:, 1, 1] + R[:, 2, 2] - 1.0), -1.0, 1.0)
    s = 0.5 * np.sqrt(vx * vx + vy * vy + vz * vz)
    theta = np.arctan2(s, c)
    w = np.empty((R.shape[0], 3))
    with np.errstate(invalid="ignore", divide="ignore"):
        k = np.where(s > 0.0, 0.5 * theta / s, 0.5)
    w[:, 0], w[:, 1], w[:, 2] = k * vx, k * vy, k * vz
    near_pi = ~(c > LOG3_SYMMETRIC_BELOW)
    if np.any(near_pi):
        Rp, cp, tp = R[near_pi], c[near_pi], theta[near_pi]
        v = np.stack([vx[near_pi], vy[near_pi], vz[near_pi]], axis=1)
        diag = np.stack([Rp[:, 0, 0], Rp[:, 1, 1], Rp[:, 2, 2]], axis=1)
        kk = np.where(diag[:, 1] > diag[:, 0], 1, 0)  # the C code's tie rules
        kk = np.where(diag[:, 2] > diag[np.arange(kk.size), kk], 2, kk)
        rows = np.arange(kk.size)
        d = 1.0 - cp
        a = np.empty((kk.size, 3))
        ak = np.sqrt(np.maximum((diag[rows, kk] - cp) / d, 0.0))
        a[rows, kk] = ak
        for shift in (1, 2):
            i = (kk + shift) % 3
            a[rows, i] = (Rp[rows, kk, i] + Rp[rows, i, kk]) / (2.0 * d * ak)
        dot = np.sum(a * v, axis=1)
        norm = np.sqrt(np.sum(a * a, axis=1))
        w[near_pi] = (np.where(dot < 0.0, -tp, tp) / norm)[:, None] * a
    return w, theta


def _errors(Tt: FloatArray, T: FloatArray, m: int) -> tuple[FloatArray, FloatArray]:
    """``e`` (N, m) and the rotation angle (N,) (zeros when ``m == 3``)."""
    e = np.empty((T.shape[0], m))
    e[:, :3] = Tt[:, :3, 3] - T[:, :3, 3]
    if m == 3:
        return e, np.zeros(T.shape[0])
    Re = Tt[:, :3, :3] @ T[:, :3, :3].transpose(0, 2, 1)
    e[:, 3:], theta = log3_batch(Re)
    return e, theta


def _cholesky_solve(A: FloatArray, b: FloatArray) -> tuple[FloatArray, np.ndarray]:
    """Solve ``A x = b`` for each row by Cholesky (as the C code); ``(x, ok)``, ``ok`` False
    where a pivot is not positive (those rows of ``x`` are meaningless)."""
    k, m = b.shape
    L = np.zeros_like(A)
    ok = np.ones(k, dtype=bool)
    inv = np.empty((k, m))
    for j in range(m):
        d = A[:, j, j] - np.sum(L[:, j, :j] * L[:, j, :j], axis=1)
        good = d > 0.0
        ok &= good
        inv[:, j] = 1.0 / np.sqrt(np.where(good, d, 1.0))
        if j + 1 < m:
            dots = np.sum(L[:, j + 1 :, :j] * L[:, j, None, :j], axis=2)
            L[:, j + 1 :, j] = (A[:, j + 1 :, j] - dots) * inv[:, j, None]
    y = np.empty_like(b)
    for i in range(m):
        y[:, i] = (b[:, i] - np.sum(L[:, i, :i] * y[:, :i], axis=1)) * inv[:, i]
    x = np.empty_like(b)
    for i in range(m - 1, -1, -1):
        x[:, i] = (y[:, i] - np.sum(L[:, i + 1 :, i] * x[:, i + 1 :], axis=1)) * inv[:, i]
    return x, ok


def _integrate(plan: _Plan, Q: FloatArray, dq: FloatArray, lo: FloatArray, hi: FloatArray) -> (
    FloatArray
):
    """``Q ⊕ dq`` over the frame's joints (Pinocchio's ``integrate``), clipped to the limits."""
    out = Q.copy()
    for joint in plan.path:
        iq, iv = joint.idx_q, joint.idx_v
        if joint.family in ("revolute", "prismatic"):
            out[:, iq] = np.minimum(np.maximum(Q[:, iq] + dq[:, iv], lo[iq]), hi[iq])
        elif joint.family == "translation":
            sl = slice(iq, iq + 3)
            out[:, sl] = np.minimum(np.maximum(Q[:, sl] + dq[:, iv : iv + 3], lo[sl]), hi[sl])
        elif joint.family == "continuous":  # SO(2), first-order renormalised as Pinocchio
            c, s = Q[:, iq], Q[:, iq + 1]
            ca, sa = np.cos(dq[:, iv]), np.sin(dq[:, iv])
            c2, s2 = ca * c - sa * s, sa * c + ca * s
            k = (3.0 - (c2 * c2 + s2 * s2)) / 2.0
            out[:, iq], out[:, iq + 1] = k * c2, k * s2
        else:  # planar: SE(2) exponential in the joint's moving frame
            x, y, c0, s0 = Q[:, iq], Q[:, iq + 1], Q[:, iq + 2], Q[:, iq + 3]
            vx, vy, om = dq[:, iv], dq[:, iv + 1], dq[:, iv + 2]
            cv, sv = np.cos(om), np.sin(om)
            big = np.abs(om) > 1e-14
            safe = np.where(big, om, 1.0)
            t0 = np.where(big, (vx * sv - vy * (1.0 - cv)) / safe, vx)
            t1 = np.where(big, (vy * sv + vx * (1.0 - cv)) / safe, vy)
            out[:, iq] = c0 * t0 - s0 * t1 + x
            out[:, iq + 1] = s0 * t0 + c0 * t1 + y
            out[:, iq + 2] = c0 * cv - s0 * sv
            out[:, iq + 3] = s0 * cv + c0 * sv
    return out


# ---------------------------------------------------------------------- numpy backend
def _step(
    Jw: FloatArray,
    b: FloatArray,
    lam: FloatArray,
    Q: FloatArray,
    vq: np.ndarray,
    lo: FloatArray,
    hi: FloatArray,
) -> tuple[FloatArray, np.ndarray]:
    """The damped step of each row with the clamping loop of the C kernel.

    ``Δq = Jwᵀ (Jw Jwᵀ + λ² I)⁻¹ b``; joints whose limited coordinate would leave its limits
    are moved exactly onto the limit, their columns removed and ``b`` reduced by their motion,
    and the step re-solved for the others, until no free joint crosses a limit.

    Args:
        Jw: Weighted Jacobians ``(k, m, nv)`` (copied, not modified).
        b: Weighted errors ``(k, m)``.
        lam: Damping per row ``(k,)``.
        Q: Current configurations ``(k, nq)``.
        vq: Coordinate of each velocity with limits, or -1 ``(nv,)``.
        lo: Lower limits ``(nq,)``.
        hi: Upper limits ``(nq,)``.

    Returns:
        ``(dq, ok)``: steps ``(k, nv)`` and whether every Cholesky factorisation succeeded.
    """
    k, m, nv = Jw.shape
    Jw, b = Jw.copy(), b.copy()
    dq = np.zeros((k, nv))
    fixed = np.zeros((k, nv), dtype=bool)
    ok = np.ones(k, dtype=bool)
    cols = np.flatnonzero(vq >= 0)
    coords = vq[cols]
    eye = np.eye(m)
    G = Jw @ Jw.transpose(0, 2, 1)
    lam2 = (lam**2)[:, None, None] * eye
    pending = np.arange(k)
    while pending.size:
        Jp = Jw[pending]
        y, good = _cholesky_solve(G[pending] + lam2[pending], b[pending])
        ok[pending[~good]] = False
        pending, Jp, y = pending[good], Jp[good], y[good]
        free = ~fixed[pending]
        dq[pending] = np.where(free, np.einsum("nrv,nr->nv", Jp, y), dq[pending])
        if not cols.size:
            break
        q = Q[pending][:, coords]
        x = q + dq[pending][:, cols]
        low, high = x < lo[coords], x > hi[coords]
        viol = free[:, cols] & (low | high)
        again = viol.any(axis=1)
        if not again.any():
            break
        pending, viol, q = pending[again], viol[again], q[again]
        low = low[again]
        bound = np.where(low, lo[coords], hi[coords])
        for j, c in enumerate(cols):
            hit = viol[:, j]
            if not hit.any():
                continue
            rows = pending[hit]
            dq[rows, c] = bound[hit, j] - q[hit, j]
            fixed[rows, c] = True
            col = Jw[rows, :, c]
            b[rows] -= col * dq[rows, c][:, None]
            G[rows] -= col[:, :, None] * col[:, None, :]
            Jw[rows, :, c] = 0.0
    return dq, ok


@dataclass
class _Options:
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


def _solve_numpy(
    model: pin.Model,
    frame_id: int,
    cache: dict[Any, Any],
    plan: _Plan,
    Tt: FloatArray,
    Q: FloatArray,
    opt: _Options,
    group: np.ndarray | None,
) -> tuple[FloatArray, FloatArray, FloatArray, np.ndarray, np.ndarray]:
    """The LM iteration of the C kernel, vectorised over the rows still running."""
    n, m = Q.shape[0], opt.m
    w = opt.weights[:m]
    lam = np.full(n, opt.lambda0)
    iterations = np.zeros(n, dtype=np.int64)
    status = np.full(n, MAX_ITER, dtype=np.int8)
    T, J = bf.jacobian_batch(model, frame_id, Q, cache=cache)
    e, theta = _errors(Tt, T, m)
    f = np.sum((w * e) ** 2, axis=1)
    solved = None if group is None else np.zeros(int(group.max(initial=0)) + 1, dtype=bool)
    active = np.arange(n)
    vq = np.array(_limited_velocities(plan))[: plan.nv]
    while active.size:
        pos = np.sqrt(np.sum(e[active, :3] ** 2, axis=1))
        done = pos <= opt.tol_position
        if m == 6:
            done &= theta[active] <= opt.tol_orientation
        status[active[done]] = CONVERGED
        stop = done.copy()
        if solved is not None and group is not None:
            g = group[active[done]]
            solved[g[g >= 0]] = True
            ga = group[active]
            dropped = ~done & (ga >= 0) & solved[np.maximum(ga, 0)]
            status[active[dropped]] = GROUP_SOLVED
            stop |= dropped
        out = ~stop & (iterations[active] >= opt.max_iter)
        stop |= out
        stalled = ~stop & ~(lam[active] <= LAMBDA_MAX)
        status[active[stalled]] = STALLED
        stop |= stalled
        active = active[~stop]
        if not active.size:
            break
        iterations[active] += 1
        Jw = w[None, :, None] * J[active, :m]
        dq, ok = _step(Jw, w * e[active], lam[active], Q[active], vq, opt.lower, opt.upper)
        lam[active[~ok]] *= opt.lambda_scale
        rows = active[ok]
        if not rows.size:
            continue
        dq = dq[ok]
        Qn = _integrate(plan, Q[rows], dq, opt.lower, opt.upper)
        Tn, Jn = bf.jacobian_batch(model, frame_id, Qn, cache=cache)
        en, thetan = _errors(Tt[rows], Tn, m)
        fn = np.sum((w * en) ** 2, axis=1)
        better = fn < f[rows]
        good = rows[better]
        Q[good], T[good], J[good] = Qn[better], Tn[better], Jn[better]
        e[good], theta[good], f[good] = en[better], thetan[better], fn[better]
        lam[good] = np.maximum(lam[good] / opt.lambda_scale, LAMBDA_MIN)
        lam[rows[~better]] *= opt.lambda_scale
    pos = np.sqrt(np.sum(e[:, :3] ** 2, axis=1))
    if m == 3:
        theta = _errors(Tt, T, 6)[1]
    return Q, pos, theta, iterations, status


# ---------------------------------------------------------------------- C backend
_C_TEMPLATE = Template(
    r"""/* manip.ik.kernel generated code (ABI $abi); $structure */
#include <stddef.h>
#include <stdint.h>
#include <math.h>

#define NQ $nq
#define NV $nv

int manip_dls_abi(void) { return $abi; }

/* Coordinate of each velocity that has joint limits (revolute, prismatic and translation
 * joints that support the frame), or -1. */
static const int manip_vq[NV] = {$vq};

/* First coordinate of each (cos, sin) pair (continuous and planar joints). */
#define NPAIRS $npairs
static const int manip_pairs[NPAIRS + 1] = {$pairs};

/* Pose (row-major 4x4) and LOCAL_WORLD_ALIGNED Jacobian (row-major 6 x NV) at q. */
static inline void manip_fkj(const double *restrict q, double *restrict T, double *restrict J)
{
$fkj
}

/* Rotation vector of R (row-major 3x3) into w; returns the angle in [0, pi]. */
static inline double manip_log3(const double *restrict R, double *restrict w)
{
    const double vx = R[7] - R[5], vy = R[2] - R[6], vz = R[3] - R[1];
    double c = 0.5 * (R[0] + R[4] + R[8] - 1.0);
    c = c > 1.0 ? 1.0 : (c < -1.0 ? -1.0 : c);
    const double s = 0.5 * sqrt(vx * vx + vy * vy + vz * vz);
    const double theta = atan2(s, c);
    if (c > $log3_branch) {
        const double k = s > 0.0 ? 0.5 * theta / s : 0.5;
        w[0] = k * vx; w[1] = k * vy; w[2] = k * vz;
    } else {
        int k = 0;
        if (R[4] > R[0]) k = 1;
        if (R[8] > R[4 * k]) k = 2;
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        const double d = 1.0 - c;
        const double ak2 = (R[4 * k] - c) / d;
        double a[3];
        a[k] = sqrt(ak2 > 0.0 ? ak2 : 0.0);
        a[i] = (R[3 * k + i] + R[3 * i + k]) / (2.0 * d * a[k]);
        a[j] = (R[3 * k + j] + R[3 * j + k]) / (2.0 * d * a[k]);
        const double dot = a[0] * vx + a[1] * vy + a[2] * vz;
        const double norm = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        const double g = (dot < 0.0 ? -theta : theta) / norm;
        w[0] = g * a[0]; w[1] = g * a[1]; w[2] = g * a[2];
    }
    return theta;
}

/* Task error e = [p_t - p; log3(R_t R^T)] (first m entries) and the angle (m == 6). */
static inline double manip_error(const double *restrict Tt, const double *restrict T,
                                 double *restrict e, int m)
{
    e[0] = Tt[3] - T[3]; e[1] = Tt[7] - T[7]; e[2] = Tt[11] - T[11];
    if (m == 3) return 0.0;
    double Re[9];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            Re[3 * r + c] = Tt[4 * r] * T[4 * c] + Tt[4 * r + 1] * T[4 * c + 1]
                            + Tt[4 * r + 2] * T[4 * c + 2];
    return manip_log3(Re, e + 3);
}

static inline double manip_angle(const double *restrict Tt, const double *restrict T)
{
    double e[6];
    return manip_error(Tt, T, e, 6);
}

/* q (+) dq over the frame's joints, clipped to [lo, hi]. */
static inline void manip_integrate(const double *restrict q, const double *restrict dq,
                                   const double *restrict lo, const double *restrict hi,
                                   double *restrict out)
{
    for (int k = 0; k < NQ; ++k) out[k] = q[k];
$integrate
}

$rows
/* Check a target (finite rigid transform) and a start configuration (finite), then project
 * the configuration: clip to [lo, hi] (+-inf where a coordinate has no limits) and normalise
 * the (cos, sin) pairs. 0 when fine, else the kind of problem (see _ROW_PROBLEMS). */
static int manip_prepare(const double *restrict t, double *restrict q,
                         const double *restrict lo, const double *restrict hi)
{
    for (int k = 0; k < 16; ++k)
        if (!isfinite(t[k])) return 1;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const double g = t[4 * r] * t[4 * c] + t[4 * r + 1] * t[4 * c + 1]
                             + t[4 * r + 2] * t[4 * c + 2] - (r == c ? 1.0 : 0.0);
            if (!(fabs(g) <= $rigid_tol)) return 2;
        }
    const double det = t[0] * (t[5] * t[10] - t[6] * t[9]) - t[1] * (t[4] * t[10] - t[6] * t[8])
                       + t[2] * (t[4] * t[9] - t[5] * t[8]);
    if (!(det > 0.0)) return 2;
    if (!(fabs(t[12]) <= 1e-9 && fabs(t[13]) <= 1e-9 && fabs(t[14]) <= 1e-9
          && fabs(t[15] - 1.0) <= 1e-9)) return 2;
    for (int k = 0; k < NQ; ++k) {
        if (!isfinite(q[k])) return 3;
        const double y = q[k] > lo[k] ? q[k] : lo[k];
        q[k] = y < hi[k] ? y : hi[k];
    }
    for (int p = 0; p < NPAIRS; ++p) {
        const int i = manip_pairs[p];
        const double r = hypot(q[i], q[i + 1]);
        if (!(r > 0.0)) return 4;
        q[i] /= r;
        q[i + 1] /= r;
    }
    return 0;
}

/* N rows: targets Tt (N x 16), configurations Q (N x NQ, in/out), parameters P, optional
 * group labels (-1: none) with one flag per label in solved, statistics st (N x 4).
 * Every row is checked and projected first: returns -1, or 8 * row + problem for the first
 * bad row (nothing solved then). */
ptrdiff_t manip_dls(const double *restrict Tt, double *restrict Q, const double *restrict P,
                    const int64_t *restrict group, uint8_t *restrict solved,
                    double *restrict st, ptrdiff_t n, int position_only)
{
    for (ptrdiff_t i = 0; i < n; ++i) {
        const int problem = manip_prepare(Tt + 16 * i, Q + i * NQ, P, P + NQ);
        if (problem) return 8 * i + problem;
    }
    for (ptrdiff_t i = 0; i < n; ++i) {
        const int64_t g = group ? group[i] : -1;
        double *q = Q + i * NQ, *s = st + 4 * i;
        const double *t = Tt + 16 * i;
        if (g >= 0 && solved[g]) {  /* not started: errors not evaluated */
            s[0] = s[1] = NAN;
            s[2] = 0.0;
            s[3] = $group_solved;
            continue;
        }
        if (position_only) manip_row3(t, q, P, s);
        else manip_row6(t, q, P, s);
        if (g >= 0 && s[3] == $converged) solved[g] = 1;
    }
    return -1;
}

/* Pose and Jacobian at N configurations (for verification). */
void manip_dls_fkj(const double *restrict Q, double *restrict T, double *restrict J,
                   ptrdiff_t n)
{
    for (ptrdiff_t i = 0; i < n; ++i) manip_fkj(Q + i * NQ, T + 16 * i, J + 6 * NV * i);
}

/* log3 of N rotations (row-major 3x3) into w (N x 3) and theta (N), for verification. */
void manip_dls_log3(const double *restrict R, double *restrict w, double *restrict theta,
                    ptrdiff_t n)
{
    for (ptrdiff_t i = 0; i < n; ++i) theta[i] = manip_log3(R + 9 * i, w + 3 * i);
}
"""
)


_C_ROW = Template(
    r"""/* Cholesky solve of the $m x $m SPD system A x = b in place (b becomes x; A holds L and
 * its inverse diagonal); 0 if a pivot is not positive. */
static inline int manip_chol_solve$m(double *restrict A, double *restrict b)
{
    double inv[$m];
    for (int j = 0; j < $m; ++j) {
        double d = A[6 * j + j];
        for (int k = 0; k < j; ++k) d -= A[6 * j + k] * A[6 * j + k];
        if (!(d > 0.0)) return 0;
        inv[j] = 1.0 / sqrt(d);
        for (int i = j + 1; i < $m; ++i) {
            double s = A[6 * i + j];
            for (int k = 0; k < j; ++k) s -= A[6 * i + k] * A[6 * j + k];
            A[6 * i + j] = s * inv[j];
        }
    }
    for (int i = 0; i < $m; ++i) {
        double s = b[i];
        for (int k = 0; k < i; ++k) s -= A[6 * i + k] * b[k];
        b[i] = s * inv[i];
    }
    for (int i = $m - 1; i >= 0; --i) {
        double s = b[i];
        for (int k = i + 1; k < $m; ++k) s -= A[6 * k + i] * b[k];
        b[i] = s * inv[i];
    }
    return 1;
}

/* One row, $m task equations: Levenberg-Marquardt from q (in/out). P: lo[NQ], hi[NQ], w[6],
 * max_iter, tol_p, tol_o, lambda0, scale, lambda_min, lambda_max. st: position error, angle,
 * iterations, status. */
static void manip_row$m(const double *restrict Tt, double *restrict q,
                        const double *restrict P, double *restrict st)
{
    const double *lo = P, *hi = P + NQ, *wt = P + 2 * NQ;
    const double max_iter = P[2 * NQ + 6], tol_p = P[2 * NQ + 7], tol_o = P[2 * NQ + 8];
    const double scale = P[2 * NQ + 10], lam_min = P[2 * NQ + 11], lam_max = P[2 * NQ + 12];
    double lam = P[2 * NQ + 9];
    double T[16], J[6 * NV], e[6], Tn[16], Jn[6 * NV], en[6], qn[NQ];
    manip_fkj(q, T, J);
    double theta = manip_error(Tt, T, e, $m);
    double f = 0.0;
    for (int r = 0; r < $m; ++r) f += (wt[r] * e[r]) * (wt[r] * e[r]);
    double it = 0.0;
    int status = $max_iter_status;
    for (;;) {
        const double pos = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
        if (pos <= tol_p && ($m == 3 || theta <= tol_o)) { status = $converged; break; }
        if (it >= max_iter) { status = $max_iter_status; break; }
        if (!(lam <= lam_max)) { status = $stalled; break; }
        it += 1.0;
        double Jw[$m * NV], G[36], A[36], b[$m], y[$m], dq[NV];
        unsigned char fixed[NV];
        for (int c = 0; c < NV; ++c) fixed[c] = 0;
        for (int r = 0; r < $m; ++r) {
            for (int c = 0; c < NV; ++c) Jw[NV * r + c] = wt[r] * J[NV * r + c];
            b[r] = wt[r] * e[r];
        }
        for (int r = 0; r < $m; ++r)  /* G = Jw Jw^T (lower triangle) */
            for (int s = 0; s <= r; ++s) {
                double a = 0.0;
                for (int c = 0; c < NV; ++c) a += Jw[NV * r + c] * Jw[NV * s + c];
                G[6 * r + s] = a;
            }
        const double lam2 = lam * lam;
        int ok = 1;
        for (;;) {  /* clamping loop: pin joints that would cross a limit, re-solve the rest */
            for (int r = 0; r < $m; ++r) {
                for (int s = 0; s < r; ++s) A[6 * r + s] = G[6 * r + s];
                A[6 * r + r] = G[6 * r + r] + lam2;
                y[r] = b[r];
            }
            if (!manip_chol_solve$m(A, y)) { ok = 0; break; }
            for (int c = 0; c < NV; ++c) {
                if (fixed[c]) continue;
                double s = 0.0;
                for (int r = 0; r < $m; ++r) s += Jw[NV * r + c] * y[r];
                dq[c] = s;
            }
            int clamped = 0;
            for (int c = 0; c < NV; ++c) {
                const int k = manip_vq[c];
                if (k < 0 || fixed[c]) continue;
                const double x = q[k] + dq[c];
                if (x < lo[k] || x > hi[k]) {
                    dq[c] = (x < lo[k] ? lo[k] : hi[k]) - q[k];
                    fixed[c] = 1;
                    ++clamped;
                    for (int r = 0; r < $m; ++r) {  /* drop the column from G and b */
                        const double jr = Jw[NV * r + c];
                        b[r] -= jr * dq[c];
                        for (int s = 0; s <= r; ++s) G[6 * r + s] -= jr * Jw[NV * s + c];
                    }
                    for (int r = 0; r < $m; ++r) Jw[NV * r + c] = 0.0;
                }
            }
            if (!clamped) break;
        }
        if (!ok) { lam *= scale; continue; }
        manip_integrate(q, dq, lo, hi, qn);
        manip_fkj(qn, Tn, Jn);
        const double thetan = manip_error(Tt, Tn, en, $m);
        double fn = 0.0;
        for (int r = 0; r < $m; ++r) fn += (wt[r] * en[r]) * (wt[r] * en[r]);
        if (fn < f) {
            for (int k = 0; k < NQ; ++k) q[k] = qn[k];
            for (int k = 0; k < 12; ++k) T[k] = Tn[k];
            for (int k = 0; k < 6 * NV; ++k) J[k] = Jn[k];
            for (int r = 0; r < $m; ++r) e[r] = en[r];
            theta = thetan;
            f = fn;
            lam /= scale;
            if (lam < lam_min) lam = lam_min;
        } else {
            lam *= scale;
        }
    }
    st[0] = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    st[1] = $m == 3 ? manip_angle(Tt, T) : theta;
    st[2] = it;
    st[3] = status;
}
"""
)


def _c_integrate(plan: _Plan) -> list[str]:
    """C statements of ``q ⊕ dq`` and the clipping, joint by joint."""
    lines: list[str] = []
    for joint in plan.path:
        iq, iv = joint.idx_q, joint.idx_v
        if joint.family in ("revolute", "prismatic", "translation"):
            for k in range(3 if joint.family == "translation" else 1):
                lines += [
                    f"    {{ const double x = q[{iq + k}] + dq[{iv + k}];",
                    f"      const double y = x > lo[{iq + k}] ? x : lo[{iq + k}];",
                    f"      out[{iq + k}] = y < hi[{iq + k}] ? y : hi[{iq + k}]; }}",
                ]
        elif joint.family == "continuous":
            lines += [
                f"    {{ const double c = q[{iq}], s = q[{iq + 1}];",
                f"      const double ca = cos(dq[{iv}]), sa = sin(dq[{iv}]);",
                "      const double c2 = ca * c - sa * s, s2 = sa * c + ca * s;",
                "      const double k = (3.0 - (c2 * c2 + s2 * s2)) / 2.0;",
                f"      out[{iq}] = k * c2; out[{iq + 1}] = k * s2; }}",
            ]
        else:  # planar
            lines += [
                f"    {{ const double x = q[{iq}], y = q[{iq + 1}];",
                f"      const double c0 = q[{iq + 2}], s0 = q[{iq + 3}];",
                f"      const double vx = dq[{iv}], vy = dq[{iv + 1}], om = dq[{iv + 2}];",
                "      const double cv = cos(om), sv = sin(om);",
                "      const int big = fabs(om) > 1e-14;",
                "      const double t0 = big ? (vx * sv - vy * (1.0 - cv)) / om : vx;",
                "      const double t1 = big ? (vy * sv + vx * (1.0 - cv)) / om : vy;",
                f"      out[{iq}] = c0 * t0 - s0 * t1 + x;",
                f"      out[{iq + 1}] = s0 * t0 + c0 * t1 + y;",
                f"      out[{iq + 2}] = c0 * cv - s0 * sv;",
                f"      out[{iq + 3}] = s0 * cv + c0 * sv; }}",
            ]
    return lines or ["    (void)dq; (void)lo; (void)hi;"]


def _limited_velocities(plan: _Plan) -> list[int]:
    """Per velocity index: the coordinate it moves when that coordinate has limits, else -1."""
    vq = [-1] * max(plan.nv, 1)
    for joint in plan.path:
        if joint.family in ("revolute", "prismatic", "translation"):
            for k in range(3 if joint.family == "translation" else 1):
                vq[joint.idx_v + k] = joint.idx_q + k
    return vq


def _c_source(plan: _Plan) -> str:
    """C source of the IK kernel for a plan with a trace."""
    trace = plan.trace
    assert trace is not None
    fkj = bf.c_point_statements(trace, "q", ("T", "J"))
    return _C_TEMPLATE.substitute(
        abi=_ABI,
        structure=trace.structure,
        nq=plan.nq,
        nv=max(plan.nv, 1),
        vq=", ".join(str(k) for k in _limited_velocities(plan)),
        npairs=len(plan.pairs),
        pairs=", ".join(str(k) for k in [*plan.pairs, -1]),
        rigid_tol=bf._c_literal(RIGID_TOLERANCE),
        fkj="\n".join(fkj or ["    (void)q;"]),
        integrate="\n".join(_c_integrate(plan)),
        log3_branch=bf._c_literal(LOG3_SYMMETRIC_BELOW),
        rows="\n".join(
            _C_ROW.substitute(
                m=m, converged=CONVERGED, max_iter_status=MAX_ITER, stalled=STALLED
            )
            for m in (6, 3)
        ),
        converged=CONVERGED,
        group_solved=GROUP_SOLVED,
    )


_P = ctypes.c_void_p


class _Library:
    """A loaded kernel library and its three entry points."""

    def __init__(self, lib: ctypes.CDLL, path: Path) -> None:
        self.lib, self.path = lib, path
        self.dls = lib.manip_dls
        self.dls.argtypes = [_P, _P, _P, _P, _P, _P, ctypes.c_ssize_t, ctypes.c_int]
        self.dls.restype = ctypes.c_ssize_t
        self.fkj = lib.manip_dls_fkj
        self.fkj.argtypes = [_P, _P, _P, ctypes.c_ssize_t]
        self.fkj.restype = None
        self.log3 = lib.manip_dls_log3
        self.log3.argtypes = [_P, _P, _P, ctypes.c_ssize_t]
        self.log3.restype = None


#: Loaded libraries by key, for the whole process.
_LOADED: dict[str, _Library] = {}
#: (compiler id, source hash) that failed to build or verify, with the reason.
_FAILED: dict[tuple[str, str], str] = {}
#: Index in C_FLAGS of the flag set that last worked, by compiler id.
_GOOD_FLAGS: dict[str, int] = {}
_LOCK = threading.Lock()


def cache_dir() -> Path:
    """Where compiled IK kernels are kept: ``$MANIP_CACHE_DIR/ik_kernel`` (next to
    :func:`manip.kinematics.batch.cache_dir`)."""
    return bf.cache_dir().parent / "ik_kernel"


def _load(path: Path) -> tuple[_Library | None, str]:
    try:
        lib = ctypes.CDLL(str(path))
        abi = lib.manip_dls_abi
        abi.restype = ctypes.c_int
        if abi() != _ABI:
            return None, f"{path}: ABI mismatch"
        return _Library(lib, path), ""
    except (OSError, AttributeError) as exc:
        return None, f"{path}: cannot load ({exc})"


def _compile(source: str, cmd: list[str], verify: Callable[[_Library], str]) -> _Library:
    """The library for ``source``: loaded, from the disk cache, or built; verified first.

    Raises:
        CompilationFailed: no flag set gave a library that loads and passes ``verify``.
    """
    errors = []
    compiler = bf._compiler_id(cmd)
    for index in range(_GOOD_FLAGS.get(compiler, 0), len(C_FLAGS)):
        flags = C_FLAGS[index]
        key_text = "\n".join([source, compiler, " ".join(flags), bf._cpu_id(), str(_ABI)])
        key = hashlib.sha256(key_text.encode()).hexdigest()[:32]
        if key in _LOADED:
            return _LOADED[key]
        path = cache_dir() / f"dls_{key}.so"
        if not path.exists():
            path, problem = bf._build(source, cmd, flags, path)
            if problem:
                errors.append(problem)
                continue
        library, problem = _load(path)
        if library is not None:
            problem = verify(library)
            problem = f"{path}: {problem}" if problem else ""
        if problem or library is None:
            errors.append(problem)
            try:
                path.unlink()
            except OSError:
                pass
            continue
        _GOOD_FLAGS[compiler] = index
        _LOADED[key] = library
        return library
    raise bf.CompilationFailed(
        "the C compiler could not build the batch IK kernel: " + "; ".join(errors)
    )


def _verify(library: _Library, model: pin.Model, frame_id: int, plan: _Plan) -> str:
    """Check a freshly loaded library: pose + Jacobian against Pinocchio, log3 against
    :func:`log3_batch` (including angles near 0 and π), and a few LM rows against the numpy
    backend (same path: equal iterations and status, q to 1e-9). ``""`` when all agree."""
    rng = np.random.default_rng(20261)
    Q = rng.normal(size=(5, model.nq))
    T, J = np.empty((5, 4, 4)), np.empty((5, 6, max(model.nv, 1)))
    library.fkj(Q.ctypes.data, T.ctypes.data, J.ctypes.data, 5)
    T_ref, J_ref = bf._jacobian_loop(model, model.createData(), frame_id, Q)
    problem = bf._disagreement(T, T_ref) or bf._disagreement(J[:, :, : model.nv], J_ref)
    if problem:
        return "pose/Jacobian: " + problem
    axes = rng.normal(size=(8, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = np.array([0.0, 1e-9, 0.3, 2.0, 3.0, np.pi - 1e-7, np.pi - 1e-12, np.pi])
    R = np.array([pin.exp3(a * t) for a, t in zip(axes, angles)])
    R = np.concatenate([R, np.diag([1.0, -1.0, -1.0])[None], np.eye(3)[None]])
    w, theta = np.empty((R.shape[0], 3)), np.empty(R.shape[0])
    library.log3(np.ascontiguousarray(R).ctypes.data, w.ctypes.data, theta.ctypes.data, len(R))
    w_ref, theta_ref = log3_batch(R)
    if not np.allclose(theta, theta_ref, rtol=0, atol=1e-12) or not np.allclose(
        w, w_ref, rtol=0, atol=1e-12
    ):
        return "log3 disagrees with the numpy reference"
    n = 4
    lo, hi = _finite_box(model, plan)
    Q0 = _unit_pairs(plan, rng.uniform(lo, hi, size=(n, model.nq)))
    Tt = bf.fk_batch(model, frame_id, _unit_pairs(plan, rng.uniform(lo, hi, (n, model.nq))),
                     cache={})
    for m in (6, 3):
        opt = _Options(m, _ONES6, lo, hi, 6, 1e-9, 1e-9, LAMBDA0, LAMBDA_SCALE)
        Qc, stats = Q0.copy(), np.empty((n, 4))
        code = library.dls(
            Tt.ctypes.data, Qc.ctypes.data, opt.packed().ctypes.data, None, None,
            stats.ctypes.data, n, int(m == 3),
        )
        if code != -1:
            return f"the kernel rejected valid rows (code {code})"
        Qn = Q0.copy()
        _prepare_rows(plan, Tt, Qn, opt)
        Qn, pos, ang, iters, status = _solve_numpy(model, frame_id, {}, plan, Tt, Qn, opt, None)
        same_path = np.array_equal(stats[:, 2], iters) and np.array_equal(stats[:, 3], status)
        if not same_path or not np.allclose(Qc, Qn, rtol=0, atol=1e-9):
            return f"LM iteration ({'position' if m == 3 else 'pose'}) disagrees with numpy"
        if not np.allclose(stats[:, :2], np.stack([pos, ang], axis=1), rtol=0, atol=1e-9):
            return "final errors disagree with numpy"
    return ""


def _finite_box(model: pin.Model, plan: _Plan) -> tuple[FloatArray, FloatArray]:
    """Limits with ±π where unbounded or huge (for sampling), ±1 on (cos, sin) pairs."""
    lo = np.array(model.lowerPositionLimit, dtype=float)
    hi = np.array(model.upperPositionLimit, dtype=float)
    wide = ~(np.abs(lo) < 100) | ~(np.abs(hi) < 100)
    lo[wide], hi[wide] = -np.pi, np.pi
    for i in plan.pairs:
        lo[i : i + 2], hi[i : i + 2] = -1.0, 1.0
    return lo, hi


def _unit_pairs(plan: _Plan, Q: FloatArray) -> FloatArray:
    """``Q`` with each (cos θ, sin θ) pair scaled to unit length (in place; for sampling)."""
    for i in plan.pairs:
        r = np.hypot(Q[:, i], Q[:, i + 1])
        Q[:, i] /= r
        Q[:, i + 1] /= r
    return Q


@dataclass
class _Solver:
    """Everything cached for one (model, frame): plan and compiled library."""

    model: pin.Model
    frame_id: int
    plan: _Plan
    library: _Library | None = None
    library_error: str | None = None
    #: (key, options, packed parameters) of the last call, reused when the key matches.
    last_options: tuple[Any, _Options, FloatArray] | None = None

    def compiled(self) -> _Library:
        """The compiled kernel.

        Raises:
            CompiledBackendError: unsupported joints, no compiler, or build/verify failure.
        """
        if self.library is not None:
            return self.library
        if self.library_error is not None:
            raise bf._backend_error(self.library_error)
        cmd = bf.find_compiler()
        if cmd is None:
            env = os.environ.get("CC")
            where = f"$CC={env!r} not found" if env else "none of cc, gcc, clang on PATH"
            raise bf.CompilerNotFound(
                f"no C compiler found for the compiled batch IK kernel ({where}); "
                "install one (e.g. apt install gcc), set $CC, or use backend='numpy'"
            )
        if self.plan.trace is None:
            self.library_error = (
                "the compiled batch IK kernel cannot trace this frame: "
                + (self.plan.unsupported or "a joint type batch_fk does not support")
            )
            raise bf.CompilationFailed(self.library_error)
        source = _c_source(self.plan)
        fail_key = (bf._compiler_id(cmd), hashlib.sha256(source.encode()).hexdigest())
        with _LOCK:
            if fail_key in _FAILED:
                self.library_error = _FAILED[fail_key]
                raise bf.CompilationFailed(self.library_error)
            model, frame_id, plan = self.model, self.frame_id, self.plan
            try:
                self.library = _compile(
                    source, cmd, lambda lib: _verify(lib, model, frame_id, plan)
                )
            except bf.CompilationFailed as exc:
                self.library_error = _FAILED[fail_key] = str(exc)
                raise
        return self.library


def _solver(model: pin.Model, frame_id: int, cache: dict[Any, Any]) -> _Solver:
    key = ("manip.ik.kernel", id(model), frame_id)
    solver = cache.get(key)
    if isinstance(solver, _Solver) and solver.model is model:
        return solver
    solver = _Solver(model, frame_id, _plan(model, frame_id))
    cache[key] = solver
    return solver


def compiled_available(model: pin.Model, frame_id: int, *, cache: dict[Any, Any]) -> bool:
    """Whether :func:`dls_batch` can run compiled code for this frame (compiling it if needed).

    Args:
        model: The Pinocchio model.
        frame_id: Index in ``model.frames``.
        cache: Per-process cache dict (``robot.cache``).
    """
    solver = _solver(model, bf._check_frame(model, frame_id), cache)
    try:
        solver.compiled()
    except bf.CompiledBackendError:
        return False
    return True


def row_bytes(nv: int, compiled: bool) -> float:
    """Bytes per row of :func:`dls_batch` at its peak, its inputs included: the compiled
    kernel's start copy, result and statistics (measured ≈ 390 for the PUMA 560 and the Panda,
    with the caller's starts and targets), or the numpy iteration's working arrays (≈ 3.8 KB at
    6 joints, 4.1 KB at 7)."""
    return 8.0 * (40 + 2 * nv) if compiled else 8.0 * (160 + 56 * nv)


def batch_bytes(
    model: pin.Model, frame_id: int, rows: float, *, cache: dict[Any, Any], backend: str = "auto"
) -> float:
    """Bytes :func:`dls_batch` takes for ``rows`` rows on the backend it will run (``"auto"``:
    the compiled one when it builds, which this may trigger)."""
    compiled = backend == "compiled" or (
        backend == "auto" and compiled_available(model, frame_id, cache=cache)
    )
    return float(rows) * row_bytes(int(model.nv), compiled)


# ---------------------------------------------------------------------- public API
#: Problems found by the row checks (C: ``manip_prepare``; numpy: :func:`_prepare_rows`).
_ROW_PROBLEMS = {
    1: "targets[{i}] is not finite",
    2: (
        "targets[{i}] is not a rigid transform (orthonormal rotation with det +1 to "
        f"{RIGID_TOLERANCE:g}, last row 0 0 0 1)"
    ),
    3: "q0[{i}] is not finite",
    4: "q0[{i}] has a (cos θ, sin θ) pair equal to (0, 0)",
}


def _row_error(code: int) -> InvalidInput:
    return InvalidInput(_ROW_PROBLEMS[code % 8].format(i=code // 8))


def _prepare_rows(plan: _Plan, Tt: FloatArray, Q: FloatArray, opt: _Options) -> None:
    """The C kernel's row checks and start projection, vectorised (``Q`` modified in place).

    Raises:
        InvalidInput: the first offending row, as the compiled kernel reports it.
    """
    n = Tt.shape[0]
    bad = np.zeros(n, dtype=np.int64)  # problem per row, 0 = fine
    finite = np.isfinite(Tt).all(axis=(1, 2))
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
        raise _row_error(8 * int(rows[0]) + int(bad[rows[0]]))


def _array(value: Any, name: str, shape: tuple[int | None, ...], copy: bool = False) -> (
    FloatArray
):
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


def _options(
    plan: _Plan,
    lower: ArrayLike,
    upper: ArrayLike,
    weights: ArrayLike | None,
    position_only: bool,
    max_iter: int,
    tol_position: float,
    tol_orientation: float,
    lambda0: float,
    lambda_scale: float,
) -> _Options:
    """Validated solver options.

    Raises:
        InvalidInput: naming the offending argument.
    """
    lo = _array(lower, "lower", (plan.nq,))
    hi = _array(upper, "upper", (plan.nq,))
    lim = plan.limited
    if np.isnan(lo).any() or np.isnan(hi).any() or np.any(lo[lim] > hi[lim]):
        raise InvalidInput("lower and upper must be numbers (±inf allowed) with lower <= upper")
    w = _ONES6 if weights is None else _array(weights, "weights", (6,))
    if not (np.isfinite(w).all() and (w > 0.0).all()):
        raise InvalidInput(f"weights must be finite and > 0, got {w}")
    if isinstance(max_iter, (bool, np.bool_)) or not isinstance(max_iter, (int, np.integer)):
        raise InvalidInput(f"max_iter must be an integer, got {quote(max_iter)}")
    if max_iter < 0:
        raise InvalidInput(f"max_iter must be >= 0, got {max_iter}")
    return _Options(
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


_ONES6 = np.ones(6)


def _groups(groups: ArrayLike | None, n: int) -> np.ndarray | None:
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


def _check_rows(rows: int, max_iter: int, nv: int, compiled: bool) -> None:
    """Refuse a batch whose iterations (rows × max_iter, each a pose and Jacobian) exceed the
    sample limit or whose working arrays (:func:`row_bytes`) exceed the memory limit."""
    iterations, nbytes = float(rows) * max(max_iter, 1), rows * row_bytes(nv, compiled)
    if not fits(iterations, nbytes):
        what = f"a batch IK of {rows:,} rows"
        require_count(iterations, f"IK iterations ({what} × {max_iter} steps)")
        require_memory(nbytes, what)


def dls_batch(
    model: pin.Model,
    frame_id: int,
    targets: ArrayLike,
    q0: ArrayLike,
    *,
    cache: dict[Any, Any],
    lower: ArrayLike,
    upper: ArrayLike,
    position_only: bool = False,
    weights: ArrayLike | None = None,
    max_iter: int = 100,
    tol_position: float = 1e-6,
    tol_orientation: float = 1e-6,
    lambda0: float = LAMBDA0,
    lambda_scale: float = LAMBDA_SCALE,
    groups: ArrayLike | None = None,
    backend: str = "auto",
) -> DLSBatchResult:
    """Damped least squares (Levenberg–Marquardt) IK of one frame for N independent rows.

    Row ``i`` drives the frame from ``q0[i]`` to ``targets[i]``; to solve one target from
    several seeds, repeat the target (and give the rows one ``groups`` label to stop at the first
    success). See the module docstring for the iteration, the stopping rules and measurements.

    Args:
        model: The Pinocchio model (not modified; must not change between calls sharing
            ``cache``).
        frame_id: Index of the frame in ``model.frames``.
        targets: Poses ``T_world_frame`` to reach, shape ``(N, 4, 4)`` [m] (proper rotations).
        q0: Start configurations, shape ``(N, nq)`` [rad] / [m]; projected into the limits
            first, ``(cos θ, sin θ)`` pairs of continuous and planar joints normalised.
        cache: A dict kept for the process (``robot.cache``): the traced chain, the batch FK
            evaluators and the loaded kernel.
        lower: Lower joint limits, shape ``(nq,)`` [rad] / [m] (``-inf`` allowed; ignored for
            the coordinates of joints with ``nq != nv``: continuous and planar joints).
        upper: Upper joint limits, shape ``(nq,)``, ``upper >= lower``.
        position_only: Solve for the frame origin only (3 equations): for arms that cannot
            orient the frame freely (e.g. a planar 2R arm) or when orientation does not matter.
        weights: Task-space weights ``(6,)``: the step minimises ``‖diag(w) e‖² + λ² ‖Δq‖²``
            with ``e = [Δp [m]; Δθ [rad]]``; default ones (1 m of position error counts as
            much as 1 rad of orientation error, fine for metre-sized arms). Must be > 0. The
            tolerances below are checked on the unweighted errors.
        max_iter: Trial steps per row (each one pose + Jacobian evaluation) [-].
        tol_position: Converged when ``‖Δp‖ <= tol_position`` [m] …
        tol_orientation: … and the residual rotation angle ``<= tol_orientation`` [rad].
        lambda0: Initial damping λ [m] (per row).
        lambda_scale: λ is divided by this after an accepted step and multiplied after a
            rejected one (> 1).
        groups: Optional integer label per row, ``(N,)``; rows with the same label ``>= 0``
            solve the same target from different seeds: once one converges, the others are
            not started (compiled) or stopped (numpy), with status :data:`GROUP_SOLVED`.
            ``-1``: no group.
        backend: ``"compiled"`` (generated C, one call for all rows), ``"numpy"`` (the same
            iteration vectorised over the rows still running) or ``"auto"`` (compiled when a
            C compiler is available, else numpy; never raises for a missing compiler).

    Returns:
        A :class:`DLSBatchResult`.

    Raises:
        InvalidInput: bad shapes, non-finite targets or configurations, a target that is not a
            rigid transform, NaN or crossed limits, non-positive weights or parameters, unknown
            backend, or (numpy backend) a joint type the kernel cannot integrate.
        ResourceLimitExceeded: rows × ``max_iter`` over the sample limit, or the rows' working
            arrays (:func:`row_bytes`) over the memory limit.
        CompilerNotFound: ``backend="compiled"`` and no C compiler.
        CompilationFailed: ``backend="compiled"`` and the kernel does not build or verify, or
            the frame is behind a joint type that batch_fk does not trace.
    """
    if not isinstance(backend, str) or backend not in BACKENDS:
        raise InvalidInput(
            f"unknown batch IK backend {quote(backend)} (valid: {', '.join(BACKENDS)})"
        )
    frame_id = bf._check_frame(model, frame_id)
    Tt = _array(targets, "targets", (None, 4, 4))
    n = Tt.shape[0]
    Q = _array(q0, "q0", (n, int(model.nq)), copy=True)
    solver = _solver(model, frame_id, cache)
    plan = solver.plan
    settings = (position_only, max_iter, tol_position, tol_orientation, lambda0, lambda_scale)
    try:  # the validated options of the last call, when nothing changed (saves ≈ 10 µs)
        lo = np.asarray(lower, dtype=np.float64)
        hi = np.asarray(upper, dtype=np.float64)
        w = None if weights is None else np.asarray(weights, dtype=np.float64)
        arrays = tuple(None if a is None else (a.shape, a.tobytes()) for a in (lo, hi, w))
        key: Any = (arrays, settings)
        hash(key)
    except (TypeError, ValueError):
        key = None
    last = solver.last_options
    if key is not None and last is not None and last[0] == key:
        opt, packed = last[1], last[2]
    else:
        opt = _options(plan, lower, upper, weights, *settings)
        packed = opt.packed()
        if key is not None:
            solver.last_options = (key, opt, packed)
    group = _groups(groups, n)
    library = None
    if backend != "numpy":
        try:
            library = solver.compiled()
        except bf.CompiledBackendError:
            if backend == "compiled":
                raise
    _check_rows(n, opt.max_iter, int(model.nv), library is not None)
    if library is not None:
        stats = np.zeros((n, 4))
        solved = None if group is None else np.zeros(int(group.max(initial=0)) + 1, np.uint8)
        code = library.dls(
            Tt.ctypes.data,
            Q.ctypes.data,
            packed.ctypes.data,
            None if group is None else group.ctypes.data,
            None if solved is None else solved.ctypes.data,
            stats.ctypes.data,
            n,
            int(opt.m == 3),
        )
        if code >= 0:
            raise _row_error(code)
        status = stats[:, 3].astype(np.int8)
        return DLSBatchResult(
            Q,
            stats[:, 0],
            stats[:, 1],
            stats[:, 2].astype(np.int64),
            status == CONVERGED,
            status,
            "compiled",
        )
    _prepare_rows(plan, Tt, Q, opt)
    if plan.unsupported:
        raise InvalidInput(plan.unsupported)
    if n == 0:
        empty = np.zeros(0)
        return DLSBatchResult(
            Q, empty, empty.copy(), np.zeros(0, np.int64), np.zeros(0, bool),
            np.zeros(0, np.int8), "numpy",
        )
    Q, pos, ang, iterations, status = _solve_numpy(model, frame_id, cache, plan, Tt, Q, opt, group)
    return DLSBatchResult(Q, pos, ang, iterations, status == CONVERGED, status, "numpy")
