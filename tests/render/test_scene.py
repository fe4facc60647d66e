"""MeshCat scenes: commands placed by FK, self-contained pages, inputs, CLI, and a real browser.

The browser tests open the exported file from ``file://`` in headless Chromium with software
WebGL (``--use-gl=swiftshader --enable-unsafe-swiftshader``) and every host name resolving
nowhere, and check that the canvas draws something, that nothing is logged as an error and that
no request leaves the page (DevTools ``Network.requestWillBeSent`` events: only ``file:`` and
``data:`` URLs). Set ``MANIP_SCENE_SHOTS=DIR`` to keep their screenshots.
"""

from __future__ import annotations

import argparse
import base64
import io
import json
import os
import re
from pathlib import Path

import coal
import numpy as np
import pinocchio as pin
import pytest
from chromium import Chromium, find_chromium

import manip
from manip.cli import main
from manip.errors import InvalidInput
from manip.kinematics import dh_frame_poses, fk
from manip.render.report import write_report
from manip.render.scene import Scene, read_scene_commands, trajectory_samples
from manip.render.scene.collada import read_collada
from manip.render.scene.geometry import geometry_parts
from manip.singularity import ellipsoids, nearest_singularity
from manip.workspace import compute_workspace

from .helpers import TINY_REPORT


@pytest.fixture(scope="module")
def puma_ws(puma):
    return compute_workspace(
        puma,
        samples=20_000,
        resolution=0.05,
        orientation_bins=16,
        convergence=False,
        progress=False,
    )


def by_path(commands, kind):
    return {c["path"]: c for c in commands if c["type"] == kind}


def matrix(command):
    return np.asarray(command["matrix"], dtype=float).reshape(4, 4).T  # column-major


def smooth_move(robot, qa, qb, duration=2.0, n=41):
    t = np.linspace(0.0, duration, n)
    s = 0.5 - 0.5 * np.cos(np.pi * t / duration)
    return t, qa + s[:, None] * (qb - qa)


# ---------------------------------------------------------------------- commands
def test_arm_geometry_and_frames_are_placed_by_forward_kinematics(puma):
    q = puma.configuration("qn")
    commands = Scene(puma).add_configuration(q).commands()
    objects, transforms = by_path(commands, "set_object"), by_path(commands, "set_transform")
    data, geom_data = puma.model.createData(), pin.GeometryData(puma.visual_model)
    pin.forwardKinematics(puma.model, data, q)
    pin.updateGeometryPlacements(puma.model, data, puma.visual_model, geom_data)
    for k, obj in enumerate(puma.visual_model.geometryObjects):
        path = f"/meshcat/arms/arm/visuals/{obj.name}"
        assert matrix(transforms[path]) == pytest.approx(geom_data.oMg[k].homogeneous, abs=1e-12)
        assert f"{path}/shape" in objects  # D-H arms: primitive cylinders
        geometry = objects[f"{path}/shape"]["object"]["geometries"][0]
        assert geometry["type"] == "CylinderGeometry"
        assert geometry["radiusTop"] == pytest.approx(obj.geometry.radius)
    for i, T in enumerate(dh_frame_poses(puma, q)):
        assert matrix(transforms[f"/meshcat/arms/arm/frames/dh{i}"]) == pytest.approx(T)
    assert matrix(transforms["/meshcat/arms/arm/frames/tool"]) == pytest.approx(fk(puma, q))
    texts = [
        t["text"] for c in objects.values() for t in c["object"].get("textures", [])
    ]  # D-H frame indices; frames whose z axes meet share one label
    assert "3" in texts and "5" in texts and "0, 1" in texts
    # the camera aims at the centre of the arm, set by a control the viewer evaluates
    camera = [c for c in commands if c["type"] == "set_control"]
    assert len(camera) == 1 and "controls.target.set" in camera[0]["callback"]


