"""Mesh files with their own materials (OBJ + MTL, glTF), the other mesh formats through
trimesh, the quick look of any mesh file and its conversion to TOML.

Every file is written by the tests themselves (OBJ and MTL as text, glTF as JSON with a
data-URI buffer, PLY/STL/OFF/GLB by trimesh's exporters)."""

from __future__ import annotations

import base64
import dataclasses
import json
import math
import textwrap
from pathlib import Path

import numpy as np
import pytest
from conftest import SCENES

from raytrace import geometry
from raytrace.cli import main
from raytrace.cli.convert import MESH_SUFFIXES as CONVERT_SUFFIXES
from raytrace.colour import linear_to_srgb
from raytrace.errors import SceneError
from raytrace.film import write_png
from raytrace.geometry import shapes
from raytrace.renderer import render
from raytrace.scene import load_scene, mtl, scene_from_dict
from raytrace.scene import model as scene_model
from raytrace.scene.mtl import DEFAULT_MATERIAL
from raytrace.scene.quicklook import LIGHTS, quicklook_dict

HAS_IMAGE_TEXTURES = hasattr(scene_model, "ImageTexture")


def write(path, text: str):
    path.write_text(textwrap.dedent(text).lstrip())
    return path


# A camera on +z looking at the origin, a light in front: for the small renders below.
VIEW = """
[render]
width = {w}
height = {h}
spp = 1
jitter = false
ambient = 0.25
background = 0.1

[camera]
type = "orthographic"
position = [0, 0, 10]
look_at = [0, 0, 0]
view_height = {vh}

[[lights]]
type = "point"
position = [0.5, 1.5, 4]
intensity = 40
"""


def quads_obj(names, y0=-0.5, width=1.0, gap=0.25, mtllib="x.mtl", height=1.0):
    """An OBJ of one unit quad per name, side by side along x, each with its usemtl, with
    texture coordinates and one vertex normal (+z)."""
    lines = [f"mtllib {mtllib}"] if mtllib else []
    x0 = -(len(names) * (width + gap) - gap) / 2
    for k, _ in enumerate(names):
        a = x0 + k * (width + gap)
        for x, y in ((a, y0), (a + width, y0), (a + width, y0 + height), (a, y0 + height)):
            lines.append(f"v {x!r} {y!r} 0")
    lines += ["vt 0 0", "vt 1 0", "vt 1 1", "vt 0 1", "vn 0 0 1"]
    for k, name in enumerate(names):
        b = 4 * k + 1
        lines.append(f"usemtl {name}")
        lines.append(f"f {b}/1/1 {b + 1}/2/1 {b + 2}/3/1 {b + 3}/4/1")
    return "\n".join(lines) + "\n"


# ------------------------------------------------------------------------ 1. illum 0-7
ILLUM_MTL = """
# one material per illumination model
newmtl i0
Kd 0.8 0.4 0.2
illum 0
newmtl i1
Ka 0.5 0.5 0.5
Kd 0.8 0.4 0.2
Ks 0.5 0.5 0.5
illum 1
newmtl i2
Kd 0.8 0.4 0.2
Ks 0.5 0.5 0.5
Ns 64
illum 2
newmtl i3
Kd 0.2 0.4 0.8
Ks 0.5 0.5 0.5
Ns 128
illum 3
newmtl i4
Kd 0.2 0.4 0.8
Ks 0.25 0.25 0.25
Ns 128
d 0.5
Tf 1 0.5 0.5
illum 4
newmtl i5
Kd 0.4 0.4 0.4
Ks 0.5 0.5 0.5
Ns 32
Ni 1.5
illum 5
newmtl i6
Kd 0.1 0.1 0.1
Ks 0.5 0.5 0.5
Ns 32
Ni 1.25
Tf 1 0.8 0.6
illum 6
newmtl i7
Kd 0.1 0.1 0.1
Ks 0.5 0.5 0.5
Ns 32
Ni 1.5
Tf 0.5 1 1
illum 7
"""

# The same materials written by hand from the README's table.
ILLUM_TOML = """
[materials.i0]
ambient = [0.8, 0.4, 0.2]
twosided = true

[materials.i1]
diffuse = [0.8, 0.4, 0.2]
ambient = [0.5, 0.5, 0.5]
twosided = true

[materials.i2]
diffuse = [0.8, 0.4, 0.2]
specular = [0.5, 0.5, 0.5]
shininess = 16
phong = "classic"
twosided = true

[materials.i3]
diffuse = [0.2, 0.4, 0.8]
specular = [0.5, 0.5, 0.5]
shininess = 32
phong = "classic"
mirror = [0.5, 0.5, 0.5]
twosided = true

[materials.i4]
diffuse = [0.1, 0.2, 0.4]
specular = [0.125, 0.125, 0.125]
shininess = 32
phong = "classic"
mirror = [0.125, 0.125, 0.125]
transmission = [0.5, 0.25, 0.25]
ior = 1

[materials.i5]
diffuse = [0.4, 0.4, 0.4]
specular = [0.5, 0.5, 0.5]
shininess = 8
phong = "classic"
mirror = [0.5, 0.5, 0.5]
fresnel = true
transmission = 0
ior = 1.5

[materials.i6]
diffuse = [0.1, 0.1, 0.1]
specular = [0.5, 0.5, 0.5]
shininess = 8
phong = "classic"
mirror = [0.5, 0.5, 0.5]
transmission = [0.5, 0.4, 0.3]
ior = 1.25

[materials.i7]
diffuse = [0.1, 0.1, 0.1]
specular = [0.5, 0.5, 0.5]
shininess = 8
phong = "classic"
mirror = [0.5, 0.5, 0.5]
fresnel = true
transmission = [0.25, 0.5, 0.5]
ior = 1.5
"""

BACKDROP = """
[materials.wall]
checker = {colors = [0.9, 0.1], scale = 8}

[[objects]]
type = "rectangle"
material = "wall"
transform = [{scale = 6}, {translate = [0, 0, -2]}]
"""


def test01_every_illum_model_renders_as_its_hand_written_toml(tmp_path):
    names = [f"i{k}" for k in range(8)]
    write(tmp_path / "x.mtl", ILLUM_MTL)
    (tmp_path / "x.obj").write_text(quads_obj(names))
    view = VIEW.format(w=80, h=16, vh=2.0)
    # the file's materials (no material key) ...
    a = write(tmp_path / "a.toml", view + BACKDROP + '[[objects]]\ntype = "mesh"\nfile = "x.obj"\n')
    # ... and the same faces with the hand-written materials
    objs = "".join(
        f'[[objects]]\ntype = "mesh"\nfile = "x.obj"\nfile_material = "{n}"\nmaterial = "{n}"\n'
        for n in names
    )
    b = write(tmp_path / "b.toml", view + ILLUM_TOML + BACKDROP + objs)
    sa, sb = load_scene(a), load_scene(b)
    for n in names:
        got = dataclasses.replace(sa.materials[f"x.obj:{n}"], name=n)
        assert got == sb.materials[n], n
    fa, fb = render(sa).film, render(sb).film
    assert np.array_equal(fa, fb)
    # every model shows something of its own: the eight quads differ from one another
    img = render(sa).image
    cols = [img[8, 4 + 10 * k : 6 + 10 * k].mean(axis=0) for k in range(8)]
    assert len({tuple(np.round(c, 4)) for c in cols}) == 8


def test01b_illum_0_is_kd_under_ambient_light_1(tmp_path):
    write(tmp_path / "x.mtl", "newmtl flat\nKd 0.25 0.5 0.75\nillum 0\n")
    (tmp_path / "x.obj").write_text(quads_obj(["flat"]))
    view = VIEW.format(w=8, h=8, vh=0.5).replace("ambient = 0.25", "ambient = 1")
    s = load_scene(
        write(tmp_path / "s.toml", view + '[[objects]]\ntype = "mesh"\nfile = "x.obj"\n')
    )
    img = render(s).image
    assert np.allclose(img, [0.25, 0.5, 0.75], rtol=1e-6)


def test01c_dissolve_tr_and_defaults(tmp_path):
    write(
        tmp_path / "x.mtl",
        """
        newmtl tr
        Kd 0.5 0.5 0.5
        Tr 0.75
        newmtl plain
        Kd 0.5 0.5 0.5
        newmtl bare
        """,
    )
    (tmp_path / "x.obj").write_text(quads_obj(["tr", "plain", "bare"]))
    s = load_scene(write(tmp_path / "s.toml", VIEW.format(w=4, h=4, vh=1) + MESH_OBJ))
    tr, plain, bare = (s.materials[f"x.obj:{n}"] for n in ("tr", "plain", "bare"))
    # Tr = 1 - d: d = 0.25 scales the surface terms, transmission 1 - d at ior 1
    assert tr.diffuse == (0.125, 0.125, 0.125) and tr.transmission == (0.75, 0.75, 0.75)
    assert tr.ior == 1.0 and tr.phong == "classic"
    # illum left out: 2; keys left out: the scene's defaults; opaque: two-sided
    assert plain.phong == "classic" and plain.specular == (0.0, 0.0, 0.0)
    assert plain.shininess == 32.0 and plain.ambient is None and plain.twosided
    assert bare.diffuse == (0.0, 0.0, 0.0) and bare.twosided


MESH_OBJ = '[[objects]]\ntype = "mesh"\nfile = "x.obj"\n'


# ------------------------------------------------------------------------ 2. face groups
def test02_per_face_groups_keep_their_materials(tmp_path):
    write(tmp_path / "x.mtl", "newmtl red\nKd 1 0 0\nillum 1\nnewmtl blue\nKd 0 0 1\nillum 1\n")
    # two quads side by side, the left red, the right blue, in one OBJ
    (tmp_path / "x.obj").write_text(quads_obj(["red", "blue"], y0=-1, width=2, gap=0, height=2))
    view = VIEW.format(w=32, h=16, vh=2.0).replace("ambient = 0.25", "ambient = 0")
    s = load_scene(write(tmp_path / "s.toml", view + MESH_OBJ))
    assert [o.name for o in s.objects] == ["mesh0:red", "mesh0:blue"]
    assert [o.material for o in s.objects] == ["x.obj:red", "x.obj:blue"]
    img = render(s).image
    left, right = img[:, :15], img[:, 17:]
    assert np.all(left[..., 0] > 0.05) and np.all(left[..., 1:] == 0)
    assert np.all(right[..., 2] > 0.05) and np.all(right[..., :2] == 0)


def test02b_material_overrides_file_material_selects_and_names_are_unique(tmp_path):
    write(tmp_path / "x.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n")
    (tmp_path / "x.obj").write_text(quads_obj(["red", "blue"]))
    (tmp_path / "sub").mkdir()
    write(tmp_path / "sub" / "x.mtl", "newmtl red\nKd 0 1 0\n")
    (tmp_path / "sub" / "x.obj").write_text(quads_obj(["red"]))
    text = VIEW.format(w=4, h=4, vh=1) + textwrap.dedent(
        """
        [materials.grey]
        diffuse = 0.5

        [[objects]]
        type = "mesh"
        file = "x.obj"
        material = "grey"

        [[objects]]
        type = "mesh"
        file = "x.obj"
        file_material = "blue"
        material = "grey"

        [[objects]]
        type = "mesh"
        file = "x.obj"
        file_material = "red"

        [[objects]]
        type = "mesh"
        file = "sub/x.obj"
        """
    )
    s = load_scene(write(tmp_path / "s.toml", text))
    assert [o.material for o in s.objects] == ["grey", "grey", "x.obj:red", "sub/x.obj:red"]
    assert "file_material" not in s.objects[0].params
    assert s.objects[1].params["file_material"] == "blue"
    assert s.materials["x.obj:red"].diffuse == (1.0, 0.0, 0.0)
    assert s.materials["sub/x.obj:red"].diffuse == (0.0, 1.0, 0.0)
    g = geometry.build(s)
    assert g.nprims.tolist() == [4, 2, 2, 2]


def test02c_each_mesh_file_is_read_once_per_build(tmp_path, monkeypatch):
    write(tmp_path / "x.mtl", "newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 1 0\nnewmtl c\nKd 0 0 1\n")
    (tmp_path / "x.obj").write_text(quads_obj(["a", "b", "c"]))
    s = load_scene(write(tmp_path / "s.toml", VIEW.format(w=4, h=4, vh=1) + MESH_OBJ * 2))
    assert len(s.objects) == 6
    calls = []
    real = shapes._read
    monkeypatch.setattr(shapes, "_read", lambda *a: calls.append(a) or real(*a))
    monkeypatch.setattr(shapes, "_LAST", None)
    geometry.build(s)
    assert len(calls) == 1


