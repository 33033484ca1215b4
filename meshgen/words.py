"""Counts in messages for people: `1 hole`, `2 holes`, `1,234 vertices` (one rule for the
command line, the pipeline's notes and the validation reports); and text from files, as a
terminal may show it (`printable`)."""

from __future__ import annotations


def plural(count: int, noun: str, many: str | None = None) -> str:
    """`count` with `noun` in the right number (`many` when it is not noun + s), the count
    with thousands separators."""
    return f"{count:,} {noun if count == 1 else (many or noun + 's')}"


def printable(text: str, keep: str = "") -> str:
    """`text` with every character Python does not call printable (controls such as a
    newline or an escape, format characters such as a bidi override, separators other
    than the space) written as an escape, \\n, \\x1b or \\u202e: a file name or an error
    from a file, printed, can then neither drive the terminal nor forge lines of output.
    The characters in `keep` (a message's own newlines, say) are left as they are."""
    if text.isprintable():
        return text
    keep = keep + _JOINERS
    return "".join(c if c.isprintable() or c == " " or c in keep else _escape(c)
                   for c in text)


#: the zero-width non-joiner and joiner: format characters, but parts of names in Persian
#: and of emoji sequences, which drive no terminal
_JOINERS = "\u200c\u200d"


def _escape(c: str) -> str:
    code = ord(c)
    named = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}.get(c)
    return named or (f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}" if code < 0x10000
                     else f"\\U{code:08x}")
