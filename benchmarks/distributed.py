"""Rendering on Dask against one process on the same cores: frames, tiles, per-task costs.

    python benchmarks/distributed.py frames [--frames 48] [--width 320 --height 240 --spp 4]
                                            [--repeat 3] [--write]
    python benchmarks/distributed.py tiles [--width 7680 --height 4320 --spp 1] [--rows 256]
                                           [--repeat 3]
    python benchmarks/distributed.py idle [--seconds 4]

``frames``: the 48 frames of scenes/animation.toml rendered (1) in this process with 2
kernel threads, frame after frame (the baseline: what ``raytrace render --frames`` does,
less the writing), (2) on a LocalCluster of 1 and (3) of 2 single-threaded worker
processes as ``raytrace render --workers`` starts them (:func:`raytrace.distributed.connect`),
one frame a task; films returned to this process, not written.  With ``--write`` every
frame's EXR is written as the command line writes it: by this process after each render
(the baseline), by the workers themselves on the cluster (``--workers``: no film crosses
to the client).  Each cluster
run follows a baseline run of its own (``--repeat`` rounds: the machine is noisy), and
the medians are compared.  Printed: each wall time, the parallel efficiency ``T_baseline /
T_2workers`` (1: as good as one process on the same two cores) and ``T_1worker / (2
T_2workers)``, and the per-task overhead: the wall time a task costs beyond its own
render, ``(workers x wall - sum of render times) / tasks`` (scheduling, moving the films
back).

``tiles``: one image (default 8K, scenes/whitted.toml, 1 spp) rendered in this process with
2 threads, then in tiles of ``rows`` rows on 2 single-threaded workers, assembled here
(``--repeat`` rounds, medians compared); the ratio of wall times, the peak resident
memory of each worker (VmHWM), and a check that the assembled film equals the
one-process film bit for bit.  Kernels are compiled (or loaded) by a warm-up in every
process first.

``idle``: the CPU seconds (per thread, summed per process) an idle 2-worker LocalCluster
takes with Dask's default settings and with :data:`raytrace.distributed.QUIET_DASK`.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
# this file's folder first on the path would make "import distributed" import this file
sys.path = [p for p in sys.path if Path(p or ".").resolve() != Path(__file__).resolve().parent]
sys.path.insert(0, str(ROOT))

from raytrace import distributed as D  # noqa: E402
from raytrace.renderer import Prepared, render  # noqa: E402
from raytrace.scene import load_scene  # noqa: E402
from raytrace.scene.animate import scene_at  # noqa: E402
from raytrace.scene.settings import with_settings  # noqa: E402

#: how the frames are written with ``--write``: the command line's defaults
#: (raytrace.cli.render's _write_options with no options given)
WRITE = {"previews": True}


@contextlib.contextmanager
def _default_cluster(n):
    """A client of a LocalCluster of ``n`` single-threaded workers with Dask's default
    settings (what :func:`raytrace.distributed.connect` changes), both closed after."""
    import distributed

    with distributed.LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                  dashboard_address=":0", env=D.worker_env(1)) as c:  # fmt: skip
        with distributed.Client(c) as client:
            yield client


def _warm(client, fn, pf, *args):
    """One task on every worker: kernels loaded, the scene prepared, before timing."""
    workers = list(client.scheduler_info()["workers"])
    client.gather([client.submit(fn, pf, *args, pure=False, workers=[w]) for w in workers])


def _timed(client, fn, pf, items, args_of, done):
    """Wall seconds of ``fn(pf, *args_of(item), opts)`` over ``items`` as Dask tasks."""
    t0 = time.perf_counter()
    D.run_tasks(client, lambda it: client.submit(fn, pf, *args_of(it), pure=False), items, done)
    return time.perf_counter() - t0


def _peak_rss_mib():
    """This process's peak resident memory (VmHWM; ru_maxrss would carry over the
    parent's peak into a worker process started by fork and exec)."""
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def _thread_cpu():
    """CPU seconds of each thread of this process, by thread name."""
    import threading

    import psutil

    names = {t.native_id: t.name for t in threading.enumerate()}
    return {names.get(t.id, str(t.id)): t.user_time + t.system_time
            for t in psutil.Process().threads()}  # fmt: skip


