"""Parametric curves: Bézier, B-spline (Cox–de Boor) and NURBS curves, and joining curves.

Plain vectorised NumPy.  Control points are ``(n_ctrl, d)`` float64 arrays in the caller's
units; every evaluator takes ``u`` as a scalar or any array, flattens it to ``(m,)`` and
returns ``(m, d)``.  Indices are 0-based: ``knots`` has ``n_ctrl + k`` entries and the valid
range is ``[knots[k-1], knots[n_ctrl]]``.  Conventions, properties and sources (Piegl &
Tiller, *The NURBS Book*; Rogers & Adams; Farin) are in ``docs/curves.md``.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

__all__ = [
    "M_B",
    "NurbsCurve",
    "as_ctrl",
    "basis_with_derivative",
    "bernstein",
    "bernstein_basis",
    "bezier_cubic_matrix_eval",
    "bezier_derivative",
    "bezier_elevate",
    "bezier_eval",
    "bezier_subdivide",
    "bspline_basis",
    "bspline_basis_derivative",
    "bspline_derivative",
    "bspline_derivative_ctrl",
    "bspline_eval",
    "bspline_param_range",
    "check_order",
    "check_weights",
    "clamp_to_range",
    "crease_knots",
    "de_casteljau",
    "join_continuity",
    "knot_breaks",
    "make_c1_join",
    "make_c2_join",
    "make_join",
    "nurbs_arc",
    "nurbs_circle",
    "open_uniform_knots",
    "order_and_knots",
    "uniform_knots",
    "validate_knots",
]

#: Cubic Bézier basis matrix: ``P(u) = [u^3 u^2 u 1] . M_B . G_B`` (see docs/curves.md).
M_B = np.array(
    [
        [-1.0, 3.0, -3.0, 1.0],
        [3.0, -6.0, 3.0, 0.0],
        [-3.0, 3.0, 0.0, 0.0],
        [1.0, 0.0, 0.0, 0.0],
    ]
)
M_B.flags.writeable = False

# Parameters this far outside the valid B-spline range (relative to its length) are
# treated as round-off and clamped; anything further out is an error.
_RANGE_SLACK = 1e-12


# ---------------------------------------------------------------------------------------
# Input helpers
# ---------------------------------------------------------------------------------------


def _as_params(u) -> np.ndarray:
    """Parameters as a flat ``(m,)`` float64 array (a scalar gives ``m = 1``)."""
    u = np.asarray(u, dtype=np.float64).ravel()
    if not np.all(np.isfinite(u)):
        raise ValueError("curve parameters must be finite")
    return u


def as_ctrl(ctrl, min_points: int = 1, name: str = "ctrl") -> np.ndarray:
    """Control points as a ``(n, d)`` float64 array with ``n >= min_points``."""
    ctrl = np.asarray(ctrl, dtype=np.float64)
    if ctrl.ndim != 2:
        raise ValueError(f"{name} must be a (n_points, dim) array, got shape {ctrl.shape}")
    if ctrl.shape[0] < min_points:
        raise ValueError(f"{name} needs at least {min_points} points, got {ctrl.shape[0]}")
    if not np.all(np.isfinite(ctrl)):
        raise ValueError(f"{name} must be finite")
    return ctrl


def check_order(n_ctrl: int, k, min_order: int = 1) -> int:
    """Check the B-spline order: ``min_order <= k <= n_ctrl`` (the maximum order is the number
    of control points); returns ``k`` as an int."""
    if isinstance(k, bool) or int(k) != k:
        raise ValueError(f"B-spline order k must be an integer, got {k!r}")
    k = int(k)
    if k < min_order:
        raise ValueError(f"B-spline order k must be at least {min_order}, got {k}")
    if k > n_ctrl:
        raise ValueError(
            f"B-spline order k={k} exceeds the number of control points {n_ctrl} "
            "(the maximum order is the number of vertices of the defining polygon)"
        )
    return k


def check_weights(weights, n_ctrl: int) -> np.ndarray:
    """NURBS weights as a ``(n_ctrl,)`` float64 array, finite and strictly positive."""
    w = np.asarray(weights, dtype=np.float64).ravel()
    if w.shape != (n_ctrl,):
        raise ValueError(f"weights must have one entry per control point ({n_ctrl}), got {w.size}")
    if not np.all(np.isfinite(w)) or np.any(w <= 0.0):
        raise ValueError("NURBS weights must be finite and strictly positive")
    return w


# ---------------------------------------------------------------------------------------
# Bézier curves
# ---------------------------------------------------------------------------------------


def bernstein(n: int, i: int, u) -> np.ndarray:
    """Bernstein polynomial ``B_{n,i}(u) = C(n, i) u^i (1 - u)^(n - i)``.

    Parameters
    ----------
    n, i : int
        Degree ``n >= 0`` and index ``0 <= i <= n`` (outside that range the polynomial is 0).
    u : float or array_like
        Parameter(s), normally in ``[0, 1]``.

    Returns
    -------
    ndarray, same shape as ``u`` (0-d for a scalar), float64.
    """
    u = np.asarray(u, dtype=np.float64)
    if n < 0:
        raise ValueError(f"Bernstein degree must be >= 0, got {n}")
    if i < 0 or i > n:
        return np.zeros_like(u)
    return math.comb(n, i) * u**i * (1.0 - u) ** (n - i)


def bernstein_basis(n: int, u) -> np.ndarray:
    """All ``n + 1`` Bernstein polynomials of degree ``n``: ``(m, n + 1)`` for ``u`` ``(m,)``."""
    u = _as_params(u)
    return np.stack([bernstein(n, i, u) for i in range(n + 1)], axis=1)


def bezier_eval(ctrl, u) -> np.ndarray:
    """Evaluate a Bézier curve in Bernstein form, ``P(u) = sum_i B_{n,i}(u) P_i``.

    Parameters
    ----------
    ctrl : (n + 1, d) array_like
        Control polygon; the degree is ``n`` (number of points - 1).
    u : float or (m,) array_like
        Parameters, normally in ``[0, 1]``.

    Returns
    -------
    (m, d) float64 points.  For very high degrees prefer :func:`de_casteljau`.
    """
    ctrl = as_ctrl(ctrl)
    return bernstein_basis(ctrl.shape[0] - 1, u) @ ctrl


def _de_casteljau_levels(ctrl: np.ndarray, u: np.ndarray) -> list[np.ndarray]:
    """All de Casteljau levels: level ``r`` is ``(m, n + 1 - r, d)``."""
    w = np.broadcast_to(ctrl, (u.size,) + ctrl.shape).copy()
    a = u[:, None, None]
    levels = [w]
    for _ in range(ctrl.shape[0] - 1):
        w = (1.0 - a) * w[:, :-1] + a * w[:, 1:]
        levels.append(w)
    return levels


def de_casteljau(ctrl, u) -> np.ndarray:
    """Evaluate a Bézier curve by de Casteljau's repeated linear interpolation.

    ``ctrl`` is ``(n + 1, d)``, ``u`` a scalar or ``(m,)``; returns ``(m, d)``.  Same curve as
    :func:`bezier_eval`, numerically stable for any degree.
    """
    ctrl = as_ctrl(ctrl)
    return _de_casteljau_levels(ctrl, _as_params(u))[-1][:, 0]


def bezier_subdivide(ctrl, u: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """Split a Bézier curve at ``u`` with de Casteljau's algorithm.

    Parameters
    ----------
    ctrl : (n + 1, d) array_like
    u : float in [0, 1]

    Returns
    -------
    left, right : (n + 1, d) arrays
        Control polygons of the pieces ``P([0, u])`` and ``P([u, 1])``, each reparametrised to
        ``[0, 1]``: ``left(s) = P(u s)``, ``right(s) = P(u + (1 - u) s)``.
    """
    ctrl = as_ctrl(ctrl)
    u = float(u)
    if not 0.0 <= u <= 1.0:
        raise ValueError(f"subdivision parameter must be in [0, 1], got {u}")
    levels = _de_casteljau_levels(ctrl, np.array([u]))
    left = np.array([lvl[0, 0] for lvl in levels])
    right = np.array([lvl[0, -1] for lvl in reversed(levels)])
    return left, right


def bezier_cubic_matrix_eval(ctrl, u) -> np.ndarray:
    """Cubic Bézier curve in the matrix form ``P(u) = U . M_B . G_B``.

    ``ctrl`` is the geometry matrix ``G_B`` ``(4, d)``; ``U = [u^3, u^2, u, 1]`` per row;
    returns ``(m, d)``.  Equals :func:`bezier_eval` on the same four points.
    """
    ctrl = as_ctrl(ctrl)
    if ctrl.shape[0] != 4:
        raise ValueError(f"the matrix form needs exactly 4 control points, got {ctrl.shape[0]}")
    u = _as_params(u)
    U = np.stack([u**3, u**2, u, np.ones_like(u)], axis=1)
    return U @ M_B @ ctrl


def bezier_derivative(ctrl) -> np.ndarray:
    """Control polygon of the derivative (hodograph) of a Bézier curve.

    For ``ctrl`` ``(n + 1, d)`` returns ``(n, d)`` points ``n (P_{i+1} - P_i)``: evaluate them
    with :func:`bezier_eval` to get tangent vectors ``dP/du`` (units of ``ctrl`` per unit
    ``u``).  A degree-0 curve (one point) has the zero derivative, returned as ``(1, d)``
    zeros.
    """
    ctrl = as_ctrl(ctrl)
    n = ctrl.shape[0] - 1
    if n == 0:
        return np.zeros_like(ctrl)
    return n * np.diff(ctrl, axis=0)


def bezier_elevate(ctrl) -> np.ndarray:
    """Degree elevation: the same curve written with one more control point.

    For ``ctrl`` ``(n + 1, d)`` returns ``(n + 2, d)``:
    ``Q_i = i/(n+1) P_{i-1} + (1 - i/(n+1)) P_i`` (``Q_0 = P_0``, ``Q_{n+1} = P_n``).
    """
    ctrl = as_ctrl(ctrl)
    n = ctrl.shape[0] - 1
    a = (np.arange(1, n + 1) / (n + 1))[:, None]
    inner = a * ctrl[:-1] + (1.0 - a) * ctrl[1:]
    return np.concatenate([ctrl[:1], inner, ctrl[-1:]], axis=0)


# ---------------------------------------------------------------------------------------
# Knot vectors
# ---------------------------------------------------------------------------------------


def uniform_knots(n_ctrl: int, k: int) -> np.ndarray:
    """Uniform (periodic) knot vector ``[0, 1, ..., n_ctrl + k - 1]`` (e.g. ``[0 1 2 3 4]``).

    The valid parameter range is ``[k - 1, n_ctrl]``; the curve does not reach the end
    vertices.  Returns ``(n_ctrl + k,)`` float64.
    """
    k = check_order(int(n_ctrl), k)
    return np.arange(n_ctrl + k, dtype=np.float64)


def open_uniform_knots(n_ctrl: int, k: int) -> np.ndarray:
    """Open-uniform knot vector (curve interpolates the end vertices; docs/curves.md).

    With ``n + 1 = n_ctrl`` vertices and order ``k`` (1-based ``i``): ``x_i = 0`` for
    ``i <= k``, ``x_i = i - k`` for ``k + 1 <= i <= n + 1``, ``x_i = n - k + 2`` for
    ``i >= n + 2``.  ``open_uniform_knots(4, 2)`` is ``[0 0 1 2 3 3]``.  Valid range:
    ``[0, n_ctrl - k + 1]``.  Returns ``(n_ctrl + k,)`` float64.
    """
    n_ctrl = int(n_ctrl)
    k = check_order(n_ctrl, k)
    n = n_ctrl - 1
    i = np.arange(1, n + k + 2)  # 1-based, as the formula is written in docs/curves.md
    knots = np.where(i <= k, 0, np.where(i <= n + 1, i - k, n - k + 2))
    return knots.astype(np.float64)


def validate_knots(knots, n_ctrl: int, k: int) -> np.ndarray:
    """Check a user (non-uniform) knot vector and return it as ``(n_ctrl + k,)`` float64.

    Raises ``ValueError`` with a message naming the problem when the vector is not 1-D and
    finite, does not have ``n_ctrl + k`` entries, decreases anywhere, repeats a value more
    than ``k`` times, or leaves an empty valid range ``[knots[k-1], knots[n_ctrl]]``.
    """
    n_ctrl = int(n_ctrl)
    k = check_order(n_ctrl, k)
    t = np.asarray(knots, dtype=np.float64)
    if t.ndim != 1:
        raise ValueError(f"knot vector must be 1-D, got shape {t.shape}")
    if t.size != n_ctrl + k:
        raise ValueError(
            f"knot vector has {t.size} entries; {n_ctrl} control points of order {k} need "
            f"n_ctrl + k = {n_ctrl + k}"
        )
    if not np.all(np.isfinite(t)):
        raise ValueError("knot vector entries must be finite")
    steps = np.diff(t)
    if np.any(steps < 0):
        j = int(np.argmax(steps < 0))
        raise ValueError(
            f"knot vector must be non-decreasing: knots[{j}] = {t[j]} > knots[{j + 1}] = {t[j + 1]}"
        )
    values, counts = np.unique(t, return_counts=True)
    if np.any(counts > k):
        v = values[np.argmax(counts > k)]
        raise ValueError(
            f"knot value {v} is repeated {counts.max()} times; at most k = {k} allowed"
        )
    if not t[k - 1] < t[n_ctrl]:
        raise ValueError(
            f"empty valid parameter range [knots[{k - 1}], knots[{n_ctrl}]] = "
            f"[{t[k - 1]}, {t[n_ctrl]}]"
        )
    return t


def order_and_knots(
    n_ctrl: int, kind: str, k=None, knots=None, what: str = "curve"
) -> tuple[int, np.ndarray]:
    """Order and knot vector of a control polygon of ``n_ctrl`` points given as a Bézier
    (``kind = "bezier"``: order ``n_ctrl``, no knots) or B-spline (``"bspline"``: order ``k``,
    default ``min(4, n_ctrl)``, knots default open uniform) curve.

    ``what`` names the curve in error messages (e.g. ``"profile"``, ``"path"``).
    """
    n = n_ctrl
    if kind == "bezier":
        if knots is not None:
            raise ValueError(f"a Bézier {what} takes no knot vector")
        if k is not None and int(k) != n:
            raise ValueError(f"a Bézier {what} of {n} points has order {n}, not {k}")
        if n < 2:
            raise ValueError(f"a Bézier {what} needs at least 2 control points")
        return n, open_uniform_knots(n, n)
    if kind == "bspline":
        k = min(4, n) if k is None else k
        k = check_order(n, k, min_order=2)
        t = open_uniform_knots(n, k) if knots is None else validate_knots(knots, n, k)
        return k, t
    raise ValueError(f"{what} kind must be 'bezier' or 'bspline', got {kind!r}")


def knot_breaks(knots: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """Distinct knot values in ``[lo, hi]``: the ends of the curve's polynomial pieces."""
    t = np.unique(knots)
    return t[(t >= lo) & (t <= hi)]


