"""Input preprocessing against input size: polygon triangulation and dict-scene validation.

    python benchmarks/input_scaling.py [--base DIR] [--repeat 3] [--max-n 300000] [--only A,B]

Cases, each at n = 10^3 ... ``--max-n`` (x10 steps, then ``--max-n``), best of ``repeat``:

* ``square``: one convex polygon, a square whose sides are cut into n / 4 edges each
  (collinear vertices), through :func:`raytrace.geometry.polygons.triangulate_polygons`
  (what an NFF ``p`` line of n vertices goes through);
* ``circle``: one convex polygon of n vertices on a circle;
* ``star``: one simple concave polygon of n vertices (radii 1 and 0.5 alternating), cut
  by ear clipping (``mapbox_earcut``), up to 10^5 (its time grows about as n^2);
* ``spheres-list``: :func:`raytrace.scene.scene_from_dict` of a scene with one
  ``spheres`` object of n spheres given as lists (as TOML gives them);
* ``objects``: the same of n / 10 separate ``sphere`` objects (one table each);
* ``boxes``: reading a TOML scene of n / 10 ``box`` objects, each with its own
  ``transform`` (scale, translate), and building its geometry (:func:`raytrace.scene.
  load_scene` + :func:`raytrace.geometry.build`: what a render does before Embree);
* ``export``: ``raytrace export --format mitsuba`` of a TOML scene of n / 100 boxes (one
  PLY file each, all committed together at the end);
* ``frames``: ``raytrace render --frames`` of n / 100 frames of an 8x8 animated scene,
  EXR and PNG each (for ``export`` and ``frames`` n counts 100 per file pair, so that
  their sizes stay in minutes).

Printed: seconds per case and size, and the log-log slope between the two largest sizes
(1: linear).  ``--base DIR`` (another copy of the repository, e.g. ``git archive REV |
tar -x -C DIR``) runs every case there too, alternating with this tree in the same run
(each in a child process, with that tree first on ``sys.path``), and prints base / new.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

_CHILD = r"""
import json, math, sys, time
sys.path.insert(0, sys.argv[1])
import numpy as np
from raytrace.geometry.polygons import triangulate_polygons
from raytrace.scene import scene_from_dict
case, n, repeat = sys.argv[2], int(sys.argv[3]), int(sys.argv[4])

def polygon(case, n):
    if case == "square":
        k = n // 4
        s = np.arange(k) / k
        uv = np.concatenate([np.stack([s, 0 * s], 1), np.stack([1 + 0 * s, s], 1),
                             np.stack([1 - s, 1 + 0 * s], 1), np.stack([0 * s, 1 - s], 1)])
    else:
        a = 2 * math.pi * np.arange(n) / n
        r = np.where(np.arange(n) % 2 == 0, 1.0, 0.5) if case == "star" else 1.0
        uv = np.stack([r * np.cos(a), r * np.sin(a)], 1)
    return np.concatenate([uv, np.zeros((len(uv), 1))], 1)

