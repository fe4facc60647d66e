"""Singularity maps: singular curves bisected on the grid, isolated points, JSON and PNG."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from refusals import refused

import manip
from manip.description import catalog
from manip.errors import InvalidInput, OutputExists, ResourceLimitExceeded
from manip.render.figures import png_bytes, singularity_map_figure
from manip.safety import resource_limits, write_bytes
from manip.singularity import analyse, singularity_map


def test_two_link_map_singular_set_is_exactly_theta2_0_and_pi(planar2r):
    smap = singularity_map(planar2r, (0, 1), resolution=61)
    assert smap.task == "planar-position" and smap.values["det"].shape == (61, 61)
    assert len(smap.curves) == 3
    levels = sorted(float(np.mean(c[:, 1])) for c in smap.curves)
    np.testing.assert_allclose(levels, [-math.pi, 0.0, math.pi], atol=1e-12)
    for curve in smap.curves:
        np.testing.assert_allclose(np.sin(curve[:, 1]), 0.0, atol=1e-12)
        assert curve[:, 0].min() == pytest.approx(-math.pi) and curve[:, 0].max() == pytest.approx(
            math.pi
        )


def test_two_link_map_bisection_off_grid(planar2r):
    # A range whose grid never hits θ2 = 0: the crossing is found by bisection, not the grid.
    smap = singularity_map(planar2r, (0, 1), resolution=20, ranges=(None, (-0.77, 0.5)))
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


def test_map_json_and_png(tmp_path, planar2r):
    smap = singularity_map(planar2r, (0, 1), resolution=21)
    path = tmp_path / "map.json"
    smap.save_json(path)
    data = json.loads(path.read_text())
    assert data["joints"] == [0, 1] and len(data["curves"]) == 3
    assert np.array(data["values"]["det"]).shape == (21, 21)
    # written atomically and exclusively: an existing file needs force
    with pytest.raises(OutputExists):
        smap.save_json(path)
    assert smap.save_json(path, force=True) == path
    assert json.loads(path.read_text()) == data
    # the map does not draw itself: the figure is the rendering layer's (as the CLI writes it)
    assert not hasattr(smap, "save_png")
    png = tmp_path / "map.png"
    write_bytes(png, png_bytes(singularity_map_figure(smap), dpi=110))
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    assert sorted(p.name for p in tmp_path.iterdir()) == ["map.json", "map.png"]


def test_redundant_arm_map_reports_points_not_curves():
    panda = manip.load("panda")
    smap = singularity_map(panda, (0, 1), resolution=15, q_fixed=panda.configuration("ready"))
    assert "det" not in smap.values and smap.curves == []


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
