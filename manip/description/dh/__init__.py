"""Denavit–Hartenberg tables (REFERENCE chapter 3): :mod:`.table` (links, tables, transforms) and
:mod:`.spec` (dicts and YAML files).

Two conventions are supported:

* ``"modified"`` (Craig's): row *i* holds ``α_{i−1}, a_{i−1}, d_i, θ_i`` and the link transform is
  ``^{i−1}_i T = R_X(α_{i−1}) D_X(a_{i−1}) R_Z(θ_i) D_Z(d_i)`` (3.6).
* ``"standard"`` (Denavit–Hartenberg's, Paul's): row *i* holds ``θ_i, d_i, a_i, α_i`` and the link
  transform is ``^{i−1}_i T = R_Z(θ_i) D_Z(d_i) D_X(a_i) R_X(α_i)``.

For a revolute joint ``theta`` is the constant offset added to the joint variable, for a prismatic
joint ``d`` is: the joint variable ``q_i`` is what a URDF joint and Pinocchio see. Limits, velocity
and effort limits refer to ``q_i`` ([rad] or [m], [rad/s] or [m/s], [N·m] or [N]).

A table carries an optional base transform ``^B_0 T`` (from the robot's base frame {B} to D-H
frame {0}) and a tool transform ``^N_T T`` (from the last D-H frame {N} to the tool frame {T}), so
the tool pose is ``^B_T T = ^B_0 T  Π ^{i−1}_i T  ^N_T T``. The plain matrix product here is the
*reference* forward kinematics: the :class:`manip.Robot` model is built from the URDF, and tests
check the two against each other.
"""

from __future__ import annotations

from manip.description.dh.spec import dump_table, load_table, table_from_dict, tool_from_xyz_rpy
from manip.description.dh.table import (
    ANGLE_UNITS,
    CONVENTIONS,
    JOINT_TYPES,
    LENGTH_UNITS,
    Convention,
    DHLink,
    DHTable,
    JointType,
    modified_link_transform,
    standard_link_transform,
)

__all__ = [
    "ANGLE_UNITS",
    "CONVENTIONS",
    "JOINT_TYPES",
    "LENGTH_UNITS",
    "Convention",
    "JointType",
    "DHLink",
    "DHTable",
    "dump_table",
    "load_table",
    "modified_link_transform",
    "standard_link_transform",
    "table_from_dict",
    "tool_from_xyz_rpy",
]
