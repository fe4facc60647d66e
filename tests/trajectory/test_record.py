"""Trajectory records (torques, JSON, CSV, PNG) and the ``manip traj`` command."""

from __future__ import annotations

import csv
import io
import json
import time

import numpy as np
import pinocchio as pin
import pytest
from command_line import assert_one_line_error, run
from refusals import refused

import manip
from manip import trajectory as tr
from manip.errors import InvalidInput
from manip.io import write_trajectory
from manip.safety import resource_limits


def test_record_holds_samples_and_pinocchio_torques(puma):
    q0, q1 = np.zeros(6), puma.configuration("ready")
    traj = tr.quintic(q0, q1, 2.0)
    record = tr.trajectory_record(puma, traj, n=51)
    assert record.t.shape == (51,) and record.q.shape == (51, 6)
    assert record.duration == pytest.approx(2.0, abs=1e-15)
    np.testing.assert_allclose(record.q[0], q0, atol=1e-12)
    np.testing.assert_allclose(record.q[-1], q1, atol=1e-12)
    data = pin.Data(puma.model)
    for k in (0, 17, 50):
        tau = pin.rnea(puma.model, data, record.q[k], record.qd[k], record.qdd[k])
        np.testing.assert_allclose(record.tau[k], tau, atol=1e-10)
    d = record.to_dict()
    assert {"robot", "method", "duration", "t", "q", "qd", "qdd", "tau"} <= set(d)
    assert d["method"] == "quintic" and d["robot"] == "puma560"
    assert d["limit_check"]["ok"] in (True, False)


def test_json_round_trip_and_csv_columns(puma, tmp_path):
    traj = tr.cubic(np.zeros(6), puma.configuration("ready"), 1.5)
    record = tr.trajectory_record(puma, traj, n=31)
    path = write_trajectory(record, tmp_path / "a.json")
    back = tr.record_from_dict(json.loads(path.read_text()))
    np.testing.assert_array_equal(back.q, record.q)
    np.testing.assert_array_equal(back.tau, record.tau)
    np.testing.assert_array_equal(back.limits.effort, record.limits.effort)
    text = write_trajectory(record, tmp_path / "a.csv").read_text()
    rows = list(csv.reader(io.StringIO(text)))
    assert rows[0][0] == "t" and len(rows[0]) == 1 + 4 * 6
    assert rows[0][1] == f"q[{puma.joint_names[0]}]"
    assert len(rows) == 32
    np.testing.assert_allclose(np.array(rows[1:], dtype=float)[:, 1:7], record.q, rtol=0, atol=0)


def test_png_is_written(puma, tmp_path):
    record = tr.trajectory_record(puma, tr.min_jerk(np.zeros(6), np.ones(6), 1.0), n=41)
    data = write_trajectory(record, tmp_path / "a.png").read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000


def test_bad_suffix_and_bad_json():
    with pytest.raises(InvalidInput, match="must end in"):
        record = tr.TrajectoryRecord(
            "x",
            "m",
            ["j"],
            [False],
            np.zeros(2),
            np.zeros((2, 1)),
            np.zeros((2, 1)),
            np.zeros((2, 1)),
            np.zeros((2, 1)),
            tr.Limits.unlimited(1),
        )
        write_trajectory(record, "a.txt")
    with pytest.raises(InvalidInput, match="lacks"):
        tr.record_from_dict({"robot": "x"})
    with pytest.raises(InvalidInput, match="rows of q"):
        tr.record_from_dict({"robot": "x", "t": [0, 1], "q": [[0.0]]})


def test_payload_raises_the_torques(puma):
    from manip.dynamics import Payload

    traj = tr.quintic(np.zeros(6), puma.configuration("ready"), 2.0)
    bare = tr.trajectory_record(puma, traj, n=11)
    loaded = tr.trajectory_record(puma, traj, n=11, payload=Payload(mass=2.0))
    # at rest at t = 0 the extra shoulder torque is the payload's weight times its lever arm
    assert np.max(np.abs(loaded.tau[0] - bare.tau[0])) > 1.0


