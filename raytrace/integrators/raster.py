"""Raster preview engine: projection, scan conversion, z-buffer or painter's algorithm.

``raytrace render SCENE.toml --engine raster [--visibility zbuffer|painter]`` renders the
scene the ray tracer renders, by the course's raster pipeline (docs/course-notes.md), into the
same film
(:data:`raytrace.film.CHANNEL_NAMES`), so the same EXR/PNG writer works.

Pipeline
--------
1. **Geometry**: the very triangles of :func:`raytrace.geometry.build`; spheres (exact in
   the tracer) are tessellated here into a UV sphere of ``SPHERE_SEGMENTS`` (128 x 64:
   chord error ``r (1 - cos(pi / 128)) = 3e-4 r``), shaded with the exact normal
   ``(p - c) / r`` at the interpolated point.
2. **Back faces** (docs/course-notes.md, "Visible surfaces"): the object-space test
   ``V . N > 0`` (V the
   viewing direction, eye to vertex; the parallel cameras' ray direction) drops the
   triangles of objects with ``cull_backfaces`` before scan conversion; after projection
   ``C <= 0`` (the z component of the projected polygon's normal, view-plane axes)
   is checked again for those objects.  Not culled, a one-sided back face is drawn black
   (as the tracer draws it); ``twosided`` and dielectric materials shade both sides.
3. **Clipping**: against the near plane of the view volume, ``z_v < z_prp - NEAR_CLIP``
   (perspective), or the plane of the parallel cameras' ray origins, ``z_v <= distance``
   (Sutherland-Hodgman on the one plane, in viewing coordinates).  The window sides need
   no clipping (scan conversion only visits pixels inside the image), but after the
   projection a triangle reaching more than ``GUARD_BAND`` image sizes outside the image
   is cut to that band: a vertex just past the near plane projects ~1e9 pixels away with
   ``q ~ 1 / NEAR_CLIP``, which costs the scan converter's plane and weights their
   precision and would set the painter's tolerance and depth scale.
4. **Projection** by :func:`raytrace.camera.view_matrix` and
   :func:`raytrace.camera.projection_matrix` (the notes' matrices, homogeneous divide by
   ``h``), viewport mapping as :func:`raytrace.camera.to_raster`.  Depth is a quantity
   that is linear in screen space, larger nearer (the notes' convention, depth buffer
   initialised to 0): ``1 / h = dp / (z_prp - z_v)`` for perspective, ``z_v`` for
   parallel projections (initialised to -inf).
5. **Scan conversion** of each triangle scan line by scan line; one sample per pixel,
   at the pixel centre ``(i + 1/2, j + 1/2)`` (the tracer's ``jitter = false, spp = 1``
   rays); a pixel is inside when ``x_left <= x_c < x_right`` and
   ``y_top <= y_c < y_bottom`` (shared edges are filled once, so split pieces and
   adjacent triangles tile exactly).  Depth follows the notes' increments, with the
   plane ``A x + B y + C z + D = 0`` of the projected triangle: along a scan line
   ``z' = z - A / C``; down the left edge (raster y grows downward, so the sign of the
   notes' formula flips) ``z' = z - (A dx/dy + B) / C``, restarted from the plane where
   the left edge changes.
6. **Visibility**: ``zbuffer`` keeps ``z > depth(x, y)``.  ``painter`` orders polygons
   (see :func:`painter_order`) and paints them back to front without a depth test.
7. **Shading**: ambient + direct diffuse + Phong from the tracer's BRDF
   (:func:`raytrace.shading.lights.direct_light`, the tracer's sum), every light unshadowed;
   no reflection,
   no refraction.  ``flat``: the face normal; ``phong``: interpolated vertex normals,
   renormalised (docs/course-notes.md, "Shading"); ``gouraud``: the model is
   evaluated at the triangle's vertices (per face corner, vertex normal, view direction
   vertex-to-eye) and the diffuse and specular light are interpolated, then multiplied
   by the material (so a checker texture stays sharp).

Interpolation: screen-space weights ``s`` come from the edge/span increments.  Positions,
normals and texture coordinates are interpolated **perspective-correctly** (``a / h`` and
``1 / h`` are linear in screen space; screen-linear normals would visibly warp highlights
and checkers on large polygons).  **Gouraud intensities are screen-linear**, exactly the
notes' edge and span formulas; under a parallel projection the two coincide, which is why
the raster and traced Gouraud images agree exactly there and differ slightly in perspective.
Z is the distance along the primary ray from the camera ray origin, as the tracer defines
it; ``rays`` and ``depth`` are 0.
"""

from __future__ import annotations

import math
import time

import numpy as np
from numba import njit, prange

