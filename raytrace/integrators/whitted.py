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
normal) is evaluated at the triangle's three vertices with the vertex normals, each
vertex seen from the viewer (its own direction to the ray's origin, the eye of a
perspective camera; along the rays of a parallel camera), as Gouraud's method computes
one intensity per vertex, and interpolated at the hit by the barycentrics; the material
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

Each node of the tree (:func:`_shade_hit`) adds ``throughput * local radiance`` to its
sample.  A stratified render traces the tree breadth-first, level by level, so that
neighbouring samples' rays of one kind go to Embree together as coherent packets
(:func:`_render_band`); adaptive sampling walks each sample's tree depth-first with an
explicit stack (:func:`_trace_sample`; no recursion: numba's cached recursive functions
crash on reload, see docs/platform-notes.md).  Both sum the same terms.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, types
from numba.extending import overload, typeof_impl

from .. import config
from ..accel.embree import (
    INVALID_GEOMETRY_ID,
    PACKET,
    W_GEOM,
    W_PRIM,
    W_TFAR,
    W_U,
    W_V,
    intersect,
    intersect16,
    occluded,
    occluded16,
    packet_buffer,
    set_lane,
)
from ..camera import C_TYPE, TYPE_PERSPECTIVE, camera_ray
from ..film import F32_MAX, F_A, F_ALBEDO, F_DEPTH, F_N, F_RAYS, F_RGB, F_Z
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
from ..shading.lights import direct_light, light_terms, ray_offset, shadow_ray, visible
from ..shading.texture import surface_uv, texture_kd

# per-row counters: (height, N_COUNTERS) int64: rays by kind, pruned branches, and the
# camera rays that hit something
K_CAMERA, K_SHADOW, K_REFLECT, K_REFRACT, K_PRUNED, K_EYE_HIT = 0, 1, 2, 3, 4, 5
N_COUNTERS = 6
# kernel variants: a bit mask, compiled as a constant (see _render_rows and KernelVariant)
V_RECORD, V_PROFILE, V_CULL, V_GOURAUD = 1, 2, 4, 8
#: The SPD testing protocol's ray tree (Haines' Readme, rules 8 and 9): no adaptive cutoff;
#: every hit on a reflective or transmitting surface spawns a reflection ray and every
#: transmitting hit a refraction ray (unless total internal reflection), whatever their
#: weights, up to max_depth; and shadow rays at every hit (towards the lights the normal
#: faces, rule 10), also where the material has neither k_d nor k_s.
V_SPD = 16
#: Shadow rays traced as coherent 16-ray packets per light (``rtcOccluded16``), a chunk of
#: the ray tree's hits at a time, instead of one by one: the renderer sets it where it
#: applies (no back-face culling, 1 .. MAX_DEFER_LIGHTS lights, stratified sampling).  The
#: light a hit would receive waits in a queue with its shadow ray (:func:`_queue_shadows`)
#: and is added if the ray is unblocked (:func:`_flush_shadows`).
V_DEFER = 32
#: lights whose camera-hit shadow rays can wait in the queue; samples a queue holds per light
MAX_DEFER_LIGHTS = 16
QCAP = 256
#: "no primitive": a ray that skips none of its own hits (:func:`_closest`)
NO_OWN = np.uint32(INVALID_GEOMETRY_ID)

RAY_EPSILON = config.RAY_EPSILON
SPHERE_OFFSET_SHARE = config.SPHERE_OFFSET_SHARE
CONE_OFFSET_SHARE = config.CONE_OFFSET_SHARE
WEIGHT_CUTOFF = config.WEIGHT_CUTOFF
THROUGHPUT_MAX = config.THROUGHPUT_MAX


class KernelVariant(int):
    """A kernel-variant bit mask (V_RECORD | V_PROFILE | V_CULL | V_GOURAUD) that numba
    types as its literal value, so each mask compiles (and caches) its own kernel with
    the unused code paths removed as dead code.  A plain ``int`` would be a run-time
    value, and every path would be compiled into every render."""


@typeof_impl.register(KernelVariant)
def _typeof_kernel_variant(val, c):
    return types.IntegerLiteral(int(val))


# ------------------------------------------------------------------ small kernels
@njit(cache=True, forceinline=True, error_model="numpy")
def _variant_flags(variant):
    """(recording, profiling, has_cull) of a kernel-variant mask: constants in a kernel
    compiled for a :class:`KernelVariant`."""
    return (variant & V_RECORD) != 0, (variant & V_PROFILE) != 0, (variant & V_CULL) != 0


