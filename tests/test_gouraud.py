"""Gouraud shading in the tracer (vertex-evaluated model, barycentric interpolation) and
its agreement with the raster engine's Gouraud."""

import numpy as np
from conftest import SCENES

from raytrace.integrators.raster import render_raster
from raytrace.renderer import render
from raytrace.scene import scene_from_dict

ICO = str(SCENES / "meshes" / "icosphere.obj")
PLASTIC = {"p": {"diffuse": [0.6, 0.3, 0.2], "specular": [0.5, 0.5, 0.5], "shininess": 20}}


def _scene(objects, camera=None, lights=None, materials=None, **ro):
    return scene_from_dict(
        {
            "render": {
                "width": 64,
                "height": 64,
                "spp": 1,
                "jitter": False,
                "ambient": [0.05, 0.05, 0.05],
                **ro,
            },
            "camera": camera
            or {
                "type": "orthographic",
                "position": [0, 0, 10],
                "look_at": [0, 0, 0],
                "view_height": 2.6,
            },
            "materials": materials or PLASTIC,
            "lights": lights
            or [
                {"type": "point", "position": [-2, 3, 5], "intensity": [25, 25, 25]},
                {"type": "directional", "direction": [1, -0.5, -1], "irradiance": [1, 1, 1]},
            ],
            "objects": objects,
        },
        "g.toml",
    )


def _ico(shading, **kw):
    return {
        "type": "mesh",
        "file": ICO,
        "material": "p",
        "shading": shading,
        "transform": [{"rotate_y": 20}, {"rotate_x": 10}],
        **kw,
    }


def _inside(alpha):
    a = alpha > 0
    m = a.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            m &= np.roll(a, (dy, dx), (0, 1))
    return m


def test01_traced_gouraud_equals_raster_gouraud_under_an_orthographic_camera():
    s = _scene([_ico("gouraud")])
    t, r = render(s), render_raster(s)
    m = _inside(t.aovs["alpha"]) & _inside(r.aovs["alpha"])
    assert m.sum() > 1500
    assert np.allclose(t.image[m], r.image[m], rtol=1e-4, atol=1e-5)


def test02_perspective_gouraud_agrees_up_to_interpolation():
    """In perspective the engines differ only by interpolation (screen-linear in the
    raster, perspective-correct in the tracer), at every pixel: each vertex is lit with
    its own direction to the eye in both.  Bound on every interior pixel, 1 % of the
    image's peak (measured: 0.27 % diffuse, 0.44 % with the highlight).  The tracer used to
    light all three vertices with the shaded pixel's view direction: 8.7 % here, up to 63 %
    of a highlight's peak elsewhere, which a median and a percentile had hidden."""
    cam = {"type": "perspective", "position": [0, 0, 5], "look_at": [0, 0, 0], "fov": 35}
    for mats in ({"p": {"diffuse": [0.6, 0.3, 0.2]}}, None):
        s = _scene([_ico("gouraud")], camera=cam, materials=mats)
        t, r = render(s), render_raster(s)
        m = _inside(t.aovs["alpha"]) & _inside(r.aovs["alpha"])
        assert m.sum() > 1000
        err = np.abs(t.image[m] - r.image[m]).max(axis=1) / t.image[m].max()
        assert err.max() < 0.01, err.max()


def test03_gouraud_is_not_phong_and_misplaces_the_highlight():
    g = render(_scene([_ico("gouraud")])).image
    p = render(_scene([_ico("phong")])).image
    f = render(_scene([_ico("flat")])).image
    assert np.abs(g - p).max() > 0.05 and np.abs(g - f).max() > 0.05
    # the highlight peak: Phong's is brighter (Gouraud averages it away between vertices)
    assert p.max() > g.max()


def test04_gouraud_on_a_plane_with_equal_normals_equals_flat():
    rect = {"type": "rectangle", "material": "p", "transform": [{"scale": 1.2}]}
    lights = [{"type": "directional", "direction": [0.3, -0.2, -1], "irradiance": [2, 2, 2]}]
    g = render(_scene([dict(rect, shading="gouraud")], lights=lights))
    f = render(_scene([dict(rect, shading="flat")], lights=lights))
    assert np.allclose(g.image, f.image, atol=1e-6)


def test05_shadow_rays_leave_from_the_vertices():
    # a 2-triangle floor; a small blocker over one corner shadows that vertex only: Gouraud
    # smears the shadow over the triangles (no sharp edge), with 3 shadow rays per hit
    floor = {
        "type": "rectangle",
        "material": "p",
        "shading": "gouraud",
        "transform": [{"scale": 1.0}, {"rotate_x": -90}],
    }
    blocker = {
        "type": "rectangle",
        "material": "p",
        "transform": [{"scale": 0.1}, {"rotate_x": -90}, {"translate": [1.0, 0.5, 1.0]}],
    }
    cam = {
        "type": "orthographic",
        "position": [0, 10, 0.001],
        "look_at": [0, 0, 0],
        "view_height": 1.7,
    }
    lights = [{"type": "point", "position": [1.0, 3.0, 1.0], "intensity": [10, 10, 10]}]
    mats = {"p": {"diffuse": [0.5, 0.5, 0.5]}}
    res = render(
        _scene([floor, blocker], camera=cam, lights=lights, materials=mats, ambient=[0, 0, 0])
    )
    assert res.counts["shadow"] >= 3 * res.counts["camera"] * 0.9
    img = res.image[..., 0]
    # along the diagonal toward the shadowed corner the intensity falls smoothly to ~0
    d = np.array([img[k, k] for k in range(img.shape[0])])
    d = d[d > 0]
    assert d.min() < 0.25 * d.max()
    assert np.abs(np.diff(d)).max() < 0.2 * d.max()


def test06_non_gouraud_objects_trace_no_vertex_shadow_rays():
    s = _scene([_ico("phong")])
    res = render(s)
    assert res.counts["shadow"] <= 2 * res.counts["camera"]
