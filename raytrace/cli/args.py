"""One set of command-line checks, shared by every command.

Number checks are argparse ``type`` functions that raise ``argparse.ArgumentTypeError``,
which argparse reports as one line (``raytrace render: error: argument --spp: ...``) with
exit status 2, like every other user error.  (A ``UserError`` raised inside a type
function would escape argparse as a traceback.)

Output paths are checked together, before anything is rendered, by
:func:`check_outputs`: a known suffix, an existing writable folder (or one that may be
created), not an existing directory, and no two outputs resolving to the same file
(through symlinks too).
"""

from __future__ import annotations

import argparse
import contextlib
import math
import os
import tempfile
from pathlib import Path

from .. import files
from ..errors import UserError
from ..files import refuse_inputs  # noqa: F401 (the commands' home for it)
from ..scene.settings import LIMITS


def integer(name: str, lo: int = 1, hi: int | None = None):
    """An argparse type: an integer in [lo, hi]."""

    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
        if v < lo or (hi is not None and v > hi):
            span = f"in [{lo}, {hi}]" if hi is not None else f">= {lo}"
            raise argparse.ArgumentTypeError(f"expected an integer {span}, got {v}")
        return v

    parse.__name__ = name  # argparse names the type in its messages
    return parse


def setting(key: str):
    """An argparse type for a ``[render]`` override (width, height, spp, max_depth),
    bounded exactly as the scene file bounds it (:data:`raytrace.scene.settings.LIMITS`)."""
    lo, hi = LIMITS[key]
    return integer(key, lo, hi)


def number(name: str, lo: float | None = None, hi: float | None = None):
    """An argparse type: a finite float in [lo, hi] (NaN and infinities refused)."""

    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
        if not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
        if (lo is not None and v < lo) or (hi is not None and v > hi):
            raise argparse.ArgumentTypeError(f"expected a number in [{lo}, {hi}], got {v:g}")
        return v

    parse.__name__ = name
    return parse


def adaptive(text: str):
    """An argparse type for ``--adaptive``: ``THRESHOLD[,MAX_LEVEL]`` (contrast in [0, 1],
    level in [0, config.ADAPTIVE_MAX_LEVEL]; the level defaults to the scene format's) or
    ``off``.  Returns an :class:`raytrace.scene.model.Adaptive` or False."""
    from .. import config
    from ..scene.model import Adaptive

    if text.strip().lower() == "off":
        return False
    parts = text.split(",")
    if len(parts) > 2:
        raise argparse.ArgumentTypeError(f"expected THRESHOLD[,MAX_LEVEL] or off, got {text!r}")
    threshold = number("threshold", 0.0, 1.0)(parts[0])
    level = Adaptive().max_level
    if len(parts) == 2:
        level = integer("max_level", 0, config.ADAPTIVE_MAX_LEVEL)(parts[1])
    return Adaptive(threshold=threshold, max_level=level)


adaptive.__name__ = "adaptive"


def add_adaptive(p) -> None:
    """``--adaptive T[,L]|off``, for the commands that render (render, profile)."""
    p.add_argument(
        "--adaptive",
        type=adaptive,
        metavar="T[,L]|off",
        help="Whitted's adaptive anti-aliasing instead of --spp: rays through pixel corners, "
        "a square split in four while its corners differ by more than T (radiance clamped to "
        "[0, 1]), at most L times (default 3); off: the scene's spp samples",
    )


def check_sampling(spp, adaptive_opt, scene=None) -> None:
    """``--spp`` is refused, not ignored, where adaptive sampling would choose the rays:
    with ``--adaptive T`` (``adaptive_opt`` an Adaptive), or on a ``scene`` that samples
    adaptively unless ``--adaptive off`` (False) says to use its spp."""
    if spp is None:
        return
    if adaptive_opt:
        raise UserError(f"--spp {spp}: not with --adaptive (adaptive sampling chooses its own "
                        "rays); leave one out")  # fmt: skip
    if adaptive_opt is None and scene is not None and scene.render.adaptive is not None:
        raise UserError(f"--spp {spp}: {scene.path} samples adaptively ([render] adaptive); "
                        f"add --adaptive off for {spp} stratified samples per pixel")  # fmt: skip


#: Image suffixes every command accepts for images it writes.
IMAGE_SUFFIXES = (".exr", ".png")


