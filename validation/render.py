"""Reports for people: Markdown text and a self-contained HTML page (inline CSS, embedded PNGs)."""

from __future__ import annotations

import base64
import html
import json
from collections.abc import Sequence
from typing import Protocol

from meshgen.validation import interactive
from meshgen.validation.findings import Finding, Severity


class MeshReport(Protocol):
    """What the formatting reads of one mesh's report (validation.report.MeshReport)."""

    name: str
    source: str | None
    expect: str
    statistics: dict
    findings: list[Finding]
    image: bytes | None
    pictures: Sequence[Picture]
    view: dict | None

    @property
    def errors(self) -> int: ...
    @property
    def warnings(self) -> int: ...
    @property
    def readable(self) -> bool: ...


class Picture(Protocol):
    """What the page reads of one picture (validation.report.Picture)."""

    png: bytes
    caption: str
    code: str | None
    view: object | None  # validation.highlights.View: to_dict()


class Report(Protocol):
    """What the formatting reads of a whole report (validation.report.Report)."""

    meshes: Sequence[MeshReport]
    validated_at: str

    @property
    def errors(self) -> int: ...
    @property
    def warnings(self) -> int: ...
    @property
    def infos(self) -> int: ...
    def passed(self) -> bool: ...

_ICON = {Severity.ERROR: "✖", Severity.WARNING: "▲", Severity.INFO: "ℹ", Severity.HINT: "·"}


def _sample(finding: Finding) -> str:
    if not finding.sample:
        return ""
    items = [
        "-".join(str(i) for i in s) if isinstance(s, (list, tuple)) else str(s)
        for s in finding.sample
    ]
    more = "…" if finding.count > len(items) else ""
    return ", ".join(items) + more


def _status(mesh: MeshReport) -> str:
    if mesh.errors:
        return "errors"
    if mesh.warnings:
        return "warnings"
    return "clean"


def _number(value: object) -> str:
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return f"{value:,}"
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)


def _stat_rows(stats: dict) -> list[tuple[str, str]]:
    bounds = stats.get("bounds")
    size = "—"
    if bounds:
        low, high = bounds["min"], bounds["max"]
        size = " × ".join(f"{h - lo:.4g}" for lo, h in zip(low, high))
    rows = [
        ("vertices (render / welded)",
         f"{_number(stats['vertices'])} / {_number(stats['welded_vertices'])}"),
        ("triangles", _number(stats["triangles"])),
        ("edges", _number(stats.get("edges"))),
        ("size (x × y × z)", size),
        ("surface area", _number(stats.get("area"))),
        ("volume", _number(stats.get("volume"))),
        ("closed", _number(stats.get("closed"))),
        ("components", _number(stats.get("components"))),
        ("holes", _number(stats.get("holes"))),
        ("Euler characteristic", _number(stats.get("euler_characteristic"))),
        ("genus", _number(stats.get("genus"))),
        ("normals / texture coordinates",
         f"{_number(stats['has_normals'])} / {_number(stats['has_uvs'])}"),
    ]
    return rows


def _size(stats: dict, key: str) -> str:
    """A count of the statistics, "—" for a file that was not read."""
    return f"{stats[key]:,}" if key in stats else "—"


def _md(text: object) -> str:
    """Text from a file (a name, a message) for Markdown, control characters escaped."""
    from meshgen.words import printable

    return printable(str(text))


def _md_cell(text: str) -> str:
    return _md(text.replace("|", "\\|").replace("\n", " "))


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def _checked(report: Report) -> str:
    """"3 meshes checked", with ", 1 file not read" when some could not be."""
    meshes = sum(1 for m in report.meshes if m.readable)
    unread = len(report.meshes) - meshes
    text = f"{meshes} mesh{'es' if meshes != 1 else ''} checked"
    return text + (f", {_count(unread, 'file')} not read" if unread else "")


def markdown(report: Report) -> str:
    """The report as Markdown: an overall summary, then a section per mesh (any lone
    surrogate in names as "?", utf8_only; names, sources and messages with their control
    characters escaped where they are put in (_md), so that the report printed to a
    terminal can neither drive it nor take a line from a name)."""
    return utf8_only(_markdown(report))


