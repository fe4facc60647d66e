"""The same trace lowered three ways (numpy program, C, CasADi SX) gives Pinocchio's poses and
Jacobians; the C point statements build through the toolchain; the mirror uses the trace."""

from __future__ import annotations

import ctypes

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest
from compilers import needs_cc
from models import pinocchio_jacobians, unit

import manip.kinematics.batch as bf
import manip.symbolic as sym
from manip.codegen import toolchain
from manip.codegen.batch_kernel import compile_batch_kernel
from manip.codegen.c_emit import ENTRY_MULTI, batch_source, c_literal, c_point_statements
from manip.codegen.casadi_lower import CasadiLowering, trace_function
from manip.codegen.numpy_program import NumpyProgram
from manip.codegen.trace import KinematicTracer, trace_frame
from manip.model.joints import joint_kind

TOL = 1e-12


@pytest.fixture(scope="module")
def chain() -> pin.Model:
    """A planar base carrying one joint of every traced family (aligned and unaligned axes)."""
    rng = np.random.default_rng(11)

    def placement() -> pin.SE3:
        return pin.SE3(pin.exp3(rng.normal(size=3)), rng.uniform(-0.5, 0.5, 3))

    model = pin.Model()
    joint = model.addJoint(0, pin.JointModelPlanar(), placement(), "base")
    for k, make in enumerate(
        [
            pin.JointModelRUBZ,
            lambda: pin.JointModelRevoluteUnaligned(unit([0.3, -0.4, 0.5])),
            lambda: pin.JointModelPrismaticUnaligned(unit([1.0, 2.0, -2.0])),
            pin.JointModelRX,
            pin.JointModelPY,
            pin.JointModelTranslation,
            pin.JointModelRZ,
        ]
    ):
        joint = model.addJoint(joint, make(), placement(), f"j{k}")
    model.addFrame(pin.Frame("tool", joint, placement(), pin.FrameType.OP_FRAME))
    return model