from .. import camera as cam_mod
from .. import geometry as geo_mod
from ..errors import UserError
from ..film import (
    F_A,
    F_ALBEDO,
    F_N,
    F_RGB,
    F_Z,
    N_CHANNELS,
    RenderResult,
    check_memory,
    film_aovs,
    film_bytes,
)
from ..geometry import shapes
from ..scene import Scene, as_scene
from ..scene.settings import with_settings
from ..shading.layout import (
    LIGHT_WORDS,
    M_FLAGS,
    M_KA,
    M_KD,
    M_KS,
    M_N,
    MF_CLASSIC,
    MF_DIELECTRIC,
    MF_KA_IS_KD,
    MF_TEXTURE,
    MF_TWOSIDED,
    OF_CULL,
    OF_GOURAUD,
    OF_PHONG,
    OF_SPHERE,
    pack_lights,
    pack_materials,
    pack_objects,
)
from ..shading.lights import direct_light
from ..shading.texture import surface_uv, texture_kd
from .painter import painter_order
from .screen import (
    CAMV_WORDS,
    CV_BACK,
    CV_DIR,
    CV_DIST,
    CV_EYE,
    CV_LEN,
    CV_LOOK,
    CV_PERSP,
    V_OB,
    V_Q,
    V_SB,
    V_W,
    V_X,
    V_Y,
    VERTEX_WORDS,
    edge_vertex,
)

#: UV-sphere resolution (longitude, latitude segments) for exact spheres.
SPHERE_SEGMENTS = (128, 64)
#: The same for each sphere of a ``spheres`` set (thousands of them): the shading normal is
#: still the exact one at each pixel, only the silhouettes are coarser.
SET_SPHERE_SEGMENTS = (16, 8)
#: Perspective near plane, world units in front of the eye: the tracer's rays start at the
#: eye with t_near = 0, so this only removes what lies within 1e-6 of the eye.
NEAR_CLIP = 1e-6
#: Rows per parallel band of the scan converter (threads own disjoint bands).
BAND_ROWS = 8
#: Screen-space guard band, in image sizes beyond each side of the image: the parts of
#: projected triangles farther out are cut off (they paint no pixel).
GUARD_BAND = 8.0


# ------------------------------------------------------------------ geometry
class RasterGeometry:
    """All triangles as flat world-space arrays: the tracer's meshes first (same face
    indices as :class:`raytrace.geometry.SceneGeometry`), then tessellated spheres."""

    def __init__(self, scene: Scene, geometry):
        g = geometry
        vs, ns, fs, fo = [g.vertices], [g.normals], [g.faces], []
        n_obj = len(scene.objects)
        face_obj = np.full(len(g.faces), -1, np.int64)
        for i, md in g.meshes.items():
            if g.kind[i] == geo_mod.KIND_MESH:  # (cones' triangles are not in g.faces)
                face_obj[g.face0[i] : g.face0[i] + len(md.faces)] = i
        fo.append(face_obj)
        fsph = [np.full(len(g.faces), -1, np.int64)]
        nv = len(g.vertices)
        for i in range(n_obj):
            if g.kind[i] == geo_mod.KIND_CONE:  # exact in the tracer: its tessellation here
                md = g.mesh(i)
                vs.append(md.vertices)
                ns.append(md.normals)
                fs.append(md.faces + nv)
                fo.append(np.full(len(md.faces), i, np.int64))
                fsph.append(np.full(len(md.faces), -1, np.int64))
                nv += len(md.vertices)
            elif g.kind[i] == geo_mod.KIND_SPHERE:
                r0, k = int(g.face0[i]), int(g.nprims[i])
                segs = SPHERE_SEGMENTS if k == 1 else SET_SPHERE_SEGMENTS
                v1, f1, n1 = shapes.uv_sphere((0.0, 0.0, 0.0), 1.0, *segs)
                rows = g.spheres[r0 : r0 + k]
                # every sphere of the object at once: unit sphere scaled and moved; a negative
                # radius mirrors it through its centre, which turns its faces inward
                v = (rows[:, None, :3] + rows[:, 3, None, None] * v1).reshape(-1, 3)
                n = (np.sign(rows[:, 3])[:, None, None] * n1).reshape(-1, 3)
                f = (f1[None] + (np.arange(k) * len(v1))[:, None, None]).reshape(-1, 3)
                vs.append(v)
                ns.append(np.broadcast_to(n, v.shape))
                fs.append(f + nv)
                fo.append(np.full(len(f), i, np.int64))
                fsph.append(np.repeat(np.arange(r0, r0 + k, dtype=np.int64), len(f1)))
                nv += len(v)
        self.vertices = np.concatenate(vs).astype(np.float64)
        self.normals = np.concatenate(ns).astype(np.float64)
        self.faces = np.concatenate(fs).astype(np.int64).reshape(-1, 3)
        self.face_obj = np.concatenate(fo).astype(np.int64)
        #: (n_faces,) int64: the row of ``geometry.spheres`` a sphere's face belongs to, -1
        self.face_sphere = np.concatenate(fsph)
        uvs = np.zeros((len(self.vertices), 2))
        uvs[: len(g.uvs)] = g.uvs
        self.uvs = uvs
        p0, p1, p2 = (self.vertices[self.faces[:, k]] for k in range(3))
        fn = np.cross(p1 - p0, p2 - p0)
        ln = np.linalg.norm(fn, axis=1, keepdims=True)
        self.face_normals = np.divide(
            fn, ln, out=np.tile([0.0, 0.0, 1.0], (len(fn), 1)), where=ln > 0
        )
        self.geometry = g


