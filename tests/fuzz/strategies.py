"""Hypothesis strategies for the scene fuzzer, a tiny TOML writer, and the property.

* :func:`documents` draws structurally valid scene documents (dicts shaped like the TOML:
  ``[render]``, ``[camera]`` of every type, ``[materials.*]``, ``[[lights]]`` of every
  type, ``[[objects]]`` of every type with transforms and paths, ``[animation]``) together
  with the small mesh / patch files they name.  Each document draws a hostility level: at
  0 every value is valid (but may be extreme: ``-0.0``, ``1e-300``, the limits), above 0
  that share of the values is replaced by hostile ones (NaN, +-inf, ``1e308``, ``1e-320``,
  huge integers, wrong types, empty containers).
* :func:`mutated` takes a base document (a shipped scene, :data:`SHIPPED`, or a generated
  one) and applies a few mutations at random key paths: drop a key, swap a value's type,
  an extreme or non-finite number, a huge integer, a large array (bounded so a case stays
  fast), an empty container, an unknown key, deep nesting.
* :func:`dumps` writes a document as TOML (``nan`` and ``inf`` are TOML floats), in the
  ``[table]`` / ``[[array]]`` style or all inline.
* :func:`check_case` renders a case through the real command line, in process, and
  asserts the product's promise (see ``tests/fuzz/README.md``).
"""

from __future__ import annotations

import contextlib
import copy
import io
import math
import re
import struct
import tempfile
import tomllib
import warnings
from pathlib import Path
from unittest import mock

import numpy as np
from hypothesis import strategies as st

ROOT = Path(__file__).resolve().parents[2]
SCENES = ROOT / "scenes"

#: Counts of the cases run in this process, by outcome (printed by the test module).
STATS = {"cases": 0, "rendered": 0, "scene_error": 0, "raster": 0}


# ----------------------------------------------------------------------------- values
class RawToml:
    """A value written into the TOML text verbatim (e.g. nesting deeper than a recursive
    writer could produce)."""

    def __init__(self, text: str):
        self.text = text

    def __repr__(self):
        return f"RawToml({self.text[:40]!r}{'...' if len(self.text) > 40 else ''})"


HOSTILE_FLOATS = [
    1e100,
    1e-100,
    math.nan,
    math.inf,
    -math.inf,
    1e308,
    -1e308,
    1.7976931348623157e308,
    1e-320,
    -1e-320,
    5e-324,
    -0.0,
    0.0,
    1e-300,
    1e300,
    1e13,
    -1e13,
    1e150,
]
HOSTILE_INTS = [0, -1, 2**31, 2**53 + 1, 2**63 - 1, -(2**63), 2**64, 2**70, -(2**70), 10**400]
WRONG_TYPES = ["", "x", "nan", "1.0", True, False, [], {}, [1], [[1, 2, 3]], {"a": 1}]

hostile = st.one_of(
    st.sampled_from(HOSTILE_FLOATS),
    st.sampled_from(HOSTILE_INTS),
    st.sampled_from(WRONG_TYPES),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(2**80), max_value=2**80),
    st.text(max_size=8),
)


def small(lo=-10.0, hi=10.0):
    """Moderate floats (most scene values), with integers and signed zeros among them."""
    options = [
        st.floats(lo, hi, allow_nan=False, allow_infinity=False),
        st.sampled_from([v for v in (0.0, -0.0, lo, hi) if lo <= v <= hi]),
    ]
    if math.ceil(lo) <= math.floor(hi):
        options.append(st.integers(int(math.ceil(lo)), int(math.floor(hi))))
    return st.one_of(options)


def wide(lo, hi, exclude_min=False):
    """Any valid float in [lo, hi], extremes included (hypothesis favours the edges)."""
    return st.floats(lo, hi, exclude_min=exclude_min, allow_nan=False, allow_infinity=False)


# The loader's bound on coordinates (raytrace.geometry.limits.COORD_LIMIT), and values
# just inside and outside it.
LIMIT = 1e12
EDGE = st.sampled_from([LIMIT, -LIMIT, 9.99e11, 1e-300, -1e-300, 5e-324, -0.0])


