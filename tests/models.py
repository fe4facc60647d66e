"""Test models of the suite and the Pinocchio loops they are checked against, each defined once.

Robots by name (loaded on first use), hand-built test models (every supported joint family on a
planar base, a URDF arm with unaligned and continuous joints on a planar base, a URDF arm with
continuous joints and effort limits), seeded configurations, and the reference loops over
Pinocchio (poses, frame Jacobians) that every fast path must match. Fixtures wrapping these live
in ``tests/conftest.py``; test files import the builders as ``from models import random_q``.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pinocchio as pin

import manip
from manip.description.catalog import ARMS
from manip.model.robot import Robot

__all__ = [
    "JOINT_KINDS",
    "PIN_REFERENCES",
    "ROBOTS",
    "URDF_JOINTS",
    "Robots",
    "arm_with_base_robot",
    "continuous_arm_robot",
    "every_joint_robot",
    "pinocchio_jacobians",
    "pinocchio_poses",
    "placement",
    "random_q",
    "unit",
    "urdf_link",
]

#: Every built-in arm and the two example-robot-data arms: the robots of the parametrised
#: agreement tests.
ROBOTS = [*ARMS, "erd:panda", "erd:ur5"]

#: manip's Jacobian reference names and Pinocchio's reference frames, in the order tests use.
PIN_REFERENCES = {
    "aligned": pin.LOCAL_WORLD_ALIGNED,
    "world": pin.WORLD,
    "local": pin.LOCAL,
}


class Robots(dict):
    """Robots by name, each loaded by ``manip.load`` on first use: ``robots["puma560"]``.

    The ``robots`` fixture gives one of these per test module, so a module loads each robot
    once and its kernel caches are not shared with other modules.
    """

    def __missing__(self, name: str) -> Robot:
        robot = manip.load(name)
        self[name] = robot
        return robot


# ---------------------------------------------------------------------- small pieces
def unit(v) -> np.ndarray:
    """``v`` scaled to unit length."""
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def placement(rng: np.random.Generator) -> pin.SE3:
    """A random placement: rotation ``exp3`` of a standard normal vector, translation uniform in
    [−0.5, 0.5] m per axis (three normal draws, then three uniform ones)."""
    return pin.SE3(pin.exp3(rng.normal(size=3)), rng.uniform(-0.5, 0.5, 3))


def urdf_link(
    name: str,
    mass: str = "1",
    com: str | None = None,
    inertia: str = 'ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"',
) -> str:
    """A URDF ``<link>`` with an ``<inertial>``: mass [kg], centre of mass ``com`` [m] (an
    ``<origin>`` only when given) and the inertia attributes [kg m²], as text."""
    origin = "" if com is None else f'<origin xyz="{com}"/>'
    return (
        f'<link name="{name}"><inertial>{origin}<mass value="{mass}"/>'
        f"<inertia {inertia}/></inertial></link>"
    )


# ---------------------------------------------------------------------- configurations
def random_q(model: pin.Model, n: int, seed: int, *, unit: bool = True) -> np.ndarray:
    """Seeded configurations, ``(n, nq)``.

    Per joint, in joint order: an angle uniform in [−π, π) (drawn for every joint), then with
    ``unit=False`` a pair length uniform in [0.5, 1.5) (pairs off the unit circle are used as
    given, as Pinocchio does), then the joint's own draws: (cos, sin) pairs of continuous joints
    and of the planar joint's rotation (its x, y uniform in [−2, 2] m), random unit quaternions
    for spherical joints, and other coordinates uniform in the limits (±π where unbounded or
    huge, as in a model built by hand).
    """
    rng = np.random.default_rng(seed)
    Q = np.empty((n, model.nq))
    lower, upper = model.lowerPositionLimit, model.upperPositionLimit
    for joint in list(model.joints)[1:]:
        i, kind = joint.idx_q, joint.shortname()
        angle = rng.uniform(-np.pi, np.pi, n)
        scale = np.ones(n) if unit else rng.uniform(0.5, 1.5, n)
        if kind.startswith("JointModelRUB") or kind == "JointModelRevoluteUnboundedUnaligned":
            Q[:, i], Q[:, i + 1] = scale * np.cos(angle), scale * np.sin(angle)
        elif kind == "JointModelPlanar":
            Q[:, i : i + 2] = rng.uniform(-2.0, 2.0, (n, 2))
            Q[:, i + 2], Q[:, i + 3] = scale * np.cos(angle), scale * np.sin(angle)
        elif kind == "JointModelSpherical":
            quat = rng.normal(size=(n, 4))
            Q[:, i : i + 4] = quat / np.linalg.norm(quat, axis=1, keepdims=True)
        else:
            for k in range(i, i + joint.nq):
                lo = lower[k] if abs(lower[k]) < 100 else -np.pi
                hi = upper[k] if abs(upper[k]) < 100 else np.pi
                Q[:, k] = rng.uniform(lo, hi, n)
    return Q


# ---------------------------------------------------------------------- Pinocchio references
def pinocchio_poses(model: pin.Model, frame_id: int, Q: np.ndarray) -> np.ndarray:
    """The frame's poses ``(N, 4, 4)`` by a loop over ``pin.forwardKinematics``."""
    data = model.createData()
    out = np.empty((Q.shape[0], 4, 4))
    for i, q in enumerate(Q):
        pin.forwardKinematics(model, data, q)
        out[i] = pin.updateFramePlacement(model, data, frame_id).homogeneous
    return out


