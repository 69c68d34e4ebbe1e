"""NFF files (Eric Haines' Neutral File Format, the SPD's) into the scene model; the bulk
object types (spheres, triangles, cones) they become; cone tessellation; polygon
triangulation; ``raytrace convert``."""

from __future__ import annotations

import dataclasses
import math
import time

import numpy as np
import pytest
from conftest import SCENES

from raytrace.cli import main
from raytrace.errors import SceneError
from raytrace.geometry.cones import MAX_SEGMENTS, MIN_SEGMENTS, cone_mesh, segments
from raytrace.geometry.polygons import newell_normals, triangulate_polygons
from raytrace.scene import load_scene, scene_from_dict
from raytrace.scene.bulk import BULK_OBJECTS
from raytrace.scene.model import NO_ATTENUATION
from raytrace.scene.nff import load_nff
from raytrace.scene.table import Table

SPD = SCENES / "spd"
SPD_FILES = sorted(SPD.glob("*.nff"))

HEAD = "v\nfrom 0 -10 0\nat 0 0 0\nup 0 0 1\nangle 45\n"  # 5 lines


@pytest.fixture
def nff(tmp_path):
    """Write NFF text into tmp_path and return its path."""

    def _write(text: str, name: str = "scene.nff"):
        p = tmp_path / name
        p.write_text(text)
        return p

    return _write


def _error(path, **kw) -> str:
    with pytest.raises(SceneError) as e:
        load_nff(path, **kw)
    return str(e.value)


# ------------------------------------------------------------------ entities -> model
FULL = """\
# every entity, lights and a primitive before the viewpoint
b 0.1 0.2 0.3   # trailing comment
l 1 2 3
s 9 9 9 1
v
at 0 0 0
from 0 -10 0
up 0 0 1
angle 30
hither 0.5
resolution 320 240
l 4 5 6 0.5 0.25 1
f 1 0.5 0.25 0.8 0.3 20 0 0
s 0 0 0 1
s 1 0 0 -0.5
c 0 0 0 1 0 0 2 0.5
c
0 1 0 -1
0 1 3 -0.5
p 3
0 0 0
1 0 0
0 1 0
f 0 1 0 0.5 0.1 5 0.6 1.33
p 4 0 0 5 1 0 5 1 1 5 0 1 5
f 1 0.5 0.25 0.8 0.3 20 0 1.7
pp 3
0 0 0 0 0 2
1 0 0 0 0 2
0 1 0 0 0 2
s 2 2 2 0.25
"""


def test01_every_entity(nff):
    s = load_nff(nff(FULL))
    r = s.render
    assert (r.width, r.height, r.max_depth) == (320, 240, 4)
    assert r.background == pytest.approx((0.1, 0.2, 0.3))
    intensity = math.sqrt(2) / 4  # the SPD's sqrt(n) / 2n for two lights
    assert r.ambient == pytest.approx((intensity,) * 3)
    assert (r.spp, r.jitter) == (4, True)  # our defaults
    c = s.camera
    assert c.type == "perspective"
    assert np.allclose(c.position, [0, -10, 0]) and np.allclose(c.look_at, 0)
    assert np.allclose(c.up, [0, 0, 1])
    # angle between the centres of the top and bottom rows -> ours between the edges
    assert math.tan(math.radians(c.fov) / 2) == pytest.approx(
        math.tan(math.radians(30) / 2) * 240 / 239, rel=1e-12
    )
    assert len(s.lights) == 2
    for light, pos, col in zip(s.lights, [(1, 2, 3), (4, 5, 6)], [(1, 1, 1), (0.5, 0.25, 1)]):
        assert light.type == "point" and light.attenuation == NO_ATTENUATION
        assert light.position == pytest.approx(pos)
        assert light.intensity == pytest.approx(tuple(math.pi * intensity * x for x in col))
    # the default white (s 9 9 9 before any f), the first f, the second; the third f
    # equals the first (its ior does not count while T = 0)
    assert list(s.materials) == ["nff0", "nff1", "nff2"]
    m0, m1, m2 = (s.materials[k] for k in ("nff0", "nff1", "nff2"))
    assert m0.diffuse == (1, 1, 1) and m0.specular == (0, 0, 0) and m0.shininess == 0
    assert m1.diffuse == pytest.approx((0.8, 0.4, 0.2))
    assert m1.specular == m1.mirror == pytest.approx((0.3,) * 3)
    assert m1.shininess == 20 and m1.transmission == (0, 0, 0) and m1.ior == 1.5
    assert m2.diffuse == pytest.approx((0, 0.5, 0)) and m2.shininess == 5
    assert m2.transmission == pytest.approx((0.6,) * 3) and m2.ior == pytest.approx(1.33)
    assert {m.phong for m in s.materials.values()} == {"classic"}
    assert not any(m.twosided for m in s.materials.values())
    names = [(o.name, o.type, o.material) for o in s.objects]
    assert names == [
        ("nff0_spheres", "spheres", "nff0"),
        ("nff1_spheres", "spheres", "nff1"),
        ("nff1_cones", "cones", "nff1"),
        ("nff1_polygons", "triangles", "nff1"),
        ("nff2_polygons", "triangles", "nff2"),
        ("nff1_patches", "triangles", "nff1"),
    ]
    sph = s.objects[1].params
    assert np.array_equal(sph["centers"], [[0, 0, 0], [1, 0, 0], [2, 2, 2]])
    assert np.array_equal(sph["radii"], [1, -0.5, 0.25])  # negative: inside visible
    cones = s.objects[2]
    assert cones.shading == "phong"
    assert np.array_equal(cones.params["base"], [[0, 0, 0], [0, 1, 0]])
    assert np.array_equal(cones.params["apex"], [[0, 0, 2], [0, 1, 3]])
    assert np.array_equal(cones.params["base_radius"], [1, -1])
    assert np.array_equal(cones.params["apex_radius"], [0.5, -0.5])
    tri = s.objects[3]
    assert tri.shading == "flat" and tri.params["normals"] is None
    assert np.array_equal(tri.params["indices"], [[0, 1, 2]])
    quad = s.objects[4].params
    assert len(quad["vertices"]) == 4 and len(quad["indices"]) == 2
    patch = s.objects[5]
    assert patch.shading == "phong"
    assert np.array_equal(patch.params["normals"], [[0, 0, 1]] * 3)  # normalised
    for o in s.objects:
        assert o.params is not None and np.array_equal(o.transform, np.eye(4))
    assert s.sha256 and s.path.suffix == ".nff"


def test02_twosided_patches(nff):
    s = load_nff(nff(FULL), twosided_patches=True)
    patch = s.objects[-1]
    assert patch.material == "nff1_twosided" and patch.name == "nff1_twosided_patches"
    m, copy = s.materials["nff1"], s.materials["nff1_twosided"]
    assert copy.twosided and not m.twosided
    assert dataclasses.replace(copy, name="nff1", twosided=False) == m
    # only the patches: the polygons keep the one-sided material
    assert s.objects[3].material == "nff1"
    assert load_scene(nff(FULL), twosided_patches=True).materials.keys() == s.materials.keys()


