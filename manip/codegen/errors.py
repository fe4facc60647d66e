"""Errors of compiled kernels: the classes live in :mod:`manip.errors` with the rest of the
hierarchy; re-exported here, by :mod:`manip.kinematics.batch` and by :mod:`manip.symbolic`."""

from __future__ import annotations

from manip.errors import CompilationFailed, CompiledBackendError, CompilerNotFound

__all__ = ["CompiledBackendError", "CompilerNotFound", "CompilationFailed", "backend_error"]


def backend_error(message: str) -> CompiledBackendError:
    """The error for a remembered reason: :class:`CompilerNotFound` when it starts with
    ``"no C compiler"``, else :class:`CompilationFailed`."""
    if message.startswith("no C compiler"):
        return CompilerNotFound(message)
    return CompilationFailed(message)
