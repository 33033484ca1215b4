"""The one check every writer makes before it writes: no NaN or infinite value in a mesh."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from meshgen.errors import MeshgenError
from meshgen.mesh import Mesh


def require_finite(mesh: Mesh, path: str | Path | None, kind: str) -> None:
    """Refuse a mesh with a NaN or infinite position, normal or uv; `kind` names the file
    type in the message ("an .obj file cannot hold NaN or infinity")."""
    for label in ("positions", "normals", "uvs"):
        array = getattr(mesh, label)
        if array is None or array.size == 0:
            continue
        if np.isfinite(array.min()) and np.isfinite(array.max()):  # NaN and inf reach these
            continue
        row = int(np.flatnonzero(~np.isfinite(array).all(axis=1))[0])
        raise MeshgenError(
            f"{label}[{row}] is {array[row].tolist()}: {kind} file cannot hold NaN or infinity",
            file=path,
        )
