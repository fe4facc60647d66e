"""The architecture's rules that the import contracts of ``pyproject.toml`` cannot state.

``lint-imports`` (run by CI) checks the layers and that no analysis loads robots; these tests
check what it does not see: private names used across modules, the size of modules, and that
the tests mirror the package.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
PACKAGE = REPO / "manip"
#: A module holds one concept: past this many lines it holds several.
MAX_MODULE_LINES = 600


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(REPO).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _private_uses(path: Path) -> list[str]:
    """``from manip.x import _y``, and ``m._y`` on a name bound to an imported manip module."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    own = _module_name(path) if path.is_relative_to(PACKAGE) else ""
    shown = path.relative_to(REPO) if path.is_relative_to(REPO) else path.name
    found: list[str] = []
    modules: dict[str, str] = {}  # local name -> manip module it is bound to
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("manip"):
            for alias in node.names:
                if _private(alias.name) and node.module != own:
                    found.append(f"{shown}:{node.lineno} {node.module}.{alias.name}")
                elif not _private(alias.name):
                    modules[alias.asname or alias.name] = f"{node.module}.{alias.name}"
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("manip"):
                    modules[alias.asname or alias.name.split(".")[0]] = alias.name
    for node in ast.walk(tree):
        if (  # monkeypatch.setattr(module, "_name", …) or setattr("manip.x._name", …)
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Attribute)
            and node.func.attr in ("setattr", "delattr")
            and node.args
        ):
            first = node.args[0]
            if isinstance(first, ast.Constant) and isinstance(first.value, str):
                head, _, name = first.value.rpartition(".")
                if head.startswith("manip") and _private(name) and head != own:
                    found.append(f"{shown}:{node.lineno} {first.value} (patched)")
            elif (
                isinstance(first, ast.Name)
                and first.id in modules
                and len(node.args) > 1
                and isinstance(node.args[1], ast.Constant)
                and isinstance(node.args[1].value, str)
                and _private(node.args[1].value)
            ):
                found.append(f"{shown}:{node.lineno} {modules[first.id]}.{node.args[1].value} (patched)")
        if (
            isinstance(node, ast.Attribute)
            and _private(node.attr)
            and isinstance(node.value, ast.Name)
            and node.value.id in modules
        ):
            target = modules[node.value.id]
            if target != own:
                found.append(f"{shown}:{node.lineno} {target}.{node.attr}")
    return found


def _python_files(root: Path) -> list[Path]:
    return sorted(p for p in root.rglob("*.py") if "__pycache__" not in p.parts)


@pytest.mark.parametrize("root", ["manip", "tests", "benchmarks", "studies"])
def test_no_module_uses_a_private_name_of_another(root):
    found = [use for path in _python_files(REPO / root) for use in _private_uses(path)]
    assert not found, "private names used across modules:\n" + "\n".join(found)


def test_modules_are_cut_by_concept():
    long = {
        str(p.relative_to(REPO)): n
        for p in _python_files(PACKAGE)
        if (n := len(p.read_text(encoding="utf-8").splitlines())) > MAX_MODULE_LINES
    }
    assert not long, f"modules over {MAX_MODULE_LINES} lines: {long}"


def test_tests_mirror_the_package():
    """Every test folder is named after a package of manip (or is the hostile-input corpus)."""
    packages = {p.name for p in PACKAGE.iterdir() if (p / "__init__.py").exists()}
    folders = {p.name for p in (REPO / "tests").iterdir() if p.is_dir() and p.name != "__pycache__"}
    assert folders - packages <= {"hostile"}, folders - packages - {"hostile"}


def test_the_private_name_check_finds_what_it_should(tmp_path):
    probe = tmp_path / "probe.py"
    probe.write_text(
        "from manip.kinematics.batch import _trace\n"
        "import manip.kinematics.batch as bf\n"
        "x = bf._build\n"
        "from manip.errors import ManipError\n"
        "y = ManipError.__name__\n"
        "monkeypatch.setattr(bf, '_cpu_id', None)\n"
        "monkeypatch.setattr('manip.codegen.toolchain._cache', None)\n"
    )
    found = _private_uses(probe)
    assert sorted(f.split(" ")[1] for f in found) == [
        "manip.codegen.toolchain._cache",
        "manip.kinematics.batch._build",
        "manip.kinematics.batch._cpu_id",
        "manip.kinematics.batch._trace",
    ]
