"""EXR output at large sizes: write time per codec against render time, and peak memory.

    python benchmarks/exr_write.py codecs [SCENE] [--size 4096] [--repeat 2]
    python benchmarks/exr_write.py process [SCENE] [--size 8192] [--compression zips,zstd]

``codecs`` renders SCENE (default scenes/whitted.toml) once at SIZE x SIZE, 1 spp, then
writes its film (all 13 channels, float32) with ``raytrace.film.write_image`` under each
OpenEXR compression, best of REPEAT, and prints seconds, MB and write / render.
``process`` runs the whole ``raytrace render`` command (once per ``--compression``) in a
child process and prints its
peak RSS (``getrusage``) against the film's size, and the time after the render (the
write) against the render's own seconds (from the summary line).  Figures are for this
machine in this run: quote the ratios.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CODECS = ("zips", "zip", "zstd", "piz", "rle", "none", "pxr24", "dwaa")


def codecs(scene: str, size: int, repeat: int) -> None:
    from raytrace.film import CHANNEL_NAMES, write_image
    from raytrace.renderer import render

    res = render(scene, width=size, height=size, spp=1)
    print(
        f"{scene} {size}x{size} 1 spp: render {res.seconds:.2f} s "
        f"(tracing {res.timings['trace']:.2f} s), film {res.film.nbytes / 1e6:.0f} MB"
    )
    with tempfile.TemporaryDirectory(dir=ROOT) as tmp:
        for codec in CODECS:
            best = float("inf")
            for _ in range(repeat):
                path = Path(tmp) / f"{codec}.exr"
                t = time.perf_counter()
                write_image(path, res.film, CHANNEL_NAMES, compression=codec)
                best = min(best, time.perf_counter() - t)
            mb = path.stat().st_size / 1e6
            print(
                f"  {codec:6s} {best:6.2f} s  {mb:8.1f} MB  "
                f"write / render {best / res.seconds:.3f}",
                flush=True,
            )


def process(scene: str, size: int, compressions: list[str]) -> None:
    """The whole ``raytrace render`` command per compression, each in its own child process
    (its own peak RSS, from ``os.wait4``)."""
    for comp in compressions:
        with tempfile.TemporaryDirectory(dir=ROOT) as tmp:
            out = Path(tmp) / "big.exr"
            cmd = [sys.executable, "-m", "raytrace", "render", scene, "-o", str(out), "-q",
                   "--width", str(size), "--height", str(size), "--spp", "1",
                   "--compression", comp]  # fmt: skip
            t = time.perf_counter()
            with tempfile.TemporaryFile("w+") as err:
                child = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err, cwd=ROOT)
                _, status, usage = os.wait4(child.pid, 0)
                wall = time.perf_counter() - t
                err.seek(0)
                stderr = err.read()
            if status:
                sys.exit(stderr)
            rss = usage.ru_maxrss * 1024
            render_s = float(re.search(r"spp in ([0-9.]+) s", stderr).group(1))
            film = size * size * 13 * 4
            print(
                f"{scene} {size}x{size} 1 spp, --compression {comp}, whole process {wall:.1f} s: "
                f"render {render_s:.1f} s, after the render (write, exit) "
                f"{wall - render_s:.1f} s = {(wall - render_s) / render_s:.2f} of the render"
            )
            print(
                f"  peak RSS {rss / 2**30:.2f} GiB, film {film / 2**30:.2f} GiB, "
                f"peak / film {rss / film:.2f}; EXR {out.stat().st_size / 1e6:.0f} MB",
                flush=True,
            )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("mode", choices=("codecs", "process"))
    ap.add_argument("scene", nargs="?", default=str(ROOT / "scenes" / "whitted.toml"))
    ap.add_argument("--size", type=int, default=None)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument(
        "--compression", default="zips,zstd", help="process: comma-separated codecs to run"
    )
    a = ap.parse_args()
    os.chdir(ROOT)
    if a.mode == "codecs":
        codecs(a.scene, a.size or 4096, a.repeat)
    else:
        process(a.scene, a.size or 8192, a.compression.split(","))


if __name__ == "__main__":
    main()
