"""Rendering on Dask: frames, tiles and references on real local clusters, bit-identical
to one process; a killed worker, an interrupted client, an unreachable scheduler, a scene
mistake and a missing Dask each end as the issue says."""

import os
import re
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from conftest import ROOT, SCENES

from raytrace.cli import main
from raytrace.film import read_image

distributed = pytest.importorskip("distributed")
ANIM = str(SCENES / "animation.toml")
SMALL = ["--width", "64", "--height", "48", "--spp", "1"]


def _pixels(path):
    return read_image(path)[0]


def _cli(*args, **kw):
    return subprocess.Popen([sys.executable, "-m", "raytrace", *args], cwd=ROOT, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, **kw)  # fmt: skip


@pytest.fixture(scope="module")
def cluster():
    """A LocalCluster of two single-threaded worker processes, for the tests that join
    one with --scheduler (and kill its workers)."""
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=":0") as c:  # fmt: skip
        with distributed.Client(c) as client:
            yield c, client


def test_frames_and_tiles_equal_one_process(tmp_path, capsys):
    one, two = tmp_path / "one", tmp_path / "two"
    one.mkdir(), two.mkdir()
    assert main(["render", ANIM, "--frames", "0:4", "-o", str(one / "f_##.exr"), *SMALL, "-q"]) == 0
    argv = ["render", ANIM, "--frames", "0:4", "-o", str(two / "f_##.exr"), *SMALL, "-q",
            "--workers", "2"]  # fmt: skip
    assert main(argv) == 0
    for f in range(4):
        assert np.array_equal(_pixels(one / f"f_{f:02d}.exr"), _pixels(two / f"f_{f:02d}.exr"))
    # a rerun renders nothing: every frame is there, and no cluster is started or joined
    # (the scheduler here would refuse: nothing listens at that port)
    assert main(argv) == 0
    assert "0 rendered, 4 already done" in capsys.readouterr().err
    idle = [*argv[: argv.index("--workers")], "--scheduler", "tcp://127.0.0.1:9"]
    assert main(idle) == 0
    assert "0 rendered, 4 already done" in capsys.readouterr().err
    # one image in tiles of 16 rows (rounded up to 16: a multiple of 8), stratified and
    # adaptive sampling
    for extra in ([], ["--adaptive", "0.05"]):
        a, b = tmp_path / "a.exr", tmp_path / "b.exr"
        base = ["render", str(SCENES / "whitted.toml"), "--width", "72", "--height", "60", "-q",
                *extra]  # fmt: skip
        assert main(base + ["-o", str(a)]) == 0
        assert main(base + ["-o", str(b), "--workers", "2", "--tiles", "13"]) == 0
        assert np.array_equal(_pixels(a), _pixels(b))
    err = capsys.readouterr().err
    assert "in 4 tiles on the cluster" in err  # 60 rows in tiles of 16


def test_mesh_files_travel_to_the_workers(tmp_path, cluster):
    # the workers get the mesh's bytes, not the client's path: the client's copy is gone
    # before the tasks run
    import shutil

    scene = tmp_path / "cornell.toml"
    shutil.copy(SCENES / "cornell.toml", scene)
    shutil.copytree(SCENES / "meshes", tmp_path / "meshes")
    from raytrace import distributed as D
    from raytrace.renderer import render
    from raytrace.scene import load_scene

    sc = load_scene(scene)
    payload = D.make_payload(sc)
    assert payload.files and all(str(tmp_path) in k for k in payload.files)
    opts = {"width": 48, "height": 48, "spp": 1}
    expect = render(sc, **opts).film
    shutil.rmtree(tmp_path / "meshes")
    _, client = cluster
    r = client.submit(D.tile_task, payload, 0, 48, opts, pure=False).result()
    assert np.array_equal(r["film"], expect)
    with pytest.raises(Exception, match="No such file|not found|cannot"):
        client.submit(D.tile_task, D.make_payload(sc, shared_storage=True), 0, 48, opts,
                      pure=False).result()  # fmt: skip


