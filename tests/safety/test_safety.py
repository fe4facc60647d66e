"""manip.safety: bounded reads, strict parsers, confinement, atomic outputs, budgets."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from manip.errors import (
    InvalidInput,
    OutputError,
    OutputExists,
    ResourceLimitExceeded,
    SpecFileError,
    UnsafePath,
)
from manip.safety import (
    MeshResolver,
    atomic_dir,
    atomic_path,
    current_limits,
    load_json,
    load_yaml,
    parse_size,
    parse_xml,
    quote,
    read_text,
    require_count,
    require_memory,
    resource_limits,
    safe_filename,
    write_text,
)
from manip.safety.messages import first_line

BOMB = "".join(
    f"{chr(97 + k)}: &{chr(97 + k)} [" + ",".join([f"*{chr(96 + k)}"] * 9 if k else ["x"] * 9)
    + "]\n"
    for k in range(9)
)


# ---------------------------------------------------------------------- budgets
def test_parse_size_units():
    assert parse_size("4G") == 4 * 2**30
    assert parse_size("512M") == 512 * 2**20
    assert parse_size("1.5GiB") == int(1.5 * 2**30)
    assert parse_size("100000") == 100_000
    assert parse_size(2e9) == 2_000_000_000
    for bad in ("", "4X", "-1G", "0", "inf", True, [1]):
        with pytest.raises(InvalidInput):
            parse_size(bad)


def test_memory_limit_message_names_estimate_limit_and_option():
    with pytest.raises(ResourceLimitExceeded) as info:
        require_memory(74.5 * 2**30, "a 100000×100000 singularity map")
    message = str(info.value)
    assert "74.5 GiB" in message and "4 GiB" in message and "--max-memory" in message
    assert info.value.estimate == pytest.approx(74.5 * 2**30) and info.value.option == "memory"
    require_memory(2**30, "one GiB")  # under the default: no error
    with pytest.raises(ResourceLimitExceeded, match="an unbounded amount"):
        require_memory(float("inf"), "x")


def test_limits_are_per_context_and_restored():
    default = current_limits().samples
    with resource_limits(samples=1e12, memory="16G") as limits:
        assert limits.samples == 10**12 and limits.memory == 16 * 2**30
        require_count(1e11, "samples")
        seen = []
        thread = threading.Thread(target=lambda: seen.append(current_limits().samples))
        thread.start()
        thread.join()
        assert seen == [default]  # a new thread starts with the defaults
    assert current_limits().samples == default
    with pytest.raises(ResourceLimitExceeded, match="1,000,000,000,000 workspace samples"):
        require_count(1e12, "workspace samples")


# ---------------------------------------------------------------------- reading
def test_read_text_refuses_large_binary_and_special_files(tmp_path):
    big = tmp_path / "big.urdf"
    with open(big, "wb") as fh:
        fh.truncate(17 * 2**20)
    with pytest.raises(ResourceLimitExceeded, match="17 MiB, over the limit of 16 MiB"):
        read_text(big, "URDF")
    with resource_limits(file_bytes="32M"):
        with pytest.raises(SpecFileError, match="NUL byte"):
            read_text(big, "URDF")
    (tmp_path / "latin.yaml").write_bytes(b"name: caf\xe9\n")
    with pytest.raises(SpecFileError, match=r"not UTF-8 text \(byte 9\)"):
        read_text(tmp_path / "latin.yaml")
    with pytest.raises(SpecFileError, match="is a directory"):
        read_text(tmp_path)
    with pytest.raises(SpecFileError, match="not a regular file"):
        read_text("/dev/zero")
    with pytest.raises(SpecFileError, match=r"\(empty path\)"):
        read_text("")


def test_yaml_is_strict():
    assert load_yaml("a: 3e-1\nb: [1e5, -2E3, .5e1]\nc: 1\n", "t") == {
        "a": 0.3,
        "b": [1e5, -2000.0, 5.0],
        "c": 1,
    }
    with pytest.raises(SpecFileError, match=r"line 3, column 1: duplicated key 'a' \(first at line 1\)"):
        load_yaml("a: 1\nb: 2\na: 3\n", "t.yaml")
    start = time.perf_counter()
    with pytest.raises(SpecFileError, match="alias bomb"):
        load_yaml(BOMB, "bomb.yaml")
    assert time.perf_counter() - start < 1.0
    with pytest.raises(SpecFileError, match="could not determine a constructor"):
        load_yaml("!!python/object/apply:os.system [echo]", "t.yaml")
    with pytest.raises(SpecFileError, match="nested deeper than 64"):
        load_yaml("[" * 5000, "t.yaml")
    with pytest.raises(SpecFileError, match="YAML syntax error at line 1"):
        load_yaml("a: [1, 2", "t.yaml")


def test_json_depth_and_constants():
    assert load_json('{"t": [0, 1]}', "t.json") == {"t": [0, 1]}
    with pytest.raises(SpecFileError, match="nested deeper than 64"):
        load_json("[" * 200_000 + "]" * 200_000, "t.json")
    with pytest.raises(SpecFileError, match="non-standard number NaN"):
        load_json('{"t": NaN}', "t.json")
    with pytest.raises(SpecFileError, match="line 2, column 1"):
        load_json('{"t": 1,\n}', "t.json")
    assert load_json('{"s": "[[[[[[[[["}', "t.json") == {"s": "[[[[[[[[["}


def test_xml_refuses_entities_and_reports_position():
    lol = '<?xml version="1.0"?><!DOCTYPE r [<!ENTITY a "aaaa"><!ENTITY b "&a;&a;">]><r>&b;</r>'
    with pytest.raises(SpecFileError, match="not allowed in robot files"):
        parse_xml(lol, "bomb.urdf")
    xxe = '<?xml version="1.0"?><!DOCTYPE r [<!ENTITY x SYSTEM "file:///etc/passwd">]><r>&x;</r>'
    with pytest.raises(SpecFileError, match="not allowed"):
        parse_xml(xxe, "xxe.urdf")
    with pytest.raises(SpecFileError, match="line 1, column 16: mismatched tag"):
        parse_xml("<robot><link></robot>x", "bad.urdf")


def test_quote_is_bounded():
    huge = list(range(10**6))
    assert len(quote(huge)) <= 60 and quote(huge).startswith("[0, 1, 2, 3")
    assert len(quote("x" * 10**7)) <= 60
    assert "\n" not in quote("a\nb")
    assert first_line("From file: x.cpp\nin function: f\nat line: 3\nmessage: Bad mesh\nHint: h\n") == (
        "Bad mesh"
    )


# ---------------------------------------------------------------------- confinement
@pytest.fixture
def tree(tmp_path):
    robot = tmp_path / "robot"
    (robot / "meshes").mkdir(parents=True)
    (robot / "meshes" / "arm.stl").write_text("solid a\nendsolid a\n")
    secret = tmp_path / "secret"
    secret.mkdir()
    (secret / "key.stl").write_text("SECRET")
    (robot / "escape.stl").symlink_to(secret / "key.stl")
    (robot / "inside.stl").symlink_to(robot / "meshes" / "arm.stl")
    return tmp_path


def test_mesh_references_are_confined(tree):
    resolver = MeshResolver(tree / "robot")
    arm = (tree / "robot" / "meshes" / "arm.stl").resolve()
    assert resolver.resolve("meshes/arm.stl", "m") == arm
    assert resolver.resolve(str(arm), "m") == arm
    assert resolver.resolve(f"file://{arm}", "m") == arm
    assert resolver.resolve("package://robot/meshes/arm.stl", "m") == arm
    assert resolver.resolve("inside.stl", "m") == arm  # a link that stays inside
    for reference in (
        "../secret/key.stl",
        str(tree / "secret" / "key.stl"),
        f"file://{tree}/secret/key.stl",
        "escape.stl",
        "package://robot/../secret/key.stl",
        "meshes/../../secret/key.stl",
    ):
        with pytest.raises(UnsafePath, match="outside the allowed folders"):
            resolver.resolve(reference, "link 'a' visual mesh")
    with pytest.raises(UnsafePath, match="http:// references are not read"):
        resolver.resolve("http://example.com/a.stl", "m")
    with pytest.raises(UnsafePath, match="another host"):
        resolver.resolve("file://server/share/a.stl", "m")
    with pytest.raises(SpecFileError, match="no such file in the package folders"):
        resolver.resolve("package://secret/key.stl", "m")
    with pytest.raises(SpecFileError, match="no such file"):
        resolver.resolve("meshes/none.stl", "m")
    allowed = MeshResolver(tree / "robot", roots=[tree / "secret"])
    assert allowed.resolve("../secret/key.stl", "m") == (tree / "secret" / "key.stl").resolve()


def test_safe_filename():
    assert safe_filename("../victim", ".urdf") == "victim.urdf"
    assert safe_filename("/tmp/abs/", ".urdf") == "abs.urdf"
    assert safe_filename("..") == "robot"
    assert safe_filename("a\nb\x00c") == "a_b_c"
    assert safe_filename("erd:panda", ".urdf") == "erd_panda.urdf"
    assert safe_filename("x" * 1000) == "x" * 64
    assert safe_filename(".hidden") == "hidden"


# ---------------------------------------------------------------------- outputs
def test_atomic_file_is_exclusive_and_leaves_nothing_on_failure(tmp_path):
    out = tmp_path / "a.json"
    write_text(out, "one")
    with pytest.raises(OutputExists, match="use --force"):
        write_text(out, "two")
    assert out.read_text() == "one"
    write_text(out, "two", force=True)
    assert out.read_text() == "two"
    with pytest.raises(RuntimeError):
        with atomic_path(tmp_path / "b.json") as temp:
            temp.write_text("half")
            raise RuntimeError("interrupted")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.json"]
    with pytest.raises(OutputExists, match="another writer"):
        with atomic_path(tmp_path / "c.json") as temp:
            temp.write_text("mine")
            (tmp_path / "c.json").write_text("theirs")
    assert (tmp_path / "c.json").read_text() == "theirs"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.json", "c.json"]


def test_output_errors_are_one_line(tmp_path):
    (tmp_path / "file.txt").write_text("x")
    with pytest.raises(OutputError, match="is a file, not a folder"):
        write_text(tmp_path / "file.txt" / "out.json", "x")
    with pytest.raises(InvalidInput, match="output folder does not exist"):
        write_text(tmp_path / "none" / "out.json", "x")
    with pytest.raises(OutputExists, match="is a folder, not a file"):
        write_text(tmp_path, "x")
    with pytest.raises((OutputError, InvalidInput)):
        write_text("/proc/manip-test.json", "x")
    with pytest.raises(InvalidInput, match="an output path is needed"):
        write_text("", "x")


def test_atomic_dir(tmp_path):
    out = tmp_path / "report"
    with atomic_dir(out) as folder:
        (folder / "index.html").write_text("1")
    assert (out / "index.html").read_text() == "1"
    with pytest.raises(OutputExists, match="not empty"):
        with atomic_dir(out) as folder:
            pass
    (out / "mine.txt").write_text("the user's")
    with pytest.raises(KeyboardInterrupt):
        with atomic_dir(out, force=True) as folder:
            (folder / "index.html").write_text("2")
            raise KeyboardInterrupt
    assert (out / "index.html").read_text() == "1"
    with atomic_dir(out, force=True) as folder:
        (folder / "index.html").write_text("2")
    assert (out / "index.html").read_text() == "2" and (out / "mine.txt").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report"]
    with pytest.raises(RuntimeError):
        with atomic_dir(tmp_path / "failed"):
            raise RuntimeError
    assert not (tmp_path / "failed").exists()


def test_two_writers_of_one_folder(tmp_path):
    out = tmp_path / "report"
    barrier = threading.Barrier(2)
    results = []

    def writer(k: int) -> None:
        try:
            with atomic_dir(out) as folder:
                (folder / "index.html").write_text(str(k))
                barrier.wait()
            results.append("ok")
        except OutputExists:
            results.append("refused")

    threads = [threading.Thread(target=writer, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert sorted(results) == ["ok", "refused"]
    assert (out / "index.html").read_text() in ("0", "1")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report"]


# ---------------------------------------------------------------------- interrupts
@pytest.mark.parametrize("delay", [0.4, 0.8, 1.6, 3.0])
def test_interrupt_during_start_up_is_one_line(tmp_path, delay):
    """Ctrl-C while the command imports its libraries or computes: one line, exit 130.

    (An interrupt in the first ≈ 50 ms, while Python itself starts, is Python's own.)
    """
    proc = subprocess.Popen(
        [sys.executable, "-m", "manip.cli", "fk", "puma560", "--q", "zero"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        cwd=tmp_path,
        text=True,
    )
    time.sleep(delay)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    assert "Traceback" not in err + out
    # 0: done before the signal; 130: interrupted; −SIGINT: the signal came as Python was
    # exiting (its handlers are gone by then), after the output was complete.
    assert proc.returncode in (0, 130, -signal.SIGINT), (proc.returncode, err)
    if proc.returncode == 130:
        assert err.strip() == "manip: interrupted"
    assert not any(p.name.startswith(".manip-") for p in Path(tmp_path).iterdir())
    assert os.listdir(tmp_path) == []


def test_an_interrupt_inside_interrupts_held_arrives_when_the_block_ends():
    from manip.safety.interrupts import interrupts_held

    done = []
    with pytest.raises(KeyboardInterrupt):
        with interrupts_held():
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)  # Python runs its handlers here: the held one only records
            done.append("finished")
    assert done == ["finished"]
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_an_interrupt_while_trimesh_imports_stays_an_interrupt(tmp_path):
    """trimesh turns a KeyboardInterrupt inside its imports into a placeholder that fails later
    with a TypeError; yourdfpy (which imports it) is imported with interrupts held. The signal
    is sent from inside trimesh's own import of ``trimesh.path`` (a meta-path hook)."""
    template = (
        "import os, signal, sys\n"
        "class Interrupt:\n"
        "    def find_spec(self, name, path=None, target=None):\n"
        "        if name == 'trimesh.path':\n"
        "            os.kill(os.getpid(), signal.SIGINT)\n"
        "        return None\n"
        "sys.meta_path.insert(0, Interrupt())\n"
        "from manip.safety.interrupts import import_holding_interrupts\n"
        "import importlib\n"
        "try:\n"
        "    {call}('yourdfpy')\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted')\n"
        "import trimesh\n"
        "print(type(trimesh.path).__name__)\n"
    )
    def run(call: str) -> subprocess.CompletedProcess:
        script = template.format(call=call)
        return subprocess.run(
            [sys.executable, "-c", script], capture_output=True, text=True, cwd=tmp_path
        )

    held = run("import_holding_interrupts")
    assert held.returncode == 0, held.stderr
    assert held.stdout.split() == ["interrupted", "module"]
    plain = run("importlib.import_module")  # what the hold prevents
    assert plain.returncode == 1 and "'ExceptionWrapper'" in plain.stderr
