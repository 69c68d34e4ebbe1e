"""Measuring one render: wall time per stage, memory, rays by kind and by tree depth, and
the share of render time spent inside Embree (see :func:`profile_scene`).

The renderer's modules (numba, Embree, the kernels) are imported inside
:func:`profile_scene`, so that their import time is the ``import`` stage; importing this
module loads none of them.
"""

from __future__ import annotations

import datetime as _dt
import os
import platform
import resource
import time
import tracemalloc
from pathlib import Path

import numpy as np

from .. import __version__
from .page import summary_text
from .schema import FILES, KINDS, SCHEMA_VERSION, STAGES

#: ``embree.method`` in the document.
EMBREE_METHOD = (
    "every ray of the render recorded, then traced again by Embree alone "
    "(replay_embree: closest hit for camera/reflection/refraction rays, occlusion "
    "for shadow rays, no shading), best of `repeat`; share_of_render = "
    "replay_seconds / render seconds"
)

#: Ray kind codes in a recorded ray's column 7 (``render(..., record=...)``, listed in
#: :mod:`raytrace.profiling.replay`): each kind traced in packets or alone.
RECORD_KINDS = {
    "camera": (0, 4),
    "reflection": (1, 7, 8),
    "refraction": (2, 9, 10),
    "shadow": (3, 5, 6),
}


def peak_rss() -> int:
    """The process's peak resident set size so far, in bytes (``getrusage``)."""
    return int(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss) * 1024  # KiB on Linux


def _cache_counts(dispatcher) -> tuple[int, int]:
    st = dispatcher.stats
    return sum(st.cache_hits.values()), sum(st.cache_misses.values())


def machine() -> dict:
    """The document's ``machine`` object: platform, processor, versions, numba threads."""
    import numba

    try:
        layer = numba.threading_layer()
    except ValueError:  # no parallel kernel has run yet
        layer = "unknown"
    return {
        "platform": platform.platform(),
        "processor": platform.processor() or platform.machine(),
        "cpu_count": os.cpu_count() or 0,
        "python": platform.python_version(),
        "numpy": np.__version__,
        "numba": numba.__version__,
        "numba_threads": int(numba.config.NUMBA_NUM_THREADS),
        "threading_layer": layer,
    }


class Profile:
    """The outcome of :func:`profile_scene`: ``doc`` (the JSON document) and the arrays
    behind it (``result``, the :class:`raytrace.renderer.RenderResult`)."""

    def __init__(self, doc: dict, result):
        self.doc = doc
        self.result = result

    def summary(self) -> str:
        return summary_text(self.doc)


