"""Compiled batch kernels of a trace: the C of :func:`~manip.codegen.c_emit.batch_source`,
built by the toolchain and called through :mod:`ctypes` (which releases the GIL during the call).

A kernel is called as ``kernel(Q, outs)``: ``Q`` a C-contiguous ``(N, nq)`` float64 array and
``outs`` one C-contiguous float64 array per output group of the trace (``N · width`` doubles
each, e.g. ``(N, 4, 4)`` and ``(N, 6, nv)``).
"""

from __future__ import annotations

import ctypes
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from manip.codegen import toolchain
from manip.codegen.c_emit import ABI, ABI_SYMBOL, ENTRY_SINGLE, batch_source, entry_name
from manip.codegen.trace import Trace
from manip.spatial import FloatArray

__all__ = ["Kernel", "KIND", "load_batch_kernel", "compile_batch_kernel"]

#: A loaded kernel: ``kernel(Q, outs)`` evaluates the rows of ``Q`` into the output arrays.
Kernel = Callable[[FloatArray, Sequence[FloatArray]], None]

#: The cache folder of batch kernels (``toolchain.cache_dir(KIND)``).
KIND = "batch_fk"


def load_batch_kernel(path: Path, entry: str) -> Kernel:
    """The calling wrapper of the entry point ``entry`` of a built batch kernel library.

    Raises:
        toolchain.LoadError: the library cannot be loaded, lacks ``entry`` or has another ABI.
    """
    lib = toolchain.load_ctypes(path, abi_symbol=ABI_SYMBOL, abi=ABI)
    try:
        fn = getattr(lib, entry)  # attribute access caches argtypes; lib[...] would not
    except AttributeError as exc:
        raise toolchain.LoadError(f"cannot load ({exc})") from None
    fn.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_ssize_t]
    fn.restype = None
    return _wrap(fn, entry)


def _wrap(fn: Any, entry: str) -> Kernel:
    """``fn`` (a ctypes function, which holds its library: the library stays loaded while the
    kernel lives) as a :data:`Kernel`."""
    if entry == ENTRY_SINGLE:

        def kernel(Q: FloatArray, outs: Sequence[FloatArray]) -> None:
            fn(Q.ctypes.data, outs[0].ctypes.data, Q.shape[0])

    else:

        def kernel(Q: FloatArray, outs: Sequence[FloatArray]) -> None:
            pointers = (ctypes.c_void_p * len(outs))(*(out.ctypes.data for out in outs))
            fn(Q.ctypes.data, ctypes.addressof(pointers), Q.shape[0])

    return kernel


def compile_batch_kernel(
    trace: Trace,
    verify: Callable[[Kernel], str],
    *,
    flag_sets: toolchain.FlagSets = toolchain.VECTOR_FLAGS,
    cmd: Sequence[str] | None = None,
    what: str = "the batch FK kernel",
) -> toolchain.Built[Kernel]:
    """The verified compiled batch kernel of a trace (see :func:`toolchain.compile_cached`).

    Args:
        trace: The trace.
        verify: ``verify(kernel) -> ""`` when the kernel is right, else why not.
        flag_sets: Compiler flag sets, tried in order.
        cmd: The compiler command (default :func:`toolchain.find_compiler`).
        what: What is compiled, for messages.

    Raises:
        CompilerNotFound: no C compiler.
        CompilationFailed: no flag set gave a kernel that builds, loads and passes ``verify``.
    """
    entry = entry_name(trace)
    return toolchain.compile_cached(
        batch_source(trace),
        kind=KIND,
        prefix="fk",
        flag_sets=flag_sets,
        load=lambda path: load_batch_kernel(path, entry),
        verify=verify,
        extra=(str(ABI),),
        what=what,
        hint="use backend='numpy'",
        cmd=cmd,
    )
