"""Tests for raytrace.colour: the RGB/CMY/YIQ/HSV conversions and scene colours."""

from __future__ import annotations

import colorsys
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from raytrace import colour
from raytrace.colour import (
    COLOUR_CHANNELS,
    CSS_COLOURS,
    RGB_FROM_YIQ,
    YIQ_FROM_RGB,
    ColourError,
    cmy_to_rgb,
    extra_channels,
    hsv_to_rgb,
    linear_to_srgb,
    luminance,
    parse_colour,
    rgb_to_cmy,
    rgb_to_hsv,
    rgb_to_yiq,
    srgb_to_linear,
    yiq_to_rgb,
)

settings.register_profile("colour", deadline=None)
settings.load_profile("colour")

unit = st.floats(0.0, 1.0, allow_nan=False, allow_infinity=False)
hdr = st.floats(0.0, 1e4, allow_nan=False, allow_infinity=False)
signed = st.floats(-1e4, 1e4, allow_nan=False, allow_infinity=False)
unit_rgb = st.tuples(unit, unit, unit)
hdr_rgb = st.tuples(hdr, hdr, hdr)
signed_rgb = st.tuples(signed, signed, signed)
images = hnp.arrays(
    np.float64,
    hnp.array_shapes(min_dims=3, max_dims=3, min_side=1, max_side=5).map(lambda s: s[:2] + (3,)),
    elements=st.floats(0.0, 10.0, allow_nan=False, allow_infinity=False),
)

CORNERS = {
    "black": (0, 0, 0),
    "red": (1, 0, 0),
    "green": (0, 1, 0),
    "blue": (0, 0, 1),
    "cyan": (0, 1, 1),
    "magenta": (1, 0, 1),
    "yellow": (1, 1, 0),
    "white": (1, 1, 1),
}
COMPLEMENT = {
    "black": "white",
    "white": "black",
    "red": "cyan",
    "cyan": "red",
    "green": "magenta",
    "magenta": "green",
    "blue": "yellow",
    "yellow": "blue",
}


def close(a, b, tol=1e-6):
    np.testing.assert_allclose(
        np.asarray(a, dtype=float), np.asarray(b, dtype=float), rtol=tol, atol=tol
    )


def hue_distance(a: float, b: float) -> float:
    d = abs(a - b) % 360.0
    return min(d, 360.0 - d)


# --------------------------------------------------------------------------
# CMY


@pytest.mark.parametrize("name", list(CORNERS))
def test_cmy_of_cube_corner_is_its_complement(name):
    assert tuple(rgb_to_cmy(CORNERS[name])) == CORNERS[COMPLEMENT[name]]
    assert tuple(cmy_to_rgb(CORNERS[COMPLEMENT[name]])) == CORNERS[name]


@given(signed_rgb)
def test_cmy_round_trip_including_hdr(rgb):
    close(cmy_to_rgb(rgb_to_cmy(rgb)), rgb, 1e-12)
    close(rgb_to_cmy(cmy_to_rgb(rgb)), rgb, 1e-12)


@given(hdr_rgb)
def test_cmy_is_one_minus_rgb(rgb):
    close(rgb_to_cmy(rgb), 1.0 - np.array(rgb), 1e-15)


# --------------------------------------------------------------------------
# YIQ


def test_yiq_matrix_is_ntsc_and_decode_is_its_inverse():
    expected = [[0.299, 0.587, 0.114], [0.596, -0.274, -0.322], [0.211, -0.523, 0.312]]
    assert YIQ_FROM_RGB.tolist() == expected
    close(YIQ_FROM_RGB @ RGB_FROM_YIQ, np.eye(3), 1e-14)
    close(RGB_FROM_YIQ, np.linalg.inv(np.array(expected)), 1e-15)
    assert not YIQ_FROM_RGB.flags.writeable and not RGB_FROM_YIQ.flags.writeable


def test_y_of_white_is_one():
    assert rgb_to_yiq([1.0, 1.0, 1.0])[0] == 1.0
    assert float(luminance([1.0, 1.0, 1.0])) == 1.0
    assert np.all(luminance(np.ones((3, 4, 3))) == 1.0)


@given(hdr)
def test_yiq_of_grey_has_no_chroma(g):
    y, i, q = rgb_to_yiq([g, g, g])
    assert y == pytest.approx(g, rel=1e-15, abs=1e-300)
    assert abs(i) <= 1e-15 * max(g, 1.0)
    assert abs(q) <= 1e-15 * max(g, 1.0)
    close(yiq_to_rgb([g, 0.0, 0.0]), [g, g, g], 1e-12)


