"""The fast IK solver (manip.ik.fast, batch damped least squares): convergence, limits,
unreachable targets, the compiled and numpy backends against a pure-Python/Pinocchio reference of
the same algorithm, log3, fallbacks, verification and input checks."""

from __future__ import annotations

import ctypes
import warnings

import numpy as np
import pinocchio as pin
import pytest
from compilers import HAS_CC, needs_cc
from models import pinocchio_poses

from manip.codegen import toolchain
from manip.codegen.c_emit import c_point_statements
from manip.codegen.trace import trace_frame
from manip.errors import CompilationFailed, CompilerNotFound, InvalidInput
from manip.ik import fast as K
from manip.ik.fast import build
from manip.ik.fast.solver import solver_for
from manip.model.context import KernelCache
from manip.model.robot import Robot

BACKENDS = ("compiled", "numpy") if HAS_CC else ("numpy",)


def box(model: pin.Model) -> tuple[np.ndarray, np.ndarray]:
    """The model's limits, ±π where unbounded or huge."""
    lo = np.array(model.lowerPositionLimit, dtype=float)
    hi = np.array(model.upperPositionLimit, dtype=float)
    wide = ~(np.abs(lo) < 100) | ~(np.abs(hi) < 100)
    lo[wide], hi[wide] = -np.pi, np.pi
    return lo, hi


def random_q(model: pin.Model, n: int, rng: np.random.Generator) -> np.ndarray:
    """Configurations inside the limits (±π where unbounded), unit (cos, sin) pairs: one
    uniform draw over the box, then the pairs' angles (not ``models.random_q``, which draws
    joint by joint from a seed; these tests' numbers come from this order)."""
    lo, hi = box(model)
    Q = rng.uniform(lo, hi, (n, model.nq))
    for joint in list(model.joints)[1:]:
        short = joint.shortname()
        i = joint.idx_q + (2 if short == "JointModelPlanar" else 0)
        if short.startswith("JointModelRUB") or short == "JointModelPlanar":
            angle = rng.uniform(-np.pi, np.pi, n)
            Q[:, i], Q[:, i + 1] = np.cos(angle), np.sin(angle)
    return Q


def limited(model: pin.Model) -> np.ndarray:
    """Coordinates with limits: those of joints with nq == nv."""
    mask = np.zeros(model.nq, dtype=bool)
    for joint in list(model.joints)[1:]:
        if joint.nq == joint.nv:
            mask[joint.idx_q : joint.idx_q + joint.nq] = True
    return mask


def pinocchio_errors(model, frame_id, Q, targets) -> tuple[np.ndarray, np.ndarray]:
    """Position [m] and orientation [rad] errors by Pinocchio FK and pin.log3."""
    T = pinocchio_poses(model, frame_id, Q)
    pos = np.linalg.norm(targets[:, :3, 3] - T[:, :3, 3], axis=1)
    ang = np.array(
        [np.linalg.norm(pin.log3(a[:3, :3] @ b[:3, :3].T)) for a, b in zip(targets, T)]
    )
    return pos, ang


