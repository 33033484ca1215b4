"""`meshgen scene info|demos` (a scene's tree, the demo scenes) and `meshgen build` (its models)."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from meshgen.cli._inputs import add_scene_options, load_scene
from meshgen.words import plural

if TYPE_CHECKING:  # the scenes package (and SciPy behind it) loads when a command runs
    from meshgen.scenes import Light, Model, Node, Scene
    from meshgen.scenes.transforms import Transform

#: children shown per group before "... N more" (unless --all)
SHOWN_CHILDREN = 12


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `scene` and `build` commands."""
    p = sub.add_parser("scene", help="look at scene XML files and the demo scenes",
                       description="Inspect course scene XML files (either dialect).")
    actions = p.add_subparsers(dest="scene_command", metavar="ACTION",
                               parser_class=type(p))
    info = actions.add_parser(
        "info", help="print a scene's tree: nodes, transforms, animations, models, lights",
        description="Print the scene's tree: every group with its transforms (animations "
        "with their periods), models (file, texture, material) and lights. Model files are "
        "not opened unless --load is given.")
    info.add_argument("scene", metavar="SCENE.xml")
    info.add_argument("--all", action="store_true",
                      help=f"show every child group (default: the first {SHOWN_CHILDREN})")
    info.add_argument("--load", action="store_true",
                      help="load the model files and show their vertex and triangle counts")
    add_scene_options(info, generate_help="with --load, make missing model files from their "
                      "<!-- generator ... --> comments")
    info.set_defaults(func=run_info)
    demos = actions.add_parser("demos", help="list the demo scenes and where their XML is",
                               description="List meshgen's demo scenes.")
    demos.add_argument("--path", metavar="NAME",
                       help="print only this demo's XML path (for scripts)")
    demos.set_defaults(func=run_demos)
    p.set_defaults(func=lambda args: _usage(p))

    b = sub.add_parser(
        "build", help="write every model a scene needs as mesh files",
        description="Write every model the scene needs into DIR (as .3d, or the format of "
        "the model's extension), keeping their paths relative to the scene, and copy the "
        "scene file and its textures there, so DIR holds a complete scene.")
    b.add_argument("scene", metavar="SCENE.xml")
    b.add_argument("-o", "--output", metavar="DIR", required=True, help="output folder")
    add_scene_options(b, generate_help="make missing model files from the scene's "
                      "<!-- generator ... --> comments")
    b.set_defaults(func=run_build)


def _usage(parser: argparse.ArgumentParser) -> int:
    parser.print_help(sys.stderr)
    parser.error("no sub-command given; choose one of the sub-commands above")
    return 2


# -- info ------------------------------------------------------------------------------
def _v(values: tuple[float, ...] | list[float]) -> str:
    return "(" + ", ".join(f"{float(v):g}" for v in values) + ")"


def _transform(tr: Transform) -> str:
    from meshgen.scenes import CatmullRomPath, Rotate, Scale, Spin, Translate

    if isinstance(tr, Translate):
        return f"translate {_v(tr.offset)}"
    if isinstance(tr, Rotate):
        return f"rotate {tr.angle:g} deg about {_v(tr.axis)}"
    if isinstance(tr, Scale):
        return f"scale {_v(tr.factors)}"
    if isinstance(tr, Spin):
        return f"spin: a full turn every {tr.time:g} s about {_v(tr.axis)}"
    if isinstance(tr, CatmullRomPath):
        aligned = ", aligned to the path" if tr.align else ""
        return (f"path: Catmull-Rom loop through {len(tr.points)} points every {tr.time:g} s"
                f"{aligned}")
    return type(tr).__name__


def _light(light: Light) -> str:
    if light.kind == "point":
        return f"light point at {_v(light.position)}"
    if light.kind == "directional":
        return f"light directional, coming from {_v(light.direction)} (dir points at the light)"
    return (f"light spot at {_v(light.position)} along {_v(light.direction)}, "
            f"cutoff {light.cutoff:g} deg")


