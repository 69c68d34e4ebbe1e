"""``raytrace render SCENE [-o OUT.exr] [--png OUT.png] ...``: render a scene to files."""

from __future__ import annotations

import contextlib
import os
import sys
import time
from pathlib import Path

from .. import files, spd
from ..errors import UserError
from ..film import EXR_COMPRESSION, EXR_COMPRESSIONS, EXTRA_AOVS, HALF_MAX, preview_paths
from ..spd import PROTOCOLS
from . import args as A
from . import progress


def add_parser(subparsers) -> None:
    r = subparsers.add_parser("render", help="render a scene to EXR (and PNG)")
    r.add_argument(
        "scene",
        help="scene file: TOML, NFF (.nff), Mitsuba 3 XML (.xml), or a mesh file "
        "(.obj .ply .stl .off .glb .gltf) for a quick look",
    )
    r.add_argument("-o", "--output", help="output .exr (or .png); default: SCENE_NAME.exr")
    r.add_argument("--png", help="also write an 8-bit sRGB PNG here")
    r.add_argument("--width", type=A.setting("width"))
    r.add_argument("--height", type=A.setting("height"))
    r.add_argument("--spp", type=A.setting("spp"), help="samples per pixel (stratified)")
    r.add_argument("--max-depth", type=A.setting("max_depth"), help="reflection/refraction bounces")
    A.add_adaptive(r)
    r.add_argument(
        "--exposure",
        type=A.number("exposure", -64.0, 64.0),
        default=0.0,
        help="PNG exposure in stops (EV), in [-64, 64]",
    )
    r.add_argument("--half", action="store_true", help="write half-float EXR channels")
    r.add_argument(
        "--compression",
        choices=EXR_COMPRESSIONS,
        default=None,
        help=f"EXR compression (default {EXR_COMPRESSION}, lossless; zstd is lossless, as fast "
        "as none and smaller than zips, but needs OpenEXR 3.4+ to read; none and rle write "
        "faster and bigger; pxr24, b44, dwaa are lossy)",
    )
    r.add_argument(
        "--channels",
        choices=("yiq", "hsv", "cmy"),
        action="append",
        default=[],
        help="also write the image in this colour model as extra EXR channels, and a PNG "
        "preview of each channel beside the output (OUT.hsv.H.png, ...)",
    )
    r.add_argument(
        "--aov",
        choices=EXTRA_AOVS,
        action="append",
        default=[],
        help="also write this buffer as an EXR channel and a PNG preview beside the output "
        "(OUT.zbuffer.png): zbuffer, the raster engine's depth buffer (--engine raster "
        "--visibility zbuffer; the projected depth, larger nearer)",
    )
    r.add_argument(
        "--engine",
        choices=("raytrace", "raster"),
        default="raytrace",
        help="raytrace (Whitted, default) or raster (scan-conversion preview: local "
        "illumination, no shadows, 1 sample per pixel; --spp/--max-depth ignored)",
    )
    r.add_argument(
        "--visibility",
        choices=("zbuffer", "painter"),
        default=None,
        help="raster engine's visible-surface algorithm (default zbuffer; only with "
        "--engine raster)",
    )
    r.add_argument(
        "--frames",
        metavar="A:B",
        help="render frames A..B-1 of an animated scene; -o/--png then hold a run of "
        "'#' for the frame number (out/frame_####.exr); existing frames are kept",
    )
    r.add_argument(
        "--force",
        action="store_true",
        help="with --frames: re-render frames that exist; "
        "without: replace a Mitsuba reference at -o",
    )
    r.add_argument(
        "--protocol",
        choices=PROTOCOLS,
        help="spd: the Standard Procedural Databases' testing protocol (512x512 from "
        "513x513 corner rays, tree depth 5, no adaptive cutoff; --width/--height/--spp/"
        "--max-depth do not apply)",
    )
    r.add_argument(
        "--stats",
        metavar="FILE.json",
        help="write the ray counts (eye, eye hit, reflect, refract, shadow) and the input/"
        "setup/trace seconds as JSON",
    )
    r.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    r.add_argument(
        "--tiles",
        type=A.integer("tiles", 1, 1 << 20),
        metavar="ROWS",
        help="with --workers/--scheduler: render one image as tasks of ROWS rows (rounded up "
        "to a multiple of 8; default 64), assembled here; bit-identical to a one-process render",
    )
    A.add_cluster_options(r, "frames (--frames) or tiles of one image")
    r.set_defaults(func=run)


