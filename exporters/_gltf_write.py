"""Builds a glTF 2.0 document (pygltflib dataclasses) and its binary buffer from a Mesh or Scene.

The mapping is docs/export.md's; `exporters.gltf` writes the result as .glb or .gltf.
"""

from __future__ import annotations

import math
import struct
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any
from urllib.parse import quote

import numpy as np
import pygltflib as g
from meshgen.scenes.model import Camera, Light, Material, Model, Node, Scene
from meshgen.scenes.transforms import CatmullRomPath, FrameState, Rotate, Scale, Spin, Translate
from scipy.spatial.transform import Rotation

from meshgen import __version__
from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh

# glTF enumerations (glTF 2.0 specification, section 5: accessor.componentType, bufferView.target,
# sampler filters and wraps)
FLOAT, UNSIGNED_SHORT, UNSIGNED_INT = 5126, 5123, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
LINEAR_FILTER, REPEAT = 9729, 10497

#: Spins get a rotation key every quarter turn: slerp takes the short way, so keys must be
#: well under 180 degrees apart (docs/export.md), and a constant-axis turn between two keys is
#: exactly what slerp produces.
SPIN_KEY_DEGREES = 90.0
#: Aligned paths: rotation keys per path segment (the course's frame rule, sampled).
ALIGN_SAMPLES_PER_SEGMENT = 32
#: Most keys one channel may get (a short period repeated through a very long clip).
MAX_KEYS = 1_000_000
#: The course XML gives no aspect ratio (the window decides); a square viewport is written.
DEFAULT_ASPECT_RATIO = 1.0
#: Custom vertex attribute (application-specific attributes start with "_", glTF 2.0 3.7.2.1)
#: holding the original lower-left v where 1 - (1 - v) does not give v back in float32, so
#: that meshgen's reader returns the identical uvs. Other readers ignore it.
EXACT_V_ATTRIBUTE = "_MESHGEN_V"
#: Light intensity written for every course light (OpenGL lights have no physical unit):
#: colour = the light's diffuse colour, intensity 1 (candela for point/spot, lux for
#: directional); the ambient and specular colours are kept in the light's extras.
LIGHT_INTENSITY = 1.0

GLB_MAGIC, GLB_JSON, GLB_BIN = b"glTF", 0x4E4F534A, 0x004E4942


def _floats(values: Any) -> list[float]:
    return [float(v) for v in np.asarray(values, dtype=np.float64).reshape(-1)]


def _unit01(values: Any) -> list[float]:
    return [min(max(v, 0.0), 1.0) for v in _floats(values)]


def _quat(rotation: Rotation) -> list[float]:
    """glTF quaternion (x, y, z, w), unit length, w >= 0."""
    q = rotation.as_quat()
    if q[3] < 0:
        q = -q
    return _floats(q / np.linalg.norm(q))


def _turn_minus_z_to(direction: Any) -> Rotation:
    """The shortest rotation taking the local -Z axis onto `direction`."""
    d = np.asarray(direction, dtype=np.float64)
    d = d / np.linalg.norm(d)
    a = np.array([0.0, 0.0, -1.0])
    w = 1.0 + float(a @ d)
    if w < 1e-12:  # d is +Z: half a turn about Y
        return Rotation.from_quat([0.0, 1.0, 0.0, 0.0])
    v = np.cross(a, d)
    return Rotation.from_quat([*v, w])


def _spin_rotation(axis: Any, radians: np.ndarray) -> np.ndarray:
    """(K, 4) quaternions (x, y, z, w) of turns by `radians` about `axis`, continuous in sign."""
    a = np.asarray(axis, dtype=np.float64)
    a = a / np.linalg.norm(a)
    half = np.asarray(radians, dtype=np.float64) / 2.0
    return np.concatenate([np.sin(half)[:, None] * a, np.cos(half)[:, None]], axis=1)


