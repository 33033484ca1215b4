"""Findings drawn where they are: each finding's elements as plain drawable primitives.

`mesh_highlights` turns the findings of one mesh into one `Highlight` each (in mesh
coordinates), for the report's pictures and for its interactive view alike:

- boundary loops as closed polylines (`loops`), drawn thick;
- non-manifold and inconsistently wound edges, seams as segments (`segments`);
- non-manifold, unreferenced and non-finite-attribute vertices, degenerate triangles'
  centres as points (`points`);
- inconsistently wound (the flipped side), inward-facing, degenerate, duplicate,
  double-sided and texture-flipped triangles as tinted triangles (`triangles`);
- normals that disagree or deviate as short segments from their vertex (`normals`).

The elements are all those the analysis has, not only the first ones a finding lists,
up to `MAX_DRAWN` per finding. Each highlight has a colour of its own (`COLORS`), the
bounding box of its elements and a `View` aimed at them: from outside the mesh, on a
side from which straight lines to the elements cross no other triangle (the Moller-
Trumbore test of `meshgen.geometry.ray_hits`); notes (information findings) get an
untested view. `placed` moves highlights to where a scene
puts the mesh and aims their views again among the scene's triangles.

Everything is NumPy arrays and dataclasses; `to_dict` gives JSON-safe lists.
"""

from __future__ import annotations

import colorsys
import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from meshgen.scenes.model import Camera
from meshgen.validation.analysis import MeshAnalysis, finite_rows
from meshgen.validation.checks import Options, normal_classes, seam_edges, uv_classes
from meshgen.validation.findings import Finding, Severity

from meshgen import geometry
from meshgen.topology import components

#: at most this many elements of one finding are drawn (the count says how many there are)
MAX_DRAWN = 20_000
#: at most this many elements are tested for being in sight when a view is aimed
SIGHT_SAMPLES = 16
#: beyond this many triangles, every k-th one stands for the rest in sight tests (of the
#: whole mesh, and of the corridor between the elements and an eye)
OCCLUDER_LIMIT = 100_000
CORRIDOR_LIMIT = 20_000
#: vertical field of view of a close-up, degrees
CLOSE_UP_FOV = 40.0
#: a close-up shows at least this fraction of the mesh's diagonal around the elements
CONTEXT = 0.12
#: length of a drawn normal, as a fraction of the mesh's diagonal
NORMAL_LENGTH = 0.06
#: line width in pixels: boundary loops thick, the other lines thinner
THICK, THIN = 4.0, 2.0

# Colours: one hue per drawable code (full value, 90 % saturation), the codes that often
# come together far apart on the hue circle; none is grey like a shaded surface or a
# wireframe.
_HUES = {
    "BOUNDARY_EDGES": 0.86, "INCONSISTENT_WINDING": 0.50, "NORMALS_DISAGREE": 0.28,
    "NON_MANIFOLD_EDGES": 0.15, "DUPLICATE_TRIANGLES": 0.62, "NON_MANIFOLD_VERTICES": 0.07,
    "INWARD_FACING": 0.75, "UV_WINDING_FLIPPED": 0.0, "DEGENERATE_TRIANGLES": 0.95,
    "NORMALS_DEVIATE": 0.38, "DOUBLE_SIDED_TRIANGLES": 0.56, "NORMALS_NOT_UNIT": 0.21,
    "UNREFERENCED_VERTICES": 0.68, "SEAMS": 0.44, "UVS_OUT_OF_RANGE": 0.11,
    "NON_FINITE_NORMALS": 0.80, "NON_FINITE_UVS": 0.03,
}


def _hex(rgb: Sequence[float]) -> str:
    return "#" + "".join(f"{round(c * 255):02x}" for c in rgb)


#: code -> "#rrggbb" (sRGB) of its highlight
COLORS: dict[str, str] = {
    code: _hex(colorsys.hsv_to_rgb(hue, 0.9, 1.0)) for code, hue in _HUES.items()
}


