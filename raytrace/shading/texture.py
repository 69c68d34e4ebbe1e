"""Texture coordinates of a hit and the textures that replace k_d (numba, inlined): the
checkerboard and image textures, one lookup (:func:`texture_kd`) dispatching on the kind.

Geometry arrays are those of :class:`raytrace.geometry.SceneGeometry`: face0 (n_obj,)
first face row per object, uvmode (n_obj,) int32, uvs (n_v, 2), faces (n_f, 3),
spheres (n_sphere, 13) (centre, radius, object-to-world rotation rows; object g's
spheres from row face0[g]).  Material rows and the texel array are those of
:func:`raytrace.shading.layout.pack_materials`.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..geometry import UV_BARYCENTRIC, UV_SPHERE
from .brdf import INV_PI
from .layout import M_C0, M_C1, M_TEX_H, M_TEX_OFF, M_TEX_W, M_TS, MF_IMAGE


@njit(cache=True, forceinline=True, error_model="numpy")
def checker(mats, m, u, v):
    """k_d rgb of checkered material row ``m`` at texture coordinates (u, v): Mitsuba's
    ``checkerboard``, colour0 where frac(s u) > 1/2 equals frac(s v) > 1/2."""
    s = mats[m, M_TS]
    # np.floor, not math.floor: numba's math.floor returns an int64 (a round trip).
    a = (u * s - np.floor(u * s)) > 0.5
    b = (v * s - np.floor(v * s)) > 0.5
    o = M_C0 if a == b else M_C1
    return mats[m, o], mats[m, o + 1], mats[m, o + 2]


@njit(cache=True, forceinline=True, error_model="numpy")
def _wrap(x, n):
    """(i0, i1, f) for a bilinear lookup at texel position ``x`` (texel centres at
    integers) of a repeated axis of ``n`` texels: the two texels (in [0, n)) and the
    weight of the second.  Any float, NaN and infinities included, gives valid indices."""
    x0 = np.floor(x)
    f = x - x0
    if not (f >= 0.0 and f <= 1.0):  # x not finite
        x0, f = 0.0, 0.0
    i = x0 - n * np.floor(x0 / n)  # x0 mod n (exact for |x0| < 2^53)
    if not (i >= 0.0):
        i = 0.0
    if i > n - 1.0:
        i = n - 1.0
    i0 = np.uint64(i)
    i1 = i0 + np.uint64(1)
    if i1 >= np.uint64(n):
        i1 = np.uint64(0)
    return i0, i1, f


@njit(cache=True, forceinline=True, error_model="numpy")
def image(mats, texels, m, u, v):
    """k_d rgb of material row ``m`` with an image texture at texture coordinates (u, v):
    bilinear between texel centres, repeated, at (s u, s v) (s the texture's scale).  uv
    (0, 0) is the image's bottom-left corner: texel (i, j) (j from the bottom) has its
    centre at ((i + 1/2) / width, (j + 1/2) / height), as Mitsuba's ``bitmap`` with its
    rows bottom first."""
    s = mats[m, M_TS]
    w, h = mats[m, M_TEX_W], mats[m, M_TEX_H]
    off = np.uint64(mats[m, M_TEX_OFF])
    wi = np.uint64(w)
    x0, x1, fx = _wrap(u * s * w - 0.5, w)
    y0, y1, fy = _wrap(v * s * h - 0.5, h)
    r0, r1 = off + y0 * wi, off + y1 * wi
    a, b, c, d = r0 + x0, r0 + x1, r1 + x0, r1 + x1
    w00, w10 = (1.0 - fx) * (1.0 - fy), fx * (1.0 - fy)
    w01, w11 = (1.0 - fx) * fy, fx * fy
    return (
        w00 * texels[a, 0] + w10 * texels[b, 0] + w01 * texels[c, 0] + w11 * texels[d, 0],
        w00 * texels[a, 1] + w10 * texels[b, 1] + w01 * texels[c, 1] + w11 * texels[d, 1],
        w00 * texels[a, 2] + w10 * texels[b, 2] + w01 * texels[c, 2] + w11 * texels[d, 2],
    )


@njit(cache=True, forceinline=True, error_model="numpy")
def texture_kd(mats, texels, m, mflags, u, v):
    """k_d rgb of textured material row ``m`` (flags ``mflags``, MF_TEXTURE set) at texture
    coordinates (u, v): its image or its checker."""
    if mflags & MF_IMAGE:
        return image(mats, texels, m, u, v)
    return checker(mats, m, u, v)


@njit(cache=True, forceinline=True, error_model="numpy")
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
