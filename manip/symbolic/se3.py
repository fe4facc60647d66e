"""Rotations and pose errors as CasADi expressions: the Lie-group helpers of the mirror.

``skew``/``vee`` (the cross-product matrix and back), ``log3`` (the rotation vector, robust at
0 and π), the orientation and pose errors an IK cost is built on, and the inverse left Jacobian
of SO(3) that turns the aligned frame Jacobian into the derivative of the ``log3`` error. Each
takes ``SX``, ``MX``, ``DM`` or numbers and answers in kind (numpy for numbers); branches are
``if_else`` nodes, so every result is an expression CasADi differentiates.
"""

from __future__ import annotations

from typing import Any

import casadi as ca

from manip.errors import InvalidInput
from manip.symbolic.values import CasadiType, as_casadi, is_symbolic, numeric_out

__all__ = [
    "skew",
    "vee",
    "log3",
    "rotation_error",
    "pose_error",
    "left_jacobian_inverse",
]


def skew(w: CasadiType) -> CasadiType:
    """The cross-product matrix ``[w]×`` of a 3-vector (``skew(a) @ b == a × b``)."""
    w = as_casadi(w, "w")
    if w.numel() != 3:
        raise InvalidInput(f"skew: expected a 3-vector, got shape {w.shape}")
    S = type(w)(3, 3)
    S[0, 1], S[0, 2] = -w[2], w[1]
    S[1, 0], S[1, 2] = w[2], -w[0]
    S[2, 0], S[2, 1] = -w[1], w[0]
    return S


def vee(M: CasadiType) -> CasadiType:
    """The vector ``w`` of a skew-symmetric 3×3 matrix ``[w]×`` (antisymmetric part used)."""
    M = as_casadi(M, "M")
    if M.shape != (3, 3):
        raise InvalidInput(f"vee: expected a 3×3 matrix, got shape {M.shape}")
    return 0.5 * ca.vertcat(M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1])


def log3(R: Any) -> Any:
    """The rotation vector ``θ a`` of a rotation matrix (the inverse of ``exp3``), θ ∈ [0, π].

    Robust everywhere: near 0 a series in ``sin² θ`` (no ``0/0``), in the middle ``θ/sin θ ·
    vee(R)``, near π (``cos θ < −0.9``) the axis from the symmetric part ``(R + Rᵀ)/2 − cos θ·I =
    (1 − cos θ) a aᵀ`` (the largest diagonal entry picks the well-conditioned column), signed to
    agree with ``vee(R)``; ``θ = atan2(sin θ, cos θ)`` throughout. Branches are ``if_else``
    nodes, so the result is an expression CasADi differentiates (the derivative is that of the
    branch taken; at exactly π the sign of the axis is arbitrary, as for any logarithm).

    Args:
        R: A rotation, 3×3 (``SX``, ``MX``, ``DM`` or array-like).

    Returns:
        The rotation vector [rad], 3×1 of the same CasADi type (a numpy array for numeric input).
    """
    numeric = not is_symbolic(R)
    R = as_casadi(R, "R")
    if R.shape != (3, 3):
        raise InvalidInput(f"log3: expected a 3×3 rotation, got shape {R.shape}")
    v = vee(R)  # sin θ · a
    c = ca.fmin(ca.fmax(0.5 * (R[0, 0] + R[1, 1] + R[2, 2] - 1.0), -1.0), 1.0)
    s2 = ca.dot(v, v)
    small = ca.logic_and(c > 0.0, s2 < 1e-6)
    near_pi = c < -0.9
    # Each branch reads inputs made harmless where it is not taken, so that neither its value
    # nor its derivative is inf/NaN there (if_else would pass 0 · NaN on).
    # Small: θ / sin θ = asin(s)/s = 1 + s²/6 + 3 s⁴/40 + 5 s⁶/112 + … (s < 1e-3: error < 1e-19).
    k_small = 1.0 + s2 * (1.0 / 6.0 + s2 * (3.0 / 40.0))
    # Middle: θ / sin θ with sin θ ≥ 1e-3 (or ≥ 0.43 when cos θ < 0).
    s_mid = ca.sqrt(ca.if_else(ca.logic_or(small, near_pi), 1.0, s2))
    k_mid = ca.atan2(s_mid, c) / s_mid
    # Near π: a aᵀ = (sym(R) − c I)/(1 − c); the column of the largest diagonal entry (≥ 1/3).
    c_pi = ca.if_else(near_pi, c, -1.0)
    theta_pi = ca.atan2(ca.sqrt(ca.if_else(near_pi, s2, 0.0)), c_pi)
    sym = ca.if_else(near_pi, 0.5 * (R + R.T), -type(R).eye(3))
    one_minus_c = 1.0 - c_pi  # ≥ 1.9
    d = [(sym[i, i] - c_pi) / one_minus_c for i in range(3)]
    candidates = []
    for k in range(3):
        ak = ca.sqrt(ca.fmax(d[k], 0.25))  # the picked one is ≥ 1/3: unchanged
        col = [sym[i, k] / (one_minus_c * ak) if i != k else ak for i in range(3)]
        candidates.append(ca.vertcat(*col))
    pick_0 = ca.logic_and(d[0] >= d[1], d[0] >= d[2])
    pick_1 = d[1] >= d[2]
    axis = ca.if_else(pick_0, candidates[0], ca.if_else(pick_1, candidates[1], candidates[2]))
    axis = ca.if_else(ca.dot(axis, v) < 0.0, -axis, axis)
    w = ca.if_else(near_pi, theta_pi * axis, ca.if_else(small, k_small, k_mid) * v)
    return numeric_out(w, numeric)


