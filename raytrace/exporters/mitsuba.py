"""Our scene as a Mitsuba 3 XML scene of Mitsuba's *own* plugins (``raytrace export --format
mitsuba``), so that Mitsuba's command line (``mitsuba scene.xml``) or ``mi.load_file``
renders it with no plugin of ours.  (:mod:`raytrace.validation.reference.convert` is the
other converter: a ``mi.load_dict`` dictionary with our own BSDF and integrator, exact by
construction, for the reference images.)

The output folder receives ``NAME.xml`` and, in ``meshes/``, one binary PLY file per mesh
object (written with trimesh): the very world-space triangles of
:func:`raytrace.geometry.build`, with our vertex normals for ``phong`` / ``gouraud``
objects (``face_normals = false``) and none for flat ones (``face_normals = true``, so
Mitsuba shades with ``cross(p1 - p0, p2 - p0)`` as we do), and our uvs where the object has
them (otherwise both renderers use the barycentrics).  Image textures are copied into
``textures/``.

What is exact (the same image in expectation, up to Mitsuba's sampling noise and float32):

* cameras: ``perspective`` with our ``fov`` as ``fov`` + ``fov_axis = "y"`` (the view-plane
  form: the window's vertical angle and its off-centre part as principal point offsets),
  ``to_world`` a ``lookat`` from the eye; ``orthographic`` / oblique: Mitsuba's
  ``orthographic`` sensor with our window and shear in its ``to_world`` matrix (the same
  construction as the reference converter);
* spheres (``sphere``, each sphere of a ``spheres`` set): Mitsuba's exact ``sphere``, with
  ``flip_normals`` for a negative radius; every other object: its triangles as ``ply``;
* materials as sums of lobes (a Mitsuba ``blendbsdf`` is a weighted mixture, so a sum
  ``a f_a + b f_b`` is written as weights ``a / (a + b)``, ``b / (a + b)`` of the lobes
  scaled by ``a + b``): Lambert ``diffuse`` (rgb, or a ``checkerboard`` texture with
  ``to_uv = scale(s)``), mirrors ``conductor`` (``material = "none"``,
  ``specular_reflectance = k_r``), Fresnel dielectrics ``dielectric`` (``int_ior = ior``,
  ``ext_ior = 1``, ``specular_reflectance = k_r``, ``specular_transmittance = k_t``), and
  ``twosided`` around opaque two-sided materials;
* lights: ``point`` (``intensity``), ``spot`` (``cutoff_angle``, ``beam_width``: Mitsuba's
  falloff is ours), ``directional`` (``irradiance``);
* ``[render]``: ``hdrfilm`` of our size with a ``box`` rfilter, a ``stratified`` sampler
  (``jitter`` ours) where spp is a square, else ``independent``, with our spp and seed,
  ``direct`` for ``max_depth = 0``.

What is written as the nearest Mitsuba counterpart (said in an XML comment at the element
and in one line of :attr:`MitsubaExport.notes` each, which ``raytrace export`` prints):

* ``max_depth = d > 0``: ``path`` with ``max_depth = d + 2`` (Mitsuba counts path
  vertices: 2 is direct light only, each further one a bounce, measured), which also traces
  diffuse interreflection, absent from our Whitted tree: exact only where no light reaches a
  surface by way of a diffuse or glossy one;
* the Phong lobe (``specular``): ``roughconductor`` (Beckmann, ``material = "none"``,
  ``alpha = sqrt(1 / (2 n + 1))``, the width of ``cos^n`` of the angle between R and V,
  which is about twice the half-vector angle);
* transmission without Fresnel: ``dielectric`` with ``specular_reflectance = 0``, which
  weights the refracted ray by ``(1 - F)`` (exact for ``ior = 1``);
* lights whose attenuation is not ``1 / d^2`` (``attenuation``, ``falloff = false``): the
  same light with ``1 / d^2`` and its intensity scaled to be right at ``d``, the light's
  distance to the centre of the scene's bounds;
* ``ambient``: a ``constant`` emitter of that radiance (which Mitsuba occludes and reflects
  by the BSDF: an unoccluded Lambert surface gets ``k_d I_a``, ours ``k_a I_a`` everywhere),
  with ``hide_emitters`` when the background is black; a ``background`` other than the
  ambient has no counterpart (a visible emitter also lights the scene) and is left out;
* ``jitter = false`` at a spp that is not a square (``independent``), adaptive sampling
  (its spp, uniform);
* a material's own ``ambient``, ``phong = "classic"``, Gouraud shading (written with the
  vertex normals: Mitsuba interpolates normals, not lighting), ``cull_backfaces`` on an
  open mesh (Mitsuba does not cull), a lens window whose aspect is not the film's (square
  pixels), an animated scene (frame 0), lobes of a dielectric other than its Fresnel pair
  (Mitsuba's are one-sided), an image texture mixed with other lobes (a ``bitmap`` cannot
  be scaled, so it keeps its blend weight), and any reflectance above 1 (RGB variants
  render it; spectral ones refuse it).
"""

