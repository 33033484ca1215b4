"""`meshgen scene info`, `meshgen scene demos` and `meshgen build`."""

import shutil
from pathlib import Path

import numpy as np
import pytest
from meshgen.scenes import demos, read_scene

from meshgen import bezier, exporters, shapes
from meshgen.cli import main
from meshgen.cli.scene import loop_summary
from meshgen.course import course_mesh as course_generator

COURSE = Path(__file__).resolve().parents[1] / "data" / "course-scenes"


def test_info_prints_the_tree_of_a_2021_file(capsys):
    assert main(["scene", "info", str(COURSE / "test_3_1.xml")]) == 0
    out = capsys.readouterr().out
    assert "2021/22 <world>" in out
    assert "camera     at (10, 20, 8) looking at (0, 0, 0)" in out
    assert "spin: a full turn every 3 s about (0, 1, 0)" in out
    assert "path: Catmull-Rom loop through 4 points every 10 s, aligned to the path" in out
    assert "rotate -90 deg about (1, 0, 0)" in out
    assert "model bezier_test.3d (missing) [generator bezier teapot.patch 10]" in out
    assert "periods 3, 10 s: not all divide the longest" in out
    lines = out.splitlines()
    assert lines.index("└─ group") < lines.index("   └─ bezier_test")


def test_info_prints_lights_materials_and_warnings(capsys):
    assert main(["scene", "info", str(COURSE / "phase4_80hefner_solar_system.xml")]) == 0
    captured = capsys.readouterr()
    assert "light point at (0, 0, 0)" in captured.out
    assert "emissive (1, 1, 1)" in captured.out
    assert "meshgen: warning:" in captured.err and "closed= is an extension" in captured.err
    assert "closed=" not in captured.out


def test_info_shortens_long_child_lists_unless_all(capsys):
    path = str(demos.path("solar_system"))
    assert main(["scene", "info", path]) == 0
    short = capsys.readouterr().out
    assert "more groups (--all shows them)" in short
    assert "every period divides 240 s, the scene loops exactly" in short
    assert main(["scene", "info", path, "--all"]) == 0
    full = capsys.readouterr().out
    assert "more groups" not in full
    assert full.count("asteroid_") == 240


def test_info_load_shows_mesh_counts(capsys):
    assert main(["scene", "info", str(demos.path("sphere")), "--load", "--generate-missing"]) == 0
    expected = shapes.sphere(1, 32, 16)
    assert (f"({expected.vertex_count:,} vertices, {expected.triangle_count:,} triangles)"
            in capsys.readouterr().out)


