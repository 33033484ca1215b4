"""three.js (glTF, sampled and cubic) and usd-core (.usda, .usdc, .usdz) play meshgen's scenes as
meshgen evaluates them: every body's world-space vertices, at odd times, within the tolerance.
Blender's check is tests/exporters/test_blender.py."""

from __future__ import annotations

import numpy as np
import pytest
from meshgen.exporters import gltf, usd
from meshgen.scenes import demos
from meshgen.scenes.keys import scene_tolerance

from tests.exporters._gltf_support import node_tool
from tests.exporters._motion_support import MOTION_TIMES, SOLAR_TIMES, body_error, motion_scene


@pytest.fixture(scope="module")
def scenes():
    return {"solar": (demos.load("solar_system"), SOLAR_TIMES),
            "motion": (motion_scene(), MOTION_TIMES)}


@pytest.mark.parametrize("name", ["solar", "motion"])
@pytest.mark.parametrize("animation", ["sampled", "cubic"])
def test_three_plays_every_body_where_meshgen_puts_it(scenes, tmp_path, name, animation):
    scene, times = scenes[name]
    path = tmp_path / f"{name}.glb"
    gltf.write_scene(scene, path, animation=animation)
    report = node_tool("three_probe.mjs", str(path), "--at", ",".join(map(str, times)),
                       "--vertices")
    bodies = [[np.array(b["vertices"]) for b in report["vertices"][str(t)]] for t in times]
    # three.js makes one mesh of each glTF primitive: one per model
    error = body_error(scene, times, bodies)
    assert error <= scene_tolerance(scene), (name, animation, error)


def usd_bodies(path, times):
    """World-space vertices of every Mesh prim usd-core composes (instance proxies too)."""
    from pxr import Usd, UsdGeom

    stage = Usd.Stage.Open(str(path))
    per_second = stage.GetTimeCodesPerSecond()
    seen = []
    for t in times:
        code = Usd.TimeCode(t * per_second)
        cache = UsdGeom.XformCache(code)
        bodies = []
        for prim in Usd.PrimRange(stage.GetPseudoRoot(),
                                  Usd.TraverseInstanceProxies(Usd.PrimDefaultPredicate)):
            if prim.IsA(UsdGeom.Mesh):
                points = np.array(UsdGeom.Mesh(prim).GetPointsAttr().Get(code), dtype=np.float64)
                m = np.array(cache.GetLocalToWorldTransform(prim))  # row vectors: p' = p M
                bodies.append(points @ m[:3, :3] + m[3, :3])
        seen.append(bodies)
    return seen


@pytest.mark.parametrize("name", ["solar", "motion"])
@pytest.mark.parametrize("suffix", [".usda", ".usdc", ".usdz"])
def test_usd_core_plays_every_body_where_meshgen_puts_it(scenes, tmp_path, name, suffix):
    scene, times = scenes[name]
    path = tmp_path / f"{name}{suffix}"
    usd.write_scene(scene, path)
    error = body_error(scene, times, usd_bodies(path, times))
    assert error <= scene_tolerance(scene), (name, suffix, error)


def test_a_looser_tolerance_writes_fewer_keys_and_strays_further(scenes, tmp_path):
    """The tolerance is what places the keys: ten times looser, fewer keys, and the error
    grows past the default tolerance but stays within the looser one."""
    scene, times = scenes["motion"]
    tight, loose = tmp_path / "tight.usda", tmp_path / "loose.usda"
    usd.write_scene(scene, tight)
    usd.write_scene(scene, loose, tolerance=1e-2)
    assert loose.stat().st_size < tight.stat().st_size
    error = body_error(scene, times, usd_bodies(loose, times))
    assert scene_tolerance(scene) < error <= scene_tolerance(scene, 1e-2)
