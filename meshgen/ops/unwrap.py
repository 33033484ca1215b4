"""`unwrap`: xatlas texture coordinates for a mesh, and a count of the seams that creates."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from meshgen import topology
from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh
from meshgen.ops.weld import vertex_classes


@dataclass(frozen=True)
class UnwrapResult:
    """The unwrapped mesh (or the input, when it had uvs and unwrapping was not forced).

    charts: uv islands; seam_edges: edges that became seams (one edge by position, several
    in the render topology); border_edges: every edge by position that the charts' borders
    follow (seams the input had included); seam_vertices: positions that now carry more than
    one uv.
    """

    mesh: Mesh
    unwrapped: bool
    charts: int = 0
    seam_edges: int = 0
    seam_vertices: int = 0
    border_edges: int = 0
    vertices_before: int = 0
    vertices_after: int = 0


def _chart_count(uv_count: int, triangles: np.ndarray) -> int:
    """Number of uv islands: atlas vertices joined by triangle edges."""
    n, label = topology.components(
        uv_count, np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]]])
    )
    return int(len(np.unique(label[triangles[:, 0]])))


def _unmirrored(uvs: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """`uvs` with every chart whose triangles wind clockwise in uv space flipped in u.

    A chart is a set of atlas vertices joined by triangle edges. Its orientation is the
    sign of its total signed uv area, taken in the mesh's own winding; a mirrored chart
    becomes u -> (u_min + u_max) - u, inside its bounding box (where it may now overlap
    a neighbour nested in a concave chart: `_repacked` places the charts anew). Returns
    `uvs` itself when no chart is mirrored.
    """
    count, label = topology.components(
        len(uvs), np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]]])
    )
    corners = uvs.astype(np.float64)[triangles]
    first, second = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    signed = first[:, 0] * second[:, 1] - first[:, 1] * second[:, 0]
    area = np.bincount(label[triangles[:, 0]], weights=signed, minlength=count)
    mirrored = area < 0
    if not mirrored.any():
        return uvs
    u = uvs[:, 0].astype(np.float64)
    low = np.full(count, np.inf)
    high = np.full(count, -np.inf)
    np.minimum.at(low, label, u)
    np.maximum.at(high, label, u)
    flip = mirrored[label]
    out = uvs.copy()
    out[flip, 0] = (low[label] + high[label] - u)[flip].astype(np.float32)
    return out


def _repacked(uvs: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """`uvs` (charts possibly overlapping) packed anew by xatlas, moved but never mirrored.

    xatlas's packer may mirror a chart when it turns it to fit ("rotate charts"), so the
    charts are packed as they are, only moved and scaled.
    """
    import xatlas

    atlas = xatlas.Atlas()
    atlas.add_uv_mesh(np.ascontiguousarray(uvs, dtype=np.float32),
                      np.ascontiguousarray(triangles, dtype=np.uint32))
    options = xatlas.PackOptions()
    options.rotate_charts = False
    options.rotate_charts_to_axis = False
    atlas.generate(pack_options=options)
    _, indices, packed = atlas[0]
    indices = np.asarray(indices, dtype=np.int64)
    if indices.shape != triangles.shape:
        raise MeshgenError("xatlas changed the triangles it was given; cannot map its uvs back")
    out = np.empty_like(uvs)
    out[triangles.reshape(-1)] = np.asarray(packed, dtype=np.float32)[indices.reshape(-1)]
    return out


def unwrap(mesh: Mesh, force: bool = False) -> UnwrapResult:
    """Texture coordinates from xatlas for a mesh without uvs (or any mesh with `force`).

    xatlas cuts the welded (by position) surface into charts; render vertices are then
    split wherever a chart border runs, and kept split wherever normals already differ.
    xatlas may mirror a chart (its packer turns charts to fit them, and a turn can be a
    reflection); such charts are mirrored back and the atlas packed again without turns,
    so every chart's uvs run counter-clockwise where the mesh's triangles do.
    """
    before = mesh.vertex_count
    if mesh.uvs is not None and not force:
        return UnwrapResult(mesh, False, vertices_before=before, vertices_after=before)
    if mesh.triangle_count == 0:
        raise MeshgenError("cannot unwrap a mesh without triangles")
    if not np.isfinite(mesh.positions).all():
        raise MeshgenError("cannot unwrap a mesh with non-finite positions")
    import xatlas

    welded = mesh.welded()
    vmapping, indices, atlas_uvs = xatlas.parametrize(welded.positions, welded.triangles)
    indices = np.asarray(indices, dtype=np.int64)
    if indices.shape != welded.triangles.shape or not np.array_equal(
        np.asarray(vmapping)[indices], welded.triangles
    ):
        raise MeshgenError("xatlas changed the triangles it was given; cannot map its uvs back")
    uvs = np.asarray(atlas_uvs, dtype=np.float32)
    unmirrored = _unmirrored(uvs, indices)
    if unmirrored is not uvs:
        uvs = _repacked(unmirrored, indices)
    charts = _chart_count(len(uvs), indices)
    # one output vertex per (render vertex class ignoring old uvs, atlas vertex)
    label, rep = vertex_classes(mesh, use_uvs=False)
    corner_class = label[mesh.triangles.reshape(-1).astype(np.int64)]
    corner_atlas = indices.reshape(-1)
    key = corner_class * len(uvs) + corner_atlas
    unique_keys, inverse = np.unique(key, return_inverse=True)
    source = rep[unique_keys // len(uvs)]
    out = Mesh(
        mesh.positions[source],
        inverse.reshape(-1, 3),
        None if mesh.normals is None else mesh.normals[source],
        uvs[unique_keys % len(uvs)],
        name=mesh.name,
        finite=False,
    )
    seams_before = topology.seam_mask(mesh.triangles, welded.triangles)
    seams_after = topology.seam_mask(out.triangles, welded.triangles)
    per_position = np.bincount(np.asarray(vmapping, dtype=np.int64),
                               minlength=len(welded.positions))
    return UnwrapResult(
        out,
        True,
        charts=charts,
        seam_edges=int((seams_after & ~seams_before).sum()),
        seam_vertices=int((per_position > 1).sum()),
        border_edges=int(seams_after.sum()),
        vertices_before=before,
        vertices_after=out.vertex_count,
    )
