"""Keyframed motion along curves, frame numbering, and resumable frame rendering."""

import numpy as np
import pytest

from raytrace.cli import main
from raytrace.errors import SceneError
from raytrace.film import image_info
from raytrace.scene import animate as A
from raytrace.scene import scene_from_dict


def _scene(camera_path=None, object_path=None, frames=5):
    cam = {"type": "perspective", "position": [0, 1, 6], "look_at": [0, 0, 0], "fov": 40}
    if camera_path:
        cam["path"] = camera_path
    obj = {"type": "box", "material": "m"}
    if object_path:
        obj["path"] = object_path
    return scene_from_dict(
        {
            "render": {"width": 24, "height": 16, "spp": 1},
            "animation": {"frames": frames},
            "camera": cam,
            "materials": {"m": {"diffuse": 0.5}},
            "lights": [{"type": "point", "position": [0, 4, 4], "intensity": 20}],
            "objects": [obj],
        },
        "anim.toml",
    )


PTS = [[-2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [2.0, 0.0, 1.0], [3.0, 1.0, -1.0]]


@pytest.mark.parametrize("curve", ["bezier", "bspline"])
def test01_paths_start_and_end_at_their_end_points(curve):
    s = _scene(camera_path={"curve": curve, "points": PTS})
    assert np.allclose(A.scene_at(s, 0).camera.position, PTS[0])
    assert np.allclose(A.scene_at(s, 4).camera.position, PTS[-1])
    mid = A.scene_at(s, 2).camera
    assert np.allclose(np.linalg.norm(mid.forward), 1) and not np.allclose(mid.position, PTS[0])
    assert np.allclose(mid.forward, (np.zeros(3) - mid.position) / np.linalg.norm(mid.position))


def test02_tangent_orientation_follows_the_direction_of_travel():
    s = _scene(
        camera_path={"curve": "bezier", "points": PTS[:2], "orient": "tangent"},
        object_path={"curve": "bezier", "points": [[0, 0, 0], [1, 1, 0]], "orient": "tangent"},
    )
    f = A.scene_at(s, 2)
    d = np.array(PTS[1]) - PTS[0]
    assert np.allclose(f.camera.forward, d / np.linalg.norm(d))
    m = f.objects[0].transform
    assert np.allclose(
        m[:3, :3] @ [0, 0, 1], np.array([1, 1, 0]) / np.sqrt(2)
    )  # local +z along travel
    assert np.allclose(m[:3, 3], [0.5, 0.5, 0])


def test03_start_end_hold_the_path():
    s = _scene(
        object_path={"curve": "bezier", "points": [[0, 0, 0], [4, 0, 0]], "start": 0.5, "end": 1.0}
    )
    assert np.allclose(A.scene_at(s, 1).objects[0].transform[:3, 3], [0, 0, 0])
    assert np.allclose(A.scene_at(s, 3).objects[0].transform[:3, 3], [2, 0, 0])


def test04_path_errors_name_the_key():
    with pytest.raises(SceneError, match=r"camera\.path\.points: expected a list"):
        _scene(camera_path={"curve": "bezier", "points": [[0, 0]]})
    with pytest.raises(SceneError, match=r"objects\[0\]\.path\.order"):
        _scene(object_path={"curve": "bspline", "points": PTS, "order": 9})
    with pytest.raises(SceneError, match=r"objects\[0\]\.path\.speed: unknown key"):
        _scene(object_path={"curve": "bspline", "points": PTS, "speed": 2})


def test05_frame_numbers():
    assert A.parse_frames("0:5", 5) == range(0, 5)
    assert A.parse_frames("3:", 5) == range(3, 5)
    # past the last frame: refused (it would render copies of the last pose)
    for bad in ("0:120", "5", "99999999999999"):
        with pytest.raises(ValueError) as e:
            A.parse_frames(bad, 5)
        assert f"--frames {bad}: the scene has 5 frames (0..4)" in str(e.value)
    with pytest.raises(ValueError, match=r"the scene has 1 frame \(0\)"):
        A.parse_frames("1", 1)
    assert A.parse_frames("2", 5) == range(2, 3)
    assert A.parse_frames(":", 5) == range(0, 5)
    for bad in ("a:b", "5:2", ""):
        with pytest.raises(ValueError):
            A.parse_frames(bad, 5)
    assert A.frame_path("out/frame_####.exr", 7) == "out/frame_0007.exr"
    with pytest.raises(ValueError):
        A.frame_path("out/frame.exr", 7)


def test06_cli_frames_resume(tmp_path, capsys):
    scene = tmp_path / "a.toml"
    scene.write_text("""
[render]
width = 16
height = 12
spp = 1
[animation]
frames = 4
[camera]
type = "perspective"
position = [0, 1, 6]
look_at = [0, 0, 0]
[materials.m]
diffuse = 0.5
[[lights]]
type = "point"
position = [0, 4, 4]
intensity = 20
[[objects]]
type = "sphere"
material = "m"
path = { curve = "bezier", points = [[-1, 0, 0], [1, 0, 0]] }
""")
    out = str(tmp_path / "out" / "f_##.exr")
    assert main(["render", str(scene), "--frames", "0:2", "-o", out, "-q"]) == 0
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["f_00.exr", "f_01.exr"]
    first = (tmp_path / "out" / "f_00.exr").stat().st_mtime_ns
    assert main(["render", str(scene), "--frames", "0:", "-o", out, "-q"]) == 0
    assert "2 rendered, 2 already done" in capsys.readouterr().err
    assert (tmp_path / "out" / "f_00.exr").stat().st_mtime_ns == first
    # an empty file (not one of ours: they are written whole) is rendered again
    (tmp_path / "out" / "f_01.exr").write_bytes(b"")
    assert main(["render", str(scene), "--frames", "0:", "-o", out, "-q"]) == 0
    assert "1 rendered, 3 already done" in capsys.readouterr().err
    assert (tmp_path / "out" / "f_01.exr").stat().st_size > 0
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [
        "f_00.exr",
        "f_01.exr",
        "f_02.exr",
        "f_03.exr",
    ]
    assert (
        main(["render", str(scene), "--frames", "0:2", "-o", str(tmp_path / "nohash.exr"), "-q"])
        == 2
    )
    # frames of another size, or a file that is no image, are neither done nor replaced
    f0 = tmp_path / "out" / "f_00.exr"
    before = f0.read_bytes()
    capsys.readouterr()
    assert main(["render", str(scene), "--frames", "0:", "-o", out, "-q", "--width", "20"]) == 2
    assert f"{f0}: is 16x12, this run renders 20x12 frames; remove it or rerun with --force" in (
        capsys.readouterr().err
    )
    assert f0.read_bytes() == before
    (tmp_path / "out" / "f_02.exr").write_bytes(b"not an image")
    assert main(["render", str(scene), "--frames", "0:", "-o", out, "-q"]) == 2
    assert "f_02.exr: is no image, this run renders 16x12 frames" in capsys.readouterr().err
    assert (tmp_path / "out" / "f_02.exr").read_bytes() == b"not an image"
    argv = ["render", str(scene), "--frames", "0:", "-o", out, "-q", "--width", "20", "--force"]
    assert main(argv) == 0
    assert "4 rendered, 0 already done" in capsys.readouterr().err
    assert image_info(f0) == image_info(tmp_path / "out" / "f_02.exr") == ("openexr", 20, 12)
    # a run that asks for previews the frames lack renders those frames again (an
    # outside user's finding: "0 rendered, 2 already done", and no previews written)
    argv = ["render", str(scene), "--frames", "0:2", "-o", out, "-q", "--width", "20"]
    assert main(argv + ["--channels", "cmy"]) == 0
    assert "2 rendered, 0 already done" in capsys.readouterr().err
    assert (tmp_path / "out" / "f_01.cmy.C.png").is_file()
    (tmp_path / "out" / "f_01.cmy.Y.png").unlink()
    assert main(argv + ["--channels", "cmy"]) == 0
    assert "1 rendered, 1 already done" in capsys.readouterr().err
    assert (tmp_path / "out" / "f_01.cmy.Y.png").is_file()
    assert main(argv) == 0  # without them, the frames are done
    assert "0 rendered, 2 already done" in capsys.readouterr().err
    # a frame cut short (an interrupted copy: its header reads) is not taken for done
    # (an outside user's finding: "1 already done")
    f1 = tmp_path / "out" / "f_01.exr"
    f1.write_bytes(f1.read_bytes()[:-200])
    assert main(argv) == 2
    assert f"{f1}: is cut short (its last rows do not read" in capsys.readouterr().err


def test07_duration_gives_the_frame_count():
    s = scene_from_dict(
        {
            "camera": {"type": "perspective", "position": [0, 0, 5], "look_at": [0, 0, 0]},
            "animation": {"duration": 2.0, "fps": 12},
        },
        "d.toml",
    )
    assert s.animation.frames == 25
    with pytest.raises(SceneError, match=r"animation\.duration: give either frames"):
        scene_from_dict(
            {
                "camera": {"type": "perspective", "position": [0, 0, 5], "look_at": [0, 0, 0]},
                "animation": {"duration": 2.0, "frames": 3},
            },
            "d.toml",
        )


def test08_an_animated_scene_renders_as_frame_0():
    from conftest import SCENES

    from raytrace.renderer import render
    from raytrace.scene import load_scene

    s = load_scene(SCENES / "animation.toml")
    assert A.has_paths(s) and s.animation.frames == 49
    still = A.scene_at(s, 0)
    assert not A.has_paths(still)
    a = render(s, width=32, height=24, spp=1).image
    b = render(still, width=32, height=24, spp=1).image
    c = render(A.scene_at(s, 30), width=32, height=24, spp=1).image
    again = render(A.scene_at(still, 30), width=32, height=24, spp=1).image  # a still stays still
    assert np.array_equal(a, b) and np.array_equal(a, again) and not np.array_equal(a, c)