def crease_knots(knots: np.ndarray, k: int, lo: float, hi: float) -> np.ndarray:
    """Knot values strictly inside ``(lo, hi)`` of multiplicity ``>= k - 1``, where a curve
    of order ``k`` (and a tensor surface along it) may be only ``C0``."""
    values, counts = np.unique(knots, return_counts=True)
    return values[(values > lo) & (values < hi) & (counts >= k - 1)]


def bspline_param_range(knots, k: int) -> tuple[float, float]:
    """Valid parameter range ``(u_min, u_max) = (knots[k-1], knots[n_ctrl])``.

    ``n_ctrl = len(knots) - k``; in 1-based textbook numbering this is ``[x_k, x_{n+2}]``,
    the interval on which the basis functions sum to one.
    """
    t = np.asarray(knots, dtype=np.float64).ravel()
    n_ctrl = t.size - int(k)
    t = validate_knots(t, n_ctrl, k)
    return float(t[k - 1]), float(t[n_ctrl])


# ---------------------------------------------------------------------------------------
# B-spline basis (Cox–de Boor)
# ---------------------------------------------------------------------------------------


def _safe_reciprocal(den: np.ndarray) -> np.ndarray:
    """``1 / den`` with 0 where ``den == 0``: a term of the recurrence whose denominator is 0
    is taken as 0 (the 0/0 = 0 rule of docs/curves.md)."""
    return np.divide(1.0, den, out=np.zeros(den.shape), where=den != 0.0)


