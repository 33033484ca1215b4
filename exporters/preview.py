"""Lit preview pictures and animations of a Mesh or a Scene, drawn off-screen with pyrender.

Owns the translation of a meshgen Scene (lights, materials, textures, camera, animated
transforms) into a pyrender scene, and the PNG / GIF / MP4 outputs. pyrender itself is
reached only through exporters._pyrender (platform choice and patches).

How the course's OpenGL fixed-function scene is drawn with pyrender's PBR shader
--------------------------------------------------------------------------------
Colours are passed as they are (linear factors, like the glTF export), and pyrender's
shader gamma-corrects its output (x^(1/2.2)).

- Material (the glTF exporter's mapping): baseColor = diffuse (times the texture),
  metallic = 0, roughness = sqrt(2 / (shininess + 2)) when the specular colour is not
  black and 1 when it is (OpenGL draws no highlight then), emissive = emissive. The
  specular colour itself has no counterpart (pyrender's dielectric reflects 4 %).
- Ambient: OpenGL adds material.ambient x (0.2 global ambient + the lights' ambient
  colours), independent of the surface's orientation, so that constant is added to the
  emissive factor of the material (and modulated by the texture, like GL_MODULATE, by
  giving the texture as the emissive texture too). pyrender's own ambient light is 0.
- Lights get intensity pi, so a white surface facing a white light comes out white
  (pyrender's Lambert term is albedo / pi). POINT: at its position; DIRECTIONAL: the
  course's `dir` points at the light, so the light shines along -dir; SPOT: from its
  position along `dir`, outer cone = cutoff, inner cone a little narrower (OpenGL's edge
  is hard; pyrender needs inner < outer); cutoff 180 (OpenGL's "not a spot") or above 90
  is drawn as a point light. No distance falloff, as OpenGL's default attenuation
  (see exporters._pyrender for the shader patch). Positions go through the node's world
  matrix, directions through its 3x3 part, as glLightfv does with the modelview matrix.
- A scene without lights gets a default rig: a key light from the viewer's upper left
  and a weaker fill from the lower right, both turning with the camera.
- Back faces are culled, as in the course's engine. Texture coordinates keep their
  lower-left origin: pyrender flips the image rows when it uploads a texture, so (0, 0)
  samples the image's lower-left corner, as OpenGL does (tested with an asymmetric image).
  Textures repeat (GL_REPEAT); a texture on a mesh without UVs, or whose file is missing
  (the scene reader has warned about it), is left out; an unreadable image is an error.
- Camera: the scene's <camera> (position, lookAt, up, vertical fov, near, far), else a
  framing camera looking at the centre of the scene's bounds (over its whole loop, so an
  animation never leaves the picture) from the front right, above.
- Wireframe overlay: each mesh's edges drawn as lines, pulled towards the eye by a
  uniform scale about the eye point (so they project to the same pixels but win the
  depth test against their own faces, like glPolygonOffset). Axes: X red, Y green,
  Z blue lines from the origin. Both are unlit (emissive-only line materials).
- Animated transforms are evaluated with a fresh FrameState for every frame, so the
  picture at t depends on t alone (and repeats every loop period).
- The interactive viewer (exporters.viewer) draws the same translated scene in a window:
  it poses it with one FrameState carried through time, toggles the axes (show_axes),
  turns the default rig with its camera (follow_camera) and adds line loops (line_mesh).
"""

from __future__ import annotations

import atexit
import io
import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from meshgen.exporters.registry import Format, register
from meshgen.scenes.model import Camera, Light, Material, Model, Node, Scene
from meshgen.scenes.transforms import FrameState

from meshgen.errors import MeshgenError, ParameterError
from meshgen.fileio import atomic_output, atomic_path
from meshgen.mesh import Mesh, vertex_normals

Color = tuple[float, float, float]
RGBA = tuple[float, float, float, float]
Progress = Callable[[int, int], None]
Subject = Mesh | Scene

