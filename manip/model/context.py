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
from typing import Any, TypeVar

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


class KernelCache(dict):
    """Derived evaluators of one robot, shared by the threads of a process (a ``dict``).

    :meth:`get_or_build` builds an entry once under a lock; the cache is dropped when the robot
    is pickled.
    """

    def __init__(self) -> None:
        super().__init__()
        self._lock = threading.RLock()

    def get_or_build(self, key: Hashable, build: Callable[[], T]) -> T:
        """The entry for ``key``, built by ``build()`` the first time."""
        try:
            return self[key]
        except KeyError:
            pass
        with self._lock:
            if key not in self:
                self[key] = build()
            return self[key]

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


__all__ = ["ContextStore", "KernelCache", "RobotContext"]
