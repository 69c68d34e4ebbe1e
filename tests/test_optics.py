"""Snell, total internal reflection and Fresnel (Mitsuba 3's test values)."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from raytrace.shading.brdf import fresnel_dielectric, refract_direction


def test01_fresnel_normal_incidence():
    f, cos_t = fresnel_dielectric(1.0, 1.5)
    assert np.isclose(f, 0.04) and np.isclose(cos_t, 1.0)
    f2, _ = fresnel_dielectric(1.0, 1 / 1.5)
    assert np.isclose(f2, 0.04)


def test02_total_internal_reflection():
    critical = math.asin(1 / 1.5)
    f, cos_t = fresnel_dielectric(math.cos(critical + 0.01), 1 / 1.5)
    assert f == 1.0 and cos_t == 0.0
    f, cos_t = fresnel_dielectric(math.cos(critical - 0.01), 1 / 1.5)
    assert f < 1.0 and cos_t > 0.0


def test03_grazing_incidence_reflects_everything():
    f, _ = fresnel_dielectric(1e-9, 1.5)
    assert f > 0.999


def test04_brewster_angle_kills_p_polarisation():
    # at Brewster's angle r_p = 0, so F = r_s^2 / 2
    eta = 1.5
    theta = math.atan(eta)
    f, cos_t = fresnel_dielectric(math.cos(theta), eta)
    ci = math.cos(theta)
    rs = (ci - eta * cos_t) / (ci + eta * cos_t)
    assert np.isclose(f, rs * rs / 2)


@settings(max_examples=200, deadline=None)
@given(st.floats(0.01, 1.0), st.floats(1.01, 2.5))
def test05_snell_and_reciprocity(cos_i, eta):
    f, cos_t = fresnel_dielectric(cos_i, eta)
    assert 0 <= f <= 1
    sin_i = math.sqrt(1 - cos_i**2)
    sin_t = math.sqrt(max(0.0, 1 - cos_t**2))
    # (sin from sqrt(1 - cos^2) carries ~sqrt(machine eps) of rounding near normal incidence)
    assert np.isclose(sin_i, eta * sin_t, atol=1e-7)
    # the same interface crossed backwards reflects the same fraction
    f_back, cos_back = fresnel_dielectric(cos_t, 1 / eta)
    assert np.isclose(f, f_back, atol=1e-12) and np.isclose(cos_back, cos_i)
    # the refracted direction: unit, in the plane of incidence, at the Snell angle
    d = np.array([sin_i, -cos_i, 0.0])
    n = np.array([0.0, 1.0, 0.0])
    t = np.array(refract_direction(*d, *n, cos_i, cos_t, eta))
    assert np.isclose(np.linalg.norm(t), 1.0)
    assert np.isclose(-t[1], cos_t) and np.isclose(t[0], sin_i / eta, atol=1e-12) and t[2] == 0
