"""``raytrace explain --matrices``: transform steps with running products, the camera's
viewing and projection matrices, and vanishing points that far points really approach."""

import numpy as np
import pytest
from conftest import SCENES

from raytrace import camera as cam_mod
from raytrace.cli.explain import explain_matrices
from raytrace.scene import load_scene, scene_from_dict


def _cam_scene(position, look_at, cam_type="perspective", steps=(), tmp=None):
    cam = {"type": cam_type, "position": position, "look_at": look_at}
    if cam_type != "perspective":
        cam["view_height"] = 4.0
    data = {
        "render": {"width": 200, "height": 100},
        "camera": cam,
        "materials": {"m": {"diffuse": 0.5}},
        "objects": [{"type": "box", "material": "m", "transform": list(steps)}],
    }
    if tmp is None:
        return scene_from_dict(data, "t.toml")
    import tomli_w

    (tmp / "t.toml").write_text(tomli_w.dumps(data))
    return load_scene(tmp / "t.toml")


@pytest.mark.parametrize(
    "position, count, missing",
    [
        ([0.0, 0.0, 8.0], 1, {"x", "y"}),  # looking straight down -z: one-point
        ([6.0, 0.0, 6.0], 2, {"y"}),  # turned about y, level: two-point
        ([6.0, 5.0, 6.0], 3, set()),  # and tilted: three-point
    ],
)
def test_vanishing_points_are_where_far_points_go(position, count, missing):
    s = _cam_scene(position, [0.0, 0.0, 0.0])
    vps = cam_mod.vanishing_points(s.camera)
    assert {k for k, v in vps.items() if v is None} == missing
    assert f"{count}-point perspective" in explain_matrices(s)
    axes = {"x": [1.0, 0, 0], "y": [0, 1.0, 0], "z": [0, 0, 1.0]}
    for k, v in vps.items():
        far = np.array([[0.3, -0.2, 0.1]]) + 1e7 * np.array([axes[k]])
        back = np.array([[0.3, -0.2, 0.1]]) - 1e7 * np.array([axes[k]])
        # one of the two directions lies in front of the eye and converges on the point
        xy = [cam_mod.project(s.camera, p)[0] for p in (far, back)]
        front = [q for q in xy if q[2] < 0]  # view z < 0: in front
        if v is None:  # parallel to the view plane: both ends stay far from any point
            assert all(max(abs(q[0]), abs(q[1])) > 1e3 for q in xy) or not front
        else:
            assert front and np.allclose(front[0][:2], v, atol=1e-5)


def test_parallel_camera_has_no_vanishing_points():
    s = _cam_scene([5.0, 4.0, 3.0], [0.0, 0.0, 0.0], cam_type="orthographic")
    assert all(v is None for v in cam_mod.vanishing_points(s.camera).values())
    assert "vanishing" not in explain_matrices(s)


def test_steps_and_running_products(tmp_path):
    steps = [{"scale": 2.0}, {"rotate": {"axis": [0, 1, 0], "angle": 90}},
             {"translate": [1, 2, 3]}]  # fmt: skip
    s = _cam_scene([0.0, 0.0, 8.0], [0.0, 0.0, 0.0], steps=steps, tmp=tmp_path)
    text = explain_matrices(s)
    assert (
        text.index("step 1: scale = 2.0")
        < text.index("step 2: rotate")
        < text.index("step 3: translate = [1, 2, 3]")
    )
    assert "product after step 3" in text and "composite (object to world)" in text
    # the composite printed last is the object's transform the renderer uses
    block = text.split("composite (object to world):")[1].split("camera")[0]
    rows = [[float(x) for x in line.strip(" []").split()] for line in block.strip().splitlines()]
    assert np.allclose(rows, s.objects[0].transform, atol=1e-4)


def test_cli(capsys, tmp_path):
    from raytrace.cli import main

    assert main(["explain", str(SCENES / "whitted.toml"), "--matrices", "--object", "1"]) == 0
    out = capsys.readouterr().out
    assert "objects[1] mirror ball (sphere)" in out and "objects[0]" not in out
    for argv, msg in [
        (["explain", str(SCENES / "whitted.toml"), "--matrices", "--object", "nope"],
         "--object nope: no such object"),
        (["explain", str(SCENES / "whitted.toml")], "say what to explain"),
    ]:  # fmt: skip
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert msg in err and len(err.strip().splitlines()) == 1
    s = load_scene(SCENES / "whitted.toml")
    assert "2-point perspective" in explain_matrices(s)


def test_painter_log_cli(capsys, tmp_path):
    from raytrace.cli import main

    assert main(["explain", str(SCENES / "shading.toml"), "--painter", "--limit", "40",
                 "--width", "48", "--height", "36"]) == 0  # fmt: skip
    out = capsys.readouterr().out.splitlines()
    head = out[0]
    assert head.startswith("painter's algorithm at 48x36:") and "pairs tested" in head
    counts = [ln for ln in out if ln.strip().startswith("test ")]
    assert len(counts) == 5
    n_pairs = int(head.split(" pairs tested")[0].split()[-1].replace(",", ""))
    assert sum(int(ln.split()[2].replace(",", "")) for ln in counts) == n_pairs
    events = out[out.index(next(ln for ln in out if ln.startswith("events"))) + 1 :]
    assert 0 < len(events) <= 40
    assert all(ln.lstrip().split()[0] in ("paint", "S", "swap:", "split") for ln in events)
    with pytest.raises(SystemExit) as e:  # argparse's own exit
        main(["explain", str(SCENES / "shading.toml"), "--painter", "--limit", "-1"])
    assert e.value.code == 2 and "--limit: expected an integer" in capsys.readouterr().err
