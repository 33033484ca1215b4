"""Reading a USD stage back into one meshgen Mesh: every visible Mesh prim, in world space."""

from __future__ import annotations

import contextlib
import mmap
import os
import re
import tempfile
from collections.abc import Iterator
from pathlib import Path

import numpy as np
from pxr import Sdf, Usd, UsdGeom

from meshgen.confine import Confinement, check_regular, shorten
from meshgen.errors import MeshgenError
from meshgen.geometry import transform_normals
from meshgen.mesh import Mesh, concatenate

#: the C++ context usd-core puts before each message: "Error in 'pxrInternal_...::Open'
#: at line 1287 in file /path/stage.cpp : 'the message'"
_CPP_CONTEXT = re.compile(r"(?:Error|Warning|Coding Error|Runtime Error) in '[^']*' at line "
                          r"\d+ in file [^:]*:\s*")


def usd_message(exc: BaseException | str) -> str:
    """usd-core's error text for people: the C++ function, line and source file cut off."""
    try:
        text = exc if isinstance(exc, str) else str(exc)
    except Exception:  # pxr's exception text itself may not decode (non-UTF-8 input)
        return "usd-core could not parse it"
    lines = []
    for line in text.splitlines():
        line = _CPP_CONTEXT.sub("", line).strip().strip("'").strip()
        if line and line not in lines:
            lines.append(line)
    if not lines:
        return "usd-core gave no reason"
    text = "; ".join(lines)
    return text if len(text) <= 300 else text[:280] + f"... ({len(text) - 280} more characters)"


@contextlib.contextmanager
def quiet_stderr() -> Iterator[list[str]]:
    """Keep usd-core's C++ diagnostics (printed straight to file descriptor 2) off the
    terminal; the yielded list receives what it printed, for an error message."""
    captured: list[str] = []
    try:
        saved = os.dup(2)
    except OSError:  # no stderr to redirect
        yield captured
        return
    with tempfile.TemporaryFile() as sink:
        os.dup2(sink.fileno(), 2)
        try:
            yield captured
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            sink.seek(0)
            captured.append(sink.read(1 << 16).decode("utf-8", "replace"))


def _check_text(path: Path) -> None:
    """A .usda (or text .usd) must be UTF-8: usd-core's own error for it cannot be shown."""
    with open(path, "rb") as handle:
        head = handle.read(8)
        if not head.startswith(b"#usda"):
            return
        data = head + handle.read()
    try:
        data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise MeshgenError(f"not UTF-8 text: byte {data[exc.start]:#04x} at offset "
                           f"{exc.start}", file=path, line=line) from None


#: sections of a crate (.usdc) whose first value is a count and that hold a compressed
#: block, with the offset of that block's compressed size in the section
_CRATE_BLOCKS = {b"TOKENS": 16, b"FIELDS": 8, b"FIELDSETS": 8, b"SPECS": 8}
#: LZ4, which crate blocks use, expands at most about 255 times (lz4 block format)
_LZ4_RATIO = 255


def check_crate(data: bytes | memoryview, file: Path, inner: str = "") -> None:
    """Refuse a .usdc whose table of contents or block sizes exceed the bytes present.

    usd-core allocates what a crate declares before it checks the bounds (a flipped byte
    in the section count made it allocate 3.7 GB for a 2 kB file), so the declared sizes
    are checked here first. Layout (pxr/usd/sdf/crateFile.cpp): an 88-byte bootstrap
    ("PXR-USDC", version, int64 tocOffset at byte 16); at tocOffset a uint64 section
    count, then 32-byte sections (16-byte name, int64 start, int64 size).
    """
    where = f"crate {inner} " if inner else "crate "
    size = len(data)

    def fail(message: str) -> MeshgenError:
        return MeshgenError(f"not a readable USD file ({where}{message})", file=file)

    if size < 96:
        raise fail(f"truncated: {size} bytes")
    toc = int.from_bytes(data[16:24], "little", signed=True)
    if not 88 <= toc <= size - 8:
        raise fail(f"table of contents at byte {toc:,}, outside the {size:,} bytes")
    count = int.from_bytes(data[toc:toc + 8], "little")
    if count > (size - toc - 8) // 32:
        raise fail(f"declares {count:,} sections, more than its {size:,} bytes hold")
    for k in range(count):
        at = toc + 8 + 32 * k
        name = bytes(data[at:at + 16]).split(b"\0", 1)[0]
        start = int.from_bytes(data[at + 16:at + 24], "little", signed=True)
        length = int.from_bytes(data[at + 24:at + 32], "little", signed=True)
        if start < 0 or length < 0 or start + length > size:
            raise fail(f"section {k} runs past the end of the file")
        offset = _CRATE_BLOCKS.get(name)
        if offset is None or length < offset + 8:
            continue
        items = int.from_bytes(data[start:start + 8], "little")
        packed = int.from_bytes(data[start + offset:start + offset + 8], "little")
        if packed > length or items > _LZ4_RATIO * 8 * (length + 8):
            raise fail(f"section {name.decode('ascii', 'replace')} declares more data than "
                       "it holds")
        if name == b"TOKENS":
            unpacked = int.from_bytes(data[start + 8:start + 16], "little")
            if unpacked > _LZ4_RATIO * (packed + 16) or items > unpacked:
                raise fail("section TOKENS declares more data than it holds")