def _continuous(quats: np.ndarray) -> np.ndarray:
    """Flip signs so each quaternion lies in the same hemisphere as the one before it."""
    if len(quats) < 2:
        return quats
    dots = np.einsum("ij,ij->i", quats[1:], quats[:-1])
    signs = np.concatenate([[1.0], np.cumprod(np.where(dots < 0, -1.0, 1.0))])
    return quats * signs[:, None]


# -- the transform chain ----------------------------------------------------------------


@dataclass
class NodeSlots:
    """One glTF node of a chain: static T, R, S and at most one animated transform."""

    translation: np.ndarray | None = None
    rotation: Rotation | None = None
    scale: np.ndarray | None = None
    animated: Spin | CatmullRomPath | None = None

    @property
    def empty(self) -> bool:
        """True when the node holds nothing yet."""
        return (
            self.translation is None
            and self.rotation is None
            and self.scale is None
            and self.animated is None
        )

    def _moves_r(self) -> bool:
        return isinstance(self.animated, Spin) or (
            isinstance(self.animated, CatmullRomPath) and self.animated.align
        )

    def take(self, transform: Any) -> bool:
        """Append `transform` on the right if T.R.S of this node can still express it."""
        if isinstance(transform, Translate):
            if self.animated is not None:
                return False
            # T R S T(o) = T(t + R S o) R S
            offset = np.asarray(transform.offset, dtype=np.float64)
            if self.scale is not None:
                offset = offset * self.scale
            if self.rotation is not None:
                offset = self.rotation.apply(offset)
            base = self.translation if self.translation is not None else np.zeros(3)
            self.translation = base + offset
            return True
        if isinstance(transform, Rotate):
            if self._moves_r():
                return False
            if self.scale is not None and not np.all(self.scale == self.scale[0]):
                return False  # S R is a shear unless S is uniform (then S R = R S)
            axis = np.asarray(transform.axis, dtype=np.float64)
            turn = Rotation.from_rotvec(axis / np.linalg.norm(axis) * math.radians(transform.angle))
            self.rotation = turn if self.rotation is None else self.rotation * turn
            return True
        if isinstance(transform, Scale):
            factors = np.asarray(transform.factors, dtype=np.float64)
            self.scale = factors if self.scale is None else self.scale * factors
            return True
        if isinstance(transform, Spin):
            # its own node: rotation channel, after at most a static translation
            if self.animated is not None or self.rotation is not None or self.scale is not None:
                return False
            self.animated = transform
            return True
        if isinstance(transform, CatmullRomPath):
            if not self.empty:
                return False
            self.animated = transform
            return True
        raise MeshgenError(f"cannot export a transform of type {type(transform).__name__}")

    def label(self) -> str:
        """What this node does, for the name of a node in the middle of a chain."""
        if isinstance(self.animated, Spin):
            return "spin"
        if isinstance(self.animated, CatmullRomPath):
            return "path"
        return "transform"


def transform_chain(transforms: list[Any]) -> list[NodeSlots]:
    """Ordered transforms packed left to right into as few T.R.S nodes as express them exactly.

    Static runs share a node while one T.R.S can hold them; every animated transform gets a
    node of its own, which may also hold the static parts its channel leaves free (a
    translation before a spin; rotations after a path that is not aligned; scales after).
    """
    chain = [NodeSlots()]
    for transform in transforms:
        if not chain[-1].take(transform):
            chain.append(NodeSlots())
            if not chain[-1].take(transform):  # pragma: no cover - an empty node takes anything
                raise AssertionError(transform)
    return chain


# -- the document -----------------------------------------------------------------------


@dataclass
class ImageFile:
    """An image to write beside a .gltf: its file name (the uri is that, percent-encoded)."""

    name: str
    data: bytes