def _markdown(report: Report) -> str:
    lines = ["# Mesh validation report", ""]
    verdict = "passed" if report.passed() else "failed"
    lines += [
        f"{_checked(report)}, "
        f"**{verdict}**: {_count(report.errors, 'error')}, {_count(report.warnings, 'warning')}, "
        f"{_count(report.infos, 'note')} (validated {report.validated_at}).",
        "",
        "| mesh | expected | vertices | triangles | errors | warnings | notes |",
        "|---|---|---:|---:|---:|---:|---:|",
    ]
    for m in report.meshes:
        lines.append(
            f"| {_md_cell(m.name)} | {m.expect} | {_size(m.statistics, 'vertices')} | "
            f"{_size(m.statistics, 'triangles')} | {m.errors} | {m.warnings} | "
            f"{m.count(Severity.INFO)} |"
        )
    for m in report.meshes:
        lines += ["", f"## {_md(m.name)}", ""]
        if m.source:
            lines += [f"Source: `{_md(m.source)}`", ""]
        if m.readable:
            lines += ["| statistic | value |", "|---|---|"]
            lines += [f"| {k} | {_md_cell(v)} |" for k, v in _stat_rows(m.statistics)]
            lines.append("")
        if not m.findings:
            lines.append("No findings.")
            continue
        lines += ["| severity | code | count | message | first elements |",
                  "|---|---|---:|---|---|"]
        for f in m.findings:
            lines.append(
                f"| {_ICON[f.severity]} {f.severity.label} | `{f.code}` | {f.count:,} | "
                f"{_md_cell(f.message)} | {_md_cell(_sample(f))} |"
            )
    return "\n".join(lines) + "\n"


_CSS = """
:root { --err:#c62828; --warn:#b26a00; --info:#1565c0; --ok:#2e7d32; --line:#e3e6ea;
        --ink:#1d232b; --muted:#5f6b7a; --bg:#f6f7f9; }
* { box-sizing: border-box; }
body { margin: 0; font: 15px/1.5 system-ui, -apple-system, "Segoe UI", sans-serif;
       color: var(--ink); background: var(--bg); }
header { background: #1d232b; color: #fff; padding: 24px 32px; }
header h1 { margin: 0 0 4px; font-size: 22px; font-weight: 600; }
header p { margin: 0; color: #b9c2cd; }
main { max-width: 1100px; margin: 0 auto; padding: 24px 32px 48px; }
.cards { display: flex; gap: 12px; flex-wrap: wrap; margin-bottom: 24px; }
.card { background: #fff; border: 1px solid var(--line); border-radius: 10px;
        padding: 12px 18px; min-width: 140px; }
.card b { display: block; font-size: 26px; }
.card.err b { color: var(--err); } .card.warn b { color: var(--warn); }
.card.info b { color: var(--info); } .card.ok b { color: var(--ok); }
table { border-collapse: collapse; width: 100%; background: #fff; }
th, td { text-align: left; padding: 7px 10px; border-bottom: 1px solid var(--line);
         vertical-align: top; }
th { font-size: 12px; text-transform: uppercase; letter-spacing: .04em; color: var(--muted); }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; }
section.mesh { background: #fff; border: 1px solid var(--line); border-radius: 12px;
               margin: 24px 0; overflow: hidden; }
section.mesh > h2 { margin: 0; padding: 14px 20px; font-size: 18px;
                    border-bottom: 1px solid var(--line); }
section.mesh > p.facts { margin: 0; padding: 8px 20px; color: var(--muted);
                         border-bottom: 1px solid var(--line); }
.badge { font-size: 12px; font-weight: 600; border-radius: 99px; padding: 2px 10px;
         color: #fff; margin: 0 8px; vertical-align: middle; }
.badge.errors, .badge.unreadable { background: var(--err); }
.badge.warnings { background: var(--warn); }
.badge.clean { background: var(--ok); }
.body { display: flex; flex-wrap: wrap; }
.body > div { padding: 16px 20px; }
.body > .numbers { flex: 1 1 280px; max-width: 380px; }
.body > .pictures { flex: 2 1 360px; }
.stats td:first-child { color: var(--muted); }
.pictures img { max-width: 100%; border-radius: 8px; border: 1px solid var(--line); }
.pictures .none { color: var(--muted); font-style: italic; }
.figures { display: flex; flex-wrap: wrap; gap: 12px; }
.figures figure { margin: 0; flex: 0 1 360px; }
.figures figcaption { color: var(--muted); font-size: 12px; margin-top: 2px; }
.figures figure.close-up img { border-color: #9aa5b1; }
.sev { font-weight: 600; white-space: nowrap; }
.sev.error { color: var(--err); } .sev.warning { color: var(--warn); }
.sev.info, .sev.hint { color: var(--info); }
code { font: 13px ui-monospace, SFMono-Regular, Menlo, monospace; }
.sample { color: var(--muted); font: 12px ui-monospace, monospace; word-break: break-all; }
.source { color: var(--muted); font-weight: 400; font-size: 13px; }
p.clean { color: var(--ok); font-weight: 600; padding: 0 20px 16px; margin: 0; }
"""


