"""Counts in messages for people: `1 hole`, `2 holes`, `1,234 vertices` (one rule for the
command line, the pipeline's notes and the validation reports)."""

from __future__ import annotations


def plural(count: int, noun: str, many: str | None = None) -> str:
    """`count` with `noun` in the right number (`many` when it is not noun + s), the count
    with thousands separators."""
    return f"{count:,} {noun if count == 1 else (many or noun + 's')}"
