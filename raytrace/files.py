"""Writing files so that nothing is lost: atomic replacement, stale temporaries, interrupts.

Every output (images, JSON, HTML) is written to a temporary file in the destination folder
and renamed over the target only once it is complete (:func:`atomic_target`), so readers
see the old file or the whole new one, never half of one.  The temporary's name carries
the target's name, the writing process's id and a marker,
``.TARGET.PID.XXXXXXXX.raytrace-tmp.SUFFIX`` (the real suffix last, since image writers
choose the format by it); a process killed with SIGKILL cannot remove its temporary, so
the next write to the same target removes those of dead processes that are older than
itself (:func:`remove_stale`), and nothing else.

An interrupt (SIGINT, SIGTERM; the command line installs the handler) is recorded with
:func:`interrupt`; :func:`atomic_target` checks it at the moment of renaming, so an
interrupted run never replaces an output, even when the interrupt arrived while a library
was busy and its ``KeyboardInterrupt`` was swallowed.  The outputs of one result (a
render's EXR, PNG and statistics; a reference's three files; a frame's) are renamed
together (:func:`one_commit`): all of them or none.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
import time
from pathlib import Path

from .errors import UserError

#: Marker in the names of our temporaries (see the module docstring).
TMP_MARKER = ".raytrace-tmp"

_interrupted: int | None = None  # the signal number of the first interrupt, if any
_batch: list | None = None  # (temporary, target) of each output awaiting one_commit()
_written = 0  # outputs this command replaced (or created): the interrupt's message says
_elsewhere = 0  # ... and those other processes (Dask workers) put in place for it
_critical = 0  # > 0 while a temporary is being created or removed (see critical())
_started = time.time()  # this process's start, for stale-temporary cleanup


def interrupt(signum: int) -> None:
    """Record an interrupt (first one wins); outputs are no longer committed."""
    global _interrupted
    if _interrupted is None:
        _interrupted = signum


def clear_interrupt() -> None:
    """Forget a recorded interrupt and the outputs written (the command line does this as
    it starts, so that one process can run several commands, as the tests do)."""
    global _interrupted, _written, _elsewhere
    _interrupted = None
    _written = _elsewhere = 0


def outputs_written() -> int:
    """How many outputs this command has put in place (each whole), here and by others."""
    return _written + _elsewhere


def pending(path) -> Path:
    """Where output ``path``'s content is now: its temporary while it awaits the
    :func:`one_commit` it was written in (a page that embeds a picture written beside
    it reads it there), else ``path`` itself."""
    path = Path(path)
    for tmp, target in _batch or ():
        if target == path:
            return tmp
    return path


def written_elsewhere(n: int) -> None:
    """``n``: the outputs other processes (Dask workers) put in place for this command,
    counted on disk, for :func:`outputs_written`."""
    global _elsewhere
    _elsewhere = int(n)


@contextlib.contextmanager
def one_commit():
    """The outputs written inside (each through :func:`atomic_target`) replace their
    targets together, as the block ends: an error or an interrupt before then replaces
    none of them, and the renames run as one :func:`critical` section (an interrupt
    during them is recorded and raised after), so a render's EXR, PNG and statistics, or
    a reference's three files, are all new or all old.  Nested, the outermost commits."""
    global _batch, _written
    if _batch is not None:
        yield
        return
    _batch = batch = []
    try:
        yield
        with critical():
            check_interrupt()
            while batch:
                tmp, path = batch[0]
                try:
                    os.replace(tmp, path)
                except OSError as e:
                    raise UserError(f"{path}: cannot write: {e.strerror}") from None
                batch.pop(0)
                _written += 1
    finally:
        _batch = None
        with critical():
            for tmp, _ in batch:
                with contextlib.suppress(OSError):
                    tmp.unlink()


def interrupted() -> int | None:
    """The signal number of the interrupt recorded, or None."""
    return _interrupted


def check_interrupt() -> None:
    """Raise KeyboardInterrupt when an interrupt has been recorded."""
    if _interrupted is not None:
        raise KeyboardInterrupt


@contextlib.contextmanager
def critical():
    """A section an interrupt must not cut in two (creating a temporary and taking charge
    of it, removing it): the signal handler records the interrupt but defers raising it
    while :func:`in_critical` is true."""
    global _critical
    _critical += 1
    try:
        yield
    finally:
        _critical -= 1


