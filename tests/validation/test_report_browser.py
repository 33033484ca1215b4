"""The HTML report's 3D view in a real browser: Debian's Chromium, headless, from file://.

The report is made by the command line from issue 16's defect sphere (24x12, four
triangles deleted, one flipped). The defect's elements are those the corpus planted
(the hole's edges, the flipped triangle's corners, known from the edit itself); the
tests read the camera from the page (window.meshgenView), project the elements with
their own look-at and perspective matrices, and look at the screenshot's pixels there.
"""

from __future__ import annotations

import base64
import io
import json
import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import validation_corpus as corpus
from meshgen.validation.highlights import COLORS
from PIL import Image, ImageColor

from meshgen import exporters
from meshgen.cli import main

CHROMIUM = Path("/usr/bin/chromium")
# Chromium as root needs --no-sandbox; the rest keep it from reaching out to a network
# this machine does not have (its background services would log errors otherwise)
FLAGS = ["--no-sandbox", "--headless", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
VIEWPORT = {"width": 1000, "height": 800}


@pytest.fixture(scope="session")
def browser(tmp_path_factory):
    """One headless Chromium for the session (a fresh profile folder of its own)."""
    assert CHROMIUM.exists() or shutil.which("chromium"), "make system installs chromium"
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        context = playwright.chromium.launch_persistent_context(
            tmp_path_factory.mktemp("chromium-profile"), executable_path=str(CHROMIUM),
            args=FLAGS, headless=True, viewport=VIEWPORT, device_scale_factor=1)
        yield context
        context.close()


@pytest.fixture(scope="module")
def report(tmp_path_factory) -> Path:
    """The defect sphere's HTML report with the 3D view, written by `meshgen validate`."""
    folder = tmp_path_factory.mktemp("report")
    exporters.write_mesh(corpus.issue_sphere().mesh, folder / "defects.3d")
    out = folder / "defects.html"
    assert main(["validate", str(folder / "defects.3d"), "-o", str(out), "--interactive",
                 "--no-pictures"]) == 1
    return out


@pytest.fixture(scope="module")
def page(browser, report):
    """The report opened from disk, its view ready; console errors collected."""
    page = browser.new_page()
    page.problems = []
    page.on("console", lambda m: m.type == "error" and page.problems.append(m.text))
    page.on("pageerror", lambda e: page.problems.append(str(e)))
    page.goto(report.as_uri())
    page.wait_for_function("window.meshgenView && window.meshgenView.ready", timeout=60_000)
    yield page
    page.close()


# -- the test's own geometry -------------------------------------------------------------------
def project(state: dict, points: np.ndarray) -> np.ndarray:
    """Pixel (x, y) in the canvas of world points, by the page's camera state."""
    eye, target, up = (np.array(state[k], dtype=np.float64) for k in ("position", "target", "up"))
    back = eye - target
    back /= np.linalg.norm(back)
    right = np.cross(up, back)
    right /= np.linalg.norm(right)
    true_up = np.cross(back, right)
    rel = np.asarray(points, dtype=np.float64) - eye
    x, y, z = rel @ right, rel @ true_up, rel @ back
    assert (z < 0).all(), "in front of the camera"
    f = 1.0 / math.tan(math.radians(state["fov"]) / 2)
    ndc_x = f / state["aspect"] * x / -z
    ndc_y = f * y / -z
    rect = state["rect"]
    return np.stack([rect["left"] + (ndc_x + 1) / 2 * rect["width"],
                     rect["top"] + (1 - ndc_y) / 2 * rect["height"]], axis=1)


def shot(page) -> np.ndarray:
    """The page's viewport as an (H, W, 3) int array (the canvas where its rect says)."""
    return np.asarray(Image.open(io.BytesIO(page.screenshot())).convert("RGB")).astype(int)


def centre_of(state: dict) -> np.ndarray:
    rect = state["rect"]
    return np.array([rect["left"] + rect["width"] / 2, rect["top"] + rect["height"] / 2])


def near_colour(picture: np.ndarray, colour: str, state: dict, tolerance: int = 60) -> np.ndarray:
    """Pixels of the canvas (not the legend's swatches) within `tolerance` of a colour."""
    found = np.abs(picture - np.array(ImageColor.getrgb(colour))).sum(axis=2) < tolerance
    rect = state["rect"]
    inside = np.zeros_like(found)
    top, left = math.ceil(rect["top"]), math.ceil(rect["left"])
    inside[top:int(rect["top"] + rect["height"]), left:int(rect["left"] + rect["width"])] = True
    return found & inside


def state(page) -> dict:
    return page.evaluate("meshgenView.views[0].state()")


# -- the tests ---------------------------------------------------------------------------------
def test_the_report_opens_from_disk_with_no_console_errors(page, tmp_path):
    assert page.url.startswith("file://")
    assert page.evaluate("meshgenView.views.length") == 1
    page.evaluate("document.querySelector('.view').scrollIntoView()")
    picture = shot(page)
    Image.fromarray(picture.astype(np.uint8)).save(tmp_path / "view.png")
    view = state(page)
    height = view["rect"]["height"]
    assert view["rect"]["top"] >= 0 and view["rect"]["top"] + height <= VIEWPORT["height"]
    # the sphere (radius 1 at the origin) covers the pixels its projection says and no
    # others: its centre is surface, a point well outside its outline is background
    centre = project(view, np.zeros((1, 3)))[0]
    corner = np.array([view["rect"]["left"], view["rect"]["top"]]).astype(int) + 3
    background = picture[corner[1], corner[0]]
    assert np.abs(picture[int(centre[1]), int(centre[0])] - background).sum() > 60
    distance = np.linalg.norm(np.subtract(view["position"], view["target"]))
    # the outline's radius in pixels: the tangent cone's half angle through the projection
    rim = math.tan(math.asin(1 / distance)) / math.tan(math.radians(view["fov"]) / 2) * height / 2
    outside = (centre + [1.2 * rim, 0]).astype(int)
    inside = (centre + [0.8 * rim, 0]).astype(int)
    assert np.abs(picture[inside[1], inside[0]] - background).sum() > 60
    assert np.abs(picture[outside[1], outside[0]] - background).sum() < 10
    assert page.problems == []


def test_clicking_a_finding_row_frames_the_hole_and_its_loop_is_drawn_there(page):
    before = state(page)
    loop = np.unique(corpus.issue_sphere().facts["hole"].reshape(-1, 3), axis=0)
    assert len(loop) == 6
    page.locator('tr[data-code="BOUNDARY_EDGES"]').click()
    after = state(page)
    assert np.linalg.norm(np.subtract(after["position"], before["position"])) > 0.1
    rect = after["rect"]
    size = min(rect["width"], rect["height"])
    corners = project(after, loop)
    middle = (corners.min(axis=0) + corners.max(axis=0)) / 2
    assert np.abs(middle - centre_of(after)).max() < 0.1 * size
    span = corners.max(axis=0) - corners.min(axis=0)
    assert span.max() > 0.15 * size  # framed close, not a speck
    assert (corners >= [rect["left"], rect["top"]]).all()
    assert (corners < [rect["left"] + rect["width"], rect["top"] + rect["height"]]).all()
    # the loop's thick line passes through each of its projected vertices ...
    picture = shot(page)
    magenta = near_colour(picture, COLORS["BOUNDARY_EDGES"], after)
    for x, y in corners.round().astype(int):
        assert magenta[max(y - 4, 0):y + 5, max(x - 4, 0):x + 5].any(), (x, y)
    # ... and no magenta is drawn far from the loop's box
    ys, xs = np.nonzero(magenta)
    low, high = corners.min(axis=0) - 12, corners.max(axis=0) + 12
    assert ((xs >= low[0]) & (xs <= high[0]) & (ys >= low[1]) & (ys <= high[1])).all()
    assert page.locator("tr.framed").get_attribute("data-code") == "BOUNDARY_EDGES"
    assert page.problems == []


def test_the_flipped_triangle_is_tinted_where_it_projects_and_toggles_off(page):
    triangle = corpus.issue_sphere().facts["flipped"]
    page.locator('tr[data-code="INCONSISTENT_WINDING"]').click()
    # the texture-flip tint covers the same triangle: hide it and the normals
    for code in ("UV_WINDING_FLIPPED", "NORMALS_DISAGREE"):
        page.locator(f'.view input[data-code="{code}"]').uncheck()
    view = state(page)
    corners = project(view, triangle)
    centre = corners.mean(axis=0)
    assert np.abs(centre - centre_of(view)).max() < 60
    colour = COLORS["INCONSISTENT_WINDING"]
    inner = corners * 0.7 + centre * 0.3  # towards the centre, off the edges' lines
    picture = shot(page)
    tinted = near_colour(picture, colour, view)
    for x, y in np.vstack([centre, inner]).round().astype(int):
        assert tinted[y, x], (x, y, picture[y, x])
    page.locator('.view input[data-code="INCONSISTENT_WINDING"]').uncheck()
    x, y = centre.round().astype(int)
    assert not near_colour(shot(page), colour, view)[y, x]
    assert state(page)["visible"]["INCONSISTENT_WINDING"] is False
    assert page.problems == []


SCENE = """<scene>
  <group name="left"><translate X="-2" Y="0" Z="0"/>
    <models><model file="defects.3d"/></models></group>
  <group name="right"><translate X="2" Y="0" Z="0"/>
    <rotate angle="90" axisX="0" axisY="1" axisZ="0"/>
    <models><model file="defects.3d"/><model file="ball.3d"/></models></group>
</scene>
"""


def ball():
    from meshgen.shapes import sphere

    return sphere(0.5, 12, 8)


def write_scene(folder: Path) -> Path:
    """Issue 16's sphere placed twice (one placement turned), and a clean ball."""
    exporters.write_mesh(corpus.issue_sphere().mesh, folder / "defects.3d")
    exporters.write_mesh(ball(), folder / "ball.3d")
    (folder / "scene.xml").write_text(SCENE)
    return folder / "scene.xml"


@pytest.fixture(scope="module")
def scene_report(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("scene")
    out = folder / "scene.html"
    assert main(["validate", str(write_scene(folder)), "-o", str(out), "--interactive",
                 "--no-pictures"]) == 1
    return out


def test_a_scene_gets_one_view_of_the_whole_scene_with_each_placement_drawn(scene_report):
    page = scene_report.read_text()
    (found,) = re.findall(r'<script type="application/json" class="view-data">(.*?)</script>',
                          page, re.S)
    data = json.loads(found)
    # both placements of the sphere and the ball, all in one surface
    sphere = corpus.issue_sphere().mesh
    positions = np.frombuffer(base64.b64decode(data["positions"]), "<f4").reshape(-1, 3)
    assert len(positions) == 2 * sphere.vertex_count + ball().vertex_count
    assert positions[:, 0].min() < -2.9 and positions[:, 0].max() > 2.9
    # the hole drawn on each placement: the planted edges moved by each world matrix
    hole = corpus.issue_sphere().facts["hole"].reshape(-1, 3)
    turn = np.array([[0, 0, 1], [0, 1, 0], [-1, 0, 0]], dtype=float)  # 90 degrees about +Y
    expected = np.concatenate([hole + [-2, 0, 0], hole @ turn.T + [2, 0, 0]])
    (boundary,) = [g for g in data["groups"] if g["code"] == "BOUNDARY_EDGES"]
    drawn = np.frombuffer(base64.b64decode(boundary["lines"]), "<f4").reshape(-1, 3)
    assert len(drawn) == len(expected) == 24
    assert np.allclose(np.unique(drawn.round(4), axis=0), np.unique(expected.round(4), axis=0),
                       atol=1e-4)
    # the sphere's section holds the view, the ball's points to it
    assert data["sections"] == [0, 1]
    assert page.count('class="view" data-view=') == 1
    assert 'href="#mesh-0">the first of its sections</a>' in page



def test_in_the_scene_view_a_row_frames_the_placed_holes(browser, scene_report):
    page = browser.new_page()
    problems = []
    page.on("console", lambda m: m.type == "error" and problems.append(m.text))
    page.on("pageerror", lambda e: problems.append(str(e)))
    page.goto(scene_report.as_uri())
    page.wait_for_function("window.meshgenView && window.meshgenView.ready", timeout=60_000)
    assert page.evaluate("meshgenView.views.map(v => v.sections)") == [[0, 1]]
    before = state(page)
    page.locator('#mesh-0 tr[data-code="BOUNDARY_EDGES"]').click()
    after = state(page)
    assert np.linalg.norm(np.subtract(after["position"], before["position"])) > 0.1
    hole = corpus.issue_sphere().facts["hole"].reshape(-1, 3)
    turn = np.array([[0, 0, 1], [0, 1, 0], [-1, 0, 0]], dtype=float)
    corners = project(after, np.concatenate([hole + [-2, 0, 0], hole @ turn.T + [2, 0, 0]]))
    middle = (corners.min(axis=0) + corners.max(axis=0)) / 2
    assert np.abs(middle - centre_of(after)).max() < 0.1 * after["rect"]["height"]
    # magenta only where the placed holes project (a hole drawn unmoved would be elsewhere)
    ys, xs = np.nonzero(near_colour(shot(page), COLORS["BOUNDARY_EDGES"], after))
    low, high = corners.min(axis=0) - 12, corners.max(axis=0) + 12
    assert len(xs) > 50
    assert ((xs >= low[0]) & (xs <= high[0]) & (ys >= low[1]) & (ys <= high[1])).all()
    assert problems == []
    page.close()


def test_a_report_of_many_meshes_draws_every_view(browser, tmp_path):
    # more views than the about 16 WebGL contexts a browser keeps: one renderer draws all
    from meshgen.validation import validate_meshes

    from meshgen.pipeline.report_view import add_views
    from meshgen.shapes import sphere

    meshes = [sphere(1.0, 8, 6) for _ in range(20)]
    report = add_views(validate_meshes([(f"ball {i}", m) for i, m in enumerate(meshes)],
                                       highlight=True), meshes)
    out = tmp_path / "many.html"
    out.write_text(report.to_html(), encoding="utf-8")
    page = browser.new_page()
    problems = []
    page.on("console", lambda m: m.type in ("error", "warning") and problems.append(m.text))
    page.goto(out.as_uri())
    page.wait_for_function("window.meshgenView && window.meshgenView.ready", timeout=60_000)
    assert page.evaluate("meshgenView.views.length") == 20
    for index in (0, 19):
        page.evaluate(f"document.querySelectorAll('.view')[{index}].scrollIntoView()")
        view = page.evaluate(f"meshgenView.views[{index}].state()")
        picture = shot(page)
        centre = project(view, np.zeros((1, 3)))[0].astype(int)
        corner = np.array([view["rect"]["left"], view["rect"]["top"]]).astype(int) + 3
        assert np.abs(picture[centre[1], centre[0]] - picture[corner[1], corner[0]]).sum() > 60
    assert [p for p in problems if "GPU stall" not in p] == []
    page.close()
