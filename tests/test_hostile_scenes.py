"""Hostile scene files: each must end as one SceneError line naming the file and the key
(never a traceback, never a non-finite number in the geometry).  One test per input found
by probing (tests/fuzz keeps them fixed at random)."""

from __future__ import annotations

import math
import re
import struct
from pathlib import Path

import numpy as np
import pytest

from raytrace import geometry
from raytrace.errors import SceneError
from raytrace.geometry.limits import COORD_LIMIT
from raytrace.scene import load_scene, scene_from_dict
from raytrace.scene.animate import scene_at

BASE = """
[render]
width = 8
height = 6

[camera]
position = [0, 1, 5]
look_at = [0, 0, 0]

[materials.m]
diffuse = 0.5

[[lights]]
type = "point"
position = [0, 5, 5]
intensity = 10
"""


def box(extra: str = "") -> str:
    return f'\n[[objects]]\ntype = "box"\nmaterial = "m"\n{extra}\n'


def obj(kind: str, extra: str) -> str:
    return f'\n[[objects]]\ntype = "{kind}"\nmaterial = "m"\n{extra}\n'


def build(path):
    """Load and build the geometry: every check a render makes before its kernels."""
    scene = load_scene(path)
    return geometry.build(scene_at(scene, 0))


def expect(path, key: str, fragment: str, build_too: bool = False) -> str:
    with pytest.raises(SceneError) as e:
        build(path) if build_too else load_scene(path)
    msg = str(e.value)
    assert msg.startswith(f"{path}: {key}: " if key else f"{path}: "), msg
    assert fragment in msg, msg
    assert "\n" not in msg and len(msg) < 1500, msg
    return msg


# ----------------------------------------------------------------------- 1. nesting
@pytest.mark.parametrize(
    "value",
    ["[" * 5000 + "]" * 5000, "{a = " * 3000 + "1" + "}" * 3000],
    ids=["arrays-5000-deep", "inline-tables-3000-deep"],
)
def test01_deep_nesting_in_the_toml_parser(write_scene, value):
    expect(write_scene(BASE + f"x = {value}\n"), "", "nesting too deep")


