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


def _call(comment: Comment) -> list[str] | None:
    """The words after `generator` in a generator comment (None for any other comment)."""
    tokens = comment.text.split()
    if len(tokens) >= 2 and tokens[0].lower() == "generator":
        return tokens[1:]
    return None


class Siblings:
    """The children of one element, indexed once so that finding each model's generator
    comment among n siblings costs O(1) on average, not O(n) (a scene read stays linear)."""

    def __init__(self, children: list[Element | Comment]) -> None:
        self.children = children
        self.index = {id(child): i for i, child in enumerate(children)}
        #: the first sibling comment naming each output file name, by that name
        self.by_file: dict[str, list[str]] = {}
        for child in children:
            if isinstance(child, Comment) and (tokens := _call(child)):
                self.by_file.setdefault(Path(tokens[-1]).name, tokens)


def generator_comment(
    el: Element, file: str, siblings: list[Element | Comment] | Siblings
) -> tuple[str, ...] | None:
    """The generator call of a model: from a comment inside it, a comment on its line
    after it, or a comment among its siblings naming its file."""
    if not isinstance(siblings, Siblings):
        siblings = Siblings(siblings)
    for child in el.children:
        if isinstance(child, Comment) and (tokens := _call(child)):
            return tuple(tokens[:-1])
    children = siblings.children
    for at in range(siblings.index[id(el)] + 1, len(children)):  # (a slice would copy)
        item = children[at]
        if isinstance(item, Element):
            break
        tokens = _call(item)
        if tokens and (item.line == el.line or Path(tokens[-1]).name == Path(file).name):
            return tuple(tokens[:-1])
    tokens = siblings.by_file.get(Path(file).name)
    return None if tokens is None else tuple(tokens[:-1])


__all__ = ["KNOWN_PRIMITIVES", "course_mesh", "Siblings", "generator_comment",
           "guess_primitive"]
