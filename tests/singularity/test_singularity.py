"""Singularity measures, classification, ellipsoids, maps and sampling."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from refusals import refused
from scipy.optimize import brentq

import manip
from manip.description import catalog
from manip.errors import InvalidInput, ResourceLimitExceeded
from manip.kinematics.jacobians import jacobian
from manip.safety import resource_limits
from manip.singularity import (
    analyse,
    batch_measures,
    default_task,
    distribution,
    ellipsoids,
    has_spherical_wrist,
    measures_of,
    nearest_singularity,
    singularity_map,
    wrist_centre,
    wrist_factors,
)

L1, L2 = catalog.PLANAR2R_L1, catalog.PLANAR2R_L2


@pytest.fixture(scope="module")
def puma():
    return manip.load("puma560")


@pytest.fixture(scope="module")
def two_link():
    return manip.load("planar2r")


def test_default_task_spaces():
    expected = {
        "planar2r": "planar-position",
        "planar3r": "planar",
        "puma560": "full",
        "panda": "full",
        "rpr": "position",
        "scara": "position",
    }
    for name, task in expected.items():
        assert default_task(manip.load(name)) == task, name


def test_measures_of_a_known_matrix():
    J = np.diag([3.0, 2.0, 0.5])
    m = measures_of(J)
    assert m.singular_values == [3.0, 2.0, 0.5]
    assert m.rank == 3 and m.sigma_min == 0.5 and m.sigma_max == 3.0
    assert m.manipulability == pytest.approx(3.0) and m.det == pytest.approx(3.0)
    assert m.inverse_condition == pytest.approx(0.5 / 3.0)
    tall = measures_of(np.ones((3, 2)))  # more task rows than joints: always singular
    assert tall.sigma_min == 0.0 and tall.manipulability == 0.0 and tall.det is None


def test_two_link_measures_follow_det_l1_l2_s2(two_link):
    for t1, t2 in [(0.2, 0.4), (1.0, -2.0), (-2.5, 1.4)]:
        s = analyse(two_link, [t1, t2])
        assert s.task == "planar-position" and not s.singular
        assert s.measures.det == pytest.approx(L1 * L2 * math.sin(t2), abs=1e-15)
        assert s.measures.manipulability == pytest.approx(L1 * L2 * abs(math.sin(t2)), abs=1e-15)
        J = jacobian(two_link, [t1, t2])[:2]
        np.testing.assert_allclose(s.measures.singular_values, np.linalg.svd(J, compute_uv=False))


def test_two_link_stretched_and_folded_are_boundary_singularities(two_link):
    for t2 in (0.0, math.pi):
        s = analyse(two_link, [0.3, t2])
        assert s.singular and s.kinds == ["boundary"]
        # the lost direction is radial: along the arm
        u = np.array(s.lost_directions[0])
        assert abs(u @ [math.cos(0.3), math.sin(0.3)]) == pytest.approx(1.0, abs=1e-9)
        # the null motion moves the joints without moving the tip
        v = np.array(s.null_motions[0])
        assert np.abs(jacobian(two_link, [0.3, t2])[:2] @ v).max() < 1e-12


def test_puma_has_a_spherical_wrist_and_its_centre(puma):
    assert has_spherical_wrist(puma)
    assert not has_spherical_wrist(manip.load("panda"))
    assert not has_spherical_wrist(manip.load("ur5"))
    assert has_spherical_wrist(manip.load("stanford"))
    q = np.random.default_rng(0).uniform(puma.lower, puma.upper)
    # frame {6} sits at the wrist centre for this table
    np.testing.assert_allclose(wrist_centre(puma, q), manip.fk(puma, q)[:3, 3], atol=1e-12)


def test_puma_wrist_singularity_at_theta5_zero(puma):
    q = np.array([0.3, -0.6, 0.2, 0.7, 0.0, -0.4])
    s = analyse(puma, q)
    assert s.singular and "wrist" in s.kinds and "interior" in s.kinds
    assert s.factors["wrist"] == pytest.approx(0.0, abs=1e-15)
    # the null motion turns joints 4 and 6 against each other
    v = np.array(s.null_motions[0])
    np.testing.assert_allclose(np.abs(v), [0, 0, 0, math.sqrt(0.5), 0, math.sqrt(0.5)], atol=1e-9)
    for t5 in (0.1, -0.2, 1.0):
        q[4] = t5
        assert wrist_factors(puma, q)["wrist"] == pytest.approx(-math.sin(t5), abs=1e-12) or (
            wrist_factors(puma, q)["wrist"] == pytest.approx(math.sin(t5), abs=1e-12)
        )
        assert not analyse(puma, q).singular or abs(t5) < 1e-9


def test_puma_elbow_singularity_is_a_boundary(puma):
    q = np.array([0.1, 0.2, 0.0, 0.3, 0.5, 0.0])

    def elbow(t3):
        q[2] = t3
        return wrist_factors(puma, q)["elbow"]

    # stretched: θ3 = −90° + atan(a3/d4); folded: θ3 = 90° + atan(a3/d4)
    offset = math.atan2(catalog.PUMA560_A3, catalog.PUMA560_D4)
    for guess in (-math.pi / 2, math.pi / 2):
        t3 = brentq(elbow, guess - 0.2, guess + 0.2, xtol=1e-15)
        assert t3 == pytest.approx(guess + offset, abs=1e-12)
        q[2] = t3
        s = analyse(puma, q)
        assert s.singular and s.kinds[0] == "boundary" and "elbow" in s.kinds


def test_puma_shoulder_singularity(puma):
    q = np.array([0.0, -2.0, -0.5, 0.3, 0.5, 0.0])

    def shoulder(t2):
        q[1] = t2
        return wrist_factors(puma, q)["shoulder"]

    q[1] = brentq(shoulder, -2.5, -1.5, xtol=1e-15)
    # the wrist centre is as close to axis 1 as the offset d3 allows
    w = wrist_centre(puma, q)
    assert math.hypot(w[0], w[1]) == pytest.approx(catalog.PUMA560_D3, abs=1e-9)
    s = analyse(puma, q)
    assert s.singular and "shoulder" in s.kinds and s.kinds[0] == "boundary"


def test_ellipsoids(two_link):
    q = [0.3, 1.2]
    vel, force = ellipsoids(two_link, q)
    J = jacobian(two_link, q)[:2]
    np.testing.assert_allclose(vel.radii, np.linalg.svd(J, compute_uv=False))
    np.testing.assert_allclose(force.radii, 1 / vel.radii)
    # the velocity ellipsoid's axes are J's left singular vectors: J Jᵀ = U Σ² Uᵀ
    np.testing.assert_allclose(vel.axes @ np.diag(vel.radii**2) @ vel.axes.T, J @ J.T, atol=1e-14)
    vel, force = ellipsoids(two_link, [0.3, 0.0])
    assert force.radii[-1] == math.inf


def test_batch_measures_equal_single_ones(puma):
    Q = np.random.default_rng(1).uniform(puma.lower, puma.upper, size=(50, 6))
    batch = batch_measures(puma, Q)
    for k in range(0, 50, 7):
        single = analyse(puma, Q[k]).measures
        assert batch["sigma_min"][k] == pytest.approx(single.sigma_min, abs=1e-12)
        assert batch["manipulability"][k] == pytest.approx(single.manipulability, abs=1e-12)
        assert batch["det"][k] == pytest.approx(single.det, abs=1e-12)


def test_two_link_map_singular_set_is_exactly_theta2_0_and_pi(two_link):
    smap = singularity_map(two_link, (0, 1), resolution=61)
    assert smap.task == "planar-position" and smap.values["det"].shape == (61, 61)
    assert len(smap.curves) == 3
    levels = sorted(float(np.mean(c[:, 1])) for c in smap.curves)
    np.testing.assert_allclose(levels, [-math.pi, 0.0, math.pi], atol=1e-12)
    for curve in smap.curves:
        np.testing.assert_allclose(np.sin(curve[:, 1]), 0.0, atol=1e-12)
        assert curve[:, 0].min() == pytest.approx(-math.pi) and curve[:, 0].max() == pytest.approx(
            math.pi
        )


def test_two_link_map_bisection_off_grid(two_link):
    # A range whose grid never hits θ2 = 0: the crossing is found by bisection, not the grid.
    smap = singularity_map(two_link, (0, 1), resolution=20, ranges=(None, (-0.77, 0.5)))
    assert len(smap.curves) == 1
    np.testing.assert_allclose(smap.curves[0][:, 1], 0.0, atol=1e-12)
    assert np.min(np.abs(smap.y)) > 1e-3


def test_puma_map_wrist_singularity_at_theta5_zero(puma):
    q = puma.configuration("qn")
    smap = singularity_map(puma, (3, 4), resolution=41, q_fixed=q)
    assert smap.task == "full"
    assert len(smap.curves) == 1
    np.testing.assert_allclose(smap.curves[0][:, 1], 0.0, atol=1e-12)
    # and in the arm joints: the elbow line θ3 = −90° + atan(a3/d4)
    smap = singularity_map(puma, (1, 2), resolution=81, q_fixed=q)
    elbow = -math.pi / 2 + math.atan2(catalog.PUMA560_A3, catalog.PUMA560_D4)
    points = np.vstack(smap.curves)
    on_elbow = np.abs(points[:, 1] - elbow) < 1e-12
    assert on_elbow.sum() >= 80  # the elbow line crosses the whole θ2 range (it meets the
    # shoulder curves, so contour lines run along parts of both)
    # every point of every curve is singular
    for curve in smap.curves:
        for x, y in curve[:: max(1, len(curve) // 5)]:
            q2 = q.copy()
            q2[1], q2[2] = x, y
            assert analyse(puma, q2, tol=1e-9).singular


def test_map_of_a_wrist_locked_puma_is_everywhere_singular(puma):
    smap = singularity_map(puma, (1, 2), resolution=30)  # zero: θ5 = 0
    assert smap.everywhere_singular and smap.curves == []


def test_map_json_and_png(tmp_path, two_link):
    smap = singularity_map(two_link, (0, 1), resolution=21)
    path = tmp_path / "map.json"
    smap.save_json(path)
    data = json.loads(path.read_text())
    assert data["joints"] == [0, 1] and len(data["curves"]) == 3
    assert np.array(data["values"]["det"]).shape == (21, 21)
    png = tmp_path / "map.png"
    smap.save_png(png)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000


def test_redundant_arm_map_reports_points_not_curves():
    panda = manip.load("panda")
    smap = singularity_map(panda, (0, 1), resolution=15, q_fixed=panda.configuration("ready"))
    assert "det" not in smap.values and smap.curves == []


def test_distribution(two_link):
    d = distribution(two_link, samples=20_000, seed=3, near_tol=0.05)
    # inverse condition of the 2R depends on θ2 only; compare the fraction near singularity
    # with the same computation done directly.
    rng = np.random.default_rng(3)
    Q = rng.uniform(two_link.lower, two_link.upper, size=(20_000, 2))
    direct = batch_measures(two_link, Q)["inverse_condition"]
    assert d.fraction_near == pytest.approx(float(np.mean(direct < 0.05)))
    assert 0.0 < d.fraction_near < 0.2
    assert d.percentiles["manipulability"]["100"] <= L1 * L2 + 1e-12
    assert sum(d.histograms["sigma_min"][0]) == 20_000
    again = distribution(two_link, samples=20_000, seed=3, near_tol=0.05)
    assert again.to_dict() == d.to_dict()


def test_nearest_singularity_of_the_puma_wrist(puma):
    q = np.array([0.1, -0.4, 0.2, 0.3, 0.3, 0.2])
    found = nearest_singularity(puma, q)
    assert found.success and found.report.singular
    assert found.distance <= 0.3 + 1e-6  # θ5 → 0 is 0.3 away
    assert "wrist" in found.report.kinds


def test_bad_input(puma):
    with pytest.raises(InvalidInput, match="unknown task space 'planr'"):
        analyse(puma, np.zeros(6), task="planr")
    with pytest.raises(InvalidInput, match="6 joint values"):
        analyse(puma, np.zeros(4))
    with pytest.raises(InvalidInput, match="finite"):
        analyse(puma, [0, 0, np.nan, 0, 0, 0])
    with pytest.raises(InvalidInput, match="two different indices"):
        singularity_map(puma, (1, 1))
    with pytest.raises(InvalidInput, match="two different indices"):
        singularity_map(puma, (0, 6))
    with pytest.raises(InvalidInput, match="at least 3"):
        singularity_map(puma, (0, 1), resolution=2)
    with pytest.raises(InvalidInput, match="no spherical wrist"):
        wrist_centre(manip.load("panda"), np.zeros(7))


# ---------------------------------------------------------------------- resource limits


def test_huge_maps_and_distributions_are_refused_at_once(puma):
    refused(lambda: singularity_map(puma, (1, 2), resolution=100_000),
            "10,000,000,000 grid points \\(a 100,000×100,000 singularity map\\)")
    refused(lambda: singularity_map(puma, (1, 2), resolution=(3, 10**12)), "grid points")
    with resource_limits(samples=1e11):
        exc = refused(lambda: singularity_map(puma, (1, 2), resolution=100_000),
                      "100,000×100,000 singularity map would need ≈ .* TiB of memory")
        assert exc.option == "memory"
    refused(lambda: distribution(puma, samples=10**12), "configurations of the singularity")
    refused(lambda: nearest_singularity(puma, np.zeros(6), restarts=10**9),
            "Jacobian evaluations")
    with resource_limits(memory="1M"):
        refused(lambda: singularity_map(puma, (1, 2), resolution=200), "of memory")
        refused(lambda: batch_measures(puma, np.zeros((20_000, 6))), "measures at 20,000")


def test_normal_maps_work_and_their_json_is_checked(puma):
    smap = singularity_map(puma, (1, 2), resolution=(31, 21))
    assert smap.values["sigma_min"].shape == (21, 31)
    tiny = singularity_map(puma, (1, 2), resolution=(31, 21), bisection_tol=5e-324)
    assert len(tiny.curves) == len(smap.curves)  # bisected 80 times at most
    with resource_limits(memory="16K"):
        refused(smap.to_dict, "the JSON of the 5 maps of 31×21 points")
        assert "values" not in smap.to_dict(include_values=False)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"resolution": 2.5}, "resolution must be at least 3 per axis"),
        ({"resolution": True}, "resolution must be at least 3 per axis"),
        ({"resolution": "fine"}, "resolution must be at least 3 per axis"),
        ({"resolution": (10, 10, 10)}, "one integer or two"),
        ({"resolution": float("nan")}, "resolution must be at least 3 per axis"),
        ({"bisection_tol": 0.0}, "bisection_tol must be > 0"),
        ({"tol": float("nan")}, "tol must be finite"),
        ({"task": "bogus"}, "unknown task space 'bogus' \\(valid: full, "),
        ({"task": ["full"]}, "unknown task space"),
        ({"ranges": ((0.0, 1.0, 2.0), None)}, "range of joint 2 must be finite"),
        ({"ranges": ((0.0, 1j), None)}, "range of joint 2 must be real numbers"),
        ({"ranges": "ab"}, "ranges .* must be a pair"),
        ({"q_fixed": np.zeros(6) + 1j}, "complex|real"),
    ],
)
def test_bad_map_arguments_are_invalid_input(puma, kwargs, message):
    with pytest.raises(InvalidInput, match=message) as info:
        singularity_map(puma, (1, 2), **kwargs)
    assert not isinstance(info.value, ResourceLimitExceeded)


def test_bad_arguments_elsewhere_are_invalid_input(puma):
    with pytest.raises(InvalidInput, match="joints must be two joint indices"):
        singularity_map(puma, (1.5, 2))
    with pytest.raises(InvalidInput, match="samples must be an integer"):
        distribution(puma, samples=2.5)
    with pytest.raises(InvalidInput, match="seed must be at least 0"):
        distribution(puma, samples=10, seed=-1)
    with pytest.raises(InvalidInput, match="restarts must be an integer"):
        nearest_singularity(puma, np.zeros(6), restarts="many")
    with pytest.raises(InvalidInput, match="Q \\(configurations\\) must be real"):
        batch_measures(puma, np.zeros((3, 6)) + 1j)
    with pytest.raises(InvalidInput, match="Q must have shape"):
        batch_measures(puma, np.zeros((3, 4)))
    with pytest.raises(InvalidInput, match="J must have shape"):
        measures_of(np.zeros(3))
    with pytest.raises(InvalidInput, match="tol must be > 0"):
        ellipsoids(puma, np.zeros(6), tol=-1.0)
