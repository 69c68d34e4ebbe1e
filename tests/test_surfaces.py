"""Tests of the curved-surface tessellation (raytrace.geometry.bezier, tensor, lathe, sweep;
docs/surfaces.md): tessellation error measured against the exact surfaces, normals,
winding, watertightness, the Utah teapot, lathes and swept tubes."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from raytrace.geometry import curves as cv
from raytrace.geometry.bezier import (
    TEAPOT_BPT,
    bezier_patches,
    load_bpt,
    teapot_patches,
)
from raytrace.geometry.lathe import lathe
from raytrace.geometry.sweep import rotation_minimising_frames, sweep
from raytrace.geometry.tensor import bspline_surface

FEW = settings(max_examples=8, deadline=None)


# --------------------------------------------------------------------------------------
# Measuring helpers (independent of the module's own error estimate)
# --------------------------------------------------------------------------------------


def closest_points_on_triangles(p, a, b, c):
    """Closest point of each triangle (a, b, c) to p, all (m, 3) (Ericson, RTCD 5.1.5)."""
    ab, ac, ap = b - a, c - a, p - a
    dot = lambda x, y: np.einsum("ij,ij->i", x, y)  # noqa: E731
    d1, d2 = dot(ab, ap), dot(ac, ap)
    bp = p - b
    d3, d4 = dot(ab, bp), dot(ac, bp)
    cp = p - c
    d5, d6 = dot(ab, cp), dot(ac, cp)
    vc = d1 * d4 - d3 * d2
    vb = d5 * d2 - d1 * d6
    va = d3 * d6 - d5 * d4
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = 1.0 / (va + vb + vc)
        cands = [
            a,
            b,
            a + (d1 / (d1 - d3))[:, None] * ab,
            c,
            a + (d2 / (d2 - d6))[:, None] * ac,
            b + ((d4 - d3) / ((d4 - d3) + (d5 - d6)))[:, None] * (c - b),
            a + (vb * denom)[:, None] * ab + (vc * denom)[:, None] * ac,
        ]
    conds = [
        (d1 <= 0) & (d2 <= 0),
        (d3 >= 0) & (d4 <= d3),
        (vc <= 0) & (d1 >= 0) & (d3 <= 0),
        (d6 >= 0) & (d5 <= d6),
        (vb <= 0) & (d2 >= 0) & (d6 <= 0),
        (va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0),
        np.ones(p.shape[0], dtype=bool),
    ]
    out = cands[-1].copy()
    for cond, cand in reversed(list(zip(conds, cands))):
        out[cond] = cand[cond]
    return out


def sq_dist(p, q):
    """Squared distances between point sets p (m, d) and q (n, d): (m, n)."""
    return np.maximum((p**2).sum(axis=1)[:, None] - 2.0 * p @ q.T + (q**2).sum(axis=1)[None], 0.0)


def point_mesh_distance(points, V, F, reach):
    """Exact distance from each point to a triangle mesh, for distances up to ``reach``
    (farther points report a distance > reach).  Bounding-sphere pruned brute force."""
    tri = V[F]
    centre = tri.mean(axis=1)
    rad = np.linalg.norm(tri - centre[:, None], axis=2).max(axis=1)
    lo, hi = points.min(axis=0) - reach - rad.max(), points.max(axis=0) + reach + rad.max()
    near = np.all((centre >= lo) & (centre <= hi), axis=1)
    tri, centre, rad = tri[near], centre[near], rad[near]
    out = np.empty(points.shape[0])
    for s in range(0, points.shape[0], 128):
        p = points[s : s + 128]
        dc = np.sqrt(sq_dist(p, centre))
        upper = dc.min(axis=1, keepdims=True)  # the centroid lies on its triangle
        pi, ti = np.nonzero(dc - rad[None] <= upper + 1e-12)
        q = closest_points_on_triangles(p[pi], tri[ti, 0], tri[ti, 1], tri[ti, 2])
        best = np.full(p.shape[0], np.inf)
        np.minimum.at(best, pi, np.linalg.norm(q - p[pi], axis=1))
        out[s : s + 128] = best
    return out


def distance_to_polyline(points, line, window=24):
    """Distance from points (m, d) to a densely sampled curve ``line`` (n, d): nearest of
    every ``window``-th vertex, then exact point-segment distances around it."""
    coarse = np.arange(0, line.shape[0], window)
    out = np.empty(points.shape[0])
    offs = np.arange(-window - 1, window + 1)
    for s in range(0, points.shape[0], 2048):
        p = points[s : s + 2048]
        c = coarse[np.argmin(sq_dist(p, line[coarse]), axis=1)]
        i = np.clip(c[:, None] + offs[None], 0, line.shape[0] - 2)  # segment starts
        a, b = line[i], line[i + 1]
        ab = b - a
        t = np.sum((p[:, None] - a) * ab, axis=2) / np.maximum(np.sum(ab * ab, axis=2), 1e-300)
        t = np.clip(t, 0, 1)
        out[s : s + 2048] = np.linalg.norm(p[:, None] - (a + t[..., None] * ab), axis=2).min(axis=1)
    return out


def mesh_sample_points(V, F, per_face=3, seed=0):
    """Centroids, edge midpoints and random points of every triangle."""
    rng = np.random.default_rng(seed)
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    pts = [(a + b + c) / 3, (a + b) / 2, (b + c) / 2, (c + a) / 2]
    for _ in range(per_face):
        r = rng.random((F.shape[0], 2))
        flip = r.sum(axis=1) > 1
        r[flip] = 1 - r[flip]
        pts.append(a + r[:, :1] * (b - a) + r[:, 1:] * (c - a))
    return np.concatenate(pts)


def bezier_patch_eval(P, u, v):
    """Independent Bernstein evaluation of one patch P[i=u][j=v] on a u x v grid."""
    Bu = cv.bernstein_basis(P.shape[0] - 1, u)
    Bv = cv.bernstein_basis(P.shape[1] - 1, v)
    return np.einsum("ai,ijd,bj->abd", Bu, P, Bv)


def bernstein_derivatives(n, u):
    """dB_{n,i}/du = n (B_{n-1,i-1} - B_{n-1,i}), as an (m, n + 1) array."""
    diff = (np.eye(n + 1, k=1) - np.eye(n + 1))[:-1]  # row j: -1 at j, +1 at j + 1
    return n * cv.bernstein_basis(n - 1, u) @ diff


def bezier_patch_partials(P, u, v):
    """Point and partials of patch P at the parameter pairs (u[m], v[m])."""
    Bu, Bv = cv.bernstein_basis(P.shape[0] - 1, u), cv.bernstein_basis(P.shape[1] - 1, v)
    dBu, dBv = bernstein_derivatives(P.shape[0] - 1, u), bernstein_derivatives(P.shape[1] - 1, v)
    S = np.einsum("mi,ijd,mj->md", Bu, P, Bv)
    return S, np.einsum("mi,ijd,mj->md", dBu, P, Bv), np.einsum("mi,ijd,mj->md", Bu, P, dBv)


def distance_to_bezier_patch(P, q, iters=12, params=False):
    """Upper bound on the distance from points q to patch P: the distance to a surface
    point found by Gauss-Newton from the nearest of a dense sample grid (and its (u, v))."""
    g = np.linspace(0, 1, 65)
    grid = bezier_patch_eval(P, g, g).reshape(-1, 3)
    d2 = (q**2).sum(axis=1)[:, None] - 2.0 * q @ grid.T + (grid**2).sum(axis=1)[None]
    best = np.argmin(d2, axis=1)
    u, v = g[best // 65], g[best % 65]
    dist = np.linalg.norm(q - grid[best], axis=1)
    for _ in range(iters):
        S, Su, Sv = bezier_patch_partials(P, u, v)
        r = S - q
        J = np.stack([Su, Sv], axis=2)  # (m, 3, 2)
        JTJ = np.einsum("mki,mkj->mij", J, J) + 1e-12 * np.eye(2)
        step = np.linalg.solve(JTJ, np.einsum("mki,mk->mi", J, r)[..., None])[..., 0]
        u, v = np.clip(u - step[:, 0], 0, 1), np.clip(v - step[:, 1], 0, 1)
        S = bezier_patch_partials(P, u, v)[0]
        dist = np.minimum(dist, np.linalg.norm(S - q, axis=1))
    return (dist, u, v) if params else dist


def check_mesh_basics(V, F, N):
    assert V.dtype == np.float64 and V.ndim == 2 and V.shape[1] == 3
    assert F.dtype == np.int64 and F.ndim == 2 and F.shape[1] == 3
    assert N.dtype == np.float64 and N.shape == V.shape
    assert np.all(np.isfinite(V)) and np.all(np.isfinite(N))
    np.testing.assert_allclose(np.linalg.norm(N, axis=1), 1.0, atol=1e-12)
    assert F.min() >= 0 and F.max() < V.shape[0]
    # counter-clockwise seen from the side the normals point to
    fn = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    assert np.all(np.linalg.norm(fn, axis=1) > 0)  # no zero-area triangles
    agree = np.einsum("ij,ij->i", fn, N[F].sum(axis=1)) > 0
    # Where a random control net folds the surface over itself, dP/du x dP/dv changes
    # sign, and a triangle straddling the fold has corner normals on both sides (seen:
    # (0,0,1), (0,0,1), (0,0,-1)); no winding can agree with those.  The winding property
    # is asserted on the triangles whose three corner normals point to one side.
    nf = N[F]
    one_side = (
        (np.einsum("ij,ij->i", nf[:, 0], nf[:, 1]) > 0)
        & (np.einsum("ij,ij->i", nf[:, 1], nf[:, 2]) > 0)
        & (np.einsum("ij,ij->i", nf[:, 0], nf[:, 2]) > 0)
    )
    assert agree[one_side].mean() > 0.995


def boundary_edges(V, F, decimals=9):
    """Edges used by one triangle only, after merging vertices at the same position."""
    _, inv = np.unique(np.round(V, decimals), axis=0, return_inverse=True)
    Fm = inv.reshape(-1)[F]
    E = np.sort(np.concatenate([Fm[:, [0, 1]], Fm[:, [1, 2]], Fm[:, [2, 0]]]), axis=1)
    edges, counts = np.unique(E, axis=0, return_counts=True)
    pos = np.zeros((inv.max() + 1, 3))
    pos[inv.reshape(-1)] = V
    return pos, edges[counts == 1], counts


# --------------------------------------------------------------------------------------
# Bézier patches
# --------------------------------------------------------------------------------------

patch_coords = st.floats(-2.0, 2.0, allow_nan=False, width=64)


@FEW
@given(
    P=arrays(np.float64, (4, 4, 3), elements=patch_coords), tol=st.sampled_from([0.05, 0.02, 0.01])
)
def test_bicubic_patch_meets_the_tolerance_both_ways(P, tol):
    # a unit grid with small random x, y offsets (|offset| <= 0.15 keeps the patch a graph
    # over the xy plane, so the closest-point search below is well posed) and heights in
    # [-2, 2]: strongly curved, but not folded onto itself
    base = np.stack(
        [*np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij"), np.zeros((4, 4))], axis=2
    )
    P = base + P * [0.075, 0.075, 1.0]
    V, F, N = bezier_patches(P[None], tol)
    check_mesh_basics(V, F, N)
    # surface -> mesh: exact point-triangle distance of dense surface samples
    g = np.concatenate([np.linspace(0, 1, 41), np.random.default_rng(1).random(20)])
    samples = bezier_patch_eval(P, g, g).reshape(-1, 3)
    assert point_mesh_distance(samples, V, F, 10 * tol).max() <= tol * (1 + 1e-9)
    # mesh -> surface: each mesh point is within tol of a surface point we can exhibit
    q = mesh_sample_points(V, F, per_face=1)
    assert distance_to_bezier_patch(P, q).max() <= tol * (1 + 1e-6)
    # vertices lie on the surface and carry its analytic normal dP/du x dP/dv
    near, u, v = distance_to_bezier_patch(P, V, iters=20, params=True)
    assert near.max() <= 1e-9
    _, Su, Sv = bezier_patch_partials(P, u, v)
    n = np.cross(Su, Sv)
    length = np.linalg.norm(n, axis=1)
    regular = length > 1e-2 * length.max()
    np.testing.assert_allclose(N[regular], n[regular] / length[regular, None], atol=1e-6)


def test_patches_of_other_degrees():
    rng = np.random.default_rng(5)
    g3, g4 = np.linspace(0, 2, 3), np.linspace(0, 3, 5)
    P = np.stack([*np.meshgrid(g3, g4, indexing="ij"), np.zeros((3, 5))], axis=2)
    P = P + 0.3 * rng.normal(size=(3, 5, 3))
    tol = 5e-3
    # two biquadratic x quartic patches
    V, F, N = bezier_patches(np.stack([P, P + [0, 0, 1.0]]), tol)
    check_mesh_basics(V, F, N)
    g = np.linspace(0, 1, 41)
    for Q in (P, P + [0, 0, 1.0]):
        samples = bezier_patch_eval(Q, g, g).reshape(-1, 3)
        assert point_mesh_distance(samples, V, F, 10 * tol).max() <= tol


def test_coarser_tolerance_gives_fewer_triangles():
    P = teapot_patches()[4:8]
    sizes = [bezier_patches(P, tol)[1].shape[0] for tol in (0.1, 0.01, 0.001)]
    assert sizes[0] < sizes[1] < sizes[2]


def test_flat_patch_needs_two_triangles_and_has_the_plane_normal():
    g = np.linspace(0.0, 3.0, 4)
    P = np.stack([*np.meshgrid(g, g, indexing="ij"), np.full((4, 4), 2.0)], axis=2)
    V, F, N = bezier_patches(P, 1e-3)
    assert F.shape[0] == 2
    np.testing.assert_allclose(N, np.tile([0.0, 0.0, 1.0], (V.shape[0], 1)))


def test_bad_patch_input_is_rejected():
    with pytest.raises(ValueError, match="tolerance"):
        bezier_patches(np.random.rand(1, 4, 4, 3), 0.0)
    with pytest.raises(ValueError, match="patches"):
        bezier_patches(np.random.rand(2, 4, 4, 2), 0.1)


# --------------------------------------------------------------------------------------
# The Utah teapot
# --------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def teapot():
    return teapot_patches()


@pytest.fixture(scope="module")
def teapot_mesh(teapot):
    return bezier_patches(teapot, 5e-3)


def test_scene_copy_of_the_teapot_is_the_package_data():
    # scenes/teapot.toml reads scenes/data/teapot.bpt by path; the built-in teapot is the
    # package data file raytrace/geometry/data/teapot.bpt.  The two must not drift apart.
    scene_copy = Path(__file__).resolve().parents[1] / "scenes" / "data" / "teapot.bpt"
    assert scene_copy.read_bytes() == TEAPOT_BPT.read_bytes()


def test_teapot_file_has_32_patches_on_306_vertices(teapot):
    rows = [r for r in TEAPOT_BPT.read_text().splitlines() if r and not r.startswith("#")]
    assert int(rows[0]) == 32 and int(rows[33]) == 306 and len(rows) == 1 + 32 + 1 + 306
    idx = np.array([[int(x) for x in r.split(",")] for r in rows[1:33]])
    assert idx.min() == 1 and idx.max() == 306
    assert teapot.shape == (32, 4, 4, 3)
    assert teapot[..., 2].min() == 0.0 and teapot[..., 2].max() == 3.15
    # rim, body, lid and bottom are four copies turned by 90 degrees about z
    quarter = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    for first in (0, 4, 8, 20, 24, 28):
        for j in range(1, 4):
            turned = [teapot[first] @ np.linalg.matrix_power(quarter, r).T for r in range(4)]
            assert min(np.abs(t - teapot[first + j]).max() for t in turned) == 0.0
    # handle and spout halves are mirror images in y
    for a in (12, 14, 16, 18):
        np.testing.assert_array_equal(teapot[a + 1][::-1] * [1, -1, 1], teapot[a])


def test_teapot_mesh_is_valid(teapot_mesh):
    V, F, N = teapot_mesh
    check_mesh_basics(V, F, N)
    lo, hi = V.min(axis=0), V.max(axis=0)
    np.testing.assert_allclose(lo[2], 0.0, atol=1e-12)
    np.testing.assert_allclose(hi[2], 3.15, atol=1e-12)
    assert -3.0 <= lo[0] < -2.9 and 3.4 < hi[0] <= 3.525


def test_teapot_normals_point_outward_on_the_body(teapot):
    V, F, N = bezier_patches(teapot[4:12], 5e-3)
    radial = V * [1.0, 1.0, 0.0]
    outward = np.einsum("ij,ij->i", N, radial) > 0
    assert outward.mean() > 0.99
    # the rim is an arch over the circle r = 1.45, z = 2.4: normals point away from it
    Vr, _, Nr = bezier_patches(teapot[0:4], 5e-3)
    r = np.hypot(Vr[:, 0], Vr[:, 1])
    away = np.stack([Vr[:, 0] / r * (r - 1.45), Vr[:, 1] / r * (r - 1.45), Vr[:, 2] - 2.4], axis=1)
    assert np.mean(np.einsum("ij,ij->i", Nr, away) > 0) > 0.99
    # the bottom faces down
    Vb, _, Nb = bezier_patches(teapot[28:32], 5e-3)
    assert np.all(Nb[:, 2] <= 1e-9)  # horizontal where it turns up into the body at r = 1.5
    assert np.all(Nb[np.hypot(Vb[:, 0], Vb[:, 1]) < 1.4, 2] < -0.5)


def test_teapot_poles_have_axis_normals(teapot_mesh):
    V, F, N = teapot_mesh
    on_axis = np.hypot(V[:, 0], V[:, 1]) < 1e-12
    top = on_axis & (V[:, 2] == 3.15)
    bottom = on_axis & (V[:, 2] == 0.0)
    assert top.any() and bottom.any()
    np.testing.assert_allclose(N[top], np.tile([0, 0, 1.0], (top.sum(), 1)), atol=1e-5)
    np.testing.assert_allclose(N[bottom], np.tile([0, 0, -1.0], (bottom.sum(), 1)), atol=1e-5)


def test_teapot_patches_meet_without_cracks(teapot):
    # rim + body + bottom are one surface whose only boundary is the rim's inner circle
    sel = list(range(0, 12)) + list(range(28, 32))
    V, F, _ = bezier_patches(teapot[sel], 1e-2)
    pos, edges, counts = boundary_edges(V, F)
    assert counts.max() == 2
    ends = pos[edges.ravel()]
    np.testing.assert_allclose(ends[:, 2], 2.4, atol=1e-12)
    assert np.all(np.abs(np.hypot(ends[:, 0], ends[:, 1]) - 1.4) < 0.01)
    # the lid alone: its only boundary is its rim at z = 2.4
    V, F, _ = bezier_patches(teapot[20:28], 1e-2)
    pos, edges, counts = boundary_edges(V, F)
    assert counts.max() == 2
    np.testing.assert_allclose(pos[edges.ravel(), 2], 2.4, atol=1e-12)


@pytest.mark.parametrize("which", [12, 16, 20, 25])  # handle, spout, lid knob, lid
def test_teapot_patches_meet_the_tolerance(teapot, teapot_mesh, which):
    V, F, _ = teapot_mesh
    P = teapot[which]
    g = np.linspace(0, 1, 33)
    samples = bezier_patch_eval(P, g, g).reshape(-1, 3)
    assert point_mesh_distance(samples, V, F, 0.05).max() <= 5e-3


def test_load_bpt_reads_the_bpt_layout_too(tmp_path, teapot):
    lines = ["2"]
    for P in teapot[:2]:
        lines.append("3 3")
        lines += [" ".join(repr(float(x)) for x in P[i, j]) for j in range(4) for i in range(4)]
    path = tmp_path / "two.bpt"
    path.write_text("\n".join(lines) + "\n")
    np.testing.assert_array_equal(load_bpt(path), teapot[:2])
    bad = tmp_path / "bad.bpt"
    bad.write_text("2\n1,2,3\n")
    with pytest.raises(ValueError, match="line 2: expected the degrees du dv of patch 1"):
        load_bpt(bad)


_QUAD = "0 0 0\n1 0 0\n0 1 0\n1 1 1\n"


@pytest.mark.parametrize(
    "text, message",
    [
        ("", "no data"),
        ("abc\n", "line 1: expected the number of patches, got 'abc'"),
        ("0\n", "line 1: expected the number of patches from 1 to 100000, got 0"),
        ("1\n-3 3\n", "line 2: expected degrees du dv from 1 to 20, got -3 3"),
        ("1\n3 3\n0 0 0\n", "the file ends at line 3; expected a point x y z of patch 1"),
        ("1\n1 1\n0 0\n" + _QUAD, "line 3: expected a point x y z of patch 1, got '0 0'"),
        ("1\n1 1\n0 0 0\nx 0 0\n", "line 4: expected a point x y z of patch 1, got 'x 0 0'"),
        ("1\n1 1\n" + _QUAD + "5\n", "line 7: more data after the last of the 1 patches"),
        ("2\n1 1\n" + _QUAD + "2 1\n", "line 7: patch 2 has degrees 2 1, patch 1 1 1"),
        ("1\n" + " ".join(map(str, range(1, 17))) + "\n15\n" + "0 0 0\n" * 15,
         "line 2: vertex number 16 of patch 1: expected 1 to 15"),
    ],
)  # fmt: skip
def test_load_bpt_names_the_line_of_a_mistake(tmp_path, text, message):
    """Every malformed patch table is one ValueError naming the line (before: numpy's
    reshape messages, and a traceback for negative degrees); a bilinear patch reads."""
    bad = tmp_path / "bad.bpt"
    bad.write_text(text)
    with pytest.raises(ValueError) as e:
        load_bpt(bad)
    assert message in str(e.value)
    bad.write_text("1\n1 1\n" + _QUAD)
    assert load_bpt(bad).shape == (1, 2, 2, 3)


# --------------------------------------------------------------------------------------
# B-spline and NURBS surfaces
# --------------------------------------------------------------------------------------


def bspline_surface_points(ctrl, ku, kv, tu, tv, u, v, w=None):
    Nu, Nv = cv.bspline_basis(tu, ku, u), cv.bspline_basis(tv, kv, v)
    if w is None:
        return np.einsum("ai,ijd,bj->abd", Nu, ctrl, Nv)
    H = np.einsum("ai,ij,bj->ab", Nu, w, Nv)
    return np.einsum("ai,ij,ijd,bj->abd", Nu, w, ctrl, Nv) / H[..., None]


@FEW
@given(data=st.data())
def test_bspline_surface_meets_the_tolerance(data):
    nu, nv = data.draw(st.integers(3, 6)), data.draw(st.integers(3, 6))
    ku, kv = data.draw(st.integers(2, min(nu, 4))), data.draw(st.integers(2, min(nv, 4)))
    rational = data.draw(st.booleans())
    noise = data.draw(arrays(np.float64, (nu, nv, 3), elements=patch_coords))
    grid = np.meshgrid(np.arange(nu, dtype=float), np.arange(nv, dtype=float), indexing="ij")
    base = np.stack([*grid, np.zeros((nu, nv))], axis=2)
    ctrl = base + 0.4 * noise
    w = (
        data.draw(arrays(np.float64, (nu, nv), elements=st.floats(0.3, 3.0, width=64)))
        if rational
        else None
    )
    tu = cv.uniform_knots(nu, ku) if data.draw(st.booleans()) else cv.open_uniform_knots(nu, ku)
    tv = cv.open_uniform_knots(nv, kv)
    tol = 0.02
    V, F, N = bspline_surface(ctrl, ku, kv, tu, tv, w, tol)
    check_mesh_basics(V, F, N)
    (u0, u1), (v0, v1) = cv.bspline_param_range(tu, ku), cv.bspline_param_range(tv, kv)
    samples = bspline_surface_points(
        ctrl, ku, kv, tu, tv, np.linspace(u0, u1, 37), np.linspace(v0, v1, 37), w
    ).reshape(-1, 3)
    assert point_mesh_distance(samples, V, F, 10 * tol).max() <= tol * (1 + 1e-9)


def test_a_rational_surface_of_uneven_weights_meets_the_tolerance():
    """The case the property test above found: a planar NURBS (weights 0.375 - 2) whose
    boundary curve bulged 0.026 past a boundary edge whose midpoint passed at tol = 0.02
    (the peak sits near an edge's quarter point, which the verification now samples)."""
    noise = np.zeros((3, 4, 3))
    noise[0, 1, 0] = 2.0
    w = np.array([[2.0, 1.0, 0.375, 0.375], [0.375] * 4, [0.375] * 4])
    grid = np.meshgrid(np.arange(3.0), np.arange(4.0), indexing="ij")
    ctrl = np.stack([*grid, np.zeros((3, 4))], axis=2) + 0.4 * noise
    tu, tv = cv.open_uniform_knots(3, 2), cv.open_uniform_knots(4, 4)
    tol = 0.02
    V, F, N = bspline_surface(ctrl, 2, 4, tu, tv, w, tol)
    check_mesh_basics(V, F, N)
    (u0, u1), (v0, v1) = cv.bspline_param_range(tu, 2), cv.bspline_param_range(tv, 4)
    uu, vv = np.linspace(u0, u1, 97), np.linspace(v0, v1, 97)
    samples = bspline_surface_points(ctrl, 2, 4, tu, tv, uu, vv, w).reshape(-1, 3)
    assert point_mesh_distance(samples, V, F, 10 * tol).max() <= tol


def test_bspline_surface_validates_its_input():
    ctrl = np.random.rand(4, 5, 3)
    with pytest.raises(ValueError, match="non-decreasing"):
        bspline_surface(ctrl, 3, 3, knots_u=[0, 0, 0, 2, 1, 1, 1])
    with pytest.raises(ValueError, match="exceeds"):
        bspline_surface(ctrl, 5, 3)
    with pytest.raises(ValueError, match="weights"):
        bspline_surface(ctrl, 3, 3, weights=np.ones((4, 4)))


# --------------------------------------------------------------------------------------
# Lathe (surfaces of revolution)
# --------------------------------------------------------------------------------------


def test_lathe_of_a_nurbs_semicircle_is_an_exact_sphere():
    arc = cv.nurbs_arc(1.5, -np.pi / 2, np.pi / 2)  # (r, z) from the south to the north pole
    tol = 1e-3
    V, F, N = lathe(arc.ctrl, "bspline", arc.k, arc.knots, tol, weights=arc.weights)
    check_mesh_basics(V, F, N)
    np.testing.assert_allclose(np.linalg.norm(V, axis=1), 1.5, atol=1e-12)  # every vertex on it
    np.testing.assert_allclose(N, V / 1.5, atol=1e-6)  # outward, analytic, poles included
    q = mesh_sample_points(V, F)
    err = np.abs(np.linalg.norm(q, axis=1) - 1.5)
    assert err.max() <= tol and err.max() > 0.25 * tol  # meets it, and is not wildly finer
    pos, edges, _ = boundary_edges(V, F)
    assert edges.shape[0] == 0  # closed: seam and poles are watertight


def test_lathe_of_a_bezier_profile_meets_the_tolerance():
    profile = np.array([[0.0, 0.0], [1.2, 0.0], [0.2, 1.0], [1.5, 2.0], [0.8, 3.0]])  # (r, z)
    tol = 2e-3
    V, F, N = lathe(profile, "bezier", tolerance=tol)
    check_mesh_basics(V, F, N)
    # distance to a surface of revolution = 2-D distance from (hypot(x, y), z) to the profile
    curve = cv.bezier_eval(profile, np.linspace(0, 1, 20001))

    def dist_to_profile(points):
        rz = np.stack([np.hypot(points[:, 0], points[:, 1]), points[:, 2]], axis=1)
        return distance_to_polyline(rz, curve)

    assert dist_to_profile(mesh_sample_points(V, F, per_face=1)).max() <= tol
    # every parallel is an exact circle: vertices lie on the surface to round-off
    assert dist_to_profile(V).max() < 1e-7  # limited by the polyline sampling of the profile
    # the profile starts on the axis: that pole's normal is -z (the bottom faces down)
    pole = np.hypot(V[:, 0], V[:, 1]) < 1e-12
    assert pole.any()
    np.testing.assert_allclose(N[pole], np.tile([0, 0, -1.0], (pole.sum(), 1)), atol=1e-5)
    # outward on the flank
    flank = (V[:, 2] > 0.5) & (V[:, 2] < 2.5)
    assert np.all(np.einsum("ij,ij->i", N[flank], V[flank] * [1, 1, 0]) > 0)


def test_lathe_cone_tip_gets_the_limit_normal_of_its_meridian():
    profile = np.array([[0.0, 1.0], [1.0, 0.0]])  # a cone with its tip at (0, 0, 1)
    V, F, N = lathe(profile, "bezier", tolerance=1e-3)
    check_mesh_basics(V, F, N)
    tip = np.hypot(V[:, 0], V[:, 1]) < 1e-12
    assert tip.any()
    np.testing.assert_allclose(np.abs(N[tip, 2]), np.sqrt(0.5), atol=1e-5)  # 45 degrees


def test_lathe_polyline_profile_keeps_sharp_edges():
    # k = 2: a closed cylinder from the polyline (0,0) -> (1,0) -> (1,1) -> (0,1)
    profile = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    V, F, N = lathe(profile, "bspline", 2, tolerance=1e-3)
    check_mesh_basics(V, F, N)
    pos, edges, counts = boundary_edges(V, F)
    assert edges.shape[0] == 0  # watertight
    r = np.hypot(V[:, 0], V[:, 1])
    rim = (np.abs(r - 1) < 1e-12) & (V[:, 2] == 0.0)
    down = np.isclose(N[rim, 2], -1.0, atol=1e-9)
    sideways = np.isclose(np.einsum("ij,ij->i", N[rim], V[rim] * [1, 1, 0]), 1.0, atol=1e-9)
    assert down.any() and sideways.any() and np.all(down | sideways)  # one vertex per side
    flat = (r < 0.999) & ((V[:, 2] == 0.0) | (V[:, 2] == 1.0))
    np.testing.assert_allclose(np.abs(N[flat, 2]), 1.0, atol=1e-9)
    wall = (V[:, 2] > 0.0) & (V[:, 2] < 1.0)
    np.testing.assert_allclose(N[wall], V[wall] * [1, 1, 0], atol=1e-7)
    assert F.shape[0] < 2000  # flat parts are not over-refined


def test_partial_lathe_and_bspline_profile():
    profile = np.array([[1.0, 0.0], [2.0, 0.5], [2.0, 1.5], [1.0, 2.0], [1.5, 3.0]])
    V, F, N = lathe(profile, "bspline", 3, None, 1e-3, angle=np.pi / 2)
    check_mesh_basics(V, F, N)
    assert V[:, 0].min() > -1e-12 and V[:, 1].min() > -1e-12  # first quadrant only


def test_lathe_validates_its_input():
    with pytest.raises(ValueError, match="r must be >= 0"):
        lathe(np.array([[-1.0, 0.0], [1.0, 1.0]]))
    with pytest.raises(ValueError, match="kind"):
        lathe(np.array([[1.0, 0.0], [1.0, 1.0]]), kind="spline")
    with pytest.raises(ValueError, match="knot vector"):
        lathe(np.array([[1.0, 0.0], [1.0, 1.0]]), knots=[0, 0, 1, 1])


# --------------------------------------------------------------------------------------
# Sweeps (tubes) and rotation-minimising frames
# --------------------------------------------------------------------------------------


def test_sweep_of_a_straight_path_is_a_cylinder():
    path = np.array([[0.0, 0.0, -1.0], [0.0, 0.0, 0.2], [0.0, 0.0, 3.0]])
    tol = 1e-3
    V, F, N = sweep(path, "bezier", radius=0.5, tolerance=tol)
    check_mesh_basics(V, F, N)
    np.testing.assert_allclose(np.hypot(V[:, 0], V[:, 1]), 0.5, atol=1e-12)
    np.testing.assert_allclose(N, V * [2, 2, 0], atol=1e-9)  # radial, outward
    q = mesh_sample_points(V, F)
    assert np.abs(np.hypot(q[:, 0], q[:, 1]) - 0.5).max() <= tol


def test_sweep_of_a_helix_meets_the_tolerance():
    s = np.linspace(0, 3 * np.pi, 10)
    path = np.stack([2 * np.cos(s), 2 * np.sin(s), 0.5 * s], axis=1)
    R, tol = 0.3, 2e-3
    V, F, N = sweep(path, "bspline", 4, None, R, tol)
    check_mesh_basics(V, F, N)
    line = cv.bspline_eval(path, 4, None, np.linspace(0, 7, 20001))
    # distance to a tube = |distance to the path - R|: vertices lie on it, mesh points within tol
    assert np.abs(distance_to_polyline(V, line) - R).max() < 1e-6
    q = mesh_sample_points(V, F, per_face=0)
    q = q[np.random.default_rng(2).choice(q.shape[0], 30000, replace=False)]
    assert np.abs(distance_to_polyline(q, line) - R).max() <= tol
    # normals point away from the path: N = (V - foot) / R
    foot = V - R * N
    assert np.abs(distance_to_polyline(foot, line)).max() < 1e-6


def test_sweep_caps_close_the_tube():
    path = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.5], [1.0, 1.0, 1.0], [0.0, 1.0, 2.0]])
    R = 0.2
    V, F, N = sweep(path, "bezier", radius=R, tolerance=1e-3, caps=True)
    check_mesh_basics(V, F, N)
    pos, edges, counts = boundary_edges(V, F)
    assert edges.shape[0] == 0 and counts.max() == 2  # watertight
    d = cv.bezier_eval(cv.bezier_derivative(path), [0.0, 1.0])
    t0, t1 = d / np.linalg.norm(d, axis=1, keepdims=True)
    for end, t, sign in ((path[0], t0, -1.0), (path[-1], t1, 1.0)):
        cap = np.all(np.isclose(N, sign * t, atol=1e-12), axis=1)
        assert cap.sum() > 8
        np.testing.assert_allclose((V[cap] - end) @ t, 0.0, atol=1e-12)  # flat, in the end plane
        assert np.linalg.norm(V[cap] - end, axis=1).max() == pytest.approx(R, abs=1e-12)


