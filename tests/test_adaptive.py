"""Whitted's adaptive anti-aliasing ([render] adaptive, --adaptive) and the camera-ray
packets (rtcIntersect16) that both samplers trace."""

import numpy as np
import pytest
from numba import njit, prange

from raytrace.accel.embree import (
    INVALID_GEOMETRY_ID,
    PACKET,
    W_GEOM,
    W_PRIM,
    W_TFAR,
    W_U,
    W_V,
    EmbreeScene,
    intersect,
    intersect16,
    packet_buffer,
    ray_buffer,
    set_lane,
)
from raytrace.errors import SceneError
from raytrace.integrators.whitted import ADAPTIVE_BAND
from raytrace.renderer import Prepared, render
from raytrace.scene import scene_from_dict
from raytrace.scene.model import Adaptive

BG = [0.1, 0.2, 0.9]


def _disc_scene(w=32, h=24, adaptive=None, lit=False, **ro):
    """A flat-lit disc (a sphere seen orthographically, ambient light only: radiance k_d
    I_a everywhere on it) in front of a plain background: contrast only at the edge.
    ``lit``: and a directional light, shading the disc smoothly."""
    render_t = {"width": w, "height": h, "spp": 1, "background": BG, "ambient": [1, 1, 1], **ro}
    if adaptive is not None:
        render_t["adaptive"] = adaptive
    return scene_from_dict(
        {
            "render": render_t,
            "camera": {
                "type": "orthographic",
                "position": [0, 0, 10],
                "look_at": [0, 0, 0],
                "view_height": 3.0,
            },
            "materials": {"m": {"diffuse": [0.9, 0.6, 0.1]}},
            "lights": [{"type": "directional", "direction": [1, -1, -1], "irradiance": 1.0}]
            if lit
            else [],
            "objects": [
                {"type": "sphere", "center": [0.1, 0.05, 0], "radius": 1.0, "material": "m"}
            ],
        },
        "t.toml",
    )


def test_scene_format_and_its_errors():
    assert _disc_scene().render.adaptive is None
    assert _disc_scene(adaptive=True).render.adaptive == Adaptive()
    assert _disc_scene(adaptive=False).render.adaptive is None
    a = _disc_scene(adaptive={"threshold": 0.01, "max_level": 5}).render.adaptive
    assert a == Adaptive(0.01, 5)
    for bad, key in [
        ({"threshold": 1.5}, "render.adaptive.threshold"),
        ({"threshold": -0.1}, "render.adaptive.threshold"),
        ({"max_level": 7}, "render.adaptive.max_level"),
        ({"max_level": 1.5}, "render.adaptive.max_level"),
        ({"treshold": 0.1}, "treshold"),
        ("yes", "render.adaptive"),
    ]:
        with pytest.raises(SceneError, match=key.replace(".", r"\.")):
            _disc_scene(adaptive=bad)


