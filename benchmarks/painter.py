"""Painter's algorithm against the z-buffer, and how it grows with the triangle count.

    python benchmarks/painter.py [--sizes 16,32,64,90,128,181] [--width 128] [--height 96]
                                 [--repeat 3]

The scene (issue 14's): a flat-shaded UV sphere of ``S x S/2`` segments (about ``S^2``
triangles) passing through a box and a floor plane, seen in perspective at
``width x height``; every interpenetration and every overlap the depth sort meets is
there.  For each S: the raster engine with ``--visibility zbuffer`` and ``painter``
(best of ``repeat``, both compiled beforehand), the painter's sort alone
(``timings["sort"]``), swaps, splits and pairs tested, and a check that both images
show the same object at the same pixels.  Then the least-squares slope of log(sort
time) over log(triangles), the growth exponent (1: linear).  Issue 14's targets: the
whole painter render <= 2 s at S = 128 (16k triangles), slope <= 1.3.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from raytrace.integrators.raster import render_raster  # noqa: E402
from raytrace.scene import scene_from_dict  # noqa: E402


def scene(segments: int, width: int, height: int):
    return scene_from_dict(
        {
            "render": {
                "width": width,
                "height": height,
                "spp": 1,
                "jitter": False,
                "ambient": [0.1, 0.1, 0.1],
            },  # fmt: skip
            "camera": {
                "type": "perspective",
                "position": [2.5, 2.0, 5.0],
                "look_at": [0, 0, 0],
                "fov": 40,
            },  # fmt: skip
            "materials": {
                "a": {"diffuse": [0.8, 0.3, 0.2], "specular": 0.3, "shininess": 40},
                "b": {"diffuse": [0.2, 0.5, 0.8]},
                "c": {"diffuse": 0.6, "twosided": True},
            },
            "lights": [{"type": "point", "position": [3, 6, 4], "intensity": [60, 60, 60]}],
            "objects": [
                {
                    "type": "sphere",
                    "center": [0, 0.1, 0],
                    "radius": 1.0,
                    "material": "a",
                    "shading": "flat",
                    "segments": segments,
                },  # fmt: skip
                {
                    "type": "box",
                    "material": "b",
                    "transform": [{"scale": [0.7, 0.7, 0.7]}, {"translate": [0.9, -0.3, 0.4]}],
                },
                {
                    "type": "rectangle",
                    "material": "c",
                    "transform": [{"scale": 4}, {"rotate_x": -90}, {"translate": [0, -0.4, 0]}],
                },
            ],
        },
        ROOT / "benchmarks" / "painter.toml",
    )


def best(sc, visibility, repeat):
    render_raster(sc, visibility=visibility)  # compile / warm
    runs = [render_raster(sc, visibility=visibility) for _ in range(repeat)]
    return min(runs, key=lambda r: r.seconds)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", default="16,32,64,90,128,181")
    ap.add_argument("--width", type=int, default=128)
    ap.add_argument("--height", type=int, default=96)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    rows = []
    print(f"sphere + box + floor at {a.width}x{a.height}; best of {a.repeat}")
    print(f"{'S':>5} {'triangles':>9} {'z-buffer s':>10} {'painter s':>10} {'sort s':>8} "
          f"{'ratio':>6} {'pairs':>9} {'swaps':>7} {'splits':>7} same")  # fmt: skip
    for seg in (int(x) for x in a.sizes.split(",")):
        sc = scene(seg, a.width, a.height)
        z = best(sc, "zbuffer", a.repeat)
        p = best(sc, "painter", a.repeat)
        st = p.raster
        n = z.raster["scan_converted"]
        same = np.mean(z.aovs["object"] == p.aovs["object"])
        rows.append((n, p.timings["sort"], p.seconds))
        print(f"{seg:5d} {n:9d} {z.seconds:10.3f} {p.seconds:10.3f} {p.timings['sort']:8.3f} "
              f"{p.seconds / z.seconds:6.1f} {st['painter_pairs']:9d} {st['swaps']:7d} "
              f"{st['splits']:7d} {same:.4f}", flush=True)  # fmt: skip
    if len(rows) >= 2:
        n, sort, total = (np.array(c, float) for c in zip(*rows))
        slope = np.polyfit(np.log(n), np.log(sort), 1)[0]
        slope_t = np.polyfit(np.log(n), np.log(total), 1)[0]
        print(f"log-log slope over triangles: sort {slope:.2f}, whole painter render {slope_t:.2f}")


if __name__ == "__main__":
    main()