# ------------------------------------------------------------------ shading kernels
@njit(cache=True, parallel=True, error_model="numpy")
def _gouraud_corners(faces, face_obj, oflags, omat, mats, verts, vnormals, fnormals, lights, camv,
                     out):  # fmt: skip
    """out (nf, 3, 6): per face corner, the unshadowed (D rgb, S rgb) of Gouraud faces.

    Vertex normal, view direction vertex-to-eye (parallel: against the rays); a back face of
    a two-sided or dielectric material is lit on its back (normals flipped)."""
    for fi in prange(faces.shape[0]):
        o = face_obj[fi]
        if not (oflags[o] & OF_GOURAUD) or (oflags[o] & OF_SPHERE):
            continue
        m = omat[o]
        mflags = int(mats[m, M_FLAGS])
        classic = (mflags & MF_CLASSIC) != 0
        has_spec = mats[m, M_KS] > 0.0 or mats[m, M_KS + 1] > 0.0 or mats[m, M_KS + 2] > 0.0
        gx, gy, gz = fnormals[fi, 0], fnormals[fi, 1], fnormals[fi, 2]
        v0 = faces[fi, 0]
        if camv[CV_PERSP] > 0.0:
            vx, vy, vz = (
                verts[v0, 0] - camv[CV_EYE],
                verts[v0, 1] - camv[CV_EYE + 1],
                verts[v0, 2] - camv[CV_EYE + 2],
            )
        else:
            vx, vy, vz = camv[CV_DIR], camv[CV_DIR + 1], camv[CV_DIR + 2]
        sgn = 1.0
        if vx * gx + vy * gy + vz * gz > 0.0:
            gx, gy, gz = -gx, -gy, -gz
            if mflags & (MF_TWOSIDED | MF_DIELECTRIC):
                sgn = -1.0
        for c in range(3):
            vi = faces[fi, c]
            px, py, pz = verts[vi, 0], verts[vi, 1], verts[vi, 2]
            if camv[CV_PERSP] > 0.0:
                wx, wy, wz = camv[CV_EYE] - px, camv[CV_EYE + 1] - py, camv[CV_EYE + 2] - pz
                ln = 1.0 / math.sqrt(wx * wx + wy * wy + wz * wz)
                wx, wy, wz = wx * ln, wy * ln, wz * ln
            else:
                wx, wy, wz = -camv[CV_DIR], -camv[CV_DIR + 1], -camv[CV_DIR + 2]
            dr, dg, db, sr, sg, sb, _ = direct_light(lights, 0, None, px, py, pz,
                                                     sgn * vnormals[vi, 0], sgn * vnormals[vi, 1],
                                                     sgn * vnormals[vi, 2], gx, gy, gz, wx, wy,
                                                     wz, mats[m, M_N], has_spec, classic,
                                                     1.0)  # fmt: skip
            out[fi, c, 0], out[fi, c, 1], out[fi, c, 2] = dr, dg, db
            out[fi, c, 3], out[fi, c, 4], out[fi, c, 5] = sr, sg, sb


