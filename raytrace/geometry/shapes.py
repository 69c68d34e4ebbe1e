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

import base64
import binascii
import hashlib
import io
import json
import logging
import math
import os
import re
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import unquote, unquote_to_bytes

import numpy as np

from ..errors import one_line, warn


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


def uv_sphere(center, radius, n_lon: int, n_lat: int):
    """(V (n, 3), F (m, 3) int64, N (n, 3)) of a UV sphere about ``center`` (3,) of
    ``radius`` (a negative radius mirrors it through its centre, which turns its faces
    inward; N stays the outward direction), ``n_lon`` segments around the z axis and
    ``n_lat`` from pole to pole; faces wound outward."""
    theta = np.linspace(0.0, np.pi, n_lat + 1)[1:-1]
    phi = np.linspace(0.0, 2 * np.pi, n_lon, endpoint=False)
    th, ph = np.meshgrid(theta, phi, indexing="ij")
    ring = np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)], -1).reshape(
        -1, 3
    )
    n = np.vstack([[0, 0, 1.0], ring, [0, 0, -1.0]])
    north, south = 0, len(n) - 1
    idx = lambda i, j: 1 + i * n_lon + (j % n_lon)  # noqa: E731
    # per meridian j: the cap at the north pole, two triangles per band, the south cap
    # (arrays at once: the loop over 16.8 M faces of 4096 segments took half a minute)
    j = np.arange(n_lon, dtype=np.int64)[:, None]
    i = np.arange(n_lat - 2, dtype=np.int64)[None, :]
    a, b, c, d = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
    bands = np.stack([np.stack([a, b, c], -1), np.stack([a, c, d], -1)], axis=2)
    top = np.stack([np.full_like(j, north), idx(0, j), idx(0, j + 1)], -1)
    bottom = np.stack([idx(n_lat - 2, j), np.full_like(j, south), idx(n_lat - 2, j + 1)], -1)
    f = np.concatenate([top, bands.reshape(n_lon, -1, 3), bottom], axis=1).reshape(-1, 3)
    return np.asarray(center) + radius * n, f, n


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


class MeshFileError(ValueError):
    """Why a mesh file cannot be read, in one readable line."""


#: Mesh file suffixes read through trimesh (``load_scene`` gives them a quick-look scene).
MESH_SUFFIXES = (".obj", ".ply", ".stl", ".off", ".glb", ".gltf")


@dataclass(eq=False)
class MeshFile:
    """One mesh file, read once: the triangles of each of its face groups, concatenated
    group after group, in the file's own coordinates (glTF nodes' transforms applied).

    A face group is the faces that share one material of the file: an OBJ's ``usemtl``
    name, a glTF material's name (:func:`gltf_group_names`); ``""`` holds the faces the
    file gives no material (all faces of PLY, STL and OFF files).  Group ``g`` is
    ``vertices[v0:v1]`` and ``faces[f0:f1] - v0`` with ``(v0, v1, f0, f1) = spans[g]``.
    """

    path: Path
    groups: list  #: group names, in file order
    vertices: np.ndarray  #: (n, 3) float64
    faces: np.ndarray  #: (m, 3) int64, indices into ``vertices``
    #: (n, 2) float64 texture coordinates, NaN rows where a group has none; None: none at all
    uvs: np.ndarray | None
    #: (n, 3) float64 the file's unit vertex normals, NaN rows where it has none; None: none
    normals: np.ndarray | None
    spans: dict  #: group -> (v0, v1, f0, f1)
    #: (line or None, message) of each warning about the file, printed when it is read
    notes: list = field(default_factory=list)
    #: vertex normals of the whole file, made from its faces when first needed (by
    #: :func:`raytrace.geometry.object_mesh`), so groups share them along their borders
    smooth: np.ndarray | None = None

    def span(self, group: str | None = None) -> tuple[int, int, int, int]:
        """``(v0, v1, f0, f1)`` of ``group`` (None: the whole file); ValueError when the
        file has no faces of it."""
        if group is None:
            return 0, len(self.vertices), 0, len(self.faces)
        if group not in self.spans:
            have = ", ".join(f'"{g}"' for g in self.spans) or "none"
            what = "without a material" if group == "" else f'of material "{group}"'
            raise MeshFileError(f"the file holds no triangles {what} (its face groups: {have})")
        return self.spans[group]


#: The last mesh file read, ``((resolved path, sha256 of its bytes), MeshFile)``: the quick
#: look frames a mesh on its bounds and the build that follows reads it from here, once.
_LAST: tuple | None = None
#: the warnings already printed: (file, its sha256, line, message)
_SAID: set = set()


def read_mesh_file(path, cache: dict | None = None) -> MeshFile:
    """Read a mesh file (:data:`MESH_SUFFIXES`) through trimesh (imported lazily: it is
    slow to import) into a :class:`MeshFile`.

    ``cache`` (a dict the caller keeps, e.g. for one build) maps resolved paths to files
    already read; besides, the last file read is kept and reused while its bytes are the
    same.  Raises ValueError with a readable one-line reason: an empty or unreadable file,
    a file that is not of the format its suffix names, a truncated PLY, faces referring to
    vertices that do not exist, non-finite vertex coordinates, no triangles.
    """
    global _LAST
    path = Path(path)
    key = str(path.resolve())
    if cache is not None and key in cache:
        return cache[key]
    data = read_mesh_bytes(path)
    digest = hashlib.sha256(data).hexdigest()
    if _LAST is not None and _LAST[0] == (key, digest):
        mesh = _LAST[1]
    else:
        _LAST = None  # release the previous file before reading the next
        notes: list = []
        try:
            mesh = _read(path, data, notes)
        finally:  # (also before an error: a skipped primitive may be why there is none)
            for line, message in notes:
                said = (key, digest, line, message)
                if said not in _SAID:  # once per file state (profile built twice: sweep 15)
                    if len(_SAID) > 10_000:
                        _SAID.clear()
                    _SAID.add(said)
                    warn(path, line, message)
        _LAST = ((key, digest), mesh)
    if cache is not None:
        cache[key] = mesh
    return mesh


def load_mesh_file(path):
    """``(vertices, faces, uvs or None)`` of a whole mesh file (see :func:`read_mesh_file`)."""
    m = read_mesh_file(path)
    uv = m.uvs if m.uvs is not None and np.all(np.isfinite(m.uvs)) else None
    return m.vertices, m.faces, uv


def mesh_companions(path) -> list[Path]:
    """The files mesh file ``path`` reads besides itself, those that exist: an OBJ's MTL
    libraries (``mtllib``: one file name, or several separated by blanks, relative to the
    OBJ), a glTF's external buffers and images (relative URIs).  Nothing for other formats
    or a file that cannot be read (its reader says why)."""
    path = Path(path)
    suffix = path.suffix.lower()
    out: list[Path] = []
    try:
        if suffix == ".obj":
            for _line, text in scan_obj(read_mesh_bytes(path)).mtllibs:
                names = [text] if (path.parent / text).is_file() else text.split()
                out += [(path.parent / n).resolve() for n in names]
        elif suffix == ".gltf":
            doc = json.loads(path.read_text(encoding="utf-8"))
            for b in doc.get("buffers", []) + doc.get("images", []):
                uri = b.get("uri", "") if isinstance(b, dict) else ""
                if isinstance(uri, str) and uri and not uri.startswith("data:"):
                    out.append(gltf_uri_file(path, uri).resolve())
    except (OSError, ValueError, AttributeError, TypeError):
        return []
    return list(dict.fromkeys(p for p in out if p.is_file()))


