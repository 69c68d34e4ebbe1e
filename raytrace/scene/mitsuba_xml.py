"""Reading Mitsuba 3 XML scenes, within the subset we render exactly, into the scene model.

The file is parsed with the standard library's ``xml.parsers.expat`` (which gives every
element its line; DOCTYPE declarations and entities are refused), ``<default>`` parameters
are collected and ``$name`` is substituted in every attribute, ``<include>`` files are read
in place (relative to the including file; a file that includes itself, directly or not,
is an error), and ``id`` / ``<ref>`` are resolved.  The scene is built as a dict in the
schema of our TOML scene files and validated by :func:`raytrace.scene.scene_from_dict`,
so validation has one home; a mistake it finds is reported at the line of the element it
came from.  Anything outside the subset is one error naming the file and the line::

    scene.xml: line 12: <bsdf type="principled">: not in the supported subset
    (supported: diffuse, conductor, roughconductor, plastic, roughplastic, dielectric, ...)

The subset and its mapping (also in the README, "Mitsuba 3 XML"):

* ``<scene version="2.x">`` or ``"3.x"``; ``default``, ``include``, ``path`` (a folder the
  files are also looked for in), ``ref`` / ``id``;
* sensors: ``perspective`` (``fov``, ``fov_axis`` x / y / diagonal / smaller / larger, or
  else ``focal_length``, default 50 mm on a 36 x 24 mm film, along the diagonal, as
  Mitsuba reads them, turned into our vertical ``fov``; ``focus_distance`` read, not
  used; ``principal_point_offset_x/y`` into an off-centre view-plane window) and
  ``orthographic`` (``to_world`` with equal x and y scales: our
  ``view_height = 2 |to_world e_y| / aspect``; with ``to_world e_z`` sheared, our oblique
  camera, the inverse of the export's construction); ``to_world`` of ``lookat``, ``translate``,
  ``rotate``, ``scale``, ``matrix`` (a perspective one must be a rotation and translation);
  ``near_clip`` / ``far_clip`` are read and not applied (our rays start at the eye);
* ``hdrfilm`` ``width`` / ``height``; the reconstruction filter is ours, a box (Mitsuba's
  default gaussian and the other filters are read as a box: the one approximation taken
  besides ``constant``); a sampler's ``sample_count`` is our spp (stratified), its ``seed``
  our seed, a ``stratified`` sampler's ``jitter`` our jitter;
* integrators: ``direct`` is our ``max_depth = 0``; ``moment`` and ``aov`` render as the
  integrator they wrap (a warning: their extra images are Mitsuba's); ``path`` with
  ``max_depth = M`` (Mitsuba counts path vertices: 2 is direct light only) is our
  ``max_depth = M - 2``,
  ``M = -1`` (unbounded, Mitsuba's default) our largest, 64; M < 2 renders no lit surface
  and is refused.  Our Whitted tree follows mirror and refraction rays only: Mitsuba's
  ``path`` adds diffuse interreflection, so a scene is rendered exactly when its lit
  diffuse surfaces light nothing else (``direct`` always);
* shapes: ``sphere`` (``center``, ``radius``, ``to_world``; ``flip_normals``: a negative
  radius), ``rectangle`` and ``disk`` (``flip_normals``: mirrored in z), ``cube``,
  ``cylinder`` (``p0``, ``p1``, ``radius``: our unit cylinder through Mitsuba's own frame
  of ``p1 - p0``, so the uv match), ``obj`` and ``ply`` (``filename``; ``face_normals``:
  flat, else phong with the file's vertex normals; a file without them gets ours, the
  normalised sum of the adjacent face normals, where Mitsuba weights them by angle: nearest,
  equal on regular meshes); disks and cylinders are tessellated with 1024 segments
  (chord error 5e-6 of the radius);
* BSDFs: ``diffuse`` (``reflectance`` rgb / spectrum value / float, or a ``checkerboard``
  texture with ``to_uv`` a uniform scale, or a ``bitmap`` the same way up as our image
  texture on the shapes that use it: :meth:`_Reader.check_bitmap_uv`), ``conductor`` with
  ``material = "none"``
  (``mirror = specular_reflectance``), ``roughconductor`` with ``material = "none"``
  (nearest, with a warning: the Phong lobe of ``shininess = (1 / alpha^2 - 1) / 2``, the
  inverse of the export's mapping), ``plastic`` (nearest, with a warning: diffuse and
  mirror with its coat's Fresnel terms at normal incidence), ``roughplastic`` (nearest,
  with a warning: the same with the rough coat's reflectances and a Phong lobe for the
  coat), ``dielectric`` (``fresnel``,
  ``ior = int_ior / ext_ior``, which is all Mitsuba's dielectric uses; named indices from
  Mitsuba's table;
  ``mirror`` / ``transmission`` = ``specular_reflectance`` / ``specular_transmittance``),
  ``twosided`` (one nested opaque BSDF), ``blendbsdf`` (a constant ``weight``: the lobes
  add, which our materials express when there is one diffuse colour or checker, and either
  one mirror colour or one dielectric); a shape without one gets Mitsuba's default, diffuse
  0.5;
* emitters: ``point`` (``position`` or ``to_world``, ``intensity``), ``spot``
  (``to_world``, ``intensity``, ``cutoff_angle``, ``beam_width``), ``directional``
  (``direction`` or ``to_world``, ``irradiance``), and ``constant``, the nearest: its
  radiance becomes our ambient light and, unless the integrator hides emitters, our
  background (ours lights every surface by ``k_a I_a``, unoccluded; Mitsuba's reaches a
  Lambert surface as ``k_d I_a`` times the unoccluded share of its hemisphere).

Refused with a line of its own because the result would differ: a ``cube`` or a textured
``obj`` (unless ``flip_tex_coords = false``) under a checkerboard (their uv differ from
ours), ``flip_normals`` on closed shapes other than spheres, area emitters, more than one
sensor.
"""

from __future__ import annotations

import hashlib
import math
import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from xml.parsers import expat

import numpy as np

from ..errors import SceneError, warn
from ..shading.microfacet import microfacet_alpha, phong_exponent
from .load import SHININESS_LIMIT, scene_from_dict
from .model import Scene
from .settings import LIMITS
from .table import read_scene_bytes

#: The shapes, BSDFs, emitters, sensors, integrators, films, samplers and filters read.
SHAPES = ("sphere", "rectangle", "cube", "disk", "cylinder", "obj", "ply")
BSDFS = ("diffuse", "conductor", "roughconductor", "plastic", "roughplastic", "dielectric",
         "twosided", "blendbsdf")  # fmt: skip
EMITTERS = ("point", "spot", "directional", "constant")
SENSORS = ("perspective", "orthographic")
INTEGRATORS = ("path", "direct", "moment", "aov")
FILMS = ("hdrfilm",)
SAMPLERS = ("independent", "stratified", "multijitter", "orthogonal", "ldsampler")
RFILTERS = ("box", "gaussian", "tent", "mitchell", "catmullrom", "lanczos")
TEXTURES = ("checkerboard", "bitmap")
#: Elements that are plugins (objects) and elements that are their parameters.
OBJECT_TAGS = (
    "shape",
    "bsdf",
    "emitter",
    "sensor",
    "integrator",
    "film",
    "sampler",
    "rfilter",
    "texture",
)
#: Linear RGB of Mitsuba 3's D65 illuminant of unit scale in its RGB variants: what an
#: emitter's ``<spectrum value="1"/>`` becomes there (``mi.traverse`` of a point light,
#: scalar_rgb, Mitsuba 3.9.1; ``<rgb>`` and ``<float>`` values stay grey).
D65_RGB = (1.20479393, 0.948291004, 0.908916056)

PROPERTY_TAGS = ("float", "integer", "boolean", "string", "rgb", "spectrum", "point", "vector")
#: The attributes each element may have (Mitsuba 3 refuses others: "unexpected attribute").
ATTRIBUTES = {
    **{t: {"type", "id", "name"} for t in OBJECT_TAGS},
    **{t: {"name", "value"} for t in ("float", "integer", "boolean", "string", "rgb")},
    "spectrum": {"name", "value", "filename"},
    "point": {"name", "value", "x", "y", "z"},
    "vector": {"name", "value", "x", "y", "z"},
    "transform": {"name"},
    "translate": {"value", "x", "y", "z"},
    "rotate": {"value", "x", "y", "z", "angle"},
    "scale": {"value", "x", "y", "z"},
    "matrix": {"value"},
    "lookat": {"origin", "target", "up"},
    "ref": {"id", "name"},
    "default": {"name", "value"},
    "include": {"filename"},
    "path": {"value"},
    "scene": {"version"},
}
#: Segments of the disks and cylinders we tessellate Mitsuba's exact ones into.
SEGMENTS = 1024
#: Includes nested deeper than this are refused (a cycle is refused at once).
MAX_INCLUDE_DEPTH = 16
#: Elements nested deeper than this are refused (the walks over the tree recurse).
MAX_ELEMENT_DEPTH = 64
#: Most files a scene may include in all (a file included twice in each of a chain of
#: files would otherwise be read exponentially often).
MAX_INCLUDES = 1000
#: Longest attribute after ``$name`` substitution (defaults made of defaults double).
MAX_ATTRIBUTE = 100_000
#: Mitsuba's named indices of refraction (its ``ior.h``, Hecht's Optics).
IOR_TABLE = {
    "vacuum": 1.0,
    "helium": 1.000036,
    "hydrogen": 1.000132,
    "air": 1.000277,
    "carbon dioxide": 1.00045,
    "water": 1.333,
    "acetone": 1.36,
    "ethanol": 1.361,
    "carbon tetrachloride": 1.461,
    "glycerol": 1.4729,
    "benzene": 1.501,
    "silicone oil": 1.52045,
    "bromine": 1.661,
    "water ice": 1.31,
    "fused quartz": 1.458,
    "pyrex": 1.470,
    "acrylic glass": 1.49,
    "polypropylene": 1.49,
    "bk7": 1.5046,
    "sodium chloride": 1.544,
    "amber": 1.55,
    "pet": 1.575,
    "diamond": 2.419,
}
#: Mitsuba's default for a shape without a BSDF: diffuse, reflectance 0.5.
DEFAULT_BSDF_NAME = "mitsuba_default_diffuse"
_PARAM = re.compile(r"\$([A-Za-z_][A-Za-z0-9_]*)")
_SPLIT = re.compile(r"[,\s]+")
#: a decimal number as C's strtod reads it (what Mitsuba's parser accepts), finite
_NUMBER = re.compile(r"[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?")


