"""How render time scales: resolution, spp, triangle count, tree depth; log-log plot.

    python benchmarks/scaling.py [--repeat 3] [--plot docs/scaling.png] [--json OUT.json]

Kernel time only (``timings["trace"]``, kernels compiled beforehand), best of ``repeat``:

* resolution: scenes/whitted.toml at 128^2 ... 1024^2, 4 spp;
* spp: scenes/whitted.toml at 256^2, 1 ... 64 spp;
* triangles: a ``trimesh`` icosphere of 1,280 ... 1,310,720 triangles (subdivision 3 ... 8)
  on the Whitted floor, lit by one point light, 256^2, 4 spp, max_depth 0 (camera + shadow
  rays), plus the geometry + Embree build time;
* tree depth: scenes/whitted.toml at 256^2, 4 spp, max_depth 0 ... 12.

Each series is also printed as the ratio to its first point, and the fitted log-log
slope (1 = linear in the swept quantity).
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from raytrace.renderer import Prepared, render  # noqa: E402
from raytrace.scene import load_scene, scene_from_dict  # noqa: E402


def _best(scene, repeat, **kw):
    warm = render(scene, **kw)
    prep = Prepared(warm.scene)
    runs = [render(warm.scene, prepared=prep) for _ in range(repeat)]
    best = min(runs, key=lambda r: r.timings["trace"])
    return best.timings["trace"], best.rays, prep.timings


def _slope(x, y):
    return float(np.polyfit(np.log(x), np.log(y), 1)[0])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--plot", default=str(ROOT / "docs" / "scaling.png"))
    ap.add_argument("--json")
    a = ap.parse_args()
    whitted = load_scene(ROOT / "scenes" / "whitted.toml")
    series = {}

    def report(name, xlabel, xs, ts, rays, extra=None):
        series[name] = {"x": xs, "seconds": ts, "rays": rays, "xlabel": xlabel, **(extra or {})}
        print(f"{name}: slope {_slope(xs, ts):.2f} (log time / log {xlabel})")
        for i, (x, t, n) in enumerate(zip(xs, ts, rays)):
            e = "" if not extra else "  " + ", ".join(f"{k} {v[i]:.3f}" for k, v in extra.items())
            print(
                f"  {xlabel} {x:>9,}: {t:.4f} s  x{t / ts[0]:7.2f}  {n / t / 1e6:6.2f} M rays/s{e}",
                flush=True,
            )

    xs, ts, ns = [], [], []
    for s in (128, 256, 512, 1024):
        t, n, _ = _best(whitted, a.repeat, width=s, height=s, spp=4)
        xs.append(s * s), ts.append(t), ns.append(n)
    report("resolution", "pixels", xs, ts, ns)

    xs, ts, ns = [], [], []
    for spp in (1, 4, 16, 64):
        t, n, _ = _best(whitted, a.repeat, width=256, height=256, spp=spp)
        xs.append(spp), ts.append(t), ns.append(n)
    report("spp", "spp", xs, ts, ns)

    xs, ts, ns = [], [], []
    for d in (0, 1, 2, 4, 8, 12):
        t, n, _ = _best(whitted, a.repeat, width=256, height=256, spp=4, max_depth=d)
        xs.append(d + 1), ts.append(t), ns.append(n)
    report("depth", "max_depth+1", xs, ts, ns)

    import trimesh

    xs, ts, ns, build = [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for sub in (3, 4, 5, 6, 7, 8):
            ply = Path(tmp) / f"ico{sub}.ply"
            mesh = trimesh.creation.icosphere(subdivisions=sub)
            mesh.export(ply)
            sc = scene_from_dict(
                {
                    "render": {
                        "width": 256,
                        "height": 256,
                        "spp": 4,
                        "max_depth": 0,
                        "background": [0.3, 0.5, 0.85],
                        "ambient": [0.05, 0.05, 0.05],
                    },
                    "camera": {
                        "type": "perspective",
                        "position": [0, 1.3, 4.5],
                        "look_at": [0, 0.8, 0],
                        "fov": 40,
                    },
                    "materials": {
                        "m": {"diffuse": 0.6, "specular": 0.3, "shininess": 50},
                        "floor": {"diffuse": 0.8},
                    },
                    "lights": [{"type": "point", "position": [-4, 7, 6], "intensity": 90}],
                    "objects": [
                        {
                            "type": "mesh",
                            "file": str(ply),
                            "material": "m",
                            "shading": "phong",
                            "transform": [{"translate": [0, 1, 0]}],
                        },
                        {
                            "type": "rectangle",
                            "material": "floor",
                            "transform": [{"scale": 4.0}, {"rotate_x": -90}],
                        },
                    ],
                },
                Path(tmp) / "s.toml",
            )
            t, n, pt = _best(sc, a.repeat)
            xs.append(len(mesh.faces) + 2), ts.append(t), ns.append(n)
            build.append(pt["geometry"] + pt["accel"])
    report("triangles", "triangles", xs, ts, ns, {"build_s": build})
    series["triangles"]["build_seconds"] = build

    if a.json:
        Path(a.json).write_text(json.dumps(series, indent=1))
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(10, 8))
    for ax, (name, s) in zip(axes.ravel(), series.items()):
        x, t = np.array(s["x"], float), np.array(s["seconds"])
        ax.loglog(x, t, "o-", label="render (kernel) time")
        ax.loglog(x, t[0] * x / x[0], "k:", label="linear (slope 1)")
        if name == "triangles":
            ax.loglog(x, s["build_seconds"], "s--", label="geometry + Embree build")
        ax.set_xlabel(s["xlabel"])
        ax.set_ylabel("seconds")
        ax.set_title(f"{name}: slope {_slope(x, t):.2f}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"raytrace render time scaling (log-log, best of {a.repeat})")
    fig.tight_layout()
    Path(a.plot).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(a.plot, dpi=90)
    print(f"wrote {a.plot}")


if __name__ == "__main__":
    main()
