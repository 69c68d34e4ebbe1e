"""``raytrace_whitted``: a Mitsuba 3 ``SamplingIntegrator`` computing our Whitted model.

Per camera ray, as :mod:`raytrace.integrators.whitted` does:

* escaping rays return ``background``;
* at a hit seen from a valid side (front of the shading normal, or any side of a
  twosided / dielectric material; otherwise black): ambient ``k_a * I_a``;
* per emitter, Mitsuba's own ``emitter.sample_direction`` (point ``I / r^2``, spot with
  Mitsuba's falloff, directional irradiance; a light's own attenuation ``1 / (a0 + a1 r +
  a2 r^2)`` replaces the ``1 / r^2``), a shadow ray (``scene.ray_test``), kept when
  the light is above the shading *and* the (viewer-facing) geometric normal, times
  ``bsdf.eval`` (our Lambert + Phong lobes, with the cosine);
* continuation only through the BSDF's delta lobes, with our weights, up to
  ``max_depth`` bounces; a branch whose tree weight falls below
  ``raytrace.config.WEIGHT_CUTOFF`` is dropped, as ours are.

``scalar_rgb``: plain Python control flow, walking both delta lobes (the whole tree,
deterministically per camera ray).  JIT variants (``llvm_ad_rgb``): a vectorised
estimator that follows one lobe, chosen in proportion to its weight (unbiased for the
same tree).  Only the pixel position is random in scalar mode: the box-filtered pixel
integral is the same one our stratified sampler estimates.

Gouraud meshes (their shape ids in the ``gouraud`` property, comma separated, as the
converter sets it) are rendered by the scalar path only, exactly as our tracer does: at a
hit, the direct light is evaluated at the triangle's three vertices (``mesh.face_indices``,
``vertex_position``, ``vertex_normal`` times the hit's side sign; the light kept when above
that normal and the viewer-facing geometric normal), each with Mitsuba's emitter sampling
from an interaction at the vertex and a shadow ray from the vertex offset along the face
normal, each vertex seen from where it is (its own direction to the ray's origin: the
eye of a perspective camera or the hit a secondary ray left; along the rays of a parallel
camera, the ``parallel_camera`` property); the diffuse part ``D`` and
the Phong part ``S`` are interpolated by the barycentrics of the hit and the radiance is
``k_d(hit) D + k_s S``.  Ambient and the delta lobes are evaluated at the hit as usual.
The vectorised path refuses Gouraud shapes (the reference chooses ``scalar_rgb``).

Rays leave a surface as Mitsuba's ``spawn_ray`` / ``spawn_ray_to`` make them, offset by
``(u + max |p_i|) RayEpsilon`` along the normal, with the ``offset_unit`` property for
Mitsuba's 1 (:func:`_spawn`): the tracer's ``u`` (:func:`raytrace.config.offset_unit`),
so that a scene smaller than a unit is a valid reference too (with Mitsuba's 1 a scene
1e-6 units across moved its pixels by up to 0.1); where ``u`` is 1 the rays are
Mitsuba's own.
"""

from __future__ import annotations

import math

import drjit as dr
import mitsuba as mi
import numpy as np

from ... import config
from .bsdf import WhittedBSDF
from .names import BSDF_NAME, INTEGRATOR_NAME

NAME = INTEGRATOR_NAME
_registered: set[str] = set()


def _vec3(props, key):
    v = props.get(key) if (key in props) else (0.0, 0.0, 0.0)
    return (float(v[0]), float(v[1]), float(v[2]))


