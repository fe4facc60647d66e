"""Shared pieces of the CasADi mirror's tests: tolerances, the comparison of a mirror's poses
and Jacobians with Pinocchio, and a mid-chain frame. (Seeded configurations and the hand-built
test models are the suite's: ``tests/models.py``.)"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from models import pinocchio_jacobians

import manip.symbolic as sym
from manip.model.robot import Robot

TOL = 1e-12
N = 50


def check_against_pinocchio(
    sm: sym.SymbolicModel, fid: int, Q: np.ndarray, references=sym.REFERENCES
) -> float:
    """Largest deviation of pose and Jacobians (all references) from Pinocchio over ``Q``."""
    functions = {ref: sym.numeric(sm.jacobian_function(fid, ref)) for ref in references}
    fk = sym.numeric(sm.fk_function(fid))
    T_all, J_all = pinocchio_jacobians(sm.model, fid, Q)
    worst = 0.0
    for k, q in enumerate(Q):
        T_ref = T_all[k]
        worst = max(worst, np.abs(fk(q) - T_ref).max())
        for ref, f in functions.items():
            T, J = f(q)
            assert T.shape == (4, 4) and J.shape == (6, sm.nv)
            worst = max(worst, np.abs(T - T_ref).max(), np.abs(J - J_all[ref][k]).max())
    return worst


def mid_frame(robot: Robot) -> str:
    """A body frame half-way along the chain to the tool."""
    model = robot.model
    parent = model.frames[robot.frame_id()].parentJoint
    chain = list(model.supports[parent])
    joint = chain[max(1, len(chain) // 2)]
    bodies = [f.name for f in model.frames if f.parentJoint == joint and f.type == pin.BODY]
    return bodies[0] if bodies else model.names[joint]
