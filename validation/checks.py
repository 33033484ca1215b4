"""The checks: each reads a `MeshAnalysis` and returns findings; `run_checks` runs them all."""

from __future__ import annotations

import math
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np
from meshgen.validation.analysis import MeshAnalysis, finite_rows
from meshgen.validation.findings import Finding, Severity, make

from meshgen.errors import ParameterError
from meshgen.words import plural

#: a normal whose length is further than this from 1 is not unit length
UNIT_TOLERANCE = 1e-3
#: texture coordinates this far outside [0, 1] count as outside (float32 rounding)
UV_RANGE_TOLERANCE = 1e-6


@dataclass(frozen=True)
class Options:
    """What a mesh is expected to be and how strict the geometric thresholds are.

    expect: "closed" (boundary edges are errors) or "open" (they are information).
    normal_error_angle: a vertex normal further than this (degrees) from the normal of a
    triangle it belongs to is an error (90: it points to the triangle's back side).
    normal_warning_angle: further than this is a warning. Correct smooth normals of the
    coarsest primitives reach 75.5 degrees (a 3 x 3 torus: arccos(cos 60 * cos 60)), so
    the default sits above that.
    """

    expect: str = "closed"
    normal_error_angle: float = 90.0
    normal_warning_angle: float = 80.0

    def __post_init__(self) -> None:
        if self.expect not in ("closed", "open"):
            raise ParameterError(f"expect must be 'closed' or 'open', got {self.expect!r}")
        if not 0 < self.normal_warning_angle <= self.normal_error_angle <= 180:
            raise ParameterError(
                "normal angles must satisfy 0 < warning <= error <= 180, got "
                f"{self.normal_warning_angle} and {self.normal_error_angle}"
            )


Check = Callable[[MeshAnalysis, Options], list[Finding]]



# -- render data ---------------------------------------------------------------------------
def check_empty(a: MeshAnalysis, o: Options) -> list[Finding]:
    """EMPTY_MESH: a mesh without triangles."""
    if a.mesh.triangle_count:
        return []
    return [make("EMPTY_MESH", f"the mesh has no triangles ({a.mesh.vertex_count:,} vertices)")]


def check_non_finite(a: MeshAnalysis, o: Options) -> list[Finding]:
    """NON_FINITE_*: NaN or infinite positions, normals, texture coordinates."""
    found = []
    for code, label, array in (
        ("NON_FINITE_POSITIONS", "positions", a.mesh.positions),
        ("NON_FINITE_NORMALS", "normals", a.mesh.normals),
        ("NON_FINITE_UVS", "texture coordinates", a.mesh.uvs),
    ):
        if array is None:
            continue
        finite = a.finite_positions if code == "NON_FINITE_POSITIONS" else finite_rows(array)
        bad = np.flatnonzero(~finite)
        if len(bad):
            found.append(make(
                code,
                f"{plural(len(bad), 'vertex', 'vertices')} with NaN or infinite {label}, "
                f"first {bad[0]}: {array[bad[0]].tolist()}",
                count=len(bad), sample=bad,
            ))
    return found


def check_unreferenced(a: MeshAnalysis, o: Options) -> list[Finding]:
    """UNREFERENCED_VERTICES: vertices no triangle uses."""
    unused = np.flatnonzero(a.render_use == 0)
    if len(unused) == 0 or a.mesh.triangle_count == 0:
        return []
    return [make(
        "UNREFERENCED_VERTICES",
        f"{plural(len(unused), 'vertex', 'vertices')} not used by any triangle",
        count=len(unused), sample=unused,
    )]


def check_degenerate(a: MeshAnalysis, o: Options) -> list[Finding]:
    """DEGENERATE_TRIANGLES: zero area at the weld tolerance (includes collapsed corners)."""
    bad = np.flatnonzero(a.degenerate)
    if len(bad) == 0:
        return []
    collapsed = int(np.count_nonzero(a.collapsed))
    return [make(
        "DEGENERATE_TRIANGLES",
        f"{plural(len(bad), 'triangle')} of zero area (height under {a.tolerance:.3g}), "
        f"{collapsed:,} of them with two corners on one point",
        count=len(bad), sample=bad, details={"collapsed": collapsed},
    )]


