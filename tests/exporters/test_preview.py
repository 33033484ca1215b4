"""Pixel tests of the preview renderer: silhouettes, lights, materials, textures, animation.

Expected pictures are computed here from first principles (pinhole projection, the
course's light conventions, pyrender's output gamma of 1/2.2), never taken from a
previous render.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from meshgen.exporters import preview
from meshgen.scenes import (
    Camera,
    CatmullRomPath,
    Light,
    Material,
    Model,
    Node,
    Rotate,
    Scene,
    Spin,
    Translate,
    demos,
)
from PIL import Image
from scipy.ndimage import binary_dilation

from meshgen.bezier import teapot
from meshgen.errors import MeshgenError, ParameterError
from meshgen.mesh import Mesh
from meshgen.shapes import box, cone, cylinder, plane, sphere, torus

PRIMITIVES = {
    "box": lambda: box(1.0, 0.6, 1.4, 2),
    "sphere": lambda: sphere(1.0, 32, 16),
    "cylinder": lambda: cylinder(0.5, 2.0, 24, 2),
    "cone": lambda: cone(0.8, 1.5, 24, 3),
    "plane": lambda: plane(2.0, 2),
    "torus": lambda: torus(1.0, 0.3, 32, 16),
    "teapot": lambda: teapot(6),  # the Bezier patch primitive (Z-up, as the course's)
}
BLACK = Material(diffuse=(0, 0, 0), ambient=(0, 0, 0))


def one_model_scene(mesh, material=None, lights=(), camera=None, texture=None, transforms=()):
    model = Model(file="m", mesh=mesh, material=material or Material(), texture=texture)
    node = Node(name="n", transforms=list(transforms), models=[model])
    return Scene(root=Node(name="scene", lights=list(lights), children=[node]), camera=camera)


def pixel_rays(camera: Camera, width: int, height: int) -> np.ndarray:
    """(H, W, 3) world-space directions through every pixel centre (pinhole camera)."""
    f = (height / 2) / math.tan(math.radians(camera.fov) / 2)
    px = np.arange(width) + 0.5 - width / 2
    py = height / 2 - (np.arange(height) + 0.5)  # row 0 is the top of the picture
    x, y = np.meshgrid(px / f, py / f)
    local = np.stack([x, y, -np.ones_like(x)], axis=-1)
    return local @ camera.matrix()[:3, :3].T


def project(camera: Camera, width: int, height: int, point) -> tuple[int, int]:
    """(row, column) of the pixel a world point falls in."""
    world_to_cam = np.linalg.inv(camera.matrix())
    p = world_to_cam @ np.array([*point, 1.0])
    f = (height / 2) / math.tan(math.radians(camera.fov) / 2)
    col = width / 2 + f * p[0] / -p[2]
    row = height / 2 - f * p[1] / -p[2]
    return int(row), int(col)


def sphere_disc(camera: Camera, width: int, height: int, centre, radius: float) -> np.ndarray:
    """Pixels whose centre ray meets a sphere: angle to the centre <= asin(r / distance).

    Seen in perspective the sphere's outline is the cone of rays tangent to it; off the
    optical axis that cone cuts the image plane in an ellipse, which this test gets
    exactly because it tests every ray against the cone itself.
    """
    rays = pixel_rays(camera, width, height)
    to_centre = np.asarray(centre, dtype=np.float64) - np.asarray(camera.position)
    distance = np.linalg.norm(to_centre)
    cos_angle = rays @ to_centre / (np.linalg.norm(rays, axis=-1) * distance)
    return cos_angle >= math.cos(math.asin(radius / distance))


def iou(a: np.ndarray, b: np.ndarray) -> float:
    return float((a & b).sum() / (a | b).sum())


def luminance(color: np.ndarray) -> np.ndarray:
    return color[..., :3].astype(np.float64) @ np.array([0.299, 0.587, 0.114])


# -- every primitive ---------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(PRIMITIVES))
def test_every_primitive_renders_inside_the_frame(name):
    frame = preview.render(PRIMITIVES[name](), size=(128, 128))
    fg = frame.foreground
    # the framing camera fits the bounding sphere in the view with a 5 % margin: a
    # shape covers a real part of the picture but never touches the border
    assert 0.03 <= fg.mean() <= 0.75, fg.mean()
    assert not (fg[0].any() or fg[-1].any() or fg[:, 0].any() or fg[:, -1].any())
    lit = luminance(frame.color)[fg]
    assert lit.max() > 120  # the default rig lights it


def test_empty_scene_is_background_only():
    frame = preview.render(Scene(), size=(64, 48), background="#336699")
    assert frame.color.shape == (48, 64, 3)
    assert not frame.foreground.any()
    assert (frame.color == [0x33, 0x66, 0x99]).all()


# -- the silhouette of a unit sphere -----------------------------------------------------
@pytest.mark.parametrize(
    ("position", "look_at", "fov", "size"),
    [
        ((0.0, 0.0, 4.0), (0.0, 0.0, 0.0), 50.0, (160, 160)),  # centred: a disc
        ((1.0, 0.8, 3.5), (1.6, -0.3, 0.0), 60.0, (192, 128)),  # off axis: an ellipse
    ],
)
def test_sphere_silhouette_matches_the_projected_sphere(position, look_at, fov, size):
    camera = Camera(position=position, look_at=look_at, fov=fov, near=0.5, far=20.0)
    scene = one_model_scene(sphere(1.0, 128, 64), camera=camera)
    frame = preview.render(scene, size=size)
    expected = sphere_disc(camera, size[0], size[1], (0, 0, 0), 1.0)
    assert expected.sum() > 500
    assert iou(frame.foreground, expected) >= 0.97


def test_scene_camera_far_plane_clips():
    camera = Camera(position=(0, 0, 4), look_at=(0, 0, 0), near=0.5, far=2.0)
    frame = preview.render(one_model_scene(sphere(1.0, 32, 16), camera=camera), size=(64, 64))
    assert not frame.foreground.any()  # the sphere lies between 3 and 5, beyond far


# -- lights ----------------------------------------------------------------------------
FRONT = Camera(position=(0, 0, 5), look_at=(0, 0, 0), fov=40, near=1, far=20)


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_directional_light_lights_the_side_its_dir_points_to(side):
    # the course's DIRECTIONAL `dir` points from the scene towards the light
    light = Light("directional", direction=(side, 0.0, 0.0))
    frame = preview.render(
        one_model_scene(sphere(1.0, 48, 24), lights=[light], camera=FRONT), size=(128, 128)
    )
    lum = luminance(frame.color)
    fg = frame.foreground
    cols = np.arange(128)[None, :].repeat(128, axis=0)
    right = lum[fg & (cols >= 72)].mean()
    left = lum[fg & (cols < 56)].mean()
    lit, dark = (right, left) if side > 0 else (left, right)
    assert lit > dark + 60, (lit, dark)


def test_point_light_has_no_distance_falloff():
    # OpenGL's default attenuation is constant: the point facing the light is as bright
    # whether the light is near or far (pyrender alone divides by distance squared)
    values = []
    for distance in (2.0, 6.0):
        light = Light("point", position=(0.0, 0.0, distance))
        camera = Camera(position=(0, 0, 10), look_at=(0, 0, 0), fov=30, near=1, far=30)
        frame = preview.render(
            one_model_scene(sphere(1.0, 48, 24), lights=[light], camera=camera), size=(64, 64)
        )
        values.append(luminance(frame.color)[30:34, 30:34].mean())
    assert values[0] > 150
    assert abs(values[0] - values[1]) < 6, values


def test_spot_light_lights_a_disc_of_its_cutoff_half_angle():
    # a spot 4 above a floor, shining straight down with cutoff 20 degrees, lights a
    # disc of radius 4 tan(20 deg) around the point below it; the camera looks down
    height, cutoff = 4.0, 20.0
    spot = Light("spot", position=(0.0, height, 0.0), direction=(0.0, -1.0, 0.0), cutoff=cutoff)
    camera = Camera(position=(0, 8, 0), look_at=(0, 0, 0), up=(0, 0, -1), fov=60, near=1, far=20)
    scene = one_model_scene(plane(8.0, 8), lights=[spot], camera=camera)
    size = 160
    frame = preview.render(scene, size=(size, size))
    # the floor point under each pixel: ray from the eye down to y = 0
    rays = pixel_rays(camera, size, size)
    s = -camera.position[1] / rays[..., 1]
    hit = np.asarray(camera.position) + rays * s[..., None]
    r = np.hypot(hit[..., 0], hit[..., 2])
    radius = height * math.tan(math.radians(cutoff))
    lum = luminance(frame.color)
    inside = lum[r < 0.85 * radius]
    outside = lum[(r > 1.1 * radius) & frame.foreground]
    assert inside.min() > 150, inside.min()
    assert outside.max() < 90, outside.max()


def test_light_in_a_moving_node_follows_it():
    # a directional light inside a node rotated 180 degrees about Y: (1, 0, 0) becomes -X
    sphere_node = Node(name="ball", models=[Model(file="s", mesh=sphere(1.0, 32, 16))])
    light_node = Node(
        name="lamp",
        transforms=[Rotate(180.0, (0, 1, 0))],
        lights=[Light("directional", direction=(1, 0, 0))],
    )
    scene = Scene(root=Node(children=[sphere_node, light_node]), camera=FRONT)
    lum = luminance(preview.render(scene, size=(96, 96)).color)
    assert lum[40:56, 20:36].mean() > lum[40:56, 60:76].mean() + 60  # left side lit


def test_more_than_four_lights_of_a_kind_all_count():
    # OpenGL has 8 lights; pyrender's default limit of 4 per kind is raised to 8
    def brightness(count):
        lights = [Light("point", position=(0, 0, 3), diffuse=(0.1, 0.1, 0.1))] * count
        scene = one_model_scene(sphere(1.0, 32, 16), lights=lights, camera=FRONT)
        return luminance(preview.render(scene, size=(48, 48)).color)[22:26, 22:26].mean()

    assert brightness(8) > brightness(4) + 10


def test_scene_without_lights_gets_the_default_rig():
    lit = preview.render(one_model_scene(sphere(1.0, 32, 16), camera=FRONT), size=(64, 64))
    lum = luminance(lit.color)[lit.foreground]
    # ambient alone would give 0.8 * 0.2 * 0.2 = 0.032 -> 255 * 0.032^(1/2.2) = 53
    assert np.percentile(lum, 90) > 150


# -- materials ---------------------------------------------------------------------------
def test_emissive_colour_comes_out_as_given():
    # only emission (no diffuse, no ambient); the light is behind the sphere.
    # pyrender writes colour^(1/2.2), so emissive e shows as 255 e^(1/2.2)
    emissive = (0.5, 0.25, 0.1)
    material = Material(diffuse=(0, 0, 0), ambient=(0, 0, 0), emissive=emissive)
    light = Light("directional", direction=(0, 0, -1))
    frame = preview.render(
        one_model_scene(sphere(1.0, 32, 16), material, [light], FRONT), size=(64, 64)
    )
    expected = 255 * np.power(emissive, 1 / 2.2)
    got = frame.color[28:36, 28:36].reshape(-1, 3).mean(axis=0)
    assert np.allclose(got, expected, atol=3), (got, expected)


def test_material_ambient_adds_a_constant():
    # OpenGL: material ambient x (0.2 global + light ambient); the dark side shows it
    material = Material(diffuse=(0, 0, 0), ambient=(1.0, 0.0, 0.0))
    light = Light("directional", direction=(0, 0, -1), ambient=(0.3, 0.3, 0.3))
    frame = preview.render(
        one_model_scene(sphere(1.0, 32, 16), material, [light], FRONT), size=(64, 64)
    )
    got = frame.color[28:36, 28:36].reshape(-1, 3).mean(axis=0)
    assert abs(got[0] - 255 * 0.5 ** (1 / 2.2)) < 3 and got[1] < 12, got


def test_diffuse_colour_is_the_base_colour():
    red = Material(diffuse=(1.0, 0.0, 0.0), ambient=(0, 0, 0))
    light = Light("directional", direction=(0, 0, 1))
    frame = preview.render(one_model_scene(sphere(1.0, 32, 16), red, [light], FRONT), size=(64, 64))
    r, g, b = frame.color[30:34, 30:34].reshape(-1, 3).mean(axis=0)
    assert r > 200 and g < 80 and b < 80


def test_shininess_with_a_specular_colour_makes_a_highlight():
    def peak(material):
        light = Light("directional", direction=(0.3, 0.3, 1.0))
        scene = one_model_scene(sphere(1.0, 64, 32), material, [light], FRONT)
        return luminance(preview.render(scene, size=(96, 96)).color).max()

    dull = Material(diffuse=(0.3, 0.3, 0.3), specular=(0, 0, 0), shininess=128)
    shiny = Material(diffuse=(0.3, 0.3, 0.3), specular=(1, 1, 1), shininess=128)
    assert dull.roughness() == 1.0  # the one rule of scenes.model, asked by every backend
    assert shiny.roughness() == pytest.approx(math.sqrt(2 / 130))
    assert peak(shiny) > peak(dull) + 40


# -- textures ----------------------------------------------------------------------------
QUADRANTS = {  # image quadrant -> colour; the image is upright as a person sees it
    "top-left": (255, 0, 0),
    "top-right": (0, 255, 0),
    "bottom-left": (0, 0, 255),
    "bottom-right": (255, 255, 0),
}


def write_quadrant_texture(path):
    pixels = np.zeros((64, 64, 3), dtype=np.uint8)
    pixels[:32, :32] = QUADRANTS["top-left"]
    pixels[:32, 32:] = QUADRANTS["top-right"]
    pixels[32:, :32] = QUADRANTS["bottom-left"]
    pixels[32:, 32:] = QUADRANTS["bottom-right"]
    Image.fromarray(pixels).save(path)
    return path


def test_texture_keeps_the_lower_left_uv_origin(tmp_path):
    # a unit square facing the camera, uv (0,0) at its lower-left corner: the image must
    # appear upright (OpenGL's convention, the course's)
    positions = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    uvs = [(0, 0), (1, 0), (1, 1), (0, 1)]
    square = Mesh(positions, [(0, 1, 2), (0, 2, 3)], normals=[(0, 0, 1)] * 4, uvs=uvs)
    texture = write_quadrant_texture(tmp_path / "quad.png")
    white = Material(diffuse=(1, 1, 1), ambient=(0, 0, 0))
    camera = Camera(position=(0, 0, 4), look_at=(0, 0, 0), fov=40, near=1, far=10)
    light = Light("directional", direction=(0, 0, 1))
    scene = one_model_scene(square, white, [light], camera, texture=texture)
    frame = preview.render(scene, size=(128, 128))
    for name, (row, col) in {
        "top-left": (-0.5, -0.5),
        "top-right": (-0.5, 0.5),
        "bottom-left": (0.5, -0.5),
        "bottom-right": (0.5, 0.5),
    }.items():
        r, c = project(camera, 128, 128, (col, -row, 0.0))
        got = frame.color[r - 2 : r + 3, c - 2 : c + 3].reshape(-1, 3).mean(axis=0)
        want = np.asarray(QUADRANTS[name])
        assert np.argmax(got) == np.argmax(want) and np.abs(got - want).max() < 40, (name, got)


def test_textured_render_differs_where_the_texture_varies(tmp_path):
    texture = write_quadrant_texture(tmp_path / "quad.png")
    mesh = sphere(1.0, 32, 16)
    plain = preview.render(one_model_scene(mesh, camera=FRONT), size=(96, 96))
    textured = preview.render(one_model_scene(mesh, camera=FRONT, texture=texture), size=(96, 96))
    assert np.array_equal(plain.foreground, textured.foreground)
    diff = np.abs(plain.color.astype(int) - textured.color.astype(int)).sum(axis=2)
    near = binary_dilation(plain.foreground, iterations=2)  # edges are antialiased
    assert (diff[~near] == 0).all()  # the background is untouched
    assert (diff[plain.foreground] > 30).mean() > 0.5
    # seen from +Z the sphere's front is u = 0.5 ... its texture differs left and right
    hue = textured.color[40:56].astype(int)
    assert np.abs(hue[:, 30:44].mean(axis=(0, 1)) - hue[:, 52:66].mean(axis=(0, 1))).max() > 40


def test_missing_texture_is_left_out_and_a_broken_one_is_an_error(tmp_path):
    # the scene reader warns about a missing texture; the model is drawn untextured
    mesh = sphere(1.0, 16, 8)
    missing = preview.render(one_model_scene(mesh, texture=tmp_path / "nope.png"), size=(32, 32))
    plain = preview.render(one_model_scene(mesh), size=(32, 32))
    assert np.array_equal(missing.color, plain.color)
    broken = tmp_path / "broken.png"
    broken.write_bytes(b"not a picture")
    with pytest.raises(MeshgenError, match="broken.png"):
        preview.render(one_model_scene(mesh, texture=broken), size=(16, 16))


# -- animation ---------------------------------------------------------------------------
def animated_scene():
    ring = np.array([[3, 0, 0], [0, 0, -3], [-3, 0, 0], [0, 0, 3]], dtype=float)
    moon = Node(
        name="moon",
        transforms=[CatmullRomPath(ring, time=4.0), Translate((0, 0.5, 0))],
        models=[Model(file="s", mesh=sphere(0.4, 16, 8))],
    )
    planet = Node(
        name="planet",
        transforms=[Spin(2.0, (0, 1, 0)), Translate((1.2, 0, 0))],
        models=[Model(file="b", mesh=box(0.8))],
    )
    return Scene(root=Node(children=[planet, moon]))


def test_animation_frames_change_and_repeat_every_loop():
    scene = animated_scene()
    assert scene.loop_duration() == 4.0
    previewer = preview.Previewer(scene, size=(96, 96))
    first, later, looped = (previewer.render(t) for t in (0.5, 1.5, 4.5))
    assert np.abs(first.color.astype(int) - later.color.astype(int)).sum() > 1000
    differing = np.abs(first.color.astype(int) - looped.color.astype(int)).max(axis=2) > 2
    assert differing.sum() <= 2  # equal up to float noise of the path parameter (t mod T)


def test_framing_camera_keeps_the_whole_loop_in_view():
    scene = animated_scene()
    previewer = preview.Previewer(scene, size=(64, 64))
    for t in np.linspace(0, 4, 9):
        fg = previewer.render(float(t)).foreground
        assert fg.any() and not (fg[0].any() or fg[-1].any() or fg[:, 0].any() or fg[:, -1].any())


def test_frames_report_progress():
    seen = []
    frames = preview.render_frames(
        animated_scene(), [0.0, 1.0, 2.0], progress=lambda d, n: seen.append((d, n)), size=(32, 32)
    )
    assert [f.time for f in frames] == [0.0, 1.0, 2.0]
    assert seen == [(1, 3), (2, 3), (3, 3)]


# -- overlays and background -------------------------------------------------------------
def test_wireframe_draws_lines_on_the_visible_surface_only():
    mesh = sphere(1.0, 12, 6)
    plain = preview.render(one_model_scene(mesh, camera=FRONT), size=(128, 128))
    wired = preview.render(one_model_scene(mesh, camera=FRONT), size=(128, 128), wireframe=True)
    changed = np.abs(plain.color.astype(int) - wired.color.astype(int)).max(axis=2) > 40
    assert changed.sum() > 200
    assert not (changed & ~binary_dilation(plain.foreground, iterations=2)).any()


def test_wireframe_hides_the_lines_behind():
    # a cube seen face on, each face split in 2 x 2: the front face's middle lines show;
    # the back face's outline, which projects to a smaller square inside the front face,
    # must not
    size, distance = 128, 4.0
    camera = Camera(position=(0, 0, distance), look_at=(0, 0, 0), fov=40, near=1, far=20)
    light = Light("directional", direction=(0, 0, 1))
    scene = one_model_scene(box(1.0, 1.0, 1.0, 2), Material(diffuse=(1, 1, 1)), [light], camera)
    lum = luminance(preview.render(scene, size=(size, size), wireframe=True).color)
    f = (size / 2) / math.tan(math.radians(20))
    middle = size // 2
    back_col = int(size / 2 + f * 0.5 / (distance + 0.5))  # x = 0.5 on the back face
    rows = slice(middle - 20, middle - 8)
    front_line = lum[rows, middle - 1 : middle + 1].min(axis=1)
    behind = lum[rows, back_col - 1 : back_col + 2].min(axis=1)
    # the front face's vertical middle line (on a pixel border: two half-covered pixels)
    assert front_line.max() < 160, front_line
    # no line of the back face shows through (the front face's diagonal crosses once)
    assert (behind > 180).mean() >= 0.75, behind


def test_axes_are_red_green_blue_from_the_origin():
    # a small ball far below the origin, so the axes (from the origin, 1.25 times as long
    # as the origin's distance to the far side of the scene's bounds) stand free
    camera = Camera(position=(6, 3, 7), look_at=(0, -1, 0), fov=50, near=0.5, far=40)
    mesh = sphere(0.2, 16, 8)
    scene = one_model_scene(mesh, camera=camera, transforms=[Translate((0, -3, 0))])
    frame = preview.render(scene, size=(160, 160), axes=True)
    for channel in range(3):
        others = [k for k in range(3) if k != channel]
        good = 0
        for along in (0.6, 1.0, 1.4, 1.8):
            point = [0.0, 0.0, 0.0]
            point[channel] = along
            r, c = project(camera, 160, 160, point)
            patch = frame.color[r - 1 : r + 2, c - 1 : c + 2].reshape(-1, 3).astype(int)
            # a 1-pixel line may straddle two pixels, each half covered (antialiasing)
            peak = patch[:, channel].max()
            good += peak > 90 and peak > 2 * patch[:, others].max()
        assert good == 4, channel


def test_transparent_background_gives_rgba():
    frame = preview.render(sphere(1.0, 16, 8), size=(48, 40), background="transparent")
    assert frame.color.shape == (40, 48, 4)
    alpha = frame.color[..., 3]
    near = binary_dilation(frame.foreground, iterations=1)
    assert (alpha[~near] == 0).all()
    inner = ~binary_dilation(~frame.foreground, iterations=1)
    assert (alpha[inner] == 255).all()
    opaque = preview.render(sphere(1.0, 16, 8), size=(48, 40), background="black")
    # same picture where the sphere covers the pixel fully
    assert np.abs(opaque.color[inner].astype(int) - frame.color[..., :3][inner]).max() <= 1


def test_translucent_background_is_composited_over():
    frame = preview.render(Scene(), size=(8, 8), background=(1.0, 0.5, 0.0, 0.5))
    assert (frame.color == [255, 128, 0, 128]).all()


def test_size_and_model_errors():
    with pytest.raises(ParameterError):
        preview.Previewer(Scene(), size=(0, 10))
    broken = Scene(root=Node(models=[Model(file="missing.3d")]))
    with pytest.raises(MeshgenError, match="missing.3d"):
        preview.render(broken, size=(16, 16))
    with pytest.raises(MeshgenError):
        preview.render(object(), size=(16, 16))


# -- orbits and sky ----------------------------------------------------------------------
def orbit_scene(radius=2.0, ball=0.1):
    """A small ball on a circular Catmull-Rom orbit in the XZ plane, seen from straight above."""
    points = [(radius * math.cos(a), 0.0, radius * math.sin(a))
              for a in np.linspace(0, 2 * math.pi, 12, endpoint=False)]
    ball = Node(name="ball", transforms=[CatmullRomPath(points=points, time=4.0)],
                models=[Model(file="b", mesh=sphere(ball, 16, 8))])
    camera = Camera(position=(0.0, 8.0, 0.0), look_at=(0.0, 0.0, 0.0), up=(0.0, 0.0, -1.0),
                    fov=45.0, near=0.5, far=50.0)
    return Scene(root=Node(name="scene", children=[ball]), camera=camera)


def test_orbits_are_drawn_where_the_path_projects():
    scene = orbit_scene()
    plain = preview.render(scene, 1.0, size=(120, 120))
    drawn = preview.render(scene, 1.0, size=(120, 120), orbits=True)
    lines = drawn.foreground & ~plain.foreground
    # the circle of radius 2 at distance 8 seen with a 45-degree fov: 2 / 8 / tan(22.5)
    # of the half height
    expected = 2.0 / 8.0 / math.tan(math.radians(22.5)) * 60.0
    rows, cols = np.nonzero(lines)
    radii = np.hypot(rows + 0.5 - 60.0, cols + 0.5 - 60.0)
    assert len(radii) > 2 * math.pi * expected * 0.8  # the whole loop, not a few pixels
    # a Catmull-Rom loop through 12 points bulges a little between them, never by a pixel
    assert np.abs(radii - expected).max() < 2.0
    angles = np.arctan2(rows + 0.5 - 60.0, cols + 0.5 - 60.0)
    assert len(np.unique(np.floor((angles + math.pi) / (2 * math.pi) * 36))) == 36
    # the same as the viewer's: they can be taken out again
    previewer = preview.Previewer(scene, size=(120, 120), orbits=True)
    assert previewer.orbits_shown
    previewer.show_orbits(False)
    assert not previewer.orbits_shown
    assert np.array_equal(previewer.render(1.0).foreground, plain.foreground)


def test_the_sky_is_behind_the_scene_scaled_to_cover_the_picture(tmp_path):
    scene = orbit_scene(ball=0.6)
    # a sky twice as wide as the picture: the middle half is kept, so the picture shows
    # red on the left and blue on the right of its middle column
    sky = np.zeros((60, 240, 3), dtype=np.uint8)
    sky[:, :120] = (200, 30, 30)
    sky[:, 120:] = (30, 30, 200)
    Image.fromarray(sky).save(tmp_path / "sky.png")
    plain = preview.render(scene, 1.0, size=(120, 120))
    frame = preview.render(scene, 1.0, size=(120, 120), sky=tmp_path / "sky.png")
    assert frame.color.shape == (120, 120, 3)
    empty = ~binary_dilation(plain.foreground, iterations=2)
    left, right = empty.copy(), empty.copy()
    left[:, 55:], right[:, :65] = False, False
    assert np.abs(frame.color[left].astype(int) - (200, 30, 30)).max() <= 2
    assert np.abs(frame.color[right].astype(int) - (30, 30, 200)).max() <= 2
    # the ball is drawn over it as without a sky
    inside = plain.foreground & ~binary_dilation(~plain.foreground, iterations=1)
    assert inside.sum() > 50
    assert np.abs(frame.color[inside].astype(int) - plain.color[inside].astype(int)).max() <= 2
    (tmp_path / "broken.png").write_text("not an image")
    with pytest.raises(MeshgenError, match="broken.png"):
        preview.render(scene, size=(16, 16), sky=tmp_path / "broken.png")


# -- the demo scenes ---------------------------------------------------------------------
DEMO_COVERAGE = {  # foreground fraction each demo must reach (and not exceed)
    "solar_system": (0.003, 0.2),  # small planets seen from the scene's distant camera
}


@pytest.mark.parametrize("name", demos.names())
def test_every_demo_renders(name):
    scene = demos.load(name)
    frame = preview.render(scene, 3.0, size=(160, 120))
    low, high = DEMO_COVERAGE.get(name, (0.03, 0.75))
    assert low <= frame.foreground.mean() <= high, frame.foreground.mean()
    assert luminance(frame.color)[frame.foreground].max() > 100  # lit or glowing


def test_solar_system_moves_and_loops():
    scene = demos.load("solar_system")
    loop = scene.loop_duration()
    assert loop > 0
    previewer = preview.Previewer(scene, size=(160, 120))
    start, later, looped = (previewer.render(t) for t in (3.0, 3.0 + loop / 7, 3.0 + loop))
    moved = np.abs(start.color.astype(int) - later.color.astype(int)).max(axis=2) > 30
    assert moved.sum() > 20
    again = np.abs(start.color.astype(int) - looped.color.astype(int)).max(axis=2) > 30
    assert again.sum() <= 2  # the same picture, up to float noise in t mod period