def read_mesh_bytes(path) -> bytes:
    """The bytes of mesh file ``path``; ValueError when it cannot be read, is empty, or
    cannot be a file of the format its suffix names."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as e:
        raise MeshFileError(f"cannot read the file: {e.strerror or e}") from None
    if not data.strip():
        raise MeshFileError("the file is empty")
    suffix = path.suffix.lower()
    if suffix in (".obj", ".off", ".stl") and not (suffix == ".stl" and _stl_binary(data)):
        # a UTF-8 byte-order mark is no statement (sweep 17: an ASCII STL with one was
        # "not an STL file", as trimesh reads it)
        data = data.removeprefix(b"\xef\xbb\xbf")
    _check_format(suffix, data)
    text = suffix in (".obj", ".off") or (suffix == ".stl" and not _stl_binary(data))
    if text and not _is_utf8(data):
        data = data.decode("latin-1").encode("utf-8")  # as the MTL reader takes such text
    if suffix == ".obj":
        # CRLF and CR-only lines end as LF ones
        if b"\r" in data:
            data = data.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
        if b"\\\n" in data:
            data = _joined_continuations(data)
    return data


def _joined_continuations(data: bytes) -> bytes:
    """OBJ text (LF lines) with each line that ends in a backslash joined to the next, as
    the OBJ spec allows (sweep 17: such a "v" line was "expects 3 numbers ... got 2"); the
    lines it took follow it empty, so every line keeps its number (an error names the
    first line of the statement)."""
    out, taken, pending = [], 0, b""
    for ln in data.split(b"\n"):
        if ln.endswith(b"\\"):
            pending += ln[:-1] + b" "
            taken += 1
            continue
        out.append(pending + ln)
        out += [b""] * taken
        pending, taken = b"", 0
    if pending:
        out.append(pending)
        out += [b""] * (taken - 1)
    return b"\n".join(out)


def _trimesh():
    import trimesh

    log = logging.getLogger("trimesh")
    if not log.handlers:  # trimesh's warnings must not reach stderr
        log.addHandler(logging.NullHandler())
    return trimesh


def _read(path: Path, data: bytes, notes: list) -> MeshFile:
    """The :class:`MeshFile` of ``data``, the bytes of ``path``; warnings go to ``notes``."""
    trimesh = _trimesh()
    suffix = path.suffix.lower()
    if suffix == ".off":
        _check_off_counts(data)
    if suffix == ".ply":
        _check_ply_header(data)
    try:
        if suffix == ".obj":
            try:
                parts = _obj_parts(trimesh, data, notes)
            except (ValueError, IndexError) as e:
                if isinstance(e, MeshFileError):
                    raise
                _locate_obj_mistake(data)  # names the line where it can
                raise
        elif suffix in (".glb", ".gltf"):
            parts = _gltf_parts(trimesh, path, data, notes)
        elif suffix == ".ply" and (arrays := _ply_arrays(data, notes)) is not None:
            parts = [("", arrays)]
            _note_ply_colours(data, notes)
        else:  # (STL and OFF from the bytes read: their text may have been re-encoded)
            where = io.BytesIO(data) if suffix in (".stl", ".off") else str(path)
            # (numpy's overflow warnings on 1e300 coordinates reached stderr before our
            # message, sweep 17; such numbers are refused below)
            with np.errstate(all="ignore"), warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)
                loaded = trimesh.load(where, file_type=suffix[1:], process=False)  # (force=
                # "mesh" drops normals)
            if isinstance(loaded, trimesh.Scene):
                parts = _scene_parts(trimesh, loaded, lambda mesh: "")
            else:
                parts = [("", loaded)]
            if suffix == ".ply":
                _note_ply_colours(data, notes)
    except IndexError as e:
        raise MeshFileError(f"a face refers to a vertex that does not exist ({_line(e)})") from None
    except MeshFileError:
        raise
    except StopIteration:  # trimesh's OBJ reader on a file without geometry
        raise MeshFileError("the file holds no triangles") from None
    except Exception as e:  # trimesh raises many types for unreadable files
        if suffix == ".stl" and not _stl_binary(data):
            _locate_stl_mistake(data)  # names the line where it can
        raise MeshFileError(f"cannot read mesh: {_line(e)}") from None
    groups, vs, fs, uvs, ns, spans = [], [], [], [], [], {}
    nv = nf = 0
    has_uv = has_n = False
    by_group: dict = {}
    for group, mesh in parts:
        by_group.setdefault(group, []).append(mesh)
    for group, meshes in by_group.items():
        v0, f0 = nv, nf
        for mesh in meshes:
            try:
                got = _checked_part(trimesh, mesh, data if suffix == ".ply" else None, notes)
            except MeshFileError as e:
                if suffix == ".obj" and str(e).startswith("non-finite"):
                    _locate_obj_non_finite(data, str(e))
                raise
            if got is None:
                continue
            v, f, uv, n = got
            vs.append(v)
            fs.append(f + nv)
            uvs.append(uv if uv is not None else np.full((len(v), 2), np.nan))
            ns.append(n if n is not None else np.full((len(v), 3), np.nan))
            has_uv |= uv is not None
            has_n |= n is not None
            nv += len(v)
            nf += len(f)
        if nf > f0:
            groups.append(group)
            spans[group] = (v0, nv, f0, nf)
    if nf == 0:
        if suffix == ".obj":  # (faces that refer past the vertices: name the line, sweep 17)
            _locate_obj_mistake(data)
        if suffix == ".stl" and not _stl_binary(data):
            _locate_stl_mistake(data)
        raise MeshFileError("the file holds no triangles" + _no_triangles_why(suffix, data))
    if suffix == ".obj" and (
        (not has_n and _has_line(data, b"vn ")) or (not has_uv and _has_line(data, b"vt "))
        or (not _has_line(data, b"vt ") and re.search(rb"\nf [^\n]*[0-9]/[0-9-]", data))
        or (not _has_line(data, b"vn ") and re.search(rb"\nf [^\n]*/[0-9-]*/[0-9-]", data))
    ):  # fmt: skip
        _locate_obj_mistake(data)  # trimesh drops normals or uvs that faces refer past
    return MeshFile(
        path=path,
        groups=groups,
        vertices=np.concatenate(vs),
        faces=np.concatenate(fs),
        uvs=np.concatenate(uvs) if has_uv else None,
        normals=np.concatenate(ns) if has_n else None,
        spans=spans,
        notes=notes,
    )


def _ply_arrays(data: bytes, notes: list):
    """``(vertices, faces, uv or None, normals or None)`` of a PLY file of triangles, as
    trimesh's PLY reader (``trimesh.exchange.ply.load_ply``) gives them, or of polygons
    cut here (:func:`_ply_polygons`); None for other files (no faces: :func:`_read` then
    goes through ``trimesh.load``).  The ``Trimesh`` that ``trimesh.load`` builds around
    the same arrays converts and hashes them, a quarter of a 1.3 M-triangle file's load
    for nothing used here (``benchmarks/large_mesh.py``).  A binary PLY whose faces mix
    vertex counts (Blender writes them) is read by :func:`raytrace.geometry.ply_faces.
    binary_mesh`: trimesh sizes every face record as the first, and where the sizes
    added up it read wrong triangles without a word (sweep 17)."""
    from trimesh.exchange.ply import load_ply

    from .ply_faces import binary_faces_uniform, binary_mesh, face_lists
    from .ply_header import read_header

    h = read_header(data)
    if h is not None and h.format in ("binary_little_endian", "binary_big_endian"):
        uniform = binary_faces_uniform(data)
        if uniform is None:  # (a layout the quick check does not follow: walk the faces)
            got = face_lists(data)
            uniform = got is None or not len(got[0]) or bool(np.all(got[0] == got[0][0]))
        if not uniform:
            mesh = binary_mesh(data)
            if mesh is None:
                raise MeshFileError(
                    "a binary PLY whose faces mix vertex counts, in a layout this reader "
                    "does not follow (the vertex element first, of scalar properties): "
                    "trimesh's reader sizes every face as the first and would misread it"
                )
            v, counts, idx, uv, n = mesh
            return v, _ply_polygons(v, counts, idx, notes), uv, n, len(counts)
    try:
        kw = load_ply(io.BytesIO(data))
    except ValueError as e:
        if "unexpected length" not in str(e):
            raise
        raise MeshFileError(
            "the file's binary data do not match its header (PLY is unexpected length): "
            "truncated or malformed"
        ) from None
    v, f = kw.get("vertices"), kw.get("faces")
    uv = getattr(kw.get("visual"), "uv", None)
    if not isinstance(v, np.ndarray) or v.ndim != 2 or f is None:
        return None
    if not isinstance(f, np.ndarray) or f.ndim != 2 or f.shape[1] < 3:
        # ragged faces (lists: a face of fewer than 3 vertices among them), as written
        got = face_lists(data) if len(v) == h.counts().get("vertex", -1) else None
        if got is None:
            return None
        counts, idx = got
        return v, _ply_polygons(np.asarray(v, float), counts, idx, notes), uv, \
            kw.get("vertex_normals"), len(counts)  # fmt: skip
    records = len(f)
    if f.shape[1] > 3:  # polygons of one vertex count (quads, say), not yet triangulated
        m, k = f.shape
        f = _ply_polygons(np.asarray(v, float), np.full(m, k), f.astype(np.int64).ravel(),
                          notes)  # fmt: skip
    else:
        f, records = _mixed_polygon_triangles(data, np.asarray(v, float), f, notes)
    return v, f, uv, kw.get("vertex_normals"), records


def _ply_polygons(v, counts, idx, notes: list) -> np.ndarray:
    """Triangles (t, 3) of a PLY's faces as the file lists them (``counts`` (F,) and
    ``idx`` (sum counts,), over vertices ``v`` (n, 3)), cut by :func:`raytrace.geometry.
    polygons.face_triangles`; a note in ``notes`` for faces of fewer than 3 vertices
    (skipped, as an OBJ's are) and for faces whose edges cross (cut as ear clipping cuts
    them, or left out where their lobes cancel: as NFF polygons are)."""
    from .polygons import face_triangles

    counts = np.asarray(counts, np.int64)
    tris, crossed = face_triangles(v, counts, idx)
    short = np.flatnonzero(counts < 3)
    if len(short):
        k = len(short)
        notes.append((None, f"{k} face{'s' if k > 1 else ''} of fewer than 3 vertices (the "
                            f"first: face {short[0]}, counting from 0): skipped"))  # fmt: skip
    if len(crossed):
        k, j = len(crossed), int(crossed[0])
        notes.append((None, f"{k} polygon face{'s' if k > 1 else ''} whose edges cross (the "
                            f"first: face {j}, counting from 0, of {counts[j]} vertices): cut "
                            "as ear clipping cuts them, or left out where their lobes cancel "
                            "to no area"))  # fmt: skip
    return tris


#: PLY property names of a colour, as whole triples (MeshLab, Blender, Mitsuba: red green
#: blue [alpha]); one of them alone (a radius called "r") is no colour
_PLY_COLOUR = (("red", "green", "blue"), ("r", "g", "b"),
               ("diffuse_red", "diffuse_green", "diffuse_blue"))  # fmt: skip


def _note_ply_colours(data: bytes, notes: list) -> None:
    """A note when a PLY's vertices or faces carry colours, which are not read (as an
    OBJ's ``v x y z r g b`` colours are not, with a note)."""
    from .ply_header import read_header

    h = read_header(data)
    for e in h.elements if h is not None else ():
        have = {p[0] for p in e.properties}
        names = next((" ".join(c) for c in _PLY_COLOUR if have.issuperset(c)), None)
        if e.name in ("vertex", "face") and names and e.count:
            notes.append((None, f"{e.count} {e.name} colours (properties {names}): "
                          "not read, the materials' colours are used"))  # fmt: skip


def _mixed_polygon_triangles(data: bytes, v: np.ndarray, f: np.ndarray, notes: list):
    """``(triangles, the face records they come from)``: ``f``, the triangles trimesh
    made of a PLY's faces (one record each), or, where they came from faces
    of mixed vertex counts (more triangles than faces, which trimesh fans), the faces as
    the file lists them (:func:`raytrace.geometry.ply_faces.face_lists`) cut by
    :func:`raytrace.geometry.polygons.cut_faces`: fans where right, ear clipping where
    not.  trimesh's own where the file's layout is not one that reader follows, or where
    trimesh split vertices (uvs per face corner)."""
    from .ply_header import read_header

    h = read_header(data)
    n = h.counts() if h is not None else {}
    if len(f) == n.get("face", len(f)) or len(v) != n.get("vertex", -1):
        # triangles only, or vertices that are not the file's (fewer triangles than
        # faces: trimesh dropped faces of fewer than 3 vertices, or the file is short)
        return f, len(f)
    from .ply_faces import face_lists

    got = face_lists(data)
    if got is None or len(got[0]) != n["face"]:
        return f, len(f)
    counts, idx = got
    if np.any(idx < 0) or np.any(idx >= len(v)):
        return f, len(f)  # (trimesh's reading of such a file stands, and is checked later)
    return _ply_polygons(v, counts, idx, notes), len(counts)


def _checked_part(trimesh, mesh, ply_data, notes: list):
    """``(vertices, faces, uvs or None, unit normals or None)`` of one trimesh part (or
    the same four arrays from :func:`_ply_arrays`), as the file gives them (checked, not
    merged); None for a part without triangles.  Warnings go to ``notes``."""
    if isinstance(mesh, tuple):
        v, f, uv, n, records = mesh
        return _checked_arrays(v, f, uv, n, ply_data, notes, records)
    if not isinstance(mesh, trimesh.Trimesh):
        return None  # points or lines
    uv = getattr(mesh.visual, "uv", None)
    # the file's own normals (trimesh computes them otherwise)
    n = mesh.vertex_normals if "vertex_normals" in mesh._cache else None
    return _checked_arrays(mesh.vertices, mesh.faces, uv, n, ply_data, notes)


def _checked_arrays(v, f, uv, n, ply_data, notes: list, records=None):
    """See :func:`_checked_part`: ``v`` (n, 3), ``f`` (m, 3), ``uv`` (n, 2) or None and
    ``n`` (n, 3) or None as read; ``ply_data`` the PLY file's bytes (its header's counts
    are checked against what was read: ``records`` face records, default m) or None.  A
    vertex normal that is zero or not finite becomes a NaN row (the vertex is then given
    one made from the faces, see :func:`raytrace.geometry.object_mesh`), with a warning
    in ``notes`` saying how many."""
    v = np.asarray(v, dtype=float)
    if v.ndim != 2 or v.shape[1] != 3:
        raise MeshFileError(f"vertices of {v.shape[-1] if v.ndim == 2 else '?'} coordinates, "
                            "expected 3 (x y z)")  # fmt: skip
    f = np.asarray(f, dtype=np.int64)
    if f.size and (f.ndim != 2 or f.shape[1] != 3):
        raise MeshFileError(f"faces of shape {f.shape}, expected triangles (m, 3)")
    f = f.reshape(-1, 3)
    if ply_data is not None:
        _check_ply_counts(ply_data, len(v), len(f) if records is None else records)
    if len(f) == 0:
        return None
    if f.min() < 0 or f.max() >= len(v):
        j = int(np.argmax((f < 0).any(axis=1) | (f >= len(v)).any(axis=1)))
        raise MeshFileError(
            f"face {j} refers to vertex {f[j].tolist()}, but the file has {len(v)} vertices"
        )
    if not np.all(np.isfinite(v)):
        j = int(np.argmax(~np.isfinite(v).all(axis=1)))
        raise MeshFileError(f"non-finite vertex coordinates: vertex {j} is {v[j].tolist()}")
    # No trimesh process(): its vertex merge was a quarter of the load of a 1.3M-triangle
    # PLY, and nothing needs it (vertex normals merge positions themselves, Embree and the
    # raster engine take duplicate vertices and degenerate faces as they are).
    uv = np.asarray(uv, dtype=float) if uv is not None and len(uv) == len(v) else None
    if uv is not None and not np.all(np.isfinite(uv)):
        j = int(np.argmax(~np.isfinite(uv).all(axis=1)))
        # (sweep 17: they were dropped in silence, and the texture mapped by barycentrics)
        raise MeshFileError(f"non-finite texture coordinates: vertex {j}'s are {uv[j].tolist()}")
    if n is not None:
        n = np.array(n, dtype=float)
        if n.shape != v.shape:
            n = None
        else:
            with np.errstate(all="ignore"):
                length = np.linalg.norm(n, axis=1, keepdims=True)
                n = n / length
            broken = ~np.all(np.isfinite(n), axis=1)
            n[broken] = np.nan  # zero or broken: made from the faces
            if broken.any():
                k = int(broken.sum())
                what = "vertex has a normal that is" if k == 1 else "vertices have normals that are"
                notes.append((None, f"{k} {what} zero or not finite; those vertices take "
                                    "normals made from the faces around them"))  # fmt: skip
    return v, f, uv, n


