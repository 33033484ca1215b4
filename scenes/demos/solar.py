"""The dynamic solar system demo, built as a Scene and written as solar_system.xml.

Run `python -m meshgen.scenes.demos.solar` to rewrite scenes/demos/solar_system.xml (committed; a
test checks that this code still makes exactly it).

What it holds: an emissive sun with a point light at its centre; the eight planets at
compressed distances (6 + 11 sqrt(AU)) and sizes (0.5 sqrt(radius in Earth radii)),
both in the real order, each spinning about its tilted axis and orbiting the sun on a
closed Catmull-Rom loop through 16 points; moons for Earth, Mars, Jupiter, Saturn and
Neptune (each orbiting by a spin of its own group, so it keeps one face to its planet);
Saturn's ring, a flattened torus; an asteroid belt of 240 bodies sharing one mesh, in
three rings turning at their own speeds; a teapot comet on an eccentric (e = 0.7),
inclined Catmull-Rom orbit whose 32 points sit at equal steps of mean anomaly (so, with
equal segment times, it speeds up near the sun as Kepler says), aligned to its path.

Every period divides LOOP (240 s), so the whole scene repeats exactly every LOOP seconds
and one animation of that length loops seamlessly.
"""

from __future__ import annotations

import dataclasses
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from meshgen.scenes.model import Camera, Light, Material, Model, Node, Scene
from meshgen.scenes.transforms import CatmullRomPath, Rotate, Scale, Spin, Transform, Translate

FOLDER = Path(__file__).parent
XML = FOLDER / "solar_system.xml"
LOOP = 240.0

SPHERE = ("sphere", "1", "32", "16")
ASTEROID = ("sphere", "1", "6", "4")
RING = ("torus", "2", "0.6", "64", "16")
TEAPOT = ("patch", "teapot.patch", "6")
#: the course teapot is an open surface whose handle meets the body at single points
#: (docs/formats.md, "Validation expectations")
TEAPOT_EXPECTATIONS = {"expect": "open", "known": ("NON_MANIFOLD_VERTICES",)}
TAIL = ("cone", "0.5", "4", "16", "1")

ASTEROIDS = 240
#: (inner radius, outer radius, period) of the belt's three rings
BELT = ((22.3, 23.4, 48.0), (23.4, 24.6, 60.0), (24.6, 25.7, 80.0))
COMET_A, COMET_E, COMET_POINTS, COMET_PERIOD = 34.0, 0.7, 32, 120.0


@dataclass(frozen=True)
class Moon:
    """A moon: its distance from the planet's centre, radius, orbit period, texture."""

    name: str
    distance: float
    radius: float
    period: float
    retrograde: bool = False


@dataclass(frozen=True)
class Planet:
    """A planet: real semi-major axis (AU), radius (Earth radii), inclination and tilt
    (degrees), and the demo's orbit and spin periods (seconds, each dividing LOOP)."""

    name: str
    au: float
    earth_radii: float
    inclination: float
    tilt: float
    orbit: float
    spin: float
    moons: tuple[Moon, ...] = ()
    ring: bool = False

    @property
    def distance(self) -> float:
        """Compressed distance from the sun (scene units)."""
        return 6.0 + 11.0 * math.sqrt(self.au)

    @property
    def radius(self) -> float:
        """Compressed radius (scene units)."""
        return round(0.5 * math.sqrt(self.earth_radii), 4)


# Semi-major axes, radii, inclinations and axial tilts: NASA planetary fact sheets
# (nssdc.gsfc.nasa.gov/planetary/factsheet). A tilt above 90 degrees is a retrograde spin.
PLANETS = (
    Planet("Mercury", 0.387, 0.383, 7.0, 0.03, 8, 16),
    Planet("Venus", 0.723, 0.949, 3.4, 177.4, 12, 24),
    Planet("Earth", 1.0, 1.0, 0.0, 23.4, 16, 2, (Moon("Moon", 1.0, 0.13, 6),)),
    Planet("Mars", 1.524, 0.532, 1.9, 25.2, 20, 2,
           (Moon("Phobos", 0.6, 0.05, 2), Moon("Deimos", 0.8, 0.04, 5))),
    Planet("Jupiter", 5.20, 11.21, 1.3, 3.1, 40, 1,
           (Moon("Io", 2.2, 0.12, 3), Moon("Europa", 2.6, 0.11, 6),
            Moon("Ganymede", 3.2, 0.17, 12), Moon("Callisto", 3.9, 0.16, 30))),
    Planet("Saturn", 9.58, 9.45, 2.5, 26.7, 60, 1,
           (Moon("Rhea", 4.2, 0.08, 8), Moon("Titan", 4.5, 0.2, 16)), ring=True),
    Planet("Uranus", 19.2, 4.01, 0.8, 97.8, 120, 1.5),
    Planet("Neptune", 30.05, 3.88, 1.8, 28.3, 240, 1.5,
           (Moon("Triton", 1.6, 0.1, 10, retrograde=True),)),
)
SUN_RADIUS, SUN_SPIN = 3.5, 24.0
UP = (0.0, 1.0, 0.0)


