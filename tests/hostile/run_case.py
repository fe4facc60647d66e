"""Run one hostile case in this process: ``python run_case.py ARGS...`` is ``manip ARGS...``.

Before manip is imported, an audit hook (:func:`sys.addaudithook`) records every ``open``,
``os.listdir``/``os.scandir``, socket and ``os.system``/``exec`` event as one JSON line in the file
named by ``$MANIP_HOSTILE_AUDIT_LOG`` (written with ``os.write`` on a descriptor opened before the
hook, so that logging raises no events of its own and survives a kill). The address space is
capped at ``$MANIP_HOSTILE_AS_LIMIT`` bytes as a backstop for the machine (the harness itself
kills a case at 1 GiB of resident memory), and ``$MANIP_HOSTILE_FSIZE_LIMIT`` bytes, when set,
cap every file the case writes (a full disk: writes fail with ``EFBIG``).

``python run_case.py --api NAME`` runs the Python-API case ``NAME`` of :mod:`api_cases` instead
and prints its outcome as one JSON line on stdout.
"""

from __future__ import annotations

import json
import os
import resource
import sys
from typing import Any

AUDITED = (
    "open",
    "os.listdir",
    "os.scandir",
    "socket.connect",
    "socket.getaddrinfo",
    "os.system",
    "os.exec",
    "os.posix_spawn",
    "os.spawn",
    "subprocess.Popen",
)


def _install_audit_hook(log_path: str) -> None:
    fd = os.open(log_path, os.O_WRONLY | os.O_CREAT | os.O_APPEND | os.O_CLOEXEC, 0o600)
    getcwd, fspath, write = os.getcwd, os.fspath, os.write

    def describe(value: Any) -> Any:
        if isinstance(value, int | float | bool) or value is None:
            return value
        try:
            value = fspath(value)
        except TypeError:
            return repr(value)[:300]
        if isinstance(value, bytes):
            value = os.fsdecode(value)
        return value

    def hook(event: str, args: tuple[Any, ...]) -> None:
        if event not in AUDITED:
            return
        try:
            record: dict[str, Any] = {"event": event}
            if event in ("open", "os.listdir", "os.scandir"):
                path = describe(args[0]) if args else None
                if isinstance(path, str):
                    record["path"] = path
                    record["cwd"] = getcwd()
                record["mode"] = describe(args[1]) if len(args) > 1 else None
            else:
                record["args"] = [describe(a) for a in args[:3]]
            write(fd, (json.dumps(record, ensure_ascii=True) + "\n").encode())
        except Exception:  # noqa: BLE001 - an audit hook must never break the audited code
            pass

    sys.addaudithook(hook)


def _set_limits() -> None:
    """The address-space backstop, and a file-size limit that stands for a full disk."""
    for variable, kind in (
        ("MANIP_HOSTILE_AS_LIMIT", resource.RLIMIT_AS),
        ("MANIP_HOSTILE_FSIZE_LIMIT", resource.RLIMIT_FSIZE),
    ):
        limit = int(os.environ.get(variable, "0"))
        if limit > 0:
            resource.setrlimit(kind, (limit, limit))


def _manip_main() -> Any:
    """The ``manip`` console script's function, as the installed package declares it."""
    from importlib.metadata import entry_points

    for entry in entry_points(group="console_scripts", name="manip"):
        return entry.load()
    from manip.cli import main

    return main


def _run_api(name: str) -> int:
    import importlib.util
    from pathlib import Path

    spec = importlib.util.spec_from_file_location(
        "hostile_api_cases", Path(__file__).with_name("api_cases.py")
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    from manip.errors import ManipError

    case = module.API_CASES[name]
    try:
        case.call()
    except ManipError as exc:
        outcome = {"outcome": "manip_error", "type": type(exc).__name__, "message": str(exc)}
    except Exception as exc:  # noqa: BLE001 - the outcome under test
        outcome = {"outcome": "other_error", "type": type(exc).__name__, "message": str(exc)}
    else:
        outcome = {"outcome": "returned", "type": None, "message": ""}
    outcome["message"] = outcome["message"][:2000]
    print(json.dumps(outcome))
    return 0


def main() -> None:
    """Install the hook and the limit, then run manip (or an API case) and exit with its
    status."""
    here = os.path.dirname(os.path.abspath(__file__))
    if sys.path and os.path.abspath(sys.path[0] or ".") == here:
        del sys.path[0]  # run as `manip` is: the corpus' modules are not importable
    log = os.environ.get("MANIP_HOSTILE_AUDIT_LOG")
    if log:
        _install_audit_hook(log)
    _set_limits()
    argv = sys.argv[1:]
    if argv[:1] == ["--api"]:
        raise SystemExit(_run_api(argv[1]))
    raise SystemExit(_manip_main()(argv))


if __name__ == "__main__":
    main()
