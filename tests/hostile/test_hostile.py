"""The hostile corpus against the ``manip`` command line (one test per case of
:data:`hostile.cases.CASES`)."""

from __future__ import annotations

import pytest

from .cases import CASES, Case
from .fixtures import INPUTS, Tree
from .harness import Runner, problems, strace_command, summary

THREATS = {c.threat for c in CASES}


@pytest.mark.parametrize(
    "case", [pytest.param(c, id=c.id, marks=[pytest.mark.slow] if c.slow else []) for c in CASES]
)
def test_hostile_cli(
    case: Case, hostile_runner: Runner, hostile_tree: Tree, hostile_record: list[dict[str, object]]
) -> None:
    """One line on stderr, an allowed exit status, nothing read, written or leaked that should
    not be, within 1 GiB and 30 s."""
    outcome = hostile_runner.outcome(case)
    found = problems(case, outcome, hostile_tree)
    hostile_record.append(summary(case, outcome, found))
    stderr = outcome.stderr.decode("utf-8", errors="replace").strip()
    assert not found, "; ".join(found) + f"\n  stderr: {stderr[:400]!r}"


def test_corpus_covers_every_threat() -> None:
    """At least 100 cases over the six classes of threat, each input used by some case."""
    assert len(CASES) >= 100
    assert len(THREATS) == 6, THREATS
    used = " ".join(" ".join(c.argv) for c in CASES)
    unused = [name for name in INPUTS if f"{{input:{name}}}" not in used]
    assert not unused, f"inputs no case uses: {unused}"


def test_strace_checks_library_reads() -> None:
    """Reads by C++ libraries (Pinocchio, assimp, coal) are only seen with strace."""
    if strace_command() is None:
        pytest.skip(
            "strace is not installed (or ptrace is not allowed): only Python's own opens "
            "are checked"
        )
