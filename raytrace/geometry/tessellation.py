"""Adaptive tessellation of parametric surfaces at a verified tolerance.

The engine is independent of the kind of surface: it works on any object with the
:class:`Surface` interface (a tensor-product B-spline / NURBS surface, a swept tube).  It
lays a tensor grid of parameter lines, measures the distance from surface samples to the
grid's triangles, refines until every cell is within the tolerance, and assembles and welds
the mesh (creases, degenerate normals).  What the tolerance means, the error bounds and the
verification are explained in ``docs/surfaces.md``.
"""

from __future__ import annotations

import itertools
from typing import Protocol

import numpy as np

__all__ = [
    "MAX_ROUNDS",
    "SNAP",
    "Mesh",
    "Surface",
    "adaptive_lines",
    "check_grid_size",
    "check_tolerance",
    "curvature_lines",
    "grid_mesh",
    "normalise_rows",
    "refine_step",
    "scale_of",
    "subdivide_lines",
    "weld",
]

#: ``(vertices (n, 3) float64, faces (m, 3) int64, normals (n, 3) float64)``.
Mesh = tuple[np.ndarray, np.ndarray, np.ndarray]


class Surface(Protocol):
    """What the engine needs of a surface ``P(u, v)`` on a parameter rectangle."""

    u_range: tuple[float, float]
    v_range: tuple[float, float]

    def creases(self) -> tuple[np.ndarray, np.ndarray]:
        """``u`` and ``v`` values of parameter lines where the surface may be only C0."""

    def evaluate(self, u, v, derivs: bool = False):
        """Points ``(m, 3)`` (and ``dP/du``, ``dP/dv``) at parameters ``u, v`` ``(m,)``."""

    def evaluate_grid(self, u, v, derivs: bool = False):
        """Points ``(a, b, 3)`` (and partials) on the tensor grid ``u (a,) x v (b,)``."""


# --- named tolerances -------------------------------------------------------------------
# |dP/du x dP/dv| below this times scale^2 marks a degenerate point (poles give ~1e-16).
_DEGENERATE_NORMAL = 1e-12
# Parameter steps (fractions of the domain) tried, in order, to find a normal near a
# degenerate point: small enough that the normal is the limit to ~1e-7.
_NORMAL_NUDGES = (1e-7, 1e-5, 1e-3)
#: Vertices closer than this times the model size are snapped to identical coordinates
#: (shared patch edges and closed seams evaluate to the same point up to round-off).
SNAP = 1e-9
# Coincident vertices whose normals agree to this (per component) become one vertex.
_NORMAL_MERGE = 1e-6
# Triangles with |cross| below this times scale^2 are degenerate (zero area) and dropped.
_ZERO_AREA = 1e-20
# A tolerance below this times the model size cannot be met in float64 arithmetic.
_MIN_RELATIVE_TOLERANCE = 1e-9
# Refinement: the error falls like h^2, so an interval with error e is split into
# ceil(sqrt(_SPLIT_SAFETY * e / tol)) pieces, at least 2 and at most _MAX_SPLIT.
_SPLIT_SAFETY = 1.1
# Cells must measure below this fraction of the tolerance at the samples, leaving room
# for a maximum that falls between samples.
_VERIFY_MARGIN = 0.9
# Normals on a crease line (a knot where the surface is only C0) are evaluated this far
# (fraction of the domain) inside each side, so that both sides keep their own normal.
_CREASE_STEP = 1e-9
_MAX_SPLIT = 16
#: Most verify-and-refine rounds before a tessellation is declared not to converge.
MAX_ROUNDS = 40
_MAX_GRID_POINTS = 4_000_000


# ---------------------------------------------------------------------------------------
# Grid refinement engine
# ---------------------------------------------------------------------------------------


def check_tolerance(tolerance: float, scale: float) -> float:
    """The tolerance as a float; ``ValueError`` unless positive and resolvable in float64
    on a model of size ``scale`` (at least ``1e-9 scale``)."""
    tol = float(tolerance)
    if not (np.isfinite(tol) and tol > 0.0):
        raise ValueError(f"tolerance must be a positive number of world units, got {tolerance!r}")
    if tol < _MIN_RELATIVE_TOLERANCE * scale:
        raise ValueError(
            f"tolerance {tol} is below what float64 can resolve on a model of size "
            f"{scale:.3g} (minimum {_MIN_RELATIVE_TOLERANCE * scale:.3g})"
        )
    return tol


