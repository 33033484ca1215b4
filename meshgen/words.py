"""Counts in messages for people: `1 hole`, `2 holes`, `1,234 vertices` (one rule for the
command line, the pipeline's notes and the validation reports); and text from files, as a
terminal may show it (`printable`)."""

from __future__ import annotations


def plural(count: int, noun: str, many: str | None = None) -> str:
    """`count` with `noun` in the right number (`many` when it is not noun + s), the count
    with thousands separators."""
    return f"{count:,} {noun if count == 1 else (many or noun + 's')}"


def printable(text: str, keep: str = "") -> str:
    """`text` with the characters that can drive a terminal or hide what a line says
    written as escapes: controls (a newline, an escape: \\n, \\x1b), format characters
    (a bidi override: \\u202e; but the zero-width joiners of Persian names and emoji),
    line and paragraph separators, and lone surrogates. A file name or an error from a
    file, printed, can then neither drive the terminal nor forge lines of output; spaces
    of every script are left as they are. The characters in `keep` are left too."""
    if text.isprintable():
        return text
    import unicodedata

    return "".join(_escape(c) if c not in keep and c not in _JOINERS
                   and unicodedata.category(c) in _HIDDEN else c for c in text)


#: the categories escaped: controls, format characters, line and paragraph separators,
#: surrogates
_HIDDEN = frozenset({"Cc", "Cf", "Zl", "Zp", "Cs"})
#: the zero-width non-joiner and joiner: format characters, but parts of names in Persian
#: and of emoji sequences, which drive no terminal
_JOINERS = "\u200c\u200d"


def _escape(c: str) -> str:
    code = ord(c)
    named = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}.get(c)
    return named or (f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}" if code < 0x10000
                     else f"\\U{code:08x}")


def is_utf8(text: str) -> bool:
    """Whether `text` can be written as UTF-8: a file name whose bytes are not UTF-8 holds
    lone surrogates, as Python decodes it, and cannot."""
    try:
        text.encode("utf-8")
        return True
    except UnicodeEncodeError:
        return False
