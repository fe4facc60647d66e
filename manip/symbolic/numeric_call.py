"""Fast numeric calls of a ``casadi.Function``: numpy arrays in, numpy arrays out.

A plain ``casadi.Function`` call from Python is dominated by converting numpy arguments to
``DM`` and the results back (≈ 15 µs whatever is inside, ≈ 35 µs with three arguments);
:func:`numeric` evaluates through CasADi's ``Function.buffer()`` into preallocated arrays, so a
call costs the evaluation plus ≈ 1 µs of copies (the numbers are in benchmarks/README.md). For
numbers on one configuration Pinocchio itself is faster still; the mirror's Functions are for
NLPs, generated code and many evaluations in one call (``map``, ``mapaccum``).
"""

from __future__ import annotations

from typing import Any

import casadi as ca
import numpy as np

from manip.errors import InvalidInput
from manip.spatial import FloatArray

__all__ = ["NumericFunction", "numeric"]


class NumericFunction:
    """A ``casadi.Function`` called on numpy arrays with minimal overhead.

    Calling a ``casadi.Function`` from Python converts every argument to a ``DM`` and every
    result back (≈ 8–16 µs per call); this wrapper evaluates through CasADi's
    ``Function.buffer()`` into preallocated arrays: ≈ 0.6 µs of evaluation for the Panda's
    interpreted pose + Jacobian, ≈ 0.12 µs compiled, plus ≈ 1 µs of argument and result copies
    (see the module docs).
    Build it with :func:`numeric`. Like a ``pinocchio.Data`` it is scratch space: not
    thread-safe (make one per thread).

    Attributes:
        function: The wrapped Function.
    """

    def __init__(self, function: ca.Function, *, copy: bool = True) -> None:
        """Wrap ``function`` (see :func:`numeric`)."""
        self.function = function
        self._copy = copy
        # Per input: (nonzero buffer, its shape-(rows, cols) column-major view when dense, shape,
        # size, nonzero indices in column-major order or None when dense)
        self._args: list[tuple[FloatArray, Any, tuple[int, int], int, Any]] = []
        # Per output: (nonzero buffer, dense column-major array, nonzero indices or None, view
        # returned: the dense array, or its first column for a column vector)
        self._outs: list[tuple[FloatArray, FloatArray, Any, FloatArray]] = []
        # CasADi's FunctionBuffer and its evaluation, or None (a CasADi without buffer()).
        self._buffer: Any
        self._eval: Any
        buffer = getattr(function, "buffer", None)
        self._buffer, self._eval = buffer() if buffer is not None else (None, None)
        for i in range(function.n_in()):
            sp = function.sparsity_in(i)
            nz = np.zeros(sp.nnz())
            shape = (int(sp.size1()), int(sp.size2()))
            if sp.is_dense():
                index, view = None, nz.reshape(shape, order="F")
            else:
                index, view = np.array(sp.find(), dtype=np.intp), None
            self._args.append((nz, view, shape, shape[0] * shape[1], index))
            if self._buffer is not None:
                self._buffer.set_arg(i, nz.data)
        for i in range(function.n_out()):
            sp = function.sparsity_out(i)
            nz = np.zeros(sp.nnz())
            shape = (int(sp.size1()), int(sp.size2()))
            if sp.is_dense():
                dense = nz.reshape(shape, order="F")
                index = None
            else:
                dense = np.zeros(shape, order="F")
                index = np.array(sp.find(), dtype=np.intp)
            view = dense[:, 0] if shape[1] == 1 else dense
            self._outs.append((nz, dense, index, view))
            if self._buffer is not None:
                self._buffer.set_res(i, nz.data)

    def __call__(self, *args: Any) -> Any:
        """Evaluate at numeric arguments.

        Args:
            *args: One per input: an array of the input's shape, or any array of as many values
                (read in column-major order, CasADi's: a vector for a column input).

        Returns:
            One numpy array per output (a tuple when there are several), shaped like the output
            (column vectors as 1-D arrays).

        Raises:
            InvalidInput: wrong number or size of arguments.
        """
        if len(args) != len(self._args):
            raise InvalidInput(
                f"{self.function.name()} takes {len(self._args)} arguments, got {len(args)}"
            )
        for i, ((nz, view, shape, size, index), value) in enumerate(zip(self._args, args)):
            if size == 1 and index is None and type(value) is float:
                nz[0] = value
                continue
            if type(value) is not np.ndarray or value.dtype != np.float64:
                try:
                    value = np.asarray(value, dtype=np.float64)
                except (TypeError, ValueError):
                    raise InvalidInput(
                        f"{self.function.name()}: argument {self.function.name_in(i)!r} must be "
                        f"numbers, got {value!r}"
                    ) from None
            if value.size != size:
                raise InvalidInput(
                    f"{self.function.name()}: argument {self.function.name_in(i)!r} must have "
                    f"shape {shape}, got {value.shape}"
                )
            if index is None:
                if value.ndim == 1:
                    np.copyto(nz, value)
                elif value.shape == shape:
                    np.copyto(view, value)
                else:
                    np.copyto(nz, value.reshape(-1, order="F"))  # CasADi is column-major
            else:
                np.copyto(nz, value.reshape(-1, order="F")[index])
        if self._eval is not None:
            self._eval()
        else:  # pragma: no cover - CasADi < 3.6 has no Function.buffer
            res = self.function.call(
                [ca.DM(self.function.sparsity_in(i), a[0]) for i, a in enumerate(self._args)]
            )
            for (nz, _, _, _), r in zip(self._outs, res):
                nz[:] = np.asarray(r.nonzeros())
        outs = []
        for nz, dense, index, view in self._outs:
            if index is not None:
                flat = dense.reshape(-1, order="F")  # a view: dense is Fortran-ordered
                flat[:] = 0.0
                flat[index] = nz
            outs.append(view.copy() if self._copy else view)
        return outs[0] if len(outs) == 1 else tuple(outs)

    def __repr__(self) -> str:
        return f"NumericFunction({self.function.name()!r})"


def numeric(function: ca.Function, *, copy: bool = True) -> NumericFunction:
    """A fast numpy-in, numpy-out caller of a ``casadi.Function`` (see :class:`NumericFunction`).

    Args:
        function: Any Function (interpreted or :func:`compiled`).
        copy: Return fresh arrays (default); ``False`` returns views of internal buffers that the
            next call overwrites (≈ 0.3 µs faster per output).

    Returns:
        The caller.
    """
    if not isinstance(function, ca.Function):
        raise InvalidInput(f"numeric: expected a casadi.Function, got {type(function).__name__}")
    return NumericFunction(function, copy=copy)
