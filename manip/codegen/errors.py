"""Errors of compiled kernels (to move into :mod:`manip.errors` with the rest of the hierarchy).

They are re-exported by :mod:`manip.batch_fk` and :mod:`manip.symbolic`, where they lived first.
"""

from __future__ import annotations

from ..errors import ManipError

__all__ = ["CompiledBackendError", "CompilerNotFound", "CompilationFailed", "backend_error"]


class CompiledBackendError(ManipError):
    """A compiled kernel was asked for and cannot be used."""


class CompilerNotFound(CompiledBackendError):
    """No C compiler: ``$CC`` is unset and none of ``cc``/``gcc``/``clang`` is on ``PATH``, or
    ``$CC`` names a program that does not exist."""


class CompilationFailed(CompiledBackendError):
    """Generated code did not build, load or pass its check (the message says which, with the
    end of the compiler's output)."""


def backend_error(message: str) -> CompiledBackendError:
    """The error for a remembered reason: :class:`CompilerNotFound` when it starts with
    ``"no C compiler"``, else :class:`CompilationFailed`."""
    if message.startswith("no C compiler"):
        return CompilerNotFound(message)
    return CompilationFailed(message)
