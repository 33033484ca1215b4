"""Reading a USD stage back into one meshgen Mesh: every visible Mesh prim, in world space."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from pxr import Sdf, Usd, UsdGeom

from meshgen.errors import MeshgenError
from meshgen.geometry import transform_normals
from meshgen.mesh import Mesh, concatenate


def open_stage(path: Path) -> Usd.Stage:
    """Open a stage from disk afresh (a layer still cached from an earlier open is reloaded)."""
    identifier = str(Path(path).resolve())
    try:
        cached = Sdf.Layer.Find(identifier)
        if cached is not None:
            cached.Reload(force=True)
        stage = Usd.Stage.Open(identifier, Usd.Stage.LoadAll)
    except Exception as exc:  # pxr raises Tf.ErrorException, whose text spans many lines
        first = str(exc).strip().splitlines()
        detail = first[-1].strip() if first else type(exc).__name__
        raise MeshgenError(f"not a readable USD file ({detail})", file=path) from None
    if stage is None:
        raise MeshgenError("not a readable USD file", file=path)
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


def _primvar(
    mesh: UsdGeom.Mesh, names: tuple[str, ...], role_type: Sdf.ValueTypeName | None,
    time: Usd.TimeCode,
) -> tuple[np.ndarray, str] | None:
    """(flattened values, interpolation) of the first authored primvar among `names`."""
    api = UsdGeom.PrimvarsAPI(mesh)
    candidates = [api.GetPrimvar(n) for n in names]
    if role_type is not None:
        candidates += [
            pv for pv in api.GetPrimvarsWithValues() if pv.GetTypeName() == role_type
        ]
    for pv in candidates:
        if pv and pv.HasValue():
            value = pv.ComputeFlattened(time)
            if value is None:
                continue
            return np.asarray(value, dtype=np.float32), pv.GetInterpolation()
    return None


def _normals(mesh: UsdGeom.Mesh, time: Usd.TimeCode) -> tuple[np.ndarray, str] | None:
    found = _primvar(mesh, ("normals",), None, time)
    if found is not None:
        return found
    attr = mesh.GetNormalsAttr()
    if attr.HasValue():
        return np.asarray(attr.Get(time), dtype=np.float32), mesh.GetNormalsInterpolation()
    return None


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
    points = np.zeros((0, 3), np.float32) if points is None else np.asarray(points, np.float32)
    counts = np.zeros(0, np.int64) if counts is None else np.asarray(counts, np.int64)
    indices = np.zeros(0, np.int64) if indices is None else np.asarray(indices, np.int64)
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
    normals = _normals(mesh, time)
    uvs = _primvar(mesh, ("st", "st0", "UVMap"), Sdf.ValueTypeNames.TexCoord2fArray, time)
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


def read_stage_mesh(path: Path) -> Mesh:
    """Every visible, non-guide Mesh prim of the stage, triangulated, in world space, merged by
    `meshgen.mesh.concatenate`."""
    stage = open_stage(path)
    time = Usd.TimeCode.EarliestTime()
    cache = UsdGeom.XformCache(time)
    parts = []
    for prim in stage.Traverse(Usd.TraverseInstanceProxies(Usd.PrimDefaultPredicate)):
        if not prim.IsA(UsdGeom.Mesh):
            continue
        imageable = UsdGeom.Imageable(prim)
        if imageable.ComputeVisibility(time) == UsdGeom.Tokens.invisible:
            continue
        if imageable.ComputePurpose() == UsdGeom.Tokens.guide:
            continue
        world = np.array(cache.GetLocalToWorldTransform(prim), dtype=np.float64)
        parts.append(
            _mesh_part(UsdGeom.Mesh(prim), None if np.array_equal(world, np.eye(4)) else world,
                       time, path)
        )
    if not parts:
        raise MeshgenError("the stage has no Mesh prim to read", file=path)
    default = stage.GetDefaultPrim()
    name = default.GetName() if default else Path(path).stem
    return concatenate([Mesh(*part, finite=False) for part in parts], name=name)
