"""The one C compiler toolchain of manip: find, build, cache, load and verify compiled kernels.

Every compiled kernel goes through :func:`compile_cached`: the batch FK and Jacobian kernels,
the compiled CasADi functions, the batch IK kernel and the TOPP passes:

1. **Find** the compiler (:func:`find_compiler`): ``$CC`` when set (split like a shell; a
   program that cannot be found means no compiler), else the first of ``cc``, ``gcc``,
   ``clang`` on ``PATH``. No compiler raises :class:`~manip.codegen.errors.CompilerNotFound`
   (never remembered: a compiler may appear later in the process).
2. **Key** each (source, flag set): a hash of the source, the compiler's identity (path, size,
   modification time: :func:`compiler_id`), the flags, the processor (:func:`cpu_id`, because
   of ``-march=native``) and the caller's extras (an ABI number, a library version).
3. **Cache** on disk in ``cache_dir(kind)`` = ``$MANIP_CACHE_DIR/<kind>`` (default
   ``$XDG_CACHE_HOME/manip`` or ``~/.cache/manip``), as ``<prefix>_<key>.so``; a later
   process loads it without running the compiler. In a process, loaded libraries are kept by
   key in :data:`LIBRARIES`.
4. **Build** atomically (:func:`build_library`): compiled into a private temporary folder next
   to the target and renamed into place, so two processes never load a half-written library
   (both may build; both renames win). An unwritable cache folder falls back to a temporary one.
5. **Verify before first use**: the caller's ``verify(loaded) -> ""`` (or the reason it is
   wrong); a library that does not load or fails the check is deleted and never used.

Flag sets are tried in order, starting from the last one that worked with this compiler; a
set that failed is remembered and not retried in the process, and when no set works the failure
is remembered for that source (:class:`~manip.codegen.errors.CompilationFailed`, with the end
of the compiler's output). Flag sets of today's kernels: :data:`VECTOR_FLAGS` (batch kernels:
vector ``sin``/``cos``), :data:`SCALAR_FLAGS` (the IK kernel), :data:`IEEE_FLAGS` (CasADi
functions: results equal to the interpreter's to rounding), :data:`PORTABLE_FLAGS` (TOPP).
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import platform
import shlex
import shutil
import subprocess
import tempfile
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Generic, TypeVar

from manip.codegen.errors import CompilationFailed, CompilerNotFound

__all__ = [
    "VECTOR_FLAGS",
    "SCALAR_FLAGS",
    "IEEE_FLAGS",
    "PORTABLE_FLAGS",
    "FlagSets",
    "find_compiler",
    "compiler_id",
    "cpu_id",
    "cache_root",
    "cache_dir",
    "no_compiler_message",
    "library_key",
    "build_library",
    "LoadError",
    "load_ctypes",
    "Built",
    "LibraryRegistry",
    "LIBRARIES",
    "compile_cached",
]

_X86_64 = platform.machine().lower() in ("x86_64", "amd64")

#: Flag sets, tried in order.
FlagSets = tuple[tuple[str, ...], ...]

#: Batch kernels (:mod:`manip.codegen.c_emit`): the first set vectorises the loop with glibc's
#: vector sin/cos (``MANIP_SIMD_MATH``); ``-march=native`` is safe because the processor is part
#: of the cache key.
VECTOR_FLAGS: FlagSets = (
    (
        "-O3",
        "-march=native",
        *(("-mprefer-vector-width=512",) if _X86_64 else ()),
        "-fno-math-errno",
        "-fno-builtin-sin",
        "-fno-builtin-cos",
        "-DMANIP_SIMD_MATH=1",
    ),
    ("-O3", "-march=native", "-fno-math-errno"),
    ("-O2",),
)

#: Scalar kernels whose rows take different paths (the batch IK kernel): no vector math.
SCALAR_FLAGS: FlagSets = (
    ("-O3", "-march=native", "-fno-math-errno"),
    ("-O2", "-fno-math-errno"),
    ("-O2",),
)

#: CasADi-generated functions: no fast-math, results stay IEEE (equal to the interpreter's).
IEEE_FLAGS: FlagSets = (
    ("-O3", "-march=native", "-fno-math-errno"),
    ("-O2",),
)

#: Code that relies on IEEE infinities and errno-free defaults only (the TOPP passes).
PORTABLE_FLAGS: FlagSets = (("-O2",),)

T = TypeVar("T")


# ---------------------------------------------------------------------- find and identify
#: find_compiler's answers by ($CC, $PATH).
_COMPILERS: dict[tuple[str, str], tuple[str, ...] | None] = {}


def find_compiler() -> list[str] | None:
    """The C compiler command: ``$CC`` (split like a shell) when set, else ``cc``/``gcc``/``clang``.

    Returns:
        The command as a list (program resolved to a full path), or ``None`` when there is no
        compiler (including when ``$CC`` names a program that cannot be found).
    """
    env = os.environ.get("CC", "").strip()
    key = (env, os.environ.get("PATH", ""))
    if key in _COMPILERS:
        found = _COMPILERS[key]
        return None if found is None else list(found)
    found = None
    if env:
        try:
            parts = shlex.split(env)
        except ValueError:
            parts = []
        exe = shutil.which(parts[0]) if parts else None
        found = (exe, *parts[1:]) if exe else None
    else:
        for name in ("cc", "gcc", "clang"):
            exe = shutil.which(name)
            if exe:
                found = (exe,)
                break
    _COMPILERS[key] = found
    return None if found is None else list(found)


def no_compiler_message(what: str, hint: str) -> str:
    """The message of :class:`~manip.codegen.errors.CompilerNotFound` for ``what``, naming a
    missing ``$CC`` program; ``hint`` says what to use instead (e.g. ``"use backend='numpy'"``)."""
    env = os.environ.get("CC")
    where = f"$CC={env!r} not found" if env else "none of cc, gcc, clang on PATH"
    return (
        f"no C compiler found for {what} ({where}); install one (e.g. apt install gcc), "
        f"set $CC, or {hint}"
    )


def compiler_id(cmd: Sequence[str]) -> str:
    """The compiler's identity for cache keys: its command, and its program's size and
    modification time (an upgraded compiler gives new keys)."""
    try:
        st = os.stat(cmd[0])
        return f"{' '.join(cmd)}|{st.st_size}|{st.st_mtime_ns}"
    except OSError:
        return " ".join(cmd)


_CPU_ID: str | None = None


def cpu_id() -> str:
    """Something that changes when ``-march=native`` would generate different code (machine,
    model name and feature flags of the first processor)."""
    global _CPU_ID
    if _CPU_ID is None:
        text = platform.machine() + platform.processor()
        try:
            with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as fh:
                for line in fh:
                    if line.startswith(("model name", "flags", "Features", "CPU part")):
                        text += line
                    if not line.strip():
                        break  # the first processor is enough
        except OSError:
            pass
        _CPU_ID = hashlib.sha256(text.encode()).hexdigest()[:16]
    return _CPU_ID


# ---------------------------------------------------------------------- cache and build
def cache_root() -> Path:
    """``$MANIP_CACHE_DIR``, default ``$XDG_CACHE_HOME/manip``, else ``~/.cache/manip``."""
    root = os.environ.get("MANIP_CACHE_DIR")
    if not root:
        xdg = os.environ.get("XDG_CACHE_HOME")
        root = str(Path(xdg) / "manip") if xdg else str(Path.home() / ".cache" / "manip")
    return Path(root).expanduser()


def cache_dir(kind: str) -> Path:
    """The folder of one kind of compiled kernel: ``cache_root() / kind``."""
    return cache_root() / kind


def library_key(
    source: str, compiler: str, flags: Sequence[str], extra: Sequence[str] = ()
) -> str:
    """The cache key (32 hex digits) of ``source`` built by ``compiler`` (a
    :func:`compiler_id`) with ``flags`` on this processor, with the caller's ``extra`` strings."""
    text = "\n".join([source, compiler, " ".join(flags), cpu_id(), *extra])
    return hashlib.sha256(text.encode()).hexdigest()[:32]


