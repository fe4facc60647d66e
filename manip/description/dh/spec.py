"""D-H tables as specs: read from dicts and YAML files (untrusted input), written back as YAML.

The format is documented at :func:`table_from_dict`; :func:`load_table` reads a file through
:mod:`manip.safety` (size limit, strict YAML) and :func:`dump_table` writes text it reads back
to the same table.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from manip.description.dh.table import (
    ANGLE_UNITS,
    CONVENTIONS,
    JOINT_TYPES,
    LENGTH_UNITS,
    DHLink,
    DHTable,
)
from manip.errors import InvalidDHTable
from manip.safety import describe_path, load_yaml, quote, read_text
from manip.spatial import (
    FloatArray,
    rpy_to_matrix,
    transform,
)

_LINK_KEYS = {"joint", "alpha", "a", "d", "theta", "lower", "upper", "velocity", "effort", "name"}
_TOP_KEYS = {"name", "convention", "units", "links", "tool", "base", "description"}


def _number(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InvalidDHTable(f"{where}: expected a number, got {quote(value)}")
    value = float(value)
    if not math.isfinite(value):
        raise InvalidDHTable(f"{where}: must be finite, got {quote(value)}")
    return value


def _pose_from_dict(spec: Any, where: str, length: float, angle: float) -> FloatArray:
    if not isinstance(spec, Mapping):
        raise InvalidDHTable(f"{where}: expected a mapping with 'xyz' and/or 'rpy'")
    unknown = set(spec) - {"xyz", "rpy"}
    if unknown:
        first = quote(sorted(unknown, key=str)[0])
        raise InvalidDHTable(f"{where}: unknown field {first} (valid: xyz, rpy)")
    parts = {}
    for key in ("xyz", "rpy"):
        value = spec.get(key, [0.0, 0.0, 0.0])
        if not isinstance(value, Sequence) or isinstance(value, str) or len(value) != 3:
            raise InvalidDHTable(f"{where}.{key}: expected a list of 3 numbers")
        parts[key] = [_number(v, f"{where}.{key}[{j}]") for j, v in enumerate(value)]
    T = np.eye(4)
    T[:3, :3] = rpy_to_matrix(*(v * angle for v in parts["rpy"]))
    T[:3, 3] = [v * length for v in parts["xyz"]]
    return T


def table_from_dict(spec: Mapping[str, Any], source: str = "table") -> DHTable:
    """Build a :class:`DHTable` from the YAML mapping format.

    The format (angles in ``units.angle``, lengths in ``units.length``)::

        name: my_arm
        convention: modified          # or standard
        units: {length: m, angle: deg}  # length m|cm|mm, angle deg|rad
        links:
          - {joint: revolute,  alpha: 0,  a: 0,   d: 0,   theta: 0, lower: -170, upper: 170}
          - {joint: prismatic, alpha: 90, a: 0,   d: 0.1, theta: 0, lower: 0.0,  upper: 0.5}
          - {joint: revolute,  alpha: 0,  a: 0.3, d: 0,   theta: 90}
        tool: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}   # optional; also 'base'

    Each link may also carry ``velocity``, ``effort`` and ``name``. Missing ``alpha``, ``a``,
    ``d``, ``theta`` are not allowed (write 0): a forgotten column is a common mistake. Missing
    limits mean ±π for a revolute joint; a prismatic joint must have both.

    Args:
        spec: The parsed mapping.
        source: Where it came from, for error messages.

    Returns:
        The table.

    Raises:
        InvalidDHTable: naming the offending field.
    """
    if not isinstance(spec, Mapping):
        raise InvalidDHTable(f"{source}: expected a mapping at the top level")
    unknown = set(spec) - _TOP_KEYS
    if unknown:
        raise InvalidDHTable(
            f"{source}: unknown field {quote(sorted(unknown, key=str)[0])} "
            f"(valid: {', '.join(sorted(_TOP_KEYS))})"
        )
    for key in ("name", "convention", "links"):
        if key not in spec:
            raise InvalidDHTable(f"{source}: missing field {key!r}")
    units = spec.get("units", {"length": "m", "angle": "rad"})
    if not isinstance(units, Mapping):
        raise InvalidDHTable(f"{source}: 'units' must be a mapping like {{length: m, angle: deg}}")
    unknown = set(units) - {"length", "angle"}
    if unknown:
        raise InvalidDHTable(f"{source}: units: unknown field {quote(sorted(unknown, key=str)[0])}")
    length_unit = units.get("length", "m")
    angle_unit = units.get("angle", "rad")
    if length_unit not in LENGTH_UNITS:
        raise InvalidDHTable(
            f"{source}: units.length: unknown unit {quote(length_unit)} (valid: m, cm, mm)"
        )
    if angle_unit not in ANGLE_UNITS:
        raise InvalidDHTable(
            f"{source}: units.angle: unknown unit {quote(angle_unit)} (valid: deg, rad)"
        )
    lk, ak = LENGTH_UNITS[length_unit], ANGLE_UNITS[angle_unit]

    convention = spec["convention"]
    if convention not in CONVENTIONS:
        raise InvalidDHTable(
            f"{source}: unknown convention {quote(convention)} (valid: {', '.join(CONVENTIONS)})"
        )
    rows = spec["links"]
    if not isinstance(rows, Sequence) or isinstance(rows, str) or not rows:
        raise InvalidDHTable(f"{source}: 'links' must be a non-empty list")
    links = []
    for i, row in enumerate(rows):
        where = f"{source}: links[{i}]"
        if not isinstance(row, Mapping):
            raise InvalidDHTable(f"{where}: expected a mapping")
        unknown = set(row) - _LINK_KEYS
        if unknown:
            raise InvalidDHTable(
                f"{where}: unknown field {quote(sorted(unknown, key=str)[0])} "
                f"(valid: {', '.join(sorted(_LINK_KEYS))})"
            )
        joint = row.get("joint")
        if joint is None:
            raise InvalidDHTable(f"{where}: missing field 'joint'")
        if joint not in JOINT_TYPES:
            raise InvalidDHTable(
                f"{where}: unknown joint type {quote(joint)} (valid: {', '.join(JOINT_TYPES)})"
            )
        values: dict[str, Any] = {"joint": joint}
        for key in ("alpha", "a", "d", "theta"):
            if key not in row:
                raise InvalidDHTable(f"{where}: missing field {key!r}")
            scale = ak if key in ("alpha", "theta") else lk
            values[key] = _number(row[key], f"{where}.{key}") * scale
        q_scale = ak if joint == "revolute" else lk
        for key in ("lower", "upper", "velocity"):
            if row.get(key) is not None:
                values[key] = _number(row[key], f"{where}.{key}") * q_scale
        if row.get("effort") is not None:
            values["effort"] = _number(row["effort"], f"{where}.effort")
        if row.get("name") is not None:
            if not isinstance(row["name"], str) or not row["name"]:
                raise InvalidDHTable(f"{where}.name: expected a non-empty string")
            values["name"] = row["name"]
        try:
            links.append(DHLink(**values))
        except InvalidDHTable as exc:
            raise InvalidDHTable(f"{where}: {exc}") from None
    kwargs: dict[str, Any] = {}
    for key in ("base", "tool"):
        if spec.get(key) is not None:
            kwargs[key] = _pose_from_dict(spec[key], f"{source}: {key}", lk, ak)
    name = spec["name"]
    if not isinstance(name, str) or not name.strip():
        raise InvalidDHTable(f"{source}: name: expected a non-empty string")
    description = spec.get("description", "")
    if not isinstance(description, str):
        raise InvalidDHTable(f"{source}: description: expected a string")
    try:
        return DHTable(
            links=tuple(links),
            convention=convention,
            name=name,
            description=description,
            **kwargs,
        )
    except InvalidDHTable as exc:
        raise InvalidDHTable(f"{source}: {exc}") from None


def load_table(path: str | Path) -> DHTable:
    """Read a D-H table from a YAML file (format: :func:`table_from_dict`).

    Raises:
        SpecFileError: the file is missing, unreadable or not valid YAML (with its line).
        InvalidDHTable: the YAML is valid but the table is not.
    """
    text = read_text(path, "D-H table (YAML)", limit_name="table_bytes")
    spec = load_yaml(text, describe_path(path))
    return table_from_dict(spec, source=describe_path(path))


def dump_table(table: DHTable, angle_unit: str = "deg") -> str:
    """The table as YAML text that :func:`load_table` reads back to the same table."""
    import yaml

    return yaml.safe_dump(table.to_dict(angle_unit), sort_keys=False, default_flow_style=None)


def tool_from_xyz_rpy(xyz: ArrayLike = (0, 0, 0), rpy: ArrayLike = (0, 0, 0)) -> FloatArray:
    """A 4×4 transform from a translation [m] and X-Y-Z fixed angles [rad]."""
    return transform(rpy_to_matrix(*np.asarray(rpy, dtype=float)), xyz)
