"""Surfaces of revolution: an ``(r, z)`` profile curve turned about the z axis.

The profile is multiplied with the exact NURBS circle, so every parallel is an exact
circle, and tessellated as a rational tensor surface.  See ``docs/surfaces.md``.
"""

from __future__ import annotations

import math

import numpy as np

from raytrace.geometry import curves
from raytrace.geometry.tensor import TensorSurface, tensor_mesh
from raytrace.geometry.tessellation import Mesh, scale_of

__all__ = ["lathe"]


def lathe(
    profile_ctrl,
    kind: str = "bezier",
    k: int | None = None,
    knots=None,
    tolerance: float = 1e-3,
    weights=None,
    angle: float = 2.0 * np.pi,
) -> Mesh:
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
    prof = curves.as_ctrl(profile_ctrl, min_points=2, name="profile_ctrl")
    if prof.shape[1] != 2:
        raise ValueError(f"profile_ctrl must be (n, 2) points (r, z), got shape {prof.shape}")
    if np.any(prof[:, 0] < 0):
        raise ValueError("profile radii r must be >= 0 (the profile lies in the half-plane r >= 0)")
    n = prof.shape[0]
    kp, tp = curves.order_and_knots(n, kind, k, knots, "profile")
    wp = np.ones(n) if weights is None else curves.check_weights(weights, n)
    full = math.isclose(float(angle), 2.0 * np.pi, rel_tol=1e-12)
    arc = curves.nurbs_circle(1.0) if full else curves.nurbs_arc(1.0, 0.0, float(angle))
    c = arc.ctrl
    net = np.empty((c.shape[0], n, 3))
    net[..., 0] = c[:, None, 0] * prof[None, :, 0]
    net[..., 1] = c[:, None, 1] * prof[None, :, 0]
    net[..., 2] = prof[None, :, 1]
    W = arc.weights[:, None] * wp[None, :]
    surface = TensorSurface(net, arc.k, kp, arc.knots, tp, W)
    scale = scale_of(np.concatenate([net.reshape(-1, 3), -net.reshape(-1, 3)]))
    return tensor_mesh(surface, tolerance, scale)
