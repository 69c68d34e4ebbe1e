"""What a profile looks like to a person: the summary text the command prints, the
figures (matplotlib) and the self-contained HTML page (every image a data URI: one file,
no network)."""

from __future__ import annotations

import base64
import io
from pathlib import Path

import numpy as np

from .schema import KINDS


def _mpl():
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def _fig_uri(fig) -> str:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, bbox_inches="tight")
    _mpl().close(fig)
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def png_data_uri(path) -> str:
    """A PNG file as a ``data:`` URI, for embedding in the page."""
    return "data:image/png;base64," + base64.b64encode(Path(path).read_bytes()).decode("ascii")


def plots(doc: dict, result) -> dict:
    """The HTML page's figures as PNG data URIs: ``stages``, ``depth`` (rays per depth),
    ``rays_aov`` and ``depth_aov`` (the per-pixel AOVs of ``result``, with colour bars)."""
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
    colours = {
        "camera": "#4878a8",
        "shadow": "#999999",
        "reflection": "#d08c30",
        "refraction": "#50a060",
    }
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

    for key, cmap, title in (
        ("rays", "viridis", "rays traced per pixel"),
        ("depth", "magma", "deepest bounce per pixel"),
    ):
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


def fmt_bytes(n) -> str:
    """Bytes as MiB, one decimal: ``"12.3 MiB"``."""
    return f"{n / 2**20:.1f} MiB"


def _kind_row(k: str, r: dict, th: dict, e: dict) -> str:
    alone = f"{e['by_kind'][k]['rays_per_second'] / 1e6:.2f}" if k in e["by_kind"] else "-"
    return (
        f"<tr><td>{k}</td><td>{r['by_kind'][k]:,}</td><td>{th['by_kind'][k] / 1e6:.2f}</td>"
        f"<td>{alone}</td></tr>"
    )


