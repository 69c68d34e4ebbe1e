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
functions crash on reload, see docs/platform-notes.md), depth-first, accumulating
``throughput * local radiance`` into the sample.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange, types
from numba.extending import overload, typeof_impl

from .. import config
from ..accel.embree import INVALID_GEOMETRY_ID, intersect, occluded, ray_buffer
from ..camera import camera_ray
from ..film import F_A, F_ALBEDO, F_DEPTH, F_N, F_RAYS, F_RGB, F_Z
from ..geometry import KIND_CONE, KIND_MESH, KIND_SPHERE
from ..shading.brdf import fresnel, refract
from ..shading.layout import (
    M_FLAGS,
    M_INV_IOR,
    M_IOR,
    M_KA,
    M_KD,
    M_KR,
    M_KS,
    M_KT,
    M_N,
    MF_CLASSIC,
    MF_DIELECTRIC,
    MF_FRESNEL,
    MF_KA_IS_KD,
    MF_TEXTURE,
    MF_TWOSIDED,
    OF_CULL,
    OF_GOURAUD,
    OF_PHONG,
)
from ..shading.lights import direct_light, ray_offset, visible
from ..shading.texture import surface_uv, texture_kd

# per-row counters: (height, N_COUNTERS) int64
K_CAMERA, K_SHADOW, K_REFLECT, K_REFRACT, K_PRUNED = 0, 1, 2, 3, 4
N_COUNTERS = 5
# kernel variants: a bit mask, compiled as a constant (see _render_rows and KernelVariant)
V_RECORD, V_PROFILE, V_CULL, V_GOURAUD = 1, 2, 4, 8
#: The SPD testing protocol's ray tree (Haines' Readme, rules 8 and 9): no adaptive cutoff;
#: every hit on a reflective or transmitting surface spawns a reflection ray and every
#: transmitting hit a refraction ray (unless total internal reflection), whatever their
#: weights, up to max_depth; and shadow rays at every hit (towards the lights the normal
#: faces, rule 10), also where the material has neither k_d nor k_s.
V_SPD = 16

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
    x = x + np.uint64(0x9E3779B97F4A7C15)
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
    return (
        (h >> np.uint64(32)) * (1.0 / 4294967296.0),
        (h & np.uint64(0xFFFFFFFF)) * (1.0 / 4294967296.0),
    )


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
def _cone_normal(spheres, si, px, py, pz):
    """Unit normal of cone row ``si`` (base, apex, |r0|, |r1|, side: see
    :class:`raytrace.geometry.SceneGeometry`) at its surface point p: the radial direction
    ``rhat`` tilted by the slope, ``rhat + (r0 - r1) / L * axis_hat`` (perpendicular to the
    generator ``axis + (r1 - r0) rhat``), times the side (-1: only the inside visible)."""
    bx, by, bz = spheres[si, 0], spheres[si, 1], spheres[si, 2]
    ax, ay, az = spheres[si, 3] - bx, spheres[si, 4] - by, spheres[si, 5] - bz
    inv_l2 = 1.0 / (ax * ax + ay * ay + az * az)
    qx, qy, qz = px - bx, py - by, pz - bz
    s = (qx * ax + qy * ay + qz * az) * inv_l2
    rx, ry, rz = qx - s * ax, qy - s * ay, qz - s * az
    rl = math.sqrt(rx * rx + ry * ry + rz * rz)
    if rl < 1e-300:  # on the axis (a cone's tip): any radial direction
        rx, ry, rz = (ay, -ax, 0.0) if abs(az) < abs(ax) + abs(ay) else (0.0, az, -ay)
        rl = math.sqrt(rx * rx + ry * ry + rz * rz)
    k = (spheres[si, 6] - spheres[si, 7]) * math.sqrt(inv_l2) * math.sqrt(inv_l2)
    nx, ny, nz = rx / rl + k * ax, ry / rl + k * ay, rz / rl + k * az
    inv = spheres[si, 8] / math.sqrt(nx * nx + ny * ny + nz * nz)
    return nx * inv, ny * inv, nz * inv


