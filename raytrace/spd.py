"""The testing protocol of Eric Haines' Standard Procedural Databases (SPD).

The SPD's ``Readme.txt`` (https://github.com/erich666/StandardProceduralDatabases) fixes
how a ray tracer is run on its databases so that ray counts and timings compare across
renderers.  :func:`render_spd` follows its numbered rules:

* rule 2: opaque primitives are one-sided, transmitters two-sided (our model's default for
  NFF files), and the teapot is two-sided: the SPD's only polygonal patches (``pp``) are
  the teapot's, so the protocol loads patches two-sided (``load_scene(...,
  twosided_patches=True)``);
* rule 3: patches are smooth shaded (the NFF reader does that always);
* rule 6: 512 x 512 pixels from 513 x 513 rays through the pixel *corners*, each pixel the
  mean of its four corners, no subdivision.  The corner grid is rendered as a 513 x 513
  image whose pixel centres are the corners of the 512 x 512 image (its window is the
  512 x 512 window grown by half a pixel on each side), with one sample at each centre;
* rule 7: tree depth 5 counting the eye ray as 1, i.e. ``max_depth = 4`` bounces;
* rules 8 and 9: no adaptive tree cutoff (``render(..., tree_cutoff=False)``): every hit on a
  reflective or transmitting surface spawns a reflection ray, every transmitting hit a
  refraction ray unless totally internally reflected, whatever their weights;
* rule 10: no shadow ray towards a light the surface normal faces away from (always so in
  :func:`raytrace.shading.lights.light_facing`);
* rule 12: time split into input (reading the file into the scene model), setup
  (geometry and the Embree BVH) and ray tracing.

:func:`stats` gives the counts the Readme tabulates (eye rays, eye hit rays, reflect,
refract and shadow rays) and the times, for ``raytrace render --stats``.
"""

from __future__ import annotations

import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from .film import F_A, F_DEPTH, F_N, F_RAYS, F_Z, RenderResult, film_aovs

# (the scene loader, numba and the renderer are imported where used: the CLI imports this
# module for PROTOCOLS before the heavy imports)

#: Image size of the protocol (rule 6), pixels.
SIZE = 512
#: Bounces after the eye ray (rule 7: tree depth 5, the eye ray at depth 1).
MAX_DEPTH = 4
PROTOCOLS = ("spd",)


def corner_scene(scene, width: int = SIZE, height: int = SIZE):
    """``scene`` set up to trace the (height + 1) x (width + 1) pixel corners of a
    width x height image: one unjittered sample per corner, ``MAX_DEPTH`` bounces."""
    from .scene.settings import with_settings

    scene = with_settings(scene, width=width, height=height)
    x0, x1, y0, y1 = scene.camera.window
    dx, dy = (x1 - x0) / (2 * width), (y1 - y0) / (2 * height)
    cam = replace(scene.camera, window=(x0 - dx, x1 + dx, y0 - dy, y1 + dy))
    rs = replace(
        scene.render, width=width + 1, height=height + 1, spp=1, jitter=False, max_depth=MAX_DEPTH
    )
    return replace(scene, camera=cam, render=rs)


def corner_average(film: np.ndarray) -> np.ndarray:
    """(H, W, C) film of pixels from an (H + 1, W + 1, C) film of their corners: radiance,
    alpha and albedo the mean of the four corners, Z the mean over the corners that hit,
    N the normalised sum, depth the largest, rays the sum."""
    a, b, c, d = film[:-1, :-1], film[:-1, 1:], film[1:, :-1], film[1:, 1:]
    out = (a + b + c + d) * np.float32(0.25)
    hits = a[..., F_A] + b[..., F_A] + c[..., F_A] + d[..., F_A]
    zsum = (
        a[..., F_Z] * a[..., F_A]
        + b[..., F_Z] * b[..., F_A]
        + c[..., F_Z] * c[..., F_A]
        + d[..., F_Z] * d[..., F_A]
    )
    out[..., F_Z] = np.divide(zsum, hits, out=np.zeros_like(zsum), where=hits > 0)
    n = sum(x[..., F_N : F_N + 3] for x in (a, b, c, d))
    ln = np.linalg.norm(n, axis=-1, keepdims=True)
    out[..., F_N : F_N + 3] = np.divide(n, ln, out=np.zeros_like(n), where=ln > 0)
    out[..., F_DEPTH] = np.maximum.reduce([x[..., F_DEPTH] for x in (a, b, c, d)])
    out[..., F_RAYS] = a[..., F_RAYS] + b[..., F_RAYS] + c[..., F_RAYS] + d[..., F_RAYS]
    return out


