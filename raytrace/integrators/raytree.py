"""The ray tree of one pixel, node by node: what ``raytrace explain SCENE --pixel X Y`` shows.

:func:`ray_tree` follows the ray through the centre of pixel (x, y) as the Whitted kernel
(:func:`raytrace.integrators.whitted._trace_sample`) does, with the kernel's own compiled
pieces -- Embree's closest hit and shadow test, the hit's surface, the light as seen from
the point, the BRDF lobes, Fresnel and Snell -- called one at a time from Python, and
keeps what the kernel sums away: every node's kind, depth, hit object and material,
distance, tree weight, ambient and direct light and the contribution they make, each
shadow ray's result, and why a branch stopped (a miss, the depth limit, the weight
cutoff, total internal reflection, the back of a one-sided surface).  The sum of the
contributions is the pixel's radiance at 1 sample per pixel without jitter
(tests/test_raytree.py checks every pixel of several scenes against the kernel).

:func:`format_tree` prints it; :func:`draw_tree` and :func:`draw_side` draw it
(matplotlib; SVG or PNG by the file's suffix): the tree, and the rays in the scene seen
from the side (the camera's right, looking left: its forward direction across, its up
direction up).
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass, field

import numpy as np

from .. import camera as cam_mod
from .. import config
from ..accel.embree import INVALID_GEOMETRY_ID, packet_buffer, ray_buffer
from ..errors import UserError
from ..figures import pyplot, save
from ..geometry import KIND_MESH, KIND_SPHERE
from ..shading.brdf import INV_PI, classic_highlight, fresnel, phong_lobe, refract
from ..shading.layout import (
    LT_DIRECTIONAL,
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
    OF_GOURAUD,
)
from ..shading.lights import light_facing, ray_offset
from ..shading.texture import surface_uv, texture_kd
from . import whitted as W

KINDS = ("camera", "reflection", "refraction")


@dataclass
class ShadowRay:
    """One light as seen from a hit: ``result`` is ``visible``, ``blocked`` or
    ``not traced`` (the light lies below the surface or sends nothing there)."""

    light: int
    result: str
    irradiance: tuple = (0.0, 0.0, 0.0)  #: E the light sends at normal incidence (rgb)
    target: tuple | None = None  #: the light's position, or None (directional)
    direction: tuple = (0.0, 0.0, 0.0)  #: unit direction from the point to the light


@dataclass
class Node:
    """One ray of the tree.  Colours are rgb tuples; ``weight`` is the product of the
    mirror and transmission weights down to this ray; ``contribution`` = weight x
    (ambient + direct) at its hit; ``radiance`` the whole subtree's contribution."""

    kind: str  #: camera, reflection, refraction
    depth: int
    origin: tuple
    direction: tuple
    weight: tuple
    hit: bool = False
    object: int = -1
    object_name: str = ""
    material: str = ""
    distance: float = math.inf
    point: tuple | None = None
    normal: tuple | None = None  #: unit shading normal, towards the incoming ray's side
    side: str = ""  #: front, back (two-sided or dielectric), back of a one-sided surface
    ambient: tuple = (0.0, 0.0, 0.0)
    direct: tuple = (0.0, 0.0, 0.0)
    contribution: tuple = (0.0, 0.0, 0.0)
    radiance: tuple = (0.0, 0.0, 0.0)
    gouraud: bool = False
    #: with Gouraud shading: the shadow rays traced from the triangle's vertices (they are
    #: not in ``shadows``, which lists the hit's own)
    gouraud_shadows: int = 0
    shadows: list = field(default_factory=list)
    #: (geomID, primID) of the primitive this ray leaves outwards and skips (the kernel's
    #: mirror ray off a large exact sphere or cone); INVALID_GEOMETRY_ID: none
    own: tuple = (INVALID_GEOMETRY_ID, 0)
    notes: list = field(default_factory=list)  #: what happened at the hit (TIR, ...)
    stop: str = ""  #: why no children: miss, depth limit, no mirror or transmission, ...
    pruned: bool = False  #: not traced: its weight fell below the cutoff
    children: list = field(default_factory=list)

    def walk(self):
        yield self
        for c in self.children:
            yield from c.walk()


def _rgb(a, b, c):
    return (float(a), float(b), float(c))


