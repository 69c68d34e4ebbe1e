"""Painter's algorithm: order screen-space polygons back to front, splitting where needed.

The raster engine (:mod:`raytrace.integrators.raster`) paints the polygons
:func:`painter_order` returns in order, without a depth test.  This is the depth-sort
algorithm of Newell, Newell & Sancha (1972), "A solution to the hidden surface problem",
Proc. ACM National Conference (also Foley, van Dam, Feiner & Hughes, *Computer Graphics:
Principles and Practice*, 2nd ed., section 15.5.1): the tests are listed in
:func:`painter_order`'s docstring and in docs/course-notes.md, "Visible surfaces".
"""

from __future__ import annotations

import numpy as np

from .screen import PAINTER_EPS, V_OB, V_Q, V_W, VERTEX_WORDS


class _Poly:
    __slots__ = ("v", "src", "marked", "qmin", "qmax", "box", "n", "d", "eps")

    def __init__(self, v, src, scale):
        self.v = v
        self.src = src
        self.marked = False
        p = v[:, :3]
        self.qmin, self.qmax = p[:, 2].min(), p[:, 2].max()
        self.box = (p[:, 0].min(), p[:, 0].max(), p[:, 1].min(), p[:, 1].max())
        # Newell's polygon normal, oriented towards the viewer (+q)
        nxt = np.roll(p, -1, axis=0)
        n = np.array(
            [
                np.sum((p[:, 1] - nxt[:, 1]) * (p[:, 2] + nxt[:, 2])),
                np.sum((p[:, 2] - nxt[:, 2]) * (p[:, 0] + nxt[:, 0])),
                np.sum((p[:, 0] - nxt[:, 0]) * (p[:, 1] + nxt[:, 1])),
            ]
        )
        if n[2] < 0:
            n = -n
        ln = np.linalg.norm(n)
        self.n = n / ln if ln > 0 else n
        self.d = float(self.n @ p.mean(axis=0))
        self.eps = PAINTER_EPS * scale

    def side(self, pts):
        """Signed distances of (k, 3) points from this plane; > 0 nearer the viewer."""
        return pts @ self.n - self.d


def _behind(S, P):
    """Test 2: S completely behind the plane of P."""
    return bool(np.all(P.side(S.v[:, :3]) <= P.eps))


def _in_front(P, S):
    """Test 3: P completely in front of the plane of S."""
    return bool(np.all(S.side(P.v[:, :3]) >= -S.eps))


def _overlap_2d(S, P):
    """Test 4: do the projections (convex polygons) overlap?  Separating-axis test."""
    for poly in (S.v, P.v):
        e = np.roll(poly[:, :2], -1, axis=0) - poly[:, :2]
        axes = np.stack([-e[:, 1], e[:, 0]], axis=1)
        a = S.v[:, :2] @ axes.T
        b = P.v[:, :2] @ axes.T
        tol = S.eps * (1.0 + np.abs(axes).sum(axis=1))
        if np.any((a.max(axis=0) <= b.min(axis=0) + tol) | (b.max(axis=0) <= a.min(axis=0) + tol)):
            return False
    return True


def _split(P, n, d, eps):
    """Split polygon vertices P (k, VERTEX_WORDS) by the plane n.x = d: (front, back).

    New vertices: X, Y, q, w and the screen-linear barycentrics interpolate linearly along
    the edge; the object-space barycentrics perspective-correctly (weighted by w)."""
    s = P[:, :3] @ n - d
    front, back = [], []
    k = len(P)
    for a in range(k):
        b = (a + 1) % k
        A, Bv, sa, sb = P[a], P[b], s[a], s[b]
        if sa >= -eps:
            front.append(A)
        if sa <= eps:
            back.append(A)
        if (sa > eps and sb < -eps) or (sa < -eps and sb > eps):
            t = sa / (sa - sb)
            v = A + t * (Bv - A)
            wa, wb = (1 - t) * A[V_W], t * Bv[V_W]
            v[V_OB : V_OB + 3] = (wa * A[V_OB : V_OB + 3] + wb * Bv[V_OB : V_OB + 3]) / (wa + wb)
            front.append(v)
            back.append(v.copy())
    return [np.array(x) for x in (front, back) if len(x) >= 3]


def _straddles(P, S):
    s = S.side(P.v[:, :3])
    return bool(s.max() > S.eps and s.min() < -S.eps)


