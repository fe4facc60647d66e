"""Fixtures of the manip.dynamics tests: a per-module robot cache, an arm with continuous joints."""

from __future__ import annotations

import pinocchio as pin
import pytest

from manip.model.robot import Robot


@pytest.fixture(scope="module")
def robots() -> dict[str, Robot]:
    return {}


def _link(name: str, mass: float, com: str) -> str:
    return (
        f'<link name="{name}"><inertial><origin xyz="{com}"/><mass value="{mass}"/>'
        '<inertia ixx="0.02" iyy="0.03" izz="0.01" ixy="0.001" ixz="0" iyz="0.002"/>'
        "</inertial></link>"
    )


@pytest.fixture(scope="module")
def continuous_arm() -> Robot:
    """A 3-joint URDF arm with two continuous joints (nq = 5, nv = 3) and effort limits."""
    xml = '<robot name="c3">' + _link("l0", 1.0, "0 0 0")
    joints = [("continuous", "0 0 1"), ("revolute", "0 1 0"), ("continuous", "0.6 0 0.8")]
    for k, (kind, axis) in enumerate(joints):
        limit = '<limit lower="-2" upper="2" effort="40" velocity="3"/>'
        if kind == "continuous":
            limit = '<limit effort="30" velocity="3"/>'
        xml += _link(f"l{k + 1}", 2.0 - 0.5 * k, f"0.1 0.02 {0.05 * k}") + (
            f'<joint name="j{k}" type="{kind}"><parent link="l{k}"/><child link="l{k + 1}"/>'
            f'<origin xyz="0 0.05 0.3" rpy="0.1 0 0.2"/><axis xyz="{axis}"/>{limit}</joint>'
        )
    xml += '<link name="tool"/><joint name="tool_fixed" type="fixed"><parent link="l3"/>'
    xml += '<child link="tool"/><origin xyz="0.2 0 0"/></joint></robot>'
    model = pin.buildModelFromXML(xml)
    return Robot("c3", model, pin.GeometryModel(), pin.GeometryModel(), "tool")
