"""Vectorized decimal text <-> NumPy numbers: float32 written in the fewest digits, read exactly.

Writing: each float32 gets the fewest significant digits (1 to 9) that read back, through a
correctly rounded decimal -> float64 -> float32 conversion, to the identical float32. The
digits are found for the whole array at once by a per-element binary search on the digit
count, and rendered into a byte matrix, so no Python code runs per number (values whose
decimal exponent is outside [-14, 22], where powers of ten stop being exact float64 values,
are the rare exception and go through `%.Ng`). The notation is positional, switching to
`d.ddde-07` below 1e-4 and from 1e16 up; whole numbers print without a point ("1", "-0").

Reading: simple tokens ([+-]digits[.digits], at most 15 digits) are decoded by gathering
each token's bytes into a right-aligned matrix and combining the digits with exact float64
arithmetic (the mantissa is an exact integer below 2**53, so m / 10**f is correctly
rounded, like Python's float()). Anything else (exponents, long mantissas) goes through a
strict decimal regex and float(), token by token.
"""

from __future__ import annotations

import os
import re
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from numpy.lib.stride_tricks import as_strided

# exact float64 powers of ten: 10**k is exactly representable for 0 <= k <= 22
_POW10 = np.array([10.0**k for k in range(23)])
_POW10_INT = np.array([10**k for k in range(20)], dtype=np.uint64)
_ZERO = ord("0")
_CHUNK = 1 << 16