def scene(case, n):
    d = {"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]}, "materials": {"m": {}}}
    rng = np.random.default_rng(0)
    if case == "spheres-list":
        d["objects"] = [{"type": "spheres", "material": "m",
                         "centers": rng.random((n, 3)).tolist(), "radii": [0.01] * n}]
    else:
        d["objects"] = [{"type": "sphere", "material": "m", "radius": 0.01,
                         "center": c} for c in rng.random((n // 10, 3)).tolist()]
    return d

def toml(case, n, folder):
    head = ('[render]\nwidth = 8\nheight = 8\nspp = 1\n[camera]\nposition = [0, 0, 30]\n'
            'look_at = [0, 0, 0]\n[materials.m]\n[[lights]]\ntype = "point"\n'
            'position = [0, 9, 25]\nintensity = 50\n')
    if case in ("export", "boxes"):
        rng = np.random.default_rng(0)
        k = n // 100 if case == "export" else n // 10
        body = "".join('[[objects]]\ntype = "box"\nmaterial = "m"\n'
                       f'transform = [{{scale = 0.1}}, {{translate = {list(c)}}}]\n'
                       for c in (rng.random((k, 3)) * 20 - 10).round(4).tolist())
    else:
        body = (f'[animation]\nframes = {n // 100}\n[[objects]]\ntype = "sphere"\n'
                'material = "m"\ncenter = [0, 0, 0]\nradius = 1\n'
                'path = {curve = "bezier", points = [[-2, 0, 0], [0, 1, 0], [2, 0, 0]]}\n')
    f = folder / "s.toml"
    f.write_text(head + body)
    return f

best = math.inf
for _ in range(repeat):
    if case in ("export", "frames"):
        import shutil, tempfile
        from pathlib import Path
        from raytrace.cli import main
        folder = Path(tempfile.mkdtemp())
        scene = str(toml(case, n, folder))
        argv = (["export", scene, "--format", "mitsuba", "-o", str(folder / "out")]
                if case == "export" else
                ["render", scene, "--frames", "0:", "-o", str(folder / "f_#####.exr"),
                 "--png", str(folder / "f_#####.png"), "-q"])
        t = time.perf_counter()
        rc = main(argv)
        best = min(best, time.perf_counter() - t)
        shutil.rmtree(folder)
        assert rc == 0, rc
        continue
    if case == "boxes":
        import shutil, tempfile
        from pathlib import Path
        from raytrace import geometry
        from raytrace.scene import load_scene
        folder = Path(tempfile.mkdtemp())
        path = toml(case, n, folder)
        t = time.perf_counter()
        geometry.build(load_scene(path))
        best = min(best, time.perf_counter() - t)
        shutil.rmtree(folder)
        continue
    if case in ("square", "circle", "star"):
        v = polygon(case, n)
        t = time.perf_counter()
        triangulate_polygons(v, [len(v)], [0])
    else:
        d = scene(case, n)
        t = time.perf_counter()
        scene_from_dict(d, "x.toml")
    best = min(best, time.perf_counter() - t)
print(json.dumps(best))
"""

CASES = {
    "square": None,
    "circle": None,
    "star": 100_000,
    "spheres-list": None,
    "objects": None,
    "boxes": None,
    "export": 300_000,
    "frames": 300_000,
}


def _time(tree: Path, case: str, n: int, repeat: int) -> float:
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    r = subprocess.run([sys.executable, "-c", _CHILD, str(tree), case, str(n), str(repeat)],
                       capture_output=True, text=True, env=env, cwd=tree)  # fmt: skip
    if r.returncode != 0:
        raise SystemExit(f"{tree}: {case} at {n}: {r.stderr.strip().splitlines()[-1]}")
    return json.loads(r.stdout)


def _slope(sizes, times) -> str:
    if len(sizes) < 2 or min(times[-2:]) <= 0:
        return "-"
    return f"{math.log(times[-1] / times[-2]) / math.log(sizes[-1] / sizes[-2]):.2f}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--base", type=Path, help="another copy of the repository to compare")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--max-n", type=int, default=300_000)
    ap.add_argument("--only", help="comma-separated cases (default: all)")
    a = ap.parse_args()
    only = set(a.only.split(",")) if a.only else set(CASES)
    if only - set(CASES):
        ap.error(f"--only: unknown case(s) {', '.join(sorted(only - set(CASES)))}")
    trees = [("new", ROOT)] + ([("base", a.base.resolve())] if a.base else [])
    print(f"machine: {os.cpu_count()} cores, python {sys.version.split()[0]}; best of {a.repeat}")
    for case, cap in CASES.items():
        if case not in only:
            continue
        top = min(a.max_n, cap or a.max_n)
        sizes = [n for n in (10**3, 10**4, 10**5, 10**6) if n < top] + [top]
        res = {name: [] for name, _ in trees}
        if case in ("export", "frames"):  # kernels compiled or loaded, modules cached
            for _name, tree in trees:
                _time(tree, case, sizes[0], 1)
        for n in sizes:
            for name, tree in trees:  # alternating, size by size
                res[name].append(_time(tree, case, n, a.repeat))
        for name, _ in trees:
            row = "  ".join(f"{n:>7,}: {t:8.4f} s" for n, t in zip(sizes, res[name]))
            print(f"{case:13s} {name:4s} {row}  slope {_slope(sizes, res[name])}")
        if a.base:
            ratio = "  ".join(f"{n:>7,}: {b / t:7.2f}" for n, t, b in
                              zip(sizes, res["new"], res["base"]))  # fmt: skip
            print(f"{case:13s} base / new {ratio}")


if __name__ == "__main__":
    main()
