"""A/B timings of the Whitted row kernel, alternating in one process (same data, same
threads), for the claims in docs/benchmarks.md section 3.  (Revisions with camera packets
render bands of rows, one packet tile high; the rows per call below are then rows.)

    python benchmarks/kernel_ab.py revisions [--old REV] [--new REV]  # whitted.py at 2 revisions
    python benchmarks/kernel_ab.py variants                  # unused code paths compiled in / out
    python benchmarks/kernel_ab.py dealing                   # rows dealt to threads / in blocks

Common options: SCENE (default scenes/whitted.toml), --width/--height/--spp, --repeat N
(default 20: N alternating rounds; min and median of each side are printed, and new / old).

``revisions`` (with the variant mask the scene needs) loads
``raytrace/integrators/whitted.py`` as it was at each revision (``git show``; ``--new``
defaults to the working tree) as two modules and runs each one's
``_render_rows`` with the same scene arrays and the same rows (64 per call, dealt to the
threads: by ``prange`` inside revisions whose kernel is parallel, by
:func:`raytrace.renderer.trace_in_threads` for later ones), uncached, so only the kernel
differs.  Both revisions must take the scene
arguments in the current order (true back to f009f95; the variant slot was a bool then).
``variants`` runs the current kernel with the variant mask of a plain render (0) against
the mask with culling and Gouraud shading compiled in (V_CULL | V_GOURAUD) on a scene that
uses neither, so the image is the same and only the dead code differs.  ``dealing`` runs the
current kernel with the rows dealt to the threads in turn against contiguous blocks, for 16
and 64 rows per call.
"""

from __future__ import annotations

import argparse
import importlib.util
import inspect
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numba
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from raytrace import camera as cam_mod  # noqa: E402
from raytrace.film import N_CHANNELS  # noqa: E402
from raytrace.integrators import whitted as W  # noqa: E402
from raytrace.renderer import Prepared, trace_in_threads  # noqa: E402
from raytrace.scene import load_scene  # noqa: E402
from raytrace.scene.settings import with_settings  # noqa: E402

KERNEL = "raytrace/integrators/whitted.py"


def _module(source: str, name: str, tmp: Path):
    """The kernel source as a stand-alone, uncached module."""
    src = (
        source.replace("from .. import config", "from raytrace import config")
        .replace("from ..", "from raytrace.")
        .replace("cache=True", "cache=False")
    )
    path = tmp / f"{name}.py"
    path.write_text(src)
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


