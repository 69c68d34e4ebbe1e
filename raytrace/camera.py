"""Cameras: the course's projection matrices and the rays they imply (docs/course-notes.md).

All three projections share one viewing frame (see :class:`raytrace.scene.model.Camera`):
``x_v = right``, ``y_v = up``, ``z_v = back`` (towards the viewer), origin ``position``
for perspective and ``look_at`` for parallel projections.  In that frame:

Perspective (docs/course-notes.md, "Projections")::

    dp = z_prp - z_vp,   h = (z_prp - z) / dp,   x_p = x / h,   y_p = y / h

    [x_n]   [1  0       0            0         ] [x]
    [y_n] = [0  1       0            0         ] [y]      x_p = x_n / h,  y_p = y_n / h
    [z_n]   [0  0  -z_vp/dp   z_vp (z_prp/dp)  ] [z]
    [ h ]   [0  0    -1/dp       z_prp/dp      ] [1]

  The viewer sits at ``(0, 0, z_prp)`` and looks towards -z; the view window
  ``(xmin, xmax, ymin, ymax)`` lies on the plane ``z = z_vp``.  A ``fov`` camera is
  ``z_prp = 0``, ``z_vp = -1``, window ``+-tan(fov / 2)`` (times the aspect in x).
  The ray through view-plane point ``(x_p, y_p)`` starts at the viewer with direction
  ``(x_p, y_p, z_vp - z_prp)``.

Parallel, oblique (docs/course-notes.md, "Projections")::

    x_p = x + z L1 cos(phi),   y_p = y + z L1 sin(phi),   L1 = 1 / tan(alpha)

    M_parallel = [[1, 0, L1 cos(phi), 0],
                  [0, 1, L1 sin(phi), 0],
                  [0, 0, 1,           0],   <- a row of zeros (the notes' print) would discard
                  [0, 0, 0,           1]]      depth; a renderer keeps z

  Orthographic is ``L1 = 0`` (alpha = 90 degrees).  Cavalier: alpha = 45 (L1 = 1);
  cabinet: tan(alpha) = 2 (L1 = 1/2).  Every point of the ray through ``(x_p, y_p)``
  projects to ``(x_p, y_p)``, so its direction is ``(L1 cos(phi), L1 sin(phi), -1)``;
  it starts ``distance`` (= |position - look_at|) in front of the plane ``z = 0``.

Raster mapping: pixel ``(i, j)`` (j down) plus sample offset ``(sx, sy)`` in [0, 1)^2 maps
to ``x_p = xmin + (i + sx) / W (xmax - xmin)``, ``y_p = ymax - (j + sy) / H (ymax - ymin)``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .scene.model import Camera

# Layout of the packed camera parameters read by the kernels.
C_TYPE, C_POS, C_RIGHT, C_UP, C_BACK, C_WINDOW = 0, 1, 4, 7, 10, 13
C_ZPRP, C_ZVP, C_SHEARX, C_SHEARY, C_DIST, C_LOOKAT = 17, 18, 19, 20, 21, 22
CAMERA_WORDS = 25
TYPE_PERSPECTIVE, TYPE_PARALLEL = 0, 1


def pack(cam: Camera) -> np.ndarray:
    """(CAMERA_WORDS,) float64 parameters for :func:`camera_ray`."""
    p = np.zeros(CAMERA_WORDS)
    p[C_TYPE] = TYPE_PERSPECTIVE if cam.type == "perspective" else TYPE_PARALLEL
    p[C_POS : C_POS + 3] = cam.position
    p[C_RIGHT : C_RIGHT + 3] = cam.right
    p[C_UP : C_UP + 3] = cam.true_up
    p[C_BACK : C_BACK + 3] = -cam.forward
    p[C_WINDOW : C_WINDOW + 4] = cam.window
    p[C_ZPRP], p[C_ZVP] = cam.z_prp, cam.z_vp
    l1 = cam.l1
    p[C_SHEARX] = l1 * np.cos(np.radians(cam.phi))
    p[C_SHEARY] = l1 * np.sin(np.radians(cam.phi))
    p[C_DIST] = cam.distance
    p[C_LOOKAT : C_LOOKAT + 3] = cam.look_at
    return p


def view_matrix(cam: Camera) -> np.ndarray:
    """(4, 4) viewing-from-world matrix (rows right, up, back; origin as above)."""
    origin = cam.position if cam.type == "perspective" else cam.look_at
    r = np.stack([cam.right, cam.true_up, -cam.forward])
    m = np.eye(4)
    m[:3, :3] = r
    m[:3, 3] = -r @ origin
    return m


def projection_matrix(cam: Camera) -> np.ndarray:
    """(4, 4) projection in viewing coordinates, exactly the course's matrices (see module doc).

    Perspective returns the homogeneous form (divide x, y by the 4th row ``h``); the
    oblique/orthographic form keeps z for depth tests.
    """
    if cam.type == "perspective":
        dp = cam.z_prp - cam.z_vp
        return np.array(
            [
                [1, 0, 0, 0],
                [0, 1, 0, 0],
                [0, 0, -cam.z_vp / dp, cam.z_vp * cam.z_prp / dp],
                [0, 0, -1 / dp, cam.z_prp / dp],
            ],
            float,
        )
    l1, phi = cam.l1, np.radians(cam.phi)
    return np.array(
        [[1, 0, l1 * np.cos(phi), 0], [0, 1, l1 * np.sin(phi), 0], [0, 0, 1, 0], [0, 0, 0, 1]],
        float,
    )


def project(cam: Camera, points: np.ndarray) -> np.ndarray:
    """(n, 3) world points -> (n, 3) ``(x_p, y_p, z_view)`` on the view plane."""
    pts = np.hstack([np.asarray(points, float), np.ones((len(points), 1))])
    v = pts @ view_matrix(cam).T
    q = v @ projection_matrix(cam).T
    return np.stack([q[:, 0] / q[:, 3], q[:, 1] / q[:, 3], v[:, 2]], axis=1)


def vanishing_points(cam: Camera) -> dict:
    """Where the world's principal axes vanish on the view plane of a perspective camera.

    Lines of direction d (view coordinates ``d_v``) converge as ``t -> inf`` on
    ``x_p = x / h`` with ``h = (z_prp - z - t d_z) / dp`` to ``(-dp d_x / d_z, -dp d_y /
    d_z)``; a direction parallel to the view plane (``d_z = 0``) has no vanishing point (its
    lines stay parallel).  Returns {"x" | "y" | "z": (x_p, y_p) or None}; one, two or three
    points make a one-, two- or three-point perspective.  A parallel camera has none.
    """
    out = {}
    r = view_matrix(cam)[:3, :3]
    for name, d in (("x", (1.0, 0.0, 0.0)), ("y", (0.0, 1.0, 0.0)), ("z", (0.0, 0.0, 1.0))):
        dv = r @ np.asarray(d)
        if cam.type != "perspective" or abs(dv[2]) < 1e-12:
            out[name] = None
            continue
        dp = cam.z_prp - cam.z_vp
        out[name] = (float(-dp * dv[0] / dv[2]), float(-dp * dv[1] / dv[2]))
    return out


def to_raster(cam: Camera, width: int, height: int, xy: np.ndarray) -> np.ndarray:
    """(n, 2) view-plane coordinates -> (n, 2) continuous raster (x right, y down) coordinates."""
    xmin, xmax, ymin, ymax = cam.window
    px = (xy[:, 0] - xmin) / (xmax - xmin) * width
    py = (ymax - xy[:, 1]) / (ymax - ymin) * height
    return np.stack([px, py], axis=1)


@njit(cache=True, forceinline=True)
def camera_ray(cam, i, j, sx, sy, width, height):
    """Ray through raster position ``(i + sx, j + sy)``: origin (3 floats), unit direction (3)."""
    xp = cam[C_WINDOW] + (i + sx) / width * (cam[C_WINDOW + 1] - cam[C_WINDOW])
    yp = cam[C_WINDOW + 3] - (j + sy) / height * (cam[C_WINDOW + 3] - cam[C_WINDOW + 2])
    if cam[C_TYPE] == TYPE_PERSPECTIVE:
        zp = cam[C_ZPRP]
        dz = cam[C_ZVP] - zp
        ox = cam[C_POS] + zp * cam[C_BACK]
        oy = cam[C_POS + 1] + zp * cam[C_BACK + 1]
        oz = cam[C_POS + 2] + zp * cam[C_BACK + 2]
        dx = xp * cam[C_RIGHT] + yp * cam[C_UP] + dz * cam[C_BACK]
        dy = xp * cam[C_RIGHT + 1] + yp * cam[C_UP + 1] + dz * cam[C_BACK + 1]
        dzz = xp * cam[C_RIGHT + 2] + yp * cam[C_UP + 2] + dz * cam[C_BACK + 2]
    else:
        a, b, dist = cam[C_SHEARX], cam[C_SHEARY], cam[C_DIST]
        # Origin: the view-plane point, moved back along the ray by `dist` in z.
        ox = (
            cam[C_LOOKAT]
            + (xp - dist * a) * cam[C_RIGHT]
            + (yp - dist * b) * cam[C_UP]
            + dist * cam[C_BACK]
        )
        oy = (
            cam[C_LOOKAT + 1]
            + (xp - dist * a) * cam[C_RIGHT + 1]
            + (yp - dist * b) * cam[C_UP + 1]
            + dist * cam[C_BACK + 1]
        )
        oz = (
            cam[C_LOOKAT + 2]
            + (xp - dist * a) * cam[C_RIGHT + 2]
            + (yp - dist * b) * cam[C_UP + 2]
            + dist * cam[C_BACK + 2]
        )
        dx = a * cam[C_RIGHT] + b * cam[C_UP] - cam[C_BACK]
        dy = a * cam[C_RIGHT + 1] + b * cam[C_UP + 1] - cam[C_BACK + 1]
        dzz = a * cam[C_RIGHT + 2] + b * cam[C_UP + 2] - cam[C_BACK + 2]
    inv = 1.0 / np.sqrt(dx * dx + dy * dy + dzz * dzz)
    return ox, oy, oz, dx * inv, dy * inv, dzz * inv


#: Mitsuba's near clip, world units: our rays start at the eye (t = 0), Mitsuba's moves
#: them by near_clip along the ray; far below any feature size, whatever the scene's size
#: (a clip proportional to the size hid a sphere 0.5 from the eye of a scene with a floor
#: 10^6 wide).  The projection stays accurate in float32 at this near / far ratio: its
#: entries are far / (far - near) and near far / (far - near).
MITSUBA_NEAR_CLIP = 1e-6


def mitsuba_clip_range(cam: Camera, bounds) -> tuple[float, float]:
    """(near_clip, far_clip) of the Mitsuba sensor for ``cam`` and a scene inside
    ``bounds`` ((lo, hi), each (3,), or None for an empty scene): near MITSUBA_NEAR_CLIP,
    far beyond every corner of the box from any ray origin of the camera (twice the
    farthest corner's distance from the eye, stretched by an oblique camera's slant,
    plus the size of the box and of the eye's coordinates)."""
    fwd = np.asarray(cam.forward, float)
    eye = np.asarray(cam.position, float) - cam.z_prp * fwd
    if bounds is None:
        return MITSUBA_NEAR_CLIP, 1e3 * max(1.0, float(np.max(np.abs(eye))))
    lo, hi = (np.asarray(b, float) for b in bounds)
    corners = np.array([[a, b, c] for a in (lo[0], hi[0]) for b in (lo[1], hi[1])
                        for c in (lo[2], hi[2])])  # fmt: skip
    size = max(1.0, float(np.linalg.norm(hi - lo)), float(np.max(np.abs(eye))))
    reach = float(np.max(np.linalg.norm(corners - eye, axis=1)))
    slant = math.sqrt(1.0 + cam.l1 * cam.l1) if cam.type == "oblique" else 1.0
    return MITSUBA_NEAR_CLIP, slant * (2.0 * reach + 2.0 * (cam.distance or 0.0)) + size


def mitsuba_parallel_to_world(cam: Camera, aspect: float) -> np.ndarray:
    """(4, 4) ``to_world`` of the Mitsuba 3 ``orthographic`` sensor whose rays are our
    parallel (orthographic or oblique) camera's for the same film position, ``aspect`` the
    film's width / height.  Mitsuba's orthographic camera space has x in [-1, 1] (to the
    left), y in [-1/aspect, 1/aspect] and rays along +z from z = 0; the shear of an
    oblique projection goes into the third column (rays along ``to_world (0, 0, 1)``), and
    rays start ``cam.distance`` in front of the projection plane through ``look_at``.
    Used by the reference converter and by the Mitsuba XML export."""
    xmin, xmax, ymin, ymax = cam.window
    cx, cy = (xmin + xmax) / 2, (ymin + ymax) / 2
    wx, wy = xmax - xmin, ymax - ymin
    right, up, fwd = (np.asarray(v, float) for v in (cam.right, cam.true_up, cam.forward))
    phi = np.radians(cam.phi)
    a, b = cam.l1 * np.cos(phi), cam.l1 * np.sin(phi)
    dist = cam.distance
    look = np.asarray(cam.look_at, float)
    m = np.eye(4)
    m[:3, 0] = -(wx / 2) * right
    m[:3, 1] = (aspect * wy / 2) * up
    m[:3, 2] = a * right + b * up + fwd
    m[:3, 3] = look + (cx - dist * a) * right + (cy - dist * b) * up - dist * fwd
    return m
