"""The profile: exact ray counts on a hand-counted tree, counters change nothing, the JSON
schema, the ``raytrace profile`` command."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT, SCENES

from raytrace.cli import main
from raytrace.profiling import SCHEMA, SCHEMA_VERSION, profile_scene, validate, write_outputs
from raytrace.renderer import render
from raytrace.scene import scene_from_dict

# One glass sphere (radius 1 at the origin), one tilted mirror at x = 1.65, one light.
# Orthographic camera looking down -z, jitter off, spp 1: every camera ray is known.
_GLASS = {"mirror": 1.0, "transmission": 1.0, "ior": 1.5, "fresnel": True}  # no k_d, k_s
_MIRROR = {"diffuse": 0.2, "mirror": 0.9}  # k_d: shadow rays
_OBJECTS = [
    {"type": "sphere", "center": [0, 0, 0], "radius": 1.0, "material": "glass"},
    # a 0.6 x 4 strip rotated 45 deg about y: normal (1, 0, 1)/sqrt 2, x in [1.44, 1.86]
    {
        "type": "rectangle",
        "material": "mirror",
        "transform": [
            {"scale": [0.3, 2.0, 1.0]},
            {"rotate_y": 45},
            {"translate": [1.65, 0.0, 0.0]},
        ],
    },
]


def _scene(x=0.0, y=0.0, size=1, view_height=1e-3, max_depth=6):
    """Pixel (or size x size pixels) looking down -z at (x, y)."""
    return scene_from_dict(
        {
            "render": {
                "width": size,
                "height": size,
                "spp": 1,
                "jitter": False,
                "max_depth": max_depth,
                "background": [0.2, 0.3, 0.4],
            },
            "camera": {
                "type": "orthographic",
                "position": [x, y, 10],
                "look_at": [x, y, 0],
                "view_height": view_height,
            },
            "materials": {"glass": _GLASS, "mirror": _MIRROR},
            "lights": [{"type": "directional", "direction": [0, 0, -1], "irradiance": 1.0}],
            "objects": _OBJECTS,
        },
        "tree.toml",
    )


def _glass_tree(max_depth, cutoff=1e-4, ior=1.5):
    """The ray tree of a ray through the centre of the sphere, by hand.

    At normal incidence both interfaces reflect F = ((n - 1) / (n + 1))^2 = 0.04 and
    transmit (1 - F), times (n_i / n_t)^2 for radiance (1 / 2.25 entering, 2.25 leaving).
    Every ray leaving the sphere (the first reflection, and each transmitted ray going
    out) escapes to the background.  Returns {depth: [camera, reflection, refraction,
    pruned]}.
    """
    f = ((ior - 1) / (ior + 1)) ** 2
    tree = {}
    # (depth, kind, weight, inside)
    todo = [(0, "camera", 1.0, False)]
    while todo:
        d, kind, w, inside = todo.pop()
        row = tree.setdefault(d, {"camera": 0, "reflection": 0, "refraction": 0, "pruned": 0})
        row[kind] += 1
        # rays going outward from the sphere hit nothing; the camera ray and rays inside hit it
        hits = kind == "camera" or inside
        if not hits or d >= max_depth:
            continue
        scale = 1 / ior**2 if not inside else ior**2
        children = (("reflection", w * f, inside), ("refraction", w * (1 - f) * scale, not inside))
        for ck, cw, c_inside in children:
            if cw < cutoff:
                tree.setdefault(d + 1, {"camera": 0, "reflection": 0, "refraction": 0, "pruned": 0})
                tree[d + 1]["pruned"] += 1
            else:
                todo.append((d + 1, ck, cw, c_inside))
    return tree


def test01_hand_counted_tree_by_hand():
    # The hand model itself, written out: weights 1 -> (0.04 out, 0.4267 in) -> inside:
    # (0.01707 in, 0.9216 out) -> (6.8e-4 in, 0.0369 out) -> (2.7e-5 pruned, 1.47e-3 out).
    t = _glass_tree(6)
    assert t == {
        0: {"camera": 1, "reflection": 0, "refraction": 0, "pruned": 0},
        1: {"camera": 0, "reflection": 1, "refraction": 1, "pruned": 0},
        2: {"camera": 0, "reflection": 1, "refraction": 1, "pruned": 0},
        3: {"camera": 0, "reflection": 1, "refraction": 1, "pruned": 0},
        4: {"camera": 0, "reflection": 0, "refraction": 1, "pruned": 1},
    }


@pytest.mark.parametrize("max_depth", [2, 6])
def test02_glass_centre_ray_counts_are_exact(max_depth):
    res = render(_scene(0.0, 0.0, max_depth=max_depth), profile=True)
    want = _glass_tree(max_depth)
    dc = res.depth_counts  # columns camera, shadow, reflection, refraction, pruned
    for d in range(dc.shape[0]):
        w = want.get(d, {"camera": 0, "reflection": 0, "refraction": 0, "pruned": 0})
        assert list(dc[d]) == [w["camera"], 0, w["reflection"], w["refraction"], w["pruned"]], d
    n = sum(w["camera"] + w["reflection"] + w["refraction"] for w in want.values())
    assert res.rays == n == (8 if max_depth == 6 else 5)
    assert res.counts["pruned"] == (1 if max_depth == 6 else 0)
    assert res.aovs["rays"][0, 0] == n
    assert res.aovs["depth"][0, 0] == max(want)


def test03_mirror_ray_counts_are_exact():
    # camera ray (depth 0) hits the mirror facing the light: one shadow ray (depth 0), one
    # mirror ray (depth 1) that leaves along +x into the background.
    res = render(_scene(1.65, 1.5), profile=True)
    dc = res.depth_counts
    assert list(dc[0]) == [1, 1, 0, 0, 0]
    assert list(dc[1]) == [0, 0, 1, 0, 0]
    assert dc[2:].sum() == 0
    assert res.rays == 3 and res.aovs["depth"][0, 0] == 1
    # and a miss is one camera ray
    miss = render(_scene(-1.8, 1.8), profile=True)
    assert miss.rays == 1 and list(miss.depth_counts[0]) == [1, 0, 0, 0, 0]


def test04_image_wide_counts_add_up():
    # 9 x 9 pixels over [-2, 2]^2: the centre pixel is the glass tree above, per-depth
    # counts sum to the per-kind totals and to the per-pixel ``rays`` AOV.
    res = render(_scene(0.0, 0.0, size=9, view_height=4.0), profile=True)
    assert res.aovs["rays"][4, 4] == 8
    assert res.aovs["rays"][0, 8] == 3  # top right: the mirror, x = 1.78, y = 1.78
    assert res.aovs["rays"][0, 0] == 1  # top left: background
    dc = res.depth_counts
    c = res.counts
    assert list(dc.sum(axis=0)) == [
        c["camera"],
        c["shadow"],
        c["reflection"],
        c["refraction"],
        c["pruned"],
    ]
    assert dc[:, :4].sum() == res.rays == int(res.aovs["rays"].sum())
    assert c["camera"] == 81


def test05_counters_do_not_change_the_image():
    kw = dict(width=48, height=40, spp=2)
    a = render(SCENES / "whitted.toml", **kw)
    b = render(SCENES / "whitted.toml", profile=True, **kw)
    assert a.depth_counts is None and b.depth_counts is not None
    assert np.array_equal(a.film.view(np.uint32), b.film.view(np.uint32))  # bit for bit
    assert a.counts == b.counts


def test06_profile_document_validates_and_reads_back(tmp_path):
    prof = profile_scene(SCENES / "whitted.toml", width=48, height=40, spp=2, repeat=1)
    js = tmp_path / "p.json"
    doc = write_outputs(prof, json_path=js)
    assert validate(doc) == []
    back = json.loads(js.read_text())
    assert back == json.loads(json.dumps(doc))
    assert validate(back) == []
    assert back["schema_version"] == SCHEMA_VERSION
    r = back["rays"]
    assert r["total"] == sum(r["by_kind"].values()) == sum(x["total"] for x in r["by_depth"])
    assert r["pruned"] == sum(x["pruned"] for x in r["by_depth"])
    assert r["by_kind"]["camera"] == 48 * 40 * 2
    e = back["embree"]
    assert (
        e["measured"]
        and 0 < e["share_of_render"]
        and math.isclose(e["share_of_render"] + e["shading_share"], 1.0)
    )
    assert sum(k["rays"] for k in e["by_kind"].values()) == r["total"]
    assert set(back["stages"]) == {
        "import",
        "scene_load",
        "geometry",
        "accel",
        "compile",
        "render",
        "output",
    }
    assert back["kernel_cache"]["state"] in ("compiled", "loaded", "in_memory")
    assert sum(back["aovs"]["depth_histogram"]) == 48 * 40
    # the validator catches mistakes (negative control)
    bad = json.loads(js.read_text())
    bad["rays"]["total"] = -1
    del bad["stages"]["render"]
    bad["extra"] = 1
    errs = validate(bad)
    assert any("rays.total" in e for e in errs) and any("'render'" in e for e in errs)
    assert any("'extra'" in e for e in errs)
    assert SCHEMA["properties"]["schema_version"]["const"] == SCHEMA_VERSION


def test06a_an_adaptive_render_is_profiled_as_adaptive(tmp_path):
    """An outside user's finding: a scene that samples adaptively was profiled as
    "4 spp" (its unused spp) and the kernel-cache counters watched the stratified kernel
    (always "in_memory", 0 hits, 0 misses).  Now the document says adaptive, with the
    camera rays per pixel it took, and counts the adaptive kernel's cache."""
    from raytrace.scene.model import Adaptive

    scene = tmp_path / "ad.toml"
    scene.write_text((SCENES / "whitted.toml").read_text().replace(
        "seed = 1", "seed = 1\nadaptive = { threshold = 0.05, max_level = 2 }"))  # fmt: skip
    prof = profile_scene(scene, width=40, height=30, repeat=1, memory=False)
    s = prof.doc["scene"]
    assert validate(prof.doc) == []
    assert s["spp"] is None and s["adaptive"] == {"threshold": 0.05, "max_level": 2}
    cam = prof.doc["rays"]["by_kind"]["camera"]
    assert s["camera_rays_per_pixel"] == cam / (40 * 30) and cam > 41 * 31
    assert "adaptive (threshold 0.05, max level 2:" in prof.summary()
    # a fresh process loads (or compiles) the adaptive kernel: its counters see it
    js = tmp_path / "p.json"
    subprocess.run([sys.executable, "-m", "raytrace", "profile", str(scene), "--width", "16",
                    "--height", "12", "--no-embree", "--json", str(js)], check=True,
                   capture_output=True, cwd=ROOT)  # fmt: skip
    kc = json.loads(js.read_text())["kernel_cache"]
    assert kc["state"] in ("compiled", "loaded") and kc["hits"] + kc["misses"] > 0, kc
    # --adaptive off: the scene's spp
    off = profile_scene(scene, width=40, height=30, spp=2, adaptive=False, embree=False,
                        memory=False)  # fmt: skip
    assert off.doc["scene"]["spp"] == 2 and off.doc["scene"]["adaptive"] is None
    assert off.doc["rays"]["by_kind"]["camera"] == 40 * 30 * 2
    on = profile_scene(SCENES / "whitted.toml", width=40, height=30, embree=False,
                       memory=False, adaptive=Adaptive(threshold=0.1, max_level=1))  # fmt: skip
    assert on.doc["scene"]["adaptive"] == {"threshold": 0.1, "max_level": 1}