def test01b_deep_nesting_in_the_validator(write_scene, tmp_path):
    deep = 0.5
    for _ in range(40):
        deep = [deep]
    data = {"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]}}
    data["materials"] = {"m": {"diffuse": deep}}
    with pytest.raises(SceneError, match=r"^x\.toml: materials\.m\.diffuse(\[0\])+: nesting"):
        scene_from_dict(data, "x.toml")


# ----------------------------------------------------------------------- 2. build errors
def test02_lathe_tolerance_too_fine_is_a_scene_error(write_scene):
    p = write_scene(BASE + obj("lathe", "profile = [[1, 0], [2, 1], [0.5, 2]]\ntolerance = 1e-8"))
    expect(p, "objects[0].tolerance", "raise the tolerance", build_too=True)


@pytest.mark.parametrize(
    "error",
    [
        ValueError("bad"),
        RuntimeError("did not converge"),
        FloatingPointError("overflow"),
        OverflowError("too big"),
        ZeroDivisionError("x / 0"),
        np.linalg.LinAlgError("Singular matrix"),
        MemoryError(),
    ],
    ids=lambda e: type(e).__name__,
)
def test02b_any_error_while_building_an_object_names_it(write_scene, monkeypatch, error):
    def broken(o):
        raise error

    monkeypatch.setitem(geometry.TESSELLATORS, "disk", broken)
    p = write_scene(BASE + box() + obj("disk", ""))
    expect(p, "objects[1]", str(error) or "out of memory", build_too=True)


# ----------------------------------------------------------------------- 3. paths, weights
@pytest.mark.parametrize("bad", ["nan", "inf", "-inf", "1e13"])
def test03_camera_path_points_must_be_finite_and_bounded(write_scene, bad):
    cam = f"path = {{ points = [[0, 0, 5], [{bad}, 0, 5]] }}\n"
    p = write_scene(BASE.replace("look_at = [0, 0, 0]\n", "look_at = [0, 0, 0]\n" + cam) + box())
    expect(p, "camera.path.points", "finite numbers")


def test03b_object_path_points_must_be_finite(write_scene):
    p = write_scene(BASE + box("path = { points = [[0, 0, 0], [inf, 0, 0]] }"))
    expect(p, "objects[0].path.points", "finite numbers")


@pytest.mark.parametrize("w", ["inf", "nan", "0", "-1", "1e101", "true"])
@pytest.mark.parametrize(
    "kind, keys, key",
    [
        ("lathe", "profile = [[1, 0], [1, 1], [0.5, 2]]\nweights = [1, W, 1]", "weights"),
        (
            "bspline_surface",
            "points = [[[0, 0, 0], [1, 0, 0]], [[0, 1, 0], [1, 1, 0]]]\nweights = [[1, W], [1, 1]]",
            "weights",
        ),
        ("box", "path = { points = [[0, 0, 0], [1, 0, 0]], weights = [1, W] }", "path.weights"),
    ],
)
def test03c_nurbs_weights_are_checked_at_parse_time(write_scene, kind, keys, key, w):
    p = write_scene(BASE + obj(kind, keys.replace("W", w)))
    expect(p, f"objects[0].{key}", "positive finite numbers")


# ----------------------------------------------------------------------- 4. composed transforms
@pytest.mark.parametrize("kind", ["box", "sphere"])
@pytest.mark.parametrize(
    "s, fragment", [("1e-200", "singular"), ("1e200", "overflows"), ("1e-110", "singular")]
)
def test04_the_composed_transform_is_checked(write_scene, kind, s, fragment):
    p = write_scene(BASE + obj(kind, f"transform = [{{scale = {s}}}, {{scale = {s}}}]"))
    expect(p, "objects[0].transform", fragment)


# ----------------------------------------------------------------------- 5. every number finite
LOOK, POS, BOX = "look_at = [0, 0, 0]", "position = [0, 1, 5]", 'type = "box"'
PLANE = "z_vp = -1\nwindow = [-1, 1, -1, 1]"
ROWS = [[f"[{i}, {j}, 0]" for i in range(4)] for j in range(4)]
ROWS[3][3] = "[3, 3, X]"
PATCH = "[" + ", ".join("[" + ", ".join(r) + "]" for r in ROWS) + "]"
NUMERIC_KEYS = [
    # (text in BASE + a box, its replacement with X for the number, the key path)
    ("width = 8", "ambient = X", "render.ambient"),
    ("width = 8", "background = [0, X, 0]", "render.background"),
    (LOOK, "look_at = [0, X, 0]", "camera.look_at"),
    (POS, "position = [X, 1, 5]", "camera.position"),
    (LOOK, LOOK + "\nup = [0, X, 0]", "camera.up"),
    (LOOK, LOOK + "\nfov = X", "camera.fov"),
    (LOOK, LOOK + "\nz_vp = X\nwindow = [-1, 1, -1, 1]", "camera.z_vp"),
    (LOOK, LOOK + "\nz_vp = -1\nwindow = [-1, X, -1, 1]", "camera.window"),
    (LOOK, LOOK + "\nz_prp = X\n" + PLANE, "camera.z_prp"),
    (POS, POS + '\ntype = "orthographic"\nview_height = X', "camera.view_height"),
    (POS, POS + '\ntype = "oblique"\nview_height = 2\nalpha = X', "camera.alpha"),
    (POS, POS + '\ntype = "oblique"\nview_height = 2\nphi = X', "camera.phi"),
    ("diffuse = 0.5", "shininess = X", "materials.m.shininess"),
    ("diffuse = 0.5", "ior = X", "materials.m.ior"),
    ("diffuse = 0.5", "diffuse = {hsv = [X, 1, 1]}", "materials.m.diffuse"),
    ("diffuse = 0.5", "checker = {colors = [1, 0], scale = X}", "materials.m.checker.scale"),
    ("diffuse = 0.5", "checker = {colors = [X, 0]}", "materials.m.checker.colors[0]"),
    ("intensity = 10", "intensity = [X, 1, 1]", "lights[0].intensity"),
    ("position = [0, 5, 5]", "position = [0, X, 5]", "lights[0].position"),
    (BOX, BOX + "\ntransform = [{rotate_y = X}]", "objects[0].transform[0].rotate_y"),
    (BOX, BOX + "\ntransform = [{translate = [X, 0, 0]}]", "objects[0].transform[0].translate"),
    (BOX, BOX + "\ntransform = [{scale = X}]", "objects[0].transform[0].scale"),
    (
        BOX,
        BOX + "\ntransform = [{matrix = [[1, 0, 0, X], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}]",
        "objects[0].transform[0].matrix",
    ),
    (BOX, 'type = "sphere"\nradius = X', "objects[0].radius"),
    (BOX, 'type = "sphere"\ncenter = [X, 0, 0]', "objects[0].center"),
    (BOX, BOX + "\npath = {points = [[0, 0, 0], [1, 1, 1]], start = X}", "objects[0].path.start"),
    (BOX, 'type = "lathe"\nprofile = [[1, 0], [1, X]]', "objects[0].profile"),
    (BOX, 'type = "lathe"\nprofile = [[1, 0], [1, 1]]\nangle = X', "objects[0].angle"),
    (BOX, 'type = "lathe"\nprofile = [[1, 0], [1, 1]]\ntolerance = X', "objects[0].tolerance"),
    (BOX, 'type = "sweep"\npoints = [[0, 0, 0], [0, 0, 1]]\nradius = X', "objects[0].radius"),
    (
        BOX,
        'type = "lathe"\nprofile = [[1, 0], [1, 1], [1, 2]]\norder = 2\nknots = [0, 0, X, 2, 2]',
        "objects[0].knots",
    ),
    (BOX, f'type = "bezier_patches"\npatches = [{PATCH}]', "objects[0].patches"),
]


@pytest.mark.parametrize("x", ["nan", "inf", "-inf", "1" + "0" * 400])
@pytest.mark.parametrize("old, new, key", NUMERIC_KEYS, ids=[k for _, _, k in NUMERIC_KEYS])
def test05_every_number_is_finite(write_scene, old, new, key, x):
    text = (BASE + box()).replace(old, new.replace("X", x), 1)
    expect(write_scene(text), key, "")


def test05b_window_of_infinities(write_scene):
    cam = "z_vp = -1\nwindow = [-inf, inf, -inf, inf]\n"
    p = write_scene(BASE.replace("look_at = [0, 0, 0]\n", "look_at = [0, 0, 0]\n" + cam) + box())
    expect(p, "camera.window", "finite numbers")


def test05c_an_integer_too_long_for_python_is_invalid_toml(write_scene):
    p = write_scene(BASE + box().replace('type = "box"', "x = " + "9" * 5000 + '\ntype = "box"'))
    expect(p, "", "invalid TOML")


# ----------------------------------------------------------------------- 6. coordinate bounds
@pytest.mark.parametrize(
    "text, key",
    [
        (BASE.replace("[0, 1, 5]", "[0, 1, 1e308]") + box(), "camera.position"),
        (BASE.replace("[0, 1, 5]", "[0, 1, -1e13]") + box(), "camera.position"),
        (BASE + obj("sphere", "radius = 1e308"), "objects[0].radius"),
        (BASE + obj("sphere", "center = [1e200, 0, 0]"), "objects[0].center"),
        (
            BASE + box("transform = [{translate = [0, 0, 1e13]}]"),
            "objects[0].transform[0].translate",
        ),
        (BASE + box("path = { points = [[0, 0, 0], [2e12, 0, 0]] }"), "objects[0].path.points"),
    ],
)
def test06_coordinates_are_bounded(write_scene, text, key):
    expect(write_scene(text), key, f"{COORD_LIMIT:g}")


def test06b_world_space_results_are_bounded(write_scene, tmp_path):
    (tmp_path / "far.obj").write_text("v 0 0 0\nv 1e308 0 0\nv 0 1e308 0\nf 1 2 3\n")
    p = write_scene(BASE + obj("mesh", 'file = "far.obj"'))
    expect(p, "objects[0]", "world space", build_too=True)
    # a translation within bounds on a box scaled to the bound still leaves it
    p = write_scene(BASE + box("transform = [{scale = 9e11}, {translate = [9e11, 0, 0]}]"))
    expect(p, "objects[0]", "world space", build_too=True)
    # a path that carries a bounded sphere out of bounds
    far = "center = [9e11, 0, 0]\npath = {points = [[9e11, 0, 0], [0, 0, 0]]}"
    p = write_scene(BASE + obj("sphere", far))
    expect(p, "objects[0]", "world space", build_too=True)


def test06c_extreme_but_valid_scenes_build_finite_geometry(write_scene):
    text = BASE.replace("[0, 1, 5]", "[1e12, 1e12, 1e12]") + obj("sphere", "radius = 1e11")
    text += box("transform = [{scale = [1e11, 1e-100, 1]}]")
    g = build(write_scene(text))
    assert np.all(np.isfinite(g.vertices)) and np.all(np.isfinite(g.normals))
    assert np.all(np.isfinite(g.face_normals)) and np.all(np.isfinite(g.spheres))


# ----------------------------------------------------------------------- 7. mesh files
def _stl(n_declared: int, n_real: int) -> bytes:
    tri = struct.pack("<12fH", 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0)
    return b"\0" * 80 + struct.pack("<I", n_declared) + tri * n_real


PLY_HEAD = (
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
)
MESHES = [
    ("garbage.stl", bytes(range(256)) * 3, "not an STL file"),
    ("short.stl", _stl(5, 2), "not an STL file"),
    ("garbage.obj", bytes(range(256)) * 3, "not an OBJ file"),
    ("garbage.ply", bytes(range(256)) * 3, "not a PLY file"),
    ("garbage.glb", bytes(range(256)) * 3, "not a GLB file"),
    ("empty.obj", b"", "the file is empty"),
    ("empty.stl", b"", "the file is empty"),
    ("nan.obj", b"v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "line 2: non-finite vertex coordinates"),
    ("inf.ply", (PLY_HEAD + "0 0 0\ninf 0 0\n0 1 0\n3 0 1 2\n").encode(), "non-finite vertex"),
    ("truncated.ply", (PLY_HEAD + "0 0 0\n1 0 0\n").encode(), "truncated"),
    ("index.ply", (PLY_HEAD + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n").encode(), "face 0 refers"),
    ("index.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", 'line 4: "f" refers to v 9'),
    ("points.obj", b"v 0 0 0\nv 1 0 0\n", "no triangles"),
    # a short vertex line: trimesh took every vertex as 2 numbers (memory read past them)
    ("v2.obj", b"v -1 -1\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n", 'line 1: "v" expects 3 numbers'),
    ("v1.obj", b"v 0 0 0\nv 0\nv 0 1 0\nf 1 2 3\n", 'line 2: "v" expects 3 numbers'),
    ("zero.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 'line 4: "f" expects vertex indices'),
    ("slash4.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n", "counted from 1"),
    # what trimesh reported without a line ("could not be read to its end", "index 6 is out
    # of bounds") or dropped without a word (normals, uvs past the file's)
    ("word.obj", b"v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n", 'line 2: "v" expects numbers'),
    ("float.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1.5 2 3\n", 'line 4: "f" expects integer'),
    ("past.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", "refers to v 7, but the file has 3"),
    ("vn.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//5 2//5 3//5\n", "refers to vn 5"),
    ("vt.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/9 2/9 3/9\n", "refers to vt 9"),
    ("short.off", b"OFF\n3 2 0\n-1 -1 0\n1 -1 0\n0 1 0\n3 0 1 2\n", "truncated OFF: its header"),
]


@pytest.mark.parametrize("name, data, fragment", MESHES, ids=[m[0] for m in MESHES])
def test07_broken_mesh_files_say_what_is_wrong(write_scene, tmp_path, name, data, fragment):
    (tmp_path / name).write_bytes(data)
    p = write_scene(BASE + obj("mesh", f'file = "{name}"'))
    msg = expect(p, "objects[0].file", fragment, build_too=True)
    assert "charset_normalizer" not in msg and "No module" not in msg


def test07b_a_directory_is_not_a_mesh(write_scene, tmp_path):
    (tmp_path / "dir.obj").mkdir()
    p = write_scene(BASE + obj("mesh", 'file = "dir.obj"'))
    expect(p, "objects[0].file", "is a directory")


@pytest.mark.parametrize("name", ["a\\u0000b.obj", "", "x" * 5000 + ".obj"])
def test07c_impossible_file_names(write_scene, name):
    expect(write_scene(BASE + obj("mesh", f'file = "{name}"')), "objects[0].file", "")


def test07d_a_binary_patch_file(write_scene, tmp_path):
    (tmp_path / "t.bpt").write_bytes(bytes(range(256)))
    p = write_scene(BASE + obj("bezier_patches", 'file = "t.bpt"'))
    expect(p, "objects[0].file", "not UTF-8 text")


# ----------------------------------------------------------------------- 8. seed
def test08_the_largest_seed_loads_builds_and_renders(write_scene):
    import raytrace

    scene = load_scene(write_scene(BASE.replace("width = 8", "seed = 9223372036854775807") + box()))
    assert scene.render.seed == 2**63 - 1
    geometry.build(scene)
    image = raytrace.render(scene, width=4, height=3, spp=1)
    assert np.all(np.isfinite(image))


# ----------------------------------------------------------------------- found by probing
def test09_messages_stay_one_line(write_scene):
    p = write_scene(BASE + box('"a\\nb" = 1'))
    assert "a\\nb" in expect(p, "objects[0].a\\nb", "unknown key")
    p = write_scene(BASE + box().replace('type = "box"', 'type = "bo\\nx"'))
    expect(p, "objects[0].type", '"bo\\nx"')
    mats = "".join(f"[materials.m{i}]\ndiffuse = 0\n" for i in range(500))
    p = write_scene(BASE + mats + obj("box", "").replace('"m"', '"nope"'))
    expect(p, "objects[0].material", "(501 in all)")


@pytest.mark.parametrize(
    "extra, key, fragment",
    [
        ('type = "oblique"\nview_height = 2\nalpha = 5e-324', "camera.alpha", "larger angle"),
        ("fov = 1e-300", "camera.fov", "field of view"),
        ('type = "orthographic"\nview_height = 5e-324', "camera.view_height", "expected"),
        ("z_vp = -1e-300\nwindow = [-1, 1, -1, 1]", "camera.z_vp", "at least"),
        ("z_vp = -1\nwindow = [0, 5e-324, 0, 1]", "camera.window", "wide and high"),
    ],
)
def test10_degenerate_views(write_scene, extra, key, fragment):
    p = write_scene(
        BASE.replace("look_at = [0, 0, 0]\n", f"look_at = [0, 0, 0]\n{extra}\n") + box()
    )
    expect(p, key, fragment)


@pytest.mark.parametrize(
    "old, new, key, fragment",
    [
        ("diffuse = 0.5", "diffuse = [1e10, 0, 0]", "materials.m.diffuse", "colour components"),
        ("intensity = 10", "intensity = 1e300", "lights[0].intensity", "colour components"),
        (
            "diffuse = 0.5",
            "diffuse = {yiq = [1e308, 1e308, 1e308]}",
            "materials.m.diffuse",
            "colour components",
        ),
        ("diffuse = 0.5", "shininess = 1e7", "materials.m.shininess", "<= 1e+06"),
        ("diffuse = 0.5", "ior = 5e-324", "materials.m.ior", ">= 0.001"),
        (
            'type = "point"',
            'type = "spot"\nlook_at = [0, 0, 0]\ncutoff_angle = 1e-300',
            "lights[0].cutoff_angle",
            "falloff",
        ),
    ],
)
def test11_shading_values_that_would_overflow_the_film(write_scene, old, new, key, fragment):
    expect(write_scene((BASE + box()).replace(old, new, 1)), key, fragment)


@pytest.mark.parametrize(
    "text, key, fragment",
    [
        ("[animation]\nduration = 1e308", "animation.duration", "at most 1000000 frames"),
        ("[animation]\nduration = 1e5\nfps = 1e5", "animation.duration", "at most"),
        ("[animation]\nframes = 1180591620717411303424", "animation.frames", "expected an integer"),
    ],
)
def test12_animation_sizes(write_scene, text, key, fragment):
    expect(write_scene(BASE + box() + text), key, fragment)


NET = "[[[X, 0, 0], [1, 0, 0]], [[0, 1, 0], [1, 1, 0]]]"
PROFILE = "profile = [[1, 0], [1, 1], [1, 2]]\norder = 2"


@pytest.mark.parametrize(
    "kind, keys, key, fragment",
    [
        ("lathe", "profile = [" + "[1, 0], " * 299 + "[1, 1]]", "profile", "at most 256"),
        ("lathe", "curve = 'bezier'\nprofile = [" + "[1, 0], " * 19 + "[1, 1]]", "profile", "16"),
        (
            "sweep",
            "radius = 1\norder = 20\npoints = [" + "[0, 0, 0], " * 24 + "[1, 1, 1]]",
            "order",
            "[2, 16]",
        ),
        (
            "bspline_surface",
            "points = [" + ", ".join(["[" + "[0, 0, 0], " * 69 + "[1, 1, 1]]"] * 70) + "]",
            "points",
            "at most 4096",
        ),
        (
            "bspline_surface",
            f"points = {NET.replace('X', chr(34) + '0' + chr(34))}",
            "points",
            "finite",
        ),
        ("bspline_surface", f"points = {NET.replace('X', 'true')}", "points", "finite numbers"),
        ("lathe", f"{PROFILE}\nknots = ['0', 0, 1, 2, 2]", "knots", "finite numbers"),
        ("lathe", f"{PROFILE}\nknots = [0, 0, 1e-9, 2, 2]", "knots", "apart"),
        (
            "box",
            "path = {curve = 'bezier', points = [[0, 0, 0], [1, 0, 0]], weights = [1, 1]}",
            "path.weights",
            "Bézier path",
        ),
        ("bezier_patches", "patches = []", "patches", "bicubic"),
    ],
)
def test13_sizes_and_types_of_curves(write_scene, kind, keys, key, fragment):
    expect(write_scene(BASE + obj(kind, keys)), f"objects[0].{key}", fragment)


def test14_knots_far_from_the_unit_range_make_the_same_curve(write_scene):
    prof = "profile = [[1, 0], [1.5, 1], [0.5, 2]]\ncurve = 'bspline'\norder = 2\n"
    a = build(write_scene(BASE + obj("lathe", prof + "knots = [0, 0, 1, 2, 2]")))
    b = build(write_scene(BASE + obj("lathe", prof + "knots = [0, 0, 1e-300, 2e-300, 2e-300]")))
    assert a.n_triangles == b.n_triangles
    assert np.allclose(np.sort(a.vertices, axis=0), np.sort(b.vertices, axis=0))


def test15_a_camera_path_that_breaks_the_view_at_some_frame(write_scene):
    cam = 'path = {curve = "bezier", points = [[0, 5, 0], [0, 5, 5]]}\n'
    p = write_scene(BASE.replace("look_at = [0, 0, 0]\n", "look_at = [0, 0, 0]\n" + cam) + box())
    with pytest.raises(SceneError, match=rf"^{p}: camera\.path: at frame 0 .* up is parallel"):
        scene_at(load_scene(p), 0)


def test16_a_sweep_along_one_point(write_scene):
    p = write_scene(BASE + obj("sweep", "radius = 0.1\npoints = [[1, 1, 1], [1, 1, 1]]"))
    expect(p, "objects[0]", "all coincide", build_too=True)


def test17_the_cli_prints_one_line_and_exits_2(write_scene, tmp_path, capsys):
    from raytrace.cli import main

    p = write_scene(BASE + box("transform = [{scale = 1e-200}, {scale = 1e-200}]"))
    rc = main(["render", str(p), "-o", str(tmp_path / "o.exr"), "-q"])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and err.startswith(f"{p}: objects[0].transform: ")
    assert not Path(tmp_path / "o.exr").exists()


def test18_a_patch_set_shares_one_grid_budget(write_scene):
    from raytrace.geometry.bezier import TEAPOT_BPT

    p = write_scene(BASE + obj("bezier_patches", f'file = "{TEAPOT_BPT}"\ntolerance = 1e-5'))
    expect(p, "objects[0].tolerance", "in the other patches", build_too=True)


def test_a_byte_order_mark_before_the_toml_is_no_error(tmp_path):
    """Editors on Windows save UTF-8 with a byte-order mark; TOML forbids it as a first
    character, so it is dropped before parsing: the same scene as without it."""
    text = BASE + '\n[[objects]]\ntype = "sphere"\nmaterial = "m"\n'
    plain, marked = tmp_path / "plain.toml", tmp_path / "bom.toml"
    plain.write_text(text)
    marked.write_bytes(b"\xef\xbb\xbf" + text.encode())
    a, b = load_scene(plain), load_scene(marked)
    assert len(a.objects) == len(b.objects) == 1 and a.render == b.render
    assert np.array_equal(a.camera.position, b.camera.position)


def _mesh(data: bytes, tmp_path, name="m.obj"):
    from raytrace.geometry.shapes import read_mesh_file

    (tmp_path / name).write_bytes(data)
    m = read_mesh_file(tmp_path / name)
    return m.vertices[m.faces]  # (m, 3, 3): each triangle's corners


TRIS = b"v -1.5 -1 0\nv -0.5 -1 0\nv -1 0 0\nf 1 2 3\nv 0.5 -1 0\nv 1.5 -1 0\nv 1 0 0\nf 4 5 6\n"


@pytest.mark.parametrize(
    "text",
    [
        # relative indices count back from the vertices read so far (trimesh counted from
        # the end of the file: both faces were the second triangle)
        TRIS.replace(b"f 1 2 3", b"f -3 -2 -1").replace(b"f 4 5 6", b"f -3 -2 -1"),
        TRIS.replace(b"f 4 5 6", b"f -3/-1 -2/-1 -1/-1").replace(
            b"v 1 0 0\n", b"v 1 0 0\nvt 0 0\n"
        ),
        TRIS.replace(b" ", b"\t"),  # tabs separate as spaces do
        b"  " + TRIS.replace(b"\n", b"\n   "),  # leading blanks
        b"\xef\xbb\xbf" + TRIS,  # a byte-order mark is no part of the first line
        TRIS.replace(b"\n", b"\r"),  # old Mac line ends
        TRIS.replace(b"\n", b"\r\n"),
    ],
    ids=["relative", "relative-vt", "tabs", "leading-blanks", "bom", "cr", "crlf"],
)
def test07e_obj_text_as_the_format_allows(tmp_path, text):
    """Legal OBJ that trimesh's reader alone misreads gives the same two triangles as the
    plain file."""
    want = _mesh(TRIS, tmp_path, "plain.obj")
    assert want.shape == (2, 3, 3)
    assert np.array_equal(_mesh(text, tmp_path), want)


U_VERTS = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]  # a U, area 7


def _areas(tris):
    """(m,) signed areas along +z of triangles (m, 3, 3) in the z = 0 plane."""
    d1, d2 = tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]
    return 0.5 * (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0])


def _covered(tris, n=200):
    """The fraction of an n x n grid of points over [0, 3]^2 inside some triangle."""
    g = (np.arange(n) + 0.5) * 3.0 / n
    px, py = np.meshgrid(g, g)
    inside = np.zeros(px.shape, bool)
    for a, b, c in tris[:, :, :2]:

        def side(p, q):
            return (q[0] - p[0]) * (py - p[1]) - (q[1] - p[1]) * (px - p[0])

        s1, s2, s3 = side(a, b), side(b, c), side(c, a)
        inside |= ((s1 >= 0) & (s2 >= 0) & (s3 >= 0)) | ((s1 <= 0) & (s2 <= 0) & (s3 <= 0))
    return inside.mean()


@pytest.mark.parametrize("start", [0, 3, 5])
@pytest.mark.parametrize("fmt", ["obj", "obj-vt", "ply"])
def test07f_concave_polygon_faces_are_cut_by_ear_clipping(tmp_path, fmt, start):
    """A U-shaped face (area 7) was fanned from its first vertex, as trimesh cuts every
    polygon: its triangles covered the notch (8.26, an outside user's file).  Whatever
    vertex the face starts at, its triangles now cover the U exactly, every one wound
    counter-clockwise as the face is; a convex quad in the same file stays two
    triangles."""
    ring = U_VERTS[start:] + U_VERTS[:start]
    quad = [(4, 0), (6, 0), (6, 1), (4, 1)]
    verts = b"".join(b"v %g %g 0\n" % p for p in ring + quad)
    if fmt == "ply":
        head = (b"ply\nformat ascii 1.0\nelement vertex 12\nproperty float x\nproperty "
                b"float y\nproperty float z\nelement face 2\nproperty list uchar int "
                b"vertex_indices\nend_header\n")  # fmt: skip
        data = head + verts.replace(b"v ", b"") + b"8 0 1 2 3 4 5 6 7\n8 8 9 10 11 8 8 8 8\n"
        data = data.replace(b"8 8 9 10 11 8 8 8 8", b"8 8 8 8 9 10 11 11 11")
    elif fmt == "obj":
        data = verts + b"f 1 2 3 4 5 6 7 8\nf 9 10 11 12\n"
    else:
        data = verts + b"vt 0 0\n" + b"f " + b" ".join(b"%d/1" % i for i in range(1, 9))
        data += b"\nf 9/1 10/1 11/1 12/1\n"
    tris = _mesh(data, tmp_path, f"u.{fmt[:3]}")
    a = _areas(tris)
    u = tris[:, :, 0].max(axis=1) <= 3
    assert np.all(a >= 0), a
    assert np.isclose(a[u].sum(), 7.0) and np.isclose(a[~u].sum(), 2.0)
    assert abs(_covered(tris[u]) - 7 / 9) < 0.01  # the notch (1 < x < 2, y > 1) left open


def test07f1_several_concave_faces_among_convex_ones(tmp_path):
    """Convex quads, then two concave faces (a U, and a U turned over and moved), then a
    convex hexagon: each face's own triangles, the concave ones cut exactly."""
    ring = U_VERTS[2:] + U_VERTS[:2]
    flipped = [(10 - x, 10 - y) for x, y in U_VERTS]  # still counter-clockwise
    hexagon = [(20 + math.cos(a), math.sin(a)) for a in np.linspace(0, 2 * math.pi, 7)[:-1]]
    quads = [[(x, 5), (x + 1, 5), (x + 1, 6), (x, 6)] for x in (0, 2, 4)]
    faces = [*quads, ring, flipped, hexagon]
    lines, k = [], 1
    for face in faces:
        lines += [f"v {x!r} {y!r} 0" for x, y in face]
        lines.append("f " + " ".join(str(k + i) for i in range(len(face))))
        k += len(face)
    tris = _mesh(("\n".join(lines) + "\n").encode(), tmp_path, "many.obj")
    a = _areas(tris)
    assert np.all(a > 0), a
    centre = tris.mean(axis=1)
    u = (centre[:, 0] < 3.01) & (centre[:, 1] < 3.01)
    v = (centre[:, 0] > 6.99) & (centre[:, 0] < 10.01)
    assert np.isclose(a[u].sum(), 7.0) and np.isclose(a[v].sum(), 7.0)
    assert abs(_covered(tris[u]) - 7 / 9) < 0.01
    assert np.isclose(a.sum(), 3 + 7 + 7 + 1.5 * math.sqrt(3))


def test07f3_a_polygon_that_is_not_planar_keeps_its_fan(tmp_path):
    """trimesh's polygonfaces.obj: a square and a fifth vertex far out of its plane.  In
    the Newell plane three of its vertices lie on a line; ear clipping there dropped a
    triangle of 250,000 units of area.  A polygon that is not planar keeps its fan, all
    n - 2 triangles of it."""
    text = (b"v -500 0 -500\nv 500 0 -500\nv 500 0 500\nv -500 0 500\nv 0 500 -500\n"
            b"f 1// 2// 3// 4// 5//\n")  # fmt: skip
    tris = _mesh(text, tmp_path, "pf.obj")
    area = 0.5 * np.linalg.norm(np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]), axis=1)
    fan = np.array([[0, 1, 2], [0, 2, 3], [0, 3, 4]])
    v = np.array([[-500, 0, -500], [500, 0, -500], [500, 0, 500], [-500, 0, 500], [0, 500, -500]])
    want = 0.5 * np.linalg.norm(np.cross(v[fan[:, 1]] - v[fan[:, 0]], v[fan[:, 2]] - v[fan[:, 0]]),
                                axis=1)  # fmt: skip
    assert len(tris) == 3 and np.isclose(area.sum(), want.sum()), (len(tris), area.sum())


