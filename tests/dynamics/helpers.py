"""Helpers shared by the manip.dynamics tests: gravity, seeded joint values, a sine trajectory.
(Robots by name, the parametrised robot list and the continuous-joint arm are the suite's:
``tests/models.py`` and ``tests/conftest.py``.)"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from manip.dynamics.conventions import value_limits
from manip.model.robot import Robot

G = 9.81


def random_values(robot: Robot, n: int, seed: int) -> np.ndarray:
    """Seeded joint values inside the limits (±π where wider or unbounded)."""
    rng = np.random.default_rng(seed)
    lower, upper = value_limits(robot)
    return rng.uniform(np.maximum(lower, -np.pi), np.minimum(upper, np.pi), (n, robot.nv))


class Sine:
    """A tiny trajectory: ``q(t) = q0 + A sin(ω t)`` per joint (duck-typed like
    manip.trajectory's)."""

    def __init__(self, q0, amplitude, omega, duration: float) -> None:
        self.q0, self.amplitude, self.omega = (
            np.asarray(x, dtype=float) for x in (q0, amplitude, omega)
        )
        self.duration = float(duration)

    @property
    def dof(self) -> int:
        return int(self.q0.size)

    def sample(self, t):
        t = np.atleast_1d(np.asarray(t, dtype=float))[:, None]
        s, c = np.sin(self.omega * t), np.cos(self.omega * t)
        return SimpleNamespace(
            t=t[:, 0],
            q=self.q0 + self.amplitude * s,
            qd=self.amplitude * self.omega * c,
            qdd=-self.amplitude * self.omega**2 * s,
        )


def puma_sine(robot: Robot) -> Sine:
    return Sine(
        robot.configuration("qn"),
        [0.5, 0.4, 0.6, 0.8, 0.5, 0.9],
        [1.5, 2.0, 2.5, 1.0, 3.0, 2.0],
        2.0,
    )
