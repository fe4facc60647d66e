"""Forward dynamics and simulation: the motion that applied torques produce.

:func:`forward_dynamics` is ``q̈ = M⁻¹ (τ − C q̇ − g)`` by :func:`pinocchio.aba` per sample;
``ABA(RNEA(q̈))`` returns ``q̈`` to 6.4e-13 rad/s² (|q̈| ≈ 5–15 rad/s²) on every built-in arm and
example-robot-data's Panda and UR5. :func:`simulate` integrates it (fixed-step RK4 or
:func:`scipy.integrate.solve_ivp`) into a :class:`Simulation` — a consistency check: the
inverse-dynamics torques of a trajectory, applied open loop, reproduce it. Measured on the PUMA
along a 2 s sinusoid (amplitudes 0.4–0.9 rad, 1–3 rad/s, peaks of 29 N·m) from its RNEA torques
sampled every 1 ms: RK4 at that step tracks it to 2.1e-10 rad (1.1e-9 rad/s); DOP853 (rtol
1e-10) to 3.5e-10 rad (488 ABA calls); RK4 on the exact torques ``τ(t)`` to 1e-10 rad.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike

from manip.dynamics.conventions import (
    configurations,
    finite_array,
    joint_without_values,
    real_numbers,
)
from manip.dynamics.evaluation import Gravity, dynamics_model, per_sample
from manip.dynamics.parameters import Payload
from manip.dynamics.profiles import TorqueProfile
from manip.errors import InvalidInput
from manip.model.robot import Robot
from manip.safety import quote, require_count, require_memory
from manip.spatial import FloatArray
from manip.validate import choice, integer, positive

__all__ = ["METHODS", "Simulation", "TorqueInput", "forward_dynamics", "simulate"]

#: Integration methods of :func:`simulate`: fixed-step ``"rk4"`` or a :func:`scipy.integrate.
#: solve_ivp` method.
METHODS = ("rk4", "RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")


def forward_dynamics(
    robot: Robot,
    q: ArrayLike,
    qd: ArrayLike,
    tau: ArrayLike,
    *,
    payload: Payload | None = None,
    gravity: Gravity = True,
) -> FloatArray:
    """Joint accelerations under applied torques, ``q̈ = M⁻¹ (τ − C q̇ − g)`` (ABA).

    :func:`pinocchio.aba` per sample (≈ 1.5 µs).

    Args:
        robot: The robot.
        q: Joint values or configurations, as in :func:`~manip.dynamics.inverse.inverse_dynamics`.
        qd: Joint velocities [rad/s] / [m/s].
        tau: Joint torques [N·m] / [N].
        payload: A payload at the tool.
        gravity: As in :func:`~manip.dynamics.inverse.inverse_dynamics`.

    Returns:
        q̈, ``(nv,)`` or ``(N, nv)`` [rad/s²] / [m/s²].
    """
    return per_sample(robot, pin.aba, q, (qd, "qd"), (tau, "tau"), payload=payload, gravity=gravity)


@dataclass(eq=False)
class Simulation:
    """A forward-dynamics simulation: the motion that applied torques produce.

    Attributes:
        robot: Robot name.
        method: Integration method (:data:`METHODS`).
        t: Times, ``(N,)`` [s].
        q: Joint values, ``(N, nv)`` [rad] / [m].
        qd: Joint velocities, ``(N, nv)`` [rad/s] / [m/s].
        tau: Torques applied at ``t``, ``(N, nv)`` [N·m] / [N].
        evaluations: Number of forward-dynamics (ABA) evaluations.
    """

    robot: str
    method: str
    t: FloatArray
    q: FloatArray
    qd: FloatArray
    tau: FloatArray
    evaluations: int

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return {
            "robot": self.robot,
            "method": self.method,
            "evaluations": self.evaluations,
            **{k: getattr(self, k).tolist() for k in ("t", "q", "qd", "tau")},
        }


def _check_simulation(times: int, substeps: int, nv: int) -> None:
    """Refuse a simulation whose fixed-step evaluations (``substeps > 0``) or outputs exceed
    the limits in force."""
    what = f"a simulation with {times:,} output times"
    if substeps:
        require_count(4.0 * substeps * (times - 1), f"ABA evaluations ({what}, RK4)")
    require_memory(times * (120.0 + 40.0 * nv), what)


TorqueInput = (
    Callable[[float, FloatArray, FloatArray], ArrayLike]
    | TorqueProfile
    | tuple[ArrayLike, ArrayLike]
    | ArrayLike
)


def _torque_function(tau: Any, nv: int) -> Callable[[float, FloatArray, FloatArray], FloatArray]:
    """A function ``(t, q, qd) → τ`` from any :data:`TorqueInput`."""
    if isinstance(tau, TorqueProfile):
        return _interpolated(tau.t, tau.tau, nv)
    if callable(tau):

        def call(t: float, q: FloatArray, qd: FloatArray) -> FloatArray:
            out = np.asarray(tau(t, q, qd), dtype=float).reshape(-1)
            if out.size != nv or not np.all(np.isfinite(out)):
                raise InvalidInput(
                    f"the torque function must return {nv} finite values, got {out.tolist()} "
                    f"at t = {t:g} s"
                )
            return out

        return call
    if isinstance(tau, tuple) and len(tau) == 2:
        return _interpolated(tau[0], tau[1], nv)
    constant = finite_array(tau, "tau (constant torques)", (nv,))
    return lambda t, q, qd: constant


def _interpolated(
    t: ArrayLike, tau: ArrayLike, nv: int
) -> Callable[[float, FloatArray, FloatArray], FloatArray]:
    from scipy.interpolate import CubicSpline

    ts = np.asarray(t, dtype=float).reshape(-1)
    T = np.asarray(tau, dtype=float)
    if T.shape != (ts.size, nv) or ts.size < 2:
        raise InvalidInput(
            f"sampled torques must be (t (N,), tau (N, {nv})) with N ≥ 2, got shapes "
            f"{ts.shape}, {T.shape}"
        )
    if not (np.all(np.isfinite(ts)) and np.all(np.isfinite(T)) and np.all(np.diff(ts) > 0)):
        raise InvalidInput("sampled torques need finite values at strictly increasing times")
    spline = CubicSpline(ts, T, axis=0)
    lo, hi = ts[0], ts[-1]
    span = hi - lo

    def call(time: float, q: FloatArray, qd: FloatArray) -> FloatArray:
        if time < lo - 1e-9 * span or time > hi + 1e-9 * span:
            raise InvalidInput(
                f"t = {time:g} s is outside the sampled torques ([{lo:g}, {hi:g}] s)"
            )
        return spline(time)

    return call


def simulate(
    robot: Robot,
    q0: ArrayLike,
    qd0: ArrayLike,
    tau: TorqueInput,
    t: ArrayLike,
    *,
    method: str = "rk4",
    substeps: int = 1,
    payload: Payload | None = None,
    gravity: Gravity = True,
    rtol: float = 1e-10,
    atol: float = 1e-12,
) -> Simulation:
    """Integrate the forward dynamics (ABA) from a state under applied torques.

    With the inverse-dynamics torques of a trajectory this reproduces the trajectory: a
    consistency check of the dynamics (and of a torque profile's sampling). Open-loop, so
    errors grow with time (see the module docs for measured tracking errors).

    Args:
        robot: The robot (joints with joint values: one per DOF or continuous).
        q0: Initial joint values ``(nv,)`` [rad] / [m].
        qd0: Initial joint velocities ``(nv,)`` [rad/s] / [m/s].
        tau: The applied torques: a function ``tau(t, q, qd)`` (joint values; feedback allowed),
            a :class:`~manip.dynamics.profiles.TorqueProfile` or a ``(t_samples, tau_samples)``
            pair (interpolated by a cubic spline), or ``nv`` constant values [N·m] / [N].
        t: Output times, strictly increasing, ``t[0]`` the initial time [s].
        method: ``"rk4"``: classical Runge–Kutta with ``substeps`` fixed steps between
            consecutive output times; or a :func:`scipy.integrate.solve_ivp` method
            (``"RK45"``, ``"DOP853"``, ``"Radau"``, …) with ``rtol``/``atol``.
        substeps: RK4 steps per output interval, ≥ 1.
        payload: A payload at the tool.
        gravity: As in :func:`~manip.dynamics.inverse.inverse_dynamics`.
        rtol: Relative tolerance of the adaptive methods.
        atol: Absolute tolerance of the adaptive methods.

    Returns:
        The :class:`Simulation`.

    Raises:
        InvalidInput: bad state, torques, times or method, or an integration failure.
        ResourceLimitExceeded: the RK4 steps' ABA evaluations (``4 × substeps`` per output
            interval) over the sample limit, or the output arrays (120 + 40 nv bytes per
            output time) over the memory limit.
    """
    choice(method, "integration method", METHODS)
    try:
        substeps = integer(substeps, "substeps")
    except InvalidInput:
        raise InvalidInput(f"substeps must be a positive integer, got {quote(substeps)}") from None
    rtol, atol = positive(rtol, "rtol"), positive(atol, "atol")
    nv = robot.nv
    bad = joint_without_values(robot)
    if bad is not None:
        raise InvalidInput(f"simulate integrates joint values; joint {bad} has none")
    x0 = np.concatenate(
        [finite_array(q0, "q0 (joint values)", (nv,)), finite_array(qd0, "qd0", (nv,))]
    )
    times = real_numbers(t, "t").reshape(-1)
    if times.size < 2 or not np.all(np.isfinite(times)) or not np.all(np.diff(times) > 0):
        raise InvalidInput("t must hold at least 2 finite, strictly increasing times [s]")
    _check_simulation(times.size, substeps if method == "rk4" else 0, nv)
    torque = _torque_function(tau, nv)
    model = dynamics_model(robot, payload, gravity)
    data = model.createData()
    aba = pin.aba
    continuous = robot.nq != robot.nv
    count = 0

    def rhs(time: float, x: FloatArray) -> FloatArray:
        nonlocal count
        q, qd = x[:nv], x[nv:]
        qc = configurations(robot, q) if continuous else q
        count += 1
        return np.concatenate([qd, aba(model, data, qc, qd, torque(time, q, qd))])

    if method == "rk4":
        X = np.empty((times.size, 2 * nv))
        X[0] = x = x0
        for k in range(times.size - 1):
            h = (times[k + 1] - times[k]) / substeps
            s = times[k]
            for _ in range(substeps):
                k1 = rhs(s, x)
                k2 = rhs(s + 0.5 * h, x + 0.5 * h * k1)
                k3 = rhs(s + 0.5 * h, x + 0.5 * h * k2)
                k4 = rhs(s + h, x + h * k3)
                x = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
                s += h
            X[k + 1] = x
    else:
        from scipy.integrate import solve_ivp

        result = solve_ivp(
            rhs, (times[0], times[-1]), x0, method=method, t_eval=times, rtol=rtol, atol=atol
        )
        if not result.success:
            raise InvalidInput(f"integration with {method} failed: {result.message}")
        X = result.y.T
    q, qd = X[:, :nv].copy(), X[:, nv:].copy()
    applied = np.array([torque(ti, qi, vi) for ti, qi, vi in zip(times, q, qd)])
    return Simulation(
        robot=robot.name,
        method=method,
        t=times,
        q=q,
        qd=qd,
        tau=applied,
        evaluations=count,
    )
