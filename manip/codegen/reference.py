"""Pinocchio's answers for batches of configurations, and the checks of compiled kinematic
kernels against them (the toolchain's verify hooks: a kernel that disagrees is never used).

The loops are also the fallback of batch FK for frames behind joints the trace does not support.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from manip.codegen.batch_kernel import Kernel
from manip.spatial import FloatArray

__all__ = [
    "pose_loop",
    "jacobian_loop",
    "disagreement",
    "check_pose_kernel",
    "check_jacobian_kernel",
]


def pose_loop(model: pin.Model, data: pin.Data, frame_id: int, Q: FloatArray) -> FloatArray:
    """Poses ``(N, 4, 4)`` of a frame by a loop over :func:`pinocchio.forwardKinematics` and
    :func:`pinocchio.updateFramePlacement` (the reference and the fallback)."""
    out = np.empty((Q.shape[0], 4, 4))
    fk, update = pin.forwardKinematics, pin.updateFramePlacement
    for i in range(Q.shape[0]):
        fk(model, data, Q[i])
        out[i] = update(model, data, frame_id).homogeneous
    return out


def jacobian_loop(
    model: pin.Model, data: pin.Data, frame_id: int, Q: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """Poses ``(N, 4, 4)`` and LOCAL_WORLD_ALIGNED Jacobians ``(N, 6, nv)`` of a frame by a loop
    over :func:`pinocchio.computeFrameJacobian`."""
    T = np.empty((Q.shape[0], 4, 4))
    J = np.empty((Q.shape[0], 6, model.nv))
    jacobian, aligned, oMf = pin.computeFrameJacobian, pin.LOCAL_WORLD_ALIGNED, data.oMf
    rows = J[:, :, 0] if model.nv == 1 else J  # Pinocchio returns a (6,) array when nv = 1
    for i in range(Q.shape[0]):
        rows[i] = jacobian(model, data, Q[i], frame_id, aligned)  # also updates oMf[frame_id]
        T[i] = oMf[frame_id].homogeneous
    return T, J


def disagreement(out: FloatArray, ref: FloatArray) -> str:
    """``""`` when ``out`` equals ``ref`` to a relative 1e-10 (``|Δ| / (1 + |ref|)``), else a
    message saying by how much the compiled kernel disagrees with Pinocchio."""
    err = float(np.max(np.abs(out - ref) / (1.0 + np.abs(ref)), initial=0.0))
    if not err <= 1e-10:
        return f"compiled kernel disagrees with Pinocchio (relative error {err:.3g})"
    return ""


def check_pose_kernel(kernel: Kernel, model: pin.Model, frame_id: int) -> str:
    """Compare a compiled pose kernel with Pinocchio at a few configurations (``""``: agrees).

    The check run before a pose kernel is first used (the compiled backend's verify hook).
    """
    Q = np.random.default_rng(12345).normal(size=(5, model.nq))
    out = np.empty((5, 4, 4))
    kernel(Q, [out])
    return disagreement(out, pose_loop(model, model.createData(), frame_id, Q))


def check_jacobian_kernel(kernel: Kernel, model: pin.Model, frame_id: int) -> str:
    """Compare a compiled pose + Jacobian kernel with :func:`pinocchio.computeFrameJacobian` at a
    few configurations (``""``: agrees); the verify hook of the Jacobian kernels."""
    Q = np.random.default_rng(12345).normal(size=(5, model.nq))
    T, J = np.empty((5, 4, 4)), np.empty((5, 6, model.nv))
    kernel(Q, [T, J])
    T_ref, J_ref = jacobian_loop(model, model.createData(), frame_id, Q)
    return disagreement(T, T_ref) or disagreement(J, J_ref)
