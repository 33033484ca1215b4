"""Reading one scene element: its attributes' values (numbers as C's atof reads them, booleans,
vectors, colours) and the errors and warnings that name the file, line and element.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence

from meshgen.scenes._xml import Comment, Element
from meshgen.scenes.dialects import Table
from meshgen.scenes.model import Color
from meshgen.scenes.transforms import Source

from meshgen.errors import LocatedWarning, MeshgenError

_NUMBER = re.compile(r"\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*")
TRUE = ("true", "1", "yes")
FALSE = ("false", "0", "no")

#: {meaning: (attribute name as written, value)}
Attributes = dict[str, tuple[str, str]]


def _line(el: Element | Comment | None) -> int | None:
    return el.line if el is not None else None


def _tag(el: Element | Comment | None, tag: str | None) -> str | None:
    return tag or (el.tag if isinstance(el, Element) else None)


class ElementReader:
    """Messages about the elements of one file, collected warnings, attribute values."""

    def __init__(self, file: str) -> None:
        self.file = file
        self.warnings: list[str] = []

    # -- messages ----------------------------------------------------------------------
    def source(self, el: Element) -> Source:
        """Where `el` is, for the objects made from it."""
        return Source(self.file, el.line, el.tag)

    def error(self, el: Element | Comment | None, message: str, tag: str | None = None) -> (
        MeshgenError
    ):
        """The error about `el` (to raise), naming file, line and element."""
        return MeshgenError(message, file=self.file, line=_line(el), element=_tag(el, tag))

    def warn(self, el: Element | Comment | None, message: str, tag: str | None = None) -> None:
        """Add a warning about `el` (each text once), naming file, line and element."""
        text = LocatedWarning(message, file=self.file, line=_line(el), element=_tag(el, tag))
        if text not in self.warnings:
            self.warnings.append(text)

    # -- attribute values ----------------------------------------------------------------
    def attributes(self, el: Element, table: Table) -> Attributes:
        """{meaning: (attribute name, value)}; unknown attributes warned about and ignored."""
        out: Attributes = {}
        notes: list[str] = []
        for name, value in el.attrib.items():
            if name == "name":
                continue
            if name not in table:
                self.warn(el, f"unknown attribute {name}={value!r} ignored")
                continue
            meaning, note = table[name]
            if meaning in out:
                raise self.error(
                    el, f"{out[meaning][0]}= and {name}= both give the same value; keep one"
                )
            out[meaning] = (name, value)
            if note and note not in notes:
                notes.append(note)
        for note in notes:
            self.warn(el, note)
        return out

    def number(self, el: Element, name: str, value: str) -> float:
        """The number in an attribute; a number followed by junk ('2..275', a typo in a
        real course file) is read as its leading number, as C's atof in the course's
        engines reads it, with a warning; no number at all is an error."""
        if _NUMBER.fullmatch(value):
            result = float(value)
        else:
            prefix = _NUMBER.match(value)
            if prefix is None:
                raise self.error(el, f"{name}={value!r} is not a number")
            result = float(prefix.group())
            self.warn(
                el,
                f"{name}={value!r} is not a number; read as {result:g}, its leading number "
                "(as C's atof in the course's engines reads it)",
            )
        if not math.isfinite(result):
            raise self.error(el, f"{name}={value!r} is not a finite number")
        return result

    def get(self, el: Element, attrs: Attributes, key: str, default: float) -> float:
        """The number of meaning `key`, or `default` when not given."""
        if key not in attrs:
            return default
        name, value = attrs[key]
        return self.number(el, name, value)

    def boolean(self, el: Element, name: str, value: str) -> bool:
        """true/1/yes or false/0/no (any case); anything else is an error."""
        text = value.strip().lower()
        if text in TRUE:
            return True
        if text in FALSE:
            return False
        raise self.error(el, f"{name}={value!r} is not true or false")

    def vector(
        self, el: Element, attrs: Attributes, prefix: str, default: float
    ) -> tuple[float, float, float]:
        """The three numbers `prefix`x, y, z, each `default` when not given."""
        return (
            self.get(el, attrs, f"{prefix}x", default),
            self.get(el, attrs, f"{prefix}y", default),
            self.get(el, attrs, f"{prefix}z", default),
        )

    def colour(
        self, el: Element, attrs: Attributes, meaning: str, default: Color,
        scale: float = 1.0,
    ) -> tuple[Color, bool]:
        """(colour, given): a colour from `meaning0..2` attributes, clamped to [0, 1]."""
        keys = [f"{meaning}{i}" for i in range(3)]
        if not any(key in attrs for key in keys):
            return default, False
        values = [self.get(el, attrs, key, 0.0) / scale for key in keys]
        return self.clamped(el, meaning, values), True

    def clamped(self, el: Element, what: str, values: Sequence[float]) -> Color:
        """The colour clamped to [0, 1], with a warning when it was outside."""
        if any(v < 0.0 or v > 1.0 for v in values):
            shown = ", ".join(f"{v:g}" for v in values)
            self.warn(el, f"{what} colour ({shown}) is outside 0..1; clamped (OpenGL clamps too)")
        r, g, b = (min(max(v, 0.0), 1.0) for v in values)
        return (r, g, b)
