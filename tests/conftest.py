"""Fixtures shared by the whole suite: the arms most tests run on, robots by name, the
hand-built test models of ``models.py`` (each built once per test module), and a private
compiled-kernel cache."""

from __future__ import annotations

from pathlib import Path

import pytest
from models import (
    Robots,
    arm_with_base_robot,
    continuous_arm_robot,
    every_joint_robot,
)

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


@pytest.fixture(scope="module")
def robots() -> Robots:
    """Robots by name, loaded on first use and kept for the module: ``robots["ur5"]``."""
    return Robots()


@pytest.fixture(scope="module")
def every_joint() -> manip.Robot:
    """The hand-built "mobile" robot: a planar base carrying every traced joint type, and a
    spherical branch (``models.every_joint_robot``)."""
    return every_joint_robot()


@pytest.fixture(scope="module")
def every_joint_unaligned_z() -> manip.Robot:
    """``every_joint`` with one more joint, a RevoluteUnaligned about −z, before the last RZ
    (the mirror's tests: an unaligned joint whose axis is aligned)."""
    return every_joint_robot(unaligned_z=True)


@pytest.fixture(scope="module")
def arm_with_base() -> manip.Robot:
    """A URDF arm with unaligned and continuous joints on a planar base."""
    return arm_with_base_robot()


@pytest.fixture(scope="module")
def continuous_arm() -> manip.Robot:
    """A 3-joint URDF arm with two continuous joints (nq = 5, nv = 3) and effort limits."""
    return continuous_arm_robot()


@pytest.fixture
def fresh_cache(monkeypatch, tmp_path) -> Path:
    """A private kernel cache folder (``$MANIP_CACHE_DIR``, not created yet) and an empty
    registry of loaded libraries, as a new process has them."""
    from manip.codegen import toolchain

    monkeypatch.setenv("MANIP_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setattr(toolchain, "LIBRARIES", toolchain.LibraryRegistry())
    return tmp_path / "cache"
