"""User-facing errors and warnings.  The CLI prints an error as one line and exits with
status 2; a warning is one line on stderr (:func:`warn`)."""

from __future__ import annotations

import sys

#: Longest message part (key path, message) a SceneError carries; longer text is cut.
MAX_TEXT = 1000


def one_line(text: str, limit: int = MAX_TEXT) -> str:
    """``text`` with control and other unprintable characters escaped (so a message stays
    one line) and cut to ``limit`` characters."""
    text = str(text)
    if not text.isprintable():
        text = "".join(
            c if c.isprintable() else c.encode("unicode_escape").decode("ascii") for c in text
        )
    return text if len(text) <= limit else text[: limit - 3] + "..."


def warn(file, where, message: str) -> None:
    """A scene warning, one line on stderr: ``FILE: line N: warning: MESSAGE`` (``where``
    an int: a line number; a string: a key path; None: the file alone)."""
    at = f"line {where}: " if isinstance(where, int) else (f"{where}: " if where else "")
    print(one_line(f"{file}: {at}warning: {message}"), file=sys.stderr)


class UserError(Exception):
    """A mistake in the user's input (scene file, command line, files on disk).

    ``str(err)`` is the complete one-line message shown to the user.
    """


class SceneError(UserError):
    """A malformed scene: names the file, the key path and what was expected.

    >>> str(SceneError("scenes/x.toml", "objects[2].material", 'unknown material "glas"'))
    'scenes/x.toml: objects[2].material: unknown material "glas"'
    """

    def __init__(self, file: str, key: str, message: str):
        self.file, self.key, self.message = str(file), key, message
        where = f"{self.file}: {key}: " if key else f"{self.file}: "
        super().__init__(where + message)