def _check_crates(path: Path) -> None:
    """check_crate on a .usdc, or on every crate stored in a .usdz package.

    A package's members are checked where usd-core maps them: the raw stored bytes after
    each local header (the CRC is not checked, as usd-core does not check it either).
    """
    with open(path, "rb") as handle:
        head = handle.read(8)
        if head != b"PXR-USDC" and head[:4] != b"PK\x03\x04":
            return
        if os.fstat(handle.fileno()).st_size == 0:
            return
        with mmap.mmap(handle.fileno(), 0, access=mmap.ACCESS_READ) as data:
            if head == b"PXR-USDC":
                with memoryview(data) as view:
                    check_crate(view, path)
                return
            _check_package(data, path)


def _check_package(data: mmap.mmap, path: Path) -> None:
    """check_crate on each stored crate of a .usdz, found as usd-core finds them: walking
    the local file headers from the start (zip APPNOTE 4.3.7: signature, method at +8,
    compressed size at +18, name and extra lengths at +26 and +28, then the data)."""
    at, size = 0, len(data)
    while at + 30 <= size and data[at:at + 4] == b"PK\x03\x04":
        method = int.from_bytes(data[at + 8:at + 10], "little")
        packed = int.from_bytes(data[at + 18:at + 22], "little")
        name_length = int.from_bytes(data[at + 26:at + 28], "little")
        start = at + 30 + name_length + int.from_bytes(data[at + 28:at + 30], "little")
        name = bytes(data[at + 30:at + 30 + name_length]).decode("utf-8", "replace")
        end = min(start + packed, size)
        if method == 0 and data[start:start + 8] == b"PXR-USDC":
            with memoryview(data) as whole, whole[start:end] as view:
                check_crate(view, path, shorten(name, 60))
        at = start + packed


def _open_layer(identifier: str, file: Path) -> Sdf.Layer:
    try:
        layer = Sdf.Layer.FindOrOpen(identifier)
    except Exception as exc:  # pxr raises Tf.ErrorException
        raise MeshgenError(f"not a readable USD file ({usd_message(exc)})", file=file) from None
    if layer is None:
        raise MeshgenError("not a readable USD file", file=file)
    return layer


def _dependencies(layer: Sdf.Layer) -> list[str]:
    """The asset paths of a layer's subLayers, references and payloads (variants included).

    Walked spec by spec: Sdf.Layer.GetCompositionAssetDependencies aborts the process on
    some corrupt crates (a fatal "invalid SdfPrimSpec"), a missing spec here is skipped.
    """
    found = [str(p) for p in layer.subLayerPaths]
    paths: list[Sdf.Path] = []
    layer.Traverse(Sdf.Path.absoluteRootPath, paths.append)
    for path in paths:
        if not (path.IsPrimPath() or path.IsPrimVariantSelectionPath()):
            continue
        spec = layer.GetPrimAtPath(path)
        if not spec:
            continue
        for ops in (spec.referenceList, spec.payloadList):
            for items in (ops.explicitItems, ops.prependedItems, ops.appendedItems,
                          ops.addedItems):
                found.extend(item.assetPath for item in items if item.assetPath)
    return list(dict.fromkeys(found))