def test_a_killed_worker_loses_no_frame(tmp_path, cluster):
    c, client = cluster
    addr = c.scheduler_address
    out = tmp_path / "f_##.exr"
    pids = list(client.run(os.getpid).values())
    p = _cli("render", ANIM, "--frames", "0:16", "-o", str(out), "--width", "96", "--height",
             "72", "--spp", "4", "-q", "--scheduler", addr)  # fmt: skip
    t0 = time.time()
    while not list(tmp_path.glob("f_*.exr")) and time.time() - t0 < 120:
        time.sleep(0.05)
    os.kill(pids[0], signal.SIGKILL)  # mid-run: the other tasks are running or queued
    _, err = p.communicate(timeout=300)
    assert p.returncode == 0, err
    frames = sorted(tmp_path.glob("f_*.exr"))
    assert [f.name for f in frames] == [f"f_{i:02d}.exr" for i in range(16)]
    assert not list(tmp_path.glob(".*")) and not list(tmp_path.glob("*.tmp*"))
    ref = tmp_path / "ref"
    ref.mkdir()
    assert main(["render", ANIM, "--frames", "0:16", "-o", str(ref / "f_##.exr"), "--width",
                 "96", "--height", "72", "--spp", "4", "-q"]) == 0  # fmt: skip
    for f in frames:
        assert np.array_equal(_pixels(f), _pixels(ref / f.name)), f.name


def test_local_workers_write_their_frames_and_a_killed_one_loses_none(tmp_path):
    # On a local cluster the workers write the frames themselves (no film crosses to the
    # client).  One is killed (SIGKILL) mid-run, possibly while it writes: the run still
    # completes every frame, whole, and leaves no temporary behind, not even the one a
    # worker killed while writing leaves (here placed by hand: a dead process's, newer
    # than the client).
    import psutil

    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    orphan = tmp_path / f".f_15.exr.{dead.pid}.abcdefgh.raytrace-tmp.exr"
    out = tmp_path / "f_##.exr"
    size = ["--width", "96", "--height", "72", "--spp", "4"]
    p = _cli("render", ANIM, "--frames", "0:16", "-o", str(out), *size, "-q", "--png",
             str(tmp_path / "f_##.png"), "--workers", "2")  # fmt: skip
    t0 = time.time()
    while not list(tmp_path.glob("f_*.exr")) and time.time() - t0 < 120:
        time.sleep(0.05)
    orphan.write_bytes(b"half a frame")  # after the client and its workers started
    workers = [c for c in psutil.Process(p.pid).children()
               if "spawn_main" in " ".join(c.cmdline())]  # fmt: skip
    assert len(workers) == 2
    workers[0].kill()
    _, err = p.communicate(timeout=300)
    assert p.returncode == 0, err
    assert sorted(f.name for f in tmp_path.glob("f_*.exr")) == [f"f_{i:02d}.exr" for i in range(16)]
    assert len(list(tmp_path.glob("f_*.png"))) == 16
    assert not list(tmp_path.glob(".*")) and not list(tmp_path.glob("*.tmp*"))
    ref = tmp_path / "ref"
    ref.mkdir()
    assert main(["render", ANIM, "--frames", "0:16", "-o", str(ref / "f_##.exr"), *size,
                 "-q"]) == 0  # fmt: skip
    for f in range(16):
        name = f"f_{f:02d}.exr"
        assert np.array_equal(_pixels(tmp_path / name), _pixels(ref / name)), name
        # the header as the client writes it: the scene's own path, not the worker's copy
        got, want = read_image(tmp_path / name)[2], read_image(ref / name)[2]
        for k in ("raytrace:scene", "raytrace:scene_sha256", "raytrace:rays", "raytrace:spp"):
            assert got[k] == want[k], (name, k)


