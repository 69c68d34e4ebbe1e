"""Packed layouts: the scene's materials, lights and objects as flat float64 / int64
arrays for the kernels, one packer each.

The ray tracer (:mod:`raytrace.integrators.whitted`), the raster engine
(:mod:`raytrace.integrators.raster`) and, through :func:`material_params`, the Mitsuba
plugin (:mod:`raytrace.validation.reference.bsdf`) all read materials from here, so a
material's fields are named once (in :class:`raytrace.scene.model.Material`, with their
defaults) and packed once.  A new material field: add it to the model (and the loader),
give it words here, read it in the kernels and in the plugin.  A new light type: a
``LT_`` code, its words in :func:`pack_lights`, its case in
:func:`raytrace.shading.lights.light_facing`, and its Mitsuba emitter in
:mod:`raytrace.validation.reference.convert`.
"""

from __future__ import annotations

import numpy as np

from ..scene.model import Checker, ImageTexture

# ------------------------------------------------------------------ materials
#: Word offsets of a material row, (n_mat, MAT_WORDS) float64: k_d rgb, k_s rgb, Phong
#: exponent n, k_a rgb, k_r rgb, k_t rgb, ior, flags, checker colour0 rgb, colour1 rgb,
#: texture uv scale (checker and image), 1 / ior, image: first texel row, width, height.
M_KD, M_KS, M_N, M_KA, M_KR, M_KT, M_IOR, M_FLAGS, M_C0, M_C1, M_TS, M_INV_IOR = (
    0,
    3,
    6,
    7,
    10,
    13,
    16,
    17,
    18,
    21,
    24,
    25,
)
M_TEX_OFF, M_TEX_W, M_TEX_H = 26, 27, 28
MAT_WORDS = 29
#: Material flag bits (word M_FLAGS).
MF_FRESNEL, MF_TWOSIDED, MF_DIELECTRIC, MF_CHECKER, MF_KA_IS_KD = 1, 2, 4, 8, 16
#: ``phong = "classic"``: the unnormalised highlight without the cosine (brdf.classic_highlight)
MF_CLASSIC = 32
#: k_d is an image texture (its texels in the texel array, see :func:`pack_materials`)
MF_IMAGE = 64
#: k_d is textured (by a checker or an image): the kernels compute the hit's uv
MF_TEXTURE = MF_CHECKER | MF_IMAGE

# ------------------------------------------------------------------ lights
#: Word offsets of a light row, (n_light, LIGHT_WORDS) float64: type, position xyz,
#: intensity (point, spot: W/sr) or irradiance (directional: W/m^2) rgb, unit direction
#: xyz (spot axis; directional: the direction light travels), cos(cutoff), cutoff
#: (radians), 1 / (cutoff - beam width), cos(beam width), attenuation a0, a1, a2 (point,
#: spot: ``E = I / (a0 + a1 d + a2 d^2)``).
L_TYPE, L_POS, L_I, L_DIR, L_COSCUT, L_CUT, L_INVTRANS, L_COSBEAM = 0, 1, 4, 7, 10, 11, 12, 13
L_ATT = 14
LIGHT_WORDS = 17
#: Light type codes (word L_TYPE).
LT_POINT, LT_DIRECTIONAL, LT_SPOT = 0, 1, 2

# ------------------------------------------------------------------ objects
#: Object flag bits: interpolated vertex normals (phong and gouraud shading), back-face
#: culling, Gouraud shading, an exact sphere (the raster engine tessellates it).
OF_PHONG, OF_CULL, OF_GOURAUD, OF_SPHERE = 1, 2, 4, 64


