"""raytrace: a validated Whitted ray tracer (numba kernels over Embree, checked against Mitsuba 3).

Python API::

    import raytrace
    scene = raytrace.load_scene("scenes/whitted.toml")
    image = raytrace.render(scene)           # (H, W, 3) float32 linear radiance
    image.aovs["Z"], image.aovs["N"]         # AOVs
    image.result                             # the full RenderResult (counts, timings)

Heavy modules (numba kernels, Embree) load on first use, not on ``import raytrace``.
"""

__version__ = "0.1.0"

from . import jitcache  # noqa: E402

jitcache.configure()  # before any kernel module: see raytrace.jitcache
jitcache.lean_cache_loads()  # numba loads cached kernels without its whole set-up


def load_scene(path):
    """Read and validate a TOML scene file (see README, "Scene files")."""
    from .scene import load_scene as _load

    return _load(path)


def render(scene, **overrides):
    """Render a scene: a :class:`raytrace.scene.Scene`, a path to a TOML file, or a dict
    shaped like one.  Keyword overrides: width, height, spp, max_depth, engine ("raytrace" or
    "raster"), visibility ("zbuffer" or "painter", for the raster engine).

    Returns the (H, W, 3) float32 linear image, a numpy array that also carries ``.aovs``
    (alpha, Z, N, albedo, depth, rays) and ``.result`` (the :class:`RenderResult`).
    """
    from .renderer import RenderImage
    from .renderer import render as _render

    return RenderImage.of(_render(scene, **overrides))


__all__ = ["__version__", "load_scene", "render"]
