"""Ray-object hits through Embree, sidedness, culling, sampling, AOVs, every demo scene."""

import math

import numpy as np
import pytest
from conftest import SCENES

from raytrace import geometry
from raytrace.geometry import shapes
from raytrace.renderer import render
from raytrace.scene import load_scene, scene_from_dict


def _scene(objects, materials=None, camera=None, lights=None, **ro):
    return scene_from_dict(
        {
            "render": {"width": 16, "height": 16, "spp": 1, "jitter": False, **ro},
            "camera": camera
            or {
                "type": "orthographic",
                "position": [0, 0, 10],
                "look_at": [0, 0, 0],
                "view_height": 4.0,
            },
            "materials": materials or {"m": {"diffuse": 0.5}},
            "lights": lights
            or [{"type": "directional", "direction": [0, 0, -1], "irradiance": math.pi}],
            "objects": objects,
        },
        "t.toml",
    )


def test01_ray_sphere_distance_is_exact():
    s = _scene([{"type": "sphere", "center": [0.3, -0.2, 1.0], "radius": 1.5, "material": "m"}])
    z = render(s).aovs["Z"]
    # orthographic rays start at z = 10 and travel along -z
    h, w = z.shape
    xs = (np.arange(w) + 0.5) / w * 4 - 2
    ys = 2 - (np.arange(h) + 0.5) / h * 4
    X, Y = np.meshgrid(xs, ys)
    d2 = (X - 0.3) ** 2 + (Y + 0.2) ** 2
    inside = d2 < 1.5**2
    expected = 10 - (1.0 + np.sqrt(np.maximum(0, 1.5**2 - d2)))
    assert np.allclose(z[inside], expected[inside], rtol=1e-6)
    assert np.all(z[~inside] == 0)


def test02_ray_mesh_hits_a_box_face():
    s = _scene([{"type": "box", "material": "m", "transform": [{"scale": 0.5}, {"rotate_z": 10}]}])
    res = render(s)
    assert np.allclose(res.aovs["Z"][8, 8], 9.5, rtol=1e-6)
    assert np.allclose(res.aovs["N"][8, 8], [0, 0, 1], atol=1e-6)
    # lit head-on by E = pi: radiance k_d = 0.5
    assert np.allclose(res.image[8, 8], 0.5, rtol=1e-6)


def test03_canonical_shapes_face_outward():
    for name, fn in [
        ("rectangle", shapes.rectangle),
        ("box", shapes.box),
        ("disk", shapes.disk),
        ("cylinder", shapes.cylinder),
    ]:
        v, f, uv = fn()
        p0, p1, p2 = (v[f[:, k]] for k in range(3))
        n = np.cross(p1 - p0, p2 - p0)
        c = (p0 + p1 + p2) / 3
        if name in ("rectangle", "disk"):
            assert np.all(n[:, 2] > 0), name
        elif name == "box":
            assert np.all(np.einsum("ij,ij->i", n, c) > 0), name
        else:
            assert np.all(np.einsum("ij,ij->i", n[:, :2], c[:, :2]) > 0), name
        assert uv.shape == (len(v), 2)


def test04_vertex_normals_are_the_normalised_sum_of_face_normals():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2]])  # three faces around vertex 0
    n = geometry.vertex_normals(v, f)
    assert np.allclose(n[0], -np.ones(3) / math.sqrt(3))
    assert np.all(np.isfinite(n))


def test04a_small_meshes_face_normals_from_numpy_bit_for_bit():
    """Meshes of up to NUMPY_FACES triangles get their face normals from numpy (a fresh
    process skips the kernel's 3 - 4 ms load): the same bits as the kernel, from tiny to
    huge coordinates, degenerate faces given the caller's normal."""
    from raytrace.geometry import normals as N

    rng = np.random.default_rng(1)
    m = N.NUMPY_FACES
    for scale in (1e-300, 1e-3, 1.0, 1e5, 1e150):
        v = rng.normal(size=(500, 3)) * scale
        f = rng.integers(0, 500, (m + 1, 3))
        f[:10, 1] = f[:10, 0]  # degenerate
        kernel = N.face_normals(v, f, 0.5, (0.0, 0.0, 1.0))  # one too many for numpy
        fast = N.face_normals(v, f[:m], 0.5, (0.0, 0.0, 1.0))
        assert all(np.array_equal(a[:m], b) for a, b in zip(kernel, fast)), scale
        assert np.array_equal(fast[0][:10], np.tile([0.0, 0.0, 1.0], (10, 1)))


def _numpy_vertex_normals(v, f):
    """The numpy transcription the kernels of raytrace.geometry.normals replaced: face
    normals by np.cross, positions merged to 9 decimals by a lexsort, sums by bincount."""
    big = float(np.max(np.abs(v)))
    unit = 2.0 ** -np.frexp(big)[1] if big > 0 else 1.0
    p0, p1, p2 = (v[f[:, k]] * unit for k in range(3))
    fn = np.cross(p1 - p0, p2 - p0)
    length_fn = np.linalg.norm(fn, axis=1, keepdims=True)
    fn = np.divide(fn, length_fn, out=np.zeros_like(fn), where=length_fn > 0)
    r = np.round(v, 9) + 0.0
    order = np.lexsort((r[:, 2], r[:, 1], r[:, 0]))
    rs = r[order]
    new = np.r_[True, np.any(rs[1:] != rs[:-1], axis=1)]
    key = np.empty(len(v), np.int64)
    key[order] = np.cumsum(new) - 1
    acc = np.zeros((int(new.sum()), 3))
    for k in range(3):
        for c in range(3):
            acc[:, c] += np.bincount(key[f[:, k]], weights=fn[:, c], minlength=len(acc))
    n = acc[key]
    length = np.sqrt(np.einsum("ij,ij->i", n, n))
    return n / np.where(length <= 1e-12, 1.0, length)[:, None], length <= 1e-12, key


