"""Colour models: RGB, CMY, YIQ and HSV, and the colour syntax of scene files.

Everything here works on linear RGB: the renderer's radiance values, with
``[1, 1, 1]`` as unit white. The RGB model is the unit cube; a colour is the
resultant ``C = R·R̂ + G·Ĝ + B·B̂`` of the cube's unit vectors, black at the
origin and white at the opposite corner. Radiance is high dynamic range, so
components above 1 are normal (lights, bright highlights).

The conversions are vectorised: they take any array-like whose last axis has
length 3 (a single colour ``(3,)``, a list of colours ``(N, 3)``, an image
``(H, W, 3)``) and return float64 arrays of the same shape.

CMY (subtractive; cyan, magenta and yellow are the complements of red, green
and blue)::

    [C M Y]ᵀ = [1 1 1]ᵀ − [R G B]ᵀ        [R G B]ᵀ = [1 1 1]ᵀ − [C M Y]ᵀ

The relation is applied as written to HDR values too, so a component above 1
gives a negative C, M or Y; the round trip is exact in either case.

YIQ (NTSC television: Y is luma, I and Q carry chroma)::

    ⎡Y⎤   ⎡0.299   0.587   0.114⎤ ⎡R⎤
    ⎢I⎥ = ⎢0.596  −0.274  −0.322⎥ ⎢G⎥
    ⎣Q⎦   ⎣0.211  −0.523   0.312⎦ ⎣B⎦

Coefficient source: the FCC 1953 NTSC colour television standard (United
States, 47 CFR § 73.682), in the customary three-decimal form also given by
Foley, van Dam, Feiner & Hughes and by Hearn & Baker, *Computer Graphics*, and
written down for this project in docs/course-notes.md. Each row of I and Q sums to 0 and the
Y row to 1, so grey ``[g, g, g]`` has Y = g and I = Q = 0 (to rounding), and
white has Y = 1. The decoding matrix is the exact numerical inverse of the
encoding one (``numpy.linalg.inv``, computed once at import), so that
RGB → YIQ → RGB returns its input to within about 1e-12 rather than to the
three decimals of the published inverse. The transform is linear and is used
on HDR values unchanged. :func:`luminance` is the Y row, applied here to linear
values (the NTSC weights were defined for gamma-encoded signals, so this is
the customary luma-style weighting, not CIE luminance of any particular RGB
primaries).

HSV (Smith 1978, "Color gamut transform pairs", SIGGRAPH '78; the hexcone)::

    V = max(R, G, B)       C = V − min(R, G, B)       S = C / V  (0 if V = 0)
    H = 60° × ((G − B)/C mod 6)   if V = R
        60° × ((B − R)/C + 2)     if V = G
        60° × ((R − G)/C + 4)     if V = B        (H = 0 if C = 0)

H is in degrees in [0, 360): red 0, yellow 60, green 120, cyan 180, blue 240,
magenta 300. Greys (including black) have H = 0 and S = 0. The inverse is
Smith's six-sector table, computed here in the equivalent closed form
``f(n) = V − V·S·max(0, min(k, 4 − k, 1))`` with ``k = (n + H/60) mod 6`` for
``n = 5, 3, 1`` giving R, G, B. Out-of-range values, as chosen for HDR
radiance:

* V is not limited to 1: ``rgb_to_hsv([2, 0, 0])`` is ``(0, 1, 2)`` and
  ``hsv_to_rgb`` scales accordingly. S stays in [0, 1] for any colour with
  non-negative components, whatever its brightness.
* ``hsv_to_rgb`` wraps H modulo 360 (so −120 is 240 and 360 is 0) and applies
  the formulas to any S and V as given; only S in [0, 1] and V ≥ 0 give
  non-negative RGB (:func:`parse_colour` enforces exactly that).
* ``rgb_to_hsv`` of a colour with a negative component (never produced by the
  renderer, but possible from out-of-gamut YIQ) uses the same formulas; S then
  exceeds 1 and the round trip still holds while V > 0. If V ≤ 0 no hue or
  saturation is defined and the result is ``(0, 0, V)``.

Scene files (:func:`parse_colour`) accept ``[r, g, b]``, a single number for a
grey, ``{hsv = [h, s, v]}``, ``{cmy = [c, m, y]}``, ``{yiq = [y, i, q]}``, hex
``"#rrggbb"`` / ``"#rgb"`` and the 148 named colours of CSS Color Module
Level 4. Hex and names are sRGB-encoded, as on the web, and are decoded to
linear RGB with the exact sRGB EOTF (IEC 61966-2-1)::

    c ≤ 0.04045:  c / 12.92        otherwise:  ((c + 0.055) / 1.055) ** 2.4

so ``"#808080"`` is linear 0.2158, not 0.5. All other forms are linear values
as written. The CSS name table comes from the ``webcolors`` package (its CSS3
list, 147 names) plus ``rebeccapurple`` (#663399), the one name CSS Color 4
added.
"""

