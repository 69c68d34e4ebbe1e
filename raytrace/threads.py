"""Compiled work on worker threads while the calling thread waits, so that it stays
interruptible.

Python runs a signal handler (Ctrl-C's KeyboardInterrupt, the CLI's SIGTERM handler) in
the main thread, between bytecodes: a numba function running in the main thread keeps it
from running until the function returns, which for a render of a never-ending ray tree,
or the painter's depth sort of a million triangles, is minutes or never.  The work runs
on threads started here (numba functions compiled ``nogil=True`` release the GIL), and
this thread only waits, in short timed waits that let the handler run.  On an interrupt
the work is told to stop (``halt[0] = 1``, which the kernels check between packets or
steps) and the interrupt is raised once every thread has ended, never while one still
uses the arrays it was given.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Sequence

import numpy as np


def run_threads(jobs: Sequence[Callable[[threading.Event], None]], halt: np.ndarray | None = None,
                poll: Callable[[], None] | None = None) -> None:  # fmt: skip
    """Run each of ``jobs`` on a thread of its own while this thread waits; each job is
    called with a ``stop`` event, set when another job failed or this thread was
    interrupted (a job that loops over chunks checks it between them).

    ``halt`` ((1,) int64, handed by the caller to its compiled functions) is set to 1 on
    an interrupt.  ``poll()``, if given, is called in this thread about every 50 ms while
    it waits (progress).  An error in any job, or an interrupt here, is raised here once
    every started thread has ended; a second interrupt while they stop is swallowed (the
    first is raised)."""
    stop = threading.Event()
    errors: list[BaseException] = []
    # Each thread's end, as an event of its own: Thread.join() interrupted by a
    # KeyboardInterrupt marks a thread that is still running as stopped (Python 3.11's
    # _wait_for_tstate_lock releases the lock the running thread holds, bpo-45274), and
    # a later join() returns at once while the kernel runs on over freed arrays.
    ended = [threading.Event() for _ in jobs]

    def run(k, job):
        try:
            job(stop)
        except BaseException as e:  # raised in the calling thread below
            errors.append(e)
            stop.set()
        finally:
            ended[k].set()

    threads = [threading.Thread(target=run, args=(k, job), daemon=True)
               for k, job in enumerate(jobs)]  # fmt: skip

    def wait_all(polling: bool) -> None:
        for k, th in enumerate(threads):
            while th.ident is not None and not ended[k].wait(0.05):
                if polling and poll is not None:
                    poll()

    try:
        for th in threads:
            th.start()
        wait_all(True)
    except BaseException:
        # an interrupt (or an error here): the work stops at its next check; wait for
        # every started thread before the arrays it uses can go, whatever comes meanwhile
        stop.set()
        if halt is not None:
            halt[0] = 1
        while True:
            try:
                wait_all(False)
                break
            except BaseException:  # a second interrupt while they stop: the first is raised
                continue
        raise
    if errors:
        raise errors[0]
