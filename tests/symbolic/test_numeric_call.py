"""Fast numeric calls of CasADi Functions against CasADi's own calls (dense and sparse
arguments and results, buffers, argument errors)."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
from models import random_q

import manip.symbolic as sym
from manip.errors import InvalidInput


def test_numeric_wrapper_matches_casadi_calls(robots):
    robot = robots["ur5"]
    sm = sym.mirror(robot)
    q = random_q(robot.model, 1, seed=18)[0]
    f = sm.jacobian_function()
    T, J = sym.numeric(f)(q)
    np.testing.assert_array_equal(T, f(q)[0].full())
    np.testing.assert_array_equal(J, f(q)[1].full())
    fast = sym.numeric(f, copy=False)
    T1, _ = fast(q)
    T2, _ = fast(q + 0.1)
    assert T1 is T2  # views of the buffers
    # Sparse inputs and outputs, matrix and list arguments.
    x = ca.SX.sym("x", 3, 3)
    lower = ca.tril(x)
    g = ca.Function("g", [x, ca.SX.sym("s")], [2.0 * lower, ca.SX(2, 1)])
    g_fast = sym.numeric(g)
    M = np.arange(9.0).reshape(3, 3)
    a, b = g_fast(M, [1.0])
    np.testing.assert_array_equal(a, 2.0 * np.tril(M))
    np.testing.assert_array_equal(b, [0.0, 0.0])
    with pytest.raises(InvalidInput, match="takes 2 arguments"):
        g_fast(M)
    with pytest.raises(InvalidInput, match="shape"):
        g_fast(np.zeros(4), 1.0)
    with pytest.raises(InvalidInput, match="numbers"):
        g_fast(M, "one")
