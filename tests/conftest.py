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


def scaled_scene(s: float, width: int = 48, height: int = 32, spp: int = 1,
                 max_depth: int = 3) -> dict:  # fmt: skip
    """A scene dict of a mirror-like sphere on a box, 8.75 units across at ``s`` = 1, every
    length times ``s`` and the point light's intensity times s^2: the same image at every
    scale (the ray offsets' scale tests of tests/test_render.py and test_reference.py)."""
    m = {"diffuse": [0.6, 0.5, 0.4], "specular": 0.3, "shininess": 20, "mirror": 0.3}
    return {
        "render": {"width": width, "height": height, "spp": spp, "max_depth": max_depth},
        "camera": {"position": [0, 0.5 * s, 5 * s], "look_at": [0, 0, 0], "fov": 40},
        "materials": {"m": m},
        "lights": [{"type": "point", "position": [2 * s, 3 * s, 4 * s], "intensity": 9 * s * s}],
        "objects": [
            {"type": "sphere", "center": [0, 0, 0], "radius": s, "material": "m"},
            {"type": "box", "material": "m",
             "transform": [{"scale": [3 * s, 0.1 * s, 3 * s]}, {"translate": [0, -1.05 * s, 0]}]},
        ],
    }  # fmt: skip
