"""Scene fuzzing: hostile scene documents through the real ``raytrace render`` command.

Every case must end as a finite image (exit 0) or as one line naming the scene file
(exit 2); see ``tests/fuzz/README.md``.  ``RAYTRACE_FUZZ_EXAMPLES`` (default 100) is the
total number of cases, shared out over the property tests below; the big run sets it to
10000.  ``RAYTRACE_FUZZ_KEEP_GOING=1`` records broken cases instead of stopping at the
first (no shrinking) and fails at the end with one example of each kind;
``RAYTRACE_FUZZ_STATS=FILE`` appends the counts of the run (and the recorded failures) to
FILE as JSON lines.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import re
import tomllib
import traceback

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from strategies import SHIPPED, STATS, check_case, documents, dumps, mutated, shipped

TOTAL = int(os.environ.get("RAYTRACE_FUZZ_EXAMPLES", "100"))
KEEP_GOING = os.environ.get("RAYTRACE_FUZZ_KEEP_GOING") == "1"
#: Share of the cases each property test runs.
SHARES = {"generated": 0.4, "shipped": 0.35, "mutated_generated": 0.25}
#: Broken cases recorded in keep-going mode: kind -> {"count", "examples"}.
FAILURES: dict[str, dict] = {}


def fuzz_settings(name: str):
    return settings(
        max_examples=max(1, math.ceil(TOTAL * SHARES[name])),
        deadline=None,
        suppress_health_check=[
            HealthCheck.too_slow,
            HealthCheck.data_too_large,
            HealthCheck.large_base_example,
            HealthCheck.filter_too_much,
        ],
    )


#: How a case is rendered: the engine (a quarter go to the raster preview), the tracer's
#: --max-depth, and whether the TOML is written all inline.
options = st.tuples(
    st.sampled_from(["raytrace", "raytrace", "raytrace", "raster"]),
    st.integers(0, 3),
    st.booleans(),
)


def _kind(e: BaseException) -> str:
    """What broke, without the numbers and paths that differ from case to case."""
    where = traceback.extract_tb(e.__traceback__)[-1]
    first = (str(e).splitlines() or [""])[0]
    first = re.sub(r"/tmp/\S+", "FILE", first)
    first = re.sub(r"\b\d[\d.e+-]*\b", "#", first)[:240]
    return f"{type(e).__name__} at {os.path.basename(where.filename)}:{where.lineno}: {first}"


def run(case, opts) -> None:
    doc, files = case
    engine, depth, inline = opts
    try:
        check_case(doc, files, engine, depth, inline)
    except Exception as e:
        if not KEEP_GOING:
            raise
        STATS["failures"] = STATS.get("failures", 0) + 1
        entry = FAILURES.setdefault(_kind(e), {"count": 0, "examples": []})
        entry["count"] += 1
        if len(entry["examples"]) < 2:
            entry["examples"].append({"opts": list(opts), "toml": dumps(doc, inline)[:20000]})


@pytest.fixture(scope="module", autouse=True)
def report_counts(request):
    before = dict(STATS)
    yield
    run_ = {k: STATS.get(k, 0) - before.get(k, 0) for k in set(STATS) | {"failures"}}
    line = (
        f"scene fuzzing: {run_['cases']} cases ({run_['rendered']} rendered, "
        f"{run_['scene_error']} one-line scene errors; {run_['raster']} on the raster engine)"
        + (f"; {run_['failures']} broken" if KEEP_GOING else "")
    )
    reporter = request.config.pluginmanager.get_plugin("terminalreporter")
    capture = request.config.pluginmanager.get_plugin("capturemanager")
    if reporter is not None:
        with capture.global_and_fixture_disabled() if capture else contextlib.nullcontext():
            reporter.write_line("\n" + line)
    stats_file = os.environ.get("RAYTRACE_FUZZ_STATS")
    if stats_file:
        with open(stats_file, "a") as f:
            f.write(json.dumps({"total_requested": TOTAL, **run_}) + "\n")
            for kind, entry in FAILURES.items():
                f.write(json.dumps({"failure": kind, **entry}) + "\n")


def test01_the_writer_writes_toml_that_reads_back():
    for doc in SHIPPED:
        for inline in (False, True):
            assert tomllib.loads(dumps(doc, inline=inline)) == doc


@fuzz_settings("generated")
@given(case=documents(), opts=options)
def test02_generated_documents(case, opts):
    run(case, opts)


@fuzz_settings("shipped")
@given(case=mutated(shipped), opts=options)
def test03_mutated_shipped_scenes(case, opts):
    run(case, opts)


@fuzz_settings("mutated_generated")
@given(case=mutated(documents(p_hostile=0.0)), opts=options)
def test04_mutated_generated_documents(case, opts):
    run(case, opts)


def test05_no_case_broke_the_promise():
    """In keep-going mode: every kind of broken case, with its count and an example."""
    summary = "\n".join(
        f"{e['count']} x {kind}\n    e.g. (engine, max_depth, inline) = {e['examples'][0]['opts']}"
        f"\n    {e['examples'][0]['toml'][:1500]}"
        for kind, e in sorted(FAILURES.items(), key=lambda kv: -kv[1]["count"])
    )
    assert not FAILURES, f"{sum(e['count'] for e in FAILURES.values())} broken cases:\n{summary}"
