"""Direct light: a light as seen from a point, and the one sum over the lights.

Both engines call :func:`direct_light`: the Whitted tracer with shadow rays, the raster
preview without.  Which of the two a call compiles to is decided by the type of its
``shadow`` argument, at compile time: ``None`` (every light that faces the point counts)
or the tracer's tuple of shadow-ray state, for which :mod:`raytrace.integrators.whitted`
registers its own implementation of :func:`visible` (a numba ``overload``).  The sum is
therefore written once and neither engine pays for the other's branch.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, types
from numba.extending import overload

from ..config import RAY_EPSILON
from .brdf import INV_PI, classic_highlight, phong_lobe
from .layout import (
    L_ATT,
    L_COSBEAM,
    L_COSCUT,
    L_CUT,
    L_DIR,
    L_I,
    L_INVTRANS,
    L_POS,
    L_TYPE,
    LT_DIRECTIONAL,
    LT_SPOT,
)


@njit(cache=True, forceinline=True, error_model="numpy")
def light_facing(lights, k, px, py, pz, nx, ny, nz, gx, gy, gz):
    """Light k as seen from p with unit shading normal n and geometric normal g (viewer's
    side): (lights p, lx, ly, lz, dist, E rgb, cos_i) with (lx, ly, lz) the unit direction
    to the light, dist its distance (inf for directional) and E the irradiance it sends
    at normal incidence: point ``I f(r)``, spot ``I falloff f(r)`` (Mitsuba 3's falloff),
    directional ``E``, with the light's attenuation ``f(r) = 1 / (a0 + a1 r + a2 r^2)``
    (``1 / r^2`` by default; 1 without falloff).  ``lights p`` is False when the light
    sends nothing or lies below either normal (then no shadow ray is needed, and the
    other values are meaningless).

    The two facing tests use the unnormalised direction (the same signs), so the branch
    on them does not wait for the square root and the division.
    """
    lt = lights[k, L_TYPE]
    er, eg, eb = lights[k, L_I], lights[k, L_I + 1], lights[k, L_I + 2]
    if lt == LT_DIRECTIONAL:
        lx, ly, lz = -lights[k, L_DIR], -lights[k, L_DIR + 1], -lights[k, L_DIR + 2]
        cos_i = nx * lx + ny * ly + nz * lz
        ok = (
            (er > 0.0 or eg > 0.0 or eb > 0.0) and cos_i > 0.0 and gx * lx + gy * ly + gz * lz > 0.0
        )
        return ok, lx, ly, lz, np.inf, er, eg, eb, cos_i
    wx, wy, wz = lights[k, L_POS] - px, lights[k, L_POS + 1] - py, lights[k, L_POS + 2] - pz
    nw = nx * wx + ny * wy + nz * wz
    if not (nw > 0.0 and gx * wx + gy * wy + gz * wz > 0.0):
        return False, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    dist = math.sqrt(wx * wx + wy * wy + wz * wz)
    inv = 1.0 / dist
    lx, ly, lz = wx * inv, wy * inv, wz * inv
    scale = 1.0 / (lights[k, L_ATT] + dist * (lights[k, L_ATT + 1] + dist * lights[k, L_ATT + 2]))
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


def visible(shadow, variant, ox, oy, oz, dx, dy, dz, tmax):
    """Whether the segment from o along unit d to distance tmax is unoccluded.

    A compile-time dispatch point (see the module docstring); only callable from numba.
    ``shadow`` None: always True.
    """
    raise NotImplementedError("raytrace.shading.lights.visible is only callable from numba")


@overload(visible, inline="always", prefer_literal=True)
def _visible_unshadowed(shadow, variant, ox, oy, oz, dx, dy, dz, tmax):
    if isinstance(shadow, (types.NoneType, types.Omitted)):

        def impl(shadow, variant, ox, oy, oz, dx, dy, dz, tmax):
            return True

        return impl
    return None


@njit(cache=True, forceinline=True, error_model="numpy")
def light_terms(lights, k, px, py, pz, nx, ny, nz, gx, gy, gz, wox, woy, woz, shin, has_spec,
                classic):  # fmt: skip
    """Light k's share of :func:`direct_light` at p, were it visible: (faces, lx, ly, lz,
    dist, D rgb, S rgb), (lx, ly, lz) and dist as :func:`light_facing` gives them; faces
    False (and the rest zeros) when no shadow ray is needed."""
    ok, lx, ly, lz, dist, er, eg, eb, cos_i = light_facing(lights, k, px, py, pz, nx, ny, nz,
                                                           gx, gy, gz)  # fmt: skip
    if not ok:
        return False, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    sr = sg = sb = 0.0
    if has_spec:
        if classic:
            fs = classic_highlight(cos_i, nx, ny, nz, lx, ly, lz, wox, woy, woz, shin)
        else:
            fs = phong_lobe(cos_i, nx, ny, nz, lx, ly, lz, wox, woy, woz, shin) * cos_i
        sr, sg, sb = fs * er, fs * eg, fs * eb
    return (True, lx, ly, lz, dist, INV_PI * er * cos_i, INV_PI * eg * cos_i,
            INV_PI * eb * cos_i, sr, sg, sb)  # fmt: skip


@njit(cache=True, forceinline=True, error_model="numpy")
def shadow_ray(px, py, pz, gx, gy, gz, dist, unit):
    """The shadow ray from p (offset along the geometric normal g, :func:`ray_offset`
    with the scene's ``unit``) towards a light at distance ``dist`` (inf: directional):
    (origin xyz, tmax), stopping short of the light."""
    eps = ray_offset(px, py, pz, unit)
    tmax = dist - 2.0 * eps if dist < np.inf else np.inf
    return px + eps * gx, py + eps * gy, pz + eps * gz, tmax


@njit(cache=True, forceinline=True, error_model="numpy")
def direct_light(lights, variant, shadow, px, py, pz, nx, ny, nz, gx, gy, gz, wox, woy, woz, shin,
                 has_spec, classic, unit):  # fmt: skip
    """Direct light at point p with unit shading normal n and geometric normal g (both on
    the viewer's side), seen from unit direction wo, over all lights
    ((n_light, LIGHT_WORDS) float64, :mod:`raytrace.shading.layout`).

    Returns (D rgb, S rgb, shadow rays) such that the reflected radiance is
    ``k_d D + k_s S``: ``D = sum E cos(theta_i) / pi`` and
    ``S = sum (n + 2) / (2 pi) max(0, R . wo)^n E cos(theta_i)`` (``classic``:
    ``S = sum max(0, R . wo)^n E / pi``, Phong's own highlight) over the lights that face
    the point and are :func:`visible` (``shadow`` None: all that face it; otherwise one
    shadow ray each, :func:`shadow_ray`, offset by the scene's ``unit``).  ``variant``:
    the tracer's kernel-variant mask, handed to :func:`visible`.  Each light's terms are
    :func:`light_terms`.
    """
    dr = dg = db = sr = sg = sb = 0.0
    nsh = 0
    for k in range(lights.shape[0]):
        ok, lx, ly, lz, dist, ldr, ldg, ldb, lsr, lsg, lsb = light_terms(
            lights, k, px, py, pz, nx, ny, nz, gx, gy, gz, wox, woy, woz, shin, has_spec, classic
        )
        if not ok:
            continue
        nsh += 1
        sox, soy, soz, tmax = shadow_ray(px, py, pz, gx, gy, gz, dist, unit)
        if not visible(shadow, variant, sox, soy, soz, lx, ly, lz, tmax):
            continue
        dr += ldr
        dg += ldg
        db += ldb
        sr += lsr
        sg += lsg
        sb += lsb
    return dr, dg, db, sr, sg, sb, nsh


@njit(cache=True, forceinline=True, error_model="numpy")
def ray_offset(px, py, pz, unit):
    """The ray-origin offset at p: ``RAY_EPSILON (unit + max |p_i|)``, ``unit`` the
    scene's :func:`raytrace.config.offset_unit` (see config)."""
    return RAY_EPSILON * (unit + max(abs(px), abs(py), abs(pz)))
