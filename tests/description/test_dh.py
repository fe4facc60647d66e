"""D-H tables: link transforms (3.6), conventions, conversion, printing, YAML I/O and its errors."""

from __future__ import annotations

import math
import textwrap

import numpy as np
import pytest

from manip.description import catalog
from manip.description.dh import (
    DHLink,
    DHTable,
    dump_table,
    load_table,
    modified_link_transform,
    standard_link_transform,
    table_from_dict,
)
from manip.errors import InvalidDHTable, SpecFileError
from manip.spatial import rot_x, rot_z, transform

RNG = np.random.default_rng(20261212)


def _Rx(a):
    return transform(rot_x(a))


def _Rz(t):
    return transform(rot_z(t))


def _Dx(a):
    return transform(p=[a, 0, 0])


def _Dz(d):
    return transform(p=[0, 0, d])


def test_modified_link_transform_is_the_product_of_its_four_screws():
    for _ in range(50):
        alpha, theta = RNG.uniform(-np.pi, np.pi, 2)
        a, d = RNG.uniform(-1, 1, 2)
        expected = _Rx(alpha) @ _Dx(a) @ _Rz(theta) @ _Dz(d)
        np.testing.assert_allclose(
            modified_link_transform(alpha, a, d, theta), expected, atol=1e-15
        )


def test_modified_link_transform_matches_printed_matrix_3_6():
    alpha, a, d, theta = 0.3, 0.2, 0.5, 1.1
    ca, sa, ct, st = math.cos(alpha), math.sin(alpha), math.cos(theta), math.sin(theta)
    printed = np.array(
        [
            [ct, -st, 0, a],
            [st * ca, ct * ca, -sa, -sa * d],
            [st * sa, ct * sa, ca, ca * d],
            [0, 0, 0, 1],
        ]
    )
    np.testing.assert_allclose(modified_link_transform(alpha, a, d, theta), printed, atol=1e-15)


def test_standard_link_transform_is_the_product_of_its_four_screws():
    for _ in range(50):
        alpha, theta = RNG.uniform(-np.pi, np.pi, 2)
        a, d = RNG.uniform(-1, 1, 2)
        expected = _Rz(theta) @ _Dz(d) @ _Dx(a) @ _Rx(alpha)
        np.testing.assert_allclose(
            standard_link_transform(theta, d, a, alpha), expected, atol=1e-15
        )


def test_offsets_add_to_the_joint_variable():
    rev = DHLink("revolute", theta=0.5, d=0.2)
    assert rev.joint_values(0.25) == (0.75, 0.2)
    pri = DHLink("prismatic", theta=0.5, d=0.2, lower=0, upper=1)
    assert pri.joint_values(0.25) == (0.5, pytest.approx(0.45))


def test_missing_revolute_limits_mean_plus_minus_pi():
    link = DHLink("revolute")
    assert (link.lower, link.upper) == (-math.pi, math.pi)


def _random_q(table: DHTable, n: int) -> np.ndarray:
    return RNG.uniform(table.lower, table.upper, size=(n, table.dof))


@pytest.mark.parametrize("name", list(catalog.ARMS))
def test_conversion_between_conventions_keeps_the_tool_pose(name):
    table = catalog.arm(name).table
    other = "standard" if table.convention == "modified" else "modified"
    converted = table.to_convention(other)
    back = converted.to_convention(table.convention)
    assert converted.convention == other
    for q in _random_q(table, 100):
        np.testing.assert_allclose(converted.fk(q), table.fk(q), atol=1e-12)
        np.testing.assert_allclose(back.fk(q), table.fk(q), atol=1e-12)


def test_conversion_of_the_puma_gives_the_textbook_standard_table():
    std = catalog.arm("puma560").table.to_convention("standard")
    alphas = [round(math.degrees(link.alpha)) for link in std.links]
    assert alphas == [-90, 0, -90, 90, -90, 0]
    assert [link.a for link in std.links] == pytest.approx([0, 0.4318, 0.0203, 0, 0, 0])
    assert [link.d for link in std.links] == pytest.approx([0, 0, 0.15005, 0.4318, 0, 0])
    np.testing.assert_allclose(std.base, np.eye(4))  # α0 = a0 = 0


