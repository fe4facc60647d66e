"""Batch forward kinematics: every backend against a loop over Pinocchio, fallbacks, edge cases."""

from __future__ import annotations

import shutil
import subprocess
import warnings

import numpy as np
import pinocchio as pin
import pytest
from compilers import HAS_CC, needs_cc
from models import ROBOTS, pinocchio_poses, random_q

import manip.kinematics.batch as bf
from manip.codegen import toolchain
from manip.codegen.c_emit import batch_source
from manip.codegen.trace import UnsupportedJoint, trace_frame
from manip.errors import InvalidInput, ManipError
from manip.kinematics import fk_batch as robot_fk_batch
from manip.model.context import KernelCache
from manip.model.load import load
from manip.model.robot import Robot

BACKENDS = ("numpy", "compiled", "auto")
TOL = 1e-12
N = 200


def check_all_backends(model: pin.Model, frame_id: int, Q: np.ndarray, cache: KernelCache) -> None:
    ref = pinocchio_poses(model, frame_id, Q)
    for backend in BACKENDS:
        if backend == "compiled" and not HAS_CC:
            continue
        out = bf.fk_batch(model, frame_id, Q, cache=cache, backend=backend)
        assert out.shape == ref.shape and out.dtype == np.float64
        err = np.max(np.abs(out - ref))
        assert err <= TOL, f"{model.frames[frame_id].name} {backend}: max error {err:.3g}"


