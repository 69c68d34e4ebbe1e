"""The Standard Procedural Databases (SPD) timed against POV-Ray 3.7 and Mitsuba 3.

    python benchmarks/spd.py [--only balls,gears] [--repeat N] [--montage FILE.png]
                             [--no-povray] [--no-mitsuba] [--mitsuba-timeout S] [--json FILE]
                             [--embree]
    python benchmarks/spd.py --sizes [--counts 1000,10000,100000,1000000] [--repeat N]

Databases: ``scenes/spd/NAME.nff`` for raytrace and Mitsuba, ``scenes/spd/pov/NAME.pov`` for
POV-Ray (the same generator build writes both files; see scenes/spd/README.md; gears, over
5 MB, is stored as ``NAME.pov.gz`` and unpacked before timing).  The default
run is the seven databases at their default sizes plus ``teapot-s12``, the teapot at the size
that Readme.txt's statistics table uses (the default teapot has a quarter of the patches).
All three renderers run in the same session, one database at a time, interleaved in each
repeat so that drift in machine speed hits them alike; ``--repeat N`` keeps the best of N
runs for each measure separately.

Each renderer runs as a whole process with its own file:

* **raytrace**: ``python -m raytrace render NAME.nff --protocol spd --stats J -o E.exr -q``:
  the SPD protocol (512x512 pixels from 513x513 corner rays averaged, tree depth 5, no
  adaptive cutoff, two-sided teapot patches).  Whole-process wall time, and from ``J`` the
  ``input`` (NFF read + scene model), ``setup`` (geometry + Embree BVH) and ``trace``
  seconds and the ray counts (numba's one-time set-up and the kernels' cache load, ``J``'s
  ``numba``, are start-up like the imports: in the whole process, not in ``setup``, as
  POV-Ray's start-up is not in its parse time).  One untimed run comes first to warm
  numba's kernel cache, so the timed runs load compiled kernels as a user's second run
  does.  numba runs one thread per core.
* **POV-Ray 3.7** (``shutil.which("povray")``; skipped with a message when absent):
  ``povray +INAME.pov +Oout.png +W512 +H512 -D +MV3.7 -A +FN +HIheader.inc``: 512x512, one
  ray per pixel centre, no anti-aliasing.  Its default thread count is one per core, like
  ours.  The header is passed with POV-Ray's include-header option, so the generated files
  stay as they are:
  ``global_settings { assumed_gamma 1.0 max_trace_level 5 adc_bailout 0 }``.
  ``max_trace_level 5`` is POV-Ray's default anyway; ``adc_bailout 0`` turns off its
  adaptive depth cutoff, as SPD rule 8 asks and as our protocol does; ``assumed_gamma``
  silences 3.7's warning (1.0 is what it uses without it).  Whole-process wall time, and the
  "Parse Time", "Bounding Time" and "Trace Time" POV-Ray prints on stderr.
* **Mitsuba 3** (``llvm_ad_rgb``; skipped when only ``scalar_rgb`` works, because there the
  integrator runs in Python per ray and measures nothing but Python): the NFF scene loaded
  by our reader, converted by our converter
  (:func:`raytrace.validation.reference.convert.to_mitsuba_dict`) and rendered by our
  Whitted model as a Mitsuba integrator, exactly as ``benchmarks/vs_mitsuba.py`` does it.
  The run uses 512x512 at 1 spp and tree depth 5 (``max_depth`` 4 bounces).
  Preprocessing is reading, converting and ``mi.load_dict``, which builds Mitsuba's BVH.
  Ray tracing is a second ``mi.render`` in the same process (JIT done, synchronised by
  reading the image).  The whole process counts everything up to the EXR written after
  the first render, which includes the JIT compile; the second render is subtracted, and
  so is our part of the process, the stand-in for the XML parse Mitsuba would do itself
  (importing our modules, numba's set-up, reading the NFF and converting it): Mitsuba's
  whole process is Python, ``import mitsuba``, ``set_variant``, ``load_dict``, the first
  render and the EXR (this favours Mitsuba; before 2026-12-21 our part, 0.6 - 1.0 s, was
  counted in it).
  An untimed process comes first so that Dr.Jit's kernel cache is warm, as for ours.
  When a database does not load within ``--mitsuba-timeout`` seconds, or the converter
  refuses it, the reason is printed and the run goes on.

**The ceiling (``--embree``).** For each database, one more process renders under the
protocol, records every ray its render traces, and replays them through Embree alone
(:func:`raytrace.profiling.replay.replay_embree`: camera and the camera hits' shadow rays in
the renderer's own 16-ray packets, the others one by one, as the renderer traces them),
best of ``--repeat``.  POV-Ray's trace time over that is the most that any shading code of
ours could reach on top of the same Embree calls: where it is below 5, the 5x target needs
faster ray queries, not faster shading.

**Why this is equal work.** Mitsuba at 1 spp shoots 512^2 = 262,144 camera rays, and we
shoot 513^2 = 263,169 (0.4 % more).  Mitsuba's vectorised integrator follows *one* delta lobe
per hit, chosen in proportion to its weight, and we follow both.  On the databases whose
specular surfaces only reflect (balls, rings, teapot) and on those with no specular surfaces
(tetra, tree), that is the same tree.  On the two with transmitters (gears, mount) Mitsuba
traces one continuation ray where we trace two.  So Mitsuba never does more work than we do
and does less on gears and mount: the comparison favours Mitsuba.  POV-Ray shoots 512^2
pixel-centre rays and follows every reflection and refraction ray to depth 5, as we do.
Its ray counts are printed beside ours.

Tables: (1) preprocessing (POV-Ray: parse + bounding; ours: input + setup; Mitsuba:
read + convert + load_dict), ray tracing, whole process, our rays/s (all rays in ``J`` /
trace seconds) and the ratios POV-Ray / ours and Mitsuba / ours; (2) our ray counts beside
the SPD Readme's published table (within 10 % is what Readme.txt expects of a classical ray
tracer), with POV-Ray's own counts for context; (3) the targets, met or not.

``--sizes``: preprocessing time against primitive count.  NFF files of n random spheres,
for n = 10^3 ... 10^6, are written to a temporary folder, with equivalent POV files when
POV-Ray is present.  It prints ours (input + setup) and POV-Ray's (parse + bounding), the
time per primitive and the log-log slope.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
# Whole processes are timed as an installed raytrace runs: with its bytecode cached
# (PYTHONDONTWRITEBYTECODE, set in some shells, would recompile every edited module
# in every timed process).
os.environ.pop("PYTHONDONTWRITEBYTECODE", None)
sys.path.insert(0, str(ROOT))

SPD = ROOT / "scenes" / "spd"
DATABASES = ("balls", "gears", "mount", "rings", "teapot", "tetra", "tree")
#: The teapot at size factor 12: the size of Readme.txt's statistics table (9264 prims).
EXTRA = ("teapot-s12",)
SIZE = 512
try:  # SPD rule 7: maximum tree depth 5 with the eye ray at depth 1, i.e. 4 bounces
    from raytrace.spd import MAX_DEPTH as SPD_MAX_DEPTH  # noqa: E402
except ImportError:
    SPD_MAX_DEPTH = 4
POV_HEADER = "global_settings { assumed_gamma 1.0 max_trace_level 5 adc_bailout 0 }\n"

#: Readme.txt of https://github.com/erich666/StandardProceduralDatabases (SPD 3.14), the
#: statistics table: rays for 513x513 eye rays, tree depth 5.  The teapot row is for size
#: factor 12 (9264 primitives), i.e. ``teapot-s12``.
PUBLISHED = {
    "balls": {"eye_hit": 263169, "reflect": 175095, "refract": 0, "shadow": 954368},
    "gears": {"eye_hit": 245086, "reflect": 304643, "refract": 207564, "shadow": 2246955},
    "mount": {"eye_hit": 173125, "reflect": 354769, "refract": 354769, "shadow": 412922},
    "rings": {"eye_hit": 263169, "reflect": 315236, "refract": 0, "shadow": 1085002},
    "teapot-s12": {"eye_hit": 161120, "reflect": 225248, "refract": 0, "shadow": 407656},
    "tetra": {"eye_hit": 49788, "reflect": 0, "refract": 0, "shadow": 46112},
    "tree": {"eye_hit": 169836, "reflect": 0, "refract": 0, "shadow": 1097419},
}
RAY_KINDS = ("eye_hit", "reflect", "refract", "shadow")

_REPLAY = r"""
import json, sys
from raytrace.profiling.replay import best_replay_seconds
from raytrace.renderer import Prepared, render
from raytrace.scene import load_scene
from raytrace.spd import corner_scene

