"""The workspace and singularity report: files, schema, reproducibility, and a real browser."""

from __future__ import annotations

import json
import re
from dataclasses import replace

import jsonschema
import pytest
from chromium import Chromium, find_chromium

import manip
from manip.cli import main
from manip.errors import InvalidInput, OutputExists
from manip.render.report import SCHEMA_PATH, ReportOptions, build_report, schema, write_report

from .helpers import TINY_REPORT

SMALL = ReportOptions(
    samples=60_000,
    resolution=0.05,
    orientation_bins=16,
    map_resolution=40,
    distribution_samples=4_000,
)


@pytest.fixture(scope="module")
def puma_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("puma_report")
    write_report(manip.load("puma560"), out, SMALL, force=True)
    return out


def test_files_are_written(puma_report):
    assert sorted(p.name for p in puma_report.iterdir()) == [
        "index.html",
        "puma560.urdf",
        "report.json",
        "scene.html",
    ]
    html = (puma_report / "index.html").read_text()
    assert html.startswith("<!DOCTYPE html>")
    # self-contained: every image is a data URI, nothing is fetched from elsewhere
    images = re.findall(r'<img src="([^"]+)"', html)
    assert len(images) >= 8 and all(src.startswith("data:image/png;base64,") for src in images)
    assert not re.search(r'(src|href)="(https?:)?//', html)
    assert 'href="puma560.urdf"' in html
    urdf = (puma_report / "puma560.urdf").read_text()
    assert urdf == manip.load("puma560").urdf


def test_report_json_validates_against_the_shipped_schema(puma_report):
    data = json.loads((puma_report / "report.json").read_text())
    jsonschema.validate(data, schema())
    assert SCHEMA_PATH.exists() and json.loads(SCHEMA_PATH.read_text())["$id"] == "manip-report/1"
    assert data["robot"]["dh"]["convention"] == "modified"
    assert data["settings"]["seed"] == 0 and data["settings"]["samples"] == 60_000
    ws = data["workspace"]
    assert ws["volume"] > 1.0 and ws["max_reach"] == pytest.approx(0.877, abs=2e-3)
    assert {m["joint_names"][0] for m in data["singularity"]["maps"]} == {"joint2", "joint4"}


def test_every_number_shown_is_in_the_json(puma_report):
    data = json.loads((puma_report / "report.json").read_text())
    html = (puma_report / "index.html").read_text()
    ws = data["workspace"]
    assert f"{ws['volume']:.5g}" in html and f"{ws['hull_volume']:.5g}" in html
    assert f"{ws['max_reach']:.4f}" in html
    for c in data["configurations"]:
        assert f"{c['position'][0]:.4f}" in html


def test_same_options_same_bytes(tmp_path):
    robot = manip.load("planar2r")
    options = replace(TINY_REPORT, seed=7)
    a, b = tmp_path / "a", tmp_path / "b"
    write_report(robot, a, options)
    write_report(manip.load("planar2r"), b, options)
    assert (a / "report.json").read_bytes() == (b / "report.json").read_bytes()
    other = build_report(
        robot,
        replace(TINY_REPORT, seed=8),
    )
    assert other.json_text() != (a / "report.json").read_text()
    data = json.loads((a / "report.json").read_text())
    jsonschema.validate(data, schema())
    assert data["workspace"]["planar"] and data["workspace"]["area"] > 1.3


def test_refuses_a_non_empty_folder(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    with pytest.raises(OutputExists, match="not empty; use --force"):
        write_report(manip.load("planar2r"), tmp_path, SMALL)
    assert (tmp_path / "notes.txt").read_text() == "mine"
    assert not (tmp_path / "index.html").exists()
    target = tmp_path / "file"
    target.write_text("x")
    with pytest.raises(OutputExists, match="not a folder"):
        write_report(manip.load("planar2r"), target, SMALL)


def test_bad_options():
    with pytest.raises(InvalidInput, match="samples must be a positive integer"):
        ReportOptions(samples=0)
    with pytest.raises(InvalidInput, match="resolution"):
        ReportOptions(resolution=-1.0)


def test_cli_report(tmp_path, capsys):
    out = tmp_path / "rep"
    code = main(
        [
            "report",
            "planar2r",
            "--samples",
            "20000",
            "--resolution",
            "0.02",
            "--orientation-bins",
            "8",
            "--map-resolution",
            "30",
            "-o",
            str(out),
            "--quiet",
        ]
    )
    assert code == 0 and (out / "index.html").exists()
    capsys.readouterr()
    code = main(["report", "planar2r", "--samples", "20000", "-o", str(out), "--quiet"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "not empty; use --force" in err[0]


def test_report_renders_in_chromium(puma_report):
    executable = find_chromium()
    if executable is None:
        pytest.skip("Chromium not found (apt install chromium): the report was not opened")
    with Chromium(executable) as browser:
        page = browser.open(
            puma_report / "index.html",
            evaluate={
                "images": "[...document.images].map(i => i.complete && i.naturalWidth > 0)",
                "sections": "[...document.querySelectorAll('section h2')].map(h => h.textContent)",
                "height": "document.body.scrollHeight",
            },
        )
    assert page.errors == []
    assert len(page.values["images"]) >= 8 and all(page.values["images"])
    assert "Singularities" in page.values["sections"] and page.values["height"] > 3000
    assert [u for u in page.requests if not u.startswith(("file:", "data:"))] == []
    assert page.screenshot[:4] == b"\x89PNG" and len(page.screenshot) > 100_000
