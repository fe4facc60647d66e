"""Values quoted in error messages: short, one line, never the whole of a hostile value.

A message that ``repr()``-s what the user gave can cost gigabytes (a YAML alias bomb expands to
a list of a billion references) or run to megabytes on one line (a 50 MB description). Every
message quotes values through :func:`quote`, which bounds both the work and the length.
"""

from __future__ import annotations

import os
import reprlib
import sys
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

#: Characters of a quoted value at most.
QUOTE_LENGTH = 60

_REPR = reprlib.Repr()
_REPR.maxlevel = 2
_REPR.maxlist = _REPR.maxtuple = _REPR.maxset = _REPR.maxfrozenset = _REPR.maxdeque = 4
_REPR.maxdict = 3
_REPR.maxstring = QUOTE_LENGTH
_REPR.maxlong = 40
_REPR.maxother = QUOTE_LENGTH


def quote(value: Any, limit: int = QUOTE_LENGTH) -> str:
    """A bounded, one-line ``repr`` of ``value`` for an error message.

    Nested containers are cut after a few items and two levels, long strings in the middle,
    and the result is at most ``limit`` characters (with ``…`` where it was cut).
    """
    try:
        text = _REPR.repr(value)
    except Exception:  # noqa: BLE001 - a hostile __repr__ must not replace the real error
        text = f"<{type(value).__name__}>"
    text = text.replace("\n", "\\n").replace("\r", "\\r")
    if len(text) > limit:
        text = text[: limit - 1] + "…"
    return text


def first_line(text: str, limit: int = 200) -> str:
    """The gist of a library's message in one line of at most ``limit`` characters.

    Usually its first non-empty line; for the C++ libraries' messages (``From file: …`` /
    ``in function: …`` / ``message: …``) the lines from ``message:`` on, which say what is
    wrong, joined with ``; ``.
    """
    lines = [line.strip() for line in str(text).splitlines() if line.strip()]
    gist = lines[0] if lines else ""
    for k, line in enumerate(lines):
        if line.startswith("message:"):
            rest = [line.removeprefix("message:").strip(), *lines[k + 1 :]]
            gist = "; ".join(ln for ln in rest if ln and not ln.startswith("Hint:"))
            break
    return gist if len(gist) <= limit else gist[: limit - 1] + "…"


@contextmanager
def native_stderr_captured() -> Iterator[list[str]]:
    """Capture what C/C++ libraries write to file descriptor 2 (urdfdom's parser warnings).

    Yields a list that holds the captured lines once the block ends, so the caller can put the
    first of them into its own one-line error instead of letting several lines reach the user.
    """
    lines: list[str] = []
    sys.stderr.flush()
    try:
        saved = os.dup(2)
    except OSError:  # no descriptor 2 (a daemon): nothing to capture
        yield lines
        return
    with tempfile.TemporaryFile() as sink:
        os.dup2(sink.fileno(), 2)
        try:
            yield lines
        finally:
            sys.stderr.flush()
            os.dup2(saved, 2)
            os.close(saved)
            sink.seek(0)
            text = sink.read(1 << 16).decode("utf-8", "replace")
            lines.extend(line for line in text.splitlines() if line.strip())