def test04b_vertex_normals_kernels_equal_numpy_bit_for_bit_and_merge_to_9_decimals():
    rng = np.random.default_rng(7)
    base = np.round(rng.normal(size=(400, 3)) * 50.0, 6)  # far from 9-decimal rounding ties
    # each position three times: exactly, 1e-11 off (merged at 9 decimals), 1e-6 off (not)
    v = np.concatenate([base, base + 1e-11, base + 1e-6])
    v[0] = [-0.0, 0.0, 0.0]
    v[400] = [0.0, -0.0, 0.0]  # -0.0 and 0.0 are one position
    f = rng.integers(0, len(v), size=(3000, 3))
    f[:20, 2] = f[:20, 1]  # degenerate faces
    key, n_keys = geometry.normals.position_keys(v)
    assert n_keys == 800
    assert np.array_equal(key[:400], key[400:800]) and len(set(key[800:]) & set(key[:400])) == 0
    want, bad, want_key = _numpy_vertex_normals(v, f)
    got = geometry.vertex_normals(v, f)  # numpy (geometry.normals.NUMPY_FACES)
    assert np.array_equal(got[~bad], want[~bad])  # the same bits
    # the kernels (a mesh past NUMPY_FACES: the same faces and zero-area ones, which add
    # nothing): the same bits again
    pad = np.zeros((geometry.normals.NUMPY_FACES, 3), np.int64)
    assert np.array_equal(geometry.vertex_normals(v, np.concatenate([f, pad]))[~bad], got[~bad])
    assert np.array_equal(key[:, None] == key[None, :], want_key[:, None] == want_key[None, :])
    assert np.all(np.isfinite(got)) and np.allclose(np.linalg.norm(got, axis=1), 1.0)


def test04c_is_closed_agrees_with_the_edge_definition():
    def by_edges(f):  # the definition, directly
        e = [(int(a), int(b)) for t in f for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))]
        return len(set(e)) == len(e) and all((b, a) in set(e) for a, b in e)

    import trimesh

    ico = trimesh.creation.icosphere(2)
    v, box = ico.vertices, np.asarray(ico.faces)  # closed, shared vertices
    cases = {
        "split box": shapes.box()[1],  # a vertex per face corner: not closed by index
        "box": box,
        "open": box[1:],
        "one face flipped": np.vstack([box[:1, ::-1], box[1:]]),
        "a face twice": np.vstack([box, box[:1]]),
        "two boxes": np.vstack([box, box + len(v)]),
        "rectangle": shapes.rectangle()[1],
    }
    got = {k: geometry.is_closed(f) for k, f in cases.items()}
    assert got == {k: by_edges(f) for k, f in cases.items()}
    assert got["box"] and got["two boxes"] and not got["open"] and not got["one face flipped"]
    assert not got["split box"] and not got["a face twice"]


def test04d_a_build_makes_each_canonical_shape_once_and_places_each_copy(monkeypatch):
    calls = []

    def counted(kind):
        made = geometry.TESSELLATORS[kind]
        return lambda o: calls.append(kind) or made(o)

    for kind in geometry.CANONICAL:
        monkeypatch.setitem(geometry.TESSELLATORS, kind, counted(kind))
    objs = [
        {"type": "box", "material": "m", "transform": [{"scale": 0.2}, {"translate": [x, 0, 0]}]}
        for x in (-1.0, 0.0, 1.0)
    ] + [
        {"type": "disk", "material": "m", "segments": s, "transform": [{"translate": [0, y, 0]}]}
        for s, y in ((16, 1.0), (16, -1.0), (32, 0.5))
    ]
    g = geometry.build(_scene(objs))
    assert sorted(calls) == ["box", "disk", "disk"]  # one box, one disk per segment count
    v1, f1, _ = shapes.box()
    for i, x in enumerate((-1.0, 0.0, 1.0)):  # each box its own placed copy
        m = g.meshes[i]
        np.testing.assert_array_equal(m.faces, f1)
        np.testing.assert_allclose(m.vertices, 0.2 * v1 + [x, 0, 0], atol=1e-15)
    g.meshes[0].vertices[:] = 0.0  # a copy: the next box and the next build keep theirs
    assert np.abs(g.meshes[1].vertices).max() > 0
    assert len(geometry.build(_scene(objs)).meshes[4].faces) == 16
    assert sorted(calls) == ["box"] * 2 + ["disk"] * 4  # made again by the next build


@pytest.mark.parametrize("radius", [1000.0, 1e5])
def test04e_a_big_ground_sphere_has_no_shadow_acne(radius):
    """Sweep 14: a ground sphere of radius 1000 under a point light was mostly speckled
    (253 of 6,144 ground pixels ambient only): Embree's float32 sphere test errs on a
    ray leaving it by ~1e-7 of the radius, and the ray offset grew only with the point's
    distance from the origin.  Every ground pixel here sees the light; the control, a
    small sphere between the light and the ground, must darken some."""
    ground = {"type": "sphere", "material": "m", "center": [0, -radius, 0], "radius": radius}
    blocker = {"type": "sphere", "material": "m", "center": [0.4, 2.0, -1.0], "radius": 0.8}
    sc = {
        "render": {"width": 48, "height": 32, "spp": 1, "jitter": False},
        "camera": {"type": "perspective", "position": [0, 1, 5], "look_at": [0, 0, 0],
                   "fov": 40},
        "materials": {"m": {"diffuse": 0.8}},
        "lights": [{"type": "point", "position": [3, 10, 3], "intensity": 100}],
    }  # fmt: skip
    for objects, lit in (([ground], True), ([ground, blocker], False)):
        res = render(scene_from_dict({**sc, "objects": objects}, "t.toml"))
        hit = res.aovs["alpha"] > 0
        lum = res.image.sum(axis=2)
        floor = hit & (res.aovs["N"][..., 1] > 0.99)  # the ground, not the blocker
        assert floor.sum() > 200
        assert bool((lum[floor] > 0).all()) == lit, int((lum[floor] == 0).sum())


