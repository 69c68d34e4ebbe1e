"""Reading Eric Haines' Neutral File Format (NFF, the format of the Standard Procedural
Databases) into the scene model.

The file is read as a stream of whitespace-separated tokens (the SPD generators write
some entities on one line, the spec shows them on several), ``#`` starting a comment to
the end of the line.  Every token that does not begin like a number (a digit, a sign or
a point) is an entity keyword (``v b l f c s p pp``) or, inside a ``v``, one of its
keywords (``from at up angle hither resolution``); the numbers between two keywords belong
to the first.  Numbers are read as Python reads floats (no ``_`` allowed), and each must be
finite with ``|x| <= COORD_LIMIT``.  The work is done on
whole arrays (``bytes.split``, one ``numpy`` conversion of all numbers, vectorised checks
and grouping); only polygons that are not convex are triangulated one by one
(:mod:`raytrace.geometry.polygons`).  Line numbers are worked out only for a message.

The scene is built as a plain dict in the schema of our TOML scene files (bulk arrays as
numpy arrays) and validated by :func:`raytrace.scene.scene_from_dict`, so validation has
one home; ``raytrace convert`` writes the same dict as TOML.  The mapping (also in the
README, "NFF files"):

* ``[render]``: ``model = "classic"`` (NFF's shading is the notes' un-normalised
  ``k_a I_a + sum I_l (k_d N.L + k_s (R.V)^n)``, lights without distance attenuation),
  ``width, height`` = ``resolution`` (512 x 512 without one), ``max_depth = 4`` (the SPD's
  tree depth 5 counts the eye ray), ``background`` = ``b`` (default 0), ``ambient`` = the
  SPD's relative intensity ``I = sqrt(n) / 2n`` for ``n`` lights (1 with none).
* ``[camera]``: perspective, ``position = from``, ``look_at = at``, ``up = up``, and
  ``tan(fov / 2) = tan(angle / 2) * H / (H - 1)``: NFF's angle spans the centres of the
  top and bottom pixel rows, ours the image's edges.  ``hither`` is read and ignored.
* each ``l``: a point light ``intensity = I * colour`` (white by default), the classic
  model's ``I_l`` (NFF's ``Kd * colour * I * cos``).
* each distinct ``f r g b Kd Ks Shine T ior``: material ``nffK`` (numbered in order of
  appearance; primitives before the first ``f`` use ``f 1 1 1 1 0 0 0 0``) with
  ``diffuse = colour * Kd``, ``specular = mirror = Ks``, ``shininess = Shine`` (Phong's own
  highlight, as the classic model has it), ``transmission = T`` and, when ``T > 0``, ``ior``.
* primitives, grouped per (material, kind) into bulk objects: ``s`` -> ``spheres``,
  ``c`` -> ``cones``, ``p`` -> ``triangles`` (flat), ``pp`` -> ``triangles`` with
  ``normals`` and ``shading = "phong"`` (with ``twosided_patches``, material
  ``nffK_twosided``, a two-sided copy: the SPD's rule 2 for the teapot).  Polygons are
  triangulated in the plane of their Newell normal, each triangle wound like the polygon;
  polygons of zero area are left out, fewer than 3 vertices are an error.  Negative radii
  (``s``; both of ``c``) are kept: only the inside is visible.

Ordering rules of the spec that do not matter here are not enforced (lights and
primitives may come before ``v``); one ``v`` and at most one ``b`` are allowed.  A ``v``
needs ``from``, ``at``, ``up`` and ``angle``; ``hither`` and ``resolution`` are optional.
Every mistake is a :class:`raytrace.errors.SceneError` naming the file and the line, e.g.
``balls.nff: line 12: "s" expects 4 numbers (x y z radius), got "1.0 abc"``.  One
mistake is reported: the first in the file among those of the token structure, else of
the viewpoint, else of the values.
"""

from __future__ import annotations

import hashlib
import itertools
import math
import re
from pathlib import Path

import numpy as np

from ..errors import SceneError, one_line, warn
from ..geometry.cones import needs_triangles
from ..geometry.limits import COORD_LIMIT
from ..geometry.polygons import EARCUT_CROSSING, triangulate_polygons
from .load import scene_from_dict
from .model import Scene
from .table import read_scene_bytes

