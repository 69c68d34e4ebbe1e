"""Where numba caches the compiled kernels: a folder named by the package's sources.

numba keys a cached function by the timestamp of the file that defines it and nothing
else, so a kernel that inlines code from another module (every kernel here inlines
:mod:`raytrace.shading`, :mod:`raytrace.camera`, the Embree wrappers ...) would load
stale machine code after that other module changed: a wrong image, silently.  Before any
kernel module is imported, :func:`configure` points numba's cache at
``BASE/kernels-KEY``, KEY a hash of the path, size and modification time of every
file compiled code depends on (:data:`KERNEL_SOURCES`), so a change to any of them
compiles afresh (the old folder is
left for the old sources; at most ``KEEP`` are kept under the default BASE).

BASE is ``NUMBA_CACHE_DIR`` when that is set (each key still gets a folder of its own),
else ``$XDG_CACHE_HOME/raytrace`` (``~/.cache/raytrace``).  ``RAYTRACE_KERNEL_CACHE``
names the folder outright: no key, so it holds the kernels of one state of the sources
(empty it after editing them; tests and benchmarks use it for a cache of their own).  A
folder that cannot be written is replaced by one under the system's temporary folder
(:func:`configure`).  Reading the directory costs about 1 ms per import.
"""

from __future__ import annotations

import hashlib
import os
import sys
from pathlib import Path

KEEP = 8
PACKAGE = Path(__file__).resolve().parent
#: The files compiled code depends on: every module that defines a kernel (``@njit``,
#: numba ``overload``) and every module a kernel takes a name from (its constants, the
#: layouts); tests/test_jitcache.py derives that set from the sources and checks it is
#: here.  Editing anything else (the CLI, the scene loader, the plots) keeps the kernels.
KERNEL_SOURCES = (
    "accel/embree.py",
    "camera.py",
    "config.py",
    "film.py",
    "geometry/__init__.py",
    "geometry/normals.py",
    "geometry/obj_scan.py",
    "geometry/ply_faces.py",
    "integrators/painter.py",
    "integrators/raster.py",
    "integrators/screen.py",
    "integrators/whitted.py",
    "profiling/replay.py",
    "shading/brdf.py",
    "shading/layout.py",
    "shading/lights.py",
    "shading/texture.py",
)


def kernel_files(root: Path = PACKAGE) -> list[Path]:
    """The KERNEL_SOURCES under ``root`` that exist."""
    return [root / n for n in KERNEL_SOURCES if (root / n).is_file()]


def source_key(root: Path = PACKAGE) -> str:
    """16 hex digits naming the state of the kernel sources under ``root`` (the package)."""
    h = hashlib.sha1()
    for p in kernel_files(root):
        st = p.stat()
        h.update(f"{p.relative_to(root)}\0{st.st_size}\0{st.st_mtime_ns}\n".encode())
    return h.hexdigest()[:16]


def _prune(base: Path, keep: Path) -> None:
    """Remove all but the KEEP most recently used ``kernels-*`` folders of ``base``."""
    import shutil

    try:
        dirs = sorted(
            (d for d in base.glob("kernels-*") if d.is_dir() and d != keep),
            key=lambda d: d.stat().st_mtime,
            reverse=True,
        )
    except OSError:
        return
    for d in dirs[KEEP - 1 :]:
        shutil.rmtree(d, ignore_errors=True)


def _unwritable(folder: Path) -> str | None:
    """None where files can be made in ``folder`` (made if missing), else why not: what
    numba checks before it caches there (and, failing, moves on to the package's own
    ``__pycache__`` folders, which are not keyed)."""
    probe = folder / f".probe-{os.getpid()}-{id(folder):x}"
    try:
        folder.mkdir(parents=True, exist_ok=True)
        os.close(os.open(probe, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o600))
        os.unlink(probe)
    except OSError as e:
        return e.strerror or type(e).__name__
    return None


def _fallback(name: str | None) -> Path | None:
    """A folder of our own under the system's temporary folder: keyed (``name``) where the
    sources could be keyed, else a fresh one (every kernel compiled again); None where
    not even that can be made."""
    import tempfile

    uid = getattr(os, "getuid", lambda: "user")()
    if name is not None:
        folder = Path(tempfile.gettempdir()) / f"raytrace-kernels-{uid}" / name
        if _unwritable(folder) is None:
            return folder
    try:
        return Path(tempfile.mkdtemp(prefix="raytrace-kernels-"))
    except OSError:
        return None