DEFAULT_SIZE = (512, 512)
DEFAULT_BACKGROUND: RGBA = (0.0, 0.0, 0.0, 1.0)
GLOBAL_AMBIENT = 0.2  # OpenGL's default GL_LIGHT_MODEL_AMBIENT
LIGHT_INTENSITY = math.pi  # pyrender's diffuse term is albedo / pi
GAMMA = 2.2  # pyrender's shader writes colour^(1/2.2)
WIRE_OFFSET = 2e-3  # relative pull of wire lines towards the eye
FRAMING_FOV = 45.0  # vertical field of view of the framing camera, degrees
FRAMING_DIRECTION = (0.45, 0.42, 0.79)  # from the target towards the framing camera
FRAMING_SAMPLES = 24  # times sampled over one loop to bound an animated scene
MAX_SIZE = 8192
WIRE_COLOR = (0.08, 0.08, 0.1)
AXIS_COLORS = ((1.0, 0.0, 0.0), (0.0, 0.8, 0.0), (0.1, 0.3, 1.0))

# the default rig: (direction towards the light in camera space, relative strength)
DEFAULT_RIG = (((-0.45, 0.55, 0.70), 0.8), ((0.55, -0.25, 0.80), 0.25))


# --------------------------------------------------------------------------------------
# parsing helpers the CLI shares
# --------------------------------------------------------------------------------------
def parse_size(text: str) -> tuple[int, int]:
    """'WxH' (or a single N for a square) as (width, height) in pixels."""
    parts = text.lower().replace("*", "x").split("x")
    try:
        values = [int(p) for p in parts]
    except ValueError:
        raise ParameterError(f"size must be WxH in pixels, like 512x384, got {text!r}") from None
    if len(values) == 1:
        values = values * 2
    if len(values) != 2 or not all(1 <= v <= MAX_SIZE for v in values):
        raise ParameterError(f"size must be WxH with 1..{MAX_SIZE} pixels each, got {text!r}")
    return values[0], values[1]


def parse_color(text: str | Sequence[float]) -> RGBA:
    """A colour as RGBA 0..1: a name or #hex (Pillow's names), 'r,g,b[,a]' or 'transparent'.

    Comma-separated values are 0..1 unless one of them is above 1 (then 0..255).
    """
    if not isinstance(text, str):
        values = [float(v) for v in text]
    elif text.strip().lower() in ("transparent", "none"):
        return (0.0, 0.0, 0.0, 0.0)
    elif "," in text:
        try:
            values = [float(v) for v in text.split(",")]
        except ValueError:
            raise ParameterError(f"colour must be numbers r,g,b[,a], got {text!r}") from None
        if any(v > 1.0 for v in values):
            values = [v / 255.0 for v in values]
    else:
        from PIL import ImageColor

        try:
            rgb = ImageColor.getrgb(text.strip())
        except ValueError:
            raise ParameterError(
                f"unknown colour {text!r} (a name like 'white', #rrggbb, r,g,b or 'transparent')"
            ) from None
        values = [c / 255.0 for c in rgb]
    if len(values) == 3:
        values.append(1.0)
    if len(values) != 4 or not all(0.0 <= v <= 1.0 for v in values):
        raise ParameterError(f"colour needs 3 or 4 components in 0..1 (or 0..255), got {text!r}")
    return (values[0], values[1], values[2], values[3])


def frame_times(frames: int, duration: float, start: float = 0.0) -> np.ndarray:
    """`frames` times from `start` spaced duration/frames apart (the end is not repeated)."""
    if int(frames) != frames or frames < 1:
        raise ParameterError(f"frames must be a whole number >= 1, got {frames}")
    if not (math.isfinite(duration) and duration >= 0):
        raise ParameterError(f"duration must be >= 0 seconds, got {duration}")
    return start + np.arange(int(frames)) * (duration / int(frames))


