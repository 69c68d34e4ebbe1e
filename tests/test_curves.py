"""Tests of raytrace.geometry.curves against the properties of Bézier, B-spline and NURBS
curves listed in docs/curves.md (open-uniform knots, half-open order-1 spans, 0/0 = 0, the
cubic matrix M_B, local control, convex hull, continuity of joins)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from raytrace.geometry import curves as cv

SETTINGS = settings(max_examples=60, deadline=None)

coords = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False, width=64)


@st.composite
def polygons(draw, min_points=2, max_points=10, dims=(2, 3)):
    n = draw(st.integers(min_points, max_points))
    d = draw(st.sampled_from(dims))
    return draw(arrays(np.float64, (n, d), elements=coords))


@st.composite
def params(draw, lo=0.0, hi=1.0, size=(1, 40)):
    m = draw(st.integers(*size))
    u = draw(arrays(np.float64, m, elements=st.floats(lo, hi, allow_nan=False, width=64)))
    return np.concatenate([u, [lo, hi]])


@st.composite
def knot_vectors(draw, n_ctrl, k):
    """Random valid non-decreasing knot vector with multiplicities <= k."""
    steps = draw(
        arrays(
            np.float64, n_ctrl + k - 1, elements=st.sampled_from([0.0, 0.25, 0.5, 1.0, 1.7, 3.0])
        )
    )
    t = np.concatenate([[0.0], np.cumsum(steps)]) - draw(st.floats(-5, 5, width=64))
    try:
        return cv.validate_knots(t, n_ctrl, k)
    except ValueError:
        assume(False)


@st.composite
def bsplines(draw, dims=(2, 3), max_points=9, rational=False):
    ctrl = draw(polygons(min_points=2, max_points=max_points, dims=dims))
    n = ctrl.shape[0]
    k = draw(st.integers(2, n))
    kind = draw(st.sampled_from(["open", "uniform", "random"]))
    if kind == "open":
        t = cv.open_uniform_knots(n, k)
    elif kind == "uniform":
        t = cv.uniform_knots(n, k)
    else:
        t = draw(knot_vectors(n, k))
    w = None
    if rational:
        w = draw(arrays(np.float64, n, elements=st.floats(0.2, 5.0, width=64)))
    return ctrl, k, t, w


def random_params(t, k, m=64, seed=0):
    lo, hi = cv.bspline_param_range(t, k)
    rng = np.random.default_rng(seed)
    knots_in = np.unique(t[(t >= lo) & (t <= hi)])
    return np.concatenate([rng.uniform(lo, hi, m), knots_in])


# --------------------------------------------------------------------------------------
# Bernstein / Bézier
# --------------------------------------------------------------------------------------


@SETTINGS
@given(n=st.integers(0, 20), u=params())
def test_bernstein_partition_of_unity_and_non_negative(n, u):
    B = cv.bernstein_basis(n, u)
    assert B.shape == (u.size, n + 1)
    assert np.all(B >= 0)
    np.testing.assert_allclose(B.sum(axis=1), 1.0, atol=1e-12)


def test_bernstein_cubic_matches_the_expanded_polynomials():
    u = np.linspace(0, 1, 11)
    expected = [(1 - u) ** 3, 3 * u * (1 - u) ** 2, 3 * u**2 * (1 - u), u**3]
    for i in range(4):
        np.testing.assert_allclose(cv.bernstein(3, i, u), expected[i], atol=1e-15)
    assert np.all(cv.bernstein(3, 4, u) == 0) and np.all(cv.bernstein(3, -1, u) == 0)


def test_M_B_is_the_cubic_bezier_basis_matrix():
    np.testing.assert_array_equal(
        cv.M_B, [[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]]
    )
    with pytest.raises(ValueError):
        cv.M_B[0, 0] = 5.0  # read-only constant


@SETTINGS
@given(ctrl=polygons(4, 4), u=params())
def test_cubic_matrix_form_equals_bernstein_form(ctrl, u):
    np.testing.assert_allclose(
        cv.bezier_cubic_matrix_eval(ctrl, u), cv.bezier_eval(ctrl, u), atol=1e-10
    )


@SETTINGS
@given(ctrl=polygons(1, 14), u=params())
def test_bernstein_form_equals_de_casteljau(ctrl, u):
    np.testing.assert_allclose(cv.bezier_eval(ctrl, u), cv.de_casteljau(ctrl, u), atol=1e-9)


@SETTINGS
@given(ctrl=polygons(2, 12))
def test_bezier_interpolates_end_points_and_end_tangents_follow_end_legs(ctrl):
    n = ctrl.shape[0] - 1
    ends = cv.bezier_eval(ctrl, [0.0, 1.0])
    np.testing.assert_allclose(ends[0], ctrl[0], atol=1e-12)
    np.testing.assert_allclose(ends[1], ctrl[-1], atol=1e-12)
    tang = cv.bezier_eval(cv.bezier_derivative(ctrl), [0.0, 1.0])
    np.testing.assert_allclose(tang[0], n * (ctrl[1] - ctrl[0]), atol=1e-10)
    np.testing.assert_allclose(tang[1], n * (ctrl[-1] - ctrl[-2]), atol=1e-10)


@SETTINGS
@given(ctrl=polygons(2, 10), u=params(0.05, 0.95, size=(1, 10)))
def test_bezier_derivative_matches_finite_differences(ctrl, u):
    h = 1e-6
    fd = (cv.bezier_eval(ctrl, u + h) - cv.bezier_eval(ctrl, u - h)) / (2 * h)
    exact = cv.bezier_eval(cv.bezier_derivative(ctrl), u)
    np.testing.assert_allclose(exact, fd, atol=1e-5 * (1 + np.abs(ctrl).max()) * ctrl.shape[0] ** 2)


@SETTINGS
@given(ctrl=polygons(2, 12), u=params(), seed=st.integers(0, 2**31 - 1))
def test_bezier_convex_hull(ctrl, u, seed):
    # (a) the point is a convex combination of the vertices, through the basis weights ...
    B = cv.bernstein_basis(ctrl.shape[0] - 1, u)
    assert np.all(B >= 0)
    np.testing.assert_allclose(B.sum(axis=1), 1.0, atol=1e-12)
    pts = cv.de_casteljau(ctrl, u)
    np.testing.assert_allclose(B @ ctrl, pts, atol=1e-9)
    # (b) ... and no direction separates it from the hull: max over vertices of the
    # projection is at least the projection of every curve point.
    dirs = np.random.default_rng(seed).normal(size=(32, ctrl.shape[1]))
    assert np.all((ctrl @ dirs.T).max(axis=0) >= (pts @ dirs.T).max(axis=0) - 1e-9)
    assert np.all((ctrl @ dirs.T).min(axis=0) <= (pts @ dirs.T).min(axis=0) + 1e-9)


@SETTINGS
@given(
    ctrl=polygons(2, 10, dims=(3,)),
    u=params(),
    A=arrays(np.float64, (3, 3), elements=st.floats(-3, 3, width=64)),
    b=arrays(np.float64, 3, elements=coords),
)
def test_bezier_affine_invariance(ctrl, u, A, b):
    transformed_curve = cv.bezier_eval(ctrl, u) @ A.T + b
    curve_of_transformed = cv.bezier_eval(ctrl @ A.T + b, u)
    np.testing.assert_allclose(curve_of_transformed, transformed_curve, atol=1e-8)


@SETTINGS
@given(ctrl=polygons(1, 10), split=st.floats(0.0, 1.0, width=64), s=params())
def test_subdivision_reproduces_both_halves(ctrl, split, s):
    left, right = cv.bezier_subdivide(ctrl, split)
    assert left.shape == right.shape == ctrl.shape
    np.testing.assert_allclose(cv.bezier_eval(left, s), cv.bezier_eval(ctrl, split * s), atol=1e-9)
    np.testing.assert_allclose(
        cv.bezier_eval(right, s), cv.bezier_eval(ctrl, split + (1 - split) * s), atol=1e-9
    )


@SETTINGS
@given(ctrl=polygons(1, 10), u=params(), times=st.integers(1, 4))
def test_degree_elevation_keeps_the_curve(ctrl, u, times):
    e = ctrl
    for _ in range(times):
        e = cv.bezier_elevate(e)
    assert e.shape[0] == ctrl.shape[0] + times
    np.testing.assert_allclose(cv.bezier_eval(e, u), cv.bezier_eval(ctrl, u), atol=1e-9)


@SETTINGS
@given(ctrl=polygons(2, 9))
def test_bezier_degree_is_number_of_vertices_minus_one(ctrl):
    # Δ_h^n P = n! h^n Δ^n P_0 (the power-basis leading coefficient) and Δ_h^(n+1) P = 0.
    n = ctrl.shape[0] - 1
    h = 1.0 / (n + 1)
    samples = cv.bezier_eval(ctrl, h * np.arange(n + 2))
    lead = np.diff(ctrl, n, axis=0)[0]
    np.testing.assert_allclose(
        np.diff(samples, n, axis=0)[0], math.factorial(n) * h**n * lead, atol=1e-8 * 2**n
    )
    np.testing.assert_allclose(np.diff(samples, n + 1, axis=0), 0.0, atol=1e-8 * 2**n)


# --------------------------------------------------------------------------------------
# Knot vectors
# --------------------------------------------------------------------------------------


def test_open_uniform_example_k2_four_points():
    np.testing.assert_array_equal(cv.open_uniform_knots(4, 2), [0, 0, 1, 2, 3, 3])


@pytest.mark.parametrize("n_ctrl,k", [(4, 2), (4, 4), (5, 3), (7, 4), (9, 2), (3, 3)])
def test_open_uniform_follows_the_1_based_formula(n_ctrl, k):
    n = n_ctrl - 1
    t = cv.open_uniform_knots(n_ctrl, k)
    assert t.size == n + k + 1
    for i in range(1, n + k + 2):  # 1-based, as docs/curves.md writes it
        expected = 0 if i <= k else (i - k if i <= n + 1 else n - k + 2)
        assert t[i - 1] == expected
    assert cv.bspline_param_range(t, k) == (0.0, n - k + 2)


def test_uniform_knots_example_and_translation_property():
    np.testing.assert_array_equal(cv.uniform_knots(3, 2), [0, 1, 2, 3, 4])
    t = cv.uniform_knots(8, 4)
    u = np.linspace(4.0, 7.0, 31)  # u and u - 1 both inside the valid range [3, 8]
    N, N_shift = cv.bspline_basis(t, 4, u), cv.bspline_basis(t, 4, u - 1)
    np.testing.assert_allclose(N[:, 1:], N_shift[:, :-1], atol=1e-12)  # N_i(u) = N_{i-1}(u-1)


@pytest.mark.parametrize(
    "knots,n_ctrl,k,message",
    [
        ([0, 1, 2, 1.5, 4, 5], 4, 2, "non-decreasing"),
        ([0, 0, 1, 2, 3], 4, 2, "entries"),
        ([0, 0, 1, 2, 3, 3, 4], 4, 2, "entries"),
        ([0, 0, 0, 1, 1, 1], 4, 2, "repeated"),
        ([0, 0, 0, 0, 1, 1, 1], 4, 3, "repeated"),
        ([0, 0, np.nan, 2, 3, 3], 4, 2, "finite"),
        ([[0, 0, 1], [2, 3, 3]], 4, 2, "1-D"),
    ],
)
def test_bad_knot_vectors_are_rejected_with_a_clear_message(knots, n_ctrl, k, message):
    with pytest.raises(ValueError, match=message):
        cv.validate_knots(knots, n_ctrl, k)
    ctrl = np.zeros((n_ctrl, 2))
    with pytest.raises(ValueError):
        cv.bspline_eval(ctrl, k, knots, 0.5)


def test_order_outside_the_allowed_range_is_rejected():
    ctrl = np.random.default_rng(1).normal(size=(4, 2))
    with pytest.raises(ValueError, match="exceeds the number of control points"):
        cv.bspline_eval(ctrl, 5, None, 0.5)
    with pytest.raises(ValueError, match="at least"):
        cv.open_uniform_knots(4, 0)
    with pytest.raises(ValueError, match="integer"):
        cv.bspline_eval(ctrl, 2.5, None, 0.5)


def test_parameters_outside_the_valid_range_are_rejected():
    t = cv.uniform_knots(5, 3)  # valid range [2, 5]
    ctrl = np.zeros((5, 2))
    cv.bspline_eval(ctrl, 3, t, [2.0, 5.0])
    with pytest.raises(ValueError, match="valid range"):
        cv.bspline_eval(ctrl, 3, t, 1.5)
    with pytest.raises(ValueError, match="valid range"):
        cv.bspline_basis(t, 3, 5.5)


# --------------------------------------------------------------------------------------
# B-spline basis (Cox–de Boor, half-open spans, 0/0 = 0)
# --------------------------------------------------------------------------------------


def test_order_one_spans_are_half_open_and_the_last_is_closed():
    t = np.array([0.0, 1.0, 2.0, 3.0])  # 3 order-1 functions
    N = cv.bspline_basis(t, 1, [0.0, 0.5, 1.0, 2.0, 2.5, 3.0])
    np.testing.assert_array_equal(
        N, [[1, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 1], [0, 0, 1]]
    )
    # k = 2 with a double knot at 1 (a C^-1 join): at u = 1 the half-open rule takes the span
    # on the right, [1, 2); u_max = 2 belongs to the last non-empty span, closed there.
    t = np.array([0.0, 0.0, 1.0, 1.0, 2.0, 2.0])
    N = cv.bspline_basis(t, 2, [0.5, 1.0, 2.0])
    np.testing.assert_allclose(N, [[0.5, 0.5, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], atol=1e-15)


def test_zero_over_zero_terms_vanish():
    t = cv.open_uniform_knots(5, 4)  # four-fold end knots: many 0/0 terms
    N = cv.bspline_basis(t, 4, np.linspace(0, 2, 21))
    assert np.all(np.isfinite(N))
    np.testing.assert_allclose(N[0], [1, 0, 0, 0, 0])
    np.testing.assert_allclose(N[-1], [0, 0, 0, 0, 1])


def test_open_uniform_k2_basis_is_the_hat_functions():
    t = cv.open_uniform_knots(4, 2)  # [0 0 1 2 3 3]
    u = np.array([0.0, 0.5, 1.0, 1.25, 2.0, 2.75, 3.0])
    expected = [
        [1, 0, 0, 0],
        [0.5, 0.5, 0, 0],
        [0, 1, 0, 0],
        [0, 0.75, 0.25, 0],
        [0, 0, 1, 0],
        [0, 0, 0.25, 0.75],
        [0, 0, 0, 1],
    ]
    np.testing.assert_allclose(cv.bspline_basis(t, 2, u), expected, atol=1e-15)


@SETTINGS
@given(data=st.data())
def test_bspline_partition_of_unity_and_non_negative(data):
    n = data.draw(st.integers(1, 10))
    k = data.draw(st.integers(1, n))
    t = data.draw(knot_vectors(n, k))
    u = random_params(t, k, seed=data.draw(st.integers(0, 1000)))
    N = cv.bspline_basis(t, k, u)
    assert N.shape == (u.size, n)
    assert np.all(N >= -1e-15)
    np.testing.assert_allclose(N.sum(axis=1), 1.0, atol=1e-12)
    # the derivatives of a partition of unity sum to zero
    if k >= 2:
        dN = cv.bspline_basis_derivative(t, k, u)
        np.testing.assert_allclose(dN.sum(axis=1), 0.0, atol=1e-9 * (1 + np.abs(dN).max()))


@SETTINGS
@given(data=st.data())
def test_bspline_basis_support_is_k_spans(data):
    n = data.draw(st.integers(2, 10))
    k = data.draw(st.integers(2, n))
    t = data.draw(knot_vectors(n, k))
    u = random_params(t, k, m=200)
    N = cv.bspline_basis(t, k, u)
    for i in range(n):
        outside = (u < t[i]) | (u > t[i + k])
        assert np.all(N[outside, i] == 0)
    # at most k functions are non-zero at any parameter
    assert np.all((N > 0).sum(axis=1) <= k)


@SETTINGS
@given(spline=bsplines(), seed=st.integers(0, 1000))
def test_bspline_local_control(spline, seed):
    ctrl, k, t, _ = spline
    n = ctrl.shape[0]
    rng = np.random.default_rng(seed)
    i = int(rng.integers(n))
    moved = ctrl.copy()
    moved[i] += rng.normal(size=ctrl.shape[1]) + 1.0
    u = random_params(t, k, m=300, seed=seed)
    diff = np.abs(cv.bspline_eval(moved, k, t, u) - cv.bspline_eval(ctrl, k, t, u)).max(axis=1)
    changed = diff > 1e-12
    # only parameters in [t_i, t_{i+k}] feel the move ...
    assert np.all((u[changed] >= t[i]) & (u[changed] <= t[i + k]))
    # ... which covers at most k non-empty knot spans
    spans = np.unique(np.searchsorted(t, u[changed], side="right"))
    assert spans.size <= k


@SETTINGS
@given(data=st.data())
def test_bspline_degree_is_k_minus_1_whatever_the_number_of_vertices(data):
    k = data.draw(st.integers(2, 5))
    for n in (k, k + 2, k + 7):
        ctrl = data.draw(arrays(np.float64, (n, 2), elements=coords))
        t = cv.open_uniform_knots(n, k)
        for j in range(k - 1, n):  # every non-empty span: a polynomial of degree k - 1
            h = (t[j + 1] - t[j]) / (k + 1)
            samples = cv.bspline_eval(ctrl, k, t, t[j] + h * (0.5 + np.arange(k + 1)))
            np.testing.assert_allclose(np.diff(samples, k, axis=0), 0.0, atol=1e-8)


@SETTINGS
@given(ctrl=polygons(2, 12), u=params())
def test_open_uniform_bspline_of_order_n_plus_1_is_the_bezier_curve(ctrl, u):
    n1 = ctrl.shape[0]
    t = cv.open_uniform_knots(n1, n1)
    np.testing.assert_array_equal(t, [0] * n1 + [1] * n1)
    np.testing.assert_allclose(cv.bspline_eval(ctrl, n1, t, u), cv.bezier_eval(ctrl, u), atol=1e-9)
    np.testing.assert_allclose(
        cv.bspline_derivative(ctrl, n1, t, u),
        cv.bezier_eval(cv.bezier_derivative(ctrl), u),
        atol=1e-8,
    )


@SETTINGS
@given(ctrl=polygons(2, 10), data=st.data())
def test_open_uniform_bspline_interpolates_ends_tangent_to_end_legs(ctrl, data):
    n = ctrl.shape[0]
    k = data.draw(st.integers(2, n))
    t = cv.open_uniform_knots(n, k)
    lo, hi = cv.bspline_param_range(t, k)
    ends = cv.bspline_eval(ctrl, k, t, [lo, hi])
    np.testing.assert_allclose(ends, ctrl[[0, -1]], atol=1e-12)
    d = cv.bspline_derivative(ctrl, k, t, [lo, hi])
    # end derivatives are (k-1) (B_1 - B_0) / (t_k - t_1) and the mirror image
    np.testing.assert_allclose(d[0], (k - 1) * (ctrl[1] - ctrl[0]) / (t[k] - t[1]), atol=1e-9)
    np.testing.assert_allclose(
        d[1], (k - 1) * (ctrl[-1] - ctrl[-2]) / (t[n + k - 2] - t[n - 1]), atol=1e-9
    )


@SETTINGS
@given(spline=bsplines(rational=True), seed=st.integers(0, 2**31 - 1))
def test_bspline_and_nurbs_convex_hull(spline, seed):
    ctrl, k, t, w = spline
    u = random_params(t, k, seed=seed % 1000)
    dirs = np.random.default_rng(seed).normal(size=(16, ctrl.shape[1]))
    for weights in (None, w):
        pts = cv.bspline_eval(ctrl, k, t, u, weights)
        N = cv.bspline_basis(t, k, u) * (1.0 if weights is None else weights)
        N = N / N.sum(axis=1, keepdims=True)  # the (rational) weights of the combination
        assert np.all(N >= 0)
        np.testing.assert_allclose(N @ ctrl, pts, atol=1e-9)
        proj_c, proj_p = ctrl @ dirs.T, pts @ dirs.T
        assert np.all(proj_c.max(axis=0) >= proj_p.max(axis=0) - 1e-9)
        # strong (local) form: each point is inside the hull of the k active vertices
        span = np.searchsorted(t, u, side="right") - 1
        span = np.clip(span, k - 1, ctrl.shape[0] - 1)
        for row, j in enumerate(span):
            active = N[row, max(j - k + 1, 0) : j + 1].sum()
            assert active == pytest.approx(1.0, abs=1e-12)


@SETTINGS
@given(
    spline=bsplines(dims=(3,), rational=True),
    A=arrays(np.float64, (3, 3), elements=st.floats(-3, 3, width=64)),
    b=arrays(np.float64, 3, elements=coords),
)
def test_bspline_and_nurbs_affine_invariance(spline, A, b):
    ctrl, k, t, w = spline
    u = random_params(t, k)
    for weights in (None, w):
        lhs = cv.bspline_eval(ctrl @ A.T + b, k, t, u, weights)
        rhs = cv.bspline_eval(ctrl, k, t, u, weights) @ A.T + b
        np.testing.assert_allclose(lhs, rhs, atol=1e-8)


@SETTINGS
@given(spline=bsplines(rational=True))
def test_bspline_and_nurbs_derivatives_match_finite_differences(spline):
    ctrl, k, t, w = spline
    lo, hi = cv.bspline_param_range(t, k)
    breaks = np.unique(t)
    rng = np.random.default_rng(3)
    u = rng.uniform(lo, hi, 20)
    gap = np.min(np.abs(u[:, None] - breaks[None, :]), axis=1)
    u = u[gap > 1e-3]  # finite differences must not straddle a knot
    assume(u.size > 0)
    h = 1e-6
    scale = 1 + np.abs(ctrl).max()
    for weights in (None, w):
        f = lambda x, weights=weights: cv.bspline_eval(ctrl, k, t, x, weights)  # noqa: E731
        fd1 = (f(u + h) - f(u - h)) / (2 * h)
        d1 = cv.bspline_derivative(ctrl, k, t, u, weights)
        np.testing.assert_allclose(d1, fd1, atol=1e-4 * scale * (1 + np.abs(d1).max()))
        if k >= 3:
            h2 = 1e-4
            fd2 = (f(u + h2) - 2 * f(u) + f(u - h2)) / h2**2
            d2 = cv.bspline_derivative(ctrl, k, t, u, weights, order=2)
            np.testing.assert_allclose(d2, fd2, atol=1e-3 * scale * (1 + np.abs(d2).max()))
    # the derivative B-spline of bspline_derivative_ctrl is the same curve
    c1, k1, t1 = cv.bspline_derivative_ctrl(ctrl, k, t)
    assert k1 == k - 1 and c1.shape[0] == ctrl.shape[0] - 1
    if k1 >= 1:
        try:
            np.testing.assert_allclose(
                cv.bspline_eval(c1, k1, t1, u),
                cv.bspline_derivative(ctrl, k, t, u),
                atol=1e-9 * scale,
            )
        except ValueError:  # an interior knot of multiplicity k has no derivative B-spline
            pass


# --------------------------------------------------------------------------------------
# NURBS conics
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize("radius", [1.0, 0.37, 12.5])
def test_nurbs_circle_is_exact(radius):
    ctrl, w, t, k = cv.nurbs_circle(radius, center=(0.5, -2.0))
    assert ctrl.shape == (9, 2) and w.shape == (9,) and k == 3
    np.testing.assert_array_equal(t, [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4])
    np.testing.assert_allclose(w[1], math.sqrt(0.5))
    u = np.concatenate([np.linspace(0, 4, 4001), np.random.default_rng(0).uniform(0, 4, 2000)])
    p = cv.bspline_eval(ctrl, k, t, u, w) - (0.5, -2.0)
    assert np.abs(np.linalg.norm(p, axis=1) - radius).max() <= 1e-12 * max(1.0, radius)
    # tangents are perpendicular to the radius; the curve closes on itself
    d = cv.bspline_derivative(ctrl, k, t, u, w)
    assert np.abs(np.sum(d * p, axis=1)).max() <= 1e-9 * radius**2
    np.testing.assert_allclose(p[0], p[4000], atol=1e-15)
    # all angles are covered: the polar angle increases monotonically
    ang = np.unwrap(np.arctan2(p[:4001, 1], p[:4001, 0]))
    assert np.all(np.diff(ang) > 0) and ang[-1] - ang[0] == pytest.approx(2 * np.pi)


@pytest.mark.parametrize(
    "start,end", [(0.0, 1.0), (-np.pi / 2, np.pi / 2), (0.3, 5.0), (2.0, -1.0)]
)
def test_nurbs_arcs_are_exact(start, end):
    arc = cv.nurbs_arc(2.0, start, end)
    lo, hi = cv.bspline_param_range(arc.knots, arc.k)
    p = cv.bspline_eval(arc.ctrl, arc.k, arc.knots, np.linspace(lo, hi, 999), arc.weights)
    assert np.abs(np.linalg.norm(p, axis=1) - 2.0).max() <= 1e-12
    np.testing.assert_allclose(p[0], 2 * np.array([np.cos(start), np.sin(start)]), atol=1e-14)
    np.testing.assert_allclose(p[-1], 2 * np.array([np.cos(end), np.sin(end)]), atol=1e-14)


# --------------------------------------------------------------------------------------
# Joining curves (parametric continuity)
# --------------------------------------------------------------------------------------


@SETTINGS
@given(a=polygons(3, 8, dims=(3,)), b=polygons(3, 8, dims=(3,)))
def test_join_helpers_reach_the_requested_parametric_continuity(a, b):
    b1 = cv.make_c1_join(a, b)
    b2 = cv.make_c2_join(a, b)
    assert cv.join_continuity(a, b1) >= 1
    assert cv.join_continuity(a, b2) == 2
    na, nb = a.shape[0] - 1, b.shape[0] - 1
    # C1: the same first derivative vector n_a (a_n - a_{n-1}) = n_b (b_1 - b_0)
    np.testing.assert_allclose(
        nb * (b1[1] - b1[0]), na * (a[-1] - a[-2]), atol=1e-9 * (1 + np.abs(a).max()) * na
    )
    # check against the curves themselves, not just the control points
    ea = cv.bezier_eval(cv.bezier_derivative(cv.bezier_derivative(a)), 1.0)
    eb = cv.bezier_eval(cv.bezier_derivative(cv.bezier_derivative(b2)), 0.0)
    np.testing.assert_allclose(eb, ea, atol=1e-8 * (1 + np.abs(ea).max()))


@SETTINGS
@given(a=polygons(3, 8, dims=(2,)), b=polygons(4, 8, dims=(2,)), order=st.integers(0, 3))
def test_make_join_matches_derivatives_up_to_order(a, b, order):
    bj = cv.make_join(a, b, order)
    assert cv.join_continuity(a, bj, max_order=order) == order
    np.testing.assert_array_equal(bj[order + 1 :], b[order + 1 :])


def test_join_continuity_levels():
    a = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 1.0], [3.0, 1.0]])
    # not touching
    assert cv.join_continuity(a, a + 10.0) == -1
    # touching with a kink: C0 only
    b = np.array([[3.0, 1.0], [3.0, 3.0], [4.0, 4.0], [5.0, 3.0]])
    assert cv.join_continuity(a, b) == 0
    # same tangent direction, different speed: G1 but parametrically only C0
    b = np.array([[3.0, 1.0], [5.0, 1.0], [6.0, 2.0], [7.0, 0.0]])
    assert cv.join_continuity(a, b) == 0
    # matching first derivative: C1 (second derivatives differ)
    b = np.array([[3.0, 1.0], [4.0, 1.0], [6.0, 4.0], [7.0, 0.0]])
    assert cv.join_continuity(a, b) == 1
    # a straight line continued by a straight line at the same speed: C2 (and beyond)
    line = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0]])
    assert cv.join_continuity(line, line + 3.0) == 2
    # curves of different degrees: line of degree 1, then degree 3 at the same speed
    assert cv.join_continuity(np.array([[0.0, 0.0], [3.0, 3.0]]), line + 3.0) == 2


def test_join_rejects_mismatched_inputs():
    with pytest.raises(ValueError, match="dimensions"):
        cv.join_continuity(np.zeros((3, 2)), np.zeros((3, 3)))
    with pytest.raises(ValueError, match="degree"):
        cv.make_c2_join(np.random.rand(4, 2), np.random.rand(2, 2))


def test_named_knot_vectors_in_scene_files():
    """``knots = "uniform" | "open-uniform"`` (and ``knots_u`` / ``knots_v``) name the two
    standard vectors: the same surface as writing the numbers out; any other string is a
    scene error naming the key and the choices (it used to reach numpy's float()."""
    from raytrace import geometry
    from raytrace.errors import SceneError
    from raytrace.scene import scene_from_dict

    pts = [[[x, y, 0.3 * ((x + y) % 2)] for y in range(5)] for x in range(4)]

    def mesh(**knots):
        obj = {"type": "bspline_surface", "points": pts, "order": [3, 3], "material": "m",
               **knots}  # fmt: skip
        s = scene_from_dict(
            {
                "camera": {"type": "perspective", "position": [0, 0, 9], "look_at": [0, 0, 0]},
                "materials": {"m": {"diffuse": 0.5}},
                "objects": [obj],
            },
            "t.toml",
        )
        return geometry.build(s).mesh(0).vertices

    written = mesh(knots_u=cv.uniform_knots(4, 3).tolist(),
                   knots_v=cv.open_uniform_knots(5, 3).tolist())  # fmt: skip
    named = mesh(knots_u="uniform", knots_v="open-uniform")
    assert np.array_equal(written, named)
    # open-uniform interpolates the net's corners, uniform does not
    ou = mesh(knots_u="open-uniform", knots_v="open-uniform")
    assert np.abs(ou - [3.0, 4.0, 0.3]).sum(axis=1).min() < 1e-9
    assert np.abs(mesh(knots_u="uniform") - [3.0, 4.0, 0.3]).sum(axis=1).min() > 1e-3
    with pytest.raises(SceneError, match=r'objects\[0\]\.knots_v: expected "uniform", "open-un'):
        mesh(knots_v="clamped")
