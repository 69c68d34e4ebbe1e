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
    trace = max(result.timings["trace"], 1e-9)
    return (f"{scene_path}: {rs.width}x{rs.height}, {result.spp} spp in {result.seconds:.2f} s "
            f"(tracing {trace:.2f} s); "
            f"{_fmt_count(result.rays)} rays (camera {_fmt_count(c['camera'])}, shadow {_fmt_count(c['shadow'])}, "
            f"reflection {_fmt_count(c['reflection'])}, refraction {_fmt_count(c['refraction'])}); "
            f"{result.rays / trace / 1e6:.2f} M rays/s while tracing")


def cmd_render(args) -> int:
    from .output import write_render
    from .renderer import render
    from .scene import load_scene

    scene = load_scene(args.scene)
    if args.frames is not None:
        return _render_frames(args, scene)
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
    engine = getattr(args, "engine", "raytrace")
    if engine == "raster":
        from .integrators.raster import render_raster

        result = render_raster(scene, width=args.width, height=args.height,
                               visibility=args.visibility, progress=progress)
    else:
        result = render(scene, width=args.width, height=args.height, spp=args.spp,
                        max_depth=args.max_depth, progress=progress)
    if bar is not None:
        bar.close()
    write_render(result, out, png=args.png, exposure=args.exposure, half=args.half,
                 channels=args.channels)
    result.timings["output"] = time.perf_counter() - t0 - result.seconds
    if engine == "raster":
        rs, st = result.scene.render, result.raster
        print(f"{args.scene}: {rs.width}x{rs.height}, raster ({st['visibility']}, 1 sample at pixel "
              f"centres) in {result.seconds:.2f} s; {_fmt_count(st['scan_converted'])} triangles "
              f"scan-converted ({_fmt_count(st['culled'])} back faces culled, "
              f"{_fmt_count(st.get('splits', 0))} painter's splits)", file=sys.stderr)
    else:
        print(summary_line(args.scene, result), file=sys.stderr)
    return 0


def _render_frames(args, scene) -> int:
    """``--frames A:B``: numbered frames of an animated scene; frames whose files exist
    are kept (a rerun resumes where an interrupted one stopped), unless ``--force``."""
    from .animation import frame_path, parse_frames, scene_at
    from .output import write_render
    from .renderer import render

    try:
        frames = parse_frames(args.frames, scene.animation.frames)
    except ValueError as e:
        raise UserError(str(e)) from None
    pattern = args.output or f"{Path(args.scene).stem}_####.exr"
    try:
        outs = {f: Path(frame_path(pattern, f)) for f in frames}
        pngs = {f: Path(frame_path(args.png, f)) for f in frames} if args.png else {}
    except ValueError as e:
        raise UserError(f"-o/--png {e}") from None
    for p in list(outs.values())[:1] + list(pngs.values())[:1]:
        if str(p.parent) and not p.parent.is_dir():
            p.parent.mkdir(parents=True, exist_ok=True)
    todo = [f for f in frames if args.force or not outs[f].exists() or (pngs and not pngs[f].exists())]
    skipped = len(frames) - len(todo)
    bar = None
    if not args.quiet:
        from tqdm import tqdm

        bar = tqdm(total=len(frames), initial=skipped, unit="frame", desc="frames", file=sys.stderr,
                   dynamic_ncols=True, mininterval=0.25)
    t0 = time.perf_counter()
    rays = 0
    for f in todo:
        sc = scene_at(scene, f)
        if args.engine == "raster":
            from .integrators.raster import render_raster

            result = render_raster(sc, width=args.width, height=args.height, visibility=args.visibility)
        else:
            result = render(sc, width=args.width, height=args.height, spp=args.spp, max_depth=args.max_depth)
            rays += result.rays
        write_render(result, outs[f], png=pngs.get(f), exposure=args.exposure, half=args.half,
                     channels=args.channels)
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    dt = time.perf_counter() - t0
    print(f"{args.scene}: frames {frames.start}..{frames.stop - 1}: {len(todo)} rendered, {skipped} already done, "
          f"in {dt:.2f} s; {rays:,} rays", file=sys.stderr)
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
    r.add_argument("--engine", choices=("raytrace", "raster"), default="raytrace",
                   help="raytrace (Whitted, default) or raster (scan-conversion preview: local "
                        "illumination, no shadows, 1 sample per pixel; --spp/--max-depth ignored)")
    r.add_argument("--visibility", choices=("zbuffer", "painter"), default="zbuffer",
                   help="raster engine's visible-surface algorithm (default zbuffer)")
    r.add_argument("--frames", metavar="A:B",
                   help="render frames A..B-1 of an animated scene; -o/--png then hold a run of '#' "
                        "for the frame number (out/frame_####.exr); existing frames are kept")
    r.add_argument("--force", action="store_true", help="with --frames: re-render frames that exist")
    r.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    r.set_defaults(func=cmd_render)

    from .profile import add_command as add_profile_command
    add_profile_command(sub)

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
