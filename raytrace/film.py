"""The film: its channel layout, the :class:`RenderResult` every engine returns, and its
files -- EXR (all channels and metadata) and PNG through OpenImageIO, written atomically.

Every file is written to a temporary name in the destination folder and renamed over
the target only once it is complete, so an interrupted render never leaves a truncated
image behind, and readers never see half a file.  NaN and Inf are replaced by 0 before
anything is written.
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import __version__
from .colour import linear_to_srgb
from .errors import UserError

# ------------------------------------------------------------------ channel layout
#: Film channels, (height, width, N_CHANNELS) float32: linear RGB radiance, alpha
#: (coverage), Z (distance along the primary ray, 0 where nothing is hit), N (unit shading
#: normal), albedo (k_d at the first hit), depth (deepest bounce), rays (rays traced).
F_RGB, F_A, F_Z, F_N, F_ALBEDO, F_DEPTH, F_RAYS = 0, 3, 4, 5, 8, 11, 12
N_CHANNELS = 13
#: The EXR channel names of the film, in film order.
CHANNEL_NAMES = (
    "R",
    "G",
    "B",
    "A",
    "Z",
    "N.X",
    "N.Y",
    "N.Z",
    "albedo.R",
    "albedo.G",
    "albedo.B",
    "depth",
    "rays",
)


def film_aovs(film: np.ndarray) -> dict:
    """The AOVs of an (H, W, N_CHANNELS) film as views: name -> (H, W) or (H, W, 3)."""
    return {
        "alpha": film[..., F_A],
        "Z": film[..., F_Z],
        "N": film[..., F_N : F_N + 3],
        "albedo": film[..., F_ALBEDO : F_ALBEDO + 3],
        "depth": film[..., F_DEPTH],
        "rays": film[..., F_RAYS],
    }


@dataclass
class RenderResult:
    """What a render produced (every engine returns one).

    image : (H, W, 3) float32 linear radiance.  aovs : name -> (H, W) or (H, W, 3) float32
    (``alpha`` coverage, ``Z`` distance along the primary ray (0 where nothing is hit),
    ``N`` unit shading normal, ``albedo``, ``depth`` deepest bounce, ``rays`` rays traced).
    """

    image: np.ndarray
    aovs: dict
    film: np.ndarray  #: (H, W, N_CHANNELS) float32, all channels
    seconds: float
    counts: dict  #: camera, shadow, reflection, refraction, pruned
    spp: int
    scene: object  #: the :class:`raytrace.scene.Scene` rendered
    timings: dict = field(default_factory=dict)
    rays_per_row: np.ndarray | None = None  #: (H,) int64 rays traced per image row
    rays_traced: np.ndarray | None = None  #: (n, 8) float32 when rendered with ``record``
    depth_counts: np.ndarray | None = None  #: (max_depth + 2, N_COUNTERS) int64 with ``profile``
    raster: dict | None = None  #: the raster engine's counts (triangles, culled, ...)

    @property
    def rays(self) -> int:
        c = self.counts
        return c["camera"] + c["shadow"] + c["reflection"] + c["refraction"]

    @property
    def rays_per_second(self) -> float:
        return self.rays / self.timings.get("trace", self.seconds) if self.seconds > 0 else 0.0


# ------------------------------------------------------------------ files


def _oiio():
    import OpenImageIO as oiio

    return oiio


def _atomic_target(path: Path):
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise UserError(f"{path}: folder {folder} does not exist")
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=path.suffix, dir=folder)
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; outputs get the usual mode
    return Path(tmp)


def _finite(a: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(
        np.nan_to_num(np.asarray(a, np.float32), nan=0.0, posinf=0.0, neginf=0.0)
    )


def write_image(
    path,
    pixels: np.ndarray,
    channel_names,
    metadata: dict | None = None,
    half: bool = False,
    compression: str = "zip",
):
    """Write (H, W, C) float pixels with the given channel names, atomically.

    EXR keeps the values as float32 (or half) with ``compression``; ``metadata`` entries
    become header attributes (str, int, float).  Other formats (PNG) get 8-bit values.
    """
    oiio = _oiio()
    path = Path(path)
    pixels = _finite(pixels)
    h, w, c = pixels.shape
    is_exr = path.suffix.lower() == ".exr"
    fmt = (oiio.HALF if half else oiio.FLOAT) if is_exr else oiio.UINT8
    spec = oiio.ImageSpec(w, h, c, fmt)
    spec.channelnames = tuple(channel_names)
    if "A" in channel_names:
        spec.alpha_channel = list(channel_names).index("A")
    if "Z" in channel_names:
        spec.z_channel = list(channel_names).index("Z")
    if is_exr:
        spec.attribute("compression", compression)
    for k, v in (metadata or {}).items():
        spec.attribute(k, v if isinstance(v, (int, float, str)) else str(v))
    tmp = _atomic_target(path)
    try:
        out = oiio.ImageOutput.create(str(tmp))
        if out is None or not out.open(str(tmp), spec):
            raise UserError(f"{path}: cannot write image: {oiio.geterror()}")
        ok = out.write_image(pixels)
        out.close()
        if not ok:
            raise UserError(f"{path}: cannot write image: {oiio.geterror()}")
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def read_image(path) -> tuple[np.ndarray, list[str], dict]:
    """Read an image: (H, W, C) float32 pixels, channel names, metadata attributes."""
    oiio = _oiio()
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: file not found")
    inp = oiio.ImageInput.open(str(path))
    if inp is None:
        raise UserError(f"{path}: cannot read image: {oiio.geterror()}")
    try:
        spec = inp.spec()
        px = inp.read_image(oiio.FLOAT)
        if px is None:
            raise UserError(f"{path}: cannot read image: {inp.geterror()}")
        meta = {a.name: a.value for a in spec.extra_attribs}
        return (
            np.asarray(px, np.float32).reshape(spec.height, spec.width, spec.nchannels),
            list(spec.channelnames),
            meta,
        )
    finally:
        inp.close()


def read_rgb(path) -> np.ndarray:
    """The R, G, B channels of an image as (H, W, 3) float32."""
    px, names, _ = read_image(path)
    try:
        idx = [names.index(c) for c in ("R", "G", "B")]
    except ValueError:
        if px.shape[2] >= 3:
            idx = [0, 1, 2]
        else:
            raise UserError(f"{path}: no R, G, B channels (has {', '.join(names)})") from None
    return px[..., idx]


def to_display(rgb: np.ndarray, exposure: float = 0.0) -> np.ndarray:
    """(H, W, 3) linear radiance -> (H, W, 3) float display values in [0, 1]:
    scale by 2^exposure, clamp, sRGB-encode (:func:`raytrace.colour.linear_to_srgb`)."""
    return linear_to_srgb(np.clip(_finite(rgb) * (2.0**exposure), 0.0, 1.0))


def write_png(path, rgb: np.ndarray, exposure: float = 0.0, alpha: np.ndarray | None = None):
    """Write an 8-bit sRGB PNG of a linear image, atomically."""
    disp = to_display(rgb, exposure)
    names = ["R", "G", "B"]
    if alpha is not None:
        disp = np.concatenate([disp, np.clip(alpha, 0, 1)[..., None]], axis=2)
        names.append("A")
    write_image(path, disp, names)


def write_heatmap(
    path,
    values: np.ndarray,
    cmap: str = "magma",
    vmin: float | None = None,
    vmax: float | None = None,
) -> None:
    """An (H, W) array as a false-colour 8-bit PNG, one pixel per pixel, written atomically.

    Values are mapped linearly from [vmin, vmax] (default: the array's own range) onto the
    matplotlib colour map ``cmap`` and clamped; NaN and Inf count as ``vmin``.
    """
    from matplotlib import colormaps

    v = np.nan_to_num(np.asarray(values, np.float64), nan=0.0, posinf=0.0, neginf=0.0)
    lo = float(v.min()) if vmin is None else float(vmin)
    hi = max(float(v.max()), lo + 1e-9) if vmax is None else float(vmax)
    e = np.clip((v - lo) / max(hi - lo, 1e-300), 0.0, 1.0)
    rgb = colormaps[cmap](e)[..., :3]
    write_image(path, np.ascontiguousarray(rgb, np.float32), ["R", "G", "B"])


def metadata(result: RenderResult) -> dict:
    """EXR header attributes describing how an image was made."""
    s = result.scene
    return {
        "raytrace:version": __version__,
        "raytrace:scene": str(s.path),
        "raytrace:scene_sha256": s.sha256,
        "raytrace:spp": int(result.spp),
        "raytrace:max_depth": int(s.render.max_depth),
        "raytrace:seed": int(s.render.seed),
        "raytrace:seconds": float(result.seconds),
        "raytrace:rays": int(result.rays),
        "Software": f"raytrace {__version__}",
    }


def write_render(
    result: RenderResult, out, png=None, exposure: float = 0.0, half: bool = False, channels=()
) -> None:
    """Write ``result`` to ``out`` (.exr: all channels; .png: display image) and optionally
    a PNG beside it.  ``channels``: extra colour models ("yiq", "hsv", "cmy") for the EXR."""
    out = Path(out)
    if out.suffix.lower() == ".exr":
        pixels = result.film
        names = list(CHANNEL_NAMES)
        if channels:
            from .colour import extra_channels

            extra = []
            for model in dict.fromkeys(channels):
                n, px = extra_channels(result.image.astype(np.float64), model)
                names.extend(n)
                extra.append(px.astype(np.float32))
            pixels = np.concatenate([pixels, *extra], axis=2)
        write_image(out, pixels, names, metadata(result), half=half)
    else:
        write_png(out, result.image, exposure)
    if png:
        write_png(png, result.image, exposure)
