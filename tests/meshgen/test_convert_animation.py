"""`meshgen convert scene.xml out --animation sampled|cubic --tolerance F --duration SECONDS`."""

import pygltflib
import pytest
from pxr import Usd

from meshgen import box, exporters
from meshgen.cli import main

#: periods from 0.04 s to 9,900 s: one loop of the slowest needs far too many keys of the
#: fast ones (even a quarter turn apart, as USD has them: 2.3 million)
LONG = """<scene>
  <group name="fast"><rotate time="0.07" axisX="0" axisY="1" axisZ="0" />
    <models><model file="box.3d" /></models></group>
  <group name="faster"><rotate time="0.05" axisX="1" axisY="1" axisZ="0" />
    <models><model file="box.3d" /></models></group>
  <group name="fastest"><rotate time="0.04" axisX="1" axisY="0" axisZ="0" />
    <models><model file="box.3d" /></models></group>
  <group name="slow"><rotate time="9900" axisX="0" axisY="0" axisZ="1" />
    <models><model file="box.3d" /></models></group>
</scene>
"""

MOVING = """<scene>
  <group name="ball">
    <translate time="4">
      <point X="1" Y="0" Z="0" /><point X="0" Y="0" Z="1" />
      <point X="-1" Y="0" Z="0" /><point X="0" Y="0" Z="-1" />
    </translate>
    <models><model file="box.3d" /></models>
  </group>
</scene>
"""


@pytest.fixture
def folder(tmp_path):
    exporters.write_mesh(box(1.0), tmp_path / "box.3d")
    (tmp_path / "long.xml").write_text(LONG)
    (tmp_path / "moving.xml").write_text(MOVING)
    return tmp_path


def interpolations(path):
    doc = pygltflib.GLTF2().load(str(path))
    return {s.interpolation for a in doc.animations for s in a.samplers}, doc


def test_a_clip_too_long_is_refused_naming_duration_and_a_shorter_one_exports(folder, capsys):
    for suffix in (".glb", ".usdc"):
        out = folder / f"long{suffix}"
        assert main(["convert", str(folder / "long.xml"), str(out)]) == 1
        err = capsys.readouterr().err
        assert "--duration SECONDS" in err and "long.xml" in err, err
        assert not out.exists()
        assert main(["convert", str(folder / "long.xml"), str(out), "--duration", "60"]) == 0
        assert out.exists()
    stage = Usd.Stage.Open(str(folder / "long.usdc"))
    assert stage.GetEndTimeCode() == 60 * stage.GetTimeCodesPerSecond()
    _, doc = interpolations(folder / "long.glb")
    ends = {doc.accessors[s.input].max[0] for a in doc.animations for s in a.samplers}
    assert ends == {60.0}


def test_animation_chooses_linear_or_cubic_keys(folder):
    sampled, cubic = folder / "s.glb", folder / "c.glb"
    assert main(["convert", str(folder / "moving.xml"), str(sampled)]) == 0
    assert main(["convert", str(folder / "moving.xml"), str(cubic), "--animation", "cubic"]) == 0
    assert interpolations(sampled)[0] == {"LINEAR"}
    assert interpolations(cubic)[0] == {"CUBICSPLINE"}
    # a looser tolerance: fewer keys
    loose = folder / "loose.glb"
    assert main(["convert", str(folder / "moving.xml"), str(loose), "--tolerance", "1e-2"]) == 0
    count = [sum(d.accessors[s.input].count for a in d.animations for s in a.samplers)
             for d in (interpolations(sampled)[1], interpolations(loose)[1])]
    assert count[1] < count[0]


@pytest.mark.parametrize(("args", "message"), [
    (["out.usda", "--animation", "cubic"], "--animation shapes the animation of a scene "
                                           "written as glTF"),
    (["out.obj", "--duration", "5"], "--duration shapes the animation of a scene written as "
                                     "glTF and USD, not as obj"),
    (["out.glb", "--duration", "0"], "--duration must be a finite number > 0"),
    (["out.glb", "--tolerance", "nan"], "--tolerance must be a finite number > 0"),
])
def test_animation_options_where_they_mean_nothing_are_usage_errors(folder, capsys, args,
                                                                    message):
    out = folder / args[0]
    assert main(["convert", str(folder / "moving.xml"), str(out), *args[1:]]) == 2
    assert message in capsys.readouterr().err
    assert not out.exists()
