"""Performance profile of one render: ``raytrace profile SCENE.toml [--json] [--html]``.

:func:`profile_scene` renders the scene with the kernels' per-depth counters on
(``render(..., profile=True)``) and once plainly (for the time), and reports, in a JSON document whose layout is
:data:`SCHEMA` (documented in docs/profile-schema.md, version :data:`SCHEMA_VERSION`):

* wall time per stage: ``import`` (numba, Embree and the renderer's modules, when not
  already loaded), ``scene_load`` (TOML parse + validation), ``geometry``
  (tessellation, flat arrays), ``accel`` (Embree scene build), ``compile`` (numba
  compile, or load from numba's on-disk cache: ``kernel_cache`` says which),
  ``render`` (the kernels), ``output`` (writing the PNGs / EXR / HTML asked for; the JSON
  dump itself is not included, it is written last);
* peak memory: the process's peak RSS (``resource.getrusage``) after every stage, and the
  peak of Python-side allocations (``tracemalloc``, which also sees numpy buffers
  allocated from Python, but not numba's own allocations inside kernels), measured on a
  second, identical geometry build + render, since tracing slows the timed stages;
* rays by kind (camera, shadow, reflection, refraction) and by tree depth, and the
  branches the weight cutoff pruned (``config.WEIGHT_CUTOFF``), at the depth they would
  have had;
* rays/s overall (all rays / render seconds) and per kind (rays of that kind / render
  seconds: each kind's share of the rate; the renderer does not time kinds apart).  The
  render stage is timed on a plain render: counting rays by depth is a separately
  compiled kernel variant (see ``whitted.KernelVariant``), up to ~13 % slower
  (benchmarks/profile_overhead.py), which traces the same rays and makes the same image;
  it gives the counts, and its compile time is added to the compile stage;
* the share of render time spent inside Embree.  Method: every ray the render traced is
  recorded (a second, identical render with ``record=``), then the recorded rays are
  traced again by :func:`raytrace.integrators.whitted.replay_embree` -- Embree alone, the
  same closest-hit / occlusion queries, same threads, no shading, no ray generation --
  best of ``repeat`` runs.  ``embree.share_of_render = replay seconds / render seconds``;
  the rest (``shading_share``) is everything else the kernels do: camera rays, the ray
  stack, shading, Fresnel.  The replay is an estimate: it runs the rays in
  the renderer's order (row by row) but without the shading between them, so caches
  are warmer than inside the renderer, and back-face-culled objects cost the renderer
  extra intersect calls that the replay does not make; both make the share a lower bound
  of the real time in Embree.  Embree-alone rays/s per kind come from replaying each
  kind's rays separately.
* per-pixel AOVs ``rays`` (rays traced per pixel, all samples) and ``depth`` (deepest
  bounce) as false-colour PNGs (matplotlib colormaps), and an HTML page with a stage bar
  chart, rays per depth and the heatmaps (images embedded as data URIs: the page is one
  self-contained file, no network).
"""

from __future__ import annotations

import base64
import datetime as _dt
import io
import json
import os
import platform
import resource
import time
import tracemalloc
from pathlib import Path

import numpy as np

from . import __version__
from .errors import UserError

SCHEMA_VERSION = 1
KINDS = ("camera", "shadow", "reflection", "refraction")
STAGES = ("import", "scene_load", "geometry", "accel", "compile", "render", "output")

_num = {"type": "number", "minimum": 0}
_int = {"type": "integer", "minimum": 0}
_kinds_int = {"type": "object", "required": list(KINDS), "additionalProperties": False,
              "properties": {k: _int for k in KINDS}}
_kinds_num = {"type": "object", "required": list(KINDS), "additionalProperties": False,
              "properties": {k: _num for k in KINDS}}
_str_or_null = {"type": ["string", "null"]}