# ---------------------------------------------------------------------- reference algorithm
def reference_dls(
    model: pin.Model,
    frame_id: int,
    targets: np.ndarray,
    q0: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
    *,
    position_only: bool = False,
    weights: np.ndarray | None = None,
    max_iter: int = 100,
    tol_position: float = 1e-6,
    tol_orientation: float = 1e-6,
    lambda0: float = K.LAMBDA0,
    lambda_scale: float = K.LAMBDA_SCALE,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The kernel's algorithm one row at a time with Pinocchio (computeFrameJacobian, log3,
    integrate) and numpy.linalg: (q, position error, orientation error, iterations, status)."""
    data = model.createData()
    m = 3 if position_only else 6
    w = (np.ones(6) if weights is None else np.asarray(weights, dtype=float))[:m]
    lim = limited(model)
    lo, hi = np.where(lim, lower, -np.inf), np.where(lim, upper, np.inf)
    pairs = []
    vq = -np.ones(model.nv, dtype=int)  # velocity -> limited coordinate of a supporting joint
    support = set(model.supports[model.frames[frame_id].parentJoint])
    for j, joint in enumerate(model.joints):
        short = joint.shortname()
        if short.startswith("JointModelRUB"):
            pairs.append(joint.idx_q)
        elif short == "JointModelPlanar":
            pairs.append(joint.idx_q + 2)
        elif j in support and j > 0 and joint.nq == joint.nv:
            for k in range(joint.nv):
                vq[joint.idx_v + k] = joint.idx_q + k

    def evaluate(q):
        J = pin.computeFrameJacobian(model, data, q, frame_id, pin.LOCAL_WORLD_ALIGNED)
        return data.oMf[frame_id].homogeneous.copy(), np.asarray(J).reshape(6, model.nv)

    def error(Tt, T):
        e = np.concatenate([Tt[:3, 3] - T[:3, 3], pin.log3(Tt[:3, :3] @ T[:3, :3].T)])
        return e[:m], np.linalg.norm(e[3:])

    out = np.empty_like(q0)
    pos_err, ang_err = np.empty(len(q0)), np.empty(len(q0))
    iterations, status = np.zeros(len(q0), dtype=int), np.zeros(len(q0), dtype=int)
    for row, (Tt, start) in enumerate(zip(targets, q0)):
        q = np.clip(start, lo, hi)
        for i in pairs:
            q[i : i + 2] /= np.hypot(q[i], q[i + 1])
        T, J = evaluate(q)
        e, theta = error(Tt, T)
        f = np.sum((w * e) ** 2)
        lam, it = lambda0, 0
        while True:
            if np.linalg.norm(e[:3]) <= tol_position and (m == 3 or theta <= tol_orientation):
                code = K.CONVERGED
                break
            if it >= max_iter:
                code = K.MAX_ITER
                break
            if not lam <= K.LAMBDA_MAX:
                code = K.STALLED
                break
            it += 1
            Jw, b = w[:, None] * J[:m], w * e
            fixed = np.zeros(model.nv, dtype=bool)
            dq = np.zeros(model.nv)
            try:
                while True:  # clamping loop
                    Jf = np.where(fixed, 0.0, Jw)
                    A = Jf @ Jf.T + lam**2 * np.eye(m)
                    np.linalg.cholesky(A)
                    y = np.linalg.solve(A, b - Jw[:, fixed] @ dq[fixed])
                    dq[~fixed] = (Jf.T @ y)[~fixed]
                    hits = [
                        c
                        for c in range(model.nv)
                        if vq[c] >= 0
                        and not fixed[c]
                        and not lo[vq[c]] <= q[vq[c]] + dq[c] <= hi[vq[c]]
                    ]
                    if not hits:
                        break
                    for c in hits:
                        dq[c] = np.clip(q[vq[c]] + dq[c], lo[vq[c]], hi[vq[c]]) - q[vq[c]]
                        fixed[c] = True
            except np.linalg.LinAlgError:
                lam *= lambda_scale
                continue
            qn = np.clip(pin.integrate(model, q, dq), lo, hi)
            Tn, Jn = evaluate(qn)
            en, thetan = error(Tt, Tn)
            fn = np.sum((w * en) ** 2)
            if fn < f:
                q, T, J, e, theta, f = qn, Tn, Jn, en, thetan, fn
                lam = max(lam / lambda_scale, K.LAMBDA_MIN)
            else:
                lam *= lambda_scale
        out[row], iterations[row], status[row] = q, it, code
        pos_err[row] = np.linalg.norm(Tt[:3, 3] - T[:3, 3])
        ang_err[row] = np.linalg.norm(pin.log3(Tt[:3, :3] @ T[:3, :3].T))
    return out, pos_err, ang_err, iterations, status


# ---------------------------------------------------------------------- a mobile manipulator
# Not the suite's ``every_joint`` robot: a short chain with limits set for the solver (and no
# unsupported spherical branch), seeded on its own.
@pytest.fixture(scope="module")
def mobile() -> Robot:
    """Planar base, a continuous joint, revolute and prismatic joints: every integration rule."""
    rng = np.random.default_rng(3)

    def placement() -> pin.SE3:
        return pin.SE3(pin.exp3(rng.normal(scale=0.5, size=3)), rng.uniform(-0.3, 0.3, 3))

    model = pin.Model()
    joint = model.addJoint(0, pin.JointModelPlanar(), pin.SE3.Identity(), "base")
    for k, make in enumerate(
        [pin.JointModelRUBZ, pin.JointModelRY, pin.JointModelPX, pin.JointModelRZ, pin.JointModelRX]
    ):
        joint = model.addJoint(joint, make(), placement(), f"j{k}")
    model.addFrame(pin.Frame("tool", joint, placement(), pin.FrameType.OP_FRAME))
    model.lowerPositionLimit = np.array([-5, -5, -1, -1, -1, -1, -2.5, -0.4, -2.5, -2.5])
    model.upperPositionLimit = np.array([5, 5, 1, 1, 1, 1, 2.5, 0.4, 2.5, 2.5])
    return Robot("mobile", model, pin.GeometryModel(), pin.GeometryModel(), "tool")


def solve(robot, targets, q0, **kw):
    kw.setdefault("lower", robot.lower)
    kw.setdefault("upper", robot.upper)
    return K.dls_batch(robot.model, robot.frame_id(), targets, q0, cache=robot.cache, **kw)


# ---------------------------------------------------------------------- convergence
@pytest.mark.parametrize(
    "name, position_only",
    [("puma560", False), ("erd:panda", False), ("erd:ur5", False), ("planar3r", False),
     ("planar2r", True), ("scara", False)],
)
def test_reachable_targets_converge_and_pinocchio_agrees(robots, name, position_only):
    robot = robots[name]
    model, fid = robot.model, robot.frame_id()
    rng = np.random.default_rng(len(name))
    targets = pinocchio_poses(model, fid, random_q(model, 25, rng))
    seeds = 64
    rows = np.repeat(targets, seeds, axis=0)
    res = solve(
        robot, rows, random_q(model, len(rows), rng), position_only=position_only,
        max_iter=40, groups=np.repeat(np.arange(len(targets)), seeds),
    )
    assert res.backend == ("compiled" if HAS_CC else "numpy")
    solved = res.converged.reshape(len(targets), seeds)
    assert solved.any(axis=1).all()
    first = np.arange(len(targets)) * seeds + solved.argmax(axis=1)
    q = res.q[first]
    pos, ang = pinocchio_errors(model, fid, q, targets)
    assert np.all(pos <= 1e-6)
    np.testing.assert_allclose(res.position_error[first], pos, rtol=0, atol=1e-12)
    if not position_only:
        assert np.all(ang <= 1e-6)
    np.testing.assert_allclose(res.orientation_error[first], ang, rtol=0, atol=1e-7)
    assert np.all((q >= robot.lower) & (q <= robot.upper))


def test_the_mobile_manipulator_converges_with_continuous_and_planar_joints(mobile):
    model, fid = mobile.model, mobile.frame_id()
    rng = np.random.default_rng(4)
    targets = np.repeat(pinocchio_poses(model, fid, random_q(model, 15, rng)), 8, axis=0)
    groups = np.repeat(np.arange(15), 8)
    for backend in BACKENDS:
        q0 = random_q(model, len(targets), rng)
        res = solve(mobile, targets, q0, backend=backend, max_iter=100, groups=groups)
        assert res.backend == backend
        assert res.converged.reshape(15, 8).any(axis=1).all()
        pos, ang = pinocchio_errors(model, fid, res.q[res.converged], targets[res.converged])
        assert np.all(pos <= 1e-6) and np.all(ang <= 1e-6)
        for i in (2, 4):  # (cos θ, sin θ) pairs stay unit
            np.testing.assert_allclose(np.hypot(res.q[:, i], res.q[:, i + 1]), 1.0, atol=1e-12)


# ---------------------------------------------------------------------- joint limits
@pytest.mark.parametrize("backend", BACKENDS)
def test_every_returned_q_is_inside_the_limits(robots, backend):
    robot = robots["erd:panda"]
    model, fid = robot.model, robot.frame_id()
    rng = np.random.default_rng(9)
    center = 0.5 * (robot.lower + robot.upper)
    lower = center - 0.3 * (robot.upper - robot.lower)  # narrower than the model's
    upper = center + 0.3 * (robot.upper - robot.lower)
    upper[0] = np.inf  # infinite limits are allowed
    targets = pinocchio_poses(model, fid, random_q(model, 60, rng))
    q0 = random_q(model, 60, rng) + rng.normal(scale=3.0, size=(60, model.nq))  # many outside
    res = solve(robot, targets, q0, lower=lower, upper=upper, backend=backend, max_iter=60)
    assert np.all(res.q >= lower) and np.all(res.q <= upper)
    assert res.converged.any() and not res.converged.all()
    pos, ang = pinocchio_errors(model, fid, res.q, targets)
    np.testing.assert_allclose(res.position_error, pos, rtol=0, atol=1e-12)
    np.testing.assert_allclose(res.orientation_error, ang, rtol=0, atol=1e-7)
    assert np.all(pos[res.converged] <= 1e-6) and np.all(ang[res.converged] <= 1e-6)


@pytest.mark.parametrize("backend", BACKENDS)
def test_a_target_behind_a_limit_is_reached_at_the_limit(robots, backend):
    """A joint pinned at its limit by the clamping loop; the others still solve the pose."""
    robot = robots["erd:panda"]
    model, fid = robot.model, robot.frame_id()
    q_target = 0.5 * (robot.lower + robot.upper)
    q_target[3] = robot.upper[3]  # elbow exactly at its upper limit
    targets = pinocchio_poses(model, fid, q_target[None])
    q0 = q_target.copy()
    q0[[0, 1, 2, 4]] += 0.2
    res = solve(robot, targets, q0[None], backend=backend)
    assert res.converged[0]
    assert res.q[0, 3] <= robot.upper[3]


# ---------------------------------------------------------------------- unreachable
@pytest.mark.parametrize("backend", BACKENDS)
def test_unreachable_targets_report_not_converged_with_finite_errors(robots, backend):
    robot = robots["puma560"]
    model, fid = robot.model, robot.frame_id()
    rng = np.random.default_rng(2)
    targets = pinocchio_poses(model, fid, random_q(model, 8, rng))
    targets[:, :3, 3] *= 20.0  # 10 m and more away
    res = solve(robot, targets, random_q(model, 8, rng), backend=backend, max_iter=300)
    assert not res.converged.any()
    assert set(res.status) <= {K.MAX_ITER, K.STALLED}
    assert np.isfinite(res.position_error).all() and np.isfinite(res.orientation_error).all()
    assert np.all(res.position_error > 1.0) and np.isfinite(res.q).all()
    assert np.all(res.iterations > 0) and np.all(res.iterations <= 300)


# ---------------------------------------------------------------------- same algorithm
def agreement(robot, n, seed, **kw):
    """Compiled and numpy against the reference: the same accept/reject decisions (iterations
    and status) for ≥ 90 % of the rows, and where those agree and the row converged, q to 1e-9.
    (Rows that end unconverged near a limit or a singularity amplify rounding differences by
    1/λ², so their final q may differ by more; their decisions still agree.)"""
    model, fid = robot.model, robot.frame_id()
    rng = np.random.default_rng(seed)
    targets = pinocchio_poses(model, fid, random_q(model, n, rng))
    q0 = random_q(model, n, rng)
    ref = reference_dls(model, fid, targets, q0, robot.lower, robot.upper, **kw)
    for backend in BACKENDS:
        res = solve(robot, targets, q0, backend=backend, **kw)
        same = (res.iterations == ref[3]) & (res.status == ref[4])
        assert same.mean() >= 0.9, (backend, same.mean())
        conv = same & (ref[4] == K.CONVERGED)
        assert conv.sum() >= 3
        np.testing.assert_allclose(res.q[conv], ref[0][conv], rtol=0, atol=1e-9)
        np.testing.assert_allclose(res.position_error[conv], ref[1][conv], rtol=0, atol=1e-9)
        np.testing.assert_allclose(res.orientation_error[conv], ref[2][conv], rtol=0, atol=1e-7)
    return ref


@pytest.mark.parametrize("name", ["puma560", "erd:panda"])
def test_backends_follow_the_reference_algorithm(robots, name):
    ref = agreement(robots[name], 30, 5, max_iter=25)
    assert (ref[4] == K.CONVERGED).any() and (ref[4] != K.CONVERGED).any()


def test_backends_follow_the_reference_with_weights_and_tolerances(robots):
    agreement(
        robots["erd:ur5"], 25, 6, max_iter=30, weights=[1, 1, 1, 0.3, 0.3, 0.3],
        tol_position=1e-8, tol_orientation=1e-5, lambda0=0.1, lambda_scale=3.0,
    )


def test_backends_follow_the_reference_in_position_only_mode(robots):
    ref = agreement(robots["planar2r"], 30, 7, position_only=True, max_iter=30)
    assert (ref[4] == K.CONVERGED).mean() > 0.5


def test_backends_follow_the_reference_on_the_mobile_manipulator(mobile):
    agreement(mobile, 25, 8, max_iter=30)


# ---------------------------------------------------------------------- groups, sizes
@pytest.mark.parametrize("backend", BACKENDS)
def test_groups_stop_at_the_first_success(robots, backend):
    robot = robots["erd:ur5"]
    model, fid = robot.model, robot.frame_id()
    rng = np.random.default_rng(11)
    targets = np.repeat(pinocchio_poses(model, fid, random_q(model, 6, rng)), 10, axis=0)
    q0 = random_q(model, 60, rng)
    groups = np.repeat(np.arange(6) * 1000, 10)  # sparse labels are fine
    groups[-10:] = -1  # no group: every row solved
    res = solve(robot, targets, q0, groups=groups, max_iter=40, backend=backend)
    free = solve(robot, targets, q0, max_iter=40, backend=backend)
    for g in range(6):
        rows = slice(10 * g, 10 * g + 10)
        conv, status = res.converged[rows], res.status[rows]
        assert conv.any()
        if g == 5:
            assert not (status == K.GROUP_SOLVED).any()
            continue
        first = np.flatnonzero(conv)[0]
        # A converged row followed the same path as without groups.
        np.testing.assert_array_equal(res.q[rows][conv], free.q[rows][conv])
        if backend == "compiled":  # rows run in order: the later ones are not started
            np.testing.assert_array_equal(res.q[rows][: first + 1], free.q[rows][: first + 1])
            assert np.all(status[first + 1 :] == K.GROUP_SOLVED)
            assert np.all(res.iterations[rows][first + 1 :] == 0)
            assert np.isnan(res.position_error[rows][first + 1 :]).all()
            assert not (status[:first] == K.GROUP_SOLVED).any()
        else:  # rows run together: the others stop when the first converges
            stopped = status == K.GROUP_SOLVED
            assert np.all(res.iterations[rows][stopped] == res.iterations[rows][first])
            assert np.isfinite(res.position_error[rows]).all()
    assert set(np.flatnonzero(res.status == K.GROUP_SOLVED)) <= set(
        np.flatnonzero(~res.converged)
    )


@pytest.mark.parametrize("backend", BACKENDS)
def test_zero_and_one_row(robots, backend):
    robot = robots["puma560"]
    model, fid = robot.model, robot.frame_id()
    res = solve(robot, np.zeros((0, 4, 4)), np.zeros((0, 6)), backend=backend)
    assert res.q.shape == (0, 6) and res.converged.shape == res.iterations.shape == (0,)
    assert res.status.dtype == np.int8 and res.iterations.dtype == np.int64
    rng = np.random.default_rng(1)
    q_target = random_q(model, 1, rng)
    target = pinocchio_poses(model, fid, q_target)
    res = solve(robot, target, q_target + 0.05, backend=backend)
    assert res.q.shape == (1, 6) and res.converged[0] and res.backend == backend
    res = solve(robot, target, q_target, backend=backend, max_iter=0)
    assert res.converged[0] and res.iterations[0] == 0
    res = solve(robot, target, q_target + 0.3, backend=backend, max_iter=0)
    assert res.status[0] == K.MAX_ITER and res.iterations[0] == 0
    np.testing.assert_array_equal(res.q, np.clip(q_target + 0.3, robot.lower, robot.upper))


def test_inputs_are_not_modified_and_layouts_are_accepted(robots):
    robot = robots["erd:ur5"]
    model, fid = robot.model, robot.frame_id()
    rng = np.random.default_rng(3)
    targets = np.asfortranarray(pinocchio_poses(model, fid, random_q(model, 5, rng)))
    q0 = np.asfortranarray(random_q(model, 5, rng))
    t_copy, q_copy = targets.copy(), q0.copy()
    a = solve(robot, targets, q0)
    b = solve(robot, targets.tolist(), q0.tolist())
    np.testing.assert_array_equal(targets, t_copy)
    np.testing.assert_array_equal(q0, q_copy)
    np.testing.assert_array_equal(a.q, b.q)


# ---------------------------------------------------------------------- log3
def test_log3_is_exact_near_zero_and_pi():
    rng = np.random.default_rng(0)
    axes = rng.normal(size=(40, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = np.concatenate([
        [0.0, 1e-12, 1e-9, 1e-6], rng.uniform(0, np.pi, 26),
        [np.pi - 1e-3, np.pi - 1e-6, np.pi - 1e-9, np.pi - 1e-12, np.pi] * 2,
    ])
    R = np.array([pin.exp3(a * t) for a, t in zip(axes, angles)])
    w, theta = K.log3_batch(R)
    np.testing.assert_allclose(theta, angles, rtol=1e-12, atol=1e-15)
    for Ri, wi, t in zip(R, w, theta):
        np.testing.assert_allclose(pin.exp3(wi), Ri, atol=1e-14)
        if t < np.pi - 1e-6:  # away from π the vector is unique
            np.testing.assert_allclose(wi, pin.log3(Ri), atol=1e-13)
    # Half turns about the coordinate axes (antisymmetric part exactly zero).
    for k in range(3):
        R = -np.eye(3)
        R[k, k] = 1.0
        w, theta = K.log3_batch(R[None])
        assert theta[0] == pytest.approx(np.pi)
        np.testing.assert_allclose(np.abs(w[0]), np.pi * np.eye(3)[k], atol=1e-15)


@needs_cc
def test_compiled_log3_and_pose_entry_points_match(robots):
    robot = robots["erd:panda"]
    library = solver_for(robot.model, robot.frame_id(), robot.cache).compiled()
    rng = np.random.default_rng(1)
    axes = rng.normal(size=(50, 3))
    angles = np.concatenate([rng.uniform(0, np.pi, 40), np.pi - np.logspace(-14, -1, 10)])
    R = np.array([pin.exp3(a / np.linalg.norm(a) * t) for a, t in zip(axes, angles)])
    w, theta = np.empty((50, 3)), np.empty(50)
    library.log3(R.ctypes.data, w.ctypes.data, theta.ctypes.data, 50)
    w_ref, theta_ref = K.log3_batch(R)
    np.testing.assert_allclose(theta, theta_ref, rtol=0, atol=1e-14)
    np.testing.assert_allclose(w, w_ref, rtol=0, atol=1e-14)


# ---------------------------------------------------------------------- fallbacks
def test_no_compiler_auto_uses_numpy_and_compiled_raises(robots, monkeypatch):
    robot = robots["puma560"]
    model, fid = robot.model, robot.frame_id()
    rng = np.random.default_rng(4)
    targets = pinocchio_poses(model, fid, random_q(model, 10, rng))
    q0 = random_q(model, 10, rng)
    monkeypatch.setattr(toolchain, "find_compiler", lambda: None)
    cache = KernelCache()
    kw = dict(cache=cache, lower=robot.lower, upper=robot.upper)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = K.dls_batch(model, fid, targets, q0, **kw)
    assert res.backend == "numpy" and res.converged.any()
    with pytest.raises(CompilerNotFound, match="no C compiler"):
        K.dls_batch(model, fid, targets, q0, backend="compiled", **kw)
    assert not K.compiled_available(model, fid, cache=cache)


def test_cc_naming_a_missing_program_falls_back(robots, monkeypatch):
    robot = robots["planar3r"]
    monkeypatch.setenv("CC", "/nonexistent/bin/cc")
    cache = KernelCache()
    rng = np.random.default_rng(5)
    model, fid = robot.model, robot.frame_id()
    targets = pinocchio_poses(model, fid, random_q(model, 3, rng))
    q0 = random_q(model, 3, rng)
    res = K.dls_batch(
        model, fid, targets, q0, cache=cache, lower=robot.lower, upper=robot.upper
    )
    assert res.backend == "numpy"
    with pytest.raises(CompilerNotFound, match="nonexistent"):
        K.dls_batch(model, fid, np.eye(4)[None], np.zeros((1, 3)), cache=cache,
                    lower=robot.lower, upper=robot.upper, backend="compiled")


@needs_cc
def test_a_library_failing_verification_is_never_used(robots, monkeypatch, fresh_cache):
    robot = robots["planar3r"]
    model, fid = robot.model, robot.frame_id()
    checked = []

    def wrong(library, model, frame_id, plan):
        checked.append(library)
        return "disagrees (simulated)"

    monkeypatch.setattr(build, "verify_library", wrong)
    cache = KernelCache()
    rng = np.random.default_rng(6)
    targets = pinocchio_poses(model, fid, random_q(model, 4, rng))
    q0 = random_q(model, 4, rng)
    kw = dict(cache=cache, lower=robot.lower, upper=robot.upper)
    with pytest.raises(CompilationFailed, match="simulated"):
        K.dls_batch(model, fid, targets, q0, backend="compiled", **kw)
    assert len(checked) == len(build.C_FLAGS)  # every flag set was tried
    assert K.dls_batch(model, fid, targets, q0, **kw).backend == "numpy"
    with pytest.raises(CompilationFailed, match="simulated"):  # remembered, also for a new cache
        K.dls_batch(model, fid, targets, q0, backend="compiled", **{**kw, "cache": KernelCache()})
    assert len(checked) == len(build.C_FLAGS)  # and not built again
    assert not list((fresh_cache / "ik_kernel").glob("*.so"))


@needs_cc
def test_the_real_verification_passes_and_catches_a_wrong_kernel(robots, monkeypatch):
    robot = robots["erd:ur5"]
    model, fid = robot.model, robot.frame_id()
    solver = solver_for(model, fid, robot.cache)
    library = solver.compiled()
    assert build.verify_library(library, model, fid, solver.plan) == ""

    class Wrong:  # right pose, Jacobian and log3; one configuration entry off by 1e-6
        fkj, log3 = library.fkj, library.log3

        def dls(self, Tt, Q, P, group, solved, stats, n, position_only):
            code = library.dls(Tt, Q, P, group, solved, stats, n, position_only)
            pointer = ctypes.cast(Q, ctypes.POINTER(ctypes.c_double))
            np.ctypeslib.as_array(pointer, shape=(n, model.nq))[0, 0] += 1e-6
            return code

    assert "disagrees" in build.verify_library(Wrong(), model, fid, solver.plan)


def test_a_frame_behind_an_unsupported_joint_is_refused_clearly():
    model = pin.Model()
    ball = model.addJoint(0, pin.JointModelSpherical(), pin.SE3.Identity(), "ball")
    model.addFrame(pin.Frame("tool", ball, pin.SE3(np.eye(3), np.ones(3)), pin.FrameType.OP_FRAME))
    fid = model.getFrameId("tool")
    q0 = np.array([[0.0, 0.0, 0.0, 1.0]])
    kw = dict(cache=KernelCache(), lower=-np.ones(4), upper=np.ones(4))
    with pytest.raises(InvalidInput, match="Spherical"):
        K.dls_batch(model, fid, np.eye(4)[None], q0, **kw)
    with pytest.raises(InvalidInput, match="Spherical"):
        K.dls_batch(model, fid, np.eye(4)[None], q0, backend="numpy", **kw)
    if HAS_CC:
        with pytest.raises(CompilationFailed, match="Spherical"):
            K.dls_batch(model, fid, np.eye(4)[None], q0, backend="compiled", **kw)


# ---------------------------------------------------------------------- bad inputs
@pytest.mark.parametrize("backend", BACKENDS)
def test_bad_rows_are_named(robots, backend):
    robot = robots["puma560"]
    model, fid = robot.model, robot.frame_id()
    rng = np.random.default_rng(7)
    targets = pinocchio_poses(model, fid, random_q(model, 4, rng))
    q0 = random_q(model, 4, rng)

    def fails(t, q, match):
        with pytest.raises(InvalidInput, match=match):
            solve(robot, t, q, backend=backend)

    bad = targets.copy()
    bad[2, 0, 3] = np.nan
    fails(bad, q0, r"targets\[2\] is not finite")
    bad = targets.copy()
    bad[1, :3, :3] *= 1.01
    fails(bad, q0, r"targets\[1\] is not a rigid transform")
    bad = targets.copy()
    bad[3, :3, 0] *= -1.0  # a reflection
    fails(bad, q0, r"targets\[3\] is not a rigid transform")
    bad = targets.copy()
    bad[0, 3, 3] = 2.0
    fails(bad, q0, r"targets\[0\] is not a rigid transform")
    badq = q0.copy()
    badq[3, 1] = np.inf
    fails(targets, badq, r"q0\[3\] is not finite")


def test_bad_arguments_raise_invalid_input(robots, mobile):
    robot = robots["puma560"]
    model, fid = robot.model, robot.frame_id()
    targets, q0 = np.repeat(np.eye(4)[None], 3, axis=0), np.zeros((3, 6))
    cases = [
        (dict(targets=np.zeros((3, 3, 4))), r"targets must have shape \(N, 4, 4\)"),
        (dict(targets=np.eye(4)), r"targets must have shape"),
        (dict(q0=np.zeros((2, 6))), r"q0 must have shape \(3, 6\)"),
        (dict(q0=np.zeros((3, 7))), r"q0 must have shape \(3, 6\)"),
        (dict(q0="abc"), "q0 must be an array of numbers"),
        (dict(lower=np.zeros(5)), r"lower must have shape \(6,\)"),
        (dict(lower=robot.upper, upper=robot.lower), "lower <= upper"),
        (dict(upper=np.full(6, np.nan)), "lower <= upper"),
        (dict(weights=np.ones(3)), r"weights must have shape \(6,\)"),
        (dict(weights=[1, 1, 1, 0, 1, 1]), "weights must be finite and > 0"),
        (dict(max_iter=-1), "max_iter must be >= 0"),
        (dict(max_iter=2.5), "max_iter must be an integer"),
        (dict(tol_position=-1e-6), "tol_position must be finite"),
        (dict(tol_orientation=np.nan), "tol_orientation must be finite"),
        (dict(lambda0=0.0), "lambda0 must be finite and > 0"),
        (dict(lambda_scale=1.0), "lambda_scale must be finite and > 1"),
        (dict(groups=np.zeros(2, dtype=int)), "groups must be 3 integers"),
        (dict(groups=np.zeros(3)), "groups must be 3 integers"),
        (dict(backend="gpu"), "auto, compiled, numpy"),
        (dict(frame_id=10_000), "out of range"),
    ]
    for change, match in cases:
        kw = dict(targets=targets, q0=q0, lower=robot.lower, upper=robot.upper, frame_id=fid)
        kw.update(change)
        with pytest.raises(InvalidInput, match=match):
            K.dls_batch(model, cache=robot.cache, **kw)
    # A (cos θ, sin θ) pair of zeros cannot be normalised.
    q0 = random_q(mobile.model, 2, np.random.default_rng(0))
    q0[1, 4:6] = 0.0
    for backend in BACKENDS:
        with pytest.raises(InvalidInput, match=r"q0\[1\] has a \(cos θ, sin θ\) pair"):
            solve(mobile, np.repeat(np.eye(4)[None], 2, axis=0), q0, backend=backend)


def test_point_statements_emit_the_pose_and_jacobian_of_a_trace(robots):
    robot = robots["planar2r"]
    trace = trace_frame(robot.model, robot.frame_id(), jacobian=True)
    lines = c_point_statements(trace, "q", ("T", "J"), indent="  ")
    assert sum(line.startswith("  T[") for line in lines) == 16
    assert sum(line.startswith("  J[") for line in lines) == 6 * robot.nv
    assert any("q[0]" in line for line in lines) and any("sin(" in line for line in lines)
    with pytest.raises(ValueError, match="writes 2 arrays"):
        c_point_statements(trace, "q", ("T",))


# ---------------------------------------------------------------------- resource limits
@pytest.mark.parametrize("backend", BACKENDS)
def test_batches_over_the_limits_are_refused_before_iterating(robots, backend):
    from manip.errors import ResourceLimitExceeded
    from manip.safety import resource_limits

    robot = robots["puma560"]
    model, fid = robot.model, robot.frame_id()
    rng = np.random.default_rng(3)
    q = random_q(model, 2, rng)
    targets = pinocchio_poses(model, fid, q)
    with pytest.raises(ResourceLimitExceeded, match="IK iterations \\(a batch IK of 2 rows"):
        solve(robot, targets, q, max_iter=10**9, backend=backend)
    with resource_limits(memory="256"):
        with pytest.raises(ResourceLimitExceeded, match="a batch IK of 2 rows would need"):
            solve(robot, targets, q, backend=backend)
    assert solve(robot, targets, q, backend=backend).converged.all()
    assert K.row_bytes(6, True) < K.row_bytes(6, False)
    with pytest.raises(InvalidInput, match="targets must be an array of numbers"):
        solve(robot, targets + 1j, q, backend=backend)
    with pytest.raises(InvalidInput, match="unknown batch IK backend"):
        solve(robot, targets, q, backend=["auto"])
