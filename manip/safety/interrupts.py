"""Interrupts held back while work that must not be cut in half completes.

A Ctrl-C (SIGINT) or SIGTERM that arrives inside :func:`interrupts_held` is delivered when the
block ends, as a ``KeyboardInterrupt`` at that point. Two uses:

* the few renames that publish an output (:mod:`manip.safety.output`);
* imports of libraries that swallow ``BaseException`` while importing their optional parts
  (trimesh wraps a ``KeyboardInterrupt`` raised while it imports scipy into a placeholder that
  fails later with a ``TypeError``), so that an interrupt during start-up stays an interrupt.
"""

from __future__ import annotations

import importlib
import signal
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from types import ModuleType

__all__ = ["import_holding_interrupts", "interrupts_held"]


@contextmanager
def interrupts_held() -> Iterator[None]:
    """SIGINT and SIGTERM held back in the main thread and delivered when the block ends.

    The handlers are swapped for ones that only record the signal (blocking the signal in the
    main thread would not do: numpy's and OpenMP's threads would take it, and Python would still
    raise ``KeyboardInterrupt`` in the main thread). Afterwards the first recorded signal goes to
    the handler that was in place (``KeyboardInterrupt`` for SIGINT, termination for a default
    SIGTERM). Elsewhere than the main thread, a no-op (signals reach the main thread only).
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[signal.Signals] = []

    def hold(signum: int, frame: object) -> None:
        caught.append(signal.Signals(signum))

    previous = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    for s in previous:
        signal.signal(s, hold)
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        if caught:
            _deliver(caught[0], previous[caught[0]])


def _deliver(signum: int, handler: object) -> None:
    if callable(handler):
        handler(signum, None)  # signal.default_int_handler raises KeyboardInterrupt
    elif handler == signal.SIG_DFL:
        signal.raise_signal(signum)


def import_holding_interrupts(name: str) -> ModuleType:
    """``importlib.import_module(name)``, with interrupts held back the first time."""
    module = sys.modules.get(name)
    if module is not None:
        return module
    with interrupts_held():
        return importlib.import_module(name)
