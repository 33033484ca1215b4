"""The one door to pyrender: picks the headless OpenGL platform, patches pyrender, imports it.

The renderer is pyrender2 (a dependency like any other): the maintained fork of pyrender
0.1.45, which installs the same ``pyrender`` package. It fixed 0.1.45's PyOpenGL==3.1.0 pin
(which broke OSMesa) and its use of NumPy names that NumPy 2 removed, but its shaders,
renderer, primitives and EGL platform are 0.1.45's, so the patches below are still
needed. Everything the project needs to know about those quirks lives here.

Choosing the platform (EGL first, OSMesa as the fallback)
---------------------------------------------------------
PyOpenGL binds itself to one platform (``PYOPENGL_PLATFORM``) the first time ``OpenGL``
is imported, and cannot switch afterwards. So the choice is made *before* that import,
in this order:

1. the ``platform`` argument of :func:`load` (the CLI's ``--gl``);
2. the environment variable ``MESHGEN_GL`` (``egl`` or ``osmesa``);
3. when ``OpenGL`` is already imported in this process: the platform it was imported
   with (asking for another one then is an error, not a silent switch);
4. ``PYOPENGL_PLATFORM`` when the user already set it to ``egl`` or ``osmesa``;
5. otherwise a probe: a short-lived subprocess creates a real 8x8 context with
   pyrender's own platform class (EGL first, then OSMesa) and reports the GL renderer.
   The probe runs in a subprocess because a failed EGL start leaves PyOpenGL bound to
   EGL in the process that tried, and because a broken driver may crash or hang (the
   probe has a timeout). It loads only ``pyrender.platforms`` (not pyrender's package,
   which imports trimesh and scipy), so it costs a few tenths of a second, once per
   process. The result is written to ``PYOPENGL_PLATFORM`` so child processes skip it.

The on-screen platform (GLX, for the interactive viewer)
-------------------------------------------------------
pyrender's Viewer is a pyglet window, whose OpenGL context comes from GLX on the X
display; PyOpenGL must then be bound to ``glx``. :func:`load_onscreen` makes that choice
(it never probes and ignores ``MESHGEN_GL``, which is about headless rendering) after
:func:`check_display` has made sure, in a fraction of a second, that ``$DISPLAY`` names
an X server that answers and has the GLX extension: without one the viewer fails at
once with one clear message instead of a traceback from deep inside pyglet. A process
that loaded the headless platform cannot open a window, nor the other way round.
:func:`viewer_class` gives pyrender's Viewer with the patched shaders below.

Patches (applied once, before pyrender renders anything)
--------------------------------------------------------
- pyrender's fragment shader multiplies the emissive factor in twice (``emissive *
  emissive_factor`` with ``emissive`` already the factor when there is no emissive
  texture), so an emissive colour e came out as e^2; the patched shader adds it once.
- pyrender draws at most 4 lights of each kind; the course's engine has OpenGL's 8
  (GL_LIGHT0..GL_LIGHT7), so the limit is raised to 8 per kind.
- Primitive stores triangle indices as float32, which is exact only below 2^24; the
  helper :func:`primitive` hands pyrender uint32 indices directly.
- Every pyrender EGL context on a device shares one EGL display, and pyrender's
  EGLPlatform.delete_context terminates that display, which breaks every other live
  context in the process (EGL_BAD_DISPLAY). The patched delete_context destroys only its
  own context and leaves the shared display initialised.
- Point and spot lights in pyrender fall off with 1/d^2; the course's engine uses
  OpenGL's fixed-function default (constant attenuation 1, no falloff), so the patched
  shader drops the 1/d^2. Both shader patches are applied to a copy of pyrender's shader
  folder in a temporary directory (removed at exit), used by the renderers made here.
"""

from __future__ import annotations

import atexit
import importlib.util
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

from meshgen.errors import MeshgenError, ParameterError

PLATFORMS = ("egl", "osmesa")
ONSCREEN = "glx"
ENV_VAR = "MESHGEN_GL"
PROBE_TIMEOUT = 60.0
DISPLAY_TIMEOUT = 5.0
MAX_LIGHTS_PER_KIND = 8

_platform: str | None = None
_pyrender: ModuleType | None = None
_shader_dir: Path | None = None
_renderer_class: type | None = None
_viewer_class: type | None = None

