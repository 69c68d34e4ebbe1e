"""Whitted transport: the reflection/refraction ray tree, in numba over Embree.

The illumination model (written out for users in README.md, "Illumination model"):

* At every hit, ambient ``k_a * I_a`` (``k_a`` defaults to the possibly textured ``k_d``).
* For every light, a shadow ray; if it is unoccluded the BRDF

      f(wi, wo) = k_d / pi  +  k_s (n + 2) / (2 pi) * max(0, R(wi) . wo)^n

  (Lambert plus the energy-normalised Phong lobe; ``R(wi) = 2 (N . wi) N - wi``) times the
  light's contribution ``E cos(theta_i)``: point ``I / r^2``, spot ``I falloff / r^2``
  (Mitsuba's spot falloff), directional ``E`` (irradiance at normal incidence).
* Then a mirror ray with weight ``k_r`` and a refracted ray with weight ``k_t``; with
  ``fresnel = true`` the weights are ``F k_r`` and ``(1 - F) k_t`` with the exact
  unpolarised dielectric Fresnel reflectance ``F``.  Total internal reflection sends the
  refracted weight to the mirror ray.  Refracted radiance is scaled by ``(n_i / n_t)^2``
  (radiance compresses entering a denser medium), as in Mitsuba and pbrt.
* A branch whose throughput falls below ``config.WEIGHT_CUTOFF`` is pruned, and no
  branch goes deeper than ``max_depth`` bounces.

Gouraud shading (``shading = "gouraud"`` on a mesh): the ambient-free direct part of the
model (per-light diffuse + Phong, with a shadow ray from each vertex, offset along the face
normal) is evaluated at the triangle's three vertices with the vertex normals and the
shaded ray's view direction, and interpolated at the hit by the barycentrics; the material
(k_d, possibly textured, and k_s) multiplies the interpolated light at the hit, ambient is
evaluated at the hit, and reflection and refraction still trace from the hit.  Shadows
are therefore vertex-sampled (a shadow edge smears across a triangle).  As the course
notes say, Gouraud shows Mach bands along edges (the intensity is only C0) and misplaces
or misses highlights that fall inside a triangle.  No Mitsuba BSDF expresses it; the
reference integrator (raytrace/reference/integrator.py, scalar_rgb) evaluates the same
vertex lighting with Mitsuba's own emitters and shadow rays.

Surfaces are one-sided (Mitsuba's convention): an opaque surface seen from the side its
shading normal points away from is black, unless the material is ``twosided``; a
dielectric (``transmission > 0`` or ``fresnel``) is an interface and has two sides.

The tree is walked with an explicit stack (no recursion: numba's cached recursive
functions crash on reload, see FIELD-NOTES), depth-first, accumulating
``throughput * local radiance`` into the sample.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange, types
from numba.extending import typeof_impl

from .. import config
from ..accel.embree import INVALID_GEOMETRY_ID, intersect, occluded, ray_buffer
from ..camera import camera_ray
from ..geometry import KIND_SPHERE, UV_BARYCENTRIC, UV_SPHERE

# ------------------------------------------------------------------ packed layouts
# materials: (n_mat, MAT_WORDS) float64
M_KD, M_KS, M_N, M_KA, M_KR, M_KT, M_IOR, M_FLAGS, M_C0, M_C1, M_CS, M_INV_IOR = (
    0, 3, 6, 7, 10, 13, 16, 17, 18, 21, 24, 25)
MAT_WORDS = 26
MF_FRESNEL, MF_TWOSIDED, MF_DIELECTRIC, MF_CHECKER, MF_KA_IS_KD = 1, 2, 4, 8, 16
# lights: (n_light, LIGHT_WORDS) float64
L_TYPE, L_POS, L_I, L_DIR, L_COSCUT, L_CUT, L_INVTRANS, L_COSBEAM = 0, 1, 4, 7, 10, 11, 12, 13
LIGHT_WORDS = 14
LT_POINT, LT_DIRECTIONAL, LT_SPOT = 0, 1, 2
# object flags
OF_PHONG, OF_CULL, OF_GOURAUD = 1, 2, 4
# per-row counters: (height, N_COUNTERS) int64
K_CAMERA, K_SHADOW, K_REFLECT, K_REFRACT, K_PRUNED = 0, 1, 2, 3, 4
N_COUNTERS = 5
# kernel variants: a bit mask, compiled as a constant (see _render_rows and KernelVariant)
V_RECORD, V_PROFILE, V_CULL, V_GOURAUD = 1, 2, 4, 8
# film channels: (height, width, N_CHANNELS) float32
F_RGB, F_A, F_Z, F_N, F_ALBEDO, F_DEPTH, F_RAYS = 0, 3, 4, 5, 8, 11, 12
N_CHANNELS = 13
CHANNEL_NAMES = ("R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z",
                 "albedo.R", "albedo.G", "albedo.B", "depth", "rays")

INV_PI = 1.0 / math.pi
RAY_EPSILON = config.RAY_EPSILON
WEIGHT_CUTOFF = config.WEIGHT_CUTOFF


class KernelVariant(int):
    """A kernel-variant bit mask (V_RECORD | V_PROFILE | V_CULL | V_GOURAUD) that numba
    types as its literal value, so each mask compiles (and caches) its own kernel with
    the unused code paths removed as dead code.  A plain ``int`` would be a run-time
    value, and every path would be compiled into every render."""


@typeof_impl.register(KernelVariant)
def _typeof_kernel_variant(val, c):
    return types.IntegerLiteral(int(val))


# ------------------------------------------------------------------ small kernels
@njit(cache=True, inline="always", error_model="numpy")
def _variant_flags(variant):
    """(recording, profiling, has_cull) of a kernel-variant mask: constants in a kernel
    compiled for a :class:`KernelVariant`."""
    return (variant & V_RECORD) != 0, (variant & V_PROFILE) != 0, (variant & V_CULL) != 0


@njit(cache=True, inline="always", error_model="numpy")
def _hash(x):
    """splitmix64 finaliser: a well-mixed uint64 from a uint64."""
    x = (x + np.uint64(0x9E3779B97F4A7C15))
    x = (x ^ (x >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    x = (x ^ (x >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return x ^ (x >> np.uint64(31))


@njit(cache=True, inline="always", error_model="numpy")
def _pixel_key(seed, pixel):
    """The random stream key of one pixel, for :func:`_jitter`."""
    return _hash(np.uint64(seed) ^ _hash(np.uint64(pixel) * np.uint64(0x100000001B3)))


@njit(cache=True, inline="always", error_model="numpy")
def _jitter(key, sample):
    """Two deterministic uniforms in [0, 1) for sample ``sample`` of the pixel whose
    :func:`_pixel_key` is ``key``: the high and low 32 bits of output ``sample`` of the
    SplitMix64 stream started at ``key`` (one hash per sample, not one per dimension)."""
    h = _hash(key + np.uint64(sample) * np.uint64(0x9E3779B97F4A7C15))
    return ((h >> np.uint64(32)) * (1.0 / 4294967296.0),
            (h & np.uint64(0xFFFFFFFF)) * (1.0 / 4294967296.0))


@njit(cache=True, inline="always", error_model="numpy")
def fresnel_dielectric(cos_i, eta):
    """Unpolarised Fresnel reflectance of a smooth dielectric interface.

    cos_i : cosine of the incident angle, in (0, 1].  eta : n_t / n_i.
    Returns (F, cos_t); cos_t = 0 and F = 1 under total internal reflection.
    """
    return _fresnel(cos_i, eta, 1.0 / eta)


@njit(cache=True, inline="always", error_model="numpy")
def _fresnel(cos_i, eta, inv_eta):
    """:func:`fresnel_dielectric` given ``inv_eta = 1 / eta`` too (the ray tree keeps
    both, so that a glass hit costs one division, not five)."""
    sin2_t = (1.0 - cos_i * cos_i) * (inv_eta * inv_eta)
    if sin2_t >= 1.0:
        return 1.0, 0.0
    cos_t = math.sqrt(1.0 - sin2_t)
    # rs = (cos_i - eta cos_t) / (cos_i + eta cos_t), rp = (eta cos_i - cos_t) / (eta cos_i
    # + cos_t), over their common denominator: one division instead of two.
    a, b = cos_i + eta * cos_t, eta * cos_i + cos_t
    ns, np_ = (cos_i - eta * cos_t) * b, (eta * cos_i - cos_t) * a
    den = a * b
    return 0.5 * (ns * ns + np_ * np_) / (den * den), cos_t


@njit(cache=True, inline="always", error_model="numpy")
def refract_direction(dx, dy, dz, nx, ny, nz, cos_i, cos_t, eta):
    """Snell refraction of unit direction d at unit normal n (n on the incident side,
    cos_i = -d.n > 0), with eta = n_t / n_i and cos_t from :func:`fresnel_dielectric`:
    ``t = d / eta + (cos_i / eta - cos_t) n`` (unit length)."""
    return _refract(dx, dy, dz, nx, ny, nz, cos_i, cos_t, 1.0 / eta)


@njit(cache=True, inline="always", error_model="numpy")
def _refract(dx, dy, dz, nx, ny, nz, cos_i, cos_t, inv_eta):
    """:func:`refract_direction` given ``inv_eta = 1 / eta``."""
    k = cos_i * inv_eta - cos_t
    return dx * inv_eta + k * nx, dy * inv_eta + k * ny, dz * inv_eta + k * nz


@njit(cache=True, inline="always", error_model="numpy")
def _checker(mats, m, u, v):
    s = mats[m, M_CS]
    # np.floor, not math.floor: numba's math.floor returns an int64 (a round trip).
    a = (u * s - np.floor(u * s)) > 0.5
    b = (v * s - np.floor(v * s)) > 0.5
    o = M_C0 if a == b else M_C1
    return mats[m, o], mats[m, o + 1], mats[m, o + 2]


@njit(cache=True, inline="always", error_model="numpy")
def _face_row(face0, g, prim):
    """Row of hit triangle ``prim`` of object ``g`` in the flat face arrays, unsigned
    (numba then skips the negative-index wraparound on every load that uses it)."""
    return np.uint64(face0[g]) + np.uint64(prim)


@njit(cache=True, inline="always", error_model="numpy")
def _face(face0, faces, g, prim):
    """:func:`_face_row` and the triangle's three vertex rows, unsigned."""
    fi = _face_row(face0, g, prim)
    return fi, np.uint64(faces[fi, 0]), np.uint64(faces[fi, 1]), np.uint64(faces[fi, 2])


