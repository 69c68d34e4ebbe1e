"""The film: its channel layout, the :class:`RenderResult` every engine returns, and its
files -- EXR (all channels and metadata) and PNG through OpenImageIO, written atomically.

Every file is written to a temporary name in the destination folder and renamed over
the target only once it is complete, so an interrupted render never leaves a truncated
image behind, and readers never see half a file.  NaN and Inf are replaced by 0 before
anything is written.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import __version__
from .colour import linear_to_srgb
from .errors import UserError
from .files import atomic_target, one_commit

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
    #: (H,) int64 rays traced by the band of rows (one camera-packet tile high) that starts
    #: at each row, 0 for the other rows of a band: the layout of ``render(record=...)``
    rays_per_row: np.ndarray | None = None
    rays_traced: np.ndarray | None = None  #: (n, 8) float32 when rendered with ``record``
    depth_counts: np.ndarray | None = None  #: (max_depth + 2, 5) int64 with ``profile``
    raster: dict | None = None  #: the raster engine's counts (triangles, culled, ...)
    eye_hits: int | None = None  #: camera rays that hit an object (None: the raster engine)

    @property
    def rays(self) -> int:
        return self.rays_of(self.counts)

    @staticmethod
    def rays_of(counts: dict) -> int:
        """Rays traced, of a render's counts (camera + shadow + reflection + refraction)."""
        return counts["camera"] + counts["shadow"] + counts["reflection"] + counts["refraction"]

    @property
    def rays_per_second(self) -> float:
        return self.rays / self.timings.get("trace", self.seconds) if self.seconds > 0 else 0.0


# ------------------------------------------------------------------ memory
def film_bytes(height: int, width: int, channels: int = N_CHANNELS) -> int:
    """Bytes of an (height, width, channels) float32 film."""
    return int(height) * int(width) * int(channels) * 4


def write_bytes(height: int, width: int, models: int = 0, aovs: int = 0) -> int:
    """Bytes :func:`write_render` takes beyond the film to write ``models`` colour models
    and ``aovs`` extra AOVs: each model float32 (H, W, 3), each AOV float32 (H, W),
    their blocks of rows in float64 while converted, and the blocks written."""
    pixels = int(height) * int(width)
    block = CONVERT_ROWS * int(width) * 3 * 8 * 8 if models else 0  # conversion temporaries
    return pixels * (12 * models + 4 * aovs) + block + 2 * CHUNK_BYTES