@njit(cache=True, forceinline=True, error_model="numpy")
def _shade(film, objid, j, i, t, s1, s2, tri, src, faces, verts, vnormals, fnormals,
           face_obj, oflags, omat, sph, face_sph, mats, lights, amb, gcorner, face0, uvmode, uvs,
           spheres, camv, texels):  # fmt: skip
    """Shade pixel (i, j) seen on raster triangle t at screen-space weights (s0, s1, s2);
    ``texels`` those of :func:`raytrace.shading.layout.pack_materials`."""
    s0 = 1.0 - s1 - s2
    a0, a1, a2 = s0 * tri[t, 0, V_W], s1 * tri[t, 1, V_W], s2 * tri[t, 2, V_W]
    inv = 1.0 / (a0 + a1 + a2)
    a0, a1, a2 = a0 * inv, a1 * inv, a2 * inv  # perspective-correct weights
    b0 = a0 * tri[t, 0, V_OB] + a1 * tri[t, 1, V_OB] + a2 * tri[t, 2, V_OB]
    b1 = a0 * tri[t, 0, V_OB + 1] + a1 * tri[t, 1, V_OB + 1] + a2 * tri[t, 2, V_OB + 1]
    b2 = a0 * tri[t, 0, V_OB + 2] + a1 * tri[t, 1, V_OB + 2] + a2 * tri[t, 2, V_OB + 2]
    i0, i1, i2 = faces[src, 0], faces[src, 1], faces[src, 2]
    px = b0 * verts[i0, 0] + b1 * verts[i1, 0] + b2 * verts[i2, 0]
    py = b0 * verts[i0, 1] + b1 * verts[i1, 1] + b2 * verts[i2, 1]
    pz = b0 * verts[i0, 2] + b1 * verts[i1, 2] + b2 * verts[i2, 2]
    o = face_obj[src]
    fl = oflags[o]
    gx, gy, gz = fnormals[src, 0], fnormals[src, 1], fnormals[src, 2]
    if fl & OF_SPHERE:
        si = face_sph[src]
        qx, qy, qz = px - sph[si, 0], py - sph[si, 1], pz - sph[si, 2]
        ln = 1.0 / math.sqrt(qx * qx + qy * qy + qz * qz)
        if sph[si, 3] < 0.0:  # only the inside visible: the normal points inward
            ln = -ln
        nx, ny, nz = qx * ln, qy * ln, qz * ln
        gx, gy, gz = nx, ny, nz
    elif fl & OF_PHONG:
        nx = b0 * vnormals[i0, 0] + b1 * vnormals[i1, 0] + b2 * vnormals[i2, 0]
        ny = b0 * vnormals[i0, 1] + b1 * vnormals[i1, 1] + b2 * vnormals[i2, 1]
        nz = b0 * vnormals[i0, 2] + b1 * vnormals[i1, 2] + b2 * vnormals[i2, 2]
        ln = math.sqrt(nx * nx + ny * ny + nz * nz)
        if ln > 1e-12:
            nx, ny, nz = nx / ln, ny / ln, nz / ln
        else:
            nx, ny, nz = gx, gy, gz
    else:
        nx, ny, nz = gx, gy, gz
    # the primary ray: direction and distance from its origin
    if camv[CV_PERSP] > 0.0:
        dx, dy, dz = px - camv[CV_EYE], py - camv[CV_EYE + 1], pz - camv[CV_EYE + 2]
        z = math.sqrt(dx * dx + dy * dy + dz * dz)
        dx, dy, dz = dx / z, dy / z, dz / z
    else:
        dx, dy, dz = camv[CV_DIR], camv[CV_DIR + 1], camv[CV_DIR + 2]
        zv = (
            (px - camv[CV_LOOK]) * camv[CV_BACK]
            + (py - camv[CV_LOOK + 1]) * camv[CV_BACK + 1]
            + (pz - camv[CV_LOOK + 2]) * camv[CV_BACK + 2]
        )
        z = (camv[CV_DIST] - zv) * camv[CV_LEN]
    objid[j, i] = o
    film[j, i, F_A] = 1.0
    film[j, i, F_Z] = z
    m = omat[o]
    mflags = int(mats[m, M_FLAGS])
    cos_o = -(dx * nx + dy * ny + dz * nz)
    if cos_o <= 0.0:
        if mflags & (MF_TWOSIDED | MF_DIELECTRIC):
            nx, ny, nz = -nx, -ny, -nz
        else:  # the back of a one-sided surface: black, as in the tracer
            film[j, i, F_N], film[j, i, F_N + 1], film[j, i, F_N + 2] = nx, ny, nz
            for c in range(3):
                film[j, i, F_RGB + c] = 0.0
                film[j, i, F_ALBEDO + c] = 0.0
            return
    if dx * gx + dy * gy + dz * gz > 0.0:
        gx, gy, gz = -gx, -gy, -gz
    film[j, i, F_N], film[j, i, F_N + 1], film[j, i, F_N + 2] = nx, ny, nz
    if mflags & MF_TEXTURE:
        prim = face_sph[src] - face0[o] if fl & OF_SPHERE else src - face0[o]
        uu, vv = surface_uv(o, prim, b1, b2, nx, ny, nz, face0, uvmode, uvs, faces,
                            spheres)  # fmt: skip
        kdr, kdg, kdb = texture_kd(mats, texels, m, mflags, uu, vv)
    else:
        kdr, kdg, kdb = mats[m, M_KD], mats[m, M_KD + 1], mats[m, M_KD + 2]
    film[j, i, F_ALBEDO], film[j, i, F_ALBEDO + 1], film[j, i, F_ALBEDO + 2] = kdr, kdg, kdb
    if mflags & MF_KA_IS_KD:
        kar, kag, kab = kdr, kdg, kdb
    else:
        kar, kag, kab = mats[m, M_KA], mats[m, M_KA + 1], mats[m, M_KA + 2]
    ksr, ksg, ksb = mats[m, M_KS], mats[m, M_KS + 1], mats[m, M_KS + 2]
    r, g, b = kar * amb[0], kag * amb[1], kab * amb[2]
    has_diffuse = kdr > 0.0 or kdg > 0.0 or kdb > 0.0
    has_spec = ksr > 0.0 or ksg > 0.0 or ksb > 0.0
    if has_diffuse or has_spec:
        if (fl & OF_GOURAUD) and not (fl & OF_SPHERE):
            # screen-linear interpolation of the corner intensities (notes' edge/span formulas)
            L = np.zeros(6)
            for v in range(3):
                sv = s0 if v == 0 else (s1 if v == 1 else s2)
                for c in range(3):
                    wvc = sv * tri[t, v, V_SB + c]
                    for k in range(6):
                        L[k] += wvc * gcorner[src, c, k]
            r += kdr * L[0] + ksr * L[3]
            g += kdg * L[1] + ksg * L[4]
            b += kdb * L[2] + ksb * L[5]
        else:
            dr, dg, db, sr, sg, sb, _ = direct_light(
                lights, 0, None, px, py, pz, nx, ny, nz, gx, gy, gz, -dx, -dy, -dz,
                mats[m, M_N], has_spec, (mflags & MF_CLASSIC) != 0, 1.0)  # fmt: skip
            r += kdr * dr + ksr * sr
            g += kdg * dg + ksg * sg
            b += kdb * db + ksb * sb
    film[j, i, F_RGB], film[j, i, F_RGB + 1], film[j, i, F_RGB + 2] = r, g, b