@njit(cache=True, inline="always", error_model="numpy")
def _surface(g, prim, bu, bv, ox, oy, oz, dx, dy, dz, t,
             kind, face0, oflags, verts, vnormals, faces, fnormals, spheres):
    """Hit point, unit geometric normal and unit shading normal of a hit."""
    if kind[g] == KIND_SPHERE:
        cx, cy, cz, r = spheres[g, 0], spheres[g, 1], spheres[g, 2], spheres[g, 3]
        # p = o + t d from Embree's float32 t is within ~1e-7 relative of the sphere, so
        # (p - c) / r is unit to that accuracy (no square root on the critical path).
        px, py, pz = ox + t * dx, oy + t * dy, oz + t * dz
        inv = 1.0 / r
        nx, ny, nz = (px - cx) * inv, (py - cy) * inv, (pz - cz) * inv
        return px, py, pz, nx, ny, nz, nx, ny, nz
    fi, i0, i1, i2 = _face(face0, faces, g, prim)
    w0 = 1.0 - bu - bv
    px = w0 * verts[i0, 0] + bu * verts[i1, 0] + bv * verts[i2, 0]
    py = w0 * verts[i0, 1] + bu * verts[i1, 1] + bv * verts[i2, 1]
    pz = w0 * verts[i0, 2] + bu * verts[i1, 2] + bv * verts[i2, 2]
    gx, gy, gz = fnormals[fi, 0], fnormals[fi, 1], fnormals[fi, 2]
    if oflags[g] & OF_PHONG:
        sx = w0 * vnormals[i0, 0] + bu * vnormals[i1, 0] + bv * vnormals[i2, 0]
        sy = w0 * vnormals[i0, 1] + bu * vnormals[i1, 1] + bv * vnormals[i2, 1]
        sz = w0 * vnormals[i0, 2] + bu * vnormals[i1, 2] + bv * vnormals[i2, 2]
        ln = math.sqrt(sx * sx + sy * sy + sz * sz)
        if ln > 1e-12:
            return px, py, pz, gx, gy, gz, sx / ln, sy / ln, sz / ln
    return px, py, pz, gx, gy, gz, gx, gy, gz


