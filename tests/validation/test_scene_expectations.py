"""A scene records how a model's mesh is validated (expect=, known=); every shipped demo
then passes `meshgen validate`, the built solar system too."""

from __future__ import annotations

import pytest
from meshgen.scenes import demos, read_scene, write_scene_xml
from meshgen.validation import validate
from meshgen.validation.findings import Severity
from meshgen.validation.scene import validate_scene

from meshgen import bezier
from meshgen.cli import main
from meshgen.errors import MeshgenError


@pytest.mark.parametrize("name", demos.names())
def test_every_shipped_demo_validates_clean(name, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["validate", str(demos.path(name)), "--generate-missing"]) == 0
    assert "passed" in capsys.readouterr().err


def test_the_built_solar_system_validates_clean(tmp_path):
    out = tmp_path / "solar"
    assert main(["build", str(demos.path("solar_system")), "-o", str(out),
                 "--generate-missing"]) == 0
    assert main(["validate", str(out / "solar_system.xml")]) == 0
    # the teapot's contact point is still reported, as a note saying why
    assert main(["validate", str(out / "solar_system.xml"), "--format", "json", "-o",
                 str(tmp_path / "r.json")]) == 0
    text = (tmp_path / "r.json").read_text()
    assert "NON_MANIFOLD_VERTICES" in text and "the scene records it" in text


def test_the_teapot_without_its_record_still_fails():
    # the record is what passes it: the finding itself stays an error
    report = validate(bezier.teapot(6), expect="open")
    assert report.errors == 1
    assert report.meshes[0].finding("NON_MANIFOLD_VERTICES").severity == Severity.ERROR


SCENE = """<scene>
  <group name="g">
    <models>
      <model file="m.3d" expect="open" known="NON_MANIFOLD_VERTICES, NORMALS_DISAGREE" />
    </models>
  </group>
</scene>
"""

WORLD = """<world>
  <group>
    <models>
      <model file="m.3d" expect="closed" known="NON_MANIFOLD_VERTICES" />
    </models>
  </group>
</world>
"""


def _write(tmp_path, text, level=2):
    from meshgen.exporters import write_mesh
    write_mesh(bezier.teapot(level), tmp_path / "m.3d")
    path = tmp_path / "s.xml"
    path.write_text(text)
    return path


def test_both_dialects_read_expect_and_known(tmp_path):
    scene = read_scene(_write(tmp_path, SCENE), mesh_loader=None)
    (model,) = [m for _, m in scene.models()]
    assert model.expect == "open"
    assert model.known == ("NON_MANIFOLD_VERTICES", "NORMALS_DISAGREE")
    assert not scene.warnings
    world = read_scene(_write(tmp_path, WORLD), mesh_loader=None)
    (model,) = [m for _, m in world.models()]
    assert model.expect == "closed" and model.known == ("NON_MANIFOLD_VERTICES",)
    assert not world.warnings


def test_the_writer_keeps_them(tmp_path):
    scene = read_scene(_write(tmp_path, SCENE), mesh_loader=None)
    out = tmp_path / "again.xml"
    write_scene_xml(scene, out)
    text = out.read_text()
    assert 'expect="open"' in text and 'known="NON_MANIFOLD_VERTICES NORMALS_DISAGREE"' in text
    (model,) = [m for _, m in read_scene(out, mesh_loader=None).models()]
    assert model.expect == "open" and model.known == ("NON_MANIFOLD_VERTICES", "NORMALS_DISAGREE")


def test_known_codes_become_notes_and_expect_is_used(tmp_path):
    from meshgen import exporters
    scene = read_scene(_write(tmp_path, SCENE), mesh_loader=exporters.read_mesh)
    report = validate_scene(scene)
    section = report.meshes[0]
    assert section.expect == "open"
    assert report.errors == 0
    for code in ("NON_MANIFOLD_VERTICES", "NORMALS_DISAGREE"):
        finding = section.finding(code)
        assert finding.severity == Severity.INFO and "the scene records it" in finding.message
    # the world file says closed: the teapot's boundary is then an error, and not known
    world = read_scene(_write(tmp_path, WORLD), mesh_loader=exporters.read_mesh)
    section = validate_scene(world).meshes[0]
    assert section.expect == "closed"
    assert section.finding("BOUNDARY_EDGES").severity == Severity.ERROR
    assert section.finding("NORMALS_DISAGREE").severity == Severity.ERROR


@pytest.mark.parametrize("attribute, message", [
    ('expect="ajar"', "expect= must be open or closed"),
    ('known="non-manifold"', "known= lists validation codes"),
])
def test_bad_values_are_errors_naming_the_line(tmp_path, attribute, message):
    path = _write(tmp_path, SCENE.replace('expect="open"', attribute)
                  if "expect" in attribute else SCENE.replace(
                      'known="NON_MANIFOLD_VERTICES, NORMALS_DISAGREE"', attribute))
    with pytest.raises(MeshgenError, match=message) as caught:
        read_scene(path, mesh_loader=None)
    assert "s.xml" in str(caught.value) and ":4" in str(caught.value)


def test_an_unknown_code_is_an_error_naming_the_scene(tmp_path, capsys):
    path = _write(tmp_path, SCENE.replace("NORMALS_DISAGREE", "NOT_A_CODE"))
    assert main(["validate", str(path)]) == 1
    err = capsys.readouterr().err
    assert "NOT_A_CODE" in err and "s.xml" in err
