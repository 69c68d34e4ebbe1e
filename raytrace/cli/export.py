"""``raytrace export SCENE --format mitsuba -o OUTDIR [--force]``: a scene in another
renderer's format.  ``mitsuba``: ``OUTDIR/NAME.xml`` and its PLY meshes, which Mitsuba 3's
own command line renders (:mod:`raytrace.exporters.mitsuba`).  The summary goes to stderr:
one line for what was written, then one line per item written as the nearest Mitsuba
counterpart rather than exactly."""

from __future__ import annotations

import sys
from pathlib import Path

from .. import files
from ..errors import UserError
from . import progress

#: The formats ``--format`` offers.
FORMATS = ("mitsuba",)


def add_parser(subparsers) -> None:
    e = subparsers.add_parser(
        "export", help="write a scene in another renderer's format (Mitsuba 3 XML)"
    )
    e.add_argument("scene", help="scene file (any that render reads)")
    e.add_argument(
        "--format",
        choices=FORMATS,
        default="mitsuba",
        help="mitsuba (default): Mitsuba 3 XML with PLY meshes, Mitsuba's own plugins",
    )
    e.add_argument(
        "-o", "--output", required=True, metavar="OUTDIR", help="output folder (created if missing)"
    )
    e.add_argument("--force", action="store_true", help="overwrite existing files")
    e.set_defaults(func=run)


def run(args) -> int:
    from ..exporters.mitsuba import export_mitsuba
    from ..scene import load_scene

    if not args.output:
        raise UserError("-o: an empty folder name; expected an output folder")
    out = Path(args.output)
    if out.exists() and not out.is_dir():
        raise UserError(f"-o {out}: exists and is not a folder")
    scene = load_scene(Path(args.scene))
    files.check_interrupt()
    exp, paths = export_mitsuba(scene, out, force=args.force)
    c = exp.counts
    progress.fresh_line()
    print(
        f"{args.scene} -> {paths[0]}: {c['shapes']} shapes ({c['meshes']} PLY meshes in "
        f"{paths[0].parent / 'meshes'}), {c['bsdfs']} BSDFs, {c['emitters']} emitters; "
        f"{len(exp.notes)} nearest, not exact" + (":" if exp.notes else ""),
        file=sys.stderr,
    )
    for line in exp.notes:
        print(f"  nearest: {line}", file=sys.stderr)
    return 0