class Draw:
    """One document's draws: ``v(valid)`` is ``valid`` or, with the document's hostility
    probability, a hostile value."""

    def __init__(self, draw, p_hostile: float):
        self.draw, self.p = draw, p_hostile

    def __call__(self, strategy):
        return self.draw(strategy)

    def hostile(self) -> bool:
        return self.p > 0 and self.draw(st.integers(0, 999)) < self.p * 1000

    def v(self, valid):
        return self.draw(hostile) if self.hostile() else self.draw(valid)

    def coord(self):
        return self.v(st.one_of(small(), small(), small(), EDGE, wide(-LIMIT, LIMIT)))

    def vec3(self, lo=-10.0, hi=10.0):
        if self.hostile():
            return self.draw(st.one_of(hostile, st.lists(hostile, min_size=0, max_size=4)))
        return [self.coord() if self.draw(st.integers(0, 9)) == 0 else self(small(lo, hi))] + [
            self.v(small(lo, hi)) for _ in range(2)
        ]

    def colour(self):
        forms = st.one_of(
            st.lists(small(0.0, 2.0), min_size=3, max_size=3),
            small(0.0, 1.0),
            st.builds(
                lambda h, s, v: {"hsv": [h, s, v]}, small(-720, 720), small(0, 1), small(0, 2)
            ),
            st.builds(lambda *c: {"cmy": list(c)}, small(0, 1), small(0, 1), small(0, 1)),
            st.builds(lambda y: {"yiq": [y, 0.0, 0.0]}, small(0, 1)),
            st.builds(
                lambda model, *c: {model: list(c)},
                st.sampled_from(["yiq", "hsv", "cmy"]),
                *[wide(-1e308, 1e308)] * 3,
            ),
            st.sampled_from(["#ff8800", "#abc", "cornflowerblue", "white", "black"]),
            st.sampled_from([0.0, -0.0, 1e-300, 5e-324, 1e6, 1e9]),
        )
        return self.v(forms)

    def maybe(self, d: dict, key: str, value_fn, p: float = 0.5):
        """Set d[key] = value_fn() with probability p."""
        if self.draw(st.integers(0, 99)) < p * 100:
            d[key] = value_fn()


# ----------------------------------------------------------------------------- sections
def _render(d: Draw) -> dict:
    r = {}
    d.maybe(r, "width", lambda: d.v(st.integers(1, 64)))
    d.maybe(r, "height", lambda: d.v(st.integers(1, 64)))
    d.maybe(r, "spp", lambda: d.v(st.integers(1, 16)))
    d.maybe(r, "max_depth", lambda: d.v(st.integers(0, 8)))
    d.maybe(r, "background", d.colour)
    d.maybe(r, "ambient", d.colour)
    d.maybe(r, "seed", lambda: d.v(st.sampled_from([0, 1, 2**31 - 1, 2**31, 2**63 - 1])))
    d.maybe(r, "jitter", lambda: d.v(st.booleans()))
    return r


def _path(d: Draw, camera: bool) -> dict:
    n = d(st.integers(2, 5))
    p = {"points": [d.vec3() for _ in range(n)]}
    curve = d(st.sampled_from(["bezier", "bspline", None]))
    if curve is not None:
        p["curve"] = d.v(st.just(curve))
    if curve != "bezier":
        d.maybe(p, "order", lambda: d.v(st.integers(2, n)), 0.4)
        d.maybe(p, "weights", lambda: [d.v(wide(1e-3, 1e3)) for _ in range(n)], 0.3)
        d.maybe(p, "knots", lambda: _knots(d, n, p.get("order", min(4, n))), 0.2)
    d.maybe(
        p,
        "orient",
        lambda: d.v(st.sampled_from(["look_at", "tangent"] if camera else ["fixed", "tangent"])),
        0.4,
    )
    d.maybe(p, "start", lambda: d.v(wide(0.0, 0.5)), 0.3)
    d.maybe(p, "end", lambda: d.v(wide(0.5, 1.0)), 0.3)
    return p


