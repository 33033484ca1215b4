"""The legacy `.3d` mesh file of the course (docs/formats.md section 1): read and write, registered.

Layout: line 1 the triangles' indices, each followed by a comma; then N and N lines
"x y z" (positions), N and N normals "x y z", N and N texture coordinates "u v".
Writing gives exactly that layout with each float32 in the fewest digits that read back
to the identical float32. A mesh without normals gets its area-weighted vertex normals
(`Mesh.with_vertex_normals`), one without texture coordinates gets (0, 0) everywhere: the
format has no way to leave them out. NaN and infinity cannot be written.

Reading accepts CRLF line ends, blank lines, extra spaces or tabs, and a missing final
comma or newline; everything that would lose or invent data is refused with the line
number: counts that do not match the lines that follow (or each other), an index out of
range, an index count that is not a multiple of 3, a token that is not a number, NaN or
infinity, an empty or truncated file, binary data.
"""

from __future__ import annotations

import re
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
from meshgen.exporters._decimal import format_rows, parse_numbers, read_rows
from meshgen.exporters.format import Format

from meshgen import threads
from meshgen.errors import MeshgenError
from meshgen.fileio import atomic_output
from meshgen.mesh import Mesh

_SECTIONS = (("positions", 3, "x y z"), ("normals", 3, "x y z"), ("texture coordinates", 2, "u v"))


# -- writing ------------------------------------------------------------------------------


def mesh_to_bytes(mesh: Mesh) -> bytes:
    """The `.3d` text of a mesh (normals computed and uvs zero-filled when it has none)."""
    for label in ("positions", "normals", "uvs"):
        array = getattr(mesh, label)
        finite = np.isfinite(array).all(axis=1) if array is not None else np.ones(1, bool)
        if not finite.all():
            row = int(np.flatnonzero(~finite)[0])
            raise MeshgenError(
                f"{label}[{row}] is {array[row].tolist()}: a .3d file cannot hold NaN or "
                "infinity"
            )
    if mesh.normals is None:
        mesh = mesh.with_vertex_normals()
    uvs = mesh.uvs if mesh.uvs is not None else np.zeros((mesh.vertex_count, 2), np.float32)
    count = b"%d\n" % mesh.vertex_count
    # one index a line, then each line end made the comma that follows each index
    indices = format_rows(mesh.triangles.reshape(-1, 1)).replace(b"\n", b",")
    return b"".join(
        [
            indices,
            b"\n",
            count,
            format_rows(mesh.positions),
            count,
            format_rows(mesh.normals),
            count,
            format_rows(uvs),
        ]
    )


def write_threed(mesh: Mesh, path: str | Path) -> None:
    """Write `mesh` as a `.3d` file, atomically (a failed write leaves any old file as it was)."""
    try:
        data = mesh_to_bytes(mesh)
    except MeshgenError as exc:
        raise MeshgenError(exc.message, file=path) from None
    with atomic_output(path, "wb") as handle:
        handle.write(data)


# -- reading ------------------------------------------------------------------------------


def read_threed(path: str | Path, *, allow_outside: bool = False) -> Mesh:
    """Read a `.3d` file into a Mesh (positions, normals, uvs float32; triangles uint32).

    A `.3d` names no other file; `allow_outside` is accepted as every reader takes it.
    """
    del allow_outside
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise MeshgenError(f"cannot read: {exc.strerror}", file=path) from None
    return parse_threed(data, file=path)


def parse_threed(data: bytes, file: str | Path | None = None) -> Mesh:
    """Parse the bytes of a `.3d` file; errors name `file` and the line."""
    name = Path(file).stem if file is not None else None
    try:
        arrays = _parse_fast(data)
    except _NotPlainError:
        arrays = _parse_careful(data, file)
    return Mesh(*arrays, name=name, _owned=True)  # fresh arrays: no copies


class _NotPlainError(Exception):
    """The fast path met something it does not handle; the careful path decides."""


def _parse_fast(data: bytes) -> tuple[np.ndarray, ...]:
    """Files laid out as meshgen writes them (single spaces, LF, no blank lines), in bulk.

    Anything unexpected, including every kind of error, raises _NotPlainError, so that the
    careful path finds and names the line.
    """
    if not data.isascii() or not data.endswith(b"\n"):
        raise _NotPlainError
    # line 1: indices, each followed by a comma (the last comma may be missing)
    end = data.find(b"\n")
    spans, count = _plain_spans(data, end + 1)
    view = memoryview(data)
    if len(data) < _THREADS_FROM or threads.available() == 1:
        index = _plain_indices(data[:end])
        blocks = [_plain_rows(view[a:b], width, count) for a, b, width in spans]
    else:
        # Arrow parses the three blocks in threads (it releases the GIL while NumPy parses
        # the indices holding it), so both cores stay busy
        with ThreadPoolExecutor(max_workers=min(len(spans), threads.available())) as pool:
            jobs = [pool.submit(_plain_rows, view[a:b], width, count) for a, b, width in spans]
            index = _plain_indices(data[:end])
            blocks = [job.result() for job in jobs]
    if index.size and int(index.max()) >= count:
        raise _NotPlainError
    positions, normals, uvs = blocks
    return positions, index, normals, uvs


