"""Batch frame Jacobians: every backend and reference against a loop over
pinocchio.computeFrameJacobian, every joint type, finite differences, fallbacks, edge cases."""

from __future__ import annotations

import warnings

import numpy as np
import pinocchio as pin
import pytest
from compilers import HAS_CC, needs_cc
from models import (
    JOINT_KINDS,
    PIN_REFERENCES,
    ROBOTS,
    pinocchio_jacobians,
    placement,
    random_q,
)

import manip.kinematics.batch as bf
from manip.codegen import toolchain
from manip.codegen.c_emit import batch_source
from manip.codegen.trace import UnsupportedJoint, trace_frame
from manip.errors import InvalidInput
from manip.model.context import KernelCache
from manip.model.load import load

BACKENDS = ("numpy", "compiled", "auto")
TOL = 1e-12
N = 200


def check_all(model: pin.Model, frame_id: int, Q: np.ndarray, cache: KernelCache) -> None:
    T_ref, J_ref = pinocchio_jacobians(model, frame_id, Q)
    name = model.frames[frame_id].name
    for backend in BACKENDS:
        if backend == "compiled" and not HAS_CC:
            continue
        T, J = bf.jacobian_batch(model, frame_id, Q, cache=cache, backend=backend)
        assert T.shape == (Q.shape[0], 4, 4) and J.shape == (Q.shape[0], 6, model.nv)
        assert T.dtype == J.dtype == np.float64
        assert T.flags.c_contiguous and J.flags.c_contiguous
        err = np.max(np.abs(T - T_ref), initial=0.0)
        assert err <= TOL, f"{name} {backend}: pose error {err:.3g}"
        err = np.max(np.abs(J - J_ref["aligned"]), initial=0.0)
        assert err <= TOL, f"{name} {backend}: Jacobian error {err:.3g}"
        for ref in PIN_REFERENCES:
            T2, J2 = bf.frame_jacobian_batch(
                model, frame_id, Q, cache=cache, reference=ref, backend=backend
            )
            err = np.max(np.abs(J2 - J_ref[ref]), initial=0.0)
            assert err <= TOL, f"{name} {backend} {ref}: Jacobian error {err:.3g}"
            np.testing.assert_array_equal(T2, T)


def support_columns(model: pin.Model, frame_id: int) -> np.ndarray:
    """Boolean mask of the velocity columns of the joints that support the frame."""
    mask = np.zeros(model.nv, dtype=bool)
    for j in list(model.supports[model.frames[frame_id].parentJoint])[1:]:
        joint = model.joints[j]
        mask[joint.idx_v : joint.idx_v + joint.nv] = True
    return mask