def test07f4_concave_quads_are_cut_at_once_along_their_other_diagonal():
    """Simple concave quads (notch at v1 or v3, the fan from v0 wrong) are cut along v1 v3,
    all of them at once; a bow tie is still found crossing, a convex quad fanned."""
    from raytrace.geometry.polygons import triangulate_polygons

    dart = [(0, 0), (2, 0), (1, 0.5), (1, 2)]  # notch at v2: the fan from v0 is right
    quads = [dart[1:] + dart[:1], dart[3:] + dart[:3], dart, [(0, 0), (1, 0), (1, 1), (0, 1)],
             [(0, 0), (1, 1), (1, 0), (0, 1)]]  # fmt: skip
    pts = np.array([(x + 5 * k, y, 0.0) for k, qd in enumerate(quads) for x, y in qd])
    tris, poly, crossed = triangulate_polygons(pts, [4] * 5, np.arange(5) * 4)
    t = pts[tris]
    a = _areas(t)
    assert crossed.tolist() == [4]
    for k, want in enumerate((1.25, 1.25, 1.25, 1.0)):
        assert np.isclose(a[poly == k].sum(), want) and np.all(a[poly == k] > 0), k
    assert tris[poly == 0].tolist() == [[1, 2, 3], [3, 0, 1]]  # (indices into pts)