class _Tracer:
    """The prepared scene's arrays and one Embree ray buffer."""

    def __init__(self, prepared):
        self.prep = prepared
        self.scene = prepared.scene
        geo = prepared.geo_args()
        (self.kind, self.face0, self.uvmode, self.omat, self.oflags, self.verts, self.vnormals,
         self.uvs, self.faces, self.fnormals, self.spheres, self.texels) = geo  # fmt: skip
        self.mats, self.lights = prepared.mats, prepared.lights
        self.handle = prepared.embree.handle
        self.f, self.u = ray_buffer()  # (gouraud_light's single shadow rays)
        self.pf, self.pu, self.pvalid, self.pargs = packet_buffer(True)
        self.has_cull = prepared.has_cull
        self.defer = W.defers(prepared.lights.shape[0], prepared.has_cull)
        self.gouraud = prepared.has_gouraud
        rs = self.scene.render
        self.max_depth = rs.max_depth
        self.bg = rs.background
        self.amb = rs.ambient
        self.unit = prepared.unit  # the ray-offset unit (raytrace.config.offset_unit)
        self.parallel = self.scene.camera.type != "perspective"

    def closest(self, o, d, own=(INVALID_GEOMETRY_ID, 0)):
        """The kernel's closest hit; ``own`` (geomID, primID): the primitive a mirror ray
        leaves outwards, whose hits are skipped (INVALID_GEOMETRY_ID: none)."""
        g, t, prim, bu, bv = W.closest_hit(self.handle, self.pf, self.pu, self.pvalid,
                                           self.pargs, *o, *d, self.has_cull, self.kind,
                                           self.face0, self.oflags, self.fnormals,
                                           self.spheres, int(own[0]), int(own[1]))  # fmt: skip
        return int(g), float(t), int(prim), float(bu), float(bv)

    def blocked(self, o, d, tmax, own=(INVALID_GEOMETRY_ID, 0)):
        """The kernel's shadow test; ``own`` (geomID, primID): the primitive the ray leaves,
        whose hits are skipped (INVALID_GEOMETRY_ID: none)."""
        return bool(W.shadow_blocked(self.handle, self.pf, self.pu, self.pvalid, self.pargs,
                                     *o, *d, tmax, self.defer, self.has_cull, self.kind,
                                     self.face0, self.oflags, self.fnormals, self.spheres,
                                     np.uint32(own[0]), np.uint32(own[1])))  # fmt: skip


def _direct(tr, node, p, n, g, wo, shin, has_spec, classic, hit):
    """The kernel's direct_light, light by light: (D rgb, S rgb) and the shadow rays;
    ``hit`` (geomID, primID) the primitive they leave; their offset unit, and whether
    they skip its hits, are :func:`raytrace.integrators.whitted.shadow_unit`'s."""
    unit, skip_own = W.shadow_unit(np.uint32(hit[0]), np.uint32(hit[1]), tr.kind, tr.face0,
                                   tr.spheres, tr.unit, *p, *g)  # fmt: skip
    eps = ray_offset(*p, unit)
    so = (p[0] + eps * g[0], p[1] + eps * g[1], p[2] + eps * g[2])
    own = (hit[0] if skip_own else INVALID_GEOMETRY_ID, hit[1])
    D = [0.0, 0.0, 0.0]
    S = [0.0, 0.0, 0.0]
    for k in range(tr.lights.shape[0]):
        ok, lx, ly, lz, dist, er, eg, eb, cos_i = light_facing(tr.lights, k, *p, *n, *g)
        directional = tr.lights[k, 0] == LT_DIRECTIONAL
        target = None if directional else tuple(float(x) for x in tr.lights[k, 1:4])
        if not ok:
            node.shadows.append(ShadowRay(k, "not traced", target=target))
            continue
        tmax = dist - 2.0 * eps if dist < np.inf else np.inf
        E = _rgb(er, eg, eb)
        sr = ShadowRay(k, "visible", E, target, _rgb(lx, ly, lz))
        node.shadows.append(sr)
        if tr.blocked(so, (lx, ly, lz), tmax, own):
            sr.result = "blocked"
            continue
        for c in range(3):
            D[c] += INV_PI * E[c] * cos_i
        if has_spec:
            if classic:
                fs = classic_highlight(cos_i, *n, lx, ly, lz, *wo, shin)
            else:
                fs = phong_lobe(cos_i, *n, lx, ly, lz, *wo, shin) * cos_i
            for c in range(3):
                S[c] += fs * E[c]
    return D, S


