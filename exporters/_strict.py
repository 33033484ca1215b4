"""Strict checks run before trimesh reads a PLY or OBJ file: declared counts against the
body, and face indices against the data they name, so nothing is dropped or invented.

trimesh's loaders accept a PLY header that declares 99,999,999,999 vertices over three
lines, and OBJ faces whose texture indices name `vt` lines that do not exist (dropping
the uvs without a word). Each check names the line it refuses (docs/safety.md lists them).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from meshgen.confine import shorten
from meshgen.errors import MeshgenError

#: bytes of each PLY scalar type (PLY format, Greg Turk 1994; both name styles)
PLY_SIZES = {"char": 1, "uchar": 1, "int8": 1, "uint8": 1, "short": 2, "ushort": 2,
             "int16": 2, "uint16": 2, "int": 4, "uint": 4, "int32": 4, "uint32": 4,
             "float": 4, "float32": 4, "double": 8, "float64": 8}
_FORMATS = ("ascii", "binary_little_endian", "binary_big_endian")


def check_ply(data: bytes, path: Path) -> None:
    """Refuse a PLY whose header is malformed or declares more than its body holds."""
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise MeshgenError("not a PLY file (no 'ply' ... 'end_header' header)", file=path)
    newline = data.find(b"\n", end)
    body = data[newline + 1:] if newline >= 0 else b""
    header = data[:end].decode("latin-1").splitlines()
    fmt = None
    elements: list[list] = []  # [name, count, fixed bytes, has lists, line]
    for number, raw in enumerate(header, start=1):
        fields = raw.split()
        if not fields or fields[0] in ("ply", "comment", "obj_info"):
            continue
        if fields[0] == "format":
            if len(fields) < 2 or fields[1] not in _FORMATS:
                raise MeshgenError(f"unknown PLY format {shorten(' '.join(fields[1:]), 40)}",
                                   file=path, line=number)
            fmt = fields[1]
        elif fields[0] == "element":
            if len(fields) != 3 or not fields[2].isdigit():
                raise MeshgenError("expected 'element NAME COUNT' with a whole COUNT >= 0",
                                   file=path, line=number)
            elements.append([fields[1], int(fields[2]), 0, False, number])
        elif fields[0] == "property":
            if not elements:
                raise MeshgenError("a property before any element", file=path, line=number)
            kinds = fields[2:4] if len(fields) >= 5 and fields[1] == "list" else fields[1:2]
            if len(fields) < 3 or any(kind not in PLY_SIZES for kind in kinds):
                raise MeshgenError(f"unknown property {shorten(raw.strip(), 60)}", file=path,
                                   line=number)
            elements[-1][2] += PLY_SIZES[kinds[0]]
            elements[-1][3] |= fields[1] == "list"
        else:
            raise MeshgenError(f"unknown header line {shorten(raw.strip(), 60)}", file=path,
                               line=number)
    if fmt is None:
        raise MeshgenError("the PLY header has no format line", file=path)
    if fmt == "ascii":
        present = sum(1 for line in body.splitlines() if line.strip())
        declared = sum(e[1] for e in elements)
        if present != declared:
            named = ", ".join(f"{e[1]:,} {e[0]}" for e in elements)
            raise MeshgenError(f"the header declares {named} ({declared:,} lines), the body "
                               f"has {present:,} lines", file=path, line=elements[0][4]
                               if elements else None)
        return
    need = 0  # list properties count their length field only: a lower bound
    for name, count, fixed, _lists, number in elements:
        need += count * fixed
        if need > len(body):
            raise MeshgenError(f"element {name} declares {count:,} items of at least {fixed} "
                               f"bytes, more than the {len(body):,} bytes after the header",
                               file=path, line=number)


_FACE_CORNER = re.compile(r"^(-?\d+)(?:/(-?\d*)(?:/(-?\d*))?)?$")


def check_obj(text: str, path: Path) -> np.ndarray:
    """Refuse OBJ faces that name vertices, texture or normal indices that do not exist,
    or that give texture coordinates or normals on only some corners (they would be
    dropped). Relative (negative) indices count back from the lines read so far.

    Returns the positions (K, 3) of the `v` lines no face uses, in file order: trimesh's
    loader leaves them out, and a reader that keeps every vertex adds them back.
    """
    counts = {"v": 0, "vt": 0, "vn": 0}
    vertex_lines: list[tuple[int, str]] = []
    used: set[int] = set()
    with_uv = without_uv = with_normal = without_normal = 0
    for number, raw in enumerate(text.splitlines(), start=1):
        head, _, rest = raw.partition(" ")
        if head in counts:
            counts[head] += 1
            if head == "v":
                vertex_lines.append((number, rest))
            continue
        if head != "f":
            continue
        for corner in rest.split("#", 1)[0].split():
            match = _FACE_CORNER.match(corner)
            if not match:
                raise MeshgenError(f"face corner {shorten(corner, 24)} is not v, v/vt, v//vn "
                                   "or v/vt/vn", file=path, line=number)
            for value, kind, label in ((match[1], "v", "vertex"), (match[2], "vt", "texture"),
                                       (match[3], "vn", "normal")):
                if not value:
                    continue
                index = int(value)
                if index == 0 or index > counts[kind] or -index > counts[kind]:
                    raise MeshgenError(
                        f"{label} index {index} out of range: {counts[kind]:,} '{kind}' lines "
                        "come before this face", file=path, line=number)
                if kind == "v":
                    used.add(index - 1 if index > 0 else counts["v"] + index)
            if match[2]:
                with_uv += 1
            else:
                without_uv += 1
            if match[3]:
                with_normal += 1
            else:
                without_normal += 1
    for have, lack, what in ((with_uv, without_uv, "texture coordinates"),
                             (with_normal, without_normal, "normals")):
        if have and lack:
            raise MeshgenError(f"{what} on {have:,} face corners but not on {lack:,}: they "
                               "would be dropped", file=path)
    unused = []
    if used:  # (a file of points alone is read as such by trimesh)
        for index in sorted(set(range(len(vertex_lines))) - used):
            number, rest = vertex_lines[index]
            fields = rest.split("#", 1)[0].split()[:3]
            try:
                unused.append([float(f) for f in fields])
            except ValueError:
                fields = []
            if len(fields) != 3:
                raise MeshgenError(f"a vertex needs three numbers: v {shorten(rest.strip(), 40)}",
                                   file=path, line=number)
    return np.array(unused, dtype=np.float64).reshape(-1, 3)