@njit(cache=True, inline="always", error_model="numpy")
def _surface_uv(g, prim, bu, bv, nx, ny, nz, face0, uvmode, uvs, faces, spheres):
    """Texture coordinates of a hit (only computed for textured materials).

    Spheres as Mitsuba's ``sphere``: (phi / 2 pi, theta / pi) of the object-space normal
    (nx, ny, nz: the world-space unit normal).  Meshes: interpolated vertex uvs, or the
    barycentrics (u, v) when the mesh has none (Mitsuba's convention)."""
    if uvmode[g] == UV_SPHERE:
        lx = spheres[g, 4] * nx + spheres[g, 5] * ny + spheres[g, 6] * nz
        ly = spheres[g, 7] * nx + spheres[g, 8] * ny + spheres[g, 9] * nz
        lz = spheres[g, 10] * nx + spheres[g, 11] * ny + spheres[g, 12] * nz
        phi = math.atan2(ly, lx)
        if phi < 0.0:
            phi += 2.0 * math.pi
        return phi * (0.5 * INV_PI), math.acos(min(1.0, max(-1.0, lz))) * INV_PI
    if uvmode[g] == UV_BARYCENTRIC:
        return bu, bv
    fi, i0, i1, i2 = _face(face0, faces, g, prim)
    w0 = 1.0 - bu - bv
    return (w0 * uvs[i0, 0] + bu * uvs[i1, 0] + bv * uvs[i2, 0],
            w0 * uvs[i0, 1] + bu * uvs[i1, 1] + bv * uvs[i2, 1])


@njit(cache=True, inline="always", error_model="numpy")
def _closest(scene, f, u, ox, oy, oz, dx, dy, dz, tfar, has_cull,
             kind, face0, oflags, fnormals, spheres):
    """Closest hit, skipping back faces of objects with ``cull_backfaces``.

    Returns (geomID, t, prim, u, v); geomID = INVALID_GEOMETRY_ID on a miss.
    """
    tnear = 0.0
    while True:
        g = intersect(scene, f, u, ox, oy, oz, dx, dy, dz, tnear, tfar)
        if g == INVALID_GEOMETRY_ID:
            return g, 0.0, 0, 0.0, 0.0
        t = np.float64(f[8])
        prim = u[17]
        if has_cull and (oflags[g] & OF_CULL):
            if kind[g] == KIND_SPHERE:
                ndx = ox + t * dx - spheres[g, 0]
                ndy = oy + t * dy - spheres[g, 1]
                ndz = oz + t * dz - spheres[g, 2]
            else:
                fi = _face_row(face0, g, prim)
                ndx, ndy, ndz = fnormals[fi, 0], fnormals[fi, 1], fnormals[fi, 2]
            if dx * ndx + dy * ndy + dz * ndz > 0.0:
                tnear = t + RAY_EPSILON * (1.0 + t)
                continue
        return g, t, prim, np.float64(f[15]), np.float64(f[16])


@njit(cache=True, inline="always", error_model="numpy")
def _blocked(scene, f, u, ox, oy, oz, dx, dy, dz, tfar, has_cull,
             kind, face0, oflags, fnormals, spheres):
    """Shadow test on the segment (0, tfar)."""
    if not has_cull:
        return occluded(scene, f, u, ox, oy, oz, dx, dy, dz, 0.0, tfar)
    g, _t, _p, _u, _v = _closest(scene, f, u, ox, oy, oz, dx, dy, dz, tfar, has_cull,
                                 kind, face0, oflags, fnormals, spheres)
    return g != INVALID_GEOMETRY_ID


# ------------------------------------------------------------------ the ray tree
@njit(cache=True, inline="always", error_model="numpy")
def _record(rec, rec_idx, row, ox, oy, oz, dx, dy, dz, tfar, kind):
    i = rec_idx[row]
    rec[i, 0], rec[i, 1], rec[i, 2] = ox, oy, oz
    rec[i, 3], rec[i, 4], rec[i, 5] = dx, dy, dz
    rec[i, 6], rec[i, 7] = tfar, kind
    rec_idx[row] = i + 1



