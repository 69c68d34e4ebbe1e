"""The command line end to end: outputs, metadata, atomic writes, user errors."""

import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT, SCENES

from raytrace.cli import main
from raytrace.film import read_image


def test01_render_exr_and_png(tmp_path, capsys):
    exr, png = tmp_path / "w.exr", tmp_path / "w.png"
    rc = main(
        [
            "render",
            str(SCENES / "whitted.toml"),
            "-o",
            str(exr),
            "--png",
            str(png),
            "--width",
            "40",
            "--height",
            "30",
            "--spp",
            "2",
            "--max-depth",
            "3",
            "--exposure",
            "1",
            "--channels",
            "yiq",
        ]
    )
    assert rc == 0
    err = capsys.readouterr().err
    assert "40x30, 2 spp" in err and "rays/s" in err and "camera 2,400" in err
    px, names, meta = read_image(exr)
    assert px.shape == (30, 40, len(names))
    for ch in ("R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z", "albedo.R", "depth", "yiq.Y"):
        assert ch in names
    assert meta["raytrace:spp"] == 2 and len(meta["raytrace:scene_sha256"]) == 64
    assert np.all(np.isfinite(px))
    d, _, _ = read_image(png)
    assert d.shape == (30, 40, 3)
    # a preview of each extra channel beside the EXR, and no temporaries left
    previews = ["w.yiq.I.png", "w.yiq.Q.png", "w.yiq.Y.png"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["w.exr", "w.png", *previews]
    y, _, _ = read_image(tmp_path / "w.yiq.Y.png")
    assert y.shape == (30, 40, 3) and np.all(y[..., 0] == y[..., 1])  # grey levels
    iq = read_image(tmp_path / "w.yiq.I.png")[0]
    assert np.ptp(iq[..., 0] - iq[..., 2]) > 0  # chroma in colour


def _run(*args, cwd=ROOT):
    return subprocess.run(
        [sys.executable, "-m", "raytrace", *args], capture_output=True, text=True, cwd=cwd
    )


def test02_python_dash_m_and_scene_error_exit_code(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(
        (SCENES / "whitted.toml").read_text().replace('material = "glass"', 'material = "glas"')
    )
    r = _run("render", str(bad), "-o", str(tmp_path / "x.exr"))
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert lines == [
        f'{bad}: objects[2].material: unknown material "glas" (did you mean "glass"?) '
        f"(defined: floor, mirror, glass)"
    ]
    assert "Traceback" not in r.stderr
    assert not (tmp_path / "x.exr").exists()


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["render", "nothere.toml"], "nothere.toml: file not found"),
        (
            ["render", "scenes/whitted.toml", "--spp", "0"],
            "--spp: expected an integer in [1, 65536]",
        ),
        (["render", "scenes/whitted.toml", "-o", "/nonexistent/dir/x.exr"], "does not exist"),
        (["render", "scenes/whitted.toml", "-o", "x.jpg"], "expected a .exr or .png"),
        (["frobnicate"], "invalid choice"),
    ],
)
def test03_user_errors_are_one_line_exit_2(args, fragment):
    r = _run(*args)
    assert r.returncode == 2, r.stderr
    assert fragment in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


def test04_existing_output_survives_a_failed_render(tmp_path):
    out = tmp_path / "keep.exr"
    out.write_bytes(b"precious")
    bad = tmp_path / "bad.toml"
    bad.write_text("[render]\nwidth = -1\n")
    assert main(["render", str(bad), "-o", str(out)]) == 2
    assert out.read_bytes() == b"precious"


