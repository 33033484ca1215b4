"""glTF 2.0: write a Mesh or a whole Scene as .glb (one file) or .gltf (JSON + .bin + images);
read any .glb/.gltf back as one Mesh. The mapping is docs/export.md's."""

from __future__ import annotations

from pathlib import Path

from meshgen.exporters._gltf_read import read_gltf_mesh
from meshgen.exporters._gltf_write import (
    DEFAULT_ASPECT_RATIO,
    Document,
    mesh_document,
    scene_document,
)
from meshgen.exporters.format import ATTRIBUTES, Format
from meshgen.scenes.model import Scene

from meshgen.errors import MeshgenError
from meshgen.fileio import atomic_output
from meshgen.mesh import Mesh

__all__ = ["read_mesh", "write_mesh", "write_scene"]


def _is_glb(path: Path) -> bool:
    suffix = path.suffix.lower()
    if suffix not in (".glb", ".gltf"):
        raise MeshgenError(f"a glTF file name ends in .glb or .gltf, not {suffix!r}", file=path)
    return suffix == ".glb"


def write_mesh(mesh: Mesh, path: str | Path) -> None:
    """Write one mesh as .glb or .gltf (chosen by the extension)."""
    path = Path(path)
    doc = _document(path)
    _write(mesh_document(mesh, path.stem, doc), path)


def write_scene(scene: Scene, path: str | Path, aspect_ratio: float = DEFAULT_ASPECT_RATIO) -> None:
    """Write a whole scene (hierarchy, materials, textures, lights, camera, animation)."""
    path = Path(path)
    doc = _document(path)
    _write(scene_document(scene, doc, aspect_ratio), path)


def read_mesh(path: str | Path, *, allow_outside: bool = False) -> Mesh:
    """Read a .glb/.gltf (meshgen's or another tool's) as one mesh in world coordinates.

    Buffers and images it names are read only from its folder unless `allow_outside`.
    """
    return read_gltf_mesh(Path(path), allow_outside=allow_outside)


def _document(path: Path) -> Document:
    if _is_glb(path):
        return Document(embed_images=True)
    directory = path.parent
    taken: dict[str, bytes] = {}
    reserved = {path.name, _bin_name(path)}

    def name_image(wanted: str, data: bytes) -> str:
        """A file name beside the .gltf for an image: never one holding other bytes."""
        stem, suffix = Path(wanted).stem, Path(wanted).suffix
        candidate, k = wanted, 0
        while True:
            target = directory / candidate
            if candidate in taken:
                if taken[candidate] == data:
                    return candidate
            elif candidate not in reserved and (
                not target.exists() or _same_bytes(target, data)
            ):
                taken[candidate] = data
                return candidate
            k += 1
            candidate = f"{stem}_{k}{suffix}"

    return Document(embed_images=False, name_image=name_image)


def _same_bytes(target: Path, data: bytes) -> bool:
    try:
        return target.stat().st_size == len(data) and target.read_bytes() == data
    except OSError:
        return False


def _bin_name(path: Path) -> str:
    return path.stem + ".bin"


def _write(doc: Document, path: Path) -> None:
    if _is_glb(path):
        with atomic_output(path, "wb") as handle:
            for piece in doc.glb_chunks():
                handle.write(piece)
        return
    # .gltf: images and the buffer first, the JSON that names them last
    if not path.parent.is_dir():
        raise MeshgenError(f"cannot write {path}: folder {path.parent} does not exist")
    for image in doc.image_files:
        target = path.parent / image.name
        if not _same_bytes(target, image.data):
            with atomic_output(target, "wb") as handle:
                handle.write(image.data)
    if doc.length:
        doc.finish(buffer_uri=_bin_name(path))
        with atomic_output(path.parent / _bin_name(path), "wb") as handle:
            for piece in doc.pieces:
                handle.write(piece)
    with atomic_output(path, "wb") as handle:
        handle.write(doc.json_bytes(indent=1))


FORMAT = Format(
    name="gltf",
    extensions=(".gltf", ".glb"),
    read_mesh=read_mesh,
    write_mesh=write_mesh,
    write_scene=write_scene,
    description="glTF 2.0: .glb (one binary file) or .gltf (JSON + .bin + images)",
    keeps=frozenset(ATTRIBUTES),  # measured by meshgen.pipeline.preservation
)
FORMATS = (FORMAT,)
