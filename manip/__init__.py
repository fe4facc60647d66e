"""manip: analysis of robot manipulators on one Pinocchio model.

Describe an arm by its Denavit–Hartenberg table (Craig's modified or the standard convention) or
bring a URDF; :func:`load` gives a :class:`Robot` (Pinocchio model + coal geometry) that every
analysis takes::

    import manip
    robot = manip.load("puma560")
    T = manip.fk(robot, robot.configuration("qn"))
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from manip.errors import (
    FrameNotFound,
    InvalidDHTable,
    InvalidInput,
    JointLimitError,
    JointLimitWarning,
    ManipError,
    RobotNotFound,
    SpecFileError,
    URDFError,
)
from manip.version import __version__

# The heavy parts (Pinocchio, coal, CasADi, yourdfpy/trimesh) load on first use, so that
# ``import manip`` and the command line start fast and an early Ctrl-C is a clean interrupt.
_LAZY_MODULES = {
    "catalog": "description.catalog",
    "dh": "description.dh",
    "jacobians": "kinematics.jacobians",
    "kinematics": "kinematics",
    "propagation": "kinematics.propagation",
    "singularity": "singularity",
    "spatial": "spatial",
}
_LAZY_NAMES = {
    "DHLink": "description.dh",
    "DHTable": "description.dh",
    "load_table": "description.dh",
    "table_from_dict": "description.dh",
    "jacobian": "kinematics.jacobians",
    "jacobian_batch": "kinematics.jacobians",
    "joint_torques": "kinematics.jacobians",
    "fk": "kinematics",
    "fk_batch": "kinematics",
    "frame_poses": "kinematics",
    "link_poses": "kinematics",
    "Robot": "model.robot",
    "from_dh": "model.load",
    "from_urdf": "model.load",
    "load": "model.load",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY_MODULES:
        return importlib.import_module(f".{_LAZY_MODULES[name]}", __name__)
    if name in _LAZY_NAMES:
        module = importlib.import_module(f".{_LAZY_NAMES[name]}", __name__)
        value = getattr(module, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'manip' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


if TYPE_CHECKING:
    from manip import kinematics, singularity, spatial
    from manip.description import catalog, dh
    from manip.description.dh import DHLink, DHTable, load_table, table_from_dict
    from manip.kinematics import fk, fk_batch, frame_poses, jacobians, link_poses, propagation
    from manip.kinematics.jacobians import jacobian, jacobian_batch, joint_torques
    from manip.model.load import from_dh, from_urdf, load
    from manip.model.robot import Robot

__all__ = [
    "DHLink",
    "DHTable",
    "FrameNotFound",
    "InvalidDHTable",
    "InvalidInput",
    "JointLimitError",
    "JointLimitWarning",
    "ManipError",
    "Robot",
    "RobotNotFound",
    "SpecFileError",
    "URDFError",
    "__version__",
    "catalog",
    "dh",
    "fk",
    "fk_batch",
    "frame_poses",
    "from_dh",
    "from_urdf",
    "jacobian",
    "jacobian_batch",
    "jacobians",
    "joint_torques",
    "kinematics",
    "link_poses",
    "load",
    "load_table",
    "propagation",
    "singularity",
    "spatial",
    "table_from_dict",
]