@dataclass
class _Node:
    """One XML element with where it was written."""

    tag: str
    attrs: dict
    line: int
    file: str
    children: list = field(default_factory=list)

    def what(self) -> str:
        """How a message names the element: ``<shape type="sphere">``, ``<float name="x">``."""
        for k in ("type", "name", "id", "filename"):
            if k in self.attrs:
                return f'<{self.tag} {k}="{_short(self.attrs[k])}">'
        return f"<{self.tag}>"


def _short(text, limit: int = 80) -> str:
    text = str(text)
    if not text.isprintable():
        text = text.encode("unicode_escape").decode("ascii")
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _error(node: _Node, message: str) -> SceneError:
    return SceneError(node.file, f"line {node.line}", message)


def _rgb(c) -> str:
    """An RGB triple for a message: ``[0.509, 0.509, 0.509]``."""
    return "[" + ", ".join(f"{float(x):.3g}" for x in c) + "]"


def _unsupported(node: _Node, supported) -> SceneError:
    return _error(
        node,
        f"{node.what()}: not in the supported subset (supported: {', '.join(supported) or 'none'})",
    )


class _Refused(Exception):
    def __init__(self, line: int, message: str):
        self.line, self.message = line, message


def _parse(file: str, data: bytes) -> _Node:
    """The document's root element, every element with its line (expat)."""
    p = expat.ParserCreate()
    top = _Node("#document", {}, 0, file)
    stack = [top]

    def start(tag, attrs):
        if len(stack) > MAX_ELEMENT_DEPTH:
            raise _Refused(p.CurrentLineNumber, f"elements nested deeper than {MAX_ELEMENT_DEPTH}")
        if len(stack) == 1 and tag != "scene":  # (the root: before its attributes, sweep 17)
            raise _Refused(p.CurrentLineNumber, f'<{tag}>: expected a <scene version="3.x"> '
                                                "document")  # fmt: skip
        extra = sorted(set(attrs) - ATTRIBUTES.get(tag, set(attrs)))
        if extra:
            raise _Refused(p.CurrentLineNumber, f'<{tag}>: unexpected attribute "{extra[0]}"')
        n = _Node(tag, attrs, p.CurrentLineNumber, file)
        stack[-1].children.append(n)
        stack.append(n)

    def end(tag):
        stack.pop()

    def doctype(*_):
        raise _Refused(
            p.CurrentLineNumber, "a DOCTYPE declaration: DTDs and entities are not supported"
        )

    p.StartElementHandler = start
    p.EndElementHandler = end
    p.StartDoctypeDeclHandler = doctype
    p.EntityDeclHandler = doctype
    try:
        p.Parse(data, True)
    except expat.ExpatError as e:
        raise SceneError(
            file, f"line {e.lineno}", f"malformed XML: {expat.errors.messages[e.code]}"
        ) from None
    except _Refused as e:
        raise SceneError(file, f"line {e.line}", e.message) from None
    except (LookupError, ValueError) as e:  # an unknown encoding in the XML declaration
        raise SceneError(file, f"line {p.CurrentLineNumber}", f"malformed XML: {e}") from None
    (root,) = top.children
    return root


def _numbers(node: _Node, text: str, counts, what: str) -> list[float]:
    """The numbers of an attribute (separated by commas and/or spaces), ``len in counts``."""
    parts = [x for x in _SPLIT.split(text.strip()) if x]
    try:
        if not all(_NUMBER.fullmatch(x) for x in parts):  # Python alone reads "1_0", "nan"
            raise ValueError
        vals = [float(x) for x in parts]
    except ValueError:
        vals = None
    if vals is None or len(vals) not in counts or not all(math.isfinite(v) for v in vals):
        n = " or ".join(str(c) for c in counts)
        numbers = "number" if tuple(counts) == (1,) else "numbers"
        raise _error(
            node, f'{node.what()}: {what}: expected {n} finite {numbers}, got "{_short(text)}"'
        )
    return vals


# ----------------------------------------------------------------------------- transforms
def rotation(axis, angle_deg) -> np.ndarray:
    """Mitsuba's ``rotate``: counter-clockwise about ``axis`` (right-handed), degrees, by
    its formula ``c I + s [k]x + (1 - c) k k^T`` with ``k`` as given: like Mitsuba (measured,
    3.9) we do not normalise the axis, so only a unit axis gives a rotation."""
    k = np.asarray(axis, float)
    a = math.radians(angle_deg)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    m = np.eye(4)
    m[:3, :3] = math.cos(a) * np.eye(3) + math.sin(a) * kx + (1 - math.cos(a)) * np.outer(k, k)
    return m


def _lookat_matrix(origin, target, up) -> np.ndarray | None:
    """Mitsuba's ``lookat``: columns (left, up, direction, origin); None when degenerate."""
    o, t, u = (np.asarray(v, float) for v in (origin, target, up))
    d = t - o
    if not np.linalg.norm(d) > 0:
        return None
    d = d / np.linalg.norm(d)
    left = np.cross(u, d)
    if not np.linalg.norm(left) > 1e-12 * max(1.0, float(np.linalg.norm(u))):
        return None
    left = left / np.linalg.norm(left)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = left, np.cross(d, left), d, o
    return m


def frame_of(n) -> tuple[np.ndarray, np.ndarray]:
    """Mitsuba's ``Frame3f(n)`` tangents ``(s, t)`` of a unit vector (``coordinate_system``,
    Duff et al. 2017), which its ``cylinder`` uses to place ``p0 -> p1``."""
    x, y, z = (float(c) for c in n)
    sign = math.copysign(1.0, z)
    a = -1.0 / (sign + z)
    b = x * y * a
    s = np.array([1.0 + sign * x * x * a, sign * b, -sign * x])
    t = np.array([b, sign + y * y * a, -y])
    return s, t


@dataclass
class _Transform:
    matrix: np.ndarray
    lookat: tuple | None = None  #: (origin, target, up) when the transform is one lookat


def _transform(node: _Node) -> _Transform:
    m = np.eye(4)
    ops = list(node.children)
    only_lookat = None
    for op in ops:
        a = op.attrs

        def vec(key, default, op=op, a=a):
            return _numbers(op, a[key], (3,), key) if key in a else default

        if op.tag == "translate":
            if "value" in a:
                t = _numbers(op, a["value"], (3,), "value")
            else:
                t = [_numbers(op, a.get(k, "0"), (1,), k)[0] for k in "xyz"]
            step = np.eye(4)
            step[:3, 3] = t
        elif op.tag == "scale":
            if "value" in a:
                s = _numbers(op, a["value"], (1, 3), "value")
                s = s * 3 if len(s) == 1 else s
            else:
                s = [_numbers(op, a.get(k, "1"), (1,), k)[0] for k in "xyz"]
            step = np.diag([*s, 1.0])
        elif op.tag == "rotate":
            if "value" in a:
                axis = _numbers(op, a["value"], (3,), "value")
            else:
                axis = [_numbers(op, a.get(k, "0"), (1,), k)[0] for k in "xyz"]
            if not np.linalg.norm(axis) > 0:
                raise _error(op, f"{op.what()}: expected a non-zero rotation axis")
            angle = _numbers(op, a.get("angle", "0"), (1,), "angle")[0]
            step = rotation(axis, angle)
        elif op.tag == "matrix":
            v = _numbers(op, a.get("value", ""), (9, 16), "value")
            step = np.eye(4)
            if len(v) == 16:
                step = np.array(v).reshape(4, 4)
            else:
                step[:3, :3] = np.array(v).reshape(3, 3)
        elif op.tag == "lookat":
            o, t = vec("origin", None), vec("target", None)
            u = vec("up", None)
            if o is None or t is None:
                raise _error(op, f"{op.what()}: expected origin and target (and up)")
            d = np.asarray(t, float) - np.asarray(o, float)
            if u is None:
                # as Mitsuba 3.9.1 does without up (measured): the first tangent of its
                # frame of the view direction
                length = float(np.linalg.norm(d))
                u = frame_of(d / length)[0].tolist() if length > 0 else [0.0, 1.0, 0.0]
            step = _lookat_matrix(o, t, u)
            if step is None:
                raise _error(
                    op, f"{op.what()}: origin and target coincide or up is parallel to the view"
                )
            if len(ops) == 1:
                only_lookat = (o, t, u)
        else:
            raise _unsupported(op, ("translate", "rotate", "scale", "matrix", "lookat"))
        m = step @ m
    if not np.all(np.isfinite(m)):
        raise _error(node, f"{node.what()}: the transform is not finite")
    return _Transform(m, only_lookat)


