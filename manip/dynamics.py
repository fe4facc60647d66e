"""Dynamics of a Robot: torques along trajectories, payloads, gravity maps, forward simulation.

Every number comes from Pinocchio's C++ algorithms on the Robot's model: :func:`pinocchio.rnea`
(inverse dynamics), :func:`pinocchio.aba` (forward dynamics) and
:func:`pinocchio.computeGeneralizedGravity`. The same recursive Newton–Euler algorithm as a CasADi
expression, for torque limits inside a trajectory NLP, is :meth:`manip.symbolic.SymbolicModel.rnea`
(equal to Pinocchio's to 1e-10).

* :func:`inverse_dynamics` — ``τ = M(q) q̈ + C(q, q̇) q̇ + g(q)`` for arrays of samples;
  :func:`torque_profile` — the same along a trajectory (anything with ``.duration``, ``.dof`` and
  ``.sample(t)``), as a :class:`TorqueProfile` with peaks, RMS and ratios to the effort limits.
* :func:`gravity_torques`, :func:`gravity_map` (every joint's gravity torque over a grid of two
  joints, a :class:`GravityMap`), :func:`gravity_distribution` (peaks over random
  configurations against the effort limits), :func:`payload_torques` (the static load of a
  payload at a configuration).
* :class:`Payload` (mass, centre of mass and inertia in the tool frame), :func:`with_payload` (a
  new Robot whose model carries it; the mirror of that Robot carries it too) and
  :func:`add_payload` (the same on a bare model): ``model.inertias[j] += placement.act(I_payload)``
  for the frame's joint ``j``.
* :func:`forward_dynamics` and :func:`simulate` (ABA integrated by fixed-step RK4 or
  :func:`scipy.integrate.solve_ivp`) — a consistency check: the inverse-dynamics torques of a
  trajectory, applied open loop, reproduce it.

Conventions. ``q`` is given as joint values, one per DOF ([rad] / [m], what trajectories hold;
a continuous joint's angle becomes Pinocchio's ``(cos θ, sin θ)`` pair, see
:func:`configurations`), or, when ``nq ≠ nv``, as configurations of length ``nq`` (the only form
for a planar base, whose tangent ``(vx, vy, ω)`` is in its moving frame). ``qd``/``qdd``/``tau``
have ``nv`` values. A single sample in gives a 1-D result, ``N`` samples an ``(N, nv)`` array.
``gravity=True`` uses the model's (``(0, 0, −9.81)`` m/s² for a URDF), ``False`` none, a
3-vector that gravity in the base frame. Effort limits are the model's ``effortLimit`` (``inf``,
and a ratio of 0, where the robot has none: the D-H tables give them only when published).

Inertias of the generated D-H arms. :mod:`manip.description.urdf_writer` dresses a D-H table with
solid
primitives (a housing cylinder on each revolute axis, rods along the common normals and offsets
that stop at the housings, radius 3.5 % of the arm's summed lengths at the base tapering to 65 % of
it at the tool) at 2000 kg/m³, three quarters of aluminium's density. Compared with published and
identified models (joint-2/3 gravity torques [N·m]; the PUMA's from Armstrong, Khatib & Burdick's
1986 parameters, computed here, equal to Corke's Robotics Toolbox ``p560.gravload`` (31.6399, 6.0351
at ``qn``; 46.0069, 8.7722 at ``qs``); the UR5's and Panda's from example-robot-data's URDFs at the
same joint values; "ratio" is generated ÷ real):

==========================  ======================  ======================  ==========
arm, pose                   generated               published / real        ratio
==========================  ======================  ======================  ==========
PUMA 560, ``zero``          20.8, 0.5               37.5, 0.25              0.55
PUMA 560, ``qn``            18.8, 4.4               31.6, 6.04              0.59, 0.73
PUMA 560, ``qs``            26.1, 5.8               46.0, 8.77              0.57, 0.66
UR5, zero (horizontal)      55.6, 14.9              59.2, 15.7              0.94, 0.95
UR5, ``ready``              15.8, 15.8              15.9, 15.9              0.99, 0.99
Panda, ``ready``            4.4; joint 4: 16.4      4.0; joint 4: 22.0      0.74 (j4)
Panda, arm horizontal       52.8; joint 4: 16.7     55.1; joint 4: 22.3     0.96, 0.75
==========================  ======================  ======================  ==========

so gravity and torque-limit studies on the catalog arms are plausible to within ±45 %: the generated
UR5 holds itself at 37 % of its 150 N·m (the real one 39 %), the Panda at ``ready`` at 19 % of joint
4's 87 N·m (real 25 %); over random configurations the Panda's joint 2 peaks at 62 % of its limit
(real 65 %). Masses: the generated Panda's moving links weigh 18.7 kg (example-robot-data's 16.8 kg;
Franka quotes ≈ 18 kg for the arm), the UR5's 15.6 kg (example-robot-data's 17.0 kg). The
*distribution* is that of primitives: the PUMA's links 2–6 weigh 4.5, 2.3, 0.42, 0.36, 0.01 kg
against 17.4, 4.8, 0.82, 0.34, 0.09 kg measured (its upper arm's centre of mass is 0.068 m from the
shoulder, carrying the elbow motor, against 0.16 m here), so its joint-2 and joint-3 torques come
out low. Rotor inertias (``model.armature``, reflected through the gears: the PUMA's ``J_m G²`` is
0.78, 2.3, 0.58, 0.19, 0.17, 0.19 kg·m²) are not in the generated models; they dominate the wrist
joints' inertial torques (the wrist links' own inertia about their axes is ≈ 2e-4 kg·m²). Set
``robot.model.armature`` (Pinocchio's RNEA, ABA and the mirror use it) or use a URDF with
identified parameters where those numbers matter.

Measured (one core of a 2-core Xeon shared with other work, Pinocchio 4.1 from PyPI):
:func:`inverse_dynamics` of 10 000 samples takes 15–20 ms (PUMA 560 and Panda; ≈ 1.4 µs per
``pinocchio.rnea`` call plus the loop), :func:`gravity_torques` 11 ms, :func:`forward_dynamics`
31–35 ms; ``ABA(RNEA(q̈))`` returns ``q̈`` to 6.4e-13 rad/s² (|q̈| ≈ 5–15 rad/s²) on every built-in
arm and example-robot-data's Panda and UR5. A 200 × 200 :func:`gravity_map` of the PUMA takes ≈ 55
ms, a 100 000-sample :func:`gravity_distribution` ≈ 0.3 s. :func:`simulate` of the PUMA along a 2 s
sinusoid (amplitudes 0.4–0.9 rad, 1–3 rad/s, peaks of 29 N·m) from its RNEA torques sampled every 1
ms: RK4 at that step tracks it to 2.1e-10 rad (1.1e-9 rad/s) in 0.2 s; DOP853 (rtol 1e-10) to
3.5e-10 rad in 0.05 s (488 ABA calls); RK4 on the exact torques ``τ(t)`` to 1e-10 rad.
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.safety import quote, require_count, require_memory
from manip.safety.budget import format_count
from manip.spatial import FloatArray
from manip.validate import (
    choice,
    grid_shape,
    integer,
    number,
    pair,
    positive,
    real_array,
    require_json,
)

__all__ = [
    "GravityDistribution",
    "GravityMap",
    "METHODS",
    "Payload",
    "Simulation",
    "TorqueProfile",
    "add_payload",
    "configurations",
    "effort_limits",
    "forward_dynamics",
    "gravity_distribution",
    "gravity_map",
    "gravity_torques",
    "inverse_dynamics",
    "payload_torques",
    "simulate",
    "torque_profile",
    "with_payload",
]

#: Integration methods of :func:`simulate`: fixed-step ``"rk4"`` or a :func:`scipy.integrate.
#: solve_ivp` method.
METHODS = ("rk4", "RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")

#: Percentiles reported by :func:`gravity_distribution`.
PERCENTILES = (50, 90, 95, 99, 100)

#: Samples of a trajectory when :func:`torque_profile` is given neither ``times`` nor ``dt``.
DEFAULT_SAMPLES = 501

#: A gravity option: ``True`` (the model's), ``False`` (none) or a 3-vector [m/s²].
Gravity = bool | ArrayLike


# ---------------------------------------------------------------------- payloads
@dataclass(frozen=True, eq=False)
class Payload:
    """A rigid payload carried by the tool (or another frame).

    Attributes:
        mass: Mass [kg], ≥ 0.
        com: Centre of mass in the frame's axes, from the frame's origin [m].
        inertia: Rotational inertia about the centre of mass, in the frame's axes, 3×3
            [kg·m²]; zero (a point mass) when not given.
        frame: The frame it is fixed to; ``None`` for the robot's tool frame.
    """

    mass: float
    com: ArrayLike = field(default_factory=lambda: np.zeros(3))
    inertia: ArrayLike | None = None
    frame: str | None = None

    def __post_init__(self) -> None:
        try:
            mass = number(self.mass, "payload mass [kg]")
        except InvalidInput:
            raise InvalidInput(
                f"payload mass must be finite and ≥ 0 [kg], got {quote(self.mass)}"
            ) from None
        if mass < 0.0:
            raise InvalidInput(f"payload mass must be finite and ≥ 0 [kg], got {mass}")
        com = _finite_array(self.com, "payload com", (3,))
        if self.inertia is None:
            inertia = np.zeros((3, 3))
        else:
            inertia = _finite_array(self.inertia, "payload inertia", (3, 3))
            scale = max(float(np.abs(inertia).max()), 1e-300)
            if np.abs(inertia - inertia.T).max() > 1e-9 * scale:
                raise InvalidInput("payload inertia must be symmetric [kg·m²]")
            inertia = 0.5 * (inertia + inertia.T)
            eig = np.linalg.eigvalsh(inertia)
            if eig[0] < -1e-12 * scale or eig[2] > eig[0] + eig[1] + 1e-9 * scale:
                raise InvalidInput(
                    "payload inertia is not a rigid body's: its principal moments "
                    f"{np.round(eig, 12).tolist()} kg·m² must be ≥ 0 and obey the triangle "
                    "inequality"
                )
        if self.frame is not None and not isinstance(self.frame, str):
            raise InvalidInput(f"payload frame must be a frame name, got {quote(self.frame)}")
        object.__setattr__(self, "mass", mass)
        object.__setattr__(self, "com", com)
        object.__setattr__(self, "inertia", inertia)

    def spatial_inertia(self) -> pin.Inertia:
        """The payload's spatial inertia in its frame (:class:`pinocchio.Inertia`)."""
        return pin.Inertia(self.mass, np.asarray(self.com), np.asarray(self.inertia))

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return {
            "mass": self.mass,
            "com": np.asarray(self.com).tolist(),
            "inertia": np.asarray(self.inertia).tolist(),
            "frame": self.frame,
        }