def html_page(doc: dict, figures: dict, image_uri: str | None = None) -> str:
    """A self-contained HTML page (no network: all images are data URIs): ``figures``
    from :func:`plots`, ``image_uri`` the render (optional)."""
    s, r, th, e = doc["scene"], doc["rays"], doc["throughput"], doc["embree"]
    total = max(doc["total_seconds"], 1e-12)
    rows = "".join(
        f"<tr><td>{_esc(k)}</td><td>{v:.4f}</td><td>{100 * v / total:.1f} %</td></tr>"
        for k, v in doc["stages"].items()
    )
    kind_rows = "".join(_kind_row(k, r, th, e) for k in KINDS)
    depth_rows = "".join(
        "<tr>"
        + "".join(
            f"<td>{x['depth'] if k == 'depth' else f'{x[k]:,}'}</td>"
            for k in ("depth", *KINDS, "pruned", "total")
        )
        + "</tr>"
        for x in r["by_depth"]
    )
    if e["measured"]:
        emb = (
            f"<p>Embree alone traced the same {r['total']:,} rays in "
            f"{e['replay_seconds']:.3f} s ({e['rays_per_second'] / 1e6:.2f} M rays/s): "
            f"<b>{100 * e['share_of_render']:.0f} %</b> of the render time is inside Embree, "
            f"{100 * e['shading_share']:.0f} % is shading and the rest of the kernel. "
            f"Renderer / Embree-alone rate: <b>{e['renderer_over_embree']:.2f}</b>.</p>"
            f"<p class=note>Method: {_esc(e['method'])}.</p>"
        )
    else:
        emb = "<p>Embree alone: not measured (--no-embree).</p>"
    m = doc["memory"]
    mc, kc = doc["machine"], doc["kernel_cache"]
    after = ", ".join(f"{k} {fmt_bytes(v)}" for k, v in m["peak_rss_after_stage"].items())
    kind_head = "".join(f"<th>{k}</th>" for k in (*KINDS, "pruned", "total"))
    img = f'<h2>Image</h2><img src="{image_uri}" alt="render">' if image_uri else ""
    # A backslash at the end of a line below joins it to the next (no newline in the page).
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">\
<title>raytrace profile: {_esc(Path(s["path"]).name)}</title>
<style>body{{font-family:sans-serif;max-width:60em;margin:1em auto;color:#222}}
table{{border-collapse:collapse;margin:.5em 0}}\
td,th{{border:1px solid #ccc;padding:2px 8px;text-align:right}}
td:first-child,th:first-child{{text-align:left}}.note{{color:#666;font-size:90%}}\
img{{max-width:100%}}</style>
</head><body>
<h1>Profile of {_esc(s["path"])}</h1>
<p>{s["width"]}x{s["height"]}, {_esc(_sampling(s))}, max depth {s["max_depth"]};
{s["objects"]} objects ({s["triangles"]:,} triangles, {s["spheres"]} spheres), {s["lights"]} lights.
{_esc(doc["tool"])}, {_esc(doc["created"])}; {_esc(mc["processor"])},
{mc["cpu_count"]} cores, numba {mc["numba_threads"]} threads \
({_esc(mc["threading_layer"])}).</p>
<h2>Stages</h2>
<table><tr><th>stage</th><th>seconds</th><th>share</th></tr>{rows}
<tr><th>total</th><th>{doc["total_seconds"]:.4f}</th><th></th></tr></table>
<p>Kernels: {kc["state"]} (cache hits {kc["hits"]}, misses {kc["misses"]}).</p>
<img src="{figures["stages"]}" alt="stage bar chart">
<h2>Rays</h2>
<p><b>{r["total"]:,}</b> rays in {doc["stages"]["render"]:.3f} s: \
<b>{th["rays_per_second"] / 1e6:.2f} M rays/s</b>;
{r["pruned"]:,} branches pruned by the weight cutoff; \
rays per pixel {r["per_pixel"]["mean"]:.2f} mean,
{r["per_pixel"]["max"]:.0f} max.</p>
<table><tr><th>kind</th><th>rays</th><th>M rays/s of render time</th>\
<th>M rays/s Embree alone</th></tr>{kind_rows}</table>
<table><tr><th>depth</th>{kind_head}</tr>{depth_rows}</table>
<img src="{figures["depth"]}" alt="rays per depth">
<h2>Embree against shading</h2>{emb}
<h2>Memory</h2><p>Peak RSS {fmt_bytes(m["peak_rss_bytes"])}; \
Python-side peak (tracemalloc) {fmt_bytes(m["python_peak_bytes"])}.
After each stage: {after}.</p>
<h2>Per-pixel AOVs</h2>
<img src="{figures["rays_aov"]}" alt="rays per pixel"> \
<img src="{figures["depth_aov"]}" alt="tree depth per pixel">
{img}
</body></html>
"""


def _sampling(s: dict) -> str:
    """The document's ``scene`` sampling in words: ``N spp`` or the adaptive settings."""
    ad = s["adaptive"]
    if ad is None:
        return f"{s['spp']} spp"
    return (
        f"adaptive (threshold {ad['threshold']:g}, max level {ad['max_level']}: "
        f"{s['camera_rays_per_pixel']:.2f} camera rays per pixel)"
    )


def summary_text(doc: dict) -> str:
    """The lines ``raytrace profile`` prints: scene, stages, rays by kind and depth, rates,
    the Embree share (when measured) and memory."""
    s, r, th, e, st = doc["scene"], doc["rays"], doc["throughput"], doc["embree"], doc["stages"]
    by_depth = "; ".join(
        f"{x['depth']}: {x['total']:,}" + (f" (+{x['pruned']:,} pruned)" if x["pruned"] else "")
        for x in r["by_depth"]
    )
    head = f"{s['path']}: {s['width']}x{s['height']}, {_sampling(s)}, max depth {s['max_depth']}"
    lines = [
        head,
        "stages (s): "
        + ", ".join(f"{k} {v:.3f}" for k, v in st.items())
        + f"; total {doc['total_seconds']:.3f} (kernels {doc['kernel_cache']['state']})",
        f"rays: {r['total']:,} = "
        + ", ".join(f"{k} {r['by_kind'][k]:,}" for k in KINDS)
        + f"; pruned {r['pruned']:,}",
        "by depth: " + by_depth,
        f"rate: {th['rays_per_second'] / 1e6:.2f} M rays/s ("
        + ", ".join(f"{k} {th['by_kind'][k] / 1e6:.2f}" for k in KINDS)
        + ")",
    ]
    if e["measured"]:
        lines.append(
            f"embree alone: {e['rays_per_second'] / 1e6:.2f} M rays/s on the same rays; "
            f"{100 * e['share_of_render']:.0f} % of render time in Embree, "
            f"{100 * e['shading_share']:.0f} % shading; "
            f"renderer/embree {e['renderer_over_embree']:.2f}"
        )
    m = doc["memory"]
    lines.append(
        f"memory: peak RSS {fmt_bytes(m['peak_rss_bytes'])}, "
        f"Python peak {fmt_bytes(m['python_peak_bytes'])}"
    )
    return "\n".join(lines)