def configure() -> Path | None:
    """Point numba's cache at this source state's folder (see the module docstring);
    returns it.

    A folder that cannot be written (read-only, not a folder, no permission) would make
    numba cache in the package's own ``__pycache__`` folders, whose kernels are not keyed
    by the sources: a stale kernel, a wrong image.  Such a folder is replaced, with one
    warning line, by a keyed folder under the system's temporary folder (or a fresh one
    there); None only where no folder at all can be made (numba's default then applies,
    also with a warning)."""
    explicit = os.environ.get("RAYTRACE_KERNEL_CACHE")
    user = os.environ.get("NUMBA_CACHE_DIR")
    try:
        name = f"kernels-{source_key()}"
    except OSError:
        name = None
    if explicit:
        folder = Path(explicit)
    elif name is None:
        folder = _fallback(None)
    else:
        xdg = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
        base = Path(user) if user else Path(xdg) / "raytrace"
        # a child process inherits the folder chosen here: the same sources, the same one
        folder = base if base.name == name else base / name
    new = folder is not None and not folder.exists()
    why = "no folder could be made" if folder is None else _unwritable(folder)
    if why is not None:
        chosen = _fallback(name)
        from .errors import warn

        where = f"{chosen}" if chosen is not None else "where numba chooses (not keyed)"
        warn(folder if folder is not None else "raytrace", None,
             f"the kernel cache folder cannot be written ({why}); kernels are cached "
             f"{'in ' if chosen is not None else ''}{where} instead")  # fmt: skip
        if chosen is None:
            return None
        folder, new = chosen, False
    else:
        try:
            os.utime(folder)  # most recently used
        except OSError:
            pass
    if new and not explicit and not user:
        _prune(folder.parent, folder)
    # numba reads the setting when a function is decorated; children inherit it
    os.environ["NUMBA_CACHE_DIR"] = str(folder)
    if "numba" in sys.modules:
        sys.modules["numba"].config.CACHE_DIR = str(folder)
    return folder


# ------------------------------------------------------------------ lean cache loads
#: Set to 1 (or true, yes, on) to load cached kernels after numba's whole set-up.
FULL_SETUP_ENV = "RAYTRACE_NUMBA_FULL_SETUP"
_CACHING = "numba.core.caching"
#: The names numba's own ``Cache.load_overload`` uses; where a numba release changes
#: them, its method is left as it is.
_LOAD_NAMES = {"refresh", "_guard_against_spurious_io_errors", "_load_overload"}
_FULL_SETUP: list = [False]


def _lean_load_overload(self, sig, target_context):
    """numba's ``Cache.load_overload``, without its ``target_context.refresh()`` (unless
    FULL_SETUP_ENV asks for it): the runtime (NRT, whose symbols loaded machine code links
    against) is initialised, and the cached function is rebuilt from its object code.  A
    cache entry that cannot be read (a truncated or garbled file) is a miss: one warning
    line, the function's index emptied, and numba compiles it again and rewrites it."""
    if _FULL_SETUP[0]:
        target_context.refresh()
    else:
        from numba.core.runtime import rtsys

        rtsys.initialize(target_context)
    with self._guard_against_spurious_io_errors():
        try:
            return self._load_overload(sig, target_context)
        except Exception as e:  # a damaged file, whatever the error: compile instead
            from .errors import one_line, warn

            what = getattr(getattr(self, "_py_func", None), "__qualname__", "a kernel")
            warn(self.cache_path, None,
                 f"the cached machine code of {what} cannot be read "
                 f"({type(e).__name__}: {one_line(e, 120)}); compiling it again")  # fmt: skip
            try:
                self.flush()
            except OSError:
                pass
            return None


_SAVE_WARNED: list = [False]


def _safe_save_overload(self, sig, data):
    """numba's ``Cache.save_overload``, where a write that fails (a full disk, a file-size
    limit: sweep 17 saw numba's OSError end a render in a traceback) is one warning line
    for the process and no error: the kernel runs, and is compiled again next time."""
    try:
        self._save_overload(sig, data)
    except OSError as e:
        if not _SAVE_WARNED[0]:
            _SAVE_WARNED[0] = True
            from .errors import warn

            warn(self.cache_path, None,
                 f"cannot save compiled kernels here ({e.strerror or e}): they are "
                 "compiled again by the next process")  # fmt: skip


