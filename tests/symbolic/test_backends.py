"""Compiled evaluation of the mirror's Functions: agreement and the disk and process
caches, the builders' backends, and the fallbacks (no compiler, a failing compiler, a flag set
that fails)."""

from __future__ import annotations

import subprocess

import casadi as ca
import numpy as np
import pytest
from compilers import needs_cc
from models import pinocchio_jacobians, random_q

import manip.symbolic as sym
from manip.codegen import toolchain
from manip.errors import ManipError
from manip.symbolic import backends

from .helpers import TOL, N


@needs_cc
def test_compiled_function_matches_and_is_cached_on_disk(robots, monkeypatch, fresh_cache):
    robot = robots["panda"]
    sm = sym.mirror(robot)
    f = sm.jacobian_function(None, "world")
    fc = sym.compiled(f, required=True)
    assert fc is not f and isinstance(fc, ca.Function)
    libs = list((fresh_cache / "symbolic").glob("*.so"))
    assert len(libs) == 1 and not list((fresh_cache / "symbolic").glob("build_*"))
    Q = random_q(robot.model, N, seed=17)
    f_n, fc_n = sym.numeric(f), sym.numeric(fc)
    for q in Q:
        for a, b in zip(f_n(q), fc_n(q)):
            np.testing.assert_allclose(b, a, rtol=0, atol=1e-14)
    assert check_against_pinocchio_with(fc_n, robot, "world", Q) <= TOL
    assert sym.compiled(f) is fc  # loaded once per process
    # A new process (simulated) loads the library without running the compiler.
    monkeypatch.setattr(toolchain, "LIBRARIES", toolchain.LibraryRegistry())

    def no_compiler(*args, **kwargs):
        raise AssertionError("the compiler ran although the library was cached")

    monkeypatch.setattr(subprocess, "run", no_compiler)
    again = sym.compiled(f, required=True)
    assert again is not f
    np.testing.assert_array_equal(sym.numeric(again)(Q[0])[1], fc_n(Q[0])[1])
    # The builders' backends: "compiled" and "auto" give the compiled function, cached.
    assert sm.jacobian_function(None, "world", backend="compiled") is again
    assert sm.jacobian_function(None, "world", backend="auto") is again


def check_against_pinocchio_with(f, robot, reference, Q) -> float:
    T_ref, J_ref = pinocchio_jacobians(robot.model, robot.frame_id(), Q)
    worst = 0.0
    for k, q in enumerate(Q):
        T, J = f(q)
        worst = max(worst, np.abs(T - T_ref[k]).max(), np.abs(J - J_ref[reference][k]).max())
    return worst


def test_no_compiler_falls_back_silently_or_raises_when_asked(robots, monkeypatch, fresh_cache):
    robot = robots["rpr"]
    monkeypatch.setattr(toolchain, "find_compiler", lambda: None)
    sm = sym.SymbolicModel(robot.model, tool_frame="tool")
    f = sm.fk_function()
    assert not sym.compiler_available()
    assert sym.compiled(f) is f
    assert sm.fk_function(backend="auto") is f
    with pytest.raises(sym.CompilerNotFound, match="no C compiler") as info:
        sym.compiled(f, required=True)
    assert isinstance(info.value, ManipError)
    with pytest.raises(sym.CompilerNotFound):
        sm.jacobian_function(backend="compiled")
    assert not (fresh_cache / "symbolic").exists()


def test_missing_cc_program_is_no_compiler(robots, monkeypatch, tmp_path):
    monkeypatch.setenv("MANIP_CACHE_DIR", str(tmp_path))
    monkeypatch.setenv("CC", str(tmp_path / "no-such-cc"))
    f = sym.SymbolicModel(robots["planar2r"].model).fk_function("tool")
    assert sym.compiled(f) is f
    with pytest.raises(sym.CompilerNotFound):
        sym.compiled(f, required=True)


def test_failing_compiler_falls_back_or_raises(robots, monkeypatch, fresh_cache):
    false = subprocess.run(["sh", "-c", "command -v false"], capture_output=True, text=True)
    if not false.stdout.strip():
        pytest.skip("no `false` program")
    monkeypatch.setenv("CC", false.stdout.strip())
    f = sym.SymbolicModel(robots["planar3r"].model).fk_function("tool")
    assert sym.compiled(f) is f
    with pytest.raises(sym.CompilationFailed, match="exit status"):
        sym.compiled(f, required=True)
    assert not list((fresh_cache / "symbolic").glob("*.so"))
    assert not list((fresh_cache / "symbolic").glob("build_*"))


@needs_cc
def test_a_flag_set_that_fails_is_skipped_not_retried(robots, monkeypatch, fresh_cache):
    monkeypatch.setattr(backends, "C_FLAGS", (("--no-such-flag-for-manip",), ("-O1",)))
    f = sym.SymbolicModel(robots["planar2r"].model).fk_function("tool")
    fc = sym.compiled(f, required=True)
    assert fc is not f
    np.testing.assert_allclose(
        sym.numeric(fc)([0.3, -0.2]), sym.numeric(f)([0.3, -0.2]), rtol=0, atol=1e-15
    )
    runs = []
    real_run = subprocess.run
    monkeypatch.setattr(subprocess, "run", lambda *a, **k: runs.append(a) or real_run(*a, **k))
    assert sym.compiled(f, required=True) is fc
    assert runs == []
