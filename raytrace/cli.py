"""Command line: ``raytrace render | reference | compare | report | profile``.

User mistakes (a malformed scene, a missing file, a bad option) print one line and exit
with status 2, never a traceback.  The CLI only parses arguments and calls the library;
it never touches a kernel.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from . import __version__
from .errors import UserError


def _positive(name):
    def parse(text):
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name}: expected an integer, got {text!r}") from None
        if v < (0 if name == "--max-depth" else 1):
            raise argparse.ArgumentTypeError(f"{name}: expected a {'non-negative' if name == '--max-depth' else 'positive'} integer, got {v}")
        return v
    return parse


def _float(text):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if v != v or v in (float("inf"), float("-inf")):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return v


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2, as for scene errors
        self.exit(2, f"{self.prog}: {message}\n")


def _fmt_count(n: int) -> str:
    return f"{n:,}"


def summary_line(scene_path, result) -> str:
    """The one-line summary printed after a render."""
    rs = result.scene.render
    c = result.counts
    return (f"{scene_path}: {rs.width}x{rs.height}, {result.spp} spp in {result.seconds:.2f} s; "
            f"{_fmt_count(result.rays)} rays (camera {_fmt_count(c['camera'])}, shadow {_fmt_count(c['shadow'])}, "
            f"reflection {_fmt_count(c['reflection'])}, refraction {_fmt_count(c['refraction'])}); "
            f"{result.rays / max(result.timings['trace'], 1e-9) / 1e6:.2f} M rays/s")


def cmd_render(args) -> int:
    from .output import write_render
    from .renderer import render
    from .scene import load_scene

    scene = load_scene(args.scene)
    out = Path(args.output) if args.output else Path(Path(args.scene).stem + ".exr")
    if out.suffix.lower() not in (".exr", ".png"):
        raise UserError(f"-o {out}: expected a .exr or .png file name")
    if not out.parent.is_dir() and str(out.parent):
        raise UserError(f"-o {out}: folder {out.parent} does not exist")
    if args.png and not Path(args.png).parent.is_dir() and str(Path(args.png).parent):
        raise UserError(f"--png {args.png}: folder {Path(args.png).parent} does not exist")
    bar = None
    if not args.quiet:
        from tqdm import tqdm

        bar = tqdm(total=args.height or scene.render.height, unit="row", desc="render",
                   file=sys.stderr, leave=False, dynamic_ncols=True, mininterval=0.25)

    def progress(done, total):
        if bar is not None:
            bar.total = total
            bar.n = done
            bar.refresh()

    t0 = time.perf_counter()
    result = render(scene, width=args.width, height=args.height, spp=args.spp,
                    max_depth=args.max_depth, progress=progress)
    if bar is not None:
        bar.close()
    write_render(result, out, png=args.png, exposure=args.exposure, half=args.half,
                 channels=args.channels)
    result.timings["output"] = time.perf_counter() - t0 - result.seconds
    print(summary_line(args.scene, result), file=sys.stderr)
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="raytrace", description="A validated Whitted ray tracer (numba + Embree, checked against Mitsuba 3).")
    p.add_argument("--version", action="version", version=f"raytrace {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    r = sub.add_parser("render", help="render a scene to EXR (and PNG)")
    r.add_argument("scene", help="scene file (TOML)")
    r.add_argument("-o", "--output", help="output .exr (or .png); default: SCENE_NAME.exr")
    r.add_argument("--png", help="also write an 8-bit sRGB PNG here")
    r.add_argument("--width", type=_positive("--width"))
    r.add_argument("--height", type=_positive("--height"))
    r.add_argument("--spp", type=_positive("--spp"), help="samples per pixel (stratified)")
    r.add_argument("--max-depth", type=_positive("--max-depth"), help="reflection/refraction bounces")
    r.add_argument("--exposure", type=_float, default=0.0, help="PNG exposure in stops (EV)")
    r.add_argument("--half", action="store_true", help="write half-float EXR channels")
    r.add_argument("--channels", choices=("yiq", "hsv", "cmy"), action="append", default=[],
                   help="also write the image in this colour model as extra EXR channels")
    r.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    r.set_defaults(func=cmd_render)

    try:
        from .validation_cli import add_commands
    except ImportError as e:  # only while that module does not exist in a checkout
        if getattr(e, "name", "") != f"{__package__}.validation_cli":
            raise
    else:
        add_commands(sub)
    return p


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except UserError as e:
        print(str(e), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("raytrace: interrupted (no partial output was written)", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
