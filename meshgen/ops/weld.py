"""`weld`: merge render vertices whose position, normal and uv all agree, so seams survive."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from meshgen import welding
from meshgen.errors import ParameterError
from meshgen.mesh import Mesh

#: default tolerances for normals (unit vector components) and uvs
NORMAL_TOLERANCE = 1e-3
UV_TOLERANCE = 1e-6


@dataclass(frozen=True)
class WeldResult:
    """The welded mesh and how many vertices were merged away."""

    mesh: Mesh
    merged: int


def _scaled(values: np.ndarray, tolerance: float) -> np.ndarray:
    """Values in units of their tolerance, so that "close" means within 1 in every column."""
    return np.asarray(values, dtype=np.float64) / tolerance


def vertex_classes(
    mesh: Mesh,
    tolerance: float | None = None,
    normal_tolerance: float = NORMAL_TOLERANCE,
    uv_tolerance: float = UV_TOLERANCE,
    *,
    use_normals: bool = True,
    use_uvs: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """Class of each vertex (attributes agree within tolerance) and the first vertex of each.

    Returns (labels (N,) int64 numbered by first appearance, representatives (K,) int64).
    Two vertices are close when every position, normal and uv component differs by at most
    its tolerance; classes are the connected groups of close vertices, found by
    `meshgen.welding` (the welding `Mesh.welded` does on positions alone, so no cell
    border keeps two close vertices apart). Non-finite vertices never merge.
    """
    tol = mesh.default_weld_tolerance() if tolerance is None else float(tolerance)
    for name, value in (("tolerance", tol), ("normal tolerance", normal_tolerance),
                        ("uv tolerance", uv_tolerance)):
        if not (np.isfinite(value) and value > 0):
            raise ParameterError(f"weld {name} must be a finite number > 0, got {value}")
    n = mesh.vertex_count
    if n == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    columns = [_scaled(mesh.positions, tol)]
    if use_normals and mesh.normals is not None:
        columns.append(_scaled(mesh.normals, normal_tolerance))
    if use_uvs and mesh.uvs is not None:
        columns.append(_scaled(mesh.uvs, uv_tolerance))
    _, label = welding.close_classes(np.concatenate(columns, axis=1))
    # renumber classes by first appearance so the welded mesh keeps the input's vertex order
    _, representative = np.unique(label, return_index=True)
    order = np.argsort(representative, kind="stable")
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    return rank[label], representative[order]


def weld(
    mesh: Mesh,
    tolerance: float | None = None,
    normal_tolerance: float = NORMAL_TOLERANCE,
    uv_tolerance: float = UV_TOLERANCE,
) -> WeldResult:
    """Merge vertices whose positions (within `tolerance`, default 1e-6 of the diagonal),
    normals and uvs all agree; the first of each group is kept, triangles are reindexed."""
    labels, keep = vertex_classes(mesh, tolerance, normal_tolerance, uv_tolerance)
    if len(keep) == mesh.vertex_count:
        return WeldResult(mesh, 0)
    welded = Mesh(
        mesh.positions[keep],
        labels[mesh.triangles.astype(np.int64)],
        None if mesh.normals is None else mesh.normals[keep],
        None if mesh.uvs is None else mesh.uvs[keep],
        name=mesh.name,
        finite=False,
    )
    return WeldResult(welded, mesh.vertex_count - len(keep))
