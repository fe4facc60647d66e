"""Workspace sampling: analytic areas and volumes, dexterity, filters, memory, slices, errors.

Accuracy statements tested here. The volume estimate counts boundary cells half
(``(occupied − ½ boundary) × cell``); its discretisation error is first order in the resolution r
with a small constant: measured ≈ 0.15 × perimeter × r for the planar arms and ≈ 0.07 × surface ×
r for the shell (the plain count of occupied cells is off by ≈ 0.75 × surface × r). The stated
tolerances are 0.25 × perimeter × r (areas) and 0.15 × surface × r (volumes), with enough
samples that undersampling is smaller; each case is also checked at a finer resolution with more
samples, where the error must be smaller.
"""

from __future__ import annotations

import dataclasses
import json
import math
import time
import tracemalloc

import numpy as np
import pinocchio as pin
import pytest

import manip
from manip.description import catalog
from manip.description.dh import tool_from_xyz_rpy
from manip.errors import InvalidInput, ResourceLimitExceeded
from manip.model.collision import robot_world
from manip.safety import resource_limits
from manip.singularity import batch_measures
from manip.workspace import (
    WorkspaceOptions,
    chunk_bytes,
    compute_workspace,
    grid_cells,
    joint_limit_margin,
    joint_space,
    manipulability,
    memory_estimate,
    orientation_bins,
    reach_bound,
    sample_configurations,
    sphere_bins,
)
from manip.workspace.sampling import chunk_sizes
from workspace.arms import L1, L2, quarter_area, quarter_arm, spherical_rrp

QUIET = {"progress": False}


# ---------------------------------------------------------------------- analytic answers
def test_planar2r_annulus_area(planar2r):
    exact = math.pi * ((L1 + L2) ** 2 - (L1 - L2) ** 2)
    perimeter = 2 * math.pi * ((L1 + L2) + (L1 - L2))
    errors = []
    for samples, r in [(50_000, 0.02), (800_000, 0.005)]:
        w = compute_workspace(planar2r, samples=samples, resolution=r, **QUIET)
        assert w.planar and w.volume is None and w.hull_volume is None
        error = abs(w.area - exact)
        assert error <= 0.25 * perimeter * r, (samples, r, w.area, exact)
        errors.append(error)
        assert w.min_reach == pytest.approx(L1 - L2, abs=1e-3)
        assert w.max_reach == pytest.approx(L1 + L2, abs=1e-4)
        assert w.hull_area == pytest.approx(math.pi * (L1 + L2) ** 2, rel=0.01)
    assert errors[1] < errors[0] / 2
    # The plain count of occupied pixels overestimates by about half the boundary.
    assert w.volume_occupied > w.area


def test_planar_arm_with_a_limited_joint():
    robot = quarter_arm()
    exact = quarter_area()
    assert exact == pytest.approx(0.655132, abs=1e-6)
    # Perimeter bound: the two arcs plus two circles of radius l2.
    perimeter = (math.pi / 2) * ((L1 + L2) + (L1 - L2)) + 2 * (2 * math.pi * L2)
    errors = []
    for samples, r in [(50_000, 0.02), (400_000, 0.005)]:
        w = compute_workspace(robot, samples=samples, resolution=r, **QUIET)
        error = abs(w.area - exact)
        assert error <= 0.25 * perimeter * r, (samples, r, w.area, exact)
        errors.append(error)
    assert errors[1] < errors[0]
    assert w.extents["y_min"] >= -L2 - 1e-9  # θ1 ≥ 0 keeps the elbow in the first quadrant


def test_spherical_rrp_shell_volume():
    r1, r2 = 0.3, 0.6
    robot = spherical_rrp(r1, r2)
    exact = 4 / 3 * math.pi * (r2**3 - r1**3)
    surface = 4 * math.pi * (r1**2 + r2**2)
    errors = []
    for samples, r in [(300_000, 0.04), (2_400_000, 0.02)]:
        w = compute_workspace(robot, samples=samples, resolution=r, manipulability=False, **QUIET)
        assert not w.planar and w.area is None
        error = abs(w.volume - exact)
        assert error <= 0.15 * surface * r, (samples, r, w.volume, exact)
        errors.append(error)
        assert w.min_reach == pytest.approx(r1, abs=1e-4)
        assert w.max_reach == pytest.approx(r2, abs=1e-4)
        assert w.hull_volume == pytest.approx(4 / 3 * math.pi * r2**3, rel=0.03)
        assert w.extents["height_range"] == pytest.approx(2 * r2, abs=1e-3)
    assert errors[1] < errors[0]
    # The reach is exactly the stroke d3.
    q = np.array([0.7, -1.2, 0.45])
    assert np.linalg.norm(manip.fk(robot, q)[:3, 3]) == pytest.approx(0.45, abs=1e-12)