path, repeat = sys.argv[1], int(sys.argv[2])
sc = corner_scene(load_scene(path, twosided_patches=True))
prep = Prepared(sc)
warm = render(sc, prepared=prep, tree_cutoff=False)
trace = min(render(sc, prepared=prep, tree_cutoff=False).timings["trace"] for _ in range(repeat))
rec = render(sc, prepared=prep, tree_cutoff=False, record=warm.rays_per_row).rays_traced
assert len(rec) == warm.rays, (len(rec), warm.rays)
embree = best_replay_seconds(prep.embree.handle, rec, repeat)
print("RESULT " + json.dumps({"trace": trace, "embree": embree, "rays": int(len(rec))}))
"""

_MI_SPD = r"""
import json, sys, time
t0 = time.perf_counter()
nff, w, h, spp, maxd, out, variant = sys.argv[1:8]
w, h, spp, maxd = int(w), int(h), int(spp), int(maxd)
import numpy as np
import mitsuba as mi
mi.set_variant(variant)
t_mi = time.perf_counter()
from raytrace import geometry, jitcache
from raytrace.film import write_image
from raytrace.scene import load_scene
from raytrace.validation.reference import at_resolution
from raytrace.scene.settings import with_settings
from raytrace.validation.reference.convert import to_mitsuba_dict
jitcache.numba_setup()  # our converter's start-up, not Mitsuba's
t1 = time.perf_counter()
try:
    sc = load_scene(nff, twosided_patches=True)  # SPD rule 2, as --protocol spd
