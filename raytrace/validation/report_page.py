"""The validation report as one self-contained HTML page: an image viewer per scene.

Everything is inline (``viewer.js`` and ``viewer.css`` beside this module, shipped in the
wheel and inlined at write time), so the page opens from ``file://`` with no server and no
network.  Each scene's linear HDR data travels in the page, compactly
(:func:`encode_scene_data`): ours, Mitsuba's mean and its variance (RGB each) and the
HDR-FLIP map as half floats, one plane after another with the low bytes of all values
before the high bytes (byte shuffling: the high bytes of a smooth image repeat, and zlib
then halves them), zlib level 9, base64; then one byte per pixel, the Z-test verdict of
:func:`raytrace.validation.compare.z_test`.  The browser decodes it with
``DecompressionStream`` and applies exposure (2^EV) and the sRGB transfer itself.

The convergence plots are inline SVG drawn here (no script needed to read them).
"""

from __future__ import annotations

import base64
import html
import json
import math
import zlib
from importlib import resources
from pathlib import Path
from statistics import NormalDist
from urllib.parse import quote

import numpy as np

from ..scene.table import is_number
from .compare import THRESHOLDS

#: The viewer's files, inlined into every page (package data: see pyproject.toml).
ASSETS = ("viewer.js", "viewer.css")
#: Planes per scene in the order the viewer reads them (each W x H half floats).
PLANES = ("ours.R", "ours.G", "ours.B", "ref.R", "ref.G", "ref.B", "var.R", "var.G", "var.B")
#: Relative error map and its percentile: the denominator of ``rel_mse`` (compare.py).
REL_EPS = 1e-2
AUTO_PERCENTILE = 99.5
HALF_MAX = 65504.0


def asset(name: str) -> str:
    """The text of one of :data:`ASSETS` (through importlib.resources: works from a wheel)."""
    return resources.files(__package__).joinpath(name).read_text(encoding="utf-8")


def _half(a: np.ndarray) -> np.ndarray:
    a = np.nan_to_num(np.asarray(a, np.float32), nan=0.0, posinf=HALF_MAX, neginf=-HALF_MAX)
    return np.clip(a, -HALF_MAX, HALF_MAX).astype("<f2")


def encode_scene_data(ours, ref, var, flip_map, ztest_ok) -> str:
    """The viewer's data for one scene (see the module docstring) as base64 text."""
    h, w = flip_map.shape
    planes = [np.moveaxis(_half(x[..., :3]), 2, 0) for x in (ours, ref, var)]
    halves = np.concatenate([*planes, _half(flip_map)[None]], axis=0).reshape(-1)
    shuffled = halves.view(np.uint8).reshape(-1, 2).T.reshape(-1)
    ok = np.asarray(ztest_ok, bool).reshape(h * w).astype(np.uint8)
    raw = shuffled.tobytes() + ok.tobytes()
    return base64.b64encode(zlib.compress(raw, 9)).decode("ascii")


def decode_scene_data(text: str, w: int, h: int) -> dict:
    """The inverse of :func:`encode_scene_data` (for tests and tools): float32 arrays."""
    raw = np.frombuffer(zlib.decompress(base64.b64decode(text)), np.uint8)
    n, p = w * h, len(PLANES) + 1
    halves = raw[: 2 * p * n].reshape(2, -1).T.copy().view("<f2").reshape(p, h, w)
    f = halves.astype(np.float32)
    return {
        "ours": np.moveaxis(f[0:3], 0, 2),
        "ref": np.moveaxis(f[3:6], 0, 2),
        "var": np.moveaxis(f[6:9], 0, 2),
        "flip": f[9],
        "ztest_ok": raw[2 * p * n :].reshape(h, w).astype(bool),
    }


def nice_ceil(x: float) -> float:
    """The smallest of 1, 2, 2.5, 5 times a power of ten that is >= ``x`` (x > 0)."""
    if not x > 0 or not math.isfinite(x):
        return 1.0
    e = math.floor(math.log10(x))
    for m in (1.0, 2.0, 2.5, 5.0, 10.0):
        v = m * 10.0**e
        if v >= x * (1 - 1e-12):
            return float(f"{v:.12g}")
    return 10.0 ** (e + 1)


