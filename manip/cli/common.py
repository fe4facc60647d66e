"""What every ``manip`` command shares: the parser, robot loading, joint values, outputs.

Domain rules live in the library; this module only turns command-line words into the
library's arguments and the library's results into text. Every error a user can cause is a
:class:`~manip.errors.ManipError`, printed by :mod:`manip.cli.app` as one line with exit status 2.
"""

from __future__ import annotations

import argparse
import json
import math
import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

from manip.errors import InvalidInput
from manip.safety import check_output_dir, check_output_file, quote


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line, like every other manip error.

    Negative numbers in scientific notation (``-1.5e-3``) are values, not options.
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")

    def error(self, message: str) -> NoReturn:
        message = message.replace("\n", " ")
        if len(message) > 300:
            message = message[:299] + "…"
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def to_json(obj: Any) -> str:
    """Indented standard JSON (no NaN or infinity literals)."""
    return json.dumps(obj, indent=2, allow_nan=False)


def floats(values: Any) -> list:
    """A numpy array as nested lists of floats."""
    return np.asarray(values, dtype=float).tolist()


def finite_or_none(value: float) -> float | None:
    """``value`` as a float, or ``None`` when it is infinite (JSON has no infinity)."""
    return float(value) if math.isfinite(value) else None


# ---------------------------------------------------------------------- robots
def add_robot_argument(p: argparse.ArgumentParser) -> None:
    """The ROBOT positional argument and ``--mesh-root``."""
    p.add_argument("robot", metavar="ROBOT")
    p.add_argument(
        "--mesh-root",
        action="append",
        default=[],
        metavar="DIR",
        help="also read a URDF's meshes from DIR (default: only the URDF's own folder)",
    )


def load_robot(args: argparse.Namespace, tool_frame: str | None = None):
    """The Robot named by ``args.robot`` (the only place the CLI turns a string into a Robot)."""
    from manip.model.load import load

    return load(args.robot, tool_frame=tool_frame, mesh_roots=getattr(args, "mesh_root", None))


def add_resource_options(p: argparse.ArgumentParser) -> None:
    """``--max-memory`` and ``--max-samples``: the limits that guard against huge requests."""
    from manip.safety.budget import DEFAULT_MEMORY, DEFAULT_SAMPLES, format_bytes

    p.add_argument(
        "--max-memory",
        metavar="SIZE",
        help="refuse requests estimated to need more memory "
        f"(default {format_bytes(DEFAULT_MEMORY)}; e.g. 16G)",
    )
    p.add_argument(
        "--max-samples",
        type=float,
        metavar="N",
        help="refuse requests of more evaluations (samples, grid points; "
        f"default {DEFAULT_SAMPLES:.0e})",
    )


# ---------------------------------------------------------------------- joint values
def parse_q(robot, tokens: Sequence[str], deg: bool, option: str = "--q") -> np.ndarray:
    """A configuration from the command line: numbers (one per joint) or a configuration name.

    Args:
        robot: The robot.
        tokens: The words given to ``option``.
        deg: Whether revolute values are in degrees.
        option: The option's name, for messages.

    Raises:
        InvalidInput: not numbers, not finite, the wrong count, ``--deg`` with a name.
    """
    if len(tokens) == 1 and tokens[0] in robot.configurations:
        if deg:
            raise InvalidInput(f"{option}: --deg applies to numeric joint values, not a name")
        return robot.configuration(tokens[0])
    values = []
    for token in tokens:
        try:
            value = float(token)
        except ValueError:
            names = ", ".join(robot.configurations)
            raise InvalidInput(
                f"{option}: {quote(token)} is not a number (give {robot.nv} joint values or one "
                f"of: {names})"
            ) from None
        if not math.isfinite(value):
            raise InvalidInput(f"{option}: joint values must be finite, got {quote(token)}")
        values.append(value)
    values_arr = np.array(values)
    if values_arr.size != robot.nv:
        raise InvalidInput(
            f"{option}: {robot.name} has {robot.nv} joints ({', '.join(robot.joint_names)}), "
            f"got {values_arr.size} values"
        )
    if deg:
        for i, kind in enumerate(robot.joint_types()):
            if kind in ("revolute", "continuous"):
                values_arr[i] = math.radians(values_arr[i])
    return robot.q_from_joint_values(values_arr)


def joint_values(robot, tokens: Sequence[str], deg: bool, option: str) -> np.ndarray:
    """One value per joint from the command line (numbers or a configuration name; ``deg``
    applies to numbers only, so that ``--from zero --to 10 20 … --deg`` works)."""
    if len(tokens) == 1 and tokens[0] in robot.configurations:
        deg = False
    return robot.joint_values(parse_q(robot, tokens, deg, option))


def per_joint(robot, values: Sequence[float] | None, deg: bool, option: str) -> np.ndarray | None:
    """A limit given once for every joint or once per joint; degrees → radians with --deg."""
    if values is None:
        return None
    arr = np.array(values, dtype=float)
    if arr.size == 1:
        arr = np.full(robot.nv, arr[0])
    if arr.size != robot.nv:
        raise InvalidInput(
            f"{option}: give one value or {robot.nv} (one per joint), got {arr.size}"
        )
    if not np.all(np.isfinite(arr)) or np.any(arr <= 0):
        raise InvalidInput(f"{option}: values must be positive and finite")
    if deg:
        for i, kind in enumerate(robot.joint_types()):
            if kind in ("revolute", "continuous"):
                arr[i] = math.radians(arr[i])
    return arr


def pose_matrix(values: Sequence[float], deg: bool, option: str) -> np.ndarray:
    """A 4×4 pose from ``X Y Z ROLL PITCH YAW`` [m, rad or deg]."""
    from manip.spatial import rpy_to_matrix, transform

    x, y, z, roll, pitch, yaw = values
    if not all(math.isfinite(v) for v in (x, y, z, roll, pitch, yaw)):
        raise InvalidInput(f"{option}: values must be finite")
    if deg:
        roll, pitch, yaw = (math.radians(v) for v in (roll, pitch, yaw))
    return transform(rpy_to_matrix(roll, pitch, yaw), [x, y, z])


def q_text(robot, q: np.ndarray) -> str:
    """Joint values for a person: degrees for revolute joints, metres for prismatic ones."""
    parts = []
    for value, kind in zip(robot.joint_values(q), robot.joint_types()):
        parts.append(f"{value:.4f} m" if kind == "prismatic" else f"{math.degrees(value):.3f}")
    return ", ".join(parts)


def add_q(p: argparse.ArgumentParser) -> None:
    """A required ``--q`` and ``--deg``."""
    p.add_argument(
        "--q",
        nargs="+",
        required=True,
        metavar="Q",
        help="joint values [rad, m] (one per joint) or a configuration name (e.g. zero, ready)",
    )
    p.add_argument("--deg", action="store_true", help="revolute joint values are in degrees")


# ---------------------------------------------------------------------- outputs
def output_file(path: str, force: bool, suffixes: Sequence[str] | None = None) -> Path:
    """The ``-o`` file, checked before any work (suffix, existing file, folder)."""
    out = Path(path)
    if suffixes is not None and out.suffix.lower() not in suffixes:
        choices = ", ".join(suffixes[:-1]) + f" or {suffixes[-1]}" if len(suffixes) > 1 else ""
        raise InvalidInput(
            f"-o {quote(out.name)}: the output must end in {choices or suffixes[0]}"
        )
    return check_output_file(out, force=force)


def output_dir(path: str, force: bool) -> Path:
    """The ``-o`` folder, checked before any work."""
    return check_output_dir(Path(path), force=force)
