"""Scene fuzzing: hostile scene documents through the real ``raytrace render`` command.

Every case must end as a finite image (exit 0) or as one line naming the scene file
(exit 2); see ``tests/fuzz/README.md``.  ``RAYTRACE_FUZZ_EXAMPLES`` (default 100) is the
total number of cases, shared out over the tests below; the big run sets it to 10000.
``RAYTRACE_FUZZ_STATS=FILE`` appends the counts of the run to FILE as JSON.
"""

from __future__ import annotations

import json
import math
import os
import tomllib

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from strategies import SHIPPED, STATS, check_case, documents, dumps, mutated, shipped

TOTAL = int(os.environ.get("RAYTRACE_FUZZ_EXAMPLES", "100"))
#: Share of the cases each test runs.
SHARES = {"generated": 0.4, "shipped": 0.35, "mutated_generated": 0.25}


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


@pytest.fixture(scope="module", autouse=True)
def report_counts(request):
    before = dict(STATS)
    yield
    run = {k: STATS[k] - before[k] for k in STATS}
    line = (
        f"scene fuzzing: {run['cases']} cases ({run['rendered']} rendered, "
        f"{run['scene_error']} one-line scene errors; {run['raster']} on the raster engine)"
    )
    reporter = request.config.pluginmanager.get_plugin("terminalreporter")
    if reporter is not None:
        reporter.write_line(line)
    stats_file = os.environ.get("RAYTRACE_FUZZ_STATS")
    if stats_file:
        with open(stats_file, "a") as f:
            f.write(json.dumps({"total_requested": TOTAL, **run}) + "\n")


def test01_the_writer_writes_toml_that_reads_back():
    for doc in SHIPPED:
        for inline in (False, True):
            assert tomllib.loads(dumps(doc, inline=inline)) == doc


@fuzz_settings("generated")
@given(case=documents(), opts=options)
def test02_generated_documents(case, opts):
    doc, files = case
    engine, depth, inline = opts
    check_case(doc, files, engine, depth, inline)


@fuzz_settings("shipped")
@given(case=mutated(shipped), opts=options)
def test03_mutated_shipped_scenes(case, opts):
    doc, files = case
    engine, depth, inline = opts
    check_case(doc, files, engine, depth, inline)


@fuzz_settings("mutated_generated")
@given(case=mutated(documents(p_hostile=0.0)), opts=options)
def test04_mutated_generated_documents(case, opts):
    doc, files = case
    engine, depth, inline = opts
    check_case(doc, files, engine, depth, inline)
