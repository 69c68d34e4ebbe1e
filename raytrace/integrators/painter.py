"""Painter's algorithm: order screen-space polygons back to front, splitting where needed.

The raster engine (:mod:`raytrace.integrators.raster`) paints the triangles
:func:`painter_order` returns in order, without a depth test.  This is the depth-sort
algorithm of Newell, Newell & Sancha (1972), "A solution to the hidden surface problem",
Proc. ACM National Conference (also Foley, van Dam, Feiner & Hughes, *Computer Graphics:
Principles and Practice*, 2nd ed., section 15.5.1): the tests are listed in
:func:`painter_order`'s docstring and in docs/course-notes.md, "Visible surfaces".

The sort runs in one compiled kernel (:func:`_depth_sort`) over flat arrays.  Which
polygons S is tested against comes from a uniform screen grid (each polygon listed in
the cells its bounding rectangle covers, clipped to the image) and the depth order: a
pair is looked at only when the rectangles overlap inside the image and the depths
overlap, and once (in the cell holding the lower-left corner of the two rectangles'
intersection).  A polygon whose scan was interrupted by a swap resumes where it stopped
when it comes back (the pairwise tests depend only on the two polygons; pieces made by
splits since are tested separately), so each pair is decided once however many swaps
happen.  Benchmark: ``benchmarks/painter.py``.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..errors import UserError
from ..threads import run_threads
from .screen import PAINTER_EPS, V_Q, VERTEX_WORDS, edge_vertex

#: painter's log event kinds (rows of ``painter_order(..., log=N)``'s log: kind, a, b, c)
EV_PAINT, EV_PAIR, EV_SWAP, EV_SPLIT = 0, 1, 2, 3
#: EV_PAIR outcome ``c``: the test that let S be painted before S' (1 rectangles disjoint,
#: 2 S behind the plane of S', 3 S' in front of the plane of S, 4 projections disjoint),
#: or 5: none held (S may hide part of S')
PAIR_CONFLICT = 5
EVENT_NAMES = ("paint", "pair", "swap", "split")
TEST_NAMES = {
    1: "rectangles disjoint",
    2: "S behind the plane of S'",
    3: "S' in front of the plane of S",
    4: "projections disjoint",
    5: "none: S may hide S'",
}

# polygon geometry words: q_min, q_max, x0, x1, y0, y1 (bounding rectangle), plane n, d
G_QMIN, G_QMAX, G_X0, G_X1, G_Y0, G_Y1, G_N, G_D = 0, 1, 2, 3, 4, 5, 6, 9
GEO_WORDS = 10
# kernel status
_OK, _FULL, _NO_CONVERGENCE, _HALTED = 0, 1, 2, 3


@njit(cache=True)
def _setup(V, k, geo):
    """Bounding box, depth extent and plane (Newell's normal, oriented towards +q, the
    viewer) of triangle k of V (n, 3, VERTEX_WORDS) into geo[k] (GEO_WORDS)."""
    g = geo[k]
    g[G_QMIN] = min(V[k, 0, 2], V[k, 1, 2], V[k, 2, 2])
    g[G_QMAX] = max(V[k, 0, 2], V[k, 1, 2], V[k, 2, 2])
    g[G_X0] = min(V[k, 0, 0], V[k, 1, 0], V[k, 2, 0])
    g[G_X1] = max(V[k, 0, 0], V[k, 1, 0], V[k, 2, 0])
    g[G_Y0] = min(V[k, 0, 1], V[k, 1, 1], V[k, 2, 1])
    g[G_Y1] = max(V[k, 0, 1], V[k, 1, 1], V[k, 2, 1])
    nx = ny = nz = 0.0
    for a in range(3):
        b = (a + 1) % 3
        nx += (V[k, a, 1] - V[k, b, 1]) * (V[k, a, 2] + V[k, b, 2])
        ny += (V[k, a, 2] - V[k, b, 2]) * (V[k, a, 0] + V[k, b, 0])
        nz += (V[k, a, 0] - V[k, b, 0]) * (V[k, a, 1] + V[k, b, 1])
    if nz < 0.0:
        nx, ny, nz = -nx, -ny, -nz
    ln = np.sqrt(nx * nx + ny * ny + nz * nz)
    if ln > 0.0:
        nx, ny, nz = nx / ln, ny / ln, nz / ln
    g[G_N], g[G_N + 1], g[G_N + 2] = nx, ny, nz
    cx = (V[k, 0, 0] + V[k, 1, 0] + V[k, 2, 0]) / 3.0
    cy = (V[k, 0, 1] + V[k, 1, 1] + V[k, 2, 1]) / 3.0
    cz = (V[k, 0, 2] + V[k, 1, 2] + V[k, 2, 2]) / 3.0
    g[G_D] = nx * cx + ny * cy + nz * cz


@njit(cache=True, forceinline=True)
def _side(geo, p, V, s, a):
    """Signed distance of vertex a of triangle s from the plane of p (> 0: nearer)."""
    return (V[s, a, 0] * geo[p, G_N] + V[s, a, 1] * geo[p, G_N + 1] + V[s, a, 2] * geo[p, G_N + 2]
            - geo[p, G_D])  # fmt: skip


@njit(cache=True)
def _behind(V, geo, s, p, eps):
    """Test 2: triangle s completely behind the plane of p."""
    for a in range(3):
        if _side(geo, p, V, s, a) > eps:
            return False
    return True


@njit(cache=True)
def _in_front(V, geo, p, s, eps):
    """Test 3: triangle p completely in front of the plane of s."""
    for a in range(3):
        if _side(geo, s, V, p, a) < -eps:
            return False
    return True


@njit(cache=True)
def _disjoint_2d(V, s, p, eps):
    """Test 4: do the projections of triangles s and p fail to overlap?  Separating axes
    (the edge normals of both), touching counts as disjoint."""
    for poly in (s, p):
        for a in range(3):
            b = (a + 1) % 3
            ax = -(V[poly, b, 1] - V[poly, a, 1])
            ay = V[poly, b, 0] - V[poly, a, 0]
            amin = bmin = np.inf
            amax = bmax = -np.inf
            for c in range(3):
                u = V[s, c, 0] * ax + V[s, c, 1] * ay
                w = V[p, c, 0] * ax + V[p, c, 1] * ay
                amin, amax = min(amin, u), max(amax, u)
                bmin, bmax = min(bmin, w), max(bmax, w)
            tol = eps * (1.0 + abs(ax) + abs(ay))
            if amax <= bmin + tol or bmax <= amin + tol:
                return True
    return False


@njit(cache=True)
def _pair_test(V, geo, s, p, eps):
    """The notes' tests 1-4 in order for S = s against S' = p (depths overlapping):
    the first that holds (S cannot hide S'), or PAIR_CONFLICT."""
    if (geo[p, G_X1] <= geo[s, G_X0] or geo[p, G_X0] >= geo[s, G_X1]
            or geo[p, G_Y1] <= geo[s, G_Y0] or geo[p, G_Y0] >= geo[s, G_Y1]):  # fmt: skip
        return 1
    if _behind(V, geo, s, p, eps):
        return 2
    if _in_front(V, geo, p, s, eps):
        return 3
    if _disjoint_2d(V, s, p, eps):
        return 4
    return PAIR_CONFLICT


@njit(cache=True)
def _straddles(V, geo, p, s, eps):
    """Triangle p has vertices on both sides of the plane of s."""
    lo, hi = np.inf, -np.inf
    for a in range(3):
        d = _side(geo, s, V, p, a)
        lo, hi = min(lo, d), max(hi, d)
    return hi > eps and lo < -eps


@njit(cache=True)
def _clip_side(V, k, nx, ny, nz, d, eps, sign, out):
    """The part of triangle k on one side of the plane n.x = d (sign +1: front, -1: back)
    as a convex polygon into out (4, VERTEX_WORDS); returns its vertex count.

    New vertices: :func:`raytrace.integrators.screen.edge_vertex`."""
    s = np.empty(3)
    for a in range(3):
        s[a] = sign * (V[k, a, 0] * nx + V[k, a, 1] * ny + V[k, a, 2] * nz - d)
    m = 0
    for a in range(3):
        b = (a + 1) % 3
        if s[a] >= -eps:
            out[m] = V[k, a]
            m += 1
        if (s[a] > eps and s[b] < -eps) or (s[a] < -eps and s[b] > eps):
            edge_vertex(V[k, a], V[k, b], s[a] / (s[a] - s[b]), out[m])
            m += 1
    return m


@njit(cache=True)
def _cell(x, y, cw, ch, gx, gy):
    """Grid cell of raster point (x, y) (clamped), as (ix, iy)."""
    ix = min(gx - 1, max(0, int(x / cw)))
    iy = min(gy - 1, max(0, int(y / ch)))
    return ix, iy


@njit(cache=True)
def _clipped_box(geo, k, width, height):
    return (max(geo[k, G_X0], 0.0), min(geo[k, G_X1], width),
            max(geo[k, G_Y0], 0.0), min(geo[k, G_Y1], height))  # fmt: skip


@njit(cache=True)
def _grid_insert(geo, k, width, height, cw, ch, gx, gy, head, e_poly, e_next, ne):
    """List triangle k in the cells its clipped rectangle covers; returns the new entry
    count, or -1 when the entry arrays are full."""
    x0, x1, y0, y1 = _clipped_box(geo, k, width, height)
    ix0, iy0 = _cell(x0, y0, cw, ch, gx, gy)
    ix1, iy1 = _cell(x1, y1, cw, ch, gx, gy)
    for iy in range(iy0, iy1 + 1):
        for ix in range(ix0, ix1 + 1):
            if ne >= e_poly.shape[0]:
                return -1
            c = iy * gx + ix
            e_poly[ne] = k
            e_next[ne] = head[c]
            head[c] = ne
            ne += 1
    return ne


@njit(cache=True)
def _log(log, nlog, kind, a, b, c):
    if nlog < log.shape[0]:
        log[nlog, 0], log[nlog, 1], log[nlog, 2], log[nlog, 3] = kind, a, b, c
    return nlog + 1


@njit(cache=True, forceinline=True)
def _decide(V, geo, s, p, eps, decided, log, nlog):
    """The pair (S = s, S' = p) through tests 1-4, counted in ``decided`` and logged:
    (outcome, new log count)."""
    t = _pair_test(V, geo, s, p, eps)
    decided[t] += 1
    return t, _log(log, nlog, EV_PAIR, s, p, t)


@njit(cache=True)
def _stack_remove(stack, top, x):
    for i in range(top):
        if stack[i] == x:
            for j in range(i, top - 1):
                stack[j] = stack[j + 1]
            return top - 1
    return top


@njit(cache=True, nogil=True)
def _depth_sort(V, src, n0, width, height, eps, gx, gy, ecap, budget, log, halt):  # noqa: C901
    """Newell, Newell & Sancha's depth sort of triangles V[:n0] ((cap, 3, VERTEX_WORDS),
    q rescaled to ~image size; room for cap - n0 split pieces after them).

    Returns (status, n_polys, order, n_out, swaps, splits, n_log, decided):
    ``order[:n_out]`` the ids to paint, far first; status _FULL when V or the grid ran out
    of room (the caller retries with more), _NO_CONVERGENCE past ``budget`` steps, _HALTED
    where ``halt`` ((1,) int64, checked every 1024 steps) was set: an interrupt.  ``log``
    (m, 4) int64 receives the first m events (see EV_*); n_log counts them all; decided[t]
    the pairs test t decided (PAIR_CONFLICT: none)."""
    cap = V.shape[0]
    geo = np.empty((cap, GEO_WORDS))
    # status: 0 in the pool (depth order), 1 on the stack of moved polygons, 2 done
    status = np.full(cap, 2, np.int8)
    marked = np.zeros(cap, np.bool_)
    cw, ch = width / gx, height / gy
    head = np.full(gx * gy, -1, np.int64)
    e_poly = np.empty(ecap, np.int64)
    e_next = np.empty(ecap, np.int64)
    ne = 0
    # the resumable scan of each polygon: grid cell (-1: not started), entry, and the
    # polygon count when it started (later ids: pieces, tested after the grid)
    cur_cell = np.full(cap, -1, np.int64)
    cur_e = np.full(cap, -1, np.int64)
    cur_new = np.zeros(cap, np.int64)
    mark0 = np.zeros(cap, np.int64)
    qkey = np.empty(n0)
    for k in range(n0):
        _setup(V, k, geo)
        qkey[k] = geo[k, G_QMIN]
        # no area inside the image: paints no pixel, takes no part
        x0, x1, y0, y1 = _clipped_box(geo, k, width, height)
        if x1 <= x0 or y1 <= y0:
            continue
        status[k] = 0
        ne = _grid_insert(geo, k, width, height, cw, ch, gx, gy, head, e_poly, e_next, ne)
        if ne < 0:
            return _FULL, n0, np.empty(0, np.int64), 0, 0, 0, 0, np.zeros(1, np.int64)
    pool = np.argsort(qkey, kind="mergesort")
    stack = np.empty(cap, np.int64)
    top = 0
    order = np.empty(cap, np.int64)
    n_out = 0
    npoly = n0
    swaps = splits = nlog = 0
    decided = np.zeros(PAIR_CONFLICT + 1, np.int64)
    at = 0
    piece = np.empty((4, VERTEX_WORDS))
    steps = 0
    while True:
        steps += 1
        if steps > budget:
            return _NO_CONVERGENCE, npoly, order, n_out, swaps, splits, nlog, decided
        if (steps & 1023) == 0 and halt[0] != 0:
            return _HALTED, npoly, order, n_out, swaps, splits, nlog, decided
        if top > 0:
            s = stack[top - 1]
        else:
            while at < n0 and status[pool[at]] != 0:
                at += 1
            if at == n0:
                break
            s = pool[at]
        sx0, sx1, sy0, sy1 = _clipped_box(geo, s, width, height)
        ix0, iy0 = _cell(sx0, sy0, cw, ch, gx, gy)
        ix1, iy1 = _cell(sx1, sy1, cw, ch, gx, gy)
        if cur_cell[s] < 0:
            cur_cell[s] = iy0 * gx + ix0
            cur_e[s] = head[cur_cell[s]]
            mark0[s] = npoly
            cur_new[s] = npoly
        sqmax = geo[s, G_QMAX] - eps
        conflict = -1
        # the grid, from where this polygon's scan stopped
        c = cur_cell[s]
        e = cur_e[s]
        while conflict < 0:
            while e >= 0:
                p = e_poly[e]
                if p != s and p < mark0[s] and status[p] != 2 and geo[p, G_QMIN] < sqmax:
                    px0, px1, py0, py1 = _clipped_box(geo, p, width, height)
                    # once per pair: in the cell of the rectangles' intersection's corner
                    jx, jy = _cell(max(sx0, px0), max(sy0, py0), cw, ch, gx, gy)
                    if jy * gx + jx == c and px1 > sx0 and px0 < sx1 and py1 > sy0 and py0 < sy1:
                        t, nlog = _decide(V, geo, s, p, eps, decided, log, nlog)
                        if t == PAIR_CONFLICT:
                            conflict = p
                            break
                e = e_next[e]
            if conflict >= 0:
                break
            cx, cy = c % gx, c // gx
            if cx < ix1:
                c += 1
            elif cy < iy1:
                c = (cy + 1) * gx + ix0
            else:
                break
            e = head[c]
        cur_cell[s], cur_e[s] = c, e
        # pieces made since the scan began
        if conflict < 0:
            while cur_new[s] < npoly:
                p = cur_new[s]
                if p != s and status[p] != 2 and geo[p, G_QMIN] < sqmax:
                    t, nlog = _decide(V, geo, s, p, eps, decided, log, nlog)
                    if t == PAIR_CONFLICT:
                        conflict = p
                        break
                cur_new[s] += 1
        if conflict < 0:
            order[n_out] = s
            n_out += 1
            nlog = _log(log, nlog, EV_PAINT, s, -1, -1)
            if status[s] == 1:
                top -= 1
            status[s] = 2
            continue
        p = conflict
        if not marked[p]:
            # swap: S' goes to the front of the list and is tested as S
            marked[p] = True
            swaps += 1
            nlog = _log(log, nlog, EV_SWAP, s, p, -1)
            if status[p] == 1:
                top = _stack_remove(stack, top, p)
            status[p] = 1
            stack[top] = p
            top += 1
            continue
        # a cyclic overlap or an interpenetration: split
        splits += 1
        if _straddles(V, geo, p, s, eps):
            victim = p
            nx, ny, nz, d = geo[s, G_N], geo[s, G_N + 1], geo[s, G_N + 2], geo[s, G_D]
        elif _straddles(V, geo, s, p, eps):
            victim = s
            nx, ny, nz, d = geo[p, G_N], geo[p, G_N + 1], geo[p, G_N + 2], geo[p, G_D]
        else:
            # neither straddles the other's plane: halve S' across its longer screen side
            victim = p
            if geo[p, G_X1] - geo[p, G_X0] >= geo[p, G_Y1] - geo[p, G_Y0]:
                nx, ny, nz = 1.0, 0.0, 0.0
                d = (V[p, 0, 0] + V[p, 1, 0] + V[p, 2, 0]) / 3.0
            else:
                nx, ny, nz = 0.0, 1.0, 0.0
                d = (V[p, 0, 1] + V[p, 1, 1] + V[p, 2, 1]) / 3.0
        made = 0
        for sign in (1.0, -1.0):
            m = _clip_side(V, victim, nx, ny, nz, d, eps, sign, piece)
            for j in range(1, m - 1):  # fan: convex, planar
                if npoly >= cap:
                    return _FULL, npoly, order, n_out, swaps, splits, nlog, decided
                V[npoly, 0], V[npoly, 1], V[npoly, 2] = piece[0], piece[j], piece[j + 1]
                src[npoly] = src[victim]
                _setup(V, npoly, geo)
                status[npoly] = 1
                ne = _grid_insert(geo, npoly, width, height, cw, ch, gx, gy, head, e_poly,
                                  e_next, ne)  # fmt: skip
                if ne < 0:
                    return _FULL, npoly, order, n_out, swaps, splits, nlog, decided
                stack[top] = npoly
                top += 1
                npoly += 1
                made += 1
        nlog = _log(log, nlog, EV_SPLIT, victim, s if victim == p else p, made)
        if status[victim] == 1:
            top = _stack_remove(stack, top, victim)
        status[victim] = 2
        # the pieces went on the stack above; they are tested before anything below
    return _OK, npoly, order, n_out, swaps, splits, nlog, decided


def painter_order(tri, src, width, height, stats, log=0):
    """Depth sort with Newell, Newell & Sancha's tests; returns (tri, src, log) with tri
    (m, 3, VERTEX_WORDS) and src (m,) in painting order (far first).

    Polygons live in screen space (X, Y raster, depth q rescaled to the image size):
    the projection maps planes to planes, so each stays planar with the viewer at q = +inf.
    S = the farthest polygon (smallest q_min) still to be painted.  For every S' whose depth
    extent overlaps S's, the notes' tests in order of cost -- (1) bounding rectangles
    disjoint, (2) S completely behind the plane of S', (3) S' completely in front of the
    plane of S, (4) projections disjoint -- and if one holds S' cannot be hidden by S.  If
    S passes against all, S is painted.  Otherwise S' moves to the front of the list (it is
    "swapped" with S) and is marked; meeting a marked S' again is a cyclic overlap (or an
    interpenetration): S' is split by the plane of S (or S by the plane of S' when S' does
    not straddle it; in halves across its longer side if neither straddles) and the
    pieces (triangles) replace it.  Correctness rests only on the test passed before
    painting each polygon.  Triangles with no part inside the image are dropped.

    ``log``: keep the first ``log`` events, returned as an (k, 4) int64 array of rows
    (kind, a, b, c) -- EV_PAINT (polygon a), EV_PAIR (S = a, S' = b, c = the deciding test
    1..4 or PAIR_CONFLICT), EV_SWAP (S = a, S' = b), EV_SPLIT (victim a by the plane of b,
    into c pieces); polygon ids index the input triangles, pieces follow them in the
    order made.  ``stats`` receives swaps, splits, painted_polygons, painter_pairs (pairs
    tested), painter_tests (test -> pairs it decided, PAIR_CONFLICT: none did),
    painter_events and, with ``log``, painter_sources: (n_polygons,) the input
    ``src`` of every polygon id (pieces inherit their triangle's).
    """
    n0 = len(tri)
    q = tri[:, :, V_Q]
    qlo, qhi = (float(q.min()), float(q.max())) if n0 else (0.0, 1.0)
    kq = max(width, height) / (qhi - qlo) if qhi > qlo else 1.0
    scale = float(max(width, height, np.abs(tri[:, :, :2]).max(initial=0.0)))
    eps = PAINTER_EPS * scale
    # grid: about two triangles per cell for a mesh spread over the image, at most 256^2
    g = int(min(256, max(1, np.sqrt(n0 / 2.0))))
    gx = max(1, int(round(g * np.sqrt(width / height))))
    gy = max(1, int(round(g * np.sqrt(height / width))))
    cap = n0 + max(1024, n0 // 4)
    ecap = 4 * n0 + 4096
    logbuf = np.zeros((max(0, int(log)), 4), np.int64)
    halt = np.zeros(1, np.int64)
    got: list = []
    while True:
        V = np.zeros((cap, 3, VERTEX_WORDS))
        V[:n0] = tri
        V[:n0, :, V_Q] = (q - qlo) * kq
        s = np.zeros(cap, np.int64)
        s[:n0] = src

        def sort(_stop, V=V, s=s, ecap=ecap):
            got.append(_depth_sort(V, s, n0, float(width), float(height), eps, gx, gy, ecap,
                                   200 * n0 + 10000, logbuf, halt))  # fmt: skip

        # on a worker thread, so that an interrupt is raised here at once (the sort of a
        # million triangles runs for minutes: SIGTERM was seen 155 s late)
        run_threads([sort], halt=halt)
        status, npoly, order, n_out, swaps, splits, nlog, decided = got.pop()
        if status != _FULL:
            break
        cap, ecap = 2 * cap, 2 * ecap
    if status == _NO_CONVERGENCE:  # interpenetrating faces split into ever more pieces
        raise UserError(
            f"--visibility painter: the painter's algorithm did not settle the depth order of "
            f"{n0} faces within {200 * n0 + 10000} steps (faces that cross each other are "
            "split, and the pieces crossed again); use --visibility zbuffer for this scene"
        )
    order = order[:n_out]
    out = V[order]
    out[:, :, V_Q] = out[:, :, V_Q] / kq + qlo
    stats["swaps"], stats["splits"] = int(swaps), int(splits)
    stats["painted_polygons"] = int(n_out)
    stats["painter_pairs"] = int(decided[1:].sum())
    stats["painter_tests"] = {t: int(decided[t]) for t in TEST_NAMES}
    stats["painter_events"] = int(nlog)
    if log:
        stats["painter_sources"] = s[:npoly].copy()
    return out, s[order], logbuf[: min(nlog, len(logbuf))]
