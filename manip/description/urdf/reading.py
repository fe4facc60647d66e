"""Reading an untrusted URDF: checked and confined before any library parses it.

A URDF file is untrusted input. :func:`prepare_urdf` reads it (bounded size, UTF-8, no DTD or
entities), checks what Pinocchio's parser would accept silently or report with a traceback
(duplicate names, a joint axis of zero length, lower limits above upper ones, non-finite
numbers, unknown joint types, a tree with no root or two), resolves every mesh ``filename``
inside the allowed roots (:class:`manip.safety.MeshResolver`) and writes the resolved absolute
paths into the text that Pinocchio, coal and the renderer then see. Nothing reads a mesh that
was not confined here first.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from manip.errors import SpecFileError, URDFError
from manip.safety import MeshResolver, describe_path, parse_xml, quote, read_text
from manip.safety.budget import require_count, require_file_size

#: Joint types of the URDF format.
URDF_JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed", "floating", "planar")


@dataclass(frozen=True)
class PreparedURDF:
    """A URDF ready for Pinocchio.

    Attributes:
        text: The URDF with every mesh reference replaced by its confined absolute path.
        path: The file it was read from.
        roots: The folders mesh reads were confined to.
        meshes: The resolved mesh files.
        floating: Whether the tree has a floating or planar joint.
    """

    text: str
    path: Path
    roots: tuple[Path, ...]
    meshes: tuple[Path, ...]
    floating: bool


def prepare_urdf(
    path: str | Path,
    *,
    mesh_roots: Iterable[str | Path] = (),
    package_dirs: Iterable[str | Path] | None = None,
) -> PreparedURDF:
    """Read, check and confine a URDF file.

    Args:
        path: The URDF file.
        mesh_roots: Folders besides the file's own from which meshes may be read.
        package_dirs: Folders searched for ``package://`` references (each inside an allowed
            root; by default the allowed roots).

    Returns:
        The prepared URDF.

    Raises:
        SpecFileError: unreadable, too large, not UTF-8.
        UnsafePath: a mesh outside the allowed roots.
        URDFError: malformed XML or an invalid robot description (the element is named).
    """
    path = Path(path)
    shown = describe_path(path)
    text = read_text(path, "URDF file")
    try:
        root = parse_xml(text, shown)
    except URDFError:
        raise
    except SpecFileError as exc:  # the XML parser's: say it is a URDF problem
        raise URDFError(str(exc)) from None
    if root.tag != "robot":
        raise URDFError(f"{shown}: the root element is <{root.tag}>, expected <robot>")
    resolver = MeshResolver(path.parent, mesh_roots, package_dirs)
    meshes = _confine_meshes(root, resolver, shown)
    floating = _check_tree(root, shown)
    return PreparedURDF(
        text=ET.tostring(root, encoding="unicode"),
        path=path,
        roots=resolver.roots,
        meshes=tuple(meshes),
        floating=floating,
    )


def _confine_meshes(root: ET.Element, resolver: MeshResolver, shown: str) -> list[Path]:
    meshes = []
    for link in root.iter("link"):
        name = link.get("name", "?")
        for kind in ("visual", "collision"):
            for element in link.iter(kind):
                for mesh in element.iter("mesh"):
                    reference = mesh.get("filename")
                    what = f"{shown}: link {quote(name)} {kind} mesh"
                    if reference is None:
                        raise URDFError(f"{what}: <mesh> without a filename")
                    resolved = resolver.resolve(reference, what)
                    _check_mesh_size(resolved, what)
                    mesh.set("filename", str(resolved))
                    meshes.append(resolved)
    return meshes


def _check_mesh_size(path: Path, what: str) -> None:
    """Refuse a mesh file over the mesh size limit without reading it."""
    try:
        size = path.stat().st_size
    except OSError as exc:
        raise URDFError(f"{what}: {describe_path(path)}: cannot read ({exc.strerror})") from None
    require_file_size(size, f"{what} {describe_path(path)}", "mesh_bytes")


def _number_list(text: str | None, count: int, where: str, default: str) -> list[float]:
    values = (default if text is None else text).split()
    try:
        numbers = [float(v) for v in values]
    except ValueError:
        raise URDFError(f"{where}: expected {count} numbers, got {quote(text)}") from None
    if len(numbers) != count:
        raise URDFError(f"{where}: expected {count} numbers, got {quote(text)}")
    if not all(math.isfinite(v) for v in numbers):
        raise URDFError(f"{where}: numbers must be finite, got {quote(text)}")
    return numbers


def _check_tree(root: ET.Element, shown: str) -> bool:
    links = [str(link.get("name") or "") for link in root.findall("link")]
    if not links:
        raise URDFError(f"{shown}: the robot has no <link>")
    require_count(len(links), "links in the URDF", "joints")
    seen: set[str] = set()
    for name in links:
        if not name:
            raise URDFError(f"{shown}: a <link> without a name")
        if name in seen:
            raise URDFError(f"{shown}: two links named {quote(name)}")
        seen.add(name)
    for link in root.findall("link"):
        _check_inertial(link, f"{shown}: link {quote(link.get('name'))}")
    children: dict[str, str] = {}
    floating = False
    joint_names: set[str] = set()
    for joint in root.findall("joint"):
        name = joint.get("name") or "?"
        where = f"{shown}: joint {quote(name)}"
        if name in joint_names:
            raise URDFError(f"{shown}: two joints named {quote(name)}")
        joint_names.add(name)
        kind = joint.get("type")
        if kind not in URDF_JOINT_TYPES:
            raise URDFError(
                f"{where}: unknown type {quote(kind)} (valid: {', '.join(URDF_JOINT_TYPES)})"
            )
        floating |= kind in ("floating", "planar")
        parent_link, child_link = (
            _link_of(joint, role, where, seen) for role in ("parent", "child")
        )
        if child_link in children:
            raise URDFError(
                f"{where}: link {quote(child_link)} is already the child of joint "
                f"{quote(children[child_link])} (a URDF is a tree)"
            )
        children[child_link] = name
        origin = joint.find("origin")
        if origin is not None:
            _number_list(origin.get("xyz"), 3, f"{where} origin xyz", "0 0 0")
            _number_list(origin.get("rpy"), 3, f"{where} origin rpy", "0 0 0")
        if kind in ("revolute", "continuous", "prismatic", "planar"):
            axis = joint.find("axis")
            xyz = _number_list(
                axis.get("xyz") if axis is not None else None, 3, f"{where} axis", "1 0 0"
            )
            if math.hypot(*xyz) < 1e-9:
                raise URDFError(f"{where}: the axis has zero length ({' '.join(map(str, xyz))})")
        limit = joint.find("limit")
        if kind in ("revolute", "prismatic"):
            if limit is None:
                raise URDFError(
                    f"{where}: a {kind} joint needs <limit lower upper effort velocity>"
                )
            lower, upper = (
                _number_list(limit.get(key), 1, f"{where} limit {key}", "0")[0]
                for key in ("lower", "upper")
            )
            if lower > upper:
                raise URDFError(f"{where}: limit lower {lower:g} is above upper {upper:g}")
        if limit is not None:
            for key in ("effort", "velocity"):
                value = _number_list(limit.get(key), 1, f"{where} limit {key}", "0")[0]
                if value < 0:
                    raise URDFError(f"{where}: limit {key} {value:g} is negative")
    roots = [name for name in links if name not in children]
    if len(roots) != 1:
        if not roots:
            raise URDFError(f"{shown}: the joints form a loop (no root link)")
        raise URDFError(
            f"{shown}: {len(roots)} root links ({', '.join(quote(r) for r in roots[:4])}); a "
            "URDF is one tree"
        )
    _check_reachable(roots[0], root, children, shown)
    return floating


def _check_inertial(link: ET.Element, where: str) -> None:
    """A link's mass is a finite number ≥ 0 and its inertia six finite numbers."""
    inertial = link.find("inertial")
    if inertial is None:
        return
    mass = inertial.find("mass")
    if mass is not None:
        value = _number_list(mass.get("value"), 1, f"{where} mass", "0")[0]
        if value < 0:
            raise URDFError(f"{where}: mass {value:g} kg is negative")
    inertia = inertial.find("inertia")
    if inertia is not None:
        for key in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz"):
            _number_list(inertia.get(key), 1, f"{where} inertia {key}", "0")


def _link_of(joint: ET.Element, role: str, where: str, links: set[str]) -> str:
    """The link named by a joint's ``<parent>`` or ``<child>``, which must be a link."""
    element = joint.find(role)
    link = element.get("link") if element is not None else None
    if link is None:
        raise URDFError(f"{where}: no <{role} link=...>")
    if link not in links:
        raise URDFError(f"{where}: {role} link {quote(link)} is not a <link> of the robot")
    return link


def _check_reachable(base: str, root: ET.Element, children: dict[str, str], shown: str) -> None:
    """Every link hangs from the root (a loop among the others would leave them detached)."""
    parent_of: dict[str, str] = {}
    for joint in root.findall("joint"):
        child, parent = joint.find("child"), joint.find("parent")
        if child is not None and parent is not None:  # checked by _check_tree
            parent_of[str(child.get("link"))] = str(parent.get("link"))
    for link in children:
        steps, node = 0, link
        while node != base:
            node = parent_of[node]
            steps += 1
            if steps > len(parent_of):
                raise URDFError(f"{shown}: the joints form a loop through link {quote(link)}")


__all__ = ["URDF_JOINT_TYPES", "PreparedURDF", "prepare_urdf"]
