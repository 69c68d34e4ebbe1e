"""The HTML report: generated from real references, checked for its content."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

from raytrace.validation.report import write_report

ROOT = Path(__file__).resolve().parents[1]


def test_report_html(tmp_path):
    scene = ROOT / "scenes" / "whitted.toml"
    refs = tmp_path / "refs"
    refs.mkdir()
    for suffix in (".exr", ".var.exr", ".json"):
        shutil.copy(ROOT / "refs" / f"whitted{suffix}", refs / f"whitted{suffix}")
    out = tmp_path / "report"
    # a second, broken entry: a scene file without a reference and no rendering allowed
    results = write_report([scene], out, refs_dir=refs, render_missing=False)
    assert len(results) == 1 and results[0].passed
    html = (out / "index.html").read_text()
    assert "whitted.toml" in html
    assert "1 of 1 scenes pass" in html
    srcs = re.findall(r"<img src='([^']+)'", html)
    assert len(srcs) == 3
    for s in srcs:
        assert (out / s).is_file(), s
    assert "class='pass'" in html and "PASS" in html
    assert "HDR-FLIP" in html and "Z-test" in html and "Mitsuba" in html
    assert "http://" not in html and "https://" not in html and "<script" not in html
    assert (out / "metrics.json").is_file()


def test_report_marks_missing_reference_as_failure(tmp_path):
    out = tmp_path / "report"
    results = write_report(
        [ROOT / "scenes" / "whitted.toml"], out, refs_dir=tmp_path, render_missing=False
    )
    assert not results[0].passed and "no reference" in results[0].error
    html = (out / "index.html").read_text()
    assert "0 of 1 scenes pass" in html and "class='fail'" in html