from __future__ import annotations

import difflib
import json
import math
import numbers
from typing import Any

import numpy as np
import webcolors

__all__ = [
    "COLOUR_CHANNELS",
    "CSS_COLOURS",
    "ColourError",
    "YIQ_FROM_RGB",
    "RGB_FROM_YIQ",
    "cmy_to_rgb",
    "extra_channels",
    "hsv_to_rgb",
    "linear_to_srgb",
    "luminance",
    "parse_colour",
    "rgb_to_cmy",
    "rgb_to_hsv",
    "rgb_to_yiq",
    "srgb_to_linear",
    "yiq_to_rgb",
]


class ColourError(ValueError):
    """An invalid colour in a scene file; the message starts with its location."""


# --------------------------------------------------------------------------
# Array helpers


def _as_colours(values: Any) -> np.ndarray:
    """``values`` as a float64 array whose last axis has length 3."""
    array = np.asarray(values, dtype=np.float64)
    if array.ndim == 0 or array.shape[-1] != 3:
        raise ValueError(
            f"expected an array of colours with last axis of length 3, got shape {array.shape}"
        )
    return array


# --------------------------------------------------------------------------
# CMY


def rgb_to_cmy(rgb: Any) -> np.ndarray:
    """``[C M Y] = 1 − [R G B]`` over the last axis."""
    return 1.0 - _as_colours(rgb)


def cmy_to_rgb(cmy: Any) -> np.ndarray:
    """``[R G B] = 1 − [C M Y]`` over the last axis."""
    return 1.0 - _as_colours(cmy)


# --------------------------------------------------------------------------
# YIQ

#: RGB → YIQ, NTSC (FCC 1953, 47 CFR § 73.682) coefficients; rows Y, I, Q.
YIQ_FROM_RGB = np.array(
    [
        [0.299, 0.587, 0.114],
        [0.596, -0.274, -0.322],
        [0.211, -0.523, 0.312],
    ],
    dtype=np.float64,
)
YIQ_FROM_RGB.setflags(write=False)

#: YIQ → RGB, the exact numerical inverse of :data:`YIQ_FROM_RGB`.
RGB_FROM_YIQ = np.linalg.inv(YIQ_FROM_RGB)
RGB_FROM_YIQ.setflags(write=False)


def _linear_map(matrix: np.ndarray, colours: Any) -> np.ndarray:
    """``matrix @ c`` for each colour ``c`` along the last axis.

    Written out element-wise in a fixed order, (m1·c1 + m2·c2) + m0·c0, rather
    than with ``@``: the result then does not depend on the BLAS kernel or the
    array's shape (an image gives bit for bit the per-pixel values), and for
    the Y row white sums to exactly 1.
    """
    c = _as_colours(colours)
    c0, c1, c2 = c[..., 0], c[..., 1], c[..., 2]
    rows = [(row[1] * c1 + row[2] * c2) + row[0] * c0 for row in matrix]
    return np.stack(rows, axis=-1)