#: JSON Schema (draft 2020-12 subset: type, properties, required, additionalProperties,
#: items, minimum, enum, const) of the profile document.  :func:`validate` checks it
#: without third-party packages.  Times in seconds, memory in bytes.
SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": "raytrace profile",
    "type": "object",
    "required": ["schema_version", "tool", "created", "scene", "machine", "stages",
                 "total_seconds", "kernel_cache", "memory", "rays", "throughput", "embree",
                 "aovs", "files"],
    "additionalProperties": False,
    "properties": {
        "schema_version": {"const": SCHEMA_VERSION},
        "tool": {"type": "string"},
        "created": {"type": "string"},
        "scene": {
            "type": "object", "additionalProperties": False,
            "required": ["path", "sha256", "width", "height", "spp", "max_depth", "objects",
                         "triangles", "spheres", "lights"],
            "properties": {"path": {"type": "string"}, "sha256": {"type": "string"},
                           "width": _int, "height": _int, "spp": _int, "max_depth": _int,
                           "objects": _int, "triangles": _int, "spheres": _int, "lights": _int},
        },
        "machine": {
            "type": "object", "additionalProperties": False,
            "required": ["platform", "processor", "cpu_count", "python", "numpy", "numba",
                         "numba_threads", "threading_layer"],
            "properties": {"platform": {"type": "string"}, "processor": {"type": "string"},
                           "cpu_count": _int, "python": {"type": "string"},
                           "numpy": {"type": "string"}, "numba": {"type": "string"},
                           "numba_threads": _int, "threading_layer": {"type": "string"}},
        },
        "stages": {"type": "object", "additionalProperties": False, "required": list(STAGES),
                   "properties": {s: _num for s in STAGES}},
        "total_seconds": _num,
        "kernel_cache": {
            "type": "object", "additionalProperties": False,
            "required": ["state", "hits", "misses"],
            "properties": {"state": {"enum": ["compiled", "loaded", "in_memory"]},
                           "hits": _int, "misses": _int},
        },
        "memory": {
            "type": "object", "additionalProperties": False,
            "required": ["peak_rss_bytes", "peak_rss_after_stage", "python_peak_bytes"],
            "properties": {
                "peak_rss_bytes": _int,
                "peak_rss_after_stage": {"type": "object", "additionalProperties": _int},
                "python_peak_bytes": _int},
        },
        "rays": {
            "type": "object", "additionalProperties": False,
            "required": ["total", "by_kind", "pruned", "by_depth", "per_pixel"],
            "properties": {
                "total": _int, "by_kind": _kinds_int, "pruned": _int,
                "by_depth": {"type": "array", "items": {
                    "type": "object", "additionalProperties": False,
                    "required": ["depth", *KINDS, "pruned", "total"],
                    "properties": {"depth": _int, **{k: _int for k in KINDS},
                                   "pruned": _int, "total": _int}}},
                "per_pixel": {"type": "object", "additionalProperties": False,
                              "required": ["mean", "min", "max"],
                              "properties": {"mean": _num, "min": _num, "max": _num}},
            },
        },
        "throughput": {
            "type": "object", "additionalProperties": False,
            "required": ["rays_per_second", "by_kind"],
            "properties": {"rays_per_second": _num, "by_kind": _kinds_num},
        },
        "embree": {
            "type": "object", "additionalProperties": False,
            "required": ["measured", "method", "repeat", "replay_seconds", "rays_per_second",
                         "share_of_render", "shading_share", "renderer_over_embree", "by_kind"],
            "properties": {
                "measured": {"type": "boolean"},
                "method": {"type": "string"},
                "repeat": _int,
                "replay_seconds": {"type": ["number", "null"], "minimum": 0},
                "rays_per_second": {"type": ["number", "null"], "minimum": 0},
                "share_of_render": {"type": ["number", "null"], "minimum": 0},
                "shading_share": {"type": ["number", "null"]},
                "renderer_over_embree": {"type": ["number", "null"], "minimum": 0},
                "by_kind": {"type": "object", "additionalProperties": {
                    "type": "object", "additionalProperties": False,
                    "required": ["rays", "seconds", "rays_per_second"],
                    "properties": {"rays": _int, "seconds": _num, "rays_per_second": _num}}},
            },
        },
        "aovs": {
            "type": "object", "additionalProperties": False,
            "required": ["depth_histogram", "max_depth_reached"],
            "properties": {"depth_histogram": {"type": "array", "items": _int},
                           "max_depth_reached": _int},
        },
        "files": {
            "type": "object", "additionalProperties": False,
            "required": ["json", "html", "image_png", "rays_png", "depth_png", "exr"],
            "properties": {k: _str_or_null for k in
                           ("json", "html", "image_png", "rays_png", "depth_png", "exr")},
        },
    },
}

