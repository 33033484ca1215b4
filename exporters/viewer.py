"""The interactive viewer: a Mesh or a Scene in a pyrender window, its animations in real time.

Owns the window, its keys and how they drive the two cameras (orbit and free first-person),
the clock of scene time and the drawn Catmull-Rom orbits (those three are
exporters._viewer_motion's, which needs no window). The scene translation (lights, materials,
textures, camera) is _preview_scene.Previewer's; the on-screen platform and pyrender's patches
are exporters._pyrender's.

- Time: scene seconds run at `speed` x wall-clock seconds from the first frame; one
  FrameState is carried through the increasing times, so aligned paths follow the
  course engine's frame rule exactly (as the engine did from frame to frame).
- Orbit camera (`1`): pyrender's trackball around the scene camera's lookAt point (the
  framing camera looks at the scene's centre): left-drag rotates, right-drag and the
  wheel zoom, middle-drag pans.
- Free camera (`2`): an eye with a heading (yaw about world +Y) and a pitch (clamped
  short of straight up/down); `w`/`s` move along the view direction, `a`/`d` sideways,
  one step per press and on at a steady speed while held; left-drag looks around.
- Orbits (`o`): each Catmull-Rom path drawn as a GL line loop through points sampled on
  its curve, placed in the frame the path is evaluated in: its node's parent's world
  matrix times the node's transforms before the path (so a moon's orbit travels with
  its planet).
- A scene without its own camera is seen through the framing camera, with near/far
  planes widened so the scene stays in view while the camera moves away or through it.
- The status (camera, speed, pause) is shown in the window title, never over the picture.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from meshgen.exporters import _pyrender
from meshgen.exporters._framing import Subject, as_scene
from meshgen.exporters._preview_scene import Previewer
from meshgen.exporters._viewer_motion import (  # noqa: F401  (the viewer's public names)
    LOOK_RATE,
    MAX_FRAME_STEP,
    MAX_PITCH,
    MAX_SPEED,
    MIN_SPEED,
    ORBIT_SAMPLES,
    SPEED_STEP,
    Clock,
    FreeCamera,
    Orbit,
    orbits,
    viewing_camera,
)
from meshgen.scenes.transforms import FrameState

from meshgen.errors import MeshgenError

DEFAULT_SIZE = (800, 600)
MOVE_STEP = 0.1  # free camera: one key press moves this fraction of the scene radius
MOVE_RATE = 1.0  # ... and holding the key this many radii per second
REFRESH_RATE = 30.0  # frames per second asked of pyrender's viewer

ORBIT, FREE = "orbit", "free"

#: (keys, what they do), for --help and the README
CONTROLS: tuple[tuple[str, str], ...] = (
    ("1", "orbit camera: left-drag rotates around the scene, right-drag (or the wheel) "
          "zooms, middle-drag pans"),
    ("2", "free first-person camera: w a s d move along the view direction (and sideways), "
          "left-drag looks around, the wheel moves forward and back"),
    ("x", "show or hide the X (red), Y (green), Z (blue) axes"),
    ("o", "show or hide the orbits of the Catmull-Rom paths"),
    ("space", "pause or resume time"),
    ("+ / -", "time twice as fast / half as fast"),
    ("r", "reset: time 0 at speed 1, playing, the starting view with the orbit camera"),
    ("q / Esc", "quit"),
)


def controls_text(width: int = 79) -> str:
    """The controls as a two-column text table `width` characters wide (for --help)."""
    import textwrap

    keys_width = max(len(keys) for keys, _ in CONTROLS)
    indent = " " * (keys_width + 4)
    lines = []
    for keys, what in CONTROLS:
        lines.append(textwrap.fill(what, width, initial_indent=f"  {keys:<{keys_width}}  ",
                                   subsequent_indent=indent))
    return "\n".join(lines)


def check_display() -> str:
    """The X display to open; one clear MeshgenError (pointing to render) when there is none."""
    return _pyrender.check_display()



# --------------------------------------------------------------------------------------
# the window
# --------------------------------------------------------------------------------------
@dataclass
class _State:
    """Everything the window keeps between frames (one attribute on the pyglet window)."""

    previewer: Previewer
    title: str
    clock: Clock
    radius: float
    target: np.ndarray
    show_orbits: bool
    axes: bool
    frame_state: FrameState = field(default_factory=FrameState)
    mode: str = ORBIT
    free: FreeCamera | None = None
    held: set[int] = field(default_factory=set)
    last: float | None = None
    drawn: int = 0


def _window_class() -> type:
    """pyrender's (patched) Viewer with meshgen's keys, cameras and clock."""
    base = _pyrender.viewer_class()
    import pyglet
    from pyrender.trackball import Trackball

    key = pyglet.window.key
    mouse = pyglet.window.mouse
    moves = {key.W: (1.0, 0.0), key.S: (-1.0, 0.0), key.A: (0.0, -1.0), key.D: (0.0, 1.0)}
    faster = {key.PLUS, key.EQUAL, key.NUM_ADD}
    slower = {key.MINUS, key.UNDERSCORE, key.NUM_SUBTRACT}

    class MeshgenViewer(base):
        """The viewer window; runs its event loop from __init__ until it is closed."""

        def __init__(self, state: _State, size: tuple[int, int]) -> None:
            self._meshgen = state
            state.previewer.show_axes(state.axes)
            self._mg_set_orbits(state.show_orbits)
            self._mg_pose_scene()
            super().__init__(
                state.previewer.pyrender_scene,
                viewport_size=size,
                run_in_thread=False,
                view_center=state.target,
                window_title=state.title,
                refresh_rate=REFRESH_RATE,
            )

        # -- drawing once per frame ---------------------------------------------------
        # pyrender's timer calls on_draw itself, and then pyglet's event loop dispatches
        # on_draw again and flips: every frame would be drawn twice, the first picture
        # thrown away. Only the event loop's draw (the one that is shown) is done.
        _mg_dispatching_draw = False

        def dispatch_event(self, *args: Any) -> Any:
            """pyglet's dispatch, noting when it is the event loop's on_draw."""
            if args and args[0] == "on_draw":
                self._mg_dispatching_draw = True
                try:
                    return super().dispatch_event(*args)
                finally:
                    self._mg_dispatching_draw = False
            return super().dispatch_event(*args)

        def on_draw(self) -> None:
            """Draw the frame the event loop is about to show (see dispatch_event)."""
            if self._mg_dispatching_draw:
                super().on_draw()

        # -- the scene at the clock's time --------------------------------------------
        def _mg_pose_scene(self) -> None:
            state = self._meshgen
            t = state.clock.time
            state.previewer.pose(t, state.frame_state)

        def _mg_set_orbits(self, visible: bool) -> None:
            state = self._meshgen
            state.previewer.show_orbits(visible)
            state.show_orbits = visible

        def _render(self) -> None:
            state = self._meshgen
            now = time.monotonic()
            step = 0.0 if state.last is None else min(now - state.last, MAX_FRAME_STEP)
            state.last = now
            if state.drawn == 0:
                self._mg_caption()
            state.clock.advance(step)
            if state.mode == FREE and state.free is not None:
                ahead = sum(moves[s][0] for s in state.held if s in moves)
                aside = sum(moves[s][1] for s in state.held if s in moves)
                state.free.move(ahead * MOVE_RATE * state.radius * step,
                                aside * MOVE_RATE * state.radius * step)
            self._mg_pose_scene()
            state.previewer.follow_camera(self._trackball.pose)
            super()._render()
            state.drawn += 1

        def _mg_caption(self) -> None:
            state, clock = self._meshgen, self._meshgen.clock
            camera = "orbit camera" if state.mode == ORBIT else "free camera"
            speed = f"time x{clock.speed:g}" + (" (paused)" if clock.paused else "")
            self.set_caption(f"{state.title} - {camera}, {speed}")

        # -- cameras ------------------------------------------------------------------
        def _mg_use_orbit(self) -> None:
            state = self._meshgen
            if state.mode == ORBIT or state.free is None:
                return
            free = state.free
            distance = float(np.linalg.norm(state.target - free.eye)) or state.radius
            target = free.eye + free.forward * distance
            self._trackball = Trackball(free.pose, self.viewport_size, self.scene.scale, target)
            state.mode, state.free = ORBIT, None

        def _mg_use_free(self) -> None:
            state = self._meshgen
            if state.mode == FREE:
                return
            state.free = FreeCamera.from_pose(self._trackball.pose)
            self._trackball = state.free  # pyrender's _render reads `.pose` from it
            state.mode = FREE

        def _mg_reset(self) -> None:
            state = self._meshgen
            state.clock.reset()
            state.frame_state = FrameState()
            state.mode, state.free = ORBIT, None
            state.held.clear()
            self._reset_view()

        # -- input --------------------------------------------------------------------
        def on_key_press(self, symbol: int, modifiers: int) -> None:
            """meshgen's keys (see CONTROLS); pyrender's own key bindings are not used."""
            state = self._meshgen
            if symbol in (key.Q, key.ESCAPE):
                self.on_close()
                return
            if symbol in moves:
                if state.mode == FREE and state.free is not None and symbol not in state.held:
                    ahead, aside = moves[symbol]
                    state.free.move(ahead * MOVE_STEP * state.radius,
                                    aside * MOVE_STEP * state.radius)
                state.held.add(symbol)
                return
            if symbol in (key._1, key.NUM_1):
                self._mg_use_orbit()
            elif symbol in (key._2, key.NUM_2):
                self._mg_use_free()
            elif symbol == key.X:
                state.axes = not state.axes
                state.previewer.show_axes(state.axes)
            elif symbol == key.O:
                self._mg_set_orbits(not state.show_orbits)
            elif symbol == key.SPACE:
                state.clock.toggle()
            elif symbol in faster:
                state.clock.faster()
            elif symbol in slower:
                state.clock.slower()
            elif symbol == key.R:
                self._mg_reset()
            else:
                return
            self._mg_caption()

        def on_key_release(self, symbol: int, modifiers: int) -> None:
            """A movement key let go stops moving."""
            self._meshgen.held.discard(symbol)

        def on_mouse_press(self, x: int, y: int, buttons: int, modifiers: int) -> None:
            """Orbit camera: pyrender's trackball; free camera: start looking around."""
            if self._meshgen.mode == ORBIT:
                super().on_mouse_press(x, y, buttons, modifiers)

        def on_mouse_drag(
            self, x: int, y: int, dx: int, dy: int, buttons: int, modifiers: int
        ) -> None:
            """Orbit camera: rotate/zoom/pan; free camera: a left-drag turns the view."""
            state = self._meshgen
            if state.mode == ORBIT:
                super().on_mouse_drag(x, y, dx, dy, buttons, modifiers)
            elif state.free is not None and buttons & mouse.LEFT:
                state.free.look(dx, dy)

        def on_mouse_scroll(self, x: int, y: int, dx: float, dy: float) -> None:
            """Orbit camera: zoom; free camera: move forward (up) or back (down)."""
            state = self._meshgen
            if state.mode == ORBIT:
                super().on_mouse_scroll(x, y, dx, dy)
            elif state.free is not None:
                state.free.move(dy * MOVE_STEP * state.radius, 0.0)

    return MeshgenViewer