def _e(text: object) -> str:
    """Text for HTML: escaped, and its control characters written as escapes (HTML allows
    none; meshgen.words.printable), its newlines and tabs kept."""
    from meshgen.words import printable

    return html.escape(printable(utf8_only(str(text)), keep="\n\t"), quote=True)


def utf8_only(text: str) -> str:
    """`text` with each lone surrogate shown as "?": the bytes of a file name that are not
    UTF-8, as Python decodes them, cannot be written to a UTF-8 report."""
    return text.encode("utf-8", "replace").decode("utf-8")


def href(path: str) -> str:
    """A relative link to a file, for an href attribute: every byte of its name that is
    not a letter, a digit or one of "/-._~" percent-encoded (a name that is not UTF-8 too),
    behind "./" (so that a name such as "javascript:x" is a file, never a scheme)."""
    import os
    from urllib.parse import quote

    return _e("./" + quote(os.fsencode(path), safe="/"))


def _png(data: bytes, alt: str) -> str:
    encoded = base64.b64encode(data).decode("ascii")
    return f'<img alt="{_e(alt)}" src="data:image/png;base64,{encoded}">'


def _image(mesh: MeshReport) -> str:
    pictures = list(getattr(mesh, "pictures", None) or [])
    if pictures:
        figures = "".join(
            f'<figure class="{"overview" if p.code is None else "close-up"}"'
            + (f' data-code="{_e(p.code)}"' if p.code else "")
            + (f" data-view='{_e(json.dumps(p.view.to_dict()))}'" if p.view else "") + ">"
            + _png(p.png, f"{p.caption} ({mesh.name})")
            + f"<figcaption>{_e(p.caption)}</figcaption></figure>"
            for p in pictures
        )
        return f'<div class="figures">{figures}</div>'
    if not mesh.image:
        return '<p class="none">No picture (the preview renderer was not run).</p>'
    return _png(mesh.image, f"preview of {mesh.name}")


def _facts(mesh: MeshReport) -> str:
    """One line: what kind of surface this is."""
    s = mesh.statistics
    if not mesh.readable:
        return "not read: nothing in this file was checked"
    parts = [f"expected {mesh.expect}", f"{s['triangles']:,} triangles"]
    if s.get("components") is not None and s["triangles"]:
        holes = s.get("holes") or 0
        parts.append("closed" if s.get("closed")
                     else f"open ({holes:,} hole{'s' if holes != 1 else ''})")
        parts.append(f"{s['components']:,} component{'s' if s['components'] != 1 else ''}")
        if s.get("genus") is not None:
            parts.append(f"genus {s['genus']}")
        if s.get("volume") is not None:
            parts.append(f"volume {s['volume']:.6g}")
    return " · ".join(parts)


def _view(index: int, mesh: MeshReport) -> str:
    """The interactive 3D view of one mesh (validation/interactive.py), or the note why not."""
    if "in" in mesh.view:
        return interactive.shown_in(mesh.view["in"])
    omitted = mesh.view.get("omitted")
    return interactive.view_block(index, None if omitted else mesh.view, omitted or 0)