except TypeError:
    sc = load_scene(nff)
sc = with_settings(at_resolution(sc, w, h), spp=spp, max_depth=maxd)
d = to_mitsuba_dict(sc, geometry.build(sc), w, h, spp=spp, seed=0)
t2 = time.perf_counter()
ms = mi.load_dict(d)
t3 = time.perf_counter()
img = np.array(mi.render(ms, spp=spp, seed=0), np.float32)[..., :3]
t4 = time.perf_counter()
write_image(out, img, ["R", "G", "B"])
t5 = time.perf_counter()
img2 = np.array(mi.render(ms, spp=spp, seed=1))
t6 = time.perf_counter()
print("RESULT " + json.dumps({"imports": t1 - t0, "ours_imports": t1 - t_mi,
    "convert": t2 - t1, "load_dict": t3 - t2,
    "first_render": t4 - t3, "write": t5 - t4, "render": t6 - t5,
    "after_write": time.perf_counter() - t5}), flush=True)
"""


# ----------------------------------------------------------------------------- helpers


def _rel(p: Path) -> str:
    try:
        return str(p.relative_to(ROOT))
    except ValueError:
        return str(p)


def _env(variant: str | None = None) -> dict:
    if variant == "llvm_ad_rgb":
        from raytrace.validation.reference.variant import llvm_env

        env = llvm_env()
    else:
        env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _tail(text: str, n: int = 3) -> str:
    lines = [x for x in (text or "").strip().splitlines() if x.strip()]
    return " | ".join(lines[-n:]) if lines else "(no output)"


def _best(runs: list[dict]) -> dict:
    """Per-key minimum over runs of numbers (best of N for each measure separately)."""
    out = dict(runs[0])
    for r in runs[1:]:
        for k, v in r.items():
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                out[k] = min(out[k], v)
    return out


def _f(x, fmt="{:.2f}") -> str:
    return "-" if x is None else fmt.format(x)


def _ratio(a, b) -> str:
    return "-" if a is None or b is None or b <= 0 else f"{a / b:.2f}"


# ----------------------------------------------------------------------------- POV-Ray

_POV_TIME = {
    k: re.compile(rf"{k} Time:[^(]*\(([\d.]+) seconds\)\s*using (\d+) thread")
    for k in ("Parse", "Bounding", "Trace")
}
_POV_COUNT = {
    "rays": r"Rays:\s+(\d+)",
    "shadow": r"Shadow Ray Tests:\s+(\d+)",
    "reflect": r"Reflected Rays:\s+(\d+)",
    "refract": r"Refracted Rays:\s+(\d+)",
    "transmit": r"Transmitted Rays:\s+(\d+)",
}


def parse_povray_stats(text: str) -> dict:
    """Times and ray counts from POV-Ray 3.7's statistics (its stderr)."""
    out = {}
    for k, rx in _POV_TIME.items():
        m = rx.search(text)
        if not m:
            raise RuntimeError(f"POV-Ray printed no '{k} Time': {_tail(text)}")
        out[k.lower()] = float(m.group(1))
        out[k.lower() + "_threads"] = int(m.group(2))
    for k, rx in _POV_COUNT.items():
        m = re.search(rx, text)
        out[k] = int(m.group(1)) if m else 0
    return out


def pov_file(name: str, tmp: Path) -> Path:
    """``scenes/spd/pov/NAME.pov``; a database stored gzipped (``NAME.pov.gz``, the one
    over 5 MB) is unpacked into ``tmp`` first, outside any timing."""
    plain = SPD / "pov" / f"{name}.pov"
    packed = plain.with_name(plain.name + ".gz")
    if plain.is_file() or not packed.is_file():
        return plain
    import gzip

    out = tmp / plain.name
    with gzip.open(packed, "rb") as f:
        out.write_bytes(f.read())
    return out


