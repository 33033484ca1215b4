"""One meaning of a light and a material for every backend: the preview, glTF and USD agree."""

import json
import math
import struct

import numpy as np
import pytest
from meshgen.exporters import gltf, preview, usd
from meshgen.scenes import Light, Material, Model, Node, Scene, Source
from meshgen.scenes.model import light_intensity
from pxr import Usd, UsdLux

from meshgen.errors import MeshgenError
from meshgen.shapes import box

# (cutoff, what every backend draws: kind and cone half-angle in degrees)
CUTOFFS = [(25.0, ("spot", 25.0)), (90.0, ("spot", 90.0)), (120.0, ("spot", 90.0)),
           (180.0, ("point", None))]


def lamp_scene(lights, material=None):
    material = Material() if material is None else material
    return Scene(Node("scene", children=[
        Node("lamp", lights=lights, models=[Model("box.3d", box(1.0), material=material)])]))


def glb_json(path):
    data = path.read_bytes()
    (length,) = struct.unpack("<I", data[12:16])
    return json.loads(data[20:20 + length])


@pytest.mark.parametrize(("cutoff", "drawn"), CUTOFFS)
def test_every_backend_draws_a_spot_as_light_drawn_says(tmp_path, cutoff, drawn):
    light = Light("spot", position=(0, 1, 0), direction=(0, -1, 0), cutoff=cutoff)
    assert light.drawn() == drawn
    kind, cone = drawn
    scene = lamp_scene([light])
    gltf.write_scene(scene, tmp_path / "l.glb")
    (written,) = glb_json(tmp_path / "l.glb")["extensions"]["KHR_lights_punctual"]["lights"]
    assert written["type"] == kind
    assert written["intensity"] == light_intensity(picture=False) == 1.0
    usd.write_scene(scene, tmp_path / "l.usda")
    stage = Usd.Stage.Open(str(tmp_path / "l.usda"))
    (lux,) = [p for p in stage.Traverse() if p.IsA(UsdLux.SphereLight)]
    assert lux.HasAPI(UsdLux.ShapingAPI) == (kind == "spot")
    assert UsdLux.SphereLight(lux).GetIntensityAttr().Get() == light_intensity(picture=False)
    pscene = preview.Previewer(scene, size=(8, 8)).pyrender_scene
    drawn_lights = [node.light for node in pscene.light_nodes]
    assert len(drawn_lights) == 1
    assert type(drawn_lights[0]).__name__ == {"spot": "SpotLight", "point": "PointLight"}[kind]
    assert drawn_lights[0].intensity == pytest.approx(light_intensity(picture=True)) == math.pi
    if kind == "spot":
        assert written["spot"]["outerConeAngle"] == pytest.approx(math.radians(cone))
        cone_attr = UsdLux.ShapingAPI(lux).GetShapingConeAngleAttr().Get()
        assert cone_attr == pytest.approx(cone)
        assert drawn_lights[0].outerConeAngle == pytest.approx(math.radians(cone))
    else:
        assert "spot" not in written


@pytest.mark.parametrize("cutoff", [0.0, -5.0, 180.5, math.nan])
def test_a_cutoff_no_backend_can_draw_is_one_error_naming_its_place(tmp_path, cutoff):
    light = Light("spot", direction=(0, 0, -1), cutoff=cutoff,
                  source=Source("lamps.xml", 7, "light"))
    with pytest.raises(MeshgenError, match=r"lamps.xml:7 <light>: spot light cutoff"):
        light.drawn()
    with pytest.raises(MeshgenError, match="spot light cutoff"):
        gltf.write_scene(lamp_scene([light]), tmp_path / "l.glb")
    assert not (tmp_path / "l.glb").exists()


def test_no_highlight_means_the_roughest_surface_in_every_backend(tmp_path):
    dull = Material(specular=(0.0, 0.0, 0.0), shininess=64.0)
    assert dull.roughness() == 1.0
    assert Material(specular=(1.0, 1.0, 1.0), shininess=64.0).roughness() == pytest.approx(
        math.sqrt(2 / 66))
    scene = lamp_scene([Light("point")], dull)
    gltf.write_scene(scene, tmp_path / "m.glb")
    (material,) = glb_json(tmp_path / "m.glb")["materials"]
    assert material["pbrMetallicRoughness"]["roughnessFactor"] == 1.0
    usd.write_scene(scene, tmp_path / "m.usda")
    stage = Usd.Stage.Open(str(tmp_path / "m.usda"))
    (surface,) = [p for p in stage.Traverse() if p.GetName() == "PreviewSurface"]
    assert surface.GetAttribute("inputs:roughness").Get() == 1.0
    pscene = preview.Previewer(scene, size=(8, 8)).pyrender_scene
    (mesh_node,) = [n for n in pscene.mesh_nodes]
    assert np.isclose(mesh_node.mesh.primitives[0].material.roughnessFactor, 1.0)
