"""Rendering a scene: geometry -> Embree -> Whitted kernels -> film arrays.

The public entry point :func:`render` validates and orchestrates (and hands
``engine="raster"`` to the scan converter); all per-ray work is in the jitted kernels of
:mod:`raytrace.integrators.whitted`.
"""

from __future__ import annotations

import threading
import time

import numba
import numpy as np

from . import camera as cam_mod
from . import config, jitcache
from . import geometry as geo_mod
from .errors import UserError, warn
from .film import N_CHANNELS, RenderResult, check_memory, film_aovs, film_bytes
from .integrators import whitted as W
from .scene import Scene, as_scene
from .scene.settings import with_settings
from .shading.layout import pack_lights, pack_materials, pack_objects
from .threads import run_threads

#: A tile (``render(rows=...)``) starts and ends at multiples of this many rows: the
#: tallest band of rows a kernel renders as one unit (adaptive sampling's; a camera
#: packet is at most 4 rows, which divides it), so a tile's bands are a whole render's.
TILE_ALIGN = W.ADAPTIVE_BAND

#: The engines :func:`render` offers.
ENGINES = ("raytrace", "raster")


class RenderImage(np.ndarray):
    """(H, W, 3) float32 image that carries its AOVs and the full :class:`RenderResult`."""

    aovs: dict
    result: RenderResult

    @classmethod
    def of(cls, result: RenderResult) -> RenderImage:
        img = np.asarray(result.image).view(cls)
        img.aovs, img.result = result.aovs, result
        return img

    def __array_finalize__(self, obj):
        self.aovs = getattr(obj, "aovs", {})
        self.result = getattr(obj, "result", None)


class Prepared:
    """A scene turned into kernel inputs (Embree scene built, arrays packed).
    ``robust`` False builds the Embree scene without RTC_SCENE_FLAG_ROBUST (benchmarks
    measure what watertight traversal costs; renders always use it)."""

    def __init__(self, scene: Scene, robust: bool = True):
        t_numba = jitcache.numba_setup()  # reported apart: process start-up, not geometry
        t0 = time.perf_counter()
        self.scene = scene
        self.geometry = geo_mod.build(scene)
        t1 = time.perf_counter()
        from .accel.embree import EmbreeScene  # loads the Embree library

        g = self.geometry
        self.embree = EmbreeScene(robust=robust)
        for i in range(len(scene.objects)):
            if g.kind[i] == geo_mod.KIND_SPHERE:
                rows = g.spheres[g.face0[i] : g.face0[i] + g.nprims[i]]
                gid = self.embree.add_spheres(rows[:, :3], np.abs(rows[:, 3]))
            elif g.kind[i] == geo_mod.KIND_CONE:
                rows = g.spheres[g.face0[i] : g.face0[i] + g.nprims[i]]
                gid = self.embree.add_cones(rows[:, 0:3], rows[:, 3:6], rows[:, 6], rows[:, 7])
            else:
                mesh = g.meshes[i]
                gid = self.embree.add_triangles(mesh.vertices, mesh.faces)
            assert gid == i
        self.embree.commit()
        t2 = time.perf_counter()
        self.mats, mat_index, self.texels = pack_materials(scene.materials)
        self.omat, self.oflags = pack_objects(
            scene.objects, mat_index, g.kind == geo_mod.KIND_SPHERE
        )
        _warn_textures_without_uvs(scene, g)
        self.has_cull = bool(any(o.cull_backfaces for o in scene.objects))
        self.has_gouraud = bool(any(o.shading == "gouraud" for o in scene.objects))
        self.lights = pack_lights(scene.lights)
        extent = g.extent()
        #: the ray-offset unit of the kernels (:func:`raytrace.config.offset_unit`)
        self.unit = config.offset_unit(extent)
        if len(g.faces) and 0.0 < extent < config.MIN_TRIANGLE_SCENE:
            warn(scene.path, None,
                 f"the scene is {extent:.3g} units across: below {config.MIN_TRIANGLE_SCENE:g} "
                 "Embree's float32 triangle test underflows and loses hits; scale the scene "
                 "up (a point light's intensity by the square of the scale)")  # fmt: skip
        self.timings = {"numba": t_numba, "geometry": t1 - t0, "accel": t2 - t1}

    def serves(self, scene: Scene) -> bool:
        """Whether this preparation renders ``scene``: the same objects where they are (an
        animation's frames with only the camera moving share one)."""
        return _same_geometry(self.scene, scene)

    def geo_args(self):
        """The kernel's scene arrays besides materials and lights (the ``geo`` tuple of
        :func:`raytrace.integrators.whitted._render_rows`): geometry, object-to-material rows
        and flags, and last the texels of the image textures (``pack_materials``)."""
        g = self.geometry
        kind = g.kind if len(g.kind) else np.zeros(1, np.int32)
        return (
            kind,
            g.face0 if len(g.face0) else np.zeros(1, np.int64),
            g.uvmode if len(g.uvmode) else np.zeros(1, np.int32),
            self.omat,
            self.oflags,
            g.vertices,
            g.normals,
            g.uvs,
            g.faces,
            g.face_normals,
            g.spheres if len(g.spheres) else np.zeros((1, 13)),
            self.texels,
        )


