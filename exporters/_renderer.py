"""The process's one off-screen pyrender renderer: made once, resized on demand, closed at exit."""

from __future__ import annotations

import atexit
from typing import Any

_shared: dict[str, Any] = {}


def offscreen(width: int, height: int, platform: str | None) -> Any:
    """One OffscreenRenderer per process, resized on demand (contexts are slow to make)."""
    from meshgen.exporters import _pyrender

    renderer = _shared.get("renderer")
    if renderer is None:
        renderer = _pyrender.offscreen_renderer(width, height, platform)
        _shared["renderer"] = renderer
        atexit.register(close)
    else:
        _pyrender.choose_platform(platform)  # refuses a switch the process cannot make
    renderer.viewport_width, renderer.viewport_height = width, height
    return renderer


def close() -> None:
    """Free the shared OpenGL context (done at exit, while PyOpenGL can still clean up)."""
    renderer = _shared.pop("renderer", None)
    if renderer is not None:
        renderer.delete()  # the next render makes a new context
