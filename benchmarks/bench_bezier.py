"""Bezier tessellation: the vectorized teapot against per-sample Python evaluation, same run.

Each pair is timed with the same warm-up and repeats, the baseline first; the 1 s bound
of the issue is a budget row (a target), not a comparison.
"""

from __future__ import annotations

import numpy as np

from benchmarks.harness import Result, compare, scaled
from meshgen.bezier import BEZIER_MATRIX, teapot, teapot_patches

TOPIC = "bezier"


def per_sample_python(patches: np.ndarray, points: np.ndarray, level: int) -> tuple:
    """The same formula one sample at a time, as a direct port of the seed would do it:
    per patch G = M P M^T, per sample p = U G V^T, P_u, P_v, their cross product, the uv,
    and per quad its two triangles."""
    m = BEZIER_MATRIX
    side = level + 1
    positions, normals, uvs, triangles = [], [], [], []
    for number, patch in enumerate(patches):
        grid = points[patch].reshape(4, 4, 3)
        g = [m @ grid[:, :, c] @ m.T for c in range(3)]
        for i in range(side):
            u = i / level
            U, dU = np.array([u**3, u**2, u, 1.0]), np.array([3 * u**2, 2 * u, 1.0, 0.0])
            for j in range(side):
                v = j / level
                V, dV = np.array([v**3, v**2, v, 1.0]), np.array([3 * v**2, 2 * v, 1.0, 0.0])
                positions.append([U @ gc @ V for gc in g])
                du = np.array([dU @ gc @ V for gc in g])
                dv = np.array([U @ gc @ dV for gc in g])
                n = np.cross(dv, du)
                length = np.linalg.norm(n)
                normals.append(n / length if length > 0 else np.array([0.0, 0.0, 1.0]))
                uvs.append([1 - v, 1 - u])
        base = number * side * side
        for i in range(level):
            for j in range(level):
                a = base + i * side + j
                triangles.append([a, a + side + 1, a + side])
                triangles.append([a, a + 1, a + side + 1])
    return (
        np.array(positions, dtype=np.float32),
        np.array(normals, dtype=np.float32),
        np.array(uvs, dtype=np.float32),
        np.array(triangles, dtype=np.uint32),
    )


def memory_floor(vertices: int, triangles: int) -> None:
    """Write every byte of a mesh of this size once: no code producing it can beat this."""
    for shape, dtype in (
        ((vertices, 3), np.float32),
        ((vertices, 3), np.float32),
        ((vertices, 2), np.float32),
        ((triangles, 3), np.uint32),
    ):
        np.empty(shape, dtype=dtype).fill(1)


def run() -> list[Result]:
    """Teapot at levels 16, 64, 256 against the per-sample baseline timed in this run."""
    patches, points = teapot_patches()
    results = []
    for level, target in scaled(((16, None), (64, 50.0)), ((2, None), (4, 50.0))):
        fast, slow = compare(lambda level=level: teapot(level),
                             lambda level=level: per_sample_python(patches, points, level),
                             repeat=2, warmup=1)
        triangles = teapot(level).triangle_count
        results.append(Result(
            TOPIC, f"teapot level {level} ({triangles:,} triangles), vectorized", fast,
            "per-sample Python evaluation", slow, target=target,
        ))

    level = scaled(256, 8)
    mesh = teapot(level)
    # the per-sample baseline would take about a minute here: time 1 of the 32 patches
    # (every patch costs the same per sample) and scale by 32
    fast, one = compare(lambda: teapot(level),
                        lambda: per_sample_python(patches[:1], points, level),
                        repeat=2, warmup=1)
    results.append(Result(
        TOPIC, f"teapot level {level} ({mesh.triangle_count:,} triangles), vectorized", fast,
        "per-sample Python, 1 of 32 patches timed x32", one.best * len(patches),
    ))
    fast, floor = compare(lambda: teapot(level),
                          lambda: memory_floor(mesh.vertex_count, mesh.triangle_count),
                          repeat=5, warmup=1)
    results.append(Result(
        TOPIC, f"teapot level {level}, vectorized", fast,
        "memory floor: writing the output arrays once", floor,
    ))
    # the bound is 1 s; the benchmark asks for half of it, as it did before
    results.append(Result.budget(TOPIC, f"teapot level {level}, vectorized", fast, 0.5))
    return results