def _model(model: Model, folder: Path) -> str:
    from meshgen.scenes import Material

    parts = [f"model {model.file}"]
    if model.mesh is not None:
        mesh = model.mesh
        parts.append(f"({mesh.vertex_count:,} vertices, {mesh.triangle_count:,} triangles)")
    elif model.path is not None and not model.path.is_file():
        parts.append("(missing)")
    if model.generator:
        parts.append(f"[generator {' '.join(model.generator)}]")
    if model.texture is not None:
        shown = (model.texture.relative_to(folder) if model.texture.is_relative_to(folder)
                 else model.texture)
        parts.append(f"texture {shown}")
    default = Material()
    for key in ("diffuse", "ambient", "specular", "emissive"):
        value = getattr(model.material, key)
        if value != getattr(default, key):
            parts.append(f"{key} {_v(value)}")
    if model.material.shininess != default.shininess:
        parts.append(f"shininess {model.material.shininess:g}")
    return " ".join(parts)


def tree_lines(scene: Scene, show_all: bool = False) -> list[str]:
    """The scene's tree as text lines, root first."""
    folder = scene.path.parent.resolve() if scene.path else Path.cwd()
    lines: list[str] = [scene.root.name]

    def visit(node: Node, prefix: str) -> None:
        items = ([_light(light) for light in node.lights]
                 + [_transform(tr) for tr in node.transforms]
                 + [_model(m, folder) for m in node.models])
        children = list(node.children)
        hidden = 0
        if not show_all and len(children) > SHOWN_CHILDREN:
            hidden = len(children) - SHOWN_CHILDREN
            children = children[:SHOWN_CHILDREN]
        entries = len(items) + len(children) + (1 if hidden else 0)
        for index, text in enumerate(items, start=1):
            lines.append(prefix + ("└─ " if index == entries else "├─ ") + text)
        for index, child in enumerate(children, start=len(items) + 1):
            last = index == entries
            lines.append(prefix + ("└─ " if last else "├─ ") + child.name)
            visit(child, prefix + ("   " if last else "│  "))
        if hidden:
            lines.append(prefix + f"└─ ... {hidden} more groups (--all shows them)")

    visit(scene.root, "")
    return lines


def loop_summary(periods: list[float]) -> str:
    """How the scene's animations loop, from their periods."""
    if not periods:
        return "static (no animations)"
    longest = max(periods)
    shown = ", ".join(f"{p:g}" for p in periods)
    if all(math.isclose(longest / p, round(longest / p), rel_tol=1e-9) for p in periods):
        return f"periods {shown} s: every period divides {longest:g} s, the scene loops exactly"
    return (f"periods {shown} s: not all divide the longest ({longest:g} s), so the whole "
            "scene never repeats exactly")


def run_info(args: argparse.Namespace) -> int:
    """Print a scene's tree."""
    scene = load_scene(Path(args.scene), args, load=args.load)
    dialect = {"scene": "2020/21 <scene>", "world": "2021/22 <world>"}[scene.dialect]
    models = scene.models()
    files = {m.path for _, m in models}
    print(f"{args.scene}: {dialect}")
    if scene.camera is not None:
        c = scene.camera
        print(f"  camera     at {_v(c.position)} looking at {_v(c.look_at)}, up {_v(c.up)}, "
              f"fov {c.fov:g}, near {c.near:g}, far {c.far:g}")
    print(f"  groups     {len(scene.nodes()) - 1}")
    print(f"  models     {len(models)} using {plural(len(files), 'file')}")
    print(f"  lights     {len(scene.lights())}")
    print(f"  animations {len(scene.animations())}: {loop_summary(scene.periods())}")
    print()
    for line in tree_lines(scene, args.all):
        print(line)
    return 0


def run_demos(args: argparse.Namespace) -> int:
    """List the demo scenes."""
    from meshgen.scenes import demos

    if args.path:
        print(demos.path(args.path))
        return 0
    for name in demos.names():
        print(f"{name:<14} {demos.path(name)}")
        print(f"{'':<14} {demos.DEMOS[name]}")
    return 0


# -- build -----------------------------------------------------------------------------
def run_build(args: argparse.Namespace) -> int:
    """Write the scene's models (and copy the scene and its textures) into DIR."""
    from meshgen.pipeline.build import build_scene

    scene = load_scene(Path(args.scene), args)
    built = build_scene(scene, args.scene, args.output,
                        progress=lambda path: print(f"wrote {path}"))
    made = f" ({built.generated} generated)" if built.generated else ""
    already = f", {built.kept} already there" if built.kept else ""
    print(f"{built.folder}: {plural(len(built.written), 'model file')} written{made}{already}, "
          f"{plural(built.textures, 'texture')} copied, scene {built.scene_file.name}")
    return 0
