"""Spatial descriptions and transformations (REFERENCE chapter 2, Craig ch. 2).

Rotations are 3×3 float arrays, homogeneous transforms 4×4 float arrays, points 3-vectors or
N×3 arrays (one point per row). Names say direction: ``T_A_B`` is ``^A_B T``, the pose of frame
{B} described in frame {A}, so ``^A P = T_A_B @ [^B P, 1]`` (2.19) and
``T_A_C = T_A_B @ T_B_C`` (2.41). Angles are in radians, lengths in metres (any consistent length
unit works: nothing here depends on the unit).

Conventions chosen here (each function's docstring repeats the part it needs):

* **Angle sets** (2.63–2.76): a convention is named like Craig's, ``"X-Y-Z fixed"`` or
  ``"Z-Y-Z Euler"``; :data:`ANGLE_SET_CONVENTIONS` lists all 24. Angles are always given and
  returned **in the order of the axes in the name**: ``"X-Y-Z fixed"`` takes ``(γ, β, α)`` =
  (about X, about Y, about Z) = (roll, pitch, yaw); ``"Z-Y-X Euler"`` takes ``(α, β, γ)``. A fixed
  set is the Euler set with the axes and angles reversed:
  ``R_XYZ-fixed(γ, β, α) = R_Z(α) R_Y(β) R_X(γ) = R_ZYX-Euler(α, β, γ)`` (2.71).
  The middle angle lies in [−π/2, π/2] for sets of three different axes (Tait–Bryan) and in
  [0, π] for sets whose first and last axes agree (proper Euler); the other two lie in [−π, π].
* **Degenerate angle sets** (gimbal lock, 2.67, 2.68, 2.75, 2.76): when ``|cos β|`` (Tait–Bryan)
  or ``|sin β|`` (proper Euler) is below :data:`DEGENERACY_TOL` only the sum or difference of the
  outer angles is defined. As Craig does, the angle he calls α is set to 0: that is the first
  angle of an Euler set and the last angle of a fixed set (in both cases the rotation applied
  last about a fixed axis, leftmost in the matrix product); the other outer angle is solved for.
* **Angle–axis** (2.80, 2.82): ``θ ∈ [0, π]``; at ``θ = 0`` the axis is the conventional
  ``[0, 0, 1]``; within :data:`PI_SIGN_TOL` of ``θ = π`` (where ``K`` and ``−K`` give the same
  rotation) the axis comes from ``R + Rᵀ`` and its sign makes its largest-magnitude component
  positive.
* **Euler parameters** (2.89): ``[ε1, ε2, ε3, ε4]`` with the scalar ``ε4`` **last** (Craig's order,
  also Pinocchio's/Eigen's ``coeffs()`` order ``[x, y, z, w]``); returned with ``ε4 ≥ 0`` and, at
  ``ε4 = 0``, the same sign rule as the angle–axis axis.
* **Frame graph**: ``FrameGraph.transform("B", "G")`` is ``^B_G T`` (pose of {G} in {B}).

Pinocchio does the exponential and logarithm maps (:func:`rotation_exp`, :func:`rotation_log`) and
the quaternion conversions; everything else is the closed forms of the reference, in numpy.
"""

from __future__ import annotations

from manip.errors import TransformEquationError
from manip.spatial.angle_axis import (
    angle_axis_to_matrix,
    matrix_to_angle_axis,
    rotation_about_axis_through_point,
    rotation_exp,
    rotation_log,
)
from manip.spatial.angle_sets import (
    ANGLE_SET_CONVENTIONS,
    AngleSetConvention,
    euler_to_matrix,
    matrix_to_euler,
    matrix_to_rpy,
    parse_angle_set,
    rpy_to_matrix,
)
from manip.spatial.checks import (
    ANGLE_AXIS_ZERO_TOL,
    CAYLEY_TOL,
    DEGENERACY_TOL,
    EULER_PARAMETER_TOL,
    PI_SIGN_TOL,
    ROTATION_TOL,
    check_rotation,
    check_transform,
    is_rotation,
    is_transform,
)
from manip.spatial.frames import (
    FrameGraph,
    goal_in_tool,
    solve_transform_equation,
    tool_in_station,
    wrist_for_goal,
)
from manip.spatial.quaternions import (
    cayley_to_matrix,
    euler_parameters_to_matrix,
    from_pin_quaternion,
    matrix_to_cayley,
    matrix_to_euler_parameters,
    to_pin_quaternion,
)
from manip.spatial.transforms import (
    apply_transform,
    compose,
    invert_transform,
    pose_distance,
    rot_x,
    rot_y,
    rot_z,
    rotate_points,
    skew,
    split_transform,
    transform,
    translation,
    unskew,
)
from manip.spatial.types import FloatArray

__all__ = [
    "pose_distance",
    "ANGLE_AXIS_ZERO_TOL",
    "ANGLE_SET_CONVENTIONS",
    "CAYLEY_TOL",
    "DEGENERACY_TOL",
    "EULER_PARAMETER_TOL",
    "PI_SIGN_TOL",
    "ROTATION_TOL",
    "AngleSetConvention",
    "FloatArray",
    "FrameGraph",
    "TransformEquationError",
    "angle_axis_to_matrix",
    "apply_transform",
    "cayley_to_matrix",
    "check_rotation",
    "check_transform",
    "compose",
    "euler_parameters_to_matrix",
    "euler_to_matrix",
    "from_pin_quaternion",
    "goal_in_tool",
    "invert_transform",
    "is_rotation",
    "is_transform",
    "matrix_to_angle_axis",
    "matrix_to_cayley",
    "matrix_to_euler",
    "matrix_to_euler_parameters",
    "matrix_to_rpy",
    "parse_angle_set",
    "rot_x",
    "rot_y",
    "rot_z",
    "rotate_points",
    "rotation_about_axis_through_point",
    "rotation_exp",
    "rotation_log",
    "rpy_to_matrix",
    "skew",
    "solve_transform_equation",
    "split_transform",
    "to_pin_quaternion",
    "tool_in_station",
    "transform",
    "translation",
    "unskew",
    "wrist_for_goal",
]
