"""The demo scenes: the seed's six and the dynamic solar system, with their textures."""

import math
import re

import numpy as np
import pytest
from meshgen.scenes import CatmullRomPath, FrameState, Rotate, Spin, demos, read_scene
from meshgen.scenes.demos import solar, textures
from PIL import Image

from meshgen import bezier, shapes

SEED_DEMOS = ["plane", "sphere", "torus", "cone", "box", "teapot"]


@pytest.fixture(scope="module")
def solar_system():
    return demos.load("solar_system")


def test_names_and_paths():
    assert demos.names() == [*SEED_DEMOS, "solar_system"]
    for name in demos.names():
        assert demos.path(name).is_file()
    with pytest.raises(Exception, match="no demo named"):
        demos.path("nope")


def test_no_mesh_files_are_shipped_and_every_model_says_how_to_make_it():
    assert list(demos.FOLDER.rglob("*.3d")) == []
    for name in demos.names():
        scene = read_scene(demos.path(name))
        for _, model in scene.models():
            assert model.generator, (name, model.file)


@pytest.mark.parametrize("name", demos.names())
def test_every_demo_loads_with_meshes_and_textures(name):
    scene = demos.load(name)
    assert scene.warnings == []
    models = [m for _, m in scene.models()]
    assert models
    for model in models:
        assert model.mesh is not None and model.mesh.triangle_count > 0
        assert model.mesh.uvs is not None and model.mesh.normals is not None
    textured = [m for m in models if m.texture is not None]
    assert all(m.texture.is_file() for m in textured)
    if name != "sphere":  # the seed's sphere demo shows a material, not a texture
        assert textured == models
    assert scene.lights()


def test_seed_demos_keep_the_seed_report_values():
    sphere = read_scene(demos.path("sphere"))
    (_, model), = sphere.models()
    assert model.material.diffuse == (1.0, 0.8, 0.0)
    assert model.material.ambient == (0.7, 0.8, 0.0)
    assert sphere.root.children[0].transforms == [Rotate(-90.0, (1.0, 0.0, 0.0))]
    box = read_scene(demos.path("box"))
    (_, light), = box.lights()
    assert (light.kind, light.position, light.direction) == ("spot", (0, 0, 10), (0, 0, -1))
    torus = read_scene(demos.path("torus"))
    assert torus.lights()[0][1].kind == "directional"
    assert torus.lights()[0][1].direction == (0, 10, 10)
    teapot = read_scene(demos.path("teapot"))
    assert teapot.models()[0][1].material.ambient == (1.0, 1.0, 1.0)


def test_the_teapot_demo_is_the_bezier_teapot():
    scene = demos.load("teapot")
    (_, model), = scene.models()
    level = int(model.generator[-1])
    assert model.mesh == bezier.teapot(level).replace(name="teapot")


# -- the solar system ------------------------------------------------------------------
PLANETS = ["Mercury", "Venus", "Earth", "Mars", "Jupiter", "Saturn", "Uranus", "Neptune"]
#: mean radii in km, NASA planetary fact sheets (independent of scenes.demos.solar)
RADII_KM = [2439.7, 6051.8, 6371.0, 3389.5, 69911, 58232, 25362, 24622]


def body_scale(scene, name, t=0.0):
    node = scene.find(name)
    return np.linalg.norm(scene.world_matrix_of(node, t)[:3, 0])


def test_eight_planets_in_order_each_orbiting_and_spinning(solar_system):
    scene = solar_system
    distances = []
    for name in PLANETS:
        planet = scene.find(name)
        (orbit,) = planet.transforms
        assert isinstance(orbit, CatmullRomPath) and len(orbit.points) >= 4
        distances.append(np.linalg.norm(orbit.position(np.linspace(0, orbit.time, 50)),
                                        axis=1).mean())
        body = scene.find(f"{name}_body")
        assert any(isinstance(tr, Spin) for tr in body.transforms)
    assert distances == sorted(distances)
    sizes = [body_scale(scene, f"{name}_body") for name in PLANETS]
    assert np.argsort(sizes).tolist() == np.argsort(RADII_KM).tolist()


def moons_of(scene, planet):
    """Nodes under the planet, other than its body and ring, that draw a sphere."""
    out = []
    for node, _ in scene.find(planet).walk():
        if node.models and node.name not in (f"{planet}_body", f"{planet}_ring"):
            out.append(node)
    return out


@pytest.mark.parametrize("planet, at_least", [("Earth", 1), ("Mars", 2), ("Jupiter", 4),
                                              ("Saturn", 1)])
def test_moons_orbit_their_planets(solar_system, planet, at_least):
    scene = solar_system
    moons = moons_of(scene, planet)
    assert len(moons) >= at_least
    for moon in moons:
        # a moon's distance to its planet stays the same while it goes round
        centre = [scene.world_matrix_of(scene.find(f"{planet}_body"), t)[:3, 3]
                  for t in (0.0, 1.3, 2.9)]
        where = [scene.world_matrix_of(moon, t)[:3, 3] for t in (0.0, 1.3, 2.9)]
        gaps = [np.linalg.norm(a - b) for a, b in zip(where, centre)]
        assert gaps[0] > body_scale(scene, f"{planet}_body")
        np.testing.assert_allclose(gaps, gaps[0], rtol=1e-9)
        assert not np.allclose(where[0] - centre[0], where[1] - centre[1])


