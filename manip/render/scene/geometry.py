"""MeshCat objects for scenes: coal geometry, mesh files, triads, labels, clouds, lines.

Every function returns ``meshcat.geometry`` objects (or lists of named parts), built from the
classes meshcat-python ships; :class:`Part` adds the one thing they lack, a correct intrinsic
transform (meshcat's ``Object.lower`` writes its matrix row-major while three.js reads it
column-major, harmless only for the diagonal matrices meshcat itself uses).

Conventions: three.js cylinders and cones run along their local y axis, coal's along z; the
intrinsic ``R_x(+90°)`` here maps one onto the other.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from functools import lru_cache
from pathlib import Path
from typing import Any

import coal
import meshcat.geometry as mg
import numpy as np
import pinocchio as pin
import umsgpack

from manip.errors import ColladaError
from manip.render.scene.collada import MeshPart, read_collada
from manip.safety import confine, quote, read_bytes
from manip.spatial import FloatArray

#: ``R_x(+90°)``: three.js's y axis (cylinders, cones) onto coal's z axis.
Y_TO_Z = np.array([[1.0, 0, 0, 0], [0, 0, -1.0, 0], [0, 1.0, 0, 0], [0, 0, 0, 1.0]])

RGBA = tuple[float, float, float, float]


def color_int(rgb: Any) -> int:
    """``0xRRGGBB`` from three floats in [0, 1]."""
    r, g, b = (min(255, max(0, int(round(255 * float(c))))) for c in list(rgb)[:3])
    return (r << 16) | (g << 8) | b


def column_major(T: FloatArray) -> list[float]:
    """A 4×4 matrix as the 16 column-major floats three.js expects."""
    return [float(v) for v in np.asarray(T, dtype=float).T.ravel()]


def phong(rgba: Any, opacity: float | None = None, **extra: Any) -> mg.MeshPhongMaterial:
    """A Phong material of colour ``rgba`` (its alpha, or ``opacity``, sets the transparency).

    Transparent materials do not write depth, so what lies behind them stays visible.
    """
    alpha = float(list(rgba)[3]) if len(list(rgba)) > 3 else 1.0
    alpha = alpha if opacity is None else float(opacity)
    props: dict[str, Any] = {"shininess": 40, "specular": 0x2A2A2A}
    if alpha < 1.0:
        props["depthWrite"] = False
    props.update(extra)
    return mg.MeshPhongMaterial(
        color=color_int(rgba), opacity=alpha, transparent=alpha < 1.0, **props
    )


class Part(mg.Object):
    """A meshcat object with an intrinsic transform ``matrix`` (4×4, written column-major)."""

    def __init__(
        self,
        geometry: Any,
        material: Any,
        kind: str = "Mesh",
        matrix: FloatArray | None = None,
        **props: Any,
    ) -> None:
        super().__init__(geometry, material)
        self._type = kind
        self.matrix = np.eye(4) if matrix is None else np.asarray(matrix, dtype=float)
        self.props = props

    def lower(self) -> dict[str, Any]:
        data: dict[str, Any] = {
            "metadata": {"version": 4.5, "type": "Object"},
            "geometries": [],
            "materials": [],
            "object": {
                "uuid": self.uuid,
                "type": self._type,
                "material": self.material.uuid,
                "matrix": column_major(self.matrix),
                **self.props,
            },
        }
        if self.geometry is not None:
            data["object"]["geometry"] = self.geometry.uuid
            self.geometry.lower_in_object(data)
        self.material.lower_in_object(data)
        return data


class MeshFileObject(mg.SceneElement):
    """A COLLADA file drawn with its own materials (MeshCat's ``_meshfile_object``)."""

    def __init__(self, text: str, matrix: FloatArray) -> None:
        super().__init__()
        self.text = text
        self.matrix = matrix

    def lower(self) -> dict[str, Any]:
        return {
            "metadata": {"version": 4.5, "type": "Object"},
            "geometries": [],
            "materials": [],
            "object": {
                "uuid": self.uuid,
                "type": "_meshfile_object",
                "format": "dae",
                "data": self.text,
                "resources": {},
                "matrix": column_major(self.matrix),
            },
        }


class MeshFileGeometry(mg.Geometry):
    """A mesh file's contents as a geometry (MeshCat's ``_meshfile_geometry``: obj, dae, stl)."""

    def __init__(self, contents: Any, mesh_format: str) -> None:
        super().__init__()
        self.contents = contents
        self.mesh_format = mesh_format

    def lower(self, object_data: Any) -> dict[str, Any]:
        return {
            "type": "_meshfile_geometry",
            "uuid": self.uuid,
            "format": self.mesh_format,
            "data": self.contents,
        }


class TextTexture(mg.Texture):
    """Text drawn on a 256×256 canvas by the viewer (MeshCat's ``_text`` texture)."""

    def __init__(self, text: str, font_size: int = 110, font_face: str = "sans-serif") -> None:
        super().__init__()
        self.text = text
        self.font_size = font_size
        self.font_face = font_face

    def lower(self, object_data: Any) -> dict[str, Any]:
        return {
            "uuid": self.uuid,
            "type": "_text",
            "text": self.text,
            "font_size": self.font_size,
            "font_face": self.font_face,
        }


class SpriteMaterial(mg.Material):
    """A camera-facing sprite's material with a texture, drawn over everything."""

    def __init__(self, texture: mg.Texture) -> None:
        super().__init__()
        self.texture = texture

    def lower(self, object_data: Any) -> dict[str, Any]:
        return {
            "uuid": self.uuid,
            "type": "SpriteMaterial",
            "map": self.texture.lower_in_object(object_data),
            "transparent": True,
            "depthTest": False,
            "depthWrite": False,
            "sizeAttenuation": True,
        }


class PointsMaterial(mg.Material):
    """Points coloured per vertex, with a size [m] (or [px] without attenuation)."""

    def __init__(
        self,
        size: float,
        opacity: float = 1.0,
        attenuate: bool = True,
        color: int = 0xFFFFFF,
        vertex_colors: bool = True,
    ) -> None:
        super().__init__()
        self.size = size
        self.opacity = opacity
        self.attenuate = attenuate
        self.color = color
        self.vertex_colors = vertex_colors

    def lower(self, object_data: Any) -> dict[str, Any]:
        return {
            "uuid": self.uuid,
            "type": "PointsMaterial",
            "color": self.color,
            "size": float(self.size),
            "sizeAttenuation": bool(self.attenuate),
            "vertexColors": bool(self.vertex_colors),
            "transparent": self.opacity < 1.0,
            "opacity": float(self.opacity),
            "depthWrite": self.opacity >= 1.0,
        }


class BufferGeometry(mg.Geometry):
    """Vertex positions (float32) and optional colours (uint8, normalised) for points/lines."""

    def __init__(self, positions: FloatArray, colors: np.ndarray | None = None) -> None:
        super().__init__()
        self.positions = np.ascontiguousarray(positions, dtype=np.float32)
        self.colors = None if colors is None else np.ascontiguousarray(colors, dtype=np.uint8)

    def lower(self, object_data: Any) -> dict[str, Any]:
        attributes = {
            "position": {
                "itemSize": 3,
                "type": "Float32Array",
                "array": umsgpack.Ext(0x17, self.positions.tobytes()),
                "normalized": False,
            }
        }
        if self.colors is not None:
            attributes["color"] = {
                "itemSize": 3,
                "type": "Uint8Array",
                "array": umsgpack.Ext(0x12, self.colors.tobytes()),
                "normalized": True,
            }
        return {"uuid": self.uuid, "type": "BufferGeometry", "data": {"attributes": attributes}}


class TriangleBuffer(mg.Geometry):
    """Indexed triangles: float32 positions, int8 normals (normalised), uint16/uint32 indices.

    The int8 normals and 16-bit indices (for meshes of fewer than 65 536 vertices) make the
    example-robot-data meshes ≈ 40 % smaller than float32 buffers, at a normal error below 0.5°.
    """

    def __init__(
        self, positions: np.ndarray, normals: np.ndarray | None, faces: np.ndarray
    ) -> None:
        super().__init__()
        self.positions = np.ascontiguousarray(positions, dtype=np.float32)
        self.normals = None
        if normals is not None:
            self.normals = np.ascontiguousarray(
                np.clip(np.round(np.asarray(normals) * 127), -127, 127), dtype=np.int8
            )
        small = len(self.positions) < 65536
        self.faces = np.ascontiguousarray(faces, dtype=np.uint16 if small else np.uint32)

    def lower(self, object_data: Any) -> dict[str, Any]:
        attributes: dict[str, Any] = {
            "position": {
                "itemSize": 3,
                "type": "Float32Array",
                "array": umsgpack.Ext(0x17, self.positions.tobytes()),
                "normalized": False,
            }
        }
        if self.normals is not None:
            attributes["normal"] = {
                "itemSize": 3,
                "type": "Int8Array",
                "array": umsgpack.Ext(0x11, self.normals.tobytes()),
                "normalized": True,
            }
        small = self.faces.dtype == np.uint16
        index = {
            "itemSize": 1,
            "type": "Uint16Array" if small else "Uint32Array",
            "array": umsgpack.Ext(0x14 if small else 0x16, self.faces.tobytes()),
            "normalized": False,
        }
        return {
            "uuid": self.uuid,
            "type": "BufferGeometry",
            "data": {"attributes": attributes, "index": index},
        }


@lru_cache(maxsize=64)
def _collada(path: str, mtime: float) -> tuple[MeshPart, ...]:
    return tuple(read_collada(path))


# ---------------------------------------------------------------------- robot geometry
def geometry_parts(
    obj: pin.GeometryObject,
    rgba: Any | None = None,
    opacity: float | None = None,
    roots: Sequence[Path] = (),
) -> list[tuple[str, Any]]:
    """The meshcat objects that draw one Pinocchio geometry object, in its own frame.

    Primitives (box, sphere, cylinder, cone, capsule, ellipsoid) become three.js geometries. A
    COLLADA file is read here (:mod:`manip.render.scene.collada`) into one triangle buffer per
    material, in the material's colour unless the URDF overrides it or a colour is given (a
    file this reader cannot handle is embedded as it is, for the viewer's own loader); ``.stl``
    and ``.obj`` files are embedded as they are; any other coal mesh or convex is sent as
    triangles.

    Args:
        obj: The geometry object (``meshScale``, ``meshColor``, ``overrideMaterial`` apply).
        rgba: Colour replacing the object's own.
        opacity: Opacity replacing the colour's alpha.
        roots: The folders mesh files may be read from (the robot's ``mesh_roots``); empty
            for geometry built in Python.

    Returns:
        ``[(part name, object)]``; empty, with a warning, for a shape that cannot be drawn.

    Raises:
        UnsafePath: a mesh file outside ``roots``.
    """
    geom = obj.geometry
    color = obj.meshColor if rgba is None else rgba
    material = phong(color, opacity)
    if isinstance(geom, coal.Box):
        return [("shape", Part(mg.Box([float(2 * v) for v in geom.halfSide]), material))]
    if isinstance(geom, coal.Sphere):
        return [("shape", Part(mg.Sphere(float(geom.radius)), material))]
    if isinstance(geom, coal.Ellipsoid):
        radii = np.asarray(geom.radii, dtype=float)
        return [("shape", Part(mg.Sphere(1.0), material, matrix=np.diag([*radii, 1.0])))]
    if isinstance(geom, coal.Cylinder):
        cylinder = mg.Cylinder(float(2 * geom.halfLength), float(geom.radius))
        return [("shape", Part(cylinder, material, matrix=Y_TO_Z))]
    if isinstance(geom, coal.Cone):
        cone = mg.Cylinder(
            float(2 * geom.halfLength), radiusTop=0.0, radiusBottom=float(geom.radius)
        )
        return [("shape", Part(cone, material, matrix=Y_TO_Z))]
    if isinstance(geom, coal.Capsule):
        h, r = float(geom.halfLength), float(geom.radius)
        caps = []
        for name, z in (("cap_a", -h), ("cap_b", h)):
            T = np.eye(4)
            T[2, 3] = z
            caps.append((name, Part(mg.Sphere(r), material, matrix=T)))
        return [("body", Part(mg.Cylinder(2 * h, r), material, matrix=Y_TO_Z)), *caps]
    path = mesh_file(obj, roots)
    scale = np.diag([*np.asarray(obj.meshScale, dtype=float), 1.0])
    if path is not None:
        suffix = path.suffix.lower()
        if suffix == ".dae":
            try:
                meshes = _collada(str(path), path.stat().st_mtime)
            except ColladaError:  # let the viewer's own COLLADA loader try
                meshes = ()
            if meshes:
                own = rgba is None and not obj.overrideMaterial
                return [
                    (
                        f"part{k}",
                        Part(
                            TriangleBuffer(m.positions, m.normals, m.indices),
                            phong(m.rgba if own else color, opacity),
                            matrix=scale,
                        ),
                    )
                    for k, m in enumerate(meshes)
                ]
            if rgba is None and opacity is None and not obj.overrideMaterial:
                return [("mesh", MeshFileObject(_mesh_text(path), scale))]
        if suffix == ".stl":
            contents: Any = umsgpack.Ext(0x12, read_bytes(path, "mesh", limit_name="mesh_bytes"))
        else:
            contents = _mesh_text(path)
        return [("mesh", Part(MeshFileGeometry(contents, suffix[1:]), material, matrix=scale))]
    triangles = _triangles(geom)
    if triangles is not None:
        vertices, faces = triangles
        return [("mesh", Part(mg.TriangularMeshGeometry(vertices, faces), material))]
    warnings.warn(
        f"scene: geometry {obj.name!r} ({type(geom).__name__}) cannot be drawn; left out",
        UserWarning,
        stacklevel=3,
    )
    return []


def mesh_file(obj: pin.GeometryObject, roots: Sequence[Path] = ()) -> Path | None:
    """The ``.dae``, ``.stl`` or ``.obj`` file a geometry object is drawn from, if any (Pinocchio
    writes ``CYLINDER``, ``BOX``, … there for primitives).

    Raises:
        UnsafePath: the file lies outside ``roots`` (when roots are given).
    """
    if not obj.meshPath:
        return None
    path = Path(obj.meshPath)
    if path.suffix.lower() not in (".dae", ".stl", ".obj"):
        return None
    if roots:
        path = confine(path, roots, f"geometry {quote(obj.name)} mesh")
    return path if path.is_file() else None


def _mesh_text(path: Path) -> str:
    """A text mesh file (COLLADA, OBJ), bounded in size."""
    data = read_bytes(path, "mesh", limit_name="mesh_bytes")
    return data.decode("utf-8", errors="replace")


def _triangles(geom: Any) -> tuple[np.ndarray, np.ndarray] | None:
    """Vertices and faces of a coal BVH mesh or convex, else ``None``."""
    if isinstance(geom, coal.BVHModelBase):
        count, get_face, vertices = geom.num_tris, geom.tri_indices, geom.vertices
    elif isinstance(geom, coal.ConvexBase):
        count, get_face, vertices = geom.num_polygons, geom.polygons, geom.points
    else:
        return None
    if count == 0:
        return None
    faces = np.array([[get_face(k)[i] for i in range(3)] for k in range(count)], dtype=np.uint32)
    return np.asarray(vertices(), dtype=np.float32), faces


def local_corners(obj: pin.GeometryObject) -> np.ndarray:
    """Corners ``(8, 3)`` [m] of a geometry's bounding box in its own frame (mesh scale applied)."""
    geom = obj.geometry
    try:
        geom.computeLocalAABB()
        lo, hi = np.asarray(geom.aabb_local.min_), np.asarray(geom.aabb_local.max_)
    except (AttributeError, RuntimeError):
        return np.zeros((1, 3))
    if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
        return np.zeros((1, 3))
    scale = np.asarray(obj.meshScale, dtype=float) if obj.meshPath else np.ones(3)
    grid = np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)], dtype=float)
    return (lo + grid * (hi - lo)) * scale