def _spans(t: np.ndarray, k: int, u: np.ndarray) -> np.ndarray:
    """Index ``j`` of the order-1 function equal to 1 at each ``u`` (half-open spans).

    ``u`` must already lie in the valid range.  Half-open spans ``t[j] <= u < t[j+1]``,
    restricted to ``k-1 <= j <= n_ctrl-1``; ``u_max`` falls in the last non-empty span.
    """
    n_ctrl = t.size - k
    lo, hi = k - 1, n_ctrl - 1
    nonempty = np.nonzero(t[lo + 1 : hi + 2] > t[lo : hi + 1])[0] + lo
    span = np.searchsorted(t, u, side="right") - 1
    return np.clip(span, nonempty[0], nonempty[-1])


def clamp_to_range(t: np.ndarray, k: int, u: np.ndarray) -> np.ndarray:
    """Parameters ``u`` clamped to the valid range of the validated knots ``t`` (order ``k``).

    Round-off up to ``1e-12`` of the range's length outside it is clamped; anything further
    out raises ``ValueError``.
    """
    n_ctrl = t.size - k
    u_min, u_max = t[k - 1], t[n_ctrl]
    slack = _RANGE_SLACK * (u_max - u_min)
    if u.size and (u.min() < u_min - slack or u.max() > u_max + slack):
        raise ValueError(
            f"B-spline parameter outside the valid range [{u_min}, {u_max}] "
            f"(got min {u.min()}, max {u.max()})"
        )
    return np.clip(u, u_min, u_max)


