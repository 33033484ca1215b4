"""The headless OpenGL platform: EGL and OSMesa both work, the choice order, the fallback.

PyOpenGL binds one platform per process, so every choice that needs a fresh process
runs in a subprocess with a clean environment.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from exporters import _pyrender, preview
from meshgen.errors import MeshgenError
from meshgen.shapes import sphere

ROOT = Path(__file__).resolve().parents[2]

RENDER = """
import json, sys
import numpy as np
from exporters import _pyrender, preview
from meshgen.shapes import sphere
frame = preview.render(sphere(1.0, 32, 16), size=(96, 96))
np.save(sys.argv[1], np.dstack([frame.color, frame.foreground.astype(np.uint8)]))
print(json.dumps({"platform": _pyrender.platform()}))
"""


def clean_env(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("PYOPENGL_PLATFORM", "MESHGEN_GL")}
    env["PYTHONPATH"] = str(ROOT)
    env.update(extra)
    return env


def run_render(tmp_path: Path, name: str, **env: str) -> tuple[str, np.ndarray]:
    out = tmp_path / f"{name}.npy"
    done = subprocess.run(
        [sys.executable, "-c", RENDER, str(out)], env=clean_env(**env), cwd=ROOT,
        capture_output=True, text=True, timeout=300,
    )
    assert done.returncode == 0, done.stderr
    assert "shutting down" not in done.stderr and "Traceback" not in done.stderr, done.stderr
    return json.loads(done.stdout.strip().splitlines()[-1])["platform"], np.load(out)


@pytest.mark.parametrize("platform", ["egl", "osmesa"])
def test_both_platforms_work_here(platform):
    # `make system` installs Mesa's EGL and OSMesa; both must give a real context
    works, detail = _pyrender.probe(platform)
    assert works, detail
    assert detail  # the GL renderer and version it reported


def test_egl_and_osmesa_draw_the_same_picture(tmp_path):
    egl_name, egl = run_render(tmp_path, "egl", MESHGEN_GL="egl")
    osm_name, osm = run_render(tmp_path, "osmesa", MESHGEN_GL="osmesa")
    assert (egl_name, osm_name) == ("egl", "osmesa")
    fg_egl, fg_osm = egl[..., 3] > 0, osm[..., 3] > 0
    assert (fg_egl & fg_osm).sum() / (fg_egl | fg_osm).sum() > 0.97
    inner = fg_egl & fg_osm
    # EGL renders multisampled, OSMesa not: only edge pixels may differ much
    diff = np.abs(egl[..., :3][inner].astype(int) - osm[..., :3][inner].astype(int)).max(axis=1)
    assert np.median(diff) <= 2 and (diff > 40).mean() < 0.1


def test_automatic_choice_prefers_egl(tmp_path):
    name, _ = run_render(tmp_path, "auto")
    assert name == "egl"


def test_falls_back_to_osmesa_when_egl_fails(tmp_path):
    # glvnd finds no EGL vendor library: EGL cannot start, OSMesa takes over
    name, picture = run_render(tmp_path, "fallback", __EGL_VENDOR_LIBRARY_FILENAMES="/nonexistent")
    assert name == "osmesa"
    assert (picture[..., 3] > 0).mean() > 0.2


def test_no_working_platform_is_one_clear_error():
    code = (
        "from exporters import _pyrender\n"
        "_pyrender.probe = lambda platform, timeout=0: (False, 'broken ' + platform)\n"
        "try:\n"
        "    _pyrender.load()\n"
        "except Exception as exc:\n"
        "    print(type(exc).__name__, exc)\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], env=clean_env(), cwd=ROOT, capture_output=True,
        text=True, timeout=120,
    )
    assert "MeshgenError" in done.stdout
    assert "broken egl" in done.stdout and "broken osmesa" in done.stdout
    assert "libosmesa6" in done.stdout
    assert "OpenGL" not in done.stderr  # no traceback


def test_bad_platform_names_are_refused(monkeypatch):
    with pytest.raises(MeshgenError, match="unknown OpenGL platform"):
        _pyrender.choose_platform("glx")
    monkeypatch.setenv("MESHGEN_GL", "vulkan")
    with pytest.raises(MeshgenError, match="MESHGEN_GL"):
        _pyrender.choose_platform()


def test_cannot_switch_once_opengl_is_bound():
    preview.render(sphere(1.0, 8, 4), size=(8, 8))  # binds this process
    bound = _pyrender.platform()
    assert bound in ("egl", "osmesa")
    other = "osmesa" if bound == "egl" else "egl"
    with pytest.raises(MeshgenError, match="cannot switch"):
        _pyrender.choose_platform(other)
    assert _pyrender.choose_platform(bound) == bound


def test_numpy_alias_pyrender_needs_is_restored():
    pyrender = _pyrender.load()
    assert np.infty == np.inf
    scene = pyrender.Scene()
    mesh = sphere(1.0, 8, 4)
    scene.add(pyrender.Mesh(primitives=[_pyrender.primitive(mesh.positions, mesh.triangles)]))
    assert np.allclose(scene.bounds, mesh.bounds())  # Mesh.bounds uses np.infty


def test_indices_stay_exact_integers():
    # pyrender's own setter stores float32, which rounds 2^24 + 1 to 2^24
    big = np.array([[16_777_217, 16_777_218, 16_777_219]], dtype=np.uint32)
    prim = _pyrender.primitive(np.zeros((3, 3)), big)
    assert prim.indices.dtype == np.uint32
    assert prim.indices.tolist() == big.tolist()


def test_other_pyrender_renderers_can_come_and_go():
    # pyrender's EGL contexts share one display; deleting one must not break the others
    first = preview.render(sphere(1.0, 16, 8), size=(32, 32))
    pyrender = _pyrender.load()
    other = pyrender.OffscreenRenderer(16, 16)
    other.delete()
    again = preview.render(sphere(1.0, 16, 8), size=(32, 32))
    assert np.array_equal(first.color, again.color)
    preview.close()  # and a closed shared renderer is made anew on the next render
    assert np.array_equal(preview.render(sphere(1.0, 16, 8), size=(32, 32)).color, first.color)
