"""Scene reading against the stdlib's unsafe ElementTree, and vectorized path sampling
against a per-sample loop of the Catmull-Rom formula."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
from meshgen.scenes import CatmullRomPath, read_scene
from meshgen.scenes.transforms import CATMULL_ROM

from benchmarks.harness import Result, compare, scaled

COURSE = Path(__file__).resolve().parents[1] / "tests" / "data" / "course-scenes"
SCENE = COURSE / "phase4_pereiramarco_solar_system.xml"  # the largest course file


def _loop_positions(points: np.ndarray, period: float, times: np.ndarray) -> np.ndarray:
    # the baseline: what an engine does per frame, one time value at a time
    n = len(points)
    out = np.empty((len(times), 3))
    for k, t in enumerate(times):
        g = (t / period) % 1.0 * n
        i = min(int(g), n - 1)
        u = g - i
        controls = points[[(i - 1) % n, i, (i + 1) % n, (i + 2) % n]]
        out[k] = np.array([u**3, u**2, u, 1.0]) @ CATMULL_ROM @ controls
    return out


def _siblings(folder: Path, n: int) -> Path:
    """A scene of n sibling groups of one model each (every group derives the same name)."""
    path = folder / f"siblings_{n}.xml"
    body = "<group><models><model file='a.3d'/></models></group>" * n
    path.write_text(f"<scene>{body}</scene>", encoding="utf-8")
    return path


def _linearity() -> Result:
    # ten reads of a 2,000-sibling scene against one read of 20,000: about 1x if reading is
    # linear in the siblings, about 0.1x if it is quadratic (as unique naming once was)
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        small_n = scaled(2_000, 20)
        small = _siblings(Path(folder), small_n)
        large = _siblings(Path(folder), 10 * small_n)

        def ten_small() -> None:
            for _ in range(10):
                read_scene(small)

        # both sides alike: the same warm-up and repeats, the baseline first
        one_large, ten_smalls = compare(lambda: read_scene(large), ten_small, repeat=3)
    return Result("scenes", f"read_scene of {10 * small_n:,} sibling groups", one_large,
                  f"10 x read_scene of {small_n:,} sibling groups", ten_smalls, target=0.5)


def run() -> list[Result]:
    read, stdlib = compare(lambda: read_scene(SCENE), lambda: ET.parse(SCENE), repeat=5)
    rng = np.random.default_rng(1)
    points = rng.normal(size=(36, 3)) * 50
    path = CatmullRomPath(points, 14.0)
    count = scaled(20_000, 200)
    times = np.linspace(0.0, 28.0, count)
    vectorized, looped = compare(lambda: path.position(times),
                                 lambda: _loop_positions(points, 14.0, times), repeat=3)
    if not np.allclose(path.position(times), _loop_positions(points, 14.0, times)):
        raise AssertionError("vectorized path positions differ from the per-sample formula")
    lines = len(SCENE.read_text().splitlines())
    return [
        Result("scenes", f"read_scene {SCENE.name} ({lines} lines: safe, lines, warnings)",
               read, "xml.etree.ElementTree.parse (unsafe, no lines)", stdlib, target=0.05),
        Result("scenes", f"CatmullRomPath.position at {count:,} times", vectorized,
               "per-sample loop of the same formula", looped, target=20.0),
        _linearity(),
    ]
