"""Image textures (``texture = {file, scale}``): decoding, the uv convention, bilinear
filtering with repeat, in both engines, against Mitsuba, and the scene errors.

The analytic renders see a [-1, 1]^2 rectangle (uv = ((x + 1) / 2, (y + 1) / 2)) filling an
orthographic view, one sample at each pixel centre, lit by the ambient light I_a = 1 alone
(no lights, no bounces), and k_a follows the textured k_d: every pixel is then exactly the
texture lookup at its centre's uv, u = (i + 1/2) / W and v = 1 - (j + 1/2) / H (row j
from the top), which the tests check against a bilinear formula written here from the
image as stored in its file (row 0 at the top).
"""

from __future__ import annotations

import copy

import numpy as np
import pytest

from raytrace.colour import srgb_to_linear
from raytrace.errors import SceneError
from raytrace.renderer import render
from raytrace.scene import load
from raytrace.scene.load import scene_from_dict
from raytrace.scene.model import Checker, ImageTexture


# ----------------------------------------------------------------------------- helpers
def write_image(path, pixels, fmt: str) -> None:
    """Write (H, W, C) ``pixels`` (row 0 the top row) to ``path`` with OpenImageIO, as
    ``fmt`` "uint8", "uint16", "half" or "float"."""
    import OpenImageIO as oiio

    types = {"uint8": oiio.UINT8, "uint16": oiio.UINT16, "half": oiio.HALF, "float": oiio.FLOAT}
    px = np.ascontiguousarray(pixels)
    h, w, c = px.shape
    out = oiio.ImageOutput.create(str(path))
    assert out is not None, oiio.geterror()
    assert out.open(str(path), oiio.ImageSpec(w, h, c, types[fmt])), out.geterror()
    assert out.write_image(px), out.geterror()
    out.close()


def bilinear_from_file(img, u, v):
    """The texture lookup written from the file's own row order: ``img`` (h, w, 3), row 0
    the image's top; uv (0, 0) its bottom-left corner, texel centres at half-integers,
    repeated.  u, v: arrays of any shape.  (Independent of the renderer's bottom-first
    storage: the row position is counted from the top here.)"""
    h, w = img.shape[:2]
    x = u * w - 0.5
    y = (1.0 - v) * h - 0.5  # row position from the top
    x0, y0 = np.floor(x), np.floor(y)
    fx, fy = x - x0, y - y0
    i0, j0 = np.mod(x0, w).astype(int), np.mod(y0, h).astype(int)
    i1, j1 = (i0 + 1) % w, (j0 + 1) % h
    img = img.astype(np.float64)
    top = img[j0, i0] * (1 - fx)[..., None] + img[j0, i1] * fx[..., None]
    bot = img[j1, i0] * (1 - fx)[..., None] + img[j1, i1] * fx[..., None]
    return top * (1 - fy)[..., None] + bot * fy[..., None]


def pixel_uv(width, height):
    """(u, v) of every pixel centre of the analytic view, (H, W) each."""
    i = np.arange(width)
    j = np.arange(height)
    u = np.broadcast_to((i + 0.5) / width, (height, width))
    v = np.broadcast_to((1.0 - (j + 0.5) / height)[:, None], (height, width))
    return u, v


def flat_scene(texture: dict, width=48, height=36, extra_material=None) -> dict:
    """The analytic view: the rectangle, stretched to the image's aspect, fills it."""
    aspect = width / height
    mat = {"texture": texture, **(extra_material or {})}
    return {
        "render": {
            "width": width,
            "height": height,
            "spp": 1,
            "jitter": False,
            "max_depth": 0,
            "ambient": 1.0,
            "background": 0.0,
        },
        "camera": {
            "type": "orthographic",
            "position": [0.0, 0.0, 5.0],
            "look_at": [0.0, 0.0, 0.0],
            "view_height": 2.0,
        },
        "materials": {"tex": mat},
        "objects": [
            {
                "type": "rectangle",
                "material": "tex",
                "transform": [{"scale": [aspect, 1.0, 1.0]}],
            }
        ],
    }


