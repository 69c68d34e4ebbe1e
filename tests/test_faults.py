"""Faults: SIGINT, SIGTERM and SIGKILL at random moments of renders and frame sequences.

Every output must afterwards be the old file or a complete new one (bit-identical to an
uninterrupted render of the same settings), an interrupted run exits 130 / 143 with one
line, and no temporary file survives the next run to the same target.  Moments are drawn
uniformly over a measured uninterrupted run (seeded, so a failure can be replayed), and
a signal is never sent before the run's handlers are installed (the promise starts with
raytrace's main: before it, Python's own start-up prints its KeyboardInterrupt)."""

import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from conftest import ROOT, SCENES

from raytrace.film import read_image

ARGS = ["--width", "320", "--height", "240", "--spp", "1", "-q"]
#: The campaign: RAYTRACE_FAULT_SEED picks the moments, RAYTRACE_FAULT_ROUNDS repeats the
#: 14-signal plan (the suite runs one round; see tests/fuzz/README.md for a long one).
SEED = int(os.environ.get("RAYTRACE_FAULT_SEED", "1234"))
ROUNDS = int(os.environ.get("RAYTRACE_FAULT_ROUNDS", "1"))


def _start(*args, cwd):
    return subprocess.Popen(
        [sys.executable, "-m", "raytrace", "render", str(SCENES / "whitted.toml"), *args],
        cwd=cwd,
        stderr=subprocess.PIPE,
        text=True,
    )


def _temporaries(folder):
    return sorted(p.name for p in folder.iterdir() if ".raytrace-tmp" in p.name)


def _pixels(path):
    px, names, _ = read_image(path)
    return px, names


def _startup_window():
    """Seconds until raytrace's main can run: the interpreter's start and ``import
    raytrace.cli`` (best of 3), times 1.5.  A signal before that meets Python's own
    start-up (nothing has been opened or written then); the promise starts with main."""
    best = float("inf")
    for _ in range(3):
        t = time.perf_counter()
        subprocess.run([sys.executable, "-c", "import raytrace.cli"], check=True, cwd=ROOT)
        best = min(best, time.perf_counter() - t)
    return 1.5 * best


def _wait_for_handlers(p, timeout=60.0):
    """Wait until child p catches SIGTERM (bit 15 of ``SigCgt`` in its /proc status:
    raytrace's main has installed its handlers; Python itself catches only SIGINT), or
    has exited.  Where the load makes start-up slower than :func:`_startup_window`
    measured, a signal would otherwise meet Python's own start-up, outside the promise
    (seen under a loaded machine: a KeyboardInterrupt in runpy's imports)."""
    end = time.monotonic() + timeout
    status = Path(f"/proc/{p.pid}/status")
    while p.poll() is None and time.monotonic() < end:
        try:
            for line in status.read_text().splitlines():
                if line.startswith("SigCgt:") and int(line.split()[1], 16) & (1 << 14):
                    return
        except OSError:  # no /proc: the measured window alone
            return
        time.sleep(0.002)


def _timed_reference(tmp_path):
    ref = tmp_path / "reference.exr"
    t = time.perf_counter()
    p = _start("-o", str(ref), *ARGS, cwd=tmp_path)
    assert p.wait() == 0, p.stderr.read()
    return ref, time.perf_counter() - t


def test01_signals_leave_old_or_complete_outputs(tmp_path):
    ref, duration = _timed_reference(tmp_path)
    ref_px, ref_names = _pixels(ref)
    out = tmp_path / "out.exr"
    old = b"the previous output"
    rng = random.Random(SEED)
    start = _startup_window()
    plan = ([signal.SIGINT] * 4 + [signal.SIGTERM] * 4 + [signal.SIGKILL] * 6) * ROUNDS
    outcomes = []
    for sig in plan:
        out.write_bytes(old)
        t0 = time.monotonic()
        p = _start("-o", str(out), *ARGS, cwd=tmp_path)
        moment = rng.uniform(start, duration * 1.1)
        _wait_for_handlers(p)
        time.sleep(max(0.0, moment - (time.monotonic() - t0)))
        p.send_signal(sig)
        rc = p.wait()
        err = p.stderr.read()
        if out.read_bytes() == old:
            outcomes.append("old")
        else:
            px, names = _pixels(out)  # a complete image, the same as uninterrupted
            assert names == ref_names and np.array_equal(px, ref_px)
            outcomes.append("new")
        if sig != signal.SIGKILL:
            assert rc in (0, 128 + sig), (sig, rc, err)
            if rc:
                assert err.strip().splitlines() == [
                    f"raytrace: interrupted ({signal.Signals(sig).name}); no output was replaced"
                ]
                assert _temporaries(tmp_path) == [], "a signalled run left its temporary"
    # the next run to the same target removes what SIGKILL left, and completes
    p = _start("-o", str(out), *ARGS, cwd=tmp_path)
    assert p.wait() == 0
    assert _temporaries(tmp_path) == []
    assert np.array_equal(_pixels(out)[0], ref_px)
    assert "old" in outcomes  # the draws did interrupt some runs