@pytest.mark.parametrize(
    "rgb, yiq",
    [
        ((1, 0, 0), (0.299, 0.596, 0.211)),
        ((0, 1, 0), (0.587, -0.274, -0.523)),
        ((0, 0, 1), (0.114, -0.322, 0.312)),
    ],
)
def test_yiq_of_primaries_are_matrix_columns(rgb, yiq):
    close(rgb_to_yiq(rgb), yiq, 1e-15)
    close(yiq_to_rgb(yiq), rgb, 1e-12)


@given(unit_rgb)
def test_yiq_round_trip(rgb):
    close(yiq_to_rgb(rgb_to_yiq(rgb)), rgb, 1e-12)


@given(hdr_rgb)
def test_yiq_round_trip_hdr(rgb):
    back = yiq_to_rgb(rgb_to_yiq(rgb))
    np.testing.assert_allclose(back, rgb, rtol=1e-12, atol=1e-12 * max(max(rgb), 1.0))


@given(signed_rgb)
def test_rgb_round_trip_from_yiq(yiq):
    back = rgb_to_yiq(yiq_to_rgb(yiq))
    np.testing.assert_allclose(back, yiq, rtol=1e-12, atol=1e-12 * max(max(map(abs, yiq)), 1.0))


@given(hdr_rgb)
def test_luminance_is_y_of_yiq(rgb):
    assert float(luminance(rgb)) == rgb_to_yiq(rgb)[0]
    assert float(luminance(rgb)) == pytest.approx(
        0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2], rel=1e-12, abs=1e-300
    )


def test_luminance_shape():
    assert luminance(np.zeros((4, 5, 3))).shape == (4, 5)
    assert luminance([0.2, 0.4, 0.6]).shape == ()


# --------------------------------------------------------------------------
# HSV


@pytest.mark.parametrize(
    "name, hue",
    [("red", 0), ("yellow", 60), ("green", 120), ("cyan", 180), ("blue", 240), ("magenta", 300)],
)
def test_hsv_of_pure_hues(name, hue):
    h, s, v = rgb_to_hsv(CORNERS[name])
    assert (h, s, v) == (hue, 1.0, 1.0)
    close(hsv_to_rgb((hue, 1.0, 1.0)), CORNERS[name], 1e-15)


@pytest.mark.parametrize("g", [0.0, 0.25, 1.0, 7.5])
def test_hsv_of_grey_has_zero_hue_and_saturation(g):
    assert tuple(rgb_to_hsv([g, g, g])) == (0.0, 0.0, g)
    close(hsv_to_rgb((123.0, 0.0, g)), [g, g, g], 1e-15)


def test_hsv_hdr_value_exceeds_one():
    assert tuple(rgb_to_hsv([4.0, 2.0, 0.0])) == (30.0, 1.0, 4.0)
    close(hsv_to_rgb((30.0, 1.0, 4.0)), [4.0, 2.0, 0.0], 1e-15)


def test_hsv_hue_wraps():
    for h in (-120.0, 240.0, 600.0, -480.0):
        close(hsv_to_rgb((h, 1.0, 1.0)), [0, 0, 1], 1e-12)
    close(hsv_to_rgb((360.0, 1.0, 1.0)), [1, 0, 0], 1e-12)
    close(hsv_to_rgb((-1e-20, 1.0, 1.0)), [1, 0, 0], 1e-12)


def test_hsv_hue_stays_below_360_for_nearly_red_magenta():
    # (g - b)/C = -1e-17 rounds to 6 under mod; H must come back as 0, not 360.
    h, s, v = rgb_to_hsv([1.0, 0.0, 1e-17])
    assert 0.0 <= h < 360.0
    assert hue_distance(h, 0.0) < 1e-9


def test_hsv_negative_component_keeps_round_trip():
    rgb = [1.0, 0.5, -0.25]
    h, s, v = rgb_to_hsv(rgb)
    assert s > 1.0 and v == 1.0
    close(hsv_to_rgb((h, s, v)), rgb, 1e-12)


@given(unit_rgb)
def test_hsv_matches_colorsys(rgb):
    h, s, v = rgb_to_hsv(rgb)
    ch, cs, cv = colorsys.rgb_to_hsv(*rgb)
    assert hue_distance(h, ch * 360.0) < 1e-9
    assert s == pytest.approx(cs, abs=1e-12)
    assert v == cv


