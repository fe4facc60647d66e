"""Built-in arms, described by their D-H tables.

Each arm is a function returning a :class:`CatalogArm` (its table and named configurations); its
docstring gives the source of the numbers and their units. :func:`robot` turns one into a
:class:`~manip.model.robot.Robot` (through the generated URDF). The generated URDFs are committed
in the
repository's ``urdf/`` folder; regenerate them with ``python -m manip.description.catalog urdf/``
(a test fails
when a committed file is out of date).

All lengths are in metres and angles in radians; joint variables are measured from the table's
offsets (``theta`` of a revolute row, ``d`` of a prismatic row).
"""

from __future__ import annotations

import argparse
import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from manip.description.dh import DHLink, DHTable, tool_from_xyz_rpy
from manip.spatial import FloatArray

deg = math.pi / 180.0


@dataclass(frozen=True)
class CatalogArm:
    """A built-in arm: its D-H table and named configurations [rad] / [m]."""

    table: DHTable
    configurations: dict[str, tuple[float, ...]] = field(default_factory=dict)

    @property
    def summary(self) -> str:
        """The first sentence of the table's description."""
        text = self.table.description.strip()
        return re.split(r"\.\s+(?=[A-Z])", text)[0].rstrip(".") if text else ""


def _arm(
    name: str,
    links: list[DHLink],
    description: str,
    *,
    convention: str = "modified",
    tool: FloatArray | None = None,
    base: FloatArray | None = None,
    configurations: dict[str, tuple[float, ...]] | None = None,
) -> CatalogArm:
    table = DHTable(
        links=tuple(links),
        convention=convention,
        name=name,
        base=np.eye(4) if base is None else base,
        tool=np.eye(4) if tool is None else tool,
        description=" ".join(description.split()),
    )
    return CatalogArm(table, dict(configurations or {}))


def _revolute(
    alpha: float = 0.0, a: float = 0.0, d: float = 0.0, theta: float = 0.0, **kw
) -> DHLink:
    return DHLink("revolute", alpha, a, d, theta, **kw)


def _prismatic(
    alpha: float = 0.0, a: float = 0.0, d: float = 0.0, theta: float = 0.0, **kw
) -> DHLink:
    return DHLink("prismatic", alpha, a, d, theta, **kw)


# ---------------------------------------------------------------------- planar arms
PLANAR2R_L1 = 0.4
PLANAR2R_L2 = 0.3


def planar2r() -> CatalogArm:
    """Planar two-link arm (REFERENCE chapter 5's two-link example; Craig fig. 3.6 with two links).

    Modified D-H rows ``(0, 0, 0, θ1)``, ``(0, l1, 0, θ2)``; the tool frame {3} sits at the tip,
    ``l2`` along ``X2``. Lengths ``l1 = 0.4 m``, ``l2 = 0.3 m`` (illustrative; the course keeps
    them symbolic). Full joint ranges ±180°. Its workspace is the annulus between radii
    ``l1 − l2`` and ``l1 + l2``; ``det J = l1 l2 sin θ2``.
    """
    l1, l2 = PLANAR2R_L1, PLANAR2R_L2
    return _arm(
        "planar2r",
        [_revolute(), _revolute(a=l1)],
        planar2r.__doc__ or "",
        tool=tool_from_xyz_rpy([l2, 0, 0]),
        configurations={"ready": (0.0, 90 * deg), "stretched": (0.0, 0.0)},
    )


PLANAR3R_LENGTHS = (0.4, 0.3, 0.15)


def planar3r() -> CatalogArm:
    """Planar three-link arm (Craig fig. 3.6).

    Modified D-H rows ``(0, 0, 0, θ1)``, ``(0, L1, 0, θ2)``, ``(0, L2, 0, θ3)``; the tool is ``L3``
    along ``X3``. Lengths ``L1 = 0.4``, ``L2 = 0.3``, ``L3 = 0.15 m`` (illustrative; symbolic in the
    course). Full joint ranges ±180°.
    """
    l1, l2, l3 = PLANAR3R_LENGTHS
    return _arm(
        "planar3r",
        [_revolute(), _revolute(a=l1), _revolute(a=l2)],
        planar3r.__doc__ or "",
        tool=tool_from_xyz_rpy([l3, 0, 0]),
        configurations={"ready": (0.0, 60 * deg, 60 * deg)},
    )


RPR_L2 = 0.1