# The probe: build a real context with pyrender's own platform code, without importing
# the pyrender package itself (a bare package object stands in for it).
_PROBE = """
import importlib.util, sys, types
spec = importlib.util.find_spec("pyrender")
pkg = types.ModuleType("pyrender")
pkg.__path__ = list(spec.submodule_search_locations)
sys.modules["pyrender"] = pkg
which = sys.argv[1]
if which == "egl":
    from pyrender.platforms import egl
    platform = egl.EGLPlatform(8, 8, device=egl.get_device_by_index(0))
else:
    from pyrender.platforms.osmesa import OSMesaPlatform
    platform = OSMesaPlatform(8, 8)
platform.init_context()
platform.make_current()
from OpenGL.GL import GL_RENDERER, GL_VERSION, glGetString
print(glGetString(GL_RENDERER).decode(), "/", glGetString(GL_VERSION).decode())
platform.delete_context()
"""

# (what pyrender's mesh.frag says (0.1.45 and pyrender2 0.2), what the patched copy says)
_SHADER_PATCHES = (
    (
        "float attenuation = point_lights[i].intensity / (dist * dist);",
        "float attenuation = point_lights[i].intensity;",
    ),
    ("attenuation = attenuation / (dist * dist);", ""),
    ("color.xyz += emissive * material.emissive_factor;", "color.xyz += emissive;"),
)

_HINT = (
    "headless rendering needs Mesa's EGL or OSMesa: install the Debian packages "
    "libegl1 libegl-mesa0 libgl1-mesa-dri libosmesa6 (`make system`)"
)


def _check_name(name: str, where: str) -> str:
    value = name.strip().lower()
    if value not in PLATFORMS:
        raise ParameterError(f"{where}: unknown OpenGL platform {name!r} (egl, osmesa)")
    return value


def probe(platform: str, timeout: float = PROBE_TIMEOUT) -> tuple[bool, str]:
    """Try to create a context on `platform` in a subprocess: (works, renderer or error)."""
    env = {**os.environ, "PYOPENGL_PLATFORM": platform}
    try:
        done = subprocess.run(
            [sys.executable, "-c", _PROBE, platform],
            env=env,
            capture_output=True,
            text=True,
            timeout=timeout,
        )
    except subprocess.TimeoutExpired:
        return False, f"no answer within {timeout:g} s"
    if done.returncode != 0:
        lines = [line for line in done.stderr.strip().splitlines() if line.strip()]
        return False, lines[-1] if lines else f"exit status {done.returncode}"
    return True, done.stdout.strip()


# PyOpenGL's platform keys that bind GLX (an X display) rather than a headless platform.
# Up to 3.1 each key had a class of its own; from 4.0 one LinuxPlatform class serves
# "linux", "glx", "egl", "x11" and "wayland", so the class cannot tell which was chosen.
_GLX_KEYS = frozenset({"glx", "linux", "linux2", "posix", "x11"})


def _bound_platform() -> str | None:
    """The platform PyOpenGL already loaded in this process ("" if unknown), or None.

    PyOpenGL picks one `OpenGL.plugins.PlatformPlugin` by its key (PYOPENGL_PLATFORM, else
    the session type and sys.platform) when `OpenGL.platform` is first imported, and marks
    that plugin `loaded`; the key of the loaded plugin is the platform (3.1 and 4.0 alike).
    """
    if sys.modules.get("OpenGL.platform") is None:
        return None
    plugins = sys.modules.get("OpenGL.plugins")
    registry = getattr(getattr(plugins, "PlatformPlugin", None), "registry", None) or []
    for plugin in registry:
        if getattr(plugin, "loaded", False):
            name = str(getattr(plugin, "name", "")).lower()
            return ONSCREEN if name in _GLX_KEYS else name
    return ""


def choose_platform(preferred: str | None = None) -> str:
    """The OpenGL platform to use in this process (see the module docstring for the order)."""
    global _platform
    bound = _bound_platform()
    wanted = None
    if preferred:
        wanted = _check_name(preferred, "platform argument")
    elif os.environ.get(ENV_VAR):
        wanted = _check_name(os.environ[ENV_VAR], ENV_VAR)
    if bound is not None:
        if bound not in PLATFORMS:
            raise MeshgenError(
                f"OpenGL was imported in this process for platform {bound or '(default)'!r}, "
                "which cannot render headless; import meshgen's renderer before OpenGL or "
                "set PYOPENGL_PLATFORM=egl|osmesa"
            )
        if wanted is not None and wanted != bound:
            raise MeshgenError(
                f"OpenGL is already bound to {bound} in this process; cannot switch to "
                f"{wanted} (set {ENV_VAR}={wanted} before starting instead)"
            )
        _platform = bound
        return bound
    if wanted is None and _platform is not None:
        return _platform
    if wanted is None:
        preset = os.environ.get("PYOPENGL_PLATFORM", "").lower()
        if preset in PLATFORMS:
            wanted = preset
    if wanted is None:
        failures = []
        for candidate in PLATFORMS:
            works, detail = probe(candidate)
            if works:
                wanted = candidate
                break
            failures.append(f"{candidate}: {detail}")
        if wanted is None:
            tried = "; ".join(failures)
            raise MeshgenError(f"no headless OpenGL platform works ({tried}); {_HINT}")
    os.environ["PYOPENGL_PLATFORM"] = wanted
    _platform = wanted
    return wanted