# ---------------------------------------------------------------------- CLI
@pytest.mark.parametrize("method", ["cubic", "quintic", "min-jerk", "spline", "lspb"])
def test_traj_json_joint_space(capsys, tmp_path, method):
    out = tmp_path / "t.json"
    code, text, err = run(
        capsys,
        "traj",
        "puma560",
        "--from",
        "0",
        "0",
        "0",
        "0",
        "0",
        "0",
        "--via",
        "20",
        "-30",
        "10",
        "0",
        "30",
        "0",
        "--to",
        "40",
        "-60",
        "30",
        "10",
        "45",
        "20",
        "--deg",
        "--method",
        method,
        "--vmax",
        "60",
        "--amax",
        "120",
        "-o",
        out,
    )
    assert code == 0, err
    data = json.loads(out.read_text())
    assert {"robot", "method", "duration", "t", "q", "qd", "qdd", "tau"} <= set(data)
    q = np.array(data["q"])
    np.testing.assert_allclose(q[0], 0.0, atol=1e-12)
    np.testing.assert_allclose(q[-1], np.radians([40, -60, 30, 10, 45, 20]), atol=1e-12)
    assert np.max(np.abs(data["qd"])) <= np.radians(60) * (1 + 1e-9)
    assert np.max(np.abs(data["qdd"])) <= np.radians(120) * (1 + 1e-6)
    assert "trajectory" in text


def test_traj_optimal_within_limits(capsys, tmp_path):
    out = tmp_path / "t.json"
    code, _, err = run(
        capsys,
        "traj",
        "puma560",
        "--from",
        "zero",
        "--to",
        "ready",
        "--method",
        "optimal",
        "--vmax",
        "1.0",
        "--amax",
        "2.0",
        "-o",
        out,
    )
    assert code == 0, err
    data = json.loads(out.read_text())
    assert data["method"].startswith("optimal") or "optimization" in data
    assert np.max(np.abs(data["qd"])) <= 1.0 * (1 + 1e-6)
    # no trajectory under these limits is faster than the slowest joint's bang-bang LSPB
    dq = np.max(np.abs(manip.load("puma560").configuration("ready")))
    t_min = tr.blends.lspb_min_time(dq, 1.0, 2.0)
    assert data["duration"] >= t_min * (1 - 1e-6)