@dataclass
class Document:
    """A glTF document under construction: the pygltflib model and the binary buffer's pieces.

    Pieces are kept as they are (NumPy arrays are not copied into one blob) and written one
    after another, each starting on a 4-byte boundary.
    """

    embed_images: bool = True
    name_image: Callable[[str, bytes], str] | None = None
    gltf: g.GLTF2 = field(default_factory=lambda: g.GLTF2(
        asset=g.Asset(generator=f"meshgen {__version__}", version="2.0")
    ))
    pieces: list[memoryview] = field(default_factory=list)
    length: int = 0
    image_files: list[ImageFile] = field(default_factory=list)
    _mesh_attributes: dict[int, tuple[dict[str, int], int]] = field(default_factory=dict)
    _time_accessors: dict[bytes, int] = field(default_factory=dict)
    _images: dict[str, int] = field(default_factory=dict)
    _materials: dict[tuple, int] = field(default_factory=dict)
    _gltf_meshes: dict[tuple, int] = field(default_factory=dict)
    _sampler: int | None = None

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
        if bounds:
            cast = float if component == FLOAT else int
            low, high = ([cast(v) for v in side] for side in _column_bounds(rows))
            finite = all(map(math.isfinite, low + high))  # NaN and inf reach min or max
        else:
            # a float64 sum of float32 data cannot overflow: it is finite iff every value is
            finite = math.isfinite(float(np.sum(rows, dtype=np.float64)))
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
            flipped = np.empty_like(mesh.uvs)
            flipped[:, 0] = mesh.uvs[:, 0]
            np.subtract(np.float32(1.0), v, out=flipped[:, 1])  # glTF: (0, 0) is upper-left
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
                )
            )
        self.gltf.meshes.append(g.Mesh(name=name, primitives=primitives))
        self._gltf_meshes[key] = len(self.gltf.meshes) - 1
        return self._gltf_meshes[key]

    # -- materials and textures ----------------------------------------------------
    def image(self, path: Path) -> int:
        """An image (PNG or JPEG as it is, anything else converted to PNG), once per file."""
        key = str(path)
        if key in self._images:
            return self._images[key]
        try:
            data = path.read_bytes()
        except OSError as exc:
            raise MeshgenError(f"cannot read texture: {exc.strerror}", file=path) from None
        mime = _image_mime(data)
        if mime is None:
            data, mime = _to_png(data, path), "image/png"
        if self.embed_images:
            view = self.buffer_view(data)
            self.gltf.images.append(g.Image(name=path.stem, bufferView=view, mimeType=mime))
        else:
            suffix = ".png" if mime == "image/png" else ".jpg"
            wanted = path.stem + (path.suffix if _image_mime_for(path.suffix) == mime else suffix)
            file_name = self.name_image(wanted, data) if self.name_image else wanted
            self.image_files.append(ImageFile(file_name, data))
            self.gltf.images.append(g.Image(name=path.stem, uri=quote(file_name), mimeType=mime))
        self._images[key] = len(self.gltf.images) - 1
        return self._images[key]

    def texture(self, path: Path) -> int:
        """A texture of the image at `path` with the one REPEAT/LINEAR sampler."""
        if self._sampler is None:
            self.gltf.samplers.append(
                g.Sampler(
                    magFilter=LINEAR_FILTER, minFilter=LINEAR_FILTER, wrapS=REPEAT, wrapT=REPEAT
                )
            )
            self._sampler = len(self.gltf.samplers) - 1
        source = self.image(path)
        for index, existing in enumerate(self.gltf.textures):
            if existing.source == source:
                return index
        self.gltf.textures.append(g.Texture(sampler=self._sampler, source=source))
        return len(self.gltf.textures) - 1

    def material(self, model: Model) -> int:
        """The glTF material of a model's Phong material and texture (docs/export.md), shared."""
        mat: Material = model.material
        key = (mat, None if model.texture is None else str(model.texture))
        if key in self._materials:
            return self._materials[key]
        pbr = g.PbrMetallicRoughness(
            baseColorFactor=[*_unit01(mat.diffuse), 1.0],
            metallicFactor=0.0,
            roughnessFactor=mat.roughness(),
        )
        extras: dict[str, Any] = {}
        if model.texture is not None:
            if Path(model.texture).is_file():
                pbr.baseColorTexture = g.TextureInfo(index=self.texture(Path(model.texture)))
            else:
                # the scene reader already warned; the file name is kept, not the picture
                extras["missing_texture"] = str(model.texture)
        self._use_extension("KHR_materials_specular")
        material = g.Material(
            name=f"material{len(self.gltf.materials)}",
            pbrMetallicRoughness=pbr,
            emissiveFactor=_unit01(mat.emissive),
            extensions={
                "KHR_materials_specular": {
                    "specularColorFactor": [max(v, 0.0) for v in _floats(mat.specular)]
                }
            },
            # Phong has terms PBR has not: the whole material is kept for readers that want it
            extras={
                **extras,
                "phong": {
                    "ambient": _floats(mat.ambient),
                    "diffuse": _floats(mat.diffuse),
                    "specular": _floats(mat.specular),
                    "emissive": _floats(mat.emissive),
                    "shininess": float(mat.shininess),
                }
            },
        )
        self.gltf.materials.append(material)
        self._materials[key] = len(self.gltf.materials) - 1
        return self._materials[key]

    def _use_extension(self, name: str) -> None:
        if name not in self.gltf.extensionsUsed:
            self.gltf.extensionsUsed.append(name)

    # -- nodes ----------------------------------------------------------------------
    def add_node(self, node: g.Node) -> int:
        """Append a node; returns its index."""
        self.gltf.nodes.append(node)
        return len(self.gltf.nodes) - 1

    def light(self, light: Light, name: str) -> int:
        """A KHR_lights_punctual light on a new node placed and turned as docs/export.md says."""
        self._use_extension("KHR_lights_punctual")
        definition: dict[str, Any] = {
            "name": name,
            "type": light.kind,
            "color": _unit01(light.diffuse),
            "intensity": LIGHT_INTENSITY,
            "extras": {"ambient": _floats(light.ambient), "specular": _floats(light.specular)},
        }
        node = g.Node(name=name)
        if light.kind in ("point", "spot"):
            node.translation = _floats(light.position)
        if light.kind == "directional":
            # the course's dir points at the light; glTF's light travels along local -Z
            node.rotation = _quat(_turn_minus_z_to(-np.asarray(light.direction, float)))
        elif light.kind == "spot":
            if not light.cutoff > 0:
                raise MeshgenError(f"spot light cutoff must be > 0 degrees, got {light.cutoff}")
            node.rotation = _quat(_turn_minus_z_to(light.direction))
            definition["spot"] = {
                "innerConeAngle": 0.0,
                "outerConeAngle": min(math.radians(light.cutoff), math.pi / 2),
            }
        lights = self.gltf.extensions.setdefault("KHR_lights_punctual", {"lights": []})["lights"]
        lights.append(definition)
        node.extensions = {"KHR_lights_punctual": {"light": len(lights) - 1}}
        return self.add_node(node)

    def camera(self, camera: Camera, aspect_ratio: float) -> int:
        """A perspective camera on a node placed by the camera's look-at matrix."""
        if not 0 < camera.near < camera.far:
            raise MeshgenError(
                f"camera needs 0 < near < far, got near={camera.near} far={camera.far}"
            )
        if not 0 < camera.fov < 180:
            raise MeshgenError(f"camera fov must be in (0, 180) degrees, got {camera.fov}")
        self.gltf.cameras.append(
            g.Camera(
                name="camera",
                type="perspective",
                perspective=g.Perspective(
                    yfov=math.radians(camera.fov),
                    znear=float(camera.near),
                    zfar=float(camera.far),
                    aspectRatio=float(aspect_ratio),
                ),
            )
        )
        matrix = camera.matrix()
        return self.add_node(
            g.Node(
                name="camera",
                camera=len(self.gltf.cameras) - 1,
                translation=_floats(matrix[:3, 3]),
                rotation=_quat(Rotation.from_matrix(matrix[:3, :3])),
            )
        )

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
        """The document as UTF-8 JSON."""
        text = self.gltf.to_json(allow_nan=False, indent=indent)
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