from __future__ import annotations

import contextlib
import math
import os
import re
import shutil
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from .. import __version__, files
from ..camera import mitsuba_clip_range, mitsuba_parallel_to_world
from ..errors import UserError
from ..geometry import KIND_SPHERE, build, is_closed
from ..scene.animate import has_paths
from ..scene.model import Checker, Scene
from ..scene.settings import with_settings
from ..shading.microfacet import microfacet_alpha

#: The ``version`` attribute of the scene element we write.
SCENE_VERSION = "3.0.0"
#: Sub-folders of the output folder for meshes and copied image textures.
MESH_FOLDER = "meshes"
TEXTURE_FOLDER = "textures"
#: Safe characters for Mitsuba ids and file names we make (``$`` would be substituted).
_SAFE = re.compile(r"[^A-Za-z0-9_.-]")


# ----------------------------------------------------------------------------- XML text
@dataclass
class _E:
    """An XML element: tag, attributes (in order), children, and a comment written just
    before it."""

    tag: str | None  #: None: only the comment
    attrs: dict
    children: list = field(default_factory=list)
    comment: str | list | None = None  #: a line, or one line each


def _num(x) -> str:
    """The shortest text that reads back as the same float64."""
    return repr(float(x))


def _nums(v) -> str:
    return ", ".join(_num(x) for x in v)


def _rgb(name, c) -> _E:
    return _E("rgb", {"name": name, "value": _nums(c)})


def _float(name, x) -> _E:
    return _E("float", {"name": name, "value": _num(x)})


def _int(name, n) -> _E:
    return _E("integer", {"name": name, "value": str(int(n))})


def _bool(name, b) -> _E:
    return _E("boolean", {"name": name, "value": "true" if b else "false"})


def _str(name, s) -> _E:
    return _E("string", {"name": name, "value": str(s)})


def _xyz(tag, name, p) -> _E:
    return _E(tag, {"name": name, "x": _num(p[0]), "y": _num(p[1]), "z": _num(p[2])})


def _matrix(name, m) -> _E:
    text = " ".join(_num(x) for x in np.asarray(m, float).ravel())
    return _E("transform", {"name": name}, [_E("matrix", {"value": text})])


def _lookat(name, origin, target, up) -> _E:
    return _E(
        "transform",
        {"name": name},
        [_E("lookat", {"origin": _nums(origin), "target": _nums(target), "up": _nums(up)})],
    )


def _comment_text(text: str) -> str:
    text = " ".join(str(text).split())
    while "--" in text:
        text = text.replace("--", "- -")
    return text.rstrip("-")


def _write(e: _E, out: list, depth: int = 0) -> None:
    pad = "    " * depth
    for c in [e.comment] if isinstance(e.comment, str) else e.comment or ():
        out.append(f"{pad}<!-- {_comment_text(c)} -->")
    if e.tag is None:  # a comment on its own
        return
    attrs = "".join(f" {k}={quoteattr(str(v))}" for k, v in e.attrs.items())
    if not e.children:
        out.append(f"{pad}<{e.tag}{attrs}/>")
        return
    out.append(f"{pad}<{e.tag}{attrs}>")
    for c in e.children:
        _write(c, out, depth + 1)
    out.append(f"{pad}</{e.tag}>")