def z_critical(pixels: int, alpha: float | None = None) -> float:
    """The |z| below which a pixel channel passes the Z-test: p = erfc(z / sqrt 2) > the
    Sidak-corrected level (compare.z_test)."""
    alpha = THRESHOLDS["z_alpha"] if alpha is None else alpha
    sidak = 1.0 - (1.0 - alpha) ** (1.0 / pixels)
    return -NormalDist().inv_cdf(sidak / 2.0)


def relative_error_map(ours, ref) -> np.ndarray:
    """(Y_ours - Y_ref) / sqrt(Y_ref^2 + 0.01): the signed, per-pixel root of ``rel_mse_Y``."""
    from ..colour import luminance

    yt = luminance(np.asarray(ours, np.float64)[..., :3])
    yr = luminance(np.asarray(ref, np.float64)[..., :3])
    return (yt - yr) / np.sqrt(yr * yr + REL_EPS)


def _lut_hex(name: str) -> str:
    from matplotlib import colormaps

    rgb = colormaps[name](np.arange(256))[:, :3]
    return bytes(np.round(rgb * 255).astype(np.uint8).reshape(-1)).hex()


def script_json(data) -> str:
    """``data`` as JSON text to put inside a ``<script>`` element: every ``<`` escaped
    (only strings hold one).  ``</script`` would end the element, and ``<!--`` followed
    by ``<script`` (a scene file named so, sweep 13) keeps the HTML parser from ending it
    at all: every viewer of the page stayed "Loading"."""
    from ..files import json_text

    return json_text(data, separators=(",", ":")).replace("<", "\\u003c")


def scene_payload(v) -> dict:
    """What the viewer needs for one validated scene ``v`` (a SceneValidation)."""
    h, w = v.ref.shape[:2]
    maps = v.metrics["maps"]
    fmap = np.asarray(maps["flip"], np.float32)
    rel = relative_error_map(v.ours, v.ref)
    zok = maps.get("ztest_ok")
    ref_spp = (v.ref_meta or {}).get("spp")
    var = v.ref_var if v.ref_var is not None else np.zeros_like(v.ref)
    fmax, rmax = float(fmap.max(initial=0.0)), float(np.abs(rel).max(initial=0.0))
    fp = float(np.percentile(fmap, AUTO_PERCENTILE))
    rp = float(np.percentile(np.abs(rel), AUTO_PERCENTILE))
    return {
        "name": v.scene_path.name,
        "w": int(w),
        "h": int(h),
        "test_spp": int(v.test_spp),
        "ref_spp": int(ref_spp) if ref_spp else None,
        "z_crit": z_critical(w * h) if zok is not None else None,
        "z_floor": THRESHOLDS["z_var_floor"],
        "scales": {
            "flip": {
                "auto": nice_ceil(fp),
                "full": 1.0,
                "max": fmax,
                "p": fp,
            },
            "rel": {
                "auto": nice_ceil(rp),
                "full": 1.0,
                "max": rmax,
                "p": rp,
            },
        },
        "data": encode_scene_data(
            v.ours, v.ref, var, fmap, zok if zok is not None else np.ones((h, w), bool)
        ),
    }


# ----------------------------------------------------------------------------- SVG plots
def _log_ticks(lo: float, hi: float) -> list[float]:
    a, b = math.floor(math.log10(lo)), math.ceil(math.log10(hi))
    return [10.0**k for k in range(a, b + 1)]


def _tick_label(v: float) -> str:
    if 1e-2 <= v < 1e5:
        return f"{v:g}"
    e = round(math.log10(v))
    m = v / 10.0**e
    return (f"{m:g}×" if abs(m - 1) > 1e-9 else "") + f"10<tspan dy='-5' font-size='9'>{e}</tspan>"


