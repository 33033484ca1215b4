"""Reading what a command is given: a mesh file, or a scene .xml with its models.

One place for the rules every command follows: `allow_outside` lifts the confinement of
a scene's (and a model's own, such as a .gltf's buffers) references to the scene's
folder, and `generate_missing` makes a missing model file from its generator comment.
Reader warnings stay on the returned Scene (`Scene.warnings`); the caller shows them.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from meshgen.mesh import Mesh

#: the suffixes read as a scene
SCENE_SUFFIXES = (".xml",)


def is_scene_file(path: str | Path) -> bool:
    """True when `path` is read as a scene (by its suffix)."""
    return Path(path).suffix.lower() in SCENE_SUFFIXES


def read_mesh_file(path: str | Path, *, allow_outside: bool = False) -> Mesh:
    """The Mesh in a mesh file (format by extension)."""
    from meshgen import exporters

    # allow_outside only when lifted, so that readers without references need not take it
    if allow_outside:
        return exporters.read_mesh(path, allow_outside=True)
    return exporters.read_mesh(path)


def read_scene_file(path: str | Path, *, allow_outside: bool = False,
                    generate_missing: bool = False, load: bool = True) -> Any:
    """The Scene in `path`, its models' meshes loaded unless `load` is False."""
    from meshgen.course import course_mesh
    from meshgen.scenes import read_scene

    def read_model(model: Path) -> Mesh:
        return read_mesh_file(model, allow_outside=allow_outside)

    return read_scene(
        Path(path),
        mesh_loader=read_model if load else None,
        allow_outside=allow_outside,
        generate_missing=load and generate_missing,
        generator=course_mesh,
    )
