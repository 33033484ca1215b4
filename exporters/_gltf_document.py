"""The glTF document being built: its binary buffer, accessors, meshes, nodes, channels, output.

Data model: pygltflib's dataclasses, which mirror the glTF 2.0 specification.
"""

from __future__ import annotations

import math
import struct
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any
from urllib.parse import quote

import numpy as np
import pygltflib as g
from meshgen.exporters import _gltf_draco
from meshgen.exporters._gltf_draco import DracoOptions

from meshgen import __version__, geometry
from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh

# glTF enumerations (glTF 2.0 specification, section 5: accessor.componentType, bufferView.target,
# sampler filters and wraps)
FLOAT, UNSIGNED_SHORT, UNSIGNED_INT = 5126, 5123, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
LINEAR_FILTER, REPEAT = 9729, 10497
#: Custom vertex attribute (application-specific attributes start with "_", glTF 2.0 3.7.2.1)
#: holding the original lower-left v where 1 - (1 - v) does not give v back in float32, so
#: that meshgen's reader returns the identical uvs. Other readers ignore it.
EXACT_V_ATTRIBUTE = "_MESHGEN_V"

GLB_MAGIC, GLB_JSON, GLB_BIN = b"glTF", 0x4E4F534A, 0x004E4942


def floats(values: Any) -> list[float]:
    return [float(v) for v in np.asarray(values, dtype=np.float64).reshape(-1)]


def unit01(values: Any) -> list[float]:
    return [min(max(v, 0.0), 1.0) for v in floats(values)]



def upper_left(uvs: np.ndarray) -> np.ndarray:
    """Lower-left uvs (meshgen's, OpenGL's) as glTF's, whose (0, 0) is the upper-left."""
    flipped = np.empty_like(uvs)
    flipped[:, 0] = uvs[:, 0]
    np.subtract(np.float32(1.0), uvs[:, 1], out=flipped[:, 1])
    return flipped


def gltf_quaternion(q: Any) -> list[float]:
    """A quaternion (x, y, z, w) as glTF writes it: unit length, w >= 0."""
    q = np.asarray(q, dtype=np.float64)
    if q[3] < 0:
        q = -q
    return floats(q / np.linalg.norm(q))


@dataclass
class ImageFile:
    """An image to write beside a .gltf: its file name (the uri is that, percent-encoded)."""

    name: str
    data: bytes


