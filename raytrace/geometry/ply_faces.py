"""A PLY file's face lists as the file writes them, before anyone triangulates them.

trimesh's PLY reader fans faces of mixed vertex counts inside ``load_ply`` (a fan from
each face's first vertex: right for convex faces only), so the polygons are gone by the
time :mod:`raytrace.geometry.shapes` sees its arrays.  :func:`face_lists` reads the
``vertex_indices`` list of each face from the file itself (ASCII, or binary of either
byte order: one jitted walk over the records), for the faces to be cut by
:func:`raytrace.geometry.polygons.cut_faces`.  It follows only the layouts it
understands (the elements before the faces of fixed-size records; the face element of
scalar and list properties) and says None otherwise, and trimesh's cut stands.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .ply_header import read_header

#: bytes of each PLY scalar type, whether it is signed (None: a float type), and its
#: numpy type code
_TYPES = {
    "char": (1, True, "i1"), "int8": (1, True, "i1"), "uchar": (1, False, "u1"),
    "uint8": (1, False, "u1"), "short": (2, True, "i2"), "int16": (2, True, "i2"),
    "ushort": (2, False, "u2"), "uint16": (2, False, "u2"), "int": (4, True, "i4"),
    "int32": (4, True, "i4"), "uint": (4, False, "u4"), "uint32": (4, False, "u4"),
    "float": (4, None, "f4"), "float32": (4, None, "f4"), "double": (8, None, "f8"),
    "float64": (8, None, "f8"),
}  # fmt: skip
#: names of the face element's vertex index list
_INDEX_NAMES = ("vertex_indices", "vertex_index")


def _header(data: bytes):
    """(format, [(element, count, properties)], the offset of the body) of a header
    whose every property this reader can size (:mod:`raytrace.geometry.ply_header`), or
    None."""
    h = read_header(data)
    if h is None or not h.simple or not h.format or h.body is None:
        return None
    return h.format, [(e.name, e.count, e.properties) for e in h.elements], h.body


@njit(cache=True, nogil=True, error_model="numpy")
def _int(b, at, size, signed, big):
    v = 0
    for k in range(size):
        byte = b[at + (size - 1 - k if not big else k)]
        v = v * 256 + byte
    if signed and v >= 1 << (8 * size - 1):
        v -= 1 << (8 * size)
    return v


@njit(cache=True, nogil=True, error_model="numpy")
def _walk_binary(b, at, n_faces, is_list, count_size, count_signed, item_size, item_signed,
                 index_prop, big, counts, indices, fill):  # fmt: skip
    """Walk ``n_faces`` face records from byte ``at``: the vertex count of each (into
    ``counts``) and, with ``fill``, its indices (into ``indices``).  Returns the number of
    indices, or -1 - f where record f runs past the data."""
    n = len(b)
    total = 0
    for f in range(n_faces):
        for p in range(len(is_list)):
            if is_list[p]:
                if at + count_size[p] > n:
                    return -1 - f
                m = _int(b, at, count_size[p], count_signed[p], big)
                at += count_size[p]
                if m < 0 or at + m * item_size[p] > n:
                    return -1 - f
                if p == index_prop:
                    counts[f] = m
                    if fill:
                        for k in range(m):
                            indices[total + k] = _int(b, at + k * item_size[p], item_size[p],
                                                      item_signed[p], big)  # fmt: skip
                    total += m
                at += m * item_size[p]
            else:
                at += item_size[p]
        if at > n:
            return -1 - f
    return total


@njit(cache=True, nogil=True, error_model="numpy")
def _walk_ascii(v, n_faces, is_list, index_prop, counts, indices, fill):
    """:func:`_walk_binary` over the face records' numbers ``v`` (float64, in order)."""
    n = len(v)
    i = 0
    total = 0
    for f in range(n_faces):
        for p in range(len(is_list)):
            if i >= n:
                return -1 - f
            if is_list[p]:
                m = int(v[i])
                i += 1
                if m < 0 or i + m > n:
                    return -1 - f
                if p == index_prop:
                    counts[f] = m
                    if fill:
                        for k in range(m):
                            indices[total + k] = int(v[i + k])
                    total += m
                i += m
            else:
                i += 1
    return total


