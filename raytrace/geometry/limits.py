"""Numeric bounds on scene geometry, each with its reason.  The scene loader checks the
numbers a scene gives against them, and :func:`raytrace.geometry.build` checks the
world-space results (after transforms and paths), so that no arithmetic downstream can
overflow to Inf or NaN.
"""

from __future__ import annotations

import math

import numpy as np

#: Largest ``|coordinate|`` (world units) of any position, centre, radius, vertex, path
#: point or camera value.  Embree intersects in float32 (largest 3.4e38), and its triangle
#: test forms a product of three coordinate differences (the distance along the ray,
#: ``T = v0 . (e1 x e2)``), so coordinates must stay well below the cube root of 3.4e38
#: (about 7e12).  In float64 (the shading kernels, the tessellator) squares and products
#: of two such numbers are then far from overflow as well.
COORD_LIMIT = 1e12

#: Smallest view-plane length of a camera (``z_prp - z_vp``, the window's width and
#: height, ``view_height``): ray directions ``(x_p, y_p, z_vp - z_prp)`` are normalised and
#: film positions are divided by the window's extent, so these lengths and their squares
#: must stay far from float64 underflow.
MIN_LENGTH = 1e-100

#: NURBS weights lie in ``[1 / WEIGHT_LIMIT, WEIGHT_LIMIT]``: a rational point is
#: ``sum w_i N_i P_i / sum w_i N_i``, and weight times coordinate (``<= COORD_LIMIT``)
#: summed over the control points must stay finite, and the denominator must not underflow.
WEIGHT_LIMIT = 1e100

#: Smallest ``|det|`` of a composed transform's 3x3 part: below the smallest normal
#: float64 its inverse (which carries normals) is not finite or not accurate.
MIN_DETERMINANT = float(np.finfo(np.float64).tiny)


def within(x: float, limit: float = COORD_LIMIT) -> bool:
    """True when ``x`` is a finite float with ``|x| <= limit``."""
    return math.isfinite(x) and abs(x) <= limit


def all_within(a, limit: float = COORD_LIMIT) -> bool:
    """True when every entry of the array ``a`` is finite with ``|x| <= limit``."""
    a = np.asarray(a, dtype=np.float64)
    return bool(np.all(np.isfinite(a)) and (a.size == 0 or np.max(np.abs(a)) <= limit))


def check_transform(m: np.ndarray) -> str | None:
    """Why the (4, 4) object-to-world matrix ``m`` cannot be used, or None when it can:
    every entry finite, an affine last row (to ``np.allclose``'s tolerance), and a 3x3
    part whose determinant is finite and at least :data:`MIN_DETERMINANT` in size and
    whose inverse is finite."""
    m = np.asarray(m, dtype=np.float64)
    if m.shape != (4, 4) or not np.all(np.isfinite(m)):
        return "the composed transform overflows float64 (an entry is not finite)"
    if not all(abs(a - b) <= 1e-8 + 1e-5 * b for a, b in zip(m[3].tolist(), (0, 0, 0, 1))):
        return "the composed transform is not affine (last row must be [0, 0, 0, 1])"
    with np.errstate(all="ignore"):
        det = float(np.linalg.det(m[:3, :3]))
        if not math.isfinite(det) or abs(det) < MIN_DETERMINANT:
            return (
                f"the composed transform is singular in float64 (determinant {det:.3g}; "
                "the steps' scales multiply to nothing or to too much)"
            )
        try:
            inv = np.linalg.inv(m[:3, :3])
        except np.linalg.LinAlgError:
            inv = None
        if inv is None or not np.all(np.isfinite(inv)):
            return "the composed transform cannot be inverted in float64 (normals need it)"
    return None


#: Most triangles one object's tessellated spheres may make (a ``sphere`` or a ``spheres``
#: set with flat or Gouraud shading: 2 n (n/2 - 1) each, n its segments): 2^24, one sphere
#: of the largest 4096 segments (16.8 M triangles, about 4 GB built).  A 5 KB scene of 200
#: spheres of 1024 segments (210 M triangles) had grown past 5 GB before it ran out of
#: memory (sweep 17).
MAX_SPHERE_TRIANGLES = 1 << 24


def sphere_triangles(segments: int) -> int:
    """Triangles of one tessellated sphere of ``segments`` (:func:`raytrace.geometry.
    shapes.uv_sphere` with ``segments`` around and ``max(2, segments // 2)`` pole to pole)."""
    return 2 * segments * (max(2, segments // 2) - 1)