_FLOAT_RE = re.compile(rb"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
_INT_RE = re.compile(rb"\+?[0-9]+")


# -- writing ------------------------------------------------------------------------------


_LOG10_2 = 0.30102999566398120


def _shortest_digits(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per float32 value: the integer mantissa m and exponent k with |value| = m / 10**k.

    m has at most 9 digits and no trailing zeros (m = 0 for zeros); m / 10**k, rounded to
    float64 and then to float32, is the value again.
    """
    x32 = np.abs(values)
    x = x32.astype(np.float64)
    with np.errstate(divide="ignore"):
        e10 = np.floor(np.log10(x))  # exact except at exact powers of ten (then one low)
    fast = (e10 >= -14) & (e10 <= 21)  # where 10**|k| stays exact; excludes zero
    e10 = np.where(fast, e10, 0.0).astype(np.int32)
    # enough digits for sure: the last digit's step 10**(e10-p+1) is at most one ulp
    biased = (x32.view(np.uint32) >> 23).astype(np.int32)
    ulp10 = np.floor((biased - 150) * _LOG10_2).astype(np.int32)
    sure = np.clip(e10 + 1 - ulp10, 1, 9)
    with np.errstate(invalid="ignore", over="ignore"):
        m, k, ok = _candidate(x, x32, sure, e10)
        ok &= fast
        miss = np.flatnonzero(fast & ~ok)
        if miss.size:  # below a power of two the interval is half as wide: one more digit
            sure[miss] = np.minimum(sure[miss] + 1, 9)
            cm, ck, cok = _candidate(x[miss], x32[miss], sure[miss], e10[miss])
            m[miss], k[miss], ok[miss] = cm, ck, cok
        # fewer digits work when the value happens to sit near a short decimal: one less
        # (about half the values), two less (few), then a binary search (0.5, 0.001, ...)
        cm, ck, good = _candidate(x, x32, sure - 1, e10)
        good &= ok & (sure > 1)
        m = np.where(good, cm, m)
        k = np.where(good, ck, k)
        live = np.flatnonzero(good & (sure > 2))
        if live.size:
            xs, x32s, e10s = x[live], x32[live], e10[live]
            hi = sure[live] - 1
            cm, ck, good = _candidate(xs, x32s, hi - 1, e10s)
            hit = np.flatnonzero(good)
            m[live[hit]], k[live[hit]] = cm[hit], ck[hit]
            hi[hit] -= 1
            lo = np.where(good, 1, hi)
            rest = np.flatnonzero(lo < hi)
            while rest.size:
                mid = (lo[rest] + hi[rest]) // 2
                cm, ck, good = _candidate(xs[rest], x32s[rest], mid, e10s[rest])
                hit = rest[good]
                m[live[hit]], k[live[hit]] = cm[good], ck[good]
                hi[hit] = mid[good]
                lo[rest[~good]] = mid[~good] + 1
                rest = rest[lo[rest] < hi[rest]]
        m = np.where(ok, m, 0.0).astype(np.int64)
        k = np.where(ok, k, 0).astype(np.int64)
    for i in np.flatnonzero(~ok & (x > 0)).tolist():
        m[i], k[i] = _digits_one_by_one(x32[i])
    # drop trailing zeros so that the digit count is the shortest
    trailing = np.flatnonzero((m % 10 == 0) & (m != 0))
    while trailing.size:
        m[trailing] //= 10
        k[trailing] -= 1
        trailing = trailing[m[trailing] % 10 == 0]
    return m, k


def _candidate(
    x: np.ndarray, x32: np.ndarray, digits: np.ndarray, e10: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The `digits`-significant-digit rounding m / 10**k of x (m as float64), and whether
    it reads back to x32.

    10**|k| <= 10**22 is exact, so m / 10**k (or m * 10**-k) is the correctly rounded
    float64 of the decimal, exactly what a reader's strtod gives.
    """
    k = digits - 1 - e10
    if (k >= 0).all():
        scale = _POW10[k]
        m = np.rint(x * scale)
        back = m / scale
    else:
        scale = _POW10[np.abs(k)]
        up = k >= 0
        m = np.rint(np.where(up, x * scale, x / scale))
        back = np.where(up, m / scale, m * scale)
    return m, k, back.astype(np.float32) == x32


def _digits_one_by_one(value: np.float32) -> tuple[int, int]:
    """(m, k) for one value outside the fast range (tiny or huge), via Dragon4 or 9 digits."""
    text = np.format_float_scientific(value, unique=True, trim="-")
    if np.float32(float(text)) != value:  # double rounding through float64: keep 9 digits
        text = f"{float(value):.8e}"
    mantissa, exponent = text.split("e")
    digits = mantissa.replace(".", "")
    return int(digits), (len(digits) - 1) - int(exponent)


def format_floats(values: np.ndarray, columns: int) -> bytes:
    """float32 values (any shape, C order) as text: `columns` per line, ' ' between, '\n' after."""
    flat = np.ascontiguousarray(values, dtype=np.float32).reshape(-1)
    if flat.size == 0:
        return b""
    size = min(_CHUNK - _CHUNK % columns, flat.size)
    buf = np.empty((size, _SLOTS), dtype=np.uint8)
    buf[:] = _TEMPLATE
    rec = buf.reshape(-1).view(_FLOAT_ROW)
    line_end = np.arange(size) % columns == columns - 1
    rec["sep"] = np.where(line_end, ord("\n"), ord(" "))
    parts = [
        _render_floats(flat[start : start + size], buf, rec)
        for start in range(0, flat.size, size)
    ]
    return b"".join(parts)


# Every number is rendered into the same 32 slots, then the slots it does not use are
# dropped: 0 '-' | 1-2 "0." and 3-5 "000" (for 0.000ddd) | 6-14 the digits before the
# point | 15 '.' | 16-24 the digits after it | 25-28 "e+dd" | 29 the separator. Which slots
# a number keeps depends only on its sign, notation, point position and digit count.
_SLOTS = 32
_DP_MIN, _DP_MAX = -3, 9  # positional for 1e-4 <= |x| < 1e9, else d.ddde+XX
_TEMPLATE = np.frombuffer(b"-0.000" + b"0" * 9 + b"." + b"0" * 9 + b"e+00 00", dtype=np.uint8)
_FLOAT_ROW = np.dtype(
    {
        "names": ["ia", "ib", "ic", "fa", "fb", "fc", "esign", "exp", "sep"],
        "formats": ["u1", "V4", "V4", "u1", "V4", "V4", "u1", "V2", "u1"],
        "offsets": [6, 7, 11, 16, 17, 21, 26, 27, 29],
        "itemsize": _SLOTS,
    }
)
_QUAD = np.frombuffer(b"".join(b"%04d" % i for i in range(10000)), dtype="V4")
_PAIR = np.frombuffer(b"".join(b"%02d" % i for i in range(100)), dtype="V2")


def _keep_table() -> np.ndarray:
    """Kept slots per class ((neg*2 + sci) * 13 + dp - _DP_MIN) * 9 + n - 1, as 32-byte rows."""
    span = _DP_MAX - _DP_MIN + 1
    table = np.zeros((2, 2, span, 9, _SLOTS), dtype=bool)
    for neg in (0, 1):
        for sci in (0, 1):
            for i in range(span):
                dp = i + _DP_MIN
                for n in range(1, 10):
                    row = table[neg, sci, i, n - 1]
                    row[0] = neg
                    row[1] = row[2] = dp <= 0
                    row[3 : 3 + max(0, -dp)] = True
                    for j in range(9):
                        row[6 + j] = j < dp
                        row[16 + j] = max(dp, 0) <= j < n
                    row[15] = 1 <= dp < n
                    row[25:29] = sci
                    row[29] = True
    return table.reshape(-1, _SLOTS).view(f"V{_SLOTS}").reshape(-1)


_KEEP = _keep_table()


def _render_floats(chunk: np.ndarray, buf: np.ndarray, rec: np.ndarray) -> bytes:
    count = chunk.size
    buf, rec = buf[:count], rec[:count]
    m, k = _shortest_digits(chunk)
    neg = np.signbit(chunk)
    n = np.maximum(np.searchsorted(_POW10_INT[:10], m.astype(np.uint64), side="right"), 1)
    dp = n - k  # the decimal point sits after `dp` digits (may be <= 0 or > n)
    sci = (dp < _DP_MIN) | (dp > _DP_MAX)
    dpe = np.where(sci, 1, dp)
    left = (m * _POW10_INT[9 - n].astype(np.int64)).astype(np.uint32)  # 9 digits, padded
    head = (left // 100_000_000).astype(np.uint8) + np.uint8(_ZERO)
    mid = _QUAD.take(left // 10_000 % 10_000)
    low = _QUAD.take(left % 10_000)
    rec["ia"] = rec["fa"] = head
    rec["ib"] = rec["fb"] = mid
    rec["ic"] = rec["fc"] = low
    if sci.any():
        which = np.flatnonzero(sci)
        e = dp[which] - 1
        rec["esign"][which] = np.where(e < 0, ord("-"), ord("+"))
        rec["exp"][which] = _PAIR.take(np.abs(e))
    cls = ((neg * 2 + sci) * (_DP_MAX - _DP_MIN + 1) + (dpe - _DP_MIN)) * 9 + (n - 1)
    keep = _KEEP.take(cls).view(bool)
    return np.compress(keep, buf.reshape(-1)).tobytes()


_INT_ROW = np.dtype(
    {"names": ["hi", "mid", "low", "sep"], "formats": ["V2", "V4", "V4", "u1"],
     "offsets": [0, 2, 6, 10], "itemsize": 16}
)


def _int_keep_table() -> np.ndarray:
    table = np.zeros((11, 16), dtype=bool)
    for n in range(1, 11):
        table[n, 10 - n : 11] = True
    return table.view("V16").reshape(-1)


_INT_KEEP = _int_keep_table()


def format_ints(values: np.ndarray, separator: bytes) -> bytes:
    """Integers in [0, 2**32) as decimal text, each followed by `separator` (one byte)."""
    flat = np.ascontiguousarray(values).reshape(-1).astype(np.uint64)
    if flat.size == 0:
        return b""
    size = min(_CHUNK, flat.size)
    buf = np.empty((size, 16), dtype=np.uint8)
    rec = buf.reshape(-1).view(_INT_ROW)
    rec["sep"] = separator[0]
    parts = []
    for start in range(0, flat.size, size):
        chunk = flat[start : start + size]
        count = chunk.size
        r = rec[:count]
        n = np.maximum(np.searchsorted(_POW10_INT, chunk, side="right"), 1)
        r["hi"] = _PAIR.take(chunk // 100_000_000)
        r["mid"] = _QUAD.take(chunk // 10_000 % 10_000)
        r["low"] = _QUAD.take(chunk % 10_000)
        keep = _INT_KEEP.take(n).view(bool)
        parts.append(np.compress(keep, buf[:count].reshape(-1)).tobytes())
    return b"".join(parts)


# -- reading ------------------------------------------------------------------------------


def parse_numbers(
    buf: np.ndarray, starts: np.ndarray | int, ends: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Decode the tokens buf[starts[i]:ends[i]] (7-bit ASCII bytes) as decimal numbers.

    `starts` may be a single int: then the tokens are separated by the one-byte separators
    at `ends`, the first token starting at that offset (this saves building the array).
    Returns (values float64, bad bool, whole bool): `bad` marks tokens that are not a
    decimal number (their value is NaN), `whole` those written as a plain non-negative
    integer (digits only, optional '+').
    """
    count = len(ends)
    values = np.empty(count)
    bad = np.zeros(count, dtype=bool)
    whole = np.zeros(count, dtype=bool)

    def chunk(first: int) -> None:
        last = min(first + _CHUNK, count)
        chunk_ends = ends[first:last]
        if isinstance(starts, (int, np.integer)):
            before = starts if first == 0 else ends[first - 1] + 1
            chunk_starts = np.concatenate([[before], chunk_ends[:-1] + 1])
        else:
            chunk_starts = starts[first:last]
        _parse_chunk(buf, chunk_starts, chunk_ends,
                     values[first:last], bad[first:last], whole[first:last])

    firsts = range(0, count, _CHUNK)
    if len(firsts) < 4:
        for first in firsts:
            chunk(first)
    else:
        # chunks write disjoint slices and NumPy releases the GIL inside each step, so
        # threads share the work across cores
        with ThreadPoolExecutor(max_workers=min(4, os.cpu_count() or 1)) as pool:
            list(pool.map(chunk, firsts))
    return values, bad, whole


_PAD = 16  # tokens of up to 16 characters are decoded in bulk, as two 8-byte words

_ONES = np.uint64(0x0101010101010101)
_HIGH = np.uint64(0x8080808080808080)
_LOW7 = np.uint64(0x7F7F7F7F7F7F7F7F)


def _byte_masks() -> tuple[np.ndarray, ...]:
    """Per token length L: the bytes of each word inside the token, and its first byte's bit."""
    inside = np.zeros((_PAD + 1, 2), dtype=np.uint64)
    first = np.zeros((_PAD + 1, 2), dtype=np.uint64)
    for length in range(_PAD + 1):
        for col in range(_PAD - length, _PAD):
            inside[length, col // 8] |= np.uint64(0xFF << (8 * (col % 8)))
        if length:
            col = _PAD - length
            first[length, col // 8] = np.uint64(0x80 << (8 * (col % 8)))
    return inside[:, 0].copy(), inside[:, 1].copy(), first[:, 0].copy(), first[:, 1].copy()


_INSIDE_HI, _INSIDE_LO, _FIRST_HI, _FIRST_LO = _byte_masks()


def _byte_flags(word: np.ndarray, inside: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Bit 7 of each byte of 7-bit ASCII words: (is a digit, is a '.'), inside the token only.

    Every step stays within its byte (no carry or borrow crosses a byte boundary).
    """
    ge_zero = ((word | _HIGH) - np.uint64(0x3030303030303030)) & _HIGH
    gt_nine = ((word & _LOW7) + np.uint64(0x4646464646464646)) & _HIGH
    diff = word ^ np.uint64(0x2E2E2E2E2E2E2E2E)
    dot = ~(((diff & _LOW7) + _LOW7) | diff) & _HIGH
    keep = inside & _HIGH
    return ge_zero & ~gt_nine & keep, dot & keep


def _eight_digits(word: np.ndarray, digit: np.ndarray) -> np.ndarray:
    """The number whose decimal digits are the bytes of `word` (first byte most significant),
    non-digit bytes counting as 0: the multiply-shift reduction of eight ASCII digits
    (as in Lemire, "Fast numerical parsing", 2020)."""
    value = word & (((digit >> np.uint64(7)) * np.uint64(0xFF)) & np.uint64(0x0F0F0F0F0F0F0F0F))
    value = (value * np.uint64(2561)) >> np.uint64(8)
    value = ((value & np.uint64(0x00FF00FF00FF00FF)) * np.uint64(6553601)) >> np.uint64(16)
    return ((value & np.uint64(0x0000FFFF0000FFFF)) * np.uint64(42949672960001)) >> np.uint64(32)


def _parse_chunk(
    padded: np.ndarray,  # the buffer (any bytes before a token are fine; 7-bit ASCII)
    starts: np.ndarray,
    ends: np.ndarray,
    values: np.ndarray,
    bad: np.ndarray,
    whole: np.ndarray,
) -> None:
    """Decode one chunk of tokens in bulk; odd ones go through the regex and float()."""
    lengths = ends - starts
    span = np.minimum(lengths, _PAD)
    if padded.size < _PAD:
        padded = np.concatenate([padded, np.full(_PAD, 32, dtype=np.uint8)])
    windows = as_strided(padded, shape=(padded.size - _PAD + 1, _PAD), strides=(1, 1))
    # each token right-aligned in 16 bytes = two little-endian words; tokens that end
    # within the first 16 bytes of the buffer have no full window and take the slow way
    near = ends < _PAD
    words = windows[np.maximum(ends - _PAD, 0)].view("<u8")
    lo = words[:, 1]
    digit_lo, dot_lo = _byte_flags(lo, _INSIDE_LO[span])
    first = padded[np.minimum(starts, padded.size - 1)]
    signed = (first == ord("-")) | (first == ord("+"))
    sign_lo = np.where(signed, _FIRST_LO[span], np.uint64(0))
    other = _INSIDE_LO[span] & _HIGH & ~(digit_lo | dot_lo | sign_lo)
    number = _eight_digits(lo, digit_lo)
    dots = dot_lo
    dot_hi = None
    if int(span.max()) > 8:  # a second word for tokens longer than 8 characters
        hi = words[:, 0]
        digit_hi, dot_hi = _byte_flags(hi, _INSIDE_HI[span])
        sign_hi = np.where(signed, _FIRST_HI[span], np.uint64(0))
        other |= _INSIDE_HI[span] & _HIGH & ~(digit_hi | dot_hi | sign_hi)
        number += _eight_digits(hi, digit_hi) * np.uint64(100_000_000)
        dots = dots | dot_hi
        # a dot in each word: both bits survive the OR at different bytes, or coincide
        two = (dot_hi != 0) & (dot_lo != 0)
    else:
        two = np.zeros(len(lo), dtype=bool)
    one_dot = ((dots & (dots - np.uint64(1))) == 0) & ~two
    dotted = dots != 0
    simple = (
        (lengths <= _PAD)
        & ~near
        & (other == 0)
        & one_dot
        & (lengths - dotted - signed >= 1)
        & (lengths - dotted - signed <= 15)
    )
    if dotted.any():
        # the '.' sits at byte b of the 16 and was read as a 0 digit: drop that column
        in_lo = dot_lo != 0
        byte = (np.log2(np.where(dotted, dots, 1).astype(np.float64)) - 7) / 8
        column = np.where(in_lo, 8 + byte, byte)  # 0..15, left to right
        frac = np.where(dotted, 15 - column, 0).astype(np.intp)
        scale = _POW10_INT[frac]
        number = np.where(dotted, number // (scale * np.uint64(10)) * scale + number % scale,
                          number)
        result = number.astype(np.float64) / _POW10[frac]
    else:
        result = number.astype(np.float64)
    values[:] = np.where(first == ord("-"), -result, result)
    whole[:] = simple & ~dotted & (first != ord("-"))
    for i in np.flatnonzero(~simple).tolist():
        token = padded[starts[i] : ends[i]].tobytes()
        if _FLOAT_RE.fullmatch(token):
            values[i] = float(token)
            whole[i] = _INT_RE.fullmatch(token) is not None
        else:
            values[i] = np.nan
            bad[i] = True
