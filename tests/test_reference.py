"""Every scene passes against its committed Mitsuba reference (shading.toml's Gouraud sphere
included); negative controls fail; tiny scenes go through Mitsuba live (scalar_rgb) so
converter and integrator run, Gouraud path included."""

from __future__ import annotations

import copy
import re
import subprocess
import sys
import textwrap
import tomllib
from pathlib import Path

import numpy as np
import pytest
from conftest import scaled_scene

from raytrace.errors import UserError
from raytrace.scene import load_scene
from raytrace.scene.load import scene_from_dict
from raytrace.validation.compare import compare_images
from raytrace.validation.reference import default_ref_path, reference_status, write_reference
from raytrace.validation.reference.convert import unsupported
from raytrace.validation.report import validate_scene

ROOT = Path(__file__).resolve().parents[1]
SCENES = sorted([*(ROOT / "scenes").glob("*.toml"), *(ROOT / "scenes").glob("*.nff")])
REFS = ROOT / "refs"


def _ref(path: Path) -> Path:
    return default_ref_path(path, REFS)


@pytest.mark.parametrize("scene_path", SCENES, ids=[p.stem for p in SCENES])
def test_scene_matches_reference(scene_path):
    ref = _ref(scene_path)
    scene = load_scene(scene_path)
    assert unsupported(scene) is None, f"{scene_path.name}: {unsupported(scene)}"
    status = reference_status(scene, ref)
    assert status != "missing", (
        f"{scene_path.name}: no reference (run: raytrace reference {scene_path})"
    )
    assert status == "ok", (
        f"{scene_path.name}: reference is stale (scene or mesh changed): re-render it"
    )
    v = validate_scene(scene_path, ref)
    m = v.metrics
    assert m["passed"], f"{scene_path.name}: {'; '.join(m['failures'])} (flip={m['flip']:.4f})"
    assert m["ztest_pass"] is True


# ----------------------------------------------------------------------------- controls
WHITTED = ROOT / "scenes" / "whitted.toml"


def _modified(fn):
    data = tomllib.loads(WHITTED.read_text())
    d = copy.deepcopy(data)
    fn(d)
    return scene_from_dict(d, WHITTED)


def _ior(d):
    d["materials"]["glass"]["ior"] = d["materials"]["glass"].get("ior", 1.5) + 0.05


def _light(d):
    d["lights"][0]["position"] = [1.05 * x for x in d["lights"][0]["position"]]


def _phong(d):
    for m in d["materials"].values():
        if "specular" in m:
            m["shininess"] = m.get("shininess", 32.0) / 2


@pytest.mark.parametrize(
    "change", [_ior, _light, _phong], ids=["ior+0.05", "light*1.05", "phong_n/2"]
)
def test_negative_controls_fail(change):
    ref = _ref(WHITTED)
    assert ref.is_file(), "whitted reference missing"
    v = validate_scene(_modified(change), ref)
    assert not v.metrics["passed"], f"control passed: {v.metrics['flip']:.4f}"


CORNELL = ROOT / "scenes" / "cornell.toml"


@pytest.mark.parametrize("change", [_light, _phong], ids=["light*1.05", "phong_n/2"])
def test_negative_controls_fail_cornell(change):
    data = tomllib.loads(CORNELL.read_text())
    change(data)
    v = validate_scene(scene_from_dict(data, CORNELL), _ref(CORNELL))
    assert not v.metrics["passed"], f"control passed: {v.metrics['flip']:.4f}"


def test_dataclass_replace_control():
    """The same control through dataclasses.replace on the loaded model."""
    import dataclasses

    sc = load_scene(WHITTED)
    mats = dict(sc.materials)
    mats["glass"] = dataclasses.replace(mats["glass"], ior=mats["glass"].ior + 0.05)
    v = validate_scene(dataclasses.replace(sc, materials=mats), _ref(WHITTED))
    assert not v.metrics["passed"]


SHADING = ROOT / "scenes" / "shading.toml"