def _shade(tr, node):  # noqa: C901 - one hit, as the kernel's loop body
    """Trace ``node``'s ray and fill it in; returns its children (to be traced)."""
    sc = tr.scene
    o, d = node.origin, node.direction
    dx, dy, dz = d
    g, t, prim, bu, bv = tr.closest(o, d, node.own)
    if g == INVALID_GEOMETRY_ID:
        node.stop = "miss: the background"
        node.contribution = tuple(w * b for w, b in zip(node.weight, tr.bg))
        return []
    node.hit, node.object, node.distance = True, g, t
    obj = sc.objects[g]
    node.object_name = obj.name or f"objects[{g}]"
    node.material = obj.material
    px, py, pz, gx, gy, gz, nx, ny, nz = W.surface_point(g, prim, bu, bv, *o, *d, t, tr.kind,
                                                         tr.face0, tr.oflags, tr.verts,
                                                         tr.vnormals, tr.faces, tr.fnormals,
                                                         tr.spheres, tr.unit)  # fmt: skip
    node.point = _rgb(px, py, pz)
    if tr.kind[g] != KIND_MESH:  # the distance to the point on the exact surface, as the kernel's Z
        node.distance = float((px - o[0]) * dx + (py - o[1]) * dy + (pz - o[2]) * dz)
    m = int(tr.omat[g])
    mats = tr.mats
    mflags = int(mats[m, M_FLAGS])
    dielectric = (mflags & MF_DIELECTRIC) != 0
    if mflags & MF_TEXTURE:
        uu, vv = surface_uv(g, prim, bu, bv, nx, ny, nz, tr.face0, tr.uvmode, tr.uvs, tr.faces,
                            tr.spheres)  # fmt: skip
        kd = texture_kd(mats, tr.texels, m, mflags, uu, vv)
    else:
        kd = (mats[m, M_KD], mats[m, M_KD + 1], mats[m, M_KD + 2])
    if dx * gx + dy * gy + dz * gz > 0.0:
        gx, gy, gz = -gx, -gy, -gz
    cos_o = -(dx * nx + dy * ny + dz * nz)
    entering = cos_o > 0.0
    nsgn = 1.0
    node.side = "front"
    if not entering:
        if dielectric or (mflags & MF_TWOSIDED):
            nx, ny, nz = -nx, -ny, -nz
            cos_o = -cos_o
            nsgn = -1.0
            node.side = "back (inside)" if dielectric else "back (two-sided)"
        else:
            node.side = "back of a one-sided surface"
            node.normal = _rgb(nx, ny, nz)
            node.stop = "the back of a one-sided surface: black"
            return []
    node.normal = _rgb(nx, ny, nz)
    unit = W.hit_unit(g, prim, tr.kind, tr.face0, tr.spheres, tr.unit)
    eps = ray_offset(px, py, pz, unit)
    sunit, skip_own = W.shadow_unit(np.uint32(g), np.uint32(prim), tr.kind, tr.face0, tr.spheres,
                                    tr.unit, px, py, pz, gx, gy, gz)  # fmt: skip
    ka = kd if mflags & MF_KA_IS_KD else (mats[m, M_KA], mats[m, M_KA + 1], mats[m, M_KA + 2])
    node.ambient = tuple(float(a * i) for a, i in zip(ka, tr.amb))
    ks = (mats[m, M_KS], mats[m, M_KS + 1], mats[m, M_KS + 2])
    shin = mats[m, M_N]
    has_diffuse = max(kd) > 0.0
    has_spec = max(ks) > 0.0
    classic = (mflags & MF_CLASSIC) != 0
    direct = (0.0, 0.0, 0.0)
    p, gn, n = (px, py, pz), (gx, gy, gz), (nx, ny, nz)
    if (tr.gouraud and (has_diffuse or has_spec) and (int(tr.oflags[g]) & OF_GOURAUD)
            and tr.kind[g] == KIND_MESH):  # fmt: skip
        parallel = node.depth == 0 and tr.parallel
        e = (-dx, -dy, -dz) if parallel else o
        D0, D1, D2, S0, S1, S2, nsh = W.gouraud_light(
            tr.handle, tr.f, tr.u, tr.has_cull, tr.kind, tr.face0, tr.oflags, tr.fnormals,
            tr.spheres, tr.lights, tr.verts, tr.vnormals, tr.faces, int(tr.face0[g]) + prim,
            bu, bv, nsgn, gx, gy, gz, e[0], e[1], e[2], not parallel, shin, has_spec,
            classic, tr.unit)  # fmt: skip
        node.gouraud = True
        node.gouraud_shadows = int(nsh)
        node.notes.append(
            f"Gouraud: the light at the triangle's 3 vertices ({int(nsh)} shadow rays from "
            "them), interpolated at the hit"
        )
        direct = tuple(kd[c] * (D0, D1, D2)[c] + ks[c] * (S0, S1, S2)[c] for c in range(3))
    elif has_diffuse or has_spec:
        D, S = _direct(tr, node, p, n, gn, (-dx, -dy, -dz), shin, has_spec, classic, (g, prim))
        direct = tuple(kd[c] * D[c] + ks[c] * S[c] for c in range(3))
    node.direct = tuple(float(x) for x in direct)
    node.contribution = tuple(
        float(w * (a + b)) for w, a, b in zip(node.weight, node.ambient, node.direct)
    )
    kr = (mats[m, M_KR], mats[m, M_KR + 1], mats[m, M_KR + 2])
    kt = (mats[m, M_KT], mats[m, M_KT + 1], mats[m, M_KT + 2])
    if max(kr) <= 0.0 and max(kt) <= 0.0:
        node.stop = "a leaf: the material has no mirror or transmission"
        return []
    if node.depth >= tr.max_depth:
        node.stop = f"the depth limit (max_depth = {tr.max_depth})"
        return []
    cos_i = cos_o
    rdir = (dx + 2.0 * cos_i * nx, dy + 2.0 * cos_i * ny, dz + 2.0 * cos_i * nz)
    tdir = (0.0, 0.0, 0.0)
    refracts = False
    fr = 1.0
    scale = 1.0
    if max(kt) > 0.0:
        if entering:
            eta, inv_eta = mats[m, M_IOR], mats[m, M_INV_IOR]
        else:
            eta, inv_eta = mats[m, M_INV_IOR], mats[m, M_IOR]
        fr, cos_t = fresnel(cos_i, eta, inv_eta)
        if cos_t > 0.0:
            refracts = True
            tdir = refract(dx, dy, dz, nx, ny, nz, cos_i, cos_t, inv_eta)
            scale = inv_eta * inv_eta
        else:
            node.notes.append("total internal reflection: no refracted ray")
    if mflags & MF_FRESNEL:
        c_r = tuple(k * fr for k in kr)
        ft = (1.0 - fr) * scale
        c_t = tuple(k * ft for k in kt)
        node.notes.append(f"Fresnel reflectance F = {fr:.4g}")
    else:
        c_r = kr
        c_t = tuple(k * scale for k in kt)
        if not refracts:
            c_r = tuple(a + b for a, b in zip(kr, kt))
            if max(kt) > 0.0:
                node.notes[-1] += ": the transmitted share reflects"
    children = []
    for child, (cw, cd, sgn) in enumerate(((c_r, rdir, 1.0), (c_t, tdir, -1.0))):
        if child == 1 and not refracts:
            break
        w = tuple(min(float(a * b), config.THROUGHPUT_MAX) for a, b in zip(node.weight, cw))
        if max(w) <= 0.0:
            continue
        ln = 1.0 / math.sqrt(cd[0] ** 2 + cd[1] ** 2 + cd[2] ** 2)
        ceps, own = eps, (INVALID_GEOMETRY_ID, 0)
        if child == 0 and skip_own:  # the kernel's mirror ray off a large exact primitive
            ceps, own = ray_offset(px, py, pz, sunit), (g, prim)
        org = (px + sgn * ceps * gx, py + sgn * ceps * gy, pz + sgn * ceps * gz)
        c = Node(KINDS[1 + child], node.depth + 1, org, tuple(x * ln for x in cd), w, own=own)
        if max(w) < config.WEIGHT_CUTOFF:
            c.pruned = True
            c.stop = f"the weight cutoff: weight {max(w):.3g} < {config.WEIGHT_CUTOFF:g}"
        children.append(c)
    return children