def painter_order(tri, src, width, height, stats):
    """Depth sort with Newell, Newell & Sancha's tests; returns (tri, src) in painting order
    (far first).

    Polygons live in screen space (X, Y raster, depth q rescaled to the image size):
    the projection maps planes to planes, so each stays planar with the viewer at q = +inf.
    S = the farthest polygon (smallest q_min) still to be painted.  For every S' whose depth
    extent overlaps S's, the notes' tests in order of cost -- (1) bounding rectangles
    disjoint, (2) S completely behind the plane of S', (3) S' completely in front of the
    plane of S, (4) projections disjoint -- and if one holds S' cannot be hidden by S.  If
    S passes against all, S is painted.  Otherwise S' moves to the front of the list (it is
    "swapped" with S) and is marked; meeting a marked S' again is a cyclic overlap (or an
    interpenetration): S' is split by the plane of S (or S by the plane of S' when S' does
    not straddle it; in halves through its centroid if neither straddles) and the pieces
    replace it.  Correctness rests only on the test passed before painting each polygon.
    """
    q = tri[:, :, V_Q]
    qlo, qhi = q.min(), q.max()
    kq = max(width, height) / (qhi - qlo) if qhi > qlo else 1.0
    t2 = tri.copy()
    t2[:, :, V_Q] = (q - qlo) * kq
    scale = float(max(width, height, np.abs(t2[:, :, :2]).max(initial=0.0)))
    polys = [_Poly(t2[k], int(src[k]), scale) for k in range(len(t2))]
    n0 = len(polys)
    order = np.argsort([p.qmin for p in polys], kind="stable")
    pool_pos = np.empty(n0, np.int64)
    pool_pos[order] = np.arange(n0)
    P_qmin = np.array([polys[k].qmin for k in order])
    P_box = np.array([polys[k].box for k in order]).reshape(-1, 4)
    alive = np.ones(n0, bool)
    head = 0
    front: list[int] = []
    out: list[int] = []
    swaps = splits = 0
    budget = 200 * n0 + 10000
    while True:
        budget -= 1
        if budget < 0:
            raise RuntimeError("painter's algorithm did not converge")
        if front:
            sid = front[-1]
        else:
            while head < n0 and not alive[head]:
                head += 1
            if head == n0:
                break
            sid = int(order[head])
        S = polys[sid]
        # candidates: moved polygons, then the pool whose q_min < S.q_max (cheap tests first)
        cands = [c for c in front if c != sid]
        k = int(np.searchsorted(P_qmin, S.qmax - S.eps, side="left"))
        if k > head:
            sl = slice(head, k)
            b = P_box[sl]
            m = alive[sl] & ~(
                (b[:, 1] <= S.box[0])
                | (b[:, 0] >= S.box[1])
                | (b[:, 3] <= S.box[2])
                | (b[:, 2] >= S.box[3])
            )
            cands.extend(
                int(order[head + i]) for i in np.nonzero(m)[0] if int(order[head + i]) != sid
            )
        conflict = -1
        for c in cands:
            P = polys[c]
            if P.qmin >= S.qmax - S.eps:  # no depth overlap
                continue
            if (
                P.box[1] <= S.box[0]
                or P.box[0] >= S.box[1]
                or P.box[3] <= S.box[2]
                or P.box[2] >= S.box[3]
            ):  # test 1
                continue
            if _behind(S, P) or _in_front(P, S) or not _overlap_2d(S, P):  # tests 2, 3, 4
                continue
            conflict = c
            break
        if conflict < 0:
            out.append(sid)
            if front:
                front.pop()
            else:
                alive[head] = False
            continue
        P = polys[conflict]
        if not P.marked:
            # swap: S' goes to the front of the list and is retested as S
            P.marked = True
            swaps += 1
            if conflict in front:
                front.remove(conflict)
            else:
                alive[pool_pos[conflict]] = False
            front.append(conflict)
            continue
        # cyclic overlap / interpenetration: split
        splits += 1
        if _straddles(P, S):
            victim, plane = conflict, S
            n, d = plane.n, plane.d
        elif _straddles(S, P):
            victim, plane = sid, P
            n, d = plane.n, plane.d
        else:
            victim = conflict
            V2 = P.v[:, :2]
            e = V2.max(axis=0) - V2.min(axis=0)
            ax = int(np.argmax(e))
            n = np.zeros(3)
            n[ax] = 1.0
            d = float(P.v[:, ax].mean())
        vp = polys[victim]
        pieces = _split(vp.v, n, d, vp.eps)
        if victim in front:
            front.remove(victim)
        elif victim < n0 and alive[pool_pos[victim]]:
            alive[pool_pos[victim]] = False
        for pc in pieces:
            polys.append(_Poly(pc, vp.src, scale))
            front.append(len(polys) - 1)
    stats["swaps"], stats["splits"] = swaps, splits
    tris, srcs = [], []
    for pid in out:
        P = polys[pid]
        v = P.v.copy()
        v[:, V_Q] = v[:, V_Q] / kq + qlo
        for k in range(1, len(v) - 1):
            tris.append(np.stack([v[0], v[k], v[k + 1]]))
            srcs.append(P.src)
    stats["painted_polygons"] = len(out)
    return (np.asarray(tris, np.float64).reshape(-1, 3, VERTEX_WORDS), np.asarray(srcs, np.int64))