def loglog_svg(
    uid: str,
    title: str,
    desc: str,
    xlabel: str,
    ylabel: str,
    series: list[dict],
    xticks: list[float],
    hlines: list[dict] = (),
    width: int = 440,
    height: int = 300,
) -> str:
    """A log-log line plot as inline SVG.  ``series``: dicts with ``label``, ``colour``,
    ``points`` [(x, y)], ``markers`` (bool), ``dash`` (SVG dash array or "").  ``hlines``:
    dicts with ``y``, ``label``, ``colour``, ``dash``.  Non-positive values are left out."""
    ml, mr, mt = 64, 14, 28
    legend_rows = len(series) + len(hlines)
    mb = 46 + 16 * legend_rows
    pw, ph = width - ml - mr, height - mt - mb
    xs = [x for s in series for x, _ in s["points"] if x > 0] + list(xticks)
    ys = [y for s in series for _, y in s["points"] if y > 0] + [h["y"] for h in hlines]
    ys = [y for y in ys if y > 0 and math.isfinite(y)] or [1e-6, 1.0]
    x0, x1 = min(xs), max(xs)
    yt = _log_ticks(min(ys), max(ys))
    y0, y1 = yt[0], yt[-1] if yt[-1] > yt[0] else yt[0] * 10

    def px(x):
        return ml + pw * (math.log10(x) - math.log10(x0)) / max(math.log10(x1 / x0), 1e-9)

    def py(y):
        return mt + ph * (1 - (math.log10(y) - math.log10(y0)) / math.log10(y1 / y0))

    e = html.escape
    out = [
        f"<svg role='img' width='{width}' height='{height}'"
        f" viewBox='0 0 {width} {height}' aria-labelledby='{uid}-t {uid}-d'"
        " font-family='system-ui,sans-serif' font-size='11' fill='#1b1b1b'>",
        f"<title id='{uid}-t'>{e(title)}</title><desc id='{uid}-d'>{e(desc)}</desc>",
        f"<rect x='{ml}' y='{mt}' width='{pw}' height='{ph}' fill='#fff' stroke='#767676'/>",
        f"<text x='{ml}' y='16' font-size='12' font-weight='bold'>{e(title)}</text>",
    ]
    for t in yt:
        y = py(t)
        out.append(
            f"<line x1='{ml}' x2='{ml + pw}' y1='{y:.1f}' y2='{y:.1f}' stroke='#e2e2e2'/>"
            f"<text x='{ml - 5}' y='{y + 4:.1f}' text-anchor='end'>{_tick_label(t)}</text>"
        )
    for t in xticks:
        x = px(t)
        out.append(
            f"<line x1='{x:.1f}' x2='{x:.1f}' y1='{mt}' y2='{mt + ph}' stroke='#e2e2e2'/>"
            f"<text x='{x:.1f}' y='{mt + ph + 14}' text-anchor='middle'>{t:g}</text>"
        )
    out.append(
        f"<text x='{ml + pw / 2}' y='{mt + ph + 30}' text-anchor='middle'>{e(xlabel)}</text>"
        f"<text transform='translate(14 {mt + ph / 2}) rotate(-90)' text-anchor='middle'>"
        f"{e(ylabel)}</text>"
    )
    for h in hlines:
        if h["y"] > 0:
            y = py(h["y"])
            out.append(
                f"<line x1='{ml}' x2='{ml + pw}' y1='{y:.1f}' y2='{y:.1f}' "
                f"stroke='{h['colour']}' stroke-width='1.5' stroke-dasharray='{h['dash']}'/>"
            )
    for s in series:
        pts = [(px(x), py(y)) for x, y in s["points"] if x > 0 and y > 0 and math.isfinite(y)]
        if not pts:
            continue
        d = " ".join(f"{a:.1f},{b:.1f}" for a, b in pts)
        out.append(
            f"<polyline points='{d}' fill='none' stroke='{s['colour']}' stroke-width='2'"
            f" stroke-dasharray='{s.get('dash', '')}'/>"
        )
        if s.get("markers"):
            for (a, b), (x, y) in zip(pts, s["points"]):
                out.append(
                    f"<circle cx='{a:.1f}' cy='{b:.1f}' r='3.5' fill='{s['colour']}'>"
                    f"<title>{e(s['label'])}: {x:g}, {y:.3g}</title></circle>"
                )
    ly = mt + ph + 44
    for item in [*series, *hlines]:
        dash = item.get("dash", "")
        out.append(
            f"<line x1='{ml}' x2='{ml + 26}' y1='{ly - 4}' y2='{ly - 4}' "
            f"stroke='{item['colour']}' stroke-width='2' stroke-dasharray='{dash}'/>"
            f"<text x='{ml + 32}' y='{ly}'>{e(item['label'])}</text>"
        )
        ly += 16
    out.append("</svg>")
    return "".join(out)