def test03_defaults_and_layout(nff):
    # no b, no l, no resolution; v keywords on one line; c on one line
    text = "v from 0 0 5 at 0 0 0 up 0 1 0 angle 60\nc 0 0 0 1 0 0 1 0\n"
    s = load_nff(nff(text))
    assert (s.render.width, s.render.height) == (512, 512)
    assert s.render.background == (0, 0, 0)
    assert s.render.ambient == (1, 1, 1) and s.lights == []
    assert list(s.materials) == ["nff0"] and s.materials["nff0"].diffuse == (1, 1, 1)
    assert s.objects[0].type == "cones"
    half = math.atan(math.tan(math.radians(30)) * 512 / 511)
    assert s.camera.fov == pytest.approx(math.degrees(2 * half), rel=1e-12)


def test04_dispatch_and_first_mistake(nff):
    p = nff(FULL)
    assert [o.name for o in load_scene(p).objects] == [o.name for o in load_nff(p).objects]
    # two mistakes of the same kind: the first in the file is reported
    msg = _error(nff(HEAD + "s 0 0 0 1 1\nt 1 2\n"))
    assert ": line 6: " in msg and '"s" expects 4 numbers' in msg
    msg = _error(nff(HEAD + "s 0 0 0 0\nc 0 0 0 1 0 0 1 -1\n"))
    assert ": line 6: " in msg and "non-zero radius" in msg


# ------------------------------------------------------------------------- errors
ERRORS = [
    # (text, line, fragment)
    (HEAD + "s 1.0 abc\n", 6, '"s" expects 4 numbers (x y z radius), got "1.0 abc"'),
    (HEAD + "s 1 2 3 4 5\n", 6, 'got 5: "1 2 3 4 5"'),
    (HEAD + "s 1.0x 2 3 4\n", 6, '"1.0x" is not a number'),
    (HEAD + "s 1_0 2 3 4\n", 6, '"1_0" is not a number'),
    (HEAD + "s 1 2\n", 6, 'got "1 2" and the end of the file'),
    (HEAD + "f\n", 6, "got nothing before the end of the file"),
    (HEAD + "c\n0 0 0 1\n0 0 1\n", 6, 'got "0 0 0 1 0 0 1" and the end of the file'),
    (
        HEAD + "p 4\n0 0 0\n1 0 0\n1 1 0\n",
        6,
        "with 4 vertices expects 12 numbers after the count (4 x (x y z)), got 9, then the "
        "end of the file",
    ),
    # too many numbers at the end of the file: the count alone is the news
    (HEAD + "p 3\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n", 6, "(3 x (x y z)), got 12"),
    (HEAD + "p 3\n0 0 0\n1 0 0\ns 0 0 0 1\n", 6, 'got 6, then "s" on line 9'),
    (HEAD + "pp 3\n0 0 0 0 0 1\n1 0 0 0 0 1\n", 6, "expects 18 numbers"),
    (HEAD + "t 1 2 3\n", 6, 'unknown entity "t" (expected one of v, b, l, f, c, s, p, pp)'),
    # an unknown word whose numbers do not parse either: the word is the mistake
    (HEAD + "sph 0,0,0 1\n", 6, 'unknown entity "sph"'),
    ("foo 1a\n", 1, 'unknown entity "foo"'),
    (HEAD + "s 0 0 nan 1\n", 6, '"nan" is not a finite number'),
    (HEAD + "s 0 0 inf 1\n", 6, '"inf" is not a finite number'),
    (HEAD + "s 0 0 -inf 1\n", 6, 'expects finite numbers, each |x| <= 1e+12, got "-inf"'),
    (HEAD + "s 0\n0 1e999 1\n", 7, 'got "1e999"'),
    (HEAD + "s 0 0 2e12 1\n", 6, 'got "2e12"'),
    (HEAD + "p 2\n0 0 0\n1 0 0\n", 6, '"p" expects at least 3 vertices, got 2'),
    (HEAD + "p 3.5\n0 0 0\n1 0 0\n0 1 0\n", 6, "a vertex count (an integer >= 3), got 3.5"),
    (
        HEAD + "f 1 1 1 1 0 0 0.5 0\ns 0 0 0 1\n",
        6,
        '"f" index of refraction (used because T > 0): expected a number >= 0.001',
    ),
    (HEAD + "f 1 1 1 1 0 0 0.5 2000\ns 0 0 0 1\n", 6, "expected a number <= 1000"),
    (HEAD + "f 1 1 1 1 0 2e6 0 0\ns 0 0 0 1\n", 6, '"f" Shine: expected a number <= 1e+06'),
    (HEAD + "f 1 1 1 -1 0 0 0 0\n", 6, '"f" expects Kd >= 0, got -1'),
    (HEAD + "c 0 0 0 1 0 0 1 -1\n", 6, "radii of one sign"),
    (HEAD + "c 0 0 0 0 0 0 1 0\n", 6, "a base or an apex radius other than 0"),
    (HEAD + "c 0 0 0 1 0 0 0 1\n", 6, "an apex different from the base"),
    (HEAD + "s 0 0 0 0\n", 6, '"s" expects a non-zero radius'),
    (
        HEAD + "pp 3\n0 0 0 0 0 1\n1 0 0 0 0 0\n0 1 0 0 0 1\n",
        8,
        '"pp" expects non-zero vertex normals, got 0 0 0 at vertex 2',
    ),
    (HEAD + "l 0 0 5 -1 1 1\n", 6, '"l" expects a colour (r g b) >= 0, got "-1 1 1"'),
    (HEAD + "l 0 0 5 1e10 1 1\n", 6, '"l" colour (intensity I * colour): expected colour'),
    (HEAD + "b 2e9 0 0\n", 6, '"b" colour: expected colour components in [0, 1e+09]'),
    (HEAD + "b 1 1 1\nb 0 0 0\n", 7, 'a second "b" (the first is on line 6)'),
    ("1 2 3\n" + HEAD, 1, 'expected an entity (v, b, l, f, c, s, p, pp), got "1", a number'),
    (HEAD + "s 0 0 0 1\nfrom 1 2 3\n", 7, '"from" belongs to a "v" entity'),
    (HEAD + HEAD, 6, 'a second "v" (the first is on line 1)'),
    (HEAD + "from 1 2 3\n", 6, '"v" has "from" twice (first on line 2)'),
    ("v\nfrom 0 -10 0\nat 0 0 0\nup 0 0 1\n", 1, '"v" is missing "angle"'),
    ("v\nfrom 0 -10 0\nat 0 0 0\nup 0 1 0\nangle 45\n", 4, '"up": up is parallel'),
    ("v\nfrom 1 2 3\nat 1 2 3\nup 0 0 1\nangle 45\n", 3, '"at": position and look_at coincide'),
    ("v\nfrom 0 -10 0\nat 0 0 0\nup 0 0 1\nangle 0\n", 5, '"angle" expects degrees in (0, 180)'),
    (HEAD.replace("45", "179"), 5, '"angle" 179 at 512 rows (a field of view of 179.001953'),
    (HEAD + "resolution 0 100\n", 6, '"resolution" width: expected an integer in [1, 16384]'),
    (HEAD + "resolution 100 20000\n", 6, "height: expected an integer in [1, 16384]"),
    (HEAD + "resolution 2.5 2\n", 6, '"resolution" expects 2 integers, got 2.5 2'),
    (HEAD + "resolution 10 1\n", 6, "a height of at least 2 rows"),
]


