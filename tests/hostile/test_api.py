"""Hostile calls of the Python API (:data:`hostile.api_cases.API_CASES`), each in a guarded
subprocess: a :class:`manip.errors.ManipError` subclass, never another exception."""

from __future__ import annotations

import pytest

from .api_cases import API_CASES
from .fixtures import Tree
from .harness import Runner, api_case, api_verdict, problems, summary


@pytest.mark.parametrize("api_name", list(API_CASES))
def test_hostile_api(
    api_name: str,
    hostile_runner: Runner,
    hostile_tree: Tree,
    hostile_record: list[dict[str, object]],
) -> None:
    """The call raises a ManipError (or returns, where allowed) within 1 GiB and 30 s."""
    case = api_case(api_name)
    outcome = hostile_runner.outcome(case, ("--api",))
    found = api_verdict(outcome, API_CASES[api_name].may_return)
    found += problems(case, outcome, hostile_tree, cli=False)
    hostile_record.append(summary(case, outcome, found))
    assert not found, "; ".join(found)
