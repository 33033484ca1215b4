"""`validate` / `validate_meshes` and the `Report` they return (JSON, Markdown and HTML views)."""

from __future__ import annotations

import dataclasses
import datetime as _dt
import json
import re
from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from meshgen.validation.analysis import MeshAnalysis
from meshgen.validation.checks import Options, run_checks
from meshgen.validation.findings import Finding, Severity
from meshgen.validation.highlights import Highlight, View, mesh_highlights
from meshgen.validation.render import html_page, markdown

from meshgen import __version__
from meshgen.errors import ParameterError
from meshgen.memory import reuse_freed_memory
from meshgen.mesh import Mesh

_VALUE = r"(?:-?[0-9][0-9.eE+-]*|null|true|false)"
_FLAT_LIST = re.compile(rf"\[\s*({_VALUE}(?:,\s*{_VALUE})*)\s*\]")

#: how many components the statistics list one by one
COMPONENT_LIMIT = 100

Progress = Callable[[int, int, str], None]


@dataclass(frozen=True)
class Picture:
    """A PNG for the HTML page: the overview (code None) or a close-up of its codes
    (space-separated), and the view it was rendered from (the page records it)."""

    png: bytes
    caption: str
    code: str | None = None
    view: View | None = None


@dataclass
class MeshReport:
    """The findings and statistics of one mesh, with optional pictures for the HTML page.

    image: one PNG shown as it is; pictures: the overview and close-ups with the findings
    drawn (shown instead when there are any); highlights: the findings' elements as
    drawable primitives (validation.highlights), when asked for.

    A file that could not be read has a section too: no statistics (`readable` is False)
    and one UNREADABLE finding with the reader's message.
    """

    name: str
    findings: list[Finding]
    statistics: dict
    expect: str = "closed"
    source: str | None = None
    image: bytes | None = None
    highlights: list[Highlight] | None = None
    pictures: list[Picture] = field(default_factory=list)
    #: the HTML page's 3D view (meshgen.pipeline.report_view.add_views): its data
    #: (validation/interactive.py), {"omitted": triangles} over the size limit, {"in": i}
    #: when section i's view shows it (a scene's models share one), None when not asked for
    view: dict | None = None

    @property
    def readable(self) -> bool:
        """False for the section of a file that could not be read (it has no statistics)."""
        return bool(self.statistics)

    def count(self, severity: Severity) -> int:
        """Number of findings of one severity."""
        return sum(1 for f in self.findings if f.severity == severity)

    @property
    def errors(self) -> int:
        """Number of error findings."""
        return self.count(Severity.ERROR)

    @property
    def warnings(self) -> int:
        """Number of warning findings."""
        return self.count(Severity.WARNING)

    def codes(self, at_most: Severity = Severity.HINT) -> dict[str, int]:
        """{code: count} of the findings at least as severe as `at_most`."""
        return {f.code: f.count for f in self.findings if f.severity <= at_most}

    def finding(self, code: str) -> Finding | None:
        """The finding with this code, if any."""
        return next((f for f in self.findings if f.code == code), None)