def _knots(d: Draw, n: int, k) -> list:
    k = k if isinstance(k, int) and not isinstance(k, bool) and 1 <= k <= n else min(4, n)
    kind = d(st.sampled_from(["open", "uniform", "random", "scaled"]))
    if kind == "open":
        inner = list(range(1, n - k + 1))
        knots = [0] * k + inner + [n - k + 1] * k
    elif kind == "uniform":
        knots = list(range(n + k))
    elif kind == "random":
        knots = sorted(d(st.lists(small(0, 5), min_size=n + k, max_size=n + k)))
    else:  # a valid vector far from the unit range
        s = d(st.sampled_from([1e-300, 1e-12, 1e11, 1e300]))
        knots = [x * s for x in [0] * k + list(range(1, n - k + 1)) + [n - k + 1] * k]
    return [d.v(st.just(x)) for x in knots]


def _camera(d: Draw) -> dict:
    kind = d(st.sampled_from(["perspective", "perspective", "orthographic", "oblique", None]))
    c = {}
    if kind is not None:
        c["type"] = d.v(st.just(kind))
    preset = kind == "orthographic" and d(st.integers(0, 3)) == 0
    if preset:
        c["preset"] = d.v(
            st.sampled_from(["front", "back", "side", "left", "top", "bottom", "isometric"])
        )
        d.maybe(c, "look_at", d.vec3)
        d.maybe(c, "distance", lambda: d.v(st.one_of(small(0.1, 100), wide(0, LIMIT, True))))
    else:
        c["position"] = d.vec3()
        c["look_at"] = d.vec3()
        d.maybe(c, "up", lambda: d.v(st.sampled_from([[0, 1, 0], [0, 0, 1], [1e-300, 1, 0]])))
    if kind in ("perspective", None):
        if d(st.integers(0, 3)) == 0:
            z_prp = d.v(small(0, 2))
            c["z_prp"] = z_prp
            c["z_vp"] = d.v(st.one_of(small(-3, -0.01), st.just(-1e-300), st.just(-1e-99)))
            c["window"] = [d.v(x) for x in (small(-2, -0.1), small(0.1, 2))] * 2
        else:
            d.maybe(c, "fov", lambda: d.v(st.one_of(small(10, 120), wide(0, 179, True))))
    else:
        c["view_height"] = d.v(st.one_of(small(0.5, 20), wide(0, LIMIT, True)))
        if kind == "oblique":
            if d(st.booleans()):
                c["preset"] = d.v(st.sampled_from(["cavalier", "cabinet"]))
            else:
                d.maybe(c, "alpha", lambda: d.v(wide(0, 90, True)))
            d.maybe(c, "phi", lambda: d.v(st.one_of(small(-360, 360), wide(-1e308, 1e308))))
    d.maybe(c, "path", lambda: _path(d, camera=True), 0.15)
    return c


def _material(d: Draw) -> dict:
    m = {}
    d.maybe(m, "diffuse", d.colour, 0.8)
    d.maybe(m, "specular", d.colour, 0.3)
    d.maybe(m, "shininess", lambda: d.v(st.one_of(small(0, 200), wide(0, 1e6))), 0.3)
    d.maybe(m, "ambient", d.colour, 0.2)
    d.maybe(m, "mirror", d.colour, 0.2)
    d.maybe(m, "transmission", d.colour, 0.2)
    d.maybe(m, "ior", lambda: d.v(st.one_of(small(1, 2.5), wide(1e-3, 1e3))), 0.2)
    d.maybe(m, "fresnel", lambda: d.v(st.booleans()), 0.2)
    d.maybe(m, "twosided", lambda: d.v(st.booleans()), 0.2)
    d.maybe(
        m,
        "checker",
        lambda: {
            "colors": [d.colour(), d.colour()],
            **({"scale": d.v(st.one_of(small(0.1, 20), wide(0, 1e308, True)))}),
        },
        0.15,
    )
    return m