class Setup:
    def __init__(self, scene_path, width, height, spp):
        self.scene = with_settings(
            load_scene(Path(scene_path)), width=width, height=height, spp=spp
        )
        self.prep = Prepared(self.scene)
        self.rs = self.scene.render

    def run(self, mod, variant, chunk=64, deal=True):
        """One render with ``mod._render_rows``; returns (seconds, film)."""
        rs, p = self.rs, self.prep
        H, Wd = rs.height, rs.width
        nx, ny = W.sample_grid(rs.spp)
        film = np.zeros((H, Wd, N_CHANNELS), np.float32)
        counts = np.zeros((H, W.N_COUNTERS), np.int64)
        args = (
            nx,
            ny,
            rs.seed,
            rs.jitter,
            rs.max_depth,
            cam_mod.pack(self.scene.camera),
            np.array(rs.background, float),
            np.array(rs.ambient, float),
            variant,
            # revisions before image textures take the geometry tuple without the texels
            p.geo_args() if hasattr(mod, "texture_kd") else p.geo_args()[:11],
            p.mats,
            p.lights,
            film,
            counts,
            np.zeros((0, 8), np.float32),
            np.zeros(H, np.int64),
            np.zeros((0, 0, 0), np.int64),
        )
        # revisions with camera packets render bands of tile[1] rows and take the tile last
        th = 1
        if hasattr(mod, "packet_tile"):
            tile = mod.packet_tile(rs.spp)
            args, th = args + (tile,), int(tile[1])
        # revisions whose kernels stop on an interrupt take the stop flag last
        if "halt" in inspect.signature(mod._render_rows.py_func).parameters:
            args = args + (np.zeros(1, np.int64),)
        n_units, chunk = -(-H // th), max(1, chunk // th)
        nt = numba.get_num_threads()
        # the kernel itself (not trace_rows), which every revision has under this name
        kernel = mod._render_rows
        t = time.perf_counter()
        if kernel.targetoptions.get("parallel"):
            # revisions before 2026-12-21 (late): a prange over each call's rows, dealt
            for r0 in range(0, n_units, chunk):
                r1 = min(n_units, r0 + chunk)
                rows = np.arange(r0, r1, dtype=np.int64)
                if deal:
                    rows = np.concatenate([rows[k::nt] for k in range(nt)])
                kernel(p.embree.handle, rows, Wd, H, *args)
        else:  # a kernel without the GIL, on the renderer's threads
            trace_in_threads(lambda h, b, w, hh, a: kernel(h, b, w, hh, *a), p.embree.handle,
                             np.arange(n_units, dtype=np.int64), Wd, H, args,
                             max(1, chunk // nt), deal=deal)  # fmt: skip
        return time.perf_counter() - t, film


def compare(setup, cases, repeat):
    """cases: [(label, callable returning (seconds, film))]; alternating rounds."""
    films = [fn()[1] for _, fn in cases]  # compile, warm up
    times = [[] for _ in cases]
    for _ in range(repeat):
        for i, (_, fn) in enumerate(cases):
            times[i].append(fn()[0])
    base_min, base_med = min(times[0]), float(np.median(times[0]))
    for (label, _), t, film in zip(cases, times, films):
        same = (
            "same image"
            if np.array_equal(film[..., :3], films[0][..., :3])
            else f"max |d image| {np.abs(film[..., :3] - films[0][..., :3]).max():.2g}"
        )
        print(
            f"  {label:34s} min {min(t):.4f} s  median {np.median(t):.4f} s  "
            f"/ first: min {min(t) / base_min:.3f}  median {np.median(t) / base_med:.3f}  ({same})"
        )


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("mode", choices=["revisions", "variants", "dealing"])
    ap.add_argument("scene", nargs="?", default="scenes/whitted.toml")
    ap.add_argument(
        "--old", default="f009f95", help="git revision for 'revisions' (default f009f95)"
    )
    ap.add_argument("--new", default=None, help="git revision (default: the working tree)")
    ap.add_argument("--width", type=int, default=512)
    ap.add_argument("--height", type=int, default=512)
    ap.add_argument("--spp", type=int, default=4)
    ap.add_argument("--repeat", type=int, default=20)
    a = ap.parse_args()
    setup = Setup(ROOT / a.scene, a.width, a.height, a.spp)
    print(
        f"{a.scene} {setup.rs.width}x{setup.rs.height} {setup.rs.spp} spp, {a.repeat} alternating "
        f"rounds, {numba.get_num_threads()} threads"
    )
    plain = W.KernelVariant(0)
    if a.mode == "revisions":
        # the code paths this scene needs (culling, Gouraud), as the renderer compiles them
        p = setup.prep
        plain = W.KernelVariant(
            (W.V_CULL if p.has_cull else 0) | (W.V_GOURAUD if p.has_gouraud else 0)
        )

        def source(rev):
            if rev is None:
                return (ROOT / KERNEL).read_text()
            return subprocess.run(
                ["git", "show", f"{rev}:{KERNEL}"],
                cwd=ROOT,
                check=True,
                capture_output=True,
                text=True,
            ).stdout

        with tempfile.TemporaryDirectory() as tmp:
            old = _module(source(a.old), "kernel_old", Path(tmp))
            new = _module(source(a.new), "kernel_new", Path(tmp))
            variant_old = plain if hasattr(old, "KernelVariant") else setup.prep.has_cull
            variant_new = plain if hasattr(new, "KernelVariant") else setup.prep.has_cull
            compare(
                setup,
                [
                    (f"whitted.py at {a.old}", lambda: setup.run(old, variant_old)),
                    (
                        f"whitted.py at {a.new or 'working tree'}",
                        lambda: setup.run(new, variant_new),
                    ),
                ],
                a.repeat,
            )
    elif a.mode == "variants":
        if setup.prep.has_cull or setup.prep.has_gouraud:
            sys.exit("variants: pick a scene without cull_backfaces and Gouraud shading")
        both = W.KernelVariant(W.V_CULL | W.V_GOURAUD)
        compare(
            setup,
            [
                ("plain render (mask 0)", lambda: setup.run(W, plain)),
                ("cull + Gouraud compiled in", lambda: setup.run(W, both)),
            ],
            a.repeat,
        )
    else:
        compare(
            setup,
            [
                ("64 rows per call, dealt", lambda: setup.run(W, plain, 64, True)),
                ("64 rows per call, blocks", lambda: setup.run(W, plain, 64, False)),
                ("16 rows per call, dealt", lambda: setup.run(W, plain, 16, True)),
                ("16 rows per call, blocks", lambda: setup.run(W, plain, 16, False)),
            ],
            a.repeat,
        )


if __name__ == "__main__":
    main()
