"""Every real course scene parses, with exactly the warnings its text calls for.

Expected warnings and counts are found by regular expressions over the raw file text, so
they do not come from the reader under test.
"""

import re

import numpy as np
import pytest
from meshgen.scenes import CatmullRomPath, Rotate, Scale, Spin, Translate, read_scene

from tests.scenes.helpers import COURSE, COURSE_FILES, OUTSIDE

#: warning category -> (a phrase of the reader's message, a regex marking such a line)
CATEGORIES = {
    "group colour": ("in a group is an extension", r"<colou?r\s+R\s*="),
    "closed": ("closed= is an extension", r"\bclosed\s*="),
    "scaleX": ("scaleX/scaleY/scaleZ is an extension", r"<scale[^>]*\bscaleX\s*="),
    "clockwise": ("clockwise= is an extension", r"\bclockwise\s*="),
    "atof": ("is not a number; read as", r"=\s*['\"][-+0-9.]*\.\.[-+0-9.]*['\"]"),
}


def expected_warnings(text):
    """(line, category) pairs the file should warn about, from its text alone."""
    out = set()
    periods = []  # (line, seconds) of every time= outside comments
    uncommented = re.sub(r"<!--.*?-->", lambda m: "\n" * m.group().count("\n"), text, flags=re.S)
    for number, line in enumerate(uncommented.splitlines(), start=1):
        periods += [(number, float(v))
                    for v in re.findall(r"\btime\s*=\s*['\"]([0-9.]+)['\"]", line)]
    for k, (number, seconds) in enumerate(periods):
        others = sorted(p for i, (_, p) in enumerate(periods) if i != k)
        # over an hour, or over 100 times the median of the other periods
        middle = len(others) // 2
        median = (others[middle] if len(others) % 2 else
                  (others[middle - 1] + others[middle]) / 2) if others else None
        if seconds > 3600 or (median is not None and seconds > 100 * median):
            out.add((number, "milliseconds?"))
    for number, line in enumerate(text.splitlines(), start=1):
        for category, (_, pattern) in CATEGORIES.items():
            if re.search(pattern, line):
                out.add((number, category))
        for value in re.findall(r"\bshine\s*=\s*['\"]([0-9.]+)['\"]", line):
            if float(value) > 128:
                out.add((number, "shininess"))
    return out


def parsed_warnings(scene, path):
    phrases = {
        **{phrase: category for category, (phrase, _) in CATEGORIES.items()},
        "if it is milliseconds, write time=": "milliseconds?",
        "outside OpenGL's 0..128": "shininess",
    }
    out = set()
    for warning in scene.warnings:
        match = re.match(rf"{re.escape(str(path))}:(\d+) <(\w+)>: (.*)", warning)
        assert match, f"warning does not name file, line and element: {warning}"
        categories = [c for phrase, c in phrases.items() if phrase in match.group(3)]
        assert len(categories) == 1, f"unexpected warning: {warning}"
        out.add((int(match.group(1)), categories[0]))
    return out


def read_course(path, **options):
    return read_scene(path, allow_outside=path.name in OUTSIDE, **options)


@pytest.mark.parametrize("path", COURSE_FILES, ids=lambda p: p.name)
def test_course_file_parses_with_the_right_warnings(path):
    scene = read_course(path)
    text = path.read_text()
    assert parsed_warnings(scene, path) == expected_warnings(text)


@pytest.mark.parametrize("path", COURSE_FILES, ids=lambda p: p.name)
def test_course_file_structure_matches_its_text(path):
    text = path.read_text()
    scene = read_course(path)
    uncommented = re.sub(r"<!--.*?-->", "", text, flags=re.S)
    assert scene.dialect == ("world" if "<world" in uncommented else "scene")
    assert len(scene.nodes()) - 1 == len(re.findall(r"<group\b", uncommented))
    assert len(scene.models()) == len(re.findall(r"<model\b", uncommented))
    assert len(scene.lights()) == len(re.findall(r"<light\b", uncommented))
    assert len(scene.animations()) == len(re.findall(r"\btime\s*=", uncommented))
    paths = [tr for _, tr in scene.animations() if isinstance(tr, CatmullRomPath)]
    assert sum(len(p.points) for p in paths) == len(re.findall(r"<point\b", uncommented))
    # sibling names are unique
    for node in scene.nodes():
        names = [child.name for child in node.children]
        assert len(names) == len(set(names))


def test_the_two_files_with_build_paths_need_allow_outside():
    for name in OUTSIDE:
        with pytest.raises(Exception, match="outside the scene's folder"):
            read_scene(COURSE / name)


def test_phase1_bare_models_sit_on_the_root():
    scene = read_course(COURSE / "phase1_melpereira7_configuration.xml")
    files = [m.file.rsplit("/", 1)[-1] for m in scene.root.models]
    assert files == ["plane.3d", "boxWithoutN.3d", "boxWithN.3d", "sphere.3d", "cone.3d"]
    assert scene.root.children == []