def test02_stale_temporaries_of_live_or_foreign_files_are_kept(tmp_path):
    """Only our own temporaries of dead processes, older than the run, are removed."""
    out = tmp_path / "x.exr"
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    stale = tmp_path / f".x.exr.{dead.pid}.abcdefgh.raytrace-tmp.exr"
    live = tmp_path / f".x.exr.{os.getpid()}.abcdefgh.raytrace-tmp.exr"
    foreign = tmp_path / ".x.exr.12345.someone-else.exr"
    other = tmp_path / f".y.exr.{dead.pid}.abcdefgh.raytrace-tmp.exr"
    for f in (stale, live, foreign, other):
        f.write_bytes(b"x")
        os.utime(f, (time.time() - 3600, time.time() - 3600))
    p = _start("-o", str(out), *ARGS, cwd=tmp_path)
    assert p.wait() == 0
    assert not stale.exists()
    assert live.exists() and foreign.exists() and other.exists()


def test03_frame_sequences_resume_after_kills(tmp_path):
    scene = SCENES / "animation.toml"
    pattern = tmp_path / "frames" / "f_###.exr"
    args = ["--frames", "0:4", "-o", str(pattern), "--width", "64", "--height", "48",
            "--spp", "1", "-q"]  # fmt: skip
    cmd = [sys.executable, "-m", "raytrace", "render", str(scene), *args]
    t = time.perf_counter()
    assert subprocess.run(cmd, cwd=tmp_path, capture_output=True).returncode == 0
    duration = time.perf_counter() - t
    done = {f: _pixels(tmp_path / "frames" / f"f_{f:03d}.exr")[0] for f in range(4)}
    rng = random.Random(SEED + 1)
    for sig in (signal.SIGKILL, signal.SIGTERM, signal.SIGKILL) * ROUNDS:
        for f in range(4):
            (tmp_path / "frames" / f"f_{f:03d}.exr").unlink()
        p = subprocess.Popen(cmd, cwd=tmp_path, stderr=subprocess.DEVNULL)
        time.sleep(rng.uniform(0.2, duration))
        p.send_signal(sig)
        p.wait()
        for f in range(4):  # each frame is missing or complete
            path = tmp_path / "frames" / f"f_{f:03d}.exr"
            if path.exists():
                assert np.array_equal(_pixels(path)[0], done[f])
        assert subprocess.run(cmd, cwd=tmp_path, capture_output=True).returncode == 0
        for f in range(4):
            assert np.array_equal(_pixels(tmp_path / "frames" / f"f_{f:03d}.exr")[0], done[f])
        assert _temporaries(tmp_path / "frames") == []


def test04_root_is_importable_for_the_subprocesses():
    assert (ROOT / "raytrace" / "__init__.py").is_file()


def test02b_a_dead_clients_shared_film_is_removed(tmp_path):
    """A tile render's shared film (in /dev/shm for a local cluster) of a client killed
    with SIGKILL: the next shared film in that folder removes it; a live client's, and a
    file not named like ours, stay."""
    from raytrace import distributed as D

    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    stale = tmp_path / f"{D.FILM_PREFIX}{dead.pid}.abc123.tmp"
    live = tmp_path / f"{D.FILM_PREFIX}{os.getpid()}.abc123.tmp"
    foreign = tmp_path / f"{D.FILM_PREFIX}notapid.tmp"
    for f in (stale, live, foreign):
        f.write_bytes(b"x" * 64)
        os.utime(f, (time.time() - 3600, time.time() - 3600))
    with D.shared_film((4, 4, 3), tmp_path) as (name, film):
        assert Path(name).name.startswith(f"{D.FILM_PREFIX}{os.getpid()}.")
        film[:] = 1.0
    assert not stale.exists() and live.exists() and foreign.exists()
    assert not Path(name).exists()


def _tiny_scene(tmp_path):
    scene = tmp_path / "w.toml"
    scene.write_text((SCENES / "whitted.toml").read_text())
    return scene


