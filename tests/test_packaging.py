"""The package as a wheel: built with ``pip wheel``, installed outside the checkout, it
finds its data (the teapot patch table, through importlib.resources) and builds the
teapot scene's geometry.  (A full render from a fresh venv is in the closing check of
the renovation; here the installed copy runs on this venv's dependencies.)"""

import subprocess
import sys
import zipfile

from conftest import ROOT, SCENES

CHECK = r"""
import sys
from pathlib import Path
import raytrace, raytrace.geometry as g
from raytrace.geometry.bezier import teapot_patches
from raytrace.scene import load_scene
here = Path(raytrace.__file__).resolve()
assert here.is_relative_to(Path(sys.argv[1]).resolve()), here
assert teapot_patches().shape == (32, 4, 4, 3)
geo = g.build(load_scene(sys.argv[2]))
assert len(geo.faces) > 1000
print("ok", len(geo.faces))
"""


def test01_wheel_installs_and_finds_its_data(tmp_path):
    wheels = tmp_path / "wheels"
    r = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(wheels), str(ROOT)],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr[-2000:]
    (whl,) = wheels.glob("raytrace-*.whl")
    names = zipfile.ZipFile(whl).namelist()
    assert "raytrace/geometry/data/teapot.bpt" in names
    assert not any(n.startswith(("tests/", "scenes/", "benchmarks/")) for n in names)
    target = tmp_path / "site"
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "install",
            "--no-deps",
            "-q",
            "--target",
            str(target),
            str(whl),
        ],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr[-2000:]
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    import shutil

    shutil.copytree(SCENES, elsewhere / "scenes")
    r = subprocess.run(
        [sys.executable, "-c", CHECK, str(target), str(elsewhere / "scenes" / "teapot.toml")],
        capture_output=True,
        text=True,
        cwd=elsewhere,
        env={"PYTHONPATH": str(target), "PATH": "/usr/bin:/bin"},
    )
    assert r.returncode == 0 and r.stdout.startswith("ok"), r.stderr[-2000:]
