"""glTF: a 1M-vertex mesh to .glb, against trimesh's GLB export and a raw write of the same bytes.

All three go through meshgen.fileio.atomic_output (temporary file, fsync, rename), so the
comparison is of the encoding, not of how safely the bytes reach the disk. trimesh is
given the same arrays (positions, normals, uvs, triangles) with process=False. The raw
write is of meshgen's own output bytes, read into memory beforehand.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from meshgen.exporters import gltf

from benchmarks.harness import Result, best_time
from meshgen.fileio import atomic_output
from meshgen.shapes import sphere


def run() -> list[Result]:
    import trimesh

    mesh = sphere(1.0, 999, 999)  # 999,998 vertices, 1,994,004 triangles
    label = f"{mesh.vertex_count / 1e6:.1f}M vertices"
    with tempfile.TemporaryDirectory() as folder:
        ours_path = Path(folder) / "meshgen.glb"
        other_path = Path(folder) / "trimesh.glb"
        raw_path = Path(folder) / "raw.glb"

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
            with atomic_output(other_path, "wb") as handle:
                handle.write(data)

        ours()
        data = ours_path.read_bytes()

        def raw() -> None:
            with atomic_output(raw_path, "wb") as handle:
                handle.write(data)

        # alternate the two fast ones so that a slow spell of the disk hits both alike
        ours_time = raw_time = float("inf")
        for _ in range(7):
            ours_time = min(ours_time, best_time(ours, repeat=1, warmup=0))
            raw_time = min(raw_time, best_time(raw, repeat=1, warmup=0))
        trimesh_time = best_time(with_trimesh, repeat=3)
    subject = f"meshgen .glb ({label})"
    return [
        Result("gltf", subject, ours_time, "trimesh export_glb", trimesh_time, target=2.0),
        Result("gltf", subject, ours_time, "raw write of the same bytes", raw_time,
               target=1 / 1.5),
    ]
