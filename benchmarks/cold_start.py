"""Cold start against warm start of the whole ``raytrace render`` process.

    python benchmarks/cold_start.py [SCENE.toml] [--width 512 --height 512 --spp 4] [--repeat 3]

Cold: a fresh, empty ``NUMBA_CACHE_DIR`` (a temporary folder), so numba compiles every
kernel.  Warm: the same folder again, kernels loaded from the cache.  Each run is a new
process (``python -m raytrace render ... -q -o OUT.exr``), timed from spawn to exit;
cold is repeated ``repeat`` times with a new empty folder each time, best of each
printed with the spread, and the ratio cold / warm.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _run(cmd, cache):
    env = dict(os.environ, NUMBA_CACHE_DIR=cache)
    t = time.perf_counter()
    subprocess.run(cmd, env=env, check=True, capture_output=True, cwd=ROOT)
    return time.perf_counter() - t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scene", nargs="?", default="scenes/whitted.toml")
    ap.add_argument("--width", type=int, default=512)
    ap.add_argument("--height", type=int, default=512)
    ap.add_argument("--spp", type=int, default=4)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    cold, warm = [], []
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [
            sys.executable,
            "-m",
            "raytrace",
            "render",
            a.scene,
            "--width",
            str(a.width),
            "--height",
            str(a.height),
            "--spp",
            str(a.spp),
            "-q",
            "-o",
            os.path.join(tmp, "o.exr"),
        ]
        for i in range(a.repeat):
            cache = os.path.join(tmp, f"cache{i}")
            os.mkdir(cache)
            cold.append(_run(cmd, cache))
            warm.append(_run(cmd, cache))
        for _ in range(a.repeat):
            warm.append(_run(cmd, cache))
    print(f"{a.scene} {a.width}x{a.height} {a.spp} spp, whole process, EXR written")
    print(
        f"  cold (empty NUMBA_CACHE_DIR): best {min(cold):.2f} s, worst {max(cold):.2f} s "
        f"({len(cold)} runs)"
    )
    print(
        f"  warm (cached kernels):        best {min(warm):.2f} s, worst {max(warm):.2f} s "
        f"({len(warm)} runs)"
    )
    print(f"  ratio cold / warm (best) = {min(cold) / min(warm):.2f}")


if __name__ == "__main__":
    main()
