"""Reads a glTF 2.0 file (.glb, or .gltf with external or data: buffers) into one Mesh.

Accessors are decoded with NumPy straight from the buffers (strides, normalized integers,
sparse accessors), so float32 data comes back bit for bit; every triangle primitive of the
default scene is moved by its node's world matrix and merged. Own decoder rather than
trimesh's loader: trimesh repacks textures into an atlas when it merges textured parts,
which rewrites the uvs.

Compressed files read too (docs/formats.md): KHR_draco_mesh_compression (exporters.
_gltf_draco), KHR_mesh_quantization (integer attributes, by the accessor-type table of its
specification), and KHR_texture_transform on the base colour texture, applied to the uvs.
"""

from __future__ import annotations

import base64
import binascii
import io
import json
import struct
from pathlib import Path
from typing import Any
from urllib.parse import unquote_to_bytes

import numpy as np
from meshgen.exporters import _gltf_draco
from meshgen.exporters._gltf_write import EXACT_V_ATTRIBUTE, GLB_BIN, GLB_JSON, GLB_MAGIC
from meshgen.scenes.orientation import quaternion_matrix

from meshgen import geometry
from meshgen.confine import Confinement, check_regular, read_regular, shorten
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
COMPONENT_NAMES = {5120: "byte", 5121: "unsigned byte", 5122: "short", 5123: "unsigned short",
                   5125: "unsigned int", 5126: "float"}
WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN = 4, 5, 6
MODE_NAMES = {0: "points", 1: "lines", 2: "line loop", 3: "line strip"}
QUANTIZATION = "KHR_mesh_quantization"
TEXTURE_TRANSFORM = "KHR_texture_transform"
#: required extensions this reader handles: the geometry ones it decodes, the material and
#: light ones, which a mesh (positions, normals, uvs) does not carry, and WebP images, which
#: Pillow decodes like the others (check_images)
READS = (_gltf_draco.EXTENSION, QUANTIZATION, TEXTURE_TRANSFORM, "KHR_lights_punctual",
         "EXT_texture_webp")
IGNORED_PREFIXES = ("KHR_materials_",)
#: (componentType, normalized) an attribute may have: glTF 2.0's table (section 3.7.2.1)
#: and, when the file uses KHR_mesh_quantization, the wider one of that extension
_FLOAT = {(5126, False)}
_ANY_INT = {(t, n) for t in (5120, 5121, 5122, 5123) for n in (False, True)}
ATTRIBUTE_TYPES = {
    "POSITION": (_FLOAT, _FLOAT | _ANY_INT),
    "NORMAL": (_FLOAT, _FLOAT | {(5120, True), (5122, True)}),
    "TEXCOORD_0": (_FLOAT | {(5121, True), (5123, True)}, _FLOAT | _ANY_INT),
}


#: the most elements an accessor without a bufferView may declare (its values are zeros, so
#: nothing in the file bounds them; 2**24 is 16.7 million, far above any real sparse use)
MAX_ZERO_ELEMENTS = 1 << 24
#: the most pixels an image named by the file may declare before it is decoded (Pillow's
#: own decompression-bomb threshold is 89.5 million; this is the same order)
MAX_IMAGE_PIXELS = 1 << 27
#: what malformed JSON values make Python and NumPy raise; each is turned into MeshgenError
_MALFORMED = (KeyError, TypeError, ValueError, IndexError, AttributeError, OverflowError,
              RecursionError)


def pointer(*parts: object) -> str:
    """A JSON pointer (RFC 6901) to an element: pointer("accessors", 0, "count")."""
    return "".join("/" + str(p).replace("~", "~0").replace("/", "~1") for p in parts)


