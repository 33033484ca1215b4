"""A scene built into a folder: every model it needs written as a mesh file (as .3d, or the
format of the model's extension), its textures and the scene file copied beside them.

Files keep their places relative to the scene (scenes.paths.place); files from outside
the scene's folder get their bare names (made unique), and the scene is written anew with
their new paths. `meshgen build` and `meshgen convert scene.xml DIR --to 3d` both come
here, so both give a folder the same layout. Returns what it did; prints nothing
(`progress` hears of each mesh file as it is written).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from meshgen.errors import MeshgenError
from meshgen.fileio import atomic_output
from meshgen.scenes import Scene, write_scene_xml
from meshgen.scenes.paths import place


@dataclass
class Built:
    """What `build_scene` did: the scene file in the folder and the files it wrote."""

    folder: Path
    scene_file: Path
    written: list[Path] = field(default_factory=list)
    generated: int = 0
    kept: int = 0
    textures: int = 0
    #: the texture files it copied
    copied: list[Path] = field(default_factory=list)


def build_scene(scene: Scene, source: str | Path, output: str | Path,
                progress: Callable[[Path], None] | None = None, *,
                mesh_format: str | None = None, rewrite: bool = False) -> Built:
    """Write the models of `scene` (read from `source`, meshes loaded) into `output`.

    A model file already in place is kept. With `mesh_format` ("3d") every mesh is
    written in that format, under its extension; with `rewrite` (or when files are
    renamed or come from outside the scene's folder) the scene XML is written anew rather
    than copied, and the scene object then names the new paths.
    """
    from meshgen import exporters

    source = Path(source)
    folder = source.parent.resolve()
    out = Path(output)
    if out.exists() and not out.is_dir():
        raise MeshgenError("the output must be a folder", file=out)
    out.mkdir(parents=True, exist_ok=True)
    out = out.resolve()
    built = Built(out, out / source.name)
    used: dict[Path, Path] = {built.scene_file: built.scene_file}  # (never a model's place)
    suffix = None if mesh_format is None else exporters.format_for(
        Path("x"), mesh_format).extensions[0]
    for _, model in scene.models():
        path = model.path
        if path is None or path in used or model.mesh is None:
            continue
        target = place(path, folder, out, used, suffix)
        if target == path and path.is_file():
            built.kept += 1
            continue
        built.generated += 0 if path.is_file() else 1
        target.parent.mkdir(parents=True, exist_ok=True)
        exporters.write_mesh(model.mesh, target, format=mesh_format)
        built.written.append(target)
        if progress is not None:
            progress(target)
    for _, model in scene.models():
        texture = model.texture
        if texture is None or texture in used:
            continue
        target = place(texture, folder, out, used)
        if texture.is_file() and target != texture:
            target.parent.mkdir(parents=True, exist_ok=True)
            with atomic_output(target, "wb") as handle:
                handle.write(texture.read_bytes())
            built.textures += 1
            built.copied.append(target)
    del used[built.scene_file]
    scene_target = built.scene_file
    moved = any(not p.is_relative_to(folder) or t != out / p.relative_to(folder)
                for p, t in used.items())
    if rewrite or moved:
        # files now sit elsewhere in DIR (or the scene itself changed): write the scene
        # with their new paths
        for _, model in scene.models():
            if model.path in used:
                model.file = used[model.path].relative_to(out).as_posix()
                model.path = used[model.path]
            if model.texture is not None and model.texture in used:
                model.texture = used[model.texture]
        scene.path = scene_target
        write_scene_xml(scene, scene_target)
    elif scene_target != source.resolve():
        with atomic_output(scene_target, "wb") as handle:
            handle.write(source.read_bytes())
    return built