def _ran_past(total: int, n_faces: int):
    """ValueError for a walk that ran past the data at face ``-1 - total``."""
    return ValueError(f"face {-1 - total} of {n_faces} runs past the end of the file (its "
                      "vertex count is more than the indices that follow): truncated or "
                      "malformed")  # fmt: skip


def _faces_header(data: bytes, binary: bool = False):
    """(format, elements, body offset, index of the face element) of PLY ``data`` (see
    :func:`_header`), or None without a face element (``binary``: or in ASCII)."""
    head = _header(data)
    if head is None or (binary and head[0] not in ("binary_little_endian", "binary_big_endian")):
        return None
    names = [e[0] for e in head[1]]
    return (*head, names.index("face")) if "face" in names else None


def _faces_at(elements, fi: int, body: int) -> int | None:
    """The byte offset of a binary PLY's face records (element ``fi`` of ``elements``,
    the data starting at ``body``), or None where an element before them has records of
    no fixed size (a list property, or a type this reader does not know)."""
    at = body
    for _, count, ps in elements[:fi]:
        if any(p[1] is not None or p[2] not in _TYPES for p in ps):
            return None
        at += count * sum(_TYPES[p[2]][0] for p in ps)
    return at


def face_lists(data: bytes):
    """``(counts (F,), indices (sum counts,))`` of the faces of PLY ``data`` as written,
    or None where the layout is not one this reader follows (see the module).
    ValueError where a face record runs past the end of the data (a vertex count larger
    than the indices that follow: trimesh read such a file's faces as triangles)."""
    head = _faces_header(data)
    if head is None:
        return None
    fmt, elements, body, fi = head
    props = elements[fi][2]
    index_prop = next((k for k, p in enumerate(props) if p[0] in _INDEX_NAMES and p[1]), None)
    if index_prop is None or any(t not in _TYPES for p in props for t in p[1:] if t):
        return None
    n_faces = elements[fi][1]
    if n_faces > len(data) - body:  # a header's count alone must not size our arrays
        return None
    is_list = np.array([p[1] is not None for p in props])
    counts = np.zeros(n_faces, np.int64)
    if fmt == "ascii":
        # the records before the faces: fixed numbers of tokens
        before = 0
        for _, count, ps in elements[:fi]:
            if any(p[1] is not None for p in ps):
                return None
            before += count * len(ps)
        tokens = data[body:].split()
        try:
            v = np.array(tokens[before:], dtype=float)
        except ValueError:
            return None
        total = _walk_ascii(v, n_faces, is_list, index_prop, counts, counts, False)
        if total < 0:
            raise _ran_past(total, n_faces)
        indices = np.zeros(total, np.int64)
        _walk_ascii(v, n_faces, is_list, index_prop, counts, indices, True)
        return counts, indices
    if fmt not in ("binary_little_endian", "binary_big_endian"):
        return None
    at = _faces_at(elements, fi, body)
    if at is None or any(_TYPES[p[1]][1] is None for p in props if p[1]):  # (a float count)
        return None
    b = np.frombuffer(data, np.uint8)
    count_size = np.array([_TYPES[p[1]][0] if p[1] else 0 for p in props], np.int64)
    count_signed = np.array([bool(_TYPES[p[1]][1]) if p[1] else False for p in props])
    item_size = np.array([_TYPES[p[2]][0] for p in props], np.int64)
    item_signed = np.array([bool(_TYPES[p[2]][1]) for p in props])
    big = fmt == "binary_big_endian"
    args = (count_size, count_signed, item_size, item_signed, index_prop, big)
    if _TYPES[props[index_prop][2]][1] is None:  # float indices
        return None
    total = _walk_binary(b, at, n_faces, is_list, *args, counts, counts, False)
    if total < 0:
        raise _ran_past(total, n_faces)
    indices = np.zeros(total, np.int64)
    _walk_binary(b, at, n_faces, is_list, *args, counts, indices, True)
    return counts, indices


