"""Shared helpers for the test suite."""

from __future__ import annotations

import os
import textwrap
from pathlib import Path

import pytest
from hypothesis import settings

# CI runs the property tests on a fixed sequence of examples, so that a green or red run
# can be reproduced; local runs keep exploring new random examples (and remember
# failures in .hypothesis/).
settings.register_profile("ci", derandomize=True, deadline=None, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "scenes"


@pytest.fixture
def write_scene(tmp_path):
    """Write a TOML scene (dedented text) into tmp_path and return its path."""

    def _write(text: str, name: str = "scene.toml") -> Path:
        p = tmp_path / name
        p.write_text(textwrap.dedent(text))
        return p

    return _write


def write_raw_exr(path, pixels, names) -> None:
    """Write (H, W, C) float32 ``pixels`` through OpenImageIO itself, bypassing our writer's
    NaN and Inf filter (to test what readers do with such files)."""
    import OpenImageIO as oiio

    spec = oiio.ImageSpec(pixels.shape[1], pixels.shape[0], pixels.shape[2], oiio.FLOAT)
    spec.channelnames = tuple(names)
    out = oiio.ImageOutput.create(str(path))
    out.open(str(path), spec)
    out.write_image(pixels)
    out.close()
