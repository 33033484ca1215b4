"""glTF 2.0: write a Mesh or a whole Scene as .glb (one file) or .gltf (JSON + .bin + images);
read any .glb/.gltf back as one Mesh. The mapping is docs/export.md's."""

from __future__ import annotations

import contextlib
from collections.abc import Iterable
from pathlib import Path
from urllib.parse import quote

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
from meshgen.fileio import Placing, atomic_output, claim, signals_held, temporary_for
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
    doc, names = _document(path, glb, draco)
    _write(mesh_document(mesh, path.stem, doc), path, names, glb)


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
    doc, names = _document(path, glb, draco)
    try:
        document = scene_document(scene, doc, aspect_ratio, animation=animation,
                                  tolerance=tolerance, duration=duration)
    except MeshgenError as exc:
        if exc.file is not None:
            raise
        raise MeshgenError(exc.message, file=path) from None
    _write(document, path, names, glb)


def read_mesh(path: str | Path, *, allow_outside: bool = False) -> Mesh:
    """Read a .glb/.gltf (meshgen's or another tool's) as one mesh in world coordinates.

    Buffers and images it names are read only from its folder unless `allow_outside`.
    """
    return read_gltf_mesh(Path(path), allow_outside=allow_outside)


def _document(path: Path, glb: bool,
              draco: bool | DracoOptions = False) -> tuple[Document, _Names | None]:
    """An empty document for `path`, and for a .gltf the names of its files beside it."""
    compression = options_from(draco)
    if glb:
        return Document(embed_images=True, draco=compression), None
    names = _Names(path)
    return Document(embed_images=False, name_image=names.image, draco=compression), names


class _Names:
    """The names of a .gltf's buffer and images beside it.

    They are chosen while the document is built, from what the folder holds then: an image
    takes its source's name unless a file of other bytes has it (then NAME_1, NAME_2, ...),
    and shares a file that holds the same bytes. A name is only claimed when the files are
    placed (_place), atomically; one that another writer took in between (another
    conversion into the same folder) is given up there for the next free one (`refuse`).
    """

    def __init__(self, path: Path) -> None:
        self.directory = path.parent
        #: the buffers the .gltf already at `path` names: the ones this output may replace
        self.own = _buffers_of(path)
        self.refused: set[str] = set()
        self.bin = _bin_name(path, self.own, self.refused)
        self.reserved = {path.name, self.bin}
        #: image name -> its bytes, and the name it was derived from
        self.taken: dict[str, bytes] = {}
        self.wanted: dict[str, str] = {}

    def image(self, wanted: str, data: bytes) -> str:
        """A file name beside the .gltf for an image: never one holding other bytes."""
        wanted = _utf8_name(wanted)
        stem, suffix = Path(wanted).stem, Path(wanted).suffix
        candidate, k = wanted, 0
        while True:
            if candidate in self.taken:
                if self.taken[candidate] == data:
                    return candidate
            elif candidate not in self.reserved and candidate not in self.refused:
                target = self.directory / candidate
                if not target.exists() or _same_bytes(target, data):
                    self.taken[candidate] = data
                    self.wanted[candidate] = wanted
                    return candidate
            k += 1
            candidate = f"{stem}_{k}{suffix}"

    def refuse(self, name: str) -> str:
        """The next name for the image named `name`, which another file has taken."""
        data, wanted = self.taken.pop(name), self.wanted.pop(name)
        self.refused.add(name)
        return self.image(wanted, data)

    def refuse_bin(self, path: Path) -> str:
        """The next name for the buffer, whose name another file has taken."""
        self.refused.add(self.bin)
        self.reserved.discard(self.bin)
        self.bin = _bin_name(path, self.own, self.refused)
        self.reserved.add(self.bin)
        return self.bin


def _same_bytes(target: Path, data: bytes) -> bool:
    try:
        return target.stat().st_size == len(data) and target.read_bytes() == data
    except OSError:
        return False


def _bin_name(path: Path, own: set[str], refused: set[str]) -> str:
    """The buffer file of the .gltf `path`: NAME.bin, unless a file of that name beside it
    is not this output's (not in `own`, the buffers the .gltf already there names), or the
    name is `refused`; then NAME_1.bin, ..."""
    stem = _utf8_name(path.stem)
    candidate, k = f"{stem}.bin", 0
    while candidate in refused or (
        (path.parent / candidate).exists() and candidate not in own
    ):
        k += 1
        candidate = f"{stem}_{k}.bin"
    return candidate


def _utf8_name(name: str) -> str:
    """`name` with the bytes that are not UTF-8 (lone surrogates, as Python decodes such a
    file name) as U+FFFD: a glTF names its files by URIs of UTF-8 text, so a buffer or an
    image beside a .gltf of such a name gets a name it can hold."""
    from meshgen.words import is_utf8

    return name if is_utf8(name) else \
        name.encode("utf-8", "surrogateescape").decode("utf-8", "replace")


def _buffers_of(path: Path) -> set[str]:
    """The buffer files an existing .gltf at `path` names (none if it is not a readable one):
    those a new output of the same name may replace."""
    return set(_named_uris(path, ("buffers",), _OWN_JSON_LIMIT))