@dataclass(frozen=True)
class View:
    """A look-at perspective camera: eye, target, up, vertical fov (degrees), near, far."""

    eye: tuple[float, float, float]
    target: tuple[float, float, float]
    up: tuple[float, float, float]
    fov: float
    near: float
    far: float

    def camera(self) -> Camera:
        """The view as a scene Camera (what the preview renderer takes)."""
        return Camera(position=self.eye, look_at=self.target, up=self.up, fov=self.fov,
                      near=self.near, far=self.far)

    @classmethod
    def of(cls, camera: Camera) -> View:
        """A scene Camera as a View."""
        return cls(eye=tuple(camera.position), target=tuple(camera.look_at),
                   up=tuple(camera.up), fov=float(camera.fov), near=float(camera.near),
                   far=float(camera.far))

    def to_dict(self) -> dict:
        """JSON-safe values."""
        return {"eye": list(self.eye), "target": list(self.target), "up": list(self.up),
                "fov": self.fov, "near": self.near, "far": self.far}


def _empty(*shape: int) -> np.ndarray:
    return np.zeros((0, *shape), dtype=np.float64)


@dataclass
class Highlight:
    """One finding's elements, drawable: the arrays are float64 positions.

    loops: closed polylines (k, 3) (the last point joins the first); segments (S, 2, 3);
    points (P, 3); triangles (T, 3, 3) tinted; normals (N, 2, 3) from a vertex along its
    normal. drawn: how many of the finding's `count` elements are in the arrays.
    bounds: (2, 3) box of the drawn elements (None if none has a finite position);
    view: a camera aimed at them; directions: the candidate view directions tried first
    (outward normals near the elements).
    """

    code: str
    severity: Severity
    count: int
    color: str
    loops: list[np.ndarray] = field(default_factory=list)
    segments: np.ndarray = field(default_factory=lambda: _empty(2, 3))
    points: np.ndarray = field(default_factory=lambda: _empty(3))
    triangles: np.ndarray = field(default_factory=lambda: _empty(3, 3))
    normals: np.ndarray = field(default_factory=lambda: _empty(2, 3))
    drawn: int = 0
    width: float = THIN
    bounds: np.ndarray | None = None
    view: View | None = None
    directions: np.ndarray = field(default_factory=lambda: _empty(3))

    @property
    def label(self) -> str:
        """What a legend says: the code and the count."""
        return f"{self.code} {self.count:,}"

    def positions(self) -> np.ndarray:
        """(K, 3) every drawn position (for bounds and sight tests)."""
        parts = [*self.loops, self.segments.reshape(-1, 3), self.points,
                 self.triangles.reshape(-1, 3), self.normals[:, 0]]
        return np.concatenate([p for p in parts if len(p)] or [_empty(3)])

    def sight_points(self) -> np.ndarray:
        """(<= SIGHT_SAMPLES, 3) element positions spread over the drawn ones."""
        parts = [*self.loops, self.segments.mean(axis=1), self.points,
                 self.triangles.mean(axis=1), self.normals[:, 0]]
        every = np.concatenate([p for p in parts if len(p)] or [_empty(3)])
        every = every[np.isfinite(every).all(axis=1)]
        if len(every) > SIGHT_SAMPLES:
            every = every[np.linspace(0, len(every) - 1, SIGHT_SAMPLES).round().astype(int)]
        return every

    def moved(self, matrix: np.ndarray) -> Highlight:
        """The highlight with its positions through a 4x4 (view left for `placed` to aim)."""
        m = np.asarray(matrix, dtype=np.float64)

        def move(points: np.ndarray) -> np.ndarray:
            shape = points.shape
            flat = points.reshape(-1, 3)
            return (flat @ m[:3, :3].T + m[:3, 3]).reshape(shape)

        normals = self.normals
        if len(normals):
            # the drawn length stays a fixed fraction, the direction follows the normal matrix
            length = np.linalg.norm(normals[:, 1] - normals[:, 0], axis=1, keepdims=True)
            scale = np.cbrt(abs(np.linalg.det(m[:3, :3]))) or 1.0
            turned = geometry.transform_normals(normals[:, 1] - normals[:, 0], m[:3, :3])
            base = move(normals[:, 0])
            normals = np.stack([base, base + turned * length * scale], axis=1)
        directions = (geometry.transform_normals(self.directions, m[:3, :3])
                      if len(self.directions) else self.directions)
        moved = dataclasses.replace(
            self, loops=[move(p) for p in self.loops], segments=move(self.segments),
            points=move(self.points), triangles=move(self.triangles), normals=normals,
            directions=directions, view=None,
        )
        moved.bounds = geometry.bounds(moved.positions())
        return moved

    def to_dict(self) -> dict:
        """JSON-safe values (positions rounded to 6 significant digits)."""
        def plain(a: np.ndarray) -> list:
            return np.asarray(a, dtype=np.float64).round(6).tolist()

        return {
            "code": self.code, "severity": self.severity.label, "count": self.count,
            "drawn": self.drawn, "color": self.color, "width": self.width,
            "loops": [plain(p) for p in self.loops], "segments": plain(self.segments),
            "points": plain(self.points), "triangles": plain(self.triangles),
            "normals": plain(self.normals),
            "bounds": None if self.bounds is None else plain(self.bounds),
            "view": None if self.view is None else self.view.to_dict(),
        }


