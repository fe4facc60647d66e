"""What the vectorised and compiled closed forms need of one robot and target frame, computed
once: the constant transforms on either side of the target, the table's constants, the values
of joints a singular target leaves free, the joint offsets, the limits and the wrapping rule, and
the same numbers packed into one array for the compiled kernel (:data:`FIELDS`).

A plan is cached in ``robot.cache`` per requested frame (:func:`analytic_plan`)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from manip.errors import InvalidInput
from manip.ik.analytic.elementary import (
    free_joint_value,
    inverse_transform,
    offset_xz,
    rx_transform,
)
from manip.ik.analytic.pieper import PieperArm
from manip.ik.analytic.structure import (
    STRUCTURE_TOL,
    analytic_reason,
    frame_offset,
    robot_structure,
)
from manip.model.context import CacheSlot
from manip.model.robot import Robot
from manip.spatial import FloatArray

__all__ = [
    "MAX_NQ",
    "KIND_CODES",
    "CASE_CODES",
    "FIELDS",
    "OFFSETS",
    "K_SIZE",
    "PLAN",
    "AnalyticPlan",
    "analytic_plan",
    "branch_count",
]

#: Joints of the largest closed form (Pieper, Stanford).
MAX_NQ = 6

#: The kind of closed form, as the compiled kernel numbers it.
KIND_CODES = {"pieper": 0, "stanford": 1, "planar2r": 2, "planar3r": 3}
#: Craig's three cases of the wrist-centre equations (:attr:`PieperArm.case`).
CASE_CODES = {"a1=0": 0, "sa1=0": 1, "general": 2}

#: The packed constants, in order: (name, number of doubles).
FIELDS: tuple[tuple[str, int], ...] = (
    ("kind", 1),
    ("case", 1),
    ("nq", 1),
    ("degree", 1),  # prismatic joint 3: degree of the polynomial in d3
    ("scale_x", 1),  # prismatic joint 3: the unit of its polynomial [m]
    ("left", 16),  # ^0'_6' T = left · ^B_F T · right
    ("right", 16),
    ("alpha1", 1),
    ("a1", 1),
    ("d2", 1),
    ("alpha2", 1),
    ("a2", 1),
    ("d3", 1),
    ("theta3", 1),
    ("alpha3", 1),
    ("a3", 1),
    ("d4", 1),
    ("alpha4", 1),
    ("alpha5", 1),
    ("free", 3),  # total θ1, θ2, θ4 given when that joint is free
    ("offset", MAX_NQ),  # subtracted from the total joint values
    ("planar", 6),  # l1, l2, σ2, σ3, β of a planar arm (2R: l2 and β from the tool point)
    ("lower", MAX_NQ),
    ("upper", MAX_NQ),
    ("wrap", MAX_NQ),  # 0: not an angle, 1: an angle with limits, 2: an angle without
)


def _offsets() -> dict[str, int]:
    out, at = {}, 0
    for name, size in FIELDS:
        out[name] = at
        at += size
    out["_size"] = at
    return out


#: Index of each field in the packed array.
OFFSETS = _offsets()
#: Length of the packed array.
K_SIZE = OFFSETS.pop("_size")


def branch_count(kind: str) -> int:
    """Branch slots of a closed form: 8 (shoulder × elbow × wrist) for Pieper and Stanford arms,
    2 (elbow up and down) for planar arms."""
    return 8 if kind in ("pieper", "stanford") else 2


@dataclass(frozen=True)
class AnalyticPlan:
    """One robot's closed form for one target frame, ready to evaluate.

    Attributes:
        kind: One of :data:`~manip.ik.analytic.structure.ANALYTIC_KINDS`.
        frame: The target frame's name.
        frame_id: Its index in ``robot.model.frames``.
        nq: Number of joints.
        branches: Branch slots per target (:func:`branch_count`).
        left: ``(^B_0 T · pre)⁻¹``: moves the target into the frame where the chain starts with
            ``R_Z(θ1)`` (``pre`` = the constant factors of ``^0_1 T``).
        right: The constant transform after the target: ``(^N_F T)⁻¹`` then, for Pieper arms,
            ``D_Z(−d6)`` (the wrist centre).
        arm: The table's constants (Pieper and Stanford arms), else ``None``.
        planar: ``(l1, l2, σ2, σ3, β, 0)`` of a planar arm (see
            :mod:`~manip.ik.analytic.vector_planar`), else zeros.
        free: Total values of joints 1, 2 and 4 when a singular target leaves them free.
        offset: Subtracted from the total joint values (``θ`` of revolute rows, ``d`` of a
            prismatic row).
        revolute: Which joints are angles (compared modulo 2π).
        lower: Joint lower limits [rad] / [m].
        upper: Joint upper limits.
        wrap: Per joint: 0 not an angle, 1 an angle with finite limits, 2 an angle without
            (the columns :meth:`~manip.model.configuration_space.ConfigurationSpace.wrap`
            shifts).
        position_only: Only the position is solved and checked (planar 2R).
        degree: Prismatic joint 3: degree of the wrist-centre polynomial in ``d3`` (else 0).
        scale_x: Prismatic joint 3: the unit [m] the polynomial is written in (else 1).
    """

    kind: str
    frame: str
    frame_id: int
    nq: int
    branches: int
    left: FloatArray
    right: FloatArray
    arm: PieperArm | None
    planar: FloatArray
    free: FloatArray
    offset: FloatArray
    revolute: np.ndarray
    lower: FloatArray
    upper: FloatArray
    wrap: np.ndarray
    position_only: bool
    degree: int
    scale_x: float

    @property
    def case(self) -> str:
        """Craig's case of a Pieper or Stanford arm (``""`` for planar arms)."""
        return self.arm.case if self.arm is not None else ""

    def packed(self) -> FloatArray:
        """All of it as one new float array of :data:`K_SIZE` (layout :data:`FIELDS`), for the
        compiled kernel."""
        K = np.zeros(K_SIZE)

        def put(name: str, value: object) -> None:
            flat = np.ravel(np.asarray(value, dtype=float))
            K[OFFSETS[name] : OFFSETS[name] + flat.size] = flat

        put("kind", KIND_CODES[self.kind])
        if self.arm is not None:
            put("case", CASE_CODES[self.arm.case])
            for name in (
                "alpha1", "a1", "d2", "alpha2", "a2", "d3", "theta3", "alpha3", "a3", "d4",
                "alpha4", "alpha5",
            ):  # fmt: skip
                put(name, getattr(self.arm, name))
        for name in ("nq", "degree", "scale_x", "left", "right", "free", "offset", "planar"):
            put(name, getattr(self, name))
        for name in ("lower", "upper", "wrap"):
            put(name, getattr(self, name))
        return K