# ------------------------------------------------------------------------- OBJ
#: Marks each face group of an OBJ for trimesh: an ``o`` statement of this name (+ number).
_GROUP_MARK = b"raytrace_face_group_"


@dataclass
class ObjStatements:
    """What an OBJ says about materials, from a light scan of its text (not its numbers)."""

    #: (line, the text after ``mtllib``) of each ``mtllib`` statement
    mtllibs: list
    #: material names of the face groups in order of first appearance, each with at least
    #: one face line; ``""`` first when faces come before any ``usemtl``
    groups: list
    #: name -> line of its first ``usemtl``
    usemtl_lines: dict
    #: (byte offset of the line, its end, keyword, name) of every ``usemtl``/``mtllib``/``o``
    statements: list = field(default_factory=list, repr=False)


#: a comment after a statement, from the blanks before its "#" to the line's end (a name
#: may hold "#" itself)
_COMMENT = re.compile(rb"[ \t]+#[^\n]*")


def scan_obj(data: bytes) -> ObjStatements:
    """Find the ``usemtl``, ``mtllib`` and ``o`` statements of OBJ text (``bytes.find``,
    not a parse of every line: a million-face file is scanned in tens of milliseconds)."""
    found = []
    for word in (b"usemtl", b"mtllib", b"o"):
        pos = data.find(word)
        while pos >= 0:
            line0 = data.rfind(b"\n", 0, pos) + 1
            after = data[pos + len(word) : pos + len(word) + 1]
            if not data[line0:pos].strip() and after in (b" ", b"\t", b"\r", b"\n", b""):
                end = data.find(b"\n", pos)
                end = len(data) if end < 0 else end
                name = data[pos + len(word) : end]
                name = _COMMENT.sub(b"", name) if b"#" in name else name  # "usemtl a # b"
                name = name.strip().decode("utf-8", "replace")
                found.append((line0, end, word.decode(), name))
            pos = data.find(word if word != b"o" else b"\no", pos + 1)
            if word == b"o" and pos >= 0:
                pos += 1
    found.sort()
    mtllibs, groups, usemtl_lines = [], [], {}
    seen: set = set()  # (a set: groups in a list made 10^4 usemtl groups quadratic)
    line, last = 1, 0
    current, seg = "", 0
    for start, _end, word, name in found:
        line += data.count(b"\n", last, start)
        last = start
        if word == "mtllib":
            mtllibs.append((line, name))
        elif word == "usemtl":
            if current not in seen and _has_faces(data, seg, start):
                groups.append(current)
                seen.add(current)
            usemtl_lines.setdefault(name, line)
            current, seg = name, start
    if current not in seen and _has_faces(data, seg, len(data)):
        groups.append(current)
    if "" in groups:
        groups.remove("")
        groups.insert(0, "")
    return ObjStatements(mtllibs, groups, usemtl_lines, found)


def _has_faces(data: bytes, start: int, end: int) -> bool:
    """Whether a face line (``f`` at the start of a line, as trimesh reads them) lies in
    ``data[start:end]``."""
    if start == 0 and data[:2] in (b"f ", b"f\t"):
        return True
    return data.find(b"\nf ", start, end) >= 0 or data.find(b"\nf\t", start, end) >= 0


def _obj_parts(trimesh, data: bytes, notes: list) -> list:
    """``(group, trimesh.Trimesh)`` of each face group of an OBJ.  trimesh reads the
    geometry; to learn which faces each ``usemtl`` covers, each ``usemtl`` line is
    replaced by an ``o`` statement naming its group and the file's own ``o`` and
    ``mtllib`` lines are commented out, so that trimesh (``split_objects``) returns one
    mesh per group (it keeps only one ``mtllib`` and names groups only when it could read
    their materials, so its own grouping cannot be relied on).  Warnings about the file
    go to ``notes`` (see :attr:`MeshFile.notes`)."""
    scan = scan_obj(data)
    names = list(dict.fromkeys(["", *(n for _, _, w, n in scan.statements if w == "usemtl")]))
    number = {n: k for k, n in enumerate(names)}
    out = [b"o " + _GROUP_MARK + b"0\n"]
    last = 0
    for start, end, word, name in scan.statements:
        out.append(data[last:start])
        if word == "usemtl":
            out.append(b"o " + _GROUP_MARK + str(number[name]).encode())
        else:
            out.append(b"#" + data[start:end])
        last = end
    out.append(data[last:])
    scene = trimesh.load(
        io.BytesIO(_obj_geometry(b"".join(out), notes)),
        file_type="obj",
        force="scene",
        process=False,
        split_objects=True,
        group_material=False,
        skip_materials=True,
    )
    parts = []
    mark = _GROUP_MARK.decode()
    for gname, mesh in scene.geometry.items():
        if not isinstance(mesh, trimesh.Trimesh):
            continue  # points or lines
        if not gname.startswith(mark) or not gname[len(mark) :].isdigit():
            raise MeshFileError(f"cannot tell which material the faces of {gname!r} have")
        parts.append((names[int(gname[len(mark) :])], mesh))
    order = {n: k for k, n in enumerate(scan.groups)}
    parts.sort(key=lambda p: order.get(p[0], len(order)))
    return parts


def _obj_geometry(text: bytes, notes: list) -> bytes:
    """OBJ text (LF lines, the first one :func:`_obj_parts`' own ``o`` statement) as
    trimesh's reader takes it, checked: tabs become spaces, lines lose their leading
    blanks and comments after a statement (all legal OBJ, which trimesh misreads); every
    ``v`` line must hold 3 numbers (4 with w, 6 or 7 with a colour: trimesh takes the
    first line's count for all, and a short one shifted every vertex after it), every
    ``vt`` line 1 to 3 (u [v [w]]: where they differ, each becomes u v, v 0 where it is
    not given, as trimesh keeps the smallest count for all), and the numbers of v, vt and
    vn lines must be numbers (trimesh read "3.1-e2" as 310); faces may not use index 0
    or more than v/vt/vn, relative (negative) indices are made absolute: they count back
    from the vertices read so far (trimesh counts from the end of the file), and faces
    of fewer than 3 vertices are dropped with a note.  MeshFileError names the line (of
    the file: this text has one line more); warnings go to ``notes``."""
    if b"\t" in text:
        text = text.replace(b"\t", b" ")
    if b"\n " in text:
        text = re.sub(rb"(?m)^ +", b"", text)
    if b" #" in text:
        text = _COMMENT.sub(b"", text)

    def line_of(pos: int) -> int:
        return text.count(b"\n", 0, pos)  # (the first line is ours)

    from . import obj_scan as scan

    def shown(line: int) -> str:  # the text's line (0: ours), as the message quotes it
        start = 0
        for _ in range(line):
            start = text.index(b"\n", start) + 1
        end = text.find(b"\n", start)
        return repr(text[start : end if end >= 0 else len(text)][:60].decode("utf-8", "replace"))

    got = scan.check_lines(text)
    if got[scan.BAD_V_LINE] >= 0:
        k = int(got[scan.BAD_V_LINE])
        raise MeshFileError(
            f'line {k}: "v" expects 3 numbers (x y z; 4 with w, 6 or 7 with a colour), got '
            f"{got[scan.BAD_V_COUNT]}: {shown(k)}"
        )
    if got[scan.BAD_NUMBER_LINE] >= 0:
        k = int(got[scan.BAD_NUMBER_LINE])
        word = ("v", "vt", "vn")[got[scan.BAD_NUMBER_WORD]]
        raise MeshFileError(f'line {k}: "{word}" expects numbers, got {shown(k)}')
    if got[scan.BAD_VN_LINE] >= 0:
        k = int(got[scan.BAD_VN_LINE])
        raise MeshFileError(f'line {k}: "vn" expects 3 numbers (x y z), got '
                            f"{got[scan.BAD_VN_COUNT]}: {shown(k)}")  # fmt: skip
    if got[scan.BAD_VT_LINE] >= 0:
        k = int(got[scan.BAD_VT_LINE])
        raise MeshFileError(f'line {k}: "vt" expects 1 to 3 numbers (u [v [w]]), got '
                            f"{got[scan.BAD_VT_COUNT]}: {shown(k)}")  # fmt: skip
    if got[scan.VT_MIN] == 1 or got[scan.VT_MIN] != got[scan.VT_MAX]:
        text = re.sub(rb"\nvt ([^ \n]+)(?: +([^ \n]+))?[^\n]*",
                      lambda m: b"\nvt " + m[1] + b" " + (m[2] or b"0"), text)  # fmt: skip
    if got[scan.COLOURED]:
        notes.append((None, f"{got[scan.COLOURED]} vertices have a colour (v x y z r g b): "
                      "not read, the materials' colours are used"))  # fmt: skip
    _note_elements_not_read(text, notes)
    first_short = (text.split(b"\n", int(got[scan.SHORT_LINE]) + 1)[-1].split(b"\n", 1)[0]
                   if got[scan.SHORT_FACES] else b"")  # fmt: skip
    # (a face line of other words, "f 1,2,3", is an error below, not a short face: sweep
    # 17 saw both said of one line)
    if got[scan.SHORT_FACES] and re.fullmatch(rb"f(?: +-?\d+(?:/-?\d*){0,2})* *", first_short):
        n = int(got[scan.SHORT_FACES])
        notes.append((int(got[scan.SHORT_LINE]),
                      f"{n} face line{'s' if n > 1 else ''} of fewer than 3 vertices (the "
                      "first here): not a surface, skipped"))  # fmt: skip
    # a zero or a fourth part in a face index: literal searches first (a "0" token in a
    # vertex line, as in "v 0 0 0", only costs the exact search that follows)
    zero = any(z in text for z in (b" 0 ", b" 0/", b"/0 ", b"/0/", b" 0\n", b"/0\n"))
    if zero or (b"/" in text and re.search(rb"\nf [^\n]*/[^ \n]*/[^ \n]*/", text)):
        bad = re.search(rb"(?m)^f(?: [^\n]*?)?[ /]0+(?:$|[ /])|^f [^\n]*/[^ \n]*/[^ \n]*/", text)
    else:
        bad = None
    if bad is not None:
        end = text.find(b"\n", bad.start())
        got = text[bad.start() : end if end >= 0 else len(text)][:60].decode("utf-8", "replace")
        raise MeshFileError(
            f'line {line_of(bad.start())}: "f" expects vertex indices v, v/vt, v//vn or '
            f"v/vt/vn counted from 1 (negative: back from the last vertex read), got {got!r}"
        )
    if re.search(rb"\nf [^\n-]*-", text) is not None:
        from .obj_scan import absolute_indices

        got, bad = absolute_indices(text)
        if got is None:  # (the text's first line is ours: the file's line is its index)
            at, what, i, count = bad
            end = text.find(b"\n", at)
            shown = text[at : end if end >= 0 else len(text)][:60].decode("utf-8", "replace")
            line = text.count(b"\n", 0, at)
            raise MeshFileError(f'line {line}: "f" refers to {what} {i}, but only {count} '
                                f"{what} lines precede it: {shown!r}")  # fmt: skip
        text = got
    return _cut_polygon_faces(text, notes)


