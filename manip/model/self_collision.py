"""Self-collision pairs of a model: every pair that can touch, minus those that cannot matter.

:func:`set_self_collision_pairs` is the one place that decides which pairs of a robot's
collision geometries are checked (the rules of MoveIt's setup assistant); the collision world
(:mod:`manip.model.collision`) copies them.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from manip.spatial import FloatArray

__all__ = ["COLLISION_SAMPLES", "UNBOUNDED", "set_self_collision_pairs"]

#: Seeded configurations sampled by :func:`set_self_collision_pairs` (plus the neutral one).
COLLISION_SAMPLES = 32
#: Joint limits beyond this count as none (a URDF without limits, a hand-built model).
UNBOUNDED = 1e6


def set_self_collision_pairs(
    model: pin.Model,
    collision_model: pin.GeometryModel,
    *,
    samples: int = COLLISION_SAMPLES,
    seed: int = 0,
) -> None:
    """Enable self-collision pairs: all pairs minus those that can never be meaningful.

    The rules of MoveIt's setup assistant, minus its "never in collision" optimisation: a pair
    is dropped when both geometries hang on the same joint, when their joints are adjacent
    (parent and child), or when the two are in collision in *every* one of a seeded sample of
    configurations (the neutral configuration clipped into the limits, then ``samples`` uniform
    ones inside the limits): parts that overlap by construction, whatever the joints do. A pair
    that touches in some configurations only, at the reference pose or not, stays: that is a
    real contact. The generated D-H arms (:mod:`manip.description.urdf`) are built so that
    no part
    overlaps another non-adjacent one by construction; the sample guards mesh URDFs without an
    SRDF. Deterministic (``seed``); the sampling stops once no candidate is left (≈ 0.5 ms in
    all for a generated arm).

    Args:
        model: The kinematic model.
        collision_model: Its collision geometry; its pairs are replaced.
        samples: Random configurations tried after the neutral one.
        seed: Seed of the sample.
    """
    collision_model.removeAllCollisionPairs()
    geoms = list(collision_model.geometryObjects)
    parents = list(model.parents)
    for i in range(len(geoms)):
        for j in range(i + 1, len(geoms)):
            a, b = geoms[i].parentJoint, geoms[j].parentJoint
            if a == b or parents[a] == b or parents[b] == a:
                continue
            collision_model.addCollisionPair(pin.CollisionPair(i, j))
    n_pairs = len(collision_model.collisionPairs)
    if n_pairs == 0:
        return
    data = model.createData()
    geom_data = pin.GeometryData(collision_model)
    always = list(range(n_pairs))  # pairs in collision in every configuration so far
    for q in _pair_sample(model, samples, seed):
        pin.computeCollisions(model, data, collision_model, geom_data, q, False)
        results = geom_data.collisionResults
        keep = [k for k in always if results[k].isCollision()]
        for k in set(always) - set(keep):
            geom_data.deactivateCollisionPair(k)  # decided: skip it in the next configurations
        always = keep
        if not always:
            return
    for k in reversed(always):
        collision_model.removeCollisionPair(collision_model.collisionPairs[k])


def _pair_sample(model: pin.Model, samples: int, seed: int) -> list[FloatArray]:
    """The neutral configuration clipped into the limits, then seeded uniform ones.

    Bounded coordinates are drawn inside their limits, unbounded ones (limits beyond
    ``UNBOUNDED`` or none) in ±π, a continuous joint's ``cos, sin`` over the circle; other joints
    (free flyer, planar) stay neutral.
    """
    lower, upper = model.lowerPositionLimit, model.upperPositionLimit
    neutral = pin.neutral(model)
    first = neutral.copy()
    rng = np.random.default_rng(seed)
    Q = np.tile(neutral, (samples, 1))
    for joint in list(model.joints)[1:]:
        i, nq, nv = joint.idx_q, joint.nq, joint.nv
        if nq == nv:
            lo, hi = lower[i : i + nq], upper[i : i + nq]
            bounded = (lo > -UNBOUNDED) & (hi < UNBOUNDED)
            first[i : i + nq] = np.where(bounded, np.clip(neutral[i : i + nq], lo, hi), 0.0)
            lo, hi = np.where(bounded, lo, -np.pi), np.where(bounded, hi, np.pi)
            Q[:, i : i + nq] = rng.uniform(lo, hi, (samples, nq))
        elif nq == 2 and nv == 1:
            angle = rng.uniform(-np.pi, np.pi, samples)
            Q[:, i], Q[:, i + 1] = np.cos(angle), np.sin(angle)
    return [first, *Q]