# ------------------------------------------------------------------ direct light
@njit(cache=True, inline="always", error_model="numpy")
def light_facing(lights, k, px, py, pz, nx, ny, nz, gx, gy, gz):
    """Light k as seen from p with unit shading normal n and geometric normal g (viewer's
    side): (lights p, lx, ly, lz, dist, E rgb, cos_i) with (lx, ly, lz) the unit direction
    to the light, dist its distance (inf for directional) and E the irradiance it sends
    at normal incidence: point ``I / r^2``, spot ``I falloff / r^2`` (Mitsuba 3's falloff),
    directional ``E``.  ``lights p`` is False when the light sends nothing or lies below
    either normal (then no shadow ray is needed, and the other values are meaningless).

    The two facing tests use the unnormalised direction (the same signs), so the branch
    on them does not wait for the square root and the division.
    """
    lt = lights[k, L_TYPE]
    er, eg, eb = lights[k, L_I], lights[k, L_I + 1], lights[k, L_I + 2]
    if lt == LT_DIRECTIONAL:
        lx, ly, lz = -lights[k, L_DIR], -lights[k, L_DIR + 1], -lights[k, L_DIR + 2]
        cos_i = nx * lx + ny * ly + nz * lz
        ok = (er > 0.0 or eg > 0.0 or eb > 0.0) and cos_i > 0.0 and gx * lx + gy * ly + gz * lz > 0.0
        return ok, lx, ly, lz, np.inf, er, eg, eb, cos_i
    wx, wy, wz = lights[k, L_POS] - px, lights[k, L_POS + 1] - py, lights[k, L_POS + 2] - pz
    nw = nx * wx + ny * wy + nz * wz
    if not (nw > 0.0 and gx * wx + gy * wy + gz * wz > 0.0):
        return False, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    dist = math.sqrt(wx * wx + wy * wy + wz * wz)
    inv = 1.0 / dist
    lx, ly, lz = wx * inv, wy * inv, wz * inv
    scale = inv * inv
    if lt == LT_SPOT:
        # Mitsuba 3 spot: full inside beam_width, linear in angle to 0 at cutoff_angle.
        cos_t = -(lx * lights[k, L_DIR] + ly * lights[k, L_DIR + 1] + lz * lights[k, L_DIR + 2])
        if cos_t <= lights[k, L_COSCUT]:
            scale = 0.0
        elif cos_t < lights[k, L_COSBEAM]:
            scale *= (lights[k, L_CUT] - math.acos(min(1.0, cos_t))) * lights[k, L_INVTRANS]
    er, eg, eb = er * scale, eg * scale, eb * scale
    ok = er > 0.0 or eg > 0.0 or eb > 0.0
    return ok, lx, ly, lz, dist, er, eg, eb, nw * inv


@njit(cache=True, inline="always", error_model="numpy")
def phong_lobe(cos_i, nx, ny, nz, lx, ly, lz, wox, woy, woz, shin):
    """The normalised Phong lobe (n + 2) / (2 pi) max(0, R . wo)^n, R = 2 (N.L) N - L."""
    rdot = (2.0 * cos_i * nx - lx) * wox + (2.0 * cos_i * ny - ly) * woy + (2.0 * cos_i * nz - lz) * woz
    if rdot > 0.0:
        return (shin + 2.0) * (0.5 * INV_PI) * rdot ** shin
    return 0.0


@njit(cache=True, inline="always", error_model="numpy")
def _direct_light(scene, f, u, variant, kind, face0, oflags, fnormals, spheres, lights,
                  px, py, pz, nx, ny, nz, gx, gy, gz, wox, woy, woz, shin, has_spec,
                  counts, row, depth, dcounts, rec, rec_idx):
    """Direct light at point p with unit shading normal n and geometric normal g (both on
    the viewer's side), seen from direction wo: one shadow ray per light.

    Returns (D rgb, S rgb, shadow rays) such that the reflected radiance is
    ``k_d D + k_s S``: ``D = sum E cos(theta_i) / pi`` and
    ``S = sum (n + 2) / (2 pi) max(0, R . wo)^n E cos(theta_i)`` over the unoccluded lights.
    A light below either normal does not light the point.  ``variant``: as in
    :func:`_render_rows`.
    """
    recording, profiling, has_cull = _variant_flags(variant)
    dr = dg = db = sr = sg = sb = 0.0
    nsh = 0
    eps = RAY_EPSILON * (1.0 + max(abs(px), abs(py), abs(pz)))
    sox, soy, soz = px + eps * gx, py + eps * gy, pz + eps * gz
    for k in range(lights.shape[0]):
        ok, lx, ly, lz, dist, er, eg, eb, cos_i = light_facing(lights, k, px, py, pz, nx, ny, nz,
                                                               gx, gy, gz)
        if not ok:
            continue
        counts[K_SHADOW] += 1
        if profiling:
            dcounts[row, depth, K_SHADOW] += 1
        nsh += 1
        tmax = dist - 2.0 * eps if dist < np.inf else np.inf
        if recording:
            _record(rec, rec_idx, row, sox, soy, soz, lx, ly, lz, tmax, 3)
        if _blocked(scene, f, u, sox, soy, soz, lx, ly, lz, tmax, has_cull,
                    kind, face0, oflags, fnormals, spheres):
            continue
        dr += INV_PI * er * cos_i
        dg += INV_PI * eg * cos_i
        db += INV_PI * eb * cos_i
        if has_spec:
            fs = phong_lobe(cos_i, nx, ny, nz, lx, ly, lz, wox, woy, woz, shin)
            sr += fs * er * cos_i
            sg += fs * eg * cos_i
            sb += fs * eb * cos_i
    return dr, dg, db, sr, sg, sb, nsh


# ------------------------------------------------------------------ Gouraud
@njit(cache=True, error_model="numpy")
def _gouraud_direct(scene, f, u, variant, kind, face0, oflags, verts, vnormals, faces,
                    fnormals, spheres, lights, fi, bu, bv, nsgn, gx, gy, gz, wox, woy, woz,
                    shin, has_spec, counts, row, depth, dcounts, rec, rec_idx):
    """Direct light of a Gouraud hit on face ``fi``: :func:`_direct_light` evaluated at
    the three vertices (vertex normal times ``nsgn``, the hit's side; geometric normal
    (gx, gy, gz) towards the incoming ray; view direction ``wo`` the shaded ray's, the same
    for the three vertices), each with its own shadow rays, then interpolated by the
    barycentrics (1 - bu - bv, bu, bv).  Returns (D rgb, S rgb, shadow rays) with the
    radiance ``k_d D + k_s S`` (the material is applied at the hit, so textures stay sharp).
    """
    dr = dg = db = sr = sg = sb = 0.0
    nsh = 0
    for c in range(3):
        wgt = 1.0 - bu - bv if c == 0 else (bu if c == 1 else bv)
        vi = faces[fi, c]
        vdr, vdg, vdb, vsr, vsg, vsb, vn = _direct_light(
            scene, f, u, variant, kind, face0, oflags, fnormals, spheres, lights,
            verts[vi, 0], verts[vi, 1], verts[vi, 2],
            nsgn * vnormals[vi, 0], nsgn * vnormals[vi, 1], nsgn * vnormals[vi, 2],
            gx, gy, gz, wox, woy, woz, shin, has_spec, counts, row, depth, dcounts, rec, rec_idx)
        dr += wgt * vdr
        dg += wgt * vdg
        db += wgt * vdb
        sr += wgt * vsr
        sg += wgt * vsg
        sb += wgt * vsb
        nsh += vn
    return dr, dg, db, sr, sg, sb, nsh


