"""The HTML report: generated from real references, checked for its content.

(What the page does in a browser is tests/test_report_browser.py.)"""

from __future__ import annotations

import json
import re
import shutil
import tomllib
from pathlib import Path

import numpy as np
import pytest
from conftest import write_raw_exr

from raytrace.validation.report import write_report
from raytrace.validation.report_page import (
    ASSETS,
    asset,
    decode_scene_data,
    encode_scene_data,
    nice_ceil,
    z_critical,
)

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def whitted_report(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("report")
    refs = tmp / "refs"
    refs.mkdir()
    for suffix in (".exr", ".var.exr", ".json"):
        shutil.copy(ROOT / "refs" / f"whitted{suffix}", refs / f"whitted{suffix}")
    out = tmp / "report"
    results = write_report(
        [ROOT / "scenes" / "whitted.toml"],
        out,
        refs_dir=refs,
        render_missing=False,
        convergence_spp=(1, 4),
        keep_images=True,  # (the page's data are checked against them)
    )
    return out, results


def _payload(html: str) -> dict:
    m = re.search(r"<script type='application/json' id='rt-data'>(.*?)</script>", html, re.S)
    assert m
    return json.loads(m.group(1))


def test_page_data_cannot_end_or_hide_its_script_element():
    """A scene named ``x<!--<script>.toml`` left every viewer of the page "Loading"
    (sweep 13): the data's JSON holds no ``<`` now, and reads back the same."""
    from raytrace.validation.report_page import script_json

    data = {"name": "x<!--<script></script>.toml", "psnr": float("inf"), "n": np.float32(2)}
    text = script_json(data)
    assert "<" not in text
    assert json.loads(text) == {"name": data["name"], "psnr": None, "n": 2.0}


def test_results_let_their_images_go_and_the_page_is_the_same(whitted_report, tmp_path):
    """Sweep 13: a report held every scene's images and maps until its page was written
    (726 MB for 200 scenes at 160x120).  By default the results drop them once the
    scene's viewer data are made; the page's data are those of a run that keeps them."""
    out, kept = whitted_report
    refs = tmp_path / "refs"
    refs.mkdir()
    for suffix in (".exr", ".var.exr", ".json"):
        shutil.copy(ROOT / "refs" / f"whitted{suffix}", refs / f"whitted{suffix}")
    lean = write_report([ROOT / "scenes" / "whitted.toml"], tmp_path / "rep", refs_dir=refs,
                        render_missing=False, convergence_spp=(1, 4))  # fmt: skip
    v = lean[0]
    assert v.ours is None and v.ref is None and v.ref_var is None and "maps" not in v.metrics
    assert kept[0].ours is not None and "maps" in kept[0].metrics
    a = _payload((out / "index.html").read_text())["scenes"][0]
    b = _payload((tmp_path / "rep" / "index.html").read_text())["scenes"][0]
    assert a["data"] == b["data"] and a["scales"] == b["scales"] and v.passed == kept[0].passed


def test_report_html(whitted_report):
    out, results = whitted_report
    assert len(results) == 1 and results[0].passed
    html = (out / "index.html").read_text()
    assert "whitted.toml" in html
    assert "1 of 1 scenes pass" in html
    assert "class='pass'" in html and "PASS" in html
    assert "HDR-FLIP" in html and "Z-test" in html and "Mitsuba" in html
    # self-contained: no URL, no external script or style sheet
    assert "http://" not in html and "https://" not in html
    assert "<script src" not in html and "<link" not in html
    for name in ASSETS:  # inlined whole
        assert asset(name).strip()[:200] in html
    # the PNG files are the no-script fallback, with alt text
    srcs = re.findall(r"<img src='([^']+)' alt='([^']+)'", html)
    assert len(srcs) == 3
    for s, alt in srcs:
        assert (out / s).is_file(), s
        assert alt.strip()
    # the viewer's controls are buttons, with the keys they answer to
    for view, key in (("ours", "1"), ("ref", "2"), ("err", "3")):
        pat = f"<button type='button' class='tb' data-view='{view}' aria-pressed='(true|false)' "
        assert re.search(pat + f"aria-keyshortcuts='{key}'>", html), view
    assert "data-ctl='flip' aria-keyshortcuts='f'" in html
    assert (out / "metrics.json").is_file()


def test_report_payload_is_the_linear_data(whitted_report):
    """The page carries ours, Mitsuba's mean and variance and the FLIP map as half floats
    (exactly numpy's float16 rounding), and the Z-test verdict of compare.z_test."""
    out, (v,) = whitted_report
    data = _payload((out / "index.html").read_text())
    (s,) = data["scenes"]
    h, w = v.ref.shape[:2]
    assert (s["w"], s["h"], s["test_spp"], s["ref_spp"]) == (w, h, 64, 1024)
    d = decode_scene_data(s["data"], w, h)
    for key, arr in (("ours", v.ours), ("ref", v.ref), ("var", v.ref_var)):
        np.testing.assert_array_equal(d[key], arr.astype(np.float16).astype(np.float32), key)
    np.testing.assert_array_equal(
        d["flip"], v.metrics["maps"]["flip"].astype(np.float16).astype(np.float32)
    )
    np.testing.assert_array_equal(d["ztest_ok"], v.metrics["maps"]["ztest_ok"])
    # the Z-test limit the page uses: a pixel channel passes when |z| < z_crit
    assert s["z_crit"] == pytest.approx(z_critical(w * h))
    assert 4.5 < s["z_crit"] < 6
    # scales: nice numbers above the 99.5th percentile; colour maps of 256 entries
    for k in ("flip", "rel"):
        sc = s["scales"][k]
        assert sc["p"] <= sc["auto"] <= 2.5 * sc["p"] + 1e-12 and sc["full"] == 1.0
    assert len(bytes.fromhex(data["luts"]["magma"])) == 768
    assert data["luma"] == [0.299, 0.587, 0.114]


def test_report_size_bound(whitted_report):
    """The README's measurement: 2.26 MB for the 15 scenes of scenes/ (318,400 pixels, 7.1
    bytes a pixel on average, 12.5 for the noisiest).  The raw data is 21 bytes a pixel
    (28 in base64); a page stays under 30 kB (script, style, colour maps) + 16 bytes a
    pixel (whitted: 225 kB)."""
    out, (v,) = whitted_report
    h, w = v.ref.shape[:2]
    size = (out / "index.html").stat().st_size
    assert size < 30_000 + 16 * w * h, size


def test_encoding_round_trip_and_clamping():
    rng = np.random.default_rng(1)
    h, w = 5, 7
    ours = rng.random((h, w, 3), np.float32) * 10
    ours[0, 0] = [np.nan, np.inf, 1e6]  # NaN -> 0, beyond half range -> 65504
    ref = rng.random((h, w, 3), np.float32)
    var = rng.random((h, w, 3), np.float32) * 1e-5
    fm = rng.random((h, w), np.float32)
    ok = rng.random((h, w)) > 0.5
    d = decode_scene_data(encode_scene_data(ours, ref, var, fm, ok), w, h)
    assert list(d["ours"][0, 0]) == [0.0, 65504.0, 65504.0]
    np.testing.assert_array_equal(d["ref"], ref.astype(np.float16).astype(np.float32))
    np.testing.assert_array_equal(d["var"], var.astype(np.float16).astype(np.float32))
    np.testing.assert_array_equal(d["ztest_ok"], ok)


def test_nice_ceil():
    assert [nice_ceil(x) for x in (0.0633, 0.1, 0.011, 3e-4, 7.0)] == [0.1, 0.1, 0.02, 5e-4, 10]
    assert nice_ceil(0.0) == 1.0


def test_convergence_plot_and_metrics(whitted_report):
    out, (v,) = whitted_report
    c = v.convergence
    assert [p[0] for p in c["ours"]] == [1, 4, 64]
    assert c["ours"][-1][1] == v.metrics["rel_mse"]
    errs = [p[1] for p in c["ours"]]
    assert errs == sorted(errs, reverse=True)  # more samples, less error
    # Mitsuba at s spp against this reference: var * ref_spp / s + var (relative)
    den = v.ref.astype(np.float64) ** 2 + 1e-2
    assert c["mitsuba_per_sample"] == pytest.approx(np.mean(v.ref_var * 1024.0 / den), rel=1e-6)
    assert c["reference_floor"] == pytest.approx(np.mean(v.ref_var / den), rel=1e-6)
    html = (out / "index.html").read_text()
    svg = re.search(r"<svg role='img'.*?</svg>", html, re.S).group(0)
    assert "<title id=" in svg and "<desc id=" in svg
    assert svg.count("<circle") == 3  # our three renders
    assert "pass threshold" in svg and "Mitsuba (expected" in svg
    m = json.loads((out / "metrics.json").read_text())["whitted.toml"]
    assert m["convergence"]["ours"][0][0] == 1 and "maps" not in m


def test_benchmark_plot(tmp_path, whitted_report):
    """A vs_mitsuba.py quality document adds a FLIP-against-spp plot to its scenes."""
    from raytrace.validation.report_page import page

    out, results = whitted_report
    bench = {
        "variant": "scalar_rgb",
        "scenes/whitted.toml": {
            "size": [256, 256],
            "ours": [[0.9, 0.03, 1], [1.0, 0.02, 4], [1.2, 0.01, 16]],
            "mitsuba": [[1.0, 0.05, 4], [2.0, 0.03, 16], [4.0, 0.02, 64]],
            "equal_quality": [],
        },
    }
    path = tmp_path / "bench.json"
    path.write_text(json.dumps(bench))
    html = page(results, {}, path)
    assert "Benchmark: mean HDR-FLIP at 256x256" in html
    assert html.count("<svg role='img'") == 2


def test_assets_are_package_data():
    """The wheel carries the viewer's files (tests/test_packaging.py builds the wheel)."""
    import fnmatch

    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text())
    pats = cfg["tool"]["setuptools"]["package-data"]["raytrace"]
    for name in ASSETS:
        rel = f"validation/{name}"
        assert any(fnmatch.fnmatch(rel, p) for p in pats), (rel, pats)
        assert (ROOT / "raytrace" / rel).is_file()
    assert "</script" not in asset("viewer.js").lower()


