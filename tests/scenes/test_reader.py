"""The reader: model files, shared meshes, generator comments, names, warnings, defaults."""

import numpy as np
import pytest
from meshgen.scenes import Material, Rotate, Scale, Spin, Translate, read_scene

from meshgen import MeshgenError, shapes
from meshgen.mesh import Mesh


class CountingLoader:
    """A mesh loader that makes a small distinct mesh per call and counts calls."""

    def __init__(self):
        self.calls = []

    def __call__(self, path):
        self.calls.append(path)
        return shapes.box(1.0 + len(self.calls))


def touch(folder, *names):
    """Stand-in files; images are real (1x1 PNGs) since the reader checks textures."""
    from PIL import Image

    for name in names:
        target = folder / name
        target.parent.mkdir(parents=True, exist_ok=True)
        if target.suffix.lower() in (".png", ".jpg", ".jpeg", ".bmp"):
            Image.new("RGB", (1, 1)).save(target)
        else:
            target.write_text("stand-in")


def test_models_resolve_beside_the_scene_and_load_once(write_xml, tmp_path):
    touch(tmp_path / "scenes", "ball.3d", "parts/cube.3d")
    path = write_xml(
        "<scene><group><models>"
        "<model file='ball.3d'/><model file='./ball.3d'/><model file='parts/cube.3d'/>"
        "</models><group><models><model file='parts/../ball.3d'/></models></group>"
        "</group></scene>",
        name="scenes/solar.xml",
    )
    loader = CountingLoader()
    scene = read_scene(path, mesh_loader=loader)
    models = [m for _, m in scene.models()]
    assert loader.calls == [(tmp_path / "scenes" / "ball.3d").resolve(),
                            (tmp_path / "scenes" / "parts" / "cube.3d").resolve()]
    assert models[0].mesh is models[1].mesh is models[3].mesh
    assert models[2].mesh is not models[0].mesh
    assert len(scene.meshes()) == 2
    assert [m.file for m in models] == ["ball.3d", "./ball.3d", "parts/cube.3d",
                                        "parts/../ball.3d"]


def test_without_a_loader_no_model_file_is_opened(write_xml):
    path = write_xml("<scene><group><models><model file='absent.3d' texture='absent.png'/>"
                     "</models></group></scene>")
    scene = read_scene(path)
    (_, model), = scene.models()
    assert model.mesh is None and model.path == path.parent.resolve() / "absent.3d"
    assert model.texture == path.parent.resolve() / "absent.png"
    assert scene.warnings == []


def test_a_missing_texture_is_an_error_when_loading(write_xml, tmp_path):
    touch(tmp_path, "a.3d")
    path = write_xml("<scene>\n<models>\n<model file='a.3d' texture='gone.png'/>\n</models>\n"
                     "</scene>")
    with pytest.raises(MeshgenError) as info:
        read_scene(path, mesh_loader=CountingLoader())
    assert str(info.value) == (f"{path}:3 <model>: texture 'gone.png' not found "
                               f"(looked for {tmp_path.resolve() / 'gone.png'})")
    scene = read_scene(path, mesh_loader=CountingLoader(), missing_textures="warn")
    assert scene.warnings == [str(info.value)]


@pytest.mark.parametrize("content, reason", [(b"", "it is empty"),
                                             (b"not a png at all", "UnidentifiedImageError")])
def test_a_texture_that_is_not_an_image_is_an_error(content, reason, write_xml, tmp_path):
    touch(tmp_path, "a.3d")
    (tmp_path / "bad.png").write_bytes(content)
    path = write_xml("<scene>\n<models>\n<model file='a.3d' texture='bad.png'/>\n</models>\n"
                     "</scene>")
    for policy in ("error", "warn"):
        with pytest.raises(MeshgenError, match=rf":3 <model>: texture 'bad.png' is not a "
                                               rf"readable image \({reason}\)"):
            read_scene(path, mesh_loader=CountingLoader(), missing_textures=policy)


def test_generate_missing_uses_the_generator_comment(write_xml, tmp_path):
    touch(tmp_path, "present.3d")
    path = write_xml(
        "<scene><group><models>"
        "<model file='ball.3d'/> <!-- generator sphere 1 8 4 ball.3d -->"
        "<model file='ball.3d'/>"
        "<model file='present.3d'> <!-- generator box 1 present.3d --> </model>"
        "</models></group></scene>"
    )
    calls = []

    def generator(args, target):
        calls.append((args, target))
        return shapes.sphere(1.0, 8, 4)

    loader = CountingLoader()
    scene = read_scene(path, mesh_loader=loader, generate_missing=True, generator=generator)
    ball, again, present = (m for _, m in scene.models())
    assert calls == [(["sphere", "1", "8", "4"], tmp_path.resolve() / "ball.3d")]
    assert loader.calls == [tmp_path.resolve() / "present.3d"]  # existing files are loaded
    assert ball.mesh is again.mesh and ball.mesh.name == "ball"
    assert ball.mesh.vertex_count == 2 * 8 + 3 * 9  # the sphere formula, 2s + (t-1)(s+1)


