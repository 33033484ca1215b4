"""The summary of a validated library: counts per finding code and the worst files first.

Built from one row per input (what `meshgen validate -o OUTDIR` records for each file:
its report's error and warning counts and {code: count}, or the error that kept it from
being read), so that it never needs the meshes or the per-file reports in memory.
"""

from __future__ import annotations

import datetime as _dt
import json
from dataclasses import dataclass, field

from meshgen.validation.findings import CODES, Severity
from meshgen.validation.render import _e, card_row, href, page

from meshgen import __version__

#: files listed in the HTML page (all of them are in the JSON)
HTML_ROWS = 1000


@dataclass(frozen=True)
class FileRow:
    """One input of the library: its validation counts, or why it could not be validated."""

    input: str
    report: str | None = None
    errors: int = 0
    warnings: int = 0
    codes: dict[str, int] = field(default_factory=dict)
    #: why the file was not validated (unreadable, not found, ...); None when it was
    failure: str | None = None

    def badness(self) -> tuple[int, int, int, str]:
        """Sort key, worst first: unreadable, then most errors, then most warnings."""
        return (0 if self.failure else 1, -self.errors, -self.warnings, self.input)


def _severity(code: str) -> Severity:
    known = CODES.get(code)
    return known.severity if known is not None else Severity.INFO


@dataclass
class Summary:
    """Counts per finding code over a library, and its files worst first."""

    files: list[FileRow]
    created_at: str = field(
        default_factory=lambda: _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")
    )

    def __post_init__(self) -> None:
        self.files = sorted(self.files, key=FileRow.badness)

    @property
    def unreadable(self) -> int:
        """Files that could not be read (each one UNREADABLE error)."""
        return sum(1 for f in self.files if f.failure and "UNREADABLE" in f.codes)

    @property
    def failed(self) -> int:
        """Files not validated for another reason (their report could not be written...)."""
        return sum(1 for f in self.files if f.failure and "UNREADABLE" not in f.codes)

    @property
    def with_warnings(self) -> int:
        """Validated files with at least one warning."""
        return sum(1 for f in self.files if not f.failure and f.warnings)

    @property
    def with_errors(self) -> int:
        """Validated files with at least one error."""
        return sum(1 for f in self.files if not f.failure and f.errors)

    def passed(self, strict: bool = False) -> bool:
        """Every file read, none with errors (nor, when strict, warnings)."""
        return all(not f.failure and not f.errors and not (strict and f.warnings)
                   for f in self.files)

    def codes(self) -> list[dict]:
        """Per finding code: its severity, how many files have it, and the elements counted;
        the most severe codes first, then the most widespread."""
        files: dict[str, int] = {}
        counts: dict[str, int] = {}
        for row in self.files:
            for code, count in row.codes.items():
                files[code] = files.get(code, 0) + 1
                counts[code] = counts.get(code, 0) + int(count)
        rows = [{"code": code, "severity": _severity(code).label, "files": files[code],
                 "count": counts[code]} for code in files]
        rows.sort(key=lambda r: (Severity.parse(r["severity"]), -r["files"], r["code"]))
        return rows

    def to_dict(self) -> dict:
        """The summary as plain JSON values."""
        return {
            "generator": f"meshgen {__version__} validate",
            "createdAt": self.created_at,
            "files": len(self.files),
            "unreadable": self.unreadable,
            "withErrors": self.with_errors,
            "withWarnings": self.with_warnings,
            "failed": self.failed,
            "codes": self.codes(),
            "worst": [
                {"input": f.input, "report": f.report, "errors": f.errors,
                 "warnings": f.warnings, "codes": f.codes, "failure": f.failure}
                for f in self.files
            ],
        }

    def to_json(self) -> str:
        """The summary as JSON text."""
        return json.dumps(self.to_dict(), indent=2, allow_nan=False) + "\n"

    def to_html(self) -> str:
        """One self-contained HTML page: totals, the codes table, the worst files first."""
        total = len(self.files)
        cards = [
            ("ok" if self.passed() else "err", "passed" if self.passed() else "failed",
             "result"),
            ("info", total, "files"),
            ("err" if self.unreadable else "ok", self.unreadable, "unreadable"),
            ("err" if self.with_errors else "ok", self.with_errors, "with errors"),
            ("warn" if self.with_warnings else "ok", self.with_warnings, "with warnings"),
        ]
        if self.failed:
            cards.append(("err", self.failed, "not validated"))
        card_html = card_row(cards)
        code_rows = "".join(
            f"<tr><td>{_e(r['code'])}</td><td>{_e(r['severity'])}</td>"
            f"<td class=num>{r['files']:,}</td><td class=num>{r['count']:,}</td></tr>"
            for r in self.codes())
        file_rows = []
        for f in self.files[:HTML_ROWS]:
            name = (f'<a href="{href(f.report)}">{_e(f.input)}</a>' if f.report
                    else _e(f.input))
            found = _e(f.failure) if f.failure else _e(", ".join(
                f"{code} {count:,}" for code, count in sorted(f.codes.items())
                if _severity(code) <= Severity.WARNING))
            file_rows.append(f"<tr><td>{name}</td><td class=num>{f.errors}</td>"
                             f"<td class=num>{f.warnings}</td><td>{found}</td></tr>")
        more = (f"<p>{total - HTML_ROWS:,} more files in summary.json.</p>"
                if total > HTML_ROWS else "")
        body = f"""<div class="cards">{card_html}</div>
<h2>Findings</h2>
<table><thead><tr><th>code</th><th>severity</th><th class=num>files</th>
<th class=num>count</th></tr></thead><tbody>{code_rows}</tbody></table>
<h2>Files, worst first</h2>
<table><thead><tr><th>file</th><th class=num>errors</th><th class=num>warnings</th>
<th>errors and warnings</th></tr></thead><tbody>{"".join(file_rows)}</tbody></table>
{more}"""
        return page("Library validation summary",
                    f"{total:,} file{'s' if total != 1 else ''} · {_e(self.created_at)} · "
                    "meshgen", body)

