"""Shared by the hostile-input tests: a small ASCII PLY, and the check that a read is refused."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

from meshgen.errors import MeshgenError

PLY_HEADER = """ply
format ascii 1.0
element vertex {n}
property float x
property float y
property float z
element face 1
property list uchar int vertex_indices
end_header
"""
PLY_BODY = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
#: a valid one-triangle ASCII PLY
ASCII_PLY = (PLY_HEADER.format(n=3) + PLY_BODY).encode()


def refused(read: Callable[[Path], object], path: Path, *expected: str,
            line: int | None = None) -> MeshgenError:
    """The MeshgenError `read(path)` raises; it must name `path` and hold every `expected`
    piece (and `line`, when given), and show no usd-core C++ context."""
    with pytest.raises(MeshgenError) as caught:
        read(path)
    text = str(caught.value)
    assert str(path) in text
    if line is not None:
        assert caught.value.line == line, text
    for piece in expected:
        assert piece in text, text
    assert "pxrInternal" not in text and ".cpp" not in text
    return caught.value