def test_negative_control_gouraud_as_phong_fails():
    """The shading.toml reference really is Gouraud: Phong shading in its place fails."""
    data = tomllib.loads(SHADING.read_text())
    for o in data["objects"]:
        if o.get("shading") == "gouraud":
            o["shading"] = "phong"
    v = validate_scene(scene_from_dict(data, SHADING), _ref(SHADING))
    assert not v.metrics["passed"], f"control passed: {v.metrics['flip']:.4f}"


# ----------------------------------------------------------------------------- live Mitsuba
TINY = {
    "render": {
        "width": 24,
        "height": 18,
        "spp": 4,
        "max_depth": 3,
        "background": [0.2, 0.3, 0.5],
        "ambient": [0.05, 0.05, 0.05],
    },
    "camera": {
        "type": "perspective",
        "position": [0.0, 1.0, 4.0],
        "look_at": [0.0, 0.5, 0.0],
        "fov": 45,
    },
    "materials": {
        "floor": {
            "checker": {"colors": [[0.8, 0.1, 0.1], [0.9, 0.9, 0.2]], "scale": 4},
            "diffuse": 0.5,
        },
        "shiny": {"diffuse": [0.2, 0.4, 0.8], "specular": 0.5, "shininess": 20, "mirror": 0.3},
        "glass": {"transmission": 1.0, "ior": 1.5, "fresnel": True},
    },
    "lights": [
        {"type": "point", "position": [-2.0, 4.0, 3.0], "intensity": 30.0},
        {"type": "directional", "direction": [0.3, -1.0, -0.2], "irradiance": 0.5},
        {
            "type": "spot",
            "position": [2.0, 3.0, 2.0],
            "look_at": [0.0, 0.0, 0.0],
            "intensity": 20.0,
            "cutoff_angle": 25,
            "beam_width": 15,
        },
    ],
    "objects": [
        {
            "type": "rectangle",
            "material": "floor",
            "transform": [{"scale": 3.0}, {"rotate_x": -90}],
        },
        {"type": "sphere", "material": "shiny", "center": [-0.6, 0.5, 0.0], "radius": 0.5},
        {"type": "sphere", "material": "glass", "center": [0.6, 0.45, 0.6], "radius": 0.45},
        {
            "type": "box",
            "material": "shiny",
            "shading": "flat",
            "transform": [{"scale": 0.3}, {"rotate_y": 30}, {"translate": [0.9, 0.3, -0.8]}],
        },
    ],
}


def test_live_mitsuba_scalar_matches_ours():
    from raytrace.renderer import render
    from raytrace.validation.reference import render_reference

    sc = scene_from_dict(copy.deepcopy(TINY), ROOT / "tiny.toml")
    ref = render_reference(sc, spp=16, variant="scalar_rgb", batches=4)
    assert ref.variant == "scalar_rgb" and ref.mean.shape == (18, 24, 3)
    ours = render(sc, spp=64).image
    m = compare_images(ours, ref.mean)
    # 16 spp of pixel-position noise only (the scalar integrator walks the whole tree):
    assert m["rel_mse"] < 0.02, m["rel_mse"]
    assert abs(ours.mean() - ref.mean.mean()) < 0.02 * ours.mean()
    assert np.all(ref.variance >= 0)


GOURAUD_TINY = {
    "render": {
        "width": 24,
        "height": 16,
        "spp": 4,
        "max_depth": 2,
        "background": [0.1, 0.1, 0.1],
        "ambient": [0.05, 0.05, 0.05],
    },
    "camera": {
        "type": "perspective",
        "position": [0.0, 0.8, 5.0],
        "look_at": [0.0, 0.0, 0.0],
        "fov": 40,
    },
    "materials": {
        "tex": {
            "checker": {"colors": [[0.7, 0.2, 0.1], [0.2, 0.5, 0.8]], "scale": 3},
            "specular": 0.4,
            "shininess": 30,
            "mirror": 0.2,
        },
        "floor": {"diffuse": 0.5},
    },
    "lights": [
        {"type": "point", "position": [-2.0, 3.0, 3.0], "intensity": 20.0},
        {"type": "directional", "direction": [0.5, -1.0, -0.3], "irradiance": 0.4},
        {
            "type": "spot",
            "position": [2.0, 3.0, 2.0],
            "look_at": [0.0, 0.0, 0.0],
            "intensity": 15.0,
            "cutoff_angle": 30,
            "beam_width": 20,
        },
    ],
    "objects": [
        {
            "type": "mesh",
            "file": "meshes/icosphere.obj",
            "material": "tex",
            "shading": "gouraud",
            "transform": [{"rotate_y": 15}],
        },
        {
            "type": "rectangle",
            "material": "floor",
            "shading": "gouraud",
            "transform": [{"scale": 3.0}, {"rotate_x": -90}, {"translate": [0.0, -1.0, 0.0]}],
        },
    ],
}


