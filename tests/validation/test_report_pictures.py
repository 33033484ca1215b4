"""The HTML report's pictures point at the defects: a pixel check against our own projection.

Issue 16's sphere (one hole, one flipped triangle) is validated by the command into an
HTML page; its pictures are decoded from the page and each highlight colour's pixels are
found. The test projects the planted elements itself (a pinhole camera from the view each
picture records: eye, target, up, vertical fov) and checks that the coloured pixels
exist and that their centre lies within a few pixels of the projected elements' centre.
A clean mesh's picture has none of the highlight colours; a scene's model is drawn
where the scene places it.
"""

import base64
import html
import io
import json
import re

import numpy as np
import pytest
import validation_corpus as corpus
from meshgen.validation.highlights import COLORS
from PIL import Image

from meshgen import exporters
from meshgen.cli import main
from meshgen.shapes import box, sphere

SIZE = (360, 270)  # the rendered part of each picture; the legend strip is below it
NEAR = 4.0  # pixels between the projected centre and the centre of the coloured pixels
FIGURE = re.compile(
    r'<figure class="(?P<kind>[^"]+)"(?: data-code="(?P<code>[^"]*)")?'
    r"(?: data-view='(?P<view>[^']*)')?><img alt=\"[^\"]*\" "
    r'src="data:image/png;base64,(?P<png>[A-Za-z0-9+/=]+)">'
)
# the scene places the defect sphere a quarter turn about +Y, then 3 along X
SCENE = """<scene>
<group><translate X="3" Y="0" Z="0"/><rotate angle="90" axisX="0" axisY="1" axisZ="0"/>
<models><model file="defects.3d"/></models></group>
<group><translate X="-2" Y="0" Z="0"/><models><model file="cube.3d"/></models></group>
</scene>
"""
QUARTER_TURN_THEN_SHIFT = np.array([[0, 0, 1, 3], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]],
                                   dtype=float)


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    folder = tmp_path_factory.mktemp("pictures")
    case = corpus.issue_sphere()
    exporters.write_mesh(case.mesh, folder / "defects.3d")
    exporters.write_mesh(sphere(1.0, 24, 12), folder / "clean.3d")
    exporters.write_mesh(box(1.0), folder / "cube.3d")
    (folder / "scene.xml").write_text(SCENE)
    codes = {
        "defects": main(["validate", str(folder / "defects.3d"), "-o",
                         str(folder / "defects.html")]),
        "clean": main(["validate", str(folder / "clean.3d"), "-o", str(folder / "clean.html")]),
        "scene": main(["validate", str(folder / "scene.xml"), "--format", "html", "-o",
                       str(folder / "scene.html")]),
    }
    texts = {name: (folder / f"{name}.html").read_text() for name in codes}
    return case, codes, texts


def figures(page: str, section: str | None = None) -> list[dict]:
    """Each picture of the page (or of the section whose heading starts with `section`)."""
    if section is not None:
        start = page.index(f"<h2>{html.escape(section)}")
        end = page.find('<section class="mesh"', start)
        page = page[start:end if end >= 0 else None]
    found = []
    for m in FIGURE.finditer(page):
        image = np.asarray(Image.open(io.BytesIO(base64.b64decode(m["png"]))).convert("RGB"))
        found.append({"kind": m["kind"], "codes": (m["code"] or "").split(),
                      "view": json.loads(html.unescape(m["view"])) if m["view"] else None,
                      "pixels": image})
    return found


def project(view: dict, points: np.ndarray) -> np.ndarray:
    """(K, 2) pixel positions (x right, y down) of world points: our own pinhole camera."""
    eye, target, up = (np.array(view[k], dtype=float) for k in ("eye", "target", "up"))
    forward = (target - eye) / np.linalg.norm(target - eye)
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    true_up = np.cross(right, forward)
    rel = np.asarray(points, dtype=float) - eye
    depth = rel @ forward
    assert (depth > 0).all(), "the elements are behind the camera"
    focal = SIZE[1] / 2 / np.tan(np.radians(view["fov"]) / 2)
    return np.stack([SIZE[0] / 2 + focal * (rel @ right) / depth,
                     SIZE[1] / 2 - focal * (rel @ true_up) / depth], axis=1)


def perimeter_centre(view: dict, segments: np.ndarray) -> np.ndarray:
    """Centre of the projected segments as drawn lines: midpoints weighted by length."""
    ends = project(view, segments.reshape(-1, 3)).reshape(-1, 2, 2)
    length = np.linalg.norm(ends[:, 1] - ends[:, 0], axis=1)
    return (ends.mean(axis=1) * length[:, None]).sum(axis=0) / length.sum()