def _total(node):
    r = list(node.contribution)
    for c in node.children:
        cr = _total(c)
        for k in range(3):
            r[k] += cr[k]
    node.radiance = tuple(r)
    return node.radiance


#: The most rays one pixel's tree may have here: each is a Python object with its notes,
#: and printed; an outside user's glass between facing mirrors of weight 1e6, 64 bounces
#: deep, grew past 24 GB before it was killed (the kernel traces such trees in bounded
#: memory).
MAX_TREE_RAYS = 200_000


#: the prepared scenes whose render kernel :func:`ray_tree` has loaded
_KERNEL_FIRST: weakref.WeakSet = weakref.WeakSet()


def ray_tree(prepared, x: int, y: int) -> Node:
    """The ray tree of the ray through the centre of pixel (x, y) (0-based, y down) of
    ``prepared`` (a :class:`raytrace.renderer.Prepared`; the scene's render settings
    give the image size and max_depth)."""
    sc = prepared.scene
    w, h = sc.render.width, sc.render.height
    if not (0 <= x < w and 0 <= y < h):
        raise UserError(f"--pixel {x} {y}: outside the {w}x{h} image (0 <= x < {w}, 0 <= y < {h})")
    # The scene's render kernel first (loaded, or compiled and cached), once for each
    # prepared scene: compiled in a process that had already compiled its helpers on their
    # own, as the calls below do, numba made a kernel 1.2x slower (cornell, 512x512 4 spp),
    # and the cache kept it for every later render.  A band of rows traces it once.
    if prepared not in _KERNEL_FIRST:
        from ..renderer import TILE_ALIGN, render

        render(sc, prepared=prepared, rows=(0, min(TILE_ALIGN, h)))
        _KERNEL_FIRST.add(prepared)
    cam = cam_mod.pack(sc.camera)
    r = cam_mod.camera_ray(cam, x, y, 0.5, 0.5, w, h)
    tr = _Tracer(prepared)
    root = Node("camera", 0, tuple(float(v) for v in r[:3]), tuple(float(v) for v in r[3:]),
                (1.0, 1.0, 1.0))  # fmt: skip
    todo = [root]
    n = 0
    while todo:
        node = todo.pop()
        if node.pruned:
            continue
        n += 1
        if n > MAX_TREE_RAYS:
            raise UserError(
                f"--pixel {x} {y}: its ray tree passes {MAX_TREE_RAYS:,} rays (max_depth "
                f"{sc.render.max_depth}, and the weights hardly fall); explain it with a "
                "smaller max_depth"
            )
        node.children = _shade(tr, node)
        todo.extend(node.children)
    _total(root)
    return root


