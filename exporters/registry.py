"""The format registry: which formats exist, by extension, and the module that implements each.

The registry knows every built-in format's name, extensions and module without importing
it; a format module (and the libraries behind it: trimesh, pygltflib, usd-core, pyrender)
is imported the first time one of its formats is looked up, and its `FORMATS` (reader,
writer, what each keeps; see meshgen.exporters.format) are registered then. The format
modules do not import the registry, so nothing imports back what imports it; and
`meshgen sphere 1 10 10 s.3d` never loads USD.
"""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import Any

from meshgen.exporters.format import (
    ATTRIBUTES,
    MESH_ATTRIBUTES,
    Format,
    MeshReader,
    MeshWriter,
    SceneWriter,
)

from meshgen.errors import MeshgenError, ParameterError
from meshgen.fileio import require_file
from meshgen.mesh import Mesh

__all__ = [
    "ATTRIBUTES", "BUILT_IN", "MESH_ATTRIBUTES", "Format", "MeshReader", "MeshWriter",
    "SceneWriter", "WRITE_ONLY", "check_format", "format_for", "formats", "input_limit",
    "modules_for",
    "read_mesh",
    "readable_extensions", "register", "write_mesh", "write_scene",
]

#: every built-in format: name -> (the module whose FORMATS define it, its extensions);
#: in the order `formats()` lists them
BUILT_IN: dict[str, tuple[str, tuple[str, ...]]] = {
    "3d": ("meshgen.exporters.threed", (".3d",)),
    "gltf": ("meshgen.exporters.gltf", (".gltf", ".glb")),
    "usd": ("meshgen.exporters.usd", (".usda", ".usdc", ".usdz", ".usd")),
    "png": ("meshgen.exporters.preview", (".png",)),
    "gif": ("meshgen.exporters.preview", (".gif",)),
    "mp4": ("meshgen.exporters.preview", (".mp4",)),
    "obj": ("meshgen.exporters.trimesh_io", (".obj",)),
    "stl": ("meshgen.exporters.trimesh_io", (".stl",)),
    "ply": ("meshgen.exporters.trimesh_io", (".ply",)),
    "off": ("meshgen.exporters.trimesh_io", (".off",)),
}
_BUILT_IN_BY_EXTENSION = {ext: name for name, (_, exts) in BUILT_IN.items() for ext in exts}
#: the built-in formats meshgen writes but does not read (pictures and films of a mesh)
WRITE_ONLY = frozenset({"png", "gif", "mp4"})

_BY_NAME: dict[str, Format] = {}
_BY_EXTENSION: dict[str, Format] = {}


def register(fmt: Format) -> Format:
    """Add a format to the registry (its name and extensions must be new).

    A built-in format must register exactly the extensions BUILT_IN lists for it.
    """
    if fmt.name in _BY_NAME:
        raise ValueError(f"format {fmt.name!r} registered twice")
    if fmt.name in BUILT_IN and set(BUILT_IN[fmt.name][1]) != set(fmt.extensions):
        raise ValueError(f"format {fmt.name!r} registers {fmt.extensions}, the registry lists "
                         f"{BUILT_IN[fmt.name][1]}")
    for ext in fmt.extensions:
        owner = _BUILT_IN_BY_EXTENSION.get(ext, fmt.name)
        if ext in _BY_EXTENSION or owner != fmt.name:
            raise ValueError(f"extension {ext!r} already belongs to "
                             f"{_BY_EXTENSION[ext].name if ext in _BY_EXTENSION else owner}")
    _BY_NAME[fmt.name] = fmt
    for ext in fmt.extensions:
        _BY_EXTENSION[ext] = fmt
    return fmt


def _load(name: str) -> Format | None:
    """The registered format `name`, importing its built-in module first if need be."""
    if name not in _BY_NAME and name in BUILT_IN:
        module = importlib.import_module(BUILT_IN[name][0])
        for fmt in getattr(module, "FORMATS", ()):
            if fmt.name not in _BY_NAME:
                register(fmt)
        if name not in _BY_NAME:
            raise ValueError(f"{BUILT_IN[name][0]} does not define the format {name!r}")
    return _BY_NAME.get(name)


def _names() -> list[str]:
    return [*BUILT_IN, *(name for name in _BY_NAME if name not in BUILT_IN)]


def formats() -> list[Format]:
    """Every format: the built-in ones (each module imported), then any registered later."""
    return [fmt for fmt in map(_load, _names()) if fmt is not None]


def _suffix(path: Path) -> str:
    return path.suffix.lower()


def readable_extensions() -> set[str]:
    """The extensions of every format that reads meshes (what a folder scan picks up), known
    without importing the format modules that are not loaded yet."""
    out: set[str] = set()
    for name in _names():
        fmt = _BY_NAME.get(name)
        if fmt is not None:
            out.update(fmt.extensions if fmt.read_mesh else ())
        elif name not in WRITE_ONLY:
            out.update(BUILT_IN[name][1])
    return out