def test_live_mitsuba_gouraud_matches_ours():
    """Gouraud through the scalar integrator: ``auto`` picks scalar_rgb, and the result is ours."""
    from raytrace.renderer import render
    from raytrace.validation.reference import render_reference

    sc = scene_from_dict(copy.deepcopy(GOURAUD_TINY), ROOT / "scenes" / "tiny.toml")
    ref = render_reference(sc, spp=32, variant="auto", batches=4)
    assert ref.variant == "scalar_rgb" and ref.mean.shape == (16, 24, 3)
    ours = render(sc, spp=256).image
    m = compare_images(ours, ref.mean)
    # measured: 1.3e-3 (pixel-position noise of 32 spp; it halves with each doubling)
    assert m["rel_mse"] < 3e-3, m["rel_mse"]
    assert abs(ours.mean() - ref.mean.mean()) < 0.02 * ours.mean()
    # and it is not the Phong-shaded image (measured: 5.2e-3)
    d = copy.deepcopy(GOURAUD_TINY)
    d["objects"][0]["shading"] = "phong"
    phong = render(scene_from_dict(d, ROOT / "scenes" / "tiny.toml"), spp=256).image
    assert compare_images(phong, ref.mean)["rel_mse"] > 2 * m["rel_mse"]


def test_gouraud_refuses_llvm_variant():
    from raytrace.validation.reference import render_reference

    sc = scene_from_dict(copy.deepcopy(GOURAUD_TINY), ROOT / "scenes" / "tiny.toml")
    with pytest.raises(UserError, match="Gouraud.*scalar_rgb"):
        render_reference(sc, spp=8, variant="llvm_ad_rgb")


def test_cull_backfaces_dielectric_is_unsupported():
    d = copy.deepcopy(TINY)
    d["objects"][2]["cull_backfaces"] = True
    sc = scene_from_dict(d, ROOT / "tiny.toml")
    assert "cull_backfaces on a dielectric" in unsupported(sc)
    from raytrace.validation.reference import render_reference

    with pytest.raises(UserError, match="tiny.toml.*dielectric.*no exact Mitsuba equivalent"):
        render_reference(sc, spp=2, variant="scalar_rgb", width=8, height=6, batches=1)


def test_cull_backfaces_open_mesh_is_refused():
    import mitsuba as mi

    from raytrace import geometry
    from raytrace.validation.reference.convert import to_mitsuba_dict

    d = copy.deepcopy(TINY)
    d["objects"][0]["cull_backfaces"] = True
    sc = scene_from_dict(d, ROOT / "tiny.toml")
    mi.set_variant("scalar_rgb")
    with pytest.raises(UserError, match=r"tiny.toml.*cull_backfaces.*open mesh"):
        to_mitsuba_dict(sc, geometry.build(sc), 24, 18)


def test_choose_variant_without_llvm(monkeypatch):
    from raytrace.validation.reference import variant as V

    monkeypatch.setenv("DRJIT_LIBLLVM_PATH", "/nonexistent/libLLVM.so")
    assert V.choose_variant("auto") == "scalar_rgb"
    assert V.choose_variant("scalar_rgb") == "scalar_rgb"
    with pytest.raises(UserError):
        V.choose_variant("llvm_ad_rgb")
    with pytest.raises(UserError):
        V.choose_variant("cuda_rgb")


