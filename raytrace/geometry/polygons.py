"""Planar polygons of any vertex count, convex or not, cut into triangles.

NFF polygons (:mod:`raytrace.scene.nff`) and the polygon faces of OBJ and PLY files
(:mod:`raytrace.geometry.shapes`) are cut here: convex ones fanned, all of one vertex
count at once, the others by ear clipping (``mapbox_earcut``, the C++ port of Mapbox's
earcut: https://github.com/mapbox/earcut.hpp), one by one.  A fan from the first vertex,
as trimesh cuts a file's polygons, covers a concave polygon's notch: an outside user's
U-shaped OBJ face of area 7 covered 8.26.
"""

from __future__ import annotations

import math

import mapbox_earcut
import numpy as np

#: A polygon whose Newell normal is this small against its squared extent has no area in
#: float64 (rounding alone leaves about 1e-16 of it): it is left out.
DEGENERATE_AREA = 1e-13


def _plane_basis(n: np.ndarray) -> np.ndarray:
    """(2, 3): unit vectors e1, e2 with (e1, e2, n / |n|) right-handed orthonormal."""
    x, y, z = n / np.linalg.norm(n)
    # e1 = e3 x (the axis along which e3 is smallest), normalised; e2 = e3 x e1
    a = np.argmin(np.abs([x, y, z]))
    e1 = np.array([(0.0, z, -y), (-z, 0.0, x), (y, -x, 0.0)][a])
    e1 /= math.sqrt(e1 @ e1)
    e2 = np.array([y * e1[2] - z * e1[1], z * e1[0] - x * e1[2], x * e1[1] - y * e1[0]])
    return np.stack([e1, e2])


#: polygons of more vertices than this that wind around more than once are not cut (see
#: :func:`triangulate_polygons`): at this size ear clipping a crossing one takes < 0.1 s
EARCUT_CROSSING = 512


def _earcut(uv: np.ndarray) -> np.ndarray:
    """Triangles (m, 3) of one polygon ``uv`` (n, 2) (local indices, the polygon in its
    plane), by ear clipping, each wound counter-clockwise; zero-area ones dropped."""
    t = mapbox_earcut.triangulate_float64(uv, np.array([len(uv)], np.uint32))
    t = t.astype(np.int64).reshape(-1, 3)
    d1, d2 = uv[t[:, 1]] - uv[t[:, 0]], uv[t[:, 2]] - uv[t[:, 0]]
    area = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
    t[area < 0] = t[area < 0][:, [0, 2, 1]]
    return t[area != 0]


def newell_normals(q: np.ndarray) -> np.ndarray:
    """Newell normals (m, 3) of m polygons of n vertices each, ``q`` (m, n, 3): twice the
    vector area, pointing to where the vertices run counter-clockwise."""
    q = q - q[:, :1]
    return np.cross(q, np.roll(q, -1, axis=1)).sum(axis=1)


def edges_cross(uv: np.ndarray, block: int = 512) -> bool:
    """Whether two edges of the closed polygon ``uv`` (n, 2) that share no vertex cross
    each other (a proper crossing, beyond rounding: touching does not count).  O(n^2)
    time, O(n block) memory (``block`` edges against all at a time)."""
    a, b = uv, np.roll(uv, -1, axis=0)
    d = b - a
    n = len(uv)
    tol = 1e-12 * float(np.max(np.sum((uv - uv[0]) ** 2, axis=1)))

    def straddle(e0, e1, p, q):
        """[e, f] for edges e0 .. e1 - 1: the ends p[f], q[f] lie strictly on both sides
        of the line of edge e."""
        de, ae = d[e0:e1, None], a[e0:e1, None]
        s1 = de[..., 0] * (p[None, :, 1] - ae[..., 1]) - de[..., 1] * (p[None, :, 0] - ae[..., 0])
        s2 = de[..., 0] * (q[None, :, 1] - ae[..., 1]) - de[..., 1] * (q[None, :, 0] - ae[..., 0])
        return ((s1 > tol) & (s2 < -tol)) | ((s1 < -tol) & (s2 > tol))

    for e0 in range(0, n, block):
        e1 = min(n, e0 + block)
        # edge e's ends straddle edge f's line and f's ends e's: a proper crossing
        both = straddle(e0, e1, a, b) & straddle(0, n, a[e0:e1], b[e0:e1]).T
        e, f = np.nonzero(both)
        e = e + e0
        if np.any((f != (e + 1) % n) & (e != (f + 1) % n)):
            return True
    return False


#: A polygon whose vertices stand off its Newell plane by more than this fraction of its
#: size is not planar: :func:`not_fans` leaves its fan as it is.
PLANAR = 1e-4


