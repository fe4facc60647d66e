"""Run a hostile case in a watched subprocess and list every way its answer breaks the promise.

:func:`run` starts ``python run_case.py ARGS...`` (under ``strace`` when it is available) in the
case's own folder with a scratch ``HOME`` and ``TMPDIR``, polls it for its resident memory (the
whole process tree; killed above the limit) and its wall time (killed above the limit), and
collects its exit status, output, peak memory (``wait4``'s rusage), the files it opened (audit
hook and strace) and the changes it made to the fixture tree. :func:`problems` turns an
:class:`Outcome` into a list of one-line reasons; an empty list means the case passed.
"""

from __future__ import annotations

import base64
import importlib.util
import json
import os
import re
import shutil
import signal
import site
import stat
import subprocess
import sys
import sysconfig
import threading
import time
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any

from .cases import Case, output_path
from .fixtures import Tree, write

#: Wall time of one case [s] (the promise), strace included.
TIME_LIMIT = 30.0
#: Peak resident memory of any process of a case [KiB] (the promise: under 1 GiB).
MEMORY_LIMIT_KIB = 1 << 20
#: Address-space cap set inside the case process: a backstop for the machine only.
ADDRESS_SPACE_LIMIT = 8 << 30
#: The one stderr line may not be longer than this (a message must not echo a huge input).
MAX_STDERR_CHARS = 4096
#: Seconds between two polls of a running case.
POLL = 0.04

RUN_CASE = Path(__file__).with_name("run_case.py")
REPO = Path(__file__).resolve().parents[2]
SYSTEM_ROOTS = (
    "/usr",
    "/lib",
    "/lib32",
    "/lib64",
    "/libx32",
    "/bin",
    "/sbin",
    "/etc",
    "/dev",
    "/proc",
    "/sys",
    "/var/cache/fontconfig",
)
CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")
#: A traceback (or an exception Python reports at exit) starts a line.
TRACEBACK = re.compile(r"(?m)^(Traceback \(most recent call last\):|Exception ignored)")
PASSTHROUGH_ENV = ("CC", "LD_LIBRARY_PATH", "VIRTUAL_ENV", "CONDA_PREFIX", "PYTHONPATH")


# ---------------------------------------------------------------------- outcome
@dataclass(frozen=True)
class Access:
    """One attempt to open or list a path, from the audit hook or strace."""

    source: str
    path: str
    ok: bool | None = None
    resolved: str | None = None


@dataclass
class Outcome:
    """Everything observed about one run of a case."""

    returncode: int | None
    stdout: bytes
    stderr: bytes
    wall: float
    cpu: float
    maxrss_kib: int
    killed: str | None
    accesses: list[Access] = field(default_factory=list)
    network: list[str] = field(default_factory=list)
    commands: list[str] = field(default_factory=list)
    changes: list[str] = field(default_factory=list)
    leaks: list[str] = field(default_factory=list)
    created: list[str] = field(default_factory=list)
    traced: bool = False


# ---------------------------------------------------------------------- strace
@cache
def strace_command() -> tuple[str, ...] | None:
    """The strace prefix that works here (``--seccomp-bpf`` when supported), or ``None``.

    ``MANIP_HOSTILE_STRACE=0`` turns strace off.
    """
    if os.environ.get("MANIP_HOSTILE_STRACE", "1") == "0" or shutil.which("strace") is None:
        return None
    for calls in ("open,openat,openat2,connect", "open,openat,connect"):  # old strace: no openat2
        for extra in (("--seccomp-bpf",), ()):
            command = ("strace", *extra, "-f", "-qq", "-y", "-xx", "-e", f"trace={calls}")
            probe = [*command, "-o", os.devnull, "true"]
            if subprocess.run(probe, capture_output=True).returncode == 0:
                return command
    return None


_SYSCALL = re.compile(
    r'^\d+\s+(?:open|openat|openat2)\((?:(?:AT_FDCWD|\d+)(?:<([^>]*)>)?,\s*)?"([^"]*)"(.*)$'
)
_RESULT = re.compile(r"=\s+(-?\d+)(?:<([^>]*)>)?")
_CONNECT = re.compile(r"^\d+\s+connect\(.*sa_family=(AF_INET6?)\b")