# ---------------------------------------------------------------------- robots
@pytest.mark.parametrize("name", ROBOTS)
def test_every_backend_and_reference_matches_pinocchio_on_the_tool_and_mid_chain(robots, name):
    robot = robots[name]
    model = robot.model
    Q = random_q(model, N, seed=sum(map(ord, name)))
    check_all(model, robot.frame_id(), Q, robot.cache)
    # A body frame half way along the chain: the columns beyond it are exactly zero.
    chain = list(model.supports[model.frames[robot.frame_id()].parentJoint])[1:]
    mid_joint = chain[(len(chain) - 1) // 2]
    mid = next(
        i
        for i, f in enumerate(model.frames)
        if f.parentJoint == mid_joint and f.type == pin.FrameType.BODY
    )
    check_all(model, mid, Q, robot.cache)
    mask = support_columns(model, mid)
    assert not mask.all()
    for backend in BACKENDS:
        _, J = bf.jacobian_batch(model, mid, Q, cache=robot.cache, backend=backend)
        assert np.all(J[:, :, ~mask] == 0.0)
        assert np.any(J[:, :, mask] != 0.0)


# ---------------------------------------------------------------------- hand-built model
@pytest.mark.parametrize(
    "frame", ["tool", "base_link", "world_mark", "universe", "link0", "link2", "link10"]
)
def test_hand_built_model_with_every_joint_type(every_joint, frame):
    """The tool is behind every joint type (planar base, RUBZ, unaligned revolute and prismatic,
    …, translation); link0/2/10 end the chain at RUBZ, unaligned prismatic, translation. (Each
    type alone: the next test; every link frame costs a compilation of a deep chain.)"""
    Q = random_q(every_joint.model, N, seed=5)
    fid = every_joint.frame_id(frame)
    check_all(every_joint.model, fid, Q, every_joint.cache)
    _, J = bf.jacobian_batch(every_joint.model, fid, Q, cache=every_joint.cache)
    assert np.all(J[:, :, ~support_columns(every_joint.model, fid)] == 0.0)


@pytest.mark.parametrize("kind", ["Planar", *JOINT_KINDS])
def test_each_joint_type_alone_matches_pinocchio(kind):
    """One joint between random placements: its columns follow Pinocchio's convention (the
    planar joint's (vx, vy, ω_z) in the joint's moving frame)."""
    rng = np.random.default_rng(len(kind))
    model = pin.Model()
    make = pin.JointModelPlanar if kind == "Planar" else JOINT_KINDS[kind]
    joint = model.addJoint(0, make(), placement(rng), "j")
    model.addFrame(pin.Frame("f", joint, placement(rng), pin.FrameType.OP_FRAME))
    Q = random_q(model, 50, seed=3)
    check_all(model, model.getFrameId("f"), Q, KernelCache())


def test_cos_sin_pairs_are_used_as_given_like_pinocchio(every_joint):
    model, cache = every_joint.model, every_joint.cache
    Q = np.random.default_rng(8).normal(scale=0.5, size=(30, every_joint.nq))
    for frame in ("tool", "link0", "base_link"):
        fid = every_joint.frame_id(frame)
        T_ref, J_ref = pinocchio_jacobians(model, fid, Q)
        for backend in BACKENDS:
            T, J = bf.jacobian_batch(model, fid, Q, cache=cache, backend=backend)
            np.testing.assert_allclose(T, T_ref, rtol=1e-12, atol=1e-12)
            np.testing.assert_allclose(J, J_ref["aligned"], rtol=1e-12, atol=1e-12)


def test_unsupported_joint_falls_back_to_the_pinocchio_loop(every_joint):
    model, cache = every_joint.model, every_joint.cache
    fid = every_joint.frame_id("behind_ball")
    assert bf.evaluator(model, fid, cache, jacobian=True).trace is None
    with pytest.raises(UnsupportedJoint, match="Spherical"):
        trace_frame(model, fid, jacobian=True)
    Q = random_q(model, 20, seed=6)
    check_all(model, fid, Q, cache)
    ball = model.joints[model.getJointId("ball")]
    _, J = bf.jacobian_batch(model, fid, Q, cache=cache)
    assert np.any(J[:, :, ball.idx_v : ball.idx_v + 3] != 0.0)
    # The tool is not behind the ball: traced, and the ball's columns are exactly zero.
    _, J = bf.jacobian_batch(model, every_joint.frame_id("tool"), Q, cache=cache)
    assert np.all(J[:, :, ball.idx_v : ball.idx_v + 3] == 0.0)
    assert not bf.compiled_available(model, fid, cache=cache, jacobian=True)


# ---------------------------------------------------------------------- finite differences
@pytest.mark.parametrize("name", ["puma560", "erd:panda"])
def test_jacobian_matches_central_differences_of_fk_batch(robots, name):
    """Linear part: d p_f / d q_k; angular part: the skew part of dR/dq_k · Rᵀ."""
    robot = robots[name]
    model, fid = robot.model, robot.frame_id()
    Q = random_q(model, 20, seed=11)
    T, J = bf.jacobian_batch(model, fid, Q, cache=robot.cache)
    h = 1e-6
    for k in range(model.nv):
        step = np.zeros(model.nq)
        step[k] = h
        plus = bf.fk_batch(model, fid, Q + step, cache=robot.cache)
        minus = bf.fk_batch(model, fid, Q - step, cache=robot.cache)
        dT = (plus - minus) / (2 * h)
        np.testing.assert_allclose(J[:, :3, k], dT[:, :3, 3], rtol=0, atol=1e-6)
        W = dT[:, :3, :3] @ T[:, :3, :3].transpose(0, 2, 1)  # [ω]×
        np.testing.assert_allclose(W, -W.transpose(0, 2, 1), rtol=0, atol=2e-6)
        omega = np.stack([W[:, 2, 1], W[:, 0, 2], W[:, 1, 0]], axis=1)
        np.testing.assert_allclose(J[:, 3:, k], omega, rtol=0, atol=1e-6)


# ---------------------------------------------------------------------- sizes and inputs
@pytest.mark.parametrize("backend", BACKENDS)
def test_one_and_zero_configurations(robots, backend):
    robot = robots["erd:panda"]
    model, fid = robot.model, robot.frame_id()
    Q = random_q(model, 1, seed=1)
    T_ref, J_ref = pinocchio_jacobians(model, fid, Q)
    for ref in PIN_REFERENCES:
        T, J = bf.frame_jacobian_batch(
            model, fid, Q, cache=robot.cache, reference=ref, backend=backend
        )
        assert T.shape == (1, 4, 4) and J.shape == (1, 6, model.nv)
        np.testing.assert_allclose(J, J_ref[ref], rtol=0, atol=TOL)
        np.testing.assert_allclose(T, T_ref, rtol=0, atol=TOL)
        T, J = bf.frame_jacobian_batch(
            model, fid, Q[:0], cache=robot.cache, reference=ref, backend=backend
        )
        assert T.shape == (0, 4, 4) and J.shape == (0, 6, model.nv)


@pytest.mark.parametrize("backend", BACKENDS)
def test_chunks_blocks_and_odd_layouts(robots, backend, monkeypatch):
    """Several numpy chunks and C blocks with a ragged tail; Fortran-ordered and integer Q."""
    robot = robots["stanford"]
    model, fid = robot.model, robot.frame_id()
    monkeypatch.setattr(bf, "CHUNK", 64)
    Q = np.asfortranarray(random_q(model, 601, seed=9))
    T_ref, J_ref = pinocchio_jacobians(model, fid, Q)
    T, J = bf.jacobian_batch(model, fid, Q, cache=robot.cache, backend=backend)
    np.testing.assert_allclose(T, T_ref, rtol=0, atol=TOL)
    np.testing.assert_allclose(J, J_ref["aligned"], rtol=0, atol=TOL)
    Qi = np.ones((3, robot.nq), dtype=int)
    _, J = bf.jacobian_batch(model, fid, Qi, cache=robot.cache, backend=backend)
    np.testing.assert_allclose(J, pinocchio_jacobians(model, fid, Qi.astype(float))[1]["aligned"], atol=TOL)


def test_pose_and_jacobian_evaluators_are_cached_separately(robots):
    robot = robots["rpr"]
    model, fid = robot.model, robot.frame_id()
    Q = random_q(model, 10, seed=2)
    cache = KernelCache()
    T, _ = bf.jacobian_batch(model, fid, Q, cache=cache)
    # Two compiled kernels (poses; poses and Jacobians): the same formulas, though the C
    # compiler may contract them into fused multiply-adds differently (last-bit differences).
    np.testing.assert_allclose(bf.fk_batch(model, fid, Q, cache=cache), T, rtol=0, atol=1e-15)
    assert cache.slots() == {bf.EVALUATORS.name: 2}
    evaluators = [cache.get(bf.EVALUATORS(id(model), fid, kind)) for kind in (False, True)]
    assert [ev.jacobian for ev in evaluators if ev is not None] == [False, True]
    bf.jacobian_batch(model, fid, Q, cache=cache)
    assert len(cache) == 2


def test_invalid_inputs(robots):
    robot = robots["planar2r"]
    model, fid, Q = robot.model, robot.frame_id(), np.zeros((3, 2))
    with pytest.raises(InvalidInput, match="auto, compiled, numpy"):
        bf.jacobian_batch(model, fid, Q, cache=robot.cache, backend="cuda")
    with pytest.raises(InvalidInput, match=r"shape \(N, 2\)"):
        bf.jacobian_batch(model, fid, np.zeros((3, 5)), cache=robot.cache)
    with pytest.raises(InvalidInput, match="out of range"):
        bf.jacobian_batch(model, -1, Q, cache=robot.cache)
    with pytest.raises(InvalidInput, match="aligned, world, local"):
        bf.frame_jacobian_batch(model, fid, Q, cache=robot.cache, reference="body")
    T, J = bf.jacobian_batch(model, fid, Q, cache=robot.cache)
    with pytest.raises(InvalidInput, match=r"\(N, 6, nv\)"):
        bf.express_jacobian(T, J[:2], "world")
    # Pinocchio's enum is accepted too.
    np.testing.assert_array_equal(
        bf.express_jacobian(T, J, pin.LOCAL), bf.express_jacobian(T, J, "local")
    )
    assert bf.express_jacobian(T, J, "aligned") is J


# ---------------------------------------------------------------------- compiler handling
def test_no_compiler_auto_uses_numpy_or_the_loop_and_compiled_raises(robots, monkeypatch):
    robot = robots["puma560"]
    model, fid = robot.model, robot.frame_id()
    Q = random_q(model, bf.SMALL_N_JACOBIAN + 10, seed=2)
    T_ref, J_ref = pinocchio_jacobians(model, fid, Q)
    monkeypatch.setattr(toolchain, "find_compiler", lambda: None)
    cache = KernelCache()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        T, J = bf.jacobian_batch(model, fid, Q, cache=cache, backend="auto")
        T3, J3 = bf.jacobian_batch(model, fid, Q[:3], cache=cache, backend="auto")
    np.testing.assert_allclose(J, J_ref["aligned"], rtol=0, atol=TOL)
    np.testing.assert_allclose(J3, J_ref["aligned"][:3], rtol=0, atol=TOL)
    np.testing.assert_allclose(T3, T_ref[:3], rtol=0, atol=TOL)
    assert not bf.compiled_available(model, fid, cache=cache, jacobian=True)
    with pytest.raises(bf.CompilerNotFound, match="no C compiler"):
        bf.jacobian_batch(model, fid, Q, cache=cache, backend="compiled")


@needs_cc
def test_the_jacobian_kernel_is_verified_against_pinocchio(robots, monkeypatch, tmp_path):
    robot = robots["planar3r"]
    model, fid = robot.model, robot.frame_id()
    ev = bf.evaluator(model, fid, robot.cache, jacobian=True)
    kernel = ev.compiled()
    assert bf.compiled_available(model, fid, cache=robot.cache, jacobian=True)
    assert bf.check_jacobian_kernel(kernel, model, fid) == ""

    def wrong_jacobian(Q, outs):  # right pose, one wrong entry in J
        kernel(Q, outs)
        outs[1][:, 0, 0] += 1e-6

    assert "disagrees" in bf.check_jacobian_kernel(wrong_jacobian, model, fid)

    # A library failing the Jacobian check is never used; auto falls back silently.
    monkeypatch.setenv("MANIP_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(toolchain, "LIBRARIES", toolchain.LibraryRegistry())
    monkeypatch.setattr(bf, "check_jacobian_kernel", lambda fn, m, f: "disagrees (simulated)")
    Q = random_q(model, 300, seed=12)
    cache = KernelCache()
    with pytest.raises(bf.CompilationFailed, match="simulated"):
        bf.jacobian_batch(model, fid, Q, cache=cache, backend="compiled")
    _, J = bf.jacobian_batch(model, fid, Q, cache=cache, backend="auto")
    np.testing.assert_allclose(J, pinocchio_jacobians(model, fid, Q)[1]["aligned"], rtol=0, atol=TOL)
    assert not list((tmp_path / "batch_fk").glob("*.so"))
    # The pose kernel of the same frame is unaffected.
    T = bf.fk_batch(model, fid, Q, cache=cache, backend="compiled")
    np.testing.assert_allclose(T, pinocchio_jacobians(model, fid, Q)[0], rtol=0, atol=TOL)


@needs_cc
def test_generated_jacobian_source_writes_two_arrays():
    robot = load("puma560")
    trace = trace_frame(robot.model, robot.frame_id(), jacobian=True)
    assert trace.widths == (16, 36)
    source = batch_source(trace)
    assert "void manip_batch(" in source and "manip_fk_batch" not in source
    kinds = [trace.graph.nodes[n][0] for n in trace.live_nodes()]
    assert kinds.count("sin") == kinds.count("cos") == 6  # shared with the pose
    assert len(kinds) < 250
