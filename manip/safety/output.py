"""Writing outputs atomically and exclusively: nothing the user had is overwritten or lost.

Every file and folder manip writes (URDFs, reports, scenes, trajectories, maps) goes through
here. An output is built under a temporary sibling name (``.NAME.manip-XXXX``) and renamed into
place only when it is complete, so an interrupted or failed run leaves the old output as it was
and no half-written new one. Without ``force`` the rename is exclusive: if the path exists (or
another writer got there first) the output is refused with :class:`~manip.errors.OutputExists`
and the temporary is removed. With ``force`` a file is replaced in one rename; a folder's files
are moved in together with interrupts held back, and files of the folder that this run does not
write are left alone.

Write failures (no space, read-only file system, a path through a file, ``/proc``) become one
:class:`~manip.errors.OutputError` line.
"""

from __future__ import annotations

import errno
import os
import shutil
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

from manip.errors import InvalidInput, OutputError, OutputExists
from manip.safety.inputs import describe_path
from manip.safety.interrupts import interrupts_held

_TEMP_PREFIX = ".manip-"


def check_output_file(path: str | Path, *, force: bool = False, option: str = "-o") -> Path:
    """Check, before any work, that a file can be written at ``path``.

    Raises:
        InvalidInput: empty path, or its folder does not exist / is not a folder.
        OutputExists: the file exists and ``force`` is false, or the path is a folder.
    """
    out = _as_path(path, option)
    if out.is_dir():
        raise OutputExists(f"{describe_path(out)}: is a folder, not a file")
    if out.exists() and not out.is_file():
        raise OutputExists(
            f"{describe_path(out)}: not a regular file (a device, pipe or socket); manip writes "
            "only regular files"
        )
    if (out.exists() or out.is_symlink()) and not force:
        raise OutputExists(f"{describe_path(out)}: exists; use --force to overwrite it")
    _check_parent(out)
    return out


def check_output_dir(path: str | Path, *, force: bool = False, option: str = "-o") -> Path:
    """Check, before any work, that a folder of outputs can be written at ``path``.

    The folder may not exist yet (it is created) or be empty; a non-empty folder needs
    ``force`` (its other files are kept).

    Raises:
        InvalidInput: empty path, or the parent folder does not exist.
        OutputExists: a file is there, or a non-empty folder without ``force``.
    """
    out = _as_path(path, option)
    if out.exists() and not out.is_dir():
        raise OutputExists(f"{describe_path(out)}: is a file, not a folder")
    if out.is_dir() and not force and any(out.iterdir()):
        raise OutputExists(
            f"{describe_path(out)}: folder is not empty; use --force to write into it"
        )
    _check_parent(out)
    return out


def _as_path(path: str | Path, option: str) -> Path:
    if str(path) in ("", "."):
        raise InvalidInput(f"{option}: an output path is needed, got {str(path)!r}")
    if "\x00" in str(path):
        raise InvalidInput(f"{option}: a NUL byte in the output path")
    return Path(path)


def _check_parent(out: Path) -> None:
    parent = out.parent
    if parent.exists() and not parent.is_dir():
        raise OutputError(f"{describe_path(out)}: {describe_path(parent)} is a file, not a folder")
    if not parent.exists():
        raise InvalidInput(
            f"{describe_path(out)}: output folder does not exist ({describe_path(parent)})"
        )


@contextmanager
def _write_errors(out: Path) -> Iterator[None]:
    try:
        yield
    except (OutputExists, OutputError):
        raise
    except OSError as exc:
        reason = exc.strerror or str(exc)
        if exc.errno == errno.ENOTDIR:
            reason = "a part of the path is a file, not a folder"
        raise OutputError(f"{describe_path(out)}: cannot write ({reason})") from None


