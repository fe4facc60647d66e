"""Path confinement: what an untrusted file may make manip read, and names safe to write.

A robot file names other files (meshes). Each such reference is resolved here, once, when the
file is read and before any library (Pinocchio, coal, yourdfpy, the scene renderer) opens
anything: symbolic links are followed, and the real path must lie inside one of the *allowed
roots*: the robot file's own folder, example-robot-data's package folders, and folders the user
names explicitly (``--mesh-root``). Absolute paths, ``file://`` URIs, ``..`` components and
``package://`` URIs are all held to the same rule; other URI schemes are refused.

Names that come from data (a robot's name) become file names only through :func:`safe_filename`.
"""

from __future__ import annotations

import os
import re
import unicodedata
from collections.abc import Iterable, Sequence
from pathlib import Path
from urllib.parse import unquote, urlsplit

from manip.errors import SpecFileError, UnsafePath
from manip.safety.inputs import describe_path


def real(path: str | Path) -> Path:
    """The absolute path with every symbolic link and ``..`` resolved (the file need not exist)."""
    return Path(os.path.realpath(os.fspath(path)))


def is_inside(path: Path, root: Path) -> bool:
    """Whether the real ``path`` is ``root`` or below it (both already real)."""
    return path == root or root in path.parents


def confine(path: str | Path, roots: Sequence[Path], what: str) -> Path:
    """The real path of ``path`` if it lies inside one of ``roots``.

    Args:
        path: The path to check (relative paths are taken from the working folder).
        roots: Allowed folders (real paths, see :func:`real`).
        what: The element that named the path, for the message.

    Raises:
        UnsafePath: the real path is outside every root.
    """
    resolved = real(path)
    if any(is_inside(resolved, root) for root in roots):
        return resolved
    raise UnsafePath(
        f"{what}: {describe_path(path)} lies outside the allowed folders "
        f"({', '.join(describe_path(r) for r in roots) or 'none'}); "
        "name its folder with --mesh-root to allow it",
        element=what,
        path=str(path),
        roots=roots,
    )


class MeshResolver:
    """Resolves the mesh references of one robot file inside its allowed roots.

    Args:
        base_dir: The robot file's folder: relative references start there, and it is an
            allowed root.
        roots: Further allowed folders (example-robot-data's, the user's ``--mesh-root``).
        package_dirs: Folders searched for ``package://NAME/...`` (each must be allowed; by
            default the allowed roots themselves).
    """

    def __init__(
        self,
        base_dir: str | Path,
        roots: Iterable[str | Path] = (),
        package_dirs: Iterable[str | Path] | None = None,
    ) -> None:
        self.base_dir = real(base_dir)
        self.roots: tuple[Path, ...] = tuple(
            dict.fromkeys([self.base_dir, *(real(r) for r in roots)])
        )
        if package_dirs is None:
            self.package_dirs = self.roots
        else:
            self.package_dirs = tuple(
                confine(d, self.roots, "package folder") for d in package_dirs
            )

    def resolve(self, reference: str, what: str) -> Path:
        """The real path of a mesh reference, confined to the allowed roots.

        Args:
            reference: The ``filename`` as written (path, ``file://``, ``package://``).
            what: The element that holds it (``"link 'arm' visual mesh"``), for messages.

        Raises:
            UnsafePath: outside the allowed roots, or a URI scheme other than file/package.
            SpecFileError: no such file.
        """
        if "\x00" in reference:
            raise UnsafePath(f"{what}: a NUL byte in the path", element=what, path=reference)
        if not reference.strip():
            raise SpecFileError(f"{what}: empty filename")
        scheme = urlsplit(reference).scheme.lower() if "://" in reference else ""
        if scheme == "package":
            return self._package(reference, what)
        if scheme == "file":
            parts = urlsplit(reference)
            if parts.netloc not in ("", "localhost"):
                raise UnsafePath(
                    f"{what}: {describe_path(reference)} names another host",
                    element=what,
                    path=reference,
                )
            candidate = Path(unquote(parts.path))
        elif scheme:
            raise UnsafePath(
                f"{what}: {describe_path(reference)}: {scheme}:// references are not read "
                "(only files inside the allowed folders)",
                element=what,
                path=reference,
            )
        else:
            candidate = Path(reference)
        if not candidate.is_absolute():
            candidate = self.base_dir / candidate
        resolved = confine(candidate, self.roots, what)
        return self._existing(resolved, reference, what)

    def _package(self, reference: str, what: str) -> Path:
        rest = reference.split("://", 1)[1]
        package, _, inner = rest.partition("/")
        if not package or not inner:
            raise SpecFileError(f"{what}: {describe_path(reference)} names no file in a package")
        tried = []
        for folder in self.package_dirs:
            for candidate in (
                folder / package / inner,
                folder / inner if folder.name == package else None,
            ):
                if candidate is None:
                    continue
                tried.append(candidate)
                resolved = real(candidate)
                if resolved.is_file():
                    confined = confine(candidate, self.roots, what)
                    return self._existing(confined, reference, what)
        raise SpecFileError(
            f"{what}: {describe_path(reference)}: no such file in the package folders "
            f"({', '.join(describe_path(f) for f in self.package_dirs)})"
        )

    @staticmethod
    def _existing(path: Path, reference: str, what: str) -> Path:
        if not path.exists():
            raise SpecFileError(f"{what}: {describe_path(reference)}: no such file")
        if not path.is_file():
            raise SpecFileError(f"{what}: {describe_path(reference)}: not a regular file")
        return path


_UNSAFE = re.compile(r"[^A-Za-z0-9._+-]+")
#: Characters of a file name made from data at most (before its suffix).
NAME_LENGTH = 64


def safe_filename(name: str, suffix: str = "", default: str = "robot") -> str:
    """A file name made from data that cannot name another folder.

    Path separators, ``..``, control characters and anything but letters, digits, ``. _ + -``
    become ``_``; leading dots are dropped (no hidden files, no ``..``); the stem is cut to
    :data:`NAME_LENGTH` characters; an empty result is ``default``.

    Args:
        name: The data (a robot's name).
        suffix: Appended as it is (``".urdf"``).
        default: Used when nothing safe is left.

    Returns:
        A base name, e.g. ``safe_filename("../victim", ".urdf") == "victim.urdf"``.
    """
    text = unicodedata.normalize("NFKD", str(name)).encode("ascii", "ignore").decode()
    text = text.replace("\\", "/").strip("/").rsplit("/", 1)[-1]
    stem = _UNSAFE.sub("_", text).strip("._-")[:NAME_LENGTH].rstrip("._-")
    return (stem or default) + suffix