def _light(d: Draw) -> dict:
    kind = d(st.sampled_from(["point", "directional", "spot"]))
    lt = {"type": d.v(st.just(kind))}
    if kind == "point":
        lt["position"] = d.vec3()
        lt["intensity"] = d.colour()
    elif kind == "directional":
        lt["direction"] = d.vec3()
        lt["irradiance"] = d.colour()
    else:
        lt["position"] = d.vec3()
        lt["look_at"] = d.vec3()
        lt["intensity"] = d.colour()
        d.maybe(lt, "cutoff_angle", lambda: d.v(wide(0, 90, True)), 0.4)
        cut = lt.get("cutoff_angle", 20.0)
        cut = cut if isinstance(cut, float) and 0 <= cut <= 90 else 20.0
        d.maybe(lt, "beam_width", lambda: d.v(wide(0, cut)), 0.3)
    return lt


def _transform(d: Draw) -> list:
    steps = []
    for _ in range(d(st.integers(1, 3))):
        op = d(
            st.sampled_from(["translate", "rotate_x", "rotate_y", "rotate_z", "scale", "matrix"])
        )
        if op == "translate":
            steps.append({"translate": d.vec3()})
        elif op.startswith("rotate"):
            steps.append({op: d.v(st.one_of(small(-360, 360), wide(-1e308, 1e308)))})
        elif op == "scale":
            s = st.one_of(small(0.1, 3), st.sampled_from([1e-6, 1e6, 1e-100, 1e100, -1.0]))
            steps.append({"scale": d.v(st.one_of(s, st.lists(s, min_size=3, max_size=3)))})
        else:
            m = [[1.0, 0, 0, 0], [0, 1.0, 0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1]]
            for i in range(3):
                for j in range(4):
                    if d(st.integers(0, 3)) == 0:
                        m[i][j] = d.v(small(-2, 2))
            steps.append({"matrix": m})
    return steps


#: Surface weights: moderate, as extreme ratios make a valid surface slow to tessellate
#: (tens of seconds; the loader's bounds, 1e-100 and 1e100, are drawn as hostile values).
WEIGHT = st.one_of(wide(0.5, 2.0), st.sampled_from([1, 0.7071067811865476]))
#: Tolerances: sensible ones, the coordinate bound, and one below what float64 resolves
#: (refused at once); tolerances just above that are valid but can take minutes.
TOLERANCES = [0.001, 0.01, 0.05, 0.3, 1e12, 1e-12]

MESH_NAMES = ["mesh0.obj", "mesh1.ply", "mesh2.stl", "mesh3.obj"]


def mesh_file(d: Draw, name: str) -> bytes:
    """A small mesh file for ``name``'s format: valid (a tetrahedron, possibly with extreme
    coordinates) or broken (empty, binary garbage, NaN vertices, bad indices, truncated)."""
    broken = ["empty", "garbage", "nan", "bad_index", "truncated", "huge", "text"]
    kind = d(st.sampled_from(["good"] * 5 + broken)) if d.p else "good"
    verts = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    faces = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
    if kind == "nan":
        verts[1][0] = d(st.sampled_from([math.nan, math.inf, -math.inf]))
    if kind == "huge":
        verts[2][1] = d(st.sampled_from([1e13, 1e30, 1e308, 9e11]))
    if kind == "bad_index":
        faces[2][1] = d(st.sampled_from([4, 99, -7]))
    if kind == "empty":
        return b""
    if kind == "garbage":
        return d(st.binary(min_size=1, max_size=300))
    if kind == "text":
        return d(st.text(max_size=200)).encode("utf-8", "replace")
    ext = name.rsplit(".", 1)[1]
    if ext == "obj":
        body = "".join(f"v {x!r} {y!r} {z!r}\n" for x, y, z in verts)
        idx = [[i + 1 if i >= 0 else i for i in f] for f in faces]
        body += "".join(f"f {a} {b} {c}\n" for a, b, c in idx)
        data = body.encode()
    elif ext == "ply":
        head = (
            "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
            "end_header\n"
        )
        body = "".join(f"{x!r} {y!r} {z!r}\n" for x, y, z in verts)
        body += "".join(f"3 {a} {b} {c}\n" for a, b, c in faces)
        data = (head + body).encode()
    else:  # binary STL
        data = b"\0" * 80 + struct.pack("<I", len(faces))
        for f in faces:
            tri = [verts[i] if 0 <= i < 4 else [0.0, 0.0, 0.0] for i in f]
            with np.errstate(over="ignore"):  # beyond float32: written as inf
                xyz = np.array([0, 0, 0] + [c for p in tri for c in p], dtype="<f4")
            data += xyz.tobytes() + b"\0\0"
    if kind == "truncated":
        data = data[: d(st.integers(1, max(1, len(data) - 1)))]
    return data


