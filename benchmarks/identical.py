"""Bit-identity check between two versions of raytrace: render every scene, compare.

    python benchmarks/identical.py render OUT [--tree PATH] [--size 96x72] [--spp 2]
    python benchmarks/identical.py compare A B

``render`` runs ``python -m raytrace render`` (the command line, which every version has)
for every ``scenes/*.toml`` with the Whitted tracer, the raster engine's z-buffer and its
painter's algorithm, writing OUT/NAME.ENGINE.exr and .png.  ``--tree`` renders with the
raytrace package found at PATH (a checkout of another revision, e.g. from
``git worktree add /tmp/base REV``) instead of this one.  ``compare`` reads every EXR in
A and its namesake in B through OpenImageIO and requires every channel of every pixel to
be the same float (NaN never occurs: the film is finite); EXR header metadata (times)
is ignored.  PNGs are compared too, and reported separately.  Exit status 1 when any
EXR differs.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
ENGINES = {
    "trace": [],
    "zbuffer": ["--engine", "raster"],
    "painter": ["--engine", "raster", "--visibility", "painter"],
}


def render_all(out: Path, tree: Path, size: str, spp: int) -> int:
    out.mkdir(parents=True, exist_ok=True)
    w, h = size.split("x")
    env = dict(os.environ, PYTHONPATH=str(tree))
    failed = 0
    for scene in sorted((ROOT / "scenes").glob("*.toml")):
        for name, extra in ENGINES.items():
            stem = out / f"{scene.stem}.{name}"
            cmd = [
                sys.executable,
                "-m",
                "raytrace",
                "render",
                str(scene),
                "-o",
                f"{stem}.exr",
                "--png",
                f"{stem}.png",
                "--width",
                w,
                "--height",
                h,
                "-q",
                *extra,
            ]
            if name == "trace":
                cmd += ["--spp", str(spp)]
            r = subprocess.run(cmd, env=env, cwd=str(tree), capture_output=True, text=True)
            status = "ok" if r.returncode == 0 else f"FAILED ({r.stderr.strip()[-300:]})"
            failed += r.returncode != 0
            print(f"{scene.name:32s} {name:8s} {status}", flush=True)
    return 1 if failed else 0


def _read(path: Path) -> np.ndarray:
    import OpenImageIO as oiio

    inp = oiio.ImageInput.open(str(path))
    spec = inp.spec()
    fmt = oiio.FLOAT if path.suffix == ".exr" else oiio.UINT8
    px = np.asarray(inp.read_image(fmt)).reshape(spec.height, spec.width, spec.nchannels)
    names = tuple(spec.channelnames)
    inp.close()
    return px, names


def compare(a: Path, b: Path) -> int:
    bad_exr = bad_png = 0
    n = 0
    for suffix in (".exr", ".png"):
        for pa in sorted(a.glob(f"*{suffix}")):
            pb = b / pa.name
            if not pb.is_file():
                print(f"{pa.name}: missing in {b}")
                bad_exr += suffix == ".exr"
                continue
            xa, na = _read(pa)
            xb, nb = _read(pb)
            n += 1
            if na != nb or xa.shape != xb.shape:
                print(f"{pa.name}: channels or size differ ({na} {xa.shape} vs {nb} {xb.shape})")
                bad_exr += suffix == ".exr"
                continue
            diff = xa != xb
            if diff.any():
                worst = np.abs(xa.astype(np.float64) - xb.astype(np.float64)).max()
                chans = sorted({na[c] for c in np.nonzero(diff.any(axis=(0, 1)))[0]})
                print(
                    f"{pa.name}: {int(diff.any(axis=2).sum())} pixels differ "
                    f"(channels {', '.join(chans)}; largest difference {worst:g})"
                )
                bad_exr += suffix == ".exr"
                bad_png += suffix == ".png"
    print(f"compared {n} files: {bad_exr} EXR and {bad_png} PNG files differ")
    return 1 if bad_exr else 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("render")
    r.add_argument("out", type=Path)
    r.add_argument("--tree", type=Path, default=ROOT)
    r.add_argument("--size", default="96x72")
    r.add_argument("--spp", type=int, default=2)
    c = sub.add_parser("compare")
    c.add_argument("a", type=Path)
    c.add_argument("b", type=Path)
    args = p.parse_args(argv)
    if args.cmd == "render":
        return render_all(args.out.resolve(), args.tree.resolve(), args.size, args.spp)
    return compare(args.a, args.b)


if __name__ == "__main__":
    sys.exit(main())
