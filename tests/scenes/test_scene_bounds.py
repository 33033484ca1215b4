"""Scenes of hostile size: many siblings, deep nesting, huge angles (docs/formats.md section 3)."""

import json

import pytest
from meshgen.scenes import read_scene
from meshgen.scenes._xml import MAX_DEPTH

from meshgen.errors import MeshgenError


def test_many_sibling_groups_get_unique_names_in_order(write_xml):
    # the suffix search resumes per base name; an explicit name it must skip is kept
    n = 20_000
    body = "<group name='group_3'/>" + "<group/>" * n
    scene = read_scene(write_xml(f"<scene>{body}</scene>"))
    names = [node.name for node in scene.root.children]
    assert names[:5] == ["group_3", "group", "group_2", "group_4", "group_5"]
    assert names[-1] == f"group_{n + 1}" and len(set(names)) == n + 1


def test_many_sibling_models_find_their_generator_comments(write_xml):
    n = 20_000
    body = "".join(f"<model file='m{k}.3d'/>" for k in range(n))
    comments = "".join(f"\n<!-- generator box {k + 1} m{k}.3d -->" for k in range(n))
    path = write_xml(f"<scene><group><models>{body}{comments}</models></group></scene>")
    models = [m for _, m in read_scene(path).models()]
    assert len(models) == n
    assert models[0].generator == ("box", "1") and models[-1].generator == ("box", str(n))


@pytest.mark.parametrize("depth", [500, 100_000])
def test_deep_nesting_is_refused_by_line_not_by_recursion(write_xml, depth):
    text = "<scene>\n" + "<group>\n" * depth + "</group>" * depth + "</scene>"
    path = write_xml(text)
    with pytest.raises(MeshgenError) as caught:
        read_scene(path)
    assert str(caught.value) == (f"{path}:{MAX_DEPTH + 1} <group>: <group> is nested "
                                 f"{MAX_DEPTH + 1} elements deep; scenes may nest at most "
                                 f"{MAX_DEPTH}")


def test_nesting_within_the_limit_converts(write_xml, tmp_path):
    from meshgen.cli import main

    depth = MAX_DEPTH - 3  # <scene>, the groups, <models>, <model>
    text = ("<scene>" + "<group>" * depth + "<models><model file='a.3d'/></models>"
            + "</group>" * depth + "</scene>")
    path = write_xml(text)
    assert main(["box", "1", str(tmp_path / "a.3d")]) == 0
    for target in ("d.gltf", "d.usda"):
        assert main(["convert", str(path), str(tmp_path / target)]) == 0


def test_a_huge_rotation_angle_writes_its_true_rotation_to_gltf(write_xml, tmp_path):
    from meshgen.cli import main

    assert main(["box", "1", str(tmp_path / "a.3d")]) == 0
    for angle, name in (("1e308", "huge"), ("296", "same")):
        path = write_xml(f"<scene><group><rotate angle='{angle}' axisX='0' axisY='1' "
                         "axisZ='0'/><models><model file='a.3d'/></models></group></scene>")
        assert main(["convert", str(path), str(tmp_path / f"{name}.gltf")]) == 0
    huge, same = (json.loads((tmp_path / f"{n}.gltf").read_text()) for n in ("huge", "same"))
    # 1e308 = 296 (mod 360) exactly, so the two rotations are the same quaternion
    assert huge["nodes"][0]["rotation"] == pytest.approx(same["nodes"][0]["rotation"])


def test_a_scale_that_overflows_is_refused_for_gltf_not_written(write_xml, tmp_path, capsys):
    from meshgen.cli import main

    assert main(["box", "1", str(tmp_path / "a.3d")]) == 0
    scale = "<scale x='1e300' y='1e300' z='1e300'/>"
    path = write_xml(f"<scene><group>{scale}{scale}<models><model file='a.3d'/></models>"
                     "</group></scene>")
    capsys.readouterr()
    assert main(["convert", str(path), str(tmp_path / "o.gltf")]) == 1
    err = capsys.readouterr().err
    assert "not a finite number" in err and "internal error" not in err