def _same_geometry(a: Scene, b: Scene) -> bool:
    """Whether scenes ``a`` and ``b`` have the same objects where they are (the same list,
    or objects of the same types, transforms and keys: a ``Prepared`` of one renders the
    other)."""
    if a.objects is b.objects:
        return True
    if len(a.objects) != len(b.objects):
        return False
    for x, y in zip(a.objects, b.objects, strict=True):
        if x.type != y.type or not np.array_equal(x.transform, y.transform):
            return False
        if x.params.keys() != y.params.keys():
            return False
        for k, v in x.params.items():
            w = y.params[k]
            if v is not w and not (
                np.array_equal(v, w) if isinstance(v, np.ndarray) else _equal(v, w)
            ):
                return False
    return True


def _equal(v, w) -> bool:
    try:
        return bool(v == w)
    except (ValueError, TypeError):  # containers of arrays: compare what can be compared
        return False


def trace_in_threads(trace, handle: int, bands: np.ndarray, width: int, height: int, args: tuple,
                     chunk: int, on_bands=None, n_threads: int | None = None,
                     deal: bool = True, halt: np.ndarray | None = None) -> None:  # fmt: skip
    """Trace ``bands`` ((n,) int64) with ``trace`` (:func:`W.trace_bands` or
    :func:`W.trace_adaptive_bands`, kernels that run without the GIL) on ``n_threads``
    (default ``numba.get_num_threads()``) threads started here, while this thread waits.

    Thread t takes bands t, t + n_threads, ... (dealt in turn, so every thread gets a
    like share of a costly image region: contiguous blocks were 11 % slower on
    whitted.toml, ``benchmarks/kernel_ab.py dealing``), in kernel calls of ``chunk``
    bands, and no thread waits for another until the end.  numba's ``prange`` did this
    before, with every chunk of rows a barrier and its parallel lowering 1.5 - 4 s of
    each kernel variant's cold compile (docs/benchmarks.md, "Cold compile").  The bands
    are independent (each writes only its own film and counter rows), so the film is the
    same for every thread count.

    This thread only waits, so that an interrupt (SIGINT, SIGTERM: Python runs a signal
    handler in the main thread, between bytecodes) is seen at once, not when a kernel call
    returns: one sample's ray tree can hold 2^max_depth rays.  ``halt`` ((1,) int64, the
    kernels' last argument) is then set to 1, and the kernels return at their next packet
    (or ray, in the adaptive sampler's depth-first walk).

    ``on_bands(done)``, if given, is called in this thread with the number of bands done
    so far while it waits and at the end.  An error in any thread (or an interrupt here)
    stops the others (their current call at once where ``halt`` is given, else after it);
    it is raised here once all have stopped.  ``deal`` False gives each thread a
    contiguous block of the bands instead (for ``benchmarks/kernel_ab.py dealing``)."""
    nt = max(1, min(len(bands), n_threads or numba.get_num_threads()))
    # contiguous copies: a strided view is another array type to numba, a second
    # compilation of the kernel in a cold process (1 s) and a second cache load in a warm one
    parts = [bands[t::nt] for t in range(nt)] if deal else np.array_split(bands, nt)
    shares = [np.ascontiguousarray(b) for b in parts]
    done = [0]
    lock = threading.Lock()

    def job(share):
        def run(stop):
            for c0 in range(0, len(share), chunk):
                if stop.is_set():
                    return
                part = share[c0 : c0 + chunk]
                trace(handle, part, width, height, args)
                with lock:
                    done[0] += len(part)

        return run

    poll = (lambda: on_bands(done[0])) if on_bands is not None else None
    run_threads([job(sh) for sh in shares], halt=halt, poll=poll)
    if on_bands is not None:
        on_bands(done[0])


