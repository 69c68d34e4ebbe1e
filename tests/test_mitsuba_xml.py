"""Mitsuba 3 XML both ways: ``raytrace export --format mitsuba`` (raytrace/exporters/mitsuba.py:
Mitsuba's own plugins, rendered by ``mi.load_file``) and reading Mitsuba 3 XML scenes within
the subset we render exactly (raytrace/scene/mitsuba_xml.py), and the round trip.

Bounds against Mitsuba (scalar_rgb, 64 x 48 pixels, ours 64 stratified spp, Mitsuba 256
independent spp, one light per scene so that Mitsuba's emitter choice adds no noise).  What
differs is the sampling of each pixel's footprint (edges, texture and shadow boundaries):
it halves when Mitsuba's spp is quadrupled, so it is noise, not bias.  Measured here (the
worst case over the scenes below) and the bounds, about twice that:

=========================================  ========  =====
statistic                                   measured  bound
=========================================  ========  =====
image mean, ``|mitsuba / ours - 1|``        7e-4      3e-3
mean ``|diff|`` / mean of ours              0.014     0.03
median pixel ``|diff|`` (largest channel)   4e-5      5e-4
99th percentile pixel ``|diff|``            0.015     0.03
largest pixel ``|diff|`` (peaks ~0.4)       0.032     0.08
=========================================  ========  =====

Round trip (export, import, our render of both): at most 3e-8 per pixel (float32 rounding:
the PLY files hold float32 vertices), on under 1 % of the pixels.
"""

from __future__ import annotations

import math
import re
import textwrap
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT

from raytrace import render
from raytrace.cli import main
from raytrace.errors import SceneError, UserError
from raytrace.exporters.mitsuba import export_mitsuba
from raytrace.scene import load_scene
from raytrace.scene.mitsuba_xml import (
    IOR_TABLE,
    SEGMENTS,
    frame_of,
    load_mitsuba_xml,
    read_mitsuba_xml,
    rotation,
)

DATA = ROOT / "tests" / "data" / "mitsuba"
SUBSET = DATA / "subset.xml"
W, H = 64, 48
OURS_SPP, MITSUBA_SPP = 64, 256
BOUNDS = dict(ratio=3e-3, rel=0.03, median=5e-4, p99=0.03, max=0.08)


@pytest.fixture(scope="module")
def mi():
    import mitsuba

    mitsuba.set_variant("scalar_rgb")
    return mitsuba


def _stats(ours, theirs) -> dict:
    ours, theirs = np.asarray(ours, np.float64), np.asarray(theirs, np.float64)[..., :3]
    assert ours.shape == theirs.shape
    d = np.abs(ours - theirs)
    px = d.max(axis=2)
    return dict(
        ratio=abs(theirs.mean() / ours.mean() - 1),
        rel=d.mean() / ours.mean(),
        median=float(np.median(px)),
        p99=float(np.quantile(px, 0.99)),
        max=float(px.max()),
    )


def _within(stats) -> None:
    bad = {k: v for k, v in stats.items() if not v <= BOUNDS[k]}
    assert not bad, f"beyond the bounds {BOUNDS}: {bad} (all: {stats})"


SCENE = """\
[render]
width = 64
height = 48
spp = 64
max_depth = 0

[camera]
position = [0.5, 2.0, 6.0]
look_at = [0.0, 0.6, 0.0]
{camera}

[materials.floor]
checker = {{ colors = [[0.8, 0.8, 0.75], [0.2, 0.3, 0.5]], scale = 4 }}

[materials.red]
diffuse = [0.7, 0.15, 0.1]

[materials.white]
diffuse = 0.6
twosided = true

[[lights]]
{light}

[[objects]]
type = "rectangle"
material = "floor"
transform = [{{rotate_x = -90}}, {{scale = 4}}]

[[objects]]
type = "sphere"
material = "red"
center = [-0.8, 0.7, 0.0]
radius = 0.7

[[objects]]
type = "box"
material = "white"
transform = [{{scale = 0.5}}, {{rotate_y = 30}}, {{translate = [1.0, 0.5, 0.3]}}]

[[objects]]
type = "cylinder"
material = "red"
transform = [{{rotate_x = -90}}, {{scale = [0.3, 0.3, 1.2]}}, {{translate = [0.2, 0.0, -1.2]}}]
"""
POINT = 'type = "point"\nposition = [-2.0, 5.0, 3.0]\nintensity = [40.0, 40.0, 40.0]'
CAMERAS = {
    "fov": "fov = 40",
    "window": "z_prp = 1.0\nz_vp = -0.5\nwindow = [-0.4, 0.8, -0.35, 0.55]",
    "oblique": 'type = "oblique"\nview_height = 4.0\nalpha = 60\nphi = 30',
}


def _scene(write_scene, camera="fov", light=POINT, name="scene.toml"):
    return write_scene(SCENE.format(camera=CAMERAS[camera], light=light), name)


# ============================================================================= export
@pytest.mark.parametrize("camera", sorted(CAMERAS))
def test01_export_renders_in_mitsuba_as_ours(mi, write_scene, tmp_path, camera):
    """Lambert (with a checker), a point light, max_depth 0 -> Mitsuba's direct integrator:
    the same image up to pixel sampling, for perspective (fov and an off-centre view-plane
    window: principal point offsets) and oblique (a sheared orthographic to_world)."""
    scene = load_scene(_scene(write_scene, camera))
    exp, paths = export_mitsuba(scene, tmp_path / "out")
    assert exp.notes == [], exp.notes  # all of it exact
    assert '<integrator type="direct"/>' in exp.xml
    ms = mi.load_file(str(paths[0]))
    img = np.array(mi.render(ms, spp=MITSUBA_SPP))
    assert img.shape[:2] == (H, W)
    _within(_stats(render(scene, spp=OURS_SPP), img))


SPECULAR = """\
[render]
width = 64
height = 48
spp = 64
max_depth = 1

[camera]
position = [0.0, 1.6, 5.5]
look_at = [0.0, 0.6, 0.0]
fov = 40

[materials.floor]
checker = { colors = [[0.8, 0.8, 0.75], [0.2, 0.3, 0.5]], scale = 4 }

[materials.chrome]
mirror = [0.9, 0.85, 0.8]

[materials.glass]
fresnel = true
ior = 1.5

[[lights]]
type = "point"
position = [-2.0, 5.0, 3.0]
intensity = [40.0, 40.0, 40.0]

[[objects]]
type = "rectangle"
material = "floor"
transform = [{rotate_x = -90}, {scale = 4}]

[[objects]]
type = "sphere"
material = "chrome"
center = [-0.8, 0.7, 0.0]
radius = 0.7

[[objects]]
type = "sphere"
material = "glass"
center = [0.9, 0.6, 0.6]
radius = 0.6
"""


def test02_export_mirror_and_dielectric_path_depth(mi, write_scene, tmp_path):
    """A conductor and a Fresnel dielectric at our max_depth 1 -> path with max_depth 3
    (Mitsuba counts path vertices; measured: 2 is direct light only).  On a diffuse plane
    no light reaches a surface by way of a diffuse one, so even Mitsuba's path tracer
    renders our image; the one note says why that is not so in general."""
    scene = load_scene(write_scene(SPECULAR))
    exp, paths = export_mitsuba(scene, tmp_path / "out")
    assert [n.split(":")[0] for n in exp.notes] == ["render.max_depth"]
    assert '<integer name="max_depth" value="3"/>' in exp.xml
    assert '<bsdf type="conductor" id="chrome">' in exp.xml
    assert '<bsdf type="dielectric" id="glass">' in exp.xml
    img = np.array(mi.render(mi.load_file(str(paths[0])), spp=MITSUBA_SPP))
    _within(_stats(render(scene, spp=OURS_SPP), img))