def test07f2_the_polygon_scan_reads_numbers_and_references_as_written():
    """The jitted scan behind 07f: positions within a few ulps of Python's float for each
    way a number may be written, references' vertex indices whatever their form, only
    faces of four or more references recorded, at their line's offset."""
    from raytrace.geometry.obj_scan import polygon_faces

    nums = ["1", "-2.5", "+3.", ".5", "1e3", "-2.5E-2", "6.02e+23", "0.000001", "123456789.125"]
    vlines = [f"v {a} {b} {c}" for a, b, c in zip(nums, nums[3:] + nums[:3], nums[6:] + nums[:6])]
    faces = ["f 1 2 3", "f 1/1 2/2 3/3 4/4", "f 5//1 6//1 7//1 8//1 9//1 \r", "f  3/1/2  4/1/2 5 6"]
    text = ("o g\n" + "\n".join(vlines + ["vt 0 0", "vn 0 0 1"] + faces) + "\n").encode()
    verts, starts, counts, refs = polygon_faces(text)
    want = np.array([[float(x) for x in ln.split()[1:]] for ln in vlines])
    assert np.allclose(verts, want, rtol=4e-16, atol=0)
    assert counts.tolist() == [4, 5, 4]
    assert refs.tolist() == [0, 1, 2, 3, 4, 5, 6, 7, 8, 2, 3, 4, 5]
    assert [text[s : s + 6] for s in starts] == [b"f 1/1 ", b"f 5//1", b"f  3/1"]