def rotation_error(R: Any, R_target: Any, *, method: str = "log") -> Any:
    """Orientation error of ``R`` from ``R_target``, in world axes.

    ``method="log"``: ``log3(R · R_targetᵀ)``, the rotation vector [rad] that takes
    ``R_target`` to ``R`` (its norm is the angle between them; exact and robust at 0 and π).
    ``method="vee"``: ``vee(R · R_targetᵀ) = sin θ · a``, smooth everywhere and cheaper, equal to
    the log to second order near 0, but zero at θ = π too (a cost built on it has a spurious
    stationary point at the opposite orientation).

    Either pairs with the ``"aligned"`` Jacobian: for the angular velocity ω in world axes,
    d/dt ``log3(R R_tᵀ) = J_l⁻¹ ω`` (:func:`left_jacobian_inverse`), ``= ω`` at the target.

    Args:
        R: Rotation 3×3 (``SX``/``MX``/``DM``/array-like).
        R_target: Target rotation 3×3 (numeric or symbolic).
        method: ``"log"`` or ``"vee"``.

    Returns:
        The error vector 3×1 [rad] (numpy for numeric inputs).

    Raises:
        InvalidInput: unknown method or wrong shapes.
    """
    numeric = not (is_symbolic(R) or is_symbolic(R_target))
    R, R_target = as_casadi(R, "R"), as_casadi(R_target, "R_target")
    if R.shape != (3, 3) or R_target.shape != (3, 3):
        raise InvalidInput(
            f"rotation_error: expected 3×3 rotations, got {R.shape}, {R_target.shape}"
        )
    E = ca.mtimes(R, R_target.T)
    if method == "log":
        out = log3(E)
    elif method == "vee":
        out = vee(E)
    else:
        raise InvalidInput(f"unknown rotation error method {method!r} (valid: log, vee)")
    return numeric_out(out, numeric)


def pose_error(T: Any, T_target: Any, *, method: str = "log") -> Any:
    """The 6-vector error of a pose from a target: ``[p − p_target; rotation_error(R, R_t)]``.

    Linear part first, both in world axes, matching the rows of the ``"aligned"`` Jacobian.

    Args:
        T: Pose 4×4 (``SX``/``MX``/``DM``/array-like) [m].
        T_target: Target pose 4×4 [m].
        method: Orientation error, as in :func:`rotation_error`.

    Returns:
        The error 6×1: [m] then [rad] (numpy for numeric inputs).
    """
    numeric = not (is_symbolic(T) or is_symbolic(T_target))
    T, T_target = as_casadi(T, "T"), as_casadi(T_target, "T_target")
    if T.shape != (4, 4) or T_target.shape != (4, 4):
        raise InvalidInput(f"pose_error: expected 4×4 poses, got {T.shape}, {T_target.shape}")
    out = ca.vertcat(
        T[:3, 3] - T_target[:3, 3],
        rotation_error(T[:3, :3], T_target[:3, :3], method=method),
    )
    return numeric_out(out, numeric)


def left_jacobian_inverse(w: Any) -> Any:
    """The inverse left Jacobian of SO(3) at the rotation vector ``w``.

    ``d log3(exp([δ]×) exp([w]×)) / dδ`` at δ = 0: ``I − ½[w]× + k(θ)[w]×²`` with
    ``k = 1/θ² − cot(θ/2)/(2θ)`` (a series below θ = 1e-3, smooth up to θ = π).

    Args:
        w: Rotation vector 3×1 [rad].

    Returns:
        3×3 matrix of the same CasADi type (numpy for numeric input).
    """
    numeric = not is_symbolic(w)
    w = as_casadi(w, "w")
    t2 = ca.dot(w, w)
    small = t2 < 1e-6
    t2_safe = ca.if_else(small, 1.0, t2)
    theta = ca.sqrt(t2_safe)
    half = 0.5 * theta
    k_big = 1.0 / t2_safe - ca.cos(half) / (2.0 * theta * ca.sin(half))
    k_small = 1.0 / 12.0 + t2 * (1.0 / 720.0 + t2 * (1.0 / 30240.0))
    k = ca.if_else(small, k_small, k_big)
    S = skew(w)
    out = type(S).eye(3) - 0.5 * S + k * ca.mtimes(S, S)
    return numeric_out(out, numeric)