@njit(cache=True, inline="always", error_model="numpy")
def _surface(g, prim, bu, bv, ox, oy, oz, dx, dy, dz, t, kind, face0, oflags, verts, vnormals,
             faces, fnormals, spheres):  # fmt: skip
    """Hit point, unit geometric normal and unit shading normal of a hit."""
    if kind[g] == KIND_SPHERE:
        si = _face_row(face0, g, prim)
        cx, cy, cz, r = spheres[si, 0], spheres[si, 1], spheres[si, 2], spheres[si, 3]
        # p = o + t d from Embree's float32 t is within ~1e-7 relative of the sphere, so
        # (p - c) / r is unit to that accuracy (no square root on the critical path); a
        # negative r (only the inside visible) turns the normal inward.
        px, py, pz = ox + t * dx, oy + t * dy, oz + t * dz
        inv = 1.0 / r
        nx, ny, nz = (px - cx) * inv, (py - cy) * inv, (pz - cz) * inv
        return px, py, pz, nx, ny, nz, nx, ny, nz
    if kind[g] == KIND_CONE:  # exact (Embree cone curve): the analytic normal
        px, py, pz = ox + t * dx, oy + t * dy, oz + t * dz
        nx, ny, nz = _cone_normal(spheres, _face_row(face0, g, prim), px, py, pz)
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
def _closest(scene, f, u, ox, oy, oz, dx, dy, dz, tfar, has_cull, kind, face0, oflags, fnormals,
             spheres):  # fmt: skip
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
                si = _face_row(face0, g, prim)
                r = spheres[si, 3]
                ndx = (ox + t * dx - spheres[si, 0]) * r
                ndy = (oy + t * dy - spheres[si, 1]) * r
                ndz = (oz + t * dz - spheres[si, 2]) * r
            elif kind[g] == KIND_CONE:
                ndx, ndy, ndz = _cone_normal(spheres, _face_row(face0, g, prim), ox + t * dx,
                                             oy + t * dy, oz + t * dz)  # fmt: skip
            else:
                fi = _face_row(face0, g, prim)
                ndx, ndy, ndz = fnormals[fi, 0], fnormals[fi, 1], fnormals[fi, 2]
            if dx * ndx + dy * ndy + dz * ndz > 0.0:
                tnear = t + RAY_EPSILON * (1.0 + t)
                continue
        return g, t, prim, np.float64(f[15]), np.float64(f[16])


@njit(cache=True, inline="always", error_model="numpy")
def _blocked(scene, f, u, ox, oy, oz, dx, dy, dz, tfar, has_cull, kind, face0, oflags, fnormals,
             spheres):  # fmt: skip
    """Shadow test on the segment (0, tfar)."""
    if not has_cull:
        return occluded(scene, f, u, ox, oy, oz, dx, dy, dz, 0.0, tfar)
    g, _t, _p, _u, _v = _closest(scene, f, u, ox, oy, oz, dx, dy, dz, tfar, has_cull, kind, face0,
                                 oflags, fnormals, spheres)  # fmt: skip
    return g != INVALID_GEOMETRY_ID


# ------------------------------------------------------------------ the ray tree
@njit(cache=True, inline="always", error_model="numpy")
def _record(rec, rec_idx, row, ox, oy, oz, dx, dy, dz, tfar, kind):
    i = rec_idx[row]
    rec[i, 0], rec[i, 1], rec[i, 2] = ox, oy, oz
    rec[i, 3], rec[i, 4], rec[i, 5] = dx, dy, dz
    rec[i, 6], rec[i, 7] = tfar, kind
    rec_idx[row] = i + 1


# ------------------------------------------------------------------ Gouraud
@overload(visible, inline="always", prefer_literal=True)
def _visible_traced(shadow, variant, ox, oy, oz, dx, dy, dz, tmax):
    """:func:`raytrace.shading.lights.visible` for the tracer: ``shadow`` is the tuple
    (scene, f, u, kind, face0, oflags, fnormals, spheres, counts, row, depth, dcounts, rec,
    rec_idx) of the ray tree's call sites; the shadow ray is counted (and, by variant,
    counted by depth and recorded) and traced."""
    if not isinstance(shadow, types.BaseTuple):
        return None

    def impl(shadow, variant, ox, oy, oz, dx, dy, dz, tmax):
        recording, profiling, has_cull = _variant_flags(variant)
        (
            scene,
            f,
            u,
            kind,
            face0,
            oflags,
            fnormals,
            spheres,
            counts,
            row,
            depth,
            dcounts,
            rec,
            rec_idx,
        ) = shadow
        counts[K_SHADOW] += 1
        if profiling:
            dcounts[row, depth, K_SHADOW] += 1
        if recording:
            _record(rec, rec_idx, row, ox, oy, oz, dx, dy, dz, tmax, 3)
        return not _blocked(
            scene,
            f,
            u,
            ox,
            oy,
            oz,
            dx,
            dy,
            dz,
            tmax,
            has_cull,
            kind,
            face0,
            oflags,
            fnormals,
            spheres,
        )

    return impl