def test_page_is_self_contained_and_deterministic(puma, puma_ws):
    def build():
        q = puma.configuration("qn")
        return Scene(puma).add_configuration(q).add_workspace(puma_ws).add_ellipsoids(q)

    scene = build()
    text = scene.html()
    assert text == build().html()  # no uuid1 (MAC address, time) or timestamps in the file
    assert text.startswith("<!DOCTYPE html>")
    # Nothing is loaded from anywhere: the markup (scripts aside) has no src/href attribute
    # and no CSS url(); the three scripts are inline (the viewer, the data, the replay).
    markup = re.sub(r"<script[^>]*>.*?</script>", "", text, flags=re.S)
    assert not re.search(r"\b(src|href)\s*=|url\(", markup)
    tags = re.findall(r"<script[^>]*>", text)
    assert len(tags) == 3 and not any("src" in tag for tag in tags)
    # The only URL strings are an XML namespace inside the viewer code (an identifier for
    # createElementNS, never fetched); the payload is base64.
    assert set(re.findall(r"https?://[^\s\"'<>)]*", text)) <= {"http://www.w3.org/1999/xhtml"}
    stored = read_scene_commands(text)
    assert len(stored) == len(scene.commands())
    assert [c["type"] for c in stored] == [c["type"] for c in scene.commands()]
    plain = read_scene_commands(scene.html(compress=False))
    assert plain == stored


def test_workspace_cloud_colours_and_voxels(puma, puma_ws):
    scene = Scene(puma).add_workspace(puma_ws)
    cloud = by_path(scene.commands(), "set_object")["/meshcat/workspace/workspace"]["object"]
    attributes = cloud["geometries"][0]["data"]["attributes"]
    positions = np.frombuffer(attributes["position"]["array"].data, dtype=np.float32)
    assert positions.reshape(-1, 3) == pytest.approx(puma_ws.points, abs=1e-6)
    assert attributes["color"]["type"] == "Uint8Array" and attributes["color"]["normalized"]
    legend = scene.legends[0]
    assert legend.vmin == 0 and legend.vmax == pytest.approx(puma_ws.point_manipulability.max())
    assert cloud["object"]["type"] == "Points"

    voxels = Scene(puma).add_workspace(puma_ws, style="voxels", color_by="reachability")
    cells = by_path(voxels.commands(), "set_object")["/meshcat/workspace/workspace"]["object"]
    count = len(cells["geometries"][0]["data"]["attributes"]["position"]["array"].data) // 12
    assert count == puma_ws.occupied_voxels
    assert voxels.legends[0].vmax == 1.0
    half = Scene(puma).add_workspace(puma_ws, cut="y-", max_points=1000)
    cut = by_path(half.commands(), "set_object")["/meshcat/workspace/workspace"]["object"]
    y = np.frombuffer(
        cut["geometries"][0]["data"]["attributes"]["position"]["array"].data, dtype=np.float32
    ).reshape(-1, 3)[:, 1]
    assert len(y) <= 1000 and y.min() >= 0


def test_workspace_errors(puma, puma_ws):
    plain = compute_workspace(
        puma, samples=2_000, resolution=0.1, convergence=False, progress=False
    )
    with pytest.raises(InvalidInput, match="no reachability map .*orientation_bins"):
        Scene(puma).add_workspace(plain, color_by="reachability")
    with pytest.raises(InvalidInput, match="unknown color_by 'colour'"):
        Scene(puma).add_workspace(puma_ws, color_by="colour")
    with pytest.raises(InvalidInput, match="needs a WorkspaceResult, got dict"):
        Scene(puma).add_workspace({"points": []})
    with pytest.raises(InvalidInput, match="unknown cut"):
        Scene(puma).add_workspace(puma_ws, cut="y")


def test_ellipsoids_draw_the_singularity_module_ellipsoids(puma):
    q = puma.configuration("qn")
    scene = Scene(puma).add_ellipsoids(q, scale=0.5)
    commands = scene.commands()
    shape = by_path(commands, "set_object")["/meshcat/ellipsoids/ellipsoids/0"]["object"]
    T = matrix(by_path(commands, "set_transform")["/meshcat/ellipsoids/ellipsoids/0"])
    velocity, _ = ellipsoids(puma, q, task="position")
    radii = np.diag(np.asarray(shape["object"]["matrix"]).reshape(4, 4))[:3]
    assert radii == pytest.approx(0.5 * velocity.radii)
    assert T[:3, 3] == pytest.approx(fk(puma, q)[:3, 3])
    # each principal axis is a column of the rotation, up to sign
    assert np.abs(np.sum(T[:3, :3] * velocity.axes, axis=0)) == pytest.approx(np.ones(3))
    assert "1 m/s ↦ 0.5 m" in scene.items[-1]
    with pytest.raises(InvalidInput, match="task 'full' .*cannot be drawn"):
        Scene(puma).add_ellipsoids(q, task="full")
    # a singular force ellipsoid: the lost direction is drawn finite
    Scene(puma).add_ellipsoids(puma.configuration("zero"), kind="force").commands()


