"""Running the ``manip`` command line in-process for the tests: exit code and output, and the
check that a refusal is one clean line on stderr."""

from __future__ import annotations

from manip.cli import main

__all__ = ["assert_one_line_error", "run", "run_catching_exit"]


def run(capsys, *argv) -> tuple[int, str, str]:
    """``main(argv)`` (every argument as text): exit code, stdout, stderr."""
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def run_catching_exit(capsys, *argv) -> tuple[int, str, str]:
    """Like :func:`run`, with argparse's ``SystemExit`` (bad arguments) as the exit code."""
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exc:
        code = exc.code
    out, err = capsys.readouterr()
    return code, out, err


def assert_one_line_error(code, out, err, *needles) -> None:
    """Exit code 2 and one line on stderr, no traceback, every needle in that line."""
    assert code == 2, (code, out, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "Traceback" not in err
    for needle in needles:
        assert needle in lines[0], lines[0]
