"""Kinematics on the Robot model: poses, batches, Jacobians, statics and Craig's propagation.

- :mod:`~manip.kinematics.forward`: poses of frames and links for one configuration
  (Pinocchio) and the validated entry to many at once.
- :mod:`~manip.kinematics.batch`: compiled (or numpy) batch kernels of poses and Jacobians.
- :mod:`~manip.kinematics.jacobians`: geometric and analytic Jacobians, joint torques of a wrench.
- :mod:`~manip.kinematics.propagation`: Craig's outward velocity and inward force recursions.
"""

from __future__ import annotations

from manip.kinematics.forward import (
    check_batch,
    dh_frame_poses,
    fk,
    fk_batch,
    frame_poses,
    link_poses,
)

__all__ = ["check_batch", "dh_frame_poses", "fk", "fk_batch", "frame_poses", "link_poses"]
