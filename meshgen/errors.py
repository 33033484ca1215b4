"""The project's one exception type: every bad input ends up as a MeshgenError; and the
warnings that name a place in a file, grouped when one repeats (`group_warnings`)."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path


class MeshgenError(Exception):
    """A bad input or an impossible request, named by file, line and element where known."""

    def __init__(
        self,
        message: str,
        *,
        file: str | Path | None = None,
        line: int | None = None,
        element: str | None = None,
    ) -> None:
        self.message = message
        self.file = None if file is None else str(file)
        self.line = line
        self.element = element
        super().__init__(self.__str__())

    def __str__(self) -> str:
        where = []
        if self.file is not None:
            where.append(self.file if self.line is None else f"{self.file}:{self.line}")
        elif self.line is not None:
            where.append(f"line {self.line}")
        if self.element is not None:
            where.append(f"<{self.element}>")
        prefix = " ".join(where)
        return f"{prefix}: {self.message}" if prefix else self.message


class ParameterError(MeshgenError, ValueError):
    """An impossible parameter given to a generator or a command (a usage error)."""


class LocatedWarning(str):
    """A warning's text ("file:line <element>: message") that keeps its parts, so that the
    same warning on many lines of one file can be shown once (`group_warnings`)."""

    message: str
    file: str | None
    line: int | None
    element: str | None

    def __new__(cls, message: str, *, file: str | Path | None = None, line: int | None = None,
                element: str | None = None) -> LocatedWarning:
        text = str(MeshgenError(message, file=file, line=line, element=element))
        self = super().__new__(cls, text)
        self.message = message
        self.file = None if file is None else str(file)
        self.line = line
        self.element = element
        return self

    def __reduce__(self) -> tuple:
        # keyword-only arguments: rebuilt through a function (warnings cross processes
        # in a batch)
        return (_located, (self.message, self.file, self.line, self.element))


def _located(message: str, file: str | None, line: int | None,
             element: str | None) -> LocatedWarning:
    return LocatedWarning(message, file=file, line=line, element=element)


#: how many line numbers a grouped warning lists before "and N more"
LINES_SHOWN = 5


def group_warnings(warnings: Iterable[str], lines_shown: int = LINES_SHOWN) -> list[str]:
    """The warnings to show, each different one once, in the order they first came.

    A LocatedWarning repeated on several lines of one file (the same element and message:
    26 `<colour>` lines) becomes one "file <element>: message (26 times, lines 5, 16, 25,
    34, 45 and 21 more)"; other repeated texts get "(3 times)". A warning seen once is
    shown as it is.
    """
    groups: dict[object, list[str]] = {}
    for warning in warnings:
        if isinstance(warning, LocatedWarning) and warning.line is not None:
            key: object = (warning.file, warning.element, warning.message)
        else:
            key = str(warning)
        groups.setdefault(key, []).append(warning)
    shown = []
    for same in groups.values():
        first = same[0]
        if len(same) == 1:
            shown.append(str(first))
        elif isinstance(first, LocatedWarning) and first.line is not None:
            lines = sorted(dict.fromkeys(w.line for w in same))  # type: ignore[attr-defined]
            listed = ", ".join(str(n) for n in lines[:lines_shown])
            more = f" and {len(lines) - lines_shown} more" if len(lines) > lines_shown else ""
            word = "line" if len(lines) == 1 else "lines"
            where = str(MeshgenError(first.message, file=first.file, element=first.element))
            shown.append(f"{where} ({len(same)} times, {word} {listed}{more})")
        else:
            shown.append(f"{first} ({len(same)} times)")
    return shown