def test02d_faces_without_usemtl_get_the_default_material(tmp_path):
    write(tmp_path / "x.mtl", "newmtl red\nKd 1 0 0\n")
    text = "mtllib x.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nusemtl red\nf 2 4 3\n"
    (tmp_path / "x.obj").write_text(text)
    s = load_scene(write(tmp_path / "s.toml", VIEW.format(w=4, h=4, vh=1) + MESH_OBJ))
    assert [o.material for o in s.objects] == ["x.obj", "x.obj:red"]
    assert s.objects[0].params["file_material"] == ""
    m = s.materials["x.obj"]
    assert m.diffuse == (DEFAULT_MATERIAL["diffuse"],) * 3 and m.twosided


# ------------------------------------------------------------------------ 3. warnings
def test03_unknown_keys_warn_once_per_key_naming_file_and_line(tmp_path, capsys):
    write(
        tmp_path / "x.mtl",
        """
        newmtl a
        Kd 1 0 0
        Ke 0.1 0.1 0.1
        Pr 0.5
        newmtl b
        Kd 0 1 0
        Ke 0.2 0.2 0.2
        map_Bump bump.png
        """,
    )
    (tmp_path / "x.obj").write_text(quads_obj(["a", "b"]))
    text = VIEW.format(w=4, h=4, vh=1) + MESH_OBJ * 2  # the MTL is read once per scene
    load_scene(write(tmp_path / "s.toml", text))
    err = capsys.readouterr().err.strip().splitlines()
    mtl = str(tmp_path / "x.mtl")
    assert err == [
        f'{mtl}: line 3: warning: "Ke" ignored (not in raytrace\'s MTL mapping: README, '
        '"Mesh files")',
        f'{mtl}: line 4: warning: "Pr" ignored (not in raytrace\'s MTL mapping: README, '
        '"Mesh files")',
        f'{mtl}: line 8: warning: "map_Bump" ignored (not in raytrace\'s MTL mapping: '
        'README, "Mesh files")',
    ]


def test03b_map_kd_becomes_a_texture_and_options_warn(tmp_path, capsys):
    write(
        tmp_path / "x.mtl", "newmtl t\nKd 0.5 0.5 0.5\nmap_Kd -s 2 2 1 -clamp on wood grain.png\n"
    )
    (tmp_path / "x.obj").write_text(quads_obj(["t"]))
    from raytrace.scene.mtl import MaterialReader

    mm = MaterialReader().read(tmp_path / "x.obj")
    assert mm.materials["t"] == {
        "texture": {"file": str((tmp_path / "wood grain.png").resolve())},
        "phong": "classic",
        "twosided": True,
    }
    err = capsys.readouterr().err
    assert 'line 3: warning: "map_Kd" option "-s" ignored' in err
    assert 'option "-clamp" ignored' in err
    # an unknown option and its numbers are no part of the name; a Windows path is found;
    # an on/off option given a file name says so
    (tmp_path / "tex").mkdir()
    write(tmp_path / "x.mtl", "newmtl t\nmap_Kd -zz 1 2 tex\\wood.png\n")
    (tmp_path / "tex" / "wood.png").write_bytes(b"")
    mm = MaterialReader().read(tmp_path / "x.obj")
    assert mm.materials["t"]["texture"]["file"] == str((tmp_path / "tex" / "wood.png").resolve())
    assert 'option "-zz" unknown (not in the MTL format), ignored' in capsys.readouterr().err
    write(tmp_path / "x.mtl", "newmtl t\nmap_Kd -clamp wood.png\n")
    with pytest.raises(SceneError, match='"map_Kd" option "-clamp" expects on or off, got "wood'):
        MaterialReader().read(tmp_path / "x.obj")


@pytest.mark.skipif(not HAS_IMAGE_TEXTURES, reason="image textures are not in the model yet")
def test03c_map_kd_texture_renders_and_converts(tmp_path):
    import OpenImageIO as oiio

    img = np.zeros((4, 4, 3), np.uint8)
    img[:, :2] = (255, 0, 0)
    img[:, 2:] = (0, 0, 255)
    out = oiio.ImageOutput.create(str(tmp_path / "tex.png"))
    out.open(str(tmp_path / "tex.png"), oiio.ImageSpec(4, 4, 3, oiio.UINT8))
    out.write_image(img)
    out.close()
    write(tmp_path / "x.mtl", "newmtl t\nmap_Kd tex.png\nillum 1\n")
    (tmp_path / "x.obj").write_text(quads_obj(["t"]))
    s = load_scene(write(tmp_path / "s.toml", VIEW.format(w=16, h=16, vh=1.0) + MESH_OBJ))
    im = render(s).image
    # texel centres at u = 1/8, 3/8 (red), 5/8, 7/8 (blue): pixels 3 and 12 (u = 7/32, 25/32)
    assert im[8, 3, 0] > 0 and im[8, 3, 2] == 0  # the left half red
    assert im[8, 12, 2] > 0 and im[8, 12, 0] == 0  # the right half blue
    (tmp_path / "conv").mkdir()
    assert main(["convert", str(tmp_path / "x.obj"), "-o", str(tmp_path / "conv/x.toml")]) == 0
    text = (tmp_path / "conv/x.toml").read_text()
    assert 'file = "../tex.png"' in text


# ------------------------------------------------------------------------ 4. errors
@pytest.mark.parametrize(
    "mtl, line, fragment",
    [
        ("newmtl a\nKd 1 x 1\n", 2, '"Kd" expects a colour r [g b] (1 or 3 numbers), got "1 x 1"'),
        ("newmtl a\nKd 1 1\n", 2, "1 or 3 numbers"),
        ("newmtl a\nKs -1 0 0\n", 2, "colour components in [0, 1e+09]"),
        ("newmtl a\nNs lots\n", 2, '"Ns" expects a number'),
        ("newmtl a\nd 2\n", 2, '"d" expects a number in [0, 1]'),
        ("newmtl a\nillum 11\n", 2, "illumination model 0 ... 10"),
        ("newmtl a\nillum 2.5\n", 2, "illumination model"),
        ("Kd 1 1 1\nnewmtl a\n", 1, '"Kd" before any "newmtl"'),
        ("newmtl a\nmap_Kd\n", 2, '"map_Kd" expects a file name'),
        # out of the scene's own bounds: the loader's message, located in the MTL
        ("# big\nnewmtl a\nKs 1 1 1\nNs 5e7\n", 4, '"Ns 5e7" gives shininess: expected'),
        ("newmtl a\nNi 0.0001\nillum 6\n", 2, '"Ni 0.0001" gives ior: expected a number >='),
    ],
)
def test04_malformed_mtl_values_name_the_file_and_line(tmp_path, mtl, line, fragment):
    (tmp_path / "x.mtl").write_text(mtl)
    (tmp_path / "x.obj").write_text(quads_obj(["a"]))
    p = write(tmp_path / "s.toml", VIEW.format(w=4, h=4, vh=1) + MESH_OBJ)
    with pytest.raises(SceneError) as e:
        load_scene(p)
    assert str(e.value).startswith(f"{tmp_path / 'x.mtl'}: line {line}: "), str(e.value)
    assert fragment in str(e.value)


def test04b_obj_references_that_do_not_resolve(tmp_path, capsys):
    view = VIEW.format(w=4, h=4, vh=1)
    (tmp_path / "x.obj").write_text(quads_obj(["a"], mtllib="nothere.mtl"))
    p = write(tmp_path / "s.toml", view + MESH_OBJ)
    with pytest.raises(SceneError, match=r"x\.obj: line 1: mtllib \"nothere\.mtl\": not found"):
        load_scene(p)
    write(tmp_path / "x.mtl", "newmtl b\nKd 1 1 1\n")
    (tmp_path / "x.obj").write_text(quads_obj(["a"]))
    with pytest.raises(SceneError) as e:
        load_scene(p)
    assert f"{tmp_path / 'x.obj'}: line 11: " in str(e.value)
    assert 'usemtl "a": no material of that name in x.mtl (defined: "b")' in str(e.value)
    (tmp_path / "x.obj").write_text(quads_obj(["a"], mtllib=None))  # (said "in no mtllib")
    with pytest.raises(SceneError, match=r'usemtl "a": no material of that name \(the file names'
                       r" no mtllib\)"):  # fmt: skip
        load_scene(p)
    # the quick look warns instead (the library missing, then its material)
    (tmp_path / "x.obj").write_text(quads_obj(["a"], mtllib="nothere.mtl"))
    capsys.readouterr()
    load_scene(tmp_path / "x.obj")
    said = capsys.readouterr().err
    assert "(none of its mtllib files could be read)" in said and "names no mtllib" not in said
    (tmp_path / "x.obj").write_text(quads_obj(["a"]))
    # the quick look warns instead and uses the default material
    s = load_scene(tmp_path / "x.obj")
    assert s.materials["x.obj:a"].diffuse == (0.6, 0.6, 0.6)


def test04c_mesh_objects_that_say_too_little_or_too_much(tmp_path, write_scene):
    import trimesh

    trimesh.creation.box().export(tmp_path / "box.ply")
    view = VIEW.format(w=4, h=4, vh=1)
    with pytest.raises(SceneError, match=r"objects\[0\]\.material: missing required key: box\.ply"):
        load_scene(write(tmp_path / "s.toml", view + '[[objects]]\ntype="mesh"\nfile="box.ply"\n'))
    write(tmp_path / "x.mtl", "newmtl a\nKd 1 1 1\n")
    (tmp_path / "x.obj").write_text(quads_obj(["a"]))
    obj = '[[objects]]\ntype = "mesh"\nfile = "x.obj"\nfile_material = "b"\n'
    with pytest.raises(SceneError, match=r"objects\[0\]\.file_material: x\.obj has no faces of "):
        load_scene(write(tmp_path / "s.toml", view + obj))
    clash = '[materials."x.obj:a"]\ndiffuse = 1\n'
    with pytest.raises(SceneError, match=r"objects\[0\]\.file: .*defines a material of that name"):
        load_scene(write(tmp_path / "s.toml", view + clash + MESH_OBJ))
    with pytest.raises(SceneError, match=r"objects\[0\]\.file: unsupported mesh format"):
        (tmp_path / "x.dae").write_text("<x/>")
        load_scene(write(tmp_path / "s.toml", view + MESH_OBJ.replace("x.obj", "x.dae")))


def test04d_expanded_objects_keep_the_index_of_their_entry(tmp_path):
    write(tmp_path / "x.mtl", "newmtl a\nKd 1 1 1\nnewmtl b\nKd 1 1 1\n")
    (tmp_path / "x.obj").write_text(quads_obj(["a", "b"]))
    far = "transform = [{scale = 1e12}, {translate = [9e11, 0, 0]}]\n"
    s = load_scene(write(tmp_path / "s.toml", VIEW.format(w=4, h=4, vh=1) + MESH_OBJ * 2 + far))
    assert [o.index for o in s.objects] == [0, 0, 1, 1]
    with pytest.raises(SceneError, match=r"objects\[1\]: a vertex reaches"):
        geometry.build(s)


# ------------------------------------------------------------------------ 5. glTF
def gltf(path, prims, materials=None, images=None, node_matrix=None, extra_textures=False):
    """Write a glTF of triangle primitives ``(vertices (n, 3), faces (m, 3), material
    index or None, normals or None)`` into one data-URI buffer."""
    blob = b""
    views, accessors, primitives = [], [], []

    def add(array, ctype, kind):
        nonlocal blob
        data = np.ascontiguousarray(array).tobytes()
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
        blob += data + b"\0" * (-len(data) % 4)
        acc = {"bufferView": len(views) - 1, "componentType": ctype, "count": len(array)}
        acc["type"] = kind
        if kind == "VEC3" and ctype == 5126:
            acc["min"] = np.min(array, axis=0).tolist()
            acc["max"] = np.max(array, axis=0).tolist()
        accessors.append(acc)
        return len(accessors) - 1

    for v, f, mat, n, uv in prims:
        attrs = {"POSITION": add(np.asarray(v, "<f4"), 5126, "VEC3")}
        if n is not None:
            attrs["NORMAL"] = add(np.asarray(n, "<f4"), 5126, "VEC3")
        if uv is not None:
            attrs["TEXCOORD_0"] = add(np.asarray(uv, "<f4"), 5126, "VEC2")
        p = {"attributes": attrs, "indices": add(np.asarray(f, "<u4").ravel(), 5125, "SCALAR")}
        if mat is not None:
            p["material"] = mat
        primitives.append(p)
    node = {"mesh": 0}
    if node_matrix is not None:
        node["matrix"] = np.asarray(node_matrix, float).T.ravel().tolist()  # column-major
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [node],
        "meshes": [{"primitives": primitives}],
        "buffers": [
            {
                "byteLength": len(blob),
                "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode(),
            }
        ],
        "bufferViews": views,
        "accessors": accessors,
    }
    if materials is not None:
        doc["materials"] = materials
    if images is not None:
        doc["images"] = images
        doc["textures"] = [{"source": k} for k in range(len(images))]
    path.write_text(json.dumps(doc))
    return path


