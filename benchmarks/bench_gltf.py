"""glTF: a 1M-vertex mesh to .glb, against trimesh's GLB export, bare pygltflib and a raw write.

All four go through meshgen.fileio.atomic_output (temporary file, fsync, rename), so the
comparison is of the encoding, not of how safely the bytes reach the disk. trimesh is
given the same arrays (positions, normals, uvs, triangles) with process=False; the bare
pygltflib side packs the same four arrays into one buffer with the accessors a viewer
needs (POSITION with its bounds, NORMAL, TEXCOORD_0, the indices) and saves the GLB. The
raw write is of meshgen's own output bytes, read into memory beforehand. All are run
round by round with the same warm-up and repeats, the baselines first in each round.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
from meshgen.exporters import gltf

from benchmarks.harness import Result, interleaved, scaled
from meshgen.fileio import atomic_output
from meshgen.shapes import sphere


def bare_pygltflib_glb(positions, normals, uvs, triangles) -> bytes:
    """The GLB of one indexed triangle mesh, written with pygltflib's dataclasses only."""
    import pygltflib as g

    blobs = [np.ascontiguousarray(a).tobytes() for a in (positions, normals, uvs, triangles)]
    offsets = np.cumsum([0] + [len(b) for b in blobs])
    views = [
        g.BufferView(buffer=0, byteOffset=int(offsets[k]), byteLength=len(blobs[k]),
                     target=g.ARRAY_BUFFER if k < 3 else g.ELEMENT_ARRAY_BUFFER)
        for k in range(4)
    ]
    accessors = [
        g.Accessor(bufferView=0, componentType=g.FLOAT, count=len(positions), type=g.VEC3,
                   min=positions.min(axis=0).tolist(), max=positions.max(axis=0).tolist()),
        g.Accessor(bufferView=1, componentType=g.FLOAT, count=len(normals), type=g.VEC3),
        g.Accessor(bufferView=2, componentType=g.FLOAT, count=len(uvs), type=g.VEC2),
        g.Accessor(bufferView=3, componentType=g.UNSIGNED_INT, count=triangles.size,
                   type=g.SCALAR),
    ]
    primitive = g.Primitive(attributes=g.Attributes(POSITION=0, NORMAL=1, TEXCOORD_0=2),
                            indices=3)
    document = g.GLTF2(
        scene=0, scenes=[g.Scene(nodes=[0])], nodes=[g.Node(mesh=0)],
        meshes=[g.Mesh(primitives=[primitive])], accessors=accessors, bufferViews=views,
        buffers=[g.Buffer(byteLength=int(offsets[-1]))],
    )
    document.set_binary_blob(b"".join(blobs))
    return b"".join(document.save_to_bytes())


def run() -> list[Result]:
    import pygltflib  # noqa: F401  (library imports are outside every timing)
    import trimesh

    n = scaled(999, 19)
    mesh = sphere(1.0, n, n)  # 999,998 vertices, 1,994,004 triangles at full size
    label = f"{mesh.vertex_count / 1e6:.1f}M vertices"
    with tempfile.TemporaryDirectory() as folder:
        ours_path = Path(folder) / "meshgen.glb"

        def ours() -> None:
            gltf.write_mesh(mesh, ours_path)

        def with_trimesh() -> None:
            tm = trimesh.Trimesh(
                vertices=mesh.positions,
                faces=mesh.triangles,
                vertex_normals=mesh.normals,
                visual=trimesh.visual.TextureVisuals(uv=mesh.uvs),
                process=False,
            )
            data = trimesh.exchange.gltf.export_glb(trimesh.Scene(tm), include_normals=True)
            with atomic_output(Path(folder) / "trimesh.glb", "wb") as handle:
                handle.write(data)

        def with_pygltflib() -> None:
            data = bare_pygltflib_glb(mesh.positions, mesh.normals, mesh.uvs, mesh.triangles)
            with atomic_output(Path(folder) / "pygltflib.glb", "wb") as handle:
                handle.write(data)

        ours()
        data = ours_path.read_bytes()

        def raw() -> None:
            with atomic_output(Path(folder) / "raw.glb", "wb") as handle:
                handle.write(data)

        trimesh_time, pygltflib_time, raw_time, ours_time = interleaved(
            [with_trimesh, with_pygltflib, raw, ours], repeat=5, warmup=1)
        back = gltf.read_mesh(Path(folder) / "pygltflib.glb")
        if back.vertex_count != mesh.vertex_count or back.triangle_count != mesh.triangle_count:
            raise AssertionError("the bare pygltflib GLB does not hold the mesh")
    subject = f"meshgen .glb ({label})"
    return [
        Result("gltf", subject, ours_time, "trimesh export_glb", trimesh_time, target=2.0),
        Result("gltf", subject, ours_time, "bare pygltflib GLB of the same arrays",
               pygltflib_time),
        Result("gltf", subject, ours_time, "raw write of the same bytes", raw_time,
               target=1 / 1.5),
    ]
