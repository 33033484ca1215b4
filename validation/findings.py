"""What a check reports: `Finding` (code, severity, message, elements) and the table of codes."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from enum import IntEnum
from typing import Any

import numpy as np

#: how many offending elements a finding lists by index
SAMPLE_SIZE = 10


class Severity(IntEnum):
    """Severities numbered as the Khronos glTF-Validator numbers them (0 is the worst)."""

    ERROR = 0
    WARNING = 1
    INFO = 2
    HINT = 3

    @property
    def label(self) -> str:
        """Lower-case name: "error", "warning", "info", "hint"."""
        return self.name.lower()

    @classmethod
    def parse(cls, value: str | int | Severity) -> Severity:
        """A severity from its name ("error") or number (0)."""
        if isinstance(value, Severity):
            return value
        if isinstance(value, str):
            try:
                return cls[value.upper()]
            except KeyError:
                raise ValueError(f"unknown severity {value!r}") from None
        return cls(int(value))


@dataclass(frozen=True)
class Code:
    """One kind of finding: its stable code, usual severity, what it counts, and why it matters."""

    code: str
    severity: Severity
    element: str
    summary: str


_CODES = [
    # the file
    Code("UNREADABLE", Severity.ERROR, "file",
         "the file could not be read (missing, corrupt, of an unknown format): nothing in "
         "it was checked"),
    # welded topology
    Code("BOUNDARY_EDGES", Severity.ERROR, "edge",
         "edges used by one triangle only: the surface has holes (info when the mesh is "
         "expected to be open)"),
    Code("NON_MANIFOLD_EDGES", Severity.ERROR, "edge",
         "edges shared by three or more triangles (fins, internal walls)"),
    Code("NON_MANIFOLD_VERTICES", Severity.ERROR, "vertex",
         "vertices whose triangles do not form one fan (surfaces touching at a point)"),
    Code("INCONSISTENT_WINDING", Severity.ERROR, "edge",
         "edges whose two triangles run through them in the same direction (a flipped "
         "neighbour)"),
    Code("INWARD_FACING", Severity.ERROR, "component",
         "closed shells whose signed volume is negative: the triangles face inwards"),
    Code("COMPONENTS", Severity.INFO, "component",
         "the mesh is made of several edge-connected pieces"),
    # render topology and geometry
    Code("EMPTY_MESH", Severity.ERROR, "mesh", "the mesh has no triangles"),
    Code("NON_FINITE_POSITIONS", Severity.ERROR, "vertex", "positions that are NaN or infinite"),
    Code("NON_FINITE_NORMALS", Severity.ERROR, "vertex", "normals that are NaN or infinite"),
    Code("NON_FINITE_UVS", Severity.ERROR, "vertex",
         "texture coordinates that are NaN or infinite"),
    Code("NORMALS_NOT_UNIT", Severity.ERROR, "vertex",
         "normals whose length is not 1 (shading comes out too bright, too dark or black)"),
    Code("NORMALS_DISAGREE", Severity.ERROR, "vertex",
         "normals that point away from a triangle they belong to (over the error angle)"),
    Code("NORMALS_DEVIATE", Severity.WARNING, "vertex",
         "normals nearly in the plane of a triangle they belong to (over the warning angle)"),
    Code("DEGENERATE_TRIANGLES", Severity.WARNING, "triangle",
         "triangles of zero area at the weld tolerance (collapsed or collinear corners)"),
    Code("DUPLICATE_TRIANGLES", Severity.ERROR, "triangle",
         "triangles that repeat an earlier one (same corners, same winding): z-fighting"),
    Code("DOUBLE_SIDED_TRIANGLES", Severity.INFO, "triangle",
         "triangles with a back-to-back twin (same corners, opposite winding): a two-sided "
         "sheet"),
    Code("UNREFERENCED_VERTICES", Severity.WARNING, "vertex",
         "vertices no triangle uses"),
    Code("NO_NORMALS", Severity.INFO, "mesh", "the mesh carries no normals"),
    Code("NO_UVS", Severity.INFO, "mesh", "the mesh carries no texture coordinates"),
    Code("UVS_OUT_OF_RANGE", Severity.INFO, "vertex",
         "texture coordinates outside [0, 1] (fine when the texture repeats)"),
    Code("UV_WINDING_FLIPPED", Severity.WARNING, "triangle",
         "triangles whose texture-space winding is opposite to the rest of the mesh "
         "(the image is mirrored on them)"),
    Code("UV_MIRRORED", Severity.INFO, "mesh",
         "the texture-space winding of most triangles is clockwise: the image appears "
         "mirrored (a v measured from the top?)"),
    Code("SEAMS", Severity.INFO, "edge",
         "edges where the render mesh is split (UV seams, hard normals)"),
]

CODES: dict[str, Code] = {c.code: c for c in _CODES}


def _plain(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


@dataclass(frozen=True)
class Finding:
    """One problem (or fact) found in a mesh.

    code: a stable identifier from CODES; severity: a Severity; count: how many elements
    are affected; element: what is counted ("vertex", "triangle", "edge", "component",
    "mesh"); sample: the first few offending elements — indices, or [i, j] render-vertex
    pairs for edges; details: extra numbers for reports (JSON-safe).
    """

    code: str
    severity: Severity
    message: str
    count: int = 1
    element: str = "mesh"
    sample: list = field(default_factory=list)
    details: dict = field(default_factory=dict)

    def pointer(self, mesh_index: int) -> str:
        """A JSON pointer to the mesh, and to the first offending element when there is one."""
        base = f"/meshes/{mesh_index}"
        if not self.sample or self.element == "mesh":
            return base
        first = self.sample[0]
        if isinstance(first, (list, tuple)):
            return f"{base}/{self.element}s/{'-'.join(str(i) for i in first)}"
        return f"{base}/{self.element}s/{first}"

    def to_dict(self) -> dict:
        """The finding as plain JSON-safe values."""
        return {
            "code": self.code,
            "severity": self.severity.label,
            "message": self.message,
            "count": int(self.count),
            "element": self.element,
            "sample": _plain(self.sample),
            "details": _plain(self.details),
        }


def make(
    code: str,
    message: str,
    *,
    count: int = 1,
    sample: Sequence | np.ndarray = (),
    severity: Severity | None = None,
    details: dict | None = None,
) -> Finding:
    """A Finding for `code` with its table severity and element unless told otherwise."""
    spec = CODES[code]
    items = _plain(np.asarray(sample)[:SAMPLE_SIZE]) if len(sample) else []
    return Finding(
        code=code,
        severity=spec.severity if severity is None else severity,
        message=message,
        count=int(count),
        element=spec.element,
        sample=items,
        details=dict(details or {}),
    )
