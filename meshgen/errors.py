"""The project's one exception type: every bad input ends up as a MeshgenError."""

from __future__ import annotations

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
