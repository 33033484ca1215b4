"""A strict reader for OFF meshes (its checks are listed in docs/safety.md; trimesh writes OFF).

OFF (Geomview's Object File Format): an `OFF` line, a line `vertices faces edges`, one
line of x y z per vertex (extra columns, such as colours, ignored), one line per face
`n i_1 ... i_n` (extra columns ignored). `#` starts a comment. trimesh's loader accepts
counts that disagree with the body, negative counts and out-of-range indices; this one
refuses each with the line it is on. Polygons are fan-triangulated.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from meshgen.confine import read_regular, shorten
from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh
from meshgen.words import plural


def _lines(text: str) -> list[tuple[int, list[str]]]:
    """(line number, fields) of every line that is not blank once comments are cut."""
    out = []
    for number, raw in enumerate(text.splitlines(), start=1):
        fields = raw.split("#", 1)[0].split()
        if fields:
            out.append((number, fields))
    return out


def _int(token: str, what: str, path: Path, line: int, minimum: int = 0) -> int:
    try:
        value = int(token)
    except ValueError:
        raise MeshgenError(f"{what} must be a whole number, got {shorten(token, 24)}",
                           file=path, line=line) from None
    if value < minimum:
        raise MeshgenError(f"{what} must be at least {minimum}, got {value}", file=path,
                           line=line)
    return value


def read_off(path: Path, *, allow_outside: bool = False) -> Mesh:
    """Read an OFF file into a Mesh (positions and triangles), checking counts and indices.

    An OFF file names no other file; `allow_outside` is accepted as every reader takes it.
    """
    del allow_outside
    path = Path(path)
    data = read_regular(path)
    text = data.decode("latin-1")  # only digits and keywords matter; comments may be 8-bit
    lines = _lines(text)
    if not lines:
        raise MeshgenError("the file is empty", file=path)
    number, fields = lines[0]
    if not fields[0].upper().endswith("OFF"):
        raise MeshgenError("an OFF file starts with OFF", file=path, line=number)
    if fields[0].upper() != "OFF":
        raise MeshgenError(f"{shorten(fields[0], 12)} files (colours, normals or texture "
                           "coordinates per vertex) are not read; only plain OFF",
                           file=path, line=number)
    rest = lines[1:]
    if len(fields) > 1:  # counts on the OFF line itself
        rest = [(number, fields[1:]), *rest]
    if not rest:
        raise MeshgenError("the file ends before the vertex and face counts", file=path,
                           line=number)
    number, counts = rest[0]
    if len(counts) < 2:
        raise MeshgenError("expected the counts 'vertices faces edges'", file=path, line=number)
    vertices = _int(counts[0], "the vertex count", path, number)
    faces = _int(counts[1], "the face count", path, number)
    body = rest[1:]
    if len(body) < vertices + faces:
        raise MeshgenError(
            f"line {number} declares {vertices:,} vertices and {faces:,} faces, but only "
            f"{len(body):,} lines follow", file=path, line=number)
    if len(body) > vertices + faces:
        extra = body[vertices + faces][0]
        raise MeshgenError(
            f"more lines than the {vertices:,} vertices and {faces:,} faces line {number} "
            "declares", file=path, line=extra)
    positions = np.empty((vertices, 3), np.float64)
    with np.errstate(all="ignore"):
        for k, (line, values) in enumerate(body[:vertices]):
            if len(values) < 3:
                raise MeshgenError(f"vertex {k} needs x y z, found {plural(len(values), 'value')}",
                                   file=path, line=line)
            try:
                positions[k] = [float(v) for v in values[:3]]
            except ValueError:
                raise MeshgenError(f"vertex {k}: not a number in {shorten(values[:3], 60)}",
                                   file=path, line=line) from None
    triangles: list[list[int]] = []
    for k, (line, values) in enumerate(body[vertices:]):
        n = _int(values[0], f"face {k}'s corner count", path, line, minimum=3)
        if len(values) < n + 1:
            raise MeshgenError(f"face {k} declares {n} corners, the line has {len(values) - 1}",
                               file=path, line=line)
        corners = [_int(v, f"face {k}'s vertex index", path, line) for v in values[1:n + 1]]
        bad = [c for c in corners if c >= vertices]
        if bad:
            raise MeshgenError(f"face {k}: vertex index {bad[0]} out of range for {vertices:,} "
                               "vertices", file=path, line=line)
        triangles.extend([corners[0], corners[j], corners[j + 1]] for j in range(1, n - 1))
    try:
        return Mesh(positions, np.asarray(triangles, np.int64).reshape(-1, 3), name=path.stem,
                    finite=False)
    except MeshgenError as exc:
        raise MeshgenError(exc.message, file=path) from None
