"""Analytic radiance checks of the illumination model (README, "Illumination model")."""

import math

import numpy as np
import pytest

from raytrace import camera as C
from raytrace.renderer import render
from raytrace.scene import scene_from_dict


def _scene(materials, lights, objects, camera, width=9, height=9, **render_opts):
    data = {
        "render": {
            "width": width,
            "height": height,
            "spp": 1,
            "jitter": False,
            "max_depth": 3,
            **render_opts,
        },
        "camera": camera,
        "materials": materials,
        "lights": lights,
        "objects": objects,
    }
    return scene_from_dict(data, "analytic.toml")


FLOOR = {"type": "rectangle", "material": "m", "transform": [{"scale": 50.0}, {"rotate_x": -90}]}
TOP = {"type": "orthographic", "preset": "top", "view_height": 4.0, "distance": 10.0}


def _hit_points(scene):
    """World points where the centre rays of each pixel hit the plane y = 0."""
    cam = C.pack(scene.camera)
    w, h = scene.render.width, scene.render.height
    pts = np.zeros((h, w, 3))
    for j in range(h):
        for i in range(w):
            o = np.array(C.camera_ray(cam, i, j, 0.5, 0.5, w, h))
            t = -o[1] / o[4]
            pts[j, i] = o[:3] + t * o[3:]
    return pts


def test01_diffuse_plane_under_a_point_light():
    kd, intensity, height = 0.5, 10.0, 2.0
    s = _scene(
        {"m": {"diffuse": [kd, kd, kd]}},
        [{"type": "point", "position": [0, height, 0], "intensity": [intensity] * 3}],
        [FLOOR],
        TOP,
    )
    img = render(s).image
    centre = img[4, 4, 0]
    assert abs(centre / (kd / math.pi * intensity / height**2) - 1) < 0.005
    # every pixel: k_d / pi * I cos(theta) / r^2
    p = _hit_points(s)
    r2 = p[..., 0] ** 2 + p[..., 2] ** 2 + height**2
    expected = kd / math.pi * intensity * (height / np.sqrt(r2)) / r2
    assert np.allclose(img[..., 1], expected, rtol=1e-5)


def test02_directional_light_irradiance():
    kd, e = 0.8, 3.0
    d = np.array([1.0, -2.0, 0.5])
    s = _scene(
        {"m": {"diffuse": kd}},
        [{"type": "directional", "direction": d.tolist(), "irradiance": e}],
        [FLOOR],
        TOP,
    )
    cos = -d[1] / np.linalg.norm(d)
    assert np.allclose(render(s).image, kd / math.pi * e * cos, rtol=1e-6)


def test03_normalised_phong_peak():
    ks, n, intensity, height = 0.6, 20.0, 5.0, 3.0
    s = _scene(
        {"m": {"specular": ks, "shininess": n}},
        [{"type": "point", "position": [0, height, 0], "intensity": intensity}],
        [FLOOR],
        TOP,
    )
    centre = render(s).image[4, 4, 2]
    assert np.isclose(centre, ks * (n + 2) / (2 * math.pi) * intensity / height**2, rtol=1e-5)


def test04_ambient_and_background():
    s = _scene(
        {"m": {"diffuse": [0.2, 0.4, 0.6]}, "k": {"diffuse": 0.5, "ambient": [0.1, 0.0, 1.0]}},
        [],
        [{**FLOOR, "transform": [{"scale": 1.0}, {"rotate_x": -90}]}],
        TOP,
        ambient=[0.5, 0.5, 0.5],
        background=[0.0, 0.25, 1.0],
    )
    img = render(s).image
    assert np.allclose(img[4, 4], [0.1, 0.2, 0.3])  # k_a defaults to k_d
    assert np.allclose(img[0, 0], [0.0, 0.25, 1.0])  # outside the 2x2 plane
    s2 = _scene(
        {"m": {"diffuse": 0.5, "ambient": [0.1, 0.0, 1.0]}},
        [],
        [FLOOR],
        TOP,
        ambient=[0.5, 0.5, 0.5],
    )
    assert np.allclose(render(s2).image[4, 4], [0.05, 0.0, 0.5])


