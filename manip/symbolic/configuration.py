"""Configuration-space operations as CasADi expressions: ``q ⊕ v`` and ``q1 ⊖ q0``.

The joint-by-joint :func:`pinocchio.integrate` and :func:`pinocchio.difference` of the traced
joint families (:func:`manip.codegen.trace.traced_kind`): ``q + v`` for revolute and prismatic
coordinates, a continuous joint's ``(cos θ, sin θ)`` pair rotated (then first-order
renormalised, as Pinocchio does), the planar joint moved by the SE(2) exponential of
``(vx, vy, ω)`` in its moving frame (series below ``|ω| = 1e-4``, no cancellation). The mirror's
Jacobians are derivatives along this tangent ``v`` (not ``d/dq`` when ``nq ≠ nv``).
"""

from __future__ import annotations

from typing import Any

import casadi as ca
import pinocchio as pin

from manip.codegen.trace import traced_kind
from manip.errors import InvalidInput
from manip.model.joints import JointKind
from manip.symbolic.values import as_casadi, c_name, is_symbolic, numeric_out

__all__ = ["configuration_function", "apply"]


def configuration_function(model: pin.Model, kind: str, name: str) -> ca.Function:
    """The ``casadi.Function`` of one configuration-space operation of ``model``.

    Args:
        model: The Pinocchio model.
        kind: ``"integrate"`` (inputs ``q``, ``v``; output ``q_next``) or ``"difference"``
            (inputs ``q0``, ``q1``; output ``v``).
        name: The model's short name (part of the Function's name).

    Raises:
        UnsupportedJoint: a joint outside the traced families (naming it and its type).
    """
    nq, nv = int(model.nq), int(model.nv)
    q0 = ca.SX.sym("q", nq)
    if kind == "integrate":
        b = ca.SX.sym("v", nv)
    else:
        b = ca.SX.sym("q1", nq)
    out = []
    for j in range(1, int(model.njoints)):
        jk = traced_kind(model, j)
        joint = model.joints[j]
        iq, iv = int(joint.idx_q), int(joint.idx_v)
        if kind == "integrate":
            out.append(_integrate_joint(jk, q0[iq : iq + joint.nq], b[iv : iv + joint.nv]))
        else:
            out.append(_difference_joint(jk, q0[iq : iq + joint.nq], b[iq : iq + joint.nq]))
    names = ["q", "v"] if kind == "integrate" else ["q0", "q1"]
    result = ca.vertcat(*out) if out else ca.SX(0, 1)
    return ca.Function(
        c_name(f"{kind}_{name}"),
        [q0, b],
        [result],
        names,
        ["q_next" if kind == "integrate" else "v"],
    )


def apply(function: ca.Function, kind: str, a: Any, b: Any, sizes: tuple[int, int]) -> Any:
    """Evaluate a :func:`configuration_function` at numbers or expressions, answering in kind.

    Args:
        function: The operation's Function.
        kind: Its operation (for messages and argument names).
        a, b: Its two arguments (``SX``, ``MX``, ``DM`` or array-like).
        sizes: Their lengths.

    Returns:
        ``SX``/``MX`` for symbolic arguments, a numpy vector for numbers.

    Raises:
        InvalidInput: wrong sizes.
    """
    numeric = not (is_symbolic(a) or is_symbolic(b))
    a, b = as_casadi(a, "q"), as_casadi(b, "v" if kind == "integrate" else "q1")
    for x, n, what in ((a, sizes[0], "first"), (b, sizes[1], "second")):
        if x.numel() != n or min(x.shape) > 1:
            raise InvalidInput(f"{kind}: {what} argument must have {n} values, got {x.shape}")
    a, b = ca.reshape(a, -1, 1), ca.reshape(b, -1, 1)
    if isinstance(a, ca.MX) or isinstance(b, ca.MX):
        a, b = ca.MX(a), ca.MX(b)
    elif isinstance(a, ca.SX) or isinstance(b, ca.SX):
        a, b = ca.SX(a), ca.SX(b)
    out = function(a, b)
    return numeric_out(out, numeric)


def _sinc_terms(w: Any) -> tuple[Any, Any]:
    """``(sin w / w, (1 − cos w) / w)`` with series below |w| = 1e-4."""
    small = ca.fabs(w) < 1e-4
    w_safe = ca.if_else(small, 1.0, w)
    w2 = w * w
    a = ca.if_else(small, 1.0 - w2 / 6.0 * (1.0 - w2 / 20.0), ca.sin(w_safe) / w_safe)
    half = ca.sin(0.5 * w_safe)  # 1 − cos w = 2 sin²(w/2), without cancellation
    b = ca.if_else(small, w / 2.0 * (1.0 - w2 / 12.0), 2.0 * half * half / w_safe)
    return a, b


def _integrate_joint(kind: JointKind, q: ca.SX, v: ca.SX) -> ca.SX:
    if kind.family == "continuous":
        c, s, w = q[0], q[1], v[0]
        cw, sw = ca.cos(w), ca.sin(w)
        out = ca.vertcat(c * cw - s * sw, s * cw + c * sw)
        return out * ((3.0 - ca.dot(out, out)) / 2.0)
    if kind.family == "planar":
        x, y, c, s = q[0], q[1], q[2], q[3]
        vx, vy, w = v[0], v[1], v[2]
        a, b = _sinc_terms(w)
        tx, ty = a * vx - b * vy, b * vx + a * vy  # V(ω) · (vx, vy)
        cw, sw = ca.cos(w), ca.sin(w)
        return ca.vertcat(
            x + c * tx - s * ty, y + s * tx + c * ty, c * cw - s * sw, s * cw + c * sw
        )
    return q + v


def _difference_joint(kind: JointKind, q0: ca.SX, q1: ca.SX) -> ca.SX:
    if kind.family == "continuous":
        c0, s0, c1, s1 = q0[0], q0[1], q1[0], q1[1]
        return ca.atan2(c0 * s1 - s0 * c1, c0 * c1 + s0 * s1)
    if kind.family == "planar":
        c0, s0, c1, s1 = q0[2], q0[3], q1[2], q1[3]
        w = ca.atan2(c0 * s1 - s0 * c1, c0 * c1 + s0 * s1)
        dx, dy = q1[0] - q0[0], q1[1] - q0[1]
        tx, ty = c0 * dx + s0 * dy, -s0 * dx + c0 * dy  # R0ᵀ (t1 − t0)
        # V(ω)⁻¹ = [[h, ω/2], [−ω/2, h]], h = (ω/2) cot(ω/2) = 1 − ω²/12 − ω⁴/720 − …
        small = ca.fabs(w) < 1e-4
        w_safe = ca.if_else(small, 1.0, w)
        w2 = w * w
        h = ca.if_else(
            small,
            1.0 - w2 / 12.0 * (1.0 + w2 / 60.0),
            0.5 * w_safe * ca.cos(0.5 * w_safe) / ca.sin(0.5 * w_safe),
        )
        return ca.vertcat(h * tx + 0.5 * w * ty, -0.5 * w * tx + h * ty, w)
    return q1 - q0
