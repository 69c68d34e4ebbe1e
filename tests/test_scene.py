"""The scene contract: defaults, and one clear error for each kind of mistake."""

import numpy as np
import pytest

from raytrace.errors import SceneError
from raytrace.scene import load_scene

GOOD = """
[render]
width = 32
height = 24

[camera]
type = "perspective"
position = [0, 1, 5]
look_at = [0, 0, 0]
fov = 40

[materials.floor]
diffuse = [0.5, 0.5, 0.5]

[materials.glass]
transmission = 1.0
fresnel = true

[[lights]]
type = "point"
position = [0, 5, 0]
intensity = [10, 10, 10]

[[objects]]
type = "rectangle"
material = "floor"

[[objects]]
type = "sphere"
center = [0, 1, 0]
radius = 1
material = "glass"
"""


def test01_good_scene_and_defaults(write_scene):
    s = load_scene(write_scene(GOOD))
    assert s.render.spp == 4 and s.render.max_depth == 5 and s.render.seed == 0
    assert s.render.ambient == (0.0, 0.0, 0.0)
    g = s.materials["glass"]
    assert g.fresnel and g.mirror == (1.0, 1.0, 1.0) and g.ior == 1.5 and g.is_dielectric
    assert s.materials["floor"].ambient is None  # = diffuse
    assert s.objects[1].params == {"center": (0.0, 1.0, 0.0), "radius": 1.0}
    assert len(s.sha256) == 64


@pytest.mark.parametrize(
    "edit, key, fragment",
    [
        (
            ('material = "glass"', 'material = "glas"'),
            "objects[1].material",
            'unknown material "glas" (did you mean "glass"?) (defined: floor, glass)',
        ),
        (("fov = 40", "fov = 40\nfvo = 3"), "camera.fvo", "unknown key"),
        (("width = 32", 'width = "wide"'), "render.width", "expected an integer"),
        (("width = 32", "width = 0"), "render.width", "expected an integer in [1"),
        (("radius = 1", "radius = -1"), "objects[1].radius", "expected a number > 0"),
        (
            ("diffuse = [0.5, 0.5, 0.5]", "diffuse = [0.5, 0.5]"),
            "materials.floor.diffuse",
            "expected",
        ),
        (
            ("diffuse = [0.5, 0.5, 0.5]", 'diffuse = "reddish"'),
            "materials.floor.diffuse",
            "reddish",
        ),
        (('type = "rectangle"', 'type = "rectangel"'), "objects[0].type", "expected one of"),
        (('type = "point"', 'type = "area"'), "lights[0].type", "expected one of"),
        (("position = [0, 5, 0]", "position = [0, 5]"), "lights[0].position", "expected [x, y, z]"),
        (
            ('material = "floor"', 'material = "floor"\ntransform = [{ spin = 3 }]'),
            "objects[0].transform[0]",
            'unknown transform step "spin"',
        ),
        (
            ('material = "floor"', 'material = "floor"\ntransform = [{ scale = 0 }]'),
            "objects[0].transform[0].scale",
            "non-zero",
        ),
        (
            ('material = "glass"', 'material = "glass"\ntransform = [{ scale = [1, 2, 1] }]'),
            "objects[1].transform",
            "uniform",
        ),
        (("fov = 40", "fov = 40\nz_vp = -1"), "camera.fov", "not both"),
        (("look_at = [0, 0, 0]", "look_at = [0, 1, 5]"), "camera.look_at", "coincide"),
        (
            ('type = "rectangle"', 'type = "mesh"\nfile = "nothere.obj"'),
            "objects[0].file",
            "not found",
        ),
        (
            ('type = "rectangle"', 'type = "rectangle"\nshading = "smooth"'),
            "objects[0].shading",
            "expected one of",
        ),
        (("[render]", "[rendr]"), "rendr", "unknown key"),
    ],
)
def test02_each_mistake_names_file_key_and_expectation(write_scene, edit, key, fragment):
    path = write_scene(GOOD.replace(*edit, 1))
    with pytest.raises(SceneError) as e:
        load_scene(path)
    msg = str(e.value)
    assert msg.startswith(f"{path}: {key}: "), msg
    assert fragment in msg, msg
    assert "\n" not in msg


def test03_toml_syntax_error_and_missing_file(write_scene, tmp_path):
    path = write_scene("[render\nwidth = 3")
    with pytest.raises(SceneError, match=rf"^{path}: invalid TOML"):
        load_scene(path)
    with pytest.raises(SceneError, match="file not found"):
        load_scene(tmp_path / "none.toml")


def test04_colour_forms_in_scenes(write_scene):
    text = GOOD.replace(
        "diffuse = [0.5, 0.5, 0.5]", 'diffuse = "#ff0000"\nspecular = { hsv = [120, 1, 0.5] }'
    )
    m = load_scene(write_scene(text)).materials["floor"]
    assert np.allclose(m.diffuse, [1, 0, 0]) and np.allclose(m.specular, [0, 0.5, 0])


def test05_transform_steps_compose_in_order(write_scene):
    text = GOOD.replace(
        'type = "rectangle"\nmaterial = "floor"',
        'type = "rectangle"\nmaterial = "floor"\n'
        "transform = [{ rotate_z = 90 }, { translate = [1, 0, 0] }]",
    )
    m = load_scene(write_scene(text)).objects[0].transform
    assert np.allclose(m @ [1, 0, 0, 1], [1, 1, 0, 1])


def test_a_dict_key_that_is_not_text_is_a_scene_error():
    """Sweep 10: a Python dict with an int key reached difflib's suggestion code (a
    TypeError); it is an unknown key like any other."""
    from raytrace.scene import scene_from_dict

    base = {"render": {"width": 8, "height": 6}, "materials": {"m": {"diffuse": 0.5}},
            "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]}, "objects": []}  # fmt: skip
    cam = {**base["camera"], 7: 1}
    for d, where in (({**base, 3: 4}, "<dict>: 3: unknown key"),
                     ({**base, "camera": cam}, "camera.7: unknown key")):  # fmt: skip
        with pytest.raises(SceneError, match=where):
            scene_from_dict(d, "<dict>")