def build_library(
    source: str, cmd: Sequence[str], flags: Sequence[str], path: Path, *, timeout: float = 300
) -> Path:
    """Compile C ``source`` into the shared library ``path``, atomically.

    The compiler writes into a private temporary folder next to ``path``; the library is then
    renamed into place (``os.replace``), so a concurrent process sees either no file or a
    complete one. When the folder of ``path`` cannot be written, the library stays in a
    temporary folder instead, whose path is returned.

    Args:
        source: The C source.
        cmd: The compiler command (:func:`find_compiler`).
        flags: Compiler flags (``-shared -fPIC`` and ``-lm`` are added).
        path: Where the library should end up.
        timeout: Seconds before the compiler is stopped.

    Returns:
        The library's path (``path``, or one in a temporary folder).

    Raises:
        CompilationFailed: the compiler could not run, or failed (the end of its output).
    """
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        workdir = Path(tempfile.mkdtemp(prefix="build_", dir=path.parent))
        final = path
    except OSError:
        workdir = Path(tempfile.mkdtemp(prefix="manip_build_"))
        final = workdir / path.name
    c_file = workdir / (path.stem + ".c")
    c_file.write_text(source, encoding="utf-8")
    tmp_lib = workdir / path.name
    args = [*cmd, *flags, "-shared", "-fPIC", "-o", str(tmp_lib), str(c_file), "-lm"]
    try:
        proc = subprocess.run(args, capture_output=True, text=True, timeout=timeout, check=False)
    except (OSError, subprocess.SubprocessError) as exc:
        shutil.rmtree(workdir, ignore_errors=True)
        raise CompilationFailed(f"{' '.join(args)}: {exc}") from None
    if proc.returncode != 0 or not tmp_lib.exists():
        shutil.rmtree(workdir, ignore_errors=True)
        tail = (proc.stderr or proc.stdout or "").strip().splitlines()[-5:]
        raise CompilationFailed(
            f"{' '.join(args)}: exit status {proc.returncode}: {' | '.join(tail)}"
        )
    if final != tmp_lib:
        try:
            os.replace(tmp_lib, final)  # atomic: concurrent processes may race, both win
        except OSError:
            final = tmp_lib
        else:
            shutil.rmtree(workdir, ignore_errors=True)
    return final