def test05_an_interrupt_between_outputs_replaces_none_of_them(tmp_path, monkeypatch, capsys):
    """The EXR, the PNG and the statistics of a render are renamed into place together
    (raytrace.files.one_commit).  An outside user's SIGINT just after the EXR's rename
    left the new EXR beside the old PNG and said "no output was replaced"; here the
    interrupt arrives while the PNG is written (after the EXR is complete)."""
    from raytrace import files, film
    from raytrace.cli import main

    scene = _tiny_scene(tmp_path)
    out, png, stats = tmp_path / "o.exr", tmp_path / "o.png", tmp_path / "o.json"
    small = ["--width", "8", "--height", "6", "--spp", "1", "-q"]
    args = ["render", str(scene), "-o", str(out), "--png", str(png), "--stats", str(stats)]
    assert main([*args, *small]) == 0
    old = {p: p.read_bytes() for p in (out, png, stats)}
    real = film.write_png

    def interrupted_png(path, *a, **k):
        real(path, *a, **k)
        files.interrupt(signal.SIGINT)  # as the handler records a signal

    monkeypatch.setattr(film, "write_png", interrupted_png)
    assert main([*args, "--width", "12", "--height", "9", "--spp", "1", "-q"]) == 130
    assert {p: p.read_bytes() for p in old} == old  # all three old
    assert _temporaries(tmp_path) == []
    err = capsys.readouterr().err
    assert err.strip().splitlines()[-1] == "raytrace: interrupted (SIGINT); no output was replaced"
    monkeypatch.setattr(film, "write_png", real)
    assert main([*args, "--width", "12", "--height", "9", "--spp", "1", "-q"]) == 0
    assert all(p.read_bytes() != old[p] for p in old)  # all three new


def test05b_an_interrupted_reference_keeps_its_three_old_files(tmp_path, monkeypatch, capsys):
    """``reference --force`` interrupted after the new EXR was in place left it beside
    the old variance and sidecar, and the next ``raytrace reference`` kept the mix as
    current.  The three files are renamed together; and a reference whose EXR is not the
    one its sidecar describes (another render written over it) is no reference."""
    from raytrace import files
    from raytrace.cli import main
    from raytrace.validation import reference as R

    scene = _tiny_scene(tmp_path)
    out = tmp_path / "w.exr"
    ref = ["reference", str(scene), "-o", str(out), "--spp", "4", "--width", "8", "--height", "6"]
    assert main(ref) == 0
    triple = R.reference_files(out)
    old = {p: p.read_bytes() for p in triple}
    real = R.write_text

    def interrupted(path, text):
        files.interrupt(signal.SIGINT)  # the EXR and the variance are written: now the JSON
        real(path, text)

    monkeypatch.setattr(R, "write_text", interrupted)
    assert main([*ref[:-4], "--width", "10", "--height", "8", "--force"]) == 130
    assert {p: p.read_bytes() for p in triple} == old
    monkeypatch.setattr(R, "write_text", real)
    assert R.reference_status(scene, out) == "ok" and R.incomplete_reference(out) is None
    # a sidecar an editor saved with a byte-order mark is still the sidecar (it had been
    # "unreadable")
    js = R.sidecar_paths(out)[1]
    js.write_bytes(b"\xef\xbb\xbf" + old[js])
    assert R.reference_status(scene, out) == "ok"
    js.write_bytes(old[js])
    # a copy cut short (its header intact) is no reference either: it had been kept
    out.write_bytes(old[out][:-300])
    assert R.reference_status(scene, out) == "mismatched"
    assert "w.exr is cut short: its last rows do not read" in R.incomplete_reference(out)
    out.write_bytes(old[out])
    # a render written over the reference: refused without --force ...
    capsys.readouterr()
    small = ["--width", "8", "--height", "6", "--spp", "1", "-q"]
    assert main(["render", str(scene), "-o", str(out), *small]) == 2
    assert "is the Mitsuba reference (raytrace reference writes it); rerun with --force" in (
        capsys.readouterr().err
    )
    assert out.read_bytes() == old[out]
    # nor any other output over one of its files (a render's --stats over the sidecar, a
    # profile's image over the variance: each had replaced it, and reference said "kept")
    var, js = R.sidecar_paths(out)
    for argv in (["render", str(scene), "-o", str(tmp_path / "x.exr"), "--stats", str(js)],
                 ["render", str(scene), "-o", str(var)],
                 ["profile", str(scene), "--json", str(js), "--repeat", "1"],
                 ["profile", str(scene), "-o", str(var), "--repeat", "1"]):  # fmt: skip
        assert main([*argv, *small[:-1]]) == 2, argv
        assert f"is a file of the Mitsuba reference {out}" in capsys.readouterr().err
    assert {p: p.read_bytes() for p in triple} == old
    # ... and with it, the files are no reference any more: refused, not kept as current
    assert main(["render", str(scene), "-o", str(out), "--force", *small]) == 0
    assert R.reference_status(scene, out) == "mismatched"
    assert "has no raytrace:reference header" in R.incomplete_reference(out)
    assert main(ref) == 2 and "is not the reference its sidecar" in capsys.readouterr().err