# ----------------------------------------------------------------------------- plugins
class _Plugin:
    """One plugin element: its parameters by name, its nested plugins (refs resolved), and
    typed getters that refuse what is not in ``supported``."""

    def __init__(self, reader, node: _Node, supported, nested=()):
        self.node, self.reader = node, reader
        self.type = node.attrs.get("type", "")
        self.props: dict[str, _Node] = {}
        self.objects: list[tuple[_Node, _Node]] = []  # (element or ref, the plugin)
        for c in node.children:
            if c.tag in PROPERTY_TAGS or c.tag == "transform":
                name = c.attrs.get("name")
                if not name:
                    raise _error(c, f"<{c.tag}>: expected a name attribute")
                if name in self.props:
                    raise _error(c, f'{c.what()}: "{_short(name)}" given twice in {node.what()}')
                if name not in supported:
                    raise _error(
                        c,
                        f"{c.what()} in {node.what()}: not in the supported subset (supported: "
                        f"{', '.join(supported) or 'none'})",
                    )
                self.props[name] = c
            elif c.tag == "ref":
                target = reader.lookup(c)
                self.objects.append((c, target))
            elif c.tag in OBJECT_TAGS:
                self.objects.append((c, c))
            else:
                raise _error(
                    c,
                    f"<{c.tag}> in {node.what()}: not in the supported subset (supported: "
                    f"{', '.join([*PROPERTY_TAGS, 'transform', 'ref', *nested])})",
                )
        for c, obj in self.objects:
            if obj.tag not in nested:
                raise _error(
                    c,
                    f"{obj.what()} in {node.what()}: not in the supported subset (supported: "
                    f"{', '.join(nested) or 'nothing nested'})",
                )

    def nested(self, tag) -> list[tuple[_Node, _Node]]:
        return [(c, o) for c, o in self.objects if o.tag == tag]

    def one(self, tag) -> tuple[_Node, _Node] | None:
        found = self.nested(tag)
        if len(found) > 1:
            raise _error(found[1][0], f"a second <{tag}> in {self.node.what()}: expected one")
        return found[0] if found else None

    def _prop(self, name, tags):
        c = self.props.get(name)
        if c is not None and c.tag not in tags:
            raise _error(c, f"{c.what()}: expected {' or '.join(f'<{t}>' for t in tags)}")
        return c

    def value(self, c) -> str:
        if "value" not in c.attrs:
            raise _error(c, f"{c.what()}: expected a value attribute")
        return c.attrs["value"]

    def float(self, name, default=None):
        c = self._prop(name, ("float", "integer"))
        if c is None:
            return default
        return _numbers(c, self.value(c), (1,), "value")[0]

    def integer(self, name, default=None):
        c = self._prop(name, ("integer",))
        if c is None:
            return default
        text = self.value(c).strip()
        try:
            if not re.fullmatch(r"-?[0-9]+", text):  # as Mitsuba parses (not "+4", "1_0")
                raise ValueError
            return int(text)
        except ValueError:
            raise _error(
                c, f'{c.what()}: expected an integer, got "{_short(c.attrs["value"])}"'
            ) from None

    def boolean(self, name, default=None):
        c = self._prop(name, ("boolean",))
        if c is None:
            return default
        v = self.value(c).strip().lower()
        if v not in ("true", "false"):
            raise _error(c, f'{c.what()}: expected true or false, got "{_short(c.attrs["value"])}"')
        return v == "true"

    def string(self, name, default=None):
        c = self._prop(name, ("string",))
        return default if c is None else self.value(c)

    def vector(self, name, default=None):
        c = self._prop(name, ("point", "vector"))
        if c is None:
            return default
        xyz = [k for k in "xyz" if k in c.attrs]
        if "value" in c.attrs:
            if xyz:
                raise _error(c, f"{c.what()}: a value and {', '.join(xyz)}: expected one way")
            return _numbers(c, c.attrs["value"], (3,), "value")
        if len(xyz) < 3:
            missing = ", ".join(k for k in "xyz" if k not in c.attrs)
            raise _error(c, f"{c.what()}: expected a value or x, y and z (no {missing})")
        return [_numbers(c, c.attrs[k], (1,), k)[0] for k in "xyz"]

    def colour(self, name, default=None, emitted=False):
        """An rgb, a uniform spectrum or a float, as linear RGB (a list of 3).  ``emitted``:
        an emitter's intensity, radiance or irradiance, where Mitsuba's RGB variants read
        a uniform spectrum as that much of its D65 illuminant (:data:`D65_RGB`), not
        grey (sweep 17: a point light's ``<spectrum value="15"/>`` rendered 0.2 too dark in
        red here); rgb and float values are grey there too."""
        c = self._prop(name, ("rgb", "spectrum", "float", "integer"))
        if c is None:
            return default
        if c.tag == "spectrum" and "filename" in c.attrs:
            raise _error(c, f"{c.what()}: a spectrum from a file is not in the supported subset")
        text = self.value(c)
        if c.tag == "spectrum" and ":" in text:
            raise _error(
                c,
                f"{c.what()}: a sampled spectrum is not in the supported subset (rgb or one value)",
            )
        v = _numbers(c, text, (1, 3) if c.tag == "rgb" else (1,), "value")
        if emitted and c.tag == "spectrum":
            return [v[0] * k for k in D65_RGB]
        return v * 3 if len(v) == 1 else v

    def reflectance(self, name, default=None):
        """:meth:`colour` of a reflectance or transmittance: each value from 0 to 1, as
        Mitsuba checks them (a negative one once became a black surface here)."""
        v = self.colour(name, default)
        c = self.props.get(name)
        if c is not None and not all(0.0 <= x <= 1.0 for x in v):
            raise _error(
                c,
                f"{c.what()}: expected values from 0 to 1 (a reflectance), got "
                f'"{_short(self.value(c))}"',
            )
        return v

    def transform(self, name) -> _Transform | None:
        c = self._prop(name, ("transform",))
        return None if c is None else _transform(c)


# ----------------------------------------------------------------------------- materials
@dataclass
class _Lobes:
    """A BSDF as the sum of the lobes our materials have."""

    diffuse: np.ndarray = field(default_factory=lambda: np.zeros(3))
    checker: tuple | None = None  #: (c0, c1, scale)
    mirror: np.ndarray = field(default_factory=lambda: np.zeros(3))
    dielectric: tuple | None = None  #: (ior, kr, kt)
    twosided: bool = False
    specular: np.ndarray = field(default_factory=lambda: np.zeros(3))  #: a Phong lobe's k_s
    shininess: float | None = None  #: its exponent n
    bitmap: tuple | None = None  #: (file, su, sv): an image and its to_uv scales
    #: False: ``dielectric`` is our non-Fresnel pair, (ior, mirror, transmission)
    fresnel: bool = True

    def scaled(self, w: float, node: _Node | None = None) -> _Lobes:
        if self.bitmap is not None and w != 1.0:
            raise _error(
                node,
                f"{node.what()}: a bitmap blended with weight {w:g}: our image textures "
                "have no weight; not in the supported subset",
            )
        ck = (
            None
            if self.checker is None
            else (self.checker[0] * w, self.checker[1] * w, self.checker[2])
        )
        de = (
            None
            if self.dielectric is None
            else (self.dielectric[0], self.dielectric[1] * w, self.dielectric[2] * w)
        )
        return replace(
            self,
            diffuse=self.diffuse * w,
            checker=ck,
            mirror=self.mirror * w,
            dielectric=de,
            specular=self.specular * w,
        )

    def plus(self, o: _Lobes, node: _Node) -> _Lobes:
        def clash(why):
            return _error(node, f"{node.what()}: no material of ours is this sum ({why})")

        if self.checker and o.checker and self.checker[2] != o.checker[2]:
            raise clash("two checkerboards of different scales")
        if self.dielectric and o.dielectric and self.dielectric[0] != o.dielectric[0]:
            raise clash("two dielectrics of different indices of refraction")
        if self.twosided != o.twosided:
            raise clash("a two-sided and a one-sided BSDF")
        if self.shininess and o.shininess and self.shininess != o.shininess:
            raise clash("two rough conductors of different roughness")
        if (self.bitmap or o.bitmap) and (
            (self.bitmap and o.bitmap)
            or self.checker
            or o.checker
            or (self.diffuse + o.diffuse).max() > 0
        ):
            raise clash("an image texture and another diffuse colour: ours replaces it")
        ck = self.checker or o.checker
        if self.checker and o.checker:
            ck = (self.checker[0] + o.checker[0], self.checker[1] + o.checker[1], ck[2])
        de = self.dielectric or o.dielectric
        if self.dielectric and o.dielectric:
            de = (de[0], self.dielectric[1] + o.dielectric[1], self.dielectric[2] + o.dielectric[2])
        out = _Lobes(
            self.diffuse + o.diffuse,
            ck,
            self.mirror + o.mirror,
            de,
            self.twosided,
            self.specular + o.specular,
            self.shininess or o.shininess,
            self.bitmap or o.bitmap,
        )
        if not (self.fresnel and o.fresnel) and (
            (self.dielectric and o.dielectric) or (self.mirror + o.mirror).max() > 0
        ):
            raise clash("a mirror or a dielectric added to our non-Fresnel mirror and refraction")
        if not (self.fresnel and o.fresnel):
            return replace(out, fresnel=False)
        if out.dielectric and out.mirror.max() > 0:
            ior, kr, kt = out.dielectric
            if kr.max() > 0:
                raise clash("a mirror and a dielectric: our mirror weight is the dielectric's")
            # a mirror beside a dielectric that only refracts (what the export writes for
            # our non-Fresnel mirror + transmission): that pair, nearest (Mitsuba's
            # refraction is weighted by 1 - F, ours by the transmission alone)
            return replace(out, dielectric=(ior, out.mirror, kt), mirror=np.zeros(3), fresnel=False)
        return out

    def material(self) -> dict:
        m = {}
        if self.bitmap is not None:
            m["texture"] = {"file": self.bitmap[0], "scale": self.bitmap[1]}
        if self.checker is not None:
            c0, c1, s = self.checker
            m["checker"] = {
                "colors": [(c0 + self.diffuse).tolist(), (c1 + self.diffuse).tolist()],
                "scale": s,
            }
        elif self.diffuse.max() > 0:
            m["diffuse"] = self.diffuse.tolist()
        if self.dielectric is not None:
            ior, kr, kt = self.dielectric
            m.update(fresnel=self.fresnel, ior=ior, mirror=kr.tolist(), transmission=kt.tolist())
        elif self.mirror.max() > 0:
            m["mirror"] = self.mirror.tolist()
        if self.shininess is not None:
            m.update(specular=self.specular.tolist(), shininess=self.shininess)
        if self.twosided:
            m["twosided"] = True
        return m