# ---------------------------------------------------------------------- sampling
def test_sample_configurations_inside_limits_and_chunk_independent(puma):
    chunks = list(sample_configurations(puma, 10_000, seed=3, chunk=3_000))
    assert [c.shape for c in chunks] == [(3000, 6)] * 3 + [(1000, 6)]
    Q = np.vstack(chunks)
    assert np.all(Q >= puma.lower) and np.all(Q <= puma.upper)
    again = np.vstack(list(sample_configurations(puma, 10_000, seed=3, chunk=7_777)))
    assert np.array_equal(Q, again)
    other = np.vstack(list(sample_configurations(puma, 10_000, seed=4)))
    assert not np.array_equal(Q, other)
    for sampler in ("sobol", "halton"):
        S = np.vstack(list(sample_configurations(puma, 2_000, sampler=sampler, chunk=500)))
        assert np.all(S >= puma.lower) and np.all(S <= puma.upper)
        assert np.array_equal(
            S, np.vstack(list(sample_configurations(puma, 2_000, sampler=sampler)))
        )


URDF = """<robot name="wheel">
  <link name="base"/><link name="l1"/><link name="l2"/>
  <joint name="spin" type="continuous"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/></joint>
  <joint name="slide" type="prismatic"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.2 0 0"/><axis xyz="1 0 0"/><limit lower="0.1" upper="0.3" effort="1" velocity="1"/></joint>
</robot>"""


def test_continuous_joints_are_sampled_as_cos_sin(tmp_path):
    path = tmp_path / "wheel.urdf"
    path.write_text(URDF)
    robot = manip.from_urdf(path, tool_frame="l2")
    assert robot.nq == 3 and robot.nv == 2
    Q = next(sample_configurations(robot, 1000, seed=1))
    assert Q.shape == (1000, 3)
    assert np.allclose(Q[:, 0] ** 2 + Q[:, 1] ** 2, 1.0)
    assert np.all((Q[:, 2] >= 0.1) & (Q[:, 2] <= 0.3))
    # The tip covers the annulus 0.3 … 0.5 m in the plane (the slide adds to 0.2 m).
    w = compute_workspace(robot, samples=200_000, resolution=0.01, **QUIET)
    assert w.planar
    assert w.area == pytest.approx(math.pi * (0.5**2 - 0.3**2), rel=0.03)
    assert w.min_reach == pytest.approx(0.3, abs=1e-3)


def test_multi_coordinate_joints_are_refused(tmp_path):
    text = URDF.replace('type="continuous"', 'type="planar"')
    path = tmp_path / "planar.urdf"
    path.write_text(text)
    robot = manip.from_urdf(path, tool_frame="l2")
    with pytest.raises(InvalidInput, match="cannot be sampled"):
        next(sample_configurations(robot, 10))


def test_joint_limit_margin():
    robot = manip.load("planar2r")
    space = joint_space(robot)
    Q = np.array([[0.0, 0.0], [math.pi, 0.0], [math.pi / 2, -math.pi / 2], [0.0, -math.pi]])
    assert joint_limit_margin(space, Q) == pytest.approx([1.0, 0.0, 0.5, 0.0])


def test_joint_space_is_cached_in_its_slot():
    robot = manip.load("planar2r")
    space = joint_space(robot)
    assert joint_space(robot) is space
    assert robot.cache.slots()["workspace.joint_space"] == 1


