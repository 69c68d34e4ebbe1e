"""``raytrace explain --pixel``: the ray tree of one pixel, node by node, equals the kernel's
radiance at every pixel, says why each branch stopped, and draws itself."""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from conftest import SCENES

from raytrace.integrators.raytree import draw_side, draw_tree, format_tree, ray_tree
from raytrace.renderer import Prepared, render
from raytrace.scene import load_scene, scene_from_dict
from raytrace.scene.settings import with_settings


def _small(path, w=24, h=18):
    """The scene at w x h, 1 sample at each pixel centre (what the tree follows)."""
    s = with_settings(load_scene(path) if isinstance(path, Path) else path, width=w, height=h,
                      spp=1)  # fmt: skip
    return replace(s, render=replace(s.render, jitter=False, adaptive=None))


@pytest.mark.parametrize(
    "name", ["whitted", "cornell", "shading", "projections-cabinet", "transforms"]
)
def test_tree_sums_to_the_kernels_pixel_everywhere(name):
    s = _small(SCENES / f"{name}.toml")
    prep = Prepared(s)
    res = render(s, prepared=prep)
    img = res.image
    tree = np.zeros_like(img)
    dist = np.zeros(img.shape[:2])
    for y in range(s.render.height):
        for x in range(s.render.width):
            root = ray_tree(prep, x, y)
            tree[y, x] = root.radiance
            dist[y, x] = root.distance if root.hit else 0.0
    # every pixel; except that where the camera ray meets two surfaces at one distance (a
    # seam) the kernel's 16-ray packets and a single ray may pick different ones: there
    # the distances must agree and at most 2 % of the pixels may be such ties
    err = np.abs(tree - img).max(axis=2)
    off = err > 1e-5 + 1e-4 * np.abs(img).max(axis=2)
    z = res.aovs["Z"]
    assert np.all(np.abs(dist[off] - z[off]) <= 1e-5 * z[off]), (dist[off], z[off])
    assert off.mean() <= 0.02, off.sum()
    assert img.max() > 0.05


def test_negative_control_a_wrong_weight_is_seen():
    s = _small(SCENES / "whitted.toml")
    prep = Prepared(s)
    img = render(s, prepared=prep).image
    m = s.materials["mirror"]
    bad = replace(
        s, materials={**s.materials, "mirror": replace(m, mirror=tuple(0.9 * k for k in m.mirror))}
    )
    prep_bad = Prepared(bad)
    diff = [np.abs(np.array(ray_tree(prep_bad, x, y).radiance) - img[y, x]).max()
            for y in range(18) for x in range(24)]  # fmt: skip
    assert max(diff) > 1e-3


def _one(mats, objs, lights=None, max_depth=5, cam=None):
    return _small(scene_from_dict({
        "render": {"width": 8, "height": 8, "max_depth": max_depth, "ambient": 0.1},
        "camera": cam or {"type": "perspective", "position": [0, 0, 5], "look_at": [0, 0, 0],
                          "fov": 40},
        "materials": mats,
        "lights": lights if lights is not None else [
            {"type": "point", "position": [0, 5, 5], "intensity": 40}],
        "objects": objs}, "t.toml"), 8, 8)  # fmt: skip


def test_stop_reasons_and_shadow_results():
    ball = {"type": "sphere", "radius": 1.0, "material": "m"}
    # depth limit on a mirror ball in a mirror box of two balls
    s = _one({"m": {"diffuse": 0.3, "mirror": 0.5}, "w": {"diffuse": 0.5, "mirror": 0.5}},
             [ball, {"type": "rectangle", "material": "w",
                     "transform": [{"scale": 10}, {"translate": [0, 0, -3]}]}],
             max_depth=1)  # fmt: skip
    root = ray_tree(Prepared(s), 4, 4)
    assert root.hit and root.object_name and root.material == "m" and root.side == "front"
    o, d = np.array(root.origin), np.array(root.direction)
    b, c = o @ d, o @ o - 1.0
    assert root.distance == pytest.approx(-b - np.sqrt(b * b - c), rel=1e-6)  # the sphere
    assert root.children and all(c.depth == 1 for c in root.children)
    leaves = [n for n in root.walk() if n.depth == 1]
    assert any("depth limit" in n.stop for n in leaves if n.hit) or any(
        "miss" in n.stop for n in leaves
    )
    # a weight below the cutoff: the branch is named, not traced
    s = _one({"m": {"diffuse": 0.5, "mirror": 5e-5}}, [ball])
    root = ray_tree(Prepared(s), 4, 4)
    assert [c.pruned for c in root.children] == [True] and "weight cutoff" in root.children[0].stop
    # a miss returns the background; a blocked shadow ray behind an occluder
    s = _one({"m": {"diffuse": 0.5}}, [ball, {"type": "sphere", "center": [0, 2.5, 2.5],
                                              "radius": 0.5, "material": "m"}])  # fmt: skip
    root = ray_tree(Prepared(s), 4, 4)
    assert [sh.result for sh in root.shadows] == ["blocked"]
    assert "a leaf" in root.stop
    root = ray_tree(Prepared(s), 0, 0)
    assert not root.hit and "miss" in root.stop
    # total internal reflection inside a glass cube (never in a ball: by symmetry a ray
    # meets its inside at the angle it entered at)
    cube = {"type": "box", "material": "g", "transform": [{"rotate_y": 30}, {"rotate_x": 25}]}
    s = _one({"g": {"transmission": 1.0, "ior": 2.4}}, [cube], lights=[])
    notes = [note for y in range(8) for x in range(8)
             for n in ray_tree(Prepared(s), x, y).walk() for note in n.notes]  # fmt: skip
    assert any("total internal reflection" in t for t in notes)


