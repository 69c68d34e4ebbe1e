"""Embree alone on recorded rays: the baseline the profile (and benchmarks/) measure the
renderer against.

``render(..., record=rays_per_row)`` records every ray a render traces, ``(n, 8)``
float32 rows of origin, direction, tfar and kind (0 camera ray traced in a packet,
1 reflection, 2 refraction, 3 shadow, each traced alone, 4 camera ray traced alone:
adaptive sampling's splits, 5 and 6 shadow ray traced in a packet, 7 and 8 reflection
and 9 and 10 refraction ray traced in a packet, each pair alternating from packet to
packet).  :func:`replay_embree` traces them again with the same Embree queries the
renderer makes (the same coherent 16-ray packets, the rest one by one), on the same
number of threads (numba's), with no ray generation and no shading;
:func:`best_replay_seconds` times it.
"""

from __future__ import annotations

import time

import numba
import numpy as np
from numba import njit, prange

from ..accel.embree import INVALID_GEOMETRY_ID as INVALID_ID
from ..accel.embree import (
    PACKET,
    W_GEOM,
    W_TFAR,
    intersect,
    intersect16,
    occluded,
    occluded16,
    packet_buffer,
    ray_buffer,
    set_lane,
)


@njit(cache=True, parallel=True, error_model="numpy")
def replay_embree(scene, rec, counts, n_threads):
    """Trace recorded rays with Embree alone (no shading): runs of up to 16 consecutive
    packet camera rays (kind 0) as one coherent ``rtcIntersect16``, as the renderer traced
    them (a band's camera rays are recorded in packet order; a run is cut short only where
    a chunk below begins, at most ``counts.shape[0]`` packets in all), each packet of
    secondary rays (a run of one of kinds 7 to 10) likewise, each packet of shadow rays (a
    run of kind 5 or of kind 6) as one coherent ``rtcOccluded16``, closest hit for the
    other camera and secondary rays, occlusion for shadow rays (kind 3).  counts
    (n_chunks,) int64 receives hits per chunk, so the work cannot be optimised away.

    The chunks are dealt to the ``n_threads`` threads (``numba.get_num_threads()``) in
    turn, thread t tracing chunks t, t + n_threads, ..., as the renderer deals its rows,
    so that neither side loses time to one thread finishing early."""
    n = rec.shape[0]
    chunks = counts.shape[0]
    for t in prange(n_threads):
        f, u = ray_buffer()
        pf, pu, valid, args = packet_buffer(True)
        for c in range(t, chunks, n_threads):
            hits = 0
            i, end = c * n // chunks, (c + 1) * n // chunks
            while i < end:
                kind = rec[i, 7]
                if kind == 0 or kind >= 7:
                    m = 0
                    while m < PACKET and i + m < end and rec[i + m, 7] == kind:
                        k = i + m
                        set_lane(pf, pu, m, rec[k, 0], rec[k, 1], rec[k, 2], rec[k, 3],
                                 rec[k, 4], rec[k, 5], 0.0, np.inf)  # fmt: skip
                        m += 1
                    intersect16(scene, pf, pu, valid, args, m)
                    for lane in range(m):
                        if pu[16 * W_GEOM + lane] != INVALID_ID:
                            hits += 1
                    i += m
                    continue
                if kind == 5 or kind == 6:
                    m = 0
                    while m < PACKET and i + m < end and rec[i + m, 7] == kind:
                        k = i + m
                        set_lane(pf, pu, m, rec[k, 0], rec[k, 1], rec[k, 2], rec[k, 3],
                                 rec[k, 4], rec[k, 5], 0.0, rec[k, 6])  # fmt: skip
                        m += 1
                    occluded16(scene, pf, pu, valid, args, m)
                    for lane in range(m):
                        if pf[16 * W_TFAR + lane] < 0.0:
                            hits += 1
                    i += m
                    continue
                ox, oy, oz = rec[i, 0], rec[i, 1], rec[i, 2]
                dx, dy, dz = rec[i, 3], rec[i, 4], rec[i, 5]
                if kind == 3:
                    if occluded(scene, f, u, ox, oy, oz, dx, dy, dz, 0.0, rec[i, 6]):
                        hits += 1
                elif intersect(scene, f, u, ox, oy, oz, dx, dy, dz, 0.0, np.inf) != INVALID_ID:
                    hits += 1
                i += 1
            counts[c] = hits


def best_replay_seconds(handle, rec: np.ndarray, repeat: int, chunks: int = 64) -> float:
    """Best of ``repeat`` (at least 1) wall times of :func:`replay_embree` over the
    recorded rays ``rec`` on the Embree scene ``handle``, with all numba threads; the
    kernel is compiled (or loaded from numba's cache) first, untimed."""
    counts = np.zeros(chunks, np.int64)
    replay_embree(handle, rec[:1], counts, numba.get_num_threads())  # compile / cache load
    best = float("inf")
    for _ in range(max(1, repeat)):
        t = time.perf_counter()
        replay_embree(handle, rec, counts, numba.get_num_threads())
        best = min(best, time.perf_counter() - t)
    return best