#: OBJ elements that are not polygons: (statement, what it is); skipped with a note
_OBJ_NOT_READ = (
    (b"l", "line"),
    (b"p", "point"),
    (b"curv", "free-form curve"),
    (b"curv2", "free-form curve on a surface"),
    (b"surf", "free-form surface"),
)


def _note_elements_not_read(text: bytes, notes: list) -> None:
    """A note for each kind of OBJ element in ``text`` (lines follow a newline) that is
    not a polygon face (:data:`_OBJ_NOT_READ`), with its count: an outside user's Bezier
    ``surf`` and its ``l`` / ``p`` elements vanished without a word."""
    for word, what in _OBJ_NOT_READ:
        n = text.count(b"\n" + word + b" ")
        if n:
            hint = (" (a bezier_patches object of a TOML scene renders Bezier patches)"
                    if word == b"surf" else "")  # fmt: skip
            notes.append((None, f'{n} {what} element{"s" if n > 1 else ""} ("{word.decode()}"): '
                          f"not a polygon, skipped{hint}"))  # fmt: skip
    for word, what in _OBJ_STATEMENTS_NOT_READ:
        n = text.count(b"\n" + word + b" ")
        if n:
            notes.append((text.count(b"\n", 0, text.find(b"\n" + word + b" ") + 1),
                          f'"{word.decode()}" ({what}): not read'
                          + (f" ({n} such lines)" if n > 1 else "")))  # fmt: skip


#: OBJ statements of the spec that change what is drawn and are not read (a note each)
_OBJ_STATEMENTS_NOT_READ = (
    (b"call", "another file's statements, included"),
    (b"csh", "a shell command"),
    (b"lod", "a level of detail"),
    (b"shadow_obj", "a shadow object"),
    (b"trace_obj", "a ray-tracing object"),
    (b"usemap", "a texture map"),
    (b"maplib", "texture map files"),
)


#: the start of a face line of four or more vertex references (lines follow a newline)
_POLYGON_LINE = rb"\nf +[^ \n]+ +[^ \n]+ +[^ \n]+ +[^ \n]"


def _cut_polygon_faces(text: bytes, notes: list) -> bytes:
    """:func:`_obj_geometry`'s text (absolute indices) with each face of four or more
    vertices that a fan would cut wrongly (trimesh fans every polygon from its first
    vertex, which covers the notch of a U: :func:`raytrace.geometry.polygons.not_fans`)
    replaced by the triangles ear clipping cuts it into (:func:`raytrace.geometry.
    polygons.triangulate_polygons`), as face lines of the same v/vt/vn references; the
    rest left to trimesh.  Faces referring past the vertices are left to trimesh, which
    reports them.  A face that ear clipping gives no triangles (no area, or winding round
    more than once) is dropped, with a note."""
    if re.search(_POLYGON_LINE, text) is None:
        return text  # triangles only (the search costs far less than importing numba)
    from .obj_scan import polygon_faces
    from .polygons import not_fans, triangulate_polygons

    verts, starts, n, idx = polygon_faces(text)
    if not len(starts) or not len(verts):
        return text  # triangles only, or faces without vertices
    firsts = np.cumsum(n) - n
    bad = (idx < 0) | (idx >= len(verts))
    ok = np.ones(len(n), bool)
    if bad.any():
        ok[np.unique(np.repeat(np.arange(len(n)), n)[bad])] = False
    pts = verts[np.where(bad, 0, idx)]
    with np.errstate(all="ignore"):  # (a 1e400 coordinate: refused later, by its message)
        cut = not_fans(pts, n, firsts)
    cut = cut[ok[cut]]
    if not len(cut):
        return text
    tris, poly, crossed = triangulate_polygons(pts, n[cut], firsts[cut])
    out, last, dropped = [], 0, []
    blocks = {}  # face (its index among all polygon faces) -> its triangles
    if len(poly):
        edges = np.flatnonzero(np.diff(poly)) + 1
        blocks = dict(zip(cut[poly[np.r_[0, edges]]].tolist(), np.split(tris, edges)))
    for j in cut.tolist():  # in file order
        s0 = int(starts[j])
        s1 = text.find(b"\n", s0)
        s1 = len(text) if s1 < 0 else s1
        toks = text[s0 + 2 : s1].split()
        block = blocks.get(j)
        lines = (b"\n".join(b"f " + b" ".join(toks[i - firsts[j]] for i in t)
                             for t in block.tolist()) if block is not None else b"")  # fmt: skip
        if block is None:  # no triangles: a face without area, or wound round and round
            dropped.append((s0, len(toks)))
        out += [text[last:s0], lines]
        last = s1
    out.append(text[last:])
    if dropped:
        (s0, k), m = dropped[0], len(dropped)
        notes.append((text.count(b"\n", 0, s0 + 1),
                      f"{m} polygon face{'s' if m > 1 else ''} without area or winding round "
                      f"more than once (the first here, of {k} vertices): dropped"))  # fmt: skip
    cut_crossed = [j for j in cut[crossed].tolist() if j in blocks]
    if cut_crossed:  # (an OBJ's polygons are simple: where not, say so, as for NFF)
        j, m = cut_crossed[0], len(cut_crossed)
        notes.append((text.count(b"\n", 0, int(starts[j]) + 1),
                      f"{m} polygon face{'s' if m > 1 else ''} whose edges cross (the "
                      f"first here, of {int(n[j])} vertices): cut as ear clipping cuts "
                      "them"))  # fmt: skip
    return b"".join(out)


def _locate_stl_mistake(data: bytes) -> None:
    """After trimesh failed on an ASCII STL, or read no triangles from it: MeshFileError
    naming the first line that breaks the form ``facet normal n n n / outer loop / vertex
    x y z (three) / endloop / endfacet``, or the facet the file ends in (sweep 17:
    numpy's "could not convert", "cannot reshape array of size 4 into shape (3)", "the
    file holds no triangles"); nothing where none is found.  The error path only."""
    lines = data.decode("utf-8", "replace").splitlines()
    want, verts, open_at = "facet", 0, None
    for k, ln in enumerate(lines, start=1):
        w = ln.split()
        if not w or w[0] in ("solid", "endsolid"):
            if w[:1] == ["endsolid"] and want != "facet":
                raise MeshFileError(f"line {k}: the facet of line {open_at} is not complete")
            continue
        shown = ln.strip()[:60]
        if w[0] == "vertex":
            try:
                ok = len(w) == 4 and all(math.isfinite(float(x)) for x in w[1:])
            except ValueError:
                ok = False
            if not ok:
                raise MeshFileError(f'line {k}: "vertex" expects 3 numbers, got {shown!r}')
            verts += 1
            if want != "vertex" or verts > 3:
                raise MeshFileError(f"line {k}: a loop of more than 3 vertices (STL facets "
                                    f"are triangles): {shown!r}")  # fmt: skip
            continue
        if w[0] not in ("facet", "outer", "endloop", "endfacet"):
            raise MeshFileError(f"line {k}: {shown!r}: not an ASCII STL statement")
        if w[0] == "facet" and want == "facet":
            want, open_at = "outer", k
        elif w[0] == "outer" and want == "outer":
            want, verts = "vertex", 0
        elif w[0] == "endloop" and want == "vertex" and verts == 3:
            want = "endfacet"
        elif w[0] == "endfacet" and want == "endfacet":
            want = "facet"
        else:
            wanted = "its vertices" if want == "vertex" else want
            raise MeshFileError(f"line {k}: {shown!r} where the facet of line {open_at} "
                                f"expects {wanted}")  # fmt: skip
    if want != "facet":
        raise MeshFileError(f"the file ends inside the facet of line {open_at}: truncated")


def _locate_obj_non_finite(data: bytes, message: str) -> None:
    """MeshFileError naming the first ``v`` or ``vt`` line of OBJ ``data`` (LF lines) with a
    coordinate that is not finite (``1e400`` reads as inf), for ``message``, which names
    the vertex as trimesh numbered it (from 0, after its reordering: sweep 17 asked for
    the line); nothing where no such line is found.  Line by line: the error path only."""
    word = b"vt" if "texture" in message else b"v"
    for k, ln in enumerate(data.split(b"\n"), start=1):
        parts = ln.split()
        if parts[:1] != [word]:
            continue
        try:
            bad = not all(math.isfinite(float(x)) for x in parts[1:])
        except ValueError:
            continue
        if bad:
            shown = ln.strip()[:60].decode("utf-8", "replace")
            what = "texture coordinates" if word == b"vt" else "vertex coordinates"
            raise MeshFileError(f"line {k}: non-finite {what}: {shown!r}")


def _locate_obj_mistake(data: bytes) -> None:
    """After trimesh failed on OBJ text (LF lines): MeshFileError naming the first line
    whose numbers are not numbers, or whose face refers to a vertex, uv or normal that
    the file does not have; nothing when no such line is found (the caller then reports
    trimesh's own message).  Line by line in Python: only on this error path."""
    text = data.replace(b"\t", b" ")
    total = {b"v": 0, b"vt": 0, b"vn": 0}
    for ln in text.split(b"\n"):
        word = ln.split(maxsplit=1)[0] if ln.strip() else b""
        if word in total:
            total[word] += 1
    seen = {b"v": 0, b"vt": 0, b"vn": 0}
    for k, ln in enumerate(text.split(b"\n"), start=1):
        parts = ln.split()
        if not parts:
            continue
        word, rest = parts[0], parts[1:]
        shown = ln.strip()[:60].decode("utf-8", "replace")
        if word in seen:
            seen[word] += 1
            try:
                [float(x) for x in rest]
            except ValueError:
                raise MeshFileError(
                    f'line {k}: "{word.decode()}" expects numbers, got {shown!r}'
                ) from None
        elif word == b"f":
            for tok in rest:
                for idx, key in zip(tok.split(b"/"), (b"v", b"vt", b"vn")):
                    if not idx:
                        continue
                    try:
                        i = int(idx)
                    except ValueError:
                        raise MeshFileError(
                            f'line {k}: "f" expects integer indices, got {shown!r}'
                        ) from None
                    n = total[key]
                    if not (1 <= i <= n or -seen[key] <= i <= -1):
                        raise MeshFileError(
                            f'line {k}: "f" refers to {key.decode()} {i}, but the file has '
                            f"{n} {key.decode()} lines: {shown!r}"
                        )


def _has_line(data: bytes, start: bytes) -> bool:
    """Whether a line of ``data`` begins with ``start`` (a literal search, not a regex)."""
    return data.startswith(start) or b"\n" + start in data