def in_critical() -> bool:
    """Whether a :func:`critical` section is running."""
    return _critical > 0


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def remove_stale(path: Path, before: float | None = None) -> list[Path]:
    """Remove our temporaries for ``path`` left by dead processes before this one started
    (or before the time ``before``, seconds since the epoch).

    Returns the files removed."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    return remove_dead_temporaries(folder, f".{path.name}.", TMP_MARKER + path.suffix, before)


def remove_dead_temporaries(folder: Path, prefix: str, suffix: str,
                            before: float | None = None) -> list[Path]:  # fmt: skip
    """Remove the files ``PREFIX PID . ... SUFFIX`` in ``folder`` whose process PID is
    dead and that are older than this process (or than ``before``, seconds since the
    epoch: a caller that knows every process that may write there is on this machine,
    such as the client of a local cluster once its tasks are done): what a process
    killed with SIGKILL left (it had no chance to remove them).  Returns the files
    removed."""
    removed = []
    if before is None:
        # Files older than this process cannot appear while it runs, so the folder is
        # listed once per process: listing it for every output was n listings of a
        # folder that fills with this command's own pending temporaries, O(n^2) (an
        # export of 30,000 meshes ran over 300 s; 10,000 frames took 199 s)
        entries = _old_files(folder)
        before = _started
    else:
        try:
            entries = [e for e in os.scandir(folder) if e.name.endswith(suffix)]
        except OSError:
            return removed
    for e in list(entries):
        name = e.name
        if not (name.startswith(prefix) and name.endswith(suffix)):
            continue
        pid_text = name[len(prefix) :].split(".", 1)[0]
        if not pid_text.isdigit():
            continue
        pid = int(pid_text)
        try:
            old = e.stat(follow_symlinks=False).st_mtime < before
        except OSError:
            continue
        if pid != os.getpid() and old and not _alive(pid) and e.is_file(follow_symlinks=False):
            with contextlib.suppress(OSError):
                os.unlink(e.path)
                removed.append(Path(e.path))
                if e in entries:
                    entries.remove(e)
    return removed


#: folder -> its entries older than this process that may be a temporary of ours
#: (:func:`_old_files`)
_OLD_FILES: dict[str, list] = {}


def _old_files(folder: Path) -> list:
    """The entries of ``folder`` whose name holds a temporary's marker (:data:`TMP_MARKER`
    or ``.tmp``) and that are older than this process, listed at the first call for the
    folder and kept (the list shrinks as they are removed); [] where it cannot be
    read."""
    key = os.path.abspath(folder)
    if key not in _OLD_FILES:
        found = []
        try:
            for e in os.scandir(folder):
                if TMP_MARKER in e.name or e.name.endswith(".tmp"):
                    with contextlib.suppress(OSError):
                        if e.stat(follow_symlinks=False).st_mtime < _started:
                            found.append(e)
        except OSError:
            return []
        _OLD_FILES[key] = found
    return _OLD_FILES[key]


#: the characters mkstemp puts between a temporary's prefix and suffix
_RANDOM_CHARS = 8


def _affixes(path: Path) -> tuple[str, str]:
    """(prefix, suffix) of :func:`atomic_target`'s temporaries for ``path``."""
    return f".{path.name}.{os.getpid()}.", TMP_MARKER + path.suffix


def _name_max(folder: Path) -> int:
    """The longest file name (bytes) the file system of ``folder`` (or of its nearest
    existing parent) allows; 255 where it does not say."""
    for f in (folder, *folder.parents):
        try:
            return int(os.pathconf(f, "PC_NAME_MAX"))
        except (OSError, ValueError):
            continue
    return 255


def name_too_long(path) -> str | None:
    """Why ``path`` cannot be written through :func:`atomic_target`, by the length of its
    names: a part longer than the file system allows, or a file name whose temporary
    (``.NAME.PID.XXXXXXXX.raytrace-tmp.SUFFIX``) would be; None where it can."""
    path = Path(path)
    longest = _name_max(path.parent if str(path.parent) else Path("."))
    for part in path.parts:
        if len(os.fsencode(part)) > longest:
            return (f"the name {part[:24]}... is {len(os.fsencode(part))} bytes long; this "
                    f"file system allows {longest}")  # fmt: skip
    prefix, suffix = _affixes(path)
    extra = len(prefix) + _RANDOM_CHARS + len(suffix) - len(path.name)
    n = len(os.fsencode(path.name))
    if n + extra > longest:
        return (f"the name is {n} bytes long, and the temporary it is written through adds "
                f"{extra}: at most {longest - extra} here")  # fmt: skip
    return None