def _lean_loads(caching) -> bool:
    """Replace ``caching.Cache.load_overload`` (module ``numba.core.caching``) by
    :func:`_lean_load_overload`, and its ``save_overload`` by
    :func:`_safe_save_overload`; returns whether the load was replaced."""
    cache = getattr(caching, "Cache", None)
    save = getattr(cache, "save_overload", None)
    if save is not None and "_save_overload" in getattr(getattr(save, "__code__", None),
                                                         "co_names", ()):  # fmt: skip
        cache.save_overload = _safe_save_overload
    own = getattr(cache, "load_overload", None)
    if own is None or own is _lean_load_overload:
        return own is _lean_load_overload
    if not _LOAD_NAMES <= set(getattr(getattr(own, "__code__", None), "co_names", ())):
        return False  # another numba: its own method, unchanged
    cache.load_overload = _lean_load_overload
    return True


class _AfterCachingImport:
    """A one-shot import hook: once ``numba.core.caching`` has been executed (numba
    imports it with itself), :func:`_lean_loads` is applied to it."""

    def find_spec(self, name, path=None, target=None):
        if name != _CACHING:
            return None
        import importlib.util

        sys.meta_path.remove(self)
        spec = importlib.util.find_spec(name)
        if spec is None or spec.loader is None or not hasattr(spec.loader, "exec_module"):
            return spec
        run = spec.loader.exec_module

        def exec_module(module):
            run(module)
            _lean_loads(module)

        spec.loader.exec_module = exec_module
        return spec


def lean_cache_loads() -> None:
    """Make numba load cached kernels without its whole set-up (unless FULL_SETUP_ENV
    is 1, true, yes or on), and read a damaged cache entry as a miss.

    numba's ``Cache.load_overload`` first calls ``target_context.refresh()``, which
    imports some 40 numba modules (the typing and lowering registries of every numba
    feature: linear algebra, dicts, random generators, datetimes ...) and installs their
    declarations: 0.14 s of every warm ``raytrace render`` on the development machine,
    a quarter of the process, and none of it needed to run machine code read from the
    cache.  A compilation still gets all of it (numba's compiler refreshes both
    contexts itself), so only loads change.  What a loaded function does need: numba's
    runtime, initialised here, the C helpers and math symbols, which numba registers
    when its target context is made, and the modules of the types in the cached
    signature, which unpickling it imports; parallel kernels start their threads through
    their own ``reload_init``.  Images are bit-identical with and without
    (tests/test_jitcache.py).  This applies to every numba function of the process with
    ``cache=True``, the caller's own included.  Applied now when numba is imported, else
    by an import hook when it is."""
    flag = os.environ.get(FULL_SETUP_ENV, "").strip().lower()
    _FULL_SETUP[0] = flag in ("1", "true", "yes", "on")
    caching = sys.modules.get(_CACHING)
    if caching is not None:
        _lean_loads(caching)
    elif not any(isinstance(f, _AfterCachingImport) for f in sys.meta_path):
        sys.meta_path.insert(0, _AfterCachingImport())


def _ready(x):
    return x[0] + 1.0


_READY: list = []


def numba_setup() -> float:
    """Do numba's one-time set-up now; returns the seconds it took (0.0 once done).

    The first call of any compiled function in a process sets up numba's target
    context (0.02 - 0.04 s with :func:`lean_cache_loads`; numba's whole set-up, which a
    compilation needs, 0.2 - 0.25 s).  :class:`raytrace.renderer.Prepared` calls this first, so that
    this start-up cost, like an import, is reported as a stage of its own (``numba`` in
    the render's timings) instead of inside whichever stage calls a kernel first (the
    mesh normals of ``geometry``, before the render's own kernel loads).  What it calls is
    a trivial cached function of an array (a few ms to load; numba keys it by this file):
    numba's first look at an array's type imports a numpy submodule (25 ms), also once.
    """
    if _READY:
        return 0.0
    import time

    import numba
    import numpy as np

    t = time.perf_counter()
    fn = numba.njit(cache=True)(_ready)
    fn(np.zeros(1))
    _READY.append(fn)
    return time.perf_counter() - t