@njit(cache=True, inline="always", error_model="numpy")
def _trace_sample(scene, f, u, prays, phits, k, max_depth, env, variant,
                  kind, face0, uvmode, omat, oflags, verts, vnormals, uvs, faces, fnormals, spheres,
                  mats, lights, stack, istack, counts, row, aov, rec, rec_idx, dcounts):
    """Radiance along camera ray ``prays[k]`` (origin xyz, direction xyz), whose closest
    hit ``phits[k]`` (t, u, v, geomID, primID as float64) the caller has already traced
    (camera rays go to Embree as one batch per row; the ray is counted and recorded
    there).  ``env`` (6,): background and ambient radiance.  ``aov`` (8,) receives: hit
    flag, Z, N xyz, albedo rgb.

    The geometry arrays are separate arguments, not a tuple: unpacking a tuple of arrays
    here costs an atomic reference-count increment and decrement per array per sample,
    which profiling showed was a third of the render time.  (Keep the argument count at
    30 or below: CPython passes longer calls as *args, which numba cannot inline.)

    stack : (max_depth + 3, 9) float64 scratch (origin, direction, throughput);
    istack : (max_depth + 3, 2) int64 scratch (depth, kind: 0 camera, 1 reflection,
    2 refraction).  ``variant``: the kernel's mask (:func:`_render_rows`).  ``rec``
    (n, 8) float32, with V_RECORD, receives every ray traced (origin, direction, tfar,
    kind) at row ``rec_idx[row]`` (benchmarks replay them through Embree alone).
    ``dcounts`` (H, max_depth + 2, N_COUNTERS) int64, with V_PROFILE, counts rays by
    tree depth and kind (profiling; pruned branches at the depth
    they would have had).  Returns (r, g, b, deepest depth reached, rays traced).
    """
    recording, profiling, has_cull = _variant_flags(variant)
    ox, oy, oz, dx, dy, dz = prays[k, 0], prays[k, 1], prays[k, 2], prays[k, 3], prays[k, 4], prays[k, 5]
    t0, bu0, bv0 = phits[k, 0], phits[k, 1], phits[k, 2]
    g0, prim0 = np.uint32(phits[k, 3]), np.uint32(phits[k, 4])
    bg0, bg1, bg2, amb0, amb1, amb2 = env[0], env[1], env[2], env[3], env[4], env[5]
    lr = 0.0
    lg = 0.0
    lb = 0.0
    deepest = 0
    rays = 0
    sp = 0
    stack[0, 0], stack[0, 1], stack[0, 2] = ox, oy, oz
    stack[0, 3], stack[0, 4], stack[0, 5] = dx, dy, dz
    stack[0, 6], stack[0, 7], stack[0, 8] = 1.0, 1.0, 1.0
    istack[0, 0], istack[0, 1] = 0, 0
    sp = 1
    while sp > 0:
        sp -= 1
        ox, oy, oz = stack[sp, 0], stack[sp, 1], stack[sp, 2]
        dx, dy, dz = stack[sp, 3], stack[sp, 4], stack[sp, 5]
        wr, wg, wb = stack[sp, 6], stack[sp, 7], stack[sp, 8]
        depth, rkind = istack[sp, 0], istack[sp, 1]
        rays += 1
        if depth > deepest:
            deepest = depth
        if rkind == 0:
            g, t, prim, bu, bv = g0, t0, prim0, bu0, bv0
        else:
            counts[rkind + 1] += 1
            if profiling:
                dcounts[row, depth, rkind + 1] += 1
            if recording:
                _record(rec, rec_idx, row, ox, oy, oz, dx, dy, dz, np.inf, rkind)
            g, t, prim, bu, bv = _closest(scene, f, u, ox, oy, oz, dx, dy, dz, np.inf, has_cull,
                                          kind, face0, oflags, fnormals, spheres)
        if g == INVALID_GEOMETRY_ID:
            lr += wr * bg0
            lg += wg * bg1
            lb += wb * bg2
            if depth == 0:  # every depth-0 path writes all of aov
                aov[:] = 0.0
            continue
        px, py, pz, gx, gy, gz, nx, ny, nz = _surface(
            g, prim, bu, bv, ox, oy, oz, dx, dy, dz, t,
            kind, face0, oflags, verts, vnormals, faces, fnormals, spheres)
        m = np.uint64(omat[g])
        mflags = int(mats[m, M_FLAGS])
        dielectric = (mflags & MF_DIELECTRIC) != 0
        if mflags & MF_CHECKER:
            uu, vv = _surface_uv(g, prim, bu, bv, nx, ny, nz, face0, uvmode, uvs, faces, spheres)
            kdr, kdg, kdb = _checker(mats, m, uu, vv)
        else:
            kdr, kdg, kdb = mats[m, M_KD], mats[m, M_KD + 1], mats[m, M_KD + 2]
        # Orient: geometric normal towards the incoming side, for ray offsets.
        if dx * gx + dy * gy + dz * gz > 0.0:
            gx, gy, gz = -gx, -gy, -gz
        cos_o = -(dx * nx + dy * ny + dz * nz)
        entering = cos_o > 0.0
        nsgn = 1.0
        if not entering:
            if dielectric or (mflags & MF_TWOSIDED):
                nx, ny, nz = -nx, -ny, -nz
                cos_o = -cos_o
                nsgn = -1.0
            else:
                if depth == 0:
                    aov[0], aov[1] = 1.0, t
                    aov[2], aov[3], aov[4] = nx, ny, nz
                    aov[5], aov[6], aov[7] = 0.0, 0.0, 0.0
                continue  # the back of a one-sided surface: black
        if depth == 0:
            aov[0], aov[1] = 1.0, t
            aov[2], aov[3], aov[4] = nx, ny, nz
            aov[5], aov[6], aov[7] = kdr, kdg, kdb
        eps = RAY_EPSILON * (1.0 + max(abs(px), abs(py), abs(pz)))
        # ---------------------------------------------------------- ambient
        if mflags & MF_KA_IS_KD:
            kar, kag, kab = kdr, kdg, kdb
        else:
            kar, kag, kab = mats[m, M_KA], mats[m, M_KA + 1], mats[m, M_KA + 2]
        lr += wr * kar * amb0
        lg += wg * kag * amb1
        lb += wb * kab * amb2
        # ---------------------------------------------------------- direct light
        ksr, ksg, ksb = mats[m, M_KS], mats[m, M_KS + 1], mats[m, M_KS + 2]
        shin = mats[m, M_N]
        has_diffuse = kdr > 0.0 or kdg > 0.0 or kdb > 0.0
        has_spec = ksr > 0.0 or ksg > 0.0 or ksb > 0.0
        if ((variant & V_GOURAUD) and (has_diffuse or has_spec) and (oflags[g] & OF_GOURAUD)
                and kind[g] != KIND_SPHERE):
            # Gouraud: the model at the three vertices, interpolated by the barycentrics
            gdr, gdg, gdb, gsr, gsg, gsb, nsh = _gouraud_direct(
                scene, f, u, variant, kind, face0, oflags, verts, vnormals, faces, fnormals,
                spheres, lights, face0[g] + prim, bu, bv, nsgn, gx, gy, gz, -dx, -dy, -dz,
                mats[m, M_N], has_spec, counts, row, depth, dcounts, rec, rec_idx)
            rays += nsh
            lr += wr * (kdr * gdr + ksr * gsr)
            lg += wg * (kdg * gdg + ksg * gsg)
            lb += wb * (kdb * gdb + ksb * gsb)
        elif has_diffuse or has_spec:
            ddr, ddg, ddb, dsr, dsg, dsb, nsh = _direct_light(
                scene, f, u, variant, kind, face0, oflags, fnormals, spheres, lights,
                px, py, pz, nx, ny, nz, gx, gy, gz, -dx, -dy, -dz, shin, has_spec,
                counts, row, depth, dcounts, rec, rec_idx)
            rays += nsh
            lr += wr * (kdr * ddr + ksr * dsr)
            lg += wg * (kdg * ddg + ksg * dsg)
            lb += wb * (kdb * ddb + ksb * dsb)
        # ---------------------------------------------------------- secondary rays
        if depth >= max_depth:
            continue
        krr, krg, krb = mats[m, M_KR], mats[m, M_KR + 1], mats[m, M_KR + 2]
        ktr, ktg, ktb = mats[m, M_KT], mats[m, M_KT + 1], mats[m, M_KT + 2]
        if not (krr > 0.0 or krg > 0.0 or krb > 0.0 or ktr > 0.0 or ktg > 0.0 or ktb > 0.0):
            continue
        cos_i = cos_o
        # reflection direction about the shading normal
        rx, ry, rz = dx + 2.0 * cos_i * nx, dy + 2.0 * cos_i * ny, dz + 2.0 * cos_i * nz
        tx = ty = tz = 0.0
        refract = False
        fr = 1.0
        radiance_scale = 1.0
        if ktr > 0.0 or ktg > 0.0 or ktb > 0.0:
            if entering:
                eta, inv_eta = mats[m, M_IOR], mats[m, M_INV_IOR]
            else:
                eta, inv_eta = mats[m, M_INV_IOR], mats[m, M_IOR]
            fr, cos_t = _fresnel(cos_i, eta, inv_eta)
            if cos_t > 0.0:
                refract = True
                tx, ty, tz = _refract(dx, dy, dz, nx, ny, nz, cos_i, cos_t, inv_eta)
                radiance_scale = inv_eta * inv_eta
        if mflags & MF_FRESNEL:
            cr, cg, cb = krr * fr, krg * fr, krb * fr
            ft = (1.0 - fr) * radiance_scale
            tr, tg, tb = ktr * ft, ktg * ft, ktb * ft
        else:
            cr, cg, cb = krr, krg, krb
            tr, tg, tb = ktr * radiance_scale, ktg * radiance_scale, ktb * radiance_scale
            if not refract:  # total internal reflection: the transmitted share reflects
                cr, cg, cb = cr + ktr, cg + ktg, cb + ktb
        for child in range(2):
            if child == 0:
                cwr, cwg, cwb = wr * cr, wg * cg, wb * cb
                cdx, cdy, cdz = rx, ry, rz
                sgn = 1.0
            else:
                if not refract:
                    break
                cwr, cwg, cwb = wr * tr, wg * tg, wb * tb
                cdx, cdy, cdz = tx, ty, tz
                sgn = -1.0
            wmax = max(cwr, cwg, cwb)
            if wmax <= 0.0:
                continue
            if wmax < WEIGHT_CUTOFF:
                counts[K_PRUNED] += 1
                if profiling:
                    dcounts[row, depth + 1, K_PRUNED] += 1
                continue
            ln = 1.0 / math.sqrt(cdx * cdx + cdy * cdy + cdz * cdz)
            stack[sp, 0] = px + sgn * eps * gx
            stack[sp, 1] = py + sgn * eps * gy
            stack[sp, 2] = pz + sgn * eps * gz
            stack[sp, 3], stack[sp, 4], stack[sp, 5] = cdx * ln, cdy * ln, cdz * ln
            stack[sp, 6], stack[sp, 7], stack[sp, 8] = cwr, cwg, cwb
            istack[sp, 0] = depth + 1
            istack[sp, 1] = 1 + child
            sp += 1
    return lr, lg, lb, deepest, rays


