"""Which closed form applies to a robot, decided from the structure of its D-H table (in the
modified convention), and the target frame's offset from the last D-H frame."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from manip.description.dh import DHTable
from manip.ik.analytic.elementary import inverse_transform
from manip.kinematics import fk
from manip.model.context import CacheSlot
from manip.model.robot import Robot
from manip.safety import quote
from manip.spatial import FloatArray

__all__ = [
    "ANALYTIC_KINDS",
    "STRUCTURE_TOL",
    "STRUCTURE",
    "FRAME_OFFSET",
    "Structure",
    "detect_structure",
    "robot_structure",
    "frame_offset",
    "analytic_kind",
    "analytic_reason",
    "supports_analytic",
]

#: Kinds of closed form, as returned by :func:`analytic_kind`.
ANALYTIC_KINDS: tuple[str, ...] = ("pieper", "stanford", "planar2r", "planar3r")

#: D-H lengths [m] and sines of twists below this count as zero when the structure is detected.
STRUCTURE_TOL = 1e-12


@dataclass(frozen=True)
class Structure:
    """The closed form that applies to a table, or why none does.

    Attributes:
        kind: One of :data:`ANALYTIC_KINDS`, or ``None``.
        reason: One sentence: why the closed form applies, or why none does.
        table: The table in the modified convention (``None`` without a closed form).
    """

    kind: str | None
    reason: str
    table: DHTable | None = None


#: The detected structure in ``robot.cache``, with the table it was detected from.
STRUCTURE: CacheSlot[tuple[DHTable | None, Structure]] = CacheSlot("ik.analytic.structure")

#: ``^N_F T`` of a frame (or ``None``: it moves relative to {N}), by (frame name, ``id(table)``).
FRAME_OFFSET: CacheSlot[FloatArray | None] = CacheSlot("ik.analytic.frame_offset")


def detect_structure(table: DHTable | None) -> Structure:
    """The closed form of a D-H table (see :mod:`manip.ik.analytic`), or why there is none."""
    if table is None:
        return Structure(None, "the robot has no D-H table (closed forms are derived from one)")
    mod = table.to_convention("modified")
    links = mod.links
    n = len(links)
    revolute = [link.is_revolute for link in links]
    sin_alpha = [abs(math.sin(link.alpha)) for link in links]

    if n in (2, 3) and all(revolute):
        if all(s <= STRUCTURE_TOL for s in sin_alpha[1:]):
            kind = "planar2r" if n == 2 else "planar3r"
            if n == 3 and (abs(links[1].a) <= STRUCTURE_TOL or abs(links[2].a) <= STRUCTURE_TOL):
                return Structure(None, "planar 3R with a zero link length (a_1 or a_2 = 0)")
            if n == 2 and abs(links[1].a) <= STRUCTURE_TOL:
                return Structure(None, "planar 2R with a zero first link length (a_1 = 0)")
            return Structure(
                kind,
                f"planar {n}R: all joint axes parallel (sin α_i = 0), closed form from the "
                "link lengths (law of cosines)",
                mod,
            )
        return Structure(None, f"{n}R arm whose joint axes are not all parallel")
    if n != 6:
        return Structure(None, f"{n} joints: closed forms cover planar 2R/3R and 6-joint arms")
    if not (revolute[0] and revolute[1] and all(revolute[3:])):
        return Structure(
            None, "joints 1, 2, 4, 5, 6 must be revolute (joint 3 revolute or prismatic)"
        )
    l4, l5, l6 = links[3], links[4], links[5]
    if abs(l5.a) > STRUCTURE_TOL or abs(l6.a) > STRUCTURE_TOL or abs(l5.d) > STRUCTURE_TOL:
        return Structure(
            None,
            "the last three joint axes do not meet in one point (modified D-H needs "
            f"a_4 = a_5 = d_5 = 0; here a_4 = {l5.a:.6g} m, a_5 = {l6.a:.6g} m, "
            f"d_5 = {l5.d:.6g} m)",
        )
    if sin_alpha[4] <= STRUCTURE_TOL or sin_alpha[5] <= STRUCTURE_TOL:
        return Structure(None, "two consecutive wrist axes are parallel (sin α_4 or sin α_5 = 0)")
    l2, l3 = links[1], links[2]
    if abs(l2.a) <= STRUCTURE_TOL and sin_alpha[1] <= STRUCTURE_TOL:
        return Structure(None, "axes 1 and 2 coincide (a_1 = 0 and sin α_1 = 0)")
    if revolute[2]:
        if abs(l3.a) <= STRUCTURE_TOL and sin_alpha[2] <= STRUCTURE_TOL:
            return Structure(None, "axes 2 and 3 coincide (a_2 = 0 and sin α_2 = 0)")
        if abs(l4.a) <= STRUCTURE_TOL and abs(math.sin(l4.alpha) * l4.d) <= STRUCTURE_TOL:
            return Structure(None, "the wrist centre lies on axis 3 (joint 3 cannot move it)")
        return Structure(
            "pieper",
            "6R arm with three intersecting wrist axes (Pieper): wrist centre from θ1, θ2, θ3, "
            "then a Z-Y-Z-like decomposition of the wrist rotation",
            mod,
        )
    return Structure(
        "stanford",
        "RRP arm with three intersecting wrist axes (like the Stanford arm): wrist centre from "
        "θ1, θ2, d3, then the wrist rotation",
        mod,
    )


def robot_structure(robot: Robot) -> Structure:
    """:func:`detect_structure` of ``robot.dh``, cached in ``robot.cache``."""
    cached = robot.cache.get(STRUCTURE())
    if cached is not None and cached[0] is robot.dh:
        return cached[1]
    structure = detect_structure(robot.dh)
    robot.cache.put(STRUCTURE(), (robot.dh, structure))
    return structure


def frame_offset(robot: Robot, table: DHTable, frame: str | None) -> FloatArray | None:
    """``^N_F T``: the requested frame in the last D-H frame {N} of ``table``, if it is fixed there.

    Returns ``None`` when the frame moves relative to {N} (it hangs on an earlier link).
    """
    fid = robot.frame_id(frame)
    name = robot.model.frames[fid].name

    def build() -> FloatArray | None:
        if int(robot.model.frames[fid].parentJoint) != robot.model.njoints - 1:
            return None
        q = np.clip(np.zeros(robot.nq), robot.lower, robot.upper)
        return inverse_transform(table.frames(q)[-1]) @ fk(robot, q, name, limits="ignore")

    return robot.cache.get_or_build(FRAME_OFFSET(name, id(table)), build)


def analytic_kind(robot: Robot, frame: str | None = None) -> str | None:
    """Which closed form applies to the robot, from the structure of its D-H table.

    Args:
        robot: The robot.
        frame: The target frame (default: the tool frame); a frame not fixed to the last link
            has no closed form.

    Returns:
        ``"pieper"``, ``"stanford"``, ``"planar2r"``, ``"planar3r"`` (see the module docstring), or
        ``None`` (no D-H table, a structure without a closed form here, or an unsupported frame).

    Raises:
        FrameNotFound: unknown frame.
    """
    structure = robot_structure(robot)
    if structure.kind is None or structure.table is None:
        return None
    if frame_offset(robot, structure.table, frame) is None:
        return None
    return structure.kind


def analytic_reason(robot: Robot, frame: str | None = None) -> str:
    """One sentence: why the closed form applies to ``robot`` (and ``frame``), or why not.

    Args:
        robot: The robot.
        frame: The target frame (default: the tool frame).

    Raises:
        FrameNotFound: unknown frame.
    """
    structure = robot_structure(robot)
    if structure.kind is None or structure.table is None:
        return structure.reason
    if frame_offset(robot, structure.table, frame) is None:
        name = robot.model.frames[robot.frame_id(frame)].name
        return (
            f"frame {quote(name)} moves relative to the last link: the target must be fixed to it"
        )
    return structure.reason


def supports_analytic(robot: Robot, frame: str | None = None) -> bool:
    """Whether :func:`analytic_solutions` can solve for ``frame`` of ``robot``.

    Args:
        robot: The robot.
        frame: The target frame (default: the tool frame); it must be fixed to the last link.

    Raises:
        FrameNotFound: unknown frame.
    """
    return analytic_kind(robot, frame) is not None