# ------------------------------------------------------------------ text
def _c(v) -> str:
    return "(" + ", ".join(f"{x:.4g}" for x in v) + ")"


def format_tree(root: Node, scene, x: int, y: int) -> str:
    """The tree as text: one block per ray, indented by depth."""
    rs = scene.render
    lines = [
        f"pixel ({x}, {y}) of {rs.width}x{rs.height}: the ray through its centre, radiance "
        f"{_c(root.radiance)} (1 sample, no jitter; max_depth {rs.max_depth}, weight cutoff "
        f"{config.WEIGHT_CUTOFF:g})"
    ]
    counts = {"rays": 0, "shadow": 0, "blocked": 0}
    classic = rs.model == "classic"

    def emit(n: Node, ind: str):
        counts["rays"] += 0 if n.pruned else 1
        head = f"{ind}{n.kind} ray, depth {n.depth}, weight {_c(n.weight)}"
        if n.pruned:
            lines.append(f"{head}: not traced, {n.stop}")
            return
        lines.append(f"{head}, from {_c(n.origin)} along {_c(n.direction)}")
        sub = ind + "    "
        if n.hit:
            lines.append(
                f"{sub}hit {n.object_name} (objects[{n.object}], {scene.objects[n.object].type}), "
                f'material "{n.material}", distance {n.distance:.6g}, {n.side}, at {_c(n.point)}, '
                f"normal {_c(n.normal)}"
            )
        for note in n.notes:
            lines.append(f"{sub}{note}")
        counts["shadow"] += n.gouraud_shadows
        for s in n.shadows:
            lt = scene.lights[s.light]
            where = f"at {_c(s.target)}" if s.target is not None else f"along {_c(lt.direction)}"
            if s.result == "not traced":
                lines.append(f"{sub}light {s.light} ({lt.type} {where}): not traced, below the "
                             "surface or sending nothing here")  # fmt: skip
                continue
            counts["shadow"] += 1
            counts["blocked"] += s.result == "blocked"
            # a classic scene's lights are stored times pi: say the notes' I_l f(d)
            e = tuple(x / math.pi for x in s.irradiance) if classic else s.irradiance
            lines.append(f"{sub}shadow ray to light {s.light} ({lt.type} {where}): {s.result}, "
                         f"{'I_l f(d)' if classic else 'E'} = {_c(e)}")  # fmt: skip
        if n.hit and n.side != "back of a one-sided surface":
            lines.append(
                f"{sub}ambient {_c(n.ambient)} + direct {_c(n.direct)}, times the weight: "
                f"contribution {_c(n.contribution)}; this subtree {_c(n.radiance)}"
            )
        elif not n.hit:
            lines.append(f"{sub}contribution {_c(n.contribution)}")
        if n.stop:
            lines.append(f"{sub}stops: {n.stop}")
        for c in n.children:
            emit(c, sub)

    emit(root, "")
    lines.append(
        f"{counts['rays']} rays in the tree, {counts['shadow']} shadow rays ({counts['blocked']} "
        "blocked)"
    )
    return "\n".join(lines)


