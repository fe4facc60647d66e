"""D-H links and tables: the two conventions, link transforms and the reference product.

See :mod:`manip.description.dh` for the conventions; :class:`DHTable` holds the rows, the base
and tool transforms, and computes the reference forward kinematics (the plain matrix product)
that the Pinocchio model is tested against.
"""

from __future__ import annotations

import math
import unicodedata
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidDHTable
from manip.safety import quote
from manip.safety.budget import require_count
from manip.spatial import (
    FloatArray,
    matrix_to_rpy,
    rot_x,
    rot_z,
    transform,
    translation,
)

Convention = Literal["modified", "standard"]
JointType = Literal["revolute", "prismatic"]

CONVENTIONS: tuple[str, ...] = ("modified", "standard")
JOINT_TYPES: tuple[str, ...] = ("revolute", "prismatic")
LENGTH_UNITS: dict[str, float] = {"m": 1.0, "cm": 0.01, "mm": 0.001}
ANGLE_UNITS: dict[str, float] = {"rad": 1.0, "deg": math.pi / 180.0}


def _rot_x4(alpha: float) -> FloatArray:
    """``R_X(α)`` as a 4×4 screw."""
    return transform(rot_x(alpha))


def _rot_z4(theta: float) -> FloatArray:
    """``R_Z(θ)`` as a 4×4 screw."""
    return transform(rot_z(theta))


def _trans(x: float = 0.0, y: float = 0.0, z: float = 0.0) -> FloatArray:
    """``D(x, y, z)``, a pure translation."""
    return translation([x, y, z])