def test_singular_configurations(puma):
    near = nearest_singularity(puma, puma.configuration("qn"), seed=0)
    assert near.success

    class Failed:
        success = False
        q = near.q

    scene = Scene(puma).add_singular_configurations([near, Failed(), puma.configuration("zero")])
    objects = by_path(scene.commands(), "set_object")
    ghosts = {p.split("/")[4] for p in objects if p.startswith("/meshcat/singular/")}
    assert ghosts == {"0", "2"}  # the failed search is left out
    assert "2 singular configurations as ghosts" in scene.items[-1]
    assert "(1 failed searches left out)" in scene.items[-1]
    texts = [t["text"] for c in objects.values() for t in c["object"].get("textures", [])]
    assert ", ".join(near.report.kinds) in texts
    bones = Scene(puma).add_singular_configurations([near], style="skeleton").commands()
    assert any("/skeleton/" in c["path"] for c in bones)


def test_trajectory_inputs_agree_and_animate_the_arm(puma):
    qa, qb = puma.configuration("qn"), puma.configuration("ready")
    t, Q = smooth_move(puma, qa, qb)

    class Trajectory:  # the manip.trajectory interface, duck-typed
        duration, dof = 2.0, 6

        def sample(self, times):
            s = 0.5 - 0.5 * np.cos(np.pi * np.asarray(times) / 2.0)
            return argparse.Namespace(t=np.asarray(times), q=qa + s[:, None] * (qb - qa))

    record = {"robot": "puma560", "method": "cubic", "t": t.tolist(), "q": Q.tolist()}
    animations = []
    for trajectory in ((t, Q), record, Trajectory()):
        scene = Scene(puma).add_trajectory(trajectory, fps=20)
        animation = [c for c in scene.commands() if c["type"] == "set_animation"]
        assert len(animation) == 1
        animations.append(animation[0]["animations"])
    clip = {a["path"]: a["clip"] for a in animations[0]}
    tool = clip["/meshcat/arms/trajectory/frames/tool"]["tracks"]
    keys = {track["name"]: track["keys"] for track in tool}
    assert len(keys[".position"]) == 41  # 2 s at 20 keyframes per second, both ends
    assert keys[".position"][-1]["time"] == pytest.approx(2.0 * 30)  # clip frames at 30/s
    assert keys[".position"][-1]["value"] == pytest.approx(fk(puma, qb)[:3, 3], abs=1e-9)
    for other in animations[1:]:
        assert [a["path"] for a in other] == [a["path"] for a in animations[0]]
        for a, b in zip(animations[0], other):
            for ta, tb in zip(a["clip"]["tracks"], b["clip"]["tracks"]):
                va = np.array([k["value"] for k in ta["keys"]])
                vb = np.array([k["value"] for k in tb["keys"]])
                assert va == pytest.approx(vb, abs=1e-9)
    assert "(cubic)" in Scene(puma).add_trajectory(record).items[-1]
    line = by_path(scene.commands(), "set_object")["/meshcat/trajectories/trajectory/path"]
    assert line["object"]["object"]["type"] == "Line"
    # animating an arm drawn before
    arm = Scene(puma).add_configuration(qa, name="main").add_trajectory((t, Q), arm="main")
    assert arm.arms == ["main"]


def test_trajectory_errors(puma):
    t = np.linspace(0, 1, 5)
    with pytest.raises(InvalidInput, match=r"q must have shape \(N, 6\)"):
        trajectory_samples(puma, (t, np.zeros((5, 5))), 30, 100)
    with pytest.raises(InvalidInput, match="strictly increasing"):
        trajectory_samples(puma, (t[::-1], np.zeros((5, 6))), 30, 100)
    with pytest.raises(InvalidInput, match="for robot 'ur5', the scene shows 'puma560'"):
        Scene(puma).add_trajectory({"robot": "ur5", "t": [0, 1], "q": [[0] * 6] * 2})
    with pytest.raises(InvalidInput, match="unknown arm 'main'"):
        Scene(puma).add_trajectory((t, np.zeros((5, 6))), arm="main")
    with pytest.raises(InvalidInput, match="trajectory must be"):
        Scene(puma).add_trajectory(42)
    t_many, Q_many, _ = trajectory_samples(puma, (t, np.zeros((5, 6))), 1000, 50)
    assert len(t_many) == 50 and Q_many.shape == (50, 6)