def _column_bounds(rows: np.ndarray, block: int = 1024) -> tuple[np.ndarray, np.ndarray]:
    """Per-column min and max of an (N, K) array.

    NumPy's `.min(axis=0)` over a narrow (N, 3) array is slow (it walks the short axis
    innermost); viewing the rows as (N / block, K * block) makes the reduction run along
    long contiguous rows, then the block partial results are folded.
    """
    n, k = rows.shape
    whole = n - n % block
    if whole == 0:
        return rows.min(axis=0), rows.max(axis=0)
    wide = np.ascontiguousarray(rows[:whole]).reshape(-1, k * block)
    low = wide.min(axis=0).reshape(block, k).min(axis=0)
    high = wide.max(axis=0).reshape(block, k).max(axis=0)
    if whole < n:
        low = np.minimum(low, rows[whole:].min(axis=0))
        high = np.maximum(high, rows[whole:].max(axis=0))
    return low, high


def _image_mime(data: bytes) -> str | None:
    # PNG and JPEG signatures (PNG spec 5.2; JPEG SOI marker FF D8 followed by a marker FF)
    if data.startswith(b"\x89PNG\r\n\x1a\n"):
        return "image/png"
    if data.startswith(b"\xff\xd8\xff"):
        return "image/jpeg"
    return None


