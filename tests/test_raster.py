"""Raster preview engine: depth and visibility against the tracer, painter's = z-buffer,
back-face culling, flat shading against the tracer, near-plane clipping."""

import math
from dataclasses import replace

import numpy as np
import pytest
from conftest import SCENES

from raytrace.integrators.raster import render_raster
from raytrace.renderer import render
from raytrace.scene import load_scene, scene_from_dict

ICO = str(SCENES / "meshes" / "icosphere.obj")


def _scene(objects, materials=None, camera=None, lights=None, path="t.toml", **ro):
    return scene_from_dict(
        {
            "render": {"width": 48, "height": 48, "spp": 1, "jitter": False, **ro},
            "camera": camera
            or {"type": "perspective", "position": [0, 0, 6], "look_at": [0, 0, 0], "fov": 40},
            "materials": materials or {"m": {"diffuse": 0.5}},
            "lights": lights
            if lights is not None
            else [{"type": "directional", "direction": [0, 0, -1], "irradiance": math.pi}],
            "objects": objects,
        },
        path,
    )


def _interior(obj):
    """Pixels whose 3x3 neighbourhood shows one object (or nothing) throughout."""
    p = np.pad(obj, 1, mode="edge")
    same = np.ones(obj.shape, bool)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            same &= p[1 + dy : 1 + dy + obj.shape[0], 1 + dx : 1 + dx + obj.shape[1]] == obj
    return same


def _opaque(scene):
    return all(max(m.transmission) == 0 and not m.fresnel for m in scene.materials.values())


OPAQUE = [p for p in sorted(SCENES.glob("*.toml")) if _opaque(load_scene(p))]


def test01_opaque_scene_list_is_not_empty():
    assert len(OPAQUE) >= 5 and not any(p.name == "whitted.toml" for p in OPAQUE)


@pytest.mark.parametrize("path", OPAQUE, ids=lambda p: p.stem)
def test02_raster_depth_and_visible_object_equal_the_tracers(path):
    s = load_scene(path)
    s = replace(s, render=replace(s.render, spp=1, jitter=False, max_depth=0))
    ras = render_raster(s, width=120, height=90)
    trc = render(s, width=120, height=90)
    obj = ras.aovs["object"]
    mask = _interior(obj) & _interior(trc.aovs["alpha"] > 0)
    assert mask.mean() > 0.5
    ha, ta = ras.aovs["alpha"] > 0, trc.aovs["alpha"] > 0
    assert np.mean(ha[mask] == ta[mask]) >= 0.99
    hit = mask & ha & ta
    zr, zt = ras.aovs["Z"][hit], trc.aovs["Z"][hit]
    z_ok = np.abs(zr - zt) <= 1e-3 * zt  # spheres are tessellated: 3e-4 r chord error
    # the same object: same normal and same (textured) albedo as the tracer's hit
    n_ok = np.sum(ras.aovs["N"][hit] * trc.aovs["N"][hit], axis=1) > 0.999
    a_ok = np.all(np.abs(ras.aovs["albedo"][hit] - trc.aovs["albedo"][hit]) < 1e-4, axis=1)
    assert np.mean(z_ok & n_ok & a_ok) >= 0.99, (z_ok.mean(), n_ok.mean(), a_ok.mean())


def _quad_obj(tmp_path, name, quads):
    lines, faces = [], []
    for q in quads:
        b = len(lines)
        lines += [f"v {x} {y} {z}" for x, y, z in q]
        faces += [f"f {b + 1} {b + 2} {b + 3}", f"f {b + 1} {b + 3} {b + 4}"]
    p = tmp_path / name
    p.write_text("\n".join(lines + faces) + "\n")
    return str(p)


def _assert_painter_equals_zbuffer(s):
    a = render_raster(s, visibility="zbuffer")
    b = render_raster(s, visibility="painter")
    assert np.array_equal(a.aovs["object"], b.aovs["object"])
    assert np.allclose(a.film, b.film, atol=1e-5)
    return b.raster


def _crossing_rectangles(tmp_path) -> list:
    """Two mesh objects (materials m0, m1): rectangles crossing in an X seen from the
    front, each piercing the other."""
    quads = [
        [(-1.5, -1, -1), (1.5, -1, 1), (1.5, 1, 1), (-1.5, 1, -1)],
        [(-1.5, -0.8, 1), (1.5, -0.8, -1), (1.5, 0.8, -1), (-1.5, 0.8, 1)],
    ]
    return [
        {"type": "mesh", "file": _quad_obj(tmp_path, f"q{k}.obj", [quads[k]]), "material": f"m{k}"}
        for k in range(2)
    ]


