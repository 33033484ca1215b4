"""`meshgen info FILE...`: counts, bounds, area and volume of mesh files."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from meshgen.errors import ParameterError
from meshgen.mesh import Mesh
from meshgen.words import printable


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `info` command."""
    p = sub.add_parser("info", help="print counts, bounds, area and volume of meshes",
                       description="Print vertex and triangle counts, bounds, area and "
                       "signed volume of each mesh file.")
    p.add_argument("files", nargs="+", metavar="FILE")
    p.add_argument("--json", action="store_true", help="print JSON instead of text")
    p.set_defaults(func=run)


def mesh_info(mesh: Mesh) -> dict:
    """The numbers `info` prints, as a JSON-ready dict."""
    low, high = mesh.bounds()
    welded = mesh.welded()
    return {
        "vertices": mesh.vertex_count,
        "welded_vertices": int(len(welded.positions)),
        "triangles": mesh.triangle_count,
        "normals": mesh.normals is not None,
        "uvs": mesh.uvs is not None,
        "bounds": {"min": low.tolist(), "max": high.tolist()},
        "size": (high - low).tolist(),
        "area": mesh.area(),
        # a volume only means something for a closed surface (validate shows "—" too)
        "volume": mesh.signed_volume() if _closed(welded) else None,
    }


def _closed(welded: Mesh) -> bool:
    from meshgen.topology import closed
    return bool(closed(welded.triangles))


def run(args: argparse.Namespace) -> int:
    """Read each file and print its numbers."""
    from meshgen import exporters
    results = {}
    for name in args.files:
        if Path(name).suffix.lower() == ".xml":
            raise ParameterError(f"{name} is a scene: `meshgen scene info {name}` shows its tree "
                                 "(--load for each model's counts)")
        results[name] = mesh_info(exporters.read_mesh(Path(name)))
    if args.json:
        print(json.dumps(results, indent=2))
        return 0
    for name, info in results.items():
        low, high = info["bounds"]["min"], info["bounds"]["max"]
        attrs = [a for a in ("normals", "uvs") if info[a]]
        print(printable(str(name)))
        print(f"  vertices   {info['vertices']:>10,}  ({info['welded_vertices']:,} distinct "
              "positions)")
        print(f"  triangles  {info['triangles']:>10,}")
        print(f"  attributes positions{''.join(', ' + a for a in attrs)}")
        print(f"  bounds     min ({', '.join(f'{v:.6g}' for v in low)})")
        print(f"             max ({', '.join(f'{v:.6g}' for v in high)})")
        print(f"  area       {info['area']:.6g}")
        volume = "— (open surface)" if info["volume"] is None else f"{info['volume']:.6g}"
        print(f"  volume     {volume}")
    return 0