@pytest.mark.parametrize("name", ROBOTS)
def test_every_backend_matches_pinocchio_on_the_tool_and_a_mid_chain_frame(robots, name):
    robot = robots[name]
    model = robot.model
    Q = random_q(model, N, seed=sum(map(ord, name)))
    check_all_backends(model, robot.frame_id(), Q, robot.cache)
    # A body frame half way along the chain (not the tool frame).
    tool_parent = model.frames[robot.frame_id()].parentJoint
    chain = list(model.supports[tool_parent])[1:]
    mid_joint = chain[(len(chain) - 1) // 2]
    mid = next(
        i
        for i, f in enumerate(model.frames)
        if f.parentJoint == mid_joint and f.type == pin.FrameType.BODY
    )
    assert mid != robot.frame_id()
    check_all_backends(model, mid, Q, robot.cache)


def test_the_kinematics_entry_point_uses_the_robot_cache(robots):
    robot = robots["puma560"]
    Q = random_q(robot.model, 50, seed=3)
    out = robot_fk_batch(robot, Q)
    ref = pinocchio_poses(robot.model, robot.frame_id(), Q)
    np.testing.assert_allclose(out, ref, rtol=0, atol=TOL)
    key = bf.EVALUATORS(id(robot.model), robot.frame_id(), False)
    assert isinstance(robot.cache.get(key), bf.Evaluator)
    single = robot_fk_batch(robot, Q[0], "link3")  # one (nq,) row, another frame
    assert single.shape == (1, 4, 4)
    ref = pinocchio_poses(robot.model, robot.frame_id("link3"), Q[:1])
    np.testing.assert_allclose(single[0], ref[0], rtol=0, atol=TOL)


# ---------------------------------------------------------------------- hand-built model
def mobile_q(robot: Robot, n: int, seed: int) -> np.ndarray:
    """``random_q`` with the ball's quaternions drawn from a generator of their own."""
    Q = random_q(robot.model, n, seed)
    ball = robot.model.joints[robot.model.getJointId("ball")]
    quat = np.random.default_rng(seed).normal(size=(n, 4))
    Q[:, ball.idx_q : ball.idx_q + 4] = quat / np.linalg.norm(quat, axis=1, keepdims=True)
    return Q


@pytest.mark.parametrize(
    "frame", ["tool", "link0", "link1", "link2", "link6", "base_link", "world_mark", "universe"]
)
def test_hand_built_model_with_continuous_unaligned_and_planar_joints(every_joint, frame):
    Q = mobile_q(every_joint, N, seed=5)
    check_all_backends(every_joint.model, every_joint.frame_id(frame), Q, every_joint.cache)


def test_unsupported_joint_falls_back_to_the_pinocchio_loop(every_joint):
    model, cache = every_joint.model, every_joint.cache
    fid = every_joint.frame_id("behind_ball")
    assert bf.evaluator(model, fid, cache).trace is None
    assert "joint 'ball' has type Spherical" in bf.evaluator(model, fid, cache).unsupported
    with pytest.raises(UnsupportedJoint, match="Spherical"):
        trace_frame(model, fid)
    Q = mobile_q(every_joint, 20, seed=6)
    check_all_backends(model, fid, Q, cache)


def test_cos_sin_pairs_are_used_as_given_like_pinocchio(every_joint):
    Q = np.random.default_rng(8).normal(scale=0.5, size=(30, every_joint.nq))
    for frame in ("tool", "link2"):
        fid = every_joint.frame_id(frame)
        ref = pinocchio_poses(every_joint.model, fid, Q)
        for backend in BACKENDS:
            out = bf.fk_batch(
                every_joint.model, fid, Q, cache=every_joint.cache, backend=backend
            )
            np.testing.assert_allclose(out, ref, rtol=1e-12, atol=1e-12)


# ---------------------------------------------------------------------- sizes and inputs
@pytest.mark.parametrize("backend", BACKENDS)
def test_one_and_zero_configurations(robots, backend):
    robot = robots["erd:panda"]
    fid = robot.frame_id()
    Q = random_q(robot.model, 1, seed=1)
    one = bf.fk_batch(robot.model, fid, Q, cache=robot.cache, backend=backend)
    assert one.shape == (1, 4, 4)
    np.testing.assert_allclose(one, pinocchio_poses(robot.model, fid, Q), rtol=0, atol=TOL)
    none = bf.fk_batch(robot.model, fid, Q[:0], cache=robot.cache, backend=backend)
    assert none.shape == (0, 4, 4)


@pytest.mark.parametrize("backend", BACKENDS)
def test_chunks_blocks_and_odd_layouts(robots, backend, monkeypatch):
    """Several numpy chunks and C blocks with a ragged tail; Fortran-ordered and integer Q."""
    robot = robots["stanford"]
    fid = robot.frame_id()
    monkeypatch.setattr(bf, "CHUNK", 64)
    Q = random_q(robot.model, 601, seed=9)
    check_all_backends(robot.model, fid, np.asfortranarray(Q), robot.cache)
    Qi = np.ones((3, robot.nq), dtype=int)
    out = bf.fk_batch(robot.model, fid, Qi, cache=robot.cache, backend=backend)
    np.testing.assert_allclose(out, pinocchio_poses(robot.model, fid, Qi.astype(float)), atol=TOL)


def test_threads_share_a_cache_safely(robots, monkeypatch):
    from concurrent.futures import ThreadPoolExecutor

    robot = robots["ur5"]
    fid = robot.frame_id()
    monkeypatch.setattr(bf, "CHUNK", 256)
    batches = [random_q(robot.model, 3000, seed=s) for s in range(4)]
    refs = [pinocchio_poses(robot.model, fid, Q) for Q in batches]
    for backend in ("numpy", "auto"):

        def run(Q, backend=backend):
            return bf.fk_batch(robot.model, fid, Q, cache=robot.cache, backend=backend)

        with ThreadPoolExecutor(4) as pool:
            outs = list(pool.map(run, batches))
        for out, ref in zip(outs, refs):
            np.testing.assert_allclose(out, ref, rtol=0, atol=TOL)


def test_invalid_inputs(robots):
    robot = robots["planar2r"]
    model, fid, Q = robot.model, robot.frame_id(), np.zeros((3, 2))
    with pytest.raises(InvalidInput, match="auto, compiled, numpy"):
        bf.fk_batch(model, fid, Q, cache=robot.cache, backend="cuda")
    with pytest.raises(InvalidInput, match=r"shape \(N, 2\)"):
        bf.fk_batch(model, fid, np.zeros((3, 5)), cache=robot.cache)
    with pytest.raises(InvalidInput, match=r"shape \(N, 2\)"):
        bf.fk_batch(model, fid, np.zeros(2), cache=robot.cache)
    with pytest.raises(InvalidInput, match="out of range"):
        bf.fk_batch(model, len(model.frames), Q, cache=robot.cache)
    with pytest.raises(InvalidInput, match="array of numbers"):
        bf.fk_batch(model, fid, [["a", "b"]], cache=robot.cache)
    with pytest.raises(InvalidInput, match="integer"):
        bf.fk_batch(model, "tool", Q, cache=robot.cache)  # type: ignore[arg-type]


# ---------------------------------------------------------------------- compiler handling
def test_no_compiler_auto_uses_numpy_and_compiled_raises(robots, monkeypatch):
    robot = robots["puma560"]
    model, fid = robot.model, robot.frame_id()
    Q = random_q(model, bf.SMALL_N + 10, seed=2)
    ref = pinocchio_poses(model, fid, Q)
    for how in ("env", "lookup"):
        with monkeypatch.context() as mp:
            if how == "env":
                mp.setenv("CC", "/nonexistent/bin/cc")
            else:
                mp.setattr(toolchain, "find_compiler", lambda: None)
            cache = KernelCache()  # fresh: no kernel loaded for this model yet
            with warnings.catch_warnings():
                warnings.simplefilter("error")
                out = bf.fk_batch(model, fid, Q, cache=cache, backend="auto")
                small = bf.fk_batch(model, fid, Q[:3], cache=cache, backend="auto")
            np.testing.assert_allclose(out, ref, rtol=0, atol=TOL)
            np.testing.assert_allclose(small, ref[:3], rtol=0, atol=TOL)
            assert not bf.compiled_available(model, fid, cache=cache)
            with pytest.raises(bf.CompilerNotFound, match="no C compiler") as info:
                bf.fk_batch(model, fid, Q, cache=cache, backend="compiled")
            assert isinstance(info.value, ManipError)
            if how == "env":
                assert "/nonexistent/bin/cc" in str(info.value)


def test_failing_compiler_auto_falls_back_and_compiled_raises(robots, monkeypatch, fresh_cache):
    false = shutil.which("false")
    if false is None:
        pytest.skip("no `false` program")
    robot = robots["scara"]
    model, fid = robot.model, robot.frame_id()
    monkeypatch.setenv("CC", false)
    Q = random_q(model, 300, seed=4)
    cache = KernelCache()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        out = bf.fk_batch(model, fid, Q, cache=cache, backend="auto")
    np.testing.assert_allclose(out, pinocchio_poses(model, fid, Q), rtol=0, atol=TOL)
    with pytest.raises(bf.CompilationFailed, match="could not build"):
        bf.fk_batch(model, fid, Q, cache=cache, backend="compiled")
    with pytest.raises(bf.CompilationFailed):  # remembered, also for a new cache
        bf.fk_batch(model, fid, Q, cache=KernelCache(), backend="compiled")
    assert not list((fresh_cache / "batch_fk").glob("*.so"))


@needs_cc
def test_a_library_that_disagrees_with_pinocchio_is_never_used(robots, monkeypatch, fresh_cache):
    robot = robots["planar3r"]
    model, fid = robot.model, robot.frame_id()
    checked = []

    def wrong(fn, model, frame_id):
        checked.append(fn)
        return "compiled kernel disagrees with Pinocchio (simulated)"

    monkeypatch.setattr(bf, "check_pose_kernel", wrong)
    Q = random_q(model, 300, seed=12)
    cache = KernelCache()
    with pytest.raises(bf.CompilationFailed, match="simulated"):
        bf.fk_batch(model, fid, Q, cache=cache, backend="compiled")
    assert len(checked) == len(bf.C_FLAGS)  # every flag set was tried
    out = bf.fk_batch(model, fid, Q, cache=cache, backend="auto")  # numpy, silently
    np.testing.assert_allclose(out, pinocchio_poses(model, fid, Q), rtol=0, atol=TOL)
    assert not list((fresh_cache / "batch_fk").glob("*.so"))


@needs_cc
def test_compiled_library_is_cached_on_disk_and_reused(robots, monkeypatch, fresh_cache):
    robot = robots["rpr"]
    model, fid = robot.model, robot.frame_id()
    Q = random_q(model, 100, seed=10)
    ref = pinocchio_poses(model, fid, Q)
    out = bf.fk_batch(model, fid, Q, cache=KernelCache(), backend="compiled")
    np.testing.assert_allclose(out, ref, rtol=0, atol=TOL)
    libs = list((fresh_cache / "batch_fk").glob("fk_*.so"))
    assert len(libs) == 1
    assert not list((fresh_cache / "batch_fk").glob("build_*"))  # no leftovers

    # A new process (simulated: nothing loaded) finds it without running the compiler.
    monkeypatch.setattr(toolchain, "LIBRARIES", toolchain.LibraryRegistry())

    def no_compiler(*args, **kwargs):
        raise AssertionError("the compiler ran although the library was cached")

    monkeypatch.setattr(subprocess, "run", no_compiler)
    cache = KernelCache()
    out = bf.fk_batch(model, fid, Q, cache=cache, backend="compiled")
    np.testing.assert_allclose(out, ref, rtol=0, atol=TOL)
    ev = cache.get(bf.EVALUATORS(id(model), fid, False))
    assert ev is not None and ev.library == libs[0]


@needs_cc
def test_generated_source_folds_constants():
    robot = load("puma560")
    trace = trace_frame(robot.model, robot.frame_id())
    source = batch_source(trace)
    assert "2.220446049250313e-16" not in source  # URDF round-off snapped to 0
    kinds = [trace.graph.nodes[n][0] for n in trace.live_nodes()]
    assert kinds.count("sin") == kinds.count("cos") == 6
    assert len(kinds) < 130  # a dense 4×4 product per joint would need > 6 × 100 operations