@pytest.mark.parametrize("radius", [1e4, 1e5])
def test04f_a_small_ball_on_a_big_ground_sphere_keeps_its_contact_shadow(radius):
    """A ball of radius 0.05 resting on a ground sphere of radius 1e5 cast no shadow at
    all (0 of 562 pixels): the ground's shadow rays left from 1e-6 of its radius, 0.1
    units, above the ball.  They leave from the scene's offset now, past the ground's own
    float32 hits only.  The ground pixels in shadow must be exactly those under a flat,
    small ground rectangle (the control: a ground with no float32 trouble), and without
    the ball none may be (acne)."""
    rs = 0.05
    ball = {"type": "sphere", "material": "m", "center": [0, rs, 0], "radius": rs}
    sphere = {"type": "sphere", "material": "m", "center": [0, -radius, 0], "radius": radius}
    flat = {"type": "rectangle", "material": "m", "transform": [{"scale": 10}, {"rotate_x": -90}]}
    sc = {
        "render": {"width": 64, "height": 64, "spp": 1, "jitter": False},
        "camera": {"type": "orthographic", "position": [0, 10 * rs, 1e-4], "look_at": [0, 0, 0],
                   "view_height": 4 * rs},
        "materials": {"m": {"diffuse": 0.8}},
        "lights": [{"type": "point", "position": [700 * rs, 700 * rs, 0],
                    "intensity": 2e6 * rs**2}],
    }  # fmt: skip
    dark = {}
    for name, objects in (("sphere", [sphere, ball]), ("flat", [flat, ball]), ("bare", [sphere])):
        res = render(scene_from_dict({**sc, "objects": objects}, "t.toml"))
        ground = np.abs(res.aovs["Z"] - 10 * rs) < 1e-3 * rs  # not the ball (nearer)
        assert ground.sum() > 1000
        dark[name] = ground & (res.image.sum(axis=2) == 0)
    assert dark["flat"].sum() > 400  # the ball's shadow, beside it
    assert np.array_equal(dark["sphere"], dark["flat"]), int(dark["sphere"].sum())
    assert not dark["bare"].any()


@pytest.mark.parametrize("half", [95, 500])
def test04g_a_small_ball_on_a_long_cylinder_keeps_its_contact_shadow(tmp_path, half):
    """The same on an NFF cylinder 190 units long, an exact cone whose offset share is
    its size (2e-3 units): its shadow rays leave from the scene's offset, and every hit
    on the cylinder itself is skipped, as a ray that leaves its side outwards cannot meet
    it again.  And on one 1,000 long (0.01 units), which is tessellated since sweep 16
    (axis over 200 radii: Embree's float32 cone lost 136 camera rays of 4,096 at length
    10,000).  The shadow must be the one on a cylinder 4 units long, and without the ball
    nothing on the long one may be dark: a first try that skipped only the cylinder's
    hits near the surface left 20 % of it speckled (Embree's float32 cone test found it
    again 0.013 units up)."""
    from raytrace import geometry

    dark = {}
    for name, h, ball in (("long", half, True), ("short", 2, True), ("bare", half, False)):
        path = tmp_path / f"{name}.nff"
        path.write_text(
            "v\nfrom 0 1.5 0.001\nat 0 1 0\nup 0 0 -1\nangle 30\nhither 0.001\n"
            "resolution 48 48\nb 0 0 0\nl 35 36 0\nf 0.8 0.8 0.8 1 0 0 0 1\n"
            f"c {-h} 0 0 1 {h} 0 0 1\n" + ("s 0 1.05 0 0.05\n" if ball else "")
        )
        sc = load_scene(path)
        kind = geometry.build(sc).kind[0]
        assert kind == (geometry.KIND_CONE if 2 * h <= 200 else geometry.KIND_MESH)
        res = render(sc, spp=1)
        rod = (res.aovs["alpha"] > 0) & (res.aovs["N"][..., 1] > 0.9)
        rod &= res.aovs["Z"] > 0.47  # the ball's top is nearer
        assert rod.sum() > 1000
        ambient = 0.8 * sc.render.ambient[0] * 3  # the three channels, no light
        dark[name] = rod & (res.image.sum(axis=2) < ambient * 1.001)
    assert dark["short"].sum() > 100
    # Pixels may differ only on the shadow's rim: Embree's float32 hits on an exact long
    # cylinder are off along its axis (up to 5e-4 units at length 1,000; there is no
    # float64 root for cones), the tessellated one's by its chords (1e-3 of the radius)
    short = np.pad(dark["short"], 1, mode="edge")
    for y, x in zip(*np.nonzero(dark["long"] != dark["short"])):
        around = short[y : y + 3, x : x + 3]
        assert around.any() and not around.all(), (x, y)
    assert not dark["bare"].any(), int(dark["bare"].sum())


def test04h_a_mirror_ground_sphere_reflects_what_rests_on_it():
    """A mirror ground sphere of radius 1e5 left the lowest 0.1 units out of its
    reflections (the offset of 1e-6 of its radius): a red ball of radius 0.05 resting on
    it was hardly reflected.  Its mirror rays leave from the scene's offset and skip the
    sphere's own hits, as its shadow rays do, and its hits are found again in float64
    (Embree's float32 ones, 1.6e-3 off along the ray here, moved 30 edge pixels).  Every
    pixel must be the one over a flat, small mirror."""
    rs = 0.05
    ball = {"type": "sphere", "material": "red", "center": [0, rs, 0], "radius": rs}
    big = {"type": "sphere", "material": "mirror", "center": [0, -1e5, 0], "radius": 1e5}
    flat = {"type": "rectangle", "material": "mirror",
            "transform": [{"scale": 10}, {"rotate_x": -90}]}  # fmt: skip
    sc = {
        "render": {"width": 64, "height": 64, "spp": 1, "jitter": False,
                   "background": [0.2, 0.3, 0.9]},
        "camera": {"type": "perspective", "position": [0, 2 * rs, 8 * rs],
                   "look_at": [0, 0.5 * rs, 0], "fov": 40},
        "materials": {"red": {"diffuse": [0.9, 0.1, 0.1]},
                      "mirror": {"diffuse": 0.0, "mirror": 0.8}},
        "lights": [{"type": "point", "position": [0, 700 * rs, 700 * rs],
                    "intensity": 2e6 * rs**2}],
    }  # fmt: skip
    big_img = render(scene_from_dict({**sc, "objects": [big, ball]}, "t.toml")).image
    flat_img = render(scene_from_dict({**sc, "objects": [flat, ball]}, "t.toml")).image
    # (the shadow rays' change alone: 348 pixels off by more than 0.05, up to 0.72)
    worst = float(np.abs(big_img - flat_img).max())
    assert worst < 1e-3, worst