# -- the elements of each finding ------------------------------------------------------------
def _capped(indices: np.ndarray) -> np.ndarray:
    return np.asarray(indices, dtype=np.int64)[:MAX_DRAWN]


def _unit_rows(vectors: np.ndarray) -> np.ndarray:
    v = np.asarray(vectors, dtype=np.float64)
    length = np.linalg.norm(v, axis=-1, keepdims=True)
    ok = np.isfinite(length) & (length > 0)
    return np.divide(v, length, out=np.zeros_like(v), where=ok)


class _Elements:
    """Finds every element of each code on one analysed mesh."""

    def __init__(self, analysis: MeshAnalysis, options: Options) -> None:
        self.a = analysis
        self.options = options
        self.pos = analysis.mesh.positions.astype(np.float64)
        self.tri = analysis.mesh.triangles.astype(np.int64)
        self.normal_length = NORMAL_LENGTH * (analysis.diagonal or 1.0)

    # directions that see the elements from outside: mean vertex normal, mean face normal
    # both ways (a flipped face points in), oriented as the triangles' majority
    def _directions(self, vertices: np.ndarray = (), triangles: np.ndarray = (),
                    flipped: bool = False) -> np.ndarray:
        found = []
        normals = self.a.mesh.normals
        if normals is not None and len(vertices):
            found.append(_unit_rows(normals[np.asarray(vertices)]).sum(axis=0))
        if len(triangles):
            faces = _unit_rows(self.a.face_normals[:, np.asarray(triangles)].T).sum(axis=0)
            found += [-faces, faces] if flipped else [faces, -faces]
        rows = _unit_rows(np.array(found)) if found else _empty(3)
        return rows[np.linalg.norm(rows, axis=1) > 0.5] if len(rows) else rows

    def _tinted(self, triangles: np.ndarray, flipped: bool = False) -> dict:
        kept = _capped(triangles)
        return {"triangles": self.pos[self.tri[kept]], "drawn": len(kept),
                "directions": self._directions(self.tri[kept].reshape(-1), kept, flipped)}

    def _points(self, vertices: np.ndarray) -> dict:
        kept = _capped(vertices)
        return {"points": self.pos[kept], "drawn": len(kept),
                "directions": self._directions(kept)}

    def _edges(self, pairs: np.ndarray, triangles: np.ndarray) -> dict:
        pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)[:MAX_DRAWN]
        return {"segments": self.pos[pairs], "drawn": len(pairs),
                "directions": self._directions(pairs.reshape(-1), triangles[:MAX_DRAWN])}

    def _normals(self, vertices: np.ndarray) -> dict:
        kept = _capped(vertices)
        base = self.pos[kept]
        tip = base + _unit_rows(self.a.mesh.normals[kept]) * self.normal_length
        return {"normals": np.stack([base, tip], axis=1), "drawn": len(kept),
                "directions": self._directions(kept)}

    def boundary(self) -> dict:
        topo = self.a.topology
        halves = topo.boundary_halves[:MAX_DRAWN]
        loops = _chain(topo.src[halves], topo.dst[halves])
        welded = self.a.welded.positions.astype(np.float64)
        triangles = self.a.render_triangle(halves)
        return {"loops": [welded[loop] for loop in loops], "drawn": len(halves),
                "width": THICK,
                "directions": self._directions(self.a.render_corner(halves), triangles)}

    def non_manifold_edges(self) -> dict:
        halves = self.a.topology.non_manifold_halves
        return self._edges(self.a.render_edges(halves[:MAX_DRAWN]),
                           self.a.render_triangle(halves[:MAX_DRAWN]))

    def non_manifold_vertices(self) -> dict:
        topo = self.a.topology
        corners = topo.corner_of_vertex(topo.non_manifold_vertices[:MAX_DRAWN])
        return self._points(self.a.render_corner(corners))

    def inconsistent(self) -> dict:
        halves = self.a.topology.inconsistent_halves
        found = self._tinted(flipped_triangles(self.a), flipped=True)
        found["segments"] = self.pos[self.a.render_edges(halves[:MAX_DRAWN])]
        found["drawn"] = min(len(halves), MAX_DRAWN)
        return found

    def inward(self) -> dict:
        table = self.a.components
        inward = np.flatnonzero(table["oriented"] & (table["volume"] < 0))
        labels = self.a.topology.component_of_triangle
        triangles = self.a.topology_triangles[np.isin(labels, inward)]
        found = self._tinted(triangles, flipped=True)
        found["drawn"] = len(inward)  # the finding counts shells
        return found

    def degenerate(self) -> dict:
        triangles = _capped(np.flatnonzero(self.a.degenerate))
        found = self._tinted(triangles)
        found["points"] = found["triangles"].mean(axis=1)  # a zero-area tint shows nothing
        return found

    def normals(self, which: str) -> dict:
        return self._normals(normal_classes(self.a, self.options)[which])

    def seams(self) -> dict:
        edges = seam_edges(self.a)
        pairs = np.stack(edges[:2], axis=1) if edges is not None else np.zeros((0, 2), int)
        return self._edges(pairs, np.zeros(0, dtype=np.int64))

    def vertices_of(self, code: str) -> dict:
        if code == "UNREFERENCED_VERTICES":
            return self._points(np.flatnonzero(self.a.render_use == 0))
        if code == "UVS_OUT_OF_RANGE":
            return self._points(uv_classes(self.a)["outside"])
        if code == "NORMALS_NOT_UNIT":
            return self._points(normal_classes(self.a, self.options)["not_unit"])
        array = self.a.mesh.normals if code == "NON_FINITE_NORMALS" else self.a.mesh.uvs
        bad = ~finite_rows(array) & self.a.finite_positions
        return self._points(np.flatnonzero(bad))

    def of(self, code: str) -> dict | None:
        """The drawable elements of `code`, or None for a finding about the whole mesh."""
        a = self.a
        makers = {
            "BOUNDARY_EDGES": self.boundary,
            "NON_MANIFOLD_EDGES": self.non_manifold_edges,
            "NON_MANIFOLD_VERTICES": self.non_manifold_vertices,
            "INCONSISTENT_WINDING": self.inconsistent,
            "INWARD_FACING": self.inward,
            "DEGENERATE_TRIANGLES": self.degenerate,
            "DUPLICATE_TRIANGLES": lambda: self._tinted(a.duplicate_triangles),
            "DOUBLE_SIDED_TRIANGLES": lambda: self._tinted(a.double_sided_triangles),
            "UV_WINDING_FLIPPED": lambda: self._tinted(uv_classes(a)["minority"]),
            "NORMALS_DISAGREE": lambda: self.normals("disagree"),
            "NORMALS_DEVIATE": lambda: self.normals("deviate"),
            "SEAMS": self.seams,
        }
        if code in makers:
            return makers[code]()
        if code in ("UNREFERENCED_VERTICES", "UVS_OUT_OF_RANGE", "NORMALS_NOT_UNIT",
                    "NON_FINITE_NORMALS", "NON_FINITE_UVS"):
            return self.vertices_of(code)
        return None