@given(unit_rgb)
def test_hsv_ranges(rgb):
    h, s, v = rgb_to_hsv(rgb)
    assert 0.0 <= h < 360.0
    assert 0.0 <= s <= 1.0
    assert v == max(rgb)


@given(unit_rgb)
def test_hsv_round_trip(rgb):
    close(hsv_to_rgb(rgb_to_hsv(rgb)), rgb, 1e-12)


@given(hdr_rgb)
def test_hsv_round_trip_hdr(rgb):
    back = hsv_to_rgb(rgb_to_hsv(rgb))
    np.testing.assert_allclose(back, rgb, rtol=1e-12, atol=1e-12 * max(max(rgb), 1.0))


@given(st.floats(0.0, 360.0, exclude_max=True), st.floats(1e-3, 1.0), st.floats(1e-3, 1e3))
def test_rgb_round_trip_from_hsv(h, s, v):
    h2, s2, v2 = rgb_to_hsv(hsv_to_rgb((h, s, v)))
    assert hue_distance(h2, h) < 1e-6
    assert s2 == pytest.approx(s, rel=1e-9)
    assert v2 == pytest.approx(v, rel=1e-12)


# --------------------------------------------------------------------------
# Vectorisation


FUNCTIONS = [rgb_to_cmy, cmy_to_rgb, rgb_to_yiq, yiq_to_rgb, rgb_to_hsv, hsv_to_rgb]


@pytest.mark.parametrize("fn", FUNCTIONS, ids=lambda f: f.__name__)
@given(image=images)
def test_image_gives_per_pixel_results(fn, image):
    whole = fn(image)
    assert whole.shape == image.shape and whole.dtype == np.float64
    height, width, _ = image.shape
    per_pixel = np.array([[fn(image[y, x]) for x in range(width)] for y in range(height)])
    np.testing.assert_array_equal(whole, per_pixel)


def test_luminance_image_gives_per_pixel_results():
    image = np.random.default_rng(3).uniform(0.0, 5.0, (6, 7, 3))
    per_pixel = np.array([[float(luminance(p)) for p in row] for row in image])
    np.testing.assert_array_equal(luminance(image), per_pixel)


def test_functions_accept_lists_and_ints():
    assert rgb_to_hsv([[0, 0, 1]]).tolist() == [[240.0, 1.0, 1.0]]
    assert rgb_to_cmy((1, 0, 0)).dtype == np.float64


@pytest.mark.parametrize("fn", FUNCTIONS + [luminance], ids=lambda f: f.__name__)
def test_functions_reject_wrong_last_axis(fn):
    with pytest.raises(ValueError):
        fn(np.zeros((4, 2)))
    with pytest.raises(ValueError):
        fn(1.0)


# --------------------------------------------------------------------------
# Extra EXR channels


def test_colour_channels_table():
    assert COLOUR_CHANNELS == {
        "yiq": ("Y", "I", "Q"),
        "hsv": ("H", "S", "V"),
        "cmy": ("C", "M", "Y"),
    }


@pytest.mark.parametrize(
    "model, fn", [("yiq", rgb_to_yiq), ("hsv", rgb_to_hsv), ("cmy", rgb_to_cmy)]
)
def test_extra_channels(model, fn):
    image = np.random.default_rng(7).uniform(0.0, 3.0, (4, 6, 3))
    names, data = extra_channels(image, model)
    assert names == tuple(f"{model}.{c}" for c in COLOUR_CHANNELS[model])
    assert data.dtype == np.float32 and data.shape == image.shape
    np.testing.assert_allclose(data, fn(image), rtol=1e-6, atol=1e-6)


def test_extra_channel_names_do_not_clash():
    names = [n for model in COLOUR_CHANNELS for n in extra_channels(np.zeros((1, 1, 3)), model)[0]]
    assert len(names) == len(set(names)) == 9
    assert "yiq.Y" in names and "cmy.Y" in names


def test_extra_channels_unknown_model():
    with pytest.raises(ValueError, match="lab"):
        extra_channels(np.zeros((2, 2, 3)), "lab")


# --------------------------------------------------------------------------
# sRGB transfer function


def test_srgb_eotf_known_values():
    assert srgb_to_linear(0.0) == 0.0
    assert srgb_to_linear(1.0) == pytest.approx(1.0, abs=1e-15)
    assert srgb_to_linear(0.04045) == pytest.approx(0.04045 / 12.92)
    assert srgb_to_linear(128 / 255) == pytest.approx(0.21586050011389926, rel=1e-12)
    # The two pieces meet (the exact sRGB constants are continuous to ~1e-8).
    assert srgb_to_linear(0.04045 + 1e-12) == pytest.approx(0.04045 / 12.92, rel=1e-6)