def check_duplicates(a: MeshAnalysis, o: Options) -> list[Finding]:
    """DUPLICATE_TRIANGLES and DOUBLE_SIDED_TRIANGLES: repeated corners on the welded mesh."""
    found = []
    dup = a.duplicate_triangles
    if len(dup):
        found.append(make(
            "DUPLICATE_TRIANGLES",
            f"{plural(len(dup), 'triangle')} repeating an earlier triangle's corners and "
            "winding (left out of the topology checks)",
            count=len(dup), sample=dup,
        ))
    twins = a.double_sided_triangles
    if len(twins):
        found.append(make(
            "DOUBLE_SIDED_TRIANGLES",
            f"{plural(len(twins), 'triangle')} back to back with an earlier triangle "
            "(a two-sided sheet; left out of the topology checks)",
            count=len(twins), sample=twins,
        ))
    return found


def normal_classes(a: MeshAnalysis, o: Options) -> dict[str, np.ndarray] | None:
    """The vertices of each normal finding: "not_unit", "disagree", "deviate" (all of them).

    None when the mesh has no normals; also "length" (N,), each normal's length.
    """
    normals = a.mesh.normals
    if normals is None:
        return None
    length = np.sqrt(np.einsum("ij,ij->i", normals, normals))
    usable = np.isfinite(length)
    all_usable = bool(usable.all())
    off = np.abs(length - 1) > UNIT_TOLERANCE
    if off.any() and a.mesh.triangle_count:
        # a vertex no triangle uses (UNREFERENCED_VERTICES) may carry no normal at all: an
        # OBJ's unused `v` line is read with a zero one, since the file gives it none
        off &= ~((length == 0) & (a.render_use == 0))
    not_unit = np.flatnonzero(off & usable if not all_usable else off)
    none = np.zeros(0, dtype=np.int64)
    found = {"length": length, "usable": usable, "not_unit": not_unit,
             "disagree": none, "deviate": none}
    if a.mesh.triangle_count == 0:
        return found
    # compare directions only: normalise both, skip zero, NaN and degenerate cases
    unit = normals
    if len(not_unit) or not all_usable:
        usable = usable & (length > 0)
        all_usable = bool(usable.all())
        unit = np.divide(normals, length[:, None], out=np.zeros_like(normals),
                         where=usable[:, None])
    faces = ~a.degenerate & a.finite_triangles
    all_faces = bool(faces.all())
    areas = a.double_areas if all_faces else np.where(faces, a.double_areas, np.float32(1))
    inverse = np.float32(1) / areas
    f = a.face_normals
    axes = np.ascontiguousarray(unit.T)
    cols = a.corner_columns
    cosine = np.empty((3, len(areas)), dtype=np.float32)
    for k in range(3):
        n = [np.take(axes[i], cols[k]) for i in range(3)]
        np.multiply(n[0] * f[0] + n[1] * f[1] + n[2] * f[2], inverse, out=cosine[k])
    if not all_faces:
        cosine[:, ~faces] = 1
    if not all_usable:
        for k in range(3):
            cosine[k, ~np.take(usable, cols[k])] = 1
    error_limit = math.cos(math.radians(o.normal_error_angle))
    warning_limit = math.cos(math.radians(o.normal_warning_angle))
    flagged = np.flatnonzero(cosine < warning_limit)  # index k * M + t
    error = np.take(cosine, flagged) < error_limit
    vertices = np.take(cols, flagged)
    found["disagree"] = np.unique(vertices[error])
    found["deviate"] = np.setdiff1d(vertices[~error], found["disagree"])
    return found


def check_normals(a: MeshAnalysis, o: Options) -> list[Finding]:
    """NO_NORMALS, NORMALS_NOT_UNIT, NORMALS_DISAGREE, NORMALS_DEVIATE."""
    classes = normal_classes(a, o)
    if classes is None:
        return [make("NO_NORMALS", "the mesh has no normals (a renderer will make its own)")]
    found = []
    not_unit, length, usable = classes["not_unit"], classes["length"], classes["usable"]
    if len(not_unit):
        first = int(not_unit[0])
        found.append(make(
            "NORMALS_NOT_UNIT",
            f"{plural(len(not_unit), 'normal')} not of unit length (off by more than "
            f"{UNIT_TOLERANCE:g}), first vertex {first}: length {float(length[first]):.6g}",
            count=len(not_unit), sample=not_unit,
            details={"min_length": float(length[usable].min()),
                     "max_length": float(length[usable].max())},
        ))
    for code, bad, how in (
        ("NORMALS_DISAGREE", classes["disagree"], f"over {o.normal_error_angle:g}°"),
        ("NORMALS_DEVIATE", classes["deviate"],
         f"between {o.normal_warning_angle:g}° and {o.normal_error_angle:g}°"),
    ):
        if len(bad):
            found.append(make(
                code,
                f"{plural(len(bad), 'vertex normal')} at an angle {how} from a triangle "
                "they belong to" + (_COARSE if code == "NORMALS_DISAGREE" else ""),
                count=len(bad), sample=bad,
            ))
    return found


