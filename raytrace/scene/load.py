"""Reading and validating TOML scene files (standard library ``tomllib``).

Every mistake raises :class:`raytrace.errors.SceneError` naming the file, the key path
and what was expected, e.g.::

    scenes/x.toml: objects[2].material: unknown material "glas" (defined: floor, glass)

Unknown keys are errors (a typo must not silently fall back to a default).
"""

from __future__ import annotations

import difflib
import hashlib
import math
import tomllib
from pathlib import Path

import numpy as np

from .. import config
from .. import transform as tf
from ..colour import srgb_to_linear
from ..errors import MAX_TEXT, SceneError, one_line
from ..geometry.limits import (
    COORD_LIMIT,
    MAX_SPHERE_TRIANGLES,
    MIN_LENGTH,
    check_transform,
    sphere_triangles,
)
from ..geometry.shapes import MESH_SUFFIXES
from . import mtl
from .animate import parse_path
from .bulk import BULK_OBJECTS, SMOOTH_BULK
from .curved import CURVED_OBJECTS
from .model import (
    INVERSE_SQUARE,
    NO_ATTENUATION,
    Adaptive,
    Animation,
    Camera,
    Checker,
    ImageTexture,
    Light,
    Material,
    Object,
    RenderSettings,
    Scene,
)
from .settings import LIMITS
from .table import (
    COLOUR_LIMIT,
    Table,
    fmt,
    is_coordinate,
    is_number,
    number_grid,
    read_scene_bytes,
    resolve_file,
)

#: Keys each object type accepts besides the common ones.
OBJECT_KEYS = {
    "sphere": {"center", "radius", "segments"},
    "mesh": {"file", "file_material"},
    "rectangle": set(),
    "box": set(),
    "disk": {"segments"},
    "cylinder": {"segments"},
}
COMMON_OBJECT_KEYS = {"type", "material", "transform", "shading", "cull_backfaces", "name", "path"}
SHADINGS = ("flat", "phong", "gouraud")
#: Values of a material's ``phong`` key (see :class:`raytrace.scene.model.Material`).
PHONG_MODELS = ("normalized", "classic")
#: Values of ``[render] model`` (see :class:`raytrace.scene.model.RenderSettings`).
ILLUMINATION_MODELS = ("physical", "classic")
#: Object types validated elsewhere: ``type -> (extra keys, parse(table, base) -> params)``.
EXTRA_OBJECT_TYPES: dict = {**CURVED_OBJECTS, **BULK_OBJECTS}
#: Types that default to smooth (interpolated-normal) shading.
SMOOTH_BY_DEFAULT = {"cylinder", *CURVED_OBJECTS, *SMOOTH_BULK}
#: Object types made of exact spheres: their transform must keep spheres spheres.
SPHERE_TYPES = ("sphere", "spheres")
#: Deepest nesting of arrays and tables a scene may use.  The deepest the format needs is
#: 7 (``objects[i].patches[p][row][col][xyz]``); the cap keeps every walk over the values
#: (and Python's recursion, in the TOML parser and in error messages) far from its limits.
MAX_NESTING = 32
#: Largest Phong exponent: the normalised lobe peaks at (n + 2) / 2 pi, which times the
#: largest colours must stay within the float32 film; at 1e6 the lobe is already far
#: narrower than any pixel.
SHININESS_LIMIT = 1e6
#: Indices of refraction: the kernels use eta, 1 / eta and eta^2; no material is outside.
IOR_RANGE = (1e-3, 1e3)
#: Smallest difference (radians) between a spot's cutoff_angle and beam_width when they
#: differ: the falloff divides by it.
MIN_FALLOFF = 1e-100
#: Most frames an animation may have (``frames``, or ``duration * fps``).
MAX_FRAMES = 10**6
#: Image textures: at most 16384 texels a side (the film's own bound, ``LIMITS``), and at
#: most 2^28 texels (3 GiB of float32 RGB, what one 16384^2 image holds) in all of a
#: scene's images together, checked from the headers before any pixel is decoded.
MAX_TEXTURE_SIDE = 16384
MAX_TEXELS = 1 << 28


# ----------------------------------------------------------------------------- sections
def _render(file, data) -> RenderSettings:
    t = Table(file, data, "render")
    d = RenderSettings()
    r = RenderSettings(
        width=t.integer("width", d.width, *LIMITS["width"]),
        height=t.integer("height", d.height, *LIMITS["height"]),
        spp=t.integer("spp", d.spp, *LIMITS["spp"]),
        max_depth=t.integer("max_depth", d.max_depth, *LIMITS["max_depth"]),
        background=t.colour("background", d.background),
        ambient=t.colour("ambient", d.ambient),
        seed=t.integer("seed", d.seed, 0, 2**63 - 1),
        jitter=t.boolean("jitter", d.jitter),
        adaptive=_adaptive(file, t),
        model=t.string("model", d.model, ILLUMINATION_MODELS),
    )
    t.finish()
    return r


