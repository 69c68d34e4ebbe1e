"""Open cone frusta (NFF's ``c`` primitive: cylinders and cones without end caps) as
triangles with their exact normals, all cones of an object at once.  (The tracer
intersects a ``cones`` object exactly, as Embree cone curves, when its transform is a
similarity and none of its cones :func:`needs_triangles`; these triangles serve the
raster preview, the Mitsuba converters, non-uniform transforms and the cones that need
them: nearly flat and very long ones.)

A frustum runs from ``base`` (radius ``base_radius``) to ``apex`` (radius
``apex_radius``); either radius may be 0 (a true cone), not both.  Both radii negative
mean that only the inside is visible: the triangles are wound the other way and the
normals point inwards.

**Tolerance rule.** Each cone is cut into ``k`` segments around its axis, the smallest
``k`` whose chord error ``r (1 - cos(pi / k))`` (``r`` the larger ``|radius|``: the
largest distance between the circle and its chords, at the wider end) is at most the
tolerance, clamped to ``[MIN_SEGMENTS, MAX_SEGMENTS] = [8, 1024]``.  The default tolerance
is ``DEFAULT_RELATIVE_TOLERANCE = 1e-3`` times that cone's larger ``|radius|`` (71
segments).  Between the two rings the surface is ruled by straight lines, and each
segment's quadrilateral is planar, so the chord error is the whole error.

Each segment is two triangles ``(B_j, B_j+1, A_j+1)`` and ``(B_j, A_j+1, A_j)`` (``B`` the
base ring, ``A`` the apex ring), wound so that ``cross(p1 - p0, p2 - p0)`` points
outwards.  A ring of radius 0 is the tip: its ``k`` vertices coincide, each carrying the
normal at the middle angle of the one triangle that meets it, and the other, zero-area
triangle of each segment is left out.  Normals are those of the exact cone: the radial
direction tilted by the slope, ``n ~ h * radial + (r_base - r_apex) * axis``.
"""

from __future__ import annotations

import math

import numpy as np

#: Fewest and most segments around a cone.
MIN_SEGMENTS = 8
MAX_SEGMENTS = 1024
#: Default tolerance, as a fraction of the cone's larger |radius|.
DEFAULT_RELATIVE_TOLERANCE = 1e-3
#: A cone whose axis is shorter than this fraction of its larger |radius| is nearly flat
#: (an annulus or a disc): Embree's float32 cone curves lose it (an annulus of radii 1
#: and 0.5 seen 11 degrees above its plane covers 0.027 of a 128x96 image for axis
#: lengths 1e-2 to 1e-4, 0.007 at 1e-5, 0.0007 at 1e-6, nothing at 1e-9), so such cones
#: are tessellated instead (:func:`needs_triangles`).
FLAT_AXIS_FRACTION = 1e-3
#: A cone whose axis is longer than this many times its larger |radius| is tessellated
#: too (:func:`needs_triangles`): Embree's float32 cone-curve test errs by about L^2 / r
#: times float32's precision.  Measured on a ball of radius 0.05 resting on a cylinder
#: of radius 1 seen from 0.5 units (64x64, against a cylinder 4 long): pixels off by
#: more than 0.01 at lengths 100, 200, 500, 1,000, 2,000 and 10,000 were 3, 2, 14, 39,
#: 153 and 2,825, the depth off by up to 1e-5, 4e-5, 1.6e-4, 9e-4, 2.7e-3 and 2.05, and at
#: 10,000 136 camera rays missed it (sweep 16).  The SPD's longest cones (rings) are 78
#: times their radius, and stay exact.
LONG_AXIS_RATIO = 200.0


def _chord_error(r: np.ndarray, k: np.ndarray) -> np.ndarray:
    """``r (1 - cos(pi / k))``, written ``2 r sin^2(pi / 2k)`` (no cancellation)."""
    return 2.0 * r * np.sin(np.pi / (2.0 * k)) ** 2


def segments(radius, tolerance) -> np.ndarray:
    """Segments per cone (int64): the smallest ``k`` with ``r (1 - cos(pi / k)) <=
    tolerance``, clamped to ``[MIN_SEGMENTS, MAX_SEGMENTS]``; ``radius`` the larger
    ``|radius|`` of each cone (> 0), ``tolerance`` (> 0) one per cone or one for all."""
    r = np.abs(np.asarray(radius, dtype=np.float64))
    tol = np.broadcast_to(np.asarray(tolerance, dtype=np.float64), r.shape)
    with np.errstate(all="ignore"):
        # 2 sin^2(pi / 2k) <= tol / r  <=>  k >= pi / (2 asin(sqrt(tol / 2r)))
        s = np.sqrt(np.minimum(tol / r / 2.0, 1.0))
        k = np.pi / (2.0 * np.arcsin(s))
    k = np.nan_to_num(k, nan=MAX_SEGMENTS, posinf=MAX_SEGMENTS)
    k = np.clip(np.ceil(k), MIN_SEGMENTS, MAX_SEGMENTS)
    # the closed form may be one off either way by rounding: settle on the exact rule
    k = np.where((k < MAX_SEGMENTS) & (_chord_error(r, k) > tol), k + 1, k)
    k = np.where((k > MIN_SEGMENTS) & (_chord_error(r, k - 1) <= tol), k - 1, k)
    return k.astype(np.int64)


