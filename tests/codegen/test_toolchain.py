"""The one compiler toolchain: finding the compiler, cache keys and folders, atomic builds, the
disk and process caches (hit and miss), the verify hook, flag-set fallbacks, no compiler."""

from __future__ import annotations

import ctypes
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from compilers import needs_cc

from manip.codegen import toolchain
from manip.codegen.errors import CompilationFailed, CompiledBackendError, CompilerNotFound
from manip.errors import ManipError

SOURCE = "int manip_answer(void) { return 42; }\nint manip_toolchain_abi(void) { return 3; }\n"


def answer(path: Path) -> ctypes.CDLL:
    return toolchain.load_ctypes(path, abi_symbol="manip_toolchain_abi", abi=3)


def calls(lib: ctypes.CDLL) -> int:
    return int(lib.manip_answer())


def compile_answer(**kw):
    args = dict(kind="test", prefix="answer", flag_sets=(("-O1",),), load=answer, what="a test")
    args.update(kw)
    return toolchain.compile_cached(SOURCE, **args)


# ---------------------------------------------------------------------- find and identify
def test_cc_naming_a_missing_program_means_no_compiler(monkeypatch):
    monkeypatch.setenv("CC", "/nonexistent/bin/cc")
    assert toolchain.find_compiler() is None
    monkeypatch.setenv("CC", "'unbalanced")
    assert toolchain.find_compiler() is None


@needs_cc
def test_cc_is_split_like_a_shell_and_resolved(monkeypatch):
    cc = toolchain.find_compiler()
    assert cc is not None and os.path.isabs(cc[0])
    monkeypatch.setenv("CC", f"{Path(cc[0]).name} -O0")
    found = toolchain.find_compiler()
    assert found is not None and os.path.isabs(found[0]) and found[1:] == ["-O0"]


def test_compiler_identity_and_cpu_identity():
    assert toolchain.cpu_id() == toolchain.cpu_id() and len(toolchain.cpu_id()) == 16
    assert toolchain.compiler_id(["/nonexistent/cc", "-x"]) == "/nonexistent/cc -x"
    me = toolchain.compiler_id([sys.executable])
    assert me.startswith(sys.executable + "|") and me.count("|") == 2  # path, size, mtime