# ---------------------------------------------------------------------- repeatability
def test_same_seed_same_numbers_different_seed_different(planar2r):
    opts = WorkspaceOptions(samples=60_000, resolution=0.02, seed=7, progress=False)
    a = compute_workspace(planar2r, opts)
    b = compute_workspace(planar2r, opts)
    c = compute_workspace(planar2r, opts, chunk=5_000)  # the stream ignores the chunking
    assert a.to_dict() == b.to_dict()
    chunked = c.to_dict()
    assert chunked["settings"].pop("chunk") == 5_000
    a_dict = a.to_dict()
    a_dict["settings"].pop("chunk")
    assert chunked == a_dict
    assert np.array_equal(a.counts, c.counts)
    assert np.array_equal(a.manipulability_mean, c.manipulability_mean, equal_nan=True)
    d = compute_workspace(planar2r, opts, seed=8)
    assert d.to_dict()["seed"] == 8
    assert not np.array_equal(a.counts, d.counts)
    assert a.to_dict()["summary"] != d.to_dict()["summary"]  # (the areas may agree: full cover)
    json.dumps(a.to_dict(arrays=True), allow_nan=False)


def test_sobol_sampler(planar2r):
    exact = math.pi * ((L1 + L2) ** 2 - (L1 - L2) ** 2)
    s = compute_workspace(planar2r, samples=65_536, resolution=0.01, sampler="sobol", **QUIET)
    u = compute_workspace(planar2r, samples=65_536, resolution=0.01, **QUIET)
    assert s.settings["sampler"] == "sobol"
    assert not np.array_equal(s.counts, u.counts)
    # Low discrepancy leaves fewer holes: at the same count Sobol is at least as close.
    assert abs(s.area - exact) <= abs(u.area - exact)
    again = compute_workspace(planar2r, samples=65_536, resolution=0.01, sampler="sobol", **QUIET)
    assert again.to_dict() == s.to_dict()


# ---------------------------------------------------------------------- result contents
def test_result_fields_convergence_and_histogram(puma):
    w = compute_workspace(puma, samples=160_000, resolution=0.05, **QUIET)
    d = w.to_dict()
    for key in (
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
    ):
        assert key in d
    assert d["robot"] == "puma560" and d["frame"] == "tool" and d["samples"] == 160_000
    assert d["dexterous_volume"] is None and d["task"] == "full"
    assert 0 < w.volume < w.hull_volume
    assert (
        w.min_reach
        < w.max_reach
        <= catalog.PUMA560_A2
        + math.hypot(catalog.PUMA560_D4, catalog.PUMA560_A3)
        + catalog.PUMA560_D3
    )
    conv = w.convergence
    assert [r.samples for r in conv.by_samples] == [10_000, 20_000, 40_000, 80_000, 160_000]
    assert [r.resolution for r in conv.by_resolution] == [0.1, 0.05, 0.025]
    assert conv.by_samples[-1].volume == pytest.approx(w.volume)
    assert conv.samples_change == pytest.approx((w.volume - conv.by_samples[-2].volume) / w.volume)
    counts, edges = w.histogram
    assert counts.sum() == w.samples_kept and np.all(np.diff(edges) > 0)
    assert w.counts.sum() == w.samples_kept == w.samples
    occ = w.occupied
    assert np.all(np.isfinite(w.manipulability_mean[occ]))
    assert np.all(np.isnan(w.manipulability_mean[~occ]))
    assert np.all(w.manipulability_max[occ] >= w.manipulability_mean[occ] - 1e-15)
    assert np.all((w.margin[occ] >= 0) & (w.margin[occ] <= 1))
    assert w.points.shape == (100_000, 3) and w.point_q.shape == (100_000, 6)
    assert np.allclose(manip.fk_batch(puma, w.point_q[:50])[:, :3, 3], w.points[:50])
    assert w.boundary_voxels < w.occupied_voxels


def test_manipulability_matches_the_svd():
    rng = np.random.default_rng(0)
    for name, task in [
        ("puma560", "full"),
        ("erd:panda", "full"),
        ("planar3r", "planar"),
        ("rpr", "position"),
    ]:
        robot = manip.load(name)
        Q = rng.uniform(robot.lower, robot.upper, size=(500, robot.nq))
        from manip.kinematics.jacobians import TASK_ROWS, poses_and_jacobians

        _, J = poses_and_jacobians(robot, Q)
        w = manipulability(J[:, list(TASK_ROWS[task])])
        ref = batch_measures(robot, Q, task=task)["manipulability"]
        assert np.allclose(w, ref, rtol=1e-9, atol=1e-12), name


