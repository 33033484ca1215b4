"""OFF keeps float32 positions exactly, at every scale (shortest round-trip decimals)."""

from __future__ import annotations

import numpy as np
import pytest

from meshgen import exporters
from meshgen.mesh import Mesh
from meshgen.shapes import sphere


@pytest.mark.parametrize("scale", [1e-5, 1.0, 3.7e4])
def test_off_round_trip_is_float32_exact(tmp_path, scale):
    base = sphere(1.0, 10, 10)
    mesh = Mesh((base.positions * np.float32(scale)).astype(np.float32), base.triangles)
    path = tmp_path / "s.off"
    exporters.write_mesh(mesh, path)
    back = exporters.read_mesh(path)
    assert np.array_equal(back.positions, mesh.positions)
    assert np.array_equal(back.triangles, mesh.triangles)


def test_off_text_has_one_triangle_per_line(tmp_path):
    mesh = sphere(1.0, 4, 3)
    path = tmp_path / "s.off"
    exporters.write_mesh(mesh, path)
    lines = path.read_text().splitlines()
    assert lines[0] == "OFF"
    assert lines[1] == f"{mesh.vertex_count} {mesh.triangle_count} 0"
    faces = lines[2 + mesh.vertex_count:]
    assert len(faces) == mesh.triangle_count
    assert faces[0] == "3 " + " ".join(str(int(i)) for i in mesh.triangles[0])
    assert all(len(line.split()) == 4 and line.startswith("3 ") for line in faces)