def run_povray(pov: Path, tmp: Path, width=SIZE, height=SIZE) -> dict:
    hdr = tmp / "spd_header.inc"
    if not hdr.exists():
        hdr.write_text(POV_HEADER)
    cmd = [
        shutil.which("povray"),
        f"+I{pov}",
        f"+O{tmp / (pov.stem + '.pov.png')}",
        f"+W{width}",
        f"+H{height}",
        "-D",
        "+MV3.7",
        "-A",
        "+FN",
        f"+HI{hdr}",
    ]
    t = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp)
    wall = time.perf_counter() - t
    if r.returncode != 0:
        raise RuntimeError(f"povray failed on {pov.name}: {_tail(r.stderr)}")
    s = parse_povray_stats(r.stderr)
    s["whole"] = wall
    s["prep"] = s["parse"] + s["bounding"]
    return s


def povray_version() -> str:
    r = subprocess.run(["povray", "--version"], capture_output=True, text=True)
    m = re.search(r"POV-Ray (\S+)", r.stdout + r.stderr)
    return m.group(1) if m else "?"


# ----------------------------------------------------------------------------- ours


def run_ours(nff: Path, tmp: Path) -> dict:
    stats, exr = tmp / f"{nff.stem}.json", tmp / f"{nff.stem}.exr"
    cmd = [sys.executable, "-m", "raytrace", "render", str(nff), "--protocol", "spd"]
    cmd += ["--stats", str(stats), "-o", str(exr), "-q"]
    t = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, env=_env())
    wall = time.perf_counter() - t
    if r.returncode != 0:
        raise RuntimeError(f"raytrace failed on {nff.name}: {_tail(r.stderr)}")
    j = json.loads(stats.read_text())
    sec = j["seconds"]
    rays = j["eye_rays"] + j["reflect_rays"] + j["refract_rays"] + j["shadow_rays"]
    return {
        "whole": wall,
        "input": sec["input"],
        "setup": sec["setup"],
        "prep": sec["input"] + sec["setup"],
        "trace": sec["trace"],
        "total": sec["total"],
        "threads": j.get("threads"),
        "rays": rays,
        "eye": j["eye_rays"],
        "eye_hit": j["eye_hit_rays"],
        "reflect": j["reflect_rays"],
        "refract": j["refract_rays"],
        "shadow": j["shadow_rays"],
        "size": (j.get("width"), j.get("height")),
        "exr": str(exr),
    }


def run_replay(nff: Path, repeat: int) -> dict:
    """Our trace time in one process (best of ``repeat`` renders after a warm one) and
    Embree alone on the very rays those renders trace, in the same packets
    (:func:`raytrace.profiling.replay.replay_embree`; best of ``repeat``): the trace time
    a renderer with no cost but Embree's would reach."""
    cmd = [sys.executable, "-c", _REPLAY, str(nff), str(max(1, repeat))]
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, env=_env())
    line = [x for x in r.stdout.splitlines() if x.startswith("RESULT ")]
    if r.returncode != 0 or not line:
        raise RuntimeError(f"replay failed on {nff.name}: {_tail(r.stderr)}")
    return json.loads(line[0][7:])


# ----------------------------------------------------------------------------- Mitsuba


def run_mitsuba(nff: Path, tmp: Path, variant: str, timeout: float) -> dict:
    cmd = [sys.executable, "-c", _MI_SPD, str(nff), str(SIZE), str(SIZE), "1"]
    cmd += [str(SPD_MAX_DEPTH), str(tmp / f"{nff.stem}.mi.exr"), variant]
    t = time.perf_counter()
    try:
        r = subprocess.run(
            cmd, capture_output=True, text=True, cwd=ROOT, env=_env(variant), timeout=timeout
        )
    except subprocess.TimeoutExpired:
        raise RuntimeError(f"did not finish within {timeout:.0f} s (--mitsuba-timeout)") from None
    wall = time.perf_counter() - t
    line = [x for x in r.stdout.splitlines() if x.startswith("RESULT ")]
    if r.returncode != 0 or not line:
        raise RuntimeError(f"exit {r.returncode}: {_tail(r.stderr, 2)}")
    d = json.loads(line[0][7:])
    d["prep"] = d["convert"] + d["load_dict"]
    d["trace"] = d["render"]
    # after_write: the second render and the rest; our reader and converter (imports,
    # numba's set-up, convert) stand in for the XML parse Mitsuba would do: not counted
    d["whole"] = wall - d["after_write"] - d["ours_imports"] - d["convert"]
    return d


# ----------------------------------------------------------------------------- tables