# ----------------------------------------------------------------------------- the export
@dataclass
class MitsubaExport:
    """An export built in memory: the XML text, the other files (relative path -> bytes,
    or the Path of a file to copy), and the nearest-not-exact items, one line each."""

    name: str  #: file name of the XML (``STEM.xml``)
    xml: str
    files: dict  #: relative path (str) -> bytes | Path
    notes: list[str]
    counts: dict  #: what was written: shapes, meshes, bsdfs, emitters

    def paths(self, outdir) -> list[Path]:
        """Every file this export writes in ``outdir``, the XML first."""
        outdir = Path(outdir)
        return [outdir / self.name] + [outdir / k for k in self.files]


def _safe(name: str, taken: set, prefix: str) -> str:
    """``name`` as an id / file-name part that Mitsuba reads back verbatim (unchanged when it
    already is one: letters, digits, ``_ . -``, a letter first), unique among ``taken``
    (which it joins)."""
    base = _SAFE.sub("_", name)[:60]
    if not base[:1].isalpha():
        base = prefix + base
    out, k = base, 1
    while out in taken:
        k += 1
        out = f"{base}_{k}"
    taken.add(out)
    return out


def _texture(m):
    """A material's diffuse texture: a Checker, an image texture (has ``file``) or None."""
    t = getattr(m, "texture", None)
    return t if t is not None else getattr(m, "checker", None)


