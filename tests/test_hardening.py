"""Hostile inputs at the film, the command line and the comparison: nothing is lost, no
non-finite value reaches a file, and every mistake is one line with exit 2."""

import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT, SCENES, write_raw_exr

import raytrace.film as film
from raytrace.cli import main
from raytrace.film import read_image, write_image

SCENE = """
[render]
width = 24
height = 16
spp = 1
seed = {seed}
[camera]
type = "perspective"
position = [0, 0, {z}]
look_at = [0, 0, 0]
fov = {fov}
[materials.m]
diffuse = 0.8
[[lights]]
type = "point"
position = [0, 3, 4]
intensity = {intensity}
[[objects]]
type = "sphere"
center = [0, 0, 0]
radius = {radius}
material = "m"
"""


def _scene(write_scene, seed=0, z=4.0, fov=40, intensity=10.0, radius=1.0):
    return write_scene(SCENE.format(seed=seed, z=z, fov=fov, intensity=intensity, radius=radius))


def _run(argv, capsys):
    try:
        rc = main(argv)
    except SystemExit as e:
        rc = e.code
    return rc, capsys.readouterr().err


def test01_half_never_writes_inf(write_scene, tmp_path, capsys):
    """A light of 1e9 W/sr and a camera 1e6 away: R, G, B and Z beyond the half range are
    clamped to +-65504 (and said so), never written as Inf."""
    out = tmp_path / "h.exr"
    sc = _scene(write_scene, z=1e6, fov=0.0002, intensity=1e9, radius=1.0)
    rc, err = _run(["render", str(sc), "-o", str(out), "--half", "-q"], capsys)
    assert rc == 0, err
    px, names, meta = read_image(out)
    assert np.isfinite(px).all()
    assert np.abs(px).max() <= film.HALF_MAX
    clamped = meta["raytrace:half_clamped"].split(",")
    assert "Z" in clamped and "R" in clamped
    assert px[..., names.index("Z")].max() == film.HALF_MAX
    assert "warning" in err and "clamped" in err


def test02_write_image_replaces_non_finite_values(tmp_path):
    px = np.ones((40, 30, 2), np.float32)
    px[3, 4, 0], px[5, 6, 1], px[7, 8, 0] = np.nan, np.inf, -np.inf
    write_image(tmp_path / "x.exr", px, ["R", "Z"])
    back, _, _ = read_image(tmp_path / "x.exr")
    assert np.isfinite(back).all() and back[3, 4, 0] == 0
    # beyond float32 (radiance finite in the kernel's float64): the largest float32, the
    # brightest value a file can hold, not 0 (which turned the brightest pixels black)
    assert back[5, 6, 1] == film.F32_MAX and back[7, 8, 0] == -film.F32_MAX
    assert np.array_equal(back[px == 1], px[px == 1])


def test02b_radiance_beyond_float32_is_the_brightest_pixel(tmp_path, capsys):
    """A scene inside every limit (a light and background of 1e9 between two facing
    quads whose reflection weight k_s is 1e6: the weights compound along the tree)
    whose radiance exceeds float32: no pixel is black where the render is brightest."""
    scene = tmp_path / "hot.nff"
    scene.write_text(
        "v\nfrom 0 -5 0\nat 0 0 0\nup 0 0 1\nangle 40\nresolution 32 24\n"
        "b 1e9 1e9 1e9\nl 0 -4 0 1e9 1e9 1e9\nf 1 1 1 1 1e6 1 0.9 1.5\n"
        "p 4\n-10 2 -10\n10 2 -10\n10 2 10\n-10 2 10\n"
        "p 4\n-10 -6 -10\n-10 -6 10\n10 -6 10\n10 -6 -10\n"
    )
    out = tmp_path / "hot.exr"
    assert main(["render", str(scene), "-o", str(out), "-q"]) == 0
    px, _, _ = read_image(out)
    rgb = px[..., :3]
    assert np.isfinite(rgb).all() and (rgb >= 0).all()
    hot = rgb.max(axis=-1) >= 1e38
    assert hot.any()
    ys, xs = np.nonzero(hot)
    box = rgb[ys.min() : ys.max() + 1, xs.min() : xs.max() + 1]
    assert (box.max(axis=-1) > 0).all()  # no black hole inside the hot region