@pytest.mark.parametrize(("text", "line", "fragment"), ERRORS)
def test05_errors_name_file_and_line(nff, text, line, fragment):
    p = nff(text, "bad.nff")
    msg = _error(p)
    assert msg.startswith(f"{p}: line {line}: "), msg
    assert fragment in msg, msg
    assert "\n" not in msg
    if fragment.endswith("got 12"):  # nothing about the end of the file after it
        assert msg.endswith(fragment), msg


def test05b_line_endings_and_byte_order_mark(tmp_path):
    """CR LF and old Mac CR-only line endings read like LF (a comment ends at its CR;
    errors name the right line), and a UTF-8 byte-order mark is not a token."""
    text = HEAD + "# a comment\ns 0 0 0 1\ns 2 0 0 1\n"
    want = load_nff(_write(tmp_path / "lf.nff", text.encode()))
    for name, data in (
        ("crlf.nff", text.replace("\n", "\r\n").encode()),
        ("cr.nff", text.replace("\n", "\r").encode()),
        ("bom.nff", b"\xef\xbb\xbf" + text.encode()),
    ):
        got = load_nff(_write(tmp_path / name, data))
        c, c0 = got.objects[0].params["centers"], want.objects[0].params["centers"]
        assert np.array_equal(c, c0) and len(c) == 2, name
    bad = _write(tmp_path / "bad.nff", (HEAD + "s 0 0 0\n").replace("\n", "\r").encode())
    assert _error(bad).startswith(f"{bad}: line 6: ")


def _write(p, data: bytes):
    p.write_bytes(data)
    return p


def test06_errors_without_a_line(nff, tmp_path):
    assert _error(nff("")).endswith("no entities: expected NFF (v, b, l, f, c, s, p, pp)")
    assert _error(nff("# only a comment\n")).endswith(
        "no entities: expected NFF (v, b, l, f, c, s, p, pp)"
    )
    assert 'no "v" entity' in _error(nff("s 0 0 0 1\n"))
    assert _error(tmp_path / "missing.nff").endswith("missing.nff: file not found")
    assert "is a directory" in _error(tmp_path)


def test06b_loader_errors_are_named_by_line(nff, monkeypatch):
    """An error of the scene loader (validating the dict) names the NFF line of the value,
    never a TOML key: here the loader is made to refuse one sphere of an object."""
    import raytrace.scene.nff as nff_module

    p = nff(HEAD + "f 1 1 1 1 0 0 0 0\ns 0 0 0 1\nf 0 1 0 1 0 0 0 0\ns 1 1 1 1\ns 2 2 2 1\n")

    def refuse(data, path, sha256=""):
        assert [o["name"] for o in data["objects"]] == ["nff0_spheres", "nff1_spheres"]
        raise SceneError(str(path), "objects[1].radii[1]", "refused")

    monkeypatch.setattr(nff_module, "scene_from_dict", refuse)
    assert _error(p) == f'{p}: line 10: "s": refused'


def test07_comments_and_odd_layout(nff):
    # '#' anywhere ends the line; tabs, CRLF, entities split over lines all read the same
    a = load_nff(nff(HEAD + "s 1 2 3 0.5 # s 9 9 9 9\n", "a.nff"))
    b = load_nff(nff(HEAD.replace("\n", "\r\n") + "s\t1 # 7 7\n2\r\n3 0.5#x\n", "b.nff"))
    assert np.array_equal(a.objects[0].params["centers"], b.objects[0].params["centers"])
    assert len(a.objects) == 1


# ---------------------------------------------------------------- triangulation
def _rotation(seed):
    q, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    return q * np.sign(np.linalg.det(q))  # a proper rotation


