"""Projection matrices against the notes' formulas, and the rays each camera shoots."""

import math

import numpy as np
import pytest

from raytrace import camera as C
from raytrace.scene import scene_from_dict


def _scene_camera(cam: dict, width=64, height=48):
    data = {"render": {"width": width, "height": height}, "camera": cam}
    return scene_from_dict(data, "test.toml").camera


CAMERAS = {
    "perspective-fov": {
        "type": "perspective",
        "position": [1, 2, 6],
        "look_at": [0, 0, 0],
        "fov": 40,
    },
    "perspective-viewplane": {
        "type": "perspective",
        "position": [0, 0, 4],
        "look_at": [0, 0, 0],
        "z_prp": 3.0,
        "z_vp": 1.0,
        "window": [-1.0, 1.5, -0.8, 1.0],
    },
    "orthographic": {
        "type": "orthographic",
        "position": [0, 1, 7],
        "look_at": [0, 0, 0],
        "view_height": 4,
    },
    "isometric": {"type": "orthographic", "preset": "isometric", "view_height": 4},
    "cavalier": {
        "type": "oblique",
        "preset": "cavalier",
        "phi": 45,
        "position": [0, 0, 9],
        "look_at": [0, 0, 0],
        "view_height": 5,
    },
    "cabinet": {
        "type": "oblique",
        "preset": "cabinet",
        "phi": 30,
        "position": [0, 0, 9],
        "look_at": [0, 0, 0],
        "view_height": 5,
    },
}


def test01_perspective_matrix_is_the_notes_formula():
    cam = _scene_camera(CAMERAS["perspective-viewplane"])
    rng = np.random.default_rng(1)
    pts_view = rng.uniform(-2, 2, (50, 3)) + [0, 0, -1]  # in front of the viewer (z < z_prp)
    m = C.projection_matrix(cam)
    dp = cam.z_prp - cam.z_vp
    for x, y, z in pts_view:
        xn, yn, zn, h = m @ [x, y, z, 1]
        assert np.isclose(h, (cam.z_prp - z) / dp)
        assert np.isclose(xn / h, x / ((cam.z_prp - z) / dp))
        assert np.isclose(yn / h, y / ((cam.z_prp - z) / dp))
    # points on the view plane project onto themselves
    xn, yn, zn, h = m @ [0.3, -0.2, cam.z_vp, 1]
    assert np.isclose(xn / h, 0.3) and np.isclose(yn / h, -0.2) and np.isclose(zn / h, cam.z_vp)


@pytest.mark.parametrize("preset, l1", [("cavalier", 1.0), ("cabinet", 0.5)])
def test02_oblique_presets(preset, l1):
    cam = _scene_camera(CAMERAS[preset])
    assert np.isclose(cam.l1, l1)
    phi = math.radians(cam.phi)
    m = C.projection_matrix(cam)
    for x, y, z in [(1, 2, -3), (0.5, -1, 2), (0, 0, 0)]:
        xp, yp, zp, w = m @ [x, y, z, 1]
        assert np.isclose(xp, x + z * l1 * math.cos(phi))
        assert np.isclose(yp, y + z * l1 * math.sin(phi))
        assert zp == z  # depth is kept (docs/course-notes.md: a zero row would discard it)


def test03_orthographic_is_oblique_with_alpha_90():
    cam = _scene_camera(CAMERAS["orthographic"])
    assert np.allclose(C.projection_matrix(cam), np.eye(4))


def test04_orthographic_presets():
    for preset, forward in [("front", [0, 0, -1]), ("side", [-1, 0, 0]), ("top", [0, -1, 0])]:
        cam = _scene_camera({"type": "orthographic", "preset": preset, "view_height": 2})
        assert np.allclose(cam.forward, forward)
    iso = _scene_camera(CAMERAS["isometric"])
    assert np.allclose(iso.forward, -np.ones(3) / math.sqrt(3))


@pytest.mark.parametrize("name", list(CAMERAS))
def test05_rays_pass_through_projected_points(name):
    """Project a world point with the matrices, map it to raster space, shoot the ray the
    kernel shoots through that raster position: the point must lie on the ray."""
    width, height = 64, 48
    cam = _scene_camera(CAMERAS[name], width, height)
    packed = C.pack(cam)
    rng = np.random.default_rng(7)
    pts = rng.uniform(-1, 1, (40, 3))
    proj = C.project(cam, pts)
    raster = C.to_raster(cam, width, height, proj[:, :2])
    for p, (px, py) in zip(pts, raster):
        i, j = math.floor(px), math.floor(py)
        o = np.empty(3)
        d = np.empty(3)
        (*o[:],) = C.camera_ray(packed, i, j, px - i, py - j, width, height)[:3]
        (*d[:],) = C.camera_ray(packed, i, j, px - i, py - j, width, height)[3:]
        assert np.isclose(np.linalg.norm(d), 1.0)
        t = np.dot(p - o, d)
        assert t > 0, "the point is in front of the camera"
        assert np.linalg.norm(o + t * d - p) < 1e-9


def test06_fov_is_vertical():
    cam = _scene_camera(CAMERAS["perspective-fov"], 200, 100)
    packed = C.pack(cam)
    top = np.array(C.camera_ray(packed, 100, 0, 0.0, 0.0, 200, 100)[3:])
    bottom = np.array(C.camera_ray(packed, 100, 100, 0.0, 0.0, 200, 100)[3:])
    assert np.isclose(math.degrees(math.acos(np.dot(top, bottom))), 40.0)


def test07_parallel_rays_are_parallel_and_oblique_ones_sheared():
    for name in ("orthographic", "cavalier"):
        cam = _scene_camera(CAMERAS[name])
        packed = C.pack(cam)
        d1 = np.array(C.camera_ray(packed, 0, 0, 0.5, 0.5, 64, 48)[3:])
        d2 = np.array(C.camera_ray(packed, 63, 47, 0.5, 0.5, 64, 48)[3:])
        assert np.allclose(d1, d2)
        # projection lines meet the view plane at alpha: 90 - alpha off its normal
        angle = math.degrees(math.acos(min(1.0, np.dot(d1, cam.forward))))
        assert np.isclose(angle, 90 - cam.alpha, atol=1e-6)