@njit(cache=True, forceinline=True, error_model="numpy")
def _edge_x(xa, ya, xb, yb, yc):
    """x of the edge from the upper endpoint (xa, ya) to (xb, yb) on scan line yc."""
    return xa + (yc - ya) * (xb - xa) / (yb - ya)


@njit(cache=True, parallel=True, error_model="numpy")
def _scan_convert(tri, tri_src, width, height, use_depth, faces, verts, vnormals, fnormals,
                  face_obj, oflags, omat, sph, face_sph, mats, lights, amb, gcorner, face0, uvmode,
                  uvs, spheres, camv, film, zbuf, objid, texels):  # fmt: skip
    """Scan-convert raster triangles ``tri`` (n, 3, VERTEX_WORDS) in order into ``film``.

    use_depth: z-buffer test ``z > zbuf``; otherwise paint over (painter's).  Threads own
    bands of BAND_ROWS rows and walk all triangles in order, so painting order holds."""
    n_bands = (height + BAND_ROWS - 1) // BAND_ROWS
    n = tri.shape[0]
    for band in prange(n_bands):
        r0 = band * BAND_ROWS
        r1 = min(height, r0 + BAND_ROWS)
        for t in range(n):
            X0, Y0, q0 = tri[t, 0, V_X], tri[t, 0, V_Y], tri[t, 0, V_Q]
            X1, Y1, q1 = tri[t, 1, V_X], tri[t, 1, V_Y], tri[t, 1, V_Q]
            X2, Y2, q2 = tri[t, 2, V_X], tri[t, 2, V_Y], tri[t, 2, V_Q]
            ylo = min(Y0, Y1, Y2)
            yhi = max(Y0, Y1, Y2)
            jf0 = max(float(r0), math.ceil(ylo - 0.5))
            jf1 = min(float(r1), math.ceil(yhi - 0.5))
            if jf0 >= jf1:
                continue
            # plane A x + B y + C z + D = 0 of the projected triangle (raster x, y; z = q)
            A = (Y1 - Y0) * (q2 - q0) - (q1 - q0) * (Y2 - Y0)
            B = (q1 - q0) * (X2 - X0) - (X1 - X0) * (q2 - q0)
            C = (X1 - X0) * (Y2 - Y0) - (Y1 - Y0) * (X2 - X0)
            if C == 0.0:
                continue
            dzdx = -A / C
            ds1x = (Y2 - Y0) / C  # d(s1)/dx, d(s2)/dx: barycentric steps along a scan line
            ds2x = -(Y1 - Y0) / C
            # vertices sorted by (y, x): top, middle, bottom (canonical edge parametrisation)
            ta, tb, tc = 0, 1, 2
            if (tri[t, tb, V_Y], tri[t, tb, V_X]) < (tri[t, ta, V_Y], tri[t, ta, V_X]):
                ta, tb = tb, ta
            if (tri[t, tc, V_Y], tri[t, tc, V_X]) < (tri[t, tb, V_Y], tri[t, tb, V_X]):
                tb, tc = tc, tb
                if (tri[t, tb, V_Y], tri[t, tb, V_X]) < (tri[t, ta, V_Y], tri[t, ta, V_X]):
                    ta, tb = tb, ta
            xa, ya = tri[t, ta, V_X], tri[t, ta, V_Y]
            xb, yb = tri[t, tb, V_X], tri[t, tb, V_Y]
            xc_, yc_ = tri[t, tc, V_X], tri[t, tc, V_Y]
            prev_left = -1
            zl = 0.0
            for j in range(int(jf0), int(jf1)):
                yc = j + 0.5
                x_long = _edge_x(xa, ya, xc_, yc_, yc)
                if yc < yb:
                    x_short = _edge_x(xa, ya, xb, yb, yc)
                    short_id, slope_short = 0, (xb - xa) / (yb - ya)
                else:
                    x_short = _edge_x(xb, yb, xc_, yc_, yc)
                    short_id, slope_short = 1, (xc_ - xb) / (yc_ - yb)
                if x_long <= x_short:
                    xl, xr, left, slope = x_long, x_short, 2, (xc_ - xa) / (yc_ - ya)
                else:
                    xl, xr, left, slope = x_short, x_long, short_id, slope_short
                if left != prev_left:  # a new left edge: depth from the plane
                    zl = q0 - (A * (xl - X0) + B * (yc - Y0)) / C
                else:  # down the edge: z' = z - (A dx/dy + B) / C
                    zl = zl - (A * slope + B) / C
                prev_left = left
                if1 = min(float(width), math.ceil(xr - 0.5))
                if0 = max(0.0, math.ceil(xl - 0.5))
                if if0 >= if1:
                    continue
                i0 = int(if0)
                xc = i0 + 0.5
                z = zl + dzdx * (xc - xl)
                s1 = ((xc - X0) * (Y2 - Y0) - (yc - Y0) * (X2 - X0)) / C
                s2 = ((X1 - X0) * (yc - Y0) - (Y1 - Y0) * (xc - X0)) / C
                for i in range(i0, int(if1)):
                    if (not use_depth) or z > zbuf[j, i]:
                        zbuf[j, i] = z
                        _shade(film, objid, j, i, t, s1, s2, tri, tri_src[t], faces, verts,
                               vnormals, fnormals, face_obj, oflags, omat, sph, face_sph, mats,
                               lights, amb,
                               gcorner, face0, uvmode, uvs, spheres, camv,
                               texels)  # fmt: skip
                    z += dzdx  # along the scan line: z' = z - A / C
                    s1 += ds1x
                    s2 += ds2x