def rpr() -> CatalogArm:
    """RPR arm with one prismatic joint (Craig fig. 3.9).

    Modified D-H rows ``(0, 0, 0, θ1)``, ``(90°, 0, d2, 0)``, ``(0, 0, L2, θ3)``. ``L2 = 0.1 m``
    and the stroke ``d2 ∈ [0.2, 0.6] m`` are illustrative (symbolic in the course); revolute
    ranges ±180°.
    """
    return _arm(
        "rpr",
        [_revolute(), _prismatic(alpha=90 * deg, lower=0.2, upper=0.6), _revolute(d=RPR_L2)],
        rpr.__doc__ or "",
        configurations={"ready": (0.0, 0.4, 0.0)},
    )


NONPLANAR3R_LENGTHS = (0.2, 0.4, 0.3)


def _nonplanar3r(name: str, sign: int, doc: str) -> CatalogArm:
    l1, l2, l3 = NONPLANAR3R_LENGTHS
    # Tool L3 along X3; the second assignment's frame {3} has Z flipped (X kept): rotate back.
    tool = tool_from_xyz_rpy([l3, 0, 0], [0 if sign > 0 else math.pi, 0, 0])
    return _arm(
        name,
        [
            _revolute(),
            _revolute(alpha=sign * 90 * deg, d=sign * l1, theta=sign * 90 * deg),
            _revolute(a=l2),
        ],
        doc,
        tool=tool,
        configurations={"ready": (0.0, sign * 30 * deg, sign * 45 * deg)},
    )


def nonplanar3r() -> CatalogArm:
    """Non-planar 3R arm, first frame assignment of Craig fig. 3.12.

    Modified D-H rows ``(0, 0, 0, θ1)``, ``(90°, 0, L1, θ2 + 90°)``, ``(0, L2, 0, θ3)``; the tool is
    ``L3`` along ``X3``. ``L1 = 0.2``, ``L2 = 0.4``, ``L3 = 0.3 m`` (illustrative). The second
    assignment, :func:`nonplanar3r_b`, describes the same arm.
    """
    return _nonplanar3r("nonplanar3r", +1, nonplanar3r.__doc__ or "")


def nonplanar3r_b() -> CatalogArm:
    """Non-planar 3R arm, second frame assignment of Craig fig. 3.12.

    Modified D-H rows ``(0, 0, 0, θ1)``, ``(−90°, 0, −L1, θ2 − 90°)``, ``(0, L2, 0, θ3)``, same
    lengths as :func:`nonplanar3r`. Here Z2 and Z3 point the other way, so joints 2 and 3 count
    in the opposite sense: configuration ``(θ1, −θ2, −θ3)`` of this arm puts the tool where
    ``(θ1, θ2, θ3)`` puts :func:`nonplanar3r`'s (the tool transform adds ``R_X(180°)`` so the tool
    frames coincide too).
    """
    return _nonplanar3r("nonplanar3r_b", -1, nonplanar3r_b.__doc__ or "")


# ---------------------------------------------------------------------- industrial arms
PUMA560_A2 = 0.4318
PUMA560_A3 = 0.0203
PUMA560_D3 = 0.15005
PUMA560_D4 = 0.4318