# ---------------------------------------------------------------------- filters
def test_min_manipulability_drops_near_singular_samples(planar2r):
    # w = l1 l2 |sin θ2|; keeping w ≥ l1 l2 / 2 keeps |θ2| ∈ [30°, 150°]: two thirds.
    w = compute_workspace(
        planar2r, samples=120_000, resolution=0.02, min_manipulability=L1 * L2 / 2, **QUIET
    )
    assert w.samples_kept / w.samples == pytest.approx(2 / 3, abs=0.01)
    assert w.rejected["min_manipulability"] == w.samples - w.samples_kept
    assert w.counts.sum() == w.samples_kept
    c = math.cos(math.radians(30))
    assert w.min_reach == pytest.approx(math.sqrt(L1**2 + L2**2 - 2 * L1 * L2 * c), abs=1e-3)
    assert w.max_reach == pytest.approx(math.sqrt(L1**2 + L2**2 + 2 * L1 * L2 * c), abs=1e-3)
    assert w.histogram[0].sum() == w.samples_kept


def test_self_collision_filter(puma):
    # Within Unimation's stops the PUMA's generated geometry never touches itself (the stops cut
    # out the colliding sectors and the 0.15 m shoulder offset keeps the wrist off the base).
    inside = compute_workspace(
        puma, samples=20_000, resolution=0.05, self_collision=True, manipulability=False, **QUIET
    )
    assert inside.rejected["self_collision"] == 0
    # With the stops removed and a 0.25 m tool: past Unimation's ±100° wrist stop the tool folds
    # back into the wrist's roll link and the forearm (that is what the stop is for), and within
    # all the stops it only rarely reaches the arm.
    table = catalog.puma560().table
    links = tuple(dataclasses.replace(k, lower=-math.pi, upper=math.pi) for k in table.links)
    wide = manip.load(
        dataclasses.replace(
            table, links=links, tool=tool_from_xyz_rpy([0, 0, 0.25]), name="puma560_wide"
        )
    )
    n = 20_000
    w = compute_workspace(
        wide, samples=n, resolution=0.05, self_collision=True, seed=2, manipulability=False, **QUIET
    )
    dropped = w.rejected["self_collision"]
    assert 0.3 * n < dropped < 0.6 * n
    assert w.samples_kept == n - dropped == w.counts.sum()
    # Same answer as Pinocchio's one-configuration call in a loop over the same draws.
    Q = np.vstack(list(sample_configurations(wide, n, seed=2)))
    data, geom = wide.model.createData(), pin.GeometryData(wide.collision_model)
    hits = np.array(
        [pin.computeCollisions(wide.model, data, wide.collision_model, geom, q, True) for q in Q]
    )
    assert hits.sum() == dropped
    assert robot_world(wide).collision_free(Q)[1] == dropped  # the one collision world's answer
    assert hits[np.abs(Q[:, 4]) > math.radians(110)].mean() > 0.99
    lower, upper = np.array(table.lower), np.array(table.upper)
    within = np.all(  # inside Unimation's stops (modulo a turn)
        np.any(
            [(Q + k >= lower) & (Q + k <= upper) for k in (-2 * math.pi, 0, 2 * math.pi)], axis=0
        ),
        axis=1,
    )
    assert 0.15 * n < within.sum() and hits[within].mean() < 0.02


# ---------------------------------------------------------------------- dexterity
def test_orientation_bins_have_equal_measure():
    for n in (1, 7, 100, 400):
        bins = sphere_bins(n)
        assert bins.counts.sum() == n
        area = 2 * math.pi * (bins.z_edges[:-1] - bins.z_edges[1:]) / bins.counts
        assert np.allclose(area, 4 * math.pi / n)
    rng = np.random.default_rng(0)
    v = rng.normal(size=(400_000, 3))
    counts = np.bincount(sphere_bins(100).index(v), minlength=100)
    assert counts.max() / counts.mean() < 1.08 and counts.min() / counts.mean() > 0.92
    from scipy.spatial.transform import Rotation

    so3 = orientation_bins(100, "so3")
    assert so3.n == 100 and so3.roll * so3.sphere.n == 100
    R = Rotation.random(400_000, random_state=1).as_matrix()
    counts = np.bincount(so3.index(R), minlength=100)
    assert counts.max() / counts.mean() < 1.08 and counts.min() / counts.mean() > 0.92
    assert orientation_bins(97, "so3").n > 0  # a prime: close to, not exactly, 97
    assert orientation_bins(12, planar=True).mode == "planar"