def subdivide_lines(lines: np.ndarray, pieces) -> np.ndarray:
    """Split interval ``i`` of the sorted ``lines`` into ``pieces[i]`` equal parts."""
    q = np.maximum(np.asarray(pieces).astype(np.int64), 1)
    idx = np.repeat(np.arange(lines.size - 1), q)
    frac = (np.arange(idx.size) - np.repeat(np.cumsum(q) - q, q)) / np.repeat(q, q)
    inner = lines[idx] + frac * np.diff(lines)[idx]
    return np.concatenate([inner, lines[-1:]])


def _sample_table() -> tuple[np.ndarray, np.ndarray, list[tuple[tuple[int, int, int], ...]]]:
    """Verification samples of a grid cell: corner weights ``(15, 4)``, tags, triangles.

    Corners are ordered ``00, 10, 11, 01`` (``u`` first); the triangles are ``(00, 10, 11)``
    and ``(00, 11, 01)``.  The samples are the midpoints of the four cell edges (tag ``u``:
    an edge along ``u``; ``v``: along ``v``), of the diagonal (``d``, shared by both
    triangles) and the two centroids (``c``): where the error of a smooth surface against a
    small triangle peaks; and the quarter points of the four edges, where a rational
    surface's uneven parametrisation moves the peak (a planar NURBS of weights 0.375 - 2
    bulged 0.026 past a boundary edge whose midpoint was within 0.9 of a 0.02 tolerance).
    Each sample is measured against the triangle(s) it belongs to.
    """
    third = 1.0 / 3.0
    t1, t2 = (0, 1, 2), (0, 2, 3)
    rows = [
        ((0.5, 0.5, 0.0, 0.0), "u", (t1,)),  # 00-10
        ((0.0, 0.0, 0.5, 0.5), "u", (t2,)),  # 11-01
        ((0.0, 0.5, 0.5, 0.0), "v", (t1,)),  # 10-11
        ((0.5, 0.0, 0.0, 0.5), "v", (t2,)),  # 00-01
        ((0.5, 0.0, 0.5, 0.0), "d", (t1, t2)),  # 00-11
        ((third, third, third, 0.0), "c", (t1,)),  # centroid of (00, 10, 11)
        ((third, 0.0, third, third), "c", (t2,)),  # centroid of (00, 11, 01)
    ]
    for f in (0.25, 0.75):  # the quarter points of the edges
        g = 1.0 - f
        rows += [
            ((g, f, 0.0, 0.0), "u", (t1,)),  # 00-10
            ((0.0, 0.0, f, g), "u", (t2,)),  # 11-01
            ((0.0, g, f, 0.0), "v", (t1,)),  # 10-11
            ((g, 0.0, 0.0, f), "v", (t2,)),  # 00-01
        ]
    weights = np.array([w for w, _, _ in rows])
    tags = np.array([t for _, t, _ in rows])
    return weights, tags, [r for _, _, r in rows]


_SAMPLE_W, _SAMPLE_TAG, _SAMPLE_TRI = _sample_table()


def _grid_points(surface, u_lines, v_lines, derivs=False):
    """Surface (and partials) on the grid ``u_lines x v_lines``: ``(nu, nv, 3)`` arrays."""
    return surface.evaluate_grid(u_lines, v_lines, derivs)