QUAD_V = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float)
QUAD_F = np.array([[0, 1, 2], [0, 2, 3]])
QUAD_UV = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)


def test05_gltf_pbr_maps_to_the_nearest_whitted_material(tmp_path, capsys):
    mats = [
        {
            "name": "paint",
            "pbrMetallicRoughness": {
                "baseColorFactor": [0.8, 0.4, 0.2, 1.0],
                "metallicFactor": 0.0,
                "roughnessFactor": 0.5,
            },
        },
        {
            "name": "gold",
            "pbrMetallicRoughness": {
                "baseColorFactor": [1.0, 0.75, 0.25, 1.0],
                "roughnessFactor": 0.25,
            },
            "doubleSided": True,
            "emissiveFactor": [0, 0, 0],
        },
        {
            "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 0.25], "metallicFactor": 0},
            "alphaMode": "BLEND",
            "normalTexture": {"index": 0},
        },
        {"name": "paint"},  # the name taken: "paint#3"; glTF's defaults: metal 1, rough 1
    ]
    prims = [(QUAD_V + [3 * k, 0, 0], QUAD_F, k, None, None) for k in range(4)] + [
        (QUAD_V + [12, 0, 0], QUAD_F, None, None, None)
    ]
    p = gltf(tmp_path / "m.gltf", prims, mats)
    text = VIEW.format(w=4, h=4, vh=1) + '[[objects]]\ntype = "mesh"\nfile = "m.gltf"\n'
    s = load_scene(write(tmp_path / "s.toml", text))
    assert [o.material for o in s.objects] == [
        "m.gltf:paint",
        "m.gltf:gold",
        "m.gltf:material2",
        "m.gltf:paint#3",
        "m.gltf",
    ]
    paint, gold, glass, bare = (s.materials[o.material] for o in s.objects[:4])
    # dielectric: F0 = 0.04 split by roughness between the lights (the rough share) and
    # the mirror; the rough share split between Lambert and Phong by the fitted table
    # (r = 0.5 is a row of it; r = 0.25 lies between the rows at 0 and 0.3)
    assert mtl.rough_split(0.5) == (0.155, 0.815)
    assert np.allclose(paint.diffuse, np.array([0.8, 0.4, 0.2]) + 0.02 * 0.155)
    assert np.allclose(paint.specular, 0.02 * 0.815) and np.allclose(paint.mirror, 0.02)
    alpha = 0.25
    assert math.isclose(paint.shininess, (2 / alpha**2 - 2) / 4)
    assert paint.phong == "normalized" and not paint.twosided
    # metal: F0 = baseColor; its diffuse is the Lambertian part of the rough share only
    f0 = np.array([1, 0.75, 0.25])
    kd, ks = 0.116 * 0.25 / 0.3, 1 + (0.95 - 1) * 0.25 / 0.3
    assert np.allclose(gold.diffuse, f0 * 0.25 * kd) and gold.twosided
    assert np.allclose(gold.specular, f0 * 0.25 * ks)
    assert np.allclose(gold.mirror, f0 * 0.75)
    # BLEND: see-through 1 - alpha at ior 1, the rest times alpha
    assert np.allclose(glass.transmission, 0.75) and glass.ior == 1.0
    assert np.allclose(glass.diffuse, 0.25 * (0.5 + 0.04 * 1.0 * 0.338))
    # glTF's defaults, metal 1 and rough 1: the table's last row, all of it Lambertian
    assert np.allclose(bare.diffuse, 0.338) and np.allclose(bare.specular, 0.0)
    assert np.allclose(bare.mirror, 0.0) and bare.shininess == 0.0
    err = capsys.readouterr().err
    assert f'{p}: materials[2]: warning: "normalTexture" ignored' in err
    assert "emissiveFactor" not in err
    assert geometry.build(s).nprims.tolist() == [2, 2, 2, 2, 2]


def _as_table(m) -> dict:
    return {"diffuse": list(m.diffuse), "specular": list(m.specular), "shininess": m.shininess}


def test05a_rough_gltf_materials_against_mitsubas_ggx(tmp_path):
    # glTF's default material (metal 1, rough 1: any material without factors) on a
    # sphere under eight directional lights, rendered by raytrace through the mapping and
    # by Mitsuba 3 as the GGX roughconductor it stands for.  The Phong lobe alone (the
    # mapping before the fitted table: n = 0) put 2.25x Mitsuba's light on the sphere
    # and left a fifth of the lit pixels black: that is the negative control
    from raytrace.validation import rough_fit as rf

    p = gltf(tmp_path / "m.gltf", [(QUAD_V, QUAD_F, 0, None, None)], [{"name": "bare"}])
    text = VIEW.format(w=4, h=4, vh=1) + '[[objects]]\ntype = "mesh"\nfile = "m.gltf"\n'
    bare = load_scene(write(tmp_path / "s.toml", text)).materials[f"{p.name}:bare"]
    old = {"specular": 1.0, "shininess": 0.0}
    size = 48
    keep = rf.inside_mask(size)
    m, ours, before, cos = [], [], [], []
    for light in rf.LIGHTS:
        m.append(rf.mitsuba_sphere(1.0, light, size)[keep])
        ours.append(rf.ours_sphere(_as_table(bare), light, size)[keep])
        before.append(rf.ours_sphere(old, light, size)[keep])
        cos.append(rf.cos_light(size, light)[keep])
    m, ours, before, cos = map(np.concatenate, (m, ours, before, cos))

    def l1(x):
        return np.abs(x - m).sum() / m.sum()

    assert l1(ours) < 0.2 and 0.9 < ours.sum() / m.sum() < 1.1
    # every pixel, away from the terminator (N.L > 0.1 at the pixel's centre: there a
    # pixel's average, Mitsuba's, and a sample in it part most under GGX's grazing peak):
    # within 0.2 - 1.5x of Mitsuba (measured 0.24 - 1.35); a Lambertian lobe is not GGX
    away = cos > 0.1
    ratio = ours[away] / m[away]
    assert 0.2 < ratio.min() and ratio.max() < 1.5
    # the negative control: the Phong lobe alone
    assert l1(before) > 1.5 and (before[away] == 0).mean() > 0.15


@pytest.mark.parametrize("r", [0.5, 0.8, 1.0])
def test05a_the_rough_split_table_is_the_fit(r):
    # rows of GLTF_ROUGH_SPLIT are what raytrace.validation.rough_fit prints (at a
    # smaller size here), and the fit beats the Phong lobe alone
    from raytrace.validation import rough_fit as rf

    f = rf.fit(r, size=48)
    kd, ks = mtl.rough_split(r)
    assert abs(f["kd"] - kd) < 0.02 and abs(f["ks"] - ks) < 0.02
    assert f["error"] < f["phong_error"]