# ------------------------------------------------------------------ drawings
COLOURS = {"camera": "#1f77b4", "reflection": "#9467bd", "refraction": "#17becf"}


def draw_tree(root: Node, scene, path) -> None:
    """The tree as a drawing (SVG or PNG by ``path``'s suffix): a box per ray, rows by
    depth, with its hit, weight and contribution, and its shadow rays under it."""
    plt = pyplot()
    nodes = list(root.walk())
    # x: leaves in depth-first order, a parent over the middle of its children
    pos = {}
    nxt = [0.0]

    def place(n):
        if not n.children:
            pos[id(n)] = nxt[0]
            nxt[0] += 1.0
        else:
            for c in n.children:
                place(c)
            pos[id(n)] = 0.5 * (pos[id(n.children[0])] + pos[id(n.children[-1])])

    place(root)
    depth = max(n.depth for n in nodes)
    fig, ax = plt.subplots(figsize=(max(4.0, 3.2 * nxt[0]), 1.9 * (depth + 1) + 0.6))
    for n in nodes:
        x0, y0 = pos[id(n)], -n.depth
        for c in n.children:
            ax.plot([x0, pos[id(c)]], [y0, -c.depth], color=COLOURS[c.kind], lw=1.5,
                    ls=":" if c.pruned else "-", zorder=1)  # fmt: skip
        if n.pruned:
            text = f"{n.kind}\npruned: weight {max(n.weight):.2g}"
        elif not n.hit:
            text = f"{n.kind}, depth {n.depth}\nmiss\nL = {_c(n.contribution)}"
        else:
            sh = " ".join(
                f"L{s.light}:{'ok' if s.result == 'visible' else 'x'}"
                for s in n.shadows
                if s.result != "not traced"
            )
            text = (f"{n.kind}, depth {n.depth}\n{n.object_name} ({n.material})\n"
                    f"t = {n.distance:.4g}, w = {max(n.weight):.3g}\n"
                    f"L = {_c(n.contribution)}" + (f"\nshadow {sh}" if sh else "")
                    + (f"\n{n.stop.split(':')[0]}" if n.stop else ""))  # fmt: skip
        ax.text(x0, y0, text, ha="center", va="center", fontsize=7, zorder=2,
                bbox=dict(boxstyle="round", fc="white", ec=COLOURS[n.kind]))  # fmt: skip
    ax.set_xlim(-0.7, nxt[0] - 0.3)
    ax.set_ylim(-depth - 0.6, 0.6)
    ax.axis("off")
    ax.set_title(f"{scene.path.name}: ray tree, radiance {_c(root.radiance)}", fontsize=9)
    save(fig, path)
    plt.close(fig)