@njit(cache=True)
def _guard_clip(tri, k, x0, x1, y0, y1, poly, out):
    """The part of triangle k of tri (n, 3, VERTEX_WORDS) inside the rectangle
    [x0, x1] x [y0, y1] as a convex polygon into out (7, VERTEX_WORDS) (poly: scratch of
    the same shape); returns its vertex count (< 3: nothing inside).  New vertices are
    interpolated as the painter's splits interpolate them
    (:func:`raytrace.integrators.screen.edge_vertex`) and lie exactly on the line."""
    m = 3
    for a in range(3):
        poly[a] = tri[k, a]
    for e in range(4):
        axis = V_X if e < 2 else V_Y
        bound = (x0, x1, y0, y1)[e]
        sign = 1.0 if e % 2 == 0 else -1.0
        n = 0
        for a in range(m):
            b = (a + 1) % m
            sa = sign * (poly[a, axis] - bound)
            sb = sign * (poly[b, axis] - bound)
            if sa >= 0.0:
                out[n] = poly[a]
                n += 1
            if (sa > 0.0 and sb < 0.0) or (sa < 0.0 and sb > 0.0):
                edge_vertex(poly[a], poly[b], sa / (sa - sb), out[n])
                out[n, axis] = bound
                n += 1
        m = n
        if m < 3:
            return 0
        for a in range(m):
            poly[a] = out[a]
    return m


@njit(cache=True)
def _guard_band(tri, src, far, x0, x1, y0, y1):
    """Triangles tri (n, 3, VERTEX_WORDS), src (n,) with those flagged ``far`` replaced,
    in their place in the order, by the fan of their part inside [x0, x1] x [y0, y1]
    (by nothing if no part is inside): (tri, src)."""
    n = tri.shape[0]
    nfar = 0
    for k in range(n):
        nfar += far[k]
    out_t = np.empty((n + 4 * nfar, 3, VERTEX_WORDS))
    out_s = np.empty(n + 4 * nfar, np.int64)
    poly = np.empty((7, VERTEX_WORDS))
    piece = np.empty((7, VERTEX_WORDS))
    m = 0
    for k in range(n):
        if not far[k]:
            out_t[m] = tri[k]
            out_s[m] = src[k]
            m += 1
            continue
        c = _guard_clip(tri, k, x0, x1, y0, y1, poly, piece)
        for j in range(1, c - 1):  # fan: convex, planar
            out_t[m, 0], out_t[m, 1], out_t[m, 2] = piece[0], piece[j], piece[j + 1]
            out_s[m] = src[k]
            m += 1
    return out_t[:m], out_s[:m]


# ------------------------------------------------------------------ setup (numpy)
def _pack_camera(cam) -> np.ndarray:
    camv = np.zeros(CAMV_WORDS)
    back = -np.asarray(cam.forward, float)
    if cam.type == "perspective":
        camv[CV_PERSP] = 1.0
        camv[CV_EYE : CV_EYE + 3] = cam.position + cam.z_prp * back
    else:
        l1, phi = cam.l1, np.radians(cam.phi)
        d = l1 * np.cos(phi) * cam.right + l1 * np.sin(phi) * cam.true_up - back
        camv[CV_LEN] = np.linalg.norm(d)
        camv[CV_DIR : CV_DIR + 3] = d / camv[CV_LEN]
    camv[CV_BACK : CV_BACK + 3] = back
    camv[CV_LOOK : CV_LOOK + 3] = cam.look_at
    camv[CV_DIST] = cam.distance
    return camv


def _clip_polygon(P, zc):
    """Sutherland-Hodgman of polygon P (k, 3 + 3) [view xyz, barycentrics] against z_v = zc,
    keeping z_v < zc (perspective) / z_v <= zc (parallel)."""
    out = []
    k = len(P)
    for a in range(k):
        A, Bv = P[a], P[(a + 1) % k]
        ina, inb = A[2] < zc, Bv[2] < zc
        if ina:
            out.append(A)
        if ina != inb:
            t = (zc - A[2]) / (Bv[2] - A[2])
            C = A + t * (Bv - A)
            # on the plane by construction: set z exactly, or with huge coordinates the
            # rounding of A + t (B - A) can put it behind the eye (h <= 0, a division by 0)
            C[2] = zc
            out.append(C)
    return out