def _object(d: Draw, materials: list, files: dict, i: int) -> dict:
    kind = d(
        st.sampled_from(
            ["sphere", "mesh", "rectangle", "box", "disk", "cylinder"]
            + ["bezier_patches", "bspline_surface", "lathe", "sweep"]
        )
    )
    o = {"type": d.v(st.just(kind))}
    mats = materials or ["nothere"]
    o["material"] = d.v(st.sampled_from(mats + (["nothere"] if d.p else [])))
    if kind == "sphere":
        d.maybe(o, "center", d.vec3)
        d.maybe(o, "radius", lambda: d.v(st.one_of(small(0.1, 3), wide(0, LIMIT, True))))
    elif kind == "mesh":
        name = d(st.sampled_from(MESH_NAMES))
        if name not in files:
            files[name] = mesh_file(d, name)
        o["file"] = d.v(
            st.one_of(
                st.just(name),
                st.sampled_from(
                    [".", "missing.obj", "mesh.xyz", str(SCENES / "meshes" / "icosphere.obj")]
                ),
            )
            if d.p
            else st.just(name)
        )
    elif kind in ("disk", "cylinder"):
        d.maybe(o, "segments", lambda: d.v(st.integers(3, 64)))
    elif kind == "bezier_patches":
        if d(st.integers(0, 9)) == 0:
            o["file"] = str(SCENES / "data" / "teapot.bpt")
            o["tolerance"] = d.v(st.sampled_from([0.05, 0.1, 0.5]))
        else:
            o["patches"] = [
                [[[d.v(small(-2, 2)) for _ in range(3)] for _ in range(4)] for _ in range(4)]
                for _ in range(d(st.integers(1, 2)))
            ]
    elif kind == "bspline_surface":
        nu, nv = d(st.integers(2, 5)), d(st.integers(2, 5))
        o["points"] = [
            [
                [d.v(small(i0 - 0.5, i0 + 0.5)), d.v(st.just(float(j0))), d.v(small(-1, 1))]
                for j0 in range(nv)
            ]
            for i0 in range(nu)
        ]
        d.maybe(o, "order", lambda: [d.v(st.integers(2, nu)), d.v(st.integers(2, nv))], 0.4)
        order = o.get("order", [min(4, nu), min(4, nv)])
        d.maybe(o, "knots_u", lambda: _knots(d, nu, order[0]), 0.2)
        d.maybe(o, "knots_v", lambda: _knots(d, nv, order[1]), 0.2)
        d.maybe(o, "weights", lambda: [[d.v(WEIGHT) for _ in range(nv)] for _ in range(nu)])
    elif kind == "lathe":
        n = d(st.integers(2, 6))
        o["profile"] = [[d.v(small(0, 2)), d.v(small(-1, 2))] for _ in range(n)]
        _curve_keys(d, o, n, weights=True)
        d.maybe(o, "angle", lambda: d.v(wide(0, 360, True)), 0.3)
    elif kind == "sweep":
        n = d(st.integers(2, 6))
        o["points"] = [d.vec3(-2, 2) for _ in range(n)]
        _curve_keys(d, o, n, weights=False)
        o["radius"] = d.v(st.one_of(small(0.01, 0.5), wide(0, LIMIT, True)))
        d.maybe(o, "caps", lambda: d.v(st.booleans()), 0.4)
    if kind in ("bezier_patches", "bspline_surface", "lathe", "sweep") and "tolerance" not in o:
        d.maybe(
            o,
            "tolerance",
            lambda: d.v(st.sampled_from(TOLERANCES)),
            0.3,
        )
    d.maybe(o, "transform", lambda: _transform(d), 0.5)
    d.maybe(o, "shading", lambda: d.v(st.sampled_from(["flat", "phong", "gouraud"])), 0.3)
    d.maybe(o, "cull_backfaces", lambda: d.v(st.booleans()), 0.2)
    d.maybe(o, "name", lambda: d.v(st.text(max_size=10)), 0.2)
    d.maybe(o, "path", lambda: _path(d, camera=False), 0.1)
    return o


