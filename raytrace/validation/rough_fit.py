"""The glTF roughness table, fitted to Mitsuba 3's GGX: ``python -m raytrace.validation.rough_fit``.

A glTF material's rough share ``F0 r`` of its specular reflectance (README, "Mesh files")
is reflected by a GGX microfacet lobe of width ``alpha = r^2``.  Our Phong lobe of
Walter et al. 2007's matching exponent ``n = (2 / alpha^2 - 2) / 4`` follows it for small
alpha, but not as alpha nears 1: at ``r = 1``, ``n = 0``, the lobe is a constant over the
half of the sphere around the mirror direction, 2.25x the light GGX reflects on average,
and nothing where the mirror direction faces away from the viewer (black faces on
glTF's default material, metal 1 and rough 1).  So the rough share is split between a
Lambertian lobe and the Phong lobe, ``k_d / pi + k_s (n + 2) / (2 pi) max(0, R.V)^n``,
with the weights (k_d, k_s) that fit Mitsuba's render best.

The fit, for each r: a unit sphere seen orthographically from +z, lit by one directional
light (irradiance 1) from each of :data:`LIGHTS` in turn; Mitsuba 3 renders a
``roughconductor`` (GGX, ``alpha = r^2``, ``material = "none"``: F = 1) with its
``direct`` integrator, and raytrace renders the same sphere with a Lambertian-only
(``diffuse = 1``) and a Phong-only (``specular = 1``, shininess n) material.  (k_d, k_s)
>= 0 are the least squares fit of the Mitsuba pixels wholly inside the silhouette (all lights
together) by the two renders; the error printed is the relative L1 error of the sum over
those pixels, ``sum |fit - Mitsuba| / sum Mitsuba``, with the fit's weights and with the
Phong lobe alone (k_d = 0, k_s = 1, the mapping before the table).  The result is
:data:`raytrace.scene.mtl.GLTF_ROUGH_SPLIT`; ``tests/test_mtl.py`` refits rows of it.
"""

from __future__ import annotations

import argparse

import numpy as np

#: directions towards the light (not normalised), over the viewer's half of the sphere
#: and past it to the side
LIGHTS = ((0, 0, 1), (1, 0, 1), (1, 0, 0.2), (1, 1, 0.5), (-1, 0.3, 0.1), (0.3, -1, 0.6),
          (0.2, 0.1, 1), (-0.7, -0.7, 0.3))  # fmt: skip
#: half the height of the orthographic view (world units): the unit sphere and a margin
HALF_VIEW = 1.05


def _unit(v) -> list[float]:
    v = np.asarray(v, float)
    return (v / np.linalg.norm(v)).tolist()


def inside_mask(size: int) -> np.ndarray:
    """(size, size) bool: the pixels that see the sphere over all their area (the rim's
    pixels are partly background, and the two renderers sample a pixel differently)."""
    c = ((np.arange(size) + 0.5) / size * 2 - 1) * HALF_VIEW
    x, y = np.meshgrid(c, c)
    half_diagonal = HALF_VIEW / size * np.sqrt(2.0)
    return np.hypot(x, y) + half_diagonal < 1.0


def cos_light(size: int, light) -> np.ndarray:
    """(size, size) N . L at the pixel centres (0 off the sphere): near 0 is the
    terminator, where a pixel's average (Mitsuba's) and its centre (ours) part most."""
    c = ((np.arange(size) + 0.5) / size * 2 - 1) * HALF_VIEW
    x, y = np.meshgrid(c, -c)  # rows from the top: y up
    z = np.sqrt(np.clip(1.0 - x * x - y * y, 0.0, None))
    lx, ly, lz = _unit(light)
    return np.where(x * x + y * y < 1.0, x * lx + y * ly + z * lz, 0.0)


