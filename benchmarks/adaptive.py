"""What adaptive anti-aliasing buys: kernel time against image error, adaptive sampling
against stratified spp, in one process.

    python benchmarks/adaptive.py [SCENE.toml] [--size 256] [--ref-spp 1024] [--repeat 2]

The scene (default scenes/whitted.toml) at ``size`` pixels wide is rendered once with
``ref-spp`` stratified jittered samples: the box-filtered pixel integral that both
samplers estimate.  Then stratified renders at 1 ... 64 spp and adaptive renders over a
grid of (threshold, max_level), each the best of ``repeat`` kernel times (tracing only:
the scene is prepared once, kernels compiled beforehand), with the mean and the largest
per-pixel absolute error of the image clamped to [0, 1] against the reference, and the
camera rays per pixel.  The whole-process comparison against Mitsuba at equal FLIP is
``vs_mitsuba.py quality`` (its ``--adaptive`` sweep).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from raytrace.renderer import Prepared, render  # noqa: E402
from raytrace.scene import load_scene  # noqa: E402
from raytrace.scene.model import Adaptive  # noqa: E402
from raytrace.scene.settings import with_settings  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scene", nargs="?", default=str(ROOT / "scenes/whitted.toml"))
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--ref-spp", type=int, default=1024)
    ap.add_argument("--repeat", type=int, default=2)
    a = ap.parse_args()
    sc = load_scene(Path(a.scene))
    h = max(1, round(a.size * sc.render.height / sc.render.width))
    sc = with_settings(sc, width=a.size, height=h)
    prep = Prepared(sc)
    ref = np.clip(render(sc, spp=a.ref_spp, prepared=prep).image, 0, 1)
    print(f"{a.scene} {a.size}x{h}, reference {a.ref_spp} spp stratified")

    def run(label, **kw):
        render(sc, prepared=prep, **kw)  # compile / load the kernel
        best = None
        for _ in range(a.repeat):
            r = render(sc, prepared=prep, **kw)
            if best is None or r.timings["trace"] < best.timings["trace"]:
                best = r
        d = np.abs(np.clip(best.image, 0, 1) - ref)
        per = best.counts["camera"] / (a.size * h)
        print(
            f"  {label:22s} trace {best.timings['trace']:7.3f} s  mean |err| "
            f"{d.mean():.5f}  max |err| {d.max():.3f}  camera rays/pixel {per:6.2f}  "
            f"rays {best.rays:,}",
            flush=True,
        )

    for spp in (1, 2, 4, 8, 16, 32, 64):
        run(f"stratified {spp} spp", spp=spp, adaptive=False)
    for t in (0.2, 0.1, 0.05, 0.02, 0.01):
        for level in (2, 3, 4):
            run(f"adaptive {t:g}, level {level}", adaptive=Adaptive(t, level))


if __name__ == "__main__":
    main()
