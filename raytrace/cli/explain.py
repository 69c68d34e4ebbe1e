"""``raytrace explain SCENE --matrices [--object N|NAME] | --painter [--limit N] | --pixel X
Y [--tree OUT.svg] [--side OUT.png]``: the course's algorithms at work on a scene, printed
step by step.

``--pixel``: the ray tree of one pixel (:mod:`raytrace.integrators.raytree`), printed and
optionally drawn.

``--painter``: the raster engine's painter's algorithm (:mod:`raytrace.integrators.painter`)
on the scene, with its log: the order of painting, every pair tested and the test that
decided it, swaps and splits (:func:`explain_painter`).

``--matrices``, for each object: every ``transform`` step as written with its 4x4 matrix and
the running product (the composite after that step; points are columns, ``P' = M P``, so the
product is ``M_k ... M_1``), ending with the object's composite. For the camera: the viewing
matrix (world to viewing coordinates), the projection matrix of its type (perspective in
homogeneous form, parallel with the oblique shear, z kept) and, for a perspective camera,
the vanishing points of the world's principal axes on the view plane and in pixels: how many
there are makes a one-, two- or three-point perspective."""

from __future__ import annotations

import tomllib
from pathlib import Path

import numpy as np

from ..errors import UserError
from . import args as A


def add_parser(subparsers) -> None:
    p = subparsers.add_parser(
        "explain", help="show the course's algorithms at work on a scene (matrices)"
    )
    p.add_argument("scene", help="scene file (TOML; NFF, XML and meshes: composites only)")
    p.add_argument(
        "--matrices",
        action="store_true",
        help="print each object's transform steps with the running product, and the "
        "camera's viewing and projection matrices and vanishing points",
    )
    p.add_argument(
        "--painter",
        action="store_true",
        help="run the raster engine's painter's algorithm and print its log: the order "
        "polygons were painted in, each pair tested and which of the four tests decided it, "
        "swaps and splits",
    )
    p.add_argument(
        "--limit",
        type=A.integer("limit", 0, 10**7),
        help="--painter: events printed (default 200; the counts cover all)",
    )
    p.add_argument(
        "--pixel",
        nargs=2,
        type=A.integer("pixel", 0, 1 << 20),
        metavar=("X", "Y"),
        help="print the ray tree of the ray through the centre of pixel (X, Y) (0-based, y "
        "down): each ray's kind, depth, hit, distance, weight, contribution, shadow rays, "
        "and why each branch stopped",
    )
    p.add_argument("--tree", metavar="OUT.svg|png", help="--pixel: draw the tree here")
    p.add_argument(
        "--side", metavar="OUT.svg|png", help="--pixel: draw the rays in the scene from the side"
    )
    p.add_argument(
        "--curves",
        metavar="OUT.svg|png",
        help="draw each curved object (lathe profile, sweep spine, B-spline surface, Bézier "
        "patch) with its control polygon or net, knots and basis functions; with several, "
        "OUT_NAME.svg per object (or only --object)",
    )
    p.add_argument("--object", help="--matrices, --curves: only this object (index or name)")
    p.add_argument(
        "--width",
        type=A.setting("width"),
        help="the image size for --pixel and --painter, and for the vanishing points' pixels",
    )
    p.add_argument("--height", type=A.setting("height"))
    p.set_defaults(func=run)


def _matrix(m: np.ndarray, indent: str = "    ") -> str:
    rows = [" ".join(f"{0.0 if abs(x) < 5e-13 else x:10.4g}" for x in r) for r in m]
    return "\n".join(f"{indent}[{r} ]" for r in rows)


def _steps(scene, i: int) -> list:
    """[(label, matrix)] of object i's transform as written in a TOML scene file; [] for
    other formats (their transforms arrive composed) and scenes not read from a file."""
    from ..scene.load import transform_steps
    from ..scene.table import Table, read_scene_bytes

    path = Path(scene.path)
    if path.suffix.lower() != ".toml" or not path.is_file():
        return []
    data = tomllib.loads(read_scene_bytes(path, "a scene file").decode("utf-8"))
    raw = data.get("objects", [])[i]
    return transform_steps(Table(str(path), raw, f"objects[{i}]"))