def convergence_svg(uid: str, conv: dict) -> str:
    """Relative MSE against the reference versus samples per pixel: ours measured, Mitsuba's
    expected from the reference's per-sample variance, the reference's own floor and the
    pass threshold."""
    ref_spp = conv["ref_spp"]
    a, b = conv["mitsuba_per_sample"], conv["reference_floor"]
    top = max(ref_spp, max(s for s, *_ in conv["ours"]))
    xs = [2.0**k for k in range(0, int(math.log2(top)) + 1)]
    mits = [(s, a / s + b) for s in xs]
    ours = [(s, r) for s, r, *_ in conv["ours"]]
    xticks = [4.0**k for k in range(0, int(math.log(top, 4)) + 1)]
    if xticks[-1] < top:
        xticks.append(float(top))
    desc = (
        "ours measured: "
        + ", ".join(f"{s:g} spp {r:.3g}" for s, r in ours)
        + f"; Mitsuba expected: {a:.3g}/spp + {b:.3g}; pass threshold "
        + f"{THRESHOLDS['max_rel_mse']:g}"
    )
    return loglog_svg(
        uid,
        "Convergence: relative MSE against the reference",
        desc,
        "samples per pixel",
        "relative MSE",
        [
            {"label": "ours (measured)", "colour": "#1f5fa8", "points": ours, "markers": True},
            {
                "label": "Mitsuba (expected: per-sample variance / spp + floor)",
                "colour": "#b5470f",
                "points": mits,
            },
        ],
        xticks,
        [
            {
                "y": b,
                "label": f"the reference's own noise ({ref_spp} spp)",
                "colour": "#6b6b6b",
                "dash": "2 3",
            },
            {
                "y": THRESHOLDS["max_rel_mse"],
                "label": "pass threshold (max_rel_mse)",
                "colour": "#a11",
                "dash": "6 4",
            },
        ],
    )


def benchmark_svg(uid: str, entry: dict) -> str | None:
    """Mean HDR-FLIP versus spp from ``benchmarks/vs_mitsuba.py quality --json`` (one
    scene's entry: ``ours`` and ``mitsuba`` lists of [seconds, flip, spp])."""
    ours = [(float(p[2]), float(p[1])) for p in entry.get("ours", [])]
    mits = [(float(p[2]), float(p[1])) for p in entry.get("mitsuba", [])]
    if not ours and not mits:
        return None
    top = max(s for s, _ in ours + mits)
    xticks = [4.0**k for k in range(0, int(math.log(top, 4)) + 1)]
    size = entry.get("size") or ["?", "?"]
    desc = "; ".join(
        f"{n}: " + ", ".join(f"{s:g} spp {f:.3g}" for s, f in pts)
        for n, pts in (("ours", ours), ("Mitsuba", mits))
    )
    return loglog_svg(
        uid,
        f"Benchmark: mean HDR-FLIP at {size[0]}x{size[1]}",
        desc,
        "samples per pixel",
        "mean HDR-FLIP",
        [
            {"label": "ours", "colour": "#1f5fa8", "points": ours, "markers": True},
            {"label": "Mitsuba 3", "colour": "#b5470f", "points": mits, "markers": True},
        ],
        xticks,
    )


def benchmark_entries(benchmark) -> dict:
    """{scene file name: entry} from a vs_mitsuba.py JSON document (a dict or a path).
    Raises ValueError, saying what is wrong, for a document with no scene entry or an
    entry whose sweeps are not lists of [seconds, flip, spp] numbers."""
    if benchmark is None:
        return {}
    if not isinstance(benchmark, dict):
        benchmark = json.loads(Path(benchmark).read_text())
    out = {}
    for k, v in benchmark.items():
        if not (isinstance(v, dict) and ("ours" in v or "mitsuba" in v)):
            continue
        for side in ("ours", "mitsuba"):
            pts = v.get(side, [])
            ok = isinstance(pts, list) and all(
                isinstance(q, list) and len(q) == 3 and all(map(is_number, q)) and q[2] > 0
                for q in pts
            )
            if not ok:
                raise ValueError(f"{k}.{side}: expected a list of [seconds, flip, spp] numbers")
        out[Path(k).name] = v
    if not out:
        raise ValueError("no scene entry (an object with 'ours' / 'mitsuba' sweeps) in it")
    return out


# ----------------------------------------------------------------------------- the page
def _fmt(v) -> str:
    if v is None:
        return "–"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.4g}"
    return html.escape(str(v))


def _num(v) -> str:
    return "" if v is None or isinstance(v, bool) else repr(float(v))


