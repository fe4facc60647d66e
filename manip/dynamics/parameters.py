"""Inertial parameters: payloads added to a model's links, and the generated arms' link inertias.

:class:`Payload` (mass, centre of mass and inertia in the tool frame), :func:`with_payload` (a
new Robot whose model carries it; the mirror of that Robot carries it too) and
:func:`add_payload` (the same on a bare model): ``model.inertias[j] += placement.act(I_payload)``
for the frame's joint ``j``.

Inertias of the generated D-H arms. :mod:`manip.description.urdf` dresses a D-H table with
solid primitives (a housing cylinder on each revolute axis, rods along the common normals and
offsets that stop at the housings, radius 3.5 % of the arm's summed lengths at the base tapering
to 65 % of it at the tool) at 2000 kg/m³, three quarters of aluminium's density. Compared with
published and identified models (joint-2/3 gravity torques [N·m]; the PUMA's from Armstrong,
Khatib & Burdick's 1986 parameters, computed here, equal to Corke's Robotics Toolbox
``p560.gravload`` (31.6399, 6.0351 at ``qn``; 46.0069, 8.7722 at ``qs``); the UR5's and Panda's
from example-robot-data's URDFs at the same joint values; "ratio" is generated ÷ real):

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
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.dynamics.conventions import finite_array
from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.safety import quote
from manip.validate import number

__all__ = ["Payload", "add_payload", "with_payload"]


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
        com = finite_array(self.com, "payload com", (3,))
        if self.inertia is None:
            inertia = np.zeros((3, 3))
        else:
            inertia = finite_array(self.inertia, "payload inertia", (3, 3))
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