@contextmanager
def atomic_path(path: str | Path, *, force: bool = False) -> Iterator[Path]:
    """A temporary file path beside ``path``; on success it is renamed to ``path``.

    The caller writes the whole output to the yielded path (any library that takes a file name
    can; the temporary keeps ``path``'s suffix, for writers that choose a format by it). On an
    exception (an interrupt included) the temporary is removed and ``path`` is unchanged.

    Raises:
        OutputExists: ``path`` exists (or appeared meanwhile) and ``force`` is false.
        OutputError: the file cannot be written.
    """
    out = check_output_file(path, force=force)
    with _write_errors(out):
        fd, name = tempfile.mkstemp(
            prefix=f"{_TEMP_PREFIX}{out.stem[:40]}.", suffix=out.suffix[:16], dir=out.parent
        )
        os.close(fd)
    temp = Path(name)
    try:
        with _write_errors(out):
            yield temp
        with _write_errors(out), interrupts_held():
            os.chmod(temp, 0o666 & ~_umask())
            if force:
                os.replace(temp, out)
            else:
                try:
                    os.link(temp, out)  # fails if out exists: exclusive
                except FileExistsError:
                    raise OutputExists(
                        f"{describe_path(out)}: was created by another writer meanwhile; "
                        "nothing written"
                    ) from None
                except OSError as exc:  # file systems without hard links
                    if exc.errno not in (errno.EPERM, errno.EOPNOTSUPP, errno.EMLINK):
                        raise
                    if out.exists():
                        raise OutputExists(f"{describe_path(out)}: exists") from None
                    os.rename(temp, out)
    finally:
        if temp.exists():
            temp.unlink()


def write_text(path: str | Path, text: str, *, force: bool = False) -> Path:
    """Write UTF-8 text atomically (see :func:`atomic_path`); returns the path."""
    with atomic_path(path, force=force) as temp:
        with _write_errors(Path(path)):
            temp.write_text(text, encoding="utf-8")
    return Path(path)


def write_bytes(path: str | Path, data: bytes, *, force: bool = False) -> Path:
    """Write bytes atomically (see :func:`atomic_path`); returns the path."""
    with atomic_path(path, force=force) as temp:
        with _write_errors(Path(path)):
            temp.write_bytes(data)
    return Path(path)


def write_with(path: str | Path, writer: Callable[[Path], object], *, force: bool = False) -> Path:
    """Call ``writer(temporary_path)`` and move its file into place atomically."""
    with atomic_path(path, force=force) as temp:
        with _write_errors(Path(path)):
            writer(temp)
    return Path(path)


@contextmanager
def atomic_dir(path: str | Path, *, force: bool = False) -> Iterator[Path]:
    """A temporary folder beside ``path``; on success its files become ``path``'s.

    If ``path`` does not exist (or is empty) the temporary folder is renamed to it: exclusive,
    so of two writers of the same folder the second fails cleanly. With ``force`` and a
    non-empty folder, each new file replaces its namesake, all renames done with interrupts
    held back; other files in the folder stay. On an exception nothing is changed and the
    temporary folder is removed.

    Raises:
        OutputExists: a non-empty folder without ``force``, or another writer got there first.
        OutputError: the folder cannot be written.
    """
    out = check_output_dir(path, force=force)
    with _write_errors(out):
        temp = Path(tempfile.mkdtemp(prefix=f"{_TEMP_PREFIX}{out.name[:40]}.", dir=out.parent))
    try:
        with _write_errors(out):
            yield temp
        with _write_errors(out), interrupts_held():
            os.chmod(temp, 0o777 & ~_umask())
            existing = out.is_dir() and any(out.iterdir())
            if not existing:
                try:
                    os.rename(temp, out)  # replaces an empty folder, fails on a non-empty one
                    return
                except OSError as exc:
                    if exc.errno not in (errno.ENOTEMPTY, errno.EEXIST) or not force:
                        if exc.errno in (errno.ENOTEMPTY, errno.EEXIST):
                            raise OutputExists(
                                f"{describe_path(out)}: was written by another writer "
                                "meanwhile; nothing written"
                            ) from None
                        raise
            elif not force:
                raise OutputExists(
                    f"{describe_path(out)}: was written by another writer meanwhile; "
                    "nothing written"
                )
            for entry in sorted(temp.iterdir()):
                target = out / entry.name
                if target.is_dir() and not target.is_symlink():
                    shutil.rmtree(target)
                os.replace(entry, target)
    finally:
        if temp.exists():
            shutil.rmtree(temp, ignore_errors=True)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
