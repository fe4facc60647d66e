"""What both backends of the batch DLS solver know about one (model, frame): the joints that
support the frame and how to integrate them, which coordinates have limits, the (cos θ, sin θ)
pairs, and the traced pose + Jacobian."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from manip.codegen.trace import Trace, UnsupportedJoint, trace_frame, traced_kind
from manip.safety import quote

__all__ = ["INTEGRABLE", "PathJoint", "Plan", "make_plan", "limited_velocities"]

#: Joint families whose integration ``q ⊕ Δq`` the backends implement (see :func:`make_plan`).
INTEGRABLE = ("revolute", "continuous", "prismatic", "translation", "planar")


@dataclass
class PathJoint:
    """A joint that supports the frame: family and coordinate / velocity indices."""

    family: str
    idx_q: int
    idx_v: int


@dataclass
class Plan:
    """What both backends need to know about (model, frame).

    Attributes:
        nq: Configuration coordinates of the model.
        nv: Degrees of freedom of the model.
        path: The joints that support the frame, root first (those :data:`INTEGRABLE`).
        limited: ``(nq,)`` bool: the coordinates clipped to the limits (joints with
            ``nq == nv``).
        pairs: First index of each ``(cos θ, sin θ)`` pair (normalised at the start).
        trace: The pose + Jacobian trace, or ``None`` when :attr:`unsupported`.
        unsupported: ``""``, or why the path cannot be integrated here.
    """

    nq: int
    nv: int
    path: list[PathJoint]
    limited: np.ndarray  # (nq,) bool: coordinates clipped to the limits (joints with nq == nv)
    pairs: list[int]  # first index of each (cos θ, sin θ) pair (normalised at the start)
    trace: Trace | None  # the pose + Jacobian trace (manip.codegen.trace), or None
    unsupported: str  # "" or why the path cannot be integrated here

def make_plan(model: pin.Model, frame_id: int) -> Plan:
    """The :class:`Plan` of a frame (``frame_id`` already checked).

    A joint of another family than :data:`INTEGRABLE` on the path (or a continuous joint about
    an unaligned axis, whose ``(cos θ, sin θ)`` pair is not normalised here) leaves the plan
    without a trace and with the reason in :attr:`Plan.unsupported`.
    """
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
    path: list[PathJoint] = []
    unsupported = ""
    parent = int(model.frames[frame_id].parentJoint)
    for j in [int(j) for j in model.supports[parent]][1:]:
        joint = model.joints[j]
        short = joint.shortname().removeprefix("JointModel")
        try:
            kind = traced_kind(model, j)
        except UnsupportedJoint:
            kind = None
        family = None
        if kind is not None and (kind.family != "continuous" or kind.aligned):
            family = kind.family
        if family not in INTEGRABLE:
            unsupported = unsupported or (
                f"joint {quote(model.names[j])} ({short}) supports frame "
                f"{quote(model.frames[frame_id].name)}; dls_batch handles revolute, continuous, "
                "prismatic, translation and planar joints"
            )
            continue
        path.append(PathJoint(str(family), int(joint.idx_q), int(joint.idx_v)))
    trace = None
    if not unsupported:
        try:
            trace = trace_frame(model, frame_id, jacobian=True)
        except UnsupportedJoint:
            trace = None
    return Plan(nq, nv, path, limited, pairs, trace, unsupported)


def limited_velocities(plan: Plan) -> list[int]:
    """Per velocity index: the coordinate it moves when that coordinate has limits, else -1."""
    vq = [-1] * max(plan.nv, 1)
    for joint in plan.path:
        if joint.family in ("revolute", "prismatic", "translation"):
            for k in range(3 if joint.family == "translation" else 1):
                vq[joint.idx_v + k] = joint.idx_q + k
    return vq