@pytest.mark.parametrize("radius", [1e7, 1e12])
def test04i_a_huge_ground_sphere_renders_as_a_flat_ground(radius):
    """Sweep 16: ground spheres of radius 1e7 and more came out half black (1,822 of 4,096
    pixels off a flat ground's picture, by up to 0.66): Embree's float32 near root fell
    below 0, and it gave the sphere's far side, a back face 1.5e6 units away.  From an
    origin outside a large sphere the float64 near root is the hit.  Every pixel must be
    the flat ground's (the control, whose picture has the ball, its shadow and a lit
    floor)."""
    ball = {"type": "sphere", "material": "m", "center": [0, 0.05, 0], "radius": 0.05}
    big = {"type": "sphere", "material": "m", "center": [0, -radius, 0], "radius": radius}
    flat = {"type": "rectangle", "material": "m", "transform": [{"scale": 10}, {"rotate_x": -90}]}
    sc = {
        "render": {"width": 64, "height": 64, "spp": 1, "jitter": False},
        "camera": {"type": "perspective", "position": [0, 0.3, 0.6], "look_at": [0, 0.03, 0],
                   "fov": 40},
        "materials": {"m": {"diffuse": 0.8}},
        "lights": [{"type": "point", "position": [2, 3, 1], "intensity": 40}],
    }  # fmt: skip
    flat_img = render(scene_from_dict({**sc, "objects": [flat, ball]}, "t.toml")).image
    big_img = render(scene_from_dict({**sc, "objects": [big, ball]}, "t.toml")).image
    lum = flat_img.sum(axis=2)
    assert (lum == 0).sum() > 20 and (lum > 0.5).sum() > 2000  # shadow and lit floor
    worst = float(np.abs(big_img - flat_img).max())
    assert worst < 1e-3, worst


@pytest.mark.parametrize("mirror", [False, True], ids=["diffuse", "mirror"])
def test04j_a_ball_inside_a_huge_dome_keeps_its_shadow_and_reflection(mirror):
    """Sweep 16 F2: a ball on the inside floor of a sphere of radius 1e5 (a dome) lost its
    shadow (47 of 4,096 pixels off a flat ground's picture by up to 0.59) and, on a mirror
    floor, its reflection (82 pixels by up to 0.41): rays seen from inside a large sphere
    left it at an offset of 1 unit, its radius' share.  They now leave at the scene's
    offset and meet the sphere only at the far end of their chord, found in float64.
    Every pixel must be the flat ground's; with the light outside the dome, none is lit
    (the chord's far end shadows every point).  At radius 1e6 Embree's float32 sphere
    test is off by about 0.06 units, the ball's size, and a few pixels differ (listed in
    docs/benchmarks.md)."""
    mat = {"diffuse": 0.3, "mirror": 0.6} if mirror else {"diffuse": 0.8}
    mat["twosided"] = True
    radius = 1e5
    ball = {"type": "sphere", "material": "b", "center": [0, 0.05, 0], "radius": 0.05}
    dome = {"type": "sphere", "material": "m", "center": [0, radius, 0], "radius": radius}
    flat = {"type": "rectangle", "material": "m", "transform": [{"scale": 10}, {"rotate_x": -90}]}
    sc = {
        "render": {"width": 64, "height": 64, "spp": 1, "jitter": False},
        "camera": {"type": "perspective", "position": [0, 0.3, 0.6], "look_at": [0, 0.03, 0],
                   "fov": 40},
        "materials": {"m": mat, "b": {"diffuse": 0.8}},
        "lights": [{"type": "point", "position": [2, 3, 1], "intensity": 40}],
    }  # fmt: skip
    flat_res = render(scene_from_dict({**sc, "objects": [flat, ball]}, "t.toml"))
    dome_res = render(scene_from_dict({**sc, "objects": [dome, ball]}, "t.toml"))
    lum = flat_res.image.sum(axis=2)
    assert (lum == 0).sum() > 20 and (lum > 0.2).sum() > 2000  # shadow and lit floor
    if mirror:
        assert flat_res.counts["reflection"] > 3000
    worst = float(np.abs(dome_res.image - flat_res.image).max())
    assert worst < 1e-3, worst
    outside = [{"type": "point", "position": [2, 3 * radius, 1], "intensity": 1e9}]
    dark = render(scene_from_dict({**sc, "lights": outside, "objects": [dome, ball]}, "t.toml"))
    assert dark.image.max() == 0.0


def test05_one_sided_back_faces_are_black_twosided_are_shaded():
    flipped = {"type": "rectangle", "material": "m", "transform": [{"rotate_x": 180}]}
    one = render(_scene([flipped]))
    two = render(
        _scene(
            [flipped],
            materials={"m": {"diffuse": 0.5, "twosided": True}},
            lights=[{"type": "directional", "direction": [0, 0, -1], "irradiance": math.pi}],
        )
    )
    assert np.all(one.image[8, 8] == 0) and one.aovs["alpha"][8, 8] == 1
    assert np.allclose(two.image[8, 8], 0.5, rtol=1e-6)


