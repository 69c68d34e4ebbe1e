"""``raytrace reference | compare | report``: Mitsuba references and the checks against them."""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

from ..errors import UserError, one_line, warn
from . import args as A


def _refuse_named_twice(paths) -> None:
    """UserError when two of ``paths`` are one file (also through a link)."""
    named: dict = {}
    for p in paths:
        real = os.path.realpath(p)
        if real in named:
            raise UserError(f"{p}: named twice (also as {named[real]}); give each scene once")
        named[real] = p


def run_reference(args) -> int:
    from ..scene import load_scene
    from ..validation.reference import (
        REF_SPP,
        default_ref_path,
        incomplete_reference,
        reference_files,
        reference_status,
    )

    paths = args.scene
    _refuse_named_twice(paths)
    if args.output and len(paths) > 1:
        raise UserError("-o: names one reference; with several scenes each goes to refs/NAME.exr")
    A.cluster(args)  # cluster options without a cluster: refused before anything is said
    outs = [Path(args.output) if args.output else default_ref_path(p) for p in paths]
    triples = [t for p, o in zip(paths, outs) for t in _reference_files(f"reference of {p}", o)]
    A.refuse_same_files(triples)
    scenes = [load_scene(Path(path)) for path in paths]
    # only the references it would write need a writable folder: a read-only set of
    # current references is kept (it was refused: "folder refs is not writable")
    kept = [not args.force and any(p.exists() for p in reference_files(o)) for o in outs]
    for keep in (True, False):
        these = [t for p, o, k in zip(paths, outs, kept) if k == keep
                 for t in _reference_files(f"reference of {p}", o)]  # fmt: skip
        A.check_outputs(these, references="ok", write=not keep)
    A.refuse_inputs(triples, [f for sc in scenes for f in sc.input_files()])
    plan = []
    for scene, out, keep in zip(scenes, outs, kept):
        if keep:
            why = incomplete_reference(out)  # some of its files, or an unreadable sidecar
            if why is not None:
                raise UserError(f"{why}; use --force to overwrite it")
            st = reference_status(scene, out)
            if st == "stale":
                raise UserError(
                    f"{out}: the existing reference is STALE (the scene or a mesh changed); "
                    "use --force to re-render it"
                )
            print(f"{out}: kept (a reference exists, {st}; --force re-renders it)")
            _warn_kept_settings(args, scene, out)
            continue  # keep what is current
        plan.append((scene, out))
    _render_references(args, plan, args.spp or REF_SPP, args.width, args.height)
    return 0


def _warn_kept_settings(args, scene, out: Path) -> None:
    """One line on stderr where the kept reference at ``out`` was made with other
    settings than this run would render (--spp and --width/--height, or their defaults;
    an explicit --variant): it is kept all the same (never replaced without --force), but
    not silently."""
    import sys

    from ..validation.reference import REF_SPP, read_sidecar, ref_size

    meta = read_sidecar(out) or {}
    asked = {"spp": args.spp or REF_SPP}
    asked["width"], asked["height"] = ref_size(scene, args.width, args.height)
    if args.variant not in (None, "auto"):
        asked["variant"] = args.variant
    differ = {k: v for k, v in asked.items() if meta.get(k) != v}
    if differ:
        made = ", ".join(f"{k} {meta.get(k)}" for k in differ)
        want = ", ".join(f"{k} {v}" for k, v in differ.items())
        print(f"{out}: warning: the kept reference was made with {made}, not the {want} "
              "this run renders; --force re-renders it", file=sys.stderr)  # fmt: skip


def _reference_files(option: str, out: Path) -> list:
    """The files a reference at ``out`` is (:func:`raytrace.validation.reference.
    reference_files`), as check_outputs takes them: (option, path, suffixes)."""
    from ..validation.reference import reference_files

    exr, var, js = reference_files(out)
    return [(option, exr, (".exr",)), (f"{option} (variance)", var, (".exr",)),
            (f"{option} (sidecar)", js, (".json",))]  # fmt: skip


def _said(out, res) -> None:
    h, w = res.mean.shape[:2]
    print(f"{out}: {w}x{h}, {res.spp} spp, Mitsuba {res.mitsuba_version} {res.variant}, "
          f"{res.seconds:.1f} s", flush=True)  # fmt: skip


