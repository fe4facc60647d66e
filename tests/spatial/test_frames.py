"""Tests of manip.spatial.frames: transform equations (2.48–2.53), the bolt (fig. 2.16),
standard frames, frame graphs."""

from __future__ import annotations

import numpy as np
import pytest

from manip import spatial as sp
from manip.errors import FrameGraphError, InvalidInput, NotARotation

from .helpers import DEG, random_transform

# ---------------------------------------------------------------------------------------------
# Transform equations (2.48–2.53), the bolt (fig. 2.16), standard frames, frame graphs
# ---------------------------------------------------------------------------------------------


def bolt_frames() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    T_B_T = sp.transform(sp.rpy_to_matrix(0.1, np.pi, 0.4), [0.55, 0.10, 0.30])  # tool in base
    T_B_S = sp.transform(sp.rot_z(20 * DEG), [0.60, -0.20, 0.05])  # table in base
    T_S_G = sp.transform(sp.rot_x(np.pi), [0.05, 0.25, 0.02])  # bolt in table (pointing down)
    return T_B_T, T_B_S, T_S_G


def test_bolt_transform_equation() -> None:
    T_B_T, T_B_S, T_S_G = bolt_frames()
    expected = np.linalg.inv(T_B_T) @ T_B_S @ T_S_G  # ^T_G T = (^B_T T)^-1 ^B_S T ^S_G T
    np.testing.assert_allclose(sp.goal_in_tool(T_B_T, T_B_S, T_S_G), expected, atol=1e-14)
    T_T_G = sp.solve_transform_equation([T_B_T, None], [T_B_S, T_S_G])
    np.testing.assert_allclose(T_T_G, expected, atol=1e-14)
    np.testing.assert_allclose(T_B_T @ T_T_G, T_B_S @ T_S_G, atol=1e-14)  # the loop closes
    graph = sp.FrameGraph([("B", "T", T_B_T), ("B", "S", T_B_S), ("S", "G", T_S_G)])
    assert graph.path("T", "G") == ["T", "B", "S", "G"]
    np.testing.assert_allclose(graph.transform("T", "G"), expected, atol=1e-14)
    np.testing.assert_allclose(graph.get("T", "G"), expected, atol=1e-14)
    np.testing.assert_allclose(graph.solve_loop("T", "G"), expected, atol=1e-14)
    np.testing.assert_allclose(graph.transform("G", "T"), np.linalg.inv(expected), atol=1e-14)
    # the bolt's origin, seen from the hand, is where T_T_G puts it
    P_T = sp.apply_transform(graph.transform("T", "B"), (T_B_S @ T_S_G)[:3, 3])
    np.testing.assert_allclose(P_T, expected[:3, 3], atol=1e-14)


@pytest.mark.parametrize(
    ("side", "pos"), [("left", 0), ("left", 1), ("left", 2), ("right", 0), ("right", 2)]
)
def test_solve_transform_equation_any_position(side: str, pos: int) -> None:
    rng = np.random.default_rng(8)
    left = [random_transform(rng) for _ in range(3)]
    right_head = [random_transform(rng) for _ in range(2)]
    # choose the last right factor so that both sides are equal, then hide one factor
    right = [
        *right_head,
        sp.invert_transform(right_head[0] @ right_head[1]) @ left[0] @ left[1] @ left[2],
    ]
    hidden = (left if side == "left" else right)[pos]
    eq = {"left": list(left), "right": list(right)}
    eq[side][pos] = None
    np.testing.assert_allclose(
        sp.solve_transform_equation(eq["left"], eq["right"]), hidden, atol=1e-12
    )


def test_solve_transform_equation_errors() -> None:
    T = sp.translation([1.0, 0.0, 0.0])
    for left, right in (([T], [T]), ([None, T], [None])):
        with pytest.raises(sp.TransformEquationError, match="exactly one unknown"):
            sp.solve_transform_equation(left, right)
    with pytest.raises(FrameGraphError):
        sp.solve_transform_equation([], [])
    with pytest.raises(InvalidInput, match=r"right\[1\]"):
        sp.solve_transform_equation([None], [T, np.eye(3)])


