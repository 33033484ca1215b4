"""Preview outputs: PNG bytes and files, GIF/MP4 animations, the registry and `meshgen render`."""

from __future__ import annotations

import importlib.util
import io

import numpy as np
import pytest
from meshgen.exporters import preview
from meshgen.scenes import Model, Node, Scene, Spin, Translate
from PIL import Image

from meshgen import exporters
from meshgen.cli import main
from meshgen.errors import MeshgenError, ParameterError
from meshgen.shapes import box, sphere


def spinning_scene():
    cube = Node(
        name="cube",
        transforms=[Spin(2.0, (0, 1, 0)), Translate((1.0, 0, 0))],
        models=[Model(file="b", mesh=box(0.8))],
    )
    return Scene(root=Node(children=[cube]))


# -- parsing -----------------------------------------------------------------------------
def test_parse_size():
    assert preview.parse_size("320x200") == (320, 200)
    assert preview.parse_size("64") == (64, 64)
    for bad in ("0x10", "10x", "axb", "1x2x3", "99999x10"):
        with pytest.raises(ParameterError):
            preview.parse_size(bad)


def test_parse_color():
    assert preview.parse_color("white") == (1.0, 1.0, 1.0, 1.0)
    assert preview.parse_color("#ff000080") == pytest.approx((1.0, 0.0, 0.0, 128 / 255))
    assert preview.parse_color("0,0.5,1") == (0.0, 0.5, 1.0, 1.0)
    assert preview.parse_color("0,128,255") == pytest.approx((0.0, 128 / 255, 1.0, 1.0))
    assert preview.parse_color("transparent")[3] == 0.0
    for bad in ("nocolour", "1,2", "a,b,c", "-1,0,0"):
        with pytest.raises(ParameterError):
            preview.parse_color(bad)


def test_frame_times_cover_one_loop_without_repeating_its_end():
    assert preview.frame_times(4, 2.0).tolist() == [0.0, 0.5, 1.0, 1.5]
    assert preview.frame_times(2, 1.0, start=3.0).tolist() == [3.0, 3.5]
    with pytest.raises(ParameterError):
        preview.frame_times(0, 1.0)
    with pytest.raises(ParameterError):
        preview.frame_times(3, -1.0)


# -- PNG ---------------------------------------------------------------------------------
def test_png_bytes_decode_to_the_rendered_picture():
    mesh = sphere(1.0, 16, 8)
    data = preview.render_png_bytes(mesh, size=(40, 30))
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    decoded = np.asarray(Image.open(io.BytesIO(data)))
    assert decoded.shape == (30, 40, 3)
    assert np.array_equal(decoded, preview.render(mesh, size=(40, 30)).color)


def test_write_png_is_atomic(tmp_path):
    target = tmp_path / "out.png"
    preview.write_png(sphere(1.0, 16, 8), target, size=(32, 32))
    before = target.read_bytes()
    broken = Scene(root=Node(models=[Model(file="missing.3d")]))
    with pytest.raises(MeshgenError):
        preview.write_png(broken, target, size=(32, 32))
    assert target.read_bytes() == before  # untouched by the failed render
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.png"]  # no temporary left
    with pytest.raises(MeshgenError, match="does not exist"):
        preview.write_png(sphere(1.0, 8, 4), tmp_path / "no" / "x.png", size=(8, 8))


def test_registry_writes_pictures(tmp_path):
    exporters.write_mesh(sphere(1.0, 16, 8), tmp_path / "s.png")
    assert Image.open(tmp_path / "s.png").size == preview.DEFAULT_SIZE
    assert exporters.format_for("x.gif").write_scene is not None


# -- animations --------------------------------------------------------------------------
def test_gif_has_the_frames_and_timing(tmp_path):
    target = tmp_path / "spin.gif"
    seen = []
    preview.write_animation(
        spinning_scene(), target, frames=4, size=(48, 48),
        progress=lambda done, total: seen.append(done),
    )
    assert seen == [1, 2, 3, 4]
    with Image.open(target) as gif:
        assert gif.n_frames == 4
        assert gif.info["duration"] == 500  # one 2 s loop over 4 frames
        assert gif.info.get("loop") == 0  # loops forever
        pictures = []
        for k in range(4):
            gif.seek(k)
            pictures.append(np.asarray(gif.convert("RGB")).astype(int))
    assert np.abs(pictures[0] - pictures[1]).sum() > 0  # it moves


