"""Face and vertex normals of triangle meshes: small numba kernels over flat arrays, and
their Python wrappers.

A vertex normal is the normalised sum of the unit normals of the faces around it, with
vertices at the same position (to 9 decimals) sharing the sum, so uv seams do not crease
the shading (see :mod:`raytrace.geometry`).

numpy needed nine temporary (m, 3) arrays, nine ``bincount`` passes and a three-key
``lexsort`` for the vertex normals of an m-triangle mesh (1.1 s of a 1.3 M-triangle
PLY's 2.1 s load, ``benchmarks/large_mesh.py``); these kernels make one pass over the
faces for the face normals, one per corner for the sums and one hashed pass over the
vertices to merge positions.  They do the arithmetic in the order numpy did
(``np.cross``, ``np.linalg.norm``, ``np.bincount`` then ``+=``), without fast-math, so
the normals are the same bits (tests/test_render.py compares them with a numpy
transcription).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True, error_model="numpy")
def _face_normals(vertices, faces, unit, normals, lengths):
    """Unit normal ``cross(p1 - p0, p2 - p0) / |...|`` of each triangle into normals
    (m, 3) float64, with p the positions of vertices (n, 3) float64 times ``unit`` (a power
    of two, exact: keeps the products finite), faces (m, 3) int64; the cross product's
    length into lengths (m,) float64.  A degenerate face (length 0) keeps the row of
    ``normals`` the caller filled in."""
    for i in range(faces.shape[0]):
        a, b, c = faces[i, 0], faces[i, 1], faces[i, 2]
        p0x, p0y, p0z = vertices[a, 0] * unit, vertices[a, 1] * unit, vertices[a, 2] * unit
        ux = vertices[b, 0] * unit - p0x
        uy = vertices[b, 1] * unit - p0y
        uz = vertices[b, 2] * unit - p0z
        vx = vertices[c, 0] * unit - p0x
        vy = vertices[c, 1] * unit - p0y
        vz = vertices[c, 2] * unit - p0z
        nx = uy * vz - uz * vy
        ny = uz * vx - ux * vz
        nz = ux * vy - uy * vx
        length = math.sqrt(nx * nx + ny * ny + nz * nz)
        lengths[i] = length
        if length > 0.0:
            normals[i, 0], normals[i, 1], normals[i, 2] = nx / length, ny / length, nz / length


@njit(cache=True, error_model="numpy")
def _sum_at_keys(faces, key, face_normals, n_keys, out):
    """Add each face's normal (face_normals (m, 3) float64) to the rows ``key[v]`` of out
    (n_keys, 3) float64 of its three vertices v, corner by corner (each corner's sums
    first, then added to ``out``, as ``np.bincount`` did)."""
    part = np.empty((n_keys, 3))
    for k in range(3):
        part[:] = 0.0
        for i in range(faces.shape[0]):
            r = key[faces[i, k]]
            part[r, 0] += face_normals[i, 0]
            part[r, 1] += face_normals[i, 1]
            part[r, 2] += face_normals[i, 2]
        out += part


@njit(cache=True, error_model="numpy")
def _position_keys(bits, key):
    """Number the distinct rows of bits (n, 3) uint64 (the float64 bits of rounded
    positions, -0.0 made 0.0) into key (n,) int64, in order of first appearance, through
    an open-addressing hash table of vertex indices (linear probing, at most half full);
    returns the number of keys."""
    n = bits.shape[0]
    size = 16
    while size < 2 * n:
        size *= 2
    mask = np.uint64(size - 1)
    table = np.full(size, -1, np.int64)
    m1, m2, m3 = (
        np.uint64(0x9E3779B97F4A7C15),
        np.uint64(0xC2B2AE3D27D4EB4F),
        np.uint64(0x165667B19E3779F9),
    )
    s29, s32 = np.uint64(29), np.uint64(32)
    n_keys = 0
    for i in range(n):
        a, b, c = bits[i, 0], bits[i, 1], bits[i, 2]
        h = a * m1
        h = (h ^ (h >> s29) ^ b) * m2
        h = (h ^ (h >> s29) ^ c) * m3
        h ^= h >> s32
        slot = h & mask
        while True:
            j = table[slot]
            if j < 0:
                table[slot] = i
                key[i] = n_keys
                n_keys += 1
                break
            if bits[j, 0] == a and bits[j, 1] == b and bits[j, 2] == c:
                key[i] = key[j]
                break
            slot = (slot + np.uint64(1)) & mask
    return n_keys


@njit(cache=True, error_model="numpy")
def _normals(vertices, faces, unit, normals, lengths, bits, key, sums):
    """The kernels' one entry point, so that a process loads one cached kernel, not three
    (each load costs 5 - 15 ms): the face normals into normals (m, 3) and lengths (m,)
    (:func:`_face_normals`); then, where bits (n, 3) has rows (vertex normals wanted), the
    position keys into key (n,) (:func:`_position_keys`) and the face normals summed per
    key into the first rows of sums (n, 3) (:func:`_sum_at_keys`).  Returns the number of
    keys (0 without bits)."""
    _face_normals(vertices, faces, unit, normals, lengths)
    if bits.shape[0] == 0:
        return 0
    n_keys = _position_keys(bits, key)
    _sum_at_keys(faces, key, normals, n_keys, sums[:n_keys])
    return n_keys


def _position_bits(vertices: np.ndarray) -> np.ndarray:
    """(n, 3) uint64: the float64 bits of the positions rounded to 9 decimals, -0.0 made
    0.0, so that equal rows are positions that agree to 9 decimals."""
    r = np.ascontiguousarray(np.round(np.asarray(vertices, np.float64), 9) + 0.0)
    return r.reshape(-1, 3).view(np.uint64)


def position_keys(vertices: np.ndarray) -> tuple[np.ndarray, int]:
    """((n,) int64 key, number of keys) of vertices (n, 3) float64: vertices whose
    positions agree to 9 decimals share a key (numbered in order of first appearance).
    The vertices must be finite."""
    key = np.empty(len(vertices), np.int64)
    n_keys = _position_keys(_position_bits(vertices), key)
    return key, int(n_keys)


def _run(vertices, faces, unit, degenerate, merge):
    """(face normals (m, 3), lengths (m,), key (n,) or empty, sums (n_keys, 3) or empty)
    through :func:`_normals`."""
    v = np.ascontiguousarray(vertices, np.float64).reshape(-1, 3)
    f = np.ascontiguousarray(faces, np.int64).reshape(-1, 3)
    normals = np.empty((len(f), 3))
    normals[:] = degenerate
    lengths = np.empty(len(f))
    bits = _position_bits(v) if merge else np.empty((0, 3), np.uint64)
    key = np.empty(len(bits), np.int64)
    sums = np.zeros((len(bits), 3))
    n_keys = _normals(v, f, float(unit), normals, lengths, bits, key, sums)
    return normals, lengths, key, sums[:n_keys]


#: meshes of at most this many triangles get their face and vertex normals from numpy:
#: loading the cached kernel costs a fresh process 3 - 4 ms (and compiling it 0.7 s of a
#: cold start), numpy takes 0.4 ms for the face normals of 4,096 triangles (the SPD's
#: tetra) and as long as the kernel's load at about 10^5
NUMPY_FACES = 100_000


def vertex_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(n, 3) unit vertex normals of the triangles faces (m, 3) over vertices (n, 3): the
    normalised sum of adjacent unit face normals.

    Vertices sharing a position share the sum.  A vertex whose sum vanishes (or that
    no face uses) gets the normal of one of its faces, or +z, never NaN.
    """
    # Face normals from positions scaled by a power of two (exact), so that the cross
    # products cannot overflow however large the file's coordinates are.
    big = float(np.max(np.abs(vertices))) if len(vertices) else 0.0
    unit = 2.0 ** -np.frexp(big)[1] if np.isfinite(big) and big > 0 else 1.0
    if len(faces) <= NUMPY_FACES:
        fn, length_fn, key, sums = _vertex_sums_numpy(vertices, faces, unit)
    else:
        fn, length_fn, key, sums = _run(vertices, faces, unit, (0.0, 0.0, 0.0), True)
    n = sums[key]
    length = np.sqrt(np.einsum("ij,ij->i", n, n))
    bad = length <= 1e-12
    n /= np.where(bad, 1.0, length)[:, None]
    if bad.any():  # rare: the normal of one of its (non-degenerate) faces, or +z
        fallback = np.tile([0.0, 0.0, 1.0], (len(vertices), 1))
        good = length_fn > 0
        for k in range(3):
            fallback[faces[good, k]] = fn[good]
        n[bad] = fallback[bad]
    return n