def test_standard_frames_tool_and_wrist() -> None:
    rng = np.random.default_rng(9)
    T_B_S, T_S_G, T_W_T, T_B_W = (random_transform(rng) for _ in range(4))
    np.testing.assert_allclose(
        sp.tool_in_station(T_B_S, T_B_W, T_W_T), np.linalg.inv(T_B_S) @ T_B_W @ T_W_T, atol=1e-13
    )
    W = sp.wrist_for_goal(T_B_S, T_S_G, T_W_T)
    np.testing.assert_allclose(W, T_B_S @ T_S_G @ np.linalg.inv(T_W_T), atol=1e-13)
    # with the wrist there, the tool is at the goal: ^S_T T = ^S_G T
    np.testing.assert_allclose(sp.tool_in_station(T_B_S, W, T_W_T), T_S_G, atol=1e-13)
    graph = sp.FrameGraph([("B", "S", T_B_S), ("B", "W", W), ("W", "T", T_W_T)])
    np.testing.assert_allclose(graph.transform("S", "T"), T_S_G, atol=1e-13)


def test_frame_graph_directions_and_chains() -> None:
    rng = np.random.default_rng(10)
    T_A_B, T_B_C, T_D_C = (random_transform(rng) for _ in range(3))
    g = sp.FrameGraph()
    g.add("A", "B", T_A_B)
    g.add("B", "C", T_B_C)
    g.add("D", "C", T_D_C)
    assert g.frames == ["A", "B", "C", "D"]
    assert g.edges == [("A", "B"), ("B", "C"), ("D", "C")]
    assert "C" in g and "Z" not in g and len(g) == 4
    np.testing.assert_allclose(g.transform("A", "B"), T_A_B, atol=0.0)  # ^A_B T: B seen in A
    np.testing.assert_allclose(g.transform("B", "A"), np.linalg.inv(T_A_B), atol=1e-14)
    np.testing.assert_array_equal(g.transform("C", "C"), np.eye(4))
    np.testing.assert_allclose(
        g.transform("A", "D"), T_A_B @ T_B_C @ np.linalg.inv(T_D_C), atol=1e-13
    )
    g.add("A", "B", T_B_C, replace=True)
    np.testing.assert_allclose(g.transform("A", "B"), T_B_C, atol=0.0)
    assert g.edges == [("A", "B"), ("B", "C"), ("D", "C")]


def test_frame_graph_errors() -> None:
    g = sp.FrameGraph([("base", "link1", sp.translation([0, 0, 1])), ("cam", "marker", np.eye(4))])
    with pytest.raises(
        FrameGraphError,
        match=r"unknown frame 'lnk1'; did you mean link1\?.*known frames: base, link1, cam, marker",
    ):
        g.transform("base", "lnk1")
    with pytest.raises(
        FrameGraphError, match="no chain of known transforms connects 'base' and 'cam'"
    ):
        g.transform("base", "cam")
    with pytest.raises(FrameGraphError, match="already joined"):
        g.add("link1", "base", np.eye(4))
    g.add("link1", "cam", np.eye(4))
    with pytest.raises(FrameGraphError, match="would close the loop"):
        g.add("base", "marker", np.eye(4))
    with pytest.raises(FrameGraphError, match="not an unknown link"):
        g.solve_loop("base", "link1")
    with pytest.raises(InvalidInput, match="must differ"):
        g.add("x", "x", np.eye(4))
    with pytest.raises(InvalidInput, match="parent must be a non-empty frame name"):
        g.add("", "x", np.eye(4))
    with pytest.raises(NotARotation):
        g.add("x", "y", np.diag([1.0, 1.0, -1.0, 1.0]))
    with pytest.raises(FrameGraphError, match="none yet"):
        sp.FrameGraph().transform("a", "b")