def profile_scene(
    scene_path,
    width: int | None = None,
    height: int | None = None,
    spp: int | None = None,
    max_depth: int | None = None,
    embree: bool = True,
    repeat: int = 3,
    memory: bool = True,
    adaptive=None,
    check=None,
) -> Profile:
    """Profile one render of ``scene_path``; the overrides are those of ``render``
    (``adaptive``: an :class:`raytrace.scene.model.Adaptive`, False for the scene's spp
    samples, None for the scene's own choice).  ``check``, if given, is called with the
    loaded scene before anything renders (the command line's option checks).

    The scene is rendered with the kernels' per-depth counters on
    (``render(..., profile=True)``) for the counts, and once plainly for the time: the
    counting kernel is a compiled variant of its own (``whitted.KernelVariant``), up to
    ~13 % slower (benchmarks/profile_overhead.py), which traces the same rays and makes
    the same image; its compile time is added to the ``compile`` stage.  Stages, memory
    and the rest of the document: docs/profile-schema.md.

    ``embree``: also measure Embree alone.  Every ray the render traced is recorded (a
    third, identical render with ``record=``) and traced again by
    :func:`raytrace.profiling.replay.replay_embree` -- the same closest-hit / occlusion
    queries, same threads, no shading, no ray generation -- best of ``repeat`` runs;
    ``embree.share_of_render = replay seconds / render seconds``, and the rest
    (``shading_share``) is everything else the kernels do.  The replay runs the rays in
    the renderer's order without the shading between them, so caches are warmer than
    inside the renderer, and back-face-culled objects cost the renderer extra intersect
    calls the replay does not make: the share is a lower bound of the real time in
    Embree.  Each kind's rays are also replayed alone.

    ``memory``: the peak of Python-side allocations (tracemalloc: numpy buffers
    allocated from Python, not numba's own allocations inside kernels), measured on a
    second, identical geometry build + render, since tracing slows the timed stages.
    """
    stages = {s: 0.0 for s in STAGES}
    rss = {}
    t0 = time.perf_counter()
    import numba  # noqa: F401

    from ..accel import embree as _embree_mod  # noqa: F401  (loads the Embree library)
    from ..integrators import whitted as W
    from ..renderer import Prepared, render
    from ..scene import load_scene
    from ..scene.settings import with_settings
    from .replay import best_replay_seconds

    t1 = time.perf_counter()
    stages["import"] = t1 - t0
    rss["import"] = peak_rss()
    scene = load_scene(Path(scene_path))
    if check is not None:
        check(scene)
    t2 = time.perf_counter()
    stages["scene_load"] = t2 - t1
    rss["scene_load"] = peak_rss()
    # geometry and Embree do not depend on the render overrides; an animated scene renders
    # at frame 0, so that frame is prepared
    scene = with_settings(scene)
    overrides = dict(width=width, height=height, spp=spp, max_depth=max_depth, adaptive=adaptive)
    # the dispatcher of the kernel this render runs: its cache counters
    kernel = W.kernel(with_settings(scene, adaptive=adaptive).render.adaptive is not None)
    h0, m0 = _cache_counts(kernel)
    prep = Prepared(scene)
    res = render(scene, prepared=prep, profile=True, **overrides)  # the counts
    plain = render(res.scene, prepared=prep)  # the timing: the kernel a render runs
    h1, m1 = _cache_counts(kernel)
    for k_out, k_in in (("geometry", "geometry"), ("accel", "accel"), ("render", "trace")):
        stages[k_out] = float(plain.timings[k_in])
    # numba's one-time set-up (Prepared, before the geometry) belongs with the kernel loads
    stages["compile"] = float(
        res.timings["numba"] + res.timings["compile"] + plain.timings["compile"]
    )
    rss["render"] = peak_rss()
    py_peak = 0
    if memory:
        # A second, identical build + render under tracemalloc: tracing slows Python-heavy
        # stages (imports, cache loads) severalfold, so the timed pass above runs without it.
        tracemalloc.start()
        try:
            render(scene, prepared=Prepared(scene), profile=True, **overrides)
            py_peak = tracemalloc.get_traced_memory()[1]
        finally:
            tracemalloc.stop()
    cache_state = "compiled" if m1 > m0 else "loaded" if h1 > h0 else "in_memory"

    rs = res.scene.render
    c = res.counts
    total = res.rays
    trace_s = max(float(plain.timings["trace"]), 1e-12)
    dc = res.depth_counts
    cols = {
        "camera": W.K_CAMERA,
        "shadow": W.K_SHADOW,
        "reflection": W.K_REFLECT,
        "refraction": W.K_REFRACT,
    }
    by_depth = []
    for d in range(dc.shape[0]):
        row = {
            "depth": d,
            **{k: int(dc[d, j]) for k, j in cols.items()},
            "pruned": int(dc[d, W.K_PRUNED]),
        }
        row["total"] = sum(row[k] for k in KINDS)
        by_depth.append(row)
    while len(by_depth) > 1 and by_depth[-1]["total"] == 0 and by_depth[-1]["pruned"] == 0:
        by_depth.pop()
    rays_px = res.aovs["rays"]
    depth_px = res.aovs["depth"].astype(np.int64)

    emb = {
        "measured": False,
        "method": EMBREE_METHOD,
        "repeat": int(repeat),
        "replay_seconds": None,
        "rays_per_second": None,
        "share_of_render": None,
        "shading_share": None,
        "renderer_over_embree": None,
        "by_kind": {},
    }
    if embree and total > 0:
        rec = render(res.scene, prepared=prep, record=res.rays_per_row).rays_traced
        if len(rec) != total:
            raise RuntimeError(f"recorded {len(rec)} rays, counted {total}")
        t_all = best_replay_seconds(prep.embree.handle, rec, repeat)
        emb.update(
            measured=True,
            replay_seconds=t_all,
            rays_per_second=total / t_all,
            share_of_render=t_all / trace_s,
            shading_share=1.0 - t_all / trace_s,
            renderer_over_embree=(total / trace_s) / (total / t_all),
        )
        for name, code in RECORD_KINDS.items():
            sub = np.ascontiguousarray(rec[np.isin(rec[:, 7], code)])
            if len(sub) == 0:
                continue
            t = best_replay_seconds(prep.embree.handle, sub, repeat)
            emb["by_kind"][name] = {"rays": len(sub), "seconds": t, "rays_per_second": len(sub) / t}
        del rec
        rss["embree_replay"] = peak_rss()
    geo = res.scene.objects
    n_sph = sum(1 for o in geo if o.type == "sphere")
    doc = {
        "schema_version": SCHEMA_VERSION,
        "tool": f"raytrace {__version__}",
        "created": _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds"),
        "scene": {
            "path": str(scene_path),
            "sha256": res.scene.sha256,
            "width": rs.width,
            "height": rs.height,
            "spp": None if rs.adaptive is not None else res.spp,
            "adaptive": None
            if rs.adaptive is None
            else {"threshold": rs.adaptive.threshold, "max_level": rs.adaptive.max_level},
            "camera_rays_per_pixel": c["camera"] / (rs.width * rs.height),
            "max_depth": rs.max_depth,
            "objects": len(geo),
            "triangles": len(prep.geometry.faces),
            "spheres": n_sph,
            "lights": len(res.scene.lights),
        },
        "machine": machine(),
        "stages": stages,
        "total_seconds": 0.0,
        "kernel_cache": {"state": cache_state, "hits": h1 - h0, "misses": m1 - m0},
        "memory": {
            "peak_rss_bytes": peak_rss(),
            "peak_rss_after_stage": rss,
            "python_peak_bytes": int(py_peak),
        },
        "rays": {
            "total": int(total),
            "by_kind": {k: int(c[k]) for k in KINDS},
            "pruned": int(c["pruned"]),
            "by_depth": by_depth,
            "per_pixel": {
                "mean": float(rays_px.mean()),
                "min": float(rays_px.min()),
                "max": float(rays_px.max()),
            },
        },
        "throughput": {
            "rays_per_second": total / trace_s,
            "by_kind": {k: c[k] / trace_s for k in KINDS},
        },
        "embree": emb,
        "aovs": {
            "depth_histogram": [int(x) for x in np.bincount(depth_px.ravel())],
            "max_depth_reached": int(depth_px.max()) if depth_px.size else 0,
        },
        "files": {k: None for k in FILES},
    }
    doc["total_seconds"] = sum(stages.values())
    return Profile(doc, res)
