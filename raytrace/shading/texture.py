"""Texture coordinates of a hit and the checkerboard texture (numba, inlined).

Geometry arrays are those of :class:`raytrace.geometry.SceneGeometry`: face0 (n_obj,)
first face row per object, uvmode (n_obj,) int32, uvs (n_v, 2), faces (n_f, 3),
spheres (n_sphere, 13) (centre, radius, object-to-world rotation rows; object g's
spheres from row face0[g]).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..geometry import UV_BARYCENTRIC, UV_SPHERE
from .brdf import INV_PI
from .layout import M_C0, M_C1, M_CS


@njit(cache=True, inline="always", error_model="numpy")
def checker(mats, m, u, v):
    """k_d rgb of checkered material row ``m`` at texture coordinates (u, v): Mitsuba's
    ``checkerboard``, colour0 where frac(s u) > 1/2 equals frac(s v) > 1/2."""
    s = mats[m, M_CS]
    # np.floor, not math.floor: numba's math.floor returns an int64 (a round trip).
    a = (u * s - np.floor(u * s)) > 0.5
    b = (v * s - np.floor(v * s)) > 0.5
    o = M_C0 if a == b else M_C1
    return mats[m, o], mats[m, o + 1], mats[m, o + 2]


@njit(cache=True, inline="always", error_model="numpy")
def surface_uv(g, prim, bu, bv, nx, ny, nz, face0, uvmode, uvs, faces, spheres):
    """Texture coordinates of a hit on primitive ``prim`` of object ``g`` at barycentrics
    (bu, bv) (only computed for textured materials).

    Spheres as Mitsuba's ``sphere``: (phi / 2 pi, theta / pi) of the object-space normal
    (nx, ny, nz: the world-space unit normal).  Meshes: interpolated vertex uvs, or the
    barycentrics (u, v) when the mesh has none (Mitsuba's convention)."""
    if uvmode[g] == UV_SPHERE:
        si = np.uint64(face0[g]) + np.uint64(prim)
        lx = spheres[si, 4] * nx + spheres[si, 5] * ny + spheres[si, 6] * nz
        ly = spheres[si, 7] * nx + spheres[si, 8] * ny + spheres[si, 9] * nz
        lz = spheres[si, 10] * nx + spheres[si, 11] * ny + spheres[si, 12] * nz
        phi = math.atan2(ly, lx)
        if phi < 0.0:
            phi += 2.0 * math.pi
        return phi * (0.5 * INV_PI), math.acos(min(1.0, max(-1.0, lz))) * INV_PI
    if uvmode[g] == UV_BARYCENTRIC:
        return bu, bv
    fi = np.uint64(face0[g]) + np.uint64(prim)
    i0, i1, i2 = np.uint64(faces[fi, 0]), np.uint64(faces[fi, 1]), np.uint64(faces[fi, 2])
    w0 = 1.0 - bu - bv
    return (
        w0 * uvs[i0, 0] + bu * uvs[i1, 0] + bv * uvs[i2, 0],
        w0 * uvs[i0, 1] + bu * uvs[i1, 1] + bv * uvs[i2, 1],
    )