def test_cache_folders_follow_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("MANIP_CACHE_DIR", str(tmp_path / "a"))
    assert toolchain.cache_dir("batch_fk") == tmp_path / "a" / "batch_fk"
    monkeypatch.delenv("MANIP_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert toolchain.cache_root() == tmp_path / "xdg" / "manip"
    monkeypatch.delenv("XDG_CACHE_HOME")
    assert toolchain.cache_root() == Path.home() / ".cache" / "manip"


def test_keys_cover_source_compiler_flags_and_extras():
    base = toolchain.library_key("a", "cc|1|2", ("-O2",), ("1",))
    assert len(base) == 32 and base == toolchain.library_key("a", "cc|1|2", ("-O2",), ("1",))
    others = [
        toolchain.library_key("b", "cc|1|2", ("-O2",), ("1",)),
        toolchain.library_key("a", "cc|1|3", ("-O2",), ("1",)),
        toolchain.library_key("a", "cc|1|2", ("-O3",), ("1",)),
        toolchain.library_key("a", "cc|1|2", ("-O2",), ("2",)),
    ]
    assert len({base, *others}) == 5


# ---------------------------------------------------------------------- no compiler
@pytest.mark.parametrize("how", ["env", "lookup"])
def test_no_compiler_raises_compiler_not_found_and_writes_nothing(fresh_cache, monkeypatch, how):
    if how == "env":
        monkeypatch.setenv("CC", "/nonexistent/bin/cc")
    else:
        monkeypatch.setattr(toolchain, "find_compiler", lambda: None)
    with pytest.raises(CompilerNotFound, match="no C compiler found for a test") as info:
        compile_answer(hint="use the numpy backend")
    assert isinstance(info.value, CompiledBackendError) and isinstance(info.value, ManipError)
    assert "use the numpy backend" in str(info.value)
    if how == "env":
        assert "/nonexistent/bin/cc" in str(info.value)
    assert not fresh_cache.exists()
    assert not toolchain.LIBRARIES.failed  # not remembered: a compiler may appear later


def test_a_failing_compiler_raises_and_is_remembered(fresh_cache, monkeypatch):
    false = subprocess.run(["sh", "-c", "command -v false"], capture_output=True, text=True)
    if not false.stdout.strip():
        pytest.skip("no `false` program")
    monkeypatch.setenv("CC", false.stdout.strip())
    with pytest.raises(CompilationFailed, match="could not build a test.*exit status"):
        compile_answer(flag_sets=(("-O2",), ("-O1",)))
    runs = []
    monkeypatch.setattr(subprocess, "run", lambda *a, **k: runs.append(a))
    with pytest.raises(CompilationFailed):
        compile_answer(flag_sets=(("-O2",), ("-O1",)))
    assert runs == []
    assert not list(fresh_cache.rglob("*.so")) and not list(fresh_cache.rglob("build_*"))


# ---------------------------------------------------------------------- cache hit and miss
@needs_cc
def test_miss_builds_then_memory_then_disk_hits(fresh_cache, monkeypatch):
    first = compile_answer()
    assert first.origin == "built" and calls(first.value) == 42
    assert first.path.parent == fresh_cache / "test" and first.path.name == f"answer_{first.key}.so"
    assert list((fresh_cache / "test").iterdir()) == [first.path]  # no build_* leftovers
    again = compile_answer()
    assert again.origin == "memory" and again.value is first.value
    # A new process (simulated: a fresh registry) loads the file without running the compiler.
    monkeypatch.setattr(toolchain, "LIBRARIES", toolchain.LibraryRegistry())

    def no_compiler(*args, **kwargs):
        raise AssertionError("the compiler ran although the library was cached")

    monkeypatch.setattr(subprocess, "run", no_compiler)
    disk = compile_answer()
    assert disk.origin == "disk" and disk.path == first.path and calls(disk.value) == 42


@needs_cc
def test_another_source_flag_set_or_extra_is_a_miss(fresh_cache):
    a = compile_answer()
    b = compile_answer(extra=("abi 2",))
    c = compile_answer(flag_sets=(("-O2",),))
    assert len({a.key, b.key, c.key}) == 3 and {b.origin, c.origin} == {"built"}
    assert len(list((fresh_cache / "test").glob("answer_*.so"))) == 3


# ---------------------------------------------------------------------- atomic builds
@needs_cc
def test_the_compiler_never_writes_the_final_path(fresh_cache, monkeypatch):
    real_run = subprocess.run
    seen = []

    def watching(args, *a, **k):
        out = Path(args[args.index("-o") + 1])
        seen.append(out)
        assert out.parent.name.startswith("build_")  # a private folder next to the cache
        assert not list(out.parent.parent.glob("answer_*.so"))  # nothing half-written there
        return real_run(args, *a, **k)

    monkeypatch.setattr(subprocess, "run", watching)
    built = compile_answer()
    assert len(seen) == 1 and built.path == fresh_cache / "test" / seen[0].name
    assert not seen[0].parent.exists()  # the build folder is gone


@needs_cc
def test_processes_building_the_same_library_at_once_both_succeed(fresh_cache, tmp_path):
    script = textwrap.dedent(
        f"""
        import ctypes
        from manip.codegen import toolchain
        built = toolchain.compile_cached(
            {SOURCE!r}, kind="race", prefix="answer", flag_sets=(("-O1",),),
            load=lambda p: ctypes.CDLL(str(p)),
        )
        print(built.value.manip_answer(), built.path)
        """
    )
    env = {**os.environ, "MANIP_CACHE_DIR": str(fresh_cache)}
    procs = [
        subprocess.Popen([sys.executable, "-c", script], env=env, stdout=subprocess.PIPE, text=True)
        for _ in range(4)
    ]
    outs = [p.communicate(timeout=120)[0].split() for p in procs]
    assert all(p.returncode == 0 for p in procs)
    assert {o[0] for o in outs} == {"42"} and len({o[1] for o in outs}) == 1
    assert [p.name for p in (fresh_cache / "race").iterdir()] == [Path(outs[0][1]).name]


@needs_cc
def test_an_unwritable_cache_folder_builds_in_a_temporary_one(monkeypatch, tmp_path):
    blocker = tmp_path / "not-a-folder"
    blocker.write_text("a file where the cache folder should be")
    monkeypatch.setenv("MANIP_CACHE_DIR", str(blocker))
    monkeypatch.setattr(toolchain, "LIBRARIES", toolchain.LibraryRegistry())
    built = compile_answer()
    assert calls(built.value) == 42 and blocker not in built.path.parents


# ---------------------------------------------------------------------- verify and fallbacks
@needs_cc
def test_a_library_failing_its_check_is_deleted_and_never_used(fresh_cache, monkeypatch):
    checked = []

    def wrong(lib):
        checked.append(calls(lib))
        return "returns 42, wanted 43 (simulated)"

    flag_sets = (("-O2",), ("-O1",))
    with pytest.raises(CompilationFailed, match="wanted 43") as info:
        compile_answer(verify=wrong, flag_sets=flag_sets)
    assert checked == [42, 42]  # every flag set was tried
    assert str(fresh_cache / "test") in str(info.value)  # the message names the rejected library
    assert not list((fresh_cache / "test").glob("*.so"))
    runs = []
    real_run = subprocess.run
    monkeypatch.setattr(subprocess, "run", lambda *a, **k: runs.append(a) or real_run(*a, **k))
    with pytest.raises(CompilationFailed, match="wanted 43"):  # remembered for this source
        compile_answer(verify=lambda lib: "", flag_sets=flag_sets)
    assert runs == [] and checked == [42, 42]
    # A new process whose check passes rebuilds the deleted library and uses it.
    monkeypatch.setattr(toolchain, "LIBRARIES", toolchain.LibraryRegistry())
    good = compile_answer(verify=lambda lib: "" if calls(lib) == 42 else "wrong")
    assert good.origin == "built" and calls(good.value) == 42


@needs_cc
def test_a_library_that_does_not_load_is_deleted(fresh_cache):
    def wrong_abi(path):
        return toolchain.load_ctypes(path, abi_symbol="manip_toolchain_abi", abi=4)

    with pytest.raises(CompilationFailed, match="ABI mismatch"):
        compile_answer(load=wrong_abi)
    assert not list((fresh_cache / "test").glob("*.so"))


@needs_cc
def test_a_failing_flag_set_falls_back_and_is_not_retried(fresh_cache, monkeypatch):
    flag_sets = (("--no-such-flag-for-manip",), ("-O1",))
    built = compile_answer(flag_sets=flag_sets)
    assert built.flags == ("-O1",) and calls(built.value) == 42
    assert len(toolchain.LIBRARIES.bad) == 1
    runs = []
    real_run = subprocess.run
    monkeypatch.setattr(subprocess, "run", lambda *a, **k: runs.append(a) or real_run(*a, **k))
    assert compile_answer(flag_sets=flag_sets).origin == "memory"
    other = toolchain.compile_cached(
        SOURCE.replace("42", "7"), kind="test", prefix="seven", flag_sets=flag_sets, load=answer
    )
    assert int(other.value.manip_answer()) == 7
    assert len(runs) == 1 and "--no-such-flag-for-manip" not in runs[0][0]  # starts at -O1


def test_build_library_reports_the_compiler_output(tmp_path):
    cc = toolchain.find_compiler()
    if cc is None:
        pytest.skip("no C compiler")
    with pytest.raises(CompilationFailed, match="exit status") as info:
        toolchain.build_library("this is not C;", cc, ("-O1",), tmp_path / "bad.so")
    assert "bad.c" in str(info.value)
    assert not list(tmp_path.iterdir())  # the build folder is removed
