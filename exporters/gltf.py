"""glTF 2.0: write a Mesh or a whole Scene as .glb (one file) or .gltf (JSON + .bin + images);
read any .glb/.gltf back as one Mesh. The mapping is docs/export.md's."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from meshgen.exporters._gltf_draco import DracoOptions, options_from
from meshgen.exporters._gltf_read import read_gltf_mesh
from meshgen.exporters._gltf_write import (
    ANIMATIONS,
    DEFAULT_ASPECT_RATIO,
    Document,
    mesh_document,
    scene_document,
)
from meshgen.exporters.format import ATTRIBUTES, Format
from meshgen.scenes.keys import ANIMATION_TOLERANCE
from meshgen.scenes.model import Scene

from meshgen.errors import MeshgenError
from meshgen.fileio import atomic_output, write_together
from meshgen.mesh import Mesh

__all__ = ["ANIMATIONS", "DracoOptions", "read_mesh", "write_mesh", "write_scene"]


def _is_glb(path: Path, container: str | None = None) -> bool:
    """Whether `path` is written as .glb (else .gltf): `container` when given, else the
    name's extension."""
    suffix = (container or path.suffix).lower()
    if suffix not in (".glb", ".gltf"):
        raise MeshgenError(f"a glTF file name ends in .glb or .gltf, not {suffix!r} (or give "
                           "the format: --to glb or --to gltf)", file=path)
    return suffix == ".glb"


def write_mesh(mesh: Mesh, path: str | Path, *, draco: bool | DracoOptions = False,
               container: str | None = None) -> None:
    """Write one mesh as .glb or .gltf (`container`, else chosen by the extension).

    `draco`: True (the default bits) or DracoOptions compresses the geometry with
    KHR_draco_mesh_compression (docs/export.md); positions, normals and uvs are then
    quantized, so they come back within the quantization step, not bit for bit.
    """
    path = Path(path)
    glb = _is_glb(path, container)
    doc, bin_name = _document(path, glb, draco)
    _write(mesh_document(mesh, path.stem, doc), path, bin_name, glb)


def write_scene(
    scene: Scene, path: str | Path, aspect_ratio: float = DEFAULT_ASPECT_RATIO, *,
    animation: str = "sampled", tolerance: float = ANIMATION_TOLERANCE,
    duration: float | None = None, draco: bool | DracoOptions = False,
    container: str | None = None,
) -> None:
    """Write a whole scene (hierarchy, materials, textures, lights, camera, animation).

    `animation`: "sampled" (LINEAR keys within `tolerance` for every importer) or "cubic"
    (exact CUBICSPLINE paths); `tolerance` is a fraction of the diagonal of the scene's
    bounding box at t = 0; `duration` the clip's length in seconds (default: one loop, the
    longest period). docs/export.md, "Animation". `draco` as for write_mesh, each distinct
    mesh compressed once; `container` as there.
    """
    path = Path(path)
    glb = _is_glb(path, container)
    doc, bin_name = _document(path, glb, draco)
    try:
        document = scene_document(scene, doc, aspect_ratio, animation=animation,
                                  tolerance=tolerance, duration=duration)
    except MeshgenError as exc:
        if exc.file is not None:
            raise
        raise MeshgenError(exc.message, file=path) from None
    _write(document, path, bin_name, glb)


def read_mesh(path: str | Path, *, allow_outside: bool = False) -> Mesh:
    """Read a .glb/.gltf (meshgen's or another tool's) as one mesh in world coordinates.

    Buffers and images it names are read only from its folder unless `allow_outside`.
    """
    return read_gltf_mesh(Path(path), allow_outside=allow_outside)


def _document(path: Path, glb: bool,
              draco: bool | DracoOptions = False) -> tuple[Document, str | None]:
    """An empty document for `path`, and for a .gltf the name of its buffer file."""
    compression = options_from(draco)
    if glb:
        return Document(embed_images=True, draco=compression), None
    directory = path.parent
    taken: dict[str, bytes] = {}
    bin_name = _bin_name(path)
    reserved = {path.name, bin_name}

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

    return Document(embed_images=False, name_image=name_image, draco=compression), bin_name


def _same_bytes(target: Path, data: bytes) -> bool:
    try:
        return target.stat().st_size == len(data) and target.read_bytes() == data
    except OSError:
        return False


def _bin_name(path: Path) -> str:
    """The buffer file of the .gltf `path`: NAME.bin, unless a file of that name beside it
    is not this output's (not named by the .gltf already there), then NAME_1.bin, ..."""
    own = _buffers_of(path)
    candidate, k = f"{path.stem}.bin", 0
    while (path.parent / candidate).exists() and candidate not in own:
        k += 1
        candidate = f"{path.stem}_{k}.bin"
    return candidate


def _buffers_of(path: Path) -> set[str]:
    """The buffer files an existing .gltf at `path` names (none if it is not a readable one):
    those a new output of the same name may replace."""
    import json
    from urllib.parse import unquote

    try:
        if path.stat().st_size > _OWN_JSON_LIMIT:
            return set()
        document = json.loads(path.read_bytes())
        return {unquote(b["uri"]) for b in document.get("buffers", [])
                if isinstance(b, dict) and isinstance(b.get("uri"), str)}
    except (OSError, ValueError, AttributeError, TypeError, RecursionError):
        return set()


#: the largest existing .gltf read to learn which buffer file it owns (bigger: owns none)
_OWN_JSON_LIMIT = 64 << 20


def _write(doc: Document, path: Path, bin_name: str | None, glb: bool) -> None:
    if glb:
        try:
            chunks = doc.glb_chunks()
        except MeshgenError as exc:
            raise MeshgenError(exc.message, file=path) from None
        with atomic_output(path, "wb") as handle:
            for piece in chunks:
                handle.write(piece)
        return
    # .gltf: the JSON (which names the others) is made before anything is written, so a
    # value it cannot hold writes nothing; then the files are placed all together or none
    if not path.parent.is_dir():
        raise MeshgenError(f"cannot write {path}: folder {path.parent} does not exist")
    files: list[tuple[Path, Iterable[bytes]]] = []
    for image in doc.image_files:
        target = path.parent / image.name
        if not _same_bytes(target, image.data):
            files.append((target, [image.data]))
    if doc.length:
        assert bin_name is not None
        doc.finish(buffer_uri=bin_name)
        files.append((path.parent / bin_name, doc.pieces))
    try:
        files.append((path, [doc.json_bytes(indent=1)]))
    except MeshgenError as exc:
        raise MeshgenError(exc.message, file=path) from None
    write_together(files)


FORMAT = Format(
    name="gltf",
    extensions=(".gltf", ".glb"),
    read_mesh=read_mesh,
    write_mesh=write_mesh,
    write_scene=write_scene,
    description="glTF 2.0: .glb (one binary file) or .gltf (JSON + .bin + images)",
    keeps=frozenset(ATTRIBUTES),  # measured by meshgen.pipeline.preservation
    containers=True,
)
FORMATS = (FORMAT,)