def test_an_animation_plays_at_the_speed_asked(tmp_path):
    target = tmp_path / "fast.gif"
    # 2 s of scene time over 4 frames, played 2.5 times as fast: 200 ms a frame
    preview.write_animation(spinning_scene(), target, frames=4, duration=2.0, speed=2.5,
                            size=(48, 48), background="#102030")
    with Image.open(target) as gif:
        assert gif.n_frames == 4 and gif.info["duration"] == 200
        pictures = []
        for k in range(4):
            gif.seek(k)
            pictures.append(np.asarray(gif.convert("RGB")).astype(int))
    # one palette for all frames: the still background is the same colour in each
    corners = {tuple(p[0, 0]) for p in pictures}
    assert len(corners) == 1 and np.abs(np.array(corners.pop()) - (16, 32, 48)).max() <= 4
    for bad in (0.0, -1.0, float("nan")):
        with pytest.raises(ParameterError, match="speed"):
            preview.write_animation(spinning_scene(), tmp_path / "x.gif", frames=2,
                                    speed=bad, size=(8, 8))
    assert not (tmp_path / "x.gif").exists()


def test_static_scene_needs_a_duration(tmp_path):
    with pytest.raises(ParameterError, match="does not move"):
        preview.write_animation(sphere(1.0, 8, 4), tmp_path / "x.gif", frames=2, size=(8, 8))
    preview.write_animation(
        sphere(1.0, 8, 4), tmp_path / "x.gif", frames=2, duration=1.0, size=(8, 8)
    )
    assert Image.open(tmp_path / "x.gif").n_frames in (1, 2)  # identical frames may merge


def test_mp4_is_written_or_refused_clearly(tmp_path):
    target = tmp_path / "spin.mp4"
    if importlib.util.find_spec("imageio_ffmpeg") is None:
        with pytest.raises(MeshgenError, match="imageio-ffmpeg"):
            preview.write_animation(spinning_scene(), target, frames=2, size=(16, 16))
        assert not target.exists()
    else:
        preview.write_animation(spinning_scene(), target, frames=4, size=(32, 32))
        assert target.stat().st_size > 0


def test_animation_suffix_is_checked(tmp_path):
    with pytest.raises(MeshgenError, match=".gif or .mp4"):
        preview.write_animation(spinning_scene(), tmp_path / "x.avi", frames=2, size=(8, 8))


# -- the command line --------------------------------------------------------------------
@pytest.fixture(params=[".3d", ".obj"])
def obj_file(tmp_path, request):
    path = tmp_path / f"ball{request.param}"
    exporters.write_mesh(sphere(1.0, 24, 12), path)
    return path


def test_cli_renders_a_mesh_file(tmp_path, obj_file, capsys):
    out = tmp_path / "ball.png"
    code = main(["render", str(obj_file), str(out), "--size", "96x64", "--wireframe", "--axes",
                 "--background", "white"])
    assert code == 0
    assert f"wrote {out}" in capsys.readouterr().out
    picture = np.asarray(Image.open(out))
    assert picture.shape == (64, 96, 3)
    assert (picture[0, 0] == 255).all()  # white background
    assert (picture != 255).any(axis=2).mean() > 0.05  # and a ball on it


def test_cli_transparent_png_has_alpha(tmp_path, obj_file):
    out = tmp_path / "ball.png"
    assert main(["render", str(obj_file), str(out), "--size", "32", "--background",
                 "transparent"]) == 0
    assert Image.open(out).mode == "RGBA"


def test_cli_usage_errors_exit_2(tmp_path, obj_file, capsys):
    cases = [
        [str(obj_file), str(tmp_path / "x.png"), "--frames", "3"],
        [str(obj_file), str(tmp_path / "x.jpg")],
        [str(obj_file), str(tmp_path / "x.png"), "--size", "big"],
        [str(obj_file), str(tmp_path / "x.png"), "--background", "nocolour"],
        [str(obj_file), str(tmp_path / "x.png"), "--gl", "glx"],
    ]
    for args in cases:
        assert main(["render", *args]) == 2, args
    err = capsys.readouterr().err
    assert "Traceback" not in err
    assert not list(tmp_path.glob("x.*"))


def test_cli_missing_input_exits_1(tmp_path, capsys):
    assert main(["render", str(tmp_path / "nope.obj"), str(tmp_path / "x.png")]) == 1
    assert "no such file" in capsys.readouterr().err


WORLD = """<world>
  <camera>
    <position x="0" y="0" z="4"/> <lookAt x="0" y="0" z="0"/> <up x="0" y="1" z="0"/>
    <projection fov="50" near="1" far="100"/>
  </camera>
  <lights>
    <light type="directional" dirx="0" diry="0" dirz="1"/>
  </lights>
  <group>
    <transform>
      <rotate time="2" x="0" y="1" z="0"/>
    </transform>
    <models>
      <model file="ball.obj"/>
    </models>
  </group>
</world>
"""