def draw_side(root: Node, prepared, path) -> None:
    """The rays in the scene from the side: world points projected onto the camera's
    forward (across) and up (up) axes, the eye at 0; spheres as circles, meshes as their
    projected edges (at most 20,000 triangles drawn, and 20,000 spheres an object); rays
    coloured by kind, shadow rays dashed (green visible, red blocked), lights as stars."""
    plt = pyplot()
    sc = prepared.scene
    cam = sc.camera
    fwd, up = np.asarray(cam.forward, float), np.asarray(cam.true_up, float)
    eye = np.asarray(root.origin, float)

    def proj(p):
        q = np.asarray(p, float) - eye
        return q @ fwd, q @ up

    from matplotlib.collections import EllipseCollection

    fig, ax = plt.subplots(figsize=(7, 5))
    g = prepared.geometry
    for i in range(len(sc.objects)):
        if g.kind[i] == KIND_SPHERE:
            # one collection per object, at most 20,000 spheres (a patch each took 1 ms a
            # sphere: 100,000 spheres 105 s, sweep 11)
            rows = g.spheres[g.face0[i] : g.face0[i] + min(g.nprims[i], 20000)]
            q = rows[:, :3] - eye
            xy = np.stack([q @ fwd, q @ up], axis=1)
            d = 2.0 * np.abs(rows[:, 3])
            ax.add_collection(EllipseCollection(d, d, 0.0, units="xy", offsets=xy,
                                                offset_transform=ax.transData,
                                                facecolors="none", edgecolors="0.6",
                                                linewidths=0.8))  # fmt: skip
            r = (d / 2.0)[:, None]
            ax.update_datalim(np.concatenate([xy - r, xy + r]))
            ax.autoscale_view()
        elif g.kind[i] == KIND_MESH:
            mesh = g.mesh(i)
            f = mesh.faces[:20000]
            v = np.asarray(mesh.vertices, float) - eye
            X, Y = v @ fwd, v @ up
            segs = np.stack([f, np.roll(f, -1, axis=1)], axis=-1).reshape(-1, 2)
            xs = np.stack([X[segs[:, 0]], X[segs[:, 1]], np.full(len(segs), np.nan)], 1).ravel()
            ys = np.stack([Y[segs[:, 0]], Y[segs[:, 1]], np.full(len(segs), np.nan)], 1).ravel()
            ax.plot(xs, ys, color="0.8", lw=0.4, zorder=0)
    span = max([n.distance for n in root.walk() if n.hit and math.isfinite(n.distance)] + [1.0])
    for n in root.walk():
        if n.pruned:
            continue
        a = np.asarray(n.origin)
        b = np.asarray(n.point) if n.hit else a + np.asarray(n.direction) * 0.5 * span
        (x0, y0), (x1, y1) = proj(a), proj(b)
        ax.annotate("", (x1, y1), (x0, y0), zorder=3,
                    arrowprops=dict(arrowstyle="->", color=COLOURS[n.kind], lw=1.4,
                                    ls="-" if n.hit else "--"))  # fmt: skip
        for s in n.shadows:
            if s.result == "not traced":
                continue
            end = (np.asarray(s.target) if s.target is not None
                   else b + np.asarray(s.direction) * 0.3 * span)  # fmt: skip
            (sx, sy) = proj(end)
            ax.plot([x1, sx], [y1, sy], ls="--", lw=0.9, zorder=2,
                    color="tab:green" if s.result == "visible" else "tab:red")  # fmt: skip
    for k, lt in enumerate(sc.lights):
        if lt.type != "directional":
            lx, ly = proj(lt.position)
            ax.plot([lx], [ly], marker="*", ms=12, color="gold", mec="k", zorder=4)
            ax.annotate(f"light {k}", (lx, ly), textcoords="offset points", xytext=(5, 5),
                        fontsize=7)  # fmt: skip
    ax.plot([0], [0], marker="o", color="k", zorder=4)
    ax.annotate("eye" if cam.type == "perspective" else "ray origin", (0, 0),
                textcoords="offset points", xytext=(5, -10), fontsize=7)  # fmt: skip
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("along the camera's forward axis")
    ax.set_ylabel("along the camera's up axis")
    ax.set_title(f"{sc.path.name}: the ray tree from the side", fontsize=9)
    handles = [plt.Line2D([], [], color=c, label=k) for k, c in COLOURS.items()] + [
        plt.Line2D([], [], color="tab:green", ls="--", label="shadow: visible"),
        plt.Line2D([], [], color="tab:red", ls="--", label="shadow: blocked"),
    ]
    ax.legend(handles=handles, fontsize=7, loc="best")
    save(fig, path)
    plt.close(fig)