def modified_link_transform(alpha: float, a: float, d: float, theta: float) -> FloatArray:
    """Craig's link transform ``R_X(α_{i−1}) D_X(a_{i−1}) R_Z(θ_i) D_Z(d_i)`` in closed form (3.6).

    Args:
        alpha: α_{i−1} [rad].
        a: a_{i−1} [m].
        d: d_i [m].
        theta: θ_i [rad].

    Returns:
        ``^{i−1}_i T`` (4×4).
    """
    ct, st = math.cos(theta), math.sin(theta)
    ca, sa = math.cos(alpha), math.sin(alpha)
    return np.array(
        [
            [ct, -st, 0.0, a],
            [st * ca, ct * ca, -sa, -sa * d],
            [st * sa, ct * sa, ca, ca * d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def standard_link_transform(theta: float, d: float, a: float, alpha: float) -> FloatArray:
    """Standard D-H link transform ``R_Z(θ_i) D_Z(d_i) D_X(a_i) R_X(α_i)`` in closed form.

    Args:
        theta: θ_i [rad].
        d: d_i [m].
        a: a_i [m].
        alpha: α_i [rad].

    Returns:
        ``^{i−1}_i T`` (4×4).
    """
    ct, st = math.cos(theta), math.sin(theta)
    ca, sa = math.cos(alpha), math.sin(alpha)
    return np.array(
        [
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0.0, sa, ca, d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


@dataclass(frozen=True, init=False)
class DHLink:
    """One row of a D-H table.

    The meaning of ``alpha`` and ``a`` depends on the table's convention: in the modified
    convention they are ``α_{i−1}`` and ``a_{i−1}`` (the link *before* joint i), in the standard
    convention ``α_i`` and ``a_i`` (the link *after* joint i).

    Attributes:
        joint: ``"revolute"`` or ``"prismatic"``.
        alpha: Link twist [rad].
        a: Link length [m].
        d: Link offset [m]; for a prismatic joint the constant added to the joint variable.
        theta: Joint angle [rad]; for a revolute joint the constant added to the joint variable.
        lower: Lower limit of the joint variable [rad] or [m] (given as ``None``: ``−π`` for a
            revolute joint; a prismatic joint needs both limits).
        upper: Upper limit of the joint variable [rad] or [m] (``None``: ``π``, likewise).
        velocity: Velocity limit [rad/s] or [m/s], or ``None``.
        effort: Effort limit [N·m] or [N], or ``None``.
        name: Joint name; ``None`` lets the table name it ``joint{i}``.
    """

    joint: str
    alpha: float
    a: float
    d: float
    theta: float
    lower: float
    upper: float
    velocity: float | None
    effort: float | None
    name: str | None

    def __init__(
        self,
        joint: str = "revolute",
        alpha: float = 0.0,
        a: float = 0.0,
        d: float = 0.0,
        theta: float = 0.0,
        lower: float | None = None,
        upper: float | None = None,
        velocity: float | None = None,
        effort: float | None = None,
        name: str | None = None,
    ) -> None:
        if joint not in JOINT_TYPES:
            raise InvalidDHTable(
                f"unknown joint type {quote(joint)} (valid: {', '.join(JOINT_TYPES)})"
            )
        given = {"alpha": alpha, "a": a, "d": d, "theta": theta, "lower": lower, "upper": upper}
        given.update(velocity=velocity, effort=effort)
        numbers = {k: None if v is None else _number(k, v, joint) for k, v in given.items()}
        low, high = numbers["lower"], numbers["upper"]
        if joint == "revolute":
            low = -math.pi if low is None else low
            high = math.pi if high is None else high
        elif low is None or high is None:
            raise InvalidDHTable("a prismatic joint must have both limits 'lower' and 'upper'")
        if low > high:
            raise InvalidDHTable(f"lower limit {low:g} is above upper limit {high:g}")
        for key in ("velocity", "effort"):
            limit = numbers[key]
            if limit is not None and limit <= 0:
                raise InvalidDHTable(f"{key} limit must be positive, got {limit:g}")
        fields: dict[str, object] = {"joint": joint, **numbers, "lower": low, "upper": high}
        fields["name"] = name
        for key, field_value in fields.items():  # in the order of the fields
            object.__setattr__(self, key, field_value)

    @property
    def is_revolute(self) -> bool:
        """Whether the joint is revolute."""
        return self.joint == "revolute"

    def joint_values(self, q: float) -> tuple[float, float]:
        """``(θ_i, d_i)`` at joint variable ``q`` (the offset plus the variable)."""
        if self.is_revolute:
            return self.theta + q, self.d
        return self.theta, self.d + q


#: Largest length a table may hold [m]: beyond it a unit was almost surely forgotten, and the
#: generated geometry (volumes, inertias) would overflow.
MAX_LENGTH = 1e4
#: Characters of a table's description at most.
MAX_DESCRIPTION = 20_000
#: Characters of a robot's or joint's name at most.
MAX_NAME = 200


def _number(key: str, value: object, joint: str) -> float:
    """A link's numeric value ``key`` checked (a finite number, a length within
    :data:`MAX_LENGTH`) and as a float."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating)):
        raise InvalidDHTable(f"{key}: expected a number, got {quote(value)}")
    number = float(value)
    if not math.isfinite(number):
        raise InvalidDHTable(f"{key}: must be finite, got {quote(value)}")
    is_length = key in ("a", "d") or (
        key in ("lower", "upper", "velocity") and joint == "prismatic"
    )
    if is_length and abs(number) > MAX_LENGTH:
        raise InvalidDHTable(
            f"{key}: {value:g} m is beyond ±{MAX_LENGTH:g} m (a length in other units? "
            "set units.length)"
        )
    return number


def _check_name(text: str, what: str) -> None:
    """A name that stays one line in every message and one token in every file."""
    if len(text) > MAX_NAME:
        raise InvalidDHTable(f"{what}: {len(text):,} characters, more than {MAX_NAME} allowed")
    if any(unicodedata.category(ch).startswith("C") for ch in text):
        raise InvalidDHTable(f"{what} {quote(text)}: control characters are not allowed")


def _pose(T: ArrayLike | None) -> FloatArray:
    if T is None:
        return np.eye(4)
    T = np.asarray(T, dtype=float)
    if T.shape != (4, 4) or not np.all(np.isfinite(T)):
        raise InvalidDHTable("base/tool transform must be a finite 4×4 matrix")
    if np.any(np.abs(T[:3, 3]) > MAX_LENGTH):
        raise InvalidDHTable(f"base/tool transform: translation beyond ±{MAX_LENGTH:g} m")
    if not np.allclose(T[3], (0.0, 0.0, 0.0, 1.0)) or not np.allclose(
        T[:3, :3] @ T[:3, :3].T, np.eye(3), atol=1e-9
    ):
        raise InvalidDHTable(
            "base/tool transform must be a rigid transform (rotation + translation)"
        )
    return T.copy()


@dataclass(frozen=True)
class DHTable:
    """A serial arm described by D-H parameters.

    Attributes:
        links: The rows, joint 1 first.
        convention: ``"modified"`` (Craig) or ``"standard"``.
        name: The arm's name (used for the URDF robot and its links).
        base: ``^B_0 T``, D-H frame {0} in the robot's base frame (4×4).
        tool: ``^N_T T``, the tool frame in the last D-H frame (4×4).
        description: Free text: where the numbers come from, units of the source.
    """

    links: tuple[DHLink, ...]
    convention: str = "modified"
    name: str = "arm"
    base: FloatArray = field(default_factory=lambda: np.eye(4))
    tool: FloatArray = field(default_factory=lambda: np.eye(4))
    description: str = ""

    def __post_init__(self) -> None:
        if self.convention not in CONVENTIONS:
            raise InvalidDHTable(
                f"unknown convention {quote(self.convention)} (valid: {', '.join(CONVENTIONS)})"
            )
        links = tuple(self.links)
        if not links:
            raise InvalidDHTable("a D-H table needs at least one link")
        require_count(len(links), "links in the D-H table", "joints")
        for i, link in enumerate(links):
            if not isinstance(link, DHLink):
                raise InvalidDHTable(f"links[{i}] is not a DHLink")
        names = self.joint_names_of(links)
        if len(set(names)) != len(names):
            duplicated = next(n for n in names if names.count(n) > 1)
            raise InvalidDHTable(f"joint names must be unique, {quote(duplicated)} is repeated")
        if not self.name or not isinstance(self.name, str):
            raise InvalidDHTable("name must be a non-empty string")
        for what, text in (("name", self.name), *(("joint name", n) for n in names)):
            _check_name(text, what)
        if not isinstance(self.description, str):
            raise InvalidDHTable("description must be a string")
        if len(self.description) > MAX_DESCRIPTION:
            raise InvalidDHTable(
                f"description: {len(self.description):,} characters, more than the "
                f"{MAX_DESCRIPTION:,} allowed"
            )
        object.__setattr__(self, "links", links)
        object.__setattr__(self, "base", _pose(self.base))
        object.__setattr__(self, "tool", _pose(self.tool))

    @staticmethod
    def joint_names_of(links: Sequence[DHLink]) -> list[str]:
        return [link.name or f"joint{i + 1}" for i, link in enumerate(links)]

    # ------------------------------------------------------------------ basic properties
    @property
    def dof(self) -> int:
        """Number of joints."""
        return len(self.links)

    @property
    def joint_names(self) -> list[str]:
        """Joint names, ``joint{i}`` where a row has none."""
        return self.joint_names_of(self.links)

    @property
    def lower(self) -> FloatArray:
        """Lower joint limits [rad] or [m]."""
        return np.array([link.lower for link in self.links])

    @property
    def upper(self) -> FloatArray:
        """Upper joint limits [rad] or [m]."""
        return np.array([link.upper for link in self.links])

    # ------------------------------------------------------------------ kinematics
    def link_transform(self, i: int, q_i: float) -> FloatArray:
        """``^{i−1}_i T`` of row ``i`` (0-based) at joint variable ``q_i``."""
        link = self.links[i]
        theta, d = link.joint_values(q_i)
        if self.convention == "modified":
            return modified_link_transform(link.alpha, link.a, d, theta)
        return standard_link_transform(theta, d, link.a, link.alpha)

    def _check_q(self, q: ArrayLike) -> FloatArray:
        q = np.asarray(q, dtype=float).reshape(-1)
        if q.shape != (self.dof,):
            raise InvalidDHTable(f"expected {self.dof} joint values, got {q.size}")
        if not np.all(np.isfinite(q)):
            raise InvalidDHTable("joint values must be finite")
        return q

    def frames(self, q: ArrayLike) -> list[FloatArray]:
        """Reference poses of D-H frames {0} … {N} in the base frame {B} (plain matrix product).

        Args:
            q: Joint variables [rad] / [m], length ``dof``.

        Returns:
            ``[^B_0 T, ^B_1 T, …, ^B_N T]``.
        """
        q = self._check_q(q)
        poses = [self.base.copy()]
        for i in range(self.dof):
            poses.append(poses[-1] @ self.link_transform(i, q[i]))
        return poses

    def fk(self, q: ArrayLike) -> FloatArray:
        """Reference tool pose ``^B_T T`` (3.6 multiplied out, then the tool transform).

        Args:
            q: Joint variables [rad] / [m], length ``dof``.

        Returns:
            The 4×4 pose of the tool frame in the base frame.
        """
        return self.frames(q)[-1] @ self.tool

    # ------------------------------------------------------------------ conversion
    def to_convention(self, convention: str) -> DHTable:
        """The same arm in the other convention: the tool pose is equal for every q.

        Modified → standard: standard row *i* takes ``θ_i, d_i`` of modified row *i* and
        ``a_i, α_i`` of modified row *i+1* (the last row gets 0, 0); the first row's
        ``R_X(α_0) D_X(a_0)`` moves into the base transform. Standard → modified: modified row *i*
        takes ``α_{i−1}, a_{i−1}`` of standard row *i−1* (the first gets 0, 0); the last row's
        ``D_X(a_N) R_X(α_N)`` moves into the tool transform. Both follow from
        ``R_X D_X = D_X R_X`` and regrouping the product.

        Args:
            convention: ``"modified"`` or ``"standard"``.

        Returns:
            A new table (``self`` if it already has that convention). Intermediate D-H frames of
            the two tables differ; base, joints and tool do not.
        """
        if convention not in CONVENTIONS:
            raise InvalidDHTable(
                f"unknown convention {quote(convention)} (valid: {', '.join(CONVENTIONS)})"
            )
        if convention == self.convention:
            return self
        links = self.links
        n = len(links)
        if self.convention == "modified":
            new_links = tuple(
                replace(
                    links[i],
                    a=links[i + 1].a if i + 1 < n else 0.0,
                    alpha=links[i + 1].alpha if i + 1 < n else 0.0,
                )
                for i in range(n)
            )
            base = self.base @ _rot_x4(links[0].alpha) @ _trans(x=links[0].a)
            return replace(self, links=new_links, convention="standard", base=base)
        new_links = tuple(
            replace(
                links[i],
                a=links[i - 1].a if i > 0 else 0.0,
                alpha=links[i - 1].alpha if i > 0 else 0.0,
            )
            for i in range(n)
        )
        tool = _trans(x=links[-1].a) @ _rot_x4(links[-1].alpha) @ self.tool
        return replace(self, links=new_links, convention="modified", tool=tool)

    # ------------------------------------------------------------------ joint placements
    def joint_placements(self) -> tuple[list[FloatArray], FloatArray]:
        """The table as a chain of fixed placements and joint motions about local Z.

        Every link transform factors as ``P_i M_i(q_i) Q_i`` with ``M_i`` a rotation about or
        translation along Z: modified ``P_i = R_X(α_{i−1}) D_X(a_{i−1}) D_Z(d_i) R_Z(θ_i)`` (offsets
        only), ``Q_i = I``; standard ``P_i = R_Z(θ_i) D_Z(d_i)``, ``Q_i = D_X(a_i) R_X(α_i)``.
        A URDF joint i then has origin ``Q_{i−1} P_i`` (``^B_0 T P_1`` for the first) and the
        tool sits at ``Q_N ^N_T T`` from the last moving link.

        Returns:
            ``(origins, tool_origin)``: the N joint origins, each in its parent link's frame, and
            the tool transform from the last moving link.
        """
        origins: list[FloatArray] = []
        carry = self.base
        for link in self.links:
            if self.convention == "modified":
                P = _rot_x4(link.alpha) @ _trans(x=link.a) @ _trans(z=link.d) @ _rot_z4(link.theta)
                Q = np.eye(4)
            else:
                P = _rot_z4(link.theta) @ _trans(z=link.d)
                Q = _trans(x=link.a) @ _rot_x4(link.alpha)
            origins.append(carry @ P)
            carry = Q
        return origins, carry @ self.tool

    def dh_frame_offsets(self) -> list[FloatArray]:
        """Pose of D-H frame {i} in the frame of moving link i (i = 1 … N).

        Identity in the modified convention (link frame = D-H frame); ``Q_i`` in the standard one.
        """
        if self.convention == "modified":
            return [np.eye(4) for _ in self.links]
        return [_trans(x=link.a) @ _rot_x4(link.alpha) for link in self.links]

    # ------------------------------------------------------------------ printing
    def format(self, angle_unit: str = "deg") -> str:
        """The table in its convention's own notation (Craig's columns for modified D-H).

        Args:
            angle_unit: ``"deg"`` or ``"rad"`` for the printed angles.

        Returns:
            A multi-line string: one header row and one row per joint; the joint variable is
            shown as ``θ1``/``d2`` plus its offset.
        """
        if angle_unit not in ANGLE_UNITS:
            raise InvalidDHTable(f"unknown angle unit {quote(angle_unit)} (valid: deg, rad)")
        k = 1.0 / ANGLE_UNITS[angle_unit]
        au = "°" if angle_unit == "deg" else " rad"

        def ang(x: float) -> str:
            return f"{x * k:.6g}{au}"

        def var(symbol: str, i: int, offset: float, unit: str) -> str:
            if offset == 0.0:
                return f"{symbol}{i}"
            sign = "+" if offset > 0 else "−"
            shown = abs(offset) * (k if unit == "ang" else 1.0)
            suffix = au if unit == "ang" else " m"
            return f"{symbol}{i} {sign} {shown:.6g}{suffix}"

        rows = []
        for i, link in enumerate(self.links, start=1):
            if link.is_revolute:
                theta = var("θ", i, link.theta, "ang")
                d = f"{link.d:.6g} m"
            else:
                theta = ang(link.theta)
                d = var("d", i, link.d, "len")
            if self.convention == "modified":
                rows.append([str(i), ang(link.alpha), f"{link.a:.6g} m", d, theta])
            else:
                rows.append([str(i), theta, d, f"{link.a:.6g} m", ang(link.alpha)])
        if self.convention == "modified":
            header = ["i", "α_{i−1}", "a_{i−1}", "d_i", "θ_i"]
        else:
            header = ["i", "θ_i", "d_i", "a_i", "α_i"]
        widths = [max(len(r[c]) for r in [header, *rows]) for c in range(len(header))]
        lines = ["  ".join(cell.rjust(w) for cell, w in zip(r, widths)) for r in [header, *rows]]
        lines.insert(1, "  ".join("-" * w for w in widths))
        return "\n".join(lines)

    def __str__(self) -> str:
        return f"{self.name} ({self.convention} D-H)\n{self.format()}"

    # ------------------------------------------------------------------ dict / YAML
    def to_dict(self, angle_unit: str = "deg") -> dict[str, Any]:
        """The table as the YAML mapping read by :func:`table_from_dict` (lengths in metres)."""
        k = 1.0 / ANGLE_UNITS[angle_unit]
        links = []
        for link in self.links:
            row: dict[str, Any] = {
                "joint": link.joint,
                "alpha": link.alpha * k,
                "a": link.a,
                "d": link.d,
                "theta": link.theta * k,
            }
            scale = k if link.is_revolute else 1.0
            row["lower"] = link.lower * scale
            row["upper"] = link.upper * scale
            if link.velocity is not None:
                row["velocity"] = link.velocity * scale
            if link.effort is not None:
                row["effort"] = link.effort
            if link.name is not None:
                row["name"] = link.name
            links.append(row)
        out: dict[str, Any] = {
            "name": self.name,
            "convention": self.convention,
            "units": {"length": "m", "angle": angle_unit},
            "links": links,
        }
        for key, T in (("base", self.base), ("tool", self.tool)):
            if not np.allclose(T, np.eye(4)):
                out[key] = {
                    "xyz": [float(v) for v in T[:3, 3]],
                    "rpy": [float(v) * k for v in matrix_to_rpy(T[:3, :3])],
                }
        if self.description:
            out["description"] = self.description
        return out
