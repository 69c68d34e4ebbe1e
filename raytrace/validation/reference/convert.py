"""Scene model -> Mitsuba 3 scene dictionary (for ``mi.load_dict``), exactly.

Everything is handed over as our tracer sees it, never re-derived:

* meshes are the very triangles of :func:`raytrace.geometry.build` (world space), built
  as ``mi.Mesh`` objects from the arrays; flat-shaded objects get no vertex normals (so
  Mitsuba shades with the face normal ``cross(p1 - p0, p2 - p0)``, as we do), phong /
  gouraud objects get our vertex normals; our uvs when the mesh has them (otherwise
  both renderers use the barycentrics as uv); Gouraud meshes are named to the integrator
  (its ``gouraud`` property), which evaluates their direct light at the vertices;
* spheres (one ``sphere``, or each of a ``spheres`` set) are Mitsuba's exact ``sphere``
  with ``to_world = T(c) R s`` (R the same rotation our uv mapping uses), with
  ``flip_normals`` for a negative radius (only the inside visible);
* cameras are a Mitsuba sensor whose ``to_world`` maps its canonical frustum (or, for
  parallel projections, its canonical ray slab) onto our view window, so every film
  position gets the ray our ``camera_ray`` makes for it.  Perspective: a 90 degree
  (vertical) ``perspective`` whose ``to_world`` columns are the window's half extents
  and centre (this covers ``fov`` cameras and the asymmetric view-plane form).
  Orthographic / oblique: an ``orthographic`` sensor with a sheared ``to_world``;
* lights map to ``point`` (``intensity`` W/sr), ``directional`` (``irradiance``) and
  ``spot`` (``cutoff_angle`` / ``beam_width`` in degrees, Mitsuba's linear falloff,
  which our tracer implements); lights whose attenuation is not ``1 / r^2`` are named to
  the integrator with their ``a0, a1, a2`` (its ``attenuation`` property), which
  multiplies Mitsuba's ``1 / r^2`` back and divides by ``a0 + a1 r + a2 r^2``;
* every material becomes our own ``raytrace_whitted`` BSDF (see :mod:`.bsdf`), whose
  diffuse texture is Mitsuba's ``checkerboard`` with ``to_uv = scale(s)`` for checkers,
  and for image textures Mitsuba's ``bitmap`` (bilinear, repeat, float32) holding our own
  decoded linear texels (``raw``: no second sRGB decoding) bottom row first, so that its
  uv lookup (rows from v = 0) is ours; ``to_uv = scale(s)``.  An image 1 texel wide or
  high (Mitsuba resamples those to 2) is handed over tiled twice along that axis with
  its uv halved there, which is the same repeated bilinear lookup.

What cannot be expressed exactly raises :class:`raytrace.errors.UserError` naming the
scene and the feature.
"""

from __future__ import annotations

import numpy as np

from ... import config
from ...camera import mitsuba_clip_range, mitsuba_parallel_to_world
from ...errors import UserError
from ...geometry import KIND_SPHERE, is_closed
from ...scene.model import Checker, ImageTexture
from ...shading.layout import material_params
from .names import BSDF_NAME


def _rgb(c):
    return {"type": "rgb", "value": [float(x) for x in c]}


def image_dict(tex, filter_type: str = "bilinear") -> dict:
    """Our :class:`raytrace.scene.model.ImageTexture` as a Mitsuba ``bitmap`` texture with
    the very texels our kernels read (see the module docstring); ``filter_type`` only for
    tests (``"nearest"``, a negative control)."""
    import mitsuba as mi

    t = np.asarray(tex.texels, np.float32)
    su = sv = 1.0
    if t.shape[1] < 2:
        t, su = np.concatenate([t, t], axis=1), 0.5
    if t.shape[0] < 2:
        t, sv = np.concatenate([t, t], axis=0), 0.5
    bitmap = mi.Bitmap(np.ascontiguousarray(t), mi.Bitmap.PixelFormat.RGB)
    return {
        "type": "bitmap",
        "bitmap": bitmap,
        "raw": True,
        "filter_type": filter_type,
        "wrap_mode": "repeat",
        "format": "variant",
        "to_uv": mi.ScalarTransform3f().scale([tex.scale * su, tex.scale * sv]),
    }


def material_dict(m) -> dict:
    """Our material as the ``raytrace_whitted`` BSDF: the parameters of
    :func:`raytrace.shading.layout.material_params` (the model's own field names), with a
    Mitsuba ``checkerboard`` or ``bitmap`` texture as ``diffuse`` for textured materials."""
    d = {"type": BSDF_NAME}
    for k, v in material_params(m).items():
        if v is not None:
            d[k] = v
    tex = m.texture
    if isinstance(tex, Checker):
        import mitsuba as mi

        d["diffuse"] = {
            "type": "checkerboard",
            "color0": _rgb(tex.color0),
            "color1": _rgb(tex.color1),
            "to_uv": mi.ScalarTransform3f().scale(tex.scale),
        }
    elif isinstance(tex, ImageTexture):
        d["diffuse"] = image_dict(tex)
    return d


