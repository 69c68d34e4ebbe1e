"""Passes over an OBJ's text: its statements checked, its polygon faces found.

:func:`check_lines` checks every ``v``, ``vt``, ``vn`` and ``f`` line's form (the count and
the form of the numbers, the count of a face's references); :func:`polygon_faces` finds
every face line of four or more vertex references and the vertex positions they refer
to, for :func:`raytrace.geometry.shapes` to find the faces that a fan would cut wrongly
(:func:`raytrace.geometry.polygons.not_fans`).  Jitted scans of the bytes (numba),
because the same work in regular expressions and numpy conversions took half as long
again as trimesh's whole read of 490,000 textured quads (``benchmarks/obj_polygons.py``).
The positions are parsed here only to decide the cut (a decimal mantissa times a power of
ten, within a few units in the last place of Python's ``float``); the geometry itself is
trimesh's.
"""

from __future__ import annotations

import numpy as np
from numba import njit

_NL, _SP, _CR = 10, 32, 13


@njit(cache=True, nogil=True, inline="always")
def _line_end(t, i, n):
    """The index of the line feed that ends the line starting at ``t[i]`` (or ``n``)."""
    j = i
    while j < n and t[j] != _NL:
        j += 1
    return j


@njit(cache=True, nogil=True, error_model="numpy")
def _number(t, i, n):
    """(value, next index) of the decimal number starting at ``t[i]`` (NaN where none)."""
    sign = 1.0
    if i < n and (t[i] == 45 or t[i] == 43):  # - +
        sign = -1.0 if t[i] == 45 else 1.0
        i += 1
    mant = 0.0
    digits = 0
    scale = 0
    while i < n and 48 <= t[i] <= 57:  # past 18 significant digits only the scale grows
        if mant < 1e18:
            mant = mant * 10.0 + (t[i] - 48)
        else:
            scale += 1
        digits += 1
        i += 1
    if i < n and t[i] == 46:  # .
        i += 1
        while i < n and 48 <= t[i] <= 57:  # (a 0.5 of 330 zeros had made inf * 0: NaN)
            if mant < 1e18:
                mant = mant * 10.0 + (t[i] - 48)
                scale -= 1
            digits += 1
            i += 1
    if i < n and (t[i] == 101 or t[i] == 69):  # e E
        i += 1
        es = 1
        if i < n and (t[i] == 45 or t[i] == 43):
            es = -1 if t[i] == 45 else 1
            i += 1
        e = 0
        while i < n and 48 <= t[i] <= 57:
            e = min(e * 10 + (t[i] - 48), 100000)
            i += 1
        scale += es * e
    if digits == 0:
        return np.nan, i
    return sign * mant * 10.0**scale, i


@njit(cache=True, nogil=True, error_model="numpy")
def _scan(t, fill, verts, starts, counts, refs):
    """Pass over the LF-separated bytes ``t``: the number of ``v`` lines and of polygon
    face lines (four or more references) and their references; with ``fill``, also
    writes the first three numbers of each ``v`` line into ``verts`` (nv, 3), each polygon
    line's offset into ``starts``, its reference count into ``counts`` and each
    reference's vertex index (its leading integer, less 1; -1 where there is none) into
    ``refs``.  Returns (v lines, polygon lines, references)."""
    n = len(t)
    nv = 0
    npoly = 0
    nref = 0
    i = 0
    while i < n:
        j = _line_end(t, i, n)
        if j - i >= 2 and t[i + 1] == _SP and t[i] == 118:  # "v "
            if fill:
                k = i + 2
                for c in range(3):
                    while k < j and t[k] == _SP:
                        k += 1
                    verts[nv, c], k = _number(t, k, j)
            nv += 1
        elif j - i >= 2 and t[i + 1] == _SP and t[i] == 102:  # "f "
            # count the references first: only polygons are recorded
            m = 0
            k = i + 2
            while k < j:
                while k < j and (t[k] == _SP or t[k] == _CR):
                    k += 1
                if k >= j:
                    break
                m += 1
                while k < j and t[k] != _SP and t[k] != _CR:
                    k += 1
            if m >= 4:
                if fill:
                    starts[npoly] = i
                    counts[npoly] = m
                    k = i + 2
                    for r in range(m):
                        while t[k] == _SP or t[k] == _CR:
                            k += 1
                        v = 0
                        d = 0
                        while k < j and 48 <= t[k] <= 57:
                            v = min(v * 10 + (t[k] - 48), 1 << 40)
                            d += 1
                            k += 1
                        refs[nref + r] = v - 1 if d > 0 else -1
                        while k < j and t[k] != _SP and t[k] != _CR:
                            k += 1
                npoly += 1
                nref += m
        i = j + 1
    return nv, npoly, nref