def texture(name: str) -> Path:
    """The resolved path of a demo texture."""
    return (FOLDER / "textures" / name).resolve()


def _model(file: str, generator: tuple[str, ...], image: str, **material: object) -> Model:
    return Model(
        file=file,
        path=(FOLDER / file).resolve(),
        material=Material(**material),  # type: ignore[arg-type]
        texture=texture(image),
        generator=generator,
    )


def _sphere(image: str, **material: object) -> Model:
    return _model("sphere.3d", SPHERE, image, **material)


def circle_points(radius: float, count: int, phase: float, inclination: float) -> np.ndarray:
    """`count` points counter-clockwise about +Y on a circle tilted by `inclination`."""
    angles = phase + 2.0 * np.pi * np.arange(count) / count
    # counter-clockwise about +Y: Ry(theta) takes +X to (cos theta, 0, -sin theta)
    flat = np.stack([np.cos(angles), np.zeros(count), -np.sin(angles)], axis=1) * radius
    tilt = math.radians(inclination)
    rot_x = np.array([[1, 0, 0], [0, math.cos(tilt), -math.sin(tilt)],
                      [0, math.sin(tilt), math.cos(tilt)]])
    return flat @ rot_x.T


def kepler_points(a: float, e: float, count: int) -> np.ndarray:
    """Ellipse points (sun at a focus) at equal steps of mean anomaly, counter-clockwise
    about +Y, perihelion on +X. Kepler's equation E - e sin E = M solved by Newton steps."""
    mean = 2.0 * np.pi * np.arange(count) / count
    ecc = mean.copy()
    for _ in range(50):
        ecc -= (ecc - e * np.sin(ecc) - mean) / (1.0 - e * np.cos(ecc))
    x = a * (np.cos(ecc) - e)
    y = a * math.sqrt(1.0 - e * e) * np.sin(ecc)
    return np.stack([x, np.zeros(count), -y], axis=1)


def _round(points: np.ndarray) -> list[tuple[float, float, float]]:
    """Points rounded to 4 decimals, so the XML stays readable."""
    return [tuple(round(float(c), 4) for c in p) for p in points]  # type: ignore[misc]


def planet_node(planet: Planet, index: int) -> Node:
    """A planet's orbit group holding its tilted system: the spinning body, ring, moons."""
    phase = 2.0 * np.pi * ((index * 0.382) % 1.0)  # golden-ratio spread of start angles
    orbit = CatmullRomPath(
        _round(circle_points(planet.distance, 16, phase, planet.inclination)), planet.orbit
    )
    body = Node(
        name=f"{planet.name}_body",
        transforms=[Spin(planet.spin, UP), Scale((planet.radius,) * 3)],
        models=[_sphere(f"{planet.name.lower()}.png")],
    )
    system = Node(name=f"{planet.name}_system", children=[body])
    if planet.tilt >= 0.5:  # Mercury's 0.03 degrees is left out
        system.transforms.append(Rotate(planet.tilt, (0.0, 0.0, 1.0)))
    if planet.ring:
        r = planet.radius
        system.children.append(Node(
            name=f"{planet.name}_ring",
            transforms=[Scale((r, 0.02 * r, r))],
            models=[_model("ring.3d", RING, "saturn_ring.png")],
        ))
    for moon in planet.moons:
        axis = (0.0, -1.0, 0.0) if moon.retrograde else UP
        system.children.append(Node(
            name=moon.name,
            transforms=[Spin(moon.period, axis), Translate((moon.distance, 0.0, 0.0)),
                        Scale((moon.radius,) * 3)],
            models=[_sphere(f"{moon.name.lower()}.png")],
        ))
    return Node(name=planet.name, transforms=[orbit], children=[system])