# entity and v-keyword codes
V, B, L, F, C, S, P, PP, FROM, AT, UP, ANGLE, HITHER, RES = range(14)
_WORDS = {
    b"v": V,
    b"b": B,
    b"l": L,
    b"f": F,
    b"c": C,
    b"s": S,
    b"p": P,
    b"pp": PP,
    b"from": FROM,
    b"at": AT,
    b"up": UP,
    b"angle": ANGLE,
    b"hither": HITHER,
    b"resolution": RES,
}
_NAME = {code: w.decode() for w, code in _WORDS.items()}
ENTITIES = "v, b, l, f, c, s, p, pp"
#: How many numbers follow each keyword, by code (-1: it depends; the last entry is for
#: code -1, an unknown word), and the words for a message.
_COUNT = np.array([0, 3, -1, 8, 8, 4, -1, -1, 3, 3, 3, 1, 1, 2, -1], np.int64)
_USAGE = {
    V: "no numbers (from, at, up, angle, hither and resolution follow it)",
    B: "3 numbers (r g b)",
    L: "3 or 6 numbers (x y z [r g b])",
    F: "8 numbers (r g b Kd Ks Shine T ior)",
    C: "8 numbers (base x y z, base radius, apex x y z, apex radius)",
    S: "4 numbers (x y z radius)",
    P: "a vertex count n >= 3 and n vertices (x y z)",
    PP: "a vertex count n >= 3 and n vertices with normals (x y z nx ny nz)",
    FROM: "3 numbers (x y z)",
    AT: "3 numbers (x y z)",
    UP: "3 numbers (x y z)",
    ANGLE: "1 number (degrees)",
    HITHER: "1 number (a distance)",
    RES: "2 integers (width height)",
}
#: The keywords a viewpoint must have (``hither`` and ``resolution`` it may have).
V_REQUIRED = (FROM, AT, UP, ANGLE)
#: The material of primitives before the first ``f``.
DEFAULT_F = (1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0)
F_FIELDS = ("r", "g", "b", "Kd", "Ks", "Shine", "T", "ior")
#: Image size without a ``resolution``.
DEFAULT_RESOLUTION = (512, 512)
#: Depth of the ray tree: the SPD's depth 5 counts the eye ray as the first level.
MAX_DEPTH = 4

_WHITESPACE = np.zeros(256, bool)
_WHITESPACE[list(b" \t\n\r\x0b\x0c")] = True  # what bytes.split() splits on
_NUMBER_START = np.zeros(256, bool)
_NUMBER_START[list(b"0123456789+-.")] = True


def load_nff(path, *, twosided_patches: bool = False) -> Scene:
    """Read and validate an NFF file (see the module docstring); SceneError naming the
    file and the line on any mistake.  ``twosided_patches`` makes the ``pp`` patches'
    materials two-sided (the SPD protocol's rule 2, for the teapot)."""
    return read_nff(path, twosided_patches=twosided_patches)[1]


def read_nff(path, *, twosided_patches: bool = False):
    """``(data, scene)``: the NFF file as a dict in the schema of our TOML scene files
    (numpy arrays as the values of bulk array keys; what ``raytrace convert`` writes) and
    the validated :class:`raytrace.scene.model.Scene` built from it."""
    path = Path(path)
    file = str(path)
    raw = read_scene_bytes(path, "an NFF file")
    reader = _Reader(file, raw)
    data = reader.scene_dict(twosided_patches)
    try:
        scene = scene_from_dict(data, path, hashlib.sha256(raw).hexdigest())
    except SceneError as e:
        raise reader.locate(e) from None
    return data, scene


def _blocks(keys: np.ndarray):
    """``(key, indices)`` for each distinct value of ``keys`` (indices ascending), in
    order of first appearance."""
    if not len(keys):
        return []
    order = np.argsort(keys, kind="stable")
    blocks = np.split(order, np.flatnonzero(np.diff(keys[order])) + 1)
    blocks.sort(key=lambda b: b[0])
    return [(int(keys[b[0]]), b) for b in blocks]


