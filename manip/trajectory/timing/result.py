"""The result of a time-optimal timing: the timed path, or why no timing meets the limits."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from manip.spatial import FloatArray
from manip.trajectory.base import TimeParameterized

__all__ = ["STATUSES", "TimeOptimalResult"]

#: Values of :attr:`TimeOptimalResult.status`: ``"optimal"`` (a timing was found), else why
#: not: ``"no-speed"`` (no path speed meets the limits at a grid point, e.g. a torque limit
#: below gravity), ``"cannot-stop"`` (the limits cannot bring the arm to the end speed in
#: time), ``"start-speed"`` (the start speed is outside the controllable set), ``"stalled"``
#: (zero speed at both ends of a grid interval: a finer grid may help), ``"between-grid"``
#: (with ``dense``: a torque limit below gravity's is broken between grid points and slowing
#: down cannot meet it: a finer grid may help).
STATUSES = ("optimal", "no-speed", "cannot-stop", "start-speed", "stalled", "between-grid")


@dataclass(frozen=True)
class TimeOptimalResult:
    """A time-optimal timing of a path, or why there is none.

    Infeasibility is a status, not an exception (``strict=True`` in
    :func:`~manip.trajectory.timing.time_optimal` raises
    :class:`~manip.errors.TimingInfeasible` instead): when no timing meets the limits,
    ``feasible`` is False, ``trajectory`` is ``None``, ``duration`` is ``nan``, ``sd``,
    ``sdd``, ``t``, ``usage`` and ``active`` are empty, and ``controllable`` / ``max_sd`` hold
    what the passes found before they stopped (``nan`` elsewhere).

    Attributes:
        trajectory: The timed path, ``q(s(t))``; its ``timing`` is a degree-2
            :class:`PiecewisePolynomial` with one piece per grid interval (``None`` when
            infeasible).
        duration: Its duration [s] (``nan`` when infeasible).
        s: Grid of the path parameter, shape (N + 1,).
        sd: Path speed ``ṡ`` at the grid points, shape (N + 1,) [1/s in units of s].
        sdd: Path acceleration ``s̈`` on each interval, shape (N,).
        t: Time at each grid point, shape (N + 1,) [s].
        controllable: Controllable squared path speeds ``[lo, hi]`` per grid point, (N + 1, 2).
        max_sd: Largest path speed each grid point admits on its own (the "maximum velocity
            curve" of the velocity, acceleration and torque limits), shape (N + 1,).
        active: Per interval, the limit used the most (``"acceleration joint 3"``,
            ``"velocity joint 1"``, ``"torque joint 2"``; ``"none"`` below 99.9 % of every
            limit).
        usage: Per interval, ``|value| / limit`` of that limit (1 when it is active).
        compute_time: Wall-clock time of the computation [s] (in :meth:`to_dict` only when
            asked for: it differs between identical runs).
        scheme: ``"interpolation"`` or ``"collocation"``.
        torque: Whether torque limits were part of the problem.
        backend: Which passes ran: ``"compiled"`` or ``"numpy"``.
        slowdown: Uniform slow-down applied last, with ``dense``, to the locally tightened
            timing (:mod:`~manip.trajectory.timing.tighten`): what the cuts leave (typically
            ≤ 1 + 1e-5), plus 1e-12 for rounding (1 with ``dense=False`` or when infeasible).
        rounds: How many times the passes ran (1 with ``dense=False``; more when limits broken
            between grid points were added as cuts and the passes solved again; 1 when
            infeasible).
        cuts: How many limits at points between grid points were added (0 with
            ``dense=False``).
        feasible: Whether a timing meets the limits.
        status: ``"optimal"`` or why not (:data:`STATUSES`).
        reason: Why not, in one sentence (``""`` when feasible).
        s_infeasible: Path parameter where the problem was found (``nan`` when feasible).
    """

    trajectory: TimeParameterized | None
    duration: float
    s: FloatArray
    sd: FloatArray
    sdd: FloatArray
    t: FloatArray
    controllable: FloatArray
    max_sd: FloatArray
    active: tuple[str, ...]
    usage: FloatArray
    compute_time: float
    scheme: str
    torque: bool
    backend: str = "numpy"
    slowdown: float = 1.0
    rounds: int = 1
    cuts: int = 0
    feasible: bool = True
    status: str = "optimal"
    reason: str = ""
    s_infeasible: float = math.nan

    @property
    def grid_size(self) -> int:
        """Number of grid intervals N."""
        return int(self.s.size - 1)

    def active_fractions(self) -> dict[str, float]:
        """Fraction of the duration spent with each limit active (``"none"`` included; empty
        when infeasible)."""
        if not self.feasible:
            return {}
        dt = np.diff(self.t)
        out: dict[str, float] = {}
        for name, d in zip(self.active, dt):
            out[name] = out.get(name, 0.0) + float(d)
        total = float(dt.sum())
        return {k: v / total for k, v in sorted(out.items(), key=lambda kv: -kv[1])}

    def timings(self) -> dict[str, float]:
        """Wall-clock seconds of the computation (``compute_time``)."""
        return {"compute_time": float(self.compute_time)}

    def to_dict(self, timings: bool = False) -> dict[str, Any]:
        """Plain values, ready for JSON (``duration`` and ``s_infeasible`` are ``None`` when
        they do not apply).

        Args:
            timings: Add ``"timings"`` (:meth:`timings`). Off, the same inputs give the same
                dict.
        """
        out = {
            "feasible": self.feasible,
            "status": self.status,
            "reason": self.reason,
            "s_infeasible": None if math.isnan(self.s_infeasible) else self.s_infeasible,
            "duration": self.duration if self.feasible else None,
            "grid_size": self.grid_size,
            "scheme": self.scheme,
            "torque": self.torque,
            "slowdown": self.slowdown,
            "rounds": self.rounds,
            "cuts": self.cuts,
            "s": self.s.tolist(),
            "sd": self.sd.tolist(),
            "sdd": self.sdd.tolist(),
            "t": self.t.tolist(),
            "active": list(self.active),
            "active_fractions": self.active_fractions(),
        }
        if timings:
            out["timings"] = self.timings()
        return out