def _adaptive(file, t) -> Adaptive | None:
    """``[render] adaptive``: absent or false (off), true (the defaults) or a table
    ``{ threshold = t, max_level = L }``."""
    if not t.has("adaptive"):
        return None
    v = t.raw("adaptive")
    if isinstance(v, bool):
        return Adaptive() if v else None
    if not isinstance(v, dict):
        raise t.error(
            "adaptive", f"expected true, false or {{ threshold = t, max_level = L }}, got {v!r}"
        )
    a = Table(file, v, t.key("adaptive"))
    d = Adaptive()
    out = Adaptive(
        threshold=a.number("threshold", d.threshold, 0.0, 1.0),
        max_level=a.integer("max_level", d.max_level, 0, config.ADAPTIVE_MAX_LEVEL),
    )
    a.finish()
    return out


ORTHO_PRESETS = {
    # name: (direction from look_at to the camera, up)
    "front": ((0.0, 0.0, 1.0), (0.0, 1.0, 0.0)),
    "back": ((0.0, 0.0, -1.0), (0.0, 1.0, 0.0)),
    "side": ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
    "left": ((-1.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
    "top": ((0.0, 1.0, 0.0), (0.0, 0.0, -1.0)),
    "bottom": ((0.0, -1.0, 0.0), (0.0, 0.0, 1.0)),
    "isometric": ((1.0, 1.0, 1.0), (0.0, 1.0, 0.0)),
}
#: Oblique presets: alpha in degrees.  Cavalier: alpha = 45 (L1 = 1).
#: Cabinet: tan(alpha) = 2 (L1 = 1/2).
OBLIQUE_PRESETS = {"cavalier": 45.0, "cabinet": math.degrees(math.atan(2.0))}


def _camera(file, data, aspect: float) -> Camera:
    t = Table(file, data, "camera")
    kind = t.string("type", "perspective", ("perspective", "orthographic", "oblique"))
    preset = None
    if kind == "orthographic" and t.has("preset"):
        preset = t.string("preset", choices=tuple(ORTHO_PRESETS))
        if t.has("position") or t.has("up"):
            raise t.error(
                "position" if t.has("position") else "up",
                f'not allowed with preset "{preset}" '
                "(the preset sets the view; use look_at and distance)",
            )
        look_at = np.array(t.vec3("look_at", (0.0, 0.0, 0.0)))
        distance = t.coordinate("distance", 100.0, lo=0.0, lo_open=True)
        direction, up = (np.array(x) for x in ORTHO_PRESETS[preset])
        position = look_at + distance * direction / np.linalg.norm(direction)
        if not np.all(np.abs(position) <= COORD_LIMIT):
            raise t.error(
                "distance",
                f"the camera ends up at {fmt(position.tolist())}, beyond the coordinate "
                f"limit {COORD_LIMIT:g}",
            )
        up = np.array(up)
    else:
        position = np.array(t.vec3("position"))
        look_at = np.array(t.vec3("look_at"))
        up = np.array(t.vec3("up", (0.0, 1.0, 0.0)))
    try:
        right, true_up, fwd = tf.look_at_frame(position, look_at, up)
    except ValueError as e:
        raise t.error("look_at" if "coincide" in str(e) else "up", str(e)) from None

    cam = dict(
        type=kind,
        position=position,
        look_at=look_at,
        up=up,
        right=right,
        true_up=true_up,
        forward=fwd,
        preset=preset,
    )
    if kind == "perspective":
        plane = [k for k in ("z_prp", "z_vp", "window") if t.has(k)]
        if t.has("fov") and plane:
            raise t.error(
                "fov",
                "give either fov or the view-plane form (z_prp, z_vp, window), not both "
                f"(found {plane[0]})",
            )
        if plane:
            z_prp = t.coordinate("z_prp", 0.0)
            z_vp = t.coordinate("z_vp")
            if z_vp >= z_prp:
                raise t.error(
                    "z_vp",
                    "expected the view plane in front of the viewer "
                    f"(z_vp < z_prp = {z_prp}), got {z_vp}",
                )
            if z_prp - z_vp < MIN_LENGTH:
                raise t.error(
                    "z_vp",
                    f"expected the view plane at least {MIN_LENGTH:g} from the viewer "
                    f"(z_prp - z_vp), got {z_prp - z_vp:g}",
                )
            eye = position - z_prp * fwd  # the viewer, position + z_prp * back
            if not np.all(np.abs(eye) <= COORD_LIMIT):
                raise t.error(
                    "z_prp",
                    f"the eye (position + z_prp * back) is beyond the coordinate limit "
                    f"{COORD_LIMIT:g}",
                )
            w = t.raw("window")
            if (
                not isinstance(w, list)
                or len(w) != 4
                or not all(is_coordinate(x) for x in w)
                or not (w[0] < w[1] and w[2] < w[3])
            ):
                raise t.error(
                    "window",
                    "expected [xmin, xmax, ymin, ymax] (finite numbers, each |x| <= "
                    f"{COORD_LIMIT:g}) with xmin < xmax and ymin < ymax, got {fmt(w)}",
                )
            if min(w[1] - w[0], w[3] - w[2]) < MIN_LENGTH:
                raise t.error(
                    "window",
                    f"expected a window at least {MIN_LENGTH:g} wide and high, got {fmt(w)}",
                )
            cam.update(z_prp=z_prp, z_vp=z_vp, window=tuple(float(x) for x in w))
        else:
            fov = t.number("fov", 45.0, lo=0.0, lo_open=True, hi=179.0)
            h = math.tan(math.radians(fov) / 2)
            if not 2 * h >= MIN_LENGTH:
                raise t.error(
                    "fov",
                    f"expected a field of view whose window (2 tan(fov / 2) = {2 * h:.3g}) is "
                    f"at least {MIN_LENGTH:g}, got {fov:g}",
                )
            cam.update(fov=fov, z_prp=0.0, z_vp=-1.0, window=(-h * aspect, h * aspect, -h, h))
    else:
        vh = t.coordinate("view_height", lo=MIN_LENGTH)
        if preset is None:
            distance = float(np.linalg.norm(look_at - position))
        cam.update(
            view_height=vh,
            distance=distance,
            window=(-vh * aspect / 2, vh * aspect / 2, -vh / 2, vh / 2),
        )
        if kind == "oblique":
            if t.has("preset") and t.has("alpha"):
                raise t.error("alpha", "give either alpha or preset, not both")
            if t.has("preset"):
                cam["preset"] = t.string("preset", choices=tuple(OBLIQUE_PRESETS))
                alpha = OBLIQUE_PRESETS[cam["preset"]]
            else:
                alpha = t.number("alpha", 45.0, lo=0.0, lo_open=True, hi=90.0)
            # Rays start `distance` in front of the plane, sheared by L1 = 1 / tan(alpha).
            tan_a = math.tan(math.radians(alpha))
            if not (tan_a > 0 and max(1.0, distance) <= COORD_LIMIT * tan_a):
                raise t.error(
                    "alpha",
                    f"expected a larger angle: the shear 1 / tan(alpha) times the distance "
                    f"{distance:g} puts the rays' origins beyond the coordinate limit "
                    f"{COORD_LIMIT:g}, got {alpha:g}",
                )
            cam.update(alpha=alpha, phi=t.number("phi", 45.0))
    if t.has("path"):
        cam["path"] = parse_path(t, "path")
    t.finish()
    return Camera(**cam)


def _material(file, name, data, model: str = "physical") -> Material:
    """``model``: the scene's ``[render] model``; ``classic`` gives every material Phong's
    own highlight (``phong = "classic"``) and refuses ``phong = "normalized"``."""
    t = Table(file, data, f"materials.{name}")
    d = Material(name)
    if model == "classic" and t.has("phong") and t.raw("phong") != "classic":
        raise t.error(
            "phong",
            f'[render] model = "classic" has Phong\'s own highlight k_s (R.V)^n; expected '
            f'"classic" or no phong key, got {t.raw("phong")!r}',
        )
    fresnel = t.boolean("fresnel", False)
    # With Fresnel on, k_r and k_t scale the Fresnel split and default to 1.
    one = (1.0, 1.0, 1.0)
    m = Material(
        name=name,
        diffuse=d.diffuse,
        specular=t.colour("specular", d.specular),
        shininess=t.number("shininess", d.shininess, lo=0.0, hi=SHININESS_LIMIT),
        ambient=t.colour("ambient", None),
        mirror=t.colour("mirror", one if fresnel else d.mirror),
        transmission=t.colour("transmission", one if fresnel else d.transmission),
        ior=t.number("ior", d.ior, lo=IOR_RANGE[0], hi=IOR_RANGE[1]),
        fresnel=fresnel,
        twosided=t.boolean("twosided", False),
        phong=t.string("phong", "classic" if model == "classic" else d.phong, PHONG_MODELS),
    )
    if t.has("diffuse"):
        v = t.raw("diffuse")
        if isinstance(v, dict) and {"checker", "texture", "file"} & set(v):
            raise t.error(
                "diffuse",
                "a texture goes in its own key: checker = {colors = [a, b], scale = s} or "
                'texture = {file = "image.png", scale = s}',
            )
        m.diffuse = t.colour("diffuse")
    if t.has("checker") and t.has("texture"):
        raise t.error("texture", "give either checker or texture, not both")
    if t.has("checker"):
        c = Table(file, t.raw("checker"), t.key("checker"))
        cols = c.raw("colors")
        if not isinstance(cols, list) or len(cols) != 2:
            raise c.error("colors", f"expected two colours [colour0, colour1], got {fmt(cols)}")
        c0, c1 = (c.colour_value(f"colors[{j}]", x) for j, x in enumerate(cols))
        m.texture = Checker(c0, c1, c.number("scale", 1.0, lo=0.0, lo_open=True))
        c.finish()
    if t.has("texture"):
        m.texture = _image_texture(Table(file, t.raw("texture"), t.key("texture")))
    t.finish()
    return m


# ----------------------------------------------------------------------------- image textures
def _image_texture(c: Table) -> ImageTexture:
    """``texture = {file, scale}``: the file resolved and its header read (size checked);
    the texels are decoded by :func:`_read_textures`, once the scene's total is known."""
    import OpenImageIO as oiio

    name = c.string("file")
    p = resolve_file(c, "file", Path(c.file).parent, name, "texture image")
    inp = oiio.ImageInput.open(str(p))
    if inp is None:
        raise c.error("file", f"cannot read image {p}: {one_line(oiio.geterror(), 200)}")
    try:
        spec = inp.spec()
        w, h = spec.width, spec.height
    finally:
        inp.close()
    side = MAX_TEXTURE_SIDE
    if not (1 <= w <= side and 1 <= h <= side and w * h <= MAX_TEXELS):
        raise c.error("file", f"image {p} is {w}x{h} texels; at most {side}x{side} are allowed")
    tex = ImageTexture(p, c.number("scale", 1.0, lo=0.0, lo_open=True), w, h)
    c.finish()
    return tex


def _decode_image(p: Path) -> np.ndarray:
    """Image ``p`` as (height, width, 3) float32 linear RGB, bottom row first.  Integer
    pixels (8/16-bit PNG, JPEG, TIFF) are sRGB-encoded and decoded with the exact EOTF;
    float pixels (EXR, HDR, float TIFF) are linear.  Grey images give R = G = B; alpha and
    other channels are ignored.  Raises ValueError with the reason."""
    import OpenImageIO as oiio

    config = oiio.ImageSpec()
    config.attribute("oiio:UnassociatedAlpha", 1)  # the colours as stored, not times alpha
    inp = oiio.ImageInput.open(str(p), config)
    if inp is None:
        raise ValueError(one_line(oiio.geterror(), 200))
    try:
        spec = inp.spec()
        names = list(spec.channelnames)
        n = spec.nchannels
        idx = [names.index(k) for k in "RGB"] if set("RGB") <= set(names) else [0, 1, 2]
        if n < 3:
            idx = [0, 0, 0]
        base = spec.format.basetype
        linear = base in (oiio.BASETYPE.HALF, oiio.BASETYPE.FLOAT, oiio.BASETYPE.DOUBLE)
        if linear:
            fmt_, lut = oiio.FLOAT, None
        elif base in (oiio.BASETYPE.UINT8, oiio.BASETYPE.INT8):
            fmt_, lut = oiio.UINT8, srgb_to_linear(np.arange(256) / 255.0)
        else:
            fmt_, lut = oiio.UINT16, srgb_to_linear(np.arange(65536) / 65535.0)
        px = inp.read_image(0, 0, 0, n, fmt_)
        if px is None:
            raise ValueError(one_line(inp.geterror() or "cannot read the pixels", 200))
    finally:
        inp.close()
    px = np.asarray(px).reshape(spec.height, spec.width, n)[::-1]
    if lut is None:
        out = np.ascontiguousarray(px[..., idx], np.float32)
        if not np.all(np.isfinite(out)) or out.min() < 0.0 or out.max() > COLOUR_LIMIT:
            raise ValueError(
                f"expected texel values in [0, {COLOUR_LIMIT:g}] (linear colours), "
                f"got [{np.nanmin(out):g}, {np.nanmax(out):g}]"
                + ("" if np.all(np.isfinite(out)) else " and non-finite values")
            )
        return out
    return lut.astype(np.float32)[px[..., idx]]


def _read_textures(file, materials: dict) -> None:
    """Decode every material's image texture (each file once), after checking that the
    scene's images together hold at most MAX_TEXELS texels."""
    seen: dict = {}
    total = 0
    for name, m in materials.items():
        tex = m.texture
        if not isinstance(tex, ImageTexture):
            continue
        key = f"materials.{name}.texture.file"
        if tex.file not in seen:
            total += tex.width * tex.height
            if total > MAX_TEXELS:
                raise SceneError(
                    file,
                    key,
                    f"the scene's images hold more than {MAX_TEXELS} texels together "
                    f"({tex.file} brings the total to {total})",
                )
            try:
                seen[tex.file] = _decode_image(tex.file)
            except (ValueError, MemoryError, OSError) as e:
                raise SceneError(file, key, f"cannot read image {tex.file}: {e}") from None
            if seen[tex.file].shape[:2] != (tex.height, tex.width):
                raise SceneError(file, key, f"image {tex.file} changed while it was read")
        tex.texels = seen[tex.file]


def _attenuation(t: Table, model: str) -> tuple:
    """A point or spot light's ``attenuation = [a0, a1, a2]`` (``f(d) = 1 / (a0 + a1 d +
    a2 d^2)``), or ``falloff = false`` (none: ``[1, 0, 0]``); the default is the inverse
    square law in the physical model and none in the classic one (the notes' ``I_l``)."""
    if t.has("attenuation") and t.has("falloff"):
        raise t.error("falloff", "give attenuation or falloff, not both")
    if t.has("attenuation"):
        v = t.raw("attenuation")
        if not (isinstance(v, list) and len(v) == 3 and all(is_number(x) for x in v)):
            raise t.error("attenuation", f"expected [a0, a1, a2] (3 finite numbers), got {fmt(v)}")
        a = tuple(float(x) for x in v)
        if min(a) < 0 or max(a) <= 0 or max(a) > COORD_LIMIT:
            raise t.error(
                "attenuation",
                "expected [a0, a1, a2] >= 0, not all 0 (f(d) = 1 / (a0 + a1 d + a2 d^2) must "
                f"stay finite and positive), each <= {COORD_LIMIT:g}, got {list(a)}",
            )
        return a
    if t.has("falloff"):
        return INVERSE_SQUARE if t.boolean("falloff") else NO_ATTENUATION
    return NO_ATTENUATION if model == "classic" else INVERSE_SQUARE


def _light(file, i, data, model: str = "physical") -> Light:
    """``model`` ``classic``: the light's ``intensity`` / ``irradiance`` is the notes'
    ``I_l``, stored times pi (see :class:`raytrace.scene.model.Light`)."""
    t = Table(file, data, f"lights[{i}]")
    kind = t.string("type", choices=("point", "directional", "spot"))
    k = math.pi if model == "classic" else 1.0

    def scaled(c):
        return tuple(k * x for x in c)

    if kind == "point":
        lt = Light(
            kind,
            position=t.vec3("position"),
            intensity=scaled(t.colour("intensity")),
            attenuation=_attenuation(t, model),
        )
    elif kind == "directional":
        direction = t.vec3("direction")
        if np.linalg.norm(direction) == 0:
            raise t.error("direction", "expected a non-zero vector")
        lt = Light(
            kind,
            direction=tuple(np.array(direction) / np.linalg.norm(direction)),
            irradiance=scaled(t.colour("irradiance")),
        )
    else:
        position, look_at = t.vec3("position"), t.vec3("look_at")
        if np.allclose(position, look_at):
            raise t.error("look_at", "expected a point different from position")
        cutoff = t.number("cutoff_angle", 20.0, lo=0.0, lo_open=True, hi=90.0)
        beam = t.number("beam_width", cutoff * 0.75, lo=0.0, hi=cutoff)
        if 0 < math.radians(cutoff) - math.radians(beam) < MIN_FALLOFF:
            raise t.error(
                "beam_width" if t.has("beam_width") else "cutoff_angle",
                "expected beam_width equal to cutoff_angle or clearly below it (the falloff "
                f"divides by their difference, at least {MIN_FALLOFF:g} rad), got "
                f"cutoff_angle = {cutoff:g}, beam_width = {beam:g}",
            )
        lt = Light(
            kind,
            position=position,
            look_at=look_at,
            intensity=scaled(t.colour("intensity")),
            cutoff_angle=cutoff,
            beam_width=beam,
            attenuation=_attenuation(t, model),
        )
    t.finish()
    return lt


def _transform(t: Table) -> np.ndarray:
    """The object's composite transform: :func:`transform_steps` composed and checked."""
    mats = [m for _, m in transform_steps(t, labels=False)]
    if not mats:
        return np.eye(4)  # (most objects of bulk scenes: nothing to check)
    with np.errstate(all="ignore"):  # overflow is looked for just below
        m = tf.compose(*mats)
    why = check_transform(m)
    if why is not None:
        raise t.error("transform", why)
    return m


def transform_steps(t: Table, labels: bool = True) -> list:
    """The ``transform`` steps of object table ``t`` as [(step as written, (4, 4) matrix)],
    in the order written (applied first to last), each validated; with ``labels=False``
    the labels are None (formatting them cost more than the matrices)."""
    steps = t.raw("transform", [])
    if not isinstance(steps, list):
        raise t.error(
            "transform", "expected a list of steps like [{translate = [x, y, z]}, {rotate_y = 30}]"
        )
    mats, written = [], []
    names = ("translate", "rotate_x", "rotate_y", "rotate_z", "rotate", "reflect", "shear",
             "scale", "matrix")  # fmt: skip
    for j, step in enumerate(steps):
        key = f"transform[{j}]"
        if not isinstance(step, dict) or len(step) != 1:
            raise t.error(
                key, f"expected a table with exactly one of {', '.join(names)}, got {fmt(step)}"
            )
        ((op, val),) = step.items()
        s = Table(t.file, step, t.key(key))
        if op == "translate":
            mats.append(tf.translate(s.vec3(op)))
        elif op in ("rotate_x", "rotate_y", "rotate_z"):
            mats.append(getattr(tf, op)(s.number(op)))
        elif op in ("rotate", "reflect", "shear"):
            mats.append(_named_step(s, op, val))
        elif op == "scale":
            if isinstance(val, list):
                v = s.vec3(op)
            else:
                v = s.number(op)
            if np.any(np.asarray(v) == 0):
                raise s.error(op, f"expected non-zero scale factors, got {fmt(val)}")
            mats.append(tf.scale(v))
        elif op == "matrix":
            if not number_grid(val, (4, 4), math.inf):
                raise s.error(op, "expected a 4x4 list of finite numbers (rows)")
            m = np.array(val, dtype=float)
            with np.errstate(all="ignore"):
                # singular relative to its columns' lengths (Hadamard's bound), so that a
                # matrix of small scale factors is taken, as the scale step takes them
                det = np.linalg.det(m[:3, :3])
                bound = float(np.prod(np.linalg.norm(m[:3, :3], axis=0)))
            if (
                not abs(det) >= 1e-12 * bound
                or not bound > 0
                or not np.allclose(m[3], [0, 0, 0, 1])
            ):
                raise s.error(op, "expected an invertible affine matrix (last row [0, 0, 0, 1])")
            mats.append(m)
        else:
            hint = difflib.get_close_matches(op, names, n=1)
            raise t.error(
                key,
                f'unknown transform step "{op}"'
                + (f' (did you mean "{hint[0]}"?)' if hint else "")
                + f"; expected one of {', '.join(names)}",
            )
        written.append(f"{op} = {fmt(val)}" if labels else None)
    return list(zip(written, mats))


def _named_step(s: Table, op: str, val) -> np.ndarray:
    """The matrix of a ``rotate``, ``reflect`` or ``shear`` transform step
    (:mod:`raytrace.transform`): ``rotate = {axis = [x, y, z], angle = deg, about =
    [px, py, pz]}``, ``reflect = "xy" | "yz" | "xz"`` or ``{normal = [..], point =
    [..]}``, ``shear = {xy = a, ..., about = [..]}``."""
    if op == "reflect" and isinstance(val, str):
        if val not in tf.PLANES:
            raise s.error(op, f'expected "xy", "yz", "xz" or {{normal, point}}, got {val!r}')
        return tf.reflect(tf.PLANES[val])
    if not isinstance(val, dict):
        forms = {
            "rotate": "{axis = [x, y, z], angle = degrees, about = [px, py, pz]}",
            "reflect": '"xy", "yz", "xz" or {normal = [x, y, z], point = [px, py, pz]}',
            "shear": "{xy = a, xz = b, yx = c, yz = d, zx = e, zy = f, about = [px, py, pz]}",
        }
        raise s.error(op, f"expected {forms[op]}, got {fmt(val)}")
    t = Table(s.file, val, s.key(op))
    if op == "rotate":
        axis = t.vec3("axis")
        if not np.linalg.norm(axis) > 0.0:
            raise t.error("axis", "expected a non-zero direction")
        m = tf.rotate_axis(axis, t.number("angle"), t.vec3("about", (0.0, 0.0, 0.0)))
    elif op == "reflect":
        normal = t.vec3("normal")
        if not np.linalg.norm(normal) > 0.0:
            raise t.error("normal", "expected a non-zero direction")
        m = tf.reflect(normal, t.vec3("point", (0.0, 0.0, 0.0)))
    else:
        coeffs = {k: t.number(k) for k in tf.SHEARS if t.has(k)}
        about = t.vec3("about", (0.0, 0.0, 0.0))
        t.finish()  # an unknown coefficient is named before "none given"
        if not coeffs:
            raise s.error(op, f"expected at least one of {', '.join(tf.SHEARS)}")
        m = tf.shear(coeffs, about)
    t.finish()
    return m


def _names(names, most: int = 20) -> str:
    """Up to ``most`` names, comma-separated ("none" for none)."""
    names = [one_line(n, 40) for n in names]
    if len(names) > most:
        return ", ".join(names[:most]) + f", ... ({len(names)} in all)"
    return ", ".join(names) or "none"


def _mesh_file(t: Table, base: Path) -> Path:
    """A mesh object's ``file``, resolved and of a format we read."""
    p = resolve_file(t, "file", base, t.string("file"), "mesh file")
    if p.suffix.lower() not in MESH_SUFFIXES:
        raise t.error(
            "file",
            f'unsupported mesh format "{p.suffix}"; expected {", ".join(MESH_SUFFIXES)}',
        )
    return p


def _file_material(t: Table, p: Path, reader) -> str:
    """A mesh object's ``file_material``: one of the file's face groups."""
    g = t.string("file_material")
    try:
        groups = reader.groups(p)
    except ValueError as e:
        raise t.error("file", f"{p}: {e}") from None
    if g not in reader.group_set(p):  # (a set: 10^4 groups made a list scan quadratic)
        have = ", ".join(f'"{x}"' for x in groups)
        what = f'no faces of material "{g}"' if g else "no faces without a material"
        raise t.error("file_material", f"{p.name} has {what} (its face groups: {have})")
    return g


def _mesh_objects(file, i, data, materials, base: Path, reader, model: str) -> list:
    """A ``mesh`` object without ``material``: one object per face group of its file (or
    of its ``file_material`` group), each with the file's material of that group, added to
    ``materials`` as ``FILE:NAME`` (``FILE`` for faces the file gives no material)."""
    t = Table(file, data, f"objects[{i}]")
    p = _mesh_file(t, base)
    try:
        mm = reader.read(p)
    except ValueError as e:
        raise t.error("file", f"{p}: {e}") from None
    if not mm.own:
        raise t.error(
            "material",
            f"missing required key: {p.name} gives its faces no materials of its own (an "
            "OBJ's usemtl with its mtllib, a glTF's materials); give the object a material",
        )
    groups = [_file_material(t, p, reader)] if t.has("file_material") else mm.groups
    prefix = reader.prefix(p, t.raw("file"))
    out = []
    for g in groups:
        name = mm.name(g, prefix)
        if name not in materials:
            try:
                materials[name] = _material(file, name, mm.materials[g], model)
            except SceneError as e:
                raise mm.locate(e, g, name) from None
            reader.added.add(name)
        elif name not in reader.added:
            raise t.error(
                "file",
                f'its material "{g or "(none)"}" is named "{name}" in the scene, and the '
                "scene defines a material of that name too; rename one",
            )
        obj = _object(
            file, i, {**data, "material": name, "file_material": g}, materials, base, reader
        )
        if g:
            obj.name = f"{obj.name}:{g}"
        out.append(obj)
    return out


def _object(file, i, data, materials, base: Path, reader=None) -> Object:
    t = Table(file, data, f"objects[{i}]")
    types = {**{k: None for k in OBJECT_KEYS}, **EXTRA_OBJECT_TYPES}
    kind = t.string("type", choices=tuple(types))
    mat = t.string("material")
    if mat not in materials:
        hint = difflib.get_close_matches(mat, list(materials), n=1)
        raise t.error(
            "material",
            f'unknown material "{mat}"'
            + (f' (did you mean "{hint[0]}"?)' if hint else "")
            + f" (defined: {_names(materials)})",
        )
    obj = Object(index=i, type=kind, material=mat, name=t.string("name", f"{kind}{i}"))
    obj.transform = _transform(t)
    default_shading = "phong" if kind in SMOOTH_BY_DEFAULT or kind in SPHERE_TYPES else "flat"
    obj.shading = t.string("shading", default_shading, SHADINGS)
    obj.cull_backfaces = t.boolean("cull_backfaces", False)
    if kind in SPHERE_TYPES:
        if kind == "sphere":
            obj.params = {
                "center": t.vec3("center", (0.0, 0.0, 0.0)),
                "radius": t.coordinate("radius", 1.0, lo=0.0, lo_open=True),
            }
        else:
            obj.params = EXTRA_OBJECT_TYPES[kind][1](t, base)
        # flat or Gouraud shading tessellates the spheres (UV spheres of `segments`)
        if obj.shading == "phong":
            if t.has("segments"):
                raise t.error(
                    "segments",
                    "a Phong-shaded sphere is exact (no segments); segments apply with "
                    'shading = "flat" or "gouraud", which tessellate it',
                )
        else:
            default = 32 if kind == "sphere" else 16
            obj.params["segments"] = seg = t.integer("segments", default, 3, 4096)
            n_sph = 1 if kind == "sphere" else len(obj.params["centers"])
            if n_sph * sphere_triangles(seg) > MAX_SPHERE_TRIANGLES:
                raise t.error(
                    "segments",
                    f"{n_sph} spheres of {seg} segments tessellate into "
                    f"{n_sph * sphere_triangles(seg):,} triangles, more than the "
                    f"{MAX_SPHERE_TRIANGLES:,} an object may make (about 4 GB); use fewer "
                    'segments, or shading = "phong" (exact spheres)',
                )
        lin = obj.transform[:3, :3]
        sv = np.linalg.svd(lin, compute_uv=False) if t.has("transform") else None
        if sv is not None and (not np.allclose(sv, sv[0], rtol=1e-6) or np.linalg.det(lin) < 0):
            raise t.error(
                "transform",
                "a sphere accepts only rotations, translations and uniform positive "
                "scales (it stays an exact sphere); use a mesh for an ellipsoid",
            )
    elif kind == "mesh":
        p = _mesh_file(t, base)
        obj.params = {"file": p}
        if t.has("file_material"):
            obj.params["file_material"] = _file_material(t, p, reader or mtl.MaterialReader())
    elif kind in ("disk", "cylinder"):
        obj.params = {"segments": t.integer("segments", 128, 3, 1 << 16)}
    elif kind in EXTRA_OBJECT_TYPES:
        _keys, parse = EXTRA_OBJECT_TYPES[kind]
        obj.params = parse(t, base)
    if t.has("path"):
        obj.params["path"] = parse_path(t, "path")
    t.finish()
    return obj


def load_toml(path) -> Scene:
    """Read and validate a TOML scene file (:func:`raytrace.scene.load_scene` reads any
    scene file).  Raises SceneError on any mistake."""
    path = Path(path)
    file = str(path)
    raw_bytes = read_scene_bytes(path, "a TOML file")
    try:
        data = tomllib.loads(raw_bytes.decode("utf-8").removeprefix("\ufeff"))
    except UnicodeDecodeError:
        raise SceneError(file, "", "expected UTF-8 text (a TOML file)") from None
    except tomllib.TOMLDecodeError as e:
        raise SceneError(file, "", one_line(f"invalid TOML: {e}")) from None
    except RecursionError:
        raise SceneError(
            file,
            "",
            f"nesting too deep: arrays or inline tables nested beyond {MAX_NESTING} levels",
        ) from None
    except ValueError as e:  # e.g. an integer of more digits than Python converts
        raise SceneError(file, "", one_line(f"invalid TOML: {e}")) from None
    return scene_from_dict(data, path, hashlib.sha256(raw_bytes).hexdigest())


def _plain(file, v, depth: int = 0, node=None, bulk: bool = False):
    """``v`` (a scene's data, or a value inside it) with what a dict made in Python may hold
    in place of TOML's lists and numbers made plain: tuples as lists, numpy arrays as
    nested lists (``tolist``), numpy scalars as Python numbers and booleans.  A bulk
    object's arrays (``bulk``: the keys of an ``objects`` table whose type is in
    :data:`BULK_OBJECTS`) stay arrays, which its parser reads without a Python loop.
    Copies only the containers on the way to a changed value, so TOML's data (always
    plain) comes back as the same object.  SceneError when arrays or tables nest deeper
    than :data:`MAX_NESTING` (the key path is spelled out only for the error); the
    recursion is bounded by that check."""
    if depth > MAX_NESTING:
        raise SceneError(
            file,
            _key_path(node),
            f"nesting too deep: arrays or tables nested beyond {MAX_NESTING} levels",
        )
    if isinstance(v, str) and len(v) > MAX_TEXT:
        raise SceneError(file, _key_path(node), f"a string of {len(v):,} characters; "
                                                f"at most {MAX_TEXT} (README, Limits)")  # fmt: skip
    if isinstance(v, dict):
        kind = v.get("type")
        inner = isinstance(kind, str) and kind in BULK_OBJECTS
        out = None
        for k, x in v.items():
            if len(str(k)) > MAX_TEXT:  # (a 5,000-character material name was taken)
                raise SceneError(file, _key_path(node), f"a key of {len(str(k)):,} "
                                 f"characters; at most {MAX_TEXT} (README, Limits)")  # fmt: skip
            y = _plain(file, x, depth + 1, (node, str(k)), inner)
            if y is not x:
                if out is None:
                    out = dict(v)
                out[k] = y
        return v if out is None else out
    if isinstance(v, list | tuple):
        out = None if isinstance(v, list) else list(v)
        if all(type(x) in _PLAIN_NUMBERS for x in v):  # the common leaf list: nothing inside
            return v if out is None else out
        for j, x in enumerate(v):
            y = _plain(file, x, depth + 1, (node, j))
            if y is not x:
                if out is None:
                    out = list(v)
                out[j] = y
        return v if out is None else out
    if isinstance(v, np.ndarray):
        return v if bulk else _plain(file, v.tolist(), depth, node)
    if isinstance(v, np.generic):
        return v.item()
    return v


_PLAIN_NUMBERS = frozenset((int, float, bool))  #: (strings are checked one by one)


def _key_path(node) -> str:
    """The key path of :func:`_plain`'s ``node`` (a chain of (parent, key) pairs), as the
    errors spell it (``objects[3].name``), at most 200 characters."""
    parts = []
    while node is not None:
        node, k = node
        parts.append(f"[{k}]" if isinstance(k, int) else f".{k}")
    return one_line("".join(reversed(parts)).lstrip("."), 200)


def scene_from_dict(data: dict, path, sha256: str = "") -> Scene:
    """Validate an already-parsed scene: a dict as tomllib returns it, or one made in
    Python, which may also hold tuples, numpy arrays and numpy scalars where TOML has
    arrays and numbers (:func:`_plain`)."""
    path = Path(path)
    file = str(path)
    data = _plain(file, data)
    top = Table(file, data, "")
    render = _render(file, top.raw("render", {}))
    camera = _camera(file, top.raw("camera"), render.width / render.height)
    mats_raw = top.raw("materials", {})
    if not isinstance(mats_raw, dict):
        raise SceneError(file, "materials", "expected tables [materials.NAME]")
    materials = {name: _material(file, name, m, render.model) for name, m in mats_raw.items()}
    lights_raw = top.raw("lights", [])
    if not isinstance(lights_raw, list):
        raise SceneError(file, "lights", "expected an array of tables [[lights]]")
    lights = [_light(file, i, d, render.model) for i, d in enumerate(lights_raw)]
    objs_raw = top.raw("objects", [])
    if not isinstance(objs_raw, list):
        raise SceneError(file, "objects", "expected an array of tables [[objects]]")
    reader = mtl.MaterialReader()  # mesh files' face groups and materials, each read once
    objects = []
    for i, d in enumerate(objs_raw):
        if isinstance(d, dict) and d.get("type") == "mesh" and "material" not in d:
            objects += _mesh_objects(file, i, d, materials, path.parent, reader, render.model)
        else:
            objects.append(_object(file, i, d, materials, path.parent, reader))
    _read_textures(file, materials)  # after the objects: mesh files add materials
    anim = Table(file, top.raw("animation", {}), "animation")
    fps = anim.number("fps", 24.0, lo=0.0, lo_open=True)
    if anim.has("frames") and anim.has("duration"):
        raise anim.error(
            "duration", "give either frames (a count) or duration (seconds, with fps), not both"
        )
    if anim.has("duration"):
        duration = anim.number("duration", lo=0.0, lo_open=True)
        n = duration * fps  # frames at t = 0, 1/fps, ..., duration: round(n) + 1 of them
        if not n < MAX_FRAMES - 1:
            raise anim.error(
                "duration",
                f"expected at most {MAX_FRAMES} frames, got duration * fps = {n:g}",
            )
        frames = max(1, round(n) + 1)
    else:
        frames = anim.integer("frames", 1, 1, MAX_FRAMES)
    animation = Animation(frames=frames, fps=fps)
    anim.finish()
    top.finish()
    return Scene(
        path=path,
        render=render,
        camera=camera,
        materials=materials,
        lights=lights,
        objects=objects,
        sha256=sha256,
        animation=animation,
    )