_ROWS = [
    ("mean HDR-FLIP", "flip"),
    ("relative MSE", "rel_mse"),
    ("relative MSE (Y)", "rel_mse_Y"),
    ("MAE", "mae"),
    ("MAE (Y)", "mae_Y"),
    ("RMSE", "rmse"),
    ("RMSE (Y)", "rmse_Y"),
    ("PSNR (dB)", "psnr"),
    ("max error", "max_error"),
    ("Z-test pass fraction", "ztest_fraction"),
    ("Z-test failed pixels", "ztest_failed_pixels"),
]

_HELP = (
    "Keys act on the scene under the pointer or holding the focus: <kbd>1</kbd> ours, "
    "<kbd>2</kbd> Mitsuba, <kbd>3</kbd> error map, <kbd>f</kbd> flip between the last two, "
    "<kbd>s</kbd> side by side, <kbd>m</kbd> next error map, <kbd>+</kbd> / <kbd>-</kbd> "
    "zoom, <kbd>0</kbd> reset the view, <kbd>[</kbd> / <kbd>]</kbd> exposure &minus; / + "
    "0.5 EV. The wheel zooms about the pointer and dragging pans; the three images share one "
    "transform. Exposure and the sRGB transfer are applied here to the linear HDR data "
    "(half-float copies); hovering a pixel shows both values, the errors and the Z-test."
)


def _summary_table(results) -> str:
    cols = [
        ("scene", "str"),
        ("result", "str"),
        ("FLIP", "num"),
        ("rel. MSE", "num"),
        ("Z-test pass", "num"),
        ("Z-test failed px", "num"),
        ("ours (s)", "num"),
        ("Mitsuba (s)", "num"),
    ]
    head = "".join(
        f"<th scope='col'><button type='button' class='sort' data-type='{t}'>{c}</button></th>"
        for c, t in cols
    )
    rows = []
    for i, r in enumerate(results):
        name = html.escape(r.scene_path.name)
        res = "pass" if r.passed else "fail"
        m = r.metrics
        cells = [
            f"<td class='name' data-v='{name}'><a href='#{_anchor(results, i)}'>{name}</a></td>",
            f"<td class='{res}' data-v='{res}'>{res.upper()}</td>",
        ]
        for key in ("flip", "rel_mse", "ztest_fraction", "ztest_failed_pixels"):
            cells.append(f"<td data-v='{_num(m.get(key))}'>{_fmt(m.get(key))}</td>")
        cells.append(f"<td data-v='{_num(r.ours_seconds)}'>{r.ours_seconds:.2f}</td>")
        cells.append(f"<td data-v='{_num(r.ref_seconds)}'>{_fmt(r.ref_seconds)}</td>")
        rows.append(f"<tr data-result='{res}'>{''.join(cells)}</tr>")
    n = len(results)
    return (
        "<div class='tablecard'><div class='filters' role='group' aria-label='filter scenes'>"
        "<span>show</span>"
        "<button type='button' class='tb' data-filter='all' aria-pressed='true'>all</button>"
        "<button type='button' class='tb' data-filter='pass' aria-pressed='false'>passing"
        "</button>"
        "<button type='button' class='tb' data-filter='fail' aria-pressed='false'>failing"
        "</button>"
        f"<span id='filter-count' aria-live='polite'>showing {n} of {n} scenes</span></div>"
        "<table id='summary-table'><caption class='visually-hidden'>Scenes and their "
        "metrics; the column headers sort</caption>"
        f"<thead><tr>{head}</tr></thead><tbody>{''.join(rows)}</tbody></table></div>"
    )


def _anchor(results, i: int) -> str:
    """A scene's section id: its file name (as the earlier report), made unique."""
    name = results[i].scene_path.name
    same = [j for j, r in enumerate(results) if r.scene_path.name == name]
    return html.escape(name if same[0] == i else f"{name}-{same.index(i) + 1}")


