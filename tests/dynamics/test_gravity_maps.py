"""manip.dynamics.gravity_maps: the layout and values of a gravity map, its JSON file, its
figure (drawn by manip.render.figures), and maps too large to compute."""

from __future__ import annotations

import json

import numpy as np
import pytest
from refusals import refused

import manip
import manip.dynamics as dyn
from manip.errors import InvalidInput
from manip.safety import resource_limits


def test_gravity_map_layout_and_values(robots):
    robot = robots["puma560"]
    gmap = dyn.gravity_map(robot, 1, 2, resolution=(21, 11))
    assert gmap.torque.shape == (6, 11, 21) and gmap.x.size == 21 and gmap.y.size == 11
    assert gmap.joint_names == ("joint2", "joint3") and gmap.joints == (1, 2)
    assert gmap.x[0] == pytest.approx(-np.pi) and gmap.x[-1] == pytest.approx(45 * np.pi / 180)
    k, i = 7, 13  # row k is y[k], column i is x[i]
    q = gmap.q_fixed.copy()
    q[1], q[2] = gmap.x[i], gmap.y[k]
    np.testing.assert_allclose(gmap.torque[:, k, i], dyn.gravity_torques(robot, q), atol=1e-12)
    assert np.abs(gmap.torque[0]).max() < 1e-12  # the vertical axis carries no gravity
    np.testing.assert_allclose(gmap.peak, np.abs(gmap.torque).reshape(6, -1).max(axis=1))
    assert set(gmap.values) == set(robot.joint_names)
    np.testing.assert_array_equal(gmap.values["joint3"], np.abs(gmap.torque[2]))
    d = json.loads(json.dumps(gmap.to_dict(), allow_nan=False))
    assert np.array(d["torque"]).shape == (6, 11, 21)
    # Joints 2 and 3 are parallel: joint 3's torque depends on θ2 + θ3 only (the forearm's
    # absolute angle).
    shifted = gmap.q_fixed.copy()
    shifted[1], shifted[2] = gmap.x[i] + 0.4, gmap.y[k] - 0.4
    assert dyn.gravity_torques(robot, shifted)[2] == pytest.approx(gmap.torque[2, k, i], abs=1e-12)
    heavy = dyn.gravity_map(robot, 1, 2, resolution=5, payload=dyn.Payload(2.0))
    assert np.all(heavy.peak[1:3] > dyn.gravity_map(robot, 1, 2, resolution=5).peak[1:3])
    with pytest.raises(InvalidInput, match="two different DOF indices"):
        dyn.gravity_map(robot, 1, 1)
    with pytest.raises(InvalidInput, match="resolution must be at least 2"):
        dyn.gravity_map(robot, 1, 2, resolution=1)
    with pytest.raises(InvalidInput, match="range of joint 2 must be finite"):
        dyn.gravity_map(robot, 1, 2, ranges=((1.0, 0.0), None))


def test_gravity_map_png(tmp_path):
    # The result does not draw itself: the rendering layer does, written atomically.
    from manip.render.figures import gravity_map_figure, png_bytes
    from manip.safety.output import write_bytes

    robot = manip.load("puma560")
    gmap = dyn.gravity_map(robot, 1, 2, resolution=40)
    assert not hasattr(gmap, "save_png")
    path = tmp_path / "g.png"
    write_bytes(path, png_bytes(gravity_map_figure(gmap)))
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"

    fig = gravity_map_figure(gmap)
    titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
    assert titles and titles[0].startswith("joint2")  # joint 1 carries no gravity torque
    import matplotlib.pyplot as plt

    plt.close(fig)


def test_huge_gravity_maps_are_refused_at_once(robots):
    robot = robots["puma560"]
    refused(lambda: dyn.gravity_map(robot, 1, 2, resolution=100_000),
            "10,000,000,000 configurations \\(a 100,000×100,000 gravity map\\)")
    with resource_limits(samples=1e11):
        refused(lambda: dyn.gravity_map(robot, 1, 2, resolution=100_000), "TiB of memory")
    with resource_limits(memory="1M"):
        refused(lambda: dyn.gravity_map(robot, 1, 2, resolution=200), "200×200 gravity map")
    gmap = dyn.gravity_map(robot, 1, 2, resolution=(21, 11))  # a normal map still works
    with resource_limits(memory="8K"):
        refused(gmap.to_dict, "the JSON of a 21×11 gravity map")
        assert "torque" not in gmap.to_dict(include_values=False)


def test_gravity_map_json_is_written_atomically_and_exclusively(robots, tmp_path):
    from manip.errors import OutputExists

    robot = robots["puma560"]
    gmap = dyn.gravity_map(robot, 1, 2, resolution=(6, 4))
    path = tmp_path / "g.json"
    assert gmap.save_json(path) == path
    d = json.loads(path.read_text(encoding="utf-8"))
    assert d == json.loads(json.dumps(gmap.to_dict(), allow_nan=False))
    other = dyn.gravity_map(robot, 1, 2, resolution=(5, 3))
    with pytest.raises(OutputExists):
        other.save_json(path)
    assert json.loads(path.read_text(encoding="utf-8")) == d  # the first file is intact
    other.save_json(path, force=True)
    assert len(json.loads(path.read_text(encoding="utf-8"))["x"]) == 5
    assert sorted(p.name for p in tmp_path.iterdir()) == ["g.json"]  # no temporaries left
