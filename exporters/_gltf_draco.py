"""KHR_draco_mesh_compression: one primitive's geometry as a Draco mesh, in and out.

Google's Draco does the work, through DracoPy (imported here, inside the functions, so
that nothing loads it until a Draco primitive is read or written). The extension's
object names a bufferView holding the Draco bytes and, for each glTF attribute, the
unique id of the Draco attribute that holds it; the primitive's accessors keep their
count, type and bounds but no bufferView (the extension's specification, "Khronos
KHR_draco_mesh_compression", sections "Extending Mesh Primitive" and "Accessors").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from meshgen import geometry
from meshgen.errors import MeshgenError, ParameterError

EXTENSION = "KHR_draco_mesh_compression"
#: Draco's attribute types (draco/attributes/geometry_attribute.h) -> glTF attribute names
_SEMANTICS = {0: "POSITION", 1: "NORMAL", 3: "TEXCOORD_0"}
#: the quantization Draco itself accepts (1 to 30 bits per component)
MAX_BITS = 30


@dataclass(frozen=True)
class DracoOptions:
    """How `--draco` quantizes: bits per component of positions, normals and uvs.

    Positions are quantized on a grid over the bounding box's longest side (its 2**bits
    - 1 steps), normals on Draco's octahedral map, uvs on a grid over their range.
    `level` is Draco's compression level (0 fastest to 10 smallest; 7 is the default of
    Draco's own draco_encoder).
    """

    position_bits: int = 14
    normal_bits: int = 10
    uv_bits: int = 12
    level: int = 7

    def check(self) -> DracoOptions:
        """Refuse bits outside Draco's 1..30 and a level outside 0..10 (a usage error)."""
        for name, value in (("position", self.position_bits), ("normal", self.normal_bits),
                            ("uv", self.uv_bits)):
            if isinstance(value, bool) or not isinstance(value, int) or not (
                    1 <= value <= MAX_BITS):
                raise ParameterError(f"--draco-{name}-bits must be an integer from 1 to "
                                     f"{MAX_BITS}, got {value!r}")
        if isinstance(self.level, bool) or not isinstance(self.level, int) or not (
                0 <= self.level <= 10):
            raise ParameterError(f"the Draco compression level must be 0 to 10, got "
                                 f"{self.level!r}")
        return self

    def position_step(self, positions: Any) -> float:
        """The grid step of the quantized positions: the bounding box's longest side over
        2**bits - 1 (Draco's AttributeQuantizationTransform); each coordinate comes back
        within half of it."""
        box = geometry.bounds(np.asarray(positions).reshape(-1, 3))
        side = 0.0 if box is None else float(np.max(box[1] - box[0]))
        return side / ((1 << self.position_bits) - 1)


def options_from(draco: bool | DracoOptions | None) -> DracoOptions | None:
    """The writers' `draco` keyword (False/None: off, True: defaults) as checked options."""
    if draco is None or draco is False:
        return None
    if draco is True:
        return DracoOptions()
    if not isinstance(draco, DracoOptions):
        raise ParameterError(f"draco must be True, False or DracoOptions, not {draco!r}")
    return draco.check()


@dataclass(frozen=True)
class Encoded:
    """One mesh as Draco bytes, and what its accessors must say about the decoded mesh."""

    data: bytes
    vertex_count: int
    index_count: int
    ids: dict[str, int]
    low: list[float]
    high: list[float]


