"""Command line: ``raytrace render | profile | reference | compare | report``.

One module per command (:mod:`.render`, :mod:`.profile`, :mod:`.validate` for reference,
compare and report), each with ``add_parser(subparsers)`` registering its options and a
``run(args) -> int``; one set of argument checks (:mod:`.args`).  User mistakes (a
malformed scene, a missing file, a bad option) print one line and exit with status 2,
never a traceback.  The CLI only parses arguments and calls the library; it never touches
a kernel.
"""

from __future__ import annotations

import argparse
import sys

from .. import __version__
from ..errors import UserError


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2, as for scene errors
        self.exit(2, f"{self.prog}: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    """The ``raytrace`` argument parser with every command registered."""
    from . import profile, render, validate

    p = _Parser(
        prog="raytrace",
        description="A validated Whitted ray tracer (numba + Embree, checked against Mitsuba 3).",
    )
    p.add_argument("--version", action="version", version=f"raytrace {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    render.add_parser(sub)
    profile.add_parser(sub)
    validate.add_parsers(sub)
    return p


def main(argv=None) -> int:
    """Run the command line; returns the exit status (0 ok, 1 a failed check, 2 a user
    error, 130 interrupted)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except UserError as e:
        print(str(e), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("raytrace: interrupted (no partial output was written)", file=sys.stderr)
        return 130