EMBREE_METHOD = ("every ray of the render recorded, then traced again by Embree alone "
                 "(replay_embree: closest hit for camera/reflection/refraction rays, occlusion "
                 "for shadow rays, no shading), best of `repeat`; share_of_render = "
                 "replay_seconds / render seconds")


# ----------------------------------------------------------------------------- validation
_TYPES = {"object": dict, "array": list, "string": str, "boolean": bool, "null": type(None)}


def _is_type(v, t: str) -> bool:
    if t == "integer":
        return isinstance(v, int) and not isinstance(v, bool)
    if t == "number":
        return isinstance(v, (int, float)) and not isinstance(v, bool)
    return isinstance(v, _TYPES[t])


def validate(doc, schema: dict = SCHEMA, path: str = "$") -> list[str]:
    """Errors of ``doc`` against ``schema`` (the subset of JSON Schema :data:`SCHEMA`
    uses); an empty list means valid."""
    errs: list[str] = []
    if "const" in schema and doc != schema["const"]:
        errs.append(f"{path}: expected {schema['const']!r}, got {doc!r}")
    if "enum" in schema and doc not in schema["enum"]:
        errs.append(f"{path}: expected one of {schema['enum']}, got {doc!r}")
    if "type" in schema:
        types = schema["type"] if isinstance(schema["type"], list) else [schema["type"]]
        if not any(_is_type(doc, t) for t in types):
            return errs + [f"{path}: expected {'/'.join(types)}, got {type(doc).__name__}"]
    if "minimum" in schema and _is_type(doc, "number") and doc < schema["minimum"]:
        errs.append(f"{path}: {doc} is below the minimum {schema['minimum']}")
    if isinstance(doc, dict):
        props = schema.get("properties", {})
        for k in schema.get("required", []):
            if k not in doc:
                errs.append(f"{path}: missing required key {k!r}")
        extra = schema.get("additionalProperties", True)
        for k, v in doc.items():
            if k in props:
                errs += validate(v, props[k], f"{path}.{k}")
            elif extra is False:
                errs.append(f"{path}: unexpected key {k!r}")
            elif isinstance(extra, dict):
                errs += validate(v, extra, f"{path}.{k}")
    if isinstance(doc, list) and "items" in schema:
        for i, v in enumerate(doc):
            errs += validate(v, schema["items"], f"{path}[{i}]")
    return errs


# ----------------------------------------------------------------------------- measuring
def _peak_rss() -> int:
    return int(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss) * 1024  # KiB on Linux


def _cache_counts(dispatcher) -> tuple[int, int]:
    st = dispatcher.stats
    return sum(st.cache_hits.values()), sum(st.cache_misses.values())


def _machine() -> dict:
    import numba

    try:
        layer = numba.threading_layer()
    except ValueError:  # no parallel kernel has run yet
        layer = "unknown"
    return {"platform": platform.platform(), "processor": platform.processor() or platform.machine(),
            "cpu_count": os.cpu_count() or 0, "python": platform.python_version(),
            "numpy": np.__version__, "numba": numba.__version__,
            "numba_threads": int(numba.config.NUMBA_NUM_THREADS), "threading_layer": layer}


def _replay(handle, rec: np.ndarray, repeat: int) -> float:
    import numba

    from .integrators.whitted import replay_embree

    chunks = np.zeros(64, np.int64)
    replay_embree(handle, rec[:1], chunks, numba.get_num_threads())  # compile or cache load, untimed
    best = float("inf")
    for _ in range(max(1, repeat)):
        t = time.perf_counter()
        replay_embree(handle, rec, chunks, numba.get_num_threads())
        best = min(best, time.perf_counter() - t)
    return best


