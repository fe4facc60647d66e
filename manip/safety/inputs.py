"""Reading untrusted files: bounded size, strict YAML, bounded JSON, safe XML.

Robot descriptions, worlds, maps, logs and trajectory files come from anyone. Each reader here
checks the file's size against :class:`~manip.safety.budget.ResourceLimits` before reading it,
turns every parser failure into one :class:`~manip.errors.SpecFileError` line naming the file
(and line, where the parser knows it), and refuses what the parsers would otherwise accept
silently: duplicated YAML keys, YAML aliases by the thousand (alias bombs), Python-object tags,
XML entity declarations (entity bombs, external entities) and nesting deep enough to exhaust the
stack.
"""

from __future__ import annotations

import json
import os
import re
import stat
from pathlib import Path
from typing import Any

from manip.errors import SpecFileError
from manip.safety.budget import require_file_size
from manip.safety.messages import first_line, quote

#: Values a YAML document may expand to through its aliases (a robot file has a few hundred;
#: an alias bomb of 500 bytes expands to billions).
MAX_YAML_NODES = 1_000_000
#: Nesting depth of YAML/JSON containers at most.
MAX_NESTING = 64


def describe_path(path: str | Path) -> str:
    """A path for a message: ``'(empty path)'`` for ``""``, else the path, bounded in length."""
    text = str(path)
    if text in ("", "."):
        return "(empty path)"
    return text if len(text) <= 200 else text[:100] + "…" + text[-99:]


def read_bytes(path: str | Path, what: str = "file", *, limit_name: str = "file_bytes") -> bytes:
    """The bytes of a regular file, after checking its size.

    Args:
        path: The file.
        what: What the file is, for messages (``"URDF"``, ``"trajectory file"``).
        limit_name: The size limit that applies (``"file_bytes"`` or ``"mesh_bytes"``).

    Raises:
        SpecFileError: missing, not a regular file, unreadable.
        ResourceLimitExceeded: larger than the limit.
    """
    shown = describe_path(path)
    if str(path) == "":
        raise SpecFileError(f"{what}: (empty path) names no file")
    if "\x00" in str(path):
        raise SpecFileError(f"{what}: a NUL byte in the path {quote(str(path))}")
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except FileNotFoundError:
        raise SpecFileError(f"{shown}: no such file") from None
    except IsADirectoryError:
        raise SpecFileError(f"{shown}: is a directory, expected a {what}") from None
    except NotADirectoryError:
        raise SpecFileError(f"{shown}: a part of the path is not a folder") from None
    except ValueError:  # an embedded NUL the check above missed (bytes paths)
        raise SpecFileError(f"{shown}: not a valid path") from None
    except OSError as exc:
        raise SpecFileError(f"{shown}: cannot read ({exc.strerror or exc})") from None
    try:
        info = os.fstat(fd)
        if stat.S_ISDIR(info.st_mode):
            raise SpecFileError(f"{shown}: is a directory, expected a {what}")
        if not stat.S_ISREG(info.st_mode):
            raise SpecFileError(f"{shown}: not a regular file (a device, pipe or socket)")
        require_file_size(info.st_size, f"{shown} ({what})", limit_name)
        chunks = []
        remaining = info.st_size + 1  # one byte more shows a file that grew while being read
        while remaining > 0:
            chunk = os.read(fd, min(remaining, 1 << 20))
            if not chunk:
                break
            chunks.append(chunk)
            remaining -= len(chunk)
        data = b"".join(chunks)
        require_file_size(len(data), f"{shown} ({what})", limit_name)
        return data
    except OSError as exc:
        raise SpecFileError(f"{shown}: cannot read ({exc.strerror or exc})") from None
    finally:
        os.close(fd)


def read_text(path: str | Path, what: str = "file", *, limit_name: str = "file_bytes") -> str:
    """The UTF-8 text of a file, after checking its size (see :func:`read_bytes`).

    Raises:
        SpecFileError: missing, unreadable, not UTF-8 text (the byte offset is named).
        ResourceLimitExceeded: larger than the limit.
    """
    data = read_bytes(path, what, limit_name=limit_name)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise SpecFileError(
            f"{describe_path(path)}: not UTF-8 text (byte {exc.start}); expected a {what}"
        ) from None
    if "\x00" in text:
        raise SpecFileError(f"{describe_path(path)}: binary data (a NUL byte); expected a {what}")
    return text


# ---------------------------------------------------------------------- YAML
def load_yaml(text: str, source: str) -> Any:
    """Parse one YAML document strictly.

    Safe types only (no Python tags); duplicated mapping keys, documents that expand through
    their aliases to more than :data:`MAX_YAML_NODES` values, and nesting deeper than
    :data:`MAX_NESTING` are errors;
    numbers in e-notation without a dot or exponent sign (``3e-1``, ``1e5``), which YAML 1.1
    reads as strings, are numbers as in YAML 1.2 and JSON.

    Args:
        text: The document.
        source: The file name (or another label) for messages.

    Raises:
        SpecFileError: syntax errors (with line and column), duplicated keys, alias bombs, tags.
    """
    import yaml

    loader = _strict_loader_class()(text)
    loader.source = source
    try:
        return loader.get_single_data()
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = first_line(exc.problem or exc.context or "syntax error")
        kind = "error" if isinstance(exc, yaml.constructor.ConstructorError) else "syntax error"
        raise SpecFileError(f"{source}: YAML {kind}{where}: {problem}") from None
    except yaml.YAMLError as exc:
        raise SpecFileError(f"{source}: YAML error: {first_line(str(exc))}") from None
    except RecursionError:
        raise SpecFileError(f"{source}: YAML nested too deeply") from None
    finally:
        loader.dispose()