@njit(cache=True, forceinline=True, error_model="numpy")
def _hash(x):
    """splitmix64 finaliser: a well-mixed uint64 from a uint64."""
    x = x + np.uint64(0x9E3779B97F4A7C15)
    x = (x ^ (x >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    x = (x ^ (x >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return x ^ (x >> np.uint64(31))


@njit(cache=True, forceinline=True, error_model="numpy")
def _pixel_key(seed, pixel):
    """The random stream key of one pixel, for :func:`_jitter`."""
    return _hash(np.uint64(seed) ^ _hash(np.uint64(pixel) * np.uint64(0x100000001B3)))


@njit(cache=True, forceinline=True, error_model="numpy")
def _jitter(key, sample):
    """Two deterministic uniforms in [0, 1) for sample ``sample`` of the pixel whose
    :func:`_pixel_key` is ``key``: the high and low 32 bits of output ``sample`` of the
    SplitMix64 stream started at ``key`` (one hash per sample, not one per dimension)."""
    h = _hash(key + np.uint64(sample) * np.uint64(0x9E3779B97F4A7C15))
    return (
        (h >> np.uint64(32)) * (1.0 / 4294967296.0),
        (h & np.uint64(0xFFFFFFFF)) * (1.0 / 4294967296.0),
    )


@njit(cache=True, forceinline=True, error_model="numpy")
def _face_row(face0, g, prim):
    """Row of hit triangle ``prim`` of object ``g`` in the flat face arrays, unsigned
    (numba then skips the negative-index wraparound on every load that uses it)."""
    return np.uint64(face0[g]) + np.uint64(prim)


@njit(cache=True, forceinline=True, error_model="numpy")
def _face(face0, faces, g, prim):
    """:func:`_face_row` and the triangle's three vertex rows, unsigned."""
    fi = _face_row(face0, g, prim)
    return fi, np.uint64(faces[fi, 0]), np.uint64(faces[fi, 1]), np.uint64(faces[fi, 2])


@njit(cache=True, forceinline=True, error_model="numpy")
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


@njit(cache=True, forceinline=True, error_model="numpy")
def _cone_point(spheres, si, px, py, pz):
    """The point of cone row ``si``'s surface radially beside p (the same distance along
    the axis, at the cone's radius there) and the unit normal there (as
    :func:`_cone_normal`)."""
    bx, by, bz = spheres[si, 0], spheres[si, 1], spheres[si, 2]
    ax, ay, az = spheres[si, 3] - bx, spheres[si, 4] - by, spheres[si, 5] - bz
    qx, qy, qz = px - bx, py - by, pz - bz
    s = (qx * ax + qy * ay + qz * az) / (ax * ax + ay * ay + az * az)
    rx, ry, rz = qx - s * ax, qy - s * ay, qz - s * az
    rl = math.sqrt(rx * rx + ry * ry + rz * rz)
    if rl < 1e-300:  # on the axis (a cone's tip): nothing to move
        nx, ny, nz = _cone_normal(spheres, si, px, py, pz)
        return px, py, pz, nx, ny, nz
    k = (spheres[si, 6] + s * (spheres[si, 7] - spheres[si, 6])) / rl  # radius there / |r|
    px, py, pz = bx + s * ax + k * rx, by + s * ay + k * ry, bz + s * az + k * rz
    nx, ny, nz = _cone_normal(spheres, si, px, py, pz)
    return px, py, pz, nx, ny, nz


@njit(cache=True, forceinline=True, error_model="numpy")
def _own_share(g, prim, kind, face0, spheres):
    """The length (world units) whose :data:`RAY_EPSILON` share Embree's float32 test of
    hit primitive (g, prim) can err by on a ray that leaves it: on an exact sphere
    :data:`SPHERE_OFFSET_SHARE` of its |radius|, on an exact cone
    :data:`CONE_OFFSET_SHARE` of its axis length plus larger radius, on a mesh 0.  Embree
    intersects those about their centre or along their axis, so its error grows with
    their size, not with the point's distance from the origin (sweep 14: shadow acne on a
    ground sphere of radius 1000, and rays re-hitting a cylinder 40 times longer than
    wide)."""
    if kind[g] == KIND_SPHERE:
        return SPHERE_OFFSET_SHARE * abs(spheres[_face_row(face0, g, prim), 3])
    if kind[g] == KIND_CONE:
        si = _face_row(face0, g, prim)
        ax, ay = spheres[si, 3] - spheres[si, 0], spheres[si, 4] - spheres[si, 1]
        az = spheres[si, 5] - spheres[si, 2]
        return CONE_OFFSET_SHARE * (math.sqrt(ax * ax + ay * ay + az * az)
                                    + max(spheres[si, 6], spheres[si, 7]))  # fmt: skip
    return 0.0


@njit(cache=True, forceinline=True, error_model="numpy")
def _hit_unit(g, prim, kind, face0, spheres, unit):
    """The ray-offset unit of the reflection and refraction rays at a hit
    (:func:`raytrace.shading.lights.ray_offset`): the scene's ``unit`` plus the
    primitive's :func:`_own_share`."""
    return unit + _own_share(g, prim, kind, face0, spheres)


@njit(cache=True, forceinline=True, error_model="numpy")
def _shadow_unit(share, g, prim, kind, face0, spheres, unit, px, py, pz, gx, gy, gz):
    """(ray-offset unit of the shadow rays, and of the mirror ray, at hit point p of (g,
    prim); whether their hits on (g, prim) itself are skipped), g the unit geometric
    normal towards the viewer's side, ``share`` the primitive's :func:`_own_share`.
    Where that is at most ``unit + max |p_i|`` they leave from the refraction ray's
    offset (:func:`_hit_unit`), at most twice the scene's.  Where it is larger (a sphere
    of radius 1e5 under objects a unit across: an offset of 0.1 units) and the point is
    seen from outside the primitive, they leave from the scene's offset, which other
    objects' contact shadows and reflections need, and every hit on the primitive itself
    is skipped (:func:`_closest`): a ray that leaves a sphere or a cone's side outwards
    cannot meet it again (its solid is convex), so any such hit is Embree's float32
    error.  So they do on a sphere seen from inside (a dome): a ray that leaves it inwards
    meets it once more, at the far end of its chord, which :func:`_own_chord` finds in
    float64 (sweep 16 F2: a ball on the floor of a dome of radius 1e5 lost its shadow to
    the offset of 1e4 units' share).  A cone seen from inside (a tube) keeps the larger
    offset; so does the refraction ray, which enters the primitive."""
    if share <= unit + max(abs(px), abs(py), abs(pz)):
        return unit + share, False
    si = _face_row(face0, g, prim)
    if kind[g] == KIND_SPHERE:
        ox, oy, oz = px - spheres[si, 0], py - spheres[si, 1], pz - spheres[si, 2]
    else:  # a cone: _cone_normal times its side is the outward normal
        ox, oy, oz = _cone_normal(spheres, si, px, py, pz)
        ox, oy, oz = ox * spheres[si, 8], oy * spheres[si, 8], oz * spheres[si, 8]
    if kind[g] == KIND_SPHERE or ox * gx + oy * gy + oz * gz > 0.0:
        return unit, True
    return unit + share, False


@njit(cache=True, forceinline=True, error_model="numpy")
def _line_sphere(cx, cy, cz, r, ox, oy, oz, dx, dy, dz):
    """(b, disc, |o - c|^2) of the line o + t d and the sphere (centre c, radius |r|): its
    roots are ``-b +- sqrt(disc)`` (none where disc < 0), taken about the point of the
    line nearest the centre (``disc = (r^2 - |h|^2) / |d|^2``, h the centre's offset from
    the line), which keeps their precision at any radius."""
    ocx, ocy, ocz = ox - cx, oy - cy, oz - cz
    inv_a = 1.0 / (dx * dx + dy * dy + dz * dz)
    b = (ocx * dx + ocy * dy + ocz * dz) * inv_a
    hx, hy, hz = ocx - b * dx, ocy - b * dy, ocz - b * dz
    disc = (r * r - (hx * hx + hy * hy + hz * hz)) * inv_a
    return b, disc, ocx * ocx + ocy * ocy + ocz * ocz


@njit(cache=True, forceinline=True, error_model="numpy")
def _sphere_t(cx, cy, cz, r, ox, oy, oz, dx, dy, dz, t, near_culled):
    """The distance along o + t d to the sphere (centre c, radius |r|) in float64, for
    Embree's float32 hit at ``t`` (whose error grows with the radius: 1.6e-3 at 0.1 units
    from a sphere of radius 1e5, which moved the hit along the surface).  From an origin
    outside the sphere the near root is the hit, unless ``near_culled`` (its face is a
    culled back face): on a sphere of radius 1e7 Embree's near root fell below 0 for half
    a view, and it gave the far one, 1.5e6 units away (sweep 16).  Otherwise the root
    nearer ``t``; ``t`` itself where float64 finds the ray missing the sphere by a hair
    or meeting it only behind the origin.  The roots are :func:`_line_sphere`'s."""
    b, disc, oc2 = _line_sphere(cx, cy, cz, r, ox, oy, oz, dx, dy, dz)
    if not disc >= 0.0:
        return t
    sq = math.sqrt(disc)
    t0, t1 = -b - sq, -b + sq
    if t0 > 0.0 and not near_culled and oc2 > r * r:
        return t0
    if t1 <= 0.0:
        return t
    return t0 if abs(t0 - t) <= abs(t1 - t) else t1


@njit(cache=True, forceinline=True, error_model="numpy")
def _surface(g, prim, bu, bv, ox, oy, oz, dx, dy, dz, t, kind, face0, oflags, verts, vnormals,
             faces, fnormals, spheres, unit):  # fmt: skip
    """Hit point, unit geometric normal and unit shading normal of a hit.  On an exact
    sphere or cone the point o + t d (t Embree's float32 distance, off the surface by
    up to ~1e-7 of t: 1e-3 for a camera 10^4 away) is moved onto the surface, radially,
    in float64, so that rays leave it from its offset (:func:`_hit_unit`) and not from
    inside.  On a sphere large for the scene (its :func:`_own_share` above ``unit + max
    |p_i|``, ``unit`` the scene's offset unit, as :func:`_shadow_unit` tells them; p the
    hit or the ray's origin, whichever is nearer the world's origin), t is
    first found again in float64 (:func:`_sphere_t`): there Embree's error moves the hit
    along the surface by more than the ray offsets (1.6e-3 units at 0.1 units from a
    sphere of radius 1e5).  Elsewhere it is far below them, and the test costs less than
    the root (whitted.toml: 1.05 - 1.07x the tracing time with the root on every hit)."""
    if kind[g] == KIND_SPHERE:
        si = _face_row(face0, g, prim)
        cx, cy, cz, r = spheres[si, 0], spheres[si, 1], spheres[si, 2], spheres[si, 3]
        qx, qy, qz = ox + t * dx, oy + t * dy, oz + t * dz
        # (the origin too: Embree's hit may be the far side, 1.5e6 units off, sweep 16)
        near = min(max(abs(qx), abs(qy), abs(qz)), max(abs(ox), abs(oy), abs(oz)))
        if SPHERE_OFFSET_SHARE * abs(r) > unit + near:
            # from outside, the near face is a back face where only the inside is visible
            t = _sphere_t(cx, cy, cz, r, ox, oy, oz, dx, dy, dz, t,
                          r < 0.0 and (oflags[g] & OF_CULL) != 0)  # fmt: skip
            qx, qy, qz = ox + t * dx, oy + t * dy, oz + t * dz
        qx, qy, qz = qx - cx, qy - cy, qz - cz
        ql = math.sqrt(qx * qx + qy * qy + qz * qz)
        # a negative r (only the inside visible) turns the normal inward
        inv = 1.0 / ql if ql > 0.0 else 0.0
        nx, ny, nz = qx * inv, qy * inv, qz * inv
        ra = abs(r)
        px, py, pz = cx + ra * nx, cy + ra * ny, cz + ra * nz
        if r < 0.0:
            nx, ny, nz = -nx, -ny, -nz
        return px, py, pz, nx, ny, nz, nx, ny, nz
    if kind[g] == KIND_CONE:  # exact (Embree cone curve): the analytic normal
        px, py, pz, nx, ny, nz = _cone_point(spheres, _face_row(face0, g, prim), ox + t * dx,
                                             oy + t * dy, oz + t * dz)  # fmt: skip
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


@njit(cache=True, forceinline=True, error_model="numpy")
def _culled(g, prim, t, ox, oy, oz, dx, dy, dz, kind, face0, oflags, fnormals, spheres):
    """Whether hit (g, prim) at distance t on ray o + t d is a back face of an object with
    ``cull_backfaces`` (the ray then goes on through it)."""
    if not (oflags[g] & OF_CULL):
        return False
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
    return dx * ndx + dy * ndy + dz * ndz > 0.0


@njit(cache=True, forceinline=True, error_model="numpy")
def _own_chord(g0, p0, kind, face0, spheres, ox, oy, oz, dx, dy, dz):
    """The distance along o + t d at which a ray that leaves exact sphere (g0, p0) into it
    (seen from its inside: a dome, :func:`_shadow_unit`) meets it again, in float64.  0
    where the ray leaves the sphere outwards (it cannot meet it again) or (g0,
    p0) is none (g0 = INVALID_GEOMETRY_ID) or not a sphere.  (The far root of
    :func:`_line_sphere`.)"""
    if g0 == INVALID_GEOMETRY_ID or kind[g0] != KIND_SPHERE:
        return 0.0
    si = _face_row(face0, g0, p0)
    b, disc, _ = _line_sphere(spheres[si, 0], spheres[si, 1], spheres[si, 2], spheres[si, 3],
                              ox, oy, oz, dx, dy, dz)  # fmt: skip
    if not b < 0.0:  # d points out of the sphere at o
        return 0.0
    return -b + math.sqrt(max(disc, 0.0))


@njit(cache=True, forceinline=True, error_model="numpy")
def _closest(scene, f, u, ox, oy, oz, dx, dy, dz, tfar, has_cull, kind, face0, oflags, fnormals,
             spheres, g0, p0):  # fmt: skip
    """Closest hit on the segment (0, tfar), skipping back faces of objects with
    ``cull_backfaces`` and every hit Embree reports on primitive (g0, p0), the one the ray
    leaves where :func:`_shadow_unit` says those are its float32 error (g0 =
    INVALID_GEOMETRY_ID: none).  A ray that leaves a sphere into it meets it at the far
    end of its chord (:func:`_own_chord`): that is the hit (with u = v = 0) unless
    something nearer is, or it is a culled back face.

    Returns (geomID, t, prim, u, v); geomID = INVALID_GEOMETRY_ID on a miss.
    """
    tc = _own_chord(g0, p0, kind, face0, spheres, ox, oy, oz, dx, dy, dz)
    chord = (0.0 < tc < tfar and not (has_cull and _culled(g0, p0, tc, ox, oy, oz, dx, dy, dz,
                                                            kind, face0, oflags, fnormals,
                                                            spheres)))  # fmt: skip
    if chord:
        tfar = tc
    tnear = 0.0
    while True:
        g = intersect(scene, f, u, ox, oy, oz, dx, dy, dz, tnear, tfar)
        if g == INVALID_GEOMETRY_ID:
            if chord:
                return g0, tc, p0, 0.0, 0.0
            return g, 0.0, 0, 0.0, 0.0
        t = np.float64(f[8])
        prim = u[17]
        own = g == g0 and prim == p0
        if own or (has_cull and _culled(g, prim, t, ox, oy, oz, dx, dy, dz, kind, face0, oflags,
                                        fnormals, spheres)):  # fmt: skip
            # past the hit by a step relative to t (a scene's own scale), and at least
            # the smallest float32 step from 0 (a culled face at the origin)
            tnear = max(t * (1.0 + RAY_EPSILON), 1e-37)
            continue
        return g, t, prim, np.float64(f[15]), np.float64(f[16])


@njit(cache=True, forceinline=True, error_model="numpy")
def _blocked(scene, f, u, ox, oy, oz, dx, dy, dz, tfar, has_cull, kind, face0, oflags, fnormals,
             spheres, g0, p0):  # fmt: skip
    """Shadow test on the segment (0, tfar) of a ray that leaves primitive (g0, p0) (whose
    hits are skipped, :func:`_closest`; g0 = INVALID_GEOMETRY_ID: none are, and without
    back-face culling the test is one ``rtcOccluded1``)."""
    if not has_cull and g0 == INVALID_GEOMETRY_ID:
        return occluded(scene, f, u, ox, oy, oz, dx, dy, dz, 0.0, tfar)
    g, _t, _p, _u, _v = _closest(scene, f, u, ox, oy, oz, dx, dy, dz, tfar, has_cull, kind, face0,
                                 oflags, fnormals, spheres, g0, p0)  # fmt: skip
    return g != INVALID_GEOMETRY_ID


# ------------------------------------------------------------------ the ray tree
@njit(cache=True, forceinline=True, error_model="numpy")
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
    rec_idx, own) of the ray tree's call sites; the shadow ray is counted (and, by variant,
    counted by depth and recorded) and traced.  ``own`` is (g0, p0): the primitive the
    ray leaves, whose hits are skipped (:func:`_shadow_unit`; g0 = INVALID_GEOMETRY_ID:
    none are, and the ray is one ``rtcOccluded1``)."""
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
            own,
        ) = shadow
        counts[K_SHADOW] += 1
        if profiling:
            dcounts[row, depth, K_SHADOW] += 1
        if recording:
            _record(rec, rec_idx, row, ox, oy, oz, dx, dy, dz, tmax, np.int64(3))
        g0, p0 = own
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
            g0,
            p0,
        )

    return impl


# ------------------------------------------------------------------ Gouraud
@njit(cache=True, error_model="numpy")
def _gouraud_direct(lights, variant, shadow, verts, vnormals, faces, fi, bu, bv, nsgn, gx, gy, gz,
                    ex, ey, ez, from_point, shin, has_spec, classic, unit):  # fmt: skip
    """Direct light of a Gouraud hit on face ``fi``: :func:`direct_light` evaluated at
    the three vertices (vertex normal times ``nsgn``, the hit's side; geometric normal
    (gx, gy, gz) towards the incoming ray), each with its own shadow rays, then
    interpolated by the barycentrics (1 - bu - bv, bu, bv).  Each vertex is seen from the
    viewer, as Gouraud's method computes a vertex's intensity once: ``from_point`` True,
    its own unit direction to the point (ex, ey, ez) (the eye of a perspective camera, or
    a secondary ray's origin); False, the unit direction (ex, ey, ez) itself (a parallel
    camera: every vertex sees the eye along the rays).  Returns (D rgb, S rgb, shadow
    rays) with the radiance ``k_d D + k_s S`` (the material is applied at the hit, so
    textures stay sharp).  ``unit``: the scene's offset unit (``env[7]``).
    """
    dr = dg = db = sr = sg = sb = 0.0
    nsh = 0
    for c in range(3):
        wgt = 1.0 - bu - bv if c == 0 else (bu if c == 1 else bv)
        vi = faces[fi, c]
        wox, woy, woz = ex, ey, ez
        if from_point:
            wox, woy, woz = ex - verts[vi, 0], ey - verts[vi, 1], ez - verts[vi, 2]
            ln = math.sqrt(wox * wox + woy * woy + woz * woz)
            if ln > 0.0:
                wox, woy, woz = wox / ln, woy / ln, woz / ln
        vdr, vdg, vdb, vsr, vsg, vsb, vn = direct_light(lights, variant, shadow, verts[vi, 0],
                                                        verts[vi, 1], verts[vi, 2],
                                                        nsgn * vnormals[vi, 0],
                                                        nsgn * vnormals[vi, 1],
                                                        nsgn * vnormals[vi, 2], gx, gy, gz, wox,
                                                        woy, woz, shin, has_spec,
                                                        classic, unit)  # fmt: skip
        dr += wgt * vdr
        dg += wgt * vdg
        db += wgt * vdb
        sr += wgt * vsr
        sg += wgt * vsg
        sb += wgt * vsb
        nsh += vn
    return dr, dg, db, sr, sg, sb, nsh


def _gouraud_in_variant(variant, gargs):
    """:func:`_gouraud_direct` (``variant`` then the tuple of its other arguments) where
    the kernel variant has V_GOURAUD; where it has not, zeros, and ``_gouraud_direct``
    is never typed or compiled into the kernel (numba types a branch that LLVM later
    removes as dead code, callee included: 1.6 - 2.9 s of a cold compile measured with
    numba's compile events).  Only callable from numba."""
    raise NotImplementedError("only callable from numba")


@overload(_gouraud_in_variant, inline="always", prefer_literal=True)
def _gouraud_in_variant_impl(variant, gargs):
    if isinstance(variant, types.IntegerLiteral) and not (variant.literal_value & V_GOURAUD):

        def impl(variant, gargs):
            return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0

        return impl

    def impl(variant, gargs):
        g = gargs
        return _gouraud_direct(g[0], variant, g[1], g[2], g[3], g[4], g[5], g[6], g[7], g[8],
                               g[9], g[10], g[11], g[12], g[13], g[14], g[15], g[16], g[17],
                               g[18], g[19])  # fmt: skip

    return impl


@njit(cache=True, forceinline=True, error_model="numpy")
def _shade_hit(scene, f, u, variant, env, max_depth, kind, face0, tex, omat, oflags, verts,
               vnormals, faces, fnormals, spheres, mats, lights, counts, row, dcounts, rec,
               rec_idx, dq, src, isrc, e, g, t, prim, bu, bv, dst, idst, nd,
               aov):  # fmt: skip
    """One node of the ray tree: ray ``src[e]`` (origin xyz, unit direction xyz,
    throughput rgb; ``isrc[e]`` = depth, kind (0 camera, 1 reflection, 2 refraction),
    sample), whose closest hit (g, t, prim, bu, bv) the caller has traced (g =
    INVALID_GEOMETRY_ID: a miss).  Its children (the mirror and the refracted ray, as the
    tree's cutoff and ``max_depth`` allow) are pushed at ``dst[nd]``, ``idst[nd]`` on
    (``dst`` may be ``src``: ``src[e]`` is read before anything is written).  ``aov`` (8,)
    receives, at depth 0: hit flag, Z, N xyz, albedo rgb.

    ``env`` (8,): background and ambient radiance, 1 for a parallel camera (0
    perspective), and the scene's ray-offset unit (:func:`raytrace.config.offset_unit`).
    The geometry arrays are separate arguments, not a tuple: unpacking a tuple of arrays
    here costs an atomic reference-count increment and decrement per array per node,
    which profiling showed was a third of the render time.  ``tex`` is
    the tuple (uvmode, uvs, texels) that only textured hits read (the texels of
    :func:`raytrace.shading.layout.pack_materials`); the callers are compiled without
    reference counting, so the tuple costs nothing per node.  ``variant``: the kernel's
    mask (:func:`_render_rows`); with V_DEFER the direct light waits in the shadow queue
    ``dq`` (:func:`_queue_shadows`), throughput included, and is not in the radiance
    returned.  Shadow rays traced here are counted (and, by variant, recorded in ``rec``
    at ``rec_idx[row]`` and counted by depth in ``dcounts``).

    Returns (r, g, b: the throughput times the node's local radiance, nd after the
    pushes, shadow rays).
    """
    recording, profiling, has_cull = _variant_flags(variant)
    ox, oy, oz = src[e, 0], src[e, 1], src[e, 2]
    dx, dy, dz = src[e, 3], src[e, 4], src[e, 5]
    wr, wg, wb = src[e, 6], src[e, 7], src[e, 8]
    depth, k = isrc[e, 0], isrc[e, 2]
    if g == INVALID_GEOMETRY_ID:
        if depth == 0:  # every depth-0 path writes all of aov
            aov[:] = 0.0
        return wr * env[0], wg * env[1], wb * env[2], nd, 0
    if depth == 0:
        counts[K_EYE_HIT] += 1
    px, py, pz, gx, gy, gz, nx, ny, nz = _surface(g, prim, bu, bv, ox, oy, oz, dx, dy, dz, t,
                                                  kind, face0, oflags, verts, vnormals, faces,
                                                  fnormals, spheres, env[7])  # fmt: skip
    if kind[g] != KIND_MESH:
        # the distance to the point moved onto the exact surface (Embree's float32 t was
        # off by 1.6 % 0.1 units from a sphere of radius 1e5)
        t = (px - ox) * dx + (py - oy) * dy + (pz - oz) * dz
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
            return 0.0, 0.0, 0.0, nd, 0  # the back of a one-sided surface: black
    if depth == 0:
        aov[0], aov[1] = 1.0, t
        aov[2], aov[3], aov[4] = nx, ny, nz
        aov[5], aov[6], aov[7] = kdr, kdg, kdb
    share = _own_share(g, prim, kind, face0, spheres)
    unit = env[7] + share  # the refraction rays' (_hit_unit)
    eps = ray_offset(px, py, pz, unit)
    # the shadow rays' (and, with skip_own, the reflection ray's: a mirror ray leaves the
    # outside of a sphere or cone outwards too)
    sunit, skip_own = _shadow_unit(share, g, prim, kind, face0, spheres, env[7], px, py, pz, gx,
                                   gy, gz)  # fmt: skip
    # ---------------------------------------------------------- ambient
    if mflags & MF_KA_IS_KD:
        kar, kag, kab = kdr, kdg, kdb
    else:
        kar, kag, kab = mats[m, M_KA], mats[m, M_KA + 1], mats[m, M_KA + 2]
    lr = wr * kar * env[3]
    lg = wg * kag * env[4]
    lb = wb * kab * env[5]
    nsh = 0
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
        # camera rays of a parallel projection see the eye along -d; every other ray
        # comes from a point (the eye, or the hit it was spawned at)
        parallel = depth == 0 and env[6] != 0.0
        # Gouraud: the model at the three vertices, interpolated by the barycentrics
        shadow = (scene, f, u, kind, face0, oflags, fnormals, spheres, counts, row, depth,
                  dcounts, rec, rec_idx, (NO_OWN, prim))  # fmt: skip
        gdr, gdg, gdb, gsr, gsg, gsb, nsh = _gouraud_in_variant(
            variant, (lights, shadow, verts, vnormals, faces, face0[g] + prim, bu, bv, nsgn,
                      gx, gy, gz, -dx if parallel else ox, -dy if parallel else oy,
                      -dz if parallel else oz, not parallel, mats[m, M_N], has_spec,
                      (mflags & MF_CLASSIC) != 0, unit))  # fmt: skip
        lr += wr * (kdr * gdr + ksr * gsr)
        lg += wg * (kdg * gdg + ksg * gsg)
        lb += wb * (kdb * gdb + ksb * gsb)
    elif has_diffuse or has_spec or (variant & V_SPD):  # SPD: shadow rays at every hit
        if (variant & V_DEFER) and not skip_own:
            # the light waits for its shadow ray, traced in a packet (throughput included)
            nsh = _queue_shadows(lights, dq, k, depth, px, py, pz, nx, ny, nz, gx, gy, gz, -dx,
                                 -dy, -dz, shin, has_spec, (mflags & MF_CLASSIC) != 0, wr * kdr,
                                 wg * kdg, wb * kdb, wr * ksr, wg * ksg, wb * ksb, counts,
                                 profiling, dcounts, row, sunit)  # fmt: skip
        else:
            # one ray at a time, also with V_DEFER where the primitive's own hits are
            # walked past (large exact spheres and cones seen from outside)
            shadow = (scene, f, u, kind, face0, oflags, fnormals, spheres, counts, row, depth,
                      dcounts, rec, rec_idx, (g if skip_own else NO_OWN, prim))  # fmt: skip
            ddr, ddg, ddb, dsr, dsg, dsb, nsh = direct_light(
                lights, variant, shadow, px, py, pz, nx, ny, nz, gx, gy, gz, -dx, -dy, -dz,
                shin, has_spec, (mflags & MF_CLASSIC) != 0, sunit)  # fmt: skip
            lr += wr * (kdr * ddr + ksr * dsr)
            lg += wg * (kdg * ddg + ksg * dsg)
            lb += wb * (kdb * ddb + ksb * dsb)
    # ---------------------------------------------------------- secondary rays
    if depth >= max_depth:
        return lr, lg, lb, nd, nsh
    krr, krg, krb = mats[m, M_KR], mats[m, M_KR + 1], mats[m, M_KR + 2]
    ktr, ktg, ktb = mats[m, M_KT], mats[m, M_KT + 1], mats[m, M_KT + 2]
    if not (krr > 0.0 or krg > 0.0 or krb > 0.0 or ktr > 0.0 or ktg > 0.0 or ktb > 0.0):
        return lr, lg, lb, nd, nsh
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
        # held finite (config.THROUGHPUT_MAX): inf times a zero term would be NaN
        cwr, cwg, cwb = min(cwr, THROUGHPUT_MAX), min(cwg, THROUGHPUT_MAX), min(cwb, THROUGHPUT_MAX)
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
        ceps = eps
        idst[nd, 3], idst[nd, 4] = NO_OWN, 0
        if child == 0 and skip_own:  # from the plain offset, past this primitive's hits
            ceps = ray_offset(px, py, pz, sunit)
            idst[nd, 3], idst[nd, 4] = g, prim
        dst[nd, 0] = px + sgn * ceps * gx
        dst[nd, 1] = py + sgn * ceps * gy
        dst[nd, 2] = pz + sgn * ceps * gz
        dst[nd, 3], dst[nd, 4], dst[nd, 5] = cdx * ln, cdy * ln, cdz * ln
        dst[nd, 6], dst[nd, 7], dst[nd, 8] = cwr, cwg, cwb
        idst[nd, 0], idst[nd, 1], idst[nd, 2] = depth + 1, 1 + child, k
        nd += 1
    return lr, lg, lb, nd, nsh


@njit(cache=True, forceinline=True, error_model="numpy")
def _trace_sample(scene, f, u, prays, phits, k, max_depth, env, variant, kind, face0, tex, omat,
                  oflags, verts, vnormals, faces, fnormals, spheres, mats, lights, stack, istack,
                  counts, row, aov, rec, rec_idx, dcounts, dq, halt):  # fmt: skip
    """Radiance along camera ray ``prays[k]`` (origin xyz, direction xyz), whose closest
    hit ``phits[k]`` (t, u, v, geomID, primID as float64) the caller has already traced
    (and counted, and recorded): the ray tree walked depth-first, one ray at a time, with
    an explicit stack (no recursion: numba's cached recursive functions crash on reload,
    see docs/platform-notes.md), each node shaded by :func:`_shade_hit`.  Adaptive
    sampling's samples are shaded this way, one at a time; the stratified renderer
    shades a band's tree level by level instead (:func:`_render_band`).

    stack : (max_depth + 3, 9) float64 scratch (origin, direction, throughput);
    istack : (max_depth + 3, 5) int64 scratch (depth, kind, sample, and the geomID and
    primID of the primitive a ray leaves outwards past its own hits, :func:`_closest`;
    NO_OWN: none).  ``rec`` (n, 8)
    float32, with V_RECORD, receives every ray traced (origin, direction, tfar, kind) at
    row ``rec_idx[row]`` (benchmarks replay them through Embree alone).  ``dcounts`` (H,
    max_depth + 2, N_COUNTERS) int64, with V_PROFILE, counts rays by tree depth and kind
    (pruned branches at the depth they would have had).  The other arguments are
    :func:`_shade_hit`'s.  ``halt`` (1,) int64: the walk stops where ``halt[0]`` is not 0
    (the render was interrupted: a tree can hold 2^max_depth rays).  Returns (r, g, b,
    deepest depth reached, rays traced).
    """
    recording, profiling, has_cull = _variant_flags(variant)
    for c in range(6):
        stack[0, c] = prays[k, c]
    stack[0, 6], stack[0, 7], stack[0, 8] = 1.0, 1.0, 1.0
    istack[0, 0], istack[0, 1], istack[0, 2] = 0, 0, k
    istack[0, 3], istack[0, 4] = NO_OWN, 0
    lr = lg = lb = 0.0
    deepest = 0
    rays = 0
    sp = 1
    while sp > 0 and halt[0] == 0:
        sp -= 1
        depth, rkind = istack[sp, 0], istack[sp, 1]
        rays += 1
        if depth > deepest:
            deepest = depth
        if rkind == 0:
            g, t, prim = np.uint32(phits[k, 3]), phits[k, 0], np.uint32(phits[k, 4])
            bu, bv = phits[k, 1], phits[k, 2]
        else:
            ox, oy, oz = stack[sp, 0], stack[sp, 1], stack[sp, 2]
            dx, dy, dz = stack[sp, 3], stack[sp, 4], stack[sp, 5]
            counts[rkind + 1] += 1
            if profiling:
                dcounts[row, depth, rkind + 1] += 1
            if recording:
                _record(rec, rec_idx, row, ox, oy, oz, dx, dy, dz, np.inf, rkind)
            g, t, prim, bu, bv = _closest(scene, f, u, ox, oy, oz, dx, dy, dz, np.inf, has_cull,
                                          kind, face0, oflags, fnormals, spheres,
                                          np.uint32(istack[sp, 3]),
                                          np.uint32(istack[sp, 4]))  # fmt: skip
        r, gg, bb, sp, nsh = _shade_hit(scene, f, u, variant, env, max_depth, kind, face0, tex,
                                        omat, oflags, verts, vnormals, faces, fnormals, spheres,
                                        mats, lights, counts, row, dcounts, rec, rec_idx, dq,
                                        stack, istack, sp, g, t, prim, bu, bv, stack, istack,
                                        sp, aov)  # fmt: skip
        lr += r
        lg += gg
        lb += bb
        rays += nsh
    return lr, lg, lb, deepest, rays


@njit(cache=True, forceinline=True, error_model="numpy")
def _queue_shadows(lights, dq, k, depth, px, py, pz, nx, ny, nz, gx, gy, gz, wox, woy, woz, shin,
                   has_spec, classic, kdr, kdg, kdb, ksr, ksg, ksb, counts, profiling, dcounts,
                   row, unit):  # fmt: skip
    """Queue the shadow rays of a hit of sample k at tree depth ``depth``, one per light
    that faces it, with the radiance each light sends along the ray's path if its shadow
    ray is unblocked (``k_d D + k_s S`` of :func:`raytrace.shading.lights.light_terms`;
    the caller folds the path's throughput into k_d and k_s).  ``dq`` is (rays
    (MAX_DEFER_LIGHTS QCAP, 7) float64 origin, direction, tmax; radiance (.., 3); sample
    (..,) int64; count (MAX_DEFER_LIGHTS + 1,) int64: per light, then the packets traced),
    light l's entries at ``l QCAP`` on; the caller empties it (:func:`_flush_shadows`)
    before a light's entries could pass QCAP.  The rays are counted here.  ``unit``: the
    scene's offset unit (``env[7]``).  Returns their number."""
    sq, sc, sk, qcount = dq
    n = 0
    for li in range(lights.shape[0]):
        ok, lx, ly, lz, dist, ldr, ldg, ldb, lsr, lsg, lsb = light_terms(
            lights, li, px, py, pz, nx, ny, nz, gx, gy, gz, wox, woy, woz, shin, has_spec, classic
        )
        if not ok:
            continue
        n += 1
        counts[K_SHADOW] += 1
        if profiling:
            dcounts[row, depth, K_SHADOW] += 1
        sox, soy, soz, tmax = shadow_ray(px, py, pz, gx, gy, gz, dist, unit)
        e = li * QCAP + qcount[li]
        qcount[li] += 1
        sq[e, 0], sq[e, 1], sq[e, 2], sq[e, 3], sq[e, 4], sq[e, 5] = sox, soy, soz, lx, ly, lz
        sq[e, 6] = tmax
        sc[e, 0] = kdr * ldr + ksr * lsr
        sc[e, 1] = kdg * ldg + ksg * lsg
        sc[e, 2] = kdb * ldb + ksb * lsb
        sk[e] = k
    return n


@njit(cache=True, error_model="numpy", _nrt=False)
def _flush_shadows(scene, f, u, valid, args, n_lights, dq, srad, j0, recording, rec, rec_idx):
    """Trace the queued shadow rays (:func:`_queue_shadows`), light by light, in coherent
    16-ray packets (``rtcOccluded16``: neighbouring samples towards one light share their
    traversal), add each unblocked ray's radiance to its sample's ``srad`` (n, 3) and
    empty the queue.  Recorded rays (``recording``) have kind 5 or 6, alternating from
    packet to packet (the queue's last count is the band's packet counter), so that a
    replay can cut the record into the very same packets."""
    sq, sc, sk, qcount = dq
    for li in range(min(n_lights, MAX_DEFER_LIGHTS)):
        cnt = qcount[li]
        for b0 in range(0, cnt, PACKET):
            m = min(PACKET, cnt - b0)
            pkind = 5 + (qcount[MAX_DEFER_LIGHTS] & 1)
            qcount[MAX_DEFER_LIGHTS] += 1
            for lane in range(m):
                e = li * QCAP + b0 + lane
                set_lane(f, u, lane, sq[e, 0], sq[e, 1], sq[e, 2], sq[e, 3], sq[e, 4], sq[e, 5],
                         0.0, sq[e, 6])  # fmt: skip
                if recording:
                    _record(rec, rec_idx, j0, sq[e, 0], sq[e, 1], sq[e, 2], sq[e, 3], sq[e, 4],
                            sq[e, 5], sq[e, 6], pkind)  # fmt: skip
            occluded16(scene, f, u, valid, args, m)
            for lane in range(m):
                if f[16 * W_TFAR + lane] >= 0.0:  # unblocked
                    e = li * QCAP + b0 + lane
                    kk = sk[e]
                    srad[kk, 0] += sc[e, 0]
                    srad[kk, 1] += sc[e, 1]
                    srad[kk, 2] += sc[e, 2]
        qcount[li] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def _write_pixels(film, srad, saov, srays, sdeep, j0, width, spp, n_pixels):
    """Write the ``n_pixels`` pixels of a band whose first row is ``j0`` (pixel p = (row -
    j0) width + column; its samples ``p spp ..``) into ``film``: RGB the mean of the
    samples' radiance ``srad`` (n, 3) (a non-finite sample counted as 0: no NaN or Inf
    reaches the film), alpha the share of samples that hit, Z and N over those, albedo
    the mean of ``saov`` (n, 8: :func:`_shade_hit`'s aov), the deepest depth ``sdeep``
    (n,) and the rays ``srays`` (n,) of the pixel's samples."""
    inv_spp = 1.0 / spp
    for p in range(n_pixels):
        sr = sg = sb = 0.0
        hits = 0
        zsum = 0.0
        nsx = nsy = nsz = 0.0
        alr = alg = alb = 0.0
        deepest = rays = np.int64(0)  # not a literal 0: see _render_band's gi
        for s in range(spp):
            kk = p * spp + s
            r, g, b = srad[kk, 0], srad[kk, 1], srad[kk, 2]
            if not (math.isfinite(r) and math.isfinite(g) and math.isfinite(b)):
                r = g = b = 0.0
            sr += r
            sg += g
            sb += b
            if saov[kk, 0] > 0.0:
                hits += 1
                zsum += saov[kk, 1]
                nsx += saov[kk, 2]
                nsy += saov[kk, 3]
                nsz += saov[kk, 4]
            alr += saov[kk, 5]
            alg += saov[kk, 6]
            alb += saov[kk, 7]
            deepest = max(deepest, sdeep[kk])
            rays += srays[kk]
        _store_pixel(film, j0 + p // width, p % width, sr * inv_spp, sg * inv_spp, sb * inv_spp,
                     hits * inv_spp, zsum / hits if hits > 0 else 0.0, nsx, nsy, nsz,
                     alr * inv_spp, alg * inv_spp, alb * inv_spp, deepest, rays)  # fmt: skip


@njit(cache=True, forceinline=True, error_model="numpy")
def _store_pixel(film, j, i, r, g, b, alpha, z, nx, ny, nz, ar, ag, ab, depth, rays):
    """Write pixel (j, i) of ``film``: RGB (held at float32's largest value: the
    brightest pixels stay brightest), alpha, and where alpha > 0 the Z and the unit
    normal of the (unnormalised) normal sum n, then albedo, deepest depth and rays."""
    film[j, i, F_RGB] = min(r, F32_MAX)
    film[j, i, F_RGB + 1] = min(g, F32_MAX)
    film[j, i, F_RGB + 2] = min(b, F32_MAX)
    film[j, i, F_A] = alpha
    if alpha > 0.0:
        film[j, i, F_Z] = z
        ln = math.sqrt(nx * nx + ny * ny + nz * nz)
        if ln > 0.0:
            film[j, i, F_N] = nx / ln
            film[j, i, F_N + 1] = ny / ln
            film[j, i, F_N + 2] = nz / ln
    film[j, i, F_ALBEDO] = ar
    film[j, i, F_ALBEDO + 1] = ag
    film[j, i, F_ALBEDO + 2] = ab
    film[j, i, F_DEPTH] = depth
    film[j, i, F_RAYS] = rays


@njit(cache=True, forceinline=True, error_model="numpy")
def _camera_packet(scene, f, u, valid, args, lanes, m, prays, phits, has_cull, kind, face0,
                   oflags, fnormals, spheres):  # fmt: skip
    """Trace the m rays ``prays[lanes[:m]]`` (origin xyz, direction xyz first) loaded
    into packet (f, u) as one coherent ``rtcIntersect16`` and store their hits in
    ``phits[lanes[:m]]`` (t, u, v, geomID, primID).  A lane whose hit is a culled back
    face is traced again alone by :func:`_closest`, which walks on past it (the
    single-ray buffer is the packet's own first 24 words, free once the lane's results
    are read)."""
    intersect16(scene, f, u, valid, args, m)
    for lane in range(m):
        k = lanes[lane]
        g = u[16 * W_GEOM + lane]
        t, prim = np.float64(f[16 * W_TFAR + lane]), u[16 * W_PRIM + lane]
        phits[k, 0], phits[k, 1], phits[k, 2] = t, f[16 * W_U + lane], f[16 * W_V + lane]
        phits[k, 3], phits[k, 4] = g, prim
    if has_cull:
        for lane in range(m):
            k = lanes[lane]
            g, prim = np.uint32(phits[k, 3]), np.uint32(phits[k, 4])
            if g == INVALID_GEOMETRY_ID or not _culled(g, prim, phits[k, 0], prays[k, 0],
                                                       prays[k, 1], prays[k, 2], prays[k, 3],
                                                       prays[k, 4], prays[k, 5], kind, face0,
                                                       oflags, fnormals, spheres):  # fmt: skip
                continue
            g, t, prim, bu, bv = _closest(scene, f, u, prays[k, 0], prays[k, 1], prays[k, 2],
                                          prays[k, 3], prays[k, 4], prays[k, 5], np.inf, has_cull,
                                          kind, face0, oflags, fnormals, spheres, NO_OWN,
                                          np.uint32(0))  # fmt: skip
            phits[k, 0], phits[k, 1], phits[k, 2], phits[k, 3], phits[k, 4] = t, bu, bv, g, prim


@njit(cache=True, forceinline=True, error_model="numpy")
def _past_own(scene, f, u, lanes, m, prays, pint, phits, has_cull, kind, face0, oflags, fnormals,
              spheres):  # fmt: skip
    """After :func:`_camera_packet`: a lane whose ray leaves a primitive whose own hits are
    Embree's error (``pint[k, 3:5]``, geomID and primID: a mirror ray off a large exact
    sphere or cone, :func:`_shadow_unit`) is traced again alone past that primitive's
    hits (:func:`_closest`) where its hit is that primitive, or where it leaves a sphere
    into it (:func:`_own_chord`: the far end of the chord is the hit unless something is
    nearer, which float32 may have missed or put past it)."""
    for lane in range(m):
        k = lanes[lane]
        g0 = np.uint32(pint[k, 3])
        if g0 == NO_OWN:
            continue
        p0 = np.uint32(pint[k, 4])
        if (np.uint32(phits[k, 3]) != g0 or np.uint32(phits[k, 4]) != p0) and _own_chord(
                g0, p0, kind, face0, spheres, prays[k, 0], prays[k, 1], prays[k, 2],
                prays[k, 3], prays[k, 4], prays[k, 5]) == 0.0:  # fmt: skip
            continue
        g, t, prim, bu, bv = _closest(scene, f, u, prays[k, 0], prays[k, 1], prays[k, 2],
                                      prays[k, 3], prays[k, 4], prays[k, 5], np.inf, has_cull,
                                      kind, face0, oflags, fnormals, spheres, g0,
                                      p0)  # fmt: skip
        phits[k, 0], phits[k, 1], phits[k, 2], phits[k, 3], phits[k, 4] = t, bu, bv, g, prim


@njit(
    cache=True,
    error_model="numpy",
    _nrt=False,
    fastmath={"nsz", "arcp", "contract", "afn", "reassoc"},
)
def _render_band(scene, b, width, height, nx_s, ny_s, seed, jitter, max_depth, cam, env, variant,
                 geo, mats, lights, film, counts, rec, rec_idx, dcounts, f, u, valid, args, lanes,
                 rowc, tile, dq, wave, halt):  # fmt: skip
    """Render band ``b`` of the image, rows ``b * th`` to ``b * th + th - 1`` (th =
    ``tile[1]``; fewer at the bottom), into ``film`` (see :func:`_render_rows`), with the
    caller's scratch arrays (f, u, valid, args: an ``RTCRayHit16`` packet, also used as a
    single RTCRayHit; lanes (16,) int64; rowc (N_COUNTERS,): the band's ray counters,
    private to the thread until the band is done, so that threads never write to the
    same cache line per ray; dq the shadow-ray queue of :func:`_queue_shadows`; ``wave``
    the ray tree's level queues and the band's samples, :func:`_wave`; ``halt`` (1,) int64,
    set by the caller when the render is interrupted: the band stops where it is, between
    two packets of a level, since one sample's tree can hold 2^max_depth rays).  The band's rays
    are counted (and recorded) at its first row.  Sample k of the band is ``((row - first
    row) W + column) spp + s``, s in stratum ``(s mod nx_s, s div nx_s)``.

    The ray tree is traced breadth-first, over chunks of QCAP samples.  Level d of
    ``wave`` holds the tree's rays of depth d; level 0 a chunk's camera rays, made as the
    chunk starts (the band's rays are never all in memory: kept per band, with their hits,
    they took 30 words a sample, which two processes side by side on two cores felt), in
    the order of the camera packets: ``tile[0] x tile[1]`` pixels times their spp samples
    (:func:`packet_tile`; neighbouring samples share most of their traversal,
    benchmarks/packets.py: 3-4x the rate of single rays from 4 spp, 2.9x for 4x4-pixel
    packets at 1 spp where a 16-pixel strip gains only 1.2x).  The deepest level that
    holds rays gives up to QCAP of them (its last), which go to Embree as coherent 16-ray
    packets (the reflection rays together and the refraction rays together: rays that
    neighbouring samples send one way share their traversal too), are shaded
    (:func:`_shade_hit`), and push their children into level d + 1, which was empty: a
    level never holds more than 2 QCAP rays.  With V_DEFER every hit's shadow rays wait
    in the queue and go to Embree in coherent packets per light (:func:`_flush_shadows`)
    whenever a light's entries could reach QCAP.  At the end of the band its pixels are
    written (:func:`_write_pixels`).  Every sample's radiance is the same sum of the
    same terms as the depth-first walk's (:func:`_trace_sample`), in another order; the
    order is fixed, so images stay identical between runs and thread counts.

    Compiled without numba's reference counting (``_nrt=False``): every array this
    function and the ray tree inlined into it touch is allocated by the caller, and the
    atomic increments and decrements numba emits for each array handed to an inlined
    function were, measured with perf, a third of the render time.  The ray tree is
    inlined here, in a plain function: inlined into the (then parallel) loop over the
    bands it made numba's compile 3x slower for no gain at run time.  One call site
    each for the packet query and the shading: each is inlined, and a second would
    compile it again.

    Every helper of the kernels is compiled as a function of its own and inlined by LLVM
    (``forceinline=True``), not by numba (``inline="always"``, which re-types the
    helper's IR at every call site): the same machine code at run time
    (``benchmarks/tree_ab.py``), a third of the compile time (docs/benchmarks.md).
    """
    recording, profiling, has_cull = _variant_flags(variant)
    spp = nx_s * ny_s
    kind, face0, uvmode, omat, oflags, verts, vnormals, uvs, faces, fnormals, spheres, texels = geo
    tex = (uvmode, uvs, texels)
    wf, wi, wn, whit, srad, saov, srays, sdeep = wave
    tw, th = tile[0], tile[1]
    j0 = b * th
    j1 = min(height, j0 + th)
    n = (j1 - j0) * width * spp
    rowc[:] = 0
    rowc[K_CAMERA] = n
    if profiling:
        dcounts[j0, 0, K_CAMERA] += n
    defer = (variant & V_DEFER) != 0
    n_lv = wn.shape[0]  # max_depth + 1 levels
    half = QCAP  # the rays a level gives at a time
    srad[:n] = 0.0
    srays[:n] = 0
    sdeep[:n] = 0
    since = 0  # hits shaded since the shadow queue was emptied: entries per light, at most
    parity = 0  # secondary packets traced: their recorded kinds alternate with it
    # the next camera sample, in the order of the camera packets: column block gi0 (tw
    # pixels wide), row gj, pixel gi, sample gs in stratum (ix, iy) of the pixel's key
    # (np.int64(0), not 0: a variable that starts as a literal 0 makes numba compile each
    # kernel it is passed to twice, for Literal[int](0) and for int64: 0.3 s of a cold
    # start for camera_ray alone)
    gi0, gj, gi, gs, ix, iy = 0, j0, np.int64(0), np.int64(0), 0, 0
    key = _pixel_key(seed, j0 * width)
    for c0 in range(0, n, half):
        if halt[0] != 0:
            return
        c1 = min(n, c0 + half)
        # ------------------------------------------------------ level 0: camera rays
        for e in range(c1 - c0):
            if jitter:
                jx, jy = _jitter(key, gs)
            else:
                jx = jy = 0.5
            (wf[0, e, 0], wf[0, e, 1], wf[0, e, 2], wf[0, e, 3], wf[0, e, 4],
             wf[0, e, 5]) = camera_ray(cam, gi, gj, (ix + jx) / nx_s, (iy + jy) / ny_s, width,
                                       height)  # fmt: skip
            wf[0, e, 6], wf[0, e, 7], wf[0, e, 8] = 1.0, 1.0, 1.0
            wi[0, e, 0], wi[0, e, 1] = 0, 0
            wi[0, e, 3], wi[0, e, 4] = NO_OWN, 0
            wi[0, e, 2] = ((gj - j0) * width + gi) * spp + gs
            gs += 1
            ix += 1
            if ix == nx_s:
                ix = 0
                iy += 1
            if gs == spp:  # the next pixel: across the block, then down, then the next block
                gs = ix = iy = 0
                gi += 1
                if gi == min(width, gi0 + tw):
                    gi = gi0
                    gj += 1
                    if gj == j1:
                        gj = j0
                        gi0 += tw
                        gi = gi0
                key = _pixel_key(seed, gj * width + gi)
        wn[0] = c1 - c0
        top = 0  # the deepest level that may hold rays
        while True:
            if halt[0] != 0:
                return
            while top > 0 and wn[top] == 0:
                top -= 1
            d = top
            if wn[d] == 0:
                break
            s1 = wn[d]
            s0 = max(0, s1 - half)
            wn[d] = s0
            lvf, lvi = wf[d], wi[d]
            # -------------------------------------------------- the level's rays, in packets
            # camera rays (kind 0) at level 0; deeper, the reflection rays, then the
            # refraction rays
            for pk in range(0 if d == 0 else 1, 1 if d == 0 else 3):
                e = s0
                while e < s1:
                    m = np.int64(0)  # not a literal 0: see gi above
                    while e < s1 and m < PACKET:
                        if lvi[e, 1] == pk:
                            set_lane(f, u, m, lvf[e, 0], lvf[e, 1], lvf[e, 2], lvf[e, 3],
                                     lvf[e, 4], lvf[e, 5], 0.0, np.inf)  # fmt: skip
                            if recording:  # kind 0 camera, 7/8 reflection, 9/10 refraction
                                _record(rec, rec_idx, j0, lvf[e, 0], lvf[e, 1], lvf[e, 2],
                                        lvf[e, 3], lvf[e, 4], lvf[e, 5], np.inf,
                                        0 if pk == 0 else 5 + 2 * pk + (parity & 1))  # fmt: skip
                            lanes[m] = e
                            m += 1
                        e += 1
                    if m > 0:
                        if pk > 0:
                            rowc[pk + 1] += m
                            if profiling:
                                dcounts[j0, d, pk + 1] += m
                            parity += 1
                        _camera_packet(scene, f, u, valid, args, lanes, m, lvf, whit, has_cull,
                                       kind, face0, oflags, fnormals, spheres)  # fmt: skip
                        if pk == 1:
                            _past_own(scene, f, u, lanes, m, lvf, lvi, whit, has_cull, kind,
                                      face0, oflags, fnormals, spheres)  # fmt: skip
            # -------------------------------------------------- their hits, shaded
            dn = min(d + 1, n_lv - 1)  # at max_depth no child is pushed
            nd = np.int64(0)  # level d + 1 is empty: d is the deepest level holding rays
            for e in range(s0, s1):
                if defer and since == QCAP:
                    _flush_shadows(scene, f, u, valid, args, lights.shape[0], dq, srad, j0,
                                   recording, rec, rec_idx)  # fmt: skip
                    since = 0
                since += 1
                k = lvi[e, 2]
                r, gg, bb, nd, nsh = _shade_hit(scene, f, u, variant, env, max_depth, kind,
                                                face0, tex, omat, oflags, verts, vnormals, faces,
                                                fnormals, spheres, mats, lights, rowc, j0,
                                                dcounts, rec, rec_idx, dq, lvf, lvi, e,
                                                np.uint32(whit[e, 3]), whit[e, 0],
                                                np.uint32(whit[e, 4]), whit[e, 1], whit[e, 2],
                                                wf[dn], wi[dn], nd, saov[k])  # fmt: skip
                srad[k, 0] += r
                srad[k, 1] += gg
                srad[k, 2] += bb
                srays[k] += 1 + nsh
                if d > sdeep[k]:
                    sdeep[k] = d
            if d + 1 < n_lv and nd > 0:
                wn[d + 1] = nd
                top = d + 1
    if defer:
        _flush_shadows(scene, f, u, valid, args, lights.shape[0], dq, srad, j0, recording, rec,
                       rec_idx)  # fmt: skip
    _write_pixels(film, srad, saov, srays, sdeep, j0, width, spp, (j1 - j0) * width)
    for c in range(N_COUNTERS):
        counts[j0, c] += rowc[c]


@njit(cache=True, forceinline=True, error_model="numpy")
def _env(bg, amb, cam, unit):
    """(8,) the background and ambient radiance (3 + 3), 1.0 for a parallel camera, and
    the scene's ray-offset unit."""
    env = np.empty(8)
    env[0], env[1], env[2], env[3], env[4], env[5] = bg[0], bg[1], bg[2], amb[0], amb[1], amb[2]
    env[6] = 1.0 if cam[C_TYPE] != TYPE_PERSPECTIVE else 0.0
    env[7] = unit
    return env


@njit(cache=True, forceinline=True, error_model="numpy")
def _scratch(n, max_depth):
    """One thread's scratch arrays for adaptive sampling's bands of ``n`` camera rays:
    (f, u, valid, args) a coherent packet buffer, lanes (16,), stack (max_depth + 3, 9),
    istack (max_depth + 3, 5), aov (8,), prays (n, 6), phits (n, 5), rowc (N_COUNTERS,)
    zeroed."""
    f, u, valid, args = packet_buffer(True)
    return (f, u, valid, args, np.empty(PACKET, np.int64), np.empty((max_depth + 3, 9)),
            np.empty((max_depth + 3, 5), np.int64), np.empty(8), np.empty((n, 6)),
            np.empty((n, 5)), np.zeros(N_COUNTERS, np.int64))  # fmt: skip


@njit(cache=True, forceinline=True, error_model="numpy")
def _wave(n, max_depth):
    """One thread's level queues of the ray tree (:func:`_render_band`) for bands of
    ``n`` samples: wf (max_depth + 1, 2 QCAP, 9) float64 rays (origin, direction,
    throughput), wi (max_depth + 1, 2 QCAP, 5) int64 (depth, kind, sample, and the
    primitive a ray leaves outwards past its own hits: geomID, primID, NO_OWN none), wn
    (max_depth + 1,) int64 rays per level, whit (2 QCAP, 5) hits (t, u, v, geomID, primID)
    of the rays a level gives, at their index; and per sample srad (n, 3) float64
    radiance, saov (n, 8) aov, srays (n,) and sdeep (n,) int64 rays traced and deepest
    depth."""
    lv = max_depth + 1
    return (np.empty((lv, 2 * QCAP, 9)), np.empty((lv, 2 * QCAP, 5), np.int64),
            np.zeros(lv, np.int64), np.empty((2 * QCAP, 5)), np.empty((n, 3)), np.empty((n, 8)),
            np.empty(n, np.int64), np.empty(n, np.int64))  # fmt: skip


@njit(cache=True, forceinline=True, error_model="numpy")
def _shadow_queue(defer):
    """An empty shadow-ray queue (:func:`_queue_shadows`) for up to MAX_DEFER_LIGHTS
    lights (``defer`` False: a queue of no entries, for kernels that never defer)."""
    q = MAX_DEFER_LIGHTS * QCAP if defer else 0
    return (np.empty((q, 7)), np.empty((q, 3)), np.empty(q, np.int64),
            np.zeros(MAX_DEFER_LIGHTS + 1, np.int64))  # fmt: skip


@njit(cache=True, nogil=True, error_model="numpy")
def _render_rows(scene, bands, width, height, nx_s, ny_s, seed, jitter, max_depth, cam, bg, amb,
                 unit, variant, geo, mats, lights, film, counts, rec, rec_idx, dcounts, tile,
                 halt):  # fmt: skip
    """Render the given bands of rows into ``film`` (height, width, N_CHANNELS) float32:
    band b is rows ``b * tile[1]`` to ``b * tile[1] + tile[1] - 1`` (``tile``: (2,) int64
    packet width and height in pixels, :func:`packet_tile`).  ``halt`` (1,) int64: the
    threads' stop flag (:func:`raytrace.renderer.trace_in_threads`); where it is not 0 the
    call returns at the next packet, its bands incomplete.  ``bg``, ``amb`` (3,): the
    background and ambient radiance; ``unit``: the scene's ray-offset unit
    (:func:`raytrace.config.offset_unit`).

    Samples: an ``nx_s x ny_s`` stratified grid per pixel (jittered unless ``jitter`` is
    False), box filter.  Bands are independent; each writes only its own film rows and
    counter row, so the threads of :func:`trace_bands`, each calling this on its own
    bands (the GIL released), never share memory.

    ``variant`` is a bit mask of the code paths a render needs: V_RECORD (store every ray
    in ``rec``), V_PROFILE (count rays by depth into ``dcounts``), V_CULL (some object
    culls back faces), V_GOURAUD (some mesh is Gouraud shaded).  It is compiled in as a
    constant (pass a :class:`KernelVariant`: one cached kernel per mask), so a plain
    render carries none of the others' code: compiling culling and Gouraud shading in,
    unused, costs 7-8 % on whitted.toml (``benchmarks/kernel_ab.py variants``).
    """
    env = _env(bg, amb, cam, unit)
    n = width * nx_s * ny_s * tile[1]
    # One set of scratch arrays for all the bands of this call, not one per band: with a
    # small malloc trim threshold (Dask's workers set MALLOC_TRIM_THRESHOLD_ = 65536,
    # which also stops glibc's dynamic mmap threshold), every band's arrays came back as
    # fresh pages from the kernel, each a page fault: renders 1.46x slower.
    f, u, valid, args = packet_buffer(True)
    lanes = np.empty(PACKET, np.int64)
    rowc = np.zeros(N_COUNTERS, np.int64)
    dq = _shadow_queue((variant & V_DEFER) != 0)
    wave = _wave(n, max_depth)
    for k in range(bands.shape[0]):
        dq[3][:] = 0  # each band starts with an empty queue and its packet counter at 0
        _render_band(scene, bands[k], width, height, nx_s, ny_s, seed, jitter, max_depth, cam,
                     env, variant, geo, mats, lights, film, counts, rec, rec_idx, dcounts, f, u,
                     valid, args, lanes, rowc, tile, dq, wave, halt)  # fmt: skip


# ------------------------------------------------------------------ adaptive sampling
#: words of one adaptive sample: rgb, hit, Z, N xyz, albedo rgb, rays, deepest depth
S_RGB, S_HIT, S_Z, S_N, S_ALBEDO, S_RAYS, S_DEPTH = 0, 3, 4, 5, 8, 11, 12
SAMPLE_WORDS = 13
#: rows of one adaptive band: its pixel corners are traced once, (B + 1) corner rows for
#: B pixel rows (a band per row would trace every corner row twice)
ADAPTIVE_BAND = 8


@njit(
    cache=True,
    error_model="numpy",
    _nrt=False,
    fastmath={"nsz", "arcp", "contract", "afn", "reassoc"},
)
def _shade_camera_ray(scene, f, u, prays, phits, k, out, max_depth, env, variant, geo, tex,
                      mats, lights, stack, istack, rowc, row, aov, rec, rec_idx, dcounts, dq,
                      halt):  # fmt: skip
    """Shade camera ray k (hit already in ``phits[k]``) into ``out`` (SAMPLE_WORDS,):
    the ray tree's radiance (non-finite radiance becomes 0: no NaN or Inf reaches the
    film) and the sample's AOVs, rays and depth.  A function of its own (not inlined) so
    that the adaptive band's two call sites share one copy of the ray tree."""
    kind, face0, uvmode, omat, oflags, verts, vnormals, uvs, faces, fnormals, spheres, texels = geo
    r, g, b, dpt, nr = _trace_sample(scene, f, u, prays, phits, k, max_depth, env, variant, kind,
                                     face0, tex, omat, oflags, verts, vnormals, faces, fnormals,
                                     spheres, mats, lights, stack, istack, rowc, row, aov, rec,
                                     rec_idx, dcounts, dq, halt)  # fmt: skip
    if not (math.isfinite(r) and math.isfinite(g) and math.isfinite(b)):
        r = g = b = 0.0
    out[S_RGB], out[S_RGB + 1], out[S_RGB + 2] = r, g, b
    for c in range(8):
        out[S_HIT + c] = aov[c]
    out[S_RAYS], out[S_DEPTH] = nr, dpt


@njit(cache=True, forceinline=True, error_model="numpy")
def _differ(grid, a0, b0, a1, b1, threshold):
    """Whether the samples at the four corners (a0|a1, b0|b1) of a square differ by more
    than ``threshold`` in some channel of their radiance clamped to [0, 1] (Whitted 1980:
    subdivide where the corner intensities differ)."""
    for c in range(3):
        v00 = min(1.0, max(0.0, grid[b0, a0, c]))
        v10 = min(1.0, max(0.0, grid[b0, a1, c]))
        v01 = min(1.0, max(0.0, grid[b1, a0, c]))
        v11 = min(1.0, max(0.0, grid[b1, a1, c]))
        if max(v00, v10, v01, v11) - min(v00, v10, v01, v11) > threshold:
            return True
    return False


@njit(
    cache=True,
    error_model="numpy",
    _nrt=False,
    fastmath={"nsz", "arcp", "contract", "afn", "reassoc"},
)
def _render_adaptive_band(scene, b, width, height, threshold, max_level, max_depth, cam, env,
                          variant, geo, mats, lights, film, counts, rec, rec_idx, dcounts, f, u,
                          valid, args, lanes, stack, istack, aov, prays, phits, rowc, work,
                          halt):  # fmt: skip
    """Adaptive anti-aliasing as Whitted (1980) proposed it, for band ``b`` (rows ``b *
    ADAPTIVE_BAND`` on): rays through the pixel corners (traced once per band, in coherent
    packets, and shared by the pixels that meet there); a pixel whose four corners
    :func:`_differ` by more than ``threshold`` is split into four squares, each split again
    the same way, down to ``max_level`` (2^-max_level of a pixel a side), new rays through
    the new corners (shared between the squares of the pixel).  The pixel's value is the
    area-weighted mean of its squares' corner means (each square's four corners weigh a
    quarter of its area each): a trapezoid-rule box filter that converges to the pixel's
    integral as the threshold falls.

    ``work`` is the tuple (corners, grid, stamp, squares, dq) of scratch arrays (dq: an
    empty shadow queue, :func:`_shadow_queue`; adaptive sampling never defers): corners
    ((B + 1) (W + 1), SAMPLE_WORDS) the band's corner samples; grid (G, G, SAMPLE_WORDS)
    the samples of the pixel being split on its finest lattice (G = 2^max_level + 1, index
    (b, a) for raster offset (a, b) / (G - 1)); stamp (G, G) int64 which lattice points hold
    this pixel's samples; squares (4 max_level + 4, 3) int64 the stack of squares (a, b,
    side).  prays / phits hold at least (B + 1) (W + 1) rays.  Film channels as
    :func:`_render_band`; F_RAYS counts the pixel's own rays and each corner's shared
    by the band's pixels that meet there (a half or a quarter; the whole at the band's
    and the image's edges), so that it sums to the rays traced: the corner row between
    two bands is traced by both.  ``halt``: as :func:`_render_band`'s (checked per pixel
    row and, in :func:`_trace_sample`, per ray).
    """
    recording, profiling, has_cull = _variant_flags(variant)
    corners, grid, stamp, squares, dq = work
    kind, face0, uvmode, omat, oflags, verts, vnormals, uvs, faces, fnormals, spheres, texels = geo
    tex = (uvmode, uvs, texels)
    j0 = b * ADAPTIVE_BAND
    j1 = min(height, j0 + ADAPTIVE_BAND)
    w1 = width + 1
    n_lat = 1 << max_level
    inv_lat = 1.0 / n_lat
    # ---------------------------------------------------------- corner rays, in packets
    n = (j1 - j0 + 1) * w1
    m = np.int64(0)  # not a literal 0 (nor the kinds and the sample index below): see gi
    for k in range(n):
        cj, ci = j0 + k // w1, k % w1
        (prays[k, 0], prays[k, 1], prays[k, 2], prays[k, 3], prays[k, 4],
         prays[k, 5]) = camera_ray(cam, ci, cj, 0.0, 0.0, width, height)  # fmt: skip
        if recording:
            _record(rec, rec_idx, j0, prays[k, 0], prays[k, 1], prays[k, 2], prays[k, 3],
                    prays[k, 4], prays[k, 5], np.inf, np.int64(0))  # fmt: skip
        set_lane(f, u, m, prays[k, 0], prays[k, 1], prays[k, 2], prays[k, 3], prays[k, 4],
                 prays[k, 5], 0.0, np.inf)  # fmt: skip
        lanes[m] = k
        m += 1
        if m == PACKET or k == n - 1:
            _camera_packet(scene, f, u, valid, args, lanes, m, prays, phits, has_cull, kind,
                           face0, oflags, fnormals, spheres)  # fmt: skip
            m = 0
    rowc[:] = 0
    rowc[K_CAMERA] = n
    if profiling:
        dcounts[j0, 0, K_CAMERA] += n
    for k in range(n):
        _shade_camera_ray(scene, f, u, prays, phits, k, corners[k], max_depth, env, variant, geo,
                          tex, mats, lights, stack, istack, rowc, j0, aov, rec, rec_idx,
                          dcounts, dq, halt)  # fmt: skip
    # ---------------------------------------------------------- pixels, split as needed
    stamp[:, :] = -1
    for j in range(j0, j1):
        if halt[0] != 0:
            return
        for i in range(width):
            pix = j * width + i
            kc = (j - j0) * w1 + i
            for c in range(SAMPLE_WORDS):
                grid[0, 0, c] = corners[kc, c]
                grid[0, n_lat, c] = corners[kc + 1, c]
                grid[n_lat, 0, c] = corners[kc + w1, c]
                grid[n_lat, n_lat, c] = corners[kc + w1 + 1, c]
            stamp[0, 0] = stamp[0, n_lat] = stamp[n_lat, 0] = stamp[n_lat, n_lat] = pix
            acc_r = acc_g = acc_b = acc_hit = acc_z = acc_nx = acc_ny = acc_nz = 0.0
            acc_ar = acc_ag = acc_ab = 0.0
            own_rays = 0.0
            deepest = 0.0
            squares[0, 0], squares[0, 1], squares[0, 2] = 0, 0, n_lat
            sp = 1
            while sp > 0:
                sp -= 1
                a0, b0, side = squares[sp, 0], squares[sp, 1], squares[sp, 2]
                a1, b1 = a0 + side, b0 + side
                if side > 1 and _differ(grid, a0, b0, a1, b1, threshold):
                    h = side >> 1
                    # the five new lattice points: edge midpoints and the centre
                    for q in range(5):
                        if q == 0:
                            qa, qb = a0 + h, b0
                        elif q == 1:
                            qa, qb = a0, b0 + h
                        elif q == 2:
                            qa, qb = a0 + h, b0 + h
                        elif q == 3:
                            qa, qb = a1, b0 + h
                        else:
                            qa, qb = a0 + h, b1
                        if stamp[qb, qa] == pix:
                            continue
                        ox, oy, oz, dx, dy, dz = camera_ray(cam, i, j, qa * inv_lat,
                                                            qb * inv_lat, width,
                                                            height)  # fmt: skip
                        prays[0, 0], prays[0, 1], prays[0, 2] = ox, oy, oz
                        prays[0, 3], prays[0, 4], prays[0, 5] = dx, dy, dz
                        if recording:  # kind 4: a camera ray traced alone
                            _record(rec, rec_idx, j0, ox, oy, oz, dx, dy, dz, np.inf, np.int64(4))
                        g, t, prim, bu, bv = _closest(scene, f, u, ox, oy, oz, dx, dy, dz, np.inf,
                                                      has_cull, kind, face0, oflags, fnormals,
                                                      spheres, NO_OWN, np.uint32(0))  # fmt: skip
                        phits[0, 0], phits[0, 1], phits[0, 2] = t, bu, bv
                        phits[0, 3], phits[0, 4] = g, prim
                        rowc[K_CAMERA] += 1
                        if profiling:
                            dcounts[j0, 0, K_CAMERA] += 1
                        _shade_camera_ray(scene, f, u, prays, phits, np.int64(0), grid[qb, qa],
                                          max_depth, env, variant, geo, tex, mats, lights, stack,
                                          istack, rowc, j0, aov, rec, rec_idx, dcounts, dq,
                                          halt)  # fmt: skip
                        stamp[qb, qa] = pix
                        own_rays += grid[qb, qa, S_RAYS]
                    for q in range(4):
                        squares[sp, 0] = a0 + h * (q & 1)
                        squares[sp, 1] = b0 + h * (q >> 1)
                        squares[sp, 2] = h
                        sp += 1
                    continue
                wq = 0.25 * (side * inv_lat) * (side * inv_lat)
                for q in range(4):
                    qa = a0 if (q & 1) == 0 else a1
                    qb = b0 if (q >> 1) == 0 else b1
                    s_ = grid[qb, qa]
                    acc_r += wq * s_[S_RGB]
                    acc_g += wq * s_[S_RGB + 1]
                    acc_b += wq * s_[S_RGB + 2]
                    wh = wq * s_[S_HIT]
                    acc_hit += wh
                    acc_z += wh * s_[S_Z]
                    acc_nx += wh * s_[S_N]
                    acc_ny += wh * s_[S_N + 1]
                    acc_nz += wh * s_[S_N + 2]
                    acc_ar += wq * s_[S_ALBEDO]
                    acc_ag += wq * s_[S_ALBEDO + 1]
                    acc_ab += wq * s_[S_ALBEDO + 2]
                    deepest = max(deepest, s_[S_DEPTH])
            # each corner's rays shared by the band's pixels that meet there (1, 2 or 4),
            # so that the channel sums to the rays traced
            c0 = 1.0 if i == 0 else 0.5
            c1 = 1.0 if i == width - 1 else 0.5
            r0 = 1.0 if j == j0 else 0.5
            r1 = 1.0 if j == j1 - 1 else 0.5
            rays = own_rays + (
                r0 * (c0 * corners[kc, S_RAYS] + c1 * corners[kc + 1, S_RAYS])
                + r1 * (c0 * corners[kc + w1, S_RAYS] + c1 * corners[kc + w1 + 1, S_RAYS])
            )  # fmt: skip
            _store_pixel(film, j, i, acc_r, acc_g, acc_b, acc_hit,
                         acc_z / acc_hit if acc_hit > 0.0 else 0.0, acc_nx, acc_ny, acc_nz,
                         acc_ar, acc_ag, acc_ab, deepest, rays)  # fmt: skip
    for c in range(N_COUNTERS):
        counts[j0, c] += rowc[c]


@njit(cache=True, nogil=True, error_model="numpy")
def _render_adaptive_rows(scene, bands, width, height, threshold, max_level, max_depth, cam, bg,
                          amb, unit, variant, geo, mats, lights, film, counts, rec, rec_idx,
                          dcounts, halt):  # fmt: skip
    """:func:`_render_adaptive_band` for each of ``bands`` (band b: rows ``b *
    ADAPTIVE_BAND`` on), one after another (:func:`trace_adaptive_bands` runs threads of
    them); arguments as :func:`_render_rows`, with ``threshold``
    (contrast in [0, 1]) and ``max_level`` (0 .. config.ADAPTIVE_MAX_LEVEL) instead of the
    sample grid, seed and jitter (the corner rays are deterministic)."""
    env = _env(bg, amb, cam, unit)
    n = (ADAPTIVE_BAND + 1) * (width + 1)
    g = (1 << max_level) + 1
    # one set of scratch arrays for all the bands of this call (see _render_rows)
    f, u, valid, args, lanes, stack, istack, aov, prays, phits, rowc = _scratch(n, max_depth)
    work = (
        np.empty((n, SAMPLE_WORDS)),
        np.empty((g, g, SAMPLE_WORDS)),
        np.empty((g, g), np.int64),
        np.empty((4 * max_level + 4, 3), np.int64),
        _shadow_queue(np.bool_(False)),  # not a literal False: see _render_band
    )
    for k in range(bands.shape[0]):
        _render_adaptive_band(scene, bands[k], width, height, threshold, max_level, max_depth,
                              cam, env, variant, geo, mats, lights, film, counts, rec, rec_idx,
                              dcounts, f, u, valid, args, lanes, stack, istack, aov, prays,
                              phits, rowc, work, halt)  # fmt: skip


def trace_adaptive_bands(scene_handle: int, bands: np.ndarray, width: int, height: int,
                         args: tuple) -> None:  # fmt: skip
    """:func:`trace_bands` for adaptive sampling: ``args`` the tail of
    :func:`_render_adaptive_rows`'s arguments, from ``threshold`` on; band b is rows
    ``b * ADAPTIVE_BAND`` on."""
    _render_adaptive_rows(scene_handle, bands, width, height, *args)


def kernel(adaptive: bool = False):
    """The numba dispatcher of the render kernel, stratified or adaptive (for its cache
    statistics)."""
    return _render_adaptive_rows if adaptive else _render_rows


def trace_bands(scene_handle: int, bands: np.ndarray, width: int, height: int, args: tuple) -> None:
    """Trace bands ``bands`` ((n,) int64) of a ``width`` x ``height`` film into the
    arrays of ``args`` (the tail of :func:`_render_rows`'s arguments, from ``nx_s`` on;
    band b is rows ``b * tile[1]`` on, ``tile`` the last argument), on the Embree scene
    ``scene_handle``.  An empty ``bands`` only compiles the kernel (or loads it from
    numba's cache)."""
    _render_rows(scene_handle, bands, width, height, *args)


def defers(n_lights: int, has_cull: bool) -> bool:
    """Whether a stratified render traces its shadow rays in packets (V_DEFER): some light
    and at most MAX_DEFER_LIGHTS, and no back-face culling (a culled face is walked past
    one ray at a time)."""
    return 0 < n_lights <= MAX_DEFER_LIGHTS and not has_cull


def packet_tile(spp: int) -> np.ndarray:
    """(2,) int64 width and height in pixels of a 16-ray camera packet at ``spp`` samples
    per pixel: 4x4 at 1 spp, 4x2 at 2, 2x2 at 4, 2x1 at 8, and one pixel (its samples in
    consecutive packets) at 16 or more or where spp does not divide 16.  The height is the
    band of rows one kernel task renders."""
    per = PACKET // spp if spp < PACKET and PACKET % spp == 0 else 1
    th = int(math.isqrt(per))
    return np.array([per // th, th], np.int64)


def sample_grid(spp: int) -> tuple[int, int]:
    """Stratification grid ``(nx, ny)`` with ``nx * ny = spp`` and ``ny`` the largest
    divisor of spp not above sqrt(spp) (a square grid when spp is a square)."""
    ny = int(math.isqrt(spp))
    while spp % ny:
        ny -= 1
    return spp // ny, ny


# ------------------------------------------------------------------ one ray at a time
# The ray tree of one pixel (raytrace.integrators.raytree) calls the kernel's own pieces
# from Python, one ray at a time, through these.  They make the kernel's queries: a
# stratified render traces camera, reflection and refraction rays in 16-ray packets, and
# shadow rays too where it defers them (V_DEFER); Embree's packet and single-ray code
# can place a hit on a sphere a few ulps apart, which a deep tree amplifies, so a ray is
# traced here as a packet of one lane (a lane's result does not depend on the others).
@njit(cache=True, error_model="numpy")
def closest_hit(scene, f, u, valid, args, ox, oy, oz, dx, dy, dz, has_cull, kind, face0, oflags,
                fnormals, spheres, g0, p0):  # fmt: skip
    """The kernel's closest hit of one ray (back faces of ``cull_backfaces`` objects
    skipped, as :func:`_camera_packet` skips them, and the hits on primitive (g0, p0), the
    one a mirror ray leaves outwards, as :func:`_past_own` skips them; g0 = NO_OWN: none)
    in the packet buffer (f, u, valid, args: :func:`raytrace.accel.embree.packet_buffer`):
    (geomID, t, prim, u, v), geomID = INVALID_GEOMETRY_ID on a miss."""
    lanes = np.zeros(1, np.int64)
    ray = np.empty((1, 6))
    ray[0, 0], ray[0, 1], ray[0, 2], ray[0, 3], ray[0, 4], ray[0, 5] = ox, oy, oz, dx, dy, dz
    pint = np.empty((1, 5), np.int64)
    pint[0, 3], pint[0, 4] = g0, p0
    hit = np.empty((1, 5))
    set_lane(f, u, 0, ox, oy, oz, dx, dy, dz, 0.0, np.inf)
    _camera_packet(scene, f, u, valid, args, lanes, 1, ray, hit, has_cull, kind, face0, oflags,
                   fnormals, spheres)  # fmt: skip
    _past_own(scene, f, u, lanes, 1, ray, pint, hit, has_cull, kind, face0, oflags, fnormals,
              spheres)  # fmt: skip
    return np.uint32(hit[0, 3]), hit[0, 0], np.uint32(hit[0, 4]), hit[0, 1], hit[0, 2]


@njit(cache=True, error_model="numpy")
def shadow_blocked(scene, f, u, valid, args, ox, oy, oz, dx, dy, dz, tmax, packet, has_cull,
                   kind, face0, oflags, fnormals, spheres, g0, p0):  # fmt: skip
    """The kernel's shadow test of the segment (0, tmax) along unit d from o, a ray that
    leaves primitive (g0, p0) (g0 = NO_OWN: none): where it skips that primitive's hits
    (:func:`_shadow_unit`), one ray at a time past them; else as a one-lane
    ``rtcOccluded16`` where ``packet`` (the kernel defers its shadow rays,
    :func:`defers`), or as the kernel's single ray."""
    if packet and g0 == NO_OWN:
        set_lane(f, u, 0, ox, oy, oz, dx, dy, dz, 0.0, tmax)
        occluded16(scene, f, u, valid, args, 1)
        return not (f[16 * W_TFAR] >= 0.0)
    return _blocked(scene, f, u, ox, oy, oz, dx, dy, dz, tmax, has_cull, kind, face0, oflags,
                    fnormals, spheres, g0, p0)  # fmt: skip


@njit(cache=True, error_model="numpy")
def surface_point(g, prim, bu, bv, ox, oy, oz, dx, dy, dz, t, kind, face0, oflags, verts,
                  vnormals, faces, fnormals, spheres, unit):  # fmt: skip
    """Hit point, unit geometric normal and unit shading normal of hit (g, prim, bu, bv)
    at distance t along o + t d, as the kernel computes them (9 floats); ``unit`` the
    scene's offset unit."""
    return _surface(g, prim, bu, bv, ox, oy, oz, dx, dy, dz, t, kind, face0, oflags, verts,
                    vnormals, faces, fnormals, spheres, unit)  # fmt: skip


@njit(cache=True, error_model="numpy")
def hit_unit(g, prim, kind, face0, spheres, unit):
    """The ray-offset unit of the reflection and refraction rays at hit (g, prim), as the
    kernel takes it (:func:`_hit_unit`)."""
    return _hit_unit(g, prim, kind, face0, spheres, unit)


@njit(cache=True, error_model="numpy")
def shadow_unit(g, prim, kind, face0, spheres, unit, px, py, pz, gx, gy, gz):
    """(ray-offset unit of the shadow rays at hit point p of (g, prim), whether their hits
    on (g, prim) are skipped), as the kernel takes them (:func:`_shadow_unit`)."""
    return _shadow_unit(_own_share(g, prim, kind, face0, spheres), g, prim, kind, face0,
                        spheres, unit, px, py, pz, gx, gy, gz)  # fmt: skip


@njit(cache=True, error_model="numpy")
def gouraud_light(scene, f, u, has_cull, kind, face0, oflags, fnormals, spheres, lights, verts,
                  vnormals, faces, fi, bu, bv, nsgn, gx, gy, gz, ex, ey, ez, from_point, shin,
                  has_spec, classic, unit):  # fmt: skip
    """:func:`_gouraud_direct` of face ``fi`` with the kernel's shadow rays (uncounted,
    unrecorded), offset by the scene's ``unit``: (D rgb, S rgb, shadow rays)."""
    counts = np.zeros(N_COUNTERS, np.int64)
    dcounts = np.zeros((1, 1, N_COUNTERS), np.int64)
    rec = np.zeros((0, 8), np.float32)
    rec_idx = np.zeros(1, np.int64)
    shadow = (scene, f, u, kind, face0, oflags, fnormals, spheres, counts, 0, 0, dcounts, rec,
              rec_idx, (NO_OWN, np.uint32(0)))  # fmt: skip
    return _gouraud_direct(lights, V_GOURAUD | V_CULL if has_cull else V_GOURAUD, shadow, verts,
                           vnormals, faces, fi, bu, bv, nsgn, gx, gy, gz, ex, ey, ez, from_point,
                           shin, has_spec, classic, unit)  # fmt: skip
