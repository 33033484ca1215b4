"""Each bad scene fails with one MeshgenError naming the file, the line and the element."""

import os

import pytest
from meshgen.scenes import read_scene

from meshgen.errors import MeshgenError


def fails(path, *, line, element=None, match, **options):
    with pytest.raises(MeshgenError) as info:
        read_scene(path, **options)
    error = info.value
    assert error.file == str(path)
    assert error.line == line
    if element is not None:
        assert error.element == element
    assert match in error.message, error.message
    assert f"{path}:{line}" in str(error)
    return error


def test_malformed_xml(write_xml):
    path = write_xml("<scene>\n  <group>\n    <models>\n  </group>\n</scene>\n")
    fails(path, line=4, match="malformed XML: mismatched tag")


def test_empty_file(write_xml):
    fails(write_xml(""), line=1, match="malformed XML: no element found")


def test_entity_expansion_bomb_is_refused(write_xml):
    entities = "".join(
        f'<!ENTITY e{i} "{("&e" + str(i - 1) + ";") * 10}">' for i in range(1, 10)
    )
    text = (
        '<?xml version="1.0"?>\n'
        f'<!DOCTYPE scene [<!ENTITY e0 "lol">{entities}]>\n'
        "<scene><group><models><model file='&e9;'/></models></group></scene>\n"
    )
    fails(write_xml(text), line=2, match="refusing an XML entity declaration")


def test_external_entity_is_refused(write_xml, tmp_path):
    secret = tmp_path / "secret.txt"
    secret.write_text("do not read me")
    text = (
        '<?xml version="1.0"?>\n'
        f'<!DOCTYPE scene [<!ENTITY x SYSTEM "file://{secret}">]>\n'
        "<scene><group><models><model file='&x;'/></models></group></scene>\n"
    )
    error = fails(write_xml(text), line=2, match="refusing an XML entity declaration")
    assert "do not read me" not in str(error)


def test_external_dtd_is_refused(write_xml):
    text = '<?xml version="1.0"?>\n<!DOCTYPE scene SYSTEM "http://example.com/x.dtd">\n<scene/>'
    fails(write_xml(text), line=2, match="refusing an external XML reference")


def test_non_numeric_attribute(write_xml):
    path = write_xml('<scene>\n<group>\n<translate X="1" Y="up" />\n</group>\n</scene>')
    fails(path, line=3, element="translate", match="Y='up' is not a number")


def test_non_finite_attribute(write_xml):
    path = write_xml('<scene>\n<group>\n<scale X="inf" />\n</group>\n</scene>')
    fails(path, line=3, element="scale", match="X='inf' is not a number")


def test_fewer_than_four_path_points(write_xml):
    path = write_xml(
        "<scene>\n<group>\n"
        '<translate time="5">\n<point X="1"/>\n<point Z="1"/>\n<point X="-1"/>\n</translate>\n'
        "</group>\n</scene>"
    )
    fails(path, line=3, element="translate", match="needs at least 4 <point>s, got 3")


def test_zero_rotation_axis(write_xml):
    path = write_xml('<scene>\n<group>\n\n<rotate angle="30" axisX="0" axisY="0" axisZ="0"/>'
                     "\n</group>\n</scene>")
    fails(path, line=4, element="rotate", match="rotation axis is zero")


def test_zero_axis_on_a_spin_and_in_the_2021_dialect(write_xml):
    path = write_xml('<world>\n<group>\n<transform>\n<rotate time="4" x="0" y="0" z="0"/>'
                     "\n</transform>\n</group>\n</world>")
    fails(path, line=4, element="rotate", match="rotation axis is zero")


def test_non_positive_time(write_xml):
    path = write_xml('<scene>\n<group>\n<rotate time="0" axisY="1"/>\n</group>\n</scene>')
    fails(path, line=3, element="rotate", match="time > 0")


def test_missing_model_file(write_xml, tmp_path):
    path = write_xml("<scene>\n<group>\n<models>\n<model file='gone.3d'/>\n</models>\n"
                     "</group>\n</scene>")
    error = fails(path, line=4, element="model", match="no such model file 'gone.3d'",
                  mesh_loader=lambda p: None)
    assert str(tmp_path / "gone.3d") in error.message


def test_missing_model_file_with_a_generator_comment_suggests_generate_missing(write_xml):
    path = write_xml("<scene>\n<group>\n<models>\n"
                     "<model file='ball.3d'/> <!-- generator sphere 1 8 4 ball.3d -->\n"
                     "</models>\n</group>\n</scene>")
    error = fails(path, line=4, element="model", match="--generate-missing",
                  mesh_loader=lambda p: None)
    assert "'ball.3d'" in error.message and "generator sphere 1 8 4" in error.message