def puma560() -> CatalogArm:
    """Unimation PUMA 560 (Craig's table, REFERENCE chapter 3).

    Modified D-H rows ``(0, 0, 0, θ1)``, ``(−90°, 0, 0, θ2)``, ``(0, a2, d3, θ3)``,
    ``(−90°, a3, d4, θ4)``, ``(90°, 0, 0, θ5)``, ``(−90°, 0, 0, θ6)`` with the lengths of Armstrong,
    Khatib & Burdick (1986): ``a2 = 0.4318``, ``a3 = 0.0203``, ``d3 = 0.15005``, ``d4 = 0.4318 m``.
    Frame {0} is at the shoulder (on joint 1's axis at joint 2's height) and the tool frame is
    wrist frame {6}; the three wrist axes meet at its origin. In these frames positive θ2 lowers
    the upper arm (at θ2 = 0 it points along X0) and θ3 = 0 has the forearm pointing down.
    Joint ranges follow Unimation's (270° for joints 2 and 3, the excluded sectors where the upper
    arm would hit the base and the forearm fold onto the upper arm): θ1 ±160°, θ2 −225…45°,
    θ3 −225…45°, θ4 −110…170°, θ5 ±100°, θ6 ±266°. Named configurations are those of Corke's
    Robotics Toolbox translated into these frames (there θ2 counts the other way and θ3 = 0 has
    the forearm up): ``qn`` = (0, −45°, 0, 0, 45°, 0), the "nominal" pose, upper arm raised 45°,
    forearm 45° down, wrist centre at (0.6250, 0.1501, 0.0144) m, tool Z pointing straight
    down; ``ready`` (Corke's ``qr``) = (0, −90°, −90°, 0, 0, 0), arm straight up;
    ``qs`` = (0, 0, −90°, 0, 0, 0), arm stretched horizontally (a wrist singularity, θ5 = 0;
    because a3 > 0 the elbow singularity is 2.69° away, at θ3 = −90° + atan(a3/d4) = −87.31°);
    ``zero``, upper arm horizontal, forearm down.
    """
    a2, a3, d3, d4 = PUMA560_A2, PUMA560_A3, PUMA560_D3, PUMA560_D4
    return _arm(
        "puma560",
        [
            _revolute(lower=-160 * deg, upper=160 * deg),
            _revolute(alpha=-90 * deg, lower=-225 * deg, upper=45 * deg),
            _revolute(a=a2, d=d3, lower=-225 * deg, upper=45 * deg),
            _revolute(alpha=-90 * deg, a=a3, d=d4, lower=-110 * deg, upper=170 * deg),
            _revolute(alpha=90 * deg, lower=-100 * deg, upper=100 * deg),
            _revolute(alpha=-90 * deg, lower=-266 * deg, upper=266 * deg),
        ],
        puma560.__doc__ or "",
        configurations={
            "ready": (0.0, -90 * deg, -90 * deg, 0.0, 0.0, 0.0),
            "qn": (0.0, -45 * deg, 0.0, 0.0, 45 * deg, 0.0),
            "qs": (0.0, 0.0, -90 * deg, 0.0, 0.0, 0.0),
        },
    )


MOTOMAN_L2 = 0.4
MOTOMAN_L3 = 0.4


def motoman_l3() -> CatalogArm:
    """Yaskawa Motoman L-3, five revolute joints (Craig example 3.4, REFERENCE chapter 3).

    Modified D-H rows ``(0, 0, 0, θ1)``, ``(−90°, 0, 0, θ2)``, ``(0, L2, 0, θ3)``,
    ``(0, L3, 0, θ4)``, ``(90°, 0, 0, θ5)``. The course keeps ``L2`` and ``L3`` symbolic; this
    entry uses ``L2 = L3 = 0.4 m`` and full ±180° ranges (assumed, not the manufacturer's). On
    the real arm joints 2 and 3 are driven by linear actuators through linkages (actuator space
    differs from joint space); this model is in joint space.
    """
    return _arm(
        "motoman_l3",
        [
            _revolute(),
            _revolute(alpha=-90 * deg),
            _revolute(a=MOTOMAN_L2),
            _revolute(a=MOTOMAN_L3),
            _revolute(alpha=90 * deg),
        ],
        motoman_l3.__doc__ or "",
        configurations={"ready": (0.0, -30 * deg, 60 * deg, 60 * deg, 0.0)},
    )


def stanford() -> CatalogArm:
    """Stanford arm (Scheinman 1969), RRPRRR, standard D-H.

    Rows ``θ_i, d_i, a_i, α_i``: ``(θ1, 0.412, 0, −90°)``, ``(θ2, 0.154, 0, 90°)``,
    ``(−90°, d3, 0.0203, 0)`` prismatic, ``(θ4, 0, 0, −90°)``, ``(θ5, 0, 0, 90°)``,
    ``(θ6, 0.263, 0, 0)``, lengths in metres as in Paul (1981) and Corke's Robotics Toolbox
    (``mdl_stanford``). Limits: revolute ±170° (θ5 ±90°), stroke ``d3 ∈ [0.3048, 1.2192] m``
    (12–48 in; illustrative).
    """
    return _arm(
        "stanford",
        [
            _revolute(d=0.412, alpha=-90 * deg, lower=-170 * deg, upper=170 * deg),
            _revolute(d=0.154, alpha=90 * deg, lower=-170 * deg, upper=170 * deg),
            _prismatic(theta=-90 * deg, a=0.0203, lower=0.3048, upper=1.2192),
            _revolute(alpha=-90 * deg, lower=-170 * deg, upper=170 * deg),
            _revolute(alpha=90 * deg, lower=-90 * deg, upper=90 * deg),
            _revolute(d=0.263, lower=-170 * deg, upper=170 * deg),
        ],
        stanford.__doc__ or "",
        convention="standard",
        configurations={"ready": (0.0, 45 * deg, 0.6, 0.0, 45 * deg, 0.0)},
    )


