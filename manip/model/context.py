"""Per-thread scratch space of a robot, Pinocchio's way: the model is constant, data is scratch.

A :class:`~manip.model.robot.Robot` is immutable and picklable (studies send robots to worker
processes). What analyses write while they run lives elsewhere:

* a :class:`RobotContext` per thread: ``pinocchio.Data`` and ``GeometryData`` (so that threads
  sharing one robot never share scratch space);
* a :class:`KernelCache` per process: compiled kernels, symbolic mirrors and other derived
  evaluators, built on first use and shared by threads (they are pure functions of the model).

Neither travels with a pickled robot: both are rebuilt on first use in the new process.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Hashable
from dataclasses import dataclass, field
from typing import Any, Generic, NamedTuple, TypeVar

import pinocchio as pin

T = TypeVar("T")


@dataclass
class RobotContext:
    """One thread's scratch space for one robot.

    Attributes:
        data: Pinocchio's ``Data`` of the model.
        collision_data: ``GeometryData`` of the collision model.
        visual_data: ``GeometryData`` of the visual model (made on first use).
    """

    data: pin.Data
    collision_data: pin.GeometryData
    _visual_model: pin.GeometryModel = field(repr=False)
    _visual_data: pin.GeometryData | None = field(default=None, repr=False)

    @property
    def visual_data(self) -> pin.GeometryData:
        if self._visual_data is None:
            self._visual_data = pin.GeometryData(self._visual_model)
        return self._visual_data


class CacheKey(NamedTuple, Generic[T]):
    """A key of a :class:`KernelCache` entry whose value has type ``T``.

    Made by a :class:`CacheSlot` (``SLOT(frame_id, backend)``); two keys are equal when their
    slot and parts are. A named tuple: making, hashing and comparing one stays cheap on the
    per-call paths of the batch kernels.
    """

    slot: str
    parts: tuple[Hashable, ...] = ()


class CacheSlot(Generic[T]):
    """One kind of derived evaluator kept per robot, owned by one module.

    A module declares its slots once, with the type of their values, and every read and write
    goes through keys made by them, so that a type checker knows what an entry holds and no two
    modules can collide on a key::

        MIRROR: CacheSlot[SymbolicModel] = CacheSlot("symbolic.mirror")
        mirror = robot.cache.get_or_build(MIRROR(frame), lambda: build(robot, frame))

    Raises:
        ValueError: a second slot of the same name (a programming error, at import time).
    """

    _names: set[str] = set()
    _names_lock = threading.Lock()

    def __init__(self, name: str) -> None:
        with CacheSlot._names_lock:
            if name in CacheSlot._names:
                raise ValueError(f"cache slot {name!r} is declared twice")
            CacheSlot._names.add(name)
        self.name = name

    def __call__(self, *parts: Hashable) -> CacheKey[T]:
        return CacheKey(self.name, parts)

    def __repr__(self) -> str:
        return f"CacheSlot({self.name!r})"


class KernelCache:
    """Derived evaluators of one robot, shared by the threads of a process.

    Entries are compiled kernels, symbolic mirrors, solver structures: pure functions of the
    model, built on first use (:meth:`get_or_build`, once, under a lock) and dropped when the
    robot is pickled (they hold closures and C handles). Keys come from :class:`CacheSlot`.
    """

    def __init__(self) -> None:
        self._entries: dict[CacheKey[Any], Any] = {}
        self._lock = threading.RLock()

    def get_or_build(self, key: CacheKey[T], build: Callable[[], T]) -> T:
        """The entry for ``key``, built by ``build()`` the first time."""
        try:
            return self._entries[key]  # type: ignore[no-any-return]
        except KeyError:
            pass
        with self._lock:
            if key not in self._entries:
                self._entries[key] = build()
            return self._entries[key]  # type: ignore[no-any-return]

    def get(self, key: CacheKey[T]) -> T | None:
        """The entry for ``key``, or ``None``."""
        return self._entries.get(key)

    def put(self, key: CacheKey[T], value: T) -> None:
        """Set the entry for ``key`` (replacing one that is there)."""
        with self._lock:
            self._entries[key] = value

    def discard(self, key: CacheKey[Any]) -> None:
        """Drop the entry for ``key`` if there is one."""
        with self._lock:
            self._entries.pop(key, None)

    def clear(self, slot: CacheSlot[Any] | None = None) -> None:
        """Drop every entry (of one slot only, when given)."""
        with self._lock:
            if slot is None:
                self._entries.clear()
            else:
                for key in [k for k in self._entries if k.slot == slot.name]:
                    del self._entries[key]

    def __contains__(self, key: object) -> bool:
        return key in self._entries

    def __len__(self) -> int:
        return len(self._entries)

    def slots(self) -> dict[str, int]:
        """How many entries each slot holds (for inspection and tests)."""
        counts: dict[str, int] = {}
        for key in list(self._entries):
            counts[key.slot] = counts.get(key.slot, 0) + 1
        return counts

    def __reduce__(self) -> Any:  # never pickled with its contents (closures, C handles)
        return (KernelCache, ())


class ContextStore:
    """The per-thread contexts and the per-process kernel cache of one robot."""

    def __init__(self) -> None:
        self._local = threading.local()
        self.kernels = KernelCache()

    def context(self, model: pin.Model, collision: pin.GeometryModel, visual: pin.GeometryModel):
        """This thread's :class:`RobotContext` (made on first use)."""
        ctx = getattr(self._local, "context", None)
        if ctx is None:
            ctx = RobotContext(model.createData(), pin.GeometryData(collision), visual)
            self._local.context = ctx
        return ctx

    def __reduce__(self) -> Any:  # a fresh store in the receiving process
        return (ContextStore, ())


__all__ = ["CacheKey", "CacheSlot", "ContextStore", "KernelCache", "RobotContext"]
