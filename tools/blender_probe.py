"""Import .glb/.gltf and .usda/.usdc/.usdz files into Blender, one after the other into a
fresh empty scene each, and report, as JSON, the world-space vertex positions of every body
at given times (seconds).

usage: .tools/blender/bin/python tools/blender_probe.py --out REPORT.json
           FILE --at T1,T2,... [FILE --at T1,T2,... ...]
(make blender makes that Python). The importers print to stdout, so the report is a file:
{"blender": version, "files": {FILE: {"fps", "frames", "times": {T: {body: [[x, y, z]...]}}}}}.

Bodies are what the evaluated dependency graph draws: its object instances, so that USD's
instanceable prims (collection instances in Blender) count as the bodies they place. Each
is reported by its name path (instancer first) with its (V, 3) positions in Blender's own
world frame (Z up) at each time, the scene evaluated at frame t x fps (subframes included).
"""

import json
import sys

import bpy
import numpy as np


def load(path: str) -> None:
    """A fresh empty Blender scene with the file imported into it."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    lower = path.lower()
    if lower.endswith((".glb", ".gltf")):
        bpy.ops.import_scene.gltf(filepath=path)
    elif lower.endswith((".usda", ".usdc", ".usdz", ".usd")):
        bpy.ops.wm.usd_import(filepath=path)
    else:
        raise SystemExit(f"blender_probe: cannot import {path}")


def set_time(scene: "bpy.types.Scene", seconds: float) -> None:
    """Evaluate the scene at `seconds`: frame seconds x fps, its fraction as the subframe
    (both importers put a key at time t on frame t x fps, docs/export.md)."""
    frame = seconds * scene.render.fps / scene.render.fps_base
    whole = int(np.floor(frame))
    scene.frame_set(whole, subframe=float(frame - whole))


def bodies() -> dict[str, list]:
    """Name path -> world-space vertices of every mesh the evaluated scene draws."""
    graph = bpy.context.evaluated_depsgraph_get()
    found: dict[str, list] = {}
    for instance in graph.object_instances:
        obj = instance.object
        if obj.type != "MESH":
            continue
        mesh = obj.data
        count = len(mesh.vertices)
        local = np.empty(count * 3)
        mesh.vertices.foreach_get("co", local)
        local = local.reshape(-1, 3)
        matrix = np.array(instance.matrix_world)
        world = local @ matrix[:3, :3].T + matrix[:3, 3]
        owner = instance.parent.name + "/" if instance.is_instance and instance.parent else ""
        name = owner + obj.name
        while name in found:
            name += "+"
        found[name] = world.tolist()
    return found


def main() -> None:
    """Probe every FILE at its times; write the report."""
    argv = sys.argv[1:]
    if "--out" not in argv or argv.index("--out") + 1 >= len(argv):
        raise SystemExit(__doc__)
    out_at = argv.index("--out")
    out, rest = argv[out_at + 1], argv[:out_at] + argv[out_at + 2:]
    if not rest or len(rest) % 3 or any(flag != "--at" for flag in rest[1::3]):
        raise SystemExit(__doc__)
    pairs = list(zip(rest[0::3], rest[2::3]))
    report = {"blender": bpy.app.version_string, "files": {}}
    for path, times in pairs:
        load(path)
        scene = bpy.context.scene
        seen = report["files"][path] = {
            "fps": scene.render.fps / scene.render.fps_base,
            "frames": [scene.frame_start, scene.frame_end],
            "times": {},
        }
        for text in times.split(","):
            set_time(scene, float(text))
            seen["times"][text] = bodies()
    with open(out, "w", encoding="utf-8") as handle:
        json.dump(report, handle)


if __name__ == "__main__":
    main()