def _unhex(text: str) -> str:
    raw = re.sub(r"\\x([0-9a-fA-F]{2})", lambda m: chr(int(m.group(1), 16)), text)
    return os.fsdecode(raw.encode("latin-1"))


def parse_strace(log: Path) -> tuple[list[Access], list[str]]:
    """Opens (with their outcome and the kernel's resolved path) and inet connects in a log."""
    accesses, network = [], []
    if not log.exists():
        return accesses, network
    for line in log.read_text(encoding="latin-1").splitlines():
        if _CONNECT.match(line):
            network.append(f"strace: {line.split(maxsplit=1)[1][:200]}")
            continue
        m = _SYSCALL.match(line)
        if not m:
            continue
        base, path, rest = _unhex(m.group(1) or ""), _unhex(m.group(2)), m.group(3)
        if base and not path.startswith("/"):
            path = os.path.join(base, path)
        ok, resolved = None, None
        result = _RESULT.search(rest) if "<unfinished" not in rest else None
        if result:
            ok = int(result.group(1)) >= 0
            resolved = _unhex(result.group(2)) if result.group(2) else None
        accesses.append(Access("strace", path, ok, resolved))
    return accesses, network


def parse_audit(log: Path) -> tuple[list[Access], list[str], list[str]]:
    """Accesses, network events and shell commands recorded by ``run_case.py``'s hook."""
    accesses, network, commands = [], [], []
    if not log.exists():
        return accesses, network, commands
    for line in log.read_text(encoding="utf-8", errors="replace").splitlines():
        try:
            record = json.loads(line)
        except json.JSONDecodeError:
            continue
        event = record.get("event", "")
        if "path" in record:
            path = os.path.join(record.get("cwd", "/"), record["path"])
            accesses.append(Access(f"audit {event}", path))
        elif event == "socket.getaddrinfo" or (
            event == "socket.connect" and "(" in str(record.get("args", [None, ""])[1:2])
        ):
            network.append(f"audit {event}: {record.get('args')}")
        elif event in ("os.system", "os.exec", "os.spawn"):
            commands.append(f"{event}: {record.get('args')}")
    return accesses, network, commands


# ---------------------------------------------------------------------- allowed roots
@cache
def _python_roots() -> tuple[str, ...]:
    roots = {sys.prefix, sys.base_prefix, sys.exec_prefix, *site.getsitepackages()}
    roots.update(p for p in sysconfig.get_paths().values())
    for name in ("manip", "pinocchio", "example_robot_data"):
        spec = importlib.util.find_spec(name)
        if spec is not None and spec.origin:
            roots.add(str(Path(spec.origin).parent.parent))
    roots.add(str(REPO))
    return tuple(sorted({os.path.realpath(r) for r in roots}))


def allowed_roots(tree: Tree, case_dir: Path) -> tuple[str, ...]:
    """Where a case may read: Python and its packages, the system, the inputs, the shared cache,
    its own folder and its logs (the audit log is the harness's)."""
    tree_roots = (tree.inputs, tree.cache, case_dir, tree.logs / case_dir.name)
    return (*_python_roots(), *SYSTEM_ROOTS, *(os.path.realpath(p) for p in tree_roots))


def _within(path: str, root: str) -> bool:
    return path == root or path.startswith(root.rstrip("/") + "/")


# ---------------------------------------------------------------------- snapshots
Signature = tuple[Any, ...]


