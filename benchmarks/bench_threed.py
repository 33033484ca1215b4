"""`.3d` write and read of the 1000 x 1000 sphere against text-number libraries and NumPy.

Baselines, each given the mesh's four arrays as separate files of the same numbers (three
indices, three or two floats to a line) and the same warm-up and repeats as meshgen:
- writing: pyarrow's CSV writer (float32 in shortest digits, like ours), and np.savetxt
  with %.9g (the shortest printf format that is lossless for float32);
- reading: pandas' C parser (float64, then float32) and np.loadtxt, each in a fresh
  interpreter of its own (harness.InChild), so that neither shares a process, its heap
  or its allocator settings with meshgen's reads.
Every write goes through meshgen.fileio.atomic_output (temporary file, fsync, rename), as
write_threed does; the library rows run round by round, baseline first, so that a slow
spell of the machine hits both sides alike, and each NumPy row times meshgen's side again
with that row's repeats. Rows give MB/s of the .3d file. Targets: writing at least as
fast as pyarrow and 4x np.savetxt; reading at least as fast as pandas and 2x np.loadtxt.
"""

from __future__ import annotations

import inspect
import tempfile
from pathlib import Path

import numpy as np
from meshgen.exporters.threed import read_threed, write_threed

from benchmarks.harness import InChild, Result, compare, interleaved, scaled
from meshgen import sphere
from meshgen.fileio import atomic_output

NAMES = ("triangles", "positions", "normals", "uvs")


def _arrays(mesh) -> tuple[np.ndarray, ...]:
    return mesh.triangles, mesh.positions, mesh.normals, mesh.uvs


def _savetxt(mesh, folder: Path) -> None:
    for name, array in zip(NAMES, _arrays(mesh)):
        with atomic_output(folder / f"{name}.txt", "wb") as handle:
            if name == "triangles":
                np.savetxt(handle, array, fmt="%d", delimiter=",")
            else:
                np.savetxt(handle, array, fmt="%.9g")


def _loadtxt(folder: Path) -> tuple[np.ndarray, ...]:
    return tuple(
        np.loadtxt(folder / f"{name}.txt", dtype=np.uint32 if name == "triangles" else
                   np.float32, delimiter="," if name == "triangles" else None)
        for name in NAMES
    )


def _arrow_write(mesh, folder: Path) -> None:
    import pyarrow as pa
    import pyarrow.csv as csv

    for name, array in zip(NAMES, _arrays(mesh)):
        table = pa.table({str(j): array[:, j] for j in range(array.shape[1])})
        options = csv.WriteOptions(include_header=False, quoting_style="none",
                                   delimiter="," if name == "triangles" else " ")
        sink = pa.BufferOutputStream()
        csv.write_csv(table, sink, options)
        with atomic_output(folder / f"{name}.csv", "wb") as handle:
            handle.write(sink.getvalue())


def _pandas_read(folder: Path) -> tuple[np.ndarray, ...]:
    import pandas as pd

    return tuple(
        pd.read_csv(folder / f"{name}.csv", header=None, engine="c",
                    sep="," if name == "triangles" else " ",
                    dtype=np.uint32 if name == "triangles" else np.float64)
        .to_numpy().astype(np.uint32 if name == "triangles" else np.float32)
        for name in NAMES
    )


def _same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and np.array_equal(a.view(np.uint32), b.view(np.uint32))


def _lossless(arrays, mesh) -> bool:
    return all(_same_bits(a, b) for a, b in zip(arrays, _arrays(mesh)))


def _child_setup(folder: Path, *functions) -> str:
    """What a baseline's own interpreter runs first: its imports, its functions, `folder`."""
    return "\n".join(["import numpy as np", "from pathlib import Path",
                      f"NAMES = {NAMES!r}", f"folder = Path({str(folder)!r})",
                      *(inspect.getsource(fn) for fn in functions)])


def run() -> list[Result]:
    import pyarrow.csv  # noqa: F401  (library imports are nobody's time: both sides load before)

    size = scaled(1000, 20)
    mesh = sphere(1.0, size, size)
    repeat, warmup = 2, 1
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        target = folder / "sphere.3d"
        # the library rows round by round (baseline first): a slow spell of this machine
        # hits both sides alike
        arrow_write, write = interleaved([lambda: _arrow_write(mesh, folder),
                                          lambda: write_threed(mesh, target)], 5, warmup)
        write_again, savetxt = compare(lambda: write_threed(mesh, target),
                                       lambda: _savetxt(mesh, folder), repeat, warmup)
        setup = _child_setup(folder, _pandas_read, _loadtxt)
        with InChild(setup + "\nimport pandas", "_pandas_read(folder)") as pandas_child:
            _, read = interleaved([pandas_child, lambda: read_threed(target)], 7, warmup)
            pandas_read = pandas_child.timing(len(read.runs))
        with InChild(setup, "_loadtxt(folder)") as loadtxt_child:
            _, read_again = interleaved([loadtxt_child, lambda: read_threed(target)], repeat,
                                        warmup)
            loadtxt = loadtxt_child.timing(len(read_again.runs))
        if not _lossless(_arrays(read_threed(target)), mesh):
            raise AssertionError(".3d round trip of the sphere is not bit-identical")
        lossless = {"pandas": _lossless(_pandas_read(folder), mesh),
                    "loadtxt": _lossless(_loadtxt(folder), mesh)}
        size_3d = target.stat().st_size
        text_size = {ext: sum(p.stat().st_size for p in folder.glob(f"*.{ext}"))
                     for ext in ("csv", "txt")}

    def rate(timing) -> str:
        return f"{size_3d / timing.best / 1e6:.0f} MB/s"

    name = f"sphere {size}x{size} ({size_3d / 2**20:.0f} MiB)"
    csv_note = f"{text_size['csv'] / 2**20:.0f} MiB"
    txt_note = f"{text_size['txt'] / 2**20:.0f} MiB"
    return [
        Result("threed", f"write_threed {name}, {rate(write)}", write,
               f"pyarrow write_csv of the same numbers ({csv_note})", arrow_write, target=1.0),
        Result("threed", f"write_threed {name}", write_again,
               f"np.savetxt %.9g ({txt_note})", savetxt, target=4.0),
        Result("threed", f"read_threed {name}, {rate(read)} (lossless)", read,
               f"pandas read_csv, C parser (lossless: {lossless['pandas']})", pandas_read,
               target=1.0),
        Result("threed", f"read_threed {name}", read_again,
               f"np.loadtxt (lossless: {lossless['loadtxt']})", loadtxt, target=2.0),
    ]
