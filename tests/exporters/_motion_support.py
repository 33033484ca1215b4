"""What the importer checks share: a scene with every kind of motion, meshgen's own world-space
vertices of its bodies, and the check that an importer's bodies are those, within a tolerance.

Importers name and split bodies their own way (Blender merges a glTF node's primitives into
one object, three.js makes a mesh per primitive, USD instances come in as collection
instances), so bodies are matched by shape and place: each importer body to the meshgen body
with the same vertex count whose vertices' mean stays nearest to its own over all the times
at once (an assignment, each body used once); the error is the worst vertex of the matches.
"""

from __future__ import annotations

import numpy as np
from meshgen.scenes import CatmullRomPath, Model, Node, Rotate, Scale, Scene, Spin, Translate
from meshgen.scenes.keys import AlignedFrames, world_matrices
from scipy.optimize import linear_sum_assignment

from meshgen.shapes import box, cone, sphere

#: Times inside the clips, none of them a key time of either scene (keys fall on simple
#: fractions of the periods: these are not).
MOTION_TIMES = (0.377, 1.234, 2.718, 4.321, 7.49)
SOLAR_TIMES = (1.234, 17.77, 60.5, 133.3, 201.9)

LOOP = np.array([[0.0, 0.0, 0.0], [3.0, 1.0, 0.0], [4.0, 0.0, 2.5], [1.0, -1.0, 3.5],
                 [-1.5, 0.5, 1.0]])


def motion_scene() -> Scene:
    """Every motion the exporters key, under and around static transforms.

    A body spinning about a tilted axis with a child placed, turned and squashed under it;
    the issue's group on a 5-point Catmull-Rom loop (8 s) that also spins (3 s, axis
    (1, 1, 0)) under a scale 2 and a translation (1, 0, 0); an aligned path after a
    rotation, with a translation after it and a spinning child scaled inside.
    """
    ball, cube, spike = sphere(0.4, 16, 8), box(0.5), cone(0.3, 0.8, 12, 2)
    spinner = Node("spinner", [Translate((0.0, 2.0, 0.0)), Spin(3.0, (1.0, 1.0, 0.0))],
                   models=[Model("cube.3d", mesh=cube)], children=[
                       Node("satellite", [Translate((0.0, 1.5, 0.0)), Rotate(30.0, (0, 0, 1)),
                                          Scale((0.5, 1.0, 0.7))],
                            models=[Model("ball.3d", mesh=ball)])])
    walker = Node("walker", [CatmullRomPath(LOOP, 8.0), Spin(3.0, (1.0, 1.0, 0.0))],
                  models=[Model("cube.3d", mesh=cube)])
    flyer = Node("flyer", [Rotate(20.0, (1.0, 0.0, 0.0)),
                           CatmullRomPath(LOOP * 0.7, 5.0, align=True),
                           Translate((0.3, 0.0, 0.0))],
                 models=[Model("spike.3d", mesh=spike)], children=[
                     Node("rider", [Translate((0.0, 0.6, 0.0)), Scale((0.5, 0.5, 0.5)),
                                    Spin(1.7, (0.0, 0.0, 1.0))],
                          models=[Model("ball.3d", mesh=ball)])])
    outer = Node("outer", [Translate((1.0, 0.0, 0.0)), Scale((2.0, 2.0, 2.0))],
                 children=[spinner, walker, flyer])
    return Scene(root=Node("scene", children=[outer]))


def meshgen_bodies(scene: Scene, t: float, frames: AlignedFrames, per: str = "model") -> (
    list[np.ndarray]
):
    """World-space vertices at t of every model (per="model") or every node's models
    together, in order (per="node"), by meshgen's evaluation (meshgen.scenes.keys)."""
    bodies = []
    for node, matrix in zip(scene.nodes(), world_matrices(scene, t, frames)):
        placed = [m.mesh.positions.astype(np.float64) @ matrix[:3, :3].T + matrix[:3, 3]
                  for m in node.models]
        if per == "node" and placed:
            bodies.append(np.concatenate(placed))
        else:
            bodies.extend(placed)
    return bodies


def body_error(scene: Scene, times: tuple[float, ...], seen: list[list[np.ndarray]],
               per: str = "model") -> float:
    """The largest distance of any importer vertex from meshgen's, bodies matched as the
    module says; `seen[k]` holds the importer's bodies at times[k] (in one order for all)."""
    frames = AlignedFrames()
    ours = [meshgen_bodies(scene, t, frames, per) for t in times]
    count = len(ours[0])
    assert len(seen[0]) == count, f"the importer shows {len(seen[0])} bodies, meshgen {count}"
    worst = 0.0
    for size in {len(body) for body in ours[0]}:
        mine = [i for i in range(count) if len(ours[0][i]) == size]
        theirs = [j for j in range(count) if len(seen[0][j]) == size]
        assert len(mine) == len(theirs), f"{size}-vertex bodies: {len(theirs)}, not {len(mine)}"
        # (bodies, times, 3) mean positions; cost: their largest distance over the times
        a = np.array([[ours[k][i].mean(axis=0) for k in range(len(times))] for i in mine])
        b = np.array([[np.asarray(seen[k][j]).mean(axis=0) for k in range(len(times))]
                      for j in theirs])
        cost = np.linalg.norm(a[:, None] - b[None, :], axis=-1).max(axis=-1)
        rows, cols = linear_sum_assignment(cost)
        for r, c in zip(rows, cols):
            i, j = mine[r], theirs[c]
            worst = max(worst, max(float(np.abs(ours[k][i] - np.asarray(seen[k][j])).max())
                                   for k in range(len(times))))
    return worst


def z_up_to_y_up(points: object) -> np.ndarray:
    """Blender's world (Z up) back to glTF's and meshgen's (Y up): (x, y, z) -> (x, z, -y)."""
    p = np.asarray(points, dtype=np.float64)
    return np.stack([p[:, 0], p[:, 2], -p[:, 1]], axis=1)