def _fmt_count(n: int) -> str:
    return f"{n:,}"


def summary_line(scene_path, result, protocol: str | None = None) -> str:
    """The one-line summary printed after a render (``protocol``: ``render --protocol``)."""
    rs = result.scene.render
    if result.raster is not None:
        st = result.raster
        return (
            f"{scene_path}: {rs.width}x{rs.height}, raster ({st['visibility']}, 1 sample at "
            f"pixel centres) in {result.seconds:.2f} s; {_fmt_count(st['scan_converted'])} "
            f"triangles scan-converted ({_fmt_count(st['culled'])} back faces culled, "
            f"{_fmt_count(st.get('splits', 0))} painter's splits)"
        )
    c = result.counts
    trace = max(result.timings["trace"], 1e-9)
    if rs.adaptive is not None:
        per = c["camera"] / (rs.width * rs.height)
        sampling = (
            f"adaptive (threshold {rs.adaptive.threshold:g}, max level "
            f"{rs.adaptive.max_level}: {per:.2f} camera rays per pixel)"
        )
    elif protocol == "spd":
        sampling = f"{rs.width + 1}x{rs.height + 1} corner rays averaged (the SPD protocol)"
    else:
        sampling = f"{result.spp} spp"
    return (
        f"{scene_path}: {rs.width}x{rs.height}, {sampling} in {result.seconds:.2f} s "
        f"(tracing {trace:.2f} s); "
        f"{_fmt_count(result.rays)} rays (camera {_fmt_count(c['camera'])}, "
        f"shadow {_fmt_count(c['shadow'])}, reflection {_fmt_count(c['reflection'])}, "
        f"refraction {_fmt_count(c['refraction'])}); "
        f"{result.rays / trace / 1e6:.2f} M rays/s while tracing"
    )


def _render_one(args, scene, on_rows=None):
    from ..film import check_memory, film_bytes, write_bytes
    from ..renderer import render
    from ..scene.settings import with_settings

    if args.channels or args.aov:  # what writing them takes, besides the film
        rs = with_settings(scene, width=args.width, height=args.height).render
        h, w = rs.height, rs.width
        need = film_bytes(h, w) + write_bytes(h, w, len(set(args.channels)), len(set(args.aov)))
        check_memory(need, f"{scene.path}: {w}x{h} with --channels / --aov")
    return render(scene, progress=on_rows, **_options(args))


def _check_protocol(args) -> None:
    """Options that a protocol fixes itself are refused rather than ignored."""
    if args.protocol is None:
        return
    for opt in ("width", "height", "spp", "max_depth", "frames", "adaptive"):
        if getattr(args, opt) is not None:
            flag = "--" + opt.replace("_", "-")
            raise UserError(f"{flag}: the {args.protocol} protocol fixes it; leave it out")
    if args.engine != "raytrace":
        raise UserError(f"--engine {args.engine}: the {args.protocol} protocol traces rays")


def _check_aovs(args) -> None:
    if args.visibility is not None and args.engine != "raster":
        raise UserError("--visibility: chooses the raster engine's visible-surface algorithm; "
                        "add --engine raster")  # fmt: skip
    if args.adaptive is not None and args.engine == "raster":
        raise UserError("--adaptive: the raster engine takes one sample per pixel")
    args.visibility = args.visibility or "zbuffer"
    if "zbuffer" in args.aov and (args.engine != "raster" or args.visibility != "zbuffer"):
        raise UserError(
            "--aov zbuffer: only the raster engine's z-buffer keeps one; add --engine raster "
            "(with the default --visibility zbuffer)"
        )