# --------------------------------------------------------------------------------------
# results
# --------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Frame:
    """One rendered picture: colour (H, W, 3|4) uint8, depth (H, W) float32 (0 = empty)."""

    color: np.ndarray
    depth: np.ndarray
    time: float = 0.0

    @property
    def foreground(self) -> np.ndarray:
        """(H, W) bool: pixels where a model, wire or axis was drawn."""
        return self.depth > 0

    def png_bytes(self) -> bytes:
        """The picture as PNG file contents."""
        from PIL import Image

        buffer = io.BytesIO()
        Image.fromarray(self.color).save(buffer, format="PNG")
        return buffer.getvalue()


# --------------------------------------------------------------------------------------
# geometry helpers
# --------------------------------------------------------------------------------------
def _normalize(v: np.ndarray) -> np.ndarray:
    length = float(np.linalg.norm(v))
    if length < 1e-12 or not math.isfinite(length):
        raise MeshgenError(f"cannot normalise the direction {np.asarray(v).tolist()}")
    return np.asarray(v, dtype=np.float64) / length


def _pose_with_z(z_axis: np.ndarray, position: np.ndarray | None = None) -> np.ndarray:
    """A rigid 4x4 whose local +Z is `z_axis` (pyrender lights shine along local -Z)."""
    z = _normalize(z_axis)
    helper = np.array([0.0, 1.0, 0.0]) if abs(z[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
    x = _normalize(np.cross(helper, z))
    y = np.cross(z, x)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2] = x, y, z
    if position is not None:
        pose[:3, 3] = position
    return pose


def _unique_edges(triangles: np.ndarray, vertex_count: int) -> np.ndarray:
    """(E, 2) uint32 undirected edges of a triangle list, each once."""
    tri = triangles.astype(np.int64)
    pairs = np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]])
    pairs.sort(axis=1)
    keys = np.unique(pairs[:, 0] * max(vertex_count, 1) + pairs[:, 1])
    return np.stack([keys // max(vertex_count, 1), keys % max(vertex_count, 1)], axis=1).astype(
        np.uint32
    )


def _box_corners(box: np.ndarray) -> np.ndarray:
    idx = np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)])
    return box[idx, [0, 1, 2]]


def _bounding_sphere(scene: Scene) -> tuple[np.ndarray, float]:
    """Centre and radius of the scene's bounds over one loop (sampled when animated)."""
    loop = scene.loop_duration()
    times = [0.0] if loop <= 0 else np.linspace(0.0, loop, FRAMING_SAMPLES, endpoint=False)
    low, high = np.full(3, np.inf), np.full(3, -np.inf)
    for t in times:
        box = scene.bounds(float(t), FrameState())
        if not np.any(box):  # no drawable model at all
            continue
        low, high = np.minimum(low, box[0]), np.maximum(high, box[1])
    if not np.isfinite(low).all():
        return np.zeros(3), 1.0
    centre = (low + high) / 2.0
    radius = float(np.linalg.norm(high - low)) / 2.0
    return centre, radius if radius > 0 else 1.0


def framing_camera(scene: Scene, aspect: float = 1.0) -> Camera:
    """A camera that sees the whole scene (over its loop) from the front right, above."""
    centre, radius = _bounding_sphere(scene)
    half_v = math.radians(FRAMING_FOV) / 2.0
    half = min(half_v, math.atan(math.tan(half_v) * aspect))
    distance = radius / math.sin(half) * 1.05
    eye = centre + distance * _normalize(np.asarray(FRAMING_DIRECTION))
    return Camera(
        position=tuple(eye.tolist()),
        look_at=tuple(centre.tolist()),
        up=(0.0, 1.0, 0.0),
        fov=FRAMING_FOV,
        near=max(distance - 1.5 * radius, distance * 1e-3),
        far=distance + 2.0 * radius,
    )


def as_scene(subject: Subject) -> Scene:
    """A Scene as it is, or a Mesh wrapped as the one model of a scene (default material)."""
    if isinstance(subject, Scene):
        return subject
    if isinstance(subject, Mesh):
        root = Node(name="scene", models=[Model(file=subject.name or "mesh", mesh=subject)])
        return Scene(root=root)
    raise MeshgenError(f"can only preview a Mesh or a Scene, not {type(subject).__name__}")