def test06_cull_backfaces_lets_rays_through():
    back = {
        "type": "rectangle",
        "material": "m",
        "transform": [{"rotate_x": 180}, {"translate": [0, 0, 1]}],
        "cull_backfaces": True,
    }
    front = {"type": "rectangle", "material": "m"}
    res = render(_scene([back, front]))
    assert np.isclose(res.aovs["Z"][8, 8], 10.0, rtol=1e-6)  # the culled face at z = 1 is skipped
    # the shadow ray towards the light meets the culled face from its front: it still shadows
    assert np.all(res.image[8, 8] == 0)
    res_nocull = render(_scene([{**back, "cull_backfaces": False}, front]))
    assert np.isclose(res_nocull.aovs["Z"][8, 8], 9.0, rtol=1e-6)


def test07_deterministic_for_a_seed_and_stratified():
    s = load_scene(SCENES / "whitted.toml")
    a = render(s, width=48, height=48, spp=4).image
    b = render(s, width=48, height=48, spp=4).image
    assert np.array_equal(a, b)
    from dataclasses import replace

    c = render(replace(s, render=replace(s.render, seed=99)), width=48, height=48, spp=4).image
    assert not np.array_equal(a, c)


def test08_glass_refracts_and_mirror_reflects():
    s = load_scene(SCENES / "whitted.toml")
    res = render(s, width=64, height=64, spp=1)
    c = res.counts
    assert c["camera"] == 64 * 64
    assert c["reflection"] > 0 and c["refraction"] > 0 and c["shadow"] > 0
    assert res.aovs["depth"].max() >= 3


@pytest.mark.parametrize(
    "path", sorted([*SCENES.glob("*.toml"), *SCENES.glob("*.nff")]), ids=lambda p: p.stem
)
def test09_every_scene_renders_finite(path):
    res = render(load_scene(path), width=40, height=30, spp=1)
    assert np.all(np.isfinite(res.film))
    assert res.image.shape == (30, 40, 3) and res.image.dtype == np.float32
    assert res.image.max() > 0


def test10_public_api_returns_the_image_array():
    import raytrace

    img = raytrace.render(SCENES / "whitted.toml", width=20, height=10, spp=1)
    assert isinstance(img, np.ndarray) and img.shape == (10, 20, 3) and img.dtype == np.float32
    assert img.aovs["Z"].shape == (10, 20) and img.aovs["N"].shape == (10, 20, 3)
    assert img.result.counts["camera"] == 200
    data = {
        "camera": {
            "type": "orthographic",
            "position": [0, 0, 5],
            "look_at": [0, 0, 0],
            "view_height": 2,
        },
        "render": {"width": 4, "height": 4, "spp": 1, "background": [0.25, 0.5, 1.0]},
    }
    assert np.allclose(raytrace.render(data), [0.25, 0.5, 1.0])


@pytest.mark.parametrize("spp", [4, 1, 3])
def test11_kernel_variants_and_thread_dealing_change_nothing_but_speed(spp):
    """The recording and profiling kernels (compiled variants) trace the same rays and make
    the same film as a plain render, and dealing rows to one thread or two gives the same
    film, so no row is lost or rendered twice.  spp 4, 1, 3: camera packets of 2x2, 4x4
    and 1x1 pixels, bands of 2, 4 and 1 rows (70 rows: a short last band at 1 spp)."""
    import numba

    s = load_scene(SCENES / "whitted.toml")
    kw = dict(width=38, height=70, spp=spp)  # 70 rows: two kernel calls, an odd last chunk
    plain = render(s, **kw)
    rec = render(s, record=plain.rays_per_row, **kw)
    prof = render(s, profile=True, **kw)
    assert plain.counts["camera"] == 38 * 70 * spp
    assert np.all(plain.aovs["rays"] >= spp)  # every pixel of every row traced its camera rays
    assert np.array_equal(plain.film, rec.film) and np.array_equal(plain.film, prof.film)
    assert len(rec.rays_traced) == plain.rays  # every ray recorded, once
    assert int(prof.depth_counts[:, :4].sum()) == plain.rays
    n = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = render(s, **kw)
    finally:
        numba.set_num_threads(n)
    assert np.array_equal(plain.film, one.film)
    assert plain.counts == one.counts


