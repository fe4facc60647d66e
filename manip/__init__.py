"""manip: analysis of robot manipulators on one Pinocchio model.

Describe an arm by its Denavit–Hartenberg table (Craig's modified or the standard convention) or
bring a URDF; :func:`load` gives a :class:`Robot` (Pinocchio model + coal geometry) that every
analysis takes::

    import manip
    robot = manip.load("puma560")
    T = manip.fk(robot, robot.configuration("qn"))
"""

from __future__ import annotations

__version__ = "0.1.0"

import importlib
from typing import TYPE_CHECKING, Any

from .errors import (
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

# The heavy parts (Pinocchio, coal, CasADi, yourdfpy/trimesh) load on first use, so that
# ``import manip`` and the command line start fast and an early Ctrl-C is a clean interrupt.
_LAZY_MODULES = (
    "catalog",
    "dh",
    "jacobians",
    "kinematics",
    "propagation",
    "singularity",
    "spatial",
)
_LAZY_NAMES = {
    "DHLink": "dh",
    "DHTable": "dh",
    "load_table": "dh",
    "table_from_dict": "dh",
    "jacobian": "jacobians",
    "jacobian_batch": "jacobians",
    "joint_torques": "jacobians",
    "fk": "kinematics",
    "fk_batch": "kinematics",
    "frame_poses": "kinematics",
    "link_poses": "kinematics",
    "Robot": "robot",
    "from_dh": "robot",
    "from_urdf": "robot",
    "load": "robot",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY_MODULES:
        return importlib.import_module(f".{name}", __name__)
    if name in _LAZY_NAMES:
        module = importlib.import_module(f".{_LAZY_NAMES[name]}", __name__)
        value = getattr(module, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'manip' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


if TYPE_CHECKING:
    from . import catalog, dh, jacobians, kinematics, propagation, singularity, spatial
    from .dh import DHLink, DHTable, load_table, table_from_dict
    from .jacobians import jacobian, jacobian_batch, joint_torques
    from .kinematics import fk, fk_batch, frame_poses, link_poses
    from .robot import Robot, from_dh, from_urdf, load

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
