"""manip.model: the joint table and the configuration space, against Pinocchio's own Lie groups."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import manip
from manip.errors import InvalidInput
from manip.model.configuration_space import ConfigurationSpace
from manip.model.joints import joint_kind


def _mobile_model() -> pin.Model:
    """A planar base, a limited revolute, a continuous joint, a prismatic and a free-floating
    payload: every family that changes nq/nv."""
    model = pin.Model()
    base = model.addJoint(0, pin.JointModelPlanar(), pin.SE3.Identity(), "base")
    j1 = model.addJoint(base, pin.JointModelRZ(), pin.SE3.Identity(), "j1")
    j2 = model.addJoint(j1, pin.JointModelRUBY(), pin.SE3.Random(), "j2")
    j3 = model.addJoint(
        j2, pin.JointModelPrismaticUnaligned(np.array([0.6, 0.0, 0.8])), pin.SE3.Random(), "j3"
    )
    model.addJoint(j3, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "free")
    lower = np.array(model.lowerPositionLimit)
    upper = np.array(model.upperPositionLimit)
    lower[4], upper[4] = -2.0, 2.5  # j1
    lower[7], upper[7] = 0.0, 0.3  # j3
    model.lowerPositionLimit, model.upperPositionLimit = lower, upper
    return model


@pytest.mark.parametrize(
    ("joint", "family", "nq", "nv", "axis"),
    [
        (pin.JointModelRX(), "revolute", 1, 1, (1, 0, 0)),
        (pin.JointModelRevoluteUnaligned(np.array([0, 0.6, 0.8])), "revolute", 1, 1, (0, 0.6, 0.8)),
        (pin.JointModelRUBZ(), "continuous", 2, 1, (0, 0, 1)),
        (pin.JointModelPY(), "prismatic", 1, 1, (0, 1, 0)),
        (
            pin.JointModelPrismaticUnaligned(np.array([0.6, 0, 0.8])),
            "prismatic",
            1,
            1,
            (0.6, 0, 0.8),
        ),
        (pin.JointModelPlanar(), "planar", 4, 3, None),
        (pin.JointModelFreeFlyer(), "free_flyer", 7, 6, None),
        (pin.JointModelSpherical(), "spherical", 4, 3, None),
        (pin.JointModelTranslation(), "translation", 3, 3, None),
    ],
)
def test_joint_table(joint, family, nq, nv, axis):
    kind = joint_kind(pin.JointModel(joint))
    assert (kind.family, kind.nq, kind.nv) == (family, nq, nv)
    assert (kind.nq, kind.nv) == (joint.nq, joint.nv)  # the table agrees with Pinocchio
    if axis is None:
        assert kind.axis is None
    else:
        np.testing.assert_allclose(kind.axis, axis, atol=1e-15)
    assert len(kind.angular) == nv


def test_unsupported_joint_is_named():
    with pytest.raises(InvalidInput, match="SphericalZYX.*is not supported"):
        joint_kind(pin.JointModel(pin.JointModelSphericalZYX()))


def test_values_and_q_round_trip_and_place_the_joints():
    model = _mobile_model()
    space = ConfigurationSpace(model)
    assert space.families == ["planar", "revolute", "continuous", "prismatic", "free_flyer"]
    rng = np.random.default_rng(1)
    V = rng.uniform(-1, 1, (50, space.nv))
    Q = space.to_q(V)
    np.testing.assert_allclose(space.to_values(Q), V, atol=1e-12)
    np.testing.assert_allclose(space.to_q(V[0]), Q[0])
    data = model.createData()
    for v, q in zip(V[:5], Q[:5]):
        pin.forwardKinematics(model, data, q)
        base = data.oMi[1]  # the planar base at (x, y) turned by θ about z
        np.testing.assert_allclose(base.translation, [v[0], v[1], 0.0], atol=1e-14)
        np.testing.assert_allclose(base.rotation, pin.utils.rotate("z", v[2]), atol=1e-14)
        assert space.to_values(q)[3] == pytest.approx(v[3])  # the revolute value, unchanged
        free = data.liMi[5]  # the free flyer relative to its parent: position + rotation vector
        np.testing.assert_allclose(free.translation, v[6:9], atol=1e-14)
        np.testing.assert_allclose(free.rotation, pin.exp3(v[9:12]), atol=1e-14)


def test_sample_respects_bounds_and_is_seeded():
    space = ConfigurationSpace(_mobile_model(), translation_range=3.0)
    Q = space.sample(np.random.default_rng(0), 20_000)
    assert Q.shape == (20_000, space.nq)
    np.testing.assert_array_equal(Q, space.sample(np.random.default_rng(0), 20_000))
    assert np.all((Q[:, 4] >= -2.0) & (Q[:, 4] <= 2.5))
    assert np.all((Q[:, 7] >= 0.0) & (Q[:, 7] <= 0.3))
    assert np.all(np.abs(Q[:, :2]) <= 3.0) and Q[:, 0].max() > 2.9
    np.testing.assert_allclose(np.hypot(Q[:, 2], Q[:, 3]), 1.0)  # the base heading's (cos, sin)
    np.testing.assert_allclose(np.linalg.norm(Q[:, -4:], axis=1), 1.0)  # unit quaternions
    # Uniform on SO(3) = uniform on S³ (up to sign): a component's density is
    # (2/π)·sqrt(1 − w²), so E|w| = 4/(3π); the standard error over 20 000 draws is ≈ 0.0017.
    assert abs(np.abs(Q[:, -1]).mean() - 4 / (3 * np.pi)) < 0.006
    with pytest.raises(InvalidInput):
        space.sample(np.random.default_rng(0), -1)


def test_lie_operations_are_pinocchios():
    model = _mobile_model()
    space = ConfigurationSpace(model)
    q0, q1 = space.sample(np.random.default_rng(2), 2)
    d = space.difference(q0, q1)
    np.testing.assert_allclose(d, pin.difference(model, q0, q1))
    np.testing.assert_allclose(space.integrate(q0, d), q1, atol=1e-12)
    assert space.distance(q0, q1) == pytest.approx(np.linalg.norm(d))
    mid = space.interpolate(q0, q1, 0.5)
    assert space.distance(q0, mid) == pytest.approx(0.5 * space.distance(q0, q1), rel=1e-9)
    with pytest.raises(InvalidInput, match="expected 15 coordinates"):
        space.difference(q0[:3], q1)
    with pytest.raises(InvalidInput, match="complex"):
        space.integrate(q0, d + 1j)


def test_wrap_shifts_by_whole_turns():
    model = pin.Model()
    model.addJoint(0, pin.JointModelRZ(), pin.SE3.Identity(), "a")
    model.lowerPositionLimit = np.array([-np.pi / 2])
    model.upperPositionLimit = np.array([3 * np.pi / 2])
    space = ConfigurationSpace(model)
    q = np.array([[-3.0], [2 * np.pi + 0.1], [np.pi - 0.1]])
    wrapped = space.wrap(q)
    np.testing.assert_allclose(wrapped[:, 0], [2 * np.pi - 3.0, 0.1, np.pi - 0.1])
    np.testing.assert_allclose(space.wrap(np.array([4 * np.pi]), toward="zero"), [0.0], atol=1e-12)
    assert space.contains(wrapped[0]) and not space.contains(np.array([-3.0]))


@pytest.mark.parametrize("name", ["puma560", "panda", "stanford", "scara"])
@pytest.mark.parametrize("toward", ["middle", "zero"])
@pytest.mark.parametrize("outside", ["keep", "nearest"])
def test_wrap_takes_the_turn_nearest_the_target_inside_the_limits(name, toward, outside):
    """Against brute force over ±20 turns: inside turns nearest the target, else the rule."""
    robot = manip.load(name)
    space = robot.space
    rng = np.random.default_rng(7)
    Q = rng.uniform(-20.0, 20.0, (400, robot.nq))
    W = space.wrap(Q, toward=toward, outside=outside)
    turns = 2 * np.pi * np.arange(-20, 21)
    for q, w in zip(Q, W):
        for s in space.slots:
            i = s.idx_q
            if s.kind.family != "revolute":
                assert w[i] == q[i]
                continue
            lo, hi = space.lower[i], space.upper[i]
            target = 0.5 * (lo + hi) if toward == "middle" else 0.0
            cands = q[i] + turns
            inside = cands[(cands >= lo - 1e-9) & (cands <= hi + 1e-9)]
            if inside.size:
                want = inside[np.argmin(np.abs(inside - target))]
            elif outside == "keep":
                want = q[i]
            else:
                want = cands[np.argmin(np.abs(cands - target))]
            assert w[i] == pytest.approx(want, abs=1e-12)
    with pytest.raises(InvalidInput, match="outside"):
        space.wrap(Q[0], outside="clip")


def test_within_limits_is_contains_per_row(puma):
    space = puma.space
    rng = np.random.default_rng(3)
    Q = rng.uniform(space.lower - 0.3, space.upper + 0.3, (200, puma.nq))
    assert space.within_limits(Q).tolist() == [space.contains(q) for q in Q]
    with pytest.raises(InvalidInput, match=r"shape \(N, 6\)"):
        space.within_limits(Q[0])