def _patched_shaders(pyrender_dir: Path) -> Path:
    global _shader_dir
    if _shader_dir is not None:
        return _shader_dir
    target = Path(tempfile.mkdtemp(prefix="meshgen-pyrender-shaders-"))
    atexit.register(shutil.rmtree, target, True)
    shutil.copytree(pyrender_dir / "shaders", target, dirs_exist_ok=True)
    frag = target / "mesh.frag"
    text = frag.read_text()
    for old, new in _SHADER_PATCHES:
        if text.count(old) != 1:
            raise MeshgenError(
                f"pyrender's mesh.frag is not the one meshgen patches (looking for {old!r}); "
                "install pyrender2 0.2 (make venv installs the locked one)"
            )
        text = text.replace(old, new)
    frag.write_text(text)
    _shader_dir = target
    return target


def _keep_egl_display() -> None:
    from pyrender.platforms import egl

    def delete_context(self: Any) -> None:
        """Destroy this context only; the display is shared by every context on the device."""
        from OpenGL.EGL import EGL_NO_CONTEXT, EGL_NO_SURFACE, eglDestroyContext, eglMakeCurrent

        if self._egl_display is not None and self._egl_context is not None:
            eglMakeCurrent(self._egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT)
            eglDestroyContext(self._egl_display, self._egl_context)
        self._egl_context = None
        self._egl_display = None

    egl.EGLPlatform.delete_context = delete_context


def load(platform: str | None = None) -> ModuleType:
    """Choose the platform, import and return the pyrender module.

    In a process that loaded the on-screen platform (load_onscreen), load() without a
    platform returns that same module, so scenes can still be translated for the window.
    """
    if _pyrender is not None and _platform == ONSCREEN and platform is None:
        return _pyrender
    return _import(choose_platform(platform))


def _import(chosen: str) -> ModuleType:
    """Import pyrender bound to `chosen`, patch it (once per process)."""
    global _pyrender
    if _pyrender is not None:
        return _pyrender
    if importlib.util.find_spec("pyrender") is None:
        raise MeshgenError("pyrender is not installed (pip install pyrender2)")
    os.environ["PYOPENGL_PLATFORM"] = chosen
    import pyrender
    import pyrender.renderer

    pyrender.renderer.MAX_N_LIGHTS = MAX_LIGHTS_PER_KIND
    if chosen == "egl":
        _keep_egl_display()
    _patched_shaders(Path(pyrender.__file__).parent)
    _pyrender = pyrender
    return pyrender


_ONSCREEN_HINT = (
    "the interactive viewer needs an X display with OpenGL (GLX); "
    "use `meshgen render` for pictures and animations without one"
)


def _query_display(name: bytes | None, answer: dict[str, Any]) -> None:
    """Open the X display `name` (None: $DISPLAY) with Xlib, note whether it has GLX."""
    import ctypes
    import ctypes.util

    library = ctypes.util.find_library("X11")
    if library is None:
        answer["error"] = "Xlib (libX11) is not installed"
        return
    xlib = ctypes.CDLL(library)
    xlib.XOpenDisplay.restype = ctypes.c_void_p
    xlib.XOpenDisplay.argtypes = [ctypes.c_char_p]
    xlib.XQueryExtension.argtypes = [ctypes.c_void_p, ctypes.c_char_p] + [
        ctypes.POINTER(ctypes.c_int)
    ] * 3
    xlib.XCloseDisplay.argtypes = [ctypes.c_void_p]
    display = xlib.XOpenDisplay(name)
    if not display:
        answer["error"] = "cannot connect to it"
        return
    codes = [ctypes.c_int() for _ in range(3)]
    answer["glx"] = bool(xlib.XQueryExtension(display, b"GLX", *map(ctypes.byref, codes)))
    xlib.XCloseDisplay(display)