_STRICT_LOADER: type | None = None


def _strict_loader_class() -> type:
    """The strict SafeLoader subclass (built on first use: PyYAML is imported lazily)."""
    global _STRICT_LOADER
    if _STRICT_LOADER is not None:
        return _STRICT_LOADER
    import yaml
    from yaml.constructor import ConstructorError

    class StrictLoader(yaml.SafeLoader):
        source = "YAML"

        def __init__(self, stream: str) -> None:
            super().__init__(stream)
            self.expanded: dict[int, int] = {}
            self.depth = 0

        def compose_node(self, parent: Any, index: Any) -> Any:
            self.depth += 1
            try:
                if self.depth > MAX_NESTING:
                    raise ConstructorError(
                        None,
                        None,
                        f"nested deeper than {MAX_NESTING} levels",
                        self.peek_event().start_mark,
                    )
                node = super().compose_node(parent, index)
            finally:
                self.depth -= 1
            if id(node) not in self.expanded:  # a new node (an alias returns its anchor's)
                if isinstance(node, yaml.SequenceNode):
                    children = node.value
                elif isinstance(node, yaml.MappingNode):
                    children = [n for pair in node.value for n in pair]
                else:
                    children = []
                size = 1 + sum(self.expanded.get(id(c), 1) for c in children)
                if size > MAX_YAML_NODES:
                    raise ConstructorError(
                        None,
                        None,
                        f"the document expands to more than {MAX_YAML_NODES:,} values through "
                        "its aliases (an alias bomb?)",
                        node.start_mark,
                    )
                self.expanded[id(node)] = size
            return node

        def construct_mapping(self, node: Any, deep: bool = False) -> Any:
            seen: dict[Any, Any] = {}
            for key_node, _ in node.value:
                key = self.construct_object(key_node, deep=True)
                try:
                    first = seen.get(key)
                except TypeError:
                    continue  # unhashable keys: the base class reports them
                if first is not None:
                    raise ConstructorError(
                        None,
                        None,
                        f"duplicated key {quote(key)} (first at line {first.line + 1})",
                        key_node.start_mark,
                    )
                seen[key] = key_node.start_mark
            return super().construct_mapping(node, deep)

    float_e = re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$")
    StrictLoader.add_implicit_resolver("tag:yaml.org,2002:float", float_e, list("-+0123456789."))
    # A mapping's construct_mapping is reached through the SafeConstructor's registered
    # function, which calls self.construct_mapping: the override above applies to every map.
    _STRICT_LOADER = StrictLoader
    return StrictLoader


# ---------------------------------------------------------------------- JSON
def load_json(text: str, source: str) -> Any:
    """Parse JSON with nesting at most :data:`MAX_NESTING` and no NaN/Infinity literals.

    Raises:
        SpecFileError: syntax errors (with line and column), too deep, non-standard numbers.
    """
    depth = max_depth = 0
    in_string = escaped = False
    for ch in text:  # one pass over the text: cheaper than a RecursionError half-way
        if in_string:
            if escaped:
                escaped = False
            elif ch == "\\":
                escaped = True
            elif ch == '"':
                in_string = False
        elif ch == '"':
            in_string = True
        elif ch in "[{":
            depth += 1
            if depth > max_depth:
                max_depth = depth
                if depth > MAX_NESTING:
                    raise SpecFileError(f"{source}: JSON nested deeper than {MAX_NESTING} levels")
        elif ch in "]}":
            depth -= 1

    def no_constant(name: str) -> Any:
        raise ValueError(f"non-standard number {name}")

    try:
        return json.loads(text, parse_constant=no_constant)
    except json.JSONDecodeError as exc:
        raise SpecFileError(
            f"{source}: JSON error at line {exc.lineno}, column {exc.colno}: {exc.msg}"
        ) from None
    except (ValueError, RecursionError) as exc:
        raise SpecFileError(f"{source}: JSON error: {first_line(str(exc))}") from None


# ---------------------------------------------------------------------- XML
def parse_xml(text: str, source: str) -> Any:
    """Parse XML text into an :mod:`xml.etree.ElementTree` element, refusing DTDs and entities.

    Robot files never need a document type declaration; refusing it closes entity expansion
    bombs and external entities (defusedxml).

    Raises:
        SpecFileError: malformed XML (with line and column) or a forbidden declaration.
    """
    import xml.etree.ElementTree as ET

    import defusedxml.ElementTree as DET
    from defusedxml import DefusedXmlException

    try:
        return DET.fromstring(text, forbid_dtd=True)
    except DefusedXmlException as exc:
        kind = type(exc).__name__.replace("Forbidden", "").lower() or "declaration"
        raise SpecFileError(
            f"{source}: XML {kind} declarations are not allowed in robot files"
        ) from None
    except ET.ParseError as exc:
        line, column = getattr(exc, "position", (0, 0))
        message = first_line(str(exc)).split(":")[0]
        raise SpecFileError(
            f"{source}: malformed XML at line {line}, column {column + 1}: {message}"
        ) from None
    except RecursionError:
        raise SpecFileError(f"{source}: XML nested too deeply") from None
