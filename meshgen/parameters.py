"""Generator parameters: the checks every generator (shapes, Bezier) applies, and the vertex cap."""

from __future__ import annotations

import math
import numbers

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


def budget(vertices: int, max_vertices: int | None) -> None:
    """Refuse a mesh whose vertex count is over the cap, before anything is allocated."""
    cap = MAX_VERTICES if max_vertices is None else int(max_vertices)
    if cap < 1:
        raise ParameterError(f"max_vertices must be at least 1, got {max_vertices!r}")
    if vertices > cap:
        raise ParameterError(
            f"the mesh would have {vertices:,} vertices, over the cap of {cap:,} "
            "(raise the cap with --max-vertices, or max_vertices= from Python)"
        )