class Profile:
    """The outcome of :func:`profile_scene`: ``doc`` (the JSON document) and the arrays
    behind it (``result``, the :class:`raytrace.renderer.RenderResult`)."""

    def __init__(self, doc: dict, result):
        self.doc = doc
        self.result = result

    def summary(self) -> str:
        return summary_text(self.doc)


def profile_scene(scene_path, width: int | None = None, height: int | None = None,
                  spp: int | None = None, max_depth: int | None = None, embree: bool = True,
                  repeat: int = 3, memory: bool = True) -> Profile:
    """Profile one render of ``scene_path`` (see the module docstring).  ``embree``:
    also measure Embree alone on the recorded rays (costs one more render and the
    replays).  ``memory``: trace Python-side allocations with tracemalloc."""
    stages = {s: 0.0 for s in STAGES}
    rss = {}
    t0 = time.perf_counter()
    from .integrators import whitted as W
    from .renderer import Prepared, render
    from .scene import load_scene
    from .accel import embree as _embree_mod  # noqa: F401  (loads the Embree library)
    import numba  # noqa: F401

    t1 = time.perf_counter()
    stages["import"] = t1 - t0
    rss["import"] = _peak_rss()
    scene = load_scene(Path(scene_path))
    t2 = time.perf_counter()
    stages["scene_load"] = t2 - t1
    rss["scene_load"] = _peak_rss()
    h0, m0 = _cache_counts(W._render_rows)
    prep = Prepared(scene)  # geometry and Embree do not depend on the render overrides
    res = render(scene, width=width, height=height, spp=spp, max_depth=max_depth,
                 prepared=prep, profile=True)  # the counts
    plain = render(res.scene, prepared=prep)  # the timing: the kernel a render runs
    h1, m1 = _cache_counts(W._render_rows)
    for k_out, k_in in (("geometry", "geometry"), ("accel", "accel"), ("render", "trace")):
        stages[k_out] = float(plain.timings[k_in])
    stages["compile"] = float(res.timings["compile"] + plain.timings["compile"])
    rss["render"] = _peak_rss()
    py_peak = 0
    if memory:
        # A second, identical build + render under tracemalloc: tracing slows Python-heavy
        # stages (imports, cache loads) severalfold, so the timed pass above runs without it.
        tracemalloc.start()
        try:
            render(scene, width=width, height=height, spp=spp, max_depth=max_depth,
                   prepared=Prepared(scene), profile=True)
            py_peak = tracemalloc.get_traced_memory()[1]
        finally:
            tracemalloc.stop()
    cache_state = "compiled" if m1 > m0 else "loaded" if h1 > h0 else "in_memory"

    rs = res.scene.render
    c = res.counts
    total = res.rays
    trace_s = max(float(plain.timings["trace"]), 1e-12)
    dc = res.depth_counts
    cols = {"camera": W.K_CAMERA, "shadow": W.K_SHADOW, "reflection": W.K_REFLECT,
            "refraction": W.K_REFRACT}
    by_depth = []
    for d in range(dc.shape[0]):
        row = {"depth": d, **{k: int(dc[d, j]) for k, j in cols.items()},
               "pruned": int(dc[d, W.K_PRUNED])}
        row["total"] = sum(row[k] for k in KINDS)
        by_depth.append(row)
    while len(by_depth) > 1 and by_depth[-1]["total"] == 0 and by_depth[-1]["pruned"] == 0:
        by_depth.pop()
    rays_px = res.aovs["rays"]
    depth_px = res.aovs["depth"].astype(np.int64)

    emb = {"measured": False, "method": EMBREE_METHOD, "repeat": int(repeat), "replay_seconds": None,
           "rays_per_second": None, "share_of_render": None, "shading_share": None,
           "renderer_over_embree": None, "by_kind": {}}
    if embree and total > 0:
        rec = render(res.scene, prepared=prep, record=res.rays_per_row).rays_traced
        if len(rec) != total:
            raise RuntimeError(f"recorded {len(rec)} rays, counted {total}")
        t_all = _replay(prep.embree.handle, rec, repeat)
        emb.update(measured=True, replay_seconds=t_all, rays_per_second=total / t_all,
                   share_of_render=t_all / trace_s, shading_share=1.0 - t_all / trace_s,
                   renderer_over_embree=(total / trace_s) / (total / t_all))
        for name, code in (("camera", 0), ("reflection", 1), ("refraction", 2), ("shadow", 3)):
            sub = np.ascontiguousarray(rec[rec[:, 7] == code])
            if len(sub) == 0:
                continue
            t = _replay(prep.embree.handle, sub, repeat)
            emb["by_kind"][name] = {"rays": int(len(sub)), "seconds": t, "rays_per_second": len(sub) / t}
        del rec
        rss["embree_replay"] = _peak_rss()
    geo = res.scene.objects
    n_sph = sum(1 for o in geo if o.type == "sphere")
    doc = {
        "schema_version": SCHEMA_VERSION,
        "tool": f"raytrace {__version__}",
        "created": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        "scene": {"path": str(scene_path), "sha256": res.scene.sha256, "width": rs.width,
                  "height": rs.height, "spp": res.spp, "max_depth": rs.max_depth,
                  "objects": len(geo), "triangles": int(len(prep.geometry.faces)), "spheres": n_sph,
                  "lights": len(res.scene.lights)},
        "machine": _machine(),
        "stages": stages,
        "total_seconds": 0.0,
        "kernel_cache": {"state": cache_state, "hits": h1 - h0, "misses": m1 - m0},
        "memory": {"peak_rss_bytes": _peak_rss(), "peak_rss_after_stage": rss,
                   "python_peak_bytes": int(py_peak)},
        "rays": {"total": int(total), "by_kind": {k: int(c[k]) for k in KINDS},
                 "pruned": int(c["pruned"]), "by_depth": by_depth,
                 "per_pixel": {"mean": float(rays_px.mean()), "min": float(rays_px.min()),
                               "max": float(rays_px.max())}},
        "throughput": {"rays_per_second": total / trace_s,
                       "by_kind": {k: c[k] / trace_s for k in KINDS}},
        "embree": emb,
        "aovs": {"depth_histogram": [int(x) for x in np.bincount(depth_px.ravel())],
                 "max_depth_reached": int(depth_px.max()) if depth_px.size else 0},
        "files": {"json": None, "html": None, "image_png": None, "rays_png": None,
                  "depth_png": None, "exr": None},
    }
    doc["total_seconds"] = sum(stages.values())
    return Profile(doc, res)


