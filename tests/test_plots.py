"""Curve and surface pictures: what they draw is the curve the tessellators evaluate, the
basis is a partition of unity, and ``explain --curves`` writes a file per curved object."""

import numpy as np
import pytest
from conftest import SCENES

from raytrace.film import read_image
from raytrace.geometry import curves
from raytrace.geometry.plots import curve_data, plot_curve, plot_object, plot_surface
from raytrace.scene import load_scene

POLY = [[0, 0], [1, 2], [3, 2.5], [4, 0], [6, 1]]


@pytest.mark.parametrize(
    "kw",
    [
        {"kind": "bezier"},
        {"kind": "bspline", "k": 3},
        {"kind": "bspline", "k": 4, "knots": [0, 0, 0, 0, 1, 2, 2, 2, 2]},
        {"kind": "bspline", "k": 3, "weights": [1, 3, 1, 0.5, 1]},
    ],
)
def test_curve_data_is_the_curve_and_a_partition_of_unity(kw):
    d = curve_data(POLY, **kw)
    assert np.allclose(d["basis"].sum(axis=1), 1.0) and d["basis"].min() >= -1e-12
    P = np.array(POLY, float)
    if kw["kind"] == "bezier":
        expect = curves.bezier_eval(P, d["u"])
    else:
        expect = curves.bspline_eval(P, d["order"], d["knots"], d["u"], kw.get("weights"))
    assert np.allclose(d["points"], expect, atol=1e-12)
    # an open (clamped) curve starts and ends at its end points
    assert np.allclose(d["points"][0], P[0]) and np.allclose(d["points"][-1], P[-1])


def test_a_nurbs_circle_is_drawn_round(tmp_path):
    c = curves.nurbs_circle(2.0)
    d = plot_curve(c.ctrl, tmp_path / "c.png", "bspline", c.k, c.knots, c.weights)
    assert np.allclose(np.linalg.norm(d["points"], axis=1), 2.0, atol=1e-12)
    # negative control: the same polygon without its weights is not a circle
    d0 = curve_data(c.ctrl, "bspline", c.k, c.knots)
    assert np.abs(np.linalg.norm(d0["points"], axis=1) - 2.0).max() > 0.05
    px = read_image(tmp_path / "c.png")[0]
    assert px.shape[1] > 600 and np.ptp(px) > 0.5


def test_surface_and_scene_objects(tmp_path, capsys):
    net = np.zeros((4, 5, 3))
    net[..., 0], net[..., 1] = np.meshgrid(np.arange(4), np.arange(5), indexing="ij")
    net[1:3, 1:4, 2] = 1.0
    s = plot_surface(net, tmp_path / "s.svg", 3, 4)
    assert (tmp_path / "s.svg").read_text().lstrip().startswith(("<?xml", "<svg"))
    assert s.ku == 3 and s.kv == 4
    sc = load_scene(SCENES / "curves.toml")
    plot_object(sc, 0, tmp_path / "o.png")
    from raytrace.cli import main

    assert main(["explain", str(SCENES / "curves.toml"), "--curves", str(tmp_path / "c.svg")]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    made = sorted(p.name for p in tmp_path.glob("c_*.svg"))
    assert len(made) == len(out) >= 3 and all(str(tmp_path) in ln for ln in out)
    rc = main(["explain", str(SCENES / "whitted.toml"), "--curves", str(tmp_path / "w.svg")])
    err = capsys.readouterr().err
    assert rc == 2 and err.strip().endswith("the scene has none") and len(err.splitlines()) == 1
    # a wrong suffix is said of the name given (not of OUT_0_NAME.txt, nor "has none")
    for scene in ("curves.toml", "whitted.toml"):
        rc = main(["explain", str(SCENES / scene), "--curves", str(tmp_path / "x.txt")])
        err = capsys.readouterr().err
        assert rc == 2 and err.startswith(f"--curves {tmp_path / 'x.txt'}: expected a .svg"), err
