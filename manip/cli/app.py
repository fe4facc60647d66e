"""The ``manip`` parser and the one place where errors become one line and an exit status.

Exit status: 0 done; 1 a valid question with a negative answer (an unreachable pose, a limit
broken); 2 bad input (a :class:`~manip.errors.ManipError`, one line on stderr); 130 interrupted.
Nothing else reaches the user: an unexpected exception is one line asking for a report.
"""

from __future__ import annotations

import argparse
import sys
import warnings
from collections.abc import Callable, Sequence
from contextlib import ExitStack

from manip import __version__
from manip.cli.common import Parser
from manip.errors import ManipError
from manip.safety import first_line


def build_parser() -> argparse.ArgumentParser:
    """The ``manip`` argument parser with every subcommand."""
    from manip.cli import arm, scene, traj, workspace

    parser = Parser(
        prog="manip",
        description="Analyse robot manipulators: D-H tables and URDFs on one Pinocchio model.",
        epilog="ROBOT is a built-in arm (manip robots), a D-H .yaml, a .urdf, or erd:NAME.",
    )
    parser.add_argument("--version", action="version", version=f"manip {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    sub.required = True
    arm.register(sub)
    workspace.register(sub)
    scene.register(sub)
    traj.register(sub)
    return parser


def _one_line_warning(message, category, filename, lineno, file=None, line=None) -> None:
    text = " ".join(str(message).split())
    print(f"manip: warning: {text[:500]}", file=sys.stderr)


#: Command-line arguments at most: argparse's matching of repeated options grows with the
#: square of their number (20 000 words parse in ≈ 4 s, 60 000 in ≈ 40 s).
MAX_ARGUMENTS = 20_000


def run_command_line(argv: Sequence[str] | None = None) -> int:
    """Parse ``argv`` and run the command; returns the exit status."""
    words = list(sys.argv[1:] if argv is None else argv)
    if len(words) > MAX_ARGUMENTS:
        print(
            f"manip: error: {len(words):,} command-line arguments, more than {MAX_ARGUMENTS:,} "
            "(for long lists of waypoints use the Python API)",
            file=sys.stderr,
        )
        return 2
    args = build_parser().parse_args(words)
    with warnings.catch_warnings():  # restores the filters and showwarning afterwards
        warnings.showwarning = _one_line_warning
        # Our own warnings (joint limits, …: UserWarning) reach the user; libraries'
        # deprecation notices are for developers, and numpy's floating-point notes
        # (RuntimeWarning: overflow, invalid value) are answered by the analyses' own checks.
        for category in (
            DeprecationWarning,
            PendingDeprecationWarning,
            FutureWarning,
            RuntimeWarning,
        ):
            warnings.simplefilter("ignore", category)
        return run(args)


def run(args: argparse.Namespace) -> int:
    """Run a parsed command: ManipError → one line and exit 2."""
    func: Callable[[argparse.Namespace], int] = args.func
    command = getattr(args, "command", None) or "manip"
    try:
        with ExitStack() as stack:
            stack.enter_context(_limits_of(args))
            return func(args)
    except ManipError as exc:
        print(f"manip {command}: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("manip: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        raise  # manip.cli.main quiets standard output and exits 0
    except OSError as exc:  # inputs and outputs have their own errors: this is stdout
        raise OSError(exc.errno, exc.strerror) from None
    except MemoryError:
        print(
            f"manip {command}: error: out of memory (lower the request or --max-memory)",
            file=sys.stderr,
        )
        return 2
    except RecursionError:
        print(f"manip {command}: error: input nested too deeply", file=sys.stderr)
        return 2
    except Exception as exc:  # noqa: BLE001 - the CLI never shows a traceback
        print(
            f"manip {command}: internal error ({type(exc).__name__}: {_one_line(exc)}); "
            "please report it",
            file=sys.stderr,
        )
        return 1


def _limits_of(args: argparse.Namespace):
    from manip.safety import resource_limits

    return resource_limits(
        memory=getattr(args, "max_memory", None), samples=getattr(args, "max_samples", None)
    )


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split()) or first_line(repr(exc))
    return text if len(text) <= 1000 else text[:999] + "…"
