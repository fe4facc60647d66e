"""The settings of a workspace computation (:class:`WorkspaceOptions`), checked when made."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from manip.errors import InvalidInput
from manip.kinematics.jacobians import TASK_ROWS
from manip.safety import quote
from manip.validate import choice, flag, number, positive
from manip.workspace.grid import check_resolution
from manip.workspace.orientation import ORIENTATION_MODES
from manip.workspace.sampling import DEFAULT_CHUNK, check_count, check_sampler

#: Default ``max_samples`` with a tolerance: this many times ``samples`` (five doublings).
DEFAULT_CAP_FACTOR = 32


@dataclass(frozen=True)
class WorkspaceOptions:
    """Settings of :func:`~manip.workspace.compute_workspace`.

    Attributes:
        samples: Configurations to draw.
        resolution: Voxel edge [m] (pixel edge for planar arms).
        seed: Seed of the sampler (and so of every number in the result).
        sampler: ``"uniform"`` (numpy), ``"sobol"`` or ``"halton"`` (scipy's ``qmc``,
            scrambled and seeded).
        frame: Frame whose origin is sampled (the tool frame by default).
        chunk: Configurations per chunk (bounds the working memory: ≈ 0.6 KB per
            configuration of a 7-joint arm with manipulability, ≈ 10 MB at the default; chunks
            of 8–16 k run fastest, their arrays staying in cache).
        self_collision: Drop configurations in self-collision (the robot's
            :class:`~manip.model.collision.CollisionWorld`: its collision model and pairs,
            Pinocchio's batch ``computeCollisionsInParallel`` over a ``GeometryPool``, one
            thread, stopping at a configuration's first collision). Measured: ≈ 140–200 k
            configurations/s on the D-H arms' primitive proxies, ≈ 26 k/s on the Panda's meshes
            (erd), so this filter, not the kinematics, sets the pace.
        min_manipulability: Drop configurations whose manipulability (in ``task``) is below.
        orientation_bins: Number of orientation bins; enables the reachability index.
        orientation_mode: ``"approach"`` (the frame's z-axis on the sphere) or ``"so3"`` (full
            orientation); planar arms always bin their in-plane angle. See
            :mod:`manip.workspace.orientation`.
        task: Task space of the manipulability (default
            :func:`~manip.singularity.default_task`).
        manipulability: Compute the manipulability (per-cell mean and maximum, histogram).
            Off, only poses are evaluated (≈ 4× faster); ``min_manipulability`` needs it.
        convergence: Build the convergence table.
        progress: Progress bar on stderr (``None``: when stderr is a terminal and ``tqdm`` is
            installed).
        keep_points: Kept positions (and their configurations) returned for figures and
            scenes: the first ones kept.
        tolerance: Keep drawing until the volume (area) estimate is stable within this
            relative change (e.g. ``0.01``): ``samples`` are drawn first, then the count
            doubles (the same stream continues) until the change from the previous count and
            the estimate's own sampling error are both at most ``tolerance`` × the estimate,
            or a cap stops it (the result then says ``converged=False``, with the last
            change). ``None``: draw ``samples`` and stop.
        max_samples: With ``tolerance``: the most configurations to draw (default
            :data:`DEFAULT_CAP_FACTOR` × ``samples``); the last round is cut to it. The
            sample limit in force applies to it.
        max_time: With ``tolerance``: the most seconds to spend drawing (``None``: no time
            cap). A round that would run past it is not started, and a run past it stops
            after its current chunk; a run stopped by time depends on the machine's speed
            (the result records the samples drawn).
    """

    samples: int = 1_000_000
    resolution: float = 0.02
    seed: int = 0
    sampler: str = "uniform"
    frame: str | None = None
    chunk: int = DEFAULT_CHUNK
    self_collision: bool = False
    min_manipulability: float | None = None
    orientation_bins: int | None = None
    orientation_mode: str = "approach"
    task: str | None = None
    manipulability: bool = True
    convergence: bool = True
    progress: bool | None = None
    keep_points: int = 100_000
    tolerance: float | None = None
    max_samples: int | None = None
    max_time: float | None = None

    def __post_init__(self) -> None:
        for name, minimum in (("samples", 1), ("seed", 0), ("chunk", 1), ("keep_points", 0)):
            self._set(name, check_count(getattr(self, name), name, minimum=minimum))
        if self.orientation_bins is not None:
            self._set("orientation_bins", check_count(self.orientation_bins, "orientation_bins"))
        self._set("resolution", check_resolution(self.resolution))
        check_sampler(self.sampler)
        if self.frame is not None and not isinstance(self.frame, str):
            raise InvalidInput(f"frame must be a frame name or None, got {quote(self.frame)}")
        for name in ("self_collision", "manipulability", "convergence"):
            self._set(name, flag(getattr(self, name), name))
        if self.progress is not None:
            self._set("progress", flag(self.progress, "progress (or None)"))
        choice(self.orientation_mode, "orientation_mode", ORIENTATION_MODES)
        if self.task is not None:
            choice(self.task, "task", tuple(TASK_ROWS))
        if self.min_manipulability is not None:
            self._set("min_manipulability", self._threshold())
        self._check_caps()

    def _check_caps(self) -> None:
        """``tolerance``, ``max_samples`` and ``max_time``, checked and normalised."""
        if self.tolerance is None:
            for name in ("max_samples", "max_time"):
                if getattr(self, name) is not None:
                    raise InvalidInput(f"{name} caps a run with a tolerance: set tolerance too")
            return
        tol = positive(self.tolerance, "tolerance (a relative change)")
        if tol > 1.0:
            raise InvalidInput(
                f"tolerance is a relative change, at most 1, got {quote(self.tolerance)}"
            )
        self._set("tolerance", tol)
        if self.max_samples is not None:
            cap = check_count(self.max_samples, "max_samples")
            if cap < self.samples:
                raise InvalidInput(
                    f"max_samples ({cap:,}) must be at least samples ({self.samples:,})"
                )
            self._set("max_samples", cap)
        if self.max_time is not None:
            self._set("max_time", positive(self.max_time, "max_time [s]"))

    @property
    def sample_cap(self) -> int:
        """The most configurations this run may draw: ``samples`` without a tolerance,
        else ``max_samples`` (default :data:`DEFAULT_CAP_FACTOR` × ``samples``)."""
        if self.tolerance is None:
            return self.samples
        if self.max_samples is not None:
            return self.max_samples
        return DEFAULT_CAP_FACTOR * self.samples

    def _set(self, name: str, value: Any) -> None:
        object.__setattr__(self, name, value)

    def _threshold(self) -> float:
        """``min_manipulability`` as a float, checked."""
        try:
            value = number(self.min_manipulability, "min_manipulability", minimum=0.0)
        except InvalidInput:
            raise InvalidInput(
                f"min_manipulability must be a non-negative number, "
                f"got {quote(self.min_manipulability)}"
            ) from None
        if not self.manipulability:
            raise InvalidInput("min_manipulability needs manipulability=True")
        return value

    def replace(self, **changes: Any) -> WorkspaceOptions:
        """A copy with some fields changed.

        Raises:
            InvalidInput: an unknown field (the valid ones are listed) or a bad value.
        """
        names = [f.name for f in dataclasses.fields(self)]
        unknown = [k for k in changes if k not in names]
        if unknown:
            raise InvalidInput(
                f"unknown workspace option(s) {', '.join(unknown)} (valid: {', '.join(names)})"
            )
        return dataclasses.replace(self, **changes)


__all__ = ["DEFAULT_CAP_FACTOR", "WorkspaceOptions"]