@pytest.mark.parametrize(
    "name, spp, depth",
    [
        ("whitted.toml", 4, None),
        ("cornell.toml", 1, None),
        ("spd/gears-s1.nff", 3, None),
        ("spd/balls-s1.nff", 16, None),
        ("whitted.toml", 16, 12),
        ("mirror box", 16, 12),
    ],
)
def test11b_shadow_packets_change_nothing_but_speed(name, spp, depth, monkeypatch):
    """With V_DEFER every hit's shadow rays wait in a queue per light and go to Embree in
    coherent packets: the same rays (counted, recorded as kinds 5 and 6 and replayed) and
    the same film as tracing them one by one, with 1, 3 and 5 lights, 1 - 16 spp, a
    width (37) whose pixels do not fill the 256-sample chunks evenly, and 12-deep trees
    (a box of mirrors: every ray bounces 12 times, with a shadow ray at each hit, so the
    queue fills and is emptied many times per chunk)."""
    from raytrace.integrators import whitted as W

    if name == "mirror box":  # every ray bounces max_depth times: 12 deep shadow rays each
        data = {
            "camera": {"position": [0.2, 0.1, 0.5], "look_at": [0, 0, -1], "fov": 60},
            "materials": {"m": {"diffuse": [0.3] * 3, "mirror": 0.7, "twosided": True}},
            "lights": [{"type": "point", "position": [-0.3, 0.4, 0.2], "intensity": [1.0] * 3}],
            "objects": [{"type": "box", "material": "m", "transform": [{"scale": 2.0}]}],
        }
        s = scene_from_dict(data, "box.toml")
    else:
        s = load_scene(SCENES / name)
    kw = dict(width=37, height=26, spp=spp)
    if depth is not None:
        kw["max_depth"] = depth
    packed = render(s, **kw)
    rec = render(s, record=packed.rays_per_row, **kw).rays_traced
    kinds = set(np.unique(rec[:, 7]).tolist())
    assert 5.0 in kinds and len(rec) == packed.rays  # deferred, every ray recorded once
    # packets alternate kinds 5 and 6: the record cuts into runs of at most 16, the
    # renderer's packets, and a light's last packet may be short
    pk = np.where(rec[:, 7] >= 5, rec[:, 7], 0.0)
    edges = np.flatnonzero(np.diff(np.concatenate([[0.0], pk, [0.0]])))
    runs = np.diff(edges)[pk[edges[:-1]] > 0]
    assert runs.max() <= 16 and runs.sum() == np.count_nonzero(pk)
    monkeypatch.setattr(W, "defers", lambda *a: False)
    single = render(s, **kw)
    rec1 = render(s, record=single.rays_per_row, **kw).rays_traced
    assert set(np.unique(rec1[:, 7]).tolist()) <= {0.0, 3.0, 7.0, 8.0, 9.0, 10.0}
    assert packed.counts == single.counts
    assert np.array_equal(packed.aovs["rays"], single.aovs["rays"])
    # the sum over lights comes in another order: equal to float32 rounding
    assert np.allclose(packed.film, single.film, rtol=1e-6, atol=1e-7)
    # the shadow rays themselves: the same segments, in another order
    sh, sh1 = rec[np.isin(rec[:, 7], (3, 5, 6))], rec1[rec1[:, 7] == 3]
    key, key1 = np.lexsort(sh[:, :7].T), np.lexsort(sh1[:, :7].T)
    assert len(sh) == len(sh1) > 0 and np.array_equal(sh[key, :7], sh1[key1, :7])


def test11c_many_lights_and_culling_trace_shadow_rays_one_by_one():
    """Beyond MAX_DEFER_LIGHTS lights, or with back-face culling the queue does not apply
    (W.defers); such scenes render as before."""
    from raytrace.integrators import whitted as W

    assert W.defers(1, False) and W.defers(W.MAX_DEFER_LIGHTS, False)
    assert not W.defers(W.MAX_DEFER_LIGHTS + 1, False)
    assert not W.defers(1, True) and not W.defers(0, False)
    lights = [{"type": "point", "position": [0.3 * k - 2.5, 2.0, 1.0], "intensity": [0.5] * 3}
              for k in range(W.MAX_DEFER_LIGHTS + 1)]  # fmt: skip
    data = {
        "render": {"width": 24, "height": 16, "spp": 2},
        "camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "fov": 40},
        "materials": {"m": {"diffuse": [0.6, 0.6, 0.6]}},
        "lights": lights,
        "objects": [{"type": "sphere", "radius": 1.0, "material": "m"}],
    }
    many = render(scene_from_dict(data, "many.toml"))
    few = render(scene_from_dict(dict(data, lights=lights[:4]), "few.toml"))
    assert many.counts["shadow"] > few.counts["shadow"] > 0
    assert np.all(np.isfinite(many.film)) and many.image.mean() > few.image.mean()


def test_prepared_of_another_frame_is_refused():
    """A Prepared of the path-less scene would render its geometry at the wrong place for
    an animated scene (render takes frame 0): refused, while the prepared frame 0 works."""
    from raytrace.renderer import Prepared
    from raytrace.scene.settings import with_settings

    scene = load_scene(SCENES / "animation.toml")
    with pytest.raises(ValueError, match="another animation frame"):
        render(scene, width=16, height=12, spp=1, prepared=Prepared(scene))
    framed = with_settings(scene)
    res = render(scene, width=16, height=12, spp=1, prepared=Prepared(framed))
    assert np.array_equal(res.film, render(scene, width=16, height=12, spp=1).film)


def test_eye_hits_are_counted_by_the_kernel_also_with_adaptive_sampling():
    """``eye_hits`` (the SPD statistics' eye_hit_rays) counts camera rays that hit: all
    of them inside a sphere, none with the sphere behind the camera, and with adaptive
    sampling's variable ray count per pixel (the coverage times spp was no count)."""
    from raytrace.scene.model import Adaptive

    def scene(z):
        return scene_from_dict({
            "render": {"width": 24, "height": 16, "spp": 4},
            "camera": {"position": [0, 0, 0], "look_at": [0, 0, -1], "fov": 60},
            "materials": {"m": {"diffuse": [0.5] * 3, "twosided": True}},
            "objects": [{"type": "sphere", "radius": 3.0, "center": [0, 0, z],
                         "material": "m"}],
        }, "eye.toml")  # fmt: skip

    for kw in ({}, {"adaptive": Adaptive(0.01, 2)}):
        inside, behind = render(scene(0.0), **kw), render(scene(10.0), **kw)
        assert inside.eye_hits == inside.counts["camera"] > 0, kw
        assert behind.eye_hits == 0 and behind.counts["camera"] > 0, kw
    part = render(load_scene(SCENES / "whitted.toml"), width=32, height=24, spp=1)
    assert 0 < part.eye_hits < part.counts["camera"]
    assert part.eye_hits == int(np.count_nonzero(part.aovs["alpha"] > 0))  # 1 spp


def _exploding_scene(max_depth, **glass):
    return scene_from_dict({
        "render": {"width": 6, "height": 4, "spp": 1, "max_depth": max_depth},
        "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "fov": 30},
        "materials": {"g": {"transmission": 1, "mirror": 1, **glass}},
        "lights": [{"type": "point", "position": [2, 3, 4], "intensity": 10}],
        "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "g"},
                    {"type": "sphere", "center": [0, 0, 0], "radius": 0.7, "material": "g"}],
    }, "<exploding>")  # fmt: skip