def test05b_gltf_normals_uvs_node_transforms_and_textures(tmp_path):
    n = np.tile([0.0, 0.0, 2.0], (4, 1))  # not unit: normalised
    m = np.eye(4)
    m[:3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]  # 90 degrees about z
    m[:3, 3] = [5, 0, 0]
    mats = [{"name": "t", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    p = gltf(
        tmp_path / "m.gltf",
        [(QUAD_V, QUAD_F, 0, n, QUAD_UV)],
        mats,
        images=[{"uri": "tex%20a.png"}],
        node_matrix=m,
    )
    mf = shapes.read_mesh_file(p)
    assert np.allclose(mf.vertices, QUAD_V @ m[:3, :3].T + [5, 0, 0])
    assert np.allclose(mf.normals, [0, 0, 1]) and np.allclose(mf.uvs[:, 0], QUAD_UV[:, 0])
    from raytrace.scene.mtl import MaterialReader

    mm = MaterialReader().read(p)
    assert mm.materials["t"]["texture"] == {"file": str((tmp_path / "tex a.png").resolve())}
    assert "diffuse" not in mm.materials["t"]


# ------------------------------------------------------------------------ 6. formats
def _meshes(tmp_path):
    """The same shape (an icosphere) in each format trimesh writes, plus files without
    normals; name -> path."""
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=2)
    sphere.vertex_normals = sphere.vertices  # a unit sphere's, so that the PLY carries them
    out = {}
    for name in ("s.ply", "s.stl", "s.off", "s.glb"):
        kwargs = {"vertex_normal": True} if name == "s.ply" else {}
        sphere.export(tmp_path / name, **kwargs)
        out[name] = tmp_path / name
    return out


def test06_formats_read_through_trimesh_with_their_normals(tmp_path):
    files = _meshes(tmp_path)
    for name, p in files.items():
        mf = shapes.read_mesh_file(p)
        assert len(mf.faces) == 320 and mf.groups == [""], name
        r = np.linalg.norm(mf.vertices, axis=1)
        assert np.allclose(r, 1.0, atol=1e-6), name
        if name == "s.ply":  # the PLY holds vertex normals: they are the file's
            assert mf.normals is not None
            assert np.allclose(mf.normals, mf.vertices / r[:, None], atol=1e-3)
        if name in ("s.stl", "s.off"):  # no vertex normals in these formats
            assert mf.normals is None
    assert CONVERT_SUFFIXES == shapes.MESH_SUFFIXES


def test06a_ply_polygons_and_texture_coordinates(tmp_path):
    head = (
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
        "property float z\nproperty float s\nproperty float t\nelement face {n}\n"
        "property list uchar int vertex_indices\nend_header\n"
        "0 0 0 0 0\n1 0 0 1 0\n1 1 0 1 1\n0 1 0 0 1\n"
    )
    cases = {"quad": ("4 0 1 2 3\n", 2), "mixed": ("3 0 1 2\n4 0 1 2 3\n", 3),
             "triangles": ("3 0 1 2\n3 0 2 3\n", 2)}  # fmt: skip
    for name, (faces, n_tri) in cases.items():
        p = tmp_path / f"{name}.ply"
        p.write_text(head.format(n=faces.count("\n")) + faces)
        mf = shapes.read_mesh_file(p)  # polygons: through trimesh.load, which triangulates
        assert len(mf.faces) == n_tri, name
        assert mf.faces.min() >= 0 and mf.faces.max() < len(mf.vertices), name
        assert mf.uvs is not None and np.allclose(mf.uvs, mf.vertices[:, :2]), name
        assert mf.normals is None, name


def test06b_the_files_normals_are_used_for_smooth_shading(tmp_path):
    p = _meshes(tmp_path)["s.ply"]
    scene = scene_from_dict(
        {
            "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
            "materials": {"m": {"diffuse": 0.5}},
            "objects": [
                {"type": "mesh", "file": str(p), "material": "m", "shading": "phong"},
                {"type": "mesh", "file": str(p), "material": "m", "shading": "flat"},
            ],
        },
        tmp_path / "s.toml",
    )
    g = geometry.build(scene)
    smooth = g.meshes[0]
    assert np.allclose(smooth.normals, smooth.vertices, atol=1e-3)  # a unit sphere's
    stl = shapes.read_mesh_file(_meshes(tmp_path)["s.stl"])
    assert stl.normals is None  # then made from the faces, as before


# ------------------------------------------------------------------------ 7. quick look
def _exposure(scene, size=96):
    """(median of the model's pixels after the sRGB transfer, image): the model's pixels
    are those a render without the ground plane covers."""
    model_only = dataclasses.replace(
        scene, objects=[o for o in scene.objects if o.name != "ground"]
    )
    img = render(scene, width=size, height=size, spp=1).image
    alpha = render(model_only, width=size, height=size, spp=1).aovs["alpha"]
    assert np.all(np.isfinite(img))
    mask = alpha > 0.5
    assert mask.sum() > 0.05 * size * size  # the model fills a good part of the frame
    return float(np.median(linear_to_srgb(np.clip(img[mask], 0, 1)))), img


#: The model's median pixel (sRGB-encoded) must lie in this band: neither dark nor
#: clipped.  The lights are set so that the default material facing the key encodes to
#: 0.88 and facing only the fill to 0.48; the medians measured are 0.76 - 0.82 (icosphere,
#: torus, the formats below, 96 px, 1 spp).  The band holds the median (0.77, linear 0.55)
#: for lights from about 8x too dim (0.29) to 1.5x too bright (0.92): a light set not
#: scaled to the model's size (a factor 100 for a 10x model) leaves it.
EXPOSED = (0.3, 0.9)


@pytest.mark.parametrize(
    "name",
    sorted(
        p.name for p in (SCENES / "meshes").iterdir() if p.suffix.lower() in shapes.MESH_SUFFIXES
    ),
)
def test07_quick_look_renders_every_demo_mesh_well_exposed(name):
    scene = load_scene(SCENES / "meshes" / name)
    assert (scene.render.width, scene.render.height) == (512, 512)
    assert scene.camera.fov == 40.0 and len(scene.lights) == len(LIGHTS)
    median, _ = _exposure(scene)
    assert EXPOSED[0] <= median <= EXPOSED[1], median


@pytest.mark.parametrize("name", ["s.ply", "s.stl", "s.off", "s.glb"])
def test07b_quick_look_of_each_format_and_of_a_mesh_without_normals(tmp_path, name):
    p = _meshes(tmp_path)[name]
    scene = load_scene(p)
    mesh = [o for o in scene.objects if o.type == "mesh"]
    assert len(mesh) == 1
    # smooth where the file has normals (the PLY), flat where it has none (STL, OFF)
    if name in ("s.stl", "s.off"):
        assert mesh[0].shading == "flat"
    if name == "s.ply":
        assert mesh[0].shading == "phong"
    median, _ = _exposure(scene)
    assert EXPOSED[0] <= median <= EXPOSED[1], median


def test07c_quick_look_exposure_does_not_depend_on_the_models_size(tmp_path):
    import trimesh

    small = trimesh.creation.box(extents=[1, 2, 0.5])
    big = small.copy()
    big.apply_scale(1000.0)
    big.apply_translation([5e4, -2e3, 7e3])
    small.export(tmp_path / "small.stl")
    big.export(tmp_path / "big.stl")
    a = render(load_scene(tmp_path / "small.stl"), width=48, height=48, spp=1).image
    b = render(load_scene(tmp_path / "big.stl"), width=48, height=48, spp=1).image
    assert np.allclose(a, b, rtol=1e-3, atol=1e-4)


def test07d_quick_look_geometry_the_stated_angles(tmp_path):
    import trimesh

    trimesh.creation.box(extents=[2, 2, 2]).export(tmp_path / "b.stl")
    data, _ = quicklook_dict(tmp_path / "b.stl")
    r = math.sqrt(3)
    eye = np.array(data["camera"]["position"])
    d = np.linalg.norm(eye)
    assert math.isclose(d, 1.1 * r / math.sin(math.radians(20)))
    assert math.isclose(math.degrees(math.asin(eye[1] / d)), 30.0)
    assert math.isclose(math.degrees(math.atan2(eye[0], eye[2])), 45.0)
    key = data["lights"][0]  # shining down from 45 degrees, 45 degrees left of the camera
    to_key = -np.array(key["direction"])
    assert key["type"] == "directional" and key["irradiance"] == 3.0
    assert math.isclose(math.degrees(math.asin(to_key[1] / np.linalg.norm(to_key))), 45.0)
    assert math.isclose(math.degrees(math.atan2(to_key[0], to_key[2])), 0.0, abs_tol=1e-9)
    ground = data["objects"][0]
    assert ground["transform"][2]["translate"][1] == pytest.approx(-1 - 1e-3 * r)


def test07d2_quick_look_of_a_large_model_and_of_one_too_large(tmp_path, capsys):
    """A model 1e5 wide had point lights of intensity E (6 r)^2 = 1e11, past the bound:
    convert failed naming a TOML it never wrote and a key the user never wrote.  Now it
    renders as the small one does; one whose camera would be past the coordinate limit
    is an error naming the mesh file."""
    from raytrace.cli import main

    (tmp_path / "big.obj").write_text("v 0 0 1e5\nv 1e5 0 0\nv 0 1e5 0\nf 1 2 3\n")
    (tmp_path / "small.obj").write_text("v 0 0 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    a = render(load_scene(tmp_path / "small.obj"), width=32, height=32, spp=1).image
    b = render(load_scene(tmp_path / "big.obj"), width=32, height=32, spp=1).image
    assert np.allclose(a, b, rtol=1e-3, atol=1e-4) and a.max() > 0.1
    (tmp_path / "huge.obj").write_text("v 0 0 1e30\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    assert main(["convert", str(tmp_path / "huge.obj")]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"{tmp_path / 'huge.obj'}: the mesh is too large for a quick look")
    assert not (tmp_path / "huge.toml").exists()


def test07e_quick_look_uses_the_files_materials(tmp_path):
    write(tmp_path / "x.mtl", "newmtl red\nKd 1 0 0\nillum 1\nnewmtl blue\nKd 0 0 1\nillum 1\n")
    (tmp_path / "x.obj").write_text(quads_obj(["red", "blue"]))
    scene = load_scene(tmp_path / "x.obj")
    mats = [o.material for o in scene.objects if o.type == "mesh"]
    assert mats == ["x.obj:red", "x.obj:blue"]
    assert scene.materials["x.obj:red"].diffuse == (1.0, 0.0, 0.0)
    assert len(scene.sha256) == 64


# ------------------------------------------------------------------------ 8. convert
def _same_scene(a, b):
    assert a.render == b.render and a.lights == b.lights and a.materials == b.materials
    for f in dataclasses.fields(a.camera):
        x, y = getattr(a.camera, f.name), getattr(b.camera, f.name)
        assert np.array_equal(x, y) if isinstance(x, np.ndarray) else x == y, f.name
    assert len(a.objects) == len(b.objects)
    for oa, ob in zip(a.objects, b.objects):
        assert np.array_equal(oa.transform, ob.transform)
        assert dataclasses.replace(oa, transform=None) == dataclasses.replace(ob, transform=None)


def test08_convert_of_a_mesh_round_trips_to_the_same_scene(tmp_path, capsys):
    write(tmp_path / "x.mtl", ILLUM_MTL)
    (tmp_path / "x.obj").write_text(quads_obj([f"i{k}" for k in range(8)]))
    meshes = _meshes(tmp_path)
    gltf(tmp_path / "m.gltf", [(QUAD_V, QUAD_F, 0, None, None)], [{"name": "a"}])
    (tmp_path / "out").mkdir()
    for src in [tmp_path / "x.obj", tmp_path / "m.gltf", *meshes.values()]:
        out = tmp_path / "out" / (src.stem + src.suffix[1:] + ".toml")
        assert main(["convert", str(src), "-o", str(out)]) == 0
        text = out.read_text()
        assert f'file = "../{src.name}"' in text  # relative to the TOML's folder
        _same_scene(load_scene(src), load_scene(out))
    assert "-> " in capsys.readouterr().out


def test08b_convert_refuses_what_it_cannot_convert(tmp_path, capsys):
    (tmp_path / "x.dae").write_text("<x/>")
    assert main(["convert", str(tmp_path / "x.dae"), "-o", str(tmp_path / "x.toml")]) == 2
    assert "expected an NFF file (.nff) or a mesh file" in capsys.readouterr().err
    p = _meshes(tmp_path)["s.stl"]
    assert main(["convert", str(p), "-o", str(tmp_path / "s.toml"), "--twosided-patches"]) == 2
    assert "NFF files only" in capsys.readouterr().err
    # the input is named for what is wrong with it (a folder was blamed on "-o .toml")
    assert main(["convert", str(tmp_path)]) == 2
    assert capsys.readouterr().err.strip() == (
        f"{tmp_path}: is a folder, expected an NFF file or a mesh file to convert"
    )
    assert main(["convert", str(p), "-o", ""]) == 2
    assert "-o: an empty value" in capsys.readouterr().err


def test08c_render_a_mesh_file_from_the_command_line(tmp_path):
    p = _meshes(tmp_path)["s.stl"]
    out = tmp_path / "s.png"
    assert main(["render", str(p), "-o", str(out), "--width", "32", "--height", "32", "-q"]) == 0
    assert out.is_file()


def test09_scan_obj_finds_statements_without_parsing_numbers():
    data = (
        b"# usemtl not this one\nmtllib a.mtl b.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
        b"  usemtl  red \nf 1 2 3\nusemtl empty\no thing\nusemtl red\nf 1 3 2\n"
    )
    scan = shapes.scan_obj(data)
    assert scan.mtllibs == [(2, "a.mtl b.mtl")]
    assert scan.groups == ["red"]  # "empty" has no faces
    assert scan.usemtl_lines == {"red": 6, "empty": 8}


@pytest.mark.parametrize(
    "text, fragment",
    [
        ("[]", "its JSON is not an object"),
        ('{"meshes": 3}', 'its "meshes" is not a list'),
        ('{"meshes": [{"primitives": 1}]}', 'a mesh without a list of "primitives"'),
        ('{"materials": 5}', 'its "materials" is not a list'),
        ("{", "its JSON does not parse"),
    ],
)
def test10_broken_gltf_files_say_what_is_wrong(tmp_path, text, fragment):
    (tmp_path / "m.gltf").write_text(text)
    view = VIEW.format(w=4, h=4, vh=1)
    obj = '[[objects]]\ntype = "mesh"\nfile = "m.gltf"\n'
    with pytest.raises(SceneError, match=r"objects\[0\]\.file: .*m\.gltf: ") as e:
        load_scene(write(tmp_path / "s.toml", view + obj))
    assert fragment in str(e.value)
    s = load_scene(
        write(
            tmp_path / "t.toml",
            view
            + "[materials.m]\ndiffuse = 1\n"
            + obj.replace('file = "m.gltf"', 'file = "m.gltf"\nmaterial = "m"'),
        )
    )
    with pytest.raises(SceneError, match=r"objects\[0\]\.file: .*m\.gltf: "):
        geometry.build(s)
    with pytest.raises(SceneError, match=r"m\.gltf: "):
        load_scene(tmp_path / "m.gltf")


def test10b_illum_8_9_10_are_approximated_with_a_warning(tmp_path, capsys):
    write(
        tmp_path / "x.mtl",
        "newmtl a\nKd 1 1 1\nKs 0.5 0.5 0.5\nillum 8\n"
        "newmtl b\nKs 0.5 0.5 0.5\nd 0.5\nillum 9\nnewmtl c\nKs 0.5 0.5 0.5\nillum 10\n",
    )
    (tmp_path / "x.obj").write_text(quads_obj(["a", "b", "c"]))
    s = load_scene(write(tmp_path / "s.toml", VIEW.format(w=4, h=4, vh=1) + MESH_OBJ))
    a, b, c = (s.materials[f"x.obj:{n}"] for n in "abc")
    assert a.specular == (0.5, 0.5, 0.5) and a.mirror == (0.0, 0.0, 0.0)
    assert b.mirror == (0.0, 0.0, 0.0) and b.transmission == (0.5, 0.5, 0.5) and b.ior == 1.0
    assert c.specular == (0.0, 0.0, 0.0)
    err = capsys.readouterr().err
    assert "line 4: warning: illum 8 is taken as illum 2" in err
    assert "illum 9 is taken as illum 4 without the mirror ray" in err
    assert "illum 10 is taken as illum 1" in err


def _damaged_gltf(tmp_path, how):
    """A valid one-quad glTF (data-URI buffer), then damaged by ``how(doc)``."""
    p = gltf(tmp_path / "m.gltf", [(QUAD_V, QUAD_F, None, None, None)])
    doc = json.loads(p.read_text())
    how(doc)
    p.write_text(json.dumps(doc))
    return p


def _external(doc, tmp_path, name, data):
    (tmp_path / name).write_bytes(data)
    doc["buffers"][0]["uri"] = name


GLTF_DAMAGE = [
    (
        "required",
        lambda d, t: d.update(extensionsRequired=["KHR_draco_mesh_compression"]),
        "extensionsRequired: KHR_draco_mesh_compression: raytrace supports no glTF extension",
    ),
    ("no-uri", lambda d, t: d["buffers"][0].pop("uri"), "buffers[0]: expected a uri"),
    (
        "http",
        lambda d, t: d["buffers"][0].update(uri="http://example.com/x.bin"),
        "expected a file name relative to the glTF or a data: URI",
    ),
    ("missing", lambda d, t: d["buffers"][0].update(uri="nope.bin"), "file not found"),
    ("short-file", lambda d, t: _external(d, t, "b.bin", b"\0" * 8), "but the data holds 8 bytes"),
    (
        "view-past",
        lambda d, t: d["bufferViews"][0].update(byteOffset=10**6),
        "bufferViews[0]: bytes 1000000",
    ),
    (
        "component",
        lambda d, t: d["accessors"][0].update(componentType=5130),
        "accessors[0].componentType: expected one of 5120",
    ),
    ("count", lambda d, t: d["accessors"][0].update(count=300), "accessors[0]: 300 elements"),
    (
        "material",
        lambda d, t: d["meshes"][0]["primitives"][0].update(material=5),
        "primitives[0].material: expected a material index below 0, got 5",
    ),
    ("cycle", lambda d, t: d["nodes"][0].update(children=[0]), "nodes[0]: its own descendant"),
    (
        "base64",
        lambda d, t: d["buffers"][0].update(uri="data:application/octet-stream;base64,!!no"),
        "buffers[0].uri: its data is not base64",
    ),
    (
        "short-data",
        lambda d, t: d["buffers"][0].update(uri="data:application/octet-stream;base64,AAAA"),
        "buffers[0]: byteLength 72, but the data holds 3 bytes",
    ),
    (
        "index-count",
        lambda d, t: d["accessors"][1].update(count=5),
        "meshes[0].primitives[0]: a triangle list (mode 4) of 5 indices; expected a multiple of 3",
    ),
    (
        "index-type",
        lambda d, t: d["meshes"][0]["primitives"][0].update(indices=0),
        "primitives[0].indices: accessors[0] holds VEC3 of component type 5126; expected SCALAR",
    ),
    (
        "uv-type",
        lambda d, t: d["meshes"][0]["primitives"][0]["attributes"].update(TEXCOORD_0=1),
        "attributes.TEXCOORD_0: accessors[1] holds SCALAR of component type 5125; expected VEC2",
    ),
    (
        "node-mesh",
        lambda d, t: d["nodes"][0].update(mesh=5),
        "nodes[0].mesh: expected a mesh index",
    ),
    ("scene", lambda d, t: d.update(scene=3), "scene: expected a scene index below 1, got 3"),
    ("roots", lambda d, t: d["scenes"][0].update(nodes=[4]), "scenes[0].nodes: expected node"),
    ("singular", lambda d, t: d["nodes"][0].update(matrix=[0.0] * 16), "nodes[0].matrix: singular"),
]


@pytest.mark.parametrize("name, how, fragment", GLTF_DAMAGE, ids=[g[0] for g in GLTF_DAMAGE])
def test10c_gltf_structure_is_checked_before_trimesh_reads_it(tmp_path, name, how, fragment):
    """What trimesh read silently wrong (a required extension, a buffer from a URL's base
    name, a singular node matrix: a blank image) or reported in its own terms
    ("AssertionError", "5130", "'uri'") names the glTF key."""
    p = _damaged_gltf(tmp_path, lambda d: how(d, tmp_path))
    with pytest.raises(ValueError) as e:
        shapes.read_mesh_file(p)
    assert fragment in str(e.value)
    good = gltf(tmp_path / "good.gltf", [(QUAD_V, QUAD_F, None, None, None)])
    assert len(shapes.read_mesh_file(good).faces) == 2


def test11_a_scene_lists_what_its_meshes_read(tmp_path):
    """Scene.input_files (the outputs refused, the reference hashes, the Dask payload)
    holds an OBJ's MTL libraries and a glTF's external buffer besides the meshes: a change
    to the buffer makes a reference stale (before, only the .gltf counted)."""
    from raytrace.validation.reference import input_files

    write(tmp_path / "x.mtl", "newmtl t\nKd 0.5 0.5 0.5\n")
    (tmp_path / "x.obj").write_text(quads_obj(["t"]))
    p = gltf(tmp_path / "m.gltf", [(QUAD_V, QUAD_F, None, None, None)])
    doc = json.loads(p.read_text())
    uri = doc["buffers"][0]["uri"]
    (tmp_path / "m.bin").write_bytes(base64.b64decode(uri.split(",", 1)[1]))
    doc["buffers"][0]["uri"] = "m.bin"
    p.write_text(json.dumps(doc))
    view = VIEW.format(w=4, h=4, vh=1)
    objs = (
        '[materials.g]\ndiffuse = 0.5\n[[objects]]\ntype = "mesh"\nfile = "x.obj"\n'
        '[[objects]]\ntype = "mesh"\nfile = "m.gltf"\nmaterial = "g"\n'
    )
    sc = load_scene(write(tmp_path / "s.toml", view + objs))
    got = {f.name for f in sc.input_files()}
    assert {"s.toml", "x.obj", "x.mtl", "m.gltf", "m.bin"} <= got
    assert {f.name for f in input_files(sc)} == got - {"s.toml"}


def test11a_gltf_uris_are_percent_decoded(tmp_path):
    """glTF URIs are percent-encoded (glTF 2.0, 2.8 "URIs"): a buffer ``my%20quad.bin``
    is the file ``my quad.bin`` - read, and listed among the scene's inputs - while a
    name written unencoded still opens, and a missing one is named."""
    p = gltf(tmp_path / "m.gltf", [(QUAD_V, QUAD_F, None, None, None)])
    doc = json.loads(p.read_text())
    blob = base64.b64decode(doc["buffers"][0]["uri"].split(",", 1)[1])
    (tmp_path / "my quad.bin").write_bytes(blob)
    for uri in ("my%20quad.bin", "my quad.bin"):
        doc["buffers"][0]["uri"] = uri
        p.write_text(json.dumps(doc))
        assert len(shapes.read_mesh_file(p).faces) == 2, uri
        assert (tmp_path / "my quad.bin").resolve() in shapes.mesh_companions(p)
    doc["buffers"][0]["uri"] = "my%20other.bin"
    p.write_text(json.dumps(doc))
    with pytest.raises(ValueError, match=r"buffers\[0\]\.uri 'my%20other\.bin': file not found"):
        shapes.read_mesh_file(p)


def test11b_each_mesh_file_is_scanned_once_however_many_objects_name_it(tmp_path, monkeypatch):
    """An OBJ of many usemtl groups becomes one object per group, all naming the same
    file: Scene.input_files looked at the file once per object (10^4 groups: minutes),
    and the group checks were list scans (quadratic).  Counted, not timed."""
    from raytrace.geometry import shapes as sh

    names = [f"m{k}" for k in range(50)]
    write(tmp_path / "x.mtl", "".join(f"newmtl {n}\nKd 0.5 0.5 0.5\n" for n in names))
    (tmp_path / "x.obj").write_text(quads_obj(names))
    sc = load_scene(write(tmp_path / "s.toml", VIEW.format(w=4, h=4, vh=1)
                          + '[[objects]]\ntype = "mesh"\nfile = "x.obj"\n'))  # fmt: skip
    assert len(sc.objects) == 50
    calls = []
    real = sh.mesh_companions
    monkeypatch.setattr(sh, "mesh_companions", lambda p: calls.append(p) or real(p))
    files = sc.input_files()
    assert [f.name for f in files] == ["s.toml", "x.obj", "x.mtl"] and len(calls) == 1


# ------------------------------------------------------------- 12. third-party files
SQUARE = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"


def test12_obj_vt_lines_of_one_to_three_numbers(tmp_path):
    """``vt u [v [w]]`` (the OBJ specification): a ``vt u`` line made trimesh return
    one-column uvs, and the build failed with a traceback; where the counts differ it
    kept the smallest for all (the v of every other line lost)."""
    for name, vts, want in (
        ("one", "vt 0\nvt 1\nvt 1\nvt 0\n", [[0, 0], [1, 0], [1, 0], [0, 0]]),
        ("mixed", "vt 0 0\nvt 1\nvt 1 1 0\nvt 0 1\n", [[0, 0], [1, 0], [1, 1], [0, 1]]),
    ):
        p = tmp_path / f"{name}.obj"
        p.write_text(SQUARE + vts + "f 1/1 2/2 3/3 4/4\n")
        mf = shapes.read_mesh_file(p)
        got = {tuple(v): tuple(uv) for v, uv in zip(mf.vertices.round(6), mf.uvs)}
        assert [got[tuple(v)] for v in np.array(QUAD_V, float)] == [tuple(w) for w in want]
        assert main(["render", str(p), "-o", str(tmp_path / f"{name}.png"), "--width", "8",
                     "--height", "6", "--spp", "1", "-q"]) == 0  # fmt: skip
    p = tmp_path / "none.obj"
    p.write_text(SQUARE + "vt 0 1 0 1\nf 1 2 3 4\n")
    with pytest.raises(ValueError, match=r'line 5: "vt" expects 1 to 3 numbers'):
        shapes.read_mesh_file(p)


@pytest.mark.parametrize("bad", ["3.1+e2", "3.1-e2", "1.2.3", "+e2", "1e", "--1", "1e+"])
def test12b_obj_numbers_must_be_numbers(tmp_path, bad):
    """trimesh's number parser read "3.1-e2" as 310 (assimp's number_formats.obj): the
    numbers of v, vt and vn lines are checked by their form; each word of the
    parametrisation is refused at its line, and the valid forms beside them are read."""
    good = "v 1e+2 2.e+1 -.5\nv +3 1E-3 4.\nv 0 0 1\nvt .5 -0.25\nvn 0 0 1\n"
    p = tmp_path / "x.obj"
    p.write_text(good + "f 1 2 3\n")
    assert shapes.read_mesh_file(p).vertices[:2].tolist() == [[100, 20, -0.5], [3, 1e-3, 4]]
    p.write_text(f"v 0 0 0\nv 1 0 0\nv 0 1 {bad}\nf 1 2 3\n")  # (read as 310 for "3.1+e2")
    with pytest.raises(ValueError, match=r'line 3: "v" expects numbers, got'):
        shapes.read_mesh_file(p)
    for word in ("v", "vt", "vn"):
        line = {"v": f"v 0 1 {bad}", "vt": f"vt 0 {bad}", "vn": f"vn 0 {bad} 1"}[word]
        p.write_text(good + line + "\nf 1 2 3\n")
        with pytest.raises(ValueError, match=rf'line 6: "{word}" expects numbers, got'):
            shapes.read_mesh_file(p)


def test12c_obj_comments_short_faces_and_missing_uvs(tmp_path, capsys):
    """A comment after a statement is a comment (trimesh counted it as numbers); a face
    of fewer than 3 vertices is skipped with a warning naming its line (it was dropped in
    silence); uv indices in a file without vt lines are an error, as they are in a file
    with too few (they were ignored)."""
    p = tmp_path / "x.obj"
    p.write_text("v -1 -1 0 # corner\nv 1 -1 0\nv 1 1 0  # another\nv -1 1 0\nf 1 2\n"
                 "f 1 2 3 4 # a quad\n")  # fmt: skip
    mf = shapes.read_mesh_file(p)
    assert len(mf.faces) == 2 and mf.vertices[0].tolist() == [-1, -1, 0]
    err = capsys.readouterr().err
    assert f"{p}: line 5: warning: 1 face line of fewer than 3 vertices" in err
    p.write_text(SQUARE.replace("v 1 1 0", "v 1 1 0 1 0 0") + "f 1 2 3 4\n")  # a vertex colour
    shapes.read_mesh_file(p)
    assert "1 vertices have a colour (v x y z r g b): not read" in capsys.readouterr().err
    p.write_text(SQUARE + "f 1/1 2/2 3/3 4/4\n")
    with pytest.raises(ValueError, match=r'line 5: "f" refers to vt 1, but the file has 0 vt'):
        shapes.read_mesh_file(p)
    p.write_text(SQUARE + "f 1//1 2//1 3//1\n")
    with pytest.raises(ValueError, match=r'line 5: "f" refers to vn 1, but the file has 0 vn'):
        shapes.read_mesh_file(p)


def test12d_a_polygon_that_winds_round_and_round_is_dropped_with_a_warning(tmp_path, capsys):
    """assimp's box_longline.obj: one face goes round a square 234 times.  Ear clipping
    gives it no triangles (as any polygon that winds round more than once); it was
    dropped in silence, and now with a warning naming its line."""
    p = tmp_path / "x.obj"
    p.write_text(SQUARE + "f " + " ".join(["1 2 3 4"] * 234) + "\nf 1 2 3\n")
    assert len(shapes.read_mesh_file(p).faces) == 1
    err = capsys.readouterr().err
    assert f"{p}: line 5: warning: 1 polygon face without area or winding round" in err
    assert "of 936 vertices" in err


def test12e_latin1_obj_mtl_and_stl_text(tmp_path):
    """A 2001 3ds Max OBJ (assimp's regr01.obj) names a material in Latin-1, and an ASCII
    STL its solid: both were refused as "binary data" (and trimesh's STL reader wanted a
    charset module).  Such text is read as Latin-1, as the MTL reader already did, and
    the material's name matches its MTL's."""
    (tmp_path / "x.mtl").write_bytes("newmtl Terraind\xe6k\nKd 0.25 0.5 0.75\n".encode("latin-1"))
    (tmp_path / "x.obj").write_bytes(
        ("mtllib x.mtl\n" + SQUARE + "usemtl Terraind\xe6k\nf 1 2 3 4\n").encode("latin-1")
    )
    sc = load_scene(write(tmp_path / "s.toml", VIEW.format(w=4, h=4, vh=1) + MESH_OBJ))
    assert [sc.materials[o.material].diffuse for o in sc.objects] == [(0.25, 0.5, 0.75)]
    stl = "solid W\xfcrfel\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
    (tmp_path / "x.stl").write_bytes(
        (stl + "vertex 0 1 0\nendloop\nendfacet\nendsolid W\xfcrfel\n").encode("latin-1")
    )
    assert len(shapes.read_mesh_file(tmp_path / "x.stl").faces) == 1
    (tmp_path / "y.obj").write_bytes(b"v 0 0 0\x00\n")
    with pytest.raises(ValueError, match="not an OBJ file: it holds binary data"):
        shapes.read_mesh_file(tmp_path / "y.obj")


def _data_uri(blob: bytes) -> dict:
    uri = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    return {"byteLength": len(blob), "uri": uri}


def _glb(doc: dict) -> bytes:
    """A GLB of a glTF document whose first buffer is a data URI: that buffer as BIN."""
    d = json.loads(json.dumps(doc))
    b0 = base64.b64decode(d["buffers"][0].pop("uri").partition(",")[2]) if "buffers" in d else b""
    text = json.dumps(d).encode()
    text += b" " * (-len(text) % 4)
    b0 += b"\0" * (-len(b0) % 4)
    body = (len(text).to_bytes(4, "little") + b"JSON" + text
            + len(b0).to_bytes(4, "little") + b"BIN\0" + b0)  # fmt: skip
    return b"glTF" + (2).to_bytes(4, "little") + (12 + len(body)).to_bytes(4, "little") + body


@pytest.mark.parametrize("suffix", [".gltf", ".glb"])
def test12g_gltf_accessors_trimesh_misreads_are_decoded(tmp_path, suffix):
    """Valid glTF that trimesh reads wrongly or not at all (sweep 12): texture
    coordinates of normalized unsigned shorts or bytes (trimesh took 0 ... 65535 as
    they are: a wrong texture, silently), a sparse accessor (its base values only), an
    accessor without bufferView (all zeros: trimesh failed with a message about its own
    variables), and a data: buffer that is not base64."""
    write_png(tmp_path / "t.png", np.full((2, 2, 3), 0.5))
    mats = [{"name": "t", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    images = [{"uri": "t.png"}]
    small = QUAD_UV * [0.25, 0.5]
    want_uv = shapes.read_mesh_file(
        gltf(tmp_path / "f.gltf", [(QUAD_V, QUAD_F, 0, None, small)], mats, images)
    ).uvs
    p = gltf(tmp_path / "m.gltf", [(QUAD_V, QUAD_F, 0, None, QUAD_UV)], mats, images)
    doc = json.loads(p.read_text())
    out = tmp_path / f"m{suffix}"

    def load(d):
        out.write_bytes(_glb(d) if suffix == ".glb" else json.dumps(d).encode())
        return shapes.read_mesh_file(out)

    plain = load(doc)
    assert plain.uvs is not None and np.ptp(want_uv) > 0.2
    for ct, top, dt in ((5123, 65535, "<u2"), (5121, 255, "<u1")):
        d = json.loads(json.dumps(doc))
        uv = np.round(small * top).astype(dt).tobytes()
        d["buffers"].append(_data_uri(uv + b"\0" * (-len(uv) % 4)))
        d["bufferViews"].append({"buffer": len(d["buffers"]) - 1, "byteLength": len(uv)})
        k = d["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"]
        d["accessors"][k].update(bufferView=len(d["bufferViews"]) - 1, componentType=ct,
                                 normalized=True)  # fmt: skip
        got = load(d)
        np.testing.assert_allclose(got.uvs, want_uv, atol=0.5 / top)
        np.testing.assert_array_equal(got.vertices, plain.vertices)
        d["accessors"][k].pop("normalized")  # integers that are not normalized: invalid
        with pytest.raises(ValueError, match=f"TEXCOORD_0: accessors.{k}. holds integers without"):
            load(d)
    # sparse: vertex 2 replaced
    d = json.loads(json.dumps(doc))
    d["buffers"].append(
        _data_uri(np.array([2], "<u4").tobytes() + np.array([0.5, 2, 0], "<f4").tobytes())
    )
    k = len(d["buffers"]) - 1
    d["bufferViews"] += [
        {"buffer": k, "byteLength": 4},
        {"buffer": k, "byteOffset": 4, "byteLength": 12},
    ]
    n = len(d["bufferViews"])
    d["accessors"][0]["sparse"] = {
        "count": 1,
        "indices": {"bufferView": n - 2, "componentType": 5125},
        "values": {"bufferView": n - 1},
    }
    want = QUAD_V.copy()
    want[2] = [0.5, 2, 0]
    np.testing.assert_array_equal(load(d).vertices, want)
    # malformed sparse objects and strides are one line naming the key (sweep 15: a
    # bufferView of -1 took the last view, float indices were taken, a stride of 4 for
    # 12-byte vertices read overlapping garbage)
    for change, fragment in (
        (lambda e: e["accessors"][0]["sparse"]["indices"].update(bufferView=-1),
         "expected a bufferView below"),
        (lambda e: e["accessors"][0]["sparse"]["indices"].update(componentType=5126),
         "sparse: expected a count of 1"),
        (lambda e: e["accessors"][0]["sparse"].update(count=9), "sparse: expected a count"),
        (lambda e: e["accessors"][0]["sparse"]["values"].update(byteOffset=8),
         "its data reach past bufferView"),
        (lambda e: e["bufferViews"][e["accessors"][0]["bufferView"]].update(byteStride=4),
         "would overlap"),
    ):  # fmt: skip
        e = json.loads(json.dumps(d))
        change(e)
        with pytest.raises(ValueError, match=fragment):
            load(e)
    # all zeros but the sparse values: no bufferView
    del d["accessors"][0]["bufferView"]
    want[[0, 1, 3]] = 0
    zeros = load(d)
    np.testing.assert_array_equal(zeros.vertices, want)
    np.testing.assert_array_equal(zeros.uvs, plain.uvs)
    # a data: buffer that is not base64 (percent-encoded bytes)
    if suffix == ".gltf":
        d = json.loads(json.dumps(doc))
        raw = base64.b64decode(d["buffers"][0]["uri"].partition(",")[2])
        d["buffers"][0]["uri"] = "data:application/gltf-buffer," + "".join(f"%{b:02X}" for b in raw)
        np.testing.assert_array_equal(load(d).vertices, plain.vertices)
    # no triangles at all, said so (was: "a face refers to a vertex that does not exist")
    with pytest.raises(ValueError, match="the file holds no triangles"):
        load({"asset": {"version": "2.0"}, "scenes": []})


def test12h_what_outside_files_hold_and_is_not_read_is_said(tmp_path, capsys):
    """Sweep 12: vertex colours of glTF and PLY files, glTF cameras and lights, and an
    OBJ's lines, points and free-form surfaces vanished without a word (an OBJ's vertex
    colours were said); MeshLab's "Tr 1" (meant as opaque) made an invisible material."""
    import trimesh

    def err_of(path):
        capsys.readouterr()
        got = shapes.read_mesh_file(path)
        return got, capsys.readouterr().err

    p = gltf(tmp_path / "m.gltf", [(QUAD_V, QUAD_F, None, None, None)])
    assert "COLOR_0" not in err_of(p)[1] and "camera" not in err_of(p)[1]  # the control
    d = json.loads(p.read_text())
    d["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = 0  # (any VEC3 accessor)
    d["cameras"] = [{"type": "perspective", "perspective": {"yfov": 1, "znear": 0.1}}]
    d["extensions"] = {"KHR_lights_punctual": {"lights": [{"type": "point"}] * 2}}
    p.write_text(json.dumps(d))
    mf, err = err_of(p)
    assert len(mf.faces) == 2
    assert "1 primitive with vertex colours (COLOR_0): not read" in err
    assert "its 1 camera and 2 KHR_lights_punctual lights: not read" in err
    m = trimesh.Trimesh(QUAD_V, QUAD_F, process=False)
    ply = tmp_path / "m.ply"
    ply.write_bytes(trimesh.exchange.ply.export_ply(m, encoding="ascii"))
    assert "colours" not in err_of(ply)[1]
    m.visual.vertex_colors = [255, 0, 0, 255]
    ply.write_bytes(trimesh.exchange.ply.export_ply(m, encoding="ascii"))
    assert "4 vertex colours (properties red green blue): not read" in err_of(ply)[1]
    text = ply.read_text().replace("property uchar green\n", "property uchar gg\n")
    ply.write_text(text.replace("property uchar blue\n", "property uchar bb\n"))
    assert "colours" not in err_of(ply)[1]  # "red" alone (sweep 15: a radius "r") is none
    obj = tmp_path / "x.obj"
    obj.write_text(SQUARE + "f 1 2 3 4\nl 1 2\nl 2 3\np 4\ncstype bezier\nsurf 0 1 0 1 1 2 3 4\n")
    mf, err = err_of(obj)
    assert len(mf.faces) == 2
    assert '2 line elements ("l"): not a polygon, skipped' in err
    assert '1 point element ("p"): not a polygon, skipped' in err
    assert '1 free-form surface element ("surf"): not a polygon, skipped' in err
    write(tmp_path / "x.mtl", "newmtl a\nKd 1 0 0\nTr 1.000000\nnewmtl b\nKd 1 0 0\nTr 0.5\n")
    obj.write_text("mtllib x.mtl\n" + SQUARE + "usemtl a\nf 1 2 3\nusemtl b\nf 1 3 4\n")
    capsys.readouterr()
    load_scene(obj)
    err = capsys.readouterr().err
    assert f'{tmp_path / "x.mtl"}: line 3: warning: "Tr 1.000000": wholly transparent' in err
    assert "MeshLab" in err and "line 6" not in err  # half transparent: nothing to say


def test12f_gltf_what_is_not_read_is_said(tmp_path, capsys):
    """Khronos and assimp samples (sweep 7a): a sparse accessor's substitution was lost
    (trimesh ignores it: the geometry came out as the base values), a triangle fan
    (mode 6) was dropped in silence, glTF 1.0 files got messages about their 2.0
    structure, and a texture's uv set, transform and wrap modes were ignored without a
    word; a texture index of -1 took the last texture (Python's negative index)."""
    p = gltf(tmp_path / "m.gltf", [(QUAD_V, QUAD_F, None, None, None)] * 2)
    doc = json.loads(p.read_text())

    def load(d):
        p.write_text(json.dumps(d))
        return shapes.read_mesh_file(p)

    d = json.loads(json.dumps(doc))
    d["accessors"][0]["sparse"] = {"count": 1, "indices": {}, "values": {}}
    with pytest.raises(ValueError, match=r"accessors\[0\]\.sparse: malformed"):
        load(d)  # (sparse accessors are read: test12g)
    d = json.loads(json.dumps(doc))
    d["meshes"][0]["primitives"][0]["mode"] = 6
    assert len(load(d).faces) == 2  # the other primitive
    err = capsys.readouterr().err
    assert f"{p}: warning: meshes[0].primitives[0].mode 6 (TRIANGLE_FAN): not read, skipped" in err
    d["meshes"][0]["primitives"][1]["mode"] = 1
    with pytest.raises(ValueError, match="the file holds no triangles"):
        load(d)
    assert "primitives[1].mode 1 (LINES): not a surface, skipped" in capsys.readouterr().err
    d = json.loads(json.dumps(doc))
    d["asset"]["version"] = "1.0"
    with pytest.raises(ValueError, match=r"asset\.version '1\.0': raytrace reads glTF 2\.0"):
        load(d)
    glb = tmp_path / "m.glb"
    glb.write_bytes(b"glTF" + (1).to_bytes(4, "little") + b"\0" * 40)
    with pytest.raises(ValueError, match="GLB version 1: raytrace reads glTF 2.0"):
        shapes.read_mesh_file(glb)
    # the texture: texCoord, an extension, a mirrored wrap, a negative index
    write_png(tmp_path / "t.png", np.full((2, 2, 3), 0.5))
    mats = [{"name": "a", "pbrMetallicRoughness": {"baseColorTexture": {
        "index": 0, "texCoord": 1, "extensions": {"KHR_texture_transform": {}}}}}]  # fmt: skip
    d = json.loads(json.dumps(doc))
    d.update(materials=mats, images=[{"uri": "t.png"}], samplers=[{"wrapS": 33648}],
             textures=[{"source": 0, "sampler": 0}])  # fmt: skip
    d["meshes"][0]["primitives"][0]["material"] = 0
    p.write_text(json.dumps(d))
    scene = VIEW.format(w=4, h=4, vh=1) + '[[objects]]\ntype = "mesh"\nfile = "m.gltf"\n'
    load_scene(write(tmp_path / "s.toml", scene))
    err = capsys.readouterr().err
    tex = f"{p}: materials[0].pbrMetallicRoughness.baseColorTexture: warning: "
    assert tex + '"texCoord" 1 ignored: the first uv set (TEXCOORD_0) is used' in err
    assert tex + '"extensions.KHR_texture_transform" ignored' in err
    assert f'{p}: samplers[0]: warning: "wrapS" 33648 (MIRRORED_REPEAT) ignored' in err
    mats[0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": -1}
    p.write_text(json.dumps(d))
    with pytest.raises(SceneError, match="baseColorTexture: refers to a texture or image"):
        load_scene(write(tmp_path / "s.toml", scene))


def test12g_mtl_statements_of_other_exporters(tmp_path, capsys):
    """Blender's material without a name ("newmtl " and "usemtl ": refused), "d -halo"
    (in the MTL format: refused), "Kd xyz" (warned, then black) and a texture named by a
    path of the exporter's machine (C:\\...\\tex.jpg beside the MTL: not found)."""
    from raytrace.scene.mtl import XYZ_TO_RGB

    write_png(tmp_path / "tex.png", np.full((2, 2, 3), 0.5))
    write(tmp_path / "x.mtl", "newmtl \nKd 0.8 0.8 0.8\nd -halo 0.5\n"
          "newmtl b\nKd xyz 0.4 0.42 0.45\nnewmtl t\nmap_Kd C:\\Users\\bob\\tex.png\n")  # fmt: skip
    (tmp_path / "x.obj").write_text(
        "mtllib x.mtl\n" + SQUARE + "usemtl \nf 1 2 3\nusemtl b\nf 1 3 4\nusemtl t\nf 2 3 4\n"
    )
    sc = load_scene(write(tmp_path / "s.toml", VIEW.format(w=4, h=4, vh=1) + MESH_OBJ))
    blank, b, t = (sc.materials[o.material] for o in sc.objects)
    assert np.allclose(blank.diffuse, 0.4) and np.allclose(blank.transmission, 0.5)  # d 0.5
    want = np.maximum(0, np.array(XYZ_TO_RGB) @ [0.4, 0.42, 0.45])
    assert np.allclose(b.diffuse, want) and want.min() > 0
    assert Path(t.texture.file).name == "tex.png"
    err = capsys.readouterr().err
    assert '"d -halo" (a dissolve that depends on the angle) read as a constant dissolve' in err
    assert '"Kd xyz 0.4 0.42 0.45" read as the linear sRGB' in err
    assert "not found; tex.png beside the MTL is used" in err


def test12h_files_without_triangles_say_what_their_header_holds(tmp_path):
    """A PLY of triangle strips (c3d's igea.ply) and a glTF naming a scene it lacks said
    only "no triangles" and "expected a scene index below 0"."""
    p = tmp_path / "s.ply"
    p.write_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                 "property float z\nelement tristrips 1\nproperty list int int vertex_indices\n"
                 "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")  # fmt: skip
    with pytest.raises(ValueError, match=r"no triangles \(its 1 triangle strips, element "
                                         "tristrips, are not read"):  # fmt: skip
        shapes.read_mesh_file(p)
    g = gltf(tmp_path / "m.gltf", [(QUAD_V, QUAD_F, None, None, None)])
    doc = json.loads(g.read_text())
    doc["scenes"] = []
    g.write_text(json.dumps(doc))
    with pytest.raises(ValueError, match="scene: 0, but the file has no scenes"):
        shapes.read_mesh_file(g)


def test12i_long_numbers_comments_on_names_and_huge_coordinates(tmp_path, capsys):
    """Sweep 8: a coordinate of 330 digits (a valid 0.5) read as NaN by the polygon check
    (inf * 0), so a concave face was fanned the naive way; "mtllib a.mtl # the lib" and
    "usemtl red # paint" (and "Kd 1 0 0 # red" in the MTL) took the comment as part of
    the name or the value; a 1e400 coordinate in a quad printed numpy warnings before the
    one-line error."""
    u = "v 0 0 0\nv 2 0 0\nv 2 2 0\nv {half} 1 0\nv 0 2 0\nf 1 2 3 4 5\n"  # a notched face
    short = tmp_path / "short.obj"
    short.write_text(u.format(half="1.5"))
    long = tmp_path / "long.obj"
    long.write_text(u.format(half="1.5" + "0" * 330))
    a, b = shapes.read_mesh_file(short), shapes.read_mesh_file(long)
    assert np.array_equal(a.faces, b.faces) and np.allclose(a.vertices, b.vertices)
    write(tmp_path / "a.mtl", "newmtl red # paint\nKd 1 0 0 # pure red\n")
    (tmp_path / "x.obj").write_text("mtllib a.mtl # the lib\n" + SQUARE + "usemtl red # paint\n"
                                    "f 1 2 3 4\n")  # fmt: skip
    sc = load_scene(write(tmp_path / "s.toml", VIEW.format(w=4, h=4, vh=1) + MESH_OBJ))
    assert [(o.material, sc.materials[o.material].diffuse) for o in sc.objects] == [
        ("x.obj:red", (1.0, 0.0, 0.0))
    ]
    capsys.readouterr()
    huge = tmp_path / "huge.obj"
    huge.write_text("v 0 0 0\nv 1e400 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")
    with pytest.raises(ValueError, match="non-finite vertex coordinates"):
        shapes.read_mesh_file(huge)
    assert "RuntimeWarning" not in capsys.readouterr().err


def test12j_vn_counts_and_xyz_outside_the_gamut(tmp_path, capsys):
    """Sweep 8: a "vn" line of 2 numbers was accepted (trimesh then took the file's
    normals as it could), and a "Kd xyz" colour outside the sRGB gamut was clipped without
    a word."""
    p = tmp_path / "x.obj"
    p.write_text(SQUARE + "vn 0 1\nf 1//1 2//1 3//1\n")
    with pytest.raises(ValueError, match=r'line 5: "vn" expects 3 numbers \(x y z\), got 2'):
        shapes.read_mesh_file(p)
    write(tmp_path / "x.mtl", "newmtl b\nKd xyz 0.25 0.5 0.75\n")
    (tmp_path / "x.obj").write_text("mtllib x.mtl\n" + SQUARE + "usemtl b\nf 1 2 3 4\n")
    sc = load_scene(write(tmp_path / "s.toml", VIEW.format(w=4, h=4, vh=1) + MESH_OBJ))
    assert min(sc.materials["x.obj:b"].diffuse) == 0.0
    assert "outside the sRGB gamut: its negative parts taken as 0" in capsys.readouterr().err


def test12k_zero_vertex_normals_warn_and_take_the_faces_normals(tmp_path, capsys):
    """Sweep 10: ``vn 0 0 0`` fell back to normals made from the faces without a word
    (TOML and NFF refuse a zero normal; a third-party file keeps rendering).  Now one
    warning line names the file and the count, and the vertex's normal is the one made
    from its faces; a file of good normals says nothing (the control)."""
    tilted = "v -1 -1 0\nv 1 -1 0\nv 1 1 1\nv -1 1 1\n"  # a plane, normal (0, -1, 2) / √5
    good = tmp_path / "good.obj"
    good.write_text(tilted + "vn 0 0 1\nf 1//1 2//1 3//1 4//1\n")
    mf = shapes.read_mesh_file(good)
    assert capsys.readouterr().err == ""
    assert np.allclose(mf.normals, [0, 0, 1])
    bad = tmp_path / "bad.obj"
    bad.write_text(tilted + "vn 0 0 1\nvn 0 0 0\nvn nan 0 1\nf 1//1 2//2 3//3 4//1\n")
    mf = shapes.read_mesh_file(bad)
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(bad) in err, err
    assert "2 vertices have normals that are zero or not finite" in err
    assert np.isnan(mf.normals).any(axis=1).sum() == 2
    sc = scene_from_dict(
        {"camera": {"position": [0, -1, 5], "look_at": [0, 0, 0]}, "materials": {"m": {}},
         "objects": [{"type": "mesh", "file": str(bad), "material": "m", "shading": "phong"}]},
        tmp_path / "s.toml",
    )  # fmt: skip
    n = geometry.object_mesh(sc.objects[0], str(tmp_path / "s.toml")).normals
    assert np.all(np.isfinite(n)) and np.allclose(np.linalg.norm(n, axis=1), 1)
    flat = np.array([0, -1, 2]) / math.sqrt(5)
    made = np.isnan(mf.normals).any(axis=1)
    assert np.allclose(n[made], flat) and np.allclose(n[~made], [0, 0, 1])


def _gltf_doc(tmp_path, **node):
    """A one-quad glTF (a data-URI buffer) whose node has the keys ``node``; its JSON."""
    p = gltf(tmp_path / "n.gltf", [(QUAD_V, QUAD_F, None, None, None)])
    doc = json.loads(p.read_text())
    doc["nodes"][0].update(node)
    return doc


@pytest.mark.parametrize(
    "node, fragment",
    [
        ({"translation": [1, 2]}, r"nodes\[0\]\.translation: expected 3 finite numbers"),
        ({"translation": "1,2,3"}, r"nodes\[0\]\.translation: expected 3 finite numbers"),
        ({"rotation": [0, 0, 0, 0]}, r"nodes\[0\]\.rotation: a quaternion of length 0"),
        ({"rotation": [0, 0, 1]}, r"nodes\[0\]\.rotation: expected 4 finite numbers"),
        ({"scale": [0, 1, 1]}, r"nodes\[0\]\.scale: \[0, 1, 1\] is singular"),
        ({"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], "translation": [1, 0, 0]},
         r"nodes\[0\]: a matrix and translation"),
        ({"matrix": [1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]},
         r"nodes\[0\]\.matrix: its last row is \[0\.5, 0\.0, 0\.0, 1\.0\]"),
    ],
)  # fmt: skip
def test12n_gltf_node_transforms_are_checked_by_key(tmp_path, node, fragment):
    """Sweep 17: a two-number translation raised numpy's "shapes (4,4) and (3,3) not
    aligned", a string one "could not convert string to float"; a matrix beside a
    translation had both applied, a zero quaternion was the identity, a zero scale and
    a projective row were taken in silence.  Each is one line naming the node's key;
    the same file with a valid node reads (the control)."""
    p = tmp_path / "n.gltf"
    p.write_text(json.dumps(_gltf_doc(tmp_path, **node)))
    with pytest.raises(shapes.MeshFileError, match=fragment):
        shapes.read_mesh_file(p)
    p.write_text(json.dumps(_gltf_doc(tmp_path, translation=[1, 2, 3], rotation=[0, 0, 0, 1])))
    assert np.allclose(shapes.read_mesh_file(p).vertices, QUAD_V + [1, 2, 3])


def test12o_gltf_attributes_morph_targets_skins_and_buffers_above(tmp_path, capsys):
    """Sweep 17: a TEXCOORD_0 of 2 elements beside 4 positions was dropped in silence (a
    one-line error now: glTF asks for equal counts); morph targets with weights and a
    skin were ignored without a word (warnings now: neither is read); a buffer in a
    folder above the file (``../buffers/q.bin``, a relative URI) was refused in
    trimesh's words."""
    doc = _gltf_doc(tmp_path)
    doc["accessors"].append({**doc["accessors"][0], "type": "VEC2", "count": 2})
    doc["accessors"][-1].pop("min", None), doc["accessors"][-1].pop("max", None)
    doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = len(doc["accessors"]) - 1
    p = tmp_path / "uv.gltf"
    p.write_text(json.dumps(doc))
    with pytest.raises(shapes.MeshFileError, match=r"TEXCOORD_0: accessors\[2\] holds 2 "):
        shapes.read_mesh_file(p)
    doc = _gltf_doc(tmp_path, skin=0)
    doc["meshes"][0]["weights"] = [1.0]
    doc["meshes"][0]["primitives"][0]["targets"] = [{"POSITION": 0}]
    doc["skins"] = [{"joints": [0]}]
    p = tmp_path / "morph.gltf"
    p.write_text(json.dumps(doc))
    shapes.read_mesh_file(p)
    err = capsys.readouterr().err
    assert "meshes[0]: its morph targets are not applied" in err
    assert "nodes[0].skin: not read" in err
    doc = _gltf_doc(tmp_path)
    uri = doc["buffers"][0]["uri"]
    (tmp_path / "buffers").mkdir()
    (tmp_path / "buffers" / "q.bin").write_bytes(base64.b64decode(uri.split(",", 1)[1]))
    doc["buffers"][0]["uri"] = "../buffers/q.bin"
    (tmp_path / "models").mkdir()
    p = tmp_path / "models" / "up.gltf"
    p.write_text(json.dumps(doc))
    assert np.allclose(shapes.read_mesh_file(p).vertices, QUAD_V)


def test12p_non_finite_uvs_are_refused_and_a_texture_without_uvs_is_warned_of(tmp_path, capsys):
    """Sweep 17: ``vt nan 0`` and ``vt 1e400 0`` were dropped in silence, and a texture on
    a mesh without uvs (an OBJ whose faces do not all name a ``vt``) was mapped by each
    triangle's barycentrics without a word.  The first is an error, the second a
    warning naming the object and its material."""
    write_png(tmp_path / "t.png", np.full((2, 2, 3), 0.5))
    (tmp_path / "m.mtl").write_text("newmtl m\nmap_Kd t.png\n")
    v = "mtllib m.mtl\nusemtl m\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    (tmp_path / "nan.obj").write_text(v + "vt nan 0\nvt 1e400 0\nvt 0 1\nf 1/1 2/2 3/3\n")
    with pytest.raises(
        shapes.MeshFileError, match=r"line 7: non-finite texture coordinates: .vt nan 0."
    ):
        shapes.read_mesh_file(tmp_path / "nan.obj")
    (tmp_path / "mix.obj").write_text(v + "vt 0 0\nvt 1 0\nvt 1 1\nf 1/1 2/2 3/3\nf 1 3 4\n")
    text = VIEW.format(w=4, h=4, vh=1) + '[[objects]]\ntype = "mesh"\nfile = "mix.obj"\n'
    render(load_scene(write(tmp_path / "s.toml", text)))
    err = capsys.readouterr().err
    assert 'objects[0]: warning: material "mix.obj:m" has a texture, but the mesh has no' in err
    (tmp_path / "ok.obj").write_text(v + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n")
    text = text.replace("mix.obj", "ok.obj")
    render(load_scene(write(tmp_path / "s2.toml", text)))
    assert "has a texture, but" not in capsys.readouterr().err  # the control


def test12q_an_mtl_and_an_ascii_stl_may_start_with_a_byte_order_mark(tmp_path):
    """Sweep 17: an MTL file starting with a UTF-8 byte-order mark was refused ('"\\ufeff
    newmtl" before any "newmtl"'), an ASCII STL with one was "not an STL file"; OBJ and
    NFF files with one were read.  Both are read now, as without the mark."""
    bom = b"\xef\xbb\xbf"
    (tmp_path / "m.mtl").write_bytes(bom + b"newmtl red\nKd 0.8 0.1 0.1\n")
    (tmp_path / "m.obj").write_text(
        "mtllib m.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
    )
    text = VIEW.format(w=4, h=4, vh=1) + '[[objects]]\ntype = "mesh"\nfile = "m.obj"\n'
    s = load_scene(write(tmp_path / "s.toml", text))
    assert np.allclose(s.materials["m.obj:red"].diffuse, [0.8, 0.1, 0.1])
    stl = b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
    stl += b"endloop\nendfacet\nendsolid t\n"
    (tmp_path / "t.stl").write_bytes(bom + stl)
    (tmp_path / "u.stl").write_bytes(stl)
    a, b = shapes.read_mesh_file(tmp_path / "t.stl"), shapes.read_mesh_file(tmp_path / "u.stl")
    assert len(a.faces) == 1 and np.array_equal(a.vertices, b.vertices)


def test12r_a_deep_gltf_node_chain_is_placed_in_linear_time(tmp_path):
    """Sweep 17: a quad under 800 nested nodes took 50 s to read (3,000: past 120 s):
    trimesh multiplies a path's matrices by numpy's multi_dot, whose order search takes
    time ~n^3.  Each node's transform is now multiplied along its path: 1,000 nested
    translations and quarter turns place the quad where composing them by hand does."""
    doc = _gltf_doc(tmp_path)
    n = 1000
    q = [0.0, 0.0, math.sin(math.pi / 8), math.cos(math.pi / 8)]  # 45 degrees about z
    doc["nodes"] = [{"children": [k + 1], "translation": [0.01, 0, 0], "rotation": q}
                    for k in range(n)] + [{"mesh": 0}]  # fmt: skip
    doc["scenes"] = [{"nodes": [0]}]
    p = tmp_path / "deep.gltf"
    p.write_text(json.dumps(doc))
    m = np.eye(4)
    c, s = math.cos(math.pi / 4), math.sin(math.pi / 4)
    step = np.array([[c, -s, 0, 0.01], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
    for _ in range(n):
        m = m @ step
    want = QUAD_V @ m[:3, :3].T + m[:3, 3]
    got = shapes.read_mesh_file(p).vertices
    assert np.allclose(np.sort(got, axis=0), np.sort(want, axis=0), atol=1e-9)


def _relative_rule(text: bytes):
    """The rewrite of negative OBJ face indices line by line, as the Python reader did it
    (the oracle of :func:`raytrace.geometry.obj_scan.absolute_indices`): ``(text, None)``
    or ``(None, message)``."""
    out, n = [], {b"v": 0, b"vt": 0, b"vn": 0}
    for ln in text.split(b"\n"):
        word = ln[: ln.find(b" ")] if b" " in ln else b""
        if word in n:
            n[word] += 1
        elif word == b"f" and b"-" in ln:
            toks = []
            for tok in ln[2:].split():
                parts = tok.split(b"/")
                for k, what in zip(range(len(parts)), (b"v", b"vt", b"vn")):
                    if parts[k].startswith(b"-") and parts[k][1:].isdigit():
                        i = int(parts[k])
                        if n[what] + 1 + i < 1:
                            return None, f"{what.decode()} {i}, but only {n[what]}"
                        parts[k] = str(n[what] + 1 + i).encode()
                toks.append(b"/".join(parts))
            ln = b"f " + b" ".join(toks)
        out.append(ln)
    return b"\n".join(out), None


def test12s_negative_obj_indices_are_made_absolute_as_the_line_rule_says():
    """Sweep 17: an OBJ of 500,000 quads with negative indices took twice as long to read:
    17 of its 25 s went to rewriting them line by line in Python.  The jitted rewrite
    (16.6x faster on such a file, benchmarks/readers.py; the same bytes) must give the
    line rule's text on 3,000 random files of v / vt / vn / f lines, spacing and odd
    tokens, and refuse the same files."""
    import random

    from raytrace.geometry.obj_scan import absolute_indices

    rng = random.Random(17)
    odd = [b"", b"-x", b"-", b"-1e2", b"--1", b"+1"]
    for _ in range(3000):
        lines = [b"# ours"]
        for _ in range(rng.randint(1, 12)):
            kind = rng.choice([b"v 0 0 0", b"vt 0 0", b"vn 0 0 1", b"f", b"o x", b"vp 1"])
            if kind != b"f":
                lines.append(kind)
                continue
            refs = []
            for _ in range(rng.randint(1, 5)):
                parts = [str(rng.choice([-3, -2, -1, 1, 2, 3, -10])).encode()
                         for _ in range(rng.randint(1, 3))]  # fmt: skip
                if rng.random() < 0.2:
                    parts[rng.randrange(len(parts))] = rng.choice(odd)
                refs.append(b"/".join(parts))
            lines.append(b"f " + rng.choice([b" ", b"  ", b"\t"]).join(refs))
        text = b"\n".join(lines) + rng.choice([b"", b"\n"])
        want, why = _relative_rule(text)
        got, bad = absolute_indices(text)
        assert got == want, (text, got, want)
        assert (bad is None) == (why is None), (text, bad, why)
        if bad is not None:
            assert why == f"{bad[1]} {bad[2]}, but only {bad[3]}", (why, bad)


def test12t_a_glb_bin_chunk_past_the_file_and_a_gltf_without_scenes_say_so(tmp_path):
    """Sweep 17: a GLB whose BIN chunk claims more bytes than the file holds gave
    trimesh's "chunk was not expected length!", and a glTF of nodes and meshes without
    ``scenes`` said "the file holds no triangles"."""
    import struct

    doc = _gltf_doc(tmp_path)
    blob = base64.b64decode(doc["buffers"][0].pop("uri").split(",", 1)[1])
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<I", len(text)) + b"JSON" + text
    body += struct.pack("<I", 10**9) + b"BIN\0" + blob
    (tmp_path / "b.glb").write_bytes(b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body)
    with pytest.raises(shapes.MeshFileError, match=r"GLB BIN chunk: a length of 1000000000"):
        shapes.read_mesh_file(tmp_path / "b.glb")
    doc = _gltf_doc(tmp_path)
    doc.pop("scenes"), doc.pop("scene")
    (tmp_path / "n.gltf").write_text(json.dumps(doc))
    with pytest.raises(shapes.MeshFileError, match=r'no "scenes": the file\'s meshes are'):
        shapes.read_mesh_file(tmp_path / "n.gltf")


def test12u_obj_statements_not_read_are_said_with_their_line(tmp_path, capsys):
    """Sweep 17: ``call other.obj`` (an OBJ include) and ``csh``, ``lod``, ``shadow_obj``
    were skipped without a word; each is a warning naming its first line."""
    text = "v 0 0 0\nv 1 0 0\ncall other.obj\nv 0 1 0\nlod 2\nf 1 2 3\n"
    (tmp_path / "c.obj").write_text(text)
    assert len(shapes.read_mesh_file(tmp_path / "c.obj").faces) == 1
    err = capsys.readouterr().err
    assert 'line 3: warning: "call" (another file\'s statements, included): not read' in err
    assert 'line 5: warning: "lod" (a level of detail): not read' in err


def test12v_an_mtl_with_d_and_tr_that_disagree_warns(tmp_path, capsys):
    """Sweep 17: ``d 0.3`` then ``Tr 0.3`` in one material took d (dissolve 0.3) and said
    nothing of the Tr line, which means dissolve 0.7; agreeing ones say nothing."""
    (tmp_path / "m.mtl").write_text("newmtl a\nd 0.3\nTr 0.3\nnewmtl b\nd 0.3\nTr 0.7\n")
    v = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
    (tmp_path / "m.obj").write_text(v + "usemtl a\nf 1 2 3\nusemtl b\nf 1 3 2\n")
    text = VIEW.format(w=4, h=4, vh=1) + '[[objects]]\ntype = "mesh"\nfile = "m.obj"\n'
    load_scene(write(tmp_path / "s.toml", text))
    err = capsys.readouterr().err
    assert 'line 3: warning: "Tr 0.3" beside "d 0.3" (line 2), which say other dissolves' in err
    assert "line 6" not in err


def test12w_an_obj_whose_faces_name_no_vertices_names_the_line(tmp_path):
    """Sweep 17: ``f 1 2 3`` in a file without ``v`` lines said only "the file holds no
    triangles"."""
    (tmp_path / "f.obj").write_text("o x\nf 1 2 3\n")
    with pytest.raises(shapes.MeshFileError, match=r'line 2: "f" refers to v 1, but the file'):
        shapes.read_mesh_file(tmp_path / "f.obj")


def test12x_obj_lines_ending_in_a_backslash_continue_on_the_next(tmp_path):
    """Sweep 17: the OBJ spec's line continuation (a backslash at a line's end) was
    refused, '"v" expects 3 numbers ... got 2'.  The statements are joined, and a later
    mistake still names its own line."""
    (tmp_path / "c.obj").write_text("v 0 0 0\nv 1 \\\n 0 0\nv 0 1 0\nf 1 2 \\\n3\n")
    m = shapes.read_mesh_file(tmp_path / "c.obj")
    assert len(m.faces) == 1 and np.allclose(np.sort(m.vertices[:, 0]), [0, 0, 1])
    (tmp_path / "d.obj").write_text("v 0 0 \\\n0\nv 1 0 0\nv 0 1\nf 1 2 3\n")
    with pytest.raises(shapes.MeshFileError, match=r"line 4: "):
        shapes.read_mesh_file(tmp_path / "d.obj")


def test12y_a_face_line_of_other_words_is_an_error_not_also_a_short_face(tmp_path, capsys):
    """Sweep 17: ``f 1,2,3`` was warned of as a face of fewer than 3 vertices, skipped, and
    then refused as not integer indices: one line says what it is."""
    (tmp_path / "c.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1,2,3\n")
    with pytest.raises(shapes.MeshFileError, match=r'line 4: "f" expects integer indices'):
        shapes.read_mesh_file(tmp_path / "c.obj")
    assert "fewer than 3 vertices" not in capsys.readouterr().err
    (tmp_path / "d.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\nf 1 2 3\n")
    assert len(shapes.read_mesh_file(tmp_path / "d.obj").faces) == 1
    assert "line 4: warning: 1 face line of fewer than 3 vertices" in capsys.readouterr().err