def test03_painter_equals_zbuffer_on_interpenetrating_polygons(tmp_path):
    # two rectangles crossing in an X seen from the front: each pierces the other
    objs = _crossing_rectangles(tmp_path)
    mats = {
        "m0": {"diffuse": [0.8, 0.2, 0.1], "twosided": True},
        "m1": {"diffuse": [0.1, 0.3, 0.8], "twosided": True},
    }
    st = _assert_painter_equals_zbuffer(_scene(objs, mats, ambient=[0.2, 0.2, 0.2]))
    assert st["splits"] > 0


def test04_painter_equals_zbuffer_on_a_cyclic_triple(tmp_path):
    # three sticks in a pinwheel, each tilted in depth: 0 over 1 over 2 over 0
    objs, mats = [], {}
    for k in range(3):
        th = 2 * math.pi * k / 3
        u = np.array([math.cos(th), math.sin(th), 0.0])
        n = np.array([-math.sin(th), math.cos(th), 0.0])
        quad = []
        for a, b in [(-1.5, -0.25), (1.5, -0.25), (1.5, 0.25), (-1.5, 0.25)]:
            p = 0.55 * n + a * u + b * n
            p[2] = 0.25 * a
            quad.append(tuple(p))
        objs.append(
            {"type": "mesh", "file": _quad_obj(tmp_path, f"s{k}.obj", [quad]), "material": f"m{k}"}
        )
        mats[f"m{k}"] = {
            "diffuse": [0.2 + 0.6 * (k == 0), 0.2 + 0.6 * (k == 1), 0.2 + 0.6 * (k == 2)],
            "twosided": True,
        }
    s = _scene(
        objs,
        mats,
        camera={"type": "perspective", "position": [0, 0, 8], "look_at": [0, 0, 0], "fov": 40},
        width=64,
        height=64,
        ambient=[0.2, 0.2, 0.2],
    )
    st = _assert_painter_equals_zbuffer(s)
    assert st["swaps"] > 0 and st["splits"] > 0
    # all three overlaps are visible: each stick is seen in front somewhere
    assert set(np.unique(render_raster(s).aovs["object"])) == {-1, 0, 1, 2}


def test05_painter_equals_zbuffer_on_a_closed_mesh_and_a_floor():
    objs = [
        {"type": "mesh", "file": ICO, "material": "m", "shading": "phong"},
        {
            "type": "rectangle",
            "material": "m",
            "transform": [{"scale": 4}, {"rotate_x": -90}, {"translate": [0, -1, 0]}],
        },
    ]
    s = _scene(
        objs, camera={"type": "perspective", "position": [0, 2, 5], "look_at": [0, 0, 0], "fov": 45}
    )
    _assert_painter_equals_zbuffer(s)


def test06_backface_culling_halves_a_closed_mesh_and_changes_no_pixel():
    objs = [
        {"type": "mesh", "file": ICO, "material": "m", "cull_backfaces": cull}
        for cull in (False, True)
    ]
    a = render_raster(_scene(objs[:1]))
    b = render_raster(_scene(objs[1:]))
    assert 0.35 < b.raster["culled"] / b.raster["triangles"] < 0.65
    assert b.raster["scan_converted"] == b.raster["triangles"] - b.raster["culled"]
    assert np.array_equal(a.film, b.film)


def test07_one_sided_back_faces_are_black_twosided_shaded_culled_invisible():
    rect = {"type": "rectangle", "material": "m", "transform": [{"rotate_y": 180}]}  # faces away
    for twosided, cull in ((False, False), (True, False), (False, True)):
        s = _scene(
            [dict(rect, cull_backfaces=cull)],
            {"m": {"diffuse": 0.5, "twosided": twosided}},
            background=[0.1, 0.1, 0.1],
        )
        r, t = render_raster(s), render(s)
        c = r.film.shape[0] // 2
        assert np.allclose(r.film[c, c, :8], t.film[c, c, :8], atol=1e-5)
        if cull:
            assert r.film[c, c, 3] == 0 and np.allclose(r.film[c, c, :3], 0.1)
        else:
            assert r.film[c, c, 3] == 1 and (r.film[c, c, 0] > 0) == twosided