#: The plan of each requested frame (``None``: the tool frame) in ``robot.cache``.
PLAN: CacheSlot[AnalyticPlan] = CacheSlot("ik.analytic.plan")


def analytic_plan(robot: Robot, frame: str | None = None) -> AnalyticPlan:
    """The :class:`AnalyticPlan` of ``robot`` for ``frame`` (cached in ``robot.cache``).

    Raises:
        InvalidInput: the robot or frame has no closed form (the message says why).
        FrameNotFound: unknown frame.
    """
    plan = robot.cache.get(PLAN(frame))
    if plan is None:
        plan = robot.cache.get_or_build(PLAN(frame), lambda: _build(robot, frame))
    return plan


def _build(robot: Robot, frame: str | None) -> AnalyticPlan:
    structure = robot_structure(robot)
    table = structure.table
    if structure.kind is None or table is None:
        raise InvalidInput(f"{robot.name}: no closed-form inverse kinematics: {structure.reason}")
    XNF = frame_offset(robot, table, frame)
    if XNF is None:
        raise InvalidInput(f"{robot.name}: {analytic_reason(robot, frame)}")
    fid = robot.frame_id(frame)
    kind = structure.kind
    L = table.links
    nq = len(L)
    if robot.nq != nq:
        raise InvalidInput(f"{robot.name}: {robot.nq} coordinates for {nq} D-H joints")
    lower, upper = robot.lower, robot.upper
    revolute = np.array([link.is_revolute for link in L])
    limited = np.isfinite(lower) & np.isfinite(upper)
    wrap = np.where(revolute, np.where(limited, 1, 2), 0)
    pre = rx_transform(L[0].alpha) @ offset_xz(x=L[0].a) @ offset_xz(z=L[0].d)
    left = inverse_transform(pre) @ inverse_transform(table.base)
    arm: PieperArm | None = None
    planar = np.zeros(6)
    degree, scale_x = 0, 1.0
    offset = np.array([link.theta if link.is_revolute else link.d for link in L])
    free = np.zeros(3)
    if kind in ("pieper", "stanford"):
        arm = PieperArm.of(table)
        right = inverse_transform(XNF) @ offset_xz(z=-L[5].d)
        free = np.array(
            [
                L[0].theta + free_joint_value(lower[0], upper[0]),
                L[1].theta + free_joint_value(lower[1], upper[1]),
                L[3].theta + free_joint_value(lower[3], upper[3]),
            ]
        )
        if arm.prismatic3:
            scale_x = max(abs(arm.a1) + abs(arm.a2) + abs(arm.a3) + abs(arm.d2) + abs(arm.d4), 0.1)
            degree = {"a1=0": 2, "sa1=0": 1, "general": 4}[arm.case]
            if arm.case == "sa1=0" and abs(math.cos(arm.alpha2)) <= STRUCTURE_TOL:
                degree = 0  # z does not depend on d3: no isolated solution
    else:
        s2 = 1.0 if math.cos(L[1].alpha) > 0 else -1.0
        if kind == "planar2r":
            right = np.eye(4)
            t = XNF[:3, 3]
            planar = np.array(
                [L[1].a, math.hypot(t[0], t[1]), s2, 0.0, math.atan2(s2 * t[1], t[0]), 0.0]
            )
        else:
            right = inverse_transform(XNF)
            s3 = 1.0 if math.cos(L[2].alpha) > 0 else -1.0
            planar = np.array([L[1].a, L[2].a, s2, s3, 0.0, 0.0])
    return AnalyticPlan(
        kind=kind,
        frame=robot.model.frames[fid].name,
        frame_id=fid,
        nq=nq,
        branches=branch_count(kind),
        left=left,
        right=right,
        arm=arm,
        planar=planar,
        free=free,
        offset=offset,
        revolute=revolute,
        lower=lower,
        upper=upper,
        wrap=wrap,
        position_only=kind == "planar2r",
        degree=degree,
        scale_x=scale_x,
    )