def test_obstacles_from_a_collision_world(puma):
    world = pin.GeometryModel()
    for obj in puma.collision_model.geometryObjects:  # the robot's own geometry is skipped
        world.addGeometryObject(obj)
    T = np.eye(4)
    T[:3, 3] = [0.5, -0.4, 0.1]
    world.addGeometryObject(pin.GeometryObject("table", 0, pin.SE3(T), coal.Box(0.4, 0.6, 0.2)))

    class World:
        geometry_model = world

    for obstacles in (world, World(), [(coal.Box(0.4, 0.6, 0.2), T)]):
        commands = Scene(puma).add_obstacles(obstacles).commands()
        objects = by_path(commands, "set_object")
        boxes = [p for p in objects if p.startswith("/meshcat/obstacles/")]
        assert len(boxes) == 1
        assert objects[boxes[0]]["object"]["geometries"][0]["width"] == pytest.approx(0.4)
        node = boxes[0].rsplit("/", 1)[0]
        assert matrix(by_path(commands, "set_transform")[node]) == pytest.approx(T)
    with pytest.raises(InvalidInput, match="obstacles must be"):
        Scene(puma).add_obstacles(3)
    with pytest.raises(InvalidInput, match="not a coal collision geometry"):
        Scene(puma).add_obstacles([("box", T)])


def test_a_scene_draws_what_its_collision_world_holds(puma):
    from manip.model.collision import robot_world

    T = np.eye(4)
    T[:3, 3] = [0.5, -0.4, 0.1]
    world = robot_world(puma, [(coal.Box(0.4, 0.6, 0.2), T)])
    given = Scene(puma, world=world)
    assert given.world is world and given.items == ["1 obstacle"]
    added = Scene(puma).add_obstacles(world)
    assert given.commands() == added.commands()  # the same drawing, the same commands
    sphere = [(coal.Sphere(0.1), np.eye(4))]
    more = given.add_obstacles(sphere)
    assert len(more.world.obstacles) == 2 and len(world.obstacles) == 1  # worlds are immutable
    assert more.world.in_collision(puma.configuration("zero"))  # the sphere at the base
    again = Scene(puma, world=more.world)
    boxes = [p for p in by_path(again.commands(), "set_object") if "/obstacles/" in p]
    assert len(boxes) == 2
    assert Scene(puma).add_obstacles().items == ["0 obstacles"]  # the robot's world: none
    with pytest.raises(InvalidInput, match="world must be a CollisionWorld"):
        Scene(puma, world=[(coal.Sphere(0.1), T)])
    with pytest.raises(InvalidInput, match="another model"):
        Scene(puma, world=robot_world(manip.load("planar2r")))


def test_named_frames_and_camera(puma):
    q = puma.configuration("qn")
    scene = Scene(puma).add_configuration(q).add_frames(q, ["link3", "tool"], length=0.05)
    transforms = by_path(scene.commands(), "set_transform")
    assert matrix(transforms["/meshcat/frames/frames/link3"]) == pytest.approx(fk(puma, q, "link3"))
    with pytest.raises(manip.FrameNotFound, match="unknown frame 'link9'"):
        Scene(puma).add_frames(q, ["link9"])
    centre, radius = scene.bounding_sphere()
    arm_centre, arm_radius = scene.bounding_sphere("arm")
    assert 0.3 < arm_radius <= radius < 1.0

    def eye(scene):
        props = [c for c in scene.commands() if c["type"] == "set_property"]
        x, z, minus_y = [c for c in props if c["property"] == "position"][-1]["value"]
        return np.array([x, -minus_y, z])

    side = eye(scene.set_camera(azimuth=-90.0, elevation=0.0, fov=30.0))
    d = side - centre
    assert d[0] == pytest.approx(0, abs=1e-9) and d[1] < 0 and d[2] == pytest.approx(0, abs=1e-9)
    assert np.linalg.norm(d) == pytest.approx(1.08 * radius / np.sin(np.radians(15)))
    near = eye(scene.set_camera(target=[0, 0, 0.5], distance=2.0))
    assert np.linalg.norm(near - [0, 0, 0.5]) == pytest.approx(2.0)