def add_payload(model: pin.Model, frame: str | int, payload: Payload) -> pin.Model:
    """A copy of a Pinocchio model with a payload's inertia added to a frame's body.

    ``model.inertias[j] += frame.placement.act(payload inertia)`` for the frame's parent joint
    ``j`` (:meth:`pinocchio.Model.appendBodyToJoint`), so every algorithm of Pinocchio and the
    CasADi mirror (:func:`manip.symbolic.mirror` of the copy) sees it. ``payload.frame`` is
    ignored here: ``frame`` says where.

    Args:
        model: The model (not modified).
        frame: Frame name or index in ``model.frames``.
        payload: The payload.

    Returns:
        The new model.

    Raises:
        InvalidInput: unknown frame.
    """
    if isinstance(frame, str):
        if not model.existFrame(frame):
            raise InvalidInput(f"unknown frame {quote(frame)} for the payload")
        fid = int(model.getFrameId(frame))
    elif isinstance(frame, (int, np.integer)) and 0 <= int(frame) < len(model.frames):
        fid = int(frame)
    else:
        raise InvalidInput(f"payload frame must be a name or an index, got {quote(frame)}")
    out = pin.Model(model)
    f = out.frames[fid]
    out.appendBodyToJoint(int(f.parentJoint), payload.spatial_inertia(), f.placement)
    return out


def with_payload(robot: Robot, payload: Payload | None) -> Robot:
    """A new Robot carrying a payload (the given robot is not modified).

    The model is a copy with the payload's inertia added to the body of ``payload.frame`` (the
    tool frame by default); geometry, frames, named configurations and the D-H table are shared.
    ``urdf``/``urdf_path`` still describe the robot without it.

    Args:
        robot: The robot.
        payload: The payload; ``None`` returns ``robot`` itself.

    Raises:
        FrameNotFound: ``payload.frame`` is not a frame of the robot (the valid ones listed).
    """
    if payload is None:
        return robot
    if not isinstance(payload, Payload):
        raise InvalidInput(f"payload must be a Payload, got {type(payload).__name__}")
    fid = robot.frame_id(payload.frame)
    model = add_payload(robot.model, fid, payload)
    where = robot.model.frames[fid].name
    note = f"carrying a {payload.mass:g} kg payload at {quote(where)}"
    return dataclasses.replace(
        robot,
        model=model,
        description=f"{robot.description}; {note}" if robot.description else note,
    )


# ---------------------------------------------------------------------- inputs
def _numbers(x: Any, what: str) -> FloatArray:
    """``x`` as a real float array (complex, text and ragged input refused)."""
    try:
        return real_array(x, what, finite=False)
    except InvalidInput:
        raise InvalidInput(f"{what}: expected real numbers, got {quote(x)}") from None


def _finite_array(x: Any, what: str, shape: tuple[int, ...]) -> FloatArray:
    arr = _numbers(x, what)
    if arr.size != math.prod(shape):
        raise InvalidInput(f"{what}: expected shape {shape}, got {arr.shape}")
    arr = arr.reshape(shape)
    if not np.all(np.isfinite(arr)):
        raise InvalidInput(f"{what}: must be finite")
    return arr.copy()


