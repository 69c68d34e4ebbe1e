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

import numpy as np

from ..geometry.limits import COORD_LIMIT, WEIGHT_LIMIT
from .table import fmt, is_coordinate, is_number, number_grid, resolve_file

#: Knot values are bounded like coordinates.
KNOT_LIMIT = COORD_LIMIT
#: Distinct knots must be at least this fraction of the knot vector's extent apart: the
#: curve's derivatives grow as 1 / (knot gap), and the tessellator steps a fixed fraction
#: of the parameter range into the spans (docs/surfaces.md).
KNOT_RESOLUTION = 1e-6


#: Highest B-spline order, and most points of a Bézier curve (whose order is its number of
#: points): the tessellator's Cox-de Boor tables grow with the square of the order.
MAX_ORDER = 16
#: Most control points of one curve (a profile, a spine, a path) and of one surface
#: (``nu * nv``), and most Bézier patches of one object: the cost of tessellating grows
#: with them, and these are far beyond what a scene file is written with.
MAX_CURVE_POINTS = 256
MAX_SURFACE_POINTS = 64 * 64
MAX_PATCHES = 1024


def _points(t, key, dim, min_n=2):
    v = t.raw(key)
    if isinstance(v, list) and len(v) > MAX_CURVE_POINTS:
        raise t.error(key, f"expected at most {MAX_CURVE_POINTS} points, got {len(v)}")
    if not number_grid(v, (None, dim)) or len(v) < min_n:
        shape = "[x, y, z]" if dim == 3 else "[r, z]"
        raise t.error(
            key,
            f"expected a list of at least {min_n} points {shape} of finite numbers, "
            f"each |x| <= {COORD_LIMIT:g}",
        )
    return np.array(v, dtype=float)


def check_order(t, curve: str, n: int, what: str) -> int:
    """The order of a curve of ``n`` control points: ``n`` for a Bézier curve (at most
    :data:`MAX_ORDER` points), else the ``order`` key (default ``min(4, n)``)."""
    if curve == "bezier":
        if n > MAX_ORDER:
            raise t.error(
                "points" if t.has("points") else "profile",
                f"a Bézier {what} has order = number of points, at most {MAX_ORDER}; got "
                f'{n} points (use curve = "bspline")',
            )
        return n
    return t.integer("order", min(4, n), 2, min(n, MAX_ORDER))


def is_weight(x) -> bool:
    """A NURBS weight: a finite number in [1 / WEIGHT_LIMIT, WEIGHT_LIMIT]."""
    return is_number(x) and 1.0 / WEIGHT_LIMIT <= float(x) <= WEIGHT_LIMIT


WEIGHTS_EXPECTED = f"positive finite numbers in [{1 / WEIGHT_LIMIT:g}, {WEIGHT_LIMIT:g}]"


def validate_knots(t, key, n, k):
    """The knot vector under ``key`` for ``n`` control points of order ``k``: a name
    (``"uniform"``, ``"open-uniform"``: :func:`raytrace.geometry.curves.uniform_knots`,
    :func:`~raytrace.geometry.curves.open_uniform_knots`) or a list of numbers (``|x| <=
    KNOT_LIMIT``) that :func:`raytrace.geometry.curves.validate_knots` accepts (imported
    here, when needed), with distinct values at least :data:`KNOT_RESOLUTION` of its extent
    apart.  Returned mapped onto ``[0, 1]`` (an affine change of parameter leaves the curve
    as it is)."""
    from ..geometry.curves import open_uniform_knots, uniform_knots
    from ..geometry.curves import validate_knots as check

    v = t.raw(key)
    if isinstance(v, str):
        named = {"uniform": uniform_knots, "open-uniform": open_uniform_knots}
        if v not in named:
            raise t.error(
                key, f'expected "uniform", "open-uniform" or a list of {n + k} numbers, got {v!r}'
            )
        v = named[v](n, k).tolist()
    if not isinstance(v, list) or not all(is_coordinate(x, KNOT_LIMIT) for x in v):
        raise t.error(
            key,
            f'expected "uniform", "open-uniform" or a list of {n + k} finite numbers, each '
            f"|x| <= {KNOT_LIMIT:g}",
        )
    try:
        knots = check(np.array(v, dtype=float), n, k)
    except (ValueError, TypeError) as e:
        raise t.error(key, str(e)) from None
    extent = float(knots[-1] - knots[0])
    gaps = np.diff(knots)
    close = (gaps > 0) & (gaps < KNOT_RESOLUTION * extent)
    if close.any():
        j = int(np.argmax(close))
        raise t.error(
            key,
            f"knots[{j}] and knots[{j + 1}] are {gaps[j]:.3g} apart, less than "
            f"{KNOT_RESOLUTION:g} of the knot vector's extent ({extent:.3g}); make them "
            "equal or move them apart",
        )
    return check((knots - knots[0]) / extent, n, k)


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
        check_order(t, curve, n, what)
    else:
        k = check_order(t, curve, n, what)
        params["k"] = k
        if t.has("knots"):
            params["knots"] = validate_knots(t, "knots", n, k)
    if t.has("weights"):
        w = t.raw("weights")
        if not isinstance(w, list) or len(w) != n or not all(is_weight(x) for x in w):
            raise t.error("weights", f"expected {n} {WEIGHTS_EXPECTED} (one per point)")
        params["weights"] = np.array(w, float)
    return params