def configurations(model: pin.Model, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    Q = rng.uniform(-1.5, 1.5, size=(n, model.nq))
    for joint in list(model.joints)[1:]:
        family, i = joint_kind(joint).family, joint.idx_q
        if family in ("continuous", "planar"):
            c = i if family == "continuous" else i + 2
            a = rng.uniform(-np.pi, np.pi, n)
            Q[:, c], Q[:, c + 1] = np.cos(a), np.sin(a)
    return Q


def aligned_reference(model, fid, Q):
    """Pinocchio's poses and LOCAL_WORLD_ALIGNED Jacobians over ``Q``."""
    T, J = pinocchio_jacobians(model, fid, Q)
    return T, J["aligned"]


def test_numpy_and_casadi_lowerings_agree_with_pinocchio(chain):
    fid = chain.getFrameId("tool")
    trace = trace_frame(chain, fid, jacobian=True)
    Q = configurations(chain, 40, seed=1)
    T_ref, J_ref = aligned_reference(chain, fid, Q)
    T, J = np.empty((40, 4, 4)), np.empty((40, 6, chain.nv))
    NumpyProgram(trace).run(Q, [T, J], chunk=7)  # several chunks and a ragged tail
    np.testing.assert_allclose(T, T_ref, rtol=0, atol=TOL)
    np.testing.assert_allclose(J, J_ref, rtol=0, atol=TOL)
    f = trace_function(trace, "fkj")
    assert f.size_out(0) == (16, 1) and f.size_out(1) == (6 * chain.nv, 1)
    for k, q in enumerate(Q[:10]):
        pose, jac = (np.asarray(v.full())[:, 0] for v in f(q))
        np.testing.assert_allclose(pose.reshape(4, 4), T_ref[k], rtol=0, atol=TOL)
        np.testing.assert_allclose(jac.reshape(6, chain.nv), J_ref[k], rtol=0, atol=TOL)


def test_the_casadi_lowering_keeps_zeros_structural_and_shares_nodes():
    model = pin.Model()
    a = model.addJoint(0, pin.JointModelRZ(), pin.SE3.Identity(), "a")
    model.addJoint(0, pin.JointModelRX(), pin.SE3.Identity(), "b")  # another branch
    model.addFrame(pin.Frame("f", a, pin.SE3(np.eye(3), np.array([1.0, 0, 0])), pin.OP_FRAME))
    fid = model.getFrameId("f")
    tracer = KinematicTracer(model)
    lowering = CasadiLowering(tracer.graph, ca.SX.sym("q", model.nq))
    J = lowering.matrix(tracer.frame_jacobian(fid))
    assert J.shape == (6, 2) and J[:, 1].nnz() == 0  # joint b does not move the frame
    assert J[2, 0].nnz() == 0 and J[5, 0].nnz() == 1  # ω = e_z, no linear z
    pose = lowering.pose(tracer.frame_pose(fid))
    assert ca.is_equal(lowering.pose(tracer.frame_pose(fid)).p, pose.p)  # memoised nodes
    assert pose.R[2, 0].nnz() == 0 and pose.R[2, 2].is_one()


def test_the_mirror_takes_its_kinematics_from_the_trace(chain):
    sm = sym.SymbolicModel(chain, tool_frame="tool")
    fid = chain.getFrameId("tool")
    trace = trace_frame(chain, fid, jacobian=True)
    trace_fn = trace_function(trace, "fkj")
    mirror_fn = ca.Function("m", [sm.q], [sm.frame_transform(), sm.frame_jacobian()])
    # The same folded operations: as many sines and cosines, no more instructions than the
    # trace's own lowering needs (plus the structural layout of T).
    for fn in (trace_fn, mirror_fn):
        ops = [fn.instruction_id(k) for k in range(fn.n_instructions())]
        assert ops.count(ca.OP_SIN) == ops.count(ca.OP_COS) == 3  # j1 (RevoluteUnaligned), RX, RZ
    for q in configurations(chain, 5, seed=2):
        T, J = (np.asarray(v.full()) for v in mirror_fn(q))
        pose, jac = (np.asarray(v.full())[:, 0] for v in trace_fn(q))
        np.testing.assert_allclose(T, pose.reshape(4, 4), rtol=0, atol=1e-15)
        np.testing.assert_allclose(J, jac.reshape(6, chain.nv), rtol=0, atol=1e-15)


@needs_cc
def test_the_c_batch_kernel_is_built_by_the_toolchain_and_verified(chain, monkeypatch, fresh_cache):
    fid = chain.getFrameId("tool")
    trace = trace_frame(chain, fid, jacobian=True)
    assert f"void {ENTRY_MULTI}(" in batch_source(trace)
    built = compile_batch_kernel(trace, lambda k: bf.check_jacobian_kernel(k, chain, fid))
    assert built.origin == "built" and built.path.parent == fresh_cache / "batch_fk"
    Q = configurations(chain, 1000, seed=3)  # several blocks and a ragged tail
    T, J = np.empty((1000, 4, 4)), np.empty((1000, 6, chain.nv))
    built.value(Q, [T, J])
    T_ref, J_ref = aligned_reference(chain, fid, Q)
    np.testing.assert_allclose(T, T_ref, rtol=0, atol=TOL)
    np.testing.assert_allclose(J, J_ref, rtol=0, atol=TOL)


@needs_cc
def test_point_statements_compile_into_a_callers_own_function(chain, monkeypatch, fresh_cache):
    """The IK kernel's way: the trace's straight-line C inside a function of one's own."""
    fid = chain.getFrameId("tool")
    trace = trace_frame(chain, fid, jacobian=True)
    lines = c_point_statements(trace, "q", ("T", "J"))
    source = "\n".join([
        "#include <math.h>",
        f"double manip_scale(void) {{ return {c_literal(0.1)}; }}",
        "void point(const double *q, double *T, double *J)",
        "{",
        *lines,
        "}",
    ])
    built = toolchain.compile_cached(
        source,
        kind="test_point",
        prefix="point",
        flag_sets=toolchain.SCALAR_FLAGS,
        load=lambda path: ctypes.CDLL(str(path)),
    )
    point = built.value.point
    point.argtypes = [ctypes.c_void_p] * 3
    manip_scale = built.value.manip_scale
    manip_scale.restype = ctypes.c_double
    assert manip_scale() == 0.1
    q = np.ascontiguousarray(configurations(chain, 1, seed=4)[0])
    T, J = np.empty((4, 4)), np.empty((6, chain.nv))
    point(q.ctypes.data, T.ctypes.data, J.ctypes.data)
    T_ref, J_ref = aligned_reference(chain, fid, q[None])
    np.testing.assert_allclose(T, T_ref[0], rtol=0, atol=TOL)
    np.testing.assert_allclose(J, J_ref[0], rtol=0, atol=TOL)
