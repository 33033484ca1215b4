"""What a scene's `<!-- generator ... -->` comments mean: which model, which primitive, which mesh.

The reader uses `course_mesh` (meshgen's own parser of course calls) to make missing
model files unless the caller passes another generator; the demos build their meshes
in memory with it.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

from meshgen.scenes._xml import Comment, Element

from meshgen.course import course_mesh

#: Primitive names a course generator comment may start with.
KNOWN_PRIMITIVES = ("plane", "box", "sphere", "cone", "cylinder", "torus", "patch", "bezier")

_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")


def guess_primitive(args: Sequence[str], output: str) -> str | None:
    """For a call that names no primitive (`generator 2 3 box_test.3d`), the primitive the
    output file's name starts with, if any."""
    if not args or not _NUMBER.fullmatch(args[0]):
        return None
    stem = Path(output).stem.lower()
    for primitive in KNOWN_PRIMITIVES:
        if stem.startswith(primitive):
            return primitive
    return None


def generator_comment(
    el: Element, file: str, siblings: list[Element | Comment]
) -> tuple[str, ...] | None:
    """The generator call of a model: from a comment inside it, a comment on its line
    after it, or a comment among its siblings naming its file."""
    def parse(comment: Comment) -> list[str] | None:
        tokens = comment.text.split()
        if len(tokens) >= 2 and tokens[0].lower() == "generator":
            return tokens[1:]
        return None

    for child in el.children:
        if isinstance(child, Comment) and (tokens := parse(child)):
            return tuple(tokens[:-1])
    index = next(i for i, s in enumerate(siblings) if s is el)
    for item in siblings[index + 1:]:
        if isinstance(item, Element):
            break
        tokens = parse(item)
        if tokens and (item.line == el.line or Path(tokens[-1]).name == Path(file).name):
            return tuple(tokens[:-1])
    for item in siblings:
        if isinstance(item, Comment):
            tokens = parse(item)
            if tokens and Path(tokens[-1]).name == Path(file).name:
                return tuple(tokens[:-1])
    return None


__all__ = ["KNOWN_PRIMITIVES", "course_mesh", "generator_comment", "guess_primitive"]