def test08_flat_raster_equals_flat_traced_without_shadows():
    # one convex object, one point light: nothing can cast a shadow on it
    s = _scene(
        [{"type": "mesh", "file": ICO, "material": "p", "transform": [{"rotate_y": 20}]}],
        {"p": {"diffuse": [0.6, 0.3, 0.2], "specular": [0.4, 0.4, 0.4], "shininess": 30}},
        lights=[{"type": "point", "position": [-2, 3, 5], "intensity": [20, 20, 20]}],
        width=96,
        height=96,
        ambient=[0.05, 0.05, 0.05],
    )
    r, t = render_raster(s), render(s)
    m = _interior(r.aovs["object"]) & _interior(t.aovs["alpha"] > 0)
    # interior of each facet: the tracer's face ids are not in the film; normals stand in
    n = r.aovs["N"]
    flat = np.ones(m.shape, bool)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            flat &= np.all(np.abs(np.roll(n, (dy, dx), (0, 1)) - n) < 1e-9, axis=2)
    m &= flat
    assert m.sum() > 1000
    assert np.allclose(r.image[m], t.image[m], rtol=1e-4, atol=1e-5)


def test09_near_plane_clipping_matches_the_tracer():
    # a floor reaching far behind a low camera: its triangles cross the eye plane
    s = _scene(
        [{"type": "rectangle", "material": "m", "transform": [{"scale": 50}, {"rotate_x": -90}]}],
        {
            "m": {
                "diffuse": 0.5,
                "checker": {"colors": [[0.8, 0.8, 0.8], [0.2, 0.2, 0.2]], "scale": 20},
            }
        },
        camera={"type": "perspective", "position": [0, 0.5, 0], "look_at": [0, 0.3, -3], "fov": 60},
        width=64,
        height=48,
    )
    r, t = render_raster(s), render(s)
    assert r.raster["clipped"] > 0
    hit = (r.aovs["alpha"] > 0) & (t.aovs["alpha"] > 0)
    assert np.array_equal(r.aovs["alpha"] > 0, t.aovs["alpha"] > 0)
    assert np.allclose(r.aovs["Z"][hit], t.aovs["Z"][hit], rtol=1e-4)  # Embree: float32 t
    assert np.mean(np.abs(r.aovs["albedo"] - t.aovs["albedo"]).max(axis=2) < 1e-6) > 0.97


def test10_film_layout_and_zero_ray_counts():
    r = render_raster(
        _scene([{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}])
    )
    assert r.film.shape == (48, 48, 13) and r.film.dtype == np.float32
    assert r.rays == 0 and np.all(r.aovs["rays"] == 0) and np.all(r.aovs["depth"] == 0)


@pytest.mark.parametrize("shading", ["flat", "gouraud"])
def test11_flat_and_gouraud_spheres_are_tessellated_in_both_engines(shading):
    """``shading = "flat" | "gouraud"`` on a sphere is not ignored (issue: both engines
    used to render it exactly as Phong): the sphere becomes a UV sphere of ``segments``,
    its facets (flat) or interpolated vertex light (Gouraud) differ visibly from the exact
    Phong-shaded sphere, and the two engines agree on it where nothing can cast a shadow."""
    mats = {"p": {"diffuse": [0.6, 0.3, 0.2], "specular": [0.4, 0.4, 0.4], "shininess": 30}}
    lights = [{"type": "point", "position": [-2, 3, 5], "intensity": [20, 20, 20]}]

    def scene(**kw):
        o = {"type": "sphere", "radius": 1.2, "material": "p", **kw}
        return _scene([o], mats, lights=lights, width=96, height=96, ambient=[0.05] * 3)

    exact = render(scene())
    faceted = scene(shading=shading, segments=12)
    t, r = render(faceted), render_raster(faceted)
    hit = (exact.aovs["alpha"] > 0) & (t.aovs["alpha"] > 0)
    assert np.abs(t.image[hit] - exact.image[hit]).max() > 0.05
    m = _interior(r.aovs["object"]) & _interior(t.aovs["alpha"] > 0) & (t.aovs["alpha"] > 0)
    assert m.sum() > 1500
    # the same triangles and the same vertex light; Gouraud's interpolation is
    # perspective-correct in the tracer, screen-linear in the raster (its docstring)
    tol = 1e-5 if shading == "flat" else 0.02 * t.image[m].max()
    assert np.abs(r.image[m] - t.image[m]).max() < tol
    if shading == "flat":  # one normal per facet: at most the UV sphere's 120 faces
        assert len(np.unique(t.aovs["N"][m].round(5), axis=0)) <= 12 * (2 * 4 + 2)
    default = render(scene(shading=shading)).image  # 32 segments: closer to the exact sphere
    assert np.abs(default - exact.image).mean() < np.abs(t.image - exact.image).mean()