class WhittedIntegrator:
    """The methods of the integrator, joined to each variant's ``mi.SamplingIntegrator``
    by :func:`register` (see :class:`raytrace.validation.reference.bsdf.WhittedBSDF`)."""

    def __init__(self, props):
        mi.SamplingIntegrator.__init__(self, props)
        self.max_depth = int(props.get("max_depth", 5))
        self.background = _vec3(props, "background")
        self.ambient = _vec3(props, "ambient")
        self.cutoff = float(props.get("weight_cutoff", config.WEIGHT_CUTOFF))
        self.scalar = not dr.is_jit_v(mi.Float)
        g = str(props.get("gouraud", "")) if ("gouraud" in props) else ""
        self.gouraud = frozenset(x for x in g.split(",") if x)
        self.parallel_camera = bool(props.get("parallel_camera", False))
        self.unit = float(props.get("offset_unit", 1.0))
        at = str(props.get("attenuation", "")) if ("attenuation" in props) else ""
        #: emitter id -> (a0, a1, a2) of the point / spot emitters whose attenuation is not
        #: 1 / r^2: Mitsuba's emitters divide by r^2, which these replace by
        #: 1 / (a0 + a1 r + a2 r^2)
        self.attenuation = {
            x.split(":")[0]: tuple(float(a) for a in x.split(":")[1:]) for x in at.split(",") if x
        }
        if self.gouraud and not self.scalar:
            raise RuntimeError(
                f"{NAME}: Gouraud shapes ({', '.join(sorted(self.gouraud))}) are "
                f"only rendered by the scalar_rgb variant, not {mi.variant()}"
            )

    def _attenuate(self, em, ds, e):
        """Mitsuba's emitted value ``e`` (``I / r^2`` for point and spot emitters) with
        the light's own attenuation instead: ``I / (a0 + a1 r + a2 r^2)``."""
        a = self.attenuation.get(em.id())
        if a is None:
            return e
        r = ds.dist
        return e * (r * r) / (a[0] + r * (a[1] + r * a[2]))

    # ---------------------------------------------------------------- scalar_rgb
    def _direct_scalar(self, scene, si, bsdf, ray_d):
        ctx = mi.BSDFContext()
        ng = si.n if dr.dot(si.n, ray_d) < 0 else -si.n
        out = mi.Color3f(0.0)
        for em in scene.emitters():
            ds, e = em.sample_direction(si, mi.Point2f(0.5, 0.5), True)
            e = self._attenuate(em, ds, e)
            if max(e[0], e[1], e[2]) <= 0.0 or dr.dot(ng, ds.d) <= 0.0:
                continue
            wo = si.to_local(ds.d)
            f = bsdf.eval(ctx, si, wo, True)
            if max(f[0], f[1], f[2]) <= 0.0:
                continue
            if scene.ray_test(_spawn_to(si, ds.p, self.unit), True):
                continue
            out += f * e
        return out

    def _gouraud_scalar(self, scene, si, bsdf, ray, depth):
        """Direct light at a Gouraud hit: the model at the triangle's vertices, interpolated
        (see the module docstring and the tracer's Gouraud shading in
        ``raytrace.integrators.whitted``)."""
        mesh = si.shape
        idx = mesh.face_indices(si.prim_index)
        P = [mesh.vertex_position(idx[c]) for c in range(3)]
        N = [mesh.vertex_normal(idx[c]) for c in range(3)]
        # barycentrics of the hit point (float64, from the stored float32 positions)
        p0, p1, p2 = (np.array([q[0], q[1], q[2]], np.float64) for q in P)
        hp = np.array([si.p[0], si.p[1], si.p[2]], np.float64)
        e1, e2, ep = p1 - p0, p2 - p0, hp - p0
        d11, d12, d22 = e1 @ e1, e1 @ e2, e2 @ e2
        d1p, d2p = e1 @ ep, e2 @ ep
        den = d11 * d22 - d12 * d12
        bu = (d22 * d1p - d12 * d2p) / den
        bv = (d11 * d2p - d12 * d1p) / den
        wts = (1.0 - bu - bv, bu, bv)
        # the hit's side of the shading normal, and the geometric normal towards the ray
        nsgn = 1.0 if mi.Frame3f.cos_theta(si.wi) > 0.0 else -1.0
        ray_d = ray.d
        rd = np.array([ray_d[0], ray_d[1], ray_d[2]], np.float64)
        # each vertex sees the viewer from where it is (Gouraud: one intensity per vertex):
        # along the rays of a parallel camera, else towards the ray's origin (the eye, or
        # the hit a secondary ray left)
        from_point = not (depth == 0 and self.parallel_camera)
        eye = np.array([ray.o[0], ray.o[1], ray.o[2]], np.float64)
        ng = np.array([si.n[0], si.n[1], si.n[2]], np.float64)
        if ng @ rd > 0.0:
            ng = -ng
        n_exp = bsdf.n
        spec_norm = (n_exp + 2.0) / (2.0 * math.pi)
        D = np.zeros(3)
        S = np.zeros(3)
        emitters = scene.emitters()
        for c in range(3):
            pv = np.array([P[c][0], P[c][1], P[c][2]], np.float64)
            nv = nsgn * np.array([N[c][0], N[c][1], N[c][2]], np.float64)
            wo = -rd
            if from_point and np.linalg.norm(eye - pv) > 0.0:
                wo = (eye - pv) / np.linalg.norm(eye - pv)
            eps = config.RAY_EPSILON * (self.unit + float(np.max(np.abs(pv))))
            so = pv + eps * ng
            it = mi.Interaction3f()
            it.p = P[c]
            for em in emitters:
                ds, e = em.sample_direction(it, mi.Point2f(0.5, 0.5), True)
                e = self._attenuate(em, ds, e)
                E = np.array([e[0], e[1], e[2]], np.float64)
                if E.max() <= 0.0:
                    continue
                l = np.array([ds.d[0], ds.d[1], ds.d[2]], np.float64)
                l /= np.linalg.norm(l)
                cos_i = float(nv @ l)
                if cos_i <= 0.0 or ng @ l <= 0.0:
                    continue
                r = mi.Ray3f(mi.Point3f(*so), mi.Vector3f(*l))
                if math.isfinite(ds.dist) and ds.dist < 1e30:
                    r.maxt = float(ds.dist) - 2.0 * eps
                if scene.ray_test(r, True):
                    continue
                w = wts[c] * cos_i
                D += (w / math.pi) * E
                rdot = float((2.0 * cos_i * nv - l) @ wo)
                if rdot > 0.0 and bsdf.classic:  # no cosine on the classic highlight
                    S += (wts[c] * rdot**n_exp / math.pi) * E
                elif rdot > 0.0:
                    S += (w * spec_norm * rdot**n_exp) * E
        kd = bsdf.eval_kd(si, True)
        ks = bsdf.ks
        return mi.Color3f(*(float(kd[i]) * D[i] + float(ks[i]) * S[i] for i in range(3)))

    def _trace_scalar(self, scene, ray, depth, weight):
        si = scene.ray_intersect(ray, True)
        if not si.is_valid():
            return mi.Color3f(self.background)
        bsdf = si.bsdf()
        if not getattr(bsdf, "is_raytrace_whitted", False):
            return mi.Color3f(0.0)
        if mi.Frame3f.cos_theta(si.wi) <= 0.0 and not bsdf.backside:
            return mi.Color3f(0.0)
        L = bsdf.eval_attribute_3("ambient", si, True) * mi.Color3f(self.ambient)
        if self.gouraud and si.shape.id() in self.gouraud:
            L += self._gouraud_scalar(scene, si, bsdf, ray, depth)
        else:
            L += self._direct_scalar(scene, si, bsdf, ray.d)
        if depth >= self.max_depth or not (bsdf.has_kr or bsdf.has_kt):
            return L
        ctx = mi.BSDFContext()
        for comp in (0, 1):
            ctx.component = comp
            bs, w = bsdf.sample(ctx, si, 0.5, mi.Point2f(0.5, 0.5), True)
            if bs.pdf <= 0.0:
                continue
            cw = weight * w
            if max(cw[0], cw[1], cw[2]) < self.cutoff:
                continue
            child = _spawn(si, si.to_world(bs.wo), self.unit)
            L += w * self._trace_scalar(scene, child, depth + 1, cw)
        return L

    # ---------------------------------------------------------------- JIT variants
    def _sample_vector(self, scene, sampler, ray, active):
        L = mi.Spectrum(0.0)
        beta = mi.Spectrum(1.0)  # estimator throughput (weight / selection pdf)
        tree = mi.Spectrum(1.0)  # the tree's own weight, for the pruning rule
        active = mi.Bool(active)
        ray = mi.Ray3f(ray)
        ctx = mi.BSDFContext()
        bg = mi.Spectrum(self.background)
        amb = mi.Spectrum(self.ambient)
        emitters = scene.emitters()
        for depth in range(self.max_depth + 1):
            si = scene.ray_intersect(ray, active)
            hit = active & si.is_valid()
            L += dr.select(active & ~hit, beta * bg, 0.0)
            bsdf = si.bsdf(ray)
            back_ok = bsdf.eval_attribute_1("backside", si, hit) > 0.5
            ok = hit & ((mi.Frame3f.cos_theta(si.wi) > 0) | back_ok)
            L += dr.select(ok, beta * bsdf.eval_attribute_3("ambient", si, ok) * amb, 0.0)
            ng = dr.select(dr.dot(si.n, ray.d) < 0, si.n, -si.n)
            for em in emitters:
                ds, e = em.sample_direction(si, mi.Point2f(0.5, 0.5), ok)
                e = self._attenuate(em, ds, e)
                m = ok & (dr.max(e) > 0) & (dr.dot(ng, ds.d) > 0)
                f = bsdf.eval(ctx, si, si.to_local(ds.d), m)
                m &= dr.max(f) > 0
                m &= ~scene.ray_test(_spawn_to(si, ds.p, self.unit), m)
                L += dr.select(m, beta * f * e, 0.0)
            if depth == self.max_depth:
                break
            bs, w = bsdf.sample(ctx, si, sampler.next_1d(ok), sampler.next_2d(ok), ok)
            tree = tree * w * bs.pdf
            active = ok & (bs.pdf > 0) & (dr.max(tree) >= self.cutoff)
            beta = beta * w
            ray = _spawn(si, si.to_world(bs.wo), self.unit)
            if not dr.any(active):
                break
        return L

    def sample(self, scene, sampler, ray, medium=None, active=True):
        if self.scalar:
            r = mi.Ray3f(ray.o, dr.normalize(ray.d))
            L = self._trace_scalar(scene, r, 0, mi.Color3f(1.0))
            return L, True, []
        L = self._sample_vector(scene, sampler, mi.Ray3f(ray.o, dr.normalize(ray.d)), active)
        return L, mi.Bool(active), []

    def aov_names(self):
        return []

    def to_string(self):
        return f"WhittedIntegrator[max_depth={self.max_depth}]"