def test_generate_missing_with_meshgen_generators(write_xml):
    path = write_xml("<world><group><models>"
                     "<model file='cone_test.3d'><!-- generator cone 1 2 10 3 cone_test.3d -->"
                     "</model></models></group></world>")
    scene = read_scene(path, mesh_loader=CountingLoader(), generate_missing=True)
    (_, model), = scene.models()
    expected = shapes.cone(1.0, 2.0, 10, 3)
    np.testing.assert_array_equal(model.mesh.positions, expected.positions)
    np.testing.assert_array_equal(model.mesh.triangles, expected.triangles)


def test_a_generator_comment_without_primitive_is_guessed_from_the_file(write_xml):
    path = write_xml("<world>\n<group><models>\n"
                     "<model file='box_test.3d'> <!-- generator 2 3 box_test.3d -->\n"
                     "</model></models></group></world>")
    scene = read_scene(path, mesh_loader=CountingLoader(), generate_missing=True)
    (_, model), = scene.models()
    assert model.mesh == shapes.box(2.0, 2.0, 2.0, 3).replace(name="box_test")
    assert scene.warnings == [
        f"{path}:3 <model>: generator comment 'generator 2 3' names no primitive; "
        "using 'box' from the file name 'box_test.3d'"
    ]


def test_a_sibling_comment_naming_another_model_goes_to_that_model(write_xml):
    path = write_xml("<scene><models>\n<model file='a.3d'/>\n"
                     "<!-- generator sphere 1 8 4 b.3d -->\n<model file='b.3d'/>\n"
                     "</models></scene>")
    a, b = (m for _, m in read_scene(path).models())
    assert a.generator is None
    assert b.generator == ("sphere", "1", "8", "4")


def test_node_names(write_xml):
    path = write_xml(
        "<scene>"
        "<group name='Sol'/>"
        "<!-- Earth --><group/>"
        "<group><!-- Mars --></group>"
        "<group><models><model file='moon.3d'/></models></group>"
        "<group><models><model file='moon.3d'/></models></group>"
        "<group/><group/>"
        "<group><!-- Sol --></group>"
        "<group> <!-- generator sphere 1 2 3 x.3d --> </group>"
        "<group><!-- Júpiter's moons! --></group>"
        "</scene>"
    )
    names = [node.name for node in read_scene(path).root.children]
    assert names == ["Sol", "Earth", "Mars", "moon", "moon_2", "group", "group_2", "Sol_2",
                     "group_3", "Jupiter_s_moons"]


def test_the_2020_dialect_defaults(write_xml):
    path = write_xml("<scene><group><translate X='2'/><rotate angle='30' axisZ='1'/>"
                     "<scale Y='3'/><models><model file='a.3d'/></models></group></scene>")
    scene = read_scene(path)
    node = scene.root.children[0]
    assert node.transforms == [Translate((2.0, 0.0, 0.0)), Rotate(30.0, (0.0, 0.0, 1.0)),
                               Scale((1.0, 3.0, 1.0))]
    assert node.models[0].material == Material()
    assert Material() == Material((0.8,) * 3, (0.2,) * 3, (0.0,) * 3, (0.0,) * 3, 0.0)
    assert scene.warnings == []


def test_specular_without_shininess_gets_128_and_partial_colours_take_zero(write_xml):
    path = write_xml("<scene><models><model file='a.3d' specR='1' diffG='0.5'/></models>"
                     "</scene>")
    (_, model), = read_scene(path).models()
    assert model.material.specular == (1.0, 0.0, 0.0)
    assert model.material.diffuse == (0.0, 0.5, 0.0)
    assert model.material.shininess == 128


def test_spin_ignores_angle_with_a_warning(write_xml):
    path = write_xml("<scene>\n<group>\n<rotate time='4' angle='45' axisY='1'/>\n</group>\n"
                     "</scene>")
    scene = read_scene(path)
    assert scene.root.children[0].transforms == [Spin(4.0, (0.0, 1.0, 0.0))]
    assert scene.warnings == [f"{path}:3 <rotate>: angle= is ignored when time= is present"]


@pytest.mark.parametrize(
    "body, phrase",
    [
        ("<group><rotate angle='1' X='1'/></group>", "X/Y/Z on <rotate> is an extension"),
        ("<group><translate x='1'/></group>", "lowercase x/y/z is the 2021/22 spelling"),
        ("<group><transform><scale X='2'/></transform></group>", "<transform> is the 2021/22"),
        ("<group><spin/></group>", "unknown element <spin> ignored"),
        ("<group><scale X='2' W='1'/></group>", "unknown attribute W='1' ignored"),
        ("<lights><light type='SPOT' dirZ='-1'/></lights>", "without cutoff= lights every"),
        ("<group><translate time='1e6'>" + "<point X='1'/>" * 4 + "</translate></group>",
         "1000000 seconds (11.6 days), over an hour"),
        ("<models><model file='a.3d' diffR='2'/></models>", "outside 0..1; clamped"),
        ("<models><model file='a\\b.3d'/></models>", "uses backslashes"),
    ],
)
def test_tolerated_extensions_warn_in_the_2020_dialect(write_xml, body, phrase):
    path = write_xml(f"<scene>\n{body}\n</scene>")
    scene = read_scene(path)
    assert len(scene.warnings) == 1 and phrase in scene.warnings[0]
    assert scene.warnings[0].startswith(f"{path}:2 <")