def _mesh_section(index: int, mesh: MeshReport) -> str:
    status = _status(mesh)
    if not mesh.readable:
        status = "unreadable"
    stats = "" if not mesh.readable else "".join(
        f"<tr><td>{_e(k)}</td><td class=num>{_e(v)}</td></tr>"
        for k, v in _stat_rows(mesh.statistics)
    )
    source = f' <span class="source">{_e(mesh.source)}</span>' if mesh.source else ""
    parts = [
        f'<section class="mesh" id="mesh-{index}">',
        f'<h2>{_e(mesh.name)}<span class="badge {status}">{status}</span>{source}</h2>',
        f'<p class="facts">{_e(_facts(mesh))}</p>',
    ]
    if mesh.findings:
        rows = "".join(
            f'<tr data-code="{_e(f.code)}">'
            f'<td class="sev {f.severity.label}">{_ICON[f.severity]} {f.severity.label}</td>'
            f"<td><code>{_e(f.code)}</code></td><td class=num>{f.count:,}</td>"
            f'<td>{_e(f.message)}<div class="sample">{_e(_sample(f))}</div></td></tr>'
            for f in mesh.findings
        )
        parts.append(
            "<table><thead><tr><th>severity</th><th>code</th><th class=num>count</th>"
            f"<th>message and first elements</th></tr></thead><tbody>{rows}</tbody></table>"
        )
    else:
        parts.append('<p class="clean">No findings: the mesh is clean.</p>')
    if mesh.view is not None:
        parts.append(_view(index, mesh))
    if mesh.readable:
        parts += [
            '<div class="body">',
            f'<div class="numbers"><table class="stats"><tbody>{stats}</tbody></table></div>',
            f'<div class="pictures">{_image(mesh)}</div>',
            "</div>",
        ]
    parts.append("</section>")
    return "\n".join(parts)


def html_page(report: Report) -> str:
    """One self-contained HTML page: summary cards, then each mesh with stats and findings."""
    verdict = "passed" if report.passed() else "failed"
    cards = [
        ("ok" if report.passed() else "err", verdict, "result"),
        ("err" if report.errors else "ok", report.errors, "errors"),
        ("warn" if report.warnings else "ok", report.warnings, "warnings"),
        ("info", report.infos, "notes"),
        ("info", len(report.meshes), "meshes"),
    ]
    card_html = card_row(cards)
    overview = "".join(
        f'<tr><td><a href="#mesh-{i}">{_e(m.name)}</a></td><td>{_e(m.expect)}</td>'
        f"<td class=num>{_size(m.statistics, 'triangles')}</td><td class=num>{m.errors}</td>"
        f"<td class=num>{m.warnings}</td><td class=num>{m.count(Severity.INFO)}</td></tr>"
        for i, m in enumerate(report.meshes)
    )
    sections = "\n".join(_mesh_section(i, m) for i, m in enumerate(report.meshes))
    views = any(m.view is not None and "positions" in m.view for m in report.meshes)
    css = interactive.CSS if any(m.view is not None for m in report.meshes) else ""
    tail = interactive.footer() + "\n" + interactive.page_scripts() if views else ""
    body = f"""<div class="cards">{card_html}</div>
<table><thead><tr><th>mesh</th><th>expected</th><th class=num>triangles</th>
<th class=num>errors</th><th class=num>warnings</th><th class=num>notes</th></tr></thead>
<tbody>{overview}</tbody></table>
{sections}
{tail}"""
    return page("Mesh validation report",
                f"{_e(_checked(report))} · validated\n{_e(report.validated_at)} · meshgen", body,
                css=css)


def card_row(cards: list[tuple[str, object, str]]) -> str:
    """The summary cards of a page: (css class ok/err/warn/info, value, label) each."""
    return "".join(f'<div class="card {cls}"><b>{_e(value)}</b>{_e(label)}</div>'
                   for cls, value, label in cards)


def page(title: str, subtitle: str, body: str, *, css: str = "") -> str:
    """A self-contained HTML page in the reports' style: a header (`subtitle` is HTML),
    then `body` (HTML); `css` is added to the reports' style sheet. Any lone surrogate
    (a file name that is not UTF-8) is shown as "?" (utf8_only)."""
    return utf8_only(f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{_e(title)}</title>
<style>{_CSS}{css}</style>
</head>
<body>
<header><h1>{_e(title)}</h1>
<p>{subtitle}</p></header>
<main>
{body}
</main>
</body>
</html>
""")
