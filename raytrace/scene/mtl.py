"""Materials of mesh files, as ``[materials.NAME]`` tables of our TOML schema: the
Wavefront MTL libraries an OBJ names (``mtllib``) for its ``usemtl`` face groups, and a
glTF 2.0 file's PBR metallic-roughness materials.  The tables go through the scene
loader's own material validation (:func:`raytrace.scene.load.scene_from_dict`), so that
validation has one home; :meth:`MeshMaterials.locate` turns its errors back into errors
naming the MTL file and line (or the glTF material).  The mappings are in the README,
"Mesh files: OBJ/MTL, PLY, STL, glTF".

MTL (Wavefront's illumination models, ``color = KaIa + Kd sum (N.L)I + Ks (sum (N.H)^Ns I
+ Ir) + (1 - Ks) Tf It``): ``Kd`` -> ``diffuse``, ``Ka`` -> ``ambient``, ``Ks`` ->
``specular`` with ``phong = "classic"`` (``k_s (R.V)^n E / pi``: MTL's un-normalised
highlight with ``I = E / pi``, which also makes ``Kd (N.L) I`` our ``k_d / pi E cos``) and
``shininess = Ns / 4`` (Blinn's ``(N.H)^Ns`` has the width of Phong's ``(R.V)^(Ns/4)``
near its peak: the angle between R and V is twice that between N and H), ``Ks`` ->
``mirror`` from ``illum 3``, ``Ni`` -> ``ior``, ``d`` / ``Tr`` (= 1 - d) as see-through
(``transmission = (1 - d) Tf`` at ``ior = 1``, the surface terms times d), ``Tf`` ->
``transmission = (1 - Ks) Tf`` (``illum 6, 7``), Fresnel (``illum 5, 7``) -> ``fresnel``,
``map_Kd`` -> ``texture``.  ``illum 0`` (``color = Kd``) is an ambient-only material
(``ambient = Kd``, no diffuse): it shows ``Kd`` times the scene's ambient light.  Opaque
MTL materials are two-sided (OBJ surfaces have no back).

Keys outside the mapping are ignored with a one-line warning on stderr naming the file
and line, once per key and file; malformed values are a SceneError naming the file and the
line.  For a TOML scene (``strict``) a missing MTL library or a ``usemtl`` of a material
no library defines is an error; the quick look (not strict) warns and uses
:data:`DEFAULT_MATERIAL`.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import SceneError, one_line, warn
from ..geometry import shapes
from ..shading.microfacet import phong_exponent
from .table import COLOUR_LIMIT

#: The material of faces a mesh file gives none (and of the quick look of a file without
#: materials): a light grey, lightly glossy, two-sided (files' windings vary).
DEFAULT_MATERIAL = {"diffuse": 0.6, "specular": 0.2, "shininess": 32.0, "twosided": True}

#: MTL statements of the mapping (matched case-insensitively).
MTL_KEYS = ("newmtl", "ka", "kd", "ks", "ns", "ni", "d", "tr", "tf", "illum", "map_kd")
#: ``illum`` without one: 2 (highlights on; with ``Ks`` 0 it is model 1).
DEFAULT_ILLUM = 2
#: Texture map options: how many numbers each takes at most (0: one word, such as
#: ``on``); their values are ignored, with a warning.
#: the words a word option of a texture statement takes (MTL format, "Options for texture
#: map statements")
MAP_WORDS = {
    **dict.fromkeys(("-blendu", "-blendv", "-cc", "-clamp"), ("on", "off")),
    "-imfchan": ("r", "g", "b", "m", "l", "z"),
}
MAP_OPTIONS = {
    "-blendu": 0,
    "-blendv": 0,
    "-bm": 1,
    "-boost": 1,
    "-cc": 0,
    "-clamp": 0,
    "-imfchan": 0,
    "-mm": 2,
    "-o": 3,
    "-s": 3,
    "-t": 3,
    "-texres": 1,
    "-type": 0,
}
#: glTF roughness -> our Phong exponent: alpha = roughness^2 (glTF's, for GGX), taken as
#: the Beckmann width of Walter et al. 2007's Beckmann / Blinn-Phong correspondence
#: n_B = 2 / alpha^2 - 2, and our Phong n = n_B / 4; alpha is held >= MIN_ALPHA (n <= 5e5).
MIN_ALPHA = 1e-3
#: How a glTF material's rough share ``F0 r`` splits between a Lambertian lobe (k_d) and
#: our Phong lobe of the exponent above (k_s), by roughness r: (r, k_d, k_s), linear in
#: between.  Fitted to Mitsuba 3's GGX (``roughconductor``, alpha = r^2) on a sphere under
#: eight directional lights by ``python -m raytrace.validation.rough_fit`` (which prints
#: this table and each row's error); the row at r = 0 is not fitted: a mirror has no
#: Lambertian share.  Relative L1 error of the fit against the Phong lobe alone: r = 1
#: 0.16 against 1.75 (the lobe alone is 2.25x the light and black wherever the mirror
#: direction faces away), r = 0.8 0.14 against 0.74, r = 0.5 0.22 against 0.39.
GLTF_ROUGH_SPLIT = (
    (0.00, 0.000, 1.000),
    (0.30, 0.116, 0.950),
    (0.35, 0.121, 0.933),
    (0.40, 0.129, 0.906),
    (0.45, 0.140, 0.868),
    (0.50, 0.155, 0.815),
    (0.55, 0.175, 0.747),
    (0.60, 0.199, 0.664),
    (0.65, 0.227, 0.569),
    (0.70, 0.260, 0.462),
    (0.75, 0.297, 0.348),
    (0.80, 0.338, 0.230),
    (0.85, 0.380, 0.114),
    (0.90, 0.416, 0.012),
    (0.95, 0.381, 0.000),
    (1.00, 0.338, 0.000),
)
#: CIE XYZ -> linear sRGB (IEC 61966-2-1, D65 white): an MTL colour written ``Kd xyz X Y Z``.
XYZ_TO_RGB = ((3.2406, -1.5372, -0.4986), (-0.9689, 1.8758, 0.0415), (0.0557, -0.2040, 1.0570))
#: Specular reflectance of a glTF dielectric at normal incidence (the spec's F0).
DIELECTRIC_F0 = 0.04
#: glTF material keys of the mapping (others are warned about).
GLTF_KEYS = ("name", "pbrMetallicRoughness", "doubleSided", "alphaMode", "extras")
GLTF_PBR_KEYS = ("baseColorFactor", "baseColorTexture", "metallicFactor", "roughnessFactor")

_NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


@dataclass
class MeshMaterials:
    """The face groups of a mesh file and a material table for each.

    ``groups``: face group names in file order (``""``: faces without a material);
    ``materials``: group -> table in our TOML schema; ``sources``: group -> {key of the
    table -> (file, line or JSON key, the statement)} for messages; ``own``: whether the
    file gives any face a material of its own."""

    path: Path
    groups: list
    materials: dict = field(default_factory=dict)
    sources: dict = field(default_factory=dict)
    own: bool = False

    def name(self, group: str, prefix: str) -> str:
        """The scene's name of ``group``'s material: ``PREFIX:GROUP``, ``PREFIX`` for ``""``."""
        return f"{prefix}:{group}" if group else prefix

    def locate(self, e: SceneError, group: str, name: str) -> SceneError:
        """The loader's error ``e`` about material ``name`` (group ``group``'s) as an error
        naming the MTL file and line (or the glTF material) that gave the value."""
        prefix = f"materials.{name}."
        if not e.key.startswith(prefix):
            return e
        key = e.key[len(prefix) :].split(".")[0].split("[")[0]
        src = self.sources.get(group, {}).get(key)
        if src is None:
            return e
        file, where, statement = src
        return SceneError(file, where, one_line(f'"{statement}" gives {key}: {e.message}'))


class MaterialReader:
    """Reads the face groups and materials of mesh files for one scene, each file (and
    each MTL library) once, and warns about each unmapped key once per file."""

    def __init__(self, strict: bool = True):
        self.strict = strict
        self._groups: dict = {}
        self._group_sets: dict = {}
        self._read: dict = {}
        self._mtl: dict = {}
        self._warned: set = set()
        self.prefixes: dict = {}  #: material name prefix -> resolved mesh path
        self.added: set = set()  #: scene material names that came from mesh files

    # -- messages
    def warn(self, file, where, key: str, message: str) -> None:
        """One line on stderr, once per (file, key)."""
        if (str(file), key) in self._warned:
            return
        self._warned.add((str(file), key))
        warn(file, where, message)

    def _fail(self, file, where, message: str, warn_key: str) -> None:
        """A SceneError (strict: the scene must say what to use instead), or a warning
        once per ``warn_key`` (the quick look: the default material is used)."""
        if self.strict:
            at = f"line {where}" if isinstance(where, int) else str(where or "")
            raise SceneError(
                str(file), at, one_line(f"{message}; give the object a material of the scene")
            )
        self.warn(file, where, warn_key, f"{message}; the default material is used")

    def prefix(self, path: Path, written: str) -> str:
        """The prefix of material names from mesh file ``path``: its file name, or the name
        as the scene writes it when another file of the same name came first."""
        for p in (path.name, written, str(path)):
            if self.prefixes.setdefault(p, path) == path:
                return p
        return str(path)  # pragma: no cover - str(path) is unique to path

    # -- face groups (a light scan, no materials: no warnings)
    def group_set(self, path) -> frozenset:
        """:meth:`groups` as a set, kept per file (for membership tests)."""
        path = Path(path)
        got = self._group_sets.get(path)
        if got is None:
            got = self._group_sets[path] = frozenset(self.groups(path))
        return got

    def groups(self, path) -> list:
        """Face group names of mesh file ``path`` (ValueError if it cannot be read)."""
        path = Path(path)
        if path not in self._groups:
            data = shapes.read_mesh_bytes(path)
            suffix = path.suffix.lower()
            if suffix == ".obj":
                self._groups[path] = shapes.scan_obj(data).groups or [""]
            elif suffix in (".gltf", ".glb"):
                self._groups[path] = shapes.gltf_groups(shapes.gltf_header(path, data)) or [""]
            else:
                self._groups[path] = [""]
        return self._groups[path]

    # -- materials
    def read(self, path) -> MeshMaterials:
        """Face groups and materials of mesh file ``path`` (ValueError if it cannot be
        read; SceneError for a malformed material, naming its file and line)."""
        path = Path(path)
        if path not in self._read:
            data = shapes.read_mesh_bytes(path)
            suffix = path.suffix.lower()
            if suffix == ".obj":
                mm = self._obj(path, data)
            elif suffix in (".gltf", ".glb"):
                mm = self._gltf(path, data)
            else:
                mm = MeshMaterials(path, [""], {"": dict(DEFAULT_MATERIAL)})
            self._read[path] = mm
            self._groups.setdefault(path, mm.groups)
        return self._read[path]

    # ------------------------------------------------------------------------ OBJ + MTL
    def _obj(self, path: Path, data: bytes) -> MeshMaterials:
        scan = shapes.scan_obj(data)
        libraries = []  # (path, {name: statements})
        for line, text in scan.mtllibs:
            for lib in self._mtllib_files(path, line, text):
                libraries.append((lib, self._parse_mtl(lib)))
        mm = MeshMaterials(path, scan.groups or [""])
        for g in mm.groups:
            found = next(((lib, mats[g]) for lib, mats in libraries if g in mats), None)
            if g == "" and found is None:  # faces without a usemtl, or a "usemtl" of no
                # name that no "newmtl" of no name defines
                mm.materials[g] = dict(DEFAULT_MATERIAL)
                continue
            if found is None:
                libs = ", ".join(lib.name for lib, _ in libraries)
                defined = sorted({n for _, mats in libraries for n in mats})
                have = ", ".join(f'"{one_line(n, 40)}"' for n in defined[:20]) or "none"
                where = (
                    f"in {libs} (defined: {have})"
                    if libs
                    else "(none of its mtllib files could be read)"
                    if scan.mtllibs
                    else "(the file names no mtllib)"
                )
                self._fail(
                    path,
                    scan.usemtl_lines.get(g),
                    f'usemtl "{g}": no material of that name {where}',
                    f"usemtl {g}",
                )
                mm.materials[g] = dict(DEFAULT_MATERIAL)
                continue
            lib, statements = found
            mm.materials[g], mm.sources[g] = self._mtl_material(lib, statements)
            mm.own = True
        return mm

    def _mtllib_files(self, obj: Path, line: int, text: str) -> list:
        """The MTL files a ``mtllib`` statement names (relative to the OBJ's folder): the
        whole text as one name if such a file exists, else its words, each a name."""
        folder = obj.parent
        if not text:
            self._fail(obj, line, '"mtllib" expects file names', "mtllib")
            return []
        whole = folder / text
        names = [text] if whole.is_file() else text.split()
        out = []
        for name in names:
            p = folder / name
            if p.is_file():
                out.append(p.resolve())
            else:
                why = "is a directory" if p.is_dir() else "not found"
                self._fail(
                    obj,
                    line,
                    f'mtllib "{name}": {why} (looked for {p})',
                    f"mtllib {name}",
                )
        return out

    def _parse_mtl(self, lib: Path) -> dict:
        """``{material name: {key (lower case): (key as written, value text, line)}}``."""
        if lib in self._mtl:
            return self._mtl[lib]
        try:
            raw = lib.read_bytes()
        except OSError as e:
            raise SceneError(str(lib), "", f"cannot read: {e.strerror or e}") from None
        raw = raw.removeprefix(b"\xef\xbb\xbf")  # a UTF-8 byte-order mark (sweep 17)
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError:
            text = raw.decode("latin-1")
        materials: dict = {}
        current = None
        first_line: dict = {}
        for n, line in enumerate(text.splitlines(), 1):
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            word, rest = (s.split(None, 1) + [""])[:2]
            rest = re.split(r"[ \t]#", rest, maxsplit=1)[0].strip()  # "Kd 1 1 1  # white"
            key = word.lower()
            if key == "newmtl":  # (Blender writes "newmtl " for a material without a
                # name, and "usemtl " for its faces: the group "" below)
                if rest in materials:
                    self.warn(
                        lib,
                        n,
                        f"newmtl {rest}",
                        f'material "{rest}" is defined again (first on line {first_line[rest]}); '
                        "the first definition is used",
                    )
                    current = {}
                    continue
                current = materials[rest] = {}
                first_line[rest] = n
            elif current is None:
                raise SceneError(
                    str(lib), f"line {n}", one_line(f'"{word}" before any "newmtl"', 200)
                )
            elif key in MTL_KEYS:
                current[key] = (word, rest, n)
            else:
                self.warn(
                    lib,
                    n,
                    word,
                    f'"{one_line(word, 40)}" ignored (not in raytrace\'s MTL mapping: README, '
                    '"Mesh files")',
                )
        self._mtl[lib] = materials
        return materials

    def _mtl_material(self, lib: Path, st: dict) -> tuple[dict, dict]:
        """One MTL material's statements as (TOML table, sources); see the module text."""
        file = str(lib)

        def fail(key: str, expected: str) -> SceneError:
            word, rest, n = st[key]
            return SceneError(
                file, f"line {n}", one_line(f'"{word}" expects {expected}, got "{rest}"', 300)
            )

        def numbers(key: str) -> list:
            out = []
            for w in st[key][1].split():
                if not _NUMBER.match(w):
                    return []
                out.append(float(w))
            return out if all(math.isfinite(x) for x in out) else []

        def colour(key: str):
            if key not in st:
                return None
            word, rest, n = st[key]
            form = rest.split()[0].lower() if rest.split() else ""
            if form == "spectral":
                self.warn(lib, n, f"{word} {form}", f'"{word} spectral" ignored (a curve '
                          "file; only r g b and xyz are read): the default is used")  # fmt: skip
                return None
            if form == "xyz":
                st[key] = (word, rest.split(None, 1)[1] if len(rest.split()) > 1 else "", n)
            v = numbers(key)
            if len(v) not in (1, 3):
                raise fail(key, "a colour r [g b] (1 or 3 numbers)")
            if not all(0.0 <= x <= COLOUR_LIMIT for x in v):
                raise fail(key, f"colour components in [0, {COLOUR_LIMIT:g}]")
            v = v * 3 if len(v) == 1 else v
            if form == "xyz":  # CIE XYZ -> linear sRGB (IEC 61966-2-1, D65), gamut clipped
                raw = [sum(m * x for m, x in zip(row, v)) for row in XYZ_TO_RGB]
                rgb = [max(0.0, c) for c in raw]
                shown = " ".join(f"{c:.4g}" for c in rgb)
                if min(raw) < 0:
                    shown += " (outside the sRGB gamut: its negative parts taken as 0)"
                self.warn(lib, n, f"{word} xyz", f'"{word} xyz {rest.split(None, 1)[-1]}" read '
                          f"as the linear sRGB {shown}")  # fmt: skip
                return tuple(rgb)
            return tuple(v)

        def number(key: str, lo: float, hi: float | None = None):
            if key not in st:
                return None
            v = numbers(key)
            if len(v) != 1:
                raise fail(key, "a number")
            if not (v[0] >= lo and (hi is None or v[0] <= hi)):
                raise fail(key, f"a number in [{lo:g}, {hi:g}]" if hi else f"a number >= {lo:g}")
            return v[0]

        def source(key: str):
            word, rest, n = st[key]
            return (file, f"line {n}", f"{word} {rest}".strip())

        illum = DEFAULT_ILLUM
        if "illum" in st:
            v = numbers("illum")
            if len(v) != 1 or v[0] != int(v[0]) or not 0 <= v[0] <= 10:
                raise fail("illum", "an illumination model 0 ... 10")
            illum = int(v[0])
        ka, kd, ks, tf = colour("ka"), colour("kd"), colour("ks"), colour("tf")
        ns = number("ns", 0.0)
        ni = number("ni", 0.0)
        if "d" in st and st["d"][1].lower().startswith("-halo"):
            word, rest, n = st["d"]
            st["d"] = (word, rest[5:].strip(), n)
            self.warn(lib, n, "d -halo", '"d -halo" (a dissolve that depends on the angle) '
                      "read as a constant dissolve")  # fmt: skip
        d = number("d", 0.0, 1.0)
        tr = number("tr", 0.0, 1.0)
        if d is None and tr is not None:
            d = 1.0 - tr
        elif d is not None and tr is not None and abs(d - (1.0 - tr)) > 1e-6:
            # (sweep 17: "d 0.3" and "Tr 0.3" together, the second ignored without a word)
            self.warn(lib, st["tr"][2], "d and tr",
                      f'"{st["tr"][0]} {st["tr"][1]}" beside "{st["d"][0]} {st["d"][1]}" '
                      f"(line {st['d'][2]}), which say other dissolves: d is taken")  # fmt: skip
        if d == 0.0 and illum not in (5, 6, 7):
            key = "d" if "d" in st else "tr"
            hint = ('; MeshLab and some other exporters write "Tr 1" meaning opaque (a "d 1" '
                    "line says opaque to every reader)" if key == "tr" else "")  # fmt: skip
            self.warn(lib, st[key][2], f"{key} invisible",
                      f'"{st[key][0]} {st[key][1]}": wholly transparent (dissolve 0), so the '
                      f"material is invisible but for its shadow{hint}")  # fmt: skip
        texture = self._map_kd(lib, st) if "map_kd" in st else None
        where = {}  # toml key -> mtl key

        if illum in (8, 9, 10):
            _w, _r, n = st["illum"]
            like = {8: "2 (no reflection maps here)", 9: "4 without the mirror ray"}
            like[10] = "1 (a shadow matte is not supported)"
            self.warn(lib, n, f"illum {illum}", f"illum {illum} is taken as illum {like[illum]}")
        refracts = illum in (5, 6, 7)
        if refracts and d is not None and d < 1.0:
            key = "d" if "d" in st else "tr"
            self.warn(
                lib,
                st[key][2],
                f"{key} with illum {illum}",
                f'"{st[key][0]}" ignored with illum {illum} (its refraction sets the transmission)',
            )
        s = 1.0 if refracts or d is None else d  # dissolve: the surface terms times d

        def scale(c) -> list:
            return [s * x for x in c]

        one = (1.0, 1.0, 1.0)
        m: dict = {}
        if illum == 0:
            if kd is not None:
                m["ambient"], where["ambient"] = scale(kd), "kd"
            if texture is not None:
                self.warn(lib, st["map_kd"][2], "map_Kd illum 0", "map_Kd ignored with illum 0")
        else:
            if texture is not None:
                m["texture"], where["texture"] = texture, "map_kd"
            elif kd is not None:
                m["diffuse"], where["diffuse"] = scale(kd), "kd"
            if ka is not None:
                m["ambient"], where["ambient"] = scale(ka), "ka"
        if illum not in (0, 1, 10):
            if ks is not None:
                m["specular"], where["specular"] = scale(ks), "ks"
            if ns is not None:
                m["shininess"], where["shininess"] = ns / 4.0, "ns"
            m["phong"] = "classic"
        if illum in (3, 4, 5, 6, 7) and ks is not None:
            m["mirror"], where["mirror"] = scale(ks), "ks"
        if illum in (5, 6, 7):
            if illum != 6:
                m["fresnel"] = True
                m.setdefault("mirror", [0.0, 0.0, 0.0])
            k = ks or (0.0, 0.0, 0.0)
            t = tf or one
            m["transmission"] = (
                [max(0.0, 1.0 - a) * b for a, b in zip(k, t)] if illum != 5 else [0.0, 0.0, 0.0]
            )
            where["transmission"] = "tf" if tf is not None else "ks"
            if ni is not None:
                m["ior"], where["ior"] = ni, "ni"
        elif d is not None and d < 1.0:
            m["transmission"] = [(1.0 - d) * b for b in (tf or one)]
            m["ior"] = 1.0  # see-through, not bent: Wavefront's dissolve
            where["transmission"] = "d" if "d" in st else "tr"
        if "transmission" not in m and not m.get("fresnel"):
            m["twosided"] = True  # opaque: OBJ surfaces have no back
        return m, {k: source(v) for k, v in where.items() if v in st}

    def _map_kd(self, lib: Path, st: dict):
        """``texture = {file}`` of a ``map_Kd [options] file`` statement (options are
        ignored with a warning); None, with a warning, when the quick look cannot find it."""
        word, rest, n = st["map_kd"]
        words = rest.split()
        i = 0
        while i < len(words) - 1 and words[i].startswith("-") and not _NUMBER.match(words[i]):
            opt = words[i]
            most = MAP_OPTIONS.get(opt.lower())
            i += 1
            if most == 0:  # a word of its own: on / off, or a channel
                allowed = MAP_WORDS.get(opt.lower())
                if allowed and words[i].lower() not in allowed:
                    raise SceneError(str(lib), f"line {n}", f'"{word}" option "{opt}" expects '
                                     f'{" or ".join(allowed)}, got "{words[i]}"')  # fmt: skip
                i += 1
            else:  # numbers (an unknown option: whatever numbers follow it)
                k = 0
                while (most is None or k < most) and i < len(words) - 1 and _NUMBER.match(words[i]):
                    i, k = i + 1, k + 1
            what = "ignored" if most is not None else "unknown (not in the MTL format), ignored"
            self.warn(lib, n, f"{word} {opt}", f'"{word}" option "{opt}" {what}')
        name = " ".join(words[i:])
        if not name:
            raise SceneError(str(lib), f"line {n}", f'"{word}" expects a file name')
        p = (lib.parent / name).resolve()
        if not p.is_file() and "\\" in name:  # a Windows exporter's separators
            p = (lib.parent / name.replace("\\", "/")).resolve()
        base = re.split(r"[\\/]", name)[-1]
        if not p.is_file() and base != name and (lib.parent / base).is_file():
            # a path of the exporter's machine (C:\Users\...\tex.jpg): the image beside
            # the MTL, as Blender and assimp look for it
            self.warn(lib, n, f"{word} {name}", f'"{word}" {name}: not found; {base} beside '
                      "the MTL is used")  # fmt: skip
            p = (lib.parent / base).resolve()
        if not self.strict and not p.is_file():
            self.warn(lib, n, f"{word} {name}", f'"{word}" {name}: not found (looked for {p})')
            return None
        return {"file": str(p)}

    # ------------------------------------------------------------------------ glTF
    def _gltf(self, path: Path, data: bytes) -> MeshMaterials:
        header = shapes.gltf_header(path, data)
        names = shapes.gltf_group_names(header)
        mm = MeshMaterials(path, shapes.gltf_groups(header) or [""])
        for g in mm.groups:
            if g == "":
                mm.materials[g] = dict(DEFAULT_MATERIAL)
                continue
            k = names.index(g)
            mm.materials[g], mm.sources[g] = self._pbr(path, header, k)
            mm.own = True
        return mm

    def _pbr(self, path: Path, header: dict, k: int) -> tuple[dict, dict]:
        """glTF material ``k`` as the nearest Whitted material (README, "Mesh files"):

        ``F0 = 0.04 (1 - metallic) + baseColor metallic``; ``diffuse = baseColor (1 -
        metallic)``; the specular reflectance F0 is split by roughness r between the
        lights (the rough share ``F0 r``) and the mirror ray (``mirror = F0 (1 - r)``);
        the rough share is ``k_d`` Lambertian (added to ``diffuse``) and ``k_s`` our
        normalised Phong lobe (``specular = F0 r k_s``, ``n = (2 / alpha^2 - 2) / 4``,
        ``alpha = r^2``), (k_d, k_s) = :func:`rough_split` (r);
        ``doubleSided`` -> ``twosided``; ``alphaMode = "BLEND"``: ``transmission = 1 - a``
        at ``ior = 1``, the rest times a; ``baseColorTexture`` -> ``texture`` when the image
        is a file of its own (an embedded image is not used: a warning)."""
        file = str(path)
        mat = (header.get("materials") or [])[k]
        where = f"materials[{k}]"
        if not isinstance(mat, dict):
            raise SceneError(file, where, "expected a JSON object")
        pbr = mat.get("pbrMetallicRoughness") or {}
        if not isinstance(pbr, dict):
            raise SceneError(file, f"{where}.pbrMetallicRoughness", "expected a JSON object")
        for key in mat:
            if key not in GLTF_KEYS and not (key == "emissiveFactor" and _zero(mat[key])):
                self.warn(path, where, key, f'"{key}" ignored (not in raytrace\'s glTF mapping)')
        for key in pbr:
            if key not in GLTF_PBR_KEYS and key != "extras":
                self.warn(path, where, key, f'"{key}" ignored (not in raytrace\'s glTF mapping)')

        def factor(key, n, default):
            v = pbr.get(key, default)
            vals = v if isinstance(v, list) else [v]
            ok = len(vals) == n and all(
                isinstance(x, int | float) and not isinstance(x, bool) and 0 <= x <= 1 for x in vals
            )
            if not ok:
                raise SceneError(
                    file,
                    f"{where}.pbrMetallicRoughness.{key}",
                    f"expected {n} number{'s' if n > 1 else ''} in [0, 1], got "
                    f"{one_line(repr(v), 80)}",
                )
            return [float(x) for x in vals]

        base = factor("baseColorFactor", 4, [1.0, 1.0, 1.0, 1.0])
        metal = factor("metallicFactor", 1, 1.0)[0]
        rough = factor("roughnessFactor", 1, 1.0)[0]
        b, a = base[:3], base[3]
        mode = mat.get("alphaMode", "OPAQUE")
        if mode == "MASK":
            self.warn(path, where, "alphaMode MASK", 'alphaMode "MASK" is taken as opaque')
        s = a if mode == "BLEND" else 1.0
        f0 = [DIELECTRIC_F0 * (1.0 - metal) + c * metal for c in b]
        kd, ks = rough_split(rough)
        m: dict = {
            "diffuse": [s * (c * (1.0 - metal) + f * rough * kd) for c, f in zip(b, f0)],
            "specular": [s * f * rough * ks for f in f0],
            "shininess": gltf_phong_exponent(rough),
            "mirror": [s * f * (1.0 - rough) for f in f0],
        }
        if mat.get("doubleSided") is True:
            m["twosided"] = True
        if s < 1.0:
            m["transmission"] = [1.0 - s] * 3
            m["ior"] = 1.0
        tex = pbr.get("baseColorTexture")
        if tex is not None:
            image = self._gltf_image(path, header, tex, f"{where}.pbrMetallicRoughness."
                                     "baseColorTexture")  # fmt: skip
            if image is not None:
                del m["diffuse"]
                m["texture"] = {"file": image}
        src = (file, where, f"materials[{k}] {one_line(str(mat.get('name', '')), 40)}".strip())
        return m, dict.fromkeys(m, src)

    def _gltf_image(self, path: Path, header: dict, tex, where: str) -> str | None:
        """The file of a ``baseColorTexture``'s image (absolute), or None (a warning) when
        it is embedded (a GLB buffer view or a data URI) or cannot be found.  What the
        mapping does not read is warned about: another uv set than the first
        (``texCoord``), the texture's extensions (``KHR_texture_transform``), a sampler's
        wrap mode other than REPEAT (ours)."""

        def index(v) -> bool:
            return isinstance(v, int) and not isinstance(v, bool) and v >= 0

        try:
            k = tex["index"]
            texture = header["textures"][k] if index(k) else None
            source = texture["source"]
            image = header["images"][source] if index(source) else None
            if image is None:
                raise KeyError
        except (KeyError, IndexError, TypeError):
            raise SceneError(
                str(path), where, "refers to a texture or image the file does not have"
            ) from None
        if tex.get("texCoord", 0) != 0:
            got = one_line(repr(tex["texCoord"]), 20)
            self.warn(path, where, f"{where}.texCoord", f'"texCoord" {got} ignored: the first '
                      "uv set (TEXCOORD_0) is used")  # fmt: skip
        for ext in tex.get("extensions") or {}:
            self.warn(path, where, f"{where}.{ext}", f'"extensions.{one_line(str(ext), 60)}" '
                      "ignored (not in raytrace's glTF mapping)")  # fmt: skip
        sampler = texture.get("sampler")
        samplers = header.get("samplers") or []
        if index(sampler) and sampler < len(samplers) and isinstance(samplers[sampler], dict):
            for axis in ("wrapS", "wrapT"):
                mode = samplers[sampler].get(axis, 10497)
                if mode != 10497:
                    name = {33071: " (CLAMP_TO_EDGE)", 33648: " (MIRRORED_REPEAT)"}.get(mode, "")
                    self.warn(path, f"samplers[{sampler}]", f"samplers[{sampler}].{axis}",
                              f'"{axis}" {one_line(repr(mode), 20)}{name} ignored: the texture '
                              "repeats (REPEAT)")  # fmt: skip
        uri = image.get("uri") if isinstance(image, dict) else None
        if not isinstance(uri, str) or uri.startswith("data:"):
            self.warn(
                path,
                None,
                "embedded image",
                "an embedded baseColorTexture image is not used (baseColorFactor is)",
            )
            return None
        p = shapes.gltf_uri_file(path, uri).resolve()
        if not self.strict and not p.is_file():
            self.warn(path, None, f"image {uri}", f"image {uri}: not found (looked for {p})")
            return None
        return str(p)


def gltf_phong_exponent(r: float) -> float:
    """Our Phong exponent for glTF roughness r: ``(2 / alpha^2 - 2) / 4``, ``alpha =
    max(r^2, MIN_ALPHA)`` (see :data:`MIN_ALPHA`)."""
    return phong_exponent(max(r * r, MIN_ALPHA))


def rough_split(r: float) -> tuple[float, float]:
    """(k_d, k_s): the Lambertian and the Phong weights of a glTF material's rough share
    at roughness r in [0, 1] (:data:`GLTF_ROUGH_SPLIT`, linear in between)."""
    rs, kd, ks = zip(*GLTF_ROUGH_SPLIT)
    return float(np.interp(r, rs, kd)), float(np.interp(r, rs, ks))


def _zero(v) -> bool:
    return isinstance(v, list) and all(x == 0 for x in v)