def test05_raster_zbuffer_aov_and_channel_previews(tmp_path, capsys):
    from raytrace.colour import channel_previews, rgb_to_hsv

    exr = tmp_path / "z.exr"
    argv = ["render", str(SCENES / "projections-perspective.toml"), "-o", str(exr),
            "--width", "48", "--height", "36", "--engine", "raster", "--aov", "zbuffer",
            "--channels", "hsv", "-q"]  # fmt: skip
    assert main(argv) == 0
    px, names, _ = read_image(exr)
    zb, a = px[..., names.index("zbuffer")], px[..., names.index("A")]
    assert np.all(zb[a == 0] == 0) and np.all(zb[a > 0] > 0)  # 1 / h > 0 where drawn
    pv = read_image(tmp_path / "z.zbuffer.png")[0]
    assert np.all(pv[a == 0] == 0) and pv[a > 0].min() > 0
    # nearer is brighter: the preview is monotone in the depth buffer
    d, v = zb[a > 0], pv[..., 0][a > 0]
    k = np.argsort(d)
    assert np.all(np.diff(v[k]) >= -1.5 / 255)
    h = read_image(tmp_path / "z.hsv.H.png")[0]
    assert h.shape == (36, 48, 3)
    # the pictures of the channels: pure red's hue is red, a grey's hue is mid grey
    pics = dict(channel_previews("hsv", rgb_to_hsv(np.array([[[1.0, 0, 0], [0.3, 0.3, 0.3]]]))))
    assert np.allclose(pics["H"][0, 0], [1, 0, 0]) and np.allclose(pics["H"][0, 1], 0.5)
    assert np.allclose(pics["V"][0, 1], 0.3) and np.allclose(pics["S"][0, 0], 1.0)
    cmy = dict(channel_previews("cmy", np.array([[[0.25, 0.0, 1.0]]])))
    assert np.allclose(cmy["C"][0, 0], [0.75, 1, 1]) and np.allclose(cmy["Y"][0, 0], [1, 1, 0])
    capsys.readouterr()
    # refused: no z-buffer in the tracer or the painter's; a preview over another output
    for extra, msg in [
        (["--engine", "raytrace"], "--aov zbuffer: only the raster engine"),
        (["--visibility", "painter"], "--aov zbuffer: only the raster engine"),
        (["--png", str(tmp_path / "z.zbuffer.png")], "the same file as --png"),
    ]:
        before = exr.stat().st_mtime_ns
        rc = main(argv + extra)
        err = capsys.readouterr().err
        assert rc == 2 and msg in err and len(err.strip().splitlines()) == 1, err
        assert exr.stat().st_mtime_ns == before


def test06_an_unaligned_film_is_written(tmp_path):
    # arrays received over Dask's comms can start at an odd address; OpenImageIO's writer
    # refuses such a buffer, so the writer aligns what it hands over
    from raytrace.film import write_image

    want = np.random.default_rng(0).random((6, 5, 3), dtype=np.float32)
    buf = bytearray(want.nbytes + 1)
    odd = np.frombuffer(buf, np.float32, want.size, offset=1).reshape(want.shape)
    odd[...] = want
    assert not odd.flags["ALIGNED"]
    write_image(tmp_path / "odd.exr", odd, ["R", "G", "B"])
    assert np.array_equal(read_image(tmp_path / "odd.exr")[0], want)


@pytest.mark.parametrize("option", ["-o", "--png", "frames -o", "spd -o", "spd --png"])
def test_an_output_never_replaces_a_file_the_scene_reads(tmp_path, capsys, option):
    """The texture image a material reads, given as an output (-o or --png, or a frame
    of --frames, also under --protocol spd, which reads the scene itself and once wrote
    its PNG over the texture): refused in one line, the texture untouched; a render next
    to it works."""
    import OpenImageIO as oiio

    tex = tmp_path / "tex.png"
    out = oiio.ImageOutput.create(str(tex))
    assert out.open(str(tex), oiio.ImageSpec(4, 4, 3, oiio.UINT8))
    assert out.write_image(np.full((4, 4, 3), 200, np.uint8))
    out.close()
    before = tex.read_bytes()
    scene = tmp_path / "s.toml"
    scene.write_text(
        "[render]\nwidth = 8\nheight = 6\nspp = 1\n"
        "[camera]\nposition = [0, 0, 4]\nlook_at = [0, 0, 0]\n"
        '[materials.t]\ntexture = { file = "tex.png" }\n'
        '[[lights]]\ntype = "point"\nposition = [0, 2, 4]\nintensity = 5\n'
        '[[objects]]\ntype = "sphere"\nmaterial = "t"\n'
    )
    if option == "-o":
        argv = ["render", str(scene), "-o", str(tex)]
    elif option == "--png":
        argv = ["render", str(scene), "-o", str(tmp_path / "a.exr"), "--png", str(tex)]
    elif option.startswith("spd"):
        given = ["-o", str(tex)] if option == "spd -o" else ["--png", str(tex)]
        argv = ["render", str(scene), "--protocol", "spd", "-q", *given]
        if option == "spd --png":
            argv += ["-o", str(tmp_path / "a.exr")]
    else:
        argv = ["render", str(scene), "--frames", "0:1", "-o", str(tmp_path / "te#.png")]
        tex.rename(tmp_path / "te0.png")
        tex = tmp_path / "te0.png"
        scene.write_text(scene.read_text().replace("tex.png", "te0.png"))
    capsys.readouterr()
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "the same file as the scene's input" in err and str(tex) in err, err
    assert tex.read_bytes() == before
    assert main(["render", str(scene), "-o", str(tmp_path / "ok.png"), "-q"]) == 0