def test_report_marks_missing_reference_as_failure(tmp_path):
    out = tmp_path / "report"
    results = write_report(
        [ROOT / "scenes" / "whitted.toml"], out, refs_dir=tmp_path, render_missing=False
    )
    assert not results[0].passed and "no reference" in results[0].error
    html = (out / "index.html").read_text()
    assert "0 of 1 scenes pass" in html and "class='fail'" in html
    assert _payload(html)["scenes"] == []


def test_cli_benchmark_option(tmp_path, capsys):
    """raytrace report --benchmark FILE adds the benchmark plot; an unreadable or non-object
    file is one line, exit 2, before anything is rendered."""
    from raytrace.cli import main

    refs = tmp_path / "refs"
    refs.mkdir()
    for suffix in (".exr", ".var.exr", ".json"):
        shutil.copy(ROOT / "refs" / f"whitted{suffix}", refs / f"whitted{suffix}")
    scene = str(ROOT / "scenes" / "whitted.toml")
    bads = []
    for i, text in enumerate(["[1, 2]", '{"x": 1}', '{"scenes": {"whitted": "nope"}}',
                              '{"scenes/whitted.toml": {"ours": [[1]]}}',
                              '{"scenes/whitted.toml": {"ours": [[1, 0.1, "4"]]}}']):  # fmt: skip
        bads.append(tmp_path / f"bad{i}.json")
        bads[-1].write_text(text)
    for arg in [*map(str, bads), str(tmp_path / "missing.json")]:
        rc = main(["report", scene, "-o", str(tmp_path / "r"), "--refs", str(refs),
                   "--benchmark", arg])  # fmt: skip
        err = capsys.readouterr().err
        assert rc == 2 and "--benchmark" in err and "Traceback" not in err, (arg, err)
        assert len(err.strip().splitlines()) == 1, err
        assert not (tmp_path / "r" / "index.html").exists()
    bench = tmp_path / "bench.json"
    bench.write_text(json.dumps({"variant": "scalar_rgb", "scenes/whitted.toml": {
        "size": [256, 256], "ours": [[0.9, 0.03, 1], [1.0, 0.02, 4]],
        "mitsuba": [[1.0, 0.05, 4], [2.0, 0.03, 16]], "equal_quality": []}}))  # fmt: skip
    rc = main(["report", scene, "-o", str(tmp_path / "r"), "--refs", str(refs), "--benchmark",
               str(bench)])  # fmt: skip
    assert rc == 0
    assert "Benchmark: mean HDR-FLIP at 256x256" in (tmp_path / "r" / "index.html").read_text()