def _tolerance(t):
    return t.coordinate("tolerance", None, lo=0.0, lo_open=True) if t.has("tolerance") else None


def parse_bezier_patches(t, base):
    if t.has("file") == t.has("patches"):
        raise t.error(
            "file", "give either file (a .bpt patch table) or patches (inline), exactly one"
        )
    if t.has("file"):
        f = t.string("file")
        p = resolve_file(t, "file", base, f, "patch file")
        from ..geometry.bezier import load_bpt

        try:
            patches = load_bpt(p, MAX_PATCHES)
        except UnicodeDecodeError:
            raise t.error("file", f"{p}: not a patch table (it is not UTF-8 text)") from None
        except (ValueError, OSError, OverflowError, MemoryError) as e:
            raise t.error("file", f"{p}: {e}") from None
        if not (np.all(np.isfinite(patches)) and np.max(np.abs(patches)) <= COORD_LIMIT):
            raise t.error(
                "file",
                f"{p}: expected finite control points, each |x| <= {COORD_LIMIT:g}",
            )
        source = p
    else:
        raw = t.raw("patches")
        if isinstance(raw, list) and len(raw) > MAX_PATCHES:
            raise t.error("patches", f"expected at most {MAX_PATCHES} patches, got {len(raw)}")
        if not number_grid(raw, (None, 4, 4, 3)):
            raise t.error(
                "patches",
                "expected a list of bicubic patches, each 4 rows of 4 points [x, y, z] "
                f"(finite numbers, each |x| <= {COORD_LIMIT:g})",
            )
        patches = np.array(raw, dtype=float)
        source = None
    return {"patches": patches, "source": source, "tolerance": _tolerance(t)}


def parse_bspline_surface(t, base):
    v = t.raw("points")
    if isinstance(v, list) and sum(len(r) if isinstance(r, list) else 1 for r in v) > (
        MAX_SURFACE_POINTS
    ):
        raise t.error("points", f"expected at most {MAX_SURFACE_POINTS} control points")
    if not number_grid(v, (None, None, 3)) or len({len(row) for row in v}) != 1:
        net = None
    else:
        net = np.array(v, dtype=float)
    if net is None or min(net.shape[:2]) < 2:
        raise t.error(
            "points",
            "expected a grid of control points: nu rows, each of nv points [x, y, z] "
            f"(nu, nv >= 2; finite numbers, each |x| <= {COORD_LIMIT:g})",
        )
    nu, nv = net.shape[:2]
    if nu * nv > MAX_SURFACE_POINTS:
        raise t.error(
            "points", f"expected at most {MAX_SURFACE_POINTS} control points, got {nu} x {nv}"
        )
    order = t.raw("order", [min(4, nu), min(4, nv)])
    if (
        not isinstance(order, list)
        or len(order) != 2
        or not all(isinstance(k, int) and not isinstance(k, bool) for k in order)
        or not (2 <= order[0] <= min(nu, MAX_ORDER) and 2 <= order[1] <= min(nv, MAX_ORDER))
    ):
        raise t.error(
            "order",
            f"expected [ku, kv] with 2 <= ku <= {min(nu, MAX_ORDER)} and "
            f"2 <= kv <= {min(nv, MAX_ORDER)}, got {fmt(order)}",
        )
    knots = {}
    for key, n, k in (("knots_u", nu, order[0]), ("knots_v", nv, order[1])):
        knots[key] = validate_knots(t, key, n, k) if t.has(key) else None
    weights = None
    if t.has("weights"):
        w = t.raw("weights")
        if not (
            number_grid(w, (nu, nv), WEIGHT_LIMIT) and all(is_weight(x) for row in w for x in row)
        ):
            raise t.error("weights", f"expected {nu} rows of {nv} {WEIGHTS_EXPECTED}")
        weights = np.array(w, dtype=float)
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
        "radius": t.coordinate("radius", lo=0.0, lo_open=True),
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