def _viewer(r, i: int, k: int, im: dict) -> str:
    """The viewer block of the k-th viewer (payload index), scene i."""
    name = html.escape(r.scene_path.name)
    meta = r.ref_meta or {}
    errmaps = "".join(
        f"<option value='{v}'>{t}</option>"
        for v, t in (("flip", "HDR-FLIP"), ("rel", "relative error"), ("z", "Z-test"))
    )
    panes = "".join(
        f"<figure class='pane' data-pane='{v}'{'' if v == 'ours' else ' hidden'}>"
        f"<canvas data-pane='{v}' role='img' aria-label='{name}: {html.escape(lbl)}'></canvas>"
        f"<figcaption data-pane='{v}'>{html.escape(cap)}</figcaption></figure>"
        for v, lbl, cap in (
            ("ours", "ours", f"ours ({r.test_spp} spp, {r.ours_seconds:.2f} s)"),
            (
                "ref",
                "Mitsuba 3",
                f"Mitsuba 3 ({_fmt(meta.get('spp'))} spp, {_fmt(r.ref_seconds)} s)",
            ),
            ("err", "error map", "HDR-FLIP error map"),
        )
    )
    static = "".join(
        f"<img src='{html.escape(quote(im[key]))}' alt='{name}: {alt}'>"
        for key, alt in (("ours", "ours"), ("ref", "Mitsuba 3"), ("flip", "HDR-FLIP map"))
        if key in im
    )
    return (
        "<div class='viewer'>"
        f"<div class='toolbar' role='group' aria-label='{name} viewer controls'>"
        "<div class='group' role='group' aria-label='image shown'>"
        "<button type='button' class='tb' data-view='ours' aria-pressed='true' "
        "aria-keyshortcuts='1'>1 ours</button>"
        "<button type='button' class='tb' data-view='ref' aria-pressed='false' "
        "aria-keyshortcuts='2'>2 Mitsuba</button>"
        "<button type='button' class='tb' data-view='err' aria-pressed='false' "
        "aria-keyshortcuts='3'>3 error</button>"
        "<button type='button' class='tb' data-ctl='flip' aria-keyshortcuts='f'>"
        "flip last two (f)</button></div>"
        f"<label>error map <select data-ctl='errmap'>{errmaps}</select></label>"
        "<label>scale <select data-ctl='scale'><option value='auto'>auto (99.5th percentile)"
        "</option><option value='full'>full range</option></select></label>"
        "<span><label>exposure <input type='range' data-ctl='ev' min='-10' max='10' "
        "step='0.25' value='0'></label> <output data-ctl='ev'>+0.00 EV</output></span>"
        "<div class='group' role='group' aria-label='view'>"
        "<button type='button' class='tb' data-ctl='zoomout' aria-label='zoom out' "
        "aria-keyshortcuts='-'>&minus;</button>"
        "<button type='button' class='tb' data-ctl='zoomin' aria-label='zoom in' "
        "aria-keyshortcuts='+'>+</button>"
        "<button type='button' class='tb' data-ctl='reset' aria-keyshortcuts='0'>reset view"
        "</button>"
        "<button type='button' class='tb' data-ctl='side' aria-pressed='false' "
        "aria-keyshortcuts='s'>side by side (s)</button></div></div>"
        "<span class='status-live visually-hidden' aria-live='polite'></span>"
        f"<div class='panes'>{panes}</div>"
        "<div class='colourbar'><span class='bar'>"
        "<canvas role='img' aria-label='colour bar'></canvas>"
        "<span class='ticks'><span></span><span></span><span></span></span></span>"
        "<span class='zlegend' hidden><span class='swatch' style='background:#ff20a0'></span>"
        "fails <span class='swatch' style='background:#777'></span>passes (the reference, "
        "dimmed)</span><span class='cb-title'></span></div>"
        "<p class='readout'>Loading the image data…</p>"
        f"<noscript><p class='note'>The viewer needs JavaScript; the images as PNG files:</p>"
        f"{static}</noscript></div>"
    )


def _metrics_table(r) -> str:
    rows = "".join(
        f"<tr><th scope='row'>{label}</th><td>{_fmt(r.metrics.get(key))}</td></tr>"
        for label, key in _ROWS
    )
    zt = r.metrics.get("ztest_pass")
    zcls = "pass" if zt else "fail"
    fails = html.escape("; ".join(r.metrics.get("failures", [])) or "none")
    return (
        f"<table class='metrics'><tr><th scope='col'>metric</th><th scope='col'>value</th>"
        f"</tr>{rows}<tr><th scope='row'>Z-test</th><td class='{zcls}'>{_fmt(zt)}</td></tr>"
        f"<tr><th scope='row'>failures</th><td>{fails}</td></tr></table>"
    )


