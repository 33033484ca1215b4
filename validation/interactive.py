"""The HTML report's interactive 3D view: the mesh and its highlights in three.js, inlined.

`view_data` turns a mesh and the drawable highlights of its findings
(`meshgen.validation.highlights`) into JSON-safe data; `view_block` is the markup of one
mesh's view and `page_scripts` the scripts the page needs once (three.js and the viewer).
The page stays one file that works opened from disk with no network: three.js ships as
package data in `assets/` (copied from the locked npm install by scripts/copy_three.py)
and is inlined as text, turned into module URLs in the browser.

Meshes over `TRIANGLE_LIMIT` triangles get a note instead of a view (the pictures still
show them): their data would make the report tens of megabytes and the page slow to open.
"""

from __future__ import annotations

import base64
import html
import json
from collections.abc import Mapping, Sequence
from functools import cache
from pathlib import Path

import numpy as np

#: meshes with more triangles than this get the pictures only, with a note saying why
TRIANGLE_LIMIT = 200_000

ASSETS = Path(__file__).with_name("assets")

#: the three.js modules the viewer loads, in an order where each one's imports come first
MODULES = (
    "three.core.js",
    "three.module.js",
    "OrbitControls.js",
    "LineMaterial.js",
    "LineSegmentsGeometry.js",
    "LineSegments2.js",
)

#: the background of the view, the same as the pictures'
BACKGROUND = "#20252d"


def _b64(array: np.ndarray, dtype: str) -> str:
    """Little-endian bytes of `array` as base64 (the page decodes them into typed arrays)."""
    return base64.b64encode(np.ascontiguousarray(array, dtype=dtype).tobytes()).decode("ascii")


def _floats(array: np.ndarray | Sequence | None) -> str:
    if array is None:
        return ""
    return _b64(np.asarray(array, dtype=np.float64).reshape(-1), "<f4")


def _camera(camera: Mapping | None) -> dict | None:
    if camera is None:
        return None
    return {key: [float(v) for v in camera[key]] if key != "fov" else float(camera[key])
            for key in ("position", "target", "up", "fov") if key in camera}


def view_data(positions: np.ndarray, triangles: np.ndarray, groups: Sequence[Mapping],
              overview: Mapping | None = None) -> dict:
    """The JSON-safe data of one view.

    positions (N, 3) and triangles (M, 3): the surface as drawn (a scene's models placed).
    groups: one per finding code, each a mapping with "code", "colour" ("#rrggbb"),
    "label" and any of "lines" and "normals" (segment end points, (K, 2, 3)), "points"
    ((P, 3)), "triangles" (indices into `triangles`) and "camera" (position, target, up,
    fov in degrees) framing its elements. overview: the camera that shows the whole mesh.
    """
    positions = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    triangles = np.asarray(triangles).reshape(-1, 3)
    finite = np.isfinite(positions).all(axis=1)
    low = positions[finite].min(axis=0) if finite.any() else np.zeros(3)
    high = positions[finite].max(axis=0) if finite.any() else np.zeros(3)
    # a NaN corner would poison three's bounding spheres: those triangles are left out
    drawn = triangles[finite[triangles].all(axis=1)] if len(triangles) else triangles
    out = []
    for group in groups:
        picked = np.asarray(group.get("triangles", ()), dtype=np.int64).reshape(-1)
        out.append({
            "code": str(group["code"]),
            "colour": str(group["colour"]),
            "label": str(group.get("label", group["code"])),
            "lines": _floats(group.get("lines")),
            "normals": _floats(group.get("normals")),
            "points": _floats(group.get("points")),
            "triangles": _floats(positions[triangles[picked]] if len(picked) else None),
            "camera": _camera(group.get("camera")),
        })
    return {
        "positions": _floats(np.where(finite[:, None], positions, 0.0)),
        "triangles": _b64(drawn.reshape(-1), "<u4"),
        "bounds": [low.tolist(), high.tolist()],
        "overview": _camera(overview),
        "background": BACKGROUND,
        "groups": out,
    }


def too_large(triangles: int) -> str:
    """The note shown instead of the view of a mesh over the limit."""
    return (f"No interactive view: this mesh has {triangles:,} triangles, over the limit of "
            f"{TRIANGLE_LIMIT:,} for the view; the pictures show it.")


def _json_script(data: dict) -> str:
    # "<" escaped as JSON allows, so no "</script>" or "<!--" can end the element early
    text = json.dumps(data, separators=(",", ":"), allow_nan=False).replace("<", "\\u003c")
    return f'<script type="application/json" class="view-data">{text}</script>'


def view_block(index: int, data: dict | None, triangles: int) -> str:
    """The markup of one view: toggles per finding code, the canvas, and the view's data."""
    if data is None:
        note = html.escape(too_large(triangles))
        return f'<div class="view none"><p class="note">{note}</p></div>'
    toggles = "".join(
        f'<label><input type="checkbox" checked data-code="{html.escape(g["code"])}">'
        f'<span class="swatch" style="background:{html.escape(g["colour"])}"></span>'
        f'<code>{html.escape(g["code"])}</code></label>'
        for g in data["groups"]
    )
    hint = ("Drag to turn, right-drag to pan, scroll to zoom; click a finding's row to frame "
            "its elements, double-click the view to see all.")
    return (
        f'<div class="view" data-view="{index}">'
        f'<div class="toggles">{toggles}<button type="button" class="overview">whole mesh</button>'
        f'</div><div class="canvas"></div><p class="hint">{hint}</p>'
        f"{_json_script(data)}</div>"
    )


CSS = """
.view { padding: 12px 20px 4px; border-bottom: 1px solid var(--line); }
.view .canvas { width: 100%; height: 420px; border-radius: 8px; overflow: hidden;
                background: """ + BACKGROUND + """; }
.view .canvas canvas { display: block; }
.view .toggles { display: flex; flex-wrap: wrap; gap: 6px 16px; margin-bottom: 8px;
                 align-items: center; }
.view .toggles label { cursor: pointer; white-space: nowrap; }
.view .swatch { display: inline-block; width: 12px; height: 12px; border-radius: 3px;
                margin: 0 4px 0 2px; vertical-align: -1px; }
.view .toggles button { margin-left: auto; font: inherit; font-size: 13px; cursor: pointer; }
.view .hint, .view .note { color: var(--muted); font-size: 13px; margin: 6px 0 8px; }
tr[data-code] { cursor: pointer; }
tr[data-code]:hover { background: #f0f4f8; }
tr.framed { background: #e6eef7; }
p.credits { color: var(--muted); font-size: 12px; }
"""


@cache
def _asset(name: str) -> str:
    return (ASSETS / name).read_text(encoding="utf-8")


def three_version() -> str:
    """The three.js version the assets were copied from."""
    return _asset("three-VERSION.txt").strip()


def page_scripts() -> str:
    """Everything a page with views needs once: three.js as text, its license, the viewer."""
    sources = "\n".join(
        f'<script type="text/plain" id="meshgen-js-{name}">{_asset(name)}</script>'
        for name in MODULES
    )
    order = json.dumps(list(MODULES))
    return (
        f"<!-- The 3D view uses three.js {three_version()}, included below under its license:\n"
        f"{_asset('three-LICENSE.txt')}-->\n{sources}\n"
        f'<script type="application/json" id="meshgen-js-modules">{order}</script>\n'
        f'<script type="module">{_asset("viewer.js")}</script>'
    )


def footer() -> str:
    """The line at the foot of a page with views: what the view is made with."""
    return (f'<p class="credits">The 3D view is drawn with three.js {three_version()} '
            "(MIT License, the notice is included in this page's source).</p>")
