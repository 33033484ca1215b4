"""Fuzzing every readable format: a mutated file reads as a valid Mesh or gives MeshgenError.

Valid files of each format (written by meshgen, plus ASCII PLY and STL) are changed by
hypothesis (bytes flipped, zeroed, cut off, inserted; JSON values swapped for hostile
ones) and read through the public registry. Anything else (an internal error, a warning
that would reach the terminal) fails. Bounded by max_examples so the suite stays fast.
"""

from __future__ import annotations

import json
import tempfile
import warnings
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from meshgen import exporters
from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh
from meshgen.shapes import box
from tests.exporters._hostile_support import ASCII_PLY

WRITTEN = (".3d", ".glb", ".gltf", ".usda", ".usdc", ".usdz", ".obj", ".stl", ".ply", ".off")


ASCII_STL = b"""solid t
facet normal 0 0 1
outer loop
vertex 0 0 0
vertex 1 0 0
vertex 0 1 0
endloop
endfacet
endsolid t
"""

HOSTILE_VALUES = [None, [], {}, "abc", -5, 0, 1e400, -1e400, 2**64, True, [5126], [1, 2, 3],
                  {"count": 1}, 0.5, 200_000_000, "../../../../etc/passwd", "/dev/zero"]


def _seeds() -> dict[str, dict[str, bytes]]:
    """Per case, the files of one valid asset: {file name: bytes}, the first one is read."""
    mesh = box(1.0, 2.0, 3.0)
    seeds: dict[str, dict[str, bytes]] = {}
    with tempfile.TemporaryDirectory() as folder:
        for ext in WRITTEN:
            path = Path(folder) / f"m{ext}"
            exporters.write_mesh(mesh, path)
            files = {path.name: path.read_bytes()}
            if ext == ".gltf":
                files["m.bin"] = (Path(folder) / "m.bin").read_bytes()
            seeds[ext] = files
    seeds["ascii.ply"] = {"m.ply": ASCII_PLY}
    seeds["ascii.stl"] = {"m.stl": ASCII_STL}
    return seeds


SEEDS = _seeds()


def _swap_json(data: bytes, picks: list[int], value: object) -> bytes:
    """The JSON text with one value (chosen by `picks` down the tree) replaced by `value`."""
    doc = json.loads(data)
    node = doc
    for pick in picks:
        children = (list(node) if isinstance(node, list) else
                    list(node.values()) if isinstance(node, dict) else [])
        if not children:
            break
        key = pick % len(children)
        target = key if isinstance(node, list) else list(node)[key]
        child = node[target]
        if not isinstance(child, (list, dict)) or not child or pick % 3 == 0:
            node[target] = value
            return json.dumps(doc).encode()
        node = child
    return json.dumps(value).encode() if node is doc else json.dumps(doc).encode()


mutation = st.one_of(
    st.tuples(st.just("flip"), st.integers(0, 1 << 30), st.integers(1, 255)),
    st.tuples(st.just("zero"), st.integers(0, 1 << 30), st.integers(1, 64)),
    st.tuples(st.just("cut"), st.integers(0, 1 << 30), st.just(0)),
    st.tuples(st.just("insert"), st.integers(0, 1 << 30), st.binary(min_size=1, max_size=8)),
    st.tuples(st.just("json"), st.lists(st.integers(0, 50), min_size=1, max_size=6),
              st.sampled_from(HOSTILE_VALUES)),
)


def _mutate(data: bytes, change: tuple) -> bytes:
    kind, where, what = change
    if kind == "json":
        try:
            return _swap_json(data, where, what)
        except ValueError:  # not JSON: fall back to a byte flip
            kind, where, what = "flip", where[0], 0x20
    if not data:
        return data
    at = where % len(data)
    if kind == "flip":
        return data[:at] + bytes([data[at] ^ what]) + data[at + 1:]
    if kind == "zero":
        return data[:at] + bytes(min(what, len(data) - at)) + data[at + what:]
    if kind == "cut":
        return data[:at]
    return data[:at] + what + data[at:]


def _check_outcome(path: Path) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a warning would reach the user's terminal
        try:
            mesh = exporters.read_mesh(path)
        except MeshgenError as exc:
            assert exc.file is not None or str(path) in str(exc), str(exc)
            return
    assert isinstance(mesh, Mesh)
    assert mesh.positions.shape[1] == 3
    if mesh.triangle_count:
        assert int(mesh.triangles.max()) < mesh.vertex_count
    for array in (mesh.normals, mesh.uvs):
        assert array is None or len(array) == mesh.vertex_count


@pytest.mark.parametrize("case", list(SEEDS))
@settings(max_examples=60, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(changes=st.lists(mutation, min_size=1, max_size=3), target=st.integers(0, 1))
def test_a_mutated_file_reads_as_a_mesh_or_gives_meshgen_error(case, changes, target):
    files = SEEDS[case]
    names = list(files)
    victim = names[target % len(names)]
    with tempfile.TemporaryDirectory() as folder:
        for name, data in files.items():
            if name == victim:
                for change in changes:
                    data = _mutate(data, change)
            (Path(folder) / name).write_bytes(data)
        _check_outcome(Path(folder) / names[0])


def test_the_seeds_read_unmutated():
    with tempfile.TemporaryDirectory() as folder:
        for case, files in SEEDS.items():
            for name, data in files.items():
                (Path(folder) / name).write_bytes(data)
            mesh = exporters.read_mesh(Path(folder) / next(iter(files)))
            assert mesh.triangle_count in (1, 12), case
            assert np.isfinite(mesh.positions).all()
