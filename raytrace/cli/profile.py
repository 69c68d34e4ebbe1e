"""``raytrace profile SCENE.toml [--json OUT.json] [--html OUT.html] [-o OUT.exr]``: stages,
rays, the Embree share and heatmaps of one render (:mod:`raytrace.profiling`)."""

from __future__ import annotations

from . import args


def add_parser(subparsers):
    """Register ``raytrace profile`` on the CLI's subparsers; its ``func`` is :func:`run`."""
    p = subparsers.add_parser(
        "profile", help="profile a render: stages, rays, Embree share, heatmaps"
    )
    p.add_argument("scene", help="scene file (any that render reads)")
    p.add_argument("--json", help="write the profile as JSON here (schema: docs/profile-schema.md)")
    p.add_argument("--html", help="write a self-contained HTML report here (PNGs beside it)")
    p.add_argument(
        "-o",
        "--output",
        help="also write the render here (EXR, or an 8-bit PNG by its suffix; timed as output)",
    )
    p.add_argument("--width", type=args.setting("width"))
    p.add_argument("--height", type=args.setting("height"))
    p.add_argument("--spp", type=args.setting("spp"))
    args.add_adaptive(p)
    p.add_argument("--max-depth", type=args.setting("max_depth"))
    p.add_argument(
        "--repeat",
        type=args.integer("--repeat", 1, 1000),
        help="Embree-alone replays, best of N (default 3)",
    )
    p.add_argument(
        "--no-embree",
        action="store_true",
        help="skip the Embree-alone measurement (saves a render and the replays)",
    )
    p.set_defaults(func=run)
    return p


def _check(a, outputs, scene) -> None:
    """What is checked once the profile has read the scene (its load is one of the stages
    timed), before any of its work: the sampling options, and that no output names one of
    the scene's files (this ran after the whole profile: 46 s of work, then refused)."""
    args.check_sampling(a.spp, a.adaptive, scene)
    args.refuse_inputs(outputs, scene.input_files())


def run(a) -> int:
    """Profile ``a.scene``, write the files asked for, print the summary and the files."""
    from ..errors import UserError
    from ..profiling import image_paths, profile_scene, write_outputs

    if a.no_embree and a.repeat is not None:
        raise UserError("--repeat: the Embree-alone replays, which --no-embree skips")
    args.check_sampling(a.spp, a.adaptive)
    outputs = [
        ("--json", a.json, (".json",)),
        ("--html", a.html, (".html", ".htm")),
        ("-o", a.output, args.IMAGE_SUFFIXES),
    ] + [(f"({k} PNG)", p, (".png",)) for k, p in image_paths(a.json, a.html).items()]
    args.check_outputs(outputs)
    prof = profile_scene(
        a.scene,
        width=a.width,
        height=a.height,
        spp=a.spp,
        max_depth=a.max_depth,
        embree=not a.no_embree,
        repeat=3 if a.repeat is None else a.repeat,
        adaptive=a.adaptive,
        check=lambda scene: _check(a, outputs, scene),
    )
    write_outputs(prof, json_path=a.json, html_path=a.html, exr_path=a.output)
    print(prof.summary())
    for k, v in prof.doc["files"].items():
        if v:
            print(f"wrote {'image (-o)' if k == 'exr' else k}: {v}")
    return 0