@njit(cache=True, error_model="numpy", _nrt=False, fastmath={"nsz", "arcp", "contract", "afn", "reassoc"})
def _render_row(scene, j, width, height, nx_s, ny_s, seed, jitter, max_depth, cam, env, variant,
                geo, mats, lights, film, counts, rec, rec_idx, dcounts, f, u, stack, istack, aov,
                prays, phits, rowc):
    """Render image row ``j`` into ``film[j]`` (see :func:`_render_rows`), with the
    caller's scratch arrays (f, u: an RTCRayHit; stack, istack: the ray tree; aov;
    prays (W spp, 6), phits (W spp, 5): the row's camera rays and their hits; rowc
    (N_COUNTERS,): the row's ray counters, private to the thread until the row is done,
    so that threads never write to the same cache line per ray).

    Compiled without numba's reference counting (``_nrt=False``): every array this
    function and the ray tree inlined into it touch is allocated by the caller, and the
    atomic increments and decrements numba emits for each array handed to an inlined
    function were, measured with perf, a third of the render time.  The ray tree is
    inlined here, in a plain function: inlined into the parallel loop body it made
    numba's compile 3x slower for no gain at run time.
    """
    recording, profiling, has_cull = _variant_flags(variant)
    spp = nx_s * ny_s
    inv_spp = 1.0 / spp
    kind, face0, uvmode, omat, oflags, verts, vnormals, uvs, faces, fnormals, spheres = geo
    # ---------------------------------------------------------- camera rays, one batch
    # Generating and tracing the row's camera rays in a tight loop, before any shading,
    # runs Embree much faster than interleaving it with the ray tree (measured: the
    # primary-only render went from 0.19 s to 0.11 s on whitted.toml, 1 thread).
    n = width * spp
    for i in range(width):
        key = _pixel_key(seed, j * width + i)
        for iy in range(ny_s):
            for ix in range(nx_s):
                s = iy * nx_s + ix  # sample s lies in stratum (ix, iy)
                if jitter:
                    jx, jy = _jitter(key, s)
                else:
                    jx = jy = 0.5
                k = i * spp + s
                (prays[k, 0], prays[k, 1], prays[k, 2],
                 prays[k, 3], prays[k, 4], prays[k, 5]) = camera_ray(
                    cam, i, j, (ix + jx) / nx_s, (iy + jy) / ny_s, width, height)
    for k in range(n):
        if recording:
            _record(rec, rec_idx, j, prays[k, 0], prays[k, 1], prays[k, 2], prays[k, 3], prays[k, 4],
                    prays[k, 5], np.inf, 0)
        g, t, prim, bu, bv = _closest(scene, f, u, prays[k, 0], prays[k, 1], prays[k, 2], prays[k, 3],
                                      prays[k, 4], prays[k, 5], np.inf, has_cull,
                                      kind, face0, oflags, fnormals, spheres)
        phits[k, 0], phits[k, 1], phits[k, 2], phits[k, 3], phits[k, 4] = t, bu, bv, g, prim
    rowc[:] = 0
    rowc[K_CAMERA] = n
    if profiling:
        dcounts[j, 0, K_CAMERA] += n
    # ---------------------------------------------------------- shading and the ray tree
    for i in range(width):
        sr = sg = sb = 0.0
        hits = 0
        zsum = 0.0
        nsx = nsy = nsz = 0.0
        alr = alg = alb = 0.0
        deepest = 0
        rays = 0
        for s in range(spp):
            k = i * spp + s
            r, g, b, dpt, nr = _trace_sample(
                scene, f, u, prays, phits, k, max_depth, env, variant,
                kind, face0, uvmode, omat, oflags, verts, vnormals, uvs, faces, fnormals, spheres,
                mats, lights, stack, istack, rowc, j, aov, rec, rec_idx, dcounts)
            # No NaN or Inf reaches the film.
            if not (math.isfinite(r) and math.isfinite(g) and math.isfinite(b)):
                r = g = b = 0.0
            sr += r
            sg += g
            sb += b
            rays += nr
            if dpt > deepest:
                deepest = dpt
            if aov[0] > 0.0:
                hits += 1
                zsum += aov[1]
                nsx += aov[2]
                nsy += aov[3]
                nsz += aov[4]
            alr += aov[5]
            alg += aov[6]
            alb += aov[7]
        film[j, i, F_RGB] = sr * inv_spp
        film[j, i, F_RGB + 1] = sg * inv_spp
        film[j, i, F_RGB + 2] = sb * inv_spp
        film[j, i, F_A] = hits * inv_spp
        if hits > 0:
            film[j, i, F_Z] = zsum / hits
            ln = math.sqrt(nsx * nsx + nsy * nsy + nsz * nsz)
            if ln > 0.0:
                film[j, i, F_N] = nsx / ln
                film[j, i, F_N + 1] = nsy / ln
                film[j, i, F_N + 2] = nsz / ln
        film[j, i, F_ALBEDO] = alr * inv_spp
        film[j, i, F_ALBEDO + 1] = alg * inv_spp
        film[j, i, F_ALBEDO + 2] = alb * inv_spp
        film[j, i, F_DEPTH] = deepest
        film[j, i, F_RAYS] = rays
    for c in range(N_COUNTERS):
        counts[j, c] += rowc[c]


