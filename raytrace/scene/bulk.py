"""Bulk primitives: many spheres, triangles or cones in one scene object, as arrays.

==========  ===============================================================================
type        keys
==========  ===============================================================================
spheres     ``centers`` (n x [x, y, z]), ``radii`` (n, non-zero; negative: only the inside
            is visible, the normals point inwards)
triangles   ``vertices`` (nv x [x, y, z]), ``indices`` (nf x [i, j, k], integers in
            [0, nv)), optional ``normals`` (nv x [x, y, z], non-zero; per-vertex shading
            normals, normalised here).  Shaded flat by default.
cones       ``base``, ``apex`` (n x [x, y, z]), ``base_radius``, ``apex_radius`` (n),
            optional ``tolerance`` (world units, > 0).  Open frusta (no end caps); one
            radius may be 0 (a true cone), not both; both negative: only the inside is
            visible (mixed signs are an error); ``base != apex``.  Shaded smooth by default;
            tessellated by :func:`raytrace.geometry.cones.cone_mesh`.
==========  ===============================================================================

Values are TOML lists or numpy arrays (the NFF reader, :mod:`raytrace.scene.nff`, passes
arrays); ``params`` holds float64 / int64 arrays.  Validation is vectorised, so a million
primitives take a fraction of a second; an error names the element, e.g.
``scenes/x.toml: objects[3].centers[17]: expected [x, y, z] ...``.  Every coordinate and
radius is finite with ``|x| <= COORD_LIMIT``.
"""

from __future__ import annotations

import numpy as np

from ..geometry.limits import COORD_LIMIT
from .table import fmt

_BOUND = f"finite numbers, each |x| <= {COORD_LIMIT:g}"


def _element(a, i):
    """The element ``i`` of a list or array, as quoted in a message."""
    x = a[i]
    return x.tolist() if isinstance(x, np.ndarray | np.generic) else x


def _first(mask) -> int:
    return int(np.flatnonzero(mask)[0])


def _from_list(t, key, raw, cols, integer: bool) -> np.ndarray:
    """A TOML list of rows (``cols`` numbers each; ``cols`` None: a list of numbers) as an
    array, without a Python loop over the elements unless one is wrong."""
    if not raw:
        return np.zeros((0,) if cols is None else (0, cols))
    obj = np.array(raw, dtype=object)
    if obj.shape != ((len(raw),) if cols is None else (len(raw), cols)):
        i = next(
            (
                j
                for j, row in enumerate(raw)
                if cols is None or not isinstance(row, list) or len(row) != cols
            ),
            0,  # every row has cols items, one of them a list: numpy went one level deeper
        )
        raise t.error(f"{key}[{i}]", f"{_expected(cols, integer)}, got {fmt(raw[i])}")
    flat = obj.ravel()
    ok = (int,) if integer else (int, float)
    if set(map(type, flat)) <= set(ok):
        try:
            return obj.astype(np.int64 if integer else np.float64)
        except OverflowError:  # an integer beyond int64 / float range
            bad = next(j for j, x in enumerate(flat) if not _fits(x, integer))
            why = "out of range"
    else:
        bad = next(j for j, x in enumerate(flat) if type(x) not in ok)
        why = "not an integer" if integer else "not a number"
    i = bad if cols is None else bad // cols
    where = "" if cols is None else f" (element {bad % cols} is {why})"
    raise t.error(f"{key}[{i}]", f"{_expected(cols, integer)}, got {fmt(raw[i])}{where}")


def _fits(x: int, integer: bool) -> bool:
    """Whether the TOML integer ``x`` converts to int64 (``integer``) or to a float."""
    if integer:
        return -(2**63) <= x < 2**63
    try:
        float(x)
    except OverflowError:
        return False
    return True


def _expected(cols, integer: bool) -> str:
    if integer:
        return f"expected {cols} integers [i, j, k]" if cols else "expected an integer"
    if cols is None:
        return f"expected a finite number with |x| <= {COORD_LIMIT:g}"
    return f"expected [x, y, z] ({cols} {_BOUND})"