def test_traj_line_csv(capsys, tmp_path):
    out = tmp_path / "line.csv"
    robot = manip.load("puma560")
    from manip.kinematics import fk
    from manip.spatial import matrix_to_rpy

    q0 = np.radians([10.0, -40.0, -50.0, 20.0, 45.0, 10.0])  # away from the wrist singularity
    T = fk(robot, q0)
    rpy = matrix_to_rpy(T[:3, :3])
    start = [*T[:3, 3], *rpy]
    goal = [T[0, 3] + 0.05, T[1, 3] - 0.03, T[2, 3] + 0.02, *rpy]
    code, text, err = run(
        capsys,
        "traj",
        "puma560",
        "--line",
        "--from-pose",
        *start,
        "--to-pose",
        *goal,
        "--q0",
        *q0,
        "--speed",
        "0.2",
        "-o",
        out,
    )
    assert code == 0, err
    rows = np.array(list(csv.reader(io.StringIO(out.read_text())))[1:], dtype=float)
    q = rows[:, 1:7]
    p = np.array([fk(robot, qk)[:3, 3] for qk in q[:: max(1, len(q) // 40)]])
    a, b = np.array(start[:3]), np.array(goal[:3])
    d = b - a
    off = (p - a) - np.outer((p - a) @ d / (d @ d), d)
    assert np.max(np.linalg.norm(off, axis=1)) < 1e-8


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["--from", "zero", "--to", "ready", "-o", "{out}.txt"], "must end in"),
        (["--from", "zero", "-o", "{out}.json"], "--to"),
        (["--from", "0", "0", "--to", "ready", "-o", "{out}.json"], "--from"),
        (["--from", "zero", "--to", "ready", "--vmax", "1", "2", "-o", "{out}.json"], "--vmax"),
        (["--from", "zero", "--to", "ready", "--duration", "-1", "-o", "{out}.json"], "duration"),
        (["--from", "zero", "--to", "ready", "--method", "lspb", "-o", "{out}.json"], "amax"),
        (["--line", "--from-pose", "0", "0", "0", "0", "0", "0", "-o", "{out}.json"], "to-pose"),
        (["--from", "zero", "--to", "ready", "--method", "cubic", "-o", "{out}.json"], "--duration"),
        (["--from", "zero", "--to", "ready", "--method", "optimal", "-o", "{out}.json"], "--vmax"),
    ],
)
def test_traj_bad_input_is_one_line(capsys, tmp_path, argv, needle):
    out = str(tmp_path / "t")
    argv = [a.replace("{out}", out) for a in argv]
    code, stdout, err = run(capsys, "traj", "puma560", *argv)
    assert_one_line_error(code, stdout, err, needle)
    assert not list(tmp_path.iterdir())


def test_traj_refuses_to_overwrite(capsys, tmp_path):
    out = tmp_path / "t.json"
    out.write_text("keep")
    code, _, err = run(capsys, "traj", "puma560", "--from", "zero", "--to", "ready",
                       "--duration", "1", "-o", out)
    assert code == 2 and "--force" in err
    assert out.read_text() == "keep"


def test_traj_named_start_with_degrees(capsys, tmp_path):
    out = tmp_path / "t.json"
    code, _, err = run(capsys, "traj", "puma560", "--from", "zero", "--to", "10", "-20", "30",
                       "0", "15", "0", "--deg", "--duration", "2", "-o", out)
    assert code == 0, err
    q = np.array(json.loads(out.read_text())["q"])
    np.testing.assert_allclose(q[-1], np.radians([10, -20, 30, 0, 15, 0]), atol=1e-12)


def test_traj_line_out_of_reach_exits_1_with_the_problem(capsys, tmp_path):
    out = tmp_path / "far.json"
    code, _, err = run(capsys, "traj", "puma560", "--line", "--from-pose", "0.45", "0.25",
                       "-0.05", "180", "0", "0", "--to-pose", "2", "0", "0", "180", "0", "0",
                       "--deg", "--q0", "10", "-40", "-50", "20", "45", "10", "-o", out)
    assert code == 1
    assert "unreachable" in err and "Traceback" not in err
    data = json.loads(out.read_text())
    assert data["cartesian"]["success"] is False and data["cartesian"]["complete"] is False


# ---------------------------------------------------------------------- resource limits


def test_long_or_dense_records_are_refused_before_sampling(puma):
    long = tr.quintic(np.zeros(6), puma.configuration("ready"), 1e12)
    refused(lambda: tr.trajectory_record(puma, long), "100,000,000,000,001 trajectory samples")
    short = tr.quintic(np.zeros(6), puma.configuration("ready"), 2.0)
    refused(lambda: tr.trajectory_record(puma, short, dt=1e-12), "trajectory samples")
    refused(lambda: tr.trajectory_record(puma, short, n=10**12), "trajectory samples")
    with resource_limits(memory="8M"):
        refused(lambda: tr.trajectory_record(puma, short, n=100_000), "of memory")
    record = tr.trajectory_record(puma, short, n=2001)  # a normal record still works
    with resource_limits(memory="1M"):
        refused(record.json_text, "the JSON of a trajectory record of 2,001 samples")
        refused(record.csv_text, "the CSV of a trajectory record")
    with pytest.raises(InvalidInput, match="trajectory must be a Trajectory"):
        tr.trajectory_record(puma, "cubic")


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["--duration", "1e12"], "trajectory samples for a 1e+12 s trajectory asked for"),
        (["--vmax", "1e-9"], "over the limit of"),
        (["--vmax", "1e-300"], "more than 1e+15 s"),
        (["--method", "lspb", "--amax", "1e-300"], "more than 1e+15 s"),
    ],
)
def test_cli_refuses_long_trajectories_in_one_line(capsys, tmp_path, argv, needle):
    out = tmp_path / "t.json"
    start = time.perf_counter()
    code, stdout, err = run(
        capsys, "traj", "puma560", "--from", "zero", "--to", "ready", *argv, "-o", out
    )
    assert time.perf_counter() - start < 5.0
    assert_one_line_error(code, stdout, err, needle)
    assert not out.exists()