def _areas(q: np.ndarray):
    """(Newell normal (m, 3), its length (m,), squared extent (m,), has area (m,)) of m
    polygons ``q`` (m, n, 3) of n vertices each, translated to start at the origin."""
    normal = newell_normals(q)
    extent = np.max(np.einsum("mij,mij->mi", q, q), axis=1)
    size = np.linalg.norm(normal, axis=1)
    return normal, size, extent, size > DEGENERATE_AREA * extent


def _lobes_cancel(q, flat, extent):
    """(m,): polygons ``q`` (m, n, 3) (translated to start at the origin) without area
    (not ``flat``: their Newell normal vanishes) whose vertices are not on one line: the
    lobes of a self-crossing polygon (a symmetric bow tie) cancel.  ``extent`` (m,) their
    squared extent."""
    far = q[np.arange(len(q)), np.argmax(np.einsum("mij,mij->mi", q, q), axis=1)]
    spread = np.max(np.linalg.norm(np.cross(far[:, None], q), axis=2), axis=1)
    return ~flat & (spread > 1e-6 * extent)


def _convex(q, normal, size, flat):
    """(convex (m,), turning angles (m, n), straight (m,): some vertex turns no way) of the
    polygons ``q`` (m, n, 3) with
    :func:`_areas`' normal, size and flat: convex where every turn is one way
    (along the normal) or none (collinear vertices, within rounding: a rectangle's sides
    cut into many edges went to ear clipping, 33 s at 300,000 vertices) and the turns add
    up to once around (a star's turns are one way too, twice around; a spike, an edge
    turning straight back, adds half a turn)."""
    edge = np.roll(q, -1, axis=1) - q
    nxt = np.roll(edge, -1, axis=1)
    turn = np.einsum("mij,mj->mi", np.cross(edge, nxt), normal)
    with np.errstate(all="ignore"):  # (rows that are not flat are not used)
        angle = np.arctan2(turn / size[:, None], np.einsum("mij,mij->mi", edge, nxt))
    # no turn: |sin| below 1e-9 of the two edges' own lengths (a fine circle's small turns
    # are turns), compared squared (no square roots)
    e2 = np.einsum("mij,mij->mi", edge, edge)
    none = turn * turn <= 1e-18 * (size * size)[:, None] * e2 * np.roll(e2, -1, axis=1)
    one_way = np.all((turn > 0) | none, axis=1)
    straight = np.any(none, axis=1)
    return flat & one_way & (np.sum(angle, axis=1) < 3 * math.pi), angle, straight


def not_fans(vertices, counts, firsts) -> np.ndarray:
    """The polygons (sorted indices) that a fan from their first vertex does not cut
    right.  Arguments as :func:`triangulate_polygons`'; vectorised over each vertex count,
    O(total vertices).

    A fan is right where the polygon is star-shaped from its first vertex v0: every fan
    triangle (v0, v_i, v_i+1) turns the way the polygon does (along its Newell normal;
    one of no area turns no way and covers nothing) and their angles at v0 add up to
    less than once around (n >= 5: a spiral's fan triangles all turn one way).  A concave
    quad whose notch is at v0 or v2 is fanned right; polygons without area are left
    alone where their vertices lie on one line (their fan covers nothing either), not
    where their lobes cancel (a symmetric bow tie, whose fan covers a square, half of it
    facing back: sweep 17), and so are polygons that are not planar
    (a vertex off the Newell plane by more than :data:`PLANAR` of the polygon's size):
    they have no inside to be star-shaped about, and ear clipping in that plane dropped
    the ears that look flat there (an outside user's pentagon of a square and one
    vertex far out of its plane lost a third of its area)."""
    counts = np.asarray(counts, np.int64)
    firsts = np.asarray(firsts, np.int64)
    out = []
    for n in np.unique(counts[counts > 3]):
        block = np.flatnonzero(counts == n)
        q = vertices[firsts[block][:, None] + np.arange(n)]
        q = q[:, 1:] - q[:, :1]  # v_i - v0, i = 1 .. n - 1
        if n == 4:  # twice the vector area: the diagonals' cross product
            normal = np.cross(q[:, 1], q[:, 2] - q[:, 0])
        else:
            normal = np.cross(q[:, :-1], q[:, 1:]).sum(axis=1)
        fan = np.cross(q[:, :-1], q[:, 1:])  # (m, n - 2, 3): twice each fan triangle's area
        turn = np.einsum("mij,mj->mi", fan, normal)
        size2 = np.einsum("mj,mj->m", normal, normal)
        extent = np.max(np.einsum("mij,mij->mi", q, q), axis=1)
        flat = np.sqrt(size2) > DEGENERATE_AREA * extent
        cancel = _lobes_cancel(q, flat, extent)  # (v0 itself, at 0, spreads nothing)
        with np.errstate(all="ignore"):  # (rows that are not flat are not used)
            off = np.abs(np.einsum("mij,mj->mi", q, normal)) / np.sqrt(size2)[:, None]
        flat &= np.max(off, axis=1) <= PLANAR * np.sqrt(extent)
        # a fan triangle turning the other way (beyond rounding) overlaps its neighbours
        tol = 1e-12 * extent[:, None] * np.sqrt(size2)[:, None]
        wrong = (flat & np.any(turn < -tol, axis=1)) | cancel
        if n >= 5:
            dots = np.einsum("mij,mij->mi", q[:, :-1], q[:, 1:])
            with np.errstate(all="ignore"):
                angle = np.arctan2(turn / np.sqrt(size2)[:, None], dots)
            wrong |= flat & (np.sum(angle, axis=1) >= 2 * math.pi - 1e-9)
        out.append(block[wrong])
    return np.sort(np.concatenate(out)) if out else np.zeros(0, np.int64)


