"""The CasADi lowering of the expression graph: ``SX`` expressions of a configuration symbol.

One ``SX`` operation per graph node (memoised, so shared nodes stay shared and the same
expression always lowers to the same ``SX`` object), constants as ``SX`` constants and exact
zeros as *structural* zeros of the matrices built (no operation at all). The CasADi mirror
(:mod:`manip.symbolic`) takes its joint and frame poses and its Jacobians from here, so its
expressions are those the numpy and C lowerings evaluate, with the same folded constants.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import casadi as ca

from manip.codegen.graph import Expr, ExprPose, Graph, node_args
from manip.codegen.trace import Trace

__all__ = ["SXPose", "CasadiLowering", "trace_function"]


@dataclass
class SXPose:
    """A pose as ``SX``: rotation 3×3 and translation 3×1 (structural zeros kept).

    Attributes:
        R: Rotation, 3×3 ``SX``.
        p: Translation, 3×1 ``SX`` [m].
    """

    R: ca.SX
    p: ca.SX

    def homogeneous(self) -> ca.SX:
        """The 4×4 homogeneous matrix (``SX``, its last row ``0 0 0 1``)."""
        T = ca.SX(4, 4)
        T[:3, :3] = self.R
        T[:3, 3] = self.p
        T[3, 3] = 1.0
        return T


class CasadiLowering:
    """Lowers expressions of one graph to ``SX`` of one configuration symbol, memoised.

    Not thread-safe (the memo grows in place), like the graph it reads.

    Attributes:
        graph: The expression graph.
        q: The configuration symbol (``SX``, one entry per coordinate).
    """

    def __init__(self, graph: Graph, q: ca.SX) -> None:
        self.graph = graph
        self.q = q
        self._memo: dict[int, ca.SX] = {}

    def node(self, n: int) -> ca.SX:
        """The ``SX`` of node ``n`` (its operands lowered first)."""
        found = self._memo.get(n)
        if found is not None:
            return found
        nodes, memo = self.graph.nodes, self._memo
        stack = [n]
        while stack:  # iterative: chains are deep, recursion limits are not
            m = stack[-1]
            if m in memo:
                stack.pop()
                continue
            node = nodes[m]
            pending = [a for a in node_args(node) if a not in memo]
            if pending:
                stack.extend(pending)
                continue
            memo[m] = _lower(node, memo, self.q)
            stack.pop()
        return memo[n]

    def expr(self, e: Expr) -> ca.SX:
        """The ``SX`` scalar of one expression."""
        if isinstance(e, float):
            return ca.SX(e)
        x = self.node(e[1])
        return x if e[0] > 0 else -x

    def matrix(self, rows: Sequence[Sequence[Expr]]) -> ca.SX:
        """An ``SX`` matrix of expressions; exact zeros are structural."""
        M = ca.SX(len(rows), len(rows[0]) if rows else 0)
        for i, row in enumerate(rows):
            for j, e in enumerate(row):
                if not (isinstance(e, float) and e == 0.0):
                    M[i, j] = self.expr(e)
        return M

    def column(self, entries: Sequence[Expr]) -> ca.SX:
        """An ``SX`` column vector of expressions; exact zeros are structural."""
        return self.matrix([[e] for e in entries])

    def pose(self, pose: ExprPose) -> SXPose:
        """An :class:`SXPose` of an expression pose."""
        return SXPose(self.matrix(pose.R), self.column(pose.p))


def _lower(node: tuple[Any, ...], memo: dict[int, ca.SX], q: ca.SX) -> ca.SX:
    kind = node[0]
    if kind == "q":
        return q[node[1]]
    if kind == "sin":
        return ca.sin(memo[node[1]])
    if kind == "cos":
        return ca.cos(memo[node[1]])
    if kind == "mul":
        return memo[node[1]] * memo[node[2]]
    if kind == "add":
        return memo[node[1]] + memo[node[2]]
    if kind == "sub":
        return memo[node[1]] - memo[node[2]]
    if kind == "scale":
        return node[1] * memo[node[2]]
    if kind == "addc":
        return memo[node[1]] + node[2]
    if kind == "rsubc":
        return node[1] - memo[node[2]]
    raise AssertionError(kind)  # pragma: no cover - the graph has no other kinds


def trace_function(trace: Trace, name: str = "trace") -> ca.Function:
    """A ``casadi.Function`` of a trace: ``q`` (nq) → one dense column per output array, the
    row-major entries of the array for one configuration (16 for a pose, ``6·nv`` for a
    Jacobian), constants included.

    Args:
        trace: A trace from :func:`manip.codegen.trace.trace_frame`.
        name: The Function's name.
    """
    q = ca.SX.sym("q", trace.nq)
    lowering = CasadiLowering(trace.graph, q)
    outs: list[list[Any]] = [[] for _ in trace.arrays]
    for a, _, e in trace.layout():
        outs[a].append(lowering.expr(e))
    columns = [ca.densify(ca.vertcat(*entries)) for entries in outs]
    return ca.Function(name, [q], columns)
