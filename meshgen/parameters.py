"""Generator parameters: the checks every generator (shapes, Bezier) applies, and the vertex cap."""

from __future__ import annotations

import math
import numbers
import os

from meshgen.errors import ParameterError

#: Largest size or radius: sums of a few of them must stay finite in float32 (max 3.4e38).
MAX_SIZE = 1e36

#: Default cap on the vertices one generator call may produce (adjustable per call).
MAX_VERTICES = 50_000_000


def positive(name: str, value: float) -> float:
    """`value` as a float, refused unless it is a finite number > 0."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterError(f"{name} must be a number, got {value!r}")
    number = float(value)
    if not math.isfinite(number) or number <= 0:
        raise ParameterError(f"{name} must be a finite number > 0, got {value!r}")
    if number > MAX_SIZE:
        raise ParameterError(
            f"{name} must be at most {MAX_SIZE:g} (positions are float32), got {value!r}"
        )
    return number


def count(name: str, value: int, minimum: int) -> int:
    """`value` as an int, refused unless it is a whole number >= `minimum`."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterError(f"{name} must be a whole number, got {value!r}")
    if isinstance(value, float) and (not math.isfinite(value) or not value.is_integer()):
        raise ParameterError(f"{name} must be a whole number, got {value!r}")
    number = int(value)
    if number < minimum:
        raise ParameterError(f"{name} must be at least {minimum}, got {value!r}")
    return number


#: Bytes of one vertex's arrays: positions, normals (3 float32 each) and uvs (2 float32),
#: plus about two uint32 triangles per vertex on a grid (2 * 12).
BYTES_PER_VERTEX = 12 + 12 + 8 + 2 * 12

#: Peak memory of generating and writing a mesh, as a multiple of its arrays: measured
#: with `time -v` for a 1,000,000-vertex sphere written as .3d (485 MB peak for 56 MB of
#: arrays, including the interpreter); .glb needs about half of that.
WORKING_FACTOR = 8


def available_memory() -> int | None:
    """Bytes of memory available to a new allocation (Linux MemAvailable), or None if unknown."""
    try:
        with open("/proc/meminfo", encoding="ascii") as handle:
            for line in handle:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


def budget(vertices: int, max_vertices: int | None) -> None:
    """Refuse a mesh over the vertex cap, or too large for the memory, before allocating.

    Under the default cap the whole run (arrays times WORKING_FACTOR) must fit in the
    available memory; a cap given explicitly (--max-vertices) accepts that risk, and then
    only the arrays themselves must fit (docs/safety.md, Generators).
    """
    cap = MAX_VERTICES if max_vertices is None else int(max_vertices)
    if cap < 1:
        raise ParameterError(f"max_vertices must be at least 1, got {max_vertices!r}")
    if vertices > cap:
        raise ParameterError(
            f"the mesh would have {vertices:,} vertices, over the cap of {cap:,} "
            "(raise the cap with --max-vertices, or max_vertices= from Python)"
        )
    free = available_memory()
    if free is None:
        return
    arrays = vertices * BYTES_PER_VERTEX
    if max_vertices is None and arrays * WORKING_FACTOR > free:
        raise ParameterError(
            f"the mesh would have {vertices:,} vertices and need about "
            f"{arrays * WORKING_FACTOR / 1e9:.1f} GB to generate and write, more than the "
            f"{free / 1e9:.1f} GB of memory available; to try anyway, give the cap "
            f"explicitly with --max-vertices {vertices} (max_vertices= from Python)"
        )
    if arrays > free:
        raise ParameterError(
            f"the mesh's arrays alone would need {arrays / 1e9:.1f} GB ({vertices:,} vertices), "
            f"more than the {free / 1e9:.1f} GB of memory available"
        )


