"""Hostile calls of the Python API: each must raise a :class:`manip.errors.ManipError` subclass
(never a bare ``TypeError``, ``ValueError``, ``MemoryError``, …) within the corpus' budget.

They run one per subprocess through ``run_case.py --api NAME`` with the same 1 GiB / 30 s guard
as the command-line cases: an unbounded allocation inside the pytest process would take the
test run, or the machine, down with it. This module imports manip only inside the calls.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class ApiCase:
    """A call that must raise a ManipError (or, with ``may_return``, return in time)."""

    id: str
    call: Callable[[], Any]
    may_return: bool = False


def _puma() -> Any:
    import manip

    return manip.load("puma560")


def _pose(x: float = 0.5) -> Any:
    import numpy as np

    T = np.eye(4)
    T[:3, 3] = (x, 0.15, 0.1)
    return T


def _quintic() -> Any:
    import numpy as np

    from manip import trajectory as tr

    return tr.quintic(np.zeros(6), np.ones(6), 1.0)


def _ik_solve_all_starts(starts: Any) -> Callable[[], Any]:
    def call() -> Any:
        from manip import ik

        return ik.solve_all(_puma(), _pose(), starts=starts)

    return call


def _ik_batch_broadcast() -> Any:
    import numpy as np

    from manip import ik

    return ik.solve_batch(_puma(), np.broadcast_to(_pose(), (10**9, 4, 4)))


def _ik_unbounded_restarts() -> Any:
    from manip import ik

    return ik.solve(_puma(), _pose(x=3.0), max_restarts=10**12, time_budget=1e12)


def _fk_batch_broadcast() -> Any:
    import numpy as np

    import manip

    return manip.fk_batch(_puma(), np.broadcast_to(np.zeros(6), (10**10, 6)))


def _sample(**kwargs: Any) -> Callable[[], Any]:
    def call() -> Any:
        return _quintic().sample(**kwargs)

    return call


def _check_q(q: Callable[[Any], Any], **kwargs: Any) -> Callable[[], Any]:
    def call() -> Any:
        robot = _puma()
        return robot.check_q(q(robot), **kwargs)

    return call


def _fk(q: Callable[[], Any]) -> Callable[[], Any]:
    def call() -> Any:
        import manip

        return manip.fk(_puma(), q())

    return call


def _complex_q(robot: Any) -> Any:
    import numpy as np

    return np.full(robot.nq, 1 + 2j)


def _configuration_unhashable() -> Any:
    return _puma().configuration(["qn"])  # type: ignore[arg-type]


def _load(spec: Any) -> Callable[[], Any]:
    def call() -> Any:
        import manip

        return manip.load(spec)

    return call


def _workspace(**kwargs: Any) -> Callable[[], Any]:
    def call() -> Any:
        from manip.workspace import compute_workspace

        return compute_workspace(_puma(), progress=False, **kwargs)

    return call


def _singularity_map_huge() -> Any:
    from manip.singularity import singularity_map

    return singularity_map(_puma(), (1, 2), resolution=10**6)


CASES = [
    ApiCase("ik-solve-all-starts-1e9", _ik_solve_all_starts(10**9)),
    ApiCase("ik-solve-all-starts-str", _ik_solve_all_starts("many")),
    ApiCase("ik-solve-batch-1e9-targets", _ik_batch_broadcast),
    ApiCase("ik-solve-unbounded-restarts", _ik_unbounded_restarts, may_return=True),
    ApiCase("fk-batch-1e10-configurations", _fk_batch_broadcast),
    ApiCase("traj-sample-dt-1e-12", _sample(dt=1e-12)),
    ApiCase("traj-sample-n-1e12", _sample(n=10**12)),
    ApiCase("check-q-limits-bogus", _check_q(lambda r: r.configuration("qn"), limits="bogus")),
    ApiCase("check-q-complex", _check_q(_complex_q)),
    ApiCase("fk-q-dict", _fk(lambda: {"q": 0.0})),
    ApiCase("fk-q-ragged", _fk(lambda: [[0.0, 0.0], [0.0]])),
    ApiCase("configuration-unhashable", _configuration_unhashable),
    ApiCase("load-nul-path", _load("arm\0.yaml")),
    ApiCase("workspace-samples-1e12", _workspace(samples=10**12)),
    ApiCase("singularity-map-resolution-1e6", _singularity_map_huge),
]
API_CASES: dict[str, ApiCase] = {c.id: c for c in CASES}
assert len(API_CASES) == len(CASES), "API case ids must be unique"