# ------------------------------------------------------------------ Gouraud
@njit(cache=True, error_model="numpy")
def _gouraud_direct(lights, variant, shadow, verts, vnormals, faces, fi, bu, bv, nsgn, gx, gy, gz,
                    wox, woy, woz, shin, has_spec, classic):  # fmt: skip
    """Direct light of a Gouraud hit on face ``fi``: :func:`direct_light` evaluated at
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
        vdr, vdg, vdb, vsr, vsg, vsb, vn = direct_light(lights, variant, shadow, verts[vi, 0],
                                                        verts[vi, 1], verts[vi, 2],
                                                        nsgn * vnormals[vi, 0],
                                                        nsgn * vnormals[vi, 1],
                                                        nsgn * vnormals[vi, 2], gx, gy, gz, wox,
                                                        woy, woz, shin, has_spec,
                                                        classic)  # fmt: skip
        dr += wgt * vdr
        dg += wgt * vdg
        db += wgt * vdb
        sr += wgt * vsr
        sg += wgt * vsg
        sb += wgt * vsb
        nsh += vn
    return dr, dg, db, sr, sg, sb, nsh


@njit(cache=True, inline="always", error_model="numpy")
def _trace_sample(scene, f, u, prays, phits, k, max_depth, env, variant, kind, face0, tex, omat,
                  oflags, verts, vnormals, faces, fnormals, spheres, mats, lights, stack, istack,
                  counts, row, aov, rec, rec_idx, dcounts):  # fmt: skip
    """Radiance along camera ray ``prays[k]`` (origin xyz, direction xyz), whose closest
    hit ``phits[k]`` (t, u, v, geomID, primID as float64) the caller has already traced
    (camera rays go to Embree as one batch per row; the ray is counted and recorded
    there).  ``env`` (6,): background and ambient radiance.  ``aov`` (8,) receives: hit
    flag, Z, N xyz, albedo rgb.

    The geometry arrays are separate arguments, not a tuple: unpacking a tuple of arrays
    here costs an atomic reference-count increment and decrement per array per sample,
    which profiling showed was a third of the render time.  (Keep the argument count at
    30 or below: CPython passes longer calls as *args, which numba cannot inline.)  ``tex``
    is the tuple (uvmode, uvs, texels) that only textured hits read (the texels of
    :func:`raytrace.shading.layout.pack_materials`); the caller is compiled without
    reference counting, so the tuple costs nothing per sample.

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
    ox, oy, oz, dx, dy, dz = (
        prays[k, 0],
        prays[k, 1],
        prays[k, 2],
        prays[k, 3],
        prays[k, 4],
        prays[k, 5],
    )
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
                                          kind, face0, oflags, fnormals, spheres)  # fmt: skip
        if g == INVALID_GEOMETRY_ID:
            lr += wr * bg0
            lg += wg * bg1
            lb += wb * bg2
            if depth == 0:  # every depth-0 path writes all of aov
                aov[:] = 0.0
            continue
        px, py, pz, gx, gy, gz, nx, ny, nz = _surface(g, prim, bu, bv, ox, oy, oz, dx, dy, dz, t,
                                                      kind, face0, oflags, verts, vnormals, faces,
                                                      fnormals, spheres)  # fmt: skip
        m = np.uint64(omat[g])
        mflags = int(mats[m, M_FLAGS])
        dielectric = (mflags & MF_DIELECTRIC) != 0
        if mflags & MF_TEXTURE:
            uvmode, uvs, texels = tex
            uu, vv = surface_uv(g, prim, bu, bv, nx, ny, nz, face0, uvmode, uvs, faces, spheres)
            kdr, kdg, kdb = texture_kd(mats, texels, m, mflags, uu, vv)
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
        eps = ray_offset(px, py, pz)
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
        if (
            (variant & V_GOURAUD)
            and (has_diffuse or has_spec)
            and (oflags[g] & OF_GOURAUD)
            and kind[g] == KIND_MESH
        ):
            # Gouraud: the model at the three vertices, interpolated by the barycentrics
            shadow = (scene, f, u, kind, face0, oflags, fnormals, spheres, counts, row, depth,
                      dcounts, rec, rec_idx)  # fmt: skip
            gdr, gdg, gdb, gsr, gsg, gsb, nsh = _gouraud_direct(
                lights, variant, shadow, verts, vnormals, faces, face0[g] + prim, bu, bv, nsgn,
                gx, gy, gz, -dx, -dy, -dz, mats[m, M_N], has_spec,
                (mflags & MF_CLASSIC) != 0)  # fmt: skip
            rays += nsh
            lr += wr * (kdr * gdr + ksr * gsr)
            lg += wg * (kdg * gdg + ksg * gsg)
            lb += wb * (kdb * gdb + ksb * gsb)
        elif has_diffuse or has_spec or (variant & V_SPD):  # SPD: shadow rays at every hit
            shadow = (scene, f, u, kind, face0, oflags, fnormals, spheres, counts, row, depth,
                      dcounts, rec, rec_idx)  # fmt: skip
            ddr, ddg, ddb, dsr, dsg, dsb, nsh = direct_light(
                lights, variant, shadow, px, py, pz, nx, ny, nz, gx, gy, gz, -dx, -dy, -dz,
                shin, has_spec, (mflags & MF_CLASSIC) != 0)  # fmt: skip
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
        refracts = False
        fr = 1.0
        radiance_scale = 1.0
        if ktr > 0.0 or ktg > 0.0 or ktb > 0.0:
            if entering:
                eta, inv_eta = mats[m, M_IOR], mats[m, M_INV_IOR]
            else:
                eta, inv_eta = mats[m, M_INV_IOR], mats[m, M_IOR]
            fr, cos_t = fresnel(cos_i, eta, inv_eta)
            if cos_t > 0.0:
                refracts = True
                tx, ty, tz = refract(dx, dy, dz, nx, ny, nz, cos_i, cos_t, inv_eta)
                radiance_scale = inv_eta * inv_eta
        if mflags & MF_FRESNEL:
            cr, cg, cb = krr * fr, krg * fr, krb * fr
            ft = (1.0 - fr) * radiance_scale
            tr, tg, tb = ktr * ft, ktg * ft, ktb * ft
        else:
            cr, cg, cb = krr, krg, krb
            tr, tg, tb = ktr * radiance_scale, ktg * radiance_scale, ktb * radiance_scale
            if not refracts:  # total internal reflection: the transmitted share reflects
                cr, cg, cb = cr + ktr, cg + ktg, cb + ktb
        for child in range(2):
            if child == 0:
                cwr, cwg, cwb = wr * cr, wg * cg, wb * cb
                cdx, cdy, cdz = rx, ry, rz
                sgn = 1.0
            else:
                if not refracts:
                    break
                cwr, cwg, cwb = wr * tr, wg * tg, wb * tb
                cdx, cdy, cdz = tx, ty, tz
                sgn = -1.0
            wmax = max(cwr, cwg, cwb)
            if variant & V_SPD:
                pass  # every ray is spawned, zero weights included (rules 8, 9)
            elif wmax <= 0.0:
                continue
            elif wmax < WEIGHT_CUTOFF:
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