def test03_export_files_force_and_meshes(write_scene, tmp_path):
    """STEM.xml and one PLY per mesh object (vertex normals for phong objects only); the
    folder is created; existing files are replaced only with force."""
    text = SCENE.format(camera=CAMERAS["fov"], light=POINT).replace(
        'type = "cylinder"', 'type = "cylinder"\nshading = "phong"'
    )
    scene = load_scene(write_scene(text, "my scene.toml"))
    out = tmp_path / "a" / "b"
    exp, paths = export_mitsuba(scene, out)
    assert paths[0] == out / "my_scene.xml" and paths[0].is_file()
    plys = sorted((out / "meshes").glob("*.ply"))
    assert [p.name for p in plys] == ["my_scene_0000.ply", "my_scene_0002.ply", "my_scene_0003.ply"]
    headers = [p.read_bytes().split(b"end_header")[0].decode() for p in plys]
    assert ["property float nx" in h for h in headers] == [False, False, True]
    assert all("property double s" in h for h in headers)  # uv for the checker
    assert exp.xml.count('<shape type="sphere">') == 1
    assert exp.xml.count('<boolean name="face_normals" value="true"/>') == 2
    with pytest.raises(UserError, match=r"my_scene\.xml: exists \(and 3 more.*use --force"):
        export_mitsuba(scene, out)
    export_mitsuba(scene, out, force=True)
    assert not list(out.rglob("*raytrace-tmp*"))
    (tmp_path / "file").write_text("x")
    with pytest.raises(UserError, match="exists and is not a folder"):
        export_mitsuba(scene, tmp_path / "file")


NEAREST = """\
[render]
width = 32
height = 24
max_depth = 2
ambient = [0.1, 0.1, 0.1]
background = [0.3, 0.4, 0.5]

[camera]
position = [0.0, 1.0, 5.0]
look_at = [0.0, 0.5, 0.0]
fov = 45

[materials.plastic]
diffuse = [0.6, 0.2, 0.2]
specular = 0.5
shininess = 50
phong = "classic"
ambient = 0.3

[materials.tinted]
transmission = [0.8, 0.9, 0.9]
ior = 1.3

[materials.bright]
diffuse = 0.9
mirror = 0.6
twosided = true

[[lights]]
type = "point"
position = [2.0, 4.0, 3.0]
intensity = [5.0, 5.0, 5.0]
falloff = false

[[lights]]
type = "spot"
position = [-2.0, 4.0, 2.0]
look_at = [0.0, 0.0, 0.0]
intensity = [20.0, 20.0, 20.0]

[[objects]]
type = "sphere"
material = "plastic"
center = [-1.0, 0.5, 0.0]
radius = 0.5

[[objects]]
type = "spheres"
material = "tinted"
centers = [[1.0, 0.5, 0.0]]
radii = [-0.5]

[[objects]]
type = "disk"
material = "bright"
shading = "gouraud"
cull_backfaces = true
transform = [{rotate_x = -90}, {scale = 3}]
"""


def test03b_export_clips_nothing_whatever_the_scene_size(write_scene, tmp_path):
    """Mitsuba's near clip is a fixed 1e-6 world units and its far clip reaches past
    every corner of the scene, from a cone's end to a huge floor (a near clip of 1e-6
    times the scene's size, 2.8 here, hid a sphere 0.5 from the eye); the reference
    converter uses the same range."""
    from raytrace.camera import MITSUBA_NEAR_CLIP, mitsuba_clip_range
    from raytrace.geometry import build

    text = (
        "[render]\nwidth = 8\nheight = 6\n[camera]\nposition = [0, 1, 0]\n"
        "look_at = [0, 1, -1]\n[materials.m]\ndiffuse = 0.5\n"
        '[[lights]]\ntype = "point"\nposition = [0, 5, 0]\nintensity = 1\n'
        '[[objects]]\ntype = "rectangle"\nmaterial = "m"\n'
        "transform = [{rotate_x = -90}, {scale = 1e6}]\n"
        '[[objects]]\ntype = "sphere"\nmaterial = "m"\ncenter = [0, 1, -0.5]\nradius = 0.1\n'
        '[[objects]]\ntype = "cones"\nmaterial = "m"\n'
        "base = [[0, 0, -9e6]]\napex = [[0, 5e6, -9e6]]\nbase_radius = [2e6]\n"
        "apex_radius = [1e6]\n"
    )
    scene = load_scene(write_scene(text))
    exp, paths = export_mitsuba(scene, tmp_path / "out")
    near = float(re.search(r'"near_clip" value="([^"]+)"', exp.xml).group(1))
    far = float(re.search(r'"far_clip" value="([^"]+)"', exp.xml).group(1))
    assert near == MITSUBA_NEAR_CLIP == 1e-6
    lo, hi = build(scene).bounds()
    assert lo[2] <= -9e6 - 2e6 and hi[0] >= 2e6  # the cone's end disk, not its apex x
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])])  # fmt: skip
    assert far > np.linalg.norm(corners - [0, 1, 0], axis=1).max()
    assert mitsuba_clip_range(scene.camera, (lo, hi)) == (near, far)


@pytest.mark.parametrize(
    "render_keys, sampler, note",
    [
        ("spp = 4\nseed = 3", '<sampler type="stratified">', None),
        ("spp = 9\njitter = false", '<sampler type="stratified">', None),
        ("spp = 3\njitter = false", '<sampler type="independent">', "render.jitter"),
        ("spp = 4\nadaptive = true", '<sampler type="stratified">', "render.adaptive"),
    ],
)
def test03c_export_writes_our_samples(write_scene, tmp_path, render_keys, sampler, note):
    """Our seed and jitter are written (a stratified sampler where spp is a square, which
    is our grid), so the scene reads back with the same samples; what Mitsuba cannot
    sample as we do is a nearest note (they were dropped, the export said exact)."""
    text = SCENE.format(camera=CAMERAS["fov"], light=POINT).replace(
        "spp = 64\n", render_keys + "\n", 1
    )
    scene = load_scene(write_scene(text))
    exp, paths = export_mitsuba(scene, tmp_path / "out")
    assert sampler in exp.xml and f'<integer name="seed" value="{scene.render.seed}"/>' in exp.xml
    assert [n.split(":")[0] for n in exp.notes if n.startswith("render.")] == (
        [note] if note else []
    )
    back = load_mitsuba_xml(paths[0])
    rs, br = scene.render, back.render
    assert (br.spp, br.seed) == (rs.spp, rs.seed)
    if note is None:
        assert br.jitter == rs.jitter
        d = np.abs(np.asarray(render(scene)) - np.asarray(render(back)))
        assert d.max() <= 3e-7, d.max()


def test03d_a_failed_export_changes_nothing(write_scene, tmp_path, monkeypatch):
    """A write that fails part way (a full disk, here the texture copy) leaves the folder
    as it was: no new meshes beside no XML (then a rerun needed --force), and with
    --force over an earlier export, the earlier files untouched, no temporaries."""
    import shutil
    from pathlib import Path

    import OpenImageIO as oiio

    from raytrace.errors import UserError

    oiio.ImageBuf(np.full((2, 2, 3), 200, np.uint8)).write(str(tmp_path / "tex.png"))
    checker = "checker = {{ colors = [[0.8, 0.8, 0.75], [0.2, 0.3, 0.5]], scale = 4 }}"
    text = SCENE.replace(checker, 'texture = {{ file = "tex.png" }}')
    scene = load_scene(write_scene(text.format(camera=CAMERAS["fov"], light=POINT)))
    out = tmp_path / "out"

    def full(*a, **k):
        raise OSError(28, "No space left on device")

    write_bytes = Path.write_bytes
    calls = []

    def fills_up(self, data):  # the disk is full from the third file on
        calls.append(self)
        if len(calls) >= 3:
            full()
        return write_bytes(self, data)

    for patch in ((Path, "write_bytes", fills_up), (shutil, "copyfile", full)):
        calls.clear()
        monkeypatch.setattr(*patch)
        with pytest.raises(UserError, match="cannot write: No space left on device"):
            export_mitsuba(scene, out)
        assert [p for p in out.rglob("*") if p.is_file()] == []
        monkeypatch.undo()
    exp, paths = export_mitsuba(scene, out)
    before = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    assert len(before) == len(paths) >= 4
    calls.clear()
    monkeypatch.setattr(Path, "write_bytes", fills_up)
    with pytest.raises(UserError, match="No space left"):
        export_mitsuba(scene, out, force=True)
    assert {p: p.read_bytes() for p in out.rglob("*") if p.is_file()} == before


