"""URDF, both ways: D-H tables written as URDF, and untrusted URDF files checked before parsing.

- :mod:`~manip.description.urdf.layout`: the primitives that dress each link of a D-H arm.
- :mod:`~manip.description.urdf.solids`: those primitives, their inertias and their trimming.
- :mod:`~manip.description.urdf.writer`: the URDF through yourdfpy's object model.
- :mod:`~manip.description.urdf.reading`: checks of a URDF file (tree, limits, axes, masses,
  confined mesh paths) before any parser opens it.
"""

from __future__ import annotations

from manip.description.urdf.layout import HOUSING, URDFOptions
from manip.description.urdf.writer import table_to_urdf, urdf_string

__all__ = ["HOUSING", "URDFOptions", "table_to_urdf", "urdf_string"]