def rgb_to_yiq(rgb: Any) -> np.ndarray:
    """Linear RGB to NTSC YIQ over the last axis."""
    return _linear_map(YIQ_FROM_RGB, rgb)


def yiq_to_rgb(yiq: Any) -> np.ndarray:
    """NTSC YIQ to linear RGB over the last axis (inverse of :func:`rgb_to_yiq`)."""
    return _linear_map(RGB_FROM_YIQ, yiq)


def luminance(rgb: Any) -> np.ndarray:
    """The Y of YIQ: ``0.299 R + 0.587 G + 0.114 B``; shape ``rgb.shape[:-1]``.

    Equal bit for bit to ``rgb_to_yiq(rgb)[..., 0]``; white gives exactly 1.
    A single colour gives a 0-d float64 array (use ``float()`` on it).
    """
    return _linear_map(YIQ_FROM_RGB[:1], rgb)[..., 0]


# --------------------------------------------------------------------------
# HSV (Smith's hexcone)


def rgb_to_hsv(rgb: Any) -> np.ndarray:
    """RGB to HSV over the last axis: H in degrees [0, 360), S, V as in the module notes."""
    rgb = _as_colours(rgb)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    v = np.max(rgb, axis=-1)
    chroma = v - np.min(rgb, axis=-1)

    has_hue = (chroma > 0.0) & (v > 0.0)
    safe_c = np.where(has_hue, chroma, 1.0)
    # Sector by the largest component, red taking ties with green and blue and
    # green taking ties with blue (any choice gives the same hue at a tie).
    hue_r = np.mod((g - b) / safe_c, 6.0)
    hue_g = (b - r) / safe_c + 2.0
    hue_b = (r - g) / safe_c + 4.0
    sector = np.where(r == v, hue_r, np.where(g == v, hue_g, hue_b))
    h = np.where(has_hue, 60.0 * sector, 0.0)
    # mod of a tiny negative number rounds to 6 exactly; keep H in [0, 360).
    h = np.where(h >= 360.0, h - 360.0, h)

    s = np.where(has_hue, chroma / np.where(has_hue, v, 1.0), 0.0)
    return np.stack([h, s, v], axis=-1)


def hsv_to_rgb(hsv: Any) -> np.ndarray:
    """HSV to RGB over the last axis; H in degrees, wrapped modulo 360."""
    hsv = _as_colours(hsv)
    h, s, v = hsv[..., 0], hsv[..., 1], hsv[..., 2]
    h6 = np.mod(h, 360.0) / 60.0
    n = np.array([5.0, 3.0, 1.0])
    k = np.mod(n + h6[..., np.newaxis], 6.0)
    ramp = np.clip(np.minimum(k, 4.0 - k), 0.0, 1.0)
    return v[..., np.newaxis] * (1.0 - s[..., np.newaxis] * ramp)


# --------------------------------------------------------------------------
# sRGB transfer function (for hex and CSS colours)


def srgb_to_linear(encoded: Any) -> np.ndarray:
    """The exact sRGB EOTF (IEC 61966-2-1), element-wise, for values in [0, 1]."""
    c = np.asarray(encoded, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((np.maximum(c, 0.04045) + 0.055) / 1.055) ** 2.4)


def linear_to_srgb(linear: Any) -> np.ndarray:
    """The inverse of :func:`srgb_to_linear` (sRGB encoding), element-wise."""
    c = np.asarray(linear, dtype=np.float64)
    return np.where(
        c <= 0.0031308,
        c * 12.92,
        1.055 * np.maximum(c, 0.0031308) ** (1.0 / 2.4) - 0.055,
    )


# --------------------------------------------------------------------------
# CSS Color Module Level 4 named colours (sRGB hex strings)


