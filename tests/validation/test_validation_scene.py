"""validate_scene: one section per distinct mesh of a scene, expectations from the generators."""

import pytest
from meshgen.scenes import Model, Node, Scene, demos
from meshgen.validation import Severity, validate_scene
from meshgen.validation.scene import expectation

from meshgen.shapes import sphere


def test_shared_meshes_get_one_section():
    ball = sphere(1.0, 12, 8)
    scene = Scene(root=Node(children=[
        Node(name="a", models=[Model(file="ball.3d", mesh=ball)]),
        Node(name="b", models=[Model(file="ball.3d", mesh=ball), Model(file="none.3d")]),
    ]))
    report = validate_scene(scene)
    assert [m.name for m in report.meshes] == ["ball.3d"]
    assert report.passed(strict=True)


def test_expectations():
    assert expectation(Model(file="p.3d", generator=("plane", "2", "4"))) == "open"
    assert expectation(Model(file="t.3d", generator=("patch", "teapot.patch", "10"))) == "open"
    assert expectation(Model(file="s.3d", generator=("sphere", "1", "8", "8"))) == "closed"
    assert expectation(Model(file="x.3d")) == "closed"


@pytest.mark.parametrize("name", demos.names())
def test_demo_scenes_have_no_errors_or_warnings(name):
    report = validate_scene(demos.load(name))
    for section in report.meshes:
        codes = section.codes(Severity.WARNING)
        if section.name == "teapot.3d":
            # the Utah teapot's handle touches the body at a single point: the demo scene
            # records it as known, so it is a note (issue 20: the demos pass their validator)
            assert codes == {}
            assert section.codes(Severity.INFO)["NON_MANIFOLD_VERTICES"] == 1
        else:
            assert codes == {}, section.name


def test_expectation_overrides():
    scene = demos.load("plane")
    assert validate_scene(scene).passed()
    assert not validate_scene(scene, "closed").passed()
    assert not validate_scene(scene, {"plane.3d": "closed"}).passed()
    assert validate_scene(scene, lambda model: "open").passed()
