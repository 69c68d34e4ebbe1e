"""One TOML table being validated: typed getters that raise SceneError naming the file
and the key, and an unknown-key check with "did you mean".  Every scene parser (the
loader, the curved objects, the animation paths) reads its tables through :class:`Table`.

Numbers are finite floats (TOML allows ``nan`` and ``inf``; integers of any size parse,
so one too large for a float is refused as well); coordinates are bounded by
:data:`raytrace.geometry.limits.COORD_LIMIT`.  Messages are one line: values quoted in
them are shortened and control characters escaped (:func:`fmt`, :func:`one_line`).
"""

from __future__ import annotations

import difflib
import math
import reprlib
from pathlib import Path

import numpy as np

from ..colour import ColourError, parse_colour
from ..errors import SceneError, one_line
from ..geometry.limits import COORD_LIMIT

#: Sentinel default: the key is required.
REQUIRED = object()

#: Largest colour component (reflectances, intensities, irradiance, background): products
#: of a few colours with the shading factors must stay within the float32 film (3.4e38).
COLOUR_LIMIT = 1e9

_repr = reprlib.Repr()
_repr.maxlevel, _repr.maxlist, _repr.maxdict, _repr.maxstring = 3, 6, 4, 40
_repr.maxother, _repr.maxlong = 40, 40


def _shown(v: float) -> str:
    """``v`` as a message quotes it: short (``:g``) where that is exact, else every digit
    (179.9999999 was quoted as 180, not the number the user wrote)."""
    short = f"{v:g}"
    return short if float(short) == v else repr(v)


def fmt(v) -> str:
    """A value as quoted in a message: strings in double quotes, all of it short."""
    if isinstance(v, str):
        return f'"{one_line(v, 60)}"'
    try:
        return one_line(_repr.repr(v), 80)
    except ValueError:  # an integer with more digits than Python converts to text
        return "<an integer of thousands of digits>"


def is_number(x) -> bool:
    """A TOML number (int or float, not bool) whose float value is finite."""
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        return False
    try:
        return math.isfinite(float(x))
    except OverflowError:  # an integer beyond float range
        return False


def is_coordinate(x, limit: float = COORD_LIMIT) -> bool:
    """A finite number with ``|x| <= limit``."""
    return is_number(x) and abs(float(x)) <= limit


def number_grid(v, shape: tuple, limit: float = COORD_LIMIT) -> bool:
    """True when ``v`` is nested lists of exactly ``shape`` (None: any length >= 1) whose
    leaves are numbers with ``|x| <= limit`` (walked without recursion)."""
    stack = [(v, 0)]
    while stack:
        x, d = stack.pop()
        if d == len(shape):
            if not is_coordinate(x, limit):
                return False
            continue
        if not isinstance(x, list) or not x or (shape[d] is not None and len(x) != shape[d]):
            return False
        stack.extend((y, d + 1) for y in x)
    return True