def test_planar3r_reachability_index():
    """Link lengths 0.4, 0.3, 0.15: orientation φ is reachable at p when the wrist p − L3 u(φ)
    lies in the 2R annulus [0.1, 0.7]. Every φ: |p| + L3 ≤ 0.7 and ||p| − L3| ≥ 0.1, so the
    dexterous workspace is |p| ≤ 0.05 or 0.25 ≤ |p| ≤ 0.55. Beyond |p| ≈ 0.586 the unreachable
    arc is wider than 90°, so it contains a whole 45° bin."""
    r = 0.03
    robot = manip.load("planar3r")
    w = compute_workspace(
        robot, samples=500_000, resolution=r, orientation_bins=8, manipulability=False, **QUIET
    )
    assert w.orientation_bins == 8 and w.planar
    centres = w.voxel_centres(np.ones(w.grid.shape, dtype=bool)).reshape(*w.grid.shape, 2)
    rho = np.linalg.norm(centres, axis=-1)
    half_diagonal = r / math.sqrt(2)
    ring = (rho - half_diagonal >= 0.25) & (rho + half_diagonal <= 0.55)
    outer = (rho - half_diagonal >= 0.62) & w.occupied
    assert ring.sum() > 500 and outer.sum() > 500
    assert np.all(w.reachability[ring] == 1.0)
    assert np.all(w.reachability[outer] < 1.0)
    assert np.all(w.dexterous[ring]) and not np.any(w.dexterous[outer])
    # The dexterous area converges to the analytic one from above as the bins get finer.
    exact = math.pi * (0.55**2 - 0.25**2 + 0.05**2)
    fine = compute_workspace(
        robot,
        samples=1_000_000,
        resolution=r,
        orientation_bins=32,
        manipulability=False,
        **QUIET,
    )
    assert exact < fine.dexterous_area < w.dexterous_area
    assert fine.dexterous_area == pytest.approx(exact, rel=0.1)


def test_approach_reachability_on_a_spatial_arm(puma):
    w = compute_workspace(
        puma,
        samples=200_000,
        resolution=0.1,
        orientation_bins=20,
        manipulability=False,
        convergence=False,
        **QUIET,
    )
    occ = w.occupied
    assert np.all((w.reachability[occ] > 0) & (w.reachability[occ] <= 1))
    assert w.dexterous_volume is not None and 0 <= w.dexterous_volume <= w.volume_occupied
    assert w.to_dict()["orientation"].startswith("20 equal-area")


# ---------------------------------------------------------------------- memory and slices
def test_memory_stays_bounded(puma):
    n = 2_000_000
    stored = n * (puma.nq + 3) * 8  # the configurations and positions alone
    tracemalloc.start()
    try:
        w = compute_workspace(puma, samples=n, resolution=0.05, keep_points=1000, **QUIET)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert w.samples == n
    assert peak < 0.25 * stored, f"peak {peak / 2**20:.1f} MiB"


def test_cross_sections(puma, planar2r):
    w = compute_workspace(
        puma, samples=100_000, resolution=0.05, orientation_bins=10, convergence=False, **QUIET
    )
    nx, ny, nz = w.grid.shape
    image, extent = w.cross_section("z", 0.0)
    assert image.shape == (ny, nx)
    assert extent[0] == pytest.approx(w.grid.origin[0])
    assert extent[1] == pytest.approx(w.grid.origin[0] + nx * 0.05)
    assert set(np.unique(image)) <= {0.0, 1.0} and image.sum() > 0
    image, extent = w.cross_section("y", 0.1, "reachability")
    assert image.shape == (nz, nx)
    image, _ = w.cross_section("x", -0.2, "manipulability_mean")
    assert image.shape == (nz, ny)
    k = int(math.floor((0.0 - w.grid.origin[2]) / 0.05))
    assert np.array_equal(w.cross_section("z", 0.0, "count")[0], w.counts[:, :, k].T)
    with pytest.raises(InvalidInput, match="outside the grid"):
        w.cross_section("z", 5.0)
    with pytest.raises(InvalidInput, match="axis"):
        w.cross_section("w", 0.0)
    with pytest.raises(InvalidInput, match="unknown quantity"):
        w.cross_section("z", 0.0, "colour")
    p = compute_workspace(planar2r, samples=10_000, resolution=0.05, **QUIET)
    image, extent = p.cross_section()
    assert image.shape == p.grid.shape[::-1]
    with pytest.raises(InvalidInput, match="planar"):
        p.cross_section("x", 0.0)
    with pytest.raises(InvalidInput, match="orientation_bins"):
        p.cross_section("z", 0.0, "reachability")


