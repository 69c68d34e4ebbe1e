"""``raytrace_whitted``: our material as a Mitsuba 3 BSDF plugin (Python, ``mi.BSDF``).

No built-in Mitsuba BSDF is the sum ``k_d / pi + k_s (n + 2) / (2 pi) max(0, R(wi).wo)^n``
plus a mirror lobe of weight ``k_r`` and a refraction lobe of weight ``k_t`` (with the
Fresnel split, the TIR rule and the ``(n_i / n_t)^2`` radiance scale of our tracer), so
this plugin implements exactly that, in Mitsuba's local shading frame (z = shading normal,
``si.wi`` towards the viewer):

* ``eval`` : the non-delta part (Lambert + normalised Phong) times ``cos(theta_o)``,
  zero below the surface; an opaque one-sided surface seen from behind is black.  With
  ``phong = "classic"`` the highlight is ``k_s max(0, R . wo)^n / pi``, not multiplied by
  the cosine (as :func:`raytrace.shading.brdf.classic_highlight`).
* ``sample`` : only the delta lobes.  ``ctx.component = 0`` gives the mirror lobe,
  ``1`` the refracted lobe, each with its full weight (pdf 1), which is how the scalar
  integrator walks the whole Whitted tree; ``ctx.component = -1`` picks one lobe with
  probability proportional to its mean weight (the vectorised integrator's estimator).
* ``eval_attribute_3("ambient")`` : ``k_a`` (the textured ``k_d`` unless given);
  ``eval_attribute_1("backside")`` : 1 where the back side is valid (twosided or dielectric).

Formulas mirror :mod:`raytrace.shading` (as the tracer uses them); the code is written
independently on
Dr.Jit types so it runs in ``scalar_rgb`` and in ``llvm_ad_rgb``.
"""

from __future__ import annotations

import math

import drjit as dr
import mitsuba as mi


def _c3(props, key):
    v = props.get(key)
    return mi.ScalarColor3f(v[0], v[1], v[2])


