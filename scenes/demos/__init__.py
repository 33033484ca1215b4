"""The demo scenes: the seed report's six single-object demos and the dynamic solar system.

Each demo is a 2020/21 scene XML in this folder whose models are `.3d` files that are not
shipped: every model element carries a course generator comment, so `load` makes the
meshes in memory and `meshgen build DEMO.xml --generate-missing -o DIR` writes them.
Textures (procedural, made by scenes/demos/textures.py) are in textures/.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from meshgen.scenes.generators import course_mesh
from meshgen.scenes.model import Scene
from meshgen.scenes.reader import read_scene

from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh

FOLDER = Path(__file__).parent

#: name -> what it shows, in the order of the seed report's "Demos" section, then ours
DEMOS = {
    "plane": "a textured plane under a point light (the seed's demo1)",
    "sphere": "a lit sphere with a material (the seed's demo3)",
    "torus": "a textured torus under a directional light (the seed's demo4)",
    "cone": "a textured cone (the seed's demo5)",
    "box": "a textured box under a spot light (the seed's demo6)",
    "teapot": "the textured Bezier teapot (the seed's teapot demo)",
    "solar_system": "the dynamic solar system: sun, planets, moons, ring, belt, teapot comet",
}


def names() -> list[str]:
    """The demo names."""
    return list(DEMOS)


def path(name: str) -> Path:
    """The XML file of a demo."""
    if name not in DEMOS:
        raise MeshgenError(f"no demo named {name!r}; demos: {', '.join(DEMOS)}")
    return FOLDER / f"{name}.xml"


def _no_files(file: Path) -> Mesh:
    raise MeshgenError("no mesh loader was given for an existing model file", file=file)


def load(name: str, mesh_loader: Callable[[Path], Mesh] | None = None) -> Scene:
    """A demo scene with every mesh made in memory by meshgen's generators.

    Model files that exist beside the XML are read with `mesh_loader` (the demos ship
    none); the others are generated from their generator comments.
    """
    return read_scene(
        path(name),
        mesh_loader=mesh_loader or _no_files,
        generate_missing=True,
        generator=course_mesh,
    )
