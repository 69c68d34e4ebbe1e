"""Rendering on a Dask cluster: frames, tiles of one image and Mitsuba references as tasks.

``raytrace render ... --workers N`` starts a :class:`distributed.LocalCluster` of N worker
processes; ``--scheduler ADDR`` joins a running cluster.  Without either nothing here is
imported.  Dask distributed (https://distributed.dask.org) schedules the tasks, moves the
data and reruns the tasks of a worker that dies (up to its ``allowed-failures``); this
module only says what a task is:

* the client loads and validates the scene once (a mistake is reported once, as on one
  machine) and sends each worker a :class:`ScenePayload`: the validated scene model and
  the bytes of the mesh files it reads (or, with ``shared_storage``, nothing but their
  paths), scattered once; never an Embree handle;
* a worker writes the payload's meshes to a folder of its own once per scene and keeps
  the prepared scene (geometry and Embree BVH, :class:`raytrace.renderer.Prepared`) for
  the next task of the same scene and geometry;
* a frame task renders one frame of an animation and returns its film, or, where the
  workers share the client's files, writes it there itself (atomically); a tile task
  renders a band of rows of one image (sampling depends only on the pixel and the seed,
  so the assembled image is bit-identical to a one-process render); a reference task
  renders one Mitsuba reference;
* the client writes every other output, atomically (:mod:`raytrace.film`), as results
  arrive, so an interrupted run leaves complete files only and a rerun renders what is
  missing.
"""

from __future__ import annotations

import contextlib
import logging
import os
import re
import sys
import tempfile
import time
import uuid
from collections import OrderedDict
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from . import files
from .errors import UserError

#: A local worker process's resident memory once it has imported numba and Embree and
#: rendered a small tile (210 MiB measured): the floor of what each local worker takes.
WORKER_BYTES = 200 * 2**20
#: Local workers per core at most: more only wait for each other, and an outside user's
#: ``--workers 1000`` on two cores ran for minutes towards 11 GB and was killed.
MAX_WORKERS_PER_CORE = 4

