"""The typed scene model: what a scene file means, after validation.

Every renderer (the Whitted tracer, the raster preview, the Mitsuba reference) reads this
model and nothing else; none of them parses TOML.  Colours are linear RGB triples,
positions world units, angles degrees, matrices (4, 4) float64 mapping object to world.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

Vec3 = tuple[float, float, float]
RGB = tuple[float, float, float]


@dataclass(frozen=True)
class Adaptive:
    """Whitted's adaptive anti-aliasing (``[render] adaptive``): rays through the pixel
    corners, a square split in four while its corners' radiance (clamped to [0, 1])
    differs by more than ``threshold`` in some channel, at most ``max_level`` times."""

    threshold: float = 0.05
    max_level: int = 3


@dataclass
class RenderSettings:
    width: int = 640
    height: int = 480
    spp: int = 4  #: samples per pixel, stratified
    max_depth: int = 5  #: reflection/refraction bounces after the first hit
    background: RGB = (0.0, 0.0, 0.0)  #: radiance of rays that escape
    ambient: RGB = (0.0, 0.0, 0.0)  #: ambient light I_a (radiance)
    seed: int = 0
    jitter: bool = True  #: False: samples at stratum centres (spp = 1: pixel centre)
    #: adaptive anti-aliasing instead of spp stratified samples (None: off)
    adaptive: Adaptive | None = None
    #: illumination model the scene was written in (``[render] model``): ``physical``
    #: (radiometric: ``k_d / pi``, the normalised Phong lobe, lights in W/sr and W/m^2) or
    #: ``classic`` (the notes' ``k_a I_a + sum f(d) I_l (k_d N.L + k_s (R.V)^n)``).  The
    #: loader resolves ``classic`` into the physical quantities every engine reads (its
    #: lights' values times pi, its materials' ``phong = "classic"``): this records it.
    model: str = "physical"


@dataclass
class Camera:
    """A camera, reduced to the view-plane form every projection shares.

    Viewing frame: origin ``position`` (the view reference point), axes ``right``,
    ``up``, ``back`` (= -forward, the notes' z_v pointing at the viewer).

    * ``perspective``: eye at ``position + z_prp * back``; the view plane is
      ``z_v = z_vp`` and ``window = (xmin, xmax, ymin, ymax)`` lies on it.  A ``fov``
      camera is the special case ``z_prp = 0, z_vp = -1``, ``window = +-tan(fov/2)``.
    * ``orthographic`` / ``oblique``: parallel rays; the projection plane passes through
      ``look_at``, the window is ``view_height`` high, rays start ``distance`` in front of it.
      Oblique shear: ``x_p = x + z L1 cos(phi)``, ``y_p = y + z L1 sin(phi)``,
      ``L1 = 1/tan(alpha)``.
    """

    type: str
    position: np.ndarray
    look_at: np.ndarray
    up: np.ndarray
    right: np.ndarray
    true_up: np.ndarray
    forward: np.ndarray
    window: tuple[float, float, float, float]
    z_prp: float = 0.0
    z_vp: float = -1.0
    fov: float | None = None
    view_height: float | None = None
    alpha: float = 90.0  #: oblique angle, degrees (90 = orthographic)
    phi: float = 45.0
    distance: float = 0.0  #: parallel cameras: |position - look_at|
    preset: str | None = None
    path: object = None  #: raytrace.scene.animate.Path the position follows, or None

    @property
    def l1(self) -> float:
        return 0.0 if self.type != "oblique" else 1.0 / np.tan(np.radians(self.alpha))


@dataclass
class Checker:
    """Mitsuba's ``checkerboard``: colour0 where frac(s u) > 1/2 equals frac(s v) > 1/2."""

    color0: RGB
    color1: RGB
    scale: float = 1.0


@dataclass
class ImageTexture:
    """An image as k_d: ``texel(scale u, scale v)``, bilinear between texel centres, repeated.

    uv (0, 0) is the image's bottom-left corner and (1, 1) its top-right (OBJ's ``vt``;
    Mitsuba's ``bitmap`` reads its rows top first, and its OBJ loader flips ``vt`` to
    match).  ``texels[j, i]`` is the linear RGB of the texel whose centre is at
    uv ((i + 1/2) / width, (j + 1/2) / height): row 0 is the image's bottom row.
    """

    file: Path  #: the image, absolute
    scale: float = 1.0
    width: int = 0
    height: int = 0
    #: (height, width, 3) float32 linear RGB, bottom row first (the loader decodes it)
    texels: np.ndarray | None = field(default=None, repr=False, compare=False)


@dataclass
class Material:
    name: str
    diffuse: RGB = (0.0, 0.0, 0.0)  #: k_d, albedo of the Lambertian lobe k_d / pi
    specular: RGB = (0.0, 0.0, 0.0)  #: k_s of the normalised Phong lobe
    shininess: float = 32.0  #: Phong exponent n
    ambient: RGB | None = None  #: k_a; None means "same as diffuse (and its texture)"
    mirror: RGB = (0.0, 0.0, 0.0)  #: k_r, weight of the mirror ray
    transmission: RGB = (0.0, 0.0, 0.0)  #: k_t, weight of the refracted ray
    ior: float = 1.5
    fresnel: bool = False
    twosided: bool = False
    #: what replaces ``diffuse`` (and the ambient that follows it): a checker or an image
    texture: Checker | ImageTexture | None = None
    #: ``normalized``: the energy-normalised Phong lobe ``k_s (n + 2) / (2 pi) (R . wo)^n``
    #: times ``E cos(theta_i)``; ``classic``: Phong's own highlight ``k_s (R . wo)^n`` times
    #: ``E / pi`` (no cosine, no normalisation: Foley et al. 16.1.5, NFF's model).
    phong: str = "normalized"

    @property
    def is_dielectric(self) -> bool:
        """An interface that can be crossed: both of its sides are valid."""
        return self.fresnel or max(self.transmission) > 0.0


#: a light's distance attenuation ``f(d) = 1 / (a0 + a1 d + a2 d^2)``: the physical
#: inverse square law, and none (what a point light delivers at distance 1, everywhere)
INVERSE_SQUARE, NO_ATTENUATION = (0.0, 0.0, 1.0), (1.0, 0.0, 0.0)


@dataclass
class Light:
    """A light.  Values are radiometric whatever the scene's ``[render] model``: a
    ``classic`` scene's ``I_l`` is stored as ``pi I_l`` (so that the engines' ``k_d / pi``
    gives the notes' ``k_d I_l``)."""

    type: str  #: point | directional | spot
    position: Vec3 = (0.0, 0.0, 0.0)
    intensity: RGB = (0.0, 0.0, 0.0)  #: point / spot, W/sr per channel
    direction: Vec3 = (0.0, 0.0, -1.0)  #: directional: direction the light travels
    irradiance: RGB = (0.0, 0.0, 0.0)  #: directional, W/m^2 on a surface facing it
    look_at: Vec3 = (0.0, 0.0, 0.0)  #: spot
    cutoff_angle: float = 20.0  #: spot, degrees
    beam_width: float = 15.0  #: spot, degrees (default 3/4 of cutoff)
    #: point / spot: ``(a0, a1, a2)`` of ``E = I f(d) = I / (a0 + a1 d + a2 d^2)``;
    #: INVERSE_SQUARE is the physical ``I / d^2``, NO_ATTENUATION NFF's positional lights
    attenuation: Vec3 = INVERSE_SQUARE

    @property
    def inverse_square(self) -> bool:
        """Whether the light falls off as ``1 / d^2`` (what Mitsuba's emitters do)."""
        return self.type == "directional" or tuple(self.attenuation) == INVERSE_SQUARE


@dataclass
class Object:
    """One scene object.  ``params`` holds the type's own keys (``center``, ``radius``,
    ``file``, ``segments`` ...), already validated."""

    index: int
    type: str
    material: str
    transform: np.ndarray = field(default_factory=lambda: np.eye(4))
    shading: str = "flat"  #: flat | phong | gouraud
    cull_backfaces: bool = False
    params: dict = field(default_factory=dict)
    name: str = ""


@dataclass
class Animation:
    frames: int = 1  #: frame count; animation time runs 0..1 over frames 0..frames-1
    fps: float = 24.0


@dataclass
class Scene:
    path: Path
    render: RenderSettings
    camera: Camera
    materials: dict[str, Material]
    lights: list[Light]
    objects: list[Object]
    sha256: str = ""  #: hash of the scene file's bytes (and of the files it includes)
    animation: Animation = field(default_factory=Animation)
    #: files read as part of the scene file itself (a Mitsuba XML's ``<include>`` files),
    #: each once, in the order read
    included: tuple[Path, ...] = ()

    @property
    def directory(self) -> Path:
        return self.path.parent

    def input_files(self) -> list[Path]:
        """Every file the scene reads: its own file and those it includes (:attr:`included`),
        then the files its materials, lights and objects name (texture images, meshes,
        patch data) and those the meshes read in turn (an OBJ's MTL libraries, a glTF's
        buffers and images: :func:`raytrace.geometry.shapes.mesh_companions`), in order,
        each once.  Outputs
        must never be one of these (``render``, ``reference`` and ``report`` refuse them);
        a reference is stale when one of them changed."""
        from ..geometry.shapes import mesh_companions

        found: dict[Path, None] = {Path(self.path): None}
        found.update((Path(p), None) for p in self.included)

        def walk(x):
            if isinstance(x, (str, int, float, np.ndarray)) or x is None:
                return  # (most values: no file, nothing inside)
            if isinstance(x, Path):
                if x not in found:  # each file once (10^4 objects may name one mesh)
                    found[x] = None
                    for c in mesh_companions(x):
                        found.setdefault(c, None)
            elif isinstance(x, dict):
                for v in x.values():
                    walk(v)
            elif isinstance(x, (list, tuple)):
                for v in x:
                    walk(v)
            elif dataclasses.is_dataclass(x) and not isinstance(x, type):
                for f in dataclasses.fields(x):
                    walk(getattr(x, f.name))

        walk(self.materials)
        walk(self.lights)
        walk(self.objects)
        return list(found)
