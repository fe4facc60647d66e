"""Cartesian paths (manip.trajectory.paths, .curves, .orientation): SO(3) helpers against
Pinocchio, line / arc / via-pose geometry, x' and x'' against finite differences, continuity at
the breakpoints, distances, and the argument checks."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from manip.errors import InvalidInput
from manip.spatial import rpy_to_matrix, transform
from manip.trajectory.orientation import exp3_batch, rotation_angles
from manip.trajectory.paths import ArcPath, LinePath, ViaPosePath


def P(x: float, y: float, z: float = 0.0) -> np.ndarray:
    return transform(np.eye(3), [x, y, z])


def _fd_check(path, h=1e-6):
    s = np.linspace(0, path.length, 41)[1:-1]
    Tp, Tm = path.pose(s + h), path.pose(s - h)
    v, a = path.velocity(s), path.acceleration(s)
    dp = (Tp[:, :3, 3] - Tm[:, :3, 3]) / (2 * h)
    w = np.array([pin.log3(Tp[k, :3, :3] @ Tm[k, :3, :3].T) for k in range(s.size)]) / (2 * h)
    np.testing.assert_allclose(v[:, :3], dp, atol=1e-8)
    np.testing.assert_allclose(v[:, 3:], w, atol=1e-8)
    da = (path.velocity(s + h) - path.velocity(s - h)) / (2 * h)
    np.testing.assert_allclose(a, da, atol=1e-7)
    # continuity of pose and x' at the breakpoints (x'' may jump)
    b = path.breakpoints()[1:-1]
    if b.size:
        np.testing.assert_allclose(
            path.velocity(b, side="left"), path.velocity(b, side="right"), atol=1e-12
        )
        np.testing.assert_allclose(path.pose(b - 1e-13), path.pose(b + 1e-13), atol=1e-11)


# ---------------------------------------------------------------------- geometry
def test_exp3_and_rotation_angles_match_pinocchio():
    rng = np.random.default_rng(1)
    w = rng.normal(size=(50, 3)) * rng.uniform(0, 3, size=(50, 1))
    w[0] = 0.0
    w[1] = [1e-9, 0, 0]
    R = exp3_batch(w)
    for k in range(w.shape[0]):
        np.testing.assert_allclose(R[k], pin.exp3(w[k]), atol=1e-14)
    ang = rotation_angles(np.repeat(np.eye(3)[None], 50, 0), R)
    theta = np.linalg.norm(w, axis=1) % (2 * np.pi)
    np.testing.assert_allclose(ang, np.minimum(theta, 2 * np.pi - theta), atol=1e-12)


def test_line_path_geometry():
    T0 = transform(rpy_to_matrix(0.1, 0.2, 0.3), [0.3, -0.1, 0.2])
    T1 = transform(rpy_to_matrix(-0.4, 0.5, 1.2), [0.1, 0.3, 0.5])
    line = LinePath(T0, T1)
    L = np.linalg.norm(T1[:3, 3] - T0[:3, 3])
    assert line.unit == "m" and line.length == pytest.approx(L, abs=1e-15)
    np.testing.assert_allclose(line.start, T0, atol=1e-15)
    np.testing.assert_allclose(line.goal, T1, atol=1e-14)
    T = line.pose(0.3 * L)
    np.testing.assert_allclose(T[:3, 3], 0.7 * T0[:3, 3] + 0.3 * T1[:3, 3], atol=1e-15)
    # slerp: the same rotation as quaternion slerp at the same progress
    q0 = pin.Quaternion(T0[:3, :3])
    q1 = pin.Quaternion(T1[:3, :3])
    np.testing.assert_allclose(T[:3, :3], q0.slerp(0.3, q1).matrix(), atol=1e-12)
    _fd_check(line)
    # distance: perpendicular offset, and beyond the ends the distance to the end point
    n = np.cross(line.direction, [0, 0, 1.0])
    n /= np.linalg.norm(n)
    assert line.distance(T[:3, 3] + 0.01 * n) == pytest.approx(0.01, abs=1e-15)
    assert line.distance(T1[:3, 3] + 0.02 * line.direction) == pytest.approx(0.02, abs=1e-15)


def test_rotation_in_place_is_parameterised_by_angle():
    T0 = transform(np.eye(3), [0.4, 0, 0.3])
    T1 = transform(rpy_to_matrix(0, 0, 0.8), [0.4, 0, 0.3])
    line = LinePath(T0, T1)
    assert line.unit == "rad" and line.length == pytest.approx(0.8)
    np.testing.assert_allclose(line.velocity(0.2), [0, 0, 0, 0, 0, 1], atol=1e-15)
    _fd_check(line)
    with pytest.raises(InvalidInput, match="same pose"):
        LinePath(T0, T0)


def test_arc_through_three_points():
    T0 = transform(rpy_to_matrix(0.1, 0, 0), [0.5, 0.0, 0.2])
    via = np.array([0.5 + 0.1 * math.cos(1.0), 0.1 * math.sin(1.0), 0.2]) + [-0.1, 0, 0]
    T1 = transform(rpy_to_matrix(0.1, 0.2, 0.5), [0.4, -0.1, 0.2])  # on the circle too
    arc = ArcPath.through(T0, via, T1)
    assert arc.radius == pytest.approx(0.1, abs=1e-14)
    np.testing.assert_allclose(arc.centre, [0.4, 0, 0.2], atol=1e-14)
    assert arc.angle == pytest.approx(1.5 * math.pi, abs=1e-12)  # start, via (1 rad), goal
    assert arc.distance(via) < 1e-15
    np.testing.assert_allclose(arc.goal, T1, atol=1e-12)
    _fd_check(arc)
    # curvature 1/r towards the centre
    p, a = arc.pose(0.05)[:3, 3], arc.acceleration(0.05)[:3]
    np.testing.assert_allclose(a, (arc.centre - p) / 0.1**2, atol=1e-12)
    # distance from a point off the plane and outside the radius
    assert arc.distance([0.4 + 0.13, 0.0, 0.2 + 0.04]) == pytest.approx(0.05, abs=1e-12)
    with pytest.raises(InvalidInput, match="collinear"):
        ArcPath.through(T0, [0.6, 0, 0.2], transform(np.eye(3), [0.7, 0, 0.2]))


@pytest.mark.parametrize("mode", ["hold", "follow"])
def test_arc_orientation_modes(mode):
    T0 = transform(rpy_to_matrix(0.3, 0.1, 0), [0.5, 0.0, 0.2])
    arc = ArcPath(T0, [0.4, 0, 0.0], [0, 0, 1], -math.pi / 2, orientation=mode)
    assert arc.length == pytest.approx(0.1 * math.pi / 2)
    R_end = arc.goal[:3, :3]
    if mode == "hold":
        np.testing.assert_allclose(R_end, T0[:3, :3], atol=1e-15)
    else:
        np.testing.assert_allclose(
            R_end, pin.exp3(np.array([0, 0, -math.pi / 2])) @ T0[:3, :3], atol=1e-14
        )
    np.testing.assert_allclose(arc.goal[:3, 3], [0.4, -0.1, 0.2], atol=1e-15)
    _fd_check(arc)
    with pytest.raises(InvalidInput, match="R_goal"):
        ArcPath(T0, [0.4, 0, 0], [0, 0, 1], 1.0, orientation="slerp")


def test_via_pose_path_blends():
    R = [rpy_to_matrix(0, 0, 0), rpy_to_matrix(0.4, 0, 0), rpy_to_matrix(0.4, 0.3, 0.2)]
    poses = [
        transform(R[0], [0.0, 0.0, 0.0]),
        transform(R[1], [0.2, 0.0, 0.0]),
        transform(R[2], [0.2, 0.3, 0.0]),
        transform(R[0], [0.2, 0.3, 0.2]),
    ]
    path = ViaPosePath(poses, 0.05)
    np.testing.assert_allclose(path.blend_distances, [0.05, 0.05])
    # a 90° corner with tangent distance t: arc of radius t, length t·π/2
    expected = 0.2 + 0.3 + 0.2 - 4 * 0.05 + 2 * 0.05 * math.pi / 2
    assert path.length == pytest.approx(expected, abs=1e-14)
    assert len(path.breakpoints()) == 6
    _fd_check(path)
    np.testing.assert_allclose(path.start, poses[0], atol=1e-15)
    np.testing.assert_allclose(path.goal, poses[-1], atol=1e-13)
    # the corner is cut by t (1 − 1/√2)·√2 = t (√2 − 1)
    assert path.distance([0.2, 0.0, 0.0]) == pytest.approx(0.05 * (math.sqrt(2) - 1), abs=1e-14)
    # long blend radii are clipped to half of each segment
    clipped = ViaPosePath(poses, 1.0)
    np.testing.assert_allclose(clipped.blend_distances, [0.1, 0.1])
    with pytest.raises(InvalidInput, match="same position"):
        ViaPosePath([poses[0], poses[0], poses[1]], 0.05)
    with pytest.raises(InvalidInput, match="positive"):
        ViaPosePath(poses, 0.0)
    with pytest.raises(InvalidInput, match="turns back"):
        ViaPosePath([poses[0], poses[1], transform(np.eye(3), [0.1, 0, 0])], 0.05)


def test_bad_path_arguments_are_invalid_input():
    with pytest.raises(InvalidInput, match="T_start must be real"):
        LinePath(np.eye(4) + 0j, P(0.1, 0.0))
    with pytest.raises(InvalidInput, match="unknown orientation mode"):
        ArcPath(P(1, 0), [0, 0, 0], [0, 0, 1], 1.0, orientation=["hold"])
    with pytest.raises(InvalidInput, match="angle \\[rad\\] must be a number"):
        ArcPath(P(1, 0), [0, 0, 0], [0, 0, 1], "half")
    with pytest.raises(InvalidInput, match="blend_radius must be one value or 1"):
        ViaPosePath([P(0, 0), P(1, 0), P(1, 1)], [0.1, 0.2])
    with pytest.raises(InvalidInput, match="poses must have shape"):
        ViaPosePath(np.zeros((3, 4)), 0.1)
    with pytest.raises(InvalidInput, match="path parameter s must be real"):
        LinePath(P(0, 0), P(1, 0)).pose([0.5 + 1j])
    with pytest.raises(InvalidInput, match="points must have shape"):
        LinePath(P(0, 0), P(1, 0)).distance(np.zeros((2, 2)))
    with pytest.raises(InvalidInput, match="w must have shape"):
        exp3_batch(np.zeros((2, 2)))