def _shoelace(xy):
    x, y = xy[:, 0], xy[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _star(n=5, r0=1.0, r1=0.35):
    a = np.arange(2 * n) * math.pi / n
    r = np.where(np.arange(2 * n) % 2 == 0, r0, r1)
    return np.stack([r * np.cos(a), r * np.sin(a)], axis=1)


SHAPES = {
    "L": np.array([[0, 0], [2, 0], [2, 1], [1, 1], [1, 3], [0, 3]], float),
    "star": _star(),
    "dart": np.array([[0, 0], [2, 1], [0, 2], [0.6, 1]], float),  # a concave quad
    "hexagon": np.array([[math.cos(a), math.sin(a)] for a in np.arange(6) * math.pi / 3]),
    "comb": np.array(
        [[0, 0], [5, 0], [5, 2], [4, 2], [4, 1], [3, 1], [3, 2], [2, 2], [2, 1], [1, 1], [1, 2]]
        + [[0, 2]],
        float,
    ),
}


def _check_triangles(verts, tris, normal, area):
    """Triangles cover the area and are all wound like the polygon."""
    p = verts[tris]
    cross = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    assert np.all(cross @ normal > 0)
    assert 0.5 * np.linalg.norm(cross, axis=1).sum() == pytest.approx(area, rel=1e-9)


@pytest.mark.parametrize("shape", sorted(SHAPES))
def test08_polygons_triangulate_by_area_and_winding(shape):
    xy = SHAPES[shape]
    area = _shoelace(xy)
    assert area > 0  # counter-clockwise
    rot = _rotation(len(shape))
    verts = np.column_stack([xy, np.zeros(len(xy))]) @ rot.T + [100.0, -50.0, 7.0]
    tris, poly, crossed = triangulate_polygons(verts, [len(xy)], [0])
    assert len(crossed) == 0
    assert len(tris) == len(xy) - 2 and np.all(poly == 0)
    _check_triangles(verts, tris, rot[:, 2], area)
    # the same polygon listed clockwise faces the other way
    back = verts[::-1].copy()
    tris, _, _ = triangulate_polygons(back, [len(xy)], [0])
    _check_triangles(back, tris, -rot[:, 2], area)


def _gear_faces():
    """The 144-vertex faces of gears-s1.nff, read line by line (one vertex a line)."""
    lines = (SPD / "gears-s1.nff").read_text().splitlines()
    faces = []
    for i, line in enumerate(lines):
        if line.split()[:2] == ["p", "144"]:
            faces.append(np.array([[float(x) for x in s.split()] for s in lines[i + 1 : i + 145]]))
    return faces


def test09_real_gear_face():
    faces = _gear_faces()
    assert len(faces) == 2
    for face in faces:
        normal = newell_normals(face[None])[0]
        q = face - face[0]
        edge = np.roll(q, -1, axis=0) - q
        turns = np.cross(edge, np.roll(edge, -1, axis=0)) @ normal
        assert (turns < 0).any()  # concave: the teeth
        tris, _, crossed = triangulate_polygons(face, [144], [0])
        assert len(crossed) == 0
        assert len(tris) == 142
        _check_triangles(face, tris, normal, np.linalg.norm(normal) / 2)


def test10_many_polygons_at_once_and_degenerate_ones(nff):
    rng = np.random.default_rng(1)
    polys, counts = [], []
    for k in range(60):
        xy = SHAPES[sorted(SHAPES)[k % len(SHAPES)]] * rng.uniform(0.5, 2)
        rot = _rotation(k)
        polys.append(np.column_stack([xy, np.zeros(len(xy))]) @ rot.T + rng.normal(size=3))
        counts.append(len(xy))
    polys.append(np.array([[0, 0, 0], [1, 1, 1], [3, 3, 3.0]]))  # collinear: no area
    counts.append(3)
    polys.append(np.zeros((4, 3)))  # one point
    counts.append(4)
    verts = np.concatenate(polys)
    firsts = np.cumsum(counts) - counts
    tris, poly, crossed = triangulate_polygons(verts, counts, firsts)
    assert len(crossed) == 0
    assert np.all(np.diff(poly) >= 0)
    assert set(poly.tolist()) == set(range(60))  # the two degenerate ones left out
    for k in range(60):
        normal = newell_normals(polys[k][None])[0]
        _check_triangles(verts, tris[poly == k], normal, np.linalg.norm(normal) / 2)
    # in a file: the degenerate polygon is left out, the object keeps the others
    text = HEAD + "p 3 0 0 0 1 1 1 2 2 2\np 3 0 0 0 1 0 0 0 1 0\n"
    s = load_nff(nff(text))
    assert np.array_equal(s.objects[0].params["vertices"], [[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    assert load_nff(nff(HEAD + "p 3 0 0 0 1 1 1 2 2 2\n")).objects == []


# ------------------------------------------------------------------------- cones
CONES = [
    # base, apex, base radius, apex radius
    ([0, 0, 0], [0, 0, 1], 1.0, 1.0),  # cylinder
    ([1, 2, 3], [2, 0, 5], 0.7, 0.2),  # frustum
    ([0, 0, 0], [3, 0, 0], 0.5, 0.0),  # true cone, tip at the apex
    ([0, 0, 0], [0, -2, 0], 0.0, 0.8),  # tip at the base
    ([5, 5, 5], [5, 5, 9], -1.0, -0.5),  # inside visible
    ([0, 0, 0], [0, 0, 1e-6], 2e3, 1e3),  # short and wide
]


def _frame(b, a):
    w = (np.asarray(a, float) - b) / np.linalg.norm(np.subtract(a, b))
    return w, np.linalg.norm(np.subtract(a, b))


@pytest.mark.parametrize("tol", [None, 1e-2, 1e-5])
def test11_cone_mesh_on_the_surface(tol):
    base, apex, rb, ra = (np.array(x, float) for x in zip(*CONES))
    V, F, N = cone_mesh(base, apex, rb, ra, tolerance=tol)
    rmax = np.maximum(abs(rb), abs(ra))
    k = segments(rmax, 1e-3 * rmax if tol is None else tol)
    assert len(V) == len(N) == 2 * k.sum()
    assert len(F) == sum(k[i] * (2 - (rb[i] == 0) - (ra[i] == 0)) for i in range(len(k)))
    assert np.allclose(np.linalg.norm(N, axis=1), 1)
    start = np.concatenate([[0], np.cumsum(2 * k)])
    for i in range(len(CONES)):
        v, n = V[start[i] : start[i + 1]], N[start[i] : start[i + 1]]
        w, h = _frame(base[i], apex[i])
        t = (v - base[i]) @ w
        radial = v - base[i] - t[:, None] * w
        dist = np.linalg.norm(radial, axis=1)
        ki = k[i]
        assert np.allclose(t[:ki], 0, atol=1e-9 * h) and np.allclose(t[ki:], h)
        assert np.allclose(dist[:ki], abs(rb[i])) and np.allclose(dist[ki:], abs(ra[i]))
        # the normal is perpendicular to the surface line at its angle, and outwards
        # (inwards for negative radii); its direction around the axis gives the angle
        sign = -1 if rb[i] < 0 else 1
        around = sign * (n - (n @ w)[:, None] * w)
        rho = around / np.linalg.norm(around, axis=1, keepdims=True)
        line = (apex[i] + abs(ra[i]) * rho) - (base[i] + abs(rb[i]) * rho)
        assert np.allclose(np.einsum("ij,ij->i", n, line), 0, atol=1e-9 * np.linalg.norm(line))
        assert np.allclose(np.einsum("ij,ij->i", rho, n) * sign > 0, True)
        # each ring's chords stay within the tolerance of the circle
        for ring, r in ((slice(0, ki), rb[i]), (slice(ki, 2 * ki), ra[i])):
            if r == 0:
                continue
            p = radial[ring]
            mid = 0.5 * (p + np.roll(p, -1, axis=0))
            err = abs(r) - np.linalg.norm(mid, axis=1)
            limit = 1e-3 * rmax[i] if tol is None else tol
            if ki < MAX_SEGMENTS:  # (at the most segments the tolerance may not be met)
                assert err.max() <= limit * (1 + 1e-9)
    # winding: cross(p1 - p0, p2 - p0) points the way the normals do
    p = V[F]
    cross = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    assert np.all(np.einsum("ij,ij->i", cross, N[F].sum(axis=1)) > 0)


def test12_segments_rule():
    r = np.array([1.0, 1.0, 1.0, 1.0, 3.0, 1e12])
    tol = np.array([1e-3, 1e-6, 10.0, 1e-12, 3e-3, 1e-3])
    k = segments(r, tol)
    assert k[0] == 71 and k[4] == 71  # the default 1/1000 of the radius
    assert k[2] == MIN_SEGMENTS and k[3] == MAX_SEGMENTS and k[5] == MAX_SEGMENTS
    chord = r * (1 - np.cos(np.pi / k))
    inner = (k > MIN_SEGMENTS) & (k < MAX_SEGMENTS)
    assert np.all(chord[inner] <= tol[inner] * (1 + 1e-12))
    prev = r * (1 - np.cos(np.pi / (k - 1)))
    assert np.all(prev[inner] > tol[inner])  # the smallest such k
    # many random ones: smallest k with the chord error within the tolerance
    rng = np.random.default_rng(3)
    r = 10 ** rng.uniform(-3, 3, 2000)
    tol = r * 10 ** rng.uniform(-6, -1, 2000)
    k = segments(r, tol)
    ok = (k > MIN_SEGMENTS) & (k < MAX_SEGMENTS)
    assert ok.sum() > 1000 and (k == MAX_SEGMENTS).any()
    assert np.all((2 * r * np.sin(np.pi / (2 * k)) ** 2 <= tol)[k < MAX_SEGMENTS])
    assert np.all(2 * r[ok] * np.sin(np.pi / (2 * (k[ok] - 1))) ** 2 > tol[ok])


def test13_negative_radii_flip_normals_and_winding():
    b, a = np.array([[1.0, 2, 3]]), np.array([[0.0, 1, 5]])
    V, F, N = cone_mesh(b, a, [0.8], [0.3])
    Vi, Fi, Ni = cone_mesh(b, a, [-0.8], [-0.3])
    assert np.array_equal(V, Vi) and np.allclose(Ni, -N)
    assert np.array_equal(Fi, F[:, [0, 2, 1]])
    Vt, Ft, Nt = cone_mesh(b, a, [-0.8], [0.0])  # a true cone seen from inside
    Vp, Fp, Np = cone_mesh(b, a, [0.8], [0.0])
    assert np.allclose(Nt, -Np) and np.array_equal(Ft, Fp[:, [0, 2, 1]])


# ------------------------------------------------------------------- SPD files
def _count_entities(path):
    """Entity counts by the first word of each line (every SPD file starts its entities
    on a line of their own)."""
    counts: dict = {}
    for line in path.read_text().splitlines():
        w = line.split()[:1]
        if w:
            counts[w[0]] = counts.get(w[0], 0) + 1
    return counts


@pytest.mark.parametrize("path", SPD_FILES, ids=lambda p: p.name)
def test14_every_spd_file_loads(path):
    s = load_nff(path)
    want = _count_entities(path)
    got: dict = {}
    for o in s.objects:
        kind = {"spheres": "s", "cones": "c"}.get(o.type) or (
            "pp" if o.params["normals"] is not None else "p"
        )
        n = len(o.params["centers"] if kind == "s" else o.params["base"] if kind == "c" else [])
        if kind in ("p", "pp"):
            # polygons: count distinct polygons by their triangles' first vertices
            n = len(np.unique(o.params["indices"][:, 0]))
        got[kind] = got.get(kind, 0) + n
    for kind in ("s", "c"):
        assert got.get(kind, 0) == want.get(kind, 0), kind
    assert len(s.lights) == want.get("l", 0)
    assert 1 <= len(s.materials) <= want.get("f", 0) + 1
    assert (s.render.width, s.render.height, s.render.max_depth) == (512, 512, 4)
    assert s.render.background == pytest.approx((0.078, 0.361, 0.753))


def test15_spd_totals():
    gears = load_nff(SPD / "gears-s1.nff")
    # every polygon is covered: the triangles' area equals the polygons' (Newell) area
    text = (SPD / "gears-s1.nff").read_text().split()
    total, i = 0.0, 0
    while i < len(text):
        if text[i] == "p":
            n = int(text[i + 1])
            q = np.array(text[i + 2 : i + 2 + 3 * n], float).reshape(n, 3)
            total += np.linalg.norm(newell_normals(q[None])[0]) / 2
            i += 2 + 3 * n
        else:
            i += 1
    area = 0.0
    for o in gears.objects:
        p = o.params["vertices"][o.params["indices"]]
        area += 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1).sum()
    assert area == pytest.approx(total, rel=1e-9)
    teapot = load_nff(SPD / "teapot-s2.nff", twosided_patches=True)
    patches = [o for o in teapot.objects if o.params["normals"] is not None]
    assert len(patches) == 1 and teapot.materials[patches[0].material].twosided
    assert (
        sum(len(o.params["indices"]) for o in patches)
        == _count_entities(SPD / "teapot-s2.nff")["pp"]
    )


# ------------------------------------------------------------ bulk TOML types
SCENE = """\
[camera]
position = [0, 0, 5]
look_at = [0, 0, 0]
[materials.m]
diffuse = 0.5
[[objects]]
material = "m"
"""


def _bulk(write_scene, body):
    return load_scene(write_scene(SCENE + body))


def test16_bulk_types_accept(write_scene):
    s = _bulk(
        write_scene,
        'type = "spheres"\ncenters = [[0, 0, 0], [1.5, 2, 3]]\nradii = [1, -0.5]\n',
    )
    o = s.objects[0]
    assert o.shading == "phong"  # exact spheres: "flat" or "gouraud" would tessellate them
    assert o.params["centers"].dtype == np.float64 and o.params["centers"].shape == (2, 3)
    assert np.array_equal(o.params["radii"], [1, -0.5])
    s = _bulk(
        write_scene,
        'type = "triangles"\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]\n'
        "indices = [[0, 1, 2], [1, 3, 2]]\nnormals = [[0, 0, 2], [0, 0, 1], [0, 1e-200, 1e-200], "
        "[0, 0, 1]]\n",
    )
    p = s.objects[0].params
    assert p["indices"].dtype == np.int64 and s.objects[0].shading == "flat"
    assert np.allclose(p["normals"], [[0, 0, 1], [0, 0, 1], [0, 2**-0.5, 2**-0.5], [0, 0, 1]])
    s = _bulk(
        write_scene,
        'type = "cones"\nbase = [[0, 0, 0], [1, 1, 1]]\napex = [[0, 0, 1], [1, 1, 3]]\n'
        "base_radius = [1, -1]\napex_radius = [0, -0.5]\ntolerance = 0.01\n",
    )
    o = s.objects[0]
    assert o.shading == "phong" and o.params["tolerance"] == 0.01
    assert set(o.params) == {"base", "apex", "base_radius", "apex_radius", "tolerance"}
    s = _bulk(
        write_scene,
        'type = "spheres"\ncenters = [[0, 0, 0]]\nradii = [1]\ntransform = [{scale = 2}]\n',
    )
    assert np.allclose(s.objects[0].transform[:3, :3], 2 * np.eye(3))


BAD_BULK = [
    # (object body, key in the message, fragment)
    ('type = "spheres"\ncenters = [[0, 0]]\nradii = [1]', "objects[0].centers[0]", "[x, y, z]"),
    (
        'type = "spheres"\ncenters = [[0, 0, 0], [0, nan, 0]]\nradii = [1, 1]',
        "objects[0].centers[1]",
        "finite numbers",
    ),
    (
        'type = "spheres"\ncenters = [[0, 0, 0], [0, 2e12, 0]]\nradii = [1, 1]',
        "objects[0].centers[1]",
        "|x| <= 1e+12",
    ),
    (
        'type = "spheres"\ncenters = [[0, 0, 0], [0, true, 0]]\nradii = [1, 1]',
        "objects[0].centers[1]",
        "element 1 is not a number",
    ),
    (
        'type = "spheres"\ncenters = [[0, 0, 0], [0, "1", 0]]\nradii = [1, 1]',
        "objects[0].centers[1]",
        "not a number",
    ),
    (
        'type = "spheres"\ncenters = [[0, 0, 0], [0, [1], 0]]\nradii = [1, 1]',
        "objects[0].centers[1]",
        "not a number",
    ),
    ('type = "spheres"\ncenters = [[0, 0, 0]]\nradii = [0]', "objects[0].radii[0]", "non-zero"),
    ('type = "spheres"\ncenters = [[0, 0, 0]]\nradii = [1, 2]', "objects[0].radii", "expected 1"),
    ('type = "spheres"\ncenters = []\nradii = []', "objects[0].centers", "at least one"),
    ('type = "spheres"\ncenters = 3\nradii = [1]', "objects[0].centers", "expected a list"),
    (
        'type = "spheres"\ncenters = [[0, 0, 0]]\nradii = [1]\ntransform = [{scale = [1, 2, 1]}]',
        "objects[0].transform",
        "uniform positive scales",
    ),
    (
        'type = "triangles"\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\nindices = [[0, 1, 3]]',
        "objects[0].indices[0]",
        "in [0, 3)",
    ),
    (
        'type = "triangles"\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\nindices = [[0, 1, -1]]',
        "objects[0].indices[0]",
        "in [0, 3)",
    ),
    (
        'type = "triangles"\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n'
        "indices = [[0, 1, 2], [0, 1.0, 2]]",
        "objects[0].indices[1]",
        "element 1 is not an integer",
    ),
    (
        'type = "triangles"\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n'
        "indices = [[0, 1, 99999999999999999999]]",
        "objects[0].indices[0]",
        "out of range",
    ),
    (
        'type = "triangles"\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n'
        "indices = [[0, 1, 2]]\nnormals = [[0, 0, 1], [0, 0, 0], [0, 0, 1]]",
        "objects[0].normals[1]",
        "non-zero vector",
    ),
    (
        'type = "triangles"\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n'
        "indices = [[0, 1, 2]]\nnormals = [[0, 0, 1]]",
        "objects[0].normals",
        "expected 3 normals",
    ),
    (
        'type = "triangles"\nvertices = [[0, 0, 0]]\nindices = [[0, 0, 0]]\nnorms = 1',
        "objects[0].norms",
        "unknown key",
    ),
    (
        'type = "cones"\nbase = [[0, 0, 0]]\napex = [[0, 0, 1]]\nbase_radius = [1]\n'
        "apex_radius = [-1]",
        "objects[0].apex_radius[0]",
        "radii of one sign",
    ),
    (
        'type = "cones"\nbase = [[0, 0, 0]]\napex = [[0, 0, 1]]\nbase_radius = [0]\n'
        "apex_radius = [0]",
        "objects[0].base_radius[0]",
        "not both 0",
    ),
    (
        'type = "cones"\nbase = [[0, 0, 0], [1, 1, 1]]\napex = [[0, 0, 1], [1, 1, 1]]\n'
        "base_radius = [1, 1]\napex_radius = [1, 1]",
        "objects[0].apex[1]",
        "different from the base",
    ),
    (
        'type = "cones"\nbase = [[0, 0, 0]]\napex = [[0, 0, 1]]\nbase_radius = [1]\n'
        "apex_radius = [1]\ntolerance = 0",
        "objects[0].tolerance",
        "> 0.0",
    ),
]


@pytest.mark.parametrize(("body", "key", "fragment"), BAD_BULK)
def test17_bulk_types_reject(write_scene, body, key, fragment):
    p = write_scene(SCENE + body + "\n")
    with pytest.raises(SceneError) as e:
        load_scene(p)
    msg = str(e.value)
    assert msg.startswith(f"{p}: {key}: "), msg
    assert fragment in msg, msg


def _dict(obj):
    return {
        "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
        "materials": {"m": {"diffuse": 0.5}},
        "objects": [{"material": "m", **obj}],
    }


def test18_bulk_arrays_vectorised(tmp_path):
    n = 10**6
    rng = np.random.default_rng(0)
    centers = rng.uniform(-100, 100, (n, 3))
    radii = rng.uniform(0.1, 1, n)
    t = time.perf_counter()
    s = scene_from_dict(_dict({"type": "spheres", "centers": centers, "radii": radii}), "x.toml")
    took = time.perf_counter() - t
    assert np.array_equal(s.objects[0].params["centers"], centers)
    assert took < 1.0, took  # well under a second where the machine is not shared
    bad = centers.copy()
    bad[17, 1] = np.nan
    with pytest.raises(SceneError, match=r"^x.toml: objects\[0\]\.centers\[17\]: expected"):
        scene_from_dict(_dict({"type": "spheres", "centers": bad, "radii": radii}), "x.toml")
    with pytest.raises(SceneError, match=r"objects\[0\]\.centers: expected an array of shape"):
        scene_from_dict(_dict({"type": "spheres", "centers": radii, "radii": radii}), "x.toml")
    with pytest.raises(SceneError, match=r"objects\[0\]\.indices: expected an array of integers"):
        tri = {"type": "triangles", "vertices": centers[:3], "indices": np.zeros((1, 3))}
        scene_from_dict(_dict(tri), "x.toml")
    # lists (as TOML gives them) of a million numbers: the bulk parser alone (the
    # loader's walk over all values for their nesting depth is not timed here)
    obj = {"centers": centers[: n // 3].tolist(), "radii": [1.0] * (n // 3)}
    t = time.perf_counter()
    params = BULK_OBJECTS["spheres"][1](Table("x.toml", obj, "objects[0]"), tmp_path)
    assert time.perf_counter() - t < 1.0
    assert np.array_equal(params["centers"], centers[: n // 3])


# ----------------------------------------------------------------------- convert
def _same(a, b, where="scene"):
    """Every field and array of two scene models equal."""
    if dataclasses.is_dataclass(a):
        assert type(a) is type(b), where
        for f in dataclasses.fields(a):
            if where == "scene" and f.name in ("path", "sha256"):
                continue
            _same(getattr(a, f.name), getattr(b, f.name), f"{where}.{f.name}")
    elif isinstance(a, dict):
        assert list(a) == list(b), where
        for k in a:
            _same(a[k], b[k], f"{where}[{k!r}]")
    elif isinstance(a, list | tuple):
        assert type(a) is type(b) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            _same(x, y, f"{where}[{i}]")
    elif isinstance(a, np.ndarray):
        assert isinstance(b, np.ndarray) and a.dtype == b.dtype, where
        assert np.array_equal(a, b), where
    else:
        assert type(a) is type(b) and a == b, (where, a, b)


@pytest.mark.parametrize(
    ("name", "extra"),
    [("rings-s1.nff", []), ("teapot-s1.nff", ["--twosided-patches"]), ("gears-s1.nff", [])],
)
def test19_convert_round_trip(tmp_path, capsys, name, extra):
    out = tmp_path / (name[:-4] + ".toml")
    assert main(["convert", str(SPD / name), "-o", str(out), *extra]) == 0
    printed = capsys.readouterr().out
    assert printed.startswith(f"{SPD / name} -> {out}: ")
    text = out.read_text()
    assert text.startswith(f"# Converted from {name} by raytrace convert")
    nff_scene = load_nff(SPD / name, twosided_patches=bool(extra))
    _same(load_scene(out), nff_scene)


def test20_convert_refuses(tmp_path, capsys, nff):
    src = str(SPD / "tetra-s1.nff")
    for argv, fragment in [
        (["convert", src, "-o", str(tmp_path / "x.exr")], "expected a .toml file name"),
        (["convert", str(SCENES / "whitted.toml"), "-o", str(tmp_path / "y.toml")], "NFF"),
        (["convert", str(tmp_path / "none.nff"), "-o", str(tmp_path / "z.toml")], "not found"),
        (["convert", str(nff(HEAD + "s 1 2\n")), "-o", str(tmp_path / "w.toml")], "line 6"),
        (["convert", src, "-o", str(tmp_path / "no" / "w.toml")], "does not exist"),
    ]:
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert fragment in err and err.count("\n") == 1, err
    assert not list(tmp_path.glob("*.toml"))
    # an existing scene (one the user may have edited) is replaced only with --force
    out = tmp_path / "kept.toml"
    out.write_text("# edited by hand\n")
    assert main(["convert", src, "-o", str(out)]) == 2
    assert "exists; use --force" in capsys.readouterr().err
    assert out.read_text() == "# edited by hand\n"
    assert main(["convert", src, "-o", str(out), "--force"]) == 0
    assert "Converted from tetra-s1.nff" in out.read_text()


# ------------------------------------------------------------------------- speed
def _synthetic(path, n, seed=0):
    """n primitives: spheres, triangles, quads and cones under a few materials."""
    rng = np.random.default_rng(seed)
    parts = [HEAD, "l 1 2 3\nl 4 5 6 1 0.5 0.5\n"]
    k = n // 4
    v = rng.uniform(-10, 10, (k, 12)).round(4)
    for i, chunk in enumerate(np.array_split(np.arange(k), 4)):
        parts.append(f"f {i / 4:g} 0.5 0.5 0.8 0.2 10 0 0\n")
        for j in chunk.tolist():
            x = v[j]
            parts.append(
                f"s {x[0]:g} {x[1]:g} {x[2]:g} 0.5\n"
                f"c {x[0]:g} {x[1]:g} {x[2]:g} 0.2 {x[3]:g} {x[4]:g} {x[5]:g} 0.1\n"
                f"p 3\n{x[0]:g} {x[1]:g} {x[2]:g}\n{x[3]:g} {x[4]:g} {x[5]:g}\n"
                f"{x[6]:g} {x[7]:g} {x[8]:g}\n"
                f"p 4\n0 0 {x[9]:g}\n1 0 {x[9]:g}\n1 1 {x[9]:g}\n0 1 {x[9]:g}\n"
            )
    path.write_text("".join(parts))
    return path


def _best(f, repeat=3):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def test21_speed_is_linear(tmp_path):
    small = _synthetic(tmp_path / "small.nff", 4_000)
    big = _synthetic(tmp_path / "big.nff", 40_000)  # about 100,000 lines
    assert big.read_text().count("\n") > 100_000
    t_small = _best(lambda: load_nff(small))
    t_big = _best(lambda: load_nff(big), 2)
    assert t_big < 1.0, t_big
    assert t_big / 40_000 < 3 * t_small / 4_000, (t_small, t_big)
    assert _best(lambda: load_nff(SPD / "balls.nff")) < 0.1


# ----------------------------------------------------------------------------- exact cones
def _cone_scene(cones, camera, width=41, height=41):
    from raytrace.scene import scene_from_dict

    return scene_from_dict(
        {
            "render": {
                "width": width,
                "height": height,
                "spp": 1,
                "jitter": False,
                "max_depth": 0,
                "ambient": 1.0,
            },  # fmt: skip
            "camera": camera,
            "materials": {"m": {"diffuse": 0.5}},
            "objects": [{"type": "cones", "material": "m", **cones}],
        },
        "cones.toml",
    )


def test_cones_are_exact_in_the_tracer():
    """An untransformed cones object is Embree's exact cone curve: side-on and orthographic,
    a pixel is covered exactly where its centre lies within the frustum's outline, and the
    normal AOV is the analytic one (radial, tilted by the slope) at every covered pixel."""
    from raytrace import geometry
    from raytrace.renderer import render

    r0, r1, h = 0.8, 0.3, 2.0
    cam = {"type": "orthographic", "position": [0, 0, 10], "look_at": [0, 0, 0],
           "view_height": 4.0}  # fmt: skip
    sc = _cone_scene({"base": [[0, -1, 0]], "apex": [[0, 1, 0]], "base_radius": [r0],
                      "apex_radius": [r1]}, cam)  # fmt: skip
    assert geometry.build(sc).kind[0] == geometry.KIND_CONE
    res = render(sc)
    n = 41
    c = (np.arange(n) + 0.5) / n * 4.0 - 2.0  # pixel centres, world units
    x, y = np.meshgrid(c, -c)  # row 0 is the top
    radius = r0 + (y + 1.0) / h * (r1 - r0)
    inside = (np.abs(y) < 1.0) & (np.abs(x) < radius)
    edge = np.abs(np.abs(x) - radius) < 1e-6
    covered = res.aovs["alpha"] > 0
    assert np.array_equal(covered[~edge], inside[~edge])
    z = np.sqrt(np.maximum(radius**2 - x**2, 0.0))
    k = (r0 - r1) / h
    normal = np.stack([x / radius, np.full_like(x, k), z / radius], axis=-1)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    sel = inside & ~edge & (z > 1e-3)
    assert np.max(np.abs(res.aovs["N"][sel] - normal[sel])) < 1e-4


def test_cones_inside_visible_and_tessellated_under_shear():
    """Negative radii: the camera inside sees the inner wall, its normals pointing at the
    axis; a non-uniform transform makes the cones triangles (still correct, not exact)."""
    from raytrace import geometry
    from raytrace.renderer import render

    cam = {"type": "perspective", "position": [0, 0, 0], "look_at": [1, 0, 0], "fov": 30}
    sc = _cone_scene({"base": [[0, -5, 0]], "apex": [[0, 5, 0]], "base_radius": [-2.0],
                      "apex_radius": [-2.0]}, cam, width=9, height=9)  # fmt: skip
    res = render(sc)
    assert np.all(res.aovs["alpha"] == 1)
    centre = res.aovs["N"][4, 4]
    assert np.allclose(centre, [-1, 0, 0], atol=1e-4)  # facing the eye, towards the axis
    assert np.all(res.image > 0)  # lit (ambient), not the black back of a one-sided wall
    d = {"base": [[0, -1, 0]], "apex": [[0, 1, 0]], "base_radius": [0.5], "apex_radius": [0.5],
         "transform": [{"scale": [1.0, 2.0, 1.0]}]}  # fmt: skip
    cam2 = {"type": "orthographic", "position": [0, 0, 10], "look_at": [0, 0, 0],
            "view_height": 6.0}  # fmt: skip
    g = geometry.build(_cone_scene(d, cam2))
    assert g.kind[0] == geometry.KIND_MESH
    assert np.abs(g.vertices[:, 1]).max() == pytest.approx(2.0)


@pytest.mark.parametrize("axis", [0.5, 1e-3, 1e-5, 1e-7, 1e-200])
def test_nearly_flat_cones_are_tessellated_and_seen(axis):
    """A cone whose axis is far shorter than its radii is an annulus: Embree's float32
    cone curve loses it (0.0007 of the image left of 0.027 at axis 1e-6), so such cones
    are triangles instead.  Orthographic along -z onto a tilted annulus (radii 1 and 0.5):
    a pixel is covered exactly where its ray meets the annulus' plane between the radii
    (pixels within 0.01 of a rim left out: the tessellation's chords), for every axis
    length; cones that are not flat stay exact."""
    from raytrace import geometry
    from raytrace.renderer import render

    tilt = math.radians(70)
    n = np.array([0.0, math.sin(tilt), math.cos(tilt)])
    cam = {"type": "orthographic", "position": [0, 0, 10], "look_at": [0, 0, 0],
           "view_height": 2.4}  # fmt: skip
    sc = _cone_scene({"base": [[0, 0, 0]], "apex": [(axis * n).tolist()], "base_radius": [1.0],
                      "apex_radius": [0.5]}, cam, width=61, height=61)  # fmt: skip
    kind = geometry.build(sc).kind[0]
    assert kind == (geometry.KIND_CONE if axis >= 1e-3 else geometry.KIND_MESH)
    covered = render(sc).aovs["alpha"] > 0
    c = (np.arange(61) + 0.5) / 61 * 2.4 - 1.2
    x, y = np.meshgrid(c, -c)
    z = -(n[0] * x + n[1] * y) / n[2]  # where the ray down the pixel meets the plane
    rho = np.sqrt(x * x + y * y + z * z)
    inside = (rho > 0.5) & (rho < 1.0)
    rim = (np.abs(rho - 0.5) < 0.01 + axis) | (np.abs(rho - 1.0) < 0.01 + axis)
    if axis == 0.5:  # a real frustum: only check that it is there
        assert covered.sum() > 0.5 * inside.sum()
        return
    assert np.array_equal(covered[~rim], inside[~rim])


def test_nff_splits_nearly_flat_and_very_long_cones_from_exact_ones(nff):
    from raytrace import geometry

    sc = load_nff(
        nff(
            HEAD + "f 1 1 1 1 0 0 0 0\nc 0 0 0 1 0 0 2 0.5\nc 0 0 3 1 0 0 3.000001 0.5\n"
            "c 0 0 10 1 0 0 190 1\nc 0 0 200 1 0 0 411 1\n"
        )
    )
    g = geometry.build(sc)
    kinds = {o.name: int(k) for o, k in zip(sc.objects, g.kind)}
    # nearly flat (axis 1e-6) and very long (axis 211 > 200 radii) cones are tessellated,
    # one 180 radii long stays exact
    assert kinds == {"nff0_cones": geometry.KIND_CONE,
                     "nff0_tessellated_cones": geometry.KIND_MESH}  # fmt: skip
    assert len(sc.objects[0].params["base"]) == 2 and len(sc.objects[1].params["base"]) == 2


BOWTIE = "p 4\n-1 0 -1\n1 0 1\n1 0 -1\n-1 0 1\n"  # its two lobes cancel: signed area 0
STAR = "p 5\n" + "".join(
    f"{math.cos(a):.6f} 0 {math.sin(a):.6f}\n"
    for a in (math.pi / 2 + 4 * math.pi * k / 5 for k in range(5))
)  # a pentagram: every turn one way, twice around


def test_self_crossing_polygons_are_named_not_dropped_silently(nff, capsys):
    """NFF polygons are simple and counter-clockwise; one whose edges cross gets a
    warning naming its line: a symmetric bow tie (no signed area) is left out, a
    pentagram (turns all one way, yet twice around: no fan) is cut by ear clipping.  A
    simple polygon (the square after them) gets no warning."""
    square = "p 4\n0 0 5\n1 0 5\n1 0 6\n0 0 6\n"
    sc = load_nff(nff(HEAD + "f 1 1 1 1 0 0 0 0\n" + BOWTIE + square))
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert err[0].endswith(
        'scene.nff: line 7: warning: "p" polygon of 4 vertices whose edges cross (NFF '
        "polygons are simple, counter-clockwise from the front): left out (its signed area is 0)"
    )
    assert len(sc.objects) == 1 and len(sc.objects[0].params["indices"]) == 2  # the square
    sc = load_nff(nff(HEAD + "f 1 1 1 1 0 0 0 0\n" + square + STAR, name="star.nff"))
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "line 12: warning" in err[0] and "cut by ear clipping" in err[0]
    load_nff(nff(HEAD + "f 1 1 1 1 0 0 0 0\n" + square, name="plain.nff"))
    assert capsys.readouterr().err == ""


def test_a_large_polygon_winding_round_twice_is_left_out_not_cut(nff, capsys):
    """A star of 2,001 points winding twice round (a 100 kB file) is left out with a
    warning (ear clipping it took 5.6 s, and 310 s at 8,001 points: ~n^3); the same
    points once round, a simple concave polygon, are cut.  The crossing test, done in
    blocks of edges (memory n x block, not n^2), gives the same answer whatever the
    block."""
    from raytrace.geometry.polygons import EARCUT_CROSSING, edges_cross

    n = 2001
    assert n > EARCUT_CROSSING
    k = np.arange(n)
    r = np.where(k % 2 == 0, 1.0, 0.9)

    def polygon(winds):
        a = 2 * math.pi * winds * k / n
        return f"p {n}\n" + "".join(f"{x:.9f} 0 {z:.9f}\n" for x, z in
                                   zip(r * np.cos(a), -r * np.sin(a)))  # fmt: skip

    sc = load_nff(nff(HEAD + "f 1 1 1 1 0 0 0 0\n" + polygon(2)))
    err = capsys.readouterr().err
    assert "line 7: warning" in err and f"polygon of {n} vertices whose edges cross" in err
    assert "left out (its edges do not turn round exactly once" in err and sc.objects == []
    sc = load_nff(nff(HEAD + "f 1 1 1 1 0 0 0 0\n" + polygon(1), name="once.nff"))
    assert capsys.readouterr().err == "" and len(sc.objects[0].params["indices"]) == n - 2
    rng = np.random.default_rng(3)
    for m in (5, 40, 300):
        uv = rng.normal(size=(m, 2))
        ring = np.stack(
            [np.cos(2 * np.pi * np.arange(m) / m), np.sin(2 * np.pi * np.arange(m) / m)], 1
        )
        for shape in (uv, ring):
            assert len({edges_cross(shape, block=b) for b in (1, 7, 64, 10**6)}) == 1
        assert edges_cross(uv) or m == 5  # 40 or 300 random points: surely crossing
        assert not edges_cross(ring)


def test_triangulation_reports_crossing_polygons():
    bow = np.array([[-1, 0, -1], [1, 0, 1], [1, 0, -1], [-1, 0, 1.0]])
    star = np.array([[float(x) for x in line.split()] for line in STAR.splitlines()[1:]])
    tilted = np.array([[-1, -1, 0], [1, 1, 0], [1, -1, 0], [-1, 2, 0.0]])  # lobes unequal
    square = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.0]])
    polys = [square, bow, star, tilted, square]
    counts = [len(p) for p in polys]
    firsts = np.cumsum(counts) - counts
    tris, poly, crossed = triangulate_polygons(np.concatenate(polys), counts, firsts)
    assert crossed.tolist() == [1, 2, 3]
    assert 1 not in poly and {0, 2, 3, 4} <= set(poly.tolist())


def test_a_convex_polygon_with_collinear_vertices_is_fanned():
    """A rectangle whose sides are cut into many edges (collinear vertices: no turn) was
    not "convex" (every turn had to be > 0) and went to ear clipping: 0.38 s at 30,000
    vertices, 33 s at 300,000.  It is fanned now, without the fan triangles of no area,
    and the triangles cover it exactly.  Control: a polygon with a notch is not fanned,
    but cut as before."""
    from raytrace.geometry.polygons import triangulate_polygons

    def area(v, t):
        d1, d2 = v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]]
        return 0.5 * np.cross(d1, d2)[:, 2]

    for k in (1, 7, 2500):  # vertices per side
        s = np.arange(k) / k
        side = [np.stack([s, 0 * s], 1), np.stack([1 + 0 * s, s], 1),
                np.stack([1 - s, 1 + 0 * s], 1), np.stack([0 * s, 1 - s], 1)]  # fmt: skip
        for start in (0, k // 2):  # the fan's apex a corner, or mid-side
            v = np.roll(np.concatenate(side), -start, axis=0) * [2.0, 3.0]
            v = np.concatenate([v, np.zeros((len(v), 1))], axis=1)
            tris, polys, crossed = triangulate_polygons(v, [len(v)], [0])
            a = area(v, tris)
            assert len(crossed) == 0 and np.all(polys == 0)
            assert a.min() > 0 and abs(a.sum() - 6.0) < 1e-12, (k, start)
            assert np.all(tris[:, 0] == 0)  # a fan from the first vertex
            if start == 0:  # the corner's own two sides give no triangles
                assert len(tris) == len(v) - 2 - 2 * (k - 1)
    # the control: a notch (concave) is not fanned (a fan from v0 has a triangle turning
    # the other way here), but cut by ear clipping into triangles that all turn one way
    notch = np.array([[0, 0, 0], [2, 0, 0], [2, 2, 0], [1, 0.5, 0], [0, 2, 0]], float)
    fan = np.array([[0, 1, 2], [0, 2, 3], [0, 3, 4]])
    assert area(notch, fan).min() < 0
    tris, _, _ = triangulate_polygons(notch, [5], [0])
    a = area(notch, tris)
    assert a.min() > 0 and abs(a.sum() - 2.5) < 1e-12
