"""The interactive viewer: its clock, cameras and orbits, then the real window under Xvfb.

The window tests start a private Xvfb server (on a display number it picks itself),
run `meshgen view` as a subprocess on it, send keys and mouse drags with xdotool and
look at screenshots of the virtual screen (Pillow's X grab). Every wait has a deadline.
Expected pictures come from the test's own projection of the scene, or from the
off-screen preview renderer, never from an earlier run of the viewer.
"""

from __future__ import annotations

import math
import os
import re
import select
import subprocess
import sys
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest
from meshgen.exporters import preview, viewer
from meshgen.scenes import Camera, CatmullRomPath, Model, Node, Scene, Spin, Translate, read_scene
from meshgen.scenes.transforms import FrameState
from PIL import ImageGrab
from scipy.spatial import cKDTree

from meshgen import exporters
from meshgen.errors import MeshgenError, ParameterError
from meshgen.shapes import sphere

ROOT = Path(__file__).resolve().parents[2]
WIDTH, HEIGHT = 320, 240
DEADLINE = 20.0  # seconds any one wait may take before the test fails


# --------------------------------------------------------------------------------------
# without a window
# --------------------------------------------------------------------------------------
def test_clock_runs_pauses_and_changes_speed():
    clock = viewer.Clock()
    assert clock.advance(0.1) == pytest.approx(0.1)
    clock.toggle()
    assert clock.advance(0.1) == pytest.approx(0.1)  # paused: time stands still
    clock.toggle()
    clock.faster()
    assert clock.advance(0.1) == pytest.approx(0.1 + 0.2)
    clock.slower()
    clock.slower()
    assert clock.speed == 0.5
    for _ in range(20):
        clock.faster()
    assert clock.speed == viewer.MAX_SPEED
    for _ in range(40):
        clock.slower()
    assert clock.speed == viewer.MIN_SPEED
    clock.reset()
    assert (clock.time, clock.speed, clock.paused) == (0.0, 1.0, False)


def test_clock_does_not_jump_after_a_stall_and_refuses_bad_speeds():
    clock = viewer.Clock()
    clock.advance(30.0)  # the window was dragged, the machine slept...
    assert clock.time <= viewer.MAX_FRAME_STEP
    clock.advance(-1.0)
    assert clock.time <= viewer.MAX_FRAME_STEP
    for bad in (0.0, -1.0, math.inf, math.nan, 1000.0):
        with pytest.raises(ParameterError):
            viewer.Clock(speed=bad)


@pytest.mark.parametrize(
    "position, look_at",
    [((0, 0, 5), (0, 0, 0)), ((3, 2, -4), (0.5, 0, 1)), ((-2, -3, 1), (1, 1, 1))],
)
def test_free_camera_starts_where_the_camera_is(position, look_at):
    camera = Camera(position=position, look_at=look_at)
    free = viewer.FreeCamera.from_pose(camera.matrix())
    assert np.allclose(free.pose, camera.matrix(), atol=1e-9)  # no roll to lose: up is +Y
    forward = np.subtract(look_at, position) / np.linalg.norm(np.subtract(look_at, position))
    assert np.allclose(free.forward, forward)


def test_free_camera_moves_along_the_view_and_turns():
    free = viewer.FreeCamera.from_pose(Camera(position=(0, 0, 5)).matrix())  # looks along -Z
    free.move(2.0, 0.0)
    assert np.allclose(free.eye, [0, 0, 3])
    free.move(0.0, 1.0)  # to the right of a camera looking along -Z is +X
    assert np.allclose(free.eye, [1, 0, 3])
    free.look(math.pi / 2 / viewer.LOOK_RATE, 0.0)  # drag right by a quarter turn
    assert np.allclose(free.forward, [1, 0, 0])
    free.look(0.0, 1e6)  # looking up stops short of straight up
    assert free.forward[1] == pytest.approx(math.sin(viewer.MAX_PITCH))
    pose = free.pose
    assert np.allclose(pose[:3, :3].T @ pose[:3, :3], np.eye(3))  # still a rotation
    assert np.linalg.det(pose[:3, :3]) == pytest.approx(1.0)