def _check_exr_only(args, out) -> None:
    """--channels and --aov add EXR channels, --half and --compression say how they are
    stored: refused when the image is a PNG (they were ignored in silence)."""
    if Path(out).suffix.lower() == ".png":
        for opt, given in (("channels", args.channels), ("aov", args.aov)):
            if given:
                raise UserError(f"--{opt}: adds channels to the EXR image, and -o {out} is a "
                                "PNG; give -o an .exr name (and --png for the PNG)")  # fmt: skip
        for opt, given in (("half", args.half), ("compression", args.compression is not None)):
            if given:
                raise UserError(f"--{opt}: says how the EXR image is stored, and -o {out} is a "
                                "PNG; give -o an .exr name (and --png for the PNG)")  # fmt: skip


def _preview_outputs(out, args) -> list:
    _check_exr_only(args, out)
    return [
        (f"--{'aov' if n in EXTRA_AOVS else 'channels'} preview", p, (".png",))
        for n, p in preview_paths(out, args.channels, args.aov).items()
    ]


def _check_cluster(args) -> bool:
    on = A.cluster(args)
    if not on:
        if args.tiles is not None:
            raise UserError("--tiles: only with --workers N or --scheduler ADDR")
        return False
    for opt, bad in (("protocol", args.protocol), ("stats", args.stats)):
        if bad:
            raise UserError(f"--{opt}: not with --workers/--scheduler")
    if args.frames is None and args.engine != "raytrace":
        raise UserError("--engine raster: one image renders in one process; on a cluster, "
                        "render --frames")  # fmt: skip
    if args.frames is not None and args.tiles is not None:
        raise UserError("--tiles: not with --frames (each frame is one task)")
    return True


def run(args) -> int:
    from ..scene import load_scene as _load_scene

    def load_scene(path):
        scene = _load_scene(path)
        A.check_sampling(args.spp, args.adaptive, scene)
        return scene

    _check_protocol(args)
    _check_aovs(args)
    A.check_sampling(args.spp, args.adaptive)
    if _check_cluster(args):
        return _render_on_cluster(args, load_scene(args.scene))
    if args.frames is not None:
        if args.stats:
            raise UserError("--stats: not with --frames (one file per render)")
        return _render_frames(args, load_scene(args.scene))
    out = Path(args.output) if args.output else Path(Path(args.scene).stem + ".exr")
    outputs = [
        ("-o", out, A.IMAGE_SUFFIXES),
        ("--png", args.png, (".png",)),
        ("--stats", args.stats, (".json",)),
    ] + _preview_outputs(out, args)
    A.check_outputs(outputs, references="ok" if args.force else "--force")
    t_load = time.perf_counter()
    scene = None if args.protocol else load_scene(args.scene)
    t_load = time.perf_counter() - t_load
    if scene is not None:
        A.refuse_inputs(outputs, scene.input_files())

    rows = spd.SIZE + 1 if args.protocol else args.height or scene.render.height
    bar = None  # shown from the first rows on: a scene error found while building the
    # geometry (before any row) is then the one line on stderr

    def on_rows(done, total):
        nonlocal bar
        files.check_interrupt()
        if bar is None and not args.quiet:
            # the rows done before the bar began are its start, not part of its rate (it
            # showed millions of rows per second on its first lines)
            bar = progress.bar(rows, "row", "render", args.quiet, initial=done)
        if bar is not None:
            bar.total = total
            bar.update(done - bar.n)

    try:
        if args.protocol == "spd":
            # the protocol reads the scene itself (its input time is a stage of the
            # protocol); its outputs are checked against the scene's files as soon as
            # it is read, as below for a plain render
            result = spd.render_spd(
                args.scene,
                progress=on_rows,
                on_loaded=lambda sc: A.refuse_inputs(outputs, sc.input_files()),
            )
        else:
            result = _render_one(args, scene, on_rows)
            result.timings["input"] = t_load
            # the whole of it, as render_spd's: reading the scene is part of the render
            result.seconds += t_load
    finally:
        if bar is not None:
            bar.close()
    t_out = time.perf_counter()
    with files.one_commit():  # the image, its PNGs and the statistics: all new or all old
        _write(args, result, out, args.png)
        result.timings["output"] = time.perf_counter() - t_out
        if args.stats:
            doc = spd.stats(result, args.scene, args.protocol)
            files.write_text(args.stats, files.json_text(doc, indent=2) + "\n")
    print(summary_line(args.scene, result, args.protocol), file=sys.stderr)
    return 0