def _over(color: np.ndarray, depth: np.ndarray, background: RGBA) -> np.ndarray:
    """RGBA uint8 of a render on (0,0,0,0) put over a translucent background colour.

    `color` is premultiplied by coverage (its alpha), or RGB with coverage taken from
    the depth buffer where the platform has no multisampled alpha (OSMesa).
    """
    rgb = color[..., :3].astype(np.float64) / 255.0
    if color.shape[2] == 4:
        cover = color[..., 3].astype(np.float64) / 255.0
    else:
        cover = (depth > 0).astype(np.float64)
        rgb = rgb * cover[..., None]
    back = np.asarray(background, dtype=np.float64)
    alpha = cover + (1.0 - cover) * back[3]
    premultiplied = rgb + ((1.0 - cover) * back[3])[..., None] * back[:3]
    straight = np.divide(
        premultiplied,
        alpha[..., None],
        out=np.zeros_like(premultiplied),
        where=alpha[..., None] > 0,
    )
    out = np.concatenate([straight, alpha[..., None]], axis=2)
    return np.round(np.clip(out, 0.0, 1.0) * 255.0).astype(np.uint8)


# --------------------------------------------------------------------------------------
# the renderer
# --------------------------------------------------------------------------------------
_shared: dict[str, Any] = {}


def _offscreen(width: int, height: int, platform: str | None) -> Any:
    """One OffscreenRenderer per process, resized on demand (contexts are slow to make)."""
    from meshgen.exporters import _pyrender

    renderer = _shared.get("renderer")
    if renderer is None:
        renderer = _pyrender.offscreen_renderer(width, height, platform)
        _shared["renderer"] = renderer
        atexit.register(close)
    else:
        _pyrender.choose_platform(platform)  # refuses a switch the process cannot make
    renderer.viewport_width, renderer.viewport_height = width, height
    return renderer


def close() -> None:
    """Free the shared OpenGL context (done at exit, while PyOpenGL can still clean up)."""
    renderer = _shared.pop("renderer", None)
    if renderer is not None:
        renderer.delete()  # the next render makes a new context


def _roughness(material: Material) -> float:
    if not any(material.specular):
        return 1.0
    return material.roughness()