def _render_references(args, plan, spp: int, width=None, height=None) -> None:
    """Render and store the references of ``plan`` ([(scene, out EXR)]): here, one after
    another, or as one Dask task each with --workers/--scheduler."""
    from ..validation.reference import ref_size, store_reference, write_reference

    if not A.cluster(args):
        for scene, out in plan:
            res = write_reference(scene, out, spp=spp, variant=args.variant, force=True,
                                  width=width, height=height)  # fmt: skip
            _said(out, res)
        return
    from .. import distributed as D

    with D.connect(args.workers, args.scheduler, A.threads_per_worker(args)) as client:

        def submit(job):
            scene, out = job
            w, h = ref_size(scene, width, height)
            pf = client.scatter(D.make_payload(scene, args.shared_storage), hash=False)
            opts = {"spp": spp, "variant": args.variant, "width": w, "height": h}
            return client.submit(D.reference_task, pf, opts, pure=False)

        def done(job, res):
            scene, out = job
            store_reference(scene, out, res)
            _said(out, res)

        D.run_tasks(client, submit, plan, done)


def run_compare(args) -> int:
    from ..film import read_image, write_heatmap
    from ..validation.compare import (
        THRESHOLDS,
        check_same_size,
        compare_images,
        json_metrics,
        read_linear,
        read_variance,
    )
    from ..validation.reference import read_sidecar, sidecar_paths

    outputs = [("--json", args.json, (".json",)), ("--heatmap", args.heatmap, (".png",))]
    A.check_outputs(outputs)
    for what, name in (("the test", args.test), ("the reference", args.ref)):
        p = Path(name)
        if not p.is_file():  # ('' and '/' had no name for the sidecars: a traceback)
            said = "an empty name" if not name else "a folder" if p.is_dir() else "file not found"
            raise UserError(f"{name or repr(name)}: {said}; expected an image file as {what}")
    A.refuse_inputs(outputs, [args.test, args.ref, *sidecar_paths(args.ref)], "an input")
    test = read_linear(args.test, "test")
    ref = read_linear(args.ref, "reference")
    check_same_size(args.test, test, args.ref, ref)
    var_p, _ = sidecar_paths(args.ref)
    ref_var = read_variance(var_p, args.ref, ref)
    meta = read_sidecar(args.ref)
    js = sidecar_paths(args.ref)[1]
    if meta is None and js.is_file():
        try:  # a render's --stats beside its EXR is no sidecar; an unreadable file is wrong
            json.loads(js.read_text(encoding="utf-8-sig"))
        except (OSError, ValueError) as e:
            raise UserError(f"{js}: the reference's sidecar is not JSON ({one_line(e, 80)}); "
                            "render the reference again, or remove it") from None  # fmt: skip
    meta = meta or {}
    ref_spp = meta.get("spp")
    test_spp = args.spp
    if test_spp is None:
        _, _, tmeta = read_image(args.test)
        for k in ("raytrace:spp", "spp"):
            if k in tmeta:
                try:
                    test_spp = int(tmeta[k])
                except (TypeError, ValueError):
                    pass
                break
    if ref_var is not None and ref_spp and not test_spp:
        test_spp = THRESHOLDS["test_spp"]
    m = compare_images(
        test, ref, ref_var, test_spp=test_spp, ref_spp=ref_spp, max_flip=args.max_flip
    )
    for k in (
        "flip",
        "rel_mse",
        "mae",
        "rmse",
        "psnr",
        "max_error",
        "mae_Y",
        "rmse_Y",
        "rel_mse_Y",
        "ztest_fraction",
        "ztest_failed_pixels",
    ):
        if k in m:
            print(f"{k:20s} {m[k]:.6g}")
    if m.get("ztest_skipped"):
        print(f"{'ztest':20s} skipped: {m['ztest_skipped']}")
    print(
        f"{'result':20s} {'PASS' if m['passed'] else 'FAIL'}"
        + ("" if m["passed"] else ": " + "; ".join(m["failures"]))
    )
    from ..files import json_text, one_commit, write_text

    with one_commit():  # the JSON and the heat map: both new or both old
        if args.json:
            write_text(args.json, json_text(json_metrics(m), indent=2) + "\n")
        if args.heatmap:
            write_heatmap(args.heatmap, m["maps"]["flip"], "magma", 0.0, 1.0)
    return 0 if m["passed"] else 1


