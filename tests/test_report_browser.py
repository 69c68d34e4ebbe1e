"""The report page in a real browser: headless Chromium driven by Playwright.

The page is opened from ``file://`` (no server) and worked as a person would: keys,
wheel, drag, the exposure slider, hover, the table's buttons.  What is displayed is read
back from the canvases and compared with the linear data the report was made from.

Chromium is the system's (Debian: ``apt-get install chromium``; or set
``RAYTRACE_CHROMIUM`` to a Chromium or Chrome binary); Playwright never downloads one.
Without either, every test here is skipped with the reason.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import tomllib
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]


def _chromium() -> str | None:
    for c in (
        os.environ.get("RAYTRACE_CHROMIUM"),
        shutil.which("chromium"),
        shutil.which("chromium-browser"),
        shutil.which("google-chrome"),
    ):
        if c and Path(c).is_file():
            return c
    return None


CHROMIUM = _chromium()
if CHROMIUM is None:
    pytest.skip(
        "no Chromium found (apt-get install chromium, or set RAYTRACE_CHROMIUM): "
        "the report's browser tests are skipped",
        allow_module_level=True,
    )
sync_api = pytest.importorskip(
    "playwright.sync_api", reason="the Playwright client is not installed (pip install '.[test]')"
)

from raytrace.colour import linear_to_srgb  # noqa: E402
from raytrace.validation.report import write_report  # noqa: E402

WHITTED = ROOT / "scenes" / "whitted.toml"
CONTROL = "whitted-light.toml"  # negative control: the light moved by 5 %


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """A report of whitted.toml and of a deliberately wrong render of it (the point light
    moved by 5 %, compared with whitted's reference): (folder, {name: SceneValidation})."""
    import tomli_w

    tmp = tmp_path_factory.mktemp("report")
    refs = tmp / "refs"
    refs.mkdir()
    d = tomllib.loads(WHITTED.read_text())
    d["lights"][0]["position"] = [1.05 * x for x in d["lights"][0]["position"]]
    control = tmp / CONTROL
    control.write_text(tomli_w.dumps(d))
    for suffix in (".exr", ".var.exr", ".json"):
        shutil.copy(ROOT / "refs" / f"whitted{suffix}", refs / f"whitted{suffix}")
        shutil.copy(ROOT / "refs" / f"whitted{suffix}", refs / f"whitted-light{suffix}")
    out = tmp / "out"
    results = write_report(
        [WHITTED, control],
        out,
        refs_dir=refs,
        render_missing=False,
        convergence_spp=(1, 4),
        keep_images=True,  # (the page's pixels are checked against them)
    )
    by_name = {r.scene_path.name: r for r in results}
    assert by_name["whitted.toml"].passed and not by_name[CONTROL].passed
    return out, by_name


@pytest.fixture(scope="module")
def browser():
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        yield b
        b.close()


@pytest.fixture
def page(browser, report):
    """The report, loaded and decoded; fails on any request that is not file:// or data:,
    and on any script error."""
    out, _ = report
    pg = browser.new_page(viewport={"width": 1400, "height": 1000})
    requests, errors = [], []
    pg.on("request", lambda r: requests.append(r.url))
    pg.on("pageerror", lambda e: errors.append(str(e)))
    pg.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    pg.goto((out / "index.html").as_uri())
    pg.wait_for_function("document.body.dataset.ready === '1'", timeout=30_000)
    yield pg
    assert not errors, errors
    assert all(u.startswith(("file://", "data:", "blob:")) for u in requests), requests
    pg.close()


def _sec(pg, name: str):
    return pg.locator(f"section[id='{name}']")


# JS: the RGBA of a canvas at the centres of image pixels (through its data-transform)
_READ = """([sel, pts]) => {
  const c = document.querySelector(sel), ctx = c.getContext('2d');
  const [z, cx, cy] = c.dataset.transform.split(' ').map(Number);
  const k = c.width / parseFloat(c.style.width);
  const all = ctx.getImageData(0, 0, c.width, c.height).data;
  return pts.map(([x, y]) => {
    const px = Math.floor(c.width / 2 + (x + 0.5 - cx) * z * k);
    const py = Math.floor(c.height / 2 + (y + 0.5 - cy) * z * k);
    if (px < 0 || py < 0 || px >= c.width || py >= c.height) return null;
    const i = 4 * (py * c.width + px);
    return [all[i], all[i + 1], all[i + 2], all[i + 3]];
  });
}"""


def _canvas_sel(name: str, pane: str) -> str:
    return f"section[id='{name}'] canvas[data-pane={pane}]"


def _read(pg, name, pane, pts):
    return pg.evaluate(_READ, [_canvas_sel(name, pane), [list(map(int, p)) for p in pts]])


def _expected(linear_half: np.ndarray, ev: float) -> np.ndarray:
    """The page's display formula in numpy: 2^EV, clamp, sRGB, 8 bits (round half up)."""
    v = np.clip(linear_half.astype(np.float64) * 2.0**ev, 0.0, 1.0)
    return np.floor(255.0 * linear_to_srgb(v) + 0.5)


def _grid(w, h, n=9):
    xs = np.linspace(2, w - 3, n).astype(int)
    ys = np.linspace(2, h - 3, n).astype(int)
    return [(x, y) for y in ys for x in xs]


def _visible_pane(pg, name) -> list[str]:
    return pg.evaluate(
        """(name) => Array.from(document.querySelectorAll(
             `section[id='${name}'] figure.pane`)).filter(f => !f.hidden)
             .map(f => f.dataset.pane)""",
        name,
    )


def _hover(pg, name, pane="ours", fx=0.5, fy=0.5):
    box = _sec(pg, name).locator(f"canvas[data-pane={pane}]").bounding_box()
    pg.mouse.move(box["x"] + fx * box["width"], box["y"] + fy * box["height"])
    return box


def test_keys_switch_and_flip_the_displayed_image(page):
    name = "whitted.toml"
    _sec(page, name).scroll_into_view_if_needed()
    _hover(page, name)
    panes = _sec(page, name).locator(".panes")
    assert _visible_pane(page, name) == ["ours"]
    shot_ours = panes.screenshot()
    page.keyboard.press("f")  # flip: ours -> Mitsuba (the last two)
    assert _visible_pane(page, name) == ["ref"]
    shot_ref = panes.screenshot()
    assert shot_ref != shot_ours, "the flip key did not change the displayed image"
    page.keyboard.press("3")
    assert _visible_pane(page, name) == ["err"]
    page.keyboard.press("f")  # back to Mitsuba, the one shown before the error map
    assert _visible_pane(page, name) == ["ref"]
    page.keyboard.press("1")
    assert _visible_pane(page, name) == ["ours"]
    assert panes.screenshot() == shot_ours
    pressed = page.evaluate(
        """(n) => Array.from(document.querySelectorAll(
             `section[id='${n}'] button[data-view]`))
             .map(b => [b.dataset.view, b.getAttribute('aria-pressed')])""",
        name,
    )
    assert pressed == [["ours", "true"], ["ref", "false"], ["err", "false"]]


def test_zoom_and_pan_share_one_transform_with_nearest_pixels(page, report):
    _, res = report
    name = "whitted.toml"
    v = res[name]
    h, w = v.ref.shape[:2]
    sec = _sec(page, name)
    sec.scroll_into_view_if_needed()
    sec.locator("button[data-ctl=side]").click()
    assert sorted(_visible_pane(page, name)) == ["err", "ours", "ref"]
    before = page.evaluate(
        "(s) => document.querySelector(s).dataset.transform", _canvas_sel(name, "ours")
    )
    box = _hover(page, name, "ours", 0.3, 0.4)
    for _ in range(3):
        page.mouse.wheel(0, -200)
    page.wait_for_function(
        "([s, b]) => document.querySelector(s).dataset.transform !== b",
        arg=[_canvas_sel(name, "ours"), before],
    )
    # drag-pan on the Mitsuba canvas
    rb = sec.locator("canvas[data-pane=ref]").bounding_box()
    page.mouse.move(rb["x"] + 100, rb["y"] + 100)
    page.mouse.down()
    page.mouse.move(rb["x"] + 60, rb["y"] + 80, steps=4)
    page.mouse.up()
    transforms = page.evaluate(
        """(n) => Array.from(document.querySelectorAll(`section[id='${n}'] canvas[data-pane]`))
             .map(c => c.dataset.transform)""",
        name,
    )
    assert len(transforms) == 3 and len(set(transforms)) == 1, transforms
    zoom, cx, cy = map(float, transforms[0].split())
    base = float(before.split()[0])
    assert zoom > 2 * base, (zoom, base)
    # the same image pixels under the same canvas positions in ours and in Mitsuba's
    half = v.ours.astype(np.float16), v.ref.astype(np.float16)
    half_w = box["width"] / zoom / 2
    pts = [
        (x, y)
        for x in np.linspace(cx - half_w + 1, cx + half_w - 1, 6).astype(int)
        for y in np.linspace(cy - half_w + 1, cy + half_w - 1, 6).astype(int)
        if 0 <= x < w and 0 <= y < h
    ]
    assert len(pts) > 20
    for pane, lin in (("ours", half[0]), ("ref", half[1])):
        got = np.array(_read(page, name, pane, pts), float)[:, :3]
        want = np.array([_expected(lin[y, x], 0.0) for x, y in pts])
        assert np.abs(got - want).max() <= 1, pane
    # nearest neighbour: every device pixel inside one image pixel has its colour
    block = page.evaluate(
        """([s, x, y]) => { const c = document.querySelector(s), ctx = c.getContext('2d');
             const [z, cx, cy] = c.dataset.transform.split(' ').map(Number);
             const k = c.width / parseFloat(c.style.width), zz = z * k;
             const x0 = Math.ceil(c.width / 2 + (x - cx) * zz) + 1;
             const y0 = Math.ceil(c.height / 2 + (y - cy) * zz) + 1;
             const n = Math.floor(zz) - 2;
             const d = ctx.getImageData(x0, y0, n, n).data, px = new Set();
             for (let i = 0; i < d.length; i += 4) px.add(d[i] + ',' + d[i+1] + ',' + d[i+2]);
             return [n, px.size]; }""",
        [_canvas_sel(name, "ours"), *map(int, pts[len(pts) // 2])],
    )
    assert block[0] >= 4 and block[1] == 1, block


def test_exposure_slider_scales_linear_values_by_2_to_the_ev(page, report):
    _, res = report
    name = "whitted.toml"
    v = res[name]
    h, w = v.ref.shape[:2]
    lin = v.ours.astype(np.float16)
    pts = _grid(w, h)
    sec = _sec(page, name)
    sec.scroll_into_view_if_needed()
    got0 = np.array(_read(page, name, "ours", pts), float)[:, :3]
    want0 = np.array([_expected(lin[y, x], 0.0) for x, y in pts])
    assert np.abs(got0 - want0).max() <= 1
    slider = sec.locator("input[data-ctl=ev]")
    slider.focus()
    for _ in range(4):  # step 0.25 EV
        page.keyboard.press("ArrowRight")
    assert float(slider.input_value()) == 1.0
    assert "+1.00 EV" in sec.locator("output[data-ctl=ev]").inner_text()
    got1 = np.array(_read(page, name, "ours", pts), float)[:, :3]
    want1 = np.array([_expected(lin[y, x], 1.0) for x, y in pts])
    assert np.abs(got1 - want1).max() <= 1
    # brighter by 2x in linear terms wherever neither reading is clipped or near black
    dec = np.vectorize(lambda c: c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4)
    l0, l1 = dec(got0 / 255), dec(got1 / 255)
    ok = (got0 > 60) & (got1 < 250)
    assert ok.sum() > 30
    ratio = l1[ok] / l0[ok]
    assert np.all(np.abs(ratio - 2.0) < 0.08), ratio
    # the error maps do not change with exposure; Mitsuba's image does
    page.keyboard.press("2")
    got_ref = np.array(_read(page, name, "ref", pts), float)[:, :3]
    want_ref = np.array([_expected(v.ref.astype(np.float16)[y, x], 1.0) for x, y in pts])
    assert np.abs(got_ref - want_ref).max() <= 1


def _error_pixels(pg, name, w, h):
    return np.array(_read(pg, name, "err", [(x, y) for y in range(h) for x in range(w)]), float)


def test_colour_bar_and_negative_control_error_map(page, report):
    _, res = report
    h, w = res[CONTROL].ref.shape[:2]
    stats = {}
    for name in ("whitted.toml", CONTROL):
        sec = _sec(page, name)
        sec.scroll_into_view_if_needed()
        sec.locator("button[data-view=err]").click()
        bar = sec.locator(".colourbar canvas")
        assert bar.is_visible()
        grad = page.evaluate(
            """(c) => Array.from(c.getContext('2d').getImageData(0, 0, c.width, 1).data)""",
            bar.element_handle(),
        )
        grad = np.array(grad, float).reshape(-1, 4)[:, :3]
        assert len(grad) == 256 and np.ptp(grad.sum(axis=1)) > 500  # black .. pale yellow
        ticks = sec.locator(".colourbar .ticks span").all_inner_texts()
        assert ticks[0] == "0" and ticks[2].startswith("≥") and float(ticks[2][1:]) > 0
        assert "HDR-FLIP" in sec.locator(".cb-title").inner_text()
        px = _error_pixels(page, name, w, h)[:, :3].sum(axis=1)
        stats[name] = px
    # the wrong render's map shows where it is wrong: far from uniform, and more of it
    # is bright on FLIP's full-range scale than for the correct render
    ctl = stats[CONTROL]
    assert ctl.std() > 40 and len(np.unique(ctl)) > 50, ctl.std()
    assert stats["whitted.toml"].std() > 10  # a passing scene shows its faint structure
    # relative error map (signed, diverging): the control brighter/darker regions
    sec = _sec(page, CONTROL)
    sec.locator("select[data-ctl=errmap]").select_option("rel")
    rel = _error_pixels(page, CONTROL, w, h)[:, :3]
    assert rel.std(axis=0).max() > 30
    ticks = sec.locator(".colourbar .ticks span").all_inner_texts()
    assert ticks[1] == "0" and "%" in ticks[2]
    # the Z-test map marks the control's failing pixels (magenta) as compare.z_test does
    sec.locator("select[data-ctl=errmap]").select_option("z")
    z = _error_pixels(page, CONTROL, w, h)[:, :3]
    fails = (z[:, 0] == 255) & (z[:, 1] == 32) & (z[:, 2] == 160)
    want = ~res[CONTROL].metrics["maps"]["ztest_ok"].reshape(-1)
    assert fails.sum() > 100 and np.array_equal(fails, want)


def test_hover_shows_values_error_and_ztest(page, report):
    _, res = report
    name = CONTROL
    v = res[name]
    sec = _sec(page, name)
    sec.scroll_into_view_if_needed()
    box = _hover(page, name, "ours", 0.5, 0.5)
    tr = page.evaluate(
        "(s) => document.querySelector(s).dataset.transform", _canvas_sel(name, "ours")
    )
    zoom, cx, cy = map(float, tr.split())
    fx, fy = 0.5 * box["width"] + 0.3, 0.5 * box["height"] + 0.3
    page.mouse.move(box["x"] + fx, box["y"] + fy)
    x = math.floor(cx + (fx - box["width"] / 2) / zoom)
    y = math.floor(cy + (fy - box["height"] / 2) / zoom)
    text = sec.locator(".readout").inner_text()
    assert f"pixel x {x}, y {y}" in text
    o = v.ours.astype(np.float16)[y, x].astype(float)
    r = v.ref.astype(np.float16)[y, x].astype(float)
    m = re.search(r"ours (\S+) (\S+) (\S+)\s+Mitsuba (\S+) (\S+) (\S+)", text)
    assert m, text
    shown = np.array([float(g) for g in m.groups()])
    assert np.allclose(shown, np.concatenate([o, r]), rtol=2e-3, atol=1e-7), (shown, o, r)
    f = float(re.search(r"HDR-FLIP (\S+)", text).group(1))
    assert abs(f - float(v.metrics["maps"]["flip"][y, x])) <= 2e-3 * max(f, 1e-3)
    sign, mag = re.search(r"relative error \(Y\) ([+\u2212])(\S+) %", text).groups()
    yo, yr = float(o @ [0.299, 0.587, 0.114]), float(r @ [0.299, 0.587, 0.114])
    rel = (yo - yr) / math.sqrt(yr * yr + 1e-2)
    assert (sign == "+") == (rel >= 0) and float(mag) == pytest.approx(
        100 * abs(rel), rel=0.01, abs=1e-3
    )
    ok = bool(v.metrics["maps"]["ztest_ok"][y, x])
    assert ("Z-test pass" if ok else "Z-test FAIL") in text


def test_summary_table_sorts_and_filters(page, report):
    _, res = report
    names = lambda: page.locator("#summary-table tbody tr:not([hidden]) td.name").all_inner_texts()  # noqa: E731
    flip = {n: r.metrics["flip"] for n, r in res.items()}
    head = page.locator("#summary-table thead th")
    head.nth(2).locator("button").click()  # FLIP, ascending
    assert head.nth(2).get_attribute("aria-sort") == "ascending"
    assert names() == sorted(flip, key=flip.get)
    head.nth(2).locator("button").click()
    assert head.nth(2).get_attribute("aria-sort") == "descending"
    assert names() == sorted(flip, key=flip.get, reverse=True)
    page.locator("button[data-filter=fail]").click()
    assert names() == [CONTROL]
    assert _sec(page, "whitted.toml").is_hidden() and _sec(page, CONTROL).is_visible()
    assert "showing 1 of 2" in page.locator("#filter-count").inner_text()
    page.locator("button[data-filter=pass]").click()
    assert names() == ["whitted.toml"] and _sec(page, CONTROL).is_hidden()
    page.locator("button[data-filter=all]").click()
    assert len(names()) == 2


def test_keyboard_and_screen_reader_basics(page):
    # every control is a real <button>, <select> or <input>; nothing clickable is a <div>
    bad = page.evaluate(
        """() => Array.from(document.querySelectorAll('[data-view],[data-ctl],[data-filter]'))
             .filter(e => !['BUTTON', 'SELECT', 'INPUT', 'OUTPUT'].includes(e.tagName))
             .map(e => e.outerHTML.slice(0, 80))"""
    )
    assert not bad, bad
    # every image has a text alternative
    unnamed = page.evaluate(
        """() => Array.from(document.querySelectorAll('img, canvas, svg'))
             .filter(e => { if (e.tagName === 'IMG') return !e.alt;
               if (e.getAttribute('role') !== 'img') return true;
               const l = e.getAttribute('aria-label');
               const by = e.getAttribute('aria-labelledby');
               return !(l && l.trim()) && !(by && by.split(' ').every(
                 id => (document.getElementById(id) || {}).textContent)); })
             .map(e => e.outerHTML.slice(0, 80))"""
    )
    assert not unnamed, unnamed
    # Tab reaches the view buttons and Enter presses them
    page.locator("section[id='whitted.toml'] button[data-view=ours]").focus()
    page.keyboard.press("Tab")
    page.keyboard.press("Enter")
    assert _visible_pane(page, "whitted.toml") == ["ref"]
    # WCAG AA contrast of every visible text against its effective background
    low = page.evaluate(_CONTRAST)
    assert not low, low


_CONTRAST = """() => {
  const rgb = (s) => (s.match(/[\\d.]+/g) || []).map(Number);
  const lum = ([r, g, b]) => {
    const f = (c) => { c /= 255; return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4; };
    return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
  };
  const bg = (e) => {
    for (; e; e = e.parentElement) {
      const c = rgb(getComputedStyle(e).backgroundColor);
      if (c.length === 3 || (c.length === 4 && c[3] > 0.99)) return c.slice(0, 3);
    }
    return [255, 255, 255];
  };
  const out = [];
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const e = n.parentElement;
    if (!n.textContent.trim() || !e || e.closest('svg,noscript,script,style')) continue;
    const r = e.getBoundingClientRect();
    if (r.width < 2 || r.height < 2 || !e.checkVisibility()) continue;
    const s = getComputedStyle(e), fg = rgb(s.color).slice(0, 3);
    const l1 = lum(fg), l2 = lum(bg(e));
    const ratio = (Math.max(l1, l2) + 0.05) / (Math.min(l1, l2) + 0.05);
    const size = parseFloat(s.fontSize), bold = parseInt(s.fontWeight) >= 700;
    const need = size >= 24 || (bold && size >= 18.66) ? 3 : 4.5;
    if (ratio < need) out.push([n.textContent.trim().slice(0, 30), ratio.toFixed(2)]);
  }
  return out;
}"""
