"""Craig's velocity and static-force propagation on a D-H table (REFERENCE chapter 5).

This module is a *reference implementation*: it works from the D-H table alone (the link
transforms (3.6) of :meth:`~manip.description.dh.DHTable.link_transform`), never from Pinocchio, so
that the
Jacobians and joint torques of the Pinocchio model can be checked against an independent
derivation. It favours the textbook recursions written out one link at a time over speed.

Outward velocity propagation (REFERENCE chapter 5), joint ``i+1`` revolute::

    ^{i+1}ω_{i+1} = ^{i+1}_i R ^iω_i + θ̇_{i+1} ^{i+1}Ẑ_{i+1}
    ^{i+1}v_{i+1} = ^{i+1}_i R (^i v_i + ^iω_i × ^i P_{i+1})

joint ``i+1`` prismatic::

    ^{i+1}ω_{i+1} = ^{i+1}_i R ^iω_i
    ^{i+1}v_{i+1} = ^{i+1}_i R (^i v_i + ^iω_i × ^i P_{i+1}) + ḋ_{i+1} ^{i+1}Ẑ_{i+1}

Inward static-force propagation (Craig §5.9; ``τ = J^T F`` in REFERENCE chapter 5)::

    ^i f_i = ^i_{i+1} R ^{i+1} f_{i+1}
    ^i n_i = ^i_{i+1} R ^{i+1} n_{i+1} + ^i P_{i+1} × ^i f_i
    τ_i    = ^i n_i · ^i Ẑ_i   (revolute)      τ_i = ^i f_i · ^i Ẑ_i   (prismatic)

Conventions.

* **Frames.** The recursions are those of the *modified* (Craig) convention, where joint ``i``
  moves about or along ``Z_i`` and the origin of {i} lies on that axis. A standard-convention table
  is first converted with ``table.to_convention("modified")``. The conversion is exact: same
  joints, same base {B}, same tool frame {T}, the difference being absorbed by the tool
  transform. The tool twist, the Jacobians and the joint torques are therefore the same for
  either convention, but the per-link results of a standard table are reported in the D-H
  frames {0} … {N} *of the converted modified table*, not in the standard table's own frames.
* **Velocities.** ``^i v_i`` is the linear velocity [m/s] of the origin of {i} and ``^iω_i``
  the angular velocity [rad/s] of link i, both relative to the fixed base and both expressed in
  {i}'s axes. The base does not move: ``^0v_0 = ^0ω_0 = 0``. The tool frame {T} is rigidly
  attached to {N} by ``^N_T T = table.tool``:
  ``^Tω_T = ^T_N R ^Nω_N``, ``^T v_T = ^T_N R (^N v_N + ^Nω_N × ^N P_T)``.
* **Twists and Jacobians** stack the linear part first, then the angular part, as Pinocchio does:
  ``[v; ω] = J q̇``. ``"tool"`` means expressed in {T} (Craig's ``^N J``, Pinocchio's ``LOCAL``),
  ``"base"`` means rotated into the base frame {B} (Craig's ``^0 J``, Pinocchio's
  ``LOCAL_WORLD_ALIGNED``); the linear part is always the velocity of the tool frame's origin.
* **Forces.** ``(f, n)`` at the tip is the force [N] and moment [N·m] that the arm *exerts on
  the environment* at the origin of the tool frame (Craig's ``f_{N+1}``, ``n_{N+1}``); the
  moment is taken about the tool origin. ``^i f_i`` and ``^i n_i`` are the force and moment
  exerted *on link i by link i−1* through joint i, the moment about the origin of {i}, both in
  {i}'s axes. ``τ_i`` is the torque [N·m] (revolute) or force [N] (prismatic) that actuator i must
  apply, positive about or along ``+Z_i``, to hold the arm in static equilibrium while it exerts
  ``(f, n)``; gravity and link masses are ignored. Then ``τ = J^T F`` with ``F = (f, n)`` and
  ``J`` expressed in the same frame as ``F``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from manip.description.dh import DHTable
from manip.errors import InvalidInput
from manip.spatial import FloatArray

Frame = Literal["tool", "base"]

#: Frames a tool twist, Jacobian or tip wrench can be expressed in.
FRAMES: tuple[str, ...] = ("tool", "base")

#: Label of the tool frame {T} in :class:`LinkVelocity`.
TOOL_LABEL = "T"

_Z = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True)
class LinkVelocity:
    """Velocity of one frame attached to the arm, expressed in that frame (Craig's ``^i v_i``).

    Attributes:
        frame: ``"0"`` … ``"N"`` for the D-H frames {0} … {N} (of the modified-convention
            table, see the module docstring), ``"T"`` for the tool frame {T}.
        omega: ``^iω_i``, angular velocity of the frame relative to the base, in the frame's
            axes [rad/s], shape (3,).
        v: ``^i v_i``, linear velocity of the frame's origin relative to the base, in the
            frame's axes [m/s], shape (3,).
    """

    frame: str
    omega: FloatArray
    v: FloatArray


@dataclass(frozen=True)
class JointLoads:
    """Result of the inward force recursion (Craig §5.9).

    Row ``k`` of ``forces`` and ``moments`` belongs to link ``i = k + 1`` (joint i).

    Attributes:
        forces: ``^i f_i``, force exerted on link i by link i−1, in frame {i} [N], shape (N, 3).
        moments: ``^i n_i``, moment exerted on link i by link i−1 about the origin of {i}, in
            frame {i} [N·m], shape (N, 3).
        tau: Joint torques [N·m] (revolute) or forces [N] (prismatic) that hold the tip load in
            static equilibrium, ``τ = J^T F``, shape (N,).
        joint_types: ``"revolute"`` or ``"prismatic"`` per joint (the unit of each ``tau``).
    """

    forces: FloatArray
    moments: FloatArray
    tau: FloatArray
    joint_types: tuple[str, ...]


@dataclass(frozen=True)
class _Chain:
    """The arm at one configuration, as Craig's recursions need it (modified convention).

    ``R[k]`` is ``^k_{k+1} R`` and ``P[k]`` is ``^k P_{k+1}`` (0-based ``k``, row k of the table
    joins frames {k} and {k+1}); ``R_tool``, ``P_tool`` are ``^N_T R`` and ``^N P_T``;
    ``R_base_tool`` is ``^B_T R``.
    """

    R: list[FloatArray]
    P: list[FloatArray]
    revolute: list[bool]
    R_tool: FloatArray
    P_tool: FloatArray
    R_base_tool: FloatArray


# ---------------------------------------------------------------------- input checks
def _check_table(table: object) -> DHTable:
    if not isinstance(table, DHTable):
        hint = " (for a Robot pass robot.dh)" if hasattr(table, "dh") else ""
        raise InvalidInput(f"table: expected a DHTable{hint}, got {type(table).__name__}")
    return table


def _vector(values: ArrayLike, name: str, size: int, what: str) -> FloatArray:
    try:
        out = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput(f"{name}: expected {size} numbers ({what}), got {values!r}") from None
    if out.ndim != 1 or out.size != size:
        raise InvalidInput(f"{name}: expected {size} values ({what}), got shape {out.shape}")
    if not np.all(np.isfinite(out)):
        raise InvalidInput(f"{name}: must be finite, got {out.tolist()}")
    return out


def _joint_vector(values: ArrayLike, name: str, table: DHTable) -> FloatArray:
    return _vector(values, name, table.dof, f"one per joint of {table.name}")


def _check_frame(frame: object, name: str) -> Frame:
    if frame == "tool":
        return "tool"
    if frame == "base":
        return "base"
    raise InvalidInput(f"{name}: unknown frame {frame!r} (valid: {', '.join(FRAMES)})")


def _chain(table: DHTable, q: FloatArray) -> _Chain:
    """Rotations and origins of the modified-convention link transforms at ``q``."""
    modified = table.to_convention("modified")
    R: list[FloatArray] = []
    P: list[FloatArray] = []
    R_base_tool = modified.base[:3, :3]
    for k in range(modified.dof):
        T = modified.link_transform(k, q[k])  # ^k_{k+1} T, (3.6)
        R.append(T[:3, :3])
        P.append(T[:3, 3])
        R_base_tool = R_base_tool @ T[:3, :3]
    R_base_tool = R_base_tool @ modified.tool[:3, :3]
    return _Chain(
        R=R,
        P=P,
        revolute=[link.is_revolute for link in modified.links],
        R_tool=modified.tool[:3, :3],
        P_tool=modified.tool[:3, 3],
        R_base_tool=R_base_tool,
    )


# ---------------------------------------------------------------------- velocities
def _outward(chain: _Chain, qd: FloatArray) -> list[LinkVelocity]:
    """The outward recursion: frames {0} … {N}, then {T}."""
    omega = np.zeros(3)  # ^0ω_0: the base is fixed
    v = np.zeros(3)  # ^0v_0
    out = [LinkVelocity("0", omega, v)]
    for k in range(len(chain.R)):
        R_next_prev = chain.R[k].T  # ^{i+1}_i R
        omega_next = R_next_prev @ omega
        v_next = R_next_prev @ (v + np.cross(omega, chain.P[k]))
        if chain.revolute[k]:
            omega_next = omega_next + qd[k] * _Z  # + θ̇_{i+1} ^{i+1}Ẑ_{i+1}
        else:
            v_next = v_next + qd[k] * _Z  # + ḋ_{i+1} ^{i+1}Ẑ_{i+1}
        omega, v = omega_next, v_next
        out.append(LinkVelocity(str(k + 1), omega, v))
    R_T_N = chain.R_tool.T  # ^T_N R
    out.append(LinkVelocity(TOOL_LABEL, R_T_N @ omega, R_T_N @ (v + np.cross(omega, chain.P_tool))))
    return out


def link_velocities(table: DHTable, q: ArrayLike, qd: ArrayLike) -> list[LinkVelocity]:
    """Velocities of every D-H frame and of the tool frame by outward propagation.

    Args:
        table: The arm (either convention; a standard table is converted to modified D-H).
        q: Joint variables [rad] / [m], length ``table.dof``.
        qd: Joint velocities ``θ̇_i`` [rad/s] / ``ḋ_i`` [m/s], length ``table.dof``.

    Returns:
        ``N + 2`` entries: index ``i`` (0 … N) is frame {i} (``^i v_i``, ``^iω_i``; index 0 is
        the fixed frame {0}, zero), the last is the tool frame {T}. In REFERENCE's two-link
        example (N = 2) the last entry is frame {3} at the tip.

    Raises:
        InvalidInput: ``table`` is not a DHTable; wrong length or non-finite ``q``, ``qd``.
    """
    table = _check_table(table)
    q = _joint_vector(q, "q", table)
    qd = _joint_vector(qd, "qd", table)
    return _outward(_chain(table, q), qd)


def tool_twist(
    table: DHTable, q: ArrayLike, qd: ArrayLike, frame: Frame = "tool"
) -> tuple[FloatArray, FloatArray]:
    """Linear and angular velocity of the tool frame {T} by outward propagation.

    Args:
        table: The arm (either convention).
        q: Joint variables [rad] / [m], length ``table.dof``.
        qd: Joint velocities [rad/s] / [m/s], length ``table.dof``.
        frame: ``"tool"``: ``(^T v_T, ^Tω_T)``, in {T}'s axes (Pinocchio ``LOCAL``);
            ``"base"``: the same vectors rotated into the base frame,
            ``(^B_T R ^T v_T, ^B_T R ^Tω_T)`` (Pinocchio ``LOCAL_WORLD_ALIGNED``).

    Returns:
        ``(v, ω)``: velocity of the tool origin [m/s] and angular velocity [rad/s], each (3,).

    Raises:
        InvalidInput: bad ``table``, ``q``, ``qd`` or ``frame``.
    """
    table = _check_table(table)
    frame = _check_frame(frame, "frame")
    q = _joint_vector(q, "q", table)
    qd = _joint_vector(qd, "qd", table)
    chain = _chain(table, q)
    tip = _outward(chain, qd)[-1]
    if frame == "tool":
        return tip.v, tip.omega
    return chain.R_base_tool @ tip.v, chain.R_base_tool @ tip.omega


def jacobian_by_propagation(
    table: DHTable, q: ArrayLike, expressed_in: Frame = "tool"
) -> FloatArray:
    """The tool frame's geometric Jacobian, one column per unit joint velocity.

    Column ``j`` is the tool twist of :func:`tool_twist` for ``q̇ = e_j``, as Craig builds
    ``^N J`` (and ``^0 J = diag(^0_N R, ^0_N R) ^N J``, REFERENCE "changing a Jacobian's frame").

    Args:
        table: The arm (either convention).
        q: Joint variables [rad] / [m], length ``table.dof``.
        expressed_in: ``"tool"`` (Pinocchio ``LOCAL``) or ``"base"`` (``LOCAL_WORLD_ALIGNED``).

    Returns:
        ``J``, shape (6, N): rows 0–2 linear velocity of the tool origin ([m/s] per [rad/s] or
        per [m/s]), rows 3–5 angular velocity ([rad/s] per [rad/s]; zero for a prismatic
        column), so that ``[v; ω] = J q̇``.

    Raises:
        InvalidInput: bad ``table``, ``q`` or ``expressed_in``.
    """
    table = _check_table(table)
    expressed_in = _check_frame(expressed_in, "expressed_in")
    q = _joint_vector(q, "q", table)
    chain = _chain(table, q)
    J = np.empty((6, table.dof))
    for j in range(table.dof):
        tip = _outward(chain, np.eye(table.dof)[j])[-1]
        J[:3, j], J[3:, j] = tip.v, tip.omega
    if expressed_in == "base":
        R = chain.R_base_tool
        J = np.vstack([R @ J[:3], R @ J[3:]])
    return J


# ---------------------------------------------------------------------- static forces
def propagate_forces(
    table: DHTable,
    q: ArrayLike,
    force_tip: ArrayLike,
    moment_tip: ArrayLike,
    frame: Frame = "tool",
) -> JointLoads:
    """Joint torques that hold a tip load, by Craig's inward force recursion.

    Args:
        table: The arm (either convention).
        q: Joint variables [rad] / [m], length ``table.dof``.
        force_tip: ``f``, the force the arm exerts on the environment at the tool origin [N].
        moment_tip: ``n``, the moment the arm exerts on the environment, about the tool
            origin [N·m].
        frame: Axes ``force_tip`` and ``moment_tip`` are given in: ``"tool"`` ({T}) or
            ``"base"`` ({B}); either way the load acts at the tool origin.

    Returns:
        The per-link forces and moments and the joint torques ``τ = J^T F`` (``J`` from
        :func:`jacobian_by_propagation` with ``expressed_in=frame``, ``F = (f, n)``).

    Raises:
        InvalidInput: bad ``table``, ``q``, ``force_tip``, ``moment_tip`` or ``frame``.
    """
    table = _check_table(table)
    frame = _check_frame(frame, "frame")
    q = _joint_vector(q, "q", table)
    f = _vector(force_tip, "force_tip", 3, "a 3-vector [N]")
    n = _vector(moment_tip, "moment_tip", 3, "a 3-vector [N·m]")
    chain = _chain(table, q)
    if frame == "base":  # ^T f = ^T_B R ^B f
        f, n = chain.R_base_tool.T @ f, chain.R_base_tool.T @ n
    N = table.dof
    forces = np.empty((N, 3))
    moments = np.empty((N, 3))
    tau = np.empty(N)
    # Link i's outboard neighbour is frame {i+1}, or {T} for the last link.
    outboard = [*zip(chain.R[1:], chain.P[1:]), (chain.R_tool, chain.P_tool)]
    for k in reversed(range(N)):
        R_i_next, P_i_next = outboard[k]  # ^i_{i+1} R, ^i P_{i+1}
        f = R_i_next @ f  # ^i f_i = ^i_{i+1} R ^{i+1} f_{i+1}
        n = R_i_next @ n + np.cross(P_i_next, f)  # ^i n_i = … + ^i P_{i+1} × ^i f_i
        forces[k], moments[k] = f, n
        tau[k] = n @ _Z if chain.revolute[k] else f @ _Z  # ^i n_i · ^i Ẑ_i or ^i f_i · ^i Ẑ_i
    return JointLoads(
        forces=forces,
        moments=moments,
        tau=tau,
        joint_types=tuple(link.joint for link in table.links),
    )


__all__ = [
    "FRAMES",
    "JointLoads",
    "LinkVelocity",
    "jacobian_by_propagation",
    "link_velocities",
    "propagate_forces",
    "tool_twist",
]
