"""A/B of the whole render kernel between two copies of the repository, alternating.

    python benchmarks/tree_ab.py BASE [SCENE.toml ...] [--width 512 --height 512 --spp 4]
                                 [--rounds 10] [--spd]

BASE is another copy of the repository (``git archive REV | tar -x -C /tmp/base``).
Unlike ``kernel_ab.py revisions``, which swaps only ``integrators/whitted.py``, this
compares every module the kernel is built from (shading, lights, Embree calls, camera).

For each scene, two long-lived worker processes are started, one importing ``raytrace``
from BASE and one from this tree, each with its own kernel cache (numba's cache key is
the kernel source, so both stay warm).  Each loads the scene and renders it once to warm
up; then, ``rounds`` times, each is asked in turn to render once more, and it answers with
the tracing time (``RenderResult.timings["trace"]``: the kernel alone, no start-up, no
film writing).  Printed per scene: min and median of each side, and new / base for both
(below 1: the new tree is faster), with each side's image checksum so a change that
alters the image shows up.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

WORKER = r"""
import hashlib, json, sys
sys.path.insert(0, sys.argv[1])
from raytrace.renderer import Prepared, render
from raytrace.scene import load_scene
w, h, spp, spd = (int(x) for x in sys.argv[3:7])
if spd:  # the SPD protocol's render: 513 x 513 corner rays, no tree cutoff
    from raytrace import spd as spd_mod
    scene = spd_mod.corner_scene(load_scene(sys.argv[2], twosided_patches=True))
    kw = dict(tree_cutoff=False)
    res = render(scene, **kw)
else:
    scene = load_scene(sys.argv[2])
    kw = {}
    res = render(scene, width=w, height=h, spp=spp)
prep = Prepared(res.scene)
digest = hashlib.sha1(res.film.tobytes()).hexdigest()[:12]
print(json.dumps({"ready": digest}), flush=True)
for line in sys.stdin:
    r = render(res.scene, prepared=prep, **kw)
    print(json.dumps({"trace": r.timings["trace"]}), flush=True)
"""


def _worker(tree, scene, a):
    args = [str(tree), str(scene), str(a.width), str(a.height), str(a.spp), str(int(a.spd))]
    return subprocess.Popen(
        [sys.executable, "-c", WORKER, *args],
        cwd=tree,
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
    )


def _ask(p):
    p.stdin.write("go\n")
    p.stdin.flush()
    return json.loads(p.stdout.readline())["trace"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("base", type=Path)
    ap.add_argument("scenes", nargs="*", default=["scenes/whitted.toml", "scenes/cornell.toml"])
    ap.add_argument("--width", type=int, default=512)
    ap.add_argument("--height", type=int, default=512)
    ap.add_argument("--spp", type=int, default=4)
    ap.add_argument("--rounds", type=int, default=10)
    ap.add_argument(
        "--spd",
        action="store_true",
        help="render as --protocol spd does (513x513 corner rays, no tree cutoff)",
    )
    a = ap.parse_args()
    base = a.base.resolve()
    for scene in a.scenes:
        path = (ROOT / scene).resolve()
        procs = {"base": _worker(base, path, a), "new": _worker(ROOT, path, a)}
        try:
            digests = {k: json.loads(p.stdout.readline())["ready"] for k, p in procs.items()}
            times = {"base": [], "new": []}
            for _ in range(a.rounds):
                for k in ("base", "new"):
                    times[k].append(_ask(procs[k]))
        finally:
            for p in procs.values():
                p.stdin.close()
                p.wait()
        mins = {k: min(v) for k, v in times.items()}
        meds = {k: statistics.median(v) for k, v in times.items()}
        shape = "--protocol spd" if a.spd else f"{a.width}x{a.height} {a.spp} spp"
        print(f"{scene} {shape}, {a.rounds} rounds")
        for k in ("base", "new"):
            print(f"  {k:4s} min {mins[k]:.4f} s  median {meds[k]:.4f} s  image {digests[k]}")
        print(
            f"  new / base: min {mins['new'] / mins['base']:.3f}  "
            f"median {meds['new'] / meds['base']:.3f}"
        )


if __name__ == "__main__":
    main()
