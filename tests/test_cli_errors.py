"""Every command's user errors: one line naming what was wrong, exit 2, no traceback, and
nothing written.  In-process through ``raytrace.cli.main`` (an exception escaping it
would fail the test); test06 runs a few through ``python -m raytrace`` end to end."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT, SCENES

from raytrace.cli import main
from raytrace.errors import UserError
from raytrace.scene import load_scene

WHITTED = str(SCENES / "whitted.toml")


def _main(argv, capsys):
    try:
        rc = main(argv)
    except SystemExit as e:  # argparse's own exit
        rc = e.code
    err = capsys.readouterr().err
    return rc, err


def _check(argv, fragment, capsys, tmp_path):
    before = sorted(p.name for p in tmp_path.rglob("*"))
    rc, err = _main(argv, capsys)
    assert rc == 2, err
    assert fragment in err, err
    assert len(err.strip().splitlines()) == 1, err
    assert sorted(p.name for p in tmp_path.rglob("*")) == before  # nothing written


@pytest.fixture
def paths(tmp_path):
    (tmp_path / "adir").mkdir()
    (tmp_path / "dir.exr").mkdir()
    (tmp_path / "plainfile").write_text("x")
    (tmp_path / "a.png").write_bytes(b"")
    (tmp_path / "link.png").symlink_to(tmp_path / "a.png")
    return tmp_path


def test01_render(paths, capsys):
    t = paths
    cases = [
        (["--spp", "abc"], "argument --spp: expected an integer, got 'abc'"),
        (["--spp", "0"], "argument --spp: expected an integer in [1, 65536], got 0"),
        (["--spp", "1000000000000"], "argument --spp: expected an integer in [1, 65536]"),
        (["--width", "1000000"], "argument --width: expected an integer in [1, 16384]"),
        (["--max-depth", "65"], "argument --max-depth: expected an integer in [0, 64]"),
        (["--exposure", "nan"], "argument --exposure: expected a finite number, got 'nan'"),
        (["--adaptive", "x"], "argument --adaptive: expected a number, got 'x'"),
        (["--adaptive", "2"], "argument --adaptive: expected a number in [0.0, 1.0], got 2"),
        (["--adaptive", "0.1,9"], "argument --adaptive: expected an integer in [0, 6], got 9"),
        (["--adaptive", "0.1,2,3"], "argument --adaptive: expected THRESHOLD[,MAX_LEVEL]"),
        (["--adaptive", "nan"], "argument --adaptive: expected a finite number"),
        (["--exposure", "x"], "argument --exposure: expected a number, got 'x'"),
        (["--exposure", "100000"], "argument --exposure: expected a number in [-64.0, 64.0]"),
        (["-o", str(t / "missing" / "x.exr")], "does not exist"),
        (["-o", str(t / "adir")], "is a directory"),
        (["-o", str(t / "dir.exr")], "is a directory"),
        (["-o", str(t / "x.jpg")], "-o " + str(t / "x.jpg") + ": expected a .exr or .png"),
        (["-o", str(t / "x.exr"), "--png", str(t / "x.txt")], "--png " + str(t / "x.txt")),
        (["-o", str(t / "x.exr"), "--png", str(t / "x.jpg")], "expected a .png file name"),
        (["-o", str(t / "a.png"), "--png", str(t / "a.png")], "the same file as -o"),
        (["-o", str(t / "a.png"), "--png", str(t / "link.png")], "the same file as -o"),
        (["-o", str(t / "plainfile" / "x.exr")], "is not a folder"),
        (["--frames", "0:1", "-o", str(t / "plainfile" / "f_##.exr")], "is not a folder"),
        (["--frames", "0:1", "-o", str(t / "f_##.tiff")], "expected a .exr or .png"),
        # a value that starts with "-" reaches the frames parser (argparse took it for a flag)
        (["--frames", "-1:2", "-o", str(t / "f_##.exr")], "--frames: expected A:B, A: or N"),
        (["--frames", "-o", str(t / "f_##.exr")], "argument --frames: expected one argument"),
        (["--engine", "scanline"], "invalid choice"),
        (["-o", str(t / "c.png"), "--channels", "yiq"], "--channels: adds channels to the EXR"),
        (["--frames", "0:1", "-o", str(t / "f_#.png"), "--channels", "hsv"], "is a PNG"),
        (["-o", str(t / "z.png"), "--engine", "raster", "--aov", "zbuffer"], "--aov: adds"),
        (["--threads-per-worker", "2"], "--threads-per-worker: only with --workers N"),
        # options that would do nothing are refused, not ignored
        (["--visibility", "painter"], "--visibility: chooses the raster engine's"),
        (["--engine", "raster", "--adaptive", "0.1"], "--adaptive: the raster engine takes"),
        (["--adaptive", "0.1", "--spp", "3"], "--spp 3: not with --adaptive"),
    ]
    for extra, fragment in cases:
        _check(["render", WHITTED, "-q", *extra], fragment, capsys, t)
    # --spp on a scene that samples adaptively says how to get spp samples
    adaptive = t / "ad.toml"
    adaptive.write_text(Path(WHITTED).read_text().replace("seed = 1", "seed = 1\nadaptive = true"))
    for cmd in (["render", str(adaptive), "-q"], ["profile", str(adaptive)]):
        _check([*cmd, "--spp", "16"], "samples adaptively ([render] adaptive); add --adaptive off",
               capsys, t)  # fmt: skip
    before = sorted(p.name for p in t.rglob("*"))
    assert _main(["render", str(adaptive), "-q", "--spp", "2", "--adaptive", "off", "-o",
                  str(t / "off.exr"), "--width", "8", "--height", "6"], capsys)[0] == 0  # fmt: skip
    assert sorted(p.name for p in t.rglob("*")) == sorted(before + ["off.exr"])
    _check(
        ["render", str(t / "nothere.toml"), "-o", str(t / "x.exr")],
        "nothere.toml: file not found",
        capsys,
        t,
    )


def test02_profile(paths, capsys):
    t = paths
    for extra, fragment in [
        (["--spp", "abc"], "argument --spp: expected an integer"),
        (["--repeat", "0"], "argument --repeat"),
        (["--json", str(t / "no" / "dir" / "p.json")], "does not exist"),
        (["--html", str(t / "p.txt")], "expected a .html"),
        (["--json", str(t / "adir")], "is a directory"),
        (["-o", str(t / "p.jpg")], "expected a .exr or .png"),
        (["--html", str(t / "p.html"), "-o", str(t / "p.image.png")], "the same file as -o"),
        (["--no-embree", "--repeat", "5"], "--repeat: the Embree-alone replays"),
        (["--adaptive", "0.1", "--spp", "4"], "--spp 4: not with --adaptive"),
    ]:
        _check(["profile", WHITTED, *extra], fragment, capsys, t)
    for extra, fragment in [
        (["--pixel", "3", "3", "--object", "0"], "--object: only with --matrices or --curves"),
        (["--painter", "--object", "0"], "--object: only with --matrices or --curves"),
        (["--matrices", "--limit", "3"], "--limit: only with --painter"),
    ]:
        _check(["explain", WHITTED, *extra], fragment, capsys, t)


def test03_reference(paths, capsys):
    t = paths
    for extra, fragment in [
        (["--spp", "0"], "argument --spp: expected an integer in [1, 65536], got 0"),
        (["--spp", "abc"], "argument --spp: expected an integer, got 'abc'"),
        (["--width", "-3"], "argument --width"),
        (["-o", str(t / "r.png")], "expected a .exr file name"),
        (["-o", str(t / "no" / "r.exr")], "does not exist"),
        (["-o", str(t / "adir")], "is a directory"),
        (["--variant", "cuda"], "invalid choice"),
    ]:
        _check(["reference", WHITTED, *extra], fragment, capsys, t)


def test04_compare(paths, capsys):
    t = paths
    ref = str(ROOT / "refs" / "whitted.exr")
    for extra, fragment in [
        (["--max-flip", "x"], "argument --max-flip: expected a number, got 'x'"),
        (["--max-flip", "nan"], "argument --max-flip: expected a finite number"),
        (["--max-flip", "2"], "argument --max-flip: expected a number in [0.0, 1.0]"),
        (["--spp", "abc"], "argument --spp: expected an integer"),
        (["--json", str(t / "no" / "dir" / "m.json")], "does not exist"),
        (["--heatmap", str(t / "h.exr")], "expected a .png file name"),
    ]:
        _check(["compare", ref, ref, *extra], fragment, capsys, t)
    _check(["compare", str(t / "missing.exr"), ref], "missing.exr: file not found", capsys, t)


def test05_report(paths, capsys):
    t = paths
    for argv, fragment in [
        (["report", WHITTED, "--spp", "0"], "argument --spp"),
        (["report", str(t / "none.toml")], "none.toml: file not found"),
        (["report", WHITTED, "-o", str(t / "plainfile")], "is not a folder"),
    ]:
        _check(argv, fragment, capsys, t)


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write into read-only folders")
def test05b_read_only_folder(tmp_path, capsys):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    _check(["render", WHITTED, "-o", str(ro / "x.exr")], "is not writable", capsys, tmp_path)


@pytest.mark.skipif(not Path("/proc/self").is_dir(), reason="needs Linux's /proc")
def test05c_a_folder_that_takes_no_files(tmp_path, capsys):
    """/proc passes the permission check (for root) but takes no new file: found before
    rendering by making (and removing) a temporary there, not after the render had
    replaced -o and then failed on --stats."""
    out = tmp_path / "x.exr"
    argv = ["render", WHITTED, "-o", str(out), "--stats", "/proc/s.json", "--width", "8"]
    _check(argv + ["--height", "8"], "--stats /proc/s.json: cannot write in folder /proc",
           capsys, tmp_path)  # fmt: skip


@pytest.mark.parametrize(
    "argv, fragment",
    [
        (["compare", "a.exr", "b.exr", "--max-flip", "x"], "--max-flip: expected a number"),
        (["reference", WHITTED, "--spp", "abc"], "--spp: expected an integer"),
        (["render", WHITTED, "--spp", "1000000000000"], "--spp: expected an integer in"),
    ],
)
def test06_end_to_end_no_traceback(argv, fragment):
    r = subprocess.run(
        [sys.executable, "-m", "raytrace", *argv], capture_output=True, text=True, cwd=ROOT
    )
    assert r.returncode == 2
    assert fragment in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


TEXTURED = """
[render]
width = 16
height = 12
spp = 1
[camera]
type = "perspective"
position = [0, 0, 5]
look_at = [0, 0, 0]
[materials.m]
texture = {{ file = "{tex}" }}
[[lights]]
type = "point"
position = [0, 4, 4]
intensity = 20
[[objects]]
type = "sphere"
center = [0, 0, 0]
radius = 1
material = "m"
"""


def _textured(folder, name, tex):
    """A scene ``folder/name`` whose material reads the image ``folder/tex``."""
    import numpy as np

    from raytrace.film import write_image, write_png

    (folder / tex).parent.mkdir(parents=True, exist_ok=True)
    img = np.full((4, 4, 3), 0.5, np.float32)
    if tex.endswith(".png"):
        write_png(folder / tex, img)
    else:
        write_image(folder / tex, img, ["R", "G", "B"])
    (folder / name).write_text(TEXTURED.format(tex=tex))
    return str(folder / name)


def _unchanged(paths):
    return {p: p.read_bytes() for p in paths}


def test08_reference_report_compare_never_write_their_inputs(tmp_path, capsys):
    """reference, report and compare refuse an output that is a file they read (a
    texture, a reference's sidecar), before any work; report refuses two scenes of one
    name; nothing is written or replaced, --force included."""
    t = tmp_path
    a = _textured(t, "a.toml", "tex.exr")
    r = _textured(t, "r.toml", "r.var.exr")  # the variance file of -o r.exr
    q = _textured(t, "q.toml", "refs/q.exr")  # where its reference would go
    s = _textured(t, "s.toml", "s.ours.png")  # one of report's images
    (t / "x").mkdir(), (t / "y").mkdir()
    x, y = _textured(t / "x", "n.toml", "n.png"), _textured(t / "y", "n.toml", "n.png")
    keep = _unchanged([t / "tex.exr", t / "r.var.exr", t / "refs" / "q.exr", t / "s.ours.png"])
    cases = [
        (["reference", a, "-o", str(t / "tex.exr")], "the same file as the scene's input"),
        (["reference", a, "-o", str(t / "tex.exr"), "--force"], "the same file as the scene's"),
        (["reference", r, "-o", str(t / "r.exr")], f"(variance) {t / 'r.var.exr'}: the same"),
        (["report", q, "-o", str(t / "rep"), "--refs", str(t / "refs")], "reference of"),
        (["report", s, "-o", str(t), "--refs", str(t / "refs")], "-o (images of"),
        (["report", x, y, "-o", str(t / "rep"), "--refs", str(t / "refs")], "the same name as"),
    ]
    for argv, fragment in cases:
        rc, err = _main(argv, capsys)
        assert rc == 2 and fragment in err and len(err.strip().splitlines()) == 1, (argv, err)
    assert _unchanged(keep) == keep
    assert not (t / "rep").exists() and not (t / "r.exr").exists()
    # compare --json onto the reference's own sidecar
    ref = ROOT / "refs" / "whitted.exr"
    for suffix in (".exr", ".json", ".var.exr"):
        (t / f"w{suffix}").write_bytes(ref.with_name(f"whitted{suffix}").read_bytes())
    side = _unchanged([t / "w.json"])
    rc, err = _main(["compare", str(ref), str(t / "w.exr"), "--json", str(t / "w.json")], capsys)
    # (refused as a file of a reference, before its check as an input of the comparison)
    assert rc == 2 and "--json" in err and "is a file of the Mitsuba reference" in err
    assert _unchanged(side) == side


def test09_reference_keeps_or_refuses_what_is_there(tmp_path, capsys):
    """A current reference is kept (exit 0, one scene as several); an EXR without a
    readable sidecar is no reference: refused (reference) or a failed row (report),
    never replaced without --force."""
    t = tmp_path
    sc = t / "whitted.toml"
    sc.write_text((SCENES / "whitted.toml").read_text())
    (t / "whitted.exr").write_bytes((ROOT / "refs" / "whitted.exr").read_bytes())
    rc, err = _main(["reference", str(sc), "-o", str(t / "whitted.exr")], capsys)
    assert rc == 2 and "is incomplete: whitted.var.exr (its variance) and whitted.json" in err
    (t / "whitted.json").write_text("{not json")
    keep = _unchanged([t / "whitted.exr", t / "whitted.json"])
    rc, err = _main(["report", str(sc), "-o", str(t / "rep"), "--refs", str(t)], capsys)
    assert rc == 1 and _unchanged(keep) == keep
    assert (
        "is incomplete: whitted.var.exr (its variance) missing"
        in (t / "rep" / "metrics.json").read_text()
    )
    # all three files, the sidecar unreadable
    (t / "whitted.var.exr").write_bytes((ROOT / "refs" / "whitted.var.exr").read_bytes())
    keep = _unchanged([t / "whitted.exr", t / "whitted.var.exr", t / "whitted.json"])
    rc, err = _main(["reference", str(sc), "-o", str(t / "whitted.exr")], capsys)
    assert rc == 2 and "is no reference: its sidecar whitted.json is unreadable" in err
    assert _unchanged(keep) == keep


def test09b_a_reference_never_replaces_another_scenes_file(tmp_path, capsys):
    """t.var.exr is the variance of t.exr and the reference of a scene t.var.toml: the
    reference of t.toml (its EXR missing) must not replace it without --force, through
    reference or report (an outside user's run did, silently)."""
    t = tmp_path
    for name in ("t.toml", "t.var.toml"):
        (t / name).write_text((SCENES / "whitted.toml").read_text())
    for suffix in (".exr", ".var.exr", ".json"):  # t.var's reference, as if rendered
        (t / f"t.var{suffix}").write_bytes((ROOT / "refs" / f"whitted{suffix}").read_bytes())
    keep = _unchanged([t / "t.var.exr", t / "t.var.var.exr", t / "t.var.json"])
    rc, err = _main(["reference", str(t / "t.toml"), "-o", str(t / "t.exr")], capsys)
    assert rc == 2 and "t.var.exr: exists, but the reference" in err and "--force" in err
    rc, err = _main(["report", str(t / "t.toml"), "-o", str(t / "rep"), "--refs", str(t)], capsys)
    assert rc == 1 and "t.var.exr: exists" in (t / "rep" / "metrics.json").read_text()
    assert _unchanged(keep) == keep and not (t / "t.exr").exists()


@pytest.mark.parametrize(
    "sidecar, fragment",
    [
        ("[]", "a reference sidecar is a JSON object, got list"),
        ('{"spp": "x"}', "'spp': expected a whole number of samples >= 1, got 'x'"),
        ('{"spp": -4}', "'spp': expected a whole number of samples >= 1, got -4"),
        ('{"spp": 1e400}', "'spp': expected a whole number of samples >= 1, got inf"),
        ('{"spp": true}', "'spp': expected a whole number"),
        ('{"mesh_sha256": [1]}', "'mesh_sha256': expected an object of strings"),
    ],
)
def test09b_a_sidecar_of_another_shape_is_named(tmp_path, capsys, sidecar, fragment):
    """An outside user's finding: a sidecar that is JSON but not the shape we write gave
    tracebacks (a list: AttributeError in reference and report; spp "x": numpy's loop
    error in compare) or meaningless pass rates (spp -4 or 1e400).  Each is one line
    naming the sidecar, the key and what was expected (report: that scene's failed row,
    the others' report written), and the reference is never touched."""
    t = tmp_path
    sc = t / "whitted.toml"
    sc.write_text((SCENES / "whitted.toml").read_text())
    for suffix in (".exr", ".var.exr"):
        (t / f"whitted{suffix}").write_bytes((ROOT / "refs" / f"whitted{suffix}").read_bytes())
    (t / "whitted.json").write_text(sidecar)
    mine = t / "mine.exr"
    mine.write_bytes((ROOT / "refs" / "whitted.exr").read_bytes())
    keep = _unchanged(sorted(t.iterdir()))
    for argv in (
        ["reference", str(sc), "-o", str(t / "whitted.exr")],
        ["compare", str(mine), str(t / "whitted.exr")],
    ):
        rc, err = _main(argv, capsys)
        assert rc == 2 and fragment in err and len(err.strip().splitlines()) == 1, (argv, err)
        assert str(t / "whitted.json") in err
    assert _unchanged(keep) == keep
    rc = main(["report", str(sc), "-o", str(t / "rep"), "--refs", str(t)])
    out = capsys.readouterr().out
    assert rc == 1 and f"FAIL  whitted.toml  {t / 'whitted.json'}: " in out and fragment in out
    assert _unchanged(keep) == keep


LATHE = """
[[objects]]
material = "m"
type = "lathe"
profile = [[0.5, 0], [1, 0.5], [0.3, 1]]
curve = "bspline"
order = 3
"""


def test10_profile_explain_export_never_write_their_inputs(tmp_path, capsys):
    """profile's PNGs, explain's plots and export's files are refused where they are a
    file the scene reads (each replaced a texture, or export its own input XML with
    --force), and explain's --tree and --curves may not be one file."""
    t = tmp_path
    a = _textured(t, "a.toml", "a.rays.png")  # the name profile gives its rays PNG
    c = t / "c.toml"
    c.write_text(TEXTURED.format(tex="tex.png").split("[[objects]]")[0] + LATHE)
    _textured(t, "unused.toml", "tex.png")
    keep = _unchanged([t / "a.rays.png", t / "tex.png"])
    cases = [
        (["profile", a, "--json", str(t / "a.json")], "(rays PNG)"),
        (["explain", str(c), "--curves", str(t / "tex.png")], "--curves"),
        (["explain", str(c), "--pixel", "1", "1", "--side", str(t / "tex.png")], "--side"),
        (
            [
                "explain",
                str(c),
                "--pixel",
                "8",
                "6",
                "--tree",
                str(t / "s.svg"),
                "--curves",
                str(t / "s.svg"),
            ],
            "the same file as --curves",
        ),  # fmt: skip
    ]
    for argv, fragment in cases:
        rc, err = _main(argv, capsys)
        assert rc == 2 and fragment in err and len(err.strip().splitlines()) == 1, (argv, err)
    assert _unchanged(keep) == keep and not (t / "s.svg").exists() and not (t / "a.json").exists()
    # export of an export, into its own folder, --force: its input XML and PLY stay
    plain = t / "p.toml"
    plain.write_text(c.read_text().replace('texture = { file = "tex.png" }', "diffuse = 0.5"))
    assert _main(["export", str(plain), "--format", "mitsuba", "-o", str(t / "e")], capsys)[0] == 0
    xml = t / "e" / "p.xml"
    keep = _unchanged([xml, *sorted((t / "e" / "meshes").iterdir())])
    argv = ["export", str(xml), "--format", "mitsuba", "-o", str(t / "e"), "--force"]
    rc, err = _main(argv, capsys)
    assert rc == 2 and "the same file as the scene's input" in err
    # said of -o's folder, whose file names the user does not choose
    last = err.strip().splitlines()[-1]  # (after the XML's own warnings)
    assert last.startswith(f"-o {t / 'e'}: its file ") and "export into another folder" in last
    assert _unchanged(keep) == keep
    # an <include>d file is an input too: an export of that name beside it is refused
    # (an outside user's --force replaced it)
    (t / "d1").mkdir()
    (t / "d2").mkdir()
    inc = t / "d2" / "top.xml"
    inc.write_text(xml.read_text().replace('value="meshes/', 'value="../e/meshes/'))
    top = t / "d1" / "top.xml"
    top.write_text('<scene version="3.0.0">\n<include filename="../d2/top.xml"/>\n</scene>\n')
    assert load_scene(top).input_files()[:2] == [top, t / "d1" / ".." / "d2" / "top.xml"]
    keep = _unchanged([inc])
    argv = ["export", str(top), "--format", "mitsuba", "-o", str(t / "d2"), "--force"]
    rc, err = _main(argv, capsys)
    assert rc == 2 and "the same file as the scene's input" in err and str(inc.name) in err
    assert _unchanged(keep) == keep


def test11_a_scene_error_found_while_building_is_the_one_line(tmp_path, capsys):
    """The progress bar starts with the first rows: a mistake found while the geometry is
    built (a sweep along one point) was a blank line after the bar, then the message."""
    sc = tmp_path / "s.toml"
    sc.write_text(TEXTURED.format(tex="t.png").split("[materials.m]")[0]
                  + '[materials.m]\ndiffuse = 0.5\n[[objects]]\nmaterial = "m"\n'
                  'type = "sweep"\npoints = [[0, 0, 0], [0, 0, 0], [0, 0, 0]]\n'
                  'curve = "bspline"\norder = 3\nradius = 0.2\n')  # fmt: skip
    rc, err = _main(["render", str(sc), "-o", str(tmp_path / "x.exr")], capsys)  # no -q
    assert rc == 2 and "coincide" in err, err
    assert err == err.lstrip() and len(err.strip().splitlines()) == 1, repr(err)


def _exr(path, px, names):
    from raytrace.film import write_image

    write_image(path, np.asarray(px, np.float32), names)
    return path


def test21_a_variance_of_another_size_is_one_line(tmp_path, capsys):
    """REF.var.exr of another size than REF.exr made the Z-test fail on a numpy broadcast
    (a traceback, exit 1 as if the comparison had failed)."""
    t = tmp_path
    img = np.full((24, 32, 3), 0.5)
    _exr(t / "a.exr", img, "RGB")
    _exr(t / "ref.exr", img, "RGB")
    _exr(t / "ref.var.exr", np.full((12, 16, 3), 1e-4), "RGB")
    (t / "ref.json").write_text('{"spp": 16}')
    rc, err = _main(["compare", str(t / "a.exr"), str(t / "ref.exr"), "--spp", "4"], capsys)
    assert rc == 2 and err.count("\n") == 1, err
    assert "ref.var.exr: the reference's variance is 16x12 but the reference" in err


def test22_compare_reads_r_g_b_or_one_layer_and_refuses_other_channels(tmp_path, capsys):
    """An EXR of X, Y, Z channels was compared as if they were R, G, B (and passed against
    an RGB image); one layer's beauty.R/G/B is the image; other channels are refused."""
    t = tmp_path
    img = np.random.default_rng(1).uniform(0.1, 0.9, (16, 16, 3))
    ref = _exr(t / "ref.exr", img, "RGB")
    for name, names, rc_want in (("xyz", ["X", "Y", "Z"], 2), ("layer", ["A", "beauty.B",
                                 "beauty.G", "beauty.R"], 0)):  # fmt: skip
        px = np.concatenate([np.ones((16, 16, 1)), img[..., ::-1]], 2) if name == "layer" else img
        test = _exr(t / f"{name}.exr", px, names)
        rc, err = _main(["compare", str(test), str(ref)], capsys)
        assert rc == rc_want, err
        if rc_want == 2:
            assert err.count("\n") == 1 and "expected channels R, G, B" in err and "X, Y, Z" in err


def test_names_too_long_for_the_file_system_are_one_line_before_any_work(tmp_path, capsys):
    """A name over the file system's limit (255 bytes here) was a traceback in every
    command that writes; one a little shorter passed every check, rendered, and then
    failed, because the temporary it is written through adds ~35 characters."""
    long, near = "a" * 300, "b" * 240
    t = tmp_path
    for argv, fragment in (
        (["render", WHITTED, "-q", "-o", str(t / f"{long}.exr")], "bytes long; this file system"),
        (["render", WHITTED, "-q", "-o", str(t / f"{near}.exr")], "the temporary it is written"),
        (["render", WHITTED, "-q", "-o", str(t / "x.exr"), "--png", str(t / f"{near}.png")],
         "--png"),
        (["convert", str(SCENES / "spd-balls.nff"), "-o", str(t / f"{long}.toml")], "-o"),
        (["compare", str(t / f"{long}.exr"), str(t / "b.exr")], "File name too long"),
    ):  # fmt: skip
        _check(argv, fragment, capsys, t)


def test_sweep7_messages_and_options_that_did_nothing(tmp_path, capsys):
    """An outside user's sweep: --frames past the last frame said "empty range"; --half
    and --compression with a PNG -o were ignored in silence; a scene named twice to
    reference got "the same file as" itself; a port past 65535 waited 5 s for a time-out;
    --threads-per-worker had no bound against the cores; and two frames of one name were
    refused only after their folders had been made."""
    t = tmp_path
    anim = str(SCENES / "animation.toml")
    for argv, fragment in (
        (["render", anim, "-q", "--frames", "60:", "-o", str(t / "f_#.exr")],
         "--frames 60:: the scene has 49 frames (0..48)"),
        (["render", WHITTED, "-q", "-o", str(t / "a.png"), "--half"], "--half: says how the EXR"),
        (["render", WHITTED, "-q", "-o", str(t / "a.png"), "--compression", "dwaa"],
         "--compression: says how the EXR"),
        (["reference", WHITTED, str(SCENES / ".." / "scenes" / "whitted.toml")], "named twice"),
        (["render", WHITTED, "-q", "-o", str(t / "s.exr"), "--scheduler", "tcp://127.0.0.1:99999"],
         "port 99999: expected 1 ... 65535"),
        (["render", WHITTED, "-q", "-o", str(t / "s.exr"), "--workers", "1",
          "--threads-per-worker", "1024"], "threads in all"),
        (["render", anim, "-q", "--frames", "0:2", "-o", str(t / "e#" / ".." / "e.exr")],
         "the same file as"),
    ):  # fmt: skip
        _check(argv, fragment, capsys, t)


def test_sweep13_report_names_twice_refs_onto_its_files_and_unreadable_scenes(tmp_path, capsys):
    """Sweep 13: a scene given twice was rendered and counted twice ("0/2 scenes pass",
    one entry in metrics.json); a --refs naming the report's index.html failed only after
    rendering the references; a scene that cannot be read exited 1, as a failed check."""
    t = tmp_path
    scene = t / "s.toml"
    scene.write_text((SCENES / "classic.toml").read_text())
    (t / "link.toml").symlink_to(scene)
    rep = str(t / "rep")
    for argv, fragment in (
        (["report", str(scene), str(scene), "-o", rep], "named twice"),
        (["report", str(scene), str(t / "link.toml"), "-o", rep], "named twice"),
        (["report", str(scene), "-o", rep, "--refs", str(t / "rep" / "index.html")],
         "the same path as the report's"),
        (["report", str(scene), "-o", rep, "--refs", str(t / "rep" / "metrics.json")],
         "the same path as the report's"),
        (["report", str(scene), "-o", rep, "--refs", str(t / "rep" / "s.ours.png")],
         "the same path as the report's"),  # (sweep 15: a scene's picture)
        (["report", str(scene), "-o", rep, "--refs", str(t / "rep" / "s.flip.png" / "r")],
         "the same path as the report's"),
    ):  # fmt: skip
        _check(argv, fragment, capsys, t)
    broken = t / "broken.toml"
    broken.write_text("[render\n")
    rc, err = _main(["report", str(broken), "-o", rep, "--refs", str(t / "refs")], capsys)
    assert rc == 2 and "broken.toml" in err and "invalid TOML" in err, err
    assert (t / "rep" / "index.html").is_file()  # the report is written all the same
    # one that fails only while its geometry is built (sweep 15: exit 1, nothing said)
    flat = t / "flat.toml"
    flat.write_text(
        "[camera]\nposition = [0, 0, 5]\nlook_at = [0, 0, 0]\n[materials.m]\n"
        '[[objects]]\nmaterial = "m"\ntype = "sweep"\npoints = [[0, 0, 0], [0, 0, 0], [0, 0, 0]]\n'
    )
    rc, err = _main(["report", str(flat), "-o", rep, "--refs", str(t / "refs")], capsys)
    assert rc == 2 and "flat.toml" in err and len(err.strip().splitlines()) == 1, err


def test_report_refuses_a_scene_name_too_long_for_its_images(tmp_path, capsys):
    """A scene named ~240 characters (its file a legal name): its report images'
    temporaries are too long for the file system, whatever the process id, and the report
    refused them only after rendering the reference."""
    scene = tmp_path / ("a" * 240 + ".toml")
    scene.write_text((SCENES / "classic.toml").read_text())
    (tmp_path / "refs").mkdir()
    argv = ["report", str(scene), "-o", str(tmp_path / "rep"), "--refs", str(tmp_path / "refs")]
    _check(argv, "the temporary it is written through adds", capsys, tmp_path)


def test_an_output_another_user_owns_in_a_sticky_folder_is_refused_first(tmp_path, monkeypatch):
    """A rename over another user's file in a sticky folder fails: that had been found
    while the outputs of one render were renamed together, the EXR already replaced when
    the PNG failed.  Such an output is refused before any work.  (Root with CAP_FOWNER
    may replace it: the capability is taken away here, as an ordinary user lacks it.)"""
    from raytrace import files
    from raytrace.cli import args as A

    if os.geteuid() != 0:
        pytest.skip("needs root to give a file to another user")
    folder = tmp_path / "shared"
    folder.mkdir()
    png = folder / "r.png"
    png.write_bytes(b"old")
    os.chown(png, 65534, 65534)
    monkeypatch.setattr(files, "_has_cap_fowner", lambda: False)
    outs = [("-o", folder / "r.exr", None), ("--png", png, None)]
    A.check_outputs(outs)  # the control: not sticky, so a rename may replace it
    folder.chmod(0o1777)
    os.chown(folder, 65534, 65534)  # (the folder's owner may replace any file in it)
    with pytest.raises(UserError, match="r.png: it belongs to another user, in a sticky folder"):
        A.check_outputs(outs)
    monkeypatch.setattr(files, "_has_cap_fowner", lambda: True)
    A.check_outputs(outs)


def test_sweep9_empty_export_folder_newlines_and_cluster_options_first(tmp_path, capsys,
                                                                      monkeypatch):  # fmt: skip
    """Sweep 9: ``export -o ""`` wrote into the current folder; a path with a newline
    split its message over two lines; ``reference --threads-per-worker`` without a cluster
    printed "kept" for the existing reference before refusing the option."""
    t = tmp_path
    monkeypatch.chdir(t)  # where an empty -o would have written
    for argv, fragment in (
        (["export", WHITTED, "-o", ""], "-o: an empty value"),
        (["explain", str(t / "nl\nmissing.toml"), "--matrices"], "nl\\nmissing.toml: file not"),
        (["render", WHITTED, "-q", "-o", str(t / "no\ndir" / "a.exr")], "no\\ndir"),
        (["reference", WHITTED, "--threads-per-worker", "2"], "--threads-per-worker: only"),
    ):  # fmt: skip
        before = sorted(p.name for p in t.rglob("*"))
        rc = main(argv)
        out, err = capsys.readouterr()
        assert rc == 2 and fragment in err and len(err.strip().splitlines()) == 1, err
        assert out == "", out  # nothing said before the refusal ("kept ...")
        assert sorted(p.name for p in t.rglob("*")) == before  # nothing written


def test_a_negative_number_in_exponent_form_is_a_value(tmp_path, capsys):
    """Sweep 9: ``--exposure -1e3`` was argparse's "expected one argument" (its test for
    negative numbers misses exponents); ``--exposure=-1e3`` worked.  Both forms now reach
    the option's own check, and ``-1e-1`` renders as ``-0.1`` does.  Control: a flag
    followed by a non-number is still argparse's error."""
    _check(["render", WHITTED, "--exposure", "-1e3"],
           "argument --exposure: expected a number in [-64.0, 64.0], got -1000", capsys,
           tmp_path)  # fmt: skip
    pngs = []
    for i, ev in enumerate(["-1e-1", "-0.1", "-.1E0"]):
        pngs.append(tmp_path / f"e{i}.png")
        rc, err = _main(["render", WHITTED, "--exposure", ev, "-o", str(pngs[-1]), "--width",
                         "8", "--height", "8", "-q"], capsys)  # fmt: skip
        assert rc == 0, err
    assert pngs[0].read_bytes() == pngs[1].read_bytes() == pngs[2].read_bytes()
    _check(["render", WHITTED, "--exposure", "-x"], "argument --exposure: expected one argument",
           capsys, tmp_path)  # fmt: skip


def test_writing_extra_channels_is_in_the_memory_check(tmp_path, capsys, monkeypatch):
    """Sweep 11: --channels and --aov took 330 - 400 bytes a pixel to write (the image in
    float64 and a concatenation of every channel), outside the check made before
    rendering, which counted the film alone: under a 5 GB limit a 4096^2 --channels yiq
    render passed the check and died with a numpy MemoryError traceback.  The writer now
    takes each model's float32 channels and blocks of rows, the check counts them, and a
    MemoryError past every check is one line, exit 2.  Controls: the same render with
    memory for all of it goes ahead."""
    from raytrace import film
    from raytrace.cli import main

    w, h = 64, 48
    need = film.film_bytes(h, w) + film.write_bytes(h, w, 2, 0)
    args = ["render", WHITTED, "--width", str(w), "--height", str(h), "--spp", "1", "-q",
            "-o", str(tmp_path / "x.exr"), "--channels", "yiq", "--channels", "hsv"]  # fmt: skip
    monkeypatch.setattr(film, "available_memory", lambda: need - 1)
    _check(args, "with --channels / --aov: needs about", capsys, tmp_path)
    monkeypatch.setattr(film, "available_memory", lambda: need + (64 << 20))
    assert main(args) == 0 and (tmp_path / "x.exr").is_file()
    capsys.readouterr()

    def no_memory(*a, **k):
        raise MemoryError("Unable to allocate 128. MiB for an array with shape (4096, 4096)")

    monkeypatch.setattr(film, "write_render", no_memory)
    rc, err = _main(args[:-4] + ["-o", str(tmp_path / "y.exr")], capsys)
    assert rc == 2 and err.startswith("raytrace: out of memory (Unable to allocate 128."), err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_a_read_only_folder_of_current_references_is_read(tmp_path, capsys, monkeypatch):
    """Sweep 13: with every reference current, reference and report refused a read-only
    references folder ("folder refs is not writable") although neither writes there; a
    shared, read-only reference set could not be validated against.  The folder is made
    unwritable to the check here (as root, permission bits do not stop writes)."""
    import raytrace.cli.args as cli_args

    scene = tmp_path / "s.toml"
    scene.write_text((SCENES / "classic.toml").read_text())
    refs = tmp_path / "refs"
    refs.mkdir()
    ref = refs / "s.exr"
    argv = ["reference", str(scene), "-o", str(ref), "--spp", "4", "--width", "16"]
    assert _main(argv, capsys)[0] == 0
    keep = {p.name: p.read_bytes() for p in refs.iterdir()}
    real = os.access
    monkeypatch.setattr(cli_args.os, "access", lambda p, m: Path(p) != refs and real(p, m))
    rc, err = _main(argv, capsys)
    assert rc == 0, err  # kept
    rc, err = _main(["report", str(scene), "-o", str(tmp_path / "rep"), "--refs", str(refs)],
                    capsys)  # fmt: skip
    assert rc in (0, 1) and "not writable" not in err, err  # (4 spp may fail the thresholds)
    assert (tmp_path / "rep" / "index.html").is_file()
    assert {p.name: p.read_bytes() for p in refs.iterdir()} == keep
    # what it would write there is still refused
    rc, err = _main([*argv, "--force"], capsys)
    assert rc == 2 and "is not writable" in err, err
    ref.unlink()
    rc, err = _main(["report", str(scene), "-o", str(tmp_path / "rep"), "--refs", str(refs)],
                    capsys)  # fmt: skip
    assert rc == 2 and "is not writable" in err, err


def _render_with(tmp_path, **env):
    """``raytrace render`` of whitted.toml in a process with ``env`` added to its
    environment, which must fail in one line (exit 2, no traceback); its result."""
    argv = [
        sys.executable,
        "-m",
        "raytrace",
        "render",
        WHITTED,
        "-q",
        "-o",
        str(tmp_path / "x.exr"),
    ]
    r = subprocess.run(argv, capture_output=True, text=True, env={**os.environ, **env})
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    return r


@pytest.mark.parametrize("value", ["0", "-1", "two", "\u00b2", "", " ", "100000"])
def test_a_thread_count_numba_cannot_take_is_one_line(value, tmp_path):
    """Sweep 13: NUMBA_NUM_THREADS=0 or -1 made numba's import raise, a traceback; sweep
    15: "\u00b2" passed str.isdigit and then raised in int(), a blank value printed numba's
    warning, and 100000 was blamed on the image's memory."""
    r = _render_with(tmp_path, NUMBA_NUM_THREADS=value)
    assert r.stderr.strip() == (
        f"NUMBA_NUM_THREADS={value!r}: expected a whole number from 1 to 4096 (the threads "
        "numba may use), or leave it unset (one per core)"
    )
    assert not (tmp_path / "x.exr").exists()


@pytest.mark.parametrize("value", ["bogus", "tbb"])
def test_a_threading_layer_numba_cannot_take_is_one_line(value, tmp_path):
    """Sweep 17: NUMBA_THREADING_LAYER=bogus (and tbb, not installed) raised numba's
    ValueError from the first parallel kernel, a traceback after the scene was built."""
    import importlib.util

    if value == "tbb" and importlib.util.find_spec("tbb") is not None:
        pytest.skip("Intel TBB is installed here: the tbb layer is valid")
    r = _render_with(tmp_path, NUMBA_THREADING_LAYER=value)
    assert r.stderr.strip().startswith(f"NUMBA_THREADING_LAYER={value!r}: "), r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and not (tmp_path / "x.exr").exists()


def test_a_file_name_that_is_not_utf8_is_one_line_before_any_work(tmp_path):
    """Sweep 17: a scene or an output named with bytes that are not UTF-8 (Python hands
    them on as surrogates) ended render, compare, reference, export and explain in
    tracebacks, some after the whole render (OpenImageIO and the EXR header take text)."""
    bad = os.fsdecode(bytes(tmp_path) + b"/yy\xff.exr")
    argv = [sys.executable, "-m", "raytrace", "render", WHITTED, "-q", "-o", bad]
    r = subprocess.run(argv, capture_output=True, text=True, errors="replace")
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    assert "not valid UTF-8; raytrace reads and writes file names as UTF-8" in r.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("ref", ["", ".", "/", "missing.exr"])
def test_compare_of_an_empty_a_folder_or_a_missing_name_is_one_line(ref, tmp_path, capsys):
    """Sweep 17: ``compare w.exr ''`` (and ``./``, ``/``) raised pathlib's "has an empty
    name" from the sidecars' names, a traceback."""
    from raytrace.film import write_image

    test = tmp_path / "t.exr"
    write_image(test, np.ones((2, 2, 3), np.float32), ["R", "G", "B"])
    rc, err = _main(["compare", str(test), ref], capsys)
    assert rc == 2 and "expected an image file as the reference" in err, err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize(
    "argv",
    [["render", WHITTED, "-o", ""], ["report", WHITTED, "-o", ""],
     ["reference", WHITTED, "-o", ""], ["render", WHITTED, "--stats="]],
)  # fmt: skip
def test_an_option_given_an_empty_value_is_one_line(argv, capsys, tmp_path, monkeypatch):
    """Sweep 17: ``render -o ''`` wrote SCENE_NAME.exr, ``report -o ''`` into the current
    folder and ``reference -o ''`` to the default reference, as if the option were not
    given; ``export`` and ``convert`` refused it.  Every empty option value is refused."""
    monkeypatch.chdir(tmp_path)
    _check(argv, ": an empty value; give a file name or leave the option out", capsys, tmp_path)


def test_an_output_through_a_symbolic_link_replaces_the_file_it_names(tmp_path, capsys):
    """Sweep 17: ``--stats ls.json`` with ls.json a link to s.json turned the link into a
    regular file and left s.json as it was.  The file the link names is replaced (as a
    shell's > writes through it), the link stays; a dangling link's file is made."""
    target, link = tmp_path / "s.json", tmp_path / "ls.json"
    target.write_text("{}")
    link.symlink_to(target.name)
    out = tmp_path / "o.exr"
    small = ["--width", "8", "--height", "6", "--spp", "1", "-q"]
    rc, err = _main(["render", WHITTED, "-o", str(out), "--stats", str(link), "--force", *small],
                    capsys)  # fmt: skip
    assert rc == 0, err
    assert link.is_symlink() and json.loads(target.read_text())["width"] == 8
    dangling = tmp_path / "d.exr"
    dangling.symlink_to("made.exr")
    rc, err = _main(["render", WHITTED, "-o", str(dangling), *small], capsys)
    assert rc == 0, err
    assert dangling.is_symlink() and (tmp_path / "made.exr").is_file()
