"""The illumination model's local pieces, as small inlined numba kernels over scalars.

``f(wi, wo) = k_d / pi + k_s (n + 2) / (2 pi) max(0, R(wi) . wo)^n`` (Lambert plus the
energy-normalised Phong lobe, ``R(wi) = 2 (N . wi) N - wi``; or Phong's classic highlight);
mirror and refraction
weights split by the exact unpolarised dielectric Fresnel reflectance; Snell refraction.
See README.md, "Illumination model".  All directions are unit vectors given as scalars.
"""

from __future__ import annotations

import math

from numba import njit

INV_PI = 1.0 / math.pi


@njit(cache=True, forceinline=True, error_model="numpy")
def phong_lobe(cos_i, nx, ny, nz, lx, ly, lz, wox, woy, woz, shin):
    """The normalised Phong lobe (n + 2) / (2 pi) max(0, R . wo)^n, R = 2 (N.L) N - L.

    cos_i = N . L; (nx, ny, nz) the unit shading normal N, (lx, ly, lz) the unit direction
    L to the light, (wox, woy, woz) the unit direction to the viewer, shin the exponent n.
    """
    rdot = (
        (2.0 * cos_i * nx - lx) * wox
        + (2.0 * cos_i * ny - ly) * woy
        + (2.0 * cos_i * nz - lz) * woz
    )
    if rdot > 0.0:
        return (shin + 2.0) * (0.5 * INV_PI) * rdot**shin
    return 0.0


@njit(cache=True, forceinline=True, error_model="numpy")
def classic_highlight(cos_i, nx, ny, nz, lx, ly, lz, wox, woy, woz, shin):
    """Phong's own highlight ``max(0, R . wo)^n / pi`` (arguments as :func:`phong_lobe`):
    times ``k_s E`` it is the specular term of a ``phong = "classic"`` material, which is
    not multiplied by ``cos(theta_i)`` (Foley et al., eq. 16.14, with ``I_p = E / pi``)."""
    rdot = (
        (2.0 * cos_i * nx - lx) * wox
        + (2.0 * cos_i * ny - ly) * woy
        + (2.0 * cos_i * nz - lz) * woz
    )
    if rdot > 0.0:
        return INV_PI * rdot**shin
    return 0.0


@njit(cache=True, forceinline=True, error_model="numpy")
def fresnel_dielectric(cos_i, eta):
    """Unpolarised Fresnel reflectance of a smooth dielectric interface.

    cos_i : cosine of the incident angle, in (0, 1].  eta : n_t / n_i.
    Returns (F, cos_t); cos_t = 0 and F = 1 under total internal reflection.
    """
    return fresnel(cos_i, eta, 1.0 / eta)


@njit(cache=True, forceinline=True, error_model="numpy")
def fresnel(cos_i, eta, inv_eta):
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


@njit(cache=True, forceinline=True, error_model="numpy")
def refract_direction(dx, dy, dz, nx, ny, nz, cos_i, cos_t, eta):
    """Snell refraction of unit direction d at unit normal n (n on the incident side,
    cos_i = -d.n > 0), with eta = n_t / n_i and cos_t from :func:`fresnel_dielectric`:
    ``t = d / eta + (cos_i / eta - cos_t) n`` (unit length)."""
    return refract(dx, dy, dz, nx, ny, nz, cos_i, cos_t, 1.0 / eta)


@njit(cache=True, forceinline=True, error_model="numpy")
def refract(dx, dy, dz, nx, ny, nz, cos_i, cos_t, inv_eta):
    """:func:`refract_direction` given ``inv_eta = 1 / eta``."""
    k = cos_i * inv_eta - cos_t
    return dx * inv_eta + k * nx, dy * inv_eta + k * ny, dz * inv_eta + k * nz
