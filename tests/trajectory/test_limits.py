"""Joint limits (manip.trajectory.limits): limits from a robot, their validation, and a
trajectory checked against them with the time-scale factor that fits it."""

from __future__ import annotations

import json

import numpy as np
import pytest

from manip.errors import InvalidInput
from manip.trajectory.base import PiecewisePolynomial
from manip.trajectory.limits import LimitCheck, Limits


def free_limits(dof: int, **given) -> Limits:
    inf = np.full(dof, np.inf)
    values = dict(lower=-inf, upper=inf, velocity=inf, acceleration=inf, jerk=inf, effort=inf)
    values.update(
        {k: np.broadcast_to(np.asarray(v, dtype=float), (dof,)) for k, v in given.items()}
    )
    return Limits(**values)


# ---------------------------------------------------------------------- limits
def test_limits_from_robot_puma560(puma):
    robot = puma
    limits = Limits.from_robot(robot)
    assert limits.dof == robot.nv == 6
    np.testing.assert_allclose(limits.lower, robot.model.lowerPositionLimit)
    np.testing.assert_allclose(limits.upper, robot.model.upperPositionLimit)
    model_v = np.asarray(robot.model.velocityLimit, dtype=float)
    np.testing.assert_allclose(limits.velocity, np.where(model_v > 0, model_v, np.inf))
    assert np.all(np.isinf(limits.acceleration)) and np.all(np.isinf(limits.jerk))
    given = Limits.from_robot(robot, velocity=2.0, acceleration=np.arange(1.0, 7.0), jerk=50.0)
    np.testing.assert_allclose(given.velocity, 2.0)
    np.testing.assert_allclose(given.acceleration, np.arange(1.0, 7.0))
    np.testing.assert_allclose(given.jerk, 50.0)
    d = given.to_dict()
    assert d["effort"] == [None if not np.isfinite(x) else x for x in given.effort]
    json.dumps(d)
    with pytest.raises(InvalidInput, match="velocity limits must be positive"):
        Limits.from_robot(robot, velocity=-1.0)
    with pytest.raises(ValueError):
        Limits.from_robot(robot, acceleration=[1.0, 2.0])


def test_limits_validation():
    assert Limits.unlimited(3).dof == 3
    with pytest.raises(InvalidInput, match="upper limits have 2 values, expected 3"):
        Limits(np.zeros(3), np.ones(2), *[np.ones(3)] * 4)
    with pytest.raises(InvalidInput, match="velocity limits must be positive"):
        Limits(np.zeros(1), np.ones(1), np.zeros(1), *[np.ones(1)] * 3)
    with pytest.raises(InvalidInput, match="lower position limit is above"):
        Limits(np.ones(1), np.zeros(1), *[np.ones(1)] * 4)
    with pytest.raises(InvalidInput, match="contain NaN"):
        Limits(np.zeros(1), np.ones(1), np.full(1, np.nan), *[np.ones(1)] * 3)


def test_check_limits_and_scale_to_fit():
    # rest-to-rest cubic over 1 s: peak speed 1.5 Δq, acceleration 6 Δq, jerk 12 Δq
    dq = np.array([1.0, -2.0])
    traj = PiecewisePolynomial.from_hermite([0.0, 1.0], [np.zeros(2), dq], np.zeros((2, 2)))
    limits = free_limits(2, velocity=[1.0, 1.0], acceleration=[4.0, 100.0], jerk=[1000.0, 1000.0])
    check = traj.check_limits(limits)
    assert isinstance(check, LimitCheck) and not check.ok
    np.testing.assert_allclose(check.ratios["velocity"], [1.5, 3.0], rtol=1e-12)
    np.testing.assert_allclose(check.ratios["acceleration"], [1.5, 0.12], rtol=1e-12)
    assert check.worst_time["velocity"] == pytest.approx(0.5)
    assert len(check.violations()) == 2 and "joint 2 by ×3" in check.violations()[0]
    k = check.scale_to_fit()
    assert k == pytest.approx(3.0)  # speed, ×3 beats √1.5 for the acceleration
    fitted = traj.time_scaled(k).check_limits(limits)
    assert fitted.ok
    assert float(np.max(fitted.ratios["velocity"])) == pytest.approx(1.0, abs=1e-12)
    json.dumps(fitted.to_dict())
    # an acceleration-bound case scales by the square root, a jerk-bound one by the cube root
    acc_bound = traj.check_limits(free_limits(2, acceleration=3.0))
    assert acc_bound.scale_to_fit() == pytest.approx(2.0)  # √(12 / 3)
    jerk_bound = traj.check_limits(free_limits(2, jerk=3.0))
    assert jerk_bound.scale_to_fit() == pytest.approx(2.0)  # ∛(24 / 3)
    unlimited = traj.check_limits(Limits.unlimited(2))
    assert unlimited.scale_to_fit() == 1.0 and unlimited.ok
    # a joint without a position limit reports 0 (and the JSON stays standard)
    np.testing.assert_array_equal(unlimited.ratios["position"], 0.0)
    json.dumps(unlimited.to_dict(), allow_nan=False)
    one_sided = traj.check_limits(free_limits(2, lower=[-0.5, -np.inf]))
    assert (
        one_sided.ratios["position"][0] == pytest.approx(0.5)
        and one_sided.ratios["position"][1] == 0
    )
    # positions: ratio 1 at the limit, violations named
    pos = traj.check_limits(free_limits(2, lower=[-1.0, -1.0], upper=[0.5, 1.0]))
    assert pos.ratios["position"][0] == pytest.approx(1 + 0.5 / 1.5)
    assert pos.ratios["position"][1] == pytest.approx(1 + 1.0 / 2.0)
    assert any(line.startswith("position limit exceeded") for line in pos.violations())
    with pytest.raises(InvalidInput, match="limits are for 3 joints, trajectory has 2"):
        traj.check_limits(Limits.unlimited(3))