def _strict_json(path):
    """JSON as a browser's JSON.parse reads it: NaN and Infinity are no JSON."""

    def refuse(token):
        raise ValueError(f"{token} in {path}")

    return json.loads(Path(path).read_text(), parse_constant=refuse)


@pytest.mark.parametrize("damage", ["nan", "var-size", "png"])
def test_report_refuses_references_it_would_get_wrong(tmp_path, damage):
    """A reference with a NaN pixel, a variance image of another size, or a PNG named
    .exr is a failed row naming the file, as compare refuses them; no NaN reaches
    metrics.json (the page's JSON.parse stopped on one: no viewer worked)."""
    from raytrace.film import read_image, write_image, write_png

    refs = tmp_path / "refs"
    refs.mkdir()
    for suffix in (".exr", ".var.exr", ".json"):
        shutil.copy(ROOT / "refs" / f"whitted{suffix}", refs / f"whitted{suffix}")
    target = refs / "whitted.exr"
    px, names, _ = read_image(target)
    if damage == "nan":
        px[2, 3, 0] = np.nan
        write_raw_exr(target, px, names)  # our writer would filter the NaN
        want = "1 pixels of the reference are NaN or infinite"
    elif damage == "var-size":
        target = refs / "whitted.var.exr"
        write_image(target, np.zeros((8, 8, 3), np.float32), ["R", "G", "B"])
        want = "the reference's variance is 8x8"
    else:
        tmp_png = tmp_path / "x.png"
        write_png(tmp_png, np.full((px.shape[0], px.shape[1], 3), 0.5, np.float32))
        shutil.copy(tmp_png, target)
        want = "but it is a PNG image"
    out = tmp_path / "report"
    results = write_report(
        [ROOT / "scenes" / "whitted.toml"], out, refs_dir=refs, render_missing=False
    )
    assert not results[0].passed and want in results[0].error and str(target) in results[0].error
    _strict_json(out / "metrics.json")