def triangulate_polygons(vertices, counts, firsts):
    """Triangulate planar polygons of any vertex count, convex or not.

    vertices : (nv, 3); polygon i is ``vertices[firsts[i] : firsts[i] + counts[i]]``,
    counter-clockwise seen from its front.  Returns ``(tris, poly, crossed)``: (nt, 3)
    int64 indices into ``vertices``, each triangle wound like its polygon (its normal
    along the polygon's Newell normal), (nt,) the polygon of each triangle, in polygon
    order, and the (sorted) polygons that are not simple: their edges cross (a bow tie, a
    star), which NFF's counter-clockwise polygons cannot do.  Those are cut as ear
    clipping cuts them, or, where their signed area is zero (a symmetric bow tie), get no
    triangles.  Polygons of zero area (Newell normal below ``DEGENERATE_AREA`` of the
    squared extent: collinear or coincident vertices) get none either, nor do polygons of
    more than EARCUT_CROSSING vertices that wind around more than once (a star of
    thousands of points: ear clipping takes time ~n^3 on a polygon that crosses itself,
    310 s at 8,001 vertices).  Convex polygons
    (every turn one way, winding once) are fanned, all of one vertex count at once; the
    others are cut by ear clipping (``mapbox_earcut``), one by one."""
    counts = np.asarray(counts, np.int64)
    firsts = np.asarray(firsts, np.int64)
    tris, polys, crossed = [], [], []
    order = np.argsort(counts, kind="stable")
    cuts = np.flatnonzero(np.diff(counts[order])) + 1
    for block in np.split(order, cuts):
        if not len(block):
            continue
        n = int(counts[block[0]])
        q = vertices[firsts[block][:, None] + np.arange(n)]
        q = q - q[:, :1]
        normal, size, extent, flat = _areas(q)
        if n == 3:  # a triangle of area is convex and simple: itself (the SPD's tetra,
            # mount and teapot are all triangles; the turns below cost 2 - 3 ms there)
            sel = block[flat]
            tris.append(firsts[sel][:, None] + np.arange(3))
            polys.append(sel)
            continue
        crossed.append(block[_lobes_cancel(q, flat, extent)])
        convex, angle, straight = _convex(q, normal, size, flat)
        if convex.any():
            k = np.arange(1, n - 1)
            fan = np.stack([np.zeros_like(k), k, k + 1], axis=1)
            sel = block[convex]
            tri = firsts[sel][:, None, None] + fan
            poly = np.repeat(sel, n - 2).reshape(-1, n - 2)
            if straight[convex].any():  # without the fan triangles of no area
                qc, nc = q[convex], normal[convex]
                turn = np.einsum("mij,mj->mi", np.cross(qc[:, 1:-1], qc[:, 2:]), nc)
                q2 = np.einsum("mij,mij->mi", qc, qc)
                sc = size[convex][:, None]
                keep = (turn > 0) & (turn * turn > 1e-18 * sc * sc * q2[:, 1:-1] * q2[:, 2:])
                tri, poly = tri[keep], poly[keep]
            tris.append(tri.reshape(-1, 3))
            polys.append(poly.ravel())
        turns = np.rint(np.sum(angle, axis=1) / (2 * math.pi))
        wound = flat & ~convex & (n > EARCUT_CROSSING) & (np.abs(turns) != 1)
        crossed.append(block[wound])
        rest = flat & ~convex & ~wound
        if n == 4 and rest.any():
            # a simple concave quad: its notch is at v1 or v3, and the diagonal v1 v3 cuts
            # it, both halves turning along the normal (at once, not ear by ear: 100,000
            # such quads took 4.4 s one by one)
            other = np.array([[1, 2, 3], [3, 0, 1]])
            d = q[:, other[:, 1:]] - q[:, other[:, :1]]  # (m, 2, 2, 3)
            halves = np.einsum("mtj,mj->mt", np.cross(d[:, :, 0], d[:, :, 1]), normal)
            cut = rest & np.all(halves > 1e-12 * extent[:, None] * size[:, None], axis=1)
            if cut.any():
                sel = block[cut]
                tris.append((firsts[sel][:, None, None] + other).reshape(-1, 3))
                polys.append(np.repeat(sel, 2))
                rest &= ~cut
        for j in np.flatnonzero(rest):
            uv = q[j] @ _plane_basis(normal[j]).T
            t = _earcut(uv)
            # a simple polygon's ears add up to its area; where they do not, look closer
            d1, d2 = uv[t[:, 1]] - uv[t[:, 0]], uv[t[:, 2]] - uv[t[:, 0]]
            cut = 0.5 * float(np.sum(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]))
            if abs(cut - 0.5 * size[j]) > 1e-9 * max(cut, size[j]) and edges_cross(uv):
                crossed.append(block[j : j + 1])
            tris.append(firsts[block[j]] + t)
            polys.append(np.full(len(t), block[j]))
    crossed = np.sort(np.concatenate(crossed)) if crossed else np.zeros(0, np.int64)
    if not tris:
        return np.zeros((0, 3), np.int64), np.zeros(0, np.int64), crossed
    tris, polys = np.concatenate(tris), np.concatenate(polys)
    order = np.argsort(polys, kind="stable")
    return tris[order], polys[order], crossed


