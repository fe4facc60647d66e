"""Argument checks of the scene methods: numbers, colours, opacities and node names."""

from __future__ import annotations

import math
import re
from typing import Any

from manip.errors import InvalidInput


def safe_name(name: str) -> str:
    """``name`` with every character a MeshCat path cannot hold replaced by ``_``."""
    return re.sub(r"[^A-Za-z0-9_.:-]", "_", str(name)) or "_"


def number(value: Any, what: str) -> float:
    """A finite number.

    Raises:
        InvalidInput: not a number, or not finite (the message names ``what``).
    """
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise InvalidInput(f"{what} must be a number, got {value!r}") from None
    if not math.isfinite(out):
        raise InvalidInput(f"{what} must be finite, got {value!r}")
    return out


def positive(value: Any, what: str) -> float:
    """A positive finite number (a size [m], a rate [1/s]).

    Raises:
        InvalidInput: not a number, not finite, or ``≤ 0``.
    """
    out = number(value, what)
    if out <= 0:
        raise InvalidInput(f"{what} must be positive, got {value!r}")
    return out


def opacity(value: Any) -> float | None:
    """An opacity in (0, 1], or ``None`` (the geometry's own).

    Raises:
        InvalidInput: outside (0, 1].
    """
    if value is None:
        return None
    out = number(value, "opacity")
    if not 0 < out <= 1:
        raise InvalidInput(f"opacity must be in (0, 1], got {value!r}")
    return out


def rgba(color: Any) -> tuple[float, ...] | None:
    """An RGBA colour from 3 or 4 numbers in [0, 1] (alpha 1 when left out), or ``None``.

    Raises:
        InvalidInput: not 3 or 4 numbers in [0, 1].
    """
    if color is None:
        return None
    try:
        values = [float(c) for c in color]
    except (TypeError, ValueError):
        raise InvalidInput(f"color must be 3 or 4 numbers in [0, 1], got {color!r}") from None
    if len(values) not in (3, 4) or not all(0 <= c <= 1 for c in values):
        raise InvalidInput(f"color must be 3 or 4 numbers in [0, 1], got {color!r}")
    return tuple(values + [1.0] * (4 - len(values)))


__all__ = ["number", "opacity", "positive", "rgba", "safe_name"]