def test_info_errors_are_one_line(capsys, tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text("<scene>\n<group>\n")
    assert main(["scene", "info", str(bad)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"{bad}:3" in err[0] and "malformed XML" in err[0]


def test_scene_without_action_is_a_usage_error(capsys):
    assert main(["scene"]) == 2


def test_demos_lists_every_demo(capsys):
    assert main(["scene", "demos"]) == 0
    out = capsys.readouterr().out
    for name in demos.names():
        assert str(demos.path(name)) in out


def test_demos_path_prints_one_path(capsys):
    assert main(["scene", "demos", "--path", "solar_system"]) == 0
    assert capsys.readouterr().out == f"{demos.path('solar_system')}\n"
    assert main(["scene", "demos", "--path", "pluto"]) == 1
    assert "no demo named 'pluto'" in capsys.readouterr().err


def test_build_without_generate_missing_says_how(capsys, tmp_path):
    assert main(["build", str(demos.path("sphere")), "-o", str(tmp_path / "out")]) == 1
    err = capsys.readouterr().err
    assert "no such model file 'sphere.3d'" in err and "--generate-missing" in err


def test_build_a_demo_into_a_complete_scene_folder(capsys, tmp_path):
    out = tmp_path / "out"
    assert main(["build", str(demos.path("solar_system")), "-o", str(out),
                 "--generate-missing"]) == 0
    stdout = capsys.readouterr().out
    import re

    textures = set(re.findall(r'texture="([^"]+)"', demos.path("solar_system").read_text()))
    assert f"5 model files written (5 generated), {len(textures)} textures copied" in stdout
    assert sorted(p.name for p in out.glob("*.3d")) == ["asteroid.3d", "ring.3d", "sphere.3d",
                                                         "tail.3d", "teapot.3d"]
    assert (out / "solar_system.xml").read_bytes() == demos.path("solar_system").read_bytes()
    built = read_scene(out / "solar_system.xml", mesh_loader=exporters.read_mesh)
    assert built.warnings == []
    sphere = exporters.read_mesh(out / "sphere.3d")
    assert sphere == shapes.sphere(1, 32, 16)
    teapot = exporters.read_mesh(out / "teapot.3d")
    assert teapot.triangle_count == bezier.teapot(6).triangle_count
    memory = demos.load("solar_system")
    for (_, a), (_, b) in zip(built.models(), memory.models()):
        assert a.texture.read_bytes() == b.texture.read_bytes()
        np.testing.assert_array_equal(a.mesh.triangles, b.mesh.triangles)


def test_build_into_the_scenes_own_folder_keeps_existing_files(capsys, tmp_path):
    scene = tmp_path / "s.xml"
    scene.write_text("<scene><group><models>"
                     "<model file='a.3d'/> <!-- generator box 1 a.3d -->"
                     "<model file='sub/b.3d'/> <!-- generator sphere 1 8 4 b.3d -->"
                     "</models></group></scene>")
    exporters.write_mesh(shapes.box(3.0), tmp_path / "a.3d")
    before = (tmp_path / "a.3d").read_bytes()
    assert main(["build", str(scene), "-o", str(tmp_path), "--generate-missing"]) == 0
    assert ("1 model file written (1 generated), 1 already there, 0 textures copied"
            in capsys.readouterr().out)
    assert (tmp_path / "a.3d").read_bytes() == before
    assert exporters.read_mesh(tmp_path / "sub" / "b.3d") == shapes.sphere(1, 8, 4)


def test_build_with_files_outside_rewrites_the_scene(capsys, tmp_path):
    (tmp_path / "models").mkdir()
    exporters.write_mesh(shapes.box(2.0), tmp_path / "models" / "cube.3d")
    (tmp_path / "scene").mkdir()
    scene = tmp_path / "scene" / "s.xml"
    scene.write_text("<scene><group name='g'><models><model file='../models/cube.3d'/>"
                     "</models></group></scene>")
    out = tmp_path / "out"
    assert main(["build", str(scene), "-o", str(out)]) == 1
    assert "--allow-outside" in capsys.readouterr().err
    assert main(["build", str(scene), "-o", str(out), "--allow-outside"]) == 0
    built = read_scene(out / "s.xml", mesh_loader=exporters.read_mesh)
    (_, model), = built.models()
    assert model.file == "cube.3d" and model.mesh == shapes.box(2.0)


def test_course_generator_finds_patch_files_beside_the_scene(tmp_path):
    target = tmp_path / "pot.3d"
    shipped = course_generator(["patch", "teapot.patch", "3"], target)
    assert shipped == bezier.teapot(3)
    # a patch file beside the scene wins over the shipped one: the first two patches only
    lines = (Path(bezier.__file__).parent / "data" / "teapot.patch").read_text().splitlines()
    small = ["2", lines[1], lines[2], *lines[33:]]
    (tmp_path / "teapot.patch").write_text("\n".join(small) + "\n")
    local = course_generator(["bezier", "teapot.patch", "3"], target)
    assert local.triangle_count < shipped.triangle_count
    with pytest.raises(Exception, match="sphere takes"):
        course_generator(["sphere", "1"], target)


@pytest.mark.parametrize(
    "periods, phrase",
    [([], "static"), ([2.0, 3.0, 12.0], "divides 12 s"), ([2.0, 3.0], "not all divide")],
)
def test_loop_summary(periods, phrase):
    assert phrase in loop_summary(periods)


def test_the_course_file_builds_with_its_odd_generator_comments(capsys, tmp_path):
    shutil.copy(COURSE / "test_4_6.xml", tmp_path / "test_4_6.xml")
    out = tmp_path / "out"
    assert main(["build", str(tmp_path / "test_4_6.xml"), "-o", str(out),
                 "--generate-missing"]) == 0
    captured = capsys.readouterr()
    assert "names no primitive; using 'box'" in captured.err
    assert exporters.read_mesh(out / "box_test.3d") == shapes.box(2, 2, 2, 3)
    assert exporters.read_mesh(out / "plane_test.3d") == shapes.plane(1, 3)