def test_frames_are_the_running_product():
    table = catalog.arm("puma560").table
    q = _random_q(table, 1)[0]
    frames = table.frames(q)
    assert len(frames) == table.dof + 1
    running = table.base
    for i in range(table.dof):
        running = running @ table.link_transform(i, q[i])
        np.testing.assert_allclose(frames[i + 1], running, atol=1e-15)


def test_format_uses_craig_notation_for_modified_tables():
    text = catalog.arm("puma560").table.format()
    header = text.splitlines()[0].split()
    assert header == ["i", "α_{i−1}", "a_{i−1}", "d_i", "θ_i"]
    row3 = text.splitlines()[4].split()
    assert row3 == ["3", "0°", "0.4318", "m", "0.15005", "m", "θ3"]


def test_format_uses_standard_notation_and_shows_offsets():
    text = catalog.arm("stanford").table.format()
    assert text.splitlines()[0].split() == ["i", "θ_i", "d_i", "a_i", "α_i"]
    prismatic_row = text.splitlines()[4]
    assert "-90°" in prismatic_row and "d3" in prismatic_row
    assert "θ2 + 90°" in catalog.arm("nonplanar3r").table.format()


ISSUE_EXAMPLE = textwrap.dedent(
    """\
    name: my_arm
    convention: modified          # or standard
    units: {length: m, angle: deg}  # angle: deg or rad
    links:
      - {joint: revolute,  alpha: 0,  a: 0,   d: 0,   theta: 0, lower: -170, upper: 170}
      - {joint: prismatic, alpha: 90, a: 0,   d: 0.1, theta: 0, lower: 0.0,  upper: 0.5}
      - {joint: revolute,  alpha: 0,  a: 0.3, d: 0,   theta: 90}
    tool: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}   # optional, length and angle units as above
    """
)


def test_the_issue_example_yaml_loads(tmp_path):
    path = tmp_path / "my_arm.yaml"
    path.write_text(ISSUE_EXAMPLE)
    table = load_table(path)
    assert table.name == "my_arm" and table.dof == 3 and table.convention == "modified"
    assert table.links[0].lower == pytest.approx(math.radians(-170))
    assert table.links[1].joint == "prismatic" and table.links[1].d == pytest.approx(0.1)
    assert table.links[1].alpha == pytest.approx(math.pi / 2)
    assert table.links[2].theta == pytest.approx(math.pi / 2)
    assert (table.links[2].lower, table.links[2].upper) == (-math.pi, math.pi)
    np.testing.assert_allclose(table.tool[:3, 3], [0, 0, 0.1])
    # q = 0: joint 2 slides out d = 0.1 along Z2 = -Y1 ... checked against the hand product
    q = np.array([0.3, 0.2, -0.4])
    expected = (
        modified_link_transform(0, 0, 0, 0.3)
        @ modified_link_transform(math.pi / 2, 0, 0.1 + 0.2, 0)
        @ modified_link_transform(0, 0.3, 0, math.pi / 2 - 0.4)
        @ _Dz(0.1)
    )
    np.testing.assert_allclose(table.fk(q), expected, atol=1e-15)


def test_units_mm_and_rad(tmp_path):
    text = ISSUE_EXAMPLE.replace("{length: m, angle: deg}", "{length: mm, angle: rad}")
    text = text.replace("d: 0.1,", "d: 100,").replace("a: 0.3,", "a: 300,")
    text = text.replace("alpha: 90,", "alpha: 1.5707963267948966,").replace(
        "theta: 90}", "theta: 0}"
    )
    text = text.replace("lower: -170, upper: 170", "lower: -3, upper: 3")
    text = text.replace("lower: 0.0,  upper: 0.5", "lower: 0.0,  upper: 500")
    path = tmp_path / "mm.yaml"
    path.write_text(text)
    table = load_table(path)
    assert table.links[1].d == pytest.approx(0.1)
    assert table.links[2].a == pytest.approx(0.3)
    assert table.links[1].upper == pytest.approx(0.5)
    assert table.links[0].upper == pytest.approx(3.0)
    assert table.tool[2, 3] == pytest.approx(1e-4)  # 0.1 mm


@pytest.mark.parametrize("name", list(catalog.ARMS))
def test_dump_and_load_round_trip(tmp_path, name):
    table = catalog.arm(name).table
    path = tmp_path / f"{name}.yaml"
    path.write_text(dump_table(table))
    again = load_table(path)
    assert again.convention == table.convention and again.dof == table.dof
    np.testing.assert_allclose(again.lower, table.lower, atol=1e-12)
    np.testing.assert_allclose(again.upper, table.upper, atol=1e-12)
    for q in _random_q(table, 20):
        np.testing.assert_allclose(again.fk(q), table.fk(q), atol=1e-12)


