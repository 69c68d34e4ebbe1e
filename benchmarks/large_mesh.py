"""Loading and building large meshes: ours against Mitsuba 3, and against the triangle count.

    python benchmarks/large_mesh.py [--levels 5,6,7,8] [--repeat 2]

For each icosphere subdivision level (``trimesh.creation.icosphere``: 20 x 4^level
triangles; level 8 is 1.3 M) a binary PLY is written to a temporary folder, then, each in
its own child process (so each has its own peak RSS, from ``os.wait4``) and best of
REPEAT:

* ours: a scene with that mesh (phong shading, so vertex normals are made) through
  ``raytrace.renderer.Prepared``: mesh file read, geometry (world-space arrays, normals)
  and the Embree BVH; the seconds of each stage;
* Mitsuba 3 (the variant the reference tools pick): ``mi.load_dict`` of a scene with the
  ``ply`` shape, which reads the file and builds Mitsuba's acceleration structure.

Imports and each system's one-time set-up are outside the timed part in both:
``mi.set_variant`` for Mitsuba; for us numba's, which the first call of any compiled
function pays (0.2 - 0.4 s of loading numba's typing and lowering registries; a render
pays it once, at the first kernel it loads), triggered by compiling a trivial function,
and trimesh's import (about 0.1 s; the first mesh file read imports it). Figures are
for this machine in this run: quote the ratios.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

OURS = """
import json, sys, time
from raytrace.scene import scene_from_dict
from raytrace.renderer import Prepared
path = sys.argv[1]
d = {"camera": {"type": "perspective", "position": [0, 0, 4], "look_at": [0, 0, 0]},
     "materials": {"m": {"diffuse": 0.5}},
     "objects": [{"type": "mesh", "file": path, "material": "m", "shading": "phong"}]}
import numba, trimesh.exchange.ply  # imported lazily by the first mesh file read
numba.njit(lambda x: x + 1)(1)  # numba's one-time set-up, as mi.set_variant is Mitsuba's
t0 = time.perf_counter()
scene = scene_from_dict(d, path + ".toml")
t1 = time.perf_counter()
p = Prepared(scene)
t2 = time.perf_counter()
print(json.dumps({"scene": t1 - t0, "geometry": p.timings["geometry"],
                  "accel": p.timings["accel"], "total": t2 - t0,
                  "triangles": int(len(p.geometry.faces))}))
"""

MITSUBA = """
import json, sys, time
import mitsuba as mi
from raytrace.validation.reference.variant import choose_variant
mi.set_variant(choose_variant("auto"))
t0 = time.perf_counter()
scene = mi.load_dict({"type": "scene", "m": {"type": "ply", "filename": sys.argv[1]}})
t1 = time.perf_counter()
print(json.dumps({"total": t1 - t0, "variant": mi.variant()}))
"""


def _child(code: str, ply: Path, env=None) -> tuple[dict, int]:
    with tempfile.TemporaryFile("w+") as out:
        child = subprocess.Popen(
            [sys.executable, "-c", code, str(ply)], stdout=out, stderr=subprocess.PIPE,
            cwd=ROOT, env=env,
        )  # fmt: skip
        _, status, usage = os.wait4(child.pid, 0)
        err = child.stderr.read().decode()
        if status:
            sys.exit(err)
        out.seek(0)
        return json.loads(out.read().strip().splitlines()[-1]), usage.ru_maxrss * 1024


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--levels", default="5,6,7,8")
    ap.add_argument("--repeat", type=int, default=2)
    a = ap.parse_args()
    import trimesh

    from raytrace.validation.reference.variant import llvm_env

    env = llvm_env()
    print(
        f"{'triangles':>10} {'ours s':>8} {'(geometry':>9} {'accel)':>7} {'us/tri':>7} "
        f"{'RSS MB':>7} {'Mitsuba s':>9} {'RSS MB':>7} {'Mitsuba/ours':>12}"
    )
    with tempfile.TemporaryDirectory() as tmp:
        for level in [int(x) for x in a.levels.split(",")]:
            ply = Path(tmp) / f"ico{level}.ply"
            m = trimesh.creation.icosphere(subdivisions=level)
            ply.write_bytes(m.export(file_type="ply"))
            ours = min((_child(OURS, ply) for _ in range(a.repeat)), key=lambda r: r[0]["total"])
            mits = min(
                (_child(MITSUBA, ply, env) for _ in range(a.repeat)),
                key=lambda r: r[0]["total"],
            )
            o, orss = ours
            mt, mrss = mits
            n = o["triangles"]
            print(
                f"{n:>10,} {o['total']:>8.3f} {o['geometry']:>9.3f} {o['accel']:>7.3f} "
                f"{o['total'] / n * 1e6:>7.2f} {orss / 1e6:>7.0f} {mt['total']:>9.3f} "
                f"{mrss / 1e6:>7.0f} {mt['total'] / o['total']:>12.2f}  ({mt['variant']})",
                flush=True,
            )
            time.sleep(0.1)


if __name__ == "__main__":
    main()