def check_layers(path: Path, allow_outside: bool = False) -> None:
    """Every layer the stage would compose (subLayers, references, payloads, recursively)
    must be a regular file inside the folder of the layer that names it.

    Each layer is opened alone (Sdf, no composition) and its dependencies are checked
    before usd-core may open them, so a FIFO or a file elsewhere is refused, not followed.
    A layer inside a .usdz package counts as its package file.
    """
    root = Path(path).resolve()
    pending: list[tuple[str, Path]] = [(str(root), root)]
    seen: set[str] = set()
    while pending:
        identifier, file = pending.pop()
        if identifier in seen:
            continue
        seen.add(identifier)
        if "[" not in identifier:
            _check_crates(file)
        layer = _open_layer(identifier, file)
        rule = Confinement(file, allow_outside)
        for reference in _dependencies(layer):
            what = f"layer {shorten(reference)}"  # for check_regular
            absolute = layer.ComputeAbsolutePath(reference)
            if "[" in absolute:  # in a package: "/folder/m.usdz[inner.usdc]"
                if "[" not in reference and "[" in identifier:
                    pending.append((absolute, file))  # beside the referrer in its package
                    continue
                target = rule.resolve(reference.split("[", 1)[0], "layer")
                check_regular(target, what, file)
                pending.append((absolute, target))
                continue
            target = rule.resolve(reference, "layer")
            check_regular(target, what, file)
            _check_text(target)
            pending.append((str(target), target))


def open_stage(path: Path, allow_outside: bool = False) -> Usd.Stage:
    """Open a stage from disk afresh (a layer still cached from an earlier open is reloaded).

    The root layer and every layer it names are checked first (check_layers); usd-core's
    messages are translated, its C++ diagnostics kept off the terminal.
    """
    identifier = str(Path(path).resolve())
    check_regular(path)
    _check_text(path)
    with quiet_stderr() as printed:
        try:
            cached = Sdf.Layer.Find(identifier)
            if cached is not None:
                cached.Reload(force=True)
        except Exception as exc:
            raise MeshgenError(f"not a readable USD file ({usd_message(exc)})",
                               file=path) from None
        check_layers(Path(path), allow_outside)
        try:
            stage = Usd.Stage.Open(identifier, Usd.Stage.LoadAll)
        except Exception as exc:  # pxr raises Tf.ErrorException, whose text spans many lines
            raise MeshgenError(f"not a readable USD file ({usd_message(exc)})",
                               file=path) from None
    if stage is None:
        detail = usd_message("".join(printed))
        raise MeshgenError(f"not a readable USD file ({detail})", file=path)
    return stage


def _per_corner(
    values: np.ndarray, interpolation: str, counts: np.ndarray, indices: np.ndarray,
    where: str, path: Path,
) -> np.ndarray:
    """Expand a flattened primvar to one value per face corner."""
    expected = {
        UsdGeom.Tokens.constant: 1,
        UsdGeom.Tokens.uniform: len(counts),
        UsdGeom.Tokens.vertex: None,
        UsdGeom.Tokens.varying: None,
        UsdGeom.Tokens.faceVarying: len(indices),
    }
    if interpolation not in expected:
        raise MeshgenError(f"unsupported interpolation {interpolation!r}", file=path, element=where)
    if interpolation == UsdGeom.Tokens.constant:
        if len(values) < 1:
            raise MeshgenError("constant primvar has no value", file=path, element=where)
        return np.broadcast_to(values[:1], (len(indices), values.shape[1]))
    if interpolation == UsdGeom.Tokens.uniform:
        if len(values) != len(counts):
            raise MeshgenError(
                f"uniform primvar has {len(values)} values for {len(counts)} faces",
                file=path, element=where,
            )
        return np.repeat(values, counts, axis=0)
    if interpolation == UsdGeom.Tokens.faceVarying:
        if len(values) != len(indices):
            raise MeshgenError(
                f"faceVarying primvar has {len(values)} values for {len(indices)} corners",
                file=path, element=where,
            )
        return values
    if len(indices) and int(indices.max()) >= len(values):
        raise MeshgenError(
            f"vertex primvar has {len(values)} values but index {int(indices.max())} is used",
            file=path, element=where,
        )
    return values[indices]