def face_normals_at_vertices(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(n, 3) normals giving each vertex the unit normal of one face that uses it (+z for
    unused vertices or degenerate faces): O(n), for flat-shaded meshes whose vertex normals
    are never interpolated."""
    fn, _ = face_normals(vertices, faces, degenerate=(0.0, 0.0, 1.0))
    out = np.tile([0.0, 0.0, 1.0], (len(vertices), 1))
    for k in range(3):
        out[faces[:, k]] = fn
    return out


def face_normals(
    vertices: np.ndarray, faces: np.ndarray, unit: float = 1.0, degenerate=(0.0, 0.0, 0.0)
) -> tuple[np.ndarray, np.ndarray]:
    """((m, 3) unit face normals, (m,) lengths of the cross products) of the triangles
    faces (m, 3) (int) over vertices (n, 3) (float), the positions scaled by ``unit``
    first; a degenerate face's normal is ``degenerate``.  The faces must index vertices
    (the caller checked them)."""
    if len(faces) <= NUMPY_FACES:
        return _face_normals_numpy(vertices, faces, unit, degenerate)
    fn, lengths, _, _ = _run(vertices, faces, unit, degenerate, False)
    return fn, lengths


def _vertex_sums_numpy(vertices, faces, unit):
    """:func:`_run` with ``merge`` in numpy, for small meshes (the same bits): face
    normals, the position keys (rows equal after rounding to 9 decimals share one, here
    numbered in sorted order) and the unit face normals summed per key, corner after
    corner, each corner in face order, as :func:`_sum_at_keys` adds them."""
    v = np.asarray(vertices, np.float64).reshape(-1, 3)
    f = np.asarray(faces, np.int64).reshape(-1, 3)
    fn, lengths = _face_normals_numpy(v, f, unit, (0.0, 0.0, 0.0))
    _, key = np.unique(np.round(v, 9) + 0.0, axis=0, return_inverse=True)
    key = key.reshape(-1)
    sums = np.zeros((int(key.max()) + 1 if len(key) else 0, 3))
    for k in range(3):
        part = np.empty_like(sums)
        for c in range(3):
            part[:, c] = np.bincount(key[f[:, k]], weights=fn[:, c], minlength=len(sums))
        sums += part
    return fn, lengths, key, sums


def _face_normals_numpy(vertices, faces, unit, degenerate):
    """:func:`face_normals` in numpy, the very operations of :func:`_face_normals` in
    the same order (bit-identical results)."""
    v = np.asarray(vertices, np.float64).reshape(-1, 3)
    f = np.asarray(faces, np.int64).reshape(-1, 3)
    p0 = v[f[:, 0]] * unit
    u = v[f[:, 1]] * unit - p0
    w = v[f[:, 2]] * unit - p0
    n = np.empty((len(f), 3))
    with np.errstate(all="ignore"):  # as the kernel: overflow gives inf, not a warning
        n[:, 0] = u[:, 1] * w[:, 2] - u[:, 2] * w[:, 1]
        n[:, 1] = u[:, 2] * w[:, 0] - u[:, 0] * w[:, 2]
        n[:, 2] = u[:, 0] * w[:, 1] - u[:, 1] * w[:, 0]
        lengths = np.sqrt(n[:, 0] * n[:, 0] + n[:, 1] * n[:, 1] + n[:, 2] * n[:, 2])
        out = np.empty((len(f), 3))
        out[:] = degenerate
        good = lengths > 0.0
        out[good] = n[good] / lengths[good, None]
    return out, lengths