def test_a_command_lists_each_output_folder_once(tmp_path, monkeypatch):
    """Sweep 11: every output's stale-temporary cleanup listed its whole folder, which
    fills with the command's own pending temporaries until they are committed together:
    O(n^2) in the outputs (an export of 30,000 meshes ran over 300 s, 10,000 frames took
    199 s).  Files older than the process cannot appear while it runs, so each folder is
    listed once.  Counted, not timed: an export of 60 meshes and a render of 40 frames
    list each output folder at most once.  The control: a dead process's temporary in
    the folder is still removed."""
    from raytrace import files
    from raytrace.cli import main

    listed: list = []
    scandir = os.scandir

    def counting(path="."):
        listed.append(os.path.abspath(path))
        return scandir(path)

    stale = tmp_path / "out" / "meshes" / f".boxes_0001.ply.99999999.abcdefgh{files.TMP_MARKER}.ply"
    stale.parent.mkdir(parents=True)
    stale.write_bytes(b"left by a killed process")
    os.utime(stale, (1e9, 1e9))
    boxes = "".join(f'[[objects]]\ntype = "box"\nmaterial = "m"\n'
                    f"transform = [{{scale = 0.1}}, {{translate = [{i % 8}, {i // 8}, 0]}}]\n"
                    for i in range(60))  # fmt: skip
    head = ("[render]\nwidth = 8\nheight = 8\nspp = 1\n[camera]\nposition = [0, 0, 30]\n"
            "look_at = [0, 0, 0]\n[materials.m]\n")  # fmt: skip
    scene = tmp_path / "boxes.toml"
    scene.write_text(head + boxes)
    monkeypatch.setattr(os, "scandir", counting)
    assert main(["export", str(scene), "--format", "mitsuba", "-o", str(tmp_path / "out")]) == 0
    meshes = str(tmp_path / "out" / "meshes")
    assert listed.count(meshes) <= 1, listed.count(meshes)
    assert len(list(Path(meshes).glob("*.ply"))) == 60
    assert not stale.exists()
    anim = tmp_path / "anim.toml"
    anim.write_text(head + '[animation]\nframes = 40\n[[objects]]\ntype = "sphere"\n'
                    'material = "m"\ncenter = [0, 0, 0]\nradius = 1\n'
                    'path = {curve = "bezier", points = [[-2, 0, 0], [2, 0, 0]]}\n')  # fmt: skip
    frames = tmp_path / "frames"
    frames.mkdir()
    listed.clear()
    assert main(["render", str(anim), "--frames", "0:", "-o", str(frames / "f_##.exr"),
                 "--png", str(frames / "f_##.png"), "-q"]) == 0  # fmt: skip
    assert listed.count(str(frames)) <= 1, listed.count(str(frames))
    assert len(list(frames.glob("f_*.png"))) == 40


def test06_a_png_that_cannot_be_written_whole_leaves_the_old_file(tmp_path):
    """Sweep 17: on a full disk OpenImageIO's PNG writer reported success, and the old PNG
    was replaced by an empty or cut file (exit 0).  A file-size limit (RLIMIT_FSIZE, as a
    full disk: writes past it fail) stands in for the full disk: the render must fail in
    one line naming the PNG, and the old file, its bytes, stay.  (numba's own cache
    writes past the limit raised an OSError traceback: now one warning.)"""
    out = tmp_path / "keep.png"
    old = bytes(range(256)) * 4
    out.write_bytes(old)
    code = (
        "import resource, signal, sys\n"
        "signal.signal(signal.SIGXFSZ, signal.SIG_IGN)\n"
        "resource.setrlimit(resource.RLIMIT_FSIZE, (1500, 1500))\n"
        "from raytrace.cli import main\n"
        f"sys.exit(main(['render', {str(SCENES / 'whitted.toml')!r}, '-o', {str(out)!r},"
        " '--width', '64', '--height', '48', '--spp', '1', '-q']))\n"
    )
    p = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 2, (p.returncode, p.stderr)
    lines = p.stderr.strip().splitlines()
    assert lines[-1] == (
        f"{out}: cannot write image: the file was cut short at 1500 bytes (is the disk full?); "
        "the old file is left as it was"
    ), p.stderr
    # a kernel numba compiles here cannot be saved past the limit either: one warning
    assert all("warning: cannot save compiled kernels here" in ln for ln in lines[:-1]), lines
    assert out.read_bytes() == old and _temporaries(tmp_path) == []