def polygon_faces(text: bytes):
    """``(verts (nv, 3), starts (m,), counts (m,), refs (sum counts,))`` of OBJ text (LF
    lines, tabs already spaces, no leading blanks, absolute indices): every ``v`` line's
    position (NaN where a number is not one), the byte offset of each face line of four
    or more vertex references, their counts, and the 0-based vertex index of each
    reference (-1 where it has none); m = 0 where there are no polygon faces."""
    t = np.frombuffer(text, np.uint8)
    empty = np.zeros(0, np.int64)
    nv, npoly, nref = _scan(t, False, np.zeros((0, 3)), empty, empty, empty)
    verts = np.zeros((nv, 3))
    starts, counts, refs = (np.zeros(npoly, np.int64), np.zeros(npoly, np.int64),
                            np.zeros(nref, np.int64))  # fmt: skip
    if npoly:
        _scan(t, True, verts, starts, counts, refs)
    return verts, starts, counts, refs


@njit(cache=True, nogil=True)
def _is_number(t, k, j):
    """Whether ``t[k:j]`` is a decimal number, ``[+-] (digits [. digits] | . digits)
    [(e | E) [+-] digits]``, or ``[+-] nan | inf | infinity`` in any case (a number, which
    the vertex checks refuse as not finite, by their own message)."""
    if k < j and (t[k] == 43 or t[k] == 45):
        k += 1
    if k < j and (t[k] | 32) in (110, 105):  # n i: nan, inf, infinity
        w = j - k
        if w == 3:
            a, b, c = t[k] | 32, t[k + 1] | 32, t[k + 2] | 32
            return (a == 110 and b == 97 and c == 110) or (a == 105 and b == 110 and c == 102)
        if w == 8:
            word = (105, 110, 102, 105, 110, 105, 116, 121)
            for q in range(8):
                if (t[k + q] | 32) != word[q]:
                    return False
            return True
        return False
    d = 0
    while k < j and 48 <= t[k] <= 57:
        k += 1
        d += 1
    if k < j and t[k] == 46:
        k += 1
        while k < j and 48 <= t[k] <= 57:
            k += 1
            d += 1
    if d == 0:
        return False
    if k < j and (t[k] == 101 or t[k] == 69):
        k += 1
        if k < j and (t[k] == 43 or t[k] == 45):
            k += 1
        e = 0
        while k < j and 48 <= t[k] <= 57:
            k += 1
            e += 1
        if e == 0:
            return False
    return k == j


#: what :func:`check_lines` returns, by index
(BAD_V_LINE, BAD_V_COUNT, BAD_NUMBER_LINE, BAD_NUMBER_WORD, VT_MIN, VT_MAX, BAD_VT_LINE,
 BAD_VT_COUNT, SHORT_FACES, SHORT_LINE, COLOURED, BAD_VN_LINE,
 BAD_VN_COUNT) = range(13)  # fmt: skip


@njit(cache=True, nogil=True)
def _check(t, out):
    n = len(t)
    line = 0
    i = 0
    while i < n:
        j = _line_end(t, i, n)
        word = -1  # 0 v, 1 vt, 2 vn, 3 f
        k = i
        if j - i >= 2 and t[i] == 118 and t[i + 1] == _SP:
            word, k = 0, i + 2
        elif (
            j - i >= 3 and t[i] == 118 and t[i + 2] == _SP and (t[i + 1] == 116 or t[i + 1] == 110)
        ):
            word, k = (1 if t[i + 1] == 116 else 2), i + 3
        elif j - i >= 2 and t[i] == 102 and t[i + 1] == _SP:
            word, k = 3, i + 2
        if word >= 0:
            m = 0
            while k < j:
                while k < j and (t[k] == _SP or t[k] == _CR):
                    k += 1
                if k >= j:
                    break
                s = k
                while k < j and t[k] != _SP and t[k] != _CR:
                    k += 1
                m += 1
                if word < 3 and out[BAD_NUMBER_LINE] < 0 and not _is_number(t, s, k):
                    out[BAD_NUMBER_LINE] = line
                    out[BAD_NUMBER_WORD] = word
            if word == 0 and m != 3 and m != 4 and m != 6 and m != 7 and out[BAD_V_LINE] < 0:
                out[BAD_V_LINE] = line
                out[BAD_V_COUNT] = m
            elif word == 0 and m >= 6:
                out[COLOURED] += 1
            elif word == 2 and m != 3 and out[BAD_VN_LINE] < 0:
                out[BAD_VN_LINE] = line
                out[BAD_VN_COUNT] = m
            elif word == 1:
                out[VT_MIN] = min(out[VT_MIN], m)
                out[VT_MAX] = max(out[VT_MAX], m)
                if (m < 1 or m > 3) and out[BAD_VT_LINE] < 0:
                    out[BAD_VT_LINE] = line
                    out[BAD_VT_COUNT] = m
            elif word == 3 and m < 3:
                if out[SHORT_FACES] == 0:
                    out[SHORT_LINE] = line
                out[SHORT_FACES] += 1
        line += 1
        i = j + 1


