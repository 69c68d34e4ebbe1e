"""Core benchmark: the renderer against Embree alone tracing the very same rays.

    python benchmarks/core.py [SCENE.toml ...] [--width 512 --height 512 --spp 4] [--repeat 3]

For each scene (default: scenes/whitted.toml and scenes/cornell.toml) it prints, from one
run: render seconds, rays by kind, renderer rays/s; then Embree-alone rays/s for the
recorded rays (closest hit for camera/secondary rays, occlusion for shadow rays, no
shading) and the ratio renderer / Embree-alone.  Best of ``--repeat`` runs for each, the two
measured alternately, with kernels compiled (or loaded from cache) beforehand, so the
figures are steady state.
Then the whole ``raytrace render`` process, timed with warm numba caches.
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numba
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
# Whole processes are timed as an installed raytrace runs: with its bytecode cached
# (PYTHONDONTWRITEBYTECODE, set in some shells, would recompile every edited module
# in every timed process).
os.environ.pop("PYTHONDONTWRITEBYTECODE", None)
sys.path.insert(0, str(ROOT))

from raytrace.profiling.replay import replay_embree  # noqa: E402
from raytrace.renderer import Prepared, render  # noqa: E402
from raytrace.scene import load_scene  # noqa: E402


def bench_scene(path, width, height, spp, repeat):
    scene = load_scene(path)
    res = render(scene, width=width, height=height, spp=spp)  # warm-up (compile / cache load)
    prep = Prepared(res.scene)
    first = render(res.scene, prepared=prep)
    rec = render(res.scene, prepared=prep, record=first.rays_per_row).rays_traced
    assert len(rec) == first.rays, (len(rec), first.rays)
    chunks = np.zeros(64, np.int64)
    replay_embree(prep.embree.handle, rec[:1], chunks, numba.get_num_threads())  # compile
    # Alternate the two measurements so that drift in machine speed hits both alike.
    best, t_embree = first, float("inf")
    for _ in range(repeat):
        r = render(res.scene, prepared=prep)
        if r.timings["trace"] < best.timings["trace"]:
            best = r
        t_embree = min(
            t_embree,
            _timed(replay_embree, prep.embree.handle, rec, chunks, numba.get_num_threads()),
        )
    rps = best.rays / best.timings["trace"]
    eps = len(rec) / t_embree
    c = best.counts
    print(f"{path} {res.scene.render.width}x{res.scene.render.height} {spp} spp")
    print(
        f"  render      {best.timings['trace']:.3f} s   rays {best.rays:,} "
        f"(camera {c['camera']:,}, "
        f"shadow {c['shadow']:,}, secondary {c['reflection'] + c['refraction']:,})"
    )
    print(f"  renderer    {rps / 1e6:6.2f} M rays/s")
    print(f"  embree only {eps / 1e6:6.2f} M rays/s   ({t_embree:.3f} s for the same rays)")
    print(f"  ratio renderer / embree-alone = {rps / eps:.2f}")
    return rps, eps


def _timed(fn, *args):
    t = time.perf_counter()
    fn(*args)
    return time.perf_counter() - t


def bench_process(path, width, height, spp, repeat):
    exe = [
        sys.executable,
        "-m",
        "raytrace",
        "render",
        str(path),
        "--width",
        str(width),
        "--height",
        str(height),
        "--spp",
        str(spp),
        "-q",
    ]
    with tempfile.TemporaryDirectory() as tmp:
        out = ["-o", os.path.join(tmp, "o.exr"), "--png", os.path.join(tmp, "o.png")]
        subprocess.run(exe + out, check=True, capture_output=True, cwd=ROOT)  # warm the caches
        times = []
        for _ in range(repeat):
            t = time.perf_counter()
            subprocess.run(exe + out, check=True, capture_output=True, cwd=ROOT)
            times.append(time.perf_counter() - t)
    print(
        f"  whole `raytrace render` process (warm caches, EXR + PNG): best {min(times):.2f} s, "
        f"median {sorted(times)[len(times) // 2]:.2f} s"
    )
    return min(times)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenes", nargs="*", default=["scenes/whitted.toml", "scenes/cornell.toml"])
    ap.add_argument("--width", type=int, default=512)
    ap.add_argument("--height", type=int, default=512)
    ap.add_argument("--spp", type=int, default=4)
    ap.add_argument("--repeat", type=int, default=10)
    a = ap.parse_args()
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
        f"numba {numba.__version__} ({numba.config.NUMBA_NUM_THREADS} threads), "
        f"python {platform.python_version()}"
    )
    for s in a.scenes:
        bench_scene(ROOT / s if not os.path.isabs(s) else s, a.width, a.height, a.spp, a.repeat)
        bench_process(s, a.width, a.height, a.spp, a.repeat)


if __name__ == "__main__":
    main()