def mitsuba_sphere(alpha: float, light, size: int, spp: int = 16) -> np.ndarray:
    """(size, size) float64 radiance (the red channel) of Mitsuba 3's GGX roughconductor
    sphere (F = 1) under a directional light of irradiance 1 from ``light``."""
    import mitsuba as mi

    mi.set_variant("scalar_rgb")
    view = mi.ScalarTransform4f().look_at([0, 0, 5], [0, 0, 0], [0, 1, 0])
    scene = mi.load_dict({
        "type": "scene",
        "integrator": {"type": "direct", "emitter_samples": 1, "bsdf_samples": 0},
        "sensor": {
            "type": "orthographic",
            "to_world": view @ mi.ScalarTransform4f().scale([HALF_VIEW, HALF_VIEW, 1]),
            "film": {"type": "hdrfilm", "width": size, "height": size,
                     "rfilter": {"type": "box"}},
            "sampler": {"type": "independent", "sample_count": spp},
        },
        "sphere": {"type": "sphere", "radius": 1.0,
                   "bsdf": {"type": "roughconductor", "material": "none",
                            "distribution": "ggx", "alpha": float(alpha)}},
        "light": {"type": "directional", "direction": [-x for x in _unit(light)],
                  "irradiance": {"type": "rgb", "value": 1.0}},
    })  # fmt: skip
    return np.asarray(mi.render(scene), np.float64)[..., 0]


def ours_sphere(material: dict, light, size: int) -> np.ndarray:
    """(size, size) float64 radiance (the red channel) of raytrace's exact sphere of
    ``material`` (a ``[materials.NAME]`` table) under the same view and light."""
    from ..renderer import render
    from ..scene import scene_from_dict

    scene = {
        "render": {"width": size, "height": size, "spp": 1, "max_depth": 0},
        "camera": {"type": "orthographic", "position": [0, 0, 5], "look_at": [0, 0, 0],
                   "view_height": 2 * HALF_VIEW},
        "materials": {"m": material},
        "lights": [{"type": "directional", "direction": [-x for x in _unit(light)],
                    "irradiance": 1.0}],
        "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1.0, "material": "m"}],
    }  # fmt: skip
    return np.asarray(render(scene_from_dict(scene, "<rough_fit>")).image, np.float64)[..., 0]


def fit(r: float, size: int = 96, spp: int = 16) -> dict:
    """The least squares (k_d, k_s) >= 0 of roughness r: {"r", "kd", "ks", "error" (the
    fit's relative L1 error), "phong_error" (k_d = 0, k_s = 1)}."""
    from ..scene.mtl import gltf_phong_exponent

    n = gltf_phong_exponent(r)
    keep = inside_mask(size)
    m, lam, lobe = [], [], []
    for light in LIGHTS:
        m.append(mitsuba_sphere(r * r, light, size, spp)[keep])
        lam.append(ours_sphere({"diffuse": 1.0}, light, size)[keep])
        lobe.append(ours_sphere({"specular": 1.0, "shininess": n}, light, size)[keep])
    m, lam, lobe = map(np.concatenate, (m, lam, lobe))
    x = np.stack([lam, lobe], axis=1)
    best = None
    for cols in ((0, 1), (0,), (1,)):  # non-negative least squares over two unknowns
        c, *_ = np.linalg.lstsq(x[:, cols], m, rcond=None)
        if (c < 0).any():
            continue
        w = np.zeros(2)
        w[list(cols)] = c
        sq = float(((x @ w - m) ** 2).sum())
        if best is None or sq < best[0]:
            best = (sq, w)
    kd, ks = best[1]
    total = float(m.sum())
    return {"r": r, "kd": float(kd), "ks": float(ks),
            "error": float(np.abs(x @ best[1] - m).sum()) / total,
            "phong_error": float(np.abs(lobe - m).sum()) / total}  # fmt: skip


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m raytrace.validation.rough_fit",
                                 description=__doc__.split("\n")[0])  # fmt: skip
    ap.add_argument("--size", type=int, default=96, help="pixels across (default 96)")
    ap.add_argument("--spp", type=int, default=16, help="Mitsuba's samples per pixel")
    a = ap.parse_args(argv)
    print("GLTF_ROUGH_SPLIT = (  # (r, k_d, k_s): python -m raytrace.validation.rough_fit")
    for r in np.round(np.arange(0.3, 1.0001, 0.05), 2):
        f = fit(float(r), a.size, a.spp)
        print(f"    ({f['r']:.2f}, {f['kd']:.3f}, {f['ks']:.3f}),  # L1 {f['error']:.3f}, "
              f"Phong alone {f['phong_error']:.3f}")  # fmt: skip
    print(")")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
