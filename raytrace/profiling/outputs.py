"""Writing a profile's files: the render as PNG, the two false-colour heatmaps, the EXR,
the HTML page and, last, the JSON document; the writing is the ``output`` stage."""

from __future__ import annotations

import time
from pathlib import Path

from ..files import json_text, one_commit, pending, write_text
from .measure import Profile, peak_rss
from .page import html_page, plots, png_data_uri


def image_paths(json_path=None, html_path=None) -> dict[str, Path]:
    """The PNGs written beside the HTML (or else the JSON): ``image``, ``rays``, ``depth``
    -> ``STEM.image.png`` ... ; empty without either."""
    base = Path(html_path) if html_path else Path(json_path) if json_path else None
    if base is None:
        return {}
    stem = base.with_suffix("")
    return {k: Path(f"{stem}.{k}.png") for k in ("image", "rays", "depth")}


@one_commit()  # the pictures, the page and the JSON: all new or all old
def write_outputs(prof: Profile, json_path=None, html_path=None, exr_path=None) -> dict:
    """Write the files asked for and return the document (``prof.doc``, updated).

    With ``html_path`` or ``json_path``, the render and the per-pixel AOVs go beside it
    (beside the HTML when both are given) as ``STEM.image.png``, ``STEM.rays.png`` (rays
    per pixel, viridis) and ``STEM.depth.png`` (deepest bounce, magma, 0 .. max_depth);
    ``exr_path`` (.exr or .png) gets the render as ``raytrace render -o`` writes it; the
    HTML page embeds everything.  Fills ``doc["files"]``, ``doc["stages"]["output"]`` and
    the memory figures; the JSON is written last (its own dump is not timed).  The paths
    are not checked here: the command checks them before rendering
    (``raytrace.cli.args.check_outputs``).
    """
    from ..film import write_heatmap, write_png, write_render

    t0 = time.perf_counter()
    doc, res = prof.doc, prof.result
    files = doc["files"]
    pngs = image_paths(json_path, html_path)
    if pngs:
        img, rays, depth = pngs["image"], pngs["rays"], pngs["depth"]
        write_png(img, res.image)
        write_heatmap(rays, res.aovs["rays"], "viridis")
        write_heatmap(
            depth, res.aovs["depth"], "magma", vmin=0, vmax=max(1, doc["scene"]["max_depth"])
        )
        files.update(image_png=str(img), rays_png=str(rays), depth_png=str(depth))
    if exr_path is not None:
        write_render(res, exr_path)
        files["exr"] = str(exr_path)
    if html_path is not None:
        files["html"] = str(html_path)
        if json_path is not None:
            files["json"] = str(json_path)
        figs = plots(doc, res)
        write_text(html_path, html_page(doc, figs, png_data_uri(pending(files["image_png"]))))
    doc["stages"]["output"] = time.perf_counter() - t0
    doc["total_seconds"] = sum(doc["stages"].values())
    doc["memory"]["peak_rss_bytes"] = peak_rss()
    doc["memory"]["peak_rss_after_stage"]["output"] = peak_rss()
    if json_path is not None:
        files["json"] = str(json_path)
        write_text(json_path, json_text(doc, indent=2) + "\n")
    return doc
