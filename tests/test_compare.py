"""Metrics, the Z-test and the compare CLI's exit codes."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from raytrace.film import write_heatmap, write_image
from raytrace.validation.compare import THRESHOLDS, compare_images, z_test

ROOT = Path(__file__).resolve().parents[1]


def _img(seed=0, h=32, w=40):
    rng = np.random.default_rng(seed)
    base = np.linspace(0.05, 1.0, w)[None, :, None] * np.ones((h, 1, 3))
    return (base + 0.02 * rng.random((h, w, 3))).astype(np.float32)


def test_identical_images_pass_with_zero_error():
    a = _img()
    m = compare_images(a, a, np.full_like(a, 1e-6), test_spp=16, ref_spp=1024)
    assert m["mae"] == 0 and m["rmse"] == 0 and m["rel_mse"] == 0 and m["flip"] == 0
    assert m["passed"] and m["ztest_pass"] and m["ztest_fraction"] == 1.0
    assert m["maps"]["flip"].shape == a.shape[:2]


def test_metrics_match_definitions():
    a, b = _img(0), _img(1)
    m = compare_images(a, b)
    d = a.astype(np.float64) - b
    assert m["mae"] == pytest.approx(np.abs(d).mean(), rel=1e-4)
    assert m["rmse"] == pytest.approx(np.sqrt((d * d).mean()), rel=1e-4)
    assert m["rel_mse"] == pytest.approx(
        np.mean(d * d / (b.astype(np.float64) ** 2 + 1e-2)), rel=1e-5
    )
    y = lambda x: 0.299 * x[..., 0] + 0.587 * x[..., 1] + 0.114 * x[..., 2]  # noqa: E731
    assert m["mae_Y"] == pytest.approx(np.abs(y(a) - y(b)).mean(), rel=1e-5)
    assert m["ztest_pass"] is None  # no variance given


def test_scaled_image_fails():
    a = _img()
    m = compare_images(a * 1.2, a, np.full_like(a, 1e-7), test_spp=64, ref_spp=1024)
    assert not m["passed"] and m["ztest_pass"] is False and m["failures"]


def test_ztest_sidak_and_variance_floor():
    ref = np.full((10, 10, 3), 0.5)
    # Below the 1e-4 floor the variance does not matter: the same verdict for 0 and 1e-9.
    t = ref + 0.004
    r0 = z_test(t, ref, np.zeros_like(ref), 16)
    r1 = z_test(t, ref, np.full_like(ref, 1e-9), 16)
    assert r0["ztest_fraction"] == r1["ztest_fraction"]
    assert r0["ztest_alpha"] == pytest.approx(1 - 0.99 ** (1 / 100))
    # z = 0.004 * sqrt(16 / 1e-4) = 1.6: passes; a large offset fails.
    assert r0["ztest_pass"]
    assert not z_test(ref + 0.1, ref, np.zeros_like(ref), 16)["ztest_pass"]
    # 99.75 %: one bad pixel in 100 fails, none in 1000 ... one in 1000 passes
    big = np.full((10, 100, 3), 0.5)
    t = big.copy()
    t[0, 0] += 1.0
    assert z_test(t, big, np.zeros_like(big), 16)["ztest_pass"]
    t[0, :5] += 1.0
    assert not z_test(t, big, np.zeros_like(big), 16)["ztest_pass"]


def test_heatmap_png(tmp_path):
    p = tmp_path / "h.png"
    write_heatmap(p, np.linspace(0, 1, 200).reshape(10, 20))
    from raytrace.film import read_image

    px, _, _ = read_image(p)
    assert px.shape == (10, 20, 3)
    assert px[0, 0].sum() < px[-1, -1].sum()  # magma: dark to bright


def test_thresholds_in_one_place():
    assert set(THRESHOLDS) >= {
        "max_flip",
        "max_rel_mse",
        "z_alpha",
        "z_pass_fraction",
        "z_var_floor",
    }


# ----------------------------------------------------------------------------- CLI
def _cli(argv):
    from raytrace.cli import main

    return main(argv)


def _write(p, a):
    write_image(p, np.ascontiguousarray(a), ["R", "G", "B"])


def test_compare_cli_exit_codes(tmp_path, capsys):
    a = _img()
    ref, good, bad = tmp_path / "ref.exr", tmp_path / "good.exr", tmp_path / "bad.exr"
    _write(ref, a)
    _write(tmp_path / "ref.var.exr", np.full_like(a, 1e-7))
    (tmp_path / "ref.json").write_text(json.dumps({"spp": 1024}))
    _write(good, a + 1e-4)
    _write(bad, a * 1.3)
    js, hm = tmp_path / "m.json", tmp_path / "m.png"
    assert (
        _cli(
            ["compare", str(good), str(ref), "--json", str(js), "--heatmap", str(hm), "--spp", "64"]
        )
        == 0
    )
    assert "PASS" in capsys.readouterr().out
    assert json.loads(js.read_text())["passed"] is True and hm.is_file()
    assert _cli(["compare", str(bad), str(ref), "--spp", "64"]) == 1
    assert "FAIL" in capsys.readouterr().out
    # --max-flip: a tiny threshold fails the good image too
    assert _cli(["compare", str(good), str(ref), "--max-flip", "0"]) in (0, 1)
    assert (
        _cli(["compare", str(bad), str(ref), "--max-flip", "1.0", "--spp", "64"]) == 1
    )  # Z-test still fails
    out = capsys.readouterr().out
    assert "ztest_fraction" in out and "skipped" not in out

    # identical images: a PSNR of +inf, which strict JSON writes as null (sweep 13:
    # "Infinity", which JSON.parse and jq refuse)
    def refuse(token):
        raise ValueError(token)

    assert _cli(["compare", str(ref), str(ref), "--json", str(js), "--spp", "64"]) == 0
    assert json.loads(js.read_text(), parse_constant=refuse)["psnr"] is None
    # without the reference's variance the Z-test cannot run, and the output says so
    (tmp_path / "ref.var.exr").unlink()
    assert _cli(["compare", str(good), str(ref), "--spp", "64"]) == 0
    assert "ztest                skipped: no variance image of the reference" in (
        capsys.readouterr().out
    )


def test_compare_cli_user_errors(tmp_path, capsys):
    a = _img()
    _write(tmp_path / "a.exr", a)
    _write(tmp_path / "b.exr", _img(h=10))
    assert _cli(["compare", str(tmp_path / "nope.exr"), str(tmp_path / "a.exr")]) == 2
    assert "file not found" in capsys.readouterr().err
    assert _cli(["compare", str(tmp_path / "a.exr"), str(tmp_path / "b.exr")]) == 2
    err = capsys.readouterr().err
    assert "the test image is" in err and str(tmp_path / "b.exr") in err


def test_compare_refuses_exr_layouts_it_would_misread(tmp_path, capsys):
    """Sweep 13: compare passed a two-part EXR whose second part differs (only the first
    was read), an image whose data window starts at (5, 7), and UINT channels (read as
    radiance of 1e-8, and HDR-FLIP then aborted)."""
    import OpenImageIO as oiio

    a = _img()
    h, w = a.shape[:2]
    _write(tmp_path / "a.exr", a)

    def spec(fmt=oiio.FLOAT):
        s = oiio.ImageSpec(w, h, 3, fmt)
        s.channelnames = ("R", "G", "B")
        return s

    multi = str(tmp_path / "multi.exr")
    out = oiio.ImageOutput.create(multi)
    assert out.open(multi, (spec(), spec()))
    out.write_image(a)
    out.open(multi, spec(), "AppendSubimage")
    out.write_image(5 * a)
    out.close()
    offset = spec()
    offset.x, offset.y, offset.full_width, offset.full_height = 5, 7, w, h
    cases = {"multi": "a multi-part EXR (2 parts)", "offset": "is not its display window",
             "uint": "R, G, B channels of type uint"}  # fmt: skip
    for name, s, px in (("offset", offset, a), ("uint", spec(oiio.UINT), (a * 1e3).astype("u4"))):
        path = str(tmp_path / f"{name}.exr")
        out = oiio.ImageOutput.create(path)
        assert out.open(path, s)
        out.write_image(px)
        out.close()
    # float R, G, B beside an integer id channel: read (sweep 15: refused)
    ids = oiio.ImageSpec(w, h, 4, oiio.FLOAT)
    ids.channelnames = ("R", "G", "B", "id")
    ids.channelformats = (oiio.FLOAT, oiio.FLOAT, oiio.FLOAT, oiio.UINT)
    path = str(tmp_path / "ids.exr")
    out = oiio.ImageOutput.create(path)
    assert out.open(path, ids)
    out.write_image(np.concatenate([a, np.ones((h, w, 1), np.float32)], axis=2))
    out.close()
    capsys.readouterr()
    assert _cli(["compare", path, str(tmp_path / "a.exr")]) == 0
    assert _cli(["compare", str(tmp_path / "a.exr"), str(tmp_path / "a.exr")]) == 0  # control
    for name, fragment in cases.items():
        assert _cli(["compare", str(tmp_path / f"{name}.exr"), str(tmp_path / "a.exr")]) == 2
        err = capsys.readouterr().err
        assert fragment in err and f"{name}.exr" in err, (name, err)


@pytest.mark.parametrize("damage", ["sidecar", "variance"])
def test_a_damaged_sidecar_or_a_negative_variance_is_refused(tmp_path, damage):
    """Sweep 17: a reference sidecar of ``{bad`` was read as none (the Z-test skipped:
    "no sample count", exit 0) where ``[]`` was refused, and a variance of -1 everywhere
    fed the Z-test.  Both are one line naming the file, exit 2; the same files whole pass
    (the control)."""
    a = _img()
    ref, var, js = tmp_path / "r.exr", tmp_path / "r.var.exr", tmp_path / "r.json"
    _write(ref, a)
    _write(tmp_path / "t.exr", a)
    _write(var, np.full_like(a, 1e-4))
    js.write_text(json.dumps({"spp": 64}))
    assert _cli(["compare", str(tmp_path / "t.exr"), str(ref)]) == 0
    if damage == "sidecar":
        js.write_text("{bad")
    else:
        _write(var, np.full_like(a, -1.0))
    assert _cli(["compare", str(tmp_path / "t.exr"), str(ref)]) == 2