def test12_segments_on_an_exact_sphere_is_an_error():
    from raytrace.errors import SceneError

    with pytest.raises(SceneError, match=r"objects\[0\]\.segments: a Phong-shaded sphere"):
        _scene([{"type": "sphere", "radius": 1.0, "material": "m", "segments": 8}])
    with pytest.raises(SceneError, match=r"objects\[0\]\.segments"):
        _scene([{"type": "sphere", "material": "m", "shading": "flat", "segments": 2}])


def _ball_box_floor(segments, width=128, height=96):
    objs = [
        {"type": "sphere", "center": [0, 0.1, 0], "radius": 1.0, "material": "a",
         "shading": "flat", "segments": segments},
        {"type": "box", "material": "b",
         "transform": [{"scale": 0.7}, {"translate": [0.9, -0.3, 0.4]}]},
        {"type": "rectangle", "material": "c",
         "transform": [{"scale": 4}, {"rotate_x": -90}, {"translate": [0, -0.4, 0]}]},
    ]  # fmt: skip
    mats = {"a": {"diffuse": [0.8, 0.3, 0.2]}, "b": {"diffuse": [0.2, 0.5, 0.8]},
            "c": {"diffuse": 0.6, "twosided": True}}  # fmt: skip
    cam = {"type": "perspective", "position": [2.5, 2.0, 5.0], "look_at": [0, 0, 0], "fov": 40}
    return _scene(objs, mats, camera=cam, width=width, height=height, ambient=[0.1] * 3)


def test13_painter_equals_zbuffer_where_a_ball_pierces_a_box_and_a_floor():
    # issue 14's scene: interpenetrations along two curves, overlaps everywhere; and a
    # frame that cuts the floor (triangles reaching outside the image)
    st = _assert_painter_equals_zbuffer(_ball_box_floor(24))
    assert st["splits"] > 50 and st["swaps"] > st["splits"]
    assert sum(st["painter_tests"].values()) == st["painter_pairs"] > 0
    # every decided pair but the conflicts let S go first; each conflict made a swap or split
    assert st["painter_tests"][5] >= st["swaps"]


def test14_painter_log_paints_every_polygon_once_in_the_order_returned():
    from raytrace.integrators import painter as P

    r = render_raster(_ball_box_floor(8, 48, 36), visibility="painter", painter_log=10**6)
    st = r.raster
    log = st["painter_log"]
    assert len(log) == st["painter_events"]  # nothing left out at this size
    kinds = log[:, 0]
    painted = log[kinds == P.EV_PAINT, 1]
    assert len(painted) == len(set(painted.tolist())) == st["painted_polygons"]
    assert np.count_nonzero(kinds == P.EV_SWAP) == st["swaps"]
    splits = log[kinds == P.EV_SPLIT]
    assert len(splits) == st["splits"] and np.all(splits[:, 3] >= 1)
    # no polygon painted after it was split, none split after it was painted
    assert not set(splits[:, 1].tolist()) & set(painted.tolist())
    # a pair is logged with the test that decided it; a conflict is followed by its swap
    # or split before S is painted
    pairs = log[kinds == P.EV_PAIR]
    assert set(np.unique(pairs[:, 3]).tolist()) <= set(P.TEST_NAMES)
    objs = st["painter_objects"]
    assert len(objs) >= painted.max() + 1 and set(np.unique(objs).tolist()) == {0, 1, 2}
    for k in np.nonzero(kinds == P.EV_PAIR)[0]:
        if log[k, 3] == P.PAIR_CONFLICT:
            assert log[k + 1, 0] in (P.EV_SWAP, P.EV_SPLIT)


