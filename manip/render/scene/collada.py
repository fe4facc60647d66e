"""COLLADA (``.dae``) meshes read into triangle buffers, one per material.

MeshCat's viewer can parse a COLLADA file itself (``_meshfile_object``), but it merges the
file's meshes into one geometry with one group per *mesh*, so a mesh with several materials (as
in example-robot-data's UR arms: housing and blue cap in one file) loses its parts: only the
single-material meshes are drawn. Reading the file here, with its node transforms, and sending
one indexed triangle buffer per material (float32 positions and normals, uint32 indices) draws
every part in its own colour, and the page is smaller and quicker to open than with the XML.

Supported: ``<triangles>``, ``<polylist>`` and ``<polygons>`` (fans), ``<vertices>`` and
``<source>`` accessors with any stride, nested ``<node>`` with ``<matrix>``, ``<translate>``,
``<rotate>`` and ``<scale>``, ``<instance_node>``, ``<bind_material>``, the ``<unit>``, and the
diffuse colour of Phong/Lambert/Blinn effects (textured effects are drawn light grey). The
``<up_axis>`` is ignored, as robot description tools (and MeshCat) do.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from manip.errors import ColladaError, SpecFileError
from manip.safety import describe_path, parse_xml, read_bytes

#: Colour of a material whose diffuse term is a texture or missing.
DEFAULT_RGBA = (0.82, 0.82, 0.82, 1.0)


@dataclass
class MeshPart:
    """The triangles of one material.

    Attributes:
        material: Material id (or symbol) in the file.
        rgba: Diffuse colour in [0, 1].
        positions: Vertices ``(N, 3)`` [m] (unit applied), float32.
        normals: Unit normals ``(N, 3)``, float32, or ``None``.
        indices: Triangles ``(M, 3)``, uint32.
    """

    material: str
    rgba: tuple[float, float, float, float]
    positions: np.ndarray
    normals: np.ndarray | None
    indices: np.ndarray


def read_collada(path: str | Path) -> list[MeshPart]:
    """The triangles of a COLLADA file grouped by material, in the file's frame [m].

    Raises:
        ColladaError: not COLLADA, or nothing this reader can draw.
    """
    try:
        text = read_bytes(path, "mesh", limit_name="mesh_bytes").decode("utf-8", "replace")
        root = parse_xml(text, describe_path(path))
    except SpecFileError as exc:
        raise ColladaError(str(exc)) from None
    ns = root.tag[: root.tag.index("}") + 1] if root.tag.startswith("{") else ""
    if not root.tag.endswith("COLLADA"):
        raise ColladaError(f"{path}: not a COLLADA file")
    reader = _Reader(root, ns)
    parts = reader.parts()
    if not parts:
        raise ColladaError(f"{path}: no triangles")
    return parts


class _Reader:
    def __init__(self, root: ET.Element, ns: str) -> None:
        self.root, self.ns = root, ns
        self.ids = {e.get("id"): e for e in root.iter() if e.get("id")}
        unit = root.find(f"{ns}asset/{ns}unit")
        self.unit = float(unit.get("meter", "1")) if unit is not None else 1.0
        self.chunks: dict[str, list[tuple[np.ndarray, np.ndarray | None, np.ndarray]]] = {}
        self.colors: dict[str, tuple[float, float, float, float]] = {}

    def q(self, tag: str) -> str:
        return f"{self.ns}{tag}"

    def parts(self) -> list[MeshPart]:
        scene = self.root.find(f"{self.ns}scene/{self.ns}instance_visual_scene")
        if scene is not None:
            visual = self.ids.get(scene.get("url", "").lstrip("#"))
        else:
            visual = self.root.find(f"{self.ns}library_visual_scenes/{self.ns}visual_scene")
        if visual is None:
            raise ColladaError("no visual scene")
        top = np.diag([self.unit, self.unit, self.unit, 1.0])
        for node in visual.findall(self.q("node")):
            self.node(node, top, 0)
        out = []
        for material, chunks in self.chunks.items():
            positions, normals, indices, offset = [], [], [], 0
            for p, n, i in chunks:
                positions.append(p)
                normals.append(n)
                indices.append(i + offset)
                offset += len(p)
            given = [n for n in normals if n is not None]
            has_normals = len(given) == len(normals)
            out.append(
                MeshPart(
                    material=material,
                    rgba=self.colors.get(material, DEFAULT_RGBA),
                    positions=np.vstack(positions).astype(np.float32),
                    normals=np.vstack(given).astype(np.float32) if has_normals else None,
                    indices=np.vstack(indices).astype(np.uint32),
                )
            )
        return out

    # ------------------------------------------------------------------ scene graph
    def node(self, node: ET.Element, parent: np.ndarray, depth: int) -> None:
        if depth > 64:
            raise ColladaError("node hierarchy too deep (a cycle?)")
        T = parent @ self.transform(node)
        for child in node:
            tag = child.tag[len(self.ns) :]
            if tag == "node":
                self.node(child, T, depth + 1)
            elif tag == "instance_node":
                target = self.ids.get(child.get("url", "").lstrip("#"))
                if target is not None:
                    self.node(target, T, depth + 1)
            elif tag == "instance_geometry":
                self.geometry(child, T)

    def transform(self, node: ET.Element) -> np.ndarray:
        T = np.eye(4)
        for child in node:
            tag = child.tag[len(self.ns) :]
            values = np.array((child.text or "").split(), dtype=float)
            if tag == "matrix" and values.size == 16:
                M = values.reshape(4, 4)
            elif tag == "translate" and values.size == 3:
                M = np.eye(4)
                M[:3, 3] = values
            elif tag == "scale" and values.size == 3:
                M = np.diag([*values, 1.0])
            elif tag == "rotate" and values.size == 4:
                M = np.eye(4)
                M[:3, :3] = _axis_angle(values[:3], math.radians(values[3]))
            else:
                continue
            T = T @ M
        return T

    # ------------------------------------------------------------------ geometry
    def geometry(self, instance: ET.Element, T: np.ndarray) -> None:
        geometry = self.ids.get(instance.get("url", "").lstrip("#"))
        if geometry is None:
            return
        mesh = geometry.find(self.q("mesh"))
        if mesh is None:
            return
        bound = {
            m.get("symbol"): m.get("target", "").lstrip("#")
            for m in instance.iter(self.q("instance_material"))
        }
        vertices = {
            v.get("id"): v.find(f"{self.ns}input[@semantic='POSITION']")
            for v in mesh.findall(self.q("vertices"))
        }
        R = T[:3, :3]
        normal_matrix = np.linalg.inv(R).T
        for primitive in mesh:
            tag = primitive.tag[len(self.ns) :]
            if tag not in ("triangles", "polylist", "polygons"):
                continue
            inputs = primitive.findall(self.q("input"))
            if not inputs:
                continue
            stride = 1 + max(int(i.get("offset", "0")) for i in inputs)
            raw = self.indices(primitive, tag, stride)
            if raw is None or raw.size == 0:
                continue
            position = normal = None
            for i in inputs:
                semantic, offset = i.get("semantic"), int(i.get("offset", "0"))
                source = i.get("source", "").lstrip("#")
                if semantic == "VERTEX":
                    link = vertices.get(source)
                    if link is not None:
                        position = (self.source(link.get("source", "").lstrip("#")), offset)
                elif semantic == "NORMAL":
                    normal = (self.source(source), offset)
            if position is None:
                continue
            corners = raw.reshape(-1, stride)
            keys = corners[:, [position[1]] + ([normal[1]] if normal else [])]
            unique, inverse = np.unique(keys, axis=0, return_inverse=True)
            points = position[0][unique[:, 0]] @ R.T + T[:3, 3]
            normals = None
            if normal is not None:
                n = normal[0][unique[:, 1]] @ normal_matrix.T
                length = np.linalg.norm(n, axis=1, keepdims=True)
                normals = n / np.where(length > 0, length, 1.0)
            faces = np.asarray(inverse, dtype=np.int64).reshape(-1, 3)
            if np.linalg.det(R) < 0:  # a mirroring transform flips the winding
                faces = faces[:, ::-1]
            symbol = primitive.get("material", "")
            material = bound.get(symbol, symbol)
            self.chunks.setdefault(material, []).append((points, normals, faces))
            if material not in self.colors:
                self.colors[material] = self.color(material)

    def indices(self, primitive: ET.Element, tag: str, stride: int) -> np.ndarray | None:
        """Corner indices of the triangles, ``stride`` per corner (polygons as fans)."""
        if tag == "triangles":
            p = primitive.find(self.q("p"))
            return None if p is None else np.array((p.text or "").split(), dtype=np.int64)
        if tag == "polylist":
            p, vcount = primitive.find(self.q("p")), primitive.find(self.q("vcount"))
            if p is None or vcount is None:
                return None
            flat = np.array((p.text or "").split(), dtype=np.int64).reshape(-1, stride)
            counts = np.array((vcount.text or "").split(), dtype=np.int64)
            return _fans(flat, counts).ravel()
        polygons = [
            np.array((p.text or "").split(), dtype=np.int64).reshape(-1, stride)
            for p in primitive.findall(self.q("p"))
        ]
        if not polygons:
            return None
        counts = np.array([len(p) for p in polygons])
        return _fans(np.vstack(polygons), counts).ravel()

    def source(self, source_id: str) -> np.ndarray:
        source = self.ids.get(source_id)
        if source is None:
            raise ColladaError(f"missing source {source_id!r}")
        array = source.find(self.q("float_array"))
        accessor = source.find(f"{self.ns}technique_common/{self.ns}accessor")
        if array is None:
            raise ColladaError(f"source {source_id!r} has no float_array")
        values = np.array((array.text or "").split(), dtype=float)
        stride = int(accessor.get("stride", "3")) if accessor is not None else 3
        offset = int(accessor.get("offset", "0")) if accessor is not None else 0
        count = (values.size - offset) // stride
        return values[offset : offset + count * stride].reshape(count, stride)[:, :3]

    def color(self, material_id: str) -> tuple[float, float, float, float]:
        material = self.ids.get(material_id)
        if material is None:
            return DEFAULT_RGBA
        instance = material.find(self.q("instance_effect"))
        effect = self.ids.get(instance.get("url", "").lstrip("#")) if instance is not None else None
        if effect is None:
            return DEFAULT_RGBA
        for diffuse in effect.iter(self.q("diffuse")):
            color = diffuse.find(self.q("color"))
            if color is not None:
                values = [float(v) for v in (color.text or "").split()]
                if len(values) >= 3:
                    rgba = [min(1.0, max(0.0, v)) for v in values[:3]] + [1.0]
                    return (rgba[0], rgba[1], rgba[2], rgba[3])
        return DEFAULT_RGBA


def _fans(corners: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """Triangle fans ``(T, 3, stride)`` of polygons given corner by corner."""
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    first, second, third = [], [], []
    for start, n in zip(starts, counts):
        if n < 3:
            continue
        k = np.arange(1, n - 1)
        first.append(np.full(n - 2, start))
        second.append(start + k)
        third.append(start + k + 1)
    if not first:
        return np.zeros((0, 3, corners.shape[1]), dtype=np.int64)
    a, b, c = np.concatenate(first), np.concatenate(second), np.concatenate(third)
    return np.stack([corners[a], corners[b], corners[c]], axis=1)


def _axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    norm = float(np.linalg.norm(axis))
    if norm == 0:
        return np.eye(3)
    x, y, z = axis / norm
    c, s = math.cos(angle), math.sin(angle)
    C = 1 - c
    return np.array(
        [
            [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
        ]
    )