def world_matrix(graph, node) -> np.ndarray:
    """(4, 4): the transform from the world (``graph.base_frame``) to ``node`` of a trimesh
    scene graph, as ``graph.get`` gives it, multiplied along the path left to right:
    trimesh's own takes numpy's ``multi_dot``, whose search for the best order takes time
    ~n^3 in the path's length (sweep 17: a glTF of 800 nested nodes took 50 s, 3,000
    over 120 s)."""
    t = graph.transforms
    path = t.shortest_path(graph.base_frame, node) if node != graph.base_frame else [node]
    m = np.eye(4)
    for u, v in zip(path, path[1:]):
        edge = t.edge_data.get((u, v))
        if edge is not None:
            if "matrix" in edge:
                m = m @ edge["matrix"]
        else:  # a backward edge (trimesh inverts its matrix too)
            m = m @ np.linalg.inv(t.edge_data[(v, u)].get("matrix", np.eye(4)))
    return m


def _scene_parts(trimesh, scene, group_of) -> list:
    """``(group_of(mesh), trimesh.Trimesh)`` of every instance of a trimesh Scene's meshes
    in the scene's coordinates: node transforms applied (points by the matrix, normals by
    its inverse transpose, the winding reversed by a mirror)."""
    parts = []
    for node in scene.graph.nodes_geometry:
        m, gname = (
            world_matrix(scene.graph, node),
            scene.graph.transforms.node_data[node].get("geometry"),
        )
        mesh = scene.geometry.get(gname)
        if not isinstance(mesh, trimesh.Trimesh):
            continue
        group = group_of(mesh)
        m = np.asarray(m, float)
        if not np.array_equal(m, np.eye(4)):
            normals = mesh.vertex_normals if "vertex_normals" in mesh._cache else None
            with np.errstate(all="ignore"):  # a non-finite vertex: refused, by its message
                v = np.asarray(mesh.vertices, float) @ m[:3, :3].T + m[:3, 3]
            f = np.asarray(mesh.faces)
            if np.linalg.det(m[:3, :3]) < 0:
                f = f[:, ::-1]
            uv = getattr(mesh.visual, "uv", None)
            kwargs = {}
            if normals is not None:
                with np.errstate(all="ignore"):
                    kwargs["vertex_normals"] = normals @ np.linalg.inv(m[:3, :3])
            mesh = trimesh.Trimesh(v, f, process=False, **kwargs)
            if uv is not None and len(uv) == len(v):
                mesh.visual = trimesh.visual.TextureVisuals(uv=uv)
        parts.append((group, mesh))
    return parts


# ------------------------------------------------------------------------- glTF
def gltf_header(path, data: bytes) -> dict:
    """The JSON of a glTF (``.gltf``) or its first chunk (``.glb``); ValueError if malformed."""
    if Path(path).suffix.lower() == ".glb":
        version = int.from_bytes(data[4:8], "little") if len(data) >= 8 else None
        if version is not None and version != 2:
            raise MeshFileError(f"GLB version {version}: raytrace reads glTF 2.0 (version 2)"
                                + (", and this is glTF 1.0's binary form" if version == 1
                                   else ""))  # fmt: skip
        if len(data) < 20 or data[16:20] != b"JSON":
            raise MeshFileError("not a GLB file: its first chunk is not JSON")
        n = int.from_bytes(data[12:16], "little")
        data = data[20 : 20 + n]
    try:
        header = json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as e:
        raise MeshFileError(f"not a glTF file: its JSON does not parse ({_line(e)})") from None
    if not isinstance(header, dict):
        raise MeshFileError("not a glTF file: its JSON is not an object")
    asset = header.get("asset")
    version = asset.get("version") if isinstance(asset, dict) else None
    if isinstance(version, str) and not version.startswith("2."):
        raise MeshFileError(f"asset.version {one_line(version, 20)!r}: raytrace reads glTF 2.0")
    return header


def _gltf_list(header: dict, key: str) -> list:
    v = header.get(key) or []
    if not isinstance(v, list):
        raise MeshFileError(f'not a glTF file: its "{key}" is not a list')
    return v


def _primitives(header: dict):
    """The glTF's mesh primitives (dicts), mesh by mesh."""
    for mesh in _gltf_list(header, "meshes"):
        prims = mesh.get("primitives") if isinstance(mesh, dict) else None
        if not isinstance(prims, list) or not all(isinstance(p, dict) for p in prims):
            raise MeshFileError('not a glTF file: a mesh without a list of "primitives"')
        yield from prims


def gltf_group_names(header: dict) -> list:
    """The face group name of each of the glTF's materials (by index): its ``name``, or
    ``materialK`` without one; a name already taken gets ``#K``."""
    names, seen = [], set()
    for k, m in enumerate(_gltf_list(header, "materials")):
        name = m.get("name") if isinstance(m, dict) else None
        name = name if isinstance(name, str) and name else f"material{k}"
        if name in seen:
            name = f"{name}#{k}"
        seen.add(name)
        names.append(name)
    return names


def gltf_groups(header: dict) -> list:
    """Face groups of a glTF in order of first appearance among its triangle primitives
    (``""``: primitives without a material)."""
    names = gltf_group_names(header)
    out: dict = {}
    for p in _primitives(header):
        if p.get("mode", 4) not in _GLTF_MODES:
            continue
        k = p.get("material")
        out[names[k] if isinstance(k, int) and 0 <= k < len(names) else ""] = None
    return list(out)


#: glTF accessor component types (5120 BYTE ... 5126 FLOAT) -> bytes, and element types
#: -> components
_GLTF_COMPONENT = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
_GLTF_TYPE = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
#: glTF node matrices whose 3x3 part has a smaller |determinant| are singular
_GLTF_SINGULAR = 1e-300


def check_gltf(path, data: bytes, header: dict, notes: list) -> None:
    """MeshFileError naming the glTF key for what its reader would take wrongly or report
    in its own terms: a required extension (raytrace supports none), a buffer without a
    file or with a URI that is not a relative file name or ``data:``, a buffer file that
    is missing or shorter than its ``byteLength``, buffer views and accessors that reach
    past their buffer, unknown component or element types, a node matrix that is not
    16 finite numbers or is singular; notes (see :attr:`MeshFile.notes`) for what is
    skipped (:func:`_gltf_primitive_accessors`)."""
    path = Path(path)
    if path.suffix.lower() == ".glb":
        total = int.from_bytes(data[8:12], "little")
        if total != len(data):
            raise MeshFileError(
                f"GLB header: a length of {total} bytes, but the file has {len(data)}"
            )
        at = _glb_bin_at(data)
        if at is not None and int.from_bytes(data[at : at + 4], "little") > len(data) - at - 8:
            raise MeshFileError(  # (trimesh: "chunk was not expected length!", sweep 17)
                f"GLB BIN chunk: a length of {int.from_bytes(data[at : at + 4], 'little')} "
                f"bytes, but the file holds {len(data) - at - 8} after its chunk header"
            )

    asset = header.get("asset") if isinstance(header.get("asset"), dict) else {}
    least = asset.get("minVersion")
    if (
        isinstance(least, str)
        and re.fullmatch(r"\d+\.\d+", least)
        and (tuple(map(int, least.split("."))) > (2, 0))
    ):  # (sweep 17: 2.1 was read as 2.0 without a word)
        raise MeshFileError(f"asset.minVersion {least}: raytrace reads glTF 2.0")
    req = header.get("extensionsRequired") or []
    if req:
        raise MeshFileError(
            f"extensionsRequired: {', '.join(map(str, req))}: raytrace supports no glTF "
            "extension that a file may require"
        )
    sizes = []
    for k, b in enumerate(_gltf_list(header, "buffers")):
        where = f"buffers[{k}]"
        if not isinstance(b, dict):
            raise MeshFileError(f"{where}: expected an object")
        n = b.get("byteLength")
        if not isinstance(n, int) or isinstance(n, bool) or n < 0:
            raise MeshFileError(f"{where}.byteLength: expected an integer >= 0, got {n!r}")
        uri = b.get("uri")
        if uri is None:
            if path.suffix.lower() != ".glb" or k != 0:
                raise MeshFileError(f"{where}: expected a uri (only a GLB's first buffer has none)")
            have = _glb_bin_length(data)
        elif not isinstance(uri, str) or not uri:
            raise MeshFileError(f"{where}.uri: expected a file name or a data: URI")
        elif uri.startswith("data:"):
            have = len(_gltf_data_uri(uri, f"{where}.uri"))
        elif re.match(r"[A-Za-z][A-Za-z0-9+.-]*://", uri) or uri.startswith("/"):
            raise MeshFileError(
                f"{where}.uri {uri!r}: expected a file name relative to the glTF or a data: URI"
            )
        else:
            f = gltf_uri_file(path, uri)
            if not f.is_file():
                raise MeshFileError(f"{where}.uri {uri!r}: file not found (looked for {f})")
            have = f.stat().st_size
        if have is not None and have < n:
            raise MeshFileError(f"{where}: byteLength {n}, but the data holds {have} bytes")
        sizes.append(n)
    views = []
    for k, v in enumerate(_gltf_list(header, "bufferViews")):
        where = f"bufferViews[{k}]"
        b, off, n = (v.get(x) if isinstance(v, dict) else None
                     for x in ("buffer", "byteOffset", "byteLength"))  # fmt: skip
        off = 0 if off is None else off
        if not (isinstance(b, int) and 0 <= b < len(sizes)):
            raise MeshFileError(f"{where}.buffer: expected a buffer index below {len(sizes)}")
        if not (isinstance(off, int) and isinstance(n, int) and off >= 0 and n >= 0):
            raise MeshFileError(f"{where}: expected integer byteOffset and byteLength >= 0")
        if off + n > sizes[b]:
            raise MeshFileError(
                f"{where}: bytes {off} .. {off + n} reach past buffer {b} ({sizes[b]} bytes)"
            )
        stride = v.get("byteStride")
        if stride is not None and not (_gltf_index(stride, 253) and stride >= 4):
            raise MeshFileError(f"{where}.byteStride: expected 4 ... 252, got {stride!r}")
        views.append((n, stride))
    for k, a in enumerate(_gltf_list(header, "accessors")):
        where = f"accessors[{k}]"
        if not isinstance(a, dict):
            raise MeshFileError(f"{where}: expected an object")
        ct, ty, count = a.get("componentType"), a.get("type"), a.get("count")
        if ct not in _GLTF_COMPONENT:
            raise MeshFileError(
                f"{where}.componentType: expected one of {', '.join(map(str, _GLTF_COMPONENT))}"
                f" (BYTE ... FLOAT), got {ct!r}"
            )
        if ty not in _GLTF_TYPE:
            raise MeshFileError(
                f"{where}.type: expected one of {', '.join(_GLTF_TYPE)}, got {ty!r}"
            )
        if not isinstance(count, int) or count < 1:
            raise MeshFileError(f"{where}.count: expected an integer >= 1, got {count!r}")
        bv = a.get("bufferView")
        if bv is None:
            continue  # all zeros (or sparse): nothing to reach past
        if not (isinstance(bv, int) and 0 <= bv < len(views)):
            raise MeshFileError(f"{where}.bufferView: expected an index below {len(views)}")
        n, stride = views[bv]
        elem = _GLTF_COMPONENT[ct] * _GLTF_TYPE[ty]
        off = a.get("byteOffset", 0)
        step = stride if isinstance(stride, int) and stride > 0 else elem
        if step < elem:
            raise MeshFileError(
                f"{where}: elements of {elem} bytes in bufferView {bv}, whose byteStride is "
                f"{step}: they would overlap"
            )
        if not isinstance(off, int) or off < 0 or off + step * (count - 1) + elem > n:
            raise MeshFileError(
                f"{where}: {count} elements of {elem} bytes from byteOffset {off!r} reach past "
                f"bufferView {bv} ({n} bytes)"
            )
    n_acc, n_mat = len(_gltf_list(header, "accessors")), len(_gltf_list(header, "materials"))
    for i, mesh in enumerate(_gltf_list(header, "meshes")):
        prims = mesh.get("primitives") if isinstance(mesh, dict) else None
        for j, prim in enumerate(prims if isinstance(prims, list) else []):
            where = f"meshes[{i}].primitives[{j}]"
            if not isinstance(prim, dict):
                raise MeshFileError(f"{where}: expected an object")
            attrs = prim.get("attributes")
            pos = attrs.get("POSITION") if isinstance(attrs, dict) else None
            refs = [("attributes.POSITION", pos, n_acc, "accessor")]
            if "indices" in prim:
                refs.append(("indices", prim["indices"], n_acc, "accessor"))
            if "material" in prim:
                refs.append(("material", prim["material"], n_mat, "material"))
            for key, v, n, what in refs:
                if not _gltf_index(v, n):
                    raise MeshFileError(
                        f"{where}.{key}: expected {'an' if what[0] == 'a' else 'a'} {what} "
                        f"index below {n}, got {v!r}"
                    )
            _gltf_primitive_accessors(where, prim, _gltf_list(header, "accessors"), notes)
    nodes = _gltf_list(header, "nodes")
    n_mesh = len(_gltf_list(header, "meshes"))
    for k, node in enumerate(nodes):
        m = node.get("mesh") if isinstance(node, dict) else None
        if m is not None and not _gltf_index(m, n_mesh):
            raise MeshFileError(f"nodes[{k}].mesh: expected a mesh index below {n_mesh}, got {m!r}")
    scenes = _gltf_list(header, "scenes")
    sc = header.get("scene")
    if sc is not None and not _gltf_index(sc, len(scenes)):
        if not scenes:
            raise MeshFileError(f"scene: {one_line(repr(sc), 20)}, but the file has no scenes")
        raise MeshFileError(f"scene: expected a scene index below {len(scenes)}, got {sc!r}")
    if not scenes and _gltf_list(header, "meshes"):
        raise MeshFileError('no "scenes": the file\'s meshes are placed in no scene (a glTF '
                            "without scenes is a library of them); expected scenes and "
                            "their nodes")  # fmt: skip
    for k, scene in enumerate(scenes):
        roots = scene.get("nodes", []) if isinstance(scene, dict) else None
        if not (isinstance(roots, list) and all(_gltf_index(c, len(nodes)) for c in roots)):
            raise MeshFileError(f"scenes[{k}].nodes: expected node indices below {len(nodes)}")
    for k, node in enumerate(nodes):
        kids = node.get("children", []) if isinstance(node, dict) else []
        if not (isinstance(kids, list) and all(isinstance(c, int) and 0 <= c < len(nodes)
                                               for c in kids)):  # fmt: skip
            raise MeshFileError(f"nodes[{k}].children: expected node indices below {len(nodes)}")
    _gltf_acyclic(nodes)
    for k, node in enumerate(nodes):
        if isinstance(node, dict):
            _check_gltf_node(k, node)
            if "skin" in node and "mesh" in node:
                notes.append((None, f"nodes[{k}].skin: not read; the mesh is placed by its "
                                    "node's transform, not by its joints"))  # fmt: skip
    meshes = _gltf_list(header, "meshes")
    for i, mesh in enumerate(meshes):
        prims = mesh.get("primitives") if isinstance(mesh, dict) else None
        weighted = isinstance(mesh, dict) and _gltf_weighted(mesh.get("weights"))
        weighted |= any(isinstance(nd, dict) and nd.get("mesh") == i
                        and _gltf_weighted(nd.get("weights")) for nd in nodes)  # fmt: skip
        if weighted and any(isinstance(p, dict) and p.get("targets")
                            for p in (prims if isinstance(prims, list) else [])):  # fmt: skip
            notes.append((None, f"meshes[{i}]: its morph targets are not applied (their "
                                "weights are not 0): the base geometry is drawn"))  # fmt: skip


