"""The C lowering of a trace: straight-line statements, and a batch kernel that vectorises.

:func:`c_point_statements` writes a trace as C statements for one configuration (one ``const
double t<k>`` per live node, constants as exact literals); generated code with its own loop
(the batch IK kernel) embeds them. :func:`batch_source` writes the whole batch kernel: it copies
a block of configurations into one array per coordinate (structure of arrays), then runs the
straight-line computation over the block in a loop the compiler vectorises, including
``sin``/``cos`` through glibc's vector math library (libmvec, declared ``simd`` in the source
when ``MANIP_SIMD_MATH`` is defined; see :data:`manip.codegen.toolchain.VECTOR_FLAGS`).

Why not CasADi's ``CodeGenerator`` for this: its calling convention (argument, result and work
arrays through pointers, one call per configuration) leaves nothing to vectorise. Measured with
``benchmarks/bench_fk.py --variants`` (100 k Panda poses, one core): CasADi's code for the same
folded expressions called from a C loop ≈ 7.6 M/s, this kernel built with plain ``-O2`` ≈ 8.8 M/s,
and as shipped (block layout, vector ``sin``/``cos``) ≈ 40–60 M/s.

Entry points of a batch kernel (see :func:`batch_source`): one output array (a pose): ``void
manip_fk_batch(const double *Q, double *out, ptrdiff_t n)``; several (a pose and a Jacobian):
``void manip_batch(const double *Q, double *const *outs, ptrdiff_t n)``; and ``int
manip_fk_abi(void)`` returning :data:`ABI`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from manip.codegen.trace import Trace

__all__ = [
    "ABI",
    "C_BLOCK",
    "ENTRY_SINGLE",
    "ENTRY_MULTI",
    "ABI_SYMBOL",
    "c_literal",
    "c_block",
    "c_node_expression",
    "c_point_statements",
    "entry_name",
    "batch_source",
]

#: Bumped whenever the emitted batch kernel or its calling convention changes.
ABI = 2

#: Configurations per block of the batch kernel (fewer for models with many coordinates).
C_BLOCK = 256

#: Entry point of a one-array (pose) batch kernel.
ENTRY_SINGLE = "manip_fk_batch"
#: Entry point of a several-array (pose + Jacobian) batch kernel.
ENTRY_MULTI = "manip_batch"
#: The function returning :data:`ABI`.
ABI_SYMBOL = "manip_fk_abi"


def c_literal(x: float) -> str:
    """``x`` as a C double literal that reads back exactly (``repr`` digits, ``.0`` added)."""
    text = repr(float(x))
    return text if ("." in text or "e" in text or "n" in text) else text + ".0"


def c_block(ncols: int, block: int = C_BLOCK) -> int:
    """Configurations per block of the batch kernel: the transposed inputs stay under 16 KiB."""
    return max(16, min(block, (2048 // max(ncols, 1)) // 16 * 16))


def entry_name(trace: Trace) -> str:
    """The C entry point of a trace's batch kernel (see :func:`batch_source`)."""
    return ENTRY_SINGLE if len(trace.arrays) == 1 else ENTRY_MULTI


def c_node_expression(node: tuple[Any, ...], q_ref: str) -> str:
    """The C expression of one graph node; operands are the variables ``t<index>`` and a
    coordinate node reads ``q_ref``."""
    kind = node[0]
    if kind == "q":
        return q_ref
    if kind == "sin":
        return f"sin(t{node[1]})"
    if kind == "cos":
        return f"cos(t{node[1]})"
    if kind == "mul":
        return f"t{node[1]} * t{node[2]}"
    if kind == "add":
        return f"t{node[1]} + t{node[2]}"
    if kind == "sub":
        return f"t{node[1]} - t{node[2]}"
    if kind == "scale":
        return f"{c_literal(node[1])} * t{node[2]}"
    if kind == "addc":
        return f"t{node[1]} + {c_literal(node[2])}"
    if kind == "rsubc":
        return f"{c_literal(node[1])} - t{node[2]}"
    raise AssertionError(kind)  # pragma: no cover - the graph has no other kinds


def _value(e: Any) -> str:
    if isinstance(e, float):
        return c_literal(e)
    return ("" if e[0] > 0 else "-") + f"t{e[1]}"


