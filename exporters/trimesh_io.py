"""OBJ, STL, PLY and OFF meshes, written through trimesh's exchange modules and read by
them after meshgen's strict checks (OFF by meshgen's own reader, exporters/off.py).

trimesh writes these formats well, so meshgen only maps them onto its Mesh: OBJ keeps
positions, normals and texture coordinates (as decimal text, 9 digits after the point);
binary PLY keeps all three as float32 exactly; STL keeps positions only (one copy per
triangle corner); OFF keeps positions and triangles, written by meshgen in the shortest
decimals that give each float32 back exactly. No writer takes NaN or infinity.
"""

from __future__ import annotations

import io
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np
from meshgen.exporters._decimal import format_rows
from meshgen.exporters._finite import require_finite
from meshgen.exporters._strict import check_obj, check_ply
from meshgen.exporters.format import Format
from meshgen.exporters.off import read_off

from meshgen.confine import read_regular, shorten
from meshgen.errors import MeshgenError
from meshgen.fileio import atomic_output
from meshgen.mesh import Mesh, concatenate

#: decimal digits after the point in OBJ text (trimesh's default is 8)
TEXT_DIGITS = 9

#: what this module's readers and writers import on first use (a batch that forks its
#: workers imports them once, before it forks: the registry's modules_for lists them;
#: the .3d module lists none: pyarrow starts its allocator's threads when imported, and
#: each worker imports it for itself)
LIBRARIES = ("trimesh", "trimesh.exchange.load")

#: the formats this module registers, by name (also trimesh's file_type)
_FILE_TYPES = ("obj", "stl", "ply", "off")


def _trimesh() -> Any:
    import trimesh

    return trimesh


def _geometries(loaded: dict) -> list[dict]:
    """The per-object keyword dicts of a trimesh loader result (OBJ nests them)."""
    if "geometry" in loaded:
        return [g for g in loaded["geometry"].values() if isinstance(g, dict)]
    return [loaded]


def _piece(kw: dict) -> tuple[np.ndarray, np.ndarray, Any, Any]:
    trimesh = _trimesh()
    vertices = np.asarray(kw.get("vertices", np.zeros((0, 3))), dtype=np.float64)
    faces = kw.get("faces")
    if faces is None or len(faces) == 0:
        return vertices.reshape(-1, 3), np.zeros((0, 3), np.int64), None, None
    faces = np.asarray(faces)
    if faces.ndim != 2 or faces.shape[1] != 3:
        # polygons: let trimesh triangulate them (vertex order is kept without processing)
        tm = trimesh.Trimesh(vertices=vertices, faces=faces, process=False)
        faces = np.asarray(tm.faces)
    normals = kw.get("vertex_normals")
    if normals is not None:
        normals = np.asarray(normals, dtype=np.float64)
        if normals.shape != vertices.shape:
            normals = None
    uvs = None
    visual = kw.get("visual")
    uv = getattr(visual, "uv", None)
    if uv is not None and len(uv) == len(vertices):
        uvs = np.asarray(uv, dtype=np.float64)[:, :2]
    return vertices, faces.astype(np.int64), normals, uvs


def read_trimesh_file(path: Path, file_type: str | None = None, *,
                      allow_outside: bool = False) -> Mesh:
    """Read an OBJ, STL or PLY file into one Mesh (all objects merged by `concatenate`).

    `file_type` ("obj", "stl" or "ply") is the registered format; the extension decides
    only when it is not given, so an explicit format wins over the file's name. PLY
    headers and OBJ faces are checked first (meshgen.exporters._strict). An OBJ's
    `mtllib` is never opened (no material is read), so `allow_outside` changes nothing
    here; it is accepted so that every reader takes the same options.
    """
    del allow_outside
    path = Path(path)
    file_type = file_type or path.suffix.lower().lstrip(".")
    if file_type not in _FILE_TYPES:
        raise MeshgenError(f"not an OBJ, STL, PLY or OFF file name: {path.name!r}", file=path)
    data = read_regular(path)
    if not data.strip():
        raise MeshgenError("the file is empty", file=path)
    try:
        with np.errstate(all="ignore"):
            return _read_checked(path, file_type, data)
    except MeshgenError:
        raise
    except Exception as exc:  # trimesh raises many kinds on garbage
        raise MeshgenError(f"not a readable {file_type.upper()} file "
                           f"({type(exc).__name__}: {shorten(str(exc), 120)})",
                           file=path) from None