def _gltf_weighted(w) -> bool:
    """Whether morph-target weights ``w`` (a mesh's or node's ``weights``) move anything."""
    return isinstance(w, list) and any(_is_real(x) and x != 0 for x in w)


def _check_gltf_node(k: int, node: dict) -> None:
    """MeshFileError naming node k's transform key where glTF 2.0 (section 5.25, "node")
    forbids it: a ``matrix`` of other than 16 finite numbers, not affine (its last row
    other than 0 0 0 1: trimesh dropped a projective row) or singular, or beside
    ``translation``, ``rotation`` or ``scale`` (trimesh applied both); a translation or
    scale of other than 3 finite numbers, a rotation of other than 4 (a unit quaternion:
    one of length 0 is no rotation), a scale that flattens the mesh.  trimesh's own
    messages named no key (sweep 17: "shapes (4,4) and (3,3) not aligned")."""
    m = node.get("matrix")
    trs = [key for key in ("translation", "rotation", "scale") if key in node]
    if m is not None:
        ok = isinstance(m, list) and len(m) == 16 and all(_is_real(x) for x in m)
        if not ok:
            raise MeshFileError(f"nodes[{k}].matrix: expected 16 finite numbers")
        if trs:
            raise MeshFileError(f"nodes[{k}]: a matrix and {', '.join(trs)}: glTF allows "
                                "one way to give a node's transform, not both")  # fmt: skip
        a = np.array(m, float).reshape(4, 4).T  # column-major
        if not abs(np.linalg.det(a[:3, :3])) >= _GLTF_SINGULAR:
            raise MeshFileError(f"nodes[{k}].matrix: singular (it flattens the mesh)")
        if not np.array_equal(a[3], [0.0, 0.0, 0.0, 1.0]):
            raise MeshFileError(f"nodes[{k}].matrix: its last row is {a[3].tolist()}, "
                                "expected 0 0 0 1 (an affine transform)")  # fmt: skip
        return
    for key, n in (("translation", 3), ("rotation", 4), ("scale", 3)):
        v = node.get(key)
        if v is None:
            continue
        if not (isinstance(v, list) and len(v) == n and all(_is_real(x) for x in v)):
            raise MeshFileError(f"nodes[{k}].{key}: expected {n} finite numbers, got "
                                f"{one_line(repr(v), 40)}")  # fmt: skip
    q = node.get("rotation")
    if q is not None and not math.sqrt(sum(x * x for x in q)) > 1e-6:
        raise MeshFileError(f"nodes[{k}].rotation: a quaternion of length 0, expected a "
                            "unit quaternion (x, y, z, w)")  # fmt: skip
    sc = node.get("scale")
    if sc is not None and not abs(sc[0] * sc[1] * sc[2]) >= _GLTF_SINGULAR:
        raise MeshFileError(f"nodes[{k}].scale: {sc} is singular (it flattens the mesh)")


def _gltf_index(v, n: int) -> bool:
    """Whether ``v`` is an index into a glTF array of ``n`` entries."""
    return isinstance(v, int) and not isinstance(v, bool) and 0 <= v < n


def _gltf_data_uri(uri: str, where: str) -> bytes:
    """The bytes of a glTF ``data:`` URI (RFC 2397: base64, or percent-encoded text), or
    a MeshFileError naming ``where``."""
    head, comma, body = uri.partition(",")
    if not comma:
        raise MeshFileError(f"{where}: a data: URI without a comma before its data")
    if head.endswith(";base64"):
        try:
            return base64.b64decode(body, validate=True)
        except binascii.Error as e:
            raise MeshFileError(f"{where}: its data is not base64 ({e})") from None
    return unquote_to_bytes(body)


#: what each primitive attribute's accessor must be (glTF 2.0, 3.7.2.1: type and the
#: component types allowed; COLOR_0 and the others are not read)
_GLTF_ATTRIBUTES = {
    "POSITION": (("VEC3",), (5126,)),
    "NORMAL": (("VEC3",), (5126,)),
    "TEXCOORD_0": (("VEC2",), (5126, 5121, 5123)),
}


#: the component types of a primitive's indices (unsigned byte, short, int)
_GLTF_INDEX = (5121, 5123, 5125)


#: numpy types of glTF component types, and the largest value of the integer ones (the
#: divisor of a normalized accessor, glTF 2.0 3.11 "Animations" / 3.6.2.1)
_GLTF_DTYPE = {5120: "<i1", 5121: "<u1", 5122: "<i2", 5123: "<u2", 5125: "<u4", 5126: "<f4"}
_GLTF_MAX = {5120: 127.0, 5121: 255.0, 5122: 32767.0, 5123: 65535.0}
#: glTF primitive modes raytrace reads (TRIANGLES, TRIANGLE_STRIP), and the names of all
_GLTF_MODES = (4, 5)
_GLTF_MODE_NAMES = ("POINTS", "LINES", "LINE_LOOP", "LINE_STRIP", "TRIANGLES", "TRIANGLE_STRIP",
                    "TRIANGLE_FAN")  # fmt: skip


def _gltf_primitive_accessors(where: str, prim: dict, accessors: list, notes: list) -> None:
    """MeshFileError naming a primitive's attribute or index accessor whose element type
    is not what glTF allows there, or that is sparse (trimesh ignores the substitution: a
    sparse accessor's geometry came out as its base values), or a triangle list whose
    index count is not a multiple of 3 (trimesh reshaped it, or dropped the remainder).
    A primitive of another mode than :data:`_GLTF_MODES` (points, lines, and triangle
    fans, which trimesh drops) is skipped with a note."""
    mode = prim.get("mode", 4)
    if mode not in _GLTF_MODES:
        name = (_GLTF_MODE_NAMES[mode] if isinstance(mode, int) and 0 <= mode < 7
                else "not a glTF mode")  # fmt: skip
        what = "not a surface" if mode in (0, 1, 2, 3) else "not read"
        notes.append((None, f"{where}.mode {one_line(repr(mode), 20)} ({name}): {what}, skipped"))
        return
    attrs = prim.get("attributes") if isinstance(prim.get("attributes"), dict) else {}
    for name, (types, comps) in _GLTF_ATTRIBUTES.items():
        k = attrs.get(name)
        if k is None:
            continue
        if not _gltf_index(k, len(accessors)):
            raise MeshFileError(
                f"{where}.attributes.{name}: expected an accessor index below {len(accessors)}"
            )
        a = accessors[k]
        if a.get("type") not in types or a.get("componentType") not in comps:
            raise MeshFileError(
                f"{where}.attributes.{name}: accessors[{k}] holds {a.get('type')} of component "
                f"type {a.get('componentType')}; expected {' or '.join(types)} of "
                f"{' or '.join(map(str, comps))}"
            )
        if a.get("componentType") != 5126 and a.get("normalized") is not True:
            raise MeshFileError(
                f"{where}.attributes.{name}: accessors[{k}] holds integers without "
                '"normalized": true; glTF 2.0 allows unsigned byte or short texture '
                "coordinates only normalized (to [0, 1])"
            )
    pos = attrs.get("POSITION")
    n_pos = accessors[pos].get("count") if _gltf_index(pos, len(accessors)) else None
    for name, k in attrs.items():
        if not _gltf_index(k, len(accessors)):
            continue
        n = accessors[k].get("count")
        if n_pos is not None and n != n_pos:  # (glTF 2.0 3.7.2.1: all the same count)
            raise MeshFileError(f"{where}.attributes.{name}: accessors[{k}] holds {n} "
                                f"elements, POSITION {n_pos}; expected the same count")  # fmt: skip
    k = prim.get("indices")
    if k is None:
        k = attrs.get("POSITION")
    elif (a := accessors[k]).get("type") != "SCALAR" or a.get("componentType") not in _GLTF_INDEX:
        raise MeshFileError(
            f"{where}.indices: accessors[{k}] holds {a.get('type')} of component type "
            f"{a.get('componentType')}; expected SCALAR of 5121, 5123 or 5125"
        )
    n = accessors[k].get("count") if isinstance(k, int) else None
    what = "indices" if "indices" in prim else "vertices (no indices)"
    if mode == 4 and isinstance(n, int) and n % 3:
        raise MeshFileError(
            f"{where}: a triangle list (mode 4) of {n} {what}; expected a multiple of 3"
        )