#: Rays one camera ray's tree may hold (the worst case, every hit on the same material)
#: before a render warns that it may not finish.
TREE_WARN_RAYS = 1e6
_WARNED: set = set()


def tree_rays_bound(mirror: float, transmission: float, max_depth: int,
                    cutoff: float | None) -> float:  # fmt: skip
    """The most rays one camera ray's tree holds when every hit is on a material that
    sends a mirror ray of weight ``mirror`` and a refracted ray of weight ``transmission``
    (no Fresnel split; largest channels), up to ``max_depth`` bounces, a branch pruned
    once its weight is below ``cutoff`` (None: never).  A node at depth d reached by a
    mirror bounces and d - a refractions weighs mirror^a transmission^(d - a); there are
    C(d, a) of them."""
    import math

    total = 0.0
    for d in range(max_depth + 1):
        for a in range(d + 1):
            b = d - a
            if (a and mirror <= 0.0) or (b and transmission <= 0.0):
                continue
            if cutoff is None or d == 0:
                total += math.comb(d, a)
                continue
            lw = (a * math.log(mirror) if a else 0.0) + (b * math.log(transmission) if b else 0.0)
            if lw >= math.log(cutoff):
                total += math.comb(d, a)
    return total


_TEXTURE_WARNED: set = set()  #: (scene file, object) pairs warned of, once a process


def _warn_textures_without_uvs(scene: Scene, g) -> None:
    """A warning for each mesh object whose material has a texture but whose mesh has no
    texture coordinates (an OBJ whose faces do not all give ``vt``, a glTF without
    ``TEXCOORD_0``): each triangle then maps the texture by its barycentrics, Mitsuba's
    convention, which is rarely what the file meant (sweep 17: no word was said)."""
    for i, obj in enumerate(scene.objects):
        m = scene.materials.get(obj.material)
        if m is None or m.texture is None or g.kind[i] != geo_mod.KIND_MESH:
            continue
        if g.uvmode[i] != geo_mod.UV_BARYCENTRIC or (str(scene.path), i) in _TEXTURE_WARNED:
            continue
        _TEXTURE_WARNED.add((str(scene.path), i))
        warn(scene.path, f"objects[{obj.index}]",
             f'material "{obj.material}" has a texture, but the mesh has no texture '
             "coordinates: each triangle maps it by its barycentrics (Mitsuba's "
             "convention)")  # fmt: skip


def warn_exploding_trees(scene: Scene, max_depth: int, tree_cutoff: bool) -> None:
    """One warning line per material whose mirror and refracted rays, both spawned at full
    weight at every hit (no Fresnel split), would let one camera ray's tree grow past
    TREE_WARN_RAYS: a legal scene that may not finish (2^max_depth rays at weights of 1).
    A render can still be interrupted (:func:`trace_in_threads`)."""
    for name, m in scene.materials.items():
        kr, kt = max(m.mirror), max(m.transmission)
        if kr <= 0.0 or kt <= 0.0 or (m.fresnel and tree_cutoff):
            continue  # one child a hit, or a Fresnel split: the weights of a level add to <= 1
        n = tree_rays_bound(kr, kt, max_depth, config.WEIGHT_CUTOFF if tree_cutoff else None)
        key = (str(scene.path), name, max_depth, tree_cutoff)
        if n > TREE_WARN_RAYS and key not in _WARNED:
            _WARNED.add(key)
            warn(scene.path, f"materials.{name}",
                 f"mirror {kr:g} and transmission {kt:g}{'' if m.fresnel else ' without fresnel'}"
                 f" send two rays from every hit that the tree's cutoff does not prune: up to "
                 f"{n:.2g} rays a camera ray at max_depth {max_depth}, so the render may not "
                 "finish (lower max_depth or the weights, or set fresnel = true)")  # fmt: skip