def test15_zbuffer_aov_is_the_projected_depth():
    # perspective (fov: z_prp = 0, view plane z_v = -1): 1 / h = -1 / z_v, the hit's
    # viewing-z from the tracer's distance Z along the pixel-centre ray
    s = _ball_box_floor(16, 64, 48)
    r, t = render_raster(s), render(s)
    zb = r.aovs["zbuffer"]
    cam = s.camera
    x0, x1, y0, y1 = cam.window
    W, H = s.render.width, s.render.height
    xs = x0 + (np.arange(W) + 0.5) / W * (x1 - x0)
    ys = y1 - (np.arange(H) + 0.5) / H * (y1 - y0)
    cos = 1.0 / np.sqrt(xs[None, :] ** 2 + ys[:, None] ** 2 + 1.0)
    m = _interior(r.aovs["object"]) & (r.aovs["alpha"] > 0) & (t.aovs["alpha"] > 0)
    assert m.mean() > 0.5
    expect = 1.0 / np.maximum(t.aovs["Z"] * cos, 1e-30)
    assert np.abs(zb[m] / expect[m] - 1).max() < 2e-3  # tessellated sphere: chord error
    assert np.all(zb[r.aovs["alpha"] == 0] == 0)
    # orthographic: z_v itself (the projection plane through look_at is z_v = 0, the ray
    # origins are at z_v = distance)
    o = replace(s, camera=load_scene(SCENES / "projections-orthographic.toml").camera)
    r, t = render_raster(o), render(o)
    m = _interior(r.aovs["object"]) & (r.aovs["alpha"] > 0) & (t.aovs["alpha"] > 0)
    assert m.mean() > 0.2
    zv = o.camera.distance - t.aovs["Z"][m]
    assert np.abs(r.aovs["zbuffer"][m] - zv).max() < 2e-3 * np.abs(zv).max()
    assert "zbuffer" not in render_raster(s, visibility="painter").aovs


def test16_negative_control_a_plain_depth_sort_is_caught(monkeypatch):
    # painting by mean depth alone, without the four tests and the splits, must not pass
    # the comparison that the real painter's passes
    import raytrace.integrators.raster as R
    from raytrace.integrators.screen import V_Q

    def naive(tri, src, width, height, stats, log=0):
        k = np.argsort(tri[:, :, V_Q].mean(axis=1), kind="stable")
        stats.update(swaps=0, splits=0)
        return tri[k], src[k], np.zeros((0, 4), np.int64)

    s = _ball_box_floor(24)
    monkeypatch.setattr(R, "painter_order", naive)
    a, b = render_raster(s), render_raster(s, visibility="painter")
    assert np.mean(a.aovs["object"] != b.aovs["object"]) > 0.001


def test17_painter_equals_zbuffer_with_a_floor_cut_by_the_near_plane(tmp_path):
    # test03's crossing rectangles standing on a floor that reaches behind the camera: the
    # near plane cuts the floor, leaving vertices ~1e9 pixels off screen at q ~ 1 / NEAR_CLIP,
    # which set the painter's tolerance (130 pixels) and depth scale (all visible depths
    # within 2e-5): no pair was tested, the rectangles painted in q_min order unsplit; and
    # the z-buffer's weights on those triangles lost the floor's Z (84 pixels off)
    objs = _crossing_rectangles(tmp_path)
    floor = [{"scale": 20}, {"rotate_x": -90}, {"translate": [0, -1.2, 0]}]
    objs.append({"type": "rectangle", "material": "f", "transform": floor})
    mats = {
        "m0": {"diffuse": [0.8, 0.2, 0.1], "twosided": True},
        "m1": {"diffuse": [0.1, 0.3, 0.8], "twosided": True},
        "f": {"diffuse": 0.5, "twosided": True},
    }
    cam = {"type": "perspective", "position": [0, -0.9, 6], "look_at": [0, -0.5, 0], "fov": 40}
    s = _scene(objs, mats, camera=cam, ambient=[0.2, 0.2, 0.2])
    st = _assert_painter_equals_zbuffer(s)
    assert st["clipped"] > 0 and st["guard_band_cut"] > 0
    assert st["painter_pairs"] > 0 and st["splits"] > 0
    r, t = render_raster(s), render(s)
    hit = (r.aovs["alpha"] > 0) & (t.aovs["alpha"] > 0)
    assert np.allclose(r.aovs["Z"][hit], t.aovs["Z"][hit], rtol=1e-4)  # Embree: float32 t