def idle(a):
    """CPU an idle 2-worker LocalCluster takes in ``a.seconds``: Dask's defaults against
    :data:`raytrace.distributed.QUIET_DASK` (what ``--workers`` runs with)."""
    print(f"an idle LocalCluster of 2 workers, {a.seconds:.0f} s")
    clusters = (("Dask's defaults", lambda: _default_cluster(2)),
                ("QUIET_DASK", lambda: D.connect(2, quiet=True)))  # fmt: skip
    for label, cluster in clusters:
        with cluster() as client:
            time.sleep(1.0)
            w0, c0 = client.run(_thread_cpu), _thread_cpu()
            time.sleep(a.seconds)
            c1, w1 = _thread_cpu(), client.run(_thread_cpu)
            here = sum(c1.values()) - sum(c0.get(k, 0.0) for k in c1)
            there = [sum(w1[w].values()) - sum(w0[w].get(k, 0.0) for k in w1[w]) for w in w1]
            print(
                f"  {label:16s} client and scheduler {here:.2f} core-s, workers "
                f"{', '.join(f'{x:.2f}' for x in there)} core-s; in all {here + sum(there):.2f}"
            )


def _frame_file(folder, f):
    return str(Path(folder) / f"f_{f:04d}.exr")


def _baseline(sc, size, n, folder=None):
    """Seconds of ``n`` frames rendered one after another here (what ``raytrace render
    --frames`` does; the writing only with ``folder``, each frame's EXR written there as
    the command line writes it), and the first and last films."""
    from raytrace.film import write_render

    t0 = time.perf_counter()
    prep = None
    films = []
    for f in range(n):
        s = with_settings(scene_at(sc, f), **size)
        prep = prep if prep is not None and prep.serves(s) else Prepared(s)
        r = render(s, prepared=prep)
        if folder is not None:
            write_render(r, _frame_file(folder, f), **WRITE)
        films.append(r.film)
    return time.perf_counter() - t0, films[0], films[-1]


def frames(a):
    import numba

    # the animated scene: with_settings would take it at frame 0, and every "frame" would
    # be frame 0 again; the sizes go with each render instead, as --frames does
    sc = load_scene(ROOT / "scenes/animation.toml")
    size = {"width": a.width, "height": a.height, "spp": a.spp}
    n = min(a.frames, sc.animation.frames)
    numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
    render(scene_at(sc, 0), **size)  # warm-up
    _, first, last = _baseline(sc, size, n)
    assert n < 2 or not np.array_equal(first, last), "the frames do not move"
    print(f"{n} frames of animation.toml at {a.width}x{a.height}, {a.spp} spp; {a.repeat} "
          "rounds, each the one-process render then the cluster's (medians; the machine is "
          "noisy)")  # fmt: skip
    if a.write:
        print("  written: each frame's EXR, by this process after each render and by the "
              "workers themselves on the cluster (as the command line does)")  # fmt: skip
    else:
        print("  not written: the cluster's films returned to this process")
    payload = D.make_payload(sc)
    opts = {"threads": 1, **size}
    base, walls = [], {}
    folder = tempfile.TemporaryDirectory(prefix="raytrace-frames-") if a.write else None
    where = folder.name if folder else None

    def args_of(f):
        return (f, opts, (_frame_file(where, f), None, WRITE)) if where else (f, opts)

    for workers in (1, 2):
        with D.connect(workers, quiet=True) as client:
            pf = D.scatter(client, payload)
            _warm(client, D.frame_task, pf, *args_of(0))
            for _ in range(a.repeat):
                base.append(_baseline(sc, size, n, where)[0])
                task_s = []
                wall = _timed(client, D.frame_task, pf, range(n), args_of,
                              lambda f, r, acc=task_s: acc.append(r["task_seconds"]))  # fmt: skip
                walls.setdefault(workers, []).append(
                    (wall, base[-1], (workers * wall - sum(task_s)) / n)
                )
    b = statistics.median(base)
    print(f"  one process, 2 threads: {b:7.2f} s (median of {len(base)}: "
          f"{min(base):.2f} - {max(base):.2f})")  # fmt: skip
    med = {}
    for workers, runs in walls.items():
        med[workers] = w = statistics.median(r[0] for r in runs)
        print(f"  {workers} worker(s) x 1 thread: {w:7.2f} s; one process / this, round by "
              f"round: {', '.join(f'{r[1] / r[0]:.2f}' for r in runs)}; overhead "
              f"{1000 * statistics.median(r[2] for r in runs):.0f} ms per task")  # fmt: skip
    print(f"  parallel efficiency: one process / 2 workers = {b / med[2]:.3f}; "
          f"1 worker / (2 x 2 workers) = {med[1] / (2 * med[2]):.3f}")  # fmt: skip
    if folder is not None:
        folder.cleanup()