@pytest.mark.parametrize("text", [b"# nothing but a comment\n", b"v 0 0 0\nv 1 0 0\n", b"o x\n"])
def test07h_an_obj_without_faces_says_so(tmp_path, text):
    """Said "cannot read mesh: StopIteration" (trimesh's reader on such a file)."""
    from raytrace.geometry.shapes import MeshFileError

    with pytest.raises(MeshFileError, match="holds no triangles"):
        _mesh(text, tmp_path, "none.obj")


FACE_UV_PLY = (b"ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
               b"property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
               b"property list uchar float texcoord\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
               b"3 0 1 2 6 0 0 1 0 1 1\n3 0 2 3 6 0.5 0.5 1 1 0 1\n")  # fmt: skip


def test07i_a_ply_with_uvs_per_face_corner(tmp_path):
    """MeshLab writes uvs per face corner (``property list uchar float texcoord``); trimesh
    splits the vertices whose corners' uvs differ, and the vertex count check refused the
    file as truncated (an outside user's fuze.ply).  Each corner keeps its uv; a file
    with fewer vertices than its header declares is still refused."""
    from raytrace.geometry.shapes import MeshFileError, read_mesh_file

    (tmp_path / "uv.ply").write_bytes(FACE_UV_PLY)
    m = read_mesh_file(tmp_path / "uv.ply")
    corners = [list(map(tuple, m.uvs[f].tolist())) for f in m.faces]
    assert corners == [[(0, 0), (1, 0), (1, 1)], [(0.5, 0.5), (1, 1), (0, 1)]]
    assert np.array_equal(m.vertices[m.faces[1]], [[0, 0, 0], [1, 1, 0], [0, 1, 0]])
    (tmp_path / "short.ply").write_bytes(FACE_UV_PLY.replace(b"vertex 4", b"vertex 5"))
    with pytest.raises(MeshFileError):  # (trimesh's reader fails first, in its own words)
        read_mesh_file(tmp_path / "short.ply")