def test_bad_arguments(puma):
    with pytest.raises(InvalidInput, match="needs 6 joint values"):
        Scene(puma).add_configuration([0, 0])
    with pytest.raises(InvalidInput, match=r"opacity must be in \(0, 1\]"):
        Scene(puma).add_configuration(puma.configuration("zero"), opacity=0)
    with pytest.raises(InvalidInput, match="color must be 3 or 4 numbers"):
        Scene(puma).add_configuration(puma.configuration("zero"), color=(1, 2, 3))
    with pytest.raises(InvalidInput, match="unknown fit"):
        Scene(puma).set_camera(fit="tool")
    with pytest.raises(InvalidInput, match="output folder does not exist"):
        Scene(puma).save("/nonexistent/folder/scene.html")


def test_show_replays_the_commands_into_a_live_viewer(puma):
    scene = Scene(puma).add_configuration(puma.configuration("qn"))

    class Window:  # what meshcat.Visualizer's window does with a command
        def __init__(self):
            self.sent = []

        def send(self, command):
            self.sent.append(command.lower())

    window = Window()
    visualizer = argparse.Namespace(window=window)
    assert scene.show(visualizer) is visualizer
    assert window.sent == scene.commands(live=True)
    assert not any(c["type"] == "set_control" for c in window.sent)  # not relayed by meshcat


# ---------------------------------------------------------------------- sizes
def test_puma_with_100k_workspace_points_stays_under_10_MB(puma, tmp_path):
    ws = compute_workspace(
        puma,
        samples=100_000,
        resolution=0.04,
        convergence=False,
        keep_points=100_000,
        progress=False,
    )
    assert len(ws.points) == 100_000
    path = (
        Scene(puma)
        .add_configuration(puma.configuration("qn"))
        .add_workspace(ws)
        .save(tmp_path / "puma.html")
    )
    size = path.stat().st_size
    assert 1_500_000 < size < 10_000_000  # measured 2.57 MB


def test_panda_meshes_are_embedded(tmp_path):
    panda = manip.load("erd:panda")
    scene = Scene(panda).add_configuration(panda.configuration("ready"))
    path = scene.save(tmp_path / "panda.html")
    objects = by_path(read_scene_commands(path.read_text()), "set_object")
    for obj in panda.visual_model.geometryObjects:
        parts = [p for p in objects if p.startswith(f"/meshcat/arms/arm/visuals/{obj.name}/")]
        assert parts  # every link is drawn, one triangle buffer per material of its file
        geometry = objects[parts[0]]["object"]["geometries"][0]
        assert geometry["type"] == "BufferGeometry" and "index" in geometry["data"]
    assert path.stat().st_size < 10_000_000  # measured 4.0 MB (10.5 MB of COLLADA)


def test_collada_meshes_with_several_materials(tmp_path):
    """MeshCat's own loader drops the parts of a multi-material mesh (UR arms' housings)."""
    ur5 = manip.load("erd:ur5")
    shoulder = next(g for g in ur5.visual_model.geometryObjects if "shoulder" in g.name)
    parts = read_collada(shoulder.meshPath)
    assert len(parts) == 3 and len({p.rgba for p in parts}) == 3
    dae = tmp_path / "two.dae"
    dae.write_text(TWO_MATERIALS)
    red, blue = sorted(read_collada(dae), key=lambda p: p.material)[::-1]
    assert red.rgba == (1.0, 0.0, 0.0, 1.0) and blue.rgba == (0.0, 0.0, 1.0, 1.0)
    # the node translates by (1, 2, 3) in centimetres: unit 0.01
    assert red.positions.min(axis=0) == pytest.approx([0.01, 0.02, 0.03])
    assert len(red.indices) == 1 and len(blue.indices) == 2  # a quad as a fan
    assert red.normals[0] == pytest.approx([0, 0, 1])


def test_collada_files_the_reader_cannot_draw_go_to_the_viewer(tmp_path):
    dae = tmp_path / "lines.dae"
    dae.write_text(
        TWO_MATERIALS.replace("<triangles", "<lines")
        .replace("</triangles", "</lines")
        .replace("<polylist", "<linestrips")
        .replace("</polylist", "</linestrips")
    )
    obj = pin.GeometryObject("lines", 0, pin.SE3.Identity(), coal.BVHModelOBBRSS(), str(dae))
    [(name, part)] = geometry_parts(obj)
    assert part.lower()["object"]["type"] == "_meshfile_object"  # MeshCat's COLLADA loader