def test_flat_image_traces_only_the_corners():
    """No contrast anywhere: one ray per pixel corner, each band tracing its (B + 1) corner
    rows, and no subdivision however deep it may go."""
    s = scene_from_dict(
        {
            "render": {
                "width": 20,
                "height": 19,
                "background": BG,
                "adaptive": {"threshold": 0.0, "max_level": 4},
            },
            "camera": {"type": "perspective", "position": [0, 0, 5], "look_at": [0, 0, 0]},
            "objects": [],
        },
        "t.toml",
    )
    r = render(s)
    bands = -(-19 // ADAPTIVE_BAND)
    rows = 19 + bands  # each band: its rows + 1 corner rows
    assert r.counts["camera"] == rows * 21
    assert np.array_equal(r.image, np.broadcast_to(np.float32(BG), r.image.shape))


def _reference(w=32, h=24, lit=False):
    return render(_disc_scene(w, h, lit=lit), spp=4096).image  # stratified 64x64, box filter


def test_converges_to_the_pixel_integral_at_every_pixel_and_no_split_fails():
    """Against a 4096-spp box-filtered reference, every pixel of a deep adaptive render is
    within 0.03 (the edge pixels are split to 1/16 pixel; the reference's own error is a
    stratified estimate's, well under 0.01); splitting only where the corners differ
    costs far fewer rays than sampling every pixel as densely.  Negative control: the
    same sampler with max_level 0 (corner means only) misses the bound at the edge."""
    ref = _reference()
    fine = render(_disc_scene(adaptive={"threshold": 0.02, "max_level": 4}))
    err = np.abs(fine.image - ref).max()
    assert err < 0.03, err
    # pixels wholly on the disc are the disc's colour, but for a pixel whose corner lies
    # just off the disc: one finest square's corner share, (1/16)^2 / 4 of the contrast
    disc = np.float32([0.9, 0.6, 0.1])
    interior = np.all(np.abs(ref - disc) < 1e-6, axis=-1)
    assert interior.sum() > 100
    d = np.abs(fine.image[interior] - disc).max(axis=-1)
    assert np.sum(d > 1e-6) <= 2 and d.max() <= 0.8 / 16**2 / 4 + 1e-6
    per_pixel = fine.counts["camera"] / (32 * 24)
    assert 1.0 < per_pixel < 0.25 * 17 * 17  # split somewhere, far from everywhere
    coarse = render(_disc_scene(adaptive={"threshold": 0.02, "max_level": 0}))
    assert np.abs(coarse.image - ref).max() > 0.15  # the control fails the bound
    assert coarse.counts["camera"] == (24 + 3) * 33


def test_lower_threshold_is_never_worse_and_costs_more():
    """On a smoothly shaded disc: a threshold above every contrast splits nothing, one
    below the edge's contrast splits the edge, one below the shading's gradient splits the
    disc too; the error falls and the cost rises in that order."""
    ref = _reference(lit=True)
    errs, rays = [], []
    for t in (0.95, 0.3, 0.005):
        r = render(_disc_scene(adaptive={"threshold": t, "max_level": 3}, lit=True))
        errs.append(float(np.abs(r.image - ref).mean()))
        rays.append(r.counts["camera"])
    assert rays[0] == 27 * 33 and rays[0] < rays[1] < rays[2]
    assert errs[0] > errs[1] > errs[2]


def test_aovs_threads_recording_and_profile_agree():
    import numba

    s = _disc_scene(adaptive={"threshold": 0.05, "max_level": 3}, max_depth=2)
    plain = render(s)
    alpha = plain.aovs["alpha"]
    assert alpha.min() == 0.0 and alpha.max() == 1.0 and 0 < alpha.mean() < 1
    assert np.all((alpha > 0) == (plain.aovs["Z"] > 0))
    # recording and profiling in one render: one kernel variant to compile, not two
    rec = render(s, record=plain.rays_per_row, profile=True)
    assert np.array_equal(plain.film, rec.film)
    assert len(rec.rays_traced) == plain.rays
    assert set(np.unique(rec.rays_traced[:, 7]).tolist()) == {0.0, 4.0}  # no lights here
    assert int(rec.depth_counts[:, :4].sum()) == plain.rays
    n = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = render(s)
    finally:
        numba.set_num_threads(n)
    assert np.array_equal(plain.film, one.film) and plain.counts == one.counts
    # F_RAYS: each pixel's own rays and a quarter of each interior corner's (one ray per
    # sample here: no lights, no mirrors), so 1 where nothing was split and more at the
    # edge of the disc, of the image and of a band
    rays = plain.aovs["rays"]
    assert np.sum(rays == 1.0) > 100 and rays.max() > 2.0 and rays.min() == 1.0


@pytest.mark.parametrize("h", [8, 9, 19, 25])
def test_the_rays_channel_sums_to_the_rays_traced(h):
    """An outside user's finding: with adaptive sampling the rays channel summed to less
    than the rays counted (corners at the image's edges shared as if interior, and the
    corner row between two bands, which both trace).  Now every corner's rays are shared
    by the band's pixels that meet there: the channel sums to the count, lit and
    unlit, and the camera rays are (W + 1) (rows + bands) where nothing splits."""
    s = _disc_scene(w=33, h=h, lit=True, adaptive={"threshold": 0.02, "max_level": 3})
    r = render(s)
    assert r.aovs["rays"].sum() == pytest.approx(r.rays, abs=1e-3)
    assert r.counts["shadow"] > 0 and r.counts["camera"] > 34 * (h + 1)  # it splits
    flat = render(s, adaptive=Adaptive(threshold=1.0, max_level=0))
    bands = -(-h // ADAPTIVE_BAND)
    assert flat.counts["camera"] == 34 * (h + bands)
    assert flat.aovs["rays"].sum() == pytest.approx(flat.rays, abs=1e-3)


def test_override_turns_it_on_and_off():
    s = _disc_scene(adaptive=True)
    off = render(s, adaptive=False)
    assert off.scene.render.adaptive is None and off.counts["camera"] == 32 * 24
    on = render(_disc_scene(), adaptive=Adaptive(0.1, 1))
    assert on.scene.render.adaptive == Adaptive(0.1, 1)


# ---------------------------------------------------------------- packets
@njit(parallel=True)
def _both(scene, rays, single, packet):
    n = rays.shape[0]
    for c in prange((n + PACKET - 1) // PACKET):
        f, u = ray_buffer()
        pf, pu, valid, args = packet_buffer(True)
        m = min(PACKET, n - c * PACKET)
        for lane in range(m):
            i = c * PACKET + lane
            g = intersect(scene, f, u, rays[i, 0], rays[i, 1], rays[i, 2], rays[i, 3],
                          rays[i, 4], rays[i, 5], 0.0, np.inf)  # fmt: skip
            single[i, 0], single[i, 1], single[i, 2] = g, u[17], f[8]
            single[i, 3], single[i, 4] = f[15], f[16]
            set_lane(pf, pu, lane, rays[i, 0], rays[i, 1], rays[i, 2], rays[i, 3], rays[i, 4],
                     rays[i, 5], 0.0, np.inf)  # fmt: skip
        intersect16(scene, pf, pu, valid, args, m)
        for lane in range(m):
            i = c * PACKET + lane
            packet[i, 0], packet[i, 1] = pu[16 * W_GEOM + lane], pu[16 * W_PRIM + lane]
            packet[i, 2] = pf[16 * W_TFAR + lane]
            packet[i, 3], packet[i, 4] = pf[16 * W_U + lane], pf[16 * W_V + lane]


def test_packets_find_the_hits_single_rays_find():
    """rtcIntersect16 with the coherent flag against rtcIntersect1 on the same rays (a
    partial last packet included): the same geometry and primitive for every ray, the
    same distance and barycentrics to float32 rounding.  A lane beyond n stays untouched."""
    import trimesh

    mesh = trimesh.creation.icosphere(subdivisions=3)
    es = EmbreeScene()
    es.add_triangles(np.asarray(mesh.vertices), np.asarray(mesh.faces))
    es.add_spheres(np.array([[2.0, 0.0, 0.0]]), np.array([0.5]))
    es.commit()
    rng = np.random.default_rng(3)
    n = 16 * 50 + 7
    o = np.column_stack([rng.uniform(-1, 3, n), rng.uniform(-1, 1, n), np.full(n, 5.0)])
    d = np.column_stack([rng.normal(0, 0.05, n), rng.normal(0, 0.05, n), -np.ones(n)])
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    rays = np.hstack([o, d])
    single, packet = np.zeros((n, 5)), np.zeros((n, 5))
    _both(es.handle, rays, single, packet)
    hit = single[:, 0] != INVALID_GEOMETRY_ID
    assert 0.3 < hit.mean() < 0.9 and set(single[hit, 0]) == {0.0, 1.0}
    assert np.array_equal(single[:, 0], packet[:, 0])
    assert np.array_equal(single[hit, 1], packet[hit, 1])
    assert np.allclose(single[hit, 2:], packet[hit, 2:], rtol=1e-5, atol=1e-5)


def test_prepared_scene_renders_both_samplers():
    s = _disc_scene(adaptive=True)
    p = Prepared(s)
    a = render(s, prepared=p)
    b = render(s, prepared=p, adaptive=False, spp=4)
    assert np.abs(a.image - b.image).mean() < 0.02


def test_cli_flag_summary_and_metadata(tmp_path, capsys):
    """``--adaptive T,L`` renders adaptively (the summary says so and how many camera rays a
    pixel took), the EXR says how it was sampled and carries no spp; ``--adaptive off``
    falls back to the scene's spp."""
    from conftest import SCENES

    from raytrace.cli import main
    from raytrace.film import read_image

    out = tmp_path / "a.exr"
    argv = ["render", str(SCENES / "whitted.toml"), "--width", "48", "--height", "32", "-q"]
    assert main(argv + ["-o", str(out), "--adaptive", "0.1,2"]) == 0
    cap = capsys.readouterr()
    line = cap.out + cap.err
    assert "adaptive (threshold 0.1, max level 2:" in line and "camera rays per pixel" in line
    _, _, meta = read_image(out)
    assert meta["raytrace:adaptive"] == "threshold 0.1, max_level 2"
    assert "raytrace:spp" not in meta and meta["raytrace:camera_rays"] > 49 * 33
    assert main(argv + ["-o", str(tmp_path / "b.exr"), "--adaptive", "off"]) == 0
    cap = capsys.readouterr()
    assert "4 spp" in cap.out + cap.err
    _, _, meta = read_image(tmp_path / "b.exr")
    assert meta["raytrace:spp"] == 4 and "raytrace:adaptive" not in meta
