"""The preview's scene translation: a meshgen Scene as a pyrender scene, posed and drawn at any t.

Shared by the pictures (exporters.preview) and the window (exporters.viewer). pyrender
itself is reached only through exporters._pyrender (platform choice and patches).

How the course's OpenGL fixed-function scene is drawn with pyrender's PBR shader
--------------------------------------------------------------------------------
Colours are passed as they are (linear factors, like the glTF export), and pyrender's
shader gamma-corrects its output (x^(1/2.2)).

- Material (the glTF exporter's mapping): baseColor = diffuse (times the texture),
  metallic = 0, roughness = Material.roughness() (sqrt(2 / (shininess + 2)), 1 when the
  specular colour is black), emissive = emissive. The
  specular colour itself has no counterpart (pyrender's dielectric reflects 4 %).
- Ambient: OpenGL adds material.ambient x (0.2 global ambient + the lights' ambient
  colours), independent of the surface's orientation, so that constant is added to the
  emissive factor of the material (and modulated by the texture, like GL_MODULATE, by
  giving the texture as the emissive texture too). pyrender's own ambient light is 0.
- Lights get light_intensity(picture=True), pi, so a white surface facing a white light
  comes out white (pyrender's Lambert term is albedo / pi). Kind and cone are
  Light.drawn()'s. POINT: at its position; DIRECTIONAL: the course's `dir` points at the
  light, so the light shines along -dir; SPOT: from its position along `dir`, outer cone
  = the cone, inner cone a little narrower (OpenGL's edge is hard; pyrender needs inner <
  outer); a cutoff of 180 is a point light. No distance falloff, as OpenGL's default attenuation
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

import math
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from meshgen.exporters._compositing import Frame, over_background
from meshgen.exporters._framing import Subject, as_scene, bounding_sphere, framing_camera
from meshgen.exporters._preview_options import DEFAULT_SIZE, MAX_SIZE, RGBA, parse_color
from meshgen.exporters._renderer import offscreen
from meshgen.scenes.model import Camera, Light, Model, light_intensity
from meshgen.scenes.orientation import quaternion_matrix, turn_minus_z_toward
from meshgen.scenes.transforms import FrameState

from meshgen.errors import MeshgenError, ParameterError
from meshgen.mesh import Mesh, vertex_normals

Color = tuple[float, float, float]
Progress = Callable[[int, int], None]

DEFAULT_BACKGROUND: RGBA = (0.0, 0.0, 0.0, 1.0)
GLOBAL_AMBIENT = 0.2  # OpenGL's default GL_LIGHT_MODEL_AMBIENT
LIGHT_INTENSITY = light_intensity(picture=True)  # pyrender's diffuse term is albedo / pi
GAMMA = 2.2  # pyrender's shader writes colour^(1/2.2)
WIRE_OFFSET = 2e-3  # relative pull of wire lines towards the eye
WIRE_COLOR = (0.08, 0.08, 0.1)
AXIS_COLORS = ((1.0, 0.0, 0.0), (0.0, 0.8, 0.0), (0.1, 0.3, 1.0))

# the default rig: (direction towards the light in camera space, relative strength)
DEFAULT_RIG = (((-0.45, 0.55, 0.70), 0.8), ((0.55, -0.25, 0.80), 0.25))


def _pose_shining(direction: object, position: np.ndarray | None = None) -> np.ndarray:
    """A rigid 4x4 whose local -Z (the way pyrender's lights shine) is `direction`."""
    pose = np.eye(4)
    pose[:3, :3] = quaternion_matrix(turn_minus_z_toward(direction))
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
        self._camera_node: Any = None
        self._place_camera(self.camera)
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
        # lights
        self._light_nodes: list[tuple[int, Light, Any]] = []
        self._rig_nodes: list[tuple[Any, np.ndarray]] = []  # (node, pose relative to camera)
        if lights:
            for node, light in lights:
                self._light_nodes.append((self._index[id(node)], light, self._light(light)))
        else:
            for direction, strength in DEFAULT_RIG:
                relative = _pose_shining(-np.asarray(direction))
                rig = self._pscene.add(
                    pr.DirectionalLight(color=np.ones(3), intensity=LIGHT_INTENSITY * strength),
                    pose=self._camera_pose @ relative,
                )
                self._rig_nodes.append((rig, relative))
        self._axes_node: Any = None
        self.show_axes(axes)

    def _place_camera(self, cam: Camera) -> None:
        """Look through `cam`: its pyrender camera node, and the wire pull towards its eye."""
        if not (0.0 < cam.fov < 180.0):
            raise MeshgenError(f"camera fov must be between 0 and 180 degrees, got {cam.fov}")
        if not (0.0 < cam.near < cam.far):
            raise MeshgenError(f"camera needs 0 < near < far, got near {cam.near} far {cam.far}")
        pose = cam.matrix()
        if self._camera_node is not None:
            self._pscene.remove_node(self._camera_node)
        self._camera_node = self._pscene.add(
            self._pr.PerspectiveCamera(yfov=math.radians(cam.fov), znear=cam.near, zfar=cam.far),
            pose=pose,
        )
        self.camera, self._camera_pose = cam, pose
        # the eye-centred scale that pulls wire lines in front of their faces
        pull = np.eye(4)
        pull[:3, :3] *= 1.0 - WIRE_OFFSET
        pull[:3, 3] = pose[:3, 3] * WIRE_OFFSET
        self._wire_pull = pull

    def look_through(self, camera: Camera) -> None:
        """Render through another camera from now on (the translated scene is kept)."""
        self._place_camera(camera)
        self.follow_camera(self._camera_pose)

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
            roughnessFactor=mat.roughness(),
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

        centre, radius = bounding_sphere(self.scene)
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

    def _light(self, light: Light) -> Any:
        pr = self._pr
        color = np.asarray(light.diffuse, dtype=np.float64)
        kind, cone = light.drawn()
        if kind == "directional":
            return self._pscene.add(pr.DirectionalLight(color=color, intensity=LIGHT_INTENSITY))
        if kind == "spot":
            outer = math.radians(cone)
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
        kind, _ = light.drawn()
        if kind == "directional":
            # `direction` points at the light; pyrender shines along -Z, so -Z = -direction
            return _pose_shining(-direction)
        if kind == "spot":
            return _pose_shining(direction, position)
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
        renderer = offscreen(self.size[0], self.size[1], self.platform)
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
            color = over_background(color, depth, self.background)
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
