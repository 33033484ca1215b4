"""`.3d` write and read of the 1000 x 1000 sphere against np.savetxt / np.loadtxt of its numbers."""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
from meshgen.exporters.threed import read_threed, write_threed

from benchmarks.harness import Result, best_time
from meshgen import sphere


def _savetxt(mesh, folder: Path) -> None:
    # the baseline: each array in its own file, floats as %.9g (the shortest printf
    # format that is lossless for float32), indices as integers, three to a line
    np.savetxt(folder / "triangles.txt", mesh.triangles, fmt="%d", delimiter=",")
    np.savetxt(folder / "positions.txt", mesh.positions, fmt="%.9g")
    np.savetxt(folder / "normals.txt", mesh.normals, fmt="%.9g")
    np.savetxt(folder / "uvs.txt", mesh.uvs, fmt="%.9g")


def _loadtxt(folder: Path) -> tuple[np.ndarray, ...]:
    return (
        np.loadtxt(folder / "triangles.txt", dtype=np.uint32, delimiter=","),
        np.loadtxt(folder / "positions.txt", dtype=np.float32),
        np.loadtxt(folder / "normals.txt", dtype=np.float32),
        np.loadtxt(folder / "uvs.txt", dtype=np.float32),
    )


def _same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and np.array_equal(a.view(np.uint32), b.view(np.uint32))


def run() -> list[Result]:
    mesh = sphere(1.0, 1000, 1000)
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        target = folder / "sphere.3d"
        write = best_time(lambda: write_threed(mesh, target), repeat=3)
        read = best_time(lambda: read_threed(target), repeat=3)
        back = read_threed(target)
        lossless = all(
            _same_bits(getattr(back, name), getattr(mesh, name))
            for name in ("positions", "normals", "uvs", "triangles")
        )
        if not lossless:
            raise AssertionError(".3d round trip of the sphere is not bit-identical")
        save = best_time(lambda: _savetxt(mesh, folder), repeat=1, warmup=0)
        load = best_time(lambda: _loadtxt(folder), repeat=1, warmup=0)
        arrays = _loadtxt(folder)
        baseline_lossless = all(
            _same_bits(a, b)
            for a, b in zip(arrays, (mesh.triangles, mesh.positions, mesh.normals, mesh.uvs))
        )
        size = target.stat().st_size
        baseline_size = sum(p.stat().st_size for p in folder.glob("*.txt"))
    note = f" ({size / 2**20:.0f} MiB, lossless)"
    base_note = f" ({baseline_size / 2**20:.0f} MiB, lossless: {baseline_lossless})"
    return [
        Result("threed", "write_threed sphere 1000x1000" + note, write,
               "np.savetxt %.9g" + base_note, save, target=4.0),
        Result("threed", "read_threed sphere 1000x1000", read,
               "np.loadtxt", load, target=2.0),
    ]