def check_lines(text: bytes) -> np.ndarray:
    """(10,) int64 about OBJ text (LF lines, tabs already spaces, no leading blanks),
    indexed by the names above, lines counted from 0 (-1: none): the first ``v`` line
    whose count of numbers is not 3, 4, 6 or 7 and its count; the first ``v``, ``vt`` or
    ``vn`` line with a word that is not a decimal number (:func:`_is_number`) and which
    of the three it is (0, 1, 2); the least and the most numbers of a ``vt`` line (-1
    where there is none) and the first one of fewer than 1 or more than 3 and its count;
    the number of ``f`` lines of fewer than 3 references and the first of them; the
    number of ``v`` lines with a colour (6 or 7 numbers); the first ``vn`` line of other
    than 3 numbers and its count."""
    out = np.full(13, -1, np.int64)
    out[VT_MIN], out[VT_MAX], out[SHORT_FACES], out[COLOURED] = 1 << 40, -1, 0, 0
    _check(np.frombuffer(text, np.uint8), out)
    if out[VT_MAX] < 0:
        out[VT_MIN] = -1
    return out


@njit(cache=True, nogil=True, inline="always")
def _blank(c):
    return c == _SP or c == 9 or c == 11 or c == 12 or c == _CR


@njit(cache=True, nogil=True, error_model="numpy")
def _absolute(t, out, fill, err):
    """Copy OBJ text ``t`` (LF lines) into ``out`` (with ``fill``; else only count), each
    ``f`` line that holds a '-' rewritten as ``f`` and its references joined by single
    spaces, every negative index made absolute: counted back from the ``v``, ``vt`` or
    ``vn`` lines before it.  Returns the bytes written; -1 where an index counts back past
    the first, with ``err`` = (the line's start, the part 0 / 1 / 2, the index, the count
    before it)."""
    n = len(t)
    i = 0
    o = 0
    nv = 0
    nvt = 0
    nvn = 0
    while i < n:
        j = _line_end(t, i, n)
        is_f = j - i >= 2 and t[i] == 102 and t[i + 1] == _SP
        minus = False
        if is_f:
            for k in range(i, j):
                if t[k] == 45:
                    minus = True
                    break
        if j - i >= 2 and t[i] == 118 and t[i + 1] == _SP:
            nv += 1
        elif (
            j - i >= 3 and t[i] == 118 and t[i + 2] == _SP and (t[i + 1] == 116 or t[i + 1] == 110)
        ):
            if t[i + 1] == 116:
                nvt += 1
            else:
                nvn += 1
        if not (is_f and minus):
            for k in range(i, j):
                if fill:
                    out[o] = t[k]
                o += 1
        else:
            if fill:
                out[o] = 102
            o += 1
            k = i + 2
            while True:
                while k < j and _blank(t[k]):
                    k += 1
                if k >= j:
                    break
                e = k
                while e < j and not _blank(t[e]):
                    e += 1
                if fill:
                    out[o] = _SP
                o += 1
                p = k
                part = 0
                while True:
                    q = p
                    while q < e and t[q] != 47:
                        q += 1
                    number = part < 3 and q - p >= 2 and t[p] == 45
                    value = 0
                    for r in range(p + 1, q):
                        if not (48 <= t[r] <= 57):
                            number = False
                            break
                        if value < 10**17:
                            value = value * 10 + (t[r] - 48)
                    if number:
                        count = nv if part == 0 else (nvt if part == 1 else nvn)
                        a = count + 1 - value
                        if a < 1:
                            err[0], err[1], err[2], err[3] = i, part, value, count
                            return -1
                        digits = 1
                        while a >= 10**digits:
                            digits += 1
                        for d in range(digits):
                            if fill:
                                out[o + digits - 1 - d] = 48 + (a // 10**d) % 10
                        o += digits
                    else:
                        for r in range(p, q):
                            if fill:
                                out[o] = t[r]
                            o += 1
                    if q >= e:
                        break
                    if fill:
                        out[o] = 47
                    o += 1
                    p = q + 1
                    part += 1
                k = e
        if j < n:
            if fill:
                out[o] = _NL
            o += 1
        i = j + 1
    return o


def absolute_indices(text: bytes):
    """``(text, None)``: OBJ text (LF lines) with relative (negative) face indices made
    absolute, counted back from the ``v``, ``vt`` and ``vn`` lines read so far; or ``(None,
    (offset of the line, "v" / "vt" / "vn", the index, the lines before it))`` for an index
    that counts back past the first.  Two jitted passes (the size, then the bytes): the
    same rewrite line by line in Python took 17 of 25 s of reading 500,000 quads."""
    t = np.frombuffer(text, np.uint8)
    err = np.zeros(4, np.int64)
    size = _absolute(t, np.empty(0, np.uint8), False, err)
    if size < 0:
        return None, (int(err[0]), ("v", "vt", "vn")[err[1]], -int(err[2]), int(err[3]))
    out = np.empty(size, np.uint8)
    _absolute(t, out, True, err)
    return out.tobytes(), None