def test_the_tree_bound_counts_the_unpruned_nodes():
    """tree_rays_bound against every path of the tree enumerated (weights multiply along a
    path; a node is traced while its weight is at or above the cutoff)."""
    from itertools import product

    from raytrace.renderer import tree_rays_bound

    for kr, kt, depth, cutoff in [(1, 1, 6, 1e-4), (0.5, 0.5, 12, 1e-3), (0.9, 0.3, 10, 1e-2),
                                  (0.7, 0.0, 8, 1e-4), (1, 1, 5, None)]:  # fmt: skip
        n = 0
        for d in range(depth + 1):
            for path in product((kr, kt), repeat=d):
                w = math.prod(path)
                n += w > 0 and (cutoff is None or d == 0 or w >= cutoff)
        assert tree_rays_bound(kr, kt, depth, cutoff) == n, (kr, kt, depth, cutoff)


def test_a_tree_that_doubles_at_every_hit_is_warned_about(capsys):
    """Mirror and transmission 1 without Fresnel: 2^max_depth rays a camera ray, which no
    cutoff prunes (a sweep's legal scene ran for 10 minutes): one warning line.  Fresnel's
    split, or a shallow tree, says nothing (the controls)."""
    from raytrace.renderer import warn_exploding_trees

    warn_exploding_trees(_exploding_scene(64), 64, True)
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "materials.g: warning: mirror 1 and transmission 1" in err[0]
    assert "3.7e+19 rays a camera ray at max_depth 64" in err[0]
    for scene, depth in ((_exploding_scene(64, fresnel=True), 64), (_exploding_scene(8), 8)):
        warn_exploding_trees(scene, depth, True)
        assert capsys.readouterr().err == ""
    for path in sorted(SCENES.glob("*.toml")):  # no scene of ours comes near it
        sc = load_scene(path)
        warn_exploding_trees(sc, sc.render.max_depth, True)
        assert capsys.readouterr().err == "", path


_INTERRUPT_CHILD = r"""
import _thread, sys, threading, time
import numpy as np
sys.path.insert(0, "tests")
from test_render import _exploding_scene
from raytrace.renderer import render
from raytrace.scene.model import Adaptive
adaptive = Adaptive(0.05, 2) if sys.argv[1] == "adaptive" else None
render(_exploding_scene(3), adaptive=adaptive)  # compiles the kernel: same variant, shallow
threading.Timer(1.0, _thread.interrupt_main).start()
t = time.perf_counter()
try:
    render(_exploding_scene(64), adaptive=adaptive)  # 2^64 rays a camera ray: never ends
    print("finished")
except KeyboardInterrupt:
    print("interrupted", round(time.perf_counter() - t - 1.0, 3))
a = render(_exploding_scene(5), adaptive=adaptive).image  # the process renders on
b = render(_exploding_scene(5), adaptive=adaptive).image
print("again", bool(np.array_equal(a, b) and np.isfinite(a).all()))
"""


@pytest.mark.parametrize("sampler", ["stratified", "adaptive"])
def test_an_interrupt_stops_a_kernel_call_that_would_never_end(sampler):
    """The main thread waits while the kernels run, so an interrupt is raised at once, and
    the kernels stop at their next packet or ray (halt): before, it waited for the call to
    return, which for this scene is never (the sweep's SIGINT waited 10.5 minutes)."""
    import os
    import subprocess
    import sys

    from conftest import ROOT

    r = subprocess.run([sys.executable, "-c", _INTERRUPT_CHILD, sampler], capture_output=True,
                       text=True, cwd=ROOT, timeout=600, env=os.environ.copy())  # fmt: skip
    out = r.stdout.split()
    assert r.returncode == 0 and out[0] == "interrupted", (r.stdout, r.stderr[-2000:])
    assert float(out[1]) < 2.0, out  # seconds after the interrupt
    assert out[-2:] == ["again", "True"], out


def test_numpy_integers_are_integers_to_the_api():
    """Sweep 10: width=np.int64(8) was refused as "expected an integer"; booleans and
    floats still are (the controls)."""
    from raytrace.errors import UserError

    scene = load_scene(SCENES / "whitted.toml")
    a = render(scene, width=np.int64(8), height=np.int32(6), spp=np.uint8(1)).image
    b = render(scene, width=8, height=6, spp=1).image
    assert np.array_equal(a, b)
    for bad in (np.bool_(True), True, 8.0):
        with pytest.raises(UserError, match=r"width \(--width\): expected an integer"):
            render(scene, width=bad, height=6, spp=1)
    for bad in (3, "PAINTER", None):  # not checked with the tracer before (sweep 10)
        with pytest.raises(UserError, match="--visibility: expected zbuffer or painter"):
            render(scene, width=8, height=6, spp=1, visibility=bad)


def _python_scene(vec, num, integer=int):
    """A small scene as a dict made in Python, its vectors made by ``vec`` (list, tuple,
    numpy array), its numbers by ``num`` and its integers by ``integer``."""
    return {
        "render": {"width": integer(24), "height": integer(16), "spp": integer(1),
                   "max_depth": integer(2)},
        "camera": {"type": "perspective", "position": vec([0, 0.5, 5]),
                   "look_at": vec([0, 0, 0]), "fov": num(40)},
        "materials": {"m": {"diffuse": vec([0.6, 0.5, 0.4]), "specular": num(0.3),
                            "shininess": num(20), "mirror": num(0.2)}},
        "lights": [{"type": "point", "position": vec([2, 3, 4]), "intensity": num(9)}],
        "objects": [
            {"type": "sphere", "center": vec([0, 0, 0]), "radius": num(1), "material": "m",
             "transform": [{"translate": vec([0.1, 0, 0])}, {"rotate_y": num(10)}]},
            {"type": "spheres", "centers": vec([[2, 0, 0], [-2, 0, 0]]),
             "radii": vec([0.5, 0.4]), "material": "m"},
        ],
    }  # fmt: skip


