"""Reads a glTF 2.0 file (.glb, or .gltf with external or data: buffers) into one Mesh.

Accessors are decoded with NumPy straight from the buffers (strides, normalized integers,
sparse accessors), so float32 data comes back bit for bit; every triangle primitive of the
default scene is moved by its node's world matrix and merged. Own decoder rather than
trimesh's loader: trimesh repacks textures into an atlas when it merges textured parts,
which rewrites the uvs.
"""

from __future__ import annotations

import base64
import binascii
import json
import struct
from pathlib import Path
from typing import Any
from urllib.parse import unquote

import numpy as np
from meshgen.exporters._gltf_document import EXACT_V_ATTRIBUTE, GLB_BIN, GLB_JSON, GLB_MAGIC
from scipy.spatial.transform import Rotation

from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh, concatenate

# accessor.componentType -> dtype; accessor.type -> components (glTF 2.0, 3.6.2)
COMPONENT_TYPES = {
    5120: np.dtype("<i1"),
    5121: np.dtype("<u1"),
    5122: np.dtype("<i2"),
    5123: np.dtype("<u2"),
    5125: np.dtype("<u4"),
    5126: np.dtype("<f4"),
}
WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN = 4, 5, 6
MODE_NAMES = {0: "points", 1: "lines", 2: "line loop", 3: "line strip"}
#: required extensions that change how geometry is stored, which this reader cannot decode
UNDECODABLE = ("KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_meshopt_compression")


