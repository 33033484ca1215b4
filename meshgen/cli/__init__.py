"""The `meshgen` command: one argparse front over generation, conversion, validation, rendering.

Each sub-command lives in its own module of this package with `register(subparsers)`;
add a module to COMMANDS to add a command. Only this package prints.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence

from meshgen import __version__
from meshgen.errors import MeshgenError, ParameterError

# the order is the order of `meshgen --help`
COMMANDS = [
    "meshgen.cli.generate",
    "meshgen.cli.info",
    "meshgen.cli.convert",
    "meshgen.cli.validate",
    "meshgen.cli.scene",
    "meshgen.cli.render",
    "meshgen.cli.view",
]


class UsageError(Exception):
    """Raised by the parser instead of exiting, so main() owns every exit code."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # type: ignore[override]
        raise UsageError(f"{self.prog}: {message}")


def build_parser() -> argparse.ArgumentParser:
    """The full argument parser with every registered command."""
    parser = _Parser(
        prog="meshgen",
        description="Generate clean indexed meshes, check them, and hand them to any engine.",
    )
    parser.add_argument("--version", action="version", version=f"meshgen {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name in COMMANDS:
        importlib.import_module(name).register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit code (0 ok, 1 failure, 2 usage error)."""
    parser = build_parser()
    try:
        args, extra = parser.parse_known_args(argv)
        if extra:
            # commands with a list of positional values (the course's `sphere 1 10 10 OUT`)
            # take positionals that came after an option too
            if getattr(args, "values", None) is not None and not any(
                e.startswith("-") for e in extra
            ):
                args.values = [*args.values, *extra]
            else:
                parser.error(f"unrecognized arguments: {' '.join(extra)}")
        if not getattr(args, "func", None):
            parser.print_help(sys.stderr)
            return 2
        return int(args.func(args) or 0)
    except UsageError as exc:
        print(str(exc), file=sys.stderr)
        return 2
    except ParameterError as exc:
        print(f"meshgen: error: {exc}", file=sys.stderr)
        return 2
    except MeshgenError as exc:
        print(f"meshgen: error: {exc}", file=sys.stderr)
        return 1
    except BrokenPipeError:
        # the reader went away (`meshgen scene info x.xml | head`): stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0
    except KeyboardInterrupt as exc:  # Ctrl-C 130; SIGTERM (cli.convert.Terminated) 143
        print("meshgen: interrupted", file=sys.stderr)
        return getattr(exc, "exit_code", 130)
    except OSError as exc:
        print(f"meshgen: error: {exc}", file=sys.stderr)
        return 1
    except Exception as exc:  # a bug of ours: still one line, the traceback on request
        if os.environ.get("MESHGEN_DEBUG"):
            raise
        print(
            f"meshgen: internal error: {type(exc).__name__}: {exc} "
            "(set MESHGEN_DEBUG=1 for the traceback, and please report it)",
            file=sys.stderr,
        )
        return 1