class LoadError(OSError):
    """A built library cannot be used as is (missing symbol, ABI mismatch)."""


def load_ctypes(path: Path, *, abi_symbol: str | None = None, abi: int | None = None) -> Any:
    """Load a shared library with :mod:`ctypes`, optionally checking its ABI number.

    Args:
        path: The library.
        abi_symbol: A function ``int f(void)`` of the library returning its ABI number.
        abi: The number it must return.

    Returns:
        The ``ctypes.CDLL``.

    Raises:
        LoadError: the library cannot be loaded, lacks ``abi_symbol`` or has another ABI.
    """
    try:
        lib = ctypes.CDLL(str(path))
        if abi_symbol is not None:
            fn = getattr(lib, abi_symbol)
            fn.restype = ctypes.c_int
            if fn() != abi:
                raise LoadError("ABI mismatch")
    except (OSError, AttributeError) as exc:
        raise LoadError(f"cannot load ({exc})") from None
    return lib


# ---------------------------------------------------------------------- the process cache
@dataclass
class Built(Generic[T]):
    """A loaded, verified library.

    Attributes:
        value: What the caller's ``load`` returned (a ``ctypes`` entry point, a
            ``casadi.Function``, …), checked by its ``verify``.
        path: The library file.
        flags: The flag set it was built with.
        key: Its cache key.
        origin: ``"built"`` (the compiler ran), ``"disk"`` (found in the cache folder) or
            ``"memory"`` (already loaded in this process).
    """

    value: T
    path: Path
    flags: tuple[str, ...]
    key: str
    origin: str


@dataclass
class LibraryRegistry:
    """What a process remembers about compiled libraries (shared by threads, under ``lock``).

    Attributes:
        loaded: Verified libraries by key.
        bad: Keys whose build, load or check failed, with the reason (not retried).
        failed: Sources for which no flag set worked, by (kind, compiler, source hash, flag
            sets), with the reason.
        good_flags: Index of the flag set that last worked, by (compiler, flag sets).
        lock: Held while compiling (re-entrant: a check may compile another kernel).
    """

    loaded: dict[str, Built[Any]] = field(default_factory=dict)
    bad: dict[str, str] = field(default_factory=dict)
    failed: dict[tuple[str, str, str, FlagSets], str] = field(default_factory=dict)
    good_flags: dict[tuple[str, FlagSets], int] = field(default_factory=dict)
    lock: Any = field(default_factory=threading.RLock)

    def clear(self) -> None:
        """Forget everything (as a new process would; the disk cache stays)."""
        with self.lock:
            self.loaded.clear()
            self.bad.clear()
            self.failed.clear()
            self.good_flags.clear()


