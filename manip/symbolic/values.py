"""CasADi values at the mirror's boundary: numbers or expressions in, numpy out.

Every public function of :mod:`manip.symbolic` takes ``SX``, ``MX``, ``DM`` or array-like
numbers and answers in kind: an expression for symbolic inputs, a numpy array for numbers. The
helpers here do that conversion, build the snapped constants of the expressions
(:func:`manip.codegen.graph.snap`, the one place constants are snapped) and make the C names of
generated Functions.
"""

from __future__ import annotations

import re
from typing import Any, TypeVar, overload

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike

from manip.codegen.graph import snap
from manip.errors import InvalidInput
from manip.spatial import FloatArray

__all__ = [
    "CasadiExpr",
    "CasadiType",
    "constant",
    "is_symbolic",
    "as_casadi",
    "numeric_out",
    "same_type",
    "solve",
    "c_name",
]

#: A CasADi matrix expression (``SX`` or ``MX``) or a numeric one (``DM``).
CasadiExpr = ca.SX | ca.MX | ca.DM

#: One CasADi matrix type, the same wherever it appears in a signature (a function that answers
#: in kind: ``SX`` for ``SX``, ``MX`` for ``MX``, ``DM`` for ``DM``).
CasadiType = TypeVar("CasadiType", ca.SX, ca.MX, ca.DM)


def constant(values: FloatArray) -> ca.SX:
    """A constant ``SX`` matrix with snapped coefficients and structural zeros."""
    snapped = np.vectorize(snap, otypes=[float])(np.asarray(values, dtype=float))
    return ca.SX(ca.sparsify(ca.DM(snapped)))


def is_symbolic(x: Any) -> bool:
    """Whether ``x`` is a CasADi symbol expression (``SX`` or ``MX``)."""
    return isinstance(x, (ca.SX, ca.MX))


@overload
def as_casadi(x: CasadiType, what: str) -> CasadiType: ...
@overload
def as_casadi(x: ArrayLike, what: str) -> ca.DM: ...
def as_casadi(x: Any, what: str) -> CasadiExpr:
    """``x`` unchanged when it is a CasADi matrix, else its numbers as a ``DM``.

    Raises:
        InvalidInput: ``x`` is neither (``what`` names the argument).
    """
    if isinstance(x, (ca.SX, ca.MX, ca.DM)):
        return x
    try:
        arr = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput(f"{what}: expected a CasADi expression or numbers, got {x!r}") from None
    return ca.DM(arr)


def numeric_out(result: Any, numeric: bool) -> Any:
    """A result as numpy when the inputs were numbers (``DM``/array-like), else unchanged."""
    if numeric and isinstance(result, ca.DM):
        out = np.array(result.full())
        return out.reshape(-1) if out.shape[1] == 1 else out
    return result


def same_type(values: list[CasadiExpr]) -> list[CasadiExpr]:
    """The values as one CasADi type: MX if any is, else SX if any is, else DM.

    Raises:
        InvalidInput: ``SX`` and ``MX`` values mixed.
    """
    if any(isinstance(x, ca.MX) for x in values):
        return [_as_mx(x) for x in values]
    if any(isinstance(x, ca.SX) for x in values):
        return [_as_sx(x) for x in values]
    return values


def solve(A: CasadiExpr, b: CasadiExpr) -> CasadiExpr:
    """``A⁻¹ b`` (``casadi.solve``) with ``A`` and ``b`` made one type as by :func:`same_type`.

    Raises:
        InvalidInput: ``SX`` and ``MX`` values mixed.
    """
    if isinstance(A, ca.MX) or isinstance(b, ca.MX):
        return ca.solve(_as_mx(A), _as_mx(b))
    if isinstance(A, ca.SX) or isinstance(b, ca.SX):
        return ca.solve(_as_sx(A), _as_sx(b))
    return ca.solve(A, b)


_MIXED = "cannot mix SX and MX arguments: use one kind of symbols"


def _as_mx(x: CasadiExpr) -> ca.MX:
    if isinstance(x, ca.SX):
        raise InvalidInput(_MIXED)
    return ca.MX(x)


def _as_sx(x: CasadiExpr) -> ca.SX:
    if isinstance(x, ca.MX):
        raise InvalidInput(_MIXED)
    return ca.SX(x)


def c_name(text: str) -> str:
    """A valid C identifier made of ``text`` (the name of a generated Function)."""
    name = re.sub(r"\W", "_", text, flags=re.ASCII)
    return name if re.match(r"[A-Za-z]", name) else "f_" + name