class _Builder:
    def __init__(self, scene: Scene, stem: str):
        self.scene = scene
        self.stem = stem
        self.notes: list[str] = []
        self.files: dict = {}
        self.ids: set = set()
        self.texture_names: set = set()  # file names in textures/ (not ids: a.png stays a.png)
        self.copied: dict = {}  # a source image's real path -> its file in textures/

    def note(self, key: str, text: str) -> str:
        """Record a nearest-not-exact item; returns the text for the XML comment."""
        line = f"{key}: {text}"
        self.notes.append(line)
        return "nearest, not exact: " + line

    # ------------------------------------------------------------------- materials
    def bsdf(self, name, m, bsdf_id) -> _E:
        key = f"materials.{name}"
        comments = []
        comps = []  # (magnitude, build(scale) -> _E)
        kd = np.asarray(m.diffuse, float)
        tex = _texture(m)
        if isinstance(tex, Checker):
            c0, c1, s = np.asarray(tex.color0, float), np.asarray(tex.color1, float), tex.scale

            def checker(f, c0=c0, c1=c1, s=s):
                t = _E(
                    "texture",
                    {"type": "checkerboard", "name": "reflectance"},
                    [
                        _rgb("color0", c0 * f),
                        _rgb("color1", c1 * f),
                        _E(
                            "transform",
                            {"name": "to_uv"},
                            [_E("scale", {"x": _num(s), "y": _num(s)})],
                        ),
                    ],
                )
                return _E("bsdf", {"type": "diffuse"}, [t])

            comps.append((max(c0.max(), c1.max(), 1e-300), checker, "checker"))
        elif tex is not None:  # an image texture: copied beside the scene
            rel = self.texture_file(tex.file)
            s = float(getattr(tex, "scale", 1.0))

            def bitmap(f, rel=rel, s=s):
                # our uv (0, 0) is the image's bottom-left, Mitsuba's bitmap's top-left:
                # to_uv = scale(s, -s) turns one into the other for every s
                t = _E(
                    "texture",
                    {"type": "bitmap", "name": "reflectance"},
                    [
                        _str("filename", rel),
                        _E(
                            "transform",
                            {"name": "to_uv"},
                            [_E("scale", {"x": _num(s), "y": _num(-s)})],
                        ),
                    ],
                )
                return _E("bsdf", {"type": "diffuse"}, [t])

            comps.append((None, bitmap, "image"))
        elif kd.max() > 0:
            comps.append(
                (
                    kd.max(),
                    lambda f, kd=kd: _E("bsdf", {"type": "diffuse"}, [_rgb("reflectance", kd * f)]),
                    "diffuse",
                )
            )
        ks = np.asarray(m.specular, float)
        if ks.max() > 0:
            alpha = microfacet_alpha(m.shininess)

            def rough(f, ks=ks, alpha=alpha):
                return _E(
                    "bsdf",
                    {"type": "roughconductor"},
                    [
                        _str("material", "none"),
                        _str("distribution", "beckmann"),
                        _float("alpha", alpha),
                        _rgb("specular_reflectance", ks * f),
                    ],
                )

            comps.append((ks.max(), rough, "phong"))
            comments.append(
                self.note(
                    key,
                    f"specular (Phong lobe, shininess {m.shininess:g}"
                    + (', phong = "classic"' if m.phong == "classic" else "")
                    + f") written as roughconductor (Beckmann, alpha {alpha:.4g})",
                )
            )
        kr = np.asarray(m.mirror, float)
        kt = np.asarray(m.transmission, float)
        if m.fresnel:
            mag = max(kr.max(), kt.max())

            def dielectric(f, kr=kr, kt=kt, ior=m.ior):
                kids = [_float("int_ior", ior), _float("ext_ior", 1.0)]
                if not np.all(kr * f == 1.0):
                    kids.append(_rgb("specular_reflectance", kr * f))
                if not np.all(kt * f == 1.0):
                    kids.append(_rgb("specular_transmittance", kt * f))
                return _E("bsdf", {"type": "dielectric"}, kids)

            comps.append((max(mag, 1e-300), dielectric, "dielectric"))
        else:
            if kr.max() > 0:
                comps.append(
                    (
                        kr.max(),
                        lambda f, kr=kr: _E(
                            "bsdf",
                            {"type": "conductor"},
                            [_str("material", "none"), _rgb("specular_reflectance", kr * f)],
                        ),
                        "mirror",
                    )
                )
            if kt.max() > 0:

                def transmit(f, kt=kt, ior=m.ior):
                    return _E(
                        "bsdf",
                        {"type": "dielectric"},
                        [
                            _float("int_ior", ior),
                            _float("ext_ior", 1.0),
                            _rgb("specular_reflectance", (0.0, 0.0, 0.0)),
                            _rgb("specular_transmittance", kt * f),
                        ],
                    )

                comps.append((kt.max(), transmit, "transmission"))
                if m.ior != 1.0:
                    comments.append(
                        self.note(
                            key,
                            f"transmission without fresnel (ior {m.ior:g}) written as a "
                            "dielectric without its reflection, which weights the refracted "
                            "ray by (1 - F)",
                        )
                    )
        if not comps:
            comps.append(
                (
                    1.0,
                    lambda f: _E(
                        "bsdf", {"type": "diffuse"}, [_rgb("reflectance", (0.0, 0.0, 0.0))]
                    ),
                    "black",
                )
            )
        if m.is_dielectric and any(
            k in ("diffuse", "checker", "image", "phong") for _, _, k in comps
        ):
            comments.append(
                self.note(
                    key,
                    "the diffuse / Phong lobes of a dielectric are two-sided in our tracer, "
                    "one-sided in Mitsuba",
                )
            )
        if m.ambient is not None and max(self.scene.render.ambient) > 0:
            comments.append(
                self.note(
                    key,
                    "its own ambient k_a has no counterpart: the constant emitter that stands "
                    "for the ambient light is reflected by the diffuse lobe",
                )
            )
        e = self.mixture(comps, key, comments)
        if m.twosided and not m.is_dielectric:
            e = _E("bsdf", {"type": "twosided"}, [e])
        e.attrs = {"type": e.attrs["type"], "id": bsdf_id}
        e.comment = comments or None
        return e

    def mixture(self, comps, key, comments) -> _E:
        """The sum of the lobes ``comps``: one lobe as it is, several as nested ``blendbsdf``
        with weights in proportion to their magnitudes (largest channel) and each lobe
        scaled by the total.  Mitsuba refuses reflectances above 1, so a total above 1
        (or one lobe above 1) is written scaled down to 1 (nearest); an image texture,
        which cannot be scaled, keeps its weight (nearest)."""
        if any(m is None for m, _, _ in comps) and len(comps) > 1:
            comments.append(
                self.note(key, "an image texture mixed with other lobes keeps its blend weight")
            )
        comps = [(1.0 if m is None else m, mk, k) for m, mk, k in comps]
        total = sum(m for m, _, _ in comps)
        if total > 1.0 and any(k != "image" for _, _, k in comps):
            comments.append(
                self.note(
                    key,
                    f"its lobes add up to {total:.4g} > 1 (largest channel; Mitsuba refuses "
                    f"reflectances above 1): written scaled by 1 / {total:.4g}",
                )
            )

        def build_from(i, weight_left):
            mag, make, kind = comps[i]
            f = 1.0 if kind == "image" else (1.0 if total > 1.0 else total) / mag
            e = make(f)
            if i == len(comps) - 1:
                return e
            p = mag / weight_left  # this lobe's share of what is left
            rest = build_from(i + 1, weight_left - mag)
            return _E("bsdf", {"type": "blendbsdf"}, [_float("weight", 1.0 - p), e, rest])

        return build_from(0, total)

    def texture_file(self, src) -> str:
        """The file in ``textures/`` that the image ``src`` is copied to: one copy however
        many materials use it, named as the source (made safe, unique among the copies)."""
        src = Path(src)
        real = os.path.realpath(src)
        if real not in self.copied:
            name = _safe(src.stem, self.texture_names, "tex_")
            self.copied[real] = rel = f"{TEXTURE_FOLDER}/{name}{src.suffix.lower()}"
            self.files[rel] = src
        return self.copied[real]

    def sampler(self) -> _E:
        """Our samples as a Mitsuba sampler: ``stratified`` where spp is a square (our
        grid is then its strata, jittered or at their centres as ours), else
        ``independent`` (the same expected image; stratum centres, ``jitter = false``,
        have no counterpart: nearest); our ``seed`` (a different pattern in Mitsuba, the
        same when read back); adaptive sampling is written as its spp uniform samples
        (nearest)."""
        rs = self.scene.render
        square = math.isqrt(rs.spp) ** 2 == rs.spp
        kids = [_int("sample_count", rs.spp), _int("seed", rs.seed)]
        comments = []
        if square:
            kids.append(_bool("jitter", bool(rs.jitter)))
        elif not rs.jitter:
            comments.append(
                self.note(
                    "render.jitter",
                    f"jitter = false at {rs.spp} spp: Mitsuba's stratified sampler has square "
                    "sample counts only; written as independent (random) samples",
                )
            )
        if rs.adaptive is not None:
            comments.append(
                self.note(
                    "render.adaptive",
                    f"adaptive anti-aliasing written as {rs.spp} samples in every pixel "
                    "(Mitsuba has no adaptive sampler)",
                )
            )
        kind = "stratified" if square else "independent"
        return _E("sampler", {"type": kind}, kids, comments or None)

    # ------------------------------------------------------------------- camera
    def sensor(self, bounds) -> _E:
        scene = self.scene
        cam, rs = scene.camera, scene.render
        width, height = rs.width, rs.height
        aspect = width / height
        xmin, xmax, ymin, ymax = cam.window
        cx, cy = (xmin + xmax) / 2, (ymin + ymax) / 2
        wx, wy = xmax - xmin, ymax - ymin
        right, up, fwd = (np.asarray(v, float) for v in (cam.right, cam.true_up, cam.forward))
        eye = np.asarray(cam.position, float) + cam.z_prp * (-fwd)
        near, far = mitsuba_clip_range(cam, bounds)
        film = _E(
            "film",
            {"type": "hdrfilm"},
            [
                _int("width", width),
                _int("height", height),
                _str("pixel_format", "rgb"),
                _E("rfilter", {"type": "box"}),
            ],
        )
        sampler = self.sampler()
        comments = []
        if has_paths(self.original):
            comments.append(self.note("animation", "an animated scene: frame 0 is exported"))
        if cam.type == "perspective":
            if abs((wx / wy) / aspect - 1.0) > 1e-6:
                comments.append(
                    self.note(
                        "camera.window",
                        f"aspect {wx / wy:.6g} differs from the film's {width}x{height}: "
                        "Mitsuba's pixels are square, the window's height is kept",
                    )
                )
            dp = cam.z_prp - cam.z_vp
            kids = []
            if cam.fov is not None and cx == 0 and cy == 0:
                kids.append(_float("fov", cam.fov))
            else:
                kids.append(_float("fov", math.degrees(2.0 * math.atan((wy / 2) / dp))))
                if cx != 0:
                    kids.append(_float("principal_point_offset_x", cx / wx))
                if cy != 0:
                    kids.append(_float("principal_point_offset_y", -cy / wy))
            kids[1:1] = [_str("fov_axis", "y")]
            # the lookat of the camera's own position / look_at / up when the eye is there
            if cam.z_prp == 0:
                target, upv, origin = cam.look_at, cam.up, cam.position
            else:
                origin, target, upv = eye, eye + fwd, up
            kids += [
                _float("near_clip", near),
                _float("far_clip", far),
                _lookat("to_world", origin, target, upv),
                sampler,
                film,
            ]
            return _E("sensor", {"type": "perspective"}, kids, comments or None)
        # Parallel (orthographic or oblique): the shear goes into to_world's third column
        m = mitsuba_parallel_to_world(cam, aspect)
        if abs((wx / wy) / aspect - 1.0) > 1e-6:
            comments.append(
                self.note(
                    "camera.view_height",
                    f"window aspect {wx / wy:.6g} differs from the film's {width}x{height}: "
                    "Mitsuba's pixels are square, the window's height is kept",
                )
            )
        kids = [
            _float("near_clip", near),
            _float("far_clip", far),
            _matrix("to_world", m),
            sampler,
            film,
        ]
        return _E("sensor", {"type": "orthographic"}, kids, comments or None)

    # ------------------------------------------------------------------- lights
    def emitters(self, centre) -> list:
        out = []
        for k, lt in enumerate(self.scene.lights):
            key = f"lights[{k}]"
            comment = None
            intensity = np.asarray(lt.intensity, float)
            if not lt.inverse_square:
                d = float(np.linalg.norm(np.asarray(lt.position, float) - centre))
                d = d if d > 0 else 1.0
                a0, a1, a2 = lt.attenuation
                k = d * d / (a0 + d * (a1 + d * a2))
                intensity = intensity * k
                comment = self.note(
                    key,
                    f"attenuation 1 / ({a0:g} + {a1:g} d + {a2:g} d^2) has no counterpart: "
                    f"written with 1 / d^2 and its intensity times {k:.6g} (right at {d:.6g}, "
                    "its distance to the centre of the scene's bounds)",
                )
            if lt.type == "point":
                e = _E(
                    "emitter",
                    {"type": "point"},
                    [_xyz("point", "position", lt.position), _rgb("intensity", intensity)],
                )
            elif lt.type == "directional":
                e = _E(
                    "emitter",
                    {"type": "directional"},
                    [_xyz("vector", "direction", lt.direction), _rgb("irradiance", lt.irradiance)],
                )
            elif lt.type == "spot":
                axis = np.subtract(lt.look_at, lt.position)
                axis = axis / np.linalg.norm(axis)
                up = (0.0, 1.0, 0.0) if abs(axis[1]) < 0.9 else (1.0, 0.0, 0.0)
                e = _E(
                    "emitter",
                    {"type": "spot"},
                    [
                        _rgb("intensity", intensity),
                        _float("cutoff_angle", lt.cutoff_angle),
                        _float("beam_width", lt.beam_width),
                        _lookat("to_world", lt.position, lt.look_at, up),
                    ],
                )
            else:
                raise UserError(
                    f"{self.scene.path}: {key}: light type {lt.type!r} has no Mitsuba counterpart"
                )
            e.comment = comment
            out.append(e)
        rs = self.scene.render
        amb, bg = np.asarray(rs.ambient, float), np.asarray(rs.background, float)
        self.hide_emitters = False
        if amb.max() > 0:
            self.hide_emitters = bg.max() == 0
            text = (
                "ambient light written as a constant emitter of that radiance (Mitsuba occludes "
                "it and reflects it by the BSDF: k_d I_a on an unoccluded Lambert surface)"
                + ("; hide_emitters keeps the black background" if self.hide_emitters else "")
            )
            comment = self.note("render.ambient", text)
            if bg.max() > 0 and not np.array_equal(bg, amb):
                comment = [comment]
                comment.append(
                    self.note(
                        "render.background",
                        "a background other than the ambient has no counterpart; the constant "
                        "emitter's radiance is seen instead",
                    )
                )
            out.append(_E("emitter", {"type": "constant"}, [_rgb("radiance", amb)], comment))
        elif bg.max() > 0:
            text = self.note(
                "render.background",
                "no counterpart (an emitter seen by escaping rays also lights the scene): "
                "left out, escaping rays are black",
            )
            out.insert(0, _E(None, {}, comment=text))
        return out

    # ------------------------------------------------------------------- shapes
    def shapes(self, geometry, bsdf_ids) -> list:
        import trimesh

        out = []
        n_meshes = 0
        for i, obj in enumerate(self.scene.objects):
            key = f"objects[{i}]"
            ref = _E("ref", {"id": bsdf_ids[obj.material]})
            mat = self.scene.materials[obj.material]
            if geometry.kind[i] == KIND_SPHERE:
                r0, n = int(geometry.face0[i]), int(geometry.nprims[i])
                for s in geometry.spheres[r0 : r0 + n]:
                    rot = s[4:].reshape(3, 3).T  # world-from-object
                    kids = []
                    if np.array_equal(rot, np.eye(3)):
                        kids += [_xyz("point", "center", s[:3]), _float("radius", abs(s[3]))]
                    else:
                        t = np.eye(4)
                        t[:3, :3] = rot * abs(s[3])
                        t[:3, 3] = s[:3]
                        kids.append(_matrix("to_world", t))
                    if s[3] < 0:
                        kids.append(_bool("flip_normals", True))
                    out.append(_E("shape", {"type": "sphere"}, [*kids, ref]))
                continue
            md = geometry.mesh(i)
            if len(md.faces) == 0:
                continue
            smooth = obj.shading in ("phong", "gouraud")
            comments = []
            if obj.shading == "gouraud":
                comments.append(
                    self.note(
                        key,
                        "Gouraud shading written with its vertex normals (Mitsuba interpolates "
                        "normals, not the lighting)",
                    )
                )
            if obj.cull_backfaces and (mat.is_dielectric or not is_closed(md.faces)):
                comments.append(
                    self.note(
                        key,
                        "cull_backfaces has no counterpart (Mitsuba does not cull); exact only "
                        "for a closed opaque mesh",
                    )
                )
            rel = f"{MESH_FOLDER}/{_safe(self.stem, set(), 'scene')}_{i:04d}.ply"
            visual = None
            if md.uvs is not None:
                visual = trimesh.visual.TextureVisuals(uv=np.asarray(md.uvs, float))
            tm = trimesh.Trimesh(
                vertices=np.asarray(md.vertices, float),
                faces=np.asarray(md.faces, np.int64),
                vertex_normals=np.asarray(md.normals, float) if smooth else None,
                visual=visual,
                process=False,
                validate=False,
            )
            self.files[rel] = tm.export(file_type="ply", encoding="binary", vertex_normal=smooth)
            n_meshes += 1
            attrs = {"type": "ply"}
            if obj.name and not _SAFE.search(obj.name) and obj.name not in self.ids:
                self.ids.add(obj.name)
                attrs["id"] = obj.name
            kids = [_str("filename", rel), _bool("face_normals", not smooth), ref]
            out.append(_E("shape", attrs, kids, comments or None))
        self.n_meshes = n_meshes
        return out

    # ------------------------------------------------------------------- all
    def build(self) -> MitsubaExport:
        scene = self.original = self.scene
        self.scene = scene = with_settings(scene)  # frame 0 of an animated scene
        geometry = build(scene)
        box = geometry.bounds()
        centre = (box[0] + box[1]) / 2 if box else np.asarray(scene.camera.position, float)
        rs = scene.render
        bsdf_ids = {}
        bsdfs = []
        for name, m in scene.materials.items():
            bsdf_ids[name] = _safe(name, self.ids, "mat_")
            bsdfs.append(self.bsdf(name, m, bsdf_ids[name]))
        emitters = self.emitters(centre)
        sensor = self.sensor(box)
        shapes = self.shapes(geometry, bsdf_ids)
        if rs.max_depth == 0:
            integ = _E("integrator", {"type": "direct"})
        else:
            integ = _E("integrator", {"type": "path"}, [_int("max_depth", rs.max_depth + 2)])
            if any(_has_rough_lobe(m) for m in scene.materials.values()):
                integ.comment = self.note(
                    "render.max_depth",
                    f"max_depth {rs.max_depth} written as path with max_depth "
                    f"{rs.max_depth + 2}, which also traces diffuse interreflection (our "
                    "Whitted tree follows only mirror and refraction rays)",
                )
        if self.hide_emitters:
            integ.children.append(_bool("hide_emitters", True))
        children = [integ, sensor, *bsdfs, *emitters, *shapes]
        root = _E("scene", {"version": SCENE_VERSION}, children)
        lines = [
            '<?xml version="1.0" encoding="utf-8"?>',
            f"<!-- {_comment_text(f'Exported from {scene.path.name} by raytrace export')} "
            f"(raytrace {__version__}). -->",
            "<!-- Mapping (what is exact, what is nearest): README.md, section Mitsuba 3 XML. -->",
        ]
        if self.notes:
            lines.append(f"<!-- {len(self.notes)} nearest, not exact: see the comments below. -->")
        _write(root, lines)
        counts = {
            "shapes": len(shapes),
            "meshes": self.n_meshes,
            "bsdfs": len(bsdfs),
            "emitters": sum(e.tag == "emitter" for e in emitters),
        }
        return MitsubaExport(
            name=f"{_safe(self.stem, set(), 'scene')}.xml",
            xml="\n".join(lines) + "\n",
            files=self.files,
            notes=self.notes,
            counts=counts,
        )


