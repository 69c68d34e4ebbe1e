"""A quick look at any mesh file: a scene built around it (``load_scene("model.obj")``,
``raytrace render model.obj``; ``raytrace convert model.obj`` writes it out as TOML).

The scene, in the schema of our TOML files (then validated by
:func:`raytrace.scene.scene_from_dict`, like every other format), for a mesh whose
bounding box has centre ``c`` and half-diagonal ``r`` (its bounding sphere), y up:

* ``[render]``: 512 x 512, 4 samples per pixel, background :data:`BACKGROUND`, no ambient
  light.
* ``[camera]``: perspective, ``fov = 40``, looking at ``c`` from a three-quarter view:
  azimuth 45 degrees (from +z towards +x) and elevation 30 degrees, at the distance
  ``1.1 r / sin(fov / 2)`` where the bounding sphere fills 1/1.1 of the image's height.
* three directional lights (key, fill, back; :data:`LIGHTS`) shining towards ``c`` from
  an azimuth relative to the camera's and an elevation, each of irradiance E whatever
  the model's size: key 3, fill 1 (a 3:1 key-to-fill ratio), back 2 W/m^2.  (Point
  lights at ``6 r`` of intensity ``E (6 r)^2``, as before, went past the intensity bound
  for a model 10^4 wide.)  A Lambertian albedo of 0.6 facing the key then has
  radiance 0.6 / pi * 3 = 0.57 (0.88 after the sRGB transfer), one facing only the fill
  0.19 (0.48).
* a ground plane just under the model (``0.001 r`` below its lowest point), ``40 r`` wide,
  a soft checker of 0.30 / 0.24 with cells ``r / 2`` wide.
* the model: one ``mesh`` object per face group with the file's own materials (MTL,
  glTF), or :data:`raytrace.scene.mtl.DEFAULT_MATERIAL`; ``shading = "phong"`` where the
  file has vertex normals, flat where it has none.

Missing MTL libraries or materials are warnings here (the default material stands in),
not errors as in a TOML scene.
"""

from __future__ import annotations

import hashlib
import math
import os
from pathlib import Path

import numpy as np

from ..errors import SceneError
from ..geometry import shapes
from ..geometry.limits import COORD_LIMIT
from .load import scene_from_dict
from .model import Scene
from .mtl import DEFAULT_MATERIAL, MaterialReader

SIZE = 512
SPP = 4
FOV = 40.0
#: The camera's direction from the model's centre: azimuth (degrees from +z towards +x)
#: and elevation (degrees above the horizontal plane).
AZIMUTH, ELEVATION = 45.0, 30.0
#: The camera's distance: the bounding sphere's radius over sin(fov / 2), times this.
MARGIN = 1.1
#: name: (azimuth relative to the camera's, elevation, irradiance E at the centre, W/m^2)
LIGHTS = {
    "key": (-45.0, 45.0, 3.0),
    "fill": (60.0, 15.0, 1.0),
    "back": (180.0, 50.0, 2.0),
}
BACKGROUND = 0.05
GROUND = {"colors": [0.30, 0.24], "cell": 0.5, "size": 40.0, "gap": 1e-3}


def _direction(azimuth: float, elevation: float) -> np.ndarray:
    a, e = math.radians(azimuth), math.radians(elevation)
    return np.array([math.cos(e) * math.sin(a), math.sin(e), math.cos(e) * math.cos(a)])


