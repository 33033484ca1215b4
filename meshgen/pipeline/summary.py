"""The summary report of a validated batch (`meshgen validate -o OUTDIR`): summary.json and
summary.html beside the per-file reports, from the batch's results (no mesh re-read)."""

from __future__ import annotations

import json
import os
from collections.abc import Iterable
from pathlib import Path

from meshgen.fileio import write_together
from meshgen.pipeline.batch import JobResult
from meshgen.validation.summary import FileRow, Summary

#: the summary's file names in the output folder (no input's report may take them)
NAMES = ("summary.json", "summary.html")


def file_row(result: JobResult, folder: Path) -> FileRow:
    """One input's row: its counts, or why it was not validated; its report's path relative
    to the folder the summary is in (the HTML page links to it)."""
    found = result.validation
    if found is None and result.status == "skipped" and result.outputs:
        found = counts_of(result.outputs[0])  # up to date: what its report says
    if result.status == "failed" or found is None:
        return FileRow(str(result.job.source), failure=result.error or "not validated")
    report = os.path.relpath(result.outputs[0], folder) if result.outputs else None
    return FileRow(str(result.job.source), report=report, errors=int(found["errors"]),
                   warnings=int(found["warnings"]), codes=dict(found["codes"]))


def counts_of(report: Path) -> dict | None:
    """{"errors", "warnings", "codes"} of a per-file JSON report (None if it is not one)."""
    try:
        data = json.loads(Path(report).read_text(encoding="utf-8"))
        issues = data["issues"]
        codes: dict[str, int] = {}
        for message in issues["messages"]:
            codes[message["code"]] = codes.get(message["code"], 0) + int(message["count"])
        return {"errors": int(issues["numErrors"]), "warnings": int(issues["numWarnings"]),
                "codes": codes}
    except (OSError, ValueError, KeyError, TypeError):
        return None


def write_summary(results: Iterable[JobResult], folder: str | Path) -> tuple[Summary, list[Path]]:
    """Write summary.json and summary.html into `folder` (together: both or neither)."""
    folder = Path(folder)
    summary = Summary([file_row(r, folder) for r in results])
    paths = [folder / name for name in NAMES]
    write_together([(paths[0], [summary.to_json().encode()]),
                    (paths[1], [summary.to_html().encode()])])
    return summary, paths
