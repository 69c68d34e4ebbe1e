"""Tensor-product B-spline and NURBS surfaces (a Bézier patch is the one-span case).

:class:`TensorSurface` evaluates ``P(u, v)`` and its partial derivatives;
:func:`derivative_bound_lines` picks a polynomial surface's first grid from the
Filip–Magedson–Markot bound on its second derivatives; :func:`bspline_surface` tessellates
a surface at a tolerance with the engine of :mod:`raytrace.geometry.tessellation`.  See
``docs/surfaces.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from raytrace.geometry import curves
from raytrace.geometry.tessellation import (
    Mesh,
    adaptive_lines,
    check_tolerance,
    curvature_lines,
    grid_mesh,
    scale_of,
    subdivide_lines,
    weld,
)

__all__ = ["TensorSurface", "bspline_surface", "derivative_bound_lines", "tensor_mesh"]

# Points evaluated per block (keeps temporaries small).
_EVAL_BLOCK = 1 << 16


@dataclass
class TensorSurface:
    """Tensor-product B-spline / NURBS surface (a Bézier patch is the one-span case)."""

    ctrl: np.ndarray  # (nu, nv, 3)
    ku: int
    kv: int
    knots_u: np.ndarray  # (nu + ku,)
    knots_v: np.ndarray  # (nv + kv,)
    weights: np.ndarray | None = None  # (nu, nv) positive, or None
    _hom: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        nu, _, _ = self.ctrl.shape
        if self.weights is None:
            hom = self.ctrl
        else:
            w = self.weights[..., None]
            hom = np.concatenate([self.ctrl * w, w], axis=2)
        self._hom = np.ascontiguousarray(hom).reshape(nu, -1)

    @property
    def u_range(self) -> tuple[float, float]:
        return float(self.knots_u[self.ku - 1]), float(self.knots_u[self.ctrl.shape[0]])

    @property
    def v_range(self) -> tuple[float, float]:
        return float(self.knots_v[self.kv - 1]), float(self.knots_v[self.ctrl.shape[1]])

    def creases(self) -> tuple[np.ndarray, np.ndarray]:
        """Inner knot values of multiplicity >= k - 1, where the surface may be only C0."""
        return (
            curves.crease_knots(self.knots_u, self.ku, *self.u_range),
            curves.crease_knots(self.knots_v, self.kv, *self.v_range),
        )

    def breaks(self) -> tuple[np.ndarray, np.ndarray]:
        """Distinct knot values inside the valid ranges (the polynomial pieces' edges)."""
        return (
            curves.knot_breaks(self.knots_u, *self.u_range),
            curves.knot_breaks(self.knots_v, *self.v_range),
        )

    def evaluate(self, u, v, derivs: bool = False):
        """Points ``(m, 3)`` (and ``dP/du``, ``dP/dv`` ``(m, 3)``) at ``u, v`` ``(m,)``."""
        u = np.asarray(u, dtype=np.float64).ravel()
        v = np.asarray(v, dtype=np.float64).ravel()
        outs = [
            self._evaluate_block(u[s : s + _EVAL_BLOCK], v[s : s + _EVAL_BLOCK], derivs)
            for s in range(0, max(u.size, 1), _EVAL_BLOCK)
        ]
        if not derivs:
            return np.concatenate(outs, axis=0)
        return tuple(np.concatenate([o[c] for o in outs], axis=0) for c in range(3))

    def _basis(self, u, v):
        tu, ku, tv, kv = self.knots_u, self.ku, self.knots_v, self.kv
        Nu, dNu = curves.basis_with_derivative(tu, ku, curves.clamp_to_range(tu, ku, u))
        Nv, dNv = curves.basis_with_derivative(tv, kv, curves.clamp_to_range(tv, kv, v))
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


def derivative_bound_lines(s: TensorSurface, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Initial parameter lines of a polynomial surface from the Filip–Magedson–Markot bound.

    Per knot span, the second-derivative control nets bound ``|P_uu|``, ``|P_uv|``,
    ``|P_vv|`` (convex hull), and the span gets enough segments that the interpolation
    error bound stays within ``tol`` (docs/surfaces.md).  ``s`` must be non-rational.
    """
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
    return subdivide_lines(bu, need_u), subdivide_lines(bv, need_v)


def tensor_mesh(surface: TensorSurface, tol_in: float, scale: float) -> Mesh:
    """Mesh of one tensor surface within ``tol_in`` of it (model size ``scale``): the first
    grid from the derivative bound (polynomial) or sampled curvature (rational), then
    verified and refined."""
    tol = check_tolerance(tol_in, scale)
    if surface.weights is None:
        u_lines, v_lines = derivative_bound_lines(surface, tol)
    else:
        bu, bv = surface.breaks()
        u_lines, v_lines = curvature_lines(surface, tol, bu, bv, surface.ku, surface.kv)
    u_lines, v_lines = adaptive_lines(surface, u_lines, v_lines, tol)
    return weld(grid_mesh(surface, u_lines, v_lines, scale), scale)


def bspline_surface(
    ctrl, ku: int, kv: int, knots_u=None, knots_v=None, weights=None, tolerance: float = 1e-3
) -> Mesh:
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
    ku = curves.check_order(nu, ku, min_order=2)
    kv = curves.check_order(nv, kv, min_order=2)
    if knots_u is None:
        tu = curves.open_uniform_knots(nu, ku)
    else:
        tu = curves.validate_knots(knots_u, nu, ku)
    if knots_v is None:
        tv = curves.open_uniform_knots(nv, kv)
    else:
        tv = curves.validate_knots(knots_v, nv, kv)
    W = None
    if weights is not None:
        W = np.asarray(weights, dtype=np.float64)
        if W.shape != (nu, nv):
            raise ValueError(f"weights must be ({nu}, {nv}), got {W.shape}")
        if not np.all(np.isfinite(W)) or np.any(W <= 0):
            raise ValueError("NURBS weights must be finite and strictly positive")
    return tensor_mesh(TensorSurface(C, ku, kv, tu, tv, W), tolerance, scale_of(C))