def scara() -> CatalogArm:
    """A SCARA (RRPR) with the proportions of the Adept Cobra s600, modified D-H.

    Rows ``(0, 0, 0.387, θ1)``, ``(0, 0.325, 0, θ2)``, ``(180°, 0.275, d3, 0)`` prismatic,
    ``(0, 0, 0, θ4)``: inner link 325 mm, outer link 275 mm (600 mm reach), shoulder height
    387 mm, quill stroke ``d3 ∈ [0, 0.21] m`` pointing down (Z3 is flipped by α2 = 180°). Limits
    θ1 ±105°, θ2 ±150°, θ4 ±360° (from the Cobra s600's data sheet, rounded).
    """
    return _arm(
        "scara",
        [
            _revolute(d=0.387, lower=-105 * deg, upper=105 * deg),
            _revolute(a=0.325, lower=-150 * deg, upper=150 * deg),
            _prismatic(alpha=180 * deg, a=0.275, lower=0.0, upper=0.21),
            _revolute(lower=-360 * deg, upper=360 * deg),
        ],
        scara.__doc__ or "",
        configurations={"ready": (30 * deg, 60 * deg, 0.1, 0.0)},
    )


def ur5() -> CatalogArm:
    """Universal Robots UR5 (CB-series), standard D-H as published by Universal Robots.

    Rows ``θ_i, d_i, a_i, α_i``: ``(θ1, 0.089159, 0, 90°)``, ``(θ2, 0, −0.425, 0)``,
    ``(θ3, 0, −0.39225, 0)``, ``(θ4, 0.10915, 0, 90°)``, ``(θ5, 0.09465, 0, −90°)``,
    ``(θ6, 0.0823, 0, 0)`` [m]. Every joint ±360°, speed 180°/s, torques 150 N·m (joints 1–3)
    and 28 N·m (4–6). The tool frame is the flange (D-H frame {6}).
    """
    v = 180 * deg
    lim = {"lower": -360 * deg, "upper": 360 * deg, "velocity": v}
    return _arm(
        "ur5",
        [
            _revolute(d=0.089159, alpha=90 * deg, effort=150.0, **lim),
            _revolute(a=-0.425, effort=150.0, **lim),
            _revolute(a=-0.39225, effort=150.0, **lim),
            _revolute(d=0.10915, alpha=90 * deg, effort=28.0, **lim),
            _revolute(d=0.09465, alpha=-90 * deg, effort=28.0, **lim),
            _revolute(d=0.0823, effort=28.0, **lim),
        ],
        ur5.__doc__ or "",
        convention="standard",
        configurations={"ready": (0.0, -90 * deg, 90 * deg, -90 * deg, -90 * deg, 0.0)},
    )


def panda() -> CatalogArm:
    """Franka Emika Panda, modified (Craig) D-H as published by Franka Emika.

    Rows ``α_{i−1}, a_{i−1}, d_i, θ_i``: ``(0, 0, 0.333, θ1)``, ``(−90°, 0, 0, θ2)``,
    ``(90°, 0, 0.316, θ3)``, ``(90°, 0.0825, 0, θ4)``, ``(−90°, −0.0825, 0.384, θ5)``,
    ``(90°, 0, 0, θ6)``, ``(90°, 0.088, 0, θ7)``; the tool is the flange, 0.107 m along Z7
    (Franka's "flange" row). Limits, speeds and torques from Franka's data sheet
    (q1…q7 ±2.8973, ±1.7628, ±2.8973, −3.0718…−0.0698, ±2.8973, −0.0175…3.7525, ±2.8973 rad;
    2.175 rad/s and 87 N·m for joints 1–4, 2.61 rad/s and 12 N·m for 5–7). ``ready`` is
    Franka's (0, −45°, 0, −135°, 0, 90°, 45°). Note that ``zero`` is outside q4's range.
    """
    limits = [
        (-2.8973, 2.8973),
        (-1.7628, 1.7628),
        (-2.8973, 2.8973),
        (-3.0718, -0.0698),
        (-2.8973, 2.8973),
        (-0.0175, 3.7525),
        (-2.8973, 2.8973),
    ]
    rows = [
        (0.0, 0.0, 0.333),
        (-90 * deg, 0.0, 0.0),
        (90 * deg, 0.0, 0.316),
        (90 * deg, 0.0825, 0.0),
        (-90 * deg, -0.0825, 0.384),
        (90 * deg, 0.0, 0.0),
        (90 * deg, 0.088, 0.0),
    ]
    links = [
        _revolute(
            alpha=al,
            a=a,
            d=d,
            lower=lo,
            upper=hi,
            velocity=2.175 if i < 4 else 2.61,
            effort=87.0 if i < 4 else 12.0,
        )
        for i, ((al, a, d), (lo, hi)) in enumerate(zip(rows, limits))
    ]
    return _arm(
        "panda",
        links,
        panda.__doc__ or "",
        tool=tool_from_xyz_rpy([0, 0, 0.107]),
        configurations={"ready": (0.0, -45 * deg, 0.0, -135 * deg, 0.0, 90 * deg, 45 * deg)},
    )