def test04_export_nearest_is_said(mi, write_scene, tmp_path, capsys):
    """What has no exact counterpart is written as the nearest, said in an XML comment at
    the element and in one summary line each (``raytrace export`` prints them to stderr);
    Mitsuba loads every nearest plugin written."""
    path = write_scene(NEAREST)
    exp, paths = export_mitsuba(load_scene(path), tmp_path / "out")
    keys = sorted({n.split(":")[0] for n in exp.notes})
    assert keys == [
        "lights[0]",
        "materials.bright",
        "materials.plastic",
        "materials.tinted",
        "objects[2]",
        "render.ambient",
        "render.background",
        "render.max_depth",
    ]
    text = "\n".join(exp.notes)
    for what in (
        "roughconductor",
        'phong = "classic"',
        "own ambient",
        "attenuation 1 / (1 + 0 d + 0 d^2) has no counterpart",
        "(1 - F)",
        "Gouraud",
        "cull_backfaces",
        "add up to 1.5 > 1",
        "constant emitter",
        "max_depth 4",
    ):
        assert what in text, what
    for line in exp.notes:  # each also at its element
        assert line.split(": ", 1)[1][:40] in exp.xml
    assert '<emitter type="constant">' in exp.xml and "hide_emitters" not in exp.xml
    assert '<boolean name="flip_normals" value="true"/>' in exp.xml
    assert '<bsdf type="twosided" id="bright">' in exp.xml
    img = np.array(mi.render(mi.load_file(str(paths[0])), spp=4))
    assert img.shape[:2] == (24, 32) and np.all(np.isfinite(img))
    # the command line: the summary and one line per item on stderr, exit 0
    assert main(["export", str(path), "--format", "mitsuba", "-o", str(tmp_path / "cli")]) == 0
    err = capsys.readouterr().err.splitlines()
    assert err[0].startswith(f"{path} -> {tmp_path / 'cli' / 'scene.xml'}: 3 shapes")
    assert err[1:] == [f"  nearest: {n}" for n in exp.notes]


def test05_cli_errors_are_one_line(write_scene, tmp_path, capsys):
    path = _scene(write_scene)
    out = tmp_path / "out"
    assert main(["export", str(path), "-o", str(out)]) == 0
    capsys.readouterr()
    cases = [
        (
            ["export", str(path), "-o", str(out)],
            "exists (and 3 more of this export's files); use --force",
        ),
        (["export", str(tmp_path / "nope.toml"), "-o", str(out)], "nope.toml: file not found"),
        (["export", str(path), "-o", str(path)], "exists and is not a folder"),
        (["export", str(path), "--format", "pbrt", "-o", str(out)], "invalid choice: 'pbrt'"),
        (["export", str(path)], "required: -o/--output"),
    ]
    for argv, msg in cases:
        try:
            status = main(argv)
        except SystemExit as e:  # argparse's own errors exit
            status = e.code
        assert status == 2, argv
        err = capsys.readouterr().err
        assert msg in err and err.count("\n") == 1 and "Traceback" not in err, err
    assert main(["export", str(path), "-o", str(out), "--force"]) == 0


# ============================================================================= import
@pytest.mark.parametrize(
    "params",
    [
        {},
        {"light": "spot"},
        {"light": "directional"},
        {"cam": "orthographic", "light": "spot"},
    ],
    ids=["perspective-point", "spot", "directional", "orthographic"],
)
def test06_import_renders_as_mitsuba(mi, params):
    """tests/data/mitsuba/subset.xml (defaults, $name, includes chosen by $name, refs, every
    supported shape -- a sphere rotated under a checker, a flipped sphere, a cube, a
    cylinder from p0 to p1 under a checker, a flipped disk, a PLY and an OBJ mesh --,
    diffuse / checkerboard / twosided / blendbsdf, and one emitter of each kind): our render
    of it is Mitsuba's."""
    scene = load_mitsuba_xml(SUBSET, params)
    assert (scene.render.width, scene.render.height, scene.render.spp) == (W, H, 16)
    theirs = np.array(mi.render(mi.load_file(str(SUBSET), **params), spp=MITSUBA_SPP))
    _within(_stats(render(scene, spp=OURS_SPP), theirs))


def test07_import_mapping():
    data, scene = read_mitsuba_xml(SUBSET)
    assert data["render"] == {"max_depth": 0, "width": W, "height": H, "spp": 16}
    assert scene.camera.fov == pytest.approx(
        np.degrees(2 * np.arctan(np.tan(np.radians(52 / 2)) / (W / H)))
    )  # fov_axis x
    assert scene.camera.position.tolist() == [0.5, 2.2, 6.0]  # the lookat itself
    m = scene.materials
    assert m["mix"].diffuse == pytest.approx((0.75 * 0.2 + 0.25 * 0.9, 0.675, 0.75 * 0.3 + 0.225))
    assert m["white"].twosided and m["white"].diffuse == (0.6, 0.6, 0.6)
    checker = getattr(m["floor"], "texture", None) or getattr(m["floor"], "checker", None)
    assert checker.scale == 4
    kinds = [(o.type, o.name) for o in scene.objects]
    assert kinds[:2] == [("rectangle", "floor_shape"), ("sphere", "sphere1")]
    assert [k for k, _ in kinds[2:]] == ["spheres", "box", "cylinder", "disk", "mesh", "mesh"]
    assert scene.objects[2].params["radii"].tolist() == [-0.25]  # flip_normals
    assert [o.shading for o in scene.objects[6:]] == ["phong", "flat"]
    assert scene.objects[4].params["segments"] == SEGMENTS
    # orthographic: view_height from the to_world scale, the film's aspect
    ortho = load_mitsuba_xml(SUBSET, {"cam": "orthographic"}).camera
    assert ortho.type == "orthographic" and ortho.view_height == pytest.approx(2 * 3.2 / (W / H))


def test08_import_matches_mitsuba_conventions(mi, doc):
    """Our rotation, Mitsuba's frame of a direction and the cylinder's to_world are
    Mitsuba's own (compared with its Python API): rotate does not normalise its axis
    (measured, 3.9), so neither do we."""
    for axis, angle in (([0, 1, 0], 40), ([1, 1, 0], 25), ([0.2, -0.3, 0.9], -70)):
        want = np.array(mi.ScalarTransform4f().rotate(axis, angle).matrix)
        assert np.allclose(rotation(axis, angle), want, atol=1e-6)
    for d in ([0, 0, 1], [0.2, 0.3, 0.9], [0, 0, -1], [1, 0, 0], [-0.3, 0.1, -0.9]):
        n = np.array(d, float) / np.linalg.norm(d)
        f = mi.Frame3f(mi.Vector3f(n))
        s, t = frame_of(n)
        assert np.allclose(s, np.array(f.s), atol=1e-6)
        assert np.allclose(t, np.array(f.t), atol=1e-6)
    # the cylinder's to_world as Mitsuba builds it from p0, p1, radius and to_world
    cyl = mi.load_dict(
        {
            "type": "cylinder",
            "p0": [1, 2, 3],
            "p1": [2, 4, 7],
            "radius": 0.5,
            "to_world": mi.ScalarTransform4f().rotate([0, 0, 1], 30),
        }
    )
    want = np.array(mi.traverse(cyl)["to_world"].matrix)
    xml = doc(
        '<shape type="cylinder"><point name="p0" x="1" y="2" z="3"/>'
        '<point name="p1" x="2" y="4" z="7"/><float name="radius" value="0.5"/>'
        '<transform name="to_world"><rotate z="1" angle="30"/></transform></shape>'
    )
    got = load_mitsuba_xml(xml).objects[0].transform
    assert np.allclose(got, want, atol=1e-5)


@pytest.fixture
def tmp_xml(tmp_path):
    def _write(text, name="s.xml"):
        p = tmp_path / name
        p.write_text(textwrap.dedent(text))
        return p

    return _write


@pytest.fixture
def doc(tmp_path):
    """A scene file (in tmp_path) of a perspective sensor (8 x 6 pixels, ``sensor`` its
    extra parameters), ``integrator`` and ``body``."""
    count = iter(range(10**6))

    def _doc(body="", integrator='<integrator type="direct"/>', sensor=""):
        p = tmp_path / f"doc{next(count)}.xml"
        p.write_text(
            '<scene version="3.0.0">\n'
            f"{integrator}\n"
            f'<sensor type="perspective"><float name="fov" value="40"/>{sensor}\n'
            '<film type="hdrfilm"><integer name="width" value="8"/>'
            '<integer name="height" value="6"/></film></sensor>\n'
            f"{body}\n</scene>\n"
        )
        return p

    return _doc