INSTALL = "pip install -e '.[distributed]' (Dask distributed)"
#: the warnings filter that keeps multiprocessing's resource tracker quiet (see connect)
TRACKER_QUIET = "ignore::UserWarning:multiprocessing.resource_tracker"
#: how often (seconds) the client looks for an interrupt while it waits for results
POLL = 0.2
#: how long the client tries to reach a scheduler before it says it cannot
CONNECT_TIMEOUT = "5s"
#: the name of a tiles' shared film file starts so, then the client's process id
FILM_PREFIX = ".raytrace-film-"
#: seconds for the whole connection to a scheduler, its handshake included
HANDSHAKE_TIMEOUT = 20.0
#: seconds a scheduler may take to have its first worker
WORKER_WAIT = 30.0
#: Dask settings of the client, and of the scheduler and workers of a local cluster (they
#: inherit the client's configuration): Dask's defaults poll each event loop every 20 ms,
#: sample every worker's stacks every 10 ms for the dashboard's profile (which sees no
#: further than "in a numba kernel") and read psutil every 0.5 s.  On two cores an idle
#: 2-worker cluster took 0.59 core-seconds in 4 s with the defaults, 0.16 with these
#: (``benchmarks/distributed.py idle``): CPU the renders get instead.
QUIET_DASK = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
}
#: Dask settings of a local cluster's nannies: glibc's own malloc thresholds for the
#: workers.  Dask's nanny sets ``MALLOC_TRIM_THRESHOLD_=65536`` for every worker it
#: spawns (``distributed.nanny.pre-spawn-environ``), to hand freed memory back to the
#: system; setting it also turns off glibc's dynamic mmap threshold, so every array above
#: 128 kB a frame allocates is a fresh mapping, faulted in page by page.  48 frames of
#: animation.toml (320x240, written) in one single-threaded process: 763,000 page faults
#: and 1.9 s of system time with the variable, 10,000 and 0.2 s without.  A render's
#: memory is its film and its scratch, freed and taken again frame after frame, so
#: glibc's default (keep and reuse) is what a worker wants.  A remote cluster's workers
#: keep their own settings.
LOCAL_WORKER_DASK = {"distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None}


def _distributed():
    try:
        import distributed
    except ImportError:
        raise UserError(f"--workers/--scheduler: needs Dask; install it with {INSTALL}") from None
    return distributed


def _client(dist, workers, scheduler, threads):
    """(client, the local cluster or None)."""
    if scheduler is not None:
        return _remote_client(dist, scheduler), None
    cluster = dist.LocalCluster(
        n_workers=workers, threads_per_worker=threads, processes=True,
        dashboard_address=":0", silence_logs=logging.CRITICAL, env=worker_env(threads),
    )  # fmt: skip
    return dist.Client(cluster, set_as_default=True), cluster


def _remote_client(dist, scheduler):
    """A client of the scheduler at ``scheduler`` with at least one worker, or UserError.

    distributed's ``timeout`` bounds the TCP connection, not its handshake: a port where
    something else listens (a web server, which waits for a request line) held the
    client for good, and one that speaks first (ssh) made it read a garbage frame length
    and fail allocating exabytes.  So the client is made in a thread of its own and given
    HANDSHAKE_TIMEOUT seconds in all; any failure of it is the address's."""
    import threading

    box: list = []

    def make():
        try:
            box.append(dist.Client(scheduler, timeout=CONNECT_TIMEOUT, set_as_default=True))
        except BaseException as e:  # handed to the caller's thread
            box.append(e)

    t = threading.Thread(target=make, daemon=True, name="raytrace-dask-connect")
    t.start()
    t.join(HANDSHAKE_TIMEOUT)
    where = f"--scheduler {scheduler}"
    if not box:
        raise UserError(f"{where}: no Dask scheduler answered within {HANDSHAKE_TIMEOUT:g} s "
                        "(is something else listening there?)")  # fmt: skip
    client = box[0]
    if isinstance(client, ValueError):
        raise client  # distributed's parse of the address: connect() says what is expected
    if isinstance(client, (OSError, TimeoutError)):
        raise UserError(f"{where}: cannot reach the Dask scheduler ({client})") from None
    if isinstance(client, BaseException):
        why = " ".join(str(client).split())[:200]
        raise UserError(f"{where}: not a Dask scheduler, or it refused this client "
                        f"({type(client).__name__}: {why})") from None  # fmt: skip
    try:
        client.wait_for_workers(1, timeout=WORKER_WAIT)
    except (TimeoutError, OSError):
        with contextlib.suppress(Exception):
            client.close(timeout=5)
        raise UserError(f"{where}: the scheduler has no workers (waited {WORKER_WAIT:g} s); "
                        f"start some with: dask worker {scheduler}") from None  # fmt: skip
    return client


def check_local_workers(n: int, threads: int = 1) -> None:
    """UserError before anything starts where a local cluster of ``n`` worker processes
    of ``threads`` kernel threads each would swamp this machine: more than
    MAX_WORKERS_PER_CORE workers or threads per core this process may use, or ``n``
    WORKER_BYTES beyond the memory available."""
    from .film import available_memory

    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    cores = max(1, cores or 1)
    if n > MAX_WORKERS_PER_CORE * cores:
        raise UserError(
            f"--workers {n}: this machine has {cores} cores; a local cluster of more than "
            f"{MAX_WORKERS_PER_CORE * cores} worker processes ({MAX_WORKERS_PER_CORE} per core) "
            "only makes them wait for each other (--scheduler ADDR joins a larger cluster)"
        )
    if n * threads > MAX_WORKERS_PER_CORE * cores:
        raise UserError(
            f"--threads-per-worker {threads}: {n} worker{'s' if n > 1 else ''} of {threads} "
            f"threads on {cores} "
            f"cores; more than {MAX_WORKERS_PER_CORE * cores} threads in all "
            f"({MAX_WORKERS_PER_CORE} per core) only wait for each other"
        )
    avail = available_memory()
    if avail is not None and n * WORKER_BYTES > avail:
        raise UserError(
            f"--workers {n}: {n} worker processes need about {n * WORKER_BYTES / 2**30:.1f} GiB "
            f"of memory, {avail / 2**30:.1f} GiB is available"
        )


@contextlib.contextmanager
def _sigint_ignored(local: bool):
    """SIGINT ignored while a local cluster starts (``local``), so that its worker
    processes inherit the ignored signal for their whole life (an ignored disposition
    survives exec, and Python then installs no KeyboardInterrupt handler): a Ctrl-C in
    the terminal, which goes to the whole process group, reaches only this process,
    which shuts the cluster down and says so in one line.  (Each worker had printed a
    KeyboardInterrupt traceback, 30 - 70 lines in all.)  The price: a Ctrl-C in the
    second or so while the cluster starts is not seen.  (Blocking the signal instead
    does not reach the workers: distributed starts them from threads of its own.)
    Outside the main thread nothing changes."""
    import signal
    import threading

    if not (local and threading.current_thread() is threading.main_thread()):
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


@contextlib.contextmanager
def connect(workers: int | None = None, scheduler: str | None = None, threads: int = 1,
            quiet: bool = False):  # fmt: skip
    """A :class:`distributed.Client`: of a new LocalCluster of ``workers`` processes with
    ``threads`` threads each, or of the scheduler at ``scheduler``; closed (and the local
    cluster shut down) on the way out, also on an interrupt.  The client, and the
    scheduler and workers of a local cluster, run with :data:`QUIET_DASK`, a local
    cluster's workers also with :data:`LOCAL_WORKER_DASK`."""
    import dask

    dist = _distributed()
    # Dask's own log lines stay out of the terminal, here and (silence_logs) in the local
    # workers: what the user needs to know arrives as a task's exception or as one line of
    # ours.  ERROR was not enough: during a shutdown after SIGINT, under load, a worker's
    # or the client's event loop can log a callback's traceback at ERROR
    # ("tornado.application"), which the one-line promise does not allow.
    for name in ("distributed", "distributed.client", "distributed.nanny",
                 "distributed.scheduler", "distributed.worker", "tornado",
                 "tornado.application", "asyncio"):  # fmt: skip
        logging.getLogger(name).setLevel(logging.CRITICAL)
    port = re.search(r":(\d+)/?$", scheduler or "")
    if port is not None and not 0 < int(port[1]) < 65536:
        raise UserError(f"--scheduler {scheduler}: port {port[1]}: expected 1 ... 65535")
    if scheduler is None:
        check_local_workers(workers, threads)
        # multiprocessing's resource tracker, a process of its own started with this
        # interpreter's -W options, warns in two lines of "leaked semaphore objects" when
        # this process ends at once on an interrupt (and then removes them): not a line
        # the one-line promise allows
        if TRACKER_QUIET not in sys.warnoptions:
            sys.warnoptions.append(TRACKER_QUIET)
    try:
        local = {} if scheduler is not None else LOCAL_WORKER_DASK
        with dask.config.set({**QUIET_DASK, **local}), _sigint_ignored(scheduler is None):
            client, cluster = _client(dist, workers, scheduler, threads)
    except ValueError as e:  # distributed's parse of the address
        raise UserError(f"--scheduler {scheduler}: expected an address like tcp://host:8786 "
                        f"({e})") from None  # fmt: skip
    except (OSError, TimeoutError) as e:
        where = f"--scheduler {scheduler}" if scheduler else f"--workers {workers}"
        raise UserError(f"{where}: cannot reach the Dask scheduler ({e})") from None
    try:
        if not quiet:
            n = len(client.scheduler_info().get("workers", {}))
            print(f"dask: {n} workers, dashboard {client.dashboard_link}", file=sys.stderr)
        yield client
    finally:
        with contextlib.suppress(Exception):
            client.close(timeout=5)
        if cluster is not None:
            with contextlib.suppress(Exception):
                cluster.close(timeout=5)


def worker_env(threads: int) -> dict:
    """The environment of a local worker process with ``threads`` threads: numba's (and
    OpenMP's) thread pool that size, so idle kernel threads of one worker do not take the
    cores of another."""
    n = str(max(1, int(threads)))
    return {"NUMBA_NUM_THREADS": n, "OMP_NUM_THREADS": n}


# ------------------------------------------------------------------ what workers receive
@dataclass
class ScenePayload:
    """A validated scene as a worker receives it.  ``files``: the bytes of every file the
    geometry is read from, by the client's absolute path (None: the workers see the
    client's paths, shared storage)."""

    scene: object  #: raytrace.scene.Scene
    key: str  #: names this payload (what the workers cache under)
    files: dict | None


def _mesh_files(scene) -> list[Path]:
    """Files the geometry of ``scene`` is built from: the objects' ``file`` parameters and
    what those files read in turn (:func:`raytrace.geometry.shapes.mesh_companions`)."""
    from .geometry.shapes import mesh_companions

    out: dict[Path, None] = {}
    for o in scene.objects:
        for v in o.params.values():
            if isinstance(v, Path) and v not in out and v.is_file():
                out[v] = None
                for c in mesh_companions(v):
                    out.setdefault(c, None)
    return list(out)


def make_payload(scene, shared_storage: bool = False) -> ScenePayload:
    """The payload of ``scene`` (its settings as they are: the caller applies overrides
    first or passes them to the tasks).  Each payload has a key of its own."""
    blobs = None if shared_storage else {str(p): p.read_bytes() for p in _mesh_files(scene)}
    return ScenePayload(scene, uuid.uuid4().hex, blobs)


# ------------------------------------------------------------------ on a worker
#: payloads a worker keeps (their scenes, mesh files and prepared geometry): a long-lived
#: worker of a shared cluster serves one run after another
KEEP_PAYLOADS = 2
_SCENES: OrderedDict = OrderedDict()  # payload key -> the scene, mesh paths local here
_PREPARED: dict = {}  # payload key -> the last Prepared of that scene


def _forget_old() -> None:
    import shutil

    while len(_SCENES) > KEEP_PAYLOADS:
        key, _ = _SCENES.popitem(last=False)
        _PREPARED.pop(key, None)
        shutil.rmtree(_worker_folder() / key[:16], ignore_errors=True)


def _worker_folder() -> Path:
    """This worker's scratch folder (Dask's own ``local_directory``, removed with the
    worker), or one below the temporary folder outside a Dask worker."""
    try:
        from distributed import get_worker

        return Path(get_worker().local_directory) / "raytrace"
    except (ImportError, ValueError):
        return Path(tempfile.gettempdir()) / f"raytrace-worker-{os.getpid()}"


def _local_scene(p: ScenePayload):
    """The payload's scene with its mesh files written below this worker's temporary
    folder (once per payload) and the objects' paths pointing there."""
    got = _SCENES.get(p.key)
    if got is not None:
        _SCENES.move_to_end(p.key)
        return got
    scene = p.scene
    if p.files:
        root = _worker_folder() / p.key[:16]
        where = {}
        for src, data in p.files.items():
            dst = root / Path(src).relative_to(Path(src).anchor)
            dst.parent.mkdir(parents=True, exist_ok=True)
            if not dst.is_file() or dst.stat().st_size != len(data):
                dst.write_bytes(data)
            where[src] = dst
        objects = [
            replace(
                o,
                params={
                    k: where.get(str(v), v) if isinstance(v, Path) else v
                    for k, v in o.params.items()
                },
            )  # fmt: skip
            for o in scene.objects
        ]
        scene = replace(scene, objects=objects)
    _SCENES[p.key] = scene
    _forget_old()
    return scene


def _prepared(key: str, scene):
    from .renderer import Prepared

    prep = _PREPARED.get(key)
    if prep is None or not prep.serves(scene):
        prep = _PREPARED[key] = Prepared(scene)
    return prep


def _render_options(options: dict) -> dict:
    """A task's render() overrides; its ``threads`` entry, if any, sets numba's kernel
    threads for this task (bounded by the worker's pool)."""
    n = options.get("threads")
    if n:
        import numba

        numba.set_num_threads(max(1, min(int(n), numba.config.NUMBA_NUM_THREADS)))
    return {k: v for k, v in options.items() if k != "threads"}


def _summary(result) -> dict:
    return {"counts": result.counts, "seconds": result.seconds, "timings": result.timings,
            "spp": result.spp}  # fmt: skip


def frame_task(payload: ScenePayload, frame: int, options: dict, write=None) -> dict:
    """Render frame ``frame``: {"film" (H, W, C) float32, counts, seconds, ...}.

    With ``write`` = (EXR path, PNG path or None, :func:`raytrace.film.write_render`'s
    keywords), on a file system the client shares, the worker writes the frame's outputs
    itself (atomically, as the client would) and "film" is None: no film crosses to the
    client, whose process stays idle; "clamped" lists what the half-float range clamped."""
    from .renderer import render
    from .scene.animate import scene_at

    opts = _render_options(options)
    scene = scene_at(_local_scene(payload), frame)
    t0 = time.perf_counter()
    prep = _prepared(payload.key, scene) if opts.get("engine", "raytrace") == "raytrace" else None
    r = render(scene, prepared=prep, **opts)
    film, clamped = r.film, []
    if write is not None:
        from .film import write_render

        out, png, how = write
        clamped = write_render(r, out, png=png, **how)
        film = None
    return {"film": film, "clamped": clamped, "task_seconds": time.perf_counter() - t0,
            **_summary(r)}  # fmt: skip


def tile_task(payload: ScenePayload, r0: int, r1: int, options: dict, film_file=None) -> dict:
    """Render rows ``r0 .. r1 - 1`` of the image: {"film" (r1 - r0, W, C), counts, ...}.
    With ``film_file`` (:func:`shared_film`'s path, on a file system the client shares)
    the rows are written into it instead and "film" is None: nothing to send back."""
    from .renderer import render

    opts = _render_options(options)
    scene = _local_scene(payload)
    t0 = time.perf_counter()
    r = render(scene, prepared=_prepared(payload.key, scene), rows=(r0, r1), **opts)
    film = r.film[r0:r1]
    if film_file is not None:
        mm = np.memmap(film_file, np.float32, "r+", shape=r.film.shape)
        mm[r0:r1] = film
        mm.flush()
        del mm
        film = None
    else:
        film = np.ascontiguousarray(film)
    return {"film": film, "task_seconds": time.perf_counter() - t0, **_summary(r)}


@contextlib.contextmanager
def shared_film(shape: tuple, folder: Path):
    """An (H, W, C) float32 film as a memory-mapped file in ``folder`` that tile tasks
    write their rows into (workers on this machine, or on a file system it shares):
    yields (path, array); the file is removed on the way out."""
    from .film import check_memory

    n = int(np.prod(shape)) * 4
    folder = Path(folder)
    free = os.statvfs(folder)
    if free.f_bavail * free.f_frsize < n:
        raise UserError(f"{folder}: needs {n / 2**30:.1f} GiB free for the tiles' film")
    check_memory(n, f"the assembled {shape[1]}x{shape[0]} film")
    # a client killed with SIGKILL leaves its film here (in /dev/shm: memory): the next
    # run removes those of dead clients
    files.remove_dead_temporaries(folder, FILM_PREFIX, ".tmp")
    fd, name = tempfile.mkstemp(prefix=f"{FILM_PREFIX}{os.getpid()}.", suffix=".tmp", dir=folder)
    try:
        os.ftruncate(fd, n)
        os.close(fd)
        yield name, np.memmap(name, np.float32, "r+", shape=shape)
    finally:
        with contextlib.suppress(OSError):
            os.unlink(name)


def reference_task(payload: ScenePayload, options: dict):
    """Render the Mitsuba reference of the payload's scene (ReferenceResult)."""
    from .validation.reference import render_reference

    return render_reference(_local_scene(payload), **options)


# ------------------------------------------------------------------ on the client
def _errors(fut):
    """The worker's exception as one line (a UserError keeps its message)."""
    try:
        fut.result()
    except UserError:
        raise
    except Exception as e:  # noqa: BLE001 - anything a worker raised, said in one line
        name = type(e).__name__
        if name == "KilledWorker":
            raise UserError(f"dask: a task killed every worker it ran on ({e})") from None
        raise UserError(f"dask: a task failed: {name}: {e}") from None


def run_tasks(client, submit, items, on_result, progress=None) -> None:
    """Submit ``submit(item) -> future`` for every item and call ``on_result(item, value)``
    as each finishes (in completion order), checking for an interrupt every POLL seconds;
    ``progress(n_done)`` after each.  On any way out before the end the remaining tasks
    are cancelled."""
    dist = _distributed()
    item_of = {}
    for it in items:
        item_of[submit(it)] = it
    pending = set(item_of)
    done_n = 0
    try:
        while pending:
            files.check_interrupt()
            try:
                done, pending = dist.wait(list(pending), timeout=POLL,
                                          return_when="FIRST_COMPLETED")  # fmt: skip
            except TimeoutError:  # nothing finished in POLL seconds: look for an interrupt
                continue
            pending = set(pending)
            for fut in done:
                if fut.status != "finished":
                    _errors(fut)
                on_result(item_of.pop(fut), fut.result())
                fut.release()
                done_n += 1
                if progress is not None:
                    progress(done_n)
    finally:
        if pending:
            with contextlib.suppress(Exception):
                client.cancel(list(pending), force=True)


def scatter(client, payload: ScenePayload):
    """The payload on every worker (one copy each), as a future tasks take."""
    return client.scatter(payload, broadcast=True, hash=False)


def tile_rows(height: int, rows: int) -> list[tuple[int, int]]:
    """(r0, r1) bands of about ``rows`` rows (rounded up to a multiple of
    :data:`raytrace.renderer.TILE_ALIGN`) covering the image."""
    from .renderer import TILE_ALIGN

    step = max(TILE_ALIGN, -(-int(rows) // TILE_ALIGN) * TILE_ALIGN)
    return [(r0, min(height, r0 + step)) for r0 in range(0, height, step)]
