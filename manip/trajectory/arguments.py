"""Argument checks of the trajectory modules: times, durations, positive numbers, counts.

Every generator, path timing and sampling call checks its arguments with these, so that a bad
value gives the same one-line :class:`~manip.errors.InvalidInput` everywhere.
"""

from __future__ import annotations

import math
import sys
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.safety import quote
from manip.spatial import FloatArray
from manip.validate import real_array

__all__ = [
    "MIN_DURATION",
    "MAX_DURATION",
    "as_times",
    "finite_count",
    "positive",
    "positive_duration",
]

#: Shortest and longest durations accepted [s]: outside, a polynomial's coefficients
#: (``Δq / T⁵``) and the timing laws' ``L / T²`` overflow or underflow.
MIN_DURATION = 1e-9
MAX_DURATION = 1e15


def positive_duration(value: Any, what: str = "duration") -> float:
    """A duration [s] in [:data:`MIN_DURATION`, :data:`MAX_DURATION`], or a one-line error
    naming ``what``."""
    T = positive(value, what)
    if not MIN_DURATION <= T <= MAX_DURATION:
        raise InvalidInput(
            f"{what} must lie in [{MIN_DURATION:g}, {MAX_DURATION:g}] s, got {quote(value)}"
        )
    return T


def positive(value: Any, what: str) -> float:
    """A positive finite number (a duration [s], a factor), or a one-line error naming ``what``."""
    if isinstance(value, (bool, np.bool_, str, bytes, complex, np.complexfloating)):
        raise InvalidInput(f"{what} must be a number, got {quote(value)}")
    try:
        x = float(value)
    except (TypeError, ValueError, OverflowError):
        raise InvalidInput(f"{what} must be a number, got {quote(value)}") from None
    if not (math.isfinite(x) and x > 0):
        raise InvalidInput(f"{what} must be positive and finite, got {quote(value)}")
    return x


def finite_count(x: float) -> float:
    """``x``, or the largest float for an overflowed (infinite) count, so that an absurd request
    is still a number the limits refuse."""
    return x if math.isfinite(x) else sys.float_info.max


def as_times(t: ArrayLike, what: str = "t") -> FloatArray:
    """Times as a 1-D float array, checked real and finite [s]."""
    t = np.atleast_1d(real_array(t, what, finite=False))
    if t.ndim != 1:
        raise InvalidInput(f"{what} must be a scalar or a 1-D array of times, got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise InvalidInput(f"{what} contains NaN or inf")
    return t
