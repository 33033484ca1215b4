"""Validation of the 1000 x 1000 sphere (2 M triangles) against trimesh and pymeshlab.

In process: `validation.validate` on a fresh mesh (welding included: every run gets a
mesh whose welded topology is not cached yet), against
- trimesh: on a fresh Trimesh of the same arrays, the stored normals checked against the
  faces (each corner's normal on the face's side), then merge_vertices (by position),
  is_watertight and is_winding_consistent;
- pymeshlab: get_topological_measures on a fresh MeshSet holding the welded mesh (the
  copy into MeshLab is left out of its time).
Both baselines run first, with the same warm-up and repeats, before validation has run in
the process (it tunes glibc's allocator for its temporaries, which would stay tuned).
validate does more than either (UVs, degenerate and duplicate triangles, ...).

End to end, each a fresh process, wall clock: `meshgen validate big.3d` against a Python
script that loads the same mesh from a binary .ply with trimesh and runs those checks.

Targets: faster than each baseline; the in-process validation at most 1 s.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

from benchmarks.bench_startup import meshgen_command
from benchmarks.harness import Result, measure, scaled, time_commands
from meshgen.mesh import Mesh
from meshgen.shapes import sphere

BUDGET = 1.0  # seconds for the whole validation

#: the trimesh side of the end-to-end row (argv[1]: the .ply file)
TRIMESH_SCRIPT = """
import sys
import numpy as np
import trimesh
tm = trimesh.load(sys.argv[1], process=False)
agree = all((np.einsum("ij,ij->i", tm.vertex_normals[tm.faces[:, k]], tm.face_normals) > 0).all()
            for k in range(3))
tm.merge_vertices(merge_tex=True, merge_norm=True)
ok = agree and tm.is_watertight and tm.is_winding_consistent
sys.exit(0 if ok else 1)
"""


def _pool(make, count: int):
    """A function that returns the next of `count` objects made in advance."""
    items = [make() for _ in range(count)]
    return lambda: items.pop()


def _trimesh_checks(mesh: Mesh) -> None:
    import trimesh

    tm = trimesh.Trimesh(mesh.positions, mesh.triangles, process=False)
    normals = mesh.normals
    if not all((np.einsum("ij,ij->i", normals[tm.faces[:, k]], tm.face_normals) > 0).all()
               for k in range(3)):
        raise AssertionError("trimesh finds normals that disagree with the sphere's faces")
    tm.merge_vertices(merge_tex=True, merge_norm=True)
    if not (tm.is_watertight and tm.is_winding_consistent):
        raise AssertionError("trimesh does not find the sphere watertight")


def run() -> list[Result]:
    import pymeshlab
    import trimesh  # noqa: F401  (library imports are outside both timings)

    size = scaled(1000, 20)
    mesh = sphere(1.0, size, size)
    arrays = (mesh.positions, mesh.triangles, mesh.normals, mesh.uvs)
    repeat, warmup = 3, 1

    welded = mesh.welded()

    def meshset() -> pymeshlab.MeshSet:
        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(welded.positions.astype(np.float64),
                                   welded.triangles.astype(np.int32)))
        return ms

    # the baselines first: nothing of validation's has run in this process yet
    tm_time = measure(lambda: _trimesh_checks(Mesh(*arrays)), repeat, warmup)
    sets = _pool(meshset, repeat + warmup)
    ml_time = measure(lambda: sets().get_topological_measures(), repeat, warmup)

    from meshgen.validation import validate

    fresh = _pool(lambda: Mesh(*arrays, name="sphere"), repeat + warmup)
    ours = measure(lambda: validate(fresh()), repeat, warmup)
    report = validate(Mesh(*arrays, name="sphere"))
    if not report.passed(strict=True):
        raise AssertionError(f"the sphere does not validate clean: {report.meshes[0].codes()}")

    with tempfile.TemporaryDirectory() as tmp:
        from meshgen import exporters

        big_3d, big_ply = Path(tmp) / "big.3d", Path(tmp) / "big.ply"
        exporters.write_mesh(mesh, big_3d)
        exporters.write_mesh(mesh, big_ply)
        cli, with_trimesh = time_commands(
            [[meshgen_command(), "validate", str(big_3d)],
             [sys.executable, "-c", TRIMESH_SCRIPT, str(big_ply)]],
            repeat=3, warmup=1,
        )

    subject = f"validate sphere {size}x{size} ({mesh.triangle_count / 1e6:.1f} M triangles)"
    return [
        Result("validation", subject, ours,
               "trimesh normals+merge+watertight+winding", tm_time, target=1.0),
        Result("validation", subject, ours,
               "pymeshlab get_topological_measures", ml_time, target=1.0),
        Result.budget("validation", subject, ours, BUDGET),
        Result("validation", "meshgen validate big.3d (CLI, whole process)", cli,
               "trimesh load big.ply + the same checks (whole process)", with_trimesh,
               target=1.0),
    ]
