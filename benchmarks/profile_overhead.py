"""What the per-depth profiling counters cost: render with ``profile=False`` and ``True``
alternately in one process, best of N each, and print the ratio.

    python benchmarks/profile_overhead.py [SCENE.toml ...] [--width 512 --height 512 --spp 4]
                                          [--repeat 7]

Kernels are compiled (or loaded from cache) and the scene prepared once beforehand;
only the kernel time (``timings["trace"]``) is compared.  Alternating on/off in the same
run cancels slow drifts of a shared machine; best-of-N drops the interrupted runs.  The
spread (max / min of each series) is printed too, so a ratio inside the noise reads as such.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from raytrace.renderer import Prepared, render  # noqa: E402
from raytrace.scene import load_scene  # noqa: E402


def measure(path, width, height, spp, repeat):
    scene = load_scene(path)
    warm = render(scene, width=width, height=height, spp=spp, profile=True)  # compile both paths
    render(warm.scene)
    prep = Prepared(warm.scene)
    off, on = [], []
    for i in range(repeat):
        order = (False, True) if i % 2 == 0 else (True, False)
        for p in order:
            r = render(warm.scene, prepared=prep, profile=p)
            (on if p else off).append(r.timings["trace"])
    b_off, b_on = min(off), min(on)
    print(
        f"{path} {warm.scene.render.width}x{warm.scene.render.height} {spp} spp, "
        f"{repeat} x each, alternating"
    )
    print(
        f"  profile=False  best {b_off:.4f} s  median {sorted(off)[len(off) // 2]:.4f} s  "
        f"spread {max(off) / b_off:.2f}"
    )
    print(
        f"  profile=True   best {b_on:.4f} s  median {sorted(on)[len(on) // 2]:.4f} s  "
        f"spread {max(on) / b_on:.2f}"
    )
    print(
        f"  ratio on / off (best of {repeat}) = {b_on / b_off:.3f}   "
        f"(medians {sorted(on)[len(on) // 2] / sorted(off)[len(off) // 2]:.3f})"
    )
    return b_on / b_off


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenes", nargs="*", default=["scenes/whitted.toml", "scenes/cornell.toml"])
    ap.add_argument("--width", type=int, default=512)
    ap.add_argument("--height", type=int, default=512)
    ap.add_argument("--spp", type=int, default=4)
    ap.add_argument("--repeat", type=int, default=7)
    a = ap.parse_args()
    for s in a.scenes:
        measure(ROOT / s if not os.path.isabs(s) else s, a.width, a.height, a.spp, a.repeat)


if __name__ == "__main__":
    main()
