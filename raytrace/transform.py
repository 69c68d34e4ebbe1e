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
* rotation by θ about an arbitrary axis with unit direction ``u`` through a point ``p``:
  ``T(p) R_u(θ) T(-p)`` with ``R_u(θ) = cos θ I + sin θ [u]x + (1 - cos θ) u uᵀ``
  (Rodrigues' formula; the same matrix as the course's composite of translating ``p`` to
  the origin, rotating the axis onto z, rotating about z and undoing both; Hearn & Baker,
  *Computer Graphics*, "General three-dimensional rotations")
* reflection in the plane through ``q`` with unit normal ``n``: ``T(q) (I - 2 n nᵀ)
  T(-q)`` (the xy plane: ``diag(1, 1, -1, 1)``)
* shear: ``x' = x + sh_xy y + sh_xz z``, ``y' = y + sh_yx x + sh_yz z``, ``z' = z + sh_zx x
  + sh_zy y``, optionally about a reference point ``p`` (``T(p) Sh T(-p)``)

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


def rotate_axis(axis, deg: float, about=(0.0, 0.0, 0.0)) -> np.ndarray:
    """(4, 4) rotation by ``deg`` degrees (right-handed) about the axis of direction
    ``axis`` (3,) (any non-zero length) through the point ``about`` (3,), world units."""
    u = np.asarray(axis, dtype=float)
    u = u / np.linalg.norm(u)
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    ux = np.array([[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]])
    m = np.eye(4)
    m[:3, :3] = c * np.eye(3) + s * ux + (1.0 - c) * np.outer(u, u)
    return _about(m, about)


#: The principal planes a ``reflect`` step names, by their unit normals.
PLANES = {"xy": (0.0, 0.0, 1.0), "yz": (1.0, 0.0, 0.0), "xz": (0.0, 1.0, 0.0)}


def reflect(normal, point=(0.0, 0.0, 0.0)) -> np.ndarray:
    """(4, 4) reflection in the plane through ``point`` (3,) with normal ``normal`` (3,),
    any non-zero length (determinant -1: it turns a mesh's faces inside out, which the
    geometry undoes by reversing their winding)."""
    n = np.asarray(normal, dtype=float)
    n = n / np.linalg.norm(n)
    m = np.eye(4)
    m[:3, :3] -= 2.0 * np.outer(n, n)
    return _about(m, point)


#: Shear coefficients by name: ``"xy"`` moves x in proportion to y, and so on.
SHEARS = {"xy": (0, 1), "xz": (0, 2), "yx": (1, 0), "yz": (1, 2), "zx": (2, 0), "zy": (2, 1)}


def shear(coefficients: dict, about=(0.0, 0.0, 0.0)) -> np.ndarray:
    """(4, 4) shear with the :data:`SHEARS` coefficients given (the rest 0), about the
    reference point ``about`` (3,) (points on the planes through it that each term
    measures from stay put)."""
    m = np.eye(4)
    for name, v in coefficients.items():
        m[SHEARS[name]] = float(v)
    return _about(m, about)


def _about(m: np.ndarray, p) -> np.ndarray:
    """``T(p) m T(-p)``: the linear transform m made to act about the point p."""
    p = np.asarray(p, dtype=float)
    return translate(p) @ m @ translate(-p)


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
    Raises ValueError when the points coincide (closer than 1e-9 of the larger's distance
    from the origin, where float64's rounding would leave the direction wrong by more than
    about 1e-7: a relative test, so a scene in tiny units keeps its camera) or ``up`` is
    parallel to the view.
    """
    position, look_at, up = (np.asarray(a, dtype=float) for a in (position, look_at, up))
    fwd = look_at - position
    size = max(np.linalg.norm(position), np.linalg.norm(look_at))
    if not np.linalg.norm(fwd) > 1e-9 * size:
        raise ValueError("position and look_at coincide")
    fwd /= np.linalg.norm(fwd)
    right = np.cross(fwd, up)
    if np.linalg.norm(right) < 1e-9 * max(1.0, np.linalg.norm(up)):
        raise ValueError("up is parallel to the viewing direction (or zero)")
    right /= np.linalg.norm(right)
    true_up = np.cross(right, fwd)
    return right, true_up, fwd