def test02c_a_ray_tree_that_overflows_float64_is_the_brightest_not_black(tmp_path, capsys):
    """An outside user's scene inside every limit: a twosided mirror box of weight 1e6,
    64 bounces deep.  The throughput reached inf in float64 and inf times a zero term
    made NaN, written as 0: every pixel black, the brightest scene the darkest.  Now
    the throughput is held at config.THROUGHPUT_MAX and every pixel is float32's
    largest value; a tree that stays inside float32 (1.5 over 30 bounces) is untouched."""
    toml = """
[render]
width = 9
height = 7
spp = 1
max_depth = {depth}
ambient = 0.1
[camera]
type = "perspective"
position = [0.1, 0.2, 0.3]
look_at = [1, 0.5, -2]
fov = 60
[materials.mirror]
mirror = {mirror}
diffuse = 0.5
twosided = true
[[lights]]
type = "point"
position = [0, 0.5, 0]
intensity = 5
[[objects]]
type = "box"
material = "mirror"
transform = [{{ scale = 2 }}]
"""
    for depth, mirror in ((64, "1e6"), (64, "1e5"), (40, "1e9")):
        scene = tmp_path / "box.toml"
        scene.write_text(toml.format(depth=depth, mirror=mirror))
        out = tmp_path / "box.exr"
        assert main(["render", str(scene), "-o", str(out), "-q"]) == 0
        rgb = read_image(out)[0][..., :3]
        assert (rgb == film.F32_MAX).all(), (depth, mirror, rgb.min())
        assert main(["explain", str(scene), "--pixel", "4", "3"]) == 0
        text = capsys.readouterr().out
        assert "inf" not in text and "nan" not in text
    # the control: a tree that stays inside float32 is not clamped
    scene.write_text(toml.format(depth=30, mirror="1.5"))
    assert main(["render", str(scene), "-o", str(out), "-q"]) == 0
    rgb = read_image(out)[0][..., :3]
    assert np.isfinite(rgb).all() and 0 < rgb.max() < 1e38


def test03_chunked_write_is_exact(tmp_path, monkeypatch):
    """Writing a block of rows at a time gives the image written whole, every row."""
    rng = np.random.default_rng(5)
    px = rng.normal(size=(101, 37, 5)).astype(np.float32)
    monkeypatch.setattr(film, "CHUNK_BYTES", 37 * 5 * 4 * 7)  # 7 rows a block
    write_image(tmp_path / "c.exr", px, list("RGBAZ"))
    back, _, _ = read_image(tmp_path / "c.exr")
    assert np.array_equal(back, px)


@pytest.mark.parametrize("codec", [c for c in film.EXR_COMPRESSIONS if c in ("zips", "zip",
                                   "zstd", "piz", "rle", "none")])  # fmt: skip
def test03b_lossless_codecs_round_trip(tmp_path, codec):
    """Every lossless codec offered writes an EXR that reads back bit for bit, and says
    which codec it holds (zstd through OpenImageIO's level-1 spelling)."""
    import OpenImageIO as oiio

    rng = np.random.default_rng(7)
    px = rng.normal(size=(33, 21, 4)).astype(np.float32)
    write_image(tmp_path / "c.exr", px, list("RGBA"), compression=codec)
    back, _, _ = read_image(tmp_path / "c.exr")
    assert np.array_equal(back, px)
    inp = oiio.ImageInput.open(str(tmp_path / "c.exr"))
    assert inp.spec().get_string_attribute("compression") == codec
    inp.close()


@pytest.mark.parametrize("seed", [2147483648, 2**63 - 1])
def test04_any_accepted_seed_writes(write_scene, tmp_path, capsys, seed):
    out = tmp_path / "s.exr"
    rc, err = _run(["render", str(_scene(write_scene, seed=seed)), "-o", str(out), "-q"], capsys)
    assert rc == 0, err
    assert read_image(out)[2]["raytrace:seed"] == str(seed)


