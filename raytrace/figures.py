"""matplotlib for the drawings (ray trees, curves): its pyplot without a display, and a
figure saved atomically as SVG or PNG by the file's suffix."""

from __future__ import annotations

import os
from pathlib import Path


def pyplot():
    """``matplotlib.pyplot`` on the non-interactive Agg backend (no display needed)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def save(fig, path, dpi: int = 120) -> None:
    """Write ``fig`` to ``path`` (its suffix picks SVG or PNG), atomically."""
    from .errors import UserError
    from .files import atomic_target

    path = Path(path)
    with atomic_target(path) as tmp:
        try:
            fig.savefig(tmp, format=path.suffix.lstrip(".").lower(), bbox_inches="tight",
                        dpi=dpi)  # fmt: skip
            with open(tmp, "rb") as fh:  # (a write that fails late, sweep 17)
                os.fsync(fh.fileno())
        except OSError as e:  # a full disk (sweep 17: a traceback from PIL)
            raise UserError(f"{path}: cannot write: {e.strerror or e}") from None