def test_flip_of_black_images_is_a_number():
    """HDR-FLIP picks its exposures from the reference and aborted the process on a black
    one ("Start exposure must be smaller than stop exposure!"): two black images differ
    by 0, a lit test against black by much."""
    from raytrace.validation.compare import flip

    black = np.zeros((16, 16, 3), np.float32)
    lit = np.full((16, 16, 3), 0.2, np.float32)
    assert flip(black, black)[0] == 0.0
    assert flip(lit, black)[0] > 0.5 and flip(black, lit)[0] > 0.5
    tiny = np.full((16, 16, 3), 1e-30, np.float32)
    assert flip(tiny, tiny)[0] == 0.0


def test_flip_of_dim_images_is_the_flip_of_the_same_images_bright():
    """A scene of dim lights (largest value about 1e-9 and below) made HDR-FLIP abort the
    whole report process (sweep 13).  Dim pairs are scaled first: the error is the one of
    the same pair at a unit scale, a wrong image still far off.  In a child process, so
    that an abort fails this test instead of ending the run."""
    import subprocess
    import sys

    code = """
import json, numpy as np
from raytrace.validation.compare import flip
rng = np.random.default_rng(1)
r = (rng.random((24, 32, 3)) ** 3).astype(np.float32)
t = np.clip(r * (1 + 0.1 * rng.standard_normal(r.shape)), 0, None).astype(np.float32)
out = {"unit": flip(t, r)[0], "wrong": flip(0.3 * t, r)[0]}
for s in (1e-6, 1e-9, 1e-15, 1e-19):
    out[str(s)] = [flip(t * np.float32(s), r * np.float32(s))[0],
                   flip(0.3 * t * np.float32(s), r * np.float32(s))[0],
                   flip(t * np.float32(s), np.zeros_like(r))[0]]
# a black reference under a dim test, which is not black (sweep 15: it aborted)
out["under"] = flip(np.full_like(r, 1e-3), np.full_like(r, 1e-21))[0]
print(json.dumps(out))
"""
    got = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert got.returncode == 0, got.stderr[-500:]
    out = json.loads(got.stdout)
    assert out["wrong"] > 2 * out["unit"] > 0
    for s in ("1e-06", "1e-09", "1e-15", "1e-19"):
        same, wrong, against_black = out[s]
        assert abs(same - out["unit"]) < 1e-3 * out["unit"], (s, same, out["unit"])
        assert abs(wrong - out["wrong"]) < 1e-3 * out["wrong"], (s, wrong)
        assert against_black > 0.5, s
    assert out["under"] > 0.5


