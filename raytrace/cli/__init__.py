"""Command line: ``raytrace render | profile | reference | compare | report | convert |
export | explain``.

One module per command (:mod:`.render`, :mod:`.profile`, :mod:`.validate` for reference,
compare and report, :mod:`.convert`), each with ``add_parser(subparsers)`` registering its
options and a ``run(args) -> int``; one set of argument checks (:mod:`.args`).  User mistakes (a
malformed scene, a missing file, a bad option) print one line and exit with status 2,
never a traceback.  The CLI only parses arguments and calls the library; it never touches
a kernel.
"""

from __future__ import annotations

import argparse
import os
import re
import signal
import sys
import threading
from typing import NoReturn

from .. import __version__, files
from ..errors import UserError, one_line
from . import progress


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2, as for scene errors
        self.exit(2, f"{self.prog}: {message}\n")

    def parse_known_args(self, args=None, namespace=None):
        # argparse takes "--frames -1:2" for an option without its value; glued to the
        # flag, the value reaches parse_frames, whose message says what is expected.  So
        # it takes "--exposure -1e3" (a negative number in exponent form, which its own
        # test for negative numbers misses): glued to its option as well
        args = list(sys.argv[1:] if args is None else args)
        out, i = [], 0
        while i < len(args):
            nxt = args[i + 1] if i + 1 < len(args) else None
            if nxt is not None and (
                (args[i] == "--frames" and _DASHED_FRAMES(nxt))
                or (args[i].startswith("--") and "=" not in args[i] and _NEGATIVE_EXP(nxt))
            ):
                out.append(f"{args[i]}={nxt}")
                i += 2
            else:
                out.append(args[i])
                i += 1
        return super().parse_known_args(out, namespace)


_DASHED_FRAMES = re.compile(r"-[\d\s:]*").fullmatch
_NEGATIVE_EXP = re.compile(r"-(\d+\.?\d*|\.\d+)[eE][-+]?\d+").fullmatch


def build_parser() -> argparse.ArgumentParser:
    """The ``raytrace`` argument parser with every command registered."""
    from . import convert, explain, profile, render, validate
    from . import export as export_cmd

    p = _Parser(
        prog="raytrace",
        description="A validated Whitted ray tracer (numba + Embree, checked against Mitsuba 3).",
    )
    p.add_argument("--version", action="version", version=f"raytrace {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    render.add_parser(sub)
    profile.add_parser(sub)
    validate.add_parsers(sub)
    convert.add_parser(sub)
    export_cmd.add_parser(sub)
    explain.add_parser(sub)
    return p


_finished = False  # the command is over: signals from now on only let the process exit


def _importing(frame) -> bool:
    """Whether the interrupted code is inside an import (Python's import machinery is on
    the stack): raising there can leave a C extension half initialised (seen: OpenImageIO's
    bindings aborting the process), so the interrupt is deferred to the next check."""
    while frame is not None:
        if frame.f_code.co_filename.startswith("<frozen importlib"):
            return True
        frame = frame.f_back
    return False


def _on_signal(signum, frame):
    """SIGINT / SIGTERM: record the interrupt (so no output is committed after it) and,
    the first time, unwind by KeyboardInterrupt, so temporaries are removed on the way out
    -- except inside an import or a critical section of :mod:`raytrace.files`, where the
    interrupt is deferred to the next ``files.check_interrupt`` (after the imports, between
    row chunks, before an output is committed).  Once the command has finished, a late
    signal changes nothing (the outputs are complete)."""
    if _finished:
        return
    first = files.interrupted() is None
    files.interrupt(signum)
    if first and not files.in_critical() and not _importing(frame):
        raise KeyboardInterrupt


def _unraisable(unraisable) -> None:
    """Our KeyboardInterrupt raised where Python can only print it (a ctypes callback of
    numba's compiler, a finaliser) is already recorded: say nothing there; the command
    stops at its next check (between row chunks, or before an output is committed)."""
    if isinstance(unraisable.exc_value, KeyboardInterrupt) and files.interrupted() is not None:
        return
    sys.__unraisablehook__(unraisable)


def _install_signal_handlers() -> dict:
    """Install :func:`_on_signal` for SIGINT and SIGTERM (main thread only), and
    :func:`_unraisable`; returns the previous handlers."""
    sys.unraisablehook = _unraisable
    previous = {}
    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGINT, signal.SIGTERM):
            previous[sig] = signal.signal(sig, _on_signal)
    return previous


def _interrupted_exit(program: bool) -> int:
    """Say so in one line; as the program, exit at once (an interrupt may have stopped a
    native library half way, whose teardown at interpreter exit could then crash)."""
    progress.fresh_line()
    signum = files.interrupted() or signal.SIGINT
    name = signal.Signals(signum).name
    n = files.outputs_written()
    done = (f"the {n} output files written before it are whole, and nothing after" if n > 1
            else "the output file written before it is whole, and nothing after" if n
            else "no output")  # fmt: skip
    print(f"raytrace: interrupted ({name}); {done} was replaced", file=sys.stderr)
    if program:
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(128 + signum)
    return 128 + signum


def _finish_program(status: int) -> NoReturn:
    """As the program, with the command over and its outputs complete (every file closed,
    late signals ignored): flush stdout and stderr and leave at once, skipping the
    interpreter's teardown, which after a numba kernel has run takes 0.25 - 0.35 s of a
    warm ``raytrace render`` (docs/benchmarks.md, Start-up)."""
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # a closed pipe or stream: nothing more to say
            pass
    os._exit(status)


#: numba's threading layers (``NUMBA_THREADING_LAYER``: its names and its kinds)
_LAYERS = ("default", "safe", "forksafe", "threadsafe", "tbb", "omp", "workqueue")