def test09b_files_mitsuba_loads_that_were_refused(doc, mi, tmp_path, capsys):
    """From mitsuba-data (an outside user's corpus): version 2.x documents, a perspective
    sensor without a fov (Mitsuba's 50 mm focal length), a focal_length, focus_distance,
    the film's banner.  Each loads, and the camera's fov is Mitsuba's own (its x_fov).
    The direct integrator's emitter_samples, which scales Mitsuba's image of delta
    lights, is read as 1 with a warning."""

    def fov_of(p):
        cam = load_mitsuba_xml(p).camera
        a = 8 / 6
        return math.degrees(2 * math.atan(math.tan(math.radians(cam.fov) / 2) * a))

    for sensor in ("", '<string name="focal_length" value="35mm"/>',
                   '<string name="focal_length" value="28"/>'):  # fmt: skip
        p = doc(sensor=sensor)
        text = p.read_text().replace('<float name="fov" value="40"/>', "")
        text = text.replace('version="3.0.0"', 'version="2.1.0"')
        p.write_text(text.replace("<film", '<float name="focus_distance" value="3"/><film', 1)
                     .replace('type="hdrfilm">', 'type="hdrfilm"><boolean name="banner" '
                              'value="false"/>'))  # fmt: skip
        want = mi.traverse(mi.load_file(str(p)).sensors()[0])["x_fov"]
        assert math.isclose(fov_of(p), float(np.asarray(want).ravel()[0]), rel_tol=1e-5), sensor
    both = doc(sensor='<string name="focal_length" value="35mm"/>')
    with pytest.raises(SceneError, match="expected a fov or a focal_length, not both"):
        load_mitsuba_xml(both)
    capsys.readouterr()
    load_mitsuba_xml(doc(integrator='<integrator type="direct"><integer name="emitter_samples" '
                                    'value="4"/></integrator>'))  # fmt: skip
    err = capsys.readouterr().err
    assert "emitter_samples 4" in err and "4x as bright" in err and "read as 1" in err


def test09c_path_folders_are_searched_for_files(tmp_path, doc, capsys):
    """``<path value="../../common"/>`` (81 of mitsuba-data's 166 files): includes, meshes
    and images are looked for there too; a folder that is not one is a warning at its
    line (Mitsuba's resolver takes it all the same), and what is then not found an
    error."""
    import trimesh

    common = tmp_path / "common"
    common.mkdir()
    trimesh.creation.box().export(common / "m.ply")
    (common / "inc.xml").write_text(
        '<scene version="3.0.0">\n<shape type="ply">'
        '<string name="filename" value="m.ply"/></shape>\n</scene>\n'
    )
    p = doc(
        '<path value="../../common"/>\n<include filename="inc.xml"/>\n'
        '<emitter type="point"><point name="position" value="0, 5, 5"/></emitter>'
    )
    scene_dir = tmp_path / "scenes" / "a"
    scene_dir.mkdir(parents=True)
    moved = scene_dir / p.name
    moved.write_text(p.read_text())
    sc = load_mitsuba_xml(moved)
    meshes = [o for o in sc.objects if o.type == "mesh"]
    assert len(meshes) == 1 and Path(meshes[0].params["file"]) == (common / "m.ply").absolute()
    bad = scene_dir / "bad.xml"
    bad.write_text(moved.read_text().replace("../../common", "../nowhere"))
    capsys.readouterr()
    with pytest.raises(SceneError, match=r'<include filename="inc.xml">: not found'):
        load_mitsuba_xml(bad)
    assert '<path value="../nowhere">:' in capsys.readouterr().err


def test09d_a_moment_integrator_renders_the_one_it_wraps(doc, capsys):
    """mitsuba-data's test scenes wrap their integrator in ``moment`` (28 of them were
    refused): its image is the nested integrator's."""
    path4 = '<integrator type="path"><integer name="max_depth" value="4"/></integrator>'
    sc = load_mitsuba_xml(doc(integrator=f'<integrator type="moment">{path4}</integrator>'))
    assert sc.render.max_depth == 2
    assert 'its nested <integrator type="path"> is rendered' in capsys.readouterr().err
    with pytest.raises(SceneError, match="expected the integrator it wraps"):
        load_mitsuba_xml(doc(integrator='<integrator type="moment"/>'))


PLASTIC = """<scene version="3.0.0">
<integrator type="direct"/>
<sensor type="perspective"><float name="fov" value="30"/>
<transform name="to_world"><lookat origin="0,0,6" target="0,0,0" up="0,1,0"/></transform>
<film type="hdrfilm"><integer name="width" value="64"/><integer name="height" value="48"/>
<rfilter type="box"/></film>
<sampler type="independent"><integer name="sample_count" value="64"/></sampler></sensor>
<emitter type="point"><point name="position" value="-2,4,5"/><rgb name="intensity" value="40"/>
</emitter>
<shape type="sphere"><float name="radius" value="1"/><bsdf type="plastic">
<rgb name="diffuse_reflectance" value="0.2,0.5,0.8"/></bsdf></shape>
</scene>
"""


def test09e_smooth_plastic_is_read_as_its_nearest_lobes(mi, tmp_path, capsys):
    """``plastic`` (14 of mitsuba-data's files were refused): diffuse ``d / (1 - F_dr) (1 -
    F0)^2 / eta^2`` and mirror F0, its coat's Fresnel terms at normal incidence, with a
    warning.  F_dr (our quadrature) agrees with the fit Mitsuba uses (Egan and
    Hilgeman) to 0.3 %; where light and view are near the normal (the sphere's centre)
    Mitsuba's image is within 3 % of ours (0.984 measured; the light comes at about 40
    degrees), which the same mapping without the coat's 1 / ((1 - F_dr) eta^2) fails."""
    p = tmp_path / "plastic.xml"
    p.write_text(PLASTIC)
    sc = load_mitsuba_xml(p)
    assert "read as diffuse" in capsys.readouterr().err
    (m,) = sc.materials.values()
    eta = 1.49 / 1.000277
    f0 = ((eta - 1) / (eta + 1)) ** 2
    e = 1 / eta  # Mitsuba's fresnel_diffuse_reflectance(1 / eta), eta < 1: Egan and Hilgeman
    fdr = 0.0636 / e + e * (e * -1.4399 + 0.7099) + 0.6681
    want = np.array([0.2, 0.5, 0.8]) / (1 - fdr) * (1 - f0) ** 2 / eta**2
    assert np.allclose(m.diffuse, want, rtol=3e-3) and np.allclose(m.mirror, f0, rtol=1e-9)
    ours = np.asarray(render(sc, spp=64), np.float64)[..., :3]
    theirs = np.array(mi.render(mi.load_file(str(p)), spp=256))[..., :3]
    c = (slice(21, 27), slice(29, 35))
    ratio = float((theirs[c] / ours[c]).mean())
    assert 0.97 <= ratio <= 1.0, ratio
    without_coat = (1 - f0) ** 2 / want[1] * 0.5  # diffuse d (1 - F0)^2: the control
    assert not 0.97 <= ratio / without_coat <= 1.0


@pytest.mark.parametrize("alpha, dist", [(0.1, "beckmann"), (0.3, "beckmann"), (0.1, "ggx")])
def test09f_rough_plastic_is_read_as_its_nearest_lobes(mi, tmp_path, capsys, alpha, dist):
    """``roughplastic`` (8 of mitsuba-data's files were refused): the smooth plastic's
    mapping with the rough coat's own reflectances (Mitsuba's, by our quadrature: its
    internal reflectance R_int, which a rough coat lowers, and R(1)) and a Phong lobe for
    the coat.  At the sphere's centre Mitsuba's image is within 3 % of ours; the smooth
    coat's F_dr in place of R_int (the control) is 0.86 at alpha 0.3."""
    from raytrace.shading.microfacet import internal_reflectance, rough_reflectance

    rough = (f'<bsdf type="roughplastic"><float name="alpha" value="{alpha}"/>'
             f'<string name="distribution" value="{dist}"/>')  # fmt: skip
    p = tmp_path / "rough.xml"
    p.write_text(PLASTIC.replace('<bsdf type="plastic">', rough))
    sc = load_mitsuba_xml(p)
    assert "read as diffuse" in capsys.readouterr().err
    (m,) = sc.materials.values()
    eta = 1.49 / 1.000277
    r_int = internal_reflectance(alpha, eta, dist)
    r1 = rough_reflectance(1.0, alpha, eta, dist)[0]
    want = np.array([0.2, 0.5, 0.8]) / (1 - r_int) * (1 - r1) ** 2 / eta**2
    assert np.allclose(m.diffuse, want) and np.allclose(m.specular, r1)
    assert m.shininess == pytest.approx((1 / alpha**2 - 1) / 2) and m.mirror == (0, 0, 0)
    ours = np.asarray(render(sc, spp=64), np.float64)[..., :3]
    theirs = np.array(mi.render(mi.load_file(str(p)), spp=256))[..., :3]
    c = (slice(21, 27), slice(29, 35))
    ratio = float((theirs[c] / ours[c]).mean())
    assert 0.97 <= ratio <= 1.03, ratio
    e = 1 / eta  # the control: the smooth coat's F_dr (Egan and Hilgeman, as Mitsuba's)
    fdr = 0.0636 / e + e * (e * -1.4399 + 0.7099) + 0.6681
    if alpha >= 0.3:
        assert not 0.97 <= ratio * (1 - fdr) / (1 - r_int) <= 1.03