TWO_MATERIALS = """<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
 <asset><unit name="centimeter" meter="0.01"/><up_axis>Z_UP</up_axis></asset>
 <library_effects>
  <effect id="r-fx"><profile_COMMON><technique sid="c"><phong><diffuse>
   <color>1 0 0 1</color></diffuse></phong></technique></profile_COMMON></effect>
  <effect id="b-fx"><profile_COMMON><technique sid="c"><lambert><diffuse>
   <color>0 0 1 1</color></diffuse></lambert></technique></profile_COMMON></effect>
 </library_effects>
 <library_materials>
  <material id="red"><instance_effect url="#r-fx"/></material>
  <material id="blue"><instance_effect url="#b-fx"/></material>
 </library_materials>
 <library_geometries><geometry id="g"><mesh>
  <source id="pos"><float_array id="pa" count="15">0 0 0 1 0 0 0 1 0 1 1 0 0 0 1</float_array>
   <technique_common><accessor source="#pa" count="5" stride="3"/></technique_common></source>
  <source id="nrm"><float_array id="na" count="3">0 0 1</float_array>
   <technique_common><accessor source="#na" count="1" stride="3"/></technique_common></source>
  <vertices id="v"><input semantic="POSITION" source="#pos"/></vertices>
  <triangles material="m1" count="1"><input semantic="VERTEX" source="#v" offset="0"/>
   <input semantic="NORMAL" source="#nrm" offset="1"/><p>0 0 1 0 2 0</p></triangles>
  <polylist material="m2" count="1"><input semantic="VERTEX" source="#v" offset="0"/>
   <vcount>4</vcount><p>0 1 3 2</p></polylist>
 </mesh></geometry></library_geometries>
 <library_visual_scenes><visual_scene id="s">
  <node id="n"><translate>1 2 3</translate>
   <instance_geometry url="#g"><bind_material><technique_common>
    <instance_material symbol="m1" target="#red"/><instance_material symbol="m2" target="#blue"/>
   </technique_common></bind_material></instance_geometry></node>
 </visual_scene></library_visual_scenes>
 <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
"""


# ---------------------------------------------------------------------- report and CLI
def test_report_writes_and_links_its_scene(tmp_path):
    options = TINY_REPORT
    a, b = tmp_path / "a", tmp_path / "b"
    write_report(manip.load("planar2r"), a, options)  # the scene is written by default
    write_report(manip.load("planar2r"), b, options, scene=False)
    assert (a / "report.json").read_bytes() == (b / "report.json").read_bytes()
    assert sorted(p.name for p in a.iterdir()) == [
        "index.html",
        "planar2r.urdf",
        "report.json",
        "scene.html",
    ]
    assert not (b / "scene.html").exists()
    assert 'href="scene.html"' in (a / "index.html").read_text()
    assert 'href="scene.html"' not in (b / "index.html").read_text()
    commands = read_scene_commands((a / "scene.html").read_text())
    paths = {c.get("path") for c in commands}
    assert "/meshcat/workspace/workspace" in paths and "/meshcat/ellipsoids/ellipsoids/0" in paths


def run_cli(argv):
    return main(argv)


