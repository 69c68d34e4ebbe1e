"""One TOML table being validated: typed getters that raise SceneError naming the file
and the key, and an unknown-key check with "did you mean".  Every scene parser (the
loader, the curved objects, the animation paths) reads its tables through :class:`Table`.
"""

from __future__ import annotations

import difflib
import math

from ..colour import ColourError, parse_colour
from ..errors import SceneError

#: Sentinel default: the key is required.
REQUIRED = object()


def fmt(v) -> str:
    return f'"{v}"' if isinstance(v, str) else repr(v)


class Table:
    """One TOML table being validated: typed getters and an unknown-key check."""

    def __init__(self, file: str, data, path: str):
        self.file, self.path = file, path
        if not isinstance(data, dict):
            raise SceneError(file, path, f"expected a table, got {fmt(data)}")
        self.data = data
        self.used: set[str] = set()

    def key(self, k: str) -> str:
        return f"{self.path}.{k}" if self.path else k

    def error(self, k: str, message: str) -> SceneError:
        return SceneError(self.file, self.key(k), message)

    def has(self, k: str) -> bool:
        return k in self.data

    def raw(self, k: str, default=REQUIRED):
        self.used.add(k)
        if k not in self.data:
            if default is REQUIRED:
                raise SceneError(self.file, self.key(k), "missing required key")
            return default
        return self.data[k]

    def number(self, k, default=REQUIRED, lo=None, hi=None, lo_open=False):
        v = self.raw(k, default)
        if v is default and k not in self.data:
            return v
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise self.error(k, f"expected a finite number, got {fmt(v)}")
        if lo is not None and (v < lo or (lo_open and v == lo)):
            raise self.error(k, f"expected a number {'>' if lo_open else '>='} {lo}, got {v}")
        if hi is not None and v > hi:
            raise self.error(k, f"expected a number <= {hi}, got {v}")
        return float(v)

    def integer(self, k, default=REQUIRED, lo=None, hi=None):
        v = self.raw(k, default)
        if v is default and k not in self.data:
            return v
        if isinstance(v, bool) or not isinstance(v, int):
            raise self.error(k, f"expected an integer, got {fmt(v)}")
        if (lo is not None and v < lo) or (hi is not None and v > hi):
            raise self.error(k, f"expected an integer in [{lo}, {hi}], got {v}")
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

    def vec3(self, k, default=REQUIRED):
        v = self.raw(k, default)
        if v is default and k not in self.data:
            return v
        if (
            not isinstance(v, list)
            or len(v) != 3
            or any(
                isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x)
                for x in v
            )
        ):
            raise self.error(k, f"expected [x, y, z] (3 finite numbers), got {fmt(v)}")
        return tuple(float(x) for x in v)

    def colour(self, k, default=REQUIRED):
        v = self.raw(k, default)
        if v is default and k not in self.data:
            return v
        try:
            return tuple(float(c) for c in parse_colour(v, ""))
        except ColourError as e:
            msg = str(e)
            raise self.error(k, msg[2:] if msg.startswith(": ") else msg) from None

    def finish(self):
        unknown = [k for k in self.data if k not in self.used]
        if unknown:
            k = unknown[0]
            allowed = sorted(self.used)
            hint = difflib.get_close_matches(k, allowed, n=1)
            extra = f' (did you mean "{hint[0]}"?)' if hint else ""
            raise self.error(k, f"unknown key{extra}; expected one of: {', '.join(allowed)}")