def binary_faces_uniform(data: bytes):
    """Whether every face record of binary PLY ``data`` has the first's vertex count
    (True: trimesh's binary reader, which sizes every record as the first, reads it
    right), or not (False: faces of mixed counts, for :func:`binary_mesh`); None where
    the layout is not one this check follows (faces of scalar properties and one list,
    after elements of fixed-size records) or the records do not fit the data.  One
    numpy record view of the faces, 45x faster than :func:`face_lists`, which walks them
    one by one (1.3 M triangles, benchmarks/readers.py)."""
    head = _faces_header(data, binary=True)
    if head is None:
        return None
    fmt, elements, body, fi = head
    at = _faces_at(elements, fi, body)
    if at is None:
        return None
    props, n_faces = elements[fi][2], elements[fi][1]
    lists = [k for k, p in enumerate(props) if p[1] is not None]
    if len(lists) != 1 or any(t not in _TYPES for p in props for t in p[1:] if t):
        return None
    if _TYPES[props[lists[0]][1]][1] is None:  # a list counted by a float
        return None
    e = "<" if fmt == "binary_little_endian" else ">"
    before = sum(_TYPES[p[2]][0] for p in props[: lists[0]])
    count_t = np.dtype(e + _TYPES[props[lists[0]][1]][2])
    if n_faces == 0 or at + before + count_t.itemsize > len(data):
        return None
    m = int(np.frombuffer(data, count_t, 1, at + before)[0])
    if m < 0:
        return None
    fields = []
    for k, p in enumerate(props):
        if p[1] is None:
            fields.append((f"p{k}", e + _TYPES[p[2]][2]))
        else:
            fields += [("count", count_t), (f"p{k}", e + _TYPES[p[2]][2], (m,))]
    rec = np.dtype(fields)
    if at + n_faces * rec.itemsize > len(data):
        return None  # (short for records of the first's size: mixed, or truncated)
    return bool(np.all(np.frombuffer(data, rec, n_faces, at)["count"] == m))


#: (u, v) property names of a vertex's texture coordinates, as writers spell them
UV_NAMES = (("s", "t"), ("u", "v"), ("texture_u", "texture_v"), ("texture_s", "texture_t"))


def binary_mesh(data: bytes):
    """``(vertices (n, 3), counts (F,), indices (sum counts,), uv (n, 2) or None, normals
    (n, 3) or None)`` of a binary PLY (one whose faces mix vertex counts: trimesh's binary
    reader sizes every face record as the first, and misread such files where the sizes
    happened to add up, sweep 17): the vertex element (the first, of fixed-size records)
    by a numpy record type, the faces as :func:`face_lists` reads them, for the caller to
    cut.  None where the layout is not that; ValueError as :func:`face_lists`."""
    head = _header(data)
    if head is None or head[0] not in ("binary_little_endian", "binary_big_endian"):
        return None
    fmt, elements, body = head
    if not elements or elements[0][0] != "vertex" or any(p[1] for p in elements[0][2]):
        return None
    if any(p[2] not in _TYPES for p in elements[0][2]):
        return None
    order = "<" if fmt == "binary_little_endian" else ">"
    names = [p[0] for p in elements[0][2]]
    if not {"x", "y", "z"} <= set(names) or len(set(names)) != len(names):
        return None
    dtype = np.dtype([(p[0], order + _TYPES[p[2]][2]) for p in elements[0][2]])
    n = elements[0][1]
    if body + n * dtype.itemsize > len(data):
        return None
    rec = np.frombuffer(data, dtype, n, body)
    v = np.stack([rec[c].astype(float) for c in "xyz"], axis=1)
    normals = (np.stack([rec[c].astype(float) for c in ("nx", "ny", "nz")], axis=1)
               if {"nx", "ny", "nz"} <= set(names) else None)  # fmt: skip
    uv = next((np.stack([rec[a].astype(float), rec[b].astype(float)], axis=1)
               for a, b in UV_NAMES if a in names and b in names), None)  # fmt: skip
    got = face_lists(data)
    if got is None:
        return None
    counts, idx = got
    return v, counts, idx, uv, normals