#: why correct normals can disagree: checked for the course teapot below level 6, whose
#: flagged normals equal its patches' own (finite differences agree within 0.02 degrees)
_COARSE = ("; wrong normals, or exact ones on triangles too coarse for a sharp bend (the "
           "course teapot's spout lip and knob below level 6): a finer tessellation fixes those")


def uv_classes(a: MeshAnalysis) -> dict | None:
    """What the texture-coordinate findings are about, all elements: None without UVs.

    "low"/"high": per-axis range of the finite UVs; "outside": vertices outside [0, 1]
    (None when the range is inside); "positive"/"negative": counts of counter-clockwise
    and clockwise triangles in texture space; "mirrored": most wind clockwise;
    "minority": the triangles winding the other way than most.
    """
    uvs = a.mesh.uvs
    if uvs is None:
        return None
    finite = finite_rows(uvs)
    all_finite = bool(finite.all())
    u, v = np.ascontiguousarray(uvs.T)
    shown = (u, v) if all_finite else (u[finite], v[finite])
    low = np.array([x.min() if len(x) else 0.0 for x in shown])
    high = np.array([x.max() if len(x) else 1.0 for x in shown])
    found: dict = {"low": low, "high": high, "outside": None, "positive": 0, "negative": 0,
                   "mirrored": False, "minority": np.zeros(0, dtype=np.int64)}
    if (low < -UV_RANGE_TOLERANCE).any() or (high > 1 + UV_RANGE_TOLERANCE).any():
        beyond = (uvs < -UV_RANGE_TOLERANCE) | (uvs > 1 + UV_RANGE_TOLERANCE)
        found["outside"] = np.flatnonzero(finite & beyond.any(axis=1))
    if a.mesh.triangle_count == 0:
        return found
    cols = a.corner_columns
    u0, v0 = np.take(u, cols[0]), np.take(v, cols[0])
    du1, dv1 = np.take(u, cols[1]) - u0, np.take(v, cols[1]) - v0
    du2, dv2 = np.take(u, cols[2]) - u0, np.take(v, cols[2]) - v0
    signed = du1 * dv2 - dv1 * du2
    considered = ~a.degenerate
    if not a.all_finite:
        considered &= a.finite_triangles
    if not all_finite:
        considered &= np.isfinite(signed)
    positive = considered & (signed > 0)
    negative = considered & (signed < 0)
    n_pos, n_neg = int(np.count_nonzero(positive)), int(np.count_nonzero(negative))
    mirrored = n_neg > n_pos
    found.update(positive=n_pos, negative=n_neg, mirrored=mirrored,
                 minority=np.flatnonzero(positive if mirrored else negative))
    return found


def check_uvs(a: MeshAnalysis, o: Options) -> list[Finding]:
    """NO_UVS, UVS_OUT_OF_RANGE, UV_WINDING_FLIPPED, UV_MIRRORED."""
    classes = uv_classes(a)
    if classes is None:
        return [make("NO_UVS", "the mesh has no texture coordinates")]
    found = []
    low, high, out = classes["low"], classes["high"], classes["outside"]
    if out is not None:
        found.append(make(
            "UVS_OUT_OF_RANGE",
            f"{plural(len(out), 'vertex', 'vertices')} with texture coordinates outside "
            f"[0, 1] (u {low[0]:.4g}..{high[0]:.4g}, v {low[1]:.4g}..{high[1]:.4g}); fine "
            "if the texture repeats",
            count=len(out), sample=out,
            details={"min": low.tolist(), "max": high.tolist()},
        ))
    if a.mesh.triangle_count == 0:
        return found
    n_pos, n_neg, minority = classes["positive"], classes["negative"], classes["minority"]
    if classes["mirrored"]:
        found.append(make(
            "UV_MIRRORED",
            f"{n_neg:,} of {n_neg + n_pos:,} triangles wind clockwise in texture space: the "
            "image appears mirrored (v measured from the top instead of the bottom?)",
            details={"clockwise": n_neg, "counter_clockwise": n_pos},
        ))
    if len(minority):
        found.append(make(
            "UV_WINDING_FLIPPED",
            f"{plural(len(minority), 'triangle')} wind the other way round in texture space "
            f"than the other {max(n_pos, n_neg):,} (the image is mirrored on them)",
            count=len(minority), sample=minority,
        ))
    return found


