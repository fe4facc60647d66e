"""Array types shared by manip.spatial and the modules that use it.

``FloatArray`` is what every function here returns: a float64 numpy array (rotations 3×3,
transforms 4×4, points 3-vectors or N×3).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["FloatArray"]

FloatArray = NDArray[np.float64]
