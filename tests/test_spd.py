"""The SPD testing protocol (raytrace/spd.py): ray counts derived by hand on tiny databases,
negative controls (the adaptive cutoff left on must change them), the corner averaging,
and ``raytrace render --protocol spd --stats``."""

from __future__ import annotations

import json

import numpy as np
import pytest

from raytrace import spd
from raytrace.cli import main
from raytrace.film import F_A, F_DEPTH, F_N, F_RAYS, F_Z, N_CHANNELS
from raytrace.renderer import render
from raytrace.scene import load_scene

CORNERS = (spd.SIZE + 1) ** 2  # 513 x 513 eye rays


def _view(at=(0, 0, 1), angle=60):
    return (
        f"v\nfrom 0 0 0\nat {at[0]} {at[1]} {at[2]}\nup 0 1 0\nangle {angle}\n"
        "hither 0.01\nresolution 512 512\n"
    )


def _mirror_sphere_nff(ks: float) -> str:
    """A mirror sphere of which only the inside is visible (negative radius), with the eye
    (off centre) and the light inside: every ray hits it, and no ray can leave."""
    return (
        "v\nfrom 0.3 -0.2 0.1\nat 0 0 1\nup 0 1 0\nangle 60\nhither 0.01\nresolution 512 512\n"
        "b 0 0 0\nl 0.1 0.2 0.3\n"
        f"f 0.5 0.5 0.5 0.5 {ks} 30 0 0\n"
        "s 0 0 0 -2\n"
    )


def _pane_nff() -> str:
    """A glass pane (T = 1, Ks = 0) filling the view, light on the eye's side."""
    return (
        _view()
        + "b 0 0 0\nl 0 0 0.5\n"
        + "f 1 1 1 0 0 30 1 1.5\n"
        + "p 4\n-100 -100 5\n100 -100 5\n100 100 5\n-100 100 5\n"
    )


def _write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_mirror_sphere_counts_by_hand(tmp_path):
    """Every eye ray hits the sphere and is reflected until tree depth 5 (rules 7, 8): 4
    reflection rays per eye ray, and a shadow ray at each of the 5 hits (the inward normals
    face the light inside).  Ks = 0.01 makes the fourth bounce's weight 1e-8, far below the adaptive
    cutoff, so the protocol's counts exist only because it spawns every ray."""
    path = _write(tmp_path, "sphere.nff", _mirror_sphere_nff(0.01))
    res = spd.render_spd(path)
    st = spd.stats(res, path, "spd")
    assert st["eye_rays"] == CORNERS
    assert st["eye_hit_rays"] == CORNERS
    assert st["reflect_rays"] == 4 * CORNERS
    assert st["refract_rays"] == 0
    assert st["shadow_rays"] == 5 * CORNERS
    assert res.image.shape == (spd.SIZE, spd.SIZE, 3)
    assert st["width"] == st["height"] == spd.SIZE
    # negative control: the same corner rays with the adaptive cutoff on
    corners = spd.corner_scene(load_scene(path))
    adaptive = render(corners)
    assert adaptive.counts["camera"] == CORNERS
    assert adaptive.counts["reflection"] < 4 * CORNERS
    assert adaptive.counts["reflection"] <= 2 * CORNERS  # pruned after two bounces


