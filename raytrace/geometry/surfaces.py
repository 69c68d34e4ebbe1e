"""Curved surfaces tessellated into triangle meshes at a user tolerance.

Every public builder returns ``(vertices, faces, normals)`` in object space:

* ``vertices`` ``(n, 3)`` float64, in the units of the control points;
* ``faces`` ``(m, 3)`` int64 vertex indices, wound counter-clockwise when seen from the side
  the normals point to;
* ``normals`` ``(n, 3)`` float64 unit normals ``normalize(dP/du x dP/dv)`` from the analytic
  partial derivatives of the surface (never NaN, see *degenerate points*).

``tolerance`` is in world (= object) units: the largest distance allowed between the
surface and its triangles.

Surfaces
--------
All surfaces here are maps ``P(u, v)`` of a parameter rectangle.  Bicubic Bézier patches,
B-spline / NURBS surfaces and surfaces of revolution are *tensor products* (course notes
``000_b2c7cbdf8a9ae189.txt``, "Curve Generation", with ``ERRATA.md``; the curve maths is
in :mod:`raytrace.geometry.curves`)::

    P(u, v) = sum_i sum_j w_ij N_i(u) M_j(v) P_ij / sum_i sum_j w_ij N_i(u) M_j(v)

with Bernstein or Cox–de Boor bases ``N``, ``M`` (``w = 1`` when not rational).  Arrays of
control points are indexed ``ctrl[i, j]`` with ``i`` along ``u`` and ``j`` along ``v``.

* :func:`bezier_patches` — any number of Bézier patches (bicubic: ``(p, 4, 4, 3)``), e.g.
  the Utah teapot read by :func:`load_bpt`.
* :func:`bspline_surface` — B-spline or NURBS surface of orders ``ku``, ``kv``.
* :func:`lathe` — surface of revolution of an ``(r, z)`` profile about the z axis.  The
  profile (Bézier or B-spline, optionally rational) is multiplied with the exact NURBS
  circle, ``P_ji = (r_i c_j, z_i)``, ``w_ji = w_i ω_j``: every parallel is an exact circle.
  ``u`` runs around the axis, ``v`` along the profile, so the normals point to the *right*
  of the profile's direction of travel in the ``(r, z)`` half-plane (outward for a profile
  drawn from bottom to top).
* :func:`sweep` — a tube of radius ``R`` around a 3-D path ``C(s)``:
  ``P(θ, s) = C(s) + R (cos θ r(s) + sin θ b(s))`` with ``(t, r, b)`` a rotation-minimising
  frame, computed by the double reflection method (Wang, Jüttler, Zheng & Liu, "Computation
  of rotation minimizing frames", ACM TOG 27(1), 2008) so that the tube does not twist.

Tessellation: bound, then verify and refine
-------------------------------------------
The surface is sampled on a tensor grid of parameter lines (every knot is a line, so each
grid cell is one polynomial/rational piece) and every grid cell becomes the two triangles
``(00, 10, 11)`` and ``(00, 11, 01)``.  For a polynomial surface the density is first chosen
from the interpolation bound of Filip, Magedson & Markot ("Surface algorithms using bounds
on derivatives", CAGD 3, 1986): on a cell of size ``δu x δv``

    |P - L| <= (δu² M_uu + 2 δu δv M_uv + δv² M_vv) / 8
            <= (δu² (M_uu + M_uv) + δv² (M_vv + M_uv)) / 8,

where ``M_xy`` bounds ``|∂²P/∂x∂y|`` on the cell (``L`` is the triangle's linear
interpolation, so this also bounds the distance between surface and mesh both ways).  The
bounds come from the convex-hull property of the second-derivative control nets
(``k(k-1)`` times second differences for a Bézier patch, the B-spline derivative nets of
:func:`~raytrace.geometry.curves.bspline_derivative_ctrl` for B-splines), taken per knot
span, and each span gets ``ceil(length * sqrt((M_uu + M_uv) / (4 tol)))`` segments.
Rational surfaces and tubes have no such a priori bound; for them the same bound is used
with the *normal* part of the second derivatives (the second fundamental form
``L = P_uu.n``, ``M = P_uv.n``, ``N = P_vv.n``: the tangential part only slides points
along the surface), sampled inside every cell by finite differences of the analytic first
derivatives.  Starting from ``max(2, k - 1)`` segments per knot span, each span gets the
density its sampled curvature asks for, and this repeats on the denser grid until no span
asks for more.

Then the grid is **verified** by measurement: the surface is evaluated at 7 points per cell
(the parameter images of the midpoints of the cell's edges and diagonal and of the two
triangles' centroids) and the distance of each surface point to its own triangle is
computed exactly; where that is too large the point is also measured against the 18
triangles of the neighbouring cells (a parametrisation can slide sideways: on a flat disc
every surface point lies on the mesh, just not in "its" triangle).  Each value is an upper
bound of the distance from that surface point to the mesh.  Cells above ``0.9 tol`` (a
margin for maxima between samples) split their ``u`` and/or ``v`` interval (the direction
whose edge midpoints carry the error; both when it sits on the diagonal or inside) into
``ceil(sqrt(1.1 err / (0.9 tol)))`` pieces, since the error falls like the square of the
cell size, and the check repeats until every cell passes.  Splitting whole parameter
intervals keeps the grid conforming (no T-junctions).

Bézier patches that share an edge (same control points along it, in either direction) are
made to share the parameter lines across that edge (a union–find over the patches' ``u``
and ``v`` line sets), so adjacent patches meet vertex to vertex without cracks; vertices of
different patches that coincide are snapped to identical coordinates.

Degenerate points
-----------------
Where ``dP/du x dP/dv`` vanishes — a pole where a whole patch edge collapses to one point
(the teapot's lid knob and bottom), the point where a lathe profile touches the axis, a
cusp — the normal is taken from the surface evaluated a small parameter step (1e-7 of the
domain, then larger if needed) towards the middle of the domain, which is the limit normal
along that parameter line up to O(step).  Triangles of zero area at such points are dropped.

Creases
-------
Inner knots of multiplicity ``>= k - 1`` (a polyline profile's corners, a tube along a
path with a kink) may make the surface only ``C0``.  The grid is cut into blocks at those
lines; a vertex on a crease exists once per side, at the same position, each with the
normal of its own side, so smooth shading does not round the edge off.  (Where the
surface is in fact tangent-continuous there, as at the knots of the NURBS circle, the two
normals agree and the copies are merged again.)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from raytrace.geometry import curves
from raytrace.geometry.curves import _basis_with_derivative, _clamp_to_range  # noqa: PLC2701

__all__ = [
    "TEAPOT_BPT",
    "bezier_patches",
    "load_bpt",
    "teapot_patches",
    "bspline_surface",
    "lathe",
    "sweep",
    "rotation_minimising_frames",
]

Mesh = tuple[np.ndarray, np.ndarray, np.ndarray]

#: The Utah teapot shipped with the project (classic 32-patch, 306-vertex table).
TEAPOT_BPT = Path(__file__).resolve().parents[2] / "scenes" / "data" / "teapot.bpt"

# --- named tolerances -------------------------------------------------------------------
# |dP/du x dP/dv| below this times scale^2 marks a degenerate point (poles give ~1e-16).
_DEGENERATE_NORMAL = 1e-12
# Parameter steps (fractions of the domain) tried, in order, to find a normal near a
# degenerate point: small enough that the normal is the limit to ~1e-7.
_NORMAL_NUDGES = (1e-7, 1e-5, 1e-3)
# Vertices closer than this times the model size are snapped to identical coordinates
# (shared patch edges and closed seams evaluate to the same point up to round-off).
_SNAP = 1e-9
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
_MAX_ROUNDS = 40
_MAX_GRID_POINTS = 4_000_000
# Points evaluated per block (keeps temporaries small).
_EVAL_BLOCK = 1 << 16
# Double-reflection frames are precomputed at this many samples per path span (at least
# _RMF_MIN_SAMPLES in all); the frame between samples is one more reflection step.
_RMF_SAMPLES_PER_SPAN = 64
_RMF_MIN_SAMPLES = 256


# ---------------------------------------------------------------------------------------
# Surfaces as evaluators
# ---------------------------------------------------------------------------------------


@dataclass
class _TensorSurface:
    """Tensor-product B-spline / NURBS surface (a Bézier patch is the one-span case)."""

    ctrl: np.ndarray  # (nu, nv, 3)
    ku: int
    kv: int
    knots_u: np.ndarray  # (nu + ku,)
    knots_v: np.ndarray  # (nv + kv,)
    weights: np.ndarray | None = None  # (nu, nv) positive, or None
    _hom: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        nu, nv, _ = self.ctrl.shape
        if self.weights is None:
            hom = self.ctrl
        else:
            hom = np.concatenate([self.ctrl * self.weights[..., None], self.weights[..., None]], axis=2)
        self._hom = np.ascontiguousarray(hom).reshape(nu, -1)

    @property
    def u_range(self) -> tuple[float, float]:
        return float(self.knots_u[self.ku - 1]), float(self.knots_u[self.ctrl.shape[0]])

    @property
    def v_range(self) -> tuple[float, float]:
        return float(self.knots_v[self.kv - 1]), float(self.knots_v[self.ctrl.shape[1]])

    def creases(self) -> tuple[np.ndarray, np.ndarray]:
        """Inner knot values of multiplicity >= k - 1, where the surface may be only C0."""
        return (_crease_knots(self.knots_u, self.ku, *self.u_range),
                _crease_knots(self.knots_v, self.kv, *self.v_range))

    def breaks(self) -> tuple[np.ndarray, np.ndarray]:
        """Distinct knot values inside the valid ranges (the polynomial pieces' edges)."""
        return _inner_breaks(self.knots_u, *self.u_range), _inner_breaks(self.knots_v, *self.v_range)

    def evaluate(self, u, v, derivs: bool = False):
        """Points ``(m, 3)`` (and ``dP/du``, ``dP/dv`` ``(m, 3)``) at parameters ``u, v`` ``(m,)``."""
        u = np.asarray(u, dtype=np.float64).ravel()
        v = np.asarray(v, dtype=np.float64).ravel()
        outs = [self._evaluate_block(u[s : s + _EVAL_BLOCK], v[s : s + _EVAL_BLOCK], derivs)
                for s in range(0, max(u.size, 1), _EVAL_BLOCK)]
        if not derivs:
            return np.concatenate(outs, axis=0)
        return tuple(np.concatenate([o[c] for o in outs], axis=0) for c in range(3))

    def _basis(self, u, v):
        Nu, dNu = _basis_with_derivative(self.knots_u, self.ku, _clamp_to_range(self.knots_u, self.ku, u))
        Nv, dNv = _basis_with_derivative(self.knots_v, self.kv, _clamp_to_range(self.knots_v, self.kv, v))
        return Nu, dNu, Nv, dNv

    def evaluate_grid(self, u, v, derivs: bool = False):
        """Points ``(a, b, 3)`` (and partials) on the tensor grid ``u (a,) x v (b,)``.

        The basis is evaluated once per grid line and contracted with the control net:
        ``S = N(u) . H . M(v)^T`` per homogeneous coordinate.
        """
        u = np.asarray(u, dtype=np.float64).ravel()
        v = np.asarray(v, dtype=np.float64).ravel()
        Nu, dNu, Nv, dNv = self._basis(u, v)
        H = self._hom.reshape(self.ctrl.shape[0], self.ctrl.shape[1], -1)
        A = np.tensordot(Nu, H, axes=(1, 0))  # (a, nv, c)
        S = np.einsum("ajc,bj->abc", A, Nv, optimize=True)
        if not derivs:
            return S if self.weights is None else S[..., :3] / S[..., 3:]
        Su = np.einsum("ajc,bj->abc", np.tensordot(dNu, H, axes=(1, 0)), Nv, optimize=True)
        Sv = np.einsum("ajc,bj->abc", A, dNv, optimize=True)
        if self.weights is None:
            return S, Su, Sv
        w = S[..., 3:]
        P = S[..., :3] / w
        return P, (Su[..., :3] - Su[..., 3:] * P) / w, (Sv[..., :3] - Sv[..., 3:] * P) / w

    def _evaluate_block(self, u, v, derivs):
        nv = self.ctrl.shape[1]
        Nu, dNu, Nv, dNv = self._basis(u, v)
        A = (Nu @ self._hom).reshape(u.size, nv, -1)
        S = np.einsum("mjc,mj->mc", A, Nv)
        if not derivs:
            return S if self.weights is None else S[:, :3] / S[:, 3:]
        Su = np.einsum("mjc,mj->mc", (dNu @ self._hom).reshape(u.size, nv, -1), Nv)
        Sv = np.einsum("mjc,mj->mc", A, dNv)
        if self.weights is None:
            return S, Su, Sv
        w = S[:, 3:]
        P = S[:, :3] / w
        return P, (Su[:, :3] - Su[:, 3:] * P) / w, (Sv[:, :3] - Sv[:, 3:] * P) / w


def _inner_breaks(knots: np.ndarray, lo: float, hi: float) -> np.ndarray:
    t = np.unique(knots)
    return t[(t >= lo) & (t <= hi)]


def _crease_knots(knots: np.ndarray, k: int, lo: float, hi: float) -> np.ndarray:
    values, counts = np.unique(knots, return_counts=True)
    return values[(values > lo) & (values < hi) & (counts >= k - 1)]


# ---------------------------------------------------------------------------------------
# Grid refinement engine
# ---------------------------------------------------------------------------------------


def _check_tolerance(tolerance: float, scale: float) -> float:
    tol = float(tolerance)
    if not (np.isfinite(tol) and tol > 0.0):
        raise ValueError(f"tolerance must be a positive number of world units, got {tolerance!r}")
    if tol < _MIN_RELATIVE_TOLERANCE * scale:
        raise ValueError(
            f"tolerance {tol} is below what float64 can resolve on a model of size {scale:.3g} "
            f"(minimum {_MIN_RELATIVE_TOLERANCE * scale:.3g})"
        )
    return tol


def _subdivide_lines(lines: np.ndarray, pieces: np.ndarray) -> np.ndarray:
    """Split interval ``i`` of the sorted ``lines`` into ``pieces[i]`` equal parts."""
    q = np.maximum(pieces.astype(np.int64), 1)
    idx = np.repeat(np.arange(lines.size - 1), q)
    frac = (np.arange(idx.size) - np.repeat(np.cumsum(q) - q, q)) / np.repeat(q, q)
    inner = lines[idx] + frac * np.diff(lines)[idx]
    return np.concatenate([inner, lines[-1:]])


def _lines_from_counts(breaks: np.ndarray, counts) -> np.ndarray:
    return _subdivide_lines(breaks, np.asarray(counts))


def _sample_table() -> tuple[np.ndarray, np.ndarray, list[tuple[tuple[int, int, int], ...]]]:
    """Verification samples of a grid cell: corner weights ``(7, 4)``, tags, triangles.

    Corners are ordered ``00, 10, 11, 01`` (``u`` first); the triangles are ``(00, 10, 11)``
    and ``(00, 11, 01)``.  The samples are the midpoints of the four cell edges (tag ``u``:
    an edge along ``u``; ``v``: along ``v``), of the diagonal (``d``, shared by both
    triangles) and the two centroids (``c``): where the error of a smooth surface against a
    small triangle peaks.  Each sample is measured against the triangle(s) it belongs to.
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
    return np.array([w for w, _, _ in rows]), np.array([t for _, t, _ in rows]), [r for _, _, r in rows]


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
    edges = np.minimum(np.minimum(_segment_distance(p, a, b), _segment_distance(p, b, c)),
                       _segment_distance(p, c, a))
    return np.where(inside, plane, edges)


def _cell_errors(surface, u_lines, v_lines, threshold: float = 0.0) -> np.ndarray:
    """Distance from surface samples to the mesh near them, for every cell: ``(7, cu, cv)``.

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
        err[q] = np.min([_point_triangle_distance(S, *(corners[i] for i in tri)) for tri in tris], axis=0)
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
        n, _ = _normalise_rows(np.cross(Pu, Pv))  # zero at degenerate points: no estimate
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


def _curvature_lines(surface, tol, bu, bv, ku: int, kv: int) -> tuple[np.ndarray, np.ndarray]:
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
    for _ in range(_MAX_ROUNDS):
        u_lines, v_lines = _lines_from_counts(bu, cu), _lines_from_counts(bv, cv)
        _check_grid_size(u_lines, v_lines)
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


def _refine_step(surface, u_lines, v_lines, tol):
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
    return _subdivide_lines(u_lines, qu), _subdivide_lines(v_lines, qv), False


def _check_grid_size(u_lines, v_lines) -> None:
    if u_lines.size * v_lines.size > _MAX_GRID_POINTS:
        raise RuntimeError(
            f"tessellation needs more than {_MAX_GRID_POINTS} grid points "
            f"({u_lines.size} x {v_lines.size}); raise the tolerance"
        )


def _adaptive_lines(surface, u_lines, v_lines, tol):
    """Refine the grid of one surface until every cell is within ``tol``."""
    for _ in range(_MAX_ROUNDS):
        _check_grid_size(u_lines, v_lines)
        u_lines, v_lines, ok = _refine_step(surface, u_lines, v_lines, tol)
        if ok:
            return u_lines, v_lines
    raise RuntimeError("tessellation did not converge; the surface may not be continuous")


# ---------------------------------------------------------------------------------------
# Initial densities from derivative bounds (polynomial surfaces)
# ---------------------------------------------------------------------------------------


def _diff_net(P: np.ndarray, k: int, t: np.ndarray, axis: int):
    """Control net of ``∂P/∂(axis)`` of a B-spline net: order ``k - 1``, knots ``t[1:-1]``."""
    P = np.moveaxis(P, axis, 0)
    n = P.shape[0]
    if k < 2:
        Q = np.zeros((n - 1,) + P.shape[1:])
    else:
        i = np.arange(n - 1)
        den = t[i + k] - t[i + 1]
        sc = np.divide(float(k - 1), den, out=np.zeros(n - 1), where=den != 0)
        Q = sc.reshape((-1,) + (1,) * (P.ndim - 1)) * np.diff(P, axis=0)
    return np.moveaxis(Q, 0, axis)


def _span_indices(t: np.ndarray, k: int, n: int) -> np.ndarray:
    j = np.arange(k - 1, n)
    return j[t[j + 1] > t[j]]


def _block_max(norms: np.ndarray, rows: tuple[int, int], cols: tuple[int, int]) -> float:
    r0, r1 = max(rows[0], 0), rows[1]
    c0, c1 = max(cols[0], 0), cols[1]
    if r1 < r0 or c1 < c0:
        return 0.0
    return float(norms[r0 : r1 + 1, c0 : c1 + 1].max())


def _bound_lines(s: _TensorSurface, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Initial parameter lines of a polynomial surface from the Filip–Magedson–Markot bound."""
    ctrl, ku, kv, tu, tv = s.ctrl, s.ku, s.kv, s.knots_u, s.knots_v
    nu, nv = ctrl.shape[:2]
    Qu = _diff_net(ctrl, ku, tu, 0)
    Qv = _diff_net(ctrl, kv, tv, 1)
    Quu = np.linalg.norm(_diff_net(Qu, ku - 1, tu[1:-1], 0), axis=-1)
    Quv = np.linalg.norm(_diff_net(Qu, kv, tv, 1), axis=-1)
    Qvv = np.linalg.norm(_diff_net(Qv, kv - 1, tv[1:-1], 1), axis=-1)
    spans_u = _span_indices(tu, ku, nu)
    spans_v = _span_indices(tv, kv, nv)
    need_u = np.ones(spans_u.size, dtype=np.int64)
    need_v = np.ones(spans_v.size, dtype=np.int64)
    for a, j in enumerate(spans_u):
        for b, l in enumerate(spans_v):
            muu = _block_max(Quu, (j - ku + 1, j - 2), (l - kv + 1, l))
            muv = _block_max(Quv, (j - ku + 1, j - 1), (l - kv + 1, l - 1))
            mvv = _block_max(Qvv, (j - ku + 1, j), (l - kv + 1, l - 2))
            lu, lv = tu[j + 1] - tu[j], tv[l + 1] - tv[l]
            need_u[a] = max(need_u[a], math.ceil(lu * math.sqrt((muu + muv) / (4.0 * tol))))
            need_v[b] = max(need_v[b], math.ceil(lv * math.sqrt((mvv + muv) / (4.0 * tol))))
    bu, bv = s.breaks()
    return _lines_from_counts(bu, need_u), _lines_from_counts(bv, need_v)


# ---------------------------------------------------------------------------------------
# Mesh assembly
# ---------------------------------------------------------------------------------------


def _normalise_rows(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    length = np.linalg.norm(n, axis=-1)
    safe = np.where(length > 0, length, 1.0)
    return n / safe[..., None], length


def _grid_mesh(surface, u_lines, v_lines, scale: float) -> list[Mesh]:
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
            ul, vl = u_lines[ui[0]: ui[1] + 1], v_lines[vi[0]: vi[1] + 1]
            ud = _inset(ul, ui, u_lines.size, _CREASE_STEP * (u1 - u0))
            vd = _inset(vl, vi, v_lines.size, _CREASE_STEP * (v1 - v0))
            meshes.append(_block_mesh(surface, ul, vl, ud, vd, scale))
    return meshes


def _blocks(lines: np.ndarray, creases: np.ndarray) -> list[tuple[int, int]]:
    """Index ranges ``(first, last)`` of ``lines`` between consecutive crease values."""
    cuts = [0] + [int(i) for i in np.nonzero(np.isin(lines, creases))[0] if 0 < i < lines.size - 1]
    cuts.append(lines.size - 1)
    return list(zip(cuts[:-1], cuts[1:]))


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
    normals, length = _normalise_rows(np.cross(Pu, Pv))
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
        _, Pu, Pv = surface.evaluate(u[todo] + su[todo] * step * (u1 - u0),
                                     v[todo] + sv[todo] * step * (v1 - v0), derivs=True)
        n, length = _normalise_rows(np.cross(Pu, Pv))
        good = length > _DEGENERATE_NORMAL * scale * scale
        where = np.nonzero(todo)[0]
        out[where[good]] = n[good]
        todo[where[good]] = False
    # A surface without any regular point nearby (collapsed to a curve or a point) has no
    # normal at all; give it a fixed unit vector rather than NaN.
    out[todo] = (0.0, 0.0, 1.0)
    return out


def _weld(meshes: list[Mesh], scale: float) -> Mesh:
    """Concatenate meshes, snap coincident vertices, merge equal (position, normal) pairs,
    drop zero-area triangles and unused vertices."""
    offsets = np.cumsum([0] + [m[0].shape[0] for m in meshes])
    V = np.concatenate([m[0] for m in meshes])
    F = np.concatenate([m[1] + o for m, o in zip(meshes, offsets)])
    N = np.concatenate([m[2] for m in meshes])
    key = np.round(V / (_SNAP * scale)).astype(np.int64)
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
    N, _ = _normalise_rows(N[used])
    return np.ascontiguousarray(V[used], dtype=np.float64), F, np.ascontiguousarray(N)


def _scale_of(points: np.ndarray) -> float:
    pts = points.reshape(-1, 3)
    return max(float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0))), 1e-300)


# ---------------------------------------------------------------------------------------
# Bézier patches
# ---------------------------------------------------------------------------------------


class _LineClasses:
    """Union–find with parity over the patches' ``u``/``v`` line sets.

    Variable ``2p`` is patch ``p``'s set of ``u`` lines, ``2p + 1`` its ``v`` lines.  Two
    variables joined with parity 1 are mirror images (``s -> 1 - s``); a class that would
    need both parities is made symmetric.
    """

    def __init__(self, n: int) -> None:
        self.parent = list(range(n))
        self.parity = [0] * n
        self.conflict = [False] * n

    def find(self, x: int) -> tuple[int, int]:
        p = 0
        path = []
        while self.parent[x] != x:
            path.append(x)
            p ^= self.parity[x]
            x = self.parent[x]
        root, acc = x, p
        for y in path:  # path compression
            nxt = acc ^ self.parity[y]
            self.parent[y], self.parity[y] = root, acc
            acc = nxt
        return root, p

    def union(self, a: int, b: int, parity: int) -> None:
        ra, pa = self.find(a)
        rb, pb = self.find(b)
        if ra == rb:
            if pa ^ pb != parity:
                self.conflict[ra] = True
            return
        self.parent[rb], self.parity[rb] = ra, pa ^ pb ^ parity
        self.conflict[ra] = self.conflict[ra] or self.conflict[rb]

    def unify(self, lines: list[np.ndarray]) -> list[np.ndarray]:
        """Give every variable of a class the union of the class's lines (in its own sense)."""
        members: dict[int, list[tuple[int, int]]] = {}
        for x in range(len(lines)):
            r, p = self.find(x)
            members.setdefault(r, []).append((x, p))
        out = list(lines)
        for r, group in members.items():
            if len(group) == 1 and not self.conflict[r]:
                continue
            merged = np.concatenate([_mirror(lines[x], p) for x, p in group])
            if self.conflict[r]:
                merged = np.concatenate([merged, 1.0 - merged])
            merged = _unique_lines(merged)
            for x, p in group:
                out[x] = _mirror(merged, p)
        return out


def _mirror(lines: np.ndarray, parity: int) -> np.ndarray:
    return (1.0 - lines[::-1]) if parity else lines


def _unique_lines(values: np.ndarray) -> np.ndarray:
    v = np.sort(values)
    keep = np.concatenate([[True], np.diff(v) > 1e-12])
    v = v[keep]
    v[0], v[-1] = 0.0, 1.0
    return v


def _shared_edge_classes(patches: np.ndarray, scale: float) -> _LineClasses:
    classes = _LineClasses(2 * patches.shape[0])
    seen: dict[tuple, list[tuple[int, bool]]] = {}
    for p, P in enumerate(patches):
        for edge, var in ((P[:, 0], 2 * p), (P[:, -1], 2 * p), (P[0, :], 2 * p + 1), (P[-1, :], 2 * p + 1)):
            q = np.round(edge / (_SNAP * scale)).astype(np.int64)
            if np.all(q == q[0]):
                continue  # collapsed edge (pole): no neighbour to match
            fwd, rev = tuple(q.ravel()), tuple(q[::-1].ravel())
            canon = min(fwd, rev)
            seen.setdefault(canon, []).append((var, canon != fwd))
    for entries in seen.values():
        v0, f0 = entries[0]
        for v1, f1 in entries[1:]:
            classes.union(v0, v1, int(f0 != f1))
    return classes


def bezier_patches(patches, tolerance: float = 1e-3) -> Mesh:
    """Tessellate Bézier patches (bicubic: ``(p, 4, 4, 3)``) into one triangle mesh.

    Parameters
    ----------
    patches : (p, a, b, 3) array_like
        ``patches[q, i, j]`` is control point ``P_ij`` of patch ``q``, ``i`` along ``u``
        (degree ``a - 1``) and ``j`` along ``v`` (degree ``b - 1``); a single ``(a, b, 3)``
        patch is accepted.  Normals are ``dP/du x dP/dv``.
    tolerance : float
        Largest distance (world units) between the surface and the triangles.

    Returns
    -------
    vertices (n, 3) float64, faces (m, 3) int64, normals (n, 3) float64
        Patches sharing an edge share its vertices' positions (no cracks).
    """
    P = np.asarray(patches, dtype=np.float64)
    if P.ndim == 3:
        P = P[None]
    if P.ndim != 4 or P.shape[-1] != 3 or P.shape[1] < 2 or P.shape[2] < 2 or P.shape[0] == 0:
        raise ValueError(f"patches must be (p, a, b, 3) with a, b >= 2, got shape {P.shape}")
    if not np.all(np.isfinite(P)):
        raise ValueError("patch control points must be finite")
    scale = _scale_of(P)
    tol = _check_tolerance(tolerance, scale)
    ku, kv = P.shape[1], P.shape[2]
    tu, tv = curves.open_uniform_knots(ku, ku), curves.open_uniform_knots(kv, kv)
    surfaces = [_TensorSurface(p, ku, kv, tu, tv) for p in P]

    lines: list[np.ndarray] = []
    for s in surfaces:
        lines.extend(_bound_lines(s, tol))
    classes = _shared_edge_classes(P, scale)
    lines = classes.unify(lines)
    passed: list[tuple[np.ndarray, np.ndarray] | None] = [None] * len(surfaces)
    for _ in range(_MAX_ROUNDS):
        refined = False
        for q, s in enumerate(surfaces):
            cur = (lines[2 * q], lines[2 * q + 1])
            done = passed[q]
            if done is not None and all(np.array_equal(x, y) for x, y in zip(done, cur)):
                continue
            _check_grid_size(*cur)
            u_new, v_new, ok = _refine_step(s, cur[0], cur[1], tol)
            if ok:
                passed[q] = cur
            else:
                lines[2 * q], lines[2 * q + 1] = u_new, v_new
                refined = True
        lines = classes.unify(lines)
        if not refined and all(
            d is not None and np.array_equal(d[0], lines[2 * q]) and np.array_equal(d[1], lines[2 * q + 1])
            for q, d in enumerate(passed)
        ):
            break
    else:
        raise RuntimeError("Bézier patch tessellation did not converge")
    meshes = [m for q, s in enumerate(surfaces) for m in _grid_mesh(s, lines[2 * q], lines[2 * q + 1], scale)]
    return _weld(meshes, scale)


def load_bpt(path) -> np.ndarray:
    """Read Bézier patches from a text file; returns ``(p, a, b, 3)`` in the ``[u][v]`` layout.

    Two layouts are understood (``#`` starts a comment; commas and blanks separate numbers):

    * the classic Utah-teapot *vertex + patch table* (Newell's data): the number of patches,
      one line of 16 1-based vertex indices per patch, the number of vertices, then one
      ``x, y, z`` line per vertex;
    * the *BPT* layout: the number of patches, then per patch a line ``du dv`` (degrees) and
      ``(du + 1) (dv + 1)`` lines ``x y z``.

    In both, a patch's points are listed with ``u`` varying fastest (RenderMan order: rows of
    constant ``v``); they are returned transposed to this module's ``P[i = u][j = v]``, for
    which ``dP/du x dP/dv`` points out of the classic teapot.
    """
    rows = []
    for raw in Path(path).read_text().splitlines():
        line = raw.split("#", 1)[0].replace(",", " ").split()
        if line:
            rows.append(line)
    if not rows:
        raise ValueError(f"{path}: no data")
    try:
        n_patches = int(rows[0][0])
        if len(rows[1]) == 16:  # vertex + patch table
            idx = np.array([[int(x) for x in r] for r in rows[1 : 1 + n_patches]], dtype=np.int64)
            n_vert = int(rows[1 + n_patches][0])
            verts = np.array([[float(x) for x in r] for r in rows[2 + n_patches : 2 + n_patches + n_vert]])
            if idx.shape != (n_patches, 16) or verts.shape != (n_vert, 3):
                raise ValueError("table sizes do not match the counts")
            if idx.min() < 1 or idx.max() > n_vert:
                raise ValueError("vertex index out of range")
            patches = verts[idx - 1].reshape(n_patches, 4, 4, 3)  # [patch, v, u]
        else:  # BPT: "du dv" then the points
            patches_list, r = [], 1
            for _ in range(n_patches):
                du, dv = int(rows[r][0]), int(rows[r][1])
                pts = np.array([[float(x) for x in row] for row in rows[r + 1 : r + 1 + (du + 1) * (dv + 1)]])
                patches_list.append(pts.reshape(dv + 1, du + 1, 3))
                r += 1 + (du + 1) * (dv + 1)
            if len({p.shape for p in patches_list}) != 1:
                raise ValueError("patches of different degrees cannot be stacked")
            patches = np.stack(patches_list)
    except (IndexError, ValueError) as exc:
        raise ValueError(f"{path}: not a Bézier patch file ({exc})") from exc
    return np.ascontiguousarray(patches.transpose(0, 2, 1, 3))


def teapot_patches() -> np.ndarray:
    """The shipped Utah teapot, ``(32, 4, 4, 3)`` (z up, standing on ``z = 0``)."""
    return load_bpt(TEAPOT_BPT)


# ---------------------------------------------------------------------------------------
# B-spline surfaces and surfaces of revolution
# ---------------------------------------------------------------------------------------


def _tensor_mesh(surface: _TensorSurface, tol_in: float, scale: float) -> Mesh:
    tol = _check_tolerance(tol_in, scale)
    if surface.weights is None:
        u_lines, v_lines = _bound_lines(surface, tol)
    else:
        bu, bv = surface.breaks()
        u_lines, v_lines = _curvature_lines(surface, tol, bu, bv, surface.ku, surface.kv)
    u_lines, v_lines = _adaptive_lines(surface, u_lines, v_lines, tol)
    return _weld(_grid_mesh(surface, u_lines, v_lines, scale), scale)


def bspline_surface(ctrl, ku: int, kv: int, knots_u=None, knots_v=None, weights=None,
                    tolerance: float = 1e-3) -> Mesh:
    """Tessellate a tensor-product B-spline (NURBS with ``weights``) surface.

    Parameters
    ----------
    ctrl : (nu, nv, 3) array_like
        Control net, ``ctrl[i, j]`` with ``i`` along ``u``.
    ku, kv : int
        Orders in ``u`` and ``v`` (``2 <= ku <= nu``, ``2 <= kv <= nv``).
    knots_u, knots_v : array_like, optional
        Knot vectors of ``nu + ku`` and ``nv + kv`` entries (validated); default open uniform.
    weights : (nu, nv) array_like, optional
        Positive weights (rational surface).
    tolerance : float
        Largest surface-to-mesh distance, world units.

    Returns
    -------
    vertices (n, 3) float64, faces (m, 3) int64, normals (n, 3) float64
    """
    C = np.asarray(ctrl, dtype=np.float64)
    if C.ndim != 3 or C.shape[2] != 3:
        raise ValueError(f"ctrl must be a (nu, nv, 3) net, got shape {C.shape}")
    if not np.all(np.isfinite(C)):
        raise ValueError("control points must be finite")
    nu, nv = C.shape[:2]
    ku = curves._check_order(nu, ku, min_order=2)
    kv = curves._check_order(nv, kv, min_order=2)
    tu = curves.open_uniform_knots(nu, ku) if knots_u is None else curves.validate_knots(knots_u, nu, ku)
    tv = curves.open_uniform_knots(nv, kv) if knots_v is None else curves.validate_knots(knots_v, nv, kv)
    W = None
    if weights is not None:
        W = np.asarray(weights, dtype=np.float64)
        if W.shape != (nu, nv):
            raise ValueError(f"weights must be ({nu}, {nv}), got {W.shape}")
        if not np.all(np.isfinite(W)) or np.any(W <= 0):
            raise ValueError("NURBS weights must be finite and strictly positive")
    return _tensor_mesh(_TensorSurface(C, ku, kv, tu, tv, W), tolerance, _scale_of(C))


def _curve_spec(ctrl: np.ndarray, kind: str, k, knots, what: str) -> tuple[int, np.ndarray]:
    """Order and knot vector of a profile/path given as a Bézier or B-spline polygon."""
    n = ctrl.shape[0]
    if kind == "bezier":
        if knots is not None:
            raise ValueError(f"a Bézier {what} takes no knot vector")
        if k is not None and int(k) != n:
            raise ValueError(f"a Bézier {what} of {n} points has order {n}, not {k}")
        if n < 2:
            raise ValueError(f"a Bézier {what} needs at least 2 control points")
        return n, curves.open_uniform_knots(n, n)
    if kind == "bspline":
        k = min(4, n) if k is None else k
        k = curves._check_order(n, k, min_order=2)
        t = curves.open_uniform_knots(n, k) if knots is None else curves.validate_knots(knots, n, k)
        return k, t
    raise ValueError(f"{what} kind must be 'bezier' or 'bspline', got {kind!r}")


def lathe(profile_ctrl, kind: str = "bezier", k: int | None = None, knots=None,
          tolerance: float = 1e-3, weights=None, angle: float = 2.0 * np.pi) -> Mesh:
    """Surface of revolution of an ``(r, z)`` profile about the z axis.

    Parameters
    ----------
    profile_ctrl : (n, 2) array_like
        Profile control points ``(r, z)`` with ``r >= 0`` (world units).
    kind : {'bezier', 'bspline'}
        Bézier profile of degree ``n - 1``, or B-spline of order ``k``.
    k : int, optional
        B-spline order (default ``min(4, n)``); for a Bézier profile only ``n`` is allowed.
    knots : array_like, optional
        B-spline knot vector (``n + k`` entries); default open uniform.
    tolerance : float
        Largest surface-to-mesh distance, world units.
    weights : (n,) array_like, optional
        Positive profile weights (a rational profile, e.g. an exact semicircle for a sphere).
    angle : float
        Swept angle in radians, counter-clockwise about +z from the +x axis (full turn default).

    Returns
    -------
    vertices (n, 3) float64, faces (m, 3) int64, normals (n, 3) float64
        Parallels are exact circles (rational circle); normals point to the right of the
        profile's direction of travel in the (r, z) plane, i.e. outward for a profile drawn
        upward; points on the axis get the limit normal.
    """
    prof = curves._as_ctrl(profile_ctrl, min_points=2, name="profile_ctrl")
    if prof.shape[1] != 2:
        raise ValueError(f"profile_ctrl must be (n, 2) points (r, z), got shape {prof.shape}")
    if np.any(prof[:, 0] < 0):
        raise ValueError("profile radii r must be >= 0 (the profile lies in the half-plane r >= 0)")
    n = prof.shape[0]
    kp, tp = _curve_spec(prof, kind, k, knots, "profile")
    wp = np.ones(n) if weights is None else curves._check_weights(weights, n)
    full = math.isclose(float(angle), 2.0 * np.pi, rel_tol=1e-12)
    arc = curves.nurbs_circle(1.0) if full else curves.nurbs_arc(1.0, 0.0, float(angle))
    c = arc.ctrl
    net = np.empty((c.shape[0], n, 3))
    net[..., 0] = c[:, None, 0] * prof[None, :, 0]
    net[..., 1] = c[:, None, 1] * prof[None, :, 0]
    net[..., 2] = prof[None, :, 1]
    W = arc.weights[:, None] * wp[None, :]
    surface = _TensorSurface(net, arc.k, kp, arc.knots, tp, W)
    scale = _scale_of(np.concatenate([net.reshape(-1, 3), -net.reshape(-1, 3)]))
    return _tensor_mesh(surface, tolerance, scale)


# ---------------------------------------------------------------------------------------
# Sweeps: tubes along a path with a rotation-minimising frame
# ---------------------------------------------------------------------------------------


def rotation_minimising_frames(points, tangents, r0=None) -> np.ndarray:
    """Rotation-minimising reference vectors along a sampled curve (double reflection).

    Parameters
    ----------
    points : (m, 3) array_like
        Curve points ``x_i`` in order.
    tangents : (m, 3) array_like
        Unit tangents ``t_i`` there.
    r0 : (3,) array_like, optional
        First reference vector (made unit and perpendicular to ``t_0``); default: the
        coordinate axis least aligned with ``t_0``, orthogonalised.

    Returns
    -------
    (m, 3) unit vectors ``r_i`` perpendicular to ``t_i``; ``b_i = t_i x r_i`` completes the
    frame.  Each step reflects ``(r_i, t_i)`` in the bisector plane of ``x_i x_{i+1}``, then
    in the plane that maps the reflected tangent onto ``t_{i+1}`` (Wang et al. 2008); the
    frame's rotation about the tangent is minimal to fourth order in the step.
    """
    x = np.asarray(points, dtype=np.float64)
    t = np.asarray(tangents, dtype=np.float64)
    if r0 is None:
        axis = np.zeros(3)
        axis[np.argmin(np.abs(t[0]))] = 1.0
        r0 = axis
    r = np.asarray(r0, dtype=np.float64)
    r = r - np.dot(r, t[0]) * t[0]
    r /= np.linalg.norm(r)
    out = np.empty_like(x)
    out[0] = r
    for i in range(x.shape[0] - 1):
        out[i + 1] = _reflect_step(x[i], t[i], out[i], x[i + 1], t[i + 1])
    return out


def _reflect_step(x0, t0, r0, x1, t1):
    """One double-reflection step from ``(x0, t0, r0)`` to the point ``x1`` with tangent
    ``t1``; vectorised over leading axes."""
    v1 = x1 - x0
    c1 = np.sum(v1 * v1, axis=-1, keepdims=True)
    k1 = np.divide(2.0, c1, out=np.zeros_like(c1), where=c1 > 1e-300)
    rL = r0 - k1 * np.sum(v1 * r0, axis=-1, keepdims=True) * v1
    tL = t0 - k1 * np.sum(v1 * t0, axis=-1, keepdims=True) * v1
    v2 = t1 - tL
    c2 = np.sum(v2 * v2, axis=-1, keepdims=True)
    k2 = np.divide(2.0, c2, out=np.zeros_like(c2), where=c2 > 1e-300)
    r1 = rL - k2 * np.sum(v2 * rL, axis=-1, keepdims=True) * v2
    r1 = r1 - np.sum(r1 * t1, axis=-1, keepdims=True) * t1  # remove round-off drift
    return r1 / np.linalg.norm(r1, axis=-1, keepdims=True)


@dataclass
class _Path:
    """A Bézier (open-uniform B-spline of order n) or non-rational B-spline path."""

    ctrl: np.ndarray
    k: int
    knots: np.ndarray

    @property
    def range(self) -> tuple[float, float]:
        return curves.bspline_param_range(self.knots, self.k)

    def point(self, s):
        return curves.bspline_eval(self.ctrl, self.k, self.knots, s)

    def first(self, s):
        return curves.bspline_derivative(self.ctrl, self.k, self.knots, s, order=1)

    def second(self, s):
        return curves.bspline_derivative(self.ctrl, self.k, self.knots, s, order=2)

    def unit_tangent(self, s, d1=None, d2=None, speed_floor=0.0):
        """``C'/|C'|``; where the speed vanishes, the one-sided limit ``±C''/|C''|``."""
        s = np.asarray(s, dtype=np.float64).ravel()
        d1 = self.first(s) if d1 is None else d1
        t, speed = _normalise_rows(d1)
        bad = ~(speed > speed_floor)
        if bad.any():
            d2 = self.second(s) if d2 is None else d2
            lo, hi = self.range
            sign = np.where(s[bad] >= hi, -1.0, 1.0)[:, None]
            alt, alt_len = _normalise_rows(sign * d2[bad])
            alt[~(alt_len > 0)] = (0.0, 0.0, 1.0)
            t[bad] = alt
        return t


@dataclass
class _TubeSurface:
    """``P(θ, s) = C(s) + R (cos θ r(s) + sin θ b(s))``; ``u = θ ∈ [0, 2π]``, ``v = s``."""

    path: _Path
    radius: float
    samples: np.ndarray  # (q,) path parameters of the precomputed frames
    x: np.ndarray  # (q, 3) points
    t: np.ndarray  # (q, 3) unit tangents
    r: np.ndarray  # (q, 3) rotation-minimising reference vectors
    omega: float  # twist correction rate (rad per unit s) closing a closed path's frame
    speed_floor: float

    u_range = (0.0, 2.0 * np.pi)

    @property
    def v_range(self) -> tuple[float, float]:
        return self.path.range

    def creases(self) -> tuple[np.ndarray, np.ndarray]:
        """Path knots where the tangent may jump are creases of the tube."""
        return np.empty(0), _crease_knots(self.path.knots, self.path.k, *self.v_range)

    def frame(self, s: np.ndarray):
        """Point, derivatives and frame ``(C, C', C'', t, r, b)`` at path parameters ``s``."""
        C, C1, C2 = self.path.point(s), self.path.first(s), self.path.second(s)
        t = self.path.unit_tangent(s, C1, C2, self.speed_floor)
        i = np.clip(np.searchsorted(self.samples, s, side="right") - 1, 0, self.samples.size - 2)
        r = _reflect_step(self.x[i], self.t[i], self.r[i], C, t)
        if self.omega != 0.0:
            phi = (self.omega * (s - self.samples[0]))[:, None]
            b = np.cross(t, r)
            r = np.cos(phi) * r + np.sin(phi) * b
        return C, C1, C2, t, r, np.cross(t, r)

    def evaluate(self, u, v, derivs: bool = False):
        """Points ``(m, 3)`` (and ``dP/dθ``, ``dP/ds``) at ``θ = u``, ``s = v`` ``(m,)``."""
        theta = np.asarray(u, dtype=np.float64).ravel()
        s = np.clip(np.asarray(v, dtype=np.float64).ravel(), *self.v_range)
        return self._combine(np.cos(theta)[:, None], np.sin(theta)[:, None], self.frame(s), derivs)

    def evaluate_grid(self, u, v, derivs: bool = False):
        """The same on the grid ``θ (a,) x s (b,)``: ``(a, b, 3)`` arrays; frames once per ``s``."""
        theta = np.asarray(u, dtype=np.float64).ravel()[:, None, None]
        s = np.clip(np.asarray(v, dtype=np.float64).ravel(), *self.v_range)
        frame = tuple(f[None] for f in self.frame(s))
        return self._combine(np.cos(theta), np.sin(theta), frame, derivs)

    def _combine(self, cos, sin, frame, derivs):
        C, C1, C2, t, r, b = frame
        R = self.radius
        P = C + R * (cos * r + sin * b)
        if not derivs:
            return P
        speed = np.linalg.norm(C1, axis=-1, keepdims=True)
        # t' = (C'' - (C''.t) t) / |C'|; rotation-minimising: r' = -(r.t') t (+ twist term)
        dt = np.divide(C2 - np.sum(C2 * t, axis=-1, keepdims=True) * t, speed,
                       out=np.zeros_like(C2), where=speed > 0)
        dr = -np.sum(r * dt, axis=-1, keepdims=True) * t + self.omega * b
        db = -np.sum(b * dt, axis=-1, keepdims=True) * t - self.omega * r
        P_theta = R * (-sin * r + cos * b)
        P_s = C1 + R * (cos * dr + sin * db)
        return P, P_theta, P_s


def sweep(path_ctrl, kind: str = "bezier", k: int | None = None, knots=None, radius: float = 1.0,
          tolerance: float = 1e-3, caps: bool = False) -> Mesh:
    """Tube of constant ``radius`` along a 3-D path, framed without twist.

    Parameters
    ----------
    path_ctrl : (n, 3) array_like
        Path control polygon (world units).
    kind : {'bezier', 'bspline'}
        Bézier path of degree ``n - 1`` or (non-rational) B-spline of order ``k``.
    k : int, optional
        B-spline order (default ``min(4, n)``).
    knots : array_like, optional
        B-spline knot vector (``n + k`` entries); default open uniform.
    radius : float
        Tube radius, world units.  It should stay below the path's radius of curvature,
        otherwise the tube folds through itself.
    tolerance : float
        Largest surface-to-mesh distance, world units.
    caps : bool
        Close an open tube with flat discs at both ends (normals ``-t`` at the start, ``+t``
        at the end).  A closed path (end point and tangent equal to the start) has no ends;
        its frame is closed up by spreading the double-reflection frame's mismatch angle
        evenly along the path, so the tube joins itself without a seam.

    Returns
    -------
    vertices (n, 3) float64, faces (m, 3) int64, normals (n, 3) float64
        Normals point away from the path.  The frame ``(t, r, b)`` is the rotation-minimising
        frame of :func:`rotation_minimising_frames`; ``θ`` runs from ``r`` towards ``b``.
    """
    ctrl = curves._as_ctrl(path_ctrl, min_points=2, name="path_ctrl")
    if ctrl.shape[1] != 3:
        raise ValueError(f"path_ctrl must be (n, 3), got shape {ctrl.shape}")
    radius = float(radius)
    if not (np.isfinite(radius) and radius > 0):
        raise ValueError(f"tube radius must be positive, got {radius}")
    kp, tp = _curve_spec(ctrl, kind, k, knots, "path")
    path = _Path(ctrl, kp, tp)
    scale = _scale_of(ctrl) + 2.0 * radius
    tol = _check_tolerance(tolerance, scale)

    lo, hi = path.range
    breaks = _inner_breaks(tp, lo, hi)
    per_span = max(_RMF_SAMPLES_PER_SPAN, math.ceil(_RMF_MIN_SAMPLES / (breaks.size - 1)))
    samples = _lines_from_counts(breaks, np.full(breaks.size - 1, per_span))
    x = path.point(samples)
    d1 = path.first(samples)
    speed_floor = 1e-12 * max(float(np.linalg.norm(d1, axis=1).max()), 1e-300)
    t = path.unit_tangent(samples, d1, None, speed_floor)
    r = rotation_minimising_frames(x, t)

    closed = np.linalg.norm(x[-1] - x[0]) <= _SNAP * scale and np.dot(t[-1], t[0]) > 1.0 - 1e-12
    omega = 0.0
    if closed:
        mismatch = math.atan2(float(np.dot(np.cross(r[-1], r[0]), t[0])), float(np.dot(r[-1], r[0])))
        omega = mismatch / (hi - lo)
    tube = _TubeSurface(path, radius, samples, x, t, r, omega, speed_floor)

    u_lines, v_lines = _curvature_lines(tube, tol, np.linspace(0.0, 2.0 * np.pi, 5), breaks, 3, kp)
    u_lines, v_lines = _adaptive_lines(tube, u_lines, v_lines, tol)
    meshes = _grid_mesh(tube, u_lines, v_lines, scale)
    if caps and not closed:
        for s_end, sign in ((lo, -1.0), (hi, 1.0)):
            meshes.append(_cap(tube, u_lines, s_end, sign))
    return _weld(meshes, scale)


def _cap(tube: _TubeSurface, u_lines: np.ndarray, s_end: float, sign: float) -> Mesh:
    """Flat disc closing the tube at ``s_end``; faces wound towards ``sign * t``."""
    s = np.full(u_lines.size, s_end)
    ring = tube.evaluate(u_lines, s)
    C, _, _, t, _, _ = tube.frame(np.array([s_end]))
    V = np.concatenate([C, ring])
    N = np.repeat(sign * t, V.shape[0], axis=0)
    i = np.arange(1, u_lines.size, dtype=np.int64)
    centre = np.zeros_like(i)
    # θ increases counter-clockwise seen from +t: keep that order for the +t cap.
    F = np.stack([centre, i, i + 1], axis=1) if sign > 0 else np.stack([centre, i + 1, i], axis=1)
    return V, F, N