def _gltf_acyclic(nodes: list) -> None:
    """MeshFileError naming a node that is its own descendant (glTF's nodes form trees)."""
    state = [0] * len(nodes)  # 0 unseen, 1 on the path, 2 done
    for root in range(len(nodes)):
        if state[root]:
            continue
        stack = [
            (root, iter(nodes[root].get("children", []) if isinstance(nodes[root], dict) else []))
        ]
        state[root] = 1
        while stack:
            k, it = stack[-1]
            c = next(it, None)
            if c is None:
                state[k] = 2
                stack.pop()
            elif state[c] == 1:
                raise MeshFileError(f"nodes[{c}]: its own descendant (a cycle of children)")
            elif state[c] == 0:
                state[c] = 1
                kids = nodes[c].get("children", []) if isinstance(nodes[c], dict) else []
                stack.append((c, iter(kids)))


def _is_real(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and np.isfinite(x)


def gltf_uri_file(path: Path, uri: str) -> Path:
    """The file a glTF at ``path`` means by a relative ``uri``: URIs are percent-encoded
    (glTF 2.0, section 2.8 "URIs", after RFC 3986), so ``my%20mesh.bin`` is the file
    ``my mesh.bin``; the name as written where only that exists (some exporters write
    names unencoded)."""
    decoded = path.parent / unquote(uri)
    return decoded if decoded.is_file() or not (path.parent / uri).is_file() else path.parent / uri


def _gltf_resolver(trimesh, path: Path):
    """A trimesh resolver for the glTF at ``path`` that opens its buffers and images by
    :func:`gltf_uri_file` (trimesh's own opens the name as written, so a percent-encoded
    name was not found), also in a folder above the file's (``../buffers/a.bin``, a
    relative URI as glTF allows: trimesh refused it, in its own words, sweep 17)."""

    class _Resolver(trimesh.resolvers.FilePathResolver):
        def get(self, name: str):
            return super().get(os.path.relpath(gltf_uri_file(path, name), path.parent))

    return _Resolver(str(path), allow_anywhere=True)


def _glb_bin_length(data: bytes) -> int:
    """Length of a GLB's BIN chunk (the one after its JSON chunk; 0 without one).  The
    spec pads the JSON chunk to 4 bytes; older writers (trimesh's among them) did not,
    and readers, trimesh's too, take the BIN chunk right after it: so do we."""
    at = _glb_bin_at(data)
    if at is None:
        return 0
    return min(int.from_bytes(data[at : at + 4], "little"), len(data) - at - 8)


def _glb_bin_at(data: bytes) -> int | None:
    """Where a GLB's BIN chunk (its 8-byte chunk header) starts, or None without one (see
    :func:`_glb_bin_length` for why two places are looked at)."""
    n = int.from_bytes(data[12:16], "little")
    for at in dict.fromkeys((20 + n + (-n % 4), 20 + n)):
        if len(data) >= at + 8 and data[at + 4 : at + 8] == b"BIN\0":
            return at
    return None


def _gltf_buffers(path: Path, data: bytes, header: dict) -> list:
    """The bytes of each of a (checked) glTF's buffers: a GLB's BIN chunk, a ``data:``
    URI's data, or the file a relative URI names."""
    out = []
    for k, b in enumerate(_gltf_list(header, "buffers")):
        uri = b.get("uri")
        if uri is None:  # (check_gltf: only a GLB's first buffer)
            at = _glb_bin_at(data)
            out.append(b"" if at is None else data[at + 8 : at + 8 + _glb_bin_length(data)])
        elif uri.startswith("data:"):
            out.append(_gltf_data_uri(uri, f"buffers[{k}].uri"))
        else:
            out.append(gltf_uri_file(path, uri).read_bytes())
    return out


def _gltf_accessor(header: dict, buffers: list, k: int) -> np.ndarray:
    """Accessor ``k`` of a checked glTF as a (count, components) array: float64 for a
    float or normalized one (normalized integers divided to [0, 1] or [-1, 1]), else its
    integers; zeros where it has no ``bufferView``, with its ``sparse`` values put in."""
    a = _gltf_list(header, "accessors")[k]
    ct, width, count = a["componentType"], _GLTF_TYPE[a["type"]], a["count"]
    dtype = np.dtype(_GLTF_DTYPE[ct])

    def view(bv: int, offset: int, n: int, dt, w: int, stride=None) -> np.ndarray:
        views = _gltf_list(header, "bufferViews")
        if not _gltf_index(bv, len(views)) or not _gltf_index(offset, 1 << 62):
            raise MeshFileError(f"accessors[{k}]: expected a bufferView below {len(views)} "
                                f"and a byteOffset >= 0, got {bv!r} and {offset!r}")  # fmt: skip
        v = views[bv]
        buf = buffers[v["buffer"]]
        at = v.get("byteOffset", 0) + offset
        step = stride or dt.itemsize * w
        if step < dt.itemsize * w:
            raise MeshFileError(f"bufferViews[{bv}].byteStride {step}: less than accessors[{k}]'s "
                                f"elements of {dt.itemsize * w} bytes")  # fmt: skip
        end = offset + step * (n - 1) + dt.itemsize * w
        if end > v["byteLength"] or at + end - offset > len(buf):
            raise MeshFileError(f"accessors[{k}]: its data reach past bufferView {bv}")
        return np.ndarray((n, w), dt, buffer=buf, offset=at, strides=(step, dt.itemsize)).copy()

    if a.get("bufferView") is None:
        size, data = count * width * dtype.itemsize, sum(len(b) for b in buffers)
        if size > max(1 << 26, 16 * data):  # (a 264-byte file asked for 3.9 GB: sweep 15)
            raise MeshFileError(
                f"accessors[{k}]: {count} elements of zeros (no bufferView), {size / 2**20:.0f} "
                f"MiB, against {data} bytes of data in the file; expected at most 64 MiB or "
                "16 times its data"
            )
        vals = np.zeros((count, width), dtype)
    else:
        stride = _gltf_list(header, "bufferViews")[a["bufferView"]].get("byteStride")
        vals = view(a["bufferView"], a.get("byteOffset", 0), count, dtype, width, stride)
    sp = a.get("sparse")
    if sp is not None:
        try:
            n, ix, vx = sp["count"], sp["indices"], sp["values"]
            if ix["componentType"] not in _GLTF_INDEX or not _gltf_index(n, count + 1) or n < 1:
                raise MeshFileError(f"accessors[{k}].sparse: expected a count of 1 ... {count} "
                                    "and indices of unsigned byte, short or int")  # fmt: skip
            idx = view(ix["bufferView"], ix.get("byteOffset", 0), n,
                       np.dtype(_GLTF_DTYPE[ix["componentType"]]), 1)[:, 0]  # fmt: skip
            new = view(vx["bufferView"], vx.get("byteOffset", 0), n, dtype, width)
        except (KeyError, TypeError, IndexError) as e:
            raise MeshFileError(f"accessors[{k}].sparse: malformed ({_line(e)})") from None
        if len(idx) and int(idx.max()) >= count:
            raise MeshFileError(f"accessors[{k}].sparse.indices: an index past count {count}")
        vals[idx.astype(np.int64)] = new
    if ct in _GLTF_MAX and a.get("normalized") is True:
        return np.maximum(vals / _GLTF_MAX[ct], -1.0)
    return vals.astype(np.float64) if ct == 5126 else vals


def _gltf_for_trimesh(path: Path, data: bytes, header: dict) -> bytes | None:
    """The glTF's bytes rewritten for trimesh where trimesh would misread it, else None.

    trimesh reads an accessor's bytes as they are: it ignores ``normalized`` (texture
    coordinates of 0 ... 65535 instead of [0, 1]) and ``sparse`` (the base values only),
    fails on an accessor without ``bufferView`` (all zeros, glTF 2.0 3.6.2.3) and on a
    ``data:`` buffer that is not base64.  Every such accessor that a mesh primitive uses
    is decoded here (:func:`_gltf_accessor`) and given, as float32 (or uint32 indices), in
    a new base64 buffer; such buffers are re-encoded.  A GLB keeps its BIN chunk."""
    accessors = _gltf_list(header, "accessors")
    used = set()
    for p in _primitives(header):
        attrs = p.get("attributes") if isinstance(p.get("attributes"), dict) else {}
        used.update(k for name, k in attrs.items() if name in _GLTF_ATTRIBUTES)
        if p.get("indices") is not None:
            used.add(p["indices"])
    redo = sorted(k for k in used if isinstance(k, int) and 0 <= k < len(accessors)
                  and (accessors[k].get("bufferView") is None or "sparse" in accessors[k]
                       or (accessors[k].get("normalized") is True
                           and accessors[k].get("componentType") != 5126)))  # fmt: skip
    plain_uris = [k for k, b in enumerate(_gltf_list(header, "buffers"))
                  if str(b.get("uri", "")).startswith("data:")
                  and not str(b["uri"]).partition(",")[0].endswith(";base64")]  # fmt: skip
    if not redo and not plain_uris:
        return None
    buffers = _gltf_buffers(path, data, header)
    new = json.loads(json.dumps(header))  # (a copy)
    new.setdefault("buffers", [])
    for k in plain_uris:
        raw = base64.b64encode(buffers[k]).decode("ascii")
        new["buffers"][k]["uri"] = "data:application/octet-stream;base64," + raw
    blob = bytearray()
    views = new.setdefault("bufferViews", [])
    for k in redo:
        vals = _gltf_accessor(header, buffers, k)
        is_index = accessors[k].get("type") == "SCALAR"
        arr = np.ascontiguousarray(vals, "<u4" if is_index else "<f4")
        blob += b"\0" * (-len(blob) % 4)
        views.append({"buffer": len(new["buffers"]), "byteOffset": len(blob),
                      "byteLength": arr.nbytes})  # fmt: skip
        blob += arr.tobytes()
        a = new["accessors"][k]
        for key in ("sparse", "normalized", "byteOffset"):
            a.pop(key, None)
        a["bufferView"], a["componentType"] = len(views) - 1, 5125 if is_index else 5126
    if redo:
        raw = base64.b64encode(bytes(blob)).decode("ascii")
        new["buffers"].append({"byteLength": len(blob),
                               "uri": "data:application/octet-stream;base64," + raw})  # fmt: skip
    text = json.dumps(new).encode()
    if path.suffix.lower() != ".glb":
        return text
    text += b" " * (-len(text) % 4)
    at = _glb_bin_at(data)
    rest = b"" if at is None else data[at:]
    chunk = len(text).to_bytes(4, "little") + b"JSON" + text
    body = chunk + rest
    return b"glTF" + (2).to_bytes(4, "little") + (12 + len(body)).to_bytes(4, "little") + body


def _note_gltf_not_read(header: dict, notes: list) -> None:
    """Notes for what a glTF holds that its mesh reading does not use: vertex colours
    (``COLOR_0``, which multiply the base colour), cameras and ``KHR_lights_punctual``
    lights (a mesh file is a quick look or a scene object: the scene gives the camera
    and the lights)."""
    attrs = [p.get("attributes") for p in _primitives(header)]
    coloured = sum(1 for a in attrs if isinstance(a, dict) and "COLOR_0" in a)
    if coloured:
        notes.append((None, f"{coloured} primitive{'s' if coloured > 1 else ''} with vertex "
                      "colours (COLOR_0): not read, the materials' colours are used"))  # fmt: skip
    cams = len(_gltf_list(header, "cameras"))
    ext = header.get("extensions") if isinstance(header.get("extensions"), dict) else {}
    lights = ext.get("KHR_lights_punctual")
    lights = lights.get("lights") if isinstance(lights, dict) else None
    n_lights = len(lights) if isinstance(lights, list) else 0
    if cams or n_lights:
        pairs = ((cams, "camera"), (n_lights, "KHR_lights_punctual light"))
        what = " and ".join(f"{n} {w}{'s' if n > 1 else ''}" for n, w in pairs if n)
        notes.append((None, f"its {what}: not read (the scene, or the quick look, gives the "
                      "camera and the lights)"))  # fmt: skip


def _gltf_parts(trimesh, path: Path, data: bytes, notes: list) -> list:
    """``(group, trimesh.Trimesh)`` of every instance of a glTF's meshes, in the glTF's
    scene coordinates (node transforms applied: points by the matrix, normals by its
    inverse transpose, the winding reversed by a mirror)."""
    header = gltf_header(path, data)
    check_gltf(path, data, header, notes)
    if not any(isinstance(p.get("attributes"), dict) and "POSITION" in p["attributes"]
               and p.get("mode", 4) in _GLTF_MODES for p in _primitives(header)):  # fmt: skip
        raise MeshFileError("the file holds no triangles (no mesh primitive of triangles)")
    _note_gltf_not_read(header, notes)
    fixed = _gltf_for_trimesh(path, data, header)
    where = str(path) if fixed is None else io.BytesIO(fixed)
    scene = trimesh.load(where, file_type=path.suffix.lower()[1:], force="scene",
                         process=False, resolver=_gltf_resolver(trimesh, path))  # fmt: skip
    # trimesh gives every primitive of material k the same material object; match them to
    # the indices in order of first appearance
    names = gltf_group_names(header)
    order = []
    for p in _primitives(header):
        k = p.get("material")
        if p.get("mode", 4) in _GLTF_MODES and isinstance(k, int) and 0 <= k < len(names):
            if k not in order:
                order.append(k)
    objects = []
    for mesh in scene.geometry.values():
        mat = getattr(getattr(mesh, "visual", None), "material", None)
        if mat is not None and not any(mat is o for o in objects):
            objects.append(mat)
    if len(objects) != len(order):
        raise MeshFileError(
            f"cannot tell which of its {len(names)} materials each primitive has (trimesh "
            f"read {len(objects)} of the {len(order)} its triangles use)"
        )

    def group_of(mesh) -> str:
        mat = getattr(getattr(mesh, "visual", None), "material", None)
        k = next((j for j, o in enumerate(objects) if o is mat), None)
        return names[order[k]] if k is not None else ""

    parts = _scene_parts(trimesh, scene, group_of)
    rank = {g: k for k, g in enumerate(gltf_groups(header))}
    parts.sort(key=lambda p: rank.get(p[0], len(rank)))
    return parts


def _no_triangles_why(suffix: str, data: bytes) -> str:
    """What a PLY's or OFF's header says of a file without triangles, as a message's end."""
    from .ply_header import read_header

    if suffix == ".ply" and (header := read_header(data)) is not None:
        counts = header.counts()
        if counts.get("tristrips"):
            return (f" (its {counts['tristrips']} triangle strips, element tristrips, are not "
                    "read)")  # fmt: skip
        return f" (its header declares {counts.get('face', 0)} faces)"
    if suffix == ".off":
        words = [w for ln in data.splitlines() for w in ln.split(b"#", 1)[0].split()]
        if len(words) >= 3 and words[0].upper().endswith(b"OFF") and words[2].isdigit():
            return f" (its header declares {int(words[2])} faces)"
    return ""


def _line(e: BaseException) -> str:
    text = " ".join(str(e).split()) or type(e).__name__
    return text if len(text) <= 300 else text[:297] + "..."


def _is_utf8(data: bytes) -> bool:
    try:
        data.decode("utf-8")
    except UnicodeDecodeError:
        return False
    return True


def _is_text(data: bytes, utf8: bool = True) -> bool:
    """Whether ``data`` is text: no NUL byte, and UTF-8 (``utf8``) or any 8-bit text."""
    return b"\0" not in data and (not utf8 or _is_utf8(data))


def _stl_binary(data: bytes) -> bool:
    """Whether ``data`` has a binary STL's size: 84 + 50 n bytes for the n its header says."""
    return len(data) >= 84 and len(data) == 84 + 50 * int.from_bytes(data[80:84], "little")


def _check_format(suffix: str, data: bytes) -> None:
    """ValueError when ``data`` cannot be a file of the format named by ``suffix``.  OBJ,
    OFF and ASCII STL files may be 8-bit text other than UTF-8 (an old exporter's
    Latin-1 material names): :func:`read_mesh_bytes` reads them as Latin-1; glTF's JSON
    is UTF-8 by its specification."""
    if suffix in (".obj", ".off", ".gltf") and not _is_text(data, utf8=suffix == ".gltf"):
        name = suffix[1:].upper()
        article = "an" if name[0] in "AEIOU" else "a"
        if name == "GLTF":
            raise MeshFileError("not a glTF file: it holds binary data, and glTF is UTF-8 JSON")
        raise MeshFileError(f"not {article} {name} file: it holds binary data (NUL bytes)")
    if suffix == ".stl":
        n = int.from_bytes(data[80:84], "little") if len(data) >= 84 else None
        ascii_ = data.lstrip()[:5].lower() == b"solid" and _is_text(data, utf8=False)
        if not (_stl_binary(data) or ascii_):
            said = f"; its header says {n} triangles" if n is not None else ""
            raise MeshFileError(
                'not an STL file: neither ASCII (text starting with "solid") nor binary '
                f"(84 + 50 n bytes for n triangles; it has {len(data)} bytes{said})"
            )
    if suffix == ".ply" and not (data.startswith(b"ply\n") or data.startswith(b"ply\r\n")):
        raise MeshFileError('not a PLY file: it does not start with the line "ply"')
    if suffix == ".glb" and not data.startswith(b"glTF"):
        raise MeshFileError('not a GLB file: it does not start with "glTF"')


def _check_off_counts(data: bytes) -> None:
    """MeshFileError when an OFF file holds fewer vertex and face lines than its header
    declares (a truncated file: trimesh reads what there is without a word)."""
    lines = [ln.split(b"#", 1)[0].split() for ln in data.splitlines()]
    lines = [w for w in lines if w]
    if not lines or not lines[0][0].upper().endswith(b"OFF"):
        return  # (trimesh's reader says what is wrong)
    head = lines[0][1:] if len(lines[0]) > 1 else (lines[1] if len(lines) > 1 else [])
    body = len(lines) - (1 if len(lines[0]) > 1 else 2)
    try:
        nv, nf = int(head[0]), int(head[1])
    except (IndexError, ValueError):
        raise MeshFileError("not an OFF file: no vertex and face counts after OFF") from None
    if body < nv + nf:
        raise MeshFileError(
            f"truncated OFF: its header declares {nv} vertices and {nf} faces, the file has "
            f"{body} lines of them"
        )


#: PLY's scalar types (as written in the spec and by its common writers)
_PLY_TYPES = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double", "int8",
              "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"}  # fmt: skip