def _warn_clamped(out, clamped) -> None:
    if clamped:
        print(
            f"{out}: warning: {', '.join(clamped)} exceeded the half-float range and were "
            f"clamped to +-{HALF_MAX:g} (header attribute raytrace:half_clamped)",
            file=sys.stderr,
        )


def _options(args) -> dict:
    """The render overrides of the command line, as render() takes them."""
    return {
        "width": args.width,
        "height": args.height,
        "spp": args.spp,
        "max_depth": args.max_depth,
        "adaptive": args.adaptive,
        "engine": args.engine,
        "visibility": args.visibility,
    }


def _write_options(args) -> dict:
    """How the command line asks outputs to be written: write_render()'s keywords."""
    return {"exposure": args.exposure, "half": args.half, "channels": args.channels,
            "compression": args.compression or EXR_COMPRESSION, "aovs": args.aov,
            "previews": True}  # fmt: skip


def _write(args, result, out, png=None) -> None:
    """Write one render's outputs as the command line asks (atomically), and say what the
    half-float range clamped."""
    from ..film import write_render

    _warn_clamped(out, write_render(result, out, png=png, **_write_options(args)))


def _frame_outputs(args, scene):
    """(frames, {frame: EXR path}, {frame: PNG path}) of ``--frames``, outputs checked."""
    from ..scene.animate import frame_path, parse_frames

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
    outputs = (
        [("-o", outs[f], A.IMAGE_SUFFIXES) for f in frames]
        + [("--png", pngs[f], (".png",)) for f in pngs]
        + [x for f in frames for x in _preview_outputs(outs[f], args)]
    )
    A.check_outputs(outputs, create_folders=True, references="ok" if args.force else "--force")
    A.refuse_inputs(outputs, scene.input_files())
    return frames, outs, pngs


def _frames_to_do(args, scene, frames, outs, pngs) -> list:
    """The frames with a file missing (the EXR, its ``--png``, or a ``--channels`` /
    ``--aov`` preview: a frame is rendered again with all of them; all frames with
    ``--force``); an empty file is not one of ours (they are written whole, atomically)
    and counts as missing.  An existing frame that is no image, or one of another size
    than this run renders (a run with other ``--width`` / ``--height``), is a UserError:
    it is not overwritten without ``--force``, and not taken for done."""
    if args.force:
        return list(frames)
    from ..film import image_info, last_row_reads
    from ..scene.settings import with_settings

    rs = with_settings(scene, width=args.width, height=args.height).render  # as rendered
    size = (rs.width, rs.height)

    def done(p: Path) -> bool:
        try:
            if p.stat().st_size == 0:
                return False
        except OSError:
            return False
        info = image_info(p)
        got = None if info is None else info[1:]
        if got != size:
            what = "is no image" if got is None else f"is {got[0]}x{got[1]}"
            raise UserError(f"{p}: {what}, this run renders {size[0]}x{size[1]} frames; "
                            "remove it or rerun with --force to replace it")  # fmt: skip
        if not last_row_reads(p):
            raise UserError(f"{p}: is cut short (its last rows do not read: not a whole "
                            "image); remove it or rerun with --force to replace it")  # fmt: skip
        return True

    def complete(f) -> bool:  # every output this run asks for: -o, --png, the previews
        return all(done(p) for p in _frame_files(args, outs, pngs, f))

    return [f for f in frames if not complete(f)]


def _frame_files(args, outs, pngs, f) -> list[Path]:
    """Every file frame ``f`` is written as: its EXR, its ``--png``, its ``--channels`` /
    ``--aov`` previews."""
    from ..film import preview_paths

    extra = [pngs[f]] if pngs else []
    return [outs[f], *extra, *preview_paths(outs[f], args.channels, args.aov).values()]