def test07j_a_glb_whose_json_chunk_is_not_padded(tmp_path):
    """The spec pads a GLB's JSON chunk to 4 bytes; older writers did not (trimesh's
    cube.glb, an outside user's file), and the BIN chunk was looked for only after the
    padding: "buffers[0]: byteLength 240, but the data holds 0 bytes"."""
    import struct

    import trimesh

    from raytrace.geometry.shapes import read_mesh_file

    trimesh.creation.box().export(tmp_path / "padded.glb")
    data = (tmp_path / "padded.glb").read_bytes()
    n = struct.unpack_from("<I", data, 12)[0]
    text = data[20 : 20 + n].rstrip(b" ")
    if len(text) % 4 == 0:  # make it unaligned
        text = text[:-1] + b" " + text[-1:] if text.endswith(b"}") else text
        text = text + b" " if len(text) % 4 == 0 else text
    assert len(text) % 4
    rest = data[20 + n :]
    body = struct.pack("<I", len(text)) + b"JSON" + text + rest
    (tmp_path / "unpadded.glb").write_bytes(data[:8] + struct.pack("<I", 12 + len(body)) + body)
    a = read_mesh_file(tmp_path / "padded.glb")
    b = read_mesh_file(tmp_path / "unpadded.glb")
    assert len(b.faces) == len(a.faces) == 12 and np.array_equal(a.vertices, b.vertices)


def _mixed_ply(fmt: str) -> bytes:
    """A PLY of a U (8 vertices, area 7) and a triangle (area 4.5) of the same vertices;
    in ASCII each face has a scalar property before its index list (trimesh's binary
    reader refuses such ragged records: "PLY is unexpected length")."""
    import struct

    flags = "property uchar flags\n" if fmt == "ascii" else ""
    head = (f"ply\nformat {fmt} 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
            f"property float z\nelement face 2\n{flags}"
            "property list uchar int vertex_indices\nend_header\n").encode()  # fmt: skip
    faces = [list(range(8)), [0, 1, 2]]
    if fmt == "ascii":
        body = "".join(f"{x} {y} 0\n" for x, y in U_VERTS)
        body += "".join(f"7 {len(f)} {' '.join(map(str, f))}\n" for f in faces)
        return head + body.encode()
    e = "<" if fmt == "binary_little_endian" else ">"
    body = b"".join(struct.pack(e + "3f", x, y, 0) for x, y in U_VERTS)
    body += b"".join(struct.pack(e + f"B{len(f)}i", len(f), *f) for f in faces)
    return head + body


@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian", "binary_big_endian"])
def test07k_ply_faces_of_mixed_vertex_counts_are_cut_right(tmp_path, fmt):
    """trimesh fans the faces of a PLY whose faces mix vertex counts, inside its reader;
    they are now read from the file and cut as an OBJ's are: the U covers 7, the
    triangle 4.5, every triangle counter-clockwise."""
    tris = _mesh(_mixed_ply(fmt), tmp_path, "mixed.ply")
    a = _areas(tris)
    assert len(tris) == 7 and np.all(a > 0) and np.isclose(a.sum(), 11.5), (len(tris), a)
    u = tris[:6] if np.isclose(a[:6].sum(), 7.0) else tris[1:]
    assert abs(_covered(u) - 7 / 9) < 0.01


def test07l_a_binary_ply_of_mixed_faces_with_normals_and_uvs(tmp_path):
    """trimesh's binary reader refuses such files outright ("PLY is unexpected length":
    it sizes every face record as the first), and Blender writes them; they are read,
    normals and uvs per vertex as written."""
    import struct

    from raytrace.geometry.shapes import read_mesh_file

    head = (b"ply\nformat binary_big_endian 1.0\nelement vertex 8\nproperty float x\n"
            b"property float y\nproperty float z\nproperty float nx\nproperty float ny\n"
            b"property float nz\nproperty float s\nproperty float t\nelement face 2\n"
            b"property list uchar uint vertex_indices\nend_header\n")  # fmt: skip
    body = b"".join(struct.pack(">8f", x, y, 0, 0, 0, 1, x / 3, y / 3) for x, y in U_VERTS)
    body += struct.pack(">B8I", 8, *range(8)) + struct.pack(">B3I", 3, 0, 1, 2)
    (tmp_path / "b.ply").write_bytes(head + body)
    m = read_mesh_file(tmp_path / "b.ply")
    t = m.vertices[m.faces]
    assert len(m.faces) == 7 and np.isclose(_areas(t).sum(), 11.5) and np.all(_areas(t) > 0)
    assert np.allclose(m.normals, [0, 0, 1]) and np.allclose(m.uvs * 3, m.vertices[:, :2])


def _ply_faces(fmt: str, verts, faces, index="int", extra_vertex="") -> bytes:
    """A PLY of ``verts`` ((x, y) in z = 0, plus ``extra_vertex`` values per vertex) and
    ``faces`` (vertex index lists), in ``fmt``."""
    import struct

    names = "".join(f"property float {p}\n" for p in extra_vertex.split())
    head = (f"ply\nformat {fmt} 1.0\nelement vertex {len(verts)}\nproperty float x\n"
            f"property float y\nproperty float z\n{names}element face {len(faces)}\n"
            f"property list uchar {index} vertex_indices\nend_header\n").encode()  # fmt: skip
    if fmt == "ascii":
        body = "".join(" ".join(map(str, (*v[:2], 0, *v[2:]))) + "\n" for v in verts)
        body += "".join(f"{len(f)} {' '.join(map(str, f))}\n" for f in faces)
        return head + body.encode()
    e = "<" if fmt == "binary_little_endian" else ">"
    code = {"int": "i", "uint": "I", "uchar": "B"}[index]
    body = b"".join(struct.pack(e + f"{len(v) + 1}f", *v[:2], 0, *v[2:]) for v in verts)
    body += b"".join(struct.pack(e + f"B{len(f)}{code}", len(f), *f) for f in faces)
    return head + body