def local_files(path: str | Path) -> list[Path]:
    """The files beside the .gltf at `path` that it names (its buffers and images, not
    data: URIs), as they are there; none for a .glb. What a conversion to .gltf wrote
    besides the .gltf itself."""
    from meshgen.confine import DEFAULT_MAX_BYTES

    path = Path(path)
    uris = _named_uris(path, ("buffers", "images"), DEFAULT_MAX_BYTES)  # (the reader's limit)
    files = dict.fromkeys(path.parent / uri for uri in uris if not uri.startswith("data:"))
    return [f for f in files if f.is_file()]


def _named_uris(path: Path, keys: tuple[str, ...], limit: int) -> list[str]:
    """The URIs, unquoted, that the .gltf at `path` gives its `keys` entries ("buffers",
    "images"); none if it is over `limit` bytes, a .glb (known by its magic: not read
    through) or not a readable .gltf."""
    import json
    from urllib.parse import unquote

    try:
        if path.stat().st_size > limit:
            return []
        with open(path, "rb") as handle:
            if handle.read(4) == b"glTF":
                return []
            handle.seek(0)
            document = json.loads(handle.read())
        return [unquote(entry["uri"]) for key in keys for entry in document.get(key, [])
                if isinstance(entry, dict) and isinstance(entry.get("uri"), str)]
    except (OSError, ValueError, AttributeError, TypeError, RecursionError):
        return []


#: the largest existing .gltf read to learn which buffer file it owns (bigger: owns none)
_OWN_JSON_LIMIT = 64 << 20


def _write(doc: Document, path: Path, names: _Names | None, glb: bool) -> None:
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
    assert names is not None
    if not path.parent.is_dir():
        raise MeshgenError(f"cannot write {path}: folder {path.parent} does not exist")
    if doc.length:
        doc.finish(buffer_uri=names.bin)
    try:
        document = doc.json_bytes(indent=1)
    except MeshgenError as exc:
        raise MeshgenError(exc.message, file=path) from None
    _place(doc, path, names, document)


def _place(doc: Document, path: Path, names: _Names, document: bytes) -> None:
    """Put a .gltf and its files in place: after this returns all are there; if it raises,
    none that it created is left.

    As in meshgen.fileio.write_together, each file is first written in full to a temporary
    `.NAME.gltf.XXXX.tmp` beside it (the pattern meshgen.pipeline.batch sweeps), and only
    then, with SIGINT and SIGTERM held off, are they placed, the .gltf last. But an
    image, or a buffer the .gltf there does not already name, is never put in place by
    replacing: its name is claimed atomically (a hard link of the temporary, which fails if
    the name exists), so that two writers into one folder that chose the same name while
    building their documents cannot both get it. The one that comes second shares the file
    if it holds the same bytes, else takes the next free name, and its JSON is made again.
    """
    directory = path.parent
    temporaries: list[Path] = []

    def temporary(pieces: Iterable[bytes | memoryview]) -> Path:
        temporaries.append(temporary_for(path, directory, pieces))
        return temporaries[-1]

    images: dict[str, bytes] = {}
    for image in doc.image_files:
        images.setdefault(image.name, image.data)
    try:
        # an image already there with the same bytes is shared, not written again
        pending = {name: None if _same_bytes(directory / name, data) else temporary([data])
                   for name, data in images.items()}
        buffer = temporary(doc.pieces) if doc.length else None
        main = temporary([document])
        placing = Placing(path)
        with signals_held():
            try:
                renamed = False
                for name, tmp in pending.items():
                    data = images[name]
                    while not _same_bytes(directory / name, data):
                        if tmp is None:  # the identical file went away: write one after all
                            tmp = temporary([data])
                        if claim(tmp, directory / name):
                            # (not backed out below: once placed, another writer may
                            # have found it and shared it rather than write its own)
                            break
                        if _same_bytes(directory / name, data):
                            break
                        name = _rename_image(doc, name, names.refuse(name))
                        renamed = True
                if buffer is not None:
                    if claim(buffer, directory / names.bin):
                        placing.added(directory / names.bin)
                    elif names.bin in names.own:  # the one the .gltf there names: replaced
                        placing.replace(buffer, directory / names.bin)
                    else:
                        while not claim(buffer, directory / names.refuse_bin(path)):
                            pass
                        placing.added(directory / names.bin)
                        doc.finish(buffer_uri=names.bin)
                        renamed = True
                if renamed:
                    main = temporary([doc.json_bytes(indent=1)])
                placing.replace(main, path)
            except BaseException:
                # back out the buffer, and give a replaced one its bytes back (the images
                # stay: a finished picture, perhaps another output's now, is no partial file)
                placing.back_out()
                raise
            placing.finish()
    finally:
        for tmp in temporaries:
            with contextlib.suppress(FileNotFoundError):
                tmp.unlink()


def _rename_image(doc: Document, old: str, new: str) -> str:
    """Point the document's images named `old` at `new` instead; returns `new`."""
    for image in doc.image_files:
        if image.name == old:
            image.name = new
    for entry in doc.gltf.images:
        if entry.uri == quote(old):
            entry.uri = quote(new)
    return new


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