#: files of this many bytes or more are parsed in threads
_THREADS_FROM = 1 << 20


def _plain_spans(data: bytes, start: int) -> tuple[list[tuple[int, int, int]], int]:
    """Where each block of numbers lies, from `start` (the first count line): (first byte,
    end, numbers a row) of positions, normals and uvs, and the vertex count."""
    spans = []
    count = None
    for number, (_, width, _) in enumerate(_SECTIONS):
        stop = data.find(b"\n", start)
        text = data[start:stop]
        if stop < 0 or not text.isdigit() or (count is not None and int(text) != count):
            raise _NotPlainError
        count = int(text)
        # a block ends where the next count line (the same number alone) starts, the last
        # one at the end of the file; Arrow then checks that it holds `count` full rows
        last = data.find(b"\n%d\n" % count, stop) + 1 if number < 2 else len(data)
        if last <= 0:
            raise _NotPlainError
        spans.append((stop + 1, last, width))
        start = last
    return spans, count


def _plain_rows(text: memoryview, width: int, count: int) -> np.ndarray:
    """`count` rows of `width` finite float32 numbers, or _NotPlainError."""
    if not count:
        if len(text):
            raise _NotPlainError
        return np.zeros((0, width), np.float32)
    rows = read_rows(text, width, np.float32)
    if rows is None or len(rows) != count or not np.isfinite(rows).all():
        raise _NotPlainError  # a short row, a wrong count, NaN, or beyond float32
    return rows


def _plain_indices(line: bytes) -> np.ndarray:
    """The index line when it is digits and commas only, as (M, 3) uint32; else _NotPlainError.

    NumPy's text reader takes the digits in one C pass (as fast as Arrow's reader, which
    would first need every third comma made a line end); it raises on an empty token
    ("1,,2"), and the checks below refuse anything else that the careful path would name.
    """
    if not line:
        return np.zeros((0, 3), np.uint32)
    if line.translate(None, b"0123456789,"):
        raise _NotPlainError  # spaces, signs, CR, letters: the careful path decides
    tokens = line.count(b",") + (not line.endswith(b","))
    try:
        values = np.fromstring(line, dtype=np.int64, sep=",")
    except ValueError:
        raise _NotPlainError from None
    # (a number beyond int64 reads as its largest value, so the range check catches it)
    if values.size != tokens or tokens % 3 or int(values.max()) >= 2**32:
        raise _NotPlainError
    return values.astype(np.uint32).reshape(-1, 3)


_TEXT_BYTES = bytes(range(32, 127)) + b"\t\n\r\x0b\x0c"


def _fail(message: str, file: str | Path | None, line: int) -> MeshgenError:
    return MeshgenError(message, file=file, line=line)


