"""Transform equations and frame graphs (REFERENCE ch. 2, Craig 2.48–2.53; ch. 3 frames).

Solving a transform equation for its one unknown factor (2.48–2.53, the bolt of fig. 2.16),
Craig's standard frames (ch. 3: tool in station, wrist for a goal), and :class:`FrameGraph`,
which chains known transforms (2.41) and their inverses (2.45) between named frames.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Sequence
from difflib import get_close_matches

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import FrameGraphError, InvalidInput, TransformEquationError
from manip.spatial.checks import check_transform
from manip.spatial.transforms import compose, invert_transform
from manip.spatial.types import FloatArray

__all__ = [
    "FrameGraph",
    "goal_in_tool",
    "solve_transform_equation",
    "tool_in_station",
    "wrist_for_goal",
]


def solve_transform_equation(
    left: Sequence[ArrayLike | None], right: Sequence[ArrayLike | None]
) -> FloatArray:
    """Solve ``A1 A2 … An = B1 B2 … Bm`` for its one unknown factor, marked ``None`` (2.48–2.53).

    With the unknown ``X`` at position p on the left, ``X = (A1…A(p−1))⁻¹ (B1…Bm) (A(p+1)…An)⁻¹``
    (inverses by 2.45), and symmetrically on the right. The bolt of fig. 2.16:
    ``solve_transform_equation([T_B_T, None], [T_B_S, T_S_G])`` is ``^T_G T``.

    Args:
        left: Factors of the left-hand product, 4×4 transforms or ``None`` for the unknown.
        right: Factors of the right-hand product, likewise.

    Returns:
        The unknown transform.

    Raises:
        TransformEquationError: Not exactly one ``None`` among all factors.
        InvalidInput: A factor is not a homogeneous transform (the factor is named).
    """
    sides = {"left": list(left), "right": list(right)}
    unknowns = [(side, i) for side, fs in sides.items() for i, f in enumerate(fs) if f is None]
    if len(unknowns) != 1:
        raise TransformEquationError(
            f"a transform equation needs exactly one unknown factor (None), got {len(unknowns)}"
        )
    side, pos = unknowns[0]
    other = "right" if side == "left" else "left"
    checked: dict[str, list[FloatArray]] = {}  # the known factors (the unknown left out)
    for name, fs in sides.items():
        checked[name] = [
            check_transform(f, name=f"{name}[{i}]") for i, f in enumerate(fs) if f is not None
        ]
    before = compose(*checked[side][:pos])
    after = compose(*checked[side][pos:])
    known = compose(*checked[other])
    return invert_transform(before) @ known @ invert_transform(after)


def goal_in_tool(T_B_T: ArrayLike, T_B_S: ArrayLike, T_S_G: ArrayLike) -> FloatArray:
    """The bolt relative to the hand (fig. 2.16): ``^T_G T = (^B_T T)⁻¹ ^B_S T ^S_G T``.

    Args:
        T_B_T: ``^B_T T``, tool {T} in base {B}.
        T_B_S: ``^B_S T``, station/table {S} in base {B}.
        T_S_G: ``^S_G T``, goal/bolt {G} in station {S}.

    Returns:
        ``^T_G T``.
    """
    return solve_transform_equation(
        [check_transform(T_B_T, name="T_B_T"), None],
        [check_transform(T_B_S, name="T_B_S"), check_transform(T_S_G, name="T_S_G")],
    )


def tool_in_station(T_B_S: ArrayLike, T_B_W: ArrayLike, T_W_T: ArrayLike) -> FloatArray:
    """Where is the tool (Craig's standard frames, ch. 3): ``^S_T T = (^B_S T)⁻¹ ^B_W T ^W_T T``.

    Args:
        T_B_S: ``^B_S T``, station {S} in base {B}.
        T_B_W: ``^B_W T``, wrist {W} in base {B} (the arm's forward kinematics).
        T_W_T: ``^W_T T``, tool {T} in wrist {W}.

    Returns:
        ``^S_T T``.
    """
    T_B_S = check_transform(T_B_S, name="T_B_S")
    T_B_W = check_transform(T_B_W, name="T_B_W")
    T_W_T = check_transform(T_W_T, name="T_W_T")
    return invert_transform(T_B_S) @ T_B_W @ T_W_T


def wrist_for_goal(T_B_S: ArrayLike, T_S_G: ArrayLike, T_W_T: ArrayLike) -> FloatArray:
    """Wrist pose that puts the tool at the goal (ch. 3): ``^B_W T = ^B_S T ^S_T T (^W_T T)⁻¹``.

    The tool is placed at the goal, ``^S_T T = ^S_G T``; the result is what inverse kinematics
    must reach.

    Args:
        T_B_S: ``^B_S T``, station {S} in base {B}.
        T_S_G: ``^S_G T``, goal {G} in station {S}.
        T_W_T: ``^W_T T``, tool {T} in wrist {W}.

    Returns:
        ``^B_W T``.
    """
    T_B_S = check_transform(T_B_S, name="T_B_S")
    T_S_G = check_transform(T_S_G, name="T_S_G")
    T_W_T = check_transform(T_W_T, name="T_W_T")
    return T_B_S @ T_S_G @ invert_transform(T_W_T)


class FrameGraph:
    """Named frames joined by known transforms; any relative pose by chaining them (2.41, 2.45).

    Each edge ``add("B", "S", T_B_S)`` stores ``^B_S T`` and its inverse ``^S_B T``.
    ``transform(from_frame, to_frame)`` returns ``^from_to T``, the pose of ``to_frame`` expressed
    in ``from_frame`` (maps points in ``to_frame`` to ``from_frame``), by a breadth-first search
    for the chain of edges between them. The graph is kept a forest (no loops) so that every
    relative pose is unique; the unknown link that would close a loop is what
    :meth:`solve_loop` computes.

    Example (the bolt of fig. 2.16)::

        g = FrameGraph()
        g.add("B", "T", T_B_T)
        g.add("B", "S", T_B_S)
        g.add("S", "G", T_S_G)
        g.transform("T", "G")    # ^T_G T = (^B_T T)⁻¹ ^B_S T ^S_G T, chain T → B → S → G
    """

    def __init__(self, edges: Iterable[tuple[str, str, ArrayLike]] = ()) -> None:
        """Create a graph, optionally with edges ``(parent, child, T_parent_child)``.

        Args:
            edges: Initial edges, added in order with :meth:`add`.
        """
        self._adjacent: dict[str, dict[str, FloatArray]] = {}
        self._edges: list[tuple[str, str]] = []
        for parent, child, T in edges:
            self.add(parent, child, T)

    @property
    def frames(self) -> list[str]:
        """Frame names in the order they were first added."""
        return list(self._adjacent)

    @property
    def edges(self) -> list[tuple[str, str]]:
        """``(parent, child)`` pairs as added."""
        return list(self._edges)

    def __contains__(self, frame: object) -> bool:
        return frame in self._adjacent

    def __len__(self) -> int:
        return len(self._adjacent)

    def __repr__(self) -> str:
        edges = ", ".join(f"{p}→{c}" for p, c in self._edges)
        return f"FrameGraph({edges})"

    @staticmethod
    def _check_name(frame: object, name: str) -> str:
        if not isinstance(frame, str) or not frame:
            raise InvalidInput(f"{name} must be a non-empty frame name, got {frame!r}")
        return frame

    def _require(self, frame: str, name: str) -> None:
        self._check_name(frame, name)
        if frame not in self._adjacent:
            known = self.frames
            close = get_close_matches(frame, known, n=3, cutoff=0.5)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            listing = ", ".join(known) if known else "none yet"
            raise FrameGraphError(f"unknown frame {frame!r}{hint} (known frames: {listing})")

    def add(
        self, parent: str, child: str, T_parent_child: ArrayLike, *, replace: bool = False
    ) -> None:
        """Add the known transform ``^parent_child T`` (and so its inverse ``^child_parent T``).

        Args:
            parent: Frame the transform is expressed in.
            child: Frame whose pose it is.
            T_parent_child: ``^parent_child T``; translation in [m].
            replace: Overwrite an existing direct edge between the two frames.

        Raises:
            FrameGraphError: An edge between the frames exists (and not ``replace``), or the two
                frames are already connected through other frames (the edge would close a loop).
            InvalidInput: Bad names (empty, equal) or ``T_parent_child`` is not a transform.
        """
        self._check_name(parent, "parent")
        self._check_name(child, "child")
        if parent == child:
            raise InvalidInput(f"parent and child must differ, both are {parent!r}")
        T = check_transform(T_parent_child, name="T_parent_child")
        direct = parent in self._adjacent and child in self._adjacent[parent]
        if direct and not replace:
            raise FrameGraphError(
                f"frames {parent!r} and {child!r} are already joined by an edge; "
                "pass replace=True to overwrite it"
            )
        if not direct and parent in self._adjacent and child in self._adjacent:
            chain = self._path(parent, child)
            if chain is not None:
                raise FrameGraphError(
                    f"adding {parent!r}→{child!r} would close the loop {' → '.join(chain)} → "
                    f"{parent}; the graph keeps one chain between any two frames, use "
                    f"solve_loop({parent!r}, {child!r}) for the loop-closing transform"
                )
        self._adjacent.setdefault(parent, {})[child] = T
        self._adjacent.setdefault(child, {})[parent] = invert_transform(T)
        if not direct:
            self._edges.append((parent, child))
        else:  # keep the recorded direction of the replaced edge consistent with the new one
            self._edges = [
                (parent, child) if {p, c} == {parent, child} else (p, c) for p, c in self._edges
            ]

    def _path(self, start: str, goal: str) -> list[str] | None:
        previous: dict[str, str | None] = {start: None}
        queue = deque([start])
        while queue:
            frame = queue.popleft()
            if frame == goal:
                chain = [goal]
                while (before := previous[chain[-1]]) is not None:
                    chain.append(before)
                return chain[::-1]
            for neighbour in self._adjacent[frame]:
                if neighbour not in previous:
                    previous[neighbour] = frame
                    queue.append(neighbour)
        return None

    def path(self, from_frame: str, to_frame: str) -> list[str]:
        """The chain of frames from ``from_frame`` to ``to_frame`` (both included).

        Args:
            from_frame: Start frame.
            to_frame: End frame.

        Returns:
            Frame names along the chain of known edges.

        Raises:
            FrameGraphError: Unknown frame (the message lists the known ones) or no chain.
        """
        self._require(from_frame, "from_frame")
        self._require(to_frame, "to_frame")
        chain = self._path(from_frame, to_frame)
        if chain is None:
            raise FrameGraphError(
                f"no chain of known transforms connects {from_frame!r} and {to_frame!r} "
                f"({from_frame!r} reaches: {', '.join(sorted(self._component(from_frame)))})"
            )
        return chain

    def _component(self, frame: str) -> set[str]:
        seen = {frame}
        queue = deque([frame])
        while queue:
            for neighbour in self._adjacent[queue.popleft()]:
                if neighbour not in seen:
                    seen.add(neighbour)
                    queue.append(neighbour)
        return seen

    def transform(self, from_frame: str, to_frame: str) -> FloatArray:
        """``^from_to T``: the pose of ``to_frame`` expressed in ``from_frame`` (2.41).

        ``graph.transform("B", "G")`` is ``^B_G T``, mapping ``^G P`` to ``^B P``; it is the
        product of the edge transforms along :meth:`path` ``(from_frame, to_frame)``.

        Args:
            from_frame: Reference frame (upper-left index of ``^A_B T``).
            to_frame: Described frame (lower-left index).

        Returns:
            The 4×4 transform (identity when the frames are equal).

        Raises:
            FrameGraphError: Unknown frame or no chain between the frames.
        """
        chain = self.path(from_frame, to_frame)
        T = np.eye(4)
        for a, b in zip(chain[:-1], chain[1:], strict=True):
            T = T @ self._adjacent[a][b]
        return T

    get = transform
    """Alias of :meth:`transform`: ``graph.get("B", "G")`` is ``^B_G T``."""

    def solve_loop(self, from_frame: str, to_frame: str) -> FloatArray:
        """Solve a loop's transform equation for its unknown link ``^from_to T`` (2.48–2.53).

        The known edges form the rest of the loop; the unknown link joins ``from_frame`` and
        ``to_frame``, so it is the chain of the others: for the bolt (edges B→T, B→S, S→G),
        ``solve_loop("T", "G") = (^B_T T)⁻¹ ^B_S T ^S_G T``.

        Args:
            from_frame: Frame the unknown transform is expressed in.
            to_frame: Frame whose pose is unknown.

        Returns:
            ``^from_to T``.

        Raises:
            FrameGraphError: Unknown frame, no chain (the loop is not closed by known edges), or
                the frames are equal or already directly joined (there is no unknown link).
        """
        self._require(from_frame, "from_frame")
        self._require(to_frame, "to_frame")
        if from_frame == to_frame or to_frame in self._adjacent[from_frame]:
            raise FrameGraphError(
                f"{from_frame!r} → {to_frame!r} is not an unknown link of a loop: "
                "the frames are equal or already joined by a known edge"
            )
        return self.transform(from_frame, to_frame)