class Previewer:
    """A scene translated to pyrender once, then drawn at any time t.

    size is (width, height) in pixels; background an RGBA colour (or anything
    parse_color reads); camera overrides the scene's; platform is "egl" or "osmesa"
    (default: automatic, see exporters._pyrender).
    """

    def __init__(
        self,
        subject: Subject,
        *,
        size: tuple[int, int] = DEFAULT_SIZE,
        background: RGBA | str = DEFAULT_BACKGROUND,
        wireframe: bool = False,
        axes: bool = False,
        camera: Camera | None = None,
        wire_color: Color | None = None,
        platform: str | None = None,
    ) -> None:
        from meshgen.exporters import _pyrender

        width, height = (int(size[0]), int(size[1]))
        if not (1 <= width <= MAX_SIZE and 1 <= height <= MAX_SIZE):
            raise ParameterError(f"image size must be 1..{MAX_SIZE} pixels each, got {size}")
        self.scene = as_scene(subject)
        self.size = (width, height)
        self.background = parse_color(background)
        self.platform = platform
        self._pr = _pyrender.load(platform)
        self.camera = camera or self.scene.camera or framing_camera(self.scene, width / height)
        self._camera_pose = self.camera.matrix()
        self._nodes = self.scene.nodes()
        self._index = {id(node): i for i, node in enumerate(self._nodes)}
        self.wire_color = wire_color or WIRE_COLOR
        self._build(wireframe, axes)

    # -- translation -------------------------------------------------------------------
    def _build(self, wireframe: bool, axes: bool) -> None:
        pr = self._pr
        self._pscene = pr.Scene(bg_color=list(self.background), ambient_light=[0.0, 0.0, 0.0])
        cam = self.camera
        if not (0.0 < cam.fov < 180.0):
            raise MeshgenError(f"camera fov must be between 0 and 180 degrees, got {cam.fov}")
        if not (0.0 < cam.near < cam.far):
            raise MeshgenError(f"camera needs 0 < near < far, got near {cam.near} far {cam.far}")
        self._pscene.add(
            pr.PerspectiveCamera(yfov=math.radians(cam.fov), znear=cam.near, zfar=cam.far),
            pose=self._camera_pose,
        )
        lights = self.scene.lights()
        ambient = np.full(3, GLOBAL_AMBIENT)
        for _, light in lights:
            ambient += np.asarray(light.ambient, dtype=np.float64)
        self._ambient = ambient
        # models: one pyrender mesh per (mesh, material, texture), shared by nodes
        self._textures: dict[Path, Any] = {}
        meshes: dict[tuple, Any] = {}
        wires: dict[int, Any] = {}
        self._model_nodes: list[tuple[int, Any]] = []
        self._wire_nodes: list[tuple[int, Any]] = []
        for node, model in self.scene.models():
            if model.mesh is None:
                raise MeshgenError(
                    f"model {model.file!r} has no mesh loaded",
                    file=model.source.file,
                    line=model.source.line,
                    element="model",
                )
            if model.mesh.triangle_count == 0:
                continue
            key = (id(model.mesh), model.material, model.texture)
            if key not in meshes:
                meshes[key] = self._mesh(model)
            self._model_nodes.append((self._index[id(node)], self._pscene.add(meshes[key])))
            if wireframe:
                if id(model.mesh) not in wires:
                    wires[id(model.mesh)] = self._wire(model.mesh)
                wire_node = self._pscene.add(wires[id(model.mesh)])
                self._wire_nodes.append((self._index[id(node)], wire_node))
        # the eye-centred scale that pulls wire lines in front of their faces
        eye = self._camera_pose[:3, 3]
        pull = np.eye(4)
        pull[:3, :3] *= 1.0 - WIRE_OFFSET
        pull[:3, 3] = eye * WIRE_OFFSET
        self._wire_pull = pull
        # lights
        self._light_nodes: list[tuple[int, Light, Any]] = []
        self._rig_nodes: list[tuple[Any, np.ndarray]] = []  # (node, pose relative to camera)
        if lights:
            for node, light in lights:
                self._light_nodes.append((self._index[id(node)], light, self._light(light)))
        else:
            for direction, strength in DEFAULT_RIG:
                relative = _pose_with_z(np.asarray(direction))
                rig = self._pscene.add(
                    pr.DirectionalLight(color=np.ones(3), intensity=LIGHT_INTENSITY * strength),
                    pose=self._camera_pose @ relative,
                )
                self._rig_nodes.append((rig, relative))
        self._axes_node: Any = None
        self.show_axes(axes)

    @property
    def pyrender_scene(self) -> Any:
        """The translated pyrender Scene (its poses are those of the latest pose(t))."""
        return self._pscene

    def show_axes(self, visible: bool) -> None:
        """Add the X/Y/Z axes to the scene, or take them out."""
        if visible and self._axes_node is None:
            self._axes_node = self._pscene.add(self._axes())
        elif not visible and self._axes_node is not None:
            self._pscene.remove_node(self._axes_node)
            self._axes_node = None

    def follow_camera(self, camera_pose: np.ndarray) -> None:
        """Turn the default light rig (scenes without lights) with a camera at this pose."""
        for rig, relative in self._rig_nodes:
            self._pscene.set_pose(rig, camera_pose @ relative)

    def line_mesh(
        self, positions: np.ndarray, indices: np.ndarray, color: Color, mode: int = 1
    ) -> Any:
        """An unlit pyrender Mesh of lines (mode 1 GL_LINES, 2 GL_LINE_LOOP) in one colour."""
        from meshgen.exporters import _pyrender

        prim = _pyrender.primitive(
            np.asarray(positions, dtype=np.float32), indices, mode=mode,
            material=self._line_material(color),
        )
        return self._pr.Mesh(primitives=[prim])

    def _mesh(self, model: Model) -> Any:
        pr, mesh, mat = self._pr, model.mesh, model.material
        normals = mesh.normals
        if normals is None:
            normals = vertex_normals(mesh.positions, mesh.triangles)
        texture = None
        if model.texture is not None and mesh.uvs is not None and Path(model.texture).exists():
            texture = self._texture(Path(model.texture))
        emissive = np.asarray(mat.emissive) + np.asarray(mat.ambient) * self._ambient
        material = pr.MetallicRoughnessMaterial(
            baseColorFactor=[*mat.diffuse, 1.0],
            metallicFactor=0.0,
            roughnessFactor=_roughness(mat),
            emissiveFactor=emissive.astype(np.float32),
            baseColorTexture=texture,
            emissiveTexture=texture if texture is not None and np.any(emissive) else None,
            doubleSided=False,
        )
        from meshgen.exporters import _pyrender

        prim = _pyrender.primitive(
            mesh.positions,
            mesh.triangles,
            normals=normals,
            texcoord_0=mesh.uvs if texture is not None else None,
            material=material,
        )
        return pr.Mesh(primitives=[prim], is_visible=True)

    def _texture(self, path: Path) -> Any:
        if path not in self._textures:
            from PIL import Image, UnidentifiedImageError

            try:
                with Image.open(path) as image:
                    pixels = np.asarray(image.convert("RGB"))
            except (OSError, UnidentifiedImageError) as exc:
                raise MeshgenError(f"cannot read the texture image: {exc}", file=path) from None
            sampler = self._pr.Sampler(wrapS=10497, wrapT=10497)  # GL_REPEAT, as glTF's REPEAT
            self._textures[path] = self._pr.Texture(
                source=pixels, source_channels="RGB", sampler=sampler
            )
        return self._textures[path]

    def _line_material(self, color: Color) -> Any:
        # unlit: black, fully metallic (no diffuse, no dielectric reflection), emissive
        # colour pre-distorted so the shader's gamma gives back `color`
        return self._pr.MetallicRoughnessMaterial(
            baseColorFactor=[0.0, 0.0, 0.0, 1.0],
            metallicFactor=1.0,
            roughnessFactor=1.0,
            emissiveFactor=np.power(np.asarray(color, dtype=np.float64), GAMMA).astype(np.float32),
        )

    def _wire(self, mesh: Mesh) -> Any:
        from meshgen.exporters import _pyrender

        edges = _unique_edges(mesh.triangles, mesh.vertex_count)
        prim = _pyrender.primitive(
            mesh.positions, edges, mode=1, material=self._line_material(self.wire_color)
        )
        return self._pr.Mesh(primitives=[prim])

    def _axes(self) -> Any:
        from meshgen.exporters import _pyrender

        centre, radius = _bounding_sphere(self.scene)
        length = 1.25 * (float(np.linalg.norm(centre)) + radius)
        prims = []
        for axis, color in enumerate(AXIS_COLORS):
            positions = np.zeros((2, 3), dtype=np.float32)
            positions[1, axis] = length
            prims.append(
                _pyrender.primitive(
                    positions, np.array([[0, 1]]), mode=1, material=self._line_material(color)
                )
            )
        return self._pr.Mesh(primitives=prims)

    @staticmethod
    def drawn_kind(light: Light) -> str:
        """How a course light is drawn: a spot with cutoff above 90 degrees is a point light."""
        if light.kind == "spot" and not 0.0 < light.cutoff <= 90.0:
            return "point"
        return light.kind

    def _light(self, light: Light) -> Any:
        pr = self._pr
        color = np.asarray(light.diffuse, dtype=np.float64)
        kind = self.drawn_kind(light)
        if kind == "directional":
            return self._pscene.add(pr.DirectionalLight(color=color, intensity=LIGHT_INTENSITY))
        if kind == "spot":
            outer = math.radians(light.cutoff)
            inner = outer - min(0.1 * outer, math.radians(2.0))
            return self._pscene.add(
                pr.SpotLight(
                    color=color,
                    intensity=LIGHT_INTENSITY,
                    innerConeAngle=inner,
                    outerConeAngle=outer,
                )
            )
        return self._pscene.add(pr.PointLight(color=color, intensity=LIGHT_INTENSITY))

    @classmethod
    def light_pose(cls, light: Light, world: np.ndarray) -> np.ndarray:
        """The pyrender pose of a course light in a node whose world matrix is `world`."""
        linear = world[:3, :3]
        position = linear @ np.asarray(light.position, dtype=np.float64) + world[:3, 3]
        direction = linear @ np.asarray(light.direction, dtype=np.float64)
        kind = cls.drawn_kind(light)
        if kind == "directional":
            # `direction` points at the light; pyrender shines along -Z, so +Z = direction
            return _pose_with_z(direction)
        if kind == "spot":
            # a spot shines along `direction`, so -Z = direction
            return _pose_with_z(-direction, position)
        pose = np.eye(4)
        pose[:3, 3] = position
        return pose

    # -- drawing -----------------------------------------------------------------------
    def pose(self, t: float = 0.0, state: FrameState | None = None) -> list[np.ndarray]:
        """Move every model, wire and light to where it is at time t; the world matrices.

        Aligned paths start from a fresh FrameState unless one carried through increasing
        times is given (as a real-time player does, to follow the engine's rule exactly).
        """
        worlds = self.scene.world_matrices(float(t), FrameState() if state is None else state)
        for index, pnode in self._model_nodes:
            self._pscene.set_pose(pnode, worlds[index])
        for index, pnode in self._wire_nodes:
            self._pscene.set_pose(pnode, self._wire_pull @ worlds[index])
        for index, light, pnode in self._light_nodes:
            self._pscene.set_pose(pnode, self.light_pose(light, worlds[index]))
        return worlds

    def render(self, t: float = 0.0) -> Frame:
        """The picture at time t (seconds)."""
        if not math.isfinite(t):
            raise ParameterError(f"time must be a finite number of seconds, got {t}")
        self.pose(t)
        renderer = _offscreen(self.size[0], self.size[1], self.platform)
        transparent = self.background[3] < 1.0
        flags = 0
        if transparent:
            # draw on a clear (0,0,0,0) background and put it over the colour afterwards
            self._pscene.bg_color = np.zeros(4)
            if renderer._platform.supports_framebuffers():
                flags = self._pr.RenderFlags.RGBA  # coverage of multisampled edges in alpha
        try:
            color, depth = renderer.render(self._pscene, flags=flags)
        except MeshgenError:
            raise
        except Exception as exc:  # GL errors from the driver
            raise MeshgenError(f"rendering failed: {type(exc).__name__}: {exc}") from exc
        finally:
            self._pscene.bg_color = np.asarray(self.background)
        depth = np.ascontiguousarray(depth, dtype=np.float32)
        if transparent:
            color = _over(color, depth, self.background)
        else:
            color = np.ascontiguousarray(color[..., :3])
        return Frame(color=color, depth=depth, time=float(t))

    def frames(self, times: Sequence[float], progress: Progress | None = None) -> Iterator[Frame]:
        """Frames at each of `times`, calling progress(done, total) after each."""
        total = len(times)
        for done, t in enumerate(times, start=1):
            frame = self.render(float(t))
            if progress is not None:
                progress(done, total)
            yield frame