@pytest.mark.parametrize("index", ["uint", "uchar"])
@pytest.mark.parametrize("fmt", ["binary_little_endian", "binary_big_endian"])
def test07n_a_binary_ply_whose_mixed_faces_add_up_to_the_firsts_size(tmp_path, fmt, index):
    """Sweep 17: Blender's quad, triangle and pentagon (4 + 3 + 5 indices, three times the
    first face's 4) passed trimesh's length check, and it read three quads of the wrong
    vertices, without a word (area 2.5 of 3).  Every binary PLY's face records are now
    walked, and faces of mixed counts read as written: the quad, the triangle and the
    pentagon cover 1, 0.5 and 1.5, every triangle counter-clockwise."""
    import io

    from trimesh.exchange.ply import load_ply

    verts = [(0, 0), (1, 0), (1, 1), (0, 1), (2, 0), (3, 1), (3, 0), (2, 2)]
    faces = [[0, 1, 2, 3], [1, 4, 2], [4, 6, 5, 7, 2]]  # the pentagon covers 2.5
    data = _ply_faces(fmt, verts, faces, index)
    wrong = load_ply(io.BytesIO(data))["faces"]  # the negative control: trimesh's reading
    assert np.asarray(wrong).shape == (3, 4)
    tris = _mesh(data, tmp_path, "mixed.ply")
    a = _areas(tris)
    pentagon = 0.5 * abs(sum(verts[f][0] * verts[g][1] - verts[g][0] * verts[f][1]
                             for f, g in zip(faces[2], faces[2][1:] + faces[2][:1])))  # fmt: skip
    assert len(tris) == 2 + 1 + 3 and np.all(a > 0), a
    assert np.isclose(a.sum(), 1 + 0.5 + pentagon), (a.sum(), pentagon)


def test07o_a_ply_face_whose_count_runs_past_the_data_is_refused(tmp_path):
    """Sweep 17: a binary face record whose vertex count (255) is more than the indices
    that follow was read as a triangle; it is a one-line error naming the face."""
    from raytrace.geometry.shapes import MeshFileError, read_mesh_file

    data = bytearray(_ply_faces("binary_little_endian", U_VERTS[:3], [[0, 1, 2], [0, 1, 2]]))
    data[-13] = 255  # the second face's count
    (tmp_path / "x.ply").write_bytes(bytes(data))
    with pytest.raises(MeshFileError, match="face 1 of 2 runs past the end of the file"):
        read_mesh_file(tmp_path / "x.ply")


@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian"])
def test07p_ply_faces_of_two_vertices_are_skipped_with_a_warning(tmp_path, fmt, capsys):
    """Sweep 17: a face of 2 vertices beside a triangle made the file "truncated or
    malformed"; it is skipped with a warning, as an OBJ's is, and the triangle kept."""
    tris = _mesh(_ply_faces(fmt, U_VERTS[:3], [[0, 1], [0, 1, 2]]), tmp_path, "d.ply")
    assert len(tris) == 1
    assert "1 face of fewer than 3 vertices (the first: face 0" in capsys.readouterr().err


def test07q_a_ply_with_uvs_and_a_vertex_no_face_uses(tmp_path):
    """Sweep 17: a valid PLY with uvs per vertex and one vertex that no face uses was
    called truncated (trimesh drops such vertices where a file has uvs)."""
    from raytrace.geometry.shapes import read_mesh_file

    verts = [(0, 0, 0, 0), (1, 0, 1, 0), (1, 1, 1, 1), (9, 9, 0, 1)]
    (tmp_path / "u.ply").write_bytes(_ply_faces("ascii", verts, [[0, 1, 2]], extra_vertex="s t"))
    m = read_mesh_file(tmp_path / "u.ply")
    assert len(m.faces) == 1 and np.allclose(m.uvs[m.faces[0]], [(0, 0), (1, 0), (1, 1)])


BOW_TIE = [(0, 0), (1, 0), (0, 1), (1, 1)]  # in this order: its edges cross, its lobes cancel
STAR = [(3 + math.cos(a), math.sin(a)) for a in np.arange(5) * 4 * math.pi / 5]  # a pentagram


@pytest.mark.parametrize("suffix", [".obj", ".ply"])
def test07r_crossing_mesh_faces_are_warned_of_as_nff_polygons_are(tmp_path, suffix, capsys):
    """Sweep 17: a bow tie face was fanned into a whole square, half of it facing back,
    and a pentagram cut by ear clipping, both without a word (NFF polygons warned).  The
    bow tie (no signed area) is now dropped and the pentagram cut by ear clipping, each
    with a warning; the triangle beside them stays."""
    from raytrace.geometry.shapes import read_mesh_file

    verts = [*BOW_TIE, *STAR, (5, 5), (6, 5), (5, 6)]
    faces = [[0, 1, 2, 3], [4, 5, 6, 7, 8], [9, 10, 11]]
    if suffix == ".obj":
        data = "".join(f"v {x} {y} 0\n" for x, y in verts)
        data += "".join("f " + " ".join(str(i + 1) for i in f) + "\n" for f in faces)
        data = data.encode()
    else:
        data = _ply_faces("ascii", verts, faces)
    (tmp_path / f"x{suffix}").write_bytes(data)
    m = read_mesh_file(tmp_path / f"x{suffix}")
    err = capsys.readouterr().err
    tris = m.vertices[m.faces]
    x = tris[:, :, 0]
    assert not np.any(np.all(x <= 1, axis=1))  # no bow tie left
    assert np.sum(np.all(x >= 5, axis=1)) == 1 and np.sum(np.all((x > 1) & (x < 5), axis=1)) > 0
    assert np.all(_areas(tris) > 0)
    if suffix == ".obj":
        assert "line 13: warning: 1 polygon face without area or winding round" in err, err
        assert "line 14: warning: 1 polygon face whose edges cross" in err, err
    else:
        assert "2 polygon faces whose edges cross (the first: face 0" in err, err


def test07m_a_ply_header_count_does_not_size_the_face_arrays(tmp_path):
    """A binary PLY of mixed faces whose header declares 10^9 faces (the data holds two)
    is refused in one line, and the face-list reader gives up before it allocates 8 GB
    for the face counts (calloc had left them unmapped, but under a memory limit it was a
    MemoryError)."""
    import struct
    import tracemalloc

    from raytrace.geometry.shapes import MeshFileError, read_mesh_file

    head = (b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
            b"property float y\nproperty float z\nelement face 1000000000\n"
            b"property list uchar int vertex_indices\nend_header\n")  # fmt: skip
    body = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<B3i", 3, 0, 1, 2)
    (tmp_path / "huge.ply").write_bytes(head + body + struct.pack("<B4i", 4, 0, 1, 2, 0))
    with pytest.raises(MeshFileError, match="unexpected length"):
        read_mesh_file(tmp_path / "huge.ply")
    # (numpy reports its buffers to tracemalloc, mapped or not: calloc had hidden them)
    from raytrace.geometry.ply_faces import face_lists

    tracemalloc.start()
    try:
        assert face_lists((tmp_path / "huge.ply").read_bytes()) is None
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 2**20, peak