def _line(puma):
    from manip.kinematics import fk

    q0 = np.radians([10.0, -40.0, -50.0, 20.0, 45.0, 10.0])
    T1 = fk(puma, q0)
    T1[:3, 3] += [0.03, -0.02, 0.01]
    return q0, T1


def test_records_carry_no_timings_unless_asked(puma):
    q0, T1 = _line(puma)

    def record(timings):
        line = tr.line_trajectory(puma, q0, T1, step=0.005)
        extra = {"cartesian": line.to_dict(timings=timings)}
        return tr.trajectory_record(puma, line.trajectory, n=101, extra=extra, timings=timings)

    first, again = record(False), record(False)
    assert first.json_text() == again.json_text()  # identical inputs, identical bytes
    data = first.to_dict()
    assert "timings" not in data and "ik_time_s" not in data["cartesian"]
    timed = record(True).to_dict()
    assert set(timed["timings"]) == {"cartesian", "record_s"}
    assert set(timed["timings"]["cartesian"]) == {"ik_time_s", "elapsed_s"}
    assert "timings" not in timed["cartesian"]  # moved into the one "timings" field
    json.dumps(timed, allow_nan=False)


def test_optimisation_and_timing_results_carry_no_timings_unless_asked(puma):
    limits = tr.Limits.from_robot(puma, velocity=1.0, acceleration=2.0)
    waypoints = np.array([np.zeros(6), puma.configuration("ready")])
    opt = tr.optimize_spline(puma, waypoints, limits)
    assert not {"compute_time", "build_time", "solve_time", "cold"} & set(opt.to_dict())
    assert set(opt.to_dict(timings=True)["timings"]) == {
        "compute_time", "build_time", "solve_time", "cold"
    }
    topp = tr.time_optimal_through(waypoints, limits)
    assert "compute_time" not in topp.to_dict()
    assert topp.to_dict(timings=True)["timings"]["compute_time"] == topp.compute_time


def test_cli_traj_gives_the_same_bytes_twice(capsys, tmp_path):
    q0, T1 = _line(manip.load("puma560"))
    from manip.kinematics import fk
    from manip.spatial import matrix_to_rpy

    start = [*fk(manip.load("puma560"), q0)[:3, 3], *matrix_to_rpy(T1[:3, :3])]
    goal = [*T1[:3, 3], *matrix_to_rpy(T1[:3, :3])]
    runs = {
        "joint": ["--from", "zero", "--to", "ready", "--duration", "2"],
        "optimal": ["--from", "zero", "--to", "ready", "--method", "optimal", "--vmax", "1",
                    "--amax", "2"],
        "line": ["--line", "--from-pose", *start, "--to-pose", *goal, "--q0", *q0],
    }
    for name, argv in runs.items():
        texts = []
        for k in range(2):
            out = tmp_path / f"{name}{k}.json"
            code, _, err = run(capsys, "traj", "puma560", *argv, "-o", out)
            assert code in (0, 1), err
            texts.append(out.read_bytes())
        assert texts[0] == texts[1], name
        data = json.loads(texts[0])
        assert "timings" not in data
        for key in ("cartesian", "optimization"):
            assert not {"ik_time_s", "elapsed_s", "compute_time"} & set(data.get(key, {}))