def test_write_reference_refuses_overwrite_and_detects_stale(tmp_path):
    from raytrace.validation.reference import read_sidecar

    sp = tmp_path / "tiny.toml"
    import json

    def toml(d):  # tiny TOML writer for this dict shape
        lines = []

        def val(v):
            if isinstance(v, bool):
                return "true" if v else "false"
            if isinstance(v, (int, float)):
                return repr(v)
            if isinstance(v, str):
                return json.dumps(v)
            if isinstance(v, list):
                return "[" + ", ".join(val(x) for x in v) + "]"
            if isinstance(v, dict):
                return "{" + ", ".join(f"{k} = {val(x)}" for k, x in v.items()) + "}"

        for sec in ("render", "camera"):
            lines.append(f"[{sec}]")
            lines += [f"{k} = {val(v)}" for k, v in d[sec].items()]
        for name, m in d["materials"].items():
            lines.append(f"[materials.{name}]")
            lines += [f"{k} = {val(v)}" for k, v in m.items()]
        for arr in ("lights", "objects"):
            for item in d[arr]:
                lines.append(f"[[{arr}]]")
                lines += [f"{k} = {val(v)}" for k, v in item.items()]
        return "\n".join(lines) + "\n"

    d = copy.deepcopy(TINY)
    d["render"]["width"], d["render"]["height"] = 12, 9
    sp.write_text(toml(d))
    out = tmp_path / "tiny.exr"
    assert reference_status(sp, out) == "missing"
    write_reference(sp, out, spp=2, variant="scalar_rgb", batches=2, width=12, height=9)
    assert (tmp_path / "tiny.var.exr").is_file()
    meta = read_sidecar(out)
    assert meta["spp"] == 2 and meta["variant"] == "scalar_rgb" and meta["width"] == 12
    assert len(meta["scene_sha256"]) == 64
    assert reference_status(sp, out) == "ok"
    with pytest.raises(UserError, match="already exists.*--force"):
        write_reference(sp, out, spp=2, variant="scalar_rgb", batches=2)
    sp.write_text(sp.read_text() + "\n# changed\n")
    assert reference_status(sp, out) == "stale"
    # below 8 spp, one sample per batch (a default of 8 batches refused --spp 1 to 7 with a
    # message about "batches", which no user sets)
    small = tmp_path / "small.exr"
    res = write_reference(sp, small, spp=3, variant="scalar_rgb", width=12, height=9)
    assert res.batches == 3 and res.spp == 3 and read_sidecar(small)["batches"] == 3


def test_a_kept_reference_of_other_settings_is_said(tmp_path, capsys):
    """`raytrace reference` keeps a current reference (never replaced without --force),
    and says so in a warning where it was made with other settings than asked for (it
    kept a 3 spp, 12 px reference for a request of 5 spp, 10 px and said only "ok")."""
    from raytrace.cli import main

    sp = tmp_path / "tiny.toml"
    sp.write_text(
        "[render]\nwidth = 12\nheight = 9\n[camera]\nposition = [0, 0, 4]\n"
        "look_at = [0, 0, 0]\n[materials.m]\ndiffuse = 0.5\n"
        '[[lights]]\ntype = "point"\nposition = [0, 2, 4]\nintensity = 5\n'
        '[[objects]]\ntype = "sphere"\nmaterial = "m"\n'
    )
    out = str(tmp_path / "r.exr")
    base = ["reference", str(sp), "-o", out, "--variant", "scalar_rgb"]
    assert main(base + ["--spp", "3", "--width", "12"]) == 0
    capsys.readouterr()
    assert main(base + ["--spp", "3", "--width", "12"]) == 0
    got = capsys.readouterr()
    assert "kept (a reference exists, ok" in got.out and got.err == ""
    assert main(base + ["--spp", "5", "--width", "10"]) == 0
    got = capsys.readouterr()
    assert "kept (a reference exists, ok" in got.out
    assert got.err.strip().endswith(
        "warning: the kept reference was made with spp 3, width 12, height 9, not the spp 5, "
        "width 10, height 8 this run renders; --force re-renders it"
    ), got.err
    # the defaults count as asked (an outside user's finding: --spp 3 alone kept a 12 px
    # reference where this run renders the default 160 px, without a word)
    assert main(base + ["--spp", "3", "--width", "8", "--force"]) == 0
    capsys.readouterr()
    assert main(base + ["--spp", "3"]) == 0  # the default: the scene's 12 px (below 160)
    assert "width 8, height 6, not the width 12, height 9 this run renders" in (
        capsys.readouterr().err
    )
    from raytrace.validation.reference import read_sidecar

    assert read_sidecar(out)["spp"] == 3


