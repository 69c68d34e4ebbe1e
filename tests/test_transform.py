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


def test07b_coinciding_is_relative_to_the_points_size():
    """Sweep 10: "coincide" was |look_at - position| < 1e-12, so a camera 5e-13 from its
    look_at in a scene of tiny units was refused, while 1e-4 apart at 1e6 (a direction
    good to about 1e-6 only) passed.  Now it is 1e-9 of the points' size."""
    for p, at in (([0, 0, 5e-13], [0, 0, 0]), ([3e-30, 0, 5e-30], [3e-30, 0, 0])):
        assert np.allclose(tf.look_at_frame(p, at, [0, 1, 0])[2], [0, 0, -1])
    for p, at in (([1e6, 0, 0], [1e6, 0, 1e-4]), ([1, 2, 3], [1, 2, 3]), ([0] * 3, [0] * 3)):
        with pytest.raises(ValueError, match="coincide"):
            tf.look_at_frame(p, at, [0, 1, 0])
    assert np.allclose(tf.look_at_frame([1e6, 0, 0], [1e6, 0, 1e-2], [0, 1, 0])[2], [0, 0, 1])


# ---------------------------------------------------------------- named steps (issue 14)
@settings(max_examples=50, deadline=None)
@given(
    st.floats(-360, 360),
    st.lists(st.floats(-5, 5), min_size=3, max_size=3),
    st.sampled_from(["x", "y", "z"]),
)
def test_rotate_about_an_axis_through_a_point(deg, p, axis):
    """About a principal axis through p: the course's composite T(p) R T(-p); points on
    the axis stay put; lengths are kept; a general axis is its own fixed line."""
    u = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}[axis]
    r = getattr(tf, f"rotate_{axis}")(deg)
    expect = tf.compose(tf.translate(-np.asarray(p)), r, tf.translate(p))
    assert np.allclose(tf.rotate_axis(u, deg, p), expect, atol=1e-12)
    general = tf.rotate_axis([1.0, -2.0, 0.5], deg, p)
    on_axis = np.asarray(p) + 1.7 * np.array([1.0, -2.0, 0.5])
    assert np.allclose(_apply(general, on_axis), on_axis, atol=1e-9)
    assert np.isclose(np.linalg.det(general[:3, :3]), 1.0)
    assert np.allclose(general[:3, :3] @ general[:3, :3].T, np.eye(3), atol=1e-12)


def test_reflect_and_shear():
    assert np.allclose(tf.reflect(tf.PLANES["xy"]), tf.scale([1, 1, -1]))
    assert np.allclose(tf.reflect(tf.PLANES["yz"]), tf.scale([-1, 1, 1]))
    m = tf.reflect([1.0, 1.0, 0.0], [2.0, 0.0, 0.0])
    assert np.allclose(m @ m, np.eye(4))  # an involution
    assert np.allclose(_apply(m, [3.0, 1.0, 7.0]), [1.0, -1.0, 7.0])  # across x + y = 2
    assert np.isclose(np.linalg.det(m[:3, :3]), -1.0)
    sh = tf.shear({"xy": 0.5, "zx": -2.0})
    assert np.allclose(_apply(sh, [1.0, 2.0, 3.0]), [1.0 + 0.5 * 2.0, 2.0, 3.0 - 2.0 * 1.0])
    about = tf.shear({"xy": 0.5}, [0.0, 1.0, 0.0])
    assert np.allclose(_apply(about, [4.0, 1.0, 0.0]), [4.0, 1.0, 0.0])  # on the base line


def test_named_steps_in_scene_files():
    from raytrace import geometry
    from raytrace.errors import SceneError
    from raytrace.scene import scene_from_dict

    def build(*steps):
        s = scene_from_dict(
            {
                "camera": {"type": "perspective", "position": [0, 0, 9], "look_at": [0, 0, 0]},
                "materials": {"m": {"diffuse": 0.5}},
                "objects": [{"type": "box", "material": "m", "transform": list(steps)}],
            },
            "t.toml",
        )
        return s.objects[0].transform, geometry.build(s).mesh(0)

    m, _ = build({"rotate": {"axis": [0, 0, 1], "angle": 90, "about": [1, 0, 0]}})
    assert np.allclose(_apply(m, [2.0, 0.0, 0.0]), [1.0, 1.0, 0.0])
    m, mesh = build({"reflect": "yz"}, {"translate": [3, 0, 0]})
    assert np.allclose(m, tf.compose(tf.scale([-1, 1, 1]), tf.translate([3, 0, 0])))
    # a mirrored mesh keeps its faces wound outward (the winding is reversed for det < 0)
    c = mesh.vertices.mean(axis=0)
    p0, p1, p2 = (mesh.vertices[mesh.faces[:, k]] for k in range(3))
    out = np.einsum("ij,ij->i", np.cross(p1 - p0, p2 - p0), (p0 + p1 + p2) / 3 - c)
    assert np.all(out > 0)
    m, _ = build({"reflect": {"normal": [0, 1, 0], "point": [0, 2, 0]}})
    assert np.allclose(_apply(m, [0.0, 0.0, 0.0]), [0.0, 4.0, 0.0])
    m, _ = build({"shear": {"xz": 1.0}})
    assert np.allclose(_apply(m, [0.0, 0.0, 2.0]), [2.0, 0.0, 2.0])
    for step, key in [
        ({"rotate": {"axis": [0, 0, 0], "angle": 10}}, r"transform\[0\]\.rotate\.axis"),
        ({"rotate": {"axis": [0, 0, 1]}}, r"transform\[0\]\.rotate\.angle"),
        ({"rotate": 30}, r"transform\[0\]\.rotate: expected \{axis"),
        ({"reflect": "xw"}, r'transform\[0\]\.reflect: expected "xy"'),
        ({"reflect": {"normal": [0, 0, 0]}}, r"transform\[0\]\.reflect\.normal"),
        ({"shear": {}}, r"transform\[0\]\.shear: expected at least one"),
        ({"shear": {"xx": 1.0}}, r"transform\[0\]\.shear\.xx"),
        ({"rotat": {}}, r'did you mean "rotate"'),
    ]:
        with pytest.raises(SceneError, match=key):
            build(step)