def test07g_a_relative_index_before_the_first_vertex_is_an_error(tmp_path):
    """``f -1 -2 -5`` after three vertices counted back past the first; trimesh took it
    from the end of the file (a vertex of a later face)."""
    from raytrace.geometry.shapes import MeshFileError

    with pytest.raises(MeshFileError, match=r'line 4: "f" refers to v -5, but only 3 v lines'):
        _mesh(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -5\nv 5 5 5\nv 6 5 5\nv 5 6 5\nf 4 5 6\n",
              tmp_path)  # fmt: skip


def test19_a_number_past_its_bound_is_quoted_as_written(write_scene):
    """179.9999999 was quoted as 180 (``:g``), not the number in the file."""
    p = write_scene(BASE.replace(LOOK, LOOK + "\nfov = 179.9999999"))
    expect(p, "camera.fov", "expected a number <= 179, got 179.9999999")


def test_a_matrix_step_of_small_scale_factors_is_invertible(write_scene):
    """``matrix`` refused |det| < 1e-12 outright: a uniform scale of 1e-5 (det 1e-15) was
    "not invertible" while ``scale = 1e-5`` was taken.  Singular is now relative to the
    columns' lengths.  Controls: a matrix of rank 2, exact or up to rounding, is still
    refused, with the key."""
    s = 1e-5
    small = [[s, 0, 0, 0], [0, s, 0, 0], [0, 0, s, 0], [0, 0, 0, 1]]
    by_matrix = load_scene(write_scene(BASE + box(f"transform = [{{matrix = {small}}}]")))
    by_scale = load_scene(write_scene(BASE + box(f"transform = [{{scale = {s}}}]")))
    assert np.array_equal(by_matrix.objects[0].transform, by_scale.objects[0].transform)
    last = [0, 0, 0, 1]
    for rank2 in (
        [[1, 2, 3, 0], [2, 4, 6, 0], [0, 0, 1, 0], last],
        [[0.1, 0.2, 0.3, 0], [0.3, 0.6, 0.9 + 1e-17, 0], [0, 0, 1, 0], last],
        [[s, 2 * s, 0, 0], [2 * s, 4 * s, 0, 0], [0, 0, s, 0], last],
    ):
        p = write_scene(BASE + box(f"transform = [{{matrix = {rank2}}}]"))
        expect(p, "objects[0].transform[0].matrix", "expected an invertible affine matrix")


def test07s_tessellated_spheres_have_a_triangle_budget():
    """Sweep 17: a 5 KB scene of 200 flat-shaded spheres of 1024 segments (210 M
    triangles) grew past 5 GB before it ran out of memory.  An object's tessellated
    spheres may make at most 2^24 triangles: that set is refused at load, naming
    ``segments``; one sphere of the largest 4096 segments (16.8 M) is still allowed,
    and the face count of a tessellated sphere is the one the limit counts."""
    from raytrace.geometry import shapes
    from raytrace.geometry.limits import MAX_SPHERE_TRIANGLES, sphere_triangles

    base = {
        "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
        "materials": {"m": {"diffuse": 0.5}},
    }
    many = {"type": "spheres", "material": "m", "shading": "flat", "segments": 1024,
            "centers": [[3 * k, 0, 0] for k in range(200)], "radii": [1.0] * 200}  # fmt: skip
    with pytest.raises(SceneError, match=r"objects\[0\]\.segments: 200 spheres of 1024 segments"):
        scene_from_dict({**base, "objects": [many]}, "t.toml")
    one = {"type": "sphere", "material": "m", "shading": "flat", "segments": 4096}
    scene_from_dict({**base, "objects": [one]}, "t.toml")
    assert sphere_triangles(4096) <= MAX_SPHERE_TRIANGLES < 200 * sphere_triangles(1024)
    for n in (3, 16, 33):
        assert len(shapes.uv_sphere((0, 0, 0), 1.0, n, max(2, n // 2))[1]) == sphere_triangles(n)


@pytest.mark.parametrize("where", ["value", "key", "list"])
def test07t_strings_longer_than_the_limit_are_refused_by_key(where):
    """Sweep 17: the README's Limits table says strings are at most 1000 characters, but a
    5,000,000-character object name was rendered (and ``explain`` printed 5 MB of it), and
    a 5,000-character material key taken.  Each is refused naming its key; 1000 pass."""
    base = {
        "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
        "materials": {"m": {"diffuse": 0.5}},
        "objects": [{"type": "sphere", "material": "m"}],
    }
    for n, ok in ((1000, True), (1001, False)):
        s = "x" * n
        if where == "value":
            sc = {**base, "objects": [{"type": "sphere", "material": "m", "name": s}]}
        elif where == "key":
            sc = {**base, "materials": {s: {"diffuse": 0.5}},
                  "objects": [{"type": "sphere", "material": s}]}  # fmt: skip
        else:
            sc = {**base, "render": {"channels": ["yiq", s]}}
        if ok:
            if where != "list":
                scene_from_dict(sc, "t.toml")
            continue
        with pytest.raises(SceneError, match="a (string|key) of 1,001 characters; at most 1000"):
            scene_from_dict(sc, "t.toml")


@pytest.mark.parametrize(
    "edit, fragment",
    [
        (lambda h: h.replace(b"property float x\n", b""), "element vertex: no property x"),
        (lambda h: h.replace(b"property float x", b"property float128 x"),
         "property 'x' of type 'float128'; expected one of PLY's"),
        (lambda h: h.replace(b"end_header\n", b""), 'its header has no "end_header" line'),
        (lambda h: h.replace(b"ascii", b"binary_middle_endian"),
         "format 'binary_middle_endian': expected one of ascii"),
    ],
)  # fmt: skip
def test07u_ply_header_mistakes_name_what_is_wrong(tmp_path, edit, fragment):
    """Sweep 17: trimesh's messages for these headers were "'x'", "'float128'", "list
    index out of range" and "PLY is unexpected length"."""
    from raytrace.geometry.shapes import MeshFileError, read_mesh_file

    data = _ply_faces("ascii", U_VERTS[:3], [[0, 1, 2]])
    head, body = data.split(b"end_header\n", 1)
    (tmp_path / "h.ply").write_bytes(edit(head + b"end_header\n") + body)
    with pytest.raises(MeshFileError, match=re.escape(fragment)):
        read_mesh_file(tmp_path / "h.ply")


@pytest.mark.parametrize(
    "body, fragment",
    [
        ("vertex 0 0 0\nvertex 1 x 0\nvertex 1 1 0\n", 'line 5: "vertex" expects 3 numbers'),
        ("vertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\n",
         "line 7: a loop of more than 3 vertices"),
    ],
)  # fmt: skip
def test07v_ascii_stl_mistakes_name_their_line(tmp_path, body, fragment):
    """Sweep 17: numpy's "could not convert string to float" and "cannot reshape array of
    size 4 into shape (3)" were the messages; a file cut inside a facet said "the file
    holds no triangles"."""
    from raytrace.geometry.shapes import MeshFileError, read_mesh_file

    text = f"solid q\nfacet normal 0 0 1\nouter loop\n{body}endloop\nendfacet\nendsolid q\n"
    (tmp_path / "a.stl").write_text(text)
    with pytest.raises(MeshFileError, match=re.escape(fragment)):
        read_mesh_file(tmp_path / "a.stl")
    (tmp_path / "t.stl").write_text("solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n")
    with pytest.raises(MeshFileError, match="the file ends inside the facet of line 2"):
        read_mesh_file(tmp_path / "t.stl")
