"""Sweeps: tubes of constant radius along a 3-D path, framed without twist.

The frame along the path is rotation minimising, computed by the double reflection method
of Wang, Jüttler, Zheng & Liu ("Computation of rotation minimizing frames", ACM TOG 27(1),
2008); the tube is tessellated with the engine of :mod:`raytrace.geometry.tessellation`.
See ``docs/surfaces.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from raytrace.geometry import curves
from raytrace.geometry.tessellation import (
    SNAP,
    Mesh,
    adaptive_lines,
    check_tolerance,
    curvature_lines,
    grid_mesh,
    normalise_rows,
    scale_of,
    subdivide_lines,
    weld,
)

__all__ = ["rotation_minimising_frames", "sweep"]

# Double-reflection frames are precomputed at this many samples per path span (at least
# _RMF_MIN_SAMPLES in all); the frame between samples is one more reflection step.
_RMF_SAMPLES_PER_SPAN = 64
_RMF_MIN_SAMPLES = 256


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
        t, speed = normalise_rows(d1)
        bad = ~(speed > speed_floor)
        if bad.any():
            d2 = self.second(s) if d2 is None else d2
            _, hi = self.range
            sign = np.where(s[bad] >= hi, -1.0, 1.0)[:, None]
            alt, alt_len = normalise_rows(sign * d2[bad])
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
        return np.empty(0), curves.crease_knots(self.path.knots, self.path.k, *self.v_range)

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
        """The same on the grid ``θ (a,) x s (b,)``: ``(a, b, 3)`` arrays, frames once per
        ``s``."""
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
        dt = np.divide(
            C2 - np.sum(C2 * t, axis=-1, keepdims=True) * t,
            speed,
            out=np.zeros_like(C2),
            where=speed > 0,
        )
        dr = -np.sum(r * dt, axis=-1, keepdims=True) * t + self.omega * b
        db = -np.sum(b * dt, axis=-1, keepdims=True) * t - self.omega * r
        P_theta = R * (-sin * r + cos * b)
        P_s = C1 + R * (cos * dr + sin * db)
        return P, P_theta, P_s


def sweep(
    path_ctrl,
    kind: str = "bezier",
    k: int | None = None,
    knots=None,
    radius: float = 1.0,
    tolerance: float = 1e-3,
    caps: bool = False,
) -> Mesh:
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
    ctrl = curves.as_ctrl(path_ctrl, min_points=2, name="path_ctrl")
    if ctrl.shape[1] != 3:
        raise ValueError(f"path_ctrl must be (n, 3), got shape {ctrl.shape}")
    if not np.ptp(ctrl, axis=0).max() > 0:
        raise ValueError("the path's points all coincide; a tube needs a path of non-zero length")
    radius = float(radius)
    if not (np.isfinite(radius) and radius > 0):
        raise ValueError(f"tube radius must be positive, got {radius}")
    kp, tp = curves.order_and_knots(ctrl.shape[0], kind, k, knots, "path")
    path = _Path(ctrl, kp, tp)
    scale = scale_of(ctrl) + 2.0 * radius
    tol = check_tolerance(tolerance, scale)

    lo, hi = path.range
    breaks = curves.knot_breaks(tp, lo, hi)
    per_span = max(_RMF_SAMPLES_PER_SPAN, math.ceil(_RMF_MIN_SAMPLES / (breaks.size - 1)))
    samples = subdivide_lines(breaks, np.full(breaks.size - 1, per_span))
    x = path.point(samples)
    d1 = path.first(samples)
    speed_floor = 1e-12 * max(float(np.linalg.norm(d1, axis=1).max()), 1e-300)
    t = path.unit_tangent(samples, d1, None, speed_floor)
    r = rotation_minimising_frames(x, t)

    closed = np.linalg.norm(x[-1] - x[0]) <= SNAP * scale and np.dot(t[-1], t[0]) > 1.0 - 1e-12
    omega = 0.0
    if closed:
        mismatch = math.atan2(
            float(np.dot(np.cross(r[-1], r[0]), t[0])), float(np.dot(r[-1], r[0]))
        )
        omega = mismatch / (hi - lo)
    tube = _TubeSurface(path, radius, samples, x, t, r, omega, speed_floor)

    u_lines, v_lines = curvature_lines(tube, tol, np.linspace(0.0, 2.0 * np.pi, 5), breaks, 3, kp)
    u_lines, v_lines = adaptive_lines(tube, u_lines, v_lines, tol)
    meshes = grid_mesh(tube, u_lines, v_lines, scale)
    if caps and not closed:
        for s_end, sign in ((lo, -1.0), (hi, 1.0)):
            meshes.append(_cap(tube, u_lines, s_end, sign))
    return weld(meshes, scale)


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