def _curve_keys(d: Draw, o: dict, n: int, weights: bool) -> None:
    curve = d(st.sampled_from(["bezier", "bspline", None]))
    if curve is not None:
        o["curve"] = d.v(st.just(curve))
    if curve != "bezier":
        d.maybe(o, "order", lambda: d.v(st.integers(2, n)), 0.4)
        d.maybe(o, "knots", lambda: _knots(d, n, o.get("order", min(4, n))), 0.2)
    if weights:
        d.maybe(o, "weights", lambda: [d.v(WEIGHT) for _ in range(n)], 0.3)


@st.composite
def documents(draw, p_hostile=None):
    """``(document, files)``: a scene document and the files it names (name -> bytes)."""
    if p_hostile is None:
        p_hostile = draw(st.sampled_from([0.0, 0.0, 0.02, 0.05, 0.15]))
    d = Draw(draw, p_hostile)
    files: dict[str, bytes] = {}
    doc: dict = {}
    d.maybe(doc, "render", lambda: _render(d), 0.7)
    doc["camera"] = _camera(d)
    names = draw(
        st.lists(
            st.one_of(st.sampled_from(["m", "glass", "floor"]), st.text(min_size=1, max_size=6)),
            min_size=1,
            max_size=3,
            unique=True,
        )
    )
    doc["materials"] = {n: _material(d) for n in names}
    doc["lights"] = [_light(d) for _ in range(draw(st.integers(0, 3)))]
    doc["objects"] = [_object(d, names, files, i) for i in range(draw(st.integers(0, 4)))]
    if draw(st.integers(0, 4)) == 0:
        a = {}
        if draw(st.booleans()):
            a["frames"] = d.v(st.integers(1, 5))
        else:
            a["duration"] = d.v(st.one_of(small(0.01, 2), wide(0, 1e308, True)))
            d.maybe(a, "fps", lambda: d.v(st.one_of(small(1, 60), wide(0, 1e308, True))))
        doc["animation"] = a
    return doc, files


# ----------------------------------------------------------------------------- mutation
def _shipped() -> list[dict]:
    """The shipped scenes as documents, with their file keys made absolute."""
    docs = []
    for p in sorted(SCENES.glob("*.toml")):
        doc = tomllib.loads(p.read_text())
        for o in doc.get("objects", []):
            if isinstance(o.get("file"), str):
                o["file"] = str((SCENES / o["file"]).resolve())
        docs.append(doc)
    return docs


SHIPPED = _shipped()


def _locations(doc) -> list[tuple]:
    """Every (container, key) in the document, walked iteratively."""
    out, stack = [], [doc]
    while stack:
        c = stack.pop()
        items = c.items() if isinstance(c, dict) else enumerate(c) if isinstance(c, list) else ()
        for k, v in items:
            out.append((c, k))
            if isinstance(v, (dict, list)) and len(out) < 5000:
                stack.append(v)
    return out


def _deep(depth: int, kind: str) -> RawToml:
    if kind == "array":
        return RawToml("[" * depth + "1" + "]" * depth)
    return RawToml("{a = " * depth + "1" + "}" * depth)