@pytest.mark.parametrize(
    "body, want",
    [
        # a glass rod 100 times longer than wide, filling the view: no TIR by symmetry,
        # so each eye ray's tree is hits at depths 1..5, 4 reflection and 4 refraction rays
        (
            "v\nfrom 0 0 10\nat 0 0 0\nup 0 1 0\nangle 10\nresolution 512 512\nl 0 0 10\n"
            "f 1 1 1 0.5 0 10 0.9 1.5\nc 0 -100 0 1 0 100 0 1\n",
            {"reflect_rays": 4 * CORNERS, "refract_rays": 4 * CORNERS},
        ),
        # inside a mirror tube 100 times longer than wide (negative radii), eye and light
        # inside: 4 reflections per eye ray, a shadow ray at each of the 5 hits
        (
            "v\nfrom 0 0 0\nat 0 0 -1\nup 0 1 0\nangle 60\nresolution 512 512\n"
            "l 0.1 0.2 0.3\nf 1 1 1 0.5 0.5 10 0 0\nc 0 -1000 0 -10 0 1000 0 -10\n",
            {"reflect_rays": 4 * CORNERS, "refract_rays": 0, "shadow_rays": 5 * CORNERS},
        ),
    ],
    ids=["glass rod", "mirror tube"],
)
def test_long_exact_cones_counts_by_hand(tmp_path, body, want):
    """Sweep 14: rays leaving an exact cone (Embree's float32 cone curve) hit it again
    when it is long: +80 % reflection and refraction rays on the glass rod, less than
    half the reflections inside the tube.  The hit is moved onto the cone in float64 and
    the ray offset there grows with the cone's size (whitted._hit_unit)."""
    path = _write(tmp_path, "c.nff", body)
    st = spd.stats(spd.render_spd(path), path, "spd")
    assert st["eye_hit_rays"] == CORNERS
    assert {k: st[k] for k in want} == want


def test_glass_pane_spawns_zero_weight_reflections(tmp_path):
    """A transmitter with Ks = 0 still spawns a reflection ray (rule 8: "reflective and
    transmitting" surfaces), and a refraction ray (rule 9); one shadow ray per hit."""
    path = _write(tmp_path, "pane.nff", _pane_nff())
    st = spd.stats(spd.render_spd(path), path, "spd")
    assert st["eye_hit_rays"] == CORNERS
    assert st["reflect_rays"] == CORNERS
    assert st["refract_rays"] == CORNERS
    assert st["shadow_rays"] == CORNERS
    # negative control: adaptive skips the zero-weight reflection
    adaptive = render(spd.corner_scene(load_scene(path)))
    assert adaptive.counts["reflection"] == 0
    assert adaptive.counts["refraction"] == CORNERS


def test_corner_scene_rays_pass_through_pixel_corners(tmp_path):
    """The corner grid's outermost rays pass through the 512 x 512 image's edges: its
    window is the image's grown by half a corner-pixel on each side."""
    path = _write(tmp_path, "pane.nff", _pane_nff())
    scene = load_scene(path)
    corners = spd.corner_scene(scene)
    rs = corners.render
    assert (rs.width, rs.height, rs.spp, rs.jitter, rs.max_depth) == (513, 513, 1, False, 4)
    x0, x1, y0, y1 = scene.camera.window
    c0, c1, d0, d1 = corners.camera.window
    step = (x1 - x0) / 512
    assert np.isclose(c0 + step / 2, x0) and np.isclose(c1 - step / 2, x1)
    assert np.isclose(d0 + step / 2, y0) and np.isclose(d1 - step / 2, y1)


def test_corner_average():
    rng = np.random.default_rng(1)
    film = rng.random((3, 4, N_CHANNELS)).astype(np.float32)
    film[..., F_A] = rng.integers(0, 2, (3, 4))
    out = spd.corner_average(film)
    assert out.shape == (2, 3, N_CHANNELS)
    quad = film[0:2, 1:3]
    assert np.allclose(out[0, 1, :3], quad[..., :3].mean(axis=(0, 1)))
    assert np.isclose(out[0, 1, F_RAYS], quad[..., F_RAYS].sum())
    assert np.isclose(out[0, 1, F_DEPTH], quad[..., F_DEPTH].max())
    w = quad[..., F_A]
    z = (quad[..., F_Z] * w).sum() / w.sum() if w.sum() else 0.0
    assert np.isclose(out[0, 1, F_Z], z)
    n = quad[..., F_N : F_N + 3].sum(axis=(0, 1))
    assert np.allclose(out[0, 1, F_N : F_N + 3], n / np.linalg.norm(n))