def raster_triangles(scene: Scene, rg: RasterGeometry, oflags, stats):
    """Back-face culling, near clipping, projection, the guard band: (tri (n, 3,
    VERTEX_WORDS), src (n,))."""
    cam = scene.camera
    rs = scene.render
    persp = cam.type == "perspective"
    V, F = rg.vertices, rg.faces
    view = cam_mod.view_matrix(cam)
    proj = cam_mod.projection_matrix(cam)
    vh = np.hstack([V, np.ones((len(V), 1))]) @ view.T
    camv = _pack_camera(cam)
    # -- object-space back-face test V . N > 0 (before scan conversion)
    if persp:
        vdir = V[F[:, 0]] - camv[CV_EYE : CV_EYE + 3]
    else:
        vdir = np.broadcast_to(camv[CV_DIR : CV_DIR + 3], (len(F), 3))
    back = np.einsum("ij,ij->i", vdir, rg.face_normals) > 0.0
    cull = (oflags[rg.face_obj] & OF_CULL) != 0
    keep = ~(back & cull)
    stats["triangles"] = int(len(F))
    stats["culled"] = int(np.count_nonzero(~keep))
    # -- clipping against the near plane / the ray-origin plane
    zc = (cam.z_prp - NEAR_CLIP) if persp else cam.distance * (1 + 1e-12) + 1e-12
    zf = vh[F, 2]  # (nf, 3)
    inside = (zf < zc).all(axis=1)
    outside = (zf >= zc).all(axis=1)
    full = np.nonzero(keep & inside)[0]
    part = np.nonzero(keep & ~inside & ~outside)[0]
    stats["clipped"] = int(len(part) + np.count_nonzero(keep & outside))
    eye3 = np.eye(3)
    polys_view = [np.hstack([vh[F[f], :3], eye3]) for f in part]
    extra_v, extra_src = [], []
    for f, P in zip(part, polys_view):
        Q = _clip_polygon(P, zc)
        for k in range(1, len(Q) - 1):
            extra_v.append(np.stack([Q[0], Q[k], Q[k + 1]]))
            extra_src.append(f)
    tv = np.concatenate(
        [
            np.concatenate([vh[F[full], :3], np.broadcast_to(eye3, (len(full), 3, 3))], axis=2),
            np.asarray(extra_v).reshape(-1, 3, 6),
        ]
    )
    src = np.concatenate([full, np.asarray(extra_src, np.int64)]).astype(np.int64)
    # -- projection (the notes' matrices) and viewport mapping
    pts = tv[:, :, :3].reshape(-1, 3)
    hom = np.hstack([pts, np.ones((len(pts), 1))]) @ proj.T
    h = hom[:, 3]
    xy = np.stack([hom[:, 0] / h, hom[:, 1] / h], axis=1)
    rc = cam_mod.to_raster(cam, rs.width, rs.height, xy)
    tri = np.zeros((len(src), 3, VERTEX_WORDS))
    tri[:, :, V_X] = rc[:, 0].reshape(-1, 3)
    tri[:, :, V_Y] = rc[:, 1].reshape(-1, 3)
    if persp:
        tri[:, :, V_Q] = (1.0 / h).reshape(-1, 3)  # 1/h: linear in screen space, larger nearer
        tri[:, :, V_W] = tri[:, :, V_Q]
    else:
        tri[:, :, V_Q] = pts[:, 2].reshape(-1, 3)
        tri[:, :, V_W] = 1.0
    tri[:, :, V_OB : V_OB + 3] = tv[:, :, 3:6]
    tri[:, :, V_SB : V_SB + 3] = tv[:, :, 3:6]
    # -- C <= 0 after projection (view-plane axes; raster y points down, hence the sign)
    ex1 = tri[:, 1, :2] - tri[:, 0, :2]
    ex2 = tri[:, 2, :2] - tri[:, 0, :2]
    c_view = -(ex1[:, 0] * ex2[:, 1] - ex1[:, 1] * ex2[:, 0])
    keep2 = ~((c_view <= 0.0) & ((oflags[rg.face_obj[src]] & OF_CULL) != 0)) & (c_view != 0.0)
    stats["culled_after_projection"] = int(np.count_nonzero(~keep2 & (c_view != 0.0)))
    tri, src = tri[keep2], src[keep2]
    # -- the guard band: cut what reaches far outside the image (near-clipped triangles)
    gb = GUARD_BAND * max(rs.width, rs.height)
    bx0, bx1, by0, by1 = -gb, rs.width + gb, -gb, rs.height + gb
    X, Y = tri[:, :, V_X], tri[:, :, V_Y]
    far = (X.min(axis=1, initial=np.inf) < bx0) | (X.max(axis=1, initial=-np.inf) > bx1)
    far |= (Y.min(axis=1, initial=np.inf) < by0) | (Y.max(axis=1, initial=-np.inf) > by1)
    stats["guard_band_cut"] = int(np.count_nonzero(far))
    if far.any():
        tri, src = _guard_band(tri, src, far, float(bx0), float(bx1), float(by0), float(by1))
    return np.ascontiguousarray(tri), np.ascontiguousarray(src), camv