MUTATIONS = [
    "delete",
    "hostile",
    "hostile",
    "swap_type",
    "extreme",
    "huge_int",
    "big_array",
    "empty",
    "unknown_key",
    "wrap",
    "deep",
    "duplicate",
]


#: Where a mutation lands: an index drawn with fixed bounds and taken modulo the number of
#: places, so that the choices hypothesis records keep their shape when it replays a case
#: (a ``sampled_from`` over the places made its bounds depend on the document, and the long
#: run stopped on FlakyStrategyDefinition).
_index = st.integers(0, 9999)


@st.composite
def mutated(draw, base):
    """``(document, files)`` from ``base`` (a strategy of ``(document, files)``) with one to
    four mutations applied at random places."""
    doc, files = draw(base)
    doc = copy.deepcopy(doc)
    for _ in range(draw(st.sampled_from([1, 1, 1, 2, 3, 4]))):
        locs = _locations(doc)
        op = draw(st.sampled_from(MUTATIONS))
        if op == "unknown_key" or not locs:
            dicts = [doc] + [c[k] for c, k in locs if isinstance(c[k], dict)]
            target = dicts[draw(_index) % len(dicts)]
            key = draw(st.one_of(st.sampled_from(["colour", "radus", "fvo", "x"]), st.text()))
            target[key] = draw(st.one_of(hostile, small()))
            continue
        c, k = locs[draw(_index) % len(locs)]
        v = c[k]
        if op == "delete":
            if isinstance(c, dict):
                del c[k]
            else:
                c.pop(k)
        elif op == "hostile":
            c[k] = draw(hostile)
        elif op == "swap_type":
            c[k] = draw(
                st.sampled_from(
                    ["text", 1, 1.5, True, [v] if not isinstance(v, RawToml) else [], {"v": 1}]
                )
            )
        elif op == "extreme":
            c[k] = draw(st.sampled_from(HOSTILE_FLOATS + [1e12, -1e12, 9.9e11, 1e-12]))
        elif op == "huge_int":
            c[k] = draw(st.sampled_from(HOSTILE_INTS))
        elif op == "big_array":
            n = draw(st.sampled_from([4, 50, 1000, 20000]))
            item = draw(st.sampled_from([0.5, [0.5, 0.5, 0.5], [0.0, 0.0]]))
            c[k] = [copy.deepcopy(item) for _ in range(n)]
        elif op == "empty":
            c[k] = draw(st.sampled_from([[], {}, ""]))
        elif op == "wrap":
            c[k] = [v]
        elif op == "deep":
            c[k] = _deep(
                draw(st.sampled_from([20, 33, 100, 1000, 5000])),
                draw(st.sampled_from(["array", "table"])),
            )
        elif op == "duplicate" and isinstance(v, list) and v:
            c[k] = (v * (200 // len(v) + 1))[:200]
    return doc, files


shipped = st.sampled_from(SHIPPED).map(lambda d: (d, {}))


# ----------------------------------------------------------------------------- TOML
_BARE = re.compile(r"[A-Za-z0-9_-]+")


def _string(s: str) -> str:
    out = ['"']
    for ch in s:
        if ch == '"':
            out.append('\\"')
        elif ch == "\\":
            out.append("\\\\")
        elif ord(ch) < 0x20 or ord(ch) == 0x7F:
            out.append(f"\\u{ord(ch):04x}")
        elif 0xD800 <= ord(ch) <= 0xDFFF:  # a lone surrogate cannot be written in UTF-8
            out.append("\\ufffd")
        else:
            out.append(ch)
    out.append('"')
    return "".join(out)


def _key(k) -> str:
    k = str(k)
    return k if _BARE.fullmatch(k) else _string(k)


def _value(v) -> str:
    if isinstance(v, RawToml):
        return v.text
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return _string(v)
    if isinstance(v, list):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(f"cannot write {type(v).__name__} as TOML")


def _is_table_array(v) -> bool:
    return isinstance(v, list) and bool(v) and all(isinstance(x, dict) for x in v)


def _table(lines: list, path: list, d: dict) -> None:
    for k, v in d.items():
        if not (isinstance(v, dict) or _is_table_array(v)):
            lines.append(f"{_key(k)} = {_value(v)}")
    for k, v in d.items():
        sub = path + [_key(k)]
        if isinstance(v, dict):
            lines.append(f"\n[{'.'.join(sub)}]")
            _table(lines, sub, v)
        elif _is_table_array(v):
            for item in v:
                lines.append(f"\n[[{'.'.join(sub)}]]")
                _table(lines, sub, item)


def dumps(doc: dict, inline: bool = False) -> str:
    """The document as TOML text: ``[table]`` / ``[[array]]`` sections, or (``inline``)
    one ``key = value`` line per top-level key."""
    if inline:
        return "".join(f"{_key(k)} = {_value(v)}\n" for k, v in doc.items())
    lines: list[str] = []
    _table(lines, [], doc)
    return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------------- property
#: The tiny render every case is forced to (the options override [render]).
TINY = ["--width", "8", "--height", "6", "--spp", "1"]


def check_case(
    doc: dict, files: dict, engine: str = "raytrace", max_depth: int = 2, inline: bool = False
) -> str:
    """Render ``doc`` through ``raytrace render`` in process; return ``("rendered", "")``
    or ``("scene_error", message)``, or raise AssertionError when the promise is broken:

    * exit 0, the EXR exists, every channel of every pixel is finite in the file and was
      finite before the writer's NaN guard (the film handed to ``write_image``);
    * or exit 2 and stderr is exactly one line starting with the scene file's path;
    * no warning of any kind (it would be printed on stderr), no other exception.
    """
    from raytrace import film
    from raytrace.cli import main

    text = dumps(doc, inline=inline)
    with tempfile.TemporaryDirectory(prefix="fuzz-") as tmp:
        tmp = Path(tmp)
        for name, data in files.items():
            (tmp / name).write_bytes(data)
        scene = tmp / "scene.toml"
        scene.write_text(text, encoding="utf-8")
        out = tmp / "out.exr"
        err = io.StringIO()
        raw_bad = []
        real_write = film.write_image

        def spy(path, pixels, *args, **kwargs):
            if not np.all(np.isfinite(np.asarray(pixels, dtype=np.float64))):
                raw_bad.append(str(path))
            return real_write(path, pixels, *args, **kwargs)

        argv = ["render", str(scene), "-o", str(out), "-q", *TINY, "--engine", engine]
        if engine == "raytrace":
            argv += ["--max-depth", str(max_depth)]
        with (
            warnings.catch_warnings(record=True) as caught,
            mock.patch.object(film, "write_image", spy),
            contextlib.redirect_stderr(err),
        ):
            warnings.simplefilter("always")
            try:
                rc = main(argv)
            except SystemExit as e:  # argparse
                rc = e.code
        stderr = err.getvalue()
        STATS["cases"] += 1
        STATS["raster"] += engine == "raster"
        assert not caught, "warnings (printed on stderr in a real run): " + "; ".join(
            f"{w.category.__name__}: {w.message} ({w.filename}:{w.lineno})" for w in caught[:5]
        )
        if rc == 0:
            assert out.is_file(), "exit 0 but no image"
            px, _, _ = film.read_image(out)
            assert np.all(np.isfinite(px)), "non-finite pixels in the file"
            assert not raw_bad, "non-finite values in the film handed to the writer"
            STATS["rendered"] += 1
            return "rendered", ""
        assert rc == 2, f"exit status {rc!r}; stderr: {stderr[-2000:]}"
        lines = stderr.splitlines()
        assert len(lines) == 1 and stderr.endswith("\n"), f"not one line: {stderr[-2000:]!r}"
        assert lines[0].startswith(f"{scene}: "), f"does not name the scene file: {lines[0]!r}"
        STATS["scene_error"] += 1
        return "scene_error", lines[0][len(str(scene)) + 2 :]