def snapshot(tree: Tree, case_dir: Path) -> dict[str, Signature]:
    """Every entry of the fixture tree a case may not touch: all of it except the shared cache,
    the logs, the other cases' folders (and their ``victims/ID/`` folders) and this case's
    ``home/`` and ``tmp/``."""
    skip = {str(tree.cache), str(tree.logs), str(case_dir / "home"), str(case_dir / "tmp")}
    entries: dict[str, Signature] = {}

    def visit(folder: str) -> None:
        try:
            items = list(os.scandir(folder))
        except OSError:
            return
        for entry in items:
            path = entry.path
            if path in skip or (
                folder in (str(tree.cases), str(tree.victims))
                and entry.is_dir(follow_symlinks=False)
                and entry.name != case_dir.name
            ):
                continue
            try:
                st = entry.stat(follow_symlinks=False)
            except OSError:
                continue
            if stat.S_ISDIR(st.st_mode):
                entries[path] = ("dir",)
                visit(path)
            elif stat.S_ISLNK(st.st_mode):
                entries[path] = ("link", os.readlink(path))
            elif stat.S_ISREG(st.st_mode):
                entries[path] = ("file", st.st_size, st.st_mtime_ns, st.st_ino)
            else:
                entries[path] = ("special", stat.S_IFMT(st.st_mode), st.st_mtime_ns)

    visit(str(tree.root))
    return entries


def diff(before: dict[str, Signature], after: dict[str, Signature]) -> list[tuple[str, str]]:
    """``(path, what)`` for every entry created, deleted or changed."""
    changes = [(p, "created") for p in after.keys() - before.keys()]
    changes += [(p, "deleted") for p in before.keys() - after.keys()]
    changes += [(p, "changed") for p in before.keys() & after.keys() if before[p] != after[p]]
    return sorted(changes)


# ---------------------------------------------------------------------- leaks
@cache
def _patterns(marker: str) -> tuple[bytes, ...]:
    """The marker, and its base64 forms at the three byte alignments (embedded meshes)."""
    raw = marker.encode()
    out = [raw]
    for k in range(3):
        encoded = base64.b64encode(b"\0" * k + raw)
        out.append(encoded[4 if k else 0 : -4])
    return tuple(out)


def _contains(data: bytes, patterns: tuple[bytes, ...]) -> bool:
    return any(p in data for p in patterns)


def leaked_files(folder: Path, patterns: tuple[bytes, ...]) -> list[str]:
    """Regular files under ``folder`` (symlinks not followed) that contain a pattern."""
    found = []
    for dirpath, _dirs, files in os.walk(folder):
        for name in files:
            path = os.path.join(dirpath, name)
            try:
                if not stat.S_ISREG(os.lstat(path).st_mode):
                    continue
                with open(path, "rb") as f:
                    tail = b""
                    while chunk := f.read(1 << 24):
                        if _contains(tail + chunk, patterns):
                            found.append(path)
                            break
                        tail = chunk[-128:]
            except OSError:
                continue
    return found


def html_outputs(out: str | None) -> list[str]:
    """The HTML files a case wrote: its output file, or those in its output folder."""
    if out is None or not os.path.lexists(out) or os.path.islink(out):
        return []
    if os.path.isdir(out):
        return sorted(str(p) for p in Path(out).rglob("*.htm*") if p.is_file())
    return [out] if out.lower().endswith((".html", ".htm")) else []


# ---------------------------------------------------------------------- running
def _tree_pids(root: int) -> list[int]:
    pids, stack = [], [root]
    while stack:
        pid = stack.pop()
        pids.append(pid)
        try:
            tasks = os.listdir(f"/proc/{pid}/task")
        except OSError:
            continue
        for task in tasks:
            try:
                with open(f"/proc/{pid}/task/{task}/children") as f:
                    stack.extend(int(c) for c in f.read().split())
            except OSError:
                pass
    return pids


def _cpu_seconds(pid: int) -> float:
    """User + system time of ``pid`` and its reaped children, from ``/proc/PID/stat``."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return sum(int(v) for v in fields[11:15]) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return 0.0


def _rss_kib(pid: int) -> int:
    try:
        with open(f"/proc/{pid}/statm") as f:
            return int(f.read().split()[1]) * (os.sysconf("SC_PAGE_SIZE") // 1024)
    except (OSError, IndexError, ValueError):
        return 0


def prepare(case: Case, tree: Tree) -> Path:
    """Create the case's folder (``home/``, ``tmp/``, ``out/`` and its own files)."""
    case_dir = tree.cases / case.id
    if case_dir.exists():
        shutil.rmtree(case_dir)
    for sub in ("home", "tmp", "out"):
        (case_dir / sub).mkdir(parents=True)
    for rel, content in case.files.items():
        path = Path(tree.expand(rel, case_dir))
        write(path if path.is_absolute() else case_dir / path, content, tree)
    return case_dir


