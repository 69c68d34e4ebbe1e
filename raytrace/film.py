"""Film output: EXR (with AOVs and metadata) and PNG through OpenImageIO, written atomically.

Every file is written to a temporary name in the destination folder and renamed over
the target only once it is complete, so an interrupted render never leaves a truncated
image behind, and readers never see half a file.  NaN and Inf are replaced by 0 before
anything is written.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

from .errors import UserError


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
    return np.ascontiguousarray(np.nan_to_num(np.asarray(a, np.float32), nan=0.0, posinf=0.0, neginf=0.0))


def write_image(path, pixels: np.ndarray, channel_names, metadata: dict | None = None,
                half: bool = False, compression: str = "zip"):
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
        return np.asarray(px, np.float32).reshape(spec.height, spec.width, spec.nchannels), \
            list(spec.channelnames), meta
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


def srgb_encode(linear: np.ndarray) -> np.ndarray:
    """The sRGB transfer function (IEC 61966-2-1) of linear values in [0, 1]."""
    x = np.clip(linear, 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)


def to_display(rgb: np.ndarray, exposure: float = 0.0) -> np.ndarray:
    """(H, W, 3) linear radiance -> (H, W, 3) float display values in [0, 1]:
    scale by 2^exposure, clamp, sRGB-encode."""
    return srgb_encode(_finite(rgb) * (2.0 ** exposure))


def write_png(path, rgb: np.ndarray, exposure: float = 0.0, alpha: np.ndarray | None = None):
    """Write an 8-bit sRGB PNG of a linear image, atomically."""
    disp = to_display(rgb, exposure)
    names = ["R", "G", "B"]
    if alpha is not None:
        disp = np.concatenate([disp, np.clip(alpha, 0, 1)[..., None]], axis=2)
        names.append("A")
    write_image(path, disp, names)
