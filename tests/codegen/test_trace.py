"""The expression graph and the trace: folding, snapping, memoisation, and joint dispatch of every
family of the joint table (traced, or refused clearly with the batch FK fallback)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from models import PIN_REFERENCES, pinocchio_jacobians, unit

import manip.kinematics.batch as bf
from manip.codegen import casadi_lower
from manip.codegen.c_emit import batch_source
from manip.codegen.graph import SNAP, ExprPose, Graph, live_nodes, snap
from manip.codegen.numpy_program import NumpyProgram
from manip.codegen.trace import (
    TRACED_FAMILIES,
    KinematicTracer,
    UnsupportedJoint,
    trace_frame,
    traced_kind,
)
from manip.errors import InvalidInput
from manip.model.context import KernelCache
from manip.model.joints import FAMILIES, joint_kind

TOL = 1e-12


# ---------------------------------------------------------------------- snapping and folding
def test_snap_is_the_one_threshold():
    assert SNAP == 1e-14
    assert snap(2.220446049250313e-16) == 0.0 and snap(-9e-15) == 0.0
    assert snap(1.0 - 5e-15) == 1.0 and snap(-1.0 + 5e-15) == -1.0
    for kept in (1e-13, 1.0 - 1e-13, 0.5, -0.25):
        assert snap(kept) == kept


def test_the_graph_folds_constants_signs_and_repeats():
    g = Graph()
    a, b = g.q(0), g.q(1)
    assert g.q(0) == a and len(g.nodes) == 2  # hash-consed
    assert g.mul(0.0, a) == 0.0 and g.mul(1.0, a) == a and g.mul(-1.0, a) == (-1, a[1])
    assert g.neg(a) == (-1, a[1]) and len(g.nodes) == 2  # signs cost no node
    assert g.add(a, g.neg(a)) == 0.0 and g.sub(a, a) == 0.0
    assert g.nodes[g.add(a, a)[1]] == ("scale", 2.0, a[1])
    half = g.mul(0.5, a)
    assert g.mul(2.0, half) == a  # 2 · (0.5 · a) = a: nested scales merge
    assert g.mul(a, b) == g.mul(b, a) and g.add(a, b) == g.add(b, a)
    assert g.sin(0.0) == 0.0 and g.cos(np.pi / 2) == 0.0  # folded and snapped
    assert g.sin(g.neg(a)) == (-1, g.sin(a)[1]) and g.cos(g.neg(a)) == g.cos(a)
    assert g.nodes[g.add(a, 3.0)[1]] == ("addc", a[1], 3.0)
    assert g.nodes[g.add(g.neg(a), 3.0)[1]] == ("rsubc", 3.0, a[1])
    assert g.dot([1.0, 0.0, a], [b, a, 1.0]) == g.add(b, a)
    # Only what an output needs is live.
    dead = g.mul(a, g.sin(b))
    assert dead[1] not in live_nodes(g, [g.add(a, b), 1.0])


def test_constant_placements_are_snapped_in_one_place():
    R = pin.rpy.rpyToMatrix(-np.pi / 2, 0.0, 0.0)  # cos(π/2) = 6.1e-17 entries
    assert 0.0 < abs(R[1, 1]) < 1e-15
    pose = ExprPose.constant(R, np.array([1e-15, 1.0 - 3e-15, 0.3]))
    assert pose.R == [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]]
    assert pose.p == [0.0, 1.0, 0.3]
    model = pin.Model()
    j = model.addJoint(0, pin.JointModelRZ(), pin.SE3(R, np.zeros(3)), "j")
    model.addFrame(pin.Frame("f", j, pin.SE3(R, np.array([0.1, 0.0, 0.0])), pin.FrameType.OP_FRAME))
    source = batch_source(trace_frame(model, model.getFrameId("f"), jacobian=True))
    assert "e-17" not in source and "e-16" not in source


# ---------------------------------------------------------------------- joint dispatch
def urdf_joint(kind: str, axis: str) -> pin.JointModel:
    """The joint model Pinocchio's URDF parser makes (the Python bindings cannot build every
    one, e.g. an unaligned continuous joint, directly)."""
    xml = (
        '<robot name="u"><link name="a"/><link name="b"/>'
        f'<joint name="j" type="{kind}"><parent link="a"/><child link="b"/>'
        f'<axis xyz="{axis}"/></joint></robot>'
    )
    return pin.buildModelFromXML(xml).joints[1]


#: One joint model of every shortname manip's joint table knows, with its family.
JOINTS = {
    "RX": (pin.JointModelRX, "revolute"),
    "RY": (pin.JointModelRY, "revolute"),
    "RZ": (pin.JointModelRZ, "revolute"),
    "RevoluteUnaligned": (
        lambda: pin.JointModelRevoluteUnaligned(unit([0.3, -0.4, 0.5])), "revolute"
    ),
    "RUBX": (pin.JointModelRUBX, "continuous"),
    "RUBY": (pin.JointModelRUBY, "continuous"),
    "RUBZ": (pin.JointModelRUBZ, "continuous"),
    "RevoluteUnboundedUnaligned": (lambda: urdf_joint("continuous", "-0.2 0.7 0.1"), "continuous"),
    "PX": (pin.JointModelPX, "prismatic"),
    "PY": (pin.JointModelPY, "prismatic"),
    "PZ": (pin.JointModelPZ, "prismatic"),
    "PrismaticUnaligned": (
        lambda: pin.JointModelPrismaticUnaligned(unit([1.0, 2.0, -2.0])), "prismatic"
    ),
    "Translation": (pin.JointModelTranslation, "translation"),
    "Planar": (pin.JointModelPlanar, "planar"),
    "FreeFlyer": (pin.JointModelFreeFlyer, "free_flyer"),
    "Spherical": (pin.JointModelSpherical, "spherical"),
}

#: Joint models the joint table does not know.
UNKNOWN = {
    "HX": pin.JointModelHX,
    "SphericalZYX": pin.JointModelSphericalZYX,
    "Universal": lambda: pin.JointModelUniversal(np.array([1.0, 0.0, 0.0]), np.array([0, 1.0, 0])),
}


def test_the_cases_cover_every_family_of_the_joint_table():
    assert {family for _, family in JOINTS.values()} == set(FAMILIES)
    assert set(TRACED_FAMILIES) < set(FAMILIES)
    for name, (make, family) in JOINTS.items():
        assert joint_kind(make()).family == family, name
    for make in UNKNOWN.values():
        with pytest.raises(InvalidInput):
            joint_kind(make())


def one_joint_model(make, seed: int) -> tuple[pin.Model, int]:
    """A fixed base placement, the joint, a second joint on top (RY) and a frame after it."""
    rng = np.random.default_rng(seed)

    def placement() -> pin.SE3:
        return pin.SE3(pin.exp3(rng.normal(size=3)), rng.uniform(-0.5, 0.5, 3))

    model = pin.Model()
    j = model.addJoint(0, make(), placement(), "joint")
    k = model.addJoint(j, pin.JointModelRY(), placement(), "top")
    model.addFrame(pin.Frame("tool", k, placement(), pin.FrameType.OP_FRAME))
    return model, model.getFrameId("tool")


def configurations(model: pin.Model, n: int, seed: int) -> np.ndarray:
    """Random configurations, (cos, sin) pairs and quaternions of unit length."""
    rng = np.random.default_rng(seed)
    Q = rng.uniform(-1.5, 1.5, size=(n, model.nq))
    for joint in list(model.joints)[1:]:
        i, kind = joint.idx_q, joint_kind(joint).family
        if kind == "continuous":
            a = rng.uniform(-np.pi, np.pi, n)
            Q[:, i], Q[:, i + 1] = np.cos(a), np.sin(a)
        elif kind == "planar":
            a = rng.uniform(-np.pi, np.pi, n)
            Q[:, i + 2], Q[:, i + 3] = np.cos(a), np.sin(a)
        elif kind in ("free_flyer", "spherical"):
            s = i + (3 if kind == "free_flyer" else 0)
            Q[:, s : s + 4] /= np.linalg.norm(Q[:, s : s + 4], axis=1, keepdims=True)
    return Q


@pytest.mark.parametrize("name", [n for n, (_, f) in JOINTS.items() if f in TRACED_FAMILIES])
def test_every_traced_joint_matches_pinocchio_in_numpy_and_casadi(name):
    import casadi as ca

    make, family = JOINTS[name]
    model, fid = one_joint_model(make, seed=len(name))
    assert traced_kind(model, 1).family == family
    Q = configurations(model, 20, seed=3)
    T_ref, J_ref = pinocchio_jacobians(model, fid, Q)
    # numpy: the pose + aligned Jacobian trace.
    trace = trace_frame(model, fid, jacobian=True)
    T, J = np.empty((20, 4, 4)), np.empty((20, 6, model.nv))
    NumpyProgram(trace).run(Q, [T, J])
    np.testing.assert_allclose(T, T_ref, rtol=0, atol=TOL)
    np.testing.assert_allclose(J, J_ref["aligned"], rtol=0, atol=TOL)
    # CasADi: the tracer's Jacobians in all three references.
    tracer = KinematicTracer(model)
    q = ca.SX.sym("q", model.nq)
    lower = casadi_lower.CasadiLowering(tracer.graph, q)
    outs = [lower.pose(tracer.frame_pose(fid)).homogeneous()]
    outs += [lower.matrix(tracer.frame_jacobian(fid, ref)) for ref in PIN_REFERENCES]
    f = ca.Function("f", [q], outs)
    for k, qk in enumerate(Q):
        values = [np.array(v.full()) for v in f(qk)]
        np.testing.assert_allclose(values[0], T_ref[k], rtol=0, atol=TOL)
        for value, ref in zip(values[1:], PIN_REFERENCES):
            np.testing.assert_allclose(value, J_ref[ref][k], rtol=0, atol=TOL, err_msg=ref)


@pytest.mark.parametrize(
    "name", [*[n for n, (_, f) in JOINTS.items() if f not in TRACED_FAMILIES], *UNKNOWN]
)
def test_other_joints_are_refused_clearly_and_batch_fk_falls_back(name):
    make = JOINTS[name][0] if name in JOINTS else UNKNOWN[name]
    model, fid = one_joint_model(make, seed=len(name))
    with pytest.raises(UnsupportedJoint, match=f"joint 'joint' has type {name}") as info:
        trace_frame(model, fid)
    err = info.value
    assert isinstance(err, InvalidInput) and err.joint == "joint" and err.type == name
    assert err.family == (JOINTS[name][1] if name in JOINTS else None)
    assert "traced families: revolute, continuous" in str(err)
    with pytest.raises(UnsupportedJoint):
        traced_kind(model, 1)
    with pytest.raises(UnsupportedJoint):
        KinematicTracer(model).frame_jacobian(fid, "world")
    # The universe's frames and the pose of the universe are still traced.
    assert KinematicTracer(model).joint_pose(0).p == [0.0, 0.0, 0.0]
    # Batch FK: no trace, the reason kept, and the Pinocchio loop gives the right answer.
    cache = KernelCache()
    ev = bf.evaluator(model, fid, cache, jacobian=True)
    assert ev.trace is None and f"has type {name}" in ev.unsupported
    Q = np.array([pin.randomConfiguration(model, -np.ones(model.nq), np.ones(model.nq))] * 3)
    T_ref, J_ref = pinocchio_jacobians(model, fid, Q)
    for backend in bf.BACKENDS:
        T, J = bf.jacobian_batch(model, fid, Q, cache=cache, backend=backend)
        np.testing.assert_allclose(T, T_ref, rtol=0, atol=TOL)
        np.testing.assert_allclose(J, J_ref["aligned"], rtol=0, atol=TOL)
    assert not bf.compiled_available(model, fid, cache=cache)


# ---------------------------------------------------------------------- the tracer
def test_the_tracer_memoises_and_shares_subexpressions():
    model, fid = one_joint_model(pin.JointModelRZ, seed=1)
    second = model.addFrame(pin.Frame("other", 2, pin.SE3.Random(), pin.FrameType.OP_FRAME))
    tracer = KinematicTracer(model)
    pose = tracer.frame_pose(fid)
    assert tracer.frame_pose(fid) is pose and tracer.joint_pose(2) is tracer.joint_pose(2)
    before = len(tracer.graph.nodes)
    tracer.frame_pose(second)  # same joint: only the product with its placement is new
    assert 0 < len(tracer.graph.nodes) - before <= 9 * 5 + 3 * 6
    assert tracer.frame_jacobian(fid) is tracer.frame_jacobian(fid, "aligned")
    with pytest.raises(ValueError, match="reference"):
        tracer.frame_jacobian(fid, "body")
    sin_cos = [n for n in tracer.graph.nodes if n[0] in ("sin", "cos")]
    assert len(sin_cos) == 4  # one sine and one cosine per joint, for both frames