def test_2021_animation_file_reads_as_written():
    scene = read_scene(COURSE / "test_3_1.xml")
    assert scene.dialect == "world"
    cam = scene.camera
    assert (cam.position, cam.look_at, cam.up) == ((10, 20, 8), (0, 0, 0), (0, 1, 0))
    assert (cam.fov, cam.near, cam.far) == (60, 1, 1000)
    outer = scene.root.children[0]
    assert outer.transforms == [Spin(3.0, (0.0, 1.0, 0.0))]
    inner = outer.children[0]
    path, rotate, scale = inner.transforms
    assert isinstance(path, CatmullRomPath) and path.align and path.time == 10
    np.testing.assert_array_equal(path.points, [[0, 0, 4], [4, 0, 0], [0, 0, -4], [-4, 10, 0]])
    assert rotate == Rotate(-90.0, (1.0, 0.0, 0.0))
    assert scale == Scale((0.5, 0.5, 0.5))
    # the generator comment after the self-closing model, on the same line
    assert inner.models[0].generator == ("bezier", "teapot.patch", "10")


def test_2021_lights_and_colours_file_reads_as_written():
    scene = read_scene(COURSE / "test_4_6.xml")
    (_, light), = scene.lights()
    assert light.kind == "spot"
    assert light.position == (0, 2, 4) and light.direction == (0, -2, -4)
    assert light.cutoff == 10
    plane, cone, sphere, teapot, box = (model for _, model in scene.models())
    assert plane.material.diffuse == (254 / 255, 221 / 255, 0.0)
    assert plane.material.ambient == (0.0, 0.0, 0.0)
    assert plane.material.shininess == 0
    assert cone.material.diffuse == (0.0, 87 / 255, 184 / 255)
    assert cone.material.specular == (1.0, 1.0, 1.0) and cone.material.shininess == 128
    # generator comments inside the model elements
    assert plane.generator == ("plane", "1", "3")
    assert sphere.generator == ("sphere", "1", "10", "10")
    assert teapot.generator == ("patch", "teapot.patch", "10")
    assert box.generator == ("2", "3")  # the course file names no primitive
    box_node = scene.root.children[0].children[4]
    assert box_node.transforms == [Scale((0.2, 0.2, 0.2)), Translate((2.5, 1.0, -2.5))]


def test_group_colour_in_0_255_becomes_the_models_diffuse():
    scene = read_course(COURSE / "phase2_joaosg56_static_solar_system.xml")
    sun = scene.root.children[0]
    assert sun.name == "SUN"
    assert sun.models[0].material.diffuse == (1.0, 94 / 255, 0.0)


def test_group_colour_in_0_1_is_kept():
    scene = read_course(COURSE / "phase3_80hefner_dynamic_solar_system.xml")
    sun = scene.find("Sun")
    assert sun.models[0].material.diffuse == (0.973, 0.878, 0.0)


def test_a_typo_number_reads_as_c_atof_does():
    scene = read_course(COURSE / "phase2_joaosg56_static_solar_system.xml")
    (node,) = [
        n for n in scene.nodes()
        if n.transforms and n.transforms[0] == Translate((0.0, 0.6, 2.0))
    ]
    assert node.name == "SATELITE_N"


def test_clockwise_reverses_the_spin_axis():
    scene = read_course(COURSE / "phase4_pereiramarco_solar_system.xml")
    spins = [tr for _, tr in scene.animations() if isinstance(tr, Spin)]
    text = (COURSE / "phase4_pereiramarco_solar_system.xml").read_text()
    expected_cw = len(re.findall(r'clockwise="CW"', text))
    assert sum(1 for s in spins if s.axis == (0.0, -1.0, 0.0)) == expected_cw
    assert expected_cw > 0


def test_model_material_spellings():
    scene = read_course(COURSE / "phase4_pereiramarco_lightTest.xml")
    first, second, cone, _ = (m for _, m in scene.models())
    assert first.material.emissive == (1.0, 0.647, 0.0)  # emissR/G/B
    assert second.material.specular == (1.0, 1.0, 1.0)
    assert second.material.shininess == 25  # shin
    assert cone.material.ambient == (0.7, 0.0, 0.0)
    assert scene.root.children[2].transforms[1] == Scale((3.8, 3.8, 3.8))  # scaleX/Y/Z
    (_, light), = scene.lights()
    assert light.kind == "directional" and light.direction == (1, 1, 1)


def test_emi_and_shine_spellings_and_lights_in_groups():
    scene = read_course(COURSE / "phase4_joaosg56_solar_system_lights_textures.xml")
    background = scene.root.children[0]
    assert background.lights[0].kind == "point"
    assert background.models[0].material.emissive == (1.0, 1.0, 1.0)  # emiR/G/B
    assert background.models[0].material.shininess == 100  # shine
    assert background.models[0].texture.name == "stars.jpeg"


def test_light_colour_attributes():
    scene = read_course(COURSE / "phase4_80hefner_solar_system.xml")
    (_, light), = scene.lights()
    text = (COURSE / "phase4_80hefner_solar_system.xml").read_text()
    tag = re.search(r"<light\b[^>]*>", text).group()
    value = {k: float(v) for k, v in re.findall(r'(\w+)="([-0-9.]+)"', tag)}
    assert light.ambient == (value["ambiR"], value["ambiG"], value["ambiB"])
    assert light.diffuse == (value["diffR"], value["diffG"], value["diffB"])


def test_names_come_from_comments_before_or_inside_groups():
    scene = read_course(COURSE / "phase3_80hefner_dynamic_solar_system.xml")  # <group> <!-- Sun -->
    assert [c.name for c in scene.root.children[:4]] == ["Sun", "Comet", "Mercury",
                                                         "Mercury_Orbit"]
    scene = read_course(COURSE / "phase3_joaosg56_dynamic_solar_system.xml")  # <!-- SUN --> <group>
    assert scene.root.children[0].name == "SUN"
