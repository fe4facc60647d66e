"""The ``manip`` command: outputs, JSON shapes, and one-line errors with exit status 2."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest
from command_line import assert_one_line_error, run, run_catching_exit

import manip


def test_robots_lists_the_catalog(capsys):
    code, out, _ = run(capsys, "robots")
    assert code == 0 and "puma560" in out and "erd:panda" in out
    code, out, _ = run(capsys, "robots", "--json")
    data = json.loads(out)
    names = [r["name"] for r in data["builtin"]]
    assert "puma560" in names and "panda" in names
    assert {"name", "dof", "convention", "summary"} <= set(data["builtin"][0])


def test_show_prints_craig_table(capsys):
    code, out, _ = run(capsys, "show", "puma560")
    assert code == 0
    assert "α_{i−1}" in out and "a_{i−1}" in out and "0.4318 m" in out and "[-160°, 160°]" in out


def test_show_json_shape(capsys):
    code, out, _ = run(capsys, "show", "puma560", "--json")
    info = json.loads(out)
    assert {"name", "convention", "dof", "joints", "dh", "tool_frame"} <= set(info)
    assert info["convention"] == "modified" and info["dof"] == 6
    assert info["joints"][0] == {
        "name": "joint1",
        "type": "revolute",
        "lower": pytest.approx(-math.radians(160)),
        "upper": pytest.approx(math.radians(160)),
        "velocity": None,
        "effort": None,
    }
    assert info["dh"][1] == {
        "joint": "revolute",
        "alpha": pytest.approx(-math.pi / 2),
        "a": 0.0,
        "d": 0.0,
        "theta": 0.0,
    }
    code, out, _ = run(capsys, "show", "erd:ur5", "--json")
    info = json.loads(out)
    assert info["convention"] is None and info["dh"] is None and info["tool_frame"] == "tool0"


def test_fk_json(capsys):
    code, out, _ = run(
        capsys, "fk", "puma560", "--q", "0", "-45", "0", "0", "45", "0", "--deg", "--json"
    )
    assert code == 0
    data = json.loads(out)
    assert set(data) == {"robot", "frame", "q", "T", "position", "rpy"}
    robot = manip.load("puma560")
    T = manip.fk(robot, robot.configuration("qn"))
    np.testing.assert_allclose(data["T"], T, atol=1e-12)
    np.testing.assert_allclose(data["position"], T[:3, 3], atol=1e-12)
    np.testing.assert_allclose(data["q"], np.radians([0, -45, 0, 0, 45, 0]), atol=1e-12)
    roll, pitch, yaw = data["rpy"]
    np.testing.assert_allclose(manip.spatial.rpy_to_matrix(roll, pitch, yaw), T[:3, :3], atol=1e-12)


def test_fk_named_configuration_and_frame(capsys):
    code, out, _ = run(capsys, "fk", "puma560", "--q", "qn", "--frame", "link3", "--json")
    assert code == 0 and json.loads(out)["frame"] == "link3"
    code, out, _ = run(capsys, "fk", "puma560", "--q", "qn")
    assert code == 0 and "x = 0.625012" in out


def test_fk_deg_leaves_prismatic_in_metres(capsys):
    code, out, _ = run(capsys, "fk", "rpr", "--q", "90", "0.3", "0", "--deg", "--json")
    data = json.loads(out)
    np.testing.assert_allclose(data["q"], [math.pi / 2, 0.3, 0.0])


def test_fk_outside_limits_warns_on_one_line(capsys):
    code, out, err = run(capsys, "fk", "puma560", "--q", "0", "1", "0", "0", "0", "0")
    assert code == 0 and "position" in out
    assert err.strip().splitlines() == [
        "manip: warning: puma560: outside joint limits: joint2=1 not in [-3.92699, 0.785398]"
    ]


@pytest.mark.parametrize(
    ("argv", "needles"),
    [
        (["fk", "pumma560", "--q", "0"], ["unknown robot 'pumma560'", "did you mean puma560"]),
        (["fk", "puma560", "--q", "1", "2"], ["has 6 joints", "got 2 values"]),
        (["fk", "puma560", "--q", "0", "0", "0", "0", "0", "nan"], ["finite"]),
        (["fk", "puma560", "--q", "0", "0", "x", "0", "0", "0"], ["'x' is not a number"]),
        (
            ["fk", "puma560", "--q", "0", "0", "0", "0", "0", "0", "--frame", "hand"],
            ["unknown frame 'hand'", "valid frames"],
        ),
        (["fk", "missing.yaml", "--q", "0"], ["missing.yaml: no such file"]),
        (["fk", "erd:pand", "--q", "0"], ["unknown robot 'erd:pand'"]),
        (["show", "nope/arm.urdf"], ["no such file"]),
        (["bogus"], ["invalid choice"]),
        (["fk", "puma560"], ["--q"]),
    ],
)
def test_bad_input_is_one_line_exit_2(capsys, argv, needles):
    code, out, err = run_catching_exit(capsys, *argv)  # argparse errors exit
    assert_one_line_error(code, out, err, *needles)


BAD_YAML = {
    "syntax": ("name: x\nconvention: modified\nlinks:\n  - {joint: revolute, alpha: 0\n", "line"),
    "convention": (
        "name: x\nconvention: craig\nlinks:\n  - {joint: revolute, alpha: 0, a: 0, d: 0, theta: 0}\n",
        "unknown convention 'craig'",
    ),
    "missing": (
        "name: x\nconvention: modified\nlinks:\n  - {joint: revolute, alpha: 0, a: 0, d: 0}\n",
        "missing field 'theta'",
    ),
    "number": (
        "name: x\nconvention: modified\nlinks:\n  - {joint: revolute, alpha: ninety, a: 0, d: 0, theta: 0}\n",
        "expected a number",
    ),
    "nonfinite": (
        "name: x\nconvention: modified\nlinks:\n  - {joint: revolute, alpha: .nan, a: 0, d: 0, theta: 0}\n",
        "must be finite",
    ),
    "joint": (
        "name: x\nconvention: modified\nlinks:\n  - {joint: screw, alpha: 0, a: 0, d: 0, theta: 0}\n",
        "unknown joint type 'screw'",
    ),
    "limits": (
        "name: x\nconvention: modified\nlinks:\n  - {joint: revolute, alpha: 0, a: 0, d: 0, theta: 0, lower: 2, upper: 1}\n",
        "lower limit 2 is above upper limit 1",
    ),
    "prismatic": (
        "name: x\nconvention: modified\nlinks:\n  - {joint: prismatic, alpha: 0, a: 0, d: 0, theta: 0}\n",
        "prismatic joint must have both limits",
    ),
}


@pytest.mark.parametrize("case", list(BAD_YAML))
def test_bad_yaml_is_one_line_exit_2_and_writes_nothing(capsys, tmp_path, case):
    text, needle = BAD_YAML[case]
    path = tmp_path / "arm.yaml"
    path.write_text(text)
    out_file = tmp_path / "arm.urdf"
    code, out, err = run(capsys, "urdf", str(path), "-o", str(out_file))
    assert_one_line_error(code, out, err, needle)
    assert not out_file.exists()


def test_bad_urdf_is_one_line(capsys, tmp_path):
    path = tmp_path / "bad.urdf"
    path.write_text("<robot name='x'><joint name='j' type='revolute'/></robot>")
    code, out, err = run(capsys, "show", str(path))
    assert_one_line_error(code, out, err, "the robot has no <link>")


def test_urdf_writes_and_refuses_to_overwrite(capsys, tmp_path):
    target = tmp_path / "puma.urdf"
    code, _, _ = run(capsys, "urdf", "puma560", "-o", str(target))
    assert code == 0 and target.read_text() == manip.load("puma560").urdf
    target.write_text("precious")
    code, out, err = run(capsys, "urdf", "puma560", "-o", str(target))
    assert_one_line_error(code, out, err, "exists; use --force")
    assert target.read_text() == "precious"
    code, _, _ = run(capsys, "urdf", "puma560", "-o", str(target), "--force")
    assert code == 0 and target.read_text().startswith("<?xml")
    code, out, err = run(capsys, "urdf", "puma560", "-o", str(tmp_path / "no" / "dir.urdf"))
    assert_one_line_error(code, out, err, "does not exist")


def test_urdf_of_a_urdf_robot_copies_the_file(capsys, tmp_path):
    target = tmp_path / "ur5.urdf"
    code, _, _ = run(capsys, "urdf", "erd:ur5", "-o", str(target))
    assert code == 0 and "shoulder_pan_joint" in target.read_text()


def test_console_script_runs():
    result = subprocess.run(
        [sys.executable, "-m", "manip.cli", "fk", "planar2r", "--q", "0", "0", "--json"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 0, result.stderr
    np.testing.assert_allclose(json.loads(result.stdout)["position"], [0.7, 0, 0], atol=1e-12)


# ---------------------------------------------------------------------- Jacobians, singularities
def test_jacobian_json(capsys):
    code, out, _ = run(capsys, "jacobian", "planar2r", "--q", "30", "60", "--deg", "--json")
    assert code == 0
    data = json.loads(out)
    assert set(data) == {"robot", "frame", "q", "in", "J"} and data["in"] == "aligned"
    robot = manip.load("planar2r")
    J = manip.kinematics.jacobians.jacobian(robot, np.radians([30, 60]))
    np.testing.assert_allclose(data["J"], J, atol=1e-15)
    code, out, _ = run(capsys, "jacobian", "planar2r", "--q", "0.5", "1", "--in", "local", "--json")
    J3 = np.array(json.loads(out)["J"])
    np.testing.assert_allclose(
        J3[:2], [[0.4 * np.sin(1), 0], [0.4 * np.cos(1) + 0.3, 0.3]], atol=1e-15
    )


def test_singularity_json(capsys):
    code, out, _ = run(capsys, "singularity", "puma560", "--q", "qs", "--json")
    assert code == 0
    data = json.loads(out)
    assert {"rank", "sigma_min", "manipulability", "inverse_condition", "kinds"} <= set(data)
    assert data["rank"] == 5 and data["singular"] and data["kinds"] == ["interior", "wrist"]
    code, out, _ = run(capsys, "singularity", "planar2r", "--q", "0", "0")
    assert code == 0 and "SINGULAR" in out and "boundary" in out
    code, out, _ = run(capsys, "singularity", "puma560", "--q", "qn", "--task", "position")
    assert code == 0 and "not singular" in out


def test_singularity_map_png_and_json(capsys, tmp_path):
    png = tmp_path / "map.png"
    code, _, err = run(
        capsys,
        "singularity-map",
        "planar2r",
        "--joints",
        "1",
        "2",
        "--resolution",
        "41",
        "-o",
        str(png),
    )
    assert code == 0 and png.read_bytes()[:4] == b"\x89PNG" and "3 singular curve(s)" in err
    target = tmp_path / "map.json"
    code, _, _ = run(
        capsys,
        "singularity-map",
        "puma560",
        "--joints",
        "2",
        "3",
        "--resolution",
        "31",
        "--fix",
        "qn",
        "-o",
        str(target),
    )
    data = json.loads(target.read_text())
    assert data["task"] == "full" and data["joint_names"] == ["joint2", "joint3"] and data["curves"]
    code, out, err = run(
        capsys, "singularity-map", "puma560", "--joints", "2", "3", "-o", str(target)
    )
    assert_one_line_error(code, out, err, "exists; use --force")


@pytest.mark.parametrize(
    ("argv", "needles"),
    [
        (["jacobian", "puma560", "--q", "0", "0", "0"], ["has 6 joints", "got 3"]),
        (["jacobian", "puma560", "--q", "qn", "--frame", "elbow"], ["unknown frame 'elbow'"]),
        (["jacobian", "puma560", "--q", "qn", "--in", "world"], ["invalid choice: 'world'"]),
        (["singularity", "puma560", "--q", "0", "0", "0", "0", "0", "nan"], ["finite"]),
        (["singularity", "puma560", "--q", "qn", "--task", "xy"], ["invalid choice: 'xy'"]),
        (["singularity-map", "puma560", "--joints", "2", "2", "-o", "m.png"], ["two different"]),
        (["singularity-map", "puma560", "--joints", "2", "9", "-o", "m.png"], ["two different"]),
        (
            ["singularity-map", "puma560", "--joints", "2", "3", "-o", "m.svg"],
            ["must end in .png or .json"],
        ),
        (
            [
                "singularity-map",
                "puma560",
                "--joints",
                "2",
                "3",
                "--resolution",
                "1",
                "-o",
                "m.png",
            ],
            ["at least 3"],
        ),
    ],
)
def test_bad_singularity_input_is_one_line(capsys, tmp_path, monkeypatch, argv, needles):
    monkeypatch.chdir(tmp_path)
    code, out, err = run_catching_exit(capsys, *argv)  # argparse errors exit
    assert_one_line_error(code, out, err, *needles)
    assert not (tmp_path / "m.png").exists()


# ---------------------------------------------------------------------- workspace
def test_workspace_json(capsys):
    code, out, _ = run(
        capsys,
        "workspace",
        "puma560",
        "--samples",
        "200000",
        "--resolution",
        "0.05",
        "--json",
        "--quiet",
    )
    assert code == 0
    data = json.loads(out)
    assert {
        "robot",
        "frame",
        "samples",
        "resolution",
        "volume",
        "hull_volume",
        "max_reach",
        "min_reach",
        "dexterous_volume",
        "seed",
    } <= set(data)
    assert data["samples"] == 200_000 and data["seed"] == 0 and data["frame"] == "tool"
    assert data["max_reach"] == pytest.approx(0.877, abs=3e-3)
    assert 2.0 < data["volume"] <= data["hull_volume"] + data["volume_error"]


def test_workspace_of_a_planar_arm_is_an_area(capsys):
    code, out, _ = run(
        capsys,
        "workspace",
        "planar2r",
        "--samples",
        "100000",
        "--resolution",
        "0.02",
        "--json",
        "--quiet",
    )
    data = json.loads(out)
    assert "area" in data and "volume" not in data
    assert data["area"] == pytest.approx(np.pi * (0.7**2 - 0.1**2), rel=0.02)
    code, out, _ = run(capsys, "workspace", "planar2r", "--samples", "20000", "--quiet")
    assert code == 0 and "reachable area" in out and "m²" in out


@pytest.mark.parametrize(
    ("argv", "needles"),
    [
        (["workspace", "puma560", "--samples", "0"], ["samples"]),
        (["workspace", "puma560", "--resolution", "-1"], ["resolution"]),
        (["workspace", "puma560", "--samples", "many"], ["invalid int value: 'many'"]),
        (["report", "puma560", "--samples", "-5", "-o", "rep"], ["samples must be a positive"]),
    ],
)
def test_bad_workspace_input_is_one_line(capsys, tmp_path, monkeypatch, argv, needles):
    monkeypatch.chdir(tmp_path)
    code, out, err = run_catching_exit(capsys, *argv)  # argparse errors exit
    assert_one_line_error(code, out, err, *needles)
    assert not (tmp_path / "rep").exists()
