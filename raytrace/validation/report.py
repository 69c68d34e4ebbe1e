"""Validation of scenes against their Mitsuba references, and the HTML report.

:func:`validate_scene` renders one scene with our tracer at its reference's resolution
(``THRESHOLDS["test_spp"]`` samples per pixel) and compares it with the reference;
:func:`write_report` does that for many scenes and writes ``index.html`` with PNGs
beside it: self-contained (no server, no network, no external CSS or JS).
"""

from __future__ import annotations

import html
import json
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import UserError
from ..files import write_text
from ..film import write_heatmap
from .compare import THRESHOLDS, compare_images, json_metrics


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

    @property
    def passed(self) -> bool:
        return self.error is None and bool(self.metrics.get("passed"))


def validate_scene(scene_or_path, ref_exr, test_spp: int | None = None) -> SceneValidation:
    """Render ``scene`` at the reference's size and compare.  A missing reference raises."""
    from ..film import read_rgb
    from ..renderer import render
    from ..scene import Scene, load_scene
    from .reference import read_sidecar, reference_status, sidecar_paths

    scene = scene_or_path if isinstance(scene_or_path, Scene) else load_scene(Path(scene_or_path))
    ref_exr = Path(ref_exr)
    status = reference_status(scene, ref_exr)
    if status == "missing":
        raise UserError(
            f"{scene.path.name}: no reference at {ref_exr} (run: raytrace reference {scene.path})"
        )
    ref = np.ascontiguousarray(read_rgb(ref_exr))  # film.write_image needs C-contiguous input
    var_p, _ = sidecar_paths(ref_exr)
    ref_var = read_rgb(var_p)
    meta = read_sidecar(ref_exr) or {}
    h, w = ref.shape[:2]
    spp = test_spp or THRESHOLDS["test_spp"]
    t0 = time.perf_counter()
    res = render(scene, width=w, height=h, spp=spp)
    secs = time.perf_counter() - t0
    m = compare_images(res.image, ref, ref_var, test_spp=spp, ref_spp=meta.get("spp"))
    return SceneValidation(
        scene.path, ref_exr, status, m, res.image, ref, secs, meta.get("seconds"), meta
    )


_CSS = """
body{font-family:system-ui,sans-serif;margin:24px;background:#fafafa;color:#222}
h1{margin:0 0 8px}.summary{font-size:1.2em;padding:10px;border-radius:6px;margin-bottom:18px}
.allpass{background:#d9f2d9}.somefail{background:#f7d4d4}
section{background:#fff;border:1px solid #ddd;border-radius:6px;padding:12px;margin-bottom:18px}
.imgs{display:flex;gap:12px;flex-wrap:wrap}.imgs figure{margin:0}
.imgs img{width:320px;image-rendering:pixelated;border:1px solid #ccc}
figcaption{text-align:center;font-size:.9em}
table{border-collapse:collapse;margin-top:8px}
td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}
th{text-align:left;background:#f0f0f0}.pass{background:#c8ecc8;font-weight:bold}
.fail{background:#f4c0c0;font-weight:bold}.stale{color:#a60}
"""


def _fmt(v) -> str:
    if v is None:
        return "–"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.4g}"
    return html.escape(str(v))


_ROWS = [
    ("mean HDR-FLIP", "flip", "max_flip"),
    ("relative MSE", "rel_mse", None),
    ("relative MSE (Y)", "rel_mse_Y", None),
    ("MAE", "mae", None),
    ("MAE (Y)", "mae_Y", None),
    ("RMSE", "rmse", None),
    ("RMSE (Y)", "rmse_Y", None),
    ("PSNR (dB)", "psnr", None),
    ("max error", "max_error", None),
    ("Z-test pass fraction", "ztest_fraction", None),
    ("Z-test failed pixels", "ztest_failed_pixels", None),
]


