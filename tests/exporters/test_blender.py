"""Blender (bpy 4.5, `make blender`) imports meshgen's .glb and .usdc and plays them as meshgen
evaluates them: every body's world-space vertices, at odd times, within the tolerance.

Blender's glTF importer interpolates every channel linearly and component-wise (quaternions
too), which is what the sampled animation is keyed for; its USD importer evaluates the
stage itself. One Blender process imports all four files (bpy is slow to start).
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest
from meshgen.exporters import gltf, usd
from meshgen.scenes import demos
from meshgen.scenes.keys import scene_tolerance

from tests.exporters._motion_support import (
    MOTION_TIMES,
    SOLAR_TIMES,
    body_error,
    motion_scene,
    z_up_to_y_up,
)

ROOT = Path(__file__).resolve().parents[2]
BLENDER_PYTHON = ROOT / ".tools" / "blender" / "bin" / "python"


@pytest.fixture(scope="module")
def blender(tmp_path_factory):
    """The scenes, their files, and what Blender made of each."""
    assert BLENDER_PYTHON.is_file(), "Blender's Python is missing: run `make blender`"
    folder = tmp_path_factory.mktemp("blender")
    scenes = {"solar": (demos.load("solar_system"), SOLAR_TIMES),
              "motion": (motion_scene(), MOTION_TIMES)}
    args, files = [], {}
    for name, (scene, times) in scenes.items():
        for suffix in (".glb", ".usdc"):
            path = folder / f"{name}{suffix}"
            (gltf if suffix == ".glb" else usd).write_scene(scene, path)
            files[(name, suffix)] = path
            args += [str(path), "--at", ",".join(map(str, times))]
    # and the motion keyed as cubic splines, to show the check can fail
    cubic = files[("motion", "cubic")] = folder / "motion_cubic.glb"
    gltf.write_scene(scenes["motion"][0], cubic, animation="cubic")
    args += [str(cubic), "--at", ",".join(map(str, MOTION_TIMES))]
    out = folder / "report.json"
    done = subprocess.run([str(BLENDER_PYTHON), str(ROOT / "tools" / "blender_probe.py"),
                           "--out", str(out), *args], capture_output=True, text=True,
                          timeout=900)
    assert done.returncode == 0, done.stderr[-3000:]
    report = json.loads(out.read_text())
    return scenes, files, report


@pytest.mark.parametrize("name", ["solar", "motion"])
@pytest.mark.parametrize("suffix", [".glb", ".usdc"])
def test_blender_plays_every_body_where_meshgen_puts_it(blender, name, suffix):
    scenes, files, report = blender
    scene, times = scenes[name]
    seen = report["files"][str(files[(name, suffix)])]
    assert report["blender"].startswith("4.5")
    bodies = [[z_up_to_y_up(v) for v in seen["times"][str(t)].values()] for t in times]
    # a glTF node's primitives become one Blender mesh; USD models stay prims of their own
    error = body_error(scene, times, bodies, per="node" if suffix == ".glb" else "model")
    tolerance = scene_tolerance(scene)
    assert error <= tolerance, (name, suffix, error, tolerance)
    assert error > 0  # Blender's own evaluation, not meshgen's numbers read back


def test_blender_plays_cubic_spline_keys_its_own_way(blender):
    """The check can fail: Blender's glTF importer gives CUBICSPLINE keys its own Bezier
    handles (docs/export.md), so the cubic motion is off by far more than the tolerance."""
    scenes, files, report = blender
    scene = scenes["motion"][0]
    seen = report["files"][str(files[("motion", "cubic")])]
    bodies = [[z_up_to_y_up(v) for v in seen["times"][str(t)].values()] for t in MOTION_TIMES]
    assert body_error(scene, MOTION_TIMES, bodies, per="node") > 10 * scene_tolerance(scene)