def tiles(a):
    import numba

    sc = with_settings(load_scene(ROOT / a.scene), width=a.width, height=a.height, spp=a.spp)
    numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
    small = with_settings(sc, width=64, height=48)
    render(small)  # warm-up
    one = render(sc).film
    rss_one = _peak_rss_mib()
    print(f"{a.scene} at {a.width}x{a.height}, {a.spp} spp, tiles of {a.rows} rows; "
          f"{a.repeat} rounds, each one process's render then the tiled ones")  # fmt: skip
    base, results = [], {"shared": [], "sent": []}
    with D.connect(2, quiet=True) as client:
        pf = D.scatter(client, D.make_payload(sc))
        spf = D.scatter(client, D.make_payload(small))
        _warm(client, D.tile_task, spf, 0, 48, {"threads": 1})
        rows = D.tile_rows(a.height, a.rows)
        for _ in range(a.repeat):
            t0 = time.perf_counter()
            render(sc)
            base.append(time.perf_counter() - t0)
            for mode in ("shared", "sent"):
                task_s = []
                with D.shared_film(one.shape, "/dev/shm") as (path, film):
                    if mode == "sent":
                        path, film = None, np.zeros_like(one)

                    def done(rr, r, film=film, acc=task_s):
                        if r["film"] is not None:
                            film[rr[0] : rr[1]] = r["film"]
                        acc.append(r["task_seconds"])

                    def args_of(rr, p=path):
                        return rr[0], rr[1], {"threads": 1}, p

                    wall = _timed(client, D.tile_task, pf, rows, args_of, done)
                    same = np.array_equal(film, one)
                results[mode].append((wall, base[-1], sum(task_s), same))
        rss = client.run(_peak_rss_mib)
    b = statistics.median(base)
    print(f"  one process, 2 threads: {b:7.2f} s (median of {len(base)}: {min(base):.2f} - "
          f"{max(base):.2f}; this process's peak RSS {rss_one:.0f} MiB)")  # fmt: skip
    tile_mib = a.rows * a.width * one.shape[2] * 4 / 2**20
    for mode, label in (("shared", "rows written to a shared-memory film (a local cluster)"),
                        ("sent", "rows sent back to the client (a remote cluster)")):  # fmt: skip
        runs = results[mode]
        wall = statistics.median(r[0] for r in runs)
        tasks = statistics.median(r[2] for r in runs)
        print(f"  2 workers x 1 thread, {len(rows)} tiles, {label}: {wall:7.2f} s, ratio "
              f"{wall / b:.3f} (round by round {', '.join(f'{r[0] / r[1]:.2f}' for r in runs)}; "
              f"identical: {all(r[3] for r in runs)}); tasks {tasks:.2f} s in all, overhead "
              f"{1000 * (2 * wall - tasks) / len(rows):.0f} ms per tile")  # fmt: skip
    print(
        f"  worker peak RSS: {', '.join(f'{v:.0f} MiB' for v in rss.values())} (a tile's "
        f"film: {tile_mib:.0f} MiB; the whole film: {one.nbytes / 2**20:.0f} MiB)"
    )


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="what", required=True)
    f = sub.add_parser("frames")
    f.add_argument("--frames", type=int, default=48)
    f.add_argument("--width", type=int, default=320)
    f.add_argument("--height", type=int, default=240)
    f.add_argument("--spp", type=int, default=4)
    f.add_argument("--repeat", type=int, default=3)
    f.add_argument(
        "--write",
        action="store_true",
        help="write every frame's EXR, on both sides, as the command line does",
    )
    i = sub.add_parser("idle")
    i.add_argument("--seconds", type=float, default=4.0)
    t = sub.add_parser("tiles")
    t.add_argument("--scene", default="scenes/whitted.toml")
    t.add_argument("--width", type=int, default=7680)
    t.add_argument("--height", type=int, default=4320)
    t.add_argument("--spp", type=int, default=1)
    t.add_argument("--rows", type=int, default=256)
    t.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    print(f"{os.cpu_count()} CPUs")
    {"frames": frames, "tiles": tiles, "idle": idle}[a.what](a)


if __name__ == "__main__":
    main()
