"""Benchmarks against Mitsuba 3: time to equal quality, and raw primary-ray throughput.

(Not named mitsuba.py: the script's folder comes first on sys.path and would shadow the package.)

    python benchmarks/vs_mitsuba.py quality    [--scenes scenes/whitted.toml scenes/cornell.toml]
                                            [--size 256] [--ref-spp 2048] [--repeat 2]
    python benchmarks/vs_mitsuba.py throughput [--size 1024] [--subdiv 6] [--spp 1 4 16]
                                               [--repeat 3]

Mitsuba's variant is ``llvm_ad_rgb`` when a working libLLVM is found
(:func:`raytrace.reference.variant.choose_variant`; Debian's ``libllvm19`` with
``DRJIT_LIBLLVM_PATH=/usr/lib/x86_64-linux-gnu/libLLVM-19.so``), else ``scalar_rgb``;
the variant used is printed.

quality: for each scene at ``size`` pixels wide, a Mitsuba reference (our Whitted model as
a Mitsuba integrator, ``ref_spp`` samples, seeds 0..7) is rendered once.  Then both
renderers are swept over spp, each point a *whole process* (interpreter start, imports,
JIT or kernel cache load, scene conversion, render, EXR write), best of ``repeat``:
``raytrace render`` for ours, a child Python running ``mi.load_dict`` + ``mi.render`` +
EXR write for Mitsuba (different seeds from the reference).  Mean HDR-FLIP of each image
against the reference; the time each renderer needs to reach a given FLIP is
interpolated log-log between the sweep points, and the ratio Mitsuba / ours printed at
FLIP levels both sweeps cover.  Ours is swept twice: stratified spp, and Whitted's
adaptive sampler (``--adaptive THRESHOLD,MAX_LEVEL`` points); both are compared with
Mitsuba at the ``--targets`` FLIP levels (issue 11's 0.02 and 0.01).

throughput: a ``trimesh`` icosphere (subdivision 6 = 81,920 triangles) written to PLY,
a 45 degree pinhole, ``size x size`` pixels, primary rays only.  Ours: the renderer with
no lights and ``max_depth = 0`` (one camera ray per sample, kernel time only, best of
``repeat``); Mitsuba: the ``depth`` integrator on the same PLY and camera, ``mi.render``
wall time after a warm-up render (JIT done), best of ``repeat``.  Rays/s = size^2 * spp
/ seconds.  A third column replays our recorded rays through Embree alone
(:func:`raytrace.profiling.replay.replay_embree`), separating Embree's share from ours.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
# Whole processes are timed as an installed raytrace runs: with its bytecode cached
# (PYTHONDONTWRITEBYTECODE, set in some shells, would recompile every edited module
# in every timed process).
os.environ.pop("PYTHONDONTWRITEBYTECODE", None)
sys.path.insert(0, str(ROOT))

from raytrace.validation.reference.variant import choose_variant, llvm_env  # noqa: E402

_MI_RENDER = r"""
import sys, time
t0 = time.perf_counter()
scene_path, w, h, spp, seed, out, variant = sys.argv[1:8]
import mitsuba as mi
mi.set_variant(variant)
from raytrace import geometry
from raytrace.validation.reference import at_resolution
from raytrace.validation.reference.convert import to_mitsuba_dict
from raytrace.scene import load_scene
from raytrace.film import write_image
import numpy as np
sc = at_resolution(load_scene(scene_path), int(w), int(h))
d = to_mitsuba_dict(sc, geometry.build(sc), int(w), int(h), spp=int(spp), seed=int(seed))
img = np.array(mi.render(mi.load_dict(d), spp=int(spp), seed=int(seed)), np.float32)[..., :3]
write_image(out, img, ["R", "G", "B"])
"""

_MI_THROUGHPUT = r"""
import json, sys, time
ply, size, variant = sys.argv[1], int(sys.argv[2]), sys.argv[5]
spps, repeat = json.loads(sys.argv[3]), int(sys.argv[4])
import mitsuba as mi
import numpy as np
mi.set_variant(variant)
out = {}
for spp in spps:
    scene = mi.load_dict({"type": "scene", "integrator": {"type": "depth"},
        "mesh": {"type": "ply", "filename": ply},
        "sensor": {"type": "perspective", "fov": 45.0, "to_world": mi.ScalarTransform4f().look_at(
            origin=[0, 0, 2.6], target=[0, 0, 0], up=[0, 1, 0]),
            "sampler": {"type": "independent", "sample_count": spp},
            "film": {"type": "hdrfilm", "width": size, "height": size,
                     "rfilter": {"type": "box"}}}})
    img = np.array(mi.render(scene, spp=spp))  # JIT compile
    best = 1e30
    for r in range(repeat):
        t = time.perf_counter()
        img = np.array(mi.render(scene, spp=spp, seed=r + 1))
        best = min(best, time.perf_counter() - t)
    out[spp] = {"seconds": best, "hit_fraction": float((img[..., 0] > 0).mean())}
