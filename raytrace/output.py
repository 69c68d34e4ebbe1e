"""Writing a :class:`raytrace.renderer.RenderResult` to disk: EXR with AOVs + metadata, PNG."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from . import __version__
from . import film
from .integrators.whitted import CHANNEL_NAMES


def metadata(result) -> dict:
    """EXR header attributes describing how an image was made."""
    s = result.scene
    return {
        "raytrace:version": __version__,
        "raytrace:scene": str(s.path),
        "raytrace:scene_sha256": s.sha256,
        "raytrace:spp": int(result.spp),
        "raytrace:max_depth": int(s.render.max_depth),
        "raytrace:seed": int(s.render.seed),
        "raytrace:seconds": float(result.seconds),
        "raytrace:rays": int(result.rays),
        "Software": f"raytrace {__version__}",
    }


def write_render(result, out, png=None, exposure: float = 0.0, half: bool = False, channels=()):
    """Write ``result`` to ``out`` (.exr: all channels; .png: display image) and optionally
    a PNG beside it.  ``channels``: extra colour models ("yiq", "hsv", "cmy") for the EXR."""
    out = Path(out)
    if out.suffix.lower() == ".exr":
        pixels = result.film
        names = list(CHANNEL_NAMES)
        if channels:
            from .colour import extra_channels

            extra = []
            for model in dict.fromkeys(channels):
                n, px = extra_channels(result.image.astype(np.float64), model)
                names.extend(n)
                extra.append(px.astype(np.float32))
            pixels = np.concatenate([pixels, *extra], axis=2)
        film.write_image(out, pixels, names, metadata(result), half=half)
    else:
        film.write_png(out, result.image, exposure)
    if png:
        film.write_png(png, result.image, exposure)