@pytest.mark.parametrize("kind", ["plastic", "roughplastic"])
def test09g_a_plastic_coat_thinner_than_the_outside_is_refused(tmp_path, kind):
    """int_ior below ext_ior: the nearest lobes (internal reflection of a denser coat)
    came out 7.5x (roughplastic) and 13x (plastic) Mitsuba's image; equal indices Mitsuba
    refuses."""
    for ior in ("1.0", "1.000277"):
        bsdf = f'<bsdf type="{kind}"><float name="int_ior" value="{ior}"/>'
        p = tmp_path / "p.xml"
        p.write_text(PLASTIC.replace('<bsdf type="plastic">', bsdf))
        with pytest.raises(SceneError, match=r"int_ior / ext_ior = .*expected a coat denser"):
            load_mitsuba_xml(p)


def test09_import_mappings_of_values(doc):
    # max_depth: direct 0, path M -> M - 2, -1 (and no integrator) -> our largest
    path5 = '<integrator type="path"><integer name="max_depth" value="5"/></integrator>'
    for integ, want in ((path5, 3), ('<integrator type="path"/>', 64), ("", 64)):
        assert load_mitsuba_xml(doc("", integ)).render.max_depth == want
    # fov_axis: each axis gives the vertical fov of an 8 x 6 film
    a = 8 / 6
    axes = (("x", 1 / a), ("y", 1), ("diagonal", 1 / np.hypot(1, a)), ("smaller", 1))
    for axis, t in (*axes, ("larger", 1 / a)):
        p = doc(sensor=f'<string name="fov_axis" value="{axis}"/>')
        want = np.degrees(2 * np.arctan(np.tan(np.radians(20)) * t))
        assert load_mitsuba_xml(p).camera.fov == pytest.approx(want), axis
    # constant -> ambient and background (unless hidden)
    s = load_mitsuba_xml(
        doc('<emitter type="constant"><rgb name="radiance" value="0.2"/></emitter>')
    )
    assert s.render.ambient == s.render.background == (0.2, 0.2, 0.2)
    hidden = '<integrator type="direct"><boolean name="hide_emitters" value="true"/></integrator>'
    s = load_mitsuba_xml(doc('<emitter type="constant"/>', hidden))
    assert s.render.ambient == (1.0, 1.0, 1.0) and s.render.background == (0.0, 0.0, 0.0)
    # dielectrics: ior = int_ior / ext_ior (names from Mitsuba's table); conductors: mirrors
    s = load_mitsuba_xml(
        doc(
            '<bsdf type="dielectric" id="g"><string name="int_ior" value="water"/></bsdf>'
            '<bsdf type="dielectric" id="h"><float name="int_ior" value="1.5"/>'
            '<float name="ext_ior" value="1.25"/></bsdf>'
            '<bsdf type="conductor" id="m">'
            '<rgb name="specular_reflectance" value="0.5, 0.6, 0.7"/></bsdf>'
        )
    )
    g, h, m = (s.materials[k] for k in "ghm")
    assert g.fresnel and g.ior == IOR_TABLE["water"] / IOR_TABLE["air"] and h.ior == 1.2
    assert m.mirror == (0.5, 0.6, 0.7) and not m.fresnel and m.diffuse == (0, 0, 0)
    # a principal point offset: an off-centre view-plane window
    c = load_mitsuba_xml(doc(sensor='<float name="principal_point_offset_x" value="0.25"/>')).camera
    t = np.tan(np.radians(20)) / a  # fov_axis x, Mitsuba's default
    assert c.fov is None and c.window == pytest.approx((-0.5 * t * a, 1.5 * t * a, -t, t))


CUBE_CHECKER = '<bsdf type="diffuse"><texture type="checkerboard" name="reflectance"/></bsdf>'
ERRORS = [
    # (body, the first text of the line named, what the message says)
    ('<shape type="bsplinecurve"/>', "bsplinecurve", "subset (supported: sphere, rectangle, cube"),
    ('<shape type="sphere"><bsdf type="principled"/></shape>', "princ", "supported: diffuse, co"),
    (
        '<bsdf type="diffuse" id="x">\n<float name="alpha" value="0.1"/></bsdf>',
        "<float",
        '<float name="alpha"> in <bsdf type="diffuse">: not in the supported subset '
        "(supported: reflectance)",
    ),
    ('<shape type="sphere"><float name="radius" value="$r"/></shape>', "$r", "$r is not defined"),
    (
        '<shape type="sphere"><float name="radius" value="x"/></shape>',
        '"x"',
        '1 finite number, got "x"',
    ),
    ('<bsdf type="conductor"><string name="material" value="Au"/></bsdf>', "Au", 'only "none"'),
    (
        '<shape type="sphere"><bsdf type="roughconductor"><float name="alpha" value="0.0001"/>'
        "</bsdf></shape>",
        "<float",
        '<float name="alpha">: expected an alpha from 0.000707 (a Phong lobe of shininess',
    ),
    # what Mitsuba 3.9.1 refuses is refused (a negative reflectance once became black)
    (
        '<shape type="sphere"><bsdf type="diffuse"><rgb name="reflectance" value="-0.5"/>'
        "</bsdf></shape>",
        "<rgb",
        'reflectance">: expected values from 0 to 1 (a reflectance), got "-0.5"',
    ),
    (
        '<bsdf type="dielectric"><rgb name="specular_transmittance" value="1, 2, 1"/></bsdf>',
        "<rgb",
        "expected values from 0 to 1",
    ),
    (
        '<shape type="sphere"><point name="center" value="1, 0, 0" x="2"/></shape>',
        "<point",
        '<point name="center">: a value and x: expected one way',
    ),
    (
        '<shape type="sphere"><point name="center" x="1" y="2"/></shape>',
        "<point",
        "expected a value or x, y and z (no z)",
    ),
    (
        '<shape type="sphere"><float name="radius" value="1" foo="bar"/></shape>',
        "<float",
        '<float>: unexpected attribute "foo"',
    ),
    (
        '<shape type="sphere"><float name="radius" value="1_0"/></shape>',
        "1_0",
        'expected 1 finite number, got "1_0"',
    ),
    ('<bsdf type="dielectric"><string name="int_ior" value="ice"/></bsdf>', "ice", "unknown mat"),
    (f'<shape type="cube">{CUBE_CHECKER}</shape>', "cube", "other uv than our box"),
    ('<shape type="cube"><boolean name="flip_normals" value="true"/></shape>', "flip", "sphere, r"),
    ('<shape type="sphere"><emitter type="area"/></shape>', "area", "area emitters are not"),
    ('<shape type="sphere"><ref id="nope"/></shape>', "nope", '<ref id="nope">: no element has'),
    ('<bsdf type="diffuse" id="a"/>\n<bsdf type="diffuse" id="a"/>', "\n<bsdf", 'id "a" is alrea'),
    (
        '<shape type="sphere"><transform name="to_world"><scale x="1" y="2" z="1"/></transform>'
        "</shape>",
        "sphere",
        '<shape type="sphere">: a sphere accepts only rotations',
    ),
    ('<shape type="ply"><string name="filename" value="no.ply"/></shape>', "ply", '"no.ply" not f'),
    ('<emitter type="envmap"/>', "envmap", "supported: point, spot, directional, constant"),
    ('<medium type="homogeneous"/>', "homo", "supported at the top level: default, include"),
    ('<shape type="sphere"></shap>', "</shap>", "malformed XML: mismatched tag"),
    ('<sensor type="perspective"><float name="fov" value="3"/></sensor>', '"3"', "a second <se"),
    # a BSDF that contains itself through <ref>s (it recursed until Python gave up)
    (
        '<bsdf type="twosided" id="s"><ref id="s"/></bsdf>'
        '<shape type="sphere"><ref id="s"/></shape>',
        "twosided",
        '<bsdf type="twosided">: contains itself through <ref> (a cycle)',
    ),
    (
        '<bsdf type="blendbsdf" id="p"><float name="weight" value="0.5"/><ref id="q"/>'
        '<bsdf type="diffuse"/></bsdf><bsdf type="twosided" id="q"><ref id="p"/></bsdf>'
        '<shape type="sphere"><ref id="p"/></shape>',
        "blendbsdf",
        "contains itself through <ref> (a cycle)",
    ),
]