@dataclass
class Document:
    """A glTF document under construction: the pygltflib model and the binary buffer's pieces.

    Pieces are kept as they are (NumPy arrays are not copied into one blob) and written one
    after another, each starting on a 4-byte boundary. With `draco`, each primitive's
    geometry is one KHR_draco_mesh_compression bufferView instead of one per attribute.
    """

    embed_images: bool = True
    draco: DracoOptions | None = None
    name_image: Callable[[str, bytes], str] | None = None
    gltf: g.GLTF2 = field(default_factory=lambda: g.GLTF2(
        asset=g.Asset(generator=f"meshgen {__version__}", version="2.0")
    ))
    pieces: list[memoryview] = field(default_factory=list)
    length: int = 0
    image_files: list[ImageFile] = field(default_factory=list)
    _mesh_attributes: dict[int, tuple[dict[str, int], int]] = field(default_factory=dict)
    _draco_extensions: dict[int, dict] = field(default_factory=dict)
    _time_accessors: dict[bytes, int] = field(default_factory=dict)
    images: dict[str, int] = field(default_factory=dict)
    materials: dict[tuple, int] = field(default_factory=dict)
    _gltf_meshes: dict[tuple, int] = field(default_factory=dict)
    sampler: int | None = None

    # -- binary ---------------------------------------------------------------------
    def _append(self, data: bytes | np.ndarray) -> tuple[int, int]:
        pad = -self.length % 4
        if pad:
            self.pieces.append(memoryview(bytes(pad)))
            self.length += pad
        if isinstance(data, np.ndarray):
            view = memoryview(np.ascontiguousarray(data)).cast("B")
        else:
            view = memoryview(data).cast("B")
        offset = self.length
        self.pieces.append(view)
        self.length += view.nbytes
        return offset, view.nbytes

    def buffer_view(self, data: bytes | np.ndarray, target: int | None = None) -> int:
        """Append data as a new bufferView (4-byte aligned); returns its index."""
        offset, length = self._append(data)
        self.gltf.bufferViews.append(
            g.BufferView(buffer=0, byteOffset=offset, byteLength=length, target=target)
        )
        return len(self.gltf.bufferViews) - 1

    def accessor(
        self,
        array: np.ndarray,
        kind: str,
        target: int | None = None,
        label: str = "data",
        bounds: bool = False,
    ) -> int:
        """Append a float32 or unsigned-int array as a bufferView + accessor.

        `bounds` writes min/max (required for POSITION and animation inputs, glTF 2.0
        3.6.2.5); float data is refused when it is not finite.
        """
        if array.dtype == np.float32:
            component = FLOAT
        elif array.dtype == np.uint16:
            component = UNSIGNED_SHORT
        elif array.dtype == np.uint32:
            component = UNSIGNED_INT
        else:  # pragma: no cover - callers convert first
            raise TypeError(array.dtype)
        array = array.astype(array.dtype.newbyteorder("<"), copy=False)
        rows = array.reshape(len(array), -1)
        if len(rows) == 0:
            raise MeshgenError(f"cannot write an empty {label} accessor to glTF")
        low = high = None
        # a float64 sum of float32 data cannot overflow: it is finite iff every value is
        finite = math.isfinite(float(np.sum(rows, dtype=np.float64)))
        if bounds and finite:
            cast = float if component == FLOAT else int
            low, high = ([cast(v) for v in side] for side in geometry.bounds(rows))
        if component == FLOAT and not finite:
            raise MeshgenError(f"{label} contains values that are not finite")
        view = self.buffer_view(array, target)
        self.gltf.accessors.append(
            g.Accessor(
                bufferView=view,
                componentType=component,
                count=len(rows),
                type=kind,
                min=low,
                max=high,
            )
        )
        return len(self.gltf.accessors) - 1

    # -- meshes ---------------------------------------------------------------------
    def mesh_attributes(self, mesh: Mesh) -> tuple[dict[str, int], int]:
        """(attribute -> accessor, indices accessor) of a mesh, written once per Mesh."""
        key = id(mesh)
        if key in self._mesh_attributes:
            return self._mesh_attributes[key]
        label = f"mesh {mesh.name!r}" if mesh.name else "mesh"
        if mesh.vertex_count == 0 or mesh.triangle_count == 0:
            raise MeshgenError(f"{label} is empty; glTF cannot hold an empty primitive")
        if self.draco is not None:
            self._mesh_attributes[key] = self._draco_attributes(mesh, label)
            return self._mesh_attributes[key]
        attributes = {
            "POSITION": self.accessor(
                mesh.positions, "VEC3", ARRAY_BUFFER, f"{label} positions", bounds=True
            )
        }
        if mesh.normals is not None:
            attributes["NORMAL"] = self.accessor(
                mesh.normals, "VEC3", ARRAY_BUFFER, f"{label} normals"
            )
        if mesh.uvs is not None:
            v = mesh.uvs[:, 1]
            flipped = upper_left(mesh.uvs)
            attributes["TEXCOORD_0"] = self.accessor(
                flipped, "VEC2", ARRAY_BUFFER, f"{label} uvs"
            )
            if not np.array_equal(np.float32(1.0) - flipped[:, 1], v):
                attributes[EXACT_V_ATTRIBUTE] = self.accessor(
                    np.ascontiguousarray(v), "SCALAR", ARRAY_BUFFER, f"{label} uvs"
                )
        # uint16 while every index fits below 65535 (that value means primitive restart)
        index_type = np.uint16 if mesh.vertex_count <= 65535 else np.uint32
        tri = mesh.triangles if index_type is np.uint32 else mesh.triangles.astype(index_type)
        indices = self.accessor(tri.reshape(-1), "SCALAR", ELEMENT_ARRAY_BUFFER, f"{label} indices")
        self._mesh_attributes[key] = (attributes, indices)
        return attributes, indices

    def _draco_attributes(self, mesh: Mesh, label: str) -> tuple[dict[str, int], int]:
        """One Draco bufferView for the mesh, and accessors without data that give the
        decoded counts, types and POSITION bounds (KHR_draco_mesh_compression)."""
        assert self.draco is not None
        for name, values in (("positions", mesh.positions), ("normals", mesh.normals),
                             ("uvs", mesh.uvs)):
            if values is not None and not math.isfinite(float(np.sum(values, dtype=np.float64))):
                raise MeshgenError(f"{label} {name} contains values that are not finite")
        uvs = None if mesh.uvs is None else upper_left(mesh.uvs)
        encoded = _gltf_draco.encode(mesh.positions, mesh.triangles, mesh.normals, uvs,
                                     self.draco)
        self.use_extension(_gltf_draco.EXTENSION, required=True)
        view = self.buffer_view(encoded.data)
        attributes = {}
        for name, kind in (("POSITION", "VEC3"), ("NORMAL", "VEC3"), ("TEXCOORD_0", "VEC2")):
            if name in encoded.ids:
                bounds = (encoded.low, encoded.high) if name == "POSITION" else (None, None)
                attributes[name] = self._declared(FLOAT, encoded.vertex_count, kind, *bounds)
        index_type = UNSIGNED_SHORT if encoded.vertex_count <= 65535 else UNSIGNED_INT
        indices = self._declared(index_type, encoded.index_count, "SCALAR")
        self._draco_extensions[id(mesh)] = {
            _gltf_draco.EXTENSION: {"bufferView": view, "attributes": dict(encoded.ids)}}
        return attributes, indices

    def _declared(self, component: int, count: int, kind: str, low: list | None = None,
                  high: list | None = None) -> int:
        """An accessor whose data is elsewhere (in a Draco bufferView): no bufferView."""
        self.gltf.accessors.append(g.Accessor(componentType=component, count=count, type=kind,
                                              min=low, max=high, byteOffset=None))
        return len(self.gltf.accessors) - 1

    def gltf_mesh(self, parts: list[tuple[Mesh, int | None]], name: str | None) -> int:
        """A glTF mesh with one primitive per (Mesh, material index); shared when repeated."""
        key = tuple((id(mesh), material) for mesh, material in parts)
        if key in self._gltf_meshes:
            return self._gltf_meshes[key]
        primitives = []
        for mesh, material in parts:
            attributes, indices = self.mesh_attributes(mesh)
            primitives.append(
                g.Primitive(
                    attributes=g.Attributes(**attributes),
                    indices=indices,
                    material=material,
                    mode=g.TRIANGLES,
                    extensions=self._draco_extensions.get(id(mesh), {}),
                )
            )
        self.gltf.meshes.append(g.Mesh(name=name, primitives=primitives))
        self._gltf_meshes[key] = len(self.gltf.meshes) - 1
        return self._gltf_meshes[key]

    # -- materials and textures ----------------------------------------------------
    def use_extension(self, name: str, required: bool = False) -> None:
        """Declare an extension in extensionsUsed (and extensionsRequired)."""
        if name not in self.gltf.extensionsUsed:
            self.gltf.extensionsUsed.append(name)
        if required and name not in self.gltf.extensionsRequired:
            self.gltf.extensionsRequired.append(name)

    # -- nodes ----------------------------------------------------------------------
    def add_node(self, node: g.Node) -> int:
        """Append a node; returns its index."""
        self.gltf.nodes.append(node)
        return len(self.gltf.nodes) - 1


    # -- animation ------------------------------------------------------------------
    def time_accessor(self, times: np.ndarray) -> int:
        """A float32 key-time accessor, shared by samplers with the same times."""
        data = np.ascontiguousarray(times, dtype=np.float32)
        if np.any(np.diff(data) <= 0):
            raise MeshgenError("animation key times do not increase (periods too short?)")
        key = data.tobytes()
        if key not in self._time_accessors:
            self._time_accessors[key] = self.accessor(
                data, "SCALAR", label="key times", bounds=True
            )
        return self._time_accessors[key]

    def channel(
        self, animation: g.Animation, node: int, path: str, times: np.ndarray,
        values: np.ndarray, interpolation: str,
    ) -> None:
        """Add a sampler and a channel driving `path` of `node`."""
        kind = "VEC4" if path == "rotation" else "VEC3"
        output = self.accessor(np.asarray(values, dtype=np.float32), kind, label=f"{path} keys")
        animation.samplers.append(
            g.AnimationSampler(
                input=self.time_accessor(times), output=output, interpolation=interpolation
            )
        )
        animation.channels.append(
            g.AnimationChannel(
                sampler=len(animation.samplers) - 1,
                target=g.AnimationChannelTarget(node=node, path=path),
            )
        )

    # -- output -----------------------------------------------------------------------
    def finish(self, buffer_uri: str | None = None) -> None:
        """Declare the binary buffer: embedded, or in the file named `buffer_uri` beside."""
        if self.length:
            uri = None if buffer_uri is None else quote(buffer_uri)
            self.gltf.buffers = [g.Buffer(byteLength=self.length, uri=uri)]

    def json_bytes(self, indent: int | None = None) -> bytes:
        """The document as UTF-8 JSON; MeshgenError if a value is NaN or infinite (JSON has
        no such numbers, and a file that holds them is not glTF)."""
        try:
            text = self.gltf.to_json(allow_nan=False, indent=indent)
        except ValueError as exc:
            if "JSON compliant" not in str(exc):
                raise
            raise MeshgenError("a value of the scene (a transform, a key, a colour) is not a "
                               "finite number; glTF's JSON cannot hold NaN or infinity") from None
        return text.encode("utf-8")

    def glb_chunks(self) -> list[memoryview | bytes]:
        """The whole .glb: header, JSON chunk, BIN chunk, as pieces to write in order."""
        self.finish()
        body = self.json_bytes()
        body += b" " * (-len(body) % 4)
        pieces: list[memoryview | bytes] = [b"", struct.pack("<II", len(body), GLB_JSON), body]
        total = 12 + 8 + len(body)
        if self.length:
            pad = -self.length % 4
            pieces.append(struct.pack("<II", self.length + pad, GLB_BIN))
            pieces.extend(self.pieces)
            if pad:
                pieces.append(bytes(pad))
            total += 8 + self.length + pad
        pieces[0] = struct.pack("<4sII", GLB_MAGIC, 2, total)
        return pieces