# ---------------------------------------------------------------------- markers
def triad_parts(length: float, opacity: float = 1.0) -> list[tuple[str, Part]]:
    """A frame triad: red x, green y, blue z arrows of ``length`` [m] and a grey origin ball."""
    shaft, head = 0.8 * length, 0.2 * length
    r_shaft, r_head = 0.035 * length, 0.085 * length
    colors = {"x": (0.86, 0.16, 0.16), "y": (0.18, 0.68, 0.24), "z": (0.16, 0.36, 0.9)}
    # Rotations taking three.js's y axis onto x, y and z.
    rotations = {
        "x": np.array([[0.0, 1, 0], [-1, 0, 0], [0, 0, 1]]),
        "y": np.eye(3),
        "z": Y_TO_Z[:3, :3],
    }
    parts: list[tuple[str, Part]] = []
    for axis, R in rotations.items():
        material = phong((*colors[axis], 1.0), opacity)
        direction = R @ np.array([0.0, 1.0, 0.0])
        T = np.eye(4)
        T[:3, :3] = R
        T[:3, 3] = direction * shaft / 2
        parts.append((f"{axis}_shaft", Part(mg.Cylinder(shaft, r_shaft), material, matrix=T)))
        T = T.copy()
        T[:3, 3] = direction * (shaft + head / 2)
        cone = mg.Cylinder(head, radiusTop=0.0, radiusBottom=r_head)
        parts.append((f"{axis}_head", Part(cone, material, matrix=T)))
    parts.append(
        ("origin", Part(mg.Sphere(1.6 * r_shaft), phong((0.45, 0.45, 0.45, 1.0), opacity)))
    )
    return parts