ABB_IRB120_LENGTHS = (0.29, 0.27, 0.07, 0.302, 0.072)


def abb_irb120() -> CatalogArm:
    """ABB IRB 120 (3 kg, 0.58 m reach), standard D-H, six revolute joints with a spherical wrist.

    Rows ``θ_i, d_i, a_i, α_i``: ``(θ1, 0.29, 0, −90°)``, ``(θ2 − 90°, 0, 0.27, 0)``,
    ``(θ3, 0, 0.07, −90°)``, ``(θ4, 0.302, 0, 90°)``, ``(θ5, 0, 0, −90°)``,
    ``(θ6 + 180°, 0.072, 0, 0)`` [m], the table used throughout the IRB 120 literature. Lengths
    (290 mm base to axis 2, 270 mm upper arm, 70 mm forearm offset, 302 mm axis 3 to the wrist
    centre, 72 mm wrist centre to flange) from ABB's product specification, as in ROS-Industrial's
    ``abb_irb120_support`` (``irb120_3_58_macro.xacro``); its joint zeros and senses match ABB's:
    at zero the upper arm is vertical and the forearm horizontal, wrist centre at
    (0.302, 0, 0.63) m, and the tool frame is the flange with ROS-Industrial's ``tool0``
    orientation (Z out of the flange along X0, X pointing down). Working ranges from ABB:
    axis 1 ±165°, axis 2 ±110°, axis 3 −110…+70°, axis 4 ±160°, axis 5 ±120°, axis 6 ±400°;
    speeds 250°/s (axes 1–3), 320°/s (4–5), 420°/s (6); no torque limits published. ``ready``
    = (0, 0, 0, 0, 90°, 0): arm at zero with the tool pointing straight down.
    """
    h1, a2, a3, d4, d6 = ABB_IRB120_LENGTHS
    rows = [
        (dict(d=h1, alpha=-90 * deg), 165, 250),
        (dict(theta=-90 * deg, a=a2), 110, 250),
        (dict(a=a3, alpha=-90 * deg), None, 250),
        (dict(d=d4, alpha=90 * deg), 160, 320),
        (dict(alpha=-90 * deg), 120, 320),
        (dict(theta=180 * deg, d=d6), 400, 420),
    ]
    links = []
    for geometry, span, speed in rows:
        lower, upper = (-110 * deg, 70 * deg) if span is None else (-span * deg, span * deg)
        links.append(_revolute(**geometry, lower=lower, upper=upper, velocity=speed * deg))
    return _arm(
        "abb_irb120",
        links,
        abb_irb120.__doc__ or "",
        convention="standard",
        configurations={"ready": (0.0, 0.0, 0.0, 0.0, 90 * deg, 0.0)},
    )


KUKA_KR6_LENGTHS = (0.4, 0.025, 0.455, 0.035, 0.42, 0.08)


