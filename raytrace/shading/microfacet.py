"""Microfacet lobes as ours: the Phong exponent of a width, and a rough dielectric
interface's directional reflectance, as Mitsuba 3 tabulates it.

:func:`phong_exponent` and :func:`microfacet_alpha` are the one correspondence between a
microfacet width alpha and our Phong exponent n, ``n = (1 / alpha^2 - 1) / 2`` (Walter et
al. 2007's Blinn-Phong exponent ``2 / alpha^2 - 2`` for a Beckmann width, a quarter of it
for Phong's, as for MTL), and its inverse: the Mitsuba export, the XML reader and the glTF
mapping use them, so an exported scene reads back as it was.

Mitsuba's ``roughplastic`` puts a diffuse base under a rough dielectric coat; it weights
the base by the coat's transmittance ``1 - R(mu)`` at the incident and the outgoing
angle, and divides it by ``1 - R_int``, the coat's reflectance of the base's diffuse
light from inside (Mitsuba's ``roughplastic.cpp``, ``MicrofacetDistribution::
eval_reflectance``).  :func:`rough_reflectance` gives the same integral,

    R(mu) = integral over the outgoing hemisphere of F(wi.h) D(h) G(wi, wo) / (4 mu) dwo,

for a Beckmann or GGX distribution of width alpha (Walter et al. 2007; Smith's G as the
product of the two directions' G1, Beckmann's G1 by Walter's rational fit, as Mitsuba's),
by quadrature over half vectors drawn from D(h) cos(theta_h) at midpoint quantiles.
Used at scene load time only (numpy, not a kernel).
"""

from __future__ import annotations

import math

import numpy as np


def phong_exponent(alpha: float) -> float:
    """Our Phong exponent n for a microfacet width ``alpha`` in (0, 1]."""
    return (1.0 / (alpha * alpha) - 1.0) / 2.0


def microfacet_alpha(n: float) -> float:
    """The microfacet width whose Phong exponent (:func:`phong_exponent`) is ``n`` >= 0."""
    return math.sqrt(1.0 / (2.0 * n + 1.0))


#: quantiles of the half vector's polar and azimuthal angle in the quadrature
N_THETA, N_PHI = 192, 96


def fresnel(c, eta):
    """(n,) unpolarised Fresnel reflectance at cosines ``c`` >= 0 of the relative
    index ``eta = n_t / n_i`` (1 under total internal reflection): the numpy form of
    :func:`raytrace.shading.brdf.fresnel_dielectric` (the kernels' scalar one), for the
    quadratures done at load time."""
    s2 = (1.0 - c * c) / (eta * eta)
    ct = np.sqrt(np.clip(1.0 - s2, 0.0, None))
    rs = (c - eta * ct) / (c + eta * ct)
    rp = (eta * c - ct) / (eta * c + ct)
    return np.where(s2 >= 1.0, 1.0, 0.5 * (rs * rs + rp * rp))


def _g1(cos_v, cos_vh, alpha, ggx):
    """Smith's G1 of directions with cosine ``cos_v`` to the normal and ``cos_vh`` to
    the half vector."""
    c = np.clip(cos_v, 1e-12, 1.0)
    tan2 = (1.0 - c * c) / (c * c)
    if ggx:
        g = 2.0 / (1.0 + np.sqrt(1.0 + alpha * alpha * tan2))
    else:
        a = 1.0 / (alpha * np.sqrt(np.maximum(tan2, 1e-300)))
        g = np.where(a < 1.6, (3.535 * a + 2.181 * a * a) / (1.0 + 2.276 * a + 2.577 * a * a), 1.0)
    return np.where((cos_vh * cos_v > 0) & (cos_v > 0), g, 0.0)


def rough_reflectance(mu, alpha: float, eta: float, distribution: str = "beckmann"):
    """(n,) directional reflectance R(mu) of a rough dielectric interface of relative
    index ``eta`` for incident cosines ``mu`` (n,) in (0, 1]: the share of light the
    interface reflects (see the module's docstring)."""
    ggx = distribution == "ggx"
    mu = np.atleast_1d(np.asarray(mu, np.float64))
    xi = (np.arange(N_THETA) + 0.5) / N_THETA
    # tan^2 theta_h at the quantiles of D(h) cos(theta_h) (Walter et al. 2007, eqs. 28, 35)
    tan2 = alpha * alpha * xi / (1.0 - xi) if ggx else -alpha * alpha * np.log1p(-xi)
    ch = 1.0 / np.sqrt(1.0 + tan2)
    sh = np.sqrt(1.0 - ch * ch)
    phi = (np.arange(N_PHI) + 0.5) / N_PHI * 2.0 * np.pi
    hx = (sh[:, None] * np.cos(phi)[None, :]).ravel()
    hz = np.repeat(ch, N_PHI)
    out = np.empty(mu.shape)
    for k, m in enumerate(np.clip(mu, 1e-6, 1.0)):
        wx, wz = np.sqrt(1.0 - m * m), m  # wi in the x-z plane
        c_ih = wx * hx + wz * hz
        oz = 2.0 * c_ih * hz - wz  # wo = reflect(wi, h): its cosine to the normal
        g = _g1(m, c_ih, alpha, ggx) * _g1(oz, c_ih, alpha, ggx)
        # R = E_h[F G |wi.h| / (mu cos theta_h)] for h ~ D(h) cos(theta_h), wo above
        f = fresnel(np.abs(c_ih), eta)
        out[k] = np.mean(np.where(oz > 0, f * g * np.abs(c_ih) / (m * hz), 0.0))
    return out


def internal_reflectance(alpha: float, eta: float, distribution: str = "beckmann") -> float:
    """The coat's reflectance of diffuse light from inside, ``2 mean(R(mu; 1 / eta) mu)``
    over 64 cosines from 0 to 1, as Mitsuba's ``roughplastic`` computes it."""
    mu = np.maximum(1e-6, np.arange(64) / 63.0)
    return float(2.0 * np.mean(rough_reflectance(mu, alpha, 1.0 / eta, distribution) * mu))
