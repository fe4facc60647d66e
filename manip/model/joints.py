"""The one joint table: every Pinocchio joint family manip supports, read in one place.

Pinocchio names its joint models by C++ type (``JointModelRX``, ``JointModelRUBZ``,
``JointModelRevoluteUnaligned``, ``JointModelFreeFlyer``, …). :func:`joint_kind` reads that name
once and returns a :class:`JointKind`: the family, the coordinate counts, the axis of a
one-degree-of-freedom joint, and which coordinates are angles or bounded by limits. Every
analysis, kernel and sampler asks this table instead of parsing ``shortname()`` itself.

Families (``nq``/``nv``):

=============  =======  ==========================================================
``revolute``   1 / 1    about X, Y, Z or any unit axis; limited
``continuous`` 2 / 1    revolute without limits, ``q = (cos θ, sin θ)``
``prismatic``  1 / 1    along X, Y, Z or any unit axis; limited
``planar``     4 / 3    ``(x, y, cos θ, sin θ)`` in the parent's xy-plane (a mobile base)
``free_flyer`` 7 / 6    ``(x, y, z, quaternion x, y, z, w)``
``spherical``  4 / 3    a quaternion
``translation`` 3 / 3   ``(x, y, z)``; limited
=============  =======  ==========================================================
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pinocchio as pin

from manip.errors import InvalidInput

#: The families, in the order of the table above.
FAMILIES = (
    "revolute",
    "continuous",
    "prismatic",
    "planar",
    "free_flyer",
    "spherical",
    "translation",
)

_AXES = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}


@dataclass(frozen=True)
class JointKind:
    """What manip knows of one joint model.

    Attributes:
        family: One of :data:`FAMILIES`.
        nq: Configuration coordinates.
        nv: Degrees of freedom.
        axis: Unit axis in the joint frame (revolute, continuous, prismatic), else ``None``.
        aligned: Whether the axis is X, Y or Z (Pinocchio's specialised joint models).
        shortname: Pinocchio's name of the joint model, e.g. ``"JointModelRZ"``.
    """

    family: str
    nq: int
    nv: int
    axis: tuple[float, float, float] | None
    aligned: bool
    shortname: str

    @property
    def one_dof(self) -> bool:
        """A revolute, continuous or prismatic joint."""
        return self.nv == 1

    @property
    def bounded(self) -> bool:
        """Whether the URDF's position limits apply (revolute, prismatic, translation)."""
        return self.family in ("revolute", "prismatic", "translation")

    @property
    def angular(self) -> tuple[bool, ...]:
        """Per degree of freedom: whether its joint value is an angle [rad] (else [m])."""
        return {
            "revolute": (True,),
            "continuous": (True,),
            "prismatic": (False,),
            "planar": (False, False, True),
            "free_flyer": (False, False, False, True, True, True),
            "spherical": (True, True, True),
            "translation": (False, False, False),
        }[self.family]

    @property
    def label(self) -> str:
        """The family as users read it (``revolute``, ``continuous``, ``prismatic``, …)."""
        return self.family


def joint_kind(joint: pin.JointModel) -> JointKind:
    """The :class:`JointKind` of a Pinocchio joint model.

    Raises:
        InvalidInput: a joint model manip does not support (composite, mimic, helical, …),
            naming it.
    """
    return _kind(joint.shortname(), _axis_of(joint))


def _axis_of(joint: pin.JointModel) -> tuple[float, float, float] | None:
    """The motion axis of a one-degree-of-freedom joint, from its motion subspace ``S``."""
    if joint.nv != 1:
        return None
    data = joint.createData()
    q = np.zeros(joint.nq)
    if joint.nq == 2:  # (cos θ, sin θ) of a continuous joint
        q[0] = 1.0
    joint.calc(data, q)
    S = np.asarray(data.S, dtype=float).reshape(6, 1)[:, 0]
    linear, angular = S[:3], S[3:]
    axis = angular if np.linalg.norm(angular) > 0.5 else linear
    return (float(axis[0]), float(axis[1]), float(axis[2]))


@lru_cache(maxsize=256)
def _kind(shortname: str, axis: tuple[float, float, float] | None) -> JointKind:
    name = shortname.removeprefix("JointModel")
    aligned = len(name) >= 2 and name[-1] in _AXES and name[:-1] in ("R", "RUB", "P")
    if name.startswith("RUB") or name == "RevoluteUnboundedUnaligned":
        family = "continuous"
    elif name in ("RX", "RY", "RZ", "RevoluteUnaligned"):
        family = "revolute"
    elif name in ("PX", "PY", "PZ", "PrismaticUnaligned"):
        family = "prismatic"
    elif name == "Planar":
        family = "planar"
    elif name == "FreeFlyer":
        family = "free_flyer"
    elif name == "Spherical":
        family = "spherical"
    elif name == "Translation":
        family = "translation"
    else:
        raise InvalidInput(
            f"joint model {name!r} is not supported (supported: {', '.join(FAMILIES)})"
        )
    nq, nv = {
        "revolute": (1, 1),
        "continuous": (2, 1),
        "prismatic": (1, 1),
        "planar": (4, 3),
        "free_flyer": (7, 6),
        "spherical": (4, 3),
        "translation": (3, 3),
    }[family]
    if aligned:
        axis = _AXES[name[-1]]
    return JointKind(family, nq, nv, axis, aligned, shortname)


def joint_kinds(model: pin.Model) -> list[JointKind]:
    """The kinds of the model's moving joints (the universe joint left out), in order."""
    return [joint_kind(joint) for joint in list(model.joints)[1:]]


__all__ = ["FAMILIES", "JointKind", "joint_kind", "joint_kinds"]
