"""Render settings: the ``[render]`` bounds, and a scene sized for a render.

:data:`LIMITS` is the one statement of what width, height, spp and max_depth may be: the
scene loader and every command-line override check against it.
"""

from __future__ import annotations

import numbers
from dataclasses import replace

from .. import config
from ..errors import UserError, one_line
from .animate import has_paths, scene_at
from .model import Adaptive, Scene

#: Inclusive (lo, hi) bounds of the ``[render]`` integers, for the scene file and the CLI.
#: 16384 pixels a side is OpenEXR's practical limit for one untiled image here; 65536 spp
#: keeps ``spp * width`` camera rays of one row in memory; the ray stack is sized from
#: max_depth (``config.MAX_DEPTH_LIMIT``).
LIMITS = {
    "width": (1, 16384),
    "height": (1, 16384),
    "spp": (1, 65536),
    "max_depth": (0, config.MAX_DEPTH_LIMIT),
}


def with_settings(
    scene: Scene,
    width: int | None = None,
    height: int | None = None,
    spp: int | None = None,
    max_depth: int | None = None,
    adaptive=None,
) -> Scene:
    """``scene`` with ``[render]`` values replaced (None keeps the scene's; ``adaptive``
    an :class:`raytrace.scene.model.Adaptive`, or False to turn it off).

    A new aspect ratio keeps the camera's vertical extent (``fov`` or ``view_height``) and
    refits the window in x; an explicit view-plane ``window`` is kept as written.  An
    animated scene is taken at frame 0 (``--frames`` renders the others).  Every renderer
    (tracer, raster preview, Mitsuba reference) prepares scenes through this.
    Raises UserError for a value outside :data:`LIMITS`.
    """
    if has_paths(scene):
        scene = scene_at(scene, 0)
    over = {
        k: v
        for k, v in dict(width=width, height=height, spp=spp, max_depth=max_depth).items()
        if v is not None
    }
    for k, v in over.items():
        lo, hi = LIMITS[k]
        if isinstance(v, numbers.Integral) and not isinstance(v, bool):
            v = over[k] = int(v)  # numpy's integers too
        if not isinstance(v, int) or isinstance(v, bool) or not lo <= v <= hi:
            raise UserError(
                f"{k} (--{k.replace('_', '-')}): expected an integer in [{lo}, {hi}], got {v!r}"
            )
    if adaptive is not None:
        if adaptive is not False and not isinstance(adaptive, Adaptive):
            raise UserError(
                "adaptive (--adaptive): expected raytrace.scene.model.Adaptive(threshold, "
                f"max_level), False or None, got {one_line(repr(adaptive), 80)}"
            )
        if (adaptive or None) != scene.render.adaptive:
            over["adaptive"] = adaptive or None
    if not over:
        return scene
    rs = replace(scene.render, **over)
    scene = replace(scene, render=rs)
    cam = scene.camera
    if cam.fov is not None or cam.view_height is not None:
        aspect = rs.width / rs.height
        _, _, ymin, ymax = cam.window
        scene = replace(
            scene, camera=replace(cam, window=(ymin * aspect, ymax * aspect, ymin, ymax))
        )
    return scene