def _numbers(value: object, width: int, what: str, where: str, path: Path) -> np.ndarray:
    """A USD array value as (N, width) float32, or an error naming the prim and attribute."""
    try:
        array = np.asarray(value, dtype=np.float32)
    except (ValueError, TypeError):
        raise MeshgenError(f"{what} must hold numbers, not {shorten(type(value).__name__)}",
                           file=path, element=where) from None
    if array.ndim == 1 and array.size == 0:
        array = array.reshape(0, width)
    if array.ndim != 2 or array.shape[1] != width:
        raise MeshgenError(f"{what} must hold {width}-component values, got shape "
                           f"{array.shape}", file=path, element=where)
    return array


def _primvar(
    mesh: UsdGeom.Mesh, names: tuple[str, ...], role_type: Sdf.ValueTypeName | None,
    time: Usd.TimeCode, width: int, path: Path,
) -> tuple[np.ndarray, str] | None:
    """(flattened values, interpolation) of the first authored primvar among `names`.

    Indexed primvars have their indices checked against the values first (usd-core
    would only warn and drop them).
    """
    where = str(mesh.GetPath())
    api = UsdGeom.PrimvarsAPI(mesh)
    candidates = [api.GetPrimvar(n) for n in names]
    if role_type is not None:
        candidates += [
            pv for pv in api.GetPrimvarsWithValues() if pv.GetTypeName() == role_type
        ]
    for pv in candidates:
        if pv and pv.HasValue():
            what = str(pv.GetName())
            values = _numbers(pv.Get(time), width, what, where, path)
            if pv.IsIndexed():
                indices = np.asarray(pv.GetIndices(time), dtype=np.int64)
                if len(indices) and (indices.min() < 0 or indices.max() >= len(values)):
                    bad = int(indices.min() if indices.min() < 0 else indices.max())
                    raise MeshgenError(
                        f"{what}:indices holds {bad}, out of range for {len(values)} values",
                        file=path, element=where,
                    )
                values = values[indices]
            return values, pv.GetInterpolation()
    return None


def _normals(mesh: UsdGeom.Mesh, time: Usd.TimeCode, path: Path
             ) -> tuple[np.ndarray, str] | None:
    found = _primvar(mesh, ("normals",), None, time, 3, path)
    if found is not None:
        return found
    attr = mesh.GetNormalsAttr()
    if attr.HasValue():
        return (_numbers(attr.Get(time), 3, "normals", str(mesh.GetPath()), path),
                mesh.GetNormalsInterpolation())
    return None


def _integers(value: object, what: str, where: str, path: Path) -> np.ndarray:
    try:
        array = np.asarray(value, dtype=np.int64)
    except (ValueError, TypeError, OverflowError):
        raise MeshgenError(f"{what} must hold integers", file=path, element=where) from None
    if array.ndim != 1:
        raise MeshgenError(f"{what} must be a flat array of integers", file=path,
                           element=where)
    return array


def _triangulate(counts: np.ndarray) -> np.ndarray:
    """(T, 3) corner indices of a fan triangulation of polygons with `counts` corners."""
    fans = np.maximum(counts - 2, 0)
    face = np.repeat(np.arange(len(counts)), fans)
    offsets = np.cumsum(counts) - counts
    first_tri = np.cumsum(fans) - fans
    j = np.arange(int(fans.sum())) - np.repeat(first_tri, fans) + 1
    start = offsets[face]
    return np.stack([start, start + j, start + j + 1], axis=1)


