"""Resource budgets: estimate what a request needs before allocating it, refuse what is too big.

Every analysis whose memory or work grows with a user's number (samples, grid points, time steps,
restarts, links) calls :func:`require_memory` or :func:`require_count` with its estimate *before*
allocating. Over the limit in force it raises :class:`~manip.errors.ResourceLimitExceeded`, whose
one-line message names the request, the estimate, the limit and how to raise it.

The limits are per context (a :class:`contextvars.ContextVar`), so threads and asyncio tasks can
each have their own; the command line sets them from ``--max-memory`` and ``--max-samples``, and
Python callers use :func:`resource_limits`::

    with manip.safety.resource_limits(memory="16G"):
        result = compute_workspace(robot, samples=10**10)
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass, replace

from manip.errors import InvalidInput, ResourceLimitExceeded

KiB = 1024
MiB = 1024 * KiB
GiB = 1024 * MiB

#: Bytes one computation may allocate by default (its largest arrays added up).
DEFAULT_MEMORY = 4 * GiB
#: Configurations (or other evaluations) one computation may perform by default (≈ 7 min of
#: workspace sampling on one core).
DEFAULT_SAMPLES = 10**9
#: Joints a robot may have (a humanoid with hands has ≈ 60).
DEFAULT_JOINTS = 200
#: Bytes of one robot description (URDF, D-H YAML), world, map or trajectory file.
DEFAULT_FILE_BYTES = 16 * MiB
#: Bytes of one mesh file a URDF names.
DEFAULT_MESH_BYTES = 128 * MiB
#: Waypoints of one trajectory (a joint-space path through more is a job for a planner or
#: a spline fit; 5 000 take ≈ 4 s to time and record).
DEFAULT_WAYPOINTS = 5_000
#: Bytes of one D-H table file (200 links take ≈ 40 KiB; YAML parses ≈ 1 MiB/s).
DEFAULT_TABLE_BYTES = 1 * MiB


@dataclass(frozen=True)
class ResourceLimits:
    """The limits in force.

    Attributes:
        memory: Bytes one computation may allocate [B].
        samples: Evaluations (configurations, grid points, time samples, restarts) one
            computation may perform.
        joints: Joints a robot model may have.
        file_bytes: Size of one input file read as text [B].
        mesh_bytes: Size of one mesh file [B].
        table_bytes: Size of one D-H table file [B].
        waypoints: Waypoints of one trajectory.
    """

    memory: int = DEFAULT_MEMORY
    samples: int = DEFAULT_SAMPLES
    joints: int = DEFAULT_JOINTS
    file_bytes: int = DEFAULT_FILE_BYTES
    mesh_bytes: int = DEFAULT_MESH_BYTES
    table_bytes: int = DEFAULT_TABLE_BYTES
    waypoints: int = DEFAULT_WAYPOINTS


#: The option (CLI) / keyword (Python) that raises each limit, quoted in messages.
_RAISED_BY = {
    "memory": "--max-memory (Python: manip.safety.resource_limits(memory=...))",
    "samples": "--max-samples (Python: manip.safety.resource_limits(samples=...))",
    "joints": "manip.safety.resource_limits(joints=...)",
    "file_bytes": "manip.safety.resource_limits(file_bytes=...)",
    "mesh_bytes": "manip.safety.resource_limits(mesh_bytes=...)",
    "table_bytes": "manip.safety.resource_limits(table_bytes=...)",
    "waypoints": "manip.safety.resource_limits(waypoints=...)",
}

# ResourceLimits is frozen: sharing the default instance is safe.
_LIMITS: ContextVar[ResourceLimits] = ContextVar(
    "manip_resource_limits",
    default=ResourceLimits(),  # noqa: B039
)


def current_limits() -> ResourceLimits:
    """The limits in force in this context."""
    return _LIMITS.get()


@contextmanager
def resource_limits(
    *,
    memory: int | float | str | None = None,
    samples: int | float | None = None,
    joints: int | None = None,
    file_bytes: int | float | str | None = None,
    mesh_bytes: int | float | str | None = None,
    table_bytes: int | float | str | None = None,
    waypoints: int | None = None,
) -> Iterator[ResourceLimits]:
    """Raise (or lower) limits for the code inside the ``with`` block.

    Args:
        memory: Bytes, or a size such as ``"16G"`` / ``"512M"``.
        samples: Evaluations (a float such as ``1e10`` is accepted).
        joints: Joints of a robot model.
        file_bytes: Bytes of an input file, or a size string.
        mesh_bytes: Bytes of a mesh file, or a size string.
        table_bytes: Bytes of a D-H table file, or a size string.
        waypoints: Waypoints of a trajectory.

    Yields:
        The limits in force inside the block.
    """
    changes: dict[str, int] = {}
    if memory is not None:
        changes["memory"] = parse_size(memory, "memory")
    if samples is not None:
        changes["samples"] = _positive_int(samples, "samples")
    if joints is not None:
        changes["joints"] = _positive_int(joints, "joints")
    if file_bytes is not None:
        changes["file_bytes"] = parse_size(file_bytes, "file_bytes")
    if mesh_bytes is not None:
        changes["mesh_bytes"] = parse_size(mesh_bytes, "mesh_bytes")
    if table_bytes is not None:
        changes["table_bytes"] = parse_size(table_bytes, "table_bytes")
    if waypoints is not None:
        changes["waypoints"] = _positive_int(waypoints, "waypoints")
    token = _LIMITS.set(replace(_LIMITS.get(), **changes))
    try:
        yield _LIMITS.get()
    finally:
        _LIMITS.reset(token)


_SIZE = re.compile(r"^\s*(\d+(?:\.\d*)?|\.\d+)(?:[eE]([+-]?\d+))?\s*([kKmMgGtT]?)(i?[bB])?\s*$")
_UNITS = {"": 1, "k": KiB, "m": MiB, "g": GiB, "t": 1024 * GiB}


def parse_size(value: int | float | str, what: str = "size") -> int:
    """Bytes from a number or a size string (``"4G"``, ``"512M"``, ``"1.5GiB"``, ``"100000"``).

    Raises:
        InvalidInput: not a positive size.
    """
    if isinstance(value, bool):
        raise InvalidInput(f"{what}: expected a size such as 4G or 512M, got {value!r}")
    if isinstance(value, (int, float)):
        number = float(value)
    elif isinstance(value, str):
        match = _SIZE.match(value)
        if match is None:
            shown = value if len(value) <= 40 else value[:37] + "..."
            raise InvalidInput(f"{what}: expected a size such as 4G or 512M, got {shown!r}")
        mantissa, exponent, unit, _ = match.groups()
        number = float(mantissa) * 10.0 ** int(exponent or 0) * _UNITS[unit.lower()]
    else:
        raise InvalidInput(
            f"{what}: expected a size such as 4G or 512M, got {type(value).__name__}"
        )
    if not math.isfinite(number) or number < 1 or number > 2.0**62:
        raise InvalidInput(f"{what}: size must be between 1 byte and 4 EiB, got {value!r}")
    return int(number)


def _positive_int(value: int | float, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InvalidInput(f"{what}: expected a positive whole number, got {type(value).__name__}")
    if not math.isfinite(value) or value < 1 or value > 2.0**62:
        raise InvalidInput(f"{what}: expected a positive whole number, got {value!r}")
    return int(value)


def format_bytes(n: float) -> str:
    """``n`` bytes in the largest binary unit that keeps a value ≥ 1 (``74.5 GiB``)."""
    for unit, size in (("TiB", 1024 * GiB), ("GiB", GiB), ("MiB", MiB), ("KiB", KiB)):
        if abs(n) >= size:
            return f"{n / size:.3g} {unit}"
    return f"{n:.0f} B"


def format_count(n: float) -> str:
    """A count with thousands separators, or in e-notation past 10¹⁵."""
    return f"{n:,.0f}" if abs(n) < 1e15 else f"{n:.3g}"


def require_memory(nbytes: float, what: str) -> None:
    """Refuse a request whose estimated allocation exceeds the memory limit.

    Args:
        nbytes: Estimated bytes (a float: estimates of absurd requests overflow integers).
        what: The request, for the message (``"a 100000×100000 singularity map"``).

    Raises:
        ResourceLimitExceeded: ``nbytes`` over the limit (or not finite).
    """
    limit = _LIMITS.get().memory
    if not (math.isfinite(nbytes) and nbytes <= limit):
        shown = format_bytes(nbytes) if math.isfinite(nbytes) else "an unbounded amount"
        raise ResourceLimitExceeded(
            f"{what} would need ≈ {shown} of memory, over the limit of {format_bytes(limit)} "
            f"(raise it with {_RAISED_BY['memory']})",
            what=what,
            estimate=nbytes,
            limit=limit,
            option="memory",
        )


def require_count(count: float, what: str, limit_name: str = "samples") -> None:
    """Refuse a request whose count (samples, grid points, joints, …) exceeds its limit.

    Args:
        count: The count the request asks for (a float is accepted).
        what: What is counted, for the message (``"workspace samples"``).
        limit_name: ``"samples"``, ``"joints"`` or ``"waypoints"``.

    Raises:
        ResourceLimitExceeded: ``count`` over the limit (or not finite).
    """
    limit = getattr(_LIMITS.get(), limit_name)
    if not (math.isfinite(count) and count <= limit):
        shown = format_count(count) if math.isfinite(count) else "an unbounded number of"
        raise ResourceLimitExceeded(
            f"{shown} {what} asked for, over the limit of {format_count(limit)} "
            f"(raise it with {_RAISED_BY[limit_name]})",
            what=what,
            estimate=count,
            limit=limit,
            option=limit_name,
        )


def require_file_size(nbytes: int, what: str, limit_name: str = "file_bytes") -> None:
    """Refuse an input file larger than its limit (``file_bytes``, ``mesh_bytes``,
    ``table_bytes``).

    Raises:
        ResourceLimitExceeded: the file is too large.
    """
    limit = getattr(_LIMITS.get(), limit_name)
    if nbytes > limit:
        raise ResourceLimitExceeded(
            f"{what}: {format_bytes(nbytes)}, over the limit of {format_bytes(limit)} for one "
            f"file (raise it with {_RAISED_BY[limit_name]})",
            what=what,
            estimate=nbytes,
            limit=limit,
            option=limit_name,
        )
