"""The fast IK solver: batch damped-least-squares IK of one frame, N independent rows in one
compiled call.

:func:`dls_batch` drives one frame of a Pinocchio model from ``q0[i]`` to ``targets[i]`` for every
row ``i`` independently, by Levenberg–Marquardt on the pose error. To solve one target from
several seeds, repeat the target and give the rows one ``groups`` label: the first row that
converges stops the others. The compiled kernel runs every row in one C call; the numpy backend
runs the same iteration vectorised over the rows still running.

The iteration (identical in both backends and in the test suite's Pinocchio reference):

* Error ``e = [p_t − p; log3(R_t Rᵀ)]`` [m; rad], both in world axes (``m = 6`` rows; with
  ``position_only`` only the first 3); ``f = ‖diag(w) e‖²`` with task weights ``w`` (default
  ones). The Jacobian is the frame's LOCAL_WORLD_ALIGNED one, traced with the pose by
  :mod:`manip.codegen.trace` (straight-line code, constants folded).
* log3: ``θ = atan2(‖v‖/2, (tr R − 1)/2)`` (cosine clamped) with ``v`` the antisymmetric part;
  vector ``θ/(2 sin θ) · v``, or, when ``cos θ <`` :data:`LOG3_SYMMETRIC_BELOW`, ``θ a`` with the
  axis from the symmetric part (largest diagonal entry first, sign from ``v``), so it is exact
  from 0 to π (:func:`log3_batch`). ``atan2`` rather than ``acos`` of the trace: ``acos`` loses
  half the digits below ≈ 1e-4 rad, which matters with 1e-6 rad tolerances.
* Step: ``Jw = diag(w) J``, solve ``(Jw Jwᵀ + λ² I) y = diag(w) e`` by an ``m × m``
  ``L D Lᵀ`` factorisation (no square roots), ``Δq = Jwᵀ y``. Clamping loop: a joint whose
  limited coordinate would leave ``[lower, upper]`` is moved exactly onto the limit, its
  column removed (``Jw Jwᵀ`` downdated,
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

Backends. ``"compiled"``: the C source (:mod:`~manip.ik.fast.c_source`: pose + Jacobian from
:func:`manip.codegen.c_emit.c_point_statements`, log3, the clamped LM step with fixed-size
``L D Lᵀ``, integration, row checks, the whole-target entry) is built by
:mod:`manip.codegen.toolchain` with the system C compiler (``$CC`` or ``cc``/``gcc``/``clang``;
flag sets :data:`C_FLAGS`), cached in ``$MANIP_CACHE_DIR/ik_kernel`` under a hash of the
source, the compiler, the flags and the processor, loaded once per process, and verified before
first use (:mod:`~manip.ik.fast.build`: pose and Jacobian against Pinocchio, log3 near 0 and π
against :func:`log3_batch`, a few LM rows against the numpy backend: same decisions, q to 1e-9;
the whole-target entry against the row entry). ``"numpy"``
(:mod:`~manip.ik.fast.numpy_backend`): the same iteration, one vectorised step per iteration
over the active rows, with poses and Jacobians from
:func:`manip.kinematics.batch.jacobian_batch` (compiled when available, else its numpy program).
``"auto"``: compiled when it builds, else numpy, silently. Frames behind a joint type other than
those above (spherical, free-flyer, …) are refused with :class:`~manip.errors.InvalidInput`. Rows
that do not converge near a limit or a singularity amplify rounding by ≈ 1/λ², so the backends can
end such rows at slightly different ``q``; converged rows agree to ≈ 1e-13.

Whole targets (:mod:`~manip.ik.fast.targets`): each target from its start, then from a table
of restart seeds in order until one converges inside the limits, in one call; the target is
checked in C with :func:`manip.spatial.check_transform`'s rules, and the errors the kernel
reports for the returned configuration (from its verified FK) are the success check of
:func:`manip.ik.solve` and :func:`manip.ik.solve_batch`.

Modules: :mod:`~manip.ik.fast.plan` (what is known of a model and frame),
:mod:`~manip.ik.fast.options` (parameters and row checks), :mod:`~manip.ik.fast.log3`,
:mod:`~manip.ik.fast.numpy_backend`, :mod:`~manip.ik.fast.c_source`, :mod:`~manip.ik.fast.build`,
:mod:`~manip.ik.fast.result`, :mod:`~manip.ik.fast.solver` (:func:`dls_batch`) and
:mod:`~manip.ik.fast.targets` (:class:`TargetSolver`). Measurements
are in ``benchmarks/README.md``.
"""

from __future__ import annotations

from manip.ik.fast.build import C_FLAGS, cache_dir
from manip.ik.fast.log3 import LOG3_SYMMETRIC_BELOW, log3_batch
from manip.ik.fast.options import LAMBDA0, LAMBDA_MAX, LAMBDA_MIN, LAMBDA_SCALE, RIGID_TOLERANCE
from manip.ik.fast.result import (
    CONVERGED,
    GROUP_SOLVED,
    MAX_ITER,
    STALLED,
    STATUS_NAMES,
    DLSBatchResult,
)
from manip.ik.fast.solver import BACKENDS, batch_bytes, compiled_available, dls_batch, row_bytes
from manip.ik.fast.targets import TargetSolver, TargetsResult, target_solver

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
    "LOG3_SYMMETRIC_BELOW",
    "C_FLAGS",
    "DLSBatchResult",
    "dls_batch",
    "compiled_available",
    "row_bytes",
    "batch_bytes",
    "log3_batch",
    "cache_dir",
    "RIGID_TOLERANCE",
    "TargetSolver",
    "TargetsResult",
    "target_solver",
]
