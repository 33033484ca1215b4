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
from meshgen.exporters import _pyrender, preview

from meshgen.errors import MeshgenError
from meshgen.shapes import sphere

ROOT = Path(__file__).resolve().parents[2]

RENDER = """
import json, sys
import numpy as np
from meshgen.exporters import _pyrender, preview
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
    platform = json.loads(done.stdout.strip().splitlines()[-1])["platform"]
    assert platform, f"no platform was chosen:\n{done.stdout}\n{done.stderr}"
    return platform, np.load(out)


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
        "from meshgen.exporters import _pyrender\n"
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


def test_pyrender_bounds_work_on_numpy_2_without_an_alias():
    # pyrender 0.1.45 used np.infty (gone in NumPy 2) in Mesh.bounds; pyrender2 does not,
    # so meshgen no longer restores the name
    pyrender = _pyrender.load()
    assert not hasattr(np, "infty") or int(np.__version__.split(".")[0]) < 2
    scene = pyrender.Scene()
    mesh = sphere(1.0, 8, 4)
    scene.add(pyrender.Mesh(primitives=[_pyrender.primitive(mesh.positions, mesh.triangles)]))
    assert np.allclose(scene.bounds, mesh.bounds())


# PyOpenGL 3.1 had a class per platform; 4.0 serves egl, glx and linux with one class.
# The detection must give the same answer under both (the Makefile puts PyOpenGL 3.1.10
# in MESHGEN_PYOPENGL_OTHER beside the locked 4.x).
DETECT = """
import json, os, sys
import OpenGL, OpenGL.platform
from meshgen.exporters import _pyrender
print(json.dumps({"version": OpenGL.__version__, "bound": _pyrender._bound_platform()}))
"""
OTHER_PYOPENGL = os.environ.get("MESHGEN_PYOPENGL_OTHER", "")


def detect(pyopengl_dir: str, **env: str) -> dict:
    environment = clean_env(**env)
    environment.pop("DISPLAY", None)
    environment.pop("WAYLAND_DISPLAY", None)
    if pyopengl_dir:
        environment["PYTHONPATH"] = os.pathsep.join([pyopengl_dir, str(ROOT)])
    done = subprocess.run(
        [sys.executable, "-c", DETECT], env=environment, cwd=ROOT, capture_output=True,
        text=True, timeout=120,
    )
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize("which", ["locked", "other"])
@pytest.mark.parametrize(
    ("env", "expected"),
    [({"PYOPENGL_PLATFORM": "egl"}, "egl"), ({"PYOPENGL_PLATFORM": "osmesa"}, "osmesa"),
     ({"PYOPENGL_PLATFORM": "glx"}, "glx"), ({"DISPLAY": ":99"}, "glx"), ({}, "glx")],
)
def test_bound_platform_is_detected_under_pyopengl_3_and_4(which, env, expected):
    assert OTHER_PYOPENGL, "make test sets MESHGEN_PYOPENGL_OTHER (PyOpenGL 3.1.10)"
    answer = detect(OTHER_PYOPENGL if which == "other" else "", **env)
    assert answer["version"].startswith("3.1." if which == "other" else "4.")
    assert answer["bound"] == expected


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


THREAD_RENDER = """
import sys, threading
from pathlib import Path
from meshgen import exporters
from meshgen.pipeline.tasks import RenderTask
from meshgen.shapes import sphere
exporters.write_mesh(sphere(1.0, 8, 8), sys.argv[1] + "/s.3d")
# (as a Dask worker runs a task: in a thread of its pool, not the main thread)
work = threading.Thread(target=RenderTask(size=(32, 32)).perform,
                        args=(Path(sys.argv[1]) / "s.3d", Path(sys.argv[1]) / "s.png"))
work.start()
work.join()
print(Path(sys.argv[1], "s.png").stat().st_size)
"""


@pytest.mark.parametrize("platform", ["egl", "osmesa"])
def test_a_context_made_in_another_thread_ends_with_the_process_quietly(tmp_path, platform):
    # the shared renderer was freed at exit from the main thread, where EGL refuses a
    # context that another thread made current: a traceback in every Dask worker's log
    done = subprocess.run([sys.executable, "-c", THREAD_RENDER, str(tmp_path)],
                          env=clean_env(PYOPENGL_PLATFORM=platform), cwd=ROOT,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert int(done.stdout) > 0
    assert done.stderr == ""