def _array(t, key, cols, integer: bool = False, n: int | None = None, what: str = "rows"):
    """The key's value as an (m, cols) (or, ``cols`` None, (m,)) float64 / int64 array of
    at least one row (exactly ``n`` when given)."""
    raw = t.raw(key)
    if isinstance(raw, np.ndarray):
        kinds = "iu" if integer else "iuf"
        if raw.dtype.kind not in kinds:
            raise t.error(key, f"expected an array of {'integers' if integer else 'numbers'}")
        a = raw.astype(np.int64 if integer else np.float64)  # a copy: the model owns it
        shape_ok = a.ndim == 1 if cols is None else (a.ndim == 2 and a.shape[1] == cols)
        if not shape_ok:
            want = "(m,)" if cols is None else f"(m, {cols})"
            raise t.error(key, f"expected an array of shape {want}, got shape {a.shape}")
    elif isinstance(raw, list):
        a = _from_list(t, key, raw, cols, integer)
    else:
        each = "a number" if cols is None else f"a list of {cols} numbers"
        raise t.error(key, f"expected a list of {what}, each {each}, got {fmt(raw)}")
    if len(a) == 0:
        raise t.error(key, f"expected at least one of {what}, got none")
    if n is not None and len(a) != n:
        raise t.error(key, f"expected {n} {what}, got {len(a)}")
    if not integer:
        good = np.abs(a) <= COORD_LIMIT  # NaN fails too
        if cols is not None:
            good = good.all(axis=1)
        if not good.all():
            i = _first(~good)
            raise t.error(f"{key}[{i}]", f"{_expected(cols, False)}, got {fmt(_element(a, i))}")
    return a


def _tolerance(t):
    return t.coordinate("tolerance", None, lo=0.0, lo_open=True) if t.has("tolerance") else None


def parse_spheres(t, base):
    centers = _array(t, "centers", 3, what="centres [x, y, z]")
    radii = _array(t, "radii", None, n=len(centers), what="radii (one per centre)")
    if np.any(radii == 0):
        i = _first(radii == 0)
        raise t.error(
            f"radii[{i}]",
            "expected a non-zero radius (negative: only the inside is visible), got 0",
        )
    return {"centers": centers, "radii": radii}


def _normalised(t, key, a) -> np.ndarray:
    """Rows of ``a`` scaled to unit length (SceneError naming a zero row)."""
    m = np.max(np.abs(a), axis=1)
    if np.any(m == 0):
        i = _first(m == 0)
        raise t.error(f"{key}[{i}]", f"expected a non-zero vector, got {fmt(_element(a, i))}")
    s = a / m[:, None]  # scaled first: neither tiny nor huge rows lose their direction
    return s / np.linalg.norm(s, axis=1, keepdims=True)


def parse_triangles(t, base):
    vertices = _array(t, "vertices", 3, what="vertices [x, y, z]")
    nv = len(vertices)
    indices = _array(t, "indices", 3, integer=True, what="triangles [i, j, k]")
    bad = (indices < 0) | (indices >= nv)
    if bad.any():
        i = _first(bad.any(axis=1))
        raise t.error(
            f"indices[{i}]",
            f"expected vertex indices in [0, {nv}) ({nv} vertices), got {fmt(indices[i].tolist())}",
        )
    normals = None
    if t.has("normals"):
        raw = _array(t, "normals", 3, n=nv, what="normals [x, y, z] (one per vertex)")
        normals = _normalised(t, "normals", raw)
    return {"vertices": vertices, "indices": indices, "normals": normals}


def parse_cones(t, base):
    b = _array(t, "base", 3, what="base points [x, y, z]")
    n = len(b)
    a = _array(t, "apex", 3, n=n, what="apex points [x, y, z] (one per base)")
    rb = _array(t, "base_radius", None, n=n, what="base radii (one per base)")
    ra = _array(t, "apex_radius", None, n=n, what="apex radii (one per base)")
    both_zero = (rb == 0) & (ra == 0)
    mixed = ((rb < 0) & (ra > 0)) | ((rb > 0) & (ra < 0))
    same = np.all(a == b, axis=1)
    problems = [
        (both_zero, "base_radius", "expected base_radius and apex_radius not both 0"),
        (
            mixed,
            "apex_radius",
            "expected radii of one sign (both negative: only the inside is visible), got "
            "base_radius = {rb:g}, apex_radius = {ra:g}",
        ),
        (same, "apex", "expected an apex different from the base, got {a} for both"),
    ]
    found = [(_first(m), k, msg) for m, k, msg in problems if m.any()]
    if found:
        i, k, msg = min(found)
        raise t.error(f"{k}[{i}]", msg.format(rb=rb[i], ra=ra[i], a=fmt(a[i].tolist())))
    return {
        "base": b,
        "apex": a,
        "base_radius": rb,
        "apex_radius": ra,
        "tolerance": _tolerance(t),
    }


#: ``type -> (extra keys, parse(table, base) -> params)``, as in :mod:`.curved`.
BULK_OBJECTS: dict = {
    "spheres": ({"centers", "radii", "segments"}, parse_spheres),
    "triangles": ({"vertices", "indices", "normals"}, parse_triangles),
    "cones": ({"base", "apex", "base_radius", "apex_radius", "tolerance"}, parse_cones),
}
#: Bulk types shaded smooth by default.
SMOOTH_BULK: tuple = ("cones",)