def test_cli_scene(tmp_path, capsys):
    out = tmp_path / "scene.html"
    traj = tmp_path / "traj.json"
    t = np.linspace(0, 1, 11)
    traj.write_text(
        json.dumps(
            {
                "robot": "puma560",
                "method": "test",
                "duration": 1.0,
                "t": t.tolist(),
                "q": np.outer(t, np.ones(6)).tolist(),
            }
        )
    )
    argv = "scene puma560 --q 0 -45 0 0 45 0 --deg --workspace 5000 --ellipsoids --quiet".split()
    argv += ["--trajectory", str(traj), "-o", str(out)]
    assert run_cli(argv) == 0
    err = capsys.readouterr().err
    assert err.startswith(f"wrote {out} (") and "trajectory (test)" in err
    commands = read_scene_commands(out.read_text())
    paths = {c.get("path") for c in commands}
    assert {"/meshcat/workspace/workspace", "/meshcat/ellipsoids/ellipsoids/0"} <= paths
    assert any(c["type"] == "set_animation" for c in commands)
    # refuses to overwrite without --force: one line, status 2
    assert run_cli(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "exists; use --force" in err[0]
    assert run_cli([*argv, "--force"]) == 0
    capsys.readouterr()
    assert run_cli(["scene", "puma560", "-o", str(tmp_path / "scene.png")]) == 2
    assert "must end in .html" in capsys.readouterr().err
    assert run_cli(["scene", "erd:nope", "-o", str(tmp_path / "x.html")]) == 2
    assert "unknown robot 'erd:nope'" in capsys.readouterr().err
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    assert run_cli(["scene", "puma560", "--trajectory", str(bad), "-o", str(out), "--force"]) == 2
    assert "JSON error at line 1" in capsys.readouterr().err


# ---------------------------------------------------------------------- browser
#: Renders the scene twice (everything, then with /meshcat hidden: background and grid only).
CAPTURE = """manipSceneReady.then(async n => {
  const v = manipViewer, root = v.scene_tree.find(["meshcat"]).object;
  v.animator.pause();
  v.animator.seek(0);
  const full = v.capture_image();
  root.visible = false;
  const empty = v.capture_image();
  root.visible = true;
  let later = null;
  if (v.animator.duration > 0) { v.animator.seek(v.animator.duration); later = v.capture_image(); }
  v.animator.seek(0);
  v.set_dirty();  // the screenshot shows the scene at t = 0
  await new Promise(done => requestAnimationFrame(() => requestAnimationFrame(done)));
  return {n, full, empty, later, duration: v.animator.duration, state: document.body.dataset.scene};
})"""


def pixels(data_url):
    from PIL import Image

    raw = base64.b64decode(data_url.split(",", 1)[1])
    return np.asarray(Image.open(io.BytesIO(raw)).convert("RGB"), dtype=int)


def changed(a, b):
    return float(np.mean(np.abs(a - b).max(axis=2) > 24))


@pytest.fixture(scope="module")
def browser():
    executable = find_chromium()
    if executable is None:
        pytest.skip("Chromium not found (apt install chromium): scenes were not opened")
    with Chromium(executable, webgl=True, offline=True) as chromium:
        yield chromium


def open_scene(browser, path, name):
    page = browser.open(path, evaluate={"r": CAPTURE}, settle=0.3, full_page=False)
    shots = os.environ.get("MANIP_SCENE_SHOTS")
    if shots:
        Path(shots).mkdir(parents=True, exist_ok=True)
        (Path(shots) / f"{name}.png").write_bytes(page.screenshot)
    return page


def test_scene_renders_in_chromium(browser, puma, puma_ws, tmp_path):
    qa, qb = puma.configuration("qn"), puma.configuration("ready")
    box = np.eye(4)
    box[:3, 3] = [0.45, -0.45, 0.1]
    scene = (
        Scene(puma)
        .add_configuration(qa)
        .add_workspace(puma_ws, cut="y-")
        .add_ellipsoids(qa)
        .add_singular_configurations([nearest_singularity(puma, qa, seed=0)])
        .add_trajectory(smooth_move(puma, qa, qb))
        .add_obstacles([(coal.Box(0.2, 0.3, 0.2), box)])
    )
    page = open_scene(browser, scene.save(tmp_path / "puma.html"), "puma_scene")
    assert page.errors == []
    assert [u for u in page.requests if not u.startswith(("file:", "data:"))] == []
    r = page.values["r"]
    assert r["state"] == "ready" and r["n"] == len(scene.commands())
    full, empty = pixels(r["full"]), pixels(r["empty"])
    assert full.shape[0] > 500 and full.shape[1] > 800
    assert changed(full, empty) > 0.1  # the scene covers a good part of the canvas
    assert empty.std() > 3  # the background gradient and the grid are drawn too
    assert r["duration"] == pytest.approx(2.0)
    assert changed(full, pixels(r["later"])) > 0.002  # the arm moved


def test_panda_with_meshes_renders_in_chromium(browser, tmp_path):
    panda = manip.load("erd:panda")
    scene = Scene(panda).add_configuration(panda.configuration("ready"))
    page = open_scene(browser, scene.save(tmp_path / "panda.html"), "panda_scene")
    assert page.errors == []
    assert [u for u in page.requests if not u.startswith(("file:", "data:"))] == []
    r = page.values["r"]
    assert r["state"] == "ready"
    assert changed(pixels(r["full"]), pixels(r["empty"])) > 0.05