@given(unit)
def test_srgb_round_trip(c):
    # The standard's two thresholds (0.04045 decoded, 0.0031308 encoded) do not
    # quite coincide, so values right at the join come back within ~3e-8.
    assert float(linear_to_srgb(srgb_to_linear(c))) == pytest.approx(c, abs=1e-7)


# --------------------------------------------------------------------------
# parse_colour: accepted forms


def hex_to_linear(code: str) -> tuple[float, ...]:
    def eotf(c: float) -> float:
        return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4

    return tuple(eotf(int(code[i : i + 2], 16) / 255) for i in (1, 3, 5))


def assert_colour(result, expected, tol=1e-12):
    assert isinstance(result, tuple) and len(result) == 3
    assert all(type(x) is float for x in result)
    close(result, expected, tol)


@pytest.mark.parametrize(
    "value, expected",
    [
        ([0.2, 0.4, 0.6], (0.2, 0.4, 0.6)),
        ((1, 2, 3), (1.0, 2.0, 3.0)),
        ([0, 0, 0], (0.0, 0.0, 0.0)),
        ([10.0, 20.0, 0.5], (10.0, 20.0, 0.5)),
        (np.array([0.1, 0.2, 0.3]), (0.1, 0.2, 0.3)),
        (0.5, (0.5, 0.5, 0.5)),
        (2, (2.0, 2.0, 2.0)),
        (0, (0.0, 0.0, 0.0)),
        ({"hsv": [0, 1, 1]}, (1.0, 0.0, 0.0)),
        ({"hsv": [120, 1, 0.5]}, (0.0, 0.5, 0.0)),
        ({"hsv": [-120, 1, 1]}, (0.0, 0.0, 1.0)),
        ({"hsv": [60, 1, 5]}, (5.0, 5.0, 0.0)),
        ({"hsv": [200, 0, 0.3]}, (0.3, 0.3, 0.3)),
        ({"cmy": [0, 1, 1]}, (1.0, 0.0, 0.0)),
        ({"cmy": [0.25, 0.5, 1.0]}, (0.75, 0.5, 0.0)),
        ({"yiq": [1, 0, 0]}, (1.0, 1.0, 1.0)),
        ({"yiq": [0.299, 0.596, 0.211]}, (1.0, 0.0, 0.0)),
        ("#ff0000", (1.0, 0.0, 0.0)),
        ("#FF0000", (1.0, 0.0, 0.0)),
        ("#f00", (1.0, 0.0, 0.0)),
        ("#000", (0.0, 0.0, 0.0)),
        ("#ffffff", (1.0, 1.0, 1.0)),
        ("#808080", (0.21586050011389926,) * 3),
        ("#abc", hex_to_linear("#aabbcc")),
        ("cornflowerblue", hex_to_linear("#6495ed")),
        ("CornflowerBlue", hex_to_linear("#6495ed")),
        ("rebeccapurple", hex_to_linear("#663399")),
        ("red", (1.0, 0.0, 0.0)),
        ("grey", (0.21586050011389926,) * 3),
        ("gray", (0.21586050011389926,) * 3),
        ("white", (1.0, 1.0, 1.0)),
    ],
)
def test_parse_colour_accepts(value, expected):
    assert_colour(parse_colour(value, "materials.m.diffuse"), expected)


def test_808080_is_about_0_2158_linear():
    r, g, b = parse_colour("#808080", "x")
    assert r == g == b == pytest.approx(0.2158, abs=1e-4)


@given(unit_rgb)
def test_parse_yiq_of_a_colour_gives_it_back(rgb):
    yiq = rgb_to_yiq(rgb).tolist()
    assert_colour(parse_colour({"yiq": yiq}, "x"), rgb, 1e-9)


@given(unit_rgb)
def test_parse_hsv_of_a_colour_gives_it_back(rgb):
    hsv = rgb_to_hsv(rgb).tolist()
    assert_colour(parse_colour({"hsv": hsv}, "x"), rgb, 1e-9)


def test_css_table_has_all_148_level_4_names():
    assert len(CSS_COLOURS) == 148
    for name, code in [
        ("aliceblue", "#f0f8ff"),
        ("rebeccapurple", "#663399"),
        ("darkslategrey", "#2f4f4f"),
        ("darkslategray", "#2f4f4f"),
        ("yellowgreen", "#9acd32"),
        ("aqua", "#00ffff"),
        ("fuchsia", "#ff00ff"),
    ]:
        assert CSS_COLOURS[name] == code
    assert all(name == name.lower() for name in CSS_COLOURS)
    assert all(len(code) == 7 and code.startswith("#") for code in CSS_COLOURS.values())