def check_display(timeout: float = DISPLAY_TIMEOUT) -> str:
    """The X display in $DISPLAY if it answers and has GLX, else one clear MeshgenError.

    The connection is tried in a helper thread, so a display that never answers costs
    `timeout` seconds, not a hang.
    """
    import threading

    name = os.environ.get("DISPLAY", "").strip()
    if not name:
        raise MeshgenError(f"no display ($DISPLAY is not set): {_ONSCREEN_HINT}")
    answer: dict[str, Any] = {}
    worker = threading.Thread(
        target=_query_display, args=(name.encode(), answer), daemon=True
    )
    worker.start()
    worker.join(timeout)
    if worker.is_alive():
        raise MeshgenError(f"the display {name!r} does not answer: {_ONSCREEN_HINT}")
    if "error" in answer:
        raise MeshgenError(f"cannot open the display {name!r} ({answer['error']}): "
                           f"{_ONSCREEN_HINT}")
    if not answer.get("glx"):
        raise MeshgenError(f"the display {name!r} has no GLX extension: {_ONSCREEN_HINT}")
    return name


def choose_onscreen() -> str:
    """Bind this process to GLX for an on-screen window (refused after a headless choice)."""
    global _platform
    bound = _bound_platform()
    if bound is not None and bound != ONSCREEN:
        raise MeshgenError(
            f"OpenGL is already bound to {bound or '(default)'} in this process; "
            f"an on-screen window needs {ONSCREEN} (open the viewer in a fresh process)"
        )
    if bound is None and _platform is not None and _platform != ONSCREEN:
        raise MeshgenError(
            f"this process chose the headless platform {_platform}; "
            f"an on-screen window needs {ONSCREEN}"
        )
    os.environ["PYOPENGL_PLATFORM"] = ONSCREEN
    _platform = ONSCREEN
    return ONSCREEN


def load_onscreen() -> ModuleType:
    """Check the display, bind PyOpenGL to GLX, import and return (patched) pyrender."""
    check_display()
    return _import(choose_onscreen())


def viewer_class() -> type:
    """pyrender's Viewer (a pyglet window) whose renderer reads the patched shaders."""
    global _viewer_class
    pyrender = load_onscreen()
    if _viewer_class is None:
        from pyrender.shader_program import ShaderProgramCache

        shader_dir = str(_patched_shaders(Path(pyrender.__file__).parent))

        class PatchedViewer(pyrender.Viewer):
            """Viewer whose Renderer reads the patched shaders (set before its window opens)."""

            def _init_and_start_app(self) -> None:
                self._renderer._program_cache = ShaderProgramCache(shader_dir=shader_dir)
                super()._init_and_start_app()

        _viewer_class = PatchedViewer
    return _viewer_class


def platform() -> str | None:
    """The platform chosen in this process so far (None before the first load)."""
    return _platform


def offscreen_renderer(width: int, height: int, platform: str | None = None) -> Any:
    """A pyrender OffscreenRenderer that uses the patched shaders (see the module docstring)."""
    global _renderer_class
    pyrender = load(platform)
    if _renderer_class is None:
        from pyrender.shader_program import ShaderProgramCache

        shader_dir = str(_patched_shaders(Path(pyrender.__file__).parent))

        class PatchedOffscreenRenderer(pyrender.OffscreenRenderer):
            """OffscreenRenderer whose every (re)created Renderer reads the patched shaders."""

            def _create(self) -> None:
                super()._create()
                self._renderer._program_cache = ShaderProgramCache(shader_dir=shader_dir)

        _renderer_class = PatchedOffscreenRenderer
    try:
        return _renderer_class(int(width), int(height))
    except Exception as exc:  # EGL/OSMesa failures surface as assertions or ctypes errors
        raise MeshgenError(
            f"cannot create an off-screen OpenGL context with {_platform}: "
            f"{type(exc).__name__}: {exc}; {_HINT}"
        ) from exc


def primitive(
    positions: np.ndarray,
    indices: np.ndarray,
    *,
    mode: int = 4,
    normals: np.ndarray | None = None,
    texcoord_0: np.ndarray | None = None,
    material: Any = None,
) -> Any:
    """A pyrender Primitive whose indices stay exact uint32 (mode 4 triangles, 1 lines)."""
    pyrender = load()
    prim = pyrender.Primitive(
        positions=positions, normals=normals, texcoord_0=texcoord_0, material=material, mode=mode
    )
    prim._indices = np.ascontiguousarray(indices, dtype=np.uint32)  # the setter makes float32
    return prim