@njit(cache=True, parallel=True, error_model="numpy")
def _render_rows(scene, rows, width, height, nx_s, ny_s, seed, jitter, max_depth, cam, bg, amb,
                 variant, geo, mats, lights, film, counts, rec, rec_idx, dcounts):
    """Render the given rows into ``film`` (height, width, N_CHANNELS) float32.

    Samples: an ``nx_s x ny_s`` stratified grid per pixel (jittered unless ``jitter`` is
    False), box filter.  Rows are independent; each writes only its own film row and
    counter row, so threads never share memory.

    ``variant`` is a bit mask of the code paths a render needs: V_RECORD (store every ray
    in ``rec``), V_PROFILE (count rays by depth into ``dcounts``), V_CULL (some object
    culls back faces), V_GOURAUD (some mesh is Gouraud shaded).  It is compiled in as a
    constant (pass a :class:`KernelVariant`: one cached kernel per mask), so a plain
    render carries none of the others' code: compiling culling and Gouraud shading in,
    unused, costs 7-8 % on whitted.toml (``benchmarks/kernel_ab.py variants``).
    """
    env = np.empty(6)
    env[0], env[1], env[2], env[3], env[4], env[5] = bg[0], bg[1], bg[2], amb[0], amb[1], amb[2]
    n = width * nx_s * ny_s
    for k in prange(rows.shape[0]):
        f, u = ray_buffer()
        stack = np.empty((max_depth + 3, 9))
        istack = np.empty((max_depth + 3, 2), np.int64)
        aov = np.empty(8)
        prays = np.empty((n, 6))
        phits = np.empty((n, 5))
        rowc = np.zeros(N_COUNTERS, np.int64)
        _render_row(scene, rows[k], width, height, nx_s, ny_s, seed, jitter, max_depth, cam, env,
                    variant, geo, mats, lights, film, counts, rec, rec_idx, dcounts, f, u, stack,
                    istack, aov, prays, phits, rowc)