def test_interrupted_client_exits_in_one_line_and_a_rerun_completes(tmp_path):
    """Ctrl-C as a terminal sends it: to the whole process group, the local cluster's
    workers included (an outside user's finding: each worker printed a KeyboardInterrupt
    traceback, 30 - 70 lines; the workers now ignore SIGINT and this process shuts them
    down): one line, nothing else."""
    out = tmp_path / "f_##.exr"
    args = ["render", ANIM, "--frames", "0:48", "-o", str(out), "--width", "96", "--height",
            "72", "--spp", "4", "-q", "--workers", "2"]  # fmt: skip
    p = _cli(*args, start_new_session=True)
    t0 = time.time()
    while not list(tmp_path.glob("f_*.exr")) and time.time() - t0 < 120:
        time.sleep(0.05)
    t_int = time.time()
    os.killpg(p.pid, signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert time.time() - t_int < 15
    assert p.returncode == 130 and "Traceback" not in err
    done = sorted(tmp_path.glob("f_*.exr"))
    (line,) = err.strip().splitlines()
    said = (
        r"(?:no output|the output file written before it is whole, and nothing after|"
        r"the (\d+) output files written before it are whole, and nothing after)"
    )
    m = re.fullmatch(r"raytrace: interrupted \(SIGINT\); " + said + " was replaced", line)
    assert m is not None
    # the files on disk, counted after the cluster is gone: a worker may have finished a
    # frame whose result never came back (one per worker had been missing from the count)
    n = int(m[1]) if m[1] else (0 if "no output" in line else 1)
    assert n == len(done)
    assert 0 < len(done) < 48
    for f in done:  # every file there is complete
        assert _pixels(f).shape == (72, 96, 13)
    p = _cli(*args)
    _, err = p.communicate(timeout=600)
    assert p.returncode == 0, err
    assert len(list(tmp_path.glob("f_*.exr"))) == 48
    assert f"{48 - len(done)} rendered on the cluster, {len(done)} already done" in err


@pytest.mark.parametrize(
    "argv, msg",
    [
        (["--scheduler", "tcp://127.0.0.1:9"], "--scheduler tcp://127.0.0.1:9: cannot reach"),
        (["--scheduler", "nohost"], "--scheduler nohost: expected an address like tcp://"),
        (["--workers", "2", "--scheduler", "tcp://x:1"], "give one"),
        (["--tiles", "64"], "--tiles: only with --workers N or --scheduler ADDR"),
        (["--shared-storage"], "--shared-storage: only with"),
        (["--workers", "2", "--frames", "0:2", "--tiles", "8"], "--tiles: not with --frames"),
    ],
)
def test_user_errors_are_one_line(argv, msg, tmp_path, capsys):
    rc = main(["render", str(SCENES / "whitted.toml"), "-o", str(tmp_path / "x.exr"), "-q",
               *argv])  # fmt: skip
    err = capsys.readouterr().err
    assert rc == 2 and msg in err and len(err.strip().splitlines()) == 1, err
    assert not (tmp_path / "x.exr").exists()


def test_a_local_cluster_that_would_swamp_the_machine_is_refused(tmp_path, capsys,
                                                                  monkeypatch):  # fmt: skip
    """An outside user's finding: --workers 1000 on 2 cores ran for minutes towards 11 GB
    and was killed (--workers 160: 11 GB in 100 s).  More than 4 workers per core, or
    workers beyond the memory available, are one line before anything starts; the
    largest count allowed still renders."""
    from raytrace import distributed as D
    from raytrace import film

    cores = len(os.sched_getaffinity(0))
    argv = ["render", str(SCENES / "whitted.toml"), "-o", str(tmp_path / "x.exr"), "-q",
            "--width", "16", "--height", "12", "--workers"]  # fmt: skip
    t0 = time.time()
    rc = main([*argv, str(D.MAX_WORKERS_PER_CORE * cores + 1)])
    err = capsys.readouterr().err
    assert rc == 2 and f"this machine has {cores} cores" in err, err
    assert len(err.strip().splitlines()) == 1 and time.time() - t0 < 5
    monkeypatch.setattr(film, "available_memory", lambda: 3 * D.WORKER_BYTES)
    rc = main([*argv, "4"])
    err = capsys.readouterr().err
    assert rc == 2 and "--workers 4: 4 worker processes need about 0.8 GiB" in err, err
    assert not (tmp_path / "x.exr").exists()
    assert main([*argv, "3"]) == 0 and (tmp_path / "x.exr").is_file()  # the control


def test_a_scene_mistake_is_said_once_before_any_worker_starts(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text((SCENES / "whitted.toml").read_text().replace('material = "glass"',
                                                                'material = "glas"'))  # fmt: skip
    t0 = time.time()
    rc = main(["render", str(bad), "--frames", "0:1", "-o", str(tmp_path / "f_#.exr"),
               "--workers", "2"])  # fmt: skip
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and 'unknown material "glas"' in err[0]
    assert "dask" not in err[0] and time.time() - t0 < 5


def test_without_dask_one_line_says_how_to_install(monkeypatch, tmp_path, capsys):
    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed fails
    rc = main(["render", str(SCENES / "whitted.toml"), "--workers", "2", "-o",
               str(tmp_path / "x.exr")])  # fmt: skip
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and "pip install -e '.[distributed]'" in err[0]


def test_references_of_several_scenes_on_a_cluster(tmp_path, cluster, capsys):
    import shutil

    for name in ("classic.toml", "whitted.toml"):
        shutil.copy(SCENES / name, tmp_path / name)
    (tmp_path / "refs").mkdir()
    c, _ = cluster
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        argv = ["reference", "classic.toml", "whitted.toml", "--spp", "8", "--width", "32",
                "--scheduler", c.scheduler_address]  # fmt: skip
        assert main(argv) == 0
        made = sorted(p.name for p in (tmp_path / "refs").iterdir())
        assert made == ["classic.exr", "classic.json", "classic.var.exr", "whitted.exr",
                        "whitted.json", "whitted.var.exr"]  # fmt: skip
        before = (tmp_path / "refs" / "whitted.exr").stat().st_mtime_ns
        # a second run keeps what is current, never overwrites without --force
        assert main(argv) == 0
        out = capsys.readouterr().out
        assert out.count("kept (a reference exists, ok") == 2
        assert (tmp_path / "refs" / "whitted.exr").stat().st_mtime_ns == before
        from raytrace.scene import load_scene
        from raytrace.validation.reference import reference_status

        assert reference_status(load_scene(tmp_path / "whitted.toml"),
                                tmp_path / "refs" / "whitted.exr") == "ok"  # fmt: skip
    finally:
        os.chdir(cwd)


def test_report_renders_missing_references_on_the_cluster(tmp_path, cluster, capsys):
    import shutil

    shutil.copy(SCENES / "classic.toml", tmp_path / "classic.toml")
    (tmp_path / "refs").mkdir()
    c, _ = cluster
    rc = main(["report", str(tmp_path / "classic.toml"), "-o", str(tmp_path / "report"),
               "--refs", str(tmp_path / "refs"), "--spp", "16",
               "--scheduler", c.scheduler_address])  # fmt: skip
    out = capsys.readouterr().out
    assert rc in (0, 1), out  # 16 spp may fail the thresholds; the point is where it came from
    assert f"{tmp_path / 'refs' / 'classic.exr'}: 160x120, 16 spp" in out
    assert (tmp_path / "report" / "index.html").is_file()
    # an incomplete reference (its EXR and a JSON of the user's, say) is not replaced on
    # the cluster either (sweep 13: --workers rendered over both), as without one
    (tmp_path / "refs" / "classic.var.exr").unlink()
    (tmp_path / "refs" / "classic.json").write_text('{"note": "mine"}')
    keep = {p.name: p.read_bytes() for p in (tmp_path / "refs").iterdir()}
    rc = main(["report", str(tmp_path / "classic.toml"), "-o", str(tmp_path / "report"),
               "--refs", str(tmp_path / "refs"), "--spp", "16",
               "--scheduler", c.scheduler_address])  # fmt: skip
    out = capsys.readouterr().out
    assert rc == 1 and "is incomplete" in out and "reference --force" in out, out
    assert {p.name: p.read_bytes() for p in (tmp_path / "refs").iterdir()} == keep


def test_tiles_sent_back_from_a_running_cluster_and_no_film_file_left(tmp_path, cluster):
    c, _ = cluster
    base = ["render", str(SCENES / "cornell.toml"), "--width", "48", "--height", "40", "-q"]
    a, b, d = tmp_path / "a.exr", tmp_path / "b.exr", tmp_path / "d.exr"
    assert main(base + ["-o", str(a)]) == 0
    # a running cluster without --shared-storage: the rows come back through Dask
    assert main(base + ["-o", str(b), "--scheduler", c.scheduler_address, "--tiles", "8"]) == 0
    # with --shared-storage the workers write the film beside the output, which goes after
    assert main(base + ["-o", str(d), "--scheduler", c.scheduler_address, "--tiles", "8",
                        "--shared-storage"]) == 0  # fmt: skip
    assert np.array_equal(_pixels(a), _pixels(b)) and np.array_equal(_pixels(a), _pixels(d))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.exr", "b.exr", "d.exr"]
    shm = [p for p in os.listdir("/dev/shm") if p.startswith(".raytrace-film-")]
    assert not shm


def test_reference_of_several_scenes_refuses_one_output_and_stale_ones(tmp_path, capsys):
    import shutil

    rc = main(["reference", str(SCENES / "whitted.toml"), str(SCENES / "classic.toml"), "-o",
               str(tmp_path / "x.exr")])  # fmt: skip
    err = capsys.readouterr().err
    assert rc == 2 and "-o: names one reference" in err and len(err.strip().splitlines()) == 1
    # a stale reference among several: refused before anything renders
    shutil.copy(SCENES / "classic.toml", tmp_path / "classic.toml")
    (tmp_path / "refs").mkdir()
    for f in ("classic.exr", "classic.var.exr", "classic.json"):
        shutil.copy(ROOT / "refs" / f, tmp_path / "refs" / f)
    scene = tmp_path / "classic.toml"
    scene.write_text(scene.read_text().replace("radius = 0.8", "radius = 0.85"))
    shutil.copy(SCENES / "whitted.toml", tmp_path / "whitted.toml")
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        rc = main(["reference", "whitted.toml", "classic.toml", "--spp", "4"])
    finally:
        os.chdir(cwd)
    err = capsys.readouterr().err
    assert rc == 2 and "STALE" in err and not (tmp_path / "refs" / "whitted.exr").exists()


def test_local_workers_run_quiet():
    # the workers --workers starts, and the scheduler beside the client, take Dask's
    # settings from QUIET_DASK: no stack sampling, event-loop ticks every second, psutil
    # every 5 s; without it (a LocalCluster made directly) Dask's defaults
    from raytrace import distributed as D

    def periods(dask_worker=None, dask_scheduler=None):
        server = dask_worker or dask_scheduler
        return {k: pc.callback_time for k, pc in server.periodic_callbacks.items()}

    quiet = {"tick": 1000, "monitor": 5000}
    with D.connect(1, quiet=True) as client:
        for p in [*client.run(periods).values(), client.run_on_scheduler(periods)]:
            assert {k: p[k] for k in quiet} == quiet and "profile" not in p
    with distributed.LocalCluster(n_workers=1, dashboard_address=":0") as c:
        with distributed.Client(c) as client:
            (p,) = client.run(periods).values()
            assert p["tick"] == 20 and p["monitor"] == 500 and p["profile"] == 10


def _malloc_trim():
    return os.environ.get("MALLOC_TRIM_THRESHOLD_")


def test_local_workers_keep_glibc_malloc(monkeypatch):
    # Dask's nanny sets MALLOC_TRIM_THRESHOLD_=65536 for its workers (which makes every
    # large array a fresh mapping: 76x the page faults of 48 frames); --workers' local
    # workers run without it.  The nanny also puts it into the client's own environment,
    # which a worker would inherit: another test's LocalCluster may have left it here
    from raytrace import distributed as D

    monkeypatch.delenv("MALLOC_TRIM_THRESHOLD_", raising=False)
    with D.connect(1, quiet=True) as client:
        assert list(client.run(_malloc_trim).values()) == [None]
    # the control: a LocalCluster made directly has Dask's setting
    with distributed.LocalCluster(n_workers=1, dashboard_address=":0") as c:
        with distributed.Client(c) as client:
            assert list(client.run(_malloc_trim).values()) == ["65536"]
    monkeypatch.delenv("MALLOC_TRIM_THRESHOLD_", raising=False)


def _log_error(marker):
    import logging

    logging.getLogger("tornado.application").error(marker)
    logging.getLogger("distributed.worker").error(marker)
    return True


def test_dask_log_lines_stay_out_of_the_terminal(capfd):
    # a worker's event loop can log a callback's traceback at ERROR during a shutdown
    # after SIGINT: connect()'s workers (and the client) print nothing of Dask's own
    from raytrace import distributed as D

    with D.connect(1, quiet=True) as client:
        assert all(client.run(_log_error, "raytrace-quiet-marker").values())
        _log_error("raytrace-quiet-marker")
        time.sleep(0.5)
    assert "raytrace-quiet-marker" not in capfd.readouterr().err
    # the control: a LocalCluster that lets ERROR through prints the worker's line
    import logging

    with distributed.LocalCluster(n_workers=1, dashboard_address=":0",
                                  silence_logs=logging.ERROR) as c:  # fmt: skip
        with distributed.Client(c) as client:
            client.run(_log_error, "raytrace-loud-marker")
            time.sleep(0.5)
    assert "raytrace-loud-marker" in capfd.readouterr().err


def _server(greeting: bytes):
    """A TCP port where something that is not Dask listens: it accepts, says
    ``greeting`` (maybe nothing) and then waits.  Returns (address, stop)."""
    import socket
    import threading

    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(4)
    held = []

    def serve():
        while True:
            try:
                c, _ = srv.accept()
            except OSError:
                return
            held.append(c)
            if greeting:
                c.sendall(greeting)

    threading.Thread(target=serve, daemon=True).start()

    def stop():
        srv.close()
        for c in held:
            c.close()

    return f"tcp://127.0.0.1:{srv.getsockname()[1]}", stop


@pytest.mark.parametrize(
    "greeting, msg",
    [
        (b"", "no Dask scheduler answered within 2 s"),  # a web server waits for a request
        (b"SSH-2.0-OpenSSH_9.6 hello\r\n", "not a Dask scheduler, or it refused this client"),
    ],
)
def test_a_port_where_no_dask_listens_is_one_line(greeting, msg, tmp_path, capsys, monkeypatch):
    """distributed's own timeout covers the TCP connection, not its handshake: a silent
    server held the client for good, a talking one crashed it with a traceback."""
    from raytrace import distributed as D

    monkeypatch.setattr(D, "HANDSHAKE_TIMEOUT", 2.0)
    addr, stop = _server(greeting)
    try:
        t = time.monotonic()
        code = main(["render", ANIM, *SMALL, "-o", str(tmp_path / "a.exr"), "--scheduler", addr])
        took = time.monotonic() - t
    finally:
        stop()
    err = capsys.readouterr().err
    assert code == 2 and msg in err and "Traceback" not in err, err
    assert len(err.strip().splitlines()) == 1 and took < 30
    assert not (tmp_path / "a.exr").exists()


def test_a_scheduler_without_workers_is_one_line(tmp_path, capsys, monkeypatch):
    from raytrace import distributed as D

    monkeypatch.setattr(D, "WORKER_WAIT", 1.0)
    with distributed.LocalCluster(n_workers=0, processes=False, dashboard_address=":0") as c:
        code = main(["render", ANIM, *SMALL, "-o", str(tmp_path / "a.exr"),
                     "--scheduler", c.scheduler_address])  # fmt: skip
    err = capsys.readouterr().err
    assert code == 2 and "the scheduler has no workers (waited 1 s)" in err, err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_a_workers_image_writes_use_its_threads_only(tmp_path):
    # OpenImageIO compresses on as many threads as the worker has (worker_env), not on
    # every core: two single-threaded workers each compressing on both cores took 1.3x
    # the time of one alone.  Outside a worker: one thread per core.
    from raytrace import distributed as D

    code = ("import numpy as np, OpenImageIO as oiio; from raytrace.film import write_image; "
            f"write_image({str(tmp_path / 'a.exr')!r}, np.zeros((2, 2, 3), np.float32), "
            "'RGB'); print(oiio.get_int_attribute('threads'), oiio.get_int_attribute("
            "'exr_threads'))")  # fmt: skip
    env = {k: v for k, v in os.environ.items() if k != "OMP_NUM_THREADS"}
    for extra, want in ((D.worker_env(1), "1 1"), ({}, f"{os.cpu_count()} {os.cpu_count()}")):
        out = subprocess.run([sys.executable, "-c", code], env={**env, **extra}, cwd=ROOT,
                             capture_output=True, text=True, timeout=120)  # fmt: skip
        assert out.returncode == 0, out.stderr
        assert out.stdout.split() == want.split(), (extra, out.stdout)