def test_cli_names_a_stale_reference_on_its_line(tmp_path, capsys):
    """An outside user's finding: after the scene was edited, the report's console line
    read like a renderer regression ("FAIL  wt2.toml  flip=0.2535"); only the page said
    the reference was stale.  The line now says so, and how to render it again; the
    reference itself is kept."""
    from raytrace.cli import main

    refs = tmp_path / "refs"
    refs.mkdir()
    for suffix in (".exr", ".var.exr", ".json"):
        shutil.copy(ROOT / "refs" / f"whitted{suffix}", refs / f"whitted{suffix}")
    scene = tmp_path / "whitted.toml"
    scene.write_text((ROOT / "scenes" / "whitted.toml").read_text() + "\n# edited\n")
    before = (refs / "whitted.exr").read_bytes()
    main(["report", str(scene), "-o", str(tmp_path / "r"), "--refs", str(refs)])
    out = capsys.readouterr().out
    line = next(x for x in out.splitlines() if "whitted.toml" in x)
    assert "the reference is stale" in line and "raytrace reference --force" in line
    assert (refs / "whitted.exr").read_bytes() == before
    shutil.copy(ROOT / "scenes" / "whitted.toml", scene)  # the control: current again
    main(["report", str(scene), "-o", str(tmp_path / "r2"), "--refs", str(refs)])
    assert "the reference is stale" not in capsys.readouterr().out


def test_cli_makes_a_missing_refs_folder(tmp_path, capsys):
    """``report --refs NEW`` failed every scene with "folder NEW does not exist" (after
    loading them all), where its ``-o`` folder is made.  The references' folder is made
    too, and the missing reference rendered.  Control: a --refs that is a file is one
    line before anything is rendered, as for -o."""
    from raytrace.cli import main

    scene = tmp_path / "tiny.toml"
    scene.write_text(
        "[render]\nwidth = 16\nheight = 12\nspp = 1\n[camera]\nposition = [0, 0, 4]\n"
        'look_at = [0, 0, 0]\n[materials.m]\n[[lights]]\ntype = "point"\n'
        'position = [1, 2, 3]\nintensity = 9\n[[objects]]\ntype = "sphere"\n'
        'center = [0, 0, 0]\nradius = 1\nmaterial = "m"\n'
    )
    refs = tmp_path / "new" / "refs"
    rc = main(["report", str(scene), "-o", str(tmp_path / "r"), "--refs", str(refs),
               "--spp", "16"])  # fmt: skip
    out = capsys.readouterr().out
    assert rc == 0 and "PASS  tiny.toml" in out, out
    assert (refs / "tiny.exr").is_file() and (refs / "tiny.json").is_file()
    (tmp_path / "plain").write_text("")
    rc = main(["report", str(scene), "-o", str(tmp_path / "r3"), "--refs",
               str(tmp_path / "plain"), "--spp", "16"])  # fmt: skip
    err = capsys.readouterr().err
    assert rc == 2 and "is not a folder" in err and len(err.strip().splitlines()) == 1, err
    assert not (tmp_path / "r3" / "index.html").exists()


@pytest.mark.parametrize("damage", ["junk", "xyz"])
def test_report_of_an_unusable_reference_is_the_users_mistake(tmp_path, capsys, damage):
    """Sweep 17: a reference EXR that does not read as radiance (junk bytes, X Y Z channels)
    was a failed comparison, exit 1, with nothing on stderr, as a regression would be;
    ``reference`` calls such files an error.  report exits 2 and names the file; a missing
    reference stays a failed row, not a mistake (the control)."""
    from raytrace.cli import main
    from raytrace.film import read_image, write_image

    refs = tmp_path / "refs"
    refs.mkdir()
    for suffix in (".exr", ".var.exr", ".json"):
        shutil.copy(ROOT / "refs" / f"whitted{suffix}", refs / f"whitted{suffix}")
    ref = refs / "whitted.exr"
    if damage == "junk":
        ref.write_bytes(b"not an image" * 100)
    else:
        px, names, meta = read_image(ref)  # the same numbers, as X Y Z: no radiance
        write_image(ref, px, [{"R": "X", "G": "Y", "B": "Z"}.get(n, n) for n in names], meta)
    scene = str(ROOT / "scenes" / "whitted.toml")
    argv = ["report", scene, "-o", str(tmp_path / "rep"), "--refs", str(refs), "--spp", "1"]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert str(ref) in err and "Traceback" not in err, err
    missing = write_report([scene], tmp_path / "rep2", refs_dir=tmp_path, render_missing=False)
    assert not missing[0].passed and not missing[0].mistake
