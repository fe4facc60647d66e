"""The numpy lowering of a trace: structure of arrays, one ufunc call per graph node.

Every live node of a :class:`~manip.codegen.trace.Trace` becomes one ufunc call on a
length-``chunk`` array (``out=`` buffers reused once a value is dead), chunk after chunk, so the
working set stays in cache. ≈ 4 M configurations/s for a 7-joint arm's pose on one core, two
thirds of it in numpy's ``sin``/``cos`` (≈ 10 ns per element).
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from typing import Any

import numpy as np

from manip.codegen.graph import node_args
from manip.codegen.trace import Trace
from manip.spatial import FloatArray

__all__ = ["CHUNK", "NumpyProgram"]

#: Configurations per chunk by default (8 k doubles = 64 KiB per array).
CHUNK = 8192

#: An operand: ("s", row) a scratch/input row, ("o", (array, index)) a staging entry, ("c", k).
_Operand = tuple[str, Any]


class NumpyProgram:
    """A trace as a list of ufunc calls on reusable length-``chunk`` buffers.

    Each live node is one ufunc call with ``out=`` a scratch row (rows are reused once their
    value is dead). A node that is an output entry and nothing else is computed straight into
    the ``(chunk, width)`` staging array of its output (its sign folded into the operation where
    possible); each staging array is copied to its result in one block per chunk. Buffers are
    per thread (ufuncs release the GIL), so one program serves several threads.

    Attributes:
        widths: Doubles per configuration of each output array (``trace.widths``).
        columns: The configuration coordinates read.
    """

    def __init__(self, trace: Trace) -> None:
        nodes = trace.graph.nodes
        live = trace.live_nodes()
        last_use: dict[int, int] = {}
        for step, n in enumerate(live):
            for arg in node_args(nodes[n]):
                last_use[arg] = step
        end = len(live)
        targets: dict[int, list[tuple[tuple[int, int], int]]] = {}  # node -> [(entry, sign)]
        self._constants: list[tuple[int, int, float]] = []  # (array, index, value)
        for a, k, e in trace.layout():
            if isinstance(e, float):
                self._constants.append((a, k, e))
            else:
                targets.setdefault(e[1], []).append(((a, k), e[0]))
                last_use[e[1]] = end  # alive until the outputs are written
        self.widths = trace.widths
        self.columns = sorted({nodes[n][1] for n in live if nodes[n][0] == "q"})
        col_slot = {c: k for k, c in enumerate(self.columns)}
        used_later = {arg for n in live for arg in node_args(nodes[n])}
        slot_of: dict[int, _Operand] = {}
        free: list[int] = []
        n_rows = len(self.columns)
        ops: list[tuple[Any, tuple[_Operand, ...], _Operand]] = []
        for step, n in enumerate(live):
            node = nodes[n]
            kind = node[0]
            if kind == "q":
                slot_of[n] = ("s", col_slot[node[1]])
                continue
            args = node_args(node)
            for arg in set(args):  # free before allocating: in-place ufuncs are fine
                if last_use.get(arg) == step and nodes[arg][0] != "q":
                    if slot_of[arg][0] == "s":
                        free.append(slot_of[arg][1])
            direct = targets.get(n)
            sign = 1
            if direct is not None and len(direct) == 1 and n not in used_later:
                entry, sign = direct[0]
                dest: _Operand = ("o", entry)
                del targets[n]
            else:
                if free:
                    row = free.pop()
                else:
                    row = n_rows
                    n_rows += 1
                dest = ("s", row)
            slot_of[n] = dest
            fn, operands, sign = _operation(node, [slot_of[a] for a in args], sign)
            ops.append((fn, operands, dest))
            if sign < 0:
                ops.append((np.negative, (dest,), dest))
        # Outputs not written directly: copies (or negations) at the end.
        for n, entries in targets.items():
            for entry, sign in entries:
                ops.append((np.positive if sign > 0 else np.negative, (slot_of[n],), ("o", entry)))
        self._ops = ops
        self._n_rows = n_rows
        self._local = threading.local()

    def _bind(self, size: int) -> tuple[FloatArray, list[FloatArray], list[tuple[Any, ...]]]:
        """Buffers for a chunk of ``size`` and the ufunc calls bound to them (this thread's)."""
        cache: dict[int, Any] | None = getattr(self._local, "bound", None)
        if cache is None:
            cache = self._local.bound = {}
        bound = cache.get(size)
        if bound is not None:
            return bound
        rows = np.empty((self._n_rows, size))
        stages = [np.empty((size, width)) for width in self.widths]
        for a, k, value in self._constants:
            stages[a][:, k] = value

        def resolve(operand: _Operand) -> Any:
            kind, where = operand
            if kind == "s":
                return rows[where]
            if kind == "o":
                return stages[where[0]][:, where[1]]
            return where

        calls = [
            (fn, tuple(resolve(a) for a in args), resolve(dest)) for fn, args, dest in self._ops
        ]
        bound = (rows, stages, calls)
        if len(cache) > 3:  # the full chunk, a tail or two
            cache.clear()
        cache[size] = bound
        return bound

    def run(self, Q: FloatArray, outs: Sequence[FloatArray], chunk: int | None = None) -> None:
        """Evaluate the rows of ``Q`` into ``outs``.

        Args:
            Q: Configurations, C-contiguous ``(N, nq)`` float64.
            outs: One C-contiguous float64 array per output group of the trace, each of
                ``N · width`` doubles (e.g. ``(N, 4, 4)`` for a pose).
            chunk: Configurations per chunk (default :data:`CHUNK`).
        """
        n = Q.shape[0]
        if n == 0:
            return
        views = [out.reshape(n, width) for out, width in zip(outs, self.widths)]
        size = min(chunk or CHUNK, n)
        every = self.columns == list(range(Q.shape[1]))
        ncol = len(self.columns)
        for start in range(0, n, size):
            stop = min(start + size, n)
            rows, stages, calls = self._bind(stop - start)
            if ncol == 0:
                pass
            elif every:
                rows[:ncol] = Q[start:stop].T
            else:
                for k, c in enumerate(self.columns):
                    rows[k] = Q[start:stop, c]
            for fn, args, dest in calls:
                fn(*args, out=dest)
            for view, stage in zip(views, stages):
                view[start:stop] = stage


def _operation(
    node: tuple[Any, ...], ref: list[_Operand], sign: int
) -> tuple[Any, tuple[_Operand, ...], int]:
    """The ufunc and operands of one node, the output's sign folded in where possible; the
    sign left to apply (by a negation) is returned."""
    kind = node[0]
    if kind == "sin":
        return np.sin, (ref[0],), sign
    if kind == "cos":
        return np.cos, (ref[0],), sign
    if kind == "mul":
        return np.multiply, (ref[0], ref[1]), sign
    if kind == "add":
        return np.add, (ref[0], ref[1]), sign
    if kind == "sub":
        if sign < 0:
            return np.subtract, (ref[1], ref[0]), 1
        return np.subtract, (ref[0], ref[1]), 1
    if kind == "scale":
        return np.multiply, (ref[0], ("c", float(node[1]) * sign)), 1
    if kind == "addc":  # a + k; −(a + k) = (−k) − a
        if sign > 0:
            return np.add, (ref[0], ("c", float(node[2]))), 1
        return np.subtract, (("c", -float(node[2])), ref[0]), 1
    if kind == "rsubc":  # k − a; −(k − a) = a + (−k)
        if sign > 0:
            return np.subtract, (("c", float(node[1])), ref[0]), 1
        return np.add, (ref[0], ("c", -float(node[1]))), 1
    raise AssertionError(kind)  # pragma: no cover - the graph has no other kinds
