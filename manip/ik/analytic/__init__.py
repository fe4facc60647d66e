"""Closed-form inverse kinematics derived from the D-H table (REFERENCE chapter 4, Craig ch. 4).

Which closed form applies is decided from the structure of ``robot.dh`` (converted to the
modified convention, Craig's), never from the robot's name:

* ``"pieper"``: six revolute joints whose last three axes meet in one point (Pieper 1968, Craig
  §4.6): in the modified table ``a_4 = a_5 = 0`` and ``d_5 = 0`` (rows 5 and 6), with
  ``sin α_4 ≠ 0`` and ``sin α_5 ≠ 0``. The wrist centre, the origin of frame {4}, depends only on
  θ1, θ2, θ3; its distance ``r`` and height ``z`` give θ3 (closed form when ``a_1 = 0`` or
  ``sin α_1 = 0``, else the roots of a quartic in ``u = tan((θ3 − θ0)/2)``), then θ2 and θ1;
  the wrist angles θ4, θ5, θ6 follow from ``^3_6 R = (^0_3 R)ᵀ ^0_6 R``. Up to eight solutions
  (the PUMA 560: shoulder left/right × elbow up/down × wrist flip, Craig §4.7). Covers the PUMA
  560, the ABB IRB 120 and the KUKA KR 6 R900 sixx of the catalog. ``θ0 + π`` is the one of
  eight sample angles where the equation's residual is largest, so that no root of the quartic
  goes to infinity.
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
model's forward kinematics (:data:`POSITION_TOL`, :data:`ORIENTATION_TOL`).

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

How it runs. :func:`analytic_solutions` (one target) and :func:`analytic_solutions_batch` (N
targets, for maps and studies) evaluate every branch of every target in one call of a compiled
kernel: the closed form, the wrapping into the limits, the forward kinematics of the frame's
batch FK kernel (checked against Pinocchio before first use), the check and the duplicates. The
kernel is checked against the numpy form before a robot first uses it; without a C compiler the
numpy form runs, vectorised over targets and branches (``backend="numpy"`` asks for it). The
first form, branch by branch in scalar Python with Pinocchio's FK per branch, is kept as the
reference the others are tested against (:func:`~manip.ik.analytic.reference.reference_solutions`).
Timings: ``benchmarks/README.md`` ("Closed-form IK").

Modules: :mod:`~manip.ik.analytic.structure` (which closed form applies),
:mod:`~manip.ik.analytic.plan` (a robot's numbers, packed for the kernel),
:mod:`~manip.ik.analytic.vector_pieper` and :mod:`~manip.ik.analytic.vector_planar` (the closed
forms on arrays, in branch slots), :mod:`~manip.ik.analytic.vector_roots` (their equations),
:mod:`~manip.ik.analytic.branches` (wrapping, checks, duplicates),
:mod:`~manip.ik.analytic.vector` (the numpy form), :mod:`~manip.ik.analytic.c_source` and
:mod:`~manip.ik.analytic.c_closed_form` (the C), :mod:`~manip.ik.analytic.compiled` (build,
bind, verify), :mod:`~manip.ik.analytic.solve` (:func:`analytic_solutions`),
:mod:`~manip.ik.analytic.batch` (:func:`analytic_solutions_batch`),
:mod:`~manip.ik.analytic.pieper` and :mod:`~manip.ik.analytic.planar` (the scalar closed forms),
:mod:`~manip.ik.analytic.reference` (the scalar reference) and
:mod:`~manip.ik.analytic.elementary` (D-H factors, ``a cos θ + b sin θ = c``).
"""

from __future__ import annotations

from manip.ik.analytic.batch import AnalyticBatch, analytic_solutions_batch
from manip.ik.analytic.branches import (
    DUPLICATE_TOL,
    ORIENTATION_TOL,
    POSITION_TOL,
    same_solution,
)
from manip.ik.analytic.elementary import DEGENERATE_TOL, TANGENT_TOL, solve_trig
from manip.ik.analytic.solve import BACKENDS, analytic_solutions
from manip.ik.analytic.structure import (
    ANALYTIC_KINDS,
    STRUCTURE_TOL,
    analytic_kind,
    analytic_reason,
    supports_analytic,
)

__all__ = [
    "ANALYTIC_KINDS",
    "BACKENDS",
    "DUPLICATE_TOL",
    "ORIENTATION_TOL",
    "POSITION_TOL",
    "STRUCTURE_TOL",
    "DEGENERATE_TOL",
    "TANGENT_TOL",
    "AnalyticBatch",
    "analytic_kind",
    "analytic_reason",
    "analytic_solutions",
    "analytic_solutions_batch",
    "solve_trig",
    "supports_analytic",
    "same_solution",
]