@njit(cache=True, parallel=True, error_model="numpy")
def replay_embree(scene, rec, counts, n_threads):
    """Trace recorded rays with Embree alone (no shading): closest hit for camera and
    secondary rays, occlusion for shadow rays (kind 3).  counts (n_threads_chunks,) int64
    receives hits per chunk, so the work cannot be optimised away.

    The chunks are dealt to the ``n_threads`` threads (``numba.get_num_threads()``) in
    turn, thread t tracing chunks t, t + n_threads, ..., as the renderer deals its rows,
    so that neither side loses time to one thread finishing early."""
    n = rec.shape[0]
    chunks = counts.shape[0]
    for t in prange(n_threads):
        f, u = ray_buffer()
        for c in range(t, chunks, n_threads):
            hits = 0
            for i in range(c * n // chunks, (c + 1) * n // chunks):
                if rec[i, 7] == 3:
                    if occluded(scene, f, u, rec[i, 0], rec[i, 1], rec[i, 2], rec[i, 3],
                                rec[i, 4], rec[i, 5], 0.0, rec[i, 6]):
                        hits += 1
                else:
                    if intersect(scene, f, u, rec[i, 0], rec[i, 1], rec[i, 2], rec[i, 3],
                                 rec[i, 4], rec[i, 5], 0.0, np.inf) != INVALID_GEOMETRY_ID:
                        hits += 1
            counts[c] = hits


# ------------------------------------------------------------------ packing
def pack_materials(scene) -> tuple[np.ndarray, dict]:
    """(n_mat, MAT_WORDS) float64 and name -> row."""
    names = list(scene.materials)
    out = np.zeros((max(1, len(names)), MAT_WORDS))
    for r, name in enumerate(names):
        m = scene.materials[name]
        out[r, M_KD:M_KD + 3] = m.diffuse
        out[r, M_KS:M_KS + 3] = m.specular
        out[r, M_N] = m.shininess
        out[r, M_KA:M_KA + 3] = m.ambient if m.ambient is not None else m.diffuse
        out[r, M_KR:M_KR + 3] = m.mirror
        out[r, M_KT:M_KT + 3] = m.transmission
        out[r, M_IOR] = m.ior
        out[r, M_INV_IOR] = 1.0 / m.ior
        flags = (MF_FRESNEL * m.fresnel) | (MF_TWOSIDED * m.twosided) | (MF_DIELECTRIC * m.is_dielectric)
        if m.checker is not None:
            flags |= MF_CHECKER
            out[r, M_C0:M_C0 + 3] = m.checker.color0
            out[r, M_C1:M_C1 + 3] = m.checker.color1
            out[r, M_CS] = m.checker.scale
        if m.ambient is None:
            flags |= MF_KA_IS_KD
        out[r, M_FLAGS] = flags
    return out, {n: i for i, n in enumerate(names)}


def pack_lights(scene) -> np.ndarray:
    """(n_light, LIGHT_WORDS) float64."""
    out = np.zeros((len(scene.lights), LIGHT_WORDS))
    for r, lt in enumerate(scene.lights):
        if lt.type == "directional":
            out[r, L_TYPE] = LT_DIRECTIONAL
            out[r, L_DIR:L_DIR + 3] = lt.direction
            out[r, L_I:L_I + 3] = lt.irradiance
            continue
        out[r, L_TYPE] = LT_POINT if lt.type == "point" else LT_SPOT
        out[r, L_POS:L_POS + 3] = lt.position
        out[r, L_I:L_I + 3] = lt.intensity
        if lt.type == "spot":
            axis = np.subtract(lt.look_at, lt.position)
            out[r, L_DIR:L_DIR + 3] = axis / np.linalg.norm(axis)
            cut, beam = np.radians(lt.cutoff_angle), np.radians(lt.beam_width)
            out[r, L_COSCUT] = np.cos(cut)
            out[r, L_CUT] = cut
            out[r, L_COSBEAM] = np.cos(beam)
            out[r, L_INVTRANS] = 1.0 / (cut - beam) if cut > beam else 0.0
    return out


def sample_grid(spp: int) -> tuple[int, int]:
    """Stratification grid ``(nx, ny)`` with ``nx * ny = spp`` and ``ny`` the largest
    divisor of spp not above sqrt(spp) (a square grid when spp is a square)."""
    ny = int(math.isqrt(spp))
    while spp % ny:
        ny -= 1
    return spp // ny, ny