BULK_TINY = {
    "render": {"width": 24, "height": 18, "spp": 4, "max_depth": 3, "ambient": 0.1},
    "camera": {
        "type": "perspective",
        "position": [0.0, 1.2, 4.0],
        "look_at": [0, 0.4, 0],
        "fov": 45,
    },  # fmt: skip
    "materials": {
        "classic": {
            "diffuse": [0.6, 0.3, 0.2],
            "specular": 0.8,
            "shininess": 8,
            "phong": "classic",
            "mirror": 0.3,
        },  # fmt: skip
        "floor": {"diffuse": 0.5, "specular": 0.3, "shininess": 4, "phong": "classic"},
        "glass": {"diffuse": 0.1, "transmission": 0.8, "ior": 1.3},
    },
    "lights": [
        {"type": "point", "position": [-2.0, 3.0, 3.0], "intensity": 2.0, "falloff": False},
        {"type": "point", "position": [2.0, 2.0, 1.0], "intensity": 6.0},
    ],
    "objects": [
        {
            "type": "triangles",
            "material": "floor",
            "vertices": [[-3, 0, -3], [3, 0, -3], [3, 0, 3], [-3, 0, 3]],
            "indices": [[0, 2, 1], [0, 3, 2]],
        },  # fmt: skip
        {
            "type": "spheres",
            "material": "classic",
            "centers": [[-0.8, 0.4, 0], [0.0, 0.3, -0.5], [0.8, 0.5, 0.2]],
            "radii": [0.4, 0.3, 0.5],
        },  # fmt: skip
        {"type": "spheres", "material": "glass", "centers": [[0.2, 0.9, 1.2]], "radii": [-0.35]},
        {
            "type": "cones",
            "material": "classic",
            "base": [[-1.5, 0, 1], [1.6, 0, -0.5]],
            "apex": [[-1.5, 1.2, 1], [1.6, 1.0, -0.5]],
            "base_radius": [0.25, -0.3],
            "apex_radius": [0.1, -0.3],
        },  # fmt: skip
    ],
}


def _matches_mitsuba_with_controls(d, name, controls):
    """Our render of scene dict ``d`` (64 spp) matches Mitsuba's (scalar_rgb, our integrator,
    16 spp x 4 batches): relative MSE < 0.02 and the means within 2 %; and each of
    ``controls`` (label -> a changed copy of ``d``), rendered by us, misses Mitsuba's image
    by more than 3x that error."""
    from raytrace.renderer import render
    from raytrace.validation.reference import render_reference

    sc = scene_from_dict(d, ROOT / name)
    ref = render_reference(sc, spp=16, variant="scalar_rgb", batches=4)
    ours = render(sc, spp=64).image
    m = compare_images(ours, ref.mean)
    assert m["rel_mse"] < 0.02, m["rel_mse"]
    assert abs(ours.mean() - ref.mean.mean()) < 0.02 * ours.mean()
    for label, w in controls.items():
        wrong = render(scene_from_dict(w, ROOT / name), spp=64).image
        assert compare_images(wrong, ref.mean)["rel_mse"] > 3 * m["rel_mse"], label


def test_live_mitsuba_bulk_classic_no_falloff_matches_ours():
    """Sphere sets (one inside-visible), triangles, cones (one inside-visible), the classic
    Phong highlight and a light without falloff: Mitsuba (scalar_rgb) renders what we do;
    the normalised lobe or a falloff light in our render would not match."""
    phong, falloff = copy.deepcopy(BULK_TINY), copy.deepcopy(BULK_TINY)
    phong["materials"]["classic"]["phong"] = "normalized"
    phong["materials"]["floor"]["phong"] = "normalized"
    falloff["lights"][0]["falloff"] = True
    _matches_mitsuba_with_controls(
        copy.deepcopy(BULK_TINY), "bulk.toml", {"phong": phong, "falloff": falloff}
    )