@pytest.mark.parametrize(
    "body, phrase",
    [
        ("<group><translate x='1'/></group>", "<translate> outside <transform> is the 2020/21"),
        ("<group><transform><rotate angle='1' axisX='1'/></transform></group>",
         "axisX/axisY/axisZ is the 2020/21 spelling"),
        ("<group><transform><scale X='2'/></transform></group>", "uppercase X/Y/Z is the 2020/21"),
        ("<group><models><model file='a.3d' texture='t.png'/></models></group>",
         "texture= is the 2020/21 spelling"),
        ("<lights><light type='point' posX='1'/></lights>", "uppercase X/Y/Z is the 2020/21"),
    ],
)
def test_tolerated_extensions_warn_in_the_2021_dialect(write_xml, body, phrase):
    path = write_xml(f"<world>\n{body}\n</world>")
    scene = read_scene(path)
    assert any(phrase in w for w in scene.warnings), scene.warnings
    assert all(w.startswith(f"{path}:2 <") for w in scene.warnings)


def test_the_value_of_a_tolerated_spelling_is_used(write_xml):
    path = write_xml("<scene><group><rotate angle='90' X='1'/><scale scaleY='2'/>"
                     "<translate Y='1' closed='true' time='2'>"
                     + "<point X='1' Y='0' Z='0'/>" * 4 + "</translate></group></scene>")
    rotate, scale, path_tr = read_scene(path).root.children[0].transforms
    assert rotate == Rotate(90.0, (1.0, 0.0, 0.0))
    assert scale == Scale((1.0, 2.0, 1.0))
    assert path_tr.time == 2


def test_a_scene_accepts_the_camera_meshgen_writes(write_xml):
    path = write_xml("<scene><camera><position x='1' y='2' z='3'/><lookAt x='0' y='0' z='0'/>"
                     "<up x='0' y='1' z='0'/><projection fov='45' near='0.1' far='50'/>"
                     "</camera></scene>")
    scene = read_scene(path)
    assert scene.camera.position == (1, 2, 3) and scene.camera.fov == 45
    assert scene.warnings == []


def test_a_mesh_loader_gets_called_with_resolved_paths_only_for_models(write_xml, tmp_path):
    touch(tmp_path, "a.3d", "t.png")
    path = write_xml("<scene><models><model file='a.3d' texture='t.png'/></models></scene>")
    loader = CountingLoader()
    scene = read_scene(path, mesh_loader=loader)
    assert loader.calls == [tmp_path.resolve() / "a.3d"]
    assert isinstance(scene.models()[0][1].mesh, Mesh)
    assert scene.warnings == []


@pytest.mark.parametrize("dialect, axis", [("scene", "axisY"), ("world", "y")])
def test_an_implausible_period_is_warned_about_once_saying_how_it_was_read(
        write_xml, dialect, axis):
    def spin(seconds):
        rotate = f"<rotate time='{seconds}' {axis}='1'/>"
        return f"<group><transform>{rotate}</transform></group>" if dialect == "world" else (
            f"<group>{rotate}</group>")

    path = write_xml(f"<{dialect}>\n" + "\n".join(
        spin(t) for t in ("2", "5", "10", "60000", "1200", "8", "60000")) + f"\n</{dialect}>")
    scene = read_scene(path)
    long = [w for w in scene.warnings if "milliseconds" in w]
    assert long == [
        f'{path}:5 <rotate>: time="60000" is read as 60000 seconds (16.7 hours), over an '
        'hour; the course states seconds: if it is milliseconds, write time="60"',
        f'{path}:6 <rotate>: time="1200" is read as 1200 seconds (20 minutes), over 100 times '
        "the median of the file's other periods (9 s); the course states seconds: if it is "
        'milliseconds, write time="1.2"',
        f'{path}:8 <rotate>: time="60000" is read as 60000 seconds (16.7 hours), over an '
        'hour; the course states seconds: if it is milliseconds, write time="60"',
    ]


def test_periods_of_one_scale_are_not_warned_about(write_xml):
    # a solar system in seconds: 1 s to 20 minutes, none over 100 times the median
    times = ("1", "1.5", "12", "24", "60", "240", "1200")
    path = write_xml("<scene>\n" + "\n".join(
        f"<group><rotate time='{t}' axisY='1'/></group>" for t in times) + "\n</scene>")
    assert read_scene(path).warnings == []