def pack_materials(materials: dict) -> tuple[np.ndarray, dict, np.ndarray]:
    """materials : name -> :class:`raytrace.scene.model.Material`.

    Returns ((max(1, n), MAT_WORDS) float64, name -> row, texels).  ``texels``
    (max(1, n_texels), 3) float32 holds every image texture's texels (each image once),
    one after the other, each image bottom row first: texel (i, j) of a material's image
    (i from the left, j from the bottom) is row ``M_TEX_OFF + j * M_TEX_W + i``.
    """
    names = list(materials)
    out = np.zeros((max(1, len(names)), MAT_WORDS))
    images: dict = {}  # id(texels) -> (first row, texels)
    n_texels = 0
    for r, name in enumerate(names):
        m = materials[name]
        out[r, M_KD : M_KD + 3] = m.diffuse
        out[r, M_KS : M_KS + 3] = m.specular
        out[r, M_N] = m.shininess
        out[r, M_KA : M_KA + 3] = m.ambient if m.ambient is not None else m.diffuse
        out[r, M_KR : M_KR + 3] = m.mirror
        out[r, M_KT : M_KT + 3] = m.transmission
        out[r, M_IOR] = m.ior
        out[r, M_INV_IOR] = 1.0 / m.ior
        flags = (
            (MF_FRESNEL * m.fresnel)
            | (MF_TWOSIDED * m.twosided)
            | (MF_DIELECTRIC * m.is_dielectric)
        )
        tex = m.texture
        if isinstance(tex, Checker):
            flags |= MF_CHECKER
            out[r, M_C0 : M_C0 + 3] = tex.color0
            out[r, M_C1 : M_C1 + 3] = tex.color1
            out[r, M_TS] = tex.scale
        elif isinstance(tex, ImageTexture):
            flags |= MF_IMAGE
            h, w = tex.texels.shape[:2]
            if id(tex.texels) not in images:
                images[id(tex.texels)] = (n_texels, tex.texels)
                n_texels += w * h
            out[r, M_TS] = tex.scale
            out[r, M_TEX_OFF] = images[id(tex.texels)][0]
            out[r, M_TEX_W], out[r, M_TEX_H] = w, h
        if m.ambient is None:
            flags |= MF_KA_IS_KD
        if m.phong == "classic":
            flags |= MF_CLASSIC
        out[r, M_FLAGS] = flags
    if len(images) == 1:  # no copy: the model's own (contiguous) array, seen as rows
        ((_, t),) = images.values()
        texels = np.ascontiguousarray(t, np.float32).reshape(-1, 3)
    elif images:
        texels = np.concatenate([t.reshape(-1, 3) for _, t in images.values()], dtype=np.float32)
    else:
        texels = np.zeros((1, 3), np.float32)
    return out, {n: i for i, n in enumerate(names)}, texels


def pack_lights(lights) -> np.ndarray:
    """lights : list of :class:`raytrace.scene.model.Light`.  Returns (n, LIGHT_WORDS) float64."""
    out = np.zeros((len(lights), LIGHT_WORDS))
    for r, lt in enumerate(lights):
        if lt.type == "directional":
            out[r, L_TYPE] = LT_DIRECTIONAL
            out[r, L_DIR : L_DIR + 3] = lt.direction
            out[r, L_I : L_I + 3] = lt.irradiance
            continue
        out[r, L_TYPE] = LT_POINT if lt.type == "point" else LT_SPOT
        out[r, L_POS : L_POS + 3] = lt.position
        out[r, L_I : L_I + 3] = lt.intensity
        out[r, L_ATT : L_ATT + 3] = lt.attenuation
        if lt.type == "spot":
            axis = np.subtract(lt.look_at, lt.position)
            out[r, L_DIR : L_DIR + 3] = axis / np.linalg.norm(axis)
            cut, beam = np.radians(lt.cutoff_angle), np.radians(lt.beam_width)
            out[r, L_COSCUT] = np.cos(cut)
            out[r, L_CUT] = cut
            out[r, L_COSBEAM] = np.cos(beam)
            out[r, L_INVTRANS] = 1.0 / (cut - beam) if cut > beam else 0.0
    return out


def pack_objects(objects, mat_index: dict, is_sphere) -> tuple[np.ndarray, np.ndarray]:
    """Per object: its material row and its flags.

    objects : list of :class:`raytrace.scene.model.Object`; mat_index : material name ->
    row (from :func:`pack_materials`); is_sphere : (n,) bool, exact spheres.
    Returns (omat (max(1, n),) int64, oflags (max(1, n),) int64).
    """
    omat = np.array([mat_index[o.material] for o in objects] or [0], np.int64)
    oflags = np.zeros(max(1, len(objects)), np.int64)
    for i, o in enumerate(objects):
        fl = 0
        if o.shading in ("phong", "gouraud"):
            fl |= OF_PHONG
        if o.shading == "gouraud":
            fl |= OF_GOURAUD
        if o.cull_backfaces:
            fl |= OF_CULL
        if is_sphere[i]:
            fl |= OF_SPHERE
        oflags[i] = fl
    return omat, oflags


def material_params(m) -> dict:
    """A material as the plain parameters of the Mitsuba plugin, under the model's own field
    names (the plugin has no defaults of its own).  ``diffuse`` is an RGB list, or None
    when the material is textured (the plugin then gets a texture); ``ambient`` is None
    when it follows the (possibly textured) diffuse colour."""
    rgb = lambda c: [float(x) for x in c]  # noqa: E731
    return {
        "diffuse": None if m.texture is not None else rgb(m.diffuse),
        "specular": rgb(m.specular),
        "shininess": float(m.shininess),
        "ambient": None if m.ambient is None else rgb(m.ambient),
        "mirror": rgb(m.mirror),
        "transmission": rgb(m.transmission),
        "ior": float(m.ior),
        "fresnel": bool(m.fresnel),
        "twosided": bool(m.twosided),
        "dielectric": bool(m.is_dielectric),
        "phong": str(m.phong),
    }