def render_html(results: list[SceneValidation], out_dir: Path, images: dict) -> str:
    n_pass = sum(r.passed for r in results)
    n = len(results)
    cls = "allpass" if n_pass == n else "somefail"
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'>"
        "<title>raytrace validation report</title>",
        f"<style>{_CSS}</style></head><body><h1>Validation against Mitsuba 3</h1>",
        f"<div class='summary {cls}' id='summary'>{n_pass} of {n} scenes pass "
        f"(thresholds: mean HDR-FLIP &le; {THRESHOLDS['max_flip']}, relative MSE &le; "
        f"{THRESHOLDS['max_rel_mse']}, "
        f"Mitsuba Z-test at &alpha; = {THRESHOLDS['z_alpha']} (Šidák), "
        f"&ge; {100 * THRESHOLDS['z_pass_fraction']:.2f} % of pixels; ours at "
        f"{THRESHOLDS['test_spp']} spp)</div>",
        "<table><tr><th>scene</th><th>result</th><th>FLIP</th><th>rel. MSE</th><th>Z-test</th>"
        "<th>ours (s)</th><th>Mitsuba (s)</th></tr>",
    ]
    for r in results:
        name = html.escape(r.scene_path.name)
        res = "pass" if r.passed else "fail"
        m = r.metrics
        parts.append(
            f"<tr><td style='text-align:left'><a href='#{name}'>{name}</a></td>"
            f"<td class='{res}'>{res.upper()}</td><td>{_fmt(m.get('flip'))}</td>"
            f"<td>{_fmt(m.get('rel_mse'))}</td><td>{_fmt(m.get('ztest_fraction'))}</td>"
            f"<td>{r.ours_seconds:.2f}</td><td>{_fmt(r.ref_seconds)}</td></tr>"
        )
    parts.append("</table>")
    for r in results:
        name = html.escape(r.scene_path.name)
        res = "pass" if r.passed else "fail"
        parts.append(
            f"<section id='{name}'><h2>{name} <span class='{res}'>{res.upper()}</span></h2>"
        )
        if r.error:
            parts.append(f"<p class='fail'>{html.escape(r.error)}</p></section>")
            continue
        meta = r.ref_meta or {}
        stale = (
            " <span class='stale'>"
            "(reference is STALE: the scene changed since it was rendered)</span>"
            if r.status == "stale"
            else ""
        )
        parts.append(
            f"<p>reference: {html.escape(str(r.ref_path))} — "
            f"Mitsuba {_fmt(meta.get('mitsuba_version'))}, "
            f"{_fmt(meta.get('variant'))}, {_fmt(meta.get('spp'))} spp, "
            f"{_fmt(meta.get('width'))}x{_fmt(meta.get('height'))}{stale}</p>"
        )
        im = images[r.scene_path.name]
        parts.append("<div class='imgs'>")
        for key, cap in (
            ("ours", f"ours ({r.ours_seconds:.2f} s)"),
            ("ref", f"Mitsuba 3 ({_fmt(r.ref_seconds)} s)"),
            ("flip", "HDR-FLIP error"),
        ):
            parts.append(
                f"<figure><img src='{html.escape(im[key])}' alt='{key}'>"
                f"<figcaption>{html.escape(cap)}</figcaption></figure>"
            )
        parts.append("</div><table><tr><th>metric</th><th>value</th></tr>")
        for label, key, _ in _ROWS:
            parts.append(f"<tr><th>{label}</th><td>{_fmt(r.metrics.get(key))}</td></tr>")
        zt = r.metrics.get("ztest_pass")
        parts.append(
            f"<tr><th>Z-test</th><td class='{'pass' if zt else 'fail'}'>{_fmt(zt)}</td></tr>"
        )
        fails = "; ".join(r.metrics.get("failures", [])) or "none"
        parts.append(f"<tr><th>failures</th><td>{html.escape(fails)}</td></tr></table></section>")
    parts.append("</body></html>")
    return "\n".join(parts)


def write_report(
    scene_paths,
    out_dir,
    refs_dir="refs",
    render_missing: bool = True,
    spp: int | None = None,
    variant: str = "auto",
) -> list[SceneValidation]:
    """Validate every scene (rendering missing references into ``refs_dir``) and write
    ``out_dir/index.html`` plus PNGs and ``metrics.json``."""
    from ..film import write_png
    from ..scene import load_scene
    from .reference import REF_SPP, default_ref_path, reference_status, write_reference

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    results, images = [], {}
    for sp in scene_paths:
        sp = Path(sp)
        ref = default_ref_path(sp, refs_dir)
        try:
            scene = load_scene(sp)
            if reference_status(scene, ref) == "missing" and render_missing:
                write_reference(scene, ref, spp=spp or REF_SPP, variant=variant, force=True)
            v = validate_scene(scene, ref)
        except UserError as e:
            v = SceneValidation(sp, ref, "missing", error=str(e))
            results.append(v)
            continue
        stem = sp.stem
        im = {"ours": f"{stem}.ours.png", "ref": f"{stem}.ref.png", "flip": f"{stem}.flip.png"}
        write_png(out_dir / im["ours"], v.ours)
        write_png(out_dir / im["ref"], v.ref)
        write_heatmap(out_dir / im["flip"], v.metrics["maps"]["flip"], "magma", 0.0, 1.0)
        images[sp.name] = im
        results.append(v)
    write_text(out_dir / "index.html", render_html(results, out_dir, images))
    summary = {
        r.scene_path.name: {
            "passed": r.passed,
            "error": r.error,
            "reference_status": r.status,
            "ours_seconds": r.ours_seconds,
            "mitsuba_seconds": r.ref_seconds,
            **json_metrics(r.metrics),
        }
        for r in results
    }
    write_text(out_dir / "metrics.json", json.dumps(summary, indent=2, default=float))
    return results