def test_closed_path_gives_a_seamless_tube():
    ang = np.linspace(0, 2 * np.pi, 9)[:-1]
    loop = np.stack([2 * np.cos(ang), np.sin(ang), 0.5 * np.sin(2 * ang)], axis=1)
    ctrl = np.concatenate([loop, loop[:3]])  # periodic cubic: wrap three vertices
    V, F, N = sweep(ctrl, "bspline", 4, cv.uniform_knots(ctrl.shape[0], 4), 0.25, 2e-3)
    check_mesh_basics(V, F, N)
    pos, edges, counts = boundary_edges(V, F)
    assert edges.shape[0] == 0 and counts.max() == 2  # the frame closes up: no seam, no gap


def test_rotation_minimising_frame_of_a_planar_curve_keeps_the_plane_normal():
    s = np.linspace(0, 1, 400)
    ctrl = np.array([[0, 0, 0], [1, 2, 0], [2, -2, 0], [3, 1, 0.0]])
    x = cv.bezier_eval(ctrl, s)
    d = cv.bezier_eval(cv.bezier_derivative(ctrl), s)
    t = d / np.linalg.norm(d, axis=1, keepdims=True)
    r = rotation_minimising_frames(x, t, r0=[0, 0, 1])
    np.testing.assert_allclose(r, np.tile([0, 0, 1.0], (s.size, 1)), atol=1e-12)
    # started in the plane, it stays in the plane
    r = rotation_minimising_frames(x, t, r0=np.cross([0, 0, 1.0], t[0]))
    np.testing.assert_allclose(r[:, 2], 0.0, atol=1e-12)
    np.testing.assert_allclose(np.einsum("ij,ij->i", r, t), 0.0, atol=1e-12)