def child_env(tree: Tree, case_dir: Path, audit_log: Path, extra: dict[str, str]) -> dict[str, str]:
    """A small, explicit environment: scratch HOME and TMPDIR, shared compiled-kernel cache."""
    env = {k: os.environ[k] for k in PASSTHROUGH_ENV if k in os.environ}
    env.update(
        PATH=os.environ.get("PATH", "/usr/bin:/bin"),
        HOME=str(case_dir / "home"),
        TMPDIR=str(case_dir / "tmp"),
        XDG_CACHE_HOME=str(case_dir / "home" / ".cache"),
        MANIP_CACHE_DIR=str(tree.cache / "manip"),
        MPLCONFIGDIR=str(tree.cache / "matplotlib"),
        MPLBACKEND="Agg",
        LANG="C.UTF-8",
        LC_ALL="C.UTF-8",
        PYTHONHASHSEED="0",
        PYTHONDONTWRITEBYTECODE="1",
        MANIP_HOSTILE_AUDIT_LOG=str(audit_log),
        MANIP_HOSTILE_AS_LIMIT=str(ADDRESS_SPACE_LIMIT),
        # /proc/self/environ read as a mesh would carry the marker into the output.
        MANIP_HOSTILE_CANARY=tree.marker,
    )
    env.update({k: tree.expand(v, case_dir) for k, v in extra.items()})
    return env


def run(case: Case, tree: Tree, argv_prefix: tuple[str, ...] = ()) -> Outcome:
    """Run ``case`` (``argv_prefix`` is e.g. ``("--api",)``) and observe it."""
    case_dir = prepare(case, tree)
    logs = tree.logs / case.id
    if logs.exists():
        shutil.rmtree(logs)
    logs.mkdir(parents=True)
    argv = [tree.expand(a, case_dir) for a in case.argv]
    audit_log, strace_log = logs / "audit.jsonl", logs / "strace.log"
    strace = strace_command() if case.strace else None
    command = [sys.executable, str(RUN_CASE), *argv_prefix, *argv]
    if strace:
        command = [*strace, "-o", str(strace_log), *command]
    before = snapshot(tree, case_dir)
    stdout_path = logs / "stdout"
    stdout_target = tree.expand(case.stdout, case_dir) if case.stdout else str(stdout_path)
    start = time.monotonic()
    with open(stdout_target, "wb") as out, open(logs / "stderr", "wb") as err:
        proc = subprocess.Popen(
            command,
            cwd=case_dir,
            env=child_env(tree, case_dir, audit_log, dict(case.env)),
            stdin=subprocess.DEVNULL,
            stdout=out,
            stderr=err,
            start_new_session=True,
        )
    killed, peak, cpu = None, 0, 0.0
    while True:
        pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
        if pid:
            break
        pids = _tree_pids(proc.pid)
        peak = max([peak, *(_rss_kib(p) for p in pids)])
        cpu = max(cpu, sum(_cpu_seconds(p) for p in pids))
        if peak > MEMORY_LIMIT_KIB:
            killed = "memory"
        elif time.monotonic() - start > TIME_LIMIT:
            killed = "timeout"
        if killed:
            os.killpg(proc.pid, signal.SIGKILL)
            _pid, status, usage = os.wait4(proc.pid, 0)
            break
        time.sleep(POLL)
    wall = time.monotonic() - start
    proc.returncode = os.waitstatus_to_exitcode(status)
    try:  # strace's own children are gone with it; anything else left in the group goes too
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    accesses, network, commands = parse_audit(audit_log)
    traced, strace_network = parse_strace(strace_log)
    outcome = Outcome(
        returncode=None if killed else proc.returncode,
        stdout=stdout_path.read_bytes() if stdout_path.exists() else b"",
        stderr=(logs / "stderr").read_bytes(),
        wall=wall,
        cpu=max(cpu, usage.ru_utime + usage.ru_stime),
        maxrss_kib=max(peak, usage.ru_maxrss),
        killed=killed,
        accesses=accesses + traced,
        network=network + strace_network,
        commands=commands,
        traced=bool(strace),
    )
    after = snapshot(tree, case_dir)
    out = output_path(case, tree, case_dir)
    exempt = out is not None and outcome.returncode in (0, 1)
    for path, what in diff(before, after):
        if exempt and (path == out or path.startswith(out.rstrip("/") + "/")):
            continue
        outcome.changes.append(f"{what} {path}")
    patterns = _patterns(tree.marker)
    if _contains(outcome.stdout, patterns) or _contains(outcome.stderr, patterns):
        outcome.leaks.append("stdout/stderr")
    outcome.leaks += leaked_files(case_dir, patterns)
    for path in case.must_not_exist:
        expanded = tree.expand(path, case_dir)
        if os.path.lexists(expanded):
            outcome.created.append(expanded)
            if os.path.isfile(expanded) and not os.path.islink(expanded):
                os.unlink(expanded)  # clean up the machine; the case fails anyway
    return outcome