def test_a_python_dict_scene_may_hold_tuples_and_numpy_values():
    """Sweep 10: a dict scene's ``(0, 0, 5)`` or ``np.array([0, 0, 5])`` was refused as
    "expected [x, y, z]"; they are the same scene as TOML's lists now, numpy scalars
    included.  Controls: a wrong value inside an array is still refused, by key; so are a
    numpy boolean for a number and an array nested too deep."""
    import raytrace
    from raytrace.errors import SceneError

    plain = _python_scene(list, lambda x: x)
    want = raytrace.render(plain)
    nested = lambda v: tuple(map(tuple, v)) if isinstance(v[0], list) else tuple(v)  # noqa: E731
    for vec, num, integer in (
        (tuple, float, int),
        (np.array, np.float64, np.int64),
        (nested, np.float64, np.int32),
        (np.array, float, np.uint16),
    ):
        got = raytrace.render(_python_scene(vec, num, integer))
        assert np.array_equal(got, want)
    bad = _python_scene(np.array, lambda x: x)
    bad["camera"]["position"] = np.array([0, np.nan, 5])
    with pytest.raises(SceneError, match=r"^<dict>: camera\.position: expected \[x, y, z\]"):
        raytrace.render(bad)
    bad = _python_scene(tuple, lambda x: x)
    bad["objects"][1]["centers"] = np.array([[2, 0, 0], [np.inf, 0, 0]])
    with pytest.raises(SceneError, match=r"objects\[1\]\.centers\[1\]: expected \[x, y, z\]"):
        raytrace.render(bad)
    bad = _python_scene(tuple, lambda x: x)
    bad["materials"]["m"]["shininess"] = np.bool_(True)  # a boolean is not a number
    with pytest.raises(SceneError, match=r"materials\.m\.shininess: expected"):
        raytrace.render(bad)
    deep = np.zeros((1,) * 40)  # an array's dimensions count as nesting
    bad = _python_scene(tuple, lambda x: x)
    bad["materials"]["m"]["diffuse"] = deep
    with pytest.raises(SceneError, match=r"materials\.m\.diffuse(\[0\])+: nesting too deep"):
        raytrace.render(bad)


def _scaled_scene(s):
    """:func:`conftest.scaled_scene` as a Scene."""
    from conftest import scaled_scene

    return scene_from_dict(scaled_scene(s), "scaled.toml")


def test_a_scene_renders_alike_at_any_scale(capsys):
    """Ray offsets were 1e-5 (1 + max |p|) world units, Mitsuba's rule: a scene 10^-3
    units across was off by 3.5 % of its brightest pixel, one 10^-6 across came out
    black (every shadow ray started outside the scene), and a camera 1e-13 from its
    look_at was refused as coinciding.  The offset's 1 is now the scene's size where that
    is smaller (config.offset_unit), and the camera test is relative.  Every pixel of the
    scaled scene is checked against the unscaled one.  Controls: the same renders with
    the old unit (1) fail; below config.MIN_TRIANGLE_SCENE a warning says why the image is
    wrong, and not at the limit."""
    from raytrace import config
    from raytrace.renderer import Prepared

    want = render(_scaled_scene(1.0)).image
    assert want.max() > 0.4 and want.mean() > 0.01
    for s in (1e4, 1e-3, 1e-6, 1e-9):
        sc = _scaled_scene(s)
        prep = Prepared(sc)
        extent = math.sqrt(6**2 + 6**2 + 2.15**2) * s  # the box's diagonal
        assert prep.geometry.extent() == pytest.approx(extent, rel=1e-9)
        assert prep.unit == (1.0 if s >= 1 else prep.geometry.extent())
        got = render(sc, prepared=prep).image
        assert np.abs(got - want).max() < 1e-4, s  # every pixel
        if s < 1:
            prep.unit = 1.0  # the old offset
            old = render(sc, prepared=prep).image
            assert np.abs(old - want).max() > 0.03, s
    assert capsys.readouterr().err == ""
    assert 8.76e-10 < config.MIN_TRIANGLE_SCENE < 8.75e-9  # between the two scales below
    render(_scaled_scene(1e-10))
    assert "Embree's float32 triangle test underflows" in capsys.readouterr().err


def test_the_scene_argument_and_adaptive_are_checked_as_user_errors():
    """Sweep 10: ``render(None)``, ``render(5)`` and ``adaptive=True`` were TypeErrors
    (pathlib's, and one of ours), where the README promises a UserError for a mistake in
    an argument; the renderer's own ``render`` took no dict although ``raytrace.render``
    did.  Controls: a path, a Scene and a dict render the same image, with either
    engine."""
    import raytrace
    from raytrace.errors import UserError

    path = SCENES / "whitted.toml"
    want = render(path, width=16, height=12, spp=1).image
    d = _python_scene(list, float)
    for engine in ("raytrace", "raster"):
        a = render(d, engine=engine).image
        b = render(scene_from_dict(d, "<dict>"), engine=engine).image
        assert np.array_equal(a, b) and np.array_equal(a, raytrace.render(d, engine=engine))
    assert np.array_equal(render(str(path), width=16, height=12, spp=1).image, want)
    assert np.array_equal(render(load_scene(path), width=16, height=12, spp=1).image, want)
    for bad in (None, 5, [path], b"scenes/whitted.toml"):
        for engine in ("raytrace", "raster"):
            with pytest.raises(UserError, match=r"^scene: expected a Scene, a path .* got "):
                render(bad, engine=engine)
        with pytest.raises(UserError, match=r"^scene: expected"):
            raytrace.render(bad)
    for bad in (True, 0.05, (0.05, 3)):
        with pytest.raises(UserError, match=r"^adaptive \(--adaptive\): expected"):
            render(path, width=16, height=12, adaptive=bad)