def camera_dict(
    cam, width: int, height: int, spp: int, seed: int = 0, scene_name: str = "scene", bounds=None
) -> dict:
    """The Mitsuba sensor whose rays are our ``camera.camera_ray`` for the same film
    position, clipped to nothing of a scene inside ``bounds`` ((lo, hi) or None:
    :func:`raytrace.camera.mitsuba_clip_range`)."""
    import mitsuba as mi

    xmin, xmax, ymin, ymax = cam.window
    cx, cy = (xmin + xmax) / 2, (ymin + ymax) / 2
    wx, wy = xmax - xmin, ymax - ymin
    right, up, fwd = (np.asarray(v, float) for v in (cam.right, cam.true_up, cam.forward))
    aspect = width / height
    film = {
        "type": "hdrfilm",
        "width": int(width),
        "height": int(height),
        "rfilter": {"type": "box"},
        "pixel_format": "rgb",
        "component_format": "float32",
    }
    sampler = {"type": "independent", "sample_count": int(spp), "seed": int(seed)}
    near, far = mitsuba_clip_range(cam, bounds)
    if cam.type == "perspective":
        # Mitsuba's perspective sensor allows no scale in to_world: a rotation to our
        # viewing frame, the vertical fov of the window, and the window's off-centre
        # part as principal point offset (measured: offset_x shifts the image centre
        # right by offset_x film widths, offset_y shifts it down by offset_y heights).
        dp = cam.z_prp - cam.z_vp
        if abs((wx / wy) / aspect - 1.0) > 1e-6:
            raise UserError(
                f"{scene_name}: camera.window: aspect {wx / wy:.6g} differs from the film's "
                f"{width}x{height} ({aspect:.6g}): non-square pixels have no exact Mitsuba sensor"
            )
        eye = np.asarray(cam.position, float) + cam.z_prp * (-fwd)
        fov = float(np.degrees(2.0 * np.arctan((wy / 2) / dp)))
        to_world = mi.ScalarTransform4f().look_at(
            origin=eye.tolist(), target=(eye + fwd).tolist(), up=up.tolist()
        )
        return {
            "type": "perspective",
            "fov": fov,
            "fov_axis": "y",
            "near_clip": near,
            "far_clip": far,
            "principal_point_offset_x": float(cx / wx),
            "principal_point_offset_y": float(-cy / wy),
            "to_world": to_world,
            "film": film,
            "sampler": sampler,
        }
    m = mitsuba_parallel_to_world(cam, aspect)
    return {
        "type": "orthographic",
        "near_clip": near,
        "far_clip": far,
        "to_world": mi.ScalarTransform4f(m),
        "film": film,
        "sampler": sampler,
    }


def _mesh(name, md, phong: bool, bsdf):
    import mitsuba as mi

    has_uv = md.uvs is not None
    props = mi.Properties()
    props["bsdf"] = bsdf
    mesh = mi.Mesh(name, len(md.vertices), len(md.faces), props, bool(phong), has_uv)
    p = mi.traverse(mesh)
    p["vertex_positions"] = np.ascontiguousarray(md.vertices, np.float32).ravel()
    p["faces"] = np.ascontiguousarray(md.faces, np.uint32).ravel()
    if phong:
        p["vertex_normals"] = np.ascontiguousarray(md.normals, np.float32).ravel()
    if has_uv:
        p["vertex_texcoords"] = np.ascontiguousarray(md.uvs, np.float32).ravel()
    p.update()
    return mesh


def has_gouraud(scene) -> bool:
    """True when some object has ``shading = "gouraud"``: only the scalar_rgb path of the
    integrator renders those (see :mod:`.integrator`), so the reference uses scalar_rgb."""
    return any(obj.shading == "gouraud" for obj in scene.objects)


def unsupported(scene) -> str | None:
    """Why Mitsuba cannot render this scene as we do (None when it can), from the scene
    alone; :func:`to_mitsuba_dict` also refuses what needs the geometry to decide
    (``cull_backfaces`` on an open mesh).

    Refused: ``cull_backfaces`` on a dielectric (rays inside it would pass its back faces;
    Mitsuba does not cull).  Gouraud shading is *not* refused: the converter gives Gouraud
    meshes our vertex normals and names them to the integrator, whose scalar_rgb path
    evaluates the direct light at the vertices and interpolates it as our tracer does
    (the llvm path refuses them, so references of such scenes are rendered with
    scalar_rgb)."""
    for i, obj in enumerate(scene.objects):
        if obj.cull_backfaces and scene.materials[obj.material].is_dielectric:
            return (
                f"objects[{i}] ({obj.name}): cull_backfaces on a dielectric "
                "(rays inside it would pass its back faces) has no exact Mitsuba equivalent"
            )
    return None