def _film_folder(args, out: Path) -> Path | None:
    """Where tile tasks can write the assembled film: shared memory for a local cluster,
    the output's folder with --shared-storage; None (tiles sent back) otherwise."""
    if args.workers is not None:
        shm = Path("/dev/shm")
        return shm if shm.is_dir() and os.access(shm, os.W_OK) else out.parent
    return out.parent if args.shared_storage else None


def _render_on_cluster(args, scene) -> int:
    """``--workers`` / ``--scheduler``: frames or tiles as Dask tasks
    (:mod:`raytrace.distributed`); the outputs are written here, atomically."""
    from .. import distributed as D

    tpw = A.threads_per_worker(args)
    opts = dict(_options(args), threads=tpw)
    if args.frames is not None:
        frames, outs, pngs = _frame_outputs(args, scene)
        todo = _frames_to_do(args, scene, frames, outs, pngs)
        if not todo:  # nothing to render: no cluster to start or join
            return _render_frames(args, scene)
        started = time.time()
        try:
            with D.connect(args.workers, args.scheduler, tpw, args.quiet) as client:
                return _frames_on_cluster(args, client, scene, opts, frames, outs, pngs, todo)
        finally:
            if args.workers is not None or args.shared_storage:  # the workers wrote
                written = [p for f in todo for p in _frame_files(args, outs, pngs, f)]
                if args.workers is not None:
                    # what a local worker killed while it wrote left, or one stopped by an
                    # interrupt: every writer was on this machine, and the cluster is gone
                    for p in written:
                        files.remove_stale(p, before=time.time())
                # their files, counted on disk (a worker may finish a frame whose result
                # the client never received): the interrupt's line says how many
                files.written_elsewhere(sum(p.is_file() and p.stat().st_mtime >= started - 1.0
                                            for p in written))  # fmt: skip
    out = Path(args.output) if args.output else Path(Path(args.scene).stem + ".exr")
    outputs = [("-o", out, A.IMAGE_SUFFIXES), ("--png", args.png, (".png",))]
    outputs += _preview_outputs(out, args)
    A.check_outputs(outputs, references="ok" if args.force else "--force")
    A.refuse_inputs(outputs, scene.input_files())
    with D.connect(args.workers, args.scheduler, tpw, args.quiet) as client:
        return _tiles_on_cluster(args, client, scene, opts, out)


def _task_bar(args, n, what, skipped=0):
    bar = progress.bar(n, what, f"{what}s", args.quiet, initial=skipped, leave=True)
    return bar, (lambda done: bar.update(1)) if bar is not None else None


def _frames_on_cluster(args, client, scene, opts, frames, outs, pngs, todo) -> int:
    from .. import distributed as D
    from ..film import RenderResult, film_aovs
    from ..scene.animate import scene_at

    t0 = time.perf_counter()
    pf = D.scatter(client, D.make_payload(scene, args.shared_storage))
    rays = 0
    # Workers that see this machine's files (a local cluster, or --shared-storage) write
    # their frames themselves: no film crosses to this process, which only waits.
    local = args.workers is not None
    how = _write_options(args) if local or args.shared_storage else None

    def write_spec(f):
        if how is None:
            return None
        png = pngs.get(f)
        return (str(outs[f].absolute()), str(png.absolute()) if png else None, how)

    def done(f, r):
        nonlocal rays
        rays += RenderResult.rays_of(r["counts"])
        if r["film"] is None:  # written by the worker (counted on disk at the end)
            _warn_clamped(outs[f], r["clamped"])
            return
        res = RenderResult(image=r["film"][..., :3], aovs=film_aovs(r["film"]), film=r["film"],
                           seconds=r["seconds"], counts=r["counts"], spp=r["spp"],
                           scene=scene_at(scene, f), timings=r["timings"])  # fmt: skip
        _write(args, res, outs[f], pngs.get(f))

    def submit(f):
        return client.submit(D.frame_task, pf, f, opts, write_spec(f), pure=False)

    bar, tick = _task_bar(args, len(frames), "frame", len(frames) - len(todo))
    try:
        D.run_tasks(client, submit, todo, done, tick)
    finally:
        if bar is not None:
            bar.close()
    print(f"{args.scene}: frames {frames.start}..{frames.stop - 1}: {len(todo)} rendered on "
          f"the cluster, {len(frames) - len(todo)} already done, in "
          f"{time.perf_counter() - t0:.2f} s; {rays:,} rays", file=sys.stderr)  # fmt: skip
    return 0