# ---------------------------------------------------------------------- bad input
def _spec(**overrides):
    spec = {
        "name": "arm",
        "convention": "modified",
        "units": {"length": "m", "angle": "deg"},
        "links": [
            {"joint": "revolute", "alpha": 0, "a": 0, "d": 0, "theta": 0},
            {
                "joint": "prismatic",
                "alpha": 90,
                "a": 0,
                "d": 0.1,
                "theta": 0,
                "lower": 0,
                "upper": 1,
            },
        ],
    }
    spec.update(overrides)
    return spec


def _link_spec(index, **changes):
    spec = _spec()
    spec["links"][index].update(changes)
    return spec


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        (_spec(convention="craig"), "unknown convention 'craig'"),
        ({k: v for k, v in _spec().items() if k != "links"}, "missing field 'links'"),
        ({k: v for k, v in _spec().items() if k != "convention"}, "missing field 'convention'"),
        (_link_spec(0, joint="spherical"), "links[0]: unknown joint type 'spherical'"),
        (_link_spec(0, alpha="ninety"), "links[0].alpha: expected a number, got 'ninety'"),
        (_link_spec(0, a=float("nan")), "links[0].a: must be finite"),
        (_link_spec(0, d=float("inf")), "links[0].d: must be finite"),
        (_link_spec(0, lower=10, upper=-10), "lower limit"),
        (_link_spec(1, lower=None), "prismatic joint must have both limits"),
        (_link_spec(0, alfa=3), "links[0]: unknown field 'alfa'"),
        (_link_spec(0, theta=True), "links[0].theta: expected a number"),
        (_spec(units={"length": "inch", "angle": "deg"}), "units.length: unknown unit 'inch'"),
        (_spec(units={"length": "m", "angle": "grad"}), "units.angle: unknown unit 'grad'"),
        (_spec(links=[]), "'links' must be a non-empty list"),
        (_spec(tool={"xyz": [0, 0]}), "tool.xyz: expected a list of 3 numbers"),
        (_spec(tool={"xyz": [0, 0, "x"]}), "tool.xyz[2]: expected a number"),
        (_spec(colour="red"), "unknown field 'colour'"),
    ],
)
def test_bad_tables_name_the_problem(spec, message):
    with pytest.raises(InvalidDHTable) as info:
        table_from_dict(spec)
    assert message in str(info.value)
    assert "\n" not in str(info.value)


def test_missing_column_is_an_error():
    spec = _spec()
    del spec["links"][0]["d"]
    with pytest.raises(InvalidDHTable, match=r"links\[0\]: missing field 'd'"):
        table_from_dict(spec)


def test_yaml_syntax_error_reports_the_line(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("name: x\nconvention: modified\nlinks:\n  - {joint: revolute, alpha: 0\n")
    with pytest.raises(SpecFileError, match=r"YAML syntax error at line \d+"):
        load_table(path)


def test_missing_file(tmp_path):
    with pytest.raises(SpecFileError, match="no such file"):
        load_table(tmp_path / "nope.yaml")


def test_directory_instead_of_file(tmp_path):
    with pytest.raises(SpecFileError, match="is a directory"):
        load_table(tmp_path)


def test_non_mapping_yaml(tmp_path):
    path = tmp_path / "list.yaml"
    path.write_text("- 1\n- 2\n")
    with pytest.raises(InvalidDHTable, match="expected a mapping at the top level"):
        load_table(path)


def test_wrong_number_of_joint_values():
    table = catalog.arm("puma560").table
    with pytest.raises(InvalidDHTable, match="expected 6 joint values, got 5"):
        table.fk(np.zeros(5))
    with pytest.raises(InvalidDHTable, match="finite"):
        table.fk([0, 0, 0, 0, 0, np.nan])


def test_duplicate_joint_names():
    with pytest.raises(InvalidDHTable, match="unique"):
        DHTable(links=(DHLink(name="j"), DHLink(name="j")))


def test_non_rigid_tool_rejected():
    with pytest.raises(InvalidDHTable, match="rigid"):
        DHTable(links=(DHLink(),), tool=np.diag([2.0, 1, 1, 1]))