def test_cli_generates_missing_models_when_asked(tmp_path):
    xml = tmp_path / "gen.xml"
    xml.write_text(
        '<scene><group><models>\n'
        '<model file="ball.3d"/> <!-- generator sphere 1 16 8 ball.3d -->\n'
        '</models></group></scene>\n'
    )
    png = tmp_path / "gen.png"
    assert main(["render", str(xml), str(png), "--size", "32"]) == 1  # ball.3d is missing
    assert main(["render", str(xml), str(png), "--size", "32", "--generate-missing"]) == 0
    assert (np.asarray(Image.open(png)).max(axis=2) > 0).mean() > 0.1


def test_cli_renders_a_scene_with_its_camera_and_animates_it(tmp_path, capsys):
    exporters.write_mesh(sphere(1.0, 48, 24), tmp_path / "ball.obj")
    xml = tmp_path / "world.xml"
    xml.write_text(WORLD)
    png = tmp_path / "world.png"
    assert main(["render", str(xml), str(png), "--size", "80x80", "--time", "0.5"]) == 0
    picture = np.asarray(Image.open(png)).max(axis=2) > 0
    # the scene's camera: a unit sphere 4 away seen with a 50 degree vertical fov covers a
    # disc of radius f tan(asin(1/4)) pixels, f = 40 / tan(25 deg)
    radius = 40 / np.tan(np.radians(25)) * np.tan(np.arcsin(0.25))
    assert picture.sum() == pytest.approx(np.pi * radius**2, rel=0.08)
    gif = tmp_path / "world.gif"
    assert main(["render", str(xml), str(gif), "--size", "32x32", "--frames", "5"]) == 0
    with Image.open(gif) as movie:
        assert movie.n_frames == 5
        assert movie.info["duration"] == 400  # the 2 s loop over 5 frames
    assert "wrote" in capsys.readouterr().out


def test_cli_sky_orbits_and_speed(tmp_path, capsys):
    exporters.write_mesh(sphere(1.0, 16, 8), tmp_path / "ball.obj")
    xml = tmp_path / "world.xml"
    xml.write_text(WORLD)
    Image.new("RGB", (64, 32), (10, 200, 90)).save(tmp_path / "sky.png")
    png = tmp_path / "world.png"
    assert main(["render", str(xml), str(png), "--size", "40x40", "--orbits",
                 "--sky", str(tmp_path / "sky.png")]) == 0
    picture = np.asarray(Image.open(png).convert("RGB")).astype(int)
    assert np.abs(picture[0, 0] - (10, 200, 90)).max() <= 2  # the sky, not black
    capsys.readouterr()
    assert main(["render", str(xml), str(png), "--speed", "2"]) == 2
    assert "--speed" in capsys.readouterr().err
    assert main(["render", str(xml), str(tmp_path / "w.gif"), "--sky",
                 str(tmp_path / "nosky.png")]) == 1
    assert "nosky.png" in capsys.readouterr().err and not (tmp_path / "w.gif").exists()


def test_cli_camera_replaces_the_scenes(tmp_path, capsys):
    exporters.write_mesh(sphere(1.0, 16, 8), tmp_path / "ball.obj")
    xml = tmp_path / "world.xml"
    xml.write_text(WORLD)
    own, same, far = (tmp_path / f"{n}.png" for n in ("own", "same", "far"))
    assert main(["render", str(xml), str(own), "--size", "40x40"]) == 0
    # WORLD's own camera, given on the command line (its near/far do not show here)
    assert main(["render", str(xml), str(same), "--size", "40x40",
                 "--camera", "0,0,4:0,0,0:50"]) == 0
    assert main(["render", str(xml), str(far), "--size", "40x40", "--camera", "0,0,8"]) == 0
    drawn = [np.asarray(Image.open(p).convert("L")) > 0 for p in (own, same, far)]
    assert np.array_equal(drawn[0], drawn[1])
    assert drawn[2].sum() < drawn[0].sum() / 2  # twice as far (and a narrower fov)
    for bad in ("1,2", "0,0,4:0,0", "0,0,4:0,0,0:0", "0,0,4:0,0,4", "a,b,c"):
        capsys.readouterr()
        assert main(["render", str(xml), str(own), "--camera", bad]) == 2
        assert "camera" in capsys.readouterr().err
