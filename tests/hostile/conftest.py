"""Session fixtures of the hostile corpus: the fixture tree and a pool that runs the selected
cases two at a time (``$MANIP_HOSTILE_WORKERS``) while the tests wait for their own."""

from __future__ import annotations

import json
import os
from collections.abc import Iterator
from pathlib import Path

import pytest

from .cases import BY_ID, Case
from .fixtures import Tree, build_tree
from .harness import Runner, api_case, strace_command


@pytest.fixture(scope="session")
def hostile_tree(tmp_path_factory: pytest.TempPathFactory) -> Tree:
    """The fixture tree (secrets, hostile inputs, victims), built once per session."""
    return build_tree(tmp_path_factory.mktemp("hostile"))


@pytest.fixture(scope="session")
def hostile_runner(request: pytest.FixtureRequest, hostile_tree: Tree) -> Iterator[Runner]:
    """The pool, with every selected case queued in collection order."""
    strace_command()  # probe once, before the threads start
    runner = Runner(hostile_tree, int(os.environ.get("MANIP_HOSTILE_WORKERS", "2")))
    for item in request.session.items:
        params = getattr(getattr(item, "callspec", None), "params", {})
        if isinstance(params.get("case"), Case) and params["case"].id in BY_ID:
            runner.submit(params["case"])
        elif isinstance(params.get("api_name"), str):
            runner.submit(api_case(params["api_name"]), ("--api",))
    yield runner
    runner.pool.shutdown(wait=False, cancel_futures=True)


@pytest.fixture(scope="session")
def hostile_record() -> Iterator[list[dict[str, object]]]:
    """Per-case summaries, written as JSON lines to ``$MANIP_HOSTILE_REPORT`` if it is set."""
    rows: list[dict[str, object]] = []
    yield rows
    target = os.environ.get("MANIP_HOSTILE_REPORT")
    if target:
        Path(target).write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")
