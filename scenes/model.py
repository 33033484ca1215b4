"""The scene graph: Scene, Node, Model, Material, Light, Camera, evaluated at any time t.

Also the one place that says what a light and a material mean for every backend (the
preview, glTF, USD): Light.drawn (the spot cutoff rule), light_intensity and
Material.roughness. Backends ask these; none keeps a rule of its own.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from meshgen.scenes.transforms import CatmullRomPath, FrameState, Source, Spin, Transform

from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh

Color = tuple[float, float, float]

#: OpenGL's GL_SPOT_CUTOFF special value: a "spot" with this cutoff lights every direction.
EVERY_DIRECTION_CUTOFF = 180.0
#: The widest cone OpenGL has: a cutoff is 0..90 degrees or 180 (others are GL_INVALID_VALUE).
MAX_CONE_CUTOFF = 90.0


def light_intensity(*, picture: bool) -> float:
    """The intensity every course light gets: pi for a picture drawn here, 1 in a file.

    OpenGL's diffuse term is light colour x material colour x max(n . l, 0), with no
    physical unit. A PBR renderer's Lambert term is albedo / pi x irradiance, so the
    preview (pyrender) gives its lights pi to draw a white surface facing a white light
    white, as OpenGL does. Files (glTF, USD) carry intensity 1 (candela for point and
    spot, lux for directional in glTF), the light's colour its diffuse colour: the
    unit-less OpenGL light as it is, left to the viewer's exposure.
    """
    return math.pi if picture else 1.0


@dataclass(frozen=True)
class Material:
    """OpenGL fixed-function Phong material; colours 0..1, shininess 0..128.

    Defaults are OpenGL's (diffuse 0.8, ambient 0.2, specular 0, emissive 0, shininess 0).
    """

    diffuse: Color = (0.8, 0.8, 0.8)
    ambient: Color = (0.2, 0.2, 0.2)
    specular: Color = (0.0, 0.0, 0.0)
    emissive: Color = (0.0, 0.0, 0.0)
    shininess: float = 0.0

    def roughness(self) -> float:
        """PBR roughness: sqrt(2 / (shininess + 2)), shininess in 0..128; 1 with no highlight.

        docs/export.md's mapping: the Blinn-Phong/Beckmann correspondence n = 2 / a^2 - 2
        (Walter et al. 2007) solved for a, used as the roughness value. With a black
        specular colour OpenGL draws no highlight at all, whatever the shininess: the
        roughest surface (1) is the nearest PBR has (its dielectric still reflects a
        little). One function for glTF, USD and the previews, so all three agree.
        """
        if not any(self.specular):
            return 1.0
        return math.sqrt(2.0 / (min(max(float(self.shininess), 0.0), 128.0) + 2.0))


@dataclass
class Model:
    """One drawn mesh: the file it names, the mesh once loaded, its material and texture.

    `file` is the path as the scene wrote it; `path` the resolved file; `texture` the
    resolved texture image path (or None). Models naming the same file share one Mesh.
    `generator` is the course generator call that makes the file, from the scene's
    `<!-- generator sphere 1 10 10 sphere.3d -->` comment: the primitive and its
    parameters, the output file left out (None when the scene gives none).
    `expect` ("open" or "closed", None for the default) and `known` (validation codes the
    mesh is known to have, such as the course teapot's NON_MANIFOLD_VERTICES) are what the
    scene records for validating it (docs/formats.md, "Validation expectations").
    """

    file: str
    mesh: Mesh | None = None
    path: Path | None = None
    material: Material = field(default_factory=Material)
    texture: Path | None = None
    name: str | None = None
    source: Source = field(default_factory=Source, compare=False)
    generator: tuple[str, ...] | None = None
    expect: str | None = None
    known: tuple[str, ...] = ()


@dataclass
class Light:
    """A light in its node's frame, with the course's (OpenGL's) conventions.

    kind: "point" (at `position`), "directional" (`direction` points from the scene
    *towards* the light; light travels along -direction), "spot" (at `position`, shining
    along `direction`, `cutoff` the cone's half-angle in degrees). How every backend
    draws one is `drawn()`'s.
    """

    kind: str
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    direction: tuple[float, float, float] = (0.0, 0.0, -1.0)
    cutoff: float = 180.0
    diffuse: Color = (1.0, 1.0, 1.0)
    ambient: Color = (0.0, 0.0, 0.0)
    specular: Color = (1.0, 1.0, 1.0)
    source: Source = field(default_factory=Source, compare=False)

    def __post_init__(self) -> None:
        if self.kind not in ("point", "directional", "spot"):
            raise MeshgenError(f"unknown light type {self.kind!r} (point, directional, spot)")
        if self.kind in ("directional", "spot") and not np.any(self.direction):
            raise MeshgenError(f"a {self.kind} light needs a non-zero direction")

    def drawn(self) -> tuple[str, float | None]:
        """(kind, cone half-angle in degrees or None): what the preview, glTF and USD draw.

        The course's OpenGL meaning of a spot's cutoff: 180 (OpenGL's default) lights
        every direction, so it is drawn as a point light; 0 < cutoff <= 90 is a cone of
        that half-angle. OpenGL refuses cutoffs between 90 and 180 (GL_INVALID_VALUE) and
        so does the scene reader; a Light made in code with one gets the widest cone
        OpenGL has, 90 degrees (a half-space). A cutoff <= 0, over 180 or not a number
        is an error naming the light's place.
        """
        if self.kind != "spot":
            return self.kind, None
        cutoff = float(self.cutoff)
        if cutoff == EVERY_DIRECTION_CUTOFF:
            return "point", None
        if not 0.0 < cutoff <= EVERY_DIRECTION_CUTOFF:
            raise MeshgenError(
                f"spot light cutoff must be > 0 and at most 90 degrees (or 180), got {cutoff:g}",
                file=self.source.file, line=self.source.line, element=self.source.element,
            )
        return "spot", min(cutoff, MAX_CONE_CUTOFF)


@dataclass
class Camera:
    """A look-at perspective camera (the 2021/22 <camera>): vertical fov in degrees."""

    position: tuple[float, float, float] = (0.0, 0.0, 5.0)
    look_at: tuple[float, float, float] = (0.0, 0.0, 0.0)
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    fov: float = 60.0
    near: float = 1.0
    far: float = 1000.0
    source: Source = field(default_factory=Source, compare=False)

    def matrix(self) -> np.ndarray:
        """Camera-to-world 4x4 (the camera looks along its local -Z, +Y up, like OpenGL)."""
        eye = np.asarray(self.position, dtype=np.float64)
        forward = np.asarray(self.look_at, dtype=np.float64) - eye
        if np.linalg.norm(forward) == 0:
            raise MeshgenError("camera position and lookAt coincide")
        forward /= np.linalg.norm(forward)
        right = np.cross(forward, np.asarray(self.up, dtype=np.float64))
        if np.linalg.norm(right) < 1e-12:
            raise MeshgenError("camera up vector is parallel to the view direction")
        right /= np.linalg.norm(right)
        true_up = np.cross(right, forward)
        m = np.eye(4)
        m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = right, true_up, -forward, eye
        return m


@dataclass
class Node:
    """A group: a name, ordered transforms, models, lights and child nodes."""

    name: str = "group"
    transforms: list[Transform] = field(default_factory=list)
    models: list[Model] = field(default_factory=list)
    lights: list[Light] = field(default_factory=list)
    children: list[Node] = field(default_factory=list)
    source: Source = field(default_factory=Source, compare=False)

    def local_matrix(self, t: float = 0.0, state: FrameState | None = None) -> np.ndarray:
        """The product of this node's transforms in order (right-multiplied) at time t."""
        m = np.eye(4)
        for transform in self.transforms:
            m = m @ transform.matrix_at(t, state)
        return m

    @property
    def animated(self) -> bool:
        """True when any of this node's own transforms moves."""
        return any(tr.period is not None for tr in self.transforms)

    def walk(self, parent: Node | None = None) -> Iterator[tuple[Node, Node | None]]:
        """Depth-first (node, parent) pairs, this node first."""
        yield self, parent
        for child in self.children:
            yield from child.walk(self)


@dataclass
class Scene:
    """A whole scene: the root node (its children are the top-level groups), camera, origin.

    `root` carries the top-level lights and bare models (phase 1 files); its own
    transform list is normally empty. `dialect` is "scene" (2020/21) or "world" (2021/22).
    Two scenes are equal when what they draw is: the file they came from, its dialect and
    the reader's warnings about it are left out of `==`.
    """

    root: Node = field(default_factory=lambda: Node(name="scene"))
    camera: Camera | None = None
    path: Path | None = field(default=None, compare=False)
    dialect: str = field(default="scene", compare=False)
    warnings: list[str] = field(default_factory=list, compare=False)

    def nodes(self) -> list[Node]:
        """Every node depth-first, the root first (the order of world_matrices)."""
        return [node for node, _ in self.root.walk()]

    def parents(self) -> dict[int, Node | None]:
        """id(node) -> its parent node (None for the root)."""
        return {id(node): parent for node, parent in self.root.walk()}

    def world_matrices(self, t: float = 0.0, state: FrameState | None = None) -> list[np.ndarray]:
        """World 4x4 of every node at time t, in the order of nodes().

        Pass one FrameState through calls in increasing t to follow the engine's
        align rule exactly; without one each call starts aligned paths from +Y.
        """
        state = FrameState() if state is None else state
        out: list[np.ndarray] = []

        def visit(node: Node, parent_matrix: np.ndarray) -> None:
            world = parent_matrix @ node.local_matrix(t, state)
            out.append(world)
            for child in node.children:
                visit(child, world)

        visit(self.root, np.eye(4))
        return out

    def world_matrix_of(self, node: Node, t: float = 0.0, state: FrameState | None = None) -> (
        np.ndarray
    ):
        """World 4x4 of one node at time t (only its chain from the root is evaluated)."""
        chain = self._chain(self.root, node)
        if chain is None:
            raise MeshgenError(f"node {node.name!r} is not in this scene")
        state = FrameState() if state is None else state
        m = np.eye(4)
        for item in chain:
            m = m @ item.local_matrix(t, state)
        return m

    @staticmethod
    def _chain(start: Node, node: Node) -> list[Node] | None:
        """The nodes from `start` down to `node`, or None if `node` is not below it."""
        if start is node:
            return [start]
        for child in start.children:
            rest = Scene._chain(child, node)
            if rest is not None:
                return [start, *rest]
        return None

    def find(self, name: str) -> Node:
        """The first node (depth-first) with this name."""
        for node in self.nodes():
            if node.name == name:
                return node
        raise MeshgenError(f"no node named {name!r}")

    def models(self) -> list[tuple[Node, Model]]:
        """Every (node, model) pair depth-first."""
        return [(node, model) for node in self.nodes() for model in node.models]

    def lights(self) -> list[tuple[Node, Light]]:
        """Every (node, light) pair depth-first."""
        return [(node, light) for node in self.nodes() for light in node.lights]

    def meshes(self) -> list[Mesh]:
        """The distinct loaded meshes (a mesh used by many models appears once)."""
        seen: dict[int, Mesh] = {}
        for _, model in self.models():
            if model.mesh is not None:
                seen.setdefault(id(model.mesh), model.mesh)
        return list(seen.values())

    def animations(self) -> list[tuple[Node, Spin | CatmullRomPath]]:
        """Every animated transform with its node."""
        return [
            (node, tr)
            for node in self.nodes()
            for tr in node.transforms
            if isinstance(tr, (Spin, CatmullRomPath))
        ]

    def periods(self) -> list[float]:
        """The distinct periods of all animated transforms, ascending."""
        return sorted({tr.period for _, tr in self.animations()})

    def loop_duration(self) -> float:
        """The length of one loop of the whole scene: the longest period (0 when static)."""
        periods = self.periods()
        return max(periods) if periods else 0.0

    def bounds(self, t: float = 0.0, state: FrameState | None = None) -> np.ndarray:
        """(2, 3) world-space bounding box of every loaded model's mesh at time t."""
        low = np.full(3, np.inf)
        high = np.full(3, -np.inf)
        for node, matrix in zip(self.nodes(), self.world_matrices(t, state)):
            for model in node.models:
                if model.mesh is None or model.mesh.vertex_count == 0:
                    continue
                box = model.mesh.bounds()
                corners = np.array(
                    [[box[i, 0], box[j, 1], box[k, 2]] for i in (0, 1) for j in (0, 1)
                     for k in (0, 1)]
                )
                world = corners @ matrix[:3, :3].T + matrix[:3, 3]
                low = np.minimum(low, world.min(axis=0))
                high = np.maximum(high, world.max(axis=0))
        if not np.isfinite(low).all():
            return np.zeros((2, 3))
        return np.stack([low, high])