def _read_checked(path: Path, file_type: str, data: bytes) -> Mesh:
    _trimesh()
    from trimesh.exchange.load import mesh_loaders

    loader = mesh_loaders[file_type]
    stream: io.IOBase = io.BytesIO(data)
    unused = np.zeros((0, 3))
    if file_type == "ply":
        check_ply(data, path)
    if file_type == "obj":
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError:  # comments and names in an older 8-bit encoding
            text = data.decode("latin-1")
        unused = check_obj(text, path)
        stream = io.StringIO(text)
    loaded = loader(stream, file_type=file_type)
    pieces = [_piece(kw) for kw in _geometries(loaded)]
    pieces = [p for p in pieces if len(p[0])]
    if not pieces:
        raise MeshgenError(f"no mesh data in this {file_type.upper()} file", file=path)
    if len(unused):
        # the `v` lines no face uses, which trimesh leaves out: still vertices of the file
        # (after the used ones), with zero normals and uvs, since the file gives them none
        none = np.zeros((len(unused), 3))
        pieces.append((unused, np.zeros((0, 3), np.int64),
                       none if any(p[2] is not None for p in pieces) else None,
                       none[:, :2] if all(p[3] is not None for p in pieces) else None))
    try:
        return concatenate([Mesh(*piece, finite=False) for piece in pieces], name=path.stem)
    except MeshgenError as exc:
        raise MeshgenError(exc.message, file=path) from None


def write_trimesh_file(mesh: Mesh, path: Path, file_type: str | None = None) -> None:
    """Write a Mesh as OBJ, STL, PLY or OFF (`file_type`, else by extension), atomically."""
    file_type = file_type or path.suffix.lower().lstrip(".")
    if file_type not in _FILE_TYPES:
        raise MeshgenError(f"not an OBJ, STL, PLY or OFF file name: {path.name!r}", file=path)
    require_finite(mesh, path, f"an .{file_type}" if file_type == "obj" else f"a .{file_type}")
    trimesh = _trimesh()
    visual = None
    if mesh.uvs is not None and file_type in ("obj", "ply"):
        visual = trimesh.visual.TextureVisuals(uv=mesh.uvs)
    tm = trimesh.Trimesh(
        vertices=mesh.positions,
        faces=mesh.triangles,
        vertex_normals=mesh.normals,
        visual=visual,
        process=False,
    )
    if file_type == "obj":
        payload: bytes | str = trimesh.exchange.obj.export_obj(
            tm, include_normals=mesh.normals is not None, include_texture=visual is not None,
            write_texture=False, digits=TEXT_DIGITS, header=None,
        )
    elif file_type == "ply":
        payload = trimesh.exchange.ply.export_ply(tm, vertex_normal=mesh.normals is not None)
    elif file_type == "off":
        payload = _off_bytes(mesh)
    else:  # stl
        payload = trimesh.exchange.stl.export_stl(tm)
    data = payload.encode() if isinstance(payload, str) else payload
    if file_type == "obj":
        data = _checked_obj(data, mesh, visual is not None, path)
    with atomic_output(path, "wb") as handle:
        handle.write(data)


def _off_bytes(mesh: Mesh) -> bytes:
    """OFF text with float32-exact positions: the shortest decimals that read back to the
    same float32 (as `.3d` writes them), then one `3 a b c` line per triangle."""
    faces = np.empty((mesh.triangle_count, 4), dtype=np.uint32)
    faces[:, 0] = 3
    faces[:, 1:] = mesh.triangles
    header = f"OFF\n{mesh.vertex_count} {mesh.triangle_count} 0\n".encode()
    return header + format_rows(mesh.positions) + format_rows(faces)


def _checked_obj(data: bytes, mesh: Mesh, with_uvs: bool, path: Path) -> bytes:
    """trimesh's OBJ text without its material lines (no .mtl is written), checked whole.

    The counts of `v`, `vn` and `vt` lines must be the mesh's: trimesh leaves attributes
    out quietly when something inside it fails, and such a file must never be written.
    """
    lines = [ln for ln in data.split(b"\n") if not ln.startswith((b"mtllib ", b"usemtl "))]
    expected = {b"v ": mesh.vertex_count,
                b"vn ": mesh.vertex_count if mesh.normals is not None else 0,
                b"vt ": mesh.vertex_count if with_uvs else 0}
    for tag, count in expected.items():
        found = sum(1 for ln in lines if ln.startswith(tag))
        if found != count:
            raise MeshgenError(
                f"OBJ export wrote {found} '{tag.decode().strip()}' lines for {count} vertices",
                file=path,
            )
    return b"\n".join(lines)


FORMATS = tuple(
    Format(
        name=name,
        extensions=(ext,),
        read_mesh=read_off if name == "off" else partial(read_trimesh_file, file_type=name),
        write_mesh=partial(write_trimesh_file, file_type=name),
        description=text,
        keeps=frozenset(keeps),
    )
    for name, ext, text, keeps in (
        ("obj", ".obj", "Wavefront OBJ: positions, normals, texture coordinates",
         {"positions", "normals", "uvs"}),
        ("stl", ".stl", "STL: positions only (binary)", {"positions"}),
        ("ply", ".ply", "PLY (binary): positions, normals, texture coordinates as float32",
         {"positions", "normals", "uvs"}),
        ("off", ".off", "OFF: positions and triangles", {"positions"}),
    )
)