def _css_table() -> dict[str, str]:
    table = {
        name: webcolors.name_to_hex(name, spec=webcolors.CSS3)
        for name in webcolors.names(webcolors.CSS3)
    }
    # CSS Color 4 adds one name to the CSS3 list that webcolors implements.
    table.setdefault("rebeccapurple", "#663399")
    return dict(sorted(table.items()))


#: The 148 CSS named colours, lower-case name → ``"#rrggbb"`` (sRGB-encoded).
CSS_COLOURS: dict[str, str] = _css_table()


# --------------------------------------------------------------------------
# Scene-file colours

_ANY_COLOUR = (
    'a colour ([r, g, b], a number, {hsv|cmy|yiq = [...]}, "#rrggbb" or a CSS colour name)'
)
_MODELS = ("hsv", "cmy", "yiq")
_HEX_DIGITS = frozenset("0123456789abcdefABCDEF")


def _show(value: Any) -> str:
    """``value`` written roughly as it would appear in a TOML scene file."""
    if isinstance(value, bool) or isinstance(value, np.bool_):
        return "true" if value else "false"
    if isinstance(value, str):
        text = json.dumps(value, ensure_ascii=False)
    elif isinstance(value, numbers.Real):
        text = repr(float(value)) if not isinstance(value, numbers.Integral) else str(int(value))
    elif isinstance(value, dict):
        text = "{" + ", ".join(f"{k} = {_show(v)}" for k, v in value.items()) + "}"
    elif isinstance(value, (list, tuple)):
        text = "[" + ", ".join(_show(v) for v in value) + "]"
    elif isinstance(value, np.ndarray):
        text = _show(value.tolist())
    elif value is None:
        text = "None"
    else:
        text = f"{type(value).__name__} {value!r}"
    return text if len(text) <= 120 else text[:117] + "..."


def _is_number(value: Any) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


def _fail(where: str, expected: str, value: Any, detail: str = "") -> ColourError:
    message = f"{where}: expected {expected}, got {_show(value)}"
    if detail:
        message += f" ({detail})"
    return ColourError(message)