@njit(
    cache=True,
    error_model="numpy",
    _nrt=False,
    fastmath={"nsz", "arcp", "contract", "afn", "reassoc"},
)
def _render_row(scene, j, width, height, nx_s, ny_s, seed, jitter, max_depth, cam, env, variant,
                geo, mats, lights, film, counts, rec, rec_idx, dcounts, f, u, stack, istack, aov,
                prays, phits, rowc):  # fmt: skip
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
    kind, face0, uvmode, omat, oflags, verts, vnormals, uvs, faces, fnormals, spheres, texels = geo
    tex = (uvmode, uvs, texels)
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
                (prays[k, 0], prays[k, 1], prays[k, 2], prays[k, 3], prays[k, 4], prays[k, 5]) = (
                    camera_ray(cam, i, j, (ix + jx) / nx_s, (iy + jy) / ny_s, width, height)
                )
    for k in range(n):
        if recording:
            _record(rec, rec_idx, j, prays[k, 0], prays[k, 1], prays[k, 2], prays[k, 3],
                    prays[k, 4], prays[k, 5], np.inf, 0)  # fmt: skip
        g, t, prim, bu, bv = _closest(scene, f, u, prays[k, 0], prays[k, 1], prays[k, 2],
                                      prays[k, 3], prays[k, 4], prays[k, 5], np.inf, has_cull,
                                      kind, face0, oflags, fnormals, spheres)  # fmt: skip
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
            r, g, b, dpt, nr = _trace_sample(scene, f, u, prays, phits, k, max_depth, env,
                                             variant, kind, face0, tex, omat, oflags, verts,
                                             vnormals, faces, fnormals, spheres, mats, lights,
                                             stack, istack, rowc, j, aov, rec, rec_idx,
                                             dcounts)  # fmt: skip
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
                 variant, geo, mats, lights, film, counts, rec, rec_idx, dcounts):  # fmt: skip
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
                    istack, aov, prays, phits, rowc)  # fmt: skip


def kernel():
    """The numba dispatcher of the render kernel (for its cache statistics)."""
    return _render_rows


def trace_rows(scene_handle: int, rows: np.ndarray, width: int, height: int, args: tuple) -> None:
    """Trace image rows ``rows`` ((n,) int64) of a ``width`` x ``height`` film into the
    arrays of ``args`` (the tail of :func:`_render_rows`'s arguments, from ``nx_s`` on),
    on the Embree scene ``scene_handle``.  An empty ``rows`` only compiles the kernel
    (or loads it from numba's cache)."""
    _render_rows(scene_handle, rows, width, height, *args)


def sample_grid(spp: int) -> tuple[int, int]:
    """Stratification grid ``(nx, ny)`` with ``nx * ny = spp`` and ``ny`` the largest
    divisor of spp not above sqrt(spp) (a square grid when spp is a square)."""
    ny = int(math.isqrt(spp))
    while spp % ny:
        ny -= 1
    return spp // ny, ny