def _cox_de_boor(t: np.ndarray, k: int, u: np.ndarray, keep: int | None = None) -> list:
    """Cox–de Boor for validated knots and parameters: ``[N_1, N_2, ..., N_k]``.

    ``N_r`` is ``(m, len(t) - r)``: the order-``r`` functions on the same knots.  Order 1
    uses half-open spans with ``u_max`` in the last non-empty span (docs/curves.md) and every
    term with a zero denominator is dropped (0/0 = 0).  ``keep``: only the last ``keep``
    levels are kept (the others are None), so memory does not grow with the order.
    """
    m, L = u.size, t.size
    N = np.zeros((m, L - 1))
    N[np.arange(m), _spans(t, k, u)] = 1.0
    levels = [N]
    uu = u[:, None]
    for r in range(2, k + 1):
        i = np.arange(L - r)
        left = (uu - t[i]) * _safe_reciprocal(t[i + r - 1] - t[i])
        right = (t[i + r] - uu) * _safe_reciprocal(t[i + r] - t[i + 1])
        N = left * N[:, :-1] + right * N[:, 1:]
        levels.append(N)
        if keep is not None and len(levels) > keep:
            levels[-keep - 1] = None
    return levels


def _raise_order_derivative(t: np.ndarray, q: int, D: np.ndarray) -> np.ndarray:
    """From derivatives ``D`` of the order ``q - 1`` functions to those of order ``q``:
    ``N'_{i,q} = (q-1) [N_{i,q-1} / (t_{i+q-1} - t_i) - N_{i+1,q-1} / (t_{i+q} - t_{i+1})]``."""
    i = np.arange(D.shape[1] - 1)
    return (q - 1) * (
        _safe_reciprocal(t[i + q - 1] - t[i]) * D[:, :-1]
        - _safe_reciprocal(t[i + q] - t[i + 1]) * D[:, 1:]
    )


