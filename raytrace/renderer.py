"""Rendering a scene: geometry -> Embree -> Whitted kernels -> film arrays.

The public entry point :func:`render` validates and orchestrates; all per-ray work is in
the jitted kernels of :mod:`raytrace.integrators.whitted`.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numba
import numpy as np

from . import camera as cam_mod
from . import config
from . import geometry as geo_mod
from .errors import UserError
from .integrators import whitted as W
from .scene import Scene, load_scene


@dataclass
class RenderResult:
    """What a render produced.

    image : (H, W, 3) float32 linear radiance.  aovs : name -> (H, W) or (H, W, 3) float32
    (``alpha`` coverage, ``Z`` distance along the primary ray (0 where nothing is hit),
    ``N`` unit shading normal, ``albedo``, ``depth`` deepest bounce, ``rays`` rays traced).
    """

    image: np.ndarray
    aovs: dict
    film: np.ndarray                 #: (H, W, N_CHANNELS) float32, all channels
    seconds: float
    counts: dict                     #: camera, shadow, reflection, refraction, pruned
    spp: int
    scene: Scene
    timings: dict = field(default_factory=dict)
    rays_per_row: np.ndarray | None = None   #: (H,) int64 rays traced per image row
    rays_traced: np.ndarray | None = None    #: (n, 8) float32 when rendered with ``record``
    depth_counts: np.ndarray | None = None   #: (max_depth + 2, N_COUNTERS) int64 with ``profile``

    @property
    def rays(self) -> int:
        c = self.counts
        return c["camera"] + c["shadow"] + c["reflection"] + c["refraction"]

    @property
    def rays_per_second(self) -> float:
        return self.rays / self.timings.get("trace", self.seconds) if self.seconds > 0 else 0.0


class RenderImage(np.ndarray):
    """(H, W, 3) float32 image that carries its AOVs and the full :class:`RenderResult`."""

    aovs: dict
    result: RenderResult

    @classmethod
    def of(cls, result: RenderResult) -> "RenderImage":
        img = np.asarray(result.image).view(cls)
        img.aovs, img.result = result.aovs, result
        return img

    def __array_finalize__(self, obj):
        self.aovs = getattr(obj, "aovs", {})
        self.result = getattr(obj, "result", None)


class Prepared:
    """A scene turned into kernel inputs (Embree scene built, arrays packed)."""

    def __init__(self, scene: Scene):
        t0 = time.perf_counter()
        self.scene = scene
        self.geometry = geo_mod.build(scene)
        t1 = time.perf_counter()
        from .accel.embree import EmbreeScene  # loads the Embree library

        g = self.geometry
        self.embree = EmbreeScene()
        for i, obj in enumerate(scene.objects):
            if g.kind[i] == geo_mod.KIND_SPHERE:
                gid = self.embree.add_spheres(g.spheres[i:i + 1, :3], g.spheres[i:i + 1, 3])
            else:
                mesh = g.meshes[i]
                gid = self.embree.add_triangles(mesh.vertices, mesh.faces)
            assert gid == i
        self.embree.commit()
        t2 = time.perf_counter()
        self.mats, mat_index = W.pack_materials(scene)
        self.omat = np.array([mat_index[o.material] for o in scene.objects] or [0], np.int64)
        flags = []
        for o in scene.objects:
            fl = 0
            if o.shading in ("phong", "gouraud"):
                fl |= W.OF_PHONG
            fl |= W.OF_GOURAUD if o.shading == "gouraud" else 0
            if o.cull_backfaces:
                fl |= W.OF_CULL
            flags.append(fl)
        self.oflags = np.array(flags or [0], np.int64)
        self.has_cull = bool(any(o.cull_backfaces for o in scene.objects))
        self.has_gouraud = bool(any(o.shading == "gouraud" for o in scene.objects))
        self.lights = W.pack_lights(scene)
        self.timings = {"geometry": t1 - t0, "accel": t2 - t1}

    def geo_args(self):
        g = self.geometry
        kind = g.kind if len(g.kind) else np.zeros(1, np.int32)
        return (kind, g.face0 if len(g.face0) else np.zeros(1, np.int64),
                g.uvmode if len(g.uvmode) else np.zeros(1, np.int32), self.omat, self.oflags,
                g.vertices, g.normals, g.uvs, g.faces, g.face_normals,
                g.spheres if len(g.spheres) else np.zeros((1, 13)))


def with_settings(scene: Scene, width: int | None = None, height: int | None = None,
                  spp: int | None = None, max_depth: int | None = None) -> Scene:
    """``scene`` with ``[render]`` values replaced (None keeps the scene's).

    A new aspect ratio keeps the camera's vertical extent (``fov`` or ``view_height``) and
    refits the window in x; an explicit view-plane ``window`` is kept as written.  An
    animated scene is taken at frame 0 (``--frames`` renders the others).  Every renderer
    (tracer, raster preview, Mitsuba reference) prepares scenes through this.
    Raises UserError for a non-positive size or spp, or a max_depth out of range.
    """
    from .animation import has_paths, scene_at

    if has_paths(scene):
        scene = scene_at(scene, 0)
    over = {k: v for k, v in dict(width=width, height=height, spp=spp, max_depth=max_depth).items()
            if v is not None}
    for k, v in over.items():
        if not isinstance(v, int) or isinstance(v, bool) or v < (0 if k == "max_depth" else 1):
            raise UserError(f"--{k.replace('_', '-')}: expected a positive integer, got {v}")
    if over.get("max_depth", 0) > config.MAX_DEPTH_LIMIT:
        raise UserError(f"--max-depth: at most {config.MAX_DEPTH_LIMIT}")
    if not over:
        return scene
    rs = replace(scene.render, **over)
    scene = replace(scene, render=rs)
    cam = scene.camera
    if cam.fov is not None or cam.view_height is not None:
        aspect = rs.width / rs.height
        _, _, ymin, ymax = cam.window
        scene = replace(scene, camera=replace(cam, window=(ymin * aspect, ymax * aspect, ymin, ymax)))
    return scene


def dealt_rows(r0: int, r1: int, n_threads: int | None = None) -> np.ndarray:
    """Rows ``r0 .. r1 - 1`` as one kernel call's (n,) int64 array, ordered so that numba's
    ``prange``, which gives each of ``n_threads`` (default: numba's) threads a contiguous
    block of the array, deals them out in turn: thread t gets rows r0 + t,
    r0 + t + n_threads, ..., so every thread gets a like share of a costly image region
    (benchmarks/kernel_ab.py dealing: contiguous blocks are 11 % slower on whitted.toml)."""
    n = n_threads or numba.get_num_threads()
    rows = np.arange(r0, r1, dtype=np.int64)
    return np.concatenate([rows[t::n] for t in range(n)])


def render(scene, width: int | None = None, height: int | None = None, spp: int | None = None,
           max_depth: int | None = None, progress=None, prepared: Prepared | None = None,
           record: np.ndarray | None = None, profile: bool = False) -> RenderResult:
    """Render a scene (a :class:`Scene` or a path to a TOML file).

    Overrides replace the scene's ``[render]`` values.  ``progress(done_rows, total_rows)``
    is called between kernel chunks.  ``record``: (H,) int64 rays per row from an
    earlier identical render; every ray traced is then stored in ``result.rays_traced``
    ((n, 8) float32: origin, direction, tfar, kind), for benchmarks.  ``profile``: also
    count rays by tree depth into ``result.depth_counts`` ((max_depth + 2, N_COUNTERS)
    int64, columns camera, shadow, reflection, refraction, pruned).  Returns a :class:`RenderResult`;
    ``result.image`` is the (H, W, 3) float32 linear image.
    """
    t_start = time.perf_counter()
    if not isinstance(scene, Scene):
        scene = load_scene(Path(scene))
    scene = with_settings(scene, width=width, height=height, spp=spp, max_depth=max_depth)
    rs = scene.render
    prep = prepared if prepared is not None else Prepared(scene)
    H, Wd = rs.height, rs.width
    nx_s, ny_s = W.sample_grid(rs.spp)
    film = np.zeros((H, Wd, W.N_CHANNELS), np.float32)
    counts = np.zeros((H, W.N_COUNTERS), np.int64)
    cam = cam_mod.pack(scene.camera)
    bg = np.array(rs.background, float)
    amb = np.array(rs.ambient, float)
    if record is not None:
        offsets = np.concatenate([[0], np.cumsum(record)]).astype(np.int64)
        rec = np.zeros((int(offsets[-1]), 8), np.float32)
        rec_idx = offsets[:-1].copy()
    else:
        rec = np.zeros((0, 8), np.float32)
        rec_idx = np.zeros(H, np.int64)
    dcounts = np.zeros((H, rs.max_depth + 2, W.N_COUNTERS) if profile else (0, 0, 0), np.int64)
    # the code paths this render needs, compiled in as a constant (see W._render_rows)
    variant = W.KernelVariant(
        (W.V_RECORD if record is not None else 0) | (W.V_PROFILE if profile else 0)
        | (W.V_CULL if prep.has_cull else 0) | (W.V_GOURAUD if prep.has_gouraud else 0))
    args = (nx_s, ny_s, rs.seed, rs.jitter, rs.max_depth, cam, bg, amb, variant,
            prep.geo_args(), prep.mats, prep.lights, film, counts, rec, rec_idx, dcounts)
    # Compile, or load from numba's cache, before the clock for tracing starts.
    t_compile = time.perf_counter()
    W._render_rows(prep.embree.handle, np.zeros(0, np.int64), Wd, H, *args)
    t_trace = time.perf_counter()
    chunk = config.ROWS_PER_CHUNK
    for r0 in range(0, H, chunk):
        W._render_rows(prep.embree.handle, dealt_rows(r0, min(H, r0 + chunk)), Wd, H, *args)
        if progress is not None:
            progress(min(H, r0 + chunk), H)
    t_end = time.perf_counter()
    tot = counts.sum(axis=0)
    counts_d = {"camera": int(tot[W.K_CAMERA]), "shadow": int(tot[W.K_SHADOW]),
                "reflection": int(tot[W.K_REFLECT]), "refraction": int(tot[W.K_REFRACT]),
                "pruned": int(tot[W.K_PRUNED])}
    aovs = {
        "alpha": film[..., W.F_A],
        "Z": film[..., W.F_Z],
        "N": film[..., W.F_N:W.F_N + 3],
        "albedo": film[..., W.F_ALBEDO:W.F_ALBEDO + 3],
        "depth": film[..., W.F_DEPTH],
        "rays": film[..., W.F_RAYS],
    }
    timings = dict(prep.timings)
    timings["compile"] = t_trace - t_compile
    timings["trace"] = t_end - t_trace
    return RenderResult(image=film[..., :3], aovs=aovs, film=film, seconds=t_end - t_start,
                        counts=counts_d, spp=rs.spp, scene=scene, timings=timings,
                        rays_per_row=counts[:, :W.K_PRUNED].sum(axis=1),
                        rays_traced=rec if record is not None else None,
                        depth_counts=dcounts.sum(axis=0) if profile else None)