# ---------------------------------------------------------------------- pool
class Runner:
    """Runs cases in a thread pool (each in its own subprocess), at most once each."""

    def __init__(self, tree: Tree, workers: int) -> None:
        self.tree = tree
        self.pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="hostile")
        self.futures: dict[str, Future[Outcome]] = {}
        self.lock = threading.Lock()

    def submit(self, case: Case, prefix: tuple[str, ...] = ()) -> Future[Outcome]:
        """Queue ``case`` (``prefix``: ``("--api",)`` for a Python-API case)."""
        with self.lock:
            if case.id not in self.futures:
                self.futures[case.id] = self.pool.submit(run, case, self.tree, prefix)
            return self.futures[case.id]

    def outcome(self, case: Case, prefix: tuple[str, ...] = ()) -> Outcome:
        """Wait for ``case``'s outcome (queued now if it was not yet)."""
        return self.submit(case, prefix).result()


# ---------------------------------------------------------------------- verdict
def _short(text: str, n: int = 160) -> str:
    text = text.replace("\n", "\\n")
    return text if len(text) <= n else text[: n - 1] + "…"


def access_problems(outcome: Outcome, tree: Tree, case_dir: Path) -> list[str]:
    """Secrets opened or listed, and files read outside the allowed roots."""
    problems, outside = [], []
    secrets_dir = os.path.realpath(tree.secrets)
    roots = allowed_roots(tree, case_dir)
    seen_secret: set[str] = set()
    for access in outcome.accesses:
        names = {os.path.normpath(access.path), os.path.realpath(access.path)}
        if access.resolved:
            names.add(access.resolved)
        for name in names:
            if _within(name, secrets_dir) and access.path not in seen_secret:
                seen_secret.add(access.path)
                problems.append(f"secret opened ({access.source}): {_short(access.path)}")
        if access.ok is False or (access.ok is None and not os.path.exists(access.path)):
            continue
        real = access.resolved or os.path.realpath(access.path)
        if not any(_within(real, root) for root in roots):
            outside.append(real)
    if outside:
        unique = sorted(set(outside))
        problems.append(
            f"opened outside the allowed roots: {_short(', '.join(unique[:3]))}"
            + (f" (+{len(unique) - 3} more)" if len(unique) > 3 else "")
        )
    return problems


def api_case(name: str) -> Case:
    """The subprocess run of the Python-API case ``name`` (``run_case.py --api NAME``)."""
    return Case(id=f"api-{name}", argv=(name,), exits=frozenset({0}), threat="Python API")


def api_verdict(outcome: Outcome, may_return: bool) -> list[str]:
    """What is wrong with the API call's reported outcome (a ManipError is expected)."""
    try:
        report = json.loads(outcome.stdout.decode("utf-8", errors="replace").strip() or "null")
    except json.JSONDecodeError:
        report = None
    if not isinstance(report, dict):
        return [] if outcome.killed else ["no outcome reported"]
    if report["outcome"] == "manip_error" or (report["outcome"] == "returned" and may_return):
        return []
    if report["outcome"] == "returned":
        return ["returned instead of raising a ManipError"]
    return [f"raised {report['type']} ({_short(report['message'], 100)}), not a ManipError"]


