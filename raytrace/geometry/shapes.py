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

import logging
from pathlib import Path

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

    Returns ``(vertices, faces, uvs or None)``.  Raises ValueError with a readable
    one-line reason: an empty or unreadable file, a file that is not of the format its
    suffix names, a truncated PLY, faces referring to vertices that do not exist,
    non-finite vertex coordinates, no triangles.
    """
    import trimesh

    log = logging.getLogger("trimesh")
    if not log.handlers:  # trimesh's warnings must not reach stderr
        log.addHandler(logging.NullHandler())
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as e:
        raise ValueError(f"cannot read the file: {e.strerror or e}") from None
    if not data.strip():
        raise ValueError("the file is empty")
    suffix = path.suffix.lower()
    _check_format(suffix, data)
    try:
        mesh = trimesh.load(str(path), force="mesh", process=False)
    except IndexError as e:
        raise ValueError(f"a face refers to a vertex that does not exist ({_line(e)})") from None
    except Exception as e:  # trimesh raises many types for unreadable files
        raise ValueError(f"cannot read mesh: {_line(e)}") from None
    if not isinstance(mesh, trimesh.Trimesh):
        raise ValueError("the file holds no triangles")
    v = np.asarray(mesh.vertices, dtype=float)
    f = np.asarray(mesh.faces, dtype=np.int64)
    if suffix == ".ply":
        _check_ply_counts(data, len(v), len(f))
    if len(f) == 0:
        raise ValueError("the file holds no triangles")
    if f.min() < 0 or f.max() >= len(v):
        j = int(np.argmax((f < 0).any(axis=1) | (f >= len(v)).any(axis=1)))
        raise ValueError(
            f"face {j} refers to vertex {f[j].tolist()}, but the file has {len(v)} vertices"
        )
    if not np.all(np.isfinite(v)):
        j = int(np.argmax(~np.isfinite(v).all(axis=1)))
        raise ValueError(f"non-finite vertex coordinates: vertex {j} is {v[j].tolist()}")
    try:
        mesh.process()  # merge duplicate vertices, drop degenerate faces (trimesh's default)
    except Exception as e:
        raise ValueError(f"cannot read mesh: {_line(e)}") from None
    v = np.asarray(mesh.vertices, dtype=float)
    f = np.asarray(mesh.faces, dtype=np.int64)
    if len(f) == 0:
        raise ValueError("the file holds no triangles (all of them are degenerate)")
    uv = getattr(mesh.visual, "uv", None)
    if uv is not None and len(uv) == len(v):
        uv = np.asarray(uv, dtype=float)
    else:
        uv = None
    return v, f, uv


def _line(e: BaseException) -> str:
    text = " ".join(str(e).split()) or type(e).__name__
    return text if len(text) <= 300 else text[:297] + "..."


def _is_text(data: bytes) -> bool:
    if b"\0" in data:
        return False
    try:
        data.decode("utf-8")
    except UnicodeDecodeError:
        return False
    return True


def _check_format(suffix: str, data: bytes) -> None:
    """ValueError when ``data`` cannot be a file of the format named by ``suffix``."""
    if suffix in (".obj", ".off", ".gltf") and not _is_text(data):
        name = suffix[1:].upper()
        article = "an" if name[0] in "AEIOU" else "a"
        raise ValueError(
            f"not {article} {name} file: it holds binary data, and {name} is UTF-8 text"
        )
    if suffix == ".stl":
        n = int.from_bytes(data[80:84], "little") if len(data) >= 84 else None
        binary = n is not None and len(data) == 84 + 50 * n
        ascii_ = data.lstrip()[:5].lower() == b"solid" and _is_text(data)
        if not (binary or ascii_):
            said = f"; its header says {n} triangles" if n is not None else ""
            raise ValueError(
                'not an STL file: neither ASCII (text starting with "solid") nor binary '
                f"(84 + 50 n bytes for n triangles; it has {len(data)} bytes{said})"
            )
    if suffix == ".ply" and not (data.startswith(b"ply\n") or data.startswith(b"ply\r\n")):
        raise ValueError('not a PLY file: it does not start with the line "ply"')
    if suffix == ".glb" and not data.startswith(b"glTF"):
        raise ValueError('not a GLB file: it does not start with "glTF"')


def _check_ply_counts(data: bytes, n_vertices: int, n_faces: int) -> None:
    """ValueError when the PLY header declares other vertex/face counts than were read."""
    end = data.find(b"end_header")
    if end < 0:
        raise ValueError('not a PLY file: its header has no "end_header" line')
    declared = {}
    for line in data[:end].decode("ascii", "replace").splitlines():
        words = line.split()
        if len(words) == 3 and words[0] == "element" and words[2].isdigit():
            declared[words[1]] = int(words[2])
    want_v, want_f = declared.get("vertex", n_vertices), declared.get("face", 0)
    # polygons are split into triangles, so there may be more faces than declared
    if want_v != n_vertices or n_faces < want_f:
        raise ValueError(
            f"truncated or malformed PLY: its header declares {want_v} vertices and "
            f"{want_f} faces, the file holds {n_vertices} vertices and {n_faces} triangles"
        )