# ----------------------------------------------------------------------------- output
def _mpl():
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def write_heatmap(path, values: np.ndarray, cmap: str, vmin=None, vmax=None) -> None:
    """A (H, W) array as a false-colour PNG, one pixel per pixel (matplotlib colormap)."""
    plt = _mpl()
    v = np.asarray(values, float)
    plt.imsave(str(path), v, cmap=cmap, vmin=vmin if vmin is not None else float(v.min()),
               vmax=vmax if vmax is not None else max(float(v.max()), float(v.min()) + 1e-9))


def _fig_uri(fig) -> str:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, bbox_inches="tight")
    _mpl().close(fig)
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def _file_uri(path) -> str:
    return "data:image/png;base64," + base64.b64encode(Path(path).read_bytes()).decode("ascii")


def plots(doc: dict, result) -> dict:
    """The HTML page's figures as PNG data URIs: stages, rays per depth, heatmaps."""
    plt = _mpl()
    out = {}
    st = doc["stages"]
    fig, ax = plt.subplots(figsize=(7, 3))
    names = [n for n in st if n != "output"]  # output is still being written
    ax.barh(names, [st[n] for n in names], color="#4878a8")
    for i, n in enumerate(names):
        ax.text(st[n], i, f" {st[n]:.3f} s", va="center", fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("seconds (wall)")
    ax.set_title("time per stage (output writing: see the table)")
    out["stages"] = _fig_uri(fig)

    bd = doc["rays"]["by_depth"]
    fig, ax = plt.subplots(figsize=(7, 3.2))
    d = np.array([r["depth"] for r in bd])
    colours = {"camera": "#4878a8", "shadow": "#999999", "reflection": "#d08c30",
               "refraction": "#50a060"}
    wbar = 0.2
    top = 0
    for n, k in enumerate(KINDS):  # grouped, not stacked: the y axis is logarithmic
        v = np.array([r[k] for r in bd], float)
        top = max(top, v.max(initial=0))
        ax.bar(d + (n - 1.5) * wbar, v, width=wbar, label=k, color=colours[k])
    ax.plot(d, [r["pruned"] for r in bd], "kx", markersize=9, label="pruned (weight cutoff)")
    ax.set_xlabel("tree depth (bounces)")
    ax.set_ylabel("rays")
    if top > 0:
        ax.set_yscale("log")
    ax.set_xticks(d)
    ax.legend(fontsize=8)
    ax.set_title("rays per tree depth")
    out["depth"] = _fig_uri(fig)

    for key, cmap, title in (("rays", "viridis", "rays traced per pixel"),
                             ("depth", "magma", "deepest bounce per pixel")):
        a = result.aovs[key]
        fig, ax = plt.subplots(figsize=(5.5, 5.5 * a.shape[0] / max(a.shape[1], 1) + 0.3))
        im = ax.imshow(a, cmap=cmap, interpolation="nearest")
        fig.colorbar(im, ax=ax, shrink=0.8)
        ax.set_title(title)
        ax.axis("off")
        out[key + "_aov"] = _fig_uri(fig)
    return out


def _esc(s) -> str:
    return str(s).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def _fmt_bytes(n) -> str:
    return f"{n / 2**20:.1f} MiB"


def html_page(doc: dict, figures: dict, image_uri: str | None = None) -> str:
    """A self-contained HTML page (no network: all images are data URIs)."""
    s, r, th, e = doc["scene"], doc["rays"], doc["throughput"], doc["embree"]
    rows = "".join(f"<tr><td>{_esc(k)}</td><td>{v:.4f}</td><td>{100 * v / max(doc['total_seconds'], 1e-12):.1f} %</td></tr>"
                   for k, v in doc["stages"].items())
    kind_rows = "".join(
        f"<tr><td>{k}</td><td>{r['by_kind'][k]:,}</td><td>{th['by_kind'][k] / 1e6:.2f}</td>"
        f"<td>{e['by_kind'][k]['rays_per_second'] / 1e6:.2f}</td></tr>" if k in e["by_kind"] else
        f"<tr><td>{k}</td><td>{r['by_kind'][k]:,}</td><td>{th['by_kind'][k] / 1e6:.2f}</td><td>-</td></tr>"
        for k in KINDS)
    depth_rows = "".join(
        "<tr>" + "".join(f"<td>{x['depth'] if k == 'depth' else f'{x[k]:,}'}</td>"
                         for k in ("depth", *KINDS, "pruned", "total")) + "</tr>"
        for x in r["by_depth"])
    if e["measured"]:
        emb = (f"<p>Embree alone traced the same {r['total']:,} rays in {e['replay_seconds']:.3f} s "
               f"({e['rays_per_second'] / 1e6:.2f} M rays/s): <b>{100 * e['share_of_render']:.0f} %</b> of the "
               f"render time is inside Embree, {100 * e['shading_share']:.0f} % is shading and the rest of the "
               f"kernel. Renderer / Embree-alone rate: <b>{e['renderer_over_embree']:.2f}</b>.</p>"
               f"<p class=note>Method: {_esc(e['method'])}.</p>")
    else:
        emb = "<p>Embree alone: not measured (--no-embree).</p>"
    m = doc["memory"]
    img = f'<h2>Image</h2><img src="{image_uri}" alt="render">' if image_uri else ""
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>raytrace profile: {_esc(Path(s['path']).name)}</title>
<style>body{{font-family:sans-serif;max-width:60em;margin:1em auto;color:#222}}
table{{border-collapse:collapse;margin:.5em 0}}td,th{{border:1px solid #ccc;padding:2px 8px;text-align:right}}
td:first-child,th:first-child{{text-align:left}}.note{{color:#666;font-size:90%}}img{{max-width:100%}}</style>
</head><body>
<h1>Profile of {_esc(s['path'])}</h1>
<p>{s['width']}x{s['height']}, {s['spp']} spp, max depth {s['max_depth']}; {s['objects']} objects
({s['triangles']:,} triangles, {s['spheres']} spheres), {s['lights']} lights.
{_esc(doc['tool'])}, {_esc(doc['created'])}; {_esc(doc['machine']['processor'])},
{doc['machine']['cpu_count']} cores, numba {doc['machine']['numba_threads']} threads ({_esc(doc['machine']['threading_layer'])}).</p>
<h2>Stages</h2>
<table><tr><th>stage</th><th>seconds</th><th>share</th></tr>{rows}
<tr><th>total</th><th>{doc['total_seconds']:.4f}</th><th></th></tr></table>
<p>Kernels: {doc['kernel_cache']['state']} (cache hits {doc['kernel_cache']['hits']}, misses {doc['kernel_cache']['misses']}).</p>
<img src="{figures['stages']}" alt="stage bar chart">
<h2>Rays</h2>
<p><b>{r['total']:,}</b> rays in {doc['stages']['render']:.3f} s: <b>{th['rays_per_second'] / 1e6:.2f} M rays/s</b>;
{r['pruned']:,} branches pruned by the weight cutoff; rays per pixel {r['per_pixel']['mean']:.2f} mean,
{r['per_pixel']['max']:.0f} max.</p>
<table><tr><th>kind</th><th>rays</th><th>M rays/s of render time</th><th>M rays/s Embree alone</th></tr>{kind_rows}</table>
<table><tr><th>depth</th>{''.join(f'<th>{k}</th>' for k in (*KINDS, 'pruned', 'total'))}</tr>{depth_rows}</table>
<img src="{figures['depth']}" alt="rays per depth">
<h2>Embree against shading</h2>{emb}
<h2>Memory</h2><p>Peak RSS {_fmt_bytes(m['peak_rss_bytes'])}; Python-side peak (tracemalloc) {_fmt_bytes(m['python_peak_bytes'])}.
After each stage: {', '.join(f'{k} {_fmt_bytes(v)}' for k, v in m['peak_rss_after_stage'].items())}.</p>
<h2>Per-pixel AOVs</h2>
<img src="{figures['rays_aov']}" alt="rays per pixel"> <img src="{figures['depth_aov']}" alt="tree depth per pixel">
{img}
</body></html>
"""


def check_paths(json_path=None, html_path=None, exr_path=None) -> None:
    """A :class:`UserError` when an output's folder does not exist (checked before rendering)."""
    for p, flag in ((json_path, "--json"), (html_path, "--html"), (exr_path, "-o")):
        if p is not None and str(Path(p).parent) and not Path(p).parent.is_dir():
            raise UserError(f"{flag} {p}: folder {Path(p).parent} does not exist")
    if exr_path is not None and Path(exr_path).suffix.lower() not in (".exr", ".png"):
        raise UserError(f"-o {exr_path}: expected a .exr or .png file name")


def write_outputs(prof: Profile, json_path=None, html_path=None, exr_path=None) -> dict:
    """Write the PNG heatmaps (beside the HTML, else beside the JSON), the HTML page and
    the EXR if asked; fills ``doc["files"]`` and ``doc["stages"]["output"]``; the JSON is
    written last (its own dump is not timed)."""
    from .film import write_png
    from .output import write_render

    t0 = time.perf_counter()
    doc, res = prof.doc, prof.result
    files = doc["files"]
    check_paths(json_path, html_path, exr_path)
    base = Path(html_path) if html_path else Path(json_path) if json_path else None
    if base is not None:
        stem = base.with_suffix("")
        img = Path(f"{stem}.image.png")
        rays = Path(f"{stem}.rays.png")
        depth = Path(f"{stem}.depth.png")
        write_png(img, res.image)
        write_heatmap(rays, res.aovs["rays"], "viridis")
        write_heatmap(depth, res.aovs["depth"], "magma", vmin=0, vmax=max(1, doc["scene"]["max_depth"]))
        files.update(image_png=str(img), rays_png=str(rays), depth_png=str(depth))
    if exr_path is not None:
        write_render(res, exr_path)
        files["exr"] = str(exr_path)
    if html_path is not None:
        files["html"] = str(html_path)
        if json_path is not None:
            files["json"] = str(json_path)
        figs = plots(doc, res)
        Path(html_path).write_text(html_page(doc, figs, _file_uri(files["image_png"])))
    doc["stages"]["output"] = time.perf_counter() - t0
    doc["total_seconds"] = sum(doc["stages"].values())
    doc["memory"]["peak_rss_bytes"] = _peak_rss()
    doc["memory"]["peak_rss_after_stage"]["output"] = _peak_rss()
    if json_path is not None:
        files["json"] = str(json_path)
        Path(json_path).write_text(json.dumps(doc, indent=2) + "\n")
    return doc


def summary_text(doc: dict) -> str:
    s, r, th, e, st = doc["scene"], doc["rays"], doc["throughput"], doc["embree"], doc["stages"]
    lines = [f"{s['path']}: {s['width']}x{s['height']}, {s['spp']} spp, max depth {s['max_depth']}",
             "stages (s): " + ", ".join(f"{k} {v:.3f}" for k, v in st.items())
             + f"; total {doc['total_seconds']:.3f} (kernels {doc['kernel_cache']['state']})",
             f"rays: {r['total']:,} = " + ", ".join(f"{k} {r['by_kind'][k]:,}" for k in KINDS)
             + f"; pruned {r['pruned']:,}",
             "by depth: " + "; ".join(f"{x['depth']}: {x['total']:,}" + (f" (+{x['pruned']:,} pruned)" if x["pruned"] else "")
                                      for x in r["by_depth"]),
             f"rate: {th['rays_per_second'] / 1e6:.2f} M rays/s (" + ", ".join(
                 f"{k} {th['by_kind'][k] / 1e6:.2f}" for k in KINDS) + ")"]
    if e["measured"]:
        lines.append(f"embree alone: {e['rays_per_second'] / 1e6:.2f} M rays/s on the same rays; "
                     f"{100 * e['share_of_render']:.0f} % of render time in Embree, "
                     f"{100 * e['shading_share']:.0f} % shading; renderer/embree {e['renderer_over_embree']:.2f}")
    m = doc["memory"]
    lines.append(f"memory: peak RSS {_fmt_bytes(m['peak_rss_bytes'])}, Python peak {_fmt_bytes(m['python_peak_bytes'])}")
    return "\n".join(lines)


# ----------------------------------------------------------------------------- CLI
def cmd_profile(args) -> int:
    check_paths(args.json, args.html, args.output)
    prof = profile_scene(args.scene, width=args.width, height=args.height, spp=args.spp,
                         max_depth=args.max_depth, embree=not args.no_embree, repeat=args.repeat)
    write_outputs(prof, json_path=args.json, html_path=args.html, exr_path=args.output)
    print(prof.summary())
    for k, v in prof.doc["files"].items():
        if v:
            print(f"wrote {k}: {v}")
    return 0


def add_command(subparsers) -> None:
    """Add ``raytrace profile`` to the CLI's subparsers."""
    from .cli import _positive

    p = subparsers.add_parser("profile", help="profile a render: stages, rays, Embree share, heatmaps")
    p.add_argument("scene", help="scene file (TOML)")
    p.add_argument("--json", help="write the profile as JSON here (schema: docs/profile-schema.md)")
    p.add_argument("--html", help="write a self-contained HTML report here (PNGs beside it)")
    p.add_argument("-o", "--output", help="also write the render as EXR here (timed as output)")
    p.add_argument("--width", type=_positive("--width"))
    p.add_argument("--height", type=_positive("--height"))
    p.add_argument("--spp", type=_positive("--spp"))
    p.add_argument("--max-depth", type=_positive("--max-depth"))
    p.add_argument("--repeat", type=_positive("--repeat"), default=3,
                   help="Embree-alone replays, best of N (default 3)")
    p.add_argument("--no-embree", action="store_true",
                   help="skip the Embree-alone measurement (saves a render and the replays)")
    p.set_defaults(func=cmd_profile)
