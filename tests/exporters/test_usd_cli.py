"""`meshgen convert` to and from USD: scenes from XML, meshes from and back to .3d."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
from pxr import Usd, UsdGeom, UsdValidation

from meshgen import exporters, sphere, torus
from meshgen.cli import main

SUFFIXES = (".usda", ".usdc", ".usdz")


def validation_issues(path: Path) -> list[str]:
    """Every error and warning of every validator usd-core registers, as text."""
    validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
    stage = Usd.Stage.Open(str(path))
    errors = UsdValidation.ValidationContext(validators).Validate(stage)
    return [
        e.GetErrorAsString()
        for e in errors
        if e.GetType() != UsdValidation.ValidationErrorType.Info
    ]


def test_3d_to_usdc_and_back_gives_identical_arrays(tmp_path, capsys):
    mesh = torus(2.0, 0.5, 24, 12)
    source = tmp_path / "torus.3d"
    exporters.write_mesh(mesh, source)
    original = exporters.read_mesh(source)
    assert main(["convert", str(source), str(tmp_path / "torus.usdc")]) == 0
    assert main(["convert", str(tmp_path / "torus.usdc"), str(tmp_path / "back.3d")]) == 0
    back = exporters.read_mesh(tmp_path / "back.3d")
    for got, want in [(back.positions, original.positions), (back.normals, original.normals),
                      (back.uvs, original.uvs), (back.triangles, original.triangles)]:
        assert got.dtype == want.dtype and np.array_equal(got, want)
    assert (tmp_path / "back.3d").read_bytes() == source.read_bytes()
    assert "wrote" in capsys.readouterr().out


@pytest.mark.parametrize("suffix", SUFFIXES)
def test_usd_to_usd_conversion(tmp_path, suffix):
    mesh = sphere(1.0, 10, 6)
    exporters.write_mesh(mesh, tmp_path / "in.usdc")
    out = tmp_path / f"out{suffix}"
    assert main(["convert", str(tmp_path / "in.usdc"), str(out)]) == 0
    assert exporters.read_mesh(out) == mesh


def test_a_broken_usd_input_is_one_line_and_exit_1(tmp_path, capsys):
    bad = tmp_path / "bad.usda"
    bad.write_text("#usda 1.0\ndef Mesh {")
    assert main(["convert", str(bad), str(tmp_path / "out.3d")]) == 1
    err = capsys.readouterr().err.strip()
    assert "bad.usda" in err and len(err.splitlines()) == 1
    assert not (tmp_path / "out.3d").exists()


SCENE_XML = """<scene>
  <lights><light type="POINT" posX="0" posY="10" posZ="0"/></lights>
  <group>
    <rotate time="10" axisX="0" axisY="1" axisZ="0"/>
    <models><model file="ball.3d" texture="skin.png" diffR="1" diffG="0.5" diffB="0"/></models>
    <group>
      <translate time="6">
        <point X="5" Y="0" Z="0"/> <point X="0" Y="1" Z="5"/>
        <point X="-5" Y="0" Z="0"/> <point X="0" Y="-1" Z="-5"/>
      </translate>
      <scale X="0.5" Y="0.5" Z="0.5"/>
      <models><model file="ball.3d"/></models>
    </group>
  </group>
</scene>
"""


@pytest.fixture
def scene_file(tmp_path):
    from PIL import Image

    folder = tmp_path / "scene"
    folder.mkdir()
    exporters.write_mesh(sphere(1.0, 12, 8), folder / "ball.3d")
    Image.new("RGB", (4, 4), (10, 200, 30)).save(folder / "skin.png")
    (folder / "scene.xml").write_text(SCENE_XML)
    return folder / "scene.xml"


@pytest.mark.parametrize("suffix", SUFFIXES)
def test_convert_scene_xml_to_usd(scene_file, tmp_path, suffix):
    out = tmp_path / f"out{suffix}"
    assert main(["convert", str(scene_file), str(out)]) == 0
    if suffix == ".usdz":  # the package stands alone: move it away from the scene's files
        moved = tmp_path / "away" / out.name
        moved.parent.mkdir()
        shutil.move(out, moved)
        shutil.rmtree(scene_file.parent)
        out = moved
    assert validation_issues(out) == []
    stage = Usd.Stage.Open(str(out))
    meshes = [p for p in stage.Traverse(Usd.TraverseInstanceProxies()) if p.IsA(UsdGeom.Mesh)]
    assert len(meshes) == 2  # both uses of ball.3d, seen through their instances
    assert len({p.GetPrimInPrototype().GetPath() for p in meshes}) == 1  # one prototype
    assert stage.GetEndTimeCode() == pytest.approx(10 * stage.GetTimeCodesPerSecond())
