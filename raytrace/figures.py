"""matplotlib for the drawings (ray trees, curves): its pyplot without a display, and a
figure saved atomically as SVG or PNG by the file's suffix."""

from __future__ import annotations

from pathlib import Path


def pyplot():
    """``matplotlib.pyplot`` on the non-interactive Agg backend (no display needed)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def save(fig, path, dpi: int = 120) -> None:
    """Write ``fig`` to ``path`` (its suffix picks SVG or PNG), atomically."""
    from .files import atomic_target

    path = Path(path)
    with atomic_target(path) as tmp:
        fig.savefig(tmp, format=path.suffix.lstrip(".").lower(), bbox_inches="tight", dpi=dpi)