# ----------------------------------------------------------------------------- reader
class _Reader:
    """One NFF file as tokens, entity groups and numbers (see the module docstring)."""

    def __init__(self, file: str, raw: bytes):
        self.file = file
        # a UTF-8 byte-order mark is no token; old Mac files end lines with CR alone (a
        # comment would run to the end of the file, every line would be "line 1")
        raw = raw.removeprefix(b"\xef\xbb\xbf")
        if b"\r" in raw:
            raw = raw.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
        data = re.sub(rb"#[^\n]*", b"", raw) if b"#" in raw else raw
        self.data = data
        self.tokens = data.split()
        arr = np.frombuffer(data, np.uint8)
        space = _WHITESPACE[arr]
        start = ~space
        start[1:] &= space[:-1]
        self.starts = np.flatnonzero(start)
        is_number = _NUMBER_START[arr[self.starts]]
        self.word_tok = np.flatnonzero(~is_number)  # token index of each keyword
        self.n_tok = len(self.tokens)
        if not self.n_tok:
            raise SceneError(file, "", f"no entities: expected NFF ({ENTITIES})")
        if not len(self.word_tok) or self.word_tok[0] > 0:
            raise self.error_at(
                0, f'expected an entity ({ENTITIES}), got "{self.token(0)}", a number'
            )
        words = [self.tokens[i] for i in self.word_tok.tolist()]
        self.codes = np.array([_WORDS.get(w, -1) for w in words], np.int64)
        g = len(words)
        self.counts = np.diff(np.append(self.word_tok, self.n_tok)) - 1
        self.noff = self.word_tok - np.arange(g)  # each group's first number in vals
        self.mistakes: list = []  # (token index, message) candidates; the first is raised
        self._structure()
        self._numbers(is_number)
        self._raise_first()

    # -- tokens, lines, messages
    def token(self, i: int, limit: int = 40) -> str:
        return one_line(self.tokens[i].decode("utf-8", "replace"), limit)

    def text(self, i: int, j: int, limit: int = 60) -> str:
        """Tokens i..j-1, joined by spaces (cut short)."""
        parts = self.tokens[i : min(j, i + 30)]
        return one_line(b" ".join(parts).decode("utf-8", "replace"), limit)

    def line(self, tok: int) -> int:
        return self.data.count(b"\n", 0, int(self.starts[tok])) + 1

    def error_at(self, tok: int, message: str) -> SceneError:
        return SceneError(self.file, f"line {self.line(tok)}", one_line(message))

    def kw(self, g: int) -> str:
        return _NAME.get(int(self.codes[g]), "?")

    def mistake(self, g: int, message: str, tok: int | None = None) -> None:
        """Note a mistake of group g (at token ``tok``, default its keyword)."""
        self.mistakes.append((int(self.word_tok[g]) if tok is None else int(tok), message))

    def _raise_first(self) -> None:
        if self.mistakes:
            tok, message = min(self.mistakes, key=lambda m: m[0])
            raise self.error_at(tok, message)

    def group_of(self, tok: int) -> int:
        return int(np.searchsorted(self.word_tok, tok, side="right")) - 1

    def values(self, groups: np.ndarray, width: int, skip: int = 0) -> np.ndarray:
        """(len(groups), width) numbers of fixed-size groups (after ``skip`` numbers)."""
        return self.vals[(self.noff[groups] + skip)[:, None] + np.arange(width)]

    def _got(self, g: int, expected: int) -> str:
        """What a group of the wrong size holds, as quoted in its message."""
        n, t0 = int(self.counts[g]), int(self.word_tok[g]) + 1
        if n > expected:
            return f'{n}: "{self.text(t0, t0 + n)}"'
        if t0 + n >= self.n_tok:
            if not n:
                return "nothing before the end of the file"
            return f'"{self.text(t0, t0 + n)}" and the end of the file'
        got = f'"{self.text(t0, t0 + n + 1)}"'
        try:  # a word where a number belongs: nan or inf?
            float(self.tokens[t0 + n])
        except ValueError:
            return got
        return f'{got} ("{self.token(t0 + n)}" is not a finite number)'

    # -- checks on the token structure (before the numbers are converted)
    def _structure(self) -> None:
        codes, counts = self.codes, self.counts
        unknown = np.flatnonzero(codes < 0)
        if len(unknown):
            g = int(unknown[0])
            word = self.token(int(self.word_tok[g]))
            self.mistake(g, f'unknown entity "{word}" (expected one of {ENTITIES})')
        expected = _COUNT[codes]
        bad = (expected >= 0) & (counts != expected)
        bad |= (codes == L) & (counts != 3) & (counts != 6)
        bad |= ((codes == P) | (codes == PP)) & (counts == 0)
        for g in np.flatnonzero(bad)[:1].tolist():
            code = int(codes[g])
            want = max(int(expected[g]), 3 if code == L else 1)
            self.mistake(g, f'"{self.kw(g)}" expects {_USAGE[code]}, got {self._got(g, want)}')
        sub = codes >= FROM
        prev = np.concatenate([[-1], codes[:-1]])
        stray = np.flatnonzero(sub & (prev != V) & (prev < FROM))
        if len(stray):
            g = int(stray[0])
            self.mistake(
                g,
                f'"{self.kw(g)}" belongs to a "v" entity (the viewpoint) and must follow '
                "it, before any other entity",
            )
        for code in (V, B):
            where = np.flatnonzero(codes == code)
            if len(where) > 1:
                first = self.line(int(self.word_tok[where[0]]))
                self.mistake(
                    int(where[1]),
                    f'a second "{_NAME[code]}" (the first is on line {first}); an NFF file '
                    f"has one {'viewpoint' if code == V else 'background colour'}",
                )

    # -- the numbers
    def _numbers(self, is_number: np.ndarray) -> None:
        nums = list(itertools.compress(self.tokens, is_number.tolist()))
        num_tok = np.flatnonzero(is_number)
        bad = None
        try:
            self.vals = np.array(nums, dtype=np.float64)
        except ValueError:
            bad = self._first_bad(nums)
        if bad is None and b"_" in self.data:  # Python's float() accepts 1_000; NFF does not
            bad = next((k for k, x in enumerate(nums) if b"_" in x), None)
        if bad is not None:
            tok = int(num_tok[bad])
            g = self.group_of(tok)
            usage = _USAGE.get(int(self.codes[g]))
            if usage is None:  # after an unknown word: that word is the mistake
                self._raise_first()
            self.mistake(
                g, f'"{self.kw(g)}" expects {usage}; "{self.token(tok)}" is not a number', tok
            )
            self._raise_first()
        out = ~(np.abs(self.vals) <= COORD_LIMIT)  # NaN too
        if out.any():
            tok = int(num_tok[int(np.argmax(out))])
            g = self.group_of(tok)
            self.mistake(
                g,
                f'"{self.kw(g)}" expects finite numbers, each |x| <= {COORD_LIMIT:g}, got '
                f'"{self.token(tok)}"',
                tok,
            )
        self._polygon_counts()

    @staticmethod
    def _first_bad(nums) -> int:
        """Index of the first token numpy cannot read as a number."""
        step = 4096
        for i in range(0, len(nums), step):
            chunk = nums[i : i + step]
            try:
                np.array(chunk, dtype=np.float64)
            except ValueError:
                for j, x in enumerate(chunk):
                    try:
                        float(x)
                    except ValueError:
                        return i + j
        return 0  # pragma: no cover - numpy refused the whole but no single token

    def _polygon_counts(self) -> None:
        for code, stride in ((P, 3), (PP, 6)):
            groups = np.flatnonzero((self.codes == code) & (self.counts > 0))
            if not len(groups):
                continue
            n = self.vals[self.noff[groups]]
            whole = (n == np.floor(n)) & (n >= 0)
            few = whole & (n < 3)
            wrong = whole & ~few & (self.counts[groups] != 1 + stride * n)
            name = _NAME[code]
            for mask, kind in ((~whole, 0), (few, 1), (wrong, 2)):
                if not mask.any():
                    continue
                g = int(groups[np.argmax(mask)])
                k = self.vals[self.noff[g]]
                if kind == 0:
                    msg = f'"{name}" expects a vertex count (an integer >= 3), got {k:g}'
                elif kind == 1:
                    msg = f'"{name}" expects at least 3 vertices, got {k:g}'
                else:
                    per = "x y z" if code == P else "x y z nx ny nz"
                    need = int(stride * k)
                    have = int(self.counts[g]) - 1
                    t_end = int(self.word_tok[g]) + 1 + int(self.counts[g])
                    if t_end >= self.n_tok:
                        rest = ", then the end of the file" if have < need else ""
                    elif have < need:
                        nxt = self.group_of(t_end)
                        rest = (
                            f', then "{self.token(t_end)}" on line {self.line(t_end)}'
                            if self.codes[nxt] >= 0
                            else f', then "{self.token(t_end)}"'
                        )
                    else:
                        rest = ""
                    msg = (
                        f'"{name}" with {int(k)} vertices expects {need} numbers after the '
                        f"count ({int(k)} x ({per})), got {have}{rest}"
                    )
                self.mistake(g, msg)

    # -- the scene
    def groups(self, code: int) -> np.ndarray:
        return np.flatnonzero(self.codes == code)

    def scene_dict(self, twosided_patches: bool) -> dict:
        """The scene in the schema of our TOML files; SceneError on a mistake that the
        scene loader would not name by line."""
        render, camera = self._view()
        lights = self._lights()
        render["ambient"] = self.intensity
        render["model"] = "classic"
        materials, prim_mat = self._materials()
        objects: list = []  # (first group, object dict, row groups per key)
        self._spheres(prim_mat, objects)
        self._cones(prim_mat, objects)
        self._polygons(P, prim_mat, objects, twosided_patches)
        self._polygons(PP, prim_mat, objects, twosided_patches)
        self._raise_first()
        objects.sort(key=lambda o: o[0])
        self.object_rows = [rows for _, _, rows in objects]
        used_twosided = {o["material"] for _, o, _ in objects if o["material"] not in materials}
        for name in sorted(used_twosided):
            base = name.removesuffix("_twosided")
            materials[name] = {**materials[base], "twosided": True}
            self.material_line[name] = self.material_line[base]
        return {
            "render": render,
            "camera": camera,
            "materials": materials,
            "lights": lights,
            "objects": [o for _, o, _ in objects],
        }

    def _view(self):
        views = self.groups(V)
        if not len(views):
            raise SceneError(self.file, "", 'no "v" entity (the viewpoint: from, at, up, angle)')
        g0 = int(views[0])
        self.view_group = g0
        keys: dict[int, int] = {}
        g = g0 + 1
        while g < len(self.codes) and self.codes[g] >= FROM:
            code = int(self.codes[g])
            if code in keys:
                self.mistake(
                    g,
                    f'"v" has "{_NAME[code]}" twice (first on line '
                    f"{self.line(int(self.word_tok[keys[code]]))})",
                )
            keys.setdefault(code, g)
            g += 1
        missing = ", ".join('"' + _NAME[c] + '"' for c in V_REQUIRED if c not in keys)
        if missing:
            self.mistake(
                g0,
                f'"v" is missing {missing} '
                "(a viewpoint has from, at, up and angle; hither and resolution are optional)",
            )
        self._raise_first()
        self.view_keys = keys
        num = {c: self.values(np.array([g]), int(_COUNT[c]))[0] for c, g in keys.items()}
        width, height = DEFAULT_RESOLUTION
        if RES in keys:
            w, h = num[RES]
            if w != math.floor(w) or h != math.floor(h):
                self.mistake(keys[RES], f'"resolution" expects 2 integers, got {w:g} {h:g}')
            width, height = int(w), int(h)
        angle = float(num[ANGLE][0])
        self.angle, self.rows = angle, height
        if not 0 < angle < 180:
            self.mistake(keys[ANGLE], f'"angle" expects degrees in (0, 180), got {angle:.10g}')
        elif height < 2:
            self.mistake(
                keys[RES],
                '"resolution" expects a height of at least 2 rows (the angle spans the '
                f"centres of the top and bottom rows), got {height}",
            )
        self._raise_first()
        # NFF's angle spans the centres of the top and bottom rows, ours the image edges
        half = math.atan(math.tan(math.radians(angle) / 2) * height / (height - 1))
        self.fov = math.degrees(2 * half)
        render = {"width": width, "height": height, "max_depth": MAX_DEPTH}
        b = self.groups(B)
        self.background_group = int(b[0]) if len(b) else None
        if len(b):
            render["background"] = self.values(b[:1], 3)[0].tolist()
        camera = {
            "type": "perspective",
            "position": num[FROM].tolist(),
            "look_at": num[AT].tolist(),
            "up": num[UP].tolist(),
            "fov": self.fov,
        }
        return render, camera

    def _lights(self) -> list:
        lg = self.groups(L)
        n = len(lg)
        #: the SPD's relative intensity of each light and of the ambient term
        self.intensity = math.sqrt(n) / (2 * n) if n else 1.0
        self.light_groups = lg
        if not n:
            return []
        pos = self.values(lg, 3)
        colour = np.ones((n, 3))
        has = self.counts[lg] == 6
        if has.any():
            colour[has] = self.values(lg[has], 3, skip=3)
        negative = np.any(colour < 0, axis=1)
        if negative.any():
            i = int(np.argmax(negative))
            rgb = " ".join(f"{x:g}" for x in colour[i])
            self.mistake(int(lg[i]), f'"l" expects a colour (r g b) >= 0, got "{rgb}"')
        power = self.intensity * colour
        return [
            {"type": "point", "position": p, "intensity": c}
            for p, c in zip(pos.tolist(), power.tolist())
        ]

    def _materials(self):
        """Materials (name -> dict) and the material number of every group (-1 for
        groups that are not primitives)."""
        fg = self.groups(F)
        rows = self.values(fg, 8) if len(fg) else np.zeros((0, 8))
        negative = rows[:, :7] < 0
        if negative.any():
            i, j = np.argwhere(negative)[0]
            self.mistake(int(fg[i]), f'"f" expects {F_FIELDS[j]} >= 0, got {rows[i, j]:g}')
        prim = np.isin(self.codes, (C, S, P, PP))
        which = np.searchsorted(fg, np.arange(len(self.codes))) - 1  # the f before each
        default = bool(np.any(prim & (which < 0)))
        key = rows.copy()
        key[:, 7] = np.where(key[:, 6] > 0, key[:, 7], 0.0)  # ior matters only when T > 0
        key += 0.0  # -0.0 -> 0.0
        lines = [int(self.word_tok[g]) for g in fg.tolist()]
        if default:
            key = np.vstack([np.array(DEFAULT_F), key])
            lines = [None, *lines]
        shift = 1 if default else 0
        materials: dict = {}
        self.material_line: dict = {}
        self.material_names: list = []
        prim_mat = np.full(len(self.codes), -1, np.int64)
        if not len(key):
            return materials, prim_mat
        _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
        inverse = inverse.reshape(-1)
        rank = np.empty(len(first), np.int64)
        rank[np.argsort(first)] = np.arange(len(first))
        number = rank[inverse]  # material number of each f row
        for k, row in enumerate(np.sort(first).tolist()):
            r, g, b, kd, ks, shine, t, ior = key[row].tolist()
            name = f"nff{k}"
            m = {
                "diffuse": [r * kd, g * kd, b * kd],
                "specular": ks,
                "shininess": shine,
                "mirror": ks,
                "transmission": t,
            }
            if t > 0:
                m["ior"] = ior
            materials[name] = m
            self.material_line[name] = lines[row]
        prim_mat[prim] = number[which[prim] + shift]
        self.material_names = list(materials)
        return materials, prim_mat

    def _spheres(self, prim_mat, objects) -> None:
        sg = self.groups(S)
        if not len(sg):
            return
        v = self.values(sg, 4)
        zero = v[:, 3] == 0
        if zero.any():
            self.mistake(
                int(sg[np.argmax(zero)]),
                '"s" expects a non-zero radius (negative: only the inside is visible), got 0',
            )
        for mat, idx in _blocks(prim_mat[sg]):
            name = self.material_names[mat]
            obj = {
                "type": "spheres",
                "material": name,
                "name": f"{name}_spheres",
                "centers": v[idx, :3],
                "radii": v[idx, 3],
            }
            rows = sg[idx]
            objects.append((int(rows[0]), obj, {"centers": rows, "radii": rows}))

    def _cones(self, prim_mat, objects) -> None:
        cg = self.groups(C)
        if not len(cg):
            return
        v = self.values(cg, 8)
        rb, ra = v[:, 3], v[:, 7]
        for mask, msg in (
            ((rb == 0) & (ra == 0), "a base or an apex radius other than 0"),
            (
                ((rb < 0) & (ra > 0)) | ((rb > 0) & (ra < 0)),
                "radii of one sign (both negative: only the inside is visible)",
            ),
            (np.all(v[:, :3] == v[:, 4:7], axis=1), "an apex different from the base"),
        ):
            if mask.any():
                i = int(np.argmax(mask))
                self.mistake(int(cg[i]), f'"c" expects {msg}, got "{self.text_of(int(cg[i]))}"')
        # nearly flat and very long cones apart: their object is tessellated, the others
        # stay exact
        flat = needs_triangles(v[:, :3], v[:, 4:7], rb, ra)
        for key, idx in _blocks(2 * prim_mat[cg] + flat):
            name = self.material_names[key // 2]
            obj = {
                "type": "cones",
                "material": name,
                "name": f"{name}_{'tessellated_' if key % 2 else ''}cones",
                "base": v[idx, :3],
                "apex": v[idx, 4:7],
                "base_radius": v[idx, 3],
                "apex_radius": v[idx, 7],
            }
            rows = cg[idx]
            objects.append(
                (
                    int(rows[0]),
                    obj,
                    dict.fromkeys(("base", "apex", "base_radius", "apex_radius"), rows),
                )
            )

    def text_of(self, g: int) -> str:
        t0 = int(self.word_tok[g]) + 1
        return self.text(t0, t0 + int(self.counts[g]))

    def _polygons(self, code, prim_mat, objects, twosided) -> None:
        pg = self.groups(code)
        if not len(pg):
            return
        stride = 3 if code == P else 6
        n = self.vals[self.noff[pg]].astype(np.int64)
        firsts = np.cumsum(n) - n
        nv = int(n.sum())
        row = np.repeat(self.noff[pg] + 1 - stride * firsts, n) + stride * np.arange(nv)
        block = self.vals[row[:, None] + np.arange(stride)]
        verts = block[:, :3]
        vert_group = np.repeat(pg, n)
        normals = None
        if code == PP:
            normals = block[:, 3:]
            zero = np.all(normals == 0, axis=1)
            if zero.any():
                k = int(np.argmax(zero))
                p = int(np.searchsorted(firsts, k, side="right")) - 1
                tok = int(self.word_tok[pg[p]]) + 2 + stride * (k - int(firsts[p])) + 3
                self.mistake(
                    int(pg[p]),
                    f'"pp" expects non-zero vertex normals, got 0 0 0 at vertex '
                    f"{k - firsts[p] + 1}",
                    tok,
                )
        tris, tri_poly, crossed = triangulate_polygons(verts, n, firsts)
        if len(crossed):
            kept = np.isin(crossed, tri_poly)
            what = (
                "cut by ear clipping"
                if kept[0]
                else "left out (its signed area is 0)"
                if n[crossed[0]] <= EARCUT_CROSSING
                else f"left out (its edges do not turn round exactly once, or it has no "
                f"signed area: ear clipping such a polygon of more than {EARCUT_CROSSING} "
                "vertices takes minutes)"
            )
            others = f"; {len(crossed) - 1} more such" if len(crossed) > 1 else ""
            warn(self.file, self.line(int(self.word_tok[pg[crossed[0]]])),
                 f'"{self.kw(int(pg[crossed[0]]))}" polygon of {int(n[crossed[0]])} vertices '
                 f"whose edges cross (NFF polygons are simple, counter-clockwise from the "
                 f"front): {what}{others}")  # fmt: skip
        poly_mat = prim_mat[pg]
        kept = np.zeros(len(pg), bool)
        kept[tri_poly] = True
        vert_mat = np.repeat(np.where(kept, poly_mat, -1), n)
        local = np.empty(nv, np.int64)
        tri_blocks = dict(_blocks(poly_mat[tri_poly]))
        kind = "polygons" if code == P else "patches"
        for mat, vidx in _blocks(vert_mat):
            if mat < 0:
                continue
            local[vidx] = np.arange(len(vidx))
            tidx = tri_blocks[mat]
            name = self.material_names[mat]
            if code == PP and twosided:
                name += "_twosided"
            obj = {
                "type": "triangles",
                "material": name,
                "name": f"{name}_{kind}",
            }
            if code == PP:
                obj["shading"] = "phong"
            obj["vertices"] = verts[vidx]
            obj["indices"] = local[tris[tidx]]
            rows = {"vertices": vert_group[vidx], "indices": pg[tri_poly[tidx]]}
            if code == PP:
                obj["normals"] = normals[vidx]
                rows["normals"] = rows["vertices"]
            objects.append((int(vert_group[vidx[0]]), obj, rows))

    # -- errors of the scene loader, named by line
    def locate(self, e: SceneError) -> SceneError:
        """The loader's error ``e`` (a TOML key) as an error naming the NFF line."""
        key = e.key
        where = None  # (token, what)
        keys = getattr(self, "view_keys", {})

        def at(g, what):
            return (int(self.word_tok[g]), what) if g is not None else None

        if key.startswith("render."):
            field = key.split(".", 1)[1]
            if field in ("width", "height"):
                where = at(keys.get(RES, self.view_group), field)
            elif field == "background":
                where = at(self.background_group, "colour")
        elif key.startswith("camera."):
            field = key.split(".", 1)[1]
            code = {"position": FROM, "look_at": AT, "up": UP, "fov": ANGLE}.get(field)
            if code is not None:
                what = ""
                if code == ANGLE:
                    what = (
                        f"{self.angle:.10g} at {self.rows} rows (a field of view of "
                        f"{self.fov:.10g} degrees between the image edges)"
                    )
                where = at(keys.get(code, self.view_group), what)
        elif m := re.match(r"materials\.([^.]+)\.(\w+)", key):
            tok = self.material_line.get(m.group(1))
            what = {
                "diffuse": "colour * Kd",
                "specular": "Ks",
                "mirror": "Ks",
                "shininess": "Shine",
                "transmission": "T",
                "ior": "index of refraction (used because T > 0)",
            }.get(m.group(2), m.group(2))
            if tok is not None:
                where = (tok, what)
        elif m := re.match(r"lights\[(\d+)\]\.(\w+)", key):
            i = int(m.group(1))
            what = {"intensity": "colour (intensity I * colour)"}.get(m.group(2), "")
            where = at(int(self.light_groups[i]), what)
        elif m := re.match(r"objects\[(\d+)\]\.(\w+)(?:\[(\d+)\])?", key):
            rows = self.object_rows[int(m.group(1))].get(m.group(2))
            if rows is not None:
                r = int(m.group(3)) if m.group(3) else 0
                where = at(int(rows[r]), "")
        if where is None:
            return SceneError(self.file, e.key, e.message)
        tok, what = where
        g = self.group_of(tok)
        label = f'"{self.kw(g)}"' + (f" {what}" if what else "")
        return SceneError(self.file, f"line {self.line(tok)}", one_line(f"{label}: {e.message}"))


# ------------------------------------------------------------------------------- TOML
#: Innermost arrays of numbers as tomli_w writes them, one number a line.
_INNER = re.compile(r"\[\n((?:[ ]+[-+0-9.e]+,\n)+)([ ]*)\]")
#: Numbers per line of a long array in the TOML written.
TOML_ROW = 8


def _plain(v):
    """``v`` with numpy arrays and scalars turned into lists and Python numbers."""
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [_plain(x) for x in v]
    if isinstance(v, np.ndarray | np.generic):
        return v.tolist()
    return v


def toml_text(data: dict, header: str = "") -> str:
    """A scene dict (as :func:`read_nff` returns it) as TOML text: ``tomli_w``'s, with each
    innermost array of numbers on one line (long ones wrapped at ``TOML_ROW``) and
    ``header`` as comment lines on top."""
    import tomli_w

    def compact(m: re.Match) -> str:
        items = m.group(1).split()
        items = [x.rstrip(",") for x in items]
        if len(items) <= TOML_ROW:
            return "[" + ", ".join(items) + "]"
        pad = m.group(2) + "    "
        rows = (items[i : i + TOML_ROW] for i in range(0, len(items), TOML_ROW))
        return "[\n" + "".join(f"{pad}{', '.join(r)},\n" for r in rows) + m.group(2) + "]"

    text = _INNER.sub(compact, tomli_w.dumps(_plain(data)))
    lines = "".join(f"# {x}\n" if x else "#\n" for x in header.splitlines())
    return lines + ("\n" if lines else "") + text
