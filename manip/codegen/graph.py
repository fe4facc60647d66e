"""The expression graph every code generator lowers: hash-consed, constant-folded, signed.

An expression (:data:`Expr`) is either a Python ``float`` (a constant) or a signed reference
``(sign, node)``: ``sign`` is ±1 and ``node`` an index into :attr:`Graph.nodes`. Signs are
carried on the references, never computed, so ``−a`` costs nothing until an output needs it.
Nodes are created in topological order (a node only refers to earlier ones) and are unique
(building the same node twice returns the first), so shared subexpressions are shared for free.

Node forms (operands are node indices, ``k`` a float):

=================  =====================================================================
``("q", j)``       coordinate ``j`` of the configuration
``("sin", a)``     ``sin(a)``; ``("cos", a)`` likewise
``("mul", a, b)``  ``a · b`` (``a <= b``)
``("scale", k, a)`` ``k · a`` with ``k > 0``, ``k != 1``
``("add", a, b)``  ``a + b`` (``a <= b``); ``("sub", a, b)`` is ``a − b``
``("addc", a, k)`` ``a + k`` (``k != 0``); ``("rsubc", k, a)`` is ``k − a``
=================  =====================================================================

Folding: products with a zero constant vanish, unit factors and signs cost nothing, nested
scales merge, ``a − a`` is 0 and ``a + a`` is ``2 · a``. Constants within :data:`SNAP` of 0 or
±1 are snapped by :func:`snap` (the one place manip decides that ``2.2e-16`` is zero).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["SNAP", "Expr", "Graph", "ExprPose", "snap", "node_args", "live_nodes", "rotation"]

#: Coefficients this close to 0 or ±1 are treated as exactly 0 or ±1 (the ``2.2e-16`` left by
#: ``rpy="-1.5708 0 0"`` in a URDF); this changes a pose by well under ``1e-13`` for metre-sized
#: arms.
SNAP = 1e-14

#: A constant or a signed node reference ``(sign, node index)``.
Expr = float | tuple[int, int]


def snap(x: float) -> float:
    """``x`` as a float, snapped to 0 or ±1 when within :data:`SNAP` of it."""
    x = float(x)
    if abs(x) < SNAP:
        return 0.0
    if abs(x - 1.0) < SNAP:
        return 1.0
    if abs(x + 1.0) < SNAP:
        return -1.0
    return x


class Graph:
    """A hash-consed expression graph with constant folding (see the module docs).

    Attributes:
        nodes: The nodes in creation (topological) order.
    """

    def __init__(self) -> None:
        self.nodes: list[tuple[Any, ...]] = []
        self._index: dict[tuple[Any, ...], int] = {}

    def _node(self, key: tuple[Any, ...]) -> int:
        found = self._index.get(key)
        if found is None:
            found = len(self.nodes)
            self.nodes.append(key)
            self._index[key] = found
        return found

    def q(self, j: int) -> Expr:
        """Coordinate ``j`` of the configuration."""
        return (1, self._node(("q", j)))

    def sin(self, x: Expr) -> Expr:
        """``sin(x)`` (folded for constants; ``sin(−a) = −sin(a)``)."""
        if isinstance(x, float):
            return snap(np.sin(x))
        s, n = x
        return (s, self._node(("sin", n)))

    def cos(self, x: Expr) -> Expr:
        """``cos(x)`` (folded for constants; ``cos(−a) = cos(a)``)."""
        if isinstance(x, float):
            return snap(np.cos(x))
        return (1, self._node(("cos", x[1])))

    def neg(self, x: Expr) -> Expr:
        """``−x`` (a sign flip, no node)."""
        if isinstance(x, float):
            return -x
        return (-x[0], x[1])

    def mul(self, x: Expr, y: Expr) -> Expr:
        """``x · y``."""
        if isinstance(x, float):
            return x * y if isinstance(y, float) else self._scale(x, y)
        if isinstance(y, float):
            return self._scale(y, x)
        a, b = sorted((x[1], y[1]))
        return (x[0] * y[0], self._node(("mul", a, b)))

    def _scale(self, k: float, y: tuple[int, int]) -> Expr:
        """``k · y`` for a constant ``k``."""
        if k == 0.0:
            return 0.0
        sign = y[0] if k > 0 else -y[0]
        k = abs(k)
        if k == 1.0:
            return (sign, y[1])
        inner = self.nodes[y[1]]
        if inner[0] == "scale":  # k·(k'·a) = (k k')·a
            k = k * inner[1]
            if k == 1.0:
                return (sign, inner[2])
            return (sign, self._node(("scale", k, inner[2])))
        return (sign, self._node(("scale", k, y[1])))

    def add(self, x: Expr, y: Expr) -> Expr:
        """``x + y``."""
        if isinstance(x, float):
            return x + y if isinstance(y, float) else self._add_constant(y, x)
        if isinstance(y, float):
            return self._add_constant(x, y)
        (sx, nx), (sy, ny) = x, y
        if sx == sy:
            if nx == ny:
                return (sx, self._node(("scale", 2.0, nx)))
            a, b = sorted((nx, ny))
            return (sx, self._node(("add", a, b)))
        if nx == ny:
            return 0.0
        if sx > 0:
            return (1, self._node(("sub", nx, ny)))
        return (1, self._node(("sub", ny, nx)))

    def _add_constant(self, x: tuple[int, int], k: float) -> Expr:
        """``x + k`` for a constant ``k``."""
        if k == 0.0:
            return x
        if x[0] > 0:
            return (1, self._node(("addc", x[1], k)))
        return (1, self._node(("rsubc", k, x[1])))  # −a + k = k − a

    def sub(self, x: Expr, y: Expr) -> Expr:
        """``x − y``."""
        return self.add(x, self.neg(y))

    def dot(self, xs: Sequence[Expr], ys: Sequence[Expr]) -> Expr:
        """``Σ xs[i] · ys[i]``, accumulated left to right."""
        total: Expr = 0.0
        for x, y in zip(xs, ys):
            total = self.add(total, self.mul(x, y))
        return total

    def cross(self, u: Sequence[Expr], v: Sequence[Expr]) -> list[Expr]:
        """``u × v`` of two 3-vectors."""
        return [
            self.add(
                self.mul(u[(i + 1) % 3], v[(i + 2) % 3]),
                self.neg(self.mul(u[(i + 2) % 3], v[(i + 1) % 3])),
            )
            for i in range(3)
        ]


def node_args(node: tuple[Any, ...]) -> tuple[int, ...]:
    """The node indices a node reads (its operands)."""
    kind = node[0]
    if kind == "q":
        return ()
    if kind in ("sin", "cos", "addc"):
        return (node[1],)
    if kind in ("scale", "rsubc"):
        return (node[2],)
    return (node[1], node[2])


def live_nodes(graph: Graph, outputs: Iterable[Any]) -> list[int]:
    """Indices of the nodes ``outputs`` (expressions; constants ignored) depend on, in
    topological (creation) order."""
    nodes = graph.nodes
    needed = {e[1] for e in outputs if not isinstance(e, float)}
    for n in range(len(nodes) - 1, -1, -1):
        if n in needed:
            needed.update(node_args(nodes[n]))
    return sorted(needed)


@dataclass
class ExprPose:
    """A rigid transform whose 12 entries are expressions: rotation ``R[i][j]``, translation
    ``p[i]``."""

    R: list[list[Expr]]
    p: list[Expr]

    @staticmethod
    def constant(rotation: Any, translation: Any) -> ExprPose:
        """A constant pose, every coefficient :func:`snap`-ped."""
        R: list[list[Expr]] = [[snap(rotation[i, j]) for j in range(3)] for i in range(3)]
        p: list[Expr] = [snap(translation[i]) for i in range(3)]
        return ExprPose(R, p)

    @staticmethod
    def identity() -> ExprPose:
        """The identity."""
        return ExprPose([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], [0.0, 0.0, 0.0])

    def compose(self, g: Graph, other: ExprPose) -> ExprPose:
        """``self · other``."""
        cols = [[other.R[k][j] for k in range(3)] for j in range(3)]
        R = [[g.dot(self.R[i], cols[j]) for j in range(3)] for i in range(3)]
        p = [g.add(g.dot(self.R[i], other.p), self.p[i]) for i in range(3)]
        return ExprPose(R, p)

    def column(self, k: int) -> list[Expr]:
        """Column ``k`` of the rotation."""
        return [self.R[i][k] for i in range(3)]

    def entries(self) -> list[Expr]:
        """The 12 entries of the top 3×4 of the homogeneous matrix, row-major."""
        return [self.R[i][j] if j < 3 else self.p[i] for i in range(3) for j in range(4)]


def rotation(g: Graph, axis: Sequence[float], c: Expr, s: Expr) -> list[list[Expr]]:
    """Rotation by the angle of cosine ``c`` and sine ``s`` about the unit ``axis`` (its
    coefficients snapped): a signed coordinate axis costs nothing, any other axis is Rodrigues'
    ``c·I + s·[a]× + (1 − c)·a aᵀ`` as in ``pinocchio::toRotationMatrix``."""
    a = [snap(x) for x in axis]
    unit = [i for i in range(3) if a[i] != 0.0]
    if len(unit) == 1 and abs(a[unit[0]]) == 1.0:
        i = unit[0]
        j, k = (i + 1) % 3, (i + 2) % 3
        sgn = a[i]
        R: list[list[Expr]] = [[0.0] * 3 for _ in range(3)]
        R[i][i] = 1.0
        R[j][j] = c
        R[k][k] = c
        R[k][j] = g.mul(sgn, s)
        R[j][k] = g.mul(-sgn, s)
        return R
    t = g.add(1.0, g.neg(c))
    cross = [[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]]
    R = [[0.0] * 3 for _ in range(3)]
    for i in range(3):
        for j in range(3):
            v = g.mul(t, a[i] * a[j])
            v = g.add(v, g.mul(s, cross[i][j]))
            if i == j:
                v = g.add(v, c)
            R[i][j] = v
    return R
