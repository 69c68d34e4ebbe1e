"""``raytrace convert IN.nff|MESH [-o OUT.toml] [--twosided-patches] [--force]``: a scene file of
another format as a TOML scene that loads to the very same scene model.

* an NFF file (Eric Haines' Neutral File Format, the SPD's): :func:`raytrace.scene.nff.
  read_nff` builds the dict both are made from;
* a mesh file (``.obj .ply .stl .off .glb .gltf``): its quick-look scene
  (:mod:`raytrace.scene.quicklook`: camera, lights, ground and the file's materials written
  out, to edit), the mesh (and texture) files named relative to the output's folder, so
  the TOML renders where it is written.
"""

from __future__ import annotations

import os
from pathlib import Path

from .. import files
from ..errors import UserError
from . import args as A

#: Mesh files convert reads (``raytrace.geometry.shapes.MESH_SUFFIXES``, without importing
#: trimesh at start-up).
MESH_SUFFIXES = (".obj", ".ply", ".stl", ".off", ".glb", ".gltf")


def add_parser(subparsers) -> None:
    c = subparsers.add_parser(
        "convert", help="convert an NFF file (.nff) or a mesh file's quick look to a TOML scene"
    )
    c.add_argument("scene", help="NFF file (.nff) or mesh file (" + " ".join(MESH_SUFFIXES) + ")")
    c.add_argument("-o", "--output", help="output .toml; default: SCENE_NAME.toml")
    c.add_argument(
        "--twosided-patches",
        action="store_true",
        help="give the pp patches two-sided copies of their materials (the SPD protocol's "
        "rule 2, for the teapot; NFF only)",
    )
    c.add_argument(
        "--force", action="store_true", help="replace OUT.toml if it exists (a scene you edited)"
    )
    c.set_defaults(func=run)


def run(args) -> int:
    src = Path(args.scene)
    if src.is_dir():
        raise UserError(f"{src}: is a folder, expected an NFF file or a mesh file to convert")
    if args.output == "":
        raise UserError("-o: an empty file name; expected an output .toml")
    out = Path(args.output) if args.output else Path(src.stem + ".toml")
    suffix = src.suffix.lower()
    if suffix != ".nff" and suffix not in MESH_SUFFIXES:
        already = " (a TOML scene needs no conversion)" if suffix == ".toml" else ""
        raise UserError(
            f"{src}: expected an NFF file (.nff) or a mesh file ({', '.join(MESH_SUFFIXES)}) "
            f"to convert{already}"
        )
    A.check_outputs([("-o", out, (".toml",))])
    if src.exists() and os.path.realpath(src) == os.path.realpath(out):
        raise UserError(f"-o {out}: the same file as the input {src}")
    if out.exists() and not args.force:
        raise UserError(f"-o {out}: exists; use --force to replace it")
    if suffix in MESH_SUFFIXES:
        return _mesh(args, src, out)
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


def _mesh(args, src: Path, out: Path) -> int:
    """A mesh file's quick-look scene as TOML, its files named relative to ``out``."""
    if args.twosided_patches:
        raise UserError("--twosided-patches: applies to NFF files only")
    from ..scene.nff import toml_text
    from ..scene.quicklook import quicklook_dict, scene_from_quicklook

    folder = Path(os.path.abspath(out)).parent
    data, mm = quicklook_dict(src, folder)
    scene = scene_from_quicklook(data, mm, out)  # validated as the TOML will be
    files.check_interrupt()
    header = (
        f"The quick look of {src.name}, written by raytrace convert: a scene to edit.\n"
        'Mesh file mapping (MTL, glTF materials): README.md, "Mesh files".'
    )
    files.write_text(out, toml_text(data, header))
    meshes = [o for o in scene.objects if o.type == "mesh"]
    print(
        f"{src} -> {out}: {len(scene.materials)} materials, {len(scene.lights)} lights, "
        f"{len(meshes)} mesh object{'s' if len(meshes) != 1 else ''}"
        f"{' (one per material of the file)' if mm.own else ''} and a ground plane"
    )
    return 0
