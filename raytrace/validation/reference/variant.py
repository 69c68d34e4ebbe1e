"""Choosing the Mitsuba 3 variant that renders references on this machine.

``llvm_ad_rgb`` is fast but needs a working shared libLLVM: with the system's LLVM 14/15
the first render *aborts the process* (docs/platform-notes.md), which Python cannot catch.  So the
variant is probed in a child process, with ``DRJIT_LIBLLVM_PATH`` pointing at the
library we intend to use, and the answer is cached for the life of this process.
``scalar_rgb`` always works and is the fallback.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from ...errors import UserError

VARIANTS = ("auto", "scalar_rgb", "llvm_ad_rgb")
DEFAULT_LIBLLVM = "/usr/lib/x86_64-linux-gnu/libLLVM-19.so"

_PROBE = r"""
import mitsuba as mi
mi.set_variant("llvm_ad_rgb")
scene = mi.load_dict({"type": "scene", "integrator": {"type": "direct"},
    "s": {"type": "sphere"}, "e": {"type": "point", "position": [0, 0, 4]},
    "sensor": {"type": "perspective", "to_world": mi.ScalarTransform4f().look_at(
        origin=[0, 0, 5], target=[0, 0, 0], up=[0, 1, 0]),
        "film": {"type": "hdrfilm", "width": 8, "height": 8}}})
img = mi.render(scene, spp=2)
import drjit as dr
import numpy as np
print("OK", float(np.asarray(img).mean()))
"""

_cache: dict[str, bool] = {}


def libllvm_path() -> str | None:
    """The libLLVM we would hand to Dr.Jit: ``DRJIT_LIBLLVM_PATH`` if set, else LLVM 19."""
    p = os.environ.get("DRJIT_LIBLLVM_PATH")
    if p:
        return p if Path(p).is_file() else None
    return DEFAULT_LIBLLVM if Path(DEFAULT_LIBLLVM).is_file() else None


def llvm_env() -> dict:
    """Environment for a process that renders with llvm_ad_rgb."""
    env = dict(os.environ)
    lib = libllvm_path()
    if lib:
        env["DRJIT_LIBLLVM_PATH"] = lib
    return env


def probe_llvm(timeout: float = 120.0) -> bool:
    """True when a tiny llvm_ad_rgb render succeeds in a child process (cached)."""
    lib = libllvm_path()
    if lib is None:
        return False
    if lib in _cache:
        return _cache[lib]
    try:
        r = subprocess.run(
            [sys.executable, "-c", _PROBE],
            env=llvm_env(),
            capture_output=True,
            text=True,
            timeout=timeout,
        )
        ok = r.returncode == 0 and "OK" in r.stdout
    except (subprocess.TimeoutExpired, OSError):
        ok = False
    _cache[lib] = ok
    return ok


def choose_variant(requested: str = "auto") -> str:
    """The Mitsuba variant to render with: ``requested`` if explicit, else the fastest
    that works here (``llvm_ad_rgb`` when a working libLLVM is found, else ``scalar_rgb``).

    Choosing ``llvm_ad_rgb`` also sets ``DRJIT_LIBLLVM_PATH`` in this process, so it must
    be called before Mitsuba is first imported with that variant.
    """
    if requested not in VARIANTS:
        raise UserError(f"--variant: expected one of {', '.join(VARIANTS)}, got {requested!r}")
    if requested == "scalar_rgb":
        return requested
    if requested == "llvm_ad_rgb":
        if not probe_llvm():
            raise UserError(
                "variant llvm_ad_rgb does not work on this machine (no working libLLVM: "
                "install libllvm19 or set DRJIT_LIBLLVM_PATH); use --variant scalar_rgb"
            )
    elif not probe_llvm():
        return "scalar_rgb"
    lib = libllvm_path()
    if lib and "mitsuba" not in sys.modules:
        os.environ["DRJIT_LIBLLVM_PATH"] = lib
    return "llvm_ad_rgb"