def check_outputs(
    outputs, create_folders: bool = False, references: str = "refuse", write: bool = True
) -> list[Path]:
    """Check output paths before any work is done; raise :class:`UserError` (one line,
    naming the option and the path) on the first problem.

    outputs : iterable of ``(option, path, suffixes)``; ``path`` None is skipped and
    ``suffixes`` None accepts any suffix.  create_folders : create a missing folder
    (``--frames`` sequences) instead of refusing it.  references : an output that is a
    file of an existing Mitsuba reference (its EXR, variance or sidecar:
    :func:`raytrace.validation.reference.reference_of`) is refused ("refuse"), refused
    with a hint that ``--force`` replaces it ("--force"), or allowed ("ok": the
    commands that write references).  write : False for outputs that this run keeps
    as they are (current references): their names are checked, not their folders'
    writability.  Returns the resolved paths.
    """
    outputs = [(o, Path(p), s) for o, p, s in outputs if p is not None]
    # what needs no folder first: a refused run creates none (two frames of one name did)
    refuse_long_names(outputs)
    refuse_same_files(outputs)
    resolved = []
    probed: set[Path] = set()
    for option, p, suffixes in outputs:
        if p.is_dir():
            raise UserError(f"{option} {p}: is a directory, expected a file name")
        if suffixes is not None and p.suffix.lower() not in suffixes:
            raise UserError(f"{option} {p}: expected a {' or '.join(suffixes)} file name")
        folder = p.parent
        if folder.exists() and not folder.is_dir():
            raise UserError(f"{option} {p}: {folder} is not a folder")
        if not write:
            resolved.append(Path(os.path.realpath(p)))
            continue
        if not folder.exists():
            if not create_folders:
                raise UserError(f"{option} {p}: folder {folder} does not exist")
            try:
                folder.mkdir(parents=True, exist_ok=True)
            except OSError as e:
                raise UserError(
                    f"{option} {p}: cannot create folder {folder}: {e.strerror}"
                ) from None
        if not os.access(folder, os.W_OK | os.X_OK):
            raise UserError(f"{option} {p}: folder {folder} is not writable")
        if folder not in probed:
            _probe(option, p, folder)
            probed.add(folder)
        why = files.not_replaceable(p)
        if why is not None:
            raise UserError(f"{option} {p}: {why}")
        if references != "ok" and p.exists():
            from ..validation.reference import reference_of

            ref = reference_of(p)
            if ref is not None:
                how = ("rerun with --force to replace it" if references == "--force"
                       else "give the output another name")  # fmt: skip
                what = (
                    "is the Mitsuba reference"
                    if ref == p
                    else f"is a file of the Mitsuba reference {ref}"
                )
                raise UserError(f"{option} {p}: {what} (raytrace reference writes it); {how}")
        resolved.append(Path(os.path.realpath(p)))
    return resolved


def _probe(option: str, p: Path, folder: Path) -> None:
    """UserError where a file cannot be made in ``folder`` although its permissions
    allow it (/proc, a read-only mount): a temporary is made and removed, so that a
    render does not run, replace its first outputs and then fail on a later one."""
    try:
        fd, name = tempfile.mkstemp(prefix=".raytrace-probe.", dir=folder)
    except OSError as e:
        raise UserError(f"{option} {p}: cannot write in folder {folder}: {e.strerror}") from None
    os.close(fd)
    with contextlib.suppress(OSError):
        os.unlink(name)


def _unseen(seen: dict, option: str, p: Path) -> Path:
    """``p`` resolved, noted in ``seen`` (realpath -> "option path"); UserError when an
    earlier output resolved to the same file."""
    real = os.path.realpath(p)
    if real in seen:
        raise UserError(
            f"{option} {p}: the same file as {seen[real]}; give each output its own name"
        )
    seen[real] = f"{option} {p}"
    return Path(real)


def refuse_long_names(outputs) -> None:
    """UserError for the first of ``outputs`` (as :func:`check_outputs` takes them) whose
    name, or its temporary's, is too long for the file system
    (:func:`raytrace.files.name_too_long`)."""
    for option, path, _ in outputs:
        why = None if path is None else files.name_too_long(path)
        if why is not None:
            raise UserError(f"{option} {path}: {why}")


def refuse_same_files(outputs) -> None:
    """UserError when two of ``outputs`` (as :func:`check_outputs` takes them) resolve to
    one file (the outputs' folders need not exist yet)."""
    seen: dict[str, str] = {}
    for option, path, _ in outputs:
        if path is not None:
            _unseen(seen, option, Path(path))


def add_cluster_options(p, what: str) -> None:
    """``--workers`` / ``--scheduler`` and their companions, for a command that can spread
    ``what`` over a Dask cluster (:mod:`raytrace.distributed`)."""
    g = p.add_argument_group("on a Dask cluster (optional extra: pip install -e '.[distributed]')")
    g.add_argument(
        "--workers",
        type=integer("workers", 1, 4096),
        metavar="N",
        help=f"spread {what} over a local Dask cluster of N worker processes",
    )
    g.add_argument(
        "--scheduler",
        metavar="ADDR",
        help=f"spread {what} over the running Dask cluster whose scheduler is ADDR "
        "(tcp://host:8786)",
    )
    g.add_argument(
        "--threads-per-worker",
        type=integer("threads-per-worker", 1, 1024),
        default=None,
        metavar="T",
        help="threads of each local worker, and kernel threads per task (default 1)",
    )
    g.add_argument(
        "--shared-storage",
        action="store_true",
        help="the workers read the scene's mesh files at this machine's paths (a shared "
        "file system) instead of receiving their bytes",
    )


def cluster(args) -> bool:
    """Whether the command line asks for a cluster (refusing both ways at once)."""
    if args.workers is not None and args.scheduler is not None:
        raise UserError("--workers and --scheduler: give one (a local cluster, or a running one)")
    on = args.workers is not None or args.scheduler is not None
    for opt, given in (("shared-storage", args.shared_storage),
                       ("threads-per-worker", args.threads_per_worker is not None)):  # fmt: skip
        if given and not on:
            raise UserError(f"--{opt}: only with --workers N or --scheduler ADDR")
    return on


def threads_per_worker(args) -> int:
    """``--threads-per-worker`` (default 1)."""
    return args.threads_per_worker or 1