def test06b_schema_is_draft_2020_12_and_refuses_broken_documents(tmp_path):
    jsonschema = pytest.importorskip("jsonschema")
    jsonschema.Draft202012Validator.check_schema(SCHEMA)  # a well-formed draft 2020-12 schema
    prof = profile_scene(
        SCENES / "whitted.toml", width=8, height=8, spp=1, embree=False, memory=False
    )
    doc = json.loads(json.dumps(write_outputs(prof)))
    assert validate(doc) == []
    jsonschema.validate(doc, SCHEMA, cls=jsonschema.Draft202012Validator)  # the package agrees
    assert doc["embree"]["measured"] is False and doc["embree"]["share_of_render"] is None
    # each kind of mistake, alone, is an error
    breakages = {
        "$.schema_version": lambda d: d.update(schema_version=SCHEMA_VERSION + 1),
        "$.rays.by_kind": lambda d: d["rays"]["by_kind"].pop("shadow"),
        "$.rays.by_depth[0].camera": lambda d: d["rays"]["by_depth"][0].update(camera=1.5),
        "$.kernel_cache.state": lambda d: d["kernel_cache"].update(state="warm"),
        "$.stages.render": lambda d: d["stages"].update(render="fast"),
        "$.memory.peak_rss_after_stage.render": lambda d: d["memory"][
            "peak_rss_after_stage"
        ].update(render=-1),
        "$.embree.measured": lambda d: d["embree"].update(measured=1),
        "$.files.exr": lambda d: d["files"].update(exr=3),
        "$.scene": lambda d: d["scene"].update(colour="red"),
    }
    for where, breaks in breakages.items():
        bad = json.loads(json.dumps(doc))
        breaks(bad)
        errs = validate(bad)
        assert errs and all(e.startswith(where) for e in errs), (where, errs)
        with pytest.raises(jsonschema.ValidationError):
            jsonschema.validate(bad, SCHEMA, cls=jsonschema.Draft202012Validator)
    assert validate([]) and validate(None)