def _mesh_part(
    mesh: UsdGeom.Mesh, world: np.ndarray | None, time: Usd.TimeCode, path: Path
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None, np.ndarray | None]:
    """(positions, triangles, normals, uvs) of one Mesh prim in world space."""
    where = str(mesh.GetPath())
    points = mesh.GetPointsAttr().Get(time)
    counts = mesh.GetFaceVertexCountsAttr().Get(time)
    indices = mesh.GetFaceVertexIndicesAttr().Get(time)
    points = np.zeros((0, 3), np.float32) if points is None else _numbers(
        points, 3, "points", where, path)
    counts = np.zeros(0, np.int64) if counts is None else _integers(
        counts, "faceVertexCounts", where, path)
    indices = np.zeros(0, np.int64) if indices is None else _integers(
        indices, "faceVertexIndices", where, path)
    if (counts < 0).any() or counts.sum() != len(indices):
        raise MeshgenError(
            f"faceVertexCounts sum to {int(counts.sum())} but there are {len(indices)} "
            "faceVertexIndices", file=path, element=where,
        )
    if len(indices) and (indices.min() < 0 or indices.max() >= len(points)):
        bad = int(indices.min() if indices.min() < 0 else indices.max())
        raise MeshgenError(
            f"face vertex index {bad} out of range for {len(points)} points",
            file=path, element=where,
        )
    normals = _normals(mesh, time, path)
    uvs = _primvar(mesh, ("st", "st0", "UVMap"), Sdf.ValueTypeNames.TexCoord2fArray, time, 2,
                   path)
    corners = _triangulate(counts)
    per_vertex = all(
        found is None or found[1] in (UsdGeom.Tokens.vertex, UsdGeom.Tokens.varying)
        for found in (normals, uvs)
    ) and all(found is None or len(found[0]) == len(points) for found in (normals, uvs))
    if per_vertex:
        positions = points
        vertex_normal = None if normals is None else normals[0]
        vertex_uv = None if uvs is None else uvs[0]
        triangles = indices[corners] if len(corners) else np.zeros((0, 3), np.int64)
    else:
        columns = [indices.astype(np.uint32)[:, None]]
        corner_normal = corner_uv = None
        if normals is not None:
            corner_normal = _per_corner(normals[0], normals[1], counts, indices, where, path)
            columns.append(np.ascontiguousarray(corner_normal, np.float32).view(np.uint32))
        if uvs is not None:
            corner_uv = _per_corner(uvs[0], uvs[1], counts, indices, where, path)
            columns.append(np.ascontiguousarray(corner_uv, np.float32).view(np.uint32))
        keys = np.concatenate(columns, axis=1)
        _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
        inverse = inverse.reshape(-1)
        positions = points[indices[first]]
        vertex_normal = None if corner_normal is None else corner_normal[first]
        vertex_uv = None if corner_uv is None else corner_uv[first]
        triangles = inverse[corners] if len(corners) else np.zeros((0, 3), np.int64)
    if mesh.GetOrientationAttr().Get(time) == UsdGeom.Tokens.leftHanded:
        triangles = triangles[:, [0, 2, 1]]
    if world is not None:
        linear, offset = world[:3, :3], world[3, :3]  # USD matrices act on row vectors
        positions = (positions.astype(np.float64) @ linear + offset).astype(np.float32)
        det = np.linalg.det(linear)
        if vertex_normal is not None:  # the column-vector form of the map: linear.T
            vertex_normal = transform_normals(vertex_normal, linear.T).astype(np.float32)
        if det < 0:
            triangles = triangles[:, [0, 2, 1]]
    return positions, triangles, vertex_normal, vertex_uv


def read_stage_mesh(path: Path, *, allow_outside: bool = False) -> Mesh:
    """Every visible, non-guide Mesh prim of the stage, triangulated, in world space, merged
    by `meshgen.mesh.concatenate`.

    Layers are read only from the root layer's folder unless `allow_outside` (see
    check_layers); a malformed prim gives a MeshgenError naming its path.
    """
    stage = open_stage(path, allow_outside)
    time = Usd.TimeCode.EarliestTime()
    cache = UsdGeom.XformCache(time)
    parts = []
    where = "/"
    with quiet_stderr(), np.errstate(all="ignore"):
        try:
            for prim in stage.Traverse(Usd.TraverseInstanceProxies(Usd.PrimDefaultPredicate)):
                where = str(prim.GetPath())
                if not prim.IsA(UsdGeom.Mesh):
                    continue
                imageable = UsdGeom.Imageable(prim)
                if imageable.ComputeVisibility(time) == UsdGeom.Tokens.invisible:
                    continue
                if imageable.ComputePurpose() == UsdGeom.Tokens.guide:
                    continue
                world = np.array(cache.GetLocalToWorldTransform(prim), dtype=np.float64)
                parts.append(_mesh_part(
                    UsdGeom.Mesh(prim), None if np.array_equal(world, np.eye(4)) else world,
                    time, path))
        except MeshgenError:
            raise
        except Exception as exc:  # Tf.ErrorException (a RuntimeError), or a value's wrong type
            detail = usd_message(exc)
            raise MeshgenError(f"malformed prim ({detail})", file=path, element=where) from None
    if not parts:
        raise MeshgenError("the stage has no Mesh prim to read", file=path)
    default = stage.GetDefaultPrim()
    name = default.GetName() if default else Path(path).stem
    return concatenate([Mesh(*part, finite=False) for part in parts], name=name)
