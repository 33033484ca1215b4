"""Full validation of the 1000 x 1000 sphere (2 M triangles) against trimesh and pymeshlab.

Subject: `validation.validate` on a fresh mesh (welding included: every run gets a mesh
whose welded topology is not cached yet). Baselines, timed in the same run:
- trimesh: merge_vertices (by position), is_watertight, is_winding_consistent and
  vertex_normals on a fresh Trimesh;
- pymeshlab: get_topological_measures on a fresh MeshSet holding the welded mesh (the
  copy into MeshLab is left out of its time).
Targets: faster than both, and at most 1 s.
"""

from __future__ import annotations

import numpy as np
from meshgen.validation import validate

from benchmarks.harness import Result, best_time
from meshgen.mesh import Mesh
from meshgen.shapes import sphere

BUDGET = 1.0  # seconds for the whole validation


def _pool(make, count: int):
    """A function that returns the next of `count` objects made in advance."""
    items = [make() for _ in range(count)]
    return lambda: items.pop()


def run() -> list[Result]:
    mesh = sphere(1.0, 1000, 1000)
    arrays = (mesh.positions, mesh.triangles, mesh.normals, mesh.uvs)

    repeat, warmup = 3, 1
    fresh = _pool(lambda: Mesh(*arrays, name="sphere"), repeat + warmup)
    report = validate(Mesh(*arrays, name="sphere"))
    if not report.passed(strict=True):
        raise AssertionError(f"the sphere does not validate clean: {report.meshes[0].codes()}")
    ours = best_time(lambda: validate(fresh()), repeat=repeat, warmup=warmup)

    import pymeshlab
    import trimesh

    def trimesh_checks() -> None:
        tm = trimesh.Trimesh(mesh.positions, mesh.triangles, process=False)
        tm.merge_vertices(merge_tex=True, merge_norm=True)
        if not (tm.is_watertight and tm.is_winding_consistent):
            raise AssertionError("trimesh does not find the sphere watertight")
        tm.vertex_normals  # noqa: B018  (a cached property: computing it is the point)

    tm_time = best_time(trimesh_checks, repeat=2, warmup=0)

    welded = mesh.welded()

    def meshset() -> pymeshlab.MeshSet:
        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(welded.positions.astype(np.float64),
                                   welded.triangles.astype(np.int32)))
        return ms

    sets = _pool(meshset, 2)
    ml_time = best_time(lambda: sets().get_topological_measures(), repeat=2, warmup=0)

    subject = f"validate sphere 1000x1000 ({mesh.triangle_count / 1e6:.1f} M triangles)"
    return [
        Result("validation", subject, ours,
               "trimesh merge+watertight+winding+normals", tm_time, target=1.0),
        Result("validation", subject, ours,
               "pymeshlab get_topological_measures", ml_time, target=1.0),
        Result("validation", subject, ours, f"budget {BUDGET:g} s", BUDGET, target=1.0),
    ]
