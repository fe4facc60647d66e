"""Closed-form inverse kinematics derived from the D-H table (REFERENCE chapter 4, Craig ch. 4).

Which closed form applies is decided from the structure of ``robot.dh`` (converted to the
modified convention, Craig's), never from the robot's name:

* ``"pieper"``: six revolute joints whose last three axes meet in one point (Pieper 1968, Craig
  §4.6): in the modified table ``a_4 = a_5 = 0`` and ``d_5 = 0`` (rows 5 and 6), with
  ``sin α_4 ≠ 0`` and ``sin α_5 ≠ 0``. The wrist centre, the origin of frame {4}, depends only on
  θ1, θ2, θ3; its distance ``r`` and height ``z`` give θ3 (closed form when ``a_1 = 0`` or
  ``sin α_1 = 0``, else the roots of a quartic in ``u = tan(θ3/2)``), then θ2 and θ1; the wrist
  angles θ4, θ5, θ6 follow from ``^3_6 R = (^0_3 R)ᵀ ^0_6 R``. Up to eight solutions (the PUMA 560:
  shoulder left/right × elbow up/down × wrist flip, Craig §4.7). Covers the PUMA 560, the ABB
  IRB 120 and the KUKA KR 6 R900 sixx of the catalog.
* ``"stanford"``: the same with a prismatic joint 3 (RRP + spherical wrist, like the Stanford
  arm): the wrist-centre equations are polynomials in ``d_3`` (of degree 2 when ``a_1 = 0``).
* ``"planar2r"``: two parallel revolute axes (``sin α_1 = 0``): the tool point in the plane,
  elbow up and elbow down (the law of cosines). A two-joint arm controls two coordinates, so
  **only the position** of the target is solved and checked; its rotation is ignored.
* ``"planar3r"``: three parallel revolute axes: the position of frame {3} and the in-plane angle
  ``φ = θ1 + θ2 + θ3`` of the target (Craig §4.4's example), two solutions.

The target is a frame's pose in the base frame {B}: the tool frame by default, or any frame fixed
to the last moving link (``dh_frame6``, ``link6``, …). The base and tool transforms are undone
first (``^0_N T = (^B_0 T)⁻¹ ^B_T T (^N_T T)⁻¹``), joint offsets (``theta`` of revolute rows,
``d`` of a prismatic row) are subtracted at the end, and every solution is checked against the
Pinocchio model's forward kinematics (:data:`POSITION_TOL`, :data:`ORIENTATION_TOL`).

Choices at singular targets (infinitely many solutions; one is returned, documented here):

* Wrist singularity (axes 4 and 6 collinear, θ5 = 0 or 180° for an orthogonal wrist): joint 4 is
  set to 0 (clipped into its limits) and θ6 takes up the rotation about the common axis.
* Wrist centre on axis 1 (shoulder singularity) or on axis 2: joint 1 (resp. 2) is set to 0,
  clipped into its limits.

Angles are reported as the representative of ``q + 2πk`` that lies within the joint limits, the
one closest to 0 when the limits span more than 2π (the PUMA's θ6 ±266°); a solution no shift
brings into the limits has its angles wrapped into [−π, π] (and is dropped with
``within_limits=True``). Solutions closer than :data:`DUPLICATE_TOL` in every joint (modulo 2π)
are reported once.

Modules: :mod:`~manip.ik.analytic.structure` (which closed form applies),
:mod:`~manip.ik.analytic.pieper` (spherical-wrist 6R and RRP arms),
:mod:`~manip.ik.analytic.planar` (planar 2R/3R), :mod:`~manip.ik.analytic.branches` (wrapping
into the limits, duplicates), :mod:`~manip.ik.analytic.elementary` (D-H factors, ``a cos θ + b
sin θ = c``) and :mod:`~manip.ik.analytic.solve` (:func:`analytic_solutions`).
"""

from __future__ import annotations

from manip.ik.analytic.branches import DUPLICATE_TOL, same_solution
from manip.ik.analytic.elementary import DEGENERATE_TOL, TANGENT_TOL, solve_trig
from manip.ik.analytic.solve import (
    ORIENTATION_TOL,
    POSITION_TOL,
    analytic_solutions,
)
from manip.ik.analytic.structure import (
    ANALYTIC_KINDS,
    STRUCTURE_TOL,
    analytic_kind,
    analytic_reason,
    supports_analytic,
)

__all__ = [
    "ANALYTIC_KINDS",
    "DUPLICATE_TOL",
    "ORIENTATION_TOL",
    "POSITION_TOL",
    "STRUCTURE_TOL",
    "DEGENERATE_TOL",
    "TANGENT_TOL",
    "analytic_kind",
    "analytic_reason",
    "analytic_solutions",
    "solve_trig",
    "supports_analytic",
    "same_solution",
]