def _under_coat(d, nonlinear: bool, r_int: float, t: float, eta: float) -> np.ndarray:
    """(3,) the diffuse of a base ``d`` (3,) under a plastic's coat, at normal incidence:
    Mitsuba's ``d / (1 - R_int)`` (``nonlinear``: ``d / (1 - d R_int)``), times the coat's
    transmittance ``t`` in and out, over ``eta^2``."""
    base = d / (1.0 - d * r_int) if nonlinear else d / (1.0 - r_int)
    return base * t * t / (eta * eta)


def _material_none(p: _Plugin) -> None:
    """A (rough) conductor's ``material`` must be "none": its reflectance is then
    ``specular_reflectance``; a measured metal's Fresnel colour is not in the subset."""
    mat = p.string("material", "none")
    if mat != "none":
        raise _error(
            p.props["material"],
            f'<string name="material" value="{_short(mat)}">: only "none" (reflectance '
            "specular_reflectance, no measured metal) is in the supported subset",
        )


# ----------------------------------------------------------------------------- the reader
class _Reader:
    def __init__(self, path: Path, params: dict | None):
        self.path = path
        self.file = str(path)
        self.params = dict(params or {})
        self.ids: dict[str, _Node] = {}
        self.items: list[_Node] = []
        self.digest = hashlib.sha256()
        self.where: dict[str, _Node] = {}  # scene-dict key -> the element it came from
        self.materials: dict[str, dict] = {}
        self.material_of: dict[int, str] = {}  # id(bsdf node) -> material name
        self.textures: dict[int, tuple] = {}
        self.lobes_of: dict[str, _Lobes] = {}
        self.n_includes = 0
        self.included: dict[Path, None] = {}  # the <include>d files, each once, in order
        self.resolving: list[_Node] = []  # the BSDFs being read, outermost first
        self.search: list[Path] = []  # <path> folders, in the order given

    # ------------------------------------------------------------------- reading
    def read(self) -> None:
        data = read_scene_bytes(self.path, "a Mitsuba XML file", "a Mitsuba XML file not found")
        self.digest.update(data)
        root = _parse(self.file, data)
        self.expand(root, [self.path.resolve()])

    def scene_root(self, root: _Node) -> None:
        if root.tag != "scene":
            raise _error(root, f'<{root.tag}>: expected a <scene version="3.x"> document')
        version = root.attrs.get("version", "")
        # Mitsuba 3 reads 2.x documents as its own (its parser upgrades only those before
        # 2.0, Mitsuba 0.x's camelCase names): so do we
        if not re.fullmatch(r"[23](\.\d+){0,2}", version):
            raise _error(
                root,
                f'<scene version="{_short(version)}">: expected version 2.x or 3.x (Mitsuba 2 '
                "and 3 scenes; Mitsuba 0.x files need Mitsuba's upgrade first)",
            )

    def expand(self, root: _Node, stack: list) -> None:
        self.scene_root(root)
        for c in root.children:
            if c.tag == "default":
                a = c.attrs
                if set(a) != {"name", "value"}:
                    raise _error(c, "<default>: expected exactly a name and a value attribute")
                if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", a["name"]):
                    raise _error(c, f'<default name="{_short(a["name"])}">: expected a parameter '
                                 "name (letters, digits, _), as $name refers to it")  # fmt: skip
                self.params.setdefault(a["name"], self.substitute(c, a["value"]))
            elif c.tag == "include":
                self.include(c, stack)
            elif c.tag == "path":
                self.search_path(c)
            else:
                node = self.substituted(c, 0)
                self.register(node)
                self.items.append(node)

    def search_path(self, c: _Node) -> None:
        """``<path value="FOLDER"/>``: Mitsuba's file resolver looks for files there too
        (FOLDER relative to the file that names it)."""
        value = self.substitute(c, c.attrs.get("value", ""))
        if not value:
            raise _error(c, "<path>: expected a value attribute (a folder)")
        folder = Path(c.file).parent / value
        if not folder.is_dir():  # Mitsuba's resolver takes it all the same
            warn(self.file, c.line, f'<path value="{_short(value)}">: {folder} is no folder; '
                                    "nothing is looked for there")  # fmt: skip
            return
        self.search.append(folder)

    def find_file(self, n: _Node, name: str) -> Path | None:
        """The file ``name`` of element ``n``, as Mitsuba's resolver finds it: beside the
        file naming it, beside the scene file, then in the ``<path>`` folders (the last
        given first: each is put in front); None where it is nowhere.  (Mitsuba puts the
        <path> folders before the scene's own: the order matters only for a name that
        is in several of them.)"""
        if Path(name).is_absolute():
            return Path(name) if Path(name).exists() else None
        for folder in (Path(n.file).parent, self.path.parent, *reversed(self.search)):
            if (folder / name).exists():
                return folder / name
        return None

    def include(self, c: _Node, stack: list) -> None:
        name = self.substitute(c, c.attrs.get("filename", ""))
        if not name:
            raise _error(c, "<include>: expected a filename attribute")
        p = self.find_file(c, name) or Path(c.file).parent / name
        try:
            real = p.resolve()
        except (OSError, RuntimeError, ValueError) as e:
            raise _error(
                c, f'<include filename="{_short(name)}">: cannot look it up: {e}'
            ) from None
        if real in stack:
            loop = stack[stack.index(real) :]
            what = (
                "includes itself"
                if len(loop) == 1
                else "closes a cycle: " + " -> ".join(q.name for q in [*loop, real])
            )
            raise _error(c, f'<include filename="{_short(name)}">: {what} (a cycle)')
        if len(stack) > MAX_INCLUDE_DEPTH:
            raise _error(c, f"<include>: includes nested deeper than {MAX_INCLUDE_DEPTH}")
        self.n_includes += 1
        if self.n_includes > MAX_INCLUDES:
            raise _error(c, f"<include>: more than {MAX_INCLUDES} includes in all")
        if p.is_dir():
            raise _error(c, f'<include filename="{_short(name)}">: {p} is a folder, not a file')
        if not p.is_file():
            raise _error(c, f'<include filename="{_short(name)}">: not found (looked for {p})')
        data = read_scene_bytes(
            p, "an included Mitsuba XML file", "an included Mitsuba XML file not found"
        )
        self.digest.update(data)
        self.included.setdefault(p, None)
        self.expand(_parse(str(p), data), [*stack, real])

    def substitute(self, node: _Node, text: str) -> str:
        def sub(m):
            k = m.group(1)
            if k not in self.params:
                raise _error(
                    node,
                    f'{node.what()}: parameter ${k} is not defined (<default name="{k}" '
                    'value="..."/> defines it)',
                )
            return self.params[k]

        if "$" not in text:
            return text
        out = _PARAM.sub(sub, text)
        if len(out) > MAX_ATTRIBUTE:
            raise _error(
                node,
                f"{node.what()}: $name substitution makes more than {MAX_ATTRIBUTE} characters",
            )
        return out

    def substituted(self, node: _Node, depth: int) -> _Node:
        attrs = {k: self.substitute(node, v) for k, v in node.attrs.items()}
        out = _Node(node.tag, attrs, node.line, node.file)
        if node.tag in ("default", "include"):
            raise _error(node, f"<{node.tag}>: only at the top level of a <scene>")
        out.children = [self.substituted(c, depth + 1) for c in node.children]
        return out

    def register(self, node: _Node) -> None:
        if node.tag in OBJECT_TAGS and "id" in node.attrs:
            k = node.attrs["id"]
            if k in self.ids:
                first = self.ids[k]
                raise _error(
                    node, f'id "{_short(k)}" is already defined ({first.file}: line {first.line})'
                )
            self.ids[k] = node
        for c in node.children:
            self.register(c)

    def lookup(self, ref: _Node) -> _Node:
        k = ref.attrs.get("id")
        if k is None:
            raise _error(ref, "<ref>: expected an id attribute")
        if k not in self.ids:
            raise _error(ref, f'<ref id="{_short(k)}">: no element has this id')
        return self.ids[k]

    # ------------------------------------------------------------------- conversion
    def convert(self) -> dict:
        data = {"render": {}, "materials": {}, "lights": [], "objects": []}
        self.data = data
        sensors, integrators, shapes, emitters, bsdfs = [], [], [], [], []
        for n in self.items:
            bucket = {
                "sensor": sensors,
                "integrator": integrators,
                "shape": shapes,
                "emitter": emitters,
                "bsdf": bsdfs,
                "texture": [],
            }.get(n.tag)
            if n.tag == "boolean" and n.attrs.get("name") == "embree_use_robust_intersection":
                # a property of the scene itself (Mitsuba 3's docs): our Embree scenes are
                # always robust (RTC_SCENE_FLAG_ROBUST), so either value renders as ours
                if n.attrs.get("value", "").strip().lower() not in ("true", "false"):
                    raise _error(n, f"{n.what()}: expected true or false")
                continue
            if bucket is None:
                raise _error(
                    n,
                    f"{n.what()}: not in the supported subset (supported at the top level: "
                    "default, include, integrator, sensor, shape, bsdf, texture, emitter)",
                )
            bucket.append(n)
        if len(integrators) > 1:
            raise _error(integrators[1], "a second <integrator>: expected one")
        self.hide_emitters = False
        self.integrator(integrators[0] if integrators else None)
        if not sensors:
            raise SceneError(
                self.file, "", "no <sensor>: expected one (perspective or orthographic)"
            )
        if len(sensors) > 1:
            raise _error(sensors[1], "a second <sensor>: only one sensor is supported")
        self.sensor(sensors[0])
        for n in bsdfs:
            self.material(n)
        for n in emitters:
            self.emitter(n)
        for n in shapes:
            self.shape(n)
        data["materials"] = self.materials
        self.warn_nearest(integrators[0] if integrators else None)
        return data

    def warn_nearest(self, integrator: _Node | None) -> None:
        """A warning for each approximation the reading took where it changes the image
        (README, "Mitsuba 3 XML"): Mitsuba's ``path`` integrator (also the default) with
        bounces, in a scene whose surfaces scatter light diffusely (diffuse interreflection,
        which our Whitted tree does not trace); a reconstruction filter other than a box
        (Mitsuba's default is a gaussian)."""
        kind = "path" if integrator is None else integrator.attrs.get("type")
        rough = [k for k, lo in self.lobes_of.items()
                 if lo.diffuse.max() > 0 or lo.checker is not None or lo.shininess]  # fmt: skip
        if kind == "path" and self.data["render"]["max_depth"] > 0 and rough:
            where = integrator.line if integrator is not None else None
            what = '<integrator type="path">' if integrator is not None else "no <integrator>"
            warn(
                self.file,
                where,
                f"{what} (Mitsuba's path tracer) read as our Whitted tree of max_depth "
                f"{self.data['render']['max_depth']}: mirror and refraction rays only, none "
                "of the light that surfaces scatter diffusely or glossily onto others ("
                f"{', '.join(rough[:3])}{', ...' if len(rough) > 3 else ''}): nearest",
            )
        if self.rfilter != "box":
            warn(
                self.file,
                self.rfilter_line,
                f"the {self.rfilter} reconstruction filter"
                f"{' (Mitsuba default)' if self.rfilter_line is None else ''} read as our box "
                "filter: edges about half a pixel sharper (nearest)",
            )

    def integrator(self, n: _Node | None) -> None:
        r = self.data["render"]
        if n is None:  # Mitsuba's default: path, max_depth -1
            r["max_depth"] = LIMITS["max_depth"][1]
            return
        self.where["render.max_depth"] = n
        kind = n.attrs.get("type", "")
        if kind in ("moment", "aov"):  # Mitsuba's image is its nested integrator's
            p = _Plugin(self, n, ("aovs",) if kind == "aov" else (), ("integrator",))
            if kind == "aov":
                p.string("aovs")
            inner = p.one("integrator")
            if inner is None:
                raise _error(n, f"{n.what()}: expected the integrator it wraps")
            warn(self.file, n.line, f"{n.what()}: its nested {inner[1].what()} is rendered "
                                    f"(the {kind} images are Mitsuba's own outputs)")  # fmt: skip
            self.integrator(inner[1])
            return
        if kind == "direct":
            p = _Plugin(
                self, n, ("emitter_samples", "bsdf_samples", "shading_samples", "hide_emitters")
            )
            r["max_depth"] = 0
        elif kind == "path":
            p = _Plugin(self, n, ("max_depth", "rr_depth", "hide_emitters"))
            md = p.integer("max_depth", -1)
            if md == -1:
                r["max_depth"] = LIMITS["max_depth"][1]
            elif md < 2:
                raise _error(
                    p.props["max_depth"],
                    f'<integer name="max_depth" value="{md}">: renders no lit surface; '
                    "expected -1 or at least 2 (2 is direct light only, our max_depth 0)",
                )
            else:
                r["max_depth"] = min(md - 2, LIMITS["max_depth"][1])
        else:
            raise _unsupported(n, INTEGRATORS)
        for k in ("emitter_samples", "bsdf_samples", "shading_samples", "rr_depth"):
            p.integer(k)  # read (their type checked), not used: they change only the noise
        es = p.integer("emitter_samples", 1) if kind == "direct" else 1
        if es != 1:  # ... but for delta lights (ours are all delta lights)
            warn(
                self.file,
                p.props["emitter_samples"].line,
                f"emitter_samples {es}: Mitsuba 3's direct integrator counts each of its "
                f"samples of a point, spot or directional light at full weight, so its image "
                f"of this scene is {es}x as bright (measured with 3.9.1); read as 1, our "
                "image is the scene's (compare with Mitsuba at emitter_samples 1)",
            )
        self.hide_emitters = bool(p.boolean("hide_emitters", False))

    def sensor(self, n: _Node) -> None:
        kind = n.attrs.get("type", "")
        self.where["camera"] = n
        common = ("to_world", "near_clip", "far_clip")
        if kind == "perspective":
            p = _Plugin(
                self,
                n,
                (
                    *common,
                    "fov",
                    "fov_axis",
                    "focal_length",
                    "focus_distance",
                    "principal_point_offset_x",
                    "principal_point_offset_y",
                ),
                ("film", "sampler"),
            )
        elif kind == "orthographic":
            p = _Plugin(self, n, common, ("film", "sampler"))
        else:
            raise _unsupported(n, SENSORS)
        for k in ("near_clip", "far_clip"):
            p.float(k)
        width, height = self.film(p.one("film"))
        self.sampler(p.one("sampler"))
        aspect = width / height
        t = p.transform("to_world") or _Transform(np.eye(4))
        m = t.matrix
        c0, c1, c2, o = m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3]
        where = p.props.get("to_world", n)
        if abs(m[3] - [0, 0, 0, 1]).max() > 0:
            raise _error(where, f"{where.what()}: expected an affine transform (last row 0 0 0 1)")
        cam = {"type": kind}
        if kind == "perspective":
            lin = m[:3, :3]
            if not (np.allclose(lin.T @ lin, np.eye(3), atol=1e-6) and np.linalg.det(lin) > 0):
                raise _error(
                    where,
                    f"{where.what()} of a perspective sensor: expected a rotation and "
                    "translation (no scale, shear or mirror)",
                )
            if t.lookat is not None:
                o, target, up = t.lookat
                cam.update(position=list(o), look_at=list(target), up=list(up))
            else:
                cam.update(position=o.tolist(), look_at=(o + c2).tolist(), up=c1.tolist())
            p.float("focus_distance")  # read, not used: a pinhole camera has no focus
            fov, axis = self.perspective_fov(n, p)
            tan = math.tan(math.radians(fov) / 2)
            if axis == "smaller":
                axis = "y" if aspect >= 1 else "x"
            elif axis == "larger":
                axis = "x" if aspect >= 1 else "y"
            if axis == "x":
                ty = tan / aspect
            elif axis == "y":
                ty = tan
            elif axis == "diagonal":
                ty = tan / math.sqrt(1 + aspect * aspect)
            else:
                raise _error(
                    p.props["fov_axis"],
                    f'<string name="fov_axis" value="{_short(axis)}">: expected x, y, diagonal, '
                    "smaller or larger",
                )
            ox = p.float("principal_point_offset_x", 0.0)
            oy = p.float("principal_point_offset_y", 0.0)
            if ox == 0 and oy == 0:
                cam["fov"] = fov if axis == "y" else math.degrees(2 * math.atan(ty))
            else:
                tx = ty * aspect
                cx, cy = ox * 2 * tx, -oy * 2 * ty
                cam.update(z_prp=0.0, z_vp=-1.0, window=[cx - tx, cx + tx, cy - ty, cy + ty])
        else:
            cam.update(self.parallel(where, c0, c1, c2, o, aspect))
        self.data["camera"] = cam

    @staticmethod
    def perspective_fov(n: _Node, p) -> tuple[float, str]:
        """(fov in degrees, its axis) of a perspective sensor as Mitsuba 3 reads them
        (``parse_fov``): ``fov`` and ``fov_axis`` (default x), or else ``focal_length``
        (default "50mm") on a 36 x 24 mm film, its fov along the diagonal."""
        if "fov" in p.props and "focal_length" in p.props:
            raise _error(n, f"{n.what()}: expected a fov or a focal_length, not both")
        if "fov" in p.props:
            fov = p.float("fov")
            if not 0 < fov < 180:
                raise _error(
                    p.props["fov"], f"{p.props['fov'].what()}: expected 0 < fov < 180, got {fov:g}"
                )
            return fov, p.string("fov_axis", "x")
        text = p.string("focal_length", "50mm")
        where = p.props.get("focal_length", n)
        try:
            f = float(text[:-2] if text.endswith("mm") else text)
        except ValueError:
            f = math.nan
        if not (math.isfinite(f) and f > 0):
            raise _error(where, f'{where.what()}: expected a focal length like "50mm", got '
                                f'"{_short(text)}"')  # fmt: skip
        return math.degrees(2 * math.atan(math.sqrt(36 * 36 + 24 * 24) / (2 * f))), "diagonal"

    @staticmethod
    def parallel(where: _Node, c0, c1, c2, o, aspect: float) -> dict:
        """Our camera for Mitsuba's ``orthographic`` sensor of ``to_world`` columns c0,
        c1, c2 and origin o (each (3,)): film x along -c0, y along c1 (equal lengths:
        square pixels), rays along c2 from the plane z = 0.  Where c2 leans out of the
        normal of (c0, c1), an oblique projection: ``L1 = |c2's part in the plane| /
        |its normal part|``, ``phi`` its direction from our right; the inverse of
        :func:`raytrace.camera.mitsuba_parallel_to_world`, which the export writes."""
        n0, n1 = float(np.linalg.norm(c0)), float(np.linalg.norm(c1))
        ok = min(n0, n1) > 0 and abs(c0 @ c1) < 1e-6 * n0 * n1 and abs(n0 / n1 - 1) < 1e-6
        if ok:
            right, up = -c0 / n0, c1 / n1
            a, b = float(c2 @ right), float(c2 @ up)
            normal = c2 - a * right - b * up
            s = float(np.linalg.norm(normal))
            # our frame: forward = up x right (a view towards -z has right +x, up +y)
            ok = s > 1e-9 * float(np.linalg.norm(c2)) and normal @ np.cross(up, right) > 0
        if not ok:
            raise _error(
                where,
                f"{where.what()} of an orthographic sensor: expected a rotation, translation, "
                "a scale with equal x and y factors (square pixels) and, for an oblique "
                "view, a shear of z (no mirror, no shear of x and y)",
            )
        fwd, a, b = normal / s, a / s, b / s
        cam = {"up": up.tolist(), "view_height": 2 * n1 / aspect}
        l1 = math.hypot(a, b)
        if l1 < 1e-12:
            cam.update(position=o.tolist(), look_at=(o + fwd).tolist())
            return cam
        # Our oblique rays start `distance` (here 1) in front of the projection plane
        # through look_at, along fwd + L1 (cos phi right + sin phi up): from Mitsuba's
        # plane z = 0 when look_at = o + c2 / s.
        look = o + fwd + a * right + b * up
        cam.update(
            type="oblique",
            position=(look - fwd).tolist(),
            look_at=look.tolist(),
            alpha=math.degrees(math.atan2(1.0, l1)),
            phi=math.degrees(math.atan2(b, a)),
        )
        return cam

    def film(self, found) -> tuple[int, int]:
        r = self.data["render"]
        self.rfilter, self.rfilter_line = "gaussian", None  # Mitsuba's default filter
        if found is None:
            r["width"], r["height"] = 768, 576
            return 768, 576
        c, n = found
        if n.attrs.get("type") not in FILMS:
            raise _unsupported(n, FILMS)
        p = _Plugin(
            self,
            n,
            ("width", "height", "pixel_format", "component_format", "file_format", "sample_border",
             "banner"),
            ("rfilter",),
        )  # fmt: skip
        for k in ("pixel_format", "component_format", "file_format"):
            p.string(k)
        p.boolean("sample_border")
        p.boolean("banner")  # (Mitsuba 0.x / 2's film banner: nothing of the image)
        rf = p.one("rfilter")
        if rf is not None and rf[1].attrs.get("type") not in RFILTERS:
            raise _unsupported(rf[1], RFILTERS)
        if rf is not None:
            self.rfilter, self.rfilter_line = rf[1].attrs["type"], rf[1].line
        w, h = p.integer("width", 768), p.integer("height", 576)
        self.where["render.width"] = p.props.get("width", n)
        self.where["render.height"] = p.props.get("height", n)
        r["width"], r["height"] = w, h
        lo, hi = LIMITS["width"]
        if not (lo <= w <= hi and lo <= h <= hi):
            raise _error(n, f"{n.what()}: expected width and height in [{lo}, {hi}], got {w}x{h}")
        return w, h

    def sampler(self, found) -> None:
        r = self.data["render"]
        r["spp"] = 4  # Mitsuba's default sample_count
        if found is None:
            return
        c, n = found
        if n.attrs.get("type") not in SAMPLERS:
            raise _unsupported(n, SAMPLERS)
        p = _Plugin(self, n, ("sample_count", "seed", "jitter"))
        r["spp"] = p.integer("sample_count", 4)
        self.where["render.spp"] = p.props.get("sample_count", n)
        seed = p.integer("seed")
        if seed is not None:
            r["seed"] = seed
            self.where["render.seed"] = p.props["seed"]
        jitter = p.boolean("jitter")
        if jitter is not None:
            r["jitter"] = jitter

    # ------------------------------------------------------------------- BSDFs
    def lobes(self, n: _Node) -> _Lobes:
        """The lobes of BSDF ``n``; SceneError when it contains itself through <ref>s."""
        if any(x is n for x in self.resolving):
            raise _error(n, f"{n.what()}: contains itself through <ref> (a cycle)")
        self.resolving.append(n)
        try:
            return self._lobes(n)
        finally:
            self.resolving.pop()

    def _lobes(self, n: _Node) -> _Lobes:
        kind = n.attrs.get("type", "")
        if kind == "diffuse":
            p = _Plugin(self, n, ("reflectance",), ("texture",))
            tex = p.one("texture")
            if tex is not None:
                if "reflectance" in p.props:
                    raise _error(tex[0], f"{n.what()}: a reflectance and a texture: expected one")
                if tex[1].attrs.get("type") == "bitmap":
                    return _Lobes(bitmap=self.bitmap(tex[1]))
                return _Lobes(checker=self.checker(tex[1]))
            return _Lobes(diffuse=np.array(p.reflectance("reflectance", [0.5] * 3)))
        if kind == "conductor":
            p = _Plugin(self, n, ("material", "specular_reflectance"))
            _material_none(p)
            return _Lobes(mirror=np.array(p.reflectance("specular_reflectance", [1.0] * 3)))
        if kind == "roughconductor":
            return self.rough(n)
        if kind == "plastic":
            return self.plastic(n)
        if kind == "roughplastic":
            return self.rough_plastic(n)
        if kind == "dielectric":
            p = _Plugin(
                self, n, ("int_ior", "ext_ior", "specular_reflectance", "specular_transmittance")
            )
            ior = self.ior(p, "int_ior", "bk7") / self.ior(p, "ext_ior", "air")
            kr = np.array(p.reflectance("specular_reflectance", [1.0] * 3))
            kt = np.array(p.reflectance("specular_transmittance", [1.0] * 3))
            return _Lobes(dielectric=(ior, kr, kt))
        if kind == "twosided":
            p = _Plugin(self, n, (), ("bsdf",))
            inner = p.nested("bsdf")
            if len(inner) != 1:
                raise _error(
                    n, f"{n.what()}: expected exactly one nested <bsdf> (one for both sides)"
                )
            lo = self.lobes(inner[0][1])
            if lo.dielectric is not None:
                raise _error(n, f"{n.what()}: of a transmissive BSDF (Mitsuba refuses it too)")
            return replace(lo, twosided=True)
        if kind == "blendbsdf":
            p = _Plugin(self, n, ("weight",), ("bsdf",))
            inner = p.nested("bsdf")
            if len(inner) != 2:
                raise _error(n, f"{n.what()}: expected two nested <bsdf>")
            if "weight" in p.props and p.props["weight"].tag not in ("float", "integer"):
                raise _error(p.props["weight"], "a textured weight is not in the supported subset")
            w = p.float("weight", 0.5)
            if not 0 <= w <= 1:
                raise _error(
                    p.props["weight"], f'<float name="weight">: expected 0 ... 1, got {w:g}'
                )
            a, b = (self.lobes(o) for _, o in inner)
            out = a.scaled(1 - w, n).plus(b.scaled(w, n), n)
            if not out.fresnel and a.fresnel and b.fresnel:
                warn(
                    self.file,
                    n.line,
                    f"{n.what()} of a mirror and a dielectric that only refracts read as our "
                    "mirror + transmission without Fresnel (Mitsuba weights the refraction by "
                    "1 - F, ours by the transmission alone): nearest",
                )
            return out
        raise _unsupported(n, BSDFS)

    def plastic(self, n: _Node) -> _Lobes:
        """A smooth ``plastic`` (a diffuse base under a dielectric coat) as the nearest
        lobes of ours, its Fresnel terms taken at normal incidence: ``mirror = F0
        specular_reflectance`` and ``diffuse = d' (1 - F0)^2 / eta^2``, with Mitsuba's
        ``d' = d / (1 - F_dr)`` (``nonlinear``: ``d / (1 - d F_dr)``), F_dr the coat's
        diffuse reflectance from inside (Mitsuba's ``plastic.cpp``; here by quadrature of
        the Fresnel term, where Mitsuba uses a fit within 0.1 %).  Said in a warning:
        Mitsuba's coat reflects more, and lets less light through, at grazing angles."""
        from ..shading.microfacet import fresnel

        p = _Plugin(
            self,
            n,
            ("diffuse_reflectance", "specular_reflectance", "int_ior", "ext_ior", "nonlinear",
             "specular_sampling_weight"),
        )  # fmt: skip
        eta, d, ks, nonlinear = self.coat(p)
        f0 = float(fresnel(np.ones(1), eta)[0])
        mu = (np.arange(4096) + 0.5) / 4096  # F_dr = integral of 2 F(mu; 1/eta) mu dmu
        fdr = float(np.mean(2.0 * fresnel(mu, 1.0 / eta) * mu))
        diffuse = _under_coat(d, nonlinear, fdr, 1.0 - f0, eta)
        warn(
            self.file,
            n.line,
            f"{n.what()} read as diffuse {_rgb(diffuse)} and mirror {_rgb(ks * f0)} (its "
            "coat's Fresnel terms at normal incidence; Mitsuba's coat reflects more at "
            "grazing angles): nearest",
        )
        return _Lobes(diffuse=diffuse, mirror=ks * f0)

    def rough_plastic(self, n: _Node) -> _Lobes:
        """A ``roughplastic`` as the nearest lobes of ours, its rough coat's terms taken
        at normal incidence as :meth:`plastic` takes the smooth one's, with Mitsuba's own
        reflectances of a rough interface (:mod:`raytrace.shading.microfacet`): ``diffuse
        = d' (1 - R(1))^2 / eta^2``, ``d' = d / (1 - R_int)`` (``nonlinear``: ``d / (1 - d
        R_int)``), and the Phong lobe of :meth:`alpha`'s exponent with ``specular = R(1)
        specular_reflectance`` (a normalised lobe reflects all of it at normal
        incidence).  Said in a warning."""
        from ..shading.microfacet import internal_reflectance, rough_reflectance

        p = _Plugin(
            self,
            n,
            ("diffuse_reflectance", "specular_reflectance", "int_ior", "ext_ior", "nonlinear",
             "specular_sampling_weight", "distribution", "alpha", "sample_visible"),
        )  # fmt: skip
        eta, d, ks, nonlinear = self.coat(p)
        alpha, shininess, dist = self.alpha(p, n)
        r1 = float(rough_reflectance(1.0, alpha, eta, dist)[0])
        diffuse = _under_coat(d, nonlinear, internal_reflectance(alpha, eta, dist), 1.0 - r1, eta)
        warn(
            self.file,
            n.line,
            f"{n.what()} (alpha {alpha:g}) read as diffuse {_rgb(diffuse)} and a Phong lobe "
            f"{_rgb(ks * r1)} of shininess {shininess:.6g} (its coat's terms at normal "
            "incidence; a microfacet highlight is not a Phong one): nearest",
        )
        return _Lobes(diffuse=diffuse, specular=ks * r1, shininess=shininess)

    def coat(self, p: _Plugin) -> tuple[float, np.ndarray, np.ndarray, bool]:
        """(eta, diffuse_reflectance (3,), specular_reflectance (3,), nonlinear) of a
        plastic."""
        eta = self.ior(p, "int_ior", "polypropylene") / self.ior(p, "ext_ior", "air")
        if not eta > 1.0:  # (Mitsuba refuses 1; below it the nearest lobes are far off:
            # the mapping's internal reflection terms assume a denser coat, 7 - 13x bright)
            where = p.props.get("int_ior") or p.props.get("ext_ior") or p.node
            raise _error(where, f"{p.node.what()}: int_ior / ext_ior = {eta:.4g}: expected a "
                         "coat denser than the outside (above 1)")  # fmt: skip
        d = np.array(p.reflectance("diffuse_reflectance", [0.5] * 3))
        ks = np.array(p.reflectance("specular_reflectance", [1.0] * 3))
        p.float("specular_sampling_weight")  # (how Mitsuba samples: no effect on the image)
        return eta, d, ks, p.boolean("nonlinear", False)

    def rough(self, n: _Node) -> _Lobes:
        """A ``roughconductor`` (``material = "none"``, a uniform ``alpha``) as the
        nearest lobe of ours, a Phong lobe of ``k_s = specular_reflectance`` and
        :meth:`alpha`'s exponent; said in a warning (a microfacet lobe is not a Phong
        lobe: the highlights differ)."""
        p = _Plugin(
            self,
            n,
            ("material", "distribution", "alpha", "alpha_u", "alpha_v", "specular_reflectance",
             "sample_visible"),
        )  # fmt: skip
        _material_none(p)
        alpha, shininess, _ = self.alpha(p, n)
        warn(
            self.file,
            n.line,
            f"{n.what()} (alpha {alpha:g}) read as the nearest Phong lobe, shininess "
            f"{shininess:.6g} (a microfacet highlight is not a Phong one)",
        )
        ks = np.array(p.reflectance("specular_reflectance", [1.0] * 3))
        return _Lobes(specular=ks, shininess=shininess)

    def alpha(self, p: _Plugin, n: _Node) -> tuple[float, float, str]:
        """(alpha, our Phong exponent (:func:`raytrace.shading.microfacet.phong_exponent`),
        distribution) of a rough BSDF's
        ``distribution`` (beckmann or ggx), ``alpha`` (default 0.1) or equal ``alpha_u``
        and ``alpha_v``: the inverse of the export's
        :func:`raytrace.shading.microfacet.microfacet_alpha`, so an exported scene reads
        back as it was."""
        dist = p.string("distribution", "beckmann")
        if dist not in ("beckmann", "ggx"):
            raise _error(
                p.props["distribution"],
                f'<string name="distribution" value="{_short(dist)}">: expected beckmann or ggx',
            )
        p.boolean("sample_visible", True)
        if "alpha" in p.props and ("alpha_u" in p.props or "alpha_v" in p.props):
            raise _error(n, f"{n.what()}: alpha and alpha_u / alpha_v: expected one")
        au, av = p.float("alpha_u", None), p.float("alpha_v", None)
        if (au is None) != (av is None) or (au is not None and au != av):
            raise _error(
                n,
                f"{n.what()}: an anisotropic roughness (alpha_u != alpha_v) is not in the "
                "supported subset (a Phong lobe is round)",
            )
        alpha = au if au is not None else p.float("alpha", 0.1)
        lo = microfacet_alpha(SHININESS_LIMIT)  # our largest shininess
        if not lo <= alpha <= 1:
            where = p.props.get("alpha") or p.props.get("alpha_u") or n
            raise _error(
                where,
                f"{where.what()}: expected an alpha from {lo:.3g} (a Phong lobe of shininess "
                f"{SHININESS_LIMIT:g}) to 1, got {alpha:g}",
            )
        return alpha, phong_exponent(alpha), dist

    def ior(self, p: _Plugin, name: str, default: str) -> float:
        c = p.props.get(name)
        if c is None:
            return IOR_TABLE[default]
        if c.tag == "string":
            v = p.string(name).strip().lower()
            if v not in IOR_TABLE:
                raise _error(
                    c, f'{c.what()}: unknown material "{_short(v)}" (known: {", ".join(IOR_TABLE)})'
                )
            return IOR_TABLE[v]
        v = p.float(name)
        if not v > 0:
            raise _error(c, f"{c.what()}: expected a positive index of refraction, got {v:g}")
        return v

    def bitmap(self, n: _Node) -> tuple:
        """``(file, su, sv)`` of a ``bitmap`` texture: the image (relative to the file that
        names it), Mitsuba's defaults as ours (bilinear between texel centres, repeated, an
        8-bit image sRGB-decoded), and the u and v factors of its ``to_uv`` (a scale; 1, 1
        without one), checked against each shape's uv where a shape uses it."""
        p = _Plugin(self, n, ("filename", "to_uv", "filter_type", "wrap_mode", "raw"))
        name = p.string("filename")
        if not name:
            raise _error(n, f"{n.what()}: expected a filename")
        f = self.find_file(n, name) or Path(n.file).parent / name
        if not f.is_file():
            raise _error(p.props["filename"], f'<string name="filename">: no image {f}')
        for key, want in (("filter_type", "bilinear"), ("wrap_mode", "repeat")):
            v = p.string(key, want)
            if v != want:
                raise _error(
                    p.props[key],
                    f'<string name="{key}" value="{_short(v)}">: only "{want}" (ours) is in '
                    "the supported subset",
                )
        if p.boolean("raw", False) and f.suffix.lower() not in (".exr", ".hdr", ".pfm"):
            raise _error(
                p.props["raw"],
                '<boolean name="raw" value="true">: an integer image read without its sRGB '
                "decoding is not in the supported subset (ours decodes it)",
            )
        su = sv = 1.0
        t = p.transform("to_uv")
        if t is not None:
            m = t.matrix
            su, sv = float(m[0, 0]), float(m[1, 1])
            if not (su > 0 and m[0, 1] == 0 and m[1, 0] == 0 and m[0, 3] == 0 and m[1, 3] == 0):
                raise _error(
                    p.props["to_uv"],
                    f"{p.props['to_uv'].what()}: only a scale (u factor positive) is in the "
                    "supported subset (our texture has a scale, no offset or rotation)",
                )
        return (str(f.absolute()), su, sv)

    def checker(self, n: _Node) -> tuple:
        if n.attrs.get("type") != "checkerboard":
            raise _unsupported(n, TEXTURES)
        key = id(n)
        if key not in self.textures:
            p = _Plugin(self, n, ("color0", "color1", "to_uv"))
            c0 = np.array(p.colour("color0", [0.4] * 3))
            c1 = np.array(p.colour("color1", [0.2] * 3))
            t = p.transform("to_uv")
            s = 1.0
            if t is not None:
                m = t.matrix
                s = m[0, 0]
                if not (
                    s > 0
                    and m[1, 1] == s
                    and m[0, 1] == 0
                    and m[1, 0] == 0
                    and m[0, 3] == 0
                    and m[1, 3] == 0
                ):
                    raise _error(
                        p.props["to_uv"],
                        f"{p.props['to_uv'].what()}: only a uniform positive scale is in the "
                        "supported subset (our checker has a scale, no offset or rotation)",
                    )
            self.textures[key] = (c0, c1, s)
        return self.textures[key]

    def material(self, n: _Node) -> str:
        """The name of the material of BSDF element ``n`` (made once)."""
        if id(n) in self.material_of:
            return self.material_of[id(n)]
        name = n.attrs.get("id") or f"{n.attrs.get('type', 'bsdf')}_line{n.line}"
        while name in self.materials:
            name += "_"
        lo = self.lobes(n)
        self.materials[name] = lo.material()
        self.material_of[id(n)] = name
        self.where[f"materials.{name}"] = n
        self.lobes_of[name] = lo
        return name

    # ------------------------------------------------------------------- emitters
    def emitter(self, n: _Node) -> None:
        kind = n.attrs.get("type", "")
        r = self.data["render"]
        if kind == "constant":
            p = _Plugin(self, n, ("radiance",))
            c = np.array(p.colour("radiance", [1.0] * 3, emitted=True))
            if c.max() > 0:  # (README's table: nearest; say so, as for the others)
                warn(self.file, n.line, f"{n.what()} read as our ambient term k_a I_a, "
                                        "unoccluded: Mitsuba's reaches a Lambert surface "
                                        "as k_d I_a times the unoccluded share of its "
                                        "hemisphere, darker in corners and under objects "
                                        "(nearest)")  # fmt: skip
            r["ambient"] = (np.array(r.get("ambient", [0.0] * 3)) + c).tolist()
            self.where["render.ambient"] = n
            if not self.hide_emitters:
                r["background"] = (np.array(r.get("background", [0.0] * 3)) + c).tolist()
                self.where["render.background"] = n
            return
        lights = self.data["lights"]
        self.where[f"lights[{len(lights)}]"] = n
        if kind == "point":
            p = _Plugin(self, n, ("position", "to_world", "intensity"))
            t = p.transform("to_world")
            pos = p.vector("position")
            if pos is not None and t is not None:
                raise _error(n, f"{n.what()}: give either position or to_world, not both")
            pos = pos if pos is not None else (t.matrix[:3, 3].tolist() if t else [0.0] * 3)
            lights.append(
                {
                    "type": "point",
                    "position": pos,
                    "intensity": p.colour("intensity", [1.0] * 3, emitted=True),
                }
            )
        elif kind == "spot":
            p = _Plugin(self, n, ("to_world", "intensity", "cutoff_angle", "beam_width"))
            t = p.transform("to_world")
            m = t.matrix if t else np.eye(4)
            light = {
                "type": "spot",
                "position": m[:3, 3].tolist(),
                "look_at": (m[:3, 3] + m[:3, 2]).tolist(),
                "intensity": p.colour("intensity", [1.0] * 3, emitted=True),
            }
            if t is not None and t.lookat is not None:
                light["position"], light["look_at"] = list(t.lookat[0]), list(t.lookat[1])
            cutoff = p.float("cutoff_angle", 20.0)
            light["cutoff_angle"] = cutoff
            light["beam_width"] = p.float("beam_width", cutoff * 0.75)
            lights.append(light)
        elif kind == "directional":
            p = _Plugin(self, n, ("direction", "to_world", "irradiance"))
            t = p.transform("to_world")
            d = p.vector("direction")
            if d is not None and t is not None:
                raise _error(n, f"{n.what()}: give either direction or to_world, not both")
            if d is None:
                d = (t.matrix[:3, 2] if t else np.array([0.0, 0.0, 1.0])).tolist()
            lights.append(
                {
                    "type": "directional",
                    "direction": d,
                    "irradiance": p.colour("irradiance", [1.0] * 3, emitted=True),
                }
            )
        else:
            raise _unsupported(n, EMITTERS)

    # ------------------------------------------------------------------- shapes
    def shape(self, n: _Node) -> None:
        kind = n.attrs.get("type", "")
        common = ("to_world", "flip_normals")
        own = {
            "sphere": ("center", "radius"),
            "rectangle": (),
            "disk": (),
            "cube": (),
            "cylinder": ("p0", "p1", "radius"),
            "obj": ("filename", "face_normals", "flip_tex_coords"),
            "ply": ("filename", "face_normals"),
        }
        if "type" not in n.attrs:
            raise _error(n, f"{n.what()}: no type attribute (expected one of {', '.join(SHAPES)})")
        if kind not in own:
            raise _unsupported(n, SHAPES)
        p = _Plugin(self, n, (*common, *own[kind]), ("bsdf", "emitter"))
        if p.nested("emitter"):
            c, e = p.nested("emitter")[0]
            if e.attrs.get("type") != "area":  # (a <ref> to a point light, sweep 17)
                raise _error(c, f"{e.what()} in {n.what()}: only an area emitter may sit "
                                "in a shape (Mitsuba refuses others too); put it in the "
                                "scene")  # fmt: skip
            raise _error(
                c, f"{e.what()} in {n.what()}: area emitters are not in the supported subset"
            )
        b = p.one("bsdf")
        if b is None:
            mat = DEFAULT_BSDF_NAME
            if mat not in self.materials:
                self.materials[mat] = {"diffuse": [0.5, 0.5, 0.5]}
                self.lobes_of[mat] = _Lobes(diffuse=np.full(3, 0.5))
        else:
            mat = self.material(b[1])
        lobes = self.lobes_of[mat]
        t = p.transform("to_world")
        m = t.matrix if t else np.eye(4)
        flip = bool(p.boolean("flip_normals", False))
        objs = self.data["objects"]
        obj = {"material": mat}
        if "id" in n.attrs:
            obj["name"] = n.attrs["id"]
        if flip and kind not in ("sphere", "rectangle", "disk"):
            raise _error(
                p.props["flip_normals"],
                f'<boolean name="flip_normals"> on {n.what()}: not in the supported subset '
                "(flip_normals is supported on sphere, rectangle and disk)",
            )
        if kind == "sphere":
            c = p.vector("center", [0.0, 0.0, 0.0])
            rad = p.float("radius", 1.0)
            if flip:
                obj.update(type="spheres", centers=[c], radii=[-rad])
            else:
                obj.update(type="sphere", center=c, radius=rad)
        elif kind in ("rectangle", "disk", "cube"):
            obj["type"] = {"cube": "box"}.get(kind, kind)
            if kind == "disk":
                obj["segments"] = SEGMENTS
            if flip:  # mirrored in z: the points of a flat shape stay, its normal turns
                m = m @ np.diag([1.0, 1.0, -1.0, 1.0])
            if kind == "cube" and (lobes.checker is not None or lobes.bitmap is not None):
                what = "a checkerboard" if lobes.checker is not None else "a bitmap"
                raise _error(
                    n,
                    f"{n.what()} with {what}: Mitsuba's cube has other uv than our box; "
                    "not in the supported subset (a ply or obj mesh with uv is)",
                )
        elif kind == "cylinder":
            p0 = np.array(p.vector("p0", [0.0, 0.0, 0.0]))
            p1 = np.array(p.vector("p1", [0.0, 0.0, 1.0]))
            rad = p.float("radius", 1.0)
            d = p1 - p0
            length = float(np.linalg.norm(d))
            if not (length > 0 and rad > 0):
                raise _error(n, f"{n.what()}: expected p0 != p1 and a positive radius")
            s, tt = frame_of(d / length)
            local = np.eye(4)
            local[:3, 0], local[:3, 1], local[:3, 2], local[:3, 3] = s * rad, tt * rad, d, p0
            m = m @ local
            obj.update(type="cylinder", segments=SEGMENTS)
        else:  # obj, ply
            name = p.string("filename")
            if not name:
                raise _error(n, f"{n.what()}: expected a filename")
            # relative to the file naming it (kept as written when that is the scene file),
            # else to the scene file's folder
            here = Path(n.file).parent.absolute()
            f = name if here == self.path.parent.absolute() else str(here / name)
            found = self.find_file(n, name)
            if found is not None:
                same = found.absolute() == (self.path.parent / name).absolute()
                f = name if same else str(found.absolute())
            obj.update(type="mesh", file=f)
            obj["shading"] = "flat" if p.boolean("face_normals", False) else "phong"
            if kind == "obj" and lobes.checker is not None and p.boolean("flip_tex_coords", True):
                raise _error(
                    n,
                    f"{n.what()} with a checkerboard: Mitsuba flips the file's v (flip_tex_coords, "
                    "default true) and we do not; set flip_tex_coords to false",
                )
        if lobes.bitmap is not None:
            self.check_bitmap_uv(n, kind, lobes.bitmap, p)
        if not np.array_equal(m, np.eye(4)):
            obj["transform"] = [{"matrix": m.tolist()}]
        self.where[f"objects[{len(objs)}]"] = n
        objs.append(obj)

    @staticmethod
    def check_bitmap_uv(n: _Node, kind: str, bitmap: tuple, p: _Plugin) -> None:
        """A bitmap on shape ``n`` reads as our texture of scale ``su`` only where the
        image comes out the same way up: Mitsuba's bitmap rows run down the image and our
        v runs up it, so a shape whose uv are ours (ply, obj with flip_tex_coords false,
        the built-in shapes) needs ``to_uv = scale(s, -s)`` (what the export writes); an obj
        whose v Mitsuba flips (flip_tex_coords, the default) needs ``scale(s, s)`` with s
        a whole number (or no to_uv)."""
        _, su, sv = bitmap
        flipped = kind == "obj" and p.boolean("flip_tex_coords", True)
        ok = (sv == su and float(su).is_integer()) if flipped else sv == -su
        if not ok:
            want = "scale(s, s), s a whole number" if flipped else "scale(s, -s)"
            raise _error(
                n,
                f"{n.what()} with a bitmap of to_uv scale({su:g}, {sv:g}): on this shape the "
                f"image is ours the same way up with to_uv = {want}; not in the supported subset",
            )

    # ------------------------------------------------------------------- errors
    def located(self, e: SceneError) -> SceneError:
        """A SceneError of :func:`scene_from_dict` at the line of the element it is about."""
        best = None
        for k, node in self.where.items():
            if e.key == k or e.key.startswith(k + ".") or e.key.startswith(k + "["):
                if best is None or len(k) > len(best[0]):
                    best = (k, node)
        if best is None:
            return SceneError(self.file, e.key, e.message)
        node = best[1]
        return _error(node, f"{node.what()}: {e.message} (scene key {e.key})")


def read_mitsuba_xml(path, params: dict | None = None) -> tuple[dict, Scene]:
    """``(data, scene)``: the Mitsuba 3 XML file as a dict in the schema of our TOML scene
    files and the validated :class:`raytrace.scene.model.Scene` built from it.  ``params``
    are ``$name`` values that take precedence over the file's ``<default>`` ones (as
    ``mitsuba -D name=value``)."""
    path = Path(path)
    r = _Reader(path, params)
    with np.errstate(all="ignore"):  # every value is checked (finite, within limits)
        r.read()
        data = r.convert()
    try:
        scene = scene_from_dict(data, path, r.digest.hexdigest())
    except SceneError as e:
        raise r.located(e) from None
    scene.included = tuple(r.included)
    return data, scene


def load_mitsuba_xml(path, params: dict | None = None) -> Scene:
    """Read and validate a Mitsuba 3 XML scene within the supported subset (see the module
    docstring); SceneError naming the file and the line on any mistake or anything
    outside the subset."""
    return read_mitsuba_xml(path, params)[1]
