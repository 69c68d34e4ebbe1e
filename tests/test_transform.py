"""The 4x4 matrices of the course notes (unit 3) against their written equations."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from raytrace import transform as tf

angles = st.floats(-360, 360, allow_nan=False)
coords = st.floats(-100, 100, allow_nan=False)


def _apply(m, p):
    return tf.apply_points(m, np.array([p]))[0]


@settings(max_examples=50, deadline=None)
@given(coords, coords, coords, coords, coords, coords)
def test01_translation(x, y, z, tx, ty, tz):
    assert np.allclose(_apply(tf.translate([tx, ty, tz]), [x, y, z]), [x + tx, y + ty, z + tz])


@settings(max_examples=50, deadline=None)
@given(angles, coords, coords, coords)
def test02_rotations_match_the_equations(deg, x, y, z):
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    # about z: x' = x cos - y sin, y' = x sin + y cos
    assert np.allclose(
        _apply(tf.rotate_z(deg), [x, y, z]), [x * c - y * s, x * s + y * c, z], atol=1e-9
    )
    # about x: y' = y cos - z sin, z' = y sin + z cos
    assert np.allclose(
        _apply(tf.rotate_x(deg), [x, y, z]), [x, y * c - z * s, y * s + z * c], atol=1e-9
    )
    # about y (docs/course-notes.md): x' = x cos + z sin, z' = -x sin + z cos
    assert np.allclose(
        _apply(tf.rotate_y(deg), [x, y, z]), [x * c + z * s, y, -x * s + z * c], atol=1e-9
    )


def test03_rotations_are_right_handed():
    assert np.allclose(_apply(tf.rotate_z(90), [1, 0, 0]), [0, 1, 0])
    assert np.allclose(_apply(tf.rotate_x(90), [0, 1, 0]), [0, 0, 1])
    assert np.allclose(_apply(tf.rotate_y(90), [0, 0, 1]), [1, 0, 0])


def test04_scaling():
    assert np.allclose(_apply(tf.scale([2, 3, 4]), [1, 1, 1]), [2, 3, 4])
    assert np.allclose(_apply(tf.scale(2), [1, -1, 0.5]), [2, -2, 1])


def test05_composition_in_the_order_written():
    # rotate then translate differs from translate then rotate
    a = tf.compose(tf.rotate_z(90), tf.translate([1, 0, 0]))
    b = tf.compose(tf.translate([1, 0, 0]), tf.rotate_z(90))
    assert np.allclose(_apply(a, [1, 0, 0]), [1, 1, 0])
    assert np.allclose(_apply(b, [1, 0, 0]), [0, 2, 0])


@settings(max_examples=30, deadline=None)
@given(st.lists(st.floats(-3, 3, allow_nan=False), min_size=9, max_size=9))
def test06_normals_by_inverse_transpose_stay_perpendicular(vals):
    m = np.eye(4)
    m[:3, :3] = np.array(vals).reshape(3, 3) + 4 * np.eye(3)  # keep it invertible
    if abs(np.linalg.det(m[:3, :3])) < 1e-3:
        return
    t = np.array([[1.0, 2.0, -0.5]])  # a tangent ...
    n = np.array([[2.0, -1.0, 0.0]])  # ... and a normal perpendicular to it
    t2 = tf.apply_vectors(m, t)
    n2 = tf.apply_normals(m, n)
    assert abs((t2 @ n2.T).item()) < 1e-9 * max(1, np.abs(t2).max())
    assert np.isclose(np.linalg.norm(n2), 1.0)


def test07_look_at_frame_rejects_degenerate_views():
    with pytest.raises(ValueError):
        tf.look_at_frame([0, 0, 0], [0, 0, 0], [0, 1, 0])
    with pytest.raises(ValueError):
        tf.look_at_frame([0, 0, 0], [0, 5, 0], [0, 1, 0])
    r, u, f = tf.look_at_frame([0, 0, 5], [0, 0, 0], [0, 1, 0])
    assert np.allclose(r, [1, 0, 0]) and np.allclose(u, [0, 1, 0]) and np.allclose(f, [0, 0, -1])