def test_orbits_are_placed_in_the_frame_of_their_path():
    path = CatmullRomPath(points=[(2, 0, 0), (0, 0, -2), (-2, 0, 0), (0, 0, 2)], time=4.0)
    moon = Node(name="moon", transforms=[Translate((0, 1, 0)), path, Spin(2.0, (0, 1, 0))],
                models=[Model(file="m", mesh=sphere(0.2, 8, 4))])
    planet = Node(name="planet", transforms=[Spin(8.0, (0, 1, 0)), Translate((10, 0, 0))],
                  children=[moon])
    scene = Scene(root=Node(name="scene", children=[planet]))
    (orbit,) = viewer.orbits(scene)
    points = orbit.points()
    # a uniform Catmull-Rom loop passes through its control points at every segment start
    assert np.allclose(points[:: viewer.ORBIT_SAMPLES], path.points)
    for t in (0.0, 1.3, 5.5):
        worlds = scene.world_matrices(t)
        frame = orbit.frame(worlds, t, FrameState())
        spin = np.radians(360.0 * t / 8.0)
        planet_world = np.eye(4)
        planet_world[:3, :3] = [[math.cos(spin), 0, math.sin(spin)], [0, 1, 0],
                                [-math.sin(spin), 0, math.cos(spin)]]
        planet_world[:3, 3] = planet_world[:3, :3] @ [10, 0, 0]
        expected = planet_world.copy()
        expected[:3, 3] += planet_world[:3, :3] @ [0, 1, 0]
        assert np.allclose(frame, expected)
        # the moon itself is on its drawn orbit
        moon_centre = worlds[scene.nodes().index(moon)][:3, 3]
        on_curve = frame[:3, :3] @ path.position(t) + frame[:3, 3]
        assert np.allclose(moon_centre, on_curve)


def test_viewing_camera_is_the_scenes_or_a_roomy_framing_one():
    mesh = sphere(1.0, 16, 8)
    own = Camera(position=(0, 0, 9), near=2, far=20)
    scene = Scene(root=Node(models=[Model(file="m", mesh=mesh)]), camera=own)
    assert viewer.viewing_camera(scene, 1.5) is own
    scene.camera = None
    camera = viewer.viewing_camera(scene, 1.5)
    framing = preview.framing_camera(scene, 1.5)
    assert (camera.position, camera.look_at, camera.fov) == (
        framing.position, framing.look_at, framing.fov
    )
    distance = np.linalg.norm(camera.position)
    # room to come 100 times closer or go 5 times further away than the start
    assert camera.near < distance / 100 < framing.near and camera.far > 5 * distance


def test_controls_are_documented_in_help_and_readme():
    readme = (ROOT / "README.md").read_text()
    section = readme.split("## Interactive viewer", 1)[1].split("\n## ", 1)[0]
    help_text = subprocess.run(
        [sys.executable, "-m", "meshgen", "view", "--help"], capture_output=True, text=True,
        cwd=ROOT, timeout=60,
    ).stdout
    for keys, _ in viewer.CONTROLS:
        for single in keys.split(" / "):
            assert f"`{single}`" in section, single
            assert re.search(rf"^\s+{re.escape(keys)}\s", help_text, re.M), keys
    for word in ("w a s d", "left-drag", "right-drag", "axes", "orbits", "pause"):
        assert word in help_text and word in section.replace("`", "")


def clean_env(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items()
           if k not in ("DISPLAY", "PYOPENGL_PLATFORM", "MESHGEN_GL", "MESHGEN_DEBUG")}
    env["PYTHONPATH"] = str(ROOT)
    env.update(extra)
    return env


def run_view(*args: str, **env: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "meshgen", "view", *args], env=clean_env(**env), cwd=ROOT,
        capture_output=True, text=True, timeout=60,
    )


def assert_one_line_pointing_to_render(done: subprocess.CompletedProcess) -> None:
    assert done.returncode == 1
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    assert "meshgen render" in lines[0] and "Traceback" not in done.stderr


