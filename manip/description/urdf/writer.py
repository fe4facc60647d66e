"""D-H table → URDF, written through yourdfpy's object model.

:func:`table_to_urdf` builds the URDF (links ``base_link``, ``link1`` … ``linkN``, ``tool`` and
the geometry-free ``dh_frame0`` … ``dh_frameN``; the rules of its geometry are in
:mod:`manip.description.urdf.layout`), :func:`urdf_string` its XML.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from manip.description.dh import DHTable
from manip.description.urdf.layout import (
    BASE_COLOR,
    JOINT_COLOR,
    LINK_COLOR,
    TOOL_COLOR,
    Layout,
    LinkShapes,
    URDFOptions,
)
from manip.description.urdf.solids import Shape
from manip.safety.interrupts import import_holding_interrupts
from manip.spatial import FloatArray

if TYPE_CHECKING:
    import yourdfpy

__all__ = ["table_to_urdf", "urdf_string"]


def _link(name: str, shapes: list[Shape], density: float) -> yourdfpy.Link:
    import yourdfpy

    visuals, collisions = [], []
    total: pin.Inertia | None = None
    for k, shape in enumerate(shapes):
        material = yourdfpy.Material(name=shape.material)
        visuals.append(
            yourdfpy.Visual(
                name=f"{name}_visual{k}",
                origin=shape.placement,
                geometry=shape.geometry(),
                material=material,
            )
        )
        collisions.append(
            yourdfpy.Collision(
                name=f"{name}_collision{k}", origin=shape.placement, geometry=shape.geometry()
            )
        )
        inertia = shape.inertia(density)
        total = inertia if total is None else total + inertia
    inertial = None
    if total is not None and total.mass > 0:
        origin = np.eye(4)
        origin[:3, 3] = total.lever
        inertial = yourdfpy.Inertial(origin=origin, mass=float(total.mass), inertia=total.inertia)
    return yourdfpy.Link(name=name, inertial=inertial, visuals=visuals, collisions=collisions)


def _fixed(name: str, parent: str, child: str, origin: FloatArray) -> yourdfpy.Joint:
    import yourdfpy

    return yourdfpy.Joint(name=name, type="fixed", parent=parent, child=child, origin=origin)


def table_to_urdf(table: DHTable, options: URDFOptions | None = None) -> yourdfpy.URDF:
    """Build the URDF of a D-H table (structure in the module docstring).

    Args:
        table: The arm.
        options: Geometry and mass settings.

    Returns:
        A :class:`yourdfpy.URDF` (no scene graph built); ``urdf_string`` writes its XML.
    """
    import_holding_interrupts("yourdfpy")  # trimesh, which it imports, swallows interrupts
    import yourdfpy

    options = options or URDFOptions()
    layout = Layout(table, options.radius_for(table), options)
    density = options.density
    origins, tool_origin = layout.T, layout.T_tool
    dh_offsets = table.dh_frame_offsets()
    names = table.joint_names
    n = table.dof

    links: list[yourdfpy.Link] = [_link("base_link", layout.bodies[0].shapes, density)]
    joints: list[yourdfpy.Joint] = []
    links.append(yourdfpy.Link(name="dh_frame0"))
    joints.append(_fixed("dh_frame0_fixed", "base_link", "dh_frame0", table.base))
    for i, link in enumerate(table.links):
        child = f"link{i + 1}"
        links.append(_link(child, layout.bodies[i + 1].shapes, density))
        parent = "base_link" if i == 0 else f"link{i}"
        limit = yourdfpy.Limit(
            effort=0.0 if link.effort is None else link.effort,
            velocity=0.0 if link.velocity is None else link.velocity,
            lower=link.lower,
            upper=link.upper,
        )
        joints.append(
            yourdfpy.Joint(
                name=names[i],
                type=link.joint,
                parent=parent,
                child=child,
                origin=origins[i],
                axis=np.array([0.0, 0.0, 1.0]),
                limit=limit,
            )
        )
        links.append(yourdfpy.Link(name=f"dh_frame{i + 1}"))
        joints.append(_fixed(f"dh_frame{i + 1}_fixed", child, f"dh_frame{i + 1}", dh_offsets[i]))

    to_tool = np.asarray(np.linalg.inv(tool_origin), dtype=np.float64)
    flange = layout.flange.moved(to_tool)  # in the tool frame
    tool = LinkShapes(layout.rb[n])
    tool.cylinder(flange, "tool")
    links.append(_link("tool", tool.shapes, density))
    joints.append(_fixed("tool_fixed", f"link{n}", "tool", tool_origin))

    materials = [
        yourdfpy.Material(name=key, color=yourdfpy.Color(np.array(rgba)))
        for key, rgba in (
            ("link", LINK_COLOR),
            ("joint", JOINT_COLOR),
            ("base", BASE_COLOR),
            ("tool", TOOL_COLOR),
        )
    ]
    robot = yourdfpy.Robot(name=table.name, links=links, joints=joints, materials=materials)
    return yourdfpy.URDF(robot=robot, build_scene_graph=False, load_meshes=False)


def urdf_string(table: DHTable, options: URDFOptions | None = None) -> str:
    """The URDF XML of a D-H table (see :func:`table_to_urdf`)."""
    urdf = table_to_urdf(table, options)
    # yourdfpy builds the XML tree; lxml serialises it (yourdfpy's write_xml_string drops options).
    from lxml import etree

    tree = urdf.write_xml()
    return etree.tostring(tree, pretty_print=True, xml_declaration=True, encoding="UTF-8").decode()