class WhittedBSDF:
    """Parameters: those of :func:`raytrace.shading.layout.material_params`, all given
    (the defaults are the scene model's, applied before conversion); ``diffuse`` an RGB
    or a texture, ``ambient`` absent when it follows ``diffuse``.

    The methods of the BSDF, joined to the ``mi.BSDF`` of each variant it is registered
    for (:func:`raytrace.validation.reference.integrator.register`): a class deriving
    from ``mi.BSDF`` at import took that one variant's, and a process that rendered
    references in two variants (``llvm_ad_rgb``, then ``scalar_rgb``) failed in the
    second."""

    is_raytrace_whitted = True  #: how the integrator tells it from Mitsuba's own BSDFs

    def __init__(self, props):
        mi.BSDF.__init__(self, props)
        kd = props.get("diffuse")
        self.kd_tex = kd if isinstance(kd, mi.Texture) else None
        self.kd = mi.ScalarColor3f(0.0) if self.kd_tex is not None else _c3(props, "diffuse")
        self.ks = _c3(props, "specular")
        self.n = float(props.get("shininess"))
        self.has_ka = "ambient" in props
        self.ka = _c3(props, "ambient") if self.has_ka else mi.ScalarColor3f(0.0)
        self.kr = _c3(props, "mirror")
        self.kt = _c3(props, "transmission")
        self.ior = float(props.get("ior"))
        self.fresnel = bool(props.get("fresnel"))
        self.twosided = bool(props.get("twosided"))
        self.dielectric = bool(props.get("dielectric"))
        self.backside = self.twosided or self.dielectric
        #: phong = "classic": k_s max(0, R . wo)^n / pi without the cosine
        self.classic = str(props.get("phong")) == "classic"
        self.has_kt = max(self.kt) > 0.0
        self.has_kr = max(self.kr) > 0.0
        side = mi.BSDFFlags.FrontSide | (
            mi.BSDFFlags.BackSide if self.backside else mi.BSDFFlags(0)
        )
        comps = [
            mi.BSDFFlags.DeltaReflection | side,
            mi.BSDFFlags.DeltaTransmission | side,
            mi.BSDFFlags.DiffuseReflection | mi.BSDFFlags.GlossyReflection | side,
        ]
        self.m_components = comps
        self.m_flags = comps[0] | comps[1] | comps[2]

    # ------------------------------------------------------------------ helpers
    def eval_kd(self, si, active=True):
        if self.kd_tex is not None:
            return self.kd_tex.eval(si, active)
        return mi.Color3f(self.kd)

    def _flip(self, si):
        """(cos_o, front, valid side): the side of the shading normal the viewer is on."""
        cos_o = mi.Frame3f.cos_theta(si.wi)
        front = cos_o > 0
        return cos_o, front, front | self.backside

    def eval(self, ctx, si, wo, active=True):
        cos_o, front, ok = self._flip(si)
        sgn = dr.select(front, 1.0, -1.0)
        wi = si.wi
        cos_i = wo.z * sgn
        kd = self.eval_kd(si, active)
        # R(wo) . wi with R the mirror about the (possibly flipped) normal
        rdot = -wo.x * wi.x - wo.y * wi.y + wo.z * wi.z
        spec = dr.select(rdot > 0, dr.power(dr.maximum(rdot, 1e-30), self.n), 0.0)
        if self.classic:  # Phong's own highlight carries no cos(theta_i)
            f = kd * (cos_i / math.pi) + mi.Color3f(self.ks) * (spec / math.pi)
        else:
            lobe = (self.n + 2.0) / (2.0 * math.pi) * spec
            f = (kd * (1.0 / math.pi) + mi.Color3f(self.ks) * lobe) * cos_i
        return dr.select(active & ok & (cos_i > 0), f, 0.0)

    def pdf(self, ctx, si, wo, active=True):
        return mi.Float(0.0)

    def eval_pdf(self, ctx, si, wo, active=True):
        return self.eval(ctx, si, wo, active), mi.Float(0.0)

    def lobes(self, si):
        """(reflect wo, refract wo, mirror weight, refraction weight, eta, refract ok, valid)."""
        cos_o, front, ok = self._flip(si)
        wi = si.wi
        cos_i = dr.abs(cos_o)
        sgn = dr.select(front, 1.0, -1.0)
        wr = mi.Vector3f(-wi.x, -wi.y, wi.z)
        kr, kt = mi.Color3f(self.kr), mi.Color3f(self.kt)
        if self.has_kt:
            eta = dr.select(front, self.ior, 1.0 / self.ior)
            sin2_t = (1.0 - cos_i * cos_i) / (eta * eta)
            tir = sin2_t >= 1.0
            cos_t = dr.sqrt(dr.maximum(1.0 - sin2_t, 0.0))
            rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t)
            rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t)
            F = dr.select(tir, 1.0, 0.5 * (rs * rs + rp * rp))
            inv_eta = 1.0 / eta
            refract = sin2_t < 1.0
            scale = dr.select(refract, inv_eta * inv_eta, 1.0)
            wt = mi.Vector3f(-wi.x * inv_eta, -wi.y * inv_eta, -sgn * cos_t)
        else:
            eta = mi.Float(1.0)
            F = mi.Float(1.0)
            refract = mi.Bool(False)
            scale = mi.Float(1.0)
            wt = mi.Vector3f(0.0, 0.0, 1.0)
        if self.fresnel:
            cr = kr * F
            ct = kt * ((1.0 - F) * scale)
        else:
            cr = dr.select(refract, kr, kr + kt)
            ct = kt * scale
        ct = dr.select(refract, ct, 0.0)
        return wr, wt, cr, ct, eta, refract, ok

    def sample(self, ctx, si, sample1, sample2, active=True):
        wr, wt, cr, ct, eta, refract, ok = self.lobes(si)
        mr = (cr[0] + cr[1] + cr[2]) / 3.0
        mt = (ct[0] + ct[1] + ct[2]) / 3.0
        comp = ctx.component
        if comp == 0:
            pick_r, p = mi.Bool(True), mi.Float(1.0)
        elif comp == 1:
            pick_r, p = mi.Bool(False), mi.Float(1.0)
        else:
            pr = dr.select(mr + mt > 0, mr / dr.maximum(mr + mt, 1e-30), 1.0)
            pick_r = sample1 < pr
            p = dr.select(pick_r, pr, 1.0 - pr)
        w = dr.select(pick_r, cr, ct)
        valid = active & ok & (p > 0) & (dr.max(w) > 0)
        bs = dr.zeros(mi.BSDFSample3f)
        bs.wo = dr.select(pick_r, wr, wt)
        bs.pdf = dr.select(valid, p, 0.0)
        bs.eta = dr.select(pick_r, 1.0, eta)
        bs.sampled_type = dr.select(
            pick_r,
            mi.UInt32(+mi.BSDFFlags.DeltaReflection),
            mi.UInt32(+mi.BSDFFlags.DeltaTransmission),
        )
        bs.sampled_component = dr.select(pick_r, mi.UInt32(0), mi.UInt32(1))
        weight = dr.select(valid, w / dr.maximum(p, 1e-30), 0.0)
        return bs, weight

    def eval_attribute_3(self, name, si, active=True):
        if name == "ambient":
            if self.has_ka:
                return mi.Color3f(self.ka)
            return self.eval_kd(si, active)
        return mi.Color3f(0.0)

    def eval_attribute_1(self, name, si, active=True):
        if name == "backside":
            return mi.Float(1.0 if self.backside else 0.0)
        return mi.Float(0.0)

    def has_attribute(self, name, active=True):
        return name in ("ambient", "backside")

    def traverse(self, callback):
        pass

    def parameters_changed(self, keys):
        pass

    def to_string(self):
        return (
            f"WhittedBSDF[ks={list(self.ks)}, n={self.n}, kr={list(self.kr)}, kt={list(self.kt)}, "
            f"ior={self.ior}, fresnel={self.fresnel}, twosided={self.twosided}]"
        )