def _chain(src: np.ndarray, dst: np.ndarray) -> list[np.ndarray]:
    """Boundary half-edges (src -> dst welded vertices) joined into polylines of vertices.

    Each loop is followed from an unused edge to the edge leaving its end until it closes
    (or, where several boundaries meet at a vertex, until no unused edge leaves it).
    """
    leaving: dict[int, list[int]] = {}
    for i, s in enumerate(src.tolist()):
        leaving.setdefault(s, []).append(i)
    used = np.zeros(len(src), dtype=bool)
    loops = []
    for start in range(len(src)):
        if used[start]:
            continue
        loop = [int(src[start])]
        edge = start
        while True:
            used[edge] = True
            end = int(dst[edge])
            nxt = next((e for e in leaving.get(end, ()) if not used[e]), None)
            if end == loop[0] or nxt is None:
                if end != loop[0]:
                    loop.append(end)  # an open chain ends at its last vertex
                break
            loop.append(end)
            edge = nxt
        loops.append(np.array(loop, dtype=np.int64))
    return loops


def flipped_triangles(analysis: MeshAnalysis) -> np.ndarray:
    """Mesh triangles wound against the majority of their shell (the flipped side).

    Triangles joined across two-triangle edges are given a side each: the same as a
    neighbour that runs the shared edge the other way, the opposite of one that runs it
    the same way (connected components of the graph of (triangle, side) pairs). In each
    shell the smaller side is the flipped one. Where no consistent choice exists (a
    Moebius band) the triangles on inconsistent edges stand for it.
    """
    topo = analysis.topology
    halves = topo.inconsistent_halves
    if len(halves) == 0:
        return np.zeros(0, dtype=np.int64)
    faces = topo.face_count
    h = np.arange(topo.half_edge_count, dtype=np.int64)
    partner = topo.partner
    two = (np.take(topo.edge_count, topo.edge_of_half) == 2) & (h < partner)
    first, second = h[two] // 3, partner[two] // 3
    same = topo.src[h[two]] == topo.src[partner[two]]  # both run the edge the same way
    flip = np.where(same, faces, 0)
    pairs = np.concatenate([
        np.stack([first, second + flip], axis=1),
        np.stack([first + faces, second + faces - flip], axis=1),
    ])
    _, labels = components(2 * faces, pairs)
    side_a, side_b = labels[:faces], labels[faces:]
    orientable = side_a != side_b
    flagged = np.unique(np.concatenate([halves // 3, partner[halves] // 3]))
    if not orientable[flagged].all():
        return analysis.topology_triangles[flagged]
    # one class per (shell): the lower of the two labels; a triangle is on "its" side when
    # its label is that lower one
    shell = np.minimum(side_a, side_b)
    on_low = side_a < side_b
    low_count = np.bincount(shell, weights=on_low, minlength=2 * faces)
    all_count = np.bincount(shell, minlength=2 * faces)
    low_is_minority = low_count < all_count - low_count
    minority = np.where(low_is_minority[shell], on_low, ~on_low)
    # a tie leaves both sides: show the triangles on inconsistent edges instead
    tie = (2 * low_count == all_count)[shell]
    chosen = (minority & ~tie) | (tie & np.isin(np.arange(faces), flagged))
    return analysis.topology_triangles[np.flatnonzero(chosen)]


# -- aiming -----------------------------------------------------------------------------------
class Occluders:
    """Triangles that can hide elements from a camera, as (M, 3) float64 corner rows.

    Each sight test looks only at the triangles near its line (`near`): a triangle whose
    centre is further from the line than its own size plus the corridor's width cannot
    cross it.
    """

    def __init__(self, positions: np.ndarray, triangles: np.ndarray) -> None:
        tri = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
        if len(tri) > OCCLUDER_LIMIT:
            tri = tri[:: math.ceil(len(tri) / OCCLUDER_LIMIT)]
        pos = np.asarray(positions, dtype=np.float64)
        finite = np.isfinite(pos[tri]).all(axis=(1, 2))
        corners = pos[tri[finite]]
        self.a, self.b, self.c = corners[:, 0], corners[:, 1], corners[:, 2]
        self.centres = corners.mean(axis=1)
        self.sizes = np.linalg.norm(corners - self.centres[:, None], axis=2).max(axis=1) \
            if len(corners) else np.zeros(0)
        box = geometry.bounds(corners.reshape(-1, 3)) if len(corners) else None
        self.centre = np.zeros(3) if box is None else box.mean(axis=0)
        self.diagonal = geometry.diagonal(box) or 1.0

    @classmethod
    def joined(cls, parts: Sequence[tuple[np.ndarray, np.ndarray]]) -> Occluders:
        """Occluders of several (positions, triangles) pieces (a scene's placed meshes)."""
        positions, triangles, offset = [], [], 0
        for pos, tri in parts:
            positions.append(np.asarray(pos, dtype=np.float64).reshape(-1, 3))
            triangles.append(np.asarray(tri, dtype=np.int64).reshape(-1, 3) + offset)
            offset += len(positions[-1])
        if not positions:
            return cls(_empty(3), np.zeros((0, 3), dtype=np.int64))
        return cls(np.concatenate(positions), np.concatenate(triangles))

    def near(self, start: np.ndarray, direction: np.ndarray, length: float,
             width: float) -> np.ndarray:
        """Triangles that may come within `width` of the segment start + t direction,
        0 <= t <= length (direction a unit vector; length may be inf)."""
        rel = self.centres - start
        along = np.clip(rel @ direction, 0.0, length)
        off = np.linalg.norm(rel - along[:, None] * direction, axis=1)
        return np.flatnonzero(off <= width + self.sizes)

    def hits(self, origins: np.ndarray, directions: np.ndarray, t_min: np.ndarray | float,
             t_max: np.ndarray | float = np.inf, among: np.ndarray | None = None) -> np.ndarray:
        """(R,) triangles (of `among`, default all) each ray crosses between t_min and t_max."""
        a, b, c = (self.a, self.b, self.c) if among is None else (
            self.a[among], self.b[among], self.c[among])
        return geometry.ray_hits(origins, directions, a, b, c, t_min, t_max)


def _candidates(preferred: np.ndarray, radial: np.ndarray) -> list[np.ndarray]:
    found = [d for d in preferred]
    if np.linalg.norm(radial) > 0:
        found.append(radial / np.linalg.norm(radial))
    for x in (1, -1):
        for y in (1, -1):
            for z in (1, -1):
                found.append(np.array([x, y, z]) / math.sqrt(3))
    for axis in range(3):
        for sign in (1, -1):
            d = np.zeros(3)
            d[axis] = sign
            found.append(d)
    return found


def _up(direction: np.ndarray) -> tuple[float, float, float]:
    if abs(direction[1]) < 0.9:
        return (0.0, 1.0, 0.0)
    return (0.0, 0.0, -1.0) if direction[1] > 0 else (0.0, 0.0, 1.0)


def _seen(occluders: Occluders, target: np.ndarray, direction: np.ndarray, distance: float,
          samples: np.ndarray, slack: float) -> float:
    """The fraction of samples that see the eye at target + distance * direction; -1 when
    the eye is inside a closed surface (an odd number of triangles behind it)."""
    eye = target + direction * distance
    behind = occluders.near(eye, direction, np.inf, slack)
    if len(behind) and occluders.hits(eye, direction, 0.0, among=behind)[0] % 2:
        return -1.0
    spread = float(np.linalg.norm(samples - target, axis=1).max()) + slack
    corridor = occluders.near(target, direction, distance, spread)
    if len(corridor) > CORRIDOR_LIMIT:
        corridor = corridor[:: math.ceil(len(corridor) / CORRIDOR_LIMIT)]
    if len(corridor) == 0:
        return 1.0
    towards = eye - samples
    length = np.linalg.norm(towards, axis=1)
    hits = occluders.hits(samples, towards, slack / np.maximum(length, 1e-30), 1.0,
                          among=corridor)
    return float(np.mean(hits == 0))


def aim(highlight: Highlight, occluders: Occluders, fov: float = CLOSE_UP_FOV,
        sight: bool = True) -> View | None:
    """A view that frames the highlight's elements from outside, where they can be seen.

    The view looks at the centre of the elements' box from far enough to see the box
    and some surface around it (`CONTEXT`). Directions are tried in order (the outward
    normals near the elements, from the middle of the triangles outwards, the eight
    diagonals, the six axes); each is scored by how many element samples can see the
    eye with no triangle in between, an eye inside a closed surface (an odd number of
    crossings behind it) scoring nothing; the first best one wins. Without `sight` the
    first direction is taken untested (for notes, which get no close-up).
    """
    box = highlight.bounds
    samples = highlight.sight_points()
    if box is None or len(samples) == 0:
        return None
    target = box.mean(axis=0)
    diagonal = occluders.diagonal
    radius = max(geometry.diagonal(box) / 2.0, CONTEXT * diagonal, 1e-9)
    half = math.radians(fov) / 2.0
    distance = radius / math.sin(half) * 1.1
    slack = 1e-4 * diagonal
    candidates = _candidates(highlight.directions, target - occluders.centre)
    best: tuple[float, np.ndarray, float] = (-1.0, candidates[0], distance)
    for direction in candidates if sight else ():
        for scale in (1.0, 2.5):
            seen = _seen(occluders, target, direction, distance * scale, samples, slack)
            if seen > best[0]:
                best = (seen, direction, distance * scale)
            if seen == 1.0:
                break
        if best[0] == 1.0:
            break
    _, direction, distance = best
    eye = target + direction * distance
    reach = float(np.linalg.norm(eye - occluders.centre)) + diagonal
    return View(
        eye=tuple(float(x) for x in eye), target=tuple(float(x) for x in target),
        up=_up(direction), fov=float(fov), near=distance * 0.02, far=max(reach, distance * 2),
    )


# -- the public calls -------------------------------------------------------------------------
def mesh_highlights(analysis: MeshAnalysis, findings: Sequence[Finding],
                    options: Options | None = None) -> list[Highlight]:
    """One Highlight per finding with drawable elements, in the findings' order.

    Findings about the whole mesh (no normals, several components, ...) have none.
    Views are aimed among the mesh's own triangles.
    """
    options = options or Options()
    elements = _Elements(analysis, options)
    occluders = Occluders(analysis.mesh.positions, analysis.mesh.triangles)
    found = []
    for finding in findings:
        if finding.code not in COLORS:
            continue
        parts = elements.of(finding.code)
        if parts is None:
            continue
        highlight = Highlight(code=finding.code, severity=finding.severity,
                              count=finding.count, color=COLORS[finding.code], **parts)
        highlight.bounds = geometry.bounds(highlight.positions())
        highlight.view = aim(highlight, occluders, sight=finding.severity <= Severity.WARNING)
        found.append(highlight)
    return found


def highlights(mesh: object, findings: Sequence[Finding], *, options: Options | None = None,
               tolerance: float | None = None) -> list[Highlight]:
    """`mesh_highlights` of a Mesh analysed afresh (at the weld `tolerance`)."""
    return mesh_highlights(MeshAnalysis(mesh, tolerance), findings, options)


def placed(items: Sequence[tuple[list[Highlight], np.ndarray]],
           occluders: Occluders) -> list[Highlight]:
    """Highlights moved by the world matrix each is placed with, joined per code, re-aimed.

    items: (a mesh's highlights, a 4x4) per placement of that mesh in a scene; the
    occluders are the scene's placed triangles. One highlight per code comes back, its
    elements those of every placement.
    """
    by_code: dict[str, list[Highlight]] = {}
    for found, matrix in items:
        for highlight in found:
            by_code.setdefault(highlight.code, []).append(highlight.moved(matrix))
    joined = []
    for parts in by_code.values():
        first = parts[0]
        merged = dataclasses.replace(
            first,
            loops=[loop for p in parts for loop in p.loops],
            segments=np.concatenate([p.segments for p in parts]),
            points=np.concatenate([p.points for p in parts]),
            triangles=np.concatenate([p.triangles for p in parts]),
            normals=np.concatenate([p.normals for p in parts]),
            directions=np.concatenate([p.directions for p in parts[:1]]),
            drawn=sum(p.drawn for p in parts),
        )
        merged.bounds = geometry.bounds(merged.positions())
        merged.view = aim(merged, occluders, sight=merged.severity <= Severity.WARNING)
        joined.append(merged)
    return joined


def close_up_codes(found: Sequence[Highlight]) -> list[Highlight]:
    """The highlights that get a close-up picture: errors and warnings with a view."""
    return [h for h in found if h.view is not None and h.severity <= Severity.WARNING]


__all__ = [
    "COLORS",
    "Highlight",
    "Occluders",
    "View",
    "aim",
    "close_up_codes",
    "flipped_triangles",
    "highlights",
    "mesh_highlights",
    "placed",
]