def c_point_statements(
    trace: Trace, q: str, outs: Sequence[str], indent: str = "    "
) -> list[str]:
    """C statements that evaluate a trace at one configuration (straight-line code, no loop).

    The statements declare ``const double t<k>`` locals, read the coordinates as ``q[j]`` (``q``
    a C expression of type ``const double *``) and write every entry of output array ``a``
    (``trace.widths[a]`` doubles, the constant entries included) as ``outs[a][k]``: for a pose +
    Jacobian trace, the row-major 4×4 pose and the row-major ``6 × nv`` LOCAL_WORLD_ALIGNED
    Jacobian.

    Args:
        trace: A trace from :func:`manip.codegen.trace.trace_frame`.
        q: Name of the configuration pointer in the generated code.
        outs: Names of the output pointers, one per output array of the trace.
        indent: Prefix of every line.

    Returns:
        The lines of C, in dependency order.

    Raises:
        ValueError: ``outs`` does not name one pointer per output array.
    """
    if len(outs) != len(trace.arrays):
        raise ValueError(f"the trace writes {len(trace.arrays)} arrays, got {len(outs)} names")
    nodes = trace.graph.nodes
    lines = []
    for n in trace.live_nodes():
        node = nodes[n]
        q_ref = f"{q}[{node[1]}]" if node[0] == "q" else ""
        lines.append(f"{indent}const double t{n} = {c_node_expression(node, q_ref)};")
    for a, k, e in trace.layout():
        lines.append(f"{indent}{outs[a]}[{k}] = {_value(e)};")
    return lines


def batch_source(trace: Trace, block: int = C_BLOCK) -> str:
    """C source of the batch kernel of a trace (entry points in the module docs).

    Args:
        trace: The trace.
        block: Largest block of configurations transposed at once (see :func:`c_block`).

    Returns:
        The source, self-contained (``stddef.h`` and ``math.h`` only).
    """
    nodes = trace.graph.nodes
    live = trace.live_nodes()
    columns = sorted({nodes[n][1] for n in live if nodes[n][0] == "q"})
    col_index = {c: k for k, c in enumerate(columns)}
    widths = trace.widths
    narrays = len(widths)
    body: list[str] = []
    for n in live:
        node = nodes[n]
        q_ref = f"qt[{col_index[node[1]]}][i]" if node[0] == "q" else ""
        body.append(f"        const double t{n} = {c_node_expression(node, q_ref)};")
    for a in range(narrays):
        body.append(f"        double *o{a} = out{a} + i * {widths[a]};")
    for a, k, e in trace.layout():
        body.append(f"        o{a}[{k}] = {_value(e)};")
    head = [
        f"/* manip.kinematics.batch generated code (ABI {ABI}); {trace.structure} */",
        "#include <stddef.h>",
        "#include <math.h>",
        "#if defined(MANIP_SIMD_MATH) && defined(__GLIBC__) && defined(__x86_64__) \\",
        "    && defined(__GNUC__) && !defined(__clang__)",
        "/* glibc's libmvec has vector sin/cos: declared simd (and const), the loop vectorises. */",
        '__attribute__((simd("notinbranch"), const)) double sin(double);',
        '__attribute__((simd("notinbranch"), const)) double cos(double);',
        "#endif",
        "",
        f"int {ABI_SYMBOL}(void) {{ return {ABI}; }}",
        "",
    ]
    if narrays == 1:
        entry = [
            f"void {ENTRY_SINGLE}(const double *restrict Q, double *restrict out, ptrdiff_t n)",
            "{",
            "    double *restrict out0 = out;",
        ]
    else:
        entry = [
            f"void {ENTRY_MULTI}(const double *restrict Q, double *const *outs, ptrdiff_t n)",
            "{",
            *(f"    double *restrict out{a} = outs[{a}];" for a in range(narrays)),
        ]
    if not columns:  # the frame does not move
        return "\n".join([
            *head,
            *entry,
            "    (void)Q;",
            "    for (ptrdiff_t i = 0; i < n; ++i) {",
            *body,
            "    }",
            "}",
            "",
        ])
    copy = [f"            qt[{k}][i] = q[{c}];" for k, c in enumerate(columns)]
    params = ", ".join(f"double *restrict out{a}" for a in range(narrays))
    offsets = ", ".join(f"out{a} + s * {widths[a]}" for a in range(narrays))
    return "\n".join([
        *head,
        f"#define MANIP_BLOCK {c_block(len(columns), block)}",
        "",
        "static void manip_block(const double (*restrict qt)[MANIP_BLOCK],",
        f"                        {params}, ptrdiff_t m)",
        "{",
        "    for (ptrdiff_t i = 0; i < m; ++i) {",
        *body,
        "    }",
        "}",
        "",
        *entry,
        f"    double qt[{len(columns)}][MANIP_BLOCK];",
        "    for (ptrdiff_t s = 0; s < n; s += MANIP_BLOCK) {",
        "        const ptrdiff_t m = n - s < MANIP_BLOCK ? n - s : MANIP_BLOCK;",
        "        for (ptrdiff_t i = 0; i < m; ++i) {",
        f"            const double *q = Q + (s + i) * {trace.nq};",
        *copy,
        "        }",
        f"        manip_block(qt, {offsets}, m);",
        "    }",
        "}",
        "",
    ])