# ---------------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    "overrides, message",
    [
        ({"samples": -5}, "samples must be at least 1"),
        ({"samples": 0}, "samples must be at least 1"),
        ({"samples": 2.5}, "samples must be an integer"),
        ({"samples": True}, "samples must be an integer"),
        ({"resolution": 0.0}, "resolution must be a positive length"),
        ({"resolution": -0.01}, "resolution must be a positive length"),
        ({"resolution": float("nan")}, "resolution must be a positive length"),
        ({"resolution": "fine"}, "resolution must be a number"),
        ({"sampler": "latin"}, "unknown sampler 'latin' \\(valid: uniform, sobol, halton\\)"),
        ({"orientation_mode": "euler"}, "unknown orientation_mode 'euler'"),
        ({"orientation_bins": 0}, "orientation_bins must be at least 1"),
        ({"task": "cartesian"}, "unknown task 'cartesian'"),
        ({"min_manipulability": -1.0}, "min_manipulability must be a non-negative number"),
        ({"seed": -1}, "seed must be at least 0"),
        ({"chunk": 0}, "chunk must be at least 1"),
        ({"colour": "red"}, "unknown workspace option\\(s\\) colour"),
    ],
)
def test_bad_input(planar2r, overrides, message):
    with pytest.raises(InvalidInput, match=message):
        compute_workspace(planar2r, **overrides)


def test_bad_input_elsewhere(planar2r):
    with pytest.raises(InvalidInput, match="unknown sampler"):
        next(sample_configurations(planar2r, 10, sampler="grid"))
    with pytest.raises(InvalidInput, match="samples must be at least 1"):
        next(sample_configurations(planar2r, -1))
    with pytest.raises(manip.FrameNotFound):
        compute_workspace(planar2r, samples=10, frame="nowhere")
    with pytest.raises(ResourceLimitExceeded, match="GiB of memory, over the limit of 4 GiB"):
        compute_workspace(manip.load("erd:panda"), samples=10, resolution=0.001)
    with pytest.raises(InvalidInput, match="needs manipulability=True"):
        WorkspaceOptions(min_manipulability=0.1, manipulability=False)


@pytest.mark.parametrize("robot", ["puma560", b"puma560", None, 6])
def test_only_a_robot_is_analysed(robot):
    """A name is refused, not loaded: only the loader turns a spec into a Robot."""
    with pytest.raises(InvalidInput, match="compute_workspace takes a Robot") as info:
        compute_workspace(robot, samples=10, **QUIET)
    assert type(robot).__name__ in str(info.value)


def test_figures(puma, planar2r, tmp_path):
    import matplotlib.pyplot as plt

    from manip.render import figures as plots

    w = compute_workspace(
        puma, samples=50_000, resolution=0.1, orientation_bins=10, keep_points=5_000, **QUIET
    )
    p = compute_workspace(planar2r, samples=20_000, resolution=0.05, keep_points=5_000, **QUIET)
    figures = [
        plots.workspace_section_figure(w, "z", 0.0, "reachability"),
        plots.workspace_sections_figure(w, "manipulability_mean"),
        plots.workspace_section_figure(p),
        plots.workspace_points_figure(w),
        plots.workspace_points_figure(p),
        plots.manipulability_histogram_figure([w, p]),
        plots.workspace_convergence_figure(w),
    ]
    image, extent = w.cross_section("y", 0.0, "reachability")
    figures.append(plots.workspace_profiles_figure(["a", "b"], [image, image], extent, "index"))
    figures.append(plots.best_of_figure(["a", "b"], (image > 0.5).astype(int), extent, "best"))
    for k, fig in enumerate(figures):
        fig.savefig(tmp_path / f"{k}.png", dpi=40)
        plt.close(fig)
    assert len(list(tmp_path.glob("*.png"))) == len(figures)


# ---------------------------------------------------------------------- resource limits
def refused(call, match, limit="limit of"):
    """``call()`` raises ResourceLimitExceeded within a second, the estimate in the message."""
    start = time.perf_counter()
    with pytest.raises(ResourceLimitExceeded, match=match) as info:
        call()
    assert time.perf_counter() - start < 1.0
    assert limit in str(info.value) and not info.value.estimate <= info.value.limit
    assert len(str(info.value).splitlines()) == 1
    return info.value