# -- welded topology -----------------------------------------------------------------------
def check_boundary(a: MeshAnalysis, o: Options) -> list[Finding]:
    """BOUNDARY_EDGES and the holes (boundary loops) they make."""
    if a.mesh.triangle_count == 0:
        return []
    topo = a.topology
    halves = topo.boundary_halves
    if len(halves) == 0:
        return []
    holes = topo.loop_count
    closed = o.expect == "closed"
    message = (
        f"{plural(len(halves), 'boundary edge')} in {plural(holes, 'loop')}"
        + (" (holes in a mesh expected closed)" if closed else " (the mesh is expected open)")
    )
    return [make(
        "BOUNDARY_EDGES", message, count=len(halves),
        sample=a.render_edges(halves[:10]),
        severity=Severity.ERROR if closed else Severity.INFO,
        details={"holes": holes},
    )]


def check_non_manifold(a: MeshAnalysis, o: Options) -> list[Finding]:
    """NON_MANIFOLD_EDGES (three or more triangles) and NON_MANIFOLD_VERTICES (several fans)."""
    if a.mesh.triangle_count == 0:
        return []
    topo = a.topology
    found = []
    halves = topo.non_manifold_halves
    if len(halves):
        counts = topo.edge_count[topo.edge_count >= 3]
        found.append(make(
            "NON_MANIFOLD_EDGES",
            f"{plural(len(halves), 'edge')} shared by more than two triangles (up to "
            f"{int(counts.max())})",
            count=len(halves), sample=a.render_edges(halves[:10]),
            details={"triangles_on_them": int(counts.sum())},
        ))
    vertices = topo.non_manifold_vertices
    if len(vertices):
        fans = topo.fans_per_vertex[vertices]
        corners = topo.corner_of_vertex(vertices[:10])
        found.append(make(
            "NON_MANIFOLD_VERTICES",
            f"{plural(len(vertices), 'vertex', 'vertices')} where separate fans of triangles "
            f"meet (up to {int(fans.max())} fans at one point)",
            count=len(vertices), sample=a.render_corner(corners),
        ))
    return found


def check_winding(a: MeshAnalysis, o: Options) -> list[Finding]:
    """INCONSISTENT_WINDING: neighbours that run through their shared edge the same way."""
    if a.mesh.triangle_count == 0:
        return []
    halves = a.topology.inconsistent_halves
    if len(halves) == 0:
        return []
    return [make(
        "INCONSISTENT_WINDING",
        f"{plural(len(halves), 'edge')} whose two triangles are wound the same way "
        "through it (one of them is flipped)",
        count=len(halves), sample=a.render_edges(halves[:10]),
        details={"triangles": np.unique(a.render_triangle(
            np.concatenate([halves, a.topology.partner[halves]])))[:10].tolist()},
    )]


def check_orientation(a: MeshAnalysis, o: Options) -> list[Finding]:
    """INWARD_FACING: closed, consistently wound shells with negative signed volume; COMPONENTS."""
    if a.mesh.triangle_count == 0 or a.topology.face_count == 0:
        return []
    table = a.components
    found = []
    judged = table["oriented"]
    inward = np.flatnonzero(judged & (table["volume"] < 0))
    if len(inward):
        found.append(make(
            "INWARD_FACING",
            f"{plural(len(inward), 'closed shell')} facing inwards (negative signed volume, "
            f"first: component {inward[0]} of {int(table['triangles'][inward[0]]):,} triangles)",
            count=len(inward), sample=inward,
            details={"volumes": table["volume"][inward][:10].tolist()},
        ))
    count = a.topology.component_count
    if count > 1:
        found.append(make(
            "COMPONENTS",
            f"{count:,} separate components (edge-connected pieces)",
            count=count, sample=np.arange(min(count, 10)),
            details={"triangles": table["triangles"][:10].tolist()},
        ))
    return found


