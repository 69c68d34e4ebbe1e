"""Screenshots of the validation report page for the docs: ``docs/report-*.png``.

    .venv/bin/python docs/make_screenshots.py [--out docs]

Writes a report of scenes/whitted.toml and of a deliberately wrong render of it (the
point light moved by 5 %, against whitted's reference: the negative control) into a
temporary folder, opens it from file:// in headless Chromium (the system's: Debian
``apt-get install chromium``, or ``RAYTRACE_CHROMIUM``) through Playwright, works the
viewer as a person would and saves three screenshots, reduced to 256-colour palettes
(Pillow) so that they stay small in the repository:

* ``report-overview.png``: the summary, the sortable table and whitted's viewer;
* ``report-control.png``: the negative control's HDR-FLIP map with its colour bar and the
  readout of a hovered pixel;
* ``report-side.png``: whitted side by side, zoomed in (nearest-neighbour pixels), with
  the convergence plot.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def chromium() -> str:
    for c in (
        os.environ.get("RAYTRACE_CHROMIUM"),
        shutil.which("chromium"),
        shutil.which("chromium-browser"),
        shutil.which("google-chrome"),
    ):
        if c and Path(c).is_file():
            return c
    sys.exit("no Chromium found: apt-get install chromium, or set RAYTRACE_CHROMIUM")


def build_report(tmp: Path) -> Path:
    import tomli_w

    from raytrace.validation.report import write_report

    refs = tmp / "refs"
    refs.mkdir()
    whitted = ROOT / "scenes" / "whitted.toml"
    d = tomllib.loads(whitted.read_text())
    d["lights"][0]["position"] = [1.05 * x for x in d["lights"][0]["position"]]
    control = tmp / "whitted-light.toml"
    control.write_text(tomli_w.dumps(d))
    for suffix in (".exr", ".var.exr", ".json"):
        for stem in ("whitted", "whitted-light"):
            shutil.copy(ROOT / "refs" / f"whitted{suffix}", refs / f"{stem}{suffix}")
    here = Path.cwd()
    os.chdir(tmp)  # the page names the references as given: refs/NAME.exr
    try:
        write_report([whitted, control.name], "report", refs_dir="refs", render_missing=False)
    finally:
        os.chdir(here)
    return tmp / "report" / "index.html"


def save_small(png: bytes, path: Path) -> None:
    """A screenshot as an adaptive 256-colour PNG (about a third of the RGB size)."""
    import io

    from PIL import Image

    img = Image.open(io.BytesIO(png)).convert("RGB")
    img.quantize(colors=256, method=Image.Quantize.MEDIANCUT).save(path, optimize=True)
    print(f"{path}: {img.width}x{img.height}, {path.stat().st_size / 1024:.0f} KiB")


def shot(pg, first, last, path: Path) -> None:
    """The page from element ``first`` down to element ``last``, full width."""
    top, bottom = first.bounding_box(), last.bounding_box()
    y = max(0, top["y"] - 12)
    clip = {"x": 0, "y": y, "width": 1280, "height": bottom["y"] + bottom["height"] + 12 - y}
    save_small(pg.screenshot(clip=clip), path)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "docs"), help="folder for the PNGs")
    args = ap.parse_args()
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as t, sync_playwright() as p:
        index = build_report(Path(t))
        browser = p.chromium.launch(executable_path=chromium(), args=["--no-sandbox"])
        # tall enough that no screenshot scrolls (a scroll would move the hovered pixel)
        pg = browser.new_page(viewport={"width": 1280, "height": 3000}, device_scale_factor=1)
        pg.goto(index.as_uri())
        pg.wait_for_function("document.body.dataset.ready === '1'", timeout=30_000)

        # 1. overview: summary, table, whitted's viewer (hovered, FLIP-sorted table)
        pg.locator("#summary-table thead th").nth(2).locator("button").click()
        w = pg.locator("section[id='whitted.toml']")
        box = w.locator("canvas[data-pane=ours]").bounding_box()
        pg.mouse.move(box["x"] + 0.62 * box["width"], box["y"] + 0.45 * box["height"])
        shot(pg, pg.locator("h1"), w.locator(".readout"), out / "report-overview.png")

        # 2. the negative control: FLIP map, colour bar, hovered pixel
        c = pg.locator("section[id='whitted-light.toml']")
        c.locator("button[data-view=err]").click()
        box = c.locator("canvas[data-pane=err]").bounding_box()
        pg.mouse.move(box["x"] + 0.25 * box["width"], box["y"] + 0.7 * box["height"])
        shot(pg, c.locator("h2"), c.locator(".readout"), out / "report-control.png")

        # 3. whitted side by side, zoomed about the glass sphere's rim, and its plot
        w.locator("button[data-ctl=side]").click()
        box = w.locator("canvas[data-pane=ours]").bounding_box()
        pg.mouse.move(box["x"] + 0.66 * box["width"], box["y"] + 0.52 * box["height"])
        for _ in range(2):  # 2x each
            pg.mouse.wheel(0, -200)
        pg.wait_for_timeout(100)
        shot(pg, w.locator("h2"), w.locator(".lower"), out / "report-side.png")
        browser.close()


if __name__ == "__main__":
    main()