def page(results, images: dict, benchmark=None) -> str:
    """The report page for ``results`` (SceneValidation list); ``images`` maps scene names
    to the PNG files written beside the page (the no-script fallback); ``benchmark``: a
    ``benchmarks/vs_mitsuba.py quality --json`` document (dict or path), optional."""
    from ..colour import YIQ_FROM_RGB

    bench = benchmark_entries(benchmark)
    n_pass = sum(r.passed for r in results)
    n = len(results)
    cls = "allpass" if n_pass == n else "somefail"
    t = THRESHOLDS
    parts = [
        "<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>"
        "<meta name='viewport' content='width=device-width, initial-scale=1'>"
        "<title>raytrace validation report</title>",
        f"<style>{asset('viewer.css')}</style></head><body>",
        "<h1>Validation against Mitsuba 3</h1>",
        f"<div class='summary {cls}' id='summary'>{n_pass} of {n} scenes pass "
        f"(thresholds: mean HDR-FLIP &le; {t['max_flip']}, relative MSE &le; "
        f"{t['max_rel_mse']}, Mitsuba Z-test at &alpha; = {t['z_alpha']} (Šidák), "
        f"&ge; {100 * t['z_pass_fraction']:.2f} % of pixels; ours at "
        f"{t['test_spp']} spp)</div>",
        f"<p class='help'>{_HELP}</p>",
        _summary_table(results),
    ]
    payload = []
    for i, r in enumerate(results):
        name = html.escape(r.scene_path.name)
        res = "pass" if r.passed else "fail"
        anchor = _anchor(results, i)
        head = f"<h2 id='h-{i}'>{name} <span class='badge {res}'>{res.upper()}</span></h2>"
        if r.error or (r.viewer is None and r.ours is None):
            parts.append(
                f"<section class='scene' id='{anchor}' data-result='{res}' "
                f"aria-labelledby='h-{i}'>{head}"
                f"<p class='fail'>{html.escape(r.error or 'not validated')}</p></section>"
            )
            continue
        k = len(payload)
        payload.append(r.viewer if r.viewer is not None else scene_payload(r))
        meta = r.ref_meta or {}
        stale = (
            " <span class='stale'>"
            "(reference is STALE: the scene changed since it was rendered)</span>"
            if r.status == "stale"
            else ""
        )
        lower = [_metrics_table(r)]
        if r.convergence:
            c = r.convergence
            lower.append(
                f"<figure class='conv'>{convergence_svg(f'conv-{i}', c)}<figcaption>Ours: "
                f"renders at {', '.join(str(s) for s, *_ in c['ours'])} spp against the "
                f"reference ({c['seconds']:.3g} s for the extra renders). Mitsuba: the expected "
                "relative MSE of an independent render at s spp against this reference, "
                "from the reference's variance image (per-sample variance / s + the "
                "reference's own variance).</figcaption></figure>"
            )
        if r.scene_path.name in bench:
            svg = benchmark_svg(f"bench-{i}", bench[r.scene_path.name])
            if svg:
                lower.append(
                    f"<figure class='conv'>{svg}<figcaption>From benchmarks/vs_mitsuba.py "
                    "quality (each renderer at each spp against a high-spp Mitsuba "
                    "reference of its own).</figcaption></figure>"
                )
        parts.append(
            f"<section class='scene' id='{anchor}' data-index='{k}' data-result='{res}' "
            f"aria-labelledby='h-{i}'>{head}"
            f"<p class='ref'>reference: {html.escape(str(r.ref_path))} — "
            f"Mitsuba {_fmt(meta.get('mitsuba_version'))}, "
            f"{_fmt(meta.get('variant'))}, {_fmt(meta.get('spp'))} spp, "
            f"{_fmt(meta.get('width'))}x{_fmt(meta.get('height'))}{stale}</p>"
            f"{_viewer(r, i, k, images.get(r.scene_path.name, {}))}"
            f"<div class='lower'>{''.join(lower)}</div></section>"
        )
    data = {
        "luts": {"magma": _lut_hex("magma"), "diverging": _lut_hex("RdBu_r")},
        "luma": [float(x) for x in YIQ_FROM_RGB[0]],
        "scenes": payload,
    }
    js = asset("viewer.js")
    assert "</script" not in js.lower()
    parts.append(f"<script type='application/json' id='rt-data'>{script_json(data)}</script>")
    parts.append(f"<script>{js}</script></body></html>")
    return "\n".join(parts)
