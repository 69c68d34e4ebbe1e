"""Validation of scenes against their Mitsuba references, and the HTML report.

:func:`validate_scene` renders one scene with our tracer at its reference's resolution
(``THRESHOLDS["test_spp"]`` samples per pixel) and compares it with the reference, and,
when asked, renders it at a few lower sample counts for the convergence plot;
:func:`write_report` does that for many scenes and writes ``index.html`` (an image viewer
per scene with the linear HDR data inline: :mod:`.report_page`), ``metrics.json`` and
PNGs beside it (the page's no-script fallback).  The page is self-contained: no server,
no network, no external CSS or JS.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import SceneError, UserError
from ..files import json_text, one_commit, write_text
from ..film import write_heatmap
from .compare import THRESHOLDS, compare_images, json_metrics, read_linear, read_variance
from .report_page import page, scene_payload

#: Our sample counts for the convergence plot, besides the validation's own ``test_spp``.
CONVERGENCE_SPP = (1, 4, 16)


class ReferenceUnusable(UserError):
    """A reference whose files exist but cannot be used: an EXR or variance that does not
    read as radiance (junk, other channels, NaN), or files that are not the reference
    their sidecar describes.  The user's to mend (``raytrace reference --force``), as
    ``reference`` refuses them: ``report`` exits 2, not 1 (sweep 17: such a reference was
    a failed comparison, a regression to the reader, with nothing on stderr)."""


@dataclass
class SceneValidation:
    scene_path: Path
    ref_path: Path
    status: str  #: reference status: ok | stale | missing
    metrics: dict = field(default_factory=dict)
    ours: np.ndarray | None = None
    ref: np.ndarray | None = None
    ours_seconds: float = 0.0
    ref_seconds: float | None = None
    ref_meta: dict | None = None
    error: str | None = None
    ref_var: np.ndarray | None = None  #: variance of the reference mean (NAME.var.exr)
    test_spp: int = 0  #: our samples per pixel
    #: {"ours": [[spp, rel_mse, seconds]], "mitsuba_per_sample", "reference_floor",
    #: "ref_spp", "seconds"}: see :func:`validate_scene`
    convergence: dict | None = None
    #: the page viewer's data (:func:`raytrace.validation.report_page.scene_payload`),
    #: made by :func:`write_report` once the scene's pictures are written; the images and
    #: maps are then dropped (a report of 200 scenes held them all: 726 MB at 160x120)
    viewer: dict | None = None
    #: the error is the scene's own (a SceneError: it cannot be read or built) or its
    #: reference's (:class:`ReferenceUnusable`), a user's mistake (the report exits 2),
    #: not a failed check
    mistake: bool = False

    @property
    def passed(self) -> bool:
        return self.error is None and bool(self.metrics.get("passed"))


def _rel_mse(test, ref) -> float:
    """compare.py's relative MSE: mean((t - r)^2 / (r^2 + 1e-2)) over pixels and channels."""
    d = np.nan_to_num(np.asarray(test, np.float64)[..., :3]) - ref
    return float(np.mean(d * d / (np.asarray(ref, np.float64) ** 2 + 1e-2)))


def expected_reference_error(ref, ref_var, ref_spp: int) -> dict:
    """Mitsuba's expected relative MSE against this reference at s spp is
    ``mitsuba_per_sample / s + reference_floor``: an independent render at s spp has
    variance (per-sample variance) / s = ref_var * ref_spp / s, and the reference's own
    variance ref_var adds to it (both divided by ref^2 + 1e-2 as in the relative MSE)."""
    den = np.asarray(ref, np.float64)[..., :3] ** 2 + 1e-2
    v = np.asarray(ref_var, np.float64)[..., :3]
    return {
        "mitsuba_per_sample": float(np.mean(v * ref_spp / den)),
        "reference_floor": float(np.mean(v / den)),
        "ref_spp": int(ref_spp),
    }