# --------------------------------------------------------------------------------------
# one-call helpers and files
# --------------------------------------------------------------------------------------
def render(subject: Subject, t: float = 0.0, **options: Any) -> Frame:
    """Render a Mesh or a Scene at time t; options as for Previewer."""
    return Previewer(subject, **options).render(t)


def render_frames(
    scene: Subject, times: Sequence[float], progress: Progress | None = None, **options: Any
) -> list[Frame]:
    """Render a Mesh or a Scene at each of `times` (the scene is translated once)."""
    return list(Previewer(scene, **options).frames(times, progress))


def render_png_bytes(subject: Subject, t: float = 0.0, **options: Any) -> bytes:
    """PNG file contents of a Mesh or a Scene at time t (for reports that embed pictures)."""
    return render(subject, t, **options).png_bytes()


def write_png(subject: Subject, path: str | Path, t: float = 0.0, **options: Any) -> None:
    """Render and write a PNG atomically."""
    data = render_png_bytes(subject, t, **options)
    with atomic_output(path, "wb") as handle:
        handle.write(data)


def _opaque(frame: Frame, background: RGBA) -> np.ndarray:
    if frame.color.shape[2] == 3:
        return frame.color
    rgb = frame.color[..., :3].astype(np.float64)
    alpha = frame.color[..., 3:].astype(np.float64) / 255.0
    bg = np.asarray(background[:3]) * 255.0
    return np.round(rgb * alpha + bg * (1 - alpha)).astype(np.uint8)