def _offset_p(si, d, unit):
    """Mitsuba's ``SurfaceInteraction.offset_p`` with ``unit`` for its 1: the hit point
    moved ``(unit + max |p_i|) RayEpsilon`` along the normal, to the side of ``d``."""
    mag = (unit + dr.max(dr.abs(si.p))) * mi.math.RayEpsilon
    mag = dr.detach(dr.mulsign(mag, dr.dot(si.n, d)))
    return dr.fma(mag, dr.detach(si.n), si.p)


def _spawn(si, d, unit):
    """Mitsuba's ``si.spawn_ray(d)``, offset by :func:`_offset_p`."""
    return mi.Ray3f(_offset_p(si, d, unit), d, si.time, si.wavelengths)  # maxt: the largest


def _spawn_to(si, t, unit):
    """Mitsuba's ``si.spawn_ray_to(t)`` (a segment stopping ShadowEpsilon short of
    ``t``), offset by :func:`_offset_p`."""
    o = _offset_p(si, t - si.p, unit)
    d = t - o
    dist = dr.norm(d)
    return mi.Ray3f(o, d / dist, dist * (1.0 - mi.math.ShadowEpsilon), si.time, si.wavelengths)


def _of_variant(methods: type, base) -> type:
    """A class of ``base`` (the current variant's Mitsuba class) with the methods and
    attributes of ``methods`` (nanobind allows a class one base only)."""
    ns = {k: v for k, v in vars(methods).items() if k not in ("__dict__", "__weakref__")}
    return type(methods.__name__, (base,), ns)


def register():
    """Register the BSDF and the integrator for the current variant (idempotent): each
    of their method sets joined to this variant's Mitsuba base class."""
    v = mi.variant()
    if v in _registered:
        return
    bsdf = _of_variant(WhittedBSDF, mi.BSDF)
    integrator = _of_variant(WhittedIntegrator, mi.SamplingIntegrator)
    mi.register_bsdf(BSDF_NAME, lambda props: bsdf(props))
    mi.register_integrator(NAME, lambda props: integrator(props))
    _registered.add(v)