print("RESULT " + json.dumps(out))
"""


def _env(variant):
    env = llvm_env() if variant == "llvm_ad_rgb" else dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _timed_run(cmd, env, repeat):
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        r = subprocess.run(cmd, env=env, capture_output=True, text=True, cwd=ROOT)
        dt = time.perf_counter() - t
        if r.returncode != 0:
            raise RuntimeError(f"{cmd[:4]} failed: {r.stderr[-2000:]}")
        best = min(best, dt)
    return best


def _read_exr(path) -> np.ndarray:
    import OpenImageIO as oiio

    buf = oiio.ImageBuf(str(path))
    return np.asarray(buf.get_pixels(oiio.FLOAT))[..., :3]


def _interp_time(points, target):
    """Seconds to reach mean FLIP ``target``, log-log linear between sweep points
    (points: (seconds, flip) sorted by seconds); None outside the swept range."""
    for (t0, f0), (t1, f1) in zip(points, points[1:]):
        if (f0 - target) * (f1 - target) <= 0 and f0 != f1:
            a = (math.log(target) - math.log(f0)) / (math.log(f1) - math.log(f0))
            return math.exp(math.log(t0) + a * (math.log(t1) - math.log(t0)))
    return None


def quality(args):
    from raytrace.scene import load_scene
    from raytrace.validation.compare import flip
    from raytrace.validation.reference import ref_size, render_reference

    variant = choose_variant("auto")
    print(
        f"Mitsuba variant: {variant}"
        + (
            f" (DRJIT_LIBLLVM_PATH={llvm_env().get('DRJIT_LIBLLVM_PATH')})"
            if variant == "llvm_ad_rgb"
            else ""
        )
    )
    results = {}
    for s in args.scenes:
        scene = load_scene(ROOT / s)
        w, h = ref_size(scene, args.size)
        t = time.perf_counter()
        ref = render_reference(scene, spp=args.ref_spp, variant=variant, width=w, height=h).mean
        print(f"{s} {w}x{h}: reference {args.ref_spp} spp in {time.perf_counter() - t:.1f} s")
        ours, mits, adapt = [], [], []
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "o.exr"
            base = [sys.executable, "-m", "raytrace", "render", str(ROOT / s), "--width",
                    str(w), "--height", str(h), "-q", "-o", str(out)]  # fmt: skip
            for spp in args.ours_spp:
                sec = _timed_run(base + ["--spp", str(spp)], _env("scalar_rgb"), args.repeat)
                f = flip(_read_exr(out), ref)[0]
                ours.append((sec, f, spp))
                print(f"  ours    {spp:5d} spp  {sec:6.2f} s  FLIP {f:.4f}", flush=True)
            for spec in args.adaptive:
                sec = _timed_run(base + ["--adaptive", spec], _env("scalar_rgb"), args.repeat)
                f = flip(_read_exr(out), ref)[0]
                adapt.append((sec, f, spec))
                print(f"  ours adaptive {spec:9s} {sec:6.2f} s  FLIP {f:.4f}", flush=True)
            for spp in args.mitsuba_spp:
                cmd = [
                    sys.executable,
                    "-c",
                    _MI_RENDER,
                    str(ROOT / s),
                    str(w),
                    str(h),
                    str(spp),
                    "1000",
                    str(out),
                    variant,
                ]
                sec = _timed_run(cmd, _env(variant), args.repeat)
                f = flip(_read_exr(out), ref)[0]
                mits.append((sec, f, spp))
                print(f"  mitsuba {spp:5d} spp  {sec:6.2f} s  FLIP {f:.4f}", flush=True)
        rows = []
        for f_target in sorted({round(x[1], 4) for x in ours}, reverse=True):
            t_o = _interp_time(sorted((a, b) for a, b, _ in ours), f_target)
            t_m = _interp_time(sorted((a, b) for a, b, _ in mits), f_target)
            if t_o and t_m:
                rows.append((f_target, t_o, t_m, t_m / t_o))
                print(
                    f"  FLIP {f_target:.4f}: ours {t_o:.2f} s, Mitsuba {t_m:.2f} s, "
                    f"Mitsuba / ours = {t_m / t_o:.2f}"
                )
        targets = []
        m_pts = sorted((a, b) for a, b, _ in mits)
        for f_target in args.targets:
            t_m = _interp_time(m_pts, f_target)
            row = {"flip": f_target, "mitsuba": t_m}
            for name, pts in (("stratified", ours), ("adaptive", adapt)):
                t_o = _interp_time(sorted((a, b) for a, b, _ in pts), f_target)
                row[name] = t_o
                ratio = f"{t_m / t_o:.2f}" if t_o and t_m else "n/a (outside the sweep)"
                print(f"  target FLIP {f_target:.4f}, ours {name}: Mitsuba / ours = {ratio}")
            targets.append(row)
        results[s] = {"size": [w, h], "ours": ours, "adaptive": adapt, "mitsuba": mits,
                      "equal_quality": rows, "targets": targets}  # fmt: skip
    if args.json:
        Path(args.json).write_text(json.dumps({"variant": variant, **results}, indent=1))


def throughput(args):
    import numba
    import trimesh

    from raytrace.profiling.replay import replay_embree
    from raytrace.renderer import Prepared, render
    from raytrace.scene import scene_from_dict

    variant = choose_variant("auto")
    with tempfile.TemporaryDirectory() as tmp:
        ply = Path(tmp) / "ico.ply"
        mesh = trimesh.creation.icosphere(subdivisions=args.subdiv)
        mesh.export(ply)
        print(
            f"icosphere: {len(mesh.faces):,} triangles, {args.size}x{args.size}, Mitsuba {variant}"
        )
        scene = scene_from_dict(
            {
                "render": {"width": args.size, "height": args.size, "spp": 1, "max_depth": 0},
                "camera": {
                    "type": "perspective",
                    "position": [0, 0, 2.6],
                    "look_at": [0, 0, 0],
                    "fov": 45,
                },
                "materials": {"m": {"diffuse": 0.5}},
                "lights": [],
                "objects": [{"type": "mesh", "file": str(ply), "material": "m"}],
            },
            Path(tmp) / "t.toml",
        )
        r = subprocess.run(
            [
                sys.executable,
                "-c",
                _MI_THROUGHPUT,
                str(ply),
                str(args.size),
                json.dumps(args.spp),
                str(args.repeat),
                variant,
            ],
            env=_env(variant),
            capture_output=True,
            text=True,
        )
        line = [x for x in r.stdout.splitlines() if x.startswith("RESULT ")]
        if not line:
            raise RuntimeError(r.stderr[-2000:])
        mi_res = json.loads(line[0][7:])
        prep = None
        for spp in args.spp:
            warm = render(scene, spp=spp)
            prep = prep or Prepared(warm.scene)
            best = min(
                render(warm.scene, prepared=prep).timings["trace"] for _ in range(args.repeat)
            )
            n = args.size * args.size * spp
            assert warm.rays == n, (warm.rays, n)
            hit = float(warm.aovs["alpha"].mean())
            rec = render(warm.scene, prepared=prep, record=warm.rays_per_row).rays_traced
            chunks = np.zeros(64, np.int64)
            replay_embree(prep.embree.handle, rec[:1], chunks, numba.get_num_threads())
            t_e = float("inf")
            for _ in range(args.repeat):
                t0 = time.perf_counter()
                replay_embree(prep.embree.handle, rec, chunks, numba.get_num_threads())
                t_e = min(t_e, time.perf_counter() - t0)
            del rec
            m = mi_res[str(spp)]
            ours_rps, mi_rps, e_rps = n / best, n / m["seconds"], n / t_e
            print(
                f"  {spp:3d} spp: ours {ours_rps / 1e6:6.1f} M rays/s "
                f"({best:.3f} s, hits {hit:.2f}); "
                f"Mitsuba depth {mi_rps / 1e6:6.1f} M rays/s "
                f"({m['seconds']:.3f} s, hits {m['hit_fraction']:.2f}); "
                f"Embree alone on our rays {e_rps / 1e6:6.1f} M rays/s; "
                f"ours / Mitsuba = {ours_rps / mi_rps:.2f}, "
                f"Embree-alone / Mitsuba = {e_rps / mi_rps:.2f}",
                flush=True,
            )


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    q = sub.add_parser("quality")
    q.add_argument("--scenes", nargs="*", default=["scenes/whitted.toml", "scenes/cornell.toml"])
    q.add_argument("--size", type=int, default=256)
    q.add_argument("--ref-spp", type=int, default=2048)
    q.add_argument("--ours-spp", type=int, nargs="*", default=[1, 2, 4, 8, 16, 32, 64])
    q.add_argument("--mitsuba-spp", type=int, nargs="*", default=[4, 8, 16, 32, 64, 128, 256, 512])
    q.add_argument("--repeat", type=int, default=2)
    q.add_argument(
        "--adaptive",
        nargs="*",
        default=["0.2,1", "0.1,2", "0.05,3", "0.02,3", "0.01,4", "0.005,4"],
        help="our adaptive sampler's sweep (THRESHOLD,MAX_LEVEL each)",
    )
    q.add_argument("--targets", type=float, nargs="*", default=[0.02, 0.01])
    q.add_argument("--json")
    t = sub.add_parser("throughput")
    t.add_argument("--size", type=int, default=1024)
    t.add_argument("--subdiv", type=int, default=6)
    t.add_argument("--spp", type=int, nargs="*", default=[1, 4, 16])
    t.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    quality(a) if a.cmd == "quality" else throughput(a)


if __name__ == "__main__":
    main()
