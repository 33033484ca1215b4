"""The 2020/21 writer: read, write, read again gives an equal scene."""

import shutil

import numpy as np
import pytest
from meshgen.scenes import Model, Node, Scene, Translate, demos, read_scene, write_scene_xml

from meshgen.errors import MeshgenError
from tests.scenes.helpers import COURSE_FILES, OUTSIDE


def same_content(a: Scene, b: Scene) -> None:
    assert a.root == b.root
    assert a.camera == b.camera


@pytest.mark.parametrize("source", COURSE_FILES, ids=lambda p: p.name)
def test_course_file_round_trip(source, tmp_path):
    copy = tmp_path / source.name
    shutil.copy(source, copy)
    allow = source.name in OUTSIDE
    first = read_scene(copy, allow_outside=allow)
    out = tmp_path / "written.xml"
    write_scene_xml(first, out)
    second = read_scene(out, allow_outside=allow)
    same_content(first, second)
    # everything is written in the course's own spelling; only the (very long) times of a
    # file that probably meant milliseconds still deserve their warning
    assert all("if it is milliseconds" in w for w in second.warnings)
    assert len(second.warnings) == sum("if it is milliseconds" in w for w in first.warnings)
    assert second.dialect == "scene"
    # and once more: the text is stable
    again = tmp_path / "again.xml"
    write_scene_xml(second, again)
    assert again.read_text() == out.read_text()


@pytest.mark.parametrize("name", demos.names())
def test_demo_round_trip(name, tmp_path):
    # a copy of the demo and its textures, so that the written file sits beside its
    # source (the paths stay as the demo wrote them) without writing into the package
    shutil.copytree(demos.FOLDER / "textures", tmp_path / "textures")
    source = shutil.copy(demos.path(name), tmp_path)
    first = read_scene(source)
    out = tmp_path / f"roundtrip-{name}.xml"
    write_scene_xml(first, out)
    second = read_scene(out)
    assert [m.file for _, m in second.models()] == [m.file for _, m in first.models()]
    same_content(first, second)
    assert second.warnings == []


def test_writing_elsewhere_rewrites_paths_to_the_same_files(tmp_path):
    source = demos.path("solar_system")
    first = read_scene(source)
    (tmp_path / "out").mkdir()
    out = tmp_path / "out" / "solar.xml"
    write_scene_xml(first, out)
    second = read_scene(out, allow_outside=True)
    pairs = list(zip((m for _, m in first.models()), (m for _, m in second.models())))
    assert pairs and all(a.path == b.path and a.texture == b.texture for a, b in pairs)
    assert all(a.file != b.file for a, b in pairs)  # now relative to the new folder


def test_numbers_round_trip_exactly(write_xml):
    value = 0.1 + 0.2  # 0.30000000000000004
    scene = Scene(root=Node(children=[Node(name="g", transforms=[Translate((value, 1e-300,
                                                                               -7e22))])]))
    path = write_xml("")
    write_scene_xml(scene, path)
    back = read_scene(path)
    assert back.root.children[0].transforms == [Translate((value, 1e-300, -7e22))]


def test_generator_comments_are_written_back(write_xml):
    path = write_xml("<world><group><models><model file='b.3d'>"
                     "<!-- generator box 2 3 other.3d --></model></models></group></world>")
    scene = read_scene(path)
    out = path.with_name("out.xml")
    write_scene_xml(scene, out)
    assert "<!-- generator box 2 3 b.3d -->" in out.read_text()
    assert read_scene(out).models()[0][1].generator == ("box", "2", "3")


def test_a_failed_write_leaves_the_old_file(tmp_path):
    target = tmp_path / "scene.xml"
    target.write_text("old")

    class Weird:
        period = None

        def matrix_at(self, t=0.0, state=None):
            return np.eye(4)

    scene = Scene(root=Node(children=[Node(transforms=[Weird()])]))
    with pytest.raises(MeshgenError, match="cannot write a Weird"):
        write_scene_xml(scene, target)
    assert target.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scene.xml"]


def test_a_model_without_a_scene_path_keeps_its_file(tmp_path):
    scene = Scene(root=Node(models=[Model(file="x/y.3d")]))
    write_scene_xml(scene, tmp_path / "s.xml")
    assert read_scene(tmp_path / "s.xml").root.models[0].file == "x/y.3d"