def run_report(args) -> int:
    from ..scene.read import SCENE_SUFFIXES
    from ..validation.report import write_report

    scenes = args.scenes or sorted(
        str(p) for suffix in SCENE_SUFFIXES for p in Path("scenes").glob(f"*{suffix}")
    )
    if not scenes:
        raise UserError("no scenes given and none in scenes/ (*.toml, *.nff, *.xml)")
    for s in scenes:
        if not Path(s).is_file():
            raise UserError(f"{s}: file not found")
    _refuse_named_twice(scenes)  # (it was rendered and counted twice, its files one)
    bench = None
    if args.benchmark:
        try:
            bench = json.loads(Path(args.benchmark).read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, ValueError) as e:
            why = getattr(e, "strerror", None) or str(e).splitlines()[0]
            raise UserError(
                f"--benchmark {args.benchmark}: cannot read it as JSON: {why}"
            ) from None
        if not isinstance(bench, dict):
            raise UserError(
                f"--benchmark {args.benchmark}: expected the JSON object that "
                "benchmarks/vs_mitsuba.py quality --json writes"
            )
        from ..validation.report_page import benchmark_entries

        try:
            entries = benchmark_entries(bench)
        except ValueError as e:
            raise UserError(
                f"--benchmark {args.benchmark}: {e}; expected the JSON object that "
                "benchmarks/vs_mitsuba.py quality --json writes"
            ) from None
        if not {Path(s).name for s in scenes} & set(entries):
            warn(args.benchmark, None, "no scene of the report is in it: no benchmark plot")
    refs = _check_report_files(args, scenes)
    A.check_outputs([("-o", Path(args.output) / "index.html", (".html",))], create_folders=True,
                    references="ok")  # fmt: skip
    # the references it may render: their folder made, as -o's is (a missing --refs
    # folder was a FAIL per scene), after the same checks as every output's
    A.check_outputs(refs, create_folders=True, references="ok")
    if A.cluster(args):  # the missing references, the long part, on the cluster first
        from ..scene import load_scene
        from ..validation.reference import (
            REF_SPP,
            default_ref_path,
            incomplete_reference,
            reference_status,
        )

        plan = []
        for sp in scenes:
            ref = default_ref_path(sp, args.refs)
            try:
                scene = load_scene(Path(sp))
            except UserError:
                continue  # the report says so, for this scene alone
            # some of a reference's files there: not ours to replace (the report says so
            # for this scene, as the one-process report does)
            try:
                missing = reference_status(scene, ref) == "missing"
            except UserError:  # (a damaged sidecar: that scene's row says so)
                continue
            if missing and ref.parent.is_dir() and incomplete_reference(ref) is None:
                plan.append((scene, ref))
        _render_references(args, plan, args.spp or REF_SPP)
    results = write_report(
        scenes,
        args.output,
        refs_dir=args.refs,
        spp=args.spp,
        variant=args.variant,
        benchmark=bench,
    )
    n_pass = sum(r.passed for r in results)
    for r in results:
        stale = (
            "  (the reference is stale: the scene or its meshes changed since it was rendered;"
            " raytrace reference --force renders it again)"
            if r.status == "stale"
            else ""
        )
        print(
            f"{'PASS' if r.passed else 'FAIL'}  {r.scene_path.name}"
            + (f"  {r.error}" if r.error else f"  flip={r.metrics['flip']:.4f}")
            + stale
        )
    print(f"{n_pass}/{len(results)} scenes pass; report: {Path(args.output) / 'index.html'}")
    mistakes = [r for r in results if r.mistake]  # a scene that cannot be read or built:
    for r in mistakes:  # the user's (exit 2), said after the others' results
        print(one_line(r.error, 4000), file=sys.stderr)
    if mistakes:
        return 2
    return 0 if n_pass == len(results) else 1


