"""The primitive generators at about a million vertices vs trimesh.creation and the memory floor.

Baselines, timed in the same run: trimesh.creation's equivalent plus the vertex normals it
does not make (trimesh has no stacks for cones and cylinders and no subdivided box, so
those rows compare unlike work and carry no target), and the memory floor: allocating and
filling as many bytes as the mesh's arrays hold. Targets: the sphere at least 100x faster
than trimesh; every generator within 10x of the floor in time and in peak memory.
"""

from __future__ import annotations

import numpy as np
import trimesh

from benchmarks.harness import Result, best_time, peak_memory
from meshgen import box, cone, cylinder, sphere, torus


def _trimesh_box():
    mesh = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    for _ in range(8):  # 12 * 4**8 = 786k triangles (ours: 1.08M)
        mesh = mesh.subdivide()
    return mesh.vertex_normals


CASES = [
    ("sphere 1000x1000", lambda: sphere(1.0, 1000, 1000),
     "trimesh uv_sphere(count=[1000, 1000]) + vertex_normals",
     lambda: trimesh.creation.uv_sphere(1.0, count=[1000, 1000]).vertex_normals, 100.0),
    ("torus 1000x1000", lambda: torus(1.0, 0.3, 1000, 1000),
     "trimesh torus(1000, 1000 sections) + vertex_normals",
     lambda: trimesh.creation.torus(1.0, 0.3, major_sections=1000,
                                    minor_sections=1000).vertex_normals, None),
    ("cone 1000x1000", lambda: cone(1.0, 2.0, 1000, 1000),
     "trimesh cone(sections=1000, no stacks) + vertex_normals",
     lambda: trimesh.creation.cone(1.0, 2.0, sections=1000).vertex_normals, None),
    ("cylinder 1000x1000", lambda: cylinder(1.0, 2.0, 1000, 1000),
     "trimesh cylinder(sections=1000, no stacks) + vertex_normals",
     lambda: trimesh.creation.cylinder(1.0, 2.0, sections=1000).vertex_normals, None),
    ("box divisions=300", lambda: box(1.0, 1.0, 1.0, 300),
     "trimesh box subdivided 8 times + vertex_normals", _trimesh_box, None),
]


def _nbytes(mesh) -> int:
    return sum(a.nbytes for a in (mesh.positions, mesh.normals, mesh.uvs, mesh.triangles))


def run() -> list[Result]:
    results = []
    for subject, make, baseline, make_baseline, target in CASES:
        mesh = make()
        size = _nbytes(mesh)
        label = f"{subject} ({mesh.vertex_count:,} vertices, {size / 2**20:.0f} MiB)"
        ours = best_time(make, repeat=5)
        theirs = best_time(make_baseline, repeat=1, warmup=0)
        results.append(Result("generators", label, ours, baseline, theirs, target=target))

        def floor(size=size):
            return np.ones(size, dtype=np.uint8)

        floor_time = best_time(floor, repeat=5)
        results.append(Result("generators", subject, ours,
                              "memory floor: allocate+fill the same bytes", floor_time,
                              target=0.1))
        results.append(Result("generators", f"{subject} peak memory", peak_memory(make),
                              "memory floor peak", peak_memory(floor), target=0.1, unit="B"))
    return results