# ------------------------------------------------------------------ public entry point
def render_raster(
    scene,
    width: int | None = None,
    height: int | None = None,
    visibility: str = "zbuffer",
    progress=None,
    painter_log: int = 0,
):
    """Render ``scene`` (a :class:`Scene` or a TOML path) by scan conversion.

    visibility : ``"zbuffer"`` or ``"painter"``.  Returns a
    :class:`raytrace.film.RenderResult` whose film has the tracer's layout;
    ``result.aovs["object"]`` (H, W) int64 is the visible object (-1: none),
    ``result.aovs["zbuffer"]`` (H, W) float32 the depth buffer (``zbuffer`` visibility
    only: the projected depth, larger nearer, ``1 / h`` in perspective and ``z_v`` in
    parallel projections; 0 where nothing was drawn) and ``result.raster`` a dict of
    counts (triangles, culled, clipped, swaps, splits, ...).  ``painter_log``: keep the
    painter's first ``painter_log`` events in ``result.raster["painter_log"]`` with the
    triangles' objects in ``result.raster["painter_objects"]`` (see
    :func:`raytrace.integrators.painter.painter_order`).
    """
    if visibility not in ("zbuffer", "painter"):
        raise UserError(f"--visibility: expected zbuffer or painter, got {visibility!r}")
    t_start = time.perf_counter()
    scene = with_settings(as_scene(scene), width=width, height=height)
    rs = scene.render
    H, Wd = rs.height, rs.width
    # the film, the depth buffer and the object ids
    check_memory(film_bytes(H, Wd) + H * Wd * 16, f"{scene.path}: {Wd}x{H}")
    geometry = geo_mod.build(scene)
    rg = RasterGeometry(scene, geometry)
    mats, mat_index, texels = pack_materials(scene.materials)
    is_sphere = geometry.kind == geo_mod.KIND_SPHERE
    omat, oflags = pack_objects(scene.objects, mat_index, is_sphere)
    sph = geometry.spheres[:, :4] if len(geometry.spheres) else np.zeros((1, 4))
    lights = pack_lights(scene.lights)
    if len(lights) == 0:
        lights = np.zeros((0, LIGHT_WORDS))
    stats: dict = {}
    t0 = time.perf_counter()
    tri, src, camv = raster_triangles(scene, rg, oflags, stats)
    t1 = time.perf_counter()
    if visibility == "painter":
        tri, src, plog = painter_order(tri, src, Wd, H, stats, log=painter_log)
        if painter_log:
            stats["painter_log"] = plog
            # the object of every polygon id in the log (input triangles, then pieces)
            stats["painter_objects"] = rg.face_obj[stats.pop("painter_sources")]
    t2 = time.perf_counter()
    gcorner = np.zeros((max(1, len(rg.faces)), 3, 6))
    if any(o.shading == "gouraud" for o in scene.objects):
        _gouraud_corners(rg.faces, rg.face_obj, oflags, omat, mats, rg.vertices, rg.normals,
                         rg.face_normals, lights, camv, gcorner)  # fmt: skip
    film = np.zeros((H, Wd, N_CHANNELS), np.float32)
    persp = scene.camera.type == "perspective"
    zbuf = np.full((H, Wd), 0.0 if persp else -np.inf)
    objid = np.full((H, Wd), -1, np.int64)
    bgc = np.asarray(rs.background, np.float32)
    film[..., F_RGB : F_RGB + 3] = bgc
    g = geometry
    face0 = g.face0 if len(g.face0) else np.zeros(1, np.int64)
    uvmode = g.uvmode if len(g.uvmode) else np.zeros(1, np.int32)
    spheres = g.spheres if len(g.spheres) else np.zeros((1, 13))
    amb = np.asarray(rs.ambient, float)
    faces = rg.faces if len(rg.faces) else np.zeros((1, 3), np.int64)
    verts = rg.vertices if len(rg.vertices) else np.zeros((1, 3))
    vn = rg.normals if len(rg.normals) else np.zeros((1, 3))
    fn = rg.face_normals if len(rg.face_normals) else np.zeros((1, 3))
    fobj = rg.face_obj if len(rg.face_obj) else np.zeros(1, np.int64)
    uvs = rg.uvs if len(rg.uvs) else np.zeros((1, 2))
    tri = np.ascontiguousarray(tri, np.float64).reshape(-1, 3, VERTEX_WORDS)
    src = np.ascontiguousarray(src, np.int64)
    _scan_convert(tri, src, Wd, H, visibility == "zbuffer", faces, verts, vn, fn, fobj, oflags,
                  omat, sph, rg.face_sphere if len(rg.face_sphere) else np.zeros(1, np.int64), mats,
                  lights, amb, gcorner, face0, uvmode, uvs, spheres, camv, film,
                  zbuf, objid, texels)  # fmt: skip
    t3 = time.perf_counter()
    if progress is not None:
        progress(H, H)
    stats["scan_converted"] = int(len(tri))
    aovs = dict(film_aovs(film), object=objid)
    if visibility == "zbuffer":
        aovs["zbuffer"] = np.where(objid >= 0, zbuf, 0.0).astype(np.float32)
    timings = {
        "geometry": t0 - t_start,
        "setup": t1 - t0,
        "sort": t2 - t1,
        "trace": t3 - t2,
        "raster": t3 - t2,
    }
    counts = {"camera": 0, "shadow": 0, "reflection": 0, "refraction": 0, "pruned": 0}
    result = RenderResult(
        image=film[..., :3],
        aovs=aovs,
        film=film,
        seconds=t3 - t_start,
        counts=counts,
        spp=1,
        scene=scene,
        timings=timings,
        rays_per_row=np.zeros(H, np.int64),
        raster=dict(stats, visibility=visibility),
    )
    return result