def gradient_image(w=5, h=4, seed=1):
    """(h, w, 3) float32, row 0 the top: R = u and G = v at the texel centres (v = 0 at
    the bottom), B random (so that the filter, not only the gradient, is checked)."""
    rng = np.random.default_rng(seed)
    img = np.zeros((h, w, 3), np.float32)
    img[..., 0] = ((np.arange(w) + 0.5) / w)[None, :]
    img[..., 1] = (1.0 - (np.arange(h) + 0.5) / h)[:, None]
    img[..., 2] = rng.random((h, w))
    return img


@pytest.fixture
def gradient_exr(tmp_path):
    img = gradient_image()
    p = tmp_path / "gradient.exr"
    write_image(p, img, "float")
    return p, img


# ----------------------------------------------------------------------------- decoding
def test_exr_is_linear_and_stored_bottom_row_first(gradient_exr, tmp_path):
    p, img = gradient_exr
    sc = scene_from_dict(flat_scene({"file": p.name}), tmp_path / "s.toml")
    tex = sc.materials["tex"].texture
    assert isinstance(tex, ImageTexture)
    assert (tex.width, tex.height, tex.scale, tex.file) == (5, 4, 1.0, p.resolve())
    assert tex.texels.dtype == np.float32 and tex.texels.shape == (4, 5, 3)
    np.testing.assert_array_equal(tex.texels, img[::-1])  # bit-exact, row 0 the bottom