def label(text: str, height: float, offset: FloatArray | None = None) -> Part:
    """A camera-facing text label about ``height`` [m] tall, centred at ``offset`` [m]."""
    T = np.diag([2.6 * height, 2.6 * height, 1.0, 1.0])
    if offset is not None:
        T[:3, 3] = offset
    return Part(None, SpriteMaterial(TextTexture(text)), kind="Sprite", matrix=T)


def points(
    positions: FloatArray,
    colors: np.ndarray | None,
    size: float,
    *,
    opacity: float = 1.0,
    attenuate: bool = True,
    color: Any = (0.5, 0.5, 0.5),
) -> Part:
    """A point cloud (``(N, 3)`` positions [m], ``(N, 3)`` uint8 colours or one ``color``)."""
    material = PointsMaterial(
        size,
        opacity,
        attenuate,
        color=color_int(color) if colors is None else 0xFFFFFF,
        vertex_colors=colors is not None,
    )
    return Part(BufferGeometry(positions, colors), material, kind="Points")


def line(positions: FloatArray, rgb: Any) -> Part:
    """A polyline through ``(N, 3)`` positions [m]."""
    material = mg.LineBasicMaterial(color=color_int(rgb))
    return Part(BufferGeometry(positions), material, kind="Line")


def sphere(radius: float, rgba: Any, opacity: float | None = None) -> Part:
    """A ball of ``radius`` [m]."""
    return Part(mg.Sphere(float(radius)), phong(rgba, opacity))


def ellipsoid(radii: FloatArray, rgba: Any, opacity: float | None = None) -> Part:
    """An ellipsoid with semi-axes ``radii`` [m] along its local x, y, z."""
    radii = np.maximum(np.asarray(radii, dtype=float), 1e-6)
    return Part(mg.Sphere(1.0), phong(rgba, opacity), matrix=np.diag([*radii, 1.0]))


def segment(
    a: FloatArray, b: FloatArray, radius: float, rgba: Any, opacity: float | None = None
) -> Part | None:
    """A cylinder of ``radius`` [m] from point ``a`` to point ``b`` (world placement in its
    intrinsic matrix), or ``None`` when the points coincide."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    d = b - a
    length = float(np.linalg.norm(d))
    if length < 1e-9:
        return None
    y = d / length
    helper = np.array([1.0, 0, 0]) if abs(y[0]) < 0.9 else np.array([0, 0, 1.0])
    x = np.cross(y, helper)
    x /= np.linalg.norm(x)
    z = np.cross(x, y)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x, y, z])
    T[:3, 3] = (a + b) / 2
    return Part(mg.Cylinder(length, radius), phong(rgba, opacity), matrix=T)
