"""What a scene's `<!-- generator ... -->` comments mean: which primitive, which mesh.

The reader uses `course_mesh` (meshgen's own parser of course calls) to make missing
model files unless the caller passes another generator; the demos build their meshes
in memory with it.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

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


__all__ = ["KNOWN_PRIMITIVES", "course_mesh", "guess_primitive"]