def test_rotation_minimising_frame_does_not_twist_on_a_helix():
    # On the helix (cos s, sin s, c s) the Frenet frame (N, B) turns about the tangent at the
    # torsion rate; a rotation-minimising r = cos(phi) N + sin(phi) B needs exactly
    # phi' = -tau |C'|, i.e. phi(s) = phi(0) - c s / sqrt(1 + c^2).  The Frenet frame itself
    # (phi constant) twists.
    c = 0.4
    s = np.linspace(0, 4 * np.pi, 2001)
    x = np.stack([np.cos(s), np.sin(s), c * s], axis=1)
    t = np.stack([-np.sin(s), np.cos(s), np.full_like(s, c)], axis=1) / np.sqrt(1 + c * c)
    N = np.stack([-np.cos(s), -np.sin(s), np.zeros_like(s)], axis=1)
    B = np.cross(t, N)
    r = rotation_minimising_frames(x, t)
    np.testing.assert_allclose(np.linalg.norm(r, axis=1), 1.0, atol=1e-12)
    np.testing.assert_allclose(np.einsum("ij,ij->i", r, t), 0.0, atol=1e-12)
    phi = np.unwrap(np.arctan2(np.einsum("ij,ij->i", r, B), np.einsum("ij,ij->i", r, N)))
    np.testing.assert_allclose(phi - phi[0], -c * s / np.sqrt(1 + c * c), atol=1e-7)


def test_sweep_validates_its_input():
    with pytest.raises(ValueError, match="radius"):
        sweep(np.random.rand(4, 3), radius=0.0)
    with pytest.raises(ValueError, match=r"\(n, 3\)"):
        sweep(np.random.rand(4, 2), radius=0.1)
