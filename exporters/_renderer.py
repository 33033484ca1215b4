"""The process's one off-screen pyrender renderer: made once, resized on demand, closed at exit."""

from __future__ import annotations

import atexit
import threading
from typing import Any

_shared: dict[str, Any] = {}


def offscreen(width: int, height: int, platform: str | None) -> Any:
    """One OffscreenRenderer per process, resized on demand (contexts are slow to make)."""
    from meshgen.exporters import _pyrender

    renderer = _shared.get("renderer")
    if renderer is None:
        renderer = _pyrender.offscreen_renderer(width, height, platform)
        _shared["renderer"], _shared["thread"] = renderer, threading.current_thread()
        atexit.register(close)
    else:
        _pyrender.choose_platform(platform)  # refuses a switch the process cannot make
    renderer.viewport_width, renderer.viewport_height = width, height
    return renderer


def close() -> None:
    """Free the shared OpenGL context (done at exit, while PyOpenGL can still clean up).

    Only the thread that made it can: the context stays current there, and EGL refuses
    it to any other thread (EGL_BAD_ACCESS), even once that thread has ended, as a Dask
    worker's GL thread (meshgen.pipeline.tasks) has by the time this runs at exit. Such a
    context is left to the end of the process, which frees it."""
    renderer = _shared.pop("renderer", None)
    owner = _shared.pop("thread", None)
    if renderer is None:
        return
    if owner is not threading.current_thread():
        _shared["left"] = renderer  # (kept: its own __del__ would try to free it here)
        return
    renderer.delete()  # the next render makes a new context
