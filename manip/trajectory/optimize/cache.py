"""Built spline NLPs, kept by structure so that a repeated call only solves.

The NLP is built once per structure (:class:`NLPKey`: degrees of freedom, waypoint count,
degree, segments, objective, which limits are finite, waypoint-time mode, robot and payload for
torques, IPOPT options) with the waypoints, breakpoints, limits and scales as parameters or
bounds. Kinematic problems are kept in this module (:data:`KINEMATIC_NLPS`), problems with
dynamics in the robot's :class:`~manip.model.context.KernelCache` (one :class:`NLPCache` under
:data:`ROBOT_CACHE_KEY`), dropped with it. Each :class:`NLPCache` keeps at most
:data:`CACHE_SIZE` NLPs (the oldest goes first) and none estimated above :data:`CACHE_BYTES`.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from manip.model.context import CacheKey, CacheSlot
from manip.trajectory.optimize.nlp import SplineNLP
from manip.trajectory.optimize.problem import SplineProblem

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = [
    "CACHE_BYTES",
    "CACHE_SIZE",
    "KINEMATIC_NLPS",
    "ROBOT_CACHE_KEY",
    "ROBOT_NLPS",
    "DynamicsKey",
    "NLPCache",
    "NLPKey",
    "cached_nlp",
    "clear_cache",
    "nlp_key",
]

#: NLPs kept per cache (the oldest goes first).
CACHE_SIZE = 32
#: NLPs estimated (:func:`~.nlp.nlp_bytes`) above this are solved but not kept in a cache.
CACHE_BYTES = 256 * 2**20


@dataclass(frozen=True)
class DynamicsKey:
    """What the torques of an NLP depend on.

    Attributes:
        model: ``id`` of the robot's Pinocchio model.
        payload: The payload's settings (sorted items, as text), or ``None``.
        collocation: Gauss points per spline piece.
    """

    model: int
    payload: str | None
    collocation: int


@dataclass(frozen=True)
class NLPKey:
    """The structure of a spline NLP: problems with equal keys share one NLP.

    Attributes:
        dof: Joints.
        waypoints: Waypoint count M.
        degree: Spline degree.
        segments: Pieces per waypoint interval.
        objective: ``"time"``, ``"jerk"`` or ``"effort"``.
        kinds: Whether the velocity, acceleration and jerk limits are finite somewhere.
        free_times: The waypoint times are variables.
        torque: The torques are constrained.
        dynamics: The torques' dependencies, ``None`` without dynamics.
        ipopt: The IPOPT options (sorted items, as text).
    """

    dof: int
    waypoints: int
    degree: int
    segments: int
    objective: str
    kinds: tuple[bool, bool, bool]
    free_times: bool
    torque: bool
    dynamics: DynamicsKey | None
    ipopt: str


def nlp_key(problem: SplineProblem, ipopt: dict[str, Any]) -> NLPKey:
    """The structure of ``problem`` solved with the IPOPT options ``ipopt``."""
    dynamics = None
    if problem.dynamics:
        assert problem.robot is not None
        payload = problem.payload
        dynamics = DynamicsKey(
            model=id(problem.robot.model),
            payload=None if payload is None else repr(sorted(payload.to_dict().items())),
            collocation=problem.collocation,
        )
    return NLPKey(
        dof=problem.dof,
        waypoints=int(problem.waypoints.shape[0]),
        degree=problem.degree,
        segments=problem.segments,
        objective=problem.objective,
        kinds=problem.kinds,
        free_times=problem.free_times,
        torque=problem.torque,
        dynamics=dynamics,
        ipopt=repr(sorted(ipopt.items())),
    )


class NLPCache:
    """At most ``size`` built NLPs by :class:`NLPKey`, the oldest dropped first; thread-safe."""

    def __init__(self, size: int = CACHE_SIZE) -> None:
        self.size = size
        self._entries: dict[NLPKey, SplineNLP] = {}
        self._lock = threading.Lock()

    def get(self, key: NLPKey) -> SplineNLP | None:
        """The NLP of ``key``, or ``None``."""
        with self._lock:
            return self._entries.get(key)

    def put(self, key: NLPKey, nlp: SplineNLP) -> None:
        """Keep ``nlp`` under ``key`` (dropping the oldest entry when full)."""
        with self._lock:
            if key not in self._entries and len(self._entries) >= self.size:
                self._entries.pop(next(iter(self._entries)))
            self._entries[key] = nlp

    def clear(self) -> None:
        """Forget every NLP."""
        with self._lock:
            self._entries.clear()

    def __len__(self) -> int:
        return len(self._entries)


#: The NLPs of kinematic problems (without a robot's dynamics).
KINEMATIC_NLPS = NLPCache()

#: A robot's :class:`NLPCache` (problems with its dynamics), in its kernel cache.
ROBOT_NLPS: CacheSlot[NLPCache] = CacheSlot("trajectory.optimize.nlps")
#: The key of a robot's :class:`NLPCache` in ``robot.cache`` (the slot has one entry).
ROBOT_CACHE_KEY: CacheKey[NLPCache] = ROBOT_NLPS()


def clear_cache() -> None:
    """Forget the cached NLPs of kinematic problems (torque problems live in ``robot.cache``)."""
    KINEMATIC_NLPS.clear()


def cached_nlp(
    key: NLPKey, robot: Robot | None, build: Callable[[], SplineNLP], nbytes: float
) -> tuple[SplineNLP, bool]:
    """The cached NLP for ``key`` (in ``robot.cache`` when it holds a robot's dynamics), or a
    new one from ``build()``, kept unless ``nbytes`` exceeds :data:`CACHE_BYTES`;
    ``(nlp, built now)``."""
    store = KINEMATIC_NLPS if robot is None else robot.cache.get_or_build(ROBOT_CACHE_KEY, NLPCache)
    found = store.get(key)
    if found is not None:
        return found, False
    built = build()
    if nbytes <= CACHE_BYTES:
        store.put(key, built)
    return built, True
