"""Shared pieces of the CasADi mirror's tests: seeded configurations, the comparison with
Pinocchio, and two hand-built models (every supported joint family on a planar base, and a URDF
arm with unaligned and continuous joints on one)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import manip.symbolic as sym
from manip.codegen import toolchain
from manip.description.catalog import ARMS
from manip.model.robot import Robot, load

TOL = 1e-12
N = 50
ROBOTS = [*ARMS, "erd:panda", "erd:ur5"]
PIN_REFERENCES = {
    "aligned": pin.LOCAL_WORLD_ALIGNED,
    "world": pin.WORLD,
    "local": pin.LOCAL,
}
HAS_CC = toolchain.find_compiler() is not None
needs_cc = pytest.mark.skipif(not HAS_CC, reason="no C compiler")


def random_q(model: pin.Model, n: int, seed: int, unit: bool = True) -> np.ndarray:
    """Seeded configurations: in the limits (±π where unbounded or huge), (cos, sin) pairs of
    unit length (or, with ``unit=False``, of random length 0.5–1.5: used as given)."""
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
        else:
            for k in range(i, i + joint.nq):
                lo = lower[k] if abs(lower[k]) < 100 else -np.pi
                hi = upper[k] if abs(upper[k]) < 100 else np.pi
                Q[:, k] = rng.uniform(lo, hi, n)
    return Q


def pin_pose_and_jacobians(model: pin.Model, fid: int, q: np.ndarray) -> tuple[np.ndarray, dict]:
    data = model.createData()
    pin.forwardKinematics(model, data, q)
    T = pin.updateFramePlacement(model, data, fid).homogeneous
    J = {
        ref: pin.computeFrameJacobian(model, data, q, fid, frame)
        for ref, frame in PIN_REFERENCES.items()
    }
    return T, J


def check_against_pinocchio(
    sm: sym.SymbolicModel, fid: int, Q: np.ndarray, references=sym.REFERENCES
) -> float:
    """Largest deviation of pose and Jacobians (all references) from Pinocchio over ``Q``."""
    functions = {ref: sym.numeric(sm.jacobian_function(fid, ref)) for ref in references}
    fk = sym.numeric(sm.fk_function(fid))
    worst = 0.0
    for q in Q:
        T_ref, J_ref = pin_pose_and_jacobians(sm.model, fid, q)
        worst = max(worst, np.abs(fk(q) - T_ref).max())
        for ref, f in functions.items():
            T, J = f(q)
            assert T.shape == (4, 4) and J.shape == (6, sm.nv)
            worst = max(worst, np.abs(T - T_ref).max(), np.abs(J - J_ref[ref]).max())
    return worst


def get(robots: dict[str, Robot], name: str) -> Robot:
    if name not in robots:
        robots[name] = load(name)
    return robots[name]


def unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def placement(rng: np.random.Generator) -> pin.SE3:
    return pin.SE3(pin.exp3(rng.normal(size=3)), rng.uniform(-0.5, 0.5, 3))


def mobile_robot() -> Robot:
    """A planar base carrying RUBZ, revolute-unaligned, prismatic-unaligned and every other
    supported joint type, with body frames, a tool frame, a world-fixed frame
    and a branch behind a spherical joint (unsupported)."""
    rng = np.random.default_rng(7)
    model = pin.Model()
    base = model.addJoint(0, pin.JointModelPlanar(), placement(rng), "base")
    model.addBodyFrame("base_link", base, pin.SE3.Identity(), 0)
    kinds = [
        pin.JointModelRUBZ(),
        pin.JointModelRevoluteUnaligned(unit([0.3, -0.4, 0.5])),
        pin.JointModelPrismaticUnaligned(unit([1.0, 2.0, -2.0])),
        pin.JointModelRX(),
        pin.JointModelRY(),
        pin.JointModelPX(),
        pin.JointModelPY(),
        pin.JointModelPZ(),
        pin.JointModelRUBX(),
        pin.JointModelRUBY(),
        pin.JointModelTranslation(),
        pin.JointModelRevoluteUnaligned(np.array([0.0, 0.0, -1.0])),  # an aligned axis really
        pin.JointModelRZ(),
    ]
    joint = base
    for k, kind in enumerate(kinds):
        joint = model.addJoint(joint, kind, placement(rng), f"joint{k}")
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


def _inertial_link(name: str) -> str:
    return (
        f'<link name="{name}"><inertial><mass value="1"/>'
        '<inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>'
    )


#: (URDF joint type, axis) of the URDF arm: Pinocchio parses these into
#: RevoluteUnboundedUnaligned, RevoluteUnaligned, PrismaticUnaligned, RUBZ, RevoluteUnaligned
#: (about −y), RevoluteUnboundedUnaligned.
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
    every joint supported (integrate/difference need them all)."""
    xml = '<robot name="u">' + _inertial_link("l0")
    for k, (kind, axis) in enumerate(URDF_JOINTS):
        limit = (
            ""
            if kind == "continuous"
            else ('<limit lower="-2" upper="2" effort="1" velocity="1"/>')
        )
        xml += _inertial_link(f"l{k + 1}") + (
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


def mid_frame(robot: Robot) -> str:
    """A body frame half-way along the chain to the tool."""
    model = robot.model
    parent = model.frames[robot.frame_id()].parentJoint
    chain = list(model.supports[parent])
    joint = chain[max(1, len(chain) // 2)]
    bodies = [f.name for f in model.frames if f.parentJoint == joint and f.type == pin.BODY]
    return bodies[0] if bodies else model.names[joint]
