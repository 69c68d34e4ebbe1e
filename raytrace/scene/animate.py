"""Keyframed motion along Bézier and B-spline paths, and frame numbering.

A scene animates when it has an ``[animation]`` table (``frames``, the frame count,
default 1, or ``duration`` in seconds at ``fps`` frames per second, default 24) and paths
on the camera or on objects::

    [camera]
    path = { curve = "bspline", points = [[...], ...], order = 3, orient = "look_at" }

    [[objects]]
    path = { curve = "bezier", points = [[...], ...], orient = "tangent", start = 0.25, end = 1.0 }

A path maps animation time ``s`` (0 at the first frame, 1 at the last) to its curve
parameter: ``u = u_min + (s - start) / (end - start) (u_max - u_min)``, held at the ends
outside ``[start, end]`` (defaults 0 and 1).  ``curve = "bezier"`` uses all points as one
Bézier curve; ``"bspline"`` takes ``order`` (default ``min(4, n)``), optional ``knots``
(default open uniform, so the path starts and ends at its end points) and ``weights``.

* The camera's ``position`` follows its path.  ``orient = "look_at"`` (default) keeps
  looking at ``look_at``; ``"tangent"`` looks along the direction of travel.
* An object is moved by ``translate(path(u))`` after its own ``transform``;
  ``orient = "tangent"`` also rotates it (about the origin, before that translation) so
  that its local +z axis points along the direction of travel (the minimal rotation).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

import numpy as np

from .. import transform as tf
from ..errors import SceneError
from ..geometry import curves
from ..geometry.limits import COORD_LIMIT
from .curved import MAX_CURVE_POINTS, WEIGHTS_EXPECTED, check_order, is_weight, validate_knots
from .table import Table, number_grid


@dataclass(frozen=True)
class Path:
    """A motion path.  points : (n, 3) float64 world units."""

    curve: str
    points: np.ndarray
    order: int
    knots: np.ndarray | None
    weights: np.ndarray | None
    orient: str
    start: float = 0.0
    end: float = 1.0

    def _u(self, s: float) -> float:
        a = 0.0 if self.end == self.start else (s - self.start) / (self.end - self.start)
        a = min(1.0, max(0.0, a))
        if self.curve == "bezier":
            return a
        lo, hi = curves.bspline_param_range(self.knots, self.order)
        return lo + a * (hi - lo)

    def position(self, s: float) -> np.ndarray:
        """(3,) point at animation time s in [0, 1]."""
        u = self._u(s)
        if self.curve == "bezier":
            return curves.bezier_eval(self.points, [u])[0]
        return curves.bspline_eval(self.points, self.order, self.knots, [u], self.weights)[0]

    def tangent(self, s: float) -> np.ndarray:
        """(3,) unit direction of travel at time s (zero where the path stands still)."""
        u = self._u(s)
        if self.curve == "bezier":
            d = self.points.shape[0] - 1
            t = (
                curves.bezier_eval(curves.bezier_derivative(self.points), [u])[0]
                if d > 0
                else np.zeros(3)
            )
        else:
            t = curves.bspline_derivative(self.points, self.order, self.knots, [u], self.weights)[0]
        n = np.linalg.norm(t)
        return t / n if n > 1e-12 else np.zeros(3)


def parse_path(table, key: str) -> Path:
    """Validate the path table ``table[key]`` (``table`` a :class:`raytrace.scene.table.Table`)
    into a Path."""
    t = Table(table.file, table.raw(key), table.key(key))
    curve = t.string("curve", "bspline", ("bezier", "bspline"))
    pts = t.raw("points")
    if isinstance(pts, list) and len(pts) > MAX_CURVE_POINTS:
        raise t.error("points", f"expected at most {MAX_CURVE_POINTS} points, got {len(pts)}")
    if not number_grid(pts, (None, 3)) or len(pts) < 2:
        raise t.error(
            "points",
            "expected a list of at least 2 points [[x, y, z], ...] of finite numbers, "
            f"each |x| <= {COORD_LIMIT:g}",
        )
    points = np.array(pts, dtype=float)
    n = len(points)
    order = check_order(t, curve, n, "path")
    if curve == "bezier" and t.has("order"):
        raise t.error(
            "order",
            f"a Bézier path has order = number of points ({n}); "
            'remove order or use curve = "bspline"',
        )
    knots = weights = None
    if curve == "bspline":
        knots = (
            validate_knots(t, "knots", n, order)
            if t.has("knots")
            else curves.open_uniform_knots(n, order)
        )
        if t.has("weights"):
            w = t.raw("weights")
            if not isinstance(w, list) or len(w) != n or not all(is_weight(x) for x in w):
                raise t.error("weights", f"expected {n} {WEIGHTS_EXPECTED}")
            weights = np.array(w, float)
    elif t.has("knots") or t.has("weights"):
        raise t.error(
            "knots" if t.has("knots") else "weights",
            'a Bézier path takes no knots or weights; use curve = "bspline"',
        )
    orient = t.string(
        "orient",
        "look_at" if table.path == "camera" else "fixed",
        ("look_at", "tangent") if table.path == "camera" else ("fixed", "tangent"),
    )
    start = t.number("start", 0.0, lo=0.0, hi=1.0)
    end = t.number("end", 1.0, lo=0.0, hi=1.0)
    if end < start:
        raise t.error("end", f"expected end >= start ({start}), got {end}")
    t.finish()
    return Path(curve, points, order, knots, weights, orient, start, end)


def _align_z(direction: np.ndarray) -> np.ndarray:
    """(4, 4) minimal rotation taking +z to the unit ``direction``."""
    z = np.array([0.0, 0.0, 1.0])
    c = float(np.dot(z, direction))
    v = np.cross(z, direction)
    s = np.linalg.norm(v)
    m = np.eye(4)
    if s < 1e-12:
        if c < 0:
            m[:3, :3] = np.diag([1.0, -1.0, -1.0])  # half turn about x
        return m
    k = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]]) / s
    angle = np.arctan2(s, c)
    m[:3, :3] = np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * (k @ k)
    return m


def _point(p) -> str:
    return "[" + ", ".join(f"{x:.6g}" for x in p) + "]"


def frame_time(scene, frame: int) -> float:
    """Animation time s in [0, 1] of a frame (0 for a one-frame scene)."""
    n = scene.animation.frames
    return 0.0 if n <= 1 else frame / (n - 1)


def has_paths(scene) -> bool:
    """True when the camera or an object moves along a path."""
    return scene.camera.path is not None or any("path" in o.params for o in scene.objects)


def scene_at(scene, frame: int):
    """The still scene at ``frame``: paths applied to the camera and objects, then removed
    (so the result renders as it is and animating it again is a no-op)."""
    s = frame_time(scene, frame)
    cam = scene.camera
    if cam.path is not None:
        pos = cam.path.position(s)
        look = (
            pos + cam.path.tangent(s) if cam.path.orient == "tangent" else np.asarray(cam.look_at)
        )
        if np.linalg.norm(look - pos) < 1e-12:
            look = pos + cam.forward
        try:
            right, true_up, fwd = tf.look_at_frame(pos, look, cam.up)
        except ValueError as e:
            raise SceneError(
                str(scene.path),
                "camera.path",
                f"at frame {frame} the camera is at {_point(pos)}: {e}",
            ) from None
        dist = float(np.linalg.norm(look - pos)) if cam.type != "perspective" else cam.distance
        cam = replace(
            cam,
            position=pos,
            look_at=look,
            right=right,
            true_up=true_up,
            forward=fwd,
            distance=dist if cam.type != "perspective" else cam.distance,
            path=None,
        )
    objects = []
    for obj in scene.objects:
        p = obj.params.get("path")
        if p is not None:
            m = obj.transform
            if p.orient == "tangent":
                t = p.tangent(s)
                if np.linalg.norm(t) > 0:
                    m = _align_z(t) @ m
            m = tf.translate(p.position(s)) @ m
            params = {k: v for k, v in obj.params.items() if k != "path"}
            obj = replace(obj, transform=m, params=params)
        objects.append(obj)
    return replace(scene, camera=cam, objects=objects)


def parse_frames(text: str, n_frames: int) -> range:
    """``"A:B"`` (B exclusive), ``"A:"``, ``":B"`` or ``"N"`` -> range of frame numbers,
    within the scene's ``n_frames`` (frames 0 .. n_frames - 1: a frame past the last
    would only repeat the last pose).

    Raises ValueError with a readable message.
    """
    m = re.fullmatch(r"\s*(\d*)\s*(:\s*(\d*))?\s*", text or "")
    if not m or (m.group(1) == "" and m.group(2) is None):
        raise ValueError(f"--frames: expected A:B, A: or N (frame numbers), got {text!r}")
    a = int(m.group(1)) if m.group(1) else 0
    if m.group(2) is None:
        b = a + 1
    else:
        b = int(m.group(3)) if m.group(3) else n_frames
    if b <= a and a < n_frames:
        raise ValueError(f"--frames: empty range {text!r}")
    if b > n_frames or a >= n_frames:
        has = "1 frame (0)" if n_frames == 1 else f"{n_frames} frames (0..{n_frames - 1})"
        raise ValueError(f"--frames {text.strip()}: the scene has {has}; see [animation]")
    return range(a, b)


def frame_path(pattern: str, frame: int) -> str:
    """Replace the run of ``#`` in ``pattern`` by the zero-padded frame number
    (``out/frame_####.exr`` -> ``out/frame_0007.exr``)."""
    m = list(re.finditer(r"#+", pattern))
    if len(m) != 1:
        raise ValueError(
            f"{pattern}: expected one run of '#' for the frame number (e.g. frame_####.exr)"
        )
    run = m[0]
    return pattern[: run.start()] + str(frame).zfill(len(run.group())) + pattern[run.end() :]
