"""User-facing errors.  The CLI prints these as one line and exits with status 2."""

from __future__ import annotations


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