def _dot(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return np.sum(x * y, axis=-1)


def _segment_distance(p, a, b):
    ab = b - a
    L = _dot(ab, ab)
    t = np.clip(np.divide(_dot(p - a, ab), L, out=np.zeros_like(L), where=L > 0), 0.0, 1.0)
    return np.linalg.norm(p - (a + t[..., None] * ab), axis=-1)


def _point_triangle_distance(p, a, b, c):
    """Distance from points ``p`` to triangles ``(a, b, c)`` (arrays ``(..., 3)``).

    The distance to the plane where the projection falls inside the triangle, else to the
    nearest edge; zero-area triangles (poles) reduce to their edges.
    """
    n = np.cross(b - a, c - a)
    nn = _dot(n, n)
    ap = p - a
    wc = np.divide(_dot(np.cross(b - a, ap), n), nn, out=np.full_like(nn, -1.0), where=nn > 0)
    wb = np.divide(_dot(np.cross(ap, c - a), n), nn, out=np.full_like(nn, -1.0), where=nn > 0)
    inside = (wb >= 0) & (wc >= 0) & (wb + wc <= 1)
    plane = np.abs(np.divide(_dot(ap, n), np.sqrt(nn), out=np.zeros_like(nn), where=nn > 0))
    edges = np.minimum(
        np.minimum(_segment_distance(p, a, b), _segment_distance(p, b, c)),
        _segment_distance(p, c, a),
    )
    return np.where(inside, plane, edges)


def _cell_errors(surface, u_lines, v_lines, threshold: float = 0.0) -> np.ndarray:
    """Distance from surface samples to the mesh near them, for every cell: ``(15, cu, cv)``.

    A sample at local cell coordinates ``(s, t)`` sits at ``u0 + s du``, ``v0 + t dv`` in
    every cell, so each sample kind is one tensor grid of the surface.  First the distance
    to the sample's own triangle is taken; where that exceeds ``threshold``, the sample is
    measured against the 18 triangles of the surrounding 3 x 3 cells as well (a surface
    whose parametrisation slides sideways, like a flat disc, lands in a neighbour).  Either
    way the value bounds the distance from the surface point to the mesh from above.
    """
    P = _grid_points(surface, u_lines, v_lines)
    corners = np.stack([P[:-1, :-1], P[1:, :-1], P[1:, 1:], P[:-1, 1:]])  # (4, cu, cv, 3)
    u0, du = u_lines[:-1], np.diff(u_lines)
    v0, dv = v_lines[:-1], np.diff(v_lines)
    err = np.empty((_SAMPLE_W.shape[0],) + corners.shape[1:3])
    samples = []
    for q, (w, tris) in enumerate(zip(_SAMPLE_W, _SAMPLE_TRI)):
        s, t = w[1] + w[2], w[2] + w[3]
        S = _grid_points(surface, u0 + s * du, v0 + t * dv)
        samples.append(S)
        err[q] = np.min(
            [_point_triangle_distance(S, *(corners[i] for i in tri)) for tri in tris], axis=0
        )
    q, i, j = np.nonzero(err > threshold)
    if q.size:
        cu, cv = corners.shape[1:3]
        S = np.stack(samples)[q, i, j]  # (n, 3)
        best = err[q, i, j]
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                ii, jj = np.clip(i + di, 0, cu - 1), np.clip(j + dj, 0, cv - 1)
                for tri in ((0, 1, 2), (0, 2, 3)):
                    a, b, c = (corners[k, ii, jj] for k in tri)
                    best = np.minimum(best, _point_triangle_distance(S, a, b, c))
        err[q, i, j] = best
    return err


# Second fundamental form samples of a cell, in local (s, t) coordinates: the centre and
# points just inside the corners (finite differences then never cross a knot line).
_CURVATURE_SAMPLES = ((0.5, 0.5), (0.02, 0.02), (0.98, 0.02), (0.98, 0.98), (0.02, 0.98))
_FD_STEP = 1e-3  # finite-difference step, as a fraction of the cell


def _curvature_terms(surface, u_lines, v_lines) -> tuple[np.ndarray, np.ndarray]:
    """Filip-type estimate of each cell's deviation from its triangles, split by direction.

    With ``L = P_uu.n``, ``M = P_uv.n``, ``N = P_vv.n`` (second fundamental form; only the
    normal part of the second derivatives moves the surface off its triangles) the
    deviation is about ``(δu² |L| + 2 δu δv |M| + δv² |N|) / 8``.  Returns
    ``a_u = δu² (|L| + |M|)`` and ``a_v = δv² (|N| + |M|)`` ``(cu, cv)``, maxima over
    ``_CURVATURE_SAMPLES``; the second derivatives are central differences of the analytic
    first derivatives inside the cell.
    """
    u0, du = u_lines[:-1], np.diff(u_lines)
    v0, dv = v_lines[:-1], np.diff(v_lines)
    hu, hv = _FD_STEP * du, _FD_STEP * dv
    a_u = np.zeros((du.size, dv.size))
    a_v = np.zeros_like(a_u)
    for s, t in _CURVATURE_SAMPLES:
        uq, vq = u0 + s * du, v0 + t * dv
        _, Pu, Pv = _grid_points(surface, uq, vq, derivs=True)
        n, _ = normalise_rows(np.cross(Pu, Pv))  # zero at degenerate points: no estimate
        _, Pu_p, _ = _grid_points(surface, uq + hu, vq, derivs=True)
        _, Pu_m, _ = _grid_points(surface, uq - hu, vq, derivs=True)
        _, Pu_vp, Pv_p = _grid_points(surface, uq, vq + hv, derivs=True)
        _, Pu_vm, Pv_m = _grid_points(surface, uq, vq - hv, derivs=True)
        L = np.abs(_dot(Pu_p - Pu_m, n)) / (2 * hu[:, None])
        M = np.abs(_dot(Pu_vp - Pu_vm, n)) / (2 * hv[None, :])
        N = np.abs(_dot(Pv_p - Pv_m, n)) / (2 * hv[None, :])
        a_u = np.maximum(a_u, du[:, None] ** 2 * (L + M))
        a_v = np.maximum(a_v, dv[None, :] ** 2 * (N + M))
    return a_u, a_v


def curvature_lines(surface, tol, bu, bv, ku: int, kv: int) -> tuple[np.ndarray, np.ndarray]:
    """Parameter lines, uniform within each knot span, from the sampled curvature bound.

    For surfaces without an a priori bound (rational ones, tubes): starting from
    ``max(2, k - 1)`` segments per span, the second fundamental form is sampled in every
    cell (:func:`_curvature_terms`) and each span gets
    ``ceil(length * sqrt(max(|L| + |M|) / (4 * 0.9 tol)))`` segments in ``u`` (likewise in
    ``v``), so that ``(δu² (|L| + |M|) + δv² (|N| + |M|)) / 8 <= 0.9 tol``.  Denser grids
    sample the curvature more densely, so this repeats until no span asks for more.
    """
    t = _VERIFY_MARGIN * tol
    cu = np.full(bu.size - 1, max(2, ku - 1), dtype=np.int64)
    cv = np.full(bv.size - 1, max(2, kv - 1), dtype=np.int64)
    for _ in range(MAX_ROUNDS):
        u_lines, v_lines = subdivide_lines(bu, cu), subdivide_lines(bv, cv)
        check_grid_size(u_lines, v_lines)
        a_u, a_v = _curvature_terms(surface, u_lines, v_lines)
        new_cu = np.maximum(cu, _span_counts(u_lines, bu, a_u.max(axis=1), t))
        new_cv = np.maximum(cv, _span_counts(v_lines, bv, a_v.max(axis=0), t))
        if np.array_equal(new_cu, cu) and np.array_equal(new_cv, cv):
            return u_lines, v_lines
        cu, cv = new_cu, new_cv
    raise RuntimeError("curvature-based tessellation density did not settle")


def _span_counts(lines: np.ndarray, breaks: np.ndarray, a: np.ndarray, tol: float) -> np.ndarray:
    """Segments per span so that every interval ``i`` of the span has ``δ² K <= 4 tol``,
    with ``K = a_i / δ_i²`` the curvature sampled on the current interval."""
    d = np.diff(lines)
    span = np.clip(np.searchsorted(breaks, lines[:-1], side="right") - 1, 0, breaks.size - 2)
    K = np.zeros(breaks.size - 1)
    np.maximum.at(K, span, a / (d * d))
    return np.ceil(np.diff(breaks) * np.sqrt(K / (4.0 * tol))).astype(np.int64)


def refine_step(surface, u_lines, v_lines, tol):
    """Verify one grid; return ``(u_lines, v_lines, passed)`` with failing intervals split.

    A cell fails when one of its surface samples lies farther than ``0.9 tol`` from the
    mesh (:func:`_cell_errors`).
    """
    tol = _VERIFY_MARGIN * tol
    err = _cell_errors(surface, u_lines, v_lines, threshold=tol)
    e_all = err.max(axis=0)
    fail = e_all > tol
    if not fail.any():
        return u_lines, v_lines, True
    e_u = err[_SAMPLE_TAG == "u"].max(axis=0)
    e_v = err[_SAMPLE_TAG == "v"].max(axis=0)
    e_edge = np.maximum(e_u, e_v)
    twist = e_edge < 0.25 * e_all  # error sits on the diagonal / inside: refine both ways
    split_u = fail & (twist | (e_u >= 0.5 * e_edge))
    split_v = fail & (twist | (e_v >= 0.5 * e_edge))
    q = np.clip(np.ceil(np.sqrt(_SPLIT_SAFETY * e_all / tol)), 2, _MAX_SPLIT).astype(np.int64)
    qu = np.where(split_u, q, 1).max(axis=1)
    qv = np.where(split_v, q, 1).max(axis=0)
    return subdivide_lines(u_lines, qu), subdivide_lines(v_lines, qv), False


def check_grid_size(u_lines, v_lines, others: int = 0) -> None:
    """``RuntimeError`` when the grid ``u_lines x v_lines`` (plus ``others`` grid points of
    the object's other pieces, e.g. the other patches of a patch set) exceeds the size
    limit."""
    if u_lines.size * v_lines.size + others > _MAX_GRID_POINTS:
        what = f"{u_lines.size} x {v_lines.size}" + (
            f" and {others} in the other patches" if others else ""
        )
        raise RuntimeError(
            f"tessellation needs more than {_MAX_GRID_POINTS} grid points ({what}); "
            "raise the tolerance"
        )


def adaptive_lines(surface, u_lines, v_lines, tol):
    """Refine the grid of one surface until every cell is within ``tol``."""
    for _ in range(MAX_ROUNDS):
        check_grid_size(u_lines, v_lines)
        u_lines, v_lines, ok = refine_step(surface, u_lines, v_lines, tol)
        if ok:
            return u_lines, v_lines
    raise RuntimeError("tessellation did not converge; the surface may not be continuous")


# ---------------------------------------------------------------------------------------
# Mesh assembly
# ---------------------------------------------------------------------------------------


def normalise_rows(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit vectors along the last axis (zero rows stay zero) and the original lengths."""
    length = np.linalg.norm(n, axis=-1)
    safe = np.where(length > 0, length, 1.0)
    return n / safe[..., None], length


def grid_mesh(surface, u_lines, v_lines, scale: float) -> list[Mesh]:
    """Triangulated grid of one surface, one block per smooth piece between crease lines.

    Every knot line where the surface may be only C0 (see ``creases``) is a block boundary;
    the vertices on it appear in both blocks with the same position and the normal of
    their own side (the partial derivatives are taken a step ``_CREASE_STEP`` inside).
    """
    cu, cv = surface.creases()
    (u0, u1), (v0, v1) = surface.u_range, surface.v_range
    meshes = []
    for ui in _blocks(u_lines, cu):
        for vi in _blocks(v_lines, cv):
            ul, vl = u_lines[ui[0] : ui[1] + 1], v_lines[vi[0] : vi[1] + 1]
            ud = _inset(ul, ui, u_lines.size, _CREASE_STEP * (u1 - u0))
            vd = _inset(vl, vi, v_lines.size, _CREASE_STEP * (v1 - v0))
            meshes.append(_block_mesh(surface, ul, vl, ud, vd, scale))
    return meshes


def _blocks(lines: np.ndarray, creases: np.ndarray) -> list[tuple[int, int]]:
    """Index ranges ``(first, last)`` of ``lines`` between consecutive crease values."""
    on_crease = np.nonzero(np.isin(lines, creases))[0]
    cuts = [0] + [int(i) for i in on_crease if 0 < i < lines.size - 1]
    cuts.append(lines.size - 1)
    return list(itertools.pairwise(cuts))


def _inset(block: np.ndarray, idx: tuple[int, int], n_lines: int, step: float) -> np.ndarray:
    """Block lines with the ends that sit on a crease moved ``step`` into the block."""
    out = block.copy()
    if idx[0] > 0:
        out[0] += step
    if idx[1] < n_lines - 1:
        out[-1] -= step
    return out


def _block_mesh(surface, ul, vl, ud, vd, scale) -> Mesh:
    P = _grid_points(surface, ul, vl).reshape(-1, 3)
    _, Pu, Pv = (a.reshape(-1, 3) for a in _grid_points(surface, ud, vd, derivs=True))
    normals, length = normalise_rows(np.cross(Pu, Pv))
    bad = ~(length > _DEGENERATE_NORMAL * scale * scale)
    if bad.any():
        U, V = (g.ravel() for g in np.meshgrid(ud, vd, indexing="ij"))
        normals[bad] = _nearby_normals(surface, U[bad], V[bad], scale)
    nu, nv = ul.size, vl.size
    idx = np.arange(nu * nv, dtype=np.int64).reshape(nu, nv)
    a, b, c, d = idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]
    faces = np.concatenate(
        [np.stack([a, b, c], axis=-1).reshape(-1, 3), np.stack([a, c, d], axis=-1).reshape(-1, 3)]
    )
    return P, faces, normals


def _nearby_normals(surface, u, v, scale) -> np.ndarray:
    """Normals at degenerate points from evaluations a small step towards the domain middle."""
    (u0, u1), (v0, v1) = surface.u_range, surface.v_range
    su = np.where(u < 0.5 * (u0 + u1), 1.0, -1.0)
    sv = np.where(v < 0.5 * (v0 + v1), 1.0, -1.0)
    out = np.zeros((u.size, 3))
    todo = np.ones(u.size, dtype=bool)
    for step in _NORMAL_NUDGES:
        if not todo.any():
            break
        _, Pu, Pv = surface.evaluate(
            u[todo] + su[todo] * step * (u1 - u0),
            v[todo] + sv[todo] * step * (v1 - v0),
            derivs=True,
        )
        n, length = normalise_rows(np.cross(Pu, Pv))
        good = length > _DEGENERATE_NORMAL * scale * scale
        where = np.nonzero(todo)[0]
        out[where[good]] = n[good]
        todo[where[good]] = False
    # A surface without any regular point nearby (collapsed to a curve or a point) has no
    # normal at all; give it a fixed unit vector rather than NaN.
    out[todo] = (0.0, 0.0, 1.0)
    return out


def weld(meshes: list[Mesh], scale: float) -> Mesh:
    """Concatenate meshes, snap coincident vertices, merge equal (position, normal) pairs,
    drop zero-area triangles and unused vertices."""
    offsets = np.cumsum([0] + [m[0].shape[0] for m in meshes])
    V = np.concatenate([m[0] for m in meshes])
    F = np.concatenate([m[1] + o for m, o in zip(meshes, offsets)])
    N = np.concatenate([m[2] for m in meshes])
    key = np.round(V / (SNAP * scale)).astype(np.int64)
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    V = V[first][inverse.reshape(-1)]
    full = np.concatenate([key, np.round(N / _NORMAL_MERGE).astype(np.int64)], axis=1)
    _, first, inverse = np.unique(full, axis=0, return_index=True, return_inverse=True)
    V, N, F = V[first], N[first], inverse.reshape(-1)[F]
    e1, e2 = V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]
    area2 = np.linalg.norm(np.cross(e1, e2), axis=1)
    F = F[area2 > _ZERO_AREA * scale * scale]
    used, F = np.unique(F, return_inverse=True)
    F = F.reshape(-1, 3).astype(np.int64)
    N, _ = normalise_rows(N[used])
    return np.ascontiguousarray(V[used], dtype=np.float64), F, np.ascontiguousarray(N)


def scale_of(points: np.ndarray) -> float:
    """Size of a model: the diagonal of the bounding box of ``points`` (``(..., 3)``)."""
    pts = points.reshape(-1, 3)
    return max(float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0))), 1e-300)
