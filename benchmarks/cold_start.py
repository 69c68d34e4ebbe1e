"""Cold start against warm start of the whole ``raytrace render`` process.

    python benchmarks/cold_start.py [SCENE.toml] [--width 512 --height 512 --spp 4] [--repeat 3]

Cold: a fresh, empty ``NUMBA_CACHE_DIR`` (a temporary folder), so numba compiles every
kernel.  Warm: the same folder again, kernels loaded from the cache.  Each run is a new
process (``python -m raytrace render ... -q -o OUT.exr``), timed from spawn to exit;
cold is repeated ``repeat`` times with a new empty folder each time, best of each
printed with the spread, and the ratio cold / warm.

    python benchmarks/cold_start.py [SCENE] --ab BASE [--runs 10] [-- EXTRA RENDER ARGS]

A/B of the warm process: the same command run alternately from BASE (another copy of the
repository, e.g. ``git archive HEAD | tar -x -C /tmp/base``; run there with ``cwd=BASE``
so its ``raytrace`` package is the one imported) and from this tree, ``runs`` times each
after one warm-up run each (kernels loaded from the cache), and the medians, the best and
the ratio new / base of the medians printed.  Extra arguments after ``--`` go to
``raytrace render`` (``--protocol spd`` for an NFF database).

    python benchmarks/cold_start.py [SCENE] --ab BASE --cold [--runs 3]

The same A/B with every run cold: each process gets an empty kernel cache of its own
(``RAYTRACE_KERNEL_CACHE``), so both trees compile every kernel the render needs, and
nothing is warmed up first.

    python benchmarks/cold_start.py [SCENE] --floor [--runs 10]

The floor under any warm process built on numba, alternating with the warm render: a
process that imports numpy and numba, calls one trivial cached kernel and exits as ours
does (``os._exit`` after flushing, no interpreter teardown).  It loads the kernel as our
processes do, without numba's registry refresh (``import raytrace`` first:
:func:`raytrace.jitcache.lean_cache_loads`); with ``RAYTRACE_NUMBA_FULL_SETUP=1`` in the
environment both processes do numba's whole set-up instead (the floor before 2026-12-24's
fifth session).  Printed: medians and bests of both, and render / floor.  What the render
adds above the floor is ours to cut; the floor is not.
"""

from __future__ import annotations

import argparse
import itertools
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# Whole processes are timed as an installed raytrace runs: with its bytecode cached
# (PYTHONDONTWRITEBYTECODE, set in some shells, would recompile every edited module
# in every timed process).
os.environ.pop("PYTHONDONTWRITEBYTECODE", None)


def _run(cmd, cache):
    env = dict(os.environ, NUMBA_CACHE_DIR=cache)
    t = time.perf_counter()
    subprocess.run(cmd, env=env, check=True, capture_output=True, cwd=ROOT)
    return time.perf_counter() - t


def _alternate(runs, one, names, warm_up=True):
    """Time ``one(name)`` for the two ``names``: once each untimed (``warm_up``: kernels
    in each cache), then ``runs`` rounds, alternating which goes first; prints and
    returns the medians {name: seconds}."""
    import statistics

    for n in names if warm_up else ():
        one(n)
    times = {n: [] for n in names}
    for i in range(runs):
        for n in names if i % 2 == 0 else names[::-1]:
            times[n].append(one(n))
    med = {k: statistics.median(v) for k, v in times.items()}
    for k in names:
        print(f"  {k}: median {med[k]:.3f} s, best {min(times[k]):.3f} s")
    return med


def _ab(a, extra):
    """Alternate BASE and this tree, warm (or, with ``a.cold``, each run with an empty
    kernel cache of its own), ``a.runs`` times each."""
    base = Path(a.ab).resolve()
    scene = str((ROOT / a.scene).resolve())
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "o.exr")
        cmd = [sys.executable, "-m", "raytrace", "render", scene, "-q", "-o", out, *extra]
        fresh = itertools.count()

        def one(which):
            env = dict(os.environ)
            if a.cold:  # RAYTRACE_KERNEL_CACHE: this folder outright, whatever the sources
                env["RAYTRACE_KERNEL_CACHE"] = os.path.join(tmp, f"cache{next(fresh)}")
            t = time.perf_counter()
            subprocess.run(
                cmd, check=True, capture_output=True, env=env,
                cwd=base if which == "base" else ROOT,
            )  # fmt: skip
            return time.perf_counter() - t

        state = "cold (empty kernel cache)" if a.cold else "warm"
        print(f"{a.scene} {' '.join(extra)}: {state} whole process, {a.runs} runs each, "
              "alternating")  # fmt: skip
        med = _alternate(a.runs, one, ("base", "new"), warm_up=not a.cold)
    print(f"  ratio new / base (medians) = {med['new'] / med['base']:.3f}")


FLOOR = """
import os, sys
import raytrace  # numba's cache loads as ours: raytrace.jitcache.lean_cache_loads
import numpy as np
import numba

@numba.njit(cache=True)
def f(a):
    return a.sum()

f(np.ones(3))
sys.stdout.flush()
os._exit(0)
"""


def _floor(a, extra):
    """Alternate the warm render and the floor process ``a.runs`` times each."""
    with tempfile.TemporaryDirectory() as tmp:
        script = os.path.join(tmp, "floor.py")
        with open(script, "w") as fh:
            fh.write(FLOOR)
        out = os.path.join(tmp, "o.exr")
        render = [sys.executable, "-m", "raytrace", "render", a.scene, "-q", "-o", out, *extra]
        cmds = {"render": render, "floor": [sys.executable, script]}

        def one(which):
            t = time.perf_counter()
            subprocess.run(cmds[which], check=True, capture_output=True, cwd=ROOT)
            return time.perf_counter() - t

        print(f"{a.scene} {' '.join(extra)}: warm whole process against the numba floor")
        med = _alternate(a.runs, one, ("render", "floor"))
    print(f"  ratio render / floor (medians) = {med['render'] / med['floor']:.2f}")


def main():
    argv = sys.argv[1:]
    extra = argv[argv.index("--") + 1 :] if "--" in argv else []
    argv = argv[: argv.index("--")] if "--" in argv else argv
    ap = argparse.ArgumentParser()
    ap.add_argument("scene", nargs="?", default="scenes/whitted.toml")
    ap.add_argument("--width", type=int, default=512)
    ap.add_argument("--height", type=int, default=512)
    ap.add_argument("--spp", type=int, default=4)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--ab", metavar="BASE", help="A/B the warm process against BASE")
    ap.add_argument("--cold", action="store_true", help="with --ab: cold processes")
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--floor", action="store_true", help="the warm render against the floor")
    a = ap.parse_args(argv)
    if a.ab:
        return _ab(a, extra)
    if a.floor:
        return _floor(a, extra)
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