def belt_node(seed: int = 7) -> Node:
    """The asteroid belt: three rings of static bodies, each ring turning as a whole."""
    rng = np.random.default_rng(seed)
    radius = rng.uniform(BELT[0][0], BELT[-1][1], ASTEROIDS)
    angle = rng.uniform(0, 360, ASTEROIDS)
    height = rng.normal(0, 0.35, ASTEROIDS)
    size = rng.uniform(0.05, 0.14, ASTEROIDS)
    stretch = rng.uniform(0.6, 1.4, (ASTEROIDS, 3))
    axes = rng.normal(size=(ASTEROIDS, 3))
    turn = rng.uniform(0, 360, ASTEROIDS)
    rings = []
    for k, (inner, outer, period) in enumerate(BELT):
        ring = Node(name=f"Belt_{('inner', 'middle', 'outer')[k]}",
                    transforms=[Spin(period, UP)])
        members = np.flatnonzero((radius >= inner) & (radius < outer) if k < len(BELT) - 1
                                 else (radius >= inner))
        for i in members:
            theta = math.radians(angle[i])
            transforms: list[Transform] = [
                Translate((round(radius[i] * math.cos(theta), 4), round(float(height[i]), 4),
                           round(-radius[i] * math.sin(theta), 4))),
                Rotate(round(float(turn[i]), 2), tuple(round(float(c), 3) for c in axes[i])),
                Scale(tuple(round(float(size[i] * s), 4) for s in stretch[i])),
            ]
            ring.children.append(Node(
                name=f"asteroid_{i:03d}",
                transforms=transforms,
                models=[_model("asteroid.3d", ASTEROID, "asteroid.png")],
            ))
        rings.append(ring)
    return Node(name="Asteroid_belt", children=rings)


def comet_node() -> Node:
    """The teapot comet: an eccentric, inclined Kepler-timed loop, aligned to its path."""
    points = kepler_points(COMET_A, COMET_E, COMET_POINTS)
    tilt, turn = math.radians(12.0), math.radians(35.0)
    rot_x = np.array([[1, 0, 0], [0, math.cos(tilt), -math.sin(tilt)],
                      [0, math.sin(tilt), math.cos(tilt)]])
    rot_y = np.array([[math.cos(turn), 0, math.sin(turn)], [0, 1, 0],
                      [-math.sin(turn), 0, math.cos(turn)]])
    path = CatmullRomPath(_round(points @ (rot_y @ rot_x).T), COMET_PERIOD, align=True)
    teapot = Node(
        name="Comet_teapot",
        # the teapot is Z-up with its spout along +X: turned -90 degrees about X it stands
        # Y-up, its spout along the path's tangent (the aligned frame's X)
        transforms=[Rotate(-90.0, (1.0, 0.0, 0.0)), Scale((0.5, 0.5, 0.5))],
        models=[dataclasses.replace(
            _model("teapot.3d", TEAPOT, "comet.png", specular=(0.6, 0.6, 0.6), shininess=64.0),
            **TEAPOT_EXPECTATIONS)],
    )
    tail = Node(
        name="Comet_tail",
        # the cone's apex (+Y) turned to -X: the tail trails behind the teapot
        transforms=[Translate((-0.6, 0.6, 0.0)), Rotate(90.0, (0.0, 0.0, 1.0))],
        models=[_model("tail.3d", TAIL, "comet.png", emissive=(0.35, 0.45, 0.6))],
    )
    return Node(name="Comet", transforms=[path], children=[teapot, tail])


def build() -> Scene:
    """The solar system Scene (meshes not loaded; `scenes.demos.load` makes them)."""
    sun = Node(
        name="Sun",
        transforms=[Rotate(7.25, (0.0, 0.0, 1.0)), Spin(SUN_SPIN, UP),
                    Scale((SUN_RADIUS,) * 3)],
        models=[_sphere("sun.png", emissive=(1.0, 1.0, 1.0))],
    )
    root = Node(name="scene", lights=[Light(kind="point", position=(0.0, 0.0, 0.0))])
    root.children = [sun, *(planet_node(p, i) for i, p in enumerate(PLANETS)), belt_node(),
                     comet_node()]
    camera = Camera(position=(0.0, 50.0, 120.0), look_at=(0.0, 0.0, 0.0), up=UP, fov=45.0,
                    near=0.5, far=1000.0)
    return Scene(root=root, camera=camera, path=XML.resolve())


COMMENT = (
    "The meshgen dynamic solar system demo, made by scenes/demos/solar.py\n"
    "     (python -m meshgen.scenes.demos.solar); see that module for what it holds.\n"
    f"     Every period divides {LOOP:g} s, so the whole scene loops every {LOOP:g} s."
)


def text() -> str:
    """The demo's XML text, as `write` writes it into this folder."""
    from meshgen.scenes.writer import scene_xml

    return scene_xml(build(), XML, COMMENT)


def write(path: Path = XML) -> Path:
    """Write the demo's XML (with a comment saying where it comes from)."""
    from meshgen.scenes.writer import write_scene_xml

    write_scene_xml(build(), path, comment=COMMENT)
    return path


if __name__ == "__main__":
    print(write(Path(sys.argv[1]) if len(sys.argv) > 1 else XML))
