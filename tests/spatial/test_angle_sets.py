"""Tests of manip.spatial.angle_sets: the 24 conventions (2.63–2.76) against the closed forms,
scipy, round trips and the gimbal-lock rules."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from manip import spatial as sp
from manip.errors import InvalidInput

from .helpers import DEG, FAST, angles, assert_angles_close, rotations

# A matrix rebuilt from degenerate angles may differ by up to 2·DEGENERACY_TOL (2e-10); away
# from gimbal lock the rebuild is exact to rounding (asserted at 1e-12 where no lock is possible).
MATRIX_ATOL = 1e-9
FIXED = [c for c in sp.ANGLE_SET_CONVENTIONS if c.endswith("fixed")]
EULER = [c for c in sp.ANGLE_SET_CONVENTIONS if c.endswith("Euler")]
conventions = st.sampled_from(sp.ANGLE_SET_CONVENTIONS)


def middle_range(convention: str) -> tuple[float, float]:
    if sp.parse_angle_set(convention).is_proper_euler:
        return 0.0, np.pi
    return -np.pi / 2, np.pi / 2


def degenerate_middles(convention: str) -> tuple[float, float]:
    return (
        (0.0, np.pi) if sp.parse_angle_set(convention).is_proper_euler else (np.pi / 2, -np.pi / 2)
    )


def scipy_sequence(convention: str) -> str:
    """scipy: lowercase = extrinsic (fixed axes), uppercase = intrinsic (moving axes)."""
    conv = sp.parse_angle_set(convention)
    return conv.axes.lower() if conv.kind == "fixed" else conv.axes.upper()


def craig_alpha_index(convention: str) -> int:
    """Position of the angle Craig zeroes at gimbal lock: first of an Euler set, last of fixed."""
    return 2 if convention.endswith("fixed") else 0


# ---------------------------------------------------------------------------------------------
# Angle sets (2.63–2.76) and the 24 conventions
# ---------------------------------------------------------------------------------------------


def test_angle_set_conventions_list() -> None:
    names = sp.ANGLE_SET_CONVENTIONS
    assert len(names) == len(set(names)) == 24
    assert len(FIXED) == len(EULER) == 12
    for name in ("X-Y-Z fixed", "Z-Y-X Euler", "Z-Y-Z Euler"):
        assert name in names
    for name in names:
        conv = sp.parse_angle_set(name)
        assert conv.name == name
        assert sp.parse_angle_set(conv) is conv
    assert sum(sp.parse_angle_set(n).is_proper_euler for n in names) == 12


@pytest.mark.parametrize(
    ("alias", "canonical"),
    [
        ("xyz-fixed", "X-Y-Z fixed"),
        ("X-Y-Z FIXED", "X-Y-Z fixed"),
        ("  xyz fixed ", "X-Y-Z fixed"),
        ("zyz_euler", "Z-Y-Z Euler"),
        ("ZYZ Euler", "Z-Y-Z Euler"),
        ("Z-Y'-X'' Euler", "Z-Y-X Euler"),
        ("z-x-z-euler", "Z-X-Z Euler"),
    ],
)
def test_parse_angle_set_aliases(alias: str, canonical: str) -> None:
    assert sp.parse_angle_set(alias).name == canonical


@pytest.mark.parametrize("bad", ["X-X-Y fixed", "Z-Y-Y Euler", "xyz", "abc euler", "rpy", 3])
def test_parse_angle_set_rejects(bad) -> None:
    with pytest.raises(InvalidInput, match="valid conventions: X-Y-Z fixed"):
        sp.parse_angle_set(bad)


def craig_2_64(gamma: float, beta: float, alpha: float) -> np.ndarray:
    ca, sa, cb, sb, cg, sg = (f(x) for x in (alpha, beta, gamma) for f in (np.cos, np.sin))
    return np.array(
        [
            [ca * cb, ca * sb * sg - sa * cg, ca * sb * cg + sa * sg],
            [sa * cb, sa * sb * sg + ca * cg, sa * sb * cg - ca * sg],
            [-sb, cb * sg, cb * cg],
        ]
    )


def craig_2_72(alpha: float, beta: float, gamma: float) -> np.ndarray:
    ca, sa, cb, sb, cg, sg = (f(x) for x in (alpha, beta, gamma) for f in (np.cos, np.sin))
    return np.array(
        [
            [ca * cb * cg - sa * sg, -ca * cb * sg - sa * cg, ca * sb],
            [sa * cb * cg + ca * sg, -sa * cb * sg + ca * cg, sa * sb],
            [-sb * cg, sb * sg, cb],
        ]
    )


@FAST
@given(gamma=angles, beta=angles, alpha=angles)
def test_xyz_fixed_matrix_2_64(gamma: float, beta: float, alpha: float) -> None:
    expected = craig_2_64(gamma, beta, alpha)
    np.testing.assert_allclose(
        sp.euler_to_matrix([gamma, beta, alpha], "X-Y-Z fixed"), expected, atol=1e-14
    )
    np.testing.assert_allclose(sp.rpy_to_matrix(gamma, beta, alpha), expected, atol=1e-14)
    # 2.71: Z-Y-X Euler (α, β, γ) is the same matrix as X-Y-Z fixed (γ, β, α)
    np.testing.assert_allclose(
        sp.euler_to_matrix([alpha, beta, gamma], "Z-Y-X Euler"), expected, atol=1e-14
    )


def test_every_fixed_set_is_the_reversed_euler_set() -> None:
    rng = np.random.default_rng(5)
    for fixed in FIXED:
        axes_names = sp.parse_angle_set(fixed).axes
        euler = "-".join(axes_names[::-1]) + " Euler"
        for _ in range(10):
            th = rng.uniform(-np.pi, np.pi, 3)
            np.testing.assert_allclose(
                sp.euler_to_matrix(th, fixed), sp.euler_to_matrix(th[::-1], euler), atol=1e-15
            )


@FAST
@given(gamma=angles, beta=st.floats(-89.9 * DEG, 89.9 * DEG), alpha=angles)
def test_xyz_fixed_inverse_2_66(gamma: float, beta: float, alpha: float) -> None:
    r = craig_2_64(gamma, beta, alpha)
    b = np.arctan2(-r[2, 0], np.sqrt(r[0, 0] ** 2 + r[1, 0] ** 2))
    cb = np.cos(b)
    expected = [np.arctan2(r[2, 1] / cb, r[2, 2] / cb), b, np.arctan2(r[1, 0] / cb, r[0, 0] / cb)]
    got = sp.matrix_to_euler(r, "X-Y-Z fixed")
    assert_angles_close(got, expected, atol=1e-11)
    assert_angles_close(got, [gamma, beta, alpha], atol=1e-11)
    assert_angles_close(sp.matrix_to_rpy(r), got, atol=0.0)


def test_atan2_footnote() -> None:
    assert np.degrees(np.arctan2(-2.0, -2.0)) == pytest.approx(-135.0, abs=1e-12)
    assert np.degrees(np.arctan2(2.0, 2.0)) == pytest.approx(45.0, abs=1e-12)
    # the inverse 2.66 needs the quadrant: yaw −135° is not confused with 45° or 135°
    R = sp.rpy_to_matrix(0.0, 0.0, -135 * DEG)
    assert np.degrees(sp.matrix_to_rpy(R)[2]) == pytest.approx(-135.0, abs=1e-9)


@pytest.mark.parametrize(("gamma", "alpha"), [(0.7, 0.2), (-2.5, 1.9), (3.0, -3.0), (0.0, 0.0)])
def test_xyz_fixed_degenerate_beta_plus_90_2_67(gamma: float, alpha: float) -> None:
    r = sp.rpy_to_matrix(gamma, np.pi / 2, alpha)
    g, b, a = sp.matrix_to_euler(r, "X-Y-Z fixed")
    assert a == 0.0
    assert b == pytest.approx(np.pi / 2, abs=1e-12)
    assert_angles_close(g, np.arctan2(r[0, 1], r[1, 1]), atol=1e-12)  # 2.67
    assert_angles_close(g, gamma - alpha, atol=1e-12)
    np.testing.assert_allclose(sp.rpy_to_matrix(g, b, a), r, atol=1e-12)
    assert_angles_close(sp.matrix_to_rpy(r), [g, b, a], atol=0.0)


@pytest.mark.parametrize(("gamma", "alpha"), [(0.7, 0.2), (-2.5, 1.9), (3.0, -3.0), (0.0, 0.0)])
def test_xyz_fixed_degenerate_beta_minus_90_2_68(gamma: float, alpha: float) -> None:
    r = sp.rpy_to_matrix(gamma, -np.pi / 2, alpha)
    g, b, a = sp.matrix_to_euler(r, "X-Y-Z fixed")
    assert a == 0.0
    assert b == pytest.approx(-np.pi / 2, abs=1e-12)
    assert_angles_close(g, -np.arctan2(r[0, 1], r[1, 1]), atol=1e-12)  # 2.68
    assert_angles_close(g, gamma + alpha, atol=1e-12)
    np.testing.assert_allclose(sp.rpy_to_matrix(g, b, a), r, atol=1e-12)


@FAST
@given(alpha=angles, beta=angles, gamma=angles)
def test_zyz_euler_matrix_2_72(alpha: float, beta: float, gamma: float) -> None:
    np.testing.assert_allclose(
        sp.euler_to_matrix([alpha, beta, gamma], "Z-Y-Z Euler"),
        craig_2_72(alpha, beta, gamma),
        atol=1e-14,
    )


@FAST
@given(alpha=angles, beta=st.floats(0.1 * DEG, 179.9 * DEG), gamma=angles)
def test_zyz_euler_inverse_2_74(alpha: float, beta: float, gamma: float) -> None:
    r = craig_2_72(alpha, beta, gamma)
    b = np.arctan2(np.sqrt(r[2, 0] ** 2 + r[2, 1] ** 2), r[2, 2])
    sb = np.sin(b)
    expected = [np.arctan2(r[1, 2] / sb, r[0, 2] / sb), b, np.arctan2(r[2, 1] / sb, -r[2, 0] / sb)]
    got = sp.matrix_to_euler(r, "Z-Y-Z Euler")
    assert_angles_close(got, expected, atol=1e-11)
    assert_angles_close(got, [alpha, beta, gamma], atol=1e-11)


@pytest.mark.parametrize(("alpha", "gamma"), [(0.7, 0.2), (-2.5, 1.9), (3.0, 3.0), (0.0, 0.0)])
def test_zyz_euler_degenerate_beta_0_2_75(alpha: float, gamma: float) -> None:
    r = craig_2_72(alpha, 0.0, gamma)
    a, b, g = sp.matrix_to_euler(r, "Z-Y-Z Euler")
    assert (a, b) == (0.0, 0.0)
    assert_angles_close(g, np.arctan2(-r[0, 1], r[0, 0]), atol=1e-12)  # 2.75
    assert_angles_close(g, alpha + gamma, atol=1e-12)
    np.testing.assert_allclose(craig_2_72(a, b, g), r, atol=1e-12)


@pytest.mark.parametrize(("alpha", "gamma"), [(0.7, 0.2), (-2.5, 1.9), (3.0, -3.0), (0.0, 0.0)])
def test_zyz_euler_degenerate_beta_180_2_76(alpha: float, gamma: float) -> None:
    r = craig_2_72(alpha, np.pi, gamma)
    a, b, g = sp.matrix_to_euler(r, "Z-Y-Z Euler")
    assert a == 0.0
    assert b == pytest.approx(np.pi, abs=1e-12)
    assert_angles_close(g, np.arctan2(r[0, 1], -r[0, 0]), atol=1e-12)  # 2.76
    assert_angles_close(g, gamma - alpha, atol=1e-12)
    np.testing.assert_allclose(craig_2_72(a, b, g), r, atol=1e-12)


@pytest.mark.parametrize("convention", sp.ANGLE_SET_CONVENTIONS)
def test_every_set_degenerate_rule(convention: str) -> None:
    """At gimbal lock the angle Craig calls α (first Euler / last fixed angle) is 0."""
    rng = np.random.default_rng(6)
    for middle in degenerate_middles(convention):
        for _ in range(5):
            th = rng.uniform(-np.pi, np.pi, 3)
            th[1] = middle
            R = sp.euler_to_matrix(th, convention)
            got = sp.matrix_to_euler(R, convention)
            assert got[craig_alpha_index(convention)] == 0.0
            assert got[1] == pytest.approx(middle, abs=1e-12)
            np.testing.assert_allclose(sp.euler_to_matrix(got, convention), R, atol=1e-12)


@pytest.mark.parametrize("convention", ["X-Y-Z fixed", "Z-X-Y Euler", "Z-Y-Z Euler", "X-Z-X fixed"])
def test_degeneracy_band_edges(convention: str) -> None:
    """Inside the band (|cos β| or |sin β| < tol) Craig's α is 0 and the rebuild is within
    2·tol; just outside it the general formulas rebuild the matrix to rounding error."""
    th = np.array([0.8, degenerate_middles(convention)[0], -2.1])
    inside, outside = th.copy(), th.copy()
    inside[1] += 0.5 * sp.DEGENERACY_TOL
    outside[1] += 10 * sp.DEGENERACY_TOL
    R_in, R_out = sp.euler_to_matrix(inside, convention), sp.euler_to_matrix(outside, convention)
    got_in = sp.matrix_to_euler(R_in, convention)
    assert got_in[craig_alpha_index(convention)] == 0.0
    err_in = np.abs(sp.euler_to_matrix(got_in, convention) - R_in).max()
    assert err_in <= 2 * sp.DEGENERACY_TOL
    got_out = sp.matrix_to_euler(R_out, convention)
    assert got_out[craig_alpha_index(convention)] != 0.0
    np.testing.assert_allclose(sp.euler_to_matrix(got_out, convention), R_out, atol=1e-14)
    # a wider band on request
    wide = sp.matrix_to_euler(R_out, convention, tol=1e-6)
    assert wide[craig_alpha_index(convention)] == 0.0


@pytest.mark.parametrize("convention", sp.ANGLE_SET_CONVENTIONS)
def test_every_set_against_scipy(convention: str) -> None:
    rng = np.random.default_rng(7)
    lo, hi = middle_range(convention)
    th = rng.uniform(-np.pi, np.pi, (200, 3))
    th[:, 1] = rng.uniform(lo + 1e-3, hi - 1e-3, 200)
    ref = Rotation.from_euler(scipy_sequence(convention), th)
    ref_matrices = ref.as_matrix()
    ref_angles = ref.as_euler(scipy_sequence(convention))
    for t, R_ref, a_ref in zip(th, ref_matrices, ref_angles, strict=True):
        R = sp.euler_to_matrix(t, convention)
        np.testing.assert_allclose(R, R_ref, atol=1e-14)
        got = sp.matrix_to_euler(R_ref, convention)
        assert_angles_close(got, a_ref, atol=1e-10)
        assert_angles_close(got, t, atol=1e-10)


@FAST
@given(convention=conventions, t1=angles, u=st.floats(0.0, 1.0), t3=angles)
def test_angle_set_round_trip_angles(convention: str, t1: float, u: float, t3: float) -> None:
    lo, hi = middle_range(convention)
    t2 = (lo + 1e-3) + u * (hi - lo - 2e-3)  # away from gimbal lock the angles are unique
    th = np.array([t1, t2, t3])
    got = sp.matrix_to_euler(sp.euler_to_matrix(th, convention), convention)
    assert_angles_close(got, th, atol=1e-9)


@FAST
@given(convention=conventions, R=rotations)
def test_angle_set_round_trip_matrix(convention: str, R: np.ndarray) -> None:
    got = sp.matrix_to_euler(R, convention)
    lo, hi = middle_range(convention)
    assert lo <= got[1] <= hi
    assert np.all(np.abs(got) <= np.pi)
    np.testing.assert_allclose(sp.euler_to_matrix(got, convention), R, atol=MATRIX_ATOL)


@FAST
@given(
    convention=conventions,
    t1=angles,
    t3=angles,
    which=st.integers(0, 1),
    delta=st.floats(-1e-7, 1e-7),
)
def test_angle_set_near_gimbal_lock_round_trips_matrix(
    convention: str, t1: float, t3: float, which: int, delta: float
) -> None:
    th = np.array([t1, degenerate_middles(convention)[which] + delta, t3])
    R = sp.euler_to_matrix(th, convention)
    got = sp.matrix_to_euler(R, convention)
    np.testing.assert_allclose(sp.euler_to_matrix(got, convention), R, atol=MATRIX_ATOL)


@FAST
@given(R=rotations)
def test_rpy_round_trip(R: np.ndarray) -> None:
    roll, pitch, yaw = sp.matrix_to_rpy(R)
    assert -np.pi / 2 <= pitch <= np.pi / 2
    np.testing.assert_allclose(sp.rpy_to_matrix(roll, pitch, yaw), R, atol=MATRIX_ATOL)
    np.testing.assert_array_equal(sp.matrix_to_euler(R, "X-Y-Z fixed"), [roll, pitch, yaw])