def _no_chart(robot: Robot) -> str | None:
    """The first joint whose coordinates are not one value per DOF nor a (cos, sin) pair."""
    for joint, name in zip(list(robot.model.joints)[1:], robot.joint_names):
        if joint.nq != joint.nv and not (joint.nq == 2 and joint.nv == 1):
            return f"{name} ({joint.shortname().removeprefix('JointModel')})"
    return None


def configurations(robot: Robot, values: ArrayLike) -> FloatArray:
    """Configurations from joint values, vectorised (:meth:`Robot.q_from_joint_values`).

    A continuous joint's angle θ becomes its ``(cos θ, sin θ)`` pair; other joints are copied.

    Args:
        robot: The robot.
        values: Joint values, ``(nv,)`` or ``(N, nv)`` [rad] / [m].

    Returns:
        ``(nq,)`` or ``(N, nq)``.

    Raises:
        InvalidInput: wrong width, non-finite values, or a joint (e.g. planar) whose
            configuration is not made of joint values.
    """
    V = _numbers(values, "joint values")
    single = V.ndim == 1
    V = np.atleast_2d(V)
    if V.ndim != 2 or V.shape[1] != robot.nv:
        raise InvalidInput(
            f"joint values: expected {robot.nv} per sample ({', '.join(robot.joint_names)}), "
            f"got shape {np.shape(values)}"
        )
    if not np.all(np.isfinite(V)):
        raise InvalidInput("joint values must be finite")
    if robot.nq == robot.nv:
        return V[0].copy() if single else V.copy()
    bad = _no_chart(robot)
    if bad is not None:
        raise InvalidInput(
            f"joint {bad} has no one-value-per-DOF coordinates: give configurations "
            f"({robot.nq} values) instead of joint values"
        )
    Q = np.empty((V.shape[0], robot.nq))
    for joint in list(robot.model.joints)[1:]:
        iq, iv = joint.idx_q, joint.idx_v
        if joint.nq == 2 and joint.nv == 1:
            Q[:, iq], Q[:, iq + 1] = np.cos(V[:, iv]), np.sin(V[:, iv])
        else:
            Q[:, iq : iq + joint.nq] = V[:, iv : iv + joint.nv]
    return Q[0] if single else Q


def _samples(robot: Robot, q: ArrayLike, what: str = "q") -> tuple[FloatArray, bool]:
    """``(Q (N, nq), single)`` from joint values (nv per sample) or configurations (nq)."""
    arr = _numbers(q, what)
    single = arr.ndim == 1
    arr = np.atleast_2d(arr)
    if arr.ndim != 2 or arr.shape[1] not in (robot.nv, robot.nq) or arr.shape[0] == 0:
        widths = f"{robot.nv}" if robot.nq == robot.nv else f"{robot.nv} or {robot.nq}"
        raise InvalidInput(
            f"{what}: expected {widths} values per sample "
            f"({', '.join(robot.joint_names)}), got shape {np.shape(q)}"
        )
    if not np.all(np.isfinite(arr)):
        raise InvalidInput(f"{what}: must be finite")
    if arr.shape[1] == robot.nv and robot.nq != robot.nv:
        arr = configurations(robot, arr)
    return arr, single


