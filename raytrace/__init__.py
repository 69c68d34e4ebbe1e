"""raytrace: a validated Whitted ray tracer (numba kernels over Embree, checked against Mitsuba 3).

Python API::

    import raytrace
    scene = raytrace.load_scene("scenes/whitted.toml")
    result = raytrace.render(scene)          # RenderResult
    result.image                             # (H, W, 3) float32 linear radiance
    result.aovs["Z"], result.aovs["N"]       # AOVs

Heavy modules (numba kernels, Embree) load on first use, not on ``import raytrace``.
"""

__version__ = "0.1.0"


def load_scene(path):
    """Read and validate a TOML scene file (see README, "Scene files")."""
    from .scene import load_scene as _load

    return _load(path)


def render(scene, **overrides):
    """Render a scene (or a scene file path); returns a :class:`raytrace.render.RenderResult`."""
    from .render import render as _render

    return _render(scene, **overrides)


__all__ = ["__version__", "load_scene", "render"]