def test_missing_model_without_comment_under_generate_missing(write_xml):
    path = write_xml("<scene>\n<group>\n<models>\n<model file='gone.3d'/>\n</models>\n"
                     "</group>\n</scene>")
    fails(path, line=4, match="no generator comment", mesh_loader=lambda p: None,
          generate_missing=True)


@pytest.mark.parametrize("file", ["../elsewhere.3d", "sub/../../elsewhere.3d"])
def test_model_path_leaving_the_folder(write_xml, file):
    path = write_xml(f"<scene>\n<group>\n<models>\n<model file='{file}'/>\n</models>\n"
                     "</group>\n</scene>", name="inner/scene.xml")
    fails(path, line=4, element="model", match="outside the scene's folder")
    scene = read_scene(path, allow_outside=True)
    assert scene.models()[0][1].path == (path.parent.parent / "elsewhere.3d").resolve()


def test_absolute_model_path_outside_the_folder(write_xml, tmp_path):
    path = write_xml("<scene>\n<models>\n<model file='/etc/hostname'/>\n</models>\n</scene>")
    fails(path, line=3, element="model", match="outside the scene's folder")


def test_symlink_leaving_the_folder(write_xml, tmp_path):
    outside = tmp_path / "outside"
    outside.mkdir()
    path = write_xml("<scene>\n<models>\n<model file='link/a.3d'/>\n</models>\n</scene>",
                     name="inner/scene.xml")
    os.symlink(outside, path.parent / "link")
    fails(path, line=3, match="outside the scene's folder")


def test_texture_path_leaving_the_folder(write_xml):
    path = write_xml("<scene>\n<group>\n<models>\n"
                     "<model file='a.3d' texture='../../img.png'/>\n</models>\n"
                     "</group>\n</scene>")
    fails(path, line=4, element="model", match="texture '../../img.png' is outside")


def test_texture_element_leaving_the_folder(write_xml):
    path = write_xml("<world>\n<group>\n<models>\n<model file='a.3d'>\n"
                     "<texture file='../img.png'/>\n</model>\n</models>\n</group>\n</world>")
    fails(path, line=5, element="texture", match="outside the scene's folder")


def test_unknown_root(write_xml):
    fails(write_xml("<?xml version='1.0'?>\n<scenery/>"), line=2, match="unknown scene root")


def test_unknown_light_type(write_xml):
    path = write_xml('<scene>\n<lights>\n<light type="AREA"/>\n</lights>\n</scene>')
    fails(path, line=3, element="light", match="unknown light type 'AREA'")


def test_directional_light_without_direction(write_xml):
    path = write_xml('<scene>\n<lights>\n<light type="DIRECTIONAL"/>\n</lights>\n</scene>')
    fails(path, line=3, element="light", match="non-zero direction")


def test_bad_boolean(write_xml):
    path = write_xml('<scene>\n<group>\n<translate time="2" align="maybe">'
                     + '<point X="1"/>' * 4 + "</translate>\n</group>\n</scene>")
    fails(path, line=3, element="translate", match="align='maybe' is not true or false")


def test_model_without_file(write_xml):
    path = write_xml("<scene>\n<group>\n<models>\n<model texture='a.png'/>\n</models>\n"
                     "</group>\n</scene>")
    fails(path, line=4, element="model", match="needs file=")


def test_two_spellings_of_one_value(write_xml):
    path = write_xml('<scene>\n<group>\n<scale X="2" scaleX="3"/>\n</group>\n</scene>')
    fails(path, line=3, element="scale", match="both give the same value")


def test_spot_cutoff_out_of_range(write_xml):
    path = write_xml('<scene>\n<lights>\n<light type="SPOT" dirZ="-1" cutoff="120"/>\n'
                     "</lights>\n</scene>")
    fails(path, line=3, element="light", match="0..90 degrees or 180")


def test_loader_errors_pass_through(write_xml, tmp_path):
    (tmp_path / "bad.3d").write_text("not a mesh")

    def loader(path):
        raise MeshgenError("bad mesh", file=path, line=1)

    path = write_xml("<scene>\n<models>\n<model file='bad.3d'/>\n</models>\n</scene>")
    with pytest.raises(MeshgenError, match="bad mesh") as info:
        read_scene(path, mesh_loader=loader)
    assert info.value.file == str(tmp_path / "bad.3d")


def test_bad_generator_call_names_the_model(write_xml):
    path = write_xml("<scene>\n<models>\n"
                     "<model file='ball.3d'/> <!-- generator sphere 1 2 ball.3d -->\n"
                     "</models>\n</scene>")
    fails(path, line=3, element="model", match="cannot make 'ball.3d' from 'generator sphere 1 2'",
          mesh_loader=lambda p: None, generate_missing=True)


def test_missing_scene_file(tmp_path):
    with pytest.raises(MeshgenError, match="no such scene file"):
        read_scene(tmp_path / "nope.xml")