def _has_rough_lobe(m) -> bool:
    """A lobe that scatters light into many directions (Lambert, textured, Phong)."""
    return max(m.diffuse) > 0 or max(m.specular) > 0 or _texture(m) is not None


def build_mitsuba(scene: Scene, stem: str | None = None) -> MitsubaExport:
    """The Mitsuba 3 XML export of ``scene`` (a :class:`raytrace.scene.Scene`), in memory:
    ``stem`` names the XML (``STEM.xml``, default the scene file's stem) and its meshes.
    Raises SceneError when the geometry cannot be built."""
    return _Builder(scene, stem or scene.path.stem).build()


def export_mitsuba(
    scene: Scene, outdir, *, force: bool = False
) -> tuple[MitsubaExport, list[Path]]:
    """Write ``scene`` as a Mitsuba 3 XML scene into the folder ``outdir`` (created if
    missing): ``STEM.xml``, ``meshes/STEM_NNNN.ply``, ``textures/...``.  Every file is
    written atomically; an existing one is replaced only with ``force`` (else UserError,
    one line).  Returns the export and the paths written, the XML first."""
    outdir = Path(outdir)
    if outdir.exists() and not outdir.is_dir():
        raise UserError(f"-o {outdir}: exists and is not a folder")
    exp = build_mitsuba(scene)
    paths = exp.paths(outdir)
    for p in paths:
        if p.is_dir():
            raise UserError(f"{p}: is a folder, expected to write a file there")
    # never over what the scene reads, --force or not (an export of an export, into its folder)
    files.refuse_inputs([(f"-o {outdir}: its file", p, None) for p in paths],
                        scene.input_files(), advice="export into another folder")  # fmt: skip
    if not force:
        existing = [p for p in paths if p.exists() or p.is_symlink()]
        if existing:
            more = (
                f" (and {len(existing) - 1} more of this export's files)"
                if len(existing) > 1
                else ""
            )
            raise UserError(f"{existing[0]}: exists{more}; use --force to overwrite")
    for folder in {p.parent for p in paths}:
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise UserError(
                f"-o {outdir}: cannot create folder {folder}: {e.strerror or e}"
            ) from None
    # Every file is written to its temporary first, and only when all are complete do
    # they replace their targets: a failed write (a full disk) or an interrupt leaves
    # the folder as it was, not some new meshes beside an old XML.  The contexts close in
    # reverse order, so the meshes and textures are in place before the XML naming them.
    with files.one_commit(), contextlib.ExitStack() as stack:
        for target, data in [(paths[0], exp.xml.encode())] + [
            (outdir / rel, data) for rel, data in exp.files.items()
        ]:
            files.check_interrupt()
            tmp = stack.enter_context(files.atomic_target(target))
            try:
                if isinstance(data, Path):
                    shutil.copyfile(data, tmp)
                else:
                    tmp.write_bytes(data)
            except OSError as e:
                raise UserError(f"{target}: cannot write: {e.strerror or e}") from None
    return exp, paths
