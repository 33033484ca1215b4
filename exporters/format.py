"""What a file format is to meshgen: the `Format` record each format module defines.

A format module lists its formats in a module-level `FORMATS` tuple; the registry
(meshgen.exporters.registry) imports the module when one of them is first needed.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from meshgen.mesh import Mesh

MeshReader = Callable[..., Mesh]
MeshWriter = Callable[[Mesh, Path], None]
SceneWriter = Callable[[Any, Path], None]


#: everything a conversion can carry; a Format's `keeps` is the part it can store
ATTRIBUTES = (
    "positions", "normals", "uvs", "hierarchy", "animations", "materials", "textures", "lights",
)
MESH_ATTRIBUTES = frozenset({"positions", "normals", "uvs"})


@dataclass(frozen=True)
class Format:
    """One file format: its name, extensions (with the dot, lower case) and what it can do.

    `keeps` names the ATTRIBUTES a file of this format can hold (default: the mesh ones),
    so that `convert` can warn when something the input has would be lost.
    `containers`: the format has several kinds of file (.glb and .gltf; .usda, .usdc and
    .usdz), which its writers pick by the extension of the name unless given
    `container=` (one of `extensions`), as the registry does for an explicit format.
    """

    name: str
    extensions: tuple[str, ...]
    read_mesh: MeshReader | None = None
    write_mesh: MeshWriter | None = None
    write_scene: SceneWriter | None = None
    description: str = ""
    options: dict[str, Any] = field(default_factory=dict)
    keeps: frozenset[str] = MESH_ATTRIBUTES
    containers: bool = False