def _trace_bytes(h: int, w: int, rs, record, profile: bool) -> int:
    """Bytes a trace allocates: the film, per-row counters, per-thread buffers and, when
    asked, the ray record and the per-depth counters (geometry not counted).  Per thread
    (``whitted._wave``): a band's samples, 13 words each (radiance 3, aov 8, counts 2);
    the ray tree's levels, max_depth + 1 of 2 QCAP rays of 12 words, and their hits; and
    the shadow-ray queue (MAX_DEFER_LIGHTS QCAP entries of 11 words)."""
    n = film_bytes(h, w) + h * W.N_COUNTERS * 8
    band = w * rs.spp * int(W.packet_tile(rs.spp)[1]) * 13 * 8
    levels = ((rs.max_depth + 1) * 12 + 5) * 2 * W.QCAP * 8
    n += numba.get_num_threads() * (band + levels + W.MAX_DEFER_LIGHTS * W.QCAP * 11 * 8)
    if record is not None:
        n += int(np.sum(record)) * 8 * 4
    if profile:
        n += h * (rs.max_depth + 2) * W.N_COUNTERS * 8
    return n


def render(
    scene,
    width: int | None = None,
    height: int | None = None,
    spp: int | None = None,
    max_depth: int | None = None,
    progress=None,
    prepared: Prepared | None = None,
    record: np.ndarray | None = None,
    profile: bool = False,
    engine: str = "raytrace",
    visibility: str = "zbuffer",
    tree_cutoff: bool = True,
    adaptive=None,
    rows: tuple[int, int] | None = None,
) -> RenderResult:
    """Render a scene (a :class:`Scene` or a path to a TOML file).

    Overrides replace the scene's ``[render]`` values.  ``progress(done_rows, total_rows)``
    is called between kernel chunks.  ``record``: (H,) int64 rays per row from an
    earlier identical render; every ray traced is then stored in ``result.rays_traced``
    ((n, 8) float32: origin, direction, tfar, kind), for benchmarks.  ``profile``: also
    count rays by tree depth into ``result.depth_counts`` ((max_depth + 2, K_EYE_HIT)
    int64, columns camera, shadow, reflection, refraction, pruned).  ``engine``:
    ``"raytrace"`` (Whitted) or ``"raster"`` (the scan-conversion preview of
    :func:`raytrace.integrators.raster.render_raster`, with ``visibility`` ``"zbuffer"``
    or ``"painter"``; spp, max_depth, record and profile do not apply).  ``tree_cutoff``
    False: no adaptive tree cutoff, every reflection and refraction ray is spawned whatever
    its weight (the SPD protocol, :mod:`raytrace.spd`).  ``adaptive``: an
    :class:`raytrace.scene.model.Adaptive` (Whitted's adaptive anti-aliasing instead of
    spp stratified samples), False (off), or None (the scene's ``[render] adaptive``).
    ``rows``: ``(r0, r1)``, only rows ``r0 .. r1 - 1`` (a tile; r0 and r1 multiples of
    :data:`TILE_ALIGN` or r1 the height): the film is full size but
    its other rows stay 0 and are never touched, so only the tile's rows take memory
    (numpy's zeros are mapped on first write); the pixels are bit-identical to a whole
    render's (the kernels render the same bands of rows, sampling depends on the pixel).
    Returns a
    :class:`RenderResult`; ``result.image`` is the (H, W, 3) float32 linear image.
    """
    if engine not in ENGINES:
        raise UserError(f"--engine: expected one of {', '.join(ENGINES)}, got {engine!r}")
    if visibility not in ("zbuffer", "painter"):  # a mistake even where it does not apply
        raise UserError(f"--visibility: expected zbuffer or painter, got {visibility!r}")
    if engine == "raster":
        from .integrators.raster import render_raster

        return render_raster(
            scene, width=width, height=height, visibility=visibility, progress=progress
        )
    t_start = time.perf_counter()
    scene = as_scene(scene)
    scene = with_settings(
        scene, width=width, height=height, spp=spp, max_depth=max_depth, adaptive=adaptive
    )
    rs = scene.render
    H, Wd = rs.height, rs.width
    r0, r1 = (0, H) if rows is None else (int(rows[0]), int(rows[1]))
    if rows is not None and not (0 <= r0 < r1 <= H and r0 % TILE_ALIGN == 0
                                 and (r1 % TILE_ALIGN == 0 or r1 == H)):  # fmt: skip
        raise ValueError(f"rows {rows}: expected 0 <= r0 < r1 <= {H} at multiples of {TILE_ALIGN}")
    check_memory(_trace_bytes(r1 - r0, Wd, rs, record, profile), f"{scene.path}: {Wd}x{H}")
    if prepared is not None and not prepared.serves(scene):
        raise ValueError(
            "render(prepared=...): prepared for another scene or another animation frame "
            "(prepare the scene as render takes it: with_settings(scene) gives frame 0)"
        )
    prep = prepared if prepared is not None else Prepared(scene)
    warn_exploding_trees(scene, rs.max_depth, tree_cutoff)
    nx_s, ny_s = W.sample_grid(rs.spp)
    film = np.zeros((H, Wd, N_CHANNELS), np.float32)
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
    tile = W.packet_tile(rs.spp)
    # the code paths this render needs, compiled in as a constant (see W.trace_bands)
    ad = rs.adaptive
    defer = ad is None and W.defers(prep.lights.shape[0], prep.has_cull)
    variant = W.KernelVariant(
        (W.V_RECORD if record is not None else 0)
        | (W.V_PROFILE if profile else 0)
        | (W.V_CULL if prep.has_cull else 0)
        | (W.V_GOURAUD if prep.has_gouraud else 0)
        | (0 if tree_cutoff else W.V_SPD)
        | (W.V_DEFER if defer else 0)
    )
    halt = np.zeros(1, np.int64)  # the kernels stop where it is set (trace_in_threads)
    if ad is not None:
        args = (ad.threshold, ad.max_level, rs.max_depth, cam, bg, amb, prep.unit, variant,
                prep.geo_args(), prep.mats, prep.lights, film, counts, rec, rec_idx, dcounts,
                halt)  # fmt: skip
        trace, th = W.trace_adaptive_bands, W.ADAPTIVE_BAND
    else:
        args = (nx_s, ny_s, rs.seed, rs.jitter, rs.max_depth, cam, bg, amb, prep.unit, variant,
                prep.geo_args(), prep.mats, prep.lights, film, counts, rec, rec_idx, dcounts,
                tile, halt)  # fmt: skip
        trace, th = W.trace_bands, int(tile[1])
    # Compile, or load from numba's cache, before the clock for tracing starts.
    t_compile = time.perf_counter()
    trace(prep.embree.handle, np.zeros(0, np.int64), Wd, H, args)
    t_trace = time.perf_counter()
    first, n_bands = r0 // th, -(-r1 // th)
    nt = numba.get_num_threads()
    chunk = max(1, config.ROWS_PER_CHUNK // (th * nt))  # bands per kernel call per thread

    def on_bands(done):
        progress(min(r1 - r0, done * th), r1 - r0)

    trace_in_threads(trace, prep.embree.handle, np.arange(first, n_bands, dtype=np.int64), Wd,
                     H, args, chunk, on_bands if progress is not None else None, nt,
                     halt=halt)  # fmt: skip
    t_end = time.perf_counter()
    tot = counts.sum(axis=0)
    counts_d = {
        "camera": int(tot[W.K_CAMERA]),
        "shadow": int(tot[W.K_SHADOW]),
        "reflection": int(tot[W.K_REFLECT]),
        "refraction": int(tot[W.K_REFRACT]),
        "pruned": int(tot[W.K_PRUNED]),
    }
    aovs = film_aovs(film)
    timings = dict(prep.timings)
    timings["compile"] = t_trace - t_compile
    timings["trace"] = t_end - t_trace
    return RenderResult(
        image=film[..., :3],
        aovs=aovs,
        film=film,
        seconds=t_end - t_start,
        counts=counts_d,
        spp=rs.spp,
        scene=scene,
        timings=timings,
        rays_per_row=counts[:, : W.K_PRUNED].sum(axis=1),
        rays_traced=rec if record is not None else None,
        # by depth: rays by kind and pruned branches (eye hits are counted in all)
        depth_counts=dcounts.sum(axis=0)[:, : W.K_EYE_HIT] if profile else None,
        eye_hits=int(tot[W.K_EYE_HIT]),
    )