@pytest.mark.parametrize("name", sorted(CSS_COLOURS))
def test_every_css_name_parses_to_its_hex(name):
    assert parse_colour(name, "x") == parse_colour(CSS_COLOURS[name], "x")


# --------------------------------------------------------------------------
# parse_colour: errors

WHERE = "materials.red.diffuse"


@pytest.mark.parametrize(
    "value, fragment",
    [
        ("reddish", "reddish"),
        ("notacolour", "notacolour"),
        ("", '""'),
        ("#ff00", "#ff00"),
        ("#ff00000", "#ff00000"),
        ("#gg0000", "#gg0000"),
        ("#", '"#"'),
        ("# ff000", "# ff000"),
        ([1, 2], "[1, 2]"),
        ([1, 2, 3, 4], "4 items"),
        ([], "0 items"),
        ([1, -1, 0], "[1, -1, 0]"),
        ([1, float("nan"), 0], "nan"),
        ([1, float("inf"), 0], "inf"),
        ([1, "a", 2], '"a"'),
        ([1, True, 2], "true"),
        ([[1], 2, 3], "[1]"),
        (-0.5, "-0.5"),
        (float("nan"), "nan"),
        (float("inf"), "inf"),
        (True, "true"),
        (None, "None"),
        ({"hsv": [0, 1, 1], "cmy": [0, 0, 0]}, "2 keys"),
        ({}, "0 keys"),
        ({"rgb": [1, 1, 1]}, '"rgb"'),
        ({"hsv": [0, 1]}, "2 items"),
        ({"hsv": "red"}, '"red"'),
        ({"hsv": [0, 1.5, 1]}, "0 ≤ s ≤ 1"),
        ({"hsv": [0, -0.1, 1]}, "0 ≤ s ≤ 1"),
        ({"hsv": [0, 1, -1]}, "v ≥ 0"),
        ({"hsv": [float("inf"), 1, 1]}, "finite"),
        ({"cmy": [0, 0, 1.5]}, "[0, 1]"),
        ({"cmy": [-0.5, 0, 0]}, "[0, 1]"),
        ({"cmy": [0, float("nan"), 0]}, "finite"),
        ({"yiq": [0, 1, 0]}, "gamut"),
        ({"yiq": [-1, 0, 0]}, "gamut"),
        ({"yiq": [1, 0, float("nan")]}, "finite"),
        ({"yiq": [1, 0]}, "2 items"),
        (3 + 0j, "complex"),
        (b"red", "bytes"),
        (object(), "object"),
    ],
)
def test_parse_colour_rejects(value, fragment):
    with pytest.raises(ColourError) as info:
        parse_colour(value, WHERE)
    message = str(info.value)
    assert message.startswith(f"{WHERE}") and ": expected " in message
    assert fragment in message
    assert isinstance(info.value, ValueError)


def test_unknown_name_message_and_suggestions():
    with pytest.raises(ColourError) as info:
        parse_colour("reddish", WHERE)
    message = str(info.value)
    assert message.startswith(
        f"{WHERE}: expected a colour ([r, g, b], a number, {{hsv|cmy|yiq = [...]}}, "
        f'"#rrggbb" or a CSS colour name), got "reddish"'
    )
    assert 'did you mean "red"' in message


def test_misspelt_name_suggests_the_right_one():
    with pytest.raises(ColourError, match='"cornflowerblue"'):
        parse_colour("cornflowerblu", WHERE)
    with pytest.raises(ColourError, match='"lightgoldenrodyellow"'):
        parse_colour("lightgoldenyellow", WHERE)


def test_model_errors_name_the_model_in_where():
    with pytest.raises(ColourError) as info:
        parse_colour({"hsv": [0, 2, 1]}, WHERE)
    assert str(info.value).startswith(f"{WHERE}.hsv: expected [h, s, v]")


def test_wrong_length_message_says_what_was_expected():
    with pytest.raises(ColourError) as info:
        parse_colour([1, 2], WHERE)
    assert (
        str(info.value)
        == f"{WHERE}: expected [r, g, b] with exactly 3 numbers, got [1, 2] (2 items)"
    )


def test_colour_error_is_exported():
    assert colour.ColourError is ColourError
    assert issubclass(ColourError, ValueError)
    assert math.isclose(float(luminance(parse_colour("white", "x"))), 1.0)