def _random_crossing_triangles(n):
    rng = np.random.default_rng(1)
    verts = [rng.normal(size=(3, 3)) * [1.5, 1, 1] + [0, 1, 0] for _ in range(n)]
    return scene_from_dict({
        "render": {"width": 16, "height": 12},
        "camera": {"position": [0, 1, 5], "look_at": [0, 0.5, 0], "fov": 40},
        "materials": {"m": {"diffuse": 0.7}},
        "lights": [{"type": "point", "position": [-3, 6, 5], "intensity": 60}],
        "objects": [{"type": "triangles", "material": "m",
                     "vertices": np.concatenate(verts).tolist(),
                     "indices": [[3 * i, 3 * i + 1, 3 * i + 2] for i in range(n)]}],
    }, "<crossing>")  # fmt: skip


def test_a_painter_order_that_does_not_settle_is_a_user_error_not_a_traceback(capsys):
    """80 random triangles crossing each other (sweep 10): the splits feed more splits and
    the painter's step budget runs out.  That was a RuntimeError traceback; it is now the
    one-line error that names the way out, and the z-buffer renders the scene.  20 of the
    same triangles settle (the control)."""
    from raytrace.errors import UserError

    with pytest.raises(UserError, match="use --visibility zbuffer for this scene"):
        render(_random_crossing_triangles(80), engine="raster", visibility="painter")
    z = render(_random_crossing_triangles(80), engine="raster", visibility="zbuffer")
    assert np.isfinite(z.image).all() and z.aovs["alpha"].any()
    small = _random_crossing_triangles(20)
    p = render(small, engine="raster", visibility="painter").image
    assert np.isfinite(p).all() and p.any()


_PAINTER_INTERRUPT_CHILD = r"""
import _thread, sys, threading, time
import numpy as np
from raytrace.renderer import render
from raytrace.scene import scene_from_dict

def soup(n):
    rng = np.random.default_rng(5)
    c = rng.uniform(-10, 10, (n, 1, 3))
    v = (c + rng.uniform(-0.3, 0.3, (n, 3, 3))).reshape(-1, 3)
    return scene_from_dict({
        "render": {"width": 64, "height": 64},
        "camera": {"position": [0, 0, 40], "look_at": [0, 0, 0], "fov": 40},
        "materials": {"m": {}},
        "objects": [{"type": "triangles", "material": "m", "vertices": v,
                     "indices": np.arange(3 * n).reshape(n, 3)}]}, "soup.toml")

from raytrace.integrators import painter

render(soup(500), engine="raster", visibility="painter")  # compiled or loaded
big = soup(400_000)  # its depth sort runs for minutes here
t = []
run_threads = painter.run_threads

def fire():
    t.append(time.perf_counter())
    _thread.interrupt_main()

def interrupt_once_sorting(jobs, halt=None, poll=None):  # 1 s into the (first) sort
    if not t:
        t.append(None)
        threading.Timer(1.0, fire).start()
    return run_threads(jobs, halt=halt, poll=poll)

painter.run_threads = interrupt_once_sorting
try:
    render(big, engine="raster", visibility="painter")
    print("finished")
except KeyboardInterrupt:
    print("interrupted", round(time.perf_counter() - t[-1], 3))
painter.run_threads = run_threads
a = render(soup(300), engine="raster", visibility="painter").image  # the process goes on
b = render(soup(300), engine="raster", visibility="painter").image
print("again", bool(np.array_equal(a, b) and np.isfinite(a).all()))
"""


def test_an_interrupt_stops_the_painters_depth_sort():
    """Sweep 11: the painter's depth sort ran in the main thread, so Ctrl-C and SIGTERM
    waited for it to end (SIGTERM 155 s late on a million triangles); it now runs on a
    worker thread and checks a halt flag every 1,024 steps.  The control is built in:
    the sort of 400,000 triangles runs far longer than the 2 s allowed."""
    import os
    import subprocess
    import sys

    from conftest import ROOT

    r = subprocess.run([sys.executable, "-c", _PAINTER_INTERRUPT_CHILD], capture_output=True,
                       text=True, cwd=ROOT, timeout=900, env=os.environ.copy())  # fmt: skip
    out = r.stdout.split()
    assert r.returncode == 0 and out[0] == "interrupted", (r.stdout, r.stderr[-2000:])
    assert float(out[1]) < 2.0, out  # seconds after the interrupt
    assert out[-2:] == ["again", "True"], out
