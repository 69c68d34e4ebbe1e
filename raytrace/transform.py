"""4x4 homogeneous transforms of the course (docs/course-notes.md, "Transforms").

Points are column vectors ``P = [x y z 1]^T`` and a transform acts as ``P' = M . P``.
Composing steps "in the order written" (scene files) means the first step is applied
first: ``M = M_n ... M_2 . M_1``.

Matrices (angles in degrees at the API, as in scene files):

* translation  ``T = [[1,0,0,tx],[0,1,0,ty],[0,0,1,tz],[0,0,0,1]]``
* about z      ``x' = x cos - y sin,  y' = x sin + y cos,  z' = z``
* about x      ``y' = y cos - z sin,  z' = y sin + z cos,  x' = x``
* about y      ``x' = x cos + z sin,  z' = -x sin + z cos, y' = y`` (the matrix the course's
  notes print; their written equations are a slip, see docs/course-notes.md)
* scaling      ``diag(sx, sy, sz, 1)``

Normals transform by the inverse transpose of the upper 3x3 block
(:func:`normal_matrix`).
"""

from __future__ import annotations

import numpy as np


def translate(t) -> np.ndarray:
    """(4, 4) translation by t = (tx, ty, tz), world units."""
    m = np.eye(4)
    m[:3, 3] = np.asarray(t, dtype=float)
    return m


def rotate_x(deg: float) -> np.ndarray:
    """(4, 4) rotation about the x axis by ``deg`` degrees (right-handed)."""
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]], float)


def rotate_y(deg: float) -> np.ndarray:
    """(4, 4) rotation about the y axis by ``deg`` degrees (right-handed)."""
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]], float)


def rotate_z(deg: float) -> np.ndarray:
    """(4, 4) rotation about the z axis by ``deg`` degrees (right-handed)."""
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], float)


def scale(s) -> np.ndarray:
    """(4, 4) scaling by a scalar or (sx, sy, sz)."""
    s = np.broadcast_to(np.asarray(s, dtype=float), (3,))
    return np.diag([s[0], s[1], s[2], 1.0])


def compose(*steps: np.ndarray) -> np.ndarray:
    """Compose (4, 4) steps applied in the order given: ``steps[-1] @ ... @ steps[0]``."""
    m = np.eye(4)
    for step in steps:
        m = step @ m
    return m


def apply_points(m: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Transform (n, 3) points by a (4, 4) matrix, with the homogeneous divide."""
    p = np.asarray(p, dtype=float)
    h = p @ m[:3, :3].T + m[:3, 3]
    w = p @ m[3, :3] + m[3, 3]
    return h / w[:, None]


def apply_vectors(m: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Transform (n, 3) direction vectors (no translation)."""
    return np.asarray(v, dtype=float) @ m[:3, :3].T


def normal_matrix(m: np.ndarray) -> np.ndarray:
    """(3, 3) inverse transpose of the linear part: the matrix that maps normals."""
    return np.linalg.inv(m[:3, :3]).T


def apply_normals(m: np.ndarray, n: np.ndarray) -> np.ndarray:
    """Transform (n, 3) normals by the inverse transpose and renormalise."""
    out = np.asarray(n, dtype=float) @ normal_matrix(m).T
    length = np.linalg.norm(out, axis=1, keepdims=True)
    return out / np.where(length > 0, length, 1.0)


def look_at_frame(position, look_at, up):
    """Orthonormal camera frame (right, true_up, forward), each (3,), from a look-at.

    ``forward`` points from ``position`` to ``look_at``; ``right = forward x up``.
    Raises ValueError when the points coincide or ``up`` is parallel to the view.
    """
    position, look_at, up = (np.asarray(a, dtype=float) for a in (position, look_at, up))
    fwd = look_at - position
    if np.linalg.norm(fwd) < 1e-12:
        raise ValueError("position and look_at coincide")
    fwd /= np.linalg.norm(fwd)
    right = np.cross(fwd, up)
    if np.linalg.norm(right) < 1e-9 * max(1.0, np.linalg.norm(up)):
        raise ValueError("up is parallel to the viewing direction (or zero)")
    right /= np.linalg.norm(right)
    true_up = np.cross(right, fwd)
    return right, true_up, fwd
