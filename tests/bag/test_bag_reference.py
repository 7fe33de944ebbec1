"""The committed reference bag (``bags/reference/loaded_roll``, recorded by the graph with
``./agility fly loaded_roll --bag bags/reference/loaded_roll``) replays through the player
and the metric nodes, and the recomputed metrics equal those recorded live (1e-9).

The second test is a regression check against today's core: if the core's numbers change
on purpose, record the reference bag again (see bags/reference/README.md).
"""

from __future__ import annotations

from pathlib import Path

import pytest
from support.graph import assert_history_equal, assert_metrics_agree, headless

pytestmark = [pytest.mark.graph, pytest.mark.slow]

REFERENCE = Path(__file__).resolve().parents[2] / "bags" / "reference" / "loaded_roll"


@pytest.fixture(scope="module")
def recorded():
    from agility_metrics.bag import open_bag, read_run

    return read_run(open_bag(REFERENCE))[0]


def test_reference_bag_is_small_and_complete(recorded):
    size = sum(p.stat().st_size for p in REFERENCE.iterdir())
    assert size <= 2 * 1024 * 1024
    assert recorded.name == "loaded_roll" and recorded.end_step > 0
    assert len(recorded.metrics) == 6  # one AgilityMetricArray per metric node


def test_replay_of_reference_bag_recomputes_the_recorded_metrics(recorded):
    from agility_graph.convert import results_from_msgs
    from agility_graph.launcher import replay

    result = replay(REFERENCE, rate=0.0)
    assert result.ok, (result.crashes, result.missing)
    live = results_from_msgs(m for node in recorded.metrics.values() for m in node)
    assert_metrics_agree(live, results_from_msgs(result.metrics(0).values()), "replay")


def test_reference_bag_matches_todays_core(recorded):
    h, _, expected = headless("loaded_roll")
    try:
        assert_history_equal(h, recorded.history, "reference bag vs core")
    except AssertionError as exc:
        pytest.fail(f"the core changed since the reference bag was recorded; record it again "
                    f"(bags/reference/README.md): {exc}")
    from agility_graph.convert import results_from_msgs

    live = results_from_msgs(m for node in recorded.metrics.values() for m in node)
    assert_metrics_agree(expected, live, "reference bag vs headless")
