"""Compiled ``casadi.Function``: CasADi's generated C, built by the toolchain, loaded with
``casadi.external`` and checked against the interpreted function before first use.

The C source comes from ``casadi.CodeGenerator``; the library is cached in
``toolchain.cache_dir("symbolic")`` under the toolchain's key (source, compiler, flags,
processor) plus the CasADi version, and in the process by the same key. A compiled function
evaluates numbers only: an NLP wants the ``SX`` expressions (CasADi differentiates them).
"""

from __future__ import annotations

from pathlib import Path

import casadi as ca
import numpy as np

from manip.codegen import toolchain
from manip.codegen.errors import CompilationFailed, CompilerNotFound

__all__ = ["ABI", "KIND", "casadi_source", "agreement", "compile_function"]

#: Bumped when the way libraries are built or loaded changes.
ABI = 1

#: The cache folder of compiled CasADi functions (``toolchain.cache_dir(KIND)``).
KIND = "symbolic"


def casadi_source(function: ca.Function) -> str:
    """CasADi's C code of ``function`` (``CodeGenerator``, no header, ``double``).

    Raises:
        RuntimeError: CasADi cannot generate code for it.
    """
    gen = ca.CodeGenerator(f"{function.name()}.c", {"with_header": False, "casadi_real": "double"})
    gen.add(function)
    return gen.dump()


def agreement(reference: ca.Function, candidate: ca.Function) -> str:
    """``""`` when ``candidate`` agrees with ``reference`` at a seeded random input (relative
    1e-9, absolute 1e-12), else why not."""
    rng = np.random.default_rng(20261201)
    args = [rng.uniform(-1.0, 1.0, reference.size_in(i)) for i in range(reference.n_in())]
    try:
        want = reference.call(args)
        got = candidate.call(args)
    except RuntimeError as exc:
        return f"evaluation failed: {exc}"
    for w_dm, g_dm in zip(want, got):
        w, g = np.asarray(w_dm.full()), np.asarray(g_dm.full())
        if w.shape != g.shape or not np.allclose(g, w, rtol=1e-9, atol=1e-12, equal_nan=True):
            return "the compiled function disagrees with the interpreted one"
    return ""


def _load(name: str, path: Path) -> ca.Function:
    try:
        return ca.external(name, str(path))
    except RuntimeError as exc:
        lines = str(exc).strip().splitlines() or [""]
        raise RuntimeError(f"cannot load ({lines[-1]})") from None


def compile_function(
    function: ca.Function,
    *,
    required: bool = False,
    flag_sets: toolchain.FlagSets = toolchain.IEEE_FLAGS,
) -> ca.Function:
    """The same ``casadi.Function`` backed by compiled C, or ``function`` itself.

    Args:
        function: Any Function CasADi can generate code for.
        required: Raise instead of returning ``function`` when no compiled code can be had.
        flag_sets: Compiler flag sets, tried in order.

    Returns:
        The compiled Function (same inputs and outputs, numeric evaluation only), or
        ``function`` when there is no compiler or the code does not build and ``required`` is
        false.

    Raises:
        CompilerNotFound: ``required`` and no C compiler.
        CompilationFailed: ``required`` and no flag set gave a library that loads and agrees.
    """
    name = function.name()
    cmd = toolchain.find_compiler()
    if cmd is None:
        if required:
            raise CompilerNotFound(
                toolchain.no_compiler_message(
                    "compiled CasADi functions", "use backend='interpreted' or 'auto'"
                )
            )
        return function
    try:
        source = casadi_source(function)
    except RuntimeError as exc:
        if required:
            raise CompilationFailed(f"{name}: code generation failed: {exc}") from None
        return function
    try:
        built = toolchain.compile_cached(
            source,
            kind=KIND,
            prefix=name,
            flag_sets=flag_sets,
            load=lambda path: _load(name, path),
            verify=lambda candidate: agreement(function, candidate),
            extra=(ca.__version__, str(ABI)),  # type: ignore[attr-defined]  # not in casadi's stub
            what=f"the CasADi function {name}",
            hint="use backend='interpreted' or 'auto'",
            cmd=cmd,
        )
    except CompilationFailed:
        if required:
            raise
        return function
    return built.value
