"""Jacobian reference frames by name: the one check of a ``reference`` argument.

The names are :data:`manip.codegen.trace.JACOBIAN_REFERENCES` (Pinocchio's in brackets):
``"aligned"`` (LOCAL_WORLD_ALIGNED), ``"world"`` (WORLD) and ``"local"`` (LOCAL). Batch
Jacobians (:mod:`manip.kinematics.batch`) and the CasADi mirror (:mod:`manip.symbolic`) take
either a name or a :class:`pinocchio.ReferenceFrame` and check it here.
"""

from __future__ import annotations

from typing import Any

import pinocchio as pin

from manip.codegen.trace import JACOBIAN_REFERENCES
from manip.errors import InvalidInput

__all__ = ["PIN_REFERENCES", "check_reference"]

#: Pinocchio's reference frames and their names here.
PIN_REFERENCES: dict[pin.ReferenceFrame, str] = {
    pin.ReferenceFrame.LOCAL_WORLD_ALIGNED: "aligned",
    pin.ReferenceFrame.WORLD: "world",
    pin.ReferenceFrame.LOCAL: "local",
}


def check_reference(reference: Any) -> str:
    """The name of a Jacobian reference frame.

    Args:
        reference: ``"aligned"``, ``"world"`` or ``"local"``, or a
            :class:`pinocchio.ReferenceFrame`.

    Returns:
        One of :data:`~manip.codegen.trace.JACOBIAN_REFERENCES`.

    Raises:
        InvalidInput: anything else (the valid names listed).
    """
    if isinstance(reference, pin.ReferenceFrame):
        return PIN_REFERENCES[reference]
    if isinstance(reference, str) and reference in JACOBIAN_REFERENCES:
        return reference
    raise InvalidInput(
        f"unknown Jacobian reference {reference!r} (valid: {', '.join(JACOBIAN_REFERENCES)}, "
        "or a pinocchio.ReferenceFrame)"
    )
