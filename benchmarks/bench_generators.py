"""The primitive generators at about a million vertices vs trimesh.creation and the memory floor.

Baselines, timed in the same run: trimesh.creation's equivalent plus the vertex normals it
does not make (trimesh has no stacks for cones and cylinders and no subdivided box, so
those rows compare unlike work and carry no target), and the memory floor: allocating and
filling as many bytes as the mesh's arrays hold. Targets: the sphere at least 100x faster
than trimesh; every generator within 10x of the floor in time and in peak memory. Every
pair is timed with the same warm-up and repeats, the baseline first.
"""

from __future__ import annotations

import numpy as np
import trimesh

from benchmarks.harness import Result, compare, peak_memory, scaled
from meshgen import box, cone, cylinder, sphere, torus

N = scaled(1000, 20)  # slices and stacks
BOX = scaled(300, 6)  # box divisions
SUBDIVISIONS = scaled(8, 2)


def _trimesh_box():
    mesh = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    for _ in range(SUBDIVISIONS):  # 12 * 4**8 = 786k triangles (ours: 1.08M)
        mesh = mesh.subdivide()
    return mesh.vertex_normals


CASES = [
    (f"sphere {N}x{N}", lambda: sphere(1.0, N, N),
     f"trimesh uv_sphere(count=[{N}, {N}]) + vertex_normals",
     lambda: trimesh.creation.uv_sphere(1.0, count=[N, N]).vertex_normals, 100.0),
    (f"torus {N}x{N}", lambda: torus(1.0, 0.3, N, N),
     f"trimesh torus({N}, {N} sections) + vertex_normals",
     lambda: trimesh.creation.torus(1.0, 0.3, major_sections=N,
                                    minor_sections=N).vertex_normals, None),
    (f"cone {N}x{N}", lambda: cone(1.0, 2.0, N, N),
     f"trimesh cone(sections={N}, no stacks) + vertex_normals",
     lambda: trimesh.creation.cone(1.0, 2.0, sections=N).vertex_normals, None),
    (f"cylinder {N}x{N}", lambda: cylinder(1.0, 2.0, N, N),
     f"trimesh cylinder(sections={N}, no stacks) + vertex_normals",
     lambda: trimesh.creation.cylinder(1.0, 2.0, sections=N).vertex_normals, None),
    (f"box divisions={BOX}", lambda: box(1.0, 1.0, 1.0, BOX),
     f"trimesh box subdivided {SUBDIVISIONS} times + vertex_normals", _trimesh_box, None),
]


def _nbytes(mesh) -> int:
    return sum(a.nbytes for a in (mesh.positions, mesh.normals, mesh.uvs, mesh.triangles))


def run() -> list[Result]:
    results = []
    for subject, make, baseline, make_baseline, target in CASES:
        mesh = make()
        size = _nbytes(mesh)
        label = f"{subject} ({mesh.vertex_count:,} vertices, {size / 2**20:.0f} MiB)"
        ours, theirs = compare(make, make_baseline, repeat=3, warmup=1)
        results.append(Result("generators", label, ours, baseline, theirs, target=target))

        def floor(size=size):
            return np.ones(size, dtype=np.uint8)

        ours, floor_time = compare(make, floor, repeat=5, warmup=1)
        results.append(Result("generators", subject, ours,
                              "memory floor: allocate+fill the same bytes", floor_time,
                              target=0.1))
        results.append(Result("generators", f"{subject} peak memory", peak_memory(make),
                              "memory floor peak", peak_memory(floor), target=0.1, unit="B"))
    return results
