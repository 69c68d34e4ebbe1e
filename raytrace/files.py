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
was busy and its ``KeyboardInterrupt`` was swallowed.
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
_critical = 0  # > 0 while a temporary is being created or removed (see critical())
_started = time.time()  # this process's start, for stale-temporary cleanup


def interrupt(signum: int) -> None:
    """Record an interrupt (first one wins); outputs are no longer committed."""
    global _interrupted
    if _interrupted is None:
        _interrupted = signum


def clear_interrupt() -> None:
    """Forget a recorded interrupt (the command line does this as it starts, so that one
    process can run several commands, as the tests do)."""
    global _interrupted
    _interrupted = None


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
    before = _started if before is None else before
    removed = []
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    for e in entries:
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
    return removed


@contextlib.contextmanager
def atomic_target(path):
    """Context manager: yields a temporary path beside ``path`` to write; on success the
    temporary replaces ``path`` (unless an interrupt was recorded), on any exception it is
    removed.  Raises UserError (naming ``path``) for a missing folder or a failed write."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise UserError(f"{path}: folder {folder} does not exist")
    remove_stale(path)
    tmp = None
    try:
        with critical():  # the temporary exists only once it is ours to remove
            try:
                fd, name = tempfile.mkstemp(
                    prefix=f".{path.name}.{os.getpid()}.",
                    suffix=TMP_MARKER + path.suffix,
                    dir=folder,
                )
            except OSError as e:
                raise UserError(f"{path}: cannot write: {e.strerror}") from None
            tmp = Path(name)
            os.close(fd)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; outputs get the usual mode
        yield tmp
        check_interrupt()
        try:
            os.replace(tmp, path)
        except OSError as e:
            raise UserError(f"{path}: cannot write: {e.strerror}") from None
    finally:
        if tmp is not None:
            with critical(), contextlib.suppress(OSError):
                tmp.unlink()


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