def test_text_and_drawings(tmp_path):
    s = _small(SCENES / "whitted.toml", 64, 48)
    prep = Prepared(s)
    root = ray_tree(prep, 40, 20)
    text = format_tree(root, s, 40, 20)
    assert text.startswith("pixel (40, 20) of 64x48") and "camera ray, depth 0" in text
    assert "shadow ray to light 0" in text and text.rstrip().endswith("blocked)")
    for name in ("tree.svg", "tree.png"):
        draw_tree(root, s, tmp_path / name)
    draw_side(root, prep, tmp_path / "side.svg")
    draw_side(root, prep, tmp_path / "side.png")
    assert (tmp_path / "tree.svg").read_text().lstrip().startswith(("<?xml", "<svg"))
    from raytrace.film import read_image

    px, _, _ = read_image(tmp_path / "side.png")
    assert px.shape[0] > 100 and np.ptp(px) > 0.5
    assert sorted(p.name for p in tmp_path.iterdir()) == ["side.png", "side.svg", "tree.png",
                                                          "tree.svg"]  # fmt: skip


def test_cli(capsys, tmp_path):
    from raytrace.cli import main

    scene = str(SCENES / "whitted.toml")
    argv = ["explain", scene, "--pixel", "30", "20", "--width", "64", "--height", "48",
            "--tree", str(tmp_path / "t.svg"), "--side", str(tmp_path / "s.png")]  # fmt: skip
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert out.startswith("pixel (30, 20) of 64x48") and (tmp_path / "t.svg").is_file()
    assert (tmp_path / "s.png").is_file()
    for bad, msg in [
        (["--pixel", "64", "0"], "--pixel 64 0: outside the 64x48 image"),
        (["--pixel", "1", "1", "--tree", str(tmp_path / "t.jpg")], "expected a .svg or .png"),
        (["--tree", str(tmp_path / "x.svg")], "--tree: only with --pixel"),
    ]:
        rc = main(["explain", scene, "--width", "64", "--height", "48", *bad])
        err = capsys.readouterr().err
        assert rc == 2 and msg in err and len(err.strip().splitlines()) == 1, err


def test_a_classic_scene_says_the_notes_light_values():
    s = _small(SCENES / "classic.toml", 64, 48)
    root = ray_tree(Prepared(s), 20, 30)
    text = format_tree(root, s, 20, 30)
    # light 1 has no attenuation: I_l f(d) is its intensity as written, (0.35, 0.35, 0.3)
    assert "light 1 (point at (6, 6, 4)): " in text and "I_l f(d) = (0.35, 0.35, 0.3)" in text