def test_live_mitsuba_classic_model_with_attenuation_matches_ours():
    """``[render] model = "classic"`` with a light attenuated by 1 / (a0 + a1 d + a2 d^2)
    and one without attenuation: Mitsuba (scalar_rgb, our integrator over Mitsuba's own
    emitters) renders what we do; the same file read in the physical model, or with the
    attenuation left out, would not match."""
    d = copy.deepcopy(BULK_TINY)
    d["render"]["model"] = "classic"
    for m in d["materials"].values():
        m.pop("phong", None)
    d["lights"][0] = {"type": "point", "position": [-2.0, 3.0, 3.0], "intensity": 0.6}
    d["lights"][1] = {"type": "point", "position": [2.0, 2.0, 1.0], "intensity": 1.5,
                      "attenuation": [0.5, 0.3, 0.2]}  # fmt: skip
    physical, unattenuated = copy.deepcopy(d), copy.deepcopy(d)
    del physical["render"]["model"]
    del unattenuated["lights"][1]["attenuation"]
    _matches_mitsuba_with_controls(
        d, "classic.toml", {"physical": physical, "attenuation": unattenuated}
    )


def test_references_of_two_variants_in_one_process(tmp_path):
    """The Whitted BSDF and integrator classes took the Mitsuba base class of the variant
    active when their module was imported: a process that rendered an ``llvm_ad_rgb``
    reference, then a ``scalar_rgb`` one (the test suite did; so may a Python user),
    failed in Mitsuba's plugin constructor.  Each variant now gets classes of its own.
    A fresh process, so that the llvm render runs in it, not in a child (where libLLVM
    is missing, both renders are scalar)."""
    script = tmp_path / "two.py"
    script.write_text(
        textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(ROOT)!r})
        from raytrace.scene import load_scene
        from raytrace.validation.reference import render_reference
        from raytrace.validation.reference.variant import choose_variant
        sc = load_scene({str(ROOT / "scenes" / "whitted.toml")!r})
        first = choose_variant("auto")
        for v in (first, "scalar_rgb", first):
            r = render_reference(sc, spp=4, variant=v, width=12, height=9, batches=1)
            print("mean", v, float(r.mean.mean()))
    """)
    )
    out = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                         timeout=600, cwd=tmp_path)  # fmt: skip
    assert out.returncode == 0, out.stderr[-2000:]
    got = re.findall(r"mean (\w+) (\S+)", out.stdout)  # (Mitsuba's warnings share the stream)
    means = [float(m) for _, m in got]
    assert len(means) == 3 and min(means) > 0 and max(means) / min(means) < 1.2, means


def test_live_mitsuba_reference_of_a_tiny_scene(monkeypatch):
    """A scene 8.75e-6 units across: Mitsuba's reference (scalar_rgb, our integrator)
    matches our render as at scale 1, because its rays leave surfaces offset by the
    tracer's unit (``offset_unit``).  Control: with Mitsuba's own 1 for the unit (its
    spawn_ray), the same reference misses our image by far more."""
    from raytrace import config
    from raytrace.renderer import render
    from raytrace.validation.reference import render_reference

    sc = scene_from_dict(scaled_scene(1e-6, 24, 16, 4, 2), ROOT / "tiny-scale.toml")
    ours = render(sc, spp=64).image
    ref = render_reference(sc, spp=16, variant="scalar_rgb", batches=4)
    m = compare_images(ours, ref.mean)
    assert m["rel_mse"] < 0.02, m["rel_mse"]
    assert abs(ours.mean() - ref.mean.mean()) < 0.02 * ours.mean()
    monkeypatch.setattr(config, "offset_unit", lambda extent: 1.0)
    old = render_reference(sc, spp=16, variant="scalar_rgb", batches=4)
    assert compare_images(ours, old.mean)["rel_mse"] > 3 * m["rel_mse"]