def render_spd(path, progress=None, on_loaded=None) -> RenderResult:
    """Render the scene file ``path`` (NFF, or TOML) under the SPD protocol.
    ``on_loaded(scene)``, if given, is called with the scene once it is read, before any
    geometry is built (the CLI refuses outputs that are the scene's inputs there).

    Returns the 512 x 512 :class:`RenderResult` (film from the corner averages); its
    ``counts`` are those of the 513 x 513 corner rays, and ``timings`` holds ``input``,
    ``setup`` (geometry + accel) and ``trace`` seconds; ``eye_hits`` the eye rays that hit
    something."""
    from .renderer import Prepared, render
    from .scene import load_scene
    from .scene.settings import with_settings

    t0 = time.perf_counter()
    scene = load_scene(Path(path), twosided_patches=True)
    t_input = time.perf_counter() - t0
    if Path(path).suffix.lower() != ".nff":  # (sweep 14: a converted teapot lost rule 2)
        from .errors import warn

        warn(path, None, "the SPD protocol on a scene that is not NFF: its materials' sides "
             "are the scene's own (rule 2's two-sided patches apply to NFF input; convert "
             "with --twosided-patches)")  # fmt: skip
    if on_loaded is not None:
        on_loaded(scene)
    corners = corner_scene(scene)
    prep = Prepared(corners)
    res = render(corners, prepared=prep, progress=progress, tree_cutoff=False)
    eye_hits = res.eye_hits  # the kernel's count: one ray per corner
    film = corner_average(res.film)
    timings = dict(res.timings)
    timings["input"] = t_input
    timings["setup"] = timings.get("geometry", 0.0) + timings.get("accel", 0.0)
    out = RenderResult(
        image=film[..., :3],
        aovs=film_aovs(film),
        film=film,
        seconds=time.perf_counter() - t0,
        counts=res.counts,
        spp=1,
        scene=with_settings(scene, width=SIZE, height=SIZE),
        timings=timings,
        eye_hits=eye_hits,
    )
    return out


def stats(result: RenderResult, scene_path, protocol: str | None) -> dict:
    """The SPD Readme's statistics of a render, as a JSON-ready dict: eye rays, eye rays
    that hit an object, reflect, refract and shadow rays, and the seconds of input, setup
    (geometry and BVH), ray tracing and the whole render."""
    import numba

    c = result.counts
    rs = result.scene.render
    eye_hits, eye_rays = result.eye_hits, c["camera"]
    if eye_hits is None:  # the raster engine: its samples, and those that hit (coverage)
        eye_hits = int(round(float(np.sum(result.film[..., F_A], dtype=np.float64)) * result.spp))
        eye_rays = int(result.film.shape[0] * result.film.shape[1] * result.spp)  # (it said 0
        # beside 1,804 hits: sweep 14)
    t = result.timings

    return {
        "scene": str(scene_path),
        "protocol": protocol,
        "width": rs.width,
        "height": rs.height,
        "eye_rays": eye_rays,
        "eye_hit_rays": eye_hits,
        "reflect_rays": c["reflection"],
        "refract_rays": c["refraction"],
        "shadow_rays": c["shadow"],
        "seconds": {
            "input": t.get("input"),
            "setup": t.get("setup", t.get("geometry", 0.0) + t.get("accel", 0.0)),
            "trace": t.get("trace"),
            # numba's one-time set-up and the kernels' cache load: start-up, like imports
            "numba": t.get("numba", 0.0) + t.get("compile", 0.0),
            "total": result.seconds,
        },
        "threads": numba.get_num_threads(),
    }