def _rows(x: ArrayLike, n: int, width: int, what: str) -> FloatArray:
    """``x`` as ``(n, width)``: a single row is repeated."""
    arr = _numbers(x, what)
    if arr.ndim == 1 and arr.size == width:
        arr = np.broadcast_to(arr, (n, width))
    if arr.shape != (n, width):
        raise InvalidInput(f"{what}: expected shape ({width},) or ({n}, {width}), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise InvalidInput(f"{what}: must be finite")
    return np.ascontiguousarray(arr)


def _gravity_vector(gravity: Gravity) -> FloatArray | None:
    """``None`` for the model's own gravity, else the 3-vector to use [m/s²]."""
    if gravity is True:
        return None
    if gravity is False:
        return np.zeros(3)
    return _finite_array(gravity, "gravity [m/s²]", (3,))


def _model(robot: Robot, payload: Payload | None, gravity: Gravity) -> pin.Model:
    """The model the numbers are computed on: the robot's, or a copy with a payload added and/or
    another gravity."""
    model = robot.model
    if payload is not None:
        if not isinstance(payload, Payload):
            raise InvalidInput(f"payload must be a Payload, got {type(payload).__name__}")
        model = add_payload(model, robot.frame_id(payload.frame), payload)
    g = _gravity_vector(gravity)
    if g is not None:
        if model is robot.model:
            model = pin.Model(model)
        model.gravity = pin.Motion(g, np.zeros(3))
    return model


def effort_limits(robot: Robot) -> FloatArray:
    """Effort limits per DOF [N·m] / [N]; ``inf`` where the model has none (or a value ≤ 0)."""
    limits = np.array(robot.model.effortLimit, dtype=float).reshape(-1)[: robot.nv]
    return np.where(limits > 0.0, limits, np.inf)


def _value_limits(robot: Robot) -> tuple[FloatArray, FloatArray]:
    """Lower and upper joint-value limits per DOF (continuous joints: ±π)."""
    lower, upper = np.empty(robot.nv), np.empty(robot.nv)
    lo_q, hi_q = robot.lower, robot.upper
    for joint in list(robot.model.joints)[1:]:
        iq, iv = joint.idx_q, joint.idx_v
        if joint.nq == 2 and joint.nv == 1:
            lower[iv], upper[iv] = -math.pi, math.pi
        elif joint.nq == joint.nv:
            lower[iv : iv + joint.nv] = lo_q[iq : iq + joint.nq]
            upper[iv : iv + joint.nv] = hi_q[iq : iq + joint.nq]
        else:
            raise InvalidInput(f"joint {_no_chart(robot)} has no joint-value limits")
    return lower, upper


# ---------------------------------------------------------------------- inverse dynamics
def inverse_dynamics(
    robot: Robot,
    q: ArrayLike,
    qd: ArrayLike,
    qdd: ArrayLike,
    *,
    payload: Payload | None = None,
    gravity: Gravity = True,
) -> FloatArray:
    """Joint torques that produce a motion: ``τ = M(q) q̈ + C(q, q̇) q̇ + g(q)`` (RNEA).

    :func:`pinocchio.rnea` per sample (C++, ≈ 1.4 µs: 10 000 samples of the PUMA 560 or the
    Panda take 15–20 ms with the Python loop).

    Args:
        robot: The robot.
        q: Joint values ``(nv,)`` or ``(N, nv)`` [rad] / [m], or configurations ``(N, nq)``
            when ``nq ≠ nv`` (continuous joints: ``(cos θ, sin θ)``).
        qd: Joint velocities ``(nv,)`` or ``(N, nv)`` [rad/s] / [m/s] (one row is repeated).
        qdd: Joint accelerations, likewise [rad/s²] / [m/s²].
        payload: A payload at the tool (see :class:`Payload`).
        gravity: ``True`` (the model's, ``(0, 0, −9.81)`` m/s² for a URDF), ``False`` (none:
            the torques of the motion alone) or a 3-vector [m/s²] in the base frame.

    Returns:
        τ, ``(nv,)`` for a single sample, else ``(N, nv)`` [N·m] / [N].

    Raises:
        InvalidInput: wrong shapes or non-finite values.
    """
    Q, single = _samples(robot, q)
    n = Q.shape[0]
    V = _rows(qd, n, robot.nv, "qd")
    A = _rows(qdd, n, robot.nv, "qdd")
    model = _model(robot, payload, gravity)
    data = model.createData()
    tau = np.empty((n, robot.nv))
    rnea = pin.rnea
    for k in range(n):
        tau[k] = rnea(model, data, Q[k], V[k], A[k])
    return tau[0] if single else tau


def gravity_torques(
    robot: Robot, q: ArrayLike, *, payload: Payload | None = None, gravity: Gravity = True
) -> FloatArray:
    """The joint torques that hold the robot still against gravity, ``g(q)``.

    :func:`pinocchio.computeGeneralizedGravity` per sample (≈ 0.8 µs).

    Args:
        robot: The robot.
        q: Joint values or configurations, as in :func:`inverse_dynamics`.
        payload: A payload at the tool.
        gravity: ``True`` (the model's), or a 3-vector [m/s²] (``False`` gives zeros).

    Returns:
        ``(nv,)`` or ``(N, nv)`` [N·m] / [N].
    """
    Q, single = _samples(robot, q)
    model = _model(robot, payload, gravity)
    data = model.createData()
    out = np.empty((Q.shape[0], robot.nv))
    gravity_of = pin.computeGeneralizedGravity
    for k in range(Q.shape[0]):
        out[k] = gravity_of(model, data, Q[k])
    return out[0] if single else out


def payload_torques(
    robot: Robot, q: ArrayLike, payload: Payload, *, gravity: Gravity = True
) -> FloatArray:
    """The static joint torques a payload adds at a configuration (gravity only).

    ``τ = −J_cᵀ m g``, ``J_c`` the linear Jacobian of the payload's centre of mass: computed as
    the gravity torques with the payload minus those without (exact to rounding).

    Args:
        robot: The robot.
        q: Joint values or configurations, as in :func:`inverse_dynamics`.
        payload: The payload (its ``frame``, default the tool).
        gravity: As in :func:`gravity_torques`.

    Returns:
        ``(nv,)`` or ``(N, nv)`` [N·m] / [N].
    """
    if not isinstance(payload, Payload):
        raise InvalidInput(f"payload must be a Payload, got {type(payload).__name__}")
    loaded = gravity_torques(robot, q, payload=payload, gravity=gravity)
    return loaded - gravity_torques(robot, q, gravity=gravity)


# ---------------------------------------------------------------------- torque profiles
@dataclass(eq=False)
class TorqueProfile:
    """Inverse-dynamics torques along a trajectory.

    Attributes:
        robot: Robot name.
        joint_names: Names of the DOFs.
        t: Times, ``(N,)`` [s].
        q: Joint values, ``(N, nv)`` [rad] / [m].
        qd: Joint velocities, ``(N, nv)`` [rad/s] / [m/s].
        qdd: Joint accelerations, ``(N, nv)`` [rad/s²] / [m/s²].
        tau: Joint torques, ``(N, nv)`` [N·m] / [N].
        effort_limit: Effort limit per DOF, ``(nv,)`` [N·m] / [N] (``inf``: none).
        payload: The payload carried, or ``None``.
    """

    robot: str
    joint_names: tuple[str, ...]
    t: FloatArray
    q: FloatArray
    qd: FloatArray
    qdd: FloatArray
    tau: FloatArray
    effort_limit: FloatArray
    payload: Payload | None = None

    @property
    def peak(self) -> FloatArray:
        """Largest ``|τ|`` per DOF [N·m] / [N]."""
        return np.abs(self.tau).max(axis=0)

    @property
    def peak_time(self) -> FloatArray:
        """When each DOF's ``|τ|`` peaks [s]."""
        return self.t[np.abs(self.tau).argmax(axis=0)]

    @property
    def rms(self) -> FloatArray:
        """Root mean square of τ per DOF over the samples [N·m] / [N]."""
        return np.sqrt(np.mean(self.tau**2, axis=0))

    @property
    def ratio(self) -> FloatArray:
        """Peak over effort limit per DOF (0 where there is no limit)."""
        return self.peak / self.effort_limit

    @property
    def within_limits(self) -> bool:
        """Whether every DOF's peak is within its effort limit."""
        return bool(np.all(self.peak <= self.effort_limit))

    @property
    def worst_joint(self) -> int:
        """Index of the DOF with the largest ratio (the largest peak when none has a limit)."""
        if np.all(np.isinf(self.effort_limit)):
            return int(np.argmax(self.peak))
        return int(np.argmax(self.ratio))

    def to_dict(self, include_samples: bool = True) -> dict[str, Any]:
        """JSON-ready dict (``inf`` limits as ``None``)."""
        out: dict[str, Any] = {
            "robot": self.robot,
            "joint_names": list(self.joint_names),
            "samples": int(self.t.size),
            "duration": float(self.t[-1] - self.t[0]) if self.t.size else 0.0,
            "effort_limit": _json_limits(self.effort_limit),
            "peak": self.peak.tolist(),
            "peak_time": self.peak_time.tolist(),
            "rms": self.rms.tolist(),
            "ratio": self.ratio.tolist(),
            "within_limits": self.within_limits,
            "worst_joint": self.worst_joint,
            "payload": None if self.payload is None else self.payload.to_dict(),
        }
        if include_samples:
            for name in ("t", "q", "qd", "qdd", "tau"):
                out[name] = getattr(self, name).tolist()
        return out


def _json_limits(limits: FloatArray) -> list[float | None]:
    return [float(x) if math.isfinite(x) else None for x in limits]


def _trajectory_times(
    trajectory: Any, times: ArrayLike | None, dt: float | None, nv: int
) -> FloatArray:
    """The sample times of :func:`torque_profile`, checked (before ``dt``'s are made) against
    the limits in force."""
    if times is not None:
        if dt is not None:
            raise InvalidInput("give times or dt, not both")
        t = np.atleast_1d(_numbers(times, "times"))
        if t.ndim != 1 or t.size == 0 or not np.all(np.isfinite(t)):
            raise InvalidInput("times must be a non-empty 1-D array of finite times [s]")
        return t
    duration = getattr(trajectory, "duration", None)
    try:
        duration = number(duration, "trajectory duration [s]", minimum=0.0)
    except InvalidInput:
        raise InvalidInput(
            f"trajectory duration must be finite and ≥ 0 [s], got {quote(duration)}"
        ) from None
    if duration == 0.0:
        return np.zeros(1)
    if dt is None:
        return np.linspace(0.0, duration, DEFAULT_SAMPLES)
    try:
        dt = positive(dt, "dt")
    except InvalidInput:
        raise InvalidInput(f"dt must be a positive time step [s], got {quote(dt)}") from None
    _check_profile(trajectory, duration / dt + 2.0, nv)  # arange's samples and the end
    t = np.arange(0.0, duration, dt)
    if duration - t[-1] > 1e-9 * dt:
        t = np.append(t, duration)
    return t


def _profile_bytes(trajectory: Any, samples: float, nv: int) -> float:
    """Bytes of a torque profile: the trajectory's samples (its ``sample_bytes(n)`` when it
    has one, as :class:`manip.trajectory.Trajectory` does, else 8 (2 + 10 nv) per sample) and
    the torques with their rows (16 nv per sample)."""
    estimate = getattr(trajectory, "sample_bytes", None)
    sampled = float(estimate(samples)) if callable(estimate) else 8.0 * samples * (2 + 10 * nv)
    return sampled + 16.0 * samples * nv


def _check_profile(trajectory: Any, samples: float, nv: int) -> None:
    """Refuse a torque profile of ``samples`` times over the sample limit (one RNEA each) or
    the memory limit (:func:`_profile_bytes`)."""
    what = f"a torque profile of {format_count(samples)} samples"
    require_count(samples, f"samples ({what})")
    require_memory(_profile_bytes(trajectory, samples, nv), what)


def _sampled(sample: Any, name: str, n: int, nv: int) -> FloatArray:
    value = getattr(sample, name, None)
    if value is None:
        raise InvalidInput(f"trajectory.sample(t) must return an object with .{name}")
    arr = np.asarray(value, dtype=float)
    if arr.shape == (nv,) and n == 1:
        arr = arr[None, :]
    if arr.shape != (n, nv):
        raise InvalidInput(
            f"trajectory.sample(t).{name} must have shape ({n}, {nv}), got {arr.shape}"
        )
    return arr


def torque_profile(
    robot: Robot,
    trajectory: Any,
    *,
    times: ArrayLike | None = None,
    dt: float | None = None,
    payload: Payload | None = None,
    gravity: Gravity = True,
) -> TorqueProfile:
    """Inverse-dynamics torques along a joint trajectory, with peaks against the effort limits.

    The trajectory is duck-typed: it needs ``.duration`` [s], ``.dof`` and ``.sample(t)`` (an
    array of times) returning an object with ``.t``, ``.q``, ``.qd``, ``.qdd`` of shape
    ``(N, dof)`` in joint values (:class:`manip.trajectory.Trajectory` is one).

    Args:
        robot: The robot (``dof`` must equal its ``nv``).
        trajectory: The trajectory.
        times: Sample times [s]; default ``DEFAULT_SAMPLES`` (501) evenly over the duration.
        dt: Sample spacing [s] instead (the duration is always the last sample).
        payload: A payload at the tool.
        gravity: As in :func:`inverse_dynamics`.

    Returns:
        The :class:`TorqueProfile`.

    Raises:
        InvalidInput: not a trajectory, a DOF mismatch, or bad times.
        ResourceLimitExceeded: more samples than the sample limit, or their arrays (the
            trajectory's ``sample_bytes`` and 16 nv bytes per sample) over the memory limit.
    """
    for attribute in ("duration", "dof", "sample"):
        if not hasattr(trajectory, attribute):
            raise InvalidInput(
                f"trajectory must have .duration, .dof and .sample(t); "
                f"{type(trajectory).__name__} has no .{attribute}"
            )
    if int(trajectory.dof) != robot.nv:
        raise InvalidInput(
            f"the trajectory has {trajectory.dof} joints, {robot.name} has {robot.nv}"
        )
    t = _trajectory_times(trajectory, times, dt, robot.nv)
    _check_profile(trajectory, t.size, robot.nv)
    sample = trajectory.sample(t)
    n, nv = t.size, robot.nv
    q, qd, qdd = (_sampled(sample, k, n, nv) for k in ("q", "qd", "qdd"))
    t = np.asarray(getattr(sample, "t", t), dtype=float).reshape(-1)
    tau = inverse_dynamics(robot, q, qd, qdd, payload=payload, gravity=gravity)
    return TorqueProfile(
        robot=robot.name,
        joint_names=_dof_names(robot),
        t=t,
        q=q,
        qd=qd,
        qdd=qdd,
        tau=tau,
        effort_limit=effort_limits(robot),
        payload=payload,
    )


# ---------------------------------------------------------------------- gravity maps
@dataclass(eq=False)
class GravityMap:
    """Gravity torques over a grid of two joints, the others held fixed.

    Attributes:
        robot: Robot name.
        joints: The two DOF indices on the axes (0-based).
        joint_names: Their names.
        q_fixed: Joint values the other joints are held at, ``(nv,)`` [rad] / [m].
        x: Grid values of the first joint, ``(nx,)``.
        y: Grid values of the second joint, ``(ny,)``.
        torque: Signed gravity torque per DOF, ``(nv, ny, nx)`` (row k is ``y[k]``) [N·m] / [N].
        effort_limit: Effort limit per DOF [N·m] / [N] (``inf``: none).
        payload: The payload carried, or ``None``.
        dof_names: Names of all the DOFs (the first axis of ``torque``).
    """

    robot: str
    joints: tuple[int, int]
    joint_names: tuple[str, str]
    q_fixed: FloatArray
    x: FloatArray
    y: FloatArray
    torque: FloatArray
    effort_limit: FloatArray
    payload: Payload | None = None
    dof_names: tuple[str, ...] = ()

    @property
    def magnitude(self) -> FloatArray:
        """``|τ_g|`` per DOF, ``(nv, ny, nx)``."""
        return np.abs(self.torque)

    @property
    def values(self) -> dict[str, FloatArray]:
        """``|τ_g|`` maps ``(ny, nx)`` by joint name (the layout of a singularity map)."""
        return {name: np.abs(self.torque[k]) for k, name in enumerate(self.dof_names)}

    @property
    def peak(self) -> FloatArray:
        """Largest ``|τ_g|`` per DOF over the map [N·m] / [N]."""
        return self.magnitude.reshape(self.torque.shape[0], -1).max(axis=1)

    @property
    def ratio(self) -> FloatArray:
        """Peak over effort limit per DOF (0 without a limit)."""
        return self.peak / self.effort_limit

    def to_dict(self, include_values: bool = True) -> dict[str, Any]:
        """JSON-ready dict (arrays as nested lists, ``inf`` limits as ``None``).

        Raises:
            ResourceLimitExceeded: with ``include_values``, when the torque lists (≈ 152 bytes
                per number on their way to JSON) exceed the memory limit.
        """
        if include_values:
            require_json(self.torque.size, f"a {self.x.size}×{self.y.size} gravity map")
        out: dict[str, Any] = {
            "robot": self.robot,
            "joints": list(self.joints),
            "joint_names": list(self.joint_names),
            "dof_names": list(self.dof_names),
            "q_fixed": self.q_fixed.tolist(),
            "x": self.x.tolist(),
            "y": self.y.tolist(),
            "effort_limit": _json_limits(self.effort_limit),
            "peak": self.peak.tolist(),
            "ratio": self.ratio.tolist(),
            "payload": None if self.payload is None else self.payload.to_dict(),
        }
        if include_values:
            out["torque"] = self.torque.tolist()
        return out

    def save_json(self, path: str | Path) -> None:
        """Write :meth:`to_dict` as JSON."""
        Path(path).write_text(json.dumps(self.to_dict(), allow_nan=False) + "\n", encoding="utf-8")

    def save_png(self, path: str | Path, joints: list[int] | None = None) -> None:
        """Write the heat maps of :func:`manip.render.figures.gravity_map_figure` as PNG."""
        from manip.render.figures import gravity_map_figure, png_bytes

        Path(path).write_bytes(png_bytes(gravity_map_figure(self, joints)))


def _dof_names(robot: Robot) -> tuple[str, ...]:
    names = robot.joint_names
    if len(names) == robot.nv:
        return tuple(names)
    out = []
    for joint, name in zip(list(robot.model.joints)[1:], names):
        out += [name] if joint.nv == 1 else [f"{name}[{k}]" for k in range(joint.nv)]
    return tuple(out)


def _axis_range(
    robot: Robot, k: int, span: tuple[float, float] | None, limits: tuple[FloatArray, FloatArray]
) -> tuple[float, float]:
    if span is not None:
        values = _numbers(span, f"range of joint {k + 1}").reshape(-1)
        if values.size != 2:
            raise InvalidInput(f"range of joint {k + 1} must be (lower, upper), got {quote(span)}")
        lo, hi = float(values[0]), float(values[1])
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            raise InvalidInput(f"range of joint {k + 1} must be finite with lower < upper")
        return lo, hi
    lo, hi = float(limits[0][k]), float(limits[1][k])
    if robot.joint_types()[_joint_of_dof(robot, k)] in ("revolute", "continuous"):
        lo, hi = max(lo, -math.pi), min(hi, math.pi)
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise InvalidInput(f"joint {k + 1} has no finite limits: give a range")
    return lo, hi


def _joint_of_dof(robot: Robot, k: int) -> int:
    """Index (0-based, among the moving joints) of the joint that owns DOF ``k``."""
    for i, joint in enumerate(list(robot.model.joints)[1:]):
        if joint.idx_v <= k < joint.idx_v + joint.nv:
            return i
    raise InvalidInput(f"no joint owns DOF {k}")


def _dof_pair(robot: Robot, joint_x: Any, joint_y: Any) -> tuple[int, int]:
    """Two different DOF indices (0-based), or :class:`InvalidInput`."""
    try:
        i, j = (integer(v, "DOF index", minimum=0) for v in (joint_x, joint_y))
    except InvalidInput:
        raise InvalidInput(
            f"joints must be DOF indices, got {quote(joint_x)}, {quote(joint_y)}"
        ) from None
    if i == j or not (i < robot.nv and j < robot.nv):
        raise InvalidInput(
            f"joint_x and joint_y must be two different DOF indices in 0…{robot.nv - 1}, "
            f"got {quote(joint_x)}, {quote(joint_y)}"
        )
    return i, j


def gravity_bytes(robot: Robot, samples: float) -> float:
    """Bytes of gravity torques at ``samples`` configurations: the joint values, the torques,
    their copy in the result or the absolute values, and the grids or percentiles' copy
    (measured: 16 + 24 nv per map point, 8 + 24 nv per distribution sample), plus the
    configurations when ``nq ≠ nv``."""
    per = 16 + 24 * robot.nv + (8 * robot.nq if robot.nq != robot.nv else 0)
    return float(samples) * per


def _check_gravity(robot: Robot, samples: float, what: str) -> None:
    """Refuse gravity torques at ``samples`` configurations (one Pinocchio call each) over the
    sample or the memory limit."""
    require_count(samples, f"configurations ({what})")
    require_memory(gravity_bytes(robot, samples), what)


def _default_values(robot: Robot, limits: tuple[FloatArray, FloatArray]) -> FloatArray:
    return np.clip(np.zeros(robot.nv), limits[0], limits[1])


def gravity_map(
    robot: Robot,
    joint_x: int,
    joint_y: int,
    *,
    resolution: int | tuple[int, int] = 100,
    q: ArrayLike | None = None,
    ranges: tuple[tuple[float, float] | None, tuple[float, float] | None] = (None, None),
    payload: Payload | None = None,
    gravity: Gravity = True,
) -> GravityMap:
    """Gravity torques of every DOF over a grid of two joints (others held at ``q``).

    One :func:`pinocchio.computeGeneralizedGravity` per grid point (≈ 1 µs: a 200 × 200 map
    of the PUMA 560 takes ≈ 50 ms).

    Args:
        robot: The robot.
        joint_x: DOF on the x axis (0-based: 1 is θ2).
        joint_y: DOF on the y axis, another one.
        resolution: Grid points per axis (one number or ``(nx, ny)``), ≥ 2.
        q: Joint values of the other joints ``(nv,)`` (default zeros clipped into the limits).
        ranges: ``(lower, upper)`` per axis [rad] / [m]; default the joint limits, revolute ones
            clipped to [−π, π].
        payload: A payload at the tool.
        gravity: ``True`` (the model's) or a 3-vector [m/s²].

    Returns:
        The :class:`GravityMap`.

    Raises:
        InvalidInput: bad joints, resolution, ranges or ``q``.
        ResourceLimitExceeded: more grid points than the sample limit, or their arrays
            (:func:`gravity_bytes`) over the memory limit.
    """
    limits = _value_limits(robot)
    i, j = _dof_pair(robot, joint_x, joint_y)
    nx, ny = grid_shape(resolution, "resolution", minimum=2)
    _check_gravity(robot, float(nx) * ny, f"a {nx:,}×{ny:,} gravity map")
    q_fixed = (
        _default_values(robot, limits)
        if q is None
        else _finite_array(q, f"q (the {robot.nv} joint values held fixed)", (robot.nv,))
    )
    rx, ry = (None, None) if ranges is None else pair(ranges, "ranges (x range, y range)")
    (x0, x1), (y0, y1) = _axis_range(robot, i, rx, limits), _axis_range(robot, j, ry, limits)
    x, y = np.linspace(x0, x1, nx), np.linspace(y0, y1, ny)
    X, Y = np.meshgrid(x, y)
    values = np.repeat(q_fixed[None, :], nx * ny, axis=0)
    values[:, i], values[:, j] = X.ravel(), Y.ravel()
    tau = gravity_torques(robot, values, payload=payload, gravity=gravity)
    names = _dof_names(robot)
    return GravityMap(
        robot=robot.name,
        joints=(i, j),
        joint_names=(names[i], names[j]),
        q_fixed=q_fixed,
        x=x,
        y=y,
        torque=tau.T.reshape(robot.nv, ny, nx).copy(),
        effort_limit=effort_limits(robot),
        payload=payload,
        dof_names=names,
    )


@dataclass(eq=False)
class GravityDistribution:
    """Gravity torques over configurations sampled uniformly inside the joint limits.

    Attributes:
        robot: Robot name.
        dof_names: Names of the DOFs.
        samples: Number of configurations.
        seed: Seed of the sampler.
        peak: Largest ``|τ_g|`` per DOF [N·m] / [N].
        q_peak: Joint values where each DOF's peak occurs, ``(nv, nv)`` (row k for DOF k).
        percentiles: ``{p: (nv,) |τ_g| percentile}`` for p in :data:`PERCENTILES`.
        effort_limit: Effort limit per DOF (``inf``: none).
        fraction_over: Share of the samples in which ``|τ_g|`` exceeds the limit, per DOF.
        payload: The payload carried, or ``None``.
    """

    robot: str
    dof_names: tuple[str, ...]
    samples: int
    seed: int
    peak: FloatArray
    q_peak: FloatArray
    percentiles: dict[int, FloatArray]
    effort_limit: FloatArray
    fraction_over: FloatArray
    payload: Payload | None = None

    @property
    def ratio(self) -> FloatArray:
        """Peak gravity torque over effort limit per DOF (0 without a limit)."""
        return self.peak / self.effort_limit

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return {
            "robot": self.robot,
            "dof_names": list(self.dof_names),
            "samples": self.samples,
            "seed": self.seed,
            "peak": self.peak.tolist(),
            "q_peak": self.q_peak.tolist(),
            "percentiles": {str(p): v.tolist() for p, v in self.percentiles.items()},
            "effort_limit": _json_limits(self.effort_limit),
            "ratio": self.ratio.tolist(),
            "fraction_over": self.fraction_over.tolist(),
            "payload": None if self.payload is None else self.payload.to_dict(),
        }


def gravity_distribution(
    robot: Robot,
    samples: int = 10_000,
    *,
    seed: int = 0,
    payload: Payload | None = None,
    gravity: Gravity = True,
) -> GravityDistribution:
    """Gravity torques over the joint space: peaks per joint and how they compare with limits.

    Configurations are uniform inside the joint limits (continuous joints and revolute joints
    without finite limits over [−π, π]).

    Args:
        robot: The robot (prismatic joints need finite limits).
        samples: Number of configurations, ≥ 1.
        seed: Seed of :func:`numpy.random.default_rng`.
        payload: A payload at the tool.
        gravity: ``True`` (the model's) or a 3-vector [m/s²].

    Returns:
        The :class:`GravityDistribution`.

    Raises:
        InvalidInput: bad ``samples`` or ``seed``, a prismatic joint without finite limits.
        ResourceLimitExceeded: ``samples`` over the sample limit, or their arrays
            (:func:`gravity_bytes`) over the memory limit.
    """
    samples = integer(samples, "samples")
    seed = integer(seed, "seed", minimum=0)
    _check_gravity(robot, samples, f"a gravity distribution of {format_count(samples)} samples")
    lower, upper = _value_limits(robot)
    kinds = robot.joint_types()
    for k in range(robot.nv):
        if not (math.isfinite(lower[k]) and math.isfinite(upper[k])):
            if kinds[_joint_of_dof(robot, k)] in ("revolute", "continuous"):
                lower[k], upper[k] = -math.pi, math.pi
            else:
                raise InvalidInput(f"joint {k + 1} has no finite limits to sample within")
    rng = np.random.default_rng(seed)
    values = rng.uniform(lower, upper, size=(int(samples), robot.nv))
    tau = np.abs(gravity_torques(robot, values, payload=payload, gravity=gravity))
    limits = effort_limits(robot)
    best = tau.argmax(axis=0)
    return GravityDistribution(
        robot=robot.name,
        dof_names=_dof_names(robot),
        samples=int(samples),
        seed=int(seed),
        peak=tau.max(axis=0),
        q_peak=values[best],
        percentiles={p: np.percentile(tau, p, axis=0) for p in PERCENTILES},
        effort_limit=limits,
        fraction_over=np.mean(tau > limits, axis=0),
        payload=payload,
    )


# ---------------------------------------------------------------------- forward dynamics
def forward_dynamics(
    robot: Robot,
    q: ArrayLike,
    qd: ArrayLike,
    tau: ArrayLike,
    *,
    payload: Payload | None = None,
    gravity: Gravity = True,
) -> FloatArray:
    """Joint accelerations under applied torques, ``q̈ = M⁻¹ (τ − C q̇ − g)`` (ABA).

    :func:`pinocchio.aba` per sample (≈ 1.5 µs).

    Args:
        robot: The robot.
        q: Joint values or configurations, as in :func:`inverse_dynamics`.
        qd: Joint velocities [rad/s] / [m/s].
        tau: Joint torques [N·m] / [N].
        payload: A payload at the tool.
        gravity: As in :func:`inverse_dynamics`.

    Returns:
        q̈, ``(nv,)`` or ``(N, nv)`` [rad/s²] / [m/s²].
    """
    Q, single = _samples(robot, q)
    n = Q.shape[0]
    V = _rows(qd, n, robot.nv, "qd")
    T = _rows(tau, n, robot.nv, "tau")
    model = _model(robot, payload, gravity)
    data = model.createData()
    out = np.empty((n, robot.nv))
    aba = pin.aba
    for k in range(n):
        out[k] = aba(model, data, Q[k], V[k], T[k])
    return out[0] if single else out


@dataclass(eq=False)
class Simulation:
    """A forward-dynamics simulation: the motion that applied torques produce.

    Attributes:
        robot: Robot name.
        method: Integration method (:data:`METHODS`).
        t: Times, ``(N,)`` [s].
        q: Joint values, ``(N, nv)`` [rad] / [m].
        qd: Joint velocities, ``(N, nv)`` [rad/s] / [m/s].
        tau: Torques applied at ``t``, ``(N, nv)`` [N·m] / [N].
        evaluations: Number of forward-dynamics (ABA) evaluations.
    """

    robot: str
    method: str
    t: FloatArray
    q: FloatArray
    qd: FloatArray
    tau: FloatArray
    evaluations: int

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return {
            "robot": self.robot,
            "method": self.method,
            "evaluations": self.evaluations,
            **{k: getattr(self, k).tolist() for k in ("t", "q", "qd", "tau")},
        }


def _check_simulation(times: int, substeps: int, nv: int) -> None:
    """Refuse a simulation whose fixed-step evaluations (``substeps > 0``) or outputs exceed
    the limits in force."""
    what = f"a simulation with {times:,} output times"
    if substeps:
        require_count(4.0 * substeps * (times - 1), f"ABA evaluations ({what}, RK4)")
    require_memory(times * (120.0 + 40.0 * nv), what)


TorqueInput = (
    Callable[[float, FloatArray, FloatArray], ArrayLike]
    | TorqueProfile
    | tuple[ArrayLike, ArrayLike]
    | ArrayLike
)


def _torque_function(tau: Any, nv: int) -> Callable[[float, FloatArray, FloatArray], FloatArray]:
    """A function ``(t, q, qd) → τ`` from any :data:`TorqueInput`."""
    if isinstance(tau, TorqueProfile):
        return _interpolated(tau.t, tau.tau, nv)
    if callable(tau):

        def call(t: float, q: FloatArray, qd: FloatArray) -> FloatArray:
            out = np.asarray(tau(t, q, qd), dtype=float).reshape(-1)
            if out.size != nv or not np.all(np.isfinite(out)):
                raise InvalidInput(
                    f"the torque function must return {nv} finite values, got {out.tolist()} "
                    f"at t = {t:g} s"
                )
            return out

        return call
    if isinstance(tau, tuple) and len(tau) == 2:
        return _interpolated(tau[0], tau[1], nv)
    constant = _finite_array(tau, "tau (constant torques)", (nv,))
    return lambda t, q, qd: constant


def _interpolated(
    t: ArrayLike, tau: ArrayLike, nv: int
) -> Callable[[float, FloatArray, FloatArray], FloatArray]:
    from scipy.interpolate import CubicSpline

    ts = np.asarray(t, dtype=float).reshape(-1)
    T = np.asarray(tau, dtype=float)
    if T.shape != (ts.size, nv) or ts.size < 2:
        raise InvalidInput(
            f"sampled torques must be (t (N,), tau (N, {nv})) with N ≥ 2, got shapes "
            f"{ts.shape}, {T.shape}"
        )
    if not (np.all(np.isfinite(ts)) and np.all(np.isfinite(T)) and np.all(np.diff(ts) > 0)):
        raise InvalidInput("sampled torques need finite values at strictly increasing times")
    spline = CubicSpline(ts, T, axis=0)
    lo, hi = ts[0], ts[-1]
    span = hi - lo

    def call(time: float, q: FloatArray, qd: FloatArray) -> FloatArray:
        if time < lo - 1e-9 * span or time > hi + 1e-9 * span:
            raise InvalidInput(
                f"t = {time:g} s is outside the sampled torques ([{lo:g}, {hi:g}] s)"
            )
        return spline(time)

    return call


def simulate(
    robot: Robot,
    q0: ArrayLike,
    qd0: ArrayLike,
    tau: TorqueInput,
    t: ArrayLike,
    *,
    method: str = "rk4",
    substeps: int = 1,
    payload: Payload | None = None,
    gravity: Gravity = True,
    rtol: float = 1e-10,
    atol: float = 1e-12,
) -> Simulation:
    """Integrate the forward dynamics (ABA) from a state under applied torques.

    With the inverse-dynamics torques of a trajectory this reproduces the trajectory: a
    consistency check of the dynamics (and of a torque profile's sampling). Open-loop, so
    errors grow with time (see the module docs for measured tracking errors).

    Args:
        robot: The robot (joints with joint values: one per DOF or continuous).
        q0: Initial joint values ``(nv,)`` [rad] / [m].
        qd0: Initial joint velocities ``(nv,)`` [rad/s] / [m/s].
        tau: The applied torques: a function ``tau(t, q, qd)`` (joint values; feedback allowed),
            a :class:`TorqueProfile` or a ``(t_samples, tau_samples)`` pair (interpolated by a
            cubic spline), or ``nv`` constant values [N·m] / [N].
        t: Output times, strictly increasing, ``t[0]`` the initial time [s].
        method: ``"rk4"``: classical Runge–Kutta with ``substeps`` fixed steps between
            consecutive output times; or a :func:`scipy.integrate.solve_ivp` method
            (``"RK45"``, ``"DOP853"``, ``"Radau"``, …) with ``rtol``/``atol``.
        substeps: RK4 steps per output interval, ≥ 1.
        payload: A payload at the tool.
        gravity: As in :func:`inverse_dynamics`.
        rtol: Relative tolerance of the adaptive methods.
        atol: Absolute tolerance of the adaptive methods.

    Returns:
        The :class:`Simulation`.

    Raises:
        InvalidInput: bad state, torques, times or method, or an integration failure.
        ResourceLimitExceeded: the RK4 steps' ABA evaluations (``4 × substeps`` per output
            interval) over the sample limit, or the output arrays (120 + 40 nv bytes per
            output time) over the memory limit.
    """
    choice(method, "integration method", METHODS)
    try:
        substeps = integer(substeps, "substeps")
    except InvalidInput:
        raise InvalidInput(f"substeps must be a positive integer, got {quote(substeps)}") from None
    rtol, atol = positive(rtol, "rtol"), positive(atol, "atol")
    nv = robot.nv
    bad = _no_chart(robot)
    if bad is not None:
        raise InvalidInput(f"simulate integrates joint values; joint {bad} has none")
    x0 = np.concatenate(
        [_finite_array(q0, "q0 (joint values)", (nv,)), _finite_array(qd0, "qd0", (nv,))]
    )
    times = _numbers(t, "t").reshape(-1)
    if times.size < 2 or not np.all(np.isfinite(times)) or not np.all(np.diff(times) > 0):
        raise InvalidInput("t must hold at least 2 finite, strictly increasing times [s]")
    _check_simulation(times.size, substeps if method == "rk4" else 0, nv)
    torque = _torque_function(tau, nv)
    model = _model(robot, payload, gravity)
    data = model.createData()
    aba = pin.aba
    continuous = robot.nq != robot.nv
    count = 0

    def rhs(time: float, x: FloatArray) -> FloatArray:
        nonlocal count
        q, qd = x[:nv], x[nv:]
        qc = configurations(robot, q) if continuous else q
        count += 1
        return np.concatenate([qd, aba(model, data, qc, qd, torque(time, q, qd))])

    if method == "rk4":
        X = np.empty((times.size, 2 * nv))
        X[0] = x = x0
        for k in range(times.size - 1):
            h = (times[k + 1] - times[k]) / substeps
            s = times[k]
            for _ in range(substeps):
                k1 = rhs(s, x)
                k2 = rhs(s + 0.5 * h, x + 0.5 * h * k1)
                k3 = rhs(s + 0.5 * h, x + 0.5 * h * k2)
                k4 = rhs(s + h, x + h * k3)
                x = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
                s += h
            X[k + 1] = x
    else:
        from scipy.integrate import solve_ivp

        result = solve_ivp(
            rhs, (times[0], times[-1]), x0, method=method, t_eval=times, rtol=rtol, atol=atol
        )
        if not result.success:
            raise InvalidInput(f"integration with {method} failed: {result.message}")
        X = result.y.T
    q, qd = X[:, :nv].copy(), X[:, nv:].copy()
    applied = np.array([torque(ti, qi, vi) for ti, qi, vi in zip(times, q, qd)])
    return Simulation(
        robot=robot.name,
        method=method,
        t=times,
        q=q,
        qd=qd,
        tau=applied,
        evaluations=count,
    )