def test_without_a_display_it_fails_at_once(tmp_path):
    mesh_file = tmp_path / "ball.3d"
    exporters.write_mesh(sphere(1.0, 8, 4), mesh_file)
    done = run_view(str(mesh_file))
    assert_one_line_pointing_to_render(done)
    assert "DISPLAY" in done.stderr
    # a display nobody serves
    free = next(n for n in range(250, 400) if not Path(f"/tmp/.X11-unix/X{n}").exists()
                and not Path(f"/tmp/.X{n}-lock").exists())
    done = run_view(str(mesh_file), DISPLAY=f":{free}")
    assert_one_line_pointing_to_render(done)
    assert f":{free}" in done.stderr
    # the check comes before reading the input: a missing file does not matter yet
    done = run_view(str(tmp_path / "missing.xml"))
    assert_one_line_pointing_to_render(done)


def test_check_display_refuses_an_unset_display(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    with pytest.raises(MeshgenError, match="meshgen render"):
        viewer.check_display()


def test_a_headless_process_cannot_open_a_window():
    code = (
        "from meshgen.exporters import _pyrender\n"
        "_pyrender.load('osmesa')\n"
        "try:\n"
        "    _pyrender.choose_onscreen()\n"
        "except Exception as exc:\n"
        "    print(type(exc).__name__, exc)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], env=clean_env(), cwd=ROOT,
                          capture_output=True, text=True, timeout=120)
    assert "MeshgenError" in done.stdout and "glx" in done.stdout, done.stdout + done.stderr


# --------------------------------------------------------------------------------------
# the real window, under Xvfb
# --------------------------------------------------------------------------------------
def start_xvfb(*extra: str) -> tuple[subprocess.Popen, str]:
    """An Xvfb server on a free display number (Xvfb picks it: -displayfd)."""
    read_end, write_end = os.pipe()
    server = subprocess.Popen(
        ["Xvfb", "-displayfd", str(write_end), "-screen", "0", f"{WIDTH}x{HEIGHT}x24",
         "-nolisten", "tcp", "-br", *extra],
        pass_fds=(write_end,), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
    )
    os.close(write_end)
    number = b""
    deadline = time.monotonic() + DEADLINE
    while not number.endswith(b"\n"):
        ready, _, _ = select.select([read_end], [], [], max(0.0, deadline - time.monotonic()))
        chunk = os.read(read_end, 16) if ready else b""
        if not chunk:
            server.kill()
            raise AssertionError(f"Xvfb did not start: {server.communicate()[1]!r}")
        number += chunk
    os.close(read_end)
    return server, f":{number.decode().strip()}"


def stop(process: subprocess.Popen) -> None:
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait(10)


@pytest.fixture(scope="module")
def xdisplay():
    server, display = start_xvfb()
    yield display
    stop(server)


class Window:
    """`meshgen view` running on the virtual display, seen through screenshots."""

    def __init__(self, display: str, args: list[str], logs: Path) -> None:
        self.display = display
        self.env = clean_env(DISPLAY=display, MESHGEN_DEBUG="1")
        self.log = logs / "viewer.log"
        with open(self.log, "w") as log:
            self.process = subprocess.Popen(
                [sys.executable, "-m", "meshgen", "view", *args, "--size", f"{WIDTH}x{HEIGHT}"],
                env=self.env, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT,
            )
        self.id = self._find()
        self.shot_until(lambda frame: frame.any(), "a first non-black frame")
        self.xdotool("windowfocus", "--sync", self.id)

    def _alive(self) -> None:
        if self.process.poll() is not None:
            raise AssertionError(
                f"the viewer exited ({self.process.returncode}): {self.log.read_text()}"
            )

    def xdotool(self, *args: str) -> str:
        self._alive()
        done = subprocess.run(["xdotool", *args], env=self.env, capture_output=True,
                              text=True, timeout=DEADLINE)
        return done.stdout.strip()

    def _find(self) -> str:
        deadline = time.monotonic() + 60.0  # the first start also compiles the shaders
        while time.monotonic() < deadline:
            found = self.xdotool("search", "--name", "^meshgen view").split()
            if found:
                return found[0]
            time.sleep(0.1)
        raise AssertionError(f"no viewer window appeared: {self.log.read_text()}")

    @property
    def title(self) -> str:
        return self.xdotool("getwindowname", self.id)

    def shot(self) -> np.ndarray:
        """(H, W, 3) uint8 picture of the window."""
        self._alive()
        screen = np.asarray(ImageGrab.grab(xdisplay=self.display).convert("RGB"))
        geometry = dict(
            line.split("=") for line in
            self.xdotool("getwindowgeometry", "--shell", self.id).splitlines()
        )
        x, y = int(geometry["X"]), int(geometry["Y"])
        return screen[y:y + int(geometry["HEIGHT"]), x:x + int(geometry["WIDTH"])]

    def shot_until(self, condition, what: str) -> np.ndarray:
        deadline = time.monotonic() + DEADLINE
        while time.monotonic() < deadline:
            frame = self.shot()
            if condition(frame):
                return frame
            time.sleep(0.05)
        raise AssertionError(f"timed out waiting for {what}: {self.log.read_text()}")

    def still(self) -> np.ndarray:
        """A frame once two screenshots 0.2 s apart agree (the picture has settled)."""
        previous = self.shot()

        def settled(frame: np.ndarray) -> bool:
            nonlocal previous
            same = np.array_equal(frame, previous)
            previous = frame
            time.sleep(0.2)
            return same

        return self.shot_until(settled, "the picture to settle")

    def keys(self, *names: str) -> None:
        self.xdotool("key", "--delay", "40", *names)

    def drag(self, start: tuple[int, int], end: tuple[int, int], steps: int = 6) -> None:
        self.xdotool("mousemove", "--window", self.id, str(start[0]), str(start[1]))
        self.xdotool("mousedown", "1")
        for k in range(1, steps + 1):
            x = round(start[0] + (end[0] - start[0]) * k / steps)
            y = round(start[1] + (end[1] - start[1]) * k / steps)
            self.xdotool("mousemove", "--window", self.id, str(x), str(y))
            time.sleep(0.03)
        self.xdotool("mouseup", "1")

    def quit(self, key: str = "q") -> int:
        self.keys(key)
        try:
            return self.process.wait(DEADLINE)
        except subprocess.TimeoutExpired:
            raise AssertionError(f"the viewer did not quit on {key}") from None


@pytest.fixture
def open_window(xdisplay, tmp_path):
    windows = []

    @contextmanager
    def opener(*args: str):
        window = Window(xdisplay, list(args), tmp_path)
        windows.append(window)
        yield window

    yield opener
    for window in windows:
        stop(window.process)


@pytest.fixture
def ball_file(tmp_path):
    path = tmp_path / "ball.3d"
    exporters.write_mesh(sphere(1.0, 32, 16), path)
    return path


def foreground(frame: np.ndarray) -> np.ndarray:
    return frame.max(axis=2) > 12


def centroid(mask: np.ndarray) -> np.ndarray:
    rows, cols = np.nonzero(mask)
    return np.array([cols.mean(), rows.mean()])


def colored(frame: np.ndarray, channel: int) -> np.ndarray:
    """Pixels where one channel dominates (the axis lines: red X, green Y, blue Z)."""
    f = frame.astype(int)
    others = np.delete(f, channel, axis=2).max(axis=2)
    return (f[..., channel] > 60) & (others < f[..., channel] * 0.45)


def test_window_shows_what_the_preview_renders(open_window):
    # a textured model under a spot light: the same scene through render and view
    box_xml = ROOT / "scenes" / "demos" / "box.xml"
    with open_window(str(box_xml), "--generate-missing") as window:
        shown = window.still()
        assert foreground(shown).mean() > 0.05
        assert window.quit() == 0
    scene = read_scene(box_xml, mesh_loader=exporters.read_mesh, generate_missing=True)
    expected = preview.render(scene, size=(WIDTH, HEIGHT)).color
    a, b = foreground(shown), foreground(expected)
    assert (a & b).sum() / (a | b).sum() > 0.95
    inner = a & b
    diff = np.abs(shown[inner].astype(int) - expected[inner].astype(int)).max(axis=1)
    assert np.median(diff) <= 3 and (diff > 40).mean() < 0.05


def test_x_shows_and_hides_the_axes(open_window, ball_file):
    with open_window(str(ball_file)) as window:
        plain = window.still()
        assert foreground(plain).mean() > 0.05
        assert not any(colored(plain, c).any() for c in range(3))  # a grey ball
        window.keys("x")
        with_axes = window.shot_until(
            lambda f: all(colored(f, c).sum() > 10 for c in range(3)), "red, green, blue axes"
        )
        assert foreground(with_axes).sum() > foreground(plain).sum()
        window.keys("x")
        window.shot_until(lambda f: not colored(f, 0).any(), "the axes to go")
        assert window.quit() == 0


def test_camera_two_moves_with_w_and_d(open_window, ball_file):
    with open_window(str(ball_file)) as window:
        start = window.still()
        area, centre = foreground(start).sum(), centroid(foreground(start))
        assert np.allclose(centre, [WIDTH / 2, HEIGHT / 2], atol=3)
        window.keys("w")  # the orbit camera has no w: nothing moves
        assert np.array_equal(window.still(), start)
        window.keys("2", "w", "w", "w")
        closer = window.shot_until(lambda f: foreground(f).sum() > 1.15 * area, "a bigger ball")
        # moving along the view direction: the ball grows about the same centre
        assert np.allclose(centroid(foreground(closer)), centre, atol=3)
        window.keys("d")  # a step to the right: the ball slides left
        window.shot_until(lambda f: centroid(foreground(f))[0] < centre[0] - 5, "ball to go left")
        window.keys("a", "a")
        window.shot_until(lambda f: centroid(foreground(f))[0] > centre[0] + 5, "ball to go right")
        window.keys("r")  # back to the start
        window.shot_until(lambda f: np.array_equal(f, start), "the starting view")
        assert window.quit() == 0


def test_left_drag_orbits_in_camera_one_and_looks_around_in_camera_two(open_window, ball_file):
    with open_window(str(ball_file), "--axes") as window:
        start = window.still()
        ball = foreground(start) & ~colored(start, 0) & ~colored(start, 1) & ~colored(start, 2)
        window.drag((WIDTH // 2, HEIGHT // 2), (WIDTH // 2 + 60, HEIGHT // 2))
        turned = window.still()
        # rotating around the ball's centre: the axes turn, the ball stays where it was
        assert not np.array_equal(colored(turned, 0), colored(start, 0))
        assert np.allclose(centroid(foreground(turned) & ball), centroid(ball), atol=2)
        window.keys("2")
        window.drag((WIDTH // 2, HEIGHT // 2), (WIDTH // 2 + 60, HEIGHT // 2))
        # looking to the right: the whole scene slides left
        window.shot_until(
            lambda f: centroid(foreground(f))[0] < centroid(foreground(turned))[0] - 10,
            "the scene to slide left",
        )
        assert window.quit("Escape") == 0


ANIMATED_XML = """<?xml version="1.0"?>
<scene>
  <camera>
    <position x="0" y="0" z="14" /> <lookAt x="0" y="0" z="0" /> <up x="0" y="1" z="0" />
    <projection fov="45" near="1" far="100" />
  </camera>
  <group name="system">
    <translate X="1" Y="0.5" Z="0" />
    <group name="ball">
      <translate time="6">
        <point X="3" Y="0" Z="0" /> <point X="0" Y="2.5" Z="0" />
        <point X="-3" Y="0" Z="0" /> <point X="0" Y="-2.5" Z="0" />
      </translate>
      <scale X="0.6" Y="0.6" Z="0.6" />
      <models> <model file="ball.3d" /> </models>
    </group>
  </group>
</scene>
"""
PATH_POINTS = [(3, 0, 0), (0, 2.5, 0), (-3, 0, 0), (0, -2.5, 0)]
PATH_OFFSET = np.array([1.0, 0.5, 0.0])


def project(points: np.ndarray) -> np.ndarray:
    """Pixel (x, y) of world points for the camera of ANIMATED_XML (on the +Z axis)."""
    focal = (HEIGHT / 2) / math.tan(math.radians(45) / 2)
    depth = 14.0 - points[:, 2]
    return np.stack([WIDTH / 2 + focal * points[:, 0] / depth,
                     HEIGHT / 2 - focal * points[:, 1] / depth], axis=1)


@pytest.fixture
def animated_xml(tmp_path, ball_file):
    path = tmp_path / "animated.xml"
    path.write_text(ANIMATED_XML)
    return path


def test_animation_plays_pauses_and_changes_speed(open_window, animated_xml):
    curve = CatmullRomPath(points=PATH_POINTS, time=6.0)
    on_screen = project(curve.position(np.linspace(0, 6, 600)) + PATH_OFFSET)
    near_curve = cKDTree(on_screen)
    with open_window(str(animated_xml)) as window:
        assert "x1" in window.title
        first = window.shot()
        time.sleep(1.0)
        second = window.shot()
        a, b = centroid(foreground(first)), centroid(foreground(second))
        assert np.linalg.norm(a - b) > 10  # the ball moved ...
        assert near_curve.query(a)[0] < 3 and near_curve.query(b)[0] < 3  # ... along its path
        window.keys("space")
        paused = window.still()
        time.sleep(0.5)
        assert np.array_equal(window.shot(), paused)
        assert "paused" in window.title
        window.keys("space", "plus")
        window.shot_until(lambda f: not np.array_equal(f, paused), "the ball to move again")
        assert "x2" in window.title and "paused" not in window.title
        window.keys("minus", "minus", "minus")
        window.shot_until(lambda f: True, "a frame")
        assert "x0.25" in window.title
        assert window.quit() == 0


def test_o_draws_the_orbit_in_its_parent_frame(open_window, animated_xml):
    curve = CatmullRomPath(points=PATH_POINTS, time=6.0)
    expected = project(curve.position(np.linspace(0, 6, 2000)) + PATH_OFFSET)
    with open_window(str(animated_xml), "--paused") as window:
        before = window.still()
        window.keys("o")
        after = window.shot_until(lambda f: not np.array_equal(f, before), "the orbit")
        after = window.still()
        changed = np.abs(after.astype(int) - before.astype(int)).max(axis=2) > 20
        rows, cols = np.nonzero(changed)
        drawn = np.stack([cols, rows], axis=1).astype(float)
        assert len(drawn) > 300
        # every changed pixel is on the projected curve, and the curve is drawn all round
        assert np.quantile(cKDTree(expected).query(drawn)[0], 0.98) < 2.5
        ball = foreground(before)
        visible = [p for p in expected[::20]
                   if not ball[min(int(p[1]), HEIGHT - 1), min(int(p[0]), WIDTH - 1)]]
        assert np.mean(cKDTree(drawn).query(visible)[0] < 2.0) > 0.9
        window.keys("o")
        window.shot_until(lambda f: np.array_equal(f, before), "the orbit to go")
        assert window.quit() == 0


def test_a_display_without_glx_is_one_clear_error(tmp_path, ball_file):
    server, display = start_xvfb("-extension", "GLX")
    try:
        done = run_view(str(ball_file), DISPLAY=display)
    finally:
        stop(server)
    assert_one_line_pointing_to_render(done)
    assert "GLX" in done.stderr


def test_a_display_without_opengl_3_is_one_clear_error(xdisplay, ball_file):
    # Mesa's llvmpipe made to offer OpenGL 2.1 only: pyrender's viewer needs 3.3 core
    done = run_view(str(ball_file), DISPLAY=xdisplay, MESA_GL_VERSION_OVERRIDE="2.1")
    assert_one_line_pointing_to_render(done)
    assert "cannot open the viewer window" in done.stderr
