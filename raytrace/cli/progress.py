"""Progress bars on stderr (tqdm), and the fresh line every message after one starts on."""

from __future__ import annotations

import sys

_shown = False  # a bar has been drawn on stderr in this process


def bar(total: int, unit: str, desc: str, quiet: bool, initial: int = 0, leave: bool = False):
    """A tqdm bar on stderr, or None when ``quiet``."""
    global _shown
    if quiet:
        return None
    from tqdm import tqdm

    _shown = True
    return tqdm(
        total=total,
        initial=initial,
        unit=unit,
        desc=desc,
        file=sys.stderr,
        leave=leave,
        dynamic_ncols=True,
        mininterval=0.25,
    )


def fresh_line() -> None:
    """End the line a bar may have left on stderr, so that a message starts a line of its
    own (on a terminal: clear the bar's line; in a log: a line break)."""
    global _shown
    if _shown:
        sys.stderr.write("\r\033[K" if sys.stderr.isatty() else "\n")
        sys.stderr.flush()
        _shown = False
