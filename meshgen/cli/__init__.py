"""The `meshgen` command: one argparse front over generation, conversion, validation, rendering.

Each sub-command lives in its own module of this package with `register(subparsers)`;
add a module to COMMANDS to add a command. Only this package prints.

Start-up is part of the interface (a Makefile rule may call meshgen once per file): the
command modules import at their top only what building the parser needs, and each
command imports its libraries (NumPy, the format modules, trimesh, USD, pyrender) when
it runs. `meshgen --version` answers before any of that, and tests/test_startup.py checks
which libraries each command loads.

Messages are for people: options are never abbreviated (`--max-vertice` is an error, not
`--max-vertices`), an unknown option or choice gets the closest known one suggested, long
values are cut, and Python warnings from numpy or other libraries (RuntimeWarning lines
with source paths) are logged, shown only with `meshgen --verbose`.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import os
import re
import sys
import warnings
from collections.abc import Sequence
from typing import TYPE_CHECKING

from meshgen import __version__
from meshgen.errors import MeshgenError, ParameterError

if TYPE_CHECKING:
    import logging

# the order is the order of `meshgen --help`
COMMANDS = [
    "meshgen.cli.generate",
    "meshgen.cli.info",
    "meshgen.cli.convert",
    "meshgen.cli.validate",
    "meshgen.cli.scene",
    "meshgen.cli.render",
    "meshgen.cli.view",
    "meshgen.cli.batch",
]


class UsageError(Exception):
    """Raised by the parser instead of exiting, so main() owns every exit code."""


#: a word of a message longer than this is cut (a 100 kB argument is not echoed whole)
LONGEST_WORD = 200


def _log() -> logging.Logger:
    """The "meshgen" logger (logging is imported when a command first logs: a warning, or
    --verbose; it is a tenth of `meshgen sphere`'s start-up beyond NumPy)."""
    import logging

    return logging.getLogger("meshgen")


def cut_long_words(text: str, limit: int = LONGEST_WORD) -> str:
    """`text` with every run of non-blank characters over `limit` cut, saying how much, and
    its control characters escaped (a file name or a token quoted from a hostile file
    reaches the terminal neither as an escape sequence nor as a line of its own:
    meshgen.words.printable)."""
    from meshgen.words import printable

    text = printable(text)
    def cut(match: re.Match[str]) -> str:
        word = match.group()
        keep = limit // 2
        return f"{word[:keep]}...({len(word) - keep} more characters)"

    return re.sub(rf"\S{{{limit + 1},}}", cut, text)


class _Parser(argparse.ArgumentParser):
    """meshgen's parsers: no abbreviated options, errors raised (main owns the exit code),
    with the closest option or choice suggested; an epilog may be a function, called only
    when the help is shown (so a command's help can cite a library without every start-up
    loading it)."""

    def __init__(self, *args: object, **kwargs: object) -> None:
        kwargs.setdefault("allow_abbrev", False)
        super().__init__(*args, **kwargs)  # type: ignore[arg-type]

    def error(self, message: str) -> None:  # type: ignore[override]
        """Every usage error reads `meshgen: error: ...`, as meshgen's own checks do; a
        sub-command's parser names its command first (`meshgen: error: scene info: ...`)."""
        command = self.prog.removeprefix("meshgen").strip()
        where = f"{command}: " if command else ""
        raise UsageError(cut_long_words(
            f"meshgen: error: {where}{message}{self.suggestion(message)}"))

    def options(self) -> list[str]:
        """Every long option this parser takes."""
        return [o for a in self._actions for o in a.option_strings if o.startswith("--")]

    def suggestion(self, message: str) -> str:
        """'; did you mean --x?' for the first unknown option or choice in `message`."""
        choice = re.search(r"invalid choice: '([^']*)' \(choose from (.*)\)", message)
        if choice:
            known = re.findall(r"'([^']*)'", choice.group(2))
            wrong = [choice.group(1)]
        elif message.startswith("unrecognized arguments:"):
            known = self.options()
            wrong = [w.split("=", 1)[0] for w in message.split(":", 1)[1].split()
                     if w.startswith("-")]
        else:
            return ""
        import difflib  # (only for a mistyped word)

        for word in wrong:
            close = difflib.get_close_matches(word, known, n=1, cutoff=0.6)
            if close:
                return f"; did you mean {close[0]}?"
        return ""

    def format_help(self) -> str:
        if callable(self.epilog):
            self.epilog = self.epilog()
        return super().format_help()


def build_parser() -> argparse.ArgumentParser:
    """The full argument parser with every registered command."""
    parser = _Parser(
        prog="meshgen",
        description="Generate clean indexed meshes, check them, and hand them to any engine.",
    )
    parser.add_argument("--version", action="version", version=f"meshgen {__version__}")
    parser.add_argument("-v", "--verbose", action="store_true",
                        help="also show what libraries warn about (numpy, trimesh, ...)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name in COMMANDS:
        importlib.import_module(name).register(sub)
    parser.set_defaults(commands=sub.choices)
    return parser


class _Warnings:
    """Python warnings while a command runs: logged (shown at --verbose), never printed raw."""

    def __init__(self, verbose: bool) -> None:
        self.verbose = verbose

    def __enter__(self) -> None:
        self.context = warnings.catch_warnings()
        self.context.__enter__()
        warnings.simplefilter("default")
        warnings.showwarning = self.show
        self.handler: logging.Handler | None = None
        if self.verbose and not _log().handlers:
            import logging

            self.handler = logging.StreamHandler(sys.stderr)
            self.handler.setFormatter(logging.Formatter("meshgen: %(message)s"))
            _log().addHandler(self.handler)
            _log().setLevel(logging.INFO)

    def __exit__(self, *exc: object) -> None:
        if self.handler is not None:
            _log().removeHandler(self.handler)
        self.context.__exit__(*exc)

    @staticmethod
    def show(message: Warning | str, category: type[Warning], filename: str, lineno: int,
             file: object = None, line: str | None = None) -> None:
        origin = os.path.basename(filename)
        _log().info("%s from %s:%d: %s", category.__name__, origin, lineno, message)


def _command_parser(args: argparse.Namespace, parser: _Parser) -> _Parser:
    """The parser of the command given (its options are the ones to suggest from)."""
    commands = getattr(args, "commands", None) or {}
    chosen = commands.get(getattr(args, "command", None))
    if not isinstance(chosen, _Parser):
        return parser
    while True:  # down to the sub-command given (`scene demos`)
        inner = [a.choices.get(getattr(args, a.dest, None)) for a in chosen._actions
                 if isinstance(a, argparse._SubParsersAction)]
        if not inner or not isinstance(inner[0], _Parser):
            return chosen
        chosen = inner[0]


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit code (0 ok, 1 failure, 2 usage error)."""
    if list(sys.argv[1:] if argv is None else argv) == ["--version"]:
        # what the parser's --version action prints, without importing every command
        print(f"meshgen {__version__}")
        return 0
    _printable_streams()
    parser = build_parser()
    words = list(sys.argv[1:] if argv is None else argv)
    # (known before parsing, so that warnings while parsing are handled the same way)
    with _Warnings(verbose=words[:1] in (["-v"], ["--verbose"])):
        return _main(parser, words)


def _printable_streams() -> None:
    """Let stdout (and stderr, where it is not so already) print any file name: one whose
    bytes are not UTF-8 (lone surrogates, as Python decodes it) is printed with backslash
    escapes, as Python's own stderr does, instead of failing the command with
    UnicodeEncodeError after its work is done."""
    for stream in (sys.stdout, sys.stderr):
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None and getattr(stream, "errors", None) == "strict":
            with contextlib.suppress(Exception):  # (a stream that cannot change: left alone)
                reconfigure(errors="backslashreplace")


def command() -> int:
    """The `meshgen` command (its console script, `python -m meshgen`): main(), then ready
    to exit. What is garbage is collected once, and the rest is frozen (gc.freeze), so that
    Python's shutdown does not walk, one by one, every object the command's imports made:
    with numpy, pyarrow and pygltflib loaded that walk took 72-102 ms of each exit, and
    now 45 ms (collection and shutdown); atexit handlers and finalizers still run.
    """
    try:
        return main()
    finally:
        import gc

        gc.collect()
        gc.freeze()


def _main(parser: _Parser, argv: Sequence[str] | None) -> int:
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
                _command_parser(args, parser).error(
                    f"unrecognized arguments: {' '.join(extra)}")
        if not getattr(args, "func", None):
            parser.print_help(sys.stderr)
            parser.error("no command given; choose one of the commands above")
        return int(args.func(args) or 0)
    except UsageError as exc:
        print(str(exc), file=sys.stderr)
        return 2
    except ParameterError as exc:
        print(f"meshgen: error: {cut_long_words(str(exc))}", file=sys.stderr)
        return 2
    except MeshgenError as exc:
        print(f"meshgen: error: {cut_long_words(str(exc))}", file=sys.stderr)
        return 1
    except BrokenPipeError:
        # the reader went away (`meshgen scene info x.xml | head`): stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0
    except KeyboardInterrupt as exc:  # Ctrl-C 130; SIGTERM (cli._batch.Terminated) 143
        print("meshgen: interrupted", file=sys.stderr)
        return getattr(exc, "exit_code", 130)
    except OSError as exc:
        print(f"meshgen: error: {cut_long_words(str(exc))}", file=sys.stderr)
        return 1
    except MemoryError:  # (a mesh too big for this machine, or for a ulimit: not a bug)
        print("meshgen: error: out of memory: the input is too big for the memory this "
              "command may use", file=sys.stderr)
        return 1
    except Exception as exc:  # a bug of ours: still one line, the traceback on request
        if os.environ.get("MESHGEN_DEBUG"):
            raise
        print(
            f"meshgen: internal error: {type(exc).__name__}: {cut_long_words(str(exc))} "
            "(set MESHGEN_DEBUG=1 for the traceback, and please report it)",
            file=sys.stderr,
        )
        return 1