def test_saturn_has_a_flattened_ring_around_it(solar_system):
    scene = solar_system
    ring = scene.find("Saturn_ring")
    (model,) = ring.models
    assert model.mesh.triangle_count == shapes.torus(2, 0.6, 64, 16).triangle_count
    world = scene.world_matrix_of(ring)
    axes = np.linalg.norm(world[:3, :3], axis=0)
    assert axes[1] < 0.05 * axes[0] and math.isclose(axes[0], axes[2])
    np.testing.assert_allclose(world[:3, 3], scene.world_matrix_of(scene.find("Saturn_body"))[
        :3, 3])
    assert model.texture is not None


def test_sun_is_emissive_with_a_point_light_at_its_centre(solar_system):
    scene = solar_system
    sun = scene.find("Sun")
    assert all(c > 0.5 for c in sun.models[0].material.emissive)
    points = [(node, light) for node, light in scene.lights() if light.kind == "point"]
    assert points
    for t in (0.0, 7.0):
        centre = scene.world_matrix_of(sun, t)[:3, 3]
        for node, light in points:
            place = scene.world_matrix_of(node, t) @ np.array([*light.position, 1.0])
            np.testing.assert_allclose(place[:3], centre, atol=1e-12)


def test_asteroid_belt_of_at_least_200_bodies_sharing_one_mesh(solar_system):
    scene = solar_system
    belt = scene.find("Asteroid_belt")
    models = [m for node, _ in belt.walk() for m in node.models]
    assert len(models) >= 200
    assert len({id(m.mesh) for m in models}) == 1
    assert len({m.file for m in models}) == 1
    worlds = dict(zip(map(id, scene.nodes()), scene.world_matrices(0.0)))
    radii = [np.linalg.norm(worlds[id(node)][:3, 3][[0, 2]])
             for node, _ in belt.walk() if node.models]
    mars, jupiter = (np.linalg.norm(scene.find(p).transforms[0].points[:, [0, 2]], axis=1)
                     for p in ("Mars", "Jupiter"))
    assert mars.max() < min(radii) and max(radii) < jupiter.min()


def test_teapot_comet_on_an_eccentric_aligned_loop(solar_system):
    scene = solar_system
    comet = scene.find("Comet")
    (path,) = comet.transforms
    assert isinstance(path, CatmullRomPath) and path.align
    r = np.linalg.norm(path.position(np.linspace(0, path.time, 2000)), axis=1)
    assert r.max() / r.min() > 3  # an ellipse of e = 0.7 has 1.7 / 0.3 = 5.7
    assert r.min() > 2 * body_scale(scene, "Sun")
    teapot = scene.find("Comet_teapot").models[0]
    level = int(teapot.generator[-1])
    assert teapot.mesh.triangle_count == bezier.teapot(level).triangle_count
    # the aligned frame is orthonormal all along, sampled in time order
    state = FrameState()
    for t in np.linspace(0, path.time, 400):
        frame = scene.world_matrix_of(comet, t, state)[:3, :3]
        np.testing.assert_allclose(frame.T @ frame, np.eye(3), atol=1e-9)
        velocity = path.velocity(t)
        np.testing.assert_allclose(frame[:, 0], velocity / np.linalg.norm(velocity),
                                   atol=1e-9)


def test_every_body_is_textured_with_a_small_png(solar_system):
    models = [m for _, m in solar_system.models()]
    assert all(m.texture is not None for m in models)
    for image_path in {m.texture for m in models}:
        assert image_path.parent == demos.FOLDER.resolve() / "textures"
        assert image_path.stat().st_size < 40_000
        with Image.open(image_path) as image:
            assert image.format == "PNG"
            assert max(image.size) <= 256


def test_all_periods_divide_the_loop(solar_system):
    loop = solar_system.loop_duration()
    assert loop == solar.LOOP
    for period in solar_system.periods():
        assert math.isclose(loop / period, round(loop / period), rel_tol=1e-12)


def test_the_camera_sees_every_planet_and_the_comet_all_loop_long(solar_system):
    scene = solar_system
    view = np.linalg.inv(scene.camera.matrix())
    limit = math.tan(math.radians(scene.camera.fov / 2))
    for t in np.linspace(0.0, solar.LOOP, 49):
        for name in [*PLANETS, "Comet"]:
            p = view @ np.array([*scene.world_matrix_of(scene.find(name), t)[:3, 3], 1])
            assert p[2] < 0  # in front
            assert abs(p[1] / -p[2]) < limit  # inside a 16:9 frame
            assert abs(p[0] / -p[2]) < limit * 16 / 9


def test_the_solar_xml_is_what_its_builder_makes():
    assert solar.text() == demos.path("solar_system").read_text()


def test_the_xml_mentions_what_the_issue_asks():
    text = demos.path("solar_system").read_text()
    assert len(re.findall(r"<translate time=", text)) >= 9  # 8 planets and the comet
    assert 'align="true"' in text


@pytest.mark.parametrize("name", sorted(textures.TEXTURES))
def test_the_committed_textures_are_what_the_code_makes(name):
    made = np.asarray(textures.TEXTURES[name]().convert("RGB"), dtype=int)
    with Image.open(textures.FOLDER / name) as image:
        committed = np.asarray(image.convert("RGB"), dtype=int)
    assert made.shape == committed.shape
    assert np.abs(made - committed).max() <= 2


def test_no_stray_textures():
    assert sorted(p.name for p in textures.FOLDER.iterdir()) == sorted(textures.TEXTURES)