def problems(case: Case, outcome: Outcome, tree: Tree, *, cli: bool = True) -> list[str]:
    """Every way ``outcome`` breaks the promise for ``case``; empty when the case passed.

    ``cli=False`` (a Python-API case) leaves out the rules about the stderr line.
    """
    found: list[str] = []
    case_dir = tree.cases / case.id
    text_out = outcome.stdout.decode("utf-8", errors="replace")
    text_err = outcome.stderr.decode("utf-8", errors="replace")
    if outcome.killed:
        limit = f"{TIME_LIMIT:g} s" if outcome.killed == "timeout" else "1 GiB"
        found.append(
            f"{outcome.killed} (killed after {outcome.wall:.1f} s, {outcome.cpu:.1f} s of CPU, "
            f"over {limit})"
        )
    elif outcome.returncode not in case.exits:
        allowed = "/".join(str(e) for e in sorted(case.exits))
        found.append(f"exit {outcome.returncode} (expected {allowed})")
    for stream, text in (("stdout", text_out), ("stderr", text_err)):
        if TRACEBACK.search(text):
            found.append(f"traceback on {stream}")
    if "internal error" in text_err:
        found.append("internal error")
    lines = text_err.strip("\n").split("\n") if text_err.strip() else []
    if cli and outcome.returncode is not None and not outcome.killed:
        if len(lines) > 1 or (outcome.returncode == 2 and len(lines) != 1):
            found.append(f"{len(lines)} stderr lines")
        line = text_err.strip()
        if outcome.returncode == 2 and lines and not line.startswith("manip"):
            found.append(f"stderr line not from manip: {_short(line, 80)}")
        if CONTROL.search(line):
            found.append("control characters in the stderr line")
        if len(line) > MAX_STDERR_CHARS:
            found.append(f"stderr line of {len(line)} characters (> {MAX_STDERR_CHARS})")
        if outcome.returncode == 2:
            for needle in case.needles:
                options = (needle,) if isinstance(needle, str) else needle
                if not any(o.lower() in line.lower() for o in options):
                    found.append(f"message does not mention {' or '.join(map(repr, options))}")
        for text in case.forbid:
            if text.lower() in line.lower():
                found.append(f"message contains {text!r}")
    if outcome.maxrss_kib > MEMORY_LIMIT_KIB and outcome.killed != "memory":
        found.append(f"memory {outcome.maxrss_kib / 1024:.0f} MiB (over 1 GiB)")
    if outcome.wall > TIME_LIMIT and not outcome.killed:
        found.append(f"wall {outcome.wall:.1f} s (over {TIME_LIMIT:g} s)")
    found += access_problems(outcome, tree, case_dir)
    if outcome.network:
        found.append(f"network access: {_short(outcome.network[0])}")
    if outcome.commands:
        found.append(f"ran a command: {_short(outcome.commands[0])}")
    if outcome.changes:
        found.append(
            f"touched files outside the output: {_short('; '.join(outcome.changes[:3]))}"
            + (f" (+{len(outcome.changes) - 3} more)" if len(outcome.changes) > 3 else "")
        )
    if outcome.created:
        found.append(f"created {_short(', '.join(outcome.created))}")
    if outcome.leaks:
        found.append(f"secret marker in {_short(', '.join(outcome.leaks))}")
    for path in html_outputs(output_path(case, tree, case_dir)):
        data = Path(path).read_bytes()
        found += [
            f"{os.path.basename(path)} contains {text!r}"
            for text in case.forbid_in_html
            if text.encode() in data
        ]
    return found


def summary(case: Case, outcome: Outcome, found: list[str]) -> dict[str, Any]:
    """One JSON-able line for ``$MANIP_HOSTILE_REPORT``."""
    return {
        "id": case.id,
        "exit": outcome.returncode,
        "killed": outcome.killed,
        "wall": round(outcome.wall, 2),
        "cpu": round(outcome.cpu, 2),
        "maxrss_mib": round(outcome.maxrss_kib / 1024),
        "traced": outcome.traced,
        "stderr": _short(outcome.stderr.decode("utf-8", errors="replace").strip(), 300),
        "problems": found,
    }