def test_absurd_sample_counts_are_refused_at_once(planar2r, puma):
    exc = refused(lambda: compute_workspace(puma, samples=10**12, **QUIET),
                  "1,000,000,000,000 workspace samples asked for")
    assert exc.option == "samples" and exc.limit == 10**9
    refused(lambda: compute_workspace(puma, samples=1e12, **QUIET), "workspace samples")
    # the sampler refuses when called, not at the first next()
    refused(lambda: sample_configurations(planar2r, 10**12), "sampled configurations")
    refused(lambda: sample_configurations(puma, 10**9, chunk=10**9), "chunk of 1,000,000,000")
    sizes = chunk_sizes(10**12, 1)  # lazy: a billion one-row chunks cost no list
    assert next(sizes) == 1 and next(sizes) == 1


@pytest.mark.parametrize("resolution", [1e-9, 1e-300, 5e-324])
def test_fine_resolutions_are_refused_by_their_memory(puma, planar2r, resolution):
    refused(lambda: compute_workspace(puma, samples=10, resolution=resolution, **QUIET),
            "workspace grid of ≈ .* cells .* of memory")
    refused(lambda: compute_workspace(planar2r, samples=10, resolution=resolution, **QUIET),
            "of memory")


@pytest.mark.parametrize("resolution", [1e7, 1e300, float("inf"), 1j, True, None, [0.1]])
def test_coarse_or_odd_resolutions_are_invalid_input(planar2r, resolution):
    with pytest.raises(InvalidInput, match="resolution must be") as info:
        compute_workspace(planar2r, samples=10, resolution=resolution, **QUIET)
    assert not isinstance(info.value, ResourceLimitExceeded)


def test_orientation_bins_are_sized_before_they_are_made(puma):
    refused(lambda: compute_workspace(puma, samples=10, orientation_bins=10**12, **QUIET),
            "1,000,000,000,000 orientation bins")
    refused(lambda: orientation_bins(10**30), "partition of the sphere")
    start = time.perf_counter()
    bins = orientation_bins(10**12, "so3")  # the roll count no longer tries every divisor
    assert time.perf_counter() - start < 1.0 and bins.n == 10**12
    with pytest.raises(InvalidInput, match="orientation_bins"):
        orientation_bins(2.5)
    with pytest.raises(InvalidInput, match="number of sphere bins"):
        sphere_bins(True)


def test_memory_estimate_bounds_the_traced_peak(puma):
    resolution, samples = 0.05, 100_000
    _, radius = reach_bound(puma, puma.frame_id())
    cells = grid_cells(max(radius, resolution), resolution, 3)
    need = memory_estimate(cells, 8 * cells, 0) + chunk_bytes(16384, puma.nv)
    tracemalloc.start()
    try:
        compute_workspace(puma, samples=samples, resolution=resolution, keep_points=0, **QUIET)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak <= need <= 4 * peak, (peak, need)


def test_the_limits_in_force_apply(planar2r):
    with resource_limits(memory="64K"):
        refused(lambda: compute_workspace(planar2r, samples=1000, **QUIET), "of memory")
    with resource_limits(samples=500):
        refused(lambda: compute_workspace(planar2r, samples=1000, **QUIET), "over the limit of 500")
    with resource_limits(samples=2e9):
        WorkspaceOptions(samples=1_500_000_000)  # options alone allocate nothing
    w = compute_workspace(planar2r, samples=1000, resolution=0.05, **QUIET)  # defaults work
    assert w.samples == 1000
    with resource_limits(memory="4K"):
        refused(lambda: w.to_dict(arrays=True), "the JSON of .* occupied cells")
        assert w.to_dict()["samples"] == 1000


@pytest.mark.parametrize(
    "overrides, message",
    [
        ({"orientation_mode": ["approach"]}, "unknown orientation_mode"),
        ({"task": ["full"]}, "unknown task"),
        ({"sampler": None}, "unknown sampler None"),
        ({"samples": float("nan")}, "samples must be an integer"),
        ({"chunk": 1 + 0j}, "chunk must be an integer"),
        ({"min_manipulability": 1j}, "min_manipulability must be a non-negative number"),
        ({"progress": "yes"}, "progress"),
    ],
)
def test_odd_options_are_invalid_input(planar2r, overrides, message):
    with pytest.raises(InvalidInput, match=message):
        compute_workspace(planar2r, **overrides)
