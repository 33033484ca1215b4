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
from meshgen.validation.findings import Severity
from meshgen.validation.highlights import Highlight

from meshgen import geometry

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


def _floats(array: np.ndarray) -> str:
    """float32 data of an array, or "" when it is empty (the page then draws nothing)."""
    flat = np.asarray(array, dtype=np.float64).reshape(-1)
    return _b64(flat, "<f4") if len(flat) else ""


def _segments(highlight: Highlight) -> np.ndarray:
    """The highlight's lines as (K, 2, 3) segments: its loops closed, then its segments."""
    return np.concatenate([geometry.loop_segments(highlight.loops),
                           highlight.segments.reshape(-1, 2, 3)])


def _group(section: int, highlight: Highlight) -> dict:
    view = highlight.view
    return {
        "section": section,
        "code": highlight.code,
        "colour": highlight.color,
        "count": highlight.count,
        # notes (seams, several components) start hidden: errors and warnings come first
        "shown": highlight.severity <= Severity.WARNING,
        "width": highlight.width,
        "lines": _floats(_segments(highlight)),
        "normals": _floats(highlight.normals),
        "points": _floats(highlight.points),
        "triangles": _floats(highlight.triangles),
        "camera": None if view is None else {
            "position": list(view.eye), "target": list(view.target), "up": list(view.up),
            "fov": view.fov},
    }


def view_data(positions: np.ndarray, triangles: np.ndarray,
              highlights: Mapping[int, Sequence[Highlight]], caption: str = "") -> dict:
    """The JSON-safe data of one view: the surface and one group per highlight.

    positions (N, 3) and triangles (M, 3): the surface as drawn (a scene's models placed);
    highlights: {report section index: its highlights (`meshgen.validation.highlights`)}
    in the same coordinates, each with the camera that frames its elements; a click on a
    row of those sections' findings tables frames the row's code. caption: a line above.
    """
    positions = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    finite = np.isfinite(positions).all(axis=1)
    box = geometry.bounds(positions)
    # a NaN corner would poison three's bounding spheres: those triangles are left out
    drawn = triangles[finite[triangles].all(axis=1)]
    return {
        "positions": _floats(np.where(finite[:, None], positions, 0.0)),
        "triangles": _b64(drawn.reshape(-1), "<u4"),
        "bounds": np.zeros((2, 3)).tolist() if box is None else box.tolist(),
        "background": BACKGROUND,
        "caption": caption,
        "sections": sorted(highlights),
        "groups": [_group(i, h) for i, found in highlights.items() for h in found],
    }


def too_large(triangles: int) -> str:
    """The note shown instead of a view over the limit."""
    return (f"No interactive view: {triangles:,} triangles to draw, over the limit of "
            f"{TRIANGLE_LIMIT:,} for the view; the pictures show them.")


def shown_in(index: int) -> str:
    """The markup of a scene's section whose model is drawn in another section's view."""
    return (f'<div class="view none"><p class="note">This model is drawn in the 3D view of '
            f'its scene, in <a href="#mesh-{index}">the first of its sections</a>; its '
            "rows frame it there.</p></div>")


def _json_script(data: dict) -> str:
    # "<" escaped as JSON allows, so no "</script>" or "<!--" can end the element early
    text = json.dumps(data, separators=(",", ":"), allow_nan=False).replace("<", "\\u003c")
    return f'<script type="application/json" class="view-data">{text}</script>'


def view_block(index: int, data: dict | None, triangles: int) -> str:
    """The markup of one view: toggles per finding code, the canvas, and the view's data."""
    if data is None:
        note = html.escape(too_large(triangles))
        return f'<div class="view none"><p class="note">{note}</p></div>'
    codes: dict[str, dict] = {}
    for g in data["groups"]:
        entry = codes.setdefault(g["code"], {"colour": g["colour"], "count": 0, "shown": False})
        entry["count"] += g["count"]
        entry["shown"] |= g["shown"]
    toggles = "".join(
        f'<label><input type="checkbox"{" checked" if c["shown"] else ""} '
        f'data-code="{html.escape(code)}">'
        f'<span class="swatch" style="background:{html.escape(c["colour"])}"></span>'
        f'{html.escape(code)} {c["count"]:,}</label>'
        for code, c in codes.items()
    )
    caption = (f'<p class="caption">{html.escape(data["caption"])}</p>'
               if data.get("caption") else "")
    hint = ("Drag to turn, right-drag to pan, scroll to zoom; click a finding's row to frame "
            "its elements, double-click the view to see all.")
    return (
        f'<div class="view" data-view="{index}">{caption}'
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
.view .hint, .view .note, .view .caption { color: var(--muted); font-size: 13px;
                                          margin: 6px 0 8px; }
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
