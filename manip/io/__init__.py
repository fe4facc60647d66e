"""Results written to files: trajectories as JSON, CSV or PNG, and figures as PNG.

Every writer here is atomic and exclusive (:mod:`manip.safety.output`): a file appears whole or
not at all, and an existing file is replaced only with ``force=True``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from manip.errors import InvalidInput
from manip.render.figures import png_bytes, trajectory_figure
from manip.safety import require_memory
from manip.safety.output import write_bytes, write_text
from manip.trajectory.record import OUTPUT_FORMATS, PNG_POINT_BYTES, TrajectoryRecord

__all__ = ["OUTPUT_FORMATS", "write_png", "write_trajectory"]


def write_png(figure: Any, path: str | Path, *, dpi: int = 110, force: bool = False) -> Path:
    """Write a matplotlib figure (e.g. of :mod:`manip.render.figures`) as PNG and close it.

    Args:
        figure: The figure.
        path: The output file.
        dpi: Resolution [dots per inch].
        force: Replace an existing file (it is refused otherwise).

    Raises:
        OutputExists: the file exists and ``force`` is false.
    """
    return write_bytes(path, png_bytes(figure, dpi=dpi), force=force)


def write_trajectory(record: TrajectoryRecord, path: str | Path, *, force: bool = False) -> Path:
    """Write a record as ``.json``, ``.csv`` or ``.png`` (by the file's suffix).

    Args:
        record: The sampled trajectory.
        path: The output file; its suffix picks the format.
        force: Replace an existing file (it is refused otherwise).

    Raises:
        InvalidInput: another suffix.
        OutputExists: the file exists and ``force`` is false.
        ResourceLimitExceeded: the text or figure (≈ 152 bytes per number for JSON,
            :data:`CSV_VALUE_BYTES` for CSV, :data:`PNG_POINT_BYTES` per plotted point) over
            the memory limit; nothing is written then.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".png":
        points = float(record.q.size + record.qd.size + record.qdd.size + record.tau.size)
        require_memory(
            PNG_POINT_BYTES * points, f"a figure of a trajectory of {record.t.size:,} samples"
        )
    if suffix == ".json":
        write_text(path, record.json_text(), force=force)
    elif suffix == ".csv":
        write_text(path, record.csv_text(), force=force)
    elif suffix == ".png":
        write_bytes(path, png_bytes(trajectory_figure(record)), force=force)
    else:
        raise InvalidInput(
            f"cannot write {path.name}: the output must end in {', '.join(OUTPUT_FORMATS)}"
        )
    return path