def _frame(w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit vectors ``u, v`` (each (n, 3)) with ``(u, v, w)`` right-handed orthonormal."""
    helper = np.zeros_like(w)
    helper[np.arange(len(w)), np.argmin(np.abs(w), axis=1)] = 1.0
    u = np.cross(w, helper)
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    return u, np.cross(w, u)


def needs_triangles(base, apex, base_radius, apex_radius) -> np.ndarray:
    """(n,) bool: the cones Embree's float32 cone curves do not hold, which are
    tessellated: those whose axis is shorter than ``FLAT_AXIS_FRACTION`` or longer than
    ``LONG_AXIS_RATIO`` times their larger |radius| (base, apex: (n, 3); radii: (n,); any
    consistent unit: the ratios are unchanged by a similarity transform)."""
    base = np.asarray(base, np.float64).reshape(-1, 3)
    apex = np.asarray(apex, np.float64).reshape(-1, 3)
    r = np.maximum(np.abs(np.asarray(base_radius, np.float64)),
                   np.abs(np.asarray(apex_radius, np.float64)))  # fmt: skip
    axis = np.linalg.norm(apex - base, axis=1)
    return (axis < FLAT_AXIS_FRACTION * r) | (axis > LONG_AXIS_RATIO * r)


def cone_mesh(base, apex, base_radius, apex_radius, tolerance=None):
    """Triangles of ``n`` open frusta.

    base, apex : (n, 3); base_radius, apex_radius : (n,), validated as the scene's
    ``cones`` type does (not both 0, no mixed signs, ``base != apex``); tolerance : None
    (the default, 1/1000 of each cone's larger |radius|), a number, or one per cone (world
    units, > 0).

    Returns ``(V, F, N)``: vertices (nv, 3) float64, triangles (nf, 3) int64 (outwards by
    the right-hand rule; inwards for negative radii), unit vertex normals (nv, 3) float64
    (the exact cone's; flipped for negative radii).  The cones' vertices and triangles
    follow one another in input order, ``2 k`` vertices per cone (base ring, then apex
    ring)."""
    base = np.asarray(base, dtype=np.float64).reshape(-1, 3)
    apex = np.asarray(apex, dtype=np.float64).reshape(-1, 3)
    r0 = np.asarray(base_radius, dtype=np.float64).reshape(-1)
    r1 = np.asarray(apex_radius, dtype=np.float64).reshape(-1)
    n = len(base)
    if not (len(apex) == len(r0) == len(r1) == n):
        raise ValueError("cone_mesh: base, apex, base_radius and apex_radius differ in length")
    if n == 0:
        return np.zeros((0, 3)), np.zeros((0, 3), np.int64), np.zeros((0, 3))
    inside = (r0 < 0) | (r1 < 0)
    rb, ra = np.abs(r0), np.abs(r1)
    rmax = np.maximum(rb, ra)
    tol = DEFAULT_RELATIVE_TOLERANCE * rmax if tolerance is None else tolerance
    k = segments(rmax, tol)

    d = apex - base
    scale = np.max(np.abs(d), axis=1)  # scaled first: no underflow for tiny axes
    h = scale * np.linalg.norm(d / scale[:, None], axis=1)
    w = d / h[:, None]
    u, v = _frame(w)
    # normal ~ h * radial + (rb - ra) * w, scaled so neither term under- or overflows
    slope = rb - ra
    big = np.maximum(h, np.abs(slope))
    nr, nw = h / big, slope / big
    nlen = np.hypot(nr, nw)
    nr, nw = nr / nlen, nw / nlen

    total = int(k.sum())
    first = np.cumsum(k) - k  # each cone's first segment
    ci = np.repeat(np.arange(n), k)  # cone of each segment
    kk = k[ci].astype(np.float64)
    j = np.arange(total) - first[ci]
    step = 2.0 * math.pi / kk
    # a tip's vertices sit at the middle angle of the one triangle each belongs to
    ang_b = j * step + np.where(rb[ci] == 0, 0.5 * step, 0.0)
    ang_a = j * step - np.where(ra[ci] == 0, 0.5 * step, 0.0)
    uc, vc, wc = u[ci], v[ci], w[ci]
    rad_b = np.cos(ang_b)[:, None] * uc + np.sin(ang_b)[:, None] * vc
    rad_a = np.cos(ang_a)[:, None] * uc + np.sin(ang_a)[:, None] * vc
    sign = np.where(inside, -1.0, 1.0)[ci, None]

    bi = 2 * first[ci] + j  # vertex index of B_j; A_j is bi + k
    ai = bi + k[ci]
    nv = 2 * total
    V = np.empty((nv, 3))
    N = np.empty((nv, 3))
    V[bi] = base[ci] + rb[ci, None] * rad_b
    V[ai] = apex[ci] + ra[ci, None] * rad_a
    N[bi] = sign * (nr[ci, None] * rad_b + nw[ci, None] * wc)
    N[ai] = sign * (nr[ci, None] * rad_a + nw[ci, None] * wc)
    N /= np.linalg.norm(N, axis=1, keepdims=True)

    j1 = np.where(j + 1 == k[ci], 0, j + 1)
    b1 = 2 * first[ci] + j1
    a1 = b1 + k[ci]
    F = np.empty((total, 2, 3), np.int64)
    F[:, 0] = np.stack([bi, b1, a1], axis=1)
    F[:, 1] = np.stack([bi, a1, ai], axis=1)
    flip = inside[ci]
    F[flip] = F[flip][:, :, [0, 2, 1]]
    keep = np.stack([rb[ci] != 0, ra[ci] != 0], axis=1)
    return V, F[keep], N