class Table:
    """One TOML table being validated: typed getters and an unknown-key check."""

    def __init__(self, file: str, data, path: str):
        self.file, self.path = file, path
        if not isinstance(data, dict):
            raise SceneError(file, one_line(path), f"expected a table, got {fmt(data)}")
        self.data = data
        self.used: set[str] = set()

    def key(self, k: str) -> str:
        return f"{self.path}.{k}" if self.path else k

    def error(self, k: str, message: str) -> SceneError:
        return SceneError(self.file, one_line(self.key(k)), one_line(message))

    def has(self, k: str) -> bool:
        return k in self.data

    def raw(self, k: str, default=REQUIRED):
        self.used.add(k)
        if k not in self.data:
            if default is REQUIRED:
                raise self.error(k, "missing required key")
            return default
        return self.data[k]

    def number(self, k, default=REQUIRED, lo=None, hi=None, lo_open=False):
        v = self.raw(k, default)
        if v is default and k not in self.data:
            return v
        if not is_number(v):
            raise self.error(k, f"expected a finite number, got {fmt(v)}")
        v = float(v)
        if lo is not None and (v < lo or (lo_open and v == lo)):
            raise self.error(k, f"expected a number {'>' if lo_open else '>='} {lo}, got {v}")
        if hi is not None and v > hi:
            raise self.error(k, f"expected a number <= {hi:g}, got {_shown(v)}")
        return v

    def coordinate(self, k, default=REQUIRED, lo=None, lo_open=False):
        """A length or position in world units: a finite number with
        ``|x| <= COORD_LIMIT`` (and ``>= lo``)."""
        v = self.number(k, default, lo=lo, lo_open=lo_open)
        if v is not default and abs(v) > COORD_LIMIT:
            raise self.error(
                k,
                f"expected |x| <= {COORD_LIMIT:g} (world coordinates are bounded so that "
                f"float32 ray arithmetic cannot overflow), got {v:g}",
            )
        return v

    def integer(self, k, default=REQUIRED, lo=None, hi=None):
        v = self.raw(k, default)
        if v is default and k not in self.data:
            return v
        if isinstance(v, bool) or not isinstance(v, int):
            raise self.error(k, f"expected an integer, got {fmt(v)}")
        if (lo is not None and v < lo) or (hi is not None and v > hi):
            raise self.error(k, f"expected an integer in [{lo}, {hi}], got {fmt(v)}")
        return v

    def boolean(self, k, default=REQUIRED):
        v = self.raw(k, default)
        if not isinstance(v, bool):
            raise self.error(k, f"expected true or false, got {fmt(v)}")
        return v

    def string(self, k, default=REQUIRED, choices=None):
        v = self.raw(k, default)
        if v is default and k not in self.data:
            return v
        if not isinstance(v, str):
            raise self.error(k, f"expected a string, got {fmt(v)}")
        if choices is not None and v not in choices:
            raise self.error(
                k, f"expected one of {', '.join(fmt(c) for c in choices)}, got {fmt(v)}"
            )
        return v

    def vec3(self, k, default=REQUIRED, limit=COORD_LIMIT):
        """Three finite numbers, each ``|x| <= limit`` (positions, directions, scales)."""
        v = self.raw(k, default)
        if v is default and k not in self.data:
            return v
        if not isinstance(v, list) or len(v) != 3 or not all(is_number(x) for x in v):
            raise self.error(k, f"expected [x, y, z] (3 finite numbers), got {fmt(v)}")
        if not all(abs(float(x)) <= limit for x in v):
            raise self.error(
                k,
                f"expected [x, y, z] with every |x| <= {limit:g} (world coordinates are "
                f"bounded so that float32 ray arithmetic cannot overflow), got {fmt(v)}",
            )
        return tuple(float(x) for x in v)

    def colour(self, k, default=REQUIRED):
        v = self.raw(k, default)
        if v is default and k not in self.data:
            return v
        return self.colour_value(k, v)

    def colour_value(self, k, v):
        """The colour value ``v`` (found under key ``k``) as linear RGB."""
        big = _oversized_integer(v)
        if big is not None:
            raise self.error(k, f"expected a colour of finite numbers, got the integer {fmt(big)}")
        try:
            with np.errstate(all="ignore"):  # an overflow shows as inf, refused below
                rgb = tuple(float(c) for c in parse_colour(v, ""))
        except ColourError as e:
            msg = str(e)
            raise self.error(k, msg[2:] if msg.startswith(": ") else msg) from None
        if not all(0.0 <= c <= COLOUR_LIMIT for c in rgb):  # NaN fails too
            raise self.error(
                k,
                f"expected colour components in [0, {COLOUR_LIMIT:g}] (so that shaded radiance "
                f"stays within the float32 image), got {fmt(v)}",
            )
        return rgb

    def finish(self):
        unknown = [k for k in self.data if k not in self.used]
        if unknown:
            k = unknown[0]
            allowed = sorted(self.used)
            # (a dict made in Python may have keys that are not text: no suggestion then)
            hint = difflib.get_close_matches(k, allowed, n=1) if isinstance(k, str) else []
            extra = f' (did you mean "{hint[0]}"?)' if hint else ""
            raise self.error(k, f"unknown key{extra}; expected one of: {', '.join(allowed)}")


def _oversized_integer(v):
    """An integer inside ``v`` (a colour value: number, list or table) too large for a
    float, or None."""
    stack = [v]
    while stack:
        x = stack.pop()
        if isinstance(x, int) and not isinstance(x, bool) and not is_number(x):
            return x
        if isinstance(x, list):
            stack.extend(x[:16])
        elif isinstance(x, dict):
            stack.extend(list(x.values())[:16])
    return None


def resolve_file(t: Table, k: str, base, name: str, what: str):
    """The file ``name`` (relative to the scene's folder ``base``) as an absolute Path;
    SceneError on ``k`` unless it is an existing regular file."""
    if not name or "\0" in name:
        raise t.error(k, f"expected a file name, got {fmt(name)}")
    try:
        p = (Path(base) / name).resolve()
        if p.is_dir():
            raise t.error(k, f'{what} "{name}" is a directory, expected a file ({p})')
        if not p.is_file():
            why = "is not a regular file" if p.exists() else "not found"
            raise t.error(k, f'{what} "{name}" {why} (looked for {p})')
    except (OSError, RuntimeError, ValueError) as e:  # too long, a symlink loop, ...
        reason = getattr(e, "strerror", None) or str(e)
        raise t.error(k, f'{what} "{name}": cannot look it up: {reason}') from None
    return p


def read_scene_bytes(path: Path, expected: str, missing: str = "file not found") -> bytes:
    """The bytes of the scene file ``path``, or a SceneError naming it: ``missing`` when it
    does not exist, "is a directory, expected ``expected``", or the reason it cannot be
    read.  Every scene reader (TOML, NFF, Mitsuba XML and its includes) reads through this."""
    file = str(path)
    try:
        return Path(path).read_bytes()
    except FileNotFoundError:
        raise SceneError(file, "", missing) from None
    except IsADirectoryError:
        raise SceneError(file, "", f"is a directory, expected {expected}") from None
    except OSError as e:
        raise SceneError(file, "", f"cannot read: {e.strerror or e}") from None