def validate_scene(
    scene_or_path,
    ref_exr,
    test_spp: int | None = None,
    convergence_spp: tuple[int, ...] = (),
) -> SceneValidation:
    """Render ``scene`` at the reference's size and compare.  A missing reference raises.

    ``convergence_spp``: also render at these sample counts (sharing the prepared scene)
    and fill ``convergence`` with their relative MSE against the reference."""
    from ..renderer import Prepared, render
    from ..scene import Scene, load_scene
    from ..scene.settings import with_settings
    from .reference import incomplete_reference, read_sidecar, reference_status, sidecar_paths

    scene = scene_or_path if isinstance(scene_or_path, Scene) else load_scene(Path(scene_or_path))
    ref_exr = Path(ref_exr)
    status = reference_status(scene, ref_exr)
    if status == "missing":
        raise UserError(
            f"{scene.path.name}: no reference at {ref_exr} (run: raytrace reference {scene.path})"
        )
    # refused as compare refuses them: no EXR, NaN or Inf (film.write_image needs C order)
    var_p, _ = sidecar_paths(ref_exr)
    try:
        ref = np.ascontiguousarray(read_linear(ref_exr, "reference"))
        ref_var = read_variance(var_p, ref_exr, ref)
    except UserError as e:
        raise ReferenceUnusable(str(e)) from None
    if ref_var is None:  # (reference_status said it is there: removed since)
        raise UserError(f"{var_p}: the reference's variance is missing")
    if status == "mismatched":  # (after the checks of the pictures, which say more)
        raise ReferenceUnusable(incomplete_reference(ref_exr) or f"{ref_exr}: not one reference")
    meta = read_sidecar(ref_exr) or {}
    h, w = ref.shape[:2]
    spp = test_spp or THRESHOLDS["test_spp"]
    t0 = time.perf_counter()
    # geometry and Embree do not depend on the image size; an animated scene is rendered at
    # frame 0 (as render and the reference do), so prepare that frame, not the path-less one
    scene = with_settings(scene)
    prep = Prepared(scene)
    t_prep = time.perf_counter() - t0
    res = render(scene, width=w, height=h, spp=spp, prepared=prep)
    # the scene's preparation and the render, less compiling or loading its kernel (a
    # cold kernel cache had put 9.9 s on a 1x1 scene)
    secs = t_prep + res.seconds - res.timings.get("compile", 0.0)
    m = compare_images(res.image, ref, ref_var, test_spp=spp, ref_spp=meta.get("spp"))
    conv = None
    if convergence_spp and meta.get("spp"):
        t1 = time.perf_counter()
        pts = [[spp, m["rel_mse"], secs]]
        for s in sorted(set(convergence_spp) - {spp}):
            t2 = time.perf_counter()
            img = render(scene, width=w, height=h, spp=s, prepared=prep).image
            pts.append([s, _rel_mse(img, ref), time.perf_counter() - t2])
        conv = {
            "ours": sorted(pts),
            **expected_reference_error(ref, ref_var, meta["spp"]),
            "seconds": time.perf_counter() - t1,
        }
    return SceneValidation(
        scene.path,
        ref_exr,
        status,
        m,
        res.image,
        ref,
        secs,
        meta.get("seconds"),
        meta,
        ref_var=ref_var,
        test_spp=spp,
        convergence=conv,
    )


def report_images(scene_path) -> dict[str, str]:
    """File names of a scene's three report images: ours, the reference, the FLIP map."""
    stem = Path(scene_path).stem
    return {"ours": f"{stem}.ours.png", "ref": f"{stem}.ref.png", "flip": f"{stem}.flip.png"}


def write_report(
    scene_paths,
    out_dir,
    refs_dir="refs",
    render_missing: bool = True,
    spp: int | None = None,
    variant: str = "auto",
    convergence_spp: tuple[int, ...] = CONVERGENCE_SPP,
    benchmark=None,
    keep_images: bool = False,
) -> list[SceneValidation]:
    """Validate every scene (rendering missing references into ``refs_dir``) and write
    ``out_dir/index.html`` plus PNGs and ``metrics.json``.

    The results hold each scene's images and error maps (``ours``, ``ref``, ``ref_var``,
    ``metrics["maps"]``) only with ``keep_images``: otherwise they are dropped once the
    scene's pictures and viewer data are made, so that memory does not grow with the
    number of scenes by their full images.

    ``convergence_spp``: our extra sample counts for the convergence plots (``()``: none).
    ``benchmark``: a ``benchmarks/vs_mitsuba.py quality --json`` document (dict or path)
    whose scenes get a second plot (mean FLIP against spp of both renderers)."""
    from ..film import write_png
    from ..scene import load_scene
    from .reference import (
        REF_SPP,
        default_ref_path,
        incomplete_reference,
        reference_status,
        write_reference,
    )

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    results, images = [], {}
    for sp in scene_paths:
        sp = Path(sp)
        ref = default_ref_path(sp, refs_dir)
        try:
            scene = load_scene(sp)
            if reference_status(scene, ref) == "missing" and render_missing:
                why = incomplete_reference(ref)  # some of its files: not ours to replace
                if why is not None:
                    raise UserError(f"{why}; raytrace reference --force {sp} replaces it")
                write_reference(scene, ref, spp=spp or REF_SPP, variant=variant, force=True)
            v = validate_scene(scene, ref, convergence_spp=convergence_spp)
        except UserError as e:
            mistake = isinstance(e, SceneError | ReferenceUnusable)
            v = SceneValidation(sp, ref, "missing", error=str(e), mistake=mistake)
            results.append(v)
            continue
        im = report_images(sp)
        with one_commit():  # a scene's three pictures (a reference made above is in place)
            write_png(out_dir / im["ours"], v.ours)
            write_png(out_dir / im["ref"], v.ref)
            write_heatmap(out_dir / im["flip"], v.metrics["maps"]["flip"], "magma", 0.0, 1.0)
        images[sp.name] = im
        v.viewer = scene_payload(v)  # (compressed half floats: the arrays are let go)
        if not keep_images:
            v.ours = v.ref = v.ref_var = None
            v.metrics.pop("maps", None)
        results.append(v)
    with one_commit():  # the page and its metrics: both new or both old
        write_text(out_dir / "index.html", page(results, images, benchmark))
        summary = {
            r.scene_path.name: {
                "passed": r.passed,
                "error": r.error,
                "reference_status": r.status,
                "ours_seconds": r.ours_seconds,
                "mitsuba_seconds": r.ref_seconds,
                "convergence": r.convergence,
                **json_metrics(r.metrics),
            }
            for r in results
        }
        write_text(out_dir / "metrics.json", json_text(summary, indent=2))
    return results