def print_tables(names, pov, ours, mits, pov_threads, our_threads):
    print()
    print(
        "Times in seconds, best of the runs.  Preprocessing: POV-Ray parse + bounding; "
        "ours input + setup; Mitsuba read + convert + load_dict.  Ray tracing: POV-Ray "
        "'Trace Time'; ours 'trace'; Mitsuba a warm mi.render.  rays/s: ours, all rays / "
        "trace s."
    )
    print(
        f"Threads: POV-Ray {pov_threads or '-'} (its default: all cores), "
        f"ours {our_threads or '-'} (numba: all cores)."
    )
    print()
    print(
        "| database | prep POV | prep ours | prep Mitsuba | trace POV | trace ours | "
        "trace Mitsuba | whole POV | whole ours | whole Mitsuba | ours M rays/s | "
        "POV / ours trace | Mitsuba / ours trace | POV / ours whole | Mitsuba / ours whole |"
    )
    print("|---" * 15 + "|")
    for n in names:
        p, o, m = pov.get(n), ours.get(n), mits.get(n)

        def g(d, k):
            return None if d is None else d.get(k)

        rps = None if o is None or not o["trace"] else o["rays"] / o["trace"] / 1e6
        cells = [
            n,
            _f(g(p, "prep"), "{:.3f}"),
            _f(g(o, "prep"), "{:.3f}"),
            _f(g(m, "prep"), "{:.3f}"),
            _f(g(p, "trace"), "{:.3f}"),
            _f(g(o, "trace"), "{:.3f}"),
            _f(g(m, "trace"), "{:.3f}"),
            _f(g(p, "whole")),
            _f(g(o, "whole")),
            _f(g(m, "whole")),
            _f(rps, "{:.1f}"),
            _ratio(g(p, "trace"), g(o, "trace")),
            _ratio(g(m, "trace"), g(o, "trace")),
            _ratio(g(p, "whole"), g(o, "whole")),
            _ratio(g(m, "whole"), g(o, "whole")),
        ]
        print("| " + " | ".join(cells) + " |")

    print()
    print(
        "Ray counts: ours (513x513 eye rays) against the SPD Readme.txt table "
        "(https://github.com/erich666/StandardProceduralDatabases, Readme.txt); "
        "diff = ours / published - 1; 'ok' = within 10 %.  POV-Ray's own counts "
        "(512x512 pixel centres) for context."
    )
    print()
    hdr = ["database"]
    for k in RAY_KINDS:
        hdr += [f"{k} ours", f"{k} SPD", "diff", "ok"]
    hdr += ["POV reflect", "POV refract + transmit", "POV shadow tests"]
    print("| " + " | ".join(hdr) + " |")
    print("|---" * len(hdr) + "|")
    for n in names:
        o, p, pub = ours.get(n), pov.get(n), PUBLISHED.get(n)
        row = [n]
        for k in RAY_KINDS:
            v = None if o is None else o[k]
            ref = None if pub is None else pub[k]
            row += [_f(v, "{:,}"), _f(ref, "{:,}")]
            if v is None or ref is None:
                row += ["-", "-"]
            elif ref == 0:
                row += ["0 %" if v == 0 else "inf", "yes" if v == 0 else "**no**"]
            else:
                d = v / ref - 1
                row += [f"{100 * d:+.1f} %", "yes" if abs(d) <= 0.10 else "**no**"]
        if p is None:
            row += ["-", "-", "-"]
        else:
            row += [f"{p['reflect']:,}", f"{p['refract'] + p['transmit']:,}", f"{p['shadow']:,}"]
        print("| " + " | ".join(row) + " |")
    if "teapot" in names:
        print(
            "(teapot is the generator's default size 6; Readme.txt's row is the size-12 "
            "teapot, compared as teapot-s12)"
        )