@pytest.mark.parametrize("body, needle, message", ERRORS, ids=[e[2][:24] for e in ERRORS])
def test10_import_errors_name_the_line(doc, body, needle, message):
    p = doc(body)
    text = p.read_text()
    line = text[: text.index(body) + body.index(needle) + 1].count("\n") + 1
    with pytest.raises(SceneError) as e:
        load_mitsuba_xml(p)
    got = str(e.value)
    assert got.startswith(f"{p}: line {line}: ") and message in got, got
    assert "\n" not in got


def test11_import_document_errors(tmp_xml):
    cases = [
        ('<scene version="0.6.0"/>', 1, "expected version 2.x or 3.x"),
        ("<scene/>", 1, "expected version 2.x or 3.x"),
        ('<!DOCTYPE scene>\n<scene version="3.0.0"/>', 1, "DTDs and entities are not supported"),
        ('<scene version="3.0.0">\n<include filename="s.xml"/>\n</scene>', 2, "includes itself"),
        ('<scene version="3.0.0">\n<include filename="no.xml"/>\n</scene>', 2, "not found"),
        ('<scene version="3.0.0">\n<include filename="."/>\n</scene>', 2, "is a folder, not a"),
        ('<scene version="3.0.0">\n<default name="" value="1"/>\n</scene>', 2, "a parameter name"),
        ('<scene version="3.0.0">\n</scene>', None, "no <sensor>"),
        (
            '<scene version="3.0.0">\n<integrator type="path">\n'
            '<integer name="max_depth" value="1"/></integrator></scene>',
            3,
            "renders no lit surface",
        ),
    ]
    for text, line, message in cases:
        p = tmp_xml(text)
        with pytest.raises(SceneError) as e:
            load_mitsuba_xml(p)
        where = f"{p}: line {line}: " if line else f"{p}: "
        assert str(e.value).startswith(where) and message in str(e.value), str(e.value)
    # an include cycle through two files, named at the line of the include that closes it
    tmp_xml('<scene version="3.0.0">\n\n<include filename="a.xml"/>\n</scene>', "b.xml")
    a = tmp_xml('<scene version="3.0.0">\n<include filename="b.xml"/>\n</scene>', "a.xml")
    with pytest.raises(
        SceneError, match=re.escape(f"{a.parent / 'b.xml'}: line 3: ") + ".*a cycle"
    ) as e:
        load_mitsuba_xml(a)
    # the chain, not "includes itself" (an outside user's report)
    assert "closes a cycle: a.xml -> b.xml -> a.xml" in str(e.value), str(e.value)


def test11b_import_integers_as_mitsuba_reads_them(doc):
    """An integer is digits with an optional minus, as Mitsuba parses it: "+4" and "1_6"
    (which Python's int reads) are refused at their line."""
    for text in ("+4", "1_6", "4.0"):
        sensor = (
            f'<sampler type="independent"><integer name="sample_count" value="{text}"/></sampler>'
        )
        with pytest.raises(
            SceneError, match=f'line 3: .*expected an integer, got "{re.escape(text)}"'
        ):
            load_mitsuba_xml(doc(sensor=sensor))
    sensor = '<sampler type="independent"><integer name="sample_count" value=" 9 "/></sampler>'
    assert load_mitsuba_xml(doc(sensor=sensor)).render.spp == 9


def test11c_import_says_where_it_approximates(doc, capsys):
    """Mitsuba's path tracer (also when no integrator is given) over diffuse surfaces,
    and a reconstruction filter other than a box (a gaussian by default), are read as the
    nearest (README) and said in a warning each at their line; direct light through a
    box filter, or a path over mirrors alone, say nothing."""
    sphere = '<shape type="sphere"><bsdf type="diffuse" id="paint"/></shape>'
    mirror = '<shape type="sphere"><bsdf type="conductor" id="chrome"/></shape>'
    box = '<rfilter type="box"/>'
    load_mitsuba_xml(doc(sphere, integrator='<integrator type="path"/>', sensor=""))
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 2, err
    assert 'line 2: warning: <integrator type="path">' in err[0] and "(paint)" in err[0]
    assert "warning: the gaussian reconstruction filter (Mitsuba default) read as our box" in err[1]
    load_mitsuba_xml(doc(sphere, integrator="", sensor=""))
    assert "warning: no <integrator> (Mitsuba's path tracer)" in capsys.readouterr().err
    for body, integ in (
        (sphere, '<integrator type="direct"/>'),
        (mirror, '<integrator type="path"/>'),
    ):
        p = doc(body, integrator=integ)
        p.write_text(p.read_text().replace('<film type="hdrfilm">', '<film type="hdrfilm">' + box))
        load_mitsuba_xml(p)
        assert capsys.readouterr().err == ""


def test11d_the_scene_property_of_embree_robustness(doc):
    """``<boolean name="embree_use_robust_intersection">`` in the scene itself (Mitsuba 3's
    docs) is read (ours is always robust); a bad value, or another top-level property, is
    refused at its line."""
    sphere = '<shape type="sphere"/>'
    for v in ("true", "false"):
        body = f'<boolean name="embree_use_robust_intersection" value="{v}"/>' + sphere
        assert len(load_mitsuba_xml(doc(body)).objects) == 1
    with pytest.raises(SceneError, match="line 5: .*expected true or false"):
        load_mitsuba_xml(doc('<boolean name="embree_use_robust_intersection" value="yes"/>'))
    with pytest.raises(SceneError, match='line 5: <boolean name="other">: not in the supported'):
        load_mitsuba_xml(doc('<boolean name="other" value="true"/>'))


def test11e_a_lookat_without_up_is_mitsubas(mi, doc):
    """``<lookat>`` without ``up`` (Mitsuba picks one): our camera's frame is the one
    Mitsuba builds, for views along and across the axes."""
    for o, t in (((0, 0, 3), (0, 0, 0)), ((1, 2, 3), (0, 0, 0)), ((0.3, 0.2, -4), (1, 1, 1))):
        la = f'<lookat origin="{", ".join(map(str, o))}" target="{", ".join(map(str, t))}"/>'
        p = doc('<shape type="sphere"/>', sensor=f'<transform name="to_world">{la}</transform>')
        cam = load_mitsuba_xml(p).camera
        want = np.array(mi.load_file(str(p)).sensors()[0].world_transform().matrix)
        assert np.allclose(cam.true_up, want[:3, 1], atol=1e-6), (o, t)
        assert np.allclose(cam.forward, want[:3, 2], atol=1e-6), (o, t)
    bad = doc(
        sensor='<transform name="to_world"><lookat origin="1, 1, 1" target="1, 1, 1"/></transform>'
    )
    with pytest.raises(SceneError, match="origin and target coincide"):
        load_mitsuba_xml(bad)


def test11f_a_mirror_beside_a_dielectric_that_only_refracts(doc, capsys):
    """What the export writes for our non-Fresnel mirror + transmission (a conductor
    blended with a dielectric of no reflection) reads back as that pair, with a warning
    (nearest: Mitsuba weights the refraction by 1 - F); a mirror beside a dielectric that
    also reflects has no counterpart and is refused."""
    glass = (
        '<bsdf type="dielectric"><float name="int_ior" value="1.5"/><float name="ext_ior" '
        'value="1"/><rgb name="specular_reflectance" value="{kr}"/></bsdf>'
    )
    body = (
        '<shape type="sphere"><bsdf type="blendbsdf"><float name="weight" value="0.75"/>'
        '<bsdf type="conductor"/>' + glass + "</bsdf></shape>"
    )
    m = next(iter(load_mitsuba_xml(doc(body.format(kr="0"))).materials.values()))
    assert (m.fresnel, m.ior) == (False, 1.5)
    assert np.allclose(m.mirror, 0.25) and np.allclose(m.transmission, 0.75)
    assert (
        "only refracts read as our mirror + transmission without Fresnel" in capsys.readouterr().err
    )
    with pytest.raises(SceneError, match="a mirror and a dielectric: our mirror weight is"):
        load_mitsuba_xml(doc(body.format(kr="1")))