def view(
    subject: Subject,
    *,
    size: tuple[int, int] = DEFAULT_SIZE,
    title: str = "meshgen view",
    speed: float = 1.0,
    paused: bool = False,
    axes: bool = False,
    show_orbits: bool = False,
) -> None:
    """Open the viewer window on a Mesh or a Scene and return when it is closed."""
    width, height = int(size[0]), int(size[1])
    clock = Clock(speed=speed, paused=paused)
    scene = as_scene(subject)
    window = _window_class()  # checks the display first, binds OpenGL to GLX
    camera = viewing_camera(scene, width / height)
    previewer = Previewer(scene, size=(width, height), camera=camera, platform=None)
    centre = np.asarray(camera.look_at, dtype=np.float64)
    distance = float(np.linalg.norm(np.subtract(camera.position, camera.look_at)))
    box = scene.bounds()
    radius = float(np.linalg.norm(box[1] - box[0])) / 2.0 if np.any(box) else 0.0
    state = _State(
        previewer=previewer,
        title=title,
        clock=clock,
        radius=radius if radius > 0 else max(distance / 3.0, 1e-3),
        target=centre,
        show_orbits=show_orbits,
        axes=axes,
    )
    try:
        window(state, (width, height))
    except MeshgenError:
        raise
    except Exception as exc:  # pyglet / GL failures: one message, no traceback
        if state.drawn == 0:
            raise MeshgenError(
                f"cannot open the viewer window: {type(exc).__name__}: {exc}; "
                "use `meshgen render` for pictures without a window"
            ) from exc
        raise MeshgenError(f"the viewer stopped: {type(exc).__name__}: {exc}") from exc
