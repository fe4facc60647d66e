"""Checks of the numbers, counts, choices and arrays given to the public analysis functions.

Each check returns the value in the form the caller computes with (an ``int``, a ``float``, a
real ``float64`` array) or raises :class:`~manip.errors.InvalidInput` with one line that names
the parameter, says what was expected (the valid choices for an option) and quotes the value
through :func:`manip.safety.quote` (bounded: never the whole of a large array or list). What
Python itself would raise (``TypeError``, ``ValueError``, ``OverflowError``, a silently dropped
imaginary part) never reaches the caller.

:func:`require_json` is the memory check of turning arrays into JSON (Python lists, then text):
≈ :data:`JSON_VALUE_BYTES` per number against 8 in a numpy array. :func:`fits` is the budget test
of the hot paths (a per-knot IK, a trajectory evaluation), which format their message only when
it fails.

(Shared by :mod:`manip.workspace`, :mod:`manip.singularity`, :mod:`manip.dynamics`,
:mod:`manip.ik` and :mod:`manip.trajectory`; a candidate for :mod:`manip.safety`.)
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from manip.errors import InvalidInput
from manip.safety import current_limits, quote, require_memory
from manip.spatial import FloatArray

#: Bytes one number takes at the peak of writing it to a JSON file: a Python float in a list
#: (32), the cleaned copy of the list (8), the encoder's chunk for it (≈ 75: a ``str`` object
#: and its slot) and ≈ 18 characters in the joined text and its encoded copy (measured: 149 for
#: a trajectory record with ``indent=1``).
JSON_VALUE_BYTES = 152


#: Largest integer accepted (so that every estimate made from one stays a finite float).
MAX_INTEGER = 10**300


def integer(value: Any, what: str, *, minimum: int = 1) -> int:
    """An integer in ``[minimum, MAX_INTEGER]``; integral floats (``1e6``) are accepted, bools
    are not.

    Raises:
        InvalidInput: not a whole number, below ``minimum`` or above :data:`MAX_INTEGER`.
    """
    if type(value) is int and minimum <= value <= MAX_INTEGER:  # the common case, at no cost
        return value
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer, float)):
        raise InvalidInput(f"{what} must be an integer, got {quote(value)}")
    if isinstance(value, float):
        if not (math.isfinite(value) and value.is_integer()):
            raise InvalidInput(f"{what} must be an integer, got {quote(value)}")
        value = int(value)
    if value < minimum:
        raise InvalidInput(f"{what} must be at least {minimum}, got {quote(int(value))}")
    if value > MAX_INTEGER:
        raise InvalidInput(f"{what} must be at most 1e300, got {quote(int(value))}")
    return int(value)


def number(
    value: Any,
    what: str,
    *,
    minimum: float | None = None,
    strict: bool = False,
    finite: bool = True,
) -> float:
    """A real number, ``≥ minimum`` (``> minimum`` when ``strict``), finite unless ``finite``
    is off (NaN is refused either way).

    Raises:
        InvalidInput: not a real number, NaN, infinite (with ``finite``), or out of range.
    """
    if type(value) is float and math.isfinite(value) and (
        minimum is None or value > minimum or (value == minimum and not strict)
    ):
        return value  # the common case, at no cost
    if isinstance(value, (bool, np.bool_, str, bytes, complex, np.complexfloating)):
        raise InvalidInput(f"{what} must be a number, got {quote(value)}")
    try:
        x = float(value)
    except (TypeError, ValueError, OverflowError):
        raise InvalidInput(f"{what} must be a number, got {quote(value)}") from None
    if math.isnan(x) or (finite and math.isinf(x)):
        raise InvalidInput(f"{what} must be finite, got {quote(value)}")
    if minimum is not None and (x < minimum or (strict and x == minimum)):
        bound = f"{'>' if strict else '≥'} {minimum:g}"
        raise InvalidInput(f"{what} must be {bound}, got {quote(value)}")
    return x


def positive(value: Any, what: str) -> float:
    """A positive finite number (a length, a duration, a tolerance).

    Raises:
        InvalidInput: not a number, not finite, or ``≤ 0``.
    """
    return number(value, what, minimum=0.0, strict=True)


def choice(value: Any, what: str, choices: Sequence[str]) -> str:
    """``value`` itself when it is one of ``choices``.

    Raises:
        InvalidInput: anything else (the valid choices are listed).
    """
    if not isinstance(value, str) or value not in choices:
        raise InvalidInput(f"unknown {what} {quote(value)} (valid: {', '.join(choices)})")
    return value


def flag(value: Any, what: str) -> bool:
    """``True`` or ``False`` (numpy's bools too).

    Raises:
        InvalidInput: anything else.
    """
    if not isinstance(value, (bool, np.bool_)):
        raise InvalidInput(f"{what} must be True or False, got {quote(value)}")
    return bool(value)


def real_array(
    value: Any,
    what: str,
    shape: tuple[int | None, ...] | None = None,
    *,
    finite: bool = True,
) -> FloatArray:
    """A real ``float64`` array (a copy only when the dtype or layout needs one).

    Args:
        value: Anything array-like.
        what: The parameter, for messages.
        shape: Expected shape, ``None`` entries matching any length (``(None, 4, 4)``); no
            check when ``None``.
        finite: Refuse NaN and infinities.

    Raises:
        InvalidInput: complex, non-numeric or ragged input, a wrong shape, a NaN or infinity.
    """
    if type(value) is np.ndarray and value.dtype == np.float64 and value.flags.c_contiguous:
        arr = value  # the common case: nothing to convert
    else:
        arr = _converted(value, what)
    if shape is not None and (
        arr.ndim != len(shape) or any(s is not None and s != d for s, d in zip(shape, arr.shape))
    ):
        want = ", ".join("N" if s is None else str(s) for s in shape)
        raise InvalidInput(f"{what} must have shape ({want}), got {arr.shape}")
    if finite and not np.all(np.isfinite(arr)):
        raise InvalidInput(f"{what} must be finite (it holds NaN or inf)")
    return arr


def vector(value: Any, what: str) -> FloatArray:
    """A finite real 1-D ``float64`` vector; a row or column (shape (1, n) or (n, 1)) is
    flattened.

    Raises:
        InvalidInput: what :func:`real_array` refuses, or another number of dimensions.
    """
    arr = real_array(value, what)
    if arr.ndim > 1 and 1 in arr.shape:
        arr = arr.reshape(-1)
    if arr.ndim != 1:
        raise InvalidInput(f"{what} must be a 1-D vector, got shape {arr.shape}")
    return arr


def fits(count: float = 0.0, nbytes: float = 0.0) -> bool:
    """Whether ``count`` evaluations and ``nbytes`` bytes are within the limits in force: a
    test for the hot paths, which build their messages (and call
    :func:`~manip.safety.require_count` / :func:`~manip.safety.require_memory` for the error)
    only when it fails. NaN does not fit."""
    limits = current_limits()
    return count <= limits.samples and nbytes <= limits.memory


def _converted(value: Any, what: str) -> FloatArray:
    """``value`` as a C-ordered float64 array; complex, text and ragged input refused."""
    try:
        raw = value if isinstance(value, np.ndarray) else np.asarray(value)
    except (TypeError, ValueError, OverflowError):
        raise InvalidInput(f"{what} must be an array of numbers") from None
    if raw.dtype.kind == "c":
        raise InvalidInput(f"{what} must be real numbers, got complex values")
    if raw.dtype.kind not in "fiubO":
        raise InvalidInput(f"{what} must be an array of numbers, got {quote(value)}")
    if raw.dtype.kind == "O":
        try:
            raw = raw.astype(float)
        except (TypeError, ValueError, OverflowError):
            raise InvalidInput(f"{what} must be an array of numbers, got {quote(value)}") from None
    if not (raw.dtype == np.float64 and raw.flags.c_contiguous):  # a copy is made: size it
        require_memory(8.0 * raw.size, f"{what}: a copy of {raw.size:,} numbers")
    return np.asarray(raw, dtype=np.float64, order="C")  # (ascontiguousarray makes 0-d 1-d)


def require_json(values: float, what: str) -> None:
    """Refuse turning ``values`` numbers into JSON when that would exceed the memory limit.

    Raises:
        ResourceLimitExceeded: ``values × JSON_VALUE_BYTES`` over the limit.
    """
    require_memory(float(values) * JSON_VALUE_BYTES, f"the JSON of {what}")


def grid_shape(value: Any, what: str, *, minimum: int) -> tuple[int, int]:
    """``(nx, ny)`` grid points per axis from one integer or a pair, each ``≥ minimum``.

    Raises:
        InvalidInput: not one or two integers, or one below ``minimum``.
    """
    pair = (value, value) if np.ndim(value) == 0 else tuple(np.asarray(value, dtype=object).flat)
    if len(pair) != 2:
        raise InvalidInput(f"{what} must be one integer or two (nx, ny), got {quote(value)}")
    try:
        nx, ny = (integer(v, what, minimum=minimum) for v in pair)
    except InvalidInput:
        raise InvalidInput(
            f"{what} must be at least {minimum} per axis (a whole number, or a pair (nx, ny)), "
            f"got {quote(value)}"
        ) from None
    return nx, ny


def pair(value: Any, what: str) -> tuple[Any, Any]:
    """The two items of a 2-sequence (a tuple, a list or an array of length 2).

    Raises:
        InvalidInput: anything else.
    """
    if not isinstance(value, (tuple, list, np.ndarray)) or len(value) != 2:
        raise InvalidInput(f"{what} must be a pair, got {quote(value)}")
    return value[0], value[1]