def test05_spot_light_falloff_as_mitsuba():
    intensity, height, cutoff, beam = 10.0, 2.0, 30.0, 10.0
    s = _scene(
        {"m": {"diffuse": 1.0}},
        [
            {
                "type": "spot",
                "position": [0, height, 0],
                "look_at": [0, 0, 0],
                "intensity": intensity,
                "cutoff_angle": cutoff,
                "beam_width": beam,
            }
        ],
        # a small floor: Embree's float32 barycentrics limit hit points to ~1e-7 of its size
        [{**FLOOR, "transform": [{"scale": 3.0}, {"rotate_x": -90}]}],
        {**TOP, "view_height": 4 * height * math.tan(math.radians(cutoff))},
        width=41,
        height=41,
    )
    img = render(s).image[..., 0]
    p = _hit_points(s)
    r = np.sqrt(p[..., 0] ** 2 + p[..., 2] ** 2 + height**2)
    theta = np.degrees(np.arccos(height / r))
    fall = np.where(theta <= beam, 1.0, np.clip((cutoff - theta) / (cutoff - beam), 0, 1))
    fall[theta >= cutoff] = 0.0
    expected = intensity * fall * (height / r) / r**2 / math.pi
    # near the cutoff the falloff is steep: allow float32 hit-point error, 1e-6 of the peak
    assert np.allclose(img, expected, rtol=1e-5, atol=1e-6 * expected.max())
    assert img[20, 20] > 0 and img[0, 0] == 0


@pytest.mark.parametrize("twosided", [True, False])
def test06_furnace_inside_a_sphere(twosided):
    """Camera and a point light at the centre of a diffuse sphere: every pixel sees
    k_d / pi * I / R^2.  The inside is the back of the sphere's surface: one-sided it is black."""
    kd, intensity, radius = 0.7, 4.0, 3.0
    s = _scene(
        {"m": {"diffuse": kd, "twosided": twosided}},
        [{"type": "point", "position": [0, 0, 0], "intensity": intensity}],
        [{"type": "sphere", "center": [0, 0, 0], "radius": radius, "material": "m"}],
        {"type": "perspective", "position": [0, 0, 0], "look_at": [0, 0, -1], "fov": 90},
        width=16,
        height=16,
        jitter=True,
        spp=4,
    )
    res = render(s)
    expected = kd / math.pi * intensity / radius**2 if twosided else 0.0
    assert np.allclose(res.image, expected, rtol=1e-5, atol=1e-9)
    assert np.allclose(res.aovs["Z"], radius, rtol=1e-5)


def test07_mirror_weight_and_depth_limit():
    # a mirror floor seen from above reflects the background with weight k_r
    s = _scene({"m": {"mirror": [0.5, 0.25, 1.0]}}, [], [FLOOR], TOP, background=[0.4, 0.4, 0.4])
    assert np.allclose(render(s).image, [0.2, 0.1, 0.4])
    assert np.allclose(render(s, max_depth=0).image, 0.0)  # no bounce allowed: black


def _classic_expected(p, light, kd, ks, n, e, eye_dir):
    """k_d E cos / pi + k_s max(0, R . wo)^n E / pi at the plane points p (y = 0, normal +y),
    E constant (no falloff), seen along the unit direction eye_dir (towards the viewer)."""
    w = light - p
    r = np.linalg.norm(w, axis=-1, keepdims=True)
    l = w / r
    cos = l[..., 1]
    nrm = np.array([0.0, 1.0, 0.0])
    refl = 2 * cos[..., None] * nrm - l
    rdot = np.maximum(refl @ eye_dir, 0.0)
    return kd * e * cos / math.pi + ks * rdot**n * e / math.pi


def test08_classic_phong_and_no_falloff_every_pixel():
    kd, ks, n, e = 0.4, 0.7, 12.0, 2.5
    light = np.array([0.3, 1.5, -0.2])
    s = _scene(
        {"m": {"diffuse": kd, "specular": ks, "shininess": n, "phong": "classic"}},
        [{"type": "point", "position": light.tolist(), "intensity": e, "falloff": False}],
        [FLOOR],
        TOP,
        width=15,
        height=15,
    )
    img = render(s).image
    expected = _classic_expected(_hit_points(s), light, kd, ks, n, e, np.array([0.0, 1.0, 0.0]))
    assert np.allclose(img[..., 0], expected, rtol=1e-5, atol=1e-7)
    # negative controls: the normalised lobe, or a light with 1 / r^2, give other images
    s2 = _scene(
        {"m": {"diffuse": kd, "specular": ks, "shininess": n}},
        [{"type": "point", "position": light.tolist(), "intensity": e, "falloff": False}],
        [FLOOR],
        TOP,
        width=15,
        height=15,
    )
    assert np.max(np.abs(render(s2).image[..., 0] / expected - 1)) > 0.05
    s3 = _scene(
        {"m": {"diffuse": kd, "specular": ks, "shininess": n, "phong": "classic"}},
        [{"type": "point", "position": light.tolist(), "intensity": e}],
        [FLOOR],
        TOP,
        width=15,
        height=15,
    )
    assert np.max(np.abs(render(s3).image[..., 0] / expected - 1)) > 0.05