def print_replay(names, pov, replay):
    """The ceiling of the 5x target: POV-Ray's trace time over Embree alone's on our rays
    (a renderer that spent nothing but Embree's time would reach that ratio, no more)."""
    print()
    print("Embree alone on our rays (--embree; best of the repeats, in one process):")
    print()
    print("| database | rays | our trace s | Embree alone s | Embree / ours | POV trace s "
          "| POV / Embree alone (the ceiling of POV / ours) | 5x reachable? |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    for n in names:
        e = replay.get(n)
        if e is None:
            continue
        p = pov.get(n)
        ceiling = p["trace"] / e["embree"] if p else None
        reach = "-" if ceiling is None else ("yes" if ceiling >= 5 else "**no**")
        print(f"| {n} | {e['rays']:,} | {e['trace']:.3f} | {e['embree']:.3f} "
              f"| {e['embree'] / e['trace']:.2f} | {_f(p and p['trace'], '{:.3f}')} "
              f"| {_f(ceiling)} | {reach} |")  # fmt: skip


def print_targets(names, pov, ours, mits):
    def judge(label, per_db):
        bad = [n for n, ok in per_db.items() if ok is False]
        missing = [n for n in names if per_db.get(n) is None]
        got = [n for n, ok in per_db.items() if ok is not None]
        if not got:
            verdict = "not measured"
        elif bad:
            verdict = "NOT MET (" + ", ".join(bad) + ")"
        else:
            verdict = "met" + (" on those measured" if missing else "")
        extra = f"; not measured: {', '.join(missing)}" if missing and got else ""
        print(f"  {label}: {verdict}{extra}")

    def cmp(a, b, f):
        return None if a is None or b is None else f(a, b)

    print()
    print("Targets:")
    judge(
        "our ray tracing >= 5x faster than POV-Ray's, every database",
        {n: cmp(ours.get(n), pov.get(n), lambda o, p: p["trace"] >= 5 * o["trace"]) for n in names},
    )
    judge(
        "our whole process faster than POV-Ray's, every database",
        {n: cmp(ours.get(n), pov.get(n), lambda o, p: o["whole"] < p["whole"]) for n in names},
    )
    judge(
        "our whole process faster than Mitsuba's, every database",
        {n: cmp(ours.get(n), mits.get(n), lambda o, m: o["whole"] < m["whole"]) for n in names},
    )
    judge(
        "our preprocessing <= POV-Ray's parse + bounding, every database",
        {n: cmp(ours.get(n), pov.get(n), lambda o, p: o["prep"] <= p["prep"]) for n in names},
    )


# ----------------------------------------------------------------------------- montage


def write_montage(path, exrs: list[tuple[str, str]], tile: int = 256, cols: int = 4):
    """Our renders side by side, ``tile`` pixels square each, ``cols`` to a row, as an
    8-bit sRGB PNG (linear resize, then :func:`raytrace.film.write_png`: clamp + sRGB)."""
    import OpenImageIO as oiio

    from raytrace.film import read_rgb, write_png

    rows = math.ceil(len(exrs) / cols)
    sheet = np.zeros((rows * tile, cols * tile, 3), np.float32)
    for i, (_, exr) in enumerate(exrs):
        rgb = np.ascontiguousarray(read_rgb(exr), np.float32)
        buf = oiio.ImageBuf(oiio.ImageSpec(rgb.shape[1], rgb.shape[0], 3, oiio.FLOAT))
        buf.set_pixels(oiio.ROI(), rgb)
        small = oiio.ImageBufAlgo.resize(buf, roi=oiio.ROI(0, tile, 0, tile, 0, 1, 0, 3))
        y, x = divmod(i, cols)
        sheet[y * tile : (y + 1) * tile, x * tile : (x + 1) * tile] = np.asarray(
            small.get_pixels(oiio.FLOAT)
        ).reshape(tile, tile, 3)
    write_png(path, sheet)
    print(f"montage: {path} ({', '.join(n for n, _ in exrs)}; {cols} per row, {tile}^2 each)")


# ----------------------------------------------------------------------------- main run


def _mitsuba_variant(args):
    if args.no_mitsuba:
        print("Mitsuba: skipped (--no-mitsuba)")
        return None
    try:
        import importlib.util

        if importlib.util.find_spec("mitsuba") is None:
            print("Mitsuba: not installed, skipped")
            return None
        from raytrace.validation.reference.variant import choose_variant, llvm_env

        v = choose_variant("auto")
    except Exception as e:  # noqa: BLE001 - report and go on
        print(f"Mitsuba: unavailable ({e}), skipped")
        return None
    if v != "llvm_ad_rgb":
        print(
            "Mitsuba: only scalar_rgb works here (no working libLLVM; install libllvm19); "
            "its integrator would run in Python per ray, so Mitsuba is skipped"
        )
        return None
    import mitsuba

    print(
        f"Mitsuba {mitsuba.__version__}: llvm_ad_rgb "
        f"(DRJIT_LIBLLVM_PATH={llvm_env().get('DRJIT_LIBLLVM_PATH')})"
    )
    return v


def bench(args):
    names = args.only.split(",") if args.only else list(DATABASES + EXTRA)
    for n in names:
        if not (SPD / f"{n}.nff").is_file():
            sys.exit(f"no database {n!r}: scenes/spd/{n}.nff does not exist")
    _machine()
    has_pov = shutil.which("povray") is not None and not args.no_povray
    if args.no_povray:
        print("POV-Ray: skipped (--no-povray)")
    elif not has_pov:
        print("POV-Ray: not found on PATH (apt-get install povray), skipped")
    else:
        print(f"POV-Ray {povray_version()}: {shutil.which('povray')}, header: {POV_HEADER.strip()}")
    variant = _mitsuba_variant(args)
    print(
        f"repeat {args.repeat} (best of); ours and Mitsuba are each run once untimed first "
        "(warm numba / Dr.Jit kernel caches)"
    )
    pov, ours, mits, replay = {}, {}, {}, {}
    pov_threads = our_threads = None
    tmpdir = tempfile.mkdtemp(prefix="spd-bench-")
    tmp = Path(tmpdir)
    try:
        for n in names:
            nff, povf = SPD / f"{n}.nff", pov_file(n, tmp)
            print(f"{n}:", flush=True)
            runs_p, runs_o, runs_m = [], [], []
            try:
                run_ours(nff, tmp)  # warm numba's cache (untimed)
                ok_ours = True
            except Exception as e:  # noqa: BLE001
                print(f"  raytrace: {e}")
                ok_ours = False
            do_pov = has_pov and povf.is_file()
            if has_pov and not povf.is_file():
                print(f"  POV-Ray: no {_rel(povf)}, skipped")
            do_mi = variant is not None
            if do_mi:
                try:
                    run_mitsuba(nff, tmp, variant, args.mitsuba_timeout)  # warm Dr.Jit's cache
                except Exception as e:  # noqa: BLE001
                    print(f"  Mitsuba: cannot render {n}: {e}")
                    do_mi = False
            for _ in range(args.repeat):
                if do_pov:
                    try:
                        runs_p.append(run_povray(povf, tmp))
                    except Exception as e:  # noqa: BLE001
                        print(f"  POV-Ray: {e}")
                        do_pov = False
                if ok_ours:
                    try:
                        runs_o.append(run_ours(nff, tmp))
                    except Exception as e:  # noqa: BLE001
                        print(f"  raytrace: {e}")
                        ok_ours = False
                if do_mi:
                    try:
                        runs_m.append(run_mitsuba(nff, tmp, variant, args.mitsuba_timeout))
                    except Exception as e:  # noqa: BLE001
                        print(f"  Mitsuba: {e}")
                        do_mi = False
            if args.embree and ok_ours:
                try:
                    replay[n] = run_replay(nff, args.repeat)
                    e = replay[n]
                    print(f"  Embree alone on our {e['rays']:,} rays {e['embree']:.3f} s "
                          f"(our trace in the same process {e['trace']:.3f} s)")  # fmt: skip
                except Exception as e:  # noqa: BLE001
                    print(f"  replay: {e}")
            if runs_p:
                pov[n] = _best(runs_p)
                pov_threads = pov[n]["trace_threads"]
                p = pov[n]
                print(
                    f"  POV-Ray  parse {p['parse']:.3f} + bounding {p['bounding']:.3f}, "
                    f"trace {p['trace']:.3f} ({p['trace_threads']} threads), "
                    f"whole {p['whole']:.2f} s"
                )
            if runs_o:
                ours[n] = _best(runs_o)
                our_threads = ours[n]["threads"]
                o = ours[n]
                print(
                    f"  raytrace input {o['input']:.3f} + setup {o['setup']:.3f}, "
                    f"trace {o['trace']:.3f} ({o['threads']} threads), whole {o['whole']:.2f} s, "
                    f"{o['rays']:,} rays"
                )
            if runs_m:
                mits[n] = _best(runs_m)
                m = mits[n]
                print(
                    f"  Mitsuba  convert {m['convert']:.3f} + load_dict {m['load_dict']:.3f}, "
                    f"first render {m['first_render']:.3f}, render {m['render']:.3f}, "
                    f"whole {m['whole']:.2f} s"
                )
        print_tables(names, pov, ours, mits, pov_threads, our_threads)
        if replay:
            print_replay(names, pov, replay)
        print_targets(names, pov, ours, mits)
        if args.montage:
            exrs = [(n, ours[n]["exr"]) for n in DATABASES if n in ours]
            if exrs:
                write_montage(args.montage, exrs)
            else:
                print("montage: no renders of ours to show")
        if args.json:
            Path(args.json).write_text(
                json.dumps(
                    {"povray": pov, "raytrace": ours, "mitsuba": mits, "embree_alone": replay},
                    indent=1,
                )
            )
    finally:
        shutil.rmtree(tmpdir, ignore_errors=True)


def _machine():
    import platform

    la = os.getloadavg() if hasattr(os, "getloadavg") else None
    print(
        f"machine: {platform.machine()}, {os.cpu_count()} cores, python "
        f"{platform.python_version()}"
        + (f", load average {la[0]:.2f} {la[1]:.2f} {la[2]:.2f}" if la else "")
    )


# ----------------------------------------------------------------------------- --sizes


def write_sphere_files(n: int, folder: Path, seed: int = 0) -> tuple[Path, Path]:
    """``n`` random spheres in [-1, 1]^3 at constant density, matte, one light, as NFF and
    as the equivalent POV file (the SPD generator's own POV style)."""
    rng = np.random.default_rng(seed)
    c = rng.uniform(-1.0, 1.0, (n, 3))
    r = 0.25 * n ** (-1.0 / 3.0)
    body = "\n".join(f"{x:.6g} {y:.6g} {z:.6g}" for x, y, z in c.tolist())
    nff = folder / f"spheres-{n}.nff"
    nff.write_text(
        "b 0.078 0.361 0.753\nv\nfrom 3 2.4 2\nat 0 0 0\nup 0 0 1\nangle 45\nhither 0.01\n"
        "resolution 512 512\nl 4 3 5\nf 1 0.75 0.33 0.8 0 100000 0 1\n"
        + "".join(f"s {p} {r:.6g}\n" for p in body.split("\n"))
    )
    pov = folder / f"spheres-{n}.pov"
    pov.write_text(
        "background { color red 0.078 green 0.361 blue 0.753 }\n"
        "camera { location <3, 2.4, 2> sky <0, 0, 1> up <0, 0, 1> right <-1, 0, 0> "
        "angle 45 look_at <0, 0, 0> }\n"
        "light_source { <4, 3, 5> color red 1 green 1 blue 1 }\n"
        "#declare txt001 = texture { pigment { color red 1 green 0.75 blue 0.33 } "
        "finish { ambient 0 diffuse 0.8 } }\n"
        + "".join(
            f"sphere {{ <{p.replace(' ', ', ')}>, {r:.6g}  texture {{ txt001 }} }}\n"
            for p in body.split("\n")
        )
    )
    return nff, pov


def sizes(args):
    counts = [int(float(x)) for x in args.counts.split(",")]
    _machine()
    has_pov = shutil.which("povray") is not None and not args.no_povray
    if not has_pov:
        print("POV-Ray: " + ("skipped (--no-povray)" if args.no_povray else "not found, skipped"))
    rows = []
    with tempfile.TemporaryDirectory(prefix="spd-sizes-") as t:
        tmp = Path(t)
        for i, n in enumerate(counts):
            nff, pov = write_sphere_files(n, tmp)
            print(f"{n:,} spheres: NFF {nff.stat().st_size / 1e6:.1f} MB", flush=True)
            o = p = None
            try:
                if i == 0:
                    run_ours(nff, tmp)  # warm numba's cache (untimed)
                o = _best([run_ours(nff, tmp) for _ in range(args.repeat)])
            except Exception as e:  # noqa: BLE001 - report and go on
                print(f"  raytrace: {e}")
            if has_pov:
                try:
                    p = _best([run_povray(pov, tmp) for _ in range(args.repeat)])
                except Exception as e:  # noqa: BLE001
                    print(f"  POV-Ray: {e}")
            rows.append((n, o, p))
            nff.unlink()
            pov.unlink()
    print()
    print(
        "| spheres | ours input s | ours setup s | ours prep s | ours us / prim | "
        "POV parse s | POV bounding s | POV prep s | POV us / prim | POV / ours prep |"
    )
    print("|---" * 10 + "|")
    for n, o, p in rows:
        cells = [f"{n:,}"]
        if o:
            cells += [
                f"{o['input']:.3f}",
                f"{o['setup']:.3f}",
                f"{o['prep']:.3f}",
                f"{1e6 * o['prep'] / n:.2f}",
            ]
        else:
            cells += ["-"] * 4
        if p:
            cells += [
                f"{p['parse']:.3f}",
                f"{p['bounding']:.3f}",
                f"{p['prep']:.3f}",
                f"{1e6 * p['prep'] / n:.2f}",
                _ratio(p["prep"], o["prep"] if o else None),
            ]
        else:
            cells += ["-"] * 5
        print("| " + " | ".join(cells) + " |")
    if len(rows) >= 2:

        def slope(a, b, k):
            (n0, o0, p0), (n1, o1, p1) = a, b
            d0, d1 = (o0, o1) if k == "ours" else (p0, p1)
            if d0 is None or d1 is None or d0["prep"] <= 0 or d1["prep"] <= 0:
                return None
            return math.log(d1["prep"] / d0["prep"]) / math.log(n1 / n0)

        for k in ("ours",) + (("POV-Ray",) if has_pov else ()):
            s_all = slope(rows[0], rows[-1], k)
            s_end = slope(rows[-2], rows[-1], k)
            print(
                f"{k}: log-log slope of preprocessing time, {rows[0][0]:,} -> {rows[-1][0]:,}: "
                f"{_f(s_all)}; last step: {_f(s_end)} (1 = linear)"
            )


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--only", help="comma-separated databases (default: all seven + teapot-s12)")
    ap.add_argument("--repeat", type=int, default=1, help="best of N (default 1)")
    ap.add_argument("--montage", help="write our renders side by side to this PNG")
    ap.add_argument("--no-povray", action="store_true")
    ap.add_argument("--no-mitsuba", action="store_true")
    ap.add_argument("--mitsuba-timeout", type=float, default=300.0, help="seconds per process")
    ap.add_argument("--json", help="write all measurements to this JSON file")
    ap.add_argument(
        "--embree",
        action="store_true",
        help="also replay our rays through Embree alone (the ceiling of the 5x target)",
    )
    ap.add_argument("--sizes", action="store_true", help="preprocessing time vs primitive count")
    ap.add_argument("--counts", default="1000,10000,100000,1000000", help="for --sizes")
    a = ap.parse_args()
    if a.repeat < 1:
        ap.error("--repeat must be >= 1")
    sizes(a) if a.sizes else bench(a)


if __name__ == "__main__":
    main()