def test06c_importing_the_package_loads_no_kernels():
    # profile_scene times the import of numba, Embree and the renderer (stage "import")
    code = (
        "import sys, raytrace.profiling; "
        "print(sorted(m for m in ('numba', 'raytrace.accel.embree', 'raytrace.renderer', "
        "'raytrace.integrators.whitted', 'matplotlib') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test07_cli_writes_json_html_and_pngs(tmp_path, capsys):
    js, html = tmp_path / "p.json", tmp_path / "p.html"
    rc = main(
        [
            "profile",
            str(SCENES / "cornell.toml"),
            "--json",
            str(js),
            "--html",
            str(html),
            "--width",
            "40",
            "--height",
            "32",
            "--spp",
            "1",
            "--repeat",
            "1",
        ]
    )
    assert rc == 0
    doc = json.loads(js.read_text())
    assert validate(doc) == []
    for k in ("image_png", "rays_png", "depth_png"):
        p = tmp_path / f"p.{k.split('_')[0]}.png"
        assert doc["files"][k] == str(p) and p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    page = html.read_text()
    assert page.startswith("<!DOCTYPE html>") and page.count("data:image/png;base64,") >= 5
    assert "http://" not in page and "https://" not in page  # no network
    assert "M rays/s" in capsys.readouterr().out
    # a missing output folder is a one-line user error
    assert (
        main(
            [
                "profile",
                str(SCENES / "cornell.toml"),
                "--json",
                str(tmp_path / "no" / "p.json"),
                "--width",
                "8",
                "--height",
                "8",
                "--no-embree",
            ]
        )
        == 2
    )


@pytest.mark.parametrize(
    "opts, message",
    [
        (["--json", "{tmp}/no/p.json"], "--json {tmp}/no/p.json: folder {tmp}/no does not exist"),
        (["-o", "{tmp}/p.tif"], "-o {tmp}/p.tif: expected a .exr or .png file name"),
        (["--html", "{tmp}/p.txt"], "--html {tmp}/p.txt: expected a .html or .htm file name"),
    ],
)
def test08_cli_output_paths_are_checked_before_rendering(tmp_path, capsys, opts, message):
    argv = ["profile", str(SCENES / "cornell.toml"), *(o.format(tmp=tmp_path) for o in opts)]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert message.format(tmp=tmp_path) in err and "\n" not in err
    assert not list(tmp_path.iterdir())  # nothing rendered, nothing written


@pytest.mark.parametrize(
    "opt, value", [("--spp", "0"), ("--width", "x"), ("--repeat", "0"), ("--max-depth", "-1")]
)
def test09_cli_bad_option_is_an_argparse_error(tmp_path, capsys, opt, value):
    with pytest.raises(SystemExit) as e:
        main(["profile", str(SCENES / "cornell.toml"), opt, value])
    assert e.value.code == 2
    err = capsys.readouterr().err
    assert f"argument {opt}: " in err.strip().splitlines()[-1] and "Traceback" not in err