def write_animation(
    scene: Subject,
    path: str | Path,
    *,
    frames: int = 48,
    duration: float | None = None,
    start: float = 0.0,
    progress: Progress | None = None,
    **options: Any,
) -> None:
    """Render `frames` pictures over `duration` seconds (default: one loop) to a GIF or MP4.

    The file plays in real time (each frame shows for duration / frames seconds) and
    loops; frames are opaque (a transparent background is flattened onto its colour).
    MP4 needs the optional package imageio-ffmpeg.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in (".gif", ".mp4"):
        raise MeshgenError("an animation is written as .gif or .mp4", file=path)
    if suffix == ".mp4":
        import importlib.util

        if importlib.util.find_spec("imageio_ffmpeg") is None:
            raise MeshgenError(
                "writing MP4 needs the optional package imageio-ffmpeg "
                "(pip install imageio-ffmpeg); write a .gif instead",
                file=path,
            )
    previewer = Previewer(scene, **options)
    if duration is None:
        duration = previewer.scene.loop_duration()
        if duration <= 0:
            raise ParameterError("the scene does not move; give a duration to animate it anyway")
    times = frame_times(frames, duration, start)
    pictures = [_opaque(f, previewer.background) for f in previewer.frames(times, progress)]
    seconds_per_frame = duration / len(times) if duration > 0 else 0.1
    if suffix == ".gif":
        from PIL import Image

        images = [Image.fromarray(p) for p in pictures]
        # GIF delays are in hundredths of a second; viewers treat < 2 as 10
        delay = max(20, round(seconds_per_frame * 1000 / 10) * 10)
        with atomic_path(path) as tmp:
            images[0].save(
                tmp, format="GIF", save_all=True, append_images=images[1:], duration=delay, loop=0
            )
    else:
        import imageio.v2 as imageio

        with atomic_path(path) as tmp:
            writer = imageio.get_writer(
                tmp, format="FFMPEG", fps=1.0 / max(seconds_per_frame, 1e-3), macro_block_size=2
            )
            try:
                for picture in pictures:
                    writer.append_data(picture)
            finally:
                writer.close()


# --------------------------------------------------------------------------------------
# registration: `convert` can write pictures too
# --------------------------------------------------------------------------------------
def _write_picture(subject: Subject, path: Path) -> None:
    write_png(subject, path)


def _write_movie(scene: Scene, path: Path) -> None:
    write_animation(scene, path)


register(
    Format(
        name="png",
        extensions=(".png",),
        write_mesh=_write_picture,
        write_scene=_write_picture,
        description="PNG preview picture (pyrender, off-screen), the scene at t = 0",
    )
)
register(
    Format(
        name="gif",
        extensions=(".gif",),
        write_scene=_write_movie,
        description="GIF preview animation of one loop of the scene (48 frames)",
    )
)
register(
    Format(
        name="mp4",
        extensions=(".mp4",),
        write_scene=_write_movie,
        description="MP4 preview animation of one loop (needs imageio-ffmpeg)",
    )
)
