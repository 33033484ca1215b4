"""The format registry: each format module registers its extensions, reader and writer once."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from meshgen.errors import MeshgenError, ParameterError
from meshgen.fileio import require_file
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
    """

    name: str
    extensions: tuple[str, ...]
    read_mesh: MeshReader | None = None
    write_mesh: MeshWriter | None = None
    write_scene: SceneWriter | None = None
    description: str = ""
    options: dict[str, Any] = field(default_factory=dict)
    keeps: frozenset[str] = MESH_ATTRIBUTES


_BY_NAME: dict[str, Format] = {}
_BY_EXTENSION: dict[str, Format] = {}


def register(fmt: Format) -> Format:
    """Add a format to the registry (its name and extensions must be new)."""
    if fmt.name in _BY_NAME:
        raise ValueError(f"format {fmt.name!r} registered twice")
    for ext in fmt.extensions:
        if ext in _BY_EXTENSION:
            raise ValueError(f"extension {ext!r} already belongs to {_BY_EXTENSION[ext].name}")
    _BY_NAME[fmt.name] = fmt
    for ext in fmt.extensions:
        _BY_EXTENSION[ext] = fmt
    return fmt


def formats() -> list[Format]:
    """Every registered format, in registration order."""
    return list(_BY_NAME.values())


def _suffix(path: Path) -> str:
    return path.suffix.lower()


def format_for(path: str | Path, name: str | None = None) -> Format:
    """The format named `name`, or the one that owns the extension of `path`."""
    if name is not None:
        key = name.lower().lstrip(".")
        fmt = _BY_NAME.get(key) or _BY_EXTENSION.get("." + key)
        if fmt is None:
            raise ParameterError(f"unknown format {name!r}; known: {', '.join(_BY_NAME)}")
        return fmt
    ext = _suffix(Path(path))
    fmt = _BY_EXTENSION.get(ext)
    if fmt is None:
        known = ", ".join(sorted(_BY_EXTENSION))
        raise ParameterError(
            f"no format for extension {ext or '(none)'!r}; known extensions: {known}",
            file=path,
        )
    return fmt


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


def write_mesh(mesh: Mesh, path: str | Path, format: str | None = None) -> None:
    """Write a mesh with the format chosen by extension (or by `format`)."""
    path = Path(path)
    fmt = format_for(path, format)
    if fmt.write_mesh is None:
        raise MeshgenError(f"meshgen cannot write meshes as {fmt.name}", file=path)
    fmt.write_mesh(mesh, path)


def write_scene(scene: Any, path: str | Path, format: str | None = None) -> None:
    """Write a whole scene with the format chosen by extension (or by `format`)."""
    path = Path(path)
    fmt = format_for(path, format)
    if fmt.write_scene is None:
        raise MeshgenError(f"meshgen cannot write scenes as {fmt.name}", file=path)
    fmt.write_scene(scene, path)
