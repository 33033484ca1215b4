"""glTF Draco: .glb size and write time with and without --draco, against glTF-Transform.

Two inputs, in one run: the solar system demo (small meshes, textures) and the 1M-vertex
sphere (a smoke run: a 398-vertex sphere only). For each:
- size: meshgen's --draco .glb against its plain .glb, and against `gltf-transform draco`
  of that plain .glb (ratio = their bytes / ours, bigger is smaller);
- time: meshgen's write with --draco against without (in process, the mesh already in
  memory), and the whole `meshgen convert IN OUT.glb --draco` command against the whole
  `gltf-transform draco` command (both start a runtime, read, compress and write).
Both compressors get the same quantization bits (14 position, 10 normal, 12 uv) and the
same effort: DracoPy's compression level L is Draco's speed 10 - L, so meshgen's level 7
is glTF-Transform's --encode-speed 3 --decode-speed 3. The solar system's meshgen command
reads the scene's XML (a .glb reads as one flattened mesh); glTF-Transform reads meshgen's
plain .glb of that scene. Commands run round by round, glTF-Transform first in each.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

from meshgen.exporters import gltf
from meshgen.exporters.gltf import DracoOptions

from benchmarks.harness import Result, interleaved, scaled, time_commands
from meshgen.shapes import sphere

ROOT = Path(__file__).resolve().parents[1]
GLTF_TRANSFORM = ROOT / "tools" / "node_modules" / ".bin" / "gltf-transform"


def _inputs(folder: Path) -> list[tuple[str, object, Path, list[str]]]:
    """(label, scene or mesh, meshgen's plain .glb of it, meshgen convert's input and
    options)."""
    from meshgen.scenes import demos

    n = scaled(999, 19)
    ball = sphere(1.0, n, n)  # 999,998 vertices at full size
    ball_glb = folder / "sphere.glb"
    gltf.write_mesh(ball, ball_glb)
    inputs = [(f"sphere ({ball.vertex_count:,} vertices)", ball, ball_glb, [str(ball_glb)])]
    if scaled(True, False):  # a smoke run has the tiny sphere only
        solar = demos.load("solar_system")
        solar_glb = folder / "solar.glb"
        gltf.write_scene(solar, solar_glb)
        inputs.insert(0, ("solar system", solar, solar_glb,
                          [str(demos.path("solar_system")), "--generate-missing"]))
    return inputs


def run() -> list[Result]:
    if not GLTF_TRANSFORM.exists():
        raise RuntimeError("glTF-Transform is missing: run `make node_tools`")
    options = DracoOptions()
    bits = ["--quantize-position", str(options.position_bits), "--quantize-normal",
            str(options.normal_bits), "--quantize-texcoord", str(options.uv_bits),
            "--encode-speed", str(10 - options.level), "--decode-speed", str(10 - options.level)]
    meshgen = [sys.executable, "-m", "meshgen"]
    results: list[Result] = []
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        for label, subject, plain, source in _inputs(folder):
            stem = plain.stem
            ours_glb, theirs_glb = folder / f"{stem}_ours.glb", folder / f"{stem}_theirs.glb"
            write = gltf.write_scene if stem == "solar" else gltf.write_mesh
            again = folder / f"{stem}_again.glb"

            def with_draco(write=write, subject=subject, again=again) -> None:
                write(subject, again, draco=options)

            def without(write=write, subject=subject, again=again) -> None:
                write(subject, again)

            without_time, draco_time = interleaved([without, with_draco], repeat=3, warmup=1)
            theirs_time, ours_time = time_commands(
                [[str(GLTF_TRANSFORM), "draco", str(plain), str(theirs_glb), *bits],
                 [*meshgen, "convert", source[0], str(ours_glb), "--draco", *source[1:]]],
                repeat=3, warmup=1)
            ours_size, theirs_size = ours_glb.stat().st_size, theirs_glb.stat().st_size
            back, theirs_back = gltf.read_mesh(ours_glb), gltf.read_mesh(theirs_glb)
            if back.triangle_count != theirs_back.triangle_count:
                raise AssertionError(f"{label}: the two Draco files hold different meshes")
            subject_name = f"meshgen --draco .glb, {label}"
            results += [
                Result("gltf-draco", f"{subject_name}: size", ours_size,
                       "meshgen plain .glb", plain.stat().st_size, unit="B"),
                Result("gltf-draco", f"{subject_name}: size", ours_size,
                       "gltf-transform draco .glb", theirs_size, unit="B"),
                Result("gltf-draco", f"gltf.write with draco, {label}", draco_time,
                       "without draco", without_time),
                Result("gltf-draco", f"meshgen convert --draco command, {label}", ours_time,
                       "gltf-transform draco command", theirs_time),
            ]
    return results