def cut_faces(points, counts, firsts) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Triangles of a mesh file's polygon faces (arguments as
    :func:`triangulate_polygons`'): ``(tris, poly, crossed)``, (t, 3) indices into
    ``points``, (t,) the face of each, in face order, and the (sorted) faces whose edges
    cross (:func:`triangulate_polygons`: cut as ear clipping cuts them, or given no
    triangles where their lobes cancel), for the caller to warn of.  Each face is a fan
    from its first vertex (as trimesh cuts them; faces without area too, as the file has
    them) unless :func:`not_fans` finds the fan wrong; those are cut by ear clipping.
    Faces of fewer than 3 vertices get no triangles."""
    counts = np.asarray(counts, np.int64)
    firsts = np.asarray(firsts, np.int64)
    cut = not_fans(points, counts, firsts)
    keep = counts >= 3
    keep[cut] = False
    tris, polys = [], []
    for n in np.unique(counts[keep]):
        sel = np.flatnonzero(keep & (counts == n))
        k = np.arange(1, n - 1)
        fan = np.stack([np.zeros_like(k), k, k + 1], axis=1)
        tris.append((firsts[sel][:, None, None] + fan).reshape(-1, 3))
        polys.append(np.repeat(sel, n - 2))
    crossed = np.zeros(0, np.int64)
    if len(cut):
        t, p, c = triangulate_polygons(points, counts[cut], firsts[cut])
        tris.append(t)
        polys.append(cut[p])
        crossed = cut[c]
    if not tris:
        return np.zeros((0, 3), np.int64), np.zeros(0, np.int64), crossed
    tris, polys = np.concatenate(tris), np.concatenate(polys)
    order = np.argsort(polys, kind="stable")
    return tris[order], polys[order], crossed


def face_triangles(vertices, counts, indices) -> tuple[np.ndarray, np.ndarray]:
    """``(tris, crossed)``: the triangles (t, 3), as vertex indices, of a mesh file's
    faces, and the faces whose edges cross (:func:`cut_faces`).  Face i is the
    ``counts[i]`` vertex indices that follow the previous faces' in ``indices`` (over
    ``vertices`` (n, 3)).  Indices outside the vertices are taken as vertex 0 for the cut
    (and kept as they are: the caller reports them)."""
    counts = np.asarray(counts, np.int64)
    indices = np.asarray(indices, np.int64)
    inside = (indices >= 0) & (indices < len(vertices))
    pts = vertices[np.where(inside, indices, 0)] if len(vertices) else np.zeros((len(indices), 3))
    tris, _, crossed = cut_faces(pts, counts, np.cumsum(counts) - counts)
    return indices[tris], crossed
