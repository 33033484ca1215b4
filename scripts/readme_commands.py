"""Run every command of README.md's fenced `sh` blocks, in order, in a scratch folder.

`python scripts/readme_commands.py [README]` makes the inputs the commands name (sphere.3d,
teapot.stl, scene.xml, solar.xml, broken.obj, ...) and runs each command with bash, with
this checkout's `meshgen` first on PATH; it prints one line per command and exits 1 when
any exits other than its expected code. tests/test_readme.py runs it as a test.

Not run as written: the `make` lines (they are the setup and the test suite themselves),
and `meshgen view` (a window that waits for a user): those run without a display, where
the README promises the viewer stops at once with a message naming `meshgen render`
after reading its input, so the arguments and the input are still checked.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: commands (without their comment) whose documented exit code is not 0
EXPECTED_CODES: dict[str, int] = {
    # plane.3d is among them: an open plane validated as closed has boundary errors, and
    # "1 on errors" is the documented verdict (the next line validates it --expect open)
    "meshgen validate *.3d -o report.html": 1,
}
#: exit code of `meshgen view` without a display (README: "stops at once")
NO_DISPLAY_CODE = 1


@dataclass(frozen=True)
class Command:
    """One line of a README `sh` block: its line number and its text (comment left on)."""

    line: int
    text: str

    @property
    def program(self) -> str:
        return self.text.split()[0]


def commands(readme: str) -> list[Command]:
    """The commands of every ```sh block, in order: each non-empty line, with the lines
    after a line ending in a backslash joined to it (numbered by its first line)."""
    found: list[Command] = []
    inside = False
    start, text = 0, None
    for number, line in enumerate(readme.splitlines(), start=1):
        if re.fullmatch(r"```sh\s*", line):
            inside = True
            continue
        if inside and line.startswith("```"):
            inside = False
            continue
        if text is not None:
            text += " " + line.strip()
        elif inside and line.strip() and not line.lstrip().startswith("#"):
            start, text = number, line.strip()
        else:
            continue
        if text.endswith("\\"):
            text = text[:-1].rstrip()
        else:
            found.append(Command(start, text))
            text = None
    return found


def prepare(folder: Path) -> None:
    """The input files the README's commands name, made with this checkout's meshgen."""
    import numpy as np
    from meshgen.scenes import demos

    from meshgen import bezier, exporters
    from meshgen.mesh import Mesh
    from meshgen.shapes import plane, sphere

    ball = sphere(1.0, 16, 8)
    exporters.write_mesh(bezier.teapot(6), folder / "teapot.stl")
    exporters.write_mesh(ball, folder / "model.obj")
    exporters.write_mesh(ball, folder / "model.glb")
    exporters.write_mesh(plane(2.0, 4), folder / "plane.3d")
    big = Mesh(ball.positions * np.float32(100), ball.triangles, ball.normals, ball.uvs)
    exporters.write_mesh(big, folder / "scan.ply")
    # broken: one triangle twice and one missing (a hole), for --repair
    broken = Mesh(ball.positions, np.concatenate([ball.triangles[1:], ball.triangles[2:3]]),
                  ball.normals, ball.uvs)
    exporters.write_mesh(broken, folder / "broken.obj")
    (folder / "models").mkdir()
    exporters.write_mesh(ball, folder / "models" / "ball.obj")
    (folder / "extra").mkdir()
    exporters.write_mesh(ball, folder / "extra" / "ball2.stl")
    # the solar-system demo as a user copies it: the XML and its textures, no meshes
    shutil.copyfile(demos.path("solar_system"), folder / "solar.xml")
    shutil.copytree(demos.path("solar_system").parent / "textures", folder / "textures")
    # scene.xml: a small animated scene (a spinning textured sphere on a path, a light)
    (folder / "scene.xml").write_text(SCENE)
    exporters.write_mesh(ball, folder / "sphere.3d")


#: the README's `scene.xml`: one spin and one Catmull-Rom loop, so it has a loop to render
SCENE = """<scene>
  <lights><light type="POINT" posX="0" posY="5" posZ="5" /></lights>
  <group name="ball">
    <translate time="4">
      <point X="1" Y="0" Z="0" /><point X="0" Y="0" Z="1" />
      <point X="-1" Y="0" Z="0" /><point X="0" Y="0" Z="-1" />
    </translate>
    <rotate time="2" axisX="0" axisY="1" axisZ="0" />
    <models><model file="sphere.3d" texture="textures/earth.png" /></models>
  </group>
</scene>
"""


def environment() -> dict[str, str]:
    """PATH with this checkout's meshgen first; no display (see the module docstring)."""
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    return env


def expected_code(command: Command) -> int:
    """The exit code the README documents for the command (0 unless listed)."""
    if command.text.startswith("meshgen view"):
        return NO_DISPLAY_CODE
    return EXPECTED_CODES.get(command.text.split("#")[0].strip(), 0)


def as_documented(command: Command, code: int, output: str) -> bool:
    """The command exited as documented (a viewer without a display also names render)."""
    if code != expected_code(command):
        return False
    return not command.text.startswith("meshgen view") or "meshgen render" in output


def run(readme: Path, folder: Path) -> list[tuple[Command, int, str, bool]]:
    """(command, exit code, output, as documented) for each command that is run."""
    prepare(folder)
    env = environment()
    results = []
    for command in commands(readme.read_text(encoding="utf-8")):
        if command.program == "make":
            continue
        done = subprocess.run(["bash", "-c", command.text], cwd=folder, env=env,
                              capture_output=True, text=True, timeout=600, check=False)
        output = done.stdout + done.stderr
        results.append((command, done.returncode, output,
                        as_documented(command, done.returncode, output)))
    return results


def main(argv: list[str]) -> int:
    """Run the commands of README.md (or argv[0]) in a scratch folder; 1 when any is off."""
    readme = Path(argv[0]) if argv else ROOT / "README.md"
    with tempfile.TemporaryDirectory(prefix="readme-") as scratch:
        results = run(readme, Path(scratch))
    failed = 0
    for command, code, output, ok in results:
        failed += not ok
        print(f"{'ok ' if ok else 'BAD'} {readme.name}:{command.line} exit {code}: {command.text}")
        if not ok:
            print("    " + output.strip().replace("\n", "\n    "))
    print(f"{len(results) - failed} of {len(results)} README commands as documented")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
