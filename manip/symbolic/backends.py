"""Backends of the mirror's ``casadi.Function`` builders: interpreted, or compiled C.

:func:`compiled` turns any ``casadi.Function`` into one backed by C that CasADi generates
(``CodeGenerator``), built by manip's one toolchain (:mod:`manip.codegen.toolchain`: ``$CC``,
``cc``, ``gcc``, ``clang``) and loaded with ``casadi.external``
(:mod:`manip.codegen.casadi_compile`); the library is cached on disk in
``$MANIP_CACHE_DIR/symbolic`` under a hash of the generated source, the compiler, the flags and
the processor, and in the process by the same hash, and checked against the interpreted
function at a random input before it is used. Without a compiler (or when the code does not
build) the interpreted ``SX`` function is returned silently; ``required=True``
(``backend="compiled"`` of the builders) raises :class:`~manip.codegen.errors.CompilerNotFound`
or :class:`~manip.codegen.errors.CompilationFailed` instead. A compiled function evaluates
numbers only: an NLP wants the ``SX`` expressions (CasADi differentiates them) and can be
code-generated as a whole.

Compiled code is 4–8× faster than CasADi's interpreter per evaluation (see
benchmarks/README.md); compiling takes 0.08–0.6 s once per machine, and a cached library loads
in ≈ 2 ms. :class:`FunctionMemo` keeps each built Function of a mirror, per backend.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Hashable
from pathlib import Path

import casadi as ca

from manip.codegen import casadi_compile, toolchain
from manip.errors import InvalidInput

__all__ = [
    "BACKENDS",
    "C_FLAGS",
    "check_backend",
    "cache_dir",
    "compiler_available",
    "compiled",
    "FunctionMemo",
]

#: Valid ``backend`` values of the Function builders: ``"interpreted"`` (the ``SX`` function,
#: CasADi's virtual machine), ``"compiled"`` (generated C; raises without a compiler) and
#: ``"auto"`` (compiled when possible, else interpreted, silently).
BACKENDS = ("interpreted", "compiled", "auto")

#: Compiler flags, tried in order (no fast-math: results stay IEEE, equal to the interpreted
#: function to rounding). ``-march=native`` is safe: the processor is part of the cache key.
C_FLAGS: toolchain.FlagSets = toolchain.IEEE_FLAGS


def check_backend(backend: object) -> str:
    """``backend`` when it is one of :data:`BACKENDS`.

    Raises:
        InvalidInput: anything else (the valid names listed).
    """
    if isinstance(backend, str) and backend in BACKENDS:
        return backend
    raise InvalidInput(f"unknown backend {backend!r} (valid: {', '.join(BACKENDS)})")


def cache_dir() -> Path:
    """Where compiled CasADi functions are kept: ``$MANIP_CACHE_DIR/symbolic``.

    ``$MANIP_CACHE_DIR`` defaults to ``$XDG_CACHE_HOME/manip``, else ``~/.cache/manip``.
    """
    return toolchain.cache_dir(casadi_compile.KIND)


def compiler_available() -> bool:
    """Whether a C compiler is there for :func:`compiled`."""
    return toolchain.find_compiler() is not None


def compiled(function: ca.Function, *, required: bool = False) -> ca.Function:
    """The same ``casadi.Function`` backed by compiled C (CasADi code generation).

    The C source comes from ``casadi.CodeGenerator``; manip's toolchain
    (:mod:`manip.codegen.toolchain`) compiles it into ``cache_dir()/NAME_HASH.so``, ``HASH``
    covering the source, the compiler (path, size, modification time), the flags
    (:data:`C_FLAGS`, tried in order), the processor and the CasADi version, and it is loaded
    with ``casadi.external``; later calls (and later processes) reuse it. A library is checked
    against ``function`` at a random input before use (:mod:`manip.codegen.casadi_compile`).

    Args:
        function: Any CasADi Function that code generation supports (SX functions of the mirror,
            their ``mapaccum``/``map``, …).
        required: Raise instead of falling back when no compiled code can be had.

    Returns:
        The compiled Function (same inputs and outputs, numeric evaluation only), or
        ``function`` itself when there is no compiler or the code does not build and
        ``required`` is false.

    Raises:
        CompilerNotFound: ``required`` and no C compiler.
        CompilationFailed: ``required`` and no flag set gave a library that loads and agrees.
    """
    if not isinstance(function, ca.Function):
        raise InvalidInput(f"compiled: expected a casadi.Function, got {type(function).__name__}")
    return casadi_compile.compile_function(function, required=required, flag_sets=C_FLAGS)


class FunctionMemo:
    """The ``casadi.Function`` objects a mirror has built, per key and backend (thread-safe).

    A Function is built once (its interpreted ``SX`` form) and compiled at most once per
    backend; an ``"auto"`` request that fell back to the interpreted Function is not
    remembered, so a compiler that appears later is used.
    """

    def __init__(self, lock: threading.RLock | None = None) -> None:
        """An empty memo guarded by ``lock`` (a new reentrant lock by default)."""
        self._lock = lock if lock is not None else threading.RLock()
        self._functions: dict[tuple[Hashable, ...], ca.Function] = {}

    def get(
        self,
        key: tuple[Hashable, ...],
        build: Callable[[], ca.Function],
        backend: str = "interpreted",
    ) -> ca.Function:
        """The Function of ``key`` for ``backend``, built by ``build()`` the first time.

        Args:
            key: What the Function computes (hashable parts).
            build: Makes the interpreted Function.
            backend: One of :data:`BACKENDS` (see :func:`compiled`).

        Raises:
            InvalidInput: unknown backend.
            CompilerNotFound: ``backend="compiled"`` and no C compiler.
            CompilationFailed: ``backend="compiled"`` and the generated code does not build.
        """
        backend = check_backend(backend)
        found = self._functions.get(key + (backend,))
        if found is not None:
            return found
        with self._lock:
            f = self._functions.get(key + ("interpreted",))
            if f is None:
                f = build()
                self._functions[key + ("interpreted",)] = f
            if backend == "interpreted":
                return f
            found = self._functions.get(key + (backend,))
            if found is not None:
                return found
            out = compiled(f, required=backend == "compiled")
            if out is not f or backend == "compiled":
                self._functions[key + (backend,)] = out
            return out