def test12_import_refuses_camera_transforms(doc):
    scaled = doc(sensor='<transform name="to_world"><scale value="2"/></transform>')
    with pytest.raises(SceneError, match="expected a rotation and translation"):
        load_mitsuba_xml(scaled)
    ortho = doc(sensor='<transform name="to_world"><scale x="2" y="1"/></transform>')
    ortho.write_text(
        ortho.read_text().replace(
            'type="perspective"><float name="fov" value="40"/>', 'type="orthographic">'
        )
    )
    with pytest.raises(SceneError, match="equal x and y factors"):
        load_mitsuba_xml(ortho)


# ============================================================================= round trip
ROUND_TRIP = """\
[render]
width = 64
height = 48
spp = 4
max_depth = 3

[camera]
position = [0.3, 1.6, 5.5]
look_at = [0.0, 0.6, 0.0]
{camera}

[materials.floor]
checker = {{ colors = [[0.8, 0.8, 0.75], [0.2, 0.3, 0.5]], scale = 4 }}

[materials.chrome]
mirror = [0.9, 0.85, 0.8]

[materials.glass]
fresnel = true
ior = 1.5

[materials.green]
diffuse = [0.2, 0.6, 0.3]
mirror = 0.2

[[lights]]
type = "point"
position = [-2.0, 5.0, 3.0]
intensity = [40.0, 40.0, 40.0]

[[objects]]
type = "rectangle"
material = "floor"
transform = [{{rotate_x = -90}}, {{scale = 4}}]

[[objects]]
type = "sphere"
material = "chrome"
center = [-0.8, 0.7, 0.0]
radius = 0.7

[[objects]]
type = "sphere"
material = "glass"
center = [0.9, 0.6, 0.6]
radius = 0.6

[[objects]]
type = "mesh"
file = "{mesh}"
material = "green"
shading = "phong"
transform = [{{scale = 0.4}}, {{rotate_y = 20}}, {{translate = [0.2, 0.4, 1.6]}}]
"""


@pytest.mark.parametrize(
    "camera",
    [
        "fov = 40",
        'type = "orthographic"\nview_height = 4.0',
        'type = "oblique"\nview_height = 4.0\npreset = "cabinet"',
        'type = "oblique"\nview_height = 4.0\nalpha = 60\nphi = 200',
    ],
)
def test13_round_trip(write_scene, tmp_path, camera):
    """Diffuse + checker, a mirror (conductor), a Fresnel dielectric, a diffuse + mirror sum
    (blendbsdf), a point light; a sphere, a rectangle and a phong mesh: exported, read back,
    rendered by us: the same image within float32 rounding (the PLY's float32 vertices)."""
    text = ROUND_TRIP.format(camera=camera, mesh=DATA / "octahedron.ply")
    scene = load_scene(write_scene(text))
    exp, paths = export_mitsuba(scene, tmp_path / "out")
    assert exp.notes == [] or [n.split(":")[0] for n in exp.notes] == ["render.max_depth"]
    back = load_mitsuba_xml(paths[0])
    assert back.render.max_depth == 3 and back.render.spp == 4
    for k, m in scene.materials.items():
        b = back.materials[k]
        assert np.allclose(b.diffuse, m.diffuse, atol=1e-15)
        assert np.allclose(b.mirror, m.mirror, atol=1e-15)
        assert (b.fresnel, b.ior, b.twosided) == (m.fresnel, m.ior, m.twosided)
    a = np.asarray(render(scene))
    b = np.asarray(render(back))
    d = np.abs(a - b)
    assert d.max() <= 3e-7 and (d > 0).mean() < 0.02, (d.max(), (d > 0).mean())
    if "oblique" in camera:  # the sheared orthographic sensor reads back as our oblique camera
        assert back.camera.type == "oblique"
        assert np.isclose(back.camera.l1, scene.camera.l1, rtol=1e-12)
        assert np.isclose(back.camera.phi % 360, scene.camera.phi % 360, atol=1e-9)


def test13b_round_trip_of_a_phong_lobe(write_scene, tmp_path, capsys):
    """The Phong lobe, exported as the nearest roughconductor (alpha = sqrt(1 / (2n + 1))),
    reads back as the lobe it was (n = (1 / alpha^2 - 1) / 2, k_s), said in a warning at
    its line, and renders as the original; a roughconductor that is not ours is refused."""
    text = ROUND_TRIP.format(camera="fov = 40", mesh=DATA / "octahedron.ply").replace(
        "mirror = 0.2", "mirror = 0.2\nspecular = [0.15, 0.12, 0.1]\nshininess = 64"
    )
    scene = load_scene(write_scene(text))
    exp, paths = export_mitsuba(scene, tmp_path / "out")
    capsys.readouterr()
    back = load_mitsuba_xml(paths[0])
    err = capsys.readouterr().err
    assert re.search(r'line \d+: warning: <bsdf type="roughconductor"> .* shininess 64 ', err), err
    m, b = scene.materials["green"], back.materials["green"]
    assert np.isclose(b.shininess, 64, rtol=1e-12)
    assert np.allclose(b.specular, m.specular, atol=1e-15)
    assert np.allclose(b.diffuse, m.diffuse, atol=1e-15)
    d = np.abs(np.asarray(render(scene)) - np.asarray(render(back)))
    assert d.max() <= 3e-7, d.max()
    rough = paths[0].read_text()
    for change, message in [
        ('"material" value="none"', 'only "none"'),
        ('"distribution" value="beckmann"', "expected beckmann or ggx"),
    ]:
        what, new = change, change.replace("none", "Au").replace("beckmann", "phong")
        paths[0].write_text(rough.replace(what, new))
        with pytest.raises(SceneError, match=message):
            load_mitsuba_xml(paths[0])


def test14b_an_image_texture_reads_back(write_scene, tmp_path):
    """The export's bitmap (to_uv = scale(s, -s) on its PLY meshes) reads back as our
    texture of scale s and renders as the original; on an OBJ, whose v Mitsuba flips, a
    bitmap without to_uv is ours as it is; the wrong way up is refused at the shape."""
    import OpenImageIO as oiio

    img = np.zeros((4, 6, 3), np.uint8)
    img[:2, :3], img[:2, 3:], img[2:, :3], img[2:, 3:] = (255, 0, 0), (0, 255, 0), (0, 0, 255), 255
    oiio.ImageBuf(img).write(str(tmp_path / "tex.png"))
    checker = "checker = {{ colors = [[0.8, 0.8, 0.75], [0.2, 0.3, 0.5]], scale = 4 }}"
    text = SCENE.replace(checker, 'texture = {{ file = "tex.png", scale = 1.5 }}')
    scene = load_scene(write_scene(text.format(camera=CAMERAS["fov"], light=POINT)))
    exp, paths = export_mitsuba(scene, tmp_path / "out")
    back = load_mitsuba_xml(paths[0])
    textured = [m for m in back.materials.values() if m.texture is not None]
    assert len(textured) == 1 and textured[0].texture.scale == 1.5
    d = np.abs(np.asarray(render(scene)) - np.asarray(render(back)))
    assert d.max() <= 3e-7, d.max()
    xml = paths[0].read_text()
    paths[0].write_text(xml.replace('<scale x="1.5" y="-1.5"/>', '<scale x="1.5" y="1.5"/>'))
    with pytest.raises(
        SceneError, match=r"with a bitmap of to_uv scale\(1.5, 1.5\).*scale\(s, -s\)"
    ):
        load_mitsuba_xml(paths[0])


