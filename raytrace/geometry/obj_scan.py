"""One pass over an OBJ's text for its polygon faces: where they are, their vertices.

:func:`polygon_faces` finds every face line of four or more vertex references and the
vertex positions they refer to, for :func:`raytrace.geometry.shapes` to find the faces
that a fan would cut wrongly (:func:`raytrace.geometry.polygons.not_fans`).  A jitted scan
of the bytes (numba), because the same work in regular expressions and numpy conversions
took half as long again as trimesh's whole read of 490,000 textured quads
(``benchmarks/obj_polygons.py``).  The positions are parsed here only to decide the cut
(a decimal mantissa times a power of ten, within a few units in the last place of
Python's ``float``); the geometry itself is trimesh's.
"""

from __future__ import annotations

import numpy as np
from numba import njit

_NL, _SP, _CR = 10, 32, 13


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
    while i < n and 48 <= t[i] <= 57:
        mant = mant * 10.0 + (t[i] - 48)
        digits += 1
        i += 1
    if i < n and t[i] == 46:  # .
        i += 1
        while i < n and 48 <= t[i] <= 57:
            mant = mant * 10.0 + (t[i] - 48)
            digits += 1
            scale -= 1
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
        j = i  # the line's end
        while j < n and t[j] != _NL:
            j += 1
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
