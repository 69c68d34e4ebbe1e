"""How to call Embree: the query shapes of issue 11, each a same-run A/B on the same rays.

    python benchmarks/packets.py [--size 1024] [--subdiv 6] [--spp 1 4 16] [--repeat 5]
                                 [--scene scenes/whitted.toml]

A ``trimesh`` icosphere (subdivision 6 = 81,920 triangles) seen by a 45 degree pinhole
(the scene of ``vs_mitsuba.py throughput``), ``size x size`` pixels, ``spp`` jittered
samples per pixel.  The camera rays are generated once, in numpy, untimed, in one of two
orders: ``pixel`` (the spp samples of a pixel consecutive, pixels in scanline order: what
the renderer traces) and ``tile`` (at 1 spp, 4x4-pixel tiles, so one 16-ray packet is a
square of pixels).  Each query shape then traces the same array on all numba threads
(chunks of 4096 rays dealt to the threads), and the best of ``repeat`` wall times is
reported as M rays/s:

* ``single``: ``rtcIntersect1`` per ray (the renderer before packets);
* ``packet16``: ``rtcIntersect16`` on 16 consecutive rays, no flag;
* ``packet16+coherent``: the same with ``RTC_RAY_QUERY_FLAG_COHERENT`` (1 << 16);
* both packet shapes again on a scene built without ``RTC_SCENE_FLAG_ROBUST``;
* shadow rays: from every camera hit to a point light at (3, 4, 5), ``rtcOccluded1``
  against ``rtcOccluded16`` (+coherent) on the same 16-ray groups.

With ``--scene``, the scene's geometry and camera instead of the icosphere, and its first
point light (if any) for the shadow rays: how much packets buy on a small scene.

Every variant's hit count is checked against the single-ray count (robust scene), so a
query shape that loses rays cannot look fast.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numba
import numpy as np
from numba import njit, prange

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from raytrace.accel.embree import (  # noqa: E402
    INVALID_GEOMETRY_ID,
    PACKET,
    W_GEOM,
    W_TFAR,
    EmbreeScene,
    intersect,
    intersect16,
    occluded,
    occluded16,
    packet_buffer,
    ray_buffer,
    set_lane,
)
from raytrace.camera import camera_ray  # noqa: E402

CHUNK = 4096


@njit(parallel=True, error_model="numpy")
def _single(scene, rays, coherent, hits):
    """rtcIntersect1 per ray (``coherent`` unused: one signature for all shapes)."""
    n = rays.shape[0]
    nc = (n + CHUNK - 1) // CHUNK
    for c in prange(nc):
        f, u = ray_buffer()
        h = 0
        for i in range(c * CHUNK, min(n, (c + 1) * CHUNK)):
            g = intersect(scene, f, u, rays[i, 0], rays[i, 1], rays[i, 2], rays[i, 3],
                          rays[i, 4], rays[i, 5], 0.0, np.inf)  # fmt: skip
            if g != INVALID_GEOMETRY_ID:
                h += 1
        hits[c] = h


@njit(parallel=True, error_model="numpy")
def _packets(scene, rays, coherent, hits):
    n = rays.shape[0]
    nc = (n + CHUNK - 1) // CHUNK
    for c in prange(nc):
        f, u, valid, args = packet_buffer(coherent)
        h = 0
        end = min(n, (c + 1) * CHUNK)
        for i0 in range(c * CHUNK, end, PACKET):
            m = min(PACKET, end - i0)
            for lane in range(m):
                i = i0 + lane
                set_lane(f, u, lane, rays[i, 0], rays[i, 1], rays[i, 2], rays[i, 3], rays[i, 4],
                         rays[i, 5], 0.0, np.inf)  # fmt: skip
            intersect16(scene, f, u, valid, args, m)
            for lane in range(m):
                if u[16 * W_GEOM + lane] != INVALID_GEOMETRY_ID:
                    h += 1
        hits[c] = h


@njit(parallel=True, error_model="numpy")
def _shadow_single(scene, rays, coherent, hits):
    n = rays.shape[0]
    nc = (n + CHUNK - 1) // CHUNK
    for c in prange(nc):
        f, u = ray_buffer()
        h = 0
        for i in range(c * CHUNK, min(n, (c + 1) * CHUNK)):
            if rays[i, 6] > 0.0 and occluded(scene, f, u, rays[i, 0], rays[i, 1], rays[i, 2],
                                             rays[i, 3], rays[i, 4], rays[i, 5], 0.0,
                                             rays[i, 6]):  # fmt: skip
                h += 1
        hits[c] = h


@njit(parallel=True, error_model="numpy")
def _shadow_packets(scene, rays, coherent, hits):
    n = rays.shape[0]
    nc = (n + CHUNK - 1) // CHUNK
    for c in prange(nc):
        f, u, valid, args = packet_buffer(coherent)
        h = 0
        end = min(n, (c + 1) * CHUNK)
        for i0 in range(c * CHUNK, end, PACKET):
            m = min(PACKET, end - i0)
            for lane in range(m):
                i = i0 + lane
                # a ray with tfar <= tnear is a no-op lane (Embree skips empty segments)
                set_lane(f, u, lane, rays[i, 0], rays[i, 1], rays[i, 2], rays[i, 3], rays[i, 4],
                         rays[i, 5], 0.0, max(rays[i, 6], 0.0))  # fmt: skip
            occluded16(scene, f, u, valid, args, m)
            for lane in range(m):
                if rays[i0 + lane, 6] > 0.0 and f[16 * W_TFAR + lane] < 0.0:
                    h += 1
        hits[c] = h


def camera_rays(size: int, spp: int, order: str, seed: int = 0) -> np.ndarray:
    """(size^2 spp, 6) float64 pinhole rays from (0, 0, 2.6) looking down -z, 45 degree
    field of view, jittered samples; ``order`` "pixel" or "tile" (1 spp only)."""
    rng = np.random.default_rng(seed)
    j, i = np.mgrid[0:size, 0:size]
    if order == "tile":
        # pixel (i, j) -> tile (j // 4, i // 4), lane (j % 4) * 4 + i % 4
        key = ((j // 4) * (size // 4) + i // 4) * 16 + (j % 4) * 4 + (i % 4)
        idx = np.argsort(key.ravel(), kind="stable")
        i, j = i.ravel()[idx], j.ravel()[idx]
    i = np.repeat(i.ravel(), spp).astype(np.float64)
    j = np.repeat(j.ravel(), spp).astype(np.float64)
    x = (i + rng.random(i.size)) / size * 2 - 1
    y = 1 - (j + rng.random(j.size)) / size * 2
    t = np.tan(np.radians(45) / 2)
    d = np.stack([x * t, y * t, -np.ones_like(x)], 1)
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    o = np.broadcast_to([0.0, 0.0, 2.6], d.shape)
    return np.ascontiguousarray(np.hstack([o, d]))


@njit(error_model="numpy")
def _scene_camera_rays(cam, size, spp, jit, out):
    k = 0
    for j in range(size):
        for i in range(size):
            for _s in range(spp):
                r = camera_ray(cam, i, j, jit[k, 0], jit[k, 1], size, size)
                for c in range(6):
                    out[k, c] = r[c]
                k += 1


def scene_camera_rays(cam: np.ndarray, size: int, spp: int, order: str) -> np.ndarray:
    """:func:`camera_rays` through a scene's packed camera (square image)."""
    out = np.empty((size * size * spp, 6))
    jit = np.random.default_rng(0).random((len(out), 2))
    _scene_camera_rays(cam, size, spp, jit, out)
    if order == "tile":
        j, i = np.mgrid[0:size, 0:size]
        key = ((j // 4) * (size // 4) + i // 4) * 16 + (j % 4) * 4 + (i % 4)
        out = out[np.argsort(key.ravel(), kind="stable")]
    return np.ascontiguousarray(out)


def shadow_rays(scene: EmbreeScene, cam: np.ndarray, light=(3.0, 4.0, 5.0)) -> np.ndarray:
    """(n, 7): from each camera hit (offset along -d) towards a point light (default at
    (3, 4, 5)), tfar the distance; misses get tfar -1 (a lane that traces nothing)."""
    t = np.full(len(cam), -1.0)
    _hit_t(scene.handle, cam, t)
    p = cam[:, :3] + (t[:, None] - 1e-4) * cam[:, 3:]
    d = np.asarray(light, float) - p
    dist = np.linalg.norm(d, axis=1)
    out = np.hstack([p, d / dist[:, None], np.where(t > 0, dist, -1.0)[:, None]])
    return np.ascontiguousarray(out)


@njit(parallel=True, error_model="numpy")
def _hit_t(scene, rays, t):
    n = rays.shape[0]
    nc = (n + CHUNK - 1) // CHUNK
    for c in prange(nc):
        f, u = ray_buffer()
        for i in range(c * CHUNK, min(n, (c + 1) * CHUNK)):
            if intersect(scene, f, u, rays[i, 0], rays[i, 1], rays[i, 2], rays[i, 3],
                         rays[i, 4], rays[i, 5], 0.0, np.inf) != INVALID_GEOMETRY_ID:  # fmt: skip
                t[i] = f[8]


def best(fn, handle, rays, coherent, repeat) -> tuple[float, int]:
    hits = np.zeros((len(rays) + CHUNK - 1) // CHUNK, np.int64)
    fn(handle, rays[:PACKET], coherent, hits[:1])  # compile
    b = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn(handle, rays, coherent, hits)
        b = min(b, time.perf_counter() - t0)
    return b, int(hits.sum())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--subdiv", type=int, default=6)
    ap.add_argument("--spp", type=int, nargs="*", default=[1, 4, 16])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--scene", default=None, help="a scene file instead of the icosphere")
    a = ap.parse_args()
    scenes, light, cam = {}, (3.0, 4.0, 5.0), None
    if a.scene:
        from raytrace.camera import pack
        from raytrace.renderer import Prepared
        from raytrace.scene import load_scene

        sc = load_scene(Path(a.scene))
        for robust in (True, False):
            scenes[(robust, "keep")] = p = Prepared(sc, robust=robust)
            scenes[robust] = p.embree
        pts = [x.position for x in sc.lights if getattr(x, "position", None) is not None]
        light = tuple(pts[0]) if pts else light
        cam = pack(sc.camera)
        what = f"{a.scene}: {len(sc.objects)} objects"
    else:
        import trimesh

        mesh = trimesh.creation.icosphere(subdivisions=a.subdiv)
        for robust in (True, False):
            s = EmbreeScene(robust=robust)
            s.add_triangles(np.asarray(mesh.vertices), np.asarray(mesh.faces))
            s.commit()
            scenes[robust] = s
        what = f"icosphere({a.subdiv}): {len(mesh.faces):,} triangles"
    print(f"{what}, {a.size}x{a.size}, {numba.get_num_threads()} threads, best of {a.repeat}")
    with tempfile.TemporaryDirectory():
        for spp in a.spp:
            orders = ["pixel"] + (["tile"] if spp == 1 and a.size % 4 == 0 else [])
            for order in orders:
                rays = (
                    camera_rays(a.size, spp, order)
                    if cam is None
                    else scene_camera_rays(cam, a.size, spp, order)
                )
                n = len(rays)
                base_t, base_h = best(_single, scenes[True].handle, rays, False, a.repeat)
                print(f"{spp:3d} spp, {order} order, {n:,} rays "
                      f"(single, robust: {n / base_t / 1e6:.1f} M rays/s = 1.00)")  # fmt: skip
                for name, fn, robust, coh in [
                    ("packet16", _packets, True, False),
                    ("packet16+coherent", _packets, True, True),
                    ("packet16, not robust", _packets, False, False),
                    ("packet16+coherent, not robust", _packets, False, True),
                ]:
                    t, h = best(fn, scenes[robust].handle, rays, coh, a.repeat)
                    note = "" if h == base_h else f"  (hits {h} vs {base_h})"
                    print(f"    {name:32s} {n / t / 1e6:6.1f} M rays/s  "
                          f"{base_t / t:5.2f}x{note}")  # fmt: skip
                if order == "pixel":
                    sh = shadow_rays(scenes[True], rays, light)
                    st, shits = best(_shadow_single, scenes[True].handle, sh, False, a.repeat)
                    print(f"    shadow rays, rtcOccluded1      {n / st / 1e6:6.1f} M rays/s  "
                          f"1.00x")  # fmt: skip
                    for name, coh in [("rtcOccluded16", False), ("rtcOccluded16+coherent", True)]:
                        t, h = best(_shadow_packets, scenes[True].handle, sh, coh, a.repeat)
                        note = "" if h == shits else f"  (blocked {h} vs {shits})"
                        print(f"    shadow rays, {name:18s}{n / t / 1e6:6.1f} M rays/s  "
                              f"{st / t:5.2f}x{note}")  # fmt: skip


if __name__ == "__main__":
    main()