def _tiles_on_cluster(args, client, scene, opts, out) -> int:
    import numpy as np

    from .. import distributed as D
    from ..film import N_CHANNELS, RenderResult, film_aovs
    from ..scene.settings import with_settings

    t0 = time.perf_counter()
    whole = with_settings(scene, width=args.width, height=args.height, spp=args.spp,
                          max_depth=args.max_depth, adaptive=args.adaptive)  # fmt: skip
    H, Wd = whole.render.height, whole.render.width
    todo = D.tile_rows(H, args.tiles or 64)
    pf = D.scatter(client, D.make_payload(scene, args.shared_storage))
    counts: dict = {}
    secs = [0.0]
    # workers on this machine (or sharing its files) write their rows into a memory-mapped
    # film here; others send them back
    where = _film_folder(args, out)
    with contextlib.ExitStack() as stack:
        if where is not None:
            path, film = stack.enter_context(D.shared_film((H, Wd, N_CHANNELS), where))
        else:
            from ..film import check_memory, film_bytes

            check_memory(film_bytes(H, Wd), f"{args.scene}: {Wd}x{H} (assembled here)")
            path, film = None, np.zeros((H, Wd, N_CHANNELS), np.float32)

        def done(rr, r):
            if r["film"] is not None:
                film[rr[0] : rr[1]] = r["film"]
            for k, v in r["counts"].items():
                counts[k] = counts.get(k, 0) + v
            secs[0] += r["task_seconds"]

        bar, tick = _task_bar(args, len(todo), "tile")
        try:

            def submit(rr):
                return client.submit(D.tile_task, pf, rr[0], rr[1], opts, path, pure=False)

            D.run_tasks(client, submit, todo, done, tick)
        finally:
            if bar is not None:
                bar.close()
        res = RenderResult(image=film[..., :3], aovs=film_aovs(film), film=film,
                           seconds=time.perf_counter() - t0, counts=counts, scene=whole,
                           spp=whole.render.spp, timings={"trace": secs[0]})  # fmt: skip
        _write(args, res, out, args.png)  # while the film's file is there
    print(f"{args.scene}: {Wd}x{H} in {len(todo)} tiles on the cluster in {res.seconds:.2f} s "
          f"({secs[0]:.2f} s in tasks); {res.rays:,} rays", file=sys.stderr)  # fmt: skip
    return 0


def _render_frames(args, scene) -> int:
    """``--frames A:B``: numbered frames of an animated scene; frames whose files exist
    are kept (a rerun resumes where an interrupted one stopped), unless ``--force``."""
    from ..scene.animate import scene_at

    frames, outs, pngs = _frame_outputs(args, scene)
    todo = _frames_to_do(args, scene, frames, outs, pngs)
    skipped = len(frames) - len(todo)
    bar = progress.bar(len(frames), "frame", "frames", args.quiet, initial=skipped, leave=True)
    t0 = time.perf_counter()
    rays = 0
    try:
        for f in todo:
            files.check_interrupt()
            result = _render_one(
                args, scene_at(scene, f), lambda done, total: files.check_interrupt()
            )
            rays += result.rays
            _write(args, result, outs[f], pngs.get(f))
            if bar is not None:
                bar.update(1)
    finally:
        if bar is not None:
            bar.close()
    dt = time.perf_counter() - t0
    print(
        f"{args.scene}: frames {frames.start}..{frames.stop - 1}: {len(todo)} rendered, "
        f"{skipped} already done, in {dt:.2f} s; {rays:,} rays",
        file=sys.stderr,
    )
    return 0
