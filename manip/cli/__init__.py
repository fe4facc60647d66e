"""The ``manip`` command line.

Every subcommand takes a ROBOT spec (anything :func:`manip.load` accepts). Errors a user can
cause print one line on stderr and exit with status 2; no traceback is ever shown, not even for
an interrupt during start-up: this module imports nothing heavy until :func:`main` runs inside
its handler.

Modules: :mod:`~manip.cli.app` (parser, errors → exit status), :mod:`~manip.cli.common`
(shared argument handling), one module per command group (:mod:`~manip.cli.arm`,
:mod:`~manip.cli.workspace`, :mod:`~manip.cli.scene`, :mod:`~manip.cli.traj`).
"""

from __future__ import annotations

import os
import sys
from collections.abc import Sequence


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``manip`` command; returns the exit status."""
    try:
        from manip.cli.app import run_command_line

        status = run_command_line(argv)
        sys.stdout.flush()  # a full disk or a closed pipe shows here, not at interpreter exit
        return status
    except KeyboardInterrupt:
        print("manip: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader went away (manip … | head): nothing more to say
        _discard_stdout()
        return 0
    except OSError as exc:
        _discard_stdout()
        print(f"manip: error: cannot write to standard output ({exc.strerror})", file=sys.stderr)
        return 2


def _discard_stdout() -> None:
    """Point standard output at /dev/null so that Python's final flush stays quiet."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):
        pass


def build_parser():
    """The ``manip`` argument parser (see :func:`manip.cli.app.build_parser`)."""
    from manip.cli.app import build_parser as build

    return build()


__all__ = ["build_parser", "main"]