class GltfFile:
    """A parsed glTF file: its JSON, its buffers on demand, and accessor decoding."""

    def __init__(self, path: Path) -> None:
        self.path = path
        try:
            data = path.read_bytes()
        except OSError as exc:
            raise MeshgenError(f"cannot read: {exc.strerror}", file=path) from None
        self.glb_bin: memoryview | None = None
        if data[:4] == GLB_MAGIC:
            self.json = self._parse_glb(data)
        else:
            self.json = self._parse_json(data)
        if not isinstance(self.json, dict):
            raise self.error("the JSON is not a glTF object")
        version = str(self.json.get("asset", {}).get("version", ""))
        if not version.startswith("2."):
            raise self.error(f"only glTF 2.x can be read, this file says version {version!r}")
        for name in self.json.get("extensionsRequired", []):
            if name in UNDECODABLE:
                raise self.error(f"the geometry is compressed with {name}, which meshgen cannot "
                                 "decode; decompress it first (e.g. gltf-transform)")
        self._buffers: dict[int, memoryview] = {}

    def error(self, message: str, element: str | None = None) -> MeshgenError:
        """A MeshgenError naming this file and the glTF element."""
        return MeshgenError(message, file=self.path, element=element)

    def _parse_json(self, data: bytes) -> Any:
        try:
            return json.loads(data.decode("utf-8-sig"))
        except (UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise self.error(f"not a .glb and not glTF JSON: {exc}") from None

    def _parse_glb(self, data: bytes) -> Any:
        # GLB layout (glTF 2.0, section 4.4): 12-byte header, then chunks of length + type
        if len(data) < 20:
            raise self.error("truncated .glb header")
        _, version, length = struct.unpack_from("<4sII", data, 0)
        if version != 2:
            raise self.error(f"GLB container version {version}, only 2 can be read")
        if length > len(data):
            raise self.error(f"GLB header says {length} bytes, the file has {len(data)}")
        offset, document = 12, None
        view = memoryview(data)
        while offset + 8 <= length:
            size, kind = struct.unpack_from("<II", data, offset)
            start, offset = offset + 8, offset + 8 + size
            if offset > length:
                raise self.error("a GLB chunk runs past the end of the file")
            if kind == GLB_JSON and document is None:
                document = self._parse_json(bytes(view[start:offset]))
            elif kind == GLB_BIN and self.glb_bin is None:
                self.glb_bin = view[start:offset]
        if document is None:
            raise self.error("the .glb has no JSON chunk")
        return document

    def item(self, kind: str, index: Any) -> dict:
        """json[kind][index], or a clear error naming the missing element."""
        items = self.json.get(kind, [])
        if not isinstance(index, int) or not 0 <= index < len(items):
            raise self.error(f"refers to {kind}[{index}], which does not exist", kind)
        return items[index]

    def buffer(self, index: int) -> memoryview:
        """The bytes of buffers[index]: the GLB chunk, a data: URI or a file beside this one."""
        if index in self._buffers:
            return self._buffers[index]
        buf = self.item("buffers", index)
        uri = buf.get("uri")
        element = f"buffers[{index}]"
        if uri is None:
            if self.glb_bin is None:
                raise self.error("buffer has no uri and the file has no GLB binary chunk", element)
            data = self.glb_bin
        elif uri.startswith("data:"):
            try:
                data = memoryview(base64.b64decode(uri.split(",", 1)[1], validate=False))
            except (IndexError, binascii.Error) as exc:
                raise self.error(f"bad data: URI ({exc})", element) from None
        else:
            target = self.path.parent / unquote(uri)
            try:
                data = memoryview(target.read_bytes())
            except OSError as exc:
                raise MeshgenError(f"buffer file {uri!r} cannot be read: {exc.strerror}",
                                   file=self.path, element=element) from None
        declared = int(buf.get("byteLength", 0))
        if len(data) < declared:
            raise self.error(f"buffer holds {len(data)} bytes, byteLength says {declared}",
                             element)
        self._buffers[index] = data
        return data

    def _strided(self, view_index: int, byte_offset: int, dtype: np.dtype, count: int,
                 width: int, element: str) -> np.ndarray:
        view = self.item("bufferViews", view_index)
        data = self.buffer(view.get("buffer"))
        start = int(view.get("byteOffset", 0)) + byte_offset
        item = dtype.itemsize * width
        stride = int(view.get("byteStride", 0)) or item
        end = start + stride * (count - 1) + item if count else start
        view_end = int(view.get("byteOffset", 0)) + int(view.get("byteLength", 0))
        if end > view_end or view_end > len(data) or stride < item:
            raise self.error(f"data runs past its bufferView {view_index}", element)
        array = np.ndarray(
            (count, width), dtype=dtype, buffer=data, offset=start, strides=(stride, dtype.itemsize)
        )
        return array.copy()

    def accessor(self, index: int) -> np.ndarray:
        """Accessor `index` as a (count, width) array; float32 for floats and normalized ints."""
        acc = self.item("accessors", index)
        element = f"accessors[{index}]"
        try:
            dtype = COMPONENT_TYPES[acc["componentType"]]
            width = WIDTHS[acc["type"]]
            count = int(acc["count"])
        except KeyError as exc:
            raise self.error(f"unknown or missing {exc}", element) from None
        if "bufferView" in acc:
            values = self._strided(acc["bufferView"], int(acc.get("byteOffset", 0)), dtype,
                                   count, width, element)
        else:
            values = np.zeros((count, width), dtype=dtype)
        sparse = acc.get("sparse")
        if sparse:
            n = int(sparse["count"])
            idx = sparse["indices"]
            rows = self._strided(idx["bufferView"], int(idx.get("byteOffset", 0)),
                                 COMPONENT_TYPES[idx["componentType"]], n, 1, element)[:, 0]
            vals = sparse["values"]
            if rows.size and int(rows.max()) >= count:
                raise self.error("sparse index out of range", element)
            values[rows.astype(np.int64)] = self._strided(
                vals["bufferView"], int(vals.get("byteOffset", 0)), dtype, n, width, element
            )
        if acc.get("normalized") and dtype.kind in "iu":
            # normalized integers (glTF 2.0, 3.11): unsigned c / (2^n - 1),
            # signed max(c / (2^(n-1) - 1), -1)
            top = float(np.iinfo(dtype).max)
            values = np.maximum(values.astype(np.float64) / top, -1.0).astype(np.float32)
        return values

    def node_matrix(self, node: dict) -> np.ndarray:
        """A node's local 4x4: `matrix` (column-major) or T.R.S."""
        if "matrix" in node:
            return np.asarray(node["matrix"], dtype=np.float64).reshape(4, 4).T
        m = np.eye(4)
        if "rotation" in node:
            m[:3, :3] = Rotation.from_quat(np.asarray(node["rotation"], float)).as_matrix()
        if "scale" in node:
            m[:3, :3] = m[:3, :3] @ np.diag(np.asarray(node["scale"], float))
        if "translation" in node:
            m[:3, 3] = node["translation"]
        return m

    def instances(self) -> list[tuple[int, np.ndarray]]:
        """(mesh index, world matrix) of every mesh drawn by the default scene."""
        nodes = self.json.get("nodes", [])
        scenes = self.json.get("scenes", [])
        if scenes:
            roots = self.item("scenes", self.json.get("scene", 0)).get("nodes", [])
        elif nodes:
            children = {c for node in nodes for c in node.get("children", [])}
            roots = [i for i in range(len(nodes)) if i not in children]
        else:  # a file of bare meshes
            return [(i, np.eye(4)) for i in range(len(self.json.get("meshes", [])))]
        out: list[tuple[int, np.ndarray]] = []
        stack = [(root, np.eye(4), ()) for root in reversed(roots)]
        while stack:
            index, parent, seen = stack.pop()
            if index in seen:
                raise self.error(f"node {index} is its own ancestor", "nodes")
            node = self.item("nodes", index)
            world = parent @ self.node_matrix(node)
            if "mesh" in node:
                out.append((node["mesh"], world))
            for child in reversed(node.get("children", [])):
                stack.append((child, world, (*seen, index)))
        return out

    def primitive(self, mesh_index: int, k: int, primitive: dict) -> Mesh:
        """One triangle primitive as a Mesh (uvs back to the lower-left origin)."""
        element = f"meshes[{mesh_index}].primitives[{k}]"
        mode = primitive.get("mode", TRIANGLES)
        if mode not in (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN):
            raise self.error(f"draws {MODE_NAMES.get(mode, mode)}, not triangles", element)
        attributes = primitive.get("attributes", {})
        if "POSITION" not in attributes:
            raise self.error("primitive has no POSITION", element)
        positions = self.accessor(attributes["POSITION"]).astype(np.float32, copy=False)
        normals = uvs = None
        if "NORMAL" in attributes:
            normals = self.accessor(attributes["NORMAL"]).astype(np.float32, copy=False)
        if "TEXCOORD_0" in attributes:
            uvs = self.accessor(attributes["TEXCOORD_0"]).astype(np.float32, copy=False)
            if EXACT_V_ATTRIBUTE in attributes:
                uvs[:, 1] = self.accessor(attributes[EXACT_V_ATTRIBUTE])[:, 0]
            else:
                uvs[:, 1] = np.float32(1.0) - uvs[:, 1]
        if "indices" in primitive:
            indices = self.accessor(primitive["indices"])[:, 0]
            if indices.dtype.kind not in "u":
                raise self.error("indices must be unsigned integers", element)
        else:
            indices = np.arange(len(positions), dtype=np.uint32)
        triangles = _triangles(indices.astype(np.int64), mode)
        try:
            return Mesh(positions, triangles, normals, uvs, finite=False)
        except MeshgenError as exc:
            raise self.error(exc.message, element) from None


def _triangles(indices: np.ndarray, mode: int) -> np.ndarray:
    """(M, 3) triangles of an index list drawn in `mode` (glTF 2.0, 3.7.2.1 topology)."""
    if mode == TRIANGLES:
        usable = len(indices) - len(indices) % 3
        return indices[:usable].reshape(-1, 3)
    count = max(len(indices) - 2, 0)
    i = np.arange(count)
    if mode == TRIANGLE_STRIP:  # {v_i, v_(i + 1 + i%2), v_(i + 2 - i%2)}
        return np.stack([indices[i], indices[i + 1 + i % 2], indices[i + 2 - i % 2]], axis=1)
    return np.stack([indices[i + 1], indices[i + 2], np.full(count, indices[0])], axis=1)


def read_gltf_mesh(path: Path) -> Mesh:
    """Every triangle primitive of the default scene, in world coordinates, as one Mesh.

    Parts are merged by `meshgen.mesh.concatenate` (normals when any part has them, uvs
    when all do).
    """
    gltf = GltfFile(path)
    parts: list[Mesh] = []
    for mesh_index, world in gltf.instances():
        mesh = gltf.item("meshes", mesh_index)
        for k, primitive in enumerate(mesh.get("primitives", [])):
            part = gltf.primitive(mesh_index, k, primitive)
            if not np.array_equal(world, np.eye(4)):
                try:
                    part = part.transformed(world)
                except MeshgenError as exc:
                    raise gltf.error(exc.message, f"meshes[{mesh_index}]") from None
            parts.append(part)
    if not parts or sum(p.triangle_count for p in parts) == 0:
        raise gltf.error("no triangles to read (the scene draws no triangle mesh)")
    return concatenate(parts, _mesh_name(gltf, path))


def _mesh_name(gltf: GltfFile, path: Path) -> str:
    names = [m.get("name") for m in gltf.json.get("meshes", []) if m.get("name")]
    return names[0] if len(names) == 1 else path.stem
