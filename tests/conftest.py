"""Fixtures shared by the whole suite: the arms most tests run on."""

from __future__ import annotations

import pytest

import manip


@pytest.fixture(scope="module")
def puma() -> manip.Robot:
    """The PUMA 560 of Craig's table (modified D-H, 6 DOF)."""
    return manip.load("puma560")


@pytest.fixture(scope="module")
def planar2r() -> manip.Robot:
    """The planar two-link arm of REFERENCE chapter 5."""
    return manip.load("planar2r")


@pytest.fixture(scope="module")
def panda() -> manip.Robot:
    """The generated Franka Emika Panda (modified D-H, 7 DOF)."""
    return manip.load("panda")