def test14c_a_bitmap_on_an_obj_renders_as_mitsuba(mi, tmp_path):
    """Mitsuba flips an OBJ's v (flip_tex_coords, default true), so a bitmap without
    to_uv shows the image the same way up as our texture on the OBJ's uv: Mitsuba's render
    of the file and ours agree within the sampling bounds; flip_tex_coords false without
    a flipping to_uv would show it upside down, and is refused."""
    import OpenImageIO as oiio

    img = np.zeros((4, 6, 3), np.uint8)
    img[:2, :3], img[:2, 3:], img[2:, :3], img[2:, 3:] = (255, 0, 0), (0, 255, 0), (0, 0, 255), 255
    oiio.ImageBuf(img).write(str(tmp_path / "tex.png"))
    (tmp_path / "quad.obj").write_text(
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
        "vn 0 0 1\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
    )
    xml = tmp_path / "s.xml"

    def write(shape_extra=""):
        xml.write_text(
            '<scene version="3.0.0"><integrator type="direct"/>'
            '<sensor type="perspective"><float name="fov" value="40"/>'
            '<transform name="to_world"><lookat origin="0, 0, 3" target="0, 0, 0" up="0, 1, 0"/>'
            '</transform><film type="hdrfilm"><integer name="width" value="32"/>'
            '<integer name="height" value="32"/><rfilter type="box"/></film></sensor>'
            '<emitter type="point"><point name="position" value="0, 0, 3"/>'
            '<rgb name="intensity" value="9, 9, 9"/></emitter>'
            '<shape type="obj"><string name="filename" value="quad.obj"/>' + shape_extra +
            '<bsdf type="diffuse"><texture type="bitmap" name="reflectance">'
            '<string name="filename" value="tex.png"/></texture></bsdf></shape></scene>'
        )  # fmt: skip
        return xml

    ours = load_mitsuba_xml(write())
    theirs = np.array(mi.render(mi.load_file(str(xml)), spp=MITSUBA_SPP))
    _within(_stats(render(ours, spp=OURS_SPP), theirs))
    with pytest.raises(SceneError, match=r"to_uv = scale\(s, -s\)"):
        load_mitsuba_xml(write('<boolean name="flip_tex_coords" value="false"/>'))
    write()
    xml.write_text(
        xml.read_text().replace(
            '<shape type="obj"><string name="filename" value="quad.obj"/>', '<shape type="cube">'
        )
    )
    with pytest.raises(SceneError, match="with a bitmap: Mitsuba's cube has other uv"):
        load_mitsuba_xml(xml)


def test14_export_image_texture(mi, write_scene, tmp_path):
    """An image texture becomes Mitsuba's ``bitmap`` (copied into textures/) with
    ``to_uv = scale(s, -s)``: our uv (0, 0) is the image's bottom-left, Mitsuba's top-left."""
    from raytrace.scene import model

    if not hasattr(model, "ImageTexture"):
        pytest.skip("image textures are not in this tree")
    import OpenImageIO as oiio

    img = np.zeros((4, 6, 3), np.uint8)  # four coloured quadrants and a white corner texel
    img[:2, :3], img[:2, 3:], img[2:, :3], img[2:, 3:] = (255, 0, 0), (0, 255, 0), (0, 0, 255), 255
    img[0, 0] = 255
    oiio.ImageBuf(img).write(str(tmp_path / "tex.png"))
    checker = "checker = {{ colors = [[0.8, 0.8, 0.75], [0.2, 0.3, 0.5]], scale = 4 }}"
    text = SCENE.replace(checker, 'texture = {{ file = "tex.png", scale = 1.5 }}')
    scene = load_scene(write_scene(text.format(camera=CAMERAS["fov"], light=POINT)))
    exp, paths = export_mitsuba(scene, tmp_path / "out")
    assert (tmp_path / "out" / "textures" / "tex.png").read_bytes() == (
        tmp_path / "tex.png"
    ).read_bytes()
    assert '<scale x="1.5" y="-1.5"/>' in exp.xml
    img = np.array(mi.render(mi.load_file(str(paths[0])), spp=MITSUBA_SPP))
    _within(_stats(render(scene, spp=OURS_SPP), img))
    # two materials of one image, one of them named as it: one copy, under its own name
    # (an outside user's fresh export had tex_2.png, tex_3.png, the image twice)
    two = text.replace("[materials.red]\ndiffuse = [0.7, 0.15, 0.1]",
                       '[materials.red]\ntexture = {{ file = "tex.png" }}')  # fmt: skip
    two = two.replace("[materials.white]", "[materials.tex]\ndiffuse = 0.5\n\n[materials.white]")
    assert two.count("tex.png") == 2
    scene2 = load_scene(write_scene(two.format(camera=CAMERAS["fov"], light=POINT)))
    _, paths2 = export_mitsuba(scene2, tmp_path / "out2")
    copies = sorted(p.name for p in (tmp_path / "out2" / "textures").iterdir())
    assert copies == ["tex.png"], copies


@pytest.mark.parametrize(
    "emitter, key",
    [
        ('<emitter type="point"><spectrum name="intensity" value="15"/></emitter>', "intensity"),
        ('<emitter type="directional"><vector name="direction" value="0,0,-1"/>'
         '<spectrum name="irradiance" value="2"/></emitter>', "irradiance"),
        ('<emitter type="constant"><spectrum name="radiance" value="0.5"/></emitter>', "radiance"),
    ],
)  # fmt: skip
def test15_an_emitters_uniform_spectrum_is_mitsubas_d65(mi, tmp_path, emitter, key, capsys):
    """Sweep 17: a point light's ``<spectrum value="15"/>`` was read as grey 15, where
    Mitsuba's RGB variants read an emitter's uniform spectrum as that much of their D65
    illuminant, (18.07, 14.22, 13.63): the image was 0.2 too dark in red.  Each emitter's
    value must be the one Mitsuba itself holds for the same file (``mi.traverse``), and
    an ``<rgb>`` of the same number stays grey (the control)."""
    head = ('<scene version="3.0.0"><integrator type="direct"/><shape type="sphere"/>'
            '<sensor type="perspective"/>')  # fmt: skip
    path = tmp_path / "e.xml"
    path.write_text(head + emitter + "</scene>")
    theirs = next(np.array(v) for k, v in mi.traverse(mi.load_file(str(path))).items()
                  if k.endswith(f"{key}.value"))  # fmt: skip
    data, _ = read_mitsuba_xml(path)
    ours = data["render"]["ambient"] if key == "radiance" else data["lights"][0][key]
    assert np.allclose(ours, theirs, rtol=1e-6), (ours, theirs)
    assert not np.allclose(theirs, theirs[0])  # not grey
    path.write_text(head + re.sub(r'<spectrum (name="\w+") value="([\d.]+)"/>',
                                  r'<rgb \1 value="\2"/>', emitter) + "</scene>")  # fmt: skip
    data, _ = read_mitsuba_xml(path)
    grey = data["render"]["ambient"] if key == "radiance" else data["lights"][0][key]
    assert np.allclose(grey, grey[0]) and grey[0] == float(
        re.search(r'value="([\d.]+)"/>', emitter)[1]
    )
    if key == "radiance":  # README: nearest, which the reading says
        assert "read as our ambient term k_a I_a, unoccluded" in capsys.readouterr().err


@pytest.mark.parametrize(
    "shape, fragment",
    [
        ('<emitter type="point" id="L"/><shape type="sphere"><ref id="L"/></shape>',
         r'<emitter type="point"> in <shape type="sphere">: only an area emitter may sit'),
        ('<shape><float name="radius" value="1"/></shape>',
         r"<shape>: no type attribute \(expected one of sphere"),
    ],
)  # fmt: skip
def test16_shape_mistakes_say_what_they_are(tmp_path, shape, fragment):
    """Sweep 17: a <ref> to a point light inside a shape was called an unsupported area
    emitter, and a shape without a type "not in the supported subset"."""
    p = tmp_path / "s.xml"
    p.write_text('<scene version="3.0.0"><sensor type="perspective"/>' + shape + "</scene>")
    with pytest.raises(SceneError, match=fragment):
        load_mitsuba_xml(p)


def test16b_a_document_whose_root_is_not_a_scene_says_so(tmp_path):
    """Sweep 17: a file whose root is ``<shape version="3.0.0" type="sphere"/>`` said
    '<shape>: unexpected attribute "version"'."""
    p = tmp_path / "s.xml"
    p.write_text('<shape version="3.0.0" type="sphere"/>')
    with pytest.raises(SceneError, match=r'<shape>: expected a <scene version="3.x"> document'):
        load_mitsuba_xml(p)