def seam_edges(a: MeshAnalysis) -> tuple[np.ndarray, ...] | None:
    """Every seam edge: the render vertices (a1, b1) and (a2, b2) of its two sides, or None.

    A seam is a welded edge whose two triangles use different render vertices.
    """
    if a.mesh.triangle_count == 0:
        return None
    topo = a.topology
    per_point = np.bincount(a.welded.vertex_map, minlength=len(a.welded.positions))
    copies = per_point > 1
    if topo.face_count == 0 or not copies.any():
        return None
    # only an edge with an end on a point of several render vertices can be split
    near = np.flatnonzero(np.take(copies, topo.src) | np.take(copies, topo.dst))
    other = np.take(topo.partner, near)
    pair = (np.take(topo.partner, other) == near) & (other != near) & (near < other)
    first, second = near[pair], other[pair]  # two-triangle edges, each once
    src, dst = a.render_src, a.render_dst
    # the render vertices at the two ends of the edge, seen from each triangle; an edge
    # wound the usual way runs a -> b in the first triangle and b -> a in the second
    a1, b1 = np.take(src, first), np.take(dst, first)
    b2, a2 = np.take(src, second), np.take(dst, second)
    same_way = np.take(topo.src, first) == np.take(topo.src, second)
    a2, b2 = np.where(same_way, b2, a2), np.where(same_way, a2, b2)
    split = np.flatnonzero((a1 != a2) | (b1 != b2))
    if len(split) == 0:
        return None
    return tuple(np.take(x, split) for x in (a1, b1, a2, b2))


def check_seams(a: MeshAnalysis, o: Options) -> list[Finding]:
    """SEAMS: welded edges whose two triangles use different render vertices."""
    edges = seam_edges(a)
    if edges is None:
        return []
    a1, b1, a2, b2 = edges
    seams = len(a1)
    per_point = np.bincount(a.welded.vertex_map, minlength=len(a.welded.positions))
    details: dict = {"seam_edges": seams}
    for label, array in (("uv_seam_edges", a.mesh.uvs), ("hard_edges", a.mesh.normals)):
        if array is None:
            continue
        differ = (np.take(array, a1, axis=0) != np.take(array, a2, axis=0)).any(axis=1)
        differ |= (np.take(array, b1, axis=0) != np.take(array, b2, axis=0)).any(axis=1)
        details[label] = int(np.count_nonzero(differ))
    details["render_vertices_per_point_max"] = int(per_point.max())
    details["render_vertices_per_point_mean"] = float(
        a.mesh.vertex_count / max(1, np.count_nonzero(per_point))
    )
    parts = [f"{label.replace('_', ' ')} {details[label]:,}"
             for label in ("uv_seam_edges", "hard_edges") if label in details]
    return [make(
        "SEAMS",
        f"{plural(seams, 'seam edge')} where the render mesh is split"
        + (f" ({', '.join(parts)})" if parts else "")
        + f"; {details['render_vertices_per_point_mean']:.2f} render vertices per point "
        f"(at most {details['render_vertices_per_point_max']:,})",
        count=seams, sample=np.stack([a1[:10], b1[:10]], axis=1), details=details,
    )]


#: every check, in report order
CHECKS: list[Check] = [
    check_empty,
    check_non_finite,
    check_boundary,
    check_non_manifold,
    check_winding,
    check_orientation,
    check_duplicates,
    check_degenerate,
    check_normals,
    check_unreferenced,
    check_uvs,
    check_seams,
]


#: the checks that read the welded topology (the others read per-vertex and per-triangle
#: facts only)
TOPOLOGICAL: frozenset[Check] = frozenset({
    check_boundary, check_non_manifold, check_winding, check_orientation, check_duplicates,
    check_seams,
})


def run_checks(analysis: MeshAnalysis, options: Options) -> list[Finding]:
    """All findings for one mesh, most severe first (report order within a severity).

    For a big mesh, where two threads are allowed, the checks that need no topology run in
    a second thread while this one builds the topology and runs the others.
    """
    def run(checks: list[Check]) -> dict[Check, list[Finding]]:
        return {check: check(analysis, options) for check in checks}

    if analysis.parallel:
        analysis.shared_facts()
        with ThreadPoolExecutor(max_workers=1) as pool:
            side = pool.submit(run, [c for c in CHECKS if c not in TOPOLOGICAL])
            # once the topology is built here, the second thread labels its fans and
            # components (after its own checks) while this one runs the checks that do not
            # read them; the two that do run last, here
            topology = analysis.topology
            # (what both sides read of it first, here: the edges of one, three and two
            # triangles wound alike, and the boundary loops)
            for name in ("boundary_halves", "non_manifold_halves", "inconsistent_halves",
                         "loop_count"):
                getattr(topology, name)
            labels = pool.submit(lambda: (topology.non_manifold_vertices, analysis.components))
            last = (check_non_manifold, check_orientation)
            found = run([c for c in CHECKS if c in TOPOLOGICAL and c not in last])
            labels.result()
            found.update(run(list(last)))
            found.update(side.result())
    else:
        found = run(CHECKS)
    findings = [finding for check in CHECKS for finding in found[check]]
    return sorted(findings, key=lambda f: f.severity)
