"""What cutting concave polygon faces costs when an OBJ of polygons is read.

    python benchmarks/obj_polygons.py --ab BASE [--size 700] [--runs 5]

Writes three OBJ files to a temporary folder: a grid of ``size`` x ``size`` textured quads
(``f v/vt ...``, a wavy height field: 490,000 quads, 52 MB at the default size),
icosphere(7) (327,680 triangles, 12.8 MB) and 100,000 concave quads whose fan is wrong
(every one cut: what the right triangles cost; the old tree's are wrong), then reads each
with
``raytrace.geometry.shapes.read_mesh_file`` in a fresh process (its first read: the mesh
cache is per process), alternately from BASE (another copy of the repository, e.g.
``git archive HEAD~ | tar -x -C /tmp/base``) and from this tree, ``runs`` times each.
Printed: the medians and the ratio this tree / BASE for each file.  Every quad of the
grid is convex, so both trees give the same triangles there; the difference is the check that
finds the faces a fan would cut wrongly (:func:`raytrace.geometry.polygons.not_fans`):
one regular-expression search for a face of four or more references, then, where there
is one, a jitted scan of the text (:mod:`raytrace.geometry.obj_scan`; the process pays
numba's import, which a render pays anyway).
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

READ = """
import sys, time
sys.path.insert(0, sys.argv[1])
from raytrace.geometry.shapes import read_mesh_file
t = time.perf_counter()
m = read_mesh_file(sys.argv[2])
print(time.perf_counter() - t, len(m.faces))
"""


def _write(folder: Path, size: int) -> list[Path]:
    import numpy as np
    import trimesh

    x, y = np.meshgrid(np.arange(size + 1.0), np.arange(size + 1.0))
    v = np.stack([x.ravel(), y.ravel(), np.sin(0.1 * x.ravel()) * np.cos(0.1 * y.ravel())], 1)
    i = np.arange(size)[None, :] + (size + 1) * np.arange(size)[:, None]
    q = np.stack([i, i + 1, i + size + 2, i + size + 1], -1).reshape(-1, 4) + 1
    quads = folder / "quads.obj"
    with open(quads, "w") as f:
        f.writelines(f"v {x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in v)
        f.writelines(f"vt {x / size:.5f} {y / size:.5f}\n" for x, y, _ in v)
        f.writelines(f"f {a}/{a} {b}/{b} {c}/{c} {d}/{d}\n" for a, b, c, d in q)
    ico = folder / "icosphere7.obj"
    trimesh.creation.icosphere(7).export(ico)
    # 100,000 concave quads ("darts" whose notch is at v1: the fan from v0 is wrong, so
    # every one is cut; the old tree fans them, wrongly)
    darts = folder / "concave_quads.obj"
    dart = np.array([(2, 0), (1, 0.5), (1, 2), (0, 0)], float)
    k = np.arange(100_000)
    at = np.stack([(k % 300) * 3.0, (k // 300) * 3.0], 1)
    v = (at[:, None, :] + dart[None]).reshape(-1, 2)
    with open(darts, "w") as f:
        f.writelines(f"v {x:.6f} {y:.6f} 0\n" for x, y in v)
        f.writelines(f"f {4 * i + 1} {4 * i + 2} {4 * i + 3} {4 * i + 4}\n" for i in k)
    return [quads, ico, darts]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ab", required=True, metavar="BASE")
    ap.add_argument("--size", type=int, default=700)
    ap.add_argument("--runs", type=int, default=5)
    a = ap.parse_args()
    trees = {"base": Path(a.ab).resolve(), "new": ROOT}
    with tempfile.TemporaryDirectory(prefix="raytrace-objpoly-") as tmp:
        for path in _write(Path(tmp), a.size):
            got = {k: [] for k in trees}
            faces = {}
            for _ in range(a.runs):
                for name, tree in trees.items():
                    out = subprocess.run([sys.executable, "-c", READ, str(tree), str(path)],
                                         capture_output=True, text=True, check=True)  # fmt: skip
                    seconds, n = out.stdout.split()
                    got[name].append(float(seconds))
                    faces[name] = int(n)
            med = {k: statistics.median(v) for k, v in got.items()}
            print(f"{path.name} ({path.stat().st_size / 1e6:.0f} MB, {faces['new']:,} triangles; "
                  f"base {faces['base']:,}): base {med['base']:.3f} s, new {med['new']:.3f} s "
                  f"(medians of {a.runs}, alternating); new / base = "
                  f"{med['new'] / med['base']:.3f}")  # fmt: skip


if __name__ == "__main__":
    main()
