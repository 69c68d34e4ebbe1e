"""Scene geometry as flat world-space arrays, the input of the acceleration structure and
the shading kernels.

Objects become either an exact sphere or a triangle mesh.  Curved surfaces are
tessellated at a tolerance by :mod:`raytrace.geometry.curved` (see ``docs/surfaces.md``)
and keep their analytic normals.  Other meshes get averaged vertex normals, as in Gouraud
shading: a vertex normal is the normalised sum of the unit normals of the faces around it
(vertices at the same position are merged for this sum, so uv seams do not crease the
shading), computed in object space and carried to world space by the inverse transpose
of the object's transform.  A transform with negative determinant
(a mirror) reverses the triangle winding, so the geometric normal
``cross(p1 - p0, p2 - p0)`` keeps pointing to the outside, as in pbrt.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import transform as tf
from ..errors import SceneError
from . import cones, curved, normals, shapes
from .limits import COORD_LIMIT, all_within
from .normals import face_normals_at_vertices, vertex_normals

KIND_MESH, KIND_SPHERE, KIND_CONE = 0, 1, 2
_IDENTITY = np.eye(4)
UV_VERTEX, UV_BARYCENTRIC, UV_SPHERE = 0, 1, 2

#: Object types that tessellate to meshes: ``type -> fn(obj) -> (V, F, UV|None, N|None)``,
#: in object space.  Curved surfaces go to :func:`raytrace.geometry.curved.tessellate`.
TESSELLATORS = {
    "sphere": lambda o: _sphere_mesh(o),
    "spheres": lambda o: _sphere_mesh(o),
    "rectangle": lambda o: (*shapes.rectangle(), None),
    "box": lambda o: (*shapes.box(), None),
    "disk": lambda o: (*shapes.disk(o.params["segments"]), None),
    "cylinder": lambda o: (*shapes.cylinder(o.params["segments"]), None),
}


def _sphere_mesh(obj):
    """A ``sphere`` or ``spheres`` object as UV spheres (object space), for flat or Gouraud
    shading (``segments`` around, half as many pole to pole); a Phong-shaded sphere is
    exact instead.  The vertex normals are the exact sphere's."""
    n_lon = obj.params["segments"]
    v1, f1, n1 = shapes.uv_sphere((0.0, 0.0, 0.0), 1.0, n_lon, max(2, n_lon // 2))
    if obj.type == "sphere":
        c, r = np.array([obj.params["center"]], float), np.array([obj.params["radius"]], float)
    else:
        c = np.asarray(obj.params["centers"], float).reshape(-1, 3)
        r = np.asarray(obj.params["radii"], float).reshape(-1)
    v = (c[:, None, :] + r[:, None, None] * v1).reshape(-1, 3)
    n = np.broadcast_to(np.sign(r)[:, None, None] * n1, (len(r), *n1.shape)).reshape(-1, 3)
    f = (f1[None] + (np.arange(len(r)) * len(v1))[:, None, None]).reshape(-1, 3)
    return v, f, None, n


@dataclass
class MeshData:
    """One object's triangles in world space."""

    vertices: np.ndarray  #: (n, 3) float64, world units
    faces: np.ndarray  #: (m, 3) int64, indices into vertices
    normals: np.ndarray  #: (n, 3) float64 unit vertex normals (world)
    uvs: np.ndarray | None  #: (n, 2) float64 or None (then uv = barycentrics)


@dataclass
class SceneGeometry:
    """Everything the kernels need about shapes, as flat arrays.

    Object ``i`` is Embree geometry ``i``; its primitive ``prim`` (Embree's primID) is row
    ``face0[i] + prim`` of ``faces`` (a mesh) or of ``spheres`` (a sphere object: one
    ``sphere`` or a ``spheres`` set; a ``cones`` object, whose cones Embree intersects
    exactly as cone curves).  :meth:`mesh` gives any non-sphere object's triangles (for a
    cones object its tessellation, made when first asked for: the raster preview and the
    Mitsuba converters use it, the tracer does not).
    """

    kind: np.ndarray  #: (n_obj,) int32: KIND_MESH | KIND_SPHERE
    face0: np.ndarray  #: (n_obj,) int64: first row in ``faces`` (meshes) or ``spheres``
    nprims: np.ndarray  #: (n_obj,) int64: the object's triangles or spheres
    uvmode: np.ndarray  #: (n_obj,) int32: UV_*
    vertices: np.ndarray  #: (nv, 3) float64 world
    normals: np.ndarray  #: (nv, 3) float64 vertex normals
    uvs: np.ndarray  #: (nv, 2) float64 (zeros where an object has none)
    faces: np.ndarray  #: (nf, 3) int64 global vertex indices
    face_normals: np.ndarray  #: (nf, 3) float64 unit geometric normals
    #: (n_rows, 13) float64 analytic primitives.  Spheres: centre xyz, signed radius
    #: (negative: the inside is the visible side, normals point inward), object-from-world
    #: rotation 3x3 (for uv).  Cones: base xyz, apex xyz, |base radius|, |apex radius|,
    #: side (+1 outside visible, -1 inside), 0 x 4.
    spheres: np.ndarray
    meshes: dict = field(default_factory=dict)  #: object index -> MeshData
    #: object index -> the scene Object of a cones object whose triangles :meth:`mesh`
    #: makes on demand
    lazy: dict = field(default_factory=dict)

    def mesh(self, i: int) -> MeshData:
        """Object ``i``'s triangles in world space (not for spheres)."""
        if i not in self.meshes and i in self.lazy:
            self.meshes[i] = object_mesh(self.lazy.pop(i))
        return self.meshes[i]

    @property
    def n_triangles(self) -> int:
        return len(self.faces)

    def bounds(self) -> tuple[np.ndarray, np.ndarray] | None:
        """(lo, hi), each (3,) world units: the box around every object (a sphere's
        centre +- radius, a cone's two end points +- its larger radius, a mesh's
        vertices), or None when there is nothing.  Reduced part by part: no copy of the
        primitives is made."""
        los, his = [], []
        if len(self.vertices):
            los.append(self.vertices.min(axis=0))
            his.append(self.vertices.max(axis=0))
        for i in np.flatnonzero(self.kind != KIND_MESH):
            rows = self.spheres[self.face0[i] : self.face0[i] + self.nprims[i]]
            if not len(rows):
                continue
            if self.kind[i] == KIND_SPHERE:
                ends, r = [rows[:, :3]], np.abs(rows[:, 3:4])
            else:
                ends, r = [rows[:, 0:3], rows[:, 3:6]], np.abs(rows[:, 6:8]).max(1, keepdims=True)
            for e in ends:
                los.append((e - r).min(axis=0))
                his.append((e + r).max(axis=0))
        if not los:
            return None
        return np.min(los, axis=0), np.max(his, axis=0)

    def extent(self) -> float:
        """The diagonal of :meth:`bounds` in world units (0 when there is nothing; inf
        when the box overflows float64)."""
        b = self.bounds()
        if b is None:
            return 0.0
        d = np.abs(b[1] - b[0])
        big = float(d.max())
        if not 0.0 < big < np.inf:
            return big
        return big * float(np.linalg.norm(d / big))  # scaled: no underflow, no overflow


def is_closed(faces: np.ndarray) -> bool:
    """Whether the (m, 3) triangles form a closed, consistently oriented 2-manifold: every
    directed edge has exactly one opposite partner (then, seen from outside, a back face is
    never the first hit).  Directed edges as int64 codes ``a n + b``, sorted once: no
    duplicate, and each one's reverse found by binary search (a Python set of edge tuples
    took 3.8 s on 327k triangles)."""
    f = np.asarray(faces, np.int64).reshape(-1, 3)
    if len(f) == 0:
        return True
    src = np.concatenate([f[:, 0], f[:, 1], f[:, 2]])
    dst = np.concatenate([f[:, 1], f[:, 2], f[:, 0]])
    n = int(f.max()) + 1
    code = np.sort(src * n + dst)
    if np.any(code[1:] == code[:-1]):
        return False
    rev = dst * n + src
    at = np.minimum(np.searchsorted(code, rev), len(code) - 1)
    return bool(np.all(code[at] == rev))


#: The TESSELLATORS whose object-space mesh depends on ``segments`` alone (Mitsuba's
#: canonical shapes, placed by ``transform``): one build makes each such mesh once.
CANONICAL = ("rectangle", "box", "disk", "cylinder")


def _canonical_mesh(obj, cache: dict | None):
    """``(V, F, UV, N)`` (object space; copies, as numba types read-only arrays apart) of a
    :data:`CANONICAL` object, with its vertex normals, made once per ``(type, segments)``
    in ``cache``: 20,000 boxes spent 0.7 ms each remaking the same cube and its normals."""
    key = ("canonical mesh", obj.type, obj.params.get("segments"))
    hit = cache.get(key) if cache is not None else None
    if hit is None:
        v, f, uv, n = TESSELLATORS[obj.type](obj)
        if n is None:
            n = vertex_normals(v, f)
        hit = tuple(None if a is None else np.array(a) for a in (v, f, uv, n))
        for a in hit:
            if a is not None:
                a.flags.writeable = False
        if cache is not None:
            cache[key] = hit
    return tuple(None if a is None else a.copy() for a in hit)


def object_mesh(obj, scene_file: str = "scene", cache: dict | None = None) -> MeshData:
    """Tessellate/load one non-sphere object and carry it to world space.  ``cache`` (one
    build's dict) holds the mesh files already read and the canonical shapes already made
    (:func:`_canonical_mesh`), so that each is made once."""
    if obj.type == "mesh":
        v, f, uv, n = _mesh_file_part(obj, scene_file, cache)
    elif obj.type == "triangles":
        v, f, uv = obj.params["vertices"], obj.params["indices"], None
        n = obj.params.get("normals")
        if n is None and obj.shading == "flat":
            n = face_normals_at_vertices(v, f)  # not used by flat shading; cheap
    elif obj.type == "cones":
        p = obj.params
        v, f, n = cones.cone_mesh(
            p["base"], p["apex"], p["base_radius"], p["apex_radius"], p.get("tolerance")
        )
        uv = None
    elif obj.type in CANONICAL:
        v, f, uv, n = _canonical_mesh(obj, cache)
    elif obj.type in TESSELLATORS:
        v, f, uv, n = TESSELLATORS[obj.type](obj)
    else:
        v, f, uv, n = curved.tessellate(obj, scene_file)
    if n is None:
        n = vertex_normals(v, f)
    m = obj.transform
    if np.array_equal(m, _IDENTITY):  # (NFF objects, most bulk ones): nothing to carry
        vw, nw = np.asarray(v, np.float64), np.asarray(n, np.float64)
    else:
        vw = tf.apply_points(m, v)
        nw = tf.apply_normals(m, n)
    f = np.asarray(f, dtype=np.int64)
    if np.linalg.det(m[:3, :3]) < 0:
        f = f[:, ::-1].copy()
    return MeshData(vw, f, nw, uv)


def _mesh_file_part(obj, scene_file: str, cache):
    """``(vertices, faces, uvs, normals)`` of a ``mesh`` object: its file's faces (those of
    its ``file_material`` group, or all), the file's vertex normals where it has them, else
    (for smooth shading) the whole file's made from its faces, so that face groups share
    them along their borders; flat shading needs none (one face's normal per vertex)."""
    try:
        mf = shapes.read_mesh_file(obj.params["file"], cache)
        v0, v1, f0, f1 = mf.span(obj.params.get("file_material"))
    except ValueError as e:
        raise SceneError(
            scene_file, f"objects[{obj.index}].file", f"{obj.params['file']}: {e}"
        ) from None
    v, f = mf.vertices[v0:v1], mf.faces[f0:f1] - v0
    uv = mf.uvs[v0:v1] if mf.uvs is not None else None
    n = mf.normals[v0:v1] if mf.normals is not None else None
    if n is not None and np.all(np.isfinite(n)):
        return v, f, uv, n
    if obj.shading == "flat":
        return v, f, uv, face_normals_at_vertices(v, f)  # not used by flat shading; cheap
    if mf.smooth is None:
        mf.smooth = vertex_normals(mf.vertices, mf.faces)
    smooth = mf.smooth[v0:v1]
    return v, f, uv, smooth if n is None else np.where(np.isfinite(n), n, smooth)


#: What can go wrong while an object's geometry is made from validated keys: a builder
#: refusing (ValueError, RuntimeError: a tolerance too small, a grid too large), float
#: trouble (ArithmeticError covers FloatingPointError and OverflowError; LinAlgError is a
#: ValueError) and absurd sizes (MemoryError).
BUILD_ERRORS = (ValueError, RuntimeError, ArithmeticError, np.linalg.LinAlgError, MemoryError)


def _one_line(text: str, limit: int = 1000) -> str:
    text = " ".join(str(text).split()) or "failed"
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _build_error(scene_file: str, obj, e: BaseException) -> SceneError:
    """The SceneError for an error raised while building ``obj``: on ``objects[i]``, or on
    its ``tolerance`` when the scene gives one and the message is about it."""
    key = f"objects[{obj.index}]"
    if isinstance(e, MemoryError):
        why = "out of memory while building it (absurd size? raise the tolerance or lower segments)"
    else:
        why = str(e) or type(e).__name__
    if "tolerance" in why and obj.params.get("tolerance") is not None:
        key += ".tolerance"
    return SceneError(scene_file, key, _one_line(why))


def _check_world(scene_file: str, i: int, what: str, a: np.ndarray) -> None:
    """SceneError unless every coordinate of ``a`` is finite and within COORD_LIMIT."""
    if not all_within(a):
        bad = a[~(np.isfinite(a) & (np.abs(a) <= COORD_LIMIT))]
        raise SceneError(
            scene_file,
            f"objects[{i}]",
            f"{what} reaches {bad.flat[0]:.3g} in world space after its transform (and path); "
            f"coordinates must be finite with |x| <= {COORD_LIMIT:g}, so that float32 ray "
            "arithmetic cannot overflow",
        )


def _similarity_scale(m: np.ndarray) -> float | None:
    """The scale of the (4, 4) affine ``m`` when its 3x3 part is a rotation (or mirror)
    times a uniform scale, else None."""
    sv = np.linalg.svd(m[:3, :3], compute_uv=False)
    return float(sv[0]) if np.allclose(sv, sv[0], rtol=1e-9) else None


def _any_needs_triangles(obj) -> bool:
    """Whether a ``cones`` object holds a cone that :func:`cones.needs_triangles`."""
    p = obj.params
    return bool(
        cones.needs_triangles(p["base"], p["apex"], p["base_radius"], p["apex_radius"]).any()
    )


def _cone_rows(obj, scale: float) -> np.ndarray:
    """(n, 13) analytic rows (see :class:`SceneGeometry`) of a ``cones`` object, world space."""
    p = obj.params
    m = obj.transform
    rows = np.zeros((len(p["base"]), 13))
    rows[:, 0:3] = tf.apply_points(m, np.asarray(p["base"], np.float64).reshape(-1, 3))
    rows[:, 3:6] = tf.apply_points(m, np.asarray(p["apex"], np.float64).reshape(-1, 3))
    r0, r1 = np.asarray(p["base_radius"], float), np.asarray(p["apex_radius"], float)
    rows[:, 6], rows[:, 7] = np.abs(r0) * scale, np.abs(r1) * scale
    rows[:, 8] = np.where((r0 < 0) | (r1 < 0), -1.0, 1.0)
    return rows


def _spheres(obj):
    """(centres (n, 3), signed radii (n,), object-from-world rotation (3, 3)) of a
    ``sphere`` (n = 1) or a ``spheres`` set, in world space."""
    m = obj.transform
    if obj.type == "sphere":
        centers, radii = np.array([obj.params["center"]]), np.array([obj.params["radius"]])
    else:
        centers, radii = obj.params["centers"], obj.params["radii"]
    c = tf.apply_points(m, np.asarray(centers, np.float64).reshape(-1, 3))
    s = 1.0 if np.array_equal(m, _IDENTITY) else np.linalg.svd(m[:3, :3], compute_uv=False)[0]
    rot = m[:3, :3] / s  # world-from-object rotation
    return c, np.asarray(radii, np.float64) * s, rot.T


def build(scene) -> SceneGeometry:
    """World-space geometry of every object in ``scene`` (a :class:`raytrace.scene.Scene`).

    Raises SceneError naming the scene file and ``objects[i]`` (or a deeper key) when an
    object cannot be built or ends up with coordinates beyond :data:`COORD_LIMIT`.
    """
    scene_file = str(scene.path)
    n_obj = len(scene.objects)
    kind = np.zeros(n_obj, np.int32)
    face0 = np.zeros(n_obj, np.int64)
    uvmode = np.zeros(n_obj, np.int32)
    nprims = np.zeros(n_obj, np.int64)
    sph = []
    vs, ns, uvs, fs = [], [], [], []
    meshes = {}
    made: dict = {}  # each mesh file is read once, each canonical shape made once
    nv = nf = ns_rows = 0
    lazy = {}
    for i, obj in enumerate(scene.objects):
        # exact spheres, unless flat or Gouraud shading asks for facets (tessellated)
        is_sphere = obj.type in ("sphere", "spheres") and obj.shading == "phong"
        cone_scale = None
        try:
            with np.errstate(all="ignore"):  # results are checked below
                # cones are exact (Embree cone curves) under a similarity, unless one of
                # them is nearly flat or very long (Embree's float32 curves lose those);
                # else tessellated
                if obj.type == "cones" and not _any_needs_triangles(obj):
                    cone_scale = _similarity_scale(obj.transform)
                if is_sphere:
                    c, r, rot_t = _spheres(obj)
                elif cone_scale is not None:
                    rows = _cone_rows(obj, cone_scale)
                else:
                    mesh = object_mesh(obj, scene_file, made)
        except SceneError:
            raise
        except BUILD_ERRORS as e:
            raise _build_error(scene_file, obj, e) from None
        if is_sphere:
            _check_world(scene_file, i, "a sphere's centre", c)
            _check_world(scene_file, i, "a sphere's radius", r)
            if not (np.all(r != 0) and np.all(np.isfinite(rot_t))):
                raise SceneError(scene_file, f"objects[{i}]", "the sphere's transform is singular")
            rows = np.empty((len(c), 13))
            rows[:, :3] = c
            rows[:, 3] = r
            rows[:, 4:] = rot_t.ravel()  # object-from-world, for uv
            sph.append(rows)
            kind[i] = KIND_SPHERE
            uvmode[i] = UV_SPHERE
            face0[i] = ns_rows
            nprims[i] = len(rows)
            ns_rows += len(rows)
            continue
        if cone_scale is not None:
            _check_world(scene_file, i, "a cone's end or radius", rows[:, :8])
            sph.append(rows)
            lazy[i] = obj
            kind[i] = KIND_CONE
            uvmode[i] = UV_BARYCENTRIC  # (Embree's u along the axis, v = 0)
            face0[i] = ns_rows
            nprims[i] = len(rows)
            ns_rows += len(rows)
            continue
        _check_world(scene_file, obj.index, "a vertex", mesh.vertices)  # index: in the file
        if not (np.all(np.isfinite(mesh.normals)) and np.all(np.abs(mesh.normals) <= 1.0 + 1e-6)):
            raise SceneError(
                scene_file,
                f"objects[{obj.index}]",
                "its normals are not finite after its transform",
            )
        if mesh.uvs is not None and not np.all(np.isfinite(mesh.uvs)):
            mesh.uvs = None  # uv from barycentrics instead
        meshes[i] = mesh
        kind[i] = KIND_MESH
        face0[i] = nf
        nprims[i] = len(mesh.faces)
        uvmode[i] = UV_VERTEX if mesh.uvs is not None else UV_BARYCENTRIC
        vs.append(mesh.vertices)
        ns.append(mesh.normals)
        uvs.append(mesh.uvs if mesh.uvs is not None else np.zeros((len(mesh.vertices), 2)))
        fs.append(mesh.faces + nv)
        nv += len(mesh.vertices)
        nf += len(mesh.faces)
    cat = lambda a, w, dt: np.concatenate(a, dtype=dt) if a else np.zeros((0, w), dt)  # noqa: E731
    verts = cat(vs, 3, np.float64)
    faces = cat(fs, 3, np.int64)
    fn, _ = normals.face_normals(verts, faces, degenerate=(0.0, 0.0, 1.0))
    return SceneGeometry(
        kind=kind,
        face0=face0,
        nprims=nprims,
        uvmode=uvmode,
        vertices=verts,
        normals=cat(ns, 3, np.float64),
        uvs=cat(uvs, 2, np.float64),
        faces=faces,
        face_normals=fn,
        spheres=cat(sph, 13, np.float64),
        meshes=meshes,
        lazy=lazy,
    )
