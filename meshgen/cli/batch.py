"""`meshgen batch status MANIFEST`: what a batch's manifest says, totals and failures."""

from __future__ import annotations

import argparse

from meshgen.errors import MeshgenError, ParameterError


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `batch` command and its `status` sub-command."""
    p = sub.add_parser(
        "batch",
        help="look at batches run with --manifest (convert, validate, render -o OUTDIR)",
        description="Batches themselves run as `meshgen convert|validate|render IN... -o "
        "OUTDIR`; with --manifest FILE they record every input in FILE.",
    )
    actions = p.add_subparsers(dest="action", metavar="ACTION", parser_class=type(p))
    status = actions.add_parser(
        "status", help="the totals of a manifest and its failures",
        description="Print how many inputs of MANIFEST are ok and how many failed (by each "
        "input's last line), and each failure with its error. Exit status: 0 when none "
        "failed, 1 when some did, 2 when MANIFEST is missing or not a manifest.")
    status.add_argument("manifest", metavar="MANIFEST", help="a --manifest file (JSON Lines)")
    status.set_defaults(func=run_status)
    p.set_defaults(func=lambda args: p.error("give an action: status"))


def run_status(args: argparse.Namespace) -> int:
    """Print the totals and the failures; 1 when some input failed."""
    from meshgen.pipeline.manifest import read_entries, summary
    from meshgen.words import printable

    try:
        found = summary(read_entries(args.manifest))
    except MeshgenError as exc:  # (2, not 1: a script can tell it from "some failed")
        raise ParameterError(exc.message, file=exc.file, line=exc.line) from None
    totals = found["totals"]
    skipped = f" ({totals['skipped']} found done before)" if totals["skipped"] else ""
    print(f"{printable(args.manifest)}: {found['inputs']} inputs ({found['lines']} lines): "
          f"{totals['ok']} ok{skipped}, {totals['failed']} failed")
    for name, error in found["failures"]:  # (what a line says is anybody's text: escaped)
        print(f"failed: {printable(name)}: {printable(error)}")
    return 1 if found["failures"] else 0