def kuka_kr6_r900() -> CatalogArm:
    """KUKA KR 6 R900 sixx (KR AGILUS, 6 kg, 0.9 m reach), modified D-H, spherical wrist.

    Lengths from KUKA's data sheet as in ROS-Industrial's ``kuka_kr6_support``
    (``kr6r900sixx_macro.xacro``): axis 2 is 400 mm above the base and 25 mm in front of axis 1,
    upper arm 455 mm, forearm offset 35 mm, 420 mm from axis 4's offset point to the wrist
    centre, 80 mm wrist centre to flange. The table keeps KUKA's joint zeros and senses (A1, A4
    and A6 turn about −Z, −X, −X of the base at zero, so those D-H Z axes point that way): base
    ``^B_0 T = D_Z(0.4) R_X(180°)``, modified rows ``α_{i−1}, a_{i−1}, d_i, θ_i``:
    ``(0, 0, 0, θ1)``, ``(90°, 0.025, 0, θ2)``, ``(0, 0.455, 0, θ3 − 90°)``,
    ``(90°, 0.035, −0.42, θ4)``, ``(−90°, 0, 0, θ5)``, ``(90°, 0, −0.08, θ6)``, and the tool
    ``R_Y(180°)`` is KUKA's $FLANGE (ROS ``tool0``: Z out of the flange, along X0 at zero, X
    down). At zero the upper arm and forearm are horizontal (A2 = −90° raises the upper arm
    vertical). The 25 mm shoulder offset makes its Pieper solution the general quartic
    (Craig §4.6). Ranges: A1 ±170°, A2 −190…+45°, A3 −120…+156°, A4 ±185°, A5 ±120°, A6 ±350°;
    speeds 360, 300, 360, 381, 388, 615°/s; torques not published. ``ready`` =
    (0, −90°, 90°, 0, 90°, 0): KUKA's HOME (0, −90°, 90°, 0, 0, 0) with A5 = 90°, upper arm
    vertical, forearm horizontal, tool pointing straight down.
    """
    h1, a1, a2, a3, d4, d6 = KUKA_KR6_LENGTHS
    rows = [
        (dict(), (-170, 170), 360),
        (dict(alpha=90 * deg, a=a1), (-190, 45), 300),
        (dict(a=a2, theta=-90 * deg), (-120, 156), 360),
        (dict(alpha=90 * deg, a=a3, d=-d4), (-185, 185), 381),
        (dict(alpha=-90 * deg), (-120, 120), 388),
        (dict(alpha=90 * deg, d=-d6), (-350, 350), 615),
    ]
    links = [
        _revolute(**geometry, lower=lo * deg, upper=hi * deg, velocity=speed * deg)
        for geometry, (lo, hi), speed in rows
    ]
    base = np.eye(4)
    base[:3, :3] = np.diag([1.0, -1.0, -1.0])  # R_X(180°), exact
    base[2, 3] = h1
    return _arm(
        "kuka_kr6_r900",
        links,
        kuka_kr6_r900.__doc__ or "",
        base=base,
        tool=tool_from_xyz_rpy([0, 0, 0], [0, math.pi, 0]),
        configurations={"ready": (0.0, -90 * deg, 90 * deg, 0.0, 90 * deg, 0.0)},
    )


#: Built-in arms by name.
ARMS: dict[str, Callable[[], CatalogArm]] = {
    "planar2r": planar2r,
    "planar3r": planar3r,
    "rpr": rpr,
    "nonplanar3r": nonplanar3r,
    "nonplanar3r_b": nonplanar3r_b,
    "puma560": puma560,
    "motoman_l3": motoman_l3,
    "stanford": stanford,
    "scara": scara,
    "ur5": ur5,
    "panda": panda,
    "abb_irb120": abb_irb120,
    "kuka_kr6_r900": kuka_kr6_r900,
}


def arm(name: str) -> CatalogArm:
    """A built-in arm's table and configurations.

    Raises:
        RobotNotFound: unknown name (close names suggested).
    """
    from manip.errors import RobotNotFound

    if name not in ARMS:
        raise RobotNotFound(name, list(ARMS))
    return ARMS[name]()


def write_urdfs(folder: str | Path) -> list[Path]:
    """Write ``<name>.urdf`` of every built-in arm into ``folder``; returns the paths."""
    from manip.description.urdf import urdf_string

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, make in ARMS.items():
        path = folder / f"{name}.urdf"
        path.write_text(urdf_string(make().table), encoding="utf-8")
        paths.append(path)
    return paths


def main(argv: list[str] | None = None) -> int:
    """``python -m manip.description.catalog FOLDER``: regenerate the built-in arms' URDFs."""
    parser = argparse.ArgumentParser(description="Regenerate the URDFs of manip's built-in arms.")
    parser.add_argument("folder", nargs="?", default="urdf", help="output folder (default: urdf)")
    args = parser.parse_args(argv)
    for path in write_urdfs(args.folder):
        print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