def test_cli_protocol_stats(tmp_path, capsys):
    path = _write(tmp_path, "pane.nff", _pane_nff())
    out, stats = tmp_path / "pane.exr", tmp_path / "pane.json"
    rc = main(["render", str(path), "--protocol", "spd", "--stats", str(stats), "-o", str(out),
               "-q"])  # fmt: skip
    assert rc == 0 and out.exists()
    doc = json.loads(stats.read_text())
    assert doc["protocol"] == "spd" and doc["refract_rays"] == CORNERS
    assert set(doc["seconds"]) == {"input", "setup", "trace", "numba", "total"}
    assert all(v is not None and v >= 0 for v in doc["seconds"].values())
    assert "not NFF" not in capsys.readouterr().err
    # the same database converted to TOML: rule 2's two-sided patches are the NFF
    # reader's, so the protocol says the TOML's own sides are used (sweep 14)
    toml = tmp_path / "pane.toml"
    assert main(["convert", str(path), "-o", str(toml)]) == 0
    rc = main(["render", str(toml), "--protocol", "spd", "-o", str(out), "-q", "--force"])
    assert rc == 0 and "the SPD protocol on a scene that is not NFF" in capsys.readouterr().err


@pytest.mark.parametrize(
    "extra", [["--width", "64"], ["--spp", "4"], ["--max-depth", "2"], ["--engine", "raster"]]
)
def test_cli_protocol_refuses_what_it_fixes(tmp_path, capsys, extra):
    path = _write(tmp_path, "pane.nff", _pane_nff())
    rc = main(["render", str(path), "--protocol", "spd", "-o", str(tmp_path / "x.exr"), "-q",
               *extra])  # fmt: skip
    assert rc == 2
    err = capsys.readouterr().err
    assert "protocol" in err and "Traceback" not in err


def test_cli_stats_without_protocol(tmp_path):
    path = _write(tmp_path, "pane.nff", _pane_nff())
    stats = tmp_path / "s.json"
    rc = main(["render", str(path), "--width", "32", "--height", "32", "--spp", "1",
               "--stats", str(stats), "-o", str(tmp_path / "p.exr"), "-q"])  # fmt: skip
    assert rc == 0
    doc = json.loads(stats.read_text())
    assert doc["protocol"] is None and doc["eye_rays"] == 32 * 32
    assert doc["eye_hit_rays"] == 32 * 32  # the pane fills the view
    # the raster engine: its samples and those covered (sweep 14: "eye_rays": 0 beside
    # 1,804 eye hits)
    rc = main(["render", str(path), "--width", "32", "--height", "32", "--engine", "raster",
               "--stats", str(stats), "-o", str(tmp_path / "r.exr"), "-q"])  # fmt: skip
    raster = json.loads(stats.read_text())
    assert rc == 0 and raster["eye_rays"] == raster["eye_hit_rays"] == 32 * 32
    sec = doc["seconds"]
    assert sec["input"] >= 0
    # total: the whole render, reading the scene included, as under --protocol spd
    assert sec["total"] >= sec["input"] + sec["setup"] + sec["trace"]
    # adaptive sampling: a count of its corner rays that hit, not coverage x spp
    rc = main(["render", str(path), "--width", "32", "--height", "32", "--adaptive", "0.01,2",
               "--stats", str(stats), "-o", str(tmp_path / "p.exr"), "-q"])  # fmt: skip
    doc = json.loads(stats.read_text())
    assert rc == 0 and doc["eye_hit_rays"] == doc["eye_rays"] > 33 * 33


def test_cli_stats_same_file_as_output_refused(tmp_path, capsys):
    """--stats through a symlink to the EXR output would overwrite the image: refused
    before anything is rendered."""
    path = _write(tmp_path, "pane.nff", _pane_nff())
    exr = tmp_path / "a.exr"
    exr.write_bytes(b"old")
    (tmp_path / "a.json").symlink_to(exr)
    rc = main(["render", str(path), "-o", str(exr), "--stats", str(tmp_path / "a.json"),
               "-q"])  # fmt: skip
    assert rc == 2
    assert "same file" in capsys.readouterr().err
    assert exr.read_bytes() == b"old"