def _check_report_files(args, scenes) -> list:
    """Before any work: the report's files (index.html, metrics.json, each scene's three
    PNGs) and the references it may write are all different files, and none is a file a
    scene reads; two scenes of one name (a/s.toml, b/s.toml) would share all of theirs.
    Returns the files of the references it may write (those missing), as
    :func:`raytrace.cli.args.check_outputs` takes them.  The ``--refs`` folder may not
    be one of the report's files."""
    from ..scene import load_scene
    from ..validation.reference import default_ref_path, reference_status
    from ..validation.report import report_images

    out = Path(args.output)
    files = [("-o", out / "index.html", None), ("-o", out / "metrics.json", None)]
    names: dict[str, str] = {}
    inputs, refs, to_write = [], [], []
    for sp in dict.fromkeys(scenes):
        stem = Path(sp).stem
        if stem in names and Path(names[stem]).resolve() != Path(sp).resolve():
            raise UserError(
                f"{sp}: the same name as {names[stem]}: their references "
                f"({default_ref_path(sp, args.refs)}) and report images would be one; "
                "rename one, or report them apart"
            )
        names[stem] = sp
        files += [(f"-o (images of {sp})", out / name, None)
                  for name in report_images(Path(sp)).values()]  # fmt: skip
        ref = default_ref_path(sp, args.refs)
        refs += _reference_files(f"reference of {sp}", ref)
        try:
            scene = load_scene(Path(sp))
        except UserError:
            continue  # the report says so, in this scene's row (and exits 2)
        inputs += scene.input_files()
        try:  # the only ones it may write: a read-only set of current ones is read
            missing = reference_status(scene, ref) == "missing"
        except UserError:  # (a damaged sidecar: that scene's row says so)
            missing = False
        if missing:
            to_write += _reference_files(f"reference of {sp}", ref)
    real_refs = Path(os.path.realpath(args.refs)) if args.refs else None
    for _what, f, _ in files:  # (-o's folder is made first: a --refs of one of its
        real = Path(os.path.realpath(f))  # files, or inside one, failed after the work)
        if real_refs is not None and (real_refs == real or real in real_refs.parents):
            raise UserError(f"--refs {args.refs}: the same path as the report's {f}")
    files += refs
    A.refuse_same_files(files)
    A.refuse_inputs(files, inputs)
    A.refuse_long_names(files)  # (a scene's long name: its images' temporaries)
    return to_write


def add_parsers(subparsers) -> None:
    from ..validation.reference.variant import VARIANTS

    r = subparsers.add_parser("reference", help="render Mitsuba 3 references of scenes")
    r.add_argument("scene", nargs="+", help="scene files (TOML, NFF, XML)")
    r.add_argument("-o", "--output", help="reference .exr (default refs/SCENE_NAME.exr)")
    r.add_argument("--spp", type=A.setting("spp"), help="samples per pixel (default 1024)")
    r.add_argument("--variant", choices=VARIANTS, default="auto")
    r.add_argument("--force", action="store_true", help="overwrite an existing reference")
    r.add_argument("--width", type=A.setting("width"), help="default: 160, keeping the aspect")
    r.add_argument("--height", type=A.setting("height"))
    A.add_cluster_options(r, "the references (one task each)")
    r.set_defaults(func=run_reference)

    c = subparsers.add_parser(
        "compare", help="compare a render with a reference (exit 1 on failure)"
    )
    c.add_argument("test", help="our render (.exr)")
    c.add_argument("ref", help="reference (.exr); REF.var.exr and REF.json beside it are used")
    c.add_argument("--json", help="write the metrics here")
    c.add_argument("--heatmap", help="write the FLIP error map here (.png)")
    c.add_argument(
        "--max-flip",
        type=A.number("max-flip", 0.0, 1.0),
        help="mean HDR-FLIP threshold in [0, 1] (default from THRESHOLDS)",
    )
    c.add_argument(
        "--spp", type=A.setting("spp"), help="samples per pixel of TEST (for the Z-test)"
    )
    c.set_defaults(func=run_compare)

    p = subparsers.add_parser(
        "report", help="validate scenes against references; write an HTML report"
    )
    p.add_argument(
        "scenes", nargs="*", help="scene files (default: scenes/*.toml and scenes/*.nff)"
    )
    p.add_argument("-o", "--output", default="report", help="report folder (default report/)")
    p.add_argument("--refs", default="refs", help="reference folder (default refs/)")
    p.add_argument("--spp", type=A.setting("spp"), help="spp for references that must be rendered")
    p.add_argument("--variant", choices=VARIANTS, default="auto")
    p.add_argument(
        "--benchmark",
        metavar="FILE.json",
        help="a benchmarks/vs_mitsuba.py quality --json document: adds each scene's FLIP "
        "against spp plot of both renderers",
    )
    A.add_cluster_options(p, "the missing references (one task each)")
    p.set_defaults(func=run_report)
