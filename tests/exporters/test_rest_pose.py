"""Animated nodes rest where the animation is at t = 0: a reader that does not play the clip
(trimesh for glTF; USD's default values beside the time samples) sees the scene at t = 0."""

from __future__ import annotations

import numpy as np
import pytest
from meshgen.scenes import demos

from meshgen import exporters
from meshgen.pipeline.convert import flatten_scene


@pytest.fixture(scope="module")
def solar():
    return demos.load("solar_system")  # its meshes built in memory


def test_trimesh_reads_the_glb_as_the_scene_at_t0(solar, tmp_path):
    import trimesh

    path = tmp_path / "solar.glb"
    exporters.write_scene(solar, path)
    loaded = trimesh.load(path)
    flat = flatten_scene(solar)
    expected = np.array([flat.positions.min(axis=0), flat.positions.max(axis=0)])
    assert np.allclose(loaded.bounds, expected, atol=1e-3)
    # node by node: each group's world matrix as trimesh composes it from the rest TRS
    matrices = dict(zip([n.name for n in solar.nodes()], solar.world_matrices(0.0)))
    checked = 0
    for name in ("Neptune", "Comet", "Earth", "Comet_teapot"):
        world, _ = loaded.graph.get(name)
        assert np.allclose(world, matrices[name], atol=1e-4), name
        checked += 1
    assert checked == 4


def test_usd_defaults_are_the_scene_at_t0(solar, tmp_path):
    from pxr import Usd, UsdGeom

    path = tmp_path / "solar.usda"
    exporters.write_scene(solar, path)
    stage = Usd.Stage.Open(str(path))
    cache_default = UsdGeom.XformCache(Usd.TimeCode.Default())
    cache_zero = UsdGeom.XformCache(Usd.TimeCode(0))
    moved = 0
    for prim in stage.Traverse():
        if not prim.IsA(UsdGeom.Xformable):
            continue
        default = np.array(cache_default.GetLocalToWorldTransform(prim))
        at_zero = np.array(cache_zero.GetLocalToWorldTransform(prim))
        assert np.allclose(default, at_zero, atol=1e-6), prim.GetPath()
        moved += not np.allclose(at_zero[3, :3], 0)
    assert moved > 10  # the planets are away from the origin, at rest as at t = 0