def pinocchio_jacobians(
    model: pin.Model, frame_id: int, Q: np.ndarray
) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Poses ``(N, 4, 4)`` and the frame Jacobians ``(N, 6, nv)`` in every reference of
    :data:`PIN_REFERENCES` (by name), by a loop over ``pin.computeFrameJacobian``."""
    data = model.createData()
    T = np.empty((Q.shape[0], 4, 4))
    J = {name: np.empty((Q.shape[0], 6, model.nv)) for name in PIN_REFERENCES}
    for i, q in enumerate(Q):
        for name, rf in PIN_REFERENCES.items():
            J[name][i] = pin.computeFrameJacobian(model, data, q, frame_id, rf).reshape(6, -1)
        pin.forwardKinematics(model, data, q)
        T[i] = pin.updateFramePlacement(model, data, frame_id).homogeneous
    return T, J


# ---------------------------------------------------------------------- hand-built models
#: Every joint type the kernels trace, after the planar base, in chain order: name -> a
#: factory of the Pinocchio joint model.
JOINT_KINDS: dict[str, Callable[[], pin.JointModel]] = {
    "RUBZ": pin.JointModelRUBZ,
    "RevoluteUnaligned": lambda: pin.JointModelRevoluteUnaligned(unit([0.3, -0.4, 0.5])),
    "PrismaticUnaligned": lambda: pin.JointModelPrismaticUnaligned(unit([1.0, 2.0, -2.0])),
    "RX": pin.JointModelRX,
    "RY": pin.JointModelRY,
    "PX": pin.JointModelPX,
    "PY": pin.JointModelPY,
    "PZ": pin.JointModelPZ,
    "RUBX": pin.JointModelRUBX,
    "RUBY": pin.JointModelRUBY,
    "Translation": pin.JointModelTranslation,
    "RZ": pin.JointModelRZ,
}


def every_joint_robot(*, unaligned_z: bool = False) -> Robot:
    """The "mobile" test robot: a planar base carrying one joint of each of :data:`JOINT_KINDS`
    in a chain (``joint<k>``, each with a random inertia and a body frame ``link<k>``), a tool
    frame, a world-fixed frame ``world_mark``, and a branch behind a spherical joint ``ball``
    (frame ``behind_ball``; unsupported by the traced kernels and the mirror).

    Args:
        unaligned_z: Insert a RevoluteUnaligned joint about −z (an aligned axis really) before
            the last joint, RZ (then ``joint11``/``link11``; RZ becomes ``joint12``).

    Placements are drawn from ``default_rng(7)`` in build order, so the variants share every
    draw up to the inserted joint.
    """
    rng = np.random.default_rng(7)
    model = pin.Model()
    base = model.addJoint(0, pin.JointModelPlanar(), placement(rng), "base")
    model.addBodyFrame("base_link", base, pin.SE3.Identity(), 0)
    kinds = list(JOINT_KINDS.values())
    if unaligned_z:
        kinds.insert(-1, lambda: pin.JointModelRevoluteUnaligned(np.array([0.0, 0.0, -1.0])))
    joint = base
    for k, make in enumerate(kinds):
        joint = model.addJoint(joint, make(), placement(rng), f"joint{k}")
        model.appendBodyToJoint(joint, pin.Inertia.Random(), pin.SE3.Identity())
        model.addBodyFrame(f"link{k}", joint, placement(rng), 0)
    model.addFrame(pin.Frame("tool", joint, placement(rng), pin.FrameType.OP_FRAME))
    model.addFrame(pin.Frame("world_mark", 0, placement(rng), pin.FrameType.OP_FRAME))
    ball = model.addJoint(base, pin.JointModelSpherical(), placement(rng), "ball")
    model.addFrame(pin.Frame("behind_ball", ball, placement(rng), pin.FrameType.OP_FRAME))
    return Robot(
        "mobile",
        model,
        collision_model=pin.GeometryModel(),
        visual_model=pin.GeometryModel(),
        tool_frame="tool",
    )


#: (URDF joint type, axis) of the arm of :func:`arm_with_base_robot`: Pinocchio parses these
#: into RevoluteUnboundedUnaligned, RevoluteUnaligned, PrismaticUnaligned, RUBZ,
#: RevoluteUnaligned (about −y), RevoluteUnboundedUnaligned.
URDF_JOINTS = [
    ("continuous", "0 0.6 0.8"),
    ("revolute", "0.3 -0.4 0.5"),
    ("prismatic", "1 2 -2"),
    ("continuous", "0 0 1"),
    ("revolute", "0 -1 0"),
    ("continuous", "-0.2 0.9 0.1"),
]


def arm_with_base_robot() -> Robot:
    """A URDF arm with unaligned and continuous joints on a planar base (``pin.appendModel``),
    every joint supported by the mirror (integrate/difference need them all)."""
    xml = '<robot name="u">' + urdf_link("l0")
    for k, (kind, axis) in enumerate(URDF_JOINTS):
        limit = ""
        if kind != "continuous":
            limit = '<limit lower="-2" upper="2" effort="1" velocity="1"/>'
        xml += urdf_link(f"l{k + 1}") + (
            f'<joint name="j{k}" type="{kind}"><parent link="l{k}"/><child link="l{k + 1}"/>'
            f'<origin xyz="0.1 {0.05 * k} 0.2" rpy="0.3 {0.1 * k} -0.5"/><axis xyz="{axis}"/>'
            f"{limit}</joint>"
        )
    xml += "</robot>"
    arm = pin.buildModelFromXML(xml)
    arm.addFrame(
        pin.Frame(
            "tool", arm.njoints - 1, placement(np.random.default_rng(3)), pin.FrameType.OP_FRAME
        )
    )
    base = pin.Model()
    joint = base.addJoint(0, pin.JointModelPlanar(), placement(np.random.default_rng(4)), "base")
    base.addBodyFrame("base_link", joint, pin.SE3.Identity(), 0)
    model = pin.appendModel(
        base, arm, base.getFrameId("base_link"), placement(np.random.default_rng(5))
    )
    kinds = [j.shortname().removeprefix("JointModel") for j in list(model.joints)[1:]]
    assert kinds == [
        "Planar",
        "RevoluteUnboundedUnaligned",
        "RevoluteUnaligned",
        "PrismaticUnaligned",
        "RUBZ",
        "RevoluteUnaligned",
        "RevoluteUnboundedUnaligned",
    ]
    return Robot("arm_with_base", model, pin.GeometryModel(), pin.GeometryModel(), "tool")


def continuous_arm_robot() -> Robot:
    """A 3-joint URDF arm with two continuous joints (nq = 5, nv = 3) and effort limits."""

    def link(name: str, mass: float, com: str) -> str:
        inertia = 'ixx="0.02" iyy="0.03" izz="0.01" ixy="0.001" ixz="0" iyz="0.002"'
        return urdf_link(name, str(mass), com, inertia)

    xml = '<robot name="c3">' + link("l0", 1.0, "0 0 0")
    joints = [("continuous", "0 0 1"), ("revolute", "0 1 0"), ("continuous", "0.6 0 0.8")]
    for k, (kind, axis) in enumerate(joints):
        limit = '<limit lower="-2" upper="2" effort="40" velocity="3"/>'
        if kind == "continuous":
            limit = '<limit effort="30" velocity="3"/>'
        xml += link(f"l{k + 1}", 2.0 - 0.5 * k, f"0.1 0.02 {0.05 * k}") + (
            f'<joint name="j{k}" type="{kind}"><parent link="l{k}"/><child link="l{k + 1}"/>'
            f'<origin xyz="0 0.05 0.3" rpy="0.1 0 0.2"/><axis xyz="{axis}"/>{limit}</joint>'
        )
    xml += '<link name="tool"/><joint name="tool_fixed" type="fixed"><parent link="l3"/>'
    xml += '<child link="tool"/><origin xyz="0.2 0 0"/></joint></robot>'
    model = pin.buildModelFromXML(xml)
    return Robot("c3", model, pin.GeometryModel(), pin.GeometryModel(), "tool")