def _parse_careful(data: bytes, file: str | Path | None) -> tuple[np.ndarray, ...]:
    """Any tolerated layout, line by line; the first problem is reported with its line."""
    if not data.strip():
        raise _fail("empty file: expected the index line, then the vertex counts", file, 1)
    junk = data.translate(None, _TEXT_BYTES)
    if junk:
        at = data.index(junk[:1])
        raise _fail(
            f"binary data (byte 0x{junk[0]:02x}): this is not a .3d text file",
            file,
            data.count(b"\n", 0, at) + 1,
        )
    lines = data.split(b"\n")
    numbered = [(i + 1, text) for i, text in enumerate(lines) if text.strip()]
    # the first line holds the indices; when it is blank, the mesh has no triangles
    # (unless the next non-blank line has commas: then leading blank lines are tolerated)
    if lines[0].strip() or (numbered and b"," in numbered[0][1]):
        index_no, index_line = numbered.pop(0)
    else:
        index_no, index_line = 1, b""
    triangles = _parse_indices(index_line, index_no, file)
    cursor = 0
    blocks = []
    count = count_no = None
    for label, width, shape in _SECTIONS:
        if cursor >= len(numbered):
            last = numbered[-1][0] if numbered else index_no
            what = "the vertex count" if count is None else f"the {label} count"
            raise _fail(f"file ends before {what} (truncated?)", file, last + 1)
        no, text = numbered[cursor]
        tokens = text.split()
        if len(tokens) != 1 or not re.fullmatch(rb"\+?[0-9]+", tokens[0]):
            what = "the vertex count" if count is None else f"the {label} count"
            hint = (
                f" (line {count_no} announced {count} vertices: is that count wrong?)"
                if count is not None
                else ""
            )
            raise _fail(f"expected {what}, found {text.strip().decode()[:60]!r}{hint}", file, no)
        n = int(tokens[0])
        if count is not None and n != count:
            raise _fail(
                f"{label} count {n} differs from the position count {count} on line "
                f"{count_no}: each vertex needs one of each",
                file,
                no,
            )
        count, count_no = n, no
        rows = numbered[cursor + 1 : cursor + 1 + n]
        for k, (row_no, row) in enumerate(rows):
            found = len(row.split())
            if found != width:
                raise _fail(
                    f"expected {width} numbers \"{shape}\" ({label[:-1]} {k + 1} of the {n} "
                    f"announced on line {no}), found {found}",
                    file,
                    row_no,
                )
        if len(rows) < n:
            last = rows[-1][0] if rows else no
            raise _fail(
                f"file ends after {len(rows)} of the {n} {label} announced on line {no} "
                "(truncated?)",
                file,
                last + 1,
            )
        blocks.append(_parse_block(rows, width, label, file))
        cursor += 1 + n
    if cursor < len(numbered):
        no, text = numbered[cursor]
        raise _fail(
            f"unexpected data after the last texture coordinate: {text.strip().decode()[:60]!r}"
            f" (line {count_no} announced {count} vertices: is that count wrong?)",
            file,
            no,
        )
    if triangles.size and int(triangles.max()) >= count:
        flat = triangles.reshape(-1)
        at = int(np.flatnonzero(flat >= count)[0])
        raise _fail(
            f"index {int(flat[at])} (number {at + 1}, in triangle {at // 3 + 1}) is out of "
            f"range: there are {count} vertices (0 to {count - 1})",
            file,
            index_no,
        )
    return (
        blocks[0].astype(np.float32),
        triangles,
        blocks[1].astype(np.float32),
        blocks[2].astype(np.float32),
    )


def _tokens_buffer(tokens: list[bytes]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Tokens joined by spaces as a byte array, with each token's start and end."""
    joined = np.frombuffer(b" ".join(tokens), dtype=np.uint8) if tokens else np.zeros(0, np.uint8)
    lengths = np.fromiter((len(t) for t in tokens), dtype=np.int64, count=len(tokens))
    ends = np.cumsum(lengths + 1) - 1
    return joined, ends - lengths, ends


def _describe(token: bytes) -> str:
    text = token.decode("ascii", "replace")
    if text.lower().lstrip("+-") in ("nan", "inf", "infinity"):
        return f"{text!r} (NaN and infinity are not allowed)"
    return repr(text[:40])


def _parse_indices(line: bytes, no: int, file: str | Path | None) -> np.ndarray:
    tokens = [t.strip() for t in line.split(b",")]
    if tokens and tokens[-1] == b"":
        tokens.pop()  # the comma after the last index
    if not tokens:
        return np.zeros((0, 3), dtype=np.uint32)
    buf, starts, ends = _tokens_buffer(tokens)
    values, bad, whole = parse_numbers(buf, starts, ends)
    wrong = ~whole | (values >= 2**32)
    if wrong.any():
        at = int(np.flatnonzero(wrong)[0])
        what = "empty (two commas in a row)" if not tokens[at] else _describe(tokens[at])
        raise _fail(
            f"index number {at + 1} is {what}: indices are whole numbers >= 0", file, no
        )
    if len(tokens) % 3:
        raise _fail(
            f"{len(tokens)} indices is not a multiple of 3: each triangle takes three", file, no
        )
    return values.astype(np.uint32).reshape(-1, 3)


def _parse_block(
    rows: list[tuple[int, bytes]], width: int, label: str, file: str | Path | None
) -> np.ndarray:
    tokens = [t for _, row in rows for t in row.split()]
    buf, starts, ends = _tokens_buffer(tokens)
    values, bad, _ = parse_numbers(buf, starts, ends)
    with np.errstate(over="ignore", invalid="ignore"):
        wrong = bad | ~np.isfinite(values.astype(np.float32))
    if wrong.any():
        at = int(np.flatnonzero(wrong)[0])
        token = tokens[at]
        if bad[at]:
            what = f"is not a number: {_describe(token)}"
        else:
            what = f"{token.decode()!r} is too large for a float32 (or not finite)"
        raise _fail(f"{label}: {what}", file, rows[at // width][0])
    return values.reshape(-1, width)


FORMATS = (
    Format(
        name="3d",
        extensions=(".3d",),
        read_mesh=read_threed,
        write_mesh=write_threed,
        description="the course's legacy indexed mesh text (indices, positions, normals, uvs)",
    ),
)
