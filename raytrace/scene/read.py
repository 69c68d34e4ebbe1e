"""Reading any scene file: TOML (:mod:`.load`) or NFF (:mod:`.nff`), by extension."""

from __future__ import annotations

from pathlib import Path

from .load import load_toml
from .model import Scene
from .nff import load_nff

#: Scene file extensions and what reads them.
SCENE_SUFFIXES = (".toml", ".nff")


def load_scene(path, *, twosided_patches: bool = False) -> Scene:
    """Read and validate a scene file: NFF when its name ends in ``.nff`` (``twosided_patches``
    makes its polygonal patches two-sided, as the SPD protocol asks of the teapot), TOML
    otherwise.  Raises :class:`raytrace.errors.SceneError` on any mistake."""
    path = Path(path)
    if path.suffix.lower() == ".nff":
        return load_nff(path, twosided_patches=twosided_patches)
    return load_toml(path)