def _three_numbers(value: Any, where: str, form: str) -> tuple[float, float, float]:
    """``value`` as three finite floats, or a ColourError naming ``form``."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if not isinstance(value, (list, tuple)):
        raise _fail(where, f"{form} (a list of 3 numbers)", value)
    if len(value) != 3:
        raise _fail(where, f"{form} with exactly 3 numbers", value, f"{len(value)} items")
    bad = [item for item in value if not _is_number(item)]
    if bad:
        raise _fail(where, f"{form} with 3 numbers", value, f"{_show(bad[0])} is not a number")
    floats = tuple(float(item) for item in value)
    if not all(math.isfinite(item) for item in floats):
        raise _fail(where, f"{form} with finite numbers", value)
    return floats  # type: ignore[return-value]


def _parse_hex(text: str, where: str) -> tuple[float, float, float]:
    digits = text[1:]
    if len(digits) not in (3, 6) or not set(digits) <= _HEX_DIGITS:
        raise _fail(where, 'a hex colour "#rrggbb" or "#rgb" (digits 0-9, a-f)', text)
    if len(digits) == 3:
        digits = "".join(d * 2 for d in digits)
    encoded = [int(digits[i : i + 2], 16) / 255.0 for i in (0, 2, 4)]
    r, g, b = srgb_to_linear(encoded).tolist()
    return (r, g, b)


def _parse_name(text: str, where: str) -> tuple[float, float, float]:
    key = text.lower()
    hex_code = CSS_COLOURS.get(key)
    if hex_code is None:
        close = difflib.get_close_matches(key, CSS_COLOURS, n=3, cutoff=0.6)
        if close:
            detail = (
                "unknown CSS colour name; did you mean " + ", ".join(f'"{c}"' for c in close) + "?"
            )
        else:
            detail = "unknown CSS colour name"
        raise _fail(where, _ANY_COLOUR, text, detail)
    return _parse_hex(hex_code, where)


def _parse_model(value: dict, where: str) -> tuple[float, float, float]:
    if len(value) != 1:
        raise _fail(
            where,
            "an inline table with exactly one key, hsv, cmy or yiq (e.g. {hsv = [h, s, v]})",
            value,
            f"{len(value)} keys",
        )
    ((key, components),) = value.items()
    model = key.lower() if isinstance(key, str) else key
    if model not in _MODELS:
        raise _fail(
            where,
            "{hsv = [h, s, v]}, {cmy = [c, m, y]} or {yiq = [y, i, q]}",
            value,
            f"unknown colour model {_show(key)}",
        )
    sub = f"{where}.{key}"

    if model == "hsv":
        h, s, v = _three_numbers(components, sub, "[h, s, v]")
        if not 0.0 <= s <= 1.0 or v < 0.0:
            raise _fail(sub, "[h, s, v] with h in degrees, 0 ≤ s ≤ 1 and v ≥ 0", components)
        rgb = hsv_to_rgb((h, s, v))
    elif model == "cmy":
        c, m, y = _three_numbers(components, sub, "[c, m, y]")
        if not all(0.0 <= x <= 1.0 for x in (c, m, y)):
            raise _fail(sub, "[c, m, y] with components in [0, 1]", components)
        rgb = cmy_to_rgb((c, m, y))
    else:
        yiq = _three_numbers(components, sub, "[y, i, q]")
        rgb = yiq_to_rgb(yiq)
        # Rounding in the inverse matrix may leave grey a hair below zero.
        tolerance = 1e-9 * max(1.0, abs(yiq[0]))
        if np.any(rgb < -tolerance):
            decoded = ", ".join(f"{x:.4g}" for x in rgb)
            raise _fail(
                sub,
                "[y, i, q] inside the RGB gamut (decoding to r, g, b ≥ 0)",
                components,
                f"decodes to [{decoded}]",
            )
        rgb = np.maximum(rgb, 0.0)
    r, g, b = (float(x) for x in rgb)
    return (r, g, b)


def parse_colour(value: Any, where: str) -> tuple[float, float, float]:
    """A scene-file colour as linear RGB ``(r, g, b)``.

    ``where`` names the value's place in the scene (``"materials.red.diffuse"``)
    and begins every error message. Accepted forms:

    * ``[r, g, b]``: three finite numbers ≥ 0, linear RGB (may exceed 1);
    * ``x``: a finite number ≥ 0, the grey ``[x, x, x]``;
    * ``{hsv = [h, s, v]}``: h in degrees (any finite value, wrapped modulo
      360), 0 ≤ s ≤ 1, v ≥ 0 (above 1 for emitters), linear;
    * ``{cmy = [c, m, y]}``: components in [0, 1], linear, ``rgb = 1 − cmy``;
    * ``{yiq = [y, i, q]}``: NTSC YIQ, linear; must decode to r, g, b ≥ 0;
    * ``"#rrggbb"`` or ``"#rgb"``: sRGB-encoded hex, decoded to linear;
    * a CSS Color 4 name such as ``"cornflowerblue"`` (case-insensitive),
      sRGB-encoded, decoded to linear.

    Raises :class:`ColourError` for anything else, including negative, NaN or
    infinite components; an unknown name gets the closest known names.
    """
    if isinstance(value, str):
        if value.startswith("#"):
            return _parse_hex(value, where)
        return _parse_name(value, where)
    if isinstance(value, dict):
        return _parse_model(value, where)
    if _is_number(value):
        x = float(value)
        if not math.isfinite(x) or x < 0.0:
            raise _fail(where, "a grey level that is a finite number ≥ 0", value)
        return (x, x, x)
    if isinstance(value, (list, tuple, np.ndarray)):
        r, g, b = _three_numbers(value, where, "[r, g, b]")
        if min(r, g, b) < 0.0:
            raise _fail(where, "[r, g, b] with components ≥ 0", value)
        return (r, g, b)
    raise _fail(where, _ANY_COLOUR, value)


# --------------------------------------------------------------------------
# Extra image channels

#: Channel letters of each extra colour model.
COLOUR_CHANNELS: dict[str, tuple[str, str, str]] = {
    "yiq": ("Y", "I", "Q"),
    "hsv": ("H", "S", "V"),
    "cmy": ("C", "M", "Y"),
}

_TO_MODEL = {"yiq": rgb_to_yiq, "hsv": rgb_to_hsv, "cmy": rgb_to_cmy}


def extra_channels(rgb: Any, model: str) -> tuple[tuple[str, str, str], np.ndarray]:
    """An RGB image converted to ``model`` for writing as extra EXR channels.

    Returns the channel names, prefixed with the model so that CMY's Y and
    YIQ's Y do not clash (``("yiq.Y", "yiq.I", "yiq.Q")``), and the converted
    image as float32 with the shape of ``rgb`` (``(H, W, 3)``). HSV hue is in
    degrees.
    """
    key = model.lower() if isinstance(model, str) else model
    if key not in _TO_MODEL:
        raise ValueError(
            f"unknown colour model {model!r}; expected one of {', '.join(COLOUR_CHANNELS)}"
        )
    names = tuple(f"{key}.{letter}" for letter in COLOUR_CHANNELS[key])
    converted = _TO_MODEL[key](rgb).astype(np.float32)
    return names, converted  # type: ignore[return-value]


def channel_previews(model: str, converted: Any) -> list[tuple[str, np.ndarray]]:
    """Pictures of the channels of one colour model for PNG previews: ``[(letter,
    (H, W, 3) linear RGB in [0, 1])]`` from the (H, W, 3) ``converted`` image of
    :func:`extra_channels`.

    Each channel is shown as what it means: hue ``H`` as the fully saturated colour of
    that hue (mid grey where the hue is undefined, ``S = 0``); ``S``, ``V`` and YIQ's
    ``Y`` as grey levels; YIQ's chroma axes as the colour they add to a mid grey
    (``yiq_to_rgb(0.5, I, 0)``: orange against blue for ``I``, magenta against green
    for ``Q``); CMY's inks as the tint each prints on white (cyan ``(1 - C, 1, 1)``, ...).
    Values are clipped to [0, 1].
    """
    key = model.lower()
    return [(letter, channel_preview(key, k, converted))
            for k, letter in enumerate(COLOUR_CHANNELS[key])]  # fmt: skip


def channel_preview(model: str, k: int, converted: Any) -> np.ndarray:
    """The picture of channel ``k`` of colour ``model`` (see :func:`channel_previews`),
    (..., 3) linear RGB in [0, 1], of ``converted`` (..., 3): the whole image, or a block
    of its rows (what the film writes a block at a time)."""
    key = model.lower()
    letter = COLOUR_CHANNELS[key][k]
    c = np.asarray(converted, np.float64)
    v = c[..., k]
    if key == "hsv" and letter == "H":
        ones = np.ones_like(v)
        hue = hsv_to_rgb(np.stack([v, ones, ones], axis=-1))
        pic = np.where((c[..., 1] > 0.0)[..., None], hue, 0.5)
    elif key == "yiq" and letter in "IQ":
        half, zero = np.full_like(v, 0.5), np.zeros_like(v)
        comp = [half, v, zero] if letter == "I" else [half, zero, v]
        pic = yiq_to_rgb(np.stack(comp, axis=-1))
    elif key == "cmy":
        pic = np.ones(v.shape + (3,))
        pic[..., k] = 1.0 - v
    else:  # S, V, Y: grey levels
        pic = np.repeat(v[..., None], 3, axis=-1)
    return np.clip(pic, 0.0, 1.0)
