"""The summary report of a validated batch (`meshgen validate -o OUTDIR`): summary.json and
summary.html beside the per-file reports, from the batch's results (no mesh re-read)."""

from __future__ import annotations

import json
import os
from collections.abc import Iterable
from pathlib import Path

from meshgen.confine import read_regular
from meshgen.errors import MeshgenError
from meshgen.fileio import write_together
from meshgen.pipeline.batch import JobResult
from meshgen.pipeline.manifest import validation_counts
from meshgen.validation.summary import FileRow, Summary

#: the most bytes of a per-file report read back for its counts
REPORT_BYTES = 1 << 30

#: the summary's file names in the output folder (no input's report may take them)
NAMES = ("summary.json", "summary.html")


def file_row(result: JobResult, folder: Path) -> FileRow:
    """One input's row: its counts, or why it was not validated; its report's path relative
    to the folder the summary is in (the HTML page links to it).

    Counts not in the shape of a manifest line's "validation" (a hand-edited manifest
    that Python code passed on unchecked) are not trusted: a skipped input's counts are
    then read from its report, else it is listed as not validated.
    """
    found = result.validation if validation_counts(result.validation) else None
    if found is None and result.status == "skipped" and result.outputs:
        found = counts_of(result.outputs[0])  # up to date: what its report says
    if result.status == "failed" or found is None:
        # (an input that could not be read is one UNREADABLE error, as in a report of it;
        # a job that failed otherwise, say its report could not be written, has no counts)
        unread = result.status == "failed" and found is not None and "UNREADABLE" in found["codes"]
        return FileRow(str(result.job.source), failure=result.error or "not validated",
                       errors=int(found["errors"]) if unread else 0,
                       codes=dict(found["codes"]) if unread else {})
    report = os.path.relpath(result.outputs[0], folder) if result.outputs else None
    return FileRow(str(result.job.source), report=report, errors=int(found["errors"]),
                   warnings=int(found["warnings"]), codes=dict(found["codes"]))


def counts_of(report: Path) -> dict | None:
    """{"errors", "warnings", "codes"} of a per-file JSON report (None if it is not one)."""
    try:
        data = json.loads(read_regular(report, max_bytes=REPORT_BYTES))
        issues = data["issues"]
        codes: dict[str, int] = {}
        for message in issues["messages"]:
            codes[message["code"]] = codes.get(message["code"], 0) + int(message["count"])
        return {"errors": int(issues["numErrors"]), "warnings": int(issues["numWarnings"]),
                "codes": codes}
    except (MeshgenError, OSError, ValueError, KeyError, TypeError, ArithmeticError,
            RecursionError):
        return None


def write_summary(results: Iterable[JobResult], folder: str | Path) -> tuple[Summary, list[Path]]:
    """Write summary.json and summary.html into `folder` (together: both or neither)."""
    folder = Path(folder)
    summary = Summary([file_row(r, folder) for r in results])
    paths = [folder / name for name in NAMES]
    write_together([(paths[0], [summary.to_json().encode()]),
                    (paths[1], [summary.to_html().encode()])])
    return summary, paths