def explain_matrices(scene, only=None) -> str:
    """The text ``raytrace explain --matrices`` prints (see the module docstring).
    ``only``: an object index or name (str)."""
    from .. import camera as cam_mod

    objs = [(i, scene.objects[i]) for i in _pick(scene, only)]
    out = []
    for i, o in objs:
        out.append(f"objects[{i}] {o.name} ({o.type}):")
        running = np.eye(4)
        steps = _steps(scene, o.index)
        for k, (label, m) in enumerate(steps):
            running = m @ running
            out.append(f"  step {k + 1}: {label}")
            out.append(_matrix(m))
            out.append(f"  product after step {k + 1} (M_{k + 1} ... M_1):")
            out.append(_matrix(running))
        if not steps:
            out.append("  no transform steps to show (none written, or not a TOML file)")
        out.append("  composite (object to world):")
        out.append(_matrix(o.transform))
    cam = scene.camera
    rs = scene.render
    w, h = rs.width, rs.height
    out.append(f"camera ({cam.type}):")
    out.append("  viewing matrix (world to viewing: rows right, up, back):")
    out.append(_matrix(cam_mod.view_matrix(cam)))
    kind = "perspective, homogeneous" if cam.type == "perspective" else "parallel, z kept"
    out.append(f"  projection matrix ({kind}):")
    out.append(_matrix(cam_mod.projection_matrix(cam)))
    if cam.type == "perspective":
        vps = cam_mod.vanishing_points(cam)
        found = [k for k, v in vps.items() if v is not None]
        out.append(f"  vanishing points of the principal axes: {len(found)}-point perspective")
        for k, v in vps.items():
            if v is None:
                out.append(f"    {k} axis: none (parallel to the view plane)")
            else:
                px = cam_mod.to_raster(cam, w, h, np.array([v]))[0]
                out.append(
                    f"    {k} axis: view plane ({v[0] + 0.0:.6g}, {v[1] + 0.0:.6g}), "
                    f"pixel ({px[0]:.1f}, {px[1]:.1f}) of {w}x{h}"
                )
    return "\n".join(out)


def explain_painter(scene, limit: int = 200) -> str:
    """The text ``raytrace explain --painter`` prints: the painter's counts (pairs by the
    test that decided them, swaps, splits, polygons painted) and its first ``limit``
    events, each polygon named by id and object (ids past the input triangles are pieces
    of splits)."""
    from ..integrators import painter as P
    from ..integrators.raster import render_raster

    r = render_raster(scene, visibility="painter", painter_log=max(limit, 1) if limit else 0)
    st = r.raster
    log = st.get("painter_log", np.zeros((0, 4), np.int64))
    objs = st.get("painter_objects", np.zeros(0, np.int64))

    def name(pid):
        o = int(objs[pid]) if 0 <= pid < len(objs) else -1
        return f"#{pid} ({scene.objects[o].name or o})" if o >= 0 else f"#{pid}"

    rs = scene.render
    out = [
        f"painter's algorithm at {rs.width}x{rs.height}: {st['triangles']:,} triangles in, "
        f"{st['painted_polygons']:,} painted (far first), {st['painter_pairs']:,} pairs "
        f"tested, {st['swaps']:,} swaps, {st['splits']:,} splits",
    ]
    shown = log[: min(limit, len(log))]
    if st["painter_pairs"]:
        out.append("pairs with overlapping depths, by the test that decided them:")
        for t, label in P.TEST_NAMES.items():
            out.append(f"  test {t}: {st['painter_tests'][t]:9,}  {label}")
    if len(shown):
        out.append(f"events (the first {len(shown):,} of {st['painter_events']:,}):")
    for kind, a, b, c in shown:
        if kind == P.EV_PAINT:
            out.append(f"  paint {name(a)}")
        elif kind == P.EV_PAIR:
            out.append(f"    S {name(a)} / S' {name(b)}: test {c}, {P.TEST_NAMES[int(c)]}")
        elif kind == P.EV_SWAP:
            out.append(f"  swap: S' {name(b)} moves ahead of S {name(a)} and is marked")
        elif kind == P.EV_SPLIT:
            out.append(f"  split {name(a)} by the plane of {name(b)} into {c} triangles")
    return "\n".join(out)