#: The registry of this process (tests may replace it with a fresh one).
LIBRARIES = LibraryRegistry()


def compile_cached(
    source: str,
    *,
    kind: str,
    prefix: str,
    flag_sets: FlagSets,
    load: Callable[[Path], T],
    verify: Callable[[T], str] | None = None,
    extra: Sequence[str] = (),
    what: str = "a compiled kernel",
    hint: str = "use a non-compiled backend",
    cmd: Sequence[str] | None = None,
    timeout: float = 300,
) -> Built[T]:
    """The verified library of ``source``: already loaded, from the disk cache, or built.

    Args:
        source: The C source.
        kind: The cache folder (:func:`cache_dir`), e.g. ``"batch_fk"``.
        prefix: File name prefix of the library (``<prefix>_<key>.so``).
        flag_sets: Flag sets to try in order (e.g. :data:`VECTOR_FLAGS`).
        load: Turns a library path into the object used (raises ``OSError``,
            ``AttributeError`` or ``RuntimeError`` when it cannot).
        verify: Checks the loaded object before first use: ``""`` when right, else why not
            (the library is then deleted and the next flag set tried).
        extra: More strings for the cache key (an ABI number, a library version).
        what: What is compiled, for messages (``"the batch FK kernel"``).
        hint: What to do instead without a compiler (``"use backend='numpy'"``).
        cmd: The compiler command (default :func:`find_compiler`).
        timeout: Seconds per compiler run.

    Returns:
        The :class:`Built` library.

    Raises:
        CompilerNotFound: no C compiler.
        CompilationFailed: no flag set gave a library that builds, loads and passes ``verify``
            (also when that was found earlier in the process for the same source).
    """
    if cmd is None:
        cmd = find_compiler()
    if cmd is None:
        raise CompilerNotFound(no_compiler_message(what, hint))
    registry = LIBRARIES
    compiler = compiler_id(cmd)
    source_hash = hashlib.sha256(source.encode()).hexdigest()
    fail_key = (kind, compiler, source_hash, tuple(flag_sets))
    with registry.lock:
        reason = registry.failed.get(fail_key)
        if reason is not None:
            raise CompilationFailed(reason)
        errors: list[str] = []
        start = registry.good_flags.get((compiler, tuple(flag_sets)), 0)
        for index in range(start, len(flag_sets)):
            flags = tuple(flag_sets[index])
            key = library_key(source, compiler, flags, extra)
            found = registry.loaded.get(key)
            if found is not None:
                return Built(found.value, found.path, found.flags, key, "memory")
            if key in registry.bad:
                errors.append(registry.bad[key])
                continue
            built, problem = _build_load_verify(
                source, cmd, flags, cache_dir(kind) / f"{prefix}_{key}.so", load, verify, timeout
            )
            if built is None:
                registry.bad[key] = problem
                errors.append(problem)
                continue
            registry.good_flags[(compiler, tuple(flag_sets))] = index
            result = Built(built[0], built[1], flags, key, built[2])
            registry.loaded[key] = result
            return result
        reason = f"the C compiler could not build {what}: " + ("; ".join(errors) or "no flags")
        registry.failed[fail_key] = reason
    raise CompilationFailed(reason)


def _build_load_verify(
    source: str,
    cmd: Sequence[str],
    flags: tuple[str, ...],
    path: Path,
    load: Callable[[Path], T],
    verify: Callable[[T], str] | None,
    timeout: float,
) -> tuple[tuple[T, Path, str] | None, str]:
    """``((value, path, origin), "")`` or ``(None, why not)``; a rejected library is deleted."""
    origin = "disk"
    if not path.exists():
        try:
            path = build_library(source, cmd, flags, path, timeout=timeout)
        except CompilationFailed as exc:
            return None, str(exc)
        origin = "built"
    try:
        value = load(path)
    except (OSError, AttributeError, RuntimeError) as exc:
        lines = str(exc).strip().splitlines() or [""]
        problem = f"{path}: {lines[-1]}"
    else:
        problem = verify(value) if verify is not None else ""
        problem = f"{path}: {problem}" if problem else ""
    if problem:
        try:
            path.unlink()  # not to be found again
        except OSError:
            pass
        return None, problem
    return (value, path, origin), ""