def quicklook_dict(path, folder=None, reader: MaterialReader | None = None):
    """``(scene dict, MeshMaterials)``: the quick-look scene of mesh file ``path``.

    File names in the dict (the mesh's, textures') are absolute, or relative to ``folder``
    when given (where ``raytrace convert`` writes the TOML).  SceneError when the mesh
    cannot be read."""
    path = Path(path).absolute()
    reader = reader or MaterialReader(strict=False)
    try:
        mm = reader.read(path)
        mf = shapes.read_mesh_file(path)
    except ValueError as e:
        raise SceneError(str(path), "", str(e)) from None
    lo, hi = mf.vertices.min(axis=0), mf.vertices.max(axis=0)
    with np.errstate(all="ignore"):  # (1e300 coordinates: inf, refused below by the limit)
        c = (lo + hi) / 2
        r = float(np.linalg.norm(hi - lo)) / 2
    if not r > 0:
        raise SceneError(str(path), "", "the mesh has no extent (all its vertices coincide)")

    def ref(p) -> str:
        return os.path.relpath(p, folder) if folder is not None else str(p)

    def point(x) -> list:
        return [float(v) for v in x]

    eye = c + _direction(AZIMUTH, ELEVATION) * MARGIN * r / math.sin(math.radians(FOV) / 2)
    # directional: the irradiance E whatever the model's size (point lights at 6 r of
    # intensity E (6 r)^2 went past the intensity bound for a model 10^4 wide)
    lights = [
        {"type": "directional", "direction": point(-_direction(AZIMUTH + az, el)), "irradiance": e}
        for az, el, e in LIGHTS.values()
    ]
    size = GROUND["size"] * r
    materials = {
        "ground": {
            "checker": {
                "colors": GROUND["colors"],
                "scale": GROUND["size"] / (2 * GROUND["cell"]),  # cells r / 2 wide
            }
        }
    }
    objects = [
        {
            "type": "rectangle",
            "name": "ground",
            "material": "ground",
            "transform": [
                {"rotate_x": -90.0},
                {"scale": size / 2},
                {"translate": point([c[0], lo[1] - GROUND["gap"] * r, c[2]])},
            ],
        }
    ]
    prefix = path.name
    for g in mf.groups:
        name = mm.name(g, prefix)
        m = dict(mm.materials.get(g, DEFAULT_MATERIAL))
        if "texture" in m:
            m["texture"] = {**m["texture"], "file": ref(m["texture"]["file"])}
        materials[name] = m
        v0, v1, _, _ = mf.span(g)
        smooth = mf.normals is not None and bool(np.all(np.isfinite(mf.normals[v0:v1])))
        o = {"type": "mesh", "name": name, "file": ref(path), "material": name}
        if mm.own:
            o["file_material"] = g
        if smooth:
            o["shading"] = "phong"
        objects.append(o)
    far = max(float(np.max(np.abs(eye))), float(np.max(np.abs(c))) + GROUND["size"] * r)
    if far > COORD_LIMIT:  # said of the mesh, not of a camera the user never wrote
        raise SceneError(
            str(path), "", f"the mesh is too large for a quick look: it spans {2 * r:.3g} "
            f"around {point(c)}, and its camera and ground would reach coordinates of "
            f"{far:.3g}, beyond the limit {COORD_LIMIT:g}; write a scene for it instead"
        )  # fmt: skip
    data = {
        "render": {"width": SIZE, "height": SIZE, "spp": SPP, "background": BACKGROUND},
        "camera": {
            "type": "perspective",
            "position": point(eye),
            "look_at": point(c),
            "fov": FOV,
        },
        "materials": materials,
        "lights": lights,
        "objects": objects,
    }
    return data, mm


def load_quicklook(path) -> Scene:
    """The quick-look scene of mesh file ``path`` (see the module docstring), validated;
    its ``sha256`` is the mesh file's."""
    path = Path(path)
    data, mm = quicklook_dict(path)
    digest = hashlib.sha256(shapes.read_mesh_bytes(path)).hexdigest()
    return scene_from_quicklook(data, mm, path, digest)


def scene_from_quicklook(data: dict, mm, path, sha256: str = "") -> Scene:
    """:func:`scene_from_dict` of a quick-look dict; an error in one of the file's
    materials names the MTL line (or glTF material) it comes from."""
    try:
        return scene_from_dict(data, path, sha256)
    except SceneError as e:
        for g in mm.groups:
            name = mm.name(g, Path(mm.path).name)
            located = mm.locate(e, g, name)
            if located is not e:
                raise located from None
        raise