class GltfFile:
    """A parsed glTF file: its JSON, its buffers on demand, and accessor decoding.

    Every value read from the JSON is checked for its type and range before use, and every
    declared size against the bytes present, so a hostile file gives one MeshgenError that
    names the file and the JSON pointer of the element, before anything large is allocated
    (the limits are in docs/safety.md).
    """

    def __init__(self, path: Path, allow_outside: bool = False) -> None:
        self.path = path
        self.confinement = Confinement(path, allow_outside)
        data = read_regular(path)
        self.glb_bin: memoryview | None = None
        if data[:4] == GLB_MAGIC:
            self.json = self._parse_glb(data)
        else:
            self.json = self._parse_json(data)
        if not isinstance(self.json, dict):
            raise self.error("the JSON is not a glTF object")
        asset = self.json.get("asset", {})
        if not isinstance(asset, dict):
            raise self.error(f"asset must be an object, not {shorten(asset)}", pointer("asset"))
        version = str(asset.get("version", ""))
        if not version.startswith("2."):
            raise self.error(f"only glTF 2.x can be read, this file says version "
                             f"{shorten(version)}", pointer("asset", "version"))
        for k, name in enumerate(self.top("extensionsRequired")):
            if not isinstance(name, str) or (name not in READS
                                             and not name.startswith(IGNORED_PREFIXES)):
                named = name if isinstance(name, str) and len(name) <= 64 else shorten(name)
                raise self.error(f"the file requires the extension {named}, which meshgen "
                                 "cannot read", pointer("extensionsRequired", k))
        self.quantized = QUANTIZATION in (
            self.array(self.json.get("extensionsUsed"), pointer("extensionsUsed"))
            + self.top("extensionsRequired"))
        self._buffers: dict[int, memoryview] = {}

    def error(self, message: str, element: str | None = None) -> MeshgenError:
        """A MeshgenError naming this file and the glTF element (a JSON pointer)."""
        return MeshgenError(message, file=self.path, element=element)

    def _parse_json(self, data: bytes) -> Any:
        try:
            return json.loads(data.decode("utf-8-sig"))
        except (UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise self.error(f"not a .glb and not glTF JSON: {exc}") from None
        except RecursionError:
            raise self.error("the JSON is nested too deeply to be a glTF file") from None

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

    # -- checked access to the JSON ------------------------------------------------------

    def array(self, value: Any, where: str) -> list:
        """`value` as a JSON array (absent: empty), or an error naming its pointer."""
        if value is None:
            return []
        if not isinstance(value, list):
            raise self.error(f"must be an array, not {shorten(value)}", where)
        return value

    def obj(self, value: Any, where: str, required: bool = False) -> dict:
        """`value` as a JSON object (absent: empty unless required), else an error."""
        if value is None and not required:
            return {}
        if not isinstance(value, dict):
            raise self.error(f"must be an object, not {shorten(value)}", where)
        return value

    def top(self, kind: str) -> list:
        """The top-level array json[kind] (absent: empty)."""
        value = self.json.get(kind)
        return value if isinstance(value, list) else self.array(value, pointer(kind))

    def integer(self, value: Any, where: str, minimum: int = 0,
                maximum: int | None = None) -> int:
        """A JSON integer in [minimum, maximum], else an error naming `where`."""
        if isinstance(value, float) and value.is_integer():
            value = int(value)
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(f"must be an integer, not {shorten(value)}", where)
        if value < minimum or (maximum is not None and value > maximum):
            top = "" if maximum is None else f" and at most {maximum:,}"
            raise self.error(f"must be at least {minimum}{top}, got {shorten(value)}", where)
        return value

    def numbers(self, value: Any, length: int, where: str) -> np.ndarray:
        """A JSON array of `length` finite numbers as float64, else an error naming `where`."""
        if (not isinstance(value, list) or len(value) != length
                or not all(isinstance(x, (int, float)) and not isinstance(x, bool)
                           for x in value)):
            raise self.error(f"must be an array of {length} numbers, not {shorten(value)}", where)
        array = np.asarray(value, dtype=np.float64)
        if not np.isfinite(array).all():
            raise self.error(f"holds a value that is not finite: {shorten(value)}", where)
        return array

    def item(self, kind: str, index: Any, where: str | tuple | None = None) -> dict:
        """json[kind][index] (an object), or a clear error naming the reference.

        `where` is the pointer of the reference, or its parts (joined only for an error).
        """
        items = self.top(kind)
        if (isinstance(index, bool) or not isinstance(index, int)
                or not 0 <= index < len(items)):
            if isinstance(where, tuple):
                where = pointer(*where)
            raise self.error(f"refers to {kind}[{shorten(index)}], which does not exist",
                             where or pointer(kind))
        value = items[index]
        return value if isinstance(value, dict) else self.obj(value, pointer(kind, index), True)

    # -- bytes -----------------------------------------------------------------------------

    def buffer(self, index: int, where: str | None = None) -> memoryview:
        """The bytes of buffers[index]: the GLB chunk, a data: URI or a file beside this one.

        A file is opened only inside this file's folder (meshgen.confine) and only when it
        is a regular file holding at least the declared byteLength.
        """
        if index in self._buffers:
            return self._buffers[index]
        buf = self.item("buffers", index, where)
        uri = buf.get("uri")
        declared = self.integer(buf.get("byteLength"), pointer("buffers", index, "byteLength"),
                                minimum=1)
        element = pointer("buffers", index, "uri")
        if uri is None:
            if self.glb_bin is None:
                raise self.error("buffer has no uri and the file has no GLB binary chunk",
                                 pointer("buffers", index))
            data = self.glb_bin
        elif not isinstance(uri, str):
            raise self.error(f"must be a string, not {shorten(uri)}", element)
        elif uri.startswith("data:"):
            data = memoryview(self._data_uri(uri, element))
        else:
            target = self.confinement.resolve(uri, "buffer")
            size = check_regular(target, f"buffer {shorten(uri)}", self.path)
            if size < declared:
                raise self.error(f"buffer file {shorten(uri)} holds {size:,} bytes, byteLength "
                                 f"says {declared:,}", element)
            data = memoryview(read_regular(target, f"buffer {shorten(uri)}",
                                           max_bytes=max(declared, size), referrer=self.path))
        if len(data) < declared:
            raise self.error(f"buffer holds {len(data):,} bytes, byteLength says {declared:,}",
                             pointer("buffers", index, "byteLength"))
        data = data[:declared]
        self._buffers[index] = data
        return data

    def _data_uri(self, uri: str, element: str) -> bytes:
        header, comma, payload = uri.partition(",")
        if not comma:
            raise self.error("bad data: URI (no comma before the data)", element)
        try:
            if header.endswith(";base64"):
                return base64.b64decode(payload, validate=False)
            return unquote_to_bytes(payload)
        except (binascii.Error, ValueError) as exc:
            raise self.error(f"bad data: URI ({exc})", element) from None

    def _view(self, view_index: Any, where: str) -> tuple[dict, memoryview, int, int]:
        """(bufferView, its buffer's bytes, offset, length), the range checked."""
        view = self.item("bufferViews", view_index, where)
        base = pointer("bufferViews", view_index)
        data = self.buffer(view.get("buffer"), base + "/buffer")
        view_offset = self.integer(view.get("byteOffset", 0), base + "/byteOffset")
        view_length = self.integer(view.get("byteLength"), base + "/byteLength", minimum=1)
        if view_offset + view_length > len(data):
            raise self.error(f"bufferView ends at byte {view_offset + view_length:,}, its "
                             f"buffer has {len(data):,}", base + "/byteLength")
        return view, data, view_offset, view_length

    def view_bytes(self, view_index: Any, where: str) -> memoryview:
        """The bytes of bufferViews[view_index] (an image, Draco data), the range checked."""
        _, data, offset, length = self._view(view_index, where)
        return data[offset:offset + length]

    def _strided(self, view_index: Any, byte_offset: int, dtype: np.dtype, count: int,
                 width: int, where: str) -> np.ndarray:
        view, data, view_offset, view_length = self._view(view_index, where)
        base = pointer("bufferViews", view_index)
        item = dtype.itemsize * width
        stride = self.integer(view.get("byteStride", 0), base + "/byteStride", maximum=252) \
            or item
        if stride < item:
            raise self.error(f"byteStride {stride} is less than one element ({item} bytes)",
                             base + "/byteStride")
        start = view_offset + byte_offset
        end = start + stride * (count - 1) + item if count else start
        if end > view_offset + view_length:
            raise self.error(f"{count:,} elements of {item} bytes run past the end of "
                             f"bufferView {view_index}", where)
        if start % dtype.itemsize or stride % dtype.itemsize:
            data = memoryview(bytes(data))  # unaligned: NumPy reads a copy of the bytes
        array = np.ndarray(
            (count, width), dtype=dtype, buffer=data, offset=start, strides=(stride, dtype.itemsize)
        )
        return array.copy()

    def shape_of(self, index: Any, where: str | None = None) -> tuple[int, int]:
        """(width, count) that accessor `index` declares, each checked."""
        acc = self.item("accessors", index, where)
        at = pointer("accessors", index)
        kind = acc.get("type")
        if not isinstance(kind, str) or kind not in WIDTHS:
            raise self.error(f"unknown accessor type {shorten(kind)}", at + "/type")
        return WIDTHS[kind], self.integer(acc.get("count"), at + "/count", minimum=1)

    def accessor(self, index: Any, where: str | None = None) -> np.ndarray:
        """Accessor `index` as a (count, width) array; float32 for floats and normalized ints."""
        acc = self.item("accessors", index, where)
        at = pointer("accessors", index)
        dtype = self._component(acc.get("componentType"), at + "/componentType")
        width, count = self.shape_of(index, where)
        if "bufferView" in acc:
            offset = self.integer(acc.get("byteOffset", 0), at + "/byteOffset")
            values = self._strided(acc["bufferView"], offset, dtype, count, width,
                                   at + "/count")
        else:
            if count > MAX_ZERO_ELEMENTS:
                raise self.error(f"{count:,} elements with no bufferView, over the limit of "
                                 f"{MAX_ZERO_ELEMENTS:,}", at + "/count")
            values = np.zeros((count, width), dtype=dtype)
        if "sparse" in acc:
            self._sparse(acc, at, values, dtype, width, count)
        return dequantized(values) if acc.get("normalized") else values

    def _component(self, value: Any, where: str) -> np.dtype:
        if isinstance(value, bool) or not isinstance(value, int) or value not in COMPONENT_TYPES:
            raise self.error(f"unknown componentType {shorten(value)}", where)
        return COMPONENT_TYPES[value]

    def _sparse(self, acc: dict, at: str, values: np.ndarray, dtype: np.dtype, width: int,
                count: int) -> None:
        where = at + "/sparse"
        sparse = self.obj(acc["sparse"], where, required=True)
        n = self.integer(sparse.get("count"), where + "/count", minimum=1, maximum=count)
        if "indices" not in sparse or "values" not in sparse:
            raise self.error("a sparse accessor needs both indices and values", where)
        idx = self.obj(sparse["indices"], where + "/indices", required=True)
        vals = self.obj(sparse["values"], where + "/values", required=True)
        index_type = self._component(idx.get("componentType"), where + "/indices/componentType")
        if index_type.kind != "u":
            raise self.error("sparse indices must be unsigned integers",
                             where + "/indices/componentType")
        rows = self._strided(idx.get("bufferView"),
                             self.integer(idx.get("byteOffset", 0), where + "/indices/byteOffset"),
                             index_type, n, 1, where + "/indices")[:, 0]
        if int(rows.max()) >= count:
            raise self.error(f"sparse index {int(rows.max())} out of range for {count} elements",
                             where + "/indices")
        values[rows.astype(np.int64)] = self._strided(
            vals.get("bufferView"),
            self.integer(vals.get("byteOffset", 0), where + "/values/byteOffset"),
            dtype, n, width, where + "/values",
        )

    # -- the node tree -----------------------------------------------------------------------

    def node_matrix(self, node: dict, index: int) -> np.ndarray | None:
        """A node's local 4x4: `matrix` (column-major) or T.R.S, each checked; None if none."""
        if not any(key in node for key in ("matrix", "rotation", "scale", "translation")):
            return None
        at = pointer("nodes", index)
        if "matrix" in node:
            return self.numbers(node["matrix"], 16, at + "/matrix").reshape(4, 4).T
        m = np.eye(4)
        if "rotation" in node:
            quat = self.numbers(node["rotation"], 4, at + "/rotation")
            norm = float(np.linalg.norm(quat))
            if not norm > 0:
                raise self.error("rotation must be a unit quaternion, not all zeros",
                                 at + "/rotation")
            m[:3, :3] = quaternion_matrix(quat / norm)
        if "scale" in node:
            m[:3, :3] = m[:3, :3] @ np.diag(self.numbers(node["scale"], 3, at + "/scale"))
        if "translation" in node:
            m[:3, 3] = self.numbers(node["translation"], 3, at + "/translation")
        return m

    def instances(self) -> list[tuple[int, np.ndarray, str]]:
        """(mesh index, world matrix, pointer) of every mesh drawn by the default scene.

        The tree is walked with an explicit stack and each node is visited once (glTF
        nodes have at most one parent), so a chain of any length takes linear time.
        """
        nodes = self.top("nodes")
        scenes = self.top("scenes")
        if scenes:
            scene = self.json.get("scene", 0)
            root_at: tuple = ("scenes", scene, "nodes")
            roots = self.array(self.item("scenes", scene, pointer("scene")).get("nodes"),
                               pointer(*root_at))
        elif nodes:
            children: set[Any] = set()
            for i in range(len(nodes)):
                node = self.item("nodes", i)
                children.update(c for c in self._children(node, i) if isinstance(c, int))
            roots = [i for i in range(len(nodes)) if i not in children]
            root_at = ("nodes",)
        else:  # a file of bare meshes
            return [(i, np.eye(4), pointer("meshes", i))
                    for i in range(len(self.top("meshes")))]
        out: list[tuple[int, np.ndarray, str]] = []
        seen: set[int] = set()
        stack = [(root, np.eye(4), root_at) for root in reversed(roots)]
        while stack:
            index, parent, where = stack.pop()
            node = self.item("nodes", index, where)
            if index in seen:
                raise self.error(f"node {index} is reached twice (its own ancestor, or a "
                                 "child of two parents)", pointer(*where))
            seen.add(index)
            local = self.node_matrix(node, index)
            world = parent if local is None else parent @ local
            if "mesh" in node:
                out.append((node["mesh"], world, pointer("nodes", index, "mesh")))
            for child in reversed(self._children(node, index)):
                stack.append((child, world, ("nodes", index, "children")))
        return out

    def _children(self, node: dict, index: int) -> list:
        value = node.get("children", [])
        if not isinstance(value, list):
            raise self.error(f"must be an array, not {shorten(value)}",
                             pointer("nodes", index, "children"))
        return value

    # -- geometry ----------------------------------------------------------------------------

    def primitive(self, mesh_index: int, k: int, primitive: Any) -> Mesh:
        """One triangle primitive as a Mesh (uvs back to the lower-left origin)."""
        element = pointer("meshes", mesh_index, "primitives", k)
        if not isinstance(primitive, dict):
            raise self.error(f"must be an object, not {shorten(primitive)}", element)
        mode = primitive.get("mode", TRIANGLES)
        if mode not in (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN) or isinstance(mode, bool):
            name = MODE_NAMES.get(mode, shorten(mode)) if isinstance(mode, int) else shorten(mode)
            raise self.error(f"draws {name}, not triangles", element + "/mode")
        attributes = self.obj(primitive.get("attributes"), element + "/attributes")
        at = element + "/attributes"
        if "POSITION" not in attributes:
            raise self.error("primitive has no POSITION", at)
        extensions = self.obj(primitive.get("extensions"), element + "/extensions")
        decoded: dict[str, np.ndarray] = {}
        draco_indices = None
        if _gltf_draco.EXTENSION in extensions:
            decoded, draco_indices = _gltf_draco.decode(
                self, extensions[_gltf_draco.EXTENSION], primitive, element)

        def attribute(name: str) -> tuple[np.ndarray, bool]:
            """The attribute's values (Draco's or the accessor's) and whether it was
            stored as integers."""
            where = f"{at}/{name}"
            acc = self.item("accessors", attributes[name], where)
            integers = self._check_type(name, acc, attributes[name])
            if name in decoded:
                values = decoded[name]
                return (dequantized(values) if acc.get("normalized") else values), integers
            return self.accessor(attributes[name], where), integers

        positions, _ = attribute("POSITION")
        normals = uvs = None
        if "NORMAL" in attributes:
            normals, integers = attribute("NORMAL")
            if integers and normals.shape[1] == 3:  # quantized: unit again
                normals = geometry.transform_normals(normals, np.eye(3))
        if "TEXCOORD_0" in attributes:
            uvs, _ = attribute("TEXCOORD_0")
            if uvs.shape[1] != 2 or len(uvs) != len(positions):
                raise self.error(f"TEXCOORD_0 has {len(uvs)} x {uvs.shape[1]} values for "
                                 f"{len(positions)} vertices", at + "/TEXCOORD_0")
            transform = self.uv_transform(primitive, element)
            if transform is not None:
                uvs = uvs.astype(np.float64) @ transform[:, :2].T + transform[:, 2]
            uvs = uvs.astype(np.float32)
            uvs[:, 1] = np.float32(1.0) - uvs[:, 1]
            if EXACT_V_ATTRIBUTE in attributes and transform is None:
                exact, _ = attribute(EXACT_V_ATTRIBUTE)
                if exact.shape != (len(uvs), 1):
                    raise self.error(f"{EXACT_V_ATTRIBUTE} needs one value per vertex",
                                     at + "/" + EXACT_V_ATTRIBUTE)
                # meshgen's exact v, unless another tool has changed the uvs since (quantized
                # them, say): then it no longer agrees with them to float32 rounding
                exact = exact[:, 0].astype(np.float32)
                slack = 4 * np.finfo(np.float32).eps * np.maximum(1.0, np.abs(exact))
                if np.all(np.abs(exact - uvs[:, 1]) <= slack):
                    uvs[:, 1] = exact
        if draco_indices is not None:
            indices = draco_indices
        elif "indices" in primitive:
            indices = self.accessor(primitive["indices"], element + "/indices")
            if indices.dtype.kind not in "u" or indices.shape[1] != 1:
                raise self.error("indices must be one unsigned integer each", element + "/indices")
            indices = indices[:, 0]
        else:
            indices = np.arange(len(positions), dtype=np.uint32)
        triangles = _triangles(indices.astype(np.int64), mode)
        try:
            return Mesh(positions.astype(np.float32), triangles,
                        None if normals is None else normals.astype(np.float32), uvs,
                        finite=False)
        except MeshgenError as exc:
            raise self.error(exc.message, element) from None

    def _check_type(self, name: str, acc: dict, index: int) -> bool:
        """Refuse a component type the attribute may not have (the tables of glTF 2.0 and
        of KHR_mesh_quantization, for POSITION, NORMAL and TEXCOORD_0); True for integers."""
        where = pointer("accessors", index, "componentType")
        self._component(acc.get("componentType"), where)  # an unknown one is refused here
        kind = (acc["componentType"], bool(acc.get("normalized", False)))
        if name not in ATTRIBUTE_TYPES:
            return kind[0] != 5126
        core, quantized = ATTRIBUTE_TYPES[name]
        if kind in (quantized if self.quantized else core):
            return kind[0] != 5126
        stored = COMPONENT_NAMES[kind[0]] + (" normalized" if kind[1] else "")
        if kind in quantized:
            raise self.error(f"{name} is stored as {stored}, which needs {QUANTIZATION} in "
                             "extensionsUsed", where)
        raise self.error(f"{name} cannot be stored as {stored}", where)

    def uv_transform(self, primitive: dict, element: str) -> np.ndarray | None:
        """The 2 x 3 matrix of the KHR_texture_transform on the primitive's base colour
        texture, when it applies to TEXCOORD_0; None when there is none.

        The extension's matrix is T * R * S, with R = [[cos r, sin r], [-sin r, cos r]]
        (its specification, section "glTF Schema Updates"), on glTF's upper-left uvs.
        """
        if "material" not in primitive:
            return None
        index = primitive["material"]
        material = self.item("materials", index, element + "/material")
        at = pointer("materials", index, "pbrMetallicRoughness")
        pbr = self.obj(material.get("pbrMetallicRoughness"), at)
        at += "/baseColorTexture"
        info = self.obj(pbr.get("baseColorTexture"), at)
        ext = self.obj(info.get("extensions"), at + "/extensions").get(TEXTURE_TRANSFORM)
        if ext is None:
            return None
        at += "/extensions/" + TEXTURE_TRANSFORM
        ext = self.obj(ext, at, required=True)
        tex_coord = self.integer(ext.get("texCoord", info.get("texCoord", 0)), at + "/texCoord")
        if tex_coord != 0:
            return None
        ox, oy = self.numbers(ext.get("offset", [0.0, 0.0]), 2, at + "/offset")
        (r,) = self.numbers([ext.get("rotation", 0.0)], 1, at + "/rotation")
        sx, sy = self.numbers(ext.get("scale", [1.0, 1.0]), 2, at + "/scale")
        c, s = np.cos(r), np.sin(r)
        return np.array([[c * sx, s * sy, ox], [-s * sx, c * sy, oy]])

    def check_images(self) -> None:
        """Every image the file names must be inside its folder, regular and decodable.

        The mesh does not use them, but a file whose texture is missing, truncated or a
        decompression bomb must not pass a conversion: images are decoded fully once here
        (after a pixel-count check on the header, before any pixels are decoded).
        """
        for k in range(len(self.top("images"))):
            at = pointer("images", k)
            image = self.item("images", k)
            if "uri" in image:
                uri = image["uri"]
                if not isinstance(uri, str):
                    raise self.error(f"must be a string, not {shorten(uri)}", at + "/uri")
                if uri.startswith("data:"):
                    data = self._data_uri(uri, at + "/uri")
                else:
                    data = self.confinement.read_bytes(uri, "image")
            elif "bufferView" in image:
                data = bytes(self.view_bytes(image["bufferView"], at + "/bufferView"))
            else:
                raise self.error("an image needs a uri or a bufferView", at)
            decode_image(data, self, at)


def dequantized(values: np.ndarray) -> np.ndarray:
    """Normalized integers as float32 (glTF 2.0, section 3.11): unsigned c / (2^n - 1),
    signed max(c / (2^(n-1) - 1), -1); other values as they are."""
    if values.dtype.kind not in "iu":
        return values
    top = float(np.iinfo(values.dtype).max)
    return np.maximum(values.astype(np.float64) / top, -1.0).astype(np.float32)


def decode_image(data: bytes, gltf: GltfFile, where: str) -> None:
    """Decode `data` fully (so truncation shows), refusing more than MAX_IMAGE_PIXELS."""
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(io.BytesIO(data)) as image:
            width, height = image.size
            if width * height > MAX_IMAGE_PIXELS:
                raise gltf.error(f"image of {width} x {height} pixels, over the limit of "
                                 f"{MAX_IMAGE_PIXELS:,}", where)
            image.load()
    except MeshgenError:
        raise
    except (UnidentifiedImageError, OSError, ValueError, SyntaxError,
            Image.DecompressionBombError) as exc:
        raise gltf.error(f"the image cannot be decoded ({shorten(str(exc), 120)})",
                         where) from None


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


def read_gltf_mesh(path: Path, *, allow_outside: bool = False) -> Mesh:
    """Every triangle primitive of the default scene, in world coordinates, as one Mesh.

    Parts are merged by `meshgen.mesh.concatenate` (normals when any part has them, uvs
    when all do). Buffers and images are read only from this file's
    folder unless `allow_outside`; the images are decoded once so a corrupt one fails here.
    """
    try:
        with np.errstate(all="ignore"):
            return _read(path, allow_outside)
    except MeshgenError:
        raise
    except _MALFORMED as exc:  # a shape of JSON the checks above did not foresee
        raise MeshgenError(f"malformed glTF ({type(exc).__name__}: {shorten(str(exc), 120)})",
                           file=path) from None


def _read(path: Path, allow_outside: bool) -> Mesh:
    gltf = GltfFile(path, allow_outside)
    parts: list[Mesh] = []
    for mesh_index, world, where in gltf.instances():
        mesh = gltf.item("meshes", mesh_index, where)
        primitives = gltf.array(mesh.get("primitives"), pointer("meshes", mesh_index,
                                                                "primitives"))
        for k, primitive in enumerate(primitives):
            part = gltf.primitive(mesh_index, k, primitive)
            if not np.array_equal(world, np.eye(4)):
                try:
                    part = part.transformed(world)
                except MeshgenError as exc:
                    raise gltf.error(exc.message, pointer("meshes", mesh_index)) from None
            parts.append(part)
    if not parts or sum(p.triangle_count for p in parts) == 0:
        raise gltf.error("no triangles to read (the scene draws no triangle mesh)")
    gltf.check_images()
    return concatenate(parts, _mesh_name(gltf, path))


def _mesh_name(gltf: GltfFile, path: Path) -> str:
    names = [m.get("name") for m in gltf.top("meshes") if isinstance(m, dict) and m.get("name")]
    return names[0] if len(names) == 1 and isinstance(names[0], str) else path.stem
