"""The HTML report's 3D view without a browser: its three.js is the locked one, the page is
self-contained, big meshes fall back to a note, and --interactive needs an HTML report.
(tests/validation/test_report_browser.py opens the page in Chromium.)
"""

from __future__ import annotations

import base64
import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import validation_corpus as corpus
from meshgen.validation import Report, interactive, validate

from meshgen import exporters
from meshgen.cli import main
from meshgen.pipeline.report_view import add_views

ROOT = Path(__file__).resolve().parents[2]
THREE = ROOT / "tools" / "node_modules" / "three"


def test_the_shipped_three_is_the_locked_npm_version_byte_for_byte():
    lock = json.loads((ROOT / "tools" / "package-lock.json").read_text())
    locked = lock["packages"]["node_modules/three"]["version"]
    assert interactive.three_version() == locked
    installed = json.loads((THREE / "package.json").read_text())["version"]
    assert installed == locked, "make node_tools installs the lock"
    copied = {"three.core.js": "build/three.core.js", "three.module.js": "build/three.module.js",
              "OrbitControls.js": "examples/jsm/controls/OrbitControls.js",
              "three-LICENSE.txt": "LICENSE"}
    copied |= {name: f"examples/jsm/lines/{name}" for name in interactive.MODULES
               if name.startswith("Line")}
    assert set(interactive.MODULES) <= set(copied)
    for name, source in copied.items():
        assert (interactive.ASSETS / name).read_bytes() == (THREE / source).read_bytes(), name


def test_the_inlined_scripts_cannot_end_their_script_element_early():
    for name in (*interactive.MODULES, "viewer.js"):
        text = (interactive.ASSETS / name).read_text().lower()
        assert "</script" not in text and "<!--" not in text, name


def test_pyproject_ships_the_assets_as_package_data():
    text = (ROOT / "pyproject.toml").read_text()
    assert re.search(r'"meshgen\.validation" = \["assets/\*"\]', text)


def with_view(mesh) -> Report:
    return add_views(validate(mesh, highlight=True), [mesh])


@pytest.fixture(scope="module")
def defects_page() -> str:
    return with_view(corpus.issue_sphere().mesh).to_html()


def test_the_page_with_a_view_loads_nothing_from_elsewhere(defects_page):
    tags = re.findall(r"<(?:script|link|img|iframe)\b[^>]*>", defects_page)
    assert tags and not [t for t in tags if re.search(r"\b(?:src|href)=", t)]
    assert "Three.js Authors" in defects_page and "Permission is hereby granted" in defects_page
    assert defects_page.count('type="text/plain" id="meshgen-js-') == len(interactive.MODULES)


def test_the_view_data_holds_the_surface_and_a_group_per_drawn_code(defects_page):
    found = re.search(r'<script type="application/json" class="view-data">(.*?)</script>',
                      defects_page, re.S)
    data = json.loads(found.group(1))
    mesh = corpus.issue_sphere().mesh
    positions = np.frombuffer(base64.b64decode(data["positions"]), "<f4")
    assert np.array_equal(positions.reshape(-1, 3), mesh.positions)
    groups = {g["code"]: g for g in data["groups"]}
    assert set(groups) == {"BOUNDARY_EDGES", "INCONSISTENT_WINDING", "NORMALS_DISAGREE",
                           "UV_WINDING_FLIPPED", "SEAMS"}
    # the hole's loop of 6 edges is drawn as 6 segments (2 points of 3 floats each)
    assert len(base64.b64decode(groups["BOUNDARY_EDGES"]["lines"])) == 6 * 6 * 4
    assert groups["SEAMS"]["shown"] is False and groups["BOUNDARY_EDGES"]["shown"] is True
    # every row of the findings table can frame its elements
    assert set(re.findall(r'<tr data-code="([A-Z_]+)">', defects_page)) == set(groups)


def test_a_mesh_over_the_limit_gets_a_note_and_no_three(monkeypatch):
    monkeypatch.setattr(interactive, "TRIANGLE_LIMIT", 100)
    mesh = corpus.issue_sphere().mesh
    page = with_view(mesh).to_html()
    assert f"{mesh.triangle_count:,} triangles to draw, over the limit of 100" in page
    assert "meshgen-js-three.core.js" not in page and "view-data" not in page


def test_without_interactive_the_page_has_no_view():
    page = validate(corpus.issue_sphere().mesh).to_html()
    assert "three.js" not in page.lower() and 'class="view' not in page


def test_interactive_needs_an_html_report(tmp_path, capsys):
    path = tmp_path / "defects.3d"
    exporters.write_mesh(corpus.issue_sphere().mesh, path)
    assert main(["validate", str(path), "--interactive", "-o", str(tmp_path / "r.md")]) == 2
    assert "--interactive needs an HTML report" in capsys.readouterr().err
    assert not (tmp_path / "r.md").exists()


def test_the_cli_writes_the_view(tmp_path):
    path = tmp_path / "defects.3d"
    exporters.write_mesh(corpus.issue_sphere().mesh, path)
    out = tmp_path / "r.html"
    done = subprocess.run([sys.executable, "-m", "meshgen", "validate", str(path), "-o", str(out),
                           "--interactive", "--no-pictures"], capture_output=True, text=True)
    assert done.returncode == 1, done.stderr
    page = out.read_text()
    assert 'class="view" data-view="0"' in page and "window.meshgenView" in page



def test_a_scene_after_other_files_points_its_models_at_its_own_view(tmp_path):
    import meshgen.scenes

    from meshgen.pipeline.validate import ValidateOptions, validate_files
    from meshgen.shapes import box

    mesh = tmp_path / "box.3d"
    exporters.write_mesh(box(1.0, 1.0, 1.0), mesh)
    solar = Path(meshgen.scenes.__file__).parent / "demos" / "solar_system.xml"
    report = validate_files([mesh, solar],
                            ValidateOptions(interactive=True, generate_missing=True))
    scene = [i for i, m in enumerate(report.meshes) if m.name.startswith("solar_system.xml")]
    assert scene[0] == 1 and len(scene) >= 2
    assert "positions" in report.meshes[scene[0]].view  # the scene's one view
    for i in scene[1:]:
        assert report.meshes[i].view == {"in": scene[0]}, i