def explain_pixel(scene, x: int, y: int, tree=None, side=None) -> str:
    """The text ``raytrace explain --pixel X Y`` prints (the ray tree of the ray through
    the pixel's centre, :mod:`raytrace.integrators.raytree`); ``tree`` / ``side``: also
    draw the tree / the rays from the side into these files (SVG or PNG)."""
    from ..integrators.raytree import draw_side, draw_tree, format_tree, ray_tree
    from ..renderer import Prepared

    prep = Prepared(scene)
    root = ray_tree(prep, x, y)
    if tree:
        draw_tree(root, scene, tree)
    if side:
        draw_side(root, prep, side)
    return format_tree(root, scene, x, y)


def _pick(scene, only) -> list[int]:
    objs = list(range(len(scene.objects)))
    if only is None:
        return objs
    pick = [i for i in objs if scene.objects[i].name == only or (only.isdigit() and i == int(only))]
    if not pick:
        names = ", ".join(o.name for o in scene.objects) or "none"
        raise UserError(f"--object {only}: no such object (objects: {names})")
    return pick


def explain_curves(scene, out, only=None, also=None) -> str:
    """Draw the scene's curved objects (:func:`raytrace.geometry.plots.plot_object`) into
    ``out`` (one object) or ``OUT_STEM_NAME.SUFFIX`` each; returns the lines printed."""
    from ..geometry.plots import curved_objects, plot_object

    out = Path(out)
    # the name as given first: its suffix and folder, before it names one file per object
    A.check_outputs([("--curves", out, (".svg", ".png"))])
    todo = [i for i in _pick(scene, only) if i in curved_objects(scene)]
    if not todo:
        what = f"--object {only} is not one" if only is not None else "the scene has none"
        raise UserError(f"--curves: draws curved objects (lathe, sweep, bspline_surface, "
                        f"bezier_patches); {what}")  # fmt: skip
    if len(todo) == 1:
        paths = {todo[0]: out}
    else:
        import re

        paths = {}
        for i in todo:
            tag = re.sub(r"[^A-Za-z0-9_.-]+", "_", scene.objects[i].name or str(i)).strip("_")
            paths[i] = out.with_name(f"{out.stem}_{i}_{tag}{out.suffix}")
    outputs = [("--curves", p, (".svg", ".png")) for p in paths.values()]
    A.check_outputs(outputs)
    A.refuse_same_files(outputs + [(f"--{k}", v, None) for k, v in (also or {}).items()])
    A.refuse_inputs(outputs, scene.input_files())  # (run checks --tree and --side)
    lines = []
    for i, p in paths.items():
        plot_object(scene, i, p)
        lines.append(f"objects[{i}] {scene.objects[i].name} ({scene.objects[i].type}): {p}")
    return "\n".join(lines)


def run(args) -> int:
    from ..scene import load_scene

    for opt in ("tree", "side"):
        if getattr(args, opt) and not args.pixel:
            raise UserError(f"--{opt}: only with --pixel X Y")
    if args.object is not None and not (args.matrices or args.curves):
        raise UserError("--object: only with --matrices or --curves")
    if args.limit is not None and not args.painter:
        raise UserError("--limit: only with --painter")
    if not (args.matrices or args.painter or args.pixel or args.curves):
        raise UserError(
            "explain: say what to explain (--matrices, --painter, --pixel X Y, --curves OUT)"
        )
    A.check_outputs([("--tree", args.tree, (".svg", ".png")),
                     ("--side", args.side, (".svg", ".png"))])  # fmt: skip
    from ..scene.settings import with_settings

    scene = with_settings(load_scene(Path(args.scene)), width=args.width, height=args.height)
    others = {"tree": args.tree, "side": args.side}
    A.refuse_inputs([(f"--{k}", v, None) for k, v in others.items()], scene.input_files())
    parts = []
    if args.curves:  # (its files are checked there, with the others: --tree, --side)
        parts.append(explain_curves(scene, args.curves, args.object, also=others))
    if args.pixel:
        parts.append(explain_pixel(scene, *args.pixel, tree=args.tree, side=args.side))
    if args.matrices:
        parts.append(explain_matrices(scene, args.object))
    if args.painter:
        parts.append(explain_painter(scene, 200 if args.limit is None else args.limit))
    print("\n\n".join(parts))
    return 0