def test_fully_branching_trees_sum_to_the_kernels_pixels():
    """Glass in glass, 9 bounces deep: nearly every hit spawns a mirror and a refracted
    ray, so a pixel's tree has hundreds of rays and each level of the kernel's
    breadth-first queues (``whitted._render_band``) holds about twice the one above,
    far more than one chunk of camera rays.  Every pixel equals the Python tree, node by
    node summed; the kernel's rays per pixel equal the tree's."""
    glass = {"specular": 0.2, "shininess": 50, "transmission": 0.9, "mirror": 0.5, "ior": 1.5,
             "diffuse": 0.1}  # fmt: skip
    s = _one({"g": glass, "h": dict(glass, ior=1.3)},
             [{"type": "sphere", "radius": 1.2, "material": "g"},
              {"type": "sphere", "radius": 0.6, "material": "h"},
              {"type": "rectangle", "material": "g",
               "transform": [{"scale": 6}, {"rotate_x": -90}, {"translate": [0, -1.3, 0]}]}],
             max_depth=9)  # fmt: skip
    prep = Prepared(s)
    res = render(s, prepared=prep)
    rays = res.aovs["rays"]
    assert rays.max() > 300 and res.counts["refraction"] > 10 * 64  # it does branch
    for y in range(8):
        for x in range(8):
            root = ray_tree(prep, x, y)
            assert np.allclose(root.radiance, res.image[y, x], rtol=1e-4, atol=1e-6), (x, y)

            def count(n):
                traced = sum(r.result != "not traced" for r in n.shadows)
                return 1 + traced + sum(count(c) for c in n.children if not c.pruned)

            assert count(root) == rays[y, x], (x, y)


def test_the_summary_counts_the_rays_the_kernel_traced():
    """explain's last line counts every ray of the pixel's tree, the Gouraud vertices'
    shadow rays included (an outside user's finding: "3 shadow rays from them" above,
    "0 shadow rays" in the summary, where the kernel's rays channel said 4)."""
    import re

    s = _small(SCENES / "shading.toml", 21, 17)
    prep = Prepared(s)
    rays = render(s, prepared=prep).aovs["rays"]
    gouraud = 0
    for y in range(0, 17, 2):
        for x in range(0, 21, 2):
            root = ray_tree(prep, x, y)
            last = format_tree(root, s, x, y).splitlines()[-1]
            n, sh = (
                int(v) for v in re.match(r"(\d+) rays in the tree, (\d+) shadow", last).groups()
            )
            assert n + sh == rays[y, x], (x, y, last)
            gouraud += root.gouraud_shadows
    assert gouraud > 0  # the scene has Gouraud pixels


def test_a_tree_too_large_to_print_is_refused(monkeypatch):
    """Glass between facing mirrors of weight 1e6, 64 bounces deep, is never pruned: an
    outside user's explain --pixel grew past 24 GB.  Beyond MAX_TREE_RAYS rays the tree
    is one line, not a swap storm (a low cap here keeps the test small)."""
    from raytrace.errors import UserError
    from raytrace.integrators import raytree

    s = _one({"m": {"diffuse": 0.3, "mirror": 1e6, "twosided": True},
              "g": {"transmission": 0.9, "mirror": 0.5, "ior": 1.5}},
             [{"type": "box", "material": "m", "transform": [{"scale": 4}]},
              {"type": "sphere", "radius": 1.0, "material": "g"}], max_depth=64,
             cam={"type": "perspective", "position": [0.1, 0.2, 2.5], "look_at": [0, 0, 0],
                  "fov": 40})  # fmt: skip
    monkeypatch.setattr(raytree, "MAX_TREE_RAYS", 500)
    with pytest.raises(UserError, match=r"--pixel 4 4: its ray tree passes 500 rays"):
        ray_tree(Prepared(s), 4, 4)
    monkeypatch.setattr(raytree, "MAX_TREE_RAYS", 10**9)
    s2 = replace(s, render=replace(s.render, max_depth=3))
    assert ray_tree(Prepared(s2), 4, 4).radiance  # the control: a shallow tree is explained


def test_deep_glass_on_spheres_matches_the_kernel_exactly():
    """A random scene of the differential test (glass and mirror spheres, 8 bounces, 8
    lights, an oblique camera; tests/data/glass_spheres_oblique.json): the kernel's
    16-ray packets and Embree's single rays placed sphere hits a few ulps apart, and 2 of
    its 81 pixels drifted past the tolerance below.  The tree now traces each ray as the
    kernel does (a one-lane packet), and every pixel matches."""
    import json

    data = json.loads((Path(__file__).parent / "data" / "glass_spheres_oblique.json").read_text())
    s = _small(scene_from_dict(data, "glass.toml"), 9, 9)
    prep = Prepared(s)
    img = render(s, prepared=prep).image
    tree = np.array([[ray_tree(prep, x, y).radiance for x in range(9)] for y in range(9)])
    assert np.all(np.abs(tree - img) <= 1e-5 + 1e-4 * np.abs(img).max(axis=2, keepdims=True))
    assert img.max() > 0.1
