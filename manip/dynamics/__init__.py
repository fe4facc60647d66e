"""Dynamics of a Robot: torques along trajectories, payloads, gravity maps, forward simulation.

Every number comes from Pinocchio's C++ algorithms on the Robot's model: :func:`pinocchio.rnea`
(inverse dynamics), :func:`pinocchio.aba` (forward dynamics) and
:func:`pinocchio.computeGeneralizedGravity`. The same recursive Newton–Euler algorithm as a CasADi
expression, for torque limits inside a trajectory NLP, is :meth:`manip.symbolic.SymbolicModel.rnea`
(equal to Pinocchio's to 1e-10). One module per concept:

* :mod:`~manip.dynamics.conventions` — joint values or configurations, rows, per-DOF limits and
  names (:func:`configurations`, :func:`effort_limits`);
* :mod:`~manip.dynamics.parameters` — :class:`Payload`, :func:`with_payload`,
  :func:`add_payload`, and how the generated D-H arms' link inertias compare with real arms';
* :mod:`~manip.dynamics.evaluation` — the model the numbers are computed on (payload, gravity)
  and one algorithm evaluated per sample;
* :mod:`~manip.dynamics.inverse` — :func:`inverse_dynamics`,
  ``τ = M(q) q̈ + C(q, q̇) q̇ + g(q)`` for arrays of samples;
* :mod:`~manip.dynamics.static` — :func:`gravity_torques` and :func:`payload_torques` (the
  static load of a payload at a configuration);
* :mod:`~manip.dynamics.profiles` — :func:`torque_profile`, the torques along a trajectory as a
  :class:`TorqueProfile` with peaks, RMS and ratios to the effort limits;
* :mod:`~manip.dynamics.gravity_maps` — :func:`gravity_map`, every joint's gravity torque over
  a grid of two joints, a :class:`GravityMap` (drawn by
  :func:`manip.render.figures.gravity_map_figure`);
* :mod:`~manip.dynamics.gravity_distributions` — :func:`gravity_distribution`, peaks over random
  configurations against the effort limits;
* :mod:`~manip.dynamics.forward` — :func:`forward_dynamics` and :func:`simulate` (ABA integrated
  by fixed-step RK4 or :func:`scipy.integrate.solve_ivp`).

Conventions (see :mod:`~manip.dynamics.conventions`): ``q`` as joint values, one per DOF, or as
configurations of length ``nq``; ``qd``/``qdd``/``tau`` have ``nv`` values; one sample in gives
a 1-D result, ``N`` samples an ``(N, nv)`` array. ``gravity=True`` uses the model's
(``(0, 0, −9.81)`` m/s² for a URDF), ``False`` none, a 3-vector that gravity in the base frame.
"""

from __future__ import annotations

from manip.dynamics.conventions import configurations, effort_limits
from manip.dynamics.evaluation import Gravity
from manip.dynamics.forward import METHODS, Simulation, TorqueInput, forward_dynamics, simulate
from manip.dynamics.gravity_distributions import (
    PERCENTILES,
    GravityDistribution,
    gravity_distribution,
)
from manip.dynamics.gravity_maps import GravityMap, gravity_map
from manip.dynamics.inverse import inverse_dynamics
from manip.dynamics.parameters import Payload, add_payload, with_payload
from manip.dynamics.profiles import DEFAULT_SAMPLES, TorqueProfile, torque_profile
from manip.dynamics.static import gravity_bytes, gravity_torques, payload_torques

__all__ = [
    "DEFAULT_SAMPLES",
    "Gravity",
    "GravityDistribution",
    "GravityMap",
    "METHODS",
    "PERCENTILES",
    "Payload",
    "Simulation",
    "TorqueInput",
    "TorqueProfile",
    "add_payload",
    "configurations",
    "effort_limits",
    "forward_dynamics",
    "gravity_bytes",
    "gravity_distribution",
    "gravity_map",
    "gravity_torques",
    "inverse_dynamics",
    "payload_torques",
    "simulate",
    "torque_profile",
    "with_payload",
]
