"""Scene keys of the curved-surface objects, validated into ``obj.params`` (plain data:
arrays, numbers, strings, paths; ``tolerance`` as given or None).  They are tessellated by
:mod:`raytrace.geometry.curved` when the scene's geometry is built (``docs/surfaces.md``).

==================  ==========================================================================
type                keys
==================  ==========================================================================
bezier_patches      ``file`` (a patch table, the Utah teapot's ``.bpt`` format, relative to the
                    scene) or ``patches`` (inline: a list of patches, each 4 rows of 4 points)
bspline_surface     ``points`` (rows of [x, y, z]: ``nu`` rows of ``nv``), ``order = [ku, kv]``
                    (default 4, 4 or less), optional ``knots_u``, ``knots_v``, ``weights``
lathe               ``profile`` ([[r, z], ...]), ``curve = "bezier" | "bspline"``, ``order``,
                    ``knots``, ``weights``, ``angle`` (degrees, default 360)
sweep               ``points`` (the spine, [[x, y, z], ...]), ``curve``, ``order``, ``knots``,
                    ``radius``, ``caps`` (default false)
==================  ==========================================================================

All take ``tolerance``: the largest distance between the surface and its triangles, in
world units (default: 1/1000 of the control points' bounding-box diagonal after the
object's transform).  They default to ``shading = "phong"`` with normals from the
surface's analytic partial derivatives.
"""

from __future__ import annotations

import math

import numpy as np


def _numbers(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def _points(t, key, dim, min_n=2):
    v = t.raw(key)
    ok = (
        isinstance(v, list)
        and len(v) >= min_n
        and all(isinstance(p, list) and len(p) == dim and all(_numbers(x) for x in p) for p in v)
    )
    if not ok:
        shape = "[x, y, z]" if dim == 3 else "[r, z]"
        raise t.error(key, f"expected a list of at least {min_n} points {shape}")
    return np.array(v, dtype=float)


def _validate_knots(t, key, n, k):
    """The knot vector under ``key`` for ``n`` control points of order ``k``, validated by
    :func:`raytrace.geometry.curves.validate_knots` (imported here, when needed)."""
    from ..geometry.curves import validate_knots

    try:
        return validate_knots(t.raw(key), n, k)
    except (ValueError, TypeError) as e:
        raise t.error(key, str(e)) from None


def _curve_keys(t, n, what):
    """curve / order / knots / weights of a control polygon with n points."""
    curve = t.string("curve", "bspline", ("bezier", "bspline"))
    params = {"kind": curve, "k": None, "knots": None, "weights": None}
    if curve == "bezier":
        if t.has("order") or t.has("knots"):
            raise t.error(
                "order" if t.has("order") else "knots",
                f'a Bézier {what} has order = number of points ({n}); use curve = "bspline"',
            )
    else:
        k = t.integer("order", min(4, n), 2, n)
        params["k"] = k
        if t.has("knots"):
            params["knots"] = _validate_knots(t, "knots", n, k)
    if t.has("weights"):
        w = t.raw("weights")
        if not isinstance(w, list) or len(w) != n or not all(_numbers(x) and x > 0 for x in w):
            raise t.error("weights", f"expected {n} positive numbers (one per point)")
        params["weights"] = np.array(w, float)
    return params


def _tolerance(t):
    return t.number("tolerance", None, lo=0.0, lo_open=True) if t.has("tolerance") else None


def parse_bezier_patches(t, base):
    if t.has("file") == t.has("patches"):
        raise t.error(
            "file", "give either file (a .bpt patch table) or patches (inline), exactly one"
        )
    if t.has("file"):
        f = t.string("file")
        p = (base / f).resolve()
        if not p.is_file():
            raise t.error("file", f'patch file "{f}" not found (looked for {p})')
        from ..geometry.bezier import load_bpt

        try:
            patches = load_bpt(p)
        except (ValueError, OSError) as e:
            raise t.error("file", f"{p}: {e}") from None
        source = p
    else:
        raw = t.raw("patches")
        try:
            patches = np.array(raw, dtype=float)
        except (ValueError, TypeError):
            patches = None
        if (
            patches is None
            or patches.ndim != 4
            or patches.shape[1:] != (4, 4, 3)
            or not np.all(np.isfinite(patches))
        ):
            raise t.error(
                "patches", "expected a list of bicubic patches, each 4 rows of 4 points [x, y, z]"
            )
        source = None
    return {"patches": patches, "source": source, "tolerance": _tolerance(t)}


def parse_bspline_surface(t, base):
    v = t.raw("points")
    try:
        net = np.array(v, dtype=float)
    except (ValueError, TypeError):
        net = None
    if (
        net is None
        or net.ndim != 3
        or net.shape[2] != 3
        or min(net.shape[:2]) < 2
        or not np.all(np.isfinite(net))
    ):
        raise t.error(
            "points",
            "expected a grid of control points: nu rows, each of nv points [x, y, z] (nu, nv >= 2)",
        )
    nu, nv = net.shape[:2]
    order = t.raw("order", [min(4, nu), min(4, nv)])
    if (
        not isinstance(order, list)
        or len(order) != 2
        or not all(isinstance(k, int) and not isinstance(k, bool) for k in order)
        or not (2 <= order[0] <= nu and 2 <= order[1] <= nv)
    ):
        raise t.error(
            "order", f"expected [ku, kv] with 2 <= ku <= {nu} and 2 <= kv <= {nv}, got {order!r}"
        )
    knots = {}
    for key, n, k in (("knots_u", nu, order[0]), ("knots_v", nv, order[1])):
        knots[key] = _validate_knots(t, key, n, k) if t.has(key) else None
    weights = None
    if t.has("weights"):
        try:
            weights = np.array(t.raw("weights"), dtype=float)
        except (ValueError, TypeError):
            weights = None
        if weights is None or weights.shape != (nu, nv) or not np.all(weights > 0):
            raise t.error("weights", f"expected {nu} rows of {nv} positive numbers")
    return {
        "ctrl": net,
        "ku": order[0],
        "kv": order[1],
        **knots,
        "weights": weights,
        "tolerance": _tolerance(t),
    }


def parse_lathe(t, base):
    prof = _points(t, "profile", 2)
    if np.any(prof[:, 0] < 0):
        raise t.error("profile", "expected r >= 0 for every profile point [r, z]")
    params = _curve_keys(t, len(prof), "profile")
    angle = t.number("angle", 360.0, lo=0.0, lo_open=True, hi=360.0)
    return {"profile": prof, **params, "angle": angle, "tolerance": _tolerance(t)}


def parse_sweep(t, base):
    path = _points(t, "points", 3)
    params = _curve_keys(t, len(path), "spine")
    if params["weights"] is not None:
        raise t.error("weights", "a sweep path is not rational; remove weights")
    return {
        "spine": path,
        **params,
        "radius": t.number("radius", lo=0.0, lo_open=True),
        "caps": t.boolean("caps", False),
        "tolerance": _tolerance(t),
    }


#: type -> (keys, parser); merged into the loader's object types.
CURVED_OBJECTS = {
    "bezier_patches": ({"file", "patches", "tolerance"}, parse_bezier_patches),
    "bspline_surface": (
        {"points", "order", "knots_u", "knots_v", "weights", "tolerance"},
        parse_bspline_surface,
    ),
    "lathe": ({"profile", "curve", "order", "knots", "weights", "angle", "tolerance"}, parse_lathe),
    "sweep": ({"points", "curve", "order", "knots", "radius", "caps", "tolerance"}, parse_sweep),
}
