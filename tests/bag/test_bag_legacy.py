"""Bags recorded before ManeuverEvent had its LIMIT kind still read and replay as recorded.

``support/data/dive_before_limit`` is a graph run recorded then (``./agility fly
pitch_capture --mach 0.6 --alt-ft 200 --set pitch_change_deg=-60 --set hold_s=10 --set
trim_s=0.1 --bag ...``): the dive reaches the ground, and that end was recorded as an ABORT
event (the kind then also meant "a limit of the core"). No reader fallback is needed: a
run's last state is found from the recorded end flags (FLAG_ENDED), and the flagged state
repeats the values of the one before, so the metrics come out the same either way.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from agility_sim.events import EventKind, event_dicts
from support.graph import assert_history_equal, assert_metrics_agree, headless

OLD = Path(__file__).resolve().parents[1] / "support" / "data" / "dive_before_limit"
DIVE = ("pitch_capture", (("hold_s", 10.0), ("pitch_change_deg", -60.0), ("trim_s", 0.1)),
        0.6, 200.0)


@pytest.fixture(scope="module")
def recorded():
    from agility_metrics.bag import open_bag, read_run

    return read_run(open_bag(OLD))[0]


def test_an_old_limit_end_reads_as_todays_run(recorded):
    """The same history as today's core, to the flagged last state; the events as today's
    except that the end reads in the old vocabulary (ABORT, not LIMIT)."""
    from agility_metrics.bag import open_bag

    assert "LIMIT" not in {c[0] for c in open_bag(OLD).typestore.fielddefs[
        "agility_msgs/msg/ManeuverEvent"][0]}  # recorded before the kind existed
    h, ev, _ = headless(*DIVE)
    assert ev[-1]["event"] == "LIMIT"
    assert_history_equal(h, recorded.history, "old bag vs core")
    assert recorded.end_step == ev[-1]["step"] + 1
    old = event_dicts(recorded.events)
    assert int(recorded.events[-1].event) == EventKind.ABORT
    assert old[:-1] == ev[:-1] and {**old[-1], "event": "LIMIT"} == ev[-1]


@pytest.mark.graph
@pytest.mark.slow
def test_replay_of_an_old_bag_recomputes_its_recorded_metrics(recorded):
    from agility_graph.convert import results_from_msgs
    from agility_graph.launcher import replay

    result = replay(OLD, rate=0.0)
    assert result.ok, (result.crashes, result.missing)
    live = results_from_msgs(m for node in recorded.metrics.values() for m in node)
    assert_metrics_agree(live, results_from_msgs(result.metrics(0).values()), "replay")