def coloured(pixels: np.ndarray, code: str, tolerance: int = 12) -> np.ndarray:
    """(K, 2) x, y of the rendered part's pixels in the code's highlight colour."""
    color = np.array([int(COLORS[code][i:i + 2], 16) for i in (1, 3, 5)])
    render = pixels[: SIZE[1], : SIZE[0]].astype(int)
    rows, cols = np.nonzero((np.abs(render - color) <= tolerance).all(axis=2))
    return np.stack([cols + 0.5, rows + 0.5], axis=1)


def triangle_edges(corners: np.ndarray) -> np.ndarray:
    return np.stack([corners, np.roll(corners, -1, axis=0)], axis=1)


def check_at(picture: dict, code: str, segments: np.ndarray) -> None:
    found = coloured(picture["pixels"], code)
    expected = perimeter_centre(picture["view"], segments)
    ends = project(picture["view"], segments.reshape(-1, 3)).reshape(-1, 2, 2)
    drawn_length = np.linalg.norm(ends[:, 1] - ends[:, 0], axis=1).sum()
    assert len(found) >= drawn_length, (code, len(found), drawn_length)  # lines >= 1 px wide
    assert np.linalg.norm(found.mean(axis=0) - expected) <= NEAR, (
        code, found.mean(axis=0), expected)


def test_the_defects_page_has_an_overview_and_a_close_up_per_place(pages):
    case, codes, texts = pages
    assert codes["defects"] == 1
    shots = figures(texts["defects"])
    assert [s["kind"] for s in shots] == ["overview", "close-up", "close-up"]
    # the flipped triangle's three findings share one close-up; the hole has its own
    assert shots[1]["codes"] == ["BOUNDARY_EDGES"]
    assert shots[2]["codes"] == ["INCONSISTENT_WINDING", "NORMALS_DISAGREE",
                                 "UV_WINDING_FLIPPED"]
    for shot in shots:
        assert shot["pixels"].shape[1] == SIZE[0] and shot["pixels"].shape[0] > SIZE[1]
    assert "BOUNDARY_EDGES 6" in texts["defects"]  # the legend's words are in the captions
    assert len(texts["defects"]) < 300_000


def test_the_hole_is_drawn_where_it_is(pages):
    case, _, texts = pages
    overview, hole, _ = figures(texts["defects"])
    check_at(hole, "BOUNDARY_EDGES", case.facts["hole"])
    # the overview sees that side of the sphere too
    check_at(overview, "BOUNDARY_EDGES", case.facts["hole"])


def test_the_flipped_triangle_is_drawn_where_it_is_and_hidden_from_the_overview(pages):
    case, _, texts = pages
    overview, _, flipped = figures(texts["defects"])
    check_at(flipped, "INCONSISTENT_WINDING", triangle_edges(case.facts["flipped"]))
    # the overview looks at the other side: the triangle is drawn only faintly, through
    # the sphere, never in its own colour
    assert len(coloured(overview["pixels"], "INCONSISTENT_WINDING")) == 0
    # its vertex normals are drawn from its corners
    dots = coloured(flipped["pixels"], "NORMALS_DISAGREE")
    corners = project(flipped["view"], case.facts["flipped"])
    near = [np.min(np.linalg.norm(dots - c, axis=1)) for c in corners]
    assert max(near) <= NEAR


def test_a_clean_mesh_keeps_one_picture_without_highlight_colours(pages):
    _, codes, texts = pages
    assert codes["clean"] == 0
    shots = figures(texts["clean"])
    assert len(shots) == 1
    assert shots[0]["pixels"].shape[:2] == (SIZE[1], SIZE[0])
    for code in COLORS:
        assert len(coloured(shots[0]["pixels"], code, tolerance=40)) == 0, code


def test_a_scene_draws_the_findings_where_it_places_the_model(pages):
    case, codes, texts = pages
    assert codes["scene"] == 1
    shots = figures(texts["scene"], "scene.xml: defects.3d")
    hole = next(s for s in shots if s["codes"] == ["BOUNDARY_EDGES"])
    m = QUARTER_TURN_THEN_SHIFT
    world = case.facts["hole"].reshape(-1, 3) @ m[:3, :3].T + m[:3, 3]
    check_at(hole, "BOUNDARY_EDGES", world.reshape(-1, 2, 3))
    cube = figures(texts["scene"], "scene.xml: cube.3d")
    assert len(cube) == 1
    for code in COLORS:
        assert len(coloured(cube[0]["pixels"], code, tolerance=40)) == 0, code
