"""Tessellation of a scene's curved objects (``bezier_patches``, ``bspline_surface``,
``lathe``, ``sweep``).

:mod:`raytrace.scene.curved` validates the objects' keys into ``obj.params``; here the
world-space tolerance (the user's, or the default: 1/1000 of the diagonal of the control
points' bounding box after the object's transform) becomes an object-space one and the
builders of :mod:`~raytrace.geometry.bezier`, :mod:`~raytrace.geometry.tensor`,
:mod:`~raytrace.geometry.lathe` and :mod:`~raytrace.geometry.sweep` are called.  See
``docs/surfaces.md``.
"""

from __future__ import annotations

import math

import numpy as np

from raytrace import transform as tf
from raytrace.errors import SceneError
from raytrace.geometry.bezier import bezier_patches
from raytrace.geometry.lathe import lathe
from raytrace.geometry.sweep import sweep
from raytrace.geometry.tensor import bspline_surface

__all__ = ["DEFAULT_RELATIVE_TOLERANCE", "object_tolerance", "tessellate"]

#: Default tolerance, as a fraction of the diagonal of the control points' world bounding box.
DEFAULT_RELATIVE_TOLERANCE = 1e-3


def object_tolerance(obj, ctrl_points: np.ndarray) -> float:
    """Tolerance in object space for the user's world-space tolerance (or the default).

    The world tolerance is divided by the transform's largest stretch (its largest singular
    value), so that a mesh within it in object space is within it in world space.
    """
    m = obj.transform
    stretch = float(np.linalg.svd(m[:3, :3], compute_uv=False)[0])
    tol = obj.params.get("tolerance")
    if tol is None:
        world = tf.apply_points(m, ctrl_points.reshape(-1, 3))
        diag = float(np.linalg.norm(world.max(axis=0) - world.min(axis=0)))
        tol = DEFAULT_RELATIVE_TOLERANCE * max(diag, 1e-9)
    return tol / stretch


def _lathe_reference_points(profile: np.ndarray) -> np.ndarray:
    """The points whose world bounding box sets a lathe's default tolerance: each profile
    point ``(r, z)`` as ``(r, 0, z)`` and ``(-r, r, z)``."""
    zeros = np.zeros(len(profile))
    return np.concatenate(
        [
            np.stack([profile[:, 0], zeros, profile[:, 1]], 1),
            np.stack([-profile[:, 0], profile[:, 0], profile[:, 1]], 1),
        ]
    )


def tessellate(obj, scene_file: str = "scene"):
    """``(V, F, None, N)`` in object space for a curved object.

    A builder's ``ValueError`` (e.g. a tolerance too small for float64) becomes a
    :class:`~raytrace.errors.SceneError` naming ``scene_file`` and ``objects[i]``.
    """
    p = obj.params
    try:
        if obj.type == "bezier_patches":
            v, f, n = bezier_patches(p["patches"], tolerance=object_tolerance(obj, p["patches"]))
        elif obj.type == "bspline_surface":
            v, f, n = bspline_surface(
                p["ctrl"],
                p["ku"],
                p["kv"],
                p["knots_u"],
                p["knots_v"],
                p["weights"],
                tolerance=object_tolerance(obj, p["ctrl"]),
            )
        elif obj.type == "lathe":
            prof = p["profile"]
            v, f, n = lathe(
                prof,
                kind=p["kind"],
                k=p["k"],
                knots=p["knots"],
                tolerance=object_tolerance(obj, _lathe_reference_points(prof)),
                weights=p["weights"],
                angle=math.radians(p["angle"]),
            )
        else:
            v, f, n = sweep(
                p["spine"],
                kind=p["kind"],
                k=p["k"],
                knots=p["knots"],
                radius=p["radius"],
                tolerance=object_tolerance(obj, p["spine"]),
                caps=p["caps"],
            )
    except ValueError as e:
        key = f"objects[{obj.index}]"
        if "tolerance" in str(e) and p.get("tolerance") is not None:
            key += ".tolerance"
        raise SceneError(scene_file, key, str(e)) from None
    return v, f, None, n
