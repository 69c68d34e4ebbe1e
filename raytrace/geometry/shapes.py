"""Canonical shapes (Mitsuba 3's, before ``transform``) as triangle meshes, and mesh files.

Each function returns ``(vertices (n, 3) float64, faces (m, 3) int64, uvs (n, 2) float64)``
in object space, triangles counter-clockwise seen from the front (the side the
geometric normal ``cross(p1 - p0, p2 - p0)`` points to).

=========== =================================================== ==========================
shape       object space                                         uv
=========== =================================================== ==========================
rectangle   [-1, 1]^2 in z = 0, facing +z                        ((x + 1) / 2, (y + 1) / 2)
box         the cube [-1, 1]^3, faces outward                    per face [0, 1]^2
disk        radius 1 in z = 0, facing +z                         (r, phi / 2 pi)
cylinder    radius 1, z in [0, 1], open ends, facing outward     (phi / 2 pi, z)
=========== =================================================== ==========================

Disk and cylinder are tessellated with ``segments`` around the axis; the Mitsuba
reference receives these very triangles, so both renderers see the same surface.
"""

from __future__ import annotations

import numpy as np


def rectangle():
    v = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float)
    f = np.array([[0, 1, 2], [0, 2, 3]])
    return v, f, (v[:, :2] + 1) / 2


def box():
    verts, faces, uvs = [], [], []
    quad_uv = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    for axis in range(3):
        for sign in (-1.0, 1.0):
            n = np.zeros(3)
            n[axis] = sign
            # Two tangents with t1 x t2 = n, so the quad winds counter-clockwise about n.
            t1 = np.roll(n, 1) if sign > 0 else -np.roll(n, 1)
            t2 = np.cross(n, t1)
            base = len(verts)
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                verts.append(n + du * t1 + dv * t2)
            uvs.extend(quad_uv)
            faces.extend([[base, base + 1, base + 2], [base, base + 2, base + 3]])
    return np.array(verts), np.array(faces), np.array(uvs)


def disk(segments: int = 128):
    phi = np.linspace(0, 2 * np.pi, segments + 1)
    rim = np.stack([np.cos(phi), np.sin(phi), np.zeros_like(phi)], axis=1)
    # One centre vertex per segment, so uv = (r, phi / 2pi) has no wrap-around seam.
    centre = np.zeros((segments, 3))
    v = np.vstack([rim, centre])
    uv = np.vstack(
        [
            np.stack([np.ones_like(phi), phi / (2 * np.pi)], axis=1),
            np.stack([np.zeros(segments), (phi[:-1] + phi[1:]) / (4 * np.pi)], axis=1),
        ]
    )
    k = np.arange(segments)
    f = np.stack([segments + 1 + k, k, k + 1], axis=1)
    return v, f, uv


def cylinder(segments: int = 128):
    phi = np.linspace(0, 2 * np.pi, segments + 1)
    ring = np.stack([np.cos(phi), np.sin(phi)], axis=1)
    bottom = np.hstack([ring, np.zeros((segments + 1, 1))])
    top = np.hstack([ring, np.ones((segments + 1, 1))])
    v = np.vstack([bottom, top])
    uv = np.vstack(
        [
            np.stack([phi / (2 * np.pi), np.zeros_like(phi)], 1),
            np.stack([phi / (2 * np.pi), np.ones_like(phi)], 1),
        ]
    )
    k = np.arange(segments)
    t = segments + 1
    f = np.vstack([np.stack([k, k + 1, t + k + 1], 1), np.stack([k, t + k + 1, t + k], 1)])
    return v, f, uv


def load_mesh_file(path):
    """Read OBJ / PLY / STL / GLB through trimesh (imported lazily: it is slow to import).

    Returns ``(vertices, faces, uvs or None)``.  Raises ValueError with a readable reason.
    """
    import trimesh

    try:
        mesh = trimesh.load(str(path), force="mesh")
    except Exception as e:  # trimesh raises many types for unreadable files
        raise ValueError(f"cannot read mesh: {e}") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise ValueError("the file holds no triangles")
    v = np.asarray(mesh.vertices, dtype=float)
    f = np.asarray(mesh.faces, dtype=np.int64)
    if not np.all(np.isfinite(v)):
        raise ValueError("the mesh has non-finite vertex coordinates")
    uv = getattr(mesh.visual, "uv", None)
    if uv is not None and len(uv) == len(v):
        uv = np.asarray(uv, dtype=float)
    else:
        uv = None
    return v, f, uv