def _image_mime_for(suffix: str) -> str | None:
    return {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg"}.get(suffix.lower())


def _to_png(data: bytes, path: Path) -> bytes:
    import io

    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(io.BytesIO(data)) as image:
            out = io.BytesIO()
            image.save(out, format="PNG")
    except (UnidentifiedImageError, OSError, ValueError) as exc:
        raise MeshgenError(f"texture is not an image meshgen can read: {exc}", file=path) from None
    return out.getvalue()


# -- whole documents --------------------------------------------------------------------


def mesh_document(mesh: Mesh, name: str, doc: Document) -> Document:
    """One node holding one mesh with OpenGL's default material (what the course draws)."""
    material = doc.material(Model(file=name, mesh=mesh))
    index = doc.gltf_mesh([(mesh, material)], mesh.name or name)
    doc.gltf.nodes.append(g.Node(name=mesh.name or name, mesh=index))
    doc.gltf.scenes = [g.Scene(name=mesh.name or name, nodes=[0])]
    doc.gltf.scene = 0
    return doc


def scene_document(scene: Scene, doc: Document, aspect_ratio: float = DEFAULT_ASPECT_RATIO) -> (
    Document
):
    """The scene's hierarchy, meshes, materials, lights, camera and one looping animation."""
    duration = scene.loop_duration()
    animation = g.Animation(name="loop")
    top = scene.root
    if top.transforms or top.models or top.lights:
        roots = [_scene_node(top, doc, animation, duration)]
    else:  # an empty root is only a grouping: the glTF scene is that already
        roots = [_scene_node(child, doc, animation, duration) for child in top.children]
    if scene.camera is not None:
        roots.append(doc.camera(scene.camera, aspect_ratio))
    if animation.channels:
        doc.gltf.animations.append(animation)
    name = scene.path.stem if scene.path is not None else None
    doc.gltf.scenes = [g.Scene(name=name, nodes=roots)]
    doc.gltf.scene = 0
    return doc


def _scene_node(node: Node, doc: Document, animation: g.Animation, duration: float) -> int:
    """Write a scene node as its chain of glTF nodes; returns the outermost one's index."""
    chain = transform_chain(node.transforms)
    indices = []
    for position, slots in enumerate(chain):
        last = position == len(chain) - 1
        gnode = g.Node(name=node.name if last else f"{node.name}_{slots.label()}{position}")
        if slots.translation is not None:
            gnode.translation = _floats(slots.translation)
        if slots.rotation is not None:
            gnode.rotation = _quat(slots.rotation)
        if slots.scale is not None:
            gnode.scale = _floats(slots.scale)
        index = doc.add_node(gnode)
        if slots.animated is not None:
            _animate(doc, animation, index, slots.animated, duration)
        if indices:
            doc.gltf.nodes[indices[-1]].children = [index]
        indices.append(index)
    inner = doc.gltf.nodes[indices[-1]]
    models = [model for model in node.models]
    if models:
        parts = []
        for model in models:
            if model.mesh is None:
                raise MeshgenError(f"model {model.file!r} has no mesh loaded", file=model.file)
            parts.append((model.mesh, doc.material(model)))
        first = models[0]
        inner.mesh = doc.gltf_mesh(parts, first.name or Path(first.file).stem)
    children = [
        doc.light(light, f"{node.name}_light{k}") for k, light in enumerate(node.lights)
    ]
    children += [_scene_node(child, doc, animation, duration) for child in node.children]
    if children:
        inner.children = children
    return indices[0]


def spin_keys(spin: Spin, duration: float) -> tuple[np.ndarray, np.ndarray]:
    """Key times and (K, 4) quaternions of a spin over [0, duration], a key per quarter turn."""
    step = spin.time * SPIN_KEY_DEGREES / 360.0
    times = _key_times(step, duration, f"a {spin.time:g} s spin")
    return times, _spin_rotation(spin.axis, 2.0 * math.pi * times / spin.time)


def path_keys(path: CatmullRomPath, duration: float) -> tuple[np.ndarray, np.ndarray]:
    """Key times and (K, 3, 3) [in-tangent, value, out-tangent] of an exact CUBICSPLINE path.

    Key i at t = i T/N holds P[i mod N] with tangent m[i] / (T/N), m[i] = (P[i+1] - P[i-1]) / 2:
    glTF's cubic Hermite segment is then the course's Catmull-Rom segment (docs/export.md). A key
    at the end of the clip that falls inside a segment gets the curve's value and velocity
    there; the cubic between it and the previous key is the same cubic, so still exact.
    """
    points = path.points
    n = len(points)
    step = path.time / n
    times = _key_times(step, duration, f"a {path.time:g} s path")
    tangents = (np.roll(points, -1, axis=0) - np.roll(points, 1, axis=0)) / 2.0 / step
    ordinal = np.rint(times / step).astype(np.int64)
    on_key = np.isclose(ordinal * step, times, rtol=0, atol=1e-9 * max(1.0, duration))
    keys = np.empty((len(times), 3, 3))
    keys[:, 1] = points[ordinal % n]
    keys[:, 0] = keys[:, 2] = tangents[ordinal % n]
    off = ~on_key
    if off.any():
        keys[off, 1] = path.position(times[off])
        keys[off, 0] = keys[off, 2] = path.velocity(times[off])
    return times, keys


def align_keys(path: CatmullRomPath, duration: float) -> tuple[np.ndarray, np.ndarray]:
    """Key times and (K, 4) quaternions of an aligned path's frame, sampled in time order."""
    step = path.time / len(path.points) / ALIGN_SAMPLES_PER_SEGMENT
    times = _key_times(step, duration, f"a {path.time:g} s aligned path")
    frames = path.frames(times, FrameState())
    return times, _continuous(Rotation.from_matrix(frames).as_quat())


def _key_times(step: float, duration: float, what: str) -> np.ndarray:
    """0, step, 2 step, ... up to `duration`, which is always the last key."""
    count = int(math.floor(duration / step + 1e-9))
    if count + 1 > MAX_KEYS:
        raise MeshgenError(
            f"{what} would need {count + 1:,} keys to repeat through the {duration:g} s clip "
            f"(the longest period); at most {MAX_KEYS:,} are written. Are some times in "
            "milliseconds?"
        )
    times = np.arange(count + 1) * step
    if duration - times[-1] > 1e-9 * max(1.0, duration):
        times = np.append(times, duration)
    else:
        times[-1] = duration
    return times


def _animate(
    doc: Document, animation: g.Animation, node: int, transform: Any, duration: float
) -> None:
    if isinstance(transform, Spin):
        times, quats = spin_keys(transform, duration)
        doc.channel(animation, node, "rotation", times, quats, "LINEAR")
        return
    times, keys = path_keys(transform, duration)
    doc.channel(animation, node, "translation", times, keys.reshape(-1, 3), "CUBICSPLINE")
    if transform.align:
        times, quats = align_keys(transform, duration)
        doc.channel(animation, node, "rotation", times, quats, "LINEAR")
