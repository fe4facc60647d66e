"""Forward kinematics API: single poses, frame poses, D-H frames, batch FK, and input checks."""

from __future__ import annotations

import numpy as np
import pytest

import manip
from manip.errors import FrameNotFound, InvalidInput, JointLimitError, JointLimitWarning
from manip.kinematics import dh_frame_poses, fk, fk_batch, frame_poses, link_poses

RNG = np.random.default_rng(11)


def test_fk_defaults_to_the_tool_frame(puma):
    q = RNG.uniform(puma.lower, puma.upper)
    np.testing.assert_allclose(fk(puma, q), fk(puma, q, "tool"))
    np.testing.assert_allclose(fk(puma, q), puma.dh.fk(q), atol=1e-12)


def test_fk_returns_a_copy(puma):
    T = fk(puma, np.zeros(6))
    T[0, 0] = 99.0
    assert fk(puma, np.zeros(6))[0, 0] != 99.0


def test_frame_poses_and_link_poses(puma):
    q = RNG.uniform(puma.lower, puma.upper)
    links = link_poses(puma, q)
    assert list(links)[0] == "base_link" and list(links)[-1] == "tool" and "link4" in links
    np.testing.assert_allclose(links["tool"], fk(puma, q))
    some = frame_poses(puma, q, ["link3", "dh_frame2"])
    assert list(some) == ["link3", "dh_frame2"]
    np.testing.assert_allclose(some["dh_frame2"], puma.dh.frames(q)[2], atol=1e-12)


def test_dh_frame_poses_equal_the_reference_product():
    for name in ("puma560", "ur5", "stanford"):
        robot = manip.load(name)
        q = RNG.uniform(robot.lower, robot.upper)
        for ours, ref in zip(dh_frame_poses(robot, q), robot.dh.frames(q)):
            np.testing.assert_allclose(ours, ref, atol=1e-12)


def test_dh_frame_poses_need_a_table():
    robot = manip.load("erd:ur5")
    with pytest.raises(InvalidInput, match="not built from a D-H table"):
        dh_frame_poses(robot, np.zeros(6))


def test_fk_input_errors(puma):
    with pytest.raises(InvalidInput, match="needs 6 joint values"):
        fk(puma, [0, 0, 0])
    with pytest.raises(InvalidInput, match="finite"):
        fk(puma, [0, 0, 0, np.inf, 0, 0])
    with pytest.raises(FrameNotFound, match="unknown frame 'tol'; did you mean tool"):
        fk(puma, np.zeros(6), "tol")


def test_fk_outside_limits_warns_or_raises(puma):
    q = np.array([3.0, 0, 0, 0, 0, 0])  # θ1 limit ±160°
    with pytest.warns(JointLimitWarning):
        T = fk(puma, q)
    np.testing.assert_allclose(T, puma.dh.fk(q), atol=1e-12)
    with pytest.raises(JointLimitError):
        fk(puma, q, limits="raise")


def test_fk_batch_matches_single_fk(puma):
    Q = RNG.uniform(puma.lower, puma.upper, size=(500, 6))
    batch = fk_batch(puma, Q)
    assert batch.shape == (500, 4, 4)
    for i in range(0, 500, 50):
        np.testing.assert_allclose(batch[i], puma.dh.fk(Q[i]), atol=1e-12)
    np.testing.assert_allclose(fk_batch(puma, Q[0]), batch[:1], atol=1e-15)
    mid = fk_batch(puma, Q[:10], "link3")
    np.testing.assert_allclose(mid[3], fk(puma, Q[3], "link3"), atol=1e-12)


def test_fk_batch_input_errors(puma):
    with pytest.raises(InvalidInput, match=r"shape \(N, 6\)"):
        fk_batch(puma, np.zeros((4, 5)))
    with pytest.raises(InvalidInput, match="finite"):
        fk_batch(puma, np.full((2, 6), np.nan))
    with pytest.raises(FrameNotFound):
        fk_batch(puma, np.zeros((2, 6)), "nope")
