"""Shared by the glTF tests: the node tools under tools/, test textures, test scenes."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
from meshgen.scenes import (
    Camera,
    CatmullRomPath,
    Light,
    Material,
    Model,
    Node,
    Rotate,
    Scale,
    Scene,
    Spin,
    Translate,
)
from PIL import Image

from meshgen.shapes import box, cone, cylinder, plane, sphere, torus

ROOT = Path(__file__).resolve().parents[2]
TOOLS = ROOT / "tools"


def node_tool(script: str, *args: str) -> dict:
    """Run tools/<script> with node and return its JSON output.

    The tools are installed by `make node_tools`; when they are missing this fails (the
    checks they make are part of the suite, not optional).
    """
    node = shutil.which("node")
    assert node, "node is not installed: run `make node_tools` (it installs nodejs and npm)"
    for package in ("gltf-validator", "three"):
        assert (TOOLS / "node_modules" / package).is_dir(), (
            f"tools/node_modules/{package} is missing: run `make node_tools`"
        )
    done = subprocess.run(
        [node, str(TOOLS / script), *args], capture_output=True, text=True, timeout=300,
        cwd=TOOLS,
    )
    assert done.returncode == 0, f"{script} failed:\n{done.stderr}"
    return json.loads(done.stdout)


def validate(*paths: Path) -> dict[str, dict]:
    """The Khronos glTF-Validator's report of each file."""
    reports = node_tool("validate_gltf.mjs", *(str(p) for p in paths))
    return {Path(k).name: v for k, v in reports.items()}


def problems(report: dict) -> list[dict]:
    """The errors and warnings of one validator report (severity 0 and 1)."""
    return [m for m in report["messages"] if m["severity"] <= 1]


def primitives() -> dict:
    """Every primitive generator at a small size, with its course parameters, and the teapot."""
    from meshgen.bezier import teapot

    return {
        "plane": plane(2.0, 3),
        "box": box(1.0, 2.0, 3.0, 2),
        "sphere": sphere(1.0, 12, 8),
        "cone": cone(1.0, 2.0, 10, 4),
        "cylinder": cylinder(1.0, 2.0, 10, 3),
        "torus": torus(1.0, 0.3, 12, 8),
        "teapot": teapot(6),
    }


def write_textures(folder: Path) -> dict[str, Path]:
    """Small PNG, JPEG and BMP textures (the BMP must be converted on export)."""
    folder.mkdir(parents=True, exist_ok=True)
    out = {}
    for name, suffix, colour in (
        ("earth", ".png", (20, 90, 200)),
        ("mars", ".jpg", (190, 80, 30)),
        ("sun", ".bmp", (250, 220, 40)),
    ):
        path = folder / f"{name}{suffix}"
        pixels = np.zeros((8, 16, 3), dtype=np.uint8)
        pixels[:] = colour
        pixels[:4, :8] = 255
        Image.fromarray(pixels).save(path)
        out[name] = path
    return out


#: The comet's closed path from the course's phase-3 solar system (80hefner), non-planar.
COMET_PATH = np.array(
    [[-65, -10, 0], [-44, -5, 37], [0, 0, 50], [50, 5, 38],
     [76, 10, 0], [52, 5, -37], [0, 0, -50], [-43, -5, -37]],
    dtype=np.float64,
)


def solar_system(textures: dict[str, Path]) -> Scene:
    """A dynamic solar system built from the scene model: every motion the exporter maps.

    Planets share one sphere mesh; the earth is tilted before it spins; the moon orbits the
    earth's orbit node; the comet follows an aligned Catmull-Rom loop; a probe mixes a
    non-uniform scale, a rotation, a path and a translation; lights of all three kinds.
    """
    ball = sphere(1.0, 24, 12)
    ring = torus(1.0, 0.05, 48, 4)
    root = Node("scene")
    sun = Node(
        "sun",
        transforms=[Scale((4.5, 4.5, 4.5))],
        models=[Model("sphere.3d", ball, material=Material(emissive=(1.0, 0.9, 0.2)),
                      texture=textures["sun"])],
        lights=[Light("point", diffuse=(1.0, 0.95, 0.8))],
    )
    earth_orbit = Node("earth_orbit", transforms=[Spin(6.0, (0, 1, 0)), Translate((10, 0, 0))])
    earth = Node(
        "earth",
        transforms=[Rotate(-23.4, (0, 0, 1)), Spin(1.0, (0, 1, 0)), Scale((0.5, 0.5, 0.5))],
        models=[Model("sphere.3d", ball, texture=textures["earth"],
                      material=Material(specular=(0.5, 0.5, 0.5), shininess=64.0))],
    )
    moon = Node(
        "moon",
        transforms=[Spin(2.5, (0, 1, 0)), Translate((2, 0, 0)), Scale((0.2, 0.2, 0.2))],
        models=[Model("sphere.3d", ball)],
    )
    earth_orbit.children = [earth, moon]
    mars = Node(
        "mars",
        transforms=[Spin(4.0, (0, 1, 0)), Translate((15, 0, 0)), Scale((0.4, 0.4, 0.4))],
        models=[Model("sphere.3d", ball, texture=textures["mars"])],
    )
    orbit = Node("mars_orbit", transforms=[Scale((15, 1, 15))], models=[Model("orbit.3d", ring)])
    comet = Node(
        "comet",
        transforms=[CatmullRomPath(COMET_PATH / 1.5, 10.0, align=True), Scale((0.3, 0.3, 0.3))],
        models=[Model("box.3d", box(1.0))],
        lights=[Light("spot", position=(0, 0, 1), direction=(1, 0, 0), cutoff=25.0)],
    )
    probe = Node(
        "probe",
        transforms=[Scale((1, 2, 3)), Rotate(30, (1, 1, 0)), CatmullRomPath(COMET_PATH / 5, 3.0),
                    Translate((1, 0, 0)), Spin(7.0, (0, 0, 1))],
        models=[Model("cone.3d", cone(0.5, 1.0, 8, 2))],
    )
    root.children = [sun, earth_orbit, mars, orbit, comet, probe]
    root.lights = [Light("directional", direction=(1.0, 0.7, 0.5))]
    camera = Camera(position=(0.0, 40.0, 80.0), look_at=(0.0, 0.0, 0.0), fov=60, near=1, far=500)
    return Scene(root=root, camera=camera)