def to_mitsuba_dict(scene, geometry, width: int, height: int, spp: int = 16, seed: int = 0) -> dict:
    """A ``mi.load_dict`` dictionary for ``scene`` (the :class:`raytrace.scene.Scene`) with
    ``geometry = raytrace.geometry.build(scene)``, rendered at ``width x height``.

    The camera window must already be fitted to ``width / height`` (as ``render`` does).
    Needs a Mitsuba variant set and the plugins registered (:func:`.integrator.register`).
    """
    import mitsuba as mi

    from .integrator import register

    register()
    name = scene.path.name
    rs = scene.render
    d = {
        "type": "scene",
        "integrator": {
            "type": "raytrace_whitted_integrator",
            "max_depth": int(rs.max_depth),
            "background": [float(x) for x in rs.background],
            "ambient": [float(x) for x in rs.ambient],
            "offset_unit": config.offset_unit(geometry.extent()),  # as the tracer's
        },
        "sensor": camera_dict(scene.camera, width, height, spp, seed, name, geometry.bounds()),
    }
    bsdfs = {}
    for mname, m in scene.materials.items():
        bsdfs[mname] = mi.load_dict(material_dict(m))
    reason = unsupported(scene)
    if reason:
        raise UserError(f"{name}: {reason}")
    gouraud = []  # shape ids of the Gouraud meshes, for the integrator
    for i, obj in enumerate(scene.objects):
        key = f"obj{i:04d}"
        if obj.cull_backfaces:
            if geometry.kind[i] != KIND_SPHERE and not is_closed(geometry.mesh(i).faces):
                raise UserError(
                    f"{name}: objects[{i}] ({obj.name}): cull_backfaces on an open mesh "
                    "has no exact Mitsuba equivalent (Mitsuba does not cull back faces)"
                )
        if geometry.kind[i] == KIND_SPHERE:
            r0, n = int(geometry.face0[i]), int(geometry.nprims[i])
            for k, s in enumerate(geometry.spheres[r0 : r0 + n]):
                rot = s[4:].reshape(3, 3).T  # world-from-object
                t = np.eye(4)
                t[:3, :3] = rot * abs(s[3])
                t[:3, 3] = s[:3]
                d[key if n == 1 else f"{key}_{k:07d}"] = {
                    "type": "sphere",
                    "to_world": mi.ScalarTransform4f(t),
                    "flip_normals": bool(s[3] < 0),  # only the inside visible
                    "bsdf": bsdfs[obj.material],
                }
        else:
            md = geometry.mesh(i)
            if len(md.faces) == 0:
                continue
            d[key] = _mesh(key, md, obj.shading in ("phong", "gouraud"), bsdfs[obj.material])
            if obj.shading == "gouraud":
                gouraud.append(key)
    attenuation = []  # "id:a0:a1:a2" of the lights not falling off as 1 / r^2
    for k, lt in enumerate(scene.lights):
        key = f"light{k:03d}"
        if not lt.inverse_square:
            attenuation.append(":".join([key, *(repr(float(a)) for a in lt.attenuation)]))
        if lt.type == "point":
            d[key] = {
                "type": "point",
                "position": [float(x) for x in lt.position],
                "intensity": _rgb(lt.intensity),
            }
        elif lt.type == "directional":
            d[key] = {
                "type": "directional",
                "direction": [float(x) for x in lt.direction],
                "irradiance": _rgb(lt.irradiance),
            }
        elif lt.type == "spot":
            axis = np.subtract(lt.look_at, lt.position)
            axis = axis / np.linalg.norm(axis)
            up = np.array([0.0, 1.0, 0.0]) if abs(axis[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
            d[key] = {
                "type": "spot",
                "intensity": _rgb(lt.intensity),
                "cutoff_angle": float(lt.cutoff_angle),
                "beam_width": float(lt.beam_width),
                "to_world": mi.ScalarTransform4f().look_at(
                    origin=[float(x) for x in lt.position],
                    target=[float(x) for x in lt.look_at],
                    up=up.tolist(),
                ),
            }
        else:
            raise UserError(
                f"{name}: lights[{k}]: light type {lt.type!r} has no Mitsuba equivalent"
            )
    if gouraud:
        d["integrator"]["gouraud"] = ",".join(gouraud)
        # Gouraud vertices see the eye along the rays of a parallel camera
        d["integrator"]["parallel_camera"] = scene.camera.type != "perspective"
    if attenuation:
        d["integrator"]["attenuation"] = ",".join(attenuation)
    if not scene.lights:
        pass  # ambient and background only: the integrator handles no emitters
    return d
