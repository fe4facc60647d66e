"""Path dynamics: the torque along a path as ``τ = a(s) s̈ + b(s) ṡ² + c(s)``, by RNEA.

Along the path ``q̇ = q' ṡ`` and ``q̈ = q' s̈ + q'' ṡ²``; from the equations of motion
``τ = a s̈ + b ṡ² + c`` with ``a = M q'``, ``b = M q'' + C(q, q') q'`` and ``c = g(q)``: three
:func:`pinocchio.rnea` calls per grid point (``c = rnea(q, 0, 0)``, ``a = rnea(q, 0, q') − c``,
``b = rnea(q, q', q'') − c``). A torque limit ``|τ_j| ≤ τ̄_j`` is then linear in ``x = ṡ²`` and
``u = s̈`` (Verscheure et al. 2009): a row of
:class:`~manip.trajectory.timing.constraints.LimitRows`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from manip.errors import InvalidInput, ManipError
from manip.model.context import CacheSlot
from manip.spatial import FloatArray
from manip.validate import real_array

if TYPE_CHECKING:  # pragma: no cover
    from manip.model.robot import Robot

__all__ = ["MAPS_KEPT", "RNEA", "CompiledRNEA", "map_size", "path_dynamics"]


def path_dynamics(
    robot: Robot,
    q: ArrayLike,
    qs: ArrayLike,
    qss: ArrayLike,
    *,
    payload: Any = None,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Coefficients of ``τ = a s̈ + b ṡ² + c`` at path points, by Pinocchio's RNEA.

    Args:
        robot: The robot.
        q: Joint values at the points, shape (n, dof) [rad] / [m].
        qs: Path tangents ``q' = dq/ds``, shape (n, dof).
        qss: Path curvatures ``q'' = d²q/ds²``, shape (n, dof).
        payload: A :class:`manip.dynamics.Payload` (or a :class:`pinocchio.Inertia` in the
            tool frame).

    Returns:
        ``(a, b, c)``, each of shape (n, dof): ``a = M q'``, ``b = M q'' + C(q, q') q'``,
        ``c = g(q)`` [N·m] / [N] (per unit of ``s̈``, ``ṡ²``, 1).

    Raises:
        InvalidInput: arrays of the wrong shape, or a payload of another type.

    Without a payload and for arms whose joints all have one coordinate, the ``3 n`` RNEA
    evaluations run in one call of the CasADi mirror's RNEA compiled to C (equal to
    :func:`pinocchio.rnea` to 1e-10, 6× faster than a Python loop over it); otherwise, or
    without a C compiler, a loop over :func:`pinocchio.rnea`. The mapped call is padded to
    :func:`map_size` columns.
    """
    import pinocchio as pin

    q = np.atleast_2d(real_array(q, "q"))
    qs = np.atleast_2d(real_array(qs, "q' (qs)"))
    qss = np.atleast_2d(real_array(qss, "q'' (qss)"))
    if q.shape[1] != robot.nv or qs.shape != q.shape or qss.shape != q.shape:
        raise InvalidInput(
            f"path dynamics need (n, {robot.nv}) arrays, got q {q.shape}, q' {qs.shape}, "
            f"q'' {qss.shape}"
        )
    n = q.shape[0]
    zero = np.zeros_like(q)
    size = map_size(3 * n)
    batch = _compiled_rnea(robot, size) if payload is None and robot.nq == robot.nv else None
    if batch is not None:
        pad = np.zeros((size - 3 * n, robot.nv))
        Q = np.concatenate([q, q, q, pad]).T
        V = np.concatenate([zero, zero, qs, pad]).T
        A = np.concatenate([zero, qs, qss, pad]).T
        tau = np.asarray(batch(Q, V, A), dtype=float).T
        c = tau[:n]
        return tau[n : 2 * n] - c, tau[2 * n : 3 * n] - c, c
    model = _dynamics_model(robot, payload)
    data = model.createData()
    zero = np.zeros(robot.nv)
    a = np.empty_like(q)
    b = np.empty_like(q)
    c = np.empty_like(q)
    rnea = pin.rnea
    convert = robot.q_from_joint_values
    direct = robot.nq == robot.nv
    for k in range(n):
        config = q[k] if direct else convert(q[k])
        g = rnea(model, data, config, zero, zero).copy()
        c[k] = g
        a[k] = rnea(model, data, config, zero, qs[k]) - g
        b[k] = rnea(model, data, config, qs[k], qss[k]) - g
    return a, b, c


@dataclass
class CompiledRNEA:
    """The mirror's RNEA compiled to C for one robot, and its maps over columns.

    Attributes:
        fn: The compiled ``casadi.Function`` (``None`` without a C compiler or when it did not
            build).
        maps: Numeric wrappers of ``fn`` mapped over ``n`` columns, for the last few ``n``.
    """

    fn: Any = None
    maps: dict[int, Any] = field(default_factory=dict)


#: The compiled RNEA of each robot (in ``robot.cache``).
RNEA: CacheSlot[CompiledRNEA] = CacheSlot("trajectory.timing.rnea")

#: How many mapped sizes are kept per robot.
MAPS_KEPT = 24


def map_size(columns: int) -> int:
    """The mapped size used for ``columns`` RNEA evaluations: rounded up to a multiple of
    the power of two ≥ columns / 8 (at least 64), so that calls of many sizes share a few
    maps (a new map costs ≈ 10 ms) and at most ≈ 1/8 of the work is padding."""
    step = max(64, 1 << max(0, (max(columns, 1) - 1).bit_length() - 3))
    return -(-columns // step) * step


def _build_rnea(robot: Robot) -> CompiledRNEA:
    from manip import symbolic

    entry = CompiledRNEA()
    if symbolic.compiler_available():
        try:
            entry.fn = symbolic.mirror(robot).rnea_function(backend="compiled")
        except (ManipError, RuntimeError):
            entry.fn = None
    return entry


def _compiled_rnea(robot: Robot, n: int) -> Any:
    """The mirror's RNEA compiled to C and mapped over ``n`` columns (numpy in, numpy out), or
    ``None`` without a C compiler. Cached in ``robot.cache`` (the library per robot, the maps
    for the last :data:`MAPS_KEPT` sizes)."""
    from manip import symbolic

    entry = robot.cache.get_or_build(RNEA(id(robot.model)), lambda: _build_rnea(robot))
    if entry.fn is None:
        return None
    maps = entry.maps
    if n not in maps:
        if len(maps) >= MAPS_KEPT:
            maps.pop(next(iter(maps)))
        maps[n] = symbolic.numeric(entry.fn.map(n, "serial"))
    return maps[n]


def _dynamics_model(robot: Robot, payload: Any) -> Any:
    """The robot's model, with a payload rigidly attached when given.

    A payload is a :class:`manip.dynamics.Payload` (at its frame, the tool by default) or a
    :class:`pinocchio.Inertia` expressed in the tool frame.
    """
    if payload is None:
        return robot.model
    import pinocchio as pin

    from manip import dynamics

    if isinstance(payload, dynamics.Payload):
        return dynamics.with_payload(robot, payload).model
    if isinstance(payload, pin.Inertia):
        return dynamics.add_payload(
            robot.model,
            robot.frame_id(),
            dynamics.Payload(
                mass=float(payload.mass),
                com=np.asarray(payload.lever, dtype=float),
                inertia=np.asarray(payload.inertia, dtype=float),
            ),
        )
    raise InvalidInput(
        "payload must be a manip.dynamics.Payload or a pinocchio.Inertia in the tool frame, "
        f"got {type(payload).__name__}"
    )