def modules_for(path: str | Path) -> list[str]:
    """What reading or writing `path` imports on first use: the module of the built-in format
    that owns its extension, then the libraries that module loads lazily (its LIBRARIES);
    empty for an extension no built-in format owns. Imports the format module to learn them.
    """
    name = _BUILT_IN_BY_EXTENSION.get(_suffix(Path(path)))
    if name is None:
        return []
    module = importlib.import_module(BUILT_IN[name][0])
    return [module.__name__, *getattr(module, "LIBRARIES", ())]


def input_limit(path: str | Path) -> int | None:
    """The most bytes the reader of `path`'s format takes (confine.DEFAULT_MAX_BYTES), or
    None for USD, which usd-core reads itself. Known without importing the format, so that
    a batch can refuse an input over it before hashing it for the manifest."""
    from meshgen.confine import DEFAULT_MAX_BYTES

    return None if _BUILT_IN_BY_EXTENSION.get(_suffix(Path(path))) == "usd" else DEFAULT_MAX_BYTES


def format_for(path: str | Path, name: str | None = None) -> Format:
    """The format named `name`, or the one that owns the extension of `path`."""
    if name is not None:
        key = name.lower().lstrip(".")
        fmt = _BY_NAME.get(key) or _BY_EXTENSION.get("." + key) or _load(
            key if key in BUILT_IN else _BUILT_IN_BY_EXTENSION.get("." + key, key)
        )
        if fmt is None:
            raise ParameterError(f"unknown format {name!r}; known: {', '.join(_names())}")
        return fmt
    ext = _suffix(Path(path))
    fmt = _BY_EXTENSION.get(ext) or _load(_BUILT_IN_BY_EXTENSION.get(ext, ""))
    if fmt is None:
        known = ", ".join(sorted({*_BUILT_IN_BY_EXTENSION, *_BY_EXTENSION}))
        raise ParameterError(
            f"no format for extension {ext or '(none)'!r}; known extensions: {known}",
            file=path,
        )
    return fmt


def check_format(name: str) -> None:
    """Raise what `format_for` raises for an unknown format name or extension, without
    importing the module of a built-in one (a batch's client never reads or writes)."""
    key = name.lower().lstrip(".")
    if key not in BUILT_IN and "." + key not in _BUILT_IN_BY_EXTENSION:
        format_for(Path("x"), name)


def read_mesh(path: str | Path, format: str | None = None, **options: Any) -> Mesh:
    """Read a mesh with the format chosen by extension (or by `format`).

    `options` go to the format's reader as keywords (e.g. allow_outside=True for the
    readers that follow references to other files).
    """
    path = Path(path)
    if path.is_dir():
        raise MeshgenError("is a folder, not a file", file=path)
    fmt = format_for(path, format)
    if fmt.read_mesh is None:
        raise MeshgenError(f"meshgen cannot read {fmt.name} files", file=path)
    return fmt.read_mesh(require_file(path), **options)


def _container(fmt: Format, path: Path, format: str | None) -> dict[str, str]:
    """The `container=` keyword for a format with several kinds of file when an explicit
    `format` must win over the name: `--to usdc` writes a crate file even to `x.txt` (as
    `--to obj` writes OBJ there). The format's own name (gltf, usd) leaves the kind to a
    name that has one of its extensions."""
    if format is None or not fmt.containers:
        return {}
    wanted = "." + format.lower().lstrip(".")
    suffix = path.suffix.lower()
    if suffix in fmt.extensions and (wanted == suffix or format.lower() == fmt.name):
        return {}
    return {"container": wanted if wanted in fmt.extensions else fmt.extensions[0]}


def write_mesh(mesh: Mesh, path: str | Path, format: str | None = None, **options: Any) -> None:
    """Write a mesh with the format chosen by extension (or by `format`, which wins);
    `options` go to the format's writer as keywords (e.g. draco=True for glTF)."""
    path = Path(path)
    fmt = format_for(path, format)
    if fmt.write_mesh is None:
        raise MeshgenError(f"meshgen cannot write meshes as {fmt.name}", file=path)
    fmt.write_mesh(mesh, path, **options, **_container(fmt, path, format))


def write_scene(scene: Any, path: str | Path, format: str | None = None, **options: Any) -> None:
    """Write a whole scene with the format chosen by extension (or by `format`, which
    wins); `options` are the format's own keywords (glTF's and USD's animation, tolerance,
    duration, glTF's draco)."""
    path = Path(path)
    fmt = format_for(path, format)
    if fmt.write_scene is None:
        raise MeshgenError(f"meshgen cannot write scenes as {fmt.name}", file=path)
    fmt.write_scene(scene, path, **options, **_container(fmt, path, format))