@dataclass
class Report:
    """Validation results of one or more meshes, one section each.

    reader_warnings: what the readers warned about while the files were read (a scene's
    extensions), for the caller to show; they are not findings.
    """

    meshes: list[MeshReport]
    validated_at: str = field(
        default_factory=lambda: _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")
    )
    reader_warnings: list[str] = field(default_factory=list)

    @property
    def errors(self) -> int:
        """Error findings over all meshes."""
        return sum(m.errors for m in self.meshes)

    @property
    def warnings(self) -> int:
        """Warning findings over all meshes."""
        return sum(m.warnings for m in self.meshes)

    @property
    def infos(self) -> int:
        """Information findings over all meshes."""
        return sum(m.count(Severity.INFO) for m in self.meshes)

    def passed(self, strict: bool = False) -> bool:
        """No errors (and, when strict, no warnings either)."""
        return self.errors == 0 and (not strict or self.warnings == 0)

    def exit_code(self, strict: bool = False) -> int:
        """0 when passed, 1 otherwise (the CLI's convention)."""
        return 0 if self.passed(strict) else 1

    def to_dict(self) -> dict:
        """The report in the shape of a Khronos glTF-Validator report (plain JSON values).

        issues.messages has one entry per finding (not per element: `count` says how many
        elements, `sample` lists the first ones); severity is numbered as glTF-Validator
        does (0 error, 1 warning, 2 information, 3 hint), and `pointer` is a JSON pointer
        into `info.meshes`. numErrors etc. count findings. A measurement that is not a
        finite number (an area that overflows, a NaN in a sample) is null: JSON has no
        infinity or NaN, and every mesh a reader accepts gets a report.
        """
        messages = []
        for index, mesh in enumerate(self.meshes):
            for finding in mesh.findings:
                messages.append({
                    "code": finding.code,
                    "message": finding.message,
                    "severity": int(finding.severity),
                    "pointer": finding.pointer(index),
                    "count": finding.count,
                    "element": finding.element,
                    "sample": finding.to_dict()["sample"],
                })
        tally = {s: sum(1 for m in messages if m["severity"] == s) for s in Severity}
        sources = [m.source for m in self.meshes if m.source]
        return _json_safe({
            "uri": sources[0] if len(sources) == 1 and len(self.meshes) == 1 else "",
            "mimeType": None,
            "validatorVersion": f"meshgen {__version__}",
            "validatedAt": self.validated_at,
            "issues": {
                "numErrors": tally[Severity.ERROR],
                "numWarnings": tally[Severity.WARNING],
                "numInfos": tally[Severity.INFO],
                "numHints": tally[Severity.HINT],
                "messages": messages,
                "truncated": False,
            },
            "info": {
                "generator": f"meshgen {__version__} validate",
                "meshCount": len(self.meshes),
                "totalVertexCount": sum(m.statistics.get("vertices", 0)
                                         for m in self.meshes),
                "totalTriangleCount": sum(m.statistics.get("triangles", 0)
                                          for m in self.meshes),
                "meshes": [
                    {
                        "name": m.name,
                        "source": m.source,
                        "expect": m.expect,
                        "numErrors": m.errors,
                        "numWarnings": m.warnings,
                        "numInfos": m.count(Severity.INFO),
                        "statistics": m.statistics,
                    }
                    for m in self.meshes
                ],
            },
        })

    def to_json(self, indent: int | None = 2) -> str:
        """The glTF-Validator-shaped report as JSON text (short number lists on one line)."""
        text = json.dumps(self.to_dict(), indent=indent, allow_nan=False)
        if indent is not None:
            # a pretty-printed list of plain values spans lines; a JSON string never does
            text = _FLAT_LIST.sub(lambda m: "[" + " ".join(m.group(1).split()) + "]"
                                  if "\n" in m.group(0) else m.group(0), text)
        return text + "\n"

    def to_markdown(self) -> str:
        """The report as Markdown for people (a summary table, then a section per mesh)."""
        return markdown(self)

    def to_html(self) -> str:
        """The report as one self-contained HTML page (pictures embedded when given)."""
        return html_page(self)

    def to_text(self, fmt: str) -> str:
        """The report as text in a format: "json", "md" or "html"."""
        return {"json": self.to_json, "md": self.to_markdown, "html": self.to_html}[fmt]()


def _finite_or_none(value: float) -> float | None:
    return float(value) if np.isfinite(value) else None