def _check_environment() -> None:
    """UserError for an environment variable that would make numba's import or its first
    parallel kernel raise (a traceback, sweeps 13 and 17): ``NUMBA_NUM_THREADS`` must be a
    whole number >= 1, ``NUMBA_THREADING_LAYER`` one of numba's layers (tbb installed)."""
    layer = os.environ.get("NUMBA_THREADING_LAYER")
    if layer is not None and layer.strip().lower() not in _LAYERS:
        raise UserError(
            f"NUMBA_THREADING_LAYER={layer!r}: expected one of {', '.join(_LAYERS)} (numba's "
            "threading layers), or leave it unset"
        )
    if layer is not None and layer.strip().lower() == "tbb":
        import importlib.util

        if importlib.util.find_spec("tbb") is None:
            raise UserError("NUMBA_THREADING_LAYER='tbb': Intel TBB is not installed (pip "
                            "install tbb), or leave it unset")  # fmt: skip
    v = os.environ.get("NUMBA_NUM_THREADS")
    if v is not None and not (re.fullmatch(r"[0-9]{1,6}", v.strip()) and 1 <= int(v) <= 4096):
        raise UserError(
            f"NUMBA_NUM_THREADS={v!r}: expected a whole number from 1 to 4096 (the threads "
            "numba may use), or leave it unset (one per core)"
        )


def _check_utf8(argv) -> None:
    """UserError for an argument that is not UTF-8 text (a file name of other bytes, which
    Python hands on as surrogates): OpenImageIO, the EXR header and the JSON outputs take
    text, and such names ended renders in tracebacks after the work (sweep 17)."""
    for a in argv:
        try:
            str(a).encode("utf-8")
        except UnicodeEncodeError:
            shown = str(a).encode("utf-8", "surrogateescape").decode("utf-8", "replace")
            raise UserError(
                f"argument {shown!r}: not valid UTF-8; raytrace reads and writes file names "
                "as UTF-8 text (rename the file)"
            ) from None


def _check_empty(argv) -> None:
    """UserError for an option given an empty value (``-o ''``, ``--json=``): render and
    report took it as no option and wrote to their defaults (sweep 17); no option of
    raytrace takes an empty value."""
    argv = [str(a) for a in argv]
    for k, a in enumerate(argv):
        opt = argv[k - 1] if a == "" and k and argv[k - 1].startswith("-") else None
        if a.startswith("--") and a.endswith("=") and len(a) > 3:
            opt = a[:-1]
        if opt is not None and not _NEGATIVE_EXP(opt) and opt != "--":
            raise UserError(f"{opt}: an empty value; give a file name or leave the option out")


def main(argv=None) -> int:
    """Run the command line; returns the exit status (0 ok, 1 a failed check, 2 a user
    error, 130 / 143 interrupted by SIGINT / SIGTERM).

    The signal handlers are installed before the heavy imports (numpy, numba, Embree), so
    an interrupt at any moment ends in one line; an output is either the old file or a
    complete new one (see :mod:`raytrace.files`).  Called with ``argv`` (in-process, as the
    tests do) the previous handlers are restored on return; as the program (``argv`` None)
    they stay, so a signal during interpreter shutdown cannot print a traceback, and a
    command that returns a status exits at once (:func:`_finish_program`)."""
    status = _main(argv)
    if argv is None:
        _finish_program(status)
    return status


def _main(argv) -> int:
    global _finished
    _finished = False
    files.clear_interrupt()
    previous = _install_signal_handlers()
    try:
        _check_environment()
        _check_utf8(sys.argv[1:] if argv is None else argv)
        _check_empty(sys.argv[1:] if argv is None else argv)
        parser = build_parser()
        args = parser.parse_args(argv)
        files.check_interrupt()
        status = int(args.func(args) or 0)
        files.check_interrupt()
        return status
    except UserError as e:
        if files.interrupted() is not None:
            return _interrupted_exit(argv is None)
        progress.fresh_line()
        # one line whatever the message holds (a path with a newline, a garbage file's bytes)
        print(one_line(str(e), 4000), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return _interrupted_exit(argv is None)
    except MemoryError as e:
        # past the checks made before allocating (film.check_memory): one line, no traceback
        progress.fresh_line()
        why = one_line(str(e), 300) or "an allocation failed"
        print(f"raytrace: out of memory ({why}); render a smaller image (--width/--height)",
              file=sys.stderr)  # fmt: skip
        return 2
    except OSError as e:
        if files.interrupted() is not None:
            return _interrupted_exit(argv is None)
        if e.filename is None or isinstance(e, (BrokenPipeError, ConnectionError)):
            raise
        # a path the file system refuses (too long a name, no permission, no space) where
        # no check of ours caught it first: the path and the system's reason, one line
        progress.fresh_line()
        print(f"{one_line(str(e.filename), 160)}: {one_line(e.strerror or str(e), 200)}",
              file=sys.stderr)  # fmt: skip
        return 2
    except BaseException:
        # a library that turned our KeyboardInterrupt into its own error (an extension
        # module interrupted while importing raises ImportError, for one)
        if files.interrupted() is not None:
            return _interrupted_exit(argv is None)
        raise
    finally:
        if argv is None:
            # The program is ending with its outputs complete: ignore late signals (for every
            # thread; interpreter shutdown would put back the default action, which kills).
            _finished = True
            if threading.current_thread() is threading.main_thread():
                for sig in (signal.SIGINT, signal.SIGTERM):
                    signal.signal(sig, signal.SIG_IGN)
        else:
            for sig, handler in previous.items():
                signal.signal(sig, handler)