_PLY_FORMATS = ("ascii", "binary_little_endian", "binary_big_endian")


def _check_ply_header(data: bytes) -> None:
    """MeshFileError naming what a PLY header lacks or holds that trimesh would report in
    its own terms (sweep 17: "'x'", "'float128'", "list index out of range", "PLY is
    unexpected length"): an ``end_header`` line, a format of the three PLY has, property
    types PLY has, x, y and z on the vertex element."""
    from .ply_header import read_header

    h = read_header(data)
    if h is None:
        raise MeshFileError('not a PLY file: its header has no "end_header" line')
    if h.format not in _PLY_FORMATS:
        raise MeshFileError(f"format {h.format!r}: expected one of {', '.join(_PLY_FORMATS)}")
    for e in h.elements:
        for name, count_t, item_t in e.properties:
            bad = [t for t in (count_t, item_t) if t is not None and t not in _PLY_TYPES]
            if bad and bad[0] == "?":
                form = '"property TYPE NAME" or "property list TYPE TYPE NAME"'
                raise MeshFileError(f"element {e.name}: property {name!r}: expected {form}")
            if bad:
                kinds = ", ".join(sorted(_PLY_TYPES))
                raise MeshFileError(f"element {e.name}: property {name!r} of type {bad[0]!r}; "
                                    f"expected one of PLY's: {kinds}")  # fmt: skip
    vertex = next((e for e in h.elements if e.name == "vertex"), None)
    have = {p[0] for p in vertex.properties} if vertex is not None else set()
    if vertex is not None and vertex.count and not {"x", "y", "z"} <= have:
        missing = ", ".join(k for k in "xyz" if k not in have)
        raise MeshFileError(f"element vertex: no property {missing} (a vertex's position)")


def _check_ply_counts(data: bytes, n_vertices: int, n_faces: int) -> None:
    """ValueError when the PLY header declares other vertex/face counts than were read
    (``n_faces``: face records, or the triangles made of them where trimesh cut them)."""
    from .ply_faces import UV_NAMES
    from .ply_header import read_header

    h = read_header(data)
    if h is None:
        raise MeshFileError('not a PLY file: its header has no "end_header" line')
    declared = h.counts()
    face_uv = any(p[1] is not None and p[0] in ("texcoord", "texcoords", "uv")
                  for e in h.elements if e.name == "face" for p in e.properties)  # fmt: skip
    vertex_props = {p[0] for e in h.elements if e.name == "vertex" for p in e.properties}
    vertex_uv = any(a in vertex_props and b in vertex_props for a, b in UV_NAMES)
    want_v, want_f = declared.get("vertex", n_vertices), declared.get("face", 0)
    # polygons are split into triangles, so there may be more faces than declared; uvs per
    # face corner (MeshLab's "property list uchar float texcoord") split vertices where
    # their corners' uvs differ (trimesh), so there may be more vertices than declared;
    # with uvs per vertex trimesh drops the vertices no face uses (sweep 17: a valid file
    # was called truncated), so there may be fewer (the face records are then all there)
    if face_uv:
        short_v = n_vertices < want_v
    elif vertex_uv:
        short_v = n_vertices > want_v or (n_vertices < want_v and n_faces < want_f)
    else:
        short_v = n_vertices != want_v
    if short_v or n_faces < want_f:
        raise MeshFileError(
            f"truncated or malformed PLY: its header declares {want_v} vertices and "
            f"{want_f} faces, the file holds {n_vertices} vertices and {n_faces} triangles"
        )