def _json_safe(value: object) -> object:
    """`value` with every non-finite float (inf, NaN) anywhere in it made None (JSON null)."""
    if isinstance(value, float):
        return value if np.isfinite(value) else None
    if isinstance(value, dict):
        return {key: _json_safe(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(item) for item in value]
    return value


def statistics(analysis: MeshAnalysis) -> dict:
    """Counts, bounds, area, volume, components, Euler characteristic, genus and holes.

    A measurement that is not finite (the area of triangles too large for float32, a
    volume that overflows) is None, as a volume that cannot be judged is.
    """
    mesh = analysis.mesh
    stats: dict = {
        "vertices": mesh.vertex_count,
        "triangles": mesh.triangle_count,
        "welded_vertices": int(len(analysis.welded.positions)),
        "weld_tolerance": analysis.tolerance,
        "has_normals": mesh.normals is not None,
        "has_uvs": mesh.uvs is not None,
    }
    bounds = analysis.bounds
    stats["bounds"] = None if bounds is None else {"min": bounds[0].tolist(),
                                                   "max": bounds[1].tolist()}
    areas = analysis.double_areas
    if not analysis.all_finite:
        areas = areas[analysis.finite_triangles]
    stats["area"] = _finite_or_none(areas.sum(dtype=np.float64) / 2)
    if mesh.triangle_count == 0:
        stats.update(edges=0, boundary_edges=0, non_manifold_edges=0, holes=0, components=0,
                     closed=False, volume=None, euler_characteristic=None, genus=None,
                     component_list=[])
        return stats
    topo = analysis.topology
    table = analysis.components
    closed = bool(topo.face_count and table["closed"].all())
    judged = table["oriented"]
    stats.update(
        edges=topo.edge_total,
        boundary_edges=int(len(topo.boundary_halves)),
        non_manifold_edges=int(len(topo.non_manifold_halves)),
        holes=topo.loop_count,
        components=topo.component_count,
        closed=closed,
        volume=_finite_or_none(table["volume"].sum()) if closed and judged.all() else None,
        euler_characteristic=int(topo.referenced_vertex_count - topo.edge_total
                                 + topo.face_count),
        genus=int(table["genus"].sum()) if (table["genus"] >= 0).all() else None,
    )
    rows = []
    for i in range(min(topo.component_count, COMPONENT_LIMIT)):
        rows.append({
            "triangles": int(table["triangles"][i]),
            "closed": bool(table["closed"][i]),
            "manifold": bool(table["manifold"][i]),
            "consistent": bool(table["consistent"][i]),
            "volume": _finite_or_none(table["volume"][i]) if judged[i] else None,
            "euler_characteristic": int(table["euler"][i]),
            "holes": int(table["holes"][i]),
            "genus": int(table["genus"][i]) if table["genus"][i] >= 0 else None,
        })
    stats["component_list"] = rows
    return stats


def _options(expect: str, options: Mapping | None) -> Options:
    return Options(expect=expect, **dict(options or {}))


def validate(
    mesh: Mesh,
    expect: str = "closed",
    *,
    name: str | None = None,
    source: str | None = None,
    tolerance: float | None = None,
    image: bytes | None = None,
    **thresholds: float,
) -> Report:
    """Check one mesh; `expect` is "closed" or "open"; thresholds as in checks.Options."""
    return validate_meshes(
        [(name or mesh.name or "mesh", mesh)], expect, sources=[source], tolerance=tolerance,
        images=[image], **thresholds,
    )


def validate_mesh(
    mesh: Mesh,
    expect: str = "closed",
    *,
    name: str | None = None,
    source: str | None = None,
    tolerance: float | None = None,
    image: bytes | None = None,
    known: Collection[str] = (),
    highlight: bool = False,
    **thresholds: float,
) -> MeshReport:
    """The section of a report for one mesh.

    highlight: also turn every finding's elements into drawable primitives
    (`MeshReport.highlights`, for pictures that point at the defects).

    Findings whose code is in `known` (what the mesh's scene records it to have, such as
    the course teapot's single-point contacts) are kept, as notes saying so, rather than
    errors or warnings: the report still shows them, but they do not fail it.
    """
    options = _options(expect, thresholds)
    with reuse_freed_memory():
        analysis = MeshAnalysis(mesh, tolerance)
        findings = [_as_known(f) if f.code in known else f for f in run_checks(analysis, options)]
        stats = statistics(analysis)
        drawn = mesh_highlights(analysis, findings, options) if highlight else None
    return MeshReport(
        name=name or mesh.name or "mesh",
        findings=findings,
        statistics=stats,
        expect=expect,
        source=source,
        image=image,
        highlights=drawn,
    )


def _as_known(finding: Finding) -> Finding:
    """A finding the scene expects: at most a note, its message saying why."""
    if finding.severity >= Severity.INFO:
        return finding
    return dataclasses.replace(
        finding, severity=Severity.INFO,
        message=f"{finding.message} (known: the scene records it for this model)")


def validate_meshes(
    items: Sequence[tuple[str, Mesh]],
    expect: str | Sequence[str] = "closed",
    *,
    sources: Sequence[str | None] | None = None,
    images: Sequence[bytes | None] | None = None,
    tolerance: float | None = None,
    progress: Progress | None = None,
    known: Sequence[Collection[str]] | None = None,
    highlight: bool = False,
    **thresholds: float,
) -> Report:
    """Check several named meshes into one report (a scene's meshes, a list of files).

    expect: one expectation for all, or one per mesh. progress(i, n, name) is called
    before each mesh. known: per mesh, the codes it is known to have (a scene's
    `known=`); those findings become notes that say so (see `validate_mesh`).
    highlight: keep each mesh's findings as drawable primitives (see `validate_mesh`).
    """
    items = list(items)
    expects = [expect] * len(items) if isinstance(expect, str) else list(expect)
    sources = list(sources) if sources is not None else [None] * len(items)
    images = list(images) if images is not None else [None] * len(items)
    knowns = list(known) if known is not None else [()] * len(items)
    if not len(expects) == len(sources) == len(images) == len(knowns) == len(items):
        raise ParameterError("expect, sources, images and known must have one entry per mesh")
    sections = []
    with reuse_freed_memory():
        for i, (name, mesh) in enumerate(items):
            if progress is not None:
                progress(i, len(items), name)
            sections.append(validate_mesh(
                mesh, expects[i], name=name, source=sources[i], tolerance=tolerance,
                image=images[i], known=knowns[i], highlight=highlight, **thresholds,
            ))
    return Report(sections)