def _proc_kib(path: str, key: str) -> int | None:
    """The ``key:`` line of a /proc file in bytes (its values are in kB), or None."""
    try:
        with open(path) as f:
            for line in f:
                if line.startswith(key + ":"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    return None


def available_memory() -> int | None:
    """Bytes of memory available to a new allocation, or None where the system does not
    say: Linux's ``MemAvailable``, and no more than this process's address-space limit
    (``ulimit -v``, RLIMIT_AS) leaves beyond what it has mapped (an outside user's
    finding: under ``ulimit -v`` the check passed and numpy's allocation failed with a
    traceback)."""
    avail = _proc_kib("/proc/meminfo", "MemAvailable")
    try:
        import resource

        soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    except (ImportError, OSError, ValueError):
        return avail
    mapped = _proc_kib("/proc/self/status", "VmSize")
    if soft != resource.RLIM_INFINITY and mapped is not None:
        left = max(0, soft - mapped)
        avail = left if avail is None else min(avail, left)
    return avail


def _fmt_bytes(n: float) -> str:
    for unit in ("B", "KiB", "MiB", "GiB", "TiB"):
        if n < 1024 or unit == "TiB":
            return f"{n:.1f} {unit}"
        n /= 1024
    return f"{n:.1f} TiB"


def check_memory(need: int, what: str) -> None:
    """Raise UserError before allocating when ``need`` bytes exceed the memory available;
    ``what`` (e.g. ``"scene.toml: 16384x16384"``) starts the message."""
    avail = available_memory()
    if avail is not None and need > avail:
        raise UserError(
            f"{what}: needs about {_fmt_bytes(need)} of memory, {_fmt_bytes(avail)} is "
            "available; render a smaller image (--width/--height)"
        )


# ------------------------------------------------------------------ files


def _oiio():
    import OpenImageIO as oiio

    return oiio


#: EXR compression written by default.  ``zips`` (zlib, one scanline per block) is
#: lossless, compresses renders about as well as ``zip`` (16-line blocks; 201 vs 199 MB for
#: a 4096^2 whitted film) and writes a little faster with OpenEXR's threads; ``none`` and
#: ``rle`` write 2.5x / 1.4x faster and 4.3x / 2.5x bigger (benchmarks/exr_write.py codecs).
EXR_COMPRESSION = "zips"
#: The OpenEXR compressions offered (``pxr24``, ``b44`` and ``dwaa`` are lossy).  ``zstd``
#: (OpenEXR 3.4+, written at level 1) is lossless, writes as fast as ``none`` and about
#: 7x smaller (a 1536^2 whitted film: 0.53 s / 18 MB against zips 1.17 s / 30 MB and none
#: 0.55 s / 122 MB; 4096^2 at the default level: ``benchmarks/exr_write.py codecs``), but
#: readers built on an older OpenEXR, Mitsuba 3.9's among them, cannot open it: hence
#: not the default.
EXR_COMPRESSIONS = ("zips", "zip", "zstd", "piz", "rle", "none", "pxr24", "b44", "dwaa")
#: What each offered name is handed to OpenImageIO as (a level where ours differs).
_OIIO_COMPRESSION = {"zstd": "zstd:1"}
#: Largest finite half-float value: ``--half`` clamps to +-HALF_MAX rather than write Inf.
HALF_MAX = 65504.0
#: Bytes of pixels converted and handed to the writer at a time: the film is never copied
#: whole (a copy of an 8192^2 film is 3.5 GB).
CHUNK_BYTES = 16 << 20
_INT32 = (-(2**31), 2**31 - 1)


def _header_value(v):
    """A metadata value as an EXR header attribute: str, int (int32 range) or float;
    other values, and integers beyond int32 (seeds up to 2^63 - 1), as text."""
    if isinstance(v, bool):
        return int(v)
    if isinstance(v, int):
        return v if _INT32[0] <= v <= _INT32[1] else str(v)
    if isinstance(v, (float, str)):
        return v
    return str(v)


#: the largest float32: radiance beyond it (finite in the kernels' float64, infinite once
#: stored in the float32 film) is written as this, so the brightest pixels stay brightest
F32_MAX = float(np.finfo(np.float32).max)


def _finite(a: np.ndarray) -> np.ndarray:
    """``a`` as contiguous, aligned float32 with NaN replaced by 0 and +-Inf by
    +-F32_MAX (a copy only when needed).  Aligned: an array received over Dask's comms
    can start at an odd address, which OpenImageIO's writer refuses ("write failed")."""
    a = np.asarray(a, np.float32)
    if np.isfinite(a).all():
        return np.require(a, np.float32, ("C_CONTIGUOUS", "ALIGNED"))
    return np.ascontiguousarray(np.nan_to_num(a, nan=0.0, posinf=F32_MAX, neginf=-F32_MAX))


def _oiio_threads(oiio) -> None:
    """OpenImageIO's (and OpenEXR's) compression threads: as many as ``OMP_NUM_THREADS``
    says this process may use (a Dask worker's, :func:`raytrace.distributed.worker_env`),
    else one per core.  Two single-threaded workers, each compressing its frames on every
    core, took 1.3x the time of one alone."""
    try:
        n = int(os.environ.get("OMP_NUM_THREADS", ""))
    except ValueError:
        n = 0
    n = n if n > 0 else (os.cpu_count() or 1)
    oiio.attribute("threads", n)
    oiio.attribute("exr_threads", n)


def write_image(
    path,
    pixels: np.ndarray,
    channel_names,
    metadata: dict | None = None,
    half: bool = False,
    compression: str = EXR_COMPRESSION,
    encode=None,
) -> list[str]:
    """Write (H, W, C) float pixels with the given channel names, atomically.  ``pixels``
    may also be a list of (H, W, C_i) arrays, the channels of each in turn: they are
    joined a block of rows at a time, never into one whole array.

    EXR keeps the values as float32 (or half, clamped to +-HALF_MAX) with
    ``compression``; ``metadata`` entries become header attributes.  Other formats (PNG)
    get 8-bit values.  NaN and Inf are written as 0.  The pixels are converted and
    written CHUNK_BYTES at a time, never copied whole; ``encode(block) -> block``, if given,
    maps each (rows, W, C_in) block of ``pixels`` to the (rows, W, C) values written (the PNG
    writer's display transform), C being the number of channel names.  Returns the names of
    the channels
    that ``half`` clamped (also recorded in the header as ``raytrace:half_clamped``).
    """
    oiio = _oiio()
    path = Path(path)
    parts = [np.asarray(x) for x in (pixels if isinstance(pixels, list | tuple) else [pixels])]
    h, w = parts[0].shape[:2]
    if any(x.shape[:2] != (h, w) for x in parts):
        raise ValueError(f"parts of sizes {[x.shape[:2] for x in parts]}, expected one")

    def rows(y0, y1):
        if len(parts) == 1:
            return parts[0][y0:y1]
        return np.concatenate([x[y0:y1] for x in parts], axis=2)

    c = len(channel_names)
    given = sum(x.shape[2] for x in parts)
    if encode is None and given != c:
        raise ValueError(f"{c} channel names for {given} channels")
    is_exr = path.suffix.lower() == ".exr"
    fmt = (oiio.HALF if half else oiio.FLOAT) if is_exr else oiio.UINT8
    names = list(channel_names)
    clamped = []
    if half and is_exr:
        peak = np.zeros(c)
        for y0, y1 in _chunks(h, w * c * 4):
            blk = _finite(rows(y0, y1))
            peak = np.maximum(peak, np.abs(blk).max(axis=(0, 1), initial=0.0))
        clamped = [names[k] for k in range(c) if peak[k] > HALF_MAX]
    spec = oiio.ImageSpec(w, h, c, fmt)
    spec.channelnames = tuple(names)
    if "A" in names:
        spec.alpha_channel = names.index("A")
    if "Z" in names:
        spec.z_channel = names.index("Z")
    if is_exr:
        spec.attribute("compression", _OIIO_COMPRESSION.get(compression, compression))
    for k, v in (metadata or {}).items():
        spec.attribute(k, _header_value(v))
    if clamped:
        spec.attribute("raytrace:half_clamped", ",".join(clamped))
    _oiio_threads(oiio)
    with atomic_target(path) as tmp:
        out = oiio.ImageOutput.create(str(tmp))
        if out is None or not out.open(str(tmp), spec):
            raise UserError(f"{path}: cannot write image: {oiio.geterror()}")
        ok = True
        try:
            for y0, y1 in _chunks(h, w * c * 4):
                blk = _finite(rows(y0, y1) if encode is None else encode(rows(y0, y1)))
                if clamped:
                    blk = np.clip(blk, -HALF_MAX, HALF_MAX)
                ok = out.write_scanlines(y0, y1, 0, blk) and ok
        finally:
            ok = out.close() and ok
        if not ok:
            raise UserError(f"{path}: cannot write image: {oiio.geterror() or 'write failed'}")
        _check_written(tmp, path)
    return clamped


#: the last 12 bytes of every complete PNG file: its IEND chunk (length 0, type, CRC)
_PNG_END = b"\x00\x00\x00\x00IEND\xaeB`\x82"


def _check_written(tmp: Path, path: Path) -> None:
    """UserError naming ``path`` where the image written to ``tmp`` did not reach the
    disk whole: its data are flushed to the device (``fsync``, which reports a write that
    failed late), and a PNG must end with its IEND chunk.  OpenImageIO's PNG writer
    reports success when the disk is full (sweep 17: the old PNG was replaced by an
    empty file, or a cut one, with exit 0)."""
    try:
        fd = os.open(tmp, os.O_RDONLY)
        try:
            os.fsync(fd)
            size = os.fstat(fd).st_size
            tail = os.pread(fd, len(_PNG_END), max(0, size - len(_PNG_END)))
        finally:
            os.close(fd)
    except OSError as e:
        raise UserError(f"{path}: cannot write image: {e.strerror or e}") from None
    if size == 0 or (path.suffix.lower() == ".png" and tail != _PNG_END):
        raise UserError(f"{path}: cannot write image: the file was cut short at {size} bytes "
                        "(is the disk full?); the old file is left as it was")  # fmt: skip


def _chunks(h: int, row_bytes: int):
    """(y0, y1) row ranges of about CHUNK_BYTES each."""
    rows = max(1, CHUNK_BYTES // max(1, row_bytes))
    for y0 in range(0, h, rows):
        yield y0, min(h, y0 + rows)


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
        if inp.format_name() == "openexr":
            _check_exr_layout(path, inp, spec)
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


def _check_exr_layout(path, inp, spec) -> None:
    """UserError for an EXR that reading its first part's pixels would take wrongly
    (sweep 13: ``compare`` passed all three): several parts (only the first was read),
    a data window other than the display window (an offset image compared as if it
    started at the corner), integer R, G, B channels (UINT read as radiance of 1e-8)."""
    oiio = _oiio()
    if inp.seek_subimage(1, 0):
        n = 2
        while inp.seek_subimage(n, 0):
            n += 1
        inp.seek_subimage(0, 0)
        raise UserError(f"{path}: a multi-part EXR ({n} parts); expected one part")
    window = (spec.x, spec.y, spec.width, spec.height)
    display = (spec.full_x, spec.full_y, spec.full_width, spec.full_height)
    if window != display:
        raise UserError(
            f"{path}: its data window (x {spec.x}, y {spec.y}, {spec.width}x{spec.height}) is "
            f"not its display window (x {spec.full_x}, y {spec.full_y}, "
            f"{spec.full_width}x{spec.full_height}); expected an image whose data fill it"
        )
    formats = list(spec.channelformats) or [spec.format] * spec.nchannels
    names = list(spec.channelnames)
    colour = [f for n, f in zip(names, formats) if n[-1:] in "RGB" and n[-2:-1] in ("", ".")]
    kinds = {str(f) for f in colour}  # (an integer "id" channel beside them is no radiance)
    if not kinds <= {str(oiio.TypeDesc(oiio.HALF)), str(oiio.TypeDesc(oiio.FLOAT))}:
        raise UserError(
            f"{path}: R, G, B channels of type {', '.join(sorted(kinds))}; expected half or "
            "float (radiance), not integers"
        )


def image_info(path, attributes: bool = False) -> tuple | None:
    """(OpenImageIO's format name, e.g. "openexr" or "png"; width; height) from an image
    file's header (nothing else is read), with ``attributes`` also its header attributes
    ({name: value}), or None where the file is no image OpenImageIO can open."""
    oiio = _oiio()
    inp = oiio.ImageInput.open(str(path))
    if inp is None:
        oiio.geterror()  # (clear it)
        return None
    try:
        spec = inp.spec()
        info = (str(inp.format_name()), int(spec.width), int(spec.height))
        return (*info, {a.name: a.value for a in spec.extra_attribs}) if attributes else info
    finally:
        inp.close()


def last_row_reads(path) -> bool:
    """Whether the last scan line of an image file decodes: a file cut short (a copy or a
    transfer interrupted; ours are written whole) keeps its header, and loses its last
    rows first.  One row is decoded, not the image."""
    oiio = _oiio()
    inp = oiio.ImageInput.open(str(path))
    if inp is None:
        oiio.geterror()
        return False
    try:
        spec = inp.spec()
        y = spec.y + spec.height - 1
        row = inp.read_scanline(y, spec.z, oiio.FLOAT)
        ok = row is not None and not inp.has_error
        inp.geterror()  # (both cleared: OpenImageIO prints a pending error at exit)
        oiio.geterror()
        return ok
    finally:
        inp.close()


def read_rgb(path) -> np.ndarray:
    """The R, G, B channels of an image as (H, W, 3) float32: those named R, G, B, or the
    one layer's LAYER.R, LAYER.G, LAYER.B; UserError naming the channels otherwise (the
    first three had been taken, and an EXR of X, Y, Z was compared as RGB)."""
    px, names, _ = read_image(path)
    if all(c in names for c in "RGB"):
        return px[..., [names.index(c) for c in "RGB"]]
    layers = {n[:-2] for n in names if n[-2:] in (".R", ".G", ".B")}
    layers = [lay for lay in sorted(layers) if all(f"{lay}.{c}" in names for c in "RGB")]
    if len(layers) == 1:
        return px[..., [names.index(f"{layers[0]}.{c}") for c in "RGB"]]
    shown = ", ".join(names[:12]) + (", ..." if len(names) > 12 else "")
    what = f"several layers with R, G, B ({', '.join(layers)})" if layers else f"has {shown}"
    raise UserError(f"{path}: expected channels R, G, B (or one layer's LAYER.R/G/B); {what}")


def to_display(rgb: np.ndarray, exposure: float = 0.0) -> np.ndarray:
    """(H, W, 3) linear radiance -> (H, W, 3) float display values in [0, 1]:
    scale by 2^exposure, clamp, sRGB-encode (:func:`raytrace.colour.linear_to_srgb`)."""
    return linear_to_srgb(np.clip(_finite(rgb) * (2.0**exposure), 0.0, 1.0))


def write_png(path, rgb: np.ndarray, exposure: float = 0.0, alpha: np.ndarray | None = None):
    """Write an 8-bit sRGB PNG of an (H, W, 3) linear image (and optional (H, W) alpha),
    atomically, converting it a block of rows at a time."""
    rgb = np.asarray(rgb)
    if alpha is None:
        write_image(path, rgb, ["R", "G", "B"], encode=lambda b: to_display(b, exposure))
        return
    both = np.concatenate([rgb, np.asarray(alpha, rgb.dtype)[..., None]], axis=2)

    def encode(b):
        return np.concatenate([to_display(b[..., :3], exposure), np.clip(b[..., 3:], 0, 1)], 2)

    write_image(path, both, ["R", "G", "B", "A"], encode=encode)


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
    meta = {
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
    ad = getattr(s.render, "adaptive", None)
    if ad is not None:
        # not spp samples of one estimator: no spp for the Z-test to scale by
        del meta["raytrace:spp"]
        meta["raytrace:adaptive"] = f"threshold {ad.threshold:g}, max_level {ad.max_level}"
        meta["raytrace:camera_rays"] = int(result.counts["camera"])
    return meta


#: AOVs an engine may add to ``RenderResult.aovs`` that ``write_render(aovs=...)`` writes
#: as extra EXR channels: ``zbuffer``, the raster engine's depth buffer (the projected
#: depth the notes' increments compute, larger nearer: ``1 / h`` in perspective, ``z_v``
#: in parallel projections; 0 where nothing was drawn, alpha 0 there).
EXTRA_AOVS = ("zbuffer",)


def preview_paths(out, channels=(), aovs=()) -> dict[str, Path]:
    """The PNG previews that go beside ``out`` for extra colour models and AOVs:
    channel name -> ``OUT_STEM.NAME.png`` (``render.hsv.H.png``, ``render.zbuffer.png``)."""
    from .colour import COLOUR_CHANNELS

    out = Path(out)
    names = [f"{m}.{c}" for m in dict.fromkeys(channels) for c in COLOUR_CHANNELS[m]]
    names += list(dict.fromkeys(aovs))
    return {n: out.with_name(f"{out.stem}.{n}.png") for n in names}


def depth_preview(depth: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    """(H, W) depth (larger nearer) as an (H, W, 3) grey picture: the drawn pixels' range
    mapped onto [0.1, 1] (nearest white), nothing drawn black."""
    d = np.nan_to_num(np.asarray(depth, np.float64), nan=0.0, posinf=0.0, neginf=0.0)
    drawn = np.asarray(alpha) > 0
    lo, hi = (float(d[drawn].min()), float(d[drawn].max())) if drawn.any() else (0.0, 1.0)
    e = np.where(drawn, 0.1 + 0.9 * (d - lo) / max(hi - lo, 1e-300), 0.0).astype(np.float32)
    return np.broadcast_to(e[..., None], e.shape + (3,))  # a view, not three copies


#: rows of an image converted to a colour model at a time (:func:`_convert_rows`)
CONVERT_ROWS = 256


def _convert_rows(rgb: np.ndarray, model: str, out: np.ndarray) -> tuple:
    """Convert the (H, W, 3) linear image ``rgb`` (H >= 1, as every film) to the colour
    ``model`` into ``out`` (a float32 (H, W, 3) array or view), :data:`CONVERT_ROWS` rows
    at a time in float64 (:func:`raytrace.colour.extra_channels`); returns the channel
    names."""
    from .colour import extra_channels

    for r0 in range(0, rgb.shape[0], CONVERT_ROWS):
        names, px = extra_channels(np.asarray(rgb[r0 : r0 + CONVERT_ROWS], np.float64), model)
        out[r0 : r0 + CONVERT_ROWS] = px
    return names


@one_commit()  # the EXR, the PNG and the previews: all new or all old
def write_render(
    result: RenderResult,
    out,
    png=None,
    exposure: float = 0.0,
    half: bool = False,
    channels=(),
    compression: str = EXR_COMPRESSION,
    aovs=(),
    previews: bool = False,
) -> list[str]:
    """Write ``result`` to ``out`` (.exr: all channels; .png: display image) and optionally
    a PNG beside it.  ``channels``: extra colour models ("yiq", "hsv", "cmy") for the EXR;
    ``aovs``: extra AOVs of the result (:data:`EXTRA_AOVS`) for the EXR; ``previews``: a
    PNG of each of those channels at :func:`preview_paths` (colour-model channels by
    :func:`raytrace.colour.channel_preview`, a block of rows at a time, the z-buffer by
    :func:`depth_preview`;
    sRGB-encoded as the image PNG is).  Returns the channels ``half`` clamped to the
    half-float range (see :func:`write_image`)."""
    from .colour import COLOUR_CHANNELS, channel_preview

    out = Path(out)
    for a in aovs:
        if a not in EXTRA_AOVS or a not in result.aovs:
            raise UserError(f"--aov {a}: this render has no {a} (the raster engine's z-buffer)")
    models = list(dict.fromkeys(channels))
    extras = list(dict.fromkeys(aovs))
    exr = out.suffix.lower() == ".exr"
    pixels, names, views = [result.film], list(CHANNEL_NAMES), {}
    if exr:
        # the film, each colour model (float32, converted a block of rows at a time) and
        # each extra AOV, joined a block of rows at a time as they are written: the whole
        # image in float64 and a concatenation of every channel had taken 330 - 400
        # bytes a pixel with one model, against the film's 52 (sweep 11)
        for m in models:
            views[m] = np.empty(result.image.shape, np.float32)
            names.extend(_convert_rows(result.image, m, views[m]))
            pixels.append(views[m])
        for a in extras:
            names.append(a)
            pixels.append(np.asarray(result.aovs[a], np.float32)[..., None])
        clamped = write_image(
            out, pixels, names, metadata(result), half=half, compression=compression
        )
    else:
        write_png(out, result.image, exposure)
        clamped = []
    if png:
        write_png(png, result.image, exposure)
    if previews:
        where = preview_paths(out, models, aovs)
        for m in models:
            if m not in views:  # (a PNG -o: not converted above)
                views[m] = np.empty(result.image.shape, np.float32)
                _convert_rows(result.image, m, views[m])
            for k, letter in enumerate(COLOUR_CHANNELS[m]):  # each a block of rows at a time

                def encode(b, m=m, k=k):
                    return to_display(channel_preview(m, k, b))

                write_image(where[f"{m}.{letter}"], views[m], ["R", "G", "B"], encode=encode)
        for a in dict.fromkeys(aovs):
            write_png(where[a], depth_preview(result.aovs[a], result.aovs["alpha"]))
    return clamped