@pytest.mark.parametrize("fmt, top", [("uint8", 255), ("uint16", 65535)])
def test_integer_images_are_srgb_decoded(tmp_path, fmt, top):
    rng = np.random.default_rng(7)
    enc = rng.integers(0, top + 1, (3, 4, 3))
    enc[0, 0] = (0, top, top // 2)
    dtype = np.uint8 if fmt == "uint8" else np.uint16
    write_image(tmp_path / "c.png", enc.astype(dtype), fmt)
    sc = scene_from_dict(flat_scene({"file": "c.png"}, 4, 3), tmp_path / "s.toml")
    texels = sc.materials["tex"].texture.texels
    want = srgb_to_linear(enc / top).astype(np.float32)[::-1]
    np.testing.assert_array_equal(texels, want)
    # each pixel centre is a texel centre: the render shows the decoded texels themselves
    np.testing.assert_allclose(render(sc).image, want[::-1], rtol=0, atol=1e-6)


def test_grey_and_alpha_channels(tmp_path):
    grey = np.array([[[10], [200]], [[90], [255]]], np.uint8)
    write_image(tmp_path / "g.png", grey, "uint8")
    rgba = np.array([[[10, 20, 30, 0], [40, 50, 60, 255]]], np.uint8)
    write_image(tmp_path / "a.png", rgba, "uint8")
    d = flat_scene({"file": "g.png"})
    d["materials"]["alpha"] = {"texture": {"file": "a.png"}}
    sc = scene_from_dict(d, tmp_path / "s.toml")
    g = sc.materials["tex"].texture.texels
    np.testing.assert_array_equal(
        g, np.repeat(srgb_to_linear(grey / 255.0), 3, 2)[::-1].astype(np.float32)
    )
    a = sc.materials["alpha"].texture.texels
    np.testing.assert_array_equal(a, srgb_to_linear(rgba[..., :3] / 255.0).astype(np.float32))


def test_one_file_is_decoded_once(gradient_exr, tmp_path):
    p, _ = gradient_exr
    d = flat_scene({"file": p.name})
    d["materials"]["again"] = {"texture": {"file": str(p), "scale": 3}}  # absolute path
    sc = scene_from_dict(d, tmp_path / "s.toml")
    a, b = sc.materials["tex"].texture, sc.materials["again"].texture
    assert a.texels is b.texels and b.scale == 3.0
    from raytrace.shading.layout import M_TEX_OFF, pack_materials

    mats, index, texels = pack_materials(sc.materials)
    assert texels.shape == (20, 3)
    assert mats[index["tex"], M_TEX_OFF] == mats[index["again"], M_TEX_OFF] == 0


# ----------------------------------------------------------------------------- renders
@pytest.mark.parametrize("engine", ["raytrace", "raster"])
@pytest.mark.parametrize("scale", [1.0, 2.5])
def test_every_pixel_is_the_bilinear_lookup(gradient_exr, tmp_path, engine, scale):
    p, img = gradient_exr
    W, H = 48, 36
    sc = scene_from_dict(flat_scene({"file": p.name, "scale": scale}, W, H), tmp_path / "s.toml")
    res = render(sc, engine=engine)
    out = np.asarray(res.image, np.float64)
    u, v = pixel_uv(W, H)
    want = bilinear_from_file(img, scale * u, scale * v)
    # float32 film and Embree's float32 barycentrics: ~1e-7; half a texel off is ~0.1
    np.testing.assert_allclose(out, want, rtol=0, atol=3e-6)
    if scale == 1.0:
        # between the outermost texel centres bilinear reproduces the gradient exactly
        inside_u = (u >= 0.5 / 5) & (u <= 1 - 0.5 / 5)
        inside_v = (v >= 0.5 / 4) & (v <= 1 - 0.5 / 4)
        np.testing.assert_allclose(out[..., 0][inside_u], u[inside_u], atol=3e-6)
        np.testing.assert_allclose(out[..., 1][inside_v], v[inside_v], atol=3e-6)
        # v points up: the top rows show the image's top (G = v near 1)
        assert out[5, W // 2, 1] > 0.8 and out[-6, W // 2, 1] < 0.2
    # the albedo AOV is the textured k_d as well
    np.testing.assert_allclose(res.aovs["albedo"], want, rtol=0, atol=3e-6)


def test_both_engines_agree_on_a_perspective_sphere(gradient_exr, tmp_path):
    p, _ = gradient_exr
    d = flat_scene({"file": p.name, "scale": 2.0}, 40, 40)
    d["camera"] = {"type": "perspective", "position": [0.0, 0.3, 4.0], "look_at": [0, 0, 0]}
    d["objects"] = [{"type": "sphere", "material": "tex", "radius": 1.0}]
    sc = scene_from_dict(d, tmp_path / "s.toml")
    ray = render(sc).image
    ras = render(sc, engine="raster").image
    inside = ray.sum(axis=2) > 0  # the raster sphere is tessellated: compare its inside
    inside[1:-1, 1:-1] &= (
        inside[:-2, 1:-1] & inside[2:, 1:-1] & inside[1:-1, :-2] & inside[1:-1, 2:]
    )
    assert inside.sum() > 300
    assert np.abs(ray - ras)[inside].max() < 2e-3


def test_ambient_given_and_lit_diffuse(gradient_exr, tmp_path):
    p, img = gradient_exr
    W, H = 24, 18
    d = flat_scene({"file": p.name}, W, H, {"ambient": 0.25})
    sc = scene_from_dict(d, tmp_path / "s.toml")
    np.testing.assert_allclose(render(sc).image, 0.25, atol=1e-7)  # k_a given: flat
    d["render"]["ambient"] = 0.0
    d["lights"] = [{"type": "directional", "direction": [0, 0, -1], "irradiance": np.pi}]
    sc = scene_from_dict(d, tmp_path / "s.toml")
    u, v = pixel_uv(W, H)
    want = bilinear_from_file(img, u, v)  # k_d / pi * E cos(0), E = pi
    np.testing.assert_allclose(render(sc).image, want, atol=3e-6)


def test_checker_key_still_works(tmp_path):
    d = flat_scene({"file": "unused"})
    del d["materials"]["tex"]["texture"]
    d["materials"]["tex"]["checker"] = {"colors": [[1, 0, 0], [0, 0, 1]], "scale": 2}
    sc = scene_from_dict(d, tmp_path / "s.toml")
    tex = sc.materials["tex"].texture
    assert isinstance(tex, Checker) and tex.scale == 2.0
    out = render(sc).image
    u, v = pixel_uv(48, 36)
    a = (2 * u - np.floor(2 * u)) > 0.5
    b = (2 * v - np.floor(2 * v)) > 0.5
    np.testing.assert_array_equal(out[..., 0] == 1.0, a == b)
    np.testing.assert_array_equal(out[..., 2] == 1.0, a != b)


# ----------------------------------------------------------------------------- errors
def _error(d, tmp_path) -> SceneError:
    with pytest.raises(SceneError) as e:
        scene_from_dict(d, tmp_path / "s.toml")
    return e.value


def test_missing_file(tmp_path):
    e = _error(flat_scene({"file": "nowhere.png"}), tmp_path)
    assert e.key == "materials.tex.texture.file"
    assert "nowhere.png" in str(e) and "not found" in str(e)


def test_directory(tmp_path):
    (tmp_path / "dir.png").mkdir()
    e = _error(flat_scene({"file": "dir.png"}), tmp_path)
    assert e.key == "materials.tex.texture.file" and "is a directory" in str(e)


def test_not_an_image(tmp_path):
    (tmp_path / "text.png").write_text("not a picture\n")
    e = _error(flat_scene({"file": "text.png"}), tmp_path)
    assert e.key == "materials.tex.texture.file"
    assert "text.png" in str(e) and "cannot read image" in str(e)


def test_truncated_image(tmp_path):
    write_image(
        tmp_path / "big.png",
        np.random.default_rng(0).integers(0, 255, (64, 64, 3)).astype(np.uint8),
        "uint8",
    )
    data = (tmp_path / "big.png").read_bytes()
    (tmp_path / "cut.png").write_bytes(data[: len(data) // 2])
    e = _error(flat_scene({"file": "cut.png"}), tmp_path)
    assert e.key == "materials.tex.texture.file" and "cut.png" in str(e)


def test_oversized_image(tmp_path):
    write_image(
        tmp_path / "wide.png", np.zeros((1, load.MAX_TEXTURE_SIDE + 1, 1), np.uint8), "uint8"
    )
    e = _error(flat_scene({"file": "wide.png"}), tmp_path)
    assert e.key == "materials.tex.texture.file"
    assert "16385x1" in str(e) and "16384x16384" in str(e)


def test_total_texels_capped(gradient_exr, tmp_path, monkeypatch):
    p, img = gradient_exr
    q = tmp_path / "other.exr"
    write_image(q, img, "float")
    d = flat_scene({"file": p.name})
    d["materials"]["b"] = {"texture": {"file": q.name}}
    monkeypatch.setattr(load, "MAX_TEXELS", 30)  # 20 + 20 texels
    e = _error(d, tmp_path)
    assert e.key == "materials.b.texture.file" and "more than 30 texels" in str(e)
    d["materials"]["b"] = {"texture": {"file": p.name}}  # the same file counts once
    scene_from_dict(d, tmp_path / "s.toml")


def test_non_finite_or_negative_texels(tmp_path):
    img = np.full((2, 2, 3), 0.5, np.float32)
    img[1, 1, 2] = np.nan
    write_image(tmp_path / "nan.exr", img, "float")
    img[1, 1, 2] = -0.5
    write_image(tmp_path / "neg.exr", img, "float")
    for name in ("nan.exr", "neg.exr"):
        e = _error(flat_scene({"file": name}), tmp_path)
        assert e.key == "materials.tex.texture.file" and "texel values" in str(e)


@pytest.mark.parametrize(
    "texture, key, words",
    [
        ({"file": "g.exr", "scale": 0}, "materials.tex.texture.scale", "> 0"),
        ({"file": "g.exr", "scale": "big"}, "materials.tex.texture.scale", "finite number"),
        ({"file": "g.exr", "wrap": "clamp"}, "materials.tex.texture.wrap", "unknown key"),
        ({"scale": 2}, "materials.tex.texture.file", "missing"),
        ({"file": 3}, "materials.tex.texture.file", "expected a string"),
        ("g.exr", "materials.tex.texture", "expected a table"),
    ],
)
def test_bad_texture_keys(gradient_exr, tmp_path, texture, key, words):
    p, img = gradient_exr
    write_image(tmp_path / "g.exr", img, "float")
    e = _error(flat_scene(texture), tmp_path)
    assert e.key == key and words in str(e), str(e)


def test_checker_and_texture_together(gradient_exr, tmp_path):
    p, _ = gradient_exr
    d = flat_scene({"file": p.name})
    d["materials"]["tex"]["checker"] = {"colors": [0, 1]}
    e = _error(d, tmp_path)
    assert e.key == "materials.tex.texture" and "not both" in str(e)


def test_texture_inside_diffuse(gradient_exr, tmp_path):
    p, _ = gradient_exr
    d = flat_scene({"file": p.name})
    del d["materials"]["tex"]["texture"]
    d["materials"]["tex"]["diffuse"] = {"file": p.name}
    e = _error(d, tmp_path)
    assert e.key == "materials.tex.diffuse" and "texture = {file" in str(e)


# ----------------------------------------------------------------------------- Mitsuba
LIT = {
    "render": {"width": 24, "height": 24, "spp": 16, "max_depth": 1, "ambient": 0.2},
    "camera": {
        "type": "perspective",
        "position": [0.3, -0.5, 3.2],
        "look_at": [0.0, 0.0, 0.0],
        "fov": 45,
    },
    "materials": {"tex": {"texture": {"file": "t.png", "scale": 1.5}, "specular": 0.2}},
    "lights": [{"type": "directional", "direction": [0.3, 0.2, -1.0], "irradiance": 2.0}],
    "objects": [
        {"type": "rectangle", "material": "tex", "transform": [{"scale": 3.0}, {"rotate_z": 10}]}
    ],
}


@pytest.fixture
def lit_scene(tmp_path):
    rng = np.random.default_rng(3)
    write_image(tmp_path / "t.png", rng.integers(0, 256, (5, 6, 3)).astype(np.uint8), "uint8")
    return scene_from_dict(copy.deepcopy(LIT), tmp_path / "lit.toml")


def _live_rel_mse(sc):
    from raytrace.validation.compare import compare_images
    from raytrace.validation.reference import render_reference

    ref = render_reference(sc, spp=32, variant="scalar_rgb", batches=4)
    ours = render(sc, spp=64).image
    return compare_images(ours, ref.mean)["rel_mse"]


def test_live_mitsuba_matches_our_texture(lit_scene, monkeypatch):
    """Our texels handed to Mitsuba's ``bitmap`` (bilinear, repeat, to_uv scale) in the
    converter; the negative controls (v flipped, nearest filtering) must fail."""
    pytest.importorskip("mitsuba")
    from raytrace.validation.reference import convert

    good = _live_rel_mse(lit_scene)
    assert good < 1e-3, good  # measured 1.5e-4: pixel-position noise (2e-5 at 256 spp)
    image_dict = convert.image_dict

    def flipped(tex, filter_type="bilinear"):
        t = copy.copy(tex)
        t.texels = np.ascontiguousarray(tex.texels[::-1])
        return image_dict(t, filter_type)

    monkeypatch.setattr(convert, "image_dict", flipped)
    bad_v = _live_rel_mse(lit_scene)
    monkeypatch.setattr(convert, "image_dict", lambda tex: image_dict(tex, "nearest"))
    bad_filter = _live_rel_mse(lit_scene)
    assert bad_v > 0.02 and bad_filter > 0.02, (good, bad_v, bad_filter)  # measured 0.24, 0.23


@pytest.mark.parametrize("shape", [(4, 5), (3, 1), (1, 4)])
def test_mitsuba_bitmap_of_the_converter_is_our_lookup(tmp_path, shape):
    """Mitsuba's ``bitmap`` as the converter builds it, evaluated at uv points (negative,
    beyond 1, on texel centres and edges), is the bilinear formula; images one texel wide
    or high (which Mitsuba would resample) included."""
    mi = pytest.importorskip("mitsuba")
    from raytrace.validation.reference.convert import image_dict

    mi.set_variant("scalar_rgb")
    img = np.random.default_rng(11).random((*shape, 3)).astype(np.float32)
    write_image(tmp_path / "r.exr", img, "float")
    sc = scene_from_dict(flat_scene({"file": "r.exr", "scale": 1.7}), tmp_path / "s.toml")
    tex = mi.load_dict(image_dict(sc.materials["tex"].texture))
    si = mi.SurfaceInteraction3f()
    uvs = np.random.default_rng(12).uniform(-2.0, 3.0, (200, 2))
    uvs[:4] = [(0.0, 0.0), (0.5, 0.5), (1.0, 1.0), (0.25, 0.125)]
    got = []
    for u, v in uvs:
        si.uv = mi.Point2f(float(u), float(v))
        got.append(list(tex.eval(si)))
    want = bilinear_from_file(img, 1.7 * uvs[:, 0], 1.7 * uvs[:, 1])
    np.testing.assert_allclose(np.array(got), want, rtol=0, atol=2e-5)  # Mitsuba's float32 uv


QUAD_OBJ = """\
v -1 -1 0
v 1 -1 0
v 1 1 0
v -1 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
f 1/1 2/2 3/3
f 1/1 3/3 4/4
"""


def test_live_mitsuba_native_obj_and_bitmap_convention(tmp_path):
    """The uv convention against Mitsuba's own pipeline: its OBJ loader (which flips vt to
    its bitmap's rows-from-the-top uv) and its ``bitmap`` reading and sRGB-decoding the PNG
    itself, against ours reading the same files; without the flip it must fail."""
    mi = pytest.importorskip("mitsuba")
    from raytrace import geometry
    from raytrace.validation.compare import compare_images
    from raytrace.validation.reference.convert import material_dict, to_mitsuba_dict

    rng = np.random.default_rng(5)
    write_image(tmp_path / "t.png", rng.integers(0, 256, (4, 3, 3)).astype(np.uint8), "uint8")
    (tmp_path / "quad.obj").write_text(QUAD_OBJ)
    d = flat_scene({"file": "t.png", "scale": 1.0}, 24, 24)
    d["render"]["spp"] = 16
    d["objects"] = [{"type": "mesh", "file": "quad.obj", "material": "tex"}]
    sc = scene_from_dict(d, tmp_path / "s.toml")
    ours = render(sc, spp=64).image

    mi.set_variant("scalar_rgb")

    def mitsuba(flip: bool):
        md = to_mitsuba_dict(sc, geometry.build(sc), 24, 24, spp=64)
        bsdf = material_dict(sc.materials["tex"])
        bsdf["diffuse"] = {
            "type": "bitmap",
            "filename": str(tmp_path / "t.png"),
            "format": "variant",
        }
        md["obj0000"] = {
            "type": "obj",
            "filename": str(tmp_path / "quad.obj"),
            "flip_tex_coords": flip,
            "bsdf": mi.load_dict(bsdf),
        }
        return np.array(mi.render(mi.load_dict(md), spp=64), np.float64)[..., :3]

    good = compare_images(ours, mitsuba(True))["rel_mse"]
    bad = compare_images(ours, mitsuba(False))["rel_mse"]
    assert good < 1e-3 and bad > 0.1, (good, bad)  # measured 1.0e-4 and 1.03