def _basis_derivatives(t: np.ndarray, k: int, u: np.ndarray, order: int) -> list[np.ndarray]:
    """``[N, dN/du, ..., d^order N/du^order]`` of the order-``k`` basis, each ``(m, n_ctrl)``.

    The ``d``-th derivative starts from the order ``k - d`` functions and applies
    :func:`_raise_order_derivative` ``d`` times (derivatives of order >= k vanish).
    """
    levels = _cox_de_boor(t, k, u, keep=order + 1)
    out = [levels[k - 1]]
    for d in range(1, order + 1):
        if d >= k:
            out.append(np.zeros_like(levels[k - 1]))
            continue
        D = levels[k - d - 1]
        for q in range(k - d + 1, k + 1):
            D = _raise_order_derivative(t, q, D)
        out.append(D)
    return out


def basis_with_derivative(t: np.ndarray, k: int, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``N_{i,k}(u)`` and ``dN_{i,k}/du`` (two ``(m, n_ctrl)`` arrays).

    Fast path without checks: ``t`` must be a validated knot vector and ``u`` lie in the
    valid range (see :func:`validate_knots`, :func:`clamp_to_range`).
    """
    N, dN = _basis_derivatives(t, k, u, 1)
    return N, dN


def _prepare(knots, k, u) -> tuple[np.ndarray, int, np.ndarray]:
    t = np.asarray(knots, dtype=np.float64).ravel()
    if isinstance(k, bool) or int(k) != k or int(k) < 1:
        raise ValueError(f"B-spline order k must be a positive integer, got {k!r}")
    k = int(k)
    n_ctrl = t.size - k
    if n_ctrl < k:
        raise ValueError(
            f"a knot vector of {t.size} entries holds {n_ctrl} basis functions of order {k}; "
            f"at least k = {k} are needed"
        )
    t = validate_knots(t, n_ctrl, k)
    return t, k, clamp_to_range(t, k, _as_params(u))


def bspline_basis(knots, k: int, u) -> np.ndarray:
    """Normalised B-spline basis functions ``N_{i,k}(u)`` by the Cox–de Boor recurrence.

    Parameters
    ----------
    knots : (n_ctrl + k,) array_like
        Non-decreasing knot vector (0-based; ``knots[i]`` is the 1-based ``x_{i+1}``).
    k : int
        Order (degree ``k - 1``), ``k >= 1``.
    u : float or (m,) array_like
        Parameters in the valid range ``[knots[k-1], knots[n_ctrl]]``.

    Returns
    -------
    (m, n_ctrl) float64; column ``i`` is the 1-based ``N_{i+1,k}``.  Rows are non-negative and
    sum to 1.
    """
    t, k, u = _prepare(knots, k, u)
    return _cox_de_boor(t, k, u, keep=1)[-1]


def bspline_basis_derivative(knots, k: int, u, order: int = 1) -> np.ndarray:
    """Derivatives ``d^order N_{i,k}/du^order`` of the basis, ``(m, n_ctrl)``.

    At a knot the one-sided derivative of the span the parameter belongs to is returned.
    Rows of the first and higher derivatives sum to 0.
    """
    t, k, u = _prepare(knots, k, u)
    return _basis_derivatives(t, k, u, _check_derivative_order(order))[-1]


def _check_derivative_order(order) -> int:
    if isinstance(order, bool) or int(order) != order or int(order) < 0:
        raise ValueError(f"derivative order must be a non-negative integer, got {order!r}")
    return int(order)


def _curve_setup(ctrl, k, knots):
    ctrl = as_ctrl(ctrl)
    n_ctrl = ctrl.shape[0]
    k = check_order(n_ctrl, k)
    t = open_uniform_knots(n_ctrl, k) if knots is None else validate_knots(knots, n_ctrl, k)
    return ctrl, k, t


def bspline_eval(ctrl, k: int, knots, u, weights=None) -> np.ndarray:
    """Evaluate a B-spline curve ``P(u) = sum_i N_{i,k}(u) B_i`` (rational with weights).

    Parameters
    ----------
    ctrl : (n_ctrl, d) array_like
        Defining polygon ``B_i``.
    k : int
        Order, ``1 <= k <= n_ctrl`` (curves normally have ``k >= 2``; order 1, piecewise
        constant, is accepted because derivatives of order-2 curves are of that kind).
    knots : (n_ctrl + k,) array_like or None
        Knot vector; ``None`` means :func:`open_uniform_knots`.
    u : float or (m,) array_like
        Parameters in :func:`bspline_param_range`.
    weights : (n_ctrl,) array_like, optional
        Positive NURBS weights: ``P(u) = sum w_i N_i B_i / sum w_i N_i``.

    Returns
    -------
    (m, d) float64 points.
    """
    ctrl, k, t = _curve_setup(ctrl, k, knots)
    u = clamp_to_range(t, k, _as_params(u))
    N = _cox_de_boor(t, k, u, keep=1)[-1]
    if weights is None:
        return N @ ctrl
    w = check_weights(weights, ctrl.shape[0])
    Nw = N * w
    return (Nw @ ctrl) / Nw.sum(axis=1, keepdims=True)


def bspline_derivative(ctrl, k: int, knots, u, weights=None, order: int = 1) -> np.ndarray:
    """Derivative ``d^order P/du^order`` of a B-spline or NURBS curve, ``(m, d)``.

    Same arguments as :func:`bspline_eval` (``order = 1``: the tangent ``dP/du``, in units
    of ``ctrl`` per unit ``u``).  For NURBS, with ``A = sum w_i N_i B_i`` and
    ``W = sum w_i N_i`` (so ``A = W P``), Leibniz's rule gives
    ``P^(d) = (A^(d) - sum_{j=1}^{d} C(d, j) W^(j) P^(d-j)) / W``; for ``d = 1``,
    ``P' = (A' - W' P) / W``.  At a knot the derivative is the one of the span the
    parameter belongs to (half-open rule), which matters only where the curve is not smooth.
    """
    ctrl, k, t = _curve_setup(ctrl, k, knots)
    order = _check_derivative_order(order)
    u = clamp_to_range(t, k, _as_params(u))
    Ns = _basis_derivatives(t, k, u, order)
    if weights is None:
        return Ns[order] @ ctrl
    w = check_weights(weights, ctrl.shape[0])
    W = [(N @ w)[:, None] for N in Ns]
    P = [((Ns[0] * w) @ ctrl) / W[0]]
    for d in range(1, order + 1):
        A_d = (Ns[d] * w) @ ctrl
        A_d = A_d - sum(math.comb(d, j) * W[j] * P[d - j] for j in range(1, d + 1))
        P.append(A_d / W[0])
    return P[order]


def bspline_derivative_ctrl(ctrl, k: int, knots=None) -> tuple[np.ndarray, int, np.ndarray]:
    """The derivative of a (non-rational) B-spline as a B-spline of order ``k - 1``.

    Returns ``(ctrl_d, k - 1, knots_d)`` with ``ctrl_d[i] = (k-1) (B_{i+1} - B_i) /
    (t_{i+k} - t_{i+1})`` ``(n_ctrl - 1, d)`` and ``knots_d = knots[1:-1]``; the valid
    parameter range is unchanged.  Repeated application gives higher derivatives, and the
    convex-hull property applied to ``ctrl_d`` bounds ``|P'|``.
    """
    ctrl, k, t = _curve_setup(ctrl, k, knots)
    if k < 2:
        raise ValueError("an order-1 B-spline has no derivative B-spline")
    i = np.arange(ctrl.shape[0] - 1)
    scale = (k - 1) * _safe_reciprocal(t[i + k] - t[i + 1])
    return scale[:, None] * np.diff(ctrl, axis=0), k - 1, t[1:-1].copy()


# ---------------------------------------------------------------------------------------
# Exact conics as NURBS
# ---------------------------------------------------------------------------------------


class NurbsCurve(NamedTuple):
    """A rational B-spline: unpacks as ``ctrl, weights, knots, k``."""

    ctrl: np.ndarray  #: (n_ctrl, d) control points
    weights: np.ndarray  #: (n_ctrl,) positive weights
    knots: np.ndarray  #: (n_ctrl + k,) knot vector
    k: int  #: order (3: quadratic)


def nurbs_arc(
    radius: float = 1.0, start: float = 0.0, end: float = 2.0 * np.pi, center=(0.0, 0.0)
) -> NurbsCurve:
    """Exact circular arc as a quadratic (order 3) NURBS curve in the plane.

    The arc from angle ``start`` to ``end`` (radians, counter-clockwise when ``end > start``)
    is cut into ``s = ceil(|end - start| / 90°)`` equal pieces; each piece of opening
    ``Δ`` is the rational quadratic with end points on the circle, middle point at distance
    ``r / cos(Δ/2)`` on the bisector and middle weight ``cos(Δ/2)``.  Knots are
    ``[0,0,0, 1,1, 2,2, ..., s,s,s]`` (parameter range ``[0, s]``).  Returns
    :class:`NurbsCurve` with ``ctrl`` ``(2 s + 1, 2)``.
    """
    radius = float(radius)
    if not radius > 0.0:
        raise ValueError(f"arc radius must be positive, got {radius}")
    sweep = float(end) - float(start)
    if sweep == 0.0 or abs(sweep) > 2.0 * np.pi * (1.0 + 1e-12):
        raise ValueError(f"arc opening must be non-zero and at most 2*pi, got {sweep}")
    n_seg = max(1, math.ceil(abs(sweep) / (0.5 * np.pi) - 1e-9))
    delta = sweep / n_seg
    theta = float(start) + delta * np.arange(2 * n_seg + 1) / 2.0
    dist = np.where(np.arange(theta.size) % 2 == 1, radius / math.cos(0.5 * delta), radius)
    ctrl = np.stack([np.cos(theta), np.sin(theta)], axis=1) * dist[:, None]
    ctrl = ctrl + np.asarray(center, dtype=np.float64)
    weights = np.where(np.arange(theta.size) % 2 == 1, math.cos(0.5 * delta), 1.0)
    inner = np.repeat(np.arange(n_seg + 1, dtype=np.float64), 2)
    knots = np.concatenate([[0.0], inner, [float(n_seg)]])
    return NurbsCurve(ctrl, weights, knots, 3)


def nurbs_circle(radius: float = 1.0, center=(0.0, 0.0)) -> NurbsCurve:
    """Exact full circle as a quadratic NURBS: the classic 9-point square construction.

    Control points are the corners and edge midpoints of the square circumscribing the
    circle, ``(r,0), (r,r), (0,r), (-r,r), (-r,0), (-r,-r), (0,-r), (r,-r), (r,0)``, weights
    ``[1, √2/2, 1, √2/2, ...]``, knots ``[0,0,0,1,1,2,2,3,3,4,4,4]``, order ``k = 3``.
    Every point of the curve is at distance ``radius`` from ``center`` up to round-off.
    Returns :class:`NurbsCurve` (``ctrl`` ``(9, 2)``, ``weights`` ``(9,)``, ``knots`` ``(12,)``).
    """
    radius = float(radius)
    if not radius > 0.0:
        raise ValueError(f"circle radius must be positive, got {radius}")
    unit = np.array(
        [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]],
        dtype=np.float64,
    )
    ctrl = radius * unit + np.asarray(center, dtype=np.float64)
    weights = np.where(np.arange(9) % 2 == 1, math.sqrt(0.5), 1.0)
    knots = np.array([0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4], dtype=np.float64)
    return NurbsCurve(ctrl, weights, knots, 3)


# ---------------------------------------------------------------------------------------
# Joining Bézier curves
# ---------------------------------------------------------------------------------------


def _end_derivative(ctrl: np.ndarray, r: int, at_end: bool) -> np.ndarray:
    """``d^r P/du^r`` at ``u = 1`` (``at_end``) or ``u = 0`` of a Bézier curve."""
    d = ctrl
    for _ in range(r):
        if d.shape[0] == 1:
            return np.zeros(ctrl.shape[1])
        d = bezier_derivative(d)
    return d[-1] if at_end else d[0]


def join_continuity(curve_a, curve_b, tol: float = 1e-9, max_order: int = 2) -> int:
    """Order of *parametric* continuity where Bézier curve ``a`` ends and ``b`` starts.

    Both curves are taken on ``u ∈ [0, 1]``.  The join is ``C^r`` when the derivatives of
    orders ``0 .. r`` agree: ``a^(j)(1) = b^(j)(0)``.  Vectors are compared as
    ``|a^(j)(1) - b^(j)(0)| <= tol * max(1, |a^(j)(1)|, |b^(j)(0)|)`` (absolute for small
    vectors, relative for large ones).

    Parameters
    ----------
    curve_a, curve_b : (n_a + 1, d), (n_b + 1, d) array_like
        Control polygons (any degrees, same dimension ``d``).
    tol : float
        Comparison tolerance (see above).
    max_order : int
        Highest order tested (2: zero, first and second order continuity).

    Returns
    -------
    int
        ``-1`` if the curves do not meet, else the largest ``r <= max_order`` with ``C^r``.
        This is parametric continuity, not geometric (``G1`` tangents that are parallel but
        of different length report ``0``).
    """
    a = as_ctrl(curve_a, name="curve_a")
    b = as_ctrl(curve_b, name="curve_b")
    if a.shape[1] != b.shape[1]:
        raise ValueError(f"curves live in different dimensions: {a.shape[1]} and {b.shape[1]}")
    for r in range(max_order + 1):
        da = _end_derivative(a, r, at_end=True)
        db = _end_derivative(b, r, at_end=False)
        scale = max(1.0, float(np.linalg.norm(da)), float(np.linalg.norm(db)))
        if np.linalg.norm(da - db) > tol * scale:
            return r - 1
    return max_order


def make_join(curve_a, curve_b, order: int) -> np.ndarray:
    """Return a copy of ``curve_b`` whose first ``order + 1`` control points make a ``C^order``
    join with the end of ``curve_a``.

    For Bézier curves the ``r``-th derivative at the start of ``b`` is
    ``n_b!/(n_b - r)! Δ^r b_0`` with ``Δ^r b_0 = sum_j C(r, j) (-1)^(r-j) b_j``; the points
    ``b_0 .. b_order`` are solved in turn so that it equals ``a^(r)(1)``.  C1:
    ``b_0 = a_n``, ``b_1 = b_0 + (n_a / n_b)(a_n - a_{n-1})``; C2 additionally
    ``b_2 = 2 b_1 - b_0 + n_a (n_a - 1) / (n_b (n_b - 1)) (a_n - 2 a_{n-1} + a_{n-2})``.

    ``curve_b`` needs degree ``n_b >= order``; if ``n_b < 2 order + 1`` the moved points
    reach the far half of ``b`` (elevate its degree first to keep its shape there).
    """
    a = as_ctrl(curve_a, name="curve_a")
    b = as_ctrl(curve_b, name="curve_b").copy()
    if a.shape[1] != b.shape[1]:
        raise ValueError(f"curves live in different dimensions: {a.shape[1]} and {b.shape[1]}")
    order = int(order)
    n_b = b.shape[0] - 1
    if order < 0:
        raise ValueError(f"continuity order must be >= 0, got {order}")
    if n_b < order:
        raise ValueError(
            f"a C{order} join needs curve_b of degree >= {order}, got {n_b} (elevate it)"
        )
    for r in range(order + 1):
        target = _end_derivative(a, r, at_end=True) * math.factorial(n_b - r) / math.factorial(n_b)
        known = sum(math.comb(r, j) * (-1) ** (r - j) * b[j] for j in range(r))
        b[r] = target - known
    return b


def make_c1_join(curve_a, curve_b) -> np.ndarray:
    """``curve_b`` with ``b_0, b_1`` moved so that ``a`` → ``b`` is ``C1`` (:func:`make_join`)."""
    return make_join(curve_a, curve_b, 1)


def make_c2_join(curve_a, curve_b) -> np.ndarray:
    """``curve_b`` with ``b_0, b_1, b_2`` moved so that ``a`` → ``b`` is ``C2``
    (:func:`make_join`)."""
    return make_join(curve_a, curve_b, 2)