def _has_cap_fowner() -> bool:
    """Whether this process may replace any user's file in a sticky folder (CAP_FOWNER in
    its effective capabilities, /proc/self/status)."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("CapEff:"):
                    return bool(int(line.split()[1], 16) & (1 << 3))
    except (OSError, ValueError):
        pass
    return os.geteuid() == 0


def not_replaceable(path) -> str | None:
    """Why an existing ``path`` cannot be replaced by a rename in its folder although the
    folder is writable: a sticky folder (``/tmp``, a shared one) where the file belongs to
    another user; None where it can be.  (A rename that fails there, the third of a
    render's outputs, would leave the first two replaced.)"""
    import stat

    path = Path(path)
    try:
        st, folder = path.lstat(), (path.parent if str(path.parent) else Path(".")).stat()
    except OSError:
        return None
    me = os.geteuid()
    if folder.st_mode & stat.S_ISVTX and me not in (st.st_uid, folder.st_uid):
        if not _has_cap_fowner():
            return "it belongs to another user, in a sticky folder: it cannot be replaced"
    return None


@contextlib.contextmanager
def atomic_target(path):
    """Context manager: yields a temporary path beside ``path`` to write; on success the
    temporary replaces ``path`` (unless an interrupt was recorded), on any exception it is
    removed.  Raises UserError (naming ``path``) for a missing folder or a failed write.
    Inside :func:`one_commit` the finished temporary is left to it to rename.  A symbolic
    link is followed: the file it names is replaced, and the link stays."""
    global _written
    path = Path(path)
    if path.is_symlink():  # write where the link points, as a shell's > does: the link
        # stays (sweep 17: it became a regular file, the file it named left as it was)
        path = Path(os.path.realpath(path))
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise UserError(f"{path}: folder {folder} does not exist")
    remove_stale(path)
    tmp = None
    try:
        with critical():  # the temporary exists only once it is ours to remove
            try:
                prefix, suffix = _affixes(path)
                fd, name = tempfile.mkstemp(prefix=prefix, suffix=suffix, dir=folder)
            except OSError as e:
                raise UserError(f"{path}: cannot write: {e.strerror}") from None
            tmp = Path(name)
            os.close(fd)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; outputs get the usual mode
        yield tmp
        check_interrupt()
        if _batch is not None:  # one_commit() renames it, with the others
            _batch.append((tmp, path))
            tmp = None
            return
        try:
            os.replace(tmp, path)
        except OSError as e:
            raise UserError(f"{path}: cannot write: {e.strerror}") from None
        _written += 1
    finally:
        if tmp is not None:
            with critical(), contextlib.suppress(OSError):
                tmp.unlink()


def json_text(obj, **kw) -> str:
    """``obj`` as strict JSON text (``json.dumps`` with ``kw``): every float that is not
    finite becomes null (``json.dumps`` writes ``Infinity`` and ``NaN``, which JSON
    parsers, ``jq`` and ``JSON.parse`` refuse), numpy numbers are plain numbers."""
    import json
    import math

    def plain(x):
        if isinstance(x, dict):
            return {k: plain(v) for k, v in x.items()}
        if isinstance(x, (list, tuple)):
            return [plain(v) for v in x]
        if hasattr(x, "item") and not isinstance(x, (str, bytes)):  # numpy scalars
            x = x.item()
        if isinstance(x, float) and not math.isfinite(x):
            return None
        return x

    return json.dumps(plain(obj), allow_nan=False, **kw)


def write_text(path, text: str) -> None:
    """Write UTF-8 text to ``path`` atomically."""
    with atomic_target(path) as tmp:
        try:
            tmp.write_text(text, encoding="utf-8")
        except OSError as e:
            raise UserError(f"{path}: cannot write: {e.strerror}") from None


def refuse_inputs(outputs, inputs, what: str = "the scene's input",
                  advice: str = "give the output another name") -> None:  # fmt: skip
    """UserError if one of ``outputs`` (as :func:`raytrace.cli.args.check_outputs` takes
    them: ``(option, path, suffixes)``, ``path`` None skipped) is one of the files a scene reads,
    ``inputs`` (:meth:`Scene.input_files`): writing it would destroy that input (a
    texture, a mesh) and change the scene itself.  ``advice`` ends the message (what the
    user can change: a command whose output names are made from a folder says so)."""
    real = {os.path.realpath(p): p for p in inputs}
    for option, path, _ in outputs:
        hit = real.get(os.path.realpath(path)) if path is not None else None
        if hit is not None:
            raise UserError(f"{option} {path}: the same file as {what} {hit}; {advice}")
