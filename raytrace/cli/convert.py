"""``raytrace convert IN.nff [-o OUT.toml] [--twosided-patches]``: an NFF file (Eric Haines'
Neutral File Format, the SPD's) as a TOML scene that loads to the very same scene model
(:func:`raytrace.scene.nff.read_nff` builds the dict both are made from)."""

from __future__ import annotations

import os
from pathlib import Path

from .. import files
from ..errors import UserError
from . import args as A


def add_parser(subparsers) -> None:
    c = subparsers.add_parser("convert", help="convert an NFF file (.nff) to a TOML scene")
    c.add_argument("scene", help="NFF file (.nff)")
    c.add_argument("-o", "--output", help="output .toml; default: SCENE_NAME.toml")
    c.add_argument(
        "--twosided-patches",
        action="store_true",
        help="give the pp patches two-sided copies of their materials (the SPD protocol's "
        "rule 2, for the teapot)",
    )
    c.set_defaults(func=run)


def run(args) -> int:
    src = Path(args.scene)
    out = Path(args.output) if args.output else Path(src.stem + ".toml")
    A.check_outputs([("-o", out, (".toml",))])
    if src.suffix.lower() != ".nff":
        already = " (a TOML scene needs no conversion)" if src.suffix.lower() == ".toml" else ""
        raise UserError(f"{src}: expected an NFF file (.nff) to convert{already}")
    if src.exists() and os.path.realpath(src) == os.path.realpath(out):
        raise UserError(f"-o {out}: the same file as the input {src}")
    from ..scene.nff import read_nff, toml_text

    data, scene = read_nff(src, twosided_patches=args.twosided_patches)
    files.check_interrupt()
    header = (
        f"Converted from {src.name} by raytrace convert"
        + (" --twosided-patches" if args.twosided_patches else "")
        + '.\nNFF mapping: README.md, "NFF files".'
    )
    files.write_text(out, toml_text(data, header))
    kinds: dict[str, int] = {}
    for o in scene.objects:
        p = o.params
        n = len(p["indices"] if o.type == "triangles" else next(iter(p.values())))
        kinds[o.type] = kinds.get(o.type, 0) + n
    what = ", ".join(f"{n:,} {k}" for k, n in kinds.items()) or "no primitives"
    print(
        f"{src} -> {out}: {len(scene.materials)} materials, {len(scene.lights)} lights, "
        f"{len(scene.objects)} objects ({what})"
    )
    return 0