def encode(positions: np.ndarray, triangles: np.ndarray, normals: np.ndarray | None,
           uvs: np.ndarray | None, options: DracoOptions) -> Encoded:
    """Encode one primitive (uvs already in glTF's upper-left convention).

    The bytes are decoded once again here: Draco merges and reorders vertices, so the
    accessors' counts and the POSITION bounds are those of the decoded mesh, as a reader
    will see it.
    """
    import DracoPy

    try:
        data = DracoPy.encode(
            np.ascontiguousarray(positions, dtype=np.float32),
            np.ascontiguousarray(triangles, dtype=np.uint32),
            quantization_bits=options.position_bits,
            compression_level=options.level,
            # DracoPy takes normals and uvs as float64 only
            normals=None if normals is None else normals.astype(np.float64),
            normal_quantization_bits=options.normal_bits,
            tex_coord=None if uvs is None else uvs.astype(np.float64),
            tex_coord_quantization_bits=options.uv_bits,
        )
    except (DracoPy.EncodingFailedException, ValueError, AssertionError) as exc:
        raise MeshgenError(f"Draco could not encode the mesh ({exc})") from None
    decoded = DracoPy.decode(data)
    ids = {}
    for attribute in decoded.attributes:
        semantic = _SEMANTICS.get(int(attribute["attribute_type"]))
        if semantic is not None:
            ids[semantic] = int(attribute["unique_id"])
    points = np.asarray(decoded.points, dtype=np.float32)
    low, high = geometry.bounds(points)
    return Encoded(bytes(data), len(points), int(np.asarray(decoded.faces).size), ids,
                   [float(v) for v in low], [float(v) for v in high])


def decode(gltf: Any, extension: Any, primitive: dict, element: str) -> tuple[
        dict[str, np.ndarray], np.ndarray]:
    """For the reader's GltfFile `gltf` (not imported here: it imports this module), the
    Draco-held attributes of a primitive (name -> (count, width) array, as Draco
    decodes them) and its index list, each checked against its accessor."""
    import DracoPy

    at = element + "/extensions/" + EXTENSION
    ext = gltf.obj(extension, at, required=True)
    data = gltf.view_bytes(ext.get("bufferView"), at + "/bufferView")
    try:
        mesh = DracoPy.decode(bytes(data))
    except Exception as exc:  # noqa: BLE001 - DracoPy raises bare Exception/RuntimeError
        raise gltf.error(f"the Draco data cannot be decoded ({exc})", at + "/bufferView") \
            from None
    faces = getattr(mesh, "faces", None)
    if faces is None:
        raise gltf.error("the Draco data is a point cloud, not a triangle mesh",
                         at + "/bufferView")
    points = len(mesh.points)
    ids = gltf.obj(ext.get("attributes"), at + "/attributes", required=True)
    attributes = gltf.obj(primitive.get("attributes"), element + "/attributes")
    out: dict[str, np.ndarray] = {}
    for name, uid in ids.items():
        where = f"{at}/attributes/{name}"
        uid = gltf.integer(uid, where)
        attribute = mesh.get_attribute_by_unique_id(uid)
        if attribute is None:
            raise gltf.error(f"the Draco data has no attribute with id {uid}", where)
        values = np.asarray(attribute["data"])
        values = values.reshape(len(values), -1)
        if name not in attributes:
            continue  # not used by the primitive (the extension allows extra attributes)
        index = attributes[name]
        gltf.item("accessors", index, f"{element}/attributes/{name}")
        width, count = gltf.shape_of(index)
        if len(values) != points or values.shape[1] != width:
            raise gltf.error(f"the Draco attribute {uid} holds {len(values):,} x "
                             f"{values.shape[1]} values for {points:,} points; the accessor "
                             f"says {count:,} x {width}", f"/accessors/{index}")
        if count != points:
            raise gltf.error(f"count is {count:,}, the Draco data decodes to {points:,} "
                             "vertices", f"/accessors/{index}/count")
        out[name] = values
    faces = np.asarray(faces).reshape(-1)
    if "indices" in primitive:
        index = primitive["indices"]
        gltf.item("accessors", index, element + "/indices")
        _, count = gltf.shape_of(index)
        if count != len(faces):
            raise gltf.error(f"count is {count:,}, the Draco data decodes to {len(faces):,} "
                             "indices", f"/accessors/{index}/count")
    if len(faces) and int(faces.max()) >= points:
        raise gltf.error(f"the Draco data's index {int(faces.max())} is out of range for "
                         f"{points:,} vertices", at + "/bufferView")
    return out, faces.astype(np.uint32)

