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


def test_a_scene_written_elsewhere_reads_back_from_there_as_an_equal_scene(tmp_path):
    # the demo names models made by generator comments and textures under textures/;
    # another folder gets copies of the textures at the same places
    source = demos.path("solar_system")
    first = read_scene(source)
    out = tmp_path / "elsewhere" / "solar.xml"
    out.parent.mkdir()
    copied = write_scene_xml(first, out)
    second = read_scene(out)  # no --allow-outside: every name stays inside its folder
    textures = sorted({m.texture for _, m in first.models() if m.texture is not None})
    assert textures and sorted(copied) == [
        out.parent / t.relative_to(demos.FOLDER) for t in textures]
    assert all(c.read_bytes() == t.read_bytes() for c, t in zip(sorted(copied), textures))
    # the same scene, its files where the new folder's names say
    for _, model in first.models():
        model.path = out.parent / model.path.relative_to(demos.FOLDER)
        if model.texture is not None:
            model.texture = out.parent / model.texture.relative_to(demos.FOLDER)
    same_content(first, second)
    assert second.warnings == []


def test_files_outside_the_scene_folder_are_copied_by_their_bare_names(tmp_path):
    (tmp_path / "common").mkdir()
    (tmp_path / "common" / "ball.3d").write_text("a mesh")
    (tmp_path / "other").mkdir()
    (tmp_path / "other" / "ball.3d").write_text("another mesh")
    scene_file = tmp_path / "scenes" / "s.xml"
    scene_file.parent.mkdir()
    scene_file.write_text("<scene><group><models><model file='../common/ball.3d'/>"
                          "<model file='../other/ball.3d'/></models></group></scene>")
    scene = read_scene(scene_file, allow_outside=True)
    out = tmp_path / "out" / "s.xml"
    out.parent.mkdir()
    assert write_scene_xml(scene, out) == [out.parent / "ball.3d", out.parent / "ball_2.3d"]
    back = read_scene(out)
    assert [m.file for _, m in back.models()] == ["ball.3d", "ball_2.3d"]
    assert (out.parent / "ball_2.3d").read_text() == "another mesh"
    # written again: the copies are already there, byte for byte
    assert write_scene_xml(scene, out) == []


def test_a_different_file_in_the_way_of_a_copy_is_refused_and_nothing_is_written(tmp_path):
    source = demos.path("solar_system")
    scene = read_scene(source)
    out = tmp_path / "solar.xml"
    texture = next(m.texture for _, m in scene.models() if m.texture is not None)
    in_the_way = tmp_path / texture.relative_to(demos.FOLDER)
    in_the_way.parent.mkdir()
    in_the_way.write_bytes(b"my own picture")
    with pytest.raises(MeshgenError) as caught:
        write_scene_xml(scene, out)
    assert f"cannot copy {texture} to {in_the_way}: a different file" in str(caught.value)
    assert str(caught.value).startswith(str(out))
    assert in_the_way.read_bytes() == b"my own picture"
    assert sorted(p.name for p in tmp_path.rglob("*")) == sorted(["textures", in_the_way.name])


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