def test09_no_falloff_is_independent_of_distance():
    """A light without falloff delivers E = intensity at any distance: moving it away along
    the same direction leaves the image unchanged (the cosines are those of the direction)."""
    base = {"m": {"diffuse": 0.5}}
    imgs = []
    for height in (1.0, 7.0):
        s = _scene(
            base,
            [{"type": "point", "position": [0, height, 0], "intensity": 3.0, "falloff": False}],
            [FLOOR],
            TOP,
        )
        imgs.append(render(s).image)
    assert np.allclose(imgs[0][4, 4], 0.5 * 3.0 / math.pi, rtol=1e-6)
    assert np.allclose(imgs[0][4, 4], imgs[1][4, 4], rtol=1e-6)


@pytest.mark.parametrize("att", [None, [1.0, 0.0, 0.0], [0.5, 0.3, 0.2], [0.0, 0.0, 1.0]])
def test10_classic_model_every_pixel(att):
    """``[render] model = "classic"``: I = k_a I_a + f(d) I_l (k_d N.L + k_s (R.V)^n) with
    k_d, k_s as written and f(d) = 1 / (a0 + a1 d + a2 d^2) (none by default)."""
    kd, ks, n, il, ka, ia = 0.4, 0.7, 12.0, 2.5, 0.3, 0.2
    light = np.array([0.3, 1.5, -0.2])
    lt = {"type": "point", "position": light.tolist(), "intensity": il}
    if att is not None:
        lt["attenuation"] = att
    mat = {"diffuse": kd, "specular": ks, "shininess": n, "ambient": ka}
    s = _scene({"m": mat}, [lt], [FLOOR], TOP, width=15, height=15, model="classic",
               ambient=[ia] * 3)  # fmt: skip
    assert s.render.model == "classic" and s.materials["m"].phong == "classic"
    img = render(s).image[..., 0]
    p = _hit_points(s)
    d = np.linalg.norm(light - p, axis=-1)
    a0, a1, a2 = att or (1.0, 0.0, 0.0)
    f = 1.0 / (a0 + a1 * d + a2 * d * d)
    l = (light - p) / d[..., None]
    nl = l[..., 1]  # N = +y
    r = 2 * nl[..., None] * np.array([0.0, 1.0, 0.0]) - l
    v = np.array([0.0, 1.0, 0.0])  # the top camera looks down -y: V = +y
    rv = np.maximum(r @ v, 0.0)
    expected = ka * ia + f * il * (kd * nl + ks * rv**n)
    assert np.allclose(img, expected, rtol=1e-5, atol=1e-7)
    # negative control: the same numbers in the physical model are another image
    phys = _scene({"m": mat}, [lt], [FLOOR], TOP, width=15, height=15, ambient=[ia] * 3)
    assert np.max(np.abs(render(phys).image[..., 0] / expected - 1)) > 0.3


def test11_attenuation_in_the_physical_model_and_its_errors():
    from raytrace.errors import SceneError

    light = [0.0, 2.0, 0.0]
    base = {"type": "point", "position": light, "intensity": 4.0}

    def centre(**kw):
        s = _scene({"m": {"diffuse": 0.5}}, [dict(base, **kw)], [FLOOR], TOP)
        return render(s).image[4, 4, 0]

    # at the centre pixel d = 2 and N.L = 1: E = I f(2)
    assert centre() == pytest.approx(0.5 / math.pi * 4.0 / 4.0, rel=1e-6)
    assert centre(attenuation=[1, 0.5, 0.25]) == pytest.approx(0.5 / math.pi * 4.0 / 3.0, rel=1e-6)
    assert centre(falloff=False) == pytest.approx(centre(attenuation=[1, 0, 0]), rel=1e-12)
    for kw, msg in [
        ({"attenuation": [0, 0, 0]}, r"lights\[0\]\.attenuation: expected \[a0, a1, a2\] >= 0"),
        ({"attenuation": [1, -1, 0]}, r"lights\[0\]\.attenuation: expected"),
        ({"attenuation": [1, 2]}, r"lights\[0\]\.attenuation: expected \[a0, a1, a2\] \(3"),
        ({"attenuation": [1, 0, 0], "falloff": False}, "give attenuation or falloff, not both"),
    ]:
        with pytest.raises(SceneError, match=msg):
            _scene({"m": {"diffuse": 0.5}}, [dict(base, **kw)], [FLOOR], TOP)
    sun = {
        "type": "directional",
        "direction": [0, -1, 0],
        "irradiance": 1.0,
        "attenuation": [1, 0, 0],
    }
    with pytest.raises(SceneError, match=r"lights\[0\]\.attenuation: unknown key"):
        _scene({"m": {"diffuse": 0.5}}, [sun], [FLOOR], TOP)
    with pytest.raises(SceneError, match=r'materials\.m\.phong: \[render\] model = "classic"'):
        _scene(
            {"m": {"diffuse": 0.5, "phong": "normalized"}}, [base], [FLOOR], TOP, model="classic"
        )
    with pytest.raises(SceneError, match=r"render\.model: expected one of"):
        _scene({"m": {"diffuse": 0.5}}, [base], [FLOOR], TOP, model="phong")