def test05_memory_is_estimated_before_allocating(write_scene, tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(film, "available_memory", lambda: 1 << 30)
    sc = _scene(write_scene)
    out = tmp_path / "m.exr"
    for engine in ("raytrace", "raster"):
        argv = ["render", str(sc), "-o", str(out), "-q", "--width", "8192", "--height", "8192"]
        rc, err = _run([*argv, "--engine", engine], capsys)
        assert rc == 2 and "needs about" in err and "GiB of memory, 1.0 GiB is available" in err
        assert len(err.strip().splitlines()) == 1 and not out.exists()


def test06_compare_refuses_what_it_would_get_wrong(write_scene, tmp_path, capsys):
    ref = ROOT / "refs" / "whitted.exr"
    png = tmp_path / "t.png"
    film.write_png(png, np.full((4, 4, 3), 0.5, np.float32))
    rc, err = _run(["compare", str(png), str(ref)], capsys)
    assert rc == 2 and "expected an OpenEXR file of linear radiance" in err and str(png) in err
    disguised = tmp_path / "png.exr"  # the suffix is not the format
    disguised.write_bytes(png.read_bytes())
    rc, err = _run(["compare", str(disguised), str(ref)], capsys)
    assert rc == 2 and f"{disguised}: expected an OpenEXR file" in err and "PNG image" in err
    nan = tmp_path / "nan.exr"
    px, names, _ = read_image(ref)
    px[2, 3, 0] = np.nan
    write_raw_exr(nan, px, names)  # our writer would filter the NaN
    rc, err = _run(["compare", str(nan), str(ref)], capsys)
    assert rc == 2 and f"{nan}: 1 pixels of the test are NaN or infinite" in err
    small = tmp_path / "small.exr"
    write_image(small, np.zeros((18, 24, 3), np.float32), ["R", "G", "B"])
    rc, err = _run(["compare", str(small), str(ref)], capsys)
    assert rc == 2 and str(small) in err and str(ref) in err and "24x18" in err


def test07_errors_start_a_fresh_line_after_a_progress_bar(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    text = (SCENES / "whitted.toml").read_text()
    mesh = '\n[[objects]]\ntype = "mesh"\nfile = "nothere.ply"\nmaterial = "floor"\n'
    bad.write_text(text + mesh)
    rc, err = _run(["render", str(bad), "-o", str(tmp_path / "x.exr")], capsys)
    assert rc == 2
    assert err.splitlines()[-1].startswith(str(bad))


def test08_raster_clipping_with_huge_coordinates(write_scene, tmp_path, recwarn):
    """Found by the long fuzz run: a camera inside a sphere of radius 3.5e11, a mesh vertex
    at the eye.  Clipping an edge from -3.5e11 to +3.5e11 at the near plane put the new
    vertex behind the eye by rounding: divisions by zero, NaN in the projection."""
    (tmp_path / "t.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\n")
    sc = write_scene(
        """
        [render]
        width = 16
        height = 12
        [camera]
        type = "perspective"
        position = [0, 0, 0]
        look_at = [0, 0, 8.1]
        up = [0, 1, 0]
        z_prp = 0.0
        z_vp = -3.0
        window = [-2.0, 1.0, -2.0, 1.0]
        [materials.m]
        diffuse = 0.5
        [[lights]]
        type = "point"
        position = [0, 0, 5]
        intensity = 1
        [[objects]]
        type = "mesh"
        file = "t.obj"
        material = "m"
        [[objects]]
        type = "sphere"
        center = [0, 0, 0]
        radius = 350126013093.0
        material = "m"
        twosided = true
        """.replace("        twosided = true\n", "")
    )
    from raytrace.renderer import render

    res = render(sc, engine="raster")
    assert np.isfinite(res.film).all()
    assert not [w for w in recwarn if issubclass(w.category, RuntimeWarning)]


def test14_the_memory_check_sees_an_address_space_limit(tmp_path):
    """An outside user's finding: under ``ulimit -v`` the memory check compared with the
    machine's free memory, passed, and the profile's ray record then failed in numpy
    with a traceback.  The check now also counts what RLIMIT_AS leaves: one line."""
    script = tmp_path / "limited.py"
    script.write_text(
        "import resource, sys\n"
        "import numba  # noqa\n"
        "from raytrace import renderer  # noqa\n"
        "from raytrace.cli import main\n"
        "from raytrace.film import available_memory\n"
        "with open('/proc/self/status') as f:\n"
        "    vm = next(int(x.split()[1]) * 1024 for x in f if x.startswith('VmSize:'))\n"
        "resource.setrlimit(resource.RLIMIT_AS, (vm + 400 * 2**20, resource.RLIM_INFINITY))\n"
        "assert available_memory() <= 400 * 2**20\n"
        "sys.exit(main(['profile', 'scenes/whitted.toml', '--width', '256', '--height', "
        "'256', '--spp', '64', '--repeat', '1']))\n"
    )
    p = subprocess.run([sys.executable, str(script)], cwd=ROOT, capture_output=True, text=True,
                       timeout=300)  # fmt: skip
    assert p.returncode == 2, p.stderr
    assert "needs about" in p.stderr and "Traceback" not in p.stderr
    assert len(p.stderr.strip().splitlines()) == 1, p.stderr
